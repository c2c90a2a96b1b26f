// Reading Wavefront MTL files as the files people hold are written (Blender, 3ds Max, Maya,
// Mineways, SketchUp, assimp and small tools): every material a file names, with the warnings
// that say what was skipped, clamped or guessed. `phonglab import` (presets/preset_export.hpp
// import_mtl) writes them as presets. README "Export and import" lists what is read.
#pragma once

#include "core/scene/scene.hpp"
#include "core/support/result.hpp"

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace phonglab {

// MTL files are read whole: at most this many bytes (more is refused before a byte is read).
inline constexpr std::uintmax_t kMaxMtlBytes = std::uintmax_t(64) << 20;  // 64 MiB
// At most this many warnings are kept for one file; past it one last line counts the rest
// ("a.mtl: 12345 more warnings not shown").
inline constexpr std::size_t kMaxMtlWarnings = 1000;

struct MtlMaterial {
    std::string name;            // UTF-8 (a Windows-1252 name is transcoded, with a warning)
    // Its values in phonglab's terms (linear RGB). `material.diffuse_texture` is map_Kd's path as
    // the file gives it ('\' read as '/'): relative to the MTL file's folder, or absolute.
    Material material;
    std::string origin;          // "<file>:<line>" of its newmtl statement, for messages
    bool has_shininess = false;  // an Ns statement was read
    bool has_diffuse = false;    // a Kd statement was read
    // Where it stands in the file, for writing it back (mtl_rewrite.hpp): the line (from 1) of its
    // last statement (its newmtl's when it has none), and of the last Ka, Kd, Ks, Ke and Ns
    // statement it holds, read or not.
    int last_line = 0;
    std::map<std::string, int> statement_lines;
};
struct MtlImport {
    std::vector<MtlMaterial> materials;
    std::vector<std::string> warnings;  // "<file>:<line>: ..." for statements skipped or values clamped
    // Every warning (those past kMaxMtlWarnings too) counted by kind: "unused statement",
    // "unused map", "unreadable value", "clamped value", "outside a material", "not UTF-8",
    // "transparency", "illum", "texture", "Ks without Ns".
    std::map<std::string, std::size_t> warnings_by_kind;
};

// Reads newmtl blocks: Ka, Kd, Ks, Ke (RGB: one number is a grey, a fourth (RGBA) is ignored),
// Ns, d, illum and map_Kd; numbers may have a leading '+', and options before them
// ("d -halo 0.5") are skipped. Lenient, as tinyobjloader and assimp are, so that one line never
// loses a file:
// - A statement phonglab does not model (Ni, Tf, Pr, ...) and a map other than map_Kd (map_Ks,
//   bump, ...) are one warning per keyword for the file, at its first line, with their count.
// - Statements before the first newmtl, or in a newmtl without a name: one warning, skipped.
// - A value that is not a number (`1.#QNAN`), a count of numbers that does not fit, "spectral"
//   and "xyz" colours: a warning each, and the statement is skipped (the material keeps what it
//   had: black, shininess 0).
// - A value outside the parameter table's range is clamped into it with a warning naming the
//   line, the value and what it became ("a.mtl:3: Ns: 200000 is outside [0, 100000], read as
//   100000"); values are checked in double, as written, before they are rounded to float.
// - `colours` says how the file's Ka, Kd, Ks and Ke are encoded: Linear (phonglab's own MTL
//   files, assimp, tinyobjloader) or Srgb (three.js's MTLLoader decodes them from sRGB); Srgb
//   values are decoded to linear (the curve extended past 1) before they are checked.
// - map_Kd: its options (-blendu, -bm, -o, -s, ...) are skipped, with a warning for those that
//   would change the picture; the rest of the line is the path. A material whose Kd is black or
//   missing gets Kd 1 1 1, with a warning, so that the texture is what shows (as in a
//   texture-only material); map_Ka naming the same file sets `texture_ambient`.
// - A name (newmtl, or a map's path) that is not UTF-8 is read as Windows-1252, with a warning.
// - Ks with shininess 0 (Ns 0 or no Ns): a warning; it keeps shininess 0, whose highlight covers
//   the whole lit side.
// Comments are lines whose first non-blank character is '#', and words from a '#' on; a
// newmtl's name and a map's path are the rest of the line, '#' and all ("newmtl Material #25").
// A UTF-8 byte order mark at the start and CR line ends are skipped. `file_label` names the file
// in messages. Errors, for the file as a whole: text in UTF-16 or UTF-32, named ("a.mtl: the
// file is UTF-16LE; MTL files must be UTF-8"), a NUL byte at its line:column, and no material at
// all. Whatever a message quotes of the file (keywords, values, the file's name) has its control
// bytes and invalid UTF-8 escaped and is cut after 60 bytes (core/support/utf8.hpp
// printable_field). Warnings read "<file>:<line>: <why>".
Result<MtlImport> parse_mtl(std::string_view text, const std::string& file_label,
                            Encoding colours = Encoding::Linear);
// A regular file of at most kMaxMtlBytes, opened as every input is (core/support/file_read.hpp): a
// FIFO, device or folder is refused at once.
Result<MtlImport> load_mtl(const std::filesystem::path& path, Encoding colours = Encoding::Linear);

// The warning counts as one clause: "3 clamped value, 1 unused statement" (most first).
std::string describe_warning_kinds(const std::map<std::string, std::size_t>& counts);

}  // namespace phonglab

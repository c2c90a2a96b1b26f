// Material presets for other tools: Wavefront MTL (export and import), a GLSL/C++ snippet and
// three.js MeshPhongMaterial JSON. See README "Export and import" for what each can carry.
// Importing writes one preset per material and never replaces a file unless asked to, and never
// the MTL file itself (import_mtl).
#pragma once

#include "presets/preset_io.hpp"

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace phonglab {

enum class ExportFormat : unsigned char { Mtl, Glsl, Threejs };
bool parse_export_format(std::string_view text, ExportFormat& out);

struct ExportResult {
    std::string text;
    std::vector<std::string> warnings;  // what the format could not carry
};

// A material's name is quoted in a comment of the MTL and GLSL texts, escaped and cut as messages
// quote a file's bytes (core/support/utf8.hpp), so that no name can end the comment's line.
ExportResult export_mtl(const std::string& name, const Material& material);
ExportResult export_glsl(const std::string& name, const Material& material);
ExportResult export_threejs(const std::string& name, const Material& material);
ExportResult export_material(ExportFormat format, const std::string& name, const Material& material);

// MTL files are read whole: at most this many bytes (more is refused before a byte is read).
inline constexpr std::uintmax_t kMaxMtlBytes = std::uintmax_t(64) << 20;  // 64 MiB
// At most this many warnings are kept for one file; past it one last line counts the rest
// ("a.mtl: 12345 more warnings not shown").
inline constexpr std::size_t kMaxMtlWarnings = 1000;

struct MtlMaterial {
    std::string name;
    Material material;
    std::string origin;          // "<file>:<line>" of its newmtl statement, for messages
    bool has_shininess = false;  // an Ns statement was read
};
struct MtlImport {
    std::vector<MtlMaterial> materials;
    std::vector<std::string> warnings;  // "<file>:<line>: ..." for statements skipped or values clamped
};

// Reads newmtl blocks: Ka, Kd, Ks, Ke (RGB: one number is a grey, a fourth (RGBA) is ignored),
// Ns, d, illum; numbers may have a leading '+', and options before them ("d -halo 0.5") are
// skipped. Lenient, as tinyobjloader and assimp are, so that one line never loses a file:
// other statements (maps, Ni, Tf, ...), statements before the first newmtl, the statements of a
// newmtl without a name, a value that is not a number (`1.#QNAN`) or a count of numbers that
// does not fit, and "spectral" and "xyz" colours are each a warning, and the statement is
// skipped (the material keeps what it had: black, shininess 0). A value outside the parameter
// table's range is clamped into it with a warning naming the line, the value and what it became
// ("a.mtl:3: Ns: 200000 is outside [0, 100000], read as 100000"); values are checked in double,
// as written, before they are rounded to float. A material with Ks but shininess 0 (Ns 0 or no
// Ns) is a warning: it keeps shininess 0, whose highlight covers the whole lit side. Comments
// are lines whose first non-blank character is '#', and words from a '#' on; a newmtl's name is
// the rest of its line, '#' and all ("newmtl Material #25"). A UTF-8 byte order mark at the
// start and CR line ends are skipped. `file_label` names the file in messages. Errors, for the
// file as a whole: text in UTF-16 or UTF-32, named ("a.mtl: the file is UTF-16LE; MTL files must
// be UTF-8"), a NUL byte at its line:column, and no material at all. Whatever a message quotes of
// the file (keywords, values, the file's name) has its control bytes and invalid UTF-8 escaped
// and is cut after 60 bytes (core/support/utf8.hpp printable_field). Warnings read
// "<file>:<line>: <why>".
Result<MtlImport> parse_mtl(std::string_view text, const std::string& file_label);
// A regular file of at most kMaxMtlBytes, opened as every input is (core/support/file_read.hpp): a
// FIFO, device or folder is refused at once.
Result<MtlImport> load_mtl(const std::filesystem::path& path);

// ---------------------------------------------------------------------------------------------
// Import: one preset per material in a folder
// ---------------------------------------------------------------------------------------------

struct ImportedFile {
    std::filesystem::path path;  // the preset written
    std::filesystem::path kept;  // when set: the first existing file whose name was passed over
};
struct ImportReport {
    std::vector<ImportedFile> written;  // in the MTL's order
    // One line per material not written: "<file>:<line>: newmtl \"<name>\": <path>: cannot save: ..."
    std::vector<std::string> errors;
};

// Writes each material of `mtl` (read from `mtl_path`) as a preset of that material alone (no
// light, no view) to `folder`, named sanitize_file_name(name) + ".json"; materials whose names
// give the same file name get -2, -3, ... in the MTL's order. Every name is decided before
// anything is written. Unless `replace_existing`, nothing that exists in `folder` (a file, a
// folder, a link, dangling or not) is replaced: the material takes the next free -N and `kept`
// names what was there. Each file is then created with Replace::Never, so a file another process
// makes at the chosen name before the save publishes is left as it is too, and the material
// takes the next free -N (up to 1000 names). With `replace_existing`, existing presets are replaced (atomically, by
// save_preset), but never the MTL file itself (the same file by device and inode, however it is
// spelt): then nothing is written and the result is an error. A material that cannot be saved
// is an entry in `errors`; the others are still written.
Result<ImportReport> import_mtl(const MtlImport& mtl, const std::filesystem::path& mtl_path,
                                const std::filesystem::path& folder, bool replace_existing);
// "out/gold.json exists; wrote out/gold-2.json"
std::string describe_kept(const ImportedFile& file);

}  // namespace phonglab

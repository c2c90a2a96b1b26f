// Material presets for other tools: Wavefront MTL (export and import), a GLSL/C++ snippet and
// three.js MeshPhongMaterial JSON. See README "Export and import" for what each can carry.
// Importing writes one preset per material and never replaces a file unless asked to, and never
// the MTL file itself (import_mtl).
#pragma once

#include "presets/mtl_reader.hpp"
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
// MTL: Ka, Kd, Ks and Ke in `colours` (Linear, phonglab's own convention and assimp's and
// tinyobjloader's; Srgb encodes them as three.js's MTLLoader reads MTL colours), map_Kd (and
// map_Ka with texture_ambient) with the texture's path as the material holds it.
ExportResult export_mtl(const std::string& name, const Material& material, Encoding colours = Encoding::Linear);
ExportResult export_glsl(const std::string& name, const Material& material);
ExportResult export_threejs(const std::string& name, const Material& material);
// `mtl_colours` is the MTL's colour encoding (export_mtl); the other formats have their own.
ExportResult export_material(ExportFormat format, const std::string& name, const Material& material,
                             Encoding mtl_colours = Encoding::Linear);

// ---------------------------------------------------------------------------------------------
// Import: one preset per material in a folder
// ---------------------------------------------------------------------------------------------

struct ImportedFile {
    std::filesystem::path path;  // the preset written
    std::filesystem::path kept;  // when set: the first existing file whose name was passed over
    bool replaced = false;       // a file was there and was replaced (replace_existing only)
};
struct ImportReport {
    std::vector<ImportedFile> written;  // in the MTL's order
    // One line per material not written: "<file>:<line>: newmtl \"<name>\": <path>: cannot save: ..."
    std::vector<std::string> errors;
    // "<file>:<line>: newmtl \"<name>\": map_Kd: <path>: no such file; ..." for each texture
    // that is not there (the preset names it all the same: it may be copied there later).
    std::vector<std::string> warnings;
};

// Writes each material of `mtl` (read from `mtl_path`) as a preset of that material alone (no
// light, no view) to `folder` (which must exist), its diffuse texture's path made relative to
// `folder` (absolute where it cannot be), named sanitize_file_name(name) + ".json"; materials whose names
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
// `file` as a file in `folder` names it: relative to the folder where it can be (so that the two
// move together: "../models/tex/wood.png"), else absolute. For a preset's or an MTL's texture.
std::string path_from_folder(const std::filesystem::path& folder, const std::filesystem::path& file);
// "out/gold.json exists; wrote out/gold-2.json"
std::string describe_kept(const ImportedFile& file);

}  // namespace phonglab

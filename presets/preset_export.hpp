// Material presets for other tools: Wavefront MTL (export and import), a GLSL/C++ snippet and
// three.js MeshPhongMaterial JSON. See README "Export and import" for what each can carry.
#pragma once

#include "presets/preset_io.hpp"

#include <filesystem>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace phonglab {

enum class ExportFormat : unsigned char { Mtl, Glsl, Threejs };
bool parse_export_format(std::string_view text, ExportFormat& out);

struct ExportResult {
    std::string text;
    std::vector<std::string> warnings;  // what the format could not carry
};

ExportResult export_mtl(const std::string& name, const Material& material);
ExportResult export_glsl(const std::string& name, const Material& material);
ExportResult export_threejs(const std::string& name, const Material& material);
ExportResult export_material(ExportFormat format, const std::string& name, const Material& material);

struct MtlMaterial {
    std::string name;
    Material material;
};
struct MtlImport {
    std::vector<MtlMaterial> materials;
    std::vector<std::string> warnings;  // "<file>:<line>: ..." for statements phonglab ignores
};
struct MtlError {
    std::string message;  // "<file>:<line>: <why>"
};

// Reads newmtl blocks: Ka, Kd, Ks, Ke (RGB; "spectral" and "xyz" forms are refused), Ns, d,
// illum. Other statements (maps, Ni, Tf, ...) warn and are ignored. Values are checked against
// the parameter table. `file_label` names the file in messages.
std::variant<MtlImport, MtlError> parse_mtl(std::string_view text, const std::string& file_label);
std::variant<MtlImport, MtlError> load_mtl(const std::filesystem::path& path);

}  // namespace phonglab

#include "presets/preset_export.hpp"

#include "presets/preset_detail.hpp"
#include "core/imaging/colour_hex.hpp"
#include "core/imaging/srgb.hpp"
#include "core/support/file_read.hpp"
#include "core/support/number_text.hpp"
#include "core/support/utf8.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <set>
#include <sstream>

#include <sys/stat.h>

namespace phonglab {
namespace {

// Shortest text that reads back as the same float.
std::string number(float value) { return shortest_decimal(value); }

std::string triple(const glm::vec3& c, const char* separator = " ") {
    return number(c.x) + separator + number(c.y) + separator + number(c.z);
}

// A float literal for GLSL ("0.0", "76.8") or C++ ("0.0f"): always with a point or exponent.
std::string literal(float value, const char* suffix) {
    std::string text = number(value);
    if (text.find_first_of(".e") == std::string::npos) text += ".0";
    return text + suffix;
}

std::string literals(const glm::vec3& c, const char* suffix) {
    return literal(c.x, suffix) + ", " + literal(c.y, suffix) + ", " + literal(c.z, suffix);
}

// A name safe as an MTL token or a C identifier.
std::string identifier(const std::string& name, bool c_identifier) {
    std::string out;
    for (char ch : name) {
        const bool keep = std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || (!c_identifier && ch == '-');
        out += keep ? ch : '_';
    }
    if (out.empty()) out = "material";
    if (c_identifier && std::isdigit(static_cast<unsigned char>(out[0]))) out = "m_" + out;
    return out;
}

// Linear float -> three.js hex colour. three.js (r152 on, ColorManagement on) reads hex
// colours as sRGB and converts them to linear, so encode with the sRGB transfer function (the
// editor's sRGB hex field rounds the same way: core/imaging/colour_hex.hpp).
int srgb_hex(const glm::vec3& linear) { return srgb_hex_value(linear); }

float max_component(const glm::vec3& c) { return std::max({c.x, c.y, c.z}); }

// A name as a comment quotes it: on one line, whatever it holds.
std::string comment_name(const std::string& name) { return printable_field(name, 200); }

// Whether anything is at `path` (a dangling symbolic link too); an error other than "no such
// file" counts as something, so that nothing is written over what cannot be seen.
bool something_at(const std::filesystem::path& path) {
    struct stat st {};
    return ::lstat(path.c_str(), &st) == 0 || errno != ENOENT;
}

// A material's output file while an import is planned and written.
struct PlannedFile {
    ImportedFile file;
    std::string stem;  // sanitize_file_name of the material's name
    int number = 1;    // of file.path: 1 is "<stem>.json", N is "<stem>-N.json"
};

// Gives `planned` the first name numbered planned.number or above that no other material was
// given and, unless `replace_existing`, that nothing in `folder` has (`kept` then names the first
// existing file passed over); the name is added to `taken`.
void take_next_free_name(PlannedFile& planned, const std::filesystem::path& folder, bool replace_existing,
                         std::set<std::string>& taken) {
    for (int n = planned.number;; ++n) {
        const std::string name = (n == 1 ? planned.stem : planned.stem + "-" + std::to_string(n)) + ".json";
        if (taken.count(name) != 0) continue;
        const std::filesystem::path candidate = folder / name;
        if (!replace_existing && something_at(candidate)) {
            if (planned.file.kept.empty()) planned.file.kept = candidate;
            continue;
        }
        taken.insert(name);
        planned.file.path = candidate;
        planned.number = n;
        return;
    }
}

// Where an MTL's map path is: as it is when absolute, else in the MTL file's folder.
std::filesystem::path texture_beside(const std::filesystem::path& mtl_path, const std::string& texture) {
    const std::filesystem::path path(texture);
    if (path.is_absolute()) return path.lexically_normal();
    return (std::filesystem::absolute(mtl_path).parent_path() / path).lexically_normal();
}

// How many names one material tries when other processes keep creating them first.
constexpr int kImportNameTries = 1000;

}  // namespace

bool parse_export_format(std::string_view text, ExportFormat& out) {
    if (text == "mtl") out = ExportFormat::Mtl;
    else if (text == "glsl") out = ExportFormat::Glsl;
    else if (text == "threejs") out = ExportFormat::Threejs;
    else return false;
    return true;
}

ExportResult export_mtl(const std::string& name, const Material& m, Encoding colours) {
    ExportResult r;
    const bool srgb = colours == Encoding::Srgb;
    const auto colour = [&](const glm::vec3& c) {
        if (!srgb) return triple(c);
        const auto encoded = [](float v) { return float(linear_to_srgb(double(v))); };
        return triple(glm::vec3(encoded(c.x), encoded(c.y), encoded(c.z)));
    };
    std::ostringstream out;
    out << "# phonglab material \"" << comment_name(name) << "\" ("
        << (srgb ? "sRGB-encoded colours, as three.js's MTLLoader reads them" : "linear RGB") << ")\n"
        << "newmtl " << identifier(name, false) << '\n'
        << "Ka " << colour(m.ambient) << '\n'
        << "Kd " << colour(m.diffuse) << '\n'
        << "Ks " << colour(m.specular) << '\n'
        << "Ke " << colour(m.emissive) << '\n'
        << "Ns " << number(m.shininess) << '\n'
        << "d 1\n"
        << "illum 2\n";
    if (!m.diffuse_texture.empty()) {
        out << "map_Kd " << m.diffuse_texture << '\n';
        if (m.texture_ambient) out << "map_Ka " << m.diffuse_texture << '\n';
    }
    if (m.shininess > 1000.0f) {
        r.warnings.push_back("Ns " + number(m.shininess) + " is above MTL's usual 0-1000 range; "
                             "some readers clamp it");
    }
    r.text = out.str();
    return r;
}

ExportResult export_glsl(const std::string& name, const Material& m) {
    const std::string id = identifier(name, true);
    std::ostringstream out;
    out << "// phonglab material \"" << comment_name(name) << "\": linear RGB, for\n"
        << "//   I = max(n.l,0) s_d*m_d + max(r.v,0)^sh s_s*m_s + s_a*m_a + m_e\n"
        << "// GLSL:\n"
        << "struct Material {\n    vec3 ambient;\n    vec3 diffuse;\n    vec3 specular;\n"
        << "    vec3 emissive;\n    float shininess;\n};\n"
        << "const Material " << id << " = Material(\n"
        << "    vec3(" << literals(m.ambient, "") << "),\n"
        << "    vec3(" << literals(m.diffuse, "") << "),\n"
        << "    vec3(" << literals(m.specular, "") << "),\n"
        << "    vec3(" << literals(m.emissive, "") << "),\n"
        << "    " << literal(m.shininess, "") << ");\n\n"
        << "// C++ (glm), the same values, e.g. for glUniform3fv:\n"
        << "// struct Material { glm::vec3 ambient, diffuse, specular, emissive; float shininess; };\n"
        << "// const Material " << id << "{{" << literals(m.ambient, "f") << "}, {"
        << literals(m.diffuse, "f") << "}, {" << literals(m.specular, "f") << "}, {"
        << literals(m.emissive, "f") << "}, " << literal(m.shininess, "f") << "};\n";
    ExportResult r{out.str(), {}};
    if (!m.diffuse_texture.empty()) r.warnings.push_back("the diffuse texture is not carried by a GLSL snippet");
    return r;
}

ExportResult export_threejs(const std::string& name, const Material& m) {
    ExportResult r;
    const float emissive_intensity = std::max(1.0f, max_component(m.emissive));
    const glm::vec3 emissive = m.emissive / emissive_intensity;
    for (const auto& [label, colour] : {std::pair{"m_d (color)", m.diffuse}, std::pair{"m_s (specular)", m.specular}}) {
        if (max_component(colour) > 1.0f) {
            r.warnings.push_back(std::string(label) + " has components above 1; three.js colours clamp them");
        }
    }
    if (max_component(m.ambient) > 0.0f) {
        r.warnings.push_back("m_a (material ambient) has no MeshPhongMaterial counterpart: "
                             "three.js lights ambient with the diffuse colour");
    }
    if (!m.diffuse_texture.empty()) {
        r.warnings.push_back("the diffuse texture is not carried (three.js JSON holds textures as images of its own)");
    }
    std::ostringstream out;
    char hex[3][16];
    std::snprintf(hex[0], sizeof hex[0], "%d", srgb_hex(m.diffuse));
    std::snprintf(hex[1], sizeof hex[1], "%d", srgb_hex(m.specular));
    std::snprintf(hex[2], sizeof hex[2], "%d", srgb_hex(emissive));
    std::string escaped;
    for (char c : name) {
        if (c == '"' || c == '\\') escaped += '\\';
        if (static_cast<unsigned char>(c) >= 0x20) escaped += c;
    }
    out << "{\n"
        << "  \"type\": \"MeshPhongMaterial\",\n"
        << "  \"name\": \"" << escaped << "\",\n"
        << "  \"color\": " << hex[0] << ",\n"
        << "  \"specular\": " << hex[1] << ",\n"
        << "  \"shininess\": " << number(m.shininess) << ",\n"
        << "  \"emissive\": " << hex[2] << ",\n"
        << "  \"emissiveIntensity\": " << number(emissive_intensity) << "\n"
        << "}\n";
    r.text = out.str();
    return r;
}

ExportResult export_material(ExportFormat format, const std::string& name, const Material& material,
                             Encoding mtl_colours) {
    switch (format) {
        case ExportFormat::Mtl: return export_mtl(name, material, mtl_colours);
        case ExportFormat::Glsl: return export_glsl(name, material);
        case ExportFormat::Threejs: return export_threejs(name, material);
    }
    return {};
}

Result<ImportReport> import_mtl(const MtlImport& mtl, const std::filesystem::path& mtl_path,
                                const std::filesystem::path& folder, bool replace_existing) {
    // Every name first: a clash inside the MTL, an existing file or the MTL itself is settled
    // before anything is written.
    std::set<std::string> taken;
    std::vector<PlannedFile> plan;
    for (const MtlMaterial& m : mtl.materials) {
        PlannedFile planned;
        planned.stem = sanitize_file_name(m.name);
        take_next_free_name(planned, folder, replace_existing, taken);
        const std::filesystem::path& path = planned.file.path;
        if (replace_existing && something_at(path) && same_file(path, mtl_path)) {
            return Error{detail::message_label(path.string()) +
                         ": is the MTL file being imported; not replaced (nothing written)"};
        }
        plan.push_back(std::move(planned));
    }
    // Without `replace_existing` each file is created, never replaced: a file that another
    // process makes at the chosen name before the save publishes (Replace::Never) is left as
    // it is, and the material takes the next free number.
    const Replace replace = replace_existing ? Replace::Allowed : Replace::Never;
    ImportReport report;
    for (std::size_t i = 0; i < mtl.materials.size(); ++i) {
        const MtlMaterial& m = mtl.materials[i];
        PlannedFile& planned = plan[i];
        Preset preset;
        preset.name = m.name;
        preset.scene.material = m.material;
        if (!m.material.diffuse_texture.empty()) {
            std::string& texture = preset.scene.material.diffuse_texture;
            std::filesystem::path file = texture_beside(mtl_path, texture);
            std::error_code ec;
            // An MTL written on Windows may spell its file in another case: the preset names the file.
            if (!std::filesystem::exists(file, ec)) {
                if (const std::optional<std::filesystem::path> found = find_in_another_case(file)) {
                    report.warnings.push_back(m.origin + ": newmtl \"" + printable_field(m.name) + "\": map_Kd: " +
                                              printable_field(file.filename().string()) + " is " +
                                              detail::message_label(found->string()) +
                                              " (the MTL spells it in another case); the preset names that file");
                    file = *found;
                }
            }
            texture = path_from_folder(folder, file);
            if (!std::filesystem::is_regular_file(file, ec)) {
                report.warnings.push_back(m.origin + ": newmtl \"" + printable_field(m.name) + "\": map_Kd: " +
                                          detail::message_label(file.string()) +
                                          ": no such file; the preset names it all the same");
            }
        }
        planned.file.replaced = replace_existing && something_at(planned.file.path);
        preset.sections = {false, false};  // a material alone: light and view stay the user's
        Result<void, SaveError> saved = save_preset(planned.file.path, preset, replace);
        for (int tries = 1; !saved.ok() && saved.error().exists && tries < kImportNameTries;
             ++tries) {
            if (planned.file.kept.empty()) planned.file.kept = planned.file.path;
            ++planned.number;
            take_next_free_name(planned, folder, false, taken);
            saved = save_preset(planned.file.path, preset, replace);
        }
        if (!saved.ok()) {
            report.errors.push_back(m.origin + ": newmtl \"" + printable_field(m.name) + "\": " +
                                    saved.error().message);
            continue;
        }
        report.written.push_back(planned.file);
    }
    return report;
}

std::string path_from_folder(const std::filesystem::path& folder, const std::filesystem::path& file) {
    const std::filesystem::path absolute = std::filesystem::absolute(file).lexically_normal();
    const std::filesystem::path relative = absolute.lexically_relative(std::filesystem::absolute(folder).lexically_normal());
    return relative.empty() ? absolute.string() : relative.string();
}

std::string describe_kept(const ImportedFile& file) {
    return detail::message_label(file.kept.string()) + " exists; wrote " + detail::message_label(file.path.string());
}

}  // namespace phonglab

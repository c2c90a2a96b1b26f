#include "presets/preset_export.hpp"

#include "presets/json_position_index.hpp"
#include "presets/preset_detail.hpp"
#include "core/support/file_read.hpp"
#include "core/support/number_text.hpp"
#include "core/scene/params.hpp"
#include "core/support/utf8.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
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
// colours as sRGB and converts them to linear, so encode with the sRGB transfer function.
int srgb_hex(const glm::vec3& linear) {
    const auto channel = [](float c) {
        const double v = std::clamp(double(c), 0.0, 1.0);
        const double e = v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1.0 / 2.4) - 0.055;
        return int(std::lround(e * 255.0));
    };
    return (channel(linear.x) << 16) | (channel(linear.y) << 8) | channel(linear.z);
}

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

ExportResult export_mtl(const std::string& name, const Material& m) {
    ExportResult r;
    std::ostringstream out;
    out << "# phonglab material \"" << comment_name(name) << "\" (linear RGB)\n"
        << "newmtl " << identifier(name, false) << '\n'
        << "Ka " << triple(m.ambient) << '\n'
        << "Kd " << triple(m.diffuse) << '\n'
        << "Ks " << triple(m.specular) << '\n'
        << "Ke " << triple(m.emissive) << '\n'
        << "Ns " << number(m.shininess) << '\n'
        << "d 1\n"
        << "illum 2\n";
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
    return {out.str(), {}};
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

ExportResult export_material(ExportFormat format, const std::string& name, const Material& material) {
    switch (format) {
        case ExportFormat::Mtl: return export_mtl(name, material);
        case ExportFormat::Glsl: return export_glsl(name, material);
        case ExportFormat::Threejs: return export_threejs(name, material);
    }
    return {};
}

namespace {

// Text an MTL reader can take: not UTF-16 or UTF-32, no NUL byte.
Status check_mtl_text(std::string_view text, const std::string& file_label) {
    if (const auto encoding = detail::wide_encoding(text)) {
        return Error{file_label + ": the file is " + std::string(*encoding) +
                     "; MTL files must be UTF-8"};
    }
    if (const auto nul = text.find('\0'); nul != std::string_view::npos) {
        return Error{file_label + ":" + detail::line_column(text, nul) +
                     ": a NUL byte; MTL files must be UTF-8 text without NUL bytes"};
    }
    return {};
}

// One statement of an MTL file: its keyword, the words after it up to a trailing comment, and
// the whole rest of the line (a newmtl's name, which may hold '#': "newmtl Material #25").
struct MtlStatement {
    int line = 0;
    std::string keyword;
    std::vector<std::string> args;
    std::string rest;
};

// The statement on `line` (without its end); false for a blank line or a comment (a line whose
// first non-blank character is '#'). A word that starts with '#' ends the statement's words.
bool split_mtl_line(std::string line, int number, MtlStatement& out) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const auto first = line.find_first_not_of(" \t");
    if (first == std::string::npos || line[first] == '#') return false;
    std::istringstream words(line);
    out.line = number;
    out.args.clear();
    words >> out.keyword;
    const auto after = line.find_first_not_of(" \t", line.find(out.keyword, first) + out.keyword.size());
    out.rest = after == std::string::npos ? std::string() : line.substr(after);
    out.rest.erase(out.rest.find_last_not_of(" \t") + 1);
    for (std::string w; words >> w && w[0] != '#';) out.args.push_back(w);
    return true;
}

// Reads an MTL file's statements, in order, into the materials they describe. Lenient, as the
// readers real files are written for (tinyobjloader, assimp): a statement phonglab cannot use or
// read is a warning and is skipped, a value outside phonglab's range is clamped into it with a
// warning; only the file as a whole (no material at all) is an error.
class MtlReader {
public:
    explicit MtlReader(std::string file_label) : file_label_(std::move(file_label)) {}

    void read(const MtlStatement& statement) {
        statement_ = &statement;
        if (statement.keyword == "newmtl") return new_material();
        if (!in_material_) {
            if (!warned_outside_) {
                warn(result_.materials.empty() ? "\"" + printable_field(statement.keyword) +
                                                     "\" before any newmtl, ignored (and any more up to the first newmtl)"
                                               : "\"" + printable_field(statement.keyword) +
                                                     "\" in a material without a name, ignored (and the rest of it)");
                warned_outside_ = true;
            }
            return;
        }
        Material& m = result_.materials.back().material;
        const std::string& keyword = statement.keyword;
        if (keyword == "Ka") return colour(ParamId::MaterialAmbient, m.ambient);
        if (keyword == "Kd") return colour(ParamId::MaterialDiffuse, m.diffuse);
        if (keyword == "Ks") return colour(ParamId::MaterialSpecular, m.specular);
        if (keyword == "Ke") return colour(ParamId::MaterialEmissive, m.emissive);
        if (keyword == "Ns") return shininess(m.shininess, result_.materials.back().has_shininess);
        if (keyword == "d" || keyword == "Tr") return opacity();
        if (keyword == "illum") return illumination();
        warn("\"" + printable_field(keyword) + "\" is not used by phonglab, ignored");
    }

    // What was read; an error when it holds no material.
    Result<MtlImport> finish() && {
        if (result_.materials.empty()) return Error{file_label_ + ": no newmtl in the file"};
        for (const MtlMaterial& m : result_.materials) {
            if (m.material.shininess != 0.0f || m.material.specular == glm::vec3(0.0f)) continue;
            if (result_.warnings.size() >= kMaxMtlWarnings) {
                ++unshown_warnings_;
                continue;
            }
            result_.warnings.push_back(m.origin + ": newmtl \"" + printable_field(m.name) + "\": Ks without " +
                                       (m.has_shininess ? "a shininess (Ns 0)" : "Ns") +
                                       ": shininess 0, the highlight covers the whole lit side");
        }
        if (unshown_warnings_ > 0) {
            result_.warnings.push_back(file_label_ + ": " + std::to_string(unshown_warnings_) + " more warnings not shown");
        }
        return std::move(result_);
    }

private:
    std::string where() const {
        return file_label_ + ":" + std::to_string(statement_->line) + ": ";
    }
    // Warnings are kept up to kMaxMtlWarnings (a hostile file of 64 MiB of bad lines would
    // otherwise hold a warning a line); the rest are counted, and said in one last line.
    void warn(const std::string& what) {
        if (result_.warnings.size() < kMaxMtlWarnings) {
            result_.warnings.push_back(where() + what);
        } else {
            ++unshown_warnings_;
        }
    }

    // newmtl NAME (the rest of the line): a new material, black and matte until its statements
    // say otherwise.
    void new_material() {
        warned_outside_ = false;
        in_material_ = !statement_->rest.empty();
        if (!in_material_) return warn("newmtl without a name, ignored with its statements");
        MtlMaterial m{statement_->rest, Material{}, file_label_ + ":" + std::to_string(statement_->line)};
        Material& black = m.material;
        black.ambient = black.diffuse = black.specular = black.emissive = glm::vec3(0.0f);
        black.shininess = 0.0f;
        result_.materials.push_back(std::move(m));
    }

    // The statement's numbers: `count` of them, or for a colour (count 3) one (a grey: "Kd 0.5")
    // or four (RGBA: the fourth ignored). A leading '+' is allowed; options before the numbers
    // ("d -halo 0.5") are skipped. An error says why the statement is skipped.
    Result<std::vector<double>> numbers(std::size_t count) const {
        const std::string& keyword = statement_->keyword;
        std::vector<std::string> args = statement_->args;
        while (!args.empty() && args[0].size() > 1 && args[0][0] == '-' && std::isalpha(static_cast<unsigned char>(args[0][1]))) {
            args.erase(args.begin());
        }
        if (!args.empty() && (args[0] == "spectral" || args[0] == "xyz")) {
            return Error{keyword + ": only RGB values are read, got \"" + args[0] + "\""};
        }
        if (count == 3 && args.size() == 4) args.pop_back();
        if (args.size() != count && !(count == 3 && args.size() == 1)) {
            return Error{keyword + ": expected " + std::to_string(count) + " number(s), got " + std::to_string(args.size())};
        }
        std::vector<double> out;
        for (const std::string& a : args) {
            const std::string_view digits = a.starts_with('+') ? std::string_view(a).substr(1) : std::string_view(a);
            double v = 0;
            const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), v);
            if (digits.empty() || ec != std::errc{} || end != digits.data() + digits.size() || !std::isfinite(v)) {
                return Error{keyword + ": not a number: \"" + printable_field(a) + "\""};
            }
            out.push_back(v);
        }
        if (out.size() == 1 && count == 3) out.assign(3, out[0]);
        return out;
    }

    // A value in the parameter's range, or clamped into it with a warning.
    double clamped(const ParamSpec& spec, double value, const std::string& what) {
        const double in_range = std::clamp(value, spec.min, spec.max);
        if (in_range != value) {
            warn(what + ": " + exact_decimal(value) + " is outside [" + exact_decimal(spec.min) + ", " +
                 exact_decimal(spec.max) + "], read as " + exact_decimal(in_range));
        }
        return in_range;
    }

    void colour(ParamId id, glm::vec3& target) {
        const Result<std::vector<double>> v = numbers(3);
        if (!v.ok()) return warn(v.error().message + "; the statement is ignored");
        const ParamSpec& spec = param_spec(id);
        glm::dvec3 c;
        for (int i = 0; i < 3; ++i) {
            c[i] = clamped(spec, (*v)[std::size_t(i)], statement_->keyword + " component [" + std::to_string(i) + "]");
        }
        target = glm::vec3(c);
    }

    void shininess(float& target, bool& given) {
        const Result<std::vector<double>> v = numbers(1);
        if (!v.ok()) return warn(v.error().message + "; the statement is ignored");
        target = float(clamped(param_spec(ParamId::Shininess), (*v)[0], "Ns"));
        given = true;
    }

    // d (opacity) or Tr (transparency): read, and a warning when not opaque.
    void opacity() {
        const Result<std::vector<double>> v = numbers(1);
        if (!v.ok()) return warn(v.error().message + "; the statement is ignored");
        const double opacity = statement_->keyword == "d" ? (*v)[0] : 1.0 - (*v)[0];
        if (opacity < 1.0) warn("transparency is not modelled; the material is opaque");
    }

    // illum: every model is read as 2, with a warning for the others.
    void illumination() {
        const Result<std::vector<double>> v = numbers(1);
        if (!v.ok()) return warn(v.error().message + "; the statement is ignored");
        if ((*v)[0] != 2.0) {
            warn("illum " + printable_field(statement_->args[0]) + " read as illum 2 (Phong with highlights)");
        }
    }

    std::string file_label_;
    MtlImport result_;
    const MtlStatement* statement_ = nullptr;  // the one being read
    bool in_material_ = false;     // a named newmtl is open
    bool warned_outside_ = false;  // statements outside a material have been warned about
    std::size_t unshown_warnings_ = 0;
};

}  // namespace

Result<MtlImport> parse_mtl(std::string_view text, const std::string& name_of_file) {
    const std::string file_label = detail::message_label(name_of_file);
    if (const Status usable = check_mtl_text(text, file_label); !usable.ok()) return usable.error();
    if (text.starts_with("\xEF\xBB\xBF")) text.remove_prefix(3);  // UTF-8's byte order mark
    MtlReader reader{file_label};
    std::istringstream in{std::string(text)};
    std::string line;
    MtlStatement statement;
    for (int number = 1; std::getline(in, line); ++number) {
        if (split_mtl_line(line, number, statement)) reader.read(statement);
    }
    return std::move(reader).finish();
}

Result<MtlImport> load_mtl(const std::filesystem::path& path) {
    Result<std::string> file = read_regular_file(path, kMaxMtlBytes, "MTL files");
    if (!file) return Error{detail::message_label(path.string()) + ": " + file.error().message};
    return parse_mtl(*file, path.string());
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

std::string describe_kept(const ImportedFile& file) {
    return detail::message_label(file.kept.string()) + " exists; wrote " + detail::message_label(file.path.string());
}

}  // namespace phonglab

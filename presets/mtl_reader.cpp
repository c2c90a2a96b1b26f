#include "presets/mtl_reader.hpp"

#include "presets/json_position_index.hpp"
#include "presets/preset_detail.hpp"
#include "core/imaging/srgb.hpp"
#include "core/scene/params.hpp"
#include "core/support/file_read.hpp"
#include "core/support/number_text.hpp"
#include "core/support/utf8.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <optional>
#include <sstream>
#include <utility>

namespace phonglab {
namespace {

// One statement of an MTL file: its keyword, the words after it up to a trailing comment, and
// the whole rest of the line (a newmtl's name or a map's path, which may hold '#':
// "newmtl Material #25").
struct MtlStatement {
    int line = 0;
    std::string keyword;
    std::vector<std::string> args;
    std::string rest;
};

// The statement on `line` (without its end); false for a blank line or a comment (a line whose
// first non-blank character is '#'). A word that starts with '#' ends the statement's words.
bool split_mtl_line(std::string line, int number, MtlStatement& out) {
    // The blanks the words are split at (an istream's): a "\r\t" line end is no part of a path.
    constexpr const char* kBlanks = " \t\r\v\f";
    const auto first = line.find_first_not_of(kBlanks);
    if (first == std::string::npos || line[first] == '#') return false;
    std::istringstream words(line);
    out.line = number;
    out.args.clear();
    words >> out.keyword;
    const auto after = line.find_first_not_of(kBlanks, line.find(out.keyword, first) + out.keyword.size());
    out.rest = after == std::string::npos ? std::string() : line.substr(after);
    out.rest.erase(out.rest.find_last_not_of(kBlanks) + 1);
    for (std::string w; words >> w && w[0] != '#';) out.args.push_back(w);
    return true;
}

// A number as MTL files write it: a whole word, an optional leading '+', finite.
std::optional<double> mtl_number(std::string_view word) {
    if (word.starts_with('+')) word.remove_prefix(1);
    double v = 0;
    const auto [end, ec] = std::from_chars(word.data(), word.data() + word.size(), v);
    if (word.empty() || ec != std::errc{} || end != word.data() + word.size() || !std::isfinite(v)) return std::nullopt;
    return v;
}

// The keywords of texture maps (the MTL spec's and the PBR extension's), map_Kd aside.
bool is_map_keyword(const std::string& keyword) {
    return keyword.starts_with("map_") || keyword == "bump" || keyword == "disp" || keyword == "decal" ||
           keyword == "refl" || keyword == "norm";
}

// A map statement's options and its path: the words from the first one that is not an option
// (or an option's argument) to the end of the line. The spec's options and how many arguments
// each takes (-o, -s and -t take one to three numbers).
struct MapStatement {
    std::vector<std::string> options;  // "-s 2 2 1", as written
    std::string path;
};
MapStatement split_map_statement(const std::string& rest) {
    static const std::map<std::string, int> kArguments = {
        {"-blendu", 1}, {"-blendv", 1}, {"-cc", 1},    {"-clamp", 1}, {"-bm", 1},   {"-boost", 1},
        {"-texres", 1}, {"-imfchan", 1}, {"-type", 1}, {"-mm", 2},    {"-o", -3},   {"-s", -3},
        {"-t", -3}};
    MapStatement out;
    std::size_t at = 0;
    // Words end at the blanks split_mtl_line splits at (a CR or form feed between words too), so
    // that a path reads back the same from the line export_mtl writes.
    constexpr const char* kBlanks = " \t\r\v\f";
    const auto next_word = [&](std::size_t from, std::size_t& end) {
        const std::size_t begin = rest.find_first_not_of(kBlanks, from);
        if (begin == std::string::npos) return std::string::npos;
        end = rest.find_first_of(kBlanks, begin);
        if (end == std::string::npos) end = rest.size();
        return begin;
    };
    for (;;) {
        std::size_t end = 0;
        const std::size_t begin = next_word(at, end);
        if (begin == std::string::npos) return out;
        const auto option = kArguments.find(rest.substr(begin, end - begin));
        if (option == kArguments.end()) {
            out.path = rest.substr(begin);
            return out;
        }
        std::string written = option->first;
        const int count = option->second;
        at = end;
        for (int i = 0; i < std::abs(count); ++i) {
            std::size_t arg_end = 0;
            const std::size_t arg = next_word(at, arg_end);
            if (arg == std::string::npos) break;
            const std::string word = rest.substr(arg, arg_end - arg);
            if (count < 0 && i > 0 && !mtl_number(word)) break;  // -s 2 wood.png: one number
            written += " " + word;
            at = arg_end;
        }
        out.options.push_back(std::move(written));
    }
}

// Whether a map option leaves the picture as phonglab draws it: blending, clamping off, the
// channel and type hints, and colour correction do not change an RGB diffuse map's texels.
bool option_is_harmless(const std::string& option) {
    return option.starts_with("-blendu ") || option.starts_with("-blendv ") || option == "-clamp off" ||
           option.starts_with("-imfchan ") || option.starts_with("-type ") || option.starts_with("-cc ") ||
           option.starts_with("-texres ") || option == "-bm 1" || option == "-boost 0" ||
           option == "-o 0 0 0" || option == "-o 0 0" || option == "-o 0" || option == "-s 1 1 1" ||
           option == "-s 1 1" || option == "-s 1" || option == "-mm 0 1";
}

// Reads an MTL file's statements, in order, into the materials they describe. Lenient, as the
// readers real files are written for (tinyobjloader, assimp): a statement phonglab cannot use or
// read is a warning and is skipped, a value outside phonglab's range is clamped into it with a
// warning; only the file as a whole (no material at all) is an error.
class MtlReader {
public:
    MtlReader(std::string file_label, Encoding colours) : file_label_(std::move(file_label)), colours_(colours) {}

    void read(const MtlStatement& statement) {
        statement_ = &statement;
        if (statement.keyword == "newmtl") return new_material();
        if (!in_material_) {
            if (!warned_outside_) {
                warn("outside a material",
                     result_.materials.empty()
                         ? "\"" + printable_field(statement.keyword) +
                               "\" before any newmtl, ignored (and any more up to the first newmtl)"
                         : "\"" + printable_field(statement.keyword) +
                               "\" in a material without a name, ignored (and the rest of it)");
                warned_outside_ = true;
            }
            return;
        }
        MtlMaterial& current = result_.materials.back();
        Material& m = current.material;
        const std::string& keyword = statement.keyword;
        current.last_line = statement.line;
        if (keyword == "Ka" || keyword == "Kd" || keyword == "Ks" || keyword == "Ke" || keyword == "Ns") {
            current.statement_lines[keyword] = statement.line;
        }
        if (keyword == "Ka") return colour(ParamId::MaterialAmbient, m.ambient);
        if (keyword == "Kd") return colour(ParamId::MaterialDiffuse, m.diffuse);
        if (keyword == "Ks") return colour(ParamId::MaterialSpecular, m.specular);
        if (keyword == "Ke") return colour(ParamId::MaterialEmissive, m.emissive);
        if (keyword == "Ns") return shininess(m.shininess, current.has_shininess);
        if (keyword == "d" || keyword == "Tr") return opacity();
        if (keyword == "illum") return illumination();
        if (keyword == "map_Kd") return diffuse_map(m.diffuse_texture);
        if (keyword == "map_Ka") {
            ambient_maps_.push_back({result_.materials.size() - 1, map_path(split_map_statement(statement.rest)), where()});
            return;
        }
        unused(keyword, is_map_keyword(keyword) ? "unused map" : "unused statement");
    }

    // What was read; an error when it holds no material.
    Result<MtlImport> finish() && {
        if (result_.materials.empty()) return Error{file_label_ + ": no newmtl in the file"};
        for (const AmbientMap& map : ambient_maps_) {
            Material& m = result_.materials[map.material].material;
            if (!m.diffuse_texture.empty() && map.path == m.diffuse_texture) {
                m.texture_ambient = true;
            } else {
                unused("map_Ka", "unused map", map.origin);
            }
        }
        for (MtlMaterial& m : result_.materials) check_material(m);
        for (const auto& [keyword, first] : unused_) {
            if (first.count > 1 && first.warning < result_.warnings.size()) {
                result_.warnings[first.warning] += " (" + std::to_string(first.count) + " statements in the file)";
            }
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
    void warn_at(const std::string& origin, const char* kind, const std::string& what) {
        ++result_.warnings_by_kind[kind];
        if (result_.warnings.size() < kMaxMtlWarnings) {
            result_.warnings.push_back(origin + what);
        } else {
            ++unshown_warnings_;
        }
    }
    void warn(const char* kind, const std::string& what) { warn_at(where(), kind, what); }

    // A keyword phonglab does not model: one warning for the file, at its first statement,
    // which finish() gives the count.
    void unused(const std::string& keyword, const char* kind) { unused(keyword, kind, where()); }
    void unused(const std::string& keyword, const char* kind, const std::string& origin) {
        Unused& seen = unused_[keyword];
        if (seen.count++ > 0) return;
        seen.warning = result_.warnings.size();
        warn_at(origin, kind, "\"" + printable_field(keyword) + "\" is not used by phonglab, ignored");
    }

    // A name as a preset holds it: UTF-8, or read as Windows-1252 with a warning.
    std::string utf8_name(const std::string& name, const char* what) {
        if (is_valid_utf8(name)) return name;
        std::string transcoded = windows1252_to_utf8(name);
        warn("not UTF-8", std::string(what) + " \"" + printable_field(name) + "\" is not UTF-8: read as Windows-1252, \"" +
                              printable_field(transcoded) + "\"");
        return transcoded;
    }

    // newmtl NAME (the rest of the line): a new material, black and matte until its statements
    // say otherwise.
    void new_material() {
        warned_outside_ = false;
        in_material_ = !statement_->rest.empty();
        if (!in_material_) return warn("outside a material", "newmtl without a name, ignored with its statements");
        MtlMaterial m;
        m.name = utf8_name(statement_->rest, "newmtl");
        m.origin = file_label_ + ":" + std::to_string(statement_->line);
        m.last_line = statement_->line;
        Material& black = m.material;
        black.ambient = black.diffuse = black.specular = black.emissive = glm::vec3(0.0f);
        black.shininess = 0.0f;
        result_.materials.push_back(std::move(m));
    }

    // What finish() checks of each material once all of it is read.
    void check_material(MtlMaterial& mtl) {
        Material& m = mtl.material;
        const std::string named = ": newmtl \"" + printable_field(mtl.name) + "\": ";
        if (!m.diffuse_texture.empty() && m.diffuse == glm::vec3(0.0f)) {
            warn_at(mtl.origin, "texture",
                    named + (mtl.has_diffuse ? "Kd is black" : "no Kd") +
                        " with a map_Kd: read as Kd 1 1 1, so that the texture's colour shows");
            m.diffuse = glm::vec3(1.0f);
        }
        if (m.shininess == 0.0f && m.specular != glm::vec3(0.0f)) {
            warn_at(mtl.origin, "Ks without Ns",
                    named + "Ks without " + (mtl.has_shininess ? "a shininess (Ns 0)" : "Ns") +
                        ": shininess 0, the highlight covers the whole lit side");
        }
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
            const std::optional<double> v = mtl_number(a);
            if (!v) return Error{keyword + ": not a number: \"" + printable_field(a) + "\""};
            out.push_back(*v);
        }
        if (out.size() == 1 && count == 3) out.assign(3, out[0]);
        return out;
    }

    // A value in the parameter's range, or clamped into it with a warning.
    double clamped(const ParamSpec& spec, double value, const std::string& what) {
        const double in_range = std::clamp(value, spec.min, spec.max);
        if (in_range != value) {
            warn("clamped value", what + ": " + exact_decimal(value) + " is outside [" + exact_decimal(spec.min) + ", " +
                                      exact_decimal(spec.max) + "], read as " + exact_decimal(in_range));
        }
        return in_range;
    }

    void colour(ParamId id, glm::vec3& target) {
        const Result<std::vector<double>> v = numbers(3);
        if (!v.ok()) return warn("unreadable value", v.error().message + "; the statement is ignored");
        const ParamSpec& spec = param_spec(id);
        glm::dvec3 c;
        for (int i = 0; i < 3; ++i) {
            const double written = (*v)[std::size_t(i)];
            std::string what = statement_->keyword + " component [" + std::to_string(i) + "]";
            double value = written;
            if (colours_ == Encoding::Srgb) {
                value = srgb_to_linear(written);
                what += " (sRGB " + exact_decimal(written) + ", linear)";
            }
            c[i] = clamped(spec, value, what);
        }
        target = glm::vec3(c);
        if (statement_->keyword == "Kd") result_.materials.back().has_diffuse = true;
    }

    void shininess(float& target, bool& given) {
        const Result<std::vector<double>> v = numbers(1);
        if (!v.ok()) return warn("unreadable value", v.error().message + "; the statement is ignored");
        target = float(clamped(param_spec(ParamId::Shininess), (*v)[0], "Ns"));
        given = true;
    }

    // d (opacity) or Tr (transparency): read, and a warning when not opaque.
    void opacity() {
        const Result<std::vector<double>> v = numbers(1);
        if (!v.ok()) return warn("unreadable value", v.error().message + "; the statement is ignored");
        const double opacity = statement_->keyword == "d" ? (*v)[0] : 1.0 - (*v)[0];
        if (opacity < 1.0) warn("transparency", "transparency is not modelled; the material is opaque");
    }

    // illum: every model is read as 2, with a warning for the others.
    void illumination() {
        const Result<std::vector<double>> v = numbers(1);
        if (!v.ok()) return warn("unreadable value", v.error().message + "; the statement is ignored");
        if ((*v)[0] != 2.0) {
            warn("illum", "illum " + printable_field(statement_->args[0]) + " read as illum 2 (Phong with highlights)");
        }
    }

    // A map's path as a preset holds it: UTF-8, '\' (Windows exporters) read as '/'.
    std::string map_path(const MapStatement& map) {
        std::string path = utf8_name(map.path, (statement_->keyword + " path").c_str());
        std::replace(path.begin(), path.end(), '\\', '/');
        return path;
    }

    // map_Kd [options] PATH: the material's diffuse texture.
    void diffuse_map(std::string& target) {
        const MapStatement map = split_map_statement(statement_->rest);
        if (map.path.empty()) return warn("texture", "map_Kd without a file name; the statement is ignored");
        for (const std::string& option : map.options) {
            if (!option_is_harmless(option)) {
                warn("texture", "map_Kd: option \"" + printable_field(option) + "\" is not modelled, ignored");
            }
        }
        target = map_path(map);
    }

    struct Unused {
        std::size_t count = 0;
        std::size_t warning = 0;  // index of its warning in result_.warnings
    };
    // A map_Ka, settled once the material's map_Kd is known (it may come after).
    struct AmbientMap {
        std::size_t material = 0;
        std::string path;
        std::string origin;  // "<file>:<line>: "
    };

    std::string file_label_;
    Encoding colours_;
    MtlImport result_;
    const MtlStatement* statement_ = nullptr;  // the one being read
    bool in_material_ = false;     // a named newmtl is open
    bool warned_outside_ = false;  // statements outside a material have been warned about
    std::size_t unshown_warnings_ = 0;
    std::map<std::string, Unused> unused_;                         // by keyword
    std::vector<AmbientMap> ambient_maps_;
};

}  // namespace

Result<MtlImport> parse_mtl(std::string_view text, const std::string& name_of_file, Encoding colours) {
    const std::string file_label = detail::message_label(name_of_file);
    if (const Status usable = detail::check_text_encoding(text, file_label, "MTL files"); !usable.ok()) return usable.error();
    if (text.starts_with("\xEF\xBB\xBF")) text.remove_prefix(3);  // UTF-8's byte order mark
    MtlReader reader{file_label, colours};
    std::istringstream in{std::string(text)};
    std::string line;
    MtlStatement statement;
    for (int number = 1; std::getline(in, line); ++number) {
        if (split_mtl_line(line, number, statement)) reader.read(statement);
    }
    return std::move(reader).finish();
}

Result<MtlImport> load_mtl(const std::filesystem::path& path, Encoding colours) {
    Result<std::string> file = read_regular_file(path, kMaxMtlBytes, "MTL files");
    if (!file) return Error{detail::message_label(path.string()) + ": " + file.error().message};
    return parse_mtl(*file, path.string(), colours);
}

std::string describe_warning_kinds(const std::map<std::string, std::size_t>& counts) {
    std::vector<std::pair<std::string, std::size_t>> sorted(counts.begin(), counts.end());
    std::stable_sort(sorted.begin(), sorted.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
    std::string out;
    for (const auto& [kind, count] : sorted) {
        if (!out.empty()) out += ", ";
        out += std::to_string(count) + " " + kind;
    }
    return out;
}

}  // namespace phonglab

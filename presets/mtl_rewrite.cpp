#include "presets/mtl_rewrite.hpp"

#include "core/imaging/srgb.hpp"
#include "core/support/utf8.hpp"
#include "presets/mtl_reader.hpp"

#include <charconv>
#include <map>

namespace phonglab {
namespace {

// The file's lines, each with its end ("\n", "\r\n", or none for the last).
struct Line {
    std::string_view body;
    std::string_view end;
};
std::vector<Line> split_lines(std::string_view text) {
    std::vector<Line> lines;
    while (!text.empty()) {
        const std::size_t nl = text.find('\n');
        std::string_view line = text.substr(0, nl);
        std::string_view end = nl == std::string_view::npos ? std::string_view() : text.substr(nl, 1);
        if (line.ends_with('\r')) {
            line.remove_suffix(1);
            end = text.substr(line.size(), end.size() + 1);
        }
        lines.push_back({line, end});
        text.remove_prefix(std::min(text.size(), line.size() + end.size()));
    }
    return lines;
}

// A number as MTL readers take it: plain decimal digits, no exponent ("100000", "0.0001").
std::string fixed(double value, int decimals) {
    char text[400];
    const auto end = std::to_chars(text, text + sizeof text, value, std::chars_format::fixed, decimals).ptr;
    return std::string(text, end);
}

// The shortest number that parse_mtl reads back as `value`: the float's own shortest fixed
// decimal, or in sRGB the fewest decimals whose decoding rounds to it.
std::string mtl_value(float value, Encoding colours) {
    if (colours == Encoding::Linear) {
        char text[400];
        const auto end = std::to_chars(text, text + sizeof text, value, std::chars_format::fixed).ptr;
        return std::string(text, end);
    }
    const double encoded = linear_to_srgb(double(value));
    for (int decimals = 0; decimals < 60; ++decimals) {
        const std::string text = fixed(encoded, decimals);
        double read = 0;
        std::from_chars(text.data(), text.data() + text.size(), read);
        if (float(srgb_to_linear(read)) == value) return text;
    }
    return fixed(encoded, 60);
}

// The numbers a statement of `keyword` holds for the material: a colour's three or Ns's one.
std::string statement_values(const std::string& keyword, const Material& m, Encoding colours) {
    if (keyword == "Ns") return mtl_value(m.shininess, Encoding::Linear);
    const glm::vec3 c = keyword == "Ka" ? m.ambient : keyword == "Kd" ? m.diffuse : keyword == "Ks" ? m.specular : m.emissive;
    return mtl_value(c.x, colours) + " " + mtl_value(c.y, colours) + " " + mtl_value(c.z, colours);
}

bool same_value(const std::string& keyword, const Material& a, const Material& b) {
    if (keyword == "Ka") return a.ambient == b.ambient;
    if (keyword == "Kd") return a.diffuse == b.diffuse;
    if (keyword == "Ks") return a.specular == b.specular;
    if (keyword == "Ke") return a.emissive == b.emissive;
    return a.shininess == b.shininess;
}

constexpr std::string_view kBlanks = " \t\v\f";

// `line` with its numbers replaced by `values`: its indentation and keyword as written, a
// trailing comment (from a word that starts with '#') kept.
std::string rewritten(std::string_view line, const std::string& values) {
    const std::size_t keyword = line.find_first_not_of(kBlanks);
    const std::size_t keyword_end = line.find_first_of(kBlanks, keyword);
    std::string out(line.substr(0, keyword_end));
    out += " " + values;
    for (std::size_t at = keyword_end; at != std::string_view::npos && at < line.size();) {
        const std::size_t word = line.find_first_not_of(kBlanks, at);
        if (word == std::string_view::npos) break;
        if (line[word] == '#') {
            out += " ";
            out += line.substr(word);
            break;
        }
        at = line.find_first_of(kBlanks, word);
    }
    return out;
}

}  // namespace

Result<MtlRewrite> rewrite_mtl(std::string_view text, const std::string& file_label,
                               const std::vector<NamedMaterial>& edited, Encoding colours) {
    Result<MtlImport> read = parse_mtl(text, file_label, colours);
    if (!read) return read.error();
    std::map<std::string, const MtlMaterial*> first;  // by name, as a reader finds them
    for (const MtlMaterial& m : read->materials) first.emplace(m.name, &m);

    std::vector<Line> lines = split_lines(text);
    std::map<int, std::string> replaced;                  // line number -> its new body
    std::map<int, std::vector<std::string>> added_after;  // line number -> new lines after it
    MtlRewrite out;
    for (const NamedMaterial& named : edited) {
        const auto found = first.find(named.name);
        if (found == first.end()) {
            out.not_found.push_back(named.name);
            continue;
        }
        const MtlMaterial& as_read = *found->second;
        for (const std::string keyword : {"Ka", "Kd", "Ks", "Ke", "Ns"}) {
            if (same_value(keyword, named.material, as_read.material)) continue;
            const std::string values = statement_values(keyword, named.material, colours);
            const auto at = as_read.statement_lines.find(keyword);
            if (at != as_read.statement_lines.end()) {
                replaced[at->second] = rewritten(lines[std::size_t(at->second - 1)].body, values);
            } else {
                const std::string_view last = lines[std::size_t(as_read.last_line - 1)].body;
                const std::string indent(last.substr(0, std::min(last.size(), last.find_first_not_of(kBlanks))));
                added_after[as_read.last_line].push_back(indent + keyword + " " + values);
            }
            out.changed.push_back(keyword + " of \"" + printable_field(named.name) + "\"");
        }
    }
    for (std::size_t i = 0; i < lines.size(); ++i) {
        const int number = int(i) + 1;
        const auto r = replaced.find(number);
        if (r != replaced.end()) {
            out.text += r->second;
        } else {
            out.text += lines[i].body;
        }
        const auto a = added_after.find(number);
        // An added line ends as the one before it; after a last line without an end, the file's
        // first line end (or "\n") starts it.
        std::string_view end = lines[i].end;
        if (end.empty() && a != added_after.end()) {
            end = "\n";
            for (const Line& l : lines) {
                if (!l.end.empty()) {
                    end = l.end;
                    break;
                }
            }
            out.text += end;
            for (std::size_t k = 0; k < a->second.size(); ++k) {
                out.text += a->second[k];
                if (k + 1 < a->second.size()) out.text += end;
            }
            continue;
        }
        out.text += lines[i].end;
        if (a != added_after.end()) {
            for (const std::string& added : a->second) {
                out.text += added;
                out.text += end;
            }
        }
    }
    return out;
}

}  // namespace phonglab

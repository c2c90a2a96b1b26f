// Saving presets: the canonical text (serialize_preset), the atomic write (save_preset) and
// safe file names (sanitize_file_name).
#include "presets/preset_detail.hpp"
#include "presets/preset_io.hpp"
#include "core/support/atomic_file.hpp"
#include "core/support/number_text.hpp"
#include "core/support/utf8.hpp"
#include "core/scene/params.hpp"

#include <cerrno>
#include <charconv>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <vector>

#include <sys/stat.h>

namespace phonglab {
namespace detail {

const char* not_regular_kind(unsigned mode) { return describe_not_regular(mode); }

}  // namespace detail

namespace {

// ---------------------------------------------------------------------------------------------
// The canonical text
// ---------------------------------------------------------------------------------------------

// The shortest decimal that reads back as the same value (std::to_chars without a precision).
template <class T>
std::string shortest(T value) {
    return shortest_decimal(value);
}

template <class V>
std::string triple(const V& v) {
    return "[" + shortest(v.x) + ", " + shortest(v.y) + ", " + shortest(v.z) + "]";
}

std::string json_string(std::string_view text) {
    static constexpr char kHex[] = "0123456789abcdef";
    std::string out = "\"";
    for (const char ch : text) {
        const auto c = static_cast<unsigned char>(ch);
        switch (ch) {
            case '"': out += "\\\""; break;
            case '\\': out += "\\\\"; break;
            case '\b': out += "\\b"; break;
            case '\f': out += "\\f"; break;
            case '\n': out += "\\n"; break;
            case '\r': out += "\\r"; break;
            case '\t': out += "\\t"; break;
            default:
                if (c < 0x20) {
                    out += "\\u00";
                    out.push_back(kHex[c >> 4]);
                    out.push_back(kHex[c & 0xF]);
                } else {
                    out.push_back(ch);
                }
        }
    }
    return out + "\"";
}

// The value of one parameter, in the type the model stores it in.
std::string param_text(const Scene& scene, ParamId id) {
    switch (id) {
        case ParamId::LightDiffuse: return triple(key_light(scene).diffuse);
        case ParamId::LightSpecular: return triple(key_light(scene).specular);
        case ParamId::LightAmbient: return triple(key_light(scene).ambient);
        case ParamId::LightDirection: return triple(key_light(scene).direction);
        case ParamId::MaterialDiffuse: return triple(scene.material.diffuse);
        case ParamId::MaterialSpecular: return triple(scene.material.specular);
        case ParamId::MaterialAmbient: return triple(scene.material.ambient);
        case ParamId::MaterialEmissive: return triple(scene.material.emissive);
        case ParamId::Shininess: return shortest(scene.material.shininess);
        case ParamId::Tessellation: return std::to_string(scene.tessellation);
        case ParamId::CameraDistance: return shortest(scene.camera.distance);
        case ParamId::CameraFovY: return shortest(scene.camera.fov_y_deg);
        case ParamId::CameraAzimuth: return shortest(scene.camera.azimuth_deg);
        case ParamId::CameraElevation: return shortest(scene.camera.elevation_deg);
        case ParamId::ModelScale: return triple(scene.transform.scale);
        case ParamId::Background: return triple(scene.background);
        case ParamId::MaxError: return shortest(scene.quality.max_error);
        case ParamId::MaxEdgeError: return shortest(scene.quality.max_edge_error);
    }
    return "null";
}

std::string leaf_text(const Preset& preset, std::string_view pointer) {
    if (pointer == "/format") return json_string(kPresetFormat);
    if (pointer == "/version") return std::to_string(kPresetVersion);
    if (pointer == "/name") return json_string(preset.name);
    if (pointer == "/material/diffuse_texture") return json_string(preset.scene.material.diffuse_texture);
    if (pointer == "/material/texture_ambient") return preset.scene.material.texture_ambient ? "true" : "false";
    if (pointer == "/view/shape") return json_string(to_string(preset.scene.shape));
    if (pointer == "/view/output/tone_map") return json_string(to_string(preset.scene.output.tone_map));
    if (pointer == "/view/output/encoding") return json_string(to_string(preset.scene.output.encoding));
    if (pointer == "/view/quality/shading") return json_string(to_string(preset.scene.quality.frequency));
    if (pointer == "/view/quality/specular") return json_string(to_string(preset.scene.quality.specular));
    const Quality& q = preset.scene.quality;
    if (pointer == "/view/quality/auto_tessellation") return q.auto_tessellation ? "true" : "false";
    if (pointer == "/view/quality/exact_sphere") return q.exact_sphere ? "true" : "false";
    if (pointer == "/view/quality/exact_teapot") return q.exact_teapot ? "true" : "false";
    if (pointer == "/view/quality/exact_torus") return q.exact_torus ? "true" : "false";
    if (pointer == "/view/quality/msaa") return std::to_string(q.msaa);
    if (pointer == "/view/quality/rect_light") return json_string(to_string(q.rect_mode));
    if (pointer == "/view/quality/rect_grid") return std::to_string(q.rect_grid);
    if (pointer == "/view/quality/float_target") return q.float_target ? "true" : "false";
    for (const ParamSpec& spec : param_table()) {
        if (detail::param_pointer(spec) == pointer) return param_text(preset.scene, spec.id);
    }
    return "null";  // a key in preset_keys() with no writer: the round-trip tests catch it
}

// One member of a light, named as in preset_keys() ("/lights/*/position" -> "position").
std::string light_member_text(const Light& light, std::string_view member) {
    if (member == "type") return json_string(to_string(light.type));
    if (member == "direction") return triple(light.direction);
    if (member == "position") return triple(light.position);
    if (member == "ambient") return triple(light.ambient);
    if (member == "diffuse") return triple(light.diffuse);
    if (member == "specular") return triple(light.specular);
    if (member == "attenuation") return triple(light.attenuation);
    if (member == "inner_deg") return shortest(light.inner_deg);
    if (member == "outer_deg") return shortest(light.outer_deg);
    if (member == "edges") return "[" + triple(light.edge_u) + ", " + triple(light.edge_v) + "]";
    return "null";  // a key in preset_keys() with no writer: the round-trip tests catch it
}

// The "lights" array at indent level `depth`: every light with every member (whatever its
// type, so a point light switched to directional and back keeps its position; "edges" for rect
// lights and for edges that are not the default), members in the order of preset_keys()
// ("/lights/*/..."); "[]" when there are none.
std::string lights_text(const std::vector<Light>& lights, std::size_t depth) {
    if (lights.empty()) return "[]";
    constexpr std::string_view kPrefix = "/lights/*/";
    const std::string outer(2 * depth, ' '), inner(2 * (depth + 1), ' '), member(2 * (depth + 2), ' ');
    std::string out = "[";
    for (std::size_t i = 0; i < lights.size(); ++i) {
        out += (i == 0 ? "\n" : ",\n") + inner + "{";
        bool first = true;
        for (const PresetKey& key : preset_keys()) {
            if (!key.pointer.starts_with(kPrefix)) continue;
            const std::string_view name = key.pointer.substr(kPrefix.size());
            // Edges where they say something: a rect light's, or edges a light keeps from being
            // one; so a file without rect lights is written as before, and every file round-trips.
            if (name == "edges" && lights[i].type != LightType::Rect && lights[i].edge_u == Light{}.edge_u &&
                lights[i].edge_v == Light{}.edge_v) {
                continue;
            }
            out += (first ? "\n" : ",\n") + member + json_string(name) + ": " + light_member_text(lights[i], name);
            first = false;
        }
        out += "\n" + inner + "}";
    }
    return out + "\n" + outer + "]";
}

std::string_view parent_of(std::string_view pointer) { return pointer.substr(0, pointer.rfind('/')); }

bool is_object_key(std::string_view pointer) {
    for (const PresetKey& key : preset_keys()) {
        if (key.pointer.size() > pointer.size() && key.pointer.substr(0, pointer.size()) == pointer &&
            key.pointer[pointer.size()] == '/') {
            return true;
        }
    }
    return false;
}


}  // namespace

Result<std::string, SaveError> serialize_preset(const Preset& preset) {
    if (const Status valid = validate(preset.scene); !valid.ok()) {
        return SaveError{valid.error().message};
    }
    if (!is_valid_utf8(preset.name)) return SaveError{"the name is not valid UTF-8"};
    const std::string& texture = preset.scene.material.diffuse_texture;
    if (!is_valid_utf8(texture)) return SaveError{"material.diffuse_texture: the path is not valid UTF-8"};
    if (texture.find('\0') != std::string::npos) {
        return SaveError{"material.diffuse_texture: the path holds a NUL character"};
    }

    std::string out = "{";
    std::vector<std::string_view> open{""};  // the objects being written, innermost last
    bool first = true;                       // no member written yet in the innermost object
    const auto indent = [&] { return std::string(2 * open.size(), ' '); };
    for (const PresetKey& key : preset_keys()) {
        const std::string_view pointer = key.pointer;
        const auto in = [&](std::string_view block) {
            return pointer == block || (pointer.starts_with(block) && pointer[block.size()] == '/');
        };
        // "light" is the old single-light block: read, never written ("lights" holds them all).
        if (in("/light") || (!preset.sections.light && in("/lights")) || (!preset.sections.view && in("/view"))) {
            continue;
        }
        if (pointer.starts_with("/lights/")) continue;  // written with "/lights"
        // The rect-light keys only when they are not the default: files without rect lights
        // are written as before.
        if ((pointer == "/view/quality/rect_light" || pointer == "/view/quality/rect_grid") &&
            preset.scene.quality.rect_mode == Quality{}.rect_mode && preset.scene.quality.rect_grid == Quality{}.rect_grid) {
            continue;
        }
        // The exact teapot and torus only where they are on: files without it are written as before.
        if (pointer == "/view/quality/exact_teapot" && !preset.scene.quality.exact_teapot) continue;
        if (pointer == "/view/quality/exact_torus" && !preset.scene.quality.exact_torus) continue;
        // The silhouette budget only where there is one: files without it are written as before.
        if (pointer == "/view/quality/max_edge_error" && !(preset.scene.quality.max_edge_error > 0.0)) continue;
        // The texture keys only with a texture (texture_ambient means nothing without one).
        if ((pointer == "/material/diffuse_texture" || pointer == "/material/texture_ambient") &&
            preset.scene.material.diffuse_texture.empty()) {
            continue;
        }
        while (open.back() != parent_of(pointer)) {
            open.pop_back();
            out += "\n" + indent() + "}";
            first = false;
        }
        out += first ? "\n" : ",\n";
        out += indent() + json_string(pointer.substr(pointer.rfind('/') + 1)) + ": ";
        if (pointer == "/lights") {
            out += lights_text(preset.scene.lights, open.size());
            first = false;
        } else if (is_object_key(pointer)) {
            out += "{";
            open.push_back(pointer);
            first = true;
        } else {
            out += leaf_text(preset, pointer);
            first = false;
        }
    }
    while (open.size() > 1) {
        open.pop_back();
        out += "\n" + indent() + "}";
    }
    out += "\n}\n";
    if (out.size() > kMaxPresetBytes) {
        return SaveError{"the preset would be " + std::to_string(out.size()) + " bytes, over the " +
                         std::to_string(kMaxPresetBytes) + "-byte limit for presets (the name is " +
                         std::to_string(preset.name.size()) + " bytes)"};
    }
    return out;
}


Result<void, SaveError> save_preset(const std::filesystem::path& path, std::string_view name,
                                    const Scene& scene) {
    Preset preset;
    preset.name = std::string(name);
    preset.scene = scene;
    return save_preset(path, preset);
}

Result<void, SaveError> save_preset(const std::filesystem::path& path, const Preset& preset,
                                    Replace replace) {
    const std::string label = detail::message_label(path.string());
    const Result<std::string, SaveError> serialized = serialize_preset(preset);
    if (!serialized.ok()) {
        return SaveError{label + ": cannot save: " + serialized.error().message +
                         " (nothing was written)"};
    }
    if (const auto written = write_file_atomically(path, serialized.value(), replace); !written) {
        return SaveError{label + ": cannot save: " + written.error().describe(), written.error().exists};
    }
    return {};
}

// ---------------------------------------------------------------------------------------------
// File names
// ---------------------------------------------------------------------------------------------

std::string sanitize_file_name(std::string_view name) {
    // Characters: keep, replace or drop.
    std::string kept;
    std::uint32_t cp = 0;
    for (std::size_t i = 0; i < name.size();) {
        const std::size_t n = utf8_decode(name, i, cp);
        if (n == 0) {  // not UTF-8: drop the byte
            ++i;
            continue;
        }
        const std::string_view bytes = name.substr(i, n);
        i += n;
        const bool control = cp < 0x20 || cp == 0x7F || (cp >= 0x80 && cp < 0xA0);
        const bool invisible = (cp >= 0x200B && cp <= 0x200F) || (cp >= 0x202A && cp <= 0x202E) ||
                               (cp >= 0x2066 && cp <= 0x2069) || cp == 0xFEFF;  // bidi and zero-width
        if (control || invisible) continue;
        if (cp < 0x80 && std::strchr(" /\\<>:\"|?*", static_cast<int>(cp)) != nullptr) {
            kept.push_back('-');
        } else {
            kept.append(bytes);
        }
    }
    // Runs of '-' or '.' collapse to one, so there is never "..".
    std::string out;
    for (const char c : kept) {
        if ((c == '-' || c == '.') && !out.empty() && out.back() == c) continue;
        out.push_back(c);
    }
    const auto trim = [](std::string& s) {
        const auto edge = [](char c) { return c == '.' || c == '-'; };
        std::size_t b = 0;
        while (b < s.size() && edge(s[b])) ++b;
        std::size_t e = s.size();
        while (e > b && edge(s[e - 1])) --e;
        s = s.substr(b, e - b);
    };
    trim(out);
    // Windows device names, with or without an extension.
    std::string base = out.substr(0, out.find('.'));
    for (char& c : base) c = (c >= 'a' && c <= 'z') ? static_cast<char>(c - 'a' + 'A') : c;
    const bool device = base == "CON" || base == "PRN" || base == "AUX" || base == "NUL" ||
                        (base.size() == 4 && (base.starts_with("COM") || base.starts_with("LPT")) &&
                         base[3] >= '1' && base[3] <= '9');
    if (device) out = "_" + out;
    out = std::string(cut_utf8(out, kMaxFileStemBytes));
    trim(out);
    return out.empty() ? "untitled" : out;
}

}  // namespace phonglab

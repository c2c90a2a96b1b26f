// Loading presets. nlohmann::json parses; JsonPositionIndex says where each value is, so that
// every message can name line:column; the version 0 layout goes through preset_migration first.
#include "presets/preset_io.hpp"

#include "presets/json_position_index.hpp"
#include "presets/preset_detail.hpp"
#include "presets/preset_migration.hpp"
#include "core/support/file_read.hpp"
#include "core/scene/params.hpp"
#include "core/support/utf8.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <initializer_list>
#include <string>
#include <system_error>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace phonglab {
namespace {

using nlohmann::json;
using detail::JsonPositionIndex;
using detail::MigrationLog;

constexpr std::array kKeys{
    PresetKey{"/format", true},
    PresetKey{"/version", true},
    PresetKey{"/name", false},
    PresetKey{"/material", true},
    PresetKey{"/material/ambient", true},
    PresetKey{"/material/diffuse", true},
    PresetKey{"/material/specular", true},
    PresetKey{"/material/emissive", true},
    PresetKey{"/material/shininess", true},
    // An image file (relative to the preset's folder, or absolute) whose colour multiplies m_d;
    // "texture_ambient": it multiplies m_a too (only with a texture).
    PresetKey{"/material/diffuse_texture", false},
    PresetKey{"/material/texture_ambient", false},
    // The old single-light block: read (it edits the first light), never written.
    PresetKey{"/light", false},
    PresetKey{"/light/direction", false},
    PresetKey{"/light/ambient", false},
    PresetKey{"/light/diffuse", false},
    PresetKey{"/light/specular", false},
    // The lights: an array of 0 to kMaxLights objects; "*" stands for every element.
    PresetKey{"/lights", false},
    PresetKey{"/lights/*", false},
    PresetKey{"/lights/*/type", false},
    PresetKey{"/lights/*/direction", false},
    PresetKey{"/lights/*/position", false},
    PresetKey{"/lights/*/ambient", false},
    PresetKey{"/lights/*/diffuse", false},
    PresetKey{"/lights/*/specular", false},
    PresetKey{"/lights/*/attenuation", false},
    PresetKey{"/lights/*/inner_deg", false},
    PresetKey{"/lights/*/outer_deg", false},
    PresetKey{"/lights/*/edges", false},
    PresetKey{"/view", false},
    PresetKey{"/view/shape", false},
    PresetKey{"/view/tessellation", false},
    PresetKey{"/view/background", false},
    PresetKey{"/view/camera", false},
    PresetKey{"/view/camera/distance", false},
    PresetKey{"/view/camera/azimuth_deg", false},
    PresetKey{"/view/camera/elevation_deg", false},
    PresetKey{"/view/camera/fov_y_deg", false},
    PresetKey{"/view/model", false},
    PresetKey{"/view/model/scale", false},
    PresetKey{"/view/output", false},
    PresetKey{"/view/output/tone_map", false},
    PresetKey{"/view/output/encoding", false},
    PresetKey{"/view/quality", false},
    PresetKey{"/view/quality/shading", false},
    PresetKey{"/view/quality/specular", false},
    PresetKey{"/view/quality/auto_tessellation", false},
    PresetKey{"/view/quality/exact_sphere", false},
    PresetKey{"/view/quality/exact_teapot", false},
    PresetKey{"/view/quality/exact_torus", false},
    PresetKey{"/view/quality/msaa", false},
    PresetKey{"/view/quality/rect_light", false},
    PresetKey{"/view/quality/rect_grid", false},
    PresetKey{"/view/quality/float_target", false},
    PresetKey{"/view/quality/max_error", false},
    PresetKey{"/view/quality/max_edge_error", false},
};

bool is_known(const std::string& pointer) {
    for (const PresetKey& key : kKeys) {
        if (key.pointer == pointer) return true;
    }
    return false;
}

// Thrown inside the reader, caught at the top and turned into the result's Error. `pointer` is
// in the (possibly migrated) document.
struct Failure {
    std::string pointer;
    std::string why;
};

// "must be a number in [0, 10000]": what check_scalar asks of a value of `spec`, without the
// "got" part, so that the same words describe values of the wrong type.
std::string expectation(const ParamSpec& spec) {
    const double sample = spec.kind == ParamKind::Integer ? spec.min + 0.5 : std::nan("");
    const Status checked = check_scalar(spec, sample);
    std::string text = checked.ok() ? std::string("must be a number") : checked.error().message;
    if (const auto got = text.rfind(", got "); got != std::string::npos) text.resize(got);
    return text;
}

// The names of `values` as the messages list them: "\"flat\", \"vertex\", \"fragment\"".
template <class E>
std::string quoted_names(std::initializer_list<E> values) {
    std::string out;
    for (const E value : values) {
        if (!out.empty()) out += ", ";
        out += "\"" + std::string(to_string(value)) + "\"";
    }
    return out;
}

class Reader {
public:
    Reader(const JsonPositionIndex& index, const MigrationLog& log) : index_(index), log_(log) {}

    // A value for messages: as written in the file (whitespace runs shown as one space), cut
    // after 40 bytes (between characters), control bytes escaped (core/support/utf8.hpp). Never
    // dumps a whole container: a hostile file can nest deeper than a recursive printer's stack.
    std::string describe(const std::string& pointer, const json& value) const {
        std::string text;
        if (const auto* span = index_.find(log_.in_file(pointer))) {
            for (const char c : index_.token(*span)) {
                const bool space = c == ' ' || c == '\t' || c == '\n' || c == '\r';
                if (space && (text.empty() || text.back() == ' ')) continue;
                text.push_back(space ? ' ' : c);
                if (text.size() > 60) break;
            }
        } else if (value.is_primitive()) {
            text = value.dump();
        } else {
            text = value.is_array() ? "an array" : "an object";
        }
        if (text.size() > 40) {
            std::size_t cut = 37;
            while (cut > 0 && (static_cast<unsigned char>(text[cut]) & 0xC0) == 0x80) --cut;
            text = text.substr(0, cut) + "...";
        }
        return printable_field(text, text.size());  // JSON strings may hold DEL as it is
    }

    const json* object(const json& parent, const std::string& pointer, bool required) const {
        const auto [parent_pointer, key] = split(pointer);
        const json* value = find(parent, key);
        if (!value) {
            if (required) throw Failure{parent_pointer, "missing required key \"" + key + "\""};
            return nullptr;
        }
        if (!value->is_object()) {
            throw Failure{pointer, "must be an object, got " + describe(pointer, *value)};
        }
        return value;
    }

    void param(const json& parent, ParamId id, Scene& scene, bool required) const {
        const ParamSpec& spec = param_spec(id);
        const std::string pointer = detail::param_pointer(spec);
        const auto [parent_pointer, key] = split(pointer);
        const json* value = find(parent, key);
        if (!value) {
            if (required) throw Failure{parent_pointer, "missing required key \"" + key + "\""};
            return;
        }
        set_param(scene, id, field(pointer, *value, spec, detail::stored_as_float(spec)).stored);
    }

    // The member `key` of a light object (at `pointer`, "/lights/2/position") into `out`, when
    // given: ranges of `spec`, stored as floats (a Light stores floats). `as_read`, when given,
    // gets the value as the file wrote it (in double), for checks that compare fields.
    void light_vec3(const json& light, const std::string& pointer, const ParamSpec& spec, glm::vec3& out,
                    glm::dvec3* as_read = nullptr) const {
        if (const json* value = find(light, split(pointer).second)) {
            const Value v = field(pointer, *value, spec, true);
            out = glm::vec3(v.stored);
            if (as_read) *as_read = v.as_read;
        }
    }
    void light_scalar(const json& light, const std::string& pointer, const ParamSpec& spec, float& out,
                      double& as_read) const {
        if (const json* value = find(light, split(pointer).second)) {
            const Value v = field(pointer, *value, spec, true);
            out = static_cast<float>(v.stored.x);
            as_read = v.as_read.x;
        }
    }

    // A value of `spec` (3 numbers, or one in x): as the file writes it, in double, which is what
    // the ranges are checked on, and as the model stores it (rounded to float where it holds
    // floats). Scalars are in x.
    struct Value {
        glm::dvec3 as_read{0.0};
        glm::dvec3 stored{0.0};
    };

    // One value of `spec` at `pointer`, range-checked before anything is rounded.
    Value field(const std::string& pointer, const json& value_ref, const ParamSpec& spec, bool as_float) const {
        const json* value = &value_ref;
        Value v;
        if (is_vector(spec.kind)) {
            if (!value->is_array()) {
                throw Failure{pointer, "must be an array of 3 numbers, got " + describe(pointer, *value)};
            }
            if (value->size() != 3) {
                throw Failure{pointer, "must be an array of 3 numbers, got " + std::to_string(value->size()) +
                                           (value->size() == 1 ? " element: " : " elements: ") +
                                           describe(pointer, *value)};
            }
            for (std::size_t i = 0; i < 3; ++i) {
                const std::string component = pointer + "/" + std::to_string(i);
                const int c = static_cast<int>(i);
                v.as_read[c] = number(component, (*value)[i], spec);
                v.stored[c] = as_float ? rounded(component, v.as_read[c]) : v.as_read[c];
            }
            const Status checked = check_vec3(spec, v.as_read);
            if (!checked.ok()) throw Failure{pointer, checked.error().message};
            if (spec.kind == ParamKind::Direction && as_float && !has_float_direction(v.stored)) {
                throw Failure{pointer, "must be a non-zero direction: no component is larger than 1e-30 in size once "
                                       "rounded to float, as the shading takes it"};
            }
        } else {
            v.as_read.x = number(pointer, *value, spec);
            v.stored.x = as_float ? rounded(pointer, v.as_read.x) : v.as_read.x;
        }
        return v;
    }

    template <class E>
    void name(const json& parent, const std::string& pointer, bool (*parse)(std::string_view, E&),
              E& out, const char* choices) const {
        const json* value = find(parent, split(pointer).second);
        if (!value) return;
        if (!value->is_string() || !parse(value->get<std::string>(), out)) {
            throw Failure{pointer, std::string("must be one of ") + choices + ", got " + describe(pointer, *value)};
        }
    }

    void flag(const json& parent, const std::string& pointer, bool& out) const {
        const json* value = find(parent, split(pointer).second);
        if (!value) return;
        if (!value->is_boolean()) throw Failure{pointer, "must be true or false, got " + describe(pointer, *value)};
        out = value->get<bool>();
    }

    // A file path: a non-empty string without NUL characters (JSON has already made it UTF-8).
    // Returns whether the key is there.
    bool path(const json& parent, const std::string& pointer, std::string& out) const {
        const json* value = find(parent, split(pointer).second);
        if (!value) return false;
        if (!value->is_string()) {
            throw Failure{pointer, "must be a non-empty string (an image file path), got " + describe(pointer, *value)};
        }
        std::string text = value->get<std::string>();
        if (text.empty()) {
            throw Failure{pointer, "must be a non-empty string (an image file path), got " + describe(pointer, *value)};
        }
        if (text.find('\0') != std::string::npos) {
            throw Failure{pointer, "a file path cannot hold a NUL character (\\u0000), got " + describe(pointer, *value)};
        }
        out = std::move(text);
        return true;
    }

    // A whole number in [low, high].
    void whole(const json& parent, const std::string& pointer, int low, int high, int& out) const {
        const json* value = find(parent, split(pointer).second);
        if (!value) return;
        if (!value->is_number_integer() || *value < low || *value > high) {
            throw Failure{pointer, "must be a whole number from " + std::to_string(low) + " to " + std::to_string(high) +
                                       ", got " + describe(pointer, *value)};
        }
        out = value->get<int>();
    }

    void samples(const json& parent, const std::string& pointer, int& out) const {
        const json* value = find(parent, split(pointer).second);
        if (!value) return;
        if (!value->is_number_integer() || (*value != 1 && *value != 4 && *value != 8)) {
            throw Failure{pointer, "must be 1, 4 or 8, got " + describe(pointer, *value)};
        }
        out = value->get<int>();
    }

    // Keys of `object` (at `pointer`) that the format does not have. `pattern` is the pointer
    // as preset_keys() writes it ("/lights/*" for "/lights/2"), when it differs.
    void check_unknown(const json& object, const std::string& pointer, std::vector<std::string>& unknown,
                       const std::string* pattern = nullptr) const {
        for (const auto& item : object.items()) {
            const std::string segment = "/" + detail::escape_pointer_segment(item.key());
            if (!is_known((pattern ? *pattern : pointer) + segment)) unknown.push_back(log_.in_file(pointer + segment));
        }
    }

    const json* member(const json& parent, const std::string& key) const { return find(parent, key); }

private:
    // One number of `spec` as the file writes it (the nearest double), range-checked.
    double number(const std::string& pointer, const json& value, const ParamSpec& spec) const {
        if (!value.is_number()) throw Failure{pointer, expectation(spec) + ", got " + describe(pointer, value)};
        const double d = value.get<double>();
        if (const Status checked = check_scalar(spec, d); !checked.ok()) {
            std::string why = checked.error().message;
            if (const auto got = why.rfind(", got "); got != std::string::npos) {
                why = why.substr(0, got) + ", got " + describe(pointer, value);
            }
            throw Failure{pointer, why};
        }
        return d;
    }

    // The number at `pointer` (`d` as read) as a float holds it: the float nearest to the
    // file's decimal text (not to `d`, which would round twice), so that the shortest text of a
    // float, as saving writes it, loads back as the same float.
    double rounded(const std::string& pointer, double d) const {
        if (const auto* span = index_.find(log_.in_file(pointer))) {
            const std::string_view token = index_.token(*span);
            float f = 0.0f;
            const auto result = std::from_chars(token.data(), token.data() + token.size(), f);
            if (result.ec == std::errc() && result.ptr == token.data() + token.size()) return f;
        }
        return static_cast<double>(static_cast<float>(d));
    }

    static std::pair<std::string, std::string> split(const std::string& pointer) {
        const auto slash = pointer.rfind('/');
        return {pointer.substr(0, slash), pointer.substr(slash + 1)};
    }

    static const json* find(const json& parent, const std::string& key) {
        if (!parent.is_object()) return nullptr;
        const auto it = parent.find(key);
        return it == parent.end() ? nullptr : &*it;
    }

    const JsonPositionIndex& index_;
    const MigrationLog& log_;
};

// Checks "format" and "version" of the document as written; returns the version.
int read_version(const json& doc, const Reader& read) {
    const auto format = doc.find("format");
    if (format != doc.end() && (!format->is_string() || format->get<std::string>() != kPresetFormat)) {
        throw Failure{"/format", "must be \"phonglab.preset\", got " + read.describe("/format", *format)};
    }
    const auto version = doc.find("version");
    if (version == doc.end()) {
        throw Failure{"", format == doc.end() ? "missing required key \"format\"" : "missing required key \"version\""};
    }
    const std::string newest = std::to_string(kPresetVersion);
    if (!version->is_number_integer()) {
        throw Failure{"/version", "must be an integer in [0, " + newest + "], got " + read.describe("/version", *version)};
    }
    if (!version->is_number_unsigned() && version->get<std::int64_t>() < 0) {
        throw Failure{"/version", "must be an integer in [0, " + newest + "], got " + read.describe("/version", *version)};
    }
    const auto number = version->get<std::uint64_t>();
    if (number > static_cast<std::uint64_t>(kPresetVersion)) {
        throw Failure{"/version", "version " + std::to_string(number) +
                                      " is newer than this program, which reads preset versions 0 to " + newest};
    }
    if (number > 0 && format == doc.end()) throw Failure{"", "missing required key \"format\""};
    return static_cast<int>(number);
}

// A light's "edges": [[ux, uy, uz], [vx, vy, vz]], each component in the table's range; a rect
// light's must span an area.
void read_edges(const json& item, const std::string& pointer, const Reader& read, const ParamSpec& spec, Light& light) {
    const auto found = item.find("edges");
    if (found != item.end()) {
        const std::string at = pointer + "/edges";
        if (!found->is_array() || found->size() != 2) {
            throw Failure{at, "must be two edge vectors [[ux, uy, uz], [vx, vy, vz]], got " + read.describe(at, *found)};
        }
        light.edge_u = glm::vec3(read.field(at + "/0", (*found)[0], spec, true).stored);
        light.edge_v = glm::vec3(read.field(at + "/1", (*found)[1], spec, true).stored);
    }
    if (light.type == LightType::Rect) {
        if (const Status area = check_rect_area(light.edge_u, light.edge_v); !area.ok()) {
            throw Failure{pointer + (found != item.end() ? "/edges" : "/type"),
                          area.error().message.substr(std::string("edges: ").size())};
        }
    }
}

// The "lights" array: it replaces the scene's lights; what a light leaves out is a new light's
// value (scene.hpp), whatever the scene had.
std::vector<Light> read_lights(const json& lights, const Reader& read, std::vector<std::string>& unknown) {
    const std::string max = std::to_string(kMaxLights);
    if (!lights.is_array()) {
        throw Failure{"/lights", "must be an array of at most " + max + " light objects, got " + read.describe("/lights", lights)};
    }
    if (lights.size() > std::size_t(kMaxLights)) {
        throw Failure{"/lights", "at most " + max + " lights, got " + std::to_string(lights.size())};
    }
    const std::span<const ParamSpec> fields = light_field_table();
    const auto field = [&](std::string_view name) -> const ParamSpec& {
        for (const ParamSpec& spec : fields) {
            if (spec.key == name) return spec;
        }
        return fields.front();
    };
    const std::string pattern = "/lights/*";
    std::vector<Light> out;
    for (std::size_t i = 0; i < lights.size(); ++i) {
        const std::string pointer = "/lights/" + std::to_string(i);
        const json& item = lights[i];
        if (!item.is_object()) throw Failure{pointer, "must be a light object, got " + read.describe(pointer, item)};
        Light light;
        read.name(item, pointer + "/type", parse_light_type, light.type,
                  quoted_names({LightType::Directional, LightType::Point, LightType::Spot, LightType::Rect}).c_str());
        read.light_vec3(item, pointer + "/direction", param_spec(ParamId::LightDirection), light.direction);
        read.light_vec3(item, pointer + "/position", field("position"), light.position);
        read.light_vec3(item, pointer + "/ambient", param_spec(ParamId::LightAmbient), light.ambient);
        read.light_vec3(item, pointer + "/diffuse", param_spec(ParamId::LightDiffuse), light.diffuse);
        read.light_vec3(item, pointer + "/specular", param_spec(ParamId::LightSpecular), light.specular);
        // Compared as read, in double, like every range.
        glm::dvec3 attenuation(light.attenuation);
        double inner = light.inner_deg, outer = light.outer_deg;
        read.light_vec3(item, pointer + "/attenuation", field("attenuation"), light.attenuation, &attenuation);
        if (!(attenuation.x >= kMinConstantAttenuation)) {
            throw Failure{pointer + "/attenuation/0",
                          "k_c must be at least 0.001, so 1 / (k_c + k_l d + k_q d^2) stays finite, got " +
                              read.describe(pointer + "/attenuation/0", item.at("attenuation").at(0))};
        }
        read.light_scalar(item, pointer + "/inner_deg", field("inner_deg"), light.inner_deg, inner);
        read.light_scalar(item, pointer + "/outer_deg", field("outer_deg"), light.outer_deg, outer);
        if (inner > outer) {
            const bool inner_given = item.contains("inner_deg");
            const std::string at = pointer + (inner_given ? "/inner_deg" : "/outer_deg");
            const std::string got = read.describe(at, item.at(inner_given ? "inner_deg" : "outer_deg"));
            throw Failure{at, inner_given ? "must be at most outer_deg (" + format_number(outer) + "), got " + got
                                          : "must be at least inner_deg (" + format_number(inner) + "), got " + got};
        }
        read_edges(item, pointer, read, field("edges"), light);
        read.check_unknown(item, pointer, unknown, &pattern);
        out.push_back(light);
    }
    return out;
}

// A warning about a key that is read but has no effect: its pointer (in the document) and why.
struct Note {
    std::string pointer;
    std::string what;
};

// The "material" block: complete in a file, so no texture given is no texture, whatever the
// base had. A texture_ambient without a texture is a note.
void read_material(const json& doc, const Reader& read, Scene& scene,
                   std::vector<std::string>& unknown, std::vector<Note>& notes) {
    const json& material = *read.object(doc, "/material", true);
    for (ParamId id : {ParamId::MaterialAmbient, ParamId::MaterialDiffuse, ParamId::MaterialSpecular,
                       ParamId::MaterialEmissive, ParamId::Shininess}) {
        read.param(material, id, scene, true);
    }
    scene.material.diffuse_texture.clear();
    scene.material.texture_ambient = false;
    const bool textured = read.path(material, "/material/diffuse_texture", scene.material.diffuse_texture);
    read.flag(material, "/material/texture_ambient", scene.material.texture_ambient);
    if (!textured && read.member(material, "texture_ambient")) {
        // Meaningless without a texture, and never saved without one.
        scene.material.texture_ambient = false;
        notes.push_back({"/material/texture_ambient", "no diffuse_texture, ignored"});
    }
    read.check_unknown(material, "/material", unknown);
}

// The light section: "lights", or "light" (the old single-light block, which edits the first
// light; one is added when there is none; the others stay). Returns whether the file has one.
bool read_light_section(const json& doc, const Reader& read, Scene& scene,
                        std::vector<std::string>& unknown) {
    const json* lights = read.member(doc, "lights");
    const json* light = read.object(doc, "/light", false);
    if (light) {
        if (lights) {
            throw Failure{"/lights", "a preset has \"light\" (the old single-light block) or "
                                     "\"lights\", not both"};
        }
        for (ParamId id : {ParamId::LightDirection, ParamId::LightAmbient, ParamId::LightDiffuse,
                           ParamId::LightSpecular}) {
            read.param(*light, id, scene, false);
        }
        read.check_unknown(*light, "/light", unknown);
    }
    if (lights) scene.lights = read_lights(*lights, read, unknown);
    return light || lights;
}

// "view/output" and "view/quality": the picture's encoding and how it is drawn.
void read_output_and_quality(const json& view, const Reader& read, Scene& scene,
                             std::vector<std::string>& unknown) {
    if (const json* output = read.object(view, "/view/output", false)) {
        read.name(*output, "/view/output/tone_map", parse_tone_map, scene.output.tone_map,
                  "\"clamp\", \"reinhard\"");
        read.name(*output, "/view/output/encoding", parse_encoding, scene.output.encoding,
                  "\"linear\", \"srgb\"");
        read.check_unknown(*output, "/view/output", unknown);
    }
    if (const json* quality = read.object(view, "/view/quality", false)) {
        read.name(*quality, "/view/quality/shading", parse_frequency, scene.quality.frequency,
                  quoted_names({ShadingFrequency::Flat, ShadingFrequency::Vertex,
                                ShadingFrequency::Fragment}).c_str());
        read.name(*quality, "/view/quality/specular", parse_specular, scene.quality.specular,
                  quoted_names({SpecularModel::Phong, SpecularModel::Blinn}).c_str());
        read.flag(*quality, "/view/quality/auto_tessellation", scene.quality.auto_tessellation);
        read.flag(*quality, "/view/quality/exact_sphere", scene.quality.exact_sphere);
        read.flag(*quality, "/view/quality/exact_teapot", scene.quality.exact_teapot);
        read.flag(*quality, "/view/quality/exact_torus", scene.quality.exact_torus);
        read.samples(*quality, "/view/quality/msaa", scene.quality.msaa);
        read.name(*quality, "/view/quality/rect_light", parse_rect_mode, scene.quality.rect_mode,
                  quoted_names({RectMode::Exact, RectMode::Point, RectMode::Grid}).c_str());
        read.whole(*quality, "/view/quality/rect_grid", 1, kMaxRectGrid, scene.quality.rect_grid);
        read.flag(*quality, "/view/quality/float_target", scene.quality.float_target);
        read.param(*quality, ParamId::MaxError, scene, false);
        read.param(*quality, ParamId::MaxEdgeError, scene, false);
        read.check_unknown(*quality, "/view/quality", unknown);
    }
}

// The "view" block; returns whether the file has one.
bool read_view(const json& doc, const Reader& read, Scene& scene,
               std::vector<std::string>& unknown) {
    const json* view = read.object(doc, "/view", false);
    if (!view) return false;
    read.name(*view, "/view/shape", parse_shape, scene.shape, shape_names(true).c_str());
    read.param(*view, ParamId::Tessellation, scene, false);
    read.param(*view, ParamId::Background, scene, false);
    read.check_unknown(*view, "/view", unknown);
    if (const json* camera = read.object(*view, "/view/camera", false)) {
        for (ParamId id : {ParamId::CameraDistance, ParamId::CameraAzimuth,
                           ParamId::CameraElevation, ParamId::CameraFovY}) {
            read.param(*camera, id, scene, false);
        }
        read.check_unknown(*camera, "/view/camera", unknown);
    }
    if (const json* model = read.object(*view, "/view/model", false)) {
        read.param(*model, ParamId::ModelScale, scene, false);
        read.check_unknown(*model, "/view/model", unknown);
    }
    read_output_and_quality(*view, read, scene, unknown);
    return true;
}

// Reads a version 1 document (already migrated) into a preset built on `base`. Unknown keys go
// to `unknown` (pointers in the file), other warnings to `notes`.
Preset read_document(const json& doc, const Reader& read, const Scene& base,
                     std::vector<std::string>& unknown, std::vector<Note>& notes) {
    Preset preset;
    preset.scene = base;
    if (auto name = doc.find("name"); name != doc.end()) {
        if (!name->is_string()) {
            throw Failure{"/name", "must be a string, got " + read.describe("/name", *name)};
        }
        preset.name = name->get<std::string>();
    }
    read.check_unknown(doc, "", unknown);
    read_material(doc, read, preset.scene, unknown, notes);
    preset.sections.light = read_light_section(doc, read, preset.scene, unknown);
    preset.sections.view = read_view(doc, read, preset.scene, unknown);
    return preset;
}

// What nlohmann says after its "[json.exception.x.y] " prefix and "parse error at ...: ".
std::string nlohmann_reason(const std::string& what, bool strip_location) {
    std::string text = what;
    if (auto bracket = text.find("] "); bracket != std::string::npos) text = text.substr(bracket + 2);
    if (strip_location) {
        if (auto colon = text.find(": "); colon != std::string::npos) text = text.substr(colon + 2);
    }
    return printable_field(text, 200);  // "last read: '...'" quotes the file's bytes
}

// Where a pointer of the file is: the value's offset (or its key's, when `at_key`), or the nearest
// enclosing value's that is indexed.
std::size_t offset_of(const JsonPositionIndex& index, const std::string& file_pointer, bool at_key = false) {
    std::string pointer = file_pointer;
    for (;;) {
        if (const auto* span = index.find(pointer)) {
            const bool key = at_key && pointer == file_pointer && span->key_begin != detail::kNoPosition;
            return key ? span->key_begin : span->begin;
        }
        if (pointer.empty()) return 0;
        pointer.resize(pointer.rfind('/'));
    }
}

// "<label>:<line>:<column>: <pointer>: "
std::string where(const std::string& label, const std::string& text, const JsonPositionIndex& index,
                  const std::string& file_pointer, bool at_key = false) {
    // A key can hold any character ("\u001b" in the file): the pointer is escaped.
    return label + ":" + detail::line_column(text, offset_of(index, file_pointer, at_key)) + ": " +
           (file_pointer.empty() ? "/" : printable_field(file_pointer, detail::kMaxLabelBytes)) + ": ";
}

// Text nlohmann can take, checked before it, which takes a NUL for the end of the text and
// UTF-16 for garbage: not empty, not UTF-16 or UTF-32, no NUL byte.
Status check_preset_text(const std::string& text, const std::string& file_label) {
    if (text.empty()) return Error{file_label + ": the file is empty"};
    return detail::check_text_encoding(text, file_label, "presets");
}

// The JSON document of `text`, or where and why it is not valid JSON.
Result<json> parse_json(const std::string& text, const std::string& file_label) {
    try {
        return json::parse(text);
    } catch (const json::parse_error& e) {
        return Error{file_label + ":" + detail::line_column(text, e.byte > 0 ? e.byte - 1 : 0) +
                     ": not valid JSON: " + nlohmann_reason(e.what(), true)};
    } catch (const json::exception& e) {
        // A number too large for a double (1e400) is out_of_range 406, which has no position:
        // find the number with the position index.
        const JsonPositionIndex index(text);
        if (const auto& overflow = index.overflow()) {
            return Error{where(file_label, text, index, overflow->pointer) + "the number " +
                         printable_field(index.token(overflow->span)) +
                         " is out of the range of a double (not a finite number)"};
        }
        return Error{file_label + ": not valid JSON: " + nlohmann_reason(e.what(), false)};
    }
}

}  // namespace

std::span<const PresetKey> preset_keys() { return kKeys; }

std::filesystem::path resolve_texture_path(const std::filesystem::path& preset_file, const std::string& texture) {
    const std::filesystem::path path(texture);
    if (path.is_absolute()) return path;
    return preset_file.parent_path() / path;
}

PresetResult parse_preset(const std::string& text, const std::string& name, const Scene& base) {
    const std::string file_label = detail::message_label(name);
    const Status usable = check_preset_text(text, file_label);
    if (!usable.ok()) return usable.error();
    Result<json> parsed = parse_json(text, file_label);
    if (!parsed.ok()) return parsed.error();
    json doc = std::move(parsed).value();

    const JsonPositionIndex index(text);
    if (!index.duplicates().empty()) {
        const auto& duplicate = index.duplicates().front();
        return Error{where(file_label, text, index, duplicate.pointer, true) +
                     "duplicate key (first at " + detail::line_column(text, duplicate.first_key) +
                     ")"};
    }

    MigrationLog log;
    log.from_version = kPresetVersion;
    const Reader read(index, log);
    std::vector<std::string> unknown;
    try {
        if (!doc.is_object()) throw Failure{"", "the document must be a JSON object, got " + read.describe("", doc)};
        const int version = read_version(doc, read);
        if (version < kPresetVersion) {
            detail::MigrationResult migrated = detail::migrate(std::move(doc), version, log);
            if (!migrated.ok()) {
                const detail::MigrationFailure& failure = migrated.error();
                return Error{where(file_label, text, index, failure.pointer) + failure.why};
            }
            doc = std::move(migrated).value();
            unknown = log.ignored;
        }
        std::vector<Note> notes;
        Preset preset = read_document(doc, read, base, unknown, notes);
        preset.file_version = version;
        for (Note& note : notes) note.pointer = log.in_file(note.pointer);
        for (const std::string& pointer : unknown) notes.push_back({pointer, "unknown key, ignored"});
        // In the order they appear in the file.
        std::stable_sort(notes.begin(), notes.end(), [&](const Note& a, const Note& b) {
            return offset_of(index, a.pointer, true) < offset_of(index, b.pointer, true);
        });
        for (const Note& note : notes) {
            preset.warnings.push_back(where(file_label, text, index, note.pointer, true) + note.what);
        }
        return preset;
    } catch (const Failure& failure) {
        return Error{where(file_label, text, index, log.in_file(failure.pointer)) + failure.why};
    }
}

PresetResult load_preset(const std::filesystem::path& path, const Scene& base) {
    Result<std::string> file = read_regular_file(path, kMaxPresetBytes, "presets");
    if (!file) return Error{detail::message_label(path.string()) + ": " + file.error().message};
    return parse_preset(*file, path.string(), base);
}

namespace detail {

Status check_text_encoding(std::string_view text, const std::string& file_label, std::string_view kind) {
    if (const auto encoding = wide_encoding(text)) {
        return Error{file_label + ": the file is " + std::string(*encoding) + "; " + std::string(kind) + " must be UTF-8"};
    }
    if (const auto nul = text.find('\0'); nul != std::string_view::npos) {
        return Error{file_label + ":" + line_column(text, nul) + ": a NUL byte; " + std::string(kind) +
                     " must be UTF-8 text without NUL bytes"};
    }
    return {};
}

}  // namespace detail
}  // namespace phonglab

#include "presets/shot_metadata.hpp"

#include "renderer/params.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>

namespace phonglab {
namespace {

using nlohmann::json;

json vec(const glm::dvec3& v) { return json::array({v.x, v.y, v.z}); }

bool is_png(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    char signature[8] = {};
    in.read(signature, 8);
    static constexpr char kPng[8] = {'\x89', 'P', 'N', 'G', '\r', '\n', '\x1a', '\n'};
    return in.gcount() == 8 && std::equal(signature, signature + 8, kPng);
}

std::optional<glm::dvec3> read_vec(const json& object, const char* key) {
    const auto it = object.find(key);
    if (it == object.end() || !it->is_array() || it->size() != 3) return std::nullopt;
    glm::dvec3 v;
    for (int i = 0; i < 3; ++i) {
        if (!(*it)[std::size_t(i)].is_number()) return std::nullopt;
        v[i] = (*it)[std::size_t(i)].get<double>();
    }
    return v;
}

}  // namespace

PngText shot_text(const std::string& name, const Scene& scene, const ShotSettings& settings) {
    PngText text;
    Preset preset;
    preset.name = name;
    preset.scene = scene;
    if (auto serialized = serialize_preset(preset); std::holds_alternative<std::string>(serialized)) {
        text[kShotPresetKey] = std::get<std::string>(serialized);
    }
    const json render = {
        {"size", {settings.width, settings.height}},
        {"model", {{"rotation_deg", vec(scene.model.rotation_deg)}, {"translation", vec(scene.model.translation)}}},
        {"camera", {{"target", vec(scene.camera.target)}}},
        {"terms", {{"diffuse", scene.terms.diffuse}, {"specular", scene.terms.specular},
                   {"ambient", scene.terms.ambient}, {"emissive", scene.terms.emissive}}},
        {"auto_tessellation", scene.quality.auto_tessellation},
        {"exact_sphere", scene.quality.exact_sphere},
        {"msaa", scene.quality.msaa},
        {"float_target", scene.quality.float_target},
        {"obj", settings.obj},
        {"gl_renderer", settings.gl_renderer},
        {"gl_version", settings.gl_version},
        {"phonglab_version", PHONGLAB_VERSION},
    };
    text[kShotRenderKey] = render.dump(2) + "\n";
    return text;
}

PresetResult load_scene_file(const std::filesystem::path& path, const Scene& base, ShotSettings* settings) {
    if (!is_png(path)) return load_preset(path, base);
    const std::string label = path.string();
    PngText text;
    try {
        (void)read_png(path, &text);
    } catch (const PngError& e) {
        return PresetError{e.what()};
    }
    const auto preset_chunk = text.find(kShotPresetKey);
    if (preset_chunk == text.end()) {
        return PresetError{label + ": not a phonglab screenshot (no \"" + kShotPresetKey + "\" text chunk)"};
    }
    PresetResult result = parse_preset(preset_chunk->second, label + " [" + kShotPresetKey + "]", base);
    auto* preset = std::get_if<Preset>(&result);
    if (!preset) return result;
    if (const auto render_chunk = text.find(kShotRenderKey); render_chunk != text.end()) {
        const std::string where = label + " [" + kShotRenderKey + "]: ";
        json render;
        try {
            render = json::parse(render_chunk->second);
        } catch (const json::exception& e) {
            return PresetError{where + "not valid JSON: " + e.what()};
        }
        if (!render.is_object()) return PresetError{where + "must be a JSON object"};
        // Every value is checked: a damaged chunk is an error naming the field, never a crash
        // and never an out-of-range scene.
        const auto fail = [&](const std::string& pointer, const std::string& why) {
            return PresetError{where + pointer + ": " + why};
        };
        Scene& scene = preset->scene;
        const auto vec_at = [&](const json& parent, const char* key, const std::string& pointer,
                                double bound, glm::dvec3& out) -> std::optional<PresetError> {
            const auto it = parent.find(key);
            if (it == parent.end()) return std::nullopt;
            const std::optional<glm::dvec3> v = read_vec(parent, key);
            if (!v) return fail(pointer, "must be an array of 3 numbers");
            for (int k = 0; k < 3; ++k) {
                if (!std::isfinite((*v)[k]) || std::abs((*v)[k]) > bound) {
                    return fail(pointer, "each component must be a finite number within +-" + std::to_string(int(bound)));
                }
            }
            out = *v;
            return std::nullopt;
        };
        if (auto model = render.find("model"); model != render.end()) {
            if (!model->is_object()) return fail("/model", "must be an object");
            if (auto e = vec_at(*model, "rotation_deg", "/model/rotation_deg", 360.0, scene.model.rotation_deg)) return *e;
            if (auto e = vec_at(*model, "translation", "/model/translation", 1000.0, scene.model.translation)) return *e;
        }
        if (auto camera = render.find("camera"); camera != render.end()) {
            if (!camera->is_object()) return fail("/camera", "must be an object");
            if (auto e = vec_at(*camera, "target", "/camera/target", 1000.0, scene.camera.target)) return *e;
        }
        if (auto terms = render.find("terms"); terms != render.end()) {
            if (!terms->is_object()) return fail("/terms", "must be an object");
            for (auto [key, target] : {std::pair{"diffuse", &scene.terms.diffuse}, std::pair{"specular", &scene.terms.specular},
                                       std::pair{"ambient", &scene.terms.ambient}, std::pair{"emissive", &scene.terms.emissive}}) {
                const auto it = terms->find(key);
                if (it == terms->end()) continue;
                if (!it->is_boolean()) return fail(std::string("/terms/") + key, "must be true or false");
                *target = it->get<bool>();
            }
        }
        for (auto [key, target] : {std::pair{"auto_tessellation", &scene.quality.auto_tessellation},
                                   std::pair{"exact_sphere", &scene.quality.exact_sphere},
                                   std::pair{"float_target", &scene.quality.float_target}}) {
            const auto it = render.find(key);
            if (it == render.end()) continue;
            if (!it->is_boolean()) return fail(std::string("/") + key, "must be true or false");
            *target = it->get<bool>();
        }
        if (auto it = render.find("msaa"); it != render.end()) {
            if (!it->is_number_integer() || (*it != 1 && *it != 4 && *it != 8)) return fail("/msaa", "must be 1, 4 or 8");
            scene.quality.msaa = it->get<int>();
        }
        ShotSettings read;
        if (auto size = render.find("size"); size != render.end()) {
            if (!size->is_array() || size->size() != 2 || !(*size)[0].is_number_integer() ||
                !(*size)[1].is_number_integer()) {
                return fail("/size", "must be [width, height]");
            }
            read.width = (*size)[0].get<int>();
            read.height = (*size)[1].get<int>();
        }
        for (auto [key, target] : {std::pair{"obj", &read.obj}, std::pair{"gl_renderer", &read.gl_renderer},
                                   std::pair{"gl_version", &read.gl_version}}) {
            const auto it = render.find(key);
            if (it == render.end()) continue;
            if (!it->is_string()) return fail(std::string("/") + key, "must be a string");
            *target = it->get<std::string>();
        }
        if (auto problem = validate(scene)) return PresetError{where + *problem};
        if (settings) *settings = read;
    }
    return result;
}

}  // namespace phonglab

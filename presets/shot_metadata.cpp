#include "presets/shot_metadata.hpp"

#include <nlohmann/json.hpp>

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
        Scene& scene = preset->scene;
        if (auto model = render.find("model"); model != render.end() && model->is_object()) {
            if (auto v = read_vec(*model, "rotation_deg")) scene.model.rotation_deg = *v;
            if (auto v = read_vec(*model, "translation")) scene.model.translation = *v;
        }
        if (auto camera = render.find("camera"); camera != render.end() && camera->is_object()) {
            if (auto v = read_vec(*camera, "target")) scene.camera.target = *v;
        }
        if (auto terms = render.find("terms"); terms != render.end() && terms->is_object()) {
            scene.terms.diffuse = terms->value("diffuse", true);
            scene.terms.specular = terms->value("specular", true);
            scene.terms.ambient = terms->value("ambient", true);
            scene.terms.emissive = terms->value("emissive", true);
        }
        if (settings) {
            if (auto size = render.find("size"); size != render.end() && size->is_array() && size->size() == 2 &&
                                                 (*size)[0].is_number_integer() && (*size)[1].is_number_integer()) {
                settings->width = (*size)[0].get<int>();
                settings->height = (*size)[1].get<int>();
            }
            settings->obj = render.value("obj", std::string());
            settings->gl_renderer = render.value("gl_renderer", std::string());
            settings->gl_version = render.value("gl_version", std::string());
        }
    }
    return result;
}

}  // namespace phonglab

#include "presets/shot_metadata.hpp"

#include "core/support/file_read.hpp"
#include "core/scene/params.hpp"
#include "core/support/utf8.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <tuple>
#include <utility>
#include <vector>

namespace phonglab {
namespace {

using nlohmann::json;

// phonglab.preset holds a preset: the PNG reader's text limit is the preset file's.
static_assert(kMaxPngTextBytes == kMaxPresetBytes);

json vec(const glm::dvec3& v) { return json::array({v.x, v.y, v.z}); }

// Whether the file begins with the PNG signature. Read through InputFile, so that a FIFO or a
// device is neither waited on nor read; for those, and for a file that cannot be opened, the
// answer is no, and load_preset() says why in the words it uses for presets.
bool is_png(const std::filesystem::path& path) {
    InputFile file = InputFile::open(path, UINTMAX_MAX, "PNG files");
    if (!file.is_open()) return false;
    char signature[8] = {};
    std::size_t got = 0;
    while (got < sizeof signature) {
        const long long n = file.read(signature + got, sizeof signature - got);
        if (n <= 0) break;
        got += static_cast<std::size_t>(n);
    }
    static constexpr char kPng[8] = {'\x89', 'P', 'N', 'G', '\r', '\n', '\x1a', '\n'};
    return got == sizeof signature && std::equal(signature, signature + 8, kPng);
}

// A value as a message quotes it: a string in quotes, anything else as JSON, each cut and with
// control bytes escaped (printable_field).
std::string describe(const json& value) {
    if (value.is_string()) return "\"" + printable_field(value.get_ref<const std::string&>(), 40) + "\"";
    return printable_field(value.dump(-1, ' ', false, json::error_handler_t::replace), 40);
}

// The longest OBJ path a screenshot may name (Linux's PATH_MAX).
constexpr std::size_t kMaxObjPathBytes = 4096;

// phonglab.render read into `scene` and `settings`. Every field phonglab has written since its
// first screenshots (size, model, camera, terms, obj) is required; the quality switches, added
// later, may be missing (the preset's view settings then stand); the GL strings and the
// phonglab version are informative. A bad value is an error naming the field, never a default
// (bad values are named before missing keys); a key this version does not know is a warning,
// for screenshots from a newer phonglab. One RenderChunk reads one chunk; inside it, a bad value
// is thrown as the Error that read() returns.
class RenderChunk {
public:
    explicit RenderChunk(std::string where) : where_(std::move(where)) {}

    Status read(const std::string& text, Scene& scene, ShotSettings& settings,
                std::vector<std::string>& warnings) {
        json render;
        try {
            render = json::parse(text);
        } catch (const json::exception& e) {
            return Error{where_ + "not valid JSON: " + printable_field(e.what(), 300)};
        }
        if (!render.is_object()) {
            return Error{where_ + "must be a JSON object, got " + describe(render)};
        }
        try {
            if (const json* size = required(render, "", "size")) {
                if (!is_size(*size)) {
                    fail("/size", "must be [width, height], whole numbers from 1 to " + std::to_string(kMaxImageSide) +
                                      ", got " + describe(*size));
                }
                settings.width = (*size)[0].get<int>();
                settings.height = (*size)[1].get<int>();
            }
            if (const json* model = object(required(render, "", "model"), "/model")) {
                if (const json* v = required(*model, "/model", "rotation_deg")) {
                    scene.transform.rotation_deg = vec3(*v, "/model/rotation_deg", 360.0);
                }
                if (const json* v = required(*model, "/model", "translation")) {
                    scene.transform.translation = vec3(*v, "/model/translation", 1000.0);
                }
                unknown_keys(*model, "/model", {"rotation_deg", "translation"}, warnings);
            }
            if (const json* camera = object(required(render, "", "camera"), "/camera")) {
                if (const json* v = required(*camera, "/camera", "target")) {
                    scene.camera.target = vec3(*v, "/camera/target", 1000.0);
                }
                unknown_keys(*camera, "/camera", {"target"}, warnings);
            }
            if (const json* terms = object(required(render, "", "terms"), "/terms")) {
                for (auto [key, target] : {std::pair{"diffuse", &scene.terms.diffuse}, std::pair{"specular", &scene.terms.specular},
                                           std::pair{"ambient", &scene.terms.ambient}, std::pair{"emissive", &scene.terms.emissive}}) {
                    if (const json* v = required(*terms, "/terms", key)) *target = boolean(*v, std::string("/terms/") + key);
                }
                unknown_keys(*terms, "/terms", {"diffuse", "specular", "ambient", "emissive"}, warnings);
            }
            for (auto [key, target] : {std::pair{"auto_tessellation", &scene.quality.auto_tessellation},
                                       std::pair{"exact_sphere", &scene.quality.exact_sphere},
                                       std::pair{"exact_teapot", &scene.quality.exact_teapot},
                                       std::pair{"exact_torus", &scene.quality.exact_torus},
                                       std::pair{"float_target", &scene.quality.float_target}}) {
                if (const auto it = render.find(key); it != render.end()) *target = boolean(*it, std::string("/") + key);
            }
            if (const auto it = render.find("msaa"); it != render.end()) {
                if (!it->is_number_integer() || (*it != 1 && *it != 4 && *it != 8)) {
                    fail("/msaa", "must be 1, 4 or 8, got " + describe(*it));
                }
                scene.quality.msaa = it->get<int>();
            }
            if (const json* obj = required(render, "", "obj")) settings.obj = obj_path(*obj);
            if (const auto it = render.find("materials"); it != render.end()) scene.mesh_materials = materials(*it, warnings);
            for (auto [key, target] : {std::pair{"gl_renderer", &settings.gl_renderer},
                                       std::pair{"gl_version", &settings.gl_version},
                                       std::pair{"gl_backend", &settings.gl_backend}}) {
                if (const auto it = render.find(key); it != render.end()) *target = string(*it, std::string("/") + key);
            }
            if (const auto it = render.find("phonglab_version"); it != render.end()) (void)string(*it, "/phonglab_version");
            unknown_keys(render, "", {"size", "model", "camera", "terms", "auto_tessellation", "exact_sphere", "exact_teapot", "exact_torus", "msaa",
                                      "float_target", "obj", "materials", "gl_renderer", "gl_version",
                                      "gl_backend", "phonglab_version"},
                         warnings);
            // A bad value is named first; then the first key missing.
            if (!missing_.empty()) throw Error{where_ + missing_.front()};
        } catch (const Error& error) {
            return error;
        }
        return {};
    }

private:
    [[noreturn]] void fail(const std::string& pointer, const std::string& why) {
        throw Error{where_ + pointer + ": " + why};
    }

    // The value at `key`, or nullptr when it is missing (noted, and reported once every value
    // that is there has been checked).
    const json* required(const json& parent, const std::string& pointer, const char* key) {
        const auto it = parent.find(key);
        if (it != parent.end()) return &*it;
        missing_.push_back((pointer.empty() ? "" : pointer + ": ") + "missing required key \"" + key + "\"");
        return nullptr;
    }

    const json* object(const json* value, const std::string& pointer) {
        if (value != nullptr && !value->is_object()) fail(pointer, "must be an object, got " + describe(*value));
        return value;
    }

    static bool is_size(const json& size) {
        if (!size.is_array() || size.size() != 2) return false;
        return std::all_of(size.begin(), size.end(), [](const json& side) {
            if (!side.is_number_integer()) return false;
            if (side.is_number_unsigned()) return side.get<std::uint64_t>() <= std::uint64_t(kMaxImageSide) && side.get<std::uint64_t>() >= 1;
            const std::int64_t n = side.get<std::int64_t>();
            return n >= 1 && n <= kMaxImageSide;
        });
    }

    glm::dvec3 vec3(const json& value, const std::string& pointer, double bound) {
        const std::string rule = "must be an array of 3 finite numbers within +-" + std::to_string(int(bound)) + ", got ";
        if (!value.is_array() || value.size() != 3) fail(pointer, rule + describe(value));
        glm::dvec3 v{};
        for (int k = 0; k < 3; ++k) {
            const json& component = value[std::size_t(k)];
            if (!component.is_number()) fail(pointer, rule + describe(value));
            v[k] = component.get<double>();
            if (!std::isfinite(v[k]) || std::abs(v[k]) > bound) fail(pointer, rule + describe(value));
        }
        return v;
    }

    // The OBJ's own materials, as the editor had them (Scene::mesh_materials).
    std::vector<NamedMaterial> materials(const json& value, std::vector<std::string>& warnings) {
        if (!value.is_array() || value.size() > kMaxShotMaterials) {
            fail("/materials", "must be an array of at most " + std::to_string(kMaxShotMaterials) +
                                   " materials, got " + describe(value));
        }
        std::vector<NamedMaterial> out;
        for (std::size_t i = 0; i < value.size(); ++i) {
            const std::string at = "/materials/" + std::to_string(i);
            const json& entry = value[i];
            if (!entry.is_object()) fail(at, "must be an object, got " + describe(entry));
            NamedMaterial m;
            if (const json* name = required(entry, at, "name")) {
                m.name = string(*name, at + "/name");
                if (m.name.empty() || m.name.size() > kMaxShotMaterialName || !is_valid_utf8(m.name)) {
                    fail(at + "/name", "must be a UTF-8 name of 1 to " + std::to_string(kMaxShotMaterialName) +
                                           " bytes, got " + describe(*name));
                }
            }
            for (auto [key, id, target] : {std::tuple{"ambient", ParamId::MaterialAmbient, &m.material.ambient},
                                           std::tuple{"diffuse", ParamId::MaterialDiffuse, &m.material.diffuse},
                                           std::tuple{"specular", ParamId::MaterialSpecular, &m.material.specular},
                                           std::tuple{"emissive", ParamId::MaterialEmissive, &m.material.emissive}}) {
                if (const json* v = required(entry, at, key)) {
                    const glm::dvec3 colour = vec3(*v, at + "/" + key, kMaxColourComponent);
                    if (const Status ok = check_vec3(param_spec(id), colour); !ok) fail(at + "/" + key, ok.error().message);
                    *target = glm::vec3(colour);
                }
            }
            if (const json* v = required(entry, at, "shininess")) {
                const double shininess = v->is_number() ? v->get<double>() : -1.0;
                const Status ok = check_scalar(param_spec(ParamId::Shininess), shininess);
                if (!v->is_number() || !ok) fail(at + "/shininess", "must be a number in the shininess range, got " + describe(*v));
                m.material.shininess = float(shininess);
            }
            if (const auto t = entry.find("diffuse_texture"); t != entry.end()) {
                m.material.diffuse_texture = file_path(*t, at + "/diffuse_texture");
            }
            if (const auto t = entry.find("texture_ambient"); t != entry.end()) {
                m.material.texture_ambient = boolean(*t, at + "/texture_ambient");
            }
            unknown_keys(entry, at, {"name", "ambient", "diffuse", "specular", "emissive", "shininess", "diffuse_texture",
                                     "texture_ambient"}, warnings);
            out.push_back(std::move(m));
        }
        return out;
    }

    bool boolean(const json& value, const std::string& pointer) {
        if (!value.is_boolean()) fail(pointer, "must be true or false, got " + describe(value));
        return value.get<bool>();
    }

    std::string string(const json& value, const std::string& pointer) {
        if (!value.is_string()) fail(pointer, "must be a string, got " + describe(value));
        return value.get<std::string>();
    }

    // The OBJ drawn instead of the shape ("" for none). Its path is quoted in messages and
    // opened: no control bytes (NUL included), no longer than a path can be.
    std::string obj_path(const json& value) {
        if (!value.is_string()) {
            fail("/obj", "must be a string (an OBJ file path, or \"\" for the scene's shape), got " + describe(value));
        }
        return file_path(value, "/obj");
    }
    std::string file_path(const json& value, const std::string& pointer) {
        if (!value.is_string()) fail(pointer, "must be a string (a file path), got " + describe(value));
        const std::string& path = value.get_ref<const std::string&>();
        if (path.size() > kMaxObjPathBytes) {
            fail(pointer, "must be a file path of at most " + std::to_string(kMaxObjPathBytes) + " bytes, got " +
                              std::to_string(path.size()) + " bytes");
        }
        for (const char c : path) {
            if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {
                fail(pointer, "a file path cannot hold control characters, got " + describe(value));
            }
        }
        return path;
    }

    void unknown_keys(const json& object, const std::string& pointer, std::initializer_list<const char*> known,
                      std::vector<std::string>& warnings) {
        for (const auto& item : object.items()) {
            const bool is_known = std::any_of(known.begin(), known.end(), [&](const char* k) { return item.key() == k; });
            if (!is_known) warnings.push_back(where_ + pointer + "/" + printable_field(item.key(), 60) + ": unknown key, ignored");
        }
    }

    std::string where_;  // "<file> [phonglab.render]: "
    std::vector<std::string> missing_;  // "missing required key" messages, in reading order
};

}  // namespace

PngText shot_text(const std::string& name, const Scene& scene, const ShotSettings& settings) {
    PngText text;
    Preset preset;
    preset.name = name;
    preset.scene = scene;
    if (const auto serialized = serialize_preset(preset); serialized.ok()) {
        text[kShotPresetKey] = serialized.value();
    }
    json render = {
        {"size", {settings.width, settings.height}},
        {"model", {{"rotation_deg", vec(scene.transform.rotation_deg)}, {"translation", vec(scene.transform.translation)}}},
        {"camera", {{"target", vec(scene.camera.target)}}},
        {"terms", {{"diffuse", scene.terms.diffuse}, {"specular", scene.terms.specular},
                   {"ambient", scene.terms.ambient}, {"emissive", scene.terms.emissive}}},
        {"auto_tessellation", scene.quality.auto_tessellation},
        {"exact_sphere", scene.quality.exact_sphere},
        {"exact_teapot", scene.quality.exact_teapot},
        {"exact_torus", scene.quality.exact_torus},
        {"msaa", scene.quality.msaa},
        {"float_target", scene.quality.float_target},
        {"obj", settings.obj},
        {"gl_renderer", settings.gl_renderer},
        {"gl_version", settings.gl_version},
        {"gl_backend", settings.gl_backend},
        {"phonglab_version", PHONGLAB_VERSION},
    };
    if (!scene.mesh_materials.empty()) {
        json materials = json::array();
        for (const NamedMaterial& m : scene.mesh_materials) {
            const Material& v = m.material;
            materials.push_back({{"name", m.name},
                                 {"ambient", vec(v.ambient)},
                                 {"diffuse", vec(v.diffuse)},
                                 {"specular", vec(v.specular)},
                                 {"emissive", vec(v.emissive)},
                                 {"shininess", v.shininess},
                                 {"diffuse_texture", v.diffuse_texture},
                                 {"texture_ambient", v.texture_ambient}});
        }
        render["materials"] = std::move(materials);
    }
    text[kShotRenderKey] = render.dump(2) + "\n";
    return text;
}

PresetResult load_scene_file(const std::filesystem::path& path, const Scene& base, ShotSettings* settings) {
    if (!is_png(path)) return load_preset(path, base);
    const std::string label = path.string();
    PngText text;
    std::vector<std::string> dropped;
    const Result<Image> picture = read_png(path, &text, &dropped);
    if (!picture) return Error{picture.error().message};
    // A text chunk libpng dropped may have been one of phonglab's: never "not a screenshot",
    // never a screenshot read without it.
    const std::string damaged = label + ": damaged screenshot metadata: ";
    if (!dropped.empty()) {
        const std::size_t more = dropped.size() - 1;
        if (more == 0) return Error{damaged + "a text chunk was dropped (" + dropped.front() + ")"};
        return Error{damaged + std::to_string(dropped.size()) + " text chunks were dropped (" +
                     dropped.front() + "; and " + std::to_string(more) + " more)"};
    }
    const auto preset_chunk = text.find(kShotPresetKey);
    const auto render_chunk = text.find(kShotRenderKey);
    if (preset_chunk == text.end() && render_chunk == text.end()) {
        return Error{label + ": not a phonglab screenshot (no \"" + kShotPresetKey +
                     "\" text chunk)"};
    }
    if (preset_chunk == text.end() || render_chunk == text.end()) {
        const char* missing = preset_chunk == text.end() ? kShotPresetKey : kShotRenderKey;
        return Error{damaged + "no \"" + missing +
                     "\" text chunk (a phonglab screenshot has both " + kShotPresetKey + " and " +
                     kShotRenderKey + ")"};
    }
    PresetResult result = parse_preset(preset_chunk->second, label + " [" + kShotPresetKey + "]", base);
    // parse_preset quotes what it read as it found it (a key, the token of a parse error): made
    // printable here, as everything phonglab quotes from a PNG is. Safe text comes out as it was.
    const auto printable = [](std::string& line) { line = printable_field(line, line.size()); };
    if (!result.ok()) {
        printable(result.error().message);
        return result;
    }
    Preset& preset = result.value();
    for (std::string& warning : preset.warnings) printable(warning);
    const std::string where = label + " [" + kShotRenderKey + "]: ";
    ShotSettings read;
    const Status render =
        RenderChunk(where).read(render_chunk->second, preset.scene, read, preset.warnings);
    if (!render.ok()) return render.error();
    const Status valid = validate(preset.scene);
    if (!valid.ok()) return Error{where + valid.error().message};
    if (settings) *settings = read;
    return result;
}

}  // namespace phonglab

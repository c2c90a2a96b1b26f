#include "presets/preset_io.hpp"

#include "renderer/params.hpp"

#include <nlohmann/json.hpp>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <system_error>

namespace phonglab {
namespace {

using nlohmann::json;

// Thrown inside the parser, caught at the top and turned into a PresetError.
struct Failure {
    std::string pointer;
    std::string why;
};

std::string describe(const json& value) {
    std::string text = value.dump();
    if (text.size() > 40) text = text.substr(0, 37) + "...";
    return text;
}

class Reader {
public:
    explicit Reader(std::vector<std::string>& unknown) : unknown_(unknown) {}

    const json& object(const json& parent, const std::string& pointer, const char* key,
                       bool required) {
        const json* value = find(parent, key);
        if (!value) {
            if (required) throw Failure{pointer, std::string("missing required key \"") + key + "\""};
            return null_;
        }
        if (!value->is_object()) throw Failure{pointer + "/" + key, "must be an object, got " + describe(*value)};
        return *value;
    }

    // Reads a parameter named by its table key; `key` is the last part of spec.key.
    void param(const json& parent, const std::string& pointer, const char* key, ParamId id,
               Scene& scene, bool required) {
        const json* value = find(parent, key);
        const std::string here = pointer + "/" + key;
        if (!value) {
            if (required) throw Failure{pointer, std::string("missing required key \"") + key + "\""};
            return;
        }
        const ParamSpec& spec = param_spec(id);
        glm::dvec3 v(0.0);
        if (is_vector(spec.kind)) {
            if (!value->is_array() || value->size() != 3) {
                throw Failure{here, "must be an array of 3 numbers, got " + describe(*value)};
            }
            for (std::size_t i = 0; i < 3; ++i) {
                if (!(*value)[i].is_number()) {
                    throw Failure{here + "/" + std::to_string(i), "must be a number, got " + describe((*value)[i])};
                }
                v[static_cast<int>(i)] = (*value)[i].get<double>();
            }
            if (auto problem = check_vec3(spec, v)) throw Failure{here, *problem};
        } else {
            if (!value->is_number()) throw Failure{here, "must be a number, got " + describe(*value)};
            v.x = value->get<double>();
            if (auto problem = check_scalar(spec, v.x)) throw Failure{here, *problem};
        }
        set_param(scene, id, v);
    }

    template <class E>
    void name(const json& parent, const std::string& pointer, const char* key,
              bool (*parse)(std::string_view, E&), E& out, const char* choices) {
        const json* value = find(parent, key);
        if (!value) return;
        const std::string here = pointer + "/" + key;
        if (!value->is_string() || !parse(value->get<std::string>(), out)) {
            throw Failure{here, std::string("must be one of ") + choices + ", got " + describe(*value)};
        }
    }

    // Records keys of `object` that nobody asked for.
    void check_unknown(const json& object, const std::string& pointer,
                       std::initializer_list<const char*> known) {
        if (!object.is_object()) return;
        for (const auto& item : object.items()) {
            bool found = false;
            for (const char* k : known) found = found || item.key() == k;
            if (!found) unknown_.push_back(pointer + "/" + item.key());
        }
    }

private:
    static const json* find(const json& parent, const char* key) {
        if (!parent.is_object()) return nullptr;
        auto it = parent.find(key);
        return it == parent.end() ? nullptr : &*it;
    }

    std::vector<std::string>& unknown_;
    const json null_;
};

Preset read_document(const json& doc, const Scene& base, std::vector<std::string>& unknown) {
    if (!doc.is_object()) throw Failure{"", "the document must be a JSON object, got " + describe(doc)};
    Reader read(unknown);
    const auto format = doc.find("format");
    if (format == doc.end()) throw Failure{"", "missing required key \"format\""};
    if (*format != "phonglab.preset") {
        throw Failure{"/format", "must be \"phonglab.preset\", got " + describe(*format)};
    }
    const auto version = doc.find("version");
    if (version == doc.end()) throw Failure{"", "missing required key \"version\""};
    if (!version->is_number_integer()) throw Failure{"/version", "must be an integer, got " + describe(*version)};
    if (version->get<long long>() != kPresetVersion) {
        throw Failure{"/version", "version " + version->dump() + " is not supported (this program reads version " +
                                      std::to_string(kPresetVersion) + ")"};
    }

    Preset preset;
    preset.scene = base;
    Scene& scene = preset.scene;
    if (auto name = doc.find("name"); name != doc.end()) {
        if (!name->is_string()) throw Failure{"/name", "must be a string, got " + describe(*name)};
        preset.name = name->get<std::string>();
    }
    read.check_unknown(doc, "", {"format", "version", "name", "material", "light", "view"});

    const json& material = read.object(doc, "", "material", true);
    read.param(material, "/material", "ambient", ParamId::MaterialAmbient, scene, true);
    read.param(material, "/material", "diffuse", ParamId::MaterialDiffuse, scene, true);
    read.param(material, "/material", "specular", ParamId::MaterialSpecular, scene, true);
    read.param(material, "/material", "emissive", ParamId::MaterialEmissive, scene, true);
    read.param(material, "/material", "shininess", ParamId::Shininess, scene, true);
    read.check_unknown(material, "/material", {"ambient", "diffuse", "specular", "emissive", "shininess"});

    const json& light = read.object(doc, "", "light", false);
    read.param(light, "/light", "direction", ParamId::LightDirection, scene, false);
    read.param(light, "/light", "ambient", ParamId::LightAmbient, scene, false);
    read.param(light, "/light", "diffuse", ParamId::LightDiffuse, scene, false);
    read.param(light, "/light", "specular", ParamId::LightSpecular, scene, false);
    read.check_unknown(light, "/light", {"direction", "ambient", "diffuse", "specular"});

    const json& view = read.object(doc, "", "view", false);
    read.name(view, "/view", "shape", parse_shape, scene.shape, "\"sphere\", \"cube\", \"plane\", \"torus\"");
    read.param(view, "/view", "tessellation", ParamId::Tessellation, scene, false);
    read.param(view, "/view", "background", ParamId::Background, scene, false);
    read.check_unknown(view, "/view", {"shape", "tessellation", "background", "camera", "model", "output"});
    const json& camera = read.object(view, "/view", "camera", false);
    read.param(camera, "/view/camera", "distance", ParamId::CameraDistance, scene, false);
    read.param(camera, "/view/camera", "azimuth_deg", ParamId::CameraAzimuth, scene, false);
    read.param(camera, "/view/camera", "elevation_deg", ParamId::CameraElevation, scene, false);
    read.param(camera, "/view/camera", "fov_y_deg", ParamId::CameraFovY, scene, false);
    read.check_unknown(camera, "/view/camera", {"distance", "azimuth_deg", "elevation_deg", "fov_y_deg"});
    const json& model = read.object(view, "/view", "model", false);
    read.param(model, "/view/model", "scale", ParamId::ModelScale, scene, false);
    read.check_unknown(model, "/view/model", {"scale"});
    const json& output = read.object(view, "/view", "output", false);
    read.name(output, "/view/output", "tone_map", parse_tone_map, scene.output.tone_map, "\"clamp\", \"reinhard\"");
    read.name(output, "/view/output", "encoding", parse_encoding, scene.output.encoding, "\"linear\", \"srgb\"");
    read.check_unknown(output, "/view/output", {"tone_map", "encoding"});
    return preset;
}

// 1-based line and column of a byte offset.
std::string line_column(const std::string& text, std::size_t byte) {
    std::size_t line = 1, column = 1;
    for (std::size_t i = 0; i < byte && i < text.size(); ++i) {
        if (text[i] == '\n') {
            ++line;
            column = 1;
        } else {
            ++column;
        }
    }
    return std::to_string(line) + ":" + std::to_string(column);
}

}  // namespace

PresetResult parse_preset(const std::string& text, const std::string& file_label, const Scene& base) {
    if (text.empty()) return PresetError{file_label + ": the file is empty"};
    json doc;
    try {
        doc = json::parse(text);
    } catch (const json::parse_error& e) {
        std::string what = e.what();
        if (auto colon = what.find(": "); colon != std::string::npos) what = what.substr(colon + 2);
        return PresetError{file_label + ":" + line_column(text, e.byte > 0 ? e.byte - 1 : 0) +
                           ": not valid JSON: " + what};
    } catch (const json::exception& e) {
        // nlohmann reports a number too large for a double (1e400) as out_of_range, with no
        // position.
        std::string what = e.what();
        if (auto bracket = what.find("] "); bracket != std::string::npos) what = what.substr(bracket + 2);
        return PresetError{file_label + ": not valid JSON: " + what};
    }
    std::vector<std::string> unknown;
    try {
        Preset preset = read_document(doc, base, unknown);
        for (const std::string& pointer : unknown) {
            preset.warnings.push_back(file_label + ": " + pointer + ": unknown key, ignored");
        }
        return preset;
    } catch (const Failure& failure) {
        return PresetError{file_label + ": " + (failure.pointer.empty() ? "/" : failure.pointer) +
                           ": " + failure.why};
    }
}

PresetResult load_preset(const std::filesystem::path& path, const Scene& base) {
    const std::string label = path.string();
    std::error_code ec;
    const auto status = std::filesystem::status(path, ec);
    if (ec || !std::filesystem::exists(status)) return PresetError{label + ": no such file"};
    if (!std::filesystem::is_regular_file(status)) return PresetError{label + ": not a regular file"};
    const auto size = std::filesystem::file_size(path, ec);
    if (!ec && size > kMaxPresetBytes) {
        return PresetError{label + ": the file is " + std::to_string(size) + " bytes, over the " +
                           std::to_string(kMaxPresetBytes) + "-byte limit for presets"};
    }
    std::ifstream in(path, std::ios::binary);
    if (!in) return PresetError{label + ": cannot open: " + std::strerror(errno)};
    std::ostringstream buffer;
    buffer << in.rdbuf();
    if (in.bad()) return PresetError{label + ": read error: " + std::strerror(errno)};
    return parse_preset(buffer.str(), label, base);
}

}  // namespace phonglab

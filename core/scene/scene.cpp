#include "core/scene/scene.hpp"

#include <array>
#include <utility>

namespace phonglab {
namespace {

constexpr std::array<std::pair<Shape, std::string_view>, 5> kShapes{{
    {Shape::Sphere, "sphere"}, {Shape::Cube, "cube"}, {Shape::Plane, "plane"}, {Shape::Torus, "torus"},
    {Shape::Teapot, "teapot"}}};
constexpr std::array<std::pair<ToneMap, std::string_view>, 2> kToneMaps{{
    {ToneMap::Clamp, "clamp"}, {ToneMap::Reinhard, "reinhard"}}};
constexpr std::array<std::pair<Encoding, std::string_view>, 2> kEncodings{{
    {Encoding::Linear, "linear"}, {Encoding::Srgb, "srgb"}}};
constexpr std::array<std::pair<ShadingFrequency, std::string_view>, 3> kFrequencies{{
    {ShadingFrequency::Flat, "flat"}, {ShadingFrequency::Vertex, "vertex"}, {ShadingFrequency::Fragment, "fragment"}}};
constexpr std::array<std::pair<SpecularModel, std::string_view>, 2> kSpeculars{{
    {SpecularModel::Phong, "phong"}, {SpecularModel::Blinn, "blinn"}}};

constexpr std::array<std::pair<RectMode, std::string_view>, 3> kRectModes{{
    {RectMode::Exact, "exact"}, {RectMode::Point, "point"}, {RectMode::Grid, "grid"}}};

constexpr std::array<std::pair<LightType, std::string_view>, 4> kLightTypes{{
    {LightType::Directional, "directional"}, {LightType::Point, "point"}, {LightType::Spot, "spot"}, {LightType::Rect, "rect"}}};

template <class E, std::size_t N>
std::string_view name_of(const std::array<std::pair<E, std::string_view>, N>& names, E value) {
    for (const auto& [e, name] : names) {
        if (e == value) return name;
    }
    return "?";
}

template <class E, std::size_t N>
bool value_of(const std::array<std::pair<E, std::string_view>, N>& names, std::string_view text,
              E& out) {
    for (const auto& [e, name] : names) {
        if (name == text) {
            out = e;
            return true;
        }
    }
    return false;
}

}  // namespace

const Material& material_of_group(const Scene& scene, std::string_view group) {
    for (const NamedMaterial& m : scene.mesh_materials) {
        if (m.name == group) return m.material;
    }
    return scene.material;
}

const Light& key_light(const Scene& scene) {
    static const Light kDefault;
    return scene.lights.empty() ? kDefault : scene.lights.front();
}

Light& key_light(Scene& scene) {
    if (scene.lights.empty()) scene.lights.emplace_back();
    return scene.lights.front();
}

std::string_view to_string(Shape shape) { return name_of(kShapes, shape); }
std::string_view to_string(ToneMap tone_map) { return name_of(kToneMaps, tone_map); }
std::string_view to_string(Encoding encoding) { return name_of(kEncodings, encoding); }
bool parse_shape(std::string_view text, Shape& out) { return value_of(kShapes, text, out); }
std::string shape_names(bool quoted) {
    std::string out;
    for (const auto& [shape, name] : kShapes) {
        if (!out.empty()) out += ", ";
        out += quoted ? "\"" + std::string(name) + "\"" : std::string(name);
    }
    return out;
}
bool has_analytic_form(Shape shape) { return shape != Shape::Teapot; }

bool uses_exact_teapot(const Scene& scene) { return scene.quality.exact_teapot && scene.shape == Shape::Teapot; }
bool uses_exact_torus(const Scene& scene) { return scene.quality.exact_torus && scene.shape == Shape::Torus; }
bool parse_tone_map(std::string_view text, ToneMap& out) { return value_of(kToneMaps, text, out); }
bool parse_encoding(std::string_view text, Encoding& out) { return value_of(kEncodings, text, out); }
std::string_view to_string(ShadingFrequency f) { return name_of(kFrequencies, f); }
std::string_view to_string(SpecularModel m) { return name_of(kSpeculars, m); }
std::string_view to_string(LightType t) { return name_of(kLightTypes, t); }
bool parse_light_type(std::string_view text, LightType& out) { return value_of(kLightTypes, text, out); }
bool parse_frequency(std::string_view text, ShadingFrequency& out) { return value_of(kFrequencies, text, out); }
bool parse_specular(std::string_view text, SpecularModel& out) { return value_of(kSpeculars, text, out); }
std::string_view to_string(RectMode m) { return name_of(kRectModes, m); }
bool parse_rect_mode(std::string_view text, RectMode& out) { return value_of(kRectModes, text, out); }

}  // namespace phonglab

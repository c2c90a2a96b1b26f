#include "core/scene/params.hpp"

#include "core/scene/quality_budget.hpp"

#include "core/scene/camera.hpp"
#include "core/geometry/mesh.hpp"
#include "core/support/number_text.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <array>
#include <cassert>
#include <charconv>
#include <cmath>
#include <limits>
#include <span>

namespace phonglab {
namespace {

constexpr double kC = kMaxColourComponent;

constexpr std::array kTable{
    ParamSpec{ParamId::LightDiffuse, "light.diffuse", "s_d", "light diffuse", ParamKind::Colour, 0, kC, false},
    ParamSpec{ParamId::LightSpecular, "light.specular", "s_s", "light specular", ParamKind::Colour, 0, kC, false},
    ParamSpec{ParamId::LightAmbient, "light.ambient", "s_a", "light ambient", ParamKind::Colour, 0, kC, false},
    ParamSpec{ParamId::LightDirection, "light.direction", "l", "direction towards the light", ParamKind::Direction, -1e30, 1e30, false},
    ParamSpec{ParamId::MaterialDiffuse, "material.diffuse", "m_d", "material diffuse", ParamKind::Colour, 0, kC, false},
    ParamSpec{ParamId::MaterialSpecular, "material.specular", "m_s", "material specular", ParamKind::Colour, 0, kC, false},
    ParamSpec{ParamId::MaterialAmbient, "material.ambient", "m_a", "material ambient", ParamKind::Colour, 0, kC, false},
    ParamSpec{ParamId::MaterialEmissive, "material.emissive", "m_e", "material emissive", ParamKind::Colour, 0, kC, false},
    ParamSpec{ParamId::Shininess, "material.shininess", "sh", "shininess (Phong exponent)", ParamKind::Scalar, 0, kMaxShininess, true, 1, 2048},
    ParamSpec{ParamId::Tessellation, "view.tessellation", "", "tessellation level", ParamKind::Integer, kMinTessellation, kMaxTessellation, false},
    ParamSpec{ParamId::CameraDistance, "view.camera.distance", "", "camera distance", ParamKind::Scalar, 0.5, 50, true},
    ParamSpec{ParamId::CameraFovY, "view.camera.fov_y_deg", "", "vertical field of view (degrees)", ParamKind::Scalar, 5, 120, false},
    ParamSpec{ParamId::CameraAzimuth, "view.camera.azimuth_deg", "", "camera azimuth (degrees)", ParamKind::Scalar, -360, 360, false},
    ParamSpec{ParamId::CameraElevation, "view.camera.elevation_deg", "", "camera elevation (degrees)", ParamKind::Scalar, -89, 89, false},
    ParamSpec{ParamId::ModelScale, "view.model.scale", "", "model scale (per axis)", ParamKind::Scale, 1e-4, 1e4, true},
    ParamSpec{ParamId::Background, "view.background", "", "background colour", ParamKind::Colour, 0, kC, false},
    ParamSpec{ParamId::MaxError, "view.quality.max_error", "", "accuracy budget (8-bit levels of interior error; 0: manual quality)",
              ParamKind::Scalar, 0, kMaxErrorBudget, false},
    ParamSpec{ParamId::MaxEdgeError, "view.quality.max_edge_error", "",
              "silhouette budget (8-bit levels: the outline's mean error against a perfectly antialiased edge; 0: MSAA as set)",
              ParamKind::Scalar, 0, kMaxEdgeBudget, false},
};

// The fields of point and spot lights, checked for every light (shared table rules: a
// component outside [min, max] is refused with the same words).
constexpr std::array kLightTable{
    ParamSpec{ParamId::LightDirection, "position", "p_l", "light position", ParamKind::Scale, -kMaxLightPosition, kMaxLightPosition, false},
    ParamSpec{ParamId::LightDirection, "attenuation", "k", "attenuation k_c, k_l, k_q", ParamKind::Scale, 0, 1000, true},
    ParamSpec{ParamId::LightDirection, "inner_deg", "", "spot inner half-angle (degrees)", ParamKind::Scalar, 0, 90, false},
    ParamSpec{ParamId::LightDirection, "outer_deg", "", "spot outer half-angle (degrees)", ParamKind::Scalar, 0, 90, false},
    ParamSpec{ParamId::LightDirection, "edges", "u, v", "rect light edge vector", ParamKind::Scale, -kMaxLightPosition, kMaxLightPosition, false},
};

// Every range of both tables lies within float, so no value that passes the range check in
// double becomes infinite where a field rounds it to float.
constexpr bool fits_in_float(std::span<const ParamSpec> table) {
    constexpr double kFloatMax = static_cast<double>(std::numeric_limits<float>::max());
    for (const ParamSpec& spec : table) {
        if (!(spec.min >= -kFloatMax && spec.max <= kFloatMax)) return false;
    }
    return true;
}
static_assert(fits_in_float(kTable) && fits_in_float(kLightTable), "a range end beyond float");

// Whole numbers in full (1000000, not 1e+06), the rest with the fewest significant digits that
// read back as the same value, in printf's %g layout (0.0001, 1e-05, 1.0000000000000002e+30): a
// message shows exactly why a value fails.
template <class T>
std::string format_exact(T value) {
    return exact_decimal(value);
}

// Fields of the model stored as float (colours, the direction, shininess, the background, and
// every field of a light); the rest are double (camera, model scale) or int (tessellation).
bool stored_as_float(ParamId id) {
    switch (id) {
        case ParamId::Shininess: return true;
        case ParamId::Tessellation:
        case ParamId::CameraDistance:
        case ParamId::CameraFovY:
        case ParamId::CameraAzimuth:
        case ParamId::CameraElevation:
        case ParamId::MaxError:
        case ParamId::MaxEdgeError:
        case ParamId::ModelScale: return false;
        default: return is_vector(param_spec(id).kind);
    }
}

double largest_component(const glm::dvec3& value) {
    return std::max({std::abs(value.x), std::abs(value.y), std::abs(value.z)});
}

// The shading's safe_normalize (shaders/phong_model.glsl) gives no direction at all when every
// component is at most 1e-30 in size: for a value as read, 1e-30 in double; for one held as
// floats, 1e-30 as a float, as the shading compares it.
Status check_direction(const ParamSpec& spec, const glm::dvec3& value, bool as_float) {
    if (spec.kind != ParamKind::Direction) return {};
    const bool none = as_float ? !has_float_direction(value) : !(largest_component(value) > kMinDirectionComponent);
    if (none) return Error{"must be a non-zero direction (a component larger than 1e-30 in size)"};
    return {};
}

// What a field holds, checked: a float field takes any float that an in-range value rounds to,
// so [min, max] with each end rounded to float (1e30 is held as 1.0000000150474662e30, in range);
// the message is check_scalar's, the value printed as the shortest text of the float.
Status check_stored(const ParamSpec& spec, double value, bool as_float) {
    if (!as_float) return check_scalar(spec, value);
    const auto low = static_cast<double>(static_cast<float>(spec.min));
    const auto high = static_cast<double>(static_cast<float>(spec.max));
    if (std::isfinite(value) && value >= low && value <= high) return {};
    const std::string range = "[" + format_number(spec.min) + ", " + format_number(spec.max) + "]";
    return Error{"must be a number in " + range + ", got " +
                 format_exact(static_cast<float>(value))};
}

// `problem` with `prefix` in front of its message ("lights[1].position: " + ...).
Status prefixed(const std::string& prefix, const Status& problem) {
    if (problem.ok()) return {};
    return Error{prefix + problem.error().message};
}

// Each component of `value` checked by `check` (check_scalar or check_stored), then its direction.
template <class Check>
Status check_components(const ParamSpec& spec, const glm::dvec3& value, bool as_float,
                        Check check) {
    static constexpr std::array<const char*, 3> kComponent{"[0]", "[1]", "[2]"};
    for (std::size_t i = 0; i < 3; ++i) {
        const Status checked = check(value[int(i)]);
        if (!checked.ok()) {
            return prefixed(std::string("component ") + kComponent[i] + " ", checked);
        }
    }
    return check_direction(spec, value, as_float);
}

Status check_stored_vec3(const ParamSpec& spec, const glm::dvec3& value, bool as_float) {
    return check_components(spec, value, as_float,
                            [&](double v) { return check_stored(spec, v, as_float); });
}

}  // namespace

std::string format_number(double value) { return format_exact(value); }

std::span<const ParamSpec> param_table() { return kTable; }

const ParamSpec& param_spec(ParamId id) {
    for (const ParamSpec& spec : kTable) {
        if (spec.id == id) return spec;
    }
    assert(!"param_spec: id missing from the table");
    return kTable.front();
}

Status check_scalar(const ParamSpec& spec, double value) {
    const std::string range = "[" + format_number(spec.min) + ", " + format_number(spec.max) + "]";
    if (!std::isfinite(value) || value < spec.min || value > spec.max) {
        return Error{"must be a number in " + range + ", got " + format_number(value)};
    }
    if (spec.kind == ParamKind::Integer && value != std::floor(value)) {
        return Error{"must be an integer in " + range + ", got " + format_number(value)};
    }
    return {};
}

Status check_vec3(const ParamSpec& spec, const glm::dvec3& value) {
    return check_components(spec, value, false, [&](double v) { return check_scalar(spec, v); });
}

bool has_float_direction(const glm::dvec3& stored) {
    return largest_component(stored) > static_cast<double>(static_cast<float>(kMinDirectionComponent));
}

bool is_vector(ParamKind kind) {
    return kind == ParamKind::Colour || kind == ParamKind::Direction || kind == ParamKind::Scale;
}

glm::dvec3 get_param(const Scene& scene, ParamId id) {
    const auto scalar = [](double v) { return glm::dvec3(v, 0.0, 0.0); };
    switch (id) {
        case ParamId::LightDiffuse: return glm::dvec3(key_light(scene).diffuse);
        case ParamId::LightSpecular: return glm::dvec3(key_light(scene).specular);
        case ParamId::LightAmbient: return glm::dvec3(key_light(scene).ambient);
        case ParamId::LightDirection: return glm::dvec3(key_light(scene).direction);
        case ParamId::MaterialDiffuse: return glm::dvec3(scene.material.diffuse);
        case ParamId::MaterialSpecular: return glm::dvec3(scene.material.specular);
        case ParamId::MaterialAmbient: return glm::dvec3(scene.material.ambient);
        case ParamId::MaterialEmissive: return glm::dvec3(scene.material.emissive);
        case ParamId::Shininess: return scalar(scene.material.shininess);
        case ParamId::Tessellation: return scalar(scene.tessellation);
        case ParamId::CameraDistance: return scalar(scene.camera.distance);
        case ParamId::CameraFovY: return scalar(scene.camera.fov_y_deg);
        case ParamId::CameraAzimuth: return scalar(scene.camera.azimuth_deg);
        case ParamId::CameraElevation: return scalar(scene.camera.elevation_deg);
        case ParamId::ModelScale: return scene.transform.scale;
        case ParamId::Background: return glm::dvec3(scene.background);
        case ParamId::MaxError: return scalar(scene.quality.max_error);
        case ParamId::MaxEdgeError: return scalar(scene.quality.max_edge_error);
    }
    return glm::dvec3(0.0);
}

void set_param(Scene& scene, ParamId id, const glm::dvec3& value) {
    const glm::vec3 colour(value);
    const auto single = static_cast<float>(value.x);
    switch (id) {
        case ParamId::LightDiffuse: key_light(scene).diffuse = colour; return;
        case ParamId::LightSpecular: key_light(scene).specular = colour; return;
        case ParamId::LightAmbient: key_light(scene).ambient = colour; return;
        case ParamId::LightDirection: key_light(scene).direction = colour; return;
        case ParamId::MaterialDiffuse: scene.material.diffuse = colour; return;
        case ParamId::MaterialSpecular: scene.material.specular = colour; return;
        case ParamId::MaterialAmbient: scene.material.ambient = colour; return;
        case ParamId::MaterialEmissive: scene.material.emissive = colour; return;
        case ParamId::Shininess: scene.material.shininess = single; return;
        case ParamId::Tessellation: scene.tessellation = static_cast<int>(std::lround(value.x)); return;
        case ParamId::CameraDistance: scene.camera.distance = value.x; return;
        case ParamId::CameraFovY: scene.camera.fov_y_deg = value.x; return;
        case ParamId::CameraAzimuth: scene.camera.azimuth_deg = value.x; return;
        case ParamId::CameraElevation: scene.camera.elevation_deg = value.x; return;
        case ParamId::ModelScale: scene.transform.scale = value; return;
        case ParamId::Background: scene.background = colour; return;
        case ParamId::MaxError: scene.quality.max_error = value.x; return;
        case ParamId::MaxEdgeError: scene.quality.max_edge_error = value.x; return;
    }
}

glm::dvec3 default_param(ParamId id) { return get_param(Scene{}, id); }

std::optional<std::pair<int, int>> parse_image_size(std::string_view text, int min_side, int max_side) {
    const auto x = text.find('x');
    if (x == std::string_view::npos) return std::nullopt;
    const auto side = [&](std::string_view part) -> std::optional<int> {
        int value = 0;
        const auto [end, ec] = std::from_chars(part.data(), part.data() + part.size(), value);
        if (part.empty() || ec != std::errc{} || end != part.data() + part.size()) return std::nullopt;
        if (value < min_side || value > max_side) return std::nullopt;
        return value;
    };
    const auto w = side(text.substr(0, x)), h = side(text.substr(x + 1));
    if (!w || !h) return std::nullopt;
    return std::pair{*w, *h};
}

std::span<const ParamSpec> light_field_table() { return kLightTable; }

namespace {

// One light's fields, checked as they are held (floats); messages name the field ("position: ").
Status validate_light(const Light& light) {
    Scene one;
    one.lights = {light};
    for (const auto& [id, field] : {std::pair{ParamId::LightDirection, "direction"},
                                    std::pair{ParamId::LightAmbient, "ambient"},
                                    std::pair{ParamId::LightDiffuse, "diffuse"},
                                    std::pair{ParamId::LightSpecular, "specular"}}) {
        const Status checked = check_stored_vec3(param_spec(id), get_param(one, id), true);
        if (!checked.ok()) return prefixed(std::string(field) + ": ", checked);
    }
    Status checked = check_stored_vec3(kLightTable[0], glm::dvec3(light.position), true);
    if (!checked.ok()) return prefixed("position: ", checked);
    checked = check_stored_vec3(kLightTable[1], glm::dvec3(light.attenuation), true);
    if (!checked.ok()) return prefixed("attenuation: ", checked);
    if (!(light.attenuation.x >= kMinConstantAttenuation)) {
        return Error{"attenuation: k_c (component [0]) must be at least 0.001, so "
                     "1 / (k_c + k_l d + k_q d^2) stays finite, got " +
                     format_exact(light.attenuation.x)};
    }
    checked = check_stored(kLightTable[2], light.inner_deg, true);
    if (!checked.ok()) return prefixed("inner_deg: ", checked);
    checked = check_stored(kLightTable[3], light.outer_deg, true);
    if (!checked.ok()) return prefixed("outer_deg: ", checked);
    if (light.inner_deg > light.outer_deg) {
        return Error{"inner_deg: must be at most outer_deg (" + format_exact(light.outer_deg) +
                     "), got " + format_exact(light.inner_deg)};
    }
    for (int e = 0; e < 2; ++e) {
        checked = check_stored_vec3(kLightTable[4], glm::dvec3(e == 0 ? light.edge_u : light.edge_v), true);
        if (!checked.ok()) return prefixed("edges[" + std::to_string(e) + "]: ", checked);
    }
    if (light.type == LightType::Rect) return check_rect_area(light.edge_u, light.edge_v);
    return {};
}

}  // namespace

Status check_rect_area(const glm::vec3& u, const glm::vec3& v) {
    const double area = glm::length(glm::cross(glm::dvec3(u), glm::dvec3(v)));
    if (!(area >= kMinRectArea)) {
        return Error{"edges: a rect light needs two edges that span an area (|u x v| at least " +
                     format_exact(kMinRectArea) + "), got |u x v| = " + format_exact(area)};
    }
    return {};
}

Status validate_lights(const std::vector<Light>& lights) {
    if (lights.size() > std::size_t(kMaxLights)) {
        return Error{"lights: at most " + std::to_string(kMaxLights) + " lights, got " +
                     std::to_string(lights.size())};
    }
    for (std::size_t i = 0; i < lights.size(); ++i) {
        const Status checked = validate_light(lights[i]);
        if (!checked.ok()) return prefixed("lights[" + std::to_string(i) + "].", checked);
    }
    return {};
}

Status validate(const Scene& scene) {
    for (const ParamSpec& spec : kTable) {
        const glm::dvec3 value = get_param(scene, spec.id);
        const bool as_float = stored_as_float(spec.id);
        const Status checked = is_vector(spec.kind) ? check_stored_vec3(spec, value, as_float)
                                                    : check_stored(spec, value.x, as_float);
        if (!checked.ok()) return prefixed(std::string(spec.key) + ": ", checked);
    }
    const Status model = check_model_matrix(model_matrix(scene.transform));
    if (!model.ok()) return prefixed("view.model: ", model);
    if (scene.quality.rect_grid < 1 || scene.quality.rect_grid > kMaxRectGrid) {
        return Error{"view.quality.rect_grid: must be a whole number from 1 to " + std::to_string(kMaxRectGrid) +
                     ", got " + std::to_string(scene.quality.rect_grid)};
    }
    return validate_lights(scene.lights);
}

}  // namespace phonglab

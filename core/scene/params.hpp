// The one table of parameter ranges and defaults. Sliders, validation (presets, CLI) and tests
// all read it; nothing else states a range.
#pragma once

#include "core/scene/scene.hpp"
#include "core/support/result.hpp"

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace phonglab {

// Colour, Direction and Scale are three components, each within [min, max]; Scalar and Integer
// one value.
enum class ParamKind : unsigned char { Colour, Scalar, Integer, Direction, Scale };

enum class ParamId : unsigned char {
    LightDiffuse,      // s_d
    LightSpecular,     // s_s
    LightAmbient,      // s_a
    LightDirection,    // l (towards the light)
    MaterialDiffuse,   // m_d
    MaterialSpecular,  // m_s
    MaterialAmbient,   // m_a
    MaterialEmissive,  // m_e
    Shininess,         // sh
    Tessellation,
    CameraDistance,
    CameraFovY,
    CameraAzimuth,
    CameraElevation,
    ModelScale,
    Background,
    MaxError,      // the accuracy budget (Quality::max_error, quality_budget.hpp)
    MaxEdgeError,  // the silhouette budget (Quality::max_edge_error)
};

struct ParamSpec {
    ParamId id;
    std::string_view key;     // the name in presets and on the command line
    std::string_view symbol;  // the symbol in the formula, e.g. "m_s"
    std::string_view label;   // e.g. "material specular"
    ParamKind kind;
    double min;               // for colours and directions: per component
    double max;
    bool logarithmic;         // slider is logarithmic (shininess)
    // The slider's travel where it is narrower than [min, max] (both 0: the whole range): the
    // values people use get the travel, the rest of the range is typed (shininess: 1 to 2048
    // dragged, 0 to 1e5 typed in the exact field).
    double slider_min = 0;
    double slider_max = 0;
};

// The slider's range of a spec: [slider_min, slider_max] when set, else [min, max].
inline std::pair<double, double> slider_range(const ParamSpec& spec) {
    if (spec.slider_max > spec.slider_min) return {spec.slider_min, spec.slider_max};
    return {spec.min, spec.max};
}

// Upper bound of any colour component (HDR values above 1 are allowed up to this).
inline constexpr double kMaxColourComponent = 64.0;
// Shininess from 0 up to 1e5: the stable evaluation keeps the highlight accurate there (README
// "At the extremes"); above it the highlight is narrower than a pixel of any practical picture.
inline constexpr double kMaxShininess = 1e5;
// A light direction needs one component larger than this in size (shaders/phong_model.glsl).
inline constexpr double kMinDirectionComponent = 1e-30;

std::span<const ParamSpec> param_table();
const ParamSpec& param_spec(ParamId id);

// Checks one value against its spec, in double, on the value as read (a file's number, a
// script's), before anything rounds it to the float a field may store it in; fails with an
// explanation ("must be a number in [0, 10000], got -1"), succeeds when it is valid.
// Non-finite values are always invalid. Numbers in messages are exact: whole numbers in full,
// the rest as the shortest text that reads back as the same double ("[-1e+30, 1e+30], got
// 1.0000000000000001e+30"). check_vec3 checks each component, then that a Direction is not zero.
Status check_scalar(const ParamSpec& spec, double value);
// A number as these messages print it: whole numbers in full (100000), the rest with the fewest
// significant digits that read back as the same double, in printf's %g layout (0.0001, 1e-05).
std::string format_number(double value);
Status check_vec3(const ParamSpec& spec, const glm::dvec3& value);

bool is_vector(ParamKind kind);

// Whether a direction held as floats (each component a float, widened) has one as the shading
// sees it: a component larger in size than 1e-30 as a float (1.0000000031710769e-30,
// shaders/phong_model.glsl kMinComponent). A direction that passes check_vec3 in double can round
// to one that has none (1.000000001e-30 rounds to 1e-30f); validate() checks float directions so.
bool has_float_direction(const glm::dvec3& stored);

// The value of one parameter in a scene, widened to double (scalars in x, y = z = 0), and the
// default: the value in a default-constructed Scene, whose member initialisers (scene.hpp) are
// the one place defaults are written.
glm::dvec3 get_param(const Scene& scene, ParamId id);
void set_param(Scene& scene, ParamId id, const glm::dvec3& value);
glm::dvec3 default_param(ParamId id);

// Image sizes "WIDTHxHEIGHT" (512x512), each side in [min_side, max_side]; nothing when the
// text is not exactly that. One parser for the command line, scripts and the window size.
inline constexpr int kMaxImageSide = 8192;
std::optional<std::pair<int, int>> parse_image_size(std::string_view text, int min_side = 1,
                                                    int max_side = kMaxImageSide);

// Point and spot lights: positions within this of the origin (each component), k_c at least this.
inline constexpr double kMaxLightPosition = 1e4;
inline constexpr double kMinConstantAttenuation = 1e-3;
// The ranges of a light's other fields (position, attenuation, inner_deg, outer_deg, edges), keyed by
// field name; validate_lights() checks them for every light.
std::span<const ParamSpec> light_field_table();
// Every light of a list: at most kMaxLights, each field in range, inner_deg <= outer_deg.
// Problems read "lights[1].attenuation: ...".
Status validate_lights(const std::vector<Light>& lights);
// A rect light's edges span at least this area (|u x v|, in the scene's units squared).
inline constexpr double kMinRectArea = 1e-12;
// Whether u and v span a rect light: "edges: ..." when they do not (parallel or zero).
Status check_rect_area(const glm::vec3& u, const glm::vec3& v);

// Validates a whole scene against the table. Fails with the first problem as "<key>: <why>";
// succeeds when every value is in range. A field stored as float (colours, the direction,
// shininess, the background, every field of a light) holds an in-range value rounded to float,
// which may lie just outside the range in double (1e30 is held as 1.0000000150474662e30): such a
// field is checked against its range with both ends rounded to float, so that whatever passed
// check_scalar before rounding passes validate() after it; its value is printed as the shortest
// text of the float. Every range lies within float (a static_assert in params.cpp), so rounding
// never makes a checked value infinite.
Status validate(const Scene& scene);

}  // namespace phonglab

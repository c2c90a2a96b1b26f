// The extremes of the model's domain as data, and what the model must give there: the inputs of
// the stability sweeps (tests/renderer/reference/test_stability.cpp on the CPU,
// tests/renderer/gl/test_stability_gpu.cpp through the shading probe) and of `phonglab bench --stability`.
// GL-free. README "At the extremes" documents the semantics these check.
#pragma once

#include "core/scene/scene.hpp"
#include "renderer/reference/phong_reference.hpp"

#include <glm/vec3.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace phonglab::stability {

// One evaluation point: n the normal and v towards the eye, as a fragment shader gets them
// (neither unit length, possibly zero or not finite).
struct ShadingInput {
    glm::vec3 n{0.0f, 0.0f, 1.0f};
    glm::vec3 v{0.0f, 0.0f, 1.0f};
};

struct Point {
    std::string name;
    ShadingInput input;
    // Exactly on a step of the model (n.l = 0, or r.v = 0 at a small shininess): rounding
    // decides the side, so either one-sided value is right.
    bool on_step = false;
};

// Points sharing a material and light (one GPU draw, or one folded program).
struct Group {
    std::string name;
    Material material;
    Light light;
    SpecularModel specular = SpecularModel::Phong;
    std::vector<Point> points;
};

// The shininesses of the sweeps: 0, 1e-6, 0.5, 1, 128, 1e4 and the maximum.
std::vector<float> swept_shininesses();

// Every combination of: those shininesses; the light overhead, at 45 degrees, exactly at the
// horizon, 1e-3 rad above it, and behind; default colours and every colour at the HDR bound;
// Phong and Blinn. Each group holds every combination of the normal (unit, zero, 1e-20 and
// 1e20 long, below the no-direction bound, NaN, infinite) and the view (along r, so r.v = 1;
// perpendicular to r; opposite, r.v = -1; along the normal).
std::vector<Group> extreme_groups();
// A few groups, one extreme at a time from a base case: small enough for one program per point.
std::vector<Group> extreme_singles();
// `count` groups of `points_per_group` points drawn from the whole domain: colours from 0 to
// the bound, shininess 0 and 1e-6 to the maximum (log-uniform), light directions and normals of
// any direction with lengths from 1e-25 to 1e25, sometimes zero. Deterministic for a seed.
std::vector<Group> random_groups(std::uint64_t seed, int count, int points_per_group);

// What the double reference gives at a point: the colour and specular factor, and the range
// allowed for a computation in float (the one-sided values around a step, else the value).
struct Expected {
    glm::dvec3 colour{0.0};
    glm::dvec3 low{0.0}, high{0.0};  // the colour's allowed range before tolerance
    double specular = 0.0;
    double specular_low = 0.0, specular_high = 0.0;
    glm::dvec3 scale{0.0};  // s_d m_d + s_s m_s + s_a m_a + m_e: what relative errors are of
    // How far the specular factor moves when the inputs are rounded to float, which no
    // evaluation can undo: steep where the cosine is near 0 and sh < 1, and for Blinn where
    // l + v is short (h = normalize(l + v) is ill-conditioned there). stability.cpp derives it.
    double specular_slack = 0.0;
    glm::dvec3 specular_colour{0.0};  // s_s m_s
};
Expected expected(const Group& group, const Point& point);

// The error of a float evaluation beyond the inputs' own conditioning: 4e-6 of Expected::scale
// (rounding through the normalisations, dot products and products of colours).
inline constexpr double kFloatRounding = 4e-6;

// The largest error of the stable specular factor in float over a highlight of exponent e:
// 4e-6 + 2e-7 sqrt(e) (README "At the extremes"; the naive form's grows like 1e-7 e).
double float_tolerance(double exponent);

// Whether a float result lies within kFloatRounding (plus the point's slack) of the expected
// range; `why` says how not.
bool within(const Expected& e, const glm::dvec3& colour, double specular, std::string* why);

// Inputs around the highlight of `shininess`: random unit normals lit by l = (0, 0, 1), each
// viewed at an angle from r that puts max(r.v, 0)^sh anywhere in [e^-20, 1]. Rounded to float.
std::vector<ShadingInput> highlight_inputs(double shininess, int count, std::uint64_t seed);
inline constexpr glm::vec3 kHighlightLight{0.0f, 0.0f, 1.0f};

// max and mean |specular factor - double| over results (one per input, as computed).
struct PowerError {
    double max = 0.0;
    double mean = 0.0;
};
PowerError power_error(const std::vector<ShadingInput>& inputs, const std::vector<double>& specular,
                       double shininess, SpecularModel model = SpecularModel::Phong);
// The CPU's float evaluation of the specular factor, in a power form.
std::vector<double> cpu_float_specular(const std::vector<ShadingInput>& inputs, double shininess, PowerForm form,
                                       SpecularModel model = SpecularModel::Phong);

}  // namespace phonglab::stability

#include "core/scene/quality_budget.hpp"

#include "core/scene/camera.hpp"

#include <algorithm>
#include <array>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>
#include <cmath>
#include <cstdio>
#include <limits>
#include <utility>

namespace phonglab {
namespace {

constexpr double kFragment = 0.14, kVertex = 0.7, kFlat = 0.45;
constexpr int kFirstModelledLevel = 3;

// S(sh): the steepest slope of cos^sh phi over phi.
double steepest_slope(double sh) {
    if (sh <= 1.0) return std::max(sh, 0.0);
    return std::sqrt(sh) * std::pow(1.0 - 1.0 / sh, (sh - 1.0) / 2.0);
}

double largest(const glm::vec3& v) { return std::max({v.x, v.y, v.z}); }

// What the model needs of the scene: the slope, the curvature, the encoding, the anisotropy,
// and how fast the picture moves with the surface point (point and spot lights).
struct Sensitivity {
    double slope = 0;      // g
    double curvature = 0;  // d |s_d m_d| + s sh |s_s m_s|, summed over the lights
    double encoding = 1;
    double anisotropy = 1;
    // Per unit of the surface point's displacement: sum over point and spot lights of the
    // light's slope (and a spot's cone edge, 1.5 / its width) over the light's distance.
    double position = 0;
    // The spot cone edge's curvature as Gouraud shading sees it: 6 / width^2 / distance^2.
    double cone_curvature = 0;
    // Per vertex with a point or spot light, l turns across the triangle too: the colour's
    // curvature was measured up to 4 times the directional light's (the torus at sh 2, L6).
    double local_lights = 1;
};

Sensitivity sensitivity(const Scene& scene) {
    Sensitivity out;
    const Material& m = scene.material;
    for (const Light& light : scene.lights) {
        const double diffuse = scene.terms.diffuse ? largest(light.diffuse * m.diffuse) : 0.0;
        const double specular = scene.terms.specular ? largest(light.specular * m.specular) : 0.0;
        const double slope = diffuse + 2.0 * steepest_slope(m.shininess) * specular;
        out.slope += slope;
        out.curvature += diffuse + double(m.shininess) * specular;
        if (light.type == LightType::Directional) continue;
        out.local_lights = 4;
        // The surface lies within the unit sphere around the model's centre.
        const double distance = std::max(0.1, glm::length(glm::dvec3(light.position) - scene.transform.translation) - 1.0);
        double edge = 0;
        if (light.type == LightType::Spot) {
            const double width = std::max(1e-3, glm::radians(double(std::abs(light.outer_deg - light.inner_deg))));
            edge = 1.5 / width;
            out.cone_curvature += (diffuse + specular) * 6.0 / (width * width * distance * distance);
        }
        out.position += (slope + (diffuse + specular) * edge) / distance;
    }
    out.encoding = scene.output.encoding == Encoding::Srgb ? 2.5 : 1.0;
    const glm::dvec3 s = glm::abs(scene.transform.scale);
    out.anisotropy = std::max({s.x, s.y, s.z}) / std::max(1e-12, std::min({s.x, s.y, s.z}));
    return out;
}

double predicted_error(ShadingFrequency frequency, double spread, const Sensitivity& s) {
    const double t = spread * s.anisotropy;
    // The flat triangle lies inside the surface by up to its sagitta: lights at a distance see
    // the point moved (every frequency).
    const double sagitta = 1.0 - std::cos(t / 2.0);
    const double moved = 255.0 * s.encoding * s.position * sagitta;
    switch (frequency) {
        case ShadingFrequency::Fragment: return moved + 255.0 * s.encoding * kFragment * s.slope * t * t;
        case ShadingFrequency::Vertex:
            return moved + 255.0 * s.encoding * (kVertex * s.local_lights * s.curvature + s.cone_curvature / 8.0) * t * t;
        case ShadingFrequency::Flat: return moved + 255.0 * s.encoding * kFlat * s.slope * t;
    }
    return std::numeric_limits<double>::infinity();
}

// Whether the level's polygon keeps the silhouette within 0.4 px of the true one: farther, the
// pixels just inside the true outline, which count as interior, are not covered at all.
bool silhouette_holds(double spread, double anisotropy, double radius_px) {
    const double t = spread * anisotropy;
    return radius_px * (1.0 - std::cos(t / 2.0)) <= 0.4;
}

double predicted_cost(ShadingFrequency frequency, double triangles, double pixels) {
    const bool vertex = frequency == ShadingFrequency::Vertex;
    return 0.3 + triangles * (vertex ? 0.25e-3 : 0.35e-3) + pixels * (vertex ? 4.7e-6 : 11e-6);
}

const char* frequency_words(ShadingFrequency f) {
    switch (f) {
        case ShadingFrequency::Fragment: return "per fragment";
        case ShadingFrequency::Vertex: return "per vertex";
        case ShadingFrequency::Flat: return "flat";
    }
    return "";
}

std::string describe(const QualityChoice& c, const Scene& scene, double budget) {
    char text[200];
    const std::string what = c.exact_sphere ? std::string("exact sphere")
                                            : "L" + std::to_string(c.tessellation) + " " + frequency_words(c.frequency);
    std::snprintf(text, sizeof text, "%s: %.2g levels predicted (budget %g)%s at sh %g", what.c_str(),
                  c.predicted_error, budget, c.meets_budget ? "" : ", the most accurate there is,",
                  double(scene.material.shininess));
    return text;
}

}  // namespace

double normal_spread(Shape shape, int level) {
    // Measured from make_mesh at each level (tests/core/scene/test_quality_budget.cpp checks them).
    static constexpr std::array<double, 8> kSphere{1.107149, 0.628319, 0.326366, 0.164834,
                                                   0.082627, 0.041340, 0.020673, 0.010337};
    static constexpr std::array<double, 8> kTorus{2.245928, 1.122964, 0.579902, 0.292027,
                                                  0.146267, 0.073165, 0.036586, 0.018294};
    static constexpr std::array<double, 8> kTeapot{2.640066, 2.640066, 2.640066, 2.467823,
                                                   2.000101, 1.199707, 0.743394, 0.386683};
    level = std::clamp(level, kMinTessellation, kMaxTessellation);
    switch (shape) {
        case Shape::Sphere: return kSphere[std::size_t(level)];
        case Shape::Torus: return kTorus[std::size_t(level)];
        case Shape::Teapot: return kTeapot[std::size_t(level)];
        case Shape::Cube:
        case Shape::Plane: return 0.0;
    }
    return kSphere[std::size_t(level)];
}

QualityChoice choose_quality(const Scene& scene, int width, int height, bool custom_mesh) {
    const double budget = scene.quality.max_error;
    const double radius = projected_radius_px(scene, width, height);
    const double area = double(width) * double(height);
    const double covered = std::min(area, std::acos(-1.0) * radius * radius);
    QualityChoice best;
    // Their truth is their own triangles (the teapot, an OBJ) or flat faces: per fragment is exact.
    if (custom_mesh || (scene.shape != Shape::Sphere && scene.shape != Shape::Torus)) {
        best.tessellation = scene.shape == Shape::Teapot ? effective_tessellation(scene, width, height) : kMinTessellation;
        if (custom_mesh) best.tessellation = std::clamp(scene.tessellation, kMinTessellation, kMaxTessellation);
        best.predicted_cost = predicted_cost(ShadingFrequency::Fragment, triangles_at(scene.shape, best.tessellation), covered);
        best.reason = custom_mesh ? "per fragment: an OBJ's truth is its own triangles"
                      : scene.shape == Shape::Teapot ? "per fragment: the teapot's truth is its own triangles"
                                                     : "L0 per fragment: flat faces are exact";
        return best;
    }
    const Sensitivity s = sensitivity(scene);
    const double allowed = budget - 0.5;
    bool found = false;
    QualityChoice most_accurate;
    most_accurate.predicted_error = std::numeric_limits<double>::infinity();
    bool any = false;
    const auto consider = [&](const QualityChoice& c) {
        if (!std::exchange(any, true) || c.predicted_error < most_accurate.predicted_error ||
            (c.predicted_error == most_accurate.predicted_error && c.predicted_cost < most_accurate.predicted_cost)) {
            most_accurate = c;
        }
        if (c.predicted_error <= allowed && (!found || c.predicted_cost < best.predicted_cost)) {
            best = c;
            found = true;
        }
    };
    if (scene.shape == Shape::Sphere) {
        QualityChoice exact;
        exact.exact_sphere = true;
        exact.tessellation = kMinTessellation;
        exact.predicted_cost = 0.3 + std::min(area, 4.0 * radius * radius) * 20e-6;
        consider(exact);
    }
    for (const ShadingFrequency f : {ShadingFrequency::Flat, ShadingFrequency::Vertex, ShadingFrequency::Fragment}) {
        for (int level = kFirstModelledLevel; level <= kMaxTessellation; ++level) {
            QualityChoice c;
            c.frequency = f;
            c.tessellation = level;
            const double spread = normal_spread(scene.shape, level);
            c.predicted_error = silhouette_holds(spread, s.anisotropy, radius) ? predicted_error(f, spread, s)
                                                                                : std::numeric_limits<double>::infinity();
            c.predicted_cost = predicted_cost(f, triangles_at(scene.shape, level), covered);
            consider(c);
        }
    }
    if (!found) {
        best = most_accurate;
        best.meets_budget = false;
    }
    best.reason = describe(best, scene, budget);
    return best;
}

Scene drawn_scene(const Scene& scene, int width, int height, bool custom_mesh) {
    if (!(scene.quality.max_error > 0.0)) return scene;
    const QualityChoice choice = choose_quality(scene, width, height, custom_mesh);
    Scene drawn = scene;
    drawn.quality.frequency = choice.frequency;
    drawn.quality.exact_sphere = choice.exact_sphere;
    drawn.quality.auto_tessellation = false;
    drawn.quality.max_error = 0.0;
    drawn.tessellation = choice.tessellation;
    return drawn;
}

}  // namespace phonglab

#include "core/scene/quality_budget.hpp"

#include "core/geometry/mesh.hpp"
#include "core/scene/camera.hpp"

#include <algorithm>
#include <array>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>
#include <cmath>
#include <cstdio>
#include <limits>
#include <utility>
#include <vector>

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

// The slope of the output mapping at linear value c (8-bit levels are 255 times it): sRGB's
// encoding is steepest at its dark end, and concave above, so the slope at the smallest value a
// picture holds bounds it for everything brighter. Clamping and Reinhard have slopes of at most 1.
double encoding_slope(const Scene& scene, double c) {
    if (scene.output.encoding != Encoding::Srgb) return 1.0;
    return c <= 0.0031308 ? 12.92 : 1.055 / 2.4 * std::pow(c, 1.0 / 2.4 - 1.0);
}

// One face of a flat shape: its centre, normal and the two half-edge vectors, in world space.
struct Face {
    glm::dvec3 centre, normal, u, v;
};

std::vector<Face> flat_faces(const Scene& scene) {
    const glm::dmat4 model = model_matrix(scene.transform);
    const glm::dmat3 normals = normal_matrix(model);
    const auto world = [&](const glm::dvec3& p) { return glm::dvec3(model * glm::dvec4(p, 1.0)); };
    const auto direction = [&](const glm::dvec3& d) { return glm::dvec3(model * glm::dvec4(d, 0.0)); };
    std::vector<Face> faces;
    if (scene.shape == Shape::Plane) {
        const double h = kPlaneHalfExtent;
        faces.push_back({world(glm::dvec3(0.0)), glm::normalize(normals * glm::dvec3(0, 0, 1)),
                         direction({h, 0, 0}), direction({0, h, 0})});
        return faces;
    }
    const double h = kCubeHalfExtent;
    for (int axis = 0; axis < 3; ++axis) {
        for (const double side : {-1.0, 1.0}) {
            glm::dvec3 n(0.0), a(0.0), b(0.0);
            n[axis] = side;
            a[(axis + 1) % 3] = h;
            b[(axis + 2) % 3] = h;
            faces.push_back({world(n * h), glm::normalize(normals * n), direction(a), direction(b)});
        }
    }
    return faces;
}

// The smallest angle between r and the directions from the face's points to the eye: 0 where
// the highlight's peak lies on the face, else the least along its edges (sampled, less the most
// the angle can change between two samples).
double nearest_highlight_angle(const Face& f, const glm::dvec3& eye, const glm::dvec3& r, double distance) {
    const double towards = glm::dot(f.normal, r);
    if (towards > 0.0) {
        // eye - t r on the face's plane.
        const double t = glm::dot(f.normal, eye - f.centre) / towards;
        if (t > 0.0) {
            const glm::dvec3 q = eye - t * r - f.centre;
            const double a = glm::dot(q, f.u) / glm::dot(f.u, f.u), b = glm::dot(q, f.v) / glm::dot(f.v, f.v);
            if (std::abs(a) <= 1.0 && std::abs(b) <= 1.0) return 0.0;
        }
    }
    constexpr int kSamples = 64;
    double least = std::acos(-1.0);
    const glm::dvec3 corners[4] = {f.centre - f.u - f.v, f.centre + f.u - f.v, f.centre + f.u + f.v, f.centre - f.u + f.v};
    double longest = 0;
    for (int e = 0; e < 4; ++e) {
        const glm::dvec3 a = corners[e], b = corners[(e + 1) % 4];
        longest = std::max(longest, glm::length(b - a));
        for (int i = 0; i <= kSamples; ++i) {
            const glm::dvec3 p = a + (b - a) * (double(i) / kSamples);
            const double c = std::clamp(glm::dot(r, glm::normalize(eye - p)), -1.0, 1.0);
            least = std::min(least, std::acos(c));
        }
    }
    return std::max(0.0, least - longest / distance / (2.0 * kSamples));
}

// Per vertex on flat faces (the cube, the plane) under directional lights only, in 8-bit levels
// at `level`. The diffuse and ambient terms are constant on a face, so the interpolated colour
// is off only by the highlight, and by no more than the least of
//   its largest value on the face (the true and the interpolated colour both lie between 0 and it),
//   (h^2 / 8) times its curvature, h the triangle's longest edge: A (sh + 2 S(sh)) / D^2 with A
//   the light's |s_s m_s| and D the eye's distance from the face's plane (the view turns by at
//   most 1 / D per unit of distance along the face),
// times the output mapping's slope at the face's darkest channel. Infinite where a light is not
// directional (l and the attenuation vary across the face too).
double flat_faces_vertex_error(const Scene& scene, int level) {
    for (const Light& light : scene.lights) {
        if (light.type != LightType::Directional) return std::numeric_limits<double>::infinity();
    }
    const Material& m = scene.material;
    const glm::dvec3 eye = eye_position(scene.camera);
    const glm::dvec3 scale = glm::abs(scene.transform.scale);
    const double half = scene.shape == Shape::Plane ? kPlaneHalfExtent : kCubeHalfExtent;
    const double longest_edge = 2.0 * half * std::sqrt(2.0) * std::max({scale.x, scale.y, scale.z}) / double(1 << level);
    double worst = 0;
    for (const Face& f : flat_faces(scene)) {
        const double distance = std::abs(glm::dot(f.normal, eye - f.centre));
        if (scene.shape == Shape::Cube && glm::dot(f.normal, eye - f.centre) <= 0.0) continue;  // faces away
        glm::dvec3 base = scene.terms.emissive ? glm::dvec3(m.emissive) : glm::dvec3(0.0);
        double value = 0, curvature = 0;
        for (const Light& light : scene.lights) {
            const glm::dvec3 l = glm::normalize(glm::dvec3(light.direction));
            const double n_dot_l = glm::dot(f.normal, l);
            if (scene.terms.ambient) base += glm::dvec3(light.ambient) * glm::dvec3(m.ambient);
            if (scene.terms.diffuse) base += std::max(n_dot_l, 0.0) * glm::dvec3(light.diffuse) * glm::dvec3(m.diffuse);
            const double a = scene.terms.specular ? largest(light.specular * m.specular) : 0.0;
            if (!(n_dot_l > 0.0) || !(a > 0.0)) continue;  // no highlight on the unlit side
            const glm::dvec3 r = 2.0 * n_dot_l * f.normal - l;
            const double phi = nearest_highlight_angle(f, eye, r, std::max(distance, 1e-9));
            const double sh = std::max(double(m.shininess), 0.0);
            value += phi < std::acos(0.0) ? a * std::pow(std::cos(phi), sh) : 0.0;
            curvature += a * (sh + 2.0 * steepest_slope(sh)) / std::max(distance * distance, 1e-18);
        }
        const double darkest = std::max(0.0, std::min({base.x, base.y, base.z}));
        const double error = std::min(value, curvature * longest_edge * longest_edge / 8.0);
        worst = std::max(worst, 255.0 * encoding_slope(scene, darkest) * error);
    }
    return worst;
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
    // Flat faces: per fragment at level 0 is exact; per vertex is cheaper per pixel and, under
    // directional lights, off only by the highlight (flat_faces_vertex_error).
    if (!custom_mesh && (scene.shape == Shape::Cube || scene.shape == Shape::Plane)) {
        QualityChoice exact;
        exact.tessellation = kMinTessellation;
        exact.predicted_cost = predicted_cost(ShadingFrequency::Fragment, triangles_at(scene.shape, kMinTessellation), covered);
        best = exact;
        for (int level = kMinTessellation; level <= kMaxTessellation; ++level) {
            QualityChoice c;
            c.frequency = ShadingFrequency::Vertex;
            c.tessellation = level;
            c.predicted_error = flat_faces_vertex_error(scene, level);
            c.predicted_cost = predicted_cost(ShadingFrequency::Vertex, triangles_at(scene.shape, level), covered);
            if (c.predicted_error <= budget - 0.5 && c.predicted_cost < best.predicted_cost) best = c;
        }
        best.reason = best.frequency == ShadingFrequency::Fragment ? "L0 per fragment: flat faces are exact"
                                                                   : describe(best, scene, budget);
        return best;
    }
    // Their truth is their own triangles (the teapot, an OBJ): per fragment is exact.
    if (custom_mesh || (scene.shape != Shape::Sphere && scene.shape != Shape::Torus)) {
        best.tessellation = scene.shape == Shape::Teapot ? effective_tessellation(scene, width, height) : kMinTessellation;
        if (custom_mesh) best.tessellation = std::clamp(scene.tessellation, kMinTessellation, kMaxTessellation);
        best.predicted_cost = predicted_cost(ShadingFrequency::Fragment, triangles_at(scene.shape, best.tessellation), covered);
        best.reason = custom_mesh ? "per fragment: an OBJ's truth is its own triangles"
                                  : "per fragment: the teapot's truth is its own triangles";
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

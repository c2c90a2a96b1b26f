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
#include <optional>
#include <utility>
#include <vector>

namespace phonglab {
namespace {

constexpr double kFragment = 0.14, kVertex = 0.7, kFlat = 0.45;
constexpr int kFirstModelledLevel = 3;
// The outline's mean |delta| per level of its contrast, the most measured (bench --budget at sh 32
// and 2000: the sphere, the torus, the cube and the squashed sphere at 64-1024 px, one and eight
// lights) rounded up: 0.162 with one sample (the cube seen head-on under eight lights), 0.038
// with 4. Eight samples are not measured (llvmpipe gives 4): taken as 4's, so 8 is chosen only
// where 4 is short anyway.
constexpr double kEdgeFactor1 = 0.17, kEdgeFactor4 = 0.04, kEdgeFactor8 = 0.04;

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
    // The same curvature per the unscaled spread's square, with each light's own factors
    // (turn_factors), where a triangle's edges are bounded by its normals' turn: the sphere's
    // and the torus's.
    double curvature_turned = 0;
    bool turned = false;  // curvature_turned holds (else local_lights times curvature, per t^2)
};

// Per vertex, the colour's curvature along the surface over a triangle, per its unscaled corner
// spread t squared. On the sphere and the torus a triangle's edges are at most t long (times
// the scale's largest factor, here 1 with rho below), and across one the normal turns by up to
// a t (a the scale's anisotropy: normals turn by the inverse transpose), l by rho t (rho = the
// largest factor / D, D the light's distance from the model's bounding sphere; 0 for a
// directional light) and v by rho_e t (rho_e = the largest factor / D_eye). So n.l's second
// difference is at most a^2 + 2 a rho + 2 rho^2 (|n''| + 2 |n'| |l'| + |l''|; a directional
// light's, a^2, is what k_v was fitted on at a = 1), and r, turning by 2 a + rho, turns against v
// by 2 a + rho + rho_e: the highlight's curvature, sh times that squared, is
// ((2 a + rho + rho_e) / (2 + rho_e))^2 the fitted one. (The anisotropy and the light's turn are
// not multiplied: an ellipsoid's normals turn fastest where its edges are shortest.)
struct TurnFactors {
    double diffuse = 1, specular = 1;
};

TurnFactors turn_factors(double anisotropy, double rho, double rho_eye) {
    const double highlight = (2.0 * anisotropy + rho + rho_eye) / (2.0 + rho_eye);
    return {anisotropy * anisotropy + 2.0 * anisotropy * rho + 2.0 * rho * rho, highlight * highlight};
}

// Whether a spot's inner cone (below 90 degrees) holds the sphere about the model's centre that
// holds the model (its radius the scale's largest factor: the shapes and OBJs lie in the unit
// sphere).
bool inner_cone_holds_model(const Scene& scene, const Light& spot) {
    const glm::dvec3 scale = glm::abs(scene.transform.scale);
    const double radius = std::max({scale.x, scale.y, scale.z});
    const glm::dvec3 to_centre = scene.transform.translation - glm::dvec3(spot.position);
    const double distance = glm::length(to_centre);
    if (!(spot.inner_deg < 90.0f) || !(distance > radius)) return false;
    const double axis_cosine = glm::dot(to_centre / distance, -glm::normalize(glm::dvec3(spot.direction)));
    const double off_axis = std::acos(std::clamp(axis_cosine, -1.0, 1.0));
    return off_axis + std::asin(radius / distance) <= glm::radians(double(spot.inner_deg));
}

Sensitivity sensitivity(const Scene& scene) {
    Sensitivity out;
    const Material& m = scene.material;
    // (The teapot's edges are not bounded by its normals' turn, its flat parts: it keeps
    // local_lights.)
    const glm::dvec3 scale = glm::abs(scene.transform.scale);
    const double largest_scale = std::max({scale.x, scale.y, scale.z});
    const double anisotropy = largest_scale / std::max(1e-12, std::min({scale.x, scale.y, scale.z}));
    out.turned = scene.shape == Shape::Sphere || scene.shape == Shape::Torus;
    const double eye_distance = std::max(0.1, glm::length(eye_position(scene.camera) - scene.transform.translation) - largest_scale);
    const double rho_eye = largest_scale / eye_distance;
    for (const Light& light : scene.lights) {
        const double diffuse = scene.terms.diffuse ? largest(light.diffuse * m.diffuse) : 0.0;
        const double specular = scene.terms.specular ? largest(light.specular * m.specular) : 0.0;
        const double slope = diffuse + 2.0 * steepest_slope(m.shininess) * specular;
        out.slope += slope;
        out.curvature += diffuse + double(m.shininess) * specular;
        if (light.type == LightType::Directional) {
            const TurnFactors f = turn_factors(anisotropy, 0.0, rho_eye);
            out.curvature_turned += diffuse * f.diffuse + double(m.shininess) * specular * f.specular;
            continue;
        }
        out.local_lights = 4;
        // The surface lies within the unit sphere around the model's centre.
        const double distance = std::max(0.1, glm::length(glm::dvec3(light.position) - scene.transform.translation) - 1.0);
        double edge = 0;
        // A spot's edge counts only where it may cross the surface: one whose inner cone holds
        // the model's bounding sphere lights all of it fully. (Its edge stayed in `position`
        // while the outline's band was not modelled; without it, 2 of the 600 choices for bench
        // --budget's shapes under its point light and spots change: the sphere at sh 256,
        // 1024 px, budget 4, both cameras, per fragment L5 instead of the exact sphere, which
        // measured 2 levels.)
        if (light.type == LightType::Spot && !inner_cone_holds_model(scene, light)) {
            const double width = std::max(1e-3, glm::radians(double(std::abs(light.outer_deg - light.inner_deg))));
            edge = 1.5 / width;
            out.cone_curvature += (diffuse + specular) * 6.0 / (width * width * distance * distance);
        }
        out.position += (slope + (diffuse + specular) * edge) / distance;
        const double to_model =
            std::max(0.1, glm::length(glm::dvec3(light.position) - scene.transform.translation) - largest_scale);
        const TurnFactors f = turn_factors(anisotropy, largest_scale / to_model, rho_eye);
        out.curvature_turned += diffuse * f.diffuse + double(m.shininess) * specular * f.specular;
        // (An attenuation that falls with distance adds terms these factors leave out.)
        if (light.attenuation.y > 0.0f || light.attenuation.z > 0.0f) out.turned = false;
    }
    out.encoding = scene.output.encoding == Encoding::Srgb ? 2.5 : 1.0;
    out.anisotropy = anisotropy;
    return out;
}

// What a level's triangles do to the surface: their widest corner-normal spread t, the most
// their interpolated normal is off the true one, and the most they lie off the surface (its
// sagitta, as a fraction of the model's bounding radius). For the sphere and the torus the last
// two are the model's k_f t^2 and level_sagitta; the teapot's are measured
// (teapot_level_geometry).
// The scale's anisotropy multiplies the normals' spread (they turn by the inverse transpose), not
// the sagitta: the scale moves a point of a triangle and the surface point nearest it apart by
// at most its largest factor times their distance, and the bounding radius is that factor.
struct LevelGeometry {
    double spread = 0, normal_error = 0, sagitta = 0;
    double unscaled_spread = 0;
};

LevelGeometry level_geometry(Shape shape, int level, double anisotropy) {
    const double unscaled = normal_spread(shape, level), t = unscaled * anisotropy;
    if (shape == Shape::Teapot) {
        const TeapotLevelGeometry g = teapot_level_geometry(level);
        return {t, g.normal_error * anisotropy, g.sagitta, unscaled};
    }
    return {t, kFragment * t * t, level_sagitta(shape, level), unscaled};
}

double predicted_error(ShadingFrequency frequency, const LevelGeometry& g, const Sensitivity& s) {
    const double t = g.spread;
    // The flat triangle lies inside the surface by up to its sagitta: lights at a distance see
    // the point moved (every frequency).
    const double moved = 255.0 * s.encoding * s.position * g.sagitta;
    switch (frequency) {
        case ShadingFrequency::Fragment: return moved + 255.0 * s.encoding * s.slope * g.normal_error;
        case ShadingFrequency::Vertex:
        {
            const double u = g.unscaled_spread;
            const double curvature = s.turned ? kVertex * s.curvature_turned * u * u : kVertex * s.local_lights * s.curvature * t * t;
            return moved + 255.0 * s.encoding * (curvature + s.cone_curvature / 8.0 * t * t);
        }
        case ShadingFrequency::Flat: return moved + 255.0 * s.encoding * kFlat * s.slope * t;
    }
    return std::numeric_limits<double>::infinity();
}

// Whether the level's polygon keeps the silhouette within 0.7 px of the true one: farther, the
// pixels just inside the true outline, which count as interior, are not covered at all.
// Measured (bench/probes/levels_probe --shape, per fragment, 12 scenes a size): the sphere's L4
// at 2048 px (0.75 px) only as far off as its shading (3 to 34 levels, as at 1024 px), its L3 at
// 1024 px (1.48 px) 187-242 off; the torus's L4 at 2048 px (2.34 px, its widest triangles are
// not at the outline) as at 1024 px.
constexpr double kOutlinePx = 0.7;
bool silhouette_holds(const LevelGeometry& g, double radius_px) { return radius_px * g.sagitta <= kOutlinePx; }

// The exact teapot's, measured (bench/probes/levels_probe: its interior max against the
// truth, 12 scenes a size, sizes 64 to 1700 px): from level 4 up every scene is within 1 level
// to an outline of 1.61 px (L4, 384 px) and 1.53 (L5, 1400 px), and the first off by more are at
// 1.88 and 1.86 (an edge inside the outline, the knob's against the lid, moved by a pixel); level
// 3 (4 quads a patch side) is within at 0.96 px (64 px) and 2-3 levels off at 1.19 (80 px).
double exact_teapot_outline_px(int level) { return level <= 3 ? 1.0 : 1.5; }

// The exact torus's, measured the same way (levels_probe --shape exact-torus, sizes 64 to
// 1280 px), in level_geometry's unit (the outline's px were measured as radius_px (1 - cos(t/2))
// and are 0.33 times those here): levels 2 and 3 are within 1 level to an outline of 0.376 px
// (L2, 64 px) and 0.383 (L3, 256 px), and 19 and 24 levels off at 0.564 (L2, 96 px) and 0.479
// (L3, 320 px), from above; level 4 is within to 0.482 px (1280 px), the most measured.
double exact_torus_outline_px(int level) { return level <= 3 ? 0.39 : 0.46; }

// With a silhouette budget the outline itself is measured, against the true one antialiased:
// its factors (kEdgeFactor*) were fitted where every level's outline was within 0.4 px, and a
// farther one adds to its error (the exact torus on L2 at 64 px, 1.1 px inside as then measured,
// 0.36 px in level_sagitta's unit: 4.8 levels mean
// with 4 samples where 2.5 were predicted; QualityBudgetGpu). So then every level's outline is
// held to 0.4 px, the exact teapot's and torus's too; the torus's to 0.13 px, the 0.4 it was
// held to in the unit its outline was measured in before level_sagitta's (0.33 times that).
double edge_budget_outline_px(Shape shape) { return shape == Shape::Torus ? 0.13 : 0.4; }

// How much more a lit pixel (per fragment, flat, the exact sphere) and a shaded vertex cost per
// light past the first. Measured with `phonglab bench PRESET --modes ...`, the sphere under
// bench --specialisation's eight lights against the default light, one run each: per fragment
// L4 23.7 against 9.1 ms at 1024x1024 (2.6x), exact 32.3 against 12.7 (2.55x), L3 2.44 against
// 0.94 at 256x256 (2.6x): 0.22 a light; per vertex L5 4.04 against 3.37 ms at 256x256 (1.2x)
// and L3 0.73 against 0.64: 0.03 a light.
constexpr double kPixelCostPerLight = 0.22, kVertexCostPerLight = 0.03;

double light_factor(double per_light, std::size_t lights) {
    return 1.0 + per_light * double(std::max<std::size_t>(lights, 1) - 1);
}

double predicted_cost(ShadingFrequency frequency, double triangles, double pixels, std::size_t lights) {
    const bool vertex = frequency == ShadingFrequency::Vertex;
    if (vertex) return 0.3 + triangles * 0.25e-3 * light_factor(kVertexCostPerLight, lights) + pixels * 4.7e-6;
    return 0.3 + triangles * 0.35e-3 + pixels * 11e-6 * light_factor(kPixelCostPerLight, lights);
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

// Where p = centre + a u + b v lies on the face (|a|, |b| <= 1).
bool on_face(const Face& f, const glm::dvec3& p) {
    const glm::dvec3 q = p - f.centre;
    return std::abs(glm::dot(q, f.u) / glm::dot(f.u, f.u)) <= 1.0 && std::abs(glm::dot(q, f.v) / glm::dot(f.v, f.v)) <= 1.0;
}

// The least angle along the face's edges of the cosine that cosine_at gives, sampled, less the
// most the angle can change between two samples (`rate`: radians per unit of distance).
template <class CosineAt>
double least_edge_angle(const Face& f, const CosineAt& cosine_at, double rate) {
    constexpr int kSamples = 64;
    double largest_cosine = -1.0;
    const glm::dvec3 corners[4] = {f.centre - f.u - f.v, f.centre + f.u - f.v, f.centre + f.u + f.v, f.centre - f.u + f.v};
    double longest = 0;
    for (int e = 0; e < 4; ++e) {
        const glm::dvec3 a = corners[e], b = corners[(e + 1) % 4];
        longest = std::max(longest, glm::length(b - a));
        for (int i = 0; i <= kSamples; ++i) {
            largest_cosine = std::max(largest_cosine, cosine_at(a + (b - a) * (double(i) / kSamples)));
        }
    }
    return std::max(0.0, std::acos(std::clamp(largest_cosine, -1.0, 1.0)) - rate * longest / (2.0 * kSamples));
}

double cosine_between(const glm::dvec3& a, const glm::dvec3& b) {
    const double lengths = glm::length(a) * glm::length(b);
    return lengths > 0.0 ? glm::dot(a, b) / lengths : -1.0;
}

// The smallest angle between the reflected light r and the view v over the face: 0 where the
// highlight's peak (r = v) lies on it, else the least along its edges (the angle has no other
// minimum: its level sets are nested around the peak). A directional light's r (unit) is the
// same at every point; a point light's is the direction from its mirror image q' (in the face's
// plane) to the point, so the peak is where the segment from the eye to q' meets the plane.
double nearest_highlight_angle(const Face& f, const glm::dvec3& eye, const glm::dvec3& r, double distance) {
    const double towards = glm::dot(f.normal, r);
    if (towards > 0.0) {
        const double t = glm::dot(f.normal, eye - f.centre) / towards;  // eye - t r on the plane
        if (t > 0.0 && on_face(f, eye - t * r)) return 0.0;
    }
    return least_edge_angle(f, [&](const glm::dvec3& p) { return cosine_between(r, eye - p); }, 1.0 / distance);
}

glm::dvec3 mirror_image(const Face& f, const glm::dvec3& light) {
    return light - 2.0 * glm::dot(f.normal, light - f.centre) * f.normal;
}

double nearest_point_highlight_angle(const Face& f, const glm::dvec3& eye, const glm::dvec3& light, double distance,
                                     double light_distance) {
    const glm::dvec3 mirror = mirror_image(f, light);
    const double e = glm::dot(f.normal, eye - f.centre), m = glm::dot(f.normal, mirror - f.centre);
    if (e > 0.0 && m < 0.0 && on_face(f, eye + (e / (e - m)) * (mirror - eye))) return 0.0;
    return least_edge_angle(f, [&](const glm::dvec3& p) { return cosine_between(p - mirror, eye - p); },
                            1.0 / distance + 1.0 / light_distance);
}

// The largest angle between r and v over the face, where it is below 90 degrees: at a corner.
// Below 90 degrees the points within an angle of r are convex: for a directional light the
// plane's points p with eye - p in a cone about r (a cone's apex at the eye), for a point light
// those that see the segment from q' to the eye under at least 180 degrees less the angle (a
// lens turned about the segment). Their section by the face is convex, so the angle takes its
// largest value on the face at a corner. (90 degrees where a corner is as far: no highlight there.)
template <class CosineAt>
double farthest_corner_angle(const Face& f, const CosineAt& cosine_at) {
    double least = 1.0;
    for (const double a : {-1.0, 1.0}) {
        for (const double b : {-1.0, 1.0}) least = std::min(least, cosine_at(f.centre + a * f.u + b * f.v));
    }
    return least > 0.0 ? std::acos(std::min(least, 1.0)) : std::acos(0.0);
}

// The highlight P = cos^sh phi where phi is at least phi_min (and below 90 degrees): its largest
// value, slope |P'| and second derivative |P''|.
//   |P'| = sh cos^(sh-1) sin: S(sh) at its peak, sin^2 = 1 / sh, less past it;
//   P'' = sh cos^(sh-2) (sh sin^2 - 1): |P''| falls from sh at 0 to 0 at sin^2 = 1 / sh, then
//   rises to its one peak, at sin^2 = s* = (sh + k) / (sh (1 + k)), k = (sh - 2) / 2, and falls.
// So each is its value at phi_min, or its peak where that lies beyond. Below sh 2 P is not twice
// differentiable where r.v crosses 0 (a step at sh 0, a kink at 1): no bound of P''.
struct PowerBounds {
    double value = 0, slope = 0, curvature = 0;
};

PowerBounds power_bounds(double sh, double phi_min) {
    PowerBounds out;
    if (!(phi_min < std::acos(0.0))) return out;
    const double c = std::cos(phi_min), s2 = std::sin(phi_min) * std::sin(phi_min);
    out.value = std::pow(c, sh);
    out.slope = sh * s2 <= 1.0 ? steepest_slope(sh) : sh * std::pow(c, sh - 1.0) * std::sqrt(s2);
    if (sh < 2.0) {
        out.curvature = std::numeric_limits<double>::infinity();
        return out;
    }
    const auto second = [&](double sin2) { return sh * std::pow(1.0 - sin2, (sh - 2.0) / 2.0) * std::abs(sh * sin2 - 1.0); };
    const double k = (sh - 2.0) / 2.0, peak = (sh + k) / (sh * (1.0 + k));
    out.curvature = std::max(second(s2), s2 < peak ? second(peak) : 0.0);
    return out;
}

// The highlight's second derivative along a face, per unit of its strength: (|P''| + 2 |P'|)
// rho^2 (power_bounds), rho the most the angle between r and v turns per unit of distance.
double highlight_curvature(const PowerBounds& p, double rho) { return (p.curvature + 2.0 * p.slope) * rho * rho; }

// The largest second derivative along the plane of h / d, d = |q - p| from a point q at height h
// over the plane to its points p, where d lies in [near, far]: 1 / d has the Hessian
// (3 r r^T / d^2 - I) / d^3 (r = q - p), whose value along a direction e of the plane is
// (3 (r.e)^2 / d^2 - 1) / d^3, and (r.e)^2 <= d^2 - h^2, so
//   |(h / d)''| <= h max(1, 2 - 3 h^2 / d^2) / d^3.
// h / d^3 is largest at near; 2 h / d^3 - 3 h^3 / d^5 at near, far or d = sqrt(2.5) h.
double height_over_distance_curvature(double h, double near, double far) {
    h = std::abs(h);
    const auto tilted = [&](double d) { return (2.0 * h - 3.0 * h * h * h / (d * d)) / (d * d * d); };
    return std::max({h / (near * near * near), tilted(near), tilted(far), tilted(std::clamp(std::sqrt(2.5) * h, near, far))});
}

// Bounds of a point or spot light's colour on a flat face, per unit of its colour products A_a,
// A_d and A_s (s_a m_a, s_d m_d, s_s m_s, a channel at a time): of its second derivative per unit
// of distance along the face, of its least value (the output mapping's slope is taken there),
// and of how far its highlight ranges. The light at q, the face's plane at height h (n.(q - p),
// the same at every p of the face), distances d from the light in [near, far]. The colour is
//   W (A_a + A_d h / d) + W A_s P,  W = w(d) cone,  w = 1 / (k_c + k_l d + k_q d^2),
// P the specular power; |(W F)''| <= |W''| |F| + 2 |W'| |F'| + |W| |F''| by the product rule,
// each factor bounded over the face: w <= w(near), |w'| <= (k_l + 2 k_q far) w(near)^2,
// |w''| <= (2 (k_l + 2 k_q far)^2 w(near) + 2 k_q) w(near)^2 (k >= 0: validation); d turns by at
// most 1 and 1 / d per unit along the face, h / d by h / d^2 and as
// height_over_distance_curvature bounds, the smoothstep by 1.5 and 6 times its scale, and r
// against v by rho = 1 / near + 1 / D (D the eye's distance from the plane); P and its
// derivatives as power_bounds gives them from the least angle on the face. A spot whose cone
// holds the whole face has no cone term; one that misses it gives nothing. Infinite for a
// hard-edged spot whose edge may cross the face. (A texel is at most 1: the bounds hold with a
// texture too.)
struct LocalLightBounds {
    double ambient_curvature = 0, diffuse_curvature = 0, specular_curvature = 0;
    double specular_range = 0;  // the highlight's largest value on the face less its least
    double ambient_least = 0, diffuse_least = 0;
};

LocalLightBounds local_light_bounds(const Scene& scene, const Light& light, const Face& f, const glm::dvec3& eye,
                                    double eye_distance) {
    LocalLightBounds out;
    const Material& m = scene.material;
    const glm::dvec3 q(light.position);
    const double h = glm::dot(f.normal, q - f.centre);
    double far = 0;
    for (const double a : {-1.0, 1.0}) {
        for (const double b : {-1.0, 1.0}) far = std::max(far, glm::length(q - (f.centre + a * f.u + b * f.v)));
    }
    // The nearest distance: to the light's foot on the plane clamped to the face, exact where u
    // and v are at right angles (the cube's and the plane's faces under rotation and scale);
    // else the plane's |h|. (The sweep's point light is 1.93 from the cube's front face, 1.42
    // from its plane.)
    double nearest = std::abs(h);
    const double uu = glm::dot(f.u, f.u), vv = glm::dot(f.v, f.v);
    if (std::abs(glm::dot(f.u, f.v)) <= 1e-9 * std::sqrt(uu * vv)) {
        const glm::dvec3 rel = q - f.centre;
        const double a = std::clamp(glm::dot(rel, f.u) / uu, -1.0, 1.0), b = std::clamp(glm::dot(rel, f.v) / vv, -1.0, 1.0);
        nearest = std::max(nearest, glm::length(q - (f.centre + a * f.u + b * f.v)));
    }
    const double near = std::max(std::min(nearest, far), 1e-9);
    double scale = 0;  // the cone's smoothstep scale; 0: no cone term
    if (light.type == LightType::Spot) {
        const double to_centre = glm::length(f.centre - q);
        const double radius = glm::length(f.u) + glm::length(f.v);
        const bool outside = radius < to_centre;
        const double spread = outside ? std::asin(radius / to_centre) : std::acos(-1.0);
        const double off_axis =
            outside ? std::acos(std::clamp(cosine_between(f.centre - q, -glm::dvec3(light.direction)), -1.0, 1.0)) : 0.0;
        if (off_axis - spread >= glm::radians(double(light.outer_deg))) return out;  // dark on all of it
        // The inner cone (a half-angle below 90 degrees: a convex set) holds the face where it
        // holds its four corners; the bounding sphere's test above is looser (the sweep's spots
        // hold the cube's front face, their corners 17-19 degrees off the axis of a 20 degree
        // cone, where the sphere reaches 25).
        const double cos_inner = cone_cosine(light.inner_deg);
        bool holds = light.inner_deg < 90.0f;
        for (const double a : {-1.0, 1.0}) {
            for (const double b : {-1.0, 1.0}) {
                holds = holds && cosine_between(f.centre + a * f.u + b * f.v - q, -glm::dvec3(light.direction)) >= cos_inner;
            }
        }
        if (!holds && off_axis + spread > glm::radians(double(light.inner_deg))) {
            const double width = cone_cosine(light.inner_deg) - cone_cosine(light.outer_deg);
            if (!(width > 1e-7)) {
                out.ambient_curvature = out.diffuse_curvature = out.specular_curvature = std::numeric_limits<double>::infinity();
                return out;
            }
            scale = 1.0 / width;
        }
    }
    const bool lit = h > 0.0;  // the unlit side: no diffuse, no highlight
    const glm::dvec3 k = glm::max(glm::dvec3(light.attenuation), glm::dvec3(0.0));
    const auto falloff = [&](double d) { return 1.0 / std::max(k.x + (k.y + k.z * d) * d, 1e-6); };
    const double w = falloff(near);
    const double least_w = scale > 0.0 ? 0.0 : falloff(far);  // the cone may reach 0 on the face
    const double rate = k.y + 2.0 * k.z * far;
    const double dw = rate * w * w, ddw = (2.0 * rate * rate * w + 2.0 * k.z) * w * w;
    const double c1 = 1.5 * scale / near, c2 = (6.0 * scale * scale + 4.5 * scale) / (near * near);
    const double w1 = dw + w * c1, w2 = ddw + dw / near + 2.0 * dw * c1 + w * c2;  // W' and W'' along the face
    const double rho = 1.0 / near + 1.0 / eye_distance;
    out.ambient_curvature = w2;
    out.ambient_least = least_w;
    if (!lit) return out;
    out.diffuse_curvature =
        w2 * h / near + 2.0 * w1 * h / (near * near) + w * height_over_distance_curvature(h, near, far);
    out.diffuse_least = least_w * h / far;
    const double sh = std::max(double(m.shininess), 0.0);
    const glm::dvec3 mirror = mirror_image(f, q);
    const PowerBounds p = power_bounds(sh, nearest_point_highlight_angle(f, eye, q, eye_distance, near));
    const PowerBounds least =
        power_bounds(sh, farthest_corner_angle(f, [&](const glm::dvec3& x) { return cosine_between(x - mirror, eye - x); }));
    out.specular_curvature = w2 * p.value + 2.0 * w1 * p.slope * rho + w * highlight_curvature(p, rho);
    out.specular_range = w * p.value - least_w * least.value;
    return out;
}

// What per vertex gets wrong on one face, apart from the level, a channel at a time: errors of
// the form min(range, curvature h^2 / 8) summed, in linear units, and the output mapping's slope.
struct FaceError {
    std::vector<std::pair<glm::dvec3, glm::dvec3>> capped;  // (range, curvature) of each highlight
    glm::dvec3 curvature{0.0};                             // of what has no cap (point lights' matte part)
    glm::dvec3 slope{1.0};
};

// The slope of the tone map and then the encoding over every linear value from c up (their
// composition's largest there): clamping's is 0 from 1 up (every such value is white), else the
// encoding's at c; Reinhard's, c / (1 + c), is 1 / (1 + c)^2 there, times the encoding's at its
// value.
double mapping_slope(const Scene& scene, double c) {
    c = std::max(c, 0.0);
    if (scene.output.tone_map == ToneMap::Clamp) return c >= 1.0 ? 0.0 : encoding_slope(scene, c);
    return encoding_slope(scene, c / (1.0 + c)) / ((1.0 + c) * (1.0 + c));
}

glm::dvec3 product(bool on, const glm::vec3& a, const glm::vec3& b) {
    return on ? glm::dvec3(a) * glm::dvec3(b) : glm::dvec3(0.0);
}

// A bound per unit of a colour product, a channel at a time: 0 where the channel's product is
// (an infinite bound too).
glm::dvec3 times(double bound, const glm::dvec3& a) {
    glm::dvec3 out(0.0);
    for (int c = 0; c < 3; ++c) out[c] = a[c] > 0.0 ? bound * a[c] : 0.0;
    return out;
}

FaceError face_error(const Scene& scene, const Face& f, const glm::dvec3& eye) {
    const Material& m = scene.material;
    FaceError out;
    const double distance = std::max(std::abs(glm::dot(f.normal, eye - f.centre)), 1e-9);
    // The darkest colour the face takes, for the slope: what is constant on it, and each point
    // or spot light's least, less what a texture may darken (a texel multiplies the diffuse term,
    // and the ambient one with texture_ambient).
    const bool textured = !m.diffuse_texture.empty();
    glm::dvec3 base = product(scene.terms.emissive, m.emissive, glm::vec3(1.0f));
    const double sh = std::max(double(m.shininess), 0.0);
    for (const Light& light : scene.lights) {
        const glm::dvec3 a_a = product(scene.terms.ambient, light.ambient, m.ambient);
        const glm::dvec3 a_d = product(scene.terms.diffuse, light.diffuse, m.diffuse);
        const glm::dvec3 a_s = product(scene.terms.specular, light.specular, m.specular);
        const bool ambient_counts = !(textured && m.texture_ambient);
        if (light.type != LightType::Directional) {
            const LocalLightBounds b = local_light_bounds(scene, light, f, eye, distance);
            out.curvature += times(b.ambient_curvature, a_a) + times(b.diffuse_curvature, a_d);
            if (b.specular_curvature > 0.0 || b.specular_range > 0.0)
                out.capped.emplace_back(times(b.specular_range, a_s), times(b.specular_curvature, a_s));
            if (ambient_counts) base += b.ambient_least * a_a;
            if (!textured) base += b.diffuse_least * a_d;
            continue;
        }
        const glm::dvec3 l = glm::normalize(glm::dvec3(light.direction));
        const double n_dot_l = glm::dot(f.normal, l);
        if (ambient_counts) base += a_a;
        if (!textured) base += std::max(n_dot_l, 0.0) * a_d;
        if (!(n_dot_l > 0.0) || !(std::max({a_s.x, a_s.y, a_s.z}) > 0.0)) continue;  // no highlight on the unlit side
        const glm::dvec3 r = 2.0 * n_dot_l * f.normal - l;
        const PowerBounds p = power_bounds(sh, nearest_highlight_angle(f, eye, r, distance));
        const PowerBounds least = power_bounds(sh, farthest_corner_angle(f, [&](const glm::dvec3& x) { return cosine_between(r, eye - x); }));
        out.capped.emplace_back(times(p.value - least.value, a_s), times(highlight_curvature(p, 1.0 / distance), a_s));
    }
    for (int c = 0; c < 3; ++c) out.slope[c] = mapping_slope(scene, base[c]);
    return out;
}

// The Phong model at a point (no texture), in double, as phong_model.glsl's light_factors
// evaluates it for directional, point and spot lights (the attenuation, the cone's smoothstep, no
// highlight where n.l <= 0); a rect light as a point at its centre (the outline's contrast only).
// What each light needs is worked out once (`Shader`), for the many points a face is sampled at.
class Shader {
public:
    explicit Shader(const Scene& scene) : shininess_(double(scene.material.shininess)) {
        const Material& m = scene.material;
        emissive_ = scene.terms.emissive ? glm::dvec3(m.emissive) : glm::dvec3(0.0);
        for (const Light& light : scene.lights) {
            Prepared p;
            p.local = light.type != LightType::Directional;
            p.spot = light.type == LightType::Spot;
            p.position = glm::dvec3(light.position);
            p.axis = glm::normalize(glm::dvec3(light.direction));
            p.k = glm::dvec3(light.attenuation);
            p.outer = cone_cosine(light.outer_deg);
            const double width = cone_cosine(light.inner_deg) - p.outer;
            p.scale = width > 1e-7 ? 1.0 / width : 0.0;
            p.ambient = scene.terms.ambient ? glm::dvec3(light.ambient * m.ambient) : glm::dvec3(0.0);
            p.diffuse = scene.terms.diffuse ? glm::dvec3(light.diffuse * m.diffuse) : glm::dvec3(0.0);
            p.specular = scene.terms.specular ? glm::dvec3(light.specular * m.specular) : glm::dvec3(0.0);
            lights_.push_back(p);
        }
    }

    glm::dvec3 operator()(const glm::dvec3& p, const glm::dvec3& n, const glm::dvec3& eye) const {
        const glm::dvec3 v = glm::normalize(eye - p);
        glm::dvec3 sum = emissive_;
        for (const Prepared& light : lights_) {
            glm::dvec3 l = light.axis;
            double w = 1.0;
            if (light.local) {
                const glm::dvec3 to = light.position - p;
                const double d = glm::length(to);
                if (!(d > 0.0)) continue;
                l = to / d;
                w = 1.0 / std::max(1e-6, light.k.x + (light.k.y + light.k.z * d) * d);
                if (light.spot) {
                    const double c = glm::dot(l, light.axis);
                    if (light.scale > 0.0) {
                        const double t = std::clamp((c - light.outer) * light.scale, 0.0, 1.0);
                        w *= t * t * (3.0 - 2.0 * t);
                    } else {
                        w *= c >= light.outer ? 1.0 : 0.0;
                    }
                }
            }
            const double nl = glm::dot(n, l);
            glm::dvec3 c = light.ambient;
            if (nl > 0.0) {
                c += nl * light.diffuse;
                const double rv = glm::dot(2.0 * nl * n - l, v);
                if (rv > 0.0) c += std::pow(rv, shininess_) * light.specular;
            }
            sum += w * c;
        }
        return sum;
    }

private:
    struct Prepared {
        bool local = false, spot = false;
        glm::dvec3 position{0.0}, axis{0.0}, k{1.0, 0.0, 0.0};
        double outer = 0, scale = 0;
        glm::dvec3 ambient{0.0}, diffuse{0.0}, specular{0.0};
    };
    double shininess_;
    glm::dvec3 emissive_{0.0};
    std::vector<Prepared> lights_;
};

// Per vertex on one flat face, measured where the bounds are loose (the highlight's range and
// curvature are its worst anywhere on the face): the colour is evaluated (`Shader`) on a grid of
// 2^G + 1 points a side, each level below G's Gouraud colour interpolated from its vertices
// among them (its triangles' diagonals run from -u - v to u + v, as make_mesh's do), and the
// largest difference taken, a channel at a time. Between the grid's points the difference is off
// from its interpolation on the grid's own triangles by no more than the colour's is, which the
// bounds give at level G (flat_faces_vertex_errors adds them). G is 4 (289 points), then 5 where
// that is still short (1089, the 289 among them not evaluated again).
class FaceSamples {
public:
    FaceSamples(const Scene& scene, const Face& f, const glm::dvec3& eye)
        : shade_(scene), face_(f), eye_(eye), colour_(std::size_t(kRow * kRow)) {}

    // The largest difference at each level below G, from 2^G + 1 points a side (the finer
    // grid's points include the coarser's, which are not evaluated again).
    template <int G>
    std::array<glm::dvec3, G> errors() {
        static_assert(G <= kFinest);
        fill(G);
        constexpr int n = 1 << G, stride = kN >> G;
        const auto at = [&](int i, int j) -> const glm::dvec3& { return colour_[std::size_t(j * stride * kRow + i * stride)]; };
        std::array<glm::dvec3, G> out{};
        for (int level = 0; level < G; ++level) {
            const int step = n >> level, cells = 1 << level;
            for (int j = 0; j <= n; ++j) {
                for (int i = 0; i <= n; ++i) {
                    const int ci = std::min(i / step, cells - 1) * step, cj = std::min(j / step, cells - 1) * step;
                    const double x = double(i - ci) / step, y = double(j - cj) / step;
                    const glm::dvec3 &a = at(ci, cj), &b = at(ci + step, cj), &c = at(ci + step, cj + step), &d = at(ci, cj + step);
                    const glm::dvec3 interpolated = x >= y ? a + (b - a) * x + (c - b) * y : a + (c - d) * x + (d - a) * y;
                    out[std::size_t(level)] = glm::max(out[std::size_t(level)], glm::abs(interpolated - at(i, j)));
                }
            }
        }
        return out;
    }

private:
    static constexpr int kFinest = 5, kN = 1 << kFinest, kRow = kN + 1;

    void fill(int g) {
        const int stride = kN >> g, done = filled_ >= 0 ? kN >> filled_ : 0;
        for (int j = 0; j <= kN; j += stride) {
            for (int i = 0; i <= kN; i += stride) {
                if (done > 0 && i % done == 0 && j % done == 0) continue;
                const glm::dvec3 p = face_.centre + (-1.0 + 2.0 * i / kN) * face_.u + (-1.0 + 2.0 * j / kN) * face_.v;
                colour_[std::size_t(j * kRow + i)] = shade_(p, face_.normal, eye_);
            }
        }
        filled_ = std::max(filled_, g);
    }

    Shader shade_;
    Face face_;
    glm::dvec3 eye_;
    std::vector<glm::dvec3> colour_;
    int filled_ = -1;  // the finest grid filled (G), -1: none
};

// Per vertex on flat faces (the cube, the plane), in 8-bit levels at each level, a channel at a
// time. Under a directional light the diffuse and ambient terms are constant on a face, so the
// interpolated colour is off only by the highlight, and by no more than the least of
//   how far it ranges on the face (the true and the interpolated colour both lie between its
//   least and its largest value there: power_bounds at the nearest and the farthest angle), and
//   (h^2 / 8) times its curvature, h the triangle's longest edge: A (|P''| + 2 |P'|) / D^2 with A
//   the light's s_s m_s and D the eye's distance from the face's plane (the view turns by at
//   most 1 / D per unit of distance along the face);
// a point or spot light adds (h^2 / 8) times the curvature of its ambient and diffuse part, and
// the least of its highlight's range and (h^2 / 8) times its curvature (local_light_bounds).
// All times 255 and the output mapping's slope from the channel's darkest value on the face up
// (sRGB is steepest in the dark; a clamped channel that is 1 or more everywhere on the face is
// white, and exact). Infinite for Blinn (its highlight is wider than Phong's and lies where
// r.v <= 0 too) and rect lights. Each face's terms are computed once, then combined for the
// eight levels. Where a level's bound is over `allowed` (levels 0-4, seen from outside, without a
// texture), the face's error is measured on samples instead (FaceSamples), and the
// lesser taken.
std::array<double, kMaxTessellation + 1> flat_faces_vertex_errors(const Scene& scene, double allowed) {
    std::array<double, kMaxTessellation + 1> worst{};
    const bool blinn = scene.quality.specular == SpecularModel::Blinn && scene.terms.specular;
    const bool rect = std::any_of(scene.lights.begin(), scene.lights.end(),
                                  [](const Light& l) { return l.type == LightType::Rect; });
    if (blinn || rect) {
        worst.fill(std::numeric_limits<double>::infinity());
        return worst;
    }
    const glm::dvec3 eye = eye_position(scene.camera);
    const glm::dvec3 scale = glm::abs(scene.transform.scale);
    const double half = scene.shape == Shape::Plane ? kPlaneHalfExtent : kCubeHalfExtent;
    const double longest_edge = 2.0 * half * std::sqrt(2.0) * std::max({scale.x, scale.y, scale.z});
    const std::vector<Face> faces = flat_faces(scene);
    // The eye inside the cube sees every face from within.
    const bool inside = scene.shape == Shape::Cube &&
                        std::all_of(faces.begin(), faces.end(), [&](const Face& f) { return glm::dot(f.normal, eye - f.centre) <= 0.0; });
    for (const Face& f : faces) {
        if (scene.shape == Shape::Cube && !inside && glm::dot(f.normal, eye - f.centre) <= 0.0) continue;  // faces away
        // (Sampled only from outside, without a texture: the texels are not known here.)
        const bool sample = !inside && glm::dot(f.normal, eye - f.centre) > 0.0 && scene.material.diffuse_texture.empty();
        const FaceError e = face_error(scene, f, eye);
        const auto bound = [&](int level) {
            const double edge = longest_edge / double(1 << level);
            const double edge_squared = edge * edge / 8.0;
            glm::dvec3 error = e.curvature * edge_squared;
            for (const auto& [range, curvature] : e.capped) error += glm::min(range, curvature * edge_squared);
            return error;
        };
        // In 8-bit levels: 0 for a channel that is white (0 times infinity too).
        const auto levels_of = [&](const glm::dvec3& linear) {
            double most = 0;
            for (int c = 0; c < 3; ++c) most = std::max(most, e.slope[c] > 0.0 ? 255.0 * e.slope[c] * linear[c] : 0.0);
            return most;
        };
        // Measured only where a bound is short, the finer grid only where the coarser is.
        std::optional<FaceSamples> samples;
        std::optional<std::array<glm::dvec3, 4>> coarse;
        std::optional<std::array<glm::dvec3, 5>> fine;
        for (int level = kMinTessellation; level <= kMaxTessellation; ++level) {
            glm::dvec3 error = bound(level);
            if (level < 4 && sample && levels_of(error) > allowed) {
                if (!samples) samples.emplace(scene, f, eye);
                if (!coarse) coarse = samples->errors<4>();
                error = glm::min(error, (*coarse)[std::size_t(level)] + bound(4));
            }
            // (The finer grid's points include the coarser's: its largest difference is no less.)
            const bool reachable = !coarse || level >= 4 || !(levels_of((*coarse)[std::size_t(level)]) > allowed);
            if (level < 5 && sample && reachable && levels_of(error) > allowed) {
                if (!samples) samples.emplace(scene, f, eye);
                if (!fine) fine = samples->errors<5>();
                error = glm::min(error, (*fine)[std::size_t(level)] + bound(5));
            }
            worst[std::size_t(level)] = std::max(worst[std::size_t(level)], levels_of(error));
        }
    }
    return worst;
}

// Near the outline a pixel's ray meets the triangles away from where it meets the surface:
// they lie up to the sagitta s inside it, and a ray at the angle theta to the normal runs on
// for s tan(theta) across it (the model's bounding radius 1) before it meets them. At x px
// inside the outline of a sphere R_px across, tan(theta) is about sqrt(R_px / (2 x)), and the
// interior's pixels (every neighbour covered: classify_regions) lie at least 1 px in, so the
// point the picture is shaded for (per fragment its interpolated normal, per vertex and flat the
// colour there) is up to s sqrt(R_px / 2) from the surface point of the ray: the picture moves by the colour's slope along the surface times
// that (`band_slope`; every frequency, not the exact modes, whose rays are moved onto the
// surface). The torus's tube (radius r) has a normal that turns 1/r as fast, and the rays run
// sqrt(r) as far: its sagitta counts 1 / sqrt(r) times (choose_quality).
// The slope at a grazing view: the diffuse term's |s_d m_d| (n.l turns at most as fast as n),
// and a highlight's only where r.v > 0 can occur there. At the outline n.v = 0, so
// r.v = -l.v + 2 (n.l)(n.v) <= -l.v + 2 cos(theta), with cos(theta) <= sqrt(8 / R_px) within
// 4 px; l.v is at least the cosine of the angle between the directions from the model's centre
// to the light and to the eye, widened by the angles the bounding sphere spans from each.
double band_slope(const Scene& scene, double radius_px) {
    const Material& m = scene.material;
    const glm::dvec3 centre = scene.transform.translation;
    const glm::dvec3 scale = glm::abs(scene.transform.scale);
    const double radius = std::max({scale.x, scale.y, scale.z});
    const double pi = std::acos(-1.0);
    const auto spread_from = [&](double distance) { return distance > radius ? std::asin(radius / distance) : pi; };
    const glm::dvec3 to_eye = eye_position(scene.camera) - centre;
    const double eye_distance = glm::length(to_eye);
    if (!(eye_distance > 0.0)) return std::numeric_limits<double>::infinity();
    const glm::dvec3 v = to_eye / eye_distance;
    const double cos_band = std::min(1.0, std::sqrt(8.0 / std::max(radius_px, 1.0)));
    const double sh = std::max(double(m.shininess), 0.0);
    double out = 0;
    for (const Light& light : scene.lights) {
        out += scene.terms.diffuse ? largest(light.diffuse * m.diffuse) : 0.0;
        const double a_s = scene.terms.specular ? largest(light.specular * m.specular) : 0.0;
        if (!(a_s > 0.0)) continue;
        glm::dvec3 l = glm::normalize(glm::dvec3(light.direction));
        double spread = 0;
        if (light.type != LightType::Directional) {
            const glm::dvec3 to_light = glm::dvec3(light.position) - centre;
            const double d = glm::length(to_light);
            if (!(d > radius)) {
                out += 2.0 * a_s * steepest_slope(sh);
                continue;
            }
            l = to_light / d;
            spread = spread_from(d);
        }
        const double angle = std::min(pi, std::acos(std::clamp(glm::dot(l, v), -1.0, 1.0)) + spread + spread_from(eye_distance));
        const double most_rv = 2.0 * cos_band - std::cos(angle);
        if (most_rv <= 0.0) continue;
        out += 2.0 * a_s * power_bounds(sh, std::acos(std::min(most_rv, 1.0))).slope;  // r turns twice as fast as n
    }
    return out;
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
    const std::string what = c.exact_sphere   ? std::string("exact sphere")
                             : c.exact_teapot ? "L" + std::to_string(c.tessellation) + " exact teapot"
                             : c.exact_torus  ? "L" + std::to_string(c.tessellation) + " exact torus"
                                              : "L" + std::to_string(c.tessellation) + " " + frequency_words(c.frequency);
    std::snprintf(text, sizeof text, "%s: %.2g levels predicted (budget %g)%s at sh %g", what.c_str(),
                  c.predicted_error, budget, c.meets_budget ? "" : ", the most accurate there is,",
                  double(scene.material.shininess));
    if (!c.exact_teapot && !c.exact_torus) return text;
    // What the exact teapot and torus leave: their triangles' outline.
    char outline[64];
    std::snprintf(outline, sizeof outline, ", outline within %.2g px (%g allowed)", c.outline_px,
                  c.exact_teapot ? exact_teapot_outline_px(c.tessellation) : exact_torus_outline_px(c.tessellation));
    return text + std::string(outline);
}

// The picture's value (0..1) of a linear colour, as the output mapping gives it (its largest
// channel's place matters, not its hue: the contrast below takes the largest channel).
glm::dvec3 mapped(const Scene& scene, glm::dvec3 c) {
    c = glm::max(c, glm::dvec3(0.0));
    if (scene.output.tone_map == ToneMap::Reinhard) c = c / (glm::dvec3(1.0) + c);
    c = glm::min(c, glm::dvec3(1.0));
    if (scene.output.encoding == Encoding::Srgb) {
        for (int i = 0; i < 3; ++i) {
            c[i] = c[i] <= 0.0031308 ? 12.92 * c[i] : 1.055 * std::pow(c[i], 1.0 / 2.4) - 0.055;
        }
    }
    return c;
}

// Samples taken along the outline for its contrast.
constexpr int kOutlineSamples = 48;

}  // namespace

double edge_factor(int samples) { return samples >= 8 ? kEdgeFactor8 : samples >= 4 ? kEdgeFactor4 : kEdgeFactor1; }

double outline_contrast(const Scene& scene) {
    const Shader shade(scene);
    const glm::dvec3 eye = eye_position(scene.camera);
    const glm::dvec3 background = mapped(scene, glm::dvec3(scene.background));
    const auto contrast = [&](const glm::dvec3& linear) {
        const glm::dvec3 d = glm::abs(mapped(scene, linear) - background);
        return 255.0 * std::max({d.x, d.y, d.z});
    };
    double sum = 0;
    int count = 0;
    if (scene.shape == Shape::Cube || scene.shape == Shape::Plane) {
        // The outline runs along the faces the eye sees (a plane's, from either side).
        for (const Face& f : flat_faces(scene)) {
            const double facing = glm::dot(f.normal, eye - f.centre);
            if (scene.shape == Shape::Cube && facing <= 0.0) continue;
            sum += contrast(shade(f.centre, facing >= 0.0 ? f.normal : -f.normal, eye));
            ++count;
        }
        return count ? sum / count : 0.0;
    }
    // A curved shape's outline is where its normal is at right angles to the view: around the
    // bounding sphere's rim, the normals of the great circle facing the eye.
    const glm::dvec3 centre = scene.transform.translation;
    const glm::dvec3 scale = glm::abs(glm::dvec3(scene.transform.scale));
    const double radius = std::max({scale.x, scale.y, scale.z});
    const glm::dvec3 view = glm::normalize(eye - centre);
    const glm::dvec3 helper = std::abs(view.y) < 0.9 ? glm::dvec3(0, 1, 0) : glm::dvec3(1, 0, 0);
    const glm::dvec3 a = glm::normalize(glm::cross(view, helper)), b = glm::cross(view, a);
    for (int i = 0; i < kOutlineSamples; ++i) {
        const double theta = 2.0 * 3.14159265358979323846 * (i + 0.5) / kOutlineSamples;
        const glm::dvec3 n = std::cos(theta) * a + std::sin(theta) * b;
        sum += contrast(shade(centre + radius * n, n, eye));
    }
    return sum / kOutlineSamples;
}

EdgeChoice choose_samples(const Scene& scene, int max_samples) {
    EdgeChoice out;
    const double budget = scene.quality.max_edge_error;
    out.contrast = outline_contrast(scene);
    const int counts[] = {1, 4, 8};
    bool found = false;
    for (const int samples : counts) {
        if (samples > std::max(1, max_samples)) break;
        out.samples = samples;
        out.predicted_error = edge_factor(samples) * out.contrast;
        if (out.predicted_error <= budget) {
            found = true;
            break;
        }
    }
    out.meets_budget = found;
    char text[200];
    std::snprintf(text, sizeof text, "%s: edges %.2g levels predicted (budget %g%s), outline contrast %.0f",
                  out.samples > 1 ? ("MSAA " + std::to_string(out.samples)).c_str() : "no MSAA", out.predicted_error,
                  budget, found ? "" : "; the most samples there are", out.contrast);
    out.reason = text;
    return out;
}

TeapotLevelGeometry teapot_level_geometry(int level) {
    // Measured from make_mesh(Shape::Teapot, level) against the patches (teapot_normal,
    // teapot_point) at 45 barycentric points a triangle, and rounded up by 5% (the test
    // re-measures them). The worst of both is at the spout's lip (patch 18, u near 1), where the
    // surface turns fastest; the bottom's rim comes next.
    static constexpr std::array<TeapotLevelGeometry, 8> kTeapot{{{2.02, 0.111},
                                                                  {2.02, 0.111},
                                                                  {2.02, 0.111},
                                                                  {1.05, 0.035},
                                                                  {0.25, 0.0098},
                                                                  {0.172, 0.00256},
                                                                  {0.0516, 0.000653},
                                                                  {0.01435, 0.000166}}};
    return kTeapot[std::size_t(std::clamp(level, kMinTessellation, kMaxTessellation))];
}

double level_sagitta(Shape shape, int level) {
    const double t = normal_spread(shape, level);
    switch (shape) {
        case Shape::Sphere: return 1.0 - std::cos(t / 2.0);
        case Shape::Torus: return 0.33 * (1.0 - std::cos(t / 2.0));
        case Shape::Teapot: return teapot_level_geometry(level).sagitta;
        case Shape::Cube:
        case Shape::Plane: return 0.0;
    }
    return 1.0 - std::cos(t / 2.0);
}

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

namespace {

// An OBJ drawn per vertex or flat, against itself per fragment (its truth), from its measured
// normals (NormalSpread): no sagitta (the same triangles), and
//   flat        E = 255 e g phi                    phi: face_offset, the farthest a corner normal
//                                                  is from its triangle's own (l and v are the
//                                                  fragment's own in flat shading)
//   per vertex  E = 255 e (k_v c t'^2 + cone L^2 / 8),  t' = t + (L / D_eye + L / D_light) / 2
// with t the corner spread, L the longest edge (the model scale's largest factor applied) and D
// the eye's and the nearest point or spot light's distance from the model's bounding sphere:
// across a triangle v and l turn too (by about L / D), which turns r.v as a normal turning half
// as far would, and a flat face (t = 0) still has its highlight interpolated. Both spreads are
// multiplied by the scale's anisotropy, as the shapes' are. The mesh's triangles scale its cost.
std::array<double, 2> obj_errors(const Scene& scene, const NormalSpread& spread) {
    const Sensitivity s = sensitivity(scene);
    const glm::dvec3 scale = glm::abs(scene.transform.scale);
    const double longest = spread.longest_edge * std::max({scale.x, scale.y, scale.z});
    const double centre_to_eye = glm::length(eye_position(scene.camera) - scene.transform.translation);
    const double eye = std::max(0.1, centre_to_eye - std::max({scale.x, scale.y, scale.z}));
    double light = std::numeric_limits<double>::infinity();
    for (const Light& l : scene.lights) {
        if (l.type == LightType::Directional) continue;
        light = std::min(light, std::max(0.1, glm::length(glm::dvec3(l.position) - scene.transform.translation) -
                                                   std::max({scale.x, scale.y, scale.z})));
    }
    const double turn = longest / eye + (std::isfinite(light) ? longest / light : 0.0);
    const double t = spread.corner_spread * s.anisotropy + turn / 2.0;
    const double vertex = 255.0 * s.encoding *
                          (kVertex * s.curvature * t * t + s.cone_curvature * longest * longest / 8.0);
    const double flat = 255.0 * s.encoding * s.slope * spread.face_offset * s.anisotropy;
    return {vertex, flat};
}

QualityChoice choose_for_obj(const Scene& scene, const CustomMesh& custom, double covered) {
    const double budget = scene.quality.max_error;
    const double triangles = custom.spread ? double(custom.spread->triangles) : double(custom.mesh.indices.size() / 3);
    QualityChoice best;
    best.tessellation = std::clamp(scene.tessellation, kMinTessellation, kMaxTessellation);
    best.predicted_cost = predicted_cost(ShadingFrequency::Fragment, triangles, covered, scene.lights.size());
    best.reason = "per fragment: an OBJ's truth is its own triangles";
    if (!custom.spread) return best;
    const std::array<double, 2> errors = obj_errors(scene, *custom.spread);
    const ShadingFrequency frequencies[2] = {ShadingFrequency::Vertex, ShadingFrequency::Flat};
    for (std::size_t i = 0; i < 2; ++i) {
        QualityChoice c = best;
        c.frequency = frequencies[i];
        c.predicted_error = errors[i];
        c.predicted_cost = predicted_cost(c.frequency, triangles, covered, scene.lights.size());
        if (c.predicted_error <= budget - 0.5 && c.predicted_cost < best.predicted_cost) best = c;
    }
    if (best.frequency != ShadingFrequency::Fragment) {
        char text[200];
        std::snprintf(text, sizeof text, "%s: %.2g levels predicted (budget %g) on an OBJ, normals within %.2g rad a triangle",
                      frequency_words(best.frequency), best.predicted_error, budget,
                      best.frequency == ShadingFrequency::Vertex ? custom.spread->corner_spread : custom.spread->face_offset);
        best.reason = text;
    }
    return best;
}

}  // namespace

QualityChoice choose_quality(const Scene& scene, int width, int height, const CustomMesh* custom) {
    const double budget = scene.quality.max_error;
    const double radius = projected_radius_px(scene, width, height);
    const double area = double(width) * double(height);
    const double covered = std::min(area, std::acos(-1.0) * radius * radius);
    QualityChoice best;
    // Flat faces: per fragment at level 0 is exact; per vertex is cheaper per pixel, and off by
    // what flat_faces_vertex_errors bounds.
    if (!custom && (scene.shape == Shape::Cube || scene.shape == Shape::Plane)) {
        QualityChoice exact;
        exact.tessellation = kMinTessellation;
        exact.predicted_cost = predicted_cost(ShadingFrequency::Fragment, triangles_at(scene.shape, kMinTessellation), covered, scene.lights.size());
        best = exact;
        // These errors are bounds, not fits: a difference below an integer k between the two
        // unrounded pictures rounds to at most k levels. The margin is for the RGBA16F target's
        // rounding (2^-12 of a value: 0.06 levels at 1) and the GPU's float shading.
        constexpr double kRoundingMargin = 0.1;
        const double allowed = std::max(budget - 0.5, std::floor(budget) - kRoundingMargin);
        const auto errors = flat_faces_vertex_errors(scene, allowed);
        for (int level = kMinTessellation; level <= kMaxTessellation; ++level) {
            QualityChoice c;
            c.frequency = ShadingFrequency::Vertex;
            c.tessellation = level;
            c.predicted_error = errors[std::size_t(level)];
            c.predicted_cost = predicted_cost(ShadingFrequency::Vertex, triangles_at(scene.shape, level), covered, scene.lights.size());
            if (c.predicted_error <= allowed && c.predicted_cost < best.predicted_cost) best = c;
        }
        best.reason = best.frequency == ShadingFrequency::Fragment ? "L0 per fragment: flat faces are exact"
                                                                   : describe(best, scene, budget);
        return best;
    }
    // An OBJ's truth is its own triangles: per fragment is exact, per vertex and flat as
    // obj_errors bounds them from its measured normals.
    if (custom) return choose_for_obj(scene, *custom, covered);
    const Sensitivity s = sensitivity(scene);
    // The outline's band (band_slope), per unit of the level's sagitta, in 8-bit levels.
    // (The torus's tube, of radius r, turns the normal 1 / r as fast along the surface, and its
    // rays run sqrt(r) as far: 1 / sqrt(r) per unit of its sagitta.)
    const double band_per_sagitta = 255.0 * s.encoding * band_slope(scene, radius) * std::sqrt(radius / 2.0) /
                                    (scene.shape == Shape::Torus ? std::sqrt(kTorusTubeRadius) : 1.0);
    const double allowed = budget - 0.5;
    const bool edge_budget = scene.quality.max_edge_error > 0.0;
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
        exact.predicted_cost =
            0.3 + std::min(area, 4.0 * radius * radius) * 20e-6 * light_factor(kPixelCostPerLight, scene.lights.size());
        consider(exact);
    }
    for (const ShadingFrequency f : {ShadingFrequency::Flat, ShadingFrequency::Vertex, ShadingFrequency::Fragment}) {
        // (The exact torus counts from level 2: only its outline is modelled, and measured there.)
        const bool exact_torus = scene.shape == Shape::Torus && f == ShadingFrequency::Fragment;
        for (int level = kFirstModelledLevel - (exact_torus ? 1 : 0); level <= kMaxTessellation; ++level) {
            QualityChoice c;
            c.frequency = f;
            c.tessellation = level;
            const LevelGeometry g = level_geometry(scene.shape, level, s.anisotropy);
            c.predicted_error = silhouette_holds(g, radius) ? predicted_error(f, g, s) + band_per_sagitta * g.sagitta
                                                            : std::numeric_limits<double>::infinity();
            c.predicted_cost = predicted_cost(f, triangles_at(scene.shape, level), covered, scene.lights.size());
            c.outline_px = radius * g.sagitta;
            if (edge_budget && c.outline_px > edge_budget_outline_px(scene.shape)) continue;
            if (level >= kFirstModelledLevel) consider(c);
            // The exact modes' outline allowances were measured on unscaled models: under a
            // non-uniform scale they keep the wider estimate the anisotropy's square gives.
            const double exact_outline_px = c.outline_px * s.anisotropy * s.anisotropy;
            if (edge_budget && exact_outline_px > edge_budget_outline_px(scene.shape)) continue;
            if (exact_torus) {
                // The exact torus on the same triangles: shaded on the torus, so exact where the
                // outline holds.
                QualityChoice exact = c;
                exact.outline_px = exact_outline_px;
                exact.exact_torus = true;
                exact.predicted_error = exact.outline_px <= exact_torus_outline_px(level) ? 0.0
                                                                                      : std::numeric_limits<double>::infinity();
                exact.predicted_cost = c.predicted_cost + kExactTorusDrawCost + covered * kExactTorusPixelCost +
                                       triangles_at(scene.shape, level) * kExactTorusTriangleCost;
                consider(exact);
            }
            if (scene.shape == Shape::Teapot && f == ShadingFrequency::Fragment) {
                // The exact teapot on the same triangles: shaded on the patches, so exact where
                // its outline, and the edges inside it where one part hides another, hold.
                QualityChoice exact = c;
                exact.outline_px = exact_outline_px;
                exact.exact_teapot = true;
                exact.predicted_error = exact.outline_px <= exact_teapot_outline_px(level) ? 0.0
                                                                                       : std::numeric_limits<double>::infinity();
                exact.predicted_cost = kExactTeapotCost * c.predicted_cost;
                consider(exact);
            }
        }
    }
    if (!found) {
        best = most_accurate;
        best.meets_budget = false;
    }
    best.reason = describe(best, scene, budget);
    return best;
}

Scene drawn_scene(const Scene& scene, int width, int height, const CustomMesh* custom, int max_samples) {
    Scene drawn = scene;
    if (scene.quality.max_edge_error > 0.0) {
        drawn.quality.msaa = choose_samples(scene, max_samples).samples;
        drawn.quality.max_edge_error = 0.0;
    }
    if (!(scene.quality.max_error > 0.0)) return drawn;
    const QualityChoice choice = choose_quality(scene, width, height, custom);
    drawn.quality.frequency = choice.frequency;
    drawn.quality.exact_sphere = choice.exact_sphere;
    drawn.quality.exact_teapot = choice.exact_teapot;
    drawn.quality.exact_torus = choice.exact_torus;
    drawn.quality.auto_tessellation = false;
    drawn.quality.max_error = 0.0;
    drawn.tessellation = choice.tessellation;
    return drawn;
}

}  // namespace phonglab

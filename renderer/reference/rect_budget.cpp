#include "renderer/reference/rect_budget.hpp"

#include "core/scene/camera.hpp"
#include "renderer/reference/phong_reference.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>
#include <vector>

namespace phonglab {
namespace {

constexpr int kSpiralPoints = 128;   // over the visible half
constexpr int kHighlightPoints = 64; // around each rect light's highlight
constexpr int kLatticePoints = 12;   // around the mirror point of each of 5 x 5 points of it

bool has_rect_light(const Scene& scene) {
    return std::any_of(scene.lights.begin(), scene.lights.end(), [](const Light& l) { return l.type == LightType::Rect; });
}

// `count` directions of a Fibonacci spiral over the cap of half-angle `cap` (radians) around
// the unit vector `axis`.
void spiral(const glm::dvec3& axis, double cap, int count, std::vector<glm::dvec3>& out) {
    const double golden = 3.14159265358979323846 * (3.0 - std::sqrt(5.0));
    const glm::dvec3 side = glm::normalize(std::abs(axis.y) < 0.9 ? glm::cross(axis, glm::dvec3(0, 1, 0))
                                                                  : glm::cross(axis, glm::dvec3(1, 0, 0)));
    const glm::dvec3 third = glm::cross(axis, side);
    const double lowest = std::cos(cap);
    for (int i = 0; i < count; ++i) {
        const double y = 1.0 - (1.0 - lowest) * (i + 0.5) / count;  // uniform in area over the cap
        const double r = std::sqrt(std::max(0.0, 1.0 - y * y));
        const double phi = golden * i;
        out.push_back(y * axis + r * std::cos(phi) * side + r * std::sin(phi) * third);
    }
}

// The probe's normals: the visible half of the unit sphere around the model's centre, and a
// denser cap around where each rect light's highlight falls (the half vector of the eye and the
// light's centre), where a grid's points show most.
std::vector<glm::dvec3> probe_normals(const Scene& scene, const glm::dvec3& centre, const glm::dvec3& eye) {
    std::vector<glm::dvec3> out;
    const glm::dvec3 towards_eye = glm::normalize(eye - centre);
    spiral(towards_eye, 0.5 * 3.14159265358979323846, kSpiralPoints, out);
    for (const Light& light : scene.lights) {
        if (light.type != LightType::Rect) continue;
        // The sphere's point that mirrors the eye into the light's centre: the half vector of the
        // two directions from the point, found by fixed-point steps from the model's centre.
        glm::dvec3 n = towards_eye;
        bool found = true;
        for (int step = 0; step < 8 && found; ++step) {
            const glm::dvec3 p = centre + n;
            const glm::dvec3 to_light = glm::dvec3(light.position) - p, to_eye = eye - p;
            found = glm::length(to_light) > 1e-9 && glm::length(to_eye) > 1e-9;
            if (found) {
                const glm::dvec3 h = glm::normalize(to_eye) + glm::normalize(to_light);
                found = glm::length(h) > 1e-9;
                if (found) n = glm::normalize(h);
            }
        }
        if (!found || !(glm::dot(n, towards_eye) > 0.0)) continue;
        spiral(n, 0.1, kHighlightPoints, out);   // the highlight itself, about 6 degrees
        spiral(n, 0.35, kHighlightPoints, out);  // and around it, 20 degrees
        // A wide light's highlight spreads over the sphere: small caps around the mirror points of
        // a 5 x 5 lattice over the rectangle too, where a grid's point images lie.
        for (int i = 0; i <= 4; ++i) {
            for (int j = 0; j <= 4; ++j) {
                const glm::dvec3 q = glm::dvec3(light.position) + (i / 4.0 - 0.5) * glm::dvec3(light.edge_u) +
                                     (j / 4.0 - 0.5) * glm::dvec3(light.edge_v);
                glm::dvec3 m = n;
                for (int step = 0; step < 6; ++step) {
                    const glm::dvec3 p = centre + m;
                    const glm::dvec3 h = glm::normalize(eye - p) + glm::normalize(q - p);
                    if (!(glm::length(h) > 1e-9)) break;
                    m = glm::normalize(h);
                }
                if (glm::dot(m, towards_eye) > 0.0) spiral(m, 0.06, kLatticePoints, out);
            }
        }
    }
    return out;
}

double level_of(double linear, const OutputSettings& output) {
    return 255.0 * Model<double>::map_colour(glm::dvec3(linear), output.tone_map == ToneMap::Reinhard,
                                             output.encoding == Encoding::Srgb).x;
}

// The cost order measured by bench --rect (ms at 256², llvmpipe, 2 cores).
double predicted_cost(RectMode mode, int grid, double shininess) {
    switch (mode) {
        case RectMode::Grid: return 1.5 + 0.13 * double(grid) * double(grid);
        case RectMode::Point: return 13.0;
        case RectMode::Exact: break;
    }
    // The recurrence for integers up to 128, linear in sh; the boundary integral above and
    // between integers, about constant.
    const bool recurrence = shininess <= 128.0 && std::floor(shininess) == shininess;
    return recurrence ? 13.0 + 0.17 * shininess : 22.0;
}

}  // namespace

double rect_mode_error(const Scene& scene, RectMode mode, int grid) {
    const glm::dvec3 centre = scene.transform.translation;
    const glm::dvec3 eye = eye_position(scene.camera);
    const RectDraw fast{mode, mode == RectMode::Grid ? grid : 1};
    double worst = 0.0;
    for (const glm::dvec3& n : probe_normals(scene, centre, eye)) {
        const glm::dvec3 p = centre + n;
        const glm::dvec3 v = eye - p;
        const auto value = [&](RectDraw draw) {
            return shade_lights<double>(scene.material, scene.lights, p, n, v, scene.quality.specular, PowerForm::Stable,
                                        draw)
                .sum(scene.terms);
        };
        const glm::dvec3 exact = value(RectDraw{}), other = value(fast);
        for (int c = 0; c < 3; ++c) {
            worst = std::max(worst, std::abs(level_of(other[c], scene.output) - level_of(exact[c], scene.output)));
        }
    }
    return worst;
}

RectChoice choose_rect_mode(const Scene& scene) {
    // Half the budget: the shape's own error (tessellation, frequency; quality_budget.hpp) adds to
    // the light's, and each is chosen within its half.
    const double budget = 0.5 * scene.quality.max_error;
    struct Candidate {
        RectMode mode;
        int grid;
    };
    std::vector<Candidate> candidates{{RectMode::Point, 1}};
    for (const int n : {1, 2, 4, 8, 16}) candidates.push_back({RectMode::Grid, n});
    const double shininess = scene.material.shininess;
    std::sort(candidates.begin(), candidates.end(), [&](const Candidate& a, const Candidate& b) {
        return predicted_cost(a.mode, a.grid, shininess) < predicted_cost(b.mode, b.grid, shininess);
    });
    const double exact_cost = predicted_cost(RectMode::Exact, 1, shininess);
    for (const Candidate& c : candidates) {
        if (predicted_cost(c.mode, c.grid, shininess) >= exact_cost) break;
        const double error = rect_mode_error(scene, c.mode, c.grid);
        if (error <= budget) return {c.mode, c.grid, error};
    }
    return {RectMode::Exact, 1, 0.0};
}

Scene drawn_scene_with_rect_lights(const Scene& scene, int width, int height, const CustomMesh* custom) {
    Scene drawn = drawn_scene(scene, width, height, custom);
    if (scene.quality.max_error > 0.0 && has_rect_light(scene)) {
        // The probe costs milliseconds and every draw asks: the last 8 scenes' answers are kept.
        thread_local std::vector<std::pair<Scene, RectChoice>> recent;
        auto it = std::find_if(recent.begin(), recent.end(), [&](const auto& entry) { return entry.first == scene; });
        if (it == recent.end()) {
            if (recent.size() >= 8) recent.erase(recent.begin());
            recent.emplace_back(scene, choose_rect_mode(scene));
            it = recent.end() - 1;
        }
        const RectChoice choice = it->second;
        drawn.quality.rect_mode = choice.mode;
        drawn.quality.rect_grid = choice.mode == RectMode::Grid ? choice.grid : drawn.quality.rect_grid;
    }
    return drawn;
}

}  // namespace phonglab

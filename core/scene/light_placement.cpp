#include "core/scene/light_placement.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace phonglab {
namespace {

// Unit directions over the front hemisphere (z > 0, towards the default camera), above and
// around the model: a Fibonacci spiral, deterministic.
std::vector<glm::vec3> candidates() {
    constexpr int kCount = 48;
    constexpr float kGolden = 2.39996323f;  // the golden angle, radians
    std::vector<glm::vec3> out;
    for (int i = 0; i < kCount; ++i) {
        // z from 0.7 down to 0.15: in front, around the silhouette rather than between the
        // camera and the model, never edge-on.
        const float z = 0.7f - 0.55f * (float(i) + 0.5f) / float(kCount);
        const float r = std::sqrt(1.0f - z * z);
        const float a = kGolden * float(i);
        out.push_back({r * std::cos(a), r * std::sin(a), z});
    }
    return out;
}

// Where an existing light shines from, as a unit direction from the model's centre.
glm::vec3 from_direction(const Light& light) {
    const glm::vec3 v = light.type == LightType::Directional ? light.direction : light.position;
    const float length = glm::length(v);
    return length > 1e-6f ? v / length : glm::vec3(0.0f, 0.0f, 1.0f);
}

}  // namespace

Light new_light(const std::vector<Light>& existing, LightType type) {
    Light light;
    if (existing.empty() && type == LightType::Directional) return light;
    // The candidate whose nearest existing light is farthest away.
    glm::vec3 best{0.0f, 0.0f, 1.0f};
    float best_gap = -std::numeric_limits<float>::infinity();
    for (const glm::vec3& c : candidates()) {
        float gap = std::numeric_limits<float>::infinity();
        for (const Light& l : existing) gap = std::min(gap, glm::distance(c, from_direction(l)));
        if (gap > best_gap) {
            best_gap = gap;
            best = c;
        }
    }
    light.type = type;
    light.direction = best;  // towards a directional light; a spot's axis points back at it too
    light.position = kNewLightDistance * best;
    if (type == LightType::Rect) {
        // Unit edges facing the centre: it lights the side edge_u x edge_v points to, and
        // u x (u x b) = -b for unit u perpendicular to b.
        const glm::vec3 helper = std::abs(best.y) < 0.9f ? glm::vec3(0.0f, 1.0f, 0.0f) : glm::vec3(1.0f, 0.0f, 0.0f);
        light.edge_u = glm::normalize(glm::cross(helper, best));
        light.edge_v = glm::cross(light.edge_u, best);
    }
    float lit = 0.0f;
    for (const Light& l : existing) lit += std::max({l.diffuse.x, l.diffuse.y, l.diffuse.z});
    const float strength = std::max(kMinNewLightStrength, 1.0f - lit);
    light.ambient = glm::vec3(0.0f);
    light.diffuse = light.specular = glm::vec3(strength);
    return light;
}

}  // namespace phonglab

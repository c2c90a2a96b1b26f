// New lights: apart from the others, in front of the model and aimed at it, without ambient,
// and dim enough that the sum of s_d stays near 1.
#include "core/scene/light_placement.hpp"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <algorithm>

namespace phonglab {
namespace {

glm::vec3 unit_from(const Light& l) {
    return glm::normalize(l.type == LightType::Directional ? l.direction : l.position);
}

TEST(LightPlacement, AnEmptySceneGetsTheDefaultLight) {
    EXPECT_EQ(new_light({}, LightType::Directional), Light{});
}

TEST(LightPlacement, EightAddedLightsStandApartInFrontAndNeverClipTheSumFar) {
    std::vector<Light> lights{Light{}};
    for (int i = 1; i < kMaxLights; ++i) lights.push_back(new_light(lights, i % 2 ? LightType::Point : LightType::Spot));
    float lit = 0.0f;
    for (std::size_t i = 0; i < lights.size(); ++i) {
        const Light& l = lights[i];
        lit += std::max({l.diffuse.x, l.diffuse.y, l.diffuse.z});
        if (i == 0) continue;
        EXPECT_EQ(l.ambient, glm::vec3(0.0f)) << i;
        EXPECT_GE(l.diffuse.x, kMinNewLightStrength) << i;
        EXPECT_GT(unit_from(l).z, 0.1f) << "in front of the model, where the default camera looks from: " << i;
        EXPECT_NEAR(glm::length(l.position), kNewLightDistance, 1e-4f) << i;
        // A spot lights the model: its axis (towards the spot) is the direction to the spot.
        if (l.type == LightType::Spot) {
            EXPECT_GT(glm::dot(glm::normalize(l.direction), unit_from(l)), 0.999f) << i;
        }
        for (std::size_t j = 0; j < i; ++j) {
            EXPECT_GT(glm::distance(unit_from(l), unit_from(lights[j])), 0.35f) << i << " piles on " << j;
        }
    }
    // The default light is 1; the rest add at most the minimum each.
    EXPECT_LE(lit, 1.0f + float(kMaxLights - 1) * kMinNewLightStrength + 1e-5f);
}

TEST(LightPlacement, ANewRectLightFacesTheModel) {
    const Light rect = new_light({Light{}}, LightType::Rect);
    const glm::vec3 facing = glm::cross(rect.edge_u, rect.edge_v);
    EXPECT_NEAR(glm::length(facing), 1.0f, 1e-5f);
    EXPECT_LT(glm::dot(facing, glm::normalize(rect.position)), -0.999f);
}

}  // namespace
}  // namespace phonglab

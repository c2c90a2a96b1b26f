// The point light and two spots the quality tests light their scenes with, as bench --budget's
// budget_spot_lights does (bench/bench_budget.hpp, which the core tests do not link): a point
// light up and to the right, two spots either side aimed at the centre from 3.24 away, whose
// 20 degree inner cones hold the model's bounding sphere (18 degrees). `spot_colour`: the spots'
// diffuse and specular (bench --budget's: 0.6).
#pragma once

#include "core/scene/scene.hpp"

#include <vector>

namespace phonglab::testing {

inline std::vector<Light> point_and_two_spots(float spot_colour = 1.0f, float inner_deg = 20.0f) {
    std::vector<Light> lights(3);
    lights[0].type = LightType::Point;
    lights[0].position = {1.5f, 1.5f, 2.0f};
    for (int i = 1; i < 3; ++i) {
        Light& spot = lights[std::size_t(i)];
        spot.type = LightType::Spot;
        spot.position = {i == 1 ? -2.0f : 2.0f, 0.5f, 2.5f};
        spot.direction = spot.position;
        spot.inner_deg = inner_deg;
        spot.outer_deg = 30.0f;
        spot.diffuse = spot.specular = glm::vec3(spot_colour);
    }
    return lights;
}

}  // namespace phonglab::testing

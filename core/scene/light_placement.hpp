// Where a light the user adds goes, and how bright it is: apart from the lights already there,
// in front of the model (the side the default camera sees), aimed at it, with no ambient and a
// strength that keeps the lights' sum of s_d near 1 so the model does not clip to white.
#pragma once

#include "core/scene/scene.hpp"

#include <vector>

namespace phonglab {

// The distance from the model's centre at which new point and spot lights are placed: just
// outside the unit sphere the model is scaled into, near the silhouette as the default camera
// (distance 3, 45 degrees) sees it, so their markers show in the preview.
inline constexpr float kNewLightDistance = 1.35f;
// The dimmest a new light is made (its s_d and s_s), however bright the others are already.
inline constexpr float kMinNewLightStrength = 0.25f;

// A new light of `type` for a scene lit by `existing`: its position (point, spot, rect) or
// direction (directional) the candidate on the front hemisphere farthest from every existing
// light's; a spot's axis and a rect's face towards the model's centre; s_a 0; s_d = s_s grey at
// max(kMinNewLightStrength, 1 - the existing lights' summed largest s_d component). The first
// light of an empty scene is the default Light (the classic head light of the default scene).
Light new_light(const std::vector<Light>& existing, LightType type);

}  // namespace phonglab

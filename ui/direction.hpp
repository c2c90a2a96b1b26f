// Directions as azimuth/elevation, with the camera's convention (core/scene/scene.hpp): azimuth 0
// and elevation 0 point along +z (towards the default eye), azimuth turns towards +x,
// elevation towards +y. Angles in degrees.
#pragma once

#include <glm/vec3.hpp>

namespace phonglab::ui {

struct Angles {
    double azimuth_deg = 0.0;
    double elevation_deg = 0.0;
};

Angles angles_of(const glm::dvec3& direction);  // any non-zero vector
glm::dvec3 direction_of(const Angles& angles);   // unit length

// The sphere widget: a point (x right, y up) of the unit disc becomes the direction on the
// front (z >= 0) or back hemisphere; outside the disc it snaps to the horizon circle.
glm::dvec3 direction_from_disc(double x, double y, bool back_hemisphere);

}  // namespace phonglab::ui

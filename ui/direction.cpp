#include "ui/direction.hpp"

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include <algorithm>
#include <cmath>

namespace phonglab::ui {

Angles angles_of(const glm::dvec3& direction) {
    const glm::dvec3 d = glm::normalize(direction);
    Angles a;
    a.elevation_deg = glm::degrees(std::asin(std::clamp(d.y, -1.0, 1.0)));
    a.azimuth_deg = (d.x == 0.0 && d.z == 0.0) ? 0.0 : glm::degrees(std::atan2(d.x, d.z));
    return a;
}

glm::dvec3 direction_of(const Angles& angles) {
    const double az = glm::radians(angles.azimuth_deg);
    const double el = glm::radians(angles.elevation_deg);
    return {std::sin(az) * std::cos(el), std::sin(el), std::cos(az) * std::cos(el)};
}

glm::dvec3 direction_from_disc(double x, double y, bool back_hemisphere) {
    const double r2 = x * x + y * y;
    if (r2 >= 1.0) {
        const double r = std::sqrt(r2);
        return {x / r, y / r, 0.0};
    }
    const double z = std::sqrt(1.0 - r2);
    return {x, y, back_hemisphere ? -z : z};
}

}  // namespace phonglab::ui

#include "renderer/camera.hpp"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/trigonometric.hpp>

#include <cmath>

namespace phonglab {

glm::dvec3 eye_position(const Camera& camera) {
    const double az = glm::radians(camera.azimuth_deg);
    const double el = glm::radians(camera.elevation_deg);
    const glm::dvec3 offset{std::sin(az) * std::cos(el), std::sin(el), std::cos(az) * std::cos(el)};
    return camera.target + camera.distance * offset;
}

glm::dmat4 view_matrix(const Camera& camera) {
    return glm::lookAt(eye_position(camera), camera.target, glm::dvec3{0.0, 1.0, 0.0});
}

glm::dmat4 projection_matrix(const Camera& camera, double aspect) {
    // The field of view spans the smaller side, so a tall, narrow picture (side by side A/B)
    // still shows the whole shape.
    double fov = glm::radians(camera.fov_y_deg);
    if (aspect < 1.0) fov = 2.0 * std::atan(std::tan(fov / 2.0) / aspect);
    return glm::perspective(fov, aspect, camera.near_plane, camera.far_plane);
}

glm::dmat4 model_matrix(const Transform& transform) {
    glm::dmat4 m{1.0};
    m = glm::translate(m, transform.translation);
    m = glm::rotate(m, glm::radians(transform.rotation_deg.z), glm::dvec3{0, 0, 1});
    m = glm::rotate(m, glm::radians(transform.rotation_deg.y), glm::dvec3{0, 1, 0});
    m = glm::rotate(m, glm::radians(transform.rotation_deg.x), glm::dvec3{1, 0, 0});
    m = glm::scale(m, transform.scale);
    return m;
}

glm::dmat3 normal_matrix(const glm::dmat4& model) {
    return glm::transpose(glm::inverse(glm::dmat3{model}));
}

}  // namespace phonglab

#include "core/scene/camera.hpp"

#include "core/geometry/mesh.hpp"

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/trigonometric.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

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

Status check_model_matrix(const glm::dmat4& model) {
    for (int c = 0; c < 4; ++c) {
        for (int r = 0; r < 4; ++r) {
            if (!std::isfinite(model[c][r])) {
                return Error{"the model matrix has a non-finite entry"};
            }
        }
    }
    const double det = glm::determinant(glm::dmat3{model});
    if (!(std::abs(det) >= kMinModelDeterminant)) {
        char text[160];
        std::snprintf(text, sizeof text,
                      "the model matrix is degenerate: |det| = %.3g is below %.0e, too small to invert", std::abs(det),
                      kMinModelDeterminant);
        return Error{text};
    }
    return {};
}

double triangles_at(Shape shape, int level) {
    const double four_to_the = std::pow(4.0, level);
    switch (shape) {
        case Shape::Sphere: return 20.0 * four_to_the;
        case Shape::Cube: return 12.0 * four_to_the;
        case Shape::Plane: return 2.0 * four_to_the;
        case Shape::Torus: return 36.0 * four_to_the;
        case Shape::Teapot: return 16.0 * four_to_the;
    }
    return 20.0 * four_to_the;
}

double projected_radius_px(const Scene& scene, int width, int height) {
    const double scale = std::max({scene.transform.scale.x, scene.transform.scale.y, scene.transform.scale.z});
    const double distance = std::max(glm::length(eye_position(scene.camera) - scene.transform.translation), 1e-6);
    const double radius = std::min(scale / distance, 0.999);  // sine of the bounding sphere's half-angle
    const double aspect = double(width) / double(height);
    double fov = glm::radians(scene.camera.fov_y_deg);
    if (aspect < 1.0) fov = 2.0 * std::atan(std::tan(fov / 2.0) / aspect);
    return std::tan(std::asin(radius)) / std::tan(fov / 2.0) * double(height) / 2.0;
}

int effective_tessellation(const Scene& scene, int width, int height) {
    if (!scene.quality.auto_tessellation) return std::clamp(scene.tessellation, kMinTessellation, kMaxTessellation);
    const double radius_px = projected_radius_px(scene, width, height);
    const double area = std::acos(-1.0) * radius_px * radius_px;
    for (int level = kMinTessellation; level < kMaxTessellation; ++level) {
        if (area / (triangles_at(scene.shape, level) / 2.0) <= kAutoPixelsPerTriangle) return level;
    }
    return kMaxTessellation;
}

}  // namespace phonglab

#include "core/scene/light_gizmo.hpp"

#include "core/scene/camera.hpp"
#include "core/scene/params.hpp"

#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>
#include <glm/matrix.hpp>

#include <algorithm>
#include <cmath>

namespace phonglab {
namespace {

glm::dvec3 unit_or(const glm::dvec3& v, const glm::dvec3& fallback) {
    const double length = glm::length(v);
    return length > 1e-12 && std::isfinite(length) ? v / length : fallback;
}

glm::dvec3 direction_handle(const Light& light, const GizmoSphere& model) {
    return model.centre + kDirectionHandleDistance * model.radius *
                              unit_or(glm::dvec3(light.direction), glm::dvec3(0.0, 0.0, 1.0));
}

glm::dvec3 aim_handle(const Light& light) {
    return glm::dvec3(light.position) -
           kAimHandleLength * unit_or(glm::dvec3(light.direction), glm::dvec3(0.0, 0.0, 1.0));
}

// Where the ray meets the plane through `point` that faces the eye (its normal the view axis).
std::optional<glm::dvec3> on_facing_plane(const Ray& ray, const Camera& camera, const glm::dvec3& point) {
    const glm::dvec3 forward = unit_or(camera.target - eye_position(camera), glm::dvec3(0.0, 0.0, -1.0));
    const double along = glm::dot(ray.direction, forward);
    if (!(std::abs(along) > 1e-9)) return std::nullopt;
    const double t = glm::dot(point - ray.origin, forward) / along;
    if (!(t > 0.0) || !std::isfinite(t)) return std::nullopt;
    return ray.origin + t * ray.direction;
}

glm::vec3 clamp_position(const glm::dvec3& p) {
    const auto c = [](double v) { return float(std::clamp(v, -kMaxLightPosition, kMaxLightPosition)); };
    return glm::vec3(c(p.x), c(p.y), c(p.z));
}

}  // namespace

const char* to_string(GizmoHandle handle) {
    switch (handle) {
        case GizmoHandle::Direction: return "direction";
        case GizmoHandle::Position: return "position";
        case GizmoHandle::Aim: return "aim";
    }
    return "?";
}

std::vector<GizmoSpot> gizmo_handles(const std::vector<Light>& lights, const GizmoSphere& model) {
    std::vector<GizmoSpot> spots;
    for (std::size_t i = 0; i < lights.size(); ++i) {
        const Light& light = lights[i];
        const int index = int(i);
        if (light.type == LightType::Directional) {
            spots.push_back({index, GizmoHandle::Direction, direction_handle(light, model)});
            continue;
        }
        spots.push_back({index, GizmoHandle::Position, glm::dvec3(light.position)});
        if (light.type == LightType::Spot) spots.push_back({index, GizmoHandle::Aim, aim_handle(light)});
    }
    return spots;
}

std::optional<glm::dvec2> project_to_pixels(const Camera& camera, const glm::dvec3& world, int width, int height) {
    const glm::dvec4 clip =
        projection_matrix(camera, double(width) / double(height)) * view_matrix(camera) * glm::dvec4(world, 1.0);
    if (!(clip.w > camera.near_plane)) return std::nullopt;
    return glm::dvec2((clip.x / clip.w + 1.0) * 0.5 * width, (1.0 - clip.y / clip.w) * 0.5 * height);
}

Ray pixel_ray(const Camera& camera, int width, int height, double x, double y) {
    const glm::dmat4 inverse =
        glm::inverse(projection_matrix(camera, double(width) / double(std::max(1, height))) * view_matrix(camera));
    const double ndc_x = 2.0 * x / double(std::max(1, width)) - 1.0;
    const double ndc_y = 1.0 - 2.0 * y / double(std::max(1, height));
    const glm::dvec4 far = inverse * glm::dvec4(ndc_x, ndc_y, 1.0, 1.0);
    const glm::dvec3 eye = eye_position(camera);
    Ray ray;
    ray.origin = eye;
    ray.direction = unit_or(glm::dvec3(far) / far.w - eye, glm::dvec3(0.0, 0.0, -1.0));
    return ray;
}

Light drag_handle(const Light& start, GizmoHandle handle, const Camera& camera, int width, int height, double x,
                  double y, const GizmoSphere& model) {
    Light light = start;
    const Ray ray = pixel_ray(camera, width, height, x, y);
    switch (handle) {
        case GizmoHandle::Direction: {
            const double radius = kDirectionHandleDistance * model.radius;
            const glm::dvec3 eye = ray.origin;
            // Which side it started on: towards the eye (in front of the outline) or away.
            const glm::dvec3 from_centre = direction_handle(start, model) - model.centre;
            const bool front = glm::dot(from_centre, eye - model.centre) > radius * radius;
            // |o + t d - c|^2 = r^2
            const glm::dvec3 oc = eye - model.centre;
            const double b = glm::dot(oc, ray.direction);
            const double disc = b * b - (glm::dot(oc, oc) - radius * radius);
            glm::dvec3 on_sphere;
            if (disc >= 0.0) {
                const double root = std::sqrt(disc);
                on_sphere = eye + (front ? -b - root : -b + root) * ray.direction;
            } else {
                // Off the sphere: its outline point nearest the ray.
                const glm::dvec3 nearest = eye - b * ray.direction;
                on_sphere = model.centre + radius * unit_or(nearest - model.centre, from_centre / radius);
            }
            const glm::dvec3 d = unit_or(on_sphere - model.centre, unit_or(from_centre, glm::dvec3(0, 0, 1)));
            light.direction = glm::vec3(d);
            break;
        }
        case GizmoHandle::Position:
            if (const auto p = on_facing_plane(ray, camera, glm::dvec3(start.position))) light.position = clamp_position(*p);
            break;
        case GizmoHandle::Aim: {
            const auto tip = on_facing_plane(ray, camera, aim_handle(start));
            if (!tip) break;
            const glm::dvec3 axis = glm::dvec3(start.position) - *tip;
            if (glm::length(axis) > 1e-6) light.direction = glm::vec3(glm::normalize(axis));
            break;
        }
    }
    return light;
}

}  // namespace phonglab

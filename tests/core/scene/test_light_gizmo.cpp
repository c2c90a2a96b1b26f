// Dragging lights by their handles (core/scene/light_gizmo.hpp): the ray through a pixel goes
// through what projects there, and after a drag the handle is under the pointer: a position
// keeps its depth, a direction stays a unit vector on the side of the model it started on, a
// spot's aim handle follows the pointer. Checked from several cameras.
#include "core/scene/light_gizmo.hpp"

#include "core/scene/camera.hpp"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <vector>

namespace phonglab {
namespace {

constexpr int kW = 640, kH = 480;

std::vector<Camera> cameras() {
    std::vector<Camera> all;
    for (double az : {0.0, 37.0, -120.0}) {
        for (double el : {0.0, 25.0, -60.0}) {
            Camera c;
            c.azimuth_deg = az;
            c.elevation_deg = el;
            c.distance = 3.5;
            c.target = glm::dvec3(0.1, -0.2, 0.05);
            all.push_back(c);
        }
    }
    return all;
}

glm::dvec2 must_project(const Camera& camera, const glm::dvec3& p) {
    const auto at = project_to_pixels(camera, p, kW, kH);
    EXPECT_TRUE(at.has_value());
    return at.value_or(glm::dvec2(-1));
}

// The handle of `light` of that kind.
glm::dvec3 handle_of(const Light& light, GizmoHandle handle, const GizmoSphere& sphere) {
    for (const GizmoSpot& spot : gizmo_handles({light}, sphere)) {
        if (spot.handle == handle) return spot.world;
    }
    ADD_FAILURE() << "no " << to_string(handle) << " handle";
    return glm::dvec3(0);
}

TEST(LightGizmo, ThePixelRayPassesThroughWhatProjectsThere) {
    for (const Camera& camera : cameras()) {
        for (const glm::dvec3 p : {glm::dvec3(0.3, 0.4, 0.2), glm::dvec3(-0.8, 0.1, 0.6), glm::dvec3(0.0)}) {
            const glm::dvec2 at = must_project(camera, p);
            const Ray ray = pixel_ray(camera, kW, kH, at.x, at.y);
            EXPECT_NEAR(glm::length(ray.direction), 1.0, 1e-12);
            const glm::dvec3 to_p = p - ray.origin;
            const double off = glm::length(to_p - glm::dot(to_p, ray.direction) * ray.direction);
            EXPECT_LT(off, 1e-9) << "azimuth " << camera.azimuth_deg;
        }
    }
}

TEST(LightGizmo, EachLightHasItsHandles) {
    Light d, p, s, r;
    d.type = LightType::Directional;
    p.type = LightType::Point;
    s.type = LightType::Spot;
    r.type = LightType::Rect;
    const std::vector<GizmoSpot> spots = gizmo_handles({d, p, s, r}, GizmoSphere{glm::dvec3(0), 2.0});
    ASSERT_EQ(spots.size(), 5u);
    EXPECT_EQ(spots[0].handle, GizmoHandle::Direction);
    EXPECT_NEAR(glm::length(spots[0].world), kDirectionHandleDistance * 2.0, 1e-6);
    EXPECT_EQ(spots[1].handle, GizmoHandle::Position);
    EXPECT_EQ(spots[2].light, 2);
    EXPECT_EQ(spots[3].handle, GizmoHandle::Aim);
    EXPECT_NEAR(glm::length(spots[3].world - glm::dvec3(s.position)), kAimHandleLength, 1e-6);
    EXPECT_EQ(spots[4].light, 3);
}

TEST(LightGizmo, APositionFollowsThePointerAtItsDepth) {
    Light light;
    light.type = LightType::Spot;
    light.position = glm::vec3(0.4f, 0.5f, 0.9f);
    const glm::vec3 axis = light.direction;
    for (const Camera& camera : cameras()) {
        const glm::dvec3 eye = eye_position(camera);
        const glm::dvec3 forward = glm::normalize(camera.target - eye);
        if (glm::dot(glm::dvec3(light.position) - eye, forward) < 0.5) continue;  // behind this camera
        const glm::dvec2 at = must_project(camera, glm::dvec3(light.position));
        const glm::dvec2 to = at + glm::dvec2(70, -35);
        const Light moved = drag_handle(light, GizmoHandle::Position, camera, kW, kH, to.x, to.y, GizmoSphere{});
        const glm::dvec2 now = must_project(camera, glm::dvec3(moved.position));
        EXPECT_NEAR(now.x, to.x, 0.01);
        EXPECT_NEAR(now.y, to.y, 0.01);
        EXPECT_NEAR(glm::dot(glm::dvec3(moved.position) - eye, forward),
                    glm::dot(glm::dvec3(light.position) - eye, forward), 1e-5);
        EXPECT_EQ(moved.direction, axis) << "a spot keeps its axis while it moves";
        // Back to where it was: the light is where it was.
        const Light back = drag_handle(light, GizmoHandle::Position, camera, kW, kH, at.x, at.y, GizmoSphere{});
        EXPECT_LT(glm::length(back.position - light.position), 1e-5f);
    }
}

TEST(LightGizmo, ADirectionFollowsThePointerOnItsSideOfTheSphere) {
    const GizmoSphere sphere{glm::dvec3(0.1, -0.2, 0.05), 0.8};
    for (const Camera& camera : cameras()) {
        const glm::dvec3 eye = eye_position(camera);
        for (const bool towards_eye : {true, false}) {
            Light light;
            light.type = LightType::Directional;
            // Half-way between the view axis and the outline, in front of the model or behind it.
            const glm::dvec3 to_eye = glm::normalize(eye - sphere.centre);
            const glm::dvec3 side = glm::normalize(glm::cross(to_eye, glm::dvec3(0.3, 1.0, 0.2)));
            light.direction = glm::vec3(glm::normalize((towards_eye ? 1.0 : -1.0) * to_eye + side));
            const glm::dvec3 handle = handle_of(light, GizmoHandle::Direction, sphere);
            const glm::dvec2 to = must_project(camera, handle) + glm::dvec2(12, 9);
            const Light moved = drag_handle(light, GizmoHandle::Direction, camera, kW, kH, to.x, to.y, sphere);
            EXPECT_NEAR(glm::length(glm::dvec3(moved.direction)), 1.0, 1e-6);
            const glm::dvec3 now = handle_of(moved, GizmoHandle::Direction, sphere);
            const glm::dvec2 at = must_project(camera, now);
            EXPECT_NEAR(at.x, to.x, 0.05) << (towards_eye ? "front" : "back");
            EXPECT_NEAR(at.y, to.y, 0.05) << (towards_eye ? "front" : "back");
            EXPECT_EQ(glm::dot(glm::dvec3(moved.direction), to_eye) > 0, towards_eye) << "it stays on its side";
        }
        // Dragged far off the sphere: the handle runs along the outline, still a unit vector.
        Light light;
        const Light off = drag_handle(light, GizmoHandle::Direction, camera, kW, kH, -4000, 200, sphere);
        EXPECT_NEAR(glm::length(glm::dvec3(off.direction)), 1.0, 1e-6);
    }
}

TEST(LightGizmo, ASpotsAimHandleFollowsThePointer) {
    Light light;
    light.type = LightType::Spot;
    light.position = glm::vec3(0.9f, 0.7f, 1.1f);
    light.direction = light.position;  // at the origin
    for (const Camera& camera : cameras()) {
        const glm::dvec3 eye = eye_position(camera);
        const glm::dvec3 forward = glm::normalize(camera.target - eye);
        if (glm::dot(glm::dvec3(light.position) - eye, forward) < 0.5) continue;
        const glm::dvec3 tip = handle_of(light, GizmoHandle::Aim, GizmoSphere{});
        const glm::dvec2 to = must_project(camera, tip) + glm::dvec2(-20, 25);
        const Light moved = drag_handle(light, GizmoHandle::Aim, camera, kW, kH, to.x, to.y, GizmoSphere{});
        EXPECT_EQ(moved.position, light.position);
        EXPECT_NEAR(glm::length(glm::dvec3(moved.direction)), 1.0, 1e-6);
        // The new handle is on the ray through the pointer (at its own distance along the axis).
        const glm::dvec3 now = handle_of(moved, GizmoHandle::Aim, GizmoSphere{});
        const glm::dvec2 at = must_project(camera, now);
        const glm::dvec2 from_light = must_project(camera, glm::dvec3(light.position));
        // The handle keeps its length along the new axis, so it lies on the line from the
        // light's pixel through the pointer.
        const glm::dvec2 a = glm::normalize(at - from_light), b = glm::normalize(to - from_light);
        EXPECT_NEAR(a.x * b.y - a.y * b.x, 0.0, 1e-3);
        EXPECT_GT(glm::dot(a, b), 0.0);
    }
}

}  // namespace
}  // namespace phonglab

#include "core/scene/camera.hpp"
#include "core/geometry/mesh.hpp"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

namespace phonglab {
namespace {

void expect_near(const glm::dvec3& a, const glm::dvec3& b, double tolerance = 1e-12) {
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(a[i], b[i], tolerance) << "component " << i;
}

TEST(Camera, DefaultEyeIsOnPlusZAtDistanceThree) {
    expect_near(eye_position(Camera{}), {0, 0, 3});
    Camera c;
    c.azimuth_deg = 90;
    expect_near(eye_position(c), {3, 0, 0});
    c = Camera{};
    c.elevation_deg = 30;
    expect_near(eye_position(c), {0, 1.5, 3 * std::sqrt(3.0) / 2});
}

TEST(Camera, ProjectionMapsTargetToScreenCentre) {
    const Camera c;
    const glm::dvec4 clip = projection_matrix(c, 1.0) * view_matrix(c) * glm::dvec4(0, 0, 0, 1);
    EXPECT_NEAR(clip.x / clip.w, 0.0, 1e-15);
    EXPECT_NEAR(clip.y / clip.w, 0.0, 1e-15);
    // +y in the world is up on the screen, +x is right.
    const glm::dvec4 up = projection_matrix(c, 1.0) * view_matrix(c) * glm::dvec4(0.5, 0.5, 0, 1);
    EXPECT_GT(up.x / up.w, 0.0);
    EXPECT_GT(up.y / up.w, 0.0);
}

TEST(NormalMatrix, KeepsNormalsPerpendicularUnderNonUniformScale) {
    Transform t;
    t.scale = {3.0, 0.25, 1.0};
    t.rotation_deg = {30, 45, 10};
    const glm::dmat4 model = model_matrix(t);
    const glm::dmat3 normals = normal_matrix(model);
    // A surface with normal n and tangent u: after the transform, N n must stay perpendicular
    // to M u. The plain model matrix fails this.
    const glm::dvec3 n = glm::normalize(glm::dvec3(1, 1, 0));
    const glm::dvec3 u = glm::normalize(glm::dvec3(1, -1, 0));
    const glm::dvec3 u_world = glm::dmat3(model) * u;
    EXPECT_NEAR(glm::dot(normals * n, u_world), 0.0, 1e-12);
    EXPECT_GT(std::abs(glm::dot(glm::dmat3(model) * n, u_world)), 0.1);
}

TEST(ModelMatrix, ScalesThenRotatesThenTranslates) {
    Transform t;
    t.scale = {2, 1, 1};
    t.rotation_deg = {0, 0, 90};
    t.translation = {0, 0, 5};
    const glm::dvec4 p = model_matrix(t) * glm::dvec4(1, 0, 0, 1);
    expect_near(glm::dvec3(p), {0, 2, 5});
}

TEST(AutomaticTessellation, GrowsWithThePictureAndStopsAtTheTarget) {
    Scene scene;
    EXPECT_EQ(effective_tessellation(scene, 512, 512), scene.tessellation) << "off: the scene's own level";
    scene.quality.auto_tessellation = true;
    EXPECT_EQ(effective_tessellation(scene, 512, 512), 4);
    EXPECT_EQ(effective_tessellation(scene, 1024, 1024), 5);
    int previous = kMinTessellation;
    for (int size : {16, 64, 256, 1024, 4096}) {
        const int level = effective_tessellation(scene, size, size);
        EXPECT_GE(level, previous) << size;
        previous = level;
    }
    // Closer or bigger means finer.
    Scene near = scene;
    near.camera.distance = 1.5;
    EXPECT_GT(effective_tessellation(near, 512, 512), effective_tessellation(scene, 512, 512));
}

}  // namespace
}  // namespace phonglab

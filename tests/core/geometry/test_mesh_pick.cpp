// Picking: the triangle under a pixel is the one the depth buffer keeps.
#include "core/geometry/mesh_pick.hpp"

#include "core/scene/camera.hpp"

#include <gtest/gtest.h>

namespace phonglab {
namespace {

// Two quads side by side in z = 0 ("left", "right") and a wider one behind them ("back").
Mesh three_quads() {
    Mesh mesh;
    const auto quad = [&](const std::string& name, float x0, float x1, float z) {
        const auto base = std::uint32_t(mesh.vertices.size());
        for (const glm::vec2 c : {glm::vec2(x0, -0.5f), glm::vec2(x1, -0.5f), glm::vec2(x1, 0.5f), glm::vec2(x0, 0.5f)}) {
            mesh.vertices.push_back(Vertex{glm::vec3(c, z), glm::vec3(0, 0, 1), glm::vec2(0)});
        }
        mesh.groups.push_back(MeshGroup{name, std::uint32_t(mesh.indices.size()), 6});
        for (const std::uint32_t i : {0U, 1U, 2U, 0U, 2U, 3U}) mesh.indices.push_back(base + i);
    };
    quad("left", -0.6f, 0.0f, 0.0f);
    quad("right", 0.0f, 0.6f, 0.0f);
    quad("back", -0.9f, 0.9f, -0.5f);
    return mesh;
}

// Where a world point lands in the picture (pixels, y down).
glm::dvec2 pixel_of(const Camera& camera, const Transform& t, glm::dvec3 p, int w, int h) {
    const glm::dvec4 clip = projection_matrix(camera, double(w) / h) * view_matrix(camera) * model_matrix(t) * glm::dvec4(p, 1.0);
    return {(clip.x / clip.w + 1.0) * 0.5 * w, (1.0 - clip.y / clip.w) * 0.5 * h};
}

std::string picked(const Mesh& mesh, const Transform& t, const Camera& camera, glm::dvec3 p, int w = 320, int h = 200) {
    const glm::dvec2 at = pixel_of(camera, t, p, w, h);
    const std::optional<std::size_t> triangle = pick_triangle(mesh, t, camera, w, h, at.x, at.y);
    return triangle ? group_of_triangle(mesh, *triangle) : "(none)";
}

TEST(MeshPick, TheNearestTriangleUnderThePixelIsPicked) {
    const Mesh mesh = three_quads();
    const Camera camera;  // on +z, looking down -z
    const Transform none;
    EXPECT_EQ(picked(mesh, none, camera, {-0.3, 0.2, 0.0}), "left");
    EXPECT_EQ(picked(mesh, none, camera, {0.3, -0.2, 0.0}), "right");
    EXPECT_EQ(picked(mesh, none, camera, {0.8, 0.0, -0.5}), "back");  // only the back one is there
    EXPECT_EQ(picked(mesh, none, camera, {0.0, 0.9, 0.0}), "(none)");
    EXPECT_FALSE(pick_triangle(mesh, none, camera, 0, 0, 0, 0));
}

TEST(MeshPick, TheModelTransformAndTheCameraAreThoseOfTheDraw) {
    const Mesh mesh = three_quads();
    Transform turned;
    turned.rotation_deg = {0.0, 180.0, 0.0};  // seen from behind: the back quad is in front
    const Camera camera;
    EXPECT_EQ(picked(mesh, turned, camera, {-0.3, 0.2, 0.0}), "back");
    EXPECT_EQ(picked(mesh, turned, camera, {0.8, 0.0, -0.5}), "back");
    Camera above;
    above.elevation_deg = 60.0;
    above.azimuth_deg = 30.0;
    Transform moved;
    moved.translation = {0.2, -0.1, 0.3};
    moved.scale = {1.5, 0.5, 1.0};
    EXPECT_EQ(picked(mesh, moved, above, {0.3, 0.1, 0.0}, 200, 320), "right");
    EXPECT_EQ(picked(mesh, moved, above, {-0.3, -0.1, 0.0}, 200, 320), "left");
}

TEST(MeshPick, AMeshWithoutGroupsIsAllOneGroup) {
    Mesh mesh = three_quads();
    mesh.groups.clear();
    EXPECT_EQ(group_of_triangle(mesh, 0), "");
    EXPECT_EQ(group_of_triangle(three_quads(), 5), "back");
}

}  // namespace
}  // namespace phonglab

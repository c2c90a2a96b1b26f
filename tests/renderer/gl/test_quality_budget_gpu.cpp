// The accuracy budget against the truth: on a fixed grid of scenes (the sphere, the torus, the
// cube and the plane, dull to mirror-like, small and large pictures, a directional and a point
// light, and on the flat shapes a light whose highlight falls on a face and a far point light,
// for per vertex on flat faces), the GPU draws each in the quality chosen for a budget and the
// analytic reference says how far it is.
#include "tests/support/gl_test_support.hpp"

#include "core/geometry/mesh.hpp"
#include "core/geometry/mesh_obj.hpp"
#include "core/imaging/image_compare.hpp"
#include "core/scene/quality_budget.hpp"
#include "renderer/gl/phong_renderer.hpp"
#include "renderer/reference/reference_renderer.hpp"
#include "tests/support/spot_lights.hpp"

#include <gtest/gtest.h>

#include <glad/gl.h>

#include <iostream>
#include <string>

namespace phonglab {
namespace {

TEST(QualityBudgetGpu, EveryChoiceThatMeetsItsModelMeetsTheBudgetAgainstTheTruth) {
    testing::gl_context();
    gl::PhongRenderer renderer;
    int checked = 0;
    for (const Shape shape : {Shape::Sphere, Shape::Torus, Shape::Cube, Shape::Plane, Shape::Teapot})
    for (const float sh : {2.0f, 8.0f, 256.0f, 20000.0f})
    for (const int size : {64, 160})
    for (const double levels : {1.0, 4.0})
    for (const int light : {0, 1, 2, 3, 4}) {
        // 0: the default directional light; 1: a point light; on the cube and the plane, 2: a
        // directional light from the eye, whose highlight peaks on the front face (per vertex
        // must go finer), 3: a far point light, whose colour varies slowly over a face (per
        // vertex can do), and 4: bench --budget's point light and two spots (their faces
        // measured on samples where the bounds are short).
        const bool flat = shape == Shape::Cube || shape == Shape::Plane;
        if (light >= 2 && !flat) continue;
        const bool point = light == 1;
        Scene scene;
        scene.shape = shape;
        scene.material.shininess = sh;
        scene.quality.max_error = levels;
        scene.camera.elevation_deg = 20;
        if (point) {
            scene.lights[0].type = LightType::Point;
            scene.lights[0].position = {1.5f, 1.2f, 2.0f};
        }
        if (light == 3) {
            scene.lights[0].type = LightType::Point;
            scene.lights[0].position = {6.0f, 8.0f, 14.0f};
        }
        if (light == 4) scene.lights = testing::point_and_two_spots(0.6f);
        if (light == 2) {
            scene.camera.elevation_deg = 10;
            scene.camera.azimuth_deg = 5;
            scene.lights[0].direction = {0.1f, 0.15f, 1.0f};
        }
        const QualityChoice choice = choose_quality(scene, size, size, nullptr);
        if (!choice.meets_budget) continue;
        const Image actual = renderer.render_image(scene, size, size);
        const ReferenceImage truth = render_reference(scene, size, size, ReferenceGeometry::Analytic);
        const Comparison c = compare_images(actual, encode_reference(truth, scene.output), reference_regions(truth));
        std::cout << "[budget] " << to_string(shape) << " sh " << sh << " " << size << "px budget " << levels
                  << (point ? " point" : light == 2 ? " from the eye" : light == 3 ? " far point" : light == 4 ? " point and spots" : " directional") << ": " << choice.reason << "; interior max "
                  << c.interior.max_delta << std::endl;
        EXPECT_LE(c.interior.max_delta, levels) << choice.reason << " (" << to_string(shape) << " sh " << sh << ", "
                                                << size << "px, " << (point ? "point" : light == 2 ? "from the eye" : light == 3 ? "far point" : light == 4 ? "point and spots" : "directional") << ")";
        ++checked;
    }
    EXPECT_GT(checked, 50);
}

// The silhouette budget against a perfectly antialiased edge (the truth's outline pixels 4x4
// supersampled): every choice that meets its model measures within the budget, on the
// outline's mean.
// An OBJ against its own triangles drawn per fragment in double (its truth): a real scan (the
// Stanford bunny of bench --budget) and the sphere's and the torus's triangles as an OBJ holds
// them, dull and shiny, under the default light and a point light, at budgets 1 to 4. Per
// vertex is chosen where the model allows (the dense sphere), and every choice is within.
TEST(QualityBudgetGpu, AnObjsChoiceMeetsTheBudgetAgainstItsOwnTriangles) {
    testing::gl_context();
    gl::PhongRenderer renderer;
    ObjLoadResult bunny = load_obj(std::string(PHONGLAB_SOURCE_DIR) + "/bench/data/bunny.obj");
    ASSERT_TRUE(bunny.mesh.ok()) << bunny.mesh.error().message;
    const CustomMesh meshes[] = {make_custom_mesh("gpu-budget-bunny", std::move(*bunny.mesh)),
                                 make_custom_mesh("gpu-budget-sphere-6", make_mesh(Shape::Sphere, 6)),
                                 make_custom_mesh("gpu-budget-torus-5", make_mesh(Shape::Torus, 5))};
    int checked = 0, not_per_fragment = 0;
    for (const CustomMesh& mesh : meshes)
    for (const float sh : {4.0f, 256.0f})
    for (const int size : {64, 256})
    for (const double levels : {1.0, 2.0, 4.0})
    for (const bool point : {false, true}) {
        Scene scene;
        scene.material.shininess = sh;
        scene.quality.max_error = levels;
        scene.camera.elevation_deg = 20;
        scene.camera.azimuth_deg = 30;
        if (point) {
            scene.lights[0].type = LightType::Point;
            scene.lights[0].position = {1.5f, 1.2f, 2.0f};
        }
        const QualityChoice choice = choose_quality(scene, size, size, &mesh);
        ASSERT_TRUE(choice.meets_budget) << "per fragment is exact on an OBJ";
        not_per_fragment += choice.frequency != ShadingFrequency::Fragment ? 1 : 0;
        const Image actual = renderer.render_image(scene, size, size, &mesh);
        const ReferenceImage truth = render_reference(scene, size, size, ReferenceGeometry::Analytic, &mesh);
        const Comparison c = compare_images(actual, encode_reference(truth, scene.output), reference_regions(truth));
        EXPECT_LE(c.interior.max_delta, levels) << mesh.key << " sh " << sh << " " << size << "px, budget " << levels
                                                << (point ? ", point light" : "") << ": " << choice.reason;
        ++checked;
    }
    EXPECT_EQ(checked, 72);
    EXPECT_GT(not_per_fragment, 0) << "the grid never leaves per fragment: it tests nothing but the exact choice";
}

TEST(QualityBudgetGpu, EveryEdgeChoiceThatMeetsItsModelMeetsTheBudget) {
    testing::gl_context();
    gl::PhongRenderer renderer;
    GLint max_samples = 1;
    glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
    int checked = 0, multisampled = 0;
    for (const Shape shape : {Shape::Sphere, Shape::Torus, Shape::Cube})
    for (const int size : {64, 160})
    for (const double levels : {3.0, 8.0})
    for (const bool point : {false, true}) {
        Scene scene;
        scene.shape = shape;
        scene.quality.max_error = 1;  // the sphere exact: its outline from the shader's coverage
        scene.quality.max_edge_error = levels;
        scene.camera.elevation_deg = 20;
        if (point) {
            scene.lights[0].type = LightType::Point;
            scene.lights[0].position = {1.5f, 1.2f, 2.0f};
        }
        const EdgeChoice choice = choose_samples(scene, int(max_samples));
        if (!choice.meets_budget) continue;
        const Image actual = renderer.render_image(scene, size, size);
        Scene truth_scene = drawn_scene(scene, size, size, nullptr);
        const ReferenceImage truth = render_reference(truth_scene, size, size, ReferenceGeometry::Analytic);
        const Image expected = encode_truth_with_smooth_edges(truth_scene, truth, 4);
        const Comparison c = compare_images(actual, expected, classify_regions(size, size, truth.covered));
        std::cout << "[edges] " << to_string(shape) << " " << size << "px budget " << levels << (point ? " point" : "")
                  << ": " << choice.reason << "; outline mean " << c.silhouette.mean_delta << std::endl;
        EXPECT_LE(c.silhouette.mean_delta, levels) << choice.reason << " (" << to_string(shape) << ", " << size << "px)";
        ++checked;
        multisampled += choice.samples > 1;
    }
    EXPECT_GE(checked, 12);
    EXPECT_GE(multisampled, 6);
}

}  // namespace
}  // namespace phonglab

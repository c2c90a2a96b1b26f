// The CPU reference images: the analytic truth checked against closed forms, and the two
// geometries against each other where they must agree.
#include "renderer/reference/reference_renderer.hpp"

#include "core/scene/camera.hpp"
#include "core/imaging/image_compare.hpp"
#include "renderer/reference/phong_reference.hpp"

#include <glm/trigonometric.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace phonglab {
namespace {

TEST(ReferenceRenderer, CentrePixelOfTheSphereIsTheHeadOnShade) {
    const Scene scene;
    const int size = 65;  // odd: the centre pixel's ray is the view axis
    const ReferenceImage image = render_reference(scene, size, size, ReferenceGeometry::Analytic);
    const glm::dvec3 expected = shade<double>(scene.material, scene.lights[0], {0, 0, 1}, {0, 0, 2});
    const glm::dvec3 actual = image.linear[image.index(32, 32)];
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(actual[i], expected[i], 1e-12);
    EXPECT_EQ(image.covered[image.index(0, 0)], 0);
    EXPECT_EQ(image.linear[image.index(0, 0)], glm::dvec3(scene.background));
}

TEST(ReferenceRenderer, AnalyticSphereCoversItsProjectedDisc) {
    const Scene scene;
    const int size = 200;
    const ReferenceImage image = render_reference(scene, size, size, ReferenceGeometry::Analytic);
    std::size_t covered = 0;
    for (std::uint8_t c : image.covered) covered += c;
    // A sphere of radius 1 seen from distance 3 spans a cone of half-angle asin(1/3); its
    // outline on the screen is a disc (the sphere is centred on the view axis).
    const double half_angle = std::asin(1.0 / 3.0);
    const double radius_px =
        std::tan(half_angle) / std::tan(glm::radians(scene.camera.fov_y_deg / 2)) * size / 2;
    const double area = std::numbers::pi * radius_px * radius_px;
    EXPECT_NEAR(double(covered), area, 0.01 * area);
}

TEST(ReferenceRenderer, BothGeometriesAgreeExactlyOnFlatShapes) {
    // A cube and a plane are their own tessellation: the two references must agree to the last
    // level everywhere but on silhouettes, where ray/edge ties can fall either way.
    for (Shape shape : {Shape::Cube, Shape::Plane}) {
        Scene scene;
        scene.shape = shape;
        scene.tessellation = 1;
        scene.transform.rotation_deg = {25, 35, 0};
        const ReferenceImage triangles = render_reference(scene, 96, 96, ReferenceGeometry::SameTriangles);
        const ReferenceImage analytic = render_reference(scene, 96, 96, ReferenceGeometry::Analytic);
        const auto regions = classify_regions(96, 96, analytic.covered);
        const Comparison c = compare_images(encode_reference(triangles, scene.output),
                                            encode_reference(analytic, scene.output), regions);
        EXPECT_GT(c.interior.pixels, 1000u) << to_string(shape);
        EXPECT_LE(c.interior.max_delta, 1) << to_string(shape) << ": " << c.summary();
        EXPECT_EQ(c.background.max_delta, 0) << to_string(shape) << ": " << c.summary();
    }
}

TEST(ReferenceRenderer, FinerTessellationConvergesToTheAnalyticSphereAndTorus) {
    for (Shape shape : {Shape::Sphere, Shape::Torus}) {
        Scene scene;
        scene.shape = shape;
        scene.transform.rotation_deg = {-30, 20, 0};
        const ReferenceImage truth = render_reference(scene, 80, 80, ReferenceGeometry::Analytic);
        const auto regions = classify_regions(80, 80, truth.covered);
        const Image expected = encode_reference(truth, scene.output);
        double previous_mean = 1e9;
        for (int level : {1, 3, 5}) {
            scene.tessellation = level;
            const Comparison c = compare_images(
                encode_reference(render_reference(scene, 80, 80, ReferenceGeometry::SameTriangles),
                                 scene.output),
                expected, regions);
            EXPECT_LT(c.interior.mean_delta, previous_mean) << to_string(shape) << " level " << level;
            previous_mean = c.interior.mean_delta;
            if (level == 5) {
                EXPECT_LE(c.interior.max_delta, 3) << to_string(shape) << ": " << c.summary();
            }
        }
    }
}

// The teapot's truth is its patches: finer levels converge to it (L7 per fragment within 2
// levels at 128 px), the coarse one is far from it, and a pixel is shaded with the patch's own
// normal (not the grid's interpolated one).
TEST(ReferenceRenderer, TheTeapotsTruthIsItsPatchesWhichFinerLevelsApproach) {
    Scene scene;
    scene.shape = Shape::Teapot;
    scene.transform.rotation_deg = {20, -30, 0};
    const int size = 128;
    const ReferenceImage truth = render_reference(scene, size, size, ReferenceGeometry::Analytic);
    const auto regions = reference_regions(truth);
    const Image expected = encode_reference(truth, scene.output);
    int previous_max = 1 << 30;
    for (const int level : {3, 5, 7}) {
        scene.tessellation = level;
        const Comparison c = compare_images(
            encode_reference(render_reference(scene, size, size, ReferenceGeometry::SameTriangles), scene.output),
            expected, regions);
        SCOPED_TRACE("L" + std::to_string(level) + ": " + c.summary());
        EXPECT_GT(c.interior.pixels, 2000u);
        EXPECT_LT(c.interior.max_delta, previous_max);
        previous_max = c.interior.max_delta;
        if (level == 3) {
            EXPECT_GT(c.interior.max_delta, 20);
        }
        if (level == 7) {
            EXPECT_LE(c.interior.max_delta, 2);
        }
    }
}

// Inside the outline, where the torus's near tube hides its far side, both pixels either side
// of the edge count as silhouette pixels, as the outline's do: tessellation moves that edge.
// The sphere has no such edge.
TEST(ReferenceRenderer, ASurfaceThatHidesPartOfItselfHasInnerEdges) {
    const auto inner_edge_pixels = [](const Scene& scene) {
        const ReferenceImage truth = render_reference(scene, 96, 96, ReferenceGeometry::Analytic);
        const auto outline = classify_regions(96, 96, truth.covered);
        const auto regions = reference_regions(truth);
        int count = 0;
        for (std::size_t i = 0; i < regions.size(); ++i) {
            count += outline[i] == PixelRegion::Interior && regions[i] == PixelRegion::Silhouette;
        }
        return count;
    };
    Scene torus;
    torus.shape = Shape::Torus;
    torus.transform.rotation_deg = {-70, 0, 0};  // the ring seen nearly edge-on: the near tube
                                                 // crosses in front of the far side
    EXPECT_GT(inner_edge_pixels(torus), 30);
    EXPECT_EQ(inner_edge_pixels(Scene{}), 0);
}

TEST(ReferenceRenderer, NoPixelIsEverNonFinite) {
    Scene scene;
    scene.material.shininess = 0.0f;
    scene.lights[0].direction = {1, 0, 0};  // the horizon runs across the sphere
    scene.transform.scale = {1e-3, 1.0, 2.0};
    for (Shape shape : {Shape::Sphere, Shape::Cube, Shape::Plane, Shape::Torus}) {
        scene.shape = shape;
        for (ReferenceGeometry g : {ReferenceGeometry::SameTriangles, ReferenceGeometry::Analytic}) {
            const ReferenceImage image = render_reference(scene, 40, 40, g);
            for (const glm::dvec3& c : image.linear) {
                ASSERT_TRUE(std::isfinite(c.x) && std::isfinite(c.y) && std::isfinite(c.z));
            }
        }
    }
}

TEST(ImageCompare, RegionsAndStatistics) {
    // A 6x6 mask with a 2x2 covered block: the block and its ring are silhouette, so nothing is
    // interior; the far corners are background.
    std::vector<std::uint8_t> covered(36, 0);
    covered[2 * 6 + 2] = covered[2 * 6 + 3] = covered[3 * 6 + 2] = covered[3 * 6 + 3] = 1;
    const auto regions = classify_regions(6, 6, covered);
    EXPECT_EQ(regions[0], PixelRegion::Background);
    EXPECT_EQ(regions[1 * 6 + 1], PixelRegion::Silhouette);
    EXPECT_EQ(regions[2 * 6 + 2], PixelRegion::Silhouette);

    Image a(6, 6), b(6, 6);
    b.at(5, 5)[1] = 3;  // background pixel, one channel off by 3
    const Comparison c = compare_images(a, b, regions);
    EXPECT_EQ(c.background.max_delta, 3);
    EXPECT_EQ(c.background.worst_x, 5);
    EXPECT_EQ(c.background.worst_y, 5);
    EXPECT_NEAR(c.background.mean_delta, 3.0 / (3.0 * double(c.background.pixels)), 1e-12);
    EXPECT_EQ(c.silhouette.max_delta, 0);
    EXPECT_EQ(c.interior.pixels, 0u);
    EXPECT_EQ(difference_image(a, b).at(5, 5)[1], 96);
}

}  // namespace
}  // namespace phonglab

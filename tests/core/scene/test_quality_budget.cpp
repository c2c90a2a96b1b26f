// The accuracy budget's selector: its table of normal spreads is the meshes', and its choices
// follow the budget (the GPU against the truth is tests/renderer/gl/test_quality_budget_gpu.cpp).
#include "core/scene/quality_budget.hpp"

#include "core/geometry/mesh.hpp"
#include "core/geometry/mesh_teapot.hpp"
#include "core/scene/camera.hpp"
#include "tests/support/spot_lights.hpp"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <utility>

namespace phonglab {
namespace {

// The widest angle between two corner normals of a triangle, over the mesh.
double measured_spread(const Mesh& mesh) {
    double widest = 0;
    for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        for (int a = 0; a < 3; ++a) {
            for (int b = a + 1; b < 3; ++b) {
                const glm::dvec3 na(mesh.vertices[mesh.indices[t + a]].normal);
                const glm::dvec3 nb(mesh.vertices[mesh.indices[t + b]].normal);
                widest = std::max(widest, std::acos(std::clamp(glm::dot(glm::normalize(na), glm::normalize(nb)), -1.0, 1.0)));
            }
        }
    }
    return widest;
}

TEST(QualityBudget, TheNormalSpreadTableIsTheMeshes) {
    for (const Shape shape : {Shape::Sphere, Shape::Torus, Shape::Teapot, Shape::Cube, Shape::Plane}) {
        for (int level = 0; level <= 5; ++level) {
            SCOPED_TRACE(std::string(to_string(shape)) + " L" + std::to_string(level));
            EXPECT_NEAR(normal_spread(shape, level), measured_spread(make_mesh(shape, level)), 1e-5);
        }
    }
}

// How far inside the sphere's or the torus's surface its triangles lie, at most, sampled at 28
// barycentric points a triangle.
double measured_gap(Shape shape, int level) {
    const Mesh mesh = make_mesh(shape, level);
    double worst = 0;
    constexpr int n = 6;
    for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        const glm::dvec3 a(mesh.vertices[mesh.indices[t]].position);
        const glm::dvec3 b(mesh.vertices[mesh.indices[t + 1]].position);
        const glm::dvec3 c(mesh.vertices[mesh.indices[t + 2]].position);
        for (int i = 0; i <= n; ++i) {
            for (int j = 0; i + j <= n; ++j) {
                const glm::dvec3 p = a + (b - a) * (double(i) / n) + (c - a) * (double(j) / n);
                double inside = 1.0 - glm::length(p);
                if (shape == Shape::Torus) {
                    const double from_ring = std::hypot(std::hypot(p.x, p.y) - kTorusRingRadius, p.z);
                    inside = kTorusTubeRadius - from_ring;
                }
                worst = std::max(worst, inside);
            }
        }
    }
    return worst;
}

// The sagitta's unit is the sphere's 1 - cos(t/2), 3/4 of its triangles' gap; the torus's
// sagitta is its own gap in that unit, and not much more.
TEST(QualityBudget, TheSagittaIsTheTrianglesGapInTheSpheresUnit) {
    for (int level = 1; level <= 4; ++level) {
        SCOPED_TRACE("L" + std::to_string(level));
        const double unit = level_sagitta(Shape::Sphere, level) / measured_gap(Shape::Sphere, level);
        EXPECT_NEAR(unit, 0.75, 0.01);
        EXPECT_NEAR(level_sagitta(Shape::Sphere, level), 1.0 - std::cos(normal_spread(Shape::Sphere, level) / 2.0), 1e-12);
        const double torus = measured_gap(Shape::Torus, level) * unit;
        EXPECT_GE(level_sagitta(Shape::Torus, level), torus);
        EXPECT_LE(level_sagitta(Shape::Torus, level), 1.05 * torus);
    }
    EXPECT_EQ(level_sagitta(Shape::Teapot, 5), teapot_level_geometry(5).sagitta);
    EXPECT_EQ(level_sagitta(Shape::Cube, 5), 0.0);
}

// The teapot's triangles against its patches, sampled at 15 barycentric points a triangle.
TeapotLevelGeometry measured_teapot(int level) {
    const Mesh mesh = make_mesh(Shape::Teapot, level);
    const auto row = std::uint32_t(teapot_segments(std::max(level - 2, 0)) + 1);
    TeapotLevelGeometry worst;
    constexpr int n = 4;
    for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        const Vertex& a = mesh.vertices[mesh.indices[t]];
        const Vertex& b = mesh.vertices[mesh.indices[t + 1]];
        const Vertex& c = mesh.vertices[mesh.indices[t + 2]];
        const int patch = int(mesh.indices[t] / (row * row));
        for (int i = 0; i <= n; ++i) {
            for (int j = 0; i + j <= n; ++j) {
                const double wa = double(i) / n, wb = double(j) / n, wc = 1.0 - wa - wb;
                const glm::dvec2 uv = wa * glm::dvec2(a.uv) + wb * glm::dvec2(b.uv) + wc * glm::dvec2(c.uv);
                const glm::dvec3 normal = glm::normalize(wa * glm::dvec3(a.normal) + wb * glm::dvec3(b.normal) + wc * glm::dvec3(c.normal));
                const glm::dvec3 point = wa * glm::dvec3(a.position) + wb * glm::dvec3(b.position) + wc * glm::dvec3(c.position);
                worst.normal_error = std::max(
                    worst.normal_error, std::acos(std::clamp(glm::dot(normal, teapot_normal(patch, uv.x, uv.y)), -1.0, 1.0)));
                worst.sagitta = std::max(worst.sagitta, glm::length(point - teapot_point(patch, uv.x, uv.y)));
            }
        }
    }
    return worst;
}

// The selector's teapot table bounds what its triangles do, and not by much: the per-fragment
// error it predicts follows from it directly.
TEST(QualityBudget, TheTeapotTableIsItsTrianglesAgainstItsPatches) {
    for (int level = 3; level <= 6; ++level) {
        SCOPED_TRACE("L" + std::to_string(level));
        const TeapotLevelGeometry table = teapot_level_geometry(level), measured = measured_teapot(level);
        EXPECT_GE(table.normal_error, measured.normal_error);
        EXPECT_LE(table.normal_error, 1.25 * measured.normal_error);
        EXPECT_GE(table.sagitta, measured.sagitta);
        EXPECT_LE(table.sagitta, 1.25 * measured.sagitta);
    }
    // Finer is better, about 3.5 times a level at the top (the lip's curvature resolved).
    for (int level = 3; level < 7; ++level) {
        EXPECT_LT(teapot_level_geometry(level + 1).normal_error, teapot_level_geometry(level).normal_error);
        EXPECT_LT(teapot_level_geometry(level + 1).sagitta, teapot_level_geometry(level).sagitta);
    }
}

Scene budget(double levels, Shape shape = Shape::Sphere, float shininess = 32.0f) {
    Scene scene;
    scene.shape = shape;
    scene.material.shininess = shininess;
    scene.quality.max_error = levels;
    return scene;
}

TEST(QualityBudget, ATighterBudgetNeverCostsLessAndEveryChoiceMeetsItsModel) {
    for (const Shape shape : {Shape::Sphere, Shape::Torus, Shape::Teapot}) {
        for (const float sh : {1.0f, 8.0f, 32.0f, 256.0f, 2000.0f}) {
            double previous_cost = 0;
            for (const double levels : {8.0, 4.0, 2.0, 1.0}) {
                SCOPED_TRACE(std::string(to_string(shape)) + " sh " + std::to_string(sh) + " budget " + std::to_string(levels));
                const QualityChoice c = choose_quality(budget(levels, shape, sh), 256, 256, nullptr);
                if (c.meets_budget) {
                    EXPECT_LE(c.predicted_error, levels - 0.5);
                }
                if (c.meets_budget && previous_cost > 0) {
                    EXPECT_GE(c.predicted_cost, previous_cost);
                }
                previous_cost = c.predicted_cost;
                EXPECT_FALSE(c.reason.empty());
            }
        }
    }
}

TEST(QualityBudget, TheSphereAndTheTorusAreExactAndFlatShapesAtLevelZero) {
    const QualityChoice sphere = choose_quality(budget(1), 512, 512, nullptr);
    EXPECT_TRUE(sphere.exact_sphere) << sphere.reason;
    EXPECT_NE(sphere.reason.find("exact sphere"), std::string::npos) << sphere.reason;

    // The torus exact on L4's triangles (L3's outline, 0.77 px at 512 px, is more than it may be).
    const QualityChoice torus = choose_quality(budget(1, Shape::Torus), 512, 512, nullptr);
    EXPECT_FALSE(torus.exact_sphere);
    EXPECT_TRUE(torus.exact_torus) << torus.reason;
    EXPECT_EQ(torus.frequency, ShadingFrequency::Fragment);
    EXPECT_EQ(torus.tessellation, 4) << torus.reason;
    EXPECT_NE(torus.reason.find("L4 exact torus"), std::string::npos) << torus.reason;
    // A loose budget and a dull material: interpolated normals, coarser or cheaper.
    const QualityChoice loose = choose_quality(budget(8, Shape::Torus, 4.0f), 512, 512, nullptr);
    EXPECT_LT(loose.predicted_cost, torus.predicted_cost) << loose.reason;
    EXPECT_FALSE(loose.exact_torus) << loose.reason;

    for (const Shape flat : {Shape::Cube, Shape::Plane}) {
        // A point light: per fragment at level 0, exact, or per vertex where its model says so.
        Scene lit = budget(1, flat);
        lit.lights[0].type = LightType::Point;
        const QualityChoice c = choose_quality(lit, 256, 256, nullptr);
        EXPECT_LE(c.predicted_error, 0.9) << c.reason;  // (a bound: budget 1 allows up to 0.9)
        if (c.frequency == ShadingFrequency::Fragment) {
            EXPECT_EQ(c.tessellation, 0);
            EXPECT_EQ(c.predicted_error, 0.0);
        } else {
            EXPECT_EQ(c.frequency, ShadingFrequency::Vertex) << c.reason;
        }
    }
    // An OBJ whose normals were not measured: per fragment, its exact choice.
    const CustomMesh unmeasured{"unmeasured", make_mesh(Shape::Sphere, 3), std::nullopt};
    const QualityChoice obj = choose_quality(budget(1), 256, 256, &unmeasured);
    EXPECT_EQ(obj.frequency, ShadingFrequency::Fragment);
    EXPECT_FALSE(obj.exact_sphere) << "an OBJ is not the sphere";
}

// bench --budget's point light and two spots: the spots, 3.24 from the centre and aimed at it,
// hold the whole model in their 20 degree inner cones (18 degrees), so their edges cross no face
// and no triangle.
Scene spots_scene(Shape shape, float shininess, double levels, float inner_deg) {
    Scene scene = budget(levels, shape, shininess);
    scene.lights = testing::point_and_two_spots(0.6f, inner_deg);
    return scene;
}

// A spot whose inner cone holds a flat face (its four corners: the cone is convex) adds no cone
// term; one whose edge may cross it does.
TEST(QualityBudget, ASpotsEdgeCountsOnlyWhereItMayCrossTheSurface) {
    // The cube at 1024 px, sh 2000 (no highlight on the faces the eye sees): per vertex, where
    // the bounding-sphere test alone kept it per fragment (measured within 1 level at L0-L1).
    const QualityChoice held = choose_quality(spots_scene(Shape::Cube, 2000.0f, 2, 20.0f), 1024, 1024, nullptr);
    EXPECT_EQ(held.frequency, ShadingFrequency::Vertex) << held.reason;
    EXPECT_LE(held.predicted_error, 1.9) << held.reason;
    // A 10 degree inner cone: its edge crosses the front face, and per vertex is dearer there.
    const QualityChoice crossed = choose_quality(spots_scene(Shape::Cube, 2000.0f, 2, 10.0f), 1024, 1024, nullptr);
    EXPECT_TRUE(crossed.frequency == ShadingFrequency::Fragment || crossed.tessellation > held.tessellation) << crossed.reason;
    EXPECT_GT(crossed.predicted_cost, held.predicted_cost) << crossed.reason;
}

// Where a flat face's bounds are short, its per-vertex error is measured on samples. The sweep's
// cube under the point light and two spots at 1024 px, sh 32, per vertex L0-L4 measured 8, 6, 4,
// 2 and 1 levels (bench --budget --only cube --json); the bounds alone said 29.5, 22.5, 20.7, 14
// and 3.5, and chose L5 at budget 8 where L0 measured within.
TEST(QualityBudget, FlatFacesAreMeasuredWhereTheirBoundsAreShort) {
    const QualityChoice loose = choose_quality(spots_scene(Shape::Cube, 32.0f, 8, 20.0f), 1024, 1024, nullptr);
    EXPECT_EQ(loose.frequency, ShadingFrequency::Vertex) << loose.reason;
    EXPECT_LE(loose.tessellation, 1) << loose.reason;
    EXPECT_GE(loose.predicted_error, 6.0) << loose.reason;  // L1 measured 6: a bound no less
    EXPECT_LE(loose.predicted_error, 7.9) << loose.reason;
    const QualityChoice tight = choose_quality(spots_scene(Shape::Cube, 32.0f, 2, 20.0f), 1024, 1024, nullptr);
    EXPECT_EQ(tight.frequency, ShadingFrequency::Vertex) << tight.reason;
    EXPECT_EQ(tight.tessellation, 4) << tight.reason;  // L3 measured 2: its bound is over 1.9
    EXPECT_GE(tight.predicted_error, 1.0) << tight.reason;
    // With a texture the texels are not known here: the bounds alone, finer.
    Scene textured = spots_scene(Shape::Cube, 32.0f, 8, 20.0f);
    textured.material.diffuse_texture = "checker.png";
    const QualityChoice bound = choose_quality(textured, 1024, 1024, nullptr);
    EXPECT_TRUE(bound.frequency == ShadingFrequency::Fragment || bound.tessellation > loose.tessellation) << bound.reason;
}

// A clamped channel that is 1 or more everywhere on a face is white there, and exact per vertex:
// eight default lights saturate every channel of the cube's faces. Reinhard's tone map has no
// such ceiling.
TEST(QualityBudget, AChannelThatIsWhiteOnEveryFaceIsExact) {
    Scene bright = budget(0.5, Shape::Cube);
    bright.lights = std::vector<Light>(8, bright.lights[0]);
    const QualityChoice white = choose_quality(bright, 1024, 1024, nullptr);
    EXPECT_EQ(white.frequency, ShadingFrequency::Vertex) << white.reason;
    EXPECT_EQ(white.tessellation, 0) << white.reason;
    EXPECT_EQ(white.predicted_error, 0.0) << white.reason;
    bright.output.tone_map = ToneMap::Reinhard;
    EXPECT_EQ(choose_quality(bright, 1024, 1024, nullptr).frequency, ShadingFrequency::Fragment);
}

// The outline's band: rays near the outline meet the triangles away from where they meet the
// surface, by more the larger the picture. The sphere at 1024 px under the point light and two
// spots, sh 4, per fragment L4 measured 7 and 6 levels (over budget 4, where it was chosen until
// the band was modelled) and L5 2; per vertex L5 3 (chosen at budget 8 now, from the lights' turn).
TEST(QualityBudget, TheOutlinesBandKeepsLargePicturesFiner) {
    const QualityChoice four = choose_quality(spots_scene(Shape::Sphere, 4.0f, 4, 20.0f), 1024, 1024, nullptr);
    EXPECT_FALSE(four.frequency == ShadingFrequency::Fragment && four.tessellation == 4 && !four.exact_sphere) << four.reason;
    EXPECT_TRUE(four.exact_sphere || four.tessellation >= 5) << four.reason;
    const QualityChoice eight = choose_quality(spots_scene(Shape::Sphere, 4.0f, 8, 20.0f), 1024, 1024, nullptr);
    EXPECT_EQ(eight.frequency, ShadingFrequency::Vertex) << eight.reason;
    EXPECT_EQ(eight.tessellation, 5) << eight.reason;
    EXPECT_GE(eight.predicted_error, 3.0) << eight.reason;
}

// Flat faces under directional lights: per vertex where the highlight is off every face (only
// it varies across one), finer per vertex or per fragment where it is on one.
TEST(QualityBudget, FlatFacesArePerVertexWhereNoHighlightFallsOnThem) {
    // The default light and camera: the front face's highlight would lie off the cube.
    const QualityChoice dull = choose_quality(budget(1, Shape::Cube, 256.0f), 1024, 1024, nullptr);
    EXPECT_EQ(dull.frequency, ShadingFrequency::Vertex) << dull.reason;
    EXPECT_EQ(dull.tessellation, 0) << dull.reason;
    EXPECT_LE(dull.predicted_error, 0.9) << dull.reason;
    // A light behind the eye, straight at the front face: its highlight peaks on it.
    Scene on_face = budget(1, Shape::Cube, 256.0f);
    on_face.camera.azimuth_deg = 0;
    on_face.camera.elevation_deg = 0;
    on_face.lights[0].direction = {0.0f, 0.0f, 1.0f};
    const QualityChoice sharp = choose_quality(on_face, 1024, 1024, nullptr);
    EXPECT_TRUE(sharp.frequency == ShadingFrequency::Fragment || sharp.tessellation >= 3) << sharp.reason;
    // A soft highlight on the face and a loose budget: per vertex, finer (the curvature bound).
    Scene soft = on_face;
    soft.material.shininess = 4.0f;
    soft.quality.max_error = 8;
    const QualityChoice c = choose_quality(soft, 1024, 1024, nullptr);
    EXPECT_EQ(c.frequency, ShadingFrequency::Vertex) << c.reason;
    EXPECT_GE(c.tessellation, 1) << c.reason;
    EXPECT_LE(c.predicted_error, 7.9) << c.reason;
    // Shininess below 2 has a step (0) or a kink (1) where r.v crosses 0. Where that is off the
    // face (the light from the eye), sh 0's highlight is 1 on all of it, and per vertex at level
    // 0 is exact; where it crosses the face (a grazing light), the model has no bound and per
    // fragment is chosen.
    for (const float low : {0.0f, 1.0f}) {
        Scene step = on_face;
        step.material.shininess = low;
        if (low == 0.0f) {
            const QualityChoice off = choose_quality(step, 1024, 1024, nullptr);
            EXPECT_EQ(off.frequency, ShadingFrequency::Vertex) << off.reason;
            EXPECT_EQ(off.tessellation, 0) << off.reason;
        }
        step.lights[0].direction = {1.0f, 0.0f, 0.05f};
        const QualityChoice crossing = choose_quality(step, 1024, 1024, nullptr);
        EXPECT_EQ(crossing.frequency, ShadingFrequency::Fragment) << low << ": " << crossing.reason;
    }
    // Where the model has no bound: Blinn (wider than Phong's highlight).
    Scene blinn = budget(1, Shape::Cube, 256.0f);
    blinn.quality.specular = SpecularModel::Blinn;
    EXPECT_EQ(choose_quality(blinn, 1024, 1024, nullptr).frequency, ShadingFrequency::Fragment);
    // From inside, the faces' inner sides are what is drawn: a point light by the eye, falling
    // off with distance, varies over the far face, so level 0 per vertex does not do.
    Scene inside = on_face;
    inside.transform.scale = glm::dvec3(10.0);
    inside.lights[0].type = LightType::Point;
    inside.lights[0].position = {0.0f, 0.0f, 3.0f};
    inside.lights[0].attenuation = {1.0f, 0.5f, 0.2f};
    const QualityChoice from_inside = choose_quality(inside, 1024, 1024, nullptr);
    EXPECT_FALSE(from_inside.frequency == ShadingFrequency::Vertex && from_inside.tessellation == 0) << from_inside.reason;
    // The specular term off: nothing varies on a face, per vertex at level 0 whatever the light.
    on_face.terms.specular = false;
    const QualityChoice matte = choose_quality(on_face, 1024, 1024, nullptr);
    EXPECT_EQ(matte.frequency, ShadingFrequency::Vertex) << matte.reason;
    EXPECT_EQ(matte.tessellation, 0);
    EXPECT_EQ(matte.predicted_error, 0.0);
}

// The teapot is drawn exactly (on its patches) from the level whose outline holds, finer as the
// picture grows; a loose budget on a small, dull picture may take interpolated normals instead,
// and the drawn scene carries the choice.
TEST(QualityBudget, ALevelIsChosenOnlyWhereItsOutlineHolds) {
    // Within 0.7 px of the true outline with interpolated normals, 0.39 px (levels 2 and 3) or
    // 0.46 px with the exact torus (bench/probes/levels_probe): the torus at 2048 px may be L5
    // (0.19 px) but not L4 (0.77 px), the sphere at 1024 px never L3 (1.48 px), whatever the
    // budget.
    for (const Shape shape : {Shape::Sphere, Shape::Torus}) {
        for (const int size : {64, 256, 1024, 2048}) {
            for (const float sh : {4.0f, 32.0f, 2000.0f}) {
                for (const double levels : {1.0, 2.0, 4.0, 8.0, 16.0}) {
                    const QualityChoice c = choose_quality(budget(levels, shape, sh), size, size, nullptr);
                    if (c.exact_sphere) continue;
                    EXPECT_LE(c.outline_px, !c.exact_torus ? 0.7 : c.tessellation <= 3 ? 0.39 : 0.46) << c.reason;
                }
            }
        }
    }
    const QualityChoice torus = choose_quality(budget(2, Shape::Torus, 32.0f), 2048, 2048, nullptr);
    EXPECT_GE(torus.tessellation, 5) << torus.reason;  // (L6 per fragment, or L5 exact: 0.19 px)
    EXPECT_GT(projected_radius_px(budget(2, Shape::Torus), 2048, 2048) * level_sagitta(Shape::Torus, 4), 0.7);
    const QualityChoice sphere = choose_quality(budget(16, Shape::Sphere, 4.0f), 1024, 1024, nullptr);
    EXPECT_GE(sphere.tessellation, 4) << sphere.reason;
}

TEST(QualityBudget, TheTeapotIsExactOnTheLevelItsOutlineNeeds) {
    // The level whose outline stays within what was measured to hold (1 px at level 3, 1.5 px
    // from level 4; bench/probes/levels_probe): a level finer each fourfold size.
    const std::pair<int, int> expected[] = {{64, 3}, {256, 4}, {1024, 5}, {2048, 6}};
    for (const auto& [size, level] : expected) {
        SCOPED_TRACE(size);
        const Scene scene = budget(1, Shape::Teapot, 2000.0f);
        const QualityChoice c = choose_quality(scene, size, size, nullptr);
        EXPECT_TRUE(c.meets_budget) << c.reason;
        EXPECT_TRUE(c.exact_teapot) << c.reason;
        EXPECT_FALSE(c.exact_sphere);
        EXPECT_EQ(c.frequency, ShadingFrequency::Fragment);
        EXPECT_EQ(c.predicted_error, 0.0);
        EXPECT_EQ(c.tessellation, level) << c.reason;
        EXPECT_NE(c.reason.find("exact teapot"), std::string::npos) << c.reason;
        EXPECT_NE(c.reason.find("outline within"), std::string::npos) << c.reason;
        EXPECT_GT(c.outline_px, 0.4);  // (more than the interpolated normals' levels may leave)
        EXPECT_LE(c.outline_px, level == 3 ? 1.0 : 1.5);
        const Scene drawn = drawn_scene(scene, size, size, nullptr);
        EXPECT_TRUE(drawn.quality.exact_teapot);
        EXPECT_EQ(drawn.tessellation, c.tessellation);
    }
    // The sphere, the torus and an OBJ are never the exact teapot, nor the teapot the exact torus.
    for (const Shape shape : {Shape::Sphere, Shape::Torus}) {
        EXPECT_FALSE(choose_quality(budget(1, shape, 2000.0f), 1024, 1024, nullptr).exact_teapot);
    }
    EXPECT_FALSE(choose_quality(budget(1, Shape::Teapot, 2000.0f), 1024, 1024, nullptr).exact_torus);
}

// The torus exact on the coarsest level whose outline holds: L2 at 64 px (0.38 px), L3 at 256 px
// (0.38 px), L4 at 1024 px (0.39 px), L5 at 2048 px (0.19 px: L4's 0.77 px is too far), a mirror-like
// one and a squashed one included, where interpolated normals would need level 7 or meet nothing.
TEST(QualityBudget, TheTorusIsExactOnTheLevelItsOutlineNeeds) {
    const std::pair<int, int> expected[] = {{64, 2}, {256, 3}, {1024, 4}, {2048, 5}};
    for (const auto& [size, level] : expected) {
        for (const float sh : {256.0f, 100000.0f}) {
            SCOPED_TRACE(std::to_string(size) + " px sh " + std::to_string(sh));
            const Scene scene = budget(1, Shape::Torus, sh);
            const QualityChoice c = choose_quality(scene, size, size, nullptr);
            EXPECT_TRUE(c.meets_budget) << c.reason;
            EXPECT_TRUE(c.exact_torus) << c.reason;
            EXPECT_FALSE(c.exact_sphere || c.exact_teapot);
            EXPECT_EQ(c.frequency, ShadingFrequency::Fragment);
            EXPECT_EQ(c.predicted_error, 0.0);
            EXPECT_EQ(c.tessellation, level) << c.reason;
            EXPECT_NE(c.reason.find("outline within"), std::string::npos) << c.reason;
            const Scene drawn = drawn_scene(scene, size, size, nullptr);
            EXPECT_TRUE(drawn.quality.exact_torus);
            EXPECT_EQ(drawn.tessellation, c.tessellation);
        }
    }
    // Squashed to a quarter's height, the outline's sagitta grows: a finer level.
    Scene squashed = budget(1, Shape::Torus, 2000.0f);
    squashed.transform.scale = {1.0, 0.25, 1.0};
    const QualityChoice s = choose_quality(squashed, 256, 256, nullptr);
    EXPECT_TRUE(s.exact_torus) << s.reason;
    EXPECT_GT(s.tessellation, 3) << s.reason;
}

TEST(QualityBudget, WhatNoChoiceMeetsIsTheMostAccurateAndSaysSo) {
    // A budget below what rounding allows (the editor and the command line take 0.5 and up):
    // nothing is predicted within -0.25 levels, so the most accurate, the cheapest of those
    // predicted exact, and it says so.
    const QualityChoice c = choose_quality(budget(0.25, Shape::Torus, 20000.0f), 256, 256, nullptr);
    EXPECT_FALSE(c.meets_budget);
    EXPECT_TRUE(c.exact_torus) << c.reason;
    EXPECT_EQ(c.predicted_error, 0.0);
    EXPECT_EQ(c.frequency, ShadingFrequency::Fragment);
    EXPECT_NE(c.reason.find("the most accurate there is"), std::string::npos) << c.reason;
}

// Each light past the first makes a lit pixel dearer (22%) and a shaded vertex a little (3%):
// the exact cube per fragment at 1024x1024 under eight lights costs about 2.5 times its cost
// under one, a dense OBJ drawn per vertex about the same.
TEST(QualityBudget, EachLightMakesALitPixelDearerThanAShadedVertex) {
    Scene one = budget(0.5, Shape::Cube);
    Scene eight = one;
    eight.lights = std::vector<Light>(8, one.lights[0]);
    // (An eighth of the light each: eight full ones saturate every channel, which is then white
    // and exact per vertex.)
    for (Light& l : eight.lights) l.diffuse = l.specular = l.ambient = one.lights[0].diffuse / 8.0f;
    const QualityChoice a = choose_quality(one, 1024, 1024, nullptr), b = choose_quality(eight, 1024, 1024, nullptr);
    ASSERT_EQ(a.frequency, ShadingFrequency::Fragment) << a.reason;
    ASSERT_EQ(b.frequency, ShadingFrequency::Fragment) << b.reason;
    EXPECT_GT(b.predicted_cost / a.predicted_cost, 2.0);

    const CustomMesh dense = make_custom_mesh("dense", make_mesh(Shape::Sphere, 6));
    Scene dull = budget(8, Shape::Sphere, 2.0f);
    Scene dull_eight = dull;
    dull_eight.lights = std::vector<Light>(8, dull.lights[0]);
    for (Light& l : dull_eight.lights) l.diffuse = l.specular = l.ambient = dull.lights[0].diffuse / 8.0f;
    const QualityChoice c = choose_quality(dull, 256, 256, &dense), d = choose_quality(dull_eight, 256, 256, &dense);
    ASSERT_EQ(c.frequency, ShadingFrequency::Vertex) << c.reason;
    ASSERT_EQ(d.frequency, ShadingFrequency::Vertex) << d.reason;
    EXPECT_LT(d.predicted_cost / c.predicted_cost, 1.25);
}

TEST(QualityBudget, NonUniformScaleAndSrgbAskForMore) {
    Scene scene = budget(4, Shape::Torus, 64.0f);
    const QualityChoice plain = choose_quality(scene, 256, 256, nullptr);
    scene.transform.scale = {1.0, 0.25, 1.0};
    const QualityChoice squashed = choose_quality(scene, 256, 256, nullptr);
    EXPECT_GT(squashed.predicted_cost, plain.predicted_cost);
    scene.transform.scale = {1.0, 1.0, 1.0};
    scene.output.encoding = Encoding::Srgb;
    EXPECT_GE(choose_quality(scene, 256, 256, nullptr).predicted_cost, plain.predicted_cost);
}

TEST(QualityBudget, TheDrawnSceneHoldsTheChoiceAndNoBudget) {
    const Scene scene = budget(1, Shape::Torus);
    const Scene drawn = drawn_scene(scene, 128, 128, nullptr);
    const QualityChoice c = choose_quality(scene, 128, 128, nullptr);
    EXPECT_EQ(drawn.quality.max_error, 0.0);
    EXPECT_FALSE(drawn.quality.auto_tessellation);
    EXPECT_EQ(drawn.tessellation, c.tessellation);
    EXPECT_EQ(drawn.quality.frequency, c.frequency);
    EXPECT_EQ(drawn.quality.exact_torus, c.exact_torus);
    EXPECT_TRUE(drawn.quality.exact_torus) << c.reason;
    Scene manual;
    manual.tessellation = 2;
    EXPECT_EQ(drawn_scene(manual, 128, 128, nullptr), manual) << "no budget: as it is";
}

// The silhouette budget: the outline's contrast against the background decides the samples.
TEST(QualityBudget, EdgesGetTheFewestSamplesTheirContrastAllows) {
    Scene scene;
    scene.quality.max_edge_error = 4;
    const EdgeChoice lit = choose_samples(scene, 8);
    EXPECT_GT(lit.contrast, 20.0) << lit.reason;
    EXPECT_EQ(lit.predicted_error, edge_factor(lit.samples) * lit.contrast);
    EXPECT_NE(lit.reason.find("contrast"), std::string::npos) << lit.reason;
    // A looser budget never takes more samples; a tighter one never fewer.
    int previous = 8;
    for (const double levels : {0.5, 1.0, 2.0, 4.0, 8.0, 16.0, 32.0}) {
        scene.quality.max_edge_error = levels;
        const EdgeChoice c = choose_samples(scene, 8);
        EXPECT_LE(c.samples, previous) << levels;
        if (c.meets_budget) {
            EXPECT_LE(c.predicted_error, levels);
        }
        previous = c.samples;
    }
    // An outline the colour of the background needs no samples at all.
    Scene dark = scene;
    dark.quality.max_edge_error = 1;
    dark.material = Material{};
    dark.material.ambient = dark.material.diffuse = dark.material.specular = dark.material.emissive = glm::vec3(0.0f);
    dark.background = glm::vec3(0.0f);
    EXPECT_EQ(choose_samples(dark, 8).samples, 1);
    EXPECT_EQ(choose_samples(dark, 8).contrast, 0.0);
    // Brighter: more. What nothing meets is the most samples the driver has, and says so.
    Scene bright = scene;
    bright.quality.max_edge_error = 0.5;
    bright.material.emissive = glm::vec3(1.0f);
    const EdgeChoice none = choose_samples(bright, 4);
    EXPECT_FALSE(none.meets_budget);
    EXPECT_EQ(none.samples, 4) << "never more than the driver gives";
    EXPECT_NE(none.reason.find("the most samples there are"), std::string::npos) << none.reason;
    // The flat shapes: their visible faces' colours.
    Scene cube = scene;
    cube.shape = Shape::Cube;
    EXPECT_GT(outline_contrast(cube), 0.0);
}

TEST(QualityBudget, TheDrawnSceneHoldsTheSamplesAndNoEdgeBudget) {
    Scene scene;
    scene.quality.msaa = 1;
    scene.quality.max_edge_error = 4;
    const Scene drawn = drawn_scene(scene, 128, 128, nullptr, 4);
    EXPECT_EQ(drawn.quality.msaa, choose_samples(scene, 4).samples);
    EXPECT_GT(drawn.quality.msaa, 1) << choose_samples(scene, 4).reason;
    EXPECT_EQ(drawn.quality.max_edge_error, 0.0);
    EXPECT_EQ(drawn.quality.max_error, 0.0) << "the interior stays manual";
    EXPECT_EQ(drawn.tessellation, scene.tessellation);
}

}  // namespace
}  // namespace phonglab

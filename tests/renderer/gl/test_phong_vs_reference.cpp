// The GPU image against the CPU reference image of the same scene, per pixel.
//
// Tolerances (8-bit levels, per channel), against the same-triangles reference:
//   interior pixels   max |delta| <= 2  (float shading arithmetic on llvmpipe, Mesa 22.3)
//   background        max |delta| == 0  (the clear colour goes through the same mapping)
//   silhouette pixels (within 1 px of the edge of the reference's coverage) are reported, not
//   asserted: whether a pixel centre on an edge is covered depends on float rasterisation.
// The difference to the analytic ground truth (tessellation included) is reported, not asserted.
// On failure the actual, expected and diff PNGs go to build/test-output/.
#include "tests/support/gl_test_support.hpp"
#include "tests/support/spot_lights.hpp"

#include "renderer/gl/phong_renderer.hpp"
#include "core/imaging/image_compare.hpp"
#include "core/geometry/mesh.hpp"
#include "core/geometry/mesh_obj.hpp"
#include "core/geometry/mesh_pick.hpp"
#include "renderer/gl/renderer_seams.hpp"
#include "presets/obj_materials.hpp"
#include "renderer/reference/reference_renderer.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <map>
#include <set>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace phonglab {
namespace {

constexpr int kSize = 128;
constexpr int kMaxInteriorDelta = 2;

struct Case {
    const char* name;
    std::function<void(Scene&)> setup;
};
// Keeps gtest from printing the case as raw bytes in test names and logs.
void PrintTo(const Case& c, std::ostream* out) { *out << c.name; }

void print_case(const char* name, const Comparison& triangles, const Comparison& analytic) {
    std::ostringstream line;
    line << std::fixed << std::setprecision(4) << "[phong-vs-reference] " << std::left
         << std::setw(22) << name << " same-triangles interior max " << triangles.interior.max_delta
         << " mean " << triangles.interior.mean_delta << " | silhouette max "
         << triangles.silhouette.max_delta << " mean " << triangles.silhouette.mean_delta
         << " | analytic interior max " << analytic.interior.max_delta << " mean "
         << analytic.interior.mean_delta << " silhouette max " << analytic.silhouette.max_delta;
    std::cout << line.str() << std::endl;
    ::testing::Test::RecordProperty("same_triangles", triangles.summary());
    ::testing::Test::RecordProperty("analytic", analytic.summary());
}

class PhongVsReference : public ::testing::TestWithParam<Case> {};

TEST_P(PhongVsReference, MatchesTheSameTrianglesReference) {
    testing::gl_context();
    Scene scene;
    GetParam().setup(scene);

    gl::PhongRenderer renderer;
    const Image actual = renderer.render_image(scene, kSize, kSize);

    const ReferenceImage triangles =
        render_reference(scene, kSize, kSize, ReferenceGeometry::SameTriangles);
    const Image expected = encode_reference(triangles, scene.output);
    const Comparison c = compare_images(actual, expected, classify_regions(kSize, kSize, triangles.covered));

    const ReferenceImage truth = render_reference(scene, kSize, kSize, ReferenceGeometry::Analytic);
    const Comparison a = compare_images(actual, encode_reference(truth, scene.output),
                                        classify_regions(kSize, kSize, truth.covered));
    print_case(GetParam().name, c, a);

    EXPECT_GT(c.interior.pixels, 500u) << "the shape should fill part of the picture";
    const bool ok = c.interior.max_delta <= kMaxInteriorDelta && c.background.max_delta == 0;
    EXPECT_LE(c.interior.max_delta, kMaxInteriorDelta) << c.summary();
    EXPECT_EQ(c.background.max_delta, 0) << c.summary();
    if (!ok) {
        ADD_FAILURE() << "images written to "
                      << testing::write_failure_images(std::string("phong-") + GetParam().name,
                                                       actual, expected);
    }
}

const Case kCases[] = {
    {"shininess_1", [](Scene& s) { s.material.shininess = 1; }},
    {"shininess_8", [](Scene& s) { s.material.shininess = 8; }},
    {"shininess_32", [](Scene& s) { s.material.shininess = 32; }},
    {"shininess_128", [](Scene& s) { s.material.shininess = 128; }},
    {"shininess_1024", [](Scene& s) {
         s.material.shininess = 1024;
         s.lights[0].direction = {0.2f, 0.3f, 1.0f};  // put the tiny highlight well inside the disc
     }},
    {"light_from_side", [](Scene& s) { s.lights[0].direction = {1, 0, 0}; }},
    {"light_from_behind", [](Scene& s) { s.lights[0].direction = {0.3f, 0.2f, -1}; }},
    {"light_head_on", [](Scene& s) { s.lights[0].direction = {0, 0, 1}; }},
    {"coloured_lights", [](Scene& s) {
         s.lights[0].diffuse = {1.0f, 0.4f, 0.1f};
         s.lights[0].specular = {0.2f, 0.5f, 1.0f};
         s.lights[0].ambient = {0.0f, 0.2f, 0.1f};
         s.material.diffuse = {0.6f, 0.8f, 0.9f};
         s.material.ambient = {1, 1, 1};
     }},
    {"non_uniform_scale", [](Scene& s) {
         s.transform.scale = {1.3, 0.5, 0.8};
         s.transform.rotation_deg = {20, 30, 40};
     }},
    {"emissive_hdr_reinhard", [](Scene& s) {
         s.material.emissive = {0.5f, 0.1f, 0.0f};
         s.lights[0].diffuse = {4, 4, 4};
         s.output.tone_map = ToneMap::Reinhard;
     }},
    {"srgb_encoding", [](Scene& s) { s.output.encoding = Encoding::Srgb; }},
    {"shininess_0", [](Scene& s) { s.material.shininess = 0; }},
    {"cube", [](Scene& s) {
         s.shape = Shape::Cube;
         s.transform.rotation_deg = {30, 40, 0};
     }},
    {"plane", [](Scene& s) {
         s.shape = Shape::Plane;
         s.transform.rotation_deg = {-50, 0, 0};
         s.material.shininess = 8;
     }},
    {"torus", [](Scene& s) {
         s.shape = Shape::Torus;
         s.transform.rotation_deg = {-40, 10, 0};
     }},
    {"specular_alone", [](Scene& s) { s.terms = {false, true, false, false}; }},
    {"diffuse_and_emissive_only", [](Scene& s) {
         s.material.emissive = {0.1f, 0.2f, 0.0f};
         s.terms = {true, false, false, true};
     }},
    {"teapot", [](Scene& s) {
         s.shape = Shape::Teapot;
         s.transform.rotation_deg = {20, -30, 0};
     }},
    {"exact_teapot", [](Scene& s) {
         s.shape = Shape::Teapot;
         s.tessellation = 5;
         s.quality.exact_teapot = true;
         s.material.shininess = 2000;
         s.transform.rotation_deg = {20, -30, 0};
     }},
    {"exact_torus", [](Scene& s) {
         s.shape = Shape::Torus;
         s.tessellation = 3;
         s.quality.exact_torus = true;
         s.material.shininess = 2000;
         s.transform.rotation_deg = {-40, 10, 0};
         s.transform.scale = {1.2, 0.8, 1.0};
     }},
    {"flat_shading", [](Scene& s) {
         s.quality.frequency = ShadingFrequency::Flat;
         s.tessellation = 2;
     }},
    {"gouraud_shading", [](Scene& s) {
         s.quality.frequency = ShadingFrequency::Vertex;
         s.tessellation = 3;
     }},
    {"blinn_phong", [](Scene& s) { s.quality.specular = SpecularModel::Blinn; }},
    {"gouraud_blinn_torus", [](Scene& s) {
         s.shape = Shape::Torus;
         s.quality = {ShadingFrequency::Vertex, SpecularModel::Blinn};
     }},
    {"auto_tessellation", [](Scene& s) { s.quality.auto_tessellation = true; }},
    {"exact_sphere", [](Scene& s) { s.quality.exact_sphere = true; }},
    {"msaa4", [](Scene& s) { s.quality.msaa = 4; }},
    {"float_target_hdr_reinhard", [](Scene& s) {
         s.quality.float_target = true;
         s.lights[0].diffuse = {6, 6, 6};
         s.output.tone_map = ToneMap::Reinhard;
     }},
    {"float_target_msaa4_srgb", [](Scene& s) {
         s.quality.float_target = true;
         s.quality.msaa = 4;
         s.output.encoding = Encoding::Srgb;
     }},
    {"msaa8_torus", [](Scene& s) {
         s.shape = Shape::Torus;
         s.quality.msaa = 8;
     }},
    {"exact_sphere_scaled_blinn", [](Scene& s) {
         s.quality = {ShadingFrequency::Fragment, SpecularModel::Blinn, false, true};
         s.transform.scale = {1.2, 0.6, 0.9};
         s.transform.rotation_deg = {10, 20, 30};
     }},
    {"exact_sphere_camera_inside", [](Scene& s) {
         s.quality.exact_sphere = true;
         s.camera.distance = 0.8;  // the eye inside the sphere: only the box's far faces help
         s.lights[0].direction = {0, 0, -1};
     }},
    {"camera_orbit", [](Scene& s) {
         s.camera.azimuth_deg = 60;
         s.camera.elevation_deg = 35;
         s.camera.distance = 2.6;
     }},
};

INSTANTIATE_TEST_SUITE_P(Cases, PhongVsReference, ::testing::ValuesIn(kCases),
                         [](const auto& test) { return std::string(test.param.name); });

// The exact teapot in both of its carriers of the control points (flat varyings where its
// triangles are large on screen, else the uniform block), dull and shiny, under the default
// light and under a point light and two spots: within a level of the same quality's reference
// (the same triangles, refined in double by the same steps), and of the truth (its patches)
// where its level keeps the outline (choose_quality's rule: 0.4 px).
TEST(PhongVsReferenceExactTeapot, BothCarriersMatchTheReferenceAndTheTruth) {
    testing::gl_context();
    gl::PhongRenderer renderer;
    struct Draw {
        int size, level;
        bool flat;
        float elevation_deg = 30.0f, azimuth_deg = 25.0f;
    };
    // (From above at L4, the rim's lip: rays through the lid's side of the seam meet the rim's
    // patch, which only crossing to it gets right.)
    for (const Draw d : {Draw{512, 4, true}, Draw{256, 5, false}, Draw{256, 4, false, 40.0f, 30.0f}})
    for (const float sh : {8.0f, 20000.0f})
    for (const bool spots : {false, true}) {
        Scene scene;
        scene.shape = Shape::Teapot;
        scene.tessellation = d.level;
        scene.quality.exact_teapot = true;
        scene.material.shininess = sh;
        scene.camera.elevation_deg = d.elevation_deg;
        scene.camera.azimuth_deg = d.azimuth_deg;
        if (spots) scene.lights = testing::point_and_two_spots();
        SCOPED_TRACE(std::to_string(d.size) + "px L" + std::to_string(d.level) + " sh " + std::to_string(int(sh)) +
                     (spots ? " point + 2 spots" : " directional") + " elevation " + std::to_string(int(d.elevation_deg)));
        ASSERT_EQ(gl::teapot_points_flat_pay(scene, d.size, d.size), d.flat);
        const Image actual = renderer.render_image(scene, d.size, d.size);
        const ReferenceImage same = render_reference(scene, d.size, d.size, ReferenceGeometry::SameTriangles);
        const Comparison c = compare_images(actual, encode_reference(same, scene.output),
                                            classify_regions(d.size, d.size, same.covered));
        EXPECT_GT(c.interior.pixels, 10000u);
        EXPECT_LE(c.interior.max_delta, 1) << c.summary();
        EXPECT_EQ(c.background.max_delta, 0) << c.summary();
        if (!d.flat) {
            const ReferenceImage truth = render_reference(scene, d.size, d.size, ReferenceGeometry::Analytic);
            const Comparison t = compare_images(actual, encode_reference(truth, scene.output), reference_regions(truth));
            EXPECT_LE(t.interior.max_delta, 1) << t.summary();
            // Interpolated normals on the same triangles are far off at these shininesses.
            Scene interpolated = scene;
            interpolated.quality.exact_teapot = false;
            const Comparison p = compare_images(renderer.render_image(interpolated, d.size, d.size),
                                                encode_reference(truth, scene.output), reference_regions(truth));
            if (sh > 1000) {
                EXPECT_GT(p.interior.max_delta, 5) << p.summary();
            }
        }
    }
}

// The exact torus, dull and shiny, under the default light and under a point light and two spots,
// from the front and from above, on the coarsest level its outline allows at each size (L2 at 64
// px, L3 at 256 px; quality_budget.cpp's exact_torus_outline_px): within a level of the same
// quality's reference (the same triangles, moved in double by the same steps) and of the
// analytic truth, where interpolated normals on the same triangles are far off.
TEST(PhongVsReferenceExactTorus, MatchesTheReferenceAndTheTruth) {
    testing::gl_context();
    gl::PhongRenderer renderer;
    struct Draw {
        int size, level;
        float elevation_deg;
    };
    for (const Draw d : {Draw{64, 2, 40.0f}, Draw{256, 3, 0.0f}, Draw{256, 3, 40.0f}})
    for (const float sh : {8.0f, 20000.0f})
    for (const bool spots : {false, true}) {
        Scene scene;
        scene.shape = Shape::Torus;
        scene.tessellation = d.level;
        scene.quality.exact_torus = true;
        scene.material.shininess = sh;
        scene.camera.elevation_deg = d.elevation_deg;
        scene.camera.azimuth_deg = d.elevation_deg > 0 ? 30.0f : 0.0f;
        if (spots) scene.lights = testing::point_and_two_spots();
        SCOPED_TRACE(std::to_string(d.size) + "px L" + std::to_string(d.level) + " sh " + std::to_string(int(sh)) +
                     (spots ? " point + 2 spots" : " directional") + " elevation " + std::to_string(int(d.elevation_deg)));
        const Image actual = renderer.render_image(scene, d.size, d.size);
        const ReferenceImage same = render_reference(scene, d.size, d.size, ReferenceGeometry::SameTriangles);
        const Comparison c = compare_images(actual, encode_reference(same, scene.output),
                                            classify_regions(d.size, d.size, same.covered));
        EXPECT_GT(c.interior.pixels, std::size_t(d.size * d.size / 8));
        EXPECT_LE(c.interior.max_delta, 1) << c.summary();
        EXPECT_EQ(c.background.max_delta, 0) << c.summary();
        const ReferenceImage truth = render_reference(scene, d.size, d.size, ReferenceGeometry::Analytic);
        const Comparison t = compare_images(actual, encode_reference(truth, scene.output), reference_regions(truth));
        EXPECT_LE(t.interior.max_delta, 1) << t.summary();
        if (sh > 1000) {
            Scene interpolated = scene;
            interpolated.quality.exact_torus = false;
            const Comparison p = compare_images(renderer.render_image(interpolated, d.size, d.size),
                                                encode_reference(truth, scene.output), reference_regions(truth));
            EXPECT_GT(p.interior.max_delta, 5) << p.summary();
        }
    }
}

// An OBJ mesh drawn instead of the shape matches the reference over the same triangles.
TEST(PhongVsReferenceObj, ATetrahedronFromAFile) {
    testing::gl_context();
    ObjLoadResult obj = load_obj(std::string(PHONGLAB_SOURCE_DIR) + "/tests/core/geometry/fixtures/tetrahedron.obj");
    ASSERT_TRUE(obj.mesh.ok()) << obj.mesh.error().message;
    const CustomMesh custom = make_custom_mesh("tetrahedron", std::move(*obj.mesh));
    Scene scene;
    scene.transform.rotation_deg = {15, 30, 0};
    gl::PhongRenderer renderer;
    const Image actual = renderer.render_image(scene, kSize, kSize, &custom);
    const ReferenceImage reference =
        render_reference(scene, kSize, kSize, ReferenceGeometry::SameTriangles, &custom);
    const Comparison c = compare_images(actual, encode_reference(reference, scene.output),
                                        classify_regions(kSize, kSize, reference.covered));
    EXPECT_GT(c.interior.pixels, 1000u);
    EXPECT_LE(c.interior.max_delta, kMaxInteriorDelta) << c.summary();
    EXPECT_EQ(c.background.max_delta, 0) << c.summary();
    EXPECT_EQ(renderer.triangle_count(), custom.mesh.indices.size() / 3);
}

// An OBJ's own materials: each usemtl group drawn with its material (one draw range each), the
// faces before any usemtl and those of a name the MTL lacks with the scene's; per pixel as above,
// in each shading frequency (Gouraud colours a corner shared by groups once per material), with
// and without a texture on the scene's material (which only its own groups show).
TEST(PhongVsReferenceObj, EachGroupIsDrawnWithItsOwnMaterial) {
    testing::gl_context();
    const std::string obj_path = std::string(PHONGLAB_SOURCE_DIR) + "/tests/renderer/gl/fixtures/three_materials.obj";
    ObjLoadResult obj = load_obj(obj_path);
    ASSERT_TRUE(obj.mesh.ok()) << obj.mesh.error().message;
    ASSERT_EQ(obj.mesh->groups.size(), 4U);
    const ObjMaterials materials = read_obj_materials(obj_path, *obj.mesh, obj.libraries);
    ASSERT_EQ(materials.materials.size(), 2U);
    ASSERT_EQ(materials.warnings.size(), 1U);
    EXPECT_NE(materials.warnings[0].find("usemtl \"missing\" (2 triangles)"), std::string::npos) << materials.warnings[0];
    const CustomMesh custom = make_custom_mesh("three-materials", std::move(*obj.mesh));
    Image texture(4, 4);
    for (std::size_t i = 0; i < texture.pixels.size(); ++i) texture.pixels[i] = std::uint8_t(90 + (i * 53) % 160);

    gl::PhongRenderer renderer;
    for (const ShaderMode mode : {ShaderMode::Specialised, ShaderMode::Generic})
    for (const ShadingFrequency frequency : {ShadingFrequency::Fragment, ShadingFrequency::Vertex, ShadingFrequency::Flat}) {
        // The generic program: one frequency is enough (its material uniforms are the same).
        if (mode == ShaderMode::Generic && frequency != ShadingFrequency::Fragment) continue;
        for (const bool textured : {false, true}) {
            SCOPED_TRACE(std::string(to_string(frequency)) + (textured ? ", textured" : "") +
                         (mode == ShaderMode::Generic ? ", generic" : ""));
            renderer.set_shader_mode(mode);
            Scene scene;
            scene.mesh_materials = materials.materials;
            scene.quality.frequency = frequency;
            scene.camera.azimuth_deg = 35;
            scene.camera.elevation_deg = 30;
            scene.lights[0].direction = {-0.6, 0.8, 0.9};
            if (textured) scene.material.diffuse_texture = "texture.png";
            renderer.set_diffuse_texture(textured ? &texture : nullptr, textured ? "texture" : "");
            const Image actual = renderer.render_image(scene, kSize, kSize, &custom);
            const ReferenceImage reference = render_reference(scene, kSize, kSize, ReferenceGeometry::SameTriangles,
                                                              &custom, textured ? &texture : nullptr);
            const Image expected = encode_reference(reference, scene.output);
            const Comparison c = compare_images(actual, expected, reference_regions(reference));
            std::cout << "[phong-vs-reference] three materials, " << to_string(frequency) << (textured ? ", textured" : "")
                      << (mode == ShaderMode::Generic ? ", generic" : "") << ": " << c.summary() << std::endl;
            EXPECT_GT(c.interior.pixels, 3000u);
            EXPECT_LE(c.interior.max_delta, kMaxInteriorDelta) << c.summary();
            EXPECT_EQ(c.background.max_delta, 0) << c.summary();
            // The materials show: the same scene drawn in the scene's material alone differs.
            Scene one = scene;
            one.mesh_materials.clear();
            const Comparison apart = compare_images(actual, renderer.render_image(one, kSize, kSize, &custom),
                                                    reference_regions(reference));
            EXPECT_GT(apart.interior.max_delta, 60) << apart.summary();
        }
    }
}

// The groups' own textures: a cube's faces in four groups, one with a texture that multiplies
// m_a too, one with a texture that does not (drawn by the same program), one untextured and the
// scene material's own, with its texture; per pixel against the reference.
TEST(PhongVsReferenceObj, EachGroupIsDrawnWithItsOwnTexture) {
    testing::gl_context();
    CustomMesh custom = make_custom_mesh("cube-groups", make_cube(1));
    const std::uint32_t quarter = std::uint32_t(custom.mesh.indices.size() / 4);
    ASSERT_EQ(quarter % 3, 0U);
    custom.mesh.groups = {{"a", 0, quarter}, {"b", quarter, quarter}, {"c", 2 * quarter, quarter}, {"", 3 * quarter, quarter}};
    const auto checker = [](int side, std::uint8_t lo, std::uint8_t hi, int channel) {
        Image image(side, side);
        for (int y = 0; y < side; ++y) {
            for (int x = 0; x < side; ++x) {
                std::uint8_t* p = image.at(x, y);
                p[0] = p[1] = p[2] = ((x + y) % 2) ? hi : lo;
                p[channel] = 255;
                p[3] = 255;
            }
        }
        return image;
    };
    const Image a = checker(8, 40, 220, 0), b = checker(4, 90, 200, 2), own = checker(2, 60, 250, 1);
    const std::map<std::string, const Image*> textures = {{"a.png", &a}, {"b.png", &b}};
    Material ma, mb, mc;
    ma.diffuse = {1, 1, 1};
    ma.ambient = {0.6f, 0.6f, 0.6f};
    ma.diffuse_texture = "a.png";
    ma.texture_ambient = true;
    mb = ma;
    mb.diffuse_texture = "b.png";
    mb.texture_ambient = false;
    mc.diffuse = {0.2f, 0.7f, 0.3f};
    mc.ambient = {0.3f, 0.1f, 0.1f};

    gl::PhongRenderer renderer;
    renderer.set_mesh_textures(textures);
    renderer.set_diffuse_texture(&own, "own");
    for (const ShaderMode mode : {ShaderMode::Specialised, ShaderMode::Generic})
    for (const ShadingFrequency frequency : {ShadingFrequency::Fragment, ShadingFrequency::Vertex, ShadingFrequency::Flat}) {
        if (mode == ShaderMode::Generic && frequency != ShadingFrequency::Fragment) continue;
        SCOPED_TRACE(std::string(to_string(frequency)) + (mode == ShaderMode::Generic ? ", generic" : ""));
        renderer.set_shader_mode(mode);
        Scene scene;
        scene.mesh_materials = {{"a", ma}, {"b", mb}, {"c", mc}};
        scene.material.diffuse_texture = "own.png";
        scene.quality.frequency = frequency;
        scene.camera.azimuth_deg = 35;
        scene.camera.elevation_deg = 30;
        scene.lights[0].ambient = {0.8f, 0.8f, 0.8f};
        const Image actual = renderer.render_image(scene, kSize, kSize, &custom);
        const ReferenceImage reference =
            render_reference(scene, kSize, kSize, ReferenceGeometry::SameTriangles, &custom, &own, &textures);
        const Comparison c = compare_images(actual, encode_reference(reference, scene.output), reference_regions(reference));
        std::cout << "[phong-vs-reference] group textures, " << to_string(frequency)
                  << (mode == ShaderMode::Generic ? ", generic" : "") << ": " << c.summary() << std::endl;
        EXPECT_GT(c.interior.pixels, 3000u);
        EXPECT_LE(c.interior.max_delta, kMaxInteriorDelta) << c.summary();
        EXPECT_EQ(c.background.max_delta, 0) << c.summary();
        if (c.interior.max_delta > kMaxInteriorDelta) {
            ADD_FAILURE() << "images in " << testing::write_failure_images("group-textures", actual,
                                                                           encode_reference(reference, scene.output));
        }
        // The textures show: without them the groups draw in their colours alone.
        gl::PhongRenderer plain;
        plain.set_shader_mode(mode);
        const Comparison apart = compare_images(actual, plain.render_image(scene, kSize, kSize, &custom),
                                                reference_regions(reference));
        EXPECT_GT(apart.interior.max_delta, 60) << apart.summary();
    }
}

// The fixture three_materials.obj as `key`, its materials put in `scene`.
CustomMesh three_materials(const std::string& key, Scene& scene) {
    const std::string obj_path = std::string(PHONGLAB_SOURCE_DIR) + "/tests/renderer/gl/fixtures/three_materials.obj";
    ObjLoadResult obj = load_obj(obj_path);
    if (!obj.mesh.ok()) {
        ADD_FAILURE() << obj.mesh.error().message;
        return {};
    }
    scene.mesh_materials = read_obj_materials(obj_path, *obj.mesh, obj.libraries).materials;
    return make_custom_mesh(key, std::move(*obj.mesh));
}

// A click on the model picks the material the GPU drew there: each material emissive alone, in a
// colour of its own, and every pixel away from an edge (its eight neighbours the same colour) is
// the colour of the material pick_triangle finds under its centre, the background none.
TEST(PhongVsReferenceObj, PickingFindsTheMaterialTheGpuDrewUnderEveryPixel) {
    testing::gl_context();
    Scene scene;
    const CustomMesh custom = three_materials("three-materials-pick", scene);
    ASSERT_EQ(scene.mesh_materials.size(), 2U);
    scene.terms = {false, false, false, true};
    scene.material.emissive = {1, 1, 0};
    scene.mesh_materials[0].material.emissive = {1, 0, 0};
    scene.mesh_materials[1].material.emissive = {0, 0, 1};
    scene.background = {0, 0, 0};
    scene.camera.azimuth_deg = 35;
    scene.camera.elevation_deg = 30;
    scene.transform.rotation_deg = {10, 20, 0};
    gl::PhongRenderer renderer;
    const int w = 160, h = 120;
    const Image image = renderer.render_image(scene, w, h, &custom);
    const auto colour_of = [&](const std::optional<std::size_t>& triangle) {
        if (!triangle) return glm::vec3(0);
        return material_of_group(scene, group_of_triangle(custom.mesh, *triangle)).emissive;
    };
    int checked = 0, wrong = 0;
    std::set<std::string> seen;
    for (int y = 1; y + 1 < h; ++y) {
        for (int x = 1; x + 1 < w; ++x) {
            const std::uint8_t* p = image.at(x, y);
            bool inside = true;
            for (int dy = -1; dy <= 1; ++dy) {
                for (int dx = -1; dx <= 1; ++dx) inside &= std::equal(p, p + 3, image.at(x + dx, y + dy));
            }
            if (!inside) continue;
            const glm::vec3 drawn(p[0] / 255.0f, p[1] / 255.0f, p[2] / 255.0f);
            const glm::vec3 picked = colour_of(pick_triangle(custom.mesh, scene.transform, scene.camera, w, h, x + 0.5, y + 0.5));
            ++checked;
            if (picked != drawn) ++wrong;
            seen.insert(std::to_string(int(p[0])) + "," + std::to_string(int(p[1])) + "," + std::to_string(int(p[2])));
        }
    }
    EXPECT_GT(checked, w * h / 2);
    EXPECT_EQ(wrong, 0) << "of " << checked;
    EXPECT_EQ(seen.size(), 4U) << "the three materials and the background show";
}

// Editing a material of the model changes uniforms only: the mesh is uploaded once.
TEST(PhongVsReferenceObj, EditingAMaterialOfTheModelUploadsNoGeometry) {
    testing::gl_context();
    Scene scene;
    const CustomMesh custom = three_materials("three-materials-edit", scene);
    ASSERT_EQ(scene.mesh_materials.size(), 2U);
    gl::PhongRenderer renderer;
    const Image before = renderer.render_image(scene, 64, 64, &custom);
    const std::size_t uploads = gl::RendererSeams(renderer).mesh_uploads();
    EXPECT_EQ(uploads, 1U);
    for (int edit = 0; edit < 5; ++edit) {
        scene.mesh_materials[1].material.diffuse = {0.2f * float(edit), 0.5f, 0.1f};
        scene.mesh_materials[0].material.shininess = 10.0f + float(edit);
        (void)renderer.render_image(scene, 64, 64, &custom);
    }
    EXPECT_NE(renderer.render_image(scene, 64, 64, &custom), before);
    EXPECT_EQ(gl::RendererSeams(renderer).mesh_uploads(), uploads);
}

}  // namespace
}  // namespace phonglab

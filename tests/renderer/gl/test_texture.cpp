// The diffuse texture: GPU pictures against the CPU reference sampling the same texels
// (bilinear on the base level, repeating, sRGB texels linearised before filtering), in every
// shading frequency, specialised and generic. The texture is magnified in these views (the
// plane and cube at ~7 px per texel; the sphere's smooth 64x64 pattern, whose mip levels are
// within a level of its base), where the GPU samples the base level too: interior <= 2 levels,
// background 0, as the foundation's cases (llvmpipe, Mesa 22.3).
#include "tests/support/gl_test_support.hpp"

#include "renderer/gl/phong_renderer.hpp"
#include "core/imaging/image_compare.hpp"
#include "renderer/reference/reference_renderer.hpp"
#include "renderer/shader_features.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <iostream>

namespace phonglab {
namespace {

constexpr int kTextureSize = 96;

// A checkerboard of four colours, `cells` a side, each cell `texels` texels.
Image checker(int cells, int texels) {
    Image image(cells * texels, cells * texels);
    const std::uint8_t colours[4][3] = {{230, 40, 40}, {40, 200, 60}, {50, 80, 230}, {240, 230, 200}};
    for (int y = 0; y < image.height; ++y) {
        for (int x = 0; x < image.width; ++x) {
            const int c = ((x / texels) + 2 * (y / texels)) % 4;
            std::uint8_t* p = image.at(x, y);
            p[0] = colours[c][0], p[1] = colours[c][1], p[2] = colours[c][2], p[3] = 255;
        }
    }
    return image;
}

// A smooth pattern that repeats in both directions (one period across), 64 x 64.
Image smooth() {
    Image image(64, 64);
    const double pi = 3.14159265358979323846;
    for (int y = 0; y < 64; ++y) {
        for (int x = 0; x < 64; ++x) {
            const double u = (x + 0.5) / 64, v = (y + 0.5) / 64;
            std::uint8_t* p = image.at(x, y);
            p[0] = std::uint8_t(std::lround(127.5 + 120 * std::cos(2 * pi * u)));
            p[1] = std::uint8_t(std::lround(127.5 + 120 * std::sin(2 * pi * v)));
            p[2] = std::uint8_t(std::lround(127.5 + 60 * std::cos(2 * pi * (u + v))));
            p[3] = 255;
        }
    }
    return image;
}

enum class Kind { Checker16, Smooth64, Checker8 };

struct TextureCase {
    const char* name;
    Kind kind;
    std::function<void(Scene&)> setup;
};
void PrintTo(const TextureCase& c, std::ostream* out) { *out << c.name; }

class Textured : public ::testing::TestWithParam<TextureCase> {};

TEST_P(Textured, MatchesTheReferenceSpecialisedAndGeneric) {
    testing::gl_context();
    Scene scene;
    scene.material.diffuse = scene.material.ambient = glm::vec3(1.0f);
    scene.material.diffuse_texture = "test.png";
    GetParam().setup(scene);
    const Image texture = GetParam().kind == Kind::Smooth64 ? smooth()
                          : GetParam().kind == Kind::Checker8 ? checker(2, 4)
                                                              : checker(4, 4);
    const ReferenceImage reference =
        render_reference(scene, kTextureSize, kTextureSize, ReferenceGeometry::SameTriangles, nullptr, &texture);
    const Image expected = encode_reference(reference, scene.output);
    for (ShaderMode mode : {ShaderMode::Specialised, ShaderMode::Generic}) {
        gl::PhongRenderer renderer;
        renderer.set_shader_mode(mode);
        renderer.set_diffuse_texture(&texture, "test.png");
        const Image actual = renderer.render_image(scene, kTextureSize, kTextureSize);
        const Comparison c = compare_images(actual, expected, reference_regions(reference));
        std::cout << "[texture] " << GetParam().name << (mode == ShaderMode::Generic ? " (generic)" : "") << ": "
                  << c.summary() << std::endl;
        EXPECT_GT(c.interior.pixels, 300u);
        EXPECT_LE(c.interior.max_delta, 2) << c.summary();
        EXPECT_EQ(c.background.max_delta, 0) << c.summary();
        if (c.interior.max_delta > 2) {
            ADD_FAILURE() << "images in " << testing::write_failure_images(std::string("texture-") + GetParam().name, actual,
                                                                           expected);
        }
    }
}

const TextureCase kTextureCases[] = {
    {"plane", Kind::Checker16, [](Scene& s) { s.shape = Shape::Plane; s.lights[0].direction = {0.2f, 0.3f, 1.0f}; }},
    {"plane, flat", Kind::Checker16, [](Scene& s) {
         s.shape = Shape::Plane;
         s.quality.frequency = ShadingFrequency::Flat;
     }},
    {"plane, vertex", Kind::Checker16, [](Scene& s) {
         s.shape = Shape::Plane;
         s.quality.frequency = ShadingFrequency::Vertex;
     }},
    {"plane, texture on the ambient too", Kind::Checker16, [](Scene& s) {
         s.shape = Shape::Plane;
         s.material.texture_ambient = true;
         s.lights[0].ambient = glm::vec3(0.6f);
     }},
    {"cube", Kind::Checker8, [](Scene& s) {
         // Turned so both visible faces stay magnified (a face seen edge-on is minified, where
         // the GPU's mipmaps and the reference's base level part ways).
         s.shape = Shape::Cube;
         s.transform.rotation_deg = {0, 30, 0};
     }},
    {"sphere, smooth texture", Kind::Smooth64, [](Scene&) {}},
    {"sphere seen from behind (the seam)", Kind::Smooth64, [](Scene& s) { s.camera.azimuth_deg = 180; }},
    {"exact sphere", Kind::Smooth64, [](Scene& s) { s.quality.exact_sphere = true; }},
    {"sphere, vertex, point light", Kind::Smooth64, [](Scene& s) {
         s.quality.frequency = ShadingFrequency::Vertex;
         Light point;
         point.type = LightType::Point;
         point.position = {0.9f, 0.8f, 1.6f};
         s.lights.push_back(point);
     }},
};
INSTANTIATE_TEST_SUITE_P(Cases, Textured, ::testing::ValuesIn(kTextureCases), [](const auto& test) {
    std::string name;
    for (const char* c = test.param.name; *c; ++c) name += std::isalnum(static_cast<unsigned char>(*c)) ? *c : '_';
    return name;
});

TEST(Texture, WithoutItsPixelsTheSceneIsDrawnInThePlainColour) {
    // A material naming a texture that could not be loaded: the renderer has none, and draws
    // exactly the untextured picture.
    testing::gl_context();
    gl::PhongRenderer renderer;
    Scene plain;
    Scene named = plain;
    named.material.diffuse_texture = "missing.png";
    const std::vector<PixelRegion> all(std::size_t(kTextureSize) * kTextureSize, PixelRegion::Interior);
    const Comparison c =
        compare_images(renderer.render_image(named, kTextureSize, kTextureSize), renderer.render_image(plain, kTextureSize, kTextureSize), all);
    EXPECT_EQ(c.interior.max_delta, 0);
    EXPECT_FALSE(renderer.has_diffuse_texture());
    // Set, then cleared.
    const Image texture = checker(2, 2);
    renderer.set_diffuse_texture(&texture, "a");
    EXPECT_TRUE(renderer.has_diffuse_texture());
    renderer.set_diffuse_texture(nullptr, "");
    EXPECT_FALSE(renderer.has_diffuse_texture());
}

TEST(Texture, TheReferenceSamplesLikeGl) {
    Image image(2, 2);  // row 0 (top): red, green; row 1: blue, white
    const std::uint8_t texels[4][3] = {{255, 0, 0}, {0, 255, 0}, {0, 0, 255}, {255, 255, 255}};
    for (int i = 0; i < 4; ++i) {
        std::uint8_t* p = image.at(i % 2, i / 2);
        p[0] = texels[i][0], p[1] = texels[i][1], p[2] = texels[i][2], p[3] = 255;
    }
    // t = 0 is the bottom row: the texel centre (0.25, 0.25) is the blue one.
    EXPECT_EQ(sample_texture(image, {0.25, 0.25}), glm::dvec3(0, 0, 1));
    EXPECT_EQ(sample_texture(image, {0.25, 0.75}), glm::dvec3(1, 0, 0));
    // Repeat: u = 1.25 is u = 0.25.
    EXPECT_EQ(sample_texture(image, {1.25, 0.75}), glm::dvec3(1, 0, 0));
    // Halfway between red and green, in linear light.
    const glm::dvec3 mid = sample_texture(image, {0.5, 0.75});
    EXPECT_NEAR(mid.x, 0.5, 1e-12);
    EXPECT_NEAR(mid.y, 0.5, 1e-12);
}

}  // namespace
}  // namespace phonglab

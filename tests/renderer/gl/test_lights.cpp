// Lights of every type, alone and mixed, and the shader specialisation: GPU pictures against
// the CPU reference (same triangles), with the foundation's tolerances (interior max 2 levels,
// background 0, llvmpipe on Mesa 22.3), in specialised and generic (über) programs; a covering
// sample of the feature sets the generator can produce; the program cache.
#include "tests/support/gl_test_support.hpp"
#include "tests/support/result_test_support.hpp"

#include "renderer/gl/phong_renderer.hpp"
#include "renderer/gl/renderer_seams.hpp"
#include "core/imaging/image_compare.hpp"
#include "core/scene/params.hpp"
#include "renderer/reference/reference_renderer.hpp"
#include "renderer/shader_features.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <iostream>

namespace phonglab {
namespace {

using phonglab::testing::error_message;

constexpr int kLightsSize = 96;

Light directional(glm::vec3 direction, glm::vec3 colour = glm::vec3(1.0f)) {
    Light l;
    l.direction = direction;
    l.diffuse = l.specular = colour;
    l.ambient = 0.1f * colour;
    return l;
}

Light point(glm::vec3 position, glm::vec3 colour, glm::vec3 attenuation = {1.0f, 0.1f, 0.05f}) {
    Light l;
    l.type = LightType::Point;
    l.position = position;
    l.diffuse = l.specular = colour;
    l.ambient = 0.05f * colour;
    l.attenuation = attenuation;
    return l;
}

Light spot(glm::vec3 position, glm::vec3 colour, float inner, float outer) {
    Light l = point(position, colour, {1.0f, 0.0f, 0.02f});
    l.type = LightType::Spot;
    l.direction = position;  // aimed at the origin: the axis points back towards the light
    l.inner_deg = inner;
    l.outer_deg = outer;
    return l;
}

// A rect light at `position` lighting the side of u x v, with no ambient.
Light rect(glm::vec3 position, glm::vec3 u, glm::vec3 v, glm::vec3 colour) {
    Light l;
    l.type = LightType::Rect;
    l.position = position;
    l.edge_u = u;
    l.edge_v = v;
    l.diffuse = l.specular = colour;
    l.ambient = 0.05f * colour;
    return l;
}

// Above and in front of the model, facing it: u x v = (0, -0.96, -0.72).
Light front_rect(glm::vec3 colour = glm::vec3(3.0f)) {
    return rect({0.0f, 1.6f, 1.2f}, {1.2f, 0.0f, 0.0f}, {0.0f, -0.6f, 0.8f}, colour);
}

// The mixed scene: 1 directional + 4 point + 3 spot lights.
std::vector<Light> eight_lights() {
    return {directional({-1, 1, 1}, glm::vec3(0.5f)),
            point({1.5f, 1.5f, 2.0f}, {1.0f, 0.6f, 0.3f}),
            point({-1.8f, -0.5f, 1.5f}, {0.3f, 0.6f, 1.0f}),
            point({0.0f, -2.0f, 1.0f}, {0.4f, 1.0f, 0.4f}, {1.0f, 0.0f, 0.3f}),
            point({0.3f, 0.2f, 1.2f}, {0.8f, 0.8f, 0.8f}, {0.5f, 0.5f, 0.0f}),  // close to the surface
            spot({0.0f, 0.0f, 3.0f}, {1.0f, 1.0f, 0.6f}, 8.0f, 14.0f),
            spot({2.5f, 0.5f, 1.0f}, {0.6f, 0.2f, 1.0f}, 12.0f, 12.0f),  // a hard edge
            spot({-1.0f, 2.5f, 1.5f}, {1.0f, 0.3f, 0.3f}, 5.0f, 25.0f)};
}

struct LightCase {
    const char* name;
    std::function<void(Scene&)> setup;
};
void PrintTo(const LightCase& c, std::ostream* out) { *out << c.name; }

Comparison render_and_compare(gl::PhongRenderer& renderer, const Scene& scene, Image* actual_out = nullptr,
                              const Image* texture = nullptr) {
    const Image actual = renderer.render_image(scene, kLightsSize, kLightsSize);
    const ReferenceImage reference =
        render_reference(scene, kLightsSize, kLightsSize, ReferenceGeometry::SameTriangles, nullptr, texture);
    const Image expected = encode_reference(reference, scene.output);
    if (actual_out) *actual_out = actual;
    const Comparison c = compare_images(actual, expected, reference_regions(reference));
    if (c.interior.max_delta > 2 || c.background.max_delta != 0) {
        ADD_FAILURE() << "images in " << testing::write_failure_images("lights", actual, expected);
    }
    return c;
}

class Lights : public ::testing::TestWithParam<LightCase> {};

TEST_P(Lights, MatchTheReferenceSpecialisedAndGeneric) {
    testing::gl_context();
    Scene scene;
    GetParam().setup(scene);
    ASSERT_TRUE(validate(scene).ok()) << error_message(validate(scene));
    gl::PhongRenderer specialised, generic;
    generic.set_shader_mode(ShaderMode::Generic);
    Image a, b;
    const Comparison cs = render_and_compare(specialised, scene, &a);
    const Comparison cg = render_and_compare(generic, scene, &b);
    std::cout << "[lights] " << GetParam().name << ": specialised " << cs.summary() << std::endl;
    EXPECT_GT(cs.interior.pixels, 500u);
    for (const Comparison* c : {&cs, &cg}) {
        EXPECT_LE(c->interior.max_delta, 2) << (c == &cs ? "specialised: " : "generic: ") << c->summary();
        EXPECT_EQ(c->background.max_delta, 0) << c->summary();
    }
    const Comparison same =
        compare_images(a, b, std::vector<PixelRegion>(std::size_t(kLightsSize) * kLightsSize, PixelRegion::Interior));
    EXPECT_LE(same.interior.max_delta, 1) << "specialised against generic: " << same.summary();
}

const LightCase kLightCases[] = {
    {"directional", [](Scene& s) { s.lights = {directional({-1, 1, 1})}; }},
    {"point", [](Scene& s) { s.lights = {point({1.5f, 1.5f, 2.0f}, glm::vec3(1.5f))}; }},
    {"point, quadratic falloff, close", [](Scene& s) {
         s.lights = {point({0.4f, 0.3f, 1.3f}, glm::vec3(1.0f), {0.2f, 0.0f, 2.0f})};
     }},
    {"spot, smooth cone", [](Scene& s) { s.lights = {spot({0.0f, 0.0f, 3.0f}, glm::vec3(1.5f), 10.0f, 20.0f)}; }},
    {"spot, flat", [](Scene& s) {
         s.lights = {spot({0.3f, 0.2f, 3.0f}, glm::vec3(1.5f), 10.0f, 25.0f)};
         s.quality.frequency = ShadingFrequency::Flat;
     }},
    {"spot, vertex", [](Scene& s) {
         s.lights = {spot({0.3f, 0.2f, 3.0f}, glm::vec3(1.5f), 10.0f, 25.0f)};
         s.quality.frequency = ShadingFrequency::Vertex;
     }},
    {"spot, hard edge", [](Scene& s) { s.lights = {spot({0.5f, 0.5f, 3.0f}, glm::vec3(1.5f), 15.0f, 15.0f)}; }},
    {"no lights: emissive only", [](Scene& s) {
         s.lights.clear();
         s.material.emissive = {0.2f, 0.1f, 0.05f};
     }},
    {"eight lights", [](Scene& s) { s.lights = eight_lights(); }},
    {"eight lights, Blinn, vertex", [](Scene& s) {
         s.lights = eight_lights();
         s.quality.specular = SpecularModel::Blinn;
         s.quality.frequency = ShadingFrequency::Vertex;
     }},
    {"eight lights, flat, torus", [](Scene& s) {
         s.lights = eight_lights();
         s.quality.frequency = ShadingFrequency::Flat;
         s.shape = Shape::Torus;
     }},
    {"eight lights, exact sphere", [](Scene& s) {
         s.lights = eight_lights();
         s.quality.exact_sphere = true;
     }},
    {"point and spot, specular off", [](Scene& s) {
         s.lights = {point({1.5f, 1.5f, 2.0f}, glm::vec3(1.0f)), spot({0.0f, 0.0f, 3.0f}, glm::vec3(1.0f), 10, 20)};
         s.terms.specular = false;
     }},
    {"black specular material", [](Scene& s) {
         s.lights = eight_lights();
         s.material.specular = glm::vec3(0.0f);
     }},
    {"rect", [](Scene& s) { s.lights = {front_rect()}; }},
    {"rect, sh 512", [](Scene& s) {
         s.lights = {front_rect()};
         s.material.shininess = 512.0f;
     }},
    {"rect, sh 20000", [](Scene& s) {
         s.lights = {front_rect(glm::vec3(40.0f))};
         s.material.shininess = 20000.0f;
     }},
    {"rect, sh 37.5", [](Scene& s) {
         s.lights = {front_rect()};
         s.material.shininess = 37.5f;
     }},
    {"rect, large and close, straddling the surface", [](Scene& s) {
         s.lights = {rect({0.2f, 0.3f, 1.25f}, {2.5f, 0.0f, 0.0f}, {0.0f, 2.0f, 0.0f}, glm::vec3(0.8f))};
         s.lights[0].edge_v = {0.0f, 2.0f, 0.6f};  // tilted: u x v leans towards -z, through the sphere
         std::swap(s.lights[0].edge_u, s.lights[0].edge_v);
     }},
    {"rect, vertex", [](Scene& s) {
         s.lights = {front_rect()};
         s.quality.frequency = ShadingFrequency::Vertex;
     }},
    {"rect, flat, torus", [](Scene& s) {
         s.lights = {front_rect()};
         s.quality.frequency = ShadingFrequency::Flat;
         s.shape = Shape::Torus;
     }},
    {"rect, exact sphere", [](Scene& s) {
         s.lights = {front_rect()};
         s.quality.exact_sphere = true;
     }},
    {"rect, representative point", [](Scene& s) {
         s.lights = {front_rect()};
         s.quality.rect_mode = RectMode::Point;
     }},
    {"rect, grid 4", [](Scene& s) {
         s.lights = {front_rect()};
         s.quality.rect_mode = RectMode::Grid;
         s.quality.rect_grid = 4;
     }},
    {"rect, grid 1, straddling", [](Scene& s) {
         s.lights = {rect({0.2f, 0.3f, 1.25f}, {0.0f, 2.0f, 0.6f}, {2.5f, 0.0f, 0.0f}, glm::vec3(0.8f))};
         s.quality.rect_mode = RectMode::Grid;
         s.quality.rect_grid = 1;
     }},
    {"rect with point and spot", [](Scene& s) {
         s.lights = {front_rect(glm::vec3(2.0f)), point({1.5f, -1.5f, 2.0f}, {0.3f, 0.6f, 1.0f}),
                     spot({-1.0f, 2.5f, 1.5f}, {1.0f, 0.3f, 0.3f}, 5.0f, 25.0f)};
     }},
};
INSTANTIATE_TEST_SUITE_P(Cases, Lights, ::testing::ValuesIn(kLightCases), [](const auto& test) {
    std::string name;
    for (const char* c = test.param.name; *c; ++c) name += std::isalnum(static_cast<unsigned char>(*c)) ? *c : '_';
    return name;
});

TEST(Specialisation, FeaturesFollowTheScene) {
    Scene s;
    s.lights = {directional({0, 0, 1}), point({0, 0, 2}, glm::vec3(1.0f))};
    ShaderFeatures f = shader_features(s, ShaderMode::Specialised);
    EXPECT_EQ(f.lights, (std::vector{LightType::Directional, LightType::Point}));
    EXPECT_TRUE(f.diffuse && f.specular && f.ambient);
    EXPECT_FALSE(f.emissive);  // m_e is black by default
    s.material.specular = glm::vec3(0.0f);
    EXPECT_FALSE(shader_features(s, ShaderMode::Specialised).specular);
    s.material.specular = glm::vec3(1.0f);
    for (Light& l : s.lights) l.specular = glm::vec3(0.0f);
    EXPECT_FALSE(shader_features(s, ShaderMode::Specialised).specular);  // no light has s_s
    s.terms.diffuse = false;
    EXPECT_FALSE(shader_features(s, ShaderMode::Specialised).diffuse);
    EXPECT_EQ(describe(shader_features(s, ShaderMode::Specialised)),
              "fragment/phong, 1 directional + 1 point, no diffuse, no specular, no emissive");
    // The generic shader does not depend on the lights or terms.
    EXPECT_EQ(shader_features(s, ShaderMode::Generic), shader_features(Scene{}, ShaderMode::Generic));
    const std::string d = shader_defines(shader_features(s, ShaderMode::Specialised));
    EXPECT_NE(d.find("#define LIGHT_COUNT 2\n#define LIGHT_TYPE_0 0\n#define LIGHT_TYPE_1 1\n"), std::string::npos) << d;
}

// The lights' values as flat varyings (within a budget) or as uniforms: the budget goes light
// by light, the colour products first, never past it, and only per-fragment shading uses it.
TEST(Specialisation, FlatCarriersStayWithinTheirBudget) {
    Scene s;
    s.lights = eight_lights();
    ShaderFeatures f = shader_features(s, ShaderMode::Specialised);
    const std::string uniforms = shader_defines(f);
    EXPECT_EQ(uniforms.find("FLAT_LIGHT_VARYINGS"), std::string::npos) << "no budget: no varyings";
    EXPECT_NE(uniforms.find("#define LIGHT_0_VALUES u_lights[0].position, u_lights[0].direction,"), std::string::npos)
        << uniforms;
    const auto flat_components = [](const std::string& d) {
        int n = 0;
        for (std::size_t at = d.find("FLAT_VARYING "); at != std::string::npos; at = d.find("FLAT_VARYING ", at + 1)) {
            n += d.compare(at + 13, 5, "float") == 0 ? 1 : d.compare(at + 13, 4, "vec2") == 0 ? 2 : 3;
        }
        return n;
    };
    for (const int budget : {1, 3, 9, 40, 96, 1000}) {
        f.flat_components = budget;
        const std::string d = shader_defines(f);
        EXPECT_LE(flat_components(d), budget) << d;
        EXPECT_GE(flat_components(d), std::min(budget, 12) - 2) << "the first light's fields fill what they can";
    }
    f.flat_components = 9;
    const std::string nine = shader_defines(f);
    EXPECT_NE(nine.find("FLAT_VARYING vec3 v_light_0_sd_md; FLAT_VARYING vec3 v_light_0_ss_ms; FLAT_VARYING vec3 "
                        "v_light_0_sa_ma;"),
              std::string::npos)
        << nine;
    EXPECT_NE(nine.find("#define FLAT_LIGHT_COPIES v_light_0_sd_md = u_lights[0].sd_md;"), std::string::npos) << nine;
    EXPECT_NE(nine.find("u_lights[0].direction, u_lights[0].falloff"), std::string::npos) << nine;
    EXPECT_NE(nine.find("v_light_0_sa_ma, v_light_0_sd_md, v_light_0_ss_ms\n"), std::string::npos) << nine;
    // Gouraud shades in the vertex shader: nothing to carry.
    f.frequency = ShadingFrequency::Vertex;
    EXPECT_EQ(shader_defines(f).find("FLAT_LIGHT_VARYINGS"), std::string::npos);
}

// Flat varyings carry the uniforms' floats unchanged: the same pixels, every type of light.
TEST(Specialisation, FlatCarriersDrawTheSamePixelsAsUniforms) {
    testing::gl_context();
    gl::PhongRenderer renderer;
    gl::RendererSeams seams(renderer);
    // What this driver takes (0 where the renderer keeps uniforms: no flat varyings to compare).
    const int room = seams.flat_budget();
    if (room < 20) GTEST_SKIP() << "this driver's programs use no flat varyings";
    std::vector<Scene> scenes;
    Scene eight;
    eight.lights = eight_lights();
    eight.material.emissive = glm::vec3(0.05f);
    scenes.push_back(eight);
    Scene rects;
    rects.lights = {rect({0.0f, 1.5f, 1.5f}, {1.0f, 0.0f, 0.0f}, {0.0f, 0.7f, -0.7f}, glm::vec3(1.5f)),
                    spot({0.3f, 0.2f, 3.0f}, glm::vec3(1.5f), 10.0f, 25.0f)};
    scenes.push_back(rects);
    Scene flat_shaded = eight;
    flat_shaded.quality.frequency = ShadingFrequency::Flat;
    scenes.push_back(flat_shaded);
    Scene exact = eight;
    exact.quality.exact_sphere = true;
    scenes.push_back(exact);
    // A texture: its uv shares the smooth varyings' two slots beside the whole room.
    Scene textured = eight;
    textured.material.diffuse_texture = "stripes";
    textured.material.texture_ambient = true;
    scenes.push_back(textured);
    Image stripes(8, 8);
    for (int y = 0; y < 8; ++y) {
        for (int x = 0; x < 8; ++x) {
            std::uint8_t* texel = stripes.at(x, y);
            texel[0] = x < 4 ? 255 : 90;
            texel[1] = 200;
            texel[2] = std::uint8_t(30 * y);
            texel[3] = 255;
        }
    }
    renderer.set_diffuse_texture(&stripes, "stripes");
    // 384x384: about 50 pixels a triangle, where the renderer uses flat varyings at all.
    gl::OffscreenTarget target(384, 384);
    for (const Scene& s : scenes) {
        SCOPED_TRACE(describe(shader_features(s, ShaderMode::Specialised)));
        seams.set_flat_budget(0);
        renderer.render(s, target);
        const Image uniforms = target.read_pixels();
        std::vector<int> budgets{20, std::min(96, room)};
        if (room > 96) budgets.push_back(room);  // the whole room (the exact sphere's less a slot)
        for (const int budget : budgets) {
            seams.set_flat_budget(budget);
            const int compiled = renderer.programs_compiled();
            renderer.render(s, target);
            // (The whole room may hold what 96 held already: the same program.)
            if (budget <= 96) {
                EXPECT_EQ(renderer.programs_compiled(), compiled + 1) << "budget " << budget << " drew no program of its own";
            }
            EXPECT_TRUE(target.read_pixels() == uniforms) << "budget " << budget;
            EXPECT_EQ(seams.flat_budget(), budget) << "a program did not link with budget " << budget;
        }
    }
    // Small triangles (96x96: 3 pixels each): uniforms whatever the budget.
    gl::OffscreenTarget small(kLightsSize, kLightsSize);
    seams.set_flat_budget(0);
    renderer.render(eight, small);
    seams.set_flat_budget(room);
    const int compiled = renderer.programs_compiled();
    renderer.render(eight, small);
    EXPECT_EQ(renderer.programs_compiled(), compiled);
}

TEST(Specialisation, ACoveringSampleOfFeatureSetsCompilesAndMatchesTheReference) {
    // Every list of up to three light types (1 + 3 + 9 + 27 = 40), each with a different mix of
    // terms, shading frequency, specular model and texture (none, on m_d, on m_d and m_a); then
    // the 16 term subsets on eight lights. The texture is one colour, so its mipmaps are its
    // base level and minified views compare exactly too.
    testing::gl_context();
    gl::PhongRenderer renderer;
    Image texture(4, 4);
    for (int i = 0; i < 16; ++i) {
        std::uint8_t* p = texture.at(i % 4, i / 4);
        p[0] = 200, p[1] = 150, p[2] = 90, p[3] = 255;
    }
    renderer.set_diffuse_texture(&texture, "one colour");
    const LightType types[] = {LightType::Directional, LightType::Point, LightType::Spot};
    const Light by_type[] = {directional({-1, 1, 1}), point({1.5f, 1.5f, 2.0f}, glm::vec3(1.2f)),
                             spot({0.3f, 0.2f, 3.0f}, glm::vec3(1.5f), 10.0f, 25.0f)};
    std::vector<Scene> scenes;
    int index = 0;
    for (int count = 0; count <= 3; ++count) {
        int combinations = 1;
        for (int i = 0; i < count; ++i) combinations *= 3;
        for (int c = 0; c < combinations; ++c, ++index) {
            Scene s;
            s.lights.clear();
            for (int i = 0, code = c; i < count; ++i, code /= 3) s.lights.push_back(by_type[int(types[code % 3])]);
            s.material.emissive = glm::vec3(0.05f);
            const int terms = (index * 7) % 16;
            s.terms = {(terms & 1) != 0, (terms & 2) != 0, (terms & 4) != 0, (terms & 8) != 0};
            s.quality.frequency = ShadingFrequency(index % 3);
            s.quality.specular = SpecularModel((index / 3) % 2);
            if (index % 3 != 2 || index % 5 == 0) {
                s.material.diffuse_texture = "one colour";
                s.material.texture_ambient = index % 2 == 0;
            }
            scenes.push_back(s);
        }
    }
    for (int terms = 0; terms < 16; ++terms) {
        Scene s;
        s.lights = eight_lights();
        s.material.emissive = glm::vec3(0.05f);
        s.terms = {(terms & 1) != 0, (terms & 2) != 0, (terms & 4) != 0, (terms & 8) != 0};
        scenes.push_back(s);
    }
    int worst = 0;
    for (const Scene& s : scenes) {
        SCOPED_TRACE(describe(shader_features(s, ShaderMode::Specialised)));
        const Comparison c = render_and_compare(renderer, s, nullptr, &texture);
        EXPECT_LE(c.interior.max_delta, 2) << c.summary();
        EXPECT_EQ(c.background.max_delta, 0) << c.summary();
        worst = std::max(worst, c.interior.max_delta);
    }
    std::cout << "[specialisation] " << scenes.size() << " scenes, " << renderer.programs_compiled()
              << " programs compiled, worst interior |delta| " << worst << std::endl;
}

TEST(ProgramCache, TogglingATermTwiceCompilesOnceAndTheCacheStaysBounded) {
    testing::gl_context();
    gl::PhongRenderer renderer;
    gl::OffscreenTarget target(16, 16);
    Scene s;
    renderer.render(s, target);
    const int before = renderer.programs_compiled();
    for (int i = 0; i < 2; ++i) {
        s.terms.specular = false;
        renderer.render(s, target);
        s.terms.specular = true;
        renderer.render(s, target);
    }
    EXPECT_EQ(renderer.programs_compiled(), before + 1);
    // Editing a value never compiles: only the feature set does.
    s.material.diffuse = {0.1f, 0.9f, 0.3f};
    s.lights[0].direction = {1, 0, 1};
    renderer.render(s, target);
    EXPECT_EQ(renderer.programs_compiled(), before + 1);
    // Many feature sets: the cache keeps at most kMaxPrograms.
    for (int n = 0; n <= kMaxLights; ++n) {
        for (LightType t : {LightType::Directional, LightType::Point, LightType::Spot}) {
            s.lights.assign(std::size_t(n), Light{});
            for (Light& l : s.lights) l.type = t;
            renderer.render(s, target);
            EXPECT_LE(renderer.programs_held(), gl::PhongRenderer::kMaxPrograms);
        }
    }
    // The generic mode: one program whatever the lights and terms.
    renderer.set_shader_mode(ShaderMode::Generic);
    renderer.render(s, target);
    const int generic = renderer.programs_compiled();
    s.lights = eight_lights();
    s.terms.ambient = false;
    renderer.render(s, target);
    EXPECT_EQ(renderer.programs_compiled(), generic);
}

TEST(ProgramCache, DeferredSpecialisationDrawsTheGenericProgramUntilBuilt) {
    testing::gl_context();
    gl::PhongRenderer renderer;
    renderer.set_defer_specialisation(true);
    Scene s;
    (void)renderer.render_image(s, kLightsSize, kLightsSize);  // render_image never defers
    EXPECT_FALSE(renderer.has_pending());
    s.lights = eight_lights();
    gl::OffscreenTarget target(kLightsSize, kLightsSize);
    const int compiled = renderer.programs_compiled();
    renderer.render(s, target);
    EXPECT_TRUE(renderer.last_draw_was_fallback());
    EXPECT_TRUE(renderer.has_pending());
    EXPECT_EQ(renderer.programs_compiled(), compiled) << "the edit itself compiles nothing";
    const Image fallback = target.read_pixels();
    renderer.build_pending();
    EXPECT_FALSE(renderer.has_pending());
    EXPECT_EQ(renderer.programs_compiled(), compiled + 1);
    renderer.render(s, target);
    EXPECT_FALSE(renderer.last_draw_was_fallback());
    const Comparison c = compare_images(target.read_pixels(), fallback,
                                        std::vector<PixelRegion>(std::size_t(kLightsSize) * kLightsSize, PixelRegion::Interior));
    EXPECT_LE(c.interior.max_delta, 1) << "the fallback is the same picture: " << c.summary();
}

TEST(ProgramCache, TheExactTorussGenericFallbackIsTheExactTorusToo) {
    // While its specialised program waits for an idle moment, the editor draws the generic one
    // with the same exact-shape feature: the same picture, not interpolated normals (at sh 2000
    // on L3, those are many levels off).
    testing::gl_context();
    Scene s;
    s.shape = Shape::Torus;
    s.tessellation = 3;
    s.quality.exact_torus = true;
    s.material.shininess = 2000.0f;
    s.transform.rotation_deg = {-40, 10, 0};
    gl::PhongRenderer renderer;
    const Image whole = renderer.render_image(s, kLightsSize, kLightsSize);  // never defers
    gl::PhongRenderer deferred;
    deferred.set_defer_specialisation(true);
    gl::OffscreenTarget target(kLightsSize, kLightsSize);
    deferred.render(s, target);
    EXPECT_TRUE(deferred.last_draw_was_fallback());
    const std::vector<PixelRegion> all(std::size_t(kLightsSize) * kLightsSize, PixelRegion::Interior);
    const Comparison c = compare_images(target.read_pixels(), whole, all);
    EXPECT_LE(c.interior.max_delta, 1) << "the fallback is the same picture: " << c.summary();
    Scene interpolated = s;
    interpolated.quality.exact_torus = false;
    const Comparison p = compare_images(renderer.render_image(interpolated, kLightsSize, kLightsSize), whole, all);
    EXPECT_GT(p.interior.max_delta, 5) << "interpolated normals would be told apart: " << p.summary();
}

TEST(ProgramCache, TheExactTeapotsEdgeProgramIsDeferredTooThenDrawn) {
    // The exact teapot draws its patches' edge quads with a second program (TEAPOT_CROSSING):
    // deferred, it waits for an idle moment as the first does, and once both are built the
    // picture is the one drawn without deferral.
    testing::gl_context();
    Scene s;
    s.shape = Shape::Teapot;
    s.tessellation = 4;
    s.quality.exact_teapot = true;
    s.material.shininess = 2000.0f;
    gl::PhongRenderer renderer;
    const Image whole = renderer.render_image(s, kLightsSize, kLightsSize);  // never defers
    gl::PhongRenderer deferred;
    deferred.set_defer_specialisation(true);
    gl::OffscreenTarget target(kLightsSize, kLightsSize);
    int idle_builds = 0;
    for (deferred.render(s, target); deferred.has_pending() && idle_builds < 4; deferred.render(s, target)) {
        deferred.build_pending();
        ++idle_builds;
    }
    EXPECT_FALSE(deferred.has_pending());
    EXPECT_EQ(idle_builds, 2) << "the specialised program, then its edge program";
    const Comparison c = compare_images(target.read_pixels(), whole,
                                        std::vector<PixelRegion>(std::size_t(kLightsSize) * kLightsSize, PixelRegion::Interior));
    EXPECT_EQ(c.interior.max_delta, 0) << c.summary();
}

TEST(LightValidation, RefusesWhatTheModelCannotDraw) {
    std::vector<Light> lights(1);
    lights[0].attenuation = {0.0f, 1.0f, 0.0f};
    EXPECT_EQ(error_message(validate_lights(lights)),
              "lights[0].attenuation: k_c (component [0]) must be at least 0.001, so 1 / (k_c + k_l d + k_q d^2) "
              "stays finite, got 0");
    lights[0] = Light{};
    lights[0].inner_deg = 30.0f;
    lights[0].outer_deg = 20.0f;
    EXPECT_EQ(error_message(validate_lights(lights)), "lights[0].inner_deg: must be at most outer_deg (20), got 30");
    lights[0] = Light{};
    lights[0].position = {2e4f, 0.0f, 0.0f};
    EXPECT_EQ(error_message(validate_lights(lights)),
              "lights[0].position: component [0] must be a number in [-10000, 10000], got 20000");
    lights.assign(9, Light{});
    EXPECT_EQ(error_message(validate_lights(lights)), "lights: at most 8 lights, got 9");
    Scene s;
    s.lights = eight_lights();
    EXPECT_TRUE(validate(s).ok());
}

}  // namespace
}  // namespace phonglab

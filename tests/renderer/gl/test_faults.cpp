// Faults in the GL layer: a shader variant that does not compile or link, a
// framebuffer GL cannot make at the size asked, a texture larger than GL takes. Each gives a
// message that says what and why, and what was there before survives: the picture in the
// target, the programs already built, the texture held, the target's size.
#include "tests/support/gl_test_support.hpp"

#include "renderer/gl/debug.hpp"
#include "renderer/gl/offscreen_target.hpp"
#include "renderer/gl/phong_renderer.hpp"
#include "renderer/gl/renderer_seams.hpp"
#include "renderer/gl/shader.hpp"

#include <glad/gl.h>
#include <gtest/gtest.h>

#include <string>

namespace phonglab {
namespace {

::testing::AssertionResult Contains(const std::string& text, const std::string& part) {
    if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << "\"" << part << "\" is not in:\n" << text;
}

// A scene whose feature set the default one does not share: an emissive term and two lights.
Scene other_scene() {
    Scene scene;
    scene.material.emissive = glm::vec3(0.1f, 0.05f, 0.0f);
    scene.lights.push_back(Light{});
    scene.lights.back().direction = glm::vec3(-1.0f, 0.5f, 1.0f);
    return scene;
}

// The hook of a future variant that does not compile: fragment shaders of two-light programs
// get an undeclared name after their #define lines.
void break_two_light_fragments(std::string& source, const std::string& stage) {
    if (!stage.ends_with(".frag") || source.find("#define LIGHT_COUNT 2\n") == std::string::npos) return;
    const std::size_t version_end = source.find('\n');
    source.insert(version_end + 1, "float injected = not_declared_here;\n");
}

std::string message_of(const std::function<void()>& f) {
    try {
        f();
    } catch (const gl::ShaderError& e) {
        return e.what();
    }
    return "(no ShaderError)";
}

TEST(GlFaults, AVariantThatDoesNotCompileSaysWhyWithItsSourceLineAndLeavesThePictureAlone) {
    testing::gl_context();
    gl::PhongRenderer renderer;
    const gl::OffscreenTarget target(48, 48);
    renderer.render(Scene{}, target);
    const Image before = target.read_pixels();
    const int compiled = renderer.programs_compiled();

    gl::RendererSeams(renderer).set_source_hook(break_two_light_fragments);
    const std::string message = message_of([&] { renderer.render(other_scene(), target); });
    // The variant by name, the driver's log line, and the generated line it points at.
    EXPECT_TRUE(Contains(message, "].frag: compilation failed"));
    EXPECT_TRUE(Contains(message, "not_declared_here"));
    EXPECT_TRUE(Contains(message, "2 | float injected = not_declared_here;"));
    EXPECT_EQ(target.read_pixels(), before) << "a draw that throws must not touch its target";
    EXPECT_NO_THROW(gl::check_errors("after the failed variant"));

    // Asked again, the same error, without compiling again.
    EXPECT_EQ(message_of([&] { renderer.render(other_scene(), target); }), message);
    EXPECT_EQ(renderer.programs_compiled(), compiled);

    // The programs built before still draw, and the same picture.
    renderer.render(Scene{}, target);
    EXPECT_EQ(target.read_pixels(), before);

    // Without the hook the variant builds, and draws what a fresh renderer draws.
    gl::RendererSeams(renderer).set_source_hook({});
    renderer.render(other_scene(), target);
    gl::PhongRenderer fresh;
    EXPECT_EQ(target.read_pixels(), fresh.render_image(other_scene(), 48, 48));
}

TEST(GlFaults, AVariantThatDoesNotLinkSaysSo) {
    testing::gl_context();
    gl::PhongRenderer renderer;
    // The fragment shader calls a function it only declares: it compiles, and fails to link.
    gl::RendererSeams(renderer).set_source_hook([](std::string& source, const std::string& stage) {
        if (!stage.ends_with(".frag") || source.find("#define LIGHT_COUNT 2\n") == std::string::npos) return;
        source.insert(source.find('\n') + 1, "float phonglab_declared_never_defined(float x);\n");
        const std::size_t main_at = source.rfind("void main()");
        ASSERT_NE(main_at, std::string::npos);
        const std::size_t body = source.find('{', main_at);
        source.insert(body + 1, "\n    if (phonglab_declared_never_defined(1.0) > 2.0) discard;\n");
    });
    const std::string message = message_of([&] { (void)renderer.render_image(other_scene(), 16, 16); });
    EXPECT_TRUE(Contains(message, "link failed"));
    EXPECT_TRUE(Contains(message, "phonglab_declared_never_defined"));
}

TEST(GlFaults, WithDeferralABrokenVariantStaysOnTheGenericProgramAndItsErrorComesOnce) {
    testing::gl_context();
    gl::PhongRenderer renderer;
    renderer.set_defer_specialisation(true);
    gl::RendererSeams(renderer).set_source_hook(break_two_light_fragments);
    const gl::OffscreenTarget target(48, 48);

    renderer.render(other_scene(), target);
    EXPECT_TRUE(renderer.last_draw_was_fallback());
    ASSERT_TRUE(renderer.has_pending());
    EXPECT_THROW(renderer.build_pending(), gl::ShaderError);
    EXPECT_FALSE(renderer.has_pending()) << "a failed build must not be tried again at every idle moment";

    // Drawn on by the generic program, never pending again.
    renderer.render(other_scene(), target);
    EXPECT_TRUE(renderer.last_draw_was_fallback());
    EXPECT_FALSE(renderer.has_pending());
    gl::PhongRenderer generic;
    generic.set_shader_mode(ShaderMode::Generic);
    EXPECT_EQ(target.read_pixels(), generic.render_image(other_scene(), 48, 48));
}

TEST(GlFaults, AFramebufferLargerThanGlTakesIsRefusedBeforeAnythingIsAllocated) {
    testing::gl_context();
    GLint max_renderbuffer = 0, max_texture = 0;
    glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_renderbuffer);
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max_texture);
    const int max_size = std::min(max_renderbuffer, max_texture);
    const std::string range = "this GL takes 1 to " + std::to_string(max_size) + " pixels a side";
    for (const auto& [w, h] : {std::pair{max_size + 1, 1}, std::pair{1, max_size + 1}, std::pair{100000, 100000},
                               std::pair{0, 16}, std::pair{16, -3}}) {
        try {
            const gl::OffscreenTarget target(w, h);
            ADD_FAILURE() << w << "x" << h << " was made";
        } catch (const gl::GlError& e) {
            EXPECT_TRUE(Contains(std::string(e.what()), "cannot make a " + std::to_string(w) + "x" + std::to_string(h) +
                                                         " framebuffer: " + range));
        }
    }
    EXPECT_NO_THROW(gl::check_errors("after the refused sizes"));

    // A target asked to grow past the limit keeps its size, its GL names and what it can draw.
    gl::PhongRenderer renderer;
    gl::OffscreenTarget target(40, 30);
    const GLuint texture = target.colour_texture();
    EXPECT_THROW(target.resize(max_size + 1, 30), gl::GlError);
    EXPECT_EQ(target.width(), 40);
    EXPECT_EQ(target.height(), 30);
    EXPECT_EQ(target.colour_texture(), texture);
    renderer.render(Scene{}, target);
    EXPECT_EQ(target.read_pixels(), renderer.render_image(Scene{}, 40, 30));
}

TEST(GlFaults, ATextureLargerThanGlTakesIsRefusedAndTheOneHeldStays) {
    testing::gl_context();
    GLint max_texture = 0;
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max_texture);
    gl::PhongRenderer renderer;
    Image checker(4, 4);
    for (int y = 0; y < 4; ++y) {
        for (int x = 0; x < 4; ++x) {
            std::uint8_t* p = checker.at(x, y);
            p[0] = p[1] = p[2] = (x + y) % 2 ? 255 : 40;
            p[3] = 255;
        }
    }
    Scene scene;
    scene.material.diffuse_texture = "checker";
    renderer.set_diffuse_texture(&checker, "checker.png");
    const Image before = renderer.render_image(scene, 32, 32);

    const Image too_wide(max_texture + 1, 1);  // a row: small in memory, too wide for GL
    try {
        renderer.set_diffuse_texture(&too_wide, "wide.png");
        ADD_FAILURE() << "a texture of " << too_wide.width << "x1 was taken";
    } catch (const gl::GlError& e) {
        EXPECT_TRUE(Contains(std::string(e.what()),
                    "the diffuse texture wide.png is " + std::to_string(max_texture + 1) +
                              "x1: this GL takes textures of 1 to " + std::to_string(max_texture) + " pixels a side"));
    }
    EXPECT_TRUE(renderer.has_diffuse_texture());
    EXPECT_EQ(renderer.diffuse_texture_key(), "checker.png");
    EXPECT_EQ(renderer.render_image(scene, 32, 32), before);
    EXPECT_NO_THROW(gl::check_errors("after the refused texture"));
}

TEST(GlFaults, RenderImageKeepsDeferralOnAfterAFailure) {
    testing::gl_context();
    gl::PhongRenderer renderer;
    renderer.set_defer_specialisation(true);
    gl::RendererSeams(renderer).set_source_hook(break_two_light_fragments);
    EXPECT_THROW((void)renderer.render_image(other_scene(), 16, 16), gl::ShaderError);
    // Still deferring: a new feature set is drawn by the generic program.
    Scene three = other_scene();
    three.lights.push_back(Light{});
    const gl::OffscreenTarget target(16, 16);
    renderer.render(three, target);
    EXPECT_TRUE(renderer.last_draw_was_fallback());
}

}  // namespace
}  // namespace phonglab

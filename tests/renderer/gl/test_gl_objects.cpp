// GL classes: move-only handles, error and shader-log surfacing, readback orientation.
#include "tests/support/gl_test_support.hpp"

#include "renderer/gl/debug.hpp"
#include "renderer/gl/handles.hpp"
#include "renderer/gl/offscreen_target.hpp"
#include "renderer/gl/phong_renderer.hpp"
#include "renderer/gl/renderer_seams.hpp"
#include "renderer/gl/shader.hpp"

#include <glad/gl.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <type_traits>

namespace phonglab {
namespace {

static_assert(!std::is_copy_constructible_v<gl::Buffer>);
static_assert(!std::is_copy_assignable_v<gl::Program>);
static_assert(std::is_nothrow_move_constructible_v<gl::Framebuffer>);
static_assert(std::is_nothrow_move_assignable_v<gl::Texture>);
static_assert(!std::is_copy_constructible_v<gl::OffscreenTarget>);

TEST(GlContext, IsCoreProfile33OrHigher) {
    const gl::ContextInfo& info = testing::gl_context();
    EXPECT_TRUE(info.major > 3 || (info.major == 3 && info.minor >= 3)) << info.version;
    GLint mask = 0;
    glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &mask);
    EXPECT_TRUE(mask & GL_CONTEXT_CORE_PROFILE_BIT);
    std::cout << "[gl] " << info.renderer << " | " << info.version << std::endl;
}

TEST(GlHandles, MoveTransfersOwnershipAndReleaseHandsOut) {
    testing::gl_context();
    gl::Buffer a = gl::make_buffer();
    const GLuint id = a.id();
    ASSERT_NE(id, 0u);
    gl::Buffer b = std::move(a);
    EXPECT_EQ(a.id(), 0u);  // NOLINT(bugprone-use-after-move): the moved-from state is the point
    EXPECT_EQ(b.id(), id);
    glBindBuffer(GL_ARRAY_BUFFER, b.id());
    EXPECT_TRUE(glIsBuffer(id));
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    b.reset();
    EXPECT_FALSE(glIsBuffer(id));
    gl::Texture t = gl::make_texture();
    const GLuint raw = t.release();
    EXPECT_EQ(t.id(), 0u);
    glDeleteTextures(1, &raw);
}

TEST(GlErrors, CheckErrorsNamesTheErrorAndTheDebugMessage) {
    const gl::ContextInfo& info = testing::gl_context();
    gl::take_debug_messages();
    glEnable(0x1234);  // not a capability
    try {
        gl::check_errors("deliberate");
        FAIL() << "no error reported";
    } catch (const gl::GlError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("deliberate: GL_INVALID_ENUM"), std::string::npos) << what;
        if (info.khr_debug) {
            EXPECT_NE(what.find("GL debug"), std::string::npos) << what;
        }
    }
    EXPECT_NO_THROW(gl::check_errors("clean"));
}

TEST(GlShader, CompileErrorCarriesTheDriverLogWithTheLine) {
    testing::gl_context();
    const std::string source =
        "#version 330 core\n"
        "out vec4 colour;\n"
        "void main() {\n"
        "    colour = vec4(undeclared_thing, 1.0);\n"
        "}\n";
    try {
        (void)gl::compile_shader(GL_FRAGMENT_SHADER, source, "broken.frag");
        FAIL() << "the broken shader compiled";
    } catch (const gl::ShaderError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("broken.frag: compilation failed"), std::string::npos) << what;
        EXPECT_NE(what.find("undeclared_thing"), std::string::npos) << what;
        EXPECT_NE(what.find("4 |     colour = vec4(undeclared_thing, 1.0);"), std::string::npos) << what;
    }
}

TEST(GlShader, AnnotatesMesaAndOtherLogFormats) {
    const std::string source = "a\nb\nthird line\n";
    EXPECT_NE(gl::annotate_log("0:3(7): error: x", source, "s").find("3 | third line"), std::string::npos);
    EXPECT_NE(gl::annotate_log("0(2) : error C0000: y", source, "s").find("2 | b"), std::string::npos);
}

TEST(OffscreenTarget, ReadbackIsTopDown) {
    testing::gl_context();
    const gl::OffscreenTarget target(8, 6);
    target.bind();
    glDisable(GL_SCISSOR_TEST);
    glClearColor(0, 0, 1, 1);  // blue everywhere...
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_SCISSOR_TEST);
    glScissor(0, 3, 8, 3);  // ...and red over GL rows 3-5, the top half of the picture
    glClearColor(1, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    const Image image = target.read_pixels();
    EXPECT_EQ(image.at(0, 0)[0], 255);
    EXPECT_EQ(image.at(0, 0)[2], 0);
    EXPECT_EQ(image.at(7, 5)[0], 0);
    EXPECT_EQ(image.at(7, 5)[2], 255);
}

TEST(OffscreenTarget, RefusesImpossibleSizes) {
    testing::gl_context();
    EXPECT_THROW(gl::OffscreenTarget(0, 10), gl::GlError);
    EXPECT_THROW(gl::OffscreenTarget(10, 1 << 20), gl::GlError);
}

TEST(PhongRenderer, SameSceneTwiceGivesTheSameBytes) {
    testing::gl_context();
    gl::PhongRenderer renderer;
    Scene scene;
    const Image first = renderer.render_image(scene, 64, 48);
    const Image second = renderer.render_image(scene, 64, 48);
    EXPECT_EQ(first, second);
    gl::PhongRenderer another;
    EXPECT_EQ(another.render_image(scene, 64, 48), first);
}

// The bench's textbook baseline is a real Phong shader: at the default scene's moderate
// shininess it draws the model's picture within 2 levels, on the same triangles, and it differs
// from the constant-colour baseline; both leave the renderer drawing the model after.
TEST(PhongRenderer, TheTextbookBaselineDrawsThePhongPicture) {
    testing::gl_context();
    gl::PhongRenderer renderer;
    Scene scene;
    const gl::OffscreenTarget target(96, 72);
    renderer.render(scene, target);
    const Image model = target.read_pixels();
    gl::RendererSeams(renderer).render_textbook(scene, target);
    const Image textbook = target.read_pixels();
    gl::RendererSeams(renderer).render_baseline(scene, target);
    const Image constant = target.read_pixels();
    int worst = 0;
    for (std::size_t i = 0; i < model.pixels.size(); ++i) {
        worst = std::max(worst, std::abs(int(model.pixels[i]) - int(textbook.pixels[i])));
    }
    EXPECT_LE(worst, 2);
    EXPECT_NE(textbook, constant);
    EXPECT_EQ(renderer.render_image(scene, 96, 72), model);
}

}  // namespace
}  // namespace phonglab

// The GLSL an export writes compiles as it stands in a real shader.
#include "presets/preset_export.hpp"

namespace phonglab {
namespace {

TEST(GlslExport, SnippetCompilesInAFragmentShader) {
    testing::gl_context();
    Material m;
    m.emissive = {0.25f, 0.0f, 1.5f};
    const std::string snippet = export_glsl("test material", m).text;
    const std::string source = "#version 330 core\n" + snippet +
                               "out vec4 colour;\n"
                               "void main() { colour = vec4(test_material.diffuse * test_material.shininess, 1.0); }\n";
    EXPECT_NO_THROW((void)gl::compile_shader(GL_FRAGMENT_SHADER, source, "export.frag"));
}

}  // namespace
}  // namespace phonglab

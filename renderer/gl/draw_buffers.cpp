#include "renderer/gl/draw_buffers.hpp"

#include "renderer/gl/debug.hpp"
#include "renderer/gl/phong_renderer.hpp"
#include "renderer/gl/shader.hpp"

#include "phonglab_shaders.hpp"

#include <algorithm>
#include <string>

namespace phonglab::gl {

DrawBuffers::DrawBuffers() : empty_vertex_array_(make_vertex_array()) {}

void DrawBuffers::build_tone_map() {
    if (tonemap_.id() != 0) return;
    // The tone-mapping pass maps any picture: its output mapping comes from uniforms.
    const std::string prefix = "#version 330 core\n#define GENERIC_SHADER\n" + shader_library();
    const Shader vertex = compile_shader(
        GL_VERTEX_SHADER, prefix + std::string(phonglab_shaders::tonemap_vert), "tonemap.vert");
    const Shader fragment = compile_shader(
        GL_FRAGMENT_SHADER, prefix + std::string(phonglab_shaders::tonemap_frag), "tonemap.frag");
    tonemap_ = link_program(vertex, fragment, "tonemap");
    check_errors("PhongRenderer: building the tone-mapping program");
}

DrawBuffers::Pass DrawBuffers::bind(const OffscreenTarget& target, int samples, bool linear) {
    // The tone-mapping program before anything is drawn: one that does not build throws with
    // the target untouched.
    if (linear) build_tone_map();
    Pass pass;
    pass.multisampled = samples > 1;
    pass.linear = linear;
    pass.resolve_into =
        linear ? float_target(target.width(), target.height()) : target.framebuffer();
    if (pass.multisampled) {
        glBindFramebuffer(GL_FRAMEBUFFER,
                          multisample_target(target.width(), target.height(), samples,
                                             linear ? GL_RGBA16F : GL_RGBA8));
    } else {
        glBindFramebuffer(GL_FRAMEBUFFER, pass.resolve_into);
    }
    return pass;
}

void DrawBuffers::finish(const Pass& pass, const OffscreenTarget& target,
                         const OutputSettings& output) {
    if (pass.multisampled) {
        // Resolve: the samples of each pixel averaged into the picture (RGBA8 or RGBA16F).
        glBindFramebuffer(GL_READ_FRAMEBUFFER, multisample_->framebuffer.id());
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, pass.resolve_into);
        glBlitFramebuffer(0, 0, target.width(), target.height(), 0, 0, target.width(),
                          target.height(), GL_COLOR_BUFFER_BIT, GL_NEAREST);
    }
    if (pass.linear) tone_map(target, output);
}

void DrawBuffers::tone_map(const OffscreenTarget& target, const OutputSettings& output) {
    // The output mapping, from the linear RGBA16F picture into the RGBA8 target.
    target.bind();
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_MULTISAMPLE);
    glUseProgram(tonemap_.id());
    glUniform1i(glGetUniformLocation(tonemap_.id(), "u_tone_map"),
                output.tone_map == ToneMap::Reinhard ? 1 : 0);
    glUniform1i(glGetUniformLocation(tonemap_.id(), "u_encoding"),
                output.encoding == Encoding::Srgb ? 1 : 0);
    glUniform1i(glGetUniformLocation(tonemap_.id(), "u_linear"), 0);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, float_buffer_->colour.id());
    glBindVertexArray(empty_vertex_array_.id());
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindVertexArray(0);
    glBindTexture(GL_TEXTURE_2D, 0);
    glUseProgram(0);
}

GLuint DrawBuffers::float_target(int width, int height) {
    if (!float_buffer_ || float_buffer_->width != width || float_buffer_->height != height) {
        FloatBuffer f{width, height, make_framebuffer(), make_texture(), make_renderbuffer()};
        glBindTexture(GL_TEXTURE_2D, f.colour.id());
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA16F, width, height, 0, GL_RGBA, GL_FLOAT, nullptr);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        glBindTexture(GL_TEXTURE_2D, 0);
        glBindRenderbuffer(GL_RENDERBUFFER, f.depth.id());
        glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width, height);
        glBindRenderbuffer(GL_RENDERBUFFER, 0);
        glBindFramebuffer(GL_FRAMEBUFFER, f.framebuffer.id());
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, f.colour.id(),
                               0);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER,
                                  f.depth.id());
        const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        check_errors("PhongRenderer: RGBA16F buffer");
        if (status != GL_FRAMEBUFFER_COMPLETE) {
            throw GlError("PhongRenderer: RGBA16F framebuffer incomplete");
        }
        float_buffer_.emplace(std::move(f));
    }
    return float_buffer_->framebuffer.id();
}

GLuint DrawBuffers::multisample_target(int width, int height, int samples, GLenum format) {
    GLint max_samples = 1;
    glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
    samples = std::min(samples, int(max_samples));
    if (!multisample_ || multisample_->width != width || multisample_->height != height ||
        multisample_->samples != samples || multisample_->format != format) {
        Multisample m{width, height, samples, format,
                      make_framebuffer(), make_renderbuffer(), make_renderbuffer()};
        glBindRenderbuffer(GL_RENDERBUFFER, m.colour.id());
        glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, format, width, height);
        glBindRenderbuffer(GL_RENDERBUFFER, m.depth.id());
        glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH_COMPONENT24, width,
                                         height);
        glBindRenderbuffer(GL_RENDERBUFFER, 0);
        glBindFramebuffer(GL_FRAMEBUFFER, m.framebuffer.id());
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                                  m.colour.id());
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER,
                                  m.depth.id());
        const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        check_errors("PhongRenderer: multisample buffers");
        if (status != GL_FRAMEBUFFER_COMPLETE) {
            throw GlError("PhongRenderer: multisample framebuffer incomplete");
        }
        multisample_.emplace(std::move(m));
    }
    return multisample_->framebuffer.id();
}

}  // namespace phonglab::gl

// Where PhongRenderer draws before the picture reaches its target: multisampled buffers (MSAA
// modes), resolved afterwards, and the RGBA16F picture of float_target modes with the pass that
// maps it into the target (tone map and encoding, by uniforms). Each kept, and made again when
// the size, sample count or format changes.
#pragma once

#include "renderer/gl/handles.hpp"
#include "renderer/gl/offscreen_target.hpp"
#include "core/scene/scene.hpp"

#include <optional>

namespace phonglab::gl {

class DrawBuffers {
public:
    // Needs a current GL 3.3 context. The tone-mapping program is built at the first linear
    // (RGBA16F) pass: compiling it (the whole shader library) took 18-20 ms of every one-shot
    // render on llvmpipe, for pictures that mostly never tone map in a second pass.
    DrawBuffers();

    // One draw's way to its target.
    struct Pass {
        GLuint resolve_into = 0;  // the target's framebuffer, or the RGBA16F buffer's
        bool multisampled = false;
        bool linear = false;
    };
    // Binds the framebuffer a draw into `target` goes to: the target, or the RGBA16F buffer
    // (`linear`), or multisampled buffers (`samples` > 1, capped at GL_MAX_SAMPLES) of either
    // format. Throws GlError when a buffer cannot be made.
    Pass bind(const OffscreenTarget& target, int samples, bool linear);
    // After the draw: the samples resolved, and a linear picture mapped into the target by
    // `output`. Leaves framebuffers bound: the caller binds 0 after.
    void finish(const Pass& pass, const OffscreenTarget& target, const OutputSettings& output);

private:
    GLuint multisample_target(int width, int height, int samples, GLenum format);
    GLuint float_target(int width, int height);
    void tone_map(const OffscreenTarget& target, const OutputSettings& output);
    // Builds tonemap_ unless it is built; throws ShaderError if it does not compile.
    void build_tone_map();

    struct Multisample {
        int width = 0, height = 0, samples = 0;
        GLenum format = 0;
        Framebuffer framebuffer;
        Renderbuffer colour, depth;
    };
    std::optional<Multisample> multisample_;
    struct FloatBuffer {
        int width = 0, height = 0;
        Framebuffer framebuffer;
        Texture colour;
        Renderbuffer depth;
    };
    std::optional<FloatBuffer> float_buffer_;
    VertexArray empty_vertex_array_;
    Program tonemap_;
};

}  // namespace phonglab::gl

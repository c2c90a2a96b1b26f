// An offscreen framebuffer: RGBA8 colour and 24-bit depth renderbuffers. What the preview and
// `phonglab render` draw into, whatever the window or headless context offers.
#pragma once

#include "renderer/gl/handles.hpp"
#include "renderer/image.hpp"

namespace phonglab::gl {

class OffscreenTarget {
public:
    // Throws GlError when the framebuffer is incomplete or the size is out of the driver's range.
    OffscreenTarget(int width, int height);

    int width() const { return width_; }
    int height() const { return height_; }
    GLuint framebuffer() const { return framebuffer_.id(); }

    // Binds the framebuffer and sets the viewport to the whole target.
    void bind() const;
    // Reads the colour buffer back in top-down row order (GL's rows are bottom-up).
    Image read_pixels() const;

private:
    int width_;
    int height_;
    Framebuffer framebuffer_;
    Renderbuffer colour_;
    Renderbuffer depth_;
};

}  // namespace phonglab::gl

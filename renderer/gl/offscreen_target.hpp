// An offscreen framebuffer: an RGBA8 colour texture (the editor shows it as an image) and a
// 24-bit depth renderbuffer. What the preview and
// `phonglab render` draw into, whatever the window or headless context offers.
#pragma once

#include "renderer/gl/handles.hpp"
#include "core/imaging/image.hpp"

namespace phonglab::gl {

class OffscreenTarget {
public:
    // Throws GlError when the framebuffer is incomplete or the size is out of the driver's range.
    OffscreenTarget(int width, int height);

    int width() const { return width_; }
    int height() const { return height_; }
    GLuint framebuffer() const { return framebuffer_.id(); }
    GLuint colour_texture() const { return colour_.id(); }

    // Reallocates the buffers at a new size, keeping the same GL names (so a texture id handed
    // to the UI stays valid). Contents are undefined until the next draw.
    void resize(int width, int height);

    // Binds the framebuffer and sets the viewport to the whole target.
    void bind() const;
    // Reads the colour buffer back in top-down row order (GL's rows are bottom-up).
    Image read_pixels() const;

private:
    void allocate(int width, int height);

    int width_;
    int height_;
    Framebuffer framebuffer_;
    Texture colour_;
    Renderbuffer depth_;
};

}  // namespace phonglab::gl

#include "renderer/gl/offscreen_target.hpp"

#include "renderer/gl/debug.hpp"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <string>

namespace phonglab::gl {

OffscreenTarget::OffscreenTarget(int width, int height)
    : width_(width), height_(height), framebuffer_(make_framebuffer()),
      colour_(make_texture()), depth_(make_renderbuffer()) {
    allocate(width, height);
}

void OffscreenTarget::resize(int width, int height) {
    if (width == width_ && height == height_) return;
    const int old_width = width_, old_height = height_;
    try {
        allocate(width, height);
    } catch (const GlError&) {
        // GL refused the storage after the size checks passed (out of memory): the old size
        // again, so that the target stays usable at the size it had.
        if (old_width > 0 && old_height > 0) {
            while (glGetError() != GL_NO_ERROR) {
            }
            allocate(old_width, old_height);
        }
        throw;
    }
}

void OffscreenTarget::allocate(int width, int height) {
    // Checked before anything is allocated: a refused size leaves the target as it was.
    GLint max_renderbuffer = 0, max_texture = 0;
    glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_renderbuffer);
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max_texture);
    const GLint max_size = std::min(max_renderbuffer, max_texture);
    if (width <= 0 || height <= 0 || width > max_size || height > max_size) {
        throw GlError("cannot make a " + std::to_string(width) + "x" + std::to_string(height) +
                      " framebuffer: this GL takes 1 to " + std::to_string(max_size) + " pixels a side");
    }
    glBindTexture(GL_TEXTURE_2D, colour_.id());
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glBindTexture(GL_TEXTURE_2D, 0);
    glBindRenderbuffer(GL_RENDERBUFFER, depth_.id());
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width, height);
    glBindRenderbuffer(GL_RENDERBUFFER, 0);
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_.id());
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, colour_.id(), 0);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_.id());
    const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    const std::string what = "making a " + std::to_string(width) + "x" + std::to_string(height) + " framebuffer";
    check_errors(what.c_str());
    if (status != GL_FRAMEBUFFER_COMPLETE) {
        char hex[16];
        std::snprintf(hex, sizeof hex, "0x%04x", status);
        throw GlError(what + ": the framebuffer is incomplete (status " + hex + ")");
    }
    width_ = width;
    height_ = height;
}

void OffscreenTarget::bind() const {
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_.id());
    glViewport(0, 0, width_, height_);
}

Image OffscreenTarget::read_pixels() const {
    Image image(width_, height_);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer_.id());
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glPixelStorei(GL_PACK_ROW_LENGTH, 0);
    glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, image.pixels.data());
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    check_errors("OffscreenTarget::read_pixels");
    flip_rows(image);  // GL row 0 is the bottom of the picture; Image row 0 is the top.
    return image;
}

}  // namespace phonglab::gl

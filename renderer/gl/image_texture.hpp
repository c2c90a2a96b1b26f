// Uploading an Image into a GL texture, for showing a picture (a loaded screenshot, a heat map)
// the way a render target shows.
#pragma once

#include "core/imaging/image.hpp"
#include "renderer/gl/handles.hpp"

namespace phonglab::gl {

// Uploads `image` (top row first) into `texture` as RGBA8 with nearest filtering; bottom_up
// stores it as GL renders do (row 0 at the bottom), so it draws like a render target. Throws
// GlError("<where>: ...") when GL refuses it.
void upload_image(const Texture& texture, const Image& image, bool bottom_up, const char* where);

}  // namespace phonglab::gl

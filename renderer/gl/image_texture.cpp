#include "renderer/gl/image_texture.hpp"

#include "renderer/gl/debug.hpp"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace phonglab::gl {

void upload_image(const Texture& texture, const Image& image, bool bottom_up, const char* where) {
    std::vector<std::uint8_t> rows(image.pixels);
    if (bottom_up) flip_rows(rows, image.width, image.height);
    glBindTexture(GL_TEXTURE_2D, texture.id());
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, image.width, image.height, 0, GL_RGBA,
                 GL_UNSIGNED_BYTE, rows.data());
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glBindTexture(GL_TEXTURE_2D, 0);
    check_errors(where);
}

}  // namespace phonglab::gl

#include "renderer/gl/image_texture.hpp"

#include "renderer/gl/debug.hpp"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace phonglab::gl {

void upload_image(const Texture& texture, const Image& image, bool bottom_up, const char* where) {
    std::vector<std::uint8_t> rows(image.pixels.size());
    const std::size_t row = std::size_t(image.width) * 4;
    for (int y = 0; y < image.height; ++y) {
        const int source = bottom_up ? image.height - 1 - y : y;
        std::copy_n(image.pixels.begin() + std::ptrdiff_t(std::size_t(source) * row), row,
                    rows.begin() + std::ptrdiff_t(std::size_t(y) * row));
    }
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

// 8-bit RGBA images in top-down row order (row 0 is the top of the picture).
#pragma once

#include <cstdint>
#include <vector>

namespace phonglab {

struct Image {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> pixels;  // width * height * 4 bytes, RGBA, rows top-down

    Image() = default;
    Image(int w, int h) : width(w), height(h), pixels(static_cast<std::size_t>(w) * h * 4, 0) {}

    std::uint8_t* at(int x, int y) { return &pixels[(static_cast<std::size_t>(y) * width + x) * 4]; }
    const std::uint8_t* at(int x, int y) const {
        return &pixels[(static_cast<std::size_t>(y) * width + x) * 4];
    }
    friend bool operator==(const Image&, const Image&) = default;
};

}  // namespace phonglab

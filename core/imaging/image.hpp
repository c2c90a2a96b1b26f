// 8-bit RGBA images in top-down row order (row 0 is the top of the picture).
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace phonglab {

struct Image {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> pixels;  // width * height * 4 bytes, RGBA, rows top-down

    // At most kMaxPixels (16384 x 16384, 1 GiB), so width * height * 4 cannot overflow;
    // a negative side or more pixels throws std::length_error before anything is allocated.
    static constexpr std::size_t kMaxPixels = std::size_t{1} << 28U;
    Image() = default;
    Image(int w, int h) : width(w), height(h), pixels(checked_bytes(w, h), 0) {}

    std::uint8_t* at(int x, int y) { return &pixels[(static_cast<std::size_t>(y) * width + x) * 4]; }
    const std::uint8_t* at(int x, int y) const {
        return &pixels[(static_cast<std::size_t>(y) * width + x) * 4];
    }
    friend bool operator==(const Image&, const Image&) = default;

private:
    static std::size_t checked_bytes(int w, int h) {
        if (w < 0 || h < 0 || (w > 0 && std::size_t(h) > kMaxPixels / std::size_t(w))) {
            throw std::length_error("an image of " + std::to_string(w) + "x" + std::to_string(h) +
                                    " pixels: phonglab handles at most " + std::to_string(kMaxPixels) +
                                    " (16384 x 16384)");
        }
        return std::size_t(w) * std::size_t(h) * 4;
    }
};

// Reverses the order of the rows of a `width` x `height` RGBA buffer (width * height * 4 bytes)
// in place: top-row-first (Image's order) becomes bottom-up (GL's: row 0 at the bottom of the
// picture), and back.
inline void flip_rows(std::span<std::uint8_t> pixels, int width, int height) {
    const std::size_t row = static_cast<std::size_t>(width) * 4;
    for (int top = 0, bottom = height - 1; top < bottom; ++top, --bottom) {
        const auto first = pixels.begin() + static_cast<std::ptrdiff_t>(std::size_t(top) * row);
        std::swap_ranges(first, first + static_cast<std::ptrdiff_t>(row),
                         pixels.begin() + static_cast<std::ptrdiff_t>(std::size_t(bottom) * row));
    }
}
inline void flip_rows(Image& image) { flip_rows(image.pixels, image.width, image.height); }

}  // namespace phonglab

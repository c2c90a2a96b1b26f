// Images for tests: a picture of one colour, and PNG files read and written where a failure
// ends the test.
#pragma once

#include "core/imaging/image.hpp"
#include "core/imaging/png_io.hpp"

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace phonglab::testing {

// A w x h picture whose every pixel is (r, g, b, a).
inline Image solid_image(int w, int h, std::uint8_t r, std::uint8_t g, std::uint8_t b,
                         std::uint8_t a = 255) {
    Image image(w, h);
    for (std::size_t i = 0; i < image.pixels.size(); i += 4) {
        image.pixels[i] = r;
        image.pixels[i + 1] = g;
        image.pixels[i + 2] = b;
        image.pixels[i + 3] = a;
    }
    return image;
}

// read_png() and write_png() for a test that needs them to succeed: a failure throws
// std::runtime_error with the Error's message, which fails the test and shows why.
inline Image must_read_png(const std::filesystem::path& path, PngText* text = nullptr,
                           std::vector<std::string>* dropped_text = nullptr) {
    Result<Image> read = read_png(path, text, dropped_text);
    if (!read) throw std::runtime_error(read.error().message);
    return std::move(read).value();
}

inline void must_write_png(const std::filesystem::path& path, const Image& image,
                           const PngText& text = {}) {
    const Status written = write_png(path, image, text);
    if (!written) throw std::runtime_error(written.error().message);
}

}  // namespace phonglab::testing

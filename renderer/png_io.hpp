// PNG files through libpng. Writing is atomic: the picture goes to a temporary file beside the
// target, is flushed, then renamed over it, so a failure never leaves a partial file and never
// touches an existing one.
#pragma once

#include "renderer/image.hpp"

#include <filesystem>
#include <map>
#include <stdexcept>
#include <string>

namespace phonglab {

struct PngError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

using PngText = std::map<std::string, std::string>;  // tEXt/iTXt chunks, keyword -> text

// Throws PngError with a message naming the path and the cause.
void write_png(const std::filesystem::path& path, const Image& image, const PngText& text = {});
// The widest and tallest PNG read_png() takes (16384 x 16384 x 4 bytes = 1 GiB; the GL here
// draws at most 16384 a side, and `render --size` at most 8192).
inline constexpr int kMaxPngSide = 16384;

// Reads any PNG libpng understands, converted to 8-bit RGBA. Throws PngError naming the path,
// for a size over kMaxPngSide before anything is allocated.
Image read_png(const std::filesystem::path& path, PngText* text = nullptr);

}  // namespace phonglab

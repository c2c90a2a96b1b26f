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
// Reads any PNG libpng understands, converted to 8-bit RGBA. Throws PngError naming the path.
Image read_png(const std::filesystem::path& path, PngText* text = nullptr);

}  // namespace phonglab

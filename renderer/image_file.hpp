// Picture files for textures (PNG, JPEG, BMP, TGA and whatever else stb_image decodes) read
// into 8-bit RGBA, row 0 the top of the picture. GL-free: uploading, flipping for GL's
// bottom-up rows and mipmapping are the renderer's business.
#pragma once

#include "renderer/image.hpp"

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>

namespace phonglab {

inline constexpr int kMaxImageFileSide = 8192;
// Bigger than any file a kMaxImageFileSide-square picture needs in the formats above (an
// uncompressed 8192 x 8192 RGBA BMP or TGA is 256 MiB); also stops reading endless files.
inline constexpr std::size_t kMaxImageFileBytes = std::size_t{512} << 20U;

struct ImageFileResult {
    std::optional<Image> image;  // set exactly when the file loaded
    std::string error;           // empty on success; else "<path>: <what>"
};

// Reads and decodes the whole file. Errors, each "<path>: <what>":
//   "is a directory", "cannot open: <strerror>", "cannot read: <strerror>", "is empty",
//   "is too large: more than 512 MiB" (the file),
//   "not an image stb_image can read: <stbi_failure_reason()>",
//   "is too large: <W>x<H> (at most 8192 a side)" (the picture).
ImageFileResult load_image_file(const std::filesystem::path& path);

}  // namespace phonglab

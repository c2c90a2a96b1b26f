// Picture files for textures (PNG, JPEG, BMP, TGA and whatever else stb_image decodes) read
// into 8-bit RGBA, row 0 the top of the picture. GL-free: uploading, flipping for GL's
// bottom-up rows and mipmapping are the renderer's business.
#pragma once

#include "core/imaging/image.hpp"
#include "core/support/result.hpp"

#include <cstddef>
#include <filesystem>

namespace phonglab {

inline constexpr int kMaxImageFileSide = 8192;
// Bigger than any file a kMaxImageFileSide-square picture needs in the formats above (an
// uncompressed 8192 x 8192 RGBA BMP or TGA is 256 MiB). A bigger file is refused by its size,
// before a byte of it is read.
inline constexpr std::size_t kMaxImageFileBytes = std::size_t{512} << 20U;

// Opens the file through InputFile (core/support/file_read.hpp), reads it whole and decodes it.
// Errors, each "<path>: <what>", the path printable_field()ed:
//   "cannot open: <strerror>", "is a directory",
//   "is a FIFO (named pipe), not a regular file" (and the like for devices and sockets: refused
//   at once, without waiting for a writer or reading the device),
//   "the file is <N> bytes, over the 536870912-byte limit for textures" (by the file's size,
//   before reading), "read error: <strerror>", "is empty",
//   "not an image stb_image can read: <stbi_failure_reason()>",
//   "is too large: <W>x<H> (at most 8192 a side)" (the picture, from its header, before it is
//   decoded),
//   "truncated or corrupt: a <W>x<H> <format> needs at least <N> bytes, the file has <M>" (the
//   header claims more than a file of this size can hold in its format: uncompressed BMP and
//   TGA pixels in full, RLE TGA at 128 pixels a packet, PNG at deflate's best ratio, a bound
//   no valid JPEG or GIF goes under; before the picture is allocated).
Result<Image> load_image_file(const std::filesystem::path& path);

}  // namespace phonglab

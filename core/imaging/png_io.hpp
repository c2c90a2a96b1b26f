// PNG files through libpng. Writing is atomic: the picture goes to a temporary file beside the
// target, is flushed, then renamed over it, so a failure never leaves a partial file and never
// touches an existing one. Reading opens the file through InputFile (core/support/file_read.hpp), so
// a FIFO, a device or a folder is refused at once, and holds the file to what it can hold: a
// header claiming a picture the file is too small for, or a text chunk over kMaxPngTextBytes,
// is refused before anything of that size is allocated.
#pragma once

#include "core/imaging/image.hpp"
#include "core/support/result.hpp"

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace phonglab {

// read_png() and write_png() report a failure as an Error (core/support/result.hpp), never by
// throwing.
using PngText = std::map<std::string, std::string>;  // tEXt/zTXt/iTXt chunks, keyword -> text

// An Error naming the path and the cause: an image without pixels or with the wrong number of
// bytes, a bad text keyword or a NUL in a text (all before the file system is touched), a
// failure to encode or to write the file.
Status write_png(const std::filesystem::path& path, const Image& image, const PngText& text = {});
// The widest and tallest PNG read_png() takes (16384 x 16384 x 4 bytes = 1 GiB; the GL here
// draws at most 16384 a side, and `render --size` at most 8192).
inline constexpr int kMaxPngSide = 16384;
// The largest PNG file read_png() opens: more than a kMaxPngSide-square picture needs even
// stored uncompressed at 16 bits per channel (2 GiB); also stops reading a file that grows.
inline constexpr std::uintmax_t kMaxPngFileBytes = std::uintmax_t{4} << 30U;
// The most text one text chunk may hold, decompressed: the limit of a preset file
// (kMaxPresetBytes, presets/preset_io.hpp), since phonglab.preset holds one. A chunk's stored
// data may be kMaxPngTextChunkBytes (room for the keyword, iTXt's language tags and deflate's
// overhead on text that does not compress); a longer one is refused before it is read.
inline constexpr std::size_t kMaxPngTextBytes = std::size_t{1} << 20U;
inline constexpr std::size_t kMaxPngTextChunkBytes = kMaxPngTextBytes + 4096;
// The most text chunks read_png() reads; libpng skips those after them.
inline constexpr int kMaxPngTextChunks = 32;

// Reads any PNG libpng understands, converted to 8-bit RGBA. An Error naming the path:
// for a file that is not a regular file or is over kMaxPngFileBytes, before reading; for a size
// over kMaxPngSide, or more pixels than a file of its size can hold (min_png_file_bytes()),
// before the picture is allocated; for a text chunk whose stored data is over
// kMaxPngTextChunkBytes, before it is read.
//
// `text` receives the text chunks (a later chunk of the same keyword wins). A text chunk that
// could not be taken is left out of `text` and, when `dropped_text` is given, described there,
// one line each, safe to print: libpng dropped it (a CRC error, compressed text that inflates
// past kMaxPngTextBytes, more than kMaxPngTextChunks chunks: `tEXt "phonglab.preset": CRC
// error`), or its text is over kMaxPngTextBytes. The picture is still read: a damaged text
// chunk is only the caller's failure when it needs that text (presets/shot_metadata.cpp).
Result<Image> read_png(const std::filesystem::path& path, PngText* text = nullptr,
                       std::vector<std::string>* dropped_text = nullptr);

// The fewest bytes a PNG file holding a `width` x `height` picture of `bits_per_pixel` bits can
// have: its image data, a filter byte per row and width * height * bits_per_pixel / 8 bytes of
// pixels (interlaced pictures have more), deflated at deflate's best ratio, 1032:1 (a 258-byte
// match in 2 bits). A file smaller than this cannot hold the picture its header claims.
std::uintmax_t min_png_file_bytes(std::uint32_t width, std::uint32_t height, unsigned bits_per_pixel);

}  // namespace phonglab

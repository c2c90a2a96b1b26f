#include "core/imaging/image_file.hpp"

#include "core/support/file_read.hpp"
#include "core/imaging/png_io.hpp"
#include "core/support/utf8.hpp"

#include <stb_image.h>

#include <cerrno>
#include <climits>
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <memory>
#include <span>
#include <string>
#include <system_error>
#include <utility>

#include <sys/stat.h>

namespace phonglab {
namespace {


struct StbiFree {
    void operator()(stbi_uc* pixels) const { stbi_image_free(pixels); }
};

// The whole file, or why not: through InputFile, which refuses a FIFO or a device at once and a
// file over kMaxImageFileBytes by its size, before reading. A missing file and a folder keep the
// words texture messages have always had ("cannot open: No such file or directory").
Result<std::string> read_texture_file(const std::filesystem::path& path) {
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0) return Error{"cannot open: " + errno_text(errno)};
    if (S_ISDIR(st.st_mode)) return Error{"is a directory"};
    return read_regular_file(path, kMaxImageFileBytes, "textures");
}

// The least a file of its format needs to hold the picture its header claims, and the format's
// name for messages. Each bound is one no valid file can be under (erring on the side of
// accepting), so a file under it is truncated or lies about its size.
struct LeastFile {
    const char* format;
    std::uint64_t bytes;
};

class Bytes {
public:
    explicit Bytes(std::span<const unsigned char> data) : data_{data} {}
    std::size_t size() const { return data_.size(); }
    // Past the end reads as 0: the callers only run on headers stbi_info_from_memory accepted.
    unsigned u8(std::size_t at) const { return at < data_.size() ? data_[at] : 0U; }
    unsigned le16(std::size_t at) const { return u8(at) | u8(at + 1) << 8U; }
    std::uint32_t le32(std::size_t at) const { return le16(at) | std::uint32_t{le16(at + 2)} << 16U; }
    std::uint32_t be32(std::size_t at) const {
        return std::uint32_t{u8(at)} << 24U | std::uint32_t{u8(at + 1)} << 16U | u8(at + 2) << 8U | u8(at + 3);
    }
    bool starts_with(std::size_t at, const char* magic) const {
        const std::size_t n = std::strlen(magic);
        return at + n <= data_.size() && std::memcmp(data_.data() + at, magic, n) == 0;
    }

private:
    std::span<const unsigned char> data_;
};

std::uint64_t divide_up(std::uint64_t n, std::uint64_t d) { return (n + d - 1) / d; }

// BMP: 14 bytes of file header, then the info header (its size first). Uncompressed rows
// (BI_RGB, BI_BITFIELDS) are all there, each padded to 4 bytes but the last. An RLE picture
// (stb_image 2.27 reads none) can end at once with an end-of-bitmap escape, 2 bytes.
LeastFile least_bmp(const Bytes& file, std::uint64_t width, std::uint64_t height) {
    const std::uint32_t header = file.le32(14);
    const unsigned bits = header == 12 ? file.le16(24) : file.le16(28);
    const std::uint32_t compression = header == 12 ? 0 : file.le32(30);
    const std::uint64_t pixels_at = std::max<std::uint64_t>(file.le32(10), 14 + std::uint64_t{header});
    if (compression != 0 && compression != 3) return {"BMP", pixels_at + 2};
    if (width == 0 || height == 0) return {"BMP", pixels_at};
    const std::uint64_t row_bytes = divide_up(width * bits, 8);
    const std::uint64_t stride = divide_up(width * bits, 32) * 4;
    return {"BMP", pixels_at + (height - 1) * stride + row_bytes};
}

// TGA: an 18-byte header, the image ID, a palette (read only for a colour-mapped picture), then
// the pixels (palette indices for a colour-mapped one), whole bytes each. Run-length encoded,
// a packet of 1 byte and one pixel covers at most 128 pixels.
LeastFile least_tga(const Bytes& file, std::uint64_t width, std::uint64_t height) {
    const unsigned image_type = file.u8(2);
    const bool colour_mapped = file.u8(1) == 1;
    const std::uint64_t palette = colour_mapped ? std::uint64_t{file.le16(5)} * divide_up(file.u8(7), 8) : 0;
    const std::uint64_t pixel_bytes = divide_up(file.u8(16), 8);
    const std::uint64_t pixels_at = 18 + file.u8(0) + palette;
    if (image_type >= 8) return {"TGA", pixels_at + divide_up(width * height, 128) * (1 + pixel_bytes)};
    return {"TGA", pixels_at + width * height * pixel_bytes};
}

// PNG: min_png_file_bytes() at the bits a pixel IHDR gives (1 when there is no IHDR to read:
// stb_image refuses such a file anyway). The chunks before IHDR are walked for Apple's CgBI.
LeastFile least_png(const Bytes& file, std::uint32_t width, std::uint32_t height) {
    unsigned bits = 1;
    for (std::uint64_t at = 8; at + 8 <= file.size(); at += 12 + std::uint64_t{file.be32(at)}) {
        if (!file.starts_with(at + 4, "IHDR")) continue;
        const unsigned depth = file.u8(at + 16);
        const unsigned colour_type = file.u8(at + 17);
        const unsigned channels = colour_type == 2 ? 3 : colour_type == 4 ? 2 : colour_type == 6 ? 4 : 1;
        bits = std::max(1U, depth * channels);
        break;
    }
    return {"PNG", min_png_file_bytes(width, height, bits)};
}

// GIF: the first frame (its own size, which may be less than the screen's) is LZW-coded. A
// code takes at least 1 bit and gives at most 4096 pixels (a string is at most as long as the
// 4096-entry table is deep), so the frame's data is at least 1 bit a 4096 pixels. A file that
// ends before the frame is held to the frame's headers.
LeastFile least_gif(const Bytes& file) {
    std::uint64_t at = 13;
    if ((file.u8(10) & 0x80U) != 0) at += 3U << ((file.u8(10) & 7U) + 1U);  // the global colour table
    while (at < file.size() && file.u8(at) == 0x21) {                       // extensions, skipped
        at += 2;
        while (at < file.size() && file.u8(at) != 0) at += 1 + std::uint64_t{file.u8(at)};
        at += 1;
    }
    // The image descriptor (10 bytes), a local colour table and the LZW code size (1 byte).
    std::uint64_t data_at = at + 11;
    if ((file.u8(at + 9) & 0x80U) != 0) data_at += 3U << ((file.u8(at + 9) & 7U) + 1U);
    if (at >= file.size() || file.u8(at) != 0x2c) return {"GIF", data_at};
    const std::uint64_t frame_pixels = std::uint64_t{file.le16(at + 5)} * file.le16(at + 7);
    return {"GIF", data_at + divide_up(frame_pixels, 4096 * 8)};
}

// What the header of a file stbi_info_from_memory() accepted claims, by the format stb_image
// will decode it as: each is told by its first bytes, and TGA, which has no signature, is what
// is left (its colour-map type byte is 0 or 1, which starts none of the others).
LeastFile least_file(const Bytes& file, std::uint64_t w, std::uint64_t h) {
    if (file.starts_with(0, "\x89PNG\r\n\x1a\n")) {
        return least_png(file, static_cast<std::uint32_t>(w), static_cast<std::uint32_t>(h));
    }
    if (file.starts_with(0, "\xff\xd8")) {
        // Every picture is in at least one scan of at least one component; a component sampled
        // the least (1 in 4 each way) has an 8 x 8 block a 32 x 32 pixels, and each block of a
        // Huffman-coded scan takes at least a 1-bit code (stb_image reads no arithmetic coding).
        return {"JPEG", divide_up(divide_up(w, 32) * divide_up(h, 32), 8)};
    }
    if (file.starts_with(0, "GIF8")) return least_gif(file);
    if (file.starts_with(0, "BM")) return least_bmp(file, w, h);
    if (file.starts_with(0, "P5") || file.starts_with(0, "P6")) {
        // Binary PNM: raw samples, at least a byte each (grey, or RGB for P6).
        return {"PNM", w * h * (file.starts_with(0, "P6") ? 3 : 1)};
    }
    if (file.starts_with(0, "8BPS") || file.starts_with(0, "#?") || file.starts_with(0, "\x53\x80\xf6\x34")) {
        // PSD, Radiance HDR, Softimage PIC: each row takes at least a byte (PSD: a 2-byte row
        // length or raw samples; HDR: a 4-byte run header or 4 bytes a pixel; PIC: a run does
        // not cross a row and takes a count byte).
        return {"picture", h};
    }
    return least_tga(file, w, h);
}

}  // namespace

Result<Image> load_image_file(const std::filesystem::path& path) {
    // The path may come from a file (a preset's, or a screenshot's, material.diffuse_texture):
    // quoted printable, whole.
    const auto fail = [&](const std::string& what) {
        const std::string name = path.string();
        return Error{printable_field(name, name.size()) + ": " + what};
    };

    const Result<std::string> file = read_texture_file(path);
    if (!file) return fail(file.error().message);
    if (file->empty()) return fail("is empty");
    // InputFile reads at most kMaxImageFileBytes (512 MiB < INT_MAX).
    static_assert(kMaxImageFileBytes < static_cast<std::size_t>(INT_MAX));
    const int length = static_cast<int>(file->size());
    const auto* data = reinterpret_cast<const stbi_uc*>(file->data());

    // The header first, so a huge picture, or one bigger than the file can hold, is refused
    // before anything is allocated for it.
    int width = 0;
    int height = 0;
    int channels = 0;
    const auto reason = [] {
        const char* text = stbi_failure_reason();
        return std::string{text != nullptr ? text : "unknown error"};
    };
    if (stbi_info_from_memory(data, length, &width, &height, &channels) == 0) {
        return fail("not an image stb_image can read: " + reason());
    }
    // stbi_info_from_memory() passes a BMP's sizes on as its header has them: the height
    // negative for a top-down picture, the width as the low 32 bits of an int.
    const std::uint64_t wide = static_cast<std::uint32_t>(width);
    const auto tall = static_cast<std::uint64_t>(height < 0 ? -std::int64_t{height} : std::int64_t{height});
    if (wide > kMaxImageFileSide || tall > kMaxImageFileSide) {
        return fail("is too large: " + std::to_string(wide) + "x" + std::to_string(tall) +
                    " (at most " + std::to_string(kMaxImageFileSide) + " a side)");
    }

    const LeastFile least = least_file(Bytes{{data, file->size()}}, wide, tall);
    if (file->size() < least.bytes) {
        return fail("truncated or corrupt: a " + std::to_string(wide) + "x" + std::to_string(tall) + " " +
                    least.format + " needs at least " + std::to_string(least.bytes) + " bytes, the file has " +
                    std::to_string(file->size()));
    }

    const std::unique_ptr<stbi_uc, StbiFree> pixels{stbi_load_from_memory(
        data, length, &width, &height, &channels, STBI_rgb_alpha)};
    if (!pixels) return fail("not an image stb_image can read: " + reason());

    Image image;
    image.width = width;
    image.height = height;
    const std::size_t bytes =
        static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4;
    image.pixels.assign(pixels.get(), pixels.get() + bytes);
    return image;
}

}  // namespace phonglab

#include "renderer/image_file.hpp"

#include <stb_image.h>

#include <algorithm>
#include <cerrno>
#include <climits>
#include <cstddef>
#include <cstdio>
#include <memory>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

namespace phonglab {
namespace {

std::string errno_text(int err) { return std::error_code(err, std::generic_category()).message(); }

struct FileCloser {
    void operator()(std::FILE* fp) const { std::fclose(fp); }
};

struct StbiFree {
    void operator()(stbi_uc* pixels) const { stbi_image_free(pixels); }
};

// The whole file, or why not. Read in chunks up to one byte past the limit, so a file that
// does not say its size (a pipe, a device) cannot run away either.
struct FileBytes {
    std::vector<stbi_uc> bytes;
    std::string error;
};

FileBytes read_file(const std::filesystem::path& path) {
    FileBytes result;
    errno = 0;
    const std::unique_ptr<std::FILE, FileCloser> file{std::fopen(path.c_str(), "rb")};
    if (!file) {
        result.error = "cannot open: " + errno_text(errno != 0 ? errno : EIO);
        return result;
    }
    constexpr std::size_t kChunk = std::size_t{1} << 20U;
    std::size_t size = 0;
    for (;;) {
        const std::size_t want = std::min(kChunk, kMaxImageFileBytes + 1 - size);
        result.bytes.resize(size + want);
        const std::size_t got = std::fread(result.bytes.data() + size, 1, want, file.get());
        size += got;
        if (got < want) {
            if (std::ferror(file.get())) {
                result.error = "cannot read: " + errno_text(errno != 0 ? errno : EIO);
                return result;
            }
            break;  // end of file
        }
        if (size > kMaxImageFileBytes) {
            result.error = "is too large: more than " +
                           std::to_string(kMaxImageFileBytes >> 20U) + " MiB";
            return result;
        }
    }
    result.bytes.resize(size);
    return result;
}

}  // namespace

ImageFileResult load_image_file(const std::filesystem::path& path) {
    ImageFileResult result;
    const auto fail = [&](const std::string& what) {
        result.error = path.string() + ": " + what;
        result.image.reset();
        return result;
    };

    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) return fail("is a directory");
    FileBytes file = read_file(path);
    if (!file.error.empty()) return fail(file.error);
    if (file.bytes.empty()) return fail("is empty");
    // The chunked read stops one byte past kMaxImageFileBytes (512 MiB < INT_MAX).
    static_assert(kMaxImageFileBytes < static_cast<std::size_t>(INT_MAX));
    const int length = static_cast<int>(file.bytes.size());

    // The header first, so a huge picture is refused before anything is allocated for it.
    int width = 0;
    int height = 0;
    int channels = 0;
    const auto reason = [] {
        const char* text = stbi_failure_reason();
        return std::string{text != nullptr ? text : "unknown error"};
    };
    if (stbi_info_from_memory(file.bytes.data(), length, &width, &height, &channels) == 0) {
        return fail("not an image stb_image can read: " + reason());
    }
    if (width > kMaxImageFileSide || height > kMaxImageFileSide) {
        return fail("is too large: " + std::to_string(width) + "x" + std::to_string(height) +
                    " (at most " + std::to_string(kMaxImageFileSide) + " a side)");
    }

    const std::unique_ptr<stbi_uc, StbiFree> pixels{stbi_load_from_memory(
        file.bytes.data(), length, &width, &height, &channels, STBI_rgb_alpha)};
    if (!pixels) return fail("not an image stb_image can read: " + reason());

    Image image;
    image.width = width;
    image.height = height;
    const std::size_t bytes =
        static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4;
    image.pixels.assign(pixels.get(), pixels.get() + bytes);
    result.image = std::move(image);
    return result;
}

}  // namespace phonglab

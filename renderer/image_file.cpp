#include "renderer/image_file.hpp"

#include "renderer/file_read.hpp"
#include "renderer/utf8.hpp"

#include <stb_image.h>

#include <cerrno>
#include <climits>
#include <cstddef>
#include <memory>
#include <string>
#include <system_error>
#include <utility>

#include <sys/stat.h>

namespace phonglab {
namespace {

std::string errno_text(int err) { return std::error_code(err, std::generic_category()).message(); }

struct StbiFree {
    void operator()(stbi_uc* pixels) const { stbi_image_free(pixels); }
};

// The whole file, or why not: through InputFile, which refuses a FIFO or a device at once and a
// file over kMaxImageFileBytes by its size, before reading. A missing file and a folder keep the
// words texture messages have always had ("cannot open: No such file or directory").
FileBytes read_texture_file(const std::filesystem::path& path) {
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0) return FileBytes{std::nullopt, "cannot open: " + errno_text(errno)};
    if (S_ISDIR(st.st_mode)) return FileBytes{std::nullopt, "is a directory"};
    return read_regular_file(path, kMaxImageFileBytes, "textures");
}

}  // namespace

ImageFileResult load_image_file(const std::filesystem::path& path) {
    ImageFileResult result;
    // The path may come from a file (a preset's, or a screenshot's, material.diffuse_texture):
    // quoted printable, whole.
    const auto fail = [&](const std::string& what) {
        const std::string name = path.string();
        result.error = printable_field(name, name.size()) + ": " + what;
        result.image.reset();
        return result;
    };

    const FileBytes file = read_texture_file(path);
    if (!file.bytes) return fail(file.error);
    if (file.bytes->empty()) return fail("is empty");
    // InputFile reads at most kMaxImageFileBytes (512 MiB < INT_MAX).
    static_assert(kMaxImageFileBytes < static_cast<std::size_t>(INT_MAX));
    const int length = static_cast<int>(file.bytes->size());
    const auto* data = reinterpret_cast<const stbi_uc*>(file.bytes->data());

    // The header first, so a huge picture is refused before anything is allocated for it.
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
    if (width > kMaxImageFileSide || height > kMaxImageFileSide) {
        return fail("is too large: " + std::to_string(width) + "x" + std::to_string(height) +
                    " (at most " + std::to_string(kMaxImageFileSide) + " a side)");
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
    result.image = std::move(image);
    return result;
}

}  // namespace phonglab

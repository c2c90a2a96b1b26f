#include "renderer/image_file.hpp"

#include "renderer/png_io.hpp"

#include "tests/renderer/child_with_deadline.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace phonglab {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

// A file in the test's temporary folder, removed when the test ends.
class TempFile {
public:
    explicit TempFile(const std::string& name)
        : path_{fs::path{::testing::TempDir()} / ("phonglab_image_file_" + name)} {
        fs::remove(path_);
    }
    TempFile(const TempFile&) = delete;
    TempFile& operator=(const TempFile&) = delete;
    ~TempFile() {
        std::error_code ec;
        fs::remove(path_, ec);
    }
    const fs::path& path() const { return path_; }

private:
    fs::path path_;
};

std::vector<std::uint8_t> read_bytes(const fs::path& path) {
    std::ifstream in{path, std::ios::binary};
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void write_bytes(const fs::path& path, const std::vector<std::uint8_t>& bytes) {
    std::ofstream out{path, std::ios::binary};
    out.write(reinterpret_cast<const char*>(bytes.data()),
              static_cast<std::streamsize>(bytes.size()));
}

// Every pixel a distinct colour and alpha, so a flip, transpose or channel swap shows.
Image asymmetric_image(int width, int height) {
    Image image(width, height);
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            std::uint8_t* p = image.at(x, y);
            p[0] = static_cast<std::uint8_t>(10 + x * 40);
            p[1] = static_cast<std::uint8_t>(20 + y * 70);
            p[2] = static_cast<std::uint8_t>(x * 16 + y);
            p[3] = static_cast<std::uint8_t>(255 - (y * width + x) * 7);
        }
    }
    return image;
}

void expect_error(const fs::path& path, const std::string& what) {
    const ImageFileResult result = load_image_file(path);
    EXPECT_FALSE(result.image.has_value());
    EXPECT_EQ(result.error, path.string() + ": " + what);
}

TEST(ImageFile, ReadsAPngAsRgbaTopRowFirst) {
    const TempFile file{"good.png"};
    const Image written = asymmetric_image(5, 3);
    write_png(file.path(), written);
    const ImageFileResult result = load_image_file(file.path());
    ASSERT_TRUE(result.image.has_value()) << result.error;
    EXPECT_TRUE(result.error.empty());
    EXPECT_EQ(*result.image, written);
}

// A 2 x 2, 24-bit BMP: rows stored bottom-up, pixels BGR, each row padded to 4 bytes.
TEST(ImageFile, ReadsABmpTopRowFirst) {
    const TempFile file{"good.bmp"};
    std::vector<std::uint8_t> bytes = {
        'B', 'M', 70, 0, 0, 0, 0, 0, 0, 0, 54, 0, 0, 0,  // file header: size 70, pixels at 54
        40, 0, 0, 0, 2, 0, 0, 0, 2, 0, 0, 0,             // info header: 2 x 2
        1, 0, 24, 0, 0, 0, 0, 0, 16, 0, 0, 0,            // 1 plane, 24 bits, BI_RGB, 16 bytes
        0x13, 0x0b, 0, 0, 0x13, 0x0b, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
        // bottom row: blue, white; then the top row: red, green
        255, 0, 0, 255, 255, 255, 0, 0,
        0, 0, 255, 0, 255, 0, 0, 0,
    };
    write_bytes(file.path(), bytes);
    const ImageFileResult result = load_image_file(file.path());
    ASSERT_TRUE(result.image.has_value()) << result.error;
    const Image& image = *result.image;
    ASSERT_EQ(image.width, 2);
    ASSERT_EQ(image.height, 2);
    EXPECT_EQ(image.pixels, (std::vector<std::uint8_t>{
                                255, 0, 0, 255, 0, 255, 0, 255,     // top: red, green
                                0, 0, 255, 255, 255, 255, 255, 255  // bottom: blue, white
                            }));
}

TEST(ImageFile, LargestSideIsAccepted) {
    const TempFile file{"wide.png"};
    write_png(file.path(), Image(kMaxImageFileSide, 1));
    const ImageFileResult result = load_image_file(file.path());
    ASSERT_TRUE(result.image.has_value()) << result.error;
    EXPECT_EQ(result.image->width, 8192);
    EXPECT_EQ(result.image->height, 1);
}

TEST(ImageFile, TooLargeIsAnError) {
    const TempFile wide{"too_wide.png"};
    write_png(wide.path(), Image(kMaxImageFileSide + 1, 2));
    expect_error(wide.path(), "is too large: 8193x2 (at most 8192 a side)");
    const TempFile tall{"too_tall.png"};
    write_png(tall.path(), Image(1, kMaxImageFileSide + 1));
    expect_error(tall.path(), "is too large: 1x8193 (at most 8192 a side)");
}

TEST(ImageFile, MissingFile) {
    const TempFile file{"does_not_exist.png"};
    expect_error(file.path(), "cannot open: No such file or directory");
}

// A texture's path may come from a file (a screenshot's preset): control bytes in it are quoted
// escaped, so a message cannot set the terminal's title.
TEST(ImageFile, ThePathIsQuotedPrintable) {
    const fs::path path = fs::path{::testing::TempDir()} / "tex\x1b]0;title\x07.png";
    const ImageFileResult result = load_image_file(path);
    EXPECT_EQ(result.error, (fs::path{::testing::TempDir()} / "tex\\x1b]0;title\\x07.png").string() +
                                ": cannot open: No such file or directory");
}

TEST(ImageFile, Directory) {
    const fs::path dir = fs::path{::testing::TempDir()};
    expect_error(dir, "is a directory");
}

// Each of these runs in a child with a deadline: a FIFO blocks an open() for reading until a
// writer comes, and reading /dev/zero or a file over the limit takes seconds and a buffer of the
// limit's size; a regression fails the test instead of hanging it or swelling its memory.
std::string load_error(const fs::path& path) {
    const ImageFileResult result = load_image_file(path);
    return result.image ? "loaded" : result.error;
}

TEST(ImageFile, AFifoIsRefusedWithoutBlocking) {
    const TempFile file{"pipe.png"};
    ASSERT_EQ(::mkfifo(file.path().c_str(), 0600), 0);
    const testing_child::Outcome outcome = testing_child::run([&] { return load_error(file.path()); }, 5s);
    ASSERT_TRUE(outcome.finished) << "load_image_file blocked on a FIFO: " << outcome.text;
    EXPECT_EQ(outcome.text, file.path().string() + ": is a FIFO (named pipe), not a regular file");
}

TEST(ImageFile, ACharacterDeviceIsRefusedWithoutReadingIt) {
    const testing_child::Outcome outcome = testing_child::run([&] { return load_error("/dev/zero"); }, 5s);
    ASSERT_TRUE(outcome.finished) << outcome.text;
    EXPECT_EQ(outcome.text, "/dev/zero: is a character device, not a regular file");
    EXPECT_LT(outcome.peak_growth_kib, 16 * 1024);
}

// A sparse file (no disk used) of 600 MiB: refused by its size before a byte is read.
TEST(ImageFile, AFileOverTheSizeLimitIsRefusedBeforeReading) {
    const TempFile file{"huge.png"};
    {
        const int fd = ::open(file.path().c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0600);
        ASSERT_GE(fd, 0);
        ASSERT_EQ(::ftruncate(fd, off_t{600} << 20), 0);
        ::close(fd);
    }
    const testing_child::Outcome outcome = testing_child::run([&] { return load_error(file.path()); }, 5s);
    ASSERT_TRUE(outcome.finished) << outcome.text;
    EXPECT_EQ(outcome.text, file.path().string() + ": the file is 629145600 bytes, over the 536870912-byte limit "
                                                   "for textures");
    EXPECT_LT(outcome.peak_growth_kib, 16 * 1024) << "the file was read";
    EXPECT_LT(outcome.seconds, 0.5);
}

TEST(ImageFile, EmptyFile) {
    const TempFile file{"empty.png"};
    write_bytes(file.path(), {});
    expect_error(file.path(), "is empty");
}

TEST(ImageFile, NotAnImage) {
    const TempFile file{"text.png"};
    const std::string text = "this is not a picture\n";
    write_bytes(file.path(), std::vector<std::uint8_t>(text.begin(), text.end()));
    expect_error(file.path(), "not an image stb_image can read: unknown image type");
}

TEST(ImageFile, TruncatedPng) {
    const TempFile file{"truncated.png"};
    write_png(file.path(), asymmetric_image(16, 16));
    std::vector<std::uint8_t> bytes = read_bytes(file.path());
    ASSERT_GT(bytes.size(), 60U);
    bytes.resize(60);  // the signature, IHDR and a little of the image data
    write_bytes(file.path(), bytes);
    // stb_image's reasons are terse; they are passed on as they are.
    expect_error(file.path(), "not an image stb_image can read: outofdata");
}

TEST(ImageFile, CorruptPngData) {
    const TempFile file{"corrupt.png"};
    write_png(file.path(), asymmetric_image(16, 16));
    std::vector<std::uint8_t> bytes = read_bytes(file.path());
    // Overwrite the compressed image data (after the signature and IHDR: 8 + 25 bytes, then
    // IDAT's length and type) with garbage; stb_image does not check CRCs.
    ASSERT_GT(bytes.size(), 60U);
    for (std::size_t i = 41; i < 60; ++i) bytes[i] = 0xff;
    write_bytes(file.path(), bytes);
    expect_error(file.path(), "not an image stb_image can read: bad zlib header");
}

}  // namespace
}  // namespace phonglab

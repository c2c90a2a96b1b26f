#include "core/imaging/image_file.hpp"

#include "core/imaging/png_io.hpp"
#include "tests/support/images.hpp"

#include "tests/support/child_with_deadline.hpp"

#include <gtest/gtest.h>
#include <stb_image_write.h>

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
using testing::must_write_png;
using testing::solid_image;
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

void put_le16(std::vector<std::uint8_t>& bytes, std::size_t at, unsigned value) {
    bytes[at] = static_cast<std::uint8_t>(value & 0xffU);
    bytes[at + 1] = static_cast<std::uint8_t>(value >> 8U);
}

void put_le32(std::vector<std::uint8_t>& bytes, std::size_t at, std::uint32_t value) {
    put_le16(bytes, at, value & 0xffffU);
    put_le16(bytes, at + 2, value >> 16U);
}

void expect_error(const fs::path& path, const std::string& what) {
    const Result<Image> result = load_image_file(path);
    EXPECT_FALSE(result.ok());
    EXPECT_EQ(result.error().message, path.string() + ": " + what);
}

TEST(ImageFile, ReadsAPngAsRgbaTopRowFirst) {
    const TempFile file{"good.png"};
    const Image written = asymmetric_image(5, 3);
    must_write_png(file.path(), written);
    const Result<Image> result = load_image_file(file.path());
    ASSERT_TRUE(result.ok()) << result.error().message;
    EXPECT_TRUE(result.ok());
    EXPECT_EQ(*result, written);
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
    const Result<Image> result = load_image_file(file.path());
    ASSERT_TRUE(result.ok()) << result.error().message;
    const Image& image = *result;
    ASSERT_EQ(image.width, 2);
    ASSERT_EQ(image.height, 2);
    EXPECT_EQ(image.pixels, (std::vector<std::uint8_t>{
                                255, 0, 0, 255, 0, 255, 0, 255,     // top: red, green
                                0, 0, 255, 255, 255, 255, 255, 255  // bottom: blue, white
                            }));
}

// The same picture stored top row first: its header's height is negative.
TEST(ImageFile, ReadsATopDownBmp) {
    const TempFile file{"top_down.bmp"};
    std::vector<std::uint8_t> bytes = {
        'B', 'M', 70, 0, 0, 0, 0, 0, 0, 0, 54, 0, 0, 0,  // file header: size 70, pixels at 54
        40, 0, 0, 0, 2, 0, 0, 0, 0xfe, 0xff, 0xff, 0xff, // info header: 2 x -2
        1, 0, 24, 0, 0, 0, 0, 0, 16, 0, 0, 0,            // 1 plane, 24 bits, BI_RGB, 16 bytes
        0x13, 0x0b, 0, 0, 0x13, 0x0b, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
        0, 0, 255, 0, 255, 0, 0, 0,  // top row: red, green
        255, 0, 0, 255, 255, 255, 0, 0,  // bottom row: blue, white
    };
    write_bytes(file.path(), bytes);
    const Result<Image> result = load_image_file(file.path());
    ASSERT_TRUE(result.ok()) << result.error().message;
    EXPECT_EQ(result->pixels, (std::vector<std::uint8_t>{
                                        255, 0, 0, 255, 0, 255, 0, 255,     // top: red, green
                                        0, 0, 255, 255, 255, 255, 255, 255  // bottom: blue, white
                                    }));
    // A top-down BMP is held to kMaxImageFileSide too.
    put_le32(bytes, 22, static_cast<std::uint32_t>(-9000));
    write_bytes(file.path(), bytes);
    expect_error(file.path(), "is too large: 2x9000 (at most 8192 a side)");
}

TEST(ImageFile, LargestSideIsAccepted) {
    const TempFile file{"wide.png"};
    must_write_png(file.path(), Image(kMaxImageFileSide, 1));
    const Result<Image> result = load_image_file(file.path());
    ASSERT_TRUE(result.ok()) << result.error().message;
    EXPECT_EQ(result->width, 8192);
    EXPECT_EQ(result->height, 1);
}

TEST(ImageFile, TooLargeIsAnError) {
    const TempFile wide{"too_wide.png"};
    must_write_png(wide.path(), Image(kMaxImageFileSide + 1, 2));
    expect_error(wide.path(), "is too large: 8193x2 (at most 8192 a side)");
    const TempFile tall{"too_tall.png"};
    must_write_png(tall.path(), Image(1, kMaxImageFileSide + 1));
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
    const Result<Image> result = load_image_file(path);
    EXPECT_EQ(result.error().message, (fs::path{::testing::TempDir()} / "tex\\x1b]0;title\\x07.png").string() +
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
    const Result<Image> result = load_image_file(path);
    return result ? "loaded" : result.error().message;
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

// A picture's header is checked against the file before stb_image allocates the picture: a file
// smaller than the least its format needs for that size is refused (load_image_file's comment).
// Each forged header runs in a child: before the check, it allocated (and zero-filled) what it
// claimed.
void expect_refused_fast(const fs::path& path, const std::string& what) {
    const testing_child::Outcome outcome = testing_child::run([&] { return load_error(path); }, 30s);
    ASSERT_TRUE(outcome.finished) << outcome.text;
    EXPECT_EQ(outcome.text, path.string() + ": " + what);
    EXPECT_LT(outcome.peak_growth_kib, 16 * 1024) << "the claimed picture was allocated";
    EXPECT_LT(outcome.seconds, 0.5);
}

// 70 bytes claiming a 8192 x 8192, 24-bit, uncompressed BMP.
TEST(ImageFile, AForgedBmpHeaderIsRefusedBeforeThePictureIsAllocated) {
    const TempFile file{"forged.bmp"};
    std::vector<std::uint8_t> bytes(70, 0);
    bytes[0] = 'B';
    bytes[1] = 'M';
    put_le32(bytes, 2, 70);
    put_le32(bytes, 10, 54);    // pixels at 54
    put_le32(bytes, 14, 40);    // BITMAPINFOHEADER
    put_le32(bytes, 18, 8192);  // width
    put_le32(bytes, 22, 8192);  // height
    put_le16(bytes, 26, 1);     // planes
    put_le16(bytes, 28, 24);    // bits per pixel; compression (30) 0, BI_RGB
    write_bytes(file.path(), bytes);
    // 54 + 8192 rows of 8192 * 3 bytes.
    expect_refused_fast(file.path(),
                        "truncated or corrupt: a 8192x8192 BMP needs at least 201326646 bytes, the file has 70");
}

// An 18-byte TGA header claiming 8192 x 8192, 24-bit, run-length encoded, and 6 bytes of data.
TEST(ImageFile, AForgedRleTgaHeaderIsRefused) {
    const TempFile file{"forged.tga"};
    std::vector<std::uint8_t> bytes(24, 0);
    bytes[2] = 10;  // RLE true colour
    put_le16(bytes, 12, 8192);
    put_le16(bytes, 14, 8192);
    bytes[16] = 24;
    bytes[18] = 0xff;  // one run packet of 128 pixels
    write_bytes(file.path(), bytes);
    // 18 + 8192 * 8192 / 128 packets of 1 + 3 bytes.
    expect_refused_fast(file.path(),
                        "truncated or corrupt: a 8192x8192 TGA needs at least 2097170 bytes, the file has 24");
}

// A GIF whose screen and first frame claim 8192 x 8192, with two bytes of LZW data.
TEST(ImageFile, AForgedGifHeaderIsRefused) {
    const TempFile file{"forged.gif"};
    std::vector<std::uint8_t> bytes = {'G', 'I', 'F', '8', '9', 'a', 0, 0x20, 0, 0x20, 0x80, 0, 0,
                                       0, 0, 0, 255, 255, 255,  // a global colour table: black, white
                                       0x2c, 0, 0, 0, 0, 0, 0x20, 0, 0x20, 0,  // image descriptor
                                       2, 2, 0x4c, 0x01, 0, 0x3b};
    write_bytes(file.path(), bytes);
    // The 30 bytes up to the frame's LZW data, then at least a bit for every 4096 pixels.
    expect_refused_fast(file.path(),
                        "truncated or corrupt: a 8192x8192 GIF needs at least 2078 bytes, the file has 35");
}

// A JPEG's start of image and frame header claiming 8192 x 8192 grey, and nothing after.
TEST(ImageFile, AForgedJpegHeaderIsRefused) {
    const TempFile file{"forged.jpg"};
    std::vector<std::uint8_t> bytes = {0xff, 0xd8, 0xff, 0xc0, 0, 11, 8, 0x20, 0, 0x20, 0, 1, 1, 0x11, 0,
                                       0xff, 0xd9};
    write_bytes(file.path(), bytes);
    // A bit for each 32 x 32 pixels (one 8 x 8 block of a component sampled 1 in 4 each way).
    expect_refused_fast(file.path(),
                        "truncated or corrupt: a 8192x8192 JPEG needs at least 8192 bytes, the file has 17");
}

// A PNG's IHDR claiming 8192 x 8192 at one bit a pixel (a 2-colour palette), and no image data.
TEST(ImageFile, AForgedPngHeaderIsRefused) {
    const TempFile file{"forged.png"};
    std::vector<std::uint8_t> bytes = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n',
                                       0, 0, 0, 13, 'I', 'H', 'D', 'R', 0, 0, 0x20, 0, 0, 0, 0x20, 0,
                                       1, 3, 0, 0, 0, 0, 0, 0, 0,  // 1 bit, palette; CRC unchecked
                                       0, 0, 0, 0, 'I', 'E', 'N', 'D', 0xae, 0x42, 0x60, 0x82};
    write_bytes(file.path(), bytes);
    // (8192 filter bytes + 8192 * 8192 / 8) / 1032, min_png_file_bytes().
    expect_refused_fast(file.path(),
                        "truncated or corrupt: a 8192x8192 PNG needs at least 8136 bytes, the file has 45");
}

// stb_image_write's writers, into memory.
void append_bytes(void* context, void* data, int size) {
    auto* out = static_cast<std::vector<std::uint8_t>*>(context);
    const auto* begin = static_cast<const std::uint8_t*>(data);
    out->insert(out->end(), begin, begin + size);
}

enum class Writer { Bmp, Tga, RleTga, Jpeg };

std::vector<std::uint8_t> encoded(Writer writer, const Image& image, int channels) {
    std::vector<std::uint8_t> rgb;  // the picture without alpha, for channels == 3
    const void* data = image.pixels.data();
    if (channels == 3) {
        for (std::size_t i = 0; i < image.pixels.size(); i += 4) {
            rgb.insert(rgb.end(), image.pixels.begin() + static_cast<std::ptrdiff_t>(i),
                       image.pixels.begin() + static_cast<std::ptrdiff_t>(i + 3));
        }
        data = rgb.data();
    }
    std::vector<std::uint8_t> out;
    int ok = 0;
    switch (writer) {
    case Writer::Bmp:
        ok = stbi_write_bmp_to_func(append_bytes, &out, image.width, image.height, channels, data);
        break;
    case Writer::Tga:
    case Writer::RleTga:
        stbi_write_tga_with_rle = writer == Writer::RleTga ? 1 : 0;
        ok = stbi_write_tga_to_func(append_bytes, &out, image.width, image.height, channels, data);
        stbi_write_tga_with_rle = 1;
        break;
    case Writer::Jpeg:
        ok = stbi_write_jpg_to_func(append_bytes, &out, image.width, image.height, channels, data, 90);
        break;
    }
    EXPECT_NE(ok, 0);
    return out;
}

Image opaque(Image image) {
    for (std::size_t i = 3; i < image.pixels.size(); i += 4) image.pixels[i] = 255;
    return image;
}

Result<Image> load_bytes(const std::string& name, const std::vector<std::uint8_t>& bytes) {
    const TempFile file{name};
    write_bytes(file.path(), bytes);
    return load_image_file(file.path());
}

// Real files of each format, at the least their bound allows (an uncompressed BMP or TGA is
// exactly its bound), still load, unchanged.
TEST(ImageFile, WrittenBmpTgaAndJpegFilesLoad) {
    const Image image = asymmetric_image(6, 5);
    struct Case {
        const char* name;
        Writer writer;
        int channels;
    };
    for (const Case& c : {Case{"rgb.bmp", Writer::Bmp, 3}, Case{"rgba.bmp", Writer::Bmp, 4},
                          Case{"rgb.tga", Writer::Tga, 3}, Case{"rgba.tga", Writer::Tga, 4},
                          Case{"rgb_rle.tga", Writer::RleTga, 3}, Case{"rgba_rle.tga", Writer::RleTga, 4}}) {
        SCOPED_TRACE(c.name);
        const Result<Image> result = load_bytes(c.name, encoded(c.writer, image, c.channels));
        ASSERT_TRUE(result.ok()) << result.error().message;
        EXPECT_EQ(*result, c.channels == 4 ? image : opaque(image));
    }
    const Result<Image> jpeg = load_bytes("rgb.jpg", encoded(Writer::Jpeg, image, 3));
    ASSERT_TRUE(jpeg.ok()) << jpeg.error().message;
    EXPECT_EQ(jpeg->width, 6);
    EXPECT_EQ(jpeg->height, 5);
}

// Pictures that compress as well as their format allows: a 4096 x 4096 solid colour as an RLE
// TGA (exactly its bound: 128 pixels a packet), and 2048 x 2048 ones as a PNG (near deflate's
// best ratio) and a JPEG.
TEST(ImageFile, HighlyCompressedBigFilesLoad) {
    const Image image = solid_image(4096, 4096, 200, 100, 50);
    const Result<Image> tga = load_bytes("solid.tga", encoded(Writer::RleTga, image, 4));
    ASSERT_TRUE(tga.ok()) << tga.error().message;
    EXPECT_EQ(*tga, image);

    const TempFile png{"solid.png"};
    const Image smaller = solid_image(2048, 2048, 200, 100, 50);
    must_write_png(png.path(), smaller);
    const Result<Image> from_png = load_image_file(png.path());
    ASSERT_TRUE(from_png.ok()) << from_png.error().message;
    EXPECT_EQ(*from_png, smaller);

    const Result<Image> jpeg = load_bytes("solid.jpg", encoded(Writer::Jpeg, smaller, 3));
    ASSERT_TRUE(jpeg.ok()) << jpeg.error().message;
    EXPECT_EQ(jpeg->width, 2048);
}

// Uncompressed pixels must all be there: stb_image pads a short file with zeros (BMP) or leaves
// the rest of the picture as it was allocated (TGA). 8 pixels wide: a 24-bit BMP row needs no
// padding, so each whole file is exactly its bound.
TEST(ImageFile, TruncatedUncompressedBmpAndTgaAreRefusedNotPadded) {
    const Image image = asymmetric_image(8, 5);
    struct Case {
        const char* name;
        Writer writer;
        int channels;
        const char* format;
    };
    for (const Case& c : {Case{"short_rgb.bmp", Writer::Bmp, 3, "BMP"}, Case{"short_rgba.bmp", Writer::Bmp, 4, "BMP"},
                          Case{"short_rgb.tga", Writer::Tga, 3, "TGA"},
                          Case{"short_rgba.tga", Writer::Tga, 4, "TGA"}}) {
        SCOPED_TRACE(c.name);
        std::vector<std::uint8_t> bytes = encoded(c.writer, image, c.channels);
        const std::size_t whole = bytes.size();
        bytes.resize(whole - 5);
        const TempFile file{c.name};
        write_bytes(file.path(), bytes);
        expect_error(file.path(), std::string{"truncated or corrupt: a 8x5 "} + c.format + " needs at least " +
                                      std::to_string(whole) + " bytes, the file has " +
                                      std::to_string(whole - 5));
    }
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
    must_write_png(file.path(), asymmetric_image(16, 16));
    std::vector<std::uint8_t> bytes = read_bytes(file.path());
    ASSERT_GT(bytes.size(), 60U);
    bytes.resize(60);  // the signature, IHDR and a little of the image data
    write_bytes(file.path(), bytes);
    // stb_image's reasons are terse; they are passed on as they are.
    expect_error(file.path(), "not an image stb_image can read: outofdata");
}

TEST(ImageFile, CorruptPngData) {
    const TempFile file{"corrupt.png"};
    must_write_png(file.path(), asymmetric_image(16, 16));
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

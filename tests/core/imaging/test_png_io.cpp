#include "core/imaging/png_io.hpp"

#include "tests/support/child_with_deadline.hpp"
#include "tests/support/images.hpp"
#include "tests/support/png_chunks.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <sys/stat.h>
#include <unistd.h>

namespace fs = std::filesystem;
using namespace std::chrono_literals;
namespace chunks = phonglab::png_chunks;
namespace child = phonglab::testing_child;
using phonglab::Image;
using phonglab::kMaxPngSide;
using phonglab::kMaxPngTextBytes;
using phonglab::kMaxPngTextChunkBytes;
using phonglab::min_png_file_bytes;
using phonglab::PngText;
using phonglab::read_png;
using phonglab::write_png;
using phonglab::testing::must_read_png;
using phonglab::testing::must_write_png;
using phonglab::testing::solid_image;

namespace {

// ---------------------------------------------------------------------------------------------
// Helpers
// ---------------------------------------------------------------------------------------------

std::vector<std::uint8_t> read_bytes(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void write_bytes(const fs::path& p, const std::vector<std::uint8_t>& bytes) {
    std::ofstream out(p, std::ios::binary);
    out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
}

std::vector<std::string> dir_entries(const fs::path& dir) {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir)) {
        names.push_back(e.path().filename().string());
    }
    std::sort(names.begin(), names.end());
    return names;
}

// Every pixel a distinct colour, so any flip, transpose or channel swap shows.
Image asymmetric_image(int w, int h) {
    Image img(w, h);
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            std::uint8_t* p = img.at(x, y);
            p[0] = static_cast<std::uint8_t>(10 + x * 40);
            p[1] = static_cast<std::uint8_t>(20 + y * 70);
            p[2] = static_cast<std::uint8_t>(x * 16 + y);
            p[3] = static_cast<std::uint8_t>(255 - (y * w + x) * 7);
        }
    }
    return img;
}

// Pseudo-random content that compresses badly, so the file is large enough to cut in half
// in the middle of the image data.
Image noisy_image(int w, int h) {
    Image img(w, h);
    std::uint32_t s = 12345;
    for (auto& b : img.pixels) {
        s = s * 1664525u + 1013904223u;
        b = static_cast<std::uint8_t>(s >> 24);
    }
    return img;
}

// A tiny independent PNG encoder (stored deflate blocks), used to produce the colour types
// write_png never emits: RGB, grey, grey+alpha, palette, 16-bit, and text after IDAT.
std::uint32_t crc32_of(const std::vector<std::uint8_t>& data, std::size_t from) {
    std::uint32_t c = 0xffffffffu;
    for (std::size_t i = from; i < data.size(); ++i) {
        c ^= data[i];
        for (int k = 0; k < 8; ++k) {
            c = (c & 1u) != 0 ? 0xedb88320u ^ (c >> 1) : c >> 1;
        }
    }
    return c ^ 0xffffffffu;
}

void put32(std::vector<std::uint8_t>& out, std::uint32_t v) {
    out.push_back(static_cast<std::uint8_t>(v >> 24));
    out.push_back(static_cast<std::uint8_t>(v >> 16));
    out.push_back(static_cast<std::uint8_t>(v >> 8));
    out.push_back(static_cast<std::uint8_t>(v));
}

void put_chunk(std::vector<std::uint8_t>& out, const char* type, const std::vector<std::uint8_t>& data) {
    put32(out, static_cast<std::uint32_t>(data.size()));
    const std::size_t start = out.size();
    out.insert(out.end(), type, type + 4);
    out.insert(out.end(), data.begin(), data.end());
    put32(out, crc32_of(out, start));
}

std::vector<std::uint8_t> zlib_stored(const std::vector<std::uint8_t>& raw) {
    std::vector<std::uint8_t> z{0x78, 0x01};
    std::size_t pos = 0;
    do {
        const std::size_t n = std::min<std::size_t>(raw.size() - pos, 65535);
        const bool last = pos + n == raw.size();
        z.push_back(last ? 1 : 0);
        z.push_back(static_cast<std::uint8_t>(n & 0xff));
        z.push_back(static_cast<std::uint8_t>(n >> 8));
        z.push_back(static_cast<std::uint8_t>(~n & 0xff));
        z.push_back(static_cast<std::uint8_t>((~n >> 8) & 0xff));
        z.insert(z.end(), raw.begin() + static_cast<std::ptrdiff_t>(pos),
                 raw.begin() + static_cast<std::ptrdiff_t>(pos + n));
        pos += n;
    } while (pos < raw.size());
    std::uint32_t a = 1, b = 0;
    for (const std::uint8_t v : raw) {
        a = (a + v) % 65521;
        b = (b + a) % 65521;
    }
    put32(z, (b << 16) | a);
    return z;
}

struct HandPng {
    std::uint32_t width = 0, height = 0;
    std::uint8_t bit_depth = 8, color_type = 2;
    std::vector<std::vector<std::uint8_t>> rows;  // unfiltered scanline bytes, top-down
    std::vector<std::uint8_t> plte, trns;
    std::vector<std::pair<std::string, std::string>> text_after_idat;  // tEXt after IDAT

    std::vector<std::uint8_t> encode() const {
        std::vector<std::uint8_t> out{0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
        std::vector<std::uint8_t> ihdr;
        put32(ihdr, width);
        put32(ihdr, height);
        ihdr.insert(ihdr.end(), {bit_depth, color_type, 0, 0, 0});
        put_chunk(out, "IHDR", ihdr);
        if (!plte.empty()) put_chunk(out, "PLTE", plte);
        if (!trns.empty()) put_chunk(out, "tRNS", trns);
        std::vector<std::uint8_t> raw;
        for (const auto& r : rows) {
            raw.push_back(0);  // filter: none
            raw.insert(raw.end(), r.begin(), r.end());
        }
        put_chunk(out, "IDAT", zlib_stored(raw));
        for (const auto& [k, v] : text_after_idat) {
            std::vector<std::uint8_t> d(k.begin(), k.end());
            d.push_back(0);
            d.insert(d.end(), v.begin(), v.end());
            put_chunk(out, "tEXt", d);
        }
        put_chunk(out, "IEND", {});
        return out;
    }
};

void expect_pixel(const Image& img, int x, int y, std::uint8_t r, std::uint8_t g, std::uint8_t b,
                  std::uint8_t a) {
    const std::uint8_t* p = img.at(x, y);
    EXPECT_EQ(p[0], r) << "R at " << x << "," << y;
    EXPECT_EQ(p[1], g) << "G at " << x << "," << y;
    EXPECT_EQ(p[2], b) << "B at " << x << "," << y;
    EXPECT_EQ(p[3], a) << "A at " << x << "," << y;
}

// Runs f, expects an Error (from the Result or Status f returns) whose message contains `path`
// (and `fragment`, if given).
template <typename F>
void expect_png_error(F&& f, const fs::path& path, const std::string& fragment = {}) {
    const auto result = f();
    if (result.ok()) {
        ADD_FAILURE() << "expected an Error for " << path;
    } else {
        const std::string msg = result.error().message;
        EXPECT_NE(msg.find(path.string()), std::string::npos) << msg;
        EXPECT_EQ(msg.rfind(path.string(), 0), 0u) << "message should start with the path: " << msg;
        if (!fragment.empty()) {
            EXPECT_NE(msg.find(fragment), std::string::npos) << msg;
        }
    }
}

class PngIoTest : public ::testing::Test {
protected:
    void SetUp() override {
        static std::atomic<int> counter{0};
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        dir_ = fs::temp_directory_path() /
               ("phonglab_png_io_" + std::to_string(::getpid()) + "_" +
                std::to_string(counter.fetch_add(1)) + "_" + info->name());
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    void TearDown() override {
        std::error_code ec;
        fs::remove_all(dir_, ec);
    }
    fs::path dir_;
};

// ---------------------------------------------------------------------------------------------
// Round trips and determinism
// ---------------------------------------------------------------------------------------------

TEST_F(PngIoTest, RoundTripKeepsPixelsAndRowOrder) {
    const Image img = asymmetric_image(5, 3);
    const fs::path p = dir_ / "a.png";
    must_write_png(p, img);
    const Image back = must_read_png(p);
    EXPECT_EQ(back.width, 5);
    EXPECT_EQ(back.height, 3);
    EXPECT_EQ(back, img);
    // Row 0 stays the top row.
    expect_pixel(back, 0, 0, 10, 20, 0, 255);
    expect_pixel(back, 4, 2, 170, 160, 66, static_cast<std::uint8_t>(255 - 14 * 7));
    EXPECT_EQ(dir_entries(dir_), std::vector<std::string>{"a.png"});
}

TEST_F(PngIoTest, OnePixelRoundTrip) {
    Image img(1, 1);
    img.pixels = {1, 2, 3, 4};
    const fs::path p = dir_ / "one.png";
    must_write_png(p, img);
    EXPECT_EQ(must_read_png(p), img);
}

TEST_F(PngIoTest, TextChunksRoundTrip) {
    const PngText text{
        {"phonglab", "{\"version\": 1, \"shininess\": 32.0}"},
        {"Description", "multi\nline text"},
        {"Title", "Ünïcödé — 材质"},  // non-ASCII: iTXt
        {"Empty", ""},
        {std::string(79, 'k'), "longest keyword"},
    };
    const fs::path p = dir_ / "t.png";
    must_write_png(p, asymmetric_image(5, 3), text);
    PngText back{{"stale", "entry"}};
    const Image img = must_read_png(p, &back);
    EXPECT_EQ(back, text);
    EXPECT_EQ(img, asymmetric_image(5, 3));

    // Without text, no text comes back.
    must_write_png(p, asymmetric_image(5, 3));
    must_read_png(p, &back);
    EXPECT_TRUE(back.empty());
}

TEST_F(PngIoTest, WritingIsByteDeterministic) {
    const Image img = noisy_image(37, 23);
    const PngText text{{"k", "v"}, {"Title", "é"}};
    const fs::path a = dir_ / "a.png";
    const fs::path b = dir_ / "b.png";
    must_write_png(a, img, text);
    must_write_png(b, img, text);
    const auto bytes_a = read_bytes(a);
    EXPECT_FALSE(bytes_a.empty());
    EXPECT_EQ(bytes_a, read_bytes(b));
    must_write_png(a, img, text);  // overwrite in place
    EXPECT_EQ(read_bytes(a), bytes_a);
}

TEST_F(PngIoTest, OverwritesExistingFile) {
    const fs::path p = dir_ / "x.png";
    must_write_png(p, asymmetric_image(5, 3));
    const Image other = noisy_image(4, 4);
    must_write_png(p, other);
    EXPECT_EQ(must_read_png(p), other);
    EXPECT_EQ(dir_entries(dir_), std::vector<std::string>{"x.png"});
}

TEST_F(PngIoTest, RelativePathInCurrentDirectory) {
    const fs::path old_cwd = fs::current_path();
    fs::current_path(dir_);
    const Image img = asymmetric_image(2, 2);
    EXPECT_TRUE(write_png("rel.png", img).ok());
    EXPECT_EQ(must_read_png("rel.png"), img);
    fs::current_path(old_cwd);
    EXPECT_EQ(dir_entries(dir_), std::vector<std::string>{"rel.png"});
}

// ---------------------------------------------------------------------------------------------
// Write failures
// ---------------------------------------------------------------------------------------------

TEST_F(PngIoTest, WriteIntoMissingDirectoryThrowsAndCreatesNothing) {
    const fs::path p = dir_ / "missing" / "x.png";
    expect_png_error([&] { return write_png(p, asymmetric_image(5, 3)); }, p, "No such file");
    EXPECT_FALSE(fs::exists(dir_ / "missing"));
    EXPECT_TRUE(dir_entries(dir_).empty());
}

TEST_F(PngIoTest, WriteOverDirectoryThrows) {
    const fs::path p = dir_ / "sub.png";
    fs::create_directory(p);
    expect_png_error([&] { return write_png(p, asymmetric_image(5, 3)); }, p, "directory");
    EXPECT_TRUE(fs::is_directory(p));
    EXPECT_TRUE(fs::is_empty(p));
    EXPECT_EQ(dir_entries(dir_), std::vector<std::string>{"sub.png"});
}

TEST_F(PngIoTest, WriteOverNonRegularFileThrows) {
    const fs::path p = dir_ / "fifo.png";
    ASSERT_EQ(::mkfifo(p.c_str(), 0600), 0);
    expect_png_error([&] { return write_png(p, asymmetric_image(5, 3)); }, p, "not a regular file");
    EXPECT_TRUE(fs::is_fifo(p));
    EXPECT_EQ(dir_entries(dir_), std::vector<std::string>{"fifo.png"});
}

TEST_F(PngIoTest, InvalidImagesThrow) {
    const fs::path p = dir_ / "bad.png";
    Image empty;
    expect_png_error([&] { return write_png(p, empty); }, p);
    Image zero_height(3, 0);
    expect_png_error([&] { return write_png(p, zero_height); }, p);
    Image negative;
    negative.width = -2;
    negative.height = 2;
    expect_png_error([&] { return write_png(p, negative); }, p);
    Image short_pixels(5, 3);
    short_pixels.pixels.pop_back();
    expect_png_error([&] { return write_png(p, short_pixels); }, p, "invalid image");
    EXPECT_TRUE(dir_entries(dir_).empty());
}

TEST_F(PngIoTest, InvalidTextThrows) {
    const fs::path p = dir_ / "bad.png";
    const Image img = asymmetric_image(5, 3);
    expect_png_error([&] { return write_png(p, img, {{std::string(80, 'k'), "v"}}); }, p, "79");
    expect_png_error([&] { return write_png(p, img, {{"", "v"}}); }, p);
    expect_png_error([&] { return write_png(p, img, {{" lead", "v"}}); }, p);
    expect_png_error([&] { return write_png(p, img, {{"trail ", "v"}}); }, p);
    expect_png_error([&] { return write_png(p, img, {{"two  spaces", "v"}}); }, p);
    expect_png_error([&] { return write_png(p, img, {{"tab\tkey", "v"}}); }, p);
    expect_png_error([&] { return write_png(p, img, {{"k", std::string("a\0b", 3)}}); }, p, "NUL");
    EXPECT_TRUE(dir_entries(dir_).empty());
}

TEST_F(PngIoTest, FailedWriteLeavesExistingFileUntouched) {
    const fs::path p = dir_ / "keep.png";
    must_write_png(p, asymmetric_image(5, 3), {{"k", "v"}});
    const auto before = read_bytes(p);

    Image mismatch(5, 3);
    mismatch.pixels.resize(10);
    expect_png_error([&] { return write_png(p, mismatch); }, p);
    EXPECT_EQ(read_bytes(p), before);

    expect_png_error([&] { return write_png(p, asymmetric_image(2, 2), {{std::string(100, 'x'), "v"}}); },
                     p);
    EXPECT_EQ(read_bytes(p), before);

    // A failure inside libpng, after the temporary file exists: wider than libpng's default
    // user limit of 1,000,000 pixels, so png_set_IHDR rejects it.
    Image too_wide(1'000'001, 1);
    expect_png_error([&] { return write_png(p, too_wide); }, p, "cannot encode PNG");
    EXPECT_EQ(read_bytes(p), before);

    EXPECT_EQ(dir_entries(dir_), std::vector<std::string>{"keep.png"});
}

// ---------------------------------------------------------------------------------------------
// Read failures
// ---------------------------------------------------------------------------------------------

TEST_F(PngIoTest, ReadMissingFileThrows) {
    const fs::path p = dir_ / "nope.png";
    expect_png_error([&] { return read_png(p); }, p, "No such file");
}

TEST_F(PngIoTest, ReadDirectoryThrows) {
    expect_png_error([&] { return read_png(dir_); }, dir_, "directory");
}

TEST_F(PngIoTest, ReadEmptyFileThrows) {
    const fs::path p = dir_ / "empty.png";
    write_bytes(p, {});
    expect_png_error([&] { return read_png(p); }, p, "empty");
}

TEST_F(PngIoTest, ReadTextFileThrows) {
    const fs::path p = dir_ / "notes.png";
    std::ofstream(p) << "this is not a picture\n";
    expect_png_error([&] { return read_png(p); }, p, "not a PNG file");
    const fs::path tiny = dir_ / "tiny.png";
    write_bytes(tiny, {'h', 'i'});
    expect_png_error([&] { return read_png(tiny); }, tiny, "not a PNG file");
}

TEST_F(PngIoTest, ReadTruncatedPngThrows) {
    const fs::path good = dir_ / "good.png";
    must_write_png(good, noisy_image(64, 64));
    auto bytes = read_bytes(good);
    ASSERT_GT(bytes.size(), 1000u);

    const fs::path half = dir_ / "half.png";
    bytes.resize(bytes.size() / 2);
    write_bytes(half, bytes);
    expect_png_error([&] { return read_png(half); }, half, "truncated or corrupt PNG");

    const fs::path sig_only = dir_ / "sig.png";
    bytes.resize(5);
    write_bytes(sig_only, bytes);
    expect_png_error([&] { return read_png(sig_only); }, sig_only, "truncated or corrupt PNG");

    bytes = read_bytes(good);
    bytes.resize(bytes.size() - 6);  // cut inside the IEND chunk
    const fs::path no_end = dir_ / "noend.png";
    write_bytes(no_end, bytes);
    expect_png_error([&] { return read_png(no_end); }, no_end, "truncated or corrupt PNG");
}

TEST_F(PngIoTest, ReadCorruptPngThrows) {
    const fs::path good = dir_ / "good.png";
    must_write_png(good, noisy_image(16, 16));
    auto bytes = read_bytes(good);
    bytes[bytes.size() / 2] ^= 0x5a;  // inside IDAT: CRC error
    const fs::path bad = dir_ / "bad.png";
    write_bytes(bad, bytes);
    expect_png_error([&] { return read_png(bad); }, bad, "truncated or corrupt PNG");

    bytes = read_bytes(good);
    bytes[16] = 0;  // IHDR width = 0 (and CRC mismatch)
    bytes[17] = 0;
    bytes[18] = 0;
    bytes[19] = 0;
    write_bytes(bad, bytes);
    expect_png_error([&] { return read_png(bad); }, bad, "truncated or corrupt PNG");
}

// The CRC-32 of PNG chunks (ISO 3309, as zlib's crc32).
std::uint32_t png_crc(const std::uint8_t* data, std::size_t size) {
    std::uint32_t crc = 0xffffffffu;
    for (std::size_t i = 0; i < size; ++i) {
        crc ^= data[i];
        for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xedb88320u & (0u - (crc & 1u)));
    }
    return crc ^ 0xffffffffu;
}

TEST_F(PngIoTest, AHeaderClaimingAHugeImageIsRefusedBeforeAllocating) {
    const fs::path good = dir_ / "good.png";
    must_write_png(good, noisy_image(4, 4));
    for (const auto& [w, h] : {std::pair{std::uint32_t(kMaxPngSide) + 1, 1u}, std::pair{1u, std::uint32_t(kMaxPngSide) + 1},
                               std::pair{100000u, 100000u}, std::pair{0x7fffffffu, 0x7fffffffu}}) {
        auto bytes = read_bytes(good);
        // IHDR: length at 8, type at 12, width at 16, height at 20, CRC (of type and data) at 29.
        for (int i = 0; i < 4; ++i) {
            bytes[16 + i] = std::uint8_t(w >> (24 - 8 * i));
            bytes[20 + i] = std::uint8_t(h >> (24 - 8 * i));
        }
        const std::uint32_t crc = png_crc(bytes.data() + 12, 17);
        for (int i = 0; i < 4; ++i) bytes[29 + i] = std::uint8_t(crc >> (24 - 8 * i));
        const fs::path huge = dir_ / "huge.png";
        write_bytes(huge, bytes);
        // libpng itself refuses sides over a million; below that, phonglab's limit speaks.
        const std::string why = w > 1000000u || h > 1000000u
                                    ? std::string("truncated or corrupt PNG")
                                    : "unsupported image size " + std::to_string(w) + "x" + std::to_string(h) +
                                          " (phonglab reads PNGs of 1 to " + std::to_string(kMaxPngSide) +
                                          " pixels a side)";
        expect_png_error([&] { return read_png(huge); }, huge, why);
    }
}

// ---------------------------------------------------------------------------------------------
// Files that are not regular files, and files that claim more than they hold: refused at once.
// Each read runs in a child with a deadline, so a regression fails instead of hanging the suite
// (a FIFO blocks an open() for reading until a writer comes) or swelling the test's memory.
// ---------------------------------------------------------------------------------------------

std::string read_png_error(const fs::path& p) {
    const phonglab::Result<Image> image = read_png(p);
    if (!image) return image.error().message;
    return "read " + std::to_string(image->width) + "x" + std::to_string(image->height);
}

TEST_F(PngIoTest, AFifoIsRefusedWithoutBlocking) {
    const fs::path p = dir_ / "pipe.png";
    ASSERT_EQ(::mkfifo(p.c_str(), 0600), 0);
    const child::Outcome outcome = child::run([&] { return read_png_error(p); }, 5s);
    ASSERT_TRUE(outcome.finished) << "read_png blocked on a FIFO: " << outcome.text;
    EXPECT_EQ(outcome.text, p.string() + ": is a FIFO (named pipe), not a regular file");
}

TEST_F(PngIoTest, ACharacterDeviceIsRefusedWithoutReadingIt) {
    const child::Outcome outcome = child::run([&] { return read_png_error("/dev/zero"); }, 5s);
    ASSERT_TRUE(outcome.finished) << outcome.text;
    EXPECT_EQ(outcome.text, "/dev/zero: is a character device, not a regular file");
}

// The IHDR of a 4x4 picture rewritten to claim 16384 x 16384 (CRC mended): the 1 GiB buffer for
// that picture must not be allocated (zero-filled) for a file of a few hundred bytes.
TEST_F(PngIoTest, AHeaderClaimingMoreThanTheFileCanHoldIsRefusedBeforeAllocating) {
    const fs::path good = dir_ / "good.png";
    must_write_png(good, noisy_image(4, 4), {{"Comment", std::string(1600, 'y')}});
    std::vector<chunks::Chunk> parts = chunks::split(chunks::read_file(good));
    ASSERT_EQ(parts.front().type, "IHDR");
    for (int i = 0; i < 4; ++i) {
        parts.front().data[std::size_t(i)] = std::uint8_t(16384u >> (24 - 8 * i));
        parts.front().data[std::size_t(4 + i)] = std::uint8_t(16384u >> (24 - 8 * i));
    }
    const fs::path forged = dir_ / "forged.png";
    chunks::write_file(forged, chunks::join(parts));
    const std::uintmax_t size = fs::file_size(forged);
    ASSERT_LT(size, 2000u);
    const child::Outcome outcome = child::run([&] { return read_png_error(forged); }, 5s);
    ASSERT_TRUE(outcome.finished) << outcome.text;
    EXPECT_EQ(outcome.text, forged.string() +
                                ": truncated or corrupt PNG: the header claims 16384x16384 pixels, which take at "
                                "least 1040463 bytes even at deflate's best ratio (1032:1), but the file is " +
                                std::to_string(size) + " bytes");
    EXPECT_LT(outcome.peak_growth_kib, 64 * 1024) << "the claimed picture was allocated";
    EXPECT_LT(outcome.seconds, 1.0);
}

// The bound with numbers: the image data of a 16384 x 16384 RGBA picture is 16384 rows of a
// filter byte and 65536 bytes, 1,073,758,208 bytes; at 1032:1 that is 1,040,463 bytes. Measured
// (not in a test: 18 s and 2 GiB): write_png() of a solid 16384 x 16384 picture, libpng at level
// 6, is 1,095,571 bytes; zlib at level 9 compresses the same filtered rows to 1,071,231 bytes.
// Both are above the bound, as every valid file is.
TEST(PngBound, IsTheImageDataAtDeflatesBestRatio) {
    EXPECT_EQ(min_png_file_bytes(16384, 16384, 32), 1040463u);
    EXPECT_LT(min_png_file_bytes(16384, 16384, 32), 1071231u);
    EXPECT_EQ(min_png_file_bytes(4096, 4096, 32), (4096u + 4096u * 4096u * 4u) / 1032u);
    EXPECT_EQ(min_png_file_bytes(1, 1, 1), 0u);
    EXPECT_EQ(min_png_file_bytes(16384, 16384, 1), (16384u + 16384u * 16384u / 8u) / 1032u);
    EXPECT_EQ(min_png_file_bytes(0xffffffffu, 0xffffffffu, 64), UINTMAX_MAX / 1032);  // saturates
}

// A real, highly compressible picture as libpng writes it passes the bound and reads back.
TEST_F(PngIoTest, ASolidPictureAsLibpngWritesItIsWithinTheBound) {
    const Image solid = solid_image(4096, 4096, 200, 120, 40);
    const fs::path p = dir_ / "solid.png";
    must_write_png(p, solid);
    EXPECT_GT(fs::file_size(p), min_png_file_bytes(4096, 4096, 32));  // 75,737 > 65,031 bytes
    EXPECT_TRUE(must_read_png(p) == solid);
}

// ---------------------------------------------------------------------------------------------
// Text chunks: held to kMaxPngTextBytes, and those libpng drops are said
// ---------------------------------------------------------------------------------------------

TEST_F(PngIoTest, ATextChunkLibpngDroppedIsReportedAndLeftOut) {
    const fs::path good = dir_ / "good.png";
    must_write_png(good, asymmetric_image(5, 3), {{"Comment", "kept"}, {"Title", "a title"}});
    std::vector<chunks::Chunk> parts = chunks::split(chunks::read_file(good));
    chunks::Chunk* title = chunks::find_text(parts, "Title");
    ASSERT_NE(title, nullptr);
    title->data.back() ^= 0x20;  // the CRC left as it was
    title->keep_crc = true;
    const fs::path bad = dir_ / "bad.png";
    chunks::write_file(bad, chunks::join(parts));
    PngText text;
    std::vector<std::string> dropped{"stale"};
    EXPECT_EQ(must_read_png(bad, &text, &dropped), asymmetric_image(5, 3));
    EXPECT_EQ(text, (PngText{{"Comment", "kept"}}));
    EXPECT_EQ(dropped, std::vector<std::string>{"tEXt \"Title\": CRC error"});
}

TEST_F(PngIoTest, WarningsAboutOtherChunksAreNotDroppedText) {
    const fs::path good = dir_ / "good.png";
    must_write_png(good, asymmetric_image(5, 3), {{"Comment", "kept"}});
    std::vector<chunks::Chunk> parts = chunks::split(chunks::read_file(good));
    chunks::Chunk unknown{"prVt", {1, 2, 3}};  // an unknown ancillary chunk with a bad CRC
    unknown.keep_crc = true;
    unknown.crc = 0;
    parts.insert(parts.begin() + 1, unknown);
    const fs::path p = dir_ / "unknown.png";
    chunks::write_file(p, chunks::join(parts));
    PngText text;
    std::vector<std::string> dropped;
    EXPECT_EQ(must_read_png(p, &text, &dropped), asymmetric_image(5, 3));
    EXPECT_EQ(text, (PngText{{"Comment", "kept"}}));
    EXPECT_TRUE(dropped.empty()) << dropped.front();
}

TEST_F(PngIoTest, TextIsHeldToTheLimit) {
    const std::string at_limit(kMaxPngTextBytes, 'a');
    const std::string over_limit(kMaxPngTextBytes + 100, 'b');  // a chunk within kMaxPngTextChunkBytes
    const fs::path p = dir_ / "limit.png";
    must_write_png(p, asymmetric_image(2, 2), {{"at", at_limit}, {"over", over_limit}});
    PngText text;
    std::vector<std::string> dropped;
    must_read_png(p, &text, &dropped);
    EXPECT_EQ(text.size(), 1u);
    EXPECT_TRUE(text["at"] == at_limit);
    EXPECT_EQ(dropped, std::vector<std::string>{"tEXt \"over\": 1048676 bytes of text, over the 1048576-byte limit"});
}

// A text chunk too large to be read is refused when its length is read, before libpng
// allocates it (libpng 1.6.39 only warns, "chunk data is too large", then reads it whole).
TEST_F(PngIoTest, ATextChunkTooLargeToReadIsRefusedUnread) {
    const fs::path p = dir_ / "huge-text.png";
    // 32 MiB of text against a bound of 8 MiB of growth: room for the sanitizers' own overhead
    // (3 MiB seen under ASan), none for reading the chunk.
    must_write_png(p, asymmetric_image(2, 2), {{"Comment", std::string(std::size_t{32} << 20, 'c')}});
    const std::string chunk = std::to_string(std::string("Comment").size() + 1 + (std::size_t{32} << 20));
    const child::Outcome outcome = child::run([&] { return read_png_error(p); }, 5s);
    ASSERT_TRUE(outcome.finished) << outcome.text;
    EXPECT_EQ(outcome.text, p.string() + ": a tEXt chunk of " + chunk + " bytes, over the " +
                                std::to_string(kMaxPngTextChunkBytes) +
                                "-byte limit for PNG text chunks (1048576 bytes of text and room for its keyword); "
                                "not read");
    EXPECT_LT(outcome.peak_growth_kib, 8 * 1024) << "the chunk was read";
}

TEST(ImageSize, WidthTimesHeightTimesFourCannotOverflow) {
    EXPECT_EQ(Image(16384, 2).pixels.size(), std::size_t{16384} * 2 * 4);
    EXPECT_THROW(Image(16385, 16384), std::length_error);
    EXPECT_THROW(Image(-1, 4), std::length_error);
    EXPECT_THROW(Image(4, -1), std::length_error);
    EXPECT_THROW(Image(0x7fffffff, 0x7fffffff), std::length_error);
    try {
        Image(100000, 100000);
        ADD_FAILURE() << "made";
    } catch (const std::length_error& e) {
        EXPECT_STREQ(e.what(), "an image of 100000x100000 pixels: phonglab handles at most 268435456 (16384 x 16384)");
    }
    EXPECT_EQ(Image(0, 7).pixels.size(), 0u);
}

// ---------------------------------------------------------------------------------------------
// Conversions of foreign PNGs
// ---------------------------------------------------------------------------------------------

TEST_F(PngIoTest, ReadsRgbWithoutAlphaAsOpaqueRgba) {
    HandPng png;
    png.width = 3;
    png.height = 2;
    png.color_type = 2;  // RGB
    png.rows = {{255, 0, 0, 0, 255, 0, 0, 0, 255}, {1, 2, 3, 4, 5, 6, 7, 8, 9}};
    const fs::path p = dir_ / "rgb.png";
    write_bytes(p, png.encode());
    const Image img = must_read_png(p);
    ASSERT_EQ(img.width, 3);
    ASSERT_EQ(img.height, 2);
    expect_pixel(img, 0, 0, 255, 0, 0, 255);
    expect_pixel(img, 1, 0, 0, 255, 0, 255);
    expect_pixel(img, 2, 0, 0, 0, 255, 255);
    expect_pixel(img, 0, 1, 1, 2, 3, 255);
    expect_pixel(img, 2, 1, 7, 8, 9, 255);
}

TEST_F(PngIoTest, ReadsGreyAsOpaqueRgba) {
    HandPng png;
    png.width = 2;
    png.height = 2;
    png.color_type = 0;  // grey
    png.rows = {{0, 100}, {200, 255}};
    const fs::path p = dir_ / "grey.png";
    write_bytes(p, png.encode());
    const Image img = must_read_png(p);
    ASSERT_EQ(img.width, 2);
    ASSERT_EQ(img.height, 2);
    expect_pixel(img, 0, 0, 0, 0, 0, 255);
    expect_pixel(img, 1, 0, 100, 100, 100, 255);
    expect_pixel(img, 0, 1, 200, 200, 200, 255);
    expect_pixel(img, 1, 1, 255, 255, 255, 255);
}

TEST_F(PngIoTest, ReadsLowBitDepthGrey) {
    HandPng png;
    png.width = 4;
    png.height = 1;
    png.color_type = 0;
    png.bit_depth = 2;
    png.rows = {{0b00011011}};  // 0, 1, 2, 3 -> 0, 85, 170, 255
    const fs::path p = dir_ / "grey2.png";
    write_bytes(p, png.encode());
    const Image img = must_read_png(p);
    ASSERT_EQ(img.width, 4);
    expect_pixel(img, 0, 0, 0, 0, 0, 255);
    expect_pixel(img, 1, 0, 85, 85, 85, 255);
    expect_pixel(img, 2, 0, 170, 170, 170, 255);
    expect_pixel(img, 3, 0, 255, 255, 255, 255);
}

TEST_F(PngIoTest, ReadsGreyAlpha) {
    HandPng png;
    png.width = 2;
    png.height = 1;
    png.color_type = 4;  // grey + alpha
    png.rows = {{50, 0, 150, 128}};
    const fs::path p = dir_ / "ga.png";
    write_bytes(p, png.encode());
    const Image img = must_read_png(p);
    expect_pixel(img, 0, 0, 50, 50, 50, 0);
    expect_pixel(img, 1, 0, 150, 150, 150, 128);
}

TEST_F(PngIoTest, ReadsPaletteWithAndWithoutTransparency) {
    HandPng png;
    png.width = 3;
    png.height = 1;
    png.color_type = 3;  // palette
    png.plte = {10, 20, 30, 40, 50, 60, 70, 80, 90};
    png.rows = {{2, 0, 1}};
    const fs::path p = dir_ / "pal.png";
    write_bytes(p, png.encode());
    Image img = must_read_png(p);
    expect_pixel(img, 0, 0, 70, 80, 90, 255);
    expect_pixel(img, 1, 0, 10, 20, 30, 255);
    expect_pixel(img, 2, 0, 40, 50, 60, 255);

    png.trns = {0, 128};  // entry 2 stays opaque
    write_bytes(p, png.encode());
    img = must_read_png(p);
    expect_pixel(img, 0, 0, 70, 80, 90, 255);
    expect_pixel(img, 1, 0, 10, 20, 30, 0);
    expect_pixel(img, 2, 0, 40, 50, 60, 128);
}

TEST_F(PngIoTest, Reads16BitRgbAsEightBit) {
    HandPng png;
    png.width = 2;
    png.height = 1;
    png.color_type = 2;
    png.bit_depth = 16;
    png.rows = {{0xff, 0xff, 0x00, 0x00, 0x80, 0x00, 0x12, 0x34, 0xab, 0xcd, 0x00, 0xff}};
    const fs::path p = dir_ / "rgb16.png";
    write_bytes(p, png.encode());
    const Image img = must_read_png(p);
    ASSERT_EQ(img.width, 2);
    const std::uint8_t* a = img.at(0, 0);
    EXPECT_EQ(a[0], 255);
    EXPECT_EQ(a[1], 0);
    EXPECT_NEAR(a[2], 128, 1);
    EXPECT_EQ(a[3], 255);
    const std::uint8_t* b = img.at(1, 0);
    EXPECT_NEAR(b[0], 0x12, 1);
    EXPECT_NEAR(b[1], 0xab, 1);
    EXPECT_NEAR(b[2], 0x01, 1);
    EXPECT_EQ(b[3], 255);
}

TEST_F(PngIoTest, ReadsTextAfterImageDataAndLatin1) {
    HandPng png;
    png.width = 1;
    png.height = 1;
    png.color_type = 2;
    png.rows = {{1, 2, 3}};
    png.text_after_idat = {{"Comment", "after IDAT"}, {"Author", "Jos\xe9"}};  // Latin-1 é
    const fs::path p = dir_ / "late.png";
    write_bytes(p, png.encode());
    PngText text;
    const Image img = must_read_png(p, &text);
    expect_pixel(img, 0, 0, 1, 2, 3, 255);
    const PngText expected{{"Comment", "after IDAT"}, {"Author", "Jos\xc3\xa9"}};
    EXPECT_EQ(text, expected);
}

}  // namespace

#include "core/imaging/png_io.hpp"

#include "core/support/atomic_file.hpp"
#include "core/support/file_read.hpp"
#include "core/support/result.hpp"
#include "core/support/utf8.hpp"

#include <png.h>

#include <algorithm>
#include <cerrno>
#include <csetjmp>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include <sys/stat.h>

namespace phonglab {
namespace {

// ---------------------------------------------------------------------------------------------
// libpng glue. libpng reports fatal errors through png_error(), which calls our error callback;
// the callback records the message and longjmps back to the setjmp in one of the small C-style
// functions below. Those functions hold only trivially destructible locals, and nothing they
// hold is modified between setjmp and a possible longjmp, so the jump is well defined. Every
// C++ object (vectors, strings, RAII guards) lives in the callers. The callbacks libpng calls
// (reading, warnings) may run C++ code, but it ends before they return or call png_error(),
// and no exception leaves them.
// ---------------------------------------------------------------------------------------------

constexpr std::size_t kMessageSize = 256;

// Where a read is in the file's chunks, followed from the bytes libpng asks for: after the
// signature, each chunk is a 4-byte length, a 4-byte type, its data and a 4-byte CRC. libpng
// reads a chunk's length and type in one call, before it allocates anything for the chunk, so a
// text chunk too large to read is refused there; and a warning libpng gives is about the chunk
// being read when it comes.
struct ChunkTracker {
    unsigned char header[8] = {};
    std::size_t header_fill = 0;
    std::uint64_t data_length = 0;  // of the current chunk
    std::uint64_t left = 0;         // bytes of the current chunk's data and CRC not read yet
    char type[5] = {};
    bool text = false;              // the current chunk is tEXt, zTXt or iTXt
    int text_chunks = 0;            // text chunks begun so far
    int stored_before = 0;          // text chunks libpng held when the current one began
    bool reported = false;          // the current text chunk has a line in `dropped`
    char keyword[80] = {};          // the current text chunk's keyword, as far as read
    std::size_t keyword_length = 0;
    bool keyword_done = false;
};

// Shared by the error callbacks (error_ptr) and the I/O callbacks (io_ptr).
struct PngContext {
    InputFile* in = nullptr;                   // reading: the file
    png_infop info = nullptr;                  // reading: where libpng keeps the text it took
    std::vector<unsigned char>* out = nullptr; // writing: the encoded bytes
    bool io_failed = false;       // a read failed (the InputFile says why)
    bool text_too_large = false;  // a text chunk over kMaxPngTextChunkBytes (the message says which)
    ChunkTracker chunks;
    std::vector<std::string> dropped;  // one line per text chunk libpng did not keep
    char message[kMessageSize] = {};
};

[[noreturn]] void on_png_error(png_structp png, png_const_charp message) {
    auto* ctx = static_cast<PngContext*>(png_get_error_ptr(png));
    if (ctx != nullptr) {
        std::snprintf(ctx->message, sizeof ctx->message, "%s",
                      message != nullptr ? message : "unknown libpng error");
    }
    png_longjmp(png, 1);
}

// One line for the text chunk being read, which libpng did not keep: its type, its keyword (as
// far as it was read) and why. Called from libpng's callbacks: it must not throw through them.
void report_dropped_text(PngContext* ctx, std::string_view why) noexcept {
    ChunkTracker& t = ctx->chunks;
    if (t.reported) return;
    t.reported = true;
    try {
        std::string line = t.type;
        if (t.keyword_length > 0) {
            line += " \"" + printable_field(std::string_view(t.keyword, t.keyword_length), 80) + "\"";
        }
        // libpng's chunk warnings start with the chunk's type ("tEXt: CRC error").
        const std::string prefix = std::string(t.type) + ": ";
        if (why.substr(0, prefix.size()) == prefix) why.remove_prefix(prefix.size());
        line += ": " + printable_field(why, 120);
        const bool compressed = std::strcmp(t.type, "tEXt") != 0;
        if (compressed && why == "truncated") {
            line += " (its text is cut short, or inflates to more than " + std::to_string(kMaxPngTextBytes) + " bytes)";
        }
        if (why == "no space in chunk cache") {
            line += " (phonglab reads at most " + std::to_string(kMaxPngTextChunks) + " text chunks)";
        }
        ctx->dropped.push_back(std::move(line));
    } catch (...) {
        // Out of memory for a message: the chunk is still left out of the text.
    }
}

int stored_text_chunks(const PngContext* ctx, png_structp png) {
    return ctx->info != nullptr ? png_get_text(png, ctx->info, nullptr, nullptr) : 0;
}

// Warnings about text chunks mean libpng dropped the chunk: a CRC error, compressed text that
// inflates past the limit (png_set_chunk_malloc_max), no room left for more chunks
// (png_set_chunk_cache_max). Others (unknown chunks, harmless profile quirks, ...) are not
// failures; they stay quiet.
void on_png_warning(png_structp png, png_const_charp message) {
    auto* ctx = static_cast<PngContext*>(png_get_error_ptr(png));
    if (ctx == nullptr || !ctx->chunks.text) return;
    report_dropped_text(ctx, message != nullptr ? message : "unknown libpng warning");
}

// Called when the next chunk begins (a PNG ends with IEND, so every text chunk has one after
// it): a text chunk that ended without libpng keeping it or saying why (past the chunk cache,
// libpng skips chunks without a word) gets its line too.
void finish_chunk(PngContext* ctx, png_structp png) noexcept {
    const ChunkTracker& t = ctx->chunks;
    if (t.text && !t.reported && stored_text_chunks(ctx, png) == t.stored_before) {
        char why[kMessageSize];
        std::snprintf(why, sizeof why, "skipped (phonglab reads at most %d text chunks)", kMaxPngTextChunks);
        report_dropped_text(ctx, why);
    }
}

void follow_chunks(png_structp png, PngContext* ctx, const unsigned char* data, std::size_t length) {
    ChunkTracker& t = ctx->chunks;
    while (length > 0) {
        if (t.left == 0) {  // in a chunk's length and type
            const std::size_t take = std::min(length, sizeof t.header - t.header_fill);
            std::memcpy(t.header + t.header_fill, data, take);
            t.header_fill += take;
            data += take;
            length -= take;
            if (t.header_fill < sizeof t.header) continue;
            finish_chunk(ctx, png);
            t.header_fill = 0;
            t.data_length = png_get_uint_32(t.header);
            std::memcpy(t.type, t.header + 4, 4);
            t.left = t.data_length + 4;
            t.text = std::strcmp(t.type, "tEXt") == 0 || std::strcmp(t.type, "zTXt") == 0 ||
                     std::strcmp(t.type, "iTXt") == 0;
            t.reported = false;
            t.keyword_length = 0;
            t.keyword_done = false;
            if (!t.text) continue;
            ++t.text_chunks;
            t.stored_before = stored_text_chunks(ctx, png);
            if (t.data_length > kMaxPngTextChunkBytes) {
                char why[kMessageSize];
                std::snprintf(why, sizeof why,
                              "a %s chunk of %llu bytes, over the %zu-byte limit for PNG text chunks (%zu bytes of "
                              "text and room for its keyword); not read",
                              t.type, static_cast<unsigned long long>(t.data_length), kMaxPngTextChunkBytes,
                              kMaxPngTextBytes);
                ctx->text_too_large = true;
                png_error(png, why);
            }
        } else {  // in its data (the keyword first, for a text chunk) or its CRC
            const std::uint64_t offset = t.data_length + 4 - t.left;
            const std::size_t take = static_cast<std::size_t>(std::min<std::uint64_t>(length, t.left));
            for (std::size_t i = 0; t.text && !t.keyword_done && i < take; ++i) {
                const char c = static_cast<char>(data[i]);
                if (offset + i >= t.data_length || c == '\0' || t.keyword_length == sizeof t.keyword - 1) {
                    t.keyword_done = true;
                } else {
                    t.keyword[t.keyword_length++] = c;
                }
            }
            t.left -= take;
            data += take;
            length -= take;
        }
    }
}

void on_png_read(png_structp png, png_bytep data, png_size_t length) {
    auto* ctx = static_cast<PngContext*>(png_get_io_ptr(png));
    std::size_t got = 0;
    while (got < length) {
        const long long n = ctx->in->read(reinterpret_cast<char*>(data) + got, length - got);
        if (n < 0) {
            ctx->io_failed = true;
            png_error(png, "read error");
        }
        if (n == 0) break;
        got += static_cast<std::size_t>(n);
    }
    if (got != length) png_error(png, "unexpected end of file");
    follow_chunks(png, ctx, data, length);
}

// Encoding goes to memory; the file is written in one atomic step afterwards.
void on_png_write(png_structp png, png_bytep data, png_size_t length) {
    auto* ctx = static_cast<PngContext*>(png_get_io_ptr(png));
    ctx->out->insert(ctx->out->end(), data, data + length);
}

void on_png_flush(png_structp) {}

struct WriteJob {
    png_uint_32 width;
    png_uint_32 height;
    png_bytepp rows;     // height pointers, top-down
    png_textp text;      // may be null when num_text == 0
    int num_text;
};

// Returns true on success; on failure the message is in the context.
bool encode_png(png_structp png, png_infop info, const WriteJob* job) {
    if (setjmp(png_jmpbuf(png))) {
        return false;
    }
    // zlib level 6 on unfiltered rows. libpng's adaptive filtering (its default) cost most of
    // the encoding and did not pay for itself on phonglab's pictures (smooth shading on a flat
    // background): `phonglab render --timings`, 512x512 default preset, 26.8 ms and 59.4 KB
    // adaptive, 9.5 ms and 53.7 KB unfiltered; the gold teapot at 1024x1024, 53.2 ms and 106 KB
    // against 19.8 ms and 116 KB. (Level 1 unfiltered: 6.0 ms, 89.5 KB.)
    png_set_compression_level(png, 6);
    png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_NONE);
    png_set_IHDR(png, info, job->width, job->height, 8, PNG_COLOR_TYPE_RGB_ALPHA,
                 PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    if (job->num_text > 0) {
        png_set_text(png, info, job->text, job->num_text);
    }
    png_write_info(png, info);
    png_write_image(png, job->rows);
    png_write_end(png, info);
    return true;
}

struct ReadHeader {
    png_uint_32 width;
    png_uint_32 height;
    unsigned file_bits_per_pixel;  // as the file stores them, before the conversion
    png_size_t rowbytes;
    int channels;
    int bit_depth;
};

// Reads the chunks before the image data and sets up the conversion to 8-bit RGBA.
bool decode_png_header(png_structp png, png_infop info, ReadHeader* header) {
    if (setjmp(png_jmpbuf(png))) {
        return false;
    }
    png_set_sig_bytes(png, 8);
    png_read_info(png, info);

    const int color_type = png_get_color_type(png, info);
    const int bit_depth = png_get_bit_depth(png, info);
    header->file_bits_per_pixel = static_cast<unsigned>(bit_depth * png_get_channels(png, info));
    const bool has_trns = png_get_valid(png, info, PNG_INFO_tRNS) != 0;

    png_set_expand(png);  // palette -> RGB, grey < 8 bit -> 8 bit, tRNS -> alpha
    if (bit_depth == 16) {
#ifdef PNG_READ_SCALE_16_TO_8_SUPPORTED
        png_set_scale_16(png);
#else
        png_set_strip_16(png);
#endif
    }
    if ((color_type & PNG_COLOR_MASK_COLOR) == 0) {
        png_set_gray_to_rgb(png);
    }
    if ((color_type & PNG_COLOR_MASK_ALPHA) == 0 && !has_trns) {
        png_set_add_alpha(png, 0xff, PNG_FILLER_AFTER);
    }
    png_set_interlace_handling(png);
    png_read_update_info(png, info);

    header->width = png_get_image_width(png, info);
    header->height = png_get_image_height(png, info);
    header->rowbytes = png_get_rowbytes(png, info);
    header->channels = png_get_channels(png, info);
    header->bit_depth = png_get_bit_depth(png, info);
    return true;
}

// Reads the image data and every chunk after it (text chunks may follow IDAT) up to IEND.
bool decode_png_body(png_structp png, png_infop info, png_bytepp rows) {
    if (setjmp(png_jmpbuf(png))) {
        return false;
    }
    png_read_image(png, rows);
    png_read_end(png, info);
    return true;
}

// ---------------------------------------------------------------------------------------------
// C++ side.
// ---------------------------------------------------------------------------------------------

Error fail(const std::filesystem::path& path, const std::string& what) {
    return Error{path.string() + ": " + what};
}


struct WriteStructs {
    png_structp png = nullptr;
    png_infop info = nullptr;
    WriteStructs() = default;
    WriteStructs(const WriteStructs&) = delete;
    WriteStructs& operator=(const WriteStructs&) = delete;
    ~WriteStructs() {
        if (png != nullptr) {
            png_destroy_write_struct(&png, info != nullptr ? &info : nullptr);
        }
    }
};

struct ReadStructs {
    png_structp png = nullptr;
    png_infop info = nullptr;
    ReadStructs() = default;
    ReadStructs(const ReadStructs&) = delete;
    ReadStructs& operator=(const ReadStructs&) = delete;
    ~ReadStructs() {
        if (png != nullptr) {
            png_destroy_read_struct(&png, info != nullptr ? &info : nullptr, nullptr);
        }
    }
};

// Keywords: 1-79 printable ASCII characters, no leading, trailing or doubled spaces (the PNG
// rules, restricted to ASCII so that the Latin-1 keyword reads back as the same UTF-8 string).
Status check_keyword(const std::filesystem::path& path, const std::string& keyword) {
    if (keyword.empty()) {
        return fail(path, "empty text keyword");
    }
    if (keyword.size() > 79) {
        return fail(path, "text keyword longer than 79 characters: \"" +
                              printable_field(keyword, 79) + "\"");
    }
    for (std::size_t i = 0; i < keyword.size(); ++i) {
        const auto c = static_cast<unsigned char>(keyword[i]);
        const bool bad_space = c == ' ' && (i == 0 || i + 1 == keyword.size() || keyword[i - 1] == ' ');
        if (c < 0x20 || c > 0x7e || bad_space) {
            return fail(path, "invalid text keyword \"" + printable_field(keyword, 79) +
                                  "\" (printable ASCII, no leading, trailing or repeated spaces)");
        }
    }
    return {};
}

bool is_ascii(const std::string& s) {
    for (const char ch : s) {
        if (static_cast<unsigned char>(ch) >= 0x80) {
            return false;
        }
    }
    return true;
}

// What write_png() checks before it touches the file system: the image's size and pixels, the
// text's keywords and values.
Status check_png_input(const std::filesystem::path& path, const Image& image, const PngText& text) {
    if (image.width <= 0 || image.height <= 0) {
        return fail(path, "invalid image size " + std::to_string(image.width) + "x" +
                              std::to_string(image.height));
    }
    const std::size_t expected =
        static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height) * 4;
    if (image.pixels.size() != expected) {
        return fail(path, "invalid image: " + std::to_string(image.width) + "x" +
                              std::to_string(image.height) + " needs " + std::to_string(expected) +
                              " bytes of RGBA pixels, has " + std::to_string(image.pixels.size()));
    }
    for (const auto& [keyword, value] : text) {
        if (Status checked = check_keyword(path, keyword); !checked) return checked;
        if (value.find('\0') != std::string::npos) {
            return fail(path, "text for keyword \"" + printable_field(keyword, 79) +
                                  "\" contains a NUL character");
        }
    }
    return {};
}

// libpng's text entries for `text` (pointing into it): tEXt for ASCII, iTXt (UTF-8) otherwise.
std::vector<png_text> text_chunks(const PngText& text) {
    std::vector<png_text> chunks;
    chunks.reserve(text.size());
    for (const auto& [keyword, value] : text) {
        png_text t{};
        t.key = const_cast<png_charp>(keyword.c_str());
        t.text = const_cast<png_charp>(value.c_str());
        if (is_ascii(value)) {
            t.compression = PNG_TEXT_COMPRESSION_NONE;  // tEXt
            t.text_length = value.size();
        } else {
            t.compression = PNG_ITXT_COMPRESSION_NONE;  // iTXt, UTF-8
            t.itxt_length = value.size();
            t.lang = const_cast<png_charp>("");
            t.lang_key = const_cast<png_charp>("");
        }
        chunks.push_back(t);
    }
    return chunks;
}

// The PNG file's bytes for a checked image and text.
Result<std::vector<unsigned char>> encode(const std::filesystem::path& path, const Image& image,
                                          const PngText& text) {
    std::vector<png_bytep> rows(static_cast<std::size_t>(image.height));
    for (std::size_t y = 0; y < rows.size(); ++y) {
        rows[y] = const_cast<png_bytep>(image.pixels.data() + y * image.width * 4);
    }
    std::vector<png_text> chunks = text_chunks(text);

    std::vector<unsigned char> encoded;
    PngContext ctx;
    ctx.out = &encoded;
    WriteStructs ws;
    ws.png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &ctx, on_png_error, on_png_warning);
    if (ws.png == nullptr) {
        return fail(path, "cannot create libpng write structure");
    }
    ws.info = png_create_info_struct(ws.png);
    if (ws.info == nullptr) {
        return fail(path, "cannot create libpng info structure");
    }
    png_set_write_fn(ws.png, &ctx, on_png_write, on_png_flush);

    const WriteJob job{static_cast<png_uint_32>(image.width), static_cast<png_uint_32>(image.height),
                       rows.data(), chunks.empty() ? nullptr : chunks.data(),
                       static_cast<int>(chunks.size())};
    if (!encode_png(ws.png, ws.info, &job)) {
        return fail(path, std::string("cannot encode PNG: ") + ctx.message);
    }
    return encoded;
}

}  // namespace

Status write_png(const std::filesystem::path& path, const Image& image, const PngText& text) {
    // Everything that can be checked is, before the file system is touched.
    if (Status checked = check_png_input(path, image, text); !checked) return checked;
    Result<std::vector<unsigned char>> encoded = encode(path, image, text);
    if (!encoded) return encoded.error();
    const std::string_view bytes(reinterpret_cast<const char*>(encoded->data()), encoded->size());
    if (const auto written = write_file_atomically(path, bytes); !written) {
        return fail(path, written.error().describe());
    }
    return {};
}

std::uintmax_t min_png_file_bytes(std::uint32_t width, std::uint32_t height, unsigned bits_per_pixel) {
    constexpr std::uintmax_t kBestDeflateRatio = 1032;
    constexpr std::uintmax_t kMax = UINTMAX_MAX;
    const std::uintmax_t row_bits = std::uintmax_t{width} * bits_per_pixel;
    if (height != 0 && row_bits > (kMax - height) / height) return kMax / kBestDeflateRatio;
    const std::uintmax_t image_data = height + row_bits * height / 8;
    return image_data / kBestDeflateRatio;
}

namespace {

// The text chunks libpng kept, into `text` (when given; a later chunk of the same keyword wins);
// one line in `dropped` for each whose text is over kMaxPngTextBytes.
void collect_text(png_structp png, png_infop info, PngText* text, std::vector<std::string>& dropped) {
    png_textp chunks = nullptr;
    const int count = png_get_text(png, info, &chunks, nullptr);
    for (int i = 0; i < count; ++i) {
        const png_text& t = chunks[i];
        if (t.key == nullptr) {
            continue;
        }
        const std::string keyword = latin1_to_utf8(t.key);
        const bool itxt = t.compression == PNG_ITXT_COMPRESSION_NONE || t.compression == PNG_ITXT_COMPRESSION_zTXt;
        const std::size_t length = t.text == nullptr ? 0 : itxt ? t.itxt_length : t.text_length;
        if (length > kMaxPngTextBytes) {  // inflated to just under libpng's limit, over this one
            const char* type = itxt ? "iTXt" : t.compression == PNG_TEXT_COMPRESSION_zTXt ? "zTXt" : "tEXt";
            dropped.push_back(std::string(type) + " \"" + printable_field(keyword, 80) + "\": " +
                                  std::to_string(length) + " bytes of text, over the " +
                                  std::to_string(kMaxPngTextBytes) + "-byte limit");
            continue;
        }
        if (text == nullptr) continue;
        std::string value;
        if (t.text != nullptr) {
            const std::string_view stored(t.text, length);
            value = itxt ? std::string(stored) : latin1_to_utf8(stored);
        }
        text->insert_or_assign(keyword, std::move(value));  // a later chunk wins
    }
}

// Opens the file. A missing file and a folder keep the words these messages have always had;
// InputFile refuses the rest (FIFOs, devices, sizes) at once, without blocking.
Result<InputFile> open_png(const std::filesystem::path& path) {
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0) return fail(path, "cannot open: " + errno_text(errno));
    if (S_ISDIR(st.st_mode)) return fail(path, "is a directory");
    InputFile file = InputFile::open(path, kMaxPngFileBytes, "PNG files");
    if (!file.is_open()) return fail(path, file.error());
    return file;
}

// Reads and checks the 8-byte PNG signature.
Status read_signature(const std::filesystem::path& path, InputFile& file) {
    png_byte signature[8] = {};
    std::size_t got = 0;
    while (got < sizeof signature) {
        const long long n = file.read(reinterpret_cast<char*>(signature) + got, sizeof signature - got);
        if (n < 0) return fail(path, file.error());
        if (n == 0) break;
        got += static_cast<std::size_t>(n);
    }
    if (got == 0) {
        return fail(path, "empty file, not a PNG file");
    }
    if (png_sig_cmp(signature, 0, got) != 0) {
        return fail(path, "not a PNG file");
    }
    if (got < sizeof signature) {
        return fail(path, "truncated or corrupt PNG: unexpected end of file");
    }
    return {};
}

// Creates libpng's read structures around `ctx`, with the limits on text chunks.
Status start_reading(const std::filesystem::path& path, ReadStructs& rs, PngContext& ctx) {
    rs.png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &ctx, on_png_error, on_png_warning);
    if (rs.png == nullptr) {
        return fail(path, "cannot create libpng read structure");
    }
    rs.info = png_create_info_struct(rs.png);
    if (rs.info == nullptr) {
        return fail(path, "cannot create libpng info structure");
    }
    ctx.info = rs.info;
    png_set_read_fn(rs.png, &ctx, on_png_read);
    // Compressed text inflates to at most this (libpng drops the chunk, with a warning); and at
    // most kMaxPngTextChunks text chunks are kept: libpng counts this value down once per chunk
    // and drops the chunk that brings it to 1, then skips the rest.
    png_set_chunk_malloc_max(rs.png, kMaxPngTextChunkBytes);
    png_set_chunk_cache_max(rs.png, kMaxPngTextChunks + 2);
    return {};
}

// Checks the header's size, before anything is allocated (a 24-byte header can claim
// 2^31 x 2^31 pixels), against the limits and against what the file can hold.
Status check_header(const std::filesystem::path& path, const ReadHeader& header,
                    std::uintmax_t file_size) {
    if (header.width == 0 || header.height == 0 || header.width > png_uint_32(kMaxPngSide) ||
        header.height > png_uint_32(kMaxPngSide)) {
        return fail(path, "unsupported image size " + std::to_string(header.width) + "x" +
                              std::to_string(header.height) + " (phonglab reads PNGs of 1 to " +
                              std::to_string(kMaxPngSide) + " pixels a side)");
    }
    // And a file too small to hold the picture its header claims is not given its buffer
    // (which read_pixels() would fill with zeros: 1 GiB for a forged 16384 x 16384 header).
    const std::uintmax_t needed =
        min_png_file_bytes(header.width, header.height, header.file_bits_per_pixel);
    if (file_size < needed) {
        return fail(path, "truncated or corrupt PNG: the header claims " +
                              std::to_string(header.width) + "x" + std::to_string(header.height) +
                              " pixels, which take at least " + std::to_string(needed) +
                              " bytes even at deflate's best ratio (1032:1), but the file is " +
                              std::to_string(file_size) + " bytes");
    }
    if (header.channels != 4 || header.bit_depth != 8 ||
        header.rowbytes != static_cast<png_size_t>(header.width) * 4) {
        return fail(path, "cannot convert PNG to 8-bit RGBA");
    }
    return {};
}

// The message for a decode that libpng stopped: a read error, a text chunk too large, or the
// file's damage.
std::string corrupt(const PngContext& ctx, const InputFile& file) {
    if (ctx.io_failed) return file.error();
    if (ctx.text_too_large) return ctx.message;
    return "truncated or corrupt PNG: " + printable_field(ctx.message, 200);
}

// Allocates the picture the checked header describes and decodes the image data into it.
Result<Image> read_pixels(const std::filesystem::path& path, const ReadStructs& rs,
                          const ReadHeader& header, const PngContext& ctx, const InputFile& file) {
    Image image;
    image.width = static_cast<int>(header.width);
    image.height = static_cast<int>(header.height);
    try {
        image.pixels.resize(static_cast<std::size_t>(header.width) * header.height * 4);
    } catch (const std::exception&) {
        return fail(path, "image too large (" + std::to_string(header.width) + "x" +
                              std::to_string(header.height) + ")");
    }
    std::vector<png_bytep> rows(header.height);
    for (std::size_t y = 0; y < rows.size(); ++y) {
        rows[y] = image.pixels.data() + y * header.rowbytes;
    }
    if (!decode_png_body(rs.png, rs.info, rows.data())) {
        return fail(path, corrupt(ctx, file));
    }
    return image;
}

}  // namespace

Result<Image> read_png(const std::filesystem::path& path, PngText* text,
                       std::vector<std::string>* dropped_text) {
    Result<InputFile> file = open_png(path);
    if (!file) return file.error();
    if (Status read = read_signature(path, *file); !read) return read.error();

    PngContext ctx;
    ctx.in = &*file;
    ReadStructs rs;
    if (Status started = start_reading(path, rs, ctx); !started) return started.error();

    ReadHeader header{};
    if (!decode_png_header(rs.png, rs.info, &header)) {
        return fail(path, corrupt(ctx, *file));
    }
    if (Status checked = check_header(path, header, file->size()); !checked) return checked.error();
    Result<Image> image = read_pixels(path, rs, header, ctx, *file);
    if (!image) return image;

    if (text != nullptr) text->clear();
    collect_text(rs.png, rs.info, text, ctx.dropped);
    if (dropped_text != nullptr) *dropped_text = std::move(ctx.dropped);
    return image;
}

}  // namespace phonglab

#include "renderer/png_io.hpp"

#include "renderer/atomic_file.hpp"

#include <png.h>

#include <cerrno>
#include <csetjmp>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>
#include <system_error>
#include <vector>


namespace phonglab {
namespace {

// ---------------------------------------------------------------------------------------------
// libpng glue. libpng reports fatal errors through png_error(), which calls our error callback;
// the callback records the message and longjmps back to the setjmp in one of the small C-style
// functions below. Those functions hold only trivially destructible locals, and nothing they
// hold is modified between setjmp and a possible longjmp, so the jump is well defined. Every
// C++ object (vectors, strings, RAII guards) lives in the callers.
// ---------------------------------------------------------------------------------------------

constexpr std::size_t kMessageSize = 256;

// Shared by the error callbacks (error_ptr) and the I/O callbacks (io_ptr).
struct PngContext {
    std::FILE* fp = nullptr;                   // reading: the file
    std::vector<unsigned char>* out = nullptr; // writing: the encoded bytes
    int io_errno = 0;        // errno of a failed read or write, 0 if none
    bool io_eof = false;     // a read ran past the end of the file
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

void on_png_warning(png_structp, png_const_charp) {
    // Warnings (unknown chunks, harmless profile quirks, ...) are not failures; stay quiet.
}

void on_png_read(png_structp png, png_bytep data, png_size_t length) {
    auto* ctx = static_cast<PngContext*>(png_get_io_ptr(png));
    const std::size_t got = std::fread(data, 1, length, ctx->fp);
    if (got != length) {
        if (std::ferror(ctx->fp)) {
            ctx->io_errno = errno != 0 ? errno : EIO;
            png_error(png, "read error");
        }
        ctx->io_eof = true;
        png_error(png, "unexpected end of file");
    }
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
    png_set_compression_level(png, 6);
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

[[noreturn]] void fail(const std::filesystem::path& path, const std::string& what) {
    throw PngError(path.string() + ": " + what);
}

std::string errno_text(int err) { return std::error_code(err, std::generic_category()).message(); }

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

struct File {
    std::FILE* fp = nullptr;
    File() = default;
    File(const File&) = delete;
    File& operator=(const File&) = delete;
    ~File() {
        if (fp != nullptr) {
            std::fclose(fp);
        }
    }
};

// Keywords: 1-79 printable ASCII characters, no leading, trailing or doubled spaces (the PNG
// rules, restricted to ASCII so that the Latin-1 keyword reads back as the same UTF-8 string).
void check_keyword(const std::filesystem::path& path, const std::string& keyword) {
    if (keyword.empty()) {
        fail(path, "empty text keyword");
    }
    if (keyword.size() > 79) {
        fail(path, "text keyword longer than 79 characters: \"" + keyword.substr(0, 79) + "...\"");
    }
    for (std::size_t i = 0; i < keyword.size(); ++i) {
        const auto c = static_cast<unsigned char>(keyword[i]);
        const bool bad_space = c == ' ' && (i == 0 || i + 1 == keyword.size() || keyword[i - 1] == ' ');
        if (c < 0x20 || c > 0x7e || bad_space) {
            fail(path, "invalid text keyword \"" + keyword +
                           "\" (printable ASCII, no leading, trailing or repeated spaces)");
        }
    }
}

bool is_ascii(const std::string& s) {
    for (const char ch : s) {
        if (static_cast<unsigned char>(ch) >= 0x80) {
            return false;
        }
    }
    return true;
}

std::string latin1_to_utf8(const char* s, std::size_t n) {
    std::string out;
    out.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
        const auto c = static_cast<unsigned char>(s[i]);
        if (c < 0x80) {
            out.push_back(static_cast<char>(c));
        } else {
            out.push_back(static_cast<char>(0xc0 | (c >> 6)));
            out.push_back(static_cast<char>(0x80 | (c & 0x3f)));
        }
    }
    return out;
}


}  // namespace

void write_png(const std::filesystem::path& path, const Image& image, const PngText& text) {
    // Validate everything that can be checked before touching the file system.
    if (image.width <= 0 || image.height <= 0) {
        fail(path, "invalid image size " + std::to_string(image.width) + "x" +
                       std::to_string(image.height));
    }
    const std::size_t expected =
        static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height) * 4;
    if (image.pixels.size() != expected) {
        fail(path, "invalid image: " + std::to_string(image.width) + "x" +
                       std::to_string(image.height) + " needs " + std::to_string(expected) +
                       " bytes of RGBA pixels, has " + std::to_string(image.pixels.size()));
    }
    for (const auto& [keyword, value] : text) {
        check_keyword(path, keyword);
        if (value.find('\0') != std::string::npos) {
            fail(path, "text for keyword \"" + keyword + "\" contains a NUL character");
        }
    }

    // Prepare the libpng inputs: row pointers and text entries (pointing into `image`/`text`).
    std::vector<png_bytep> rows(static_cast<std::size_t>(image.height));
    for (std::size_t y = 0; y < rows.size(); ++y) {
        rows[y] = const_cast<png_bytep>(image.pixels.data() + y * image.width * 4);
    }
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

    // Encode.
    std::vector<unsigned char> encoded;
    PngContext ctx;
    ctx.out = &encoded;
    WriteStructs ws;
    ws.png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &ctx, on_png_error, on_png_warning);
    if (ws.png == nullptr) {
        fail(path, "cannot create libpng write structure");
    }
    ws.info = png_create_info_struct(ws.png);
    if (ws.info == nullptr) {
        fail(path, "cannot create libpng info structure");
    }
    png_set_write_fn(ws.png, &ctx, on_png_write, on_png_flush);

    const WriteJob job{static_cast<png_uint_32>(image.width), static_cast<png_uint_32>(image.height),
                       rows.data(), chunks.empty() ? nullptr : chunks.data(),
                       static_cast<int>(chunks.size())};
    if (!encode_png(ws.png, ws.info, &job)) {
        fail(path, std::string("cannot encode PNG: ") + ctx.message);
    }
    const std::string_view bytes(reinterpret_cast<const char*>(encoded.data()), encoded.size());
    if (auto failure = write_file_atomically(path, bytes)) fail(path, failure->describe());
}

Image read_png(const std::filesystem::path& path, PngText* text) {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) {
        fail(path, "is a directory");
    }
    File file;
    file.fp = std::fopen(path.c_str(), "rb");
    if (file.fp == nullptr) {
        fail(path, "cannot open: " + errno_text(errno));
    }

    png_byte signature[8] = {};
    const std::size_t got = std::fread(signature, 1, sizeof signature, file.fp);
    if (got < sizeof signature && std::ferror(file.fp)) {
        fail(path, "cannot read: " + errno_text(errno != 0 ? errno : EIO));
    }
    if (got == 0) {
        fail(path, "empty file, not a PNG file");
    }
    if (png_sig_cmp(signature, 0, got) != 0) {
        fail(path, "not a PNG file");
    }
    if (got < sizeof signature) {
        fail(path, "truncated or corrupt PNG: unexpected end of file");
    }

    PngContext ctx;
    ctx.fp = file.fp;
    ReadStructs rs;
    rs.png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &ctx, on_png_error, on_png_warning);
    if (rs.png == nullptr) {
        fail(path, "cannot create libpng read structure");
    }
    rs.info = png_create_info_struct(rs.png);
    if (rs.info == nullptr) {
        fail(path, "cannot create libpng info structure");
    }
    png_set_read_fn(rs.png, &ctx, on_png_read);

    const auto corrupt = [&]() -> std::string {
        if (ctx.io_errno != 0) {
            return "cannot read: " + errno_text(ctx.io_errno);
        }
        return std::string("truncated or corrupt PNG: ") + ctx.message;
    };

    ReadHeader header{};
    if (!decode_png_header(rs.png, rs.info, &header)) {
        fail(path, corrupt());
    }
    // Checked before anything is allocated (a 24-byte header can claim 2^31 x 2^31 pixels).
    if (header.width == 0 || header.height == 0 || header.width > png_uint_32(kMaxPngSide) ||
        header.height > png_uint_32(kMaxPngSide)) {
        fail(path, "unsupported image size " + std::to_string(header.width) + "x" +
                       std::to_string(header.height) + " (phonglab reads PNGs of 1 to " +
                       std::to_string(kMaxPngSide) + " pixels a side)");
    }
    if (header.channels != 4 || header.bit_depth != 8 ||
        header.rowbytes != static_cast<png_size_t>(header.width) * 4) {
        fail(path, "cannot convert PNG to 8-bit RGBA");
    }

    Image image;
    image.width = static_cast<int>(header.width);
    image.height = static_cast<int>(header.height);
    try {
        image.pixels.resize(static_cast<std::size_t>(header.width) * header.height * 4);
    } catch (const std::exception&) {
        fail(path, "image too large (" + std::to_string(header.width) + "x" +
                       std::to_string(header.height) + ")");
    }
    std::vector<png_bytep> rows(header.height);
    for (std::size_t y = 0; y < rows.size(); ++y) {
        rows[y] = image.pixels.data() + y * header.rowbytes;
    }
    if (!decode_png_body(rs.png, rs.info, rows.data())) {
        fail(path, corrupt());
    }

    if (text != nullptr) {
        text->clear();
        png_textp chunks = nullptr;
        const int count = png_get_text(rs.png, rs.info, &chunks, nullptr);
        for (int i = 0; i < count; ++i) {
            const png_text& t = chunks[i];
            if (t.key == nullptr) {
                continue;
            }
            const std::string keyword = latin1_to_utf8(t.key, std::strlen(t.key));
            std::string value;
            if (t.text != nullptr) {
                const bool itxt = t.compression == PNG_ITXT_COMPRESSION_NONE ||
                                  t.compression == PNG_ITXT_COMPRESSION_zTXt;
                value = itxt ? std::string(t.text, t.itxt_length)
                             : latin1_to_utf8(t.text, t.text_length);
            }
            text->insert_or_assign(keyword, std::move(value));  // a later chunk wins
        }
    }
    return image;
}

}  // namespace phonglab

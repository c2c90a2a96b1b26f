// PNG files taken apart into chunks and put back together, for tests that damage or forge one
// chunk of a real file (a flipped byte without a new CRC, a header claiming another size, a text
// chunk too large or compressed at a high ratio). No libpng, no zlib: the bytes are the test's.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace phonglab::png_chunks {

using Bytes = std::vector<std::uint8_t>;

struct Chunk {
    std::string type;  // "IHDR", "tEXt", ...
    Bytes data;
    bool keep_crc = false;  // join(): write `crc` as it is (a damaged chunk) instead of a new one
    std::uint32_t crc = 0;  // as read
};

inline Bytes read_file(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

inline void write_file(const std::filesystem::path& p, const Bytes& bytes) {
    std::ofstream out(p, std::ios::binary);
    out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
}

// The CRC-32 of PNG chunks (ISO 3309, as zlib's crc32), over the type and the data.
inline std::uint32_t crc_of(const std::string& type, const Bytes& data) {
    std::uint32_t crc = 0xffffffffu;
    const auto add = [&crc](std::uint8_t byte) {
        crc ^= byte;
        for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xedb88320u & (0u - (crc & 1u)));
    };
    for (const char c : type) add(static_cast<std::uint8_t>(c));
    for (const std::uint8_t b : data) add(b);
    return crc ^ 0xffffffffu;
}

inline std::uint32_t get32(const Bytes& b, std::size_t at) {
    return std::uint32_t(b[at]) << 24 | std::uint32_t(b[at + 1]) << 16 | std::uint32_t(b[at + 2]) << 8 | b[at + 3];
}

inline void put32(Bytes& out, std::uint32_t v) {
    for (int shift = 24; shift >= 0; shift -= 8) out.push_back(static_cast<std::uint8_t>(v >> shift));
}

// The chunks after the 8-byte signature (a well-formed file is assumed).
inline std::vector<Chunk> split(const Bytes& png) {
    std::vector<Chunk> chunks;
    std::size_t at = 8;
    while (at + 12 <= png.size()) {
        const std::uint32_t length = get32(png, at);
        Chunk c;
        c.type.assign(png.begin() + static_cast<std::ptrdiff_t>(at + 4), png.begin() + static_cast<std::ptrdiff_t>(at + 8));
        c.data.assign(png.begin() + static_cast<std::ptrdiff_t>(at + 8),
                      png.begin() + static_cast<std::ptrdiff_t>(at + 8 + length));
        c.crc = get32(png, at + 8 + length);
        chunks.push_back(std::move(c));
        at += 12 + length;
    }
    return chunks;
}

inline Bytes join(const std::vector<Chunk>& chunks) {
    Bytes out{0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    for (const Chunk& c : chunks) {
        put32(out, static_cast<std::uint32_t>(c.data.size()));
        out.insert(out.end(), c.type.begin(), c.type.end());
        out.insert(out.end(), c.data.begin(), c.data.end());
        put32(out, c.keep_crc ? c.crc : crc_of(c.type, c.data));
    }
    return out;
}

// The text chunk (tEXt, zTXt or iTXt) whose keyword is `keyword`; nullptr when there is none.
inline Chunk* find_text(std::vector<Chunk>& chunks, const std::string& keyword) {
    for (Chunk& c : chunks) {
        if (c.type != "tEXt" && c.type != "zTXt" && c.type != "iTXt") continue;
        if (c.data.size() > keyword.size() && c.data[keyword.size()] == 0 &&
            std::equal(keyword.begin(), keyword.end(), c.data.begin())) {
            return &c;
        }
    }
    return nullptr;
}

inline Chunk text_chunk(const std::string& keyword, const std::string& text) {
    Chunk c{"tEXt", Bytes(keyword.begin(), keyword.end())};
    c.data.push_back(0);
    c.data.insert(c.data.end(), text.begin(), text.end());
    return c;
}

// A zlib stream of 1 + 258 * `matches` copies of the byte `literal` (below 144), at a high
// ratio: one fixed-Huffman block holding the literal, then `matches` matches of 258 bytes at
// distance 1, 13 bits each (about 160:1).
inline Bytes zlib_run(std::uint8_t literal, std::size_t matches) {
    Bytes out{0x78, 0x01};
    std::uint32_t bits = 0;
    int count = 0;
    const auto put_bits = [&](std::uint32_t value, int n) {  // LSB first, as deflate packs
        for (int i = 0; i < n; ++i) {
            bits |= ((value >> i) & 1u) << count;
            if (++count == 8) {
                out.push_back(static_cast<std::uint8_t>(bits));
                bits = 0;
                count = 0;
            }
        }
    };
    const auto put_code = [&](std::uint32_t code, int n) {  // Huffman codes go MSB first
        for (int i = n - 1; i >= 0; --i) put_bits((code >> i) & 1u, 1);
    };
    put_bits(1, 1);                 // BFINAL
    put_bits(1, 2);                 // BTYPE 01: fixed Huffman codes
    put_code(0x30u + literal, 8);   // literals 0-143: 8-bit codes from 0x30
    for (std::size_t i = 0; i < matches; ++i) {
        put_code(0xC5, 8);          // length symbol 285 (258 bytes): 8-bit code 0xC0 + 5
        put_code(0, 5);             // distance symbol 0 (distance 1)
    }
    put_code(0, 7);                 // end of block (symbol 256)
    if (count > 0) out.push_back(static_cast<std::uint8_t>(bits));
    std::uint32_t a = 1, b = 0;
    for (std::size_t i = 0; i < 1 + 258 * matches; ++i) {
        a = (a + literal) % 65521;
        b = (b + a) % 65521;
    }
    put32(out, (b << 16) | a);
    return out;
}

// A zTXt chunk: the keyword, a NUL, compression method 0, then the zlib stream.
inline Chunk ztxt_chunk(const std::string& keyword, const Bytes& zlib_stream) {
    Chunk c{"zTXt", Bytes(keyword.begin(), keyword.end())};
    c.data.push_back(0);
    c.data.push_back(0);
    c.data.insert(c.data.end(), zlib_stream.begin(), zlib_stream.end());
    return c;
}

}  // namespace phonglab::png_chunks

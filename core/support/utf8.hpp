// UTF-8 helpers: decoding and validating, cutting, making printable, encoding a code point,
// Latin-1 and Windows-1252 to UTF-8 and the width of a text in code points. Shared by the file-name code (presets), the atomic writer,
// the JSON reader, the PNG reader and the bench tables.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace phonglab {

// The length (1-4) of the valid UTF-8 sequence at text[at], its code point in `code`; 0 when
// there is none there (a stray continuation byte, an overlong form, a surrogate, a code point
// over U+10FFFF, a sequence cut by the end). `at` < text.size().
std::size_t utf8_decode(std::string_view text, std::size_t at, std::uint32_t& code);

// Whether all of `text` is valid UTF-8 (utf8_decode's rules).
bool is_valid_utf8(std::string_view text);

// The first `max` bytes of `text`, cut between UTF-8 characters.
inline std::string_view cut_utf8(std::string_view text, std::size_t max) {
    if (text.size() <= max) return text;
    std::size_t end = max;
    while (end > 0 && (static_cast<unsigned char>(text[end]) & 0xC0) == 0x80) --end;
    return text.substr(0, end);
}

// Bytes from a file, made safe to print in a one-line message: control bytes (C0, DEL) and
// bytes that are not valid UTF-8 become \xNN, so a file cannot set the terminal's title or
// break the line; more than `max` bytes of input are cut (between characters) and end in
// "... (N bytes)". Valid UTF-8 text (accents, CJK) is kept as it is.
std::string printable_field(std::string_view text, std::size_t max = 60);

// Appends the UTF-8 encoding of the code point `code` (1 to 4 bytes). A surrogate or a value
// over 0x10FFFF is encoded as it is, as the 3- or 4-byte pattern gives it: callers pass valid
// code points.
void append_utf8(std::string& out, std::uint32_t code);

// Latin-1 (ISO 8859-1) bytes as UTF-8: ASCII as it is, 0x80-0xFF as two bytes each.
std::string latin1_to_utf8(std::string_view latin1);

// Windows-1252 bytes as UTF-8: Latin-1, but for 0x80-0x9F, which hold the euro sign, curly
// quotes, dashes, Š, Œ, Ž, ™ and more (the five bytes the code page leaves undefined become the
// C1 controls of the same value, as WHATWG's decoder does). What 3ds Max and many Windows tools
// write names in.
std::string windows1252_to_utf8(std::string_view text);

// The number of code points of UTF-8 text: the bytes that are not continuation bytes
// (10xxxxxx), so an invalid byte counts as one.
std::size_t utf8_width(std::string_view text);

}  // namespace phonglab

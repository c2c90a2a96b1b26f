// UTF-8 helpers: cutting, making printable, encoding a code point, Latin-1 to UTF-8 and the
// width of a text in code points. Shared by the file-name code (presets), the atomic writer,
// the JSON reader, the PNG reader and the bench tables.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace phonglab {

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

// The number of code points of UTF-8 text: the bytes that are not continuation bytes
// (10xxxxxx), so an invalid byte counts as one.
std::size_t utf8_width(std::string_view text);

}  // namespace phonglab

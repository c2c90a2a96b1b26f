// UTF-8 helpers shared by the file-name code (presets) and the atomic writer.
#pragma once

#include <cstddef>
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

}  // namespace phonglab

// UTF-8 helpers shared by the file-name code (presets) and the atomic writer.
#pragma once

#include <cstddef>
#include <string_view>

namespace phonglab {

// The first `max` bytes of `text`, cut between UTF-8 characters.
inline std::string_view cut_utf8(std::string_view text, std::size_t max) {
    if (text.size() <= max) return text;
    std::size_t end = max;
    while (end > 0 && (static_cast<unsigned char>(text[end]) & 0xC0) == 0x80) --end;
    return text.substr(0, end);
}

}  // namespace phonglab

#include "core/imaging/colour_hex.hpp"

#include "core/imaging/srgb.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace phonglab {
namespace {

int srgb_byte(float linear) { return int(std::lround(linear_to_srgb(std::clamp(double(linear), 0.0, 1.0)) * 255.0)); }

int hex_digit(char c) {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
}

}  // namespace

int srgb_hex_value(const glm::vec3& linear) {
    return (srgb_byte(linear.x) << 16) | (srgb_byte(linear.y) << 8) | srgb_byte(linear.z);
}

std::string srgb_hex_text(const glm::vec3& linear) {
    char text[8];
    std::snprintf(text, sizeof text, "#%06X", unsigned(srgb_hex_value(linear)));
    return text;
}

std::optional<glm::vec3> linear_from_srgb_hex(std::string_view text) {
    while (!text.empty() && text.front() == ' ') text.remove_prefix(1);
    while (!text.empty() && text.back() == ' ') text.remove_suffix(1);
    if (!text.empty() && text.front() == '#') {
        text.remove_prefix(1);
    } else if (text.size() > 2 && text[0] == '0' && (text[1] == 'x' || text[1] == 'X')) {
        text.remove_prefix(2);
    }
    if (text.size() != 6) return std::nullopt;
    float channels[3];
    for (int i = 0; i < 3; ++i) {
        const int high = hex_digit(text[std::size_t(2 * i)]), low = hex_digit(text[std::size_t(2 * i + 1)]);
        if (high < 0 || low < 0) return std::nullopt;
        channels[i] = float(srgb_to_linear(double(high * 16 + low) / 255.0));
    }
    return glm::vec3(channels[0], channels[1], channels[2]);
}

}  // namespace phonglab

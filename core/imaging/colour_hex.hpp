// Colours as the web and three.js write them: sRGB-encoded bytes in hex ("#F0CC83", three.js's
// 0xF0CC83), to and from phonglab's linear floats. One rounding for the editor's hex field and
// the three.js export, so a pasted hex and an exported one agree.
#pragma once

#include <glm/vec3.hpp>

#include <optional>
#include <string>
#include <string_view>

namespace phonglab {

// The three sRGB bytes of a linear colour, each channel clamped to [0, 1] first, packed as
// 0xRRGGBB.
int srgb_hex_value(const glm::vec3& linear);
// "#RRGGBB" of the same bytes.
std::string srgb_hex_text(const glm::vec3& linear);
// The linear colour of "#RRGGBB", "RRGGBB" or "0xRRGGBB" (either case, spaces around allowed);
// nothing for anything else.
std::optional<glm::vec3> linear_from_srgb_hex(std::string_view text);

}  // namespace phonglab

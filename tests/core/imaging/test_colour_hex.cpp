// sRGB hex to and from linear floats: the editor's hex field and the three.js export agree.
#include "core/imaging/colour_hex.hpp"
#include "core/imaging/srgb.hpp"

#include <gtest/gtest.h>

#include <cstdio>

namespace phonglab {
namespace {

TEST(ColourHex, WritesSrgbBytesOfLinearColours) {
    // The issue's gold: linear (0.871, 0.604, 0.227) is sRGB #F0CC83, not the linear #DE9B3A.
    EXPECT_EQ(srgb_hex_text({0.871f, 0.604f, 0.227f}), "#F0CC83");
    EXPECT_EQ(srgb_hex_value({0.871f, 0.604f, 0.227f}), 0xF0CC83);
    EXPECT_EQ(srgb_hex_text({0.0f, 0.5f, 1.0f}), "#00BCFF");
    // Clamped: HDR and negative values write the nearest byte.
    EXPECT_EQ(srgb_hex_text({4.0f, -1.0f, 0.0f}), "#FF0000");
}

TEST(ColourHex, ReadsEverySpellingAndRefusesTheRest) {
    for (const char* text : {"#F0CC83", "F0CC83", "0xf0cc83", "  #f0CC83 "}) {
        const auto linear = linear_from_srgb_hex(text);
        ASSERT_TRUE(linear.has_value()) << text;
        EXPECT_EQ(srgb_hex_text(*linear), "#F0CC83") << text;
        EXPECT_NEAR(linear->x, float(srgb_to_linear(240.0 / 255.0)), 1e-6f);
    }
    for (const char* text : {"", "#", "#F0CC8", "#F0CC833", "#G0CC83", "rgb(1,2,3)", "0x", "##F0CC83"}) {
        EXPECT_FALSE(linear_from_srgb_hex(text).has_value()) << text;
    }
}

// Every byte survives sRGB hex -> linear float -> sRGB hex.
TEST(ColourHex, EveryByteRoundTrips) {
    for (int v = 0; v < 256; ++v) {
        char text[8];
        std::snprintf(text, sizeof text, "#%02X%02X%02X", v, 255 - v, v / 2);
        const auto linear = linear_from_srgb_hex(text);
        ASSERT_TRUE(linear.has_value());
        EXPECT_EQ(srgb_hex_text(*linear), text);
    }
}

}  // namespace
}  // namespace phonglab

// core/support/utf8 (append_utf8, latin1_to_utf8, utf8_width) and core/support/number_text
// (shortest, exact and general decimals).
#include "core/support/number_text.hpp"
#include "core/support/utf8.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

namespace phonglab {
namespace {

TEST(Utf8, AppendEncodesOneToFourBytes) {
    std::string out;
    append_utf8(out, 'A');
    append_utf8(out, 0xE9);     // é
    append_utf8(out, 0x65E5);   // 日
    append_utf8(out, 0x1F600);  // 😀
    EXPECT_EQ(out, "A\xC3\xA9\xE6\x97\xA5\xF0\x9F\x98\x80");
}

TEST(Utf8, Latin1BecomesUtf8) {
    EXPECT_EQ(latin1_to_utf8("plain"), "plain");
    EXPECT_EQ(latin1_to_utf8("caf\xE9 \xFF"), "caf\xC3\xA9 \xC3\xBF");
    EXPECT_EQ(latin1_to_utf8(""), "");
}

TEST(Utf8, WidthCountsCodePoints) {
    EXPECT_EQ(utf8_width(""), 0u);
    EXPECT_EQ(utf8_width("abc"), 3u);
    EXPECT_EQ(utf8_width("\xCE\x94 caf\xC3\xA9 \xE6\x97\xA5"), 8u);
    EXPECT_EQ(utf8_width("\xFF"), 1u);  // an invalid byte counts as one
}

TEST(NumberText, ShortestReadsBackTheSameValue) {
    EXPECT_EQ(shortest_decimal(0.1), "0.1");
    EXPECT_EQ(shortest_decimal(0.1f), "0.1");
    EXPECT_EQ(shortest_decimal(76.8f), "76.8");
    EXPECT_EQ(shortest_decimal(1e6), "1e+06");
    EXPECT_EQ(shortest_decimal(-0.0), "-0");
    EXPECT_EQ(shortest_decimal(std::numeric_limits<double>::infinity()), "inf");
    EXPECT_EQ(shortest_decimal(-std::numeric_limits<float>::infinity()), "-inf");
    EXPECT_EQ(shortest_decimal(std::nan("")), "nan");
}

TEST(NumberText, ExactPrintsWholeNumbersInFull) {
    EXPECT_EQ(exact_decimal(1000000.0), "1000000");
    EXPECT_EQ(exact_decimal(0.0001), "0.0001");
    EXPECT_EQ(exact_decimal(1e-05), "1e-05");
    EXPECT_EQ(exact_decimal(1.0000000000000002e+30), "1.0000000000000002e+30");
    EXPECT_EQ(exact_decimal(0.1f), "0.1");
}

TEST(NumberText, GeneralIsPrintfG) {
    EXPECT_EQ(general_decimal(1.0 / 3.0, 6), "0.333333");
    EXPECT_EQ(general_decimal(0.25, 6), "0.25");
    EXPECT_EQ(general_decimal(1e6, 6), "1e+06");
    EXPECT_EQ(general_decimal(-std::numeric_limits<double>::infinity(), 6), "-inf");
}

}  // namespace
}  // namespace phonglab

// core/imaging/image_metrics: the one set of |a - b| statistics (max, mean, p99, PSNR, per
// channel, the worst pixel) behind compare_images, compare and error_stats; and flip_rows.
#include "core/imaging/image_metrics.hpp"
#include "core/imaging/image.hpp"
#include "tests/support/images.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <vector>

namespace phonglab {
namespace {

using testing::solid_image;

constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(DeltaStats, IdenticalImages) {
    const Image a = solid_image(4, 3, 10, 20, 30);
    const DeltaStats s = delta_stats(a, a);
    EXPECT_EQ(s.pixels, 12u);
    EXPECT_EQ(s.max_delta, 0);
    EXPECT_EQ(s.mean_delta, 0.0);
    EXPECT_EQ(s.p99_delta, 0.0);
    EXPECT_EQ(s.psnr_db, kInf);
    EXPECT_EQ(s.worst_x, -1);
    EXPECT_EQ(s.worst_y, -1);
    EXPECT_TRUE(s.identical());
}

TEST(DeltaStats, PerChannelAndOverall) {
    const Image a = solid_image(2, 2, 10, 20, 30);
    Image b = a;
    b.at(1, 0)[1] = 26;  // G off by 6 at (1, 0)
    b.at(0, 1)[2] = 27;  // B off by 3 at (0, 1)
    b.at(1, 1)[3] = 0;   // alpha is ignored
    const DeltaStats s = delta_stats(a, b);
    EXPECT_EQ(s.pixels, 4u);
    EXPECT_EQ(s.max_delta, 6);
    EXPECT_EQ(s.channel_max, (std::array<int, 3>{0, 6, 3}));
    EXPECT_DOUBLE_EQ(s.channel_mean[1], 6.0 / 4.0);
    EXPECT_DOUBLE_EQ(s.channel_mean[2], 3.0 / 4.0);
    EXPECT_DOUBLE_EQ(s.mean_delta, 9.0 / 12.0);
    EXPECT_EQ(s.p99_delta, 6.0);  // fewer than 100 values: the maximum
    EXPECT_DOUBLE_EQ(s.psnr_db, 10.0 * std::log10(255.0 * 255.0 / (45.0 / 12.0)));
    EXPECT_EQ(s.worst_x, 1);
    EXPECT_EQ(s.worst_y, 0);
}

TEST(DeltaStats, TheWorstPixelIsTheFirstAmongEquals) {
    const Image a = solid_image(3, 2, 0, 0, 0);
    Image b = a;
    b.at(2, 0)[0] = 5;
    b.at(0, 1)[0] = 5;
    const DeltaStats s = delta_stats(a, b);
    EXPECT_EQ(s.worst_x, 2);
    EXPECT_EQ(s.worst_y, 0);
}

TEST(DeltaStats, MaskCountsOnlyMaskedPixels) {
    const Image a = solid_image(3, 1, 0, 0, 0);
    const Image b = solid_image(3, 1, 9, 9, 9);
    const DeltaStats none = delta_stats(a, b, {0, 0, 0});
    EXPECT_EQ(none.pixels, 0u);
    EXPECT_EQ(none.max_delta, 0);
    EXPECT_EQ(none.psnr_db, kInf);
    const DeltaStats one = delta_stats(a, b, {0, 1, 0});
    EXPECT_EQ(one.pixels, 1u);
    EXPECT_EQ(one.max_delta, 9);
    EXPECT_EQ(one.worst_x, 1);
    EXPECT_THROW((void)delta_stats(a, b, {1, 1}), std::invalid_argument);
    const Image tall = solid_image(1, 3, 0, 0, 0);
    EXPECT_THROW((void)delta_stats(a, tall, {1, 1, 1}), std::invalid_argument);
}

TEST(DeltaAccumulator, AddReturnsTheMaxChannelDelta) {
    const std::uint8_t p[4] = {10, 20, 30, 255};
    const std::uint8_t q[4] = {13, 12, 30, 0};
    DeltaAccumulator accumulator;
    EXPECT_EQ(accumulator.add(0, 0, p, q), 8);
    EXPECT_EQ(pixel_delta(p, q), 8);
    EXPECT_EQ(accumulator.stats().pixels, 1u);
    EXPECT_EQ(DeltaAccumulator{}.stats().pixels, 0u);
}

TEST(FlipRows, ReversesTheRowsAndBack) {
    Image image(2, 3);
    for (int y = 0; y < 3; ++y) {
        for (int x = 0; x < 2; ++x) image.at(x, y)[0] = static_cast<std::uint8_t>(10 * y + x);
    }
    const Image original = image;
    flip_rows(image);
    for (int y = 0; y < 3; ++y) {
        for (int x = 0; x < 2; ++x) EXPECT_EQ(image.at(x, y)[0], original.at(x, 2 - y)[0]);
    }
    flip_rows(image.pixels, image.width, image.height);
    EXPECT_EQ(image, original);
    Image empty;
    flip_rows(empty);  // nothing to do
    EXPECT_EQ(empty, Image{});
}

}  // namespace
}  // namespace phonglab

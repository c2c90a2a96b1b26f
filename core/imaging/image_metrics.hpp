// Per-pixel difference statistics of two images of the same size, computed in one place for
// every user: the reference and renderer tests (compare_images, by region), `phonglab diff` and
// the editor's A/B (compare), and `phonglab bench` (error_stats, over a mask).
//
// Units and scope. A value is |a - b| in 8-bit levels (0-255) of one of R, G, B; alpha is
// ignored. A pixel's difference is the largest of its three values ("max-channel |delta|").
// The statistics are exact: the values go into a histogram of the 256 possible levels.
#pragma once

#include "core/imaging/image.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

namespace phonglab {

struct DeltaStats {
    std::size_t pixels = 0;   // pixels counted
    int max_delta = 0;        // the largest value over those pixels' R, G, B
    double mean_delta = 0.0;  // the mean of the pixels x 3 values
    // The nearest-rank 99th percentile of the pixels x 3 values: sorted ascending, the value at
    // 1-based rank ceil(0.99 * count) (so with fewer than 100 values it is the maximum). Always
    // one of the values; 0 without pixels.
    double p99_delta = 0.0;
    // 10 log10(255^2 / MSE), MSE the mean of the squared values; +inf when every value is 0
    // (identical) and when no pixel is counted.
    double psnr_db = std::numeric_limits<double>::infinity();
    std::array<int, 3> channel_max{};      // the largest value of R, G and B separately
    std::array<double, 3> channel_mean{};  // the mean value of R, G and B separately
    // The pixel with the largest max-channel |delta| (the first in the order the pixels were
    // added among equals); -1, -1 when every value is 0.
    int worst_x = -1, worst_y = -1;

    bool identical() const { return max_delta == 0; }
};

// The max-channel |delta| of two RGBA pixels.
int pixel_delta(const std::uint8_t* a, const std::uint8_t* b);

// Collects pixel pairs one at a time (for callers that split the pixels, by region or by
// threshold); stats() gives their statistics.
class DeltaAccumulator {
public:
    // Adds the pixel at (x, y), a and b its RGBA values; returns its max-channel |delta|.
    int add(int x, int y, const std::uint8_t* a, const std::uint8_t* b);
    DeltaStats stats() const;

private:
    std::array<std::uint64_t, 256> histogram_{};  // counts of each value, over R, G and B
    std::array<std::uint64_t, 3> channel_sum_{};
    std::array<int, 3> channel_max_{};
    std::size_t pixels_ = 0;
    int worst_delta_ = 0;
    int worst_x_ = -1, worst_y_ = -1;
};

// The statistics of every pixel of a against b, which must have the same size (asserted).
DeltaStats delta_stats(const Image& a, const Image& b);
// The statistics of the pixels i where mask[i] != 0 (row-major, mask.size() == width * height).
// Throws std::invalid_argument when a and b differ in size, the mask has the wrong length or
// an image has fewer pixels than its size.
DeltaStats delta_stats(const Image& a, const Image& b, const std::vector<std::uint8_t>& mask);

}  // namespace phonglab

#include "core/imaging/image_metrics.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

namespace phonglab {

int pixel_delta(const std::uint8_t* a, const std::uint8_t* b) {
    int delta = 0;
    for (int c = 0; c < 3; ++c) delta = std::max(delta, std::abs(int(a[c]) - int(b[c])));
    return delta;
}

int DeltaAccumulator::add(int x, int y, const std::uint8_t* a, const std::uint8_t* b) {
    int pixel_max = 0;
    for (std::size_t c = 0; c < 3; ++c) {
        const int d = std::abs(int(a[c]) - int(b[c]));
        ++histogram_[static_cast<std::size_t>(d)];
        channel_sum_[c] += static_cast<std::uint64_t>(d);
        channel_max_[c] = std::max(channel_max_[c], d);
        pixel_max = std::max(pixel_max, d);
    }
    ++pixels_;
    if (pixel_max > worst_delta_) {
        worst_delta_ = pixel_max;
        worst_x_ = x;
        worst_y_ = y;
    }
    return pixel_max;
}

DeltaStats DeltaAccumulator::stats() const {
    DeltaStats stats;
    stats.pixels = pixels_;
    stats.channel_max = channel_max_;
    stats.worst_x = worst_x_;
    stats.worst_y = worst_y_;
    if (pixels_ == 0) return stats;

    const std::uint64_t values = static_cast<std::uint64_t>(pixels_) * 3u;
    std::uint64_t sum = 0, sum_sq = 0;
    for (std::size_t d = 0; d < histogram_.size(); ++d) {
        if (histogram_[d] == 0) continue;
        stats.max_delta = static_cast<int>(d);
        sum += histogram_[d] * d;
        sum_sq += histogram_[d] * d * d;
    }
    stats.mean_delta = static_cast<double>(sum) / static_cast<double>(values);
    for (std::size_t c = 0; c < 3; ++c) {
        stats.channel_mean[c] = static_cast<double>(channel_sum_[c]) / static_cast<double>(pixels_);
    }

    // Nearest rank: the value at 1-based rank ceil(99 * values / 100), in integers.
    const std::uint64_t rank = (99u * values + 99u) / 100u;
    std::uint64_t seen = 0;
    for (std::size_t d = 0; d < histogram_.size(); ++d) {
        seen += histogram_[d];
        if (seen >= rank) {
            stats.p99_delta = static_cast<double>(d);
            break;
        }
    }

    if (sum_sq > 0) {
        const double mse = static_cast<double>(sum_sq) / static_cast<double>(values);
        stats.psnr_db = 10.0 * std::log10(255.0 * 255.0 / mse);
    }
    return stats;
}

DeltaStats delta_stats(const Image& a, const Image& b) {
    assert(a.width == b.width && a.height == b.height && "delta_stats: sizes differ");
    DeltaAccumulator accumulator;
    for (int y = 0; y < a.height; ++y) {
        for (int x = 0; x < a.width; ++x) accumulator.add(x, y, a.at(x, y), b.at(x, y));
    }
    return accumulator.stats();
}

DeltaStats delta_stats(const Image& a, const Image& b, const std::vector<std::uint8_t>& mask) {
    if (a.width != b.width || a.height != b.height) {
        throw std::invalid_argument("delta_stats: the images differ in size");
    }
    const std::size_t count = static_cast<std::size_t>(std::max(a.width, 0)) *
                              static_cast<std::size_t>(std::max(a.height, 0));
    if (mask.size() != count) {
        throw std::invalid_argument("delta_stats: the mask length is not width * height");
    }
    if (a.pixels.size() < count * 4 || b.pixels.size() < count * 4) {
        throw std::invalid_argument("delta_stats: an image has fewer pixels than its size");
    }
    DeltaAccumulator accumulator;
    for (int y = 0; y < a.height; ++y) {
        for (int x = 0; x < a.width; ++x) {
            const std::size_t i = static_cast<std::size_t>(y) * static_cast<std::size_t>(a.width) +
                                  static_cast<std::size_t>(x);
            if (mask[i] != 0) accumulator.add(x, y, a.at(x, y), b.at(x, y));
        }
    }
    return accumulator.stats();
}

}  // namespace phonglab

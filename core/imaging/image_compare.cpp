#include "core/imaging/image_compare.hpp"

#include <algorithm>
#include <cassert>
#include <cstdlib>
#include <sstream>

namespace phonglab {

std::vector<PixelRegion> classify_regions(int width, int height,
                                          const std::vector<std::uint8_t>& covered) {
    assert(covered.size() == static_cast<std::size_t>(width) * height &&
           "classify_regions: mask size mismatch");
    std::vector<PixelRegion> regions(covered.size(), PixelRegion::Background);
    const auto at = [&](int x, int y) { return covered[static_cast<std::size_t>(y) * width + x]; };
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            const std::uint8_t own = at(x, y);
            bool edge = false;
            for (int dy = -1; dy <= 1 && !edge; ++dy) {
                for (int dx = -1; dx <= 1 && !edge; ++dx) {
                    const int nx = x + dx, ny = y + dy;
                    if (nx < 0 || ny < 0 || nx >= width || ny >= height) continue;
                    edge = at(nx, ny) != own;
                }
            }
            regions[static_cast<std::size_t>(y) * width + x] =
                edge ? PixelRegion::Silhouette
                     : (own ? PixelRegion::Interior : PixelRegion::Background);
        }
    }
    return regions;
}

Comparison compare_images(const Image& actual, const Image& expected,
                          const std::vector<PixelRegion>& regions) {
    assert(actual.width == expected.width && actual.height == expected.height &&
           regions.size() == static_cast<std::size_t>(actual.width) * actual.height &&
           "compare_images: sizes differ");
    Comparison result;
    RegionStats* stats_of[3] = {&result.background, &result.interior, &result.silhouette};
    double sums[3] = {0.0, 0.0, 0.0};
    for (int y = 0; y < actual.height; ++y) {
        for (int x = 0; x < actual.width; ++x) {
            const auto region = static_cast<std::size_t>(
                regions[static_cast<std::size_t>(y) * actual.width + x]);
            RegionStats& stats = *stats_of[region];
            int pixel_max = 0;
            for (int c = 0; c < 3; ++c) {
                const int delta = std::abs(int(actual.at(x, y)[c]) - int(expected.at(x, y)[c]));
                pixel_max = std::max(pixel_max, delta);
                sums[region] += delta;
            }
            ++stats.pixels;
            if (stats.worst_x < 0 || pixel_max > stats.max_delta) {
                stats.max_delta = pixel_max;
                stats.worst_x = x;
                stats.worst_y = y;
            }
        }
    }
    for (std::size_t r = 0; r < 3; ++r) {
        if (stats_of[r]->pixels) stats_of[r]->mean_delta = sums[r] / (3.0 * double(stats_of[r]->pixels));
    }
    return result;
}

std::string Comparison::summary() const {
    std::ostringstream out;
    const auto one = [&](const char* name, const RegionStats& s) {
        out << name << ": " << s.pixels << " px, max " << s.max_delta << ", mean " << s.mean_delta;
        if (s.worst_x >= 0 && s.max_delta > 0) out << " (worst at " << s.worst_x << "," << s.worst_y << ")";
    };
    one("interior", interior);
    out << "; ";
    one("silhouette", silhouette);
    out << "; ";
    one("background", background);
    return out.str();
}

Image difference_image(const Image& a, const Image& b) {
    assert(a.width == b.width && a.height == b.height && "difference_image: sizes differ");
    Image out(a.width, a.height);
    for (int y = 0; y < a.height; ++y) {
        for (int x = 0; x < a.width; ++x) {
            for (int c = 0; c < 3; ++c) {
                const int delta = std::abs(int(a.at(x, y)[c]) - int(b.at(x, y)[c]));
                out.at(x, y)[c] = static_cast<std::uint8_t>(std::min(255, delta * 32));
            }
            out.at(x, y)[3] = 255;
        }
    }
    return out;
}

}  // namespace phonglab

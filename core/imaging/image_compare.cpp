#include "core/imaging/image_compare.hpp"

#include <algorithm>
#include <array>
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
    // Indexed by PixelRegion: Background, Interior, Silhouette.
    std::array<DeltaAccumulator, 3> accumulators;
    for (int y = 0; y < actual.height; ++y) {
        for (int x = 0; x < actual.width; ++x) {
            const auto region = static_cast<std::size_t>(
                regions[static_cast<std::size_t>(y) * actual.width + x]);
            accumulators[region].add(x, y, actual.at(x, y), expected.at(x, y));
        }
    }
    Comparison result;
    result.background = accumulators[0].stats();
    result.interior = accumulators[1].stats();
    result.silhouette = accumulators[2].stats();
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

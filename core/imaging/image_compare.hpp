// Per-pixel comparison of an image against a reference, split by region: interior pixels of
// the surface, silhouette pixels (within 1 px of the edge of the reference's coverage), and
// background. Differences are in 8-bit levels per channel (RGB; alpha ignored).
#pragma once

#include "core/imaging/image.hpp"
#include "core/imaging/image_metrics.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace phonglab {

enum class PixelRegion : std::uint8_t { Background, Interior, Silhouette };

// Classifies each pixel from a coverage mask (1 = surface). A pixel is Silhouette when any
// pixel of its 3x3 neighbourhood has a different coverage from its own.
std::vector<PixelRegion> classify_regions(int width, int height,
                                          const std::vector<std::uint8_t>& covered);

// One region's statistics (core/imaging/image_metrics.hpp): pixels, max_delta (the largest
// |a - b| over the pixels and the RGB channels), mean_delta (over pixels * 3 channels), the
// worst pixel, and p99 and PSNR.
using RegionStats = DeltaStats;

struct Comparison {
    RegionStats interior, silhouette, background;
    std::string summary() const;  // one line, for test logs
};

// `actual` and `expected` must have the same size as the regions.
Comparison compare_images(const Image& actual, const Image& expected,
                          const std::vector<PixelRegion>& regions);

// A visible picture of |a - b|: black where equal, brighter with the difference (each level of
// difference is amplified 32x), RGB.
Image difference_image(const Image& a, const Image& b);

}  // namespace phonglab

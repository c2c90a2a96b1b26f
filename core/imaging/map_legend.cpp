#include "core/imaging/map_legend.hpp"

#include <algorithm>
#include <cmath>

namespace phonglab {
namespace {

// 3x5 glyphs, one row per entry, bit 2 = left column: the digits, then '.'.
constexpr std::array<std::array<std::uint8_t, 5>, 11> kGlyphs{{
    {0b111, 0b101, 0b101, 0b101, 0b111},  // 0
    {0b010, 0b110, 0b010, 0b010, 0b111},  // 1
    {0b111, 0b001, 0b111, 0b100, 0b111},  // 2
    {0b111, 0b001, 0b111, 0b001, 0b111},  // 3
    {0b101, 0b101, 0b111, 0b001, 0b001},  // 4
    {0b111, 0b100, 0b111, 0b001, 0b111},  // 5
    {0b111, 0b100, 0b111, 0b101, 0b111},  // 6
    {0b111, 0b001, 0b001, 0b001, 0b001},  // 7
    {0b111, 0b101, 0b111, 0b101, 0b111},  // 8
    {0b111, 0b101, 0b111, 0b001, 0b111},  // 9
    {0b000, 0b000, 0b000, 0b000, 0b010},  // .
}};

constexpr int kMinLegendWidth = 64;
constexpr Rgb8 kSeparatorGrey{128, 128, 128};
constexpr Rgb8 kLegendGrey{80, 80, 80};
constexpr Rgb8 kInk{255, 255, 255};

int legend_unit(int width) { return std::clamp(width / 200, 1, 4); }

void put(Image& image, int x, int y, const Rgb8& colour) {
    if (x < 0 || y < 0 || x >= image.width || y >= image.height) return;
    std::uint8_t* p = image.at(x, y);
    p[0] = colour[0];
    p[1] = colour[1];
    p[2] = colour[2];
    p[3] = 255;
}

void fill(Image& image, int x0, int y0, int w, int h, const Rgb8& colour) {
    for (int y = y0; y < y0 + h; ++y) {
        for (int x = x0; x < x0 + w; ++x) put(image, x, y, colour);
    }
}

int text_width(const std::string& text, int unit) { return (4 * int(text.size()) - 1) * unit; }

void draw_text(Image& image, int x0, int y0, const std::string& text, int unit) {
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char ch = text[i];
        if (ch != '.' && (ch < '0' || ch > '9')) continue;
        const auto& glyph = kGlyphs[ch == '.' ? 10 : static_cast<std::size_t>(ch - '0')];
        const int gx = x0 + int(i) * 4 * unit;
        for (int row = 0; row < 5; ++row) {
            for (int col = 0; col < 3; ++col) {
                if ((glyph[static_cast<std::size_t>(row)] >> (2 - col)) & 1) {
                    fill(image, gx + col * unit, y0 + row * unit, unit, unit, kInk);
                }
            }
        }
    }
}

}  // namespace

int map_legend_height(int width) { return 1 + 20 * legend_unit(width); }

std::pair<int, int> map_with_legend_size(int width, int height) {
    return {std::max(width, kMinLegendWidth), height + map_legend_height(width)};
}

Image with_legend(const Image& picture, const MapLegend& legend) {
    const int u = legend_unit(picture.width);
    const auto [width, height] = map_with_legend_size(picture.width, picture.height);
    Image out(width, height);

    // The picture; columns beyond its width are legend grey.
    fill(out, 0, 0, width, picture.height, kLegendGrey);
    for (int y = 0; y < picture.height; ++y) {
        for (int x = 0; x < picture.width; ++x) {
            const std::uint8_t* p = picture.at(x, y);
            put(out, x, y, {p[0], p[1], p[2]});
        }
    }

    const int top = picture.height;
    fill(out, 0, top, width, 1, kSeparatorGrey);
    const int strip = top + 1;
    fill(out, 0, strip, width, 20 * u, kLegendGrey);
    const int bar_y = strip + 2 * u, bar_h = 8 * u;
    const int tick_y = bar_y + bar_h, tick_h = 2 * u;
    const int text_y = tick_y + tick_h + u;

    const int margin = 6 * u;  // room for half of a 3-character label at either end
    const int swatch_x = margin, swatch_w = 4 * u;
    // Room between the swatch and the ramp for both their labels ("0" and "1") with a gap.
    const int ramp_x0 = legend.swatch ? swatch_x + swatch_w + 9 * u : margin;
    const int ramp_x1 = width - 1 - margin;  // inclusive; ramp_x1 > ramp_x0 since width >= 64
    if (legend.swatch) fill(out, swatch_x, bar_y, swatch_w, bar_h, *legend.swatch);
    for (int x = ramp_x0; x <= ramp_x1; ++x) {
        const double t = double(x - ramp_x0) / double(ramp_x1 - ramp_x0);
        fill(out, x, bar_y, 1, bar_h, legend.ramp(t));
    }

    struct Label {
        int tick_x;
        std::string text;
        bool optional;
    };
    std::vector<Label> labels;
    if (legend.swatch && !legend.swatch_text.empty()) {
        labels.push_back({swatch_x + swatch_w / 2, legend.swatch_text, false});
    }
    for (std::size_t i = 0; i < legend.ticks.size(); ++i) {
        const double at = std::clamp(legend.ticks[i].at, 0.0, 1.0);
        labels.push_back({ramp_x0 + int(std::lround(at * double(ramp_x1 - ramp_x0))),
                          legend.ticks[i].text, i >= legend.required});
    }

    std::vector<std::pair<int, int>> used;  // drawn label extents [x0, x1)
    for (const Label& label : labels) {
        const int w = text_width(label.text, u);
        const int x0 = std::clamp(label.tick_x - w / 2, 0, width - w);
        const bool overlaps = std::any_of(used.begin(), used.end(), [&](const auto& extent) {
            return x0 < extent.second + u && extent.first < x0 + w + u;
        });
        if (label.optional && overlaps) continue;
        fill(out, label.tick_x - (u - 1) / 2, tick_y, u, tick_h, kInk);
        draw_text(out, x0, text_y, label.text, u);
        used.emplace_back(x0, x0 + w);
    }
    return out;
}

}  // namespace phonglab

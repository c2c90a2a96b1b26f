#include "ui/layout.hpp"

#include <algorithm>
#include <cmath>

namespace phonglab::ui {
namespace {

// The first of two lengths sharing `total`: `fraction` of it, kept at least `min_a` with at
// least `min_b` left over; where `total` cannot give both minimums, shared in their proportion.
float first_part(float total, float fraction, float min_a, float min_b) {
    total = std::max(0.0f, total);
    if (total < min_a + min_b) return total * min_a / (min_a + min_b);
    return std::clamp(fraction * total, min_a, total - min_b);
}

float clamp_fraction(float f, float fallback) { return std::isfinite(f) ? std::clamp(f, 0.05f, 0.95f) : fallback; }

// A panel at the top of a column: `h` tall from `y0`.
Rect top_part(float x0, float x1, float y0, float h) { return Rect{x0, y0, x1, y0 + h}; }

}  // namespace

const char* panel_name(Panel panel) {
    static constexpr const char* kNames[kPanelCount] = {"Light", "Material", "Preview", "Presets", "View", "Stats"};
    return kNames[std::size_t(panel)];
}

LayoutSplits sanitised(LayoutSplits s) {
    const LayoutSplits d;
    s.left = clamp_fraction(s.left, d.left);
    s.right = clamp_fraction(s.right, d.right);
    s.preview = clamp_fraction(s.preview, d.preview);
    s.light = clamp_fraction(s.light, d.light);
    s.view = clamp_fraction(s.view, d.view);
    return s;
}

PanelLayout compute_layout(float width, float height, float top, const LayoutSplits& splits_in) {
    const LayoutSplits s = sanitised(splits_in);
    const float m = kLayoutMargin, g = kLayoutGap;
    width = std::max(width, 2 * m + 2 * g + 3.0f);
    height = std::max(height, top + 2 * m + g + 2.0f);

    // Columns: both sides as asked within their bounds; where the centre would get less than
    // its minimum (or, in a tiny window, a third), what they have above their minimum goes
    // first, in its proportion, and only then both shrink alike.
    const float usable = width - 2 * m - 2 * g;
    float left = std::clamp(s.left * width, kMinSideWidth, kMaxSideWidth);
    float right = std::clamp(s.right * width, kMinSideWidth, kMaxSideWidth);
    const float sides_room = std::max(usable - kMinCentreWidth, usable * 2.0f / 3.0f);
    if (const float excess = left + right - sides_room; excess > 0) {
        const float slack_left = left - kMinSideWidth, slack_right = right - kMinSideWidth;
        const float slack = slack_left + slack_right;
        if (slack >= excess) {
            left -= excess * slack_left / slack;
            right -= excess * slack_right / slack;
        } else {
            const float scale = sides_room / (2 * kMinSideWidth);
            left = right = kMinSideWidth * scale;
        }
    }
    const float x0 = m, x1 = x0 + left, x2 = x1 + g, x4 = width - m, x3 = x4 - right, x2e = x3 - g;

    const float y0 = top + m, y_end = height - m;
    const float column = y_end - y0 - g;  // each column holds two panels and one gap
    const float preview_h = first_part(column, s.preview, kMinPreviewHeight, kMinPresetsHeight);
    const float light_h = first_part(column, s.light, kMinPanelHeight, kMinPanelHeight);
    const float view_h = first_part(column, s.view, kMinPanelHeight, kMinPanelHeight);

    PanelLayout out;
    auto& p = out.panels;
    p[std::size_t(Panel::Light)] = top_part(x0, x1, y0, light_h);
    p[std::size_t(Panel::Material)] = Rect{x0, y0 + light_h + g, x1, y_end};
    p[std::size_t(Panel::Preview)] = top_part(x2, x2e, y0, preview_h);
    p[std::size_t(Panel::Presets)] = Rect{x2, y0 + preview_h + g, x2e, y_end};
    p[std::size_t(Panel::View)] = top_part(x3, x4, y0, view_h);
    p[std::size_t(Panel::Stats)] = Rect{x3, y0 + view_h + g, x4, y_end};
    auto& k = out.splitters;
    k[std::size_t(Splitter::Left)] = Rect{x1, y0, x2, y_end};
    k[std::size_t(Splitter::Right)] = Rect{x2e, y0, x3, y_end};
    k[std::size_t(Splitter::Preview)] = Rect{x2, y0 + preview_h, x2e, y0 + preview_h + g};
    k[std::size_t(Splitter::Light)] = Rect{x0, y0 + light_h, x1, y0 + light_h + g};
    k[std::size_t(Splitter::View)] = Rect{x3, y0 + view_h, x4, y0 + view_h + g};
    return out;
}

LayoutSplits drag_splitter(const LayoutSplits& splits, Splitter which, float x, float y, float width, float height,
                           float top) {
    LayoutSplits s = sanitised(splits);
    const float m = kLayoutMargin, g = kLayoutGap;
    const float column = std::max(1.0f, height - top - 2 * m - g);
    const float y_in_column = y - (top + m) - g / 2;
    width = std::max(width, 1.0f);
    switch (which) {
        case Splitter::Left: s.left = (x - m - g / 2) / width; break;
        case Splitter::Right: s.right = (width - m - x - g / 2) / width; break;
        case Splitter::Preview: s.preview = y_in_column / column; break;
        case Splitter::Light: s.light = y_in_column / column; break;
        case Splitter::View: s.view = y_in_column / column; break;
    }
    return sanitised(s);
}

}  // namespace phonglab::ui

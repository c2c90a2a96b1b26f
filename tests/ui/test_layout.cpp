// The editor's layout (ui/layout.hpp) at every window size from the smallest the editor opens
// to 4K: each panel inside the window and below the menu bar, none overlapping another, the
// minimum sizes kept where there is room, and a splitter's drag putting the gap under the pointer.
#include "ui/layout.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <string>
#include <vector>
#include <utility>

namespace phonglab {
namespace {

using ui::compute_layout;
using ui::LayoutSplits;
using ui::Panel;
using ui::PanelLayout;
using ui::Splitter;

constexpr float kTop = 19.0f;

const std::pair<float, float> kSizes[] = {{320, 240},   {640, 480},   {800, 600},   {1024, 640},  {1280, 800},
                                          {1366, 768},  {1600, 1000}, {1920, 1080}, {2560, 1440}, {3840, 2160},
                                          {3840, 600},  {700, 2000}};

std::vector<LayoutSplits> some_splits() {
    std::vector<LayoutSplits> all{LayoutSplits{}};
    for (float f : {0.05f, 0.5f, 0.95f}) all.push_back(LayoutSplits{f, f, f, f, f});
    all.push_back(LayoutSplits{0.95f, 0.05f, 0.05f, 0.95f, 0.3f});
    return all;
}

TEST(Layout, EveryPanelIsInsideTheWindowAndNoneOverlaps) {
    for (const auto& [w, h] : kSizes) {
        for (const LayoutSplits& splits : some_splits()) {
            const PanelLayout layout = compute_layout(w, h, kTop, splits);
            const ui::Rect window{0, kTop, w, h};
            const std::string at = std::to_string(int(w)) + "x" + std::to_string(int(h));
            for (std::size_t i = 0; i < ui::kPanelCount; ++i) {
                const ui::Rect& r = layout.panels[i];
                EXPECT_TRUE(window.contains(r)) << ui::panel_name(Panel(i)) << " at " << at;
                EXPECT_GT(r.width(), 10.0f) << ui::panel_name(Panel(i)) << " at " << at;
                EXPECT_GT(r.height(), 10.0f) << ui::panel_name(Panel(i)) << " at " << at;
                for (std::size_t j = i + 1; j < ui::kPanelCount; ++j) {
                    EXPECT_FALSE(r.overlaps(layout.panels[j]))
                        << ui::panel_name(Panel(i)) << " and " << ui::panel_name(Panel(j)) << " at " << at;
                }
                for (const ui::Rect& gap : layout.splitters) EXPECT_FALSE(r.overlaps(gap)) << at;
            }
        }
    }
}

TEST(Layout, MinimumSizesHoldFrom1024x640Up) {
    for (const auto& [w, h] : kSizes) {
        if (w < 1024 || h < 640) continue;
        for (const LayoutSplits& splits : some_splits()) {
            const PanelLayout l = compute_layout(w, h, kTop, splits);
            for (Panel side : {Panel::Light, Panel::Material, Panel::View, Panel::Stats}) {
                EXPECT_GE(l[side].width(), ui::kMinSideWidth) << w << "x" << h;
                EXPECT_LE(l[side].width(), ui::kMaxSideWidth) << w << "x" << h;
                EXPECT_GE(l[side].height(), ui::kMinPanelHeight) << w << "x" << h;
            }
            EXPECT_GE(l[Panel::Preview].width(), ui::kMinCentreWidth) << w << "x" << h;
            EXPECT_GE(l[Panel::Preview].height(), ui::kMinPreviewHeight) << w << "x" << h;
            EXPECT_GE(l[Panel::Presets].height(), ui::kMinPresetsHeight) << w << "x" << h;
        }
    }
}

TEST(Layout, TheDefaultGivesThePreviewTheLargestPanelAndUsesTheWholeWindow) {
    for (const auto& [w, h] : kSizes) {
        if (w < 1024 || h < 640 || w > 2 * h) continue;
        const PanelLayout l = compute_layout(w, h, kTop, LayoutSplits{});
        const float preview = l[Panel::Preview].width() * l[Panel::Preview].height();
        for (std::size_t i = 0; i < ui::kPanelCount; ++i) {
            if (Panel(i) != Panel::Preview) {
                EXPECT_GT(preview, l.panels[i].width() * l.panels[i].height()) << w;
            }
        }
        // Margins and gaps aside, nothing is left over.
        EXPECT_FLOAT_EQ(l[Panel::Light].x0, ui::kLayoutMargin);
        EXPECT_FLOAT_EQ(l[Panel::Stats].x1, w - ui::kLayoutMargin);
        EXPECT_FLOAT_EQ(l[Panel::Presets].y1, h - ui::kLayoutMargin);
        EXPECT_FLOAT_EQ(l[Panel::Preview].x0, l[Panel::Light].x1 + ui::kLayoutGap);
    }
    // At 1920x1080 the preview is far larger than the first-run one the fixed layout had (560 px).
    const PanelLayout hd = compute_layout(1920, 1080, kTop, LayoutSplits{});
    EXPECT_GT(hd[Panel::Preview].width(), 800.0f);
    EXPECT_GT(hd[Panel::Preview].height(), 700.0f);
}

TEST(Layout, DraggingASplitterPutsItsGapUnderThePointer) {
    const float w = 1600, h = 1000;
    const PanelLayout before = compute_layout(w, h, kTop, LayoutSplits{});
    struct Case {
        Splitter splitter;
        float x, y;
    };
    const Case cases[] = {{Splitter::Left, 420, 500}, {Splitter::Right, 1150, 500}, {Splitter::Preview, 800, 600},
                          {Splitter::Light, 100, 400}, {Splitter::View, 1500, 700}};
    for (const Case& c : cases) {
        const LayoutSplits dragged = ui::drag_splitter(LayoutSplits{}, c.splitter, c.x, c.y, w, h, kTop);
        const PanelLayout after = compute_layout(w, h, kTop, dragged);
        const ui::Rect& gap = after[c.splitter];
        const bool sideways = c.splitter == Splitter::Left || c.splitter == Splitter::Right;
        const float middle = sideways ? (gap.x0 + gap.x1) / 2 : (gap.y0 + gap.y1) / 2;
        EXPECT_NEAR(middle, sideways ? c.x : c.y, 0.5f) << int(c.splitter);
        EXPECT_FALSE(after[c.splitter] == before[c.splitter]) << int(c.splitter);
        // The other splits stay.
        for (std::size_t s = 0; s < ui::kSplitterCount; ++s) {
            if (Splitter(s) == c.splitter) continue;
            const bool column_moved = sideways && (Splitter(s) == Splitter::Preview || Splitter(s) == Splitter::Light ||
                                                   Splitter(s) == Splitter::View);
            if (!column_moved) {
                EXPECT_EQ(after.splitters[s], before.splitters[s]) << int(c.splitter) << " moved " << s;
            }
        }
    }
    // Dragged past the bounds: the panels keep their minimum.
    const LayoutSplits far = ui::drag_splitter(LayoutSplits{}, Splitter::Left, 5000, 0, w, h, kTop);
    EXPECT_GE(compute_layout(w, h, kTop, far)[Panel::Preview].width(), ui::kMinCentreWidth);
}

TEST(Layout, SplitsFromAFileAreKeptInRange) {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const LayoutSplits s = ui::sanitised(LayoutSplits{nan, -3.0f, 7.0f, std::numeric_limits<float>::infinity(), 0.4f});
    EXPECT_EQ(s.left, LayoutSplits{}.left);
    EXPECT_EQ(s.right, 0.05f);
    EXPECT_EQ(s.preview, 0.95f);
    EXPECT_EQ(s.light, LayoutSplits{}.light);
    EXPECT_EQ(s.view, 0.4f);
}

}  // namespace
}  // namespace phonglab

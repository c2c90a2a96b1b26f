// Where the editor's panels go: computed from the window's size every frame, so they reflow
// from 1024x640 to 4K and none is ever off screen. Three columns (Light over Material; the
// preview over the presets; View over Stats) whose proportions are five splits the user drags
// at the gaps between panels; the app keeps them between runs (window.json) and View -> Reset
// layout brings back the defaults. Pure arithmetic: no ImGui, so it is tested at any size.
#pragma once

#include "ui/rect.hpp"

#include <array>
#include <cstddef>

namespace phonglab::ui {

struct LayoutSplits {
    float left = 0.27f;     // the left column's width, a fraction of the window's
    float right = 0.27f;    // the right column's
    float preview = 0.74f;  // the preview's height, a fraction of the centre column's
    float light = 0.52f;    // the Light panel's, of the left column's
    float view = 0.55f;     // the View panel's, of the right column's
    friend bool operator==(const LayoutSplits&, const LayoutSplits&) = default;
};

enum class Panel : unsigned char { Light, Material, Preview, Presets, View, Stats };
inline constexpr std::size_t kPanelCount = 6;
// Each gap between two panels drags one split.
enum class Splitter : unsigned char { Left, Right, Preview, Light, View };
inline constexpr std::size_t kSplitterCount = 5;

// The window's name of each panel ("Light", ...).
const char* panel_name(Panel panel);

struct PanelLayout {
    std::array<Rect, kPanelCount> panels;
    std::array<Rect, kSplitterCount> splitters;  // the gaps, each as wide as kLayoutGap
    const Rect& operator[](Panel p) const { return panels[std::size_t(p)]; }
    const Rect& operator[](Splitter s) const { return splitters[std::size_t(s)]; }
};

inline constexpr float kLayoutMargin = 4.0f;  // between the panels and the window's edges
inline constexpr float kLayoutGap = 6.0f;     // between panels: the splitters
// Sizes a split never takes a panel below (or a side column above) while the window has room.
inline constexpr float kMinSideWidth = 300.0f, kMaxSideWidth = 560.0f, kMinCentreWidth = 220.0f;
inline constexpr float kMinPreviewHeight = 160.0f, kMinPresetsHeight = 130.0f, kMinPanelHeight = 120.0f;

// The panels of a width x height window whose menu bar is `top` pixels tall. Every panel lies
// inside the window and below the menu bar, and no two overlap, at any size; the minimum sizes
// hold where the window is large enough for all of them (1024x640 is).
PanelLayout compute_layout(float width, float height, float top, const LayoutSplits& splits);

// The splits after dragging `which` to the pointer at (x, y); the others stay.
LayoutSplits drag_splitter(const LayoutSplits& splits, Splitter which, float x, float y, float width, float height,
                           float top);

// Splits read from a file: each within [0.05, 0.95], the defaults where a value is not a number.
LayoutSplits sanitised(LayoutSplits splits);

}  // namespace phonglab::ui

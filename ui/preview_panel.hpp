// The preview viewport: shows the offscreen render (a texture the app owns) at the panel's
// size, and turns mouse input over it into orbit-camera moves: drag rotates, the wheel zooms,
// a double click resets.
#pragma once

#include "core/scene/light_gizmo.hpp"
#include "core/scene/scene.hpp"

#include <imgui.h>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace phonglab::ui {

// An OpenGL texture name as ImGui's backend wants it (no GL call: just the conversion).
inline ImTextureID texture_id(unsigned gl_texture) {
    return reinterpret_cast<ImTextureID>(static_cast<std::uintptr_t>(gl_texture));
}

struct PreviewFrame {
    ImTextureID texture = nullptr;  // GL texture, origin bottom-left
    int width = 0, height = 0;      // size of what the texture holds
};

// A/B comparison: A is a pinned state (or a loaded screenshot), B the live one.
enum class CompareMode : unsigned char {
    Off,         // B alone
    SideBySide,  // A left, B right, each half the panel
    Split,       // A left of a draggable line, B right of it, over one picture
    Flip,        // A alone (toggle back and forth with B)
    Diff,        // the heat map of |A - B| (or its FLIP map) with its legend
};

// Which map the Diff mode shows: the max-channel |A - B| in 8-bit levels, or LDR-FLIP's
// perceptual error (core/imaging/flip.hpp) with its mean.
enum class DiffMap : unsigned char { Abs, Flip };

struct CompareFrames {
    CompareMode mode = CompareMode::Off;
    PreviewFrame a;     // A, drawn as B is (same size and camera) or the loaded picture
    PreviewFrame diff;  // heat map (origin top-left: an uploaded image)
    float split = 0.5f; // where the split line is, 0..1 of the width
    std::string a_label; // what A is ("pinned mine.json"), in its caption
};

struct PreviewResult {
    int wanted_width = 0, wanted_height = 0;  // size B (and A) should be drawn at, in pixels
    bool camera_changed = false;
    float split = 0.5f;  // the split line after this frame's drag
    // A click (pressed and released without a drag) on B's picture: where, in its pixels, y down.
    std::optional<ImVec2> clicked;
    std::optional<int> grabbed_light;  // a light's handle was pressed: select that light
    bool light_moved = false;          // a handle's drag changed its light this frame
};

// Handles over the live picture for every light, numbered as in the Light panel, the selected
// one brighter: a ring at a point, spot or rect light's position (with a rect's outline, and a
// spot's axis stroke ending in its aim handle), and a small sun for a directional light on a
// sphere around the model, in its direction. Dragging a handle moves the light
// (core/scene/light_gizmo.hpp) and selects it.
struct GizmoDrag {
    int light = -1;  // -1: no drag
    GizmoHandle handle = GizmoHandle::Position;
    Light start;       // the light when the drag began
    ImVec2 handle_at;  // where its handle was, in picture pixels
    ImVec2 pressed_at; // where the pointer was pressed, in screen pixels
    bool grabbed = false;  // this press took a handle (so its release is no click on the model)
};
struct LightMarkers {
    std::vector<Light>* lights = nullptr;  // nothing drawn when null
    int selected = -1;
    // The sphere the model is drawn within (its shape or OBJ scaled into the unit sphere, then
    // the model transform): a light inside it or behind it, seen from the eye, is drawn faint
    // instead of over the model; the directional handles sit around it.
    GizmoSphere model;
    // The drag in progress, kept by the caller between frames; null: the handles only show.
    GizmoDrag* drag = nullptr;
};

// Whether the model's bounding sphere hides `point` from `eye`: the point is inside it, or the
// sphere cuts the segment from the eye to the point.
bool hidden_by_model(const glm::dvec3& eye, const glm::dvec3& point, const glm::dvec3& centre, double radius);

PreviewResult draw_preview(const PreviewFrame& frame, Camera& camera, const CompareFrames& compare = {},
                           const LightMarkers& markers = {});

// Where a world point lands in a width x height picture of `camera` (pixels, y down), or
// nothing behind the camera. The markers' projection, exposed for tests.
std::optional<ImVec2> project_to_picture(const Camera& camera, const glm::vec3& world, int width, int height);

// The orbit arithmetic, separate so it can be tested without a window.
void orbit(Camera& camera, float drag_dx, float drag_dy);
void zoom(Camera& camera, float wheel);

}  // namespace phonglab::ui

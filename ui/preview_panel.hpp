// The preview viewport: shows the offscreen render (a texture the app owns) at the panel's
// size, and turns mouse input over it into orbit-camera moves: drag rotates, the wheel zooms,
// a double click resets.
#pragma once

#include "renderer/model.hpp"

#include <imgui.h>

namespace phonglab::ui {

struct PreviewFrame {
    ImTextureID texture = nullptr;  // GL texture, origin bottom-left
    int width = 0, height = 0;      // size of what the texture holds
};

struct PreviewResult {
    int wanted_width = 0, wanted_height = 0;  // the panel's content size, in pixels
    bool camera_changed = false;
};

PreviewResult draw_preview(const PreviewFrame& frame, Camera& camera);

// The orbit arithmetic, separate so it can be tested without a window.
void orbit(Camera& camera, float drag_dx, float drag_dy);
void zoom(Camera& camera, float wheel);

}  // namespace phonglab::ui

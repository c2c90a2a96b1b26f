// The editor's panels. Each edits plain data and returns whether it changed anything this
// frame; widgets come from the parameter table (core/scene/params.hpp), so a panel cannot produce
// a value outside the domain. No GL here.
#pragma once

#include "core/scene/scene.hpp"

#include <imgui.h>

#include <deque>
#include <string>
#include <vector>

namespace phonglab::ui {

// One light: its type, colours, and the controls its type uses (direction; position and
// attenuation; the spot's cone).
bool draw_light_panel(Light& light);
// The scene's lights: a row per light to select one, add, duplicate, delete, move up and down
// (at most kMaxLights), and the selected light's panel. `selected` is clamped to the list.
bool draw_lights_panel(std::vector<Light>& lights, int& selected);
// `texture_editable` false: the texture is shown, not edited (an OBJ's material's map_Kd).
bool draw_material_panel(Material& material, TermSwitches& terms, bool texture_editable = true);
// Shape, tessellation, background, output mapping, model transform, camera.
bool draw_view_panel(Scene& scene);

struct FrameStats {
    std::deque<float> cpu_ms;  // newest last
    std::deque<float> gpu_ms;
    std::size_t triangles = 0;
    std::string shading_mode = "per-fragment Phong, world space";
    std::string gl_renderer;
    std::string gl_version;
    int preview_width = 0, preview_height = 0;

    static constexpr std::size_t kHistory = 120;
    void push(std::deque<float>& series, float value) {
        series.push_back(value);
        if (series.size() > kHistory) series.pop_front();
    }
};
void draw_stats_panel(const FrameStats& stats);

// Widgets shared by the panels (exposed for tests).
// The diffuse texture: its file (applied on Enter), whether it multiplies m_a too, and a button
// to drop it. Part of the Material panel.
bool texture_controls(Material& material);
// A float RGB colour editor with HDR values, clamped to the parameter's range; `intensity`
// adds a multiplier slider (the colour's largest component).
bool colour_edit(const char* label, glm::vec3& colour, const char* tooltip, bool intensity);
// ImGui::SliderFloat, and while shift is held during a drag the value moves a tenth as fast as
// the pointer (in the slider's own travel: a ratio on a logarithmic one). Letting go of shift
// mid-drag puts the value back under the pointer, as a plain slider has it.
bool fine_slider(const char* label, float* v, float low, float high, const char* format, ImGuiSliderFlags flags);
// The light-direction sphere: drag on the disc to place the light (shift: back hemisphere).
bool direction_widget(const char* id, glm::vec3& direction, float radius);

}  // namespace phonglab::ui

#include "ui/preview_panel.hpp"

#include "renderer/params.hpp"
#include "ui/item_log.hpp"

#include <imgui_internal.h>

#include <algorithm>
#include <cmath>

namespace phonglab::ui {

namespace {
constexpr float kDegreesPerPixel = 0.4f;
constexpr double kZoomPerNotch = 0.9;
}  // namespace

void orbit(Camera& camera, float drag_dx, float drag_dy) {
    const ParamSpec& el = param_spec(ParamId::CameraElevation);
    camera.azimuth_deg = std::remainder(camera.azimuth_deg - drag_dx * kDegreesPerPixel, 360.0);
    camera.elevation_deg = std::clamp(camera.elevation_deg + drag_dy * kDegreesPerPixel, el.min, el.max);
}

void zoom(Camera& camera, float wheel) {
    const ParamSpec& d = param_spec(ParamId::CameraDistance);
    camera.distance = std::clamp(camera.distance * std::pow(kZoomPerNotch, double(wheel)), d.min, d.max);
}

PreviewResult draw_preview(const PreviewFrame& frame, Camera& camera) {
    PreviewResult result;
    const ImVec2 avail = ImGui::GetContentRegionAvail();
    result.wanted_width = std::max(1, int(avail.x));
    result.wanted_height = std::max(1, int(avail.y));

    const ImVec2 corner = ImGui::GetCursorScreenPos();
    ImGui::InvisibleButton("##preview", ImVec2(float(result.wanted_width), float(result.wanted_height)),
                           ImGuiButtonFlags_MouseButtonLeft);
    ItemLog::instance().note_last_item("preview");
    if (frame.texture != nullptr && frame.width > 0 && frame.height > 0) {
        // GL textures start at the bottom row: flip v.
        ImGui::GetWindowDrawList()->AddImage(
            frame.texture, corner,
            ImVec2(corner.x + float(frame.width), corner.y + float(frame.height)), ImVec2(0, 1),
            ImVec2(1, 0));
    }
    const ImGuiIO& io = ImGui::GetIO();
    if (ImGui::IsItemHovered() && ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left)) {
        const Camera reset;
        camera = reset;
        result.camera_changed = true;
    } else if (ImGui::IsItemActive() && (io.MouseDelta.x != 0.0f || io.MouseDelta.y != 0.0f)) {
        orbit(camera, io.MouseDelta.x, io.MouseDelta.y);
        result.camera_changed = true;
    }
    if (ImGui::IsItemHovered() && io.MouseWheel != 0.0f) {
        zoom(camera, io.MouseWheel);
        result.camera_changed = true;
    }
    // The help appears only after the pointer rests on the preview a while, not on every pass.
    if (ImGui::IsItemHovered() && !ImGui::IsItemActive() && ImGui::GetCurrentContext()->HoveredIdTimer > 1.0f) {
        ImGui::SetTooltip("drag: orbit, wheel: zoom, double-click: reset camera");
    }
    return result;
}

}  // namespace phonglab::ui

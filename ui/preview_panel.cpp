#include "ui/preview_panel.hpp"

#include "core/scene/camera.hpp"
#include "core/scene/params.hpp"
#include "ui/item_log.hpp"

#include <imgui_internal.h>

#include <algorithm>
#include <cmath>
#include <string>

#include <glm/geometric.hpp>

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

namespace {

// Draws a GL texture (origin bottom-left) over [x0, x1) of the picture at `corner`, showing the
// same columns of the texture, so two textures drawn side by side line up like one picture.
void draw_columns(ImDrawList* draw, const PreviewFrame& frame, ImVec2 corner, float x0, float x1,
                  bool origin_top_left = false) {
    if (frame.texture == nullptr || frame.width <= 0 || frame.height <= 0 || x1 <= x0) return;
    const float w = float(frame.width);
    const float v_top = origin_top_left ? 0.0f : 1.0f, v_bottom = origin_top_left ? 1.0f : 0.0f;
    draw->AddImage(frame.texture, ImVec2(corner.x + x0, corner.y),
                   ImVec2(corner.x + std::min(x1, w), corner.y + float(frame.height)),
                   ImVec2(x0 / w, v_top), ImVec2(std::min(x1, w) / w, v_bottom));
}

// A rect light's outline: its four corners joined where all four are in front of the camera.
void draw_rect_outline(ImDrawList* draw, const Light& light, const Camera& camera, ImVec2 corner, int width,
                       int height, ImU32 colour) {
    const glm::vec3 half_u = 0.5f * light.edge_u, half_v = 0.5f * light.edge_v;
    const glm::vec3 corners[4] = {light.position - half_u - half_v, light.position + half_u - half_v,
                                  light.position + half_u + half_v, light.position - half_u + half_v};
    ImVec2 points[4];
    for (int i = 0; i < 4; ++i) {
        const auto at = project_to_picture(camera, corners[i], width, height);
        if (!at) return;
        points[i] = ImVec2(corner.x + at->x, corner.y + at->y);
    }
    draw->AddPolyline(points, 4, colour, ImDrawFlags_Closed, 1.5f);
}

constexpr float kGrabRadius = 9.0f;  // pixels from a handle that grab it

ImU32 marker_colour(bool selected, bool hidden) {
    return hidden     ? IM_COL32(255, 230, 120, selected ? 110 : 55)
           : selected ? IM_COL32(255, 230, 120, 255)
                      : IM_COL32(255, 230, 120, 150);
}

struct ShownHandle {
    GizmoSpot spot;
    ImVec2 at;  // in picture pixels
};

// Draws every light's handles; returns where each one is, nearest the eye last.
std::vector<ShownHandle> draw_markers(ImDrawList* draw, const LightMarkers& markers, const Camera& camera,
                                      ImVec2 corner, int width, int height) {
    std::vector<ShownHandle> shown;
    if (!markers.lights) return shown;
    const glm::dvec3 eye = eye_position(camera);
    const ImVec2 lo = corner, hi(corner.x + float(width), corner.y + float(height));
    draw->PushClipRect(lo, hi, true);
    for (const GizmoSpot& spot : gizmo_handles(*markers.lights, markers.model)) {
        const Light& light = (*markers.lights)[std::size_t(spot.light)];
        const auto at = project_to_pixels(camera, spot.world, width, height);
        if (!at) continue;
        const ImVec2 pixel(float(at->x), float(at->y));
        shown.push_back({spot, pixel});
        const bool selected = spot.light == markers.selected;
        const bool hidden = hidden_by_model(eye, spot.world, markers.model.centre, markers.model.radius);
        const ImU32 colour = marker_colour(selected, hidden);
        const ImVec2 p(corner.x + pixel.x, corner.y + pixel.y);
        const std::string number = std::to_string(spot.light + 1);
        switch (spot.handle) {
            case GizmoHandle::Direction: {
                // A sun: a filled disc with a stroke towards the model.
                draw->AddCircleFilled(p, selected ? 6.0f : 4.5f, colour, 16);
                if (const auto c = project_to_pixels(camera, markers.model.centre, width, height)) {
                    const ImVec2 towards(corner.x + float(c->x), corner.y + float(c->y));
                    draw->AddLine(p, ImVec2(p.x + 0.25f * (towards.x - p.x), p.y + 0.25f * (towards.y - p.y)), colour,
                                  1.5f);
                }
                draw->AddText(ImVec2(p.x + 8.0f, p.y - 8.0f), colour, number.c_str());
                break;
            }
            case GizmoHandle::Position:
                draw->AddCircle(p, selected ? 7.0f : 5.0f, colour, 16, selected ? 2.0f : 1.5f);
                if (light.type == LightType::Rect) draw_rect_outline(draw, light, camera, corner, width, height, colour);
                draw->AddText(ImVec2(p.x + 8.0f, p.y - 8.0f), colour, number.c_str());
                break;
            case GizmoHandle::Aim:
                if (const auto from = project_to_pixels(camera, glm::dvec3(light.position), width, height)) {
                    draw->AddLine(ImVec2(corner.x + float(from->x), corner.y + float(from->y)), p, colour, 1.5f);
                }
                draw->AddRectFilled(ImVec2(p.x - 2.5f, p.y - 2.5f), ImVec2(p.x + 2.5f, p.y + 2.5f), colour);
                break;
        }
        ItemLog::instance().note_rect("light " + number + " " + to_string(spot.handle),
                                      Rect{p.x - 4, p.y - 4, p.x + 4, p.y + 4});
    }
    draw->PopClipRect();
    return shown;
}

// The handle within reach of `pointer` (picture pixels), nearest first; the selected light's
// wins a tie.
const ShownHandle* handle_under(const std::vector<ShownHandle>& shown, ImVec2 pointer, int selected) {
    const ShownHandle* best = nullptr;
    float best_distance = kGrabRadius * kGrabRadius;
    for (const ShownHandle& h : shown) {
        const float dx = h.at.x - pointer.x, dy = h.at.y - pointer.y;
        float d = dx * dx + dy * dy;
        if (h.spot.light == selected) d -= 1.0f;
        if (d <= best_distance) {
            best_distance = d;
            best = &h;
        }
    }
    return best;
}

// The preview item's press on a light's handle drags that light until the button is released
// (the item just drawn is the preview's). True while a drag holds the pointer: nothing else
// (orbit, the split line, a click) takes this frame's input.
bool drag_light_handles(const LightMarkers& markers, const std::vector<ShownHandle>& handles, const Camera& camera,
                        const PreviewFrame& frame, ImVec2 corner, PreviewResult& result) {
    if (!markers.drag || !markers.lights) return false;
    const ImGuiIO& io = ImGui::GetIO();
    GizmoDrag& drag = *markers.drag;
    const ImVec2 pointer(io.MousePos.x - corner.x, io.MousePos.y - corner.y);
    if (ImGui::IsItemActivated()) {
        drag = GizmoDrag{};
        if (const ShownHandle* h = handle_under(handles, pointer, markers.selected)) {
            drag = GizmoDrag{h->spot.light, h->spot.handle, (*markers.lights)[std::size_t(h->spot.light)], h->at,
                             io.MousePos, true};
            result.grabbed_light = h->spot.light;
        }
    }
    if (!ImGui::IsItemActive()) drag.light = -1;
    // A light that is not the one grabbed any more (deleted, its type changed): the drag ends.
    if (drag.light >= 0 && (std::size_t(drag.light) >= markers.lights->size() ||
                            (*markers.lights)[std::size_t(drag.light)].type != drag.start.type)) {
        drag.light = -1;
    }
    if (drag.light < 0) {
        if (ImGui::IsItemHovered() && !ImGui::IsItemActive() && handle_under(handles, pointer, markers.selected)) {
            ImGui::SetMouseCursor(ImGuiMouseCursor_Hand);
        }
        return false;
    }
    ImGui::SetMouseCursor(ImGuiMouseCursor_Hand);
    if (io.MouseDelta.x != 0.0f || io.MouseDelta.y != 0.0f) {
        const double x = double(drag.handle_at.x) + double(io.MousePos.x - drag.pressed_at.x);
        const double y = double(drag.handle_at.y) + double(io.MousePos.y - drag.pressed_at.y);
        Light& light = (*markers.lights)[std::size_t(drag.light)];
        const Light moved = drag_handle(drag.start, drag.handle, camera, frame.width, frame.height, x, y,
                                        markers.model);
        // Only what the handle moves: the rest of the light is as the panel has it now.
        if (moved.position != light.position || moved.direction != light.direction) {
            light.position = moved.position;
            light.direction = moved.direction;
            result.light_moved = true;
        }
    }
    return true;
}

// A caption in a picture's top-left corner: "A: pinned mine.json", "B (live)".
void draw_caption(ImDrawList* draw, ImVec2 at, const std::string& text, float max_width) {
    if (max_width < 24.0f) return;
    const ImVec2 size = ImGui::CalcTextSize(text.c_str());
    const ImVec2 lo(at.x + 6.0f, at.y + 6.0f);
    const ImVec2 hi(lo.x + std::min(size.x, max_width - 16.0f) + 8.0f, lo.y + size.y + 4.0f);
    draw->AddRectFilled(lo, hi, IM_COL32(0, 0, 0, 170), 3.0f);
    draw->PushClipRect(lo, hi, true);
    draw->AddText(ImVec2(lo.x + 4.0f, lo.y + 2.0f), IM_COL32(255, 255, 255, 230), text.c_str());
    draw->PopClipRect();
}

}  // namespace

bool hidden_by_model(const glm::dvec3& eye, const glm::dvec3& point, const glm::dvec3& centre, double radius) {
    if (glm::length(point - centre) < radius) return true;
    // The nearest point of the segment eye -> point to the centre, within the sphere?
    const glm::dvec3 d = point - eye;
    const double length_squared = glm::dot(d, d);
    if (!(length_squared > 0.0)) return false;
    const double t = std::clamp(glm::dot(centre - eye, d) / length_squared, 0.0, 1.0);
    return glm::length(eye + t * d - centre) < radius;
}

std::optional<ImVec2> project_to_picture(const Camera& camera, const glm::vec3& world, int width, int height) {
    const auto at = project_to_pixels(camera, glm::dvec3(world), width, height);
    if (!at) return std::nullopt;
    return ImVec2(float(at->x), float(at->y));
}

PreviewResult draw_preview(const PreviewFrame& frame, Camera& camera, const CompareFrames& compare,
                           const LightMarkers& markers) {
    PreviewResult result;
    result.split = compare.split;
    const ImVec2 avail = ImGui::GetContentRegionAvail();
    const int panel_width = std::max(1, int(avail.x));
    const int panel_height = std::max(1, int(avail.y));
    result.wanted_width = compare.mode == CompareMode::SideBySide ? std::max(1, panel_width / 2) : panel_width;
    result.wanted_height = panel_height;

    const ImVec2 corner = ImGui::GetCursorScreenPos();
    ImGui::InvisibleButton("##preview", ImVec2(float(panel_width), float(panel_height)),
                           ImGuiButtonFlags_MouseButtonLeft);
    ItemLog::instance().note_last_item("preview");
    ImDrawList* draw = ImGui::GetWindowDrawList();
    const float full = float(frame.width);
    std::vector<ShownHandle> handles;
    const std::string a_caption = compare.a_label.empty() ? std::string("A") : "A: " + compare.a_label;
    switch (compare.mode) {
        case CompareMode::Off:
            draw_columns(draw, frame, corner, 0, full);
            handles = draw_markers(draw, markers, camera, corner, frame.width, frame.height);
            break;
        case CompareMode::Flip:
            draw_columns(draw, compare.a, corner, 0, float(compare.a.width));
            draw_caption(draw, corner, a_caption, float(compare.a.width));
            break;
        case CompareMode::Diff: {
            // The heat map carries its legend below the picture: shrink it to fit when needed.
            const PreviewFrame& d = compare.diff;
            if (d.texture == nullptr || d.height <= 0) break;
            const float scale = std::min(1.0f, float(panel_height) / float(d.height));
            draw->AddImage(d.texture, corner, ImVec2(corner.x + float(d.width) * scale, corner.y + float(d.height) * scale));
            break;
        }
        case CompareMode::SideBySide:
            draw_columns(draw, compare.a, corner, 0, float(compare.a.width));
            draw_columns(draw, frame, ImVec2(corner.x + float(compare.a.width), corner.y), 0, full);
            draw_caption(draw, corner, a_caption, float(compare.a.width));
            draw_caption(draw, ImVec2(corner.x + float(compare.a.width), corner.y), "B (live)", full);
            break;
        case CompareMode::Split: {
            const float line = compare.split * full;
            draw_columns(draw, compare.a, corner, 0, line);
            draw_columns(draw, frame, corner, line, full);
            draw->AddLine(ImVec2(corner.x + line, corner.y), ImVec2(corner.x + line, corner.y + float(frame.height)),
                          IM_COL32(255, 255, 255, 200), 1.0f);
            draw_caption(draw, corner, a_caption, line);
            draw_caption(draw, ImVec2(corner.x + line, corner.y), "B (live)", full - line);
            break;
        }
    }
    const ImGuiIO& io = ImGui::GetIO();
    if (drag_light_handles(markers, handles, camera, frame, corner, result)) return result;
    // In split mode a press near the line drags the line, elsewhere it orbits.
    bool& dragging_line = *ImGui::GetStateStorage()->GetBoolRef(ImGui::GetID("##split_drag"), false);
    if (compare.mode == CompareMode::Split && ImGui::IsItemActivated()) {
        dragging_line = std::abs(io.MousePos.x - (corner.x + compare.split * full)) <= 6.0f;
    }
    if (!ImGui::IsItemActive()) dragging_line = false;
    if (dragging_line) {
        result.split = std::clamp((io.MousePos.x - corner.x) / std::max(1.0f, full), 0.0f, 1.0f);
        return result;
    }
    // A click that did not drag, on B: where (B starts right of A side by side); not a click
    // that grabbed a light's handle.
    const bool grabbed = markers.drag && markers.drag->grabbed;
    if (ImGui::IsItemDeactivated() && !grabbed && io.MouseDragMaxDistanceSqr[ImGuiMouseButton_Left] < 9.0f &&
        (compare.mode == CompareMode::Off || compare.mode == CompareMode::Split ||
         compare.mode == CompareMode::SideBySide)) {
        const float left = compare.mode == CompareMode::SideBySide ? float(compare.a.width) : 0.0f;
        const ImVec2 at(io.MousePos.x - corner.x - left, io.MousePos.y - corner.y);
        if (at.x >= 0 && at.y >= 0 && at.x < float(frame.width) && at.y < float(frame.height)) result.clicked = at;
    }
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
        ImGui::SetTooltip("drag: orbit, wheel: zoom, double-click: reset camera; drag a light's handle to move it");
    }
    return result;
}

}  // namespace phonglab::ui

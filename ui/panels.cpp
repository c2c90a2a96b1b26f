#include "ui/panels.hpp"

#include "core/geometry/mesh.hpp"
#include "core/imaging/colour_hex.hpp"
#include "core/scene/light_placement.hpp"
#include "core/scene/params.hpp"
#include "core/scene/quality_budget.hpp"
#include "ui/direction.hpp"
#include "ui/item_log.hpp"

#include <imgui.h>
#include <imgui_internal.h>
#include <imgui_stdlib.h>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include <algorithm>
#include <array>
#include <map>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace phonglab::ui {
namespace {

std::string tooltip_of(ParamId id) {
    const ParamSpec& spec = param_spec(id);
    std::string text;
    if (!spec.symbol.empty()) text = std::string(spec.symbol) + " - ";
    text += spec.label;
    return text;
}

void tooltip(const std::string& text) {
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", text.c_str());
}

bool colour_param(const char* label, ParamId id, glm::vec3& colour, bool intensity) {
    return colour_edit(label, colour, tooltip_of(id).c_str(), intensity);
}

template <class E, std::size_t N>
bool combo(const char* label, E& value, const std::array<E, N>& values, const char* tip) {
    bool changed = false;
    if (ImGui::BeginCombo(label, std::string(to_string(value)).c_str())) {
        for (E v : values) {
            const bool selected = v == value;
            if (ImGui::Selectable(std::string(to_string(v)).c_str(), selected) && !selected) {
                value = v;
                changed = true;
            }
        }
        ImGui::EndCombo();
    }
    tooltip(tip);
    return changed;
}

}  // namespace

bool fine_slider(const char* label, float* v, float low, float high, const char* format, ImGuiSliderFlags flags) {
    const float before = *v;
    bool changed = ImGui::SliderFloat(label, v, low, high, format, flags);
    const ImGuiIO& io = ImGui::GetIO();
    // Not while a value is typed into it (ctrl+click): shift there is a capital letter.
    if (!ImGui::IsItemActive() || !io.KeyShift || ImGui::TempInputIsActive(ImGui::GetItemID())) return changed;
    // Shift held: from the value before this frame, a tenth of the pointer's move, in the
    // slider's own travel (a log slider's is a ratio).
    const float width = std::max(1.0f, ImGui::GetItemRectSize().x);
    const float step = 0.1f * io.MouseDelta.x / width;
    float fine = before;
    if (flags & ImGuiSliderFlags_Logarithmic) {
        const float floor = std::max(low, 1e-3f);
        fine = std::max(before, floor) * std::pow(high / floor, step);
    } else {
        fine = before + step * (high - low);
    }
    *v = std::clamp(fine, low, high);
    return *v != before;
}

namespace {

bool slider_param(const char* label, ParamId id, double& value, const char* format) {
    const ParamSpec& spec = param_spec(id);
    float v = static_cast<float>(value);
    const ImGuiSliderFlags flags =
        ImGuiSliderFlags_AlwaysClamp | (spec.logarithmic ? ImGuiSliderFlags_Logarithmic : 0);
    const auto [low, high] = slider_range(spec);
    const bool changed = fine_slider(label, &v, float(low), float(high), format, flags);
    tooltip(tooltip_of(id) + " (ctrl+click to type a value, shift+drag for fine steps)");
    ItemLog::instance().note_last_item(label);
    if (changed) value = std::clamp(double(v), spec.min, spec.max);
    return changed;
}

}  // namespace

namespace {

// The right-click menu of a colour editor: its sRGB hex to type or paste (Enter applies) and
// to copy. True when it changed the colour.
bool srgb_hex_menu(glm::vec3& colour, const std::string& hex) {
    bool changed = false;
    if (!ImGui::BeginPopupContextItem("##srgb")) return false;
    static std::string typed;
    if (ImGui::IsWindowAppearing()) typed = hex;
    ImGui::TextUnformatted("sRGB hex (three.js, CSS)");
    ImGui::SetNextItemWidth(120.0f);
    const bool entered = ImGui::InputText("##hex", &typed, ImGuiInputTextFlags_EnterReturnsTrue);
    ItemLog::instance().note_last_item("sRGB hex");
    if (entered) {
        if (const auto linear = linear_from_srgb_hex(typed)) {
            colour = *linear;
            changed = true;
            ImGui::CloseCurrentPopup();
        }
    }
    const bool valid = linear_from_srgb_hex(typed).has_value();
    if (!valid) ImGui::TextDisabled("#RRGGBB, RRGGBB or 0xRRGGBB");
    if (ImGui::Button("copy")) ImGui::SetClipboardText(hex.c_str());
    ImGui::SameLine();
    ImGui::TextDisabled("%s", hex.c_str());
    ImGui::EndPopup();
    return changed;
}

}  // namespace

bool colour_edit(const char* label, glm::vec3& colour, const char* tip, bool intensity) {
    ImGui::PushID(label);
    bool changed = false;
    glm::vec3 edited = colour;
    // NoOptions: the right-click is the sRGB hex menu below, not ImGui's format options.
    if (ImGui::ColorEdit3(label, &edited.x, ImGuiColorEditFlags_Float | ImGuiColorEditFlags_HDR | ImGuiColorEditFlags_NoOptions)) {
        colour = glm::clamp(edited, glm::vec3(0.0f), glm::vec3(float(kMaxColourComponent)));
        changed = true;
    }
    // The floats are linear; the web's and three.js's hex is sRGB. The tooltip says both, and
    // the right-click menu reads and writes sRGB hex (what `phonglab export --format threejs`
    // writes for the same colour).
    const std::string hex = srgb_hex_text(colour);
    if (ImGui::IsItemHovered()) {
        ImGui::SetTooltip("%s\nlinear %.3f, %.3f, %.3f = sRGB %s%s\nright-click: sRGB hex (as three.js and the web "
                          "write colours); the picker's Hex field is linear",
                          tip, colour.x, colour.y, colour.z, hex.c_str(),
                          std::max({colour.x, colour.y, colour.z}) > 1.0f ? " (clamped: HDR above 1)" : "");
    }
    ItemLog::instance().note_last_item(label);
    changed |= srgb_hex_menu(colour, hex);
    if (intensity) {
        float level = std::max({colour.x, colour.y, colour.z});
        const float before = level;
        ImGui::SetNextItemWidth(ImGui::CalcItemWidth());
        if (fine_slider("intensity", &level, 0.0f, float(kMaxColourComponent), "x %.3f",
                        ImGuiSliderFlags_Logarithmic | ImGuiSliderFlags_AlwaysClamp)) {
            colour = before > 0.0f ? colour * (level / before) : glm::vec3(level);
            colour = glm::clamp(colour, glm::vec3(0.0f), glm::vec3(float(kMaxColourComponent)));
            changed = true;
        }
        ItemLog::instance().note_last_item(std::string(label) + "/intensity");
        if (ImGui::IsItemHovered()) {
            ImGui::SetTooltip("%s: intensity multiplier (the largest component), HDR above 1; shift+drag for fine steps",
                              tip);
        }
    }
    ImGui::PopID();
    return changed;
}

bool direction_widget(const char* id, glm::vec3& direction, float radius) {
    ImDrawList* draw = ImGui::GetWindowDrawList();
    const ImVec2 corner = ImGui::GetCursorScreenPos();
    const ImVec2 size(2 * radius, 2 * radius);
    ImGui::InvisibleButton(id, size);
    ItemLog::instance().note_last_item(id);
    const ImVec2 centre(corner.x + radius, corner.y + radius);
    bool changed = false;
    if (ImGui::IsItemActive()) {
        const ImVec2 mouse = ImGui::GetIO().MousePos;
        const glm::dvec3 d = direction_from_disc((mouse.x - centre.x) / radius,
                                                 -(mouse.y - centre.y) / radius,
                                                 ImGui::GetIO().KeyShift);
        const glm::vec3 next(d);
        if (next != direction) {
            direction = next;
            changed = true;
        }
    }
    if (ImGui::IsItemHovered()) {
        ImGui::SetTooltip("l - direction towards the light. Drag on the sphere to place the light "
                          "as seen from the default camera; hold shift for the back hemisphere.");
    }
    // A shaded disc and the light's position on it: filled in front, a ring when behind.
    draw->AddCircleFilled(centre, radius, IM_COL32(60, 60, 70, 255), 48);
    draw->AddCircle(centre, radius, IM_COL32(150, 150, 160, 255), 48);
    const glm::dvec3 d = glm::length(glm::dvec3(direction)) > 0.0
                             ? glm::normalize(glm::dvec3(direction))
                             : glm::dvec3(0.0, 0.0, 1.0);
    const ImVec2 dot(centre.x + float(d.x) * radius, centre.y - float(d.y) * radius);
    if (d.z >= 0.0) {
        draw->AddCircleFilled(dot, 5.0f, IM_COL32(255, 230, 120, 255));
    } else {
        draw->AddCircle(dot, 5.0f, IM_COL32(255, 230, 120, 255), 16, 2.0f);
    }
    return changed;
}

namespace {

// A vector of the light's within a range of light_field_table(), dragged per component.
bool light_field(const char* label, std::size_t field, glm::vec3& value, float speed, const char* format,
                 const char* tip) {
    const ParamSpec& spec = light_field_table()[field];
    glm::vec3 edited = value;
    const bool changed = ImGui::DragFloat3(label, &edited.x, speed, float(spec.min), float(spec.max), format,
                                           ImGuiSliderFlags_AlwaysClamp);
    tooltip(tip);
    ItemLog::instance().note_last_item(label);
    if (changed) value = glm::clamp(edited, glm::vec3(float(spec.min)), glm::vec3(float(spec.max)));
    return changed;
}

}  // namespace

namespace {

// A rect light's size and orientation: width and height, the direction it faces (azimuth,
// elevation) and a spin about it; the edges themselves shown below.
bool draw_rect_controls(Light& light) {
    RectFrame frame = rect_frame_of(glm::dvec3(light.edge_u), glm::dvec3(light.edge_v));
    float size[2] = {float(frame.width), float(frame.height)};
    float angles[3] = {float(frame.facing.azimuth_deg), float(frame.facing.elevation_deg), float(frame.spin_deg)};
    bool changed = ImGui::DragFloat2("width height", size, 0.01f, 1e-3f, 100.0f, "%.3f", ImGuiSliderFlags_AlwaysClamp);
    tooltip("the rectangle's sides |u| and |v|: its light grows with its area (each term is integrated over "
            "the solid angle it covers)");
    changed |= ImGui::SliderFloat("facing azimuth", &angles[0], -180.0f, 180.0f, "%.1f deg", ImGuiSliderFlags_AlwaysClamp);
    changed |= ImGui::SliderFloat("facing elevation", &angles[1], -90.0f, 90.0f, "%.1f deg", ImGuiSliderFlags_AlwaysClamp);
    tooltip("the direction u x v the rectangle faces: it lights that side only (elevation -90: straight down)");
    changed |= ImGui::SliderFloat("spin", &angles[2], -180.0f, 180.0f, "%.1f deg", ImGuiSliderFlags_AlwaysClamp);
    tooltip("the rectangle turned about the direction it faces");
    if (changed) {
        frame.width = size[0];
        frame.height = size[1];
        frame.facing = {angles[0], angles[1]};
        frame.spin_deg = angles[2];
        glm::dvec3 u, v;
        rect_edges_of(frame, u, v);
        light.edge_u = glm::vec3(u);
        light.edge_v = glm::vec3(v);
    }
    ImGui::TextDisabled("u = (%.3f, %.3f, %.3f)  v = (%.3f, %.3f, %.3f)", light.edge_u.x, light.edge_u.y,
                        light.edge_u.z, light.edge_v.x, light.edge_v.y, light.edge_v.z);
    return changed;
}

// A light just made a rectangle: 1 x 1, facing the model's centre from where it is.
void face_the_model(Light& light) {
    const glm::dvec3 towards = -glm::dvec3(light.position);
    RectFrame frame;
    if (glm::length(towards) > 1e-6) frame.facing = angles_of(towards);
    else frame.facing = {0.0, -90.0};
    glm::dvec3 u, v;
    rect_edges_of(frame, u, v);
    light.edge_u = glm::vec3(u);
    light.edge_v = glm::vec3(v);
}

}  // namespace

bool draw_light_panel(Light& light) {
    bool changed = false;
    static constexpr std::array kTypes{LightType::Directional, LightType::Point, LightType::Spot, LightType::Rect};
    const LightType before = light.type;
    changed |= combo("type", light.type, kTypes,
                     "directional: infinitely far; point: at a position, attenuated; spot: a point light in a cone; "
                     "rect: a rectangle of light, its every term integrated over it exactly");
    if (light.type == LightType::Rect && before != LightType::Rect) face_the_model(light);
    changed |= colour_param("s_d diffuse", ParamId::LightDiffuse, light.diffuse, true);
    changed |= colour_param("s_s specular", ParamId::LightSpecular, light.specular, true);
    changed |= colour_param("s_a ambient", ParamId::LightAmbient, light.ambient, true);

    if (light.type == LightType::Rect) {
        ImGui::Separator();
        changed |= light_field("position", 0, light.position, 0.02f, "%.3f", "the rectangle's centre (world space)");
        changed |= draw_rect_controls(light);
        return changed;
    }
    if (light.type != LightType::Directional) {
        ImGui::Separator();
        changed |= light_field("position", 0, light.position, 0.02f, "%.3f", "p - where the light is (world space)");
        changed |= light_field("k_c k_l k_q", 1, light.attenuation, 0.005f, "%.3f",
                               "attenuation 1 / (k_c + k_l d + k_q d^2) at distance d; k_c at least 0.001");
        light.attenuation.x = std::max(light.attenuation.x, float(kMinConstantAttenuation));
    }
    if (light.type == LightType::Spot) {
        const ParamSpec& inner = light_field_table()[2];
        const ParamSpec& outer = light_field_table()[3];
        changed |= ImGui::SliderFloat("inner", &light.inner_deg, float(inner.min), float(inner.max), "%.1f deg",
                                      ImGuiSliderFlags_AlwaysClamp);
        tooltip("full intensity inside this half-angle of the axis");
        changed |= ImGui::SliderFloat("outer", &light.outer_deg, float(outer.min), float(outer.max), "%.1f deg",
                                      ImGuiSliderFlags_AlwaysClamp);
        tooltip("no light outside this half-angle; a smooth step between the two");
        if (light.inner_deg > light.outer_deg) light.inner_deg = light.outer_deg;
    }
    if (light.type == LightType::Point) return changed;

    ImGui::Separator();
    ImGui::TextUnformatted(light.type == LightType::Spot ? "the spot's axis, towards the light"
                                                         : "l, direction towards the light");
    ImGui::SameLine();
    ImGui::TextDisabled("(?)");
    tooltip("A directional light is infinitely far; its direction points from the surface towards the light. "
            "A spot's axis points from what it lights back towards the spot. Azimuth 0, elevation 0 is "
            "straight towards the default camera (+z); azimuth turns towards +x, elevation towards +y.");
    Angles angles = angles_of(glm::dvec3(light.direction));
    float az = float(angles.azimuth_deg), el = float(angles.elevation_deg);
    bool angle_changed = ImGui::SliderFloat("azimuth", &az, -180.0f, 180.0f, "%.1f deg",
                                            ImGuiSliderFlags_AlwaysClamp);
    tooltip("l - azimuth of the direction towards the light (degrees)");
    ItemLog::instance().note_last_item("azimuth");
    angle_changed |= ImGui::SliderFloat("elevation", &el, -90.0f, 90.0f, "%.1f deg",
                                        ImGuiSliderFlags_AlwaysClamp);
    tooltip("l - elevation of the direction towards the light (degrees)");
    if (angle_changed) {
        light.direction = glm::vec3(direction_of({az, el}));
        changed = true;
    }
    changed |= direction_widget("##light_direction", light.direction, 48.0f);
    ImGui::SameLine();
    ImGui::Text("l = (%.3f, %.3f, %.3f)", light.direction.x, light.direction.y, light.direction.z);
    return changed;
}

bool draw_lights_panel(std::vector<Light>& lights, int& selected) {
    bool changed = false;
    const int count = int(lights.size());
    selected = count == 0 ? -1 : std::clamp(selected, 0, count - 1);
    const bool full = count >= kMaxLights;
    ImGui::BeginDisabled(full);
    if (ImGui::Button("add")) {
        // The first a directional light (the default's), then point lights, each apart from
        // the others, aimed at the model, without ambient (core/scene/light_placement.hpp).
        lights.push_back(new_light(lights, count == 0 ? LightType::Directional : LightType::Point));
        selected = count;
        changed = true;
    }
    ItemLog::instance().note_last_item("add light");
    ImGui::SameLine();
    if (ImGui::Button("duplicate") && selected >= 0) {
        lights.insert(lights.begin() + selected + 1, lights[std::size_t(selected)]);
        ++selected;
        changed = true;
    }
    ItemLog::instance().note_last_item("duplicate light");
    ImGui::EndDisabled();
    ImGui::SameLine();
    ImGui::BeginDisabled(selected < 0);
    if (ImGui::Button("delete") && selected >= 0) {
        lights.erase(lights.begin() + selected);
        selected = std::min(selected, int(lights.size()) - 1);
        changed = true;
    }
    ItemLog::instance().note_last_item("delete light");
    ImGui::SameLine();
    if (ImGui::ArrowButton("##up", ImGuiDir_Up) && selected > 0) {
        std::swap(lights[std::size_t(selected)], lights[std::size_t(selected - 1)]);
        --selected;
        changed = true;
    }
    tooltip("move the light up the list");
    ItemLog::instance().note_last_item("light up");
    ImGui::SameLine();
    if (ImGui::ArrowButton("##down", ImGuiDir_Down) && selected >= 0 && selected + 1 < int(lights.size())) {
        std::swap(lights[std::size_t(selected)], lights[std::size_t(selected + 1)]);
        ++selected;
        changed = true;
    }
    tooltip("move the light down the list");
    ItemLog::instance().note_last_item("light down");
    ImGui::EndDisabled();
    ImGui::SameLine();
    ImGui::TextDisabled("%d of %d", int(lights.size()), kMaxLights);
    // The list below the buttons, so that a row it gains never moves them under the pointer:
    // one selectable row per light.
    const int listed = int(lights.size());
    for (int i = 0; i < listed; ++i) {
        const std::string row = std::to_string(i + 1) + " " + std::string(to_string(lights[std::size_t(i)].type)) +
                                "##light" + std::to_string(i);
        if (ImGui::Selectable(row.c_str(), i == selected, 0, ImVec2(100, 0))) selected = i;
        ItemLog::instance().note_last_item("light " + std::to_string(i + 1));
        if ((i + 1) % 3 != 0 && i + 1 < listed) ImGui::SameLine();
    }
    if (listed == 0) ImGui::TextDisabled("no lights: only the emissive term shows");
    if (selected >= 0) {
        ImGui::Separator();
        ImGui::PushID(selected);
        changed |= draw_light_panel(lights[std::size_t(selected)]);
        ImGui::PopID();
    }
    return changed;
}

bool draw_material_panel(Material& material, TermSwitches& terms, bool texture_editable) {
    bool changed = false;
    changed |= colour_param("m_d diffuse", ParamId::MaterialDiffuse, material.diffuse, true);
    changed |= colour_param("m_s specular", ParamId::MaterialSpecular, material.specular, true);
    changed |= colour_param("m_a ambient", ParamId::MaterialAmbient, material.ambient, true);
    changed |= colour_param("m_e emissive", ParamId::MaterialEmissive, material.emissive, true);

    double shininess = material.shininess;
    if (slider_param("sh shininess", ParamId::Shininess, shininess, "%.3f")) {
        material.shininess = static_cast<float>(shininess);
        changed = true;
    }
    float exact = material.shininess;
    const ParamSpec& spec = param_spec(ParamId::Shininess);
    if (ImGui::InputFloat("sh exact", &exact, 0.0f, 0.0f, "%.6g",
                          ImGuiInputTextFlags_EnterReturnsTrue)) {
        material.shininess = std::clamp(exact, float(spec.min), float(spec.max));
        changed = true;
    }
    ItemLog::instance().note_last_item("sh exact");
    tooltip("sh - shininess, typed exactly, 0 to 100000 (Enter applies); the slider above drags 1 to 2048");

    ImGui::Separator();
    ImGui::TextUnformatted("Terms drawn");
    changed |= ImGui::Checkbox("diffuse", &terms.diffuse);
    ItemLog::instance().note_last_item("term diffuse");
    tooltip("max(n.l,0) s_d*m_d");
    ImGui::SameLine();
    changed |= ImGui::Checkbox("specular", &terms.specular);
    ItemLog::instance().note_last_item("term specular");
    tooltip("max(r.v,0)^sh s_s*m_s, zero where n.l <= 0");
    ImGui::SameLine();
    changed |= ImGui::Checkbox("ambient", &terms.ambient);
    ItemLog::instance().note_last_item("term ambient");
    tooltip("s_a*m_a");
    ImGui::SameLine();
    changed |= ImGui::Checkbox("emissive", &terms.emissive);
    ItemLog::instance().note_last_item("term emissive");
    tooltip("m_e");

    ImGui::Separator();
    if (texture_editable) {
        changed |= texture_controls(material);
    } else if (!material.diffuse_texture.empty()) {
        ImGui::TextWrapped("texture (the MTL's map_Kd): %s", material.diffuse_texture.c_str());
    }
    return changed;
}

bool texture_controls(Material& material) {
    bool changed = false;
    // The field holds the text being typed (per widget); the material changes on Enter, so a
    // half-typed path is never loaded. `shown` is the material's value the field last showed.
    struct Field {
        std::string text, shown;
    };
    static std::map<ImGuiID, Field> fields;
    auto& [field, shown] = fields[ImGui::GetID("texture")];
    if (shown != material.diffuse_texture) field = shown = material.diffuse_texture;
    if (ImGui::InputTextWithHint("texture", "image file (Enter)", &field, ImGuiInputTextFlags_EnterReturnsTrue)) {
        material.diffuse_texture = shown = field;
        changed = true;
    }
    ItemLog::instance().note_last_item("texture");
    tooltip("a PNG, JPEG, BMP or TGA whose colour multiplies m_d at the shape's texture coordinates; relative to the "
            "preset's folder. Enter applies; a file that does not load leaves the plain colour and says why.");
    if (!material.diffuse_texture.empty()) {
        changed |= ImGui::Checkbox("on m_a too", &material.texture_ambient);
        ItemLog::instance().note_last_item("texture ambient");
        tooltip("the texture multiplies m_a as well");
        ImGui::SameLine();
        if (ImGui::Button("no texture")) {
            material.diffuse_texture.clear();
            material.texture_ambient = false;
            field = shown = "";
            changed = true;
        }
        ItemLog::instance().note_last_item("no texture");
    }
    return changed;
}

namespace {

// The accuracy budget, or by hand: tessellation, exact sphere and teapot, shading frequency; then MSAA,
// the float target and the specular model.
bool draw_quality_controls(Scene& scene) {
    bool changed = false;
    // An accuracy budget chooses the frequency, the tessellation and the exact sphere or teapot per picture
    // (core/scene/quality_budget.hpp); without one they are set here by hand.
    // Three ways: by hand; within N levels of the truth; exact, which is the smallest budget
    // (kMinErrorBudget: no predicted error at all, so the exact sphere, the exact teapot, or per
    // fragment on flat shapes and on an OBJ's own triangles, else the most accurate there is).
    const double& max_error = scene.quality.max_error;
    const int way = max_error <= 0.0 ? 0 : max_error <= kMinErrorBudget ? 2 : 1;
    static constexpr const char* kWays[] = {"manual", "within", "exact"};
    ImGui::TextUnformatted("quality");
    for (int i = 0; i < 3; ++i) {
        ImGui::SameLine();
        if (ImGui::RadioButton(kWays[i], way == i) && way != i) {
            scene.quality.max_error = i == 0 ? 0.0 : i == 1 ? 1.0 : kMinErrorBudget;
            changed = true;
        }
        ItemLog::instance().note_last_item(std::string("quality ") + kWays[i]);
    }
    tooltip("manual: the shading, tessellation and exact sphere or teapot below; within N levels: the most an "
            "interior pixel may differ from the ground truth, in 8-bit levels, and the cheapest shading frequency, "
            "tessellation and exact sphere or teapot that the error model says meet it are chosen for each picture "
            "(Stats says which and why); exact: no predicted error (the exact sphere or teapot; else the most "
            "accurate there is)");
    const bool budget = scene.quality.max_error > 0.0;
    if (way == 1) {
        // Above the exact budget: the slider never turns "within" into "exact" or "manual".
        float levels = float(scene.quality.max_error);
        if (fine_slider("max error", &levels, float(kMinErrorBudget) + 0.05f, float(kMaxErrorBudget),
                        "within %.2f levels", ImGuiSliderFlags_Logarithmic | ImGuiSliderFlags_AlwaysClamp)) {
            scene.quality.max_error = levels;
            changed = true;
        }
        tooltip(tooltip_of(ParamId::MaxError) + " (shift+drag for fine steps)");
        ItemLog::instance().note_last_item("max error");
    }
    ImGui::BeginDisabled(budget);
    int level = scene.tessellation;
    ImGui::BeginDisabled(scene.quality.auto_tessellation);
    if (ImGui::SliderInt("tessellation", &level, kMinTessellation, kMaxTessellation, "%d",
                         ImGuiSliderFlags_AlwaysClamp)) {
        scene.tessellation = level;
        changed = true;
    }
    ImGui::EndDisabled();
    tooltip("subdivision level of the shape (sphere: 20*4^level triangles)");
    changed |= ImGui::Checkbox("auto tessellation", &scene.quality.auto_tessellation);
    tooltip("choose the level from the preview's size: the coarsest with at most 64 pixels per visible triangle");
    ImGui::SameLine();
    changed |= ImGui::Checkbox("exact sphere", &scene.quality.exact_sphere);
    tooltip("ray-cast the analytic sphere per pixel: no tessellation error (spheres only)");
    changed |= ImGui::Checkbox("exact teapot", &scene.quality.exact_teapot);
    tooltip("move each pixel onto the teapot's Bezier patches and shade it with their normal: only the outline "
            "keeps the tessellation's error (the teapot only)");
    ImGui::SameLine();
    changed |= ImGui::Checkbox("exact torus", &scene.quality.exact_torus);
    tooltip("move each pixel onto the analytic torus and shade it with its normal: only the outline keeps "
            "the tessellation's error (the torus only)");
    changed |= combo("shading", scene.quality.frequency,
                     std::array{ShadingFrequency::Flat, ShadingFrequency::Vertex, ShadingFrequency::Fragment},
                     "shading frequency: flat (one normal per triangle), vertex (Gouraud: colour "
                     "interpolated) or fragment (Phong shading: normal interpolated)");
    ImGui::EndDisabled();
    // The silhouette budget chooses MSAA (choose_samples); without one it is set here.
    bool edge_budget = scene.quality.max_edge_error > 0.0;
    if (ImGui::Checkbox("edges within", &edge_budget)) {
        scene.quality.max_edge_error = edge_budget ? 4.0 : 0.0;
        changed = true;
    }
    ItemLog::instance().note_last_item("edges within");
    tooltip("choose MSAA for the edges: the fewest samples whose outline the model says is within the budget "
            "on average (Stats says which and why)");
    if (edge_budget) {
        ImGui::SameLine();
        float levels = float(scene.quality.max_edge_error);
        if (fine_slider("max edge error", &levels, float(kMinEdgeBudget), float(kMaxEdgeBudget), "%.1f levels",
                        ImGuiSliderFlags_Logarithmic | ImGuiSliderFlags_AlwaysClamp)) {
            scene.quality.max_edge_error = levels;
            changed = true;
        }
        tooltip(tooltip_of(ParamId::MaxEdgeError) + " (shift+drag for fine steps)");
        ItemLog::instance().note_last_item("max edge error");
    }
    ImGui::BeginDisabled(edge_budget);
    static constexpr int kSamples[] = {1, 4, 8};
    // With the budget, the samples it chooses (greyed); without, the scene's.
    const int samples = edge_budget ? choose_samples(scene, 8).samples : scene.quality.msaa;
    int msaa_index = samples >= 8 ? 2 : samples >= 4 ? 1 : 0;
    if (ImGui::Combo("MSAA", &msaa_index, "off\0" "4x\0" "8x\0") && !edge_budget) {
        scene.quality.msaa = kSamples[msaa_index];
        changed = true;
    }
    ImGui::EndDisabled();
    tooltip("multisampling for silhouettes: samples per pixel, shading still once per pixel");
    changed |= ImGui::Checkbox("RGBA16F target", &scene.quality.float_target);
    tooltip("draw linear HDR values into RGBA16F and tone map them in a second pass");
    changed |= combo("specular model", scene.quality.specular, std::array{SpecularModel::Phong, SpecularModel::Blinn},
                     "phong: max(r.v,0)^sh; blinn: max(n.h,0)^(4 sh), h = normalize(l+v)");
    const bool rects = std::any_of(scene.lights.begin(), scene.lights.end(),
                                   [](const Light& l) { return l.type == LightType::Rect; });
    if (rects) {
        changed |= combo("rect lights", scene.quality.rect_mode,
                         std::array{RectMode::Exact, RectMode::Point, RectMode::Grid},
                         "exact: every term integrated over the rectangle in closed form; point: the highlight "
                         "of its point nearest the reflected view, energy-normalised; grid: N x N point lights "
                         "(phonglab bench --rect shows what each costs and how far each is)");
        if (scene.quality.rect_mode == RectMode::Grid) {
            changed |= ImGui::SliderInt("rect grid N", &scene.quality.rect_grid, 1, kMaxRectGrid, "%d",
                                        ImGuiSliderFlags_AlwaysClamp);
        }
    }
    return changed;
}

// The model transform and the camera, each in a tree node.
bool draw_transform_and_camera(Scene& scene) {
    bool changed = false;
    if (ImGui::TreeNode("Model transform")) {
        glm::vec3 scale(scene.transform.scale), rotation(scene.transform.rotation_deg);
        const ParamSpec& s = param_spec(ParamId::ModelScale);
        if (ImGui::DragFloat3("scale", &scale.x, 0.01f, float(s.min), float(s.max), "%.4g",
                              ImGuiSliderFlags_AlwaysClamp)) {
            scene.transform.scale = glm::clamp(glm::dvec3(scale), s.min, s.max);
            changed = true;
        }
        tooltip("non-uniform scale; normals go through transpose(inverse(mat3(model)))");
        if (ImGui::DragFloat3("rotation", &rotation.x, 0.5f, -360.0f, 360.0f, "%.1f deg",
                              ImGuiSliderFlags_AlwaysClamp)) {
            scene.transform.rotation_deg = glm::dvec3(rotation);
            changed = true;
        }
        tooltip("Euler angles in degrees, applied about x, then y, then z");
        ImGui::TreePop();
    }
    if (ImGui::TreeNode("Camera")) {
        changed |= slider_param("distance", ParamId::CameraDistance, scene.camera.distance, "%.2f");
        changed |= slider_param("azimuth##camera", ParamId::CameraAzimuth, scene.camera.azimuth_deg, "%.1f deg");
        changed |= slider_param("elevation##camera", ParamId::CameraElevation, scene.camera.elevation_deg, "%.1f deg");
        changed |= slider_param("field of view", ParamId::CameraFovY, scene.camera.fov_y_deg, "%.1f deg");
        if (ImGui::Button("reset camera")) {
            scene.camera = Camera{};
            changed = true;
        }
        ImGui::TreePop();
    }
    return changed;
}

}  // namespace

bool draw_view_panel(Scene& scene) {
    bool changed = false;
    changed |= combo("shape", scene.shape,
                     std::array{Shape::Sphere, Shape::Cube, Shape::Plane, Shape::Torus, Shape::Teapot},
                     "preview shape");
    changed |= draw_quality_controls(scene);
    changed |= colour_edit("background", scene.background, "background colour (linear)", false);
    changed |= combo("tone map", scene.output.tone_map, std::array{ToneMap::Clamp, ToneMap::Reinhard},
                     "what happens above 1: clamp, or Reinhard c/(1+c)");
    changed |= combo("encoding", scene.output.encoding, std::array{Encoding::Linear, Encoding::Srgb},
                     "pixel encoding: linear (as fixed-function GL) or sRGB");

    changed |= draw_transform_and_camera(scene);
    return changed;
}

void draw_stats_panel(const FrameStats& stats) {
    const auto plot = [](const char* label, const std::deque<float>& series) {
        if (series.empty()) {
            ImGui::Text("%s: -", label);
            return;
        }
        std::vector<float> values(series.begin(), series.end());
        std::vector<float> sorted = values;
        std::nth_element(sorted.begin(), sorted.begin() + long(sorted.size() / 2), sorted.end());
        // The numbers on a line of their own, the plot the panel's width below: at any width
        // neither is cut.
        ImGui::Text("%s: last %.2f, median %.2f", label, values.back(), sorted[sorted.size() / 2]);
        ImGui::PushID(label);
        ImGui::PlotLines("##plot", values.data(), int(values.size()), 0, nullptr, 0.0f, FLT_MAX, ImVec2(-1, 32));
        ImGui::PopID();
    };
    plot("CPU ms", stats.cpu_ms);
    tooltip("CPU time of the preview render call (submission), per drawn frame");
    plot("GPU ms", stats.gpu_ms);
    tooltip("GPU time of the preview draw (GL_TIME_ELAPSED query)");
    ImGui::Text("triangles: %zu", stats.triangles);
    ImGui::Text("preview: %d x %d", stats.preview_width, stats.preview_height);
    ImGui::TextWrapped("shading: %s", stats.shading_mode.c_str());
    ImGui::TextWrapped("GL: %s | %s", stats.gl_renderer.c_str(), stats.gl_version.c_str());
}

}  // namespace phonglab::ui

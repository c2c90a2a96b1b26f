#include "ui/editor.hpp"

#include "ui/item_log.hpp"

#include <imgui.h>
#include <imgui_internal.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cctype>
#include <utility>

namespace phonglab::ui {
namespace {

// The layout places every panel each frame (ui/layout.hpp): they neither move nor resize by
// themselves (there is no imgui.ini).
constexpr ImGuiWindowFlags kPanelFlags = ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoMove |
                                         ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoSavedSettings;
constexpr ImGuiWindowFlags kDialogFlags = ImGuiWindowFlags_AlwaysAutoResize;

// `scene` in place of `target`, but for the OBJ's materials: they come with the model shown, not
// with a preset.
void assign_keeping_mesh_materials(Scene& target, const Scene& scene) {
    std::vector<NamedMaterial> mesh = std::move(target.mesh_materials);
    target = scene;
    target.mesh_materials = std::move(mesh);
}

void place(const Rect& r) {
    ImGui::SetNextWindowPos(ImVec2(r.x0, r.y0), ImGuiCond_Always);
    ImGui::SetNextWindowSize(ImVec2(r.width(), r.height()), ImGuiCond_Always);
}

// Begin for a panel the layout placed; notes its rectangle for --widget-rects.
bool begin_panel(const PanelLayout& layout, Panel panel, ImGuiWindowFlags extra = 0) {
    place(layout[panel]);
    const bool open = ImGui::Begin(panel_name(panel), nullptr, kPanelFlags | extra);
    ItemLog::instance().note_window();
    // Widgets leave their labels room for "specular model" and "tessellation" (Dear ImGui's
    // default, 65% of the panel, cut them at a narrow panel's edge), but take at least half.
    const float width = ImGui::GetWindowWidth();
    ImGui::GetCurrentWindow()->DC.ItemWidth = std::max(width * 0.5f, width - 9.5f * ImGui::GetFontSize());
    return open;
}

}  // namespace

Editor::Editor(const Scene& scene, std::optional<std::filesystem::path> file,
               std::filesystem::path user_preset_dir)
    : scene_(scene), saved_scene_(scene), file_(std::move(file)),
      user_preset_dir_(std::move(user_preset_dir)), history_(scene) {
    screenshot_.path = "phonglab-screenshot.png";
}

bool Editor::dirty() const { return preset_dirty() || materials_dirty(); }

bool Editor::preset_dirty() const {
    if (!saved_scene_known_) return true;
    Scene current = scene_;
    current.mesh_materials = saved_scene_.mesh_materials;
    return same_as_saved_ ? !same_as_saved_(current, saved_scene_) : !History::same_edit(current, saved_scene_);
}

bool Editor::materials_dirty() const { return scene_.mesh_materials != saved_scene_.mesh_materials; }

void Editor::obj_shown(std::optional<std::filesystem::path> path, std::vector<NamedMaterial> materials,
                       std::vector<std::uint32_t> triangles, std::uint32_t current_triangles) {
    obj_shown_ = std::move(path);
    saved_scene_.mesh_materials = materials;
    history_.set_mesh_materials(materials);
    scene_.mesh_materials = std::move(materials);
    mesh_material_triangles_ = std::move(triangles);
    mesh_material_triangles_.resize(scene_.mesh_materials.size());
    current_triangles_ = current_triangles;
    selected_material_ = -1;
}

Material& Editor::edited_material() {
    if (selected_material_ >= int(scene_.mesh_materials.size())) selected_material_ = -1;
    return selected_material_ < 0 ? scene_.material : scene_.mesh_materials[std::size_t(selected_material_)].material;
}

bool Editor::select_material(const std::string& name) {
    if (name.empty()) {
        selected_material_ = -1;
        return true;
    }
    for (std::size_t i = 0; i < scene_.mesh_materials.size(); ++i) {
        if (scene_.mesh_materials[i].name == name) {
            selected_material_ = int(i);
            scroll_to_selected_ = true;
            return true;
        }
    }
    return false;
}

void Editor::picked(const std::optional<std::string>& group) {
    if (!group) return info("nothing under the cursor: the material edited is as it was");
    if (select_material(*group)) return info("editing material \"" + *group + "\"");
    selected_material_ = -1;
    info(group->empty() ? "editing the current material (faces before any usemtl)"
                        : "\"" + *group + "\" has no material in the MTL: editing the current material");
}

std::string Editor::document_name() const {
    const std::string name = file_ ? file_->filename().string() : origin_ ? origin_->filename().string() : "untitled";
    return name + (dirty() ? "*" : "");
}

std::string Editor::title() const {
    std::string name = "untitled";
    if (file_) name = file_->filename().string();
    else if (origin_) name = origin_->filename().string() + " (read-only: Save asks where)";
    return name + (dirty() ? "*" : "") + (changed_on_disk_ ? " (changed on disk)" : "") + " - phonglab";
}

std::string Editor::save_path_suggestion() const {
    if (file_) return file_->string();
    return (user_preset_dir_ / (origin_ ? origin_->stem().string() + ".json" : std::string("untitled.json"))).string();
}

void Editor::loaded(const Scene& scene, const std::filesystem::path& path, bool save_in_place) {
    gizmo_drag_.light = -1;  // the lights a drag held are gone
    assign_keeping_mesh_materials(scene_, scene);
    assign_keeping_mesh_materials(saved_scene_, scene);
    if (save_in_place) {
        file_ = path;
        origin_.reset();
    } else {
        file_.reset();
        origin_ = path;
    }
    saved_scene_known_ = true;
    changed_on_disk_ = false;
    if (history_.commit(scene_)) ++edits_;
    info("opened " + path.string());
}

void Editor::material_applied(const Material& material, const std::vector<Light>* lights, const std::string& name,
                              bool with_texture) {
    if (history_.commit(scene_)) ++edits_;  // the edit in progress is a step of its own
    if (lights) gizmo_drag_.light = -1;
    Material& target = edited_material();
    target.ambient = material.ambient;
    target.diffuse = material.diffuse;
    target.specular = material.specular;
    target.emissive = material.emissive;
    target.shininess = material.shininess;
    if (with_texture) {
        target.diffuse_texture = material.diffuse_texture;
        target.texture_ambient = material.texture_ambient;
    }
    if (lights) scene_.lights = *lights;
    if (history_.commit(scene_)) ++edits_;
    info("applied " + name + (lights ? "'s material and lights" : "'s material (shift-click: with its lights)"));
}

void Editor::offer_recovery(RecoveryOffer offer, bool show) {
    recovery_offer_ = std::move(offer);
    ask_recovery_ = show;
}

bool Editor::answer_recovery(RecoveryChoice choice) {
    if (!recovery_offer_) return false;
    recovery_offer_.reset();
    ask_recovery_ = false;
    commands_.recovery = choice;
    return true;
}

void Editor::recovered(const Scene& scene, std::optional<std::filesystem::path> file,
                       std::optional<std::filesystem::path> origin, const std::optional<Scene>& on_disk) {
    if (history_.commit(scene_)) ++edits_;  // an edit in progress stays its own step
    gizmo_drag_.light = -1;
    assign_keeping_mesh_materials(scene_, scene);  // camera included: the exact scene that was being edited
    saved_scene_known_ = on_disk.has_value();
    if (on_disk) assign_keeping_mesh_materials(saved_scene_, *on_disk);
    file_ = std::move(file);
    origin_ = file_ ? std::nullopt : std::move(origin);
    changed_on_disk_ = false;
    if (history_.commit(scene_)) ++edits_;
    info("restored the unsaved changes" + (file_ ? " to " + file_->filename().string() : std::string()));
}

void Editor::file_changed_on_disk() {
    if (!file_) return;
    ask_reload_ = true;
}

void Editor::save_clicked(bool then_continue) {
    save_then_continue_ = then_continue;
    // The OBJ's materials go back into their MTL files; the preset is saved too when it changed
    // (or when there is nothing else to save).
    if (materials_dirty()) {
        commands_.save_materials = true;
        if (!preset_dirty()) return;
    }
    if (file_ && !changed_on_disk_) {
        commands_.save = *file_;
    } else {
        path_input_ = save_path_suggestion();
        ask_save_as_ = true;
    }
}

void Editor::saved(const std::filesystem::path& path) {
    assign_keeping_mesh_materials(saved_scene_, scene_);
    saved_scene_known_ = true;
    changed_on_disk_ = false;
    file_ = path;
    origin_.reset();
    info("saved " + path.string());
    // Save, then go on (Quit, Open, New): once everything is saved.
    if (save_then_continue_ && !dirty()) {
        save_then_continue_ = false;
        run_pending();
    }
}

void Editor::materials_saved(const std::string& message) {
    saved_scene_.mesh_materials = scene_.mesh_materials;
    info(message);
    if (save_then_continue_ && !dirty()) {
        save_then_continue_ = false;
        run_pending();
    }
}

void Editor::failed(const std::string& message) {
    status_ = message;
    status_is_error_ = true;
    save_then_continue_ = false;
    pending_ = Pending::None;
}

void Editor::info(const std::string& message) {
    status_ = message;
    status_is_error_ = false;
}

void Editor::ask_or_run(Pending action) {
    pending_ = action;
    if (dirty()) {
        ask_discard_ = true;
    } else {
        run_pending();
    }
}

void Editor::run_pending() {
    const Pending action = std::exchange(pending_, Pending::None);
    switch (action) {
        case Pending::None: break;
        case Pending::New: {
            gizmo_drag_.light = -1;
            const Camera camera = scene_.camera;
            assign_keeping_mesh_materials(scene_, Scene{});
            scene_.camera = camera;
            assign_keeping_mesh_materials(saved_scene_, scene_);
            saved_scene_known_ = true;
            changed_on_disk_ = false;
            file_.reset();
            origin_.reset();
            if (history_.commit(scene_)) ++edits_;
            commands_.started_new = true;
            info("new preset");
            break;
        }
        case Pending::Open: commands_.open = pending_path_; break;
        case Pending::Quit: commands_.quit = true; break;
    }
}

void Editor::request_quit() { ask_or_run(Pending::Quit); }
void Editor::new_preset() { ask_or_run(Pending::New); }
void Editor::take_numbered_screenshot() {
    commands_.screenshot = screenshot_;
    commands_.screenshot->numbered = true;
}

void Editor::open(const std::filesystem::path& path) {
    pending_path_ = path;
    ask_or_run(Pending::Open);
}

// Undo and redo end a handle's drag in progress: it would write the light it started from
// over the state they bring back.
void Editor::undo() {
    gizmo_drag_.light = -1;
    if (history_.commit(scene_)) ++edits_;
    if (history_.undo(scene_)) ++edits_;
}

void Editor::redo() {
    gizmo_drag_.light = -1;
    if (history_.commit(scene_)) ++edits_;
    if (history_.redo(scene_)) ++edits_;
}

bool Editor::wants_frame() const {
    const Commands& c = commands_;
    return c.quit || c.open || c.apply_material || c.save || c.save_materials || c.materials_to_folder || c.pick || c.screenshot || c.load_obj || c.clear_obj || c.pin_a || c.load_a ||
           c.clear_a || c.started_new || c.measure_accuracy || c.recovery || c.reload || !key_presses_.empty();
}

void Editor::key_pressed(int key, bool ctrl, bool shift) { key_presses_.push_back({key, ctrl, shift}); }

bool Editor::pressed(int key, bool ctrl, bool shift) const {
    return std::any_of(key_presses_.begin(), key_presses_.end(), [&](const KeyPress& p) {
        return p.key == key && p.ctrl == ctrl && p.shift == shift;
    });
}

void Editor::handle_shortcuts() {
    // Shortcuts are for the editor, not for a text field being typed into or an open dialog.
    // WantTextInput is a frame late (still set in the frame after Enter closed the field), so the
    // field must also still be active.
    const bool typing = ImGui::GetIO().WantTextInput && ImGui::IsAnyItemActive();
    if (typing || ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId)) return;
    if (pressed(keys::kF12)) take_numbered_screenshot();
    if (pressed('P')) commands_.pin_a = scene_;
    if (pressed('F') && a_source_ != ASource::None) {
        compare_mode_ = compare_mode_ == CompareMode::Flip ? CompareMode::Off : CompareMode::Flip;
    }
    if (pressed('Z', true, false)) undo();
    if (pressed('Z', true, true) || pressed('Y', true, false)) redo();
    if (pressed('N', true)) new_preset();
    if (pressed('O', true)) {
        path_input_ = user_preset_dir_.string() + "/";
        ask_open_ = true;
    }
    if (pressed('S', true, true)) {
        path_input_ = save_path_suggestion();
        ask_save_as_ = true;
    } else if (pressed('S', true, false)) {
        save_clicked(false);
    }
    if (pressed('E', true)) ask_export();
    if (pressed(keys::kF1)) show_shortcuts_ = !show_shortcuts_;
    if (pressed('Q', true)) request_quit();
}

void Editor::draw_obj_controls() {
    ImGui::TextUnformatted("Mesh from an OBJ file");
    ImGui::SetNextItemWidth(-80);
    const bool enter = ImGui::InputText("##obj_path", &obj_input_, ImGuiInputTextFlags_EnterReturnsTrue);
    if (ImGui::IsItemHovered()) {
        ImGui::SetTooltip("A Wavefront OBJ file, drawn centred and scaled into the unit sphere instead of "
                          "the shape. A view choice: presets do not record it.");
    }
    ImGui::SameLine();
    if ((ImGui::Button("Load OBJ") || enter) && !obj_input_.empty()) commands_.load_obj = std::filesystem::path(obj_input_);
    if (obj_shown_) {
        ImGui::TextDisabled("showing %s", obj_shown_->filename().string().c_str());
        ImGui::SameLine();
        if (ImGui::SmallButton("back to the shape")) commands_.clear_obj = true;
    }
}

// The OBJ's materials, to choose the one the Material panel edits: a row each (swatch, name,
// triangles), the current material first; and a button to write them all as presets.
void Editor::draw_materials_list() {
    if (scene_.mesh_materials.empty()) return;
    ImGui::TextUnformatted("The model's materials");
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("click a row, or the model in the preview, to edit that material");
    const float row = ImGui::GetFrameHeightWithSpacing();
    const float rows = float(std::min<std::size_t>(scene_.mesh_materials.size() + 1, 6));
    const float padding = 2.0f * ImGui::GetStyle().WindowPadding.y;
    if (ImGui::BeginChild("##materials", ImVec2(0, rows * row + padding), true)) {
        const auto entry = [&](int index, const std::string& name, const Material& m, std::uint32_t triangles) {
            ImGui::PushID(index);
            ImGui::ColorButton("##swatch", ImVec4(m.diffuse.x, m.diffuse.y, m.diffuse.z, 1.0f),
                               ImGuiColorEditFlags_NoTooltip | ImGuiColorEditFlags_HDR);
            ImGui::SameLine();
            const std::string label = name + "  (" + std::to_string(triangles) + " triangles)";
            if (ImGui::Selectable(label.c_str(), selected_material_ == index)) selected_material_ = index;
            ItemLog::instance().note_last_item("material " + name);
            if (scroll_to_selected_ && selected_material_ == index) {  // chosen by a click on the model
                ImGui::SetScrollHereY(0.5f);
                scroll_to_selected_ = false;
            }
            ImGui::PopID();
        };
        entry(-1, "current material", scene_.material, current_triangles_);
        for (std::size_t i = 0; i < scene_.mesh_materials.size(); ++i) {
            entry(int(i), scene_.mesh_materials[i].name, scene_.mesh_materials[i].material, mesh_material_triangles_[i]);
        }
    }
    ImGui::EndChild();
    ImGui::SetNextItemWidth(-150);
    ImGui::InputTextWithHint("##materials_folder", "folder for presets", &materials_folder_input_);
    ImGui::SameLine();
    if (ImGui::Button("Save as presets") && !materials_folder_input_.empty()) {
        commands_.materials_to_folder = std::filesystem::path(materials_folder_input_);
    }
    if (ImGui::IsItemHovered()) {
        ImGui::SetTooltip("each of the model's materials as a preset NAME.json in that folder (made if "
                          "missing; an existing file is never replaced)");
    }
    ImGui::Separator();
}

namespace {

// SameLine when an item `width` wide still fits on this line of the window, else a new line:
// the compare bar flows onto as many lines as the preview's width needs.
void flow(float width) {
    const float right = ImGui::GetItemRectMax().x + ImGui::GetStyle().ItemSpacing.x + width;
    if (right <= ImGui::GetWindowPos().x + ImGui::GetWindowWidth() - 4.0f) ImGui::SameLine();
}
float text_width(const char* text) { return ImGui::CalcTextSize(text).x; }
// A radio button's or checkbox's width with its label.
float toggle_width(const char* label) {
    return ImGui::GetFrameHeight() + ImGui::GetStyle().ItemInnerSpacing.x + text_width(label);
}

}  // namespace

void Editor::draw_compare_bar() {
    if (ImGui::SmallButton("Pin as A")) commands_.pin_a = scene_;
    ItemLog::instance().note_last_item("pin a");
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("A := the current state; keep tweaking B (P)");
    flow(150);
    ImGui::SetNextItemWidth(150);
    const bool enter = ImGui::InputTextWithHint("##a_png", "A from a PNG...", &a_path_input_,
                                                ImGuiInputTextFlags_EnterReturnsTrue);
    if (enter && !a_path_input_.empty()) commands_.load_a = std::filesystem::path(a_path_input_);
    if (a_source_ == ASource::None) return;
    flow(text_width("Clear A") + 2 * ImGui::GetStyle().FramePadding.x);
    if (ImGui::SmallButton("Clear A")) commands_.clear_a = true;
    static constexpr std::pair<CompareMode, const char*> kModes[] = {
        {CompareMode::SideBySide, "side by side"}, {CompareMode::Split, "split"},
        {CompareMode::Flip, "A (flip)"}, {CompareMode::Off, "B"}, {CompareMode::Diff, "diff"}};
    const std::string a_text = "A: " + a_label_;
    flow(text_width(a_text.c_str()));
    ImGui::TextDisabled("%s", a_text.c_str());
    bool first = true;
    for (const auto& [mode, label] : kModes) {
        if (!first) flow(toggle_width(label));
        first = false;
        if (ImGui::RadioButton(label, compare_mode_ == mode)) compare_mode_ = mode;
        ItemLog::instance().note_last_item(std::string("compare ") + label);
    }
    if (a_source_ == ASource::Pinned) {
        flow(toggle_width("A's own shape"));
        ImGui::Checkbox("A's own shape", &a_own_shape_);
        ItemLog::instance().note_last_item("a own shape");
        if (ImGui::IsItemHovered()) {
            ImGui::SetTooltip("off: A is drawn on B's shape and model transform, so only the material, lights and "
                              "quality differ; on: A keeps the shape it was pinned with");
        }
    }
    if (compare_mode_ != CompareMode::Diff) return;
    ImGui::TextDisabled("map");
    for (const auto& [map, label] : {std::pair{DiffMap::Abs, "|delta|"}, std::pair{DiffMap::Flip, "FLIP"}}) {
        flow(toggle_width(label));
        if (ImGui::RadioButton(label, diff_map_ == map)) diff_map_ = map;
        ItemLog::instance().note_last_item(std::string("diff map ") + label);
    }
    if (ImGui::IsItemHovered()) {
        ImGui::SetTooltip("LDR-FLIP (NVIDIA, HPG 2020): how different A and B look to a person at 67 "
                          "pixels per degree, 0 to 1; its map is on magma");
    }
    // The metrics flow a clause at a time ("PSNR 37.60 dB,"): Dear ImGui's word wrap breaks
    // at a '.', inside a number.
    // Two lines at least, so that switching between the maps (FLIP's line is longer) does not
    // change the picture's size.
    const float metrics_top = ImGui::GetCursorPosY();
    bool first_clause = true;
    for (std::size_t from = 0; from < diff_text_.size();) {
        std::size_t end = diff_text_.find_first_of(",;", from);
        end = end == std::string::npos ? diff_text_.size() : end + 1;
        const std::string clause = diff_text_.substr(from, end - from);
        if (!first_clause) flow(text_width(clause.c_str()));
        first_clause = false;
        ImGui::TextUnformatted(clause.c_str());
        from = diff_text_.find_first_not_of(' ', end);
        if (from == std::string::npos) break;
    }
    const float two_lines = 2.0f * ImGui::GetTextLineHeightWithSpacing();
    if (const float used = ImGui::GetCursorPosY() - metrics_top; used < two_lines) {
        ImGui::Dummy(ImVec2(1.0f, two_lines - used - ImGui::GetStyle().ItemSpacing.y));
    }
}

void Editor::draw_splitters(const PanelLayout& layout) {
    // One window behind the panels, as large as the space they share: its only widgets are
    // the gaps between panels, which nothing covers.
    const ImVec2 display = ImGui::GetIO().DisplaySize;
    ImGui::SetNextWindowPos(ImVec2(0, menu_height_), ImGuiCond_Always);
    ImGui::SetNextWindowSize(ImVec2(display.x, std::max(1.0f, display.y - menu_height_)), ImGuiCond_Always);
    ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(0, 0));
    constexpr ImGuiWindowFlags kBehind = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoBackground |
                                         ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoBringToFrontOnFocus |
                                         ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoNav |
                                         ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoScrollWithMouse;
    ImGui::Begin("##layout", nullptr, kBehind);
    static constexpr const char* kNames[kSplitterCount] = {"splitter left", "splitter right", "splitter preview",
                                                            "splitter light", "splitter view"};
    const ImGuiIO& io = ImGui::GetIO();
    for (std::size_t i = 0; i < kSplitterCount; ++i) {
        const Rect& r = layout.splitters[i];
        if (r.width() < 1 || r.height() < 1) continue;
        ImGui::SetCursorScreenPos(ImVec2(r.x0, r.y0));
        ImGui::InvisibleButton(kNames[i], ImVec2(r.width(), r.height()));
        ItemLog::instance().note_last_item(kNames[i]);
        const bool vertical = i <= std::size_t(Splitter::Right);  // a column's edge: drag sideways
        if (ImGui::IsItemHovered() || ImGui::IsItemActive()) {
            ImGui::SetMouseCursor(vertical ? ImGuiMouseCursor_ResizeEW : ImGuiMouseCursor_ResizeNS);
            ImGui::GetWindowDrawList()->AddRectFilled(ImVec2(r.x0 + (vertical ? 2 : 0), r.y0 + (vertical ? 0 : 2)),
                                                      ImVec2(r.x1 - (vertical ? 2 : 0), r.y1 - (vertical ? 0 : 2)),
                                                      ImGui::GetColorU32(ImGui::IsItemActive() ? ImGuiCol_SeparatorActive
                                                                                                : ImGuiCol_SeparatorHovered));
        }
        if (ImGui::IsItemActive() && (io.MouseDelta.x != 0 || io.MouseDelta.y != 0)) {
            layout_splits_ = drag_splitter(layout_splits_, Splitter(i), io.MousePos.x, io.MousePos.y, display.x,
                                           display.y, menu_height_);
        }
        if (ImGui::IsItemHovered() && ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left)) {
            reset_layout();
        }
    }
    ImGui::End();
    ImGui::PopStyleVar();
}

void Editor::draw_menu() {
    if (!ImGui::BeginMainMenuBar()) return;
    menu_height_ = ImGui::GetWindowSize().y;
    if (ImGui::BeginMenu("File")) {
        if (ImGui::MenuItem("New", "Ctrl+N")) new_preset();
        if (ImGui::MenuItem("Open...", "Ctrl+O")) {
            path_input_ = user_preset_dir_.string() + "/";
            ask_open_ = true;
        }
        if (ImGui::MenuItem("Save", "Ctrl+S")) save_clicked(false);
        if (ImGui::MenuItem("Save As...", "Ctrl+Shift+S")) {
            path_input_ = save_path_suggestion();
            ask_save_as_ = true;
        }
        draw_recent_menu();
        ImGui::Separator();
        if (ImGui::MenuItem("Export material...", "Ctrl+E")) ask_export();
        ImGui::Separator();
        if (ImGui::MenuItem("Screenshot", "F12")) take_numbered_screenshot();
        ImGui::Separator();
        if (ImGui::MenuItem("Quit", "Ctrl+Q")) request_quit();
        ImGui::EndMenu();
    }
    if (ImGui::BeginMenu("Edit")) {
        if (ImGui::MenuItem("Undo", "Ctrl+Z", false, history_.can_undo())) undo();
        if (ImGui::MenuItem("Redo", "Ctrl+Shift+Z", false, history_.can_redo())) redo();
        ImGui::EndMenu();
    }
    if (ImGui::BeginMenu("View")) {
        ImGui::MenuItem("Light markers", nullptr, &show_light_markers_);
        ImGui::MenuItem("Generic shader", nullptr, &generic_shader_);
        if (ImGui::IsItemHovered()) {
            ImGui::SetTooltip("draw with the uber-shader (8 lights of any type in a loop, terms behind uniforms) "
                              "instead of the program built for this scene: compare the Stats' times");
        }
        ImGui::Separator();
        ImGui::MenuItem("Shortcuts", "F1", &show_shortcuts_);
        if (ImGui::MenuItem("Reset layout")) reset_layout();
        if (ImGui::IsItemHovered()) {
            ImGui::SetTooltip("the panels' first proportions (drag the gaps between panels to change them; "
                              "a double click on a gap resets too)");
        }
        ImGui::EndMenu();
    }
    ImGui::Separator();
    ImGui::TextUnformatted(title().c_str());
    if (!status_.empty()) {
        ImGui::Separator();
        if (status_is_error_) {
            ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.4f, 1.0f), "%s", status_.c_str());
        } else {
            ImGui::TextDisabled("%s", status_.c_str());
        }
    }
    ImGui::EndMainMenuBar();
}

void Editor::draw_browser(const PanelLayout& layout, const std::vector<PresetEntry>& presets) {
    if (!begin_panel(layout, Panel::Presets)) {
        ImGui::End();
        return;
    }
    const float cell = 72.0f;
    const float width = ImGui::GetContentRegionAvail().x;
    const int columns = std::max(1, int(width / (cell + ImGui::GetStyle().ItemSpacing.x)));
    int column = 0;
    for (std::size_t i = 0; i < presets.size(); ++i) {
        const PresetEntry& entry = presets[i];
        ImGui::PushID(int(i));
        ImGui::BeginGroup();
        bool clicked = false;
        if (entry.thumbnail) {
            clicked = ImGui::ImageButton(entry.thumbnail, ImVec2(cell - 8, cell - 8), ImVec2(0, 1),
                                         ImVec2(1, 0), 2);
        } else {
            clicked = ImGui::ColorButton("##swatch", ImVec4(entry.swatch.x, entry.swatch.y, entry.swatch.z, 1),
                                         ImGuiColorEditFlags_NoTooltip, ImVec2(cell - 4, cell - 4));
        }
        ItemLog::instance().note_last_item("preset " + entry.name);
        const bool shift = ImGui::GetIO().KeyShift;
        if (ImGui::IsItemHovered()) {
            ImGui::SetTooltip("%s%s\n%s\nclick: apply its material; shift-click: with its lights;\n"
                              "right-click: open the file",
                              entry.name.c_str(), entry.built_in ? " (built-in)" : "", entry.path.string().c_str());
        }
        if (ImGui::BeginPopupContextItem("##preset menu")) {
            if (ImGui::MenuItem("Apply material")) apply_material(entry.path, false);
            if (ImGui::MenuItem("Apply material and lights")) apply_material(entry.path, true);
            if (ImGui::MenuItem("Open file")) open(entry.path);
            ImGui::EndPopup();
        }
        // The whole name, wrapped within the cell on two lines at most (a third is cut).
        const float top = ImGui::GetCursorPosY();
        const float line = ImGui::GetTextLineHeight();
        ImGui::PushTextWrapPos(ImGui::GetCursorPosX() + cell - 4);
        ImGui::PushClipRect(ImGui::GetCursorScreenPos(),
                            ImVec2(ImGui::GetCursorScreenPos().x + cell, ImGui::GetCursorScreenPos().y + 2 * line), true);
        ImGui::TextUnformatted(entry.name.c_str());
        ImGui::PopClipRect();
        ImGui::PopTextWrapPos();
        ImGui::SetCursorPosY(top + 2 * line + ImGui::GetStyle().ItemSpacing.y);
        ImGui::Dummy(ImVec2(cell, 0));
        ImGui::EndGroup();
        ImGui::PopID();
        if (clicked) apply_material(entry.path, shift);
        if (++column < columns) {
            ImGui::SameLine();
        } else {
            column = 0;
        }
    }
    if (column != 0) ImGui::NewLine();
    ImGui::TextDisabled("your presets: %s", user_preset_dir_.string().c_str());
    ImGui::End();
}

void Editor::draw_dialogs() {
    open_asked_dialogs();
    draw_recovery_dialog();
    draw_reload_dialog();
    draw_unsaved_dialog();
    draw_save_as_dialog();
    draw_open_dialog();
    draw_export_dialog();
    draw_shortcuts();
}

// Opens the dialogs asked for since the last frame.
void Editor::open_asked_dialogs() {
    if (ask_discard_) {
        ImGui::OpenPopup("Unsaved changes");
        ask_discard_ = false;
    }
    if (ask_save_as_) {
        ImGui::OpenPopup("Save preset as");
        other_field_active_ = false;
        browser_.start(path_input_, {{"presets (*.json)", {".json"}}, {"all files", {}}});
        ask_save_as_ = false;
    }
    if (ask_open_) {
        ImGui::OpenPopup("Open preset");
        browser_.start(path_input_, {{"presets and screenshots (*.json, *.png)", {".json", ".png"}}, {"all files", {}}});
        ask_open_ = false;
    }
    if (ask_export_) {
        ImGui::OpenPopup("Export material");
        ask_export_ = false;
    }
    // These two come from outside (start-up, the file system): they wait until no other dialog
    // is open, since opening one would close it.
    const bool other_open = ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId);
    if (ask_recovery_ && !other_open) {
        ImGui::OpenPopup("Recover unsaved changes");
        ask_recovery_ = false;
    } else if (ask_reload_ && !other_open) {
        ImGui::OpenPopup("File changed on disk");
        ask_reload_ = false;
    }
}

// The recovery file of a run that did not exit cleanly: restore it or discard it.
void Editor::draw_recovery_dialog() {
    if (!ImGui::BeginPopupModal("Recover unsaved changes", nullptr, kDialogFlags)) return;
    if (recovery_offer_) {
        ImGui::Text("phonglab did not exit cleanly. Unsaved changes to %s were kept at %s.",
                    recovery_offer_->belonged_to.c_str(), recovery_offer_->when.c_str());
    }
    if (ImGui::Button("Restore")) {
        answer_recovery(RecoveryChoice::Restore);
        ImGui::CloseCurrentPopup();
    }
    ItemLog::instance().note_last_item("restore");
    ImGui::SameLine();
    if (ImGui::Button("Discard")) {
        answer_recovery(RecoveryChoice::Discard);
        ImGui::CloseCurrentPopup();
    }
    ItemLog::instance().note_last_item("discard");
    // Answered by a script.
    if (!recovery_offer_ && !commands_.recovery) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
}

// The open file changed on disk: reload it, or keep the edited scene.
void Editor::draw_reload_dialog() {
    if (!ImGui::BeginPopupModal("File changed on disk", nullptr, kDialogFlags)) return;
    const std::string name = file_ ? file_->filename().string() : std::string("The file");
    ImGui::Text("%s changed on disk.", name.c_str());
    if (dirty()) {
        ImGui::TextUnformatted("You have unsaved changes. Reload drops them; Keep mine keeps them, "
                               "and Save will ask before overwriting the changed file.");
    } else {
        ImGui::TextUnformatted("Reload it?");
    }
    if (ImGui::Button("Reload")) {
        if (file_) commands_.reload = *file_;
        ImGui::CloseCurrentPopup();
    }
    ItemLog::instance().note_last_item("reload");
    ImGui::SameLine();
    if (ImGui::Button("Keep mine") || pressed(keys::kEscape)) {  // Esc: the choice that loses nothing
        changed_on_disk_ = true;
        info(name + " changed on disk: keeping your version; Save asks before overwriting it");
        ImGui::CloseCurrentPopup();
    }
    ItemLog::instance().note_last_item("keep mine");
    ImGui::EndPopup();
}

// Before New, Open or Quit drops unsaved changes: save them, discard them, or stay.
void Editor::draw_unsaved_dialog() {
    if (!ImGui::BeginPopupModal("Unsaved changes", nullptr, kDialogFlags)) return;
    const std::string name = file_ ? file_->filename().string() : std::string("This preset");
    ImGui::Text("%s has unsaved changes.", name.c_str());
    if (ImGui::Button("Save")) {
        save_clicked(true);
        ImGui::CloseCurrentPopup();
    }
    ItemLog::instance().note_last_item("save");
    ImGui::SameLine();
    if (ImGui::Button("Discard") || pressed('D')) {
        ImGui::CloseCurrentPopup();
        run_pending();
    }
    ItemLog::instance().note_last_item("discard");
    ImGui::SameLine();
    if (ImGui::Button("Cancel") || pressed(keys::kEscape)) {
        pending_ = Pending::None;
        ImGui::CloseCurrentPopup();
    }
    ItemLog::instance().note_last_item("cancel");
    ImGui::EndPopup();
}

void Editor::draw_save_as_dialog() {
    if (!ImGui::BeginPopupModal("Save preset as", nullptr, kDialogFlags)) return;
    const bool field_enter = browser_path_field();
    const FileBrowser::Keys keys = browser_keys();
    // A file chosen in the browser only fills the field: saving over it takes Save or Enter.
    bool enter = field_enter && browser_.selected() < 0;
    if (const auto chosen = browser_.draw(path_input_, directory_lister_, keys)) {
        path_input_ = chosen->string();
        enter = field_enter;
    }
    after_browser_keys(keys);
    if (!path_input_.empty() && path_input_.back() == '/') enter = false;  // a folder: not a file to save
    if (changed_on_disk_ && file_ && std::filesystem::path(path_input_) == *file_) {
        ImGui::TextColored(ImVec4(1.0f, 0.7f, 0.3f, 1.0f),
                           "%s changed on disk since it was opened: saving here overwrites those "
                           "changes.",
                           file_->filename().string().c_str());
    }
    if (ImGui::Button("Save") || enter) {
        commands_.save = std::filesystem::path(path_input_);
        ImGui::CloseCurrentPopup();
    }
    ImGui::SameLine();
    if (ImGui::Button("Cancel") || pressed(keys::kEscape)) {
        save_then_continue_ = false;
        pending_ = Pending::None;
        ImGui::CloseCurrentPopup();
    }
    if (!scene_.mesh_materials.empty()) {
        // The model's materials: a preset each, into a folder (its MTL files are Save's).
        ImGui::Separator();
        ImGui::Text("or the model's %zu materials, a preset each, into a folder:", scene_.mesh_materials.size());
        ImGui::SetNextItemWidth(420);
        ImGui::InputTextWithHint("folder", "a folder (made if missing)", &materials_folder_input_);
        other_field_active_ = ImGui::IsItemActive();
        ItemLog::instance().note_last_item("folder field");
        if (ImGui::Button("Save as presets") && !materials_folder_input_.empty()) {
            commands_.materials_to_folder = std::filesystem::path(materials_folder_input_);
            ImGui::CloseCurrentPopup();
        }
        ItemLog::instance().note_last_item("materials as presets");
    }
    ImGui::EndPopup();
}

FileBrowser::Keys Editor::browser_keys() const {
    // Keys typed into the dialog's other field (Save As's materials folder) are that field's.
    if (other_field_active_) return {};
    return {pressed(keys::kUp), pressed(keys::kDown), pressed(keys::kEnter)};
}

// The dialog's path field: focused when the dialog opens and after the browser's keys changed
// the path (Dear ImGui shows a field's own copy while it is active, so it is let go and taken
// again to show the new one). Returns whether Enter was pressed in it.
bool Editor::browser_path_field() {
    ImGui::SetNextItemWidth(420);
    if (ImGui::IsWindowAppearing() || refocus_path_) ImGui::SetKeyboardFocusHere();
    refocus_path_ = false;
    const bool enter = ImGui::InputText("file", &path_input_, ImGuiInputTextFlags_EnterReturnsTrue);
    ItemLog::instance().note_last_item("file");
    // Typing makes the field the choice: Enter then means what it says, not the entry selected.
    if (ImGui::IsItemEdited()) browser_.clear_selection();
    return enter;
}

void Editor::after_browser_keys(const FileBrowser::Keys& keys) {
    if (keys.up || keys.down) {
        ImGui::ClearActiveID();
        refocus_path_ = true;
    }
}

void Editor::draw_open_dialog() {
    if (!ImGui::BeginPopupModal("Open preset", nullptr, kDialogFlags)) return;
    const bool enter = browser_path_field();
    const FileBrowser::Keys keys = browser_keys();
    const std::optional<std::filesystem::path> chosen = browser_.draw(path_input_, directory_lister_, keys);
    after_browser_keys(keys);
    ImGui::TextDisabled("or pick one in the Presets panel");
    // Enter: the selected entry (the browser chose it or went into its folder), else the field.
    const bool typed = (enter || keys.enter) && browser_.selected() < 0 && !path_input_.empty() &&
                       path_input_.back() != '/';
    if (chosen || ImGui::Button("Open") || typed) {
        ImGui::CloseCurrentPopup();
        open(chosen ? *chosen : std::filesystem::path(path_input_));
    }
    ImGui::SameLine();
    if (ImGui::Button("Cancel") || pressed(keys::kEscape)) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
}

GizmoSphere Editor::model_sphere() const {
    const glm::vec3& scale = scene_.transform.scale;
    return GizmoSphere{glm::dvec3(scene_.transform.translation), double(std::max({scale.x, scale.y, scale.z}))};
}

bool Editor::drag_gizmo(int light, GizmoHandle handle, double dx, double dy) {
    const auto [width, height] = preview_size_;
    if (light < 0 || std::size_t(light) >= scene_.lights.size() || width <= 0 || height <= 0) return false;
    for (const GizmoSpot& spot : gizmo_handles(scene_.lights, model_sphere())) {
        if (spot.light != light || spot.handle != handle) continue;
        const auto at = project_to_pixels(scene_.camera, spot.world, width, height);
        if (!at) return false;
        Light& l = scene_.lights[std::size_t(light)];
        l = drag_handle(l, handle, scene_.camera, width, height, at->x + dx, at->y + dy, model_sphere());
        selected_light_ = light;
        return true;
    }
    return false;
}

Commands Editor::frame(const PreviewFrame& preview, const FrameStats& stats,
                       const std::vector<PresetEntry>& presets, const PreviewFrame& a,
                       const PreviewFrame& diff) {
    handle_shortcuts();
    // Esc closes a colour picker or a context menu (Dear ImGui 1.86 does only with keyboard
    // navigation on); each dialog takes its own Esc as Cancel (below).
    if (pressed(keys::kEscape) && ImGui::GetTopMostPopupModal() == nullptr &&
        ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId | ImGuiPopupFlags_AnyPopupLevel)) {
        ImGui::ClosePopupToLevel(0, true);
    }
    draw_menu();
    const ImVec2 display = ImGui::GetIO().DisplaySize;
    const PanelLayout layout = compute_layout(display.x, display.y, menu_height_, layout_splits_);
    draw_splitters(layout);

    if (begin_panel(layout, Panel::Light)) draw_lights_panel(scene_.lights, selected_light_);
    ImGui::End();

    if (begin_panel(layout, Panel::Material)) {
        draw_materials_list();
        draw_material_panel(edited_material(), scene_.terms, selected_material_ < 0);
    }
    ImGui::End();

    ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(0, 0));
    if (begin_panel(layout, Panel::Preview, ImGuiWindowFlags_NoScrollbar)) {
        ImGui::SetCursorPos(ImVec2(ImGui::GetCursorPosX() + 4, ImGui::GetCursorPosY() + 2));
        ImGui::BeginGroup();
        draw_compare_bar();
        ImGui::EndGroup();
        const CompareFrames compare{a_source_ == ASource::None ? CompareMode::Off : compare_mode_, a, diff, split_,
                                    a_label_};
        preview_ = draw_preview(preview, scene_.camera, compare,
                                LightMarkers{show_light_markers_ ? &scene_.lights : nullptr, selected_light_,
                                             model_sphere(), &gizmo_drag_});
        split_ = preview_.split;
        preview_size_ = {preview.width, preview.height};
        if (preview_.grabbed_light) selected_light_ = *preview_.grabbed_light;
        if (preview_.clicked && !scene_.mesh_materials.empty()) {
            commands_.pick = PickRequest{preview_.clicked->x, preview_.clicked->y, preview.width, preview.height};
        }
    }
    ImGui::End();
    ImGui::PopStyleVar();

    if (begin_panel(layout, Panel::View)) {
        draw_view_panel(scene_);
        ImGui::Separator();
        draw_obj_controls();
        ImGui::Separator();
        ImGui::TextUnformatted("Screenshot of the preview (F12)");
        ImGui::SetNextItemWidth(-1);
        std::string path = screenshot_.path.string();
        if (ImGui::InputText("##shot_path", &path)) screenshot_.path = path;
        int size[2] = {screenshot_.width, screenshot_.height};
        if (ImGui::InputInt2("size", size)) {
            screenshot_.width = std::clamp(size[0], 1, 8192);
            screenshot_.height = std::clamp(size[1], 1, 8192);
        }
        if (ImGui::Button("Save screenshot")) commands_.screenshot = screenshot_;
        ItemLog::instance().note_last_item("screenshot");
    }
    ImGui::End();

    if (begin_panel(layout, Panel::Stats)) {
        draw_stats_panel(stats);
        if (ImGui::Button("Measure accuracy")) commands_.measure_accuracy = true;
        ItemLog::instance().note_last_item("measure accuracy");
        if (ImGui::IsItemHovered()) {
            ImGui::SetTooltip("the preview against the double-precision ground truth (the exact shape, "
                              "Phong per pixel, silhouettes supersampled): metrics and a heat map");
        }
        // One clause a line ("interior max 1, mean 0.2"), so no number is wrapped away from its name.
        for (std::size_t from = 0; from < accuracy_text_.size();) {
            const std::size_t end = std::min(accuracy_text_.find("; ", from), accuracy_text_.size());
            ImGui::TextWrapped("%s", accuracy_text_.substr(from, end - from).c_str());
            from = end + 2;
        }
        if (accuracy_heat_.texture && accuracy_heat_.width > 0) {
            const float w = std::min(ImGui::GetContentRegionAvail().x, float(accuracy_heat_.width));
            const float h = w * float(accuracy_heat_.height) / float(accuracy_heat_.width);
            ImGui::Image(accuracy_heat_.texture, ImVec2(w, h));
        }
    }
    ImGui::End();

    draw_browser(layout, presets);
    draw_dialogs();

    // An edit is complete once no widget is held: that is one undo step.
    if (!ImGui::IsAnyItemActive() && history_.commit(scene_)) ++edits_;
    key_presses_.clear();
    // Commands asked for between frames (request_quit from the window's close button, say)
    // leave with this frame's.
    return std::exchange(commands_, Commands{});
}

}  // namespace phonglab::ui

// The editor's ways in and out besides Open and Save: files dropped on the window, File ->
// Open Recent, File -> Export material, and the F1 overlay that lists every shortcut.
#include "ui/editor.hpp"

#include "core/support/file_read.hpp"
#include "ui/item_log.hpp"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <string>
#include <system_error>

namespace phonglab::ui {
namespace {

// Each export format's file ending; a three.js material is JSON, but not a preset.
const char* export_ending(ExportKind kind) {
    switch (kind) {
        case ExportKind::Mtl: return ".mtl";
        case ExportKind::Glsl: return ".glsl";
        case ExportKind::Threejs: return ".threejs.json";
    }
    return "";
}

struct Shortcut {
    const char* keys;
    const char* what;
};
// Every key and mouse action the editor has (README "The editor" lists the same).
constexpr Shortcut kShortcuts[] = {
    {"Ctrl+N", "new preset (asks first when there are unsaved changes)"},
    {"Ctrl+O", "open a preset or a phonglab screenshot"},
    {"Ctrl+S", "save (asks where for a built-in preset or a screenshot)"},
    {"Ctrl+Shift+S", "save as"},
    {"Ctrl+E", "export the material: MTL, GLSL or three.js"},
    {"Ctrl+Z", "undo"},
    {"Ctrl+Shift+Z, Ctrl+Y", "redo"},
    {"Ctrl+Q", "quit (asks first when there are unsaved changes)"},
    {"F12", "screenshot of the preview (a new numbered file each time)"},
    {"P", "pin the current state as A"},
    {"F", "flip between A and B"},
    {"F1", "this list"},
    {"Esc", "cancel a dialog, close a menu or a colour picker"},
    {"drag the preview", "orbit the camera"},
    {"wheel over the preview", "zoom"},
    {"double-click the preview", "reset the camera"},
    {"drag a light's handle", "move the light: a sun's direction, a ring's position, a square a spot's aim"},
    {"click the model", "edit the material under the pointer (an OBJ's own materials)"},
    {"click a preset", "apply its material; shift-click: with its lights; right-click: more"},
    {"right-click a colour", "its sRGB hex: copy, paste or type"},
    {"drag a gap between panels", "resize them; double-click a gap: reset the layout"},
    {"drop files on the window", "a preset or screenshot opens, an OBJ is shown, an MTL's material applied, an "
                                 "image becomes the texture"},
};

}  // namespace

void Editor::drop(const std::vector<std::filesystem::path>& paths) {
    for (const std::filesystem::path& path : paths) {
        const std::string ext = extension_lower(path);
        if (ext == ".json") {
            open(path);
        } else if (ext == ".png") {
            commands_.dropped_png = path;
        } else if (ext == ".obj") {
            commands_.load_obj = path;
        } else if (ext == ".mtl") {
            apply_material(path, false);
        } else if (ext == ".jpg" || ext == ".jpeg" || ext == ".bmp" || ext == ".tga") {
            use_texture(path);
        } else {
            failed(path.string() + ": cannot open a \"" + ext +
                   "\" file here (drop a preset .json, a PNG, an OBJ, an MTL or a JPEG, BMP or TGA texture)");
        }
    }
}

void Editor::use_texture(const std::filesystem::path& path) {
    std::error_code ec;
    const std::filesystem::path absolute = std::filesystem::absolute(path, ec);
    edited_material().diffuse_texture = (ec ? path : absolute).lexically_normal().string();
    info("texture " + path.filename().string() + " on " +
         (selected_material_ < 0 ? std::string("the material")
                                 : scene_.mesh_materials[std::size_t(selected_material_)].name));
}

void Editor::ask_export() {
    const std::filesystem::path base = file_ ? *file_ : origin_ ? user_preset_dir_ / origin_->filename()
                                                                : user_preset_dir_ / "untitled.json";
    std::filesystem::path suggestion = base;
    suggestion.replace_extension(export_ending(export_kind_));
    export_path_input_ = suggestion.string();
    ask_export_ = true;
}

void Editor::draw_export_dialog() {
    if (!ImGui::BeginPopupModal("Export material", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
    ImGui::TextUnformatted(selected_material_ < 0
                               ? "The material, for another tool:"
                               : ("The material " + scene_.mesh_materials[std::size_t(selected_material_)].name +
                                  ", for another tool:").c_str());
    static constexpr std::pair<ExportKind, const char*> kKinds[] = {
        {ExportKind::Mtl, "Wavefront MTL"}, {ExportKind::Glsl, "GLSL / C++ constants"}, {ExportKind::Threejs, "three.js"}};
    for (const auto& [kind, label] : kKinds) {
        if (kind != ExportKind::Mtl) ImGui::SameLine();
        if (ImGui::RadioButton(label, export_kind_ == kind) && export_kind_ != kind) {
            // The suggested name follows the format while it still ends as the last one did.
            const std::string old_ending = export_ending(export_kind_);
            std::string& path = export_path_input_;
            if (path.size() >= old_ending.size() && path.compare(path.size() - old_ending.size(), old_ending.size(), old_ending) == 0) {
                path = path.substr(0, path.size() - old_ending.size()) + export_ending(kind);
            }
            export_kind_ = kind;
        }
        ItemLog::instance().note_last_item(std::string("export ") + label);
    }
    ImGui::SetNextItemWidth(420);
    if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();
    const bool enter = ImGui::InputText("file", &export_path_input_, ImGuiInputTextFlags_EnterReturnsTrue);
    ItemLog::instance().note_last_item("export file");
    const bool clicked = ImGui::Button("Export");
    ItemLog::instance().note_last_item("export");
    // Enter exports wherever the focus is in the dialog (a radio button just clicked, say).
    if ((clicked || enter || pressed(keys::kEnter)) && !export_path_input_.empty()) {
        commands_.export_material = Commands::Export{export_kind_, std::filesystem::path(export_path_input_)};
        ImGui::CloseCurrentPopup();
    }
    ImGui::SameLine();
    if (ImGui::Button("Cancel") || pressed(keys::kEscape)) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
}

void Editor::draw_recent_menu() {
    if (!ImGui::BeginMenu("Open Recent", !recent_files_.empty())) return;
    for (std::size_t i = 0; i < recent_files_.size(); ++i) {
        const std::filesystem::path& path = recent_files_[i];
        ImGui::PushID(int(i));  // two folders' gold.json are two items
        if (ImGui::MenuItem(path.filename().string().c_str())) open(path);
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", path.string().c_str());
        ImGui::PopID();
    }
    ImGui::EndMenu();
}

void Editor::draw_shortcuts() {
    if (!show_shortcuts_) return;
    if (pressed(keys::kEscape) && !ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId)) {
        show_shortcuts_ = false;
        return;
    }
    const ImVec2 display = ImGui::GetIO().DisplaySize;
    ImGui::SetNextWindowPos(ImVec2(display.x / 2, display.y / 2), ImGuiCond_Always, ImVec2(0.5f, 0.5f));
    ImGui::SetNextWindowBgAlpha(0.94f);
    constexpr ImGuiWindowFlags kOverlay = ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings |
                                          ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoMove;
    if (ImGui::Begin("Shortcuts (F1 or Esc to close)", &show_shortcuts_, kOverlay)) {
        ItemLog::instance().note_window();
        if (ImGui::BeginTable("##shortcuts", 2, ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV)) {
            for (const Shortcut& s : kShortcuts) {
                ImGui::TableNextRow();
                ImGui::TableSetColumnIndex(0);
                ImGui::TextUnformatted(s.keys);
                ImGui::TableSetColumnIndex(1);
                ImGui::TextUnformatted(s.what);
            }
            ImGui::EndTable();
        }
    }
    ImGui::End();
}

}  // namespace phonglab::ui

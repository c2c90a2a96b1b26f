// The whole editor UI for one frame: menu bar, panels, preview, preset browser, dialogs,
// shortcuts, undo/redo and the dirty state. It never touches GL or files: what needs either
// comes back as Commands for the app to carry out, and the app reports the outcome back
// (loaded, saved, failed), so a failed load or save leaves the editor exactly as it was.
#pragma once

#include "core/scene/scene.hpp"
#include "ui/file_browser.hpp"
#include "ui/history.hpp"
#include "ui/layout.hpp"
#include "ui/panels.hpp"
#include "ui/preview_panel.hpp"

#include <imgui.h>

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace phonglab::ui {

// Key codes as the GLFW backend fills io.KeysDown (GLFW_KEY_*: printable keys are their ASCII
// upper-case code). app/ static_asserts they match.
namespace keys {
inline constexpr int kF12 = 301;
inline constexpr int kEscape = 256;
inline constexpr int kEnter = 257;
inline constexpr int kF1 = 290;
inline constexpr int kUp = 265;
inline constexpr int kDown = 264;
}  // namespace keys

struct PresetEntry {
    std::string name;
    std::filesystem::path path;
    bool built_in = false;
    ImTextureID thumbnail = nullptr;  // may be null: drawn as a plain swatch
    glm::vec3 swatch{0.5f};           // the material's diffuse colour
};

struct ScreenshotRequest {
    std::filesystem::path path;
    int width = 512, height = 512;
    // F12 and the menu: never replace a file there, take the next free name (NAME-2.png,
    // NAME-3.png, ...). A script's `screenshot PATH` writes PATH.
    bool numbered = false;
};

// File -> Export material's formats (presets/preset_export.hpp writes them).
enum class ExportKind : unsigned char { Mtl, Glsl, Threejs };

// What A is, for the A/B comparison.
enum class ASource : unsigned char { None, Pinned, Picture };

// A recovery file left by a run that did not exit cleanly (see ui/recovery.hpp).
struct RecoveryOffer {
    std::string belonged_to;  // "mine.json", "default.json (built-in)", "an untitled preset"
    std::string when;         // "2024-05-01 14:03:12"
};
enum class RecoveryChoice : unsigned char { Restore, Discard };

// A click on the preview's picture: which material is under it (the app picks, Editor::picked).
struct PickRequest {
    float x = 0, y = 0;         // in the picture's pixels, y down
    int width = 0, height = 0;  // the picture's size
};

struct Commands {
    std::optional<Scene> pin_a;                  // A := this state (as it was when asked)
    std::optional<std::filesystem::path> load_a; // A := a saved screenshot
    bool clear_a = false;
    bool started_new = false;                    // New ran: the scene is the defaults, no file
    bool measure_accuracy = false;               // the preview against the ground truth
    std::optional<std::filesystem::path> load_obj;  // draw this OBJ file instead of the shape
    bool clear_obj = false;                         // back to the scene's shape
    std::optional<std::filesystem::path> open;  // load this preset
    // Apply this preset's material to the material being edited (and, with_lights, its lights
    // to the scene): Editor::material_applied.
    struct ApplyMaterial {
        std::filesystem::path path;
        bool with_lights = false;
    };
    std::optional<ApplyMaterial> apply_material;
    std::optional<std::filesystem::path> save;  // save the current state here
    // Write the edited material for another tool (File -> Export material).
    struct Export {
        ExportKind format = ExportKind::Mtl;
        std::filesystem::path path;
    };
    std::optional<Export> export_material;
    // A PNG dropped on the window: a phonglab screenshot opens (Editor::open), any other picture
    // becomes the edited material's texture (Editor::use_texture).
    std::optional<std::filesystem::path> dropped_png;
    // Write the OBJ's edited materials back into their MTL files (Editor::materials_saved).
    bool save_materials = false;
    // Write each of the OBJ's materials as a preset into this folder.
    std::optional<std::filesystem::path> materials_to_folder;
    std::optional<PickRequest> pick;
    std::optional<ScreenshotRequest> screenshot;
    std::optional<RecoveryChoice> recovery;      // the answer to offer_recovery()
    std::optional<std::filesystem::path> reload; // the open file changed on disk: load it again
    bool quit = false;
};

class Editor {
public:
    Editor(const Scene& scene, std::optional<std::filesystem::path> file,
           std::filesystem::path user_preset_dir);

    // Builds the UI. `presets` is the browser's content (built-in library and user folder).
    // `a` and `diff` are A's picture and the heat map, when there is an A (see compare()).
    Commands frame(const PreviewFrame& preview, const FrameStats& stats,
                   const std::vector<PresetEntry>& presets, const PreviewFrame& a = {},
                   const PreviewFrame& diff = {});

    Scene& scene() { return scene_; }
    const Scene& scene() const { return scene_; }
    PreviewResult preview_result() const { return preview_; }
    const std::optional<std::filesystem::path>& file() const { return file_; }
    bool dirty() const;  // preset_dirty() or materials_dirty()
    // The part a preset file stores differs from the file; the OBJ's materials differ from their
    // MTL files (what the app last read or wrote).
    bool preset_dirty() const;
    bool materials_dirty() const;
    // What counts as unsaved: by default any edit but the camera; the app narrows it to what
    // the file it will save actually stores.
    void set_same_as_saved(std::function<bool(const Scene& current, const Scene& saved)> same) {
        same_as_saved_ = std::move(same);
    }
    // Shown in the title when there is no file to save in place ("gold.json (built-in)").
    void set_origin(std::optional<std::filesystem::path> origin) { origin_ = std::move(origin); }
    std::string title() const;  // "name* - phonglab" when dirty
    std::string document_name() const;  // "name*": the file's name, marked when dirty

    const std::optional<std::filesystem::path>& origin() const { return origin_; }
    // Counts completed edits: one per undo step committed, undo, redo, load, New, restore.
    std::uint64_t edits() const { return edits_; }

    // Crash recovery. The app found a recovery file: the editor asks Restore / Discard in a
    // modal (when `show`; a --script run answers with answer_recovery() instead) and returns
    // the answer in Commands::recovery.
    void offer_recovery(RecoveryOffer offer, bool show = true);
    bool recovery_offered() const { return recovery_offer_.has_value(); }
    // Answers the offer as the modal's buttons do; false when nothing is offered.
    bool answer_recovery(RecoveryChoice choice);
    // Restore: the recovered scene becomes one undo step, with `file` as the save target (or
    // `origin` as the read-only file it came from). `on_disk` is what that file holds now, when
    // it could be read: the editor is dirty unless the scene is the same; without it, dirty.
    void recovered(const Scene& scene, std::optional<std::filesystem::path> file,
                   std::optional<std::filesystem::path> origin, const std::optional<Scene>& on_disk);

    // External changes. The open file changed on disk: the editor asks Reload / Keep mine. Reload
    // comes back as Commands::reload (the app loads it and reports loaded()); Keep mine keeps the
    // edits, and a later Save asks where (as Save As, warning that the file changed) rather than
    // overwriting the changed file.
    void file_changed_on_disk();
    bool changed_on_disk() const { return changed_on_disk_; }  // kept mine: Save must ask

    // Outcomes the app reports back. A file that must not be saved over (a built-in preset, a
    // screenshot) is loaded with save_in_place false: Save then asks where, as Save As.
    void loaded(const Scene& scene, const std::filesystem::path& path, bool save_in_place = true);  // one undo step
    // A preset's material applied (Commands::apply_material): its colours and shininess (not its
    // texture: the edited material keeps its own, unless `with_texture`) into the material being
    // edited, and with `lights` the scene's lights replaced too. The file, view and camera stay.
    // One undo step; it never asks, even with unsaved changes, since it can be undone.
    void material_applied(const Material& material, const std::vector<Light>* lights, const std::string& name,
                          bool with_texture = false);
    void saved(const std::filesystem::path& path);
    // The OBJ's materials, as they are now, are what their MTL files hold.
    void materials_saved(const std::string& message);
    void failed(const std::string& message);  // shown in the status bar; nothing changes
    void info(const std::string& message);
    const std::string& status() const { return status_; }

    // A key press, as the window system reports it (GLFW key codes, see keys::), in the frame
    // Dear ImGui sees it (app/editor/window_input.hpp feeds both). Shortcuts run from these, so
    // each press acts exactly once.
    void key_pressed(int key, bool ctrl, bool shift);

    // Whether an action asked for between frames (a script's quit, the close button) waits for
    // the next frame to leave with its commands: the loop must not go to sleep before that.
    bool wants_frame() const;

    // The window's close button: quits now when clean, asks first when dirty.
    void request_quit();
    // Actions as the menu and shortcuts run them (also for --script and tests).
    void new_preset();
    void open(const std::filesystem::path& path);  // asks first when dirty
    // What a click on a preset does: its material applied (shift: with its lights), never asking.
    void apply_material(const std::filesystem::path& path, bool with_lights) {
        commands_.apply_material = Commands::ApplyMaterial{path, with_lights};
    }
    // Files dropped on the window (or a script's `drop`), each by its extension: a preset
    // (.json) opens as File -> Open does (asking first when dirty); a PNG goes to the app
    // (Commands::dropped_png); an OBJ is drawn instead of the shape; an MTL's first material is
    // applied as a preset's is; a .jpg, .jpeg, .bmp or .tga becomes the edited material's
    // texture. Anything else is refused with a message that names it.
    void drop(const std::vector<std::filesystem::path>& paths);
    // What the Open and Save As dialogs' file browser lists a folder with (the app's; without
    // one, the browser shows no entries and the path field works alone).
    void set_directory_lister(DirectoryLister lister) { directory_lister_ = std::move(lister); }
    const FileBrowser& file_browser() const { return browser_; }  // the dialogs' (for tests)
    // File -> Export material (Ctrl+E): asks the format and the file.
    void ask_export();
    // File -> Open Recent: the files last opened or saved, newest first (the app keeps them).
    void set_recent_files(std::vector<std::filesystem::path> files) { recent_files_ = std::move(files); }
    // The F1 overlay of every shortcut and mouse action.
    bool shortcuts_shown() const { return show_shortcuts_; }
    // The edited material's diffuse texture := this image file (absolute); one undo step.
    void use_texture(const std::filesystem::path& path);
    void undo();
    void redo();
    History& history() { return history_; }

    ScreenshotRequest& screenshot_settings() { return screenshot_; }
    // As a drag of that light's handle in the preview by (dx, dy) pixels (the `drag-gizmo`
    // verb): false when the light has no such handle, or it is off the last picture.
    bool drag_gizmo(int light, GizmoHandle handle, double dx, double dy);
    int selected_light() const { return selected_light_; }

    // The panels' proportions (ui/layout.hpp): the app restores them from the last run and
    // saves them at exit; View -> Reset layout sets the defaults.
    const LayoutSplits& layout_splits() const { return layout_splits_; }
    void set_layout_splits(const LayoutSplits& splits) { layout_splits_ = sanitised(splits); }
    void reset_layout() { layout_splits_ = LayoutSplits{}; }

    // View -> Generic shader: the app draws with the über-shader instead of the specialised one.
    bool generic_shader() const { return generic_shader_; }

    // A/B: the app says what A is now and the metrics of the last diff.
    void a_is(ASource source, std::string label) {
        a_source_ = source;
        a_label_ = std::move(label);
        if (source == ASource::None) compare_mode_ = CompareMode::Off;
        else if (compare_mode_ == CompareMode::Off) compare_mode_ = CompareMode::Split;
    }
    ASource a_source() const { return a_source_; }
    // Whether a pinned A keeps the shape and model transform it was pinned with; by default A
    // is drawn on B's, so that A and B differ in material, lights and quality alone.
    bool a_own_shape() const { return a_own_shape_; }
    void set_a_own_shape(bool own) { a_own_shape_ = own; }
    void diff_metrics(std::string text) { diff_text_ = std::move(text); }
    // The last "measure accuracy": metrics and a heat map of where the error sits.
    void accuracy_result(std::string text, PreviewFrame heat_map) {
        accuracy_text_ = std::move(text);
        accuracy_heat_ = heat_map;
    }
    CompareMode compare_mode() const { return compare_mode_; }
    DiffMap diff_map() const { return diff_map_; }
    void set_diff_map(DiffMap map) { diff_map_ = map; }
    void set_compare_mode(CompareMode mode) { if (a_source_ != ASource::None) compare_mode_ = mode; }
    void pin_a() { commands_.pin_a = scene_; }
    // The OBJ mesh the preview shows instead of the shape (a view choice, not part of presets),
    // and the materials its groups name (Scene::mesh_materials; none without an OBJ). They come
    // in as the files hold them: not a change to save, nor an edit to undo (History::set_mesh_materials).
    // `triangles`: each material's triangle count; `current_triangles`: how many are drawn with
    // the current material (faces before any usemtl, names no MTL defines).
    void obj_shown(std::optional<std::filesystem::path> path, std::vector<NamedMaterial> materials = {},
                   std::vector<std::uint32_t> triangles = {}, std::uint32_t current_triangles = 0);
    const std::optional<std::filesystem::path>& obj() const { return obj_shown_; }

    // Which material the Material panel edits: -1 the current material (Scene::material, the
    // preset's), else an index into Scene::mesh_materials. The Materials list and a click on the
    // model choose it.
    int selected_material() const { return selected_material_; }
    Material& edited_material();
    // Selects the mesh material of that name, "" the current material (false, and nothing
    // changes, when there is none).
    bool select_material(const std::string& name);
    // The app's answer to a PickRequest: the usemtl name of the group under the cursor ("" for
    // faces drawn with the current material), or nothing (the background).
    void picked(const std::optional<std::string>& group);

private:
    enum class Pending { None, New, Open, Quit };
    void ask_or_run(Pending action);
    void run_pending();
    void draw_menu();
    void draw_browser(const PanelLayout& layout, const std::vector<PresetEntry>& presets);
    void draw_splitters(const PanelLayout& layout);
    void draw_dialogs();
    void open_asked_dialogs();
    void draw_recovery_dialog();
    void draw_reload_dialog();
    void draw_unsaved_dialog();
    void draw_save_as_dialog();
    void draw_open_dialog();
    void draw_export_dialog();  // editor_files.cpp
    FileBrowser::Keys browser_keys() const;
    bool browser_path_field();
    void after_browser_keys(const FileBrowser::Keys& keys);
    void draw_shortcuts();      // editor_files.cpp
    void draw_recent_menu();    // editor_files.cpp
    void draw_status();
    void save_clicked(bool then_continue);
    void handle_shortcuts();
    void take_numbered_screenshot();  // F12 and the menu

    Scene scene_;
    Scene saved_scene_;  // what the file on disk holds (camera aside)
    std::optional<std::filesystem::path> file_;
    std::optional<std::filesystem::path> origin_;
    std::function<bool(const Scene&, const Scene&)> same_as_saved_;
    std::filesystem::path user_preset_dir_;
    History history_;
    PreviewResult preview_;
    ScreenshotRequest screenshot_;
    Commands commands_;  // filled during frame()

    struct KeyPress {
        int key;
        bool ctrl, shift;
    };
    std::vector<KeyPress> key_presses_;  // since the last frame
    bool pressed(int key, bool ctrl = false, bool shift = false) const;

    Pending pending_ = Pending::None;
    std::filesystem::path pending_path_;
    bool ask_discard_ = false;
    bool ask_save_as_ = false;
    bool ask_open_ = false;
    bool ask_export_ = false;
    FileBrowser browser_;  // of the Open and Save As dialogs
    DirectoryLister directory_lister_;
    bool refocus_path_ = false;
    bool other_field_active_ = false;  // last frame: a dialog field other than the path was being typed in
    ExportKind export_kind_ = ExportKind::Mtl;
    std::string export_path_input_;
    bool show_shortcuts_ = false;
    std::vector<std::filesystem::path> recent_files_;
    bool save_then_continue_ = false;
    std::string path_input_;
    std::string obj_input_;
    ASource a_source_ = ASource::None;
    std::string a_label_;
    bool a_own_shape_ = false;
    std::string a_path_input_;
    std::string diff_text_;
    std::string accuracy_text_;
    PreviewFrame accuracy_heat_;
    CompareMode compare_mode_ = CompareMode::Off;
    DiffMap diff_map_ = DiffMap::Abs;
    float split_ = 0.5f;
    LayoutSplits layout_splits_;
    float menu_height_ = 19.0f;  // the main menu bar's, as the last frame drew it
    int selected_light_ = 0;  // the light the Light panel edits
    GizmoDrag gizmo_drag_;    // a light's handle being dragged in the preview
    std::pair<int, int> preview_size_{0, 0};  // the last picture's, for drag_gizmo
    GizmoSphere model_sphere() const;
    bool show_light_markers_ = true;
    bool generic_shader_ = false;
    void draw_compare_bar();
    std::string save_path_suggestion() const;  // the file, else the user folder
    std::optional<std::filesystem::path> obj_shown_;
    void draw_obj_controls();
    void draw_materials_list();
    int selected_material_ = -1;
    bool scroll_to_selected_ = false;  // the list shows the selected row once, after a pick
    std::vector<std::uint32_t> mesh_material_triangles_;
    std::uint32_t current_triangles_ = 0;
    std::string materials_folder_input_;
    std::string status_;
    bool status_is_error_ = false;
    std::uint64_t edits_ = 0;
    bool saved_scene_known_ = true;  // false after restoring a file that could not be read
    std::optional<RecoveryOffer> recovery_offer_;
    bool ask_recovery_ = false;
    bool ask_reload_ = false;
    bool changed_on_disk_ = false;
};

}  // namespace phonglab::ui

// One run of `phonglab edit` once its window is open: the editor UI and everything the app keeps
// for it between frames (the renderer and the preview, A/B, thumbnails, the OBJ shown, crash
// recovery, the open file's stamp on disk, the script). run_editor (editor_app.cpp) drives it
// frame by frame, as Dear ImGui's own examples drive their UI:
//
//   wait_for_events; ImGui new frame; build_ui; ImGui::Render; draw_preview;
//   clear the window and draw ImGui's data; take_window_shot; swap; carry_out_commands;
//   finish_frame
//
// Commands run after the frame is shown; their outcome shows in the next one.
#pragma once

#include "app/cli/preset_files.hpp"
#include "app/editor/ab_compare.hpp"
#include "app/editor/disk_watch.hpp"
#include "app/editor/editor_app.hpp"
#include "app/editor/editor_script.hpp"
#include "app/editor/recovery.hpp"
#include "app/editor/render_problem.hpp"
#include "app/editor/thumbnails.hpp"
#include "app/editor/window_input.hpp"
#include "app/editor/window_settings.hpp"
#include "core/geometry/mesh_obj.hpp"
#include "renderer/gl/gpu_timer.hpp"
#include "renderer/gl/loader.hpp"
#include "renderer/gl/offscreen_target.hpp"
#include "renderer/gl/phong_renderer.hpp"
#include "ui/editor.hpp"
#include "ui/recovery.hpp"

#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

struct GLFWwindow;

namespace phonglab {

// What the command line and the files it names start the editor with, read before any window
// opens (nothing opens a window for a bad command line).
struct EditorStart {
    WindowGeometry geometry;
    EditorScript script;
    std::filesystem::path file;  // the preset opened
    bool save_in_place = false;  // whether Save may write over `file` (else it is the origin)
    Scene scene;
    OpenFile open_file;
};

class EditorSession {
public:
    // The window is open and its GL context current and loaded; ImGui is set up.
    EditorSession(const EditOptions& options, EditorStart start, GLFWwindow* window,
                  KeyQueue& keys, const gl::ContextInfo& info);
    EditorSession(const EditorSession&) = delete;
    EditorSession& operator=(const EditorSession&) = delete;

    // Polls the window's events, or sleeps until one comes while nothing is going on; the
    // window's close button becomes the editor's Quit (which asks when there are unsaved changes).
    void wait_for_events();
    // The editor's UI for this frame and the script's next line; between ImGui::NewFrame and
    // ImGui::Render.
    void build_ui();
    // The preview (and A, the diff, the thumbnails) after the UI changed the scene and before
    // the UI is drawn, so an edit shows in the same frame.
    void draw_preview();
    // The script's window-shot, once the UI is drawn into the window's back buffer.
    void take_window_shot(int width, int height);
    // What the frame's UI and script asked for; a quit marks the window to close.
    void carry_out_commands();
    // The open file's changes on disk, the recovery file (left alone when quitting), the
    // window's title, the widget log.
    void finish_frame();
    // After the last frame: the recovery file (removed on a clean exit) and the window settings.
    void shut_down();

    int exit_code() const { return exit_code_; }

private:
    // What one frame's UI and script asked for.
    struct Asked {
        ui::Commands commands;
        bool force_quit = false;
        bool print_accuracy = false;  // measure-accuracy from the script: the metrics to stdout
        std::optional<std::filesystem::path> window_shot;
        std::optional<std::filesystem::path> diff_shot;
        std::optional<EditorScript::Step::Timing> time_preview;
        std::optional<EditorScript::Step::Memory> memory;
    };
    // What the preview was last asked to draw: a draw that failed is not tried again each frame,
    // only once something in it changes.
    struct PreviewRequest {
        Scene scene;
        std::string mesh_key;
        ShaderMode mode;
        bool texture;
        int width, height;
        // Compared in place each frame: no copy of the scene unless a draw fails.
        bool is(const Scene& s, const std::string& key, ShaderMode m, bool t, int w, int h) const {
            return width == w && height == h && mode == m && texture == t && mesh_key == key &&
                   scene == s;
        }
    };

    // editor_session.cpp
    void offer_recovery();
    void sleep_until_something_happens();
    void build_pending_program();
    void take_script_step();
    void watch_the_disk(double now);
    void autosave(double now);
    void show_title_and_widgets();
    void remove_recovery_file();

    // editor_preview.cpp
    void update_texture();
    bool draw_b(int width, int height);
    void record_draw(float cpu_ms);
    void draw_ab(bool b_drawn);
    void draw_thumbnails();

    // editor_commands.cpp
    void load_obj(const std::filesystem::path& path);
    void poll_obj_load();
    void show_obj(const std::filesystem::path& path, ObjLoadResult obj);
    void measure_accuracy();
    void pin_a(const Scene& scene);
    void load_a(const std::filesystem::path& path);
    void clear_a();
    void clear_obj();
    void open_preset(const std::filesystem::path& path, bool reload);
    void apply_material(const std::filesystem::path& path, bool with_lights);
    void open_dropped_png(const std::filesystem::path& path);
    void export_material(const ui::Commands::Export& request);
    void remember_recent(const std::filesystem::path& path);
    void answer_recovery(ui::RecoveryChoice choice);
    void save(const std::filesystem::path& path);
    void save_materials();
    void save_materials_as_presets(const std::filesystem::path& folder);
    void pick(ui::PickRequest request);
    void take_screenshot(const ui::ScreenshotRequest& request);
    OpenFile saved_as(const std::filesystem::path& path) const;
    void save_diff_shot(const std::filesystem::path& path);
    void time_preview(const EditorScript::Step::Timing& timing);
    void sample_memory(const EditorScript::Step::Memory& memory);
    Status refuse_inputs(const std::filesystem::path& out, bool preset_too) const;
    const CustomMesh* custom_mesh() const { return obj_mesh_ ? &*obj_mesh_ : nullptr; }

    std::vector<std::filesystem::path> recent_files_;  // File -> Open Recent, newest first
    const EditOptions& options_;
    GLFWwindow* window_;
    KeyQueue& keys_;
    const bool interactive_;  // no --script: a person at the window
    EditorScript script_;
    WindowGeometry geometry_;
    OpenFile open_file_;
    gl::ContextInfo info_;
    gl::PhongRenderer renderer_;
    gl::OffscreenTarget preview_;
    gl::GpuTimer gpu_timer_;
    Thumbnails thumbnails_;
    ui::Editor editor_;
    std::vector<ui::PresetEntry> presets_;

    // Crash recovery (ui/recovery.hpp, app/editor/recovery.hpp). A file left by a run that did
    // not exit cleanly is offered (a --script run answers with `recovery restore|discard`);
    // until it is answered nothing writes over it or removes it.
    const std::filesystem::path recovery_file_;
    ui::Autosave autosave_;
    std::optional<Recovery> pending_recovery_;
    DiskWatch disk_watch_;  // the open file as it is on disk, to notice another program change it

    ui::FrameStats stats_;
    std::optional<Scene> rendered_scene_;
    std::optional<PreviewRequest> failed_request_;  // the last draw of the preview that threw
    RenderProblem render_problem_;
    std::optional<CustomMesh> obj_mesh_;    // drawn instead of the shape when set
    std::map<std::string, Image> mesh_textures_;  // its materials' textures, by path
    std::vector<MaterialLibrary> obj_libraries_;  // its MTL files, as last read or written
    std::vector<std::size_t> obj_library_of_;     // for each of its materials, its library
    std::unique_ptr<ObjLoadJob> obj_job_;  // the OBJ file loading, if one is
    AbCompare ab_;
    std::string rendered_mesh_key_;
    std::string texture_key_;  // the resolved path of the texture tried last
    std::string title_, rects_written_;
    int frames_to_draw_ = 3;  // ImGui settles hover and layout over a few frames
    bool quitting_ = false;
    int exit_code_ = 0;
    Asked asked_;  // this frame's
};

}  // namespace phonglab

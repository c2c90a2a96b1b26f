#include "app/editor/editor_session.hpp"

#include "app/editor/directory_listing.hpp"
#include "app/editor/recent_files.hpp"

#include "app/fault_injection.hpp"
#include "app/user_dirs.hpp"
#include "core/support/atomic_file.hpp"
#include "ui/item_log.hpp"

#include <GLFW/glfw3.h>
#include <imgui.h>

#include <algorithm>
#include <cstdint>
#include <ctime>
#include <iostream>
#include <system_error>
#include <utility>

namespace phonglab {
namespace {

// How long the editor waits with nothing happening before it builds a pending program.
constexpr double kSpecialiseAfterIdleSeconds = 0.25;

// "mine.json (/home/me/...)", for the recovery question.
std::string recovery_target(const Recovery& r) {
    if (r.file) return r.file->filename().string() + " (" + r.file->string() + ")";
    if (r.origin) return r.origin->filename().string() + " (read-only, Save asks where)";
    return "an untitled preset";
}

}  // namespace

EditorSession::EditorSession(const EditOptions& options, EditorStart start, GLFWwindow* window,
                             KeyQueue& keys, const gl::ContextInfo& info)
    : options_(options),
      window_(window),
      keys_(keys),
      interactive_(options.script.empty()),
      script_(std::move(start.script)),
      geometry_(start.geometry),
      open_file_(std::move(start.open_file)),
      info_(info),
      preview_(1, 1),
      editor_(start.scene, start.save_in_place ? std::optional(start.file) : std::nullopt,
              user_preset_dir()),
      recovery_file_(recovery_path()),
      disk_watch_(editor_.file(), glfwGetTime()) {
    inject_faults_from_environment(renderer_);
    // Interactive use defers building a new feature set's program to an idle moment; a
    // script (tests, batch) wants each frame drawn by the scene's own program.
    renderer_.set_defer_specialisation(interactive_);
    // And keeps a specialised program only if it measures faster than the generic one here.
    renderer_.set_speed_check(interactive_);
    if (!start.save_in_place) editor_.set_origin(start.file);
    editor_.set_layout_splits(geometry_.layout);
    editor_.set_directory_lister(&list_directory);
    recent_files_ = load_recent_files(config_dir() / "recent.json");
    editor_.set_recent_files(recent_files_);
    editor_.set_same_as_saved(
        [this](const Scene& a, const Scene& b) { return same_when_saved(open_file_, a, b); });
    std::error_code ec;
    std::filesystem::create_directories(user_preset_dir(), ec);
    presets_ = list_presets(library_dir(), user_preset_dir());
    offer_recovery();
    stats_.gl_renderer = info_.renderer;
    stats_.gl_version = info_.version;
}

void EditorSession::offer_recovery() {
    Result<std::optional<Recovery>> found = read_recovery(recovery_file_);
    if (!found) {
        // A recovery file that cannot be read (damaged, a FIFO, too big) is left exactly as it
        // is: never written over, never removed at exit. This run keeps no recovery file.
        editor_.info(found.error().message +
                     "; left as it is, and this run keeps no recovery file");
        autosave_.hold(true);
    } else if (const std::optional<Recovery>& recovery = *found) {
        pending_recovery_ = *recovery;
        editor_.offer_recovery({recovery_target(*recovery), format_local_time(recovery->time)},
                               interactive_);
        autosave_.hold(true);
    }
}

void EditorSession::wait_for_events() {
    const bool busy = !script_.finished() || frames_to_draw_ > 0 || editor_.wants_frame() || keys_.pending();
    if (busy) {
        glfwPollEvents();
    } else {
        sleep_until_something_happens();
        frames_to_draw_ = 3;
    }
    if (frames_to_draw_ > 0) --frames_to_draw_;
    if (glfwWindowShouldClose(window_)) {
        glfwSetWindowShouldClose(window_, GLFW_FALSE);
        editor_.request_quit();
        frames_to_draw_ = 3;
    }
}

// An idle editor uses no CPU. A text field being edited wakes twice a second for the cursor
// blink.
void EditorSession::sleep_until_something_happens() {
    if (obj_job_) {
        // An OBJ file is loading: a frame now and then, for its progress.
        glfwWaitEventsTimeout(0.1);
    } else if (renderer_.has_pending()) {
        // A new feature set was drawn by the generic program: build its own program once
        // nothing has happened for a moment, where the stall cannot be seen.
        const double start = glfwGetTime();
        glfwWaitEventsTimeout(kSpecialiseAfterIdleSeconds);
        if (glfwGetTime() - start >= 0.95 * kSpecialiseAfterIdleSeconds) build_pending_program();
    } else {
        // Unsaved changes not yet in the recovery file: wake when the autosave is due.
        std::optional<double> timeout =
            autosave_.wake_in(editor_.scene(), editor_.dirty(), glfwGetTime());
        if (ImGui::GetIO().WantTextInput) timeout = std::min(timeout.value_or(0.5), 0.5);
        if (timeout) {
            glfwWaitEventsTimeout(std::max(*timeout, 0.01));
        } else {
            glfwWaitEvents();
        }
    }
}

void EditorSession::build_pending_program() {
    try {
        renderer_.build_pending();
        // The speed check of a program drawn already waits for now too.
        renderer_.check_pending(editor_.scene(), preview_, custom_mesh());
    } catch (const gl::GlError& e) {
        // The feature set stays on the generic program, which drew it.
        render_problem_.report(editor_, e.what());
    }
    rendered_scene_.reset();
}

void EditorSession::build_ui() {
    const ui::PreviewFrame preview_frame{ui::texture_id(preview_.colour_texture()),
                                         preview_.width(), preview_.height()};
    for (const KeyQueue::Press& press : keys_.presses) {
        editor_.key_pressed(press.key, press.ctrl, press.shift);
    }
    keys_.presses.clear();
    if (!keys_.dropped.empty()) {
        editor_.drop(std::vector<std::filesystem::path>(keys_.dropped.begin(), keys_.dropped.end()));
        keys_.dropped.clear();
    }
    asked_ = Asked{};
    asked_.commands =
        editor_.frame(preview_frame, stats_, presets_, ab_.a_frame(), ab_.diff_frame());
    if (!script_.finished()) take_script_step();
}

void EditorSession::take_script_step() {
    EditorScript::Step step = script_.step(editor_);
    ui::Commands& commands = asked_.commands;
    if (step.error) {
        std::cerr << "phonglab edit: " << step.error->message << '\n';
        exit_code_ = 2;
        asked_.force_quit = true;
    }
    if (step.commands.save) commands.save = step.commands.save;
    commands.save_materials |= step.commands.save_materials;
    if (step.commands.materials_to_folder) commands.materials_to_folder = step.commands.materials_to_folder;
    if (step.commands.pick) commands.pick = step.commands.pick;
    if (step.commands.load_obj) commands.load_obj = step.commands.load_obj;
    if (step.commands.load_a) commands.load_a = step.commands.load_a;
    if (step.commands.export_material) commands.export_material = step.commands.export_material;
    if (step.window_size) {
        glfwSetWindowSize(window_, step.window_size->first, step.window_size->second);
        frames_to_draw_ = 3;
    }
    commands.clear_a |= step.commands.clear_a;
    if (step.commands.measure_accuracy) {
        commands.measure_accuracy = true;
        asked_.print_accuracy = true;
    }
    asked_.diff_shot = step.diff_shot;
    if (step.commands.screenshot) commands.screenshot = step.commands.screenshot;
    asked_.force_quit |= step.force_quit;
    asked_.window_shot = step.window_shot;
    asked_.time_preview = step.time_preview;
    asked_.memory = step.memory;
}

void EditorSession::finish_frame() {
    const double now = glfwGetTime();
    watch_the_disk(now);
    if (!quitting_) autosave(now);
    show_title_and_widgets();
}

// The open file changed on disk? On focus and every couple of seconds while awake.
void EditorSession::watch_the_disk(double now) {
    if (disk_watch_.changed(editor_.file(), keys_.focus_gained, now)) {
        editor_.file_changed_on_disk();
        frames_to_draw_ = 3;
    }
    keys_.focus_gained = false;
}

// The recovery file follows the unsaved state (ui/recovery.hpp says when).
void EditorSession::autosave(double now) {
    switch (autosave_.decide(editor_.scene(), editor_.dirty(), editor_.edits(), now)) {
        case ui::AutosaveAction::None: break;
        case ui::AutosaveAction::Write: {
            const Recovery recovery{editor_.scene(), editor_.file(), editor_.origin(), open_file_,
                                    true, std::int64_t(std::time(nullptr))};
            const Status written = write_recovery(recovery_file_, recovery);
            autosave_.wrote(editor_.scene(), editor_.edits(), now, written.ok());
            // info(), not failed(): that would cancel a dialog.
            if (!written) editor_.info(written.error().message);
            break;
        }
        case ui::AutosaveAction::Remove:
            remove_recovery_file();
            autosave_.removed();
            break;
    }
}

void EditorSession::show_title_and_widgets() {
    if (const std::string t = editor_.title(); t != title_) {
        glfwSetWindowTitle(window_, t.c_str());
        title_ = t;
    }
    if (!options_.widget_rects.empty()) {
        const std::string text = ui::ItemLog::instance().to_text();
        if (text != rects_written_) {
            (void)write_file_atomically(options_.widget_rects, text);
            rects_written_ = text;
        }
    }
}

void EditorSession::shut_down() {
    // A clean exit (saved, or unsaved changes discarded) leaves nothing to recover; a recovery
    // file still waiting for an answer is kept.
    if (!autosave_.held()) remove_recovery_file();
    glfwGetWindowSize(window_, &geometry_.width, &geometry_.height);
    geometry_.quality = editor_.scene().quality;
    geometry_.layout = editor_.layout_splits();
    save_geometry(config_dir() / "window.json", geometry_);
}

void EditorSession::remove_recovery_file() {
    std::error_code ec;
    std::filesystem::remove(recovery_file_, ec);
}

}  // namespace phonglab

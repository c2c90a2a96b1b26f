#include "app/editor/editor_app.hpp"

#include "app/editor/ab_compare.hpp"
#include "app/editor/editor_script.hpp"
#include "app/fault_injection.hpp"
#include "app/cli/preset_files.hpp"
#include "app/editor/recovery.hpp"
#include "app/sanitizer_support.hpp"
#include "presets/preset_io.hpp"
#include "presets/shot_metadata.hpp"
#include "app/user_dirs.hpp"
#include "core/support/atomic_file.hpp"
#include "renderer/gl/debug.hpp"
#include "core/scene/params.hpp"
#include "renderer/gl/gpu_timer.hpp"
#include "renderer/gl/loader.hpp"
#include "renderer/gl/offscreen_target.hpp"
#include "core/support/file_read.hpp"
#include "renderer/gl/phong_renderer.hpp"
#include "core/imaging/image_file.hpp"
#include "renderer/shader_features.hpp"
#include "core/geometry/mesh_obj.hpp"
#include "core/imaging/png_io.hpp"
#include "ui/editor.hpp"
#include "ui/item_log.hpp"
#include "ui/recovery.hpp"

#include <CLI/CLI.hpp>
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>

namespace phonglab {
namespace {

// How long the editor waits with nothing happening before it builds a pending program.
constexpr double kSpecialiseAfterIdleSeconds = 0.25;
// How often an awake editor looks whether the open file changed on disk (and on every focus).
constexpr double kDiskCheckSeconds = 2.0;

static_assert(ui::keys::kF12 == GLFW_KEY_F12 && ui::keys::kEscape == GLFW_KEY_ESCAPE &&
              ui::keys::kEnter == GLFW_KEY_ENTER && GLFW_KEY_S == 'S' && GLFW_KEY_Z == 'Z');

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
        return width == w && height == h && mode == m && texture == t && mesh_key == key && scene == s;
    }
};

// A GL failure of the preview (a program that does not build, a framebuffer or texture GL
// refuses): the whole message (for a shader, the driver's log with the generated source lines)
// on stderr, and one line of it in the status bar, once per distinct message.
class RenderProblem {
public:
    void report(ui::Editor& editor, const std::string& message) {
        if (message == last_) return;
        last_ = message;
        std::cerr << "phonglab edit: " << message << '\n';
        editor.failed(gist(message) + " (the preview keeps its last picture; the whole message is on stderr)");
    }
    void clear() { last_.clear(); }

private:
    // The first line, and for a driver's log its first error (without the stage's name).
    static std::string gist(const std::string& message) {
        std::istringstream in(message);
        std::string out, line;
        std::getline(in, out);
        while (std::getline(in, line)) {
            if (line.find("error") == std::string::npos) continue;
            const std::size_t named = line.find(": ");
            out += ": " + (named == std::string::npos ? line : line.substr(named + 2));
            break;
        }
        return out;
    }
    std::string last_;
};

const std::string kNoMesh;  // the mesh key of the built-in shapes

std::string g_glfw_error;
void on_glfw_error(int code, const char* description) {
    g_glfw_error = std::string(description) + " (GLFW error 0x" + std::to_string(code) + ")";
}

// Key presses as GLFW reports them, for the editor's shortcuts (see Editor::key_pressed).
struct KeyQueue {
    struct Press {
        int key;
        bool ctrl, shift;
    };
    std::vector<Press> presses;
    bool focus_gained = false;  // the window got the focus back: look at the open file
};

void on_focus(GLFWwindow* window, int focused) {
    auto* queue = static_cast<KeyQueue*>(glfwGetWindowUserPointer(window));
    if (queue && focused) queue->focus_gained = true;
}

// "mine.json (/home/me/...)", for the recovery question.
std::string recovery_target(const Recovery& r) {
    if (r.file) return r.file->filename().string() + " (" + r.file->string() + ")";
    if (r.origin) return r.origin->filename().string() + " (read-only, Save asks where)";
    return "an untitled preset";
}

void on_key(GLFWwindow* window, int key, int, int action, int mods) {
    if (action != GLFW_PRESS) return;
    auto* queue = static_cast<KeyQueue*>(glfwGetWindowUserPointer(window));
    if (queue) queue->presses.push_back({key, (mods & GLFW_MOD_CONTROL) != 0, (mods & GLFW_MOD_SHIFT) != 0});
}

// What the editor remembers between runs (besides ImGui's panel layout): the window's size
// and the quality mode last used.
struct WindowGeometry {
    int width = 1280;
    int height = 800;
    std::optional<Quality> quality;
};

WindowGeometry load_geometry(const std::filesystem::path& file) {
    WindowGeometry g;
    const FileBytes text = read_regular_file(file, std::uintmax_t{1} << 20, "window settings");
    if (!text.bytes) return g;
    try {
        const auto json = nlohmann::json::parse(*text.bytes);
        g.width = std::clamp(json.value("width", g.width), 320, 8192);
        g.height = std::clamp(json.value("height", g.height), 240, 8192);
        if (const auto q = json.find("quality"); q != json.end() && q->is_object()) {
            Quality quality;
            if (!parse_frequency(q->value("shading", std::string("fragment")), quality.frequency) ||
                !parse_specular(q->value("specular", std::string("phong")), quality.specular)) {
                return g;
            }
            quality.auto_tessellation = q->value("auto_tessellation", false);
            quality.exact_sphere = q->value("exact_sphere", false);
            const int msaa = q->value("msaa", 1);
            quality.msaa = msaa == 4 || msaa == 8 ? msaa : 1;
            quality.float_target = q->value("float_target", false);
            g.quality = quality;
        }
    } catch (const nlohmann::json::exception&) {
        // A damaged settings file is not worth a word: the defaults do.
    }
    return g;
}

void save_geometry(const std::filesystem::path& file, const WindowGeometry& g) {
    std::error_code ec;
    std::filesystem::create_directories(file.parent_path(), ec);
    // A settings file that cannot be written costs only the remembered size: no message.
    nlohmann::json json{{"width", g.width}, {"height", g.height}};
    if (g.quality) {
        json["quality"] = {{"shading", std::string(to_string(g.quality->frequency))},
                           {"specular", std::string(to_string(g.quality->specular))},
                           {"auto_tessellation", g.quality->auto_tessellation},
                           {"exact_sphere", g.quality->exact_sphere},
                           {"msaa", g.quality->msaa},
                           {"float_target", g.quality->float_target}};
    }
    (void)write_file_atomically(file, json.dump(2) + "\n");
}

bool parse_window_size(const std::string& text, WindowGeometry& g) {
    const auto size = parse_image_size(text, 240, kMaxImageSide);
    if (!size || size->first < 320) return false;
    std::tie(g.width, g.height) = *size;
    return true;
}


// The window's back buffer, top row first.
Image read_window(int width, int height) {
    Image image(width, height);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    glReadBuffer(GL_BACK);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    std::vector<std::uint8_t> rows(image.pixels.size());
    glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, rows.data());
    const std::size_t row = std::size_t(width) * 4;
    for (int y = 0; y < height; ++y) {
        std::copy_n(rows.begin() + std::ptrdiff_t(std::size_t(height - 1 - y) * row), row,
                    image.pixels.begin() + std::ptrdiff_t(std::size_t(y) * row));
    }
    for (std::size_t i = 3; i < image.pixels.size(); i += 4) image.pixels[i] = 255;
    return image;
}

// Wall time of drawing the scene into a WxH target and waiting for it (glFinish), median of n.
double median_draw_ms(gl::PhongRenderer& renderer, const Scene& scene, int width, int height, int n,
                      const CustomMesh* custom) {
    const gl::OffscreenTarget target(width, height);
    renderer.render(scene, target, custom);  // warm-up: mesh upload, first-use compilation
    glFinish();
    std::vector<double> times;
    for (int i = 0; i < n; ++i) {
        const auto start = std::chrono::steady_clock::now();
        renderer.render(scene, target, custom);
        glFinish();
        times.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
    }
    std::nth_element(times.begin(), times.begin() + std::ptrdiff_t(times.size() / 2), times.end());
    return times[times.size() / 2];
}


// Thumbnails of the browser's presets, rendered a few per frame so start-up stays quick.
class Thumbnails {
public:
    static constexpr int kSize = 64;
    ImTextureID get(const std::filesystem::path& path) const {
        auto it = targets_.find(path);
        return it == targets_.end() ? nullptr : ui::texture_id(it->second->colour_texture());
    }
    // Renders at most `budget` missing thumbnails; returns whether any are still missing. A
    // thumbnail GL fails to draw stays blank (it is not tried again) and says why in `problem`.
    bool render_missing(std::vector<ui::PresetEntry>& entries, gl::PhongRenderer& renderer, int budget,
                        std::string& problem) {
        bool missing = false;
        for (ui::PresetEntry& entry : entries) {
            if (entry.thumbnail) continue;
            if (auto it = targets_.find(entry.path); it != targets_.end()) {
                entry.thumbnail = ui::texture_id(it->second->colour_texture());
                continue;
            }
            if (budget-- <= 0) {
                missing = true;
                continue;
            }
            Scene scene;
            PresetResult result = load_preset(entry.path);
            if (auto* preset = std::get_if<Preset>(&result)) scene = preset->scene;
            scene.shape = Shape::Sphere;
            scene.camera = Camera{};
            auto target = std::make_unique<gl::OffscreenTarget>(kSize, kSize);
            try {
                renderer.render(scene, *target);
            } catch (const gl::GlError& e) {
                problem = e.what();
                target->bind();
                glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
                glClear(GL_COLOR_BUFFER_BIT);
                glBindFramebuffer(GL_FRAMEBUFFER, 0);
            }
            entry.thumbnail = ui::texture_id(target->colour_texture());
            targets_[entry.path] = std::move(target);
        }
        return missing;
    }

    // A file that changed: its thumbnail is made again.
    void forget(const std::filesystem::path& path) { targets_.erase(path); }

private:
    std::map<std::filesystem::path, std::unique_ptr<gl::OffscreenTarget>> targets_;
};

}  // namespace

CLI::App* add_edit_command(CLI::App& app, EditOptions& options) {
    CLI::App* edit = app.add_subcommand("edit", "Open the live material/light editor window");
    edit->add_option("preset", options.preset, "Preset file (.json) to open");
    edit->add_option("--script", options.script,
                     "Drive the editor from a script, one command per frame (see README)");
    edit->add_option("--widget-rects", options.widget_rects,
                     "Write each widget's window rectangle to FILE (for X-input tests)");
    edit->add_option("--window", options.window_size, "Window size WxH (default: as last time)");
    return edit;
}

int run_editor(const EditOptions& options) {
    // Arguments first: nothing opens a window for a bad command line.
    WindowGeometry geometry = load_geometry(config_dir() / "window.json");
    if (!options.window_size.empty() && !parse_window_size(options.window_size, geometry)) {
        std::cerr << "phonglab edit: --window: expected WxH from 320x240 to 8192x8192, got \""
                  << options.window_size << "\"\n";
        return 2;
    }
    EditorScript script;
    if (!options.script.empty()) {
        if (auto problem = script.load(options.script)) {
            std::cerr << "phonglab edit: " << *problem << '\n';
            return 2;
        }
    }
    const std::filesystem::path start_file =
        options.preset.empty() ? library_dir() / "default.json" : std::filesystem::path(options.preset);
    Scene start_scene;
    OpenFile open_file;
    {
        PresetResult result = load_scene_file(start_file);
        if (auto* error = std::get_if<PresetError>(&result)) {
            std::cerr << "phonglab edit: " << error->message << '\n';
            return 2;
        }
        const Preset& preset = std::get<Preset>(result);
        start_scene = preset.scene;
        open_file = {preset.name, preset.sections};
        // The mode last used, unless the file says which it wants.
        if (geometry.quality && !preset.sections.view) start_scene.quality = *geometry.quality;
    }

    const char* display = std::getenv("DISPLAY");
    const char* wayland = std::getenv("WAYLAND_DISPLAY");
    if ((!display || !*display) && (!wayland || !*wayland)) {
        std::cerr << "phonglab edit: no display: neither DISPLAY nor WAYLAND_DISPLAY is set. "
                     "Run it on a desktop (or under Xvfb), or render headless with "
                     "`phonglab render`.\n";
        return 1;
    }
    glfwSetErrorCallback(on_glfw_error);
    if (!glfwInit()) {
        std::cerr << "phonglab edit: cannot open the display " << (display ? display : "")
                  << ": " << g_glfw_error << '\n';
        return 1;
    }
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    GLFWwindow* window = glfwCreateWindow(geometry.width, geometry.height, "phonglab", nullptr, nullptr);
    if (!window) {
        std::cerr << "phonglab edit: cannot create an OpenGL 3.3 core window: " << g_glfw_error << '\n';
        glfwTerminate();
        return 1;
    }
    glfwMakeContextCurrent(window);
    glfwSwapInterval(1);
    KeyQueue key_queue;
    glfwSetWindowUserPointer(window, &key_queue);
    glfwSetKeyCallback(window, on_key);  // before ImGui's backend, which chains to it
    glfwSetWindowFocusCallback(window, on_focus);

    int exit_code = 0;
    {
        gl::ContextInfo info;
        try {
            info = gl::load_gl(&glfwGetProcAddress);
            gl::enable_debug_output();
            keep_gl_drivers_loaded_for_leak_reports();
        } catch (const gl::GlError& e) {
            std::cerr << "phonglab edit: " << e.what() << '\n';
            glfwDestroyWindow(window);
            glfwTerminate();
            return 1;
        }

        IMGUI_CHECKVERSION();
        ImGui::CreateContext();
        ImGuiIO& io = ImGui::GetIO();
        std::error_code ec;
        std::filesystem::create_directories(config_dir(), ec);
        const std::string ini_path = (config_dir() / "imgui.ini").string();
        io.IniFilename = ini_path.c_str();
        ImGui::StyleColorsDark();
        ImGui_ImplGlfw_InitForOpenGL(window, true);
        ImGui_ImplOpenGL3_Init("#version 330 core");
        ui::ItemLog::instance().enable(!options.widget_rects.empty());

        gl::PhongRenderer renderer;
        inject_faults_from_environment(renderer);
        // Interactive use defers building a new feature set's program to an idle moment; a
        // script (tests, batch) wants each frame drawn by the scene's own program.
        renderer.set_defer_specialisation(options.script.empty());
        // And keeps a specialised program only if it measures faster than the generic one here.
        renderer.set_speed_check(options.script.empty());
        gl::OffscreenTarget preview(1, 1);
        gl::GpuTimer gpu_timer;
        Thumbnails thumbnails;
        const bool start_in_place = can_save_in_place(start_file);
        ui::Editor editor(start_scene, start_in_place ? std::optional(start_file) : std::nullopt, user_preset_dir());
        if (!start_in_place) editor.set_origin(start_file);
        editor.set_same_as_saved([&open_file](const Scene& a, const Scene& b) { return same_when_saved(open_file, a, b); });
        std::filesystem::create_directories(user_preset_dir(), ec);
        std::vector<ui::PresetEntry> presets = list_presets(library_dir(), user_preset_dir());

        // Crash recovery (ui/recovery.hpp, app/editor/recovery.hpp). A file left by a run that did not
        // exit cleanly is offered (a --script run answers with `recovery restore|discard`); until
        // it is answered nothing writes over it or removes it.
        const std::filesystem::path recovery_file = recovery_path();
        ui::Autosave autosave;
        std::optional<Recovery> pending_recovery;
        if (auto found = read_recovery(recovery_file)) {
            if (auto* recovery = std::get_if<Recovery>(&*found)) {
                pending_recovery = *recovery;
                editor.offer_recovery({recovery_target(*recovery), format_local_time(recovery->time)},
                                      options.script.empty());
                autosave.hold(true);
            } else {
                // A recovery file that cannot be read (damaged, a FIFO, too big) is left exactly as
                // it is: never written over, never removed at exit. This run keeps no recovery.
                editor.info(std::get<std::string>(*found) + "; left as it is, and this run keeps no recovery file");
                autosave.hold(true);
            }
        }
        // The open file as it is on disk, to notice another program changing it.
        std::optional<std::filesystem::path> stamped = editor.file();
        FileStamp disk_stamp = stamped ? stamp_file(*stamped) : FileStamp{};
        const auto restamp = [&] {
            stamped = editor.file();
            disk_stamp = stamped ? stamp_file(*stamped) : FileStamp{};
        };
        double last_disk_check = glfwGetTime();

        ui::FrameStats stats;
        stats.gl_renderer = info.renderer;
        stats.gl_version = info.version;
        std::optional<Scene> rendered_scene;
        std::optional<PreviewRequest> failed_request;  // the last draw of the preview that threw
        RenderProblem render_problem;
        std::optional<CustomMesh> obj_mesh;  // drawn instead of the shape when set
        std::unique_ptr<ObjLoadJob> obj_job;  // the OBJ file loading, if one is
        AbCompare ab;
        std::string rendered_mesh_key;
        std::string texture_key;  // the resolved path of the texture tried last
        // No file the editor writes may replace one it reads: the open preset (but for Save), the
        // texture, the OBJ shown. Throws PngError naming both; nothing is written then.
        const auto refuse_inputs = [&](const std::filesystem::path& out, bool preset_too) {
            const std::filesystem::path inputs[] = {std::filesystem::path(texture_key),
                                                    editor.obj().value_or(std::filesystem::path()),
                                                    preset_too ? editor.file().value_or(std::filesystem::path())
                                                               : std::filesystem::path()};
            if (const auto input = replaced_input(out, inputs)) {
                throw PngError(out.string() + ": is " + input->string() +
                               ", which the editor reads; write elsewhere (nothing was written)");
            }
        };
        std::string title, rects_written;
        int frames_to_draw = 3;  // ImGui settles hover and layout over a few frames
        bool running = true;

        while (running) {
            const bool busy = !script.finished() || frames_to_draw > 0 || editor.wants_frame();
            if (busy) {
                glfwPollEvents();
            } else {
                // Sleep until something happens: an idle editor uses no CPU. A text field being
                // edited wakes twice a second for the cursor blink.
                if (obj_job) {
                    // An OBJ file is loading: a frame now and then, for its progress.
                    glfwWaitEventsTimeout(0.1);
                } else if (renderer.has_pending()) {
                    // A new feature set was drawn by the generic program: build its own program
                    // once nothing has happened for a moment, where the stall cannot be seen.
                    const double start = glfwGetTime();
                    glfwWaitEventsTimeout(kSpecialiseAfterIdleSeconds);
                    if (glfwGetTime() - start >= 0.95 * kSpecialiseAfterIdleSeconds) {
                        try {
                            renderer.build_pending();
                            // The speed check of a program drawn already waits for now too.
                            renderer.check_pending(editor.scene(), preview, obj_mesh ? &*obj_mesh : nullptr);
                        } catch (const gl::GlError& e) {
                            // The feature set stays on the generic program, which drew it.
                            render_problem.report(editor, e.what());
                        }
                        rendered_scene.reset();
                    }
                } else {
                    // Unsaved changes not yet in the recovery file: wake when the autosave is due.
                    std::optional<double> timeout = autosave.wake_in(editor.scene(), editor.dirty(), glfwGetTime());
                    if (io.WantTextInput) timeout = std::min(timeout.value_or(0.5), 0.5);
                    if (timeout) {
                        glfwWaitEventsTimeout(std::max(*timeout, 0.01));
                    } else {
                        glfwWaitEvents();
                    }
                }
                frames_to_draw = 3;
            }
            if (frames_to_draw > 0) --frames_to_draw;
            if (glfwWindowShouldClose(window)) {
                glfwSetWindowShouldClose(window, GLFW_FALSE);
                editor.request_quit();
                frames_to_draw = 3;
            }

            ImGui_ImplOpenGL3_NewFrame();
            ImGui_ImplGlfw_NewFrame();
            ImGui::NewFrame();
            const ui::PreviewFrame preview_frame{ui::texture_id(preview.colour_texture()), preview.width(),
                                                 preview.height()};
            for (const KeyQueue::Press& press : key_queue.presses) {
                editor.key_pressed(press.key, press.ctrl, press.shift);
            }
            key_queue.presses.clear();
            ui::Commands commands = editor.frame(preview_frame, stats, presets, ab.a_frame(), ab.diff_frame());
            bool force_quit = false;
            std::optional<std::filesystem::path> window_shot;
            std::optional<EditorScript::Step::Timing> time_preview;
            std::optional<EditorScript::Step::Memory> memory;
            std::optional<std::filesystem::path> diff_shot;
            bool print_accuracy = false;
            if (!script.finished()) {
                EditorScript::Step step = script.step(editor);
                if (step.error) {
                    std::cerr << "phonglab edit: " << *step.error << '\n';
                    exit_code = 2;
                    force_quit = true;
                }
                if (step.commands.save) commands.save = step.commands.save;
                if (step.commands.load_obj) commands.load_obj = step.commands.load_obj;
                if (step.commands.load_a) commands.load_a = step.commands.load_a;
                commands.clear_a |= step.commands.clear_a;
                if (step.commands.measure_accuracy) {
                    commands.measure_accuracy = true;
                    print_accuracy = true;
                }
                diff_shot = step.diff_shot;
                if (step.commands.screenshot) commands.screenshot = step.commands.screenshot;
                force_quit |= step.force_quit;
                window_shot = step.window_shot;
                time_preview = step.time_preview;
                memory = step.memory;
            }
            ImGui::Render();

            // The preview is drawn after the UI changed the scene and before the UI is drawn,
            // so an edit shows in the same frame.
            // The diffuse texture the material names, loaded when it changes (resolved against
            // the preset's folder). A file that does not load says why; the preview keeps the
            // plain colour (the renderer draws no texture it does not hold).
            {
                const std::string& named = editor.scene().material.diffuse_texture;
                const std::string resolved =
                    named.empty() ? std::string()
                                  : resolve_texture_path(editor.file().value_or(std::filesystem::current_path() / "new.json"),
                                                         named)
                                        .string();
                if (resolved != texture_key) {
                    texture_key = resolved;
                    renderer.set_diffuse_texture(nullptr, "");
                    if (!resolved.empty()) {
                        const Result<Image> loaded = load_image_file(resolved);
                        if (loaded) {
                            try {
                                renderer.set_diffuse_texture(&*loaded, resolved);
                            } catch (const gl::GlError& e) {
                                editor.failed(e.what());
                            }
                        } else {
                            editor.failed(loaded.error().message);
                        }
                    }
                    rendered_scene.reset();
                }
            }
            const ShaderMode mode = editor.generic_shader() ? ShaderMode::Generic : ShaderMode::Specialised;
            if (mode != renderer.shader_mode()) {
                renderer.set_shader_mode(mode);
                rendered_scene.reset();
            }
            ui::PreviewResult wanted = editor.preview_result();
            if (const auto size = ab.picture_size()) std::tie(wanted.wanted_width, wanted.wanted_height) = *size;
            bool b_drawn = false;
            const std::string& mesh_key = obj_mesh ? obj_mesh->key : kNoMesh;
            const bool failed_before =
                failed_request && failed_request->is(editor.scene(), mesh_key, renderer.shader_mode(),
                                                     renderer.has_diffuse_texture(), wanted.wanted_width,
                                                     wanted.wanted_height);
            if (wanted.wanted_width > 0 && !failed_before &&
                (!rendered_scene || !(*rendered_scene == editor.scene()) ||
                 rendered_mesh_key != mesh_key ||
                 wanted.wanted_width != preview.width() || wanted.wanted_height != preview.height())) {
                try {
                    preview.resize(wanted.wanted_width, wanted.wanted_height);
                    const auto start = std::chrono::steady_clock::now();
                    gpu_timer.begin();
                    renderer.render(editor.scene(), preview, obj_mesh ? &*obj_mesh : nullptr);
                    gpu_timer.end();
                    const std::chrono::duration<float, std::milli> cpu = std::chrono::steady_clock::now() - start;
                    stats.push(stats.cpu_ms, cpu.count());
                    stats.triangles = renderer.triangle_count();
                    // The program drawn: the scene's feature set (what the specialised shader holds).
                    stats.shading_mode = describe(shader_features(editor.scene(), renderer.shader_mode()));
                    // First, where a narrow panel does not cut it off.
                    if (renderer.last_draw_was_slower_fallback()) stats.shading_mode.insert(0, "generic, measured faster: ");
                    stats.preview_width = preview.width();
                    stats.preview_height = preview.height();
                    rendered_scene = editor.scene();
                    rendered_mesh_key = mesh_key;
                    frames_to_draw = std::max(frames_to_draw, 1);
                    b_drawn = true;
                    failed_request.reset();
                    render_problem.clear();
                } catch (const gl::GlError& e) {
                    // The preview keeps the last picture drawn (a draw that throws has not
                    // touched it); the same request is not tried again until something changes.
                    failed_request = PreviewRequest{editor.scene(), mesh_key, renderer.shader_mode(),
                                                    renderer.has_diffuse_texture(), wanted.wanted_width,
                                                    wanted.wanted_height};
                    render_problem.report(editor, e.what());
                    frames_to_draw = std::max(frames_to_draw, 1);
                }
            }
            try {
                if (ab.update(renderer, editor.scene(), preview, editor.compare_mode(),
                              obj_mesh ? &*obj_mesh : nullptr, b_drawn)) {
                    editor.diff_metrics(ab.metrics());
                    frames_to_draw = std::max(frames_to_draw, 1);
                }
            } catch (const gl::GlError& e) {
                render_problem.report(editor, e.what());
            }
            if (auto gpu = gpu_timer.poll_ms()) stats.push(stats.gpu_ms, float(*gpu));
            {
                std::string thumbnail_problem;
                if (thumbnails.render_missing(presets, renderer, 2, thumbnail_problem)) {
                    frames_to_draw = std::max(frames_to_draw, 1);
                }
                if (!thumbnail_problem.empty()) render_problem.report(editor, thumbnail_problem);
            }

            int fb_width = 0, fb_height = 0;
            glfwGetFramebufferSize(window, &fb_width, &fb_height);
            glBindFramebuffer(GL_FRAMEBUFFER, 0);
            glViewport(0, 0, fb_width, fb_height);
            glClearColor(0.1f, 0.1f, 0.11f, 1.0f);
            glClear(GL_COLOR_BUFFER_BIT);
            ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
            if (window_shot) {
                try {
                    refuse_inputs(*window_shot, true);
                    const Status written = write_png(*window_shot, read_window(fb_width, fb_height));
                    if (!written) throw PngError(written.error().message);
                } catch (const std::exception& e) {
                    editor.failed(e.what());
                }
            }
            glfwSwapBuffers(window);

            // Commands run after the frame is shown; their outcome shows in the next one.
            // An OBJ file loads on a thread of its own (a script's, at once, so that its next
            // line sees it); the frames go on, showing how far it has got, and it shows when done.
            const auto show_obj = [&](const std::filesystem::path& path, ObjLoadResult obj) {
                if (!obj.mesh) {
                    editor.failed(obj.error);  // the preview keeps what it showed
                    return;
                }
                std::error_code time_ec;
                const auto stamp = std::filesystem::last_write_time(path, time_ec);
                obj_mesh = CustomMesh{path.string() + "@" + std::to_string(stamp.time_since_epoch().count()),
                                      std::move(*obj.mesh)};
                editor.obj_shown(path);
                editor.info("showing " + path.string() + (obj.warnings.empty() ? "" : " (" + obj.warnings.front() + ")"));
                frames_to_draw = std::max(frames_to_draw, 3);
            };
            if (commands.load_obj) {
                if (obj_job) {
                    editor.failed("still loading " + obj_job->path().string() + ": one OBJ file at a time");
                } else if (!options.script.empty()) {
                    show_obj(*commands.load_obj, load_obj(*commands.load_obj));
                } else {
                    obj_job = std::make_unique<ObjLoadJob>(*commands.load_obj);
                }
            }
            if (obj_job) {
                if (std::optional<ObjLoadResult> loaded = obj_job->poll()) {
                    const std::filesystem::path path = obj_job->path();
                    obj_job.reset();
                    show_obj(path, std::move(*loaded));
                } else {
                    char percent[16];
                    std::snprintf(percent, sizeof percent, "%.0f%%", 100.0 * obj_job->progress());
                    editor.info("loading " + obj_job->path().string() + ": " + percent);
                }
            }
            if (commands.started_new) open_file = OpenFile{};
            if (commands.measure_accuracy) {
                try {
                    const std::string text = ab.measure_accuracy(editor.scene(), preview);
                    editor.accuracy_result(text, ab.accuracy_frame());
                    if (print_accuracy) std::cout << "measure-accuracy: " << text << std::endl;
                } catch (const gl::GlError& e) {
                    editor.failed(e.what());
                }
            }
            if (commands.pin_a) {
                ab.pin(*commands.pin_a);
                editor.a_is(ui::ASource::Pinned, "pinned " + editor.title());
            }
            if (commands.load_a) {
                if (auto problem = ab.load_picture(*commands.load_a)) {
                    editor.failed(*problem);
                } else {
                    editor.a_is(ui::ASource::Picture, commands.load_a->string());
                }
            }
            if (commands.clear_a) {
                ab.clear();
                editor.a_is(ui::ASource::None, "");
            }
            if (commands.clear_obj) {
                obj_mesh.reset();
                editor.obj_shown(std::nullopt);
            }
            if (commands.open) {
                PresetResult result = load_scene_file(*commands.open, editor.scene());
                if (auto* error = std::get_if<PresetError>(&result)) {
                    editor.failed(error->message);
                } else {
                    const Preset& preset = std::get<Preset>(result);
                    open_file = {preset.name, preset.sections};
                    editor.loaded(preset.scene, *commands.open, can_save_in_place(*commands.open));
                }
                restamp();
            }
            if (commands.reload) {
                PresetResult result = load_scene_file(*commands.reload, editor.scene());
                if (auto* error = std::get_if<PresetError>(&result)) {
                    editor.failed(error->message);
                } else {
                    const Preset& preset = std::get<Preset>(result);
                    open_file = {preset.name, preset.sections};
                    editor.loaded(preset.scene, *commands.reload);
                    editor.info("reloaded " + commands.reload->string());
                }
                restamp();
            }
            if (commands.recovery && pending_recovery) {
                if (*commands.recovery == ui::RecoveryChoice::Restore) {
                    std::optional<Scene> on_disk;
                    if (pending_recovery->file) {
                        PresetResult result = load_scene_file(*pending_recovery->file);
                        if (auto* preset = std::get_if<Preset>(&result)) on_disk = preset->scene;
                    }
                    open_file = pending_recovery->open_file;
                    editor.recovered(pending_recovery->scene, pending_recovery->file, pending_recovery->origin,
                                     on_disk);
                    autosave.adopt(editor.scene(), editor.edits(), glfwGetTime());
                    restamp();
                } else {
                    std::error_code remove_ec;
                    std::filesystem::remove(recovery_file, remove_ec);
                    editor.info("discarded the unsaved changes of the last run");
                }
                pending_recovery.reset();
                autosave.hold(false);
                frames_to_draw = 3;
            }
            if (commands.save) {
                std::string reads;
                try {
                    refuse_inputs(*commands.save, false);
                } catch (const PngError& e) {
                    reads = e.what();
                }
                if (!can_save_in_place(*commands.save)) {
                    editor.failed(commands.save->string() + ": cannot save: a built-in preset or a PNG; "
                                  "choose a file in your preset folder");
                } else if (!reads.empty()) {
                    editor.failed(reads);
                } else if (auto problem = save_scene(*commands.save, editor.scene(), open_file)) {
                    editor.failed(*problem);
                } else {
                    editor.saved(*commands.save);
                    restamp();
                    thumbnails.forget(*commands.save);
                    presets = list_presets(library_dir(), user_preset_dir());
                }
            }
            if (commands.screenshot) {
                try {
                    const Image shot = renderer.render_image(editor.scene(), commands.screenshot->width,
                                                             commands.screenshot->height,
                                                             obj_mesh ? &*obj_mesh : nullptr);
                    const std::string name = editor.file() ? editor.file()->stem().string() : "untitled";
                    const ShotSettings settings{commands.screenshot->width, commands.screenshot->height,
                                                editor.obj() ? std::filesystem::absolute(*editor.obj()).lexically_normal().string()
                                                             : std::string(),
                                                info.renderer, info.version};
                    refuse_inputs(commands.screenshot->path, true);
                    const Status written = write_png(commands.screenshot->path, shot,
                                                     shot_text(name, editor.scene(), settings));
                    if (!written) throw PngError(written.error().message);
                    editor.info("screenshot " + commands.screenshot->path.string());
                } catch (const std::exception& e) {
                    editor.failed(e.what());
                }
            }
            if (diff_shot) {
                try {
                    if (!ab.diff_image()) throw PngError("diff-shot: no diff to save (pin A and compare diff first)");
                    refuse_inputs(*diff_shot, true);
                    const Status written = write_png(*diff_shot, *ab.diff_image());
                    if (!written) throw PngError(written.error().message);
                } catch (const PngError& e) {
                    editor.failed(e.what());
                    std::cerr << "phonglab edit: " << e.what() << '\n';
                }
            }
            if (time_preview) {
                int w = time_preview->width, h = time_preview->height;
                if (w == 0) glfwGetFramebufferSize(window, &w, &h);
                std::cout << "time-preview " << w << "x" << h << ": median "
                          << median_draw_ms(renderer, editor.scene(), w, h, time_preview->frames,
                                            obj_mesh ? &*obj_mesh : nullptr)
                          << " ms over " << time_preview->frames << " draws (glFinish each)"
                          << std::endl;
            }
            if (memory) {  // `memory PATH` (the editor soak): after the frame's GL work is done
                glFinish();
                std::vector<std::string> gl_errors;
                try {
                    gl::check_errors("memory");
                } catch (const gl::GlError& e) {
                    gl_errors.push_back(e.what());
                }
                for (const std::string& m : gl::take_debug_messages()) {
                    if (m.find(", error,") != std::string::npos) gl_errors.push_back(m);
                }
                if (auto problem = append_memory_sample(*memory, gl_errors)) std::cerr << "phonglab edit: " << *problem << '\n';
            }
            if (commands.open || commands.save || commands.screenshot || commands.load_obj || commands.clear_obj ||
                commands.pin_a || commands.load_a || commands.clear_a || commands.measure_accuracy) {
                frames_to_draw = 3;
            }
            if (commands.quit || force_quit) running = false;

            // The open file changed on disk? On focus and every couple of seconds while awake.
            const double now = glfwGetTime();
            if (editor.file() != stamped) {
                restamp();
            } else if (stamped && (key_queue.focus_gained || now - last_disk_check >= kDiskCheckSeconds)) {
                last_disk_check = now;
                if (changed_since(*stamped, disk_stamp)) {
                    editor.file_changed_on_disk();
                    frames_to_draw = 3;
                }
            }
            key_queue.focus_gained = false;
            // The recovery file follows the unsaved state (ui/recovery.hpp says when).
            if (running) {
                switch (autosave.decide(editor.scene(), editor.dirty(), editor.edits(), now)) {
                    case ui::AutosaveAction::None: break;
                    case ui::AutosaveAction::Write: {
                        const Recovery recovery{editor.scene(), editor.file(), editor.origin(), open_file, true,
                                                std::int64_t(std::time(nullptr))};
                        const auto problem = write_recovery(recovery_file, recovery);
                        autosave.wrote(editor.scene(), editor.edits(), now, !problem);
                        if (problem) editor.info(*problem);  // not failed(): that would cancel a dialog
                        break;
                    }
                    case ui::AutosaveAction::Remove: {
                        std::error_code remove_ec;
                        std::filesystem::remove(recovery_file, remove_ec);
                        autosave.removed();
                        break;
                    }
                }
            }

            if (const std::string t = editor.title(); t != title) {
                glfwSetWindowTitle(window, t.c_str());
                title = t;
            }
            if (!options.widget_rects.empty()) {
                const std::string text = ui::ItemLog::instance().to_text();
                if (text != rects_written) {
                    (void)write_file_atomically(options.widget_rects, text);
                    rects_written = text;
                }
            }
        }

        // A clean exit (saved, or unsaved changes discarded) leaves nothing to recover; a recovery
        // file still waiting for an answer is kept.
        if (!autosave.held()) {
            std::error_code remove_ec;
            std::filesystem::remove(recovery_file, remove_ec);
        }
        glfwGetWindowSize(window, &geometry.width, &geometry.height);
        geometry.quality = editor.scene().quality;
        save_geometry(config_dir() / "window.json", geometry);
        ImGui_ImplOpenGL3_Shutdown();
        ImGui_ImplGlfw_Shutdown();
        ImGui::DestroyContext();  // writes imgui.ini: the panel layout
    }
    glfwSetWindowUserPointer(window, nullptr);
    glfwDestroyWindow(window);
    glfwTerminate();
    return exit_code;
}

}  // namespace phonglab

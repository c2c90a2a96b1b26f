// `phonglab edit`: the command line, the window and Dear ImGui set up, the frame loop and the
// shutdown, shaped like Dear ImGui's example_glfw_opengl3; what happens in a frame is
// EditorSession's (editor_session.hpp).
#include "app/editor/editor_app.hpp"

#include "app/editor/editor_session.hpp"
#include "app/sanitizer_support.hpp"
#include "app/user_dirs.hpp"
#include "presets/shot_metadata.hpp"
#include "renderer/gl/debug.hpp"
#include "renderer/gl/loader.hpp"
#include "renderer/gl/window_frame.hpp"
#include "ui/item_log.hpp"

#include <CLI/CLI.hpp>
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <cstdlib>
#include <iostream>
#include <system_error>
#include <variant>

namespace phonglab {
namespace {

// The window's background, around and under the panels.
const glm::vec4 kBackground(0.1f, 0.1f, 0.11f, 1.0f);

std::string g_glfw_error;
void on_glfw_error(int code, const char* description) {
    g_glfw_error = std::string(description) + " (GLFW error 0x" + std::to_string(code) + ")";
}

// The arguments and the files they name: the remembered window settings, the script, the preset.
Result<EditorStart> read_start(const EditOptions& options) {
    EditorStart start;
    start.geometry = load_geometry(config_dir() / "window.json");
    if (!options.window_size.empty() && !parse_window_size(options.window_size, start.geometry)) {
        return Error{"--window: expected WxH from 320x240 to 8192x8192, got \"" +
                     options.window_size + "\""};
    }
    if (!options.script.empty()) {
        if (Status loaded = start.script.load(options.script); !loaded) return loaded.error();
    }
    start.file = options.preset.empty() ? library_dir() / "default.json"
                                        : std::filesystem::path(options.preset);
    PresetResult result = load_scene_file(start.file);
    if (!result.ok()) return result.error();
    const Preset& preset = result.value();
    start.scene = preset.scene;
    start.open_file = {preset.name, preset.sections};
    // The mode last used, unless the file says which it wants; the first time, anti-aliased
    // (MSAA 4: hard silhouettes are the first thing a new user sees).
    if (start.geometry.quality && !preset.sections.view) {
        start.scene.quality = *start.geometry.quality;
    } else if (!preset.sections.view) {
        start.scene.quality.msaa = 4;
    }
    start.save_in_place = can_save_in_place(start.file);
    return start;
}

// An OpenGL 3.3 core window with its context current, `keys` listening to it; null (and why
// on stderr) when there is no display or no such context.
GLFWwindow* open_window(const WindowGeometry& geometry, KeyQueue& keys) {
    const char* display = std::getenv("DISPLAY");
    const char* wayland = std::getenv("WAYLAND_DISPLAY");
    if ((!display || !*display) && (!wayland || !*wayland)) {
        std::cerr << "phonglab edit: no display: neither DISPLAY nor WAYLAND_DISPLAY is set. "
                     "Run it on a desktop (or under Xvfb), or render headless with "
                     "`phonglab render`.\n";
        return nullptr;
    }
    glfwSetErrorCallback(on_glfw_error);
    if (!glfwInit()) {
        std::cerr << "phonglab edit: cannot open the display " << (display ? display : "")
                  << ": " << g_glfw_error << '\n';
        return nullptr;
    }
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    GLFWwindow* window =
        glfwCreateWindow(geometry.width, geometry.height, "phonglab", nullptr, nullptr);
    if (!window) {
        std::cerr << "phonglab edit: cannot create an OpenGL 3.3 core window: " << g_glfw_error
                  << '\n';
        glfwTerminate();
        return nullptr;
    }
    glfwMakeContextCurrent(window);
    glfwSwapInterval(1);
    listen_for_keys(window, keys);
    return window;
}

// The GL functions of the window's context; nullopt (and why on stderr) when they do not load.
std::optional<gl::ContextInfo> load_gl_functions() {
    try {
        gl::ContextInfo info = gl::load_gl(&glfwGetProcAddress);
        gl::enable_debug_output();
        keep_gl_drivers_loaded_for_leak_reports();
        return info;
    } catch (const gl::GlError& e) {
        std::cerr << "phonglab edit: " << e.what() << '\n';
        return std::nullopt;
    }
}

// Dear ImGui's context and backends. No imgui.ini: the layout places every panel from the
// window's size each frame (ui/layout.hpp), and its splits are kept in window.json.
void start_imgui(GLFWwindow* window, bool log_widgets) {
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;
    ImGui::StyleColorsDark();
    // A slim grab, so a slider's value text is not hidden under it.
    ImGui::GetStyle().GrabMinSize = 5.0f;
    // No backend callbacks: the window's input goes through KeyQueue (window_input.hpp), which
    // feeds it a frame at a time.
    ImGui_ImplGlfw_InitForOpenGL(window, false);
    ImGui_ImplOpenGL3_Init("#version 330 core");
    ui::ItemLog::instance().enable(log_widgets);
}

void stop_imgui() {
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
}

void close_window(GLFWwindow* window) {
    stop_listening(window);
    glfwDestroyWindow(window);
    glfwTerminate();
}

// The frames until the editor quits. A scripted run's Dear ImGui clock advances 1/60 s a frame
// whatever the frame took, so what waits on it (the preview's help, shown once the pointer rests
// on it 1 s; double-click intervals) follows the script's frames, not the machine's speed: under
// Xvfb the pointer rests at the screen's centre, over the preview, and a slow run (the
// sanitizers beside other tests) drew that help into its window-shots.
void run_frames(GLFWwindow* window, EditorSession& session, KeyQueue& input, bool scripted) {
    while (!glfwWindowShouldClose(window)) {
        session.wait_for_events();

        ImGui_ImplOpenGL3_NewFrame();
        ImGui_ImplGlfw_NewFrame();
        if (scripted) ImGui::GetIO().DeltaTime = 1.0f / 60.0f;
        input.feed(ImGui::GetIO());  // after the backend, whose polled pointer and buttons it replaces
        ImGui::NewFrame();
        session.build_ui();
        ImGui::Render();

        session.draw_preview();
        int width = 0, height = 0;
        glfwGetFramebufferSize(window, &width, &height);
        gl::clear_window(width, height, kBackground);
        ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
        session.take_window_shot(width, height);
        glfwSwapBuffers(window);

        session.carry_out_commands();
        session.finish_frame();
    }
}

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
    Result<EditorStart> start = read_start(options);
    if (!start) {
        std::cerr << "phonglab edit: " << start.error().message << '\n';
        return 2;
    }
    KeyQueue keys;
    GLFWwindow* window = open_window(start->geometry, keys);
    if (!window) return 1;
    const std::optional<gl::ContextInfo> info = load_gl_functions();
    if (!info) {
        close_window(window);
        return 1;
    }
    start_imgui(window, !options.widget_rects.empty());
    int exit_code = 0;
    {
        EditorSession session(options, std::move(*start), window, keys, *info);
        run_frames(window, session, keys, !options.script.empty());
        session.shut_down();
        exit_code = session.exit_code();
        stop_imgui();  // while the session's GL objects and the context still exist
    }
    close_window(window);
    return exit_code;
}

}  // namespace phonglab

// `phonglab edit`: the live editor window (GLFW, OpenGL 3.3 core, Dear ImGui).
#pragma once

#include <optional>
#include <string>

namespace CLI {
class App;
}

namespace phonglab {

struct EditOptions {
    std::string preset;        // open this file; empty: the default preset
    std::string script;        // --script FILE
    std::string widget_rects;  // --widget-rects FILE: where each widget is, for X-input tests
    std::string window_size;   // --window WxH, overrides the remembered size
};

CLI::App* add_edit_command(CLI::App& app, EditOptions& options);
// Exit codes: 0 closed normally, 1 no display or no GL, 2 bad arguments or script.
int run_editor(const EditOptions& options);

}  // namespace phonglab

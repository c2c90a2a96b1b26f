// `phonglab render`: a preset (or the defaults) rendered headless to a PNG.
#pragma once

#include "renderer/model.hpp"

#include <optional>
#include <string>

namespace CLI {
class App;
}

namespace phonglab {

struct RenderOptions {
    std::string preset;  // empty: the built-in defaults
    std::string output;
    std::string size = "512x512";
    std::optional<std::string> shape;
    std::optional<int> tessellation;
    std::optional<std::string> tone_map;
    std::optional<std::string> encoding;
    std::string obj;  // --obj FILE: draw this mesh instead of the shape
};

CLI::App* add_render_command(CLI::App& app, RenderOptions& options);
// Returns the process exit code: 0 success, 2 bad usage or input, 1 no GL context or a GL
// failure. Messages go to stderr, one line each.
int run_render(const RenderOptions& options);

}  // namespace phonglab

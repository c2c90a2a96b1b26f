// `phonglab render`: presets (or the defaults, or phonglab screenshots) rendered headless to PNG.
#pragma once

#include "core/scene/scene.hpp"

#include <optional>
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace phonglab {

struct RenderOptions {
    std::vector<std::string> inputs;  // presets, phonglab PNGs or folders; none: the defaults
    std::string output;               // a PNG for one input, a folder for several or a folder
    std::optional<std::string> size;  // default: the screenshot's size, else 512x512
    std::optional<std::string> shape;
    std::optional<int> tessellation;
    std::optional<std::string> tone_map;
    std::optional<std::string> encoding;
    std::optional<std::string> shading;   // flat, vertex, fragment
    std::optional<std::string> specular;  // phong, blinn
    bool auto_tessellation = false;
    bool exact_sphere = false;
    bool exact_teapot = false;
    bool exact_torus = false;
    std::optional<int> msaa;  // --msaa 1|4|8; absent: the file's (a preset's view.quality.msaa, a screenshot's)
    bool float_target = false;
    // --max-error N: an accuracy budget in 8-bit levels (Quality::max_error); 0: manual.
    std::optional<double> max_error;
    // --max-edge-error N: a silhouette budget in 8-bit levels (Quality::max_edge_error); 0: --msaa.
    std::optional<double> max_edge_error;
    std::string obj;  // --obj FILE: draw this mesh instead of the shape
    // --texture FILE: the diffuse texture instead of the preset's (relative to the working
    // folder, where the preset's is relative to the preset's folder).
    std::optional<std::string> texture;
    bool texture_ambient = false;  // --texture-ambient: the texture multiplies m_a too
    bool generic_shader = false;   // --generic-shader: the über-shader instead of the specialised one
    // --backend auto|egl|osmesa|surfaceless and --gpu N (renderer/headless/headless_context.hpp);
    // absent: PHONGLAB_BACKEND and PHONGLAB_EGL_DEVICE, else auto.
    std::optional<std::string> backend;
    std::optional<int> gpu;
    bool verbose = false;  // --verbose: the backend and GL renderer chosen, on stderr
    bool timings = false;  // --timings: where each picture's time went, on stderr
};

CLI::App* add_render_command(CLI::App& app, RenderOptions& options);
// Returns the process exit code: 0 success, 2 bad usage or input (in a batch: any input that
// failed; the others are still rendered), 1 no GL context or a GL failure. Messages go to
// stderr, one line each.
int run_render(const RenderOptions& options);

}  // namespace phonglab

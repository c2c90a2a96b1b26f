// `phonglab bench`: every quality mode timed and measured against the ground truth.
#pragma once

#include <optional>
#include <string>

namespace CLI {
class App;
}

namespace phonglab {

struct BenchOptions {
    std::string preset;            // empty: the defaults
    std::string size = "512x512";
    int frames = 20;               // timed frames per mode, after 2 warm-up frames
    std::string csv, plot;         // files to write (optional)
    std::string modes;             // comma-separated mode names; empty: all
    bool json = false;
    bool stability = false;        // the naive-against-stable table instead (bench_stability.hpp)
    int points = 65536;            // inputs per shininess for --stability
    bool specialisation = false;   // specialised against generic shaders (bench_specialisation.hpp)
    bool obj_materials = false;    // an OBJ of real size in many materials (bench_obj.hpp)
    bool budget = false;           // the accuracy budget's sweep (bench_budget.hpp)
    bool quick = false;            // --budget on two small scenes
    std::string only;              // --budget on the scenes whose names contain this
    bool metrics = false;          // diff's comparisons timed side by side (bench_metrics.hpp)
    bool rect = false;             // rect lights' modes against the exact integrals (bench_rect.hpp)
    int triangles = 1'000'000;     // its triangles, for --obj-materials
    int materials = 100;           // its materials, for --obj-materials
    bool size_given = false;       // --size was on the command line
    std::string pareto = "abs";    // --pareto abs|flip: the error of the front and the plot
    std::optional<std::string> backend;  // --backend (renderer/headless/headless_context.hpp)
    std::optional<int> gpu;              // --gpu: an EGL device's index
};

CLI::App* add_bench_command(CLI::App& app, BenchOptions& options);
// Exit codes: 0 done, 2 bad usage or input, 1 no GL context.
int run_bench(const BenchOptions& options);

}  // namespace phonglab

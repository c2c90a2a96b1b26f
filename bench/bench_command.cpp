#include "bench/bench_command.hpp"

#include "app/cli/backend_flags.hpp"

#include "core/imaging/flip.hpp"

#include "bench/bench_budget.hpp"
#include "bench/bench_metrics.hpp"
#include "bench/bench_rect.hpp"
#include "bench/bench_obj.hpp"
#include "bench/bench_specialisation.hpp"
#include "bench/bench_stability.hpp"
#include "presets/shot_metadata.hpp"
#include "core/support/file_read.hpp"
#include "core/support/atomic_file.hpp"
#include "bench/bench_report.hpp"
#include "renderer/gl/gpu_timer.hpp"
#include "renderer/gl/offscreen_target.hpp"
#include "renderer/gl/phong_renderer.hpp"
#include "renderer/gl/renderer_seams.hpp"
#include "renderer/headless/headless_context.hpp"
#include "core/support/result.hpp"
#include "core/imaging/image_compare.hpp"
#include "core/scene/params.hpp"
#include "renderer/reference/reference_renderer.hpp"

#include <CLI/CLI.hpp>

#include <chrono>
#include <iostream>
#include <set>
#include <sstream>
#include <thread>

namespace phonglab {
namespace {

struct Mode {
    std::string name;  // "fragment/phong/L4"
    Quality quality;
    int level;
};

// Every shading frequency and specular model, at a coarse-to-fine range of tessellations.
std::vector<Mode> all_modes() {
    std::vector<Mode> modes;
    for (ShadingFrequency f :
         {ShadingFrequency::Flat, ShadingFrequency::Vertex, ShadingFrequency::Fragment}) {
        for (SpecularModel s : {SpecularModel::Phong, SpecularModel::Blinn}) {
            const std::string prefix = std::string(to_string(f)) + "/" + std::string(to_string(s));
            for (int level : {1, 2, 3, 4, 5})
                modes.push_back(
                    {prefix + "/L" + std::to_string(level), Quality{f, s, false}, level});
            modes.push_back({prefix + "/auto", Quality{f, s, true, false}, 0});
            if (f == ShadingFrequency::Fragment) {
                modes.push_back({prefix + "/exact", Quality{f, s, false, true}, 0});
                // The finer levels, and the exact teapot or torus on a level's triangles (on
                // other shapes: that level per fragment).
                for (int level : {6, 7}) modes.push_back({prefix + "/L" + std::to_string(level), Quality{f, s, false}, level});
                for (int level : {3, 4, 5, 6, 7}) {
                    Quality q{f, s};
                    q.exact_teapot = q.exact_torus = true;
                    modes.push_back({prefix + "/exact/L" + std::to_string(level), q, level});
                }
            }
            if (f == ShadingFrequency::Fragment && s == SpecularModel::Phong) {
                for (int samples : {4, 8}) {
                    modes.push_back({prefix + "/L4/msaa" + std::to_string(samples),
                                     Quality{f, s, false, false, samples}, 4});
                }
                modes.push_back({prefix + "/L4/rgba16f", Quality{f, s, false, false, 1, true}, 4});
                modes.push_back(
                    {prefix + "/L4/rgba16f/msaa4", Quality{f, s, false, false, 4, true}, 4});
            }
        }
    }
    // The accuracy budget: whatever quality_budget.hpp chooses for the budget at this size.
    for (const char* budget : {"1", "2", "4", "8"}) {
        Quality q;
        q.max_error = std::stod(budget);
        modes.push_back({std::string("budget/") + budget, q, 4});
    }
    return modes;
}

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point start) {
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// One timed frame: wall time with glFinish, submit time, GPU time (GL_TIME_ELAPSED; on
// llvmpipe it covers only what the driver does inside the query, not the deferred raster).
template <class Draw>
void time_frame(Draw draw, gl::GpuTimer& timer, BenchResult& result) {
    const auto start = Clock::now();
    timer.begin();
    draw();
    timer.end();
    result.submit_ms.push_back(ms_since(start));
    glFinish();
    result.frame_ms.push_back(ms_since(start));
    if (auto gpu = timer.poll_ms()) result.gpu_ms.push_back(*gpu);
}

std::vector<std::uint8_t> mask_of(const std::vector<PixelRegion>& regions, PixelRegion wanted) {
    std::vector<std::uint8_t> mask(regions.size());
    for (std::size_t i = 0; i < regions.size(); ++i) mask[i] = regions[i] == wanted;
    return mask;
}

}  // namespace

CLI::App* add_bench_command(CLI::App& app, BenchOptions& options) {
    CLI::App* bench = app.add_subcommand(
        "bench",
        "Time every quality mode and measure its error against the double-precision ground truth");
    bench->add_option("preset", options.preset,
                      "Preset file (.json) or phonglab PNG; omit for the defaults");
    bench->add_option("--size", options.size, "Image size WxH")
        ->capture_default_str()
        ->each([&options](const std::string&) { options.size_given = true; });
    bench->add_option("--frames", options.frames, "Timed frames per mode (after 2 warm-up frames)")
        ->capture_default_str()
        ->check(CLI::Range(1, 10000));
    bench->add_option("--csv", options.csv, "Write every result as CSV");
    bench->add_option("--plot", options.plot, "Write an SVG scatter plot of error against time");
    bench->add_option("--modes", options.modes,
                      "Comma-separated modes, FREQUENCY/SPECULAR/LEVEL with LEVEL L1..L5 (fragment: to L7), auto, "
                      "exact (the ray-cast sphere) or exact/L3..exact/L7 (the exact teapot or torus on that "
                      "level's triangles), or budget/B (B 1, 2, 4, 8: the quality chosen for that accuracy budget), "
                      "e.g. fragment/phong/L4 (default: all)");
    bench->add_flag("--json", options.json, "Print the results as JSON instead of the table");
    bench->add_option("--pareto", options.pareto,
                      "The error of the Pareto front and the --plot: abs (interior mean |delta|) or "
                      "flip (mean FLIP of the picture)")
        ->capture_default_str()
        ->check(CLI::IsMember({"abs", "flip"}));
    bench->add_flag("--stability", options.stability,
                    "Instead: the specular power in float, naive against stable, against double at "
                    "shininess 1e3 to 1e6");
    bench->add_flag("--specialisation", options.specialisation,
                    "Instead: specialised shaders against the generic über-shader (1 light, 8 "
                    "lights, specular off); "
                    "--size defaults to 1024x1024 here");
    bench->add_flag("--obj-materials", options.obj_materials,
                    "Instead: a generated OBJ of --triangles in --materials, loaded against tinyobjloader "
                    "and drawn against one material; --size defaults to 1024x768 here");
    bench->add_flag("--budget", options.budget,
                    "Instead: the accuracy budget's sweep, every quality of a grid of scenes against the truth "
                    "and the selector's choice for budgets 1-8 against the fastest that met each");
    bench->add_flag("--quick", options.quick, "--budget on two small scenes");
    bench->add_option("--only", options.only, "--budget on the scenes whose names contain TEXT (e.g. cube, 1024px)");
    bench->add_flag("--rect", options.rect,
                    "Instead: rect lights' modes (exact, representative point, grids) timed and measured against "
                    "the exact integrals, at three sizes and sh 8, 64, 512 (--size, default 256x256; --frames; --json)");
    bench->add_flag("--metrics", options.metrics,
                    "Instead: the cost of diff's |delta|, FLIP and SSIM on one pair of pictures, side by side "
                    "(--size, default 1024x1024; --frames; --json)");
    bench->add_option("--triangles", options.triangles, "Triangles of the --obj-materials model")
        ->capture_default_str()
        ->check(CLI::Range(2, 20'000'000));
    bench->add_option("--materials", options.materials, "Materials of the --obj-materials model")
        ->capture_default_str()
        ->check(CLI::Range(1, 10'000));
    bench->add_option("--points", options.points, "Inputs per shininess for --stability")
        ->capture_default_str()
        ->check(CLI::Range(16, 1 << 22));
    add_backend_flags(*bench, options.backend, options.gpu);
    return bench;
}

namespace {

// Each flag that --specialisation and --stability refuse; empty when none is given.
Status check_variant_flags(const BenchOptions& options) {
    if (options.rect && (options.metrics || options.budget || options.obj_materials || options.specialisation ||
                         options.stability || !options.preset.empty() || !options.modes.empty() ||
                         !options.csv.empty() || !options.plot.empty() || options.pareto != "abs")) {
        return Error{"--rect takes no preset, --modes, --csv, --plot, --pareto or other variant "
                     "(only --size, --frames, --json)"};
    }
    if (options.metrics) {
        if (options.budget || options.obj_materials || options.specialisation || options.stability ||
            !options.preset.empty() || !options.modes.empty() || !options.csv.empty() || !options.plot.empty() ||
            options.pareto != "abs") {
            return Error{"--metrics takes no preset, --modes, --csv, --plot, --pareto or other variant "
                         "(only --size, --frames, --json)"};
        }
    }
    const bool variant = options.budget || options.obj_materials || options.specialisation || options.stability;
    if (variant && options.pareto != "abs") {
        return Error{"--pareto is for the table of quality modes (not --budget, --obj-materials, "
                     "--specialisation or --stability)"};
    }
    if (options.budget) {
        if (options.obj_materials || options.specialisation || options.stability || !options.preset.empty() ||
            !options.modes.empty() || !options.csv.empty() || !options.plot.empty() || options.size_given) {
            return Error{"--budget takes no preset, --size, --modes, --csv, --plot or other variant "
                         "(only --quick, --only, --frames, --json)"};
        }
    } else if (options.quick || !options.only.empty()) {
        return Error{options.quick ? "--quick is for --budget" : "--only is for --budget"};
    }
    if (options.obj_materials) {
        if (options.specialisation || options.stability || !options.preset.empty() || !options.modes.empty() ||
            !options.csv.empty() || !options.plot.empty()) {
            return Error{"--obj-materials takes no preset, --stability, --specialisation, --modes, --csv or --plot "
                         "(only --size, --frames, --triangles, --materials, --json)"};
        }
    } else if (options.triangles != 1'000'000 || options.materials != 100) {
        return Error{"--triangles and --materials are for --obj-materials"};
    } else if (options.specialisation) {
        if (options.stability || !options.preset.empty() || !options.modes.empty() ||
            !options.csv.empty() || !options.plot.empty()) {
            return Error{
                "--specialisation takes no preset, --stability, --modes, --csv or --plot "
                "(only --size, --frames, --json)"};
        }
    } else if (options.stability) {
        if (!options.preset.empty() || !options.modes.empty() || !options.csv.empty() ||
            !options.plot.empty()) {
            return Error{
                "--stability takes no preset, --modes, --csv or --plot (only --points, --json)"};
        }
    }
    return {};
}

// No output may replace the preset the bench reads, nor the other output.
Status check_outputs(const BenchOptions& options) {
    if (!options.csv.empty() && !options.plot.empty() &&
        (options.csv == options.plot || same_file(options.csv, options.plot))) {
        return Error{"--csv and --plot name the same file " + options.plot};
    }
    for (const auto& [flag, path] :
         {std::pair{"--csv", &options.csv}, std::pair{"--plot", &options.plot}}) {
        const std::filesystem::path inputs[] = {options.preset};
        if (!path->empty() && replaced_input(*path, inputs)) {
            return Error{std::string(flag) + " " + *path + ": is the preset " + options.preset +
                         " itself; write it elsewhere (nothing was written)"};
        }
    }
    return {};
}

// What the bench draws: the scene (the defaults, a preset's or a screenshot's), its size (--size,
// else a screenshot's own, else the default) and the modes (--modes, else all).
struct BenchSetup {
    Scene scene;
    int width = 0, height = 0;
    std::vector<Mode> modes;
};

Status load_bench_scene(const BenchOptions& options, BenchSetup& setup) {
    const auto size = parse_image_size(options.size);
    if (!size)
        return Error{"--size: expected WIDTHxHEIGHT such as 512x512, got \"" + options.size + "\""};
    std::tie(setup.width, setup.height) = *size;
    if (!options.preset.empty()) {
        ShotSettings shot;
        PresetResult loaded = load_scene_file(options.preset, Scene{}, &shot);
        if (!loaded.ok()) return loaded.error();
        setup.scene = loaded.value().scene;
        // A screenshot's own size, unless --size was given (a default never overrides the file).
        if (!options.size_given && shot.width > 0 && shot.height > 0) {
            std::tie(setup.width, setup.height) = std::pair{shot.width, shot.height};
        }
    }
    return {};
}

// The modes a comma-separated --modes list names, in all_modes() order; empty: all.
Result<std::vector<Mode>> select_modes(const std::string& list_text) {
    std::vector<Mode> modes = all_modes();
    if (list_text.empty()) return modes;
    std::set<std::string> wanted;
    std::istringstream list(list_text);
    for (std::string name; std::getline(list, name, ',');) wanted.insert(name);
    std::erase_if(modes, [&](const Mode& m) { return !wanted.erase(m.name); });
    if (!wanted.empty()) {
        return Error{
            "--modes: unknown mode \"" + *wanted.begin() +
            "\" (modes are FREQUENCY/SPECULAR/LEVEL, e.g. fragment/phong/L4 or vertex/blinn/auto)"};
    }
    return modes;
}

Result<BenchSetup> prepare_bench(const BenchOptions& options) {
    if (Status safe = check_outputs(options); !safe) return safe.error();
    BenchSetup setup;
    if (Status loaded = load_bench_scene(options, setup); !loaded) return loaded.error();
    Result<std::vector<Mode>> modes = select_modes(options.modes);
    if (!modes) return modes.error();
    setup.modes = std::move(modes).value();
    return setup;
}

// The ground truth: the exact shape, the Phong model per pixel, in double; silhouette pixels
// 4x4-supersampled (a perfectly antialiased edge); the masks of the interior and silhouette.
struct BenchTruth {
    Image expected;
    std::vector<std::uint8_t> interior, silhouette;
};

BenchTruth bench_truth(const BenchSetup& setup) {
    const ReferenceImage truth =
        render_reference(setup.scene, setup.width, setup.height, ReferenceGeometry::Analytic);
    // (The cube's creases and the inner edges of a shape that hides part of itself count as
    // silhouette pixels, as the sweep counts them: reference_regions.)
    const std::vector<PixelRegion> regions = reference_regions(truth);
    return {encode_truth_with_smooth_edges(setup.scene, truth, 4),
            mask_of(regions, PixelRegion::Interior), mask_of(regions, PixelRegion::Silhouette)};
}

BenchReport report_heading(const BenchOptions& options, const BenchSetup& setup,
                           const HeadlessGl& gl) {
    BenchReport report;
    report.title = "phonglab bench: " + std::string(to_string(setup.scene.shape)) +
                   (options.preset.empty() ? std::string(", defaults") : ", " + options.preset);
    report.machine =
        renderer_and_backend(gl) + "; " + std::to_string(std::thread::hardware_concurrency()) + " CPUs";
    report.width = setup.width;
    report.height = setup.height;
    report.frames = options.frames;
    report.axis = options.pareto == "flip" ? ErrorAxis::flip : ErrorAxis::abs;
    return report;
}

// Every mode's scene.
std::vector<Scene> mode_scenes(const BenchSetup& setup) {
    std::vector<Scene> scenes;
    for (const Mode& mode : setup.modes) {
        Scene s = setup.scene;
        s.quality = mode.quality;
        s.tessellation = mode.level;
        scenes.push_back(s);
    }
    return scenes;
}

// The timed frames of the baseline and of each mode's scene, after two warm-up frames each
// (program JIT, mesh upload).
struct BenchTimes {
    BenchResult baseline;
    BenchResult textbook;
    std::vector<BenchResult> results;
};

BenchTimes time_modes(gl::PhongRenderer& renderer, const gl::OffscreenTarget& target,
                      const Scene& scene, const std::vector<Scene>& scenes, int frames,
                      bool quiet) {
    gl::RendererSeams seams(renderer);
    for (int i = 0; i < 2; ++i) {
        seams.render_baseline(scene, target);
        seams.render_textbook(scene, target);
        for (const Scene& s : scenes) renderer.render(s, target);
        glFinish();
    }
    // Frames are timed round-robin over the modes, so drift on a shared machine (clock
    // changes, other load) falls on every mode alike instead of on whichever ran then.
    BenchTimes times;
    times.baseline.mode = "constant colour, L" + std::to_string(scene.tessellation);
    times.textbook.mode = "textbook phong, L" + std::to_string(scene.tessellation);
    times.results.resize(scenes.size());
    std::vector<gl::GpuTimer> timers(scenes.size() + 2);
    for (int frame = 0; frame < frames; ++frame) {
        time_frame([&] { seams.render_baseline(scene, target); }, timers[scenes.size()], times.baseline);
        time_frame([&] { seams.render_textbook(scene, target); }, timers[scenes.size() + 1], times.textbook);
        for (std::size_t m = 0; m < scenes.size(); ++m) {
            time_frame([&] { renderer.render(scenes[m], target); }, timers[m], times.results[m]);
        }
        if (!quiet && frame % 5 == 0) std::cerr << "." << std::flush;
    }
    return times;
}

// The report of every mode: its times, and its error from one more frame each, read back.
BenchReport measure_modes(const BenchOptions& options, const BenchSetup& setup,
                          const HeadlessGl& gl) {
    gl::PhongRenderer renderer;
    const gl::OffscreenTarget target(setup.width, setup.height);
    const BenchTruth truth = bench_truth(setup);
    BenchReport report = report_heading(options, setup, gl);
    const std::vector<Scene> scenes = mode_scenes(setup);
    BenchTimes times =
        time_modes(renderer, target, setup.scene, scenes, options.frames, options.json);
    gl::RendererSeams(renderer).render_baseline(setup.scene, target);
    times.baseline.triangles = renderer.triangle_count();
    report.baseline = times.baseline;
    // The textbook shader's picture is measured like a mode's: what its missing guards cost.
    gl::RendererSeams(renderer).render_textbook(setup.scene, target);
    times.textbook.triangles = renderer.triangle_count();
    {
        const Image actual = target.read_pixels();
        times.textbook.interior = error_stats(actual, truth.expected, truth.interior);
        times.textbook.silhouette = error_stats(actual, truth.expected, truth.silhouette);
        times.textbook.flip_mean = flip_mean(ldr_flip(truth.expected, actual).error);
    }
    report.textbook = times.textbook;
    for (std::size_t m = 0; m < setup.modes.size(); ++m) {
        renderer.render(scenes[m], target);
        BenchResult& result = times.results[m];
        result.mode = setup.modes[m].name;
        result.triangles = renderer.triangle_count();
        const Image actual = target.read_pixels();
        result.interior = error_stats(actual, truth.expected, truth.interior);
        result.silhouette = error_stats(actual, truth.expected, truth.silhouette);
        result.flip_mean = flip_mean(ldr_flip(truth.expected, actual).error);
        report.results.push_back(std::move(result));
    }
    if (!options.json) std::cerr << std::endl;
    return report;
}

// The table (or JSON) on stdout, and the --csv and --plot files.
Status write_report(const BenchOptions& options, const BenchReport& report) {
    std::cout << (options.json ? to_json(report) : format_table(report));
    for (const auto& [path, text] :
         {std::pair{options.csv, to_csv(report)}, std::pair{options.plot, to_svg(report)}}) {
        if (path.empty()) continue;
        if (const auto written = write_file_atomically(path, text); !written) {
            return Error{path + ": cannot write: " + written.error().describe()};
        }
    }
    return {};
}

}  // namespace

int run_bench(const BenchOptions& options) {
    if (Status flags = check_variant_flags(options); !flags) {
        std::cerr << "phonglab bench: " << flags.error().message << "\n";
        return 2;
    }
    try {
        // Every mode below makes its context through create_headless_context().
        set_command_headless_options(headless_options_from_flags(options.backend, options.gpu));
    } catch (const gl::GlError& error) {
        std::cerr << "phonglab bench: " << error.what() << '\n';
        return 2;
    }
    if (options.rect) return run_rect_bench(options.size_given ? options.size : "256x256", options.frames, options.json);
    if (options.metrics) {
        return run_metrics_bench(options.size_given ? options.size : "1024x1024", options.frames, options.json);
    }
    if (options.budget) return run_budget_bench(options.quick, options.only, options.frames, options.json);
    if (options.obj_materials) {
        return run_obj_materials_bench(options.size_given ? options.size : "1024x768", options.frames,
                                       options.triangles, options.materials, options.json);
    }
    if (options.specialisation) {
        return run_specialisation_bench(options.size_given ? options.size : "1024x1024",
                                        options.frames, options.json);
    }
    if (options.stability) return run_stability_bench(options.json, options.points);
    const Result<BenchSetup> setup = prepare_bench(options);
    if (!setup) {
        std::cerr << "phonglab bench: " << setup.error().message << '\n';
        return 2;
    }
    try {
        HeadlessGl gl = create_headless_context();
        const BenchReport report = measure_modes(options, *setup, gl);
        if (Status written = write_report(options, report); !written) {
            std::cerr << "phonglab bench: " << written.error().message << '\n';
            return 2;
        }
    } catch (const gl::GlError& e) {
        std::cerr << "phonglab bench: " << e.what() << '\n';
        return 1;
    }
    return 0;
}

}  // namespace phonglab

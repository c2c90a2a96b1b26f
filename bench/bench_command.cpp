#include "bench/bench_command.hpp"

#include "bench/bench_specialisation.hpp"
#include "bench/bench_stability.hpp"
#include "presets/shot_metadata.hpp"
#include "core/support/file_read.hpp"
#include "core/support/atomic_file.hpp"
#include "bench/bench_report.hpp"
#include "renderer/gl/gpu_timer.hpp"
#include "renderer/gl/offscreen_target.hpp"
#include "renderer/gl/phong_renderer.hpp"
#include "renderer/headless/headless_context.hpp"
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
    for (ShadingFrequency f : {ShadingFrequency::Flat, ShadingFrequency::Vertex, ShadingFrequency::Fragment}) {
        for (SpecularModel s : {SpecularModel::Phong, SpecularModel::Blinn}) {
            const std::string prefix = std::string(to_string(f)) + "/" + std::string(to_string(s));
            for (int level : {1, 2, 3, 4, 5}) modes.push_back({prefix + "/L" + std::to_string(level), Quality{f, s, false}, level});
            modes.push_back({prefix + "/auto", Quality{f, s, true, false}, 0});
            if (f == ShadingFrequency::Fragment) modes.push_back({prefix + "/exact", Quality{f, s, false, true}, 0});
            if (f == ShadingFrequency::Fragment && s == SpecularModel::Phong) {
                for (int samples : {4, 8}) {
                    modes.push_back({prefix + "/L4/msaa" + std::to_string(samples), Quality{f, s, false, false, samples}, 4});
                }
                modes.push_back({prefix + "/L4/rgba16f", Quality{f, s, false, false, 1, true}, 4});
                modes.push_back({prefix + "/L4/rgba16f/msaa4", Quality{f, s, false, false, 4, true}, 4});
            }
        }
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
        "bench", "Time every quality mode and measure its error against the double-precision ground truth");
    bench->add_option("preset", options.preset, "Preset file (.json) or phonglab PNG; omit for the defaults");
    bench->add_option("--size", options.size, "Image size WxH")->capture_default_str()->each([&options](const std::string&) {
        options.size_given = true;
    });
    bench->add_option("--frames", options.frames, "Timed frames per mode (after 2 warm-up frames)")
        ->capture_default_str()->check(CLI::Range(1, 10000));
    bench->add_option("--csv", options.csv, "Write every result as CSV");
    bench->add_option("--plot", options.plot, "Write an SVG scatter plot of error against time");
    bench->add_option("--modes", options.modes,
                      "Comma-separated modes, FREQUENCY/SPECULAR/LEVEL with LEVEL L1..L5, auto or exact (the ray-cast sphere), "
                      "e.g. fragment/phong/L4 (default: all)");
    bench->add_flag("--json", options.json, "Print the results as JSON instead of the table");
    bench->add_flag("--stability", options.stability,
                    "Instead: the specular power in float, naive against stable, against double at shininess 1e3 to 1e6");
    bench->add_flag("--specialisation", options.specialisation,
                    "Instead: specialised shaders against the generic über-shader (1 light, 8 lights, specular off); "
                    "--size defaults to 1024x1024 here");
    bench->add_option("--points", options.points, "Inputs per shininess for --stability")
        ->capture_default_str()->check(CLI::Range(16, 1 << 22));
    return bench;
}

namespace {

// No output may replace the preset the bench reads, nor the other output; says why not.
bool outputs_are_safe(const BenchOptions& options) {
    if (!options.csv.empty() && !options.plot.empty() &&
        (options.csv == options.plot || same_file(options.csv, options.plot))) {
        std::cerr << "phonglab bench: --csv and --plot name the same file " << options.plot << "\n";
        return false;
    }
    for (const auto& [flag, path] : {std::pair{"--csv", &options.csv}, std::pair{"--plot", &options.plot}}) {
        const std::filesystem::path inputs[] = {options.preset};
        if (!path->empty() && replaced_input(*path, inputs)) {
            std::cerr << "phonglab bench: " << flag << " " << *path << ": is the preset " << options.preset
                      << " itself; write it elsewhere (nothing was written)\n";
            return false;
        }
    }
    return true;
}

// The bench's scene (the defaults, a preset's or a screenshot's) and size (--size, else a
// screenshot's own, else the default); says why not.
bool load_bench_scene(const BenchOptions& options, Scene& scene, int& width, int& height) {
    const auto size = parse_image_size(options.size);
    if (!size) {
        std::cerr << "phonglab bench: --size: expected WIDTHxHEIGHT such as 512x512, got \"" << options.size << "\"\n";
        return false;
    }
    std::tie(width, height) = *size;
    if (!options.preset.empty()) {
        ShotSettings shot;
        PresetResult loaded = load_scene_file(options.preset, Scene{}, &shot);
        if (!loaded.ok()) {
            std::cerr << "phonglab bench: " << loaded.error().message << '\n';
            return false;
        }
        scene = loaded.value().scene;
        // A screenshot's own size, unless --size was given (a default never overrides the file).
        if (!options.size_given && shot.width > 0 && shot.height > 0) std::tie(width, height) = std::pair{shot.width, shot.height};
    }
    return true;
}

}  // namespace

int run_bench(const BenchOptions& options) {
    if (options.specialisation) {
        if (options.stability || !options.preset.empty() || !options.modes.empty() || !options.csv.empty() ||
            !options.plot.empty()) {
            std::cerr << "phonglab bench: --specialisation takes no preset, --stability, --modes, --csv or --plot "
                         "(only --size, --frames, --json)\n";
            return 2;
        }
        return run_specialisation_bench(options.size_given ? options.size : "1024x1024", options.frames, options.json);
    }
    if (options.stability) {
        if (!options.preset.empty() || !options.modes.empty() || !options.csv.empty() || !options.plot.empty()) {
            std::cerr << "phonglab bench: --stability takes no preset, --modes, --csv or --plot (only --points, --json)\n";
            return 2;
        }
        return run_stability_bench(options.json, options.points);
    }
    if (!outputs_are_safe(options)) return 2;
    Scene scene;
    int width = 0, height = 0;
    if (!load_bench_scene(options, scene, width, height)) return 2;
    std::vector<Mode> modes = all_modes();
    if (!options.modes.empty()) {
        std::set<std::string> wanted;
        std::istringstream list(options.modes);
        for (std::string name; std::getline(list, name, ',');) wanted.insert(name);
        std::erase_if(modes, [&](const Mode& m) { return !wanted.erase(m.name) ; });
        if (!wanted.empty()) {
            std::cerr << "phonglab bench: --modes: unknown mode \"" << *wanted.begin()
                      << "\" (modes are FREQUENCY/SPECULAR/LEVEL, e.g. fragment/phong/L4 or vertex/blinn/auto)\n";
            return 2;
        }
    }

    try {
        HeadlessGl gl = create_headless_context();
        gl::PhongRenderer renderer;
        const gl::OffscreenTarget target(width, height);

        // The ground truth: the exact shape, the Phong model per pixel, in double.
        const ReferenceImage truth = render_reference(scene, width, height, ReferenceGeometry::Analytic);
        // Silhouette pixels of the truth are 4x4-supersampled: a perfectly antialiased edge.
        const Image expected = encode_truth_with_smooth_edges(scene, truth, 4);
        const std::vector<PixelRegion> regions = classify_regions(width, height, truth.covered);
        const auto interior = mask_of(regions, PixelRegion::Interior);
        const auto silhouette = mask_of(regions, PixelRegion::Silhouette);

        BenchReport report;
        report.title = "phonglab bench: " + std::string(to_string(scene.shape)) +
                       (options.preset.empty() ? std::string(", defaults") : ", " + options.preset);
        report.machine = gl.info.renderer + "; " + std::to_string(std::thread::hardware_concurrency()) + " CPUs";
        report.width = width;
        report.height = height;
        report.frames = options.frames;

        // Every mode's scene, and two warm-up frames each (program JIT, mesh upload).
        std::vector<Scene> scenes;
        for (const Mode& mode : modes) {
            Scene s = scene;
            s.quality = mode.quality;
            s.tessellation = mode.level;
            scenes.push_back(s);
        }
        for (int i = 0; i < 2; ++i) {
            renderer.render_baseline(scene, target);
            for (const Scene& s : scenes) renderer.render(s, target);
            glFinish();
        }
        // Frames are timed round-robin over the modes, so drift on a shared machine (clock
        // changes, other load) falls on every mode alike instead of on whichever ran then.
        BenchResult baseline;
        baseline.mode = "constant colour, L" + std::to_string(scene.tessellation);
        std::vector<BenchResult> results(modes.size());
        std::vector<gl::GpuTimer> timers(modes.size() + 1);
        for (int frame = 0; frame < options.frames; ++frame) {
            time_frame([&] { renderer.render_baseline(scene, target); }, timers.back(), baseline);
            for (std::size_t m = 0; m < modes.size(); ++m) {
                time_frame([&] { renderer.render(scenes[m], target); }, timers[m], results[m]);
            }
            if (!options.json && frame % 5 == 0) std::cerr << "." << std::flush;
        }
        renderer.render_baseline(scene, target);
        baseline.triangles = renderer.triangle_count();
        report.baseline = baseline;
        // The error of each mode, from one more frame each, read back.
        for (std::size_t m = 0; m < modes.size(); ++m) {
            renderer.render(scenes[m], target);
            BenchResult& result = results[m];
            result.mode = modes[m].name;
            result.triangles = renderer.triangle_count();
            const Image actual = target.read_pixels();
            result.interior = error_stats(actual, expected, interior);
            result.silhouette = error_stats(actual, expected, silhouette);
            report.results.push_back(std::move(result));
        }
        if (!options.json) std::cerr << std::endl;

        std::cout << (options.json ? to_json(report) : format_table(report));
        for (const auto& [path, text] : {std::pair{options.csv, to_csv(report)}, std::pair{options.plot, to_svg(report)}}) {
            if (path.empty()) continue;
            if (auto failure = write_file_atomically(path, text)) {
                std::cerr << "phonglab bench: " << path << ": cannot write: " << failure->describe() << '\n';
                return 2;
            }
        }
    } catch (const gl::GlError& e) {
        std::cerr << "phonglab bench: " << e.what() << '\n';
        return 1;
    }
    return 0;
}

}  // namespace phonglab

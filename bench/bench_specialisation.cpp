#include "bench/bench_specialisation.hpp"

#include "bench/bench_report.hpp"
#include "bench/bench_scenes.hpp"
#include "renderer/gl/debug.hpp"
#include "renderer/gl/offscreen_target.hpp"
#include "renderer/gl/phong_renderer.hpp"
#include "renderer/headless/headless_context.hpp"
#include "core/imaging/image_compare.hpp"
#include "core/scene/params.hpp"
#include "renderer/shader_features.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

namespace phonglab {
namespace {

std::string format_ms(double ms) {
    char text[32];
    std::snprintf(text, sizeof text, "%.2f", ms);
    return text;
}

// One scene's result: median frame times, how far the two pictures differ, and the speed
// check of its specialised program.
struct SpecialisationRow {
    double specialised_ms, generic_ms;
    int max_delta;
    std::string features;
    std::optional<gl::PhongRenderer::SpeedCheck> check;
};

// The two renderers: the specialised one with the speed check on, as in the editor (each
// specialised program is timed against the generic one at its first draw, built again while it
// is not clearly faster, the fastest build kept, and left to the generic program if no build is
// faster: phong_renderer.hpp, set_speed_check), and the generic one.
struct Renderers {
    gl::PhongRenderer specialised, generic;
    Renderers() {
        generic.set_shader_mode(ShaderMode::Generic);
        specialised.set_speed_check(true);
    }
};

// Each scene's frame times, [scene][0] specialised and [scene][1] generic: two warm-up frames
// each (compilation, mesh upload), then `frames` timed round-robin with glFinish.
std::vector<std::array<std::vector<double>, 2>> time_scenes(Renderers& renderers,
                                                            const gl::OffscreenTarget& target,
                                                            const std::vector<BenchScene>& scenes,
                                                            int frames, bool quiet) {
    gl::PhongRenderer* order[2] = {&renderers.specialised, &renderers.generic};
    std::vector<std::array<std::vector<double>, 2>> times(scenes.size());
    const auto frame = [&](gl::PhongRenderer& r, const Scene& s) {
        const auto start = std::chrono::steady_clock::now();
        r.render(s, target);
        glFinish();
        return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
            .count();
    };
    for (int f = 0; f < frames + 2; ++f) {
        for (std::size_t s = 0; s < scenes.size(); ++s) {
            for (int r = 0; r < 2; ++r) {
                const double ms = frame(*order[r], scenes[s].scene);
                if (f >= 2) times[s][std::size_t(r)].push_back(ms);
            }
        }
        if (!quiet && f % 5 == 0) std::cerr << "." << std::flush;
    }
    if (!quiet) std::cerr << std::endl;
    return times;
}

// One row per scene: the times, both pictures drawn once more and compared, the speed check.
std::vector<SpecialisationRow> measure_rows(Renderers& renderers, const std::vector<BenchScene>& scenes,
                                            int width, int height, int frames, bool quiet) {
    const gl::OffscreenTarget target(width, height);
    const auto times = time_scenes(renderers, target, scenes, frames, quiet);
    std::vector<SpecialisationRow> rows;
    for (std::size_t s = 0; s < scenes.size(); ++s) {
        renderers.specialised.render(scenes[s].scene, target);
        const Image a = target.read_pixels();
        renderers.generic.render(scenes[s].scene, target);
        const Image b = target.read_pixels();
        const Comparison c =
            compare_images(a, b,
                           std::vector<PixelRegion>(std::size_t(width) * std::size_t(height),
                                                    PixelRegion::Interior));
        rows.push_back({summarize(times[s][0]).median, summarize(times[s][1]).median, c.interior.max_delta,
                        describe(shader_features(scenes[s].scene, ShaderMode::Specialised)),
                        std::nullopt});
        for (const auto& check : renderers.specialised.speed_checks()) {
            if (check.features == rows.back().features) rows.back().check = check;
        }
    }
    return rows;
}

void print_json(const std::string& size_text, int frames, const std::string& renderer_name,
                const std::vector<BenchScene>& scenes, const std::vector<SpecialisationRow>& rows) {
    nlohmann::json out;
    out["size"] = size_text;
    out["frames"] = frames;
    out["gl_renderer"] = renderer_name;
    for (std::size_t s = 0; s < rows.size(); ++s) {
        out["rows"].push_back({{"scene", scenes[s].name},
                               {"features", rows[s].features},
                               {"specialised_ms", rows[s].specialised_ms},
                               {"generic_ms", rows[s].generic_ms},
                               {"speedup", rows[s].generic_ms / rows[s].specialised_ms},
                               {"max_delta_levels", rows[s].max_delta}});
        if (const auto& check = rows[s].check) {
            out["rows"].back()["speed_check"] = {
                {"generic_ms", check->generic_ms},
                {"specialised_ms", check->specialised_ms},
                {"builds", check->specialised_ms.size()},
                {"kept_build", check->kept_specialised ? nlohmann::json(check->kept_build)
                                                       : nlohmann::json(nullptr)},
                {"kept_specialised", check->kept_specialised}};
        }
    }
    std::cout << out.dump(2) << '\n';
}

void print_speed_checks(const std::vector<BenchScene>& scenes, const std::vector<SpecialisationRow>& rows) {
    std::printf("\nSpeed check at each specialised program's first draw (best of %d draws, ms):\n",
                gl::PhongRenderer::kSpeedCheckDraws);
    for (std::size_t s = 0; s < rows.size(); ++s) {
        const auto& check = rows[s].check;
        if (!check) {
            std::printf("  %-34s not checked\n", scenes[s].name);
            continue;
        }
        std::string builds;
        for (const double ms : check->specialised_ms)
            builds += (builds.empty() ? "" : ", ") + format_ms(ms);
        std::printf("  %-34s generic %s; specialised %s: %s\n", scenes[s].name,
                    format_ms(check->generic_ms).c_str(), builds.c_str(),
                    !check->kept_specialised ? "no build faster: drawn by the generic program"
                    : check->specialised_ms.size() == 1
                        ? "kept"
                        : ("kept build " + std::to_string(check->kept_build + 1)).c_str());
    }
}

void print_table(int width, int height, int frames, const std::string& renderer_name,
                 const std::vector<BenchScene>& scenes, const std::vector<SpecialisationRow>& rows) {
    std::printf(
        "phonglab bench --specialisation: %dx%d, the default sphere (L4), median of %d frames "
        "each, timed\n"
        "round-robin with glFinish, on %s.\n"
        "Specialised: a program for exactly the scene (lights unrolled, terms that are off or "
        "black left\n"
        "out). Generic: the über-shader, %d lights of any type in a loop, terms behind "
        "uniforms.\n\n",
        width, height, frames, renderer_name.c_str(), kMaxLights);
    std::printf("%-34s %16s %12s %9s %10s\n", "scene", "specialised ms", "generic ms", "speedup",
                "max |d|");
    for (std::size_t s = 0; s < rows.size(); ++s) {
        std::printf("%-34s %16.2f %12.2f %8.2fx %10d\n", scenes[s].name, rows[s].specialised_ms,
                    rows[s].generic_ms, rows[s].generic_ms / rows[s].specialised_ms,
                    rows[s].max_delta);
    }
    std::printf("\nmax |d|: the largest difference between the two pictures, in 8-bit levels.\n");
    print_speed_checks(scenes, rows);
}

}  // namespace

int run_specialisation_bench(const std::string& size_text, int frames, bool json) {
    const auto size = parse_image_size(size_text);
    if (!size) {
        std::cerr << "phonglab bench: --size: expected WIDTHxHEIGHT such as 1024x1024, got \""
                  << size_text << "\"\n";
        return 2;
    }
    const auto [width, height] = *size;
    const std::vector<BenchScene> scenes = specialisation_bench_scenes();
    std::vector<SpecialisationRow> rows;
    std::string renderer_name;
    try {
        HeadlessGl gl = create_headless_context();
        renderer_name = renderer_and_backend(gl);
        Renderers renderers;
        rows = measure_rows(renderers, scenes, width, height, frames, json);
    } catch (const gl::GlError& e) {
        std::cerr << "phonglab bench --specialisation: " << e.what() << '\n';
        return 1;
    }
    if (json) {
        print_json(size_text, frames, renderer_name, scenes, rows);
    } else {
        print_table(width, height, frames, renderer_name, scenes, rows);
    }
    return 0;
}

}  // namespace phonglab

#include "bench/bench_stability.hpp"

#include "bench/bench_report.hpp"
#include "renderer/gl/offscreen_target.hpp"
#include "renderer/gl/phong_renderer.hpp"
#include "renderer/gl/renderer_seams.hpp"
#include "renderer/gl/shading_probe.hpp"
#include "core/imaging/image_compare.hpp"
#include "renderer/reference/reference_renderer.hpp"
#include "renderer/headless/headless_context.hpp"
#include "core/scene/params.hpp"
#include "renderer/reference/stability.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <string>
#include <thread>
#include <vector>

namespace phonglab {
namespace {

using stability::PowerError;
using stability::ShadingInput;

// A whole picture: the sphere at 512x512, drawn with either form, against the same-triangles
// reference in double; frames timed round-robin with glFinish.
struct PictureRow {
    double shininess;
    ErrorStats naive, stable;
    double naive_ms = 0.0, stable_ms = 0.0;
};

struct StabilityRow {
    double shininess;
    PowerForm form;
    PowerError cpu, gpu;
    double cpu_ns = 0.0;  // median ns per CPU float evaluation
};

// The median of 5 timed passes over the inputs, in ns per evaluation.
double time_cpu(const std::vector<ShadingInput>& inputs, double shininess, PowerForm form) {
    std::vector<double> ns;
    double sink = 0.0;
    for (int pass = 0; pass < 5; ++pass) {
        const auto start = std::chrono::steady_clock::now();
        const std::vector<double> out = stability::cpu_float_specular(inputs, shininess, form);
        const std::chrono::duration<double, std::nano> elapsed =
            std::chrono::steady_clock::now() - start;
        sink += out.front();
        ns.push_back(elapsed.count() / double(inputs.size()));
    }
    std::nth_element(ns.begin(), ns.begin() + 2, ns.end());
    return sink >= 0.0 ? ns[2] : 0.0;
}

std::string levels(double factor_error) {
    char text[32];
    std::snprintf(text, sizeof text, "%.3f", factor_error * 255.0);
    return text;
}

// One row per shininess and form: the float specular factor's error on the CPU and on the GPU
// (through the shading probe), and the CPU's time per evaluation.
std::vector<StabilityRow> measure_power_rows(gl::ShadingProbe& probe, const std::vector<double>& shininesses,
                                            int points) {
    std::vector<StabilityRow> rows;
    for (double sh : shininesses) {
        const std::vector<ShadingInput> inputs = stability::highlight_inputs(sh, points, 20261213);
        Material m;
        m.shininess = static_cast<float>(sh);
        Light light;
        light.direction = stability::kHighlightLight;
        for (PowerForm form : {PowerForm::Naive, PowerForm::Stable}) {
            StabilityRow row{sh, form, {}, {}};
            row.cpu =
                stability::power_error(inputs, stability::cpu_float_specular(inputs, sh, form), sh);
            gl::ProbeSettings settings;
            settings.power = form;
            std::vector<double> gpu;
            for (const glm::vec4& r : probe.evaluate(m, light, inputs, settings))
                gpu.push_back(double(r.w));
            row.gpu = stability::power_error(inputs, gpu, sh);
            row.cpu_ns = time_cpu(inputs, sh, form);
            rows.push_back(row);
        }
    }
    return rows;
}

constexpr int kPictureSide = 512, kPictureFrames = 15;

// The default sphere at shininess `sh`, drawn by both renderers into `target`: each picture's
// error against the same-triangles reference, and the median of kPictureFrames frames each
// (after 2 warm-up frames), timed round-robin with glFinish.
PictureRow measure_picture(gl::PhongRenderer& naive, gl::PhongRenderer& stable,
                           const gl::OffscreenTarget& target, double sh) {
    constexpr int kSide = kPictureSide;
    Scene scene;
    scene.material.shininess = static_cast<float>(sh);
    scene.lights[0].direction = {0.2f, 0.3f, 1.0f};  // the highlight well inside the disc
    const ReferenceImage reference =
        render_reference(scene, kSide, kSide, ReferenceGeometry::SameTriangles);
    const Image expected = encode_reference(reference, scene.output);
    std::vector<std::uint8_t> interior;
    for (PixelRegion r : classify_regions(kSide, kSide, reference.covered))
        interior.push_back(r == PixelRegion::Interior);
    PictureRow row{sh, {}, {}};
    std::vector<double> times[2];
    for (int frame = 0; frame < kPictureFrames + 2; ++frame) {
        for (int which = 0; which < 2; ++which) {
            const auto start = std::chrono::steady_clock::now();
            (which == 0 ? naive : stable).render(scene, target);
            glFinish();
            const std::chrono::duration<double, std::milli> ms =
                std::chrono::steady_clock::now() - start;
            if (frame >= 2) times[which].push_back(ms.count());  // 2 warm-up frames
        }
    }
    naive.render(scene, target);
    row.naive = error_stats(target.read_pixels(), expected, interior);
    stable.render(scene, target);
    row.stable = error_stats(target.read_pixels(), expected, interior);
    row.naive_ms = summarize(times[0]).median;
    row.stable_ms = summarize(times[1]).median;
    return row;
}

std::vector<PictureRow> measure_pictures() {
    gl::PhongRenderer naive, stable;
    gl::RendererSeams(naive).set_power_form(PowerForm::Naive);
    const gl::OffscreenTarget target(kPictureSide, kPictureSide);
    std::vector<PictureRow> pictures;
    for (double sh : {1e3, 1e4, 1e5})
        pictures.push_back(measure_picture(naive, stable, target, sh));
    return pictures;
}

const char* form_name(PowerForm f) { return f == PowerForm::Naive ? "naive" : "stable"; }

void print_json(int points, const std::string& renderer, const std::vector<StabilityRow>& rows,
                const std::vector<PictureRow>& pictures) {
    nlohmann::json out;
    out["points_per_shininess"] = points;
    out["gl_renderer"] = renderer;
    out["max_shininess"] = kMaxShininess;
    for (const StabilityRow& r : rows) {
        out["rows"].push_back({{"shininess", r.shininess},
                               {"form", form_name(r.form)},
                               {"cpu_float", {{"max", r.cpu.max}, {"mean", r.cpu.mean}}},
                               {"gpu", {{"max", r.gpu.max}, {"mean", r.gpu.mean}}},
                               {"cpu_ns_per_evaluation", r.cpu_ns}});
    }
    for (const PictureRow& p : pictures) {
        out["pictures"].push_back({{"shininess", p.shininess},
                                   {"naive",
                                    {{"max_levels", p.naive.max_delta},
                                     {"mean_levels", p.naive.mean_delta},
                                     {"frame_ms", p.naive_ms}}},
                                   {"stable",
                                    {{"max_levels", p.stable.max_delta},
                                     {"mean_levels", p.stable.mean_delta},
                                     {"frame_ms", p.stable_ms}}}});
    }
    std::cout << out.dump(2) << '\n';
}

void print_power_table(int points, const std::string& renderer, const std::vector<StabilityRow>& rows) {
    std::printf(
        "phonglab bench --stability: the specular factor max(r.v, 0)^sh computed in float, "
        "against\n"
        "double on the same float inputs: %d points per shininess across each highlight (factor\n"
        "from 1 down to e^-20), l = (0, 0, 1), random n. GPU: %s, through the shading probe.\n"
        "Naive: pow(max(r.v, 0), sh). Stable: 1 - r.v = |r - v|^2 / 2, then exp(sh log(1 - d)).\n"
        "Levels: the error in 8-bit levels where s_s m_s = 1.\n\n",
        points, renderer.c_str());
    std::printf("%-10s %-7s %13s %13s %8s %13s %13s %8s %9s\n", "shininess", "form", "CPU max|d|",
                "CPU mean|d|", "levels", "GPU max|d|", "GPU mean|d|", "levels", "CPU ns");
    for (const StabilityRow& r : rows) {
        char sh[32];
        std::snprintf(sh, sizeof sh, "%g%s", r.shininess, r.shininess > kMaxShininess ? "*" : "");
        std::printf("%-10s %-7s %13.3e %13.3e %8s %13.3e %13.3e %8s %9.1f\n", sh, form_name(r.form),
                    r.cpu.max, r.cpu.mean, levels(r.cpu.max).c_str(), r.gpu.max, r.gpu.mean,
                    levels(r.gpu.max).c_str(), r.cpu_ns);
    }
    std::printf(
        "\n* beyond the domain (shininess is at most %g): shown for the trend.\n"
        "Stable over naive, max |d|:",
        kMaxShininess);
    for (std::size_t i = 0; i + 1 < rows.size(); i += 2) {
        std::printf(" sh %g: CPU %.0fx, GPU %.0fx;", rows[i].shininess,
                    rows[i].cpu.max / std::max(rows[i + 1].cpu.max, 1e-300),
                    rows[i].gpu.max / std::max(rows[i + 1].gpu.max, 1e-300));
    }
}

void print_picture_table(const std::vector<PictureRow>& pictures) {
    std::printf(
        "\n\nWhole pictures: the default sphere (L4) at 512x512, l = (0.2, 0.3, 1), against the "
        "same-triangles\n"
        "reference in double; interior pixels, 8-bit levels; median frame of %d, with "
        "glFinish.\n\n",
        15);
    std::printf("%-10s %14s %14s %12s %14s %14s %12s %8s\n", "shininess", "naive max", "naive mean",
                "naive ms", "stable max", "stable mean", "stable ms", "ratio");
    for (const PictureRow& p : pictures) {
        std::printf("%-10g %14d %14.2e %12.2f %14d %14.2e %12.2f %8.2f\n", p.shininess,
                    p.naive.max_delta, p.naive.mean_delta, p.naive_ms, p.stable.max_delta,
                    p.stable.mean_delta, p.stable_ms, p.stable_ms / p.naive_ms);
    }
}

}  // namespace

int run_stability_bench(bool json, int points) {
    const std::vector<double> shininesses{1e3, 1e4, 1e5, 1e6};
    std::vector<StabilityRow> rows;
    std::vector<PictureRow> pictures;
    std::string renderer;
    try {
        HeadlessGl gl = create_headless_context();
        renderer = renderer_and_backend(gl);
        gl::ShadingProbe probe;
        rows = measure_power_rows(probe, shininesses, points);
        pictures = measure_pictures();
    } catch (const gl::GlError& e) {
        std::cerr << "phonglab bench --stability: " << e.what() << '\n';
        return 1;
    }
    if (json) {
        print_json(points, renderer, rows, pictures);
        return 0;
    }
    print_power_table(points, renderer, rows);
    print_picture_table(pictures);
    return 0;
}

}  // namespace phonglab

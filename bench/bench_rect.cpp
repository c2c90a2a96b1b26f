#include "bench/bench_rect.hpp"

#include "bench/bench_report.hpp"
#include "core/imaging/flip.hpp"
#include "core/imaging/image_compare.hpp"
#include "core/scene/params.hpp"
#include "renderer/gl/debug.hpp"
#include "renderer/gl/offscreen_target.hpp"
#include "renderer/gl/phong_renderer.hpp"
#include "renderer/headless/headless_context.hpp"
#include "renderer/reference/rect_budget.hpp"
#include "renderer/reference/reference_renderer.hpp"

#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

namespace phonglab {
namespace {

struct RectMethod {
    std::string name;
    RectMode mode;
    int grid;
};

std::vector<RectMethod> methods() {
    std::vector<RectMethod> out{{"exact", RectMode::Exact, 1}, {"point", RectMode::Point, 1}};
    for (const int n : {1, 2, 4, 8, 16}) out.push_back({"grid " + std::to_string(n), RectMode::Grid, n});
    return out;
}

// The sphere under one rect light above and in front of it, facing it, `side` on a side.
Scene rect_scene(double side, float shininess) {
    Scene scene;
    Light light;
    light.type = LightType::Rect;
    light.position = {0.0f, 1.6f, 1.2f};
    const float s = float(side);
    light.edge_u = {s, 0.0f, 0.0f};
    light.edge_v = {0.0f, -0.6f * s, 0.8f * s};  // u x v faces the sphere
    light.ambient = glm::vec3(0.0f);
    light.diffuse = light.specular = glm::vec3(float(3.0 / (side * side > 1.0 ? 1.0 : side * side)));
    scene.lights = {light};
    scene.material.shininess = shininess;
    scene.quality.exact_sphere = true;  // no tessellation error: what differs is the light's
    return scene;
}

struct Row {
    double side = 0;
    float shininess = 0;
    std::string method;
    std::vector<double> ms;
    int max_error = 0;
    double mean_error = 0;
    double flip = 0;
};

void print_table(const std::vector<Row>& rows, int w, int h, int frames, const std::string& renderer) {
    std::printf("phonglab bench --rect: %dx%d, the exact sphere under one side x side rect light 2 units away, "
                "facing it,\nmedian of %d frames each, round-robin per scene, on %s.\n"
                "Error: against the exact integrals in double on the analytic sphere (interior pixels, 8-bit "
                "levels) and the picture's mean LDR-FLIP.\n\n",
                w, h, frames, renderer.c_str());
    std::printf("%-6s %-5s %-18s %10s %9s %8s %9s %8s\n", "side", "sh", "mode", "median ms", "vs exact", "int max",
                "int mean", "FLIP");
    double exact_ms = 0;
    for (const Row& r : rows) {
        const double median = summarize(r.ms).median;
        if (r.method == "exact") exact_ms = median;
        std::printf("%-6.2f %-5.0f %-18s %10.3f %8.2fx %8d %9.3f %8.4f\n", r.side, double(r.shininess), r.method.c_str(),
                    median, median / exact_ms, r.max_error, r.mean_error, r.flip);
    }
}

}  // namespace

int run_rect_bench(const std::string& size_text, int frames, bool json) {
    const auto size = parse_image_size(size_text);
    if (!size) {
        std::cerr << "phonglab bench: --size: expected WIDTHxHEIGHT such as 256x256, got \"" << size_text << "\"\n";
        return 2;
    }
    const auto [w, h] = *size;
    std::vector<Row> rows;
    std::string renderer_name;
    try {
        HeadlessGl gl = create_headless_context();
        renderer_name = renderer_and_backend(gl);
        gl::PhongRenderer renderer;
        const gl::OffscreenTarget target(w, h);
        const std::vector<RectMethod> all = methods();
        for (const double side : {0.25, 1.0, 3.0}) {
            for (const float sh : {8.0f, 64.0f, 512.0f}) {
                const Scene base = rect_scene(side, sh);
                const ReferenceImage truth = render_reference(base, w, h, ReferenceGeometry::Analytic);
                const Image expected = encode_reference(truth, base.output);
                const std::vector<PixelRegion> regions = reference_regions(truth);
                std::vector<Scene> scenes;
                std::vector<std::string> names;
                for (const RectMethod& m : all) {
                    Scene s = base;
                    s.quality.rect_mode = m.mode;
                    s.quality.rect_grid = m.grid;
                    scenes.push_back(s);
                    names.push_back(m.name);
                }
                // What an accuracy budget draws (the shape's quality too), named by its rect mode.
                for (const double budget : {1.0, 4.0}) {
                    Scene s = base;
                    s.quality.max_error = budget;
                    const Scene drawn = drawn_scene_with_rect_lights(s, w, h, nullptr);
                    const std::string mode = drawn.quality.rect_mode == RectMode::Grid
                                                 ? "grid " + std::to_string(drawn.quality.rect_grid)
                                                 : std::string(to_string(drawn.quality.rect_mode));
                    scenes.push_back(s);
                    names.push_back("budget " + std::to_string(int(budget)) + ": " + mode);
                }
                for (const Scene& s : scenes) {
                    renderer.render(s, target);  // compile and warm up
                    glFinish();
                }
                std::vector<Row> block(scenes.size());
                for (int f = 0; f < frames; ++f) {
                    for (std::size_t i = 0; i < scenes.size(); ++i) {
                        const auto start = std::chrono::steady_clock::now();
                        renderer.render(scenes[i], target);
                        glFinish();
                        block[i].ms.push_back(
                            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
                    }
                }
                for (std::size_t i = 0; i < scenes.size(); ++i) {
                    renderer.render(scenes[i], target);
                    const Image actual = target.read_pixels();
                    const Comparison c = compare_images(actual, expected, regions);
                    block[i].side = side;
                    block[i].shininess = sh;
                    block[i].method = names[i];
                    block[i].max_error = c.interior.max_delta;
                    block[i].mean_error = c.interior.mean_delta;
                    block[i].flip = flip_mean(ldr_flip(expected, actual).error);
                    rows.push_back(block[i]);
                }
                if (!json) std::cerr << "." << std::flush;
            }
        }
        if (!json) std::cerr << std::endl;
    } catch (const gl::GlError& e) {
        std::cerr << "phonglab bench --rect: " << e.what() << '\n';
        return 1;
    }
    if (json) {
        nlohmann::ordered_json out;
        out["size"] = size_text;
        out["frames"] = frames;
        out["renderer"] = renderer_name;
        for (const Row& r : rows) {
            out["rows"].push_back({{"side", r.side}, {"shininess", r.shininess}, {"mode", r.method},
                                   {"median_ms", summarize(r.ms).median}, {"interior_max", r.max_error},
                                   {"interior_mean", r.mean_error}, {"flip_mean", r.flip}});
        }
        std::cout << out.dump(2) << '\n';
    } else {
        print_table(rows, w, h, frames, renderer_name);
    }
    return 0;
}

}  // namespace phonglab

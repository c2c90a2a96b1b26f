#include "bench/bench_budget.hpp"

#include "bench/bench_report.hpp"
#include "bench/bench_scenes.hpp"
#include "core/geometry/mesh.hpp"
#include "core/geometry/mesh_obj.hpp"
#include "core/imaging/image_compare.hpp"
#include "core/scene/quality_budget.hpp"
#include "renderer/gl/debug.hpp"
#include "renderer/gl/offscreen_target.hpp"
#include "renderer/gl/phong_renderer.hpp"
#include "renderer/headless/headless_context.hpp"
#include "renderer/reference/reference_renderer.hpp"

#include <glad/gl.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace phonglab {

std::vector<Light> budget_spot_lights() {
    std::vector<Light> lights(3);
    lights[0].type = LightType::Point;
    lights[0].position = {1.5f, 1.5f, 2.0f};
    for (int i = 1; i < 3; ++i) {
        Light& spot = lights[std::size_t(i)];
        spot.type = LightType::Spot;
        spot.position = {i == 1 ? -2.0f : 2.0f, 0.5f, 2.5f};
        spot.direction = spot.position;
        spot.inner_deg = 20.0f;
        spot.outer_deg = 30.0f;
        spot.diffuse = spot.specular = glm::vec3(0.6f);
    }
    return lights;
}

namespace {

// One way of drawing a scene by hand: what the selector chooses among.
struct Candidate {
    ShadingFrequency frequency = ShadingFrequency::Fragment;
    int level = 0;
    bool exact = false;
    bool operator==(const Candidate&) const = default;
};

std::string name_of(const Candidate& c) {
    if (c.exact) return c.level > 0 ? "exact/L" + std::to_string(c.level) : "exact";  // the teapot's or torus's, the sphere's
    return std::string(to_string(c.frequency)) + "/L" + std::to_string(c.level);
}

struct Measured {
    Candidate candidate;
    double ms = 0;
    int max_error = 0;  // interior max against the truth, 8-bit levels
};

// The outline's mean |delta| against a perfectly antialiased edge (encode_truth_with_smooth_edges,
// 4x4 samples a pixel) of the quality the interior budget 1 chooses, drawn with 1, 4 and 8 MSAA
// samples (as many as the driver gives: `samples`), and what the silhouette model predicted.
struct EdgeMeasured {
    bool measured = false;  // the teapot has no analytic outline to supersample
    double contrast = 0;
    std::array<double, 3> mean{};  // 1, 4, 8 samples
    std::array<int, 3> samples{};  // what the driver drew for each
};

constexpr int kSampleCounts[] = {1, 4, 8};

int sample_index(int samples) { return samples >= 8 ? 2 : samples >= 4 ? 1 : 0; }

struct BudgetScene {
    std::string name;
    Scene scene;
    int size = 0;
    std::shared_ptr<const CustomMesh> mesh;  // an OBJ drawn instead of the shape (its own truth)
};

// The OBJ meshes of the sweep: the Stanford bunny (bench/data/bunny.obj, a real scan's 3674
// triangles with the loader's smooth normals), and three meshes of the analytic shapes as an OBJ
// would hold them (their triangles and corner normals, drawn as meshes: their truth is
// themselves). Empty where the bunny's file is not found (a build run away from its source).
std::vector<std::pair<std::string, std::shared_ptr<const CustomMesh>>> obj_meshes() {
    std::vector<std::pair<std::string, std::shared_ptr<const CustomMesh>>> out;
    const std::string bunny_path = std::string(PHONGLAB_BENCH_DATA_DIR) + "/bunny.obj";
    ObjLoadResult bunny = load_obj(bunny_path);
    if (!bunny.mesh.ok()) {
        std::cerr << "phonglab bench --budget: " << bunny_path << ": " << bunny.mesh.error().message
                  << " (the OBJ scenes are left out)\n";
        return out;
    }
    out.emplace_back("OBJ bunny", std::make_shared<const CustomMesh>(make_custom_mesh("bench-bunny", std::move(*bunny.mesh))));
    out.emplace_back("OBJ sphere L3", std::make_shared<const CustomMesh>(make_custom_mesh("bench-sphere-3", make_mesh(Shape::Sphere, 3))));
    out.emplace_back("OBJ sphere L6", std::make_shared<const CustomMesh>(make_custom_mesh("bench-sphere-6", make_mesh(Shape::Sphere, 6))));
    out.emplace_back("OBJ torus L5", std::make_shared<const CustomMesh>(make_custom_mesh("bench-torus-5", make_mesh(Shape::Torus, 5))));
    return out;
}


std::vector<BudgetScene> grid(bool quick) {
    std::vector<BudgetScene> scenes;
    const auto add = [&](const std::string& name, Scene scene, int size,
                         std::shared_ptr<const CustomMesh> mesh = nullptr) {
        scenes.push_back({name + " " + std::to_string(size) + "px", scene, size, std::move(mesh)});
    };
    if (quick) {
        Scene torus;
        torus.shape = Shape::Torus;
        add("torus sh 32", torus, 48);
        add("sphere sh 32", Scene{}, 48);
        return scenes;
    }
    for (const int size : {64, 256, 1024})
    for (const float sh : {4.0f, 32.0f, 256.0f, 2000.0f, 100000.0f})
    for (const int shape : {0, 1, 2, 3, 4})
    for (const bool spots : {false, true})
    for (const bool above : {false, true}) {
        Scene s;
        s.material.shininess = sh;
        std::string name = shape == 0   ? "sphere"
                           : shape == 1 ? "torus"
                           : shape == 2 ? "cube"
                           : shape == 3 ? "squashed sphere"
                                        : "teapot";
        s.shape = shape == 1 ? Shape::Torus : shape == 2 ? Shape::Cube : shape == 4 ? Shape::Teapot : Shape::Sphere;
        if (shape == 3) s.transform.scale = {1.0, 0.5, 1.0};
        if (spots) {
            s.lights = budget_spot_lights();
            name += ", point + 2 spots";
        }
        if (above) {
            s.camera.elevation_deg = 40;
            s.camera.azimuth_deg = 30;
            name += ", from above";
        }
        add(name + ", sh " + std::to_string(int(sh)), s, size);
    }
    // OBJ meshes: at 64-2048 px, sh 4-2000, the default light or a point light and two spots.
    for (const auto& [mesh_name, mesh] : obj_meshes())
    for (const int size : {64, 256, 1024, 2048})
    for (const float sh : {4.0f, 32.0f, 256.0f, 2000.0f})
    for (const bool spots : {false, true}) {
        Scene s;
        s.material.shininess = sh;
        s.camera.elevation_deg = 20;
        s.camera.azimuth_deg = 30;
        if (spots) s.lights = budget_spot_lights();
        add(mesh_name + (spots ? ", point + 2 spots" : "") + ", sh " + std::to_string(int(sh)), s, size, mesh);
    }
    // 2048 px: the three curved shapes at sh 32 and 2000.
    for (const int shape : {0, 1, 4})
    for (const float sh : {32.0f, 2000.0f}) {
        Scene s;
        s.material.shininess = sh;
        s.shape = shape == 1 ? Shape::Torus : shape == 4 ? Shape::Teapot : Shape::Sphere;
        add(std::string(shape == 0 ? "sphere" : shape == 1 ? "torus" : "teapot") + ", sh " + std::to_string(int(sh)), s, 2048);
    }
    // Eight lights of every type (bench --specialisation's: 1 directional, 4 point, 3 spot lights
    // of different colours and cones) on the four analytic shapes.
    const Scene eight = specialisation_bench_scenes()[1].scene;
    for (const int size : {64, 256})
    for (const float sh : {32.0f, 2000.0f})
    for (const int shape : {0, 1, 2, 3}) {
        Scene s = eight;
        s.material.shininess = sh;
        s.shape = shape == 1 ? Shape::Torus : shape == 2 ? Shape::Cube : Shape::Sphere;
        if (shape == 3) s.transform.scale = {1.0, 0.5, 1.0};
        const std::string name = shape == 0 ? "sphere" : shape == 1 ? "torus" : shape == 2 ? "cube" : "squashed sphere";
        add(name + ", 8 lights, sh " + std::to_string(int(sh)), s, size);
    }
    return scenes;
}

std::vector<Candidate> candidates(const BudgetScene& s) {
    const Scene& scene = s.scene;
    std::vector<Candidate> out;
    if (s.mesh) {
        // An OBJ is its own triangles, whatever the level: the three frequencies.
        for (const ShadingFrequency f : {ShadingFrequency::Flat, ShadingFrequency::Vertex, ShadingFrequency::Fragment})
            out.push_back({f, scene.tessellation, false});
        return out;
    }
    if (scene.shape == Shape::Sphere) out.push_back({ShadingFrequency::Fragment, 0, true});
    for (const ShadingFrequency f : {ShadingFrequency::Flat, ShadingFrequency::Vertex, ShadingFrequency::Fragment}) {
        for (int level = kMinTessellation; level <= kMaxTessellation; ++level) out.push_back({f, level, false});
    }
    // The exact teapot on each level's triangles (levels 0 to 2 draw the same ones), and the
    // exact torus on each level's.
    if (scene.shape == Shape::Teapot || scene.shape == Shape::Torus) {
        for (int level = scene.shape == Shape::Teapot ? 2 : kMinTessellation; level <= kMaxTessellation; ++level)
            out.push_back({ShadingFrequency::Fragment, level, true});
    }
    return out;
}

Scene drawn_by_hand(Scene scene, const Candidate& c) {
    scene.quality.max_error = 0;
    scene.quality.auto_tessellation = false;
    scene.quality.frequency = c.frequency;
    scene.quality.exact_sphere = scene.quality.exact_teapot = scene.quality.exact_torus = c.exact;  // (each only on its shape)
    scene.tessellation = c.level;
    return scene;
}

// The median of at least `frames` timed draws, and of as many more as 20 ms of them take (up to
// 200): a 64x64 picture draws in 0.1 ms, where three draws' median is mostly noise.
double median_ms(gl::PhongRenderer& renderer, const Scene& scene, const gl::OffscreenTarget& target, int frames,
                 const CustomMesh* mesh) {
    constexpr double kMinTotalMs = 20.0;
    constexpr int kMaxFrames = 200;
    std::vector<double> times;
    double total = 0;
    for (int f = 0; f < 2 || int(times.size()) < frames || (total < kMinTotalMs && int(times.size()) < kMaxFrames); ++f) {
        const auto start = std::chrono::steady_clock::now();
        renderer.render(scene, target, mesh);
        glFinish();
        const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
        if (f < 2) continue;  // the first two: compilation, upload, llvmpipe's JIT
        times.push_back(ms);
        total += ms;
    }
    return summarize(times).median;
}

double percentile(std::vector<double> v, double p);

EdgeMeasured measure_edges(gl::PhongRenderer& renderer, const BudgetScene& s, const ReferenceImage& truth,
                           const gl::OffscreenTarget& target, int max_samples) {
    EdgeMeasured out;
    if (s.mesh || !has_analytic_form(s.scene.shape)) return out;
    out.measured = true;
    out.contrast = outline_contrast(s.scene);
    const Image expected = encode_truth_with_smooth_edges(drawn_by_hand(s.scene, {}), truth, 4);
    const std::vector<PixelRegion> outline = classify_regions(truth.width, truth.height, truth.covered);
    Scene scene = s.scene;
    scene.quality.max_error = 1;
    for (int i = 0; i < 3; ++i) {
        scene.quality.msaa = kSampleCounts[i];
        out.samples[std::size_t(i)] = std::min(kSampleCounts[i], max_samples);
        renderer.render(scene, target);
        out.mean[std::size_t(i)] = compare_images(target.read_pixels(), expected, outline).silhouette.mean_delta;
    }
    return out;
}

std::vector<Measured> measure_scene(gl::PhongRenderer& renderer, const BudgetScene& s, int frames,
                                    EdgeMeasured* edges, int max_samples) {
    const gl::OffscreenTarget target(s.size, s.size);
    const ReferenceImage truth =
        render_reference(drawn_by_hand(s.scene, {}), s.size, s.size, ReferenceGeometry::Analytic, s.mesh.get());
    const Image expected = encode_reference(truth, s.scene.output);
    const std::vector<PixelRegion> regions = reference_regions(truth);
    std::vector<Measured> out;
    for (const Candidate& c : candidates(s)) {
        const Scene scene = drawn_by_hand(s.scene, c);
        Measured m{c, median_ms(renderer, scene, target, frames, s.mesh.get()), 0};
        renderer.render(scene, target, s.mesh.get());
        m.max_error = compare_images(target.read_pixels(), expected, regions).interior.max_delta;
        out.push_back(m);
    }
    if (edges) *edges = measure_edges(renderer, s, truth, target, max_samples);
    return out;
}

// The silhouette budget's verdicts: for budgets 1-8, the samples choose_samples picks against the
// fewest that measured within the budget.
struct EdgeVerdict {
    std::string scene;
    double budget = 0;
    int chosen = 1, fewest = 0;  // fewest: 0 where none is within
    double error = 0;            // the chosen samples' measured mean
    bool model_met = true;
};

std::vector<EdgeVerdict> judge_edges(const BudgetScene& s, const EdgeMeasured& e, int max_samples) {
    std::vector<EdgeVerdict> out;
    if (!e.measured) return out;
    for (const double budget : {1.0, 2.0, 4.0, 8.0}) {
        Scene scene = s.scene;
        scene.quality.max_edge_error = budget;
        const EdgeChoice c = choose_samples(scene, max_samples);
        EdgeVerdict v{s.name, budget, c.samples, 0, e.mean[std::size_t(sample_index(c.samples))], c.meets_budget};
        for (int i = 0; i < 3; ++i) {
            if (kSampleCounts[i] <= max_samples && e.mean[std::size_t(i)] <= budget) {
                v.fewest = kSampleCounts[i];
                break;
            }
        }
        out.push_back(v);
    }
    return out;
}

void report_edges(const std::vector<BudgetScene>& scenes, const std::vector<EdgeMeasured>& edges,
                  const std::vector<EdgeVerdict>& verdicts, int max_samples) {
    std::printf("\n%-52s %8s %8s %8s %8s\n", "scene: the outline's mean |delta|", "contrast", "1", "4", "8");
    for (std::size_t i = 0; i < scenes.size() && i < edges.size(); ++i) {
        const EdgeMeasured& e = edges[i];
        if (!e.measured) continue;
        std::printf("%-52s %8.1f %8.2f %8.2f %8.2f\n", scenes[i].name.c_str(), e.contrast, e.mean[0], e.mean[1], e.mean[2]);
    }
    std::vector<double> ratio[3];
    for (const EdgeMeasured& e : edges) {
        if (!e.measured || e.contrast <= 0) continue;
        for (int i = 0; i < 3; ++i) ratio[i].push_back(e.mean[std::size_t(i)] / e.contrast);
    }
    std::size_t within = 0, over_twice = 0, more = 0, unmet = 0;
    for (const EdgeVerdict& v : verdicts) {
        within += v.error <= v.budget;
        over_twice += v.error > 2 * v.budget;
        more += v.fewest > 0 && v.chosen > v.fewest;
        unmet += !v.model_met;
    }
    std::printf("\nsilhouette budget (the outline's mean |delta| against a 4x4-supersampled edge; the driver gives up to %d "
                "samples): %zu of %zu within budget, %zu over twice it, %zu with more samples than the fewest within it; "
                "the model said unmet: %zu\n",
                max_samples, within, verdicts.size(), over_twice, more, unmet);
    for (int i = 0; i < 3; ++i) {
        if (ratio[i].empty() || kSampleCounts[i] > max_samples) continue;
        std::printf("  outline mean / contrast at %d sample%s: median %.3f, p90 %.3f, max %.3f (the model's factor %.3f)\n",
                    kSampleCounts[i], kSampleCounts[i] > 1 ? "s" : "", percentile(ratio[i], 0.5), percentile(ratio[i], 0.9),
                    percentile(ratio[i], 1.0), edge_factor(kSampleCounts[i]));
    }
}

struct Verdict {
    std::string scene;
    double budget = 0;
    Measured chosen;
    std::optional<Measured> oracle;  // the fastest within the budget
    bool model_met = true;           // the selector thought its choice met the budget
};

constexpr double kBudgets[] = {1, 2, 4, 8};

std::vector<Verdict> judge(const BudgetScene& s, const std::vector<Measured>& measured) {
    std::vector<Verdict> out;
    for (const double budget : kBudgets) {
        Scene scene = s.scene;
        scene.quality.max_error = budget;
        const QualityChoice choice = choose_quality(scene, s.size, s.size, s.mesh.get());
        const bool exact = choice.exact_sphere || choice.exact_teapot || choice.exact_torus;
        const Candidate picked{exact ? ShadingFrequency::Fragment : choice.frequency, choice.exact_sphere ? 0 : choice.tessellation,
                               exact};
        Verdict v{s.name, budget, {}, std::nullopt, choice.meets_budget};
        for (const Measured& m : measured) {
            if (m.candidate == picked) v.chosen = m;
            if (m.max_error <= budget && (!v.oracle || m.ms < v.oracle->ms)) v.oracle = m;
        }
        out.push_back(v);
    }
    return out;
}

double percentile(std::vector<double> v, double p) {
    if (v.empty()) return 0;
    std::sort(v.begin(), v.end());
    return v[std::min(v.size() - 1, std::size_t(p * double(v.size() - 1) + 0.5))];
}

// Every quality each scene was drawn with (the JSON's "measured"): where the oracle came from, and
// what the model passed over.
struct SceneMeasured {
    std::string scene;
    std::vector<Measured> candidates;
};

void report(const std::vector<Verdict>& verdicts, const std::vector<SceneMeasured>& measured, const std::string& renderer_name,
            std::size_t scenes, bool json) {
    std::size_t within = 0, over_twice = 0, unmet = 0;
    std::vector<double> ratios;
    for (const Verdict& v : verdicts) {
        within += v.chosen.max_error <= v.budget;
        over_twice += v.chosen.max_error > 2 * v.budget;
        unmet += !v.model_met;
        if (v.oracle && v.chosen.max_error <= v.budget) ratios.push_back(v.chosen.ms / v.oracle->ms);
    }
    const double fraction = verdicts.empty() ? 0 : double(within) / double(verdicts.size());
    if (json) {
        nlohmann::ordered_json j = {{"renderer", renderer_name}, {"scenes", scenes}, {"verdicts", verdicts.size()},
                                    {"within_budget", within}, {"within_fraction", fraction},
                                    {"over_twice_budget", over_twice}, {"model_says_unmet", unmet},
                                    {"time_vs_oracle", {{"median", percentile(ratios, 0.5)}, {"p90", percentile(ratios, 0.9)},
                                                        {"worst", percentile(ratios, 1.0)}}}};
        for (const Verdict& v : verdicts) {
            j["rows"].push_back({{"scene", v.scene}, {"budget", v.budget}, {"chosen", name_of(v.chosen.candidate)},
                                 {"chosen_ms", v.chosen.ms}, {"chosen_error", v.chosen.max_error},
                                 {"model_met", v.model_met},
                                 {"oracle", v.oracle ? nlohmann::json(name_of(v.oracle->candidate)) : nlohmann::json(nullptr)},
                                 {"oracle_ms", v.oracle ? nlohmann::json(v.oracle->ms) : nlohmann::json(nullptr)}});
        }
        for (const SceneMeasured& m : measured) {
            nlohmann::ordered_json row = {{"scene", m.scene}, {"candidates", nlohmann::json::array()}};
            for (const Measured& c : m.candidates)
                row["candidates"].push_back({{"mode", name_of(c.candidate)}, {"ms", c.ms}, {"error", c.max_error}});
            j["measured"].push_back(row);
        }
        std::cout << j.dump(2) << std::endl;
        return;
    }
    std::printf("phonglab bench --budget: %zu scenes x %zu budgets on %s; interior max against the analytic truth.\n\n",
                scenes, std::size(kBudgets), renderer_name.c_str());
    std::printf("%-52s %6s %-12s %9s %5s %-12s %9s\n", "scene", "budget", "chosen", "ms", "err", "oracle", "ms");
    for (const Verdict& v : verdicts) {
        std::printf("%-52s %6g %-12s %9.2f %5d %-12s %9s%s\n", v.scene.c_str(), v.budget, name_of(v.chosen.candidate).c_str(),
                    v.chosen.ms, v.chosen.max_error, v.oracle ? name_of(v.oracle->candidate).c_str() : "(none)",
                    v.oracle ? std::to_string(v.oracle->ms).substr(0, 7).c_str() : "", v.model_met ? "" : "  (model: unmet)");
    }
    std::printf("\nwithin budget: %zu of %zu (%.1f%%; target >= 99%%), over twice the budget: %zu (target 0); "
                "the model said unmet: %zu\n",
                within, verdicts.size(), 100.0 * fraction, over_twice, unmet);
    std::printf("time against the oracle (within budget, where one exists): median %.2fx, p90 %.2fx, worst %.2fx "
                "(targets: median <= 1.25x, worst <= 2x)\n",
                percentile(ratios, 0.5), percentile(ratios, 0.9), percentile(ratios, 1.0));
}

// What choose_quality costs a call, in microseconds (the median of 5 batches of 2000): it runs
// on every draw with a budget.
void print_selector_cost() {
    const auto eight = [](Shape shape, LightType type) {
        Scene s;
        s.shape = shape;
        s.quality.max_error = 1;
        s.lights = std::vector<Light>(8);
        for (std::size_t i = 0; i < s.lights.size(); ++i) {
            s.lights[i].type = type;
            s.lights[i].position = {1.5f + 0.2f * float(i), 1.2f, 2.0f - 0.3f * float(i)};
            s.lights[i].direction = s.lights[i].position;
        }
        return s;
    };
    Scene cube;
    cube.shape = Shape::Cube;
    cube.quality.max_error = 1;
    const std::pair<const char*, Scene> scenes[] = {{"torus, 8 point lights", eight(Shape::Torus, LightType::Point)},
                                                    {"cube, the default light", cube},
                                                    {"cube, 8 point lights", eight(Shape::Cube, LightType::Point)},
                                                    {"cube, 8 spots", eight(Shape::Cube, LightType::Spot)}};
    std::printf("\nthe selector (choose_quality), a call:");
    for (const auto& [name, scene] : scenes) {
        std::vector<double> batches;
        volatile double sink = 0;
        for (int b = 0; b < 5; ++b) {
            const auto start = std::chrono::steady_clock::now();
            for (int i = 0; i < 2000; ++i) sink = sink + choose_quality(scene, 512, 512, nullptr).predicted_cost;
            batches.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count() / 2000);
        }
        std::printf(" %s %.1f us;", name, summarize(batches).median);
    }
    std::printf("\n");
}

}  // namespace

int run_budget_bench(bool quick, const std::string& only, int frames, bool json) {
    std::vector<BudgetScene> scenes = grid(quick);
    std::erase_if(scenes, [&](const BudgetScene& s) { return s.name.find(only) == std::string::npos; });
    if (scenes.empty()) {
        std::cerr << "phonglab bench --budget: --only \"" << only << "\" matches no scene (names such as \""
                  << grid(quick).front().name << "\")\n";
        return 2;
    }
    std::vector<Verdict> verdicts;
    std::vector<SceneMeasured> measured_scenes;
    std::vector<EdgeMeasured> edges;
    std::vector<EdgeVerdict> edge_verdicts;
    int samples_available = 1;
    std::string renderer_name;
    try {
        HeadlessGl gl = create_headless_context();
        renderer_name = renderer_and_backend(gl);
        gl::PhongRenderer renderer;
        GLint max_samples = 1;
        glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
        samples_available = std::min(8, int(max_samples));
        for (std::size_t i = 0; i < scenes.size(); ++i) {
            EdgeMeasured e;
            const std::vector<Measured> measured = measure_scene(renderer, scenes[i], frames, &e, samples_available);
            for (Verdict& v : judge(scenes[i], measured)) verdicts.push_back(std::move(v));
            if (json) measured_scenes.push_back({scenes[i].name, measured});
            for (EdgeVerdict& v : judge_edges(scenes[i], e, samples_available)) edge_verdicts.push_back(std::move(v));
            edges.push_back(e);
            if (!json) std::cerr << "\r" << i + 1 << "/" << scenes.size() << std::flush;
        }
        if (!json) std::cerr << std::endl;
    } catch (const gl::GlError& e) {
        std::cerr << "phonglab bench --budget: " << e.what() << '\n';
        return 1;
    }
    report(verdicts, measured_scenes, renderer_name, scenes.size(), json);
    if (!json) report_edges(scenes, edges, edge_verdicts, samples_available);
    if (!json) print_selector_cost();
    return 0;
}

}  // namespace phonglab

#include "bench/bench_budget.hpp"

#include "bench/bench_report.hpp"
#include "core/imaging/image_compare.hpp"
#include "core/scene/quality_budget.hpp"
#include "renderer/gl/debug.hpp"
#include "renderer/gl/offscreen_target.hpp"
#include "renderer/gl/phong_renderer.hpp"
#include "renderer/headless/headless_context.hpp"
#include "renderer/reference/reference_renderer.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace phonglab {
namespace {

// One way of drawing a scene by hand: what the selector chooses among.
struct Candidate {
    ShadingFrequency frequency = ShadingFrequency::Fragment;
    int level = 0;
    bool exact = false;
    bool operator==(const Candidate&) const = default;
};

std::string name_of(const Candidate& c) {
    if (c.exact) return "exact";
    return std::string(to_string(c.frequency)) + "/L" + std::to_string(c.level);
}

struct Measured {
    Candidate candidate;
    double ms = 0;
    int max_error = 0;  // interior max against the truth, 8-bit levels
};

struct BudgetScene {
    std::string name;
    Scene scene;
    int size = 0;
};

std::vector<BudgetScene> grid(bool quick) {
    std::vector<BudgetScene> scenes;
    const auto add = [&](const std::string& name, Scene scene, int size) {
        scenes.push_back({name + " " + std::to_string(size) + "px", scene, size});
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
            s.lights = std::vector<Light>(3);
            s.lights[0].type = LightType::Point;
            s.lights[0].position = {1.5f, 1.5f, 2.0f};
            for (int i = 1; i < 3; ++i) {
                Light& spot = s.lights[std::size_t(i)];
                spot.type = LightType::Spot;
                spot.position = {i == 1 ? -2.0f : 2.0f, 0.5f, 2.5f};
                spot.direction = spot.position;
                spot.inner_deg = 20.0f;
                spot.outer_deg = 30.0f;
                spot.diffuse = spot.specular = glm::vec3(0.6f);
            }
            name += ", point + 2 spots";
        }
        if (above) {
            s.camera.elevation_deg = 40;
            s.camera.azimuth_deg = 30;
            name += ", from above";
        }
        add(name + ", sh " + std::to_string(int(sh)), s, size);
    }
    return scenes;
}

std::vector<Candidate> candidates(const Scene& scene) {
    std::vector<Candidate> out;
    if (scene.shape == Shape::Sphere) out.push_back({ShadingFrequency::Fragment, 0, true});
    for (const ShadingFrequency f : {ShadingFrequency::Flat, ShadingFrequency::Vertex, ShadingFrequency::Fragment}) {
        for (int level = kMinTessellation; level <= kMaxTessellation; ++level) out.push_back({f, level, false});
    }
    return out;
}

Scene drawn_by_hand(Scene scene, const Candidate& c) {
    scene.quality.max_error = 0;
    scene.quality.auto_tessellation = false;
    scene.quality.frequency = c.frequency;
    scene.quality.exact_sphere = c.exact;
    scene.tessellation = c.level;
    return scene;
}

// The median of at least `frames` timed draws, and of as many more as 20 ms of them take (up to
// 200): a 64x64 picture draws in 0.1 ms, where three draws' median is mostly noise.
double median_ms(gl::PhongRenderer& renderer, const Scene& scene, const gl::OffscreenTarget& target, int frames) {
    constexpr double kMinTotalMs = 20.0;
    constexpr int kMaxFrames = 200;
    std::vector<double> times;
    double total = 0;
    for (int f = 0; f < 2 || int(times.size()) < frames || (total < kMinTotalMs && int(times.size()) < kMaxFrames); ++f) {
        const auto start = std::chrono::steady_clock::now();
        renderer.render(scene, target);
        glFinish();
        const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
        if (f < 2) continue;  // the first two: compilation, upload, llvmpipe's JIT
        times.push_back(ms);
        total += ms;
    }
    return summarize(times).median;
}

std::vector<Measured> measure_scene(gl::PhongRenderer& renderer, const BudgetScene& s, int frames) {
    const gl::OffscreenTarget target(s.size, s.size);
    const ReferenceImage truth = render_reference(drawn_by_hand(s.scene, {}), s.size, s.size, ReferenceGeometry::Analytic);
    const Image expected = encode_reference(truth, s.scene.output);
    const std::vector<PixelRegion> regions = reference_regions(truth);
    std::vector<Measured> out;
    for (const Candidate& c : candidates(s.scene)) {
        const Scene scene = drawn_by_hand(s.scene, c);
        Measured m{c, median_ms(renderer, scene, target, frames), 0};
        renderer.render(scene, target);
        m.max_error = compare_images(target.read_pixels(), expected, regions).interior.max_delta;
        out.push_back(m);
    }
    return out;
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
        const QualityChoice choice = choose_quality(scene, s.size, s.size, false);
        const Candidate picked{choice.exact_sphere ? ShadingFrequency::Fragment : choice.frequency,
                               choice.exact_sphere ? 0 : choice.tessellation, choice.exact_sphere};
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

void report(const std::vector<Verdict>& verdicts, const std::string& renderer_name, std::size_t scenes, bool json) {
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
            for (int i = 0; i < 2000; ++i) sink = sink + choose_quality(scene, 512, 512, false).predicted_cost;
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
    std::string renderer_name;
    try {
        HeadlessGl gl = create_headless_context();
        renderer_name = renderer_and_backend(gl);
        gl::PhongRenderer renderer;
        for (std::size_t i = 0; i < scenes.size(); ++i) {
            const std::vector<Measured> measured = measure_scene(renderer, scenes[i], frames);
            for (Verdict& v : judge(scenes[i], measured)) verdicts.push_back(std::move(v));
            if (!json) std::cerr << "\r" << i + 1 << "/" << scenes.size() << std::flush;
        }
        if (!json) std::cerr << std::endl;
    } catch (const gl::GlError& e) {
        std::cerr << "phonglab bench --budget: " << e.what() << '\n';
        return 1;
    }
    report(verdicts, renderer_name, scenes.size(), json);
    if (!json) print_selector_cost();
    return 0;
}

}  // namespace phonglab

// What only benches and tests do with a PhongRenderer, kept out of its everyday API: fault
// injection (the source hook), a fake timer for the speed check, folded constants, the naive
// specular power, the baseline program and the count of mesh uploads. A view of one renderer, made where it is used:
//
//     gl::RendererSeams(renderer).set_source_hook(hook);
#pragma once

#include "renderer/gl/phong_renderer.hpp"
#include "renderer/gl/program_cache.hpp"
#include "renderer/gl/speed_check.hpp"

namespace phonglab::gl {

class RendererSeams {
public:
    explicit RendererSeams(PhongRenderer& renderer) : renderer_(renderer) {}

    // Fault injection: `hook` edits the source of each stage of every phong program compiled
    // from now on; empty: none. Setting it drops the programs already built (they are built
    // again, with the hook, when next drawn) and forgets earlier failures.
    using SourceHook = ProgramCache::SourceHook;
    void set_source_hook(SourceHook hook);

    // The speed check (PhongRenderer::set_speed_check) with `timer` for its draws: it returns
    // the milliseconds it calls its draw in; empty: glFinish around the draw, timed by
    // std::chrono::steady_clock.
    using DrawTimer = SpeedChecker::DrawTimer;
    void set_speed_check(bool on, DrawTimer timer = {});

    // Folded constants: each draw compiles (or reuses) a program with the scene's material and
    // light as constants the compiler folds, instead of uniforms. For checking that both give
    // the same pixels (tests/renderer/gl/test_stability_gpu.cpp); a new program per edited value.
    void set_fold_constants(bool fold) { renderer_.fold_constants_ = fold; }
    // PowerForm::Naive draws the specular power as pow(max(r.v, 0), sh) (NAIVE_POWER), for
    // `phonglab bench --stability` to time and measure what the stable form costs and buys.
    void set_power_form(PowerForm form) { renderer_.power_form_ = form; }
    // Draws the scene with the baseline program: what drawing costs without the model
    // (`phonglab bench`).
    void render_baseline(const Scene& scene, const OffscreenTarget& target,
                         const CustomMesh* custom = nullptr);
    // Draws the scene with the second baseline, per-fragment Phong as a tutorial writes it
    // (phong.frag's BASELINE_TEXTBOOK: normalize, reflect, pow; no guards, no stable power) for
    // the scene's first light taken as directional, on the same triangles: what the model's
    // guards, its stable power and its generality cost over the textbook (`phonglab bench`).
    void render_textbook(const Scene& scene, const OffscreenTarget& target, const CustomMesh* custom = nullptr);

    // The lights' flat-varying budget (ShaderFeatures::flat_components) of the specialised
    // programs drawn from now on, instead of the driver's: 0 reads every light value from the
    // uniforms. For checking that both carriers give the same pixels, and for timing them.
    void set_flat_budget(int components) { renderer_.flat_budget_ = components; }
    int flat_budget() const { return renderer_.flat_budget_; }
    // How many meshes the renderer has uploaded (its mesh cache's count).
    std::size_t mesh_uploads() const { return renderer_.meshes_.uploads(); }

private:
    PhongRenderer& renderer_;
};

}  // namespace phonglab::gl

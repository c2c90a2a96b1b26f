// The speed check of PhongRenderer: a specialised program is kept only if it measures faster
// than the generic program on the same scene and target. On llvmpipe a program's speed depends
// on where its JIT code lands (README, "The speed check"), so a build that is not clearly faster
// is built again (its code lands elsewhere), and the fastest build is kept; a feature set no
// build of which is faster is left to the generic program.
#pragma once

#include "renderer/gl/handles.hpp"
#include "renderer/gl/program_cache.hpp"
#include "renderer/shader_features.hpp"

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace phonglab::gl {

// One check: the timings of the generic program and of each build of the specialised one.
struct SpeedCheckResult {
    std::string features;                // describe() of the specialised feature set
    double generic_ms = 0;               // the generic program's best timed draw (of all builds')
    std::vector<double> specialised_ms;  // each build's best timed draw, in order
    bool kept_specialised = true;        // false: the feature set is drawn by the generic program
    std::size_t kept_build = 0;          // which of them, when kept
};

class SpeedChecker {
public:
    // Returns the milliseconds it calls its draw in; empty: glFinish around the draw, timed by
    // std::chrono::steady_clock.
    using DrawTimer = std::function<double(const std::function<void()>& draw, bool specialised)>;
    // Draws the scene into the target with `program`, which draws what `features` draw.
    using Painter = std::function<void(GLuint program, const ShaderFeatures& features)>;

    static constexpr int kMinPixels = 256 * 256;
    static constexpr int kDraws = 2;
    static constexpr double kWanted = 1.15;
    static constexpr int kMaxRebuilds = 3;
    // From this many lights a program is built twice, the faster kept, whatever the first build
    // measured. An eight-light build that lands slow runs about 1.7x its fast builds (41.5
    // against 24.2 ms at 1024x1024) and still 1.7x faster than the generic program, so the
    // 1.15 above keeps it. Such builds were 21 of 240 at 8 lights, 1 of 80 at 6 and none of 80
    // at 4 when the lights' values were uniforms, and 3 of 72 eight-light builds with flat
    // varyings (README, "The speed check"); two builds both slow: about the square of that.
    static constexpr std::size_t kTwoBuildsFromLights = 5;
    // Checks kept, and feature sets of each verdict.
    static constexpr std::size_t kRemembered = ProgramCache::kMaxPrograms;

    void set_on(bool on) { on_ = on; }
    bool on() const { return on_; }
    void set_timer(DrawTimer timer) { timer_ = std::move(timer); }

    // Whether a draw of the program of `defines` into a target of `pixels` is checked: one not
    // checked yet, into a target large enough.
    bool wants_check(const std::string& defines, long long pixels) const;
    // Whether the feature set of `defines` was left to the generic program.
    bool left_to_generic(const std::string& defines) const;
    // A check waiting for an idle moment (deferral on): wanted, then taken once.
    void want_later() { wanted_ = true; }
    bool wanted() const { return wanted_; }
    bool take_wanted();
    // The program of `defines` left the cache: it is checked again when next built.
    void forget(const std::string& defines);
    void forget_checked() { checked_.clear(); }

    // What a check chose: the program to draw with, the specialised build kept or the generic
    // program (the feature set left to it).
    struct Choice {
        GLuint program = 0;
        bool kept_specialised = true;
    };
    // Checks the specialised program of `features`, held in `programs` and just drawn by
    // `paint`, against the program of `generic`; may build it again. The target is left with
    // some draw's picture: the caller draws it again with the program chosen. Nothing when the
    // generic program does not build (nothing to measure against: the specialised one stays).
    std::optional<Choice> run(ProgramCache& programs, const ShaderFeatures& features,
                              const ShaderFeatures& generic, const Painter& paint);

    // The checks made so far, oldest first (at most kRemembered kept).
    const std::vector<SpeedCheckResult>& results() const { return results_; }

private:
    double timed(const std::function<void()>& draw, bool specialised) const;
    // The best of kDraws timed draws of `build`, each followed by one of the generic program
    // (whose best goes into check.generic_ms).
    double measure(GLuint build, GLuint generic_program, const ShaderFeatures& features,
                   const ShaderFeatures& generic, const Painter& paint,
                   SpeedCheckResult& check) const;
    void record(SpeedCheckResult check);
    static void remember(std::vector<std::string>& keys, const std::string& defines);

    bool on_ = false;
    DrawTimer timer_;
    bool wanted_ = false;  // a deferred draw skipped a check (PhongRenderer::check_pending())
    std::vector<SpeedCheckResult> results_;
    std::vector<std::string> checked_;              // #define lines of programs checked and kept
    std::vector<std::string> slower_than_generic_;  // #define lines left to the generic program
};

}  // namespace phonglab::gl

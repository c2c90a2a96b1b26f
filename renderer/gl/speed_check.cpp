#include "renderer/gl/speed_check.hpp"

#include "renderer/gl/program_cache.hpp"
#include "renderer/gl/shader.hpp"

#include <algorithm>
#include <chrono>
#include <limits>

namespace phonglab::gl {

bool SpeedChecker::wants_check(const std::string& defines, long long pixels) const {
    return pixels >= kMinPixels &&
           std::find(checked_.begin(), checked_.end(), defines) == checked_.end();
}

bool SpeedChecker::left_to_generic(const std::string& defines) const {
    return std::find(slower_than_generic_.begin(), slower_than_generic_.end(), defines) !=
           slower_than_generic_.end();
}

bool SpeedChecker::take_wanted() {
    const bool wanted = wanted_;
    wanted_ = false;
    return wanted;
}

void SpeedChecker::forget(const std::string& defines) {
    checked_.erase(std::remove(checked_.begin(), checked_.end(), defines), checked_.end());
}

double SpeedChecker::timed(const std::function<void()>& draw, bool specialised) const {
    if (timer_) return timer_(draw, specialised);
    glFinish();
    const auto start = std::chrono::steady_clock::now();
    draw();
    glFinish();
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
        .count();
}

double SpeedChecker::measure(GLuint build, GLuint generic_program, const ShaderFeatures& features,
                             const ShaderFeatures& generic, const Painter& paint,
                             SpeedCheckResult& check) const {
    double ms = std::numeric_limits<double>::infinity();
    for (int i = 0; i < kDraws; ++i) {
        ms = std::min(ms, timed([&] { paint(build, features); }, true));
        check.generic_ms =
            std::min(check.generic_ms, timed([&] { paint(generic_program, generic); }, false));
    }
    return ms;
}

std::optional<SpeedChecker::Choice> SpeedChecker::run(ProgramCache& programs,
                                                      const ShaderFeatures& features,
                                                      const ShaderFeatures& generic,
                                                      const Painter& paint) {
    const std::string defines = shader_defines(features);
    GLuint generic_program = 0;
    try {
        generic_program = programs.get(generic).id();
    } catch (const ShaderError&) {
        // Nothing to measure against: the specialised program stays.
        remember(checked_, defines);
        return std::nullopt;
    }
    SpeedCheckResult check;
    check.features = describe(features);
    check.generic_ms = std::numeric_limits<double>::infinity();
    // Each build, taken out of the cache while it is measured: all are held until the check
    // ends, so that a new build's code cannot land where an earlier one's is.
    std::vector<Program> builds;
    builds.push_back(programs.take(defines));
    // Warm-up draws first (llvmpipe compiles a program's code at its first draw; the draw that
    // came before this was the first build's), then the two programs in turn, so that whatever
    // else the machine does falls on both alike.
    paint(generic_program, generic);
    std::size_t best = 0;
    try {
        for (int build = 0;; ++build) {
            const GLuint program = builds.back().id();
            if (build > 0) paint(program, features);
            const double ms = measure(program, generic_program, features, generic, paint, check);
            check.specialised_ms.push_back(ms);
            if (ms < check.specialised_ms[best]) best = check.specialised_ms.size() - 1;
            const double fastest = check.specialised_ms[best];
            // Done: a build clearly faster; or, after one more build, one faster at all; or out
            // of builds. A program of many lights gets its second build in any case.
            const bool second_build_due = build == 0 && features.lights.size() >= kTwoBuildsFromLights;
            if (!second_build_due && (fastest * kWanted <= check.generic_ms ||
                                      (build > 0 && fastest < check.generic_ms) || build == kMaxRebuilds)) {
                break;
            }
            // Built again, its code lands somewhere else (and the program is the same).
            programs.get(features);
            builds.push_back(programs.take(defines));
        }
    } catch (const ShaderError&) {
        // A build again that does not build (a source hook set since, say): the builds measured
        // decide, and the feature set is not marked failed, since one of them works.
        programs.forget_failure(defines);
    } catch (...) {
        programs.put(defines, std::move(builds[best]));  // a draw that threw: it stays, unchecked
        throw;
    }
    check.kept_specialised =
        !check.specialised_ms.empty() && check.specialised_ms[best] < check.generic_ms;
    Choice choice{generic_program, check.kept_specialised};
    if (choice.kept_specialised) {
        check.kept_build = best;
        choice.program = builds[best].id();
        programs.put(defines, std::move(builds[best]));
        remember(checked_, defines);
    } else {
        remember(slower_than_generic_, defines);
    }
    record(std::move(check));
    return choice;
}

void SpeedChecker::record(SpeedCheckResult check) {
    if (results_.size() >= kRemembered) results_.erase(results_.begin());
    results_.push_back(std::move(check));
}

void SpeedChecker::remember(std::vector<std::string>& keys, const std::string& defines) {
    if (keys.size() >= kRemembered) keys.erase(keys.begin());
    keys.push_back(defines);
}

}  // namespace phonglab::gl

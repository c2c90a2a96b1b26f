// The speed check (PhongRenderer::set_speed_check): a specialised program is kept only if it
// measures faster than the generic program, built again while it is not clearly faster (the
// fastest build kept), and its feature set is left to the generic program when no build is.
// The timer is faked, so each outcome is certain (one test runs the real timer); and a source
// hook tells the programs apart in the picture: the generic program's output channels are
// rotated one way, every specialised build after the first the other way.
#include "tests/support/gl_test_support.hpp"

#include "renderer/gl/phong_renderer.hpp"
#include "renderer/gl/renderer_seams.hpp"
#include "renderer/shader_features.hpp"

#include <gtest/gtest.h>

#include <map>

namespace phonglab {
namespace {

// The smallest target the check runs on.
constexpr int kSide = 256;
static_assert(kSide * kSide >= gl::PhongRenderer::kSpeedCheckMinPixels);

Scene three_lights() {
    Scene s;
    Light point;
    point.type = LightType::Point;
    point.position = {1.5f, 1.5f, 2.0f};
    point.diffuse = point.specular = {1.0f, 0.6f, 0.3f};
    Light spot = point;
    spot.type = LightType::Spot;
    spot.position = spot.direction = {0.0f, 0.0f, 3.0f};
    spot.inner_deg = 8.0f;
    spot.outer_deg = 14.0f;
    s.lights = {Light{}, point, spot};
    return s;
}

// The fragment shader's output, with its channels in the order `swizzle` gives.
void swizzle_output(std::string& source, const std::string& swizzle) {
    const std::string line = "frag_colour = vec4(map_output(colour), alpha);";
    const auto at = source.find(line);
    ASSERT_NE(at, std::string::npos) << "phong.frag's output line moved: this test tells nothing apart";
    source.replace(at, line.size(), "frag_colour = vec4(map_output(colour)." + swizzle + ", alpha);");
}
constexpr const char* kGenericSwizzle = "gbr";
constexpr const char* kRebuildSwizzle = "brg";

// Tints programs as the file comment says; `broken_rebuilds`: later builds do not compile.
struct Tints {
    bool broken_rebuilds = false;
    std::map<std::string, int> builds;  // by program name
    gl::RendererSeams::SourceHook hook() {
        return [this](std::string& source, const std::string& stage) {
            if (!stage.ends_with(".frag")) return;
            if (stage.find(", generic") != std::string::npos) return swizzle_output(source, kGenericSwizzle);
            if (++builds[stage] == 1) return;
            if (broken_rebuilds) source += "\nthis does not compile\n";
            swizzle_output(source, kRebuildSwizzle);
        };
    }
};

// A fresh renderer's picture of the scene in `mode`, its fragment output in `swizzle` order.
Image picture(const Scene& scene, ShaderMode mode, const std::string& swizzle) {
    gl::PhongRenderer renderer;
    renderer.set_shader_mode(mode);
    gl::RendererSeams(renderer).set_source_hook([&](std::string& source, const std::string& stage) {
        if (stage.ends_with(".frag")) swizzle_output(source, swizzle);
    });
    return renderer.render_image(scene, kSide, kSide);
}

// A timer that draws and reports scripted times: `specialised(n)` for the n-th timed draw of a
// specialised program (0 first), `generic` for every draw of the generic one.
struct FakeTimer {
    std::function<double(int)> specialised;
    double generic = 10.0;
    int specialised_draws = 0, generic_draws = 0;
    gl::RendererSeams::DrawTimer timer() {
        return [this](const std::function<void()>& draw, bool is_specialised) {
            draw();
            return is_specialised ? specialised(specialised_draws++) : (++generic_draws, generic);
        };
    }
};

// A renderer with the check on, a fake timer and the tints, and the scene it checks.
class SpeedCheck : public ::testing::Test {
protected:
    SpeedCheck() { gl::RendererSeams(renderer).set_source_hook(tints.hook()); }

    // Draws the scene once, the fake timer answering `specialised` for the specialised draws;
    // remembers the counts from before.
    void draw_checked(std::function<double(int)> specialised) {
        fake.specialised = std::move(specialised);
        gl::RendererSeams(renderer).set_speed_check(true, fake.timer());
        compiled_before = renderer.programs_compiled();
        held_before = renderer.programs_held();
        renderer.render(scene, target);
    }
    int timed_draws() const { return fake.specialised_draws + fake.generic_draws; }
    // What the target shows, against what each program draws.
    bool shows(ShaderMode mode, const std::string& swizzle) const {
        return target.read_pixels().pixels == picture(scene, mode, swizzle).pixels;
    }
    bool shows_first_build() const { return shows(ShaderMode::Specialised, "rgb"); }
    bool shows_rebuild() const { return shows(ShaderMode::Specialised, kRebuildSwizzle); }
    bool shows_generic() const { return shows(ShaderMode::Generic, kGenericSwizzle); }

    bool context = (testing::gl_context(), true);
    gl::PhongRenderer renderer;
    Tints tints;
    FakeTimer fake;
    Scene scene = three_lights();
    gl::OffscreenTarget target{kSide, kSide};
    int compiled_before = 0;
    std::size_t held_before = 0;
};

TEST_F(SpeedCheck, TheTintsTellTheProgramsApart) {
    const Image first = picture(scene, ShaderMode::Specialised, "rgb");
    EXPECT_NE(first.pixels, picture(scene, ShaderMode::Specialised, kRebuildSwizzle).pixels);
    EXPECT_NE(first.pixels, picture(scene, ShaderMode::Generic, kGenericSwizzle).pixels);
    EXPECT_NE(picture(scene, ShaderMode::Specialised, kRebuildSwizzle).pixels,
              picture(scene, ShaderMode::Generic, kGenericSwizzle).pixels);
}

TEST_F(SpeedCheck, IsOffByDefault) {
    renderer.render(scene, target);
    EXPECT_TRUE(renderer.speed_checks().empty());
    EXPECT_TRUE(shows_first_build());
}

TEST_F(SpeedCheck, KeepsAFasterProgramAndChecksItOnce) {
    draw_checked([](int) { return 4.0; });
    ASSERT_EQ(renderer.speed_checks().size(), 1u);
    const auto& check = renderer.speed_checks().front();
    EXPECT_EQ(check.features, describe(shader_features(scene, ShaderMode::Specialised)));
    EXPECT_TRUE(check.kept_specialised);
    EXPECT_EQ(check.specialised_ms, std::vector<double>{4.0});
    EXPECT_EQ(check.generic_ms, 10.0);
    EXPECT_EQ(fake.specialised_draws, gl::PhongRenderer::kSpeedCheckDraws);
    EXPECT_EQ(fake.generic_draws, gl::PhongRenderer::kSpeedCheckDraws);
    EXPECT_EQ(renderer.programs_compiled(), compiled_before + 2) << "the specialised program and the generic one";
    EXPECT_EQ(renderer.programs_held(), held_before + 2);
    EXPECT_FALSE(renderer.last_draw_was_fallback());
    EXPECT_TRUE(shows_first_build()) << "the check ends with the kept program's picture";

    renderer.render(scene, target);
    EXPECT_EQ(renderer.speed_checks().size(), 1u) << "a program is checked once";
    EXPECT_EQ(timed_draws(), 2 * gl::PhongRenderer::kSpeedCheckDraws);
    EXPECT_TRUE(shows_first_build());
}

TEST_F(SpeedCheck, BuildsASlowerProgramAgainUntilItIsFaster) {
    // The first build's draws measure 15 ms, the next build's 4.
    draw_checked([](int n) { return n < gl::PhongRenderer::kSpeedCheckDraws ? 15.0 : 4.0; });
    ASSERT_EQ(renderer.speed_checks().size(), 1u);
    const auto& check = renderer.speed_checks().front();
    EXPECT_TRUE(check.kept_specialised);
    EXPECT_EQ(check.specialised_ms, (std::vector<double>{15.0, 4.0}));
    EXPECT_EQ(check.kept_build, 1u);
    EXPECT_EQ(renderer.programs_compiled(), compiled_before + 3) << "generic, and the specialised program twice";
    EXPECT_EQ(renderer.programs_held(), held_before + 2) << "the first build is gone";
    EXPECT_FALSE(renderer.last_draw_was_fallback());
    EXPECT_TRUE(shows_rebuild());
    const int compiled = renderer.programs_compiled();
    renderer.render(scene, target);
    EXPECT_EQ(renderer.programs_compiled(), compiled);
    EXPECT_TRUE(shows_rebuild()) << "the build kept is the one cached";
}

TEST_F(SpeedCheck, BuildsAProgramOnlyALittleFasterOnceMoreAndKeepsTheFasterBuild) {
    // 9 ms against the generic program's 10 is under kSpeedCheckWanted; the next build is 9.5.
    static_assert(9.0 * gl::PhongRenderer::kSpeedCheckWanted > 10.0);
    draw_checked([](int n) { return n < gl::PhongRenderer::kSpeedCheckDraws ? 9.0 : 9.5; });
    ASSERT_EQ(renderer.speed_checks().size(), 1u);
    const auto& check = renderer.speed_checks().front();
    EXPECT_EQ(check.specialised_ms, (std::vector<double>{9.0, 9.5}));
    EXPECT_TRUE(check.kept_specialised);
    EXPECT_EQ(check.kept_build, 0u);
    EXPECT_EQ(renderer.programs_compiled(), compiled_before + 3);
    EXPECT_EQ(renderer.programs_held(), held_before + 2) << "the generic program and the build kept";
    EXPECT_FALSE(renderer.last_draw_was_fallback());
    EXPECT_TRUE(shows_first_build());
    const int compiled = renderer.programs_compiled();
    renderer.render(scene, target);
    EXPECT_EQ(renderer.programs_compiled(), compiled);
    EXPECT_TRUE(shows_first_build()) << "the build kept is the one cached";
}

// `count` lights: three_lights() and more point lights.
Scene lights(std::size_t count) {
    Scene s = three_lights();
    while (s.lights.size() < count) {
        Light point = s.lights[1];
        point.position.x -= float(s.lights.size());
        s.lights.push_back(point);
    }
    return s;
}

TEST_F(SpeedCheck, BuildsAProgramOfManyLightsTwiceAndKeepsTheFasterBuild) {
    // Both builds clearly faster than the generic program's 10 ms: the second is built anyway.
    scene = lights(gl::PhongRenderer::kSpeedCheckTwoBuildsFromLights);
    draw_checked([](int n) { return n < gl::PhongRenderer::kSpeedCheckDraws ? 5.0 : 4.0; });
    ASSERT_EQ(renderer.speed_checks().size(), 1u);
    const auto& check = renderer.speed_checks().front();
    EXPECT_EQ(check.specialised_ms, (std::vector<double>{5.0, 4.0}));
    EXPECT_TRUE(check.kept_specialised);
    EXPECT_EQ(check.kept_build, 1u);
    EXPECT_EQ(renderer.programs_compiled(), compiled_before + 3) << "generic, and the specialised program twice";
    EXPECT_TRUE(shows_rebuild());
}

TEST_F(SpeedCheck, KeepsTheFirstOfTwoBuildsOfManyLightsWhenItIsTheFaster) {
    scene = lights(8);
    draw_checked([](int n) { return n < gl::PhongRenderer::kSpeedCheckDraws ? 4.0 : 5.0; });
    ASSERT_EQ(renderer.speed_checks().size(), 1u);
    const auto& check = renderer.speed_checks().front();
    EXPECT_EQ(check.specialised_ms, (std::vector<double>{4.0, 5.0}));
    EXPECT_EQ(check.kept_build, 0u);
    EXPECT_TRUE(shows_first_build());
}

TEST_F(SpeedCheck, BuildsAProgramOfFewerLightsOnceWhenItIsClearlyFaster) {
    scene = lights(gl::PhongRenderer::kSpeedCheckTwoBuildsFromLights - 1);
    draw_checked([](int) { return 5.0; });
    ASSERT_EQ(renderer.speed_checks().size(), 1u);
    EXPECT_EQ(renderer.speed_checks().front().specialised_ms, std::vector<double>{5.0});
    EXPECT_EQ(renderer.programs_compiled(), compiled_before + 2);
}

TEST_F(SpeedCheck, LeavesAFeatureSetToTheGenericProgramWhenNoBuildIsFaster) {
    draw_checked([](int) { return 10.0; });  // a tie is not faster
    ASSERT_EQ(renderer.speed_checks().size(), 1u);
    const auto& check = renderer.speed_checks().front();
    EXPECT_FALSE(check.kept_specialised);
    EXPECT_EQ(check.specialised_ms.size(), std::size_t(gl::PhongRenderer::kMaxSpeedRebuilds + 1));
    EXPECT_TRUE(renderer.last_draw_was_fallback());
    EXPECT_TRUE(renderer.last_draw_was_slower_fallback());
    EXPECT_EQ(renderer.programs_compiled(), compiled_before + 1 + gl::PhongRenderer::kMaxSpeedRebuilds + 1);
    EXPECT_EQ(renderer.programs_held(), held_before + 1) << "of the check's programs, only the generic one is kept";
    EXPECT_TRUE(shows_generic());

    // For good: no new check, no new build, the same program.
    const int compiled = renderer.programs_compiled();
    const int timed = timed_draws();
    renderer.render(scene, target);
    EXPECT_EQ(renderer.programs_compiled(), compiled);
    EXPECT_EQ(timed_draws(), timed);
    EXPECT_TRUE(renderer.last_draw_was_slower_fallback());
    EXPECT_TRUE(shows_generic());

    // A kept picture is still the scene's own program, and is not checked.
    const Image shot = renderer.render_image(scene, kSide, kSide);
    EXPECT_NE(shot.pixels, picture(scene, ShaderMode::Generic, kGenericSwizzle).pixels);
    EXPECT_EQ(renderer.speed_checks().size(), 1u);

    // Another feature set is checked on its own.
    Scene other = scene;
    other.terms.specular = false;
    renderer.render(other, target);
    EXPECT_EQ(renderer.speed_checks().size(), 2u);

    // With the check off, each draw is the program asked for again.
    renderer.set_speed_check(false);
    renderer.render(scene, target);
    EXPECT_FALSE(renderer.last_draw_was_fallback());
}

TEST_F(SpeedCheck, ARebuildThatDoesNotBuildLeavesTheBuildMeasured) {
    tints.broken_rebuilds = true;
    draw_checked([](int) { return 9.0; });  // a little faster: it would be built again
    ASSERT_EQ(renderer.speed_checks().size(), 1u);
    const auto& check = renderer.speed_checks().front();
    EXPECT_EQ(check.specialised_ms, std::vector<double>{9.0});
    EXPECT_TRUE(check.kept_specialised);
    EXPECT_FALSE(renderer.last_draw_was_fallback());
    EXPECT_TRUE(shows_first_build());
    renderer.render(scene, target);  // neither throws nor builds: the program is cached, not failed
    EXPECT_TRUE(shows_first_build());
}

TEST_F(SpeedCheck, SkipsSmallTargets) {
    fake.specialised = [](int) { return 4.0; };
    gl::RendererSeams(renderer).set_speed_check(true, fake.timer());
    const gl::OffscreenTarget thumbnail(64, 64);  // too few pixels to time
    renderer.render(scene, thumbnail);
    EXPECT_TRUE(renderer.speed_checks().empty());
    renderer.render(scene, target);
    EXPECT_EQ(renderer.speed_checks().size(), 1u);
}

TEST_F(SpeedCheck, WaitsForCheckPendingWhenDeferring) {
    renderer.set_defer_specialisation(true);
    draw_checked([](int) { return 20.0; });
    EXPECT_TRUE(renderer.has_pending());
    EXPECT_TRUE(renderer.speed_checks().empty()) << "the generic program drew it: nothing to check yet";
    renderer.build_pending();
    renderer.render(scene, target);
    EXPECT_TRUE(renderer.speed_checks().empty()) << "the check waits for an idle moment";
    EXPECT_TRUE(shows_first_build());
    EXPECT_TRUE(renderer.has_pending());
    renderer.check_pending(scene, target);
    ASSERT_EQ(renderer.speed_checks().size(), 1u);
    EXPECT_FALSE(renderer.has_pending());
    EXPECT_TRUE(renderer.last_draw_was_slower_fallback());
    EXPECT_TRUE(shows_generic());
    renderer.render(scene, target);
    EXPECT_FALSE(renderer.has_pending()) << "a feature set left to the generic program is not pending again";
    EXPECT_TRUE(renderer.last_draw_was_slower_fallback());
}

TEST_F(SpeedCheck, TimesRealDraws) {
    renderer.set_speed_check(true);
    renderer.render(scene, target);
    ASSERT_EQ(renderer.speed_checks().size(), 1u);
    const auto& check = renderer.speed_checks().front();
    EXPECT_GT(check.generic_ms, 0.0);
    ASSERT_FALSE(check.specialised_ms.empty());
    for (const double ms : check.specialised_ms) EXPECT_GT(ms, 0.0);
    // Which program drew depends on this machine's timings.
    EXPECT_EQ(renderer.last_draw_was_slower_fallback(), !check.kept_specialised);
    if (!check.kept_specialised) {
        EXPECT_TRUE(shows_generic());
    } else if (check.kept_build == 0) {
        EXPECT_TRUE(shows_first_build());
    } else {
        EXPECT_TRUE(shows_rebuild());
    }
}

}  // namespace
}  // namespace phonglab

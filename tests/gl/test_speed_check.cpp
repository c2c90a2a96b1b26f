// The speed check (PhongRenderer::set_speed_check): a specialised program is kept only if it
// measures faster than the generic program, built again while it is not clearly faster (the
// fastest build kept), and its feature set is left to the generic program when no build is. The timer is faked, so each outcome is
// certain; one test runs the real timer.
#include "gl_test_support.hpp"

#include "renderer/gl/phong_renderer.hpp"
#include "renderer/shader_features.hpp"

#include <gtest/gtest.h>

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

// A timer that draws and reports scripted times: `specialised(n)` for the n-th timed draw of a
// specialised program (0 first), `generic` for every draw of the generic one.
struct FakeTimer {
    std::function<double(int)> specialised;
    double generic = 10.0;
    int specialised_draws = 0, generic_draws = 0;
    gl::PhongRenderer::DrawTimer timer() {
        return [this](const std::function<void()>& draw, bool is_specialised) {
            draw();
            return is_specialised ? specialised(specialised_draws++) : (++generic_draws, generic);
        };
    }
};

Image generic_picture(const Scene& scene) {
    gl::PhongRenderer generic;
    generic.set_shader_mode(ShaderMode::Generic);
    return generic.render_image(scene, kSide, kSide);
}

Image specialised_picture(const Scene& scene) {
    gl::PhongRenderer plain;
    return plain.render_image(scene, kSide, kSide);
}

// A renderer with the check on and a fake timer, and the scene it checks.
class SpeedCheck : public ::testing::Test {
protected:
    // Draws the scene once, the fake timer answering `specialised` for the specialised draws;
    // remembers the counts from before.
    void draw_checked(std::function<double(int)> specialised) {
        fake.specialised = std::move(specialised);
        renderer.set_speed_check(true, fake.timer());
        compiled_before = renderer.programs_compiled();
        held_before = renderer.programs_held();
        renderer.render(scene, target);
    }
    int timed_draws() const { return fake.specialised_draws + fake.generic_draws; }

    bool context = (testing::gl_context(), true);
    gl::PhongRenderer renderer;
    FakeTimer fake;
    Scene scene = three_lights();
    gl::OffscreenTarget target{kSide, kSide};
    int compiled_before = 0;
    std::size_t held_before = 0;
};

TEST_F(SpeedCheck, IsOffByDefault) {
    (void)renderer.render_image(scene, kSide, kSide);
    EXPECT_TRUE(renderer.speed_checks().empty());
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
    const Image checked = target.read_pixels();

    renderer.render(scene, target);
    EXPECT_EQ(renderer.speed_checks().size(), 1u) << "a program is checked once";
    EXPECT_EQ(timed_draws(), 2 * gl::PhongRenderer::kSpeedCheckDraws);
    EXPECT_EQ(checked.pixels, specialised_picture(scene).pixels)
        << "the picture after the check is the specialised program's";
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
    const int compiled = renderer.programs_compiled();
    renderer.render(scene, target);
    EXPECT_EQ(renderer.programs_compiled(), compiled);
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
    EXPECT_EQ(target.read_pixels().pixels, specialised_picture(scene).pixels);
    const int compiled = renderer.programs_compiled();
    renderer.render(scene, target);
    EXPECT_EQ(renderer.programs_compiled(), compiled) << "the kept build is the cached program";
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
    const Image picture = target.read_pixels();
    EXPECT_EQ(picture.pixels, generic_picture(scene).pixels) << "the generic program drew the picture";

    // For good: no new check, no new build, the same program.
    const int compiled = renderer.programs_compiled();
    const int timed = timed_draws();
    renderer.render(scene, target);
    EXPECT_EQ(renderer.programs_compiled(), compiled);
    EXPECT_EQ(timed_draws(), timed);
    EXPECT_TRUE(renderer.last_draw_was_slower_fallback());
    EXPECT_EQ(target.read_pixels().pixels, picture.pixels);

    // Another feature set is checked on its own.
    Scene other = scene;
    other.terms.specular = false;
    renderer.render(other, target);
    EXPECT_EQ(renderer.speed_checks().size(), 2u);
}

TEST_F(SpeedCheck, SkipsSmallTargets) {
    fake.specialised = [](int) { return 4.0; };
    renderer.set_speed_check(true, fake.timer());
    (void)renderer.render_image(scene, 64, 64);  // a thumbnail: too few pixels to time
    EXPECT_TRUE(renderer.speed_checks().empty());
    (void)renderer.render_image(scene, kSide, kSide);
    EXPECT_EQ(renderer.speed_checks().size(), 1u);
}

TEST_F(SpeedCheck, RunsAfterADeferredBuild) {
    renderer.set_defer_specialisation(true);
    draw_checked([](int) { return 20.0; });
    EXPECT_TRUE(renderer.has_pending());
    EXPECT_TRUE(renderer.speed_checks().empty()) << "the generic program drew it: nothing to check yet";
    renderer.build_pending();
    renderer.render(scene, target);
    ASSERT_EQ(renderer.speed_checks().size(), 1u);
    EXPECT_TRUE(renderer.last_draw_was_slower_fallback());
    renderer.render(scene, target);
    EXPECT_FALSE(renderer.has_pending()) << "a feature set left to the generic program is not pending again";
    EXPECT_TRUE(renderer.last_draw_was_slower_fallback());
}

TEST_F(SpeedCheck, TimesRealDraws) {
    renderer.set_speed_check(true);
    (void)renderer.render_image(scene, kSide, kSide);
    ASSERT_EQ(renderer.speed_checks().size(), 1u);
    const auto& check = renderer.speed_checks().front();
    EXPECT_GT(check.generic_ms, 0.0);
    ASSERT_FALSE(check.specialised_ms.empty());
    for (const double ms : check.specialised_ms) EXPECT_GT(ms, 0.0);
    // Which program drew depends on this machine's timings; either way it is the scene.
    EXPECT_EQ(renderer.last_draw_was_slower_fallback(), !check.kept_specialised);
}

}  // namespace
}  // namespace phonglab

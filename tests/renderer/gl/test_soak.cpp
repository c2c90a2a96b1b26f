// Soak: the headless renderer draws 10,000 frames with random parameter changes. After
// a warm-up that builds every program the run can meet, the frames are cut into two windows of
// 4,000, and the second window's peak memory must not exceed the first's: malloc's bytes in use
// by more than kMaxInUseGrowthKiB, resident memory by more than kMaxResidentGrowthKiB. GL must
// report no error. The pictures are small (32x32): the point is the renderer's own state
// (programs, meshes, buffers, textures), not fill rate.
//
// Each frame ends in glFinish, as the editor's frame ends in a buffer swap. Without it the
// 32x32 frames queue up faster than llvmpipe's rasterizer drains them, llvmpipe keeps the scenes
// it allocated for the queue, and how many depends on the machine's load: malloc's bytes in use
// swung between 57 and 130 MiB, and one sample at frame 2,000 against one at 10,000 measured
// -1 MiB and +48 MiB on the same code (the second on CI, with another test beside it).
//
// With the sync, the peaks (sampled every 50 frames) are the same to within ~0.1 MiB in both
// windows, idle or with two busy processes beside the test. A leak of L bytes a frame raises the
// second window's peak by ~4,000 L: one leaked 512-byte GL buffer a frame measured +5.3 MiB in
// use and +5.4 MiB resident, and fails.
#include "tests/support/gl_test_support.hpp"
#include "tests/support/result_test_support.hpp"

#include "renderer/gl/debug.hpp"
#include "renderer/gl/phong_renderer.hpp"
#include "core/scene/params.hpp"
#include "core/support/process_memory.hpp"

#include <glad/gl.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>
#include <random>
#include <string>

namespace phonglab {
namespace {

using phonglab::testing::error_message;

// Growth allowed between the two windows' peaks.
constexpr long kMaxInUseGrowthKiB = 1024;
constexpr long kMaxResidentGrowthKiB = 8 * 1024;

TEST(Soak, TenThousandFramesOfRandomChangesKeepMemoryFlatAndGlClean) {
#if defined(PHONGLAB_SANITIZE)
    GTEST_SKIP() << "under AddressSanitizer malloc's counts and resident memory mean nothing (its quarantine "
                    "holds freed blocks); LeakSanitizer checks for leaks there";
#endif
    testing::gl_context();
    gl::PhongRenderer renderer;
    renderer.set_defer_specialisation(true);  // as the editor runs it
    const gl::OffscreenTarget target(32, 32);
    std::mt19937 random(9);
    const auto uniform = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(random); };
    Image texture(8, 8);
    for (std::size_t i = 0; i < texture.pixels.size(); ++i) texture.pixels[i] = std::uint8_t(i * 37);

    Scene scene;
    constexpr int kFrames = 10000, kWarmUp = 2000, kWindow = (kFrames - kWarmUp) / 2;
    struct Peaks {
        long in_use = 0, resident = 0;  // KiB
    } first, second;  // over [kWarmUp, kWarmUp + kWindow) and [kWarmUp + kWindow, kFrames)
    for (int frame = 0; frame < kFrames; ++frame) {
        // Values change every frame; the feature set (lights, terms, shape, mode, texture)
        // every 50 frames, from a small set so that the warm-up meets all of them.
        scene.material.shininess = float(std::pow(10.0, uniform(-1, 4)));
        scene.material.diffuse = glm::vec3(float(uniform(0, 2)), float(uniform(0, 2)), float(uniform(0, 2)));
        scene.camera.azimuth_deg = uniform(-180, 180);
        if (!scene.lights.empty()) scene.lights[0].direction = glm::vec3(float(uniform(-1, 1)), float(uniform(-1, 1)), 1.0f);
        if (frame % 50 == 0) {
            const int pick = int(random() % 6);
            scene.lights.assign(std::size_t(1 + pick % 3), Light{});
            if (pick % 2) scene.lights.back().type = LightType::Point;
            scene.terms.specular = pick != 4;
            scene.shape = pick == 5 ? Shape::Torus : Shape::Sphere;
            scene.quality.frequency = pick == 3 ? ShadingFrequency::Vertex : ShadingFrequency::Fragment;
            scene.material.diffuse_texture = pick == 2 ? "soak" : "";
            renderer.set_diffuse_texture(pick == 2 ? &texture : nullptr, pick == 2 ? "soak" : "");
        }
        ASSERT_TRUE(validate(scene).ok()) << error_message(validate(scene));
        renderer.render(scene, target);
        if (renderer.has_pending()) renderer.build_pending();
        glFinish();
        if (frame % 500 == 0) {
            ASSERT_NO_THROW(gl::check_errors("soak")) << "frame " << frame;
        }
        if (frame % 50 == 49 && frame >= kWarmUp) {  // the last frame of a feature set
            Peaks& peaks = frame < kWarmUp + kWindow ? first : second;
            peaks.in_use = std::max(peaks.in_use, malloc_in_use_kib());
            peaks.resident = std::max(peaks.resident, resident_kib());
        }
    }
    glFinish();
    EXPECT_NO_THROW(gl::check_errors("soak, the end"));
    std::cout << "[soak] peaks over frames " << kWarmUp << "-" << kWarmUp + kWindow << " and " << kWarmUp + kWindow
              << "-" << kFrames << ": in use " << first.in_use << " and " << second.in_use << " KiB (growth "
              << second.in_use - first.in_use << "), resident " << first.resident << " and " << second.resident
              << " KiB (growth " << second.resident - first.resident << "); " << renderer.programs_compiled()
              << " programs compiled, " << renderer.programs_held() << " held" << std::endl;
    ASSERT_GT(first.in_use, 0);
    ASSERT_GT(first.resident, 0);
    EXPECT_LE(second.in_use - first.in_use, kMaxInUseGrowthKiB);
    EXPECT_LE(second.resident - first.resident, kMaxResidentGrowthKiB);
}

}  // namespace
}  // namespace phonglab

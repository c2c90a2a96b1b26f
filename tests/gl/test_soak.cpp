// Soak: the headless renderer draws 10,000 frames with random parameter changes (issue 9). After
// a warm-up that builds every program the run can meet, resident memory must not grow by more
// than kMaxGrowthKiB, and GL must report no error. The pictures are small (32x32): the point is
// the renderer's own state (programs, meshes, buffers, textures), not fill rate.
#include "gl_test_support.hpp"

#include "renderer/gl/debug.hpp"
#include "renderer/gl/phong_renderer.hpp"
#include "renderer/params.hpp"

#include <glad/gl.h>
#include <gtest/gtest.h>

#include <fstream>
#include <iostream>
#include <random>
#include <string>

namespace phonglab {
namespace {

// Resident set size of this process, KiB (Linux: /proc/self/status, VmRSS).
long resident_kib() {
    std::ifstream status("/proc/self/status");
    for (std::string line; std::getline(status, line);) {
        if (line.rfind("VmRSS:", 0) == 0) return std::stol(line.substr(6));
    }
    return -1;
}

// Growth allowed after the warm-up: malloc arenas and llvmpipe's bookkeeping settle over the
// first thousands of frames by a few MiB at most; a leak of one buffer or texture per frame
// would be tens of MiB over 10,000 frames.
constexpr long kMaxGrowthKiB = 8 * 1024;

TEST(Soak, TenThousandFramesOfRandomChangesKeepMemoryFlatAndGlClean) {
    testing::gl_context();
    gl::PhongRenderer renderer;
    renderer.set_defer_specialisation(true);  // as the editor runs it
    const gl::OffscreenTarget target(32, 32);
    std::mt19937 random(9);
    const auto uniform = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(random); };
    Image texture(8, 8);
    for (std::size_t i = 0; i < texture.pixels.size(); ++i) texture.pixels[i] = std::uint8_t(i * 37);

    Scene scene;
    long after_warm_up = 0;
    constexpr int kFrames = 10000, kWarmUp = 2000;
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
        ASSERT_FALSE(validate(scene)) << *validate(scene);
        renderer.render(scene, target);
        if (renderer.has_pending()) renderer.build_pending();
        if (frame % 500 == 0) {
            glFinish();
            ASSERT_NO_THROW(gl::check_errors("soak")) << "frame " << frame;
        }
        if (frame == kWarmUp) after_warm_up = resident_kib();
    }
    glFinish();
    EXPECT_NO_THROW(gl::check_errors("soak, the end"));
    const long end = resident_kib();
    std::cout << "[soak] resident after " << kWarmUp << " frames " << after_warm_up << " KiB, after " << kFrames
              << " frames " << end << " KiB (growth " << end - after_warm_up << " KiB); "
              << renderer.programs_compiled() << " programs compiled, " << renderer.programs_held() << " held"
              << std::endl;
    ASSERT_GT(after_warm_up, 0);
    EXPECT_LE(end - after_warm_up, kMaxGrowthKiB);
}

}  // namespace
}  // namespace phonglab

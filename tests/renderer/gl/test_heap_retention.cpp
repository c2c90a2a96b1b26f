// On a software rasteriser, frames drawn one after another reuse the memory the last frame
// freed instead of faulting it in again (renderer/gl/heap_retention.hpp). Counted in page
// faults and the heap's top, not time: the process's minor faults over frames of the bench's
// eight lights at 1024x1024, where llvmpipe bins about 8.6 MiB of triangle data a frame.
#include "tests/support/gl_test_support.hpp"

#include "bench/bench_scenes.hpp"
#include "renderer/gl/heap_retention.hpp"
#include "renderer/gl/offscreen_target.hpp"
#include "renderer/gl/phong_renderer.hpp"

#include <gtest/gtest.h>

#include <sys/resource.h>
#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

namespace phonglab {
namespace {

long minor_faults() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return usage.ru_minflt;
}

TEST(HeapRetention, NamesMesasSoftwareRasterisersOnly) {
    EXPECT_TRUE(gl::is_software_rasteriser("llvmpipe (LLVM 15.0.6, 256 bits)"));
    EXPECT_TRUE(gl::is_software_rasteriser("softpipe"));
    EXPECT_FALSE(gl::is_software_rasteriser("NVIDIA H100 80GB HBM3/PCIe/SSE2"));
    EXPECT_FALSE(gl::is_software_rasteriser("AMD Radeon Graphics (radeonsi, gfx1100, LLVM 15.0.6, DRM 3.54)"));
    EXPECT_FALSE(gl::is_software_rasteriser(""));
}

TEST(HeapRetention, EightLightFramesOnASoftwareRasteriserDoNotFaultTheirMemoryInAgain) {
    const gl::ContextInfo& context = testing::gl_context();
    if (!gl::is_software_rasteriser(context.renderer)) GTEST_SKIP() << "not a software rasteriser: " << context.renderer;
    if (!gl::heap_retention_possible()) GTEST_SKIP() << "a sanitizer's allocator, or malloc's settings the user's";

    const Scene eight = specialisation_bench_scenes()[1].scene;
    ASSERT_EQ(eight.lights.size(), 8u);
    gl::PhongRenderer renderer(gl::PhongRenderer::Prebuild::Nothing);
    const gl::OffscreenTarget target(1024, 1024);
    // Warm-up: the program, its machine code, the mesh, the heap's first growth.
    for (int i = 0; i < 2; ++i) renderer.render(eight, target);
    glFinish();
    constexpr int kFrames = 4;
    const long before = minor_faults();
    for (int i = 0; i < kFrames; ++i) {
        renderer.render(eight, target);
        glFinish();
    }
    const long per_frame = (minor_faults() - before) / kFrames;
    // Without the retention: 80-130 a frame in this test's process, about 2000 in the bench's
    // (how much glibc trims depends on what the process freed before); with it, 0 measured.
    EXPECT_LT(per_frame, 20) << "minor page faults per frame";
}

// The mechanism itself, whatever the process did before: once a renderer exists on a software
// rasteriser, 48 MiB freed in llvmpipe's 64 KiB blocks stays at the top of the heap. (Without
// the setting glibc trims it at the first free past its threshold, 128 KiB at the start and at
// most 64 MiB after large frees.)
TEST(HeapRetention, ARendererOnASoftwareRasteriserKeepsFreedBlocksInTheHeap) {
    const gl::ContextInfo& context = testing::gl_context();
    if (!gl::is_software_rasteriser(context.renderer)) GTEST_SKIP() << "not a software rasteriser: " << context.renderer;
    if (!gl::heap_retention_possible()) GTEST_SKIP() << "a sanitizer's allocator, or malloc's settings the user's";
    const gl::PhongRenderer renderer(gl::PhongRenderer::Prebuild::Nothing);
    constexpr std::size_t kBlock = 64 * 1024;
    constexpr std::size_t kBlocks = 768;  // 48 MiB
    std::vector<char*> blocks;
    for (std::size_t i = 0; i < kBlocks; ++i) {
        blocks.push_back(static_cast<char*>(std::malloc(kBlock)));
        ASSERT_NE(blocks.back(), nullptr);
        std::memset(blocks.back(), 1, kBlock);
    }
    const void* top = sbrk(0);
    for (auto it = blocks.rbegin(); it != blocks.rend(); ++it) std::free(*it);
    // Not shrunk (it may have grown, if anything else allocated meanwhile).
    EXPECT_GE(static_cast<const char*>(sbrk(0)), static_cast<const char*>(top)) << "the heap shrank when the blocks were freed";
}

}  // namespace
}  // namespace phonglab

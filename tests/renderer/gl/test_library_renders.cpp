// Every built-in preset renders headless: the CPU reference is finite everywhere (no NaN or
// Inf), and the GPU picture matches it within the renderer's tolerance. A NaN on the GPU comes
// out of the RGBA8 target as some arbitrary level, so the comparison catches it too.
#include "tests/support/gl_test_support.hpp"

#include "presets/preset_io.hpp"
#include "renderer/gl/phong_renderer.hpp"
#include "core/imaging/image_compare.hpp"
#include "renderer/reference/reference_renderer.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace phonglab {
namespace {

TEST(Library, EveryPresetRendersWithoutNaNAndMatchesTheReference) {
    testing::gl_context();
    gl::PhongRenderer renderer;
    const std::vector<LibraryEntry> entries = list_library(library_dir());
    ASSERT_GE(entries.size(), 25u);
    for (const LibraryEntry& entry : entries) {
        PresetResult loaded = load_preset(entry.path);
        ASSERT_TRUE(loaded.ok()) << entry.path;
        const Scene& scene = loaded.value().scene;
        const ReferenceImage reference = render_reference(scene, 64, 64, ReferenceGeometry::SameTriangles);
        for (const glm::dvec3& c : reference.linear) {
            ASSERT_TRUE(std::isfinite(c.x) && std::isfinite(c.y) && std::isfinite(c.z)) << entry.name;
        }
        const Image actual = renderer.render_image(scene, 64, 64);
        const Comparison c = compare_images(actual, encode_reference(reference, scene.output),
                                            classify_regions(64, 64, reference.covered));
        EXPECT_LE(c.interior.max_delta, 2) << entry.name << ": " << c.summary();
        EXPECT_EQ(c.background.max_delta, 0) << entry.name << ": " << c.summary();
    }
}

}  // namespace
}  // namespace phonglab

// Golden images: every built-in preset at 64x64, as tests/golden/ holds it (made with
// `make update-goldens`, never automatically). Each golden is a phonglab screenshot, so the
// scene is read from the golden itself and rendered again.
//
// Tolerance: max |delta| 0 and no differing pixel: on the Mesa the goldens record
// (tests/golden/MESA_VERSION, llvmpipe, deterministic with LP_NUM_THREADS=1) the picture is
// the same bytes. Another Mesa or LLVM may round differently by a level on a few pixels: the
// message says so, and the fix is a reviewed `make update-goldens`, not a looser threshold.
#include "tests/support/gl_test_support.hpp"

#include "presets/shot_metadata.hpp"
#include "renderer/gl/phong_renderer.hpp"
#include "core/imaging/image_compare.hpp"
#include "core/imaging/png_io.hpp"
#include "tests/support/images.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

namespace phonglab {
namespace {

namespace fs = std::filesystem;
using testing::must_read_png;

fs::path golden_dir() { return fs::path(PHONGLAB_SOURCE_DIR) / "tests" / "golden"; }

std::string recorded_mesa() {
    std::ifstream in(golden_dir() / "MESA_VERSION");
    std::string line;
    std::getline(in, line);
    return line;
}

TEST(Goldens, ThereIsOnePerLibraryPreset) {
    std::size_t goldens = 0;
    for (const auto& entry : fs::directory_iterator(golden_dir())) goldens += entry.path().extension() == ".png";
    std::size_t presets = 0;
    for (const auto& entry : fs::directory_iterator(fs::path(PHONGLAB_SOURCE_DIR) / "presets" / "library")) {
        presets += entry.path().extension() == ".json";
    }
    EXPECT_EQ(goldens, presets) << "run `make update-goldens` after adding a preset";
    EXPECT_FALSE(recorded_mesa().empty());
}

TEST(Goldens, EveryGoldenRendersTheSame) {
    const gl::ContextInfo& info = testing::gl_context();
    const std::string here = info.renderer + " | " + info.version;
    gl::PhongRenderer renderer;
    std::vector<fs::path> goldens;
    for (const auto& entry : fs::directory_iterator(golden_dir())) {
        if (entry.path().extension() == ".png") goldens.push_back(entry.path());
    }
    std::sort(goldens.begin(), goldens.end());
    ASSERT_FALSE(goldens.empty());
    for (const fs::path& golden : goldens) {
        SCOPED_TRACE(golden.filename().string());
        ShotSettings shot;
        PresetResult loaded = load_scene_file(golden, Scene{}, &shot);
        ASSERT_TRUE(loaded.ok()) << loaded.error().message;
        const Image expected = must_read_png(golden);
        ASSERT_EQ(shot.width, expected.width);
        const Image actual = renderer.render_image(loaded.value().scene, shot.width, shot.height);
        const std::vector<PixelRegion> everywhere(expected.pixels.size() / 4, PixelRegion::Interior);
        const Comparison c = compare_images(actual, expected, everywhere);
        if (c.interior.max_delta != 0) {
            ADD_FAILURE() << golden.filename() << " differs: " << c.summary() << "; images in "
                          << testing::write_failure_images("golden-" + golden.stem().string(), actual, expected)
                          << (here == recorded_mesa() ? std::string()
                                                      : "\nthe goldens were made with " + recorded_mesa() +
                                                            ", this is " + here +
                                                            ": review, then `make update-goldens`");
        }
    }
}

}  // namespace
}  // namespace phonglab

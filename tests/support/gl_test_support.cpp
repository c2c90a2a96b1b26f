#include "tests/support/gl_test_support.hpp"

#include "renderer/headless/headless_context.hpp"
#include "core/imaging/image_compare.hpp"
#include "core/imaging/png_io.hpp"
#include "tests/support/images.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <memory>

namespace phonglab::testing {

const gl::ContextInfo& gl_context() {
    static const HeadlessGl gl = create_headless_context();
    return gl.info;
}

std::string write_failure_images(const std::string& name, const Image& actual, const Image& expected) {
    const char* dir = std::getenv("PHONGLAB_TEST_OUTPUT_DIR");
    const std::filesystem::path folder = dir ? dir : "test-output";
    std::filesystem::create_directories(folder);
    must_write_png(folder / (name + "-actual.png"), actual);
    must_write_png(folder / (name + "-expected.png"), expected);
    must_write_png(folder / (name + "-diff.png"), difference_image(actual, expected));
    return (folder / (name + "-{actual,expected,diff}.png")).string();
}

}  // namespace phonglab::testing

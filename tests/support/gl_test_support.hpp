// One headless GL context per test process, shared by every GL test.
#pragma once

#include "renderer/gl/loader.hpp"
#include "core/imaging/image.hpp"

#include <string>

namespace phonglab::testing {

// Creates the context on first use (3.3+ core, on the backend PHONGLAB_BACKEND pins: OSMesa, or
// EGL surfaceless in the gl-egl run and in a build without OSMesa). Fails the test when none can
// be had.
const gl::ContextInfo& gl_context();

// Writes actual, expected and diff PNGs of a failed comparison into the test output folder
// ($PHONGLAB_TEST_OUTPUT_DIR, build/test-output) and returns where.
std::string write_failure_images(const std::string& name, const Image& actual, const Image& expected);

}  // namespace phonglab::testing

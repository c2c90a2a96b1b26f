// Fault injection for the tests of the CLI and the editor: a shader variant that does
// not compile, as a future variant or a driver quirk might give, on demand.
#pragma once

#include "renderer/gl/phong_renderer.hpp"

namespace phonglab {

// With PHONGLAB_BREAK_SHADER=TEXT in the environment, every phong fragment shader whose source
// contains TEXT (say "#define TERM_EMISSIVE", or "LIGHT_COUNT 2") gets one line that does not
// compile, right after its #define lines. Without it, does nothing. Programs `renderer` built
// already are not touched.
void inject_faults_from_environment(gl::PhongRenderer& renderer);

}  // namespace phonglab

#pragma once

#include "renderer/headless/headless_context.hpp"

namespace phonglab {

// Throws gl::GlError when OSMesa cannot create a 3.3+ core context.
std::unique_ptr<HeadlessContext> make_osmesa_context();

}  // namespace phonglab

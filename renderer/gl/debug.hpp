// Surfacing GL errors: glGetError after each step that can fail, and KHR_debug messages
// collected from the driver.
#pragma once

#include "renderer/gl/loader.hpp"

#include <string>
#include <vector>

namespace phonglab::gl {

// Throws GlError("<where>: GL_INVALID_ENUM[, ...]") when glGetError reports anything, with the
// KHR_debug messages logged since the last check appended.
void check_errors(const char* where);

// Turns on synchronous KHR_debug output for the current context (when the extension exists).
// Messages are kept (most recent 64) until taken.
void enable_debug_output();
std::vector<std::string> take_debug_messages();

}  // namespace phonglab::gl

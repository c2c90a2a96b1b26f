// Compiling and linking GLSL. A compile error carries the driver's log, and each line the log
// points at is quoted from the source with the shader's file name.
#pragma once

#include "renderer/gl/handles.hpp"
#include "renderer/gl/loader.hpp"

#include <string>
#include <string_view>

namespace phonglab::gl {

struct ShaderError : GlError {
    using GlError::GlError;
};

// `name` (e.g. "phong.frag") labels the messages. Throws ShaderError.
Shader compile_shader(GLenum type, std::string_view source, std::string_view name);
Program link_program(const Shader& vertex, const Shader& fragment, std::string_view name);

// Adds the quoted source line under each "0:LINE(COL):" or "0(LINE) :" reference in a log.
std::string annotate_log(std::string_view log, std::string_view source, std::string_view name);

}  // namespace phonglab::gl

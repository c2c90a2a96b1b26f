// Loads OpenGL entry points through glad with a pluggable get-proc-address, so one binary can
// run in a window (glfwGetProcAddress) and headless (OSMesaGetProcAddress).
#pragma once

#include <stdexcept>
#include <string>

namespace phonglab::gl {

using Proc = void (*)();
using GetProcAddress = Proc (*)(const char* name);

struct GlError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

struct ContextInfo {
    int major = 0;
    int minor = 0;
    std::string renderer;  // GL_RENDERER
    std::string version;   // GL_VERSION
    bool khr_debug = false;
};

// Loads every GL 3.3 core function (and KHR_debug where present) for the current context.
// Throws GlError when the loader fails or the context is older than 3.3.
ContextInfo load_gl(GetProcAddress get_proc_address);

}  // namespace phonglab::gl

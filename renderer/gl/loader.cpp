#include "renderer/gl/loader.hpp"

#include <glad/gl.h>

namespace phonglab::gl {

ContextInfo load_gl(GetProcAddress get_proc_address) {
    const int version = gladLoadGL(reinterpret_cast<GLADloadfunc>(get_proc_address));
    if (version == 0) throw GlError("load_gl: glad could not load OpenGL (no current context?)");
    ContextInfo info;
    info.major = GLAD_VERSION_MAJOR(version);
    info.minor = GLAD_VERSION_MINOR(version);
    if (info.major < 3 || (info.major == 3 && info.minor < 3)) {
        throw GlError("load_gl: OpenGL 3.3 core is required, the context is " +
                      std::to_string(info.major) + "." + std::to_string(info.minor));
    }
    const auto text = [](GLenum name) {
        const auto* s = reinterpret_cast<const char*>(glGetString(name));
        return std::string(s ? s : "");
    };
    info.renderer = text(GL_RENDERER);
    info.version = text(GL_VERSION);
    info.khr_debug = GLAD_GL_KHR_debug != 0;
    return info;
}

}  // namespace phonglab::gl

#include "renderer/headless/headless_context.hpp"

#include "renderer/gl/debug.hpp"
#include "renderer/headless/osmesa_context.hpp"

namespace phonglab {

HeadlessGl create_headless_context() {
    HeadlessGl gl;
    gl.context = make_osmesa_context();
    gl.info = gl::load_gl(gl.context->proc_loader());
    gl::enable_debug_output();
    return gl;
}

}  // namespace phonglab

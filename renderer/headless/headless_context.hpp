// The one seam between phonglab and a windowless GL implementation. Today it is OSMesa (Mesa's
// llvmpipe); OSMesa is removed from Mesa 25.1 on, and an EGL surfaceless backend can take its
// place by implementing this interface and extending create_headless_context().
#pragma once

#include "renderer/gl/loader.hpp"

#include <memory>
#include <string>

namespace phonglab {

class HeadlessContext {
public:
    virtual ~HeadlessContext() = default;
    // Makes the context current on the calling thread.
    virtual void make_current() = 0;
    virtual gl::GetProcAddress proc_loader() const = 0;
    virtual std::string backend_name() const = 0;
};

// Creates a core-profile context (asks for 3.3, accepts higher), makes it current and loads GL
// through glad. Throws gl::GlError with the reason when no context can be had.
struct HeadlessGl {
    std::unique_ptr<HeadlessContext> context;
    gl::ContextInfo info;
};
HeadlessGl create_headless_context();

}  // namespace phonglab

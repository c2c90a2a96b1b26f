// The one seam between phonglab and a windowless GL implementation: OSMesa (Mesa's llvmpipe,
// removed from Mesa 25.1 on) and EGL with no window (a GPU or Mesa's software device through
// the device platform, or Mesa's surfaceless platform). The build has either or both
// (PHONGLAB_HAVE_OSMESA, PHONGLAB_HAVE_EGL); which one draws is chosen here, once per process.
#pragma once

#include "renderer/gl/loader.hpp"

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace phonglab {

class HeadlessContext {
public:
    virtual ~HeadlessContext() = default;
    // Makes the context current on the calling thread.
    virtual void make_current() = 0;
    virtual gl::GetProcAddress proc_loader() const = 0;
    // "osmesa", "egl-surfaceless" or "egl-device N": what --verbose prints and screenshots record.
    virtual std::string backend_name() const = 0;
};

// auto: a hardware EGL device, else OSMesa, else EGL surfaceless (the first that starts).
// egl: the EGL device `gpu` names, else the first hardware device, else surfaceless.
// surfaceless: Mesa's surfaceless platform only (what the tests pin on llvmpipe).
enum class HeadlessBackend { Auto, Egl, Osmesa, Surfaceless };

struct HeadlessOptions {
    HeadlessBackend backend = HeadlessBackend::Auto;
    std::optional<int> gpu;  // an index of list_egl_devices(); EGL only
};

// "auto|egl|osmesa|surfaceless", as --backend takes it.
std::string backend_choices();
std::optional<HeadlessBackend> parse_backend(std::string_view text);
std::string backend_label(HeadlessBackend backend);

// Which backends this build has (the names parse_backend takes, "auto" aside).
bool osmesa_built();
bool egl_built();

// The options of the environment, which a command's own flags override: PHONGLAB_BACKEND
// (auto|egl|osmesa|surfaceless) and PHONGLAB_EGL_DEVICE (an EGL device's index). Throws
// gl::GlError naming the variable when either holds anything else.
HeadlessOptions headless_options_from_environment();
// Checks what no context is needed to know: a backend this build lacks, --gpu with a backend
// other than auto or egl. Returns the message ("" when fine).
std::string check_headless_options(const HeadlessOptions& options);

// Creates a core-profile context (asks for 3.3, accepts higher), makes it current and loads GL
// through glad. Throws gl::GlError with the reason when no context can be had (for auto: every
// backend's reason, in the order tried).
struct HeadlessGl {
    std::unique_ptr<HeadlessContext> context;
    gl::ContextInfo info;
    std::string backend;  // context->backend_name()
};
HeadlessGl create_headless_context(const HeadlessOptions& options);
// "GL_RENDERER (backend)", as the benches name what they measured on.
std::string renderer_and_backend(const HeadlessGl& gl);
// The command's options (set_command_headless_options()), else the environment's.
HeadlessGl create_headless_context();

// A command's --backend and --gpu over the environment's options, checked. Throws gl::GlError
// naming the flag or variable at fault.
HeadlessOptions headless_options_from_flags(const std::optional<std::string>& backend, const std::optional<int>& gpu);
// What every create_headless_context() of this process uses from now on: a command sets it
// once from its flags, so that each of its parts (bench's modes, render's batch) draws on the
// same backend.
void set_command_headless_options(const HeadlessOptions& options);

// What `phonglab info` reports: each backend this build has, whether it starts and with what.
struct BackendReport {
    std::string name;      // "osmesa", "egl-surfaceless", "egl-device N"
    std::string detail;    // a device's kind and DRM file; empty for the others
    bool started = false;
    std::string renderer;  // GL_RENDERER and GL_VERSION when it started
    std::string version;
    std::string error;     // why it did not
};
std::vector<BackendReport> probe_backends();

}  // namespace phonglab

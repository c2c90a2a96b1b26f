#include "renderer/headless/headless_context.hpp"

#include "renderer/gl/debug.hpp"
#if PHONGLAB_HAVE_EGL
#include "renderer/headless/egl_context.hpp"
#endif
#if PHONGLAB_HAVE_OSMESA
#include "renderer/headless/osmesa_context.hpp"
#endif

#include <charconv>
#include <cstdlib>
#include <functional>
#include <utility>

namespace phonglab {
namespace {

struct BackendName {
    HeadlessBackend backend;
    const char* name;
};
constexpr BackendName kBackendNames[] = {{HeadlessBackend::Auto, "auto"},
                                         {HeadlessBackend::Egl, "egl"},
                                         {HeadlessBackend::Osmesa, "osmesa"},
                                         {HeadlessBackend::Surfaceless, "surfaceless"}};

using Maker = std::function<std::unique_ptr<HeadlessContext>()>;

HeadlessGl started(std::unique_ptr<HeadlessContext> context) {
    HeadlessGl gl;
    gl.context = std::move(context);
    gl.backend = gl.context->backend_name();
    gl.info = gl::load_gl(gl.context->proc_loader());
    gl::enable_debug_output();
    return gl;
}

// Tries each maker in turn; the first context that starts and loads GL 3.3 wins. Otherwise
// throws the one reason, or with several candidates every reason in the order tried.
HeadlessGl first_that_starts(const std::vector<Maker>& candidates) {
    if (candidates.size() == 1) return started(candidates.front()());
    std::string reasons;
    for (const Maker& make : candidates) {
        try {
            return started(make());
        } catch (const gl::GlError& error) {
            reasons += (reasons.empty() ? "" : "; ") + std::string(error.what());
        }
    }
    throw gl::GlError("no headless OpenGL context: " + (reasons.empty() ? std::string("no backend to try") : reasons));
}

#if PHONGLAB_HAVE_EGL
// The EGL devices that are hardware, as makers, in EGL's order.
void add_hardware_devices(std::vector<Maker>& candidates) {
    for (const EglDevice& device : list_egl_devices()) {
        if (device.software) continue;
        const int index = device.index;
        candidates.emplace_back([index] { return make_egl_device_context(index); });
    }
}
#endif

std::optional<HeadlessOptions>& command_options() {
    static std::optional<HeadlessOptions> options;
    return options;
}

std::string variable(const char* name) {
    const char* value = std::getenv(name);
    return value ? value : "";
}

}  // namespace

std::string backend_choices() { return "auto, egl, osmesa or surfaceless"; }

std::optional<HeadlessBackend> parse_backend(std::string_view text) {
    for (const BackendName& b : kBackendNames) {
        if (text == b.name) return b.backend;
    }
    return std::nullopt;
}

std::string backend_label(HeadlessBackend backend) {
    for (const BackendName& b : kBackendNames) {
        if (b.backend == backend) return b.name;
    }
    return "?";
}

bool osmesa_built() { return PHONGLAB_HAVE_OSMESA != 0; }
bool egl_built() { return PHONGLAB_HAVE_EGL != 0; }

HeadlessOptions headless_options_from_environment() {
    HeadlessOptions options;
    const std::string backend = variable("PHONGLAB_BACKEND");
    if (!backend.empty()) {
        const auto parsed = parse_backend(backend);
        if (!parsed) {
            throw gl::GlError("PHONGLAB_BACKEND: must be " + backend_choices() + ", got \"" + backend + "\"");
        }
        options.backend = *parsed;
    }
    const std::string device = variable("PHONGLAB_EGL_DEVICE");
    if (!device.empty()) {
        int index = -1;
        const auto [end, ec] = std::from_chars(device.data(), device.data() + device.size(), index);
        if (ec != std::errc{} || end != device.data() + device.size() || index < 0) {
            throw gl::GlError("PHONGLAB_EGL_DEVICE: must be an EGL device's index (0, 1, ...; phonglab info "
                              "lists them), got \"" + device + "\"");
        }
        options.gpu = index;
    }
    return options;
}

std::string check_headless_options(const HeadlessOptions& options) {
    const bool wants_egl = options.backend == HeadlessBackend::Egl || options.backend == HeadlessBackend::Surfaceless;
    if (wants_egl && !egl_built()) return "this phonglab was built without EGL (backends: osmesa)";
    if (options.backend == HeadlessBackend::Osmesa && !osmesa_built()) {
        return "this phonglab was built without OSMesa (backends: egl, surfaceless)";
    }
    if (options.gpu && options.backend != HeadlessBackend::Auto && options.backend != HeadlessBackend::Egl) {
        return "a GPU (--gpu or PHONGLAB_EGL_DEVICE) is an EGL device: it needs the egl or auto backend, not " +
               backend_label(options.backend);
    }
    if (options.gpu && !egl_built()) return "a GPU (--gpu or PHONGLAB_EGL_DEVICE) needs EGL, which this phonglab was built without";
    return "";
}

HeadlessGl create_headless_context(const HeadlessOptions& options) {
    if (const std::string problem = check_headless_options(options); !problem.empty()) throw gl::GlError(problem);
    std::vector<Maker> candidates;
#if PHONGLAB_HAVE_EGL
    if (options.gpu) {
        // A device named is that device or nothing: a silent fallback would measure the wrong one.
        const int index = *options.gpu;
        candidates.emplace_back([index] { return make_egl_device_context(index); });
        return first_that_starts(candidates);
    }
    if (options.backend == HeadlessBackend::Auto || options.backend == HeadlessBackend::Egl) {
        add_hardware_devices(candidates);
    }
#endif
#if PHONGLAB_HAVE_OSMESA
    if (options.backend == HeadlessBackend::Auto || options.backend == HeadlessBackend::Osmesa) {
        candidates.emplace_back([] { return make_osmesa_context(); });
    }
#endif
#if PHONGLAB_HAVE_EGL
    if (options.backend != HeadlessBackend::Osmesa) {
        candidates.emplace_back([] { return make_egl_surfaceless_context(); });
    }
#endif
    return first_that_starts(candidates);
}

HeadlessGl create_headless_context() {
    return create_headless_context(command_options() ? *command_options() : headless_options_from_environment());
}

HeadlessOptions headless_options_from_flags(const std::optional<std::string>& backend, const std::optional<int>& gpu) {
    HeadlessOptions options = headless_options_from_environment();
    // A flag overrides the environment as a whole: --backend osmesa drops PHONGLAB_EGL_DEVICE,
    // --gpu alone means EGL whatever PHONGLAB_BACKEND says.
    if (backend) {
        const auto parsed = parse_backend(*backend);
        if (!parsed) throw gl::GlError("--backend: must be " + backend_choices() + ", got \"" + *backend + "\"");
        options.backend = *parsed;
        if (*parsed != HeadlessBackend::Auto && *parsed != HeadlessBackend::Egl) options.gpu.reset();
    }
    if (gpu) {
        if (*gpu < 0) throw gl::GlError("--gpu: must be an EGL device's index (0, 1, ...; phonglab info lists them), got " + std::to_string(*gpu));
        options.gpu = *gpu;
        if (!backend) options.backend = HeadlessBackend::Egl;
    }
    if (const std::string problem = check_headless_options(options); !problem.empty()) {
        throw gl::GlError((backend || gpu ? "--backend/--gpu: " : "PHONGLAB_BACKEND/PHONGLAB_EGL_DEVICE: ") + problem);
    }
    return options;
}

void set_command_headless_options(const HeadlessOptions& options) { command_options() = options; }

std::string renderer_and_backend(const HeadlessGl& gl) { return gl.info.renderer + " (" + gl.backend + ")"; }

std::vector<BackendReport> probe_backends() {
    std::vector<std::pair<BackendReport, Maker>> probes;
#if PHONGLAB_HAVE_OSMESA
    probes.push_back({BackendReport{"osmesa", "", false, "", "", ""}, [] { return make_osmesa_context(); }});
#endif
#if PHONGLAB_HAVE_EGL
    for (const EglDevice& device : list_egl_devices()) {
        const int index = device.index;
        std::string detail = device.software ? "software" : "hardware";
        if (!device.drm_file.empty()) detail += ", " + device.drm_file;
        probes.push_back({BackendReport{"egl-device " + std::to_string(index), detail, false, "", "", ""},
                          [index] { return make_egl_device_context(index); }});
    }
    probes.push_back({BackendReport{"egl-surfaceless", "", false, "", "", ""}, [] { return make_egl_surfaceless_context(); }});
#endif
    std::vector<BackendReport> reports;
    for (auto& [report, make] : probes) {
        try {
            const HeadlessGl gl = started(make());
            report.started = true;
            report.renderer = gl.info.renderer;
            report.version = gl.info.version;
        } catch (const gl::GlError& error) {
            report.error = error.what();
        }
        reports.push_back(report);
    }
    return reports;
}

}  // namespace phonglab

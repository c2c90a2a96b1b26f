#include "renderer/headless/egl_context.hpp"

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstdio>
#include <map>
#include <string_view>

namespace phonglab {
namespace {

bool has_extension(const char* list, std::string_view name) {
    if (list == nullptr) return false;
    std::string_view rest(list);
    while (!rest.empty()) {
        const std::size_t space = rest.find(' ');
        if (rest.substr(0, space) == name) return true;
        if (space == std::string_view::npos) break;
        rest.remove_prefix(space + 1);
    }
    return false;
}

std::string egl_error_name(EGLint code) {
    switch (code) {
    case EGL_NOT_INITIALIZED: return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS: return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC: return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE: return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG: return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT: return "EGL_BAD_CONTEXT";
    case EGL_BAD_DISPLAY: return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH: return "EGL_BAD_MATCH";
    case EGL_BAD_PARAMETER: return "EGL_BAD_PARAMETER";
    case EGL_BAD_SURFACE: return "EGL_BAD_SURFACE";
    default: {
        char hex[16];
        std::snprintf(hex, sizeof hex, "0x%04x", unsigned(code));
        return hex;
    }
    }
}

[[noreturn]] void fail(const std::string& where, const std::string& what) {
    throw gl::GlError(where + ": " + what + " (" + egl_error_name(eglGetError()) + ")");
}

// The client extensions' entry points, looked up once (they are not in libEGL's link interface).
struct ClientEntryPoints {
    PFNEGLQUERYDEVICESEXTPROC query_devices = nullptr;
    PFNEGLQUERYDEVICESTRINGEXTPROC query_device_string = nullptr;
    PFNEGLGETPLATFORMDISPLAYEXTPROC get_platform_display = nullptr;
    const char* extensions = nullptr;
};

const ClientEntryPoints& client() {
    static const ClientEntryPoints entry = [] {
        ClientEntryPoints e;
        e.extensions = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
        if (has_extension(e.extensions, "EGL_EXT_device_enumeration") ||
            has_extension(e.extensions, "EGL_EXT_device_base")) {
            e.query_devices = reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
            e.query_device_string =
                reinterpret_cast<PFNEGLQUERYDEVICESTRINGEXTPROC>(eglGetProcAddress("eglQueryDeviceStringEXT"));
        }
        if (has_extension(e.extensions, "EGL_EXT_platform_base")) {
            e.get_platform_display =
                reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
        }
        return e;
    }();
    return entry;
}

constexpr EGLint kMaxDevices = 32;

std::vector<EGLDeviceEXT> device_handles() {
    const ClientEntryPoints& c = client();
    if (c.query_devices == nullptr) return {};
    EGLDeviceEXT devices[kMaxDevices];
    EGLint count = 0;
    if (!c.query_devices(kMaxDevices, devices, &count) || count < 0) return {};
    return std::vector<EGLDeviceEXT>(devices, devices + count);
}

// eglGetPlatformDisplay gives the same display for the same device each time, and
// eglTerminate ends it for every context on it: each context holds a reference, the last one
// terminates.
std::map<EGLDisplay, int>& display_references() {
    static std::map<EGLDisplay, int> references;
    return references;
}

class EglContext final : public HeadlessContext {
public:
    // Takes an uninitialised display; `label` names it in messages and backend_name().
    EglContext(EGLDisplay display, std::string label) : display_(display), label_(std::move(label)) {
        if (display_ == EGL_NO_DISPLAY) fail(label_, "no display");
        EGLint major = 0, minor = 0;
        if (!eglInitialize(display_, &major, &minor)) fail(label_, "eglInitialize failed");
        initialised_ = true;
        ++display_references()[display_];
        try {
            start();
        } catch (...) {
            release();  // what was made so far: a failed start leaves nothing behind
            throw;
        }
    }
    ~EglContext() override { release(); }
    EglContext(const EglContext&) = delete;
    EglContext& operator=(const EglContext&) = delete;

    void make_current() override {
        if (!eglMakeCurrent(display_, surface_, surface_, context_)) fail(label_, "eglMakeCurrent failed");
    }
    // EGL 1.5 (and EGL_KHR_get_all_proc_addresses) returns core GL functions too.
    gl::GetProcAddress proc_loader() const override { return &eglGetProcAddress; }
    std::string backend_name() const override { return label_; }

private:
    void start() {
        if (!eglBindAPI(EGL_OPENGL_API)) fail(label_, "eglBindAPI(EGL_OPENGL_API) failed: no desktop OpenGL");
        const char* extensions = eglQueryString(display_, EGL_EXTENSIONS);
        // A config only where the display needs one: with EGL_KHR_no_config_context (Mesa, NVIDIA)
        // the context renders into framebuffer objects alone.
        EGLConfig config = EGL_NO_CONFIG_KHR;
        if (!has_extension(extensions, "EGL_KHR_no_config_context")) {
            const EGLint wanted[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
                                     EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8, EGL_NONE};
            EGLint found = 0;
            if (!eglChooseConfig(display_, wanted, &config, 1, &found) || found < 1) {
                fail(label_, "no RGBA8 pbuffer config for OpenGL");
            }
        }
        const EGLint attributes[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3,
                                     EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                     EGL_NONE};
        context_ = eglCreateContext(display_, config, EGL_NO_CONTEXT, attributes);
        if (context_ == EGL_NO_CONTEXT) fail(label_, "could not create an OpenGL 3.3 core context");
        // Without EGL_KHR_surfaceless_context a context must be current on a surface: a 1x1
        // pbuffer, never drawn to.
        if (!has_extension(extensions, "EGL_KHR_surfaceless_context")) {
            if (config == EGL_NO_CONFIG_KHR) fail(label_, "neither surfaceless contexts nor a config for a pbuffer");
            const EGLint size[] = {EGL_WIDTH, 1, EGL_HEIGHT, 1, EGL_NONE};
            surface_ = eglCreatePbufferSurface(display_, config, size);
            if (surface_ == EGL_NO_SURFACE) fail(label_, "eglCreatePbufferSurface failed");
        }
        make_current();
    }

    void release() {
        if (display_ == EGL_NO_DISPLAY || !initialised_) return;
        initialised_ = false;
        if (eglGetCurrentContext() == context_) eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        if (surface_ != EGL_NO_SURFACE) eglDestroySurface(display_, surface_);
        if (context_ != EGL_NO_CONTEXT) eglDestroyContext(display_, context_);
        if (--display_references()[display_] > 0) return;
        display_references().erase(display_);
        eglTerminate(display_);
        eglReleaseThread();
    }

    EGLDisplay display_ = EGL_NO_DISPLAY;
    std::string label_;
    bool initialised_ = false;
    EGLContext context_ = EGL_NO_CONTEXT;
    EGLSurface surface_ = EGL_NO_SURFACE;
};

}  // namespace

std::vector<EglDevice> list_egl_devices() {
    const ClientEntryPoints& c = client();
    std::vector<EglDevice> devices;
    const std::vector<EGLDeviceEXT> handles = device_handles();
    for (std::size_t i = 0; i < handles.size(); ++i) {
        EglDevice d;
        d.index = int(i);
        if (c.query_device_string != nullptr) {
            const char* extensions = c.query_device_string(handles[i], EGL_EXTENSIONS);
            d.extensions = extensions ? extensions : "";
            d.software = has_extension(extensions, "EGL_MESA_device_software");
            if (has_extension(extensions, "EGL_EXT_device_drm")) {
                const char* file = c.query_device_string(handles[i], EGL_DRM_DEVICE_FILE_EXT);
                if (file != nullptr) d.drm_file = file;
            }
        }
        devices.push_back(std::move(d));
    }
    return devices;
}

std::unique_ptr<HeadlessContext> make_egl_device_context(int index) {
    const ClientEntryPoints& c = client();
    const std::string label = "egl-device " + std::to_string(index);
    if (c.get_platform_display == nullptr || !has_extension(c.extensions, "EGL_EXT_platform_device")) {
        throw gl::GlError(label + ": this EGL has no device platform (EGL_EXT_platform_device)");
    }
    const std::vector<EGLDeviceEXT> handles = device_handles();
    if (index < 0 || std::size_t(index) >= handles.size()) {
        throw gl::GlError(label + ": no such EGL device (" + std::to_string(handles.size()) + " found, from 0)");
    }
    EGLDisplay display = c.get_platform_display(EGL_PLATFORM_DEVICE_EXT, handles[std::size_t(index)], nullptr);
    return std::make_unique<EglContext>(display, label);
}

std::unique_ptr<HeadlessContext> make_egl_surfaceless_context() {
    const ClientEntryPoints& c = client();
    const std::string label = "egl-surfaceless";
    if (c.get_platform_display == nullptr || !has_extension(c.extensions, "EGL_MESA_platform_surfaceless")) {
        throw gl::GlError(label + ": this EGL has no surfaceless platform (EGL_MESA_platform_surfaceless)");
    }
    EGLDisplay display = c.get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    return std::make_unique<EglContext>(display, label);
}

}  // namespace phonglab

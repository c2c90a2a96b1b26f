// EGL with no window: the device platform (EGL_EXT_platform_device: a GPU, or Mesa's software
// device, reached without a display server) and Mesa's surfaceless platform
// (EGL_MESA_platform_surfaceless). Either renders into framebuffer objects only.
#pragma once

#include "renderer/headless/headless_context.hpp"

#include <string>
#include <vector>

namespace phonglab {

struct EglDevice {
    int index = 0;           // in eglQueryDevicesEXT's order
    bool software = false;   // EGL_MESA_device_software: llvmpipe on the CPU
    std::string drm_file;    // EGL_DRM_DEVICE_FILE_EXT or the render node, when it has one
    std::string extensions;  // the device's own extension string
};

// The devices EGL enumerates (empty when the client lacks EGL_EXT_device_enumeration).
std::vector<EglDevice> list_egl_devices();

// A 3.3+ core context on device `index` of list_egl_devices(). Throws gl::GlError naming the
// step that failed (no such device, eglInitialize, eglCreateContext, eglMakeCurrent).
std::unique_ptr<HeadlessContext> make_egl_device_context(int index);
// The same on Mesa's surfaceless platform.
std::unique_ptr<HeadlessContext> make_egl_surfaceless_context();

}  // namespace phonglab

// What the sanitizer build (cmake/Sanitize.cmake) needs from the editor: nothing else.
#pragma once

namespace phonglab {

// Under AddressSanitizer: marks every Mesa DRI driver loaded so far (the *_dri.so that GLX
// opened for the window's context) as never to be unloaded. libGLX_mesa dlcloses the driver
// when GLFW closes the display, before LeakSanitizer looks at the heap at exit, and a leak of
// the driver's then shows as "<unknown module>", which no suppression can name; kept loaded,
// it is named by its file and tests/sanitizer/lsan.supp can say it is Mesa's. Does nothing in
// other builds. Call it once the window's context is current.
void keep_gl_drivers_loaded_for_leak_reports();

}  // namespace phonglab

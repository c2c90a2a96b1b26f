// What the editor's window needs from GL around Dear ImGui's drawing: clearing and sizing the
// window's framebuffer (or an offscreen target), waiting for the GL to finish, and reading the
// window's back buffer as an image.
#pragma once

#include "core/imaging/image.hpp"
#include "renderer/gl/offscreen_target.hpp"

#include <glm/vec4.hpp>

namespace phonglab::gl {

// Binds the window's framebuffer (0), sets the viewport to width x height and clears it to
// `colour`.
void clear_window(int width, int height, const glm::vec4& colour);
// Clears an offscreen target's colour buffer to `colour`, then binds the window's framebuffer.
void clear_target(const OffscreenTarget& target, const glm::vec4& colour);
// Waits until every GL command issued so far has completed (glFinish).
void finish();
// The window's back buffer, width x height, top row first, alpha 255.
Image read_window(int width, int height);

}  // namespace phonglab::gl

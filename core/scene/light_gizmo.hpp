// Moving lights in the preview by their handles, as arithmetic: where each light's handles are
// (a directional light's on a sphere around the model, in its direction; a point, spot or rect
// light's at its position; a spot's aim at the tip of its axis stroke) and what a drag of one
// to a pixel makes of the light. ui/preview_panel.cpp draws and drags them; tests and the
// editor's `drag-gizmo` verb call the same functions.
#pragma once

#include "core/scene/scene.hpp"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <optional>
#include <vector>

namespace phonglab {

enum class GizmoHandle : unsigned char { Direction, Position, Aim };
const char* to_string(GizmoHandle handle);  // "direction", "position", "aim"

// The sphere the model is drawn within (see LightMarkers): the directional handles sit on a
// sphere kDirectionHandleDistance times as large, around the same centre.
struct GizmoSphere {
    glm::dvec3 centre{0.0};
    double radius = 1.0;
};
inline constexpr double kDirectionHandleDistance = 1.35;
// A spot's aim handle: this far from its position along the axis (the marker's stroke).
inline constexpr double kAimHandleLength = 0.4;

struct GizmoSpot {
    int light = 0;
    GizmoHandle handle = GizmoHandle::Position;
    glm::dvec3 world{0.0};
};

// Every handle of `lights`: one per light, and a spot's aim too.
std::vector<GizmoSpot> gizmo_handles(const std::vector<Light>& lights, const GizmoSphere& model);

// Where a world point lands in a width x height picture of `camera` (pixels, y down), or
// nothing behind the camera.
std::optional<glm::dvec2> project_to_pixels(const Camera& camera, const glm::dvec3& world, int width, int height);

struct Ray {
    glm::dvec3 origin{0.0}, direction{0.0, 0.0, -1.0};  // direction: unit length
};
// The ray from the eye through the pixel (x, y) of that picture.
Ray pixel_ray(const Camera& camera, int width, int height, double x, double y);

// The light after the handle `handle` of `start` (the light as it was when the drag began)
// is dragged to the pixel (x, y):
// - Direction: the handle follows the pointer over its sphere, on the side (towards the eye
//   or away) it started on; off the sphere, along its outline. The direction is the handle's,
//   from the centre.
// - Position: the light moves in the plane through it that faces the eye (a spot keeps its axis).
// - Aim: a spot's axis turns so that its aim handle follows the pointer in the plane through
//   that handle facing the eye.
// Positions stay within the parameter table's range; a drag that would give no direction
// (the aim onto the light itself) leaves the light as it started.
Light drag_handle(const Light& start, GizmoHandle handle, const Camera& camera, int width, int height, double x,
                  double y, const GizmoSphere& model);

}  // namespace phonglab

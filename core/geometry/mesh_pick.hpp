// What a pixel of the picture shows of a mesh: the triangle nearest the eye under it, found on
// the CPU by casting the pixel's ray (the editor's click on the model picks the material there).
#pragma once

#include "core/geometry/mesh.hpp"
#include "core/scene/scene.hpp"

#include <cstddef>
#include <optional>
#include <string>

namespace phonglab {

// The triangle (an index into mesh.indices / 3) nearest the eye along the ray through (x, y), a
// point of a width x height picture (pixels, y down; a pixel's centre is at +0.5) of `camera`,
// the mesh drawn with the transform `model` and no face culled, as the renderer draws a custom
// mesh; nothing when the ray misses it (or the hit is outside the near and far planes).
std::optional<std::size_t> pick_triangle(const Mesh& mesh, const Transform& model, const Camera& camera,
                                         int width, int height, double x, double y);

// The usemtl name of the group that holds the triangle: "" for a mesh without groups.
std::string group_of_triangle(const Mesh& mesh, std::size_t triangle);

}  // namespace phonglab

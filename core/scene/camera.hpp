// Camera and model matrices, computed in double once per draw. The GPU gets them as floats.
#pragma once

#include "core/scene/scene.hpp"
#include "core/support/result.hpp"

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>


namespace phonglab {

glm::dvec3 eye_position(const Camera& camera);
glm::dmat4 view_matrix(const Camera& camera);
// OpenGL clip space (z in [-w, w]); aspect = width / height. The camera's field of view spans
// the smaller side: vertical when the picture is wide, horizontal when it is tall.
glm::dmat4 projection_matrix(const Camera& camera, double aspect);
glm::dmat4 model_matrix(const Transform& transform);
// transpose(inverse(mat3(model))): keeps normals perpendicular to surfaces under non-uniform
// scale. Computed on the CPU in double so the shader does no per-vertex inverse().
glm::dmat3 normal_matrix(const glm::dmat4& model);

// The smallest |det(mat3(model))| phonglab inverts (the normal matrix, the exact sphere's ray).
// The scale range's smallest volume is 1e-4^3 = 1e-12 (params.cpp), so every valid transform
// passes with a margin; below this the inverse has entries above ~1e13 and float normals lose
// their direction.
inline constexpr double kMinModelDeterminant = 1e-13;
// Fails saying why a model matrix cannot be drawn (an entry not finite, or |det| below the
// minimum). validate() and both renderers check it before anything is inverted or uploaded.
Status check_model_matrix(const glm::dmat4& model);

// The pixels-per-triangle target of the automatic tessellation level.
inline constexpr double kAutoPixelsPerTriangle = 64.0;
// The level a scene is drawn at in a width x height picture: Scene::tessellation, or with
// Quality::auto_tessellation the coarsest level at which the shape's front half, projected
// (its bounding sphere, scaled by the largest model scale, seen from the camera), has at most
// kAutoPixelsPerTriangle pixels per triangle. The GPU and the CPU reference both use this.
int effective_tessellation(const Scene& scene, int width, int height);
// How many triangles the shape has at a level (mesh.hpp); the teapot's grows as 4^level too.
double triangles_at(Shape shape, int level);
// The radius, in pixels, of the shape's bounding sphere (scaled by the largest model scale) as
// the camera sees it in a width x height picture.
double projected_radius_px(const Scene& scene, int width, int height);

}  // namespace phonglab

// Camera and model matrices, computed in double once per draw. The GPU gets them as floats.
#pragma once

#include "renderer/model.hpp"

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

}  // namespace phonglab

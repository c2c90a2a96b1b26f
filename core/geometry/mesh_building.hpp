// Small helpers shared by the mesh generators (mesh.cpp, mesh_teapot.cpp, mesh_obj.cpp):
// geometry is computed in double and stored as float.
#pragma once

#include "core/geometry/mesh.hpp"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <cstdint>

namespace phonglab::mesh_building {

inline Vertex make_vertex(const glm::dvec3& position, const glm::dvec3& normal,
                          const glm::dvec2& uv = glm::dvec2{0.0}) {
    return Vertex{glm::vec3(position), glm::vec3(normal), glm::vec2(uv)};
}

inline void push_triangle(Mesh& mesh, std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    mesh.indices.push_back(a);
    mesh.indices.push_back(b);
    mesh.indices.push_back(c);
}

}  // namespace phonglab::mesh_building

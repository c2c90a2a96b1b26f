// Triangle meshes of the preview shapes, the exact triangles the GPU draws and the CPU
// same-triangles reference ray-casts. Object space; see Shape in model.hpp for the sizes.
#pragma once

#include "renderer/model.hpp"

#include <glm/vec3.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace phonglab {

struct Vertex {
    glm::vec3 position;
    glm::vec3 normal;  // unit length, the exact surface normal at `position`
};

struct Mesh {
    std::vector<Vertex> vertices;
    std::vector<std::uint32_t> indices;  // triangles, counter-clockwise seen from outside
};

// A mesh from a file (an OBJ, mesh_obj.hpp) drawn in place of the scene's shape. `key` names
// it in caches: the same key must mean the same triangles.
struct CustomMesh {
    std::string key;
    Mesh mesh;
};

inline constexpr int kMinTessellation = 0;
inline constexpr int kMaxTessellation = 7;

// What `level` means, per shape (level is clamped to [kMinTessellation, kMaxTessellation]):
//   sphere: icosahedron subdivided `level` times, 20 * 4^level triangles, vertices on the sphere;
//   cube:   each face a (2^level x 2^level) grid, flat normals;
//   plane:  a (2^level x 2^level) grid;
//   torus:  6 * 2^level segments around the ring, 3 * 2^level around the tube;
//   teapot: its 32 Bezier patches, each a grid of 2^(level-1) (at least 2) segments a side
//           (mesh_teapot.hpp), so level 4 is about as many triangles as the level-4 sphere.
Mesh make_mesh(Shape shape, int level);
Mesh make_sphere(int level);
Mesh make_cube(int level);
Mesh make_plane(int level);
Mesh make_torus(int level);

inline constexpr double kSphereRadius = 1.0;
inline constexpr double kCubeHalfExtent = 0.57735026918962576;   // 1/sqrt(3)
inline constexpr double kPlaneHalfExtent = 0.70710678118654752;  // 1/sqrt(2)
inline constexpr double kTorusRingRadius = 0.7;
inline constexpr double kTorusTubeRadius = 0.3;

}  // namespace phonglab

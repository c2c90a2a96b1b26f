// Triangle meshes of the preview shapes, the exact triangles the GPU draws and the CPU
// same-triangles reference ray-casts. Object space; see Shape in scene.hpp for the sizes.
#pragma once

#include "core/scene/scene.hpp"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace phonglab {

struct Vertex {
    glm::vec3 position;
    glm::vec3 normal;  // unit length, the exact surface normal at `position`
    glm::vec2 uv;      // texture coordinates: (0, 0) the picture's bottom left, (1, 1) its top
                       // right (OBJ's and GL's convention; an Image's row 0 is the top)
};

// A run of a mesh's triangles drawn in one material: an OBJ's `usemtl` groups, each material's
// triangles together (one draw range each).
struct MeshGroup {
    std::string material;     // the usemtl name, UTF-8; "" for faces before any usemtl
    std::uint32_t first = 0;  // into Mesh::indices: a multiple of 3
    std::uint32_t count = 0;  // indices, a multiple of 3, never 0

    friend bool operator==(const MeshGroup&, const MeshGroup&) = default;
};

struct Mesh {
    std::vector<Vertex> vertices;
    std::vector<std::uint32_t> indices;  // triangles, counter-clockwise seen from outside
    // Empty: the whole mesh in one material. Otherwise the groups cover `indices` in order,
    // each material once.
    std::vector<MeshGroup> groups;
};

// How far a mesh's normals turn within its triangles, in radians, for the accuracy budget
// (core/scene/quality_budget.hpp): `corner_spread` the widest angle between two corner normals
// of one triangle (what per-vertex shading's error grows with), `face_offset` the widest between
// a triangle's own normal (the cross product of its edges, as flat shading uses it) and one of
// its corner normals (what flat shading's error grows with: a corner's is the farthest an
// interpolated normal gets from it). Triangles of no area are left out: they cover no pixel.
struct NormalSpread {
    double corner_spread = 0;
    double face_offset = 0;
    double longest_edge = 0;    // object space: how far l and v turn across a triangle
    std::size_t triangles = 0;  // with area
};
NormalSpread measure_normal_spread(const Mesh& mesh);

// A mesh from a file (an OBJ, mesh_obj.hpp) drawn in place of the scene's shape. `key` names
// it in caches: the same key must mean the same triangles. `spread` is measure_normal_spread's
// when known (make_custom_mesh measures it, once: it reads every triangle); unknown, the
// accuracy budget draws the mesh per fragment, its exact choice.
struct CustomMesh {
    std::string key;
    Mesh mesh;
    std::optional<NormalSpread> spread;
};
CustomMesh make_custom_mesh(std::string key, Mesh mesh);

inline constexpr int kMinTessellation = 0;
inline constexpr int kMaxTessellation = 7;

// What `level` means, per shape (level is clamped to [kMinTessellation, kMaxTessellation]):
//   sphere: icosahedron subdivided `level` times, 20 * 4^level triangles, vertices on the sphere;
//   cube:   each face a (2^level x 2^level) grid, flat normals;
//   plane:  a (2^level x 2^level) grid;
//   torus:  6 * 2^level segments around the ring, 3 * 2^level around the tube;
//   teapot: its 32 Bezier patches, each a grid of 2^(level-1) (at least 2) segments a side
//           (mesh_teapot.hpp), so level 4 is about as many triangles as the level-4 sphere.
// Texture coordinates, per shape; each seen from outside reads unmirrored (u right, v up):
//   sphere: equirectangular with +y north: u = 0.5 + atan2(x, z) / 2pi (the image's centre
//           faces +z, the seam is the half-meridian x = 0, z < 0), v = 0.5 + asin(y) / pi
//           (0 at the south pole, 1 at the north). Vertices on the seam are duplicated with
//           u = 0 and u = 1, and a pole vertex once per triangle with the mean u of the
//           triangle's other two corners, so no triangle interpolates across the seam. The
//           seam cuts through some triangles (no chain of edges runs pole to pole): their
//           corners just east of it (small u) get u + 1, so u goes past 1 by less than such
//           a triangle's width (at most 0.25, round the level-0 poles): sample with
//           GL_REPEAT in u;
//   cube:   each face 0..1 over the whole face;
//   plane:  0..1 over the square, u along +x, v along +y;
//   torus:  u = 0..1 once around the ring (from +x towards +y), v = 0..1 once around the
//           tube (from the outer equator towards +z); the seam vertices are duplicated;
//   teapot: each patch's own Bezier parameters (mesh_teapot.hpp), 0..1 on every patch.
// Duplicated vertices have exactly the same position and normal as the original, so in
// positions the sphere and the torus stay closed.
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
// The exact torus (Quality::exact_torus): Newton's steps on its distance from the triangle's
// point, in the shader and in the reference of that mode (phong_model.glsl, torus_newton).
inline constexpr int kTorusGpuSteps = 3;

}  // namespace phonglab

// The meshes PhongRenderer draws, uploaded once and kept: the built-in shapes by shape and
// tessellation level, custom meshes (an OBJ) by their key; the few drawn lately.
#pragma once

#include "renderer/gl/handles.hpp"
#include "core/geometry/mesh.hpp"

#include <cstddef>
#include <string>
#include <vector>

namespace phonglab::gl {

struct GpuMesh {
    Shape shape;
    int level;
    std::string custom_key;  // empty for the built-in shapes
    VertexArray vertex_array;
    Buffer vertices;
    Buffer indices;
    GLsizei index_count = 0;
};

class MeshCache {
public:
    static constexpr std::size_t kMaxMeshes = 6;

    // `custom` when given (its key names it), else the built-in `shape` at `level` (clamped to
    // the tessellation range); uploaded on first use, the oldest dropped past kMaxMeshes.
    const GpuMesh& get(Shape shape, int level, const CustomMesh* custom);
    // How many meshes have been uploaded, ever (a material edit must upload none).
    std::size_t uploads() const { return uploads_; }

private:
    std::vector<GpuMesh> meshes_;  // the shapes drawn lately, most recent last
    std::size_t uploads_ = 0;
};

}  // namespace phonglab::gl

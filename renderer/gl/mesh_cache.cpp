#include "renderer/gl/mesh_cache.hpp"

#include "renderer/gl/debug.hpp"

#include <algorithm>
#include <cstddef>
#include <cstdint>

namespace phonglab::gl {

namespace {

GpuMesh upload(Shape shape, int level, const std::string& key, const Mesh& mesh) {
    GpuMesh gpu{shape,
                level,
                key,
                make_vertex_array(),
                make_buffer(),
                make_buffer(),
                static_cast<GLsizei>(mesh.indices.size())};
    glBindVertexArray(gpu.vertex_array.id());
    glBindBuffer(GL_ARRAY_BUFFER, gpu.vertices.id());
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(mesh.vertices.size() * sizeof(Vertex)),
                 mesh.vertices.data(), GL_STATIC_DRAW);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, gpu.indices.id());
    glBufferData(GL_ELEMENT_ARRAY_BUFFER,
                 static_cast<GLsizeiptr>(mesh.indices.size() * sizeof(std::uint32_t)),
                 mesh.indices.data(), GL_STATIC_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                          reinterpret_cast<const void*>(offsetof(Vertex, position)));
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                          reinterpret_cast<const void*>(offsetof(Vertex, normal)));
    glEnableVertexAttribArray(2);
    glVertexAttribPointer(2, 2, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                          reinterpret_cast<const void*>(offsetof(Vertex, uv)));
    glBindVertexArray(0);
    check_errors("PhongRenderer: uploading the mesh");
    return gpu;
}

}  // namespace

const GpuMesh& MeshCache::get(Shape shape, int level, const CustomMesh* custom) {
    level = std::clamp(level, kMinTessellation, kMaxTessellation);
    const std::string key = custom ? custom->key : std::string();
    for (const GpuMesh& cached : meshes_) {
        if (custom
                ? cached.custom_key == key
                : (cached.custom_key.empty() && cached.shape == shape && cached.level == level)) {
            return cached;
        }
    }
    Mesh built;
    if (!custom) built = make_mesh(shape, level);
    GpuMesh gpu = upload(shape, level, key, custom ? custom->mesh : built);
    ++uploads_;
    if (meshes_.size() >= kMaxMeshes) meshes_.erase(meshes_.begin());
    meshes_.push_back(std::move(gpu));
    return meshes_.back();
}

}  // namespace phonglab::gl

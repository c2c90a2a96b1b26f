// The GPU Phong renderer: OpenGL 3.3 core, per-fragment lighting in world space.
#pragma once

#include "renderer/gl/handles.hpp"
#include "renderer/gl/offscreen_target.hpp"
#include "renderer/image.hpp"
#include "renderer/model.hpp"

#include <optional>

namespace phonglab::gl {

class PhongRenderer {
public:
    // Compiles the shaders embedded from renderer/shaders/. Needs a current GL 3.3 context.
    // Throws ShaderError (with the driver's log) if they do not compile.
    PhongRenderer();

    // Draws the scene into `target`, setting every piece of GL state it relies on first.
    void render(const Scene& scene, const OffscreenTarget& target);
    // Convenience: a fresh target of the given size, rendered and read back top-down.
    Image render_image(const Scene& scene, int width, int height);

    GLuint program() const { return program_.id(); }

private:
    struct GpuMesh {
        Shape shape;
        int level;
        VertexArray vertex_array;
        Buffer vertices;
        Buffer indices;
        GLsizei index_count = 0;
    };
    const GpuMesh& mesh_for(Shape shape, int level);
    GLint uniform(const char* name) const;

    Program program_;
    std::optional<GpuMesh> mesh_;  // the last shape drawn, kept until the shape changes
};

}  // namespace phonglab::gl

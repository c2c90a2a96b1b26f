// Move-only owners of GL object names: copy is deleted, move is noexcept and leaves the source
// empty, the destructor deletes a non-zero name, release() hands the name out.
#pragma once

#include <glad/gl.h>

#include <utility>

namespace phonglab::gl {

template <void (*Delete)(GLuint)>
class Object {
public:
    Object() noexcept = default;
    explicit Object(GLuint id) noexcept : id_(id) {}
    ~Object() { reset(); }
    Object(const Object&) = delete;
    Object& operator=(const Object&) = delete;
    Object(Object&& other) noexcept : id_(std::exchange(other.id_, 0)) {}
    Object& operator=(Object&& other) noexcept {
        if (this != &other) {
            reset();
            id_ = std::exchange(other.id_, 0);
        }
        return *this;
    }

    GLuint id() const noexcept { return id_; }
    explicit operator bool() const noexcept { return id_ != 0; }
    [[nodiscard]] GLuint release() noexcept { return std::exchange(id_, 0); }
    void reset() noexcept {
        if (id_ != 0) Delete(std::exchange(id_, 0));
    }

private:
    GLuint id_ = 0;
};

void delete_buffer(GLuint id);
void delete_vertex_array(GLuint id);
void delete_shader(GLuint id);
void delete_program(GLuint id);
void delete_framebuffer(GLuint id);
void delete_renderbuffer(GLuint id);
void delete_texture(GLuint id);
void delete_query(GLuint id);

using Buffer = Object<delete_buffer>;
using VertexArray = Object<delete_vertex_array>;
using Shader = Object<delete_shader>;
using Program = Object<delete_program>;
using Framebuffer = Object<delete_framebuffer>;
using Renderbuffer = Object<delete_renderbuffer>;
using Texture = Object<delete_texture>;
using Query = Object<delete_query>;

Buffer make_buffer();
VertexArray make_vertex_array();
Framebuffer make_framebuffer();
Renderbuffer make_renderbuffer();
Texture make_texture();
Query make_query();

}  // namespace phonglab::gl

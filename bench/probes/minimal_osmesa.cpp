// A minimal hand-written OSMesa program drawing the same triangles with the same shader as
// phonglab's per-fragment Phong mode, timed round-robin against phonglab's own renderer in one
// run: the cost of phonglab's abstractions (RAII handles, the renderer's state setting, uniform
// look-ups, mesh cache) is the ratio it prints.
//
//   build/bench/phonglab_minimal_osmesa [WxH] [FRAMES]     (default 512x512, 100)
#include "core/scene/camera.hpp"
#include "renderer/gl/offscreen_target.hpp"
#include "renderer/gl/phong_renderer.hpp"
#include "core/geometry/mesh.hpp"
#include "core/scene/params.hpp"
#include "renderer/shader_features.hpp"

#include "phonglab_shaders.hpp"

#include <GL/osmesa.h>
#include <glad/gl.h>
#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

namespace {

using Clock = std::chrono::steady_clock;

GLuint compile(GLenum type, const std::string& source) {
    const GLuint shader = glCreateShader(type);
    const char* text = source.c_str();
    glShaderSource(shader, 1, &text, nullptr);
    glCompileShader(shader);
    GLint ok = 0;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        char log[4096];
        glGetShaderInfoLog(shader, sizeof log, nullptr, log);
        std::fprintf(stderr, "compile failed: %s\n", log);
        std::exit(1);
    }
    return shader;
}

double median(std::vector<double> v) {
    std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(v.size() / 2), v.end());
    return v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
    int width = 512, height = 512, frames = 100;
    if (argc > 1) {
        const auto size = phonglab::parse_image_size(argv[1]);
        if (!size) {
            std::fprintf(stderr, "usage: %s [WxH] [FRAMES]\n", argv[0]);
            return 2;
        }
        std::tie(width, height) = *size;
    }
    if (argc > 2) frames = std::max(1, std::atoi(argv[2]));

    const int attributes[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 0, OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                              OSMESA_CONTEXT_MAJOR_VERSION, 3, OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
    OSMesaContext context = OSMesaCreateContextAttribs(attributes, nullptr);
    std::vector<unsigned char> buffer(16 * 4);
    if (!context || !OSMesaMakeCurrent(context, buffer.data(), GL_UNSIGNED_BYTE, 4, 4) ||
        !gladLoadGL(reinterpret_cast<GLADloadfunc>(&OSMesaGetProcAddress))) {
        std::fprintf(stderr, "no OSMesa 3.3 core context\n");
        return 1;
    }

    // --- The minimal program: one FBO, one VAO, one program, uniforms set once. ---
    const phonglab::Scene scene;
    // The specialised shader of the default scene: one directional light, every term.
    const std::string prefix = "#version 330 core\n" +
                               phonglab::shader_defines(phonglab::shader_features(scene, phonglab::ShaderMode::Specialised)) +
                               phonglab::gl::shader_library();
    const GLuint program = glCreateProgram();
    glAttachShader(program, compile(GL_VERTEX_SHADER, prefix + std::string(phonglab_shaders::phong_vert)));
    glAttachShader(program, compile(GL_FRAGMENT_SHADER, prefix + std::string(phonglab_shaders::phong_frag)));
    glLinkProgram(program);

    const phonglab::Mesh mesh = phonglab::make_sphere(scene.tessellation);
    GLuint vao = 0, buffers[2] = {};
    glGenVertexArrays(1, &vao);
    glGenBuffers(2, buffers);
    glBindVertexArray(vao);
    glBindBuffer(GL_ARRAY_BUFFER, buffers[0]);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(mesh.vertices.size() * sizeof(phonglab::Vertex)), mesh.vertices.data(), GL_STATIC_DRAW);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffers[1]);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(mesh.indices.size() * 4), mesh.indices.data(), GL_STATIC_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(phonglab::Vertex), nullptr);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(phonglab::Vertex), reinterpret_cast<void*>(sizeof(glm::vec3)));

    GLuint fbo = 0, rbo[2] = {};
    glGenFramebuffers(1, &fbo);
    glGenRenderbuffers(2, rbo);
    glBindRenderbuffer(GL_RENDERBUFFER, rbo[0]);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
    glBindRenderbuffer(GL_RENDERBUFFER, rbo[1]);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width, height);

    const glm::mat4 model(phonglab::model_matrix(scene.transform));
    const glm::mat4 vp(phonglab::projection_matrix(scene.camera, double(width) / height) * phonglab::view_matrix(scene.camera));
    const glm::mat3 normals(phonglab::normal_matrix(phonglab::model_matrix(scene.transform)));
    const glm::vec3 eye(phonglab::eye_position(scene.camera));
    const glm::vec3 l(glm::normalize(glm::dvec3(scene.lights[0].direction)));
    glUseProgram(program);
    const auto u = [&](const char* name) { return glGetUniformLocation(program, name); };
    glUniformMatrix4fv(u("u_model"), 1, GL_FALSE, glm::value_ptr(model));
    glUniformMatrix4fv(u("u_view_projection"), 1, GL_FALSE, glm::value_ptr(vp));
    glUniformMatrix3fv(u("u_normal_matrix"), 1, GL_FALSE, glm::value_ptr(normals));
    glUniform3fv(u("u_eye"), 1, glm::value_ptr(eye));
    const phonglab::Material& m = scene.material;
    glUniform3fv(u("u_material.ambient"), 1, glm::value_ptr(m.ambient));
    glUniform3fv(u("u_material.diffuse"), 1, glm::value_ptr(m.diffuse));
    glUniform3fv(u("u_material.specular"), 1, glm::value_ptr(m.specular));
    glUniform3fv(u("u_material.emissive"), 1, glm::value_ptr(m.emissive));
    glUniform1f(u("u_material.shininess"), m.shininess);
    glUniform3fv(u("u_lights[0].direction"), 1, glm::value_ptr(l));
    glUniform3fv(u("u_lights[0].ambient"), 1, glm::value_ptr(scene.lights[0].ambient));
    glUniform3fv(u("u_lights[0].diffuse"), 1, glm::value_ptr(scene.lights[0].diffuse));
    glUniform3fv(u("u_lights[0].specular"), 1, glm::value_ptr(scene.lights[0].specular));
    glUniform1i(u("u_tone_map"), 0);
    glUniform1i(u("u_encoding"), 0);

    const auto minimal_frame = [&] {
        glBindFramebuffer(GL_FRAMEBUFFER, fbo);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rbo[0]);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, rbo[1]);
        glViewport(0, 0, width, height);
        glEnable(GL_DEPTH_TEST);
        glClearColor(0.05f, 0.05f, 0.06f, 1);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glUseProgram(program);
        glBindVertexArray(vao);
        glDrawElements(GL_TRIANGLES, GLsizei(mesh.indices.size()), GL_UNSIGNED_INT, nullptr);
    };

    // --- phonglab's own path, the same scene. ---
    phonglab::gl::PhongRenderer renderer;
    const phonglab::gl::OffscreenTarget target(width, height);
    const auto phonglab_frame = [&] { renderer.render(scene, target); };

    for (int i = 0; i < 5; ++i) {
        minimal_frame();
        phonglab_frame();
        glFinish();
    }
    std::vector<double> minimal_ms, phonglab_ms;
    for (int i = 0; i < frames; ++i) {
        auto start = Clock::now();
        minimal_frame();
        glFinish();
        minimal_ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - start).count());
        start = Clock::now();
        phonglab_frame();
        glFinish();
        phonglab_ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - start).count());
    }
    const double a = median(minimal_ms), b = median(phonglab_ms);
    std::printf("%dx%d, %d frames each, round-robin, glFinish per frame\n", width, height, frames);
    std::printf("minimal OSMesa program  median %.3f ms\n", a);
    std::printf("phonglab PhongRenderer  median %.3f ms\n", b);
    std::printf("ratio phonglab / minimal %.3f\n", b / a);
    OSMesaDestroyContext(context);
    return 0;
}

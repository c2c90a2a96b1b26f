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
#include "core/support/result.hpp"
#include "renderer/shader_features.hpp"

#include "phonglab_shaders.hpp"

#include <GL/osmesa.h>
#include <glad/gl.h>
#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <utility>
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

struct ProbeOptions {
    int width = 512, height = 512, frames = 100;
};

// [WxH] [FRAMES]; a size that does not parse is a usage error.
phonglab::Result<ProbeOptions> parse_arguments(int argc, char** argv) {
    ProbeOptions options;
    if (argc > 1) {
        const auto size = phonglab::parse_image_size(argv[1]);
        if (!size) return phonglab::Error{"usage: " + std::string(argv[0]) + " [WxH] [FRAMES]"};
        std::tie(options.width, options.height) = *size;
    }
    if (argc > 2) options.frames = std::max(1, std::atoi(argv[2]));
    return options;
}

// An OSMesa 3.3 core context, current on a 4x4 buffer (`buffer`), with GL loaded; null if none.
OSMesaContext create_context(std::vector<unsigned char>& buffer) {
    const int attributes[] = {OSMESA_FORMAT,
                              OSMESA_RGBA,
                              OSMESA_DEPTH_BITS,
                              0,
                              OSMESA_PROFILE,
                              OSMESA_CORE_PROFILE,
                              OSMESA_CONTEXT_MAJOR_VERSION,
                              3,
                              OSMESA_CONTEXT_MINOR_VERSION,
                              3,
                              0};
    OSMesaContext context = OSMesaCreateContextAttribs(attributes, nullptr);
    buffer.assign(16 * 4, 0);
    if (!context || !OSMesaMakeCurrent(context, buffer.data(), GL_UNSIGNED_BYTE, 4, 4) ||
        !gladLoadGL(reinterpret_cast<GLADloadfunc>(&OSMesaGetProcAddress))) {
        return nullptr;
    }
    return context;
}

// The minimal program: one FBO, one VAO, one program, uniforms set once.
struct MinimalProgram {
    GLuint program = 0, vao = 0, fbo = 0;
    GLuint buffers[2] = {}, rbo[2] = {};
    GLsizei index_count = 0;
    int width = 0, height = 0;

    void draw() const {
        glBindFramebuffer(GL_FRAMEBUFFER, fbo);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rbo[0]);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, rbo[1]);
        glViewport(0, 0, width, height);
        glEnable(GL_DEPTH_TEST);
        glClearColor(0.05f, 0.05f, 0.06f, 1);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glUseProgram(program);
        glBindVertexArray(vao);
        glDrawElements(GL_TRIANGLES, index_count, GL_UNSIGNED_INT, nullptr);
    }
};

// The specialised shader of the default scene: one directional light, every term.
GLuint build_program(const phonglab::Scene& scene) {
    const std::string prefix = "#version 330 core\n" +
                               phonglab::shader_defines(phonglab::shader_features(
                                   scene, phonglab::ShaderMode::Specialised)) +
                               phonglab::gl::shader_library();
    const GLuint program = glCreateProgram();
    glAttachShader(program,
                   compile(GL_VERTEX_SHADER, prefix + std::string(phonglab_shaders::phong_vert)));
    glAttachShader(program,
                   compile(GL_FRAGMENT_SHADER, prefix + std::string(phonglab_shaders::phong_frag)));
    glLinkProgram(program);
    return program;
}

void upload_mesh(MinimalProgram& p, const phonglab::Mesh& mesh) {
    p.index_count = GLsizei(mesh.indices.size());
    glGenVertexArrays(1, &p.vao);
    glGenBuffers(2, p.buffers);
    glBindVertexArray(p.vao);
    glBindBuffer(GL_ARRAY_BUFFER, p.buffers[0]);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(mesh.vertices.size() * sizeof(phonglab::Vertex)),
                 mesh.vertices.data(), GL_STATIC_DRAW);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, p.buffers[1]);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(mesh.indices.size() * 4), mesh.indices.data(),
                 GL_STATIC_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(phonglab::Vertex), nullptr);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(phonglab::Vertex),
                          reinterpret_cast<void*>(sizeof(glm::vec3)));
}

void make_framebuffer(MinimalProgram& p) {
    glGenFramebuffers(1, &p.fbo);
    glGenRenderbuffers(2, p.rbo);
    glBindRenderbuffer(GL_RENDERBUFFER, p.rbo[0]);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, p.width, p.height);
    glBindRenderbuffer(GL_RENDERBUFFER, p.rbo[1]);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, p.width, p.height);
}

void set_uniforms(const MinimalProgram& p, const phonglab::Scene& scene) {
    const glm::mat4 model(phonglab::model_matrix(scene.transform));
    const glm::mat4 vp(phonglab::projection_matrix(scene.camera, double(p.width) / p.height) *
                       phonglab::view_matrix(scene.camera));
    const glm::mat3 normals(phonglab::normal_matrix(phonglab::model_matrix(scene.transform)));
    const glm::vec3 eye(phonglab::eye_position(scene.camera));
    const glm::vec3 l(glm::normalize(glm::dvec3(scene.lights[0].direction)));
    glUseProgram(p.program);
    const auto u = [&](const char* name) { return glGetUniformLocation(p.program, name); };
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
}

MinimalProgram make_minimal_program(const phonglab::Scene& scene, int width, int height) {
    MinimalProgram p;
    p.width = width;
    p.height = height;
    p.program = build_program(scene);
    upload_mesh(p, phonglab::make_sphere(scene.tessellation));
    make_framebuffer(p);
    set_uniforms(p, scene);
    return p;
}

// 5 warm-up frames each, then `frames` of each timed round-robin with glFinish; the medians.
template <class MinimalFrame, class PhonglabFrame>
std::pair<double, double> time_round_robin(MinimalFrame minimal_frame, PhonglabFrame phonglab_frame,
                                           int frames) {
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
        minimal_ms.push_back(
            std::chrono::duration<double, std::milli>(Clock::now() - start).count());
        start = Clock::now();
        phonglab_frame();
        glFinish();
        phonglab_ms.push_back(
            std::chrono::duration<double, std::milli>(Clock::now() - start).count());
    }
    return {median(minimal_ms), median(phonglab_ms)};
}

}  // namespace

int main(int argc, char** argv) {
    const phonglab::Result<ProbeOptions> options = parse_arguments(argc, argv);
    if (!options) {
        std::fprintf(stderr, "%s\n", options.error().message.c_str());
        return 2;
    }
    const auto [width, height, frames] = *options;
    std::vector<unsigned char> buffer;
    OSMesaContext context = create_context(buffer);
    if (!context) {
        std::fprintf(stderr, "no OSMesa 3.3 core context\n");
        return 1;
    }
    const phonglab::Scene scene;
    const MinimalProgram minimal = make_minimal_program(scene, width, height);
    // phonglab's own path, the same scene.
    phonglab::gl::PhongRenderer renderer;
    const phonglab::gl::OffscreenTarget target(width, height);
    const auto [a, b] =
        time_round_robin([&] { minimal.draw(); }, [&] { renderer.render(scene, target); }, frames);
    std::printf("%dx%d, %d frames each, round-robin, glFinish per frame\n", width, height, frames);
    std::printf("minimal OSMesa program  median %.3f ms\n", a);
    std::printf("phonglab PhongRenderer  median %.3f ms\n", b);
    std::printf("ratio phonglab / minimal %.3f\n", b / a);
    OSMesaDestroyContext(context);
    return 0;
}

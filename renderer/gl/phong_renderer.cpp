#include "renderer/gl/phong_renderer.hpp"

#include "core/scene/camera.hpp"
#include "renderer/gl/debug.hpp"
#include "renderer/gl/shader.hpp"
#include "core/geometry/mesh.hpp"
#include "renderer/reference/phong_reference.hpp"

#include "phonglab_shaders.hpp"

#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <limits>
#include <cstddef>
#include <cstdio>
#include <stdexcept>

namespace phonglab::gl {

namespace {

// The variant's source of one stage: version, defines, the shared code, the stage's file.
std::string assemble(const std::string& defines, std::string_view stage) {
    return "#version 330 core\n" + defines + shader_library() + "\n" + std::string(stage);
}

std::string glsl_float(float value) {
    char text[32];
    std::snprintf(text, sizeof text, "%.9g", double(value));
    std::string literal(text);
    if (literal.find_first_of(".e") == std::string::npos) literal += ".0";
    return literal;
}

std::string glsl_vec3(const glm::vec3& v) {
    return "vec3(" + glsl_float(v.x) + ", " + glsl_float(v.y) + ", " + glsl_float(v.z) + ")";
}

std::string glsl_int(int value) { return std::to_string(value); }

// Puts two flags back as they were when it goes out of scope.
struct Restore {
    bool& first;
    bool& second;
    bool first_value = first;
    bool second_value = second;
    ~Restore() {
        first = first_value;
        second = second_value;
    }
};

}  // namespace

std::string shader_library() {
    // phong_model.glsl is C++ too (renderer/reference/phong_reference.hpp): these make it GLSL.
    return "#define real float\n#define PL_FN\n#define PL_CONST const\n#define PL_REAL(x) float(x)\n" +
           std::string(phonglab_shaders::phong_model_glsl) + "\n" + std::string(phonglab_shaders::phong_common_glsl) +
           "\n";
}

namespace {

// A light as the shader's struct Light holds it: direction unit, cone angles as cosines.
struct GpuLight {
    glm::vec3 position, direction, ambient, diffuse, specular, attenuation;
    float cos_inner, cos_outer;
    int type;
};

GpuLight gpu_light(const Light& l) {
    return {l.position,
            glm::vec3(safe_normalize(glm::dvec3(l.direction))),
            l.ambient,
            l.diffuse,
            l.specular,
            l.attenuation,
            static_cast<float>(cone_cosine(l.inner_deg)),
            static_cast<float>(cone_cosine(l.outer_deg)),
            static_cast<int>(l.type)};
}

}  // namespace

std::string folded_scene_defines(const Material& m, const std::vector<Light>& lights, ShaderMode mode) {
    std::string out = "#define FOLDED_MATERIAL Material(" + glsl_vec3(m.ambient) + ", " + glsl_vec3(m.diffuse) + ", " +
                      glsl_vec3(m.specular) + ", " + glsl_vec3(m.emissive) + ", " + glsl_float(m.shininess) + ")\n";
    // The generic shader's array has kMaxLights entries; the ones beyond the count are unused.
    const std::size_t size = mode == ShaderMode::Generic ? std::size_t(kMaxLights) : lights.size();
    if (size == 0) return out;
    out += "#define FOLDED_LIGHTS Light[" + std::to_string(size) + "](";
    for (std::size_t i = 0; i < size; ++i) {
        const GpuLight g = gpu_light(i < lights.size() ? lights[i] : Light{});
        out += std::string(i ? ", " : "") + "Light(" + glsl_vec3(g.position) + ", " + glsl_vec3(g.direction) + ", " +
               glsl_vec3(g.ambient) + ", " + glsl_vec3(g.diffuse) + ", " + glsl_vec3(g.specular) + ", " +
               glsl_vec3(g.attenuation) + ", " + glsl_float(g.cos_inner) + ", " + glsl_float(g.cos_outer) + ", " +
               glsl_int(g.type) + ")";
    }
    return out + ")\n";
}

void set_shading_uniforms(GLuint program, const Material& m, const std::vector<Light>& lights,
                          const OutputSettings& output, const TermSwitches& terms) {
    const auto at = [program](const std::string& name) { return glGetUniformLocation(program, name.c_str()); };
    glUniform3fv(at("u_material.ambient"), 1, glm::value_ptr(m.ambient));
    glUniform3fv(at("u_material.diffuse"), 1, glm::value_ptr(m.diffuse));
    glUniform3fv(at("u_material.specular"), 1, glm::value_ptr(m.specular));
    glUniform3fv(at("u_material.emissive"), 1, glm::value_ptr(m.emissive));
    glUniform1f(at("u_material.shininess"), m.shininess);
    for (std::size_t i = 0; i < lights.size() && i < std::size_t(kMaxLights); ++i) {
        const GpuLight g = gpu_light(lights[i]);
        const std::string base = "u_lights[" + std::to_string(i) + "].";
        glUniform3fv(at(base + "position"), 1, glm::value_ptr(g.position));
        glUniform3fv(at(base + "direction"), 1, glm::value_ptr(g.direction));
        glUniform3fv(at(base + "ambient"), 1, glm::value_ptr(g.ambient));
        glUniform3fv(at(base + "diffuse"), 1, glm::value_ptr(g.diffuse));
        glUniform3fv(at(base + "specular"), 1, glm::value_ptr(g.specular));
        glUniform3fv(at(base + "attenuation"), 1, glm::value_ptr(g.attenuation));
        glUniform1f(at(base + "cos_inner"), g.cos_inner);
        glUniform1f(at(base + "cos_outer"), g.cos_outer);
        glUniform1i(at(base + "type"), g.type);
    }
    glUniform1i(at("u_light_count"), static_cast<GLint>(std::min(lights.size(), std::size_t(kMaxLights))));
    glUniform1i(at("u_tone_map"), output.tone_map == ToneMap::Reinhard ? 1 : 0);
    glUniform1i(at("u_encoding"), output.encoding == Encoding::Srgb ? 1 : 0);
    glUniform4f(at("u_terms"), terms.diffuse ? 1.0f : 0.0f, terms.specular ? 1.0f : 0.0f, terms.ambient ? 1.0f : 0.0f,
                terms.emissive ? 1.0f : 0.0f);
}

PhongRenderer::PhongRenderer() : empty_vertex_array_(make_vertex_array()) {
    program_for(shader_features(Scene{}, ShaderMode::Specialised));
    // The tone-mapping pass maps any picture: its output mapping comes from uniforms.
    const std::string prefix = "#version 330 core\n#define GENERIC_SHADER\n" + shader_library();
    const Shader vertex = compile_shader(GL_VERTEX_SHADER, prefix + std::string(phonglab_shaders::tonemap_vert), "tonemap.vert");
    const Shader fragment = compile_shader(GL_FRAGMENT_SHADER, prefix + std::string(phonglab_shaders::tonemap_frag), "tonemap.frag");
    tonemap_ = link_program(vertex, fragment, "tonemap");
    check_errors("PhongRenderer: building the tone-mapping program");
}

GLuint PhongRenderer::float_target(int width, int height) {
    if (!float_buffer_ || float_buffer_->width != width || float_buffer_->height != height) {
        FloatBuffer f{width, height, make_framebuffer(), make_texture(), make_renderbuffer()};
        glBindTexture(GL_TEXTURE_2D, f.colour.id());
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA16F, width, height, 0, GL_RGBA, GL_FLOAT, nullptr);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        glBindTexture(GL_TEXTURE_2D, 0);
        glBindRenderbuffer(GL_RENDERBUFFER, f.depth.id());
        glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width, height);
        glBindRenderbuffer(GL_RENDERBUFFER, 0);
        glBindFramebuffer(GL_FRAMEBUFFER, f.framebuffer.id());
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, f.colour.id(), 0);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, f.depth.id());
        const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        check_errors("PhongRenderer: RGBA16F buffer");
        if (status != GL_FRAMEBUFFER_COMPLETE) throw GlError("PhongRenderer: RGBA16F framebuffer incomplete");
        float_buffer_.emplace(std::move(f));
    }
    return float_buffer_->framebuffer.id();
}

const Program& PhongRenderer::program_for(const ShaderFeatures& features, const std::string& folded) {
    const std::string defines = shader_defines(features) + folded;
    // Least recently used last out: the one found moves to the back of the order.
    if (auto it = programs_.find(defines); it != programs_.end()) {
        program_order_.erase(std::find(program_order_.begin(), program_order_.end(), defines));
        program_order_.push_back(defines);
        return it->second;
    }
    // A variant that failed once fails again the same way: its error, without a recompile.
    if (auto it = failed_programs_.find(defines); it != failed_programs_.end()) throw ShaderError(it->second);
    const std::string name = "phong[" + describe(features) + (folded.empty() ? "" : ", folded") + "]";
    std::string vertex_source = assemble(defines, phonglab_shaders::phong_vert);
    std::string fragment_source = assemble(defines, phonglab_shaders::phong_frag);
    if (source_hook_) {
        source_hook_(vertex_source, name + ".vert");
        source_hook_(fragment_source, name + ".frag");
    }
    Program program;
    try {
        const Shader vertex = compile_shader(GL_VERTEX_SHADER, vertex_source, name + ".vert");
        const Shader fragment = compile_shader(GL_FRAGMENT_SHADER, fragment_source, name + ".frag");
        program = link_program(vertex, fragment, name);
    } catch (const ShaderError& e) {
        // Only what the compiler or linker said is remembered: a GL error left over from some
        // other call (below) must not mark a good variant as failed for good.
        if (failed_programs_.size() >= kMaxPrograms) failed_programs_.erase(failed_programs_.begin());
        failed_programs_.emplace(defines, e.what());
        throw;
    }
    check_errors("PhongRenderer: building the program");
    ++programs_compiled_;
    while (programs_.size() >= kMaxPrograms) forget_program(program_order_.front());
    program_order_.push_back(defines);
    return programs_.emplace(defines, std::move(program)).first->second;
}

GLint PhongRenderer::uniform(const char* name) const {
    return glGetUniformLocation(current_program_, name);
}

const PhongRenderer::GpuMesh& PhongRenderer::mesh_for(Shape shape, int level, const CustomMesh* custom) {
    level = std::clamp(level, kMinTessellation, kMaxTessellation);
    const std::string key = custom ? custom->key : std::string();
    for (const GpuMesh& cached : meshes_) {
        if (custom ? cached.custom_key == key : (cached.custom_key.empty() && cached.shape == shape && cached.level == level)) {
            return cached;
        }
    }

    Mesh built;
    if (!custom) built = make_mesh(shape, level);
    const Mesh& mesh = custom ? custom->mesh : built;
    GpuMesh gpu{shape, level, key, make_vertex_array(), make_buffer(), make_buffer(),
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
    if (meshes_.size() >= kMaxCachedMeshes) meshes_.erase(meshes_.begin());
    meshes_.push_back(std::move(gpu));
    return meshes_.back();
}

GLuint PhongRenderer::multisample_target(int width, int height, int samples, GLenum format) {
    GLint max_samples = 1;
    glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
    samples = std::min(samples, int(max_samples));
    if (!multisample_ || multisample_->width != width || multisample_->height != height ||
        multisample_->samples != samples || multisample_->format != format) {
        Multisample m{width, height, samples, format, make_framebuffer(), make_renderbuffer(), make_renderbuffer()};
        glBindRenderbuffer(GL_RENDERBUFFER, m.colour.id());
        glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, format, width, height);
        glBindRenderbuffer(GL_RENDERBUFFER, m.depth.id());
        glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH_COMPONENT24, width, height);
        glBindRenderbuffer(GL_RENDERBUFFER, 0);
        glBindFramebuffer(GL_FRAMEBUFFER, m.framebuffer.id());
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, m.colour.id());
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, m.depth.id());
        const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        check_errors("PhongRenderer: multisample buffers");
        if (status != GL_FRAMEBUFFER_COMPLETE) throw GlError("PhongRenderer: multisample framebuffer incomplete");
        multisample_.emplace(std::move(m));
    }
    return multisample_->framebuffer.id();
}

void PhongRenderer::render(const Scene& scene, const OffscreenTarget& target, const CustomMesh* custom) {
    draw(scene, target, custom, false);
}

void PhongRenderer::render_baseline(const Scene& scene, const OffscreenTarget& target, const CustomMesh* custom) {
    draw(scene, target, custom, true);
}

ShaderFeatures PhongRenderer::generic_counterpart(const ShaderFeatures& features, const Scene& scene) const {
    ShaderFeatures generic = shader_features(scene, ShaderMode::Generic);
    generic.exact_sphere = features.exact_sphere;
    generic.frequency = features.frequency;
    generic.baseline = features.baseline;
    generic.naive_power = features.naive_power;
    generic.texture = features.texture;
    generic.texture_ambient = features.texture_ambient;
    return generic;
}

void PhongRenderer::draw(const Scene& scene, const OffscreenTarget& target, const CustomMesh* custom, bool baseline) {
    ShaderFeatures features = shader_features(scene, mode_);
    if (custom) features.exact_sphere = false;
    features.baseline = baseline;
    features.naive_power = power_form_ == PowerForm::Naive;
    if (!has_diffuse_texture()) features.texture = features.texture_ambient = false;
    fallback_ = false;
    slower_fallback_ = false;
    const bool specialised = mode_ == ShaderMode::Specialised && !fold_constants_;
    const std::string defines = shader_defines(features);
    if (speed_check_ && specialised &&
        std::find(slower_than_generic_.begin(), slower_than_generic_.end(), defines) != slower_than_generic_.end()) {
        // Its own program measured slower than the generic one here (the speed check).
        features = generic_counterpart(features, scene);
        fallback_ = slower_fallback_ = true;
    } else if (defer_ && specialised && !programs_.contains(defines)) {
        // Deferred: a feature set without a program yet is drawn by the generic program (built
        // when deferring was switched on), and its own program is built later, by
        // build_pending(). A feature set whose program failed to build stays on the generic
        // program (its error was thrown once, by build_pending()).
        if (!failed_programs_.contains(defines)) pending_ = features;
        features = generic_counterpart(features, scene);
        fallback_ = true;
    }
    // The program first: a variant that does not build throws here, before the target (and the
    // picture it holds) is touched.
    current_program_ =
        program_for(features, fold_constants_ ? folded_scene_defines(scene.material, scene.lights, features.mode)
                                              : std::string())
            .id();
    paint(features, scene, target, custom);
    if (speed_check_ && specialised && !fallback_ && !baseline &&
        std::int64_t(target.width()) * target.height() >= kSpeedCheckMinPixels &&
        std::find(speed_checked_.begin(), speed_checked_.end(), defines) == speed_checked_.end()) {
        // Deferring, the check waits for an idle moment too (check_pending()).
        if (defer_) {
            check_wanted_ = true;
        } else {
            check_speed(features, scene, target, custom);
        }
    }
}

void PhongRenderer::check_pending(const Scene& scene, const OffscreenTarget& target, const CustomMesh* custom) {
    if (!check_wanted_) return;
    check_wanted_ = false;
    const Restore restore{defer_, speed_check_};
    defer_ = false;
    draw(scene, target, custom, false);
}

void PhongRenderer::forget_program(std::string defines) {
    programs_.erase(defines);
    program_order_.erase(std::remove(program_order_.begin(), program_order_.end(), defines), program_order_.end());
    speed_checked_.erase(std::remove(speed_checked_.begin(), speed_checked_.end(), defines), speed_checked_.end());
}

void PhongRenderer::remember(std::vector<std::string>& keys, const std::string& defines) {
    if (keys.size() >= kMaxPrograms) keys.erase(keys.begin());
    keys.push_back(defines);
}

void PhongRenderer::set_speed_check(bool on, DrawTimer timer) {
    speed_check_ = on;
    draw_timer_ = std::move(timer);
}

void PhongRenderer::check_speed(ShaderFeatures& features, const Scene& scene, const OffscreenTarget& target,
                                const CustomMesh* custom) {
    const std::string defines = shader_defines(features);
    const ShaderFeatures generic = generic_counterpart(features, scene);
    GLuint generic_program = 0;
    try {
        generic_program = program_for(generic).id();
    } catch (const ShaderError&) {
        // Nothing to measure against: the specialised program stays.
        remember(speed_checked_, defines);
        return;
    }
    const auto draw_with = [&](GLuint program, const ShaderFeatures& f) {
        return [&, program] {
            current_program_ = program;
            paint(f, scene, target, custom);
        };
    };
    const auto timed = [&](const std::function<void()>& draw, bool is_specialised) {
        if (draw_timer_) return draw_timer_(draw, is_specialised);
        glFinish();
        const auto start = std::chrono::steady_clock::now();
        draw();
        glFinish();
        return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    };
    SpeedCheck check;
    check.features = describe(features);
    check.generic_ms = std::numeric_limits<double>::infinity();
    // Each build, taken out of the cache while it is measured: all are held until the check
    // ends, so that a new build's code cannot land where an earlier one's is.
    std::vector<Program> builds;
    builds.push_back(std::move(programs_.at(defines)));
    forget_program(defines);
    // Warm-up draws first (llvmpipe compiles a program's code at its first draw; the draw that
    // called this was the first build's), then the two programs in turn, so that whatever else
    // the machine does falls on both alike.
    draw_with(generic_program, generic)();
    std::size_t best = 0;
    const auto keep_best = [&] {
        program_order_.push_back(defines);
        programs_.emplace(defines, std::move(builds[best]));
    };
    try {
        for (int build = 0;; ++build) {
            const GLuint program = builds.back().id();
            if (build > 0) draw_with(program, features)();
            double ms = std::numeric_limits<double>::infinity();
            for (int i = 0; i < kSpeedCheckDraws; ++i) {
                ms = std::min(ms, timed(draw_with(program, features), true));
                check.generic_ms = std::min(check.generic_ms, timed(draw_with(generic_program, generic), false));
            }
            check.specialised_ms.push_back(ms);
            if (ms < check.specialised_ms[best]) best = check.specialised_ms.size() - 1;
            const double fastest = check.specialised_ms[best];
            // Done: a build clearly faster; or, after one more build, one faster at all; or out of builds.
            if (fastest * kSpeedCheckWanted <= check.generic_ms || (build > 0 && fastest < check.generic_ms) ||
                build == kMaxSpeedRebuilds) {
                break;
            }
            // Built again, its code lands somewhere else (and the program is the same).
            program_for(features);
            builds.push_back(std::move(programs_.at(defines)));
            forget_program(defines);
        }
    } catch (const ShaderError&) {
        // A build again that does not build (a source hook set since, say): the builds measured
        // decide, and the feature set is not marked failed, since one of them works.
        failed_programs_.erase(defines);
    } catch (...) {
        keep_best();  // a draw that threw: the program stays, unchecked
        throw;
    }
    check.kept_specialised = !check.specialised_ms.empty() && check.specialised_ms[best] < check.generic_ms;
    if (check.kept_specialised) {
        check.kept_build = best;
        current_program_ = builds[best].id();
        keep_best();
        remember(speed_checked_, defines);
    } else {
        remember(slower_than_generic_, defines);
        features = generic;
        current_program_ = generic_program;
        fallback_ = slower_fallback_ = true;
    }
    if (speed_checks_.size() >= kMaxPrograms) speed_checks_.erase(speed_checks_.begin());
    speed_checks_.push_back(std::move(check));
    paint(features, scene, target, custom);  // the target ends with the chosen program's picture
}

void PhongRenderer::paint(const ShaderFeatures& features, const Scene& scene, const OffscreenTarget& target,
                          const CustomMesh* custom) {
    const GpuMesh& mesh = features.exact_sphere
                              ? mesh_for(Shape::Cube, 0, nullptr)
                              : mesh_for(scene.shape, effective_tessellation(scene, target.width(), target.height()), custom);
    triangles_ = std::size_t(mesh.index_count) / 3;

    const double aspect = double(target.width()) / double(target.height());
    const glm::dmat4 model = model_matrix(scene.transform);
    // Refused before anything is inverted or uploaded (a degenerate matrix has no normal matrix).
    const Status drawable = check_model_matrix(model);
    if (!drawable.ok()) throw std::invalid_argument("PhongRenderer: " + drawable.error().message);
    const glm::mat4 model_f(model);
    const glm::mat4 view_projection(projection_matrix(scene.camera, aspect) *
                                    view_matrix(scene.camera));
    const glm::mat3 normals(normal_matrix(model));
    const glm::vec3 eye(eye_position(scene.camera));

    // Every piece of state this draw relies on, set here (the UI may have changed any of it).
    const bool multisampled = scene.quality.msaa > 1;
    const bool linear = features.linear_output;
    // Where this draw goes: the target, or the RGBA16F buffer, or multisampled buffers of
    // either format, resolved afterwards.
    const GLuint resolve_into = linear ? float_target(target.width(), target.height()) : target.framebuffer();
    if (multisampled) {
        glBindFramebuffer(GL_FRAMEBUFFER, multisample_target(target.width(), target.height(), scene.quality.msaa,
                                                             linear ? GL_RGBA16F : GL_RGBA8));
    } else {
        glBindFramebuffer(GL_FRAMEBUFFER, resolve_into);
    }
    glViewport(0, 0, target.width(), target.height());
    glDisable(GL_BLEND);
    glDisable(GL_CULL_FACE);
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_STENCIL_TEST);
    if (multisampled) glEnable(GL_MULTISAMPLE); else glDisable(GL_MULTISAMPLE);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);

    // The background goes through the same output mapping: now, or in the tone-mapping pass.
    const glm::dvec3 background =
        linear ? glm::dvec3(scene.background) : map_output(glm::dvec3(scene.background), scene.output);
    glClearColor(static_cast<float>(background.x), static_cast<float>(background.y),
                 static_cast<float>(background.z), 1.0f);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    if (features.exact_sphere) {
        // The box's far faces: they cover the sphere from outside and from inside alike.
        glEnable(GL_CULL_FACE);
        glCullFace(GL_FRONT);
        const glm::mat4 inverse_model(glm::inverse(model));
        glUseProgram(current_program_);
        glUniformMatrix4fv(uniform("u_inverse_model"), 1, GL_FALSE, glm::value_ptr(inverse_model));
    }
    glUseProgram(current_program_);
    glUniformMatrix4fv(uniform("u_model"), 1, GL_FALSE, glm::value_ptr(model_f));
    glUniformMatrix4fv(uniform("u_view_projection"), 1, GL_FALSE, glm::value_ptr(view_projection));
    glUniformMatrix3fv(uniform("u_normal_matrix"), 1, GL_FALSE, glm::value_ptr(normals));
    glUniform3fv(uniform("u_eye"), 1, glm::value_ptr(eye));
    set_shading_uniforms(current_program_, scene.material, scene.lights, scene.output, scene.terms);
    if (features.texture) {
        glActiveTexture(GL_TEXTURE0);
        glBindTexture(GL_TEXTURE_2D, diffuse_texture_.id());
        glUniform1i(uniform("u_diffuse_texture"), 0);
    }

    glBindVertexArray(mesh.vertex_array.id());
    glDrawElements(GL_TRIANGLES, mesh.index_count, GL_UNSIGNED_INT, nullptr);
    glBindVertexArray(0);
    glUseProgram(0);
    glDisable(GL_CULL_FACE);
    if (multisampled) {
        // Resolve: the samples of each pixel averaged into the picture (RGBA8 or RGBA16F).
        glBindFramebuffer(GL_READ_FRAMEBUFFER, multisample_->framebuffer.id());
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolve_into);
        glBlitFramebuffer(0, 0, target.width(), target.height(), 0, 0, target.width(), target.height(),
                          GL_COLOR_BUFFER_BIT, GL_NEAREST);
    }
    if (linear) {
        // The output mapping, from the linear RGBA16F picture into the RGBA8 target.
        target.bind();
        glDisable(GL_DEPTH_TEST);
        glDisable(GL_MULTISAMPLE);
        glUseProgram(tonemap_.id());
        glUniform1i(glGetUniformLocation(tonemap_.id(), "u_tone_map"), scene.output.tone_map == ToneMap::Reinhard ? 1 : 0);
        glUniform1i(glGetUniformLocation(tonemap_.id(), "u_encoding"), scene.output.encoding == Encoding::Srgb ? 1 : 0);
        glUniform1i(glGetUniformLocation(tonemap_.id(), "u_linear"), 0);
        glActiveTexture(GL_TEXTURE0);
        glBindTexture(GL_TEXTURE_2D, float_buffer_->colour.id());
        glBindVertexArray(empty_vertex_array_.id());
        glDrawArrays(GL_TRIANGLES, 0, 3);
        glBindVertexArray(0);
        glBindTexture(GL_TEXTURE_2D, 0);
        glUseProgram(0);
    }
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    check_errors("PhongRenderer::render");
}

Image PhongRenderer::render_image(const Scene& scene, int width, int height, const CustomMesh* custom) {
    // A picture that is kept (a screenshot, a render) is always the scene's own program, and
    // no speed check holds it up (at a screenshot's size, say).
    const Restore restore{defer_, speed_check_};
    defer_ = false;
    speed_check_ = false;
    const OffscreenTarget target(width, height);
    render(scene, target, custom);
    return target.read_pixels();
}

void PhongRenderer::set_diffuse_texture(const Image* image, const std::string& key) {
    if (!image) {
        diffuse_texture_ = Texture();
        diffuse_texture_key_.clear();
        return;
    }
    if (diffuse_texture_.id() != 0 && key == diffuse_texture_key_) return;
    // GL's t = 0 is the bottom row: the rows go up bottom first. sRGB texels are linearised
    // when sampled (before filtering); mipmaps for minification; repeat (the sphere's u runs
    // past 1 at its seam).
    const int w = image->width, h = image->height;
    // Checked before anything is allocated; a refused texture leaves the one held before.
    GLint max_size = 0;
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max_size);
    if (w <= 0 || h <= 0 || w > max_size || h > max_size) {
        throw GlError("the diffuse texture " + key + " is " + std::to_string(w) + "x" + std::to_string(h) +
                      ": this GL takes textures of 1 to " + std::to_string(max_size) + " pixels a side");
    }
    std::vector<std::uint8_t> rows(std::size_t(w) * std::size_t(h) * 4);
    for (int y = 0; y < h; ++y) {
        std::copy_n(image->pixels.begin() + std::ptrdiff_t(std::size_t(h - 1 - y) * std::size_t(w) * 4), std::size_t(w) * 4,
                    rows.begin() + std::ptrdiff_t(std::size_t(y) * std::size_t(w) * 4));
    }
    Texture texture = make_texture();
    glBindTexture(GL_TEXTURE_2D, texture.id());
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_SRGB8_ALPHA8, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, rows.data());
    glGenerateMipmap(GL_TEXTURE_2D);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
    glBindTexture(GL_TEXTURE_2D, 0);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    check_errors("PhongRenderer: uploading the diffuse texture");
    diffuse_texture_ = std::move(texture);
    diffuse_texture_key_ = key;
}

void PhongRenderer::set_defer_specialisation(bool defer) {
    defer_ = defer;
    // The fallback must be ready before the first edit needs it (for the default quality mode).
    if (defer) program_for(shader_features(Scene{}, ShaderMode::Generic));
}

void PhongRenderer::build_pending() {
    if (!pending_) return;
    const ShaderFeatures features = *pending_;
    pending_.reset();  // built or failed, it is not pending any more
    program_for(features);
}

void PhongRenderer::set_source_hook(SourceHook hook) {
    source_hook_ = std::move(hook);
    failed_programs_.clear();  // what failed may have failed because of the hook
    // The programs built so far (the default scene's, from the constructor) were built without
    // it: drop them, so that every program drawn from now on is the hook's.
    programs_.clear();
    program_order_.clear();
    speed_checked_.clear();
}

}  // namespace phonglab::gl

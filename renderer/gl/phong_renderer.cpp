#include "renderer/gl/phong_renderer.hpp"

#include "core/geometry/mesh_teapot.hpp"

#include "core/scene/quality_budget.hpp"
#include "renderer/reference/rect_budget.hpp"

#include "core/scene/camera.hpp"
#include "renderer/gl/debug.hpp"
#include "renderer/gl/heap_retention.hpp"
#include "core/geometry/mesh.hpp"
#include "renderer/reference/phong_reference.hpp"

#include "phonglab_shaders.hpp"

#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace phonglab::gl {

namespace {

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

// An image as a texture: GL's t = 0 is the bottom row, so the rows go up bottom first; sRGB
// texels are linearised when sampled (before filtering); mipmaps for minification; repeat (the
// sphere's u runs past 1 at its seam). Its size is checked before anything is allocated: a
// refused one throws GlError naming `what`.
Texture upload_texture(const Image& image, const std::string& what) {
    const int w = image.width, h = image.height;
    GLint max_size = 0;
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max_size);
    if (w <= 0 || h <= 0 || w > max_size || h > max_size) {
        throw GlError(what + " is " + std::to_string(w) + "x" + std::to_string(h) +
                      ": this GL takes textures of 1 to " + std::to_string(max_size) + " pixels a side");
    }
    std::vector<std::uint8_t> rows(image.pixels);
    flip_rows(rows, w, h);  // GL's first row is the bottom one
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
    check_errors(("PhongRenderer: uploading " + what).c_str());
    return texture;
}

// Puts deferral and the speed check back as they were when it goes out of scope.
struct Restore {
    ProgramCache& programs;
    SpeedChecker& speed_check;
    bool defer = programs.deferring();
    bool check = speed_check.on();
    ~Restore() {
        programs.set_deferring(defer);
        speed_check.set_on(check);
    }
};

}  // namespace

std::string shader_library() {
    // phong_model.glsl is C++ too (renderer/reference/phong_reference.hpp): these make it GLSL.
    return "#define real float\n#define PL_FN\n#define PL_CONST const\n#define PL_REAL(x) "
           "float(x)\n#define PL_LOG_SERIES_TERMS 6\n#define PL_IN_ARRAY(type, name, size) type name[size]\n"
           "#define PL_INOUT_ARRAY(type, name, size) inout type name[size]\n" +
           std::string(phonglab_shaders::phong_model_glsl) + "\n" +
           std::string(phonglab_shaders::phong_common_glsl) + "\n";
}

namespace {

// A light as the shader's struct Light holds it: direction unit, its colours times the
// material's, a point or spot light's also times 1 / k_c (attenuation_folded, phong_model.glsl:
// the falloff is the rest), the cone as its outer cosine and spot_cone_scale (in double,
// rounded once).
struct GpuLight {
    glm::vec3 position, direction, sa_ma, sd_md, ss_ms;
    glm::vec2 falloff;
    float cos_outer, cone_scale;
    glm::vec3 edge_u, edge_v;
    int type;
};

glm::vec3 product(const glm::vec3& a, const glm::vec3& b, double scale) {
    return glm::vec3(glm::dvec3(a) * glm::dvec3(b) * scale);
}

GpuLight gpu_light(const Light& l, const Material& m) {
    using M = Model<double>;
    const bool attenuated = l.type == LightType::Point || l.type == LightType::Spot;
    const glm::dvec3 k = M::attenuation_folded(glm::dvec3(l.attenuation));
    const double scale = attenuated ? k.x : 1.0;
    const double cos_outer = cone_cosine(l.outer_deg);
    return {l.position,
            glm::vec3(safe_normalize(glm::dvec3(l.direction))),
            product(l.ambient, m.ambient, scale),
            product(l.diffuse, m.diffuse, scale),
            product(l.specular, m.specular, scale),
            glm::vec2(k.y, k.z),
            static_cast<float>(cos_outer),
            static_cast<float>(M::spot_cone_scale(cone_cosine(l.inner_deg), cos_outer)),
            l.edge_u,
            l.edge_v,
            static_cast<int>(l.type)};
}

}  // namespace

std::string folded_scene_defines(const Material& m, const std::vector<Light>& lights,
                                 ShaderMode mode) {
    std::string out = "#define FOLDED_MATERIAL Material(" + glsl_vec3(m.ambient) + ", " +
                      glsl_vec3(m.diffuse) + ", " + glsl_vec3(m.specular) + ", " +
                      glsl_vec3(m.emissive) + ", " + glsl_float(m.shininess) + ")\n";
    // The generic shader's array has kMaxLights entries; the ones beyond the count are unused.
    const std::size_t size = mode == ShaderMode::Generic ? std::size_t(kMaxLights) : lights.size();
    if (size == 0) return out;
    out += "#define FOLDED_LIGHTS Light[" + std::to_string(size) + "](";
    for (std::size_t i = 0; i < size; ++i) {
        const GpuLight g = gpu_light(i < lights.size() ? lights[i] : Light{}, m);
        out += std::string(i ? ", " : "") + "Light(" + glsl_vec3(g.position) + ", " +
               glsl_vec3(g.direction) + ", " + glsl_vec3(g.sa_ma) + ", " + glsl_vec3(g.sd_md) +
               ", " + glsl_vec3(g.ss_ms) + ", vec2(" + glsl_float(g.falloff.x) + ", " + glsl_float(g.falloff.y) +
               "), " + glsl_float(g.cos_outer) + ", " + glsl_float(g.cone_scale) + ", " + glsl_vec3(g.edge_u) + ", " +
               glsl_vec3(g.edge_v) + ", " + glsl_int(g.type) + ")";
    }
    return out + ")\n";
}

void set_material_uniforms(GLuint program, const Material& m, const std::vector<Light>& lights) {
    for (std::size_t i = 0; i < lights.size() && i < std::size_t(kMaxLights); ++i) {
        const GpuLight g = gpu_light(lights[i], m);
        const std::string base = "u_lights[" + std::to_string(i) + "].";
        glUniform3fv(glGetUniformLocation(program, (base + "sa_ma").c_str()), 1, glm::value_ptr(g.sa_ma));
        glUniform3fv(glGetUniformLocation(program, (base + "sd_md").c_str()), 1, glm::value_ptr(g.sd_md));
        glUniform3fv(glGetUniformLocation(program, (base + "ss_ms").c_str()), 1, glm::value_ptr(g.ss_ms));
    }
    glUniform3fv(glGetUniformLocation(program, "u_material.ambient"), 1, glm::value_ptr(m.ambient));
    glUniform3fv(glGetUniformLocation(program, "u_material.diffuse"), 1, glm::value_ptr(m.diffuse));
    glUniform3fv(glGetUniformLocation(program, "u_material.specular"), 1, glm::value_ptr(m.specular));
    glUniform3fv(glGetUniformLocation(program, "u_material.emissive"), 1, glm::value_ptr(m.emissive));
    glUniform1f(glGetUniformLocation(program, "u_material.shininess"), m.shininess);
}

void set_shading_uniforms(GLuint program, const Material& m, const std::vector<Light>& lights,
                          const OutputSettings& output, const TermSwitches& terms) {
    const auto at = [program](const std::string& name) {
        return glGetUniformLocation(program, name.c_str());
    };
    set_material_uniforms(program, m, lights);
    for (std::size_t i = 0; i < lights.size() && i < std::size_t(kMaxLights); ++i) {
        const GpuLight g = gpu_light(lights[i], m);
        const std::string base = "u_lights[" + std::to_string(i) + "].";
        glUniform3fv(at(base + "position"), 1, glm::value_ptr(g.position));
        glUniform3fv(at(base + "direction"), 1, glm::value_ptr(g.direction));
        glUniform2fv(at(base + "falloff"), 1, glm::value_ptr(g.falloff));
        glUniform1f(at(base + "cos_outer"), g.cos_outer);
        glUniform1f(at(base + "cone_scale"), g.cone_scale);
        glUniform3fv(at(base + "edge_u"), 1, glm::value_ptr(g.edge_u));
        glUniform3fv(at(base + "edge_v"), 1, glm::value_ptr(g.edge_v));
        glUniform1i(at(base + "type"), g.type);
    }
    glUniform1i(at("u_light_count"),
                static_cast<GLint>(std::min(lights.size(), std::size_t(kMaxLights))));
    glUniform1i(at("u_tone_map"), output.tone_map == ToneMap::Reinhard ? 1 : 0);
    glUniform1i(at("u_encoding"), output.encoding == Encoding::Srgb ? 1 : 0);
    glUniform4f(at("u_terms"), terms.diffuse ? 1.0f : 0.0f, terms.specular ? 1.0f : 0.0f,
                terms.ambient ? 1.0f : 0.0f, terms.emissive ? 1.0f : 0.0f);
}

namespace {

// How many components of the lights' values may travel as flat varyings on this context's
// driver (ShaderFeatures::flat_components): on llvmpipe and softpipe, where each uniform
// component a fragment shader reads is a gather in every invocation, what the vertex outputs
// and fragment inputs hold less the shader's own smooth varyings: world position, normal and uv
// pack into two vec4 slots (8 components; a flat varying cannot share a slot with them), and the
// exact sphere's object position takes a third (draw_features). 0 elsewhere: a GPU reads
// uniforms from its constant cache, so uniforms stay. Measured with
// bench/probes/jit_placement_probe (the bench's eight lights, 1024x1024, six instances each, the
// lights' values then 132 components, before the attenuation and cone were folded: now 125): 96
// components 28.1-28.2 ms, 104 27.6, 112 27.1, 120 26.1: 0.085 ms a component on average,
// 0.125 for the last eight. The other carriers measured for what does not fit: a small float
// texture (RGBA32F, texelFetch at constant coordinates) 106 ms against 28.4 with uniforms, since
// each fetch runs llvmpipe's sampler code per lane; a uniform block no different from plain
// uniforms. So: flat varyings first, uniforms for the rest.
constexpr int kSmoothVaryingComponents = 8;
// The exact sphere's object position; the exact teapot's object position and patch, with its
// patch's 16 control points (a vec4 slot each).
constexpr int kExactSphereVaryingComponents = 4;
constexpr int kExactTeapotVaryingComponents = 4 + 16 * 4;
// What a program that does not link with the whole room falls back to, before uniforms (the
// margin of 32 this renderer used before, on llvmpipe's 128).
constexpr int kFallbackFlatBudget = 96;

std::string gl_renderer_name() {
    const auto* name = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    return name ? name : "";
}

int flat_light_budget() {
    if (!is_software_rasteriser(gl_renderer_name())) return 0;
    GLint outputs = 0, inputs = 0;
    glGetIntegerv(GL_MAX_VERTEX_OUTPUT_COMPONENTS, &outputs);
    glGetIntegerv(GL_MAX_FRAGMENT_INPUT_COMPONENTS, &inputs);
    return std::max(0, std::min(outputs, inputs) - kSmoothVaryingComponents);
}

}  // namespace

PhongRenderer::PhongRenderer(Prebuild prebuild)
    : programs_([this](const std::string& defines) { speed_check_.forget(defines); }),
      flat_budget_(flat_light_budget()) {
    retain_freed_heap_for(gl_renderer_name());
    if (prebuild == Prebuild::DefaultProgram) {
        // The editor's first picture, the default scene at the default 512x512.
        ShaderFeatures features = draw_features(Scene{}, nullptr, Baseline::None, 512, 512);
        build_program(features);
    }
}

const Program& PhongRenderer::program_for(const ShaderFeatures& features,
                                          const std::string& folded) {
    return programs_.get(features, folded);
}

const Program& PhongRenderer::build_program(ShaderFeatures& features, const std::string& folded) {
    for (;;) {
        try {
            return programs_.get(features, folded);
        } catch (const ShaderError&) {
            // A driver that takes fewer flat varyings than it says: 96 components (room less 32
            // on a driver of 128), then uniforms, for every program here from now on (the failure
            // is remembered, so it is not tried again). A deferred build that fails leaves its
            // feature set to the generic program, as any failed build does.
            if (features.flat_components == 0) throw;
            flat_budget_ = flat_budget_ > kFallbackFlatBudget ? kFallbackFlatBudget : 0;
            features.flat_components = flat_components_for(features);
        }
    }
}

GLint PhongRenderer::uniform(const char* name) const {
    return glGetUniformLocation(current_program_, name);
}

void PhongRenderer::render(const Scene& scene, const OffscreenTarget& target,
                           const CustomMesh* custom) {
    // An accuracy or silhouette budget: drawn in the quality chosen for it at this size.
    if (has_budget(scene.quality)) {
        draw(drawn_scene_with_rect_lights(scene, target.width(), target.height(), custom), target, custom,
             Baseline::None);
        return;
    }
    draw(scene, target, custom, Baseline::None);
}

ShaderFeatures PhongRenderer::generic_counterpart(const ShaderFeatures& features,
                                                  const Scene& scene) const {
    ShaderFeatures generic = shader_features(scene, ShaderMode::Generic);
    generic.exact_sphere = features.exact_sphere;
    generic.sphere_coverage = features.sphere_coverage;
    generic.exact_teapot = features.exact_teapot;
    generic.teapot_points_flat = features.teapot_points_flat;
    generic.teapot_crossing = features.teapot_crossing;
    generic.exact_torus = features.exact_torus;
    generic.frequency = features.frequency;
    generic.baseline = features.baseline;
    generic.naive_power = features.naive_power;
    generic.texture = features.texture;
    generic.texture_ambient = features.texture_ambient;
    return generic;
}

namespace {

// Pixels of the model's projected disc (within the picture) per front-facing triangle (half of
// `triangles`): what decides whether a triangle's flat varyings pay for their setup.
double pixels_per_front_triangle(const Scene& scene, double triangles, int width, int height) {
    if (width <= 0 || height <= 0) return 0.0;
    const double radius = projected_radius_px(scene, width, height);
    const double covered = std::min(3.141592653589793 * radius * radius, double(width) * double(height));
    return covered / std::max(1.0, triangles / 2.0);
}

// Flat varyings cost the rasteriser's setup per triangle (each one's value, for each triangle)
// where a uniform costs a gather per 8 pixels: they pay where triangles are large. At least this
// many pixels a front-facing triangle. Measured with bench --specialisation, eight lights, the
// sphere at level 4: 15 pixels a triangle (256x256) drew 11% slower with flat varyings, 58
// (512x512) 20% faster, 234 (1024x1024) 31% faster.
constexpr double kFlatMinPixelsPerTriangle = 32.0;

bool flat_varyings_pay(const Scene& scene, const CustomMesh* custom, bool exact_sphere, int width, int height) {
    const double triangles = custom         ? double(custom->mesh.indices.size() / 3)
                             : exact_sphere ? 12.0
                                            : triangles_at(scene.shape, effective_tessellation(scene, width, height));
    return pixels_per_front_triangle(scene, triangles, width, height) >= kFlatMinPixelsPerTriangle;
}

// The exact teapot's control points as flat varyings cost each triangle's setup 64 components
// where the uniform block costs each pixel 16 gathers: flat pays from this many pixels a
// front-facing triangle. Measured with `phonglab bench PRESET --modes fragment/phong/exact/L4,...`
// (llvmpipe; the default light, sh 32; each pair two runs one after the other): at 1024x1024
// flat drew L4 in 7.4 ms against 9.7 (288 pixels a triangle), L5 12.3 against 14.4 (71), L6
// 25.0 against 24.0 (18); at 256x256 L4 3.1 against 2.6 (18). The same order under a point light
// and two spots.
constexpr double kTeapotFlatMinPixelsPerTriangle = 40.0;

// The exact teapot's feature set for its patches' edge quads (TEAPOT_CROSSING).
ShaderFeatures crossing_features(ShaderFeatures features) {
    features.teapot_crossing = true;
    return features;
}

}  // namespace

bool teapot_points_flat_pay(const Scene& scene, int width, int height) {
    const double triangles = triangles_at(Shape::Teapot, effective_tessellation(scene, width, height));
    return pixels_per_front_triangle(scene, triangles, width, height) >= kTeapotFlatMinPixelsPerTriangle;
}

int PhongRenderer::flat_components_for(const ShaderFeatures& features) const {
    if (flat_budget_ == 0) return 0;
    const int taken = features.exact_sphere         ? kExactSphereVaryingComponents
                      : features.teapot_points_flat ? kExactTeapotVaryingComponents
                      : features.exact_teapot || features.exact_torus ? kExactSphereVaryingComponents
                                                    : 0;
    return std::max(0, flat_budget_ - taken);
}

ShaderFeatures PhongRenderer::draw_features(const Scene& scene, const CustomMesh* custom, Baseline baseline,
                                            int width, int height) const {
    ShaderFeatures features = shader_features(scene, mode_);
    if (custom) features.exact_sphere = features.exact_teapot = features.exact_torus = false;
    if (features.exact_teapot) features.teapot_points_flat = teapot_points_flat_pay(scene, width, height);
    if (features.mode == ShaderMode::Specialised && !fold_constants_ &&
        flat_varyings_pay(scene, custom, features.exact_sphere, width, height)) {
        features.flat_components = flat_components_for(features);
    }
    features.baseline = baseline == Baseline::Constant;
    features.textbook = baseline == Baseline::Textbook;
    if (features.textbook) {
        // The tutorial's shader: per fragment, on the triangles, untextured.
        features.frequency = ShadingFrequency::Fragment;
        features.exact_sphere = features.exact_teapot = features.exact_torus = false;
        return features;
    }
    features.naive_power = power_form_ == PowerForm::Naive;
    // A texture is sampled where one is held: the scene material's, or a mesh group material's.
    const bool own = !scene.material.diffuse_texture.empty() && has_diffuse_texture();
    features.texture = own;
    features.texture_ambient = own && scene.material.texture_ambient;
    if (draws_groups(scene, custom)) {
        for (const NamedMaterial& m : scene.mesh_materials) {
            if (mesh_texture(m.material) == 0) continue;
            features.texture = true;
            features.texture_ambient |= m.material.texture_ambient;
        }
    }
    return features;
}

void PhongRenderer::choose_fallback(ShaderFeatures& features, const Scene& scene,
                                    bool specialised) {
    const std::string defines = shader_defines(features);
    if (speed_check_.on() && specialised && speed_check_.left_to_generic(defines)) {
        // Its own program measured slower than the generic one here (the speed check).
        features = generic_counterpart(features, scene);
        fallback_ = slower_fallback_ = true;
    } else if (programs_.deferring() && specialised && !programs_.holds(defines)) {
        // Deferred: a feature set without a program yet is drawn by the generic program (built
        // when deferring was switched on), and its own program is built later, by
        // build_pending(). A feature set whose program failed to build stays on the generic
        // program (its error was thrown once, by build_pending()).
        programs_.defer(features);
        features = generic_counterpart(features, scene);
        fallback_ = true;
    }
}

void PhongRenderer::draw(const Scene& scene, const OffscreenTarget& target,
                         const CustomMesh* custom, Baseline baseline) {
    ShaderFeatures features = draw_features(scene, custom, baseline, target.width(), target.height());
    fallback_ = false;
    slower_fallback_ = false;
    const bool specialised = mode_ == ShaderMode::Specialised && !fold_constants_;
    const std::string defines = shader_defines(features);
    choose_fallback(features, scene, specialised);
    // The program first: a variant that does not build throws here, before the target (and the
    // picture it holds) is touched.
    folded_ = fold_constants_ && !draws_groups(scene, custom)
                  ? folded_scene_defines(scene.material, scene.lights, features.mode)
                  : std::string();
    current_program_ = build_program(features, folded_).id();
    if (features.exact_teapot) crossing_program(features);  // (throws here too)
    paint(features, scene, target, custom);
    if (speed_check_.on() && specialised && !fallback_ && baseline == Baseline::None &&
        speed_check_.wants_check(defines, std::int64_t(target.width()) * target.height())) {
        // Deferring, the check waits for an idle moment too (check_pending()).
        if (programs_.deferring()) {
            speed_check_.want_later();
        } else {
            check_speed(features, scene, target, custom);
        }
    }
}

void PhongRenderer::check_pending(const Scene& scene, const OffscreenTarget& target,
                                  const CustomMesh* custom) {
    if (!speed_check_.take_wanted()) return;
    const Restore restore{programs_, speed_check_};
    programs_.set_deferring(false);
    draw(scene, target, custom, Baseline::None);
}

void PhongRenderer::set_speed_check(bool on) {
    speed_check_.set_on(on);
    speed_check_.set_timer({});
}

void PhongRenderer::check_speed(ShaderFeatures& features, const Scene& scene,
                                const OffscreenTarget& target, const CustomMesh* custom) {
    const ShaderFeatures generic = generic_counterpart(features, scene);
    const auto paint_with = [&](GLuint program, const ShaderFeatures& f) {
        current_program_ = program;
        paint(f, scene, target, custom);
    };
    const auto choice = speed_check_.run(programs_, features, generic, paint_with);
    if (!choice) return;
    if (!choice->kept_specialised) {
        features = generic;
        fallback_ = slower_fallback_ = true;
    }
    current_program_ = choice->program;
    paint(features, scene, target, custom);  // the target ends with the chosen program's picture
}

void PhongRenderer::paint(const ShaderFeatures& features, const Scene& scene,
                          const OffscreenTarget& target, const CustomMesh* custom) {
    const int level = effective_tessellation(scene, target.width(), target.height());
    const GpuMesh& mesh = features.exact_sphere ? meshes_.get(Shape::Cube, 0, nullptr)
                                                : meshes_.get(scene.shape, level, custom);
    triangles_ = std::size_t(mesh.index_count) / 3;

    const glm::dmat4 model = model_matrix(scene.transform);
    // Refused before anything is inverted or uploaded (a degenerate matrix has no normal matrix).
    const Status drawable = check_model_matrix(model);
    if (!drawable.ok()) throw std::invalid_argument("PhongRenderer: " + drawable.error().message);

    // Every piece of state this draw relies on, set here (the UI may have changed any of it).
    // Where this draw goes: the target, or the RGBA16F buffer, or multisampled buffers of
    // either format, resolved afterwards.
    const bool multisampled = scene.quality.msaa > 1;
    const DrawBuffers::Pass pass =
        buffers_.bind(target, scene.quality.msaa, features.linear_output);
    glViewport(0, 0, target.width(), target.height());
    glDisable(GL_BLEND);
    glDisable(GL_CULL_FACE);
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_STENCIL_TEST);
    if (multisampled)
        glEnable(GL_MULTISAMPLE);
    else
        glDisable(GL_MULTISAMPLE);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);

    // The background goes through the same output mapping: now, or in the tone-mapping pass.
    const glm::dvec3 background = features.linear_output
                                      ? glm::dvec3(scene.background)
                                      : map_output(glm::dvec3(scene.background), scene.output);
    glClearColor(static_cast<float>(background.x), static_cast<float>(background.y),
                 static_cast<float>(background.z), 1.0f);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    set_draw_uniforms(features, scene, model, double(target.width()) / double(target.height()));
    if (features.exact_teapot) set_teapot_uniforms(level);
    // The exact sphere's outline, multisampled: its coverage as alpha, turned into samples (and
    // the samples' alpha kept at 1).
    const bool sphere_coverage = features.exact_sphere && features.sphere_coverage && multisampled;
    if (sphere_coverage) {
        glEnable(GL_SAMPLE_ALPHA_TO_COVERAGE);
        glEnable(GL_SAMPLE_ALPHA_TO_ONE);
        glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_FALSE);  // (llvmpipe writes the alpha regardless)
    } else {
        glDisable(GL_SAMPLE_ALPHA_TO_COVERAGE);
        glDisable(GL_SAMPLE_ALPHA_TO_ONE);
    }
    glBindVertexArray(mesh.vertex_array.id());
    if (draws_groups(scene, custom) && !features.exact_sphere) {
        draw_groups(features, scene, custom->mesh);
    } else if (features.exact_teapot) {
        draw_exact_teapot(features, scene, model, double(target.width()) / double(target.height()), level, mesh);
    } else {
        glDrawElements(GL_TRIANGLES, mesh.index_count, GL_UNSIGNED_INT, nullptr);
    }
    glBindVertexArray(0);
    glUseProgram(0);
    glDisable(GL_CULL_FACE);
    glDisable(GL_SAMPLE_ALPHA_TO_COVERAGE);
    glDisable(GL_SAMPLE_ALPHA_TO_ONE);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    buffers_.finish(pass, target, scene.output);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    check_errors("PhongRenderer::render");
}

void PhongRenderer::set_draw_uniforms(const ShaderFeatures& features, const Scene& scene,
                                      const glm::dmat4& model, double aspect) {
    if (features.exact_sphere) {
        // The box's far faces: they cover the sphere from outside and from inside alike.
        glEnable(GL_CULL_FACE);
        glCullFace(GL_FRONT);
    }
    if (features.exact_sphere || features.exact_teapot || features.exact_torus) {
        const glm::mat4 inverse_model(glm::inverse(model));
        glUseProgram(current_program_);
        glUniformMatrix4fv(uniform("u_inverse_model"), 1, GL_FALSE, glm::value_ptr(inverse_model));
    }
    const glm::mat4 model_f(model);
    const glm::mat4 view_projection(projection_matrix(scene.camera, aspect) *
                                    view_matrix(scene.camera));
    const glm::mat3 normals(normal_matrix(model));
    const glm::vec3 eye(eye_position(scene.camera));
    glUseProgram(current_program_);
    glUniformMatrix4fv(uniform("u_model"), 1, GL_FALSE, glm::value_ptr(model_f));
    glUniformMatrix4fv(uniform("u_view_projection"), 1, GL_FALSE, glm::value_ptr(view_projection));
    glUniformMatrix3fv(uniform("u_normal_matrix"), 1, GL_FALSE, glm::value_ptr(normals));
    glUniform3fv(uniform("u_eye"), 1, glm::value_ptr(eye));
    set_shading_uniforms(current_program_, scene.material, scene.lights, scene.output, scene.terms);
    if (features.textbook) {
        // The first light's direction and colours, taken as a directional light's.
        const Light light = scene.lights.empty() ? Light{} : scene.lights.front();
        const glm::vec3 textbook[4] = {light.direction, light.ambient, light.diffuse, light.specular};
        glUniform3fv(uniform("u_textbook"), 4, glm::value_ptr(textbook[0]));
    }
    if (features.texture) {
        glActiveTexture(GL_TEXTURE0);
        glBindTexture(GL_TEXTURE_2D, diffuse_texture_.id());
        glUniform1i(uniform("u_diffuse_texture"), 0);
        if (features.texture_ambient) glUniform1f(uniform("u_texture_ambient"), 1.0f);
    }
}

void PhongRenderer::set_teapot_uniforms(int level) {
    if (teapot_points_.id() == 0) {
        // Every patch's 16 control points, 16 vec4 a patch, then the patches across each one's
        // four edges, an ivec4 a patch (phong.vert and phong.frag, EXACT_TEAPOT), in a uniform
        // block (std140: both arrays of 16-byte elements, one after the other).
        std::vector<float> points;
        points.reserve(std::size_t(kTeapotPatchCount) * 16 * 4);
        for (int patch = 0; patch < kTeapotPatchCount; ++patch) {
            for (const glm::dvec3& point : teapot_control_points(patch)) {
                points.insert(points.end(), {float(point.x), float(point.y), float(point.z), 1.0f});
            }
        }
        const auto neighbours = teapot_neighbour_codes();
        std::vector<unsigned char> block(points.size() * sizeof(float) + sizeof neighbours);
        std::memcpy(block.data(), points.data(), points.size() * sizeof(float));
        std::memcpy(block.data() + points.size() * sizeof(float), neighbours.data(), sizeof neighbours);
        teapot_points_ = make_buffer();
        glBindBuffer(GL_UNIFORM_BUFFER, teapot_points_.id());
        glBufferData(GL_UNIFORM_BUFFER, GLsizeiptr(block.size()), block.data(), GL_STATIC_DRAW);
        glBindBuffer(GL_UNIFORM_BUFFER, 0);
    }
    glUseProgram(current_program_);
    constexpr GLuint kBinding = 1;
    const GLuint block = glGetUniformBlockIndex(current_program_, "TeapotPoints");
    if (block != GL_INVALID_INDEX) glUniformBlockBinding(current_program_, block, kBinding);
    glBindBufferBase(GL_UNIFORM_BUFFER, kBinding, teapot_points_.id());
    const int row = teapot_segments(teapot_level(level)) + 1;
    glUniform1i(uniform("u_teapot_patch_vertices"), row * row);
}

void PhongRenderer::draw_exact_teapot(const ShaderFeatures& features, const Scene& scene, const glm::dmat4& model,
                                      double aspect, int level, const GpuMesh& mesh) {
    // make_teapot's inner quads first, its edge quads from teapot_border_first_index on: only a
    // ray through those may end past its patch's edge, and only their program pays for crossing
    // (llvmpipe runs both sides of every branch).
    const auto border = GLsizei(std::min<std::size_t>(teapot_border_first_index(teapot_level(level)),
                                                      std::size_t(mesh.index_count)));
    const Program* crossing = crossing_program(features);
    if (!crossing) {
        glDrawElements(GL_TRIANGLES, mesh.index_count, GL_UNSIGNED_INT, nullptr);
        return;
    }
    glDrawElements(GL_TRIANGLES, border, GL_UNSIGNED_INT, nullptr);
    const GLuint inner = current_program_;
    current_program_ = crossing->id();
    set_draw_uniforms(crossing_features(features), scene, model, aspect);
    set_teapot_uniforms(level);
    glDrawElements(GL_TRIANGLES, mesh.index_count - border, GL_UNSIGNED_INT,
                   reinterpret_cast<const void*>(std::size_t(border) * sizeof(GLuint)));
    current_program_ = inner;
}

const Program* PhongRenderer::crossing_program(const ShaderFeatures& features) {
    ShaderFeatures crossing = crossing_features(features);
    if (programs_.deferring() && !programs_.holds(shader_defines(crossing))) {
        if (!programs_.has_pending()) programs_.defer(crossing);
        return nullptr;
    }
    return &build_program(crossing, folded_);
}

bool PhongRenderer::draws_groups(const Scene& scene, const CustomMesh* custom) {
    return custom && !custom->mesh.groups.empty() && !scene.mesh_materials.empty();
}

void PhongRenderer::draw_groups(const ShaderFeatures& features, const Scene& scene, const Mesh& mesh) {
    // The program, its matrices, lights and output are set (set_draw_uniforms); per group only
    // the material changes, and the texture: the scene material's own where a group is drawn
    // with it, a white texel (exactly 1 when sampled) for a group of a material of the mesh's.
    if (features.texture && white_texture_.id() == 0) {
        white_texture_ = make_texture();
        glBindTexture(GL_TEXTURE_2D, white_texture_.id());
        const std::uint8_t white[4] = {255, 255, 255, 255};
        glTexImage2D(GL_TEXTURE_2D, 0, GL_SRGB8_ALPHA8, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, white);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    }
    for (const MeshGroup& group : mesh.groups) {
        const Material& material = material_of_group(scene, group.material);
        set_material_uniforms(current_program_, material, scene.lights);
        if (features.texture) {
            const bool own = &material == &scene.material;
            GLuint texture = own ? (material.diffuse_texture.empty() ? 0 : diffuse_texture_.id()) : mesh_texture(material);
            const bool textured = texture != 0;
            if (!textured) texture = white_texture_.id();
            glActiveTexture(GL_TEXTURE0);
            glBindTexture(GL_TEXTURE_2D, texture);
            if (features.texture_ambient) {
                glUniform1f(uniform("u_texture_ambient"), textured && material.texture_ambient ? 1.0f : 0.0f);
            }
        }
        glDrawElements(GL_TRIANGLES, GLsizei(group.count), GL_UNSIGNED_INT,
                       reinterpret_cast<const void*>(std::uintptr_t(group.first) * sizeof(std::uint32_t)));
    }
}

Image PhongRenderer::render_image(const Scene& scene, int width, int height,
                                  const CustomMesh* custom) {
    // A picture that is kept (a screenshot, a render) is always the scene's own program, and
    // no speed check holds it up (at a screenshot's size, say).
    const Restore restore{programs_, speed_check_};
    programs_.set_deferring(false);
    speed_check_.set_on(false);
    const OffscreenTarget target(width, height);
    render(scene, target, custom);
    return target.read_pixels();
}

Image PhongRenderer::render_image_timed(const Scene& scene, int width, int height, const CustomMesh* custom,
                                        ImageTimings& timings) {
    const Restore restore{programs_, speed_check_};
    programs_.set_deferring(false);
    speed_check_.set_on(false);
    using Clock = std::chrono::steady_clock;
    const auto since = [](Clock::time_point start) {
        return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
    };
    Clock::time_point start = Clock::now();
    // What render() draws for an accuracy budget, chosen once here.
    const Scene drawn =
        has_budget(scene.quality) ? drawn_scene_with_rect_lights(scene, width, height, custom) : scene;
    timings.select_ms = since(start);
    start = Clock::now();
    ShaderFeatures features = draw_features(drawn, custom, Baseline::None, width, height);
    build_program(features);
    glFinish();
    timings.program_ms = since(start);
    start = Clock::now();
    const OffscreenTarget target(width, height);
    draw(drawn, target, custom, Baseline::None);
    glFinish();
    timings.first_draw_ms = since(start);
    start = Clock::now();
    draw(drawn, target, custom, Baseline::None);
    glFinish();
    timings.draw_ms = since(start);
    start = Clock::now();
    Image image = target.read_pixels();
    timings.read_back_ms = since(start);
    return image;
}

void PhongRenderer::set_diffuse_texture(const Image* image, const std::string& key) {
    if (!image) {
        diffuse_texture_ = Texture();
        diffuse_texture_key_.clear();
        return;
    }
    if (diffuse_texture_.id() != 0 && key == diffuse_texture_key_) return;
    diffuse_texture_ = upload_texture(*image, "the diffuse texture " + key);
    diffuse_texture_key_ = key;
}

void PhongRenderer::set_mesh_textures(const std::map<std::string, const Image*>& images) {
    std::map<std::string, Texture> held;
    for (const auto& [key, image] : images) {
        if (!image) continue;
        auto it = mesh_textures_.find(key);
        held.emplace(key, it != mesh_textures_.end() ? std::move(it->second) : upload_texture(*image, "the texture " + key));
    }
    mesh_textures_ = std::move(held);
}

GLuint PhongRenderer::mesh_texture(const Material& material) const {
    if (material.diffuse_texture.empty()) return 0;
    const auto it = mesh_textures_.find(material.diffuse_texture);
    return it == mesh_textures_.end() ? 0 : it->second.id();
}

void PhongRenderer::set_defer_specialisation(bool defer) {
    programs_.set_deferring(defer);
    // The fallback must be ready before the first edit needs it (for the default quality mode).
    if (defer) program_for(shader_features(Scene{}, ShaderMode::Generic));
}

}  // namespace phonglab::gl

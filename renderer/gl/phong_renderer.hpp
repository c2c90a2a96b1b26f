// The GPU Phong renderer: OpenGL 3.3 core, per-fragment lighting in world space.
#pragma once

#include "renderer/gl/draw_buffers.hpp"
#include "renderer/gl/handles.hpp"
#include "renderer/gl/mesh_cache.hpp"
#include "renderer/gl/offscreen_target.hpp"
#include "renderer/gl/program_cache.hpp"
#include "renderer/gl/speed_check.hpp"
#include "core/imaging/image.hpp"
#include "core/geometry/mesh.hpp"
#include "core/scene/scene.hpp"
#include "renderer/reference/phong_reference.hpp"
#include "renderer/shader_features.hpp"

#include <cstddef>
#include <map>
#include <string>
#include <vector>

namespace phonglab::gl {

// The code every phonglab shader starts with, after its #version and #defines: the model
// (shaders/phong_model.glsl, shared with the CPU reference) and shaders/phong_common.glsl.
std::string shader_library();

// #defines that make a material and lights compile-time constants (FOLDED_MATERIAL,
// FOLDED_LIGHTS in phong_common.glsl) instead of uniforms, for a shader of `mode`.
std::string folded_scene_defines(const Material& material, const std::vector<Light>& lights,
                                 ShaderMode mode);

// The material's uniforms (u_material, and each light's colours times the material's) on
// `program`, which must be in use.
void set_material_uniforms(GLuint program, const Material& material, const std::vector<Light>& lights);

// Sets the uniforms of phong_common.glsl on `program`, which must be in use (a folded
// program simply has no u_material or u_light to set).
// Whether the exact teapot's control points reach its fragments as flat varyings (where its
// triangles are large on screen) rather than from a uniform block, for `scene` in a
// width x height picture (phong.frag, TEAPOT_POINTS_FLAT).
bool teapot_points_flat_pay(const Scene& scene, int width, int height);

void set_shading_uniforms(GLuint program, const Material& material,
                          const std::vector<Light>& lights, const OutputSettings& output,
                          const TermSwitches& terms);

class RendererSeams;

// Draws a scene with the Phong model. It composes the program cache (program_cache.hpp: the
// programs by feature set, their failures, deferral), the speed check (speed_check.hpp), the
// draw buffers (draw_buffers.hpp: MSAA and RGBA16F) and the mesh cache (mesh_cache.hpp), and
// holds the diffuse texture. What only benches and tests use is in renderer_seams.hpp.
class PhongRenderer {
public:
    // What the constructor builds: the default scene's program (the editor's first frame, and
    // a check up front that the shaders embedded from renderer/shaders/ compile), or nothing (a
    // one-shot render builds only the program its scene needs, at its first draw).
    enum class Prebuild { DefaultProgram, Nothing };
    // Needs a current GL 3.3 context. Throws ShaderError (with the driver's log) if the default
    // program does not compile. On a software rasteriser the first renderer of a process also
    // keeps the allocator from returning each frame's memory to the kernel (heap_retention.hpp).
    explicit PhongRenderer(Prebuild prebuild = Prebuild::DefaultProgram);

    // Draws the scene into `target`, setting every piece of GL state it relies on first.
    // Throws std::invalid_argument, drawing nothing, for a model matrix check_model_matrix()
    // refuses (camera.hpp).
    // `custom`, when given, is drawn instead of the scene's shape.
    void render(const Scene& scene, const OffscreenTarget& target,
                const CustomMesh* custom = nullptr);
    // Convenience: a fresh target of the given size, rendered and read back top-down.
    Image render_image(const Scene& scene, int width, int height,
                       const CustomMesh* custom = nullptr);
    // Where one picture's time goes (`phonglab render --timings`), in milliseconds, each step
    // ended by glFinish: choosing the quality (an accuracy budget's selector, 0 without one),
    // building the program (compile and link; found in the cache: ~0), the first draw (the
    // target, the mesh's upload and, on llvmpipe, the JIT of the program's code), a second
    // draw of the same (what a draw costs once warm), and the read-back.
    struct ImageTimings {
        double select_ms = 0, program_ms = 0, first_draw_ms = 0, draw_ms = 0, read_back_ms = 0;
    };
    // render_image(), timed: the same picture, drawn twice.
    Image render_image_timed(const Scene& scene, int width, int height, const CustomMesh* custom,
                             ImageTimings& timings);

    // The program of a feature set (shader_features.hpp), built on first use and kept: at most
    // kMaxPrograms of them, the least recently used dropped first. `folded`: the
    // folded_scene_defines() of a scene, or empty for uniforms.
    const Program& program_for(const ShaderFeatures& features, const std::string& folded = {});
    // A feature set whose program does not compile or link throws ShaderError (the driver's log,
    // each line followed by the generated source line it names) and is remembered: asking again
    // throws the same error without compiling again. A draw that throws it has not touched its
    // target. With deferral on (the editor), such a feature set is drawn by the generic program.
    // (Fault injection: RendererSeams::set_source_hook.)
    // Programs compiled so far, and held now.
    int programs_compiled() const { return programs_.compiled(); }
    std::size_t programs_held() const { return programs_.held(); }
    static constexpr std::size_t kMaxPrograms = ProgramCache::kMaxPrograms;

    // Specialised (the default): a program for exactly the scene's features. Generic: the
    // über-shader, the same program for every scene of a quality mode.
    void set_shader_mode(ShaderMode mode) { mode_ = mode; }
    ShaderMode shader_mode() const { return mode_; }

    // The diffuse texture's pixels (row 0 the top), uploaded with mipmaps when `key` (say, the
    // resolved file path) differs from the last one; nullptr: none. A scene whose material names
    // a texture is drawn with it only while one is set here; otherwise with the plain colour.
    // Throws GlError, keeping the texture held before, for an image larger than
    // GL_MAX_TEXTURE_SIZE a side (checked before anything is allocated) or an upload GL refuses.
    void set_diffuse_texture(const Image* image, const std::string& key);
    const std::string& diffuse_texture_key() const { return diffuse_texture_key_; }
    // The textures of a custom mesh's own materials (Scene::mesh_materials), each image by the
    // material's diffuse_texture as the scene names it (a path): uploaded, with mipmaps, when not
    // held yet; those not listed are dropped. A group whose material's texture is not held is
    // drawn in its colour alone. Throws GlError as set_diffuse_texture() does (those uploaded
    // before it are dropped too).
    void set_mesh_textures(const std::map<std::string, const Image*>& images);
    bool has_diffuse_texture() const { return diffuse_texture_.id() != 0; }

    // Deferred specialisation, for the editor: building a program costs a visible stall on
    // llvmpipe (about 30 ms to link and 100 ms of JIT at its first draw), so with this on, a
    // draw whose feature set has no program yet is drawn by the generic program instead (the
    // same picture within 1 level) and the feature set waits in has_pending() until
    // build_pending() (when the editor is idle). render_image() never defers.
    // Switching it on builds the generic program of the default quality mode, the fallback.
    void set_defer_specialisation(bool defer);
    // Also true while a speed check (below) waits for an idle moment.
    bool has_pending() const { return programs_.has_pending() || speed_check_.wanted(); }
    // Throws ShaderError when the pending program does not build; it is not pending after.
    void build_pending() { programs_.build_pending(); }
    // With deferral on, the speed check of a specialised program's first draw also waits:
    // this runs it, drawing the scene (the one drawn last, normally) into `target`.
    void check_pending(const Scene& scene, const OffscreenTarget& target,
                       const CustomMesh* custom = nullptr);
    // Whether the last draw used the generic program in place of a specialised one: one pending,
    // or one the speed check (below) found slower.
    bool last_draw_was_fallback() const { return fallback_; }

    // The speed check, for the editor and `phonglab bench --specialisation`: a specialised
    // program is a speed-up only if it measures as one, and on llvmpipe a program's speed
    // depends on where its JIT code lands (README, "The speed check"), so with this on, the first
    // draw of each specialised program (into a target of at least kSpeedCheckMinPixels) also
    // times it against the generic program on the same scene and target: a warm-up draw each
    // (the JIT), then kSpeedCheckDraws timed draws of each in turn, the best of each compared.
    // A build less than kSpeedCheckWanted times as fast as the generic program is built again
    // (its code lands elsewhere), once if a build is faster at all, else up to kMaxSpeedRebuilds
    // times; the fastest build is kept. A program of kSpeedCheckTwoBuildsFromLights lights or more
    // is built twice whatever the first build measured, the faster kept: its code is large
    // enough that a build lands slow often enough (README) and still beats the generic program
    // by more than kSpeedCheckWanted. If none is faster, the feature set is left to the generic
    // program (the same picture within 1 level) while the check is on (the last kMaxPrograms
    // such feature sets are remembered). render_image() neither checks nor leaves a feature set
    // to the generic program. Off by default: a check costs a few draws, and tests want each
    // draw to be the program asked for. (A fake timer, for tests: RendererSeams::set_speed_check.)
    void set_speed_check(bool on);
    static constexpr int kSpeedCheckMinPixels = SpeedChecker::kMinPixels;
    static constexpr int kSpeedCheckDraws = SpeedChecker::kDraws;
    static constexpr double kSpeedCheckWanted = SpeedChecker::kWanted;
    static constexpr int kMaxSpeedRebuilds = SpeedChecker::kMaxRebuilds;
    static constexpr std::size_t kSpeedCheckTwoBuildsFromLights = SpeedChecker::kTwoBuildsFromLights;
    using SpeedCheck = SpeedCheckResult;
    // The checks made so far, oldest first (at most kMaxPrograms kept).
    const std::vector<SpeedCheck>& speed_checks() const { return speed_check_.results(); }
    // Whether the last draw used the generic program because its own measured slower.
    bool last_draw_was_slower_fallback() const { return slower_fallback_; }

    // Triangles of the last shape drawn (0 before the first draw).
    std::size_t triangle_count() const { return triangles_; }

private:
    friend class RendererSeams;

    // What a draw shades with: the model, or one of the benchmark's two baselines (the
    // constant colour, the textbook shader: RendererSeams).
    enum class Baseline { None, Constant, Textbook };
    void draw(const Scene& scene, const OffscreenTarget& target, const CustomMesh* custom, Baseline baseline);
    // The feature set a draw of `scene` asks for, before any fallback.
    ShaderFeatures draw_features(const Scene& scene, const CustomMesh* custom, Baseline baseline, int width,
                                 int height) const;
    // Switches `features` to the generic program's where the speed check or deferral says so.
    void choose_fallback(ShaderFeatures& features, const Scene& scene, bool specialised);
    // The draw itself, with current_program_ (built for `features`).
    void paint(const ShaderFeatures& features, const Scene& scene, const OffscreenTarget& target,
               const CustomMesh* custom);
    // The uniforms of current_program_, in use, for a draw of `scene` with `model`.
    void set_draw_uniforms(const ShaderFeatures& features, const Scene& scene,
                           const glm::dmat4& model, double aspect);
    // The exact teapot's: its control points' uniform block (made on first use) and the vertices a
    // patch of make_teapot at the scene's tessellation `level`.
    void set_teapot_uniforms(int level);
    // The exact teapot's draw: the inner quads' triangles with current_program_, those along the
    // patches' edges with crossing_program's (its uniforms set as current_program_'s were).
    void draw_exact_teapot(const ShaderFeatures& features, const Scene& scene, const glm::dmat4& model,
                           double aspect, int level, const GpuMesh& mesh);
    // The program of `features` with TEAPOT_CROSSING, built as its own is; none while programs
    // are deferred and it is not built yet: it waits for build_pending(), and the edge quads are
    // drawn meanwhile without crossing.
    const Program* crossing_program(const ShaderFeatures& features);
    // The generic program's feature set that draws what `features` draws.
    ShaderFeatures generic_counterpart(const ShaderFeatures& features, const Scene& scene) const;
    // The speed check of the specialised program in current_program_, just drawn into `target`
    // by a paint() that did not throw; may build it again, or switch `features` and
    // current_program_ to the generic program. Ends with the target drawn by the program chosen.
    void check_speed(ShaderFeatures& features, const Scene& scene, const OffscreenTarget& target,
                     const CustomMesh* custom);
    GLint uniform(const char* name) const;
    // ShaderFeatures::flat_components for a program drawn where flat varyings pay.
    int flat_components_for(const ShaderFeatures& features) const;
    // program_for, with fewer flat varyings (features.flat_components lowered) while a program
    // with them does not build.
    const Program& build_program(ShaderFeatures& features, const std::string& folded = {});
    // Whether a draw of `custom` draws its groups each with its own material (Scene::mesh_materials).
    static bool draws_groups(const Scene& scene, const CustomMesh* custom);
    // The texture held for a mesh group's material (set_mesh_textures()), or 0.
    GLuint mesh_texture(const Material& material) const;
    // The groups' draws, with current_program_ in use and its other uniforms set.
    void draw_groups(const ShaderFeatures& features, const Scene& scene, const Mesh& mesh);

    SpeedChecker speed_check_;
    ProgramCache programs_;  // tells speed_check_ of each program it drops
    // The lights' flat-varying budget of every specialised program here drawn on triangles (an
    // exact sphere's and an exact teapot's less what their own varyings take: flat_components_for).
    int flat_budget_ = 0;
    MeshCache meshes_;
    DrawBuffers buffers_;
    ShaderMode mode_ = ShaderMode::Specialised;
    bool fallback_ = false;
    bool slower_fallback_ = false;
    Texture diffuse_texture_;
    std::map<std::string, Texture> mesh_textures_;  // set_mesh_textures()
    Buffer teapot_points_;  // the teapot's control points (set_teapot_uniforms), made on first use
    Texture white_texture_;  // 1x1, for groups drawn without the diffuse texture (draw_groups)
    std::string diffuse_texture_key_;
    bool fold_constants_ = false;        // RendererSeams::set_fold_constants
    PowerForm power_form_ = PowerForm::Stable;  // RendererSeams::set_power_form
    GLuint current_program_ = 0;
    std::string folded_;  // the folded_scene_defines() of the draw, or empty
    std::size_t triangles_ = 0;
};

}  // namespace phonglab::gl

// The GPU Phong renderer: OpenGL 3.3 core, per-fragment lighting in world space.
#pragma once

#include "renderer/gl/handles.hpp"
#include "renderer/gl/offscreen_target.hpp"
#include "core/imaging/image.hpp"
#include "core/geometry/mesh.hpp"
#include "core/scene/scene.hpp"
#include "renderer/reference/phong_reference.hpp"
#include "renderer/shader_features.hpp"

#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace phonglab::gl {

// The code every phonglab shader starts with, after its #version and #defines: the model
// (shaders/phong_model.glsl, shared with the CPU reference) and shaders/phong_common.glsl.
std::string shader_library();

// #defines that make a material and lights compile-time constants (FOLDED_MATERIAL,
// FOLDED_LIGHTS in phong_common.glsl) instead of uniforms, for a shader of `mode`.
std::string folded_scene_defines(const Material& material, const std::vector<Light>& lights, ShaderMode mode);

// Sets the uniforms of phong_common.glsl on `program`, which must be in use (a folded
// program simply has no u_material or u_light to set).
void set_shading_uniforms(GLuint program, const Material& material, const std::vector<Light>& lights,
                          const OutputSettings& output, const TermSwitches& terms);

class PhongRenderer {
public:
    // Compiles the shaders embedded from renderer/shaders/. Needs a current GL 3.3 context.
    // Throws ShaderError (with the driver's log) if they do not compile.
    PhongRenderer();

    // Draws the scene into `target`, setting every piece of GL state it relies on first.
    // Throws std::invalid_argument, drawing nothing, for a model matrix check_model_matrix()
    // refuses (camera.hpp).
    // `custom`, when given, is drawn instead of the scene's shape.
    void render(const Scene& scene, const OffscreenTarget& target, const CustomMesh* custom = nullptr);
    // Convenience: a fresh target of the given size, rendered and read back top-down.
    Image render_image(const Scene& scene, int width, int height, const CustomMesh* custom = nullptr);

    // The program of a feature set (shader_features.hpp), built on first use and kept: at most
    // kMaxPrograms of them, the least recently used dropped first. `folded`: the
    // folded_scene_defines() of a scene, or empty for uniforms.
    const Program& program_for(const ShaderFeatures& features, const std::string& folded = {});
    // A feature set whose program does not compile or link throws ShaderError (the driver's log,
    // each line followed by the generated source line it names) and is remembered: asking again
    // throws the same error without compiling again. A draw that throws it has not touched its
    // target. With deferral on (the editor), such a feature set is drawn by the generic program.
    //
    // Fault injection, for tests: `hook` edits the source of each stage of every phong program
    // compiled from now on; empty: none. Setting it drops the programs already built (they are
    // built again, with the hook, when next drawn) and forgets earlier failures.
    using SourceHook = std::function<void(std::string& source, const std::string& stage_name)>;
    void set_source_hook(SourceHook hook);
    // Programs compiled so far, and held now.
    int programs_compiled() const { return programs_compiled_; }
    std::size_t programs_held() const { return programs_.size(); }
    static constexpr std::size_t kMaxPrograms = 24;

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
    bool has_diffuse_texture() const { return diffuse_texture_.id() != 0; }

    // Deferred specialisation, for the editor: building a program costs a visible stall on
    // llvmpipe (about 30 ms to link and 100 ms of JIT at its first draw), so with this on, a
    // draw whose feature set has no program yet is drawn by the generic program instead (the
    // same picture within 1 level) and the feature set waits in has_pending() until
    // build_pending() (when the editor is idle). render_image() never defers.
    // Switching it on builds the generic program of the default quality mode, the fallback.
    void set_defer_specialisation(bool defer);
    // Also true while a speed check (below) waits for an idle moment.
    bool has_pending() const { return pending_.has_value() || check_wanted_; }
    // Throws ShaderError when the pending program does not build; it is not pending after.
    void build_pending();
    // With deferral on, the speed check of a specialised program's first draw also waits:
    // this runs it, drawing the scene (the one drawn last, normally) into `target`.
    void check_pending(const Scene& scene, const OffscreenTarget& target, const CustomMesh* custom = nullptr);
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
    // times; the fastest build is kept. If none is faster, the feature set is left to the generic
    // program (the same picture within 1 level) while the check is on (the last kMaxPrograms
    // such feature sets are remembered). render_image() neither checks nor leaves a feature set
    // to the generic program. Off by default: a check costs a few draws, and tests want each
    // draw to be the program asked for.
    // `timer`, for tests: returns the milliseconds it calls its draw in; empty: glFinish around
    // the draw, timed by std::chrono::steady_clock.
    using DrawTimer = std::function<double(const std::function<void()>& draw, bool specialised)>;
    void set_speed_check(bool on, DrawTimer timer = {});
    static constexpr int kSpeedCheckMinPixels = 256 * 256;
    static constexpr int kSpeedCheckDraws = 2;
    static constexpr double kSpeedCheckWanted = 1.15;
    static constexpr int kMaxSpeedRebuilds = 3;
    struct SpeedCheck {
        std::string features;          // describe() of the specialised feature set
        double generic_ms = 0;         // the generic program's best timed draw (of all builds')
        std::vector<double> specialised_ms;  // each build's best timed draw, in order
        bool kept_specialised = true;  // false: the feature set is drawn by the generic program
        std::size_t kept_build = 0;    // which of them, when kept
    };
    // The checks made so far, oldest first (at most kMaxPrograms kept).
    const std::vector<SpeedCheck>& speed_checks() const { return speed_checks_; }
    // Whether the last draw used the generic program because its own measured slower.
    bool last_draw_was_slower_fallback() const { return slower_fallback_; }

    // Folded constants: each draw compiles (or reuses) a program with the scene's material and
    // light as constants the compiler folds, instead of uniforms. For checking that both give
    // the same pixels (tests/renderer/gl/test_stability_gpu.cpp); a new program per edited value.
    void set_fold_constants(bool fold) { fold_constants_ = fold; }
    // PowerForm::Naive draws the specular power as pow(max(r.v, 0), sh) (NAIVE_POWER), for
    // `phonglab bench --stability` to time and measure what the stable form costs and buys.
    void set_power_form(PowerForm form) { power_form_ = form; }
    // Draws the scene with the baseline program: what drawing costs without the model.
    void render_baseline(const Scene& scene, const OffscreenTarget& target, const CustomMesh* custom = nullptr);
    // Triangles of the last shape drawn (0 before the first draw).
    std::size_t triangle_count() const { return triangles_; }

private:
    struct GpuMesh {
        Shape shape;
        int level;
        std::string custom_key;  // empty for the built-in shapes
        VertexArray vertex_array;
        Buffer vertices;
        Buffer indices;
        GLsizei index_count = 0;
    };
    const GpuMesh& mesh_for(Shape shape, int level, const CustomMesh* custom);
    GLint uniform(const char* name) const;
    void draw(const Scene& scene, const OffscreenTarget& target, const CustomMesh* custom, bool baseline);
    // The draw itself, with current_program_ (built for `features`).
    void paint(const ShaderFeatures& features, const Scene& scene, const OffscreenTarget& target,
               const CustomMesh* custom);
    // The generic program's feature set that draws what `features` draws.
    ShaderFeatures generic_counterpart(const ShaderFeatures& features, const Scene& scene) const;
    // The speed check of the specialised program in current_program_, just drawn into `target`
    // by a paint() that did not throw; may build it again, or switch `features` and
    // current_program_ to the generic program. Ends with the target drawn by the program chosen.
    void check_speed(ShaderFeatures& features, const Scene& scene, const OffscreenTarget& target,
                     const CustomMesh* custom);
    void forget_program(std::string defines);
    static void remember(std::vector<std::string>& keys, const std::string& defines);  // at most kMaxPrograms  // a copy: it may name an element of program_order_

    std::map<std::string, Program> programs_;  // by their #define lines
    std::vector<std::string> program_order_;   // their keys, least recently used first
    std::map<std::string, std::string> failed_programs_;  // #define lines -> the error they gave
    SourceHook source_hook_;
    int programs_compiled_ = 0;
    ShaderMode mode_ = ShaderMode::Specialised;
    bool defer_ = false;
    bool fallback_ = false;
    std::optional<ShaderFeatures> pending_;
    Texture diffuse_texture_;
    std::string diffuse_texture_key_;
    bool fold_constants_ = false;
    bool speed_check_ = false;
    DrawTimer draw_timer_;
    bool slower_fallback_ = false;
    bool check_wanted_ = false;  // a deferred draw skipped a speed check (check_pending())
    std::vector<SpeedCheck> speed_checks_;
    std::vector<std::string> speed_checked_;     // #define lines of programs checked and kept
    std::vector<std::string> slower_than_generic_;  // #define lines left to the generic program
    PowerForm power_form_ = PowerForm::Stable;
    // The multisampled buffers drawn into before the resolve into the target (MSAA modes).
    struct Multisample {
        int width = 0, height = 0, samples = 0;
        GLenum format = 0;
        Framebuffer framebuffer;
        Renderbuffer colour, depth;
    };
    std::optional<Multisample> multisample_;
    GLuint multisample_target(int width, int height, int samples, GLenum format);
    // The RGBA16F picture of float_target modes, and the pass that maps it into the target.
    struct FloatBuffer {
        int width = 0, height = 0;
        Framebuffer framebuffer;
        Texture colour;
        Renderbuffer depth;
    };
    std::optional<FloatBuffer> float_buffer_;
    GLuint float_target(int width, int height);
    Program tonemap_;
    VertexArray empty_vertex_array_;
    GLuint current_program_ = 0;
    std::vector<GpuMesh> meshes_;  // the shapes drawn lately, most recent last
    std::size_t triangles_ = 0;
    static constexpr std::size_t kMaxCachedMeshes = 6;
};

}  // namespace phonglab::gl

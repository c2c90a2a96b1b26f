// What a scene needs from the shader, and the #define lines that build exactly that: the
// specialisation of renderer/shaders/phong_*.glsl. GL-free, so it is tested without a context;
// renderer/gl/phong_renderer.cpp compiles and caches one program per distinct feature set.
#pragma once

#include "core/scene/scene.hpp"

#include <string>
#include <vector>

namespace phonglab {

enum class ShaderMode : unsigned char {
    Specialised,  // only what the scene uses: its lights unrolled, terms that are off or black left out
    Generic,      // the über-shader: up to kMaxLights lights of any type in a loop, terms behind uniforms
};

struct ShaderFeatures {
    ShaderMode mode = ShaderMode::Specialised;
    ShadingFrequency frequency = ShadingFrequency::Fragment;
    SpecularModel specular_model = SpecularModel::Phong;
    bool exact_sphere = false;
    // The exact sphere multisampled: its outline's coverage of each pixel goes out as alpha, for
    // alpha-to-coverage (SPHERE_COVERAGE).
    bool sphere_coverage = false;
    // The exact teapot (Quality::exact_teapot): each fragment moved onto its Bezier patch
    // (EXACT_TEAPOT; the patches' control points in a uniform block).
    bool exact_teapot = false;
    // The exact teapot's control points reach the fragment shader as flat varyings of each
    // triangle (TEAPOT_POINTS_FLAT) rather than from the uniform block (the renderer's choice).
    bool teapot_points_flat = false;
    // The program of the exact teapot's triangles along its patches' edges: a ray that ends past
    // a shared edge crosses to the neighbouring patch (TEAPOT_CROSSING).
    bool teapot_crossing = false;
    // The exact torus (Quality::exact_torus): each fragment moved onto the torus (EXACT_TORUS).
    bool exact_torus = false;
    bool linear_output = false;  // an RGBA16F target, mapped in a second pass
    bool baseline = false;       // the benchmark's constant-colour shader
    bool textbook = false;       // the benchmark's textbook Phong shader (RendererSeams::render_textbook)
    bool naive_power = false;    // pow(max(r.v, 0), sh), for `bench --stability`
    // The diffuse texture (both modes): the material names one (the renderer keeps this only
    // while it holds the texture's pixels), and whether it multiplies m_a too.
    bool texture = false;
    bool texture_ambient = false;
    // Both modes: some light is a rectangle, so the exact area integrals are compiled in
    // (RECT_LIGHTS); a scene without one never pays for their code.
    bool rect_lights = false;
    RectMode rect_mode = RectMode::Exact;  // with rect_lights: how (Quality::rect_mode, rect_grid)
    int rect_grid = 4;
    // Specialised only: the lights' types, in the scene's order, and the terms compiled in.
    std::vector<LightType> lights;
    bool diffuse = true, specular = true, ambient = true, emissive = true;
    OutputSettings output;  // the output mapping, compiled in
    // Specialised, shaded per fragment: how many components of the lights' per-draw values may
    // reach the fragment shader as flat varyings (copied from the uniforms by the vertex
    // shader) instead of as uniforms; 0: all are uniforms. The renderer sets it for the
    // driver (PhongRenderer: on llvmpipe, where a uniform component costs an 8-lane gather).
    int flat_components = 0;

    friend bool operator==(const ShaderFeatures&, const ShaderFeatures&) = default;
};

// The features of a scene as drawn: the exact sphere only for spheres, the exact teapot only
// for the teapot and the exact torus only for the torus (and then per fragment),
// a term only when it is switched on and can be non-zero (specular needs m_s and some light's
// s_s non-black; diffuse m_d and some s_d; ambient m_a and some s_a; emissive m_e).
ShaderFeatures shader_features(const Scene& scene, ShaderMode mode);

// The #define lines of a feature set (LIGHT_COUNT, LIGHT_TYPE_i, TERM_*, GENERIC_SHADER, ...).
std::string shader_defines(const ShaderFeatures& features);

// A short name for logs and program labels: "fragment/phong, 1 directional + 2 point, no specular".
std::string describe(const ShaderFeatures& features);

}  // namespace phonglab

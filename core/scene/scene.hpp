// Plain data the whole tool shares: what a material, a light and a scene are.
// No GL, no ImGui, no GLFW. Colours are linear RGB floats; HDR values above 1 are allowed.
#pragma once

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include <cmath>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace phonglab {

struct Material {
    glm::vec3 ambient{0.8f, 0.3f, 0.2f};   // m_a
    glm::vec3 diffuse{0.8f, 0.3f, 0.2f};   // m_d
    glm::vec3 specular{0.5f, 0.5f, 0.5f};  // m_s
    glm::vec3 emissive{0.0f, 0.0f, 0.0f};  // m_e
    float shininess = 32.0f;               // sh, the Phong exponent
    // An optional image file (PNG, JPEG, BMP, TGA) whose colour multiplies m_d, sampled with
    // mipmaps at the mesh's texture coordinates (sRGB-encoded texels, linearised when sampled).
    // As a preset gives it: a path relative to the preset's folder, or absolute; empty: none.
    // `texture_ambient`: it multiplies m_a too.
    std::string diffuse_texture;
    bool texture_ambient = false;

    friend bool operator==(const Material&, const Material&) = default;
};

// The kinds of light of the Phong model.
enum class LightType : std::uint8_t {
    Directional,  // infinitely far: l = normalize(direction) everywhere
    Point,        // at `position`: l = normalize(position - p), attenuated with distance
    Spot,         // a point light whose cone narrows around its axis
    Rect,         // a rectangle at `position` with full edge vectors edge_u, edge_v, emitting
                  // from the side of edge_u x edge_v: each term integrated over it exactly
};

// One light. `direction` points from the surface towards the light (the "l" of the formula)
// for a directional light, and along a spot's axis from what it lights towards the light
// (so l equals it at the centre of the spot); it need not be normalised. Point and spot lights
// are attenuated by 1 / (k_c + k_l d + k_q d^2) at distance d, and a spot by a smoothstep from
// its outer cone (0) to its inner cone (1), half-angles in degrees. Every term of the light,
// its ambient too, is attenuated (as fixed-function OpenGL does). A rect light is not
// attenuated: each of its terms is the point light's integrated over the rectangle's solid
// angle (README "Rectangle lights"), which falls with distance by itself.
struct Light {
    LightType type = LightType::Directional;
    glm::vec3 direction{-1.0f, 1.0f, 1.0f};
    glm::vec3 position{2.0f, 2.0f, 2.0f};    // point and spot; a rect's centre
    glm::vec3 ambient{0.15f, 0.15f, 0.15f};  // s_a
    glm::vec3 diffuse{1.0f, 1.0f, 1.0f};     // s_d
    glm::vec3 specular{1.0f, 1.0f, 1.0f};    // s_s
    glm::vec3 attenuation{1.0f, 0.0f, 0.0f};  // k_c, k_l, k_q (point and spot)
    float inner_deg = 15.0f;                  // spot: full intensity inside this half-angle
    float outer_deg = 25.0f;                  // spot: none outside this one
    // rect: the two full edge vectors (the rectangle spans position +- edge_u/2 +- edge_v/2);
    // it lights the side edge_u x edge_v points to (by default straight down, -y).
    glm::vec3 edge_u{1.0f, 0.0f, 0.0f};
    glm::vec3 edge_v{0.0f, 0.0f, 1.0f};

    friend bool operator==(const Light&, const Light&) = default;
};

// A spot's cone half-angle as the shading model takes it: its cosine, in double (the CPU
// reference and the GPU's uniforms both start from this).
inline double cone_cosine(float half_angle_deg) {
    return std::cos(double(half_angle_deg) * (3.14159265358979323846 / 180.0));
}

// The most lights a scene holds (the generic shader's array size).
inline constexpr int kMaxLights = 8;

// An orbit camera around `target`. Azimuth 0 and elevation 0 put the eye on +z looking down -z;
// azimuth turns about +y (positive azimuth moves the eye towards +x), elevation raises the eye
// towards +y. Up is +y. Perspective projection with a vertical field of view.
struct Camera {
    glm::dvec3 target{0.0, 0.0, 0.0};
    double distance = 3.0;
    double azimuth_deg = 0.0;
    double elevation_deg = 0.0;
    double fov_y_deg = 45.0;
    double near_plane = 0.1;
    double far_plane = 100.0;

    friend bool operator==(const Camera&, const Camera&) = default;
};

// Every preview shape fits inside the unit sphere at the origin, so any rotation stays in view:
// sphere radius 1; cube half-extent 1/sqrt(3); plane the square of half-extent 1/sqrt(2) in z=0
// facing +z; torus in the xy plane (axis z), ring radius 0.7, tube radius 0.3; the Utah teapot,
// y up, spout towards +x, scaled into the unit sphere.
enum class Shape : std::uint8_t { Sphere, Cube, Plane, Torus, Teapot };

// Model transform as the editor edits it: scale, then rotate (Euler angles in degrees, applied
// about x, then y, then z), then translate.
struct Transform {
    glm::dvec3 translation{0.0};
    glm::dvec3 rotation_deg{0.0};
    glm::dvec3 scale{1.0};

    friend bool operator==(const Transform&, const Transform&) = default;
};

// How linear colours become 8-bit pixels: first what happens above 1, then the encoding.
enum class ToneMap : std::uint8_t {
    Clamp,     // min(c, 1) per channel, as fixed-function GL
    Reinhard,  // c / (1 + c) per channel
};
enum class Encoding : std::uint8_t {
    Linear,  // the value is written as it is, as fixed-function GL did
    Srgb,    // the IEC 61966-2-1 transfer function
};

struct OutputSettings {
    ToneMap tone_map = ToneMap::Clamp;
    Encoding encoding = Encoding::Linear;

    friend bool operator==(const OutputSettings&, const OutputSettings&) = default;
};

// Which terms of the formula are drawn: switching terms off isolates one (view the specular
// alone, say). A display setting, not part of the material.
struct TermSwitches {
    bool diffuse = true;
    bool specular = true;
    bool ambient = true;
    bool emissive = true;

    friend bool operator==(const TermSwitches&, const TermSwitches&) = default;
};

// How the model is evaluated: the speed-for-accuracy choices (README "Quality modes").
enum class ShadingFrequency : std::uint8_t {
    Flat,      // once per triangle: the triangle's own normal, v per pixel
    Vertex,    // Gouraud: at the vertices, the colour interpolated
    Fragment,  // Phong shading: the normal interpolated and renormalised per pixel
};
enum class SpecularModel : std::uint8_t {
    Phong,  // max(r.v, 0)^sh
    Blinn,  // max(n.h, 0)^(4 sh), h = normalize(l + v): 4 sh keeps the highlight close to Phong's
};
// How rect lights are drawn: the exact integrals, a representative point for the highlight
// (exact ambient and diffuse), or a grid of rect_grid x rect_grid point lights.
enum class RectMode : std::uint8_t { Exact, Point, Grid };
inline constexpr int kMaxRectGrid = 16;

struct Quality {
    ShadingFrequency frequency = ShadingFrequency::Fragment;
    SpecularModel specular = SpecularModel::Phong;
    // Choose the tessellation level from the picture's size instead of Scene::tessellation:
    // the coarsest level whose visible triangles cover at most kAutoPixelsPerTriangle pixels
    // each (camera.hpp, effective_tessellation).
    bool auto_tessellation = false;
    // The sphere drawn exactly: its bounding box rasterised, the analytic sphere ray-cast per
    // pixel in the fragment shader (no tessellation error: the GPU's accuracy ceiling). Only
    // for Shape::Sphere; shading is then per fragment whatever `frequency` says.
    bool exact_sphere = false;
    // Multisampling for silhouettes: 1 (off), 4 or 8 samples per pixel, resolved into the
    // RGBA8 picture (the shading still runs once per pixel).
    int msaa = 1;
    // Draw into an RGBA16F buffer and apply the output mapping in a second pass, so values
    // above 1 (and the multisample resolve) stay linear until tone mapping.
    bool float_target = false;
    // An accuracy budget: above 0, the most an interior pixel may differ from the ground truth, in
    // 8-bit levels; the frequency, tessellation and exact sphere, teapot or torus are then chosen for
    // the picture (the cheapest that quality_budget.hpp's error model says meets it), and the
    // fields above stand only for what it does not choose (specular model, MSAA, float target).
    // 0: manual, the fields as they are.
    double max_error = 0.0;
    // A silhouette budget: above 0, the most the outline's pixels may differ on average from a
    // perfectly antialiased edge, in 8-bit levels; MSAA (`msaa`) is then chosen for it
    // (quality_budget.hpp, choose_samples). 0: `msaa` as it is.
    double max_edge_error = 0.0;
    // Rect lights (scene.hpp, LightType::Rect): how they are drawn; rect_grid 1 to kMaxRectGrid.
    RectMode rect_mode = RectMode::Exact;
    int rect_grid = 4;
    // The teapot drawn exactly: its triangles rasterised, and each fragment's ray moved onto the
    // Bezier patch by Newton's method from the triangle's point (mesh_teapot.hpp,
    // refine_teapot_hit) and shaded there with the patch's own normal, so that of the
    // tessellation only the outline is left. Only for Shape::Teapot; shading is then per
    // fragment whatever `frequency` says.
    bool exact_teapot = false;
    // The torus drawn exactly: its triangles rasterised, and each fragment's ray moved onto the
    // torus by Newton's method on its distance from the triangle's point (phong_model.glsl,
    // torus_newton) and shaded there with its exact normal, so that of the tessellation only
    // the outline is left. Only for Shape::Torus; shading is then per fragment whatever
    // `frequency` says.
    bool exact_torus = false;

    friend bool operator==(const Quality&, const Quality&) = default;
};

// A material of a model that brings its own (an OBJ's MTL material), by the name its faces'
// usemtl gives (MeshGroup::material in mesh.hpp).
struct NamedMaterial {
    std::string name;  // UTF-8, as the MTL's newmtl gives it
    Material material;

    friend bool operator==(const NamedMaterial&, const NamedMaterial&) = default;
};

struct Scene {
    Material material;
    // The materials of the custom mesh drawn in place of the shape (an OBJ's): each of its groups
    // is drawn with the one of its name (the first, if two share it); a group without one, and a
    // mesh without groups, with `material`. Empty for the built-in shapes.
    std::vector<NamedMaterial> mesh_materials;
    std::vector<Light> lights = std::vector<Light>(1);  // the lights that exist, 0 to kMaxLights of them
    Transform transform;  // where the object stands: "view.model" in a preset
    Camera camera;
    Shape shape = Shape::Sphere;
    int tessellation = 4;  // subdivision level; what a level means per shape is in mesh.hpp
    glm::vec3 background{0.05f, 0.05f, 0.06f};  // linear, goes through the same output mapping
    OutputSettings output;
    TermSwitches terms;
    Quality quality;

    friend bool operator==(const Scene&, const Scene&) = default;
};

// The material a custom mesh's group named `group` is drawn with (Scene::mesh_materials).
const Material& material_of_group(const Scene& scene, std::string_view group);
// Every material a draw of the scene may use: `material` and each of mesh_materials.
template <class F>
void for_each_material(const Scene& scene, F&& f) {
    f(scene.material);
    for (const NamedMaterial& m : scene.mesh_materials) f(m.material);
}

// The scene's first light: what a preset's "light" block and the editor's Light panel edit.
// The const one is a default light when the scene has none; the other adds it then.
const Light& key_light(const Scene& scene);
Light& key_light(Scene& scene);

std::string_view to_string(Shape shape);
std::string_view to_string(ToneMap tone_map);
std::string_view to_string(Encoding encoding);
std::string_view to_string(ShadingFrequency frequency);
std::string_view to_string(SpecularModel model);
std::string_view to_string(LightType type);
bool parse_light_type(std::string_view text, LightType& out);
bool parse_frequency(std::string_view text, ShadingFrequency& out);
bool parse_specular(std::string_view text, SpecularModel& out);
std::string_view to_string(RectMode mode);  // "exact", "point", "grid"
bool parse_rect_mode(std::string_view text, RectMode& out);
// Parse the names to_string gives; return false and leave `out` alone for anything else.
bool parse_shape(std::string_view text, Shape& out);
bool parse_tone_map(std::string_view text, ToneMap& out);
bool parse_encoding(std::string_view text, Encoding& out);
// Every shape's name, in order, separated by ", ", each in double quotes when `quoted`.
std::string shape_names(bool quoted);
// Whether the reference renderer knows the exact shape (the teapot is its patches' tessellation).
bool has_analytic_form(Shape shape);
// Whether the scene's own shape is the exact teapot (Quality::exact_teapot on the teapot); a
// custom mesh drawn in its place never is.
bool uses_exact_teapot(const Scene& scene);
// The same for the exact torus (Quality::exact_torus on the torus).
bool uses_exact_torus(const Scene& scene);

}  // namespace phonglab

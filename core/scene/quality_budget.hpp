// An accuracy budget (Quality::max_error, 8-bit levels of interior error against the ground
// truth) turned into the cheapest way of drawing that meets it: the shading frequency, the
// tessellation level and, for the sphere, the exact (ray-cast) sphere, for the teapot, the exact
// teapot (shaded on its patches), for the torus, the exact torus. GL-free, a few
// microseconds a call: the renderers run it on every draw (drawn_scene).
//
// The error model (README "Quality modes and the accuracy budget" gives its derivation and the
// measurements behind its constants). A triangle whose corner normals span the angle t (the
// shape's widest at that level, `normal_spread`, times the model scale's anisotropy) gets,
// interpolated, a normal off the true one by up to about k t^2; the picture then moves by the
// intensity's slope with respect to the normal, per light
//     g = d |s_d m_d| + s 2 S(sh) |s_s m_s|,   S(sh) = max over phi of d/dphi cos^sh phi
//                                                     = sqrt(sh) (1 - 1/sh)^((sh - 1) / 2)
// (d, s: whether the term is drawn; 2: a reflection turns twice as far as its normal), so, in
// 8-bit levels with the encoding's slope e (1 linear, 2.5 sRGB):
//     per fragment  E = 255 e k_f g t^2                       k_f = 0.14
//     per vertex    E = 255 e k_v (d |s_d m_d| + s sh |s_s m_s|) t^2   k_v = 0.7 (the colour's curvature)
//     flat          E = 255 e k_l g t                         k_l = 0.45
//     exact sphere  E = 0 (float rounding only)
//     exact teapot  E = 0 (float rounding only) where the level's outline holds (below)
//     exact torus   E = 0 (float rounding only) where the level's outline holds (below)
// Point and spot lights see the surface point moved too: the flat triangle lies inside the
// surface by its sagitta (level_sagitta; the sphere's 1 - cos(t/2)), which turns l by
// sagitta / d (d: the light's distance from the model's bounding sphere) and moves a spot's cone
// edge (slope 1.5 / its width w, where its inner cone may not hold the bounding sphere): every
// mode adds
//     255 e sum over point and spot lights of (g_light + (|s_d m_d| + |s_s m_s|) 1.5 / w) sagitta / d,
// and per vertex a spot's edge, interpolated, adds 255 e (|s_d m_d| + |s_s m_s|) 6 / (w d)^2 t^2 / 8,
// and l and v turn across the triangle too: on the sphere and the torus each light's terms take
// its own factors for that (turn_factors in quality_budget.cpp); on the teapot, and where the
// attenuation falls with distance, k_v is 4 times larger (measured up to that on the torus at
// sh 2). Near the outline every interpolated mode adds the band (band_slope there).
// A level counts only from 3 up, and only where its polygon keeps the silhouette within 0.7 px
// of the true one (radius_px sagitta <= 0.7, as measured on the sphere): farther, pixels inside
// the true outline, which count as interior, are left uncovered.
// A choice meets the budget B when E <= B - 0.5: both pictures are rounded to levels, and
// values within 0.5 of each other round to within 1. Flat shapes (the cube, the plane) are
// exact per fragment at level 0; an OBJ is its own triangles (its truth is drawn from the same
// ones), so per fragment is exact whatever the level, and per vertex and flat are bounded from
// its measured normals (obj_errors in quality_budget.cpp, README). The teapot's truth is its Bezier
// patches: per fragment E = moved + 255 e g delta, with delta its measured normal error and
// its measured sagitta for the silhouette and the point lights (teapot_level_geometry); the
// exact teapot (Quality::exact_teapot) is shaded on the patches, so only its triangles' outline
// and visibility are left: it counts from the level whose sagitta keeps the outline within 1.5 px
// (level 3: 1 px), as measured (exact_teapot_outline_px in quality_budget.cpp). The exact torus
// (Quality::exact_torus) likewise, from the level whose outline is within 0.46 px (levels 2 and
// 3: 0.39 px, in level_sagitta's unit), as measured (exact_torus_outline_px).
// Cost (relative; measured on llvmpipe, 512x512): 0.35 us a triangle and 11 ns a covered pixel
// per fragment or flat, 0.25 us and 4.7 ns per vertex, 20 ns a pixel of its bounding square for
// the exact sphere, the exact teapot kExactTeapotCost times its level per fragment, and the
// exact torus its level per fragment and 0.3 + 17 ns a covered pixel + 0.1 us a triangle; each
// light past the first adds 22% to a lit pixel's cost (per fragment, flat, the exact sphere) and
// 3% to a shaded vertex's (measured under eight lights).
#pragma once

#include "core/scene/scene.hpp"

#include <string>

namespace phonglab {

struct CustomMesh;

// What the exact teapot costs against the same level per fragment, measured on llvmpipe with
// `phonglab bench PRESET --modes fragment/phong/L3,...,fragment/phong/exact/L3,...` (sh 32,
// the default light, one run a size): 1.05x to 5.1x, more where triangles are few against
// pixels; at the levels its outline allows, 2.3x (L3, 64x64), 2.6x (L4, 256x256) and 3.1x (L5,
// 1024x1024); README "The exact teapot".
inline constexpr double kExactTeapotCost = 2.6;
// What the exact torus adds to the same level per fragment (in the cost's units): its Newton
// steps, a covered pixel's whatever the lights, a draw's, and a triangle's (its fragments'
// overshading grows as triangles shrink). Measured as the difference of the two on the same
// level in bench --budget's torus scenes (`--only torus --json`, "measured"; 20 scenes a size
// and level, the fragment level's own cost predicted, its measured difference scaled by that):
// medians 17.5, 16.5 and 17.5 ns a covered pixel at 1024 px, L2-L4; 14 ns at 2048 px, L2-L5;
// at 256 px 31 ns (L3) and 122 ns (L5) a pixel, at 64 px 146 ns (L2), which the draw's and the
// triangles' terms make up. (It was 9 ns a pixel alone, from bench PRESET at 1024 px, sh 32:
// that made L4 exact cheaper than L5 with interpolated normals, which measured 16% faster.)
inline constexpr double kExactTorusPixelCost = 17e-6, kExactTorusDrawCost = 0.3, kExactTorusTriangleCost = 0.1e-3;

// The budgets the editor and the command line take (8-bit levels); 0 is manual.
inline constexpr double kMinErrorBudget = 0.5;
inline constexpr double kMaxErrorBudget = 16.0;
// The silhouette budgets the editor and the command line take (8-bit levels); 0 is MSAA as set.
inline constexpr double kMinEdgeBudget = 0.5;
inline constexpr double kMaxEdgeBudget = 32.0;

struct QualityChoice {
    ShadingFrequency frequency = ShadingFrequency::Fragment;
    int tessellation = 4;
    bool exact_sphere = false;
    bool exact_teapot = false;   // on `tessellation`'s triangles
    bool exact_torus = false;    // on `tessellation`'s triangles
    double predicted_error = 0;  // the model's E, 8-bit levels
    double predicted_cost = 0;   // relative
    double outline_px = 0;       // how far inside the true outline its triangles may lie, pixels
    bool meets_budget = true;    // false: nothing does; this is the most accurate there is
    std::string reason;          // "L5 per fragment: 0.41 levels predicted (budget 1) ...",
                                 // "L5 exact teapot: 0 levels predicted (budget 1) ..., outline within 0.61 px (1.5 allowed)"
};

// The widest angle (radians) between two corner normals of one triangle of the shape at a level
// (measured from mesh.hpp's meshes; the cube and the plane are flat: 0).
double normal_spread(Shape shape, int level);

// The most the shape's triangles at a level lie inside its surface, as a fraction of the model's
// bounding radius, in the unit the outline's rule (0.7 px), the outline's band and the moved
// term were measured and checked in on the sphere: its 1 - cos(t/2) (t = normal_spread), which
// is 3/4 of the sphere's measured gap (1.334 times it: the widest gap is at a face's centre,
// t / sqrt(3) from its corners, not t / 2). The torus's triangles lie within 0.44 (1 - cos(t/2))
// of its surface (t spans its quads' diagonals, and the tube is 0.3 of the radius), so its
// sagitta in that unit is 0.44 / 1.334 = 0.33 (1 - cos(t/2)); tests/core/scene re-measures both
// gaps from make_mesh. The teapot's is teapot_level_geometry's; the flat shapes' 0.
double level_sagitta(Shape shape, int level);

// The teapot's triangles at a level against its Bezier patches: the most an interpolated normal
// is off the surface's (radians) and the most a triangle lies off the surface (the sagitta, in
// units of the model's bounding radius). Its per-fragment error is then predicted as
// 255 e g normal_error (no k_f t^2: the spread of its corner normals says little where the
// surface turns fastest, the spout's lip).
struct TeapotLevelGeometry {
    double normal_error = 0, sagitta = 0;
};
TeapotLevelGeometry teapot_level_geometry(int level);

// The cheapest choice for `scene`'s budget (Quality::max_error, > 0) in a width x height picture;
// `custom`: an OBJ drawn instead of the shape (nullptr: the shape); with its normals measured
// (CustomMesh::spread) it may be drawn per vertex or flat where the model says they meet the
// budget, else per fragment, which is exact on it.
QualityChoice choose_quality(const Scene& scene, int width, int height, const CustomMesh* custom);

// The silhouette budget (Quality::max_edge_error): the mean |delta| of the outline's pixels (the
// band where coverage changes) against a perfectly antialiased edge, in 8-bit levels. Predicted
// as edge_factor(samples) times the outline's contrast: the mean, along the outline, of the
// largest channel's difference between the object's mapped colour there and the background's
// (curved shapes: the normals at right angles to the view around the bounding sphere's rim;
// the cube and the plane: the faces the eye sees, at their centres).
struct EdgeChoice {
    int samples = 1;             // MSAA samples: 1, 4 or 8
    double predicted_error = 0;  // 8-bit levels, the outline's mean
    double contrast = 0;         // the outline's contrast, 8-bit levels
    bool meets_budget = true;    // false: not even the most samples there are
    std::string reason;          // "MSAA 4: edges 1.9 levels predicted (budget 2), outline contrast 31"
};
double outline_contrast(const Scene& scene);
// The outline's mean |delta| per level of its contrast at `samples` (1, 4 or 8), fitted to
// bench --budget's measurements (README "The silhouette budget").
double edge_factor(int samples);
// The fewest samples, up to max_samples (the driver's GL_MAX_SAMPLES), whose prediction is
// within `scene`'s max_edge_error (> 0).
EdgeChoice choose_samples(const Scene& scene, int max_samples);

// Whether the quality holds a budget that drawn_scene turns into choices.
inline bool has_budget(const Quality& q) { return q.max_error > 0.0 || q.max_edge_error > 0.0; }

// The scene as it is drawn: with a budget, its frequency, tessellation (auto_tessellation off),
// exact sphere, exact teapot and exact torus as choose_quality says, and max_error 0; with a silhouette budget, its MSAA
// as choose_samples says (up to max_samples), and max_edge_error 0; otherwise the scene itself.
Scene drawn_scene(const Scene& scene, int width, int height, const CustomMesh* custom, int max_samples = 8);

}  // namespace phonglab

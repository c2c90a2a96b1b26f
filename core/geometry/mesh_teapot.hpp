// The Utah teapot: Martin Newell's 32 bicubic Bezier patches (306 control points, the
// classic dataset as published by Frank Crow, "The Origins of the Teapot", IEEE CG&A 7(1),
// 1987), tessellated into a Mesh (see mesh.hpp for the conventions).
//
// Object space: +y up (lid), spout towards +x, handle towards -x, symmetric about the
// xy-plane; the bounding box of the surface is centred at the origin and the surface is
// scaled so its farthest point is at distance 1 (measured on the finest tessellation, so
// every level fits in the unit sphere and level kMaxTessellation touches it).
//
// This version includes the bottom (patches 28..31); it is still not a closed surface: the
// lid floats in the rim opening, and the spout and handle pass through the body.
#pragma once

#include "core/geometry/mesh.hpp"

#include <glm/vec3.hpp>

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>

namespace phonglab {

inline constexpr int kTeapotPatchCount = 32;

// Quads per patch side: 2 << level (level clamped to [kMinTessellation, kMaxTessellation]),
// so level 0 gives 2 x 2 quads per patch and level 7 gives 256 x 256.
int teapot_segments(int level);

// Each patch is a (segments + 1)^2 grid of vertices (contiguous, patch after patch, no
// vertices shared between patches) and two triangles per quad, except that the 8 patches
// with a collapsed edge (the lid knob's top and the bottom's centre: 4 + 4 patches) drop the
// one zero-area triangle of each quad along that edge:
//   vertices  = 32 * (segments + 1)^2
//   triangles = 64 * segments^2 - 8 * segments
// Normals are the exact surface normals cross(dP/du, dP/dv), normalised; where that
// vanishes (the two poles) the normal is taken a hair (1e-4 in u and v) inside the patch.
// Triangles wind counter-clockwise seen from the side the normals point to, which is the
// outside of the teapot for every patch.
// A vertex's texture coordinates are its patch's parameters (u, v), 0..1 on every patch;
// since cross(dP/du, dP/dv) points outwards, a texture reads unmirrored from outside.
// The triangles of every patch's inner quads come first, patch by patch, then those of the
// quads along the patches' edges (each a triangle with a corner on its patch's edge), from
// index teapot_border_first_index(level) on: the exact teapot crosses to a neighbouring patch
// only from those (refine_teapot_hit).
Mesh make_teapot(int level);
std::size_t teapot_border_first_index(int level);
// Whether vertex `vertex` of make_teapot(level) lies on its patch's edge.
bool teapot_vertex_on_border(int level, std::uint32_t vertex);
// The make_teapot level a scene's tessellation level draws (make_mesh(Shape::Teapot, t)): 2^(t-1)
// quads a patch side, at least 2.
int teapot_level(int tessellation);
// The patch vertex `vertex` of make_teapot(level) lies on.
int teapot_patch_of(int level, std::uint32_t vertex);

// The surface's exact unit normal on patch `patch` (0 to kTeapotPatchCount - 1) at its
// parameters (u, v) in [0, 1] (or up to kTeapotRefineSlack past them): make_teapot's vertex
// normals are this at the grid's corners.
// With make_teapot's layout, the patch of vertex k is k / (teapot_segments(level) + 1)^2.
glm::dvec3 teapot_normal(int patch, double u, double v);
// The surface's point there, placed as make_teapot places its vertices.
glm::dvec3 teapot_point(int patch, double u, double v);

// The patch's point and its tangents dP/du and dP/dv at (u, v), placed as make_teapot places
// its vertices. (u, v) is not clamped: a patch's polynomial goes on past its edges.
struct TeapotSurface {
    glm::dvec3 point{0.0};
    glm::dvec3 du{0.0};
    glm::dvec3 dv{0.0};
};
TeapotSurface teapot_surface(int patch, double u, double v);

// The patch's control points, placed as make_teapot places its vertices: point (i, j) is
// P's coefficient of B_i(u) B_j(v) (Bernstein polynomials of degree 3), at [4 * i + j].
std::array<glm::dvec3, 16> teapot_control_points(int patch);

// The patch across each edge, where two patches share one (the same four control points, in
// the same or the reverse order): edge 0 is v = 0, 1 is u = 1, 2 is v = 1, 3 is u = 0. A
// collapsed edge (a pole) and an edge no other patch shares have none.
// `reversed`: the shared edge's parameter runs the other way on the neighbour.
struct TeapotNeighbour {
    int patch = -1;
    int edge = 0;
    bool reversed = false;
};
std::optional<TeapotNeighbour> teapot_neighbour(int patch, int edge);
// For the GPU: patch * 8 + edge * 2 + reversed, or -1 where there is none, at [4 * patch + edge].
std::array<int, 4 * kTeapotPatchCount> teapot_neighbour_codes();

// Where the ray origin + t direction (object space) meets the surface, by Newton's method on
// P(u, v) = origin + t direction from `start` = (u, v, t) on patch `patch` nearby (where the ray
// meets one of make_teapot's triangles): `iterations` steps (fewer once a step is below 1e-13).
// Where they end past an edge the patch shares, the ray meets the neighbour: with
// `across_iterations` above 0, the point moves across (as far inside as it was outside, at the
// same place along the edge, the same t) and that many steps run there (one crossing, no more).
// Nothing where they do not settle: a step where the ray is within kTeapotGrazing (the sine of
// the angle) of the surface, a step in u or v larger than kTeapotRefineStep, a last step larger
// than kTeapotSettledStep (|du| + |dv|), or an end more than kTeapotRefineSlack outside the
// patch's [0, 1]^2 (a ray that grazes the surface, or a pole).
// The GPU's exact teapot (phong.frag) runs these steps and tests in float: kTeapotGpuSteps, and
// kTeapotGpuAcrossSteps across from the triangles of the patches' edge quads (none from the
// others); the reference of that mode runs as many, the truth kTeapotRefineIterations both.
// Measured (bench/probes/levels_probe, the exact teapot's interior max against the
// truth): 3 and 2 keep it within 1 level wherever the outline holds (quality_budget.cpp's
// exact_teapot_outline_px);
// with 2 steps level 3 at 64x64 is 49 off, and with 1 step across level 4 at 256x256 is 4.
inline constexpr double kTeapotGrazing = 1e-6;
inline constexpr double kTeapotRefineStep = 0.25;
inline constexpr double kTeapotSettledStep = 0.01;
inline constexpr double kTeapotRefineSlack = 0.02;
inline constexpr int kTeapotGpuSteps = 3;
inline constexpr int kTeapotGpuAcrossSteps = 2;
inline constexpr int kTeapotRefineIterations = 8;  // each step squares the error
struct TeapotHit {
    int patch = 0;
    glm::dvec3 x{0.0};  // (u, v, t)
};
std::optional<TeapotHit> refine_teapot_hit(int patch, const glm::dvec3& origin, const glm::dvec3& direction,
                                           const glm::dvec3& start, int iterations, int across_iterations);

}  // namespace phonglab

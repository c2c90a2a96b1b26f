#include "core/geometry/mesh.hpp"
#include "core/geometry/mesh_building.hpp"

#include "core/geometry/mesh_teapot.hpp"

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <map>
#include <numbers>
#include <unordered_map>
#include <utility>
#include <vector>

namespace phonglab {

namespace {

int clamp_level(int level) { return std::clamp(level, kMinTessellation, kMaxTessellation); }

using mesh_building::make_vertex;
using mesh_building::push_triangle;

// One flat (N x N)-quad grid: position = half_extent * (offset + s * u + t * v) for s, t in
// [-1, 1], with cross(u, v) == normal so the triangles wind counter-clockwise seen from the
// side the normal points to. Texture coordinates run 0..1 along u and v.
void append_grid(Mesh& mesh, int divisions, double half_extent, const glm::dvec3& offset,
                 const glm::dvec3& u, const glm::dvec3& v, const glm::dvec3& normal) {
    const auto base = static_cast<std::uint32_t>(mesh.vertices.size());
    const auto row = static_cast<std::uint32_t>(divisions + 1);
    const double n = static_cast<double>(divisions);
    for (int j = 0; j <= divisions; ++j) {
        const double tex_v = static_cast<double>(j) / n;
        const double t = -1.0 + 2.0 * tex_v;
        for (int i = 0; i <= divisions; ++i) {
            const double tex_u = static_cast<double>(i) / n;
            const double s = -1.0 + 2.0 * tex_u;
            mesh.vertices.push_back(make_vertex(half_extent * (offset + s * u + t * v), normal,
                                                glm::dvec2{tex_u, tex_v}));
        }
    }
    const auto count = static_cast<std::uint32_t>(divisions);
    for (std::uint32_t j = 0; j < count; ++j) {
        for (std::uint32_t i = 0; i < count; ++i) {
            const std::uint32_t a = base + j * row + i;  // (i, j)
            const std::uint32_t b = a + 1;              // (i + 1, j)
            const std::uint32_t c = b + row;            // (i + 1, j + 1)
            const std::uint32_t d = a + row;            // (i, j + 1)
            push_triangle(mesh, a, b, c);
            push_triangle(mesh, a, c, d);
        }
    }
}

// Equirectangular texture coordinates of a unit vector, +y north (see mesh.hpp). A point on
// the seam (x == 0, z < 0) gets u = 0 whatever the sign of its zero.
glm::dvec2 sphere_uv(const glm::dvec3& n) {
    const double two_pi = 2.0 * std::numbers::pi;
    const bool on_seam = n.x == 0.0 && n.z < 0.0;
    const double u = on_seam ? 0.0 : 0.5 + std::atan2(n.x, n.z) / two_pi;
    const double v = 0.5 + std::asin(std::clamp(n.y, -1.0, 1.0)) / std::numbers::pi;
    return {u, v};
}

bool is_pole(const glm::dvec3& n) { return n.x == 0.0 && n.z == 0.0; }

// The sphere's vertices with texture coordinates. Each triangle's corners get their point's u,
// except that a triangle whose corners are more than half a turn apart in u lies across the
// seam, and its corners with u < 0.5 get u + 1; a pole corner takes the mean u of the other
// two. Each distinct (point, u) is one vertex: a point keeps its index for the u its first
// corner used, and every other u it needs becomes a copy appended after the points.
Mesh sphere_with_uvs(const std::vector<glm::dvec3>& points,
                     const std::vector<std::uint32_t>& triangles) {
    std::vector<glm::dvec2> uv(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) uv[i] = sphere_uv(points[i]);

    std::vector<double> corner_u(triangles.size());
    for (std::size_t t = 0; t + 2 < triangles.size(); t += 3) {
        double lo = 1.0;
        double hi = 0.0;
        for (std::size_t k = 0; k < 3; ++k) {
            const std::uint32_t p = triangles[t + k];
            if (is_pole(points[p])) continue;
            lo = std::min(lo, uv[p].x);
            hi = std::max(hi, uv[p].x);
        }
        const bool across_seam = hi - lo > 0.5;
        for (std::size_t k = 0; k < 3; ++k) {
            const double u = uv[triangles[t + k]].x;
            corner_u[t + k] = across_seam && u < 0.5 ? u + 1.0 : u;
        }
        for (std::size_t k = 0; k < 3; ++k) {
            if (!is_pole(points[triangles[t + k]])) continue;
            corner_u[t + k] = 0.5 * (corner_u[t + (k + 1) % 3] + corner_u[t + (k + 2) % 3]);
        }
    }

    // Which u each point's own vertex has: its first corner's.
    constexpr double kUnset = -1.0;
    std::vector<double> primary_u(points.size(), kUnset);
    for (std::size_t c = 0; c < triangles.size(); ++c) {
        if (primary_u[triangles[c]] == kUnset) primary_u[triangles[c]] = corner_u[c];
    }

    Mesh mesh;
    mesh.vertices.reserve(points.size() + points.size() / 8);
    for (std::size_t i = 0; i < points.size(); ++i) {
        mesh.vertices.push_back(
            make_vertex(points[i] * kSphereRadius, points[i], glm::dvec2{primary_u[i], uv[i].y}));
    }
    std::map<std::pair<std::uint32_t, double>, std::uint32_t> copies;
    mesh.indices.reserve(triangles.size());
    for (std::size_t c = 0; c < triangles.size(); ++c) {
        const std::uint32_t p = triangles[c];
        if (corner_u[c] == primary_u[p]) {
            mesh.indices.push_back(p);
            continue;
        }
        const auto [it, inserted] =
            copies.try_emplace({p, corner_u[c]}, static_cast<std::uint32_t>(mesh.vertices.size()));
        if (inserted) {
            mesh.vertices.push_back(make_vertex(points[p] * kSphereRadius, points[p],
                                                glm::dvec2{corner_u[c], uv[p].y}));
        }
        mesh.indices.push_back(it->second);
    }
    return mesh;
}

}  // namespace

Mesh make_sphere(int level) {
    level = clamp_level(level);

    // The unit icosahedron, computed in double; the mesh is written out at the end.
    const double phi = std::numbers::phi;
    std::vector<glm::dvec3> points = {
        {-1.0, phi, 0.0},  {1.0, phi, 0.0},  {-1.0, -phi, 0.0}, {1.0, -phi, 0.0},
        {0.0, -1.0, phi},  {0.0, 1.0, phi},  {0.0, -1.0, -phi}, {0.0, 1.0, -phi},
        {phi, 0.0, -1.0},  {phi, 0.0, 1.0},  {-phi, 0.0, -1.0}, {-phi, 0.0, 1.0},
    };
    for (auto& p : points) p = glm::normalize(p);

    std::vector<std::uint32_t> triangles = {
        0, 11, 5,  0, 5,  1, 0, 1, 7, 0, 7,  10, 0, 10, 11, 1, 5, 9, 5, 11, 4,
        11, 10, 2, 10, 7, 6, 7, 1, 8, 3, 9,  4,  3, 4,  2,  3, 2, 6, 3, 6,  8,
        3, 8,  9,  4, 9,  5, 2, 4, 11, 6, 2, 10, 8, 6, 7,  9, 8, 1,
    };

    for (int pass = 0; pass < level; ++pass) {
        std::unordered_map<std::uint64_t, std::uint32_t> midpoints;
        midpoints.reserve(triangles.size());
        const auto midpoint = [&](std::uint32_t a, std::uint32_t b) -> std::uint32_t {
            const std::uint32_t lo = std::min(a, b);
            const std::uint32_t hi = std::max(a, b);
            const std::uint64_t key = (static_cast<std::uint64_t>(lo) << 32U) | hi;
            if (const auto it = midpoints.find(key); it != midpoints.end()) return it->second;
            const auto index = static_cast<std::uint32_t>(points.size());
            points.push_back(glm::normalize(points[lo] + points[hi]));
            midpoints.emplace(key, index);
            return index;
        };

        std::vector<std::uint32_t> next;
        next.reserve(triangles.size() * 4);
        for (std::size_t t = 0; t + 2 < triangles.size(); t += 3) {
            const std::uint32_t a = triangles[t];
            const std::uint32_t b = triangles[t + 1];
            const std::uint32_t c = triangles[t + 2];
            const std::uint32_t ab = midpoint(a, b);
            const std::uint32_t bc = midpoint(b, c);
            const std::uint32_t ca = midpoint(c, a);
            for (const std::uint32_t i : {a, ab, ca, ab, b, bc, ca, bc, c, ab, bc, ca}) {
                next.push_back(i);
            }
        }
        triangles = std::move(next);
    }

    return sphere_with_uvs(points, triangles);
}

Mesh make_cube(int level) {
    level = clamp_level(level);
    const int divisions = 1 << level;

    // (normal, u, v) per face, cross(u, v) == normal.
    const glm::dvec3 x{1.0, 0.0, 0.0};
    const glm::dvec3 y{0.0, 1.0, 0.0};
    const glm::dvec3 z{0.0, 0.0, 1.0};
    const std::array<std::array<glm::dvec3, 3>, 6> faces = {{
        {x, y, z},
        {-x, z, y},
        {y, z, x},
        {-y, x, z},
        {z, x, y},
        {-z, y, x},
    }};

    Mesh mesh;
    const auto per_face = static_cast<std::size_t>((divisions + 1) * (divisions + 1));
    mesh.vertices.reserve(6 * per_face);
    mesh.indices.reserve(6 * 6 * static_cast<std::size_t>(divisions * divisions));
    for (const auto& [normal, u, v] : faces) {
        append_grid(mesh, divisions, kCubeHalfExtent, normal, u, v, normal);
    }
    return mesh;
}

Mesh make_plane(int level) {
    level = clamp_level(level);
    const int divisions = 1 << level;

    Mesh mesh;
    mesh.vertices.reserve(static_cast<std::size_t>((divisions + 1) * (divisions + 1)));
    mesh.indices.reserve(6 * static_cast<std::size_t>(divisions * divisions));
    append_grid(mesh, divisions, kPlaneHalfExtent, glm::dvec3{0.0}, glm::dvec3{1.0, 0.0, 0.0},
                glm::dvec3{0.0, 1.0, 0.0}, glm::dvec3{0.0, 0.0, 1.0});
    return mesh;
}

Mesh make_torus(int level) {
    level = clamp_level(level);
    const int ring_segments = 6 << level;  // around the ring, angle u
    const int tube_segments = 3 << level;  // around the tube, angle v
    const double two_pi = 2.0 * std::numbers::pi;
    const double big_r = kTorusRingRadius;
    const double small_r = kTorusTubeRadius;

    Mesh mesh;
    mesh.vertices.reserve(static_cast<std::size_t>((ring_segments + 1) * (tube_segments + 1)));
    mesh.indices.reserve(6 * static_cast<std::size_t>(ring_segments * tube_segments));

    // Vertex (i, j) at index i * (tube_segments + 1) + j, texture coordinates
    // (i / ring_segments, j / tube_segments). The last row and column repeat the first one's
    // positions and normals exactly (the angles wrap) with u = 1 and v = 1: the seams.
    for (int i = 0; i <= ring_segments; ++i) {
        const int wrapped_i = i % ring_segments;
        const double u =
            two_pi * static_cast<double>(wrapped_i) / static_cast<double>(ring_segments);
        const double cu = std::cos(u);
        const double su = std::sin(u);
        const double tex_u = static_cast<double>(i) / static_cast<double>(ring_segments);
        for (int j = 0; j <= tube_segments; ++j) {
            const int wrapped_j = j % tube_segments;
            const double v =
                two_pi * static_cast<double>(wrapped_j) / static_cast<double>(tube_segments);
            const double cv = std::cos(v);
            const double sv = std::sin(v);
            const double ring = big_r + small_r * cv;
            const double tex_v = static_cast<double>(j) / static_cast<double>(tube_segments);
            mesh.vertices.push_back(
                make_vertex(glm::dvec3{ring * cu, ring * su, small_r * sv},
                            glm::dvec3{cv * cu, cv * su, sv}, glm::dvec2{tex_u, tex_v}));
        }
    }

    // cross(dp/du, dp/dv) = (R + r cos v) r * normal, so (i,j) -> (i+1,j) -> (i+1,j+1) winds
    // counter-clockwise seen from outside.
    const auto nu = static_cast<std::uint32_t>(ring_segments);
    const auto nv = static_cast<std::uint32_t>(tube_segments);
    const auto index = [nv](std::uint32_t i, std::uint32_t j) { return i * (nv + 1) + j; };
    for (std::uint32_t i = 0; i < nu; ++i) {
        for (std::uint32_t j = 0; j < nv; ++j) {
            const std::uint32_t a = index(i, j);
            const std::uint32_t b = index(i + 1, j);
            const std::uint32_t c = index(i + 1, j + 1);
            const std::uint32_t d = index(i, j + 1);
            push_triangle(mesh, a, b, c);
            push_triangle(mesh, a, c, d);
        }
    }
    return mesh;
}

Mesh make_mesh(Shape shape, int level) {
    level = clamp_level(level);
    switch (shape) {
        case Shape::Sphere: return make_sphere(level);
        case Shape::Cube: return make_cube(level);
        case Shape::Plane: return make_plane(level);
        case Shape::Torus: return make_torus(level);
        case Shape::Teapot: return make_teapot(teapot_level(level));
    }
    return make_sphere(level);
}

namespace {

// The angle between two directions of any length (0 where either has none).
double angle_between(const glm::dvec3& a, const glm::dvec3& b) {
    const double la = glm::length(a), lb = glm::length(b);
    if (!(la > 0.0) || !(lb > 0.0)) return 0.0;
    // atan2 of the sine and cosine: accurate at small angles, where acos of the dot is not.
    return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
}

}  // namespace

NormalSpread measure_normal_spread(const Mesh& mesh) {
    NormalSpread out;
    for (std::size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
        const Vertex* v[3];
        bool valid = true;
        for (std::size_t k = 0; k < 3; ++k) {
            const std::uint32_t index = mesh.indices[i + k];
            valid = valid && index < mesh.vertices.size();
            v[k] = valid ? &mesh.vertices[index] : nullptr;
        }
        if (!valid) continue;
        const glm::dvec3 a(v[0]->position), b(v[1]->position), c(v[2]->position);
        const glm::dvec3 face = glm::cross(b - a, c - a);
        if (!(glm::length(face) > 0.0)) continue;
        ++out.triangles;
        out.longest_edge = std::max({out.longest_edge, glm::length(b - a), glm::length(c - b), glm::length(a - c)});
        for (std::size_t k = 0; k < 3; ++k) {
            const glm::dvec3 n(v[k]->normal), next(v[(k + 1) % 3]->normal);
            out.corner_spread = std::max(out.corner_spread, angle_between(n, next));
            out.face_offset = std::max(out.face_offset, angle_between(face, n));
        }
    }
    return out;
}

CustomMesh make_custom_mesh(std::string key, Mesh mesh) {
    CustomMesh out{std::move(key), std::move(mesh), std::nullopt};
    out.spread = measure_normal_spread(out.mesh);
    return out;
}

}  // namespace phonglab

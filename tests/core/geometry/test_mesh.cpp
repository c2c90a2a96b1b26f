#include "core/geometry/mesh.hpp"

#include <gtest/gtest.h>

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
#include <set>
#include <tuple>
#include <utility>
#include <vector>

namespace phonglab {
namespace {

constexpr double kEps = 1e-6;

std::size_t pow4(int level) { return std::size_t{1} << (2 * level); }
std::size_t pow2(int level) { return std::size_t{1} << level; }

std::size_t triangle_count(const Mesh& mesh) { return mesh.indices.size() / 3; }

// Index range, unit normals and outward (counter-clockwise) winding, for any shape.
void check_common(const Mesh& mesh) {
    ASSERT_FALSE(mesh.vertices.empty());
    ASSERT_EQ(mesh.indices.size() % 3, 0U);
    for (const std::uint32_t i : mesh.indices) ASSERT_LT(i, mesh.vertices.size());

    for (const Vertex& v : mesh.vertices) {
        ASSERT_NEAR(glm::length(glm::dvec3(v.normal)), 1.0, kEps);
    }

    for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
        const Vertex& a = mesh.vertices[mesh.indices[t]];
        const Vertex& b = mesh.vertices[mesh.indices[t + 1]];
        const Vertex& c = mesh.vertices[mesh.indices[t + 2]];
        const glm::dvec3 face = glm::cross(glm::dvec3(b.position) - glm::dvec3(a.position),
                                           glm::dvec3(c.position) - glm::dvec3(a.position));
        const glm::dvec3 normal = glm::dvec3(a.normal) + glm::dvec3(b.normal) + glm::dvec3(c.normal);
        ASSERT_GT(glm::dot(face, normal), 0.0) << "triangle " << t / 3 << " winds inwards";
    }
}

using PositionKey = std::tuple<float, float, float>;

PositionKey position_key(const Vertex& v) { return {v.position.x, v.position.y, v.position.z}; }

// One index per distinct position: vertices duplicated for their texture coordinates (the
// seams) share it.
std::vector<std::uint32_t> welded_indices(const Mesh& mesh) {
    std::map<PositionKey, std::uint32_t> first;
    std::vector<std::uint32_t> welded;
    welded.reserve(mesh.indices.size());
    for (const std::uint32_t i : mesh.indices) {
        const auto [it, inserted] = first.try_emplace(position_key(mesh.vertices[i]), i);
        welded.push_back(it->second);
    }
    return welded;
}

std::size_t distinct_positions(const Mesh& mesh) {
    std::set<PositionKey> positions;
    for (const Vertex& v : mesh.vertices) positions.insert(position_key(v));
    return positions.size();
}

// Every undirected edge (between positions) used by exactly two triangles, and each directed
// edge exactly once (consistent orientation).
void check_closed(const Mesh& mesh) {
    const std::vector<std::uint32_t> indices = welded_indices(mesh);
    std::map<std::pair<std::uint32_t, std::uint32_t>, int> undirected;
    std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
    for (std::size_t t = 0; t < indices.size(); t += 3) {
        for (std::size_t k = 0; k < 3; ++k) {
            const std::uint32_t a = indices[t + k];
            const std::uint32_t b = indices[t + (k + 1) % 3];
            ASSERT_NE(a, b) << "degenerate triangle " << t / 3;
            ++undirected[{std::min(a, b), std::max(a, b)}];
            ++directed[{a, b}];
        }
    }
    for (const auto& [edge, count] : undirected) {
        ASSERT_EQ(count, 2) << "edge " << edge.first << "-" << edge.second;
    }
    for (const auto& [edge, count] : directed) {
        ASSERT_EQ(count, 1) << "directed edge " << edge.first << "->" << edge.second;
    }
}

// Vertices the sphere adds for its texture coordinates (seam and pole copies), per level.
constexpr std::array<std::size_t, 6> kSphereCopies = {4, 15, 21, 33, 57, 105};

TEST(Mesh, SphereCountsAndGeometry) {
    for (int level = 0; level <= 5; ++level) {
        SCOPED_TRACE(level);
        const Mesh mesh = make_sphere(level);
        EXPECT_EQ(triangle_count(mesh), 20 * pow4(level));
        EXPECT_EQ(distinct_positions(mesh), 10 * pow4(level) + 2);
        // The positions come first, in subdivision order; the seam and pole copies follow.
        EXPECT_EQ(mesh.vertices.size(), 10 * pow4(level) + 2 + kSphereCopies[level]);
        EXPECT_EQ(distinct_positions(Mesh{{mesh.vertices.begin(),
                                           mesh.vertices.begin() + 10 * pow4(level) + 2},
                                          {}, {}}),
                  10 * pow4(level) + 2);
        check_common(mesh);
        for (const Vertex& v : mesh.vertices) {
            const glm::dvec3 p = glm::dvec3(v.position);
            ASSERT_NEAR(glm::length(p), kSphereRadius, kEps);
            ASSERT_NEAR(glm::length(glm::normalize(p) - glm::dvec3(v.normal)), 0.0, kEps);
        }
    }
}

TEST(Mesh, SphereIsClosed) {
    for (int level = 0; level <= 4; ++level) {
        SCOPED_TRACE(level);
        check_closed(make_sphere(level));
    }
}

TEST(Mesh, CubeCountsAndGeometry) {
    const double h = kCubeHalfExtent;
    for (int level = 0; level <= 4; ++level) {
        SCOPED_TRACE(level);
        const Mesh mesh = make_cube(level);
        const std::size_t n = pow2(level);
        EXPECT_EQ(triangle_count(mesh), 6 * n * n * 2);
        EXPECT_EQ(mesh.vertices.size(), 6 * (n + 1) * (n + 1));
        check_common(mesh);
        for (const Vertex& v : mesh.vertices) {
            const glm::dvec3 p = glm::dvec3(v.position);
            const glm::dvec3 nrm = glm::dvec3(v.normal);
            const double m = std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z)});
            ASSERT_NEAR(m, h, kEps);
            // Flat normal: an axis, and the vertex lies on that face.
            ASSERT_NEAR(std::abs(nrm.x) + std::abs(nrm.y) + std::abs(nrm.z), 1.0, kEps);
            ASSERT_NEAR(glm::dot(p, nrm), h, kEps);
        }
        // Every triangle's three normals agree (flat faces).
        for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
            const glm::vec3 n0 = mesh.vertices[mesh.indices[t]].normal;
            ASSERT_EQ(n0, mesh.vertices[mesh.indices[t + 1]].normal);
            ASSERT_EQ(n0, mesh.vertices[mesh.indices[t + 2]].normal);
        }
    }
}

TEST(Mesh, PlaneCountsAndGeometry) {
    const double h = kPlaneHalfExtent;
    for (int level = 0; level <= 4; ++level) {
        SCOPED_TRACE(level);
        const Mesh mesh = make_plane(level);
        const std::size_t n = pow2(level);
        EXPECT_EQ(triangle_count(mesh), n * n * 2);
        EXPECT_EQ(mesh.vertices.size(), (n + 1) * (n + 1));
        check_common(mesh);
        double max_x = 0.0;
        double max_y = 0.0;
        for (const Vertex& v : mesh.vertices) {
            const glm::dvec3 p = glm::dvec3(v.position);
            ASSERT_EQ(p.z, 0.0);
            ASSERT_LE(std::abs(p.x), h + kEps);
            ASSERT_LE(std::abs(p.y), h + kEps);
            max_x = std::max(max_x, std::abs(p.x));
            max_y = std::max(max_y, std::abs(p.y));
            ASSERT_EQ(v.normal, glm::vec3(0.0f, 0.0f, 1.0f));
        }
        EXPECT_NEAR(max_x, h, kEps);
        EXPECT_NEAR(max_y, h, kEps);
    }
}

TEST(Mesh, TorusCountsAndGeometry) {
    const double big_r = kTorusRingRadius;
    const double small_r = kTorusTubeRadius;
    for (int level = 0; level <= 4; ++level) {
        SCOPED_TRACE(level);
        const Mesh mesh = make_torus(level);
        const std::size_t ring = 6 * pow2(level);
        const std::size_t tube = 3 * pow2(level);
        EXPECT_EQ(triangle_count(mesh), ring * tube * 2);
        EXPECT_EQ(mesh.vertices.size(), (ring + 1) * (tube + 1));  // the seams doubled
        EXPECT_EQ(distinct_positions(mesh), ring * tube);
        check_common(mesh);
        for (const Vertex& v : mesh.vertices) {
            const glm::dvec3 p = glm::dvec3(v.position);
            const double rho = std::sqrt(p.x * p.x + p.y * p.y);
            const double d = rho - big_r;
            ASSERT_NEAR(d * d + p.z * p.z - small_r * small_r, 0.0, kEps);
            const glm::dvec3 centre = big_r * glm::normalize(glm::dvec3{p.x, p.y, 0.0});
            const glm::dvec3 expected = glm::normalize(p - centre);
            ASSERT_NEAR(glm::length(expected - glm::dvec3(v.normal)), 0.0, 1e-5);
        }
    }
}

TEST(Mesh, TorusIsClosed) {
    for (int level = 0; level <= 3; ++level) {
        SCOPED_TRACE(level);
        check_closed(make_torus(level));
    }
}

TEST(Mesh, MakeMeshDispatches) {
    for (int level = 0; level <= 3; ++level) {
        SCOPED_TRACE(level);
        EXPECT_EQ(make_mesh(Shape::Sphere, level).indices, make_sphere(level).indices);
        EXPECT_EQ(make_mesh(Shape::Cube, level).indices, make_cube(level).indices);
        EXPECT_EQ(make_mesh(Shape::Plane, level).indices, make_plane(level).indices);
        EXPECT_EQ(make_mesh(Shape::Torus, level).indices, make_torus(level).indices);
        EXPECT_EQ(make_mesh(Shape::Cube, level).vertices.size(), make_cube(level).vertices.size());
    }
}

TEST(Mesh, LevelIsClamped) {
    EXPECT_EQ(triangle_count(make_mesh(Shape::Sphere, -1)), 20U);
    EXPECT_EQ(triangle_count(make_mesh(Shape::Cube, -5)), 12U);
    EXPECT_EQ(triangle_count(make_mesh(Shape::Plane, -1)), 2U);
    EXPECT_EQ(triangle_count(make_mesh(Shape::Torus, -1)), 6U * 3U * 2U);
    EXPECT_EQ(triangle_count(make_mesh(Shape::Sphere, 8)), 20 * pow4(kMaxTessellation));
    EXPECT_EQ(triangle_count(make_mesh(Shape::Sphere, 99)), 20 * pow4(kMaxTessellation));
    const std::size_t n = pow2(kMaxTessellation);
    EXPECT_EQ(triangle_count(make_mesh(Shape::Plane, 99)), n * n * 2);
    EXPECT_EQ(triangle_count(make_mesh(Shape::Cube, 8)), 6 * n * n * 2);
    EXPECT_EQ(triangle_count(make_mesh(Shape::Torus, 8)), 6 * n * 3 * n * 2);
    EXPECT_EQ(triangle_count(make_sphere(-3)), 20U);
}

// ---------------------------------------------------------------------------------------------
// Texture coordinates.
// ---------------------------------------------------------------------------------------------

double uv_area(const Mesh& mesh, std::size_t t) {
    const glm::dvec2 a{mesh.vertices[mesh.indices[t]].uv};
    const glm::dvec2 b{mesh.vertices[mesh.indices[t + 1]].uv};
    const glm::dvec2 c{mesh.vertices[mesh.indices[t + 2]].uv};
    const glm::dvec2 ab = b - a;
    const glm::dvec2 ac = c - a;
    return ab.x * ac.y - ab.y * ac.x;
}

// Counter-clockwise in texture space too: seen from outside, a texture reads unmirrored.
void check_uv_winding(const Mesh& mesh) {
    for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
        ASSERT_GT(uv_area(mesh, t), 0.0) << "triangle " << t / 3 << " is mirrored or degenerate";
    }
}

void check_uvs_in_unit_square(const Mesh& mesh) {
    for (const Vertex& v : mesh.vertices) {
        ASSERT_TRUE(v.uv.x >= 0.0f && v.uv.x <= 1.0f && v.uv.y >= 0.0f && v.uv.y <= 1.0f)
            << "uv (" << v.uv.x << ", " << v.uv.y << ")";
    }
}

// The largest |delta u| and |delta v| between two corners of one triangle.
glm::dvec2 max_uv_span(const Mesh& mesh) {
    glm::dvec2 span{0.0};
    for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
        for (std::size_t k = 0; k < 3; ++k) {
            const glm::dvec2 a{mesh.vertices[mesh.indices[t + k]].uv};
            const glm::dvec2 b{mesh.vertices[mesh.indices[t + (k + 1) % 3]].uv};
            span = glm::max(span, glm::abs(a - b));
        }
    }
    return span;
}

// Distance between two values on the circle of circumference 1.
double wrapped_distance(double a, double b) {
    const double d = std::abs(a - b) - std::floor(std::abs(a - b));
    return std::min(d, 1.0 - d);
}

double sphere_u(const glm::dvec3& p) {
    return 0.5 + std::atan2(p.x, p.z) / (2.0 * std::numbers::pi);
}

bool on_axis(const Vertex& v) { return v.position.x == 0.0f && v.position.z == 0.0f; }

TEST(MeshUv, SphereIsEquirectangular) {
    for (int level = 0; level <= 5; ++level) {
        SCOPED_TRACE(level);
        const Mesh mesh = make_sphere(level);
        for (const Vertex& v : mesh.vertices) {
            const glm::dvec3 p = glm::dvec3(v.position);
            ASSERT_NEAR(v.uv.y, 0.5 + std::asin(std::clamp(p.y, -1.0, 1.0)) / std::numbers::pi,
                        1e-6);
            ASSERT_GE(v.uv.y, 0.0f);
            ASSERT_LE(v.uv.y, 1.0f);
            // Past 1 only on the copies for triangles the seam cuts through, by less than such
            // a triangle's width (a quarter turn round the level-0 poles).
            ASSERT_GE(v.uv.x, 0.0f);
            ASSERT_LE(v.uv.x, 1.25f);
            if (on_axis(v)) {
                EXPECT_TRUE(v.uv.y == 0.0f || v.uv.y == 1.0f) << v.uv.y;
            } else {
                ASSERT_LT(wrapped_distance(v.uv.x, sphere_u(p)), 1e-6) << "u " << v.uv.x;
            }
        }
    }
}

TEST(MeshUv, SphereHasPolesFromLevelOne) {
    const Mesh icosahedron = make_sphere(0);
    EXPECT_EQ(std::count_if(icosahedron.vertices.begin(), icosahedron.vertices.end(), on_axis), 0);
    for (int level = 1; level <= 4; ++level) {
        SCOPED_TRACE(level);
        const Mesh mesh = make_sphere(level);
        // Each pole vertex sits in one triangle, at the mean u of the other two corners.
        std::size_t pole_corners = 0;
        std::set<std::uint32_t> pole_vertices;
        for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
            for (std::size_t k = 0; k < 3; ++k) {
                const std::uint32_t i = mesh.indices[t + k];
                if (!on_axis(mesh.vertices[i])) continue;
                ++pole_corners;
                pole_vertices.insert(i);
                const double u1 = mesh.vertices[mesh.indices[t + (k + 1) % 3]].uv.x;
                const double u2 = mesh.vertices[mesh.indices[t + (k + 2) % 3]].uv.x;
                ASSERT_NEAR(mesh.vertices[i].uv.x, 0.5 * (u1 + u2), 1e-6);
            }
        }
        EXPECT_EQ(pole_corners, 2U * 6U);  // two poles, six triangles round each
        EXPECT_EQ(pole_vertices.size(), pole_corners);
    }
}

TEST(MeshUv, SphereSeamDoesNotSmear) {
    for (int level = 0; level <= 5; ++level) {
        SCOPED_TRACE(level);
        const Mesh mesh = make_sphere(level);
        // At level 0 the triangles round the poles each span half a turn.
        if (level > 0) {
            EXPECT_LT(max_uv_span(mesh).x, 0.5);
        }
        // A triangle's mean u is the longitude of its centre, so nothing is interpolated
        // across the seam.
        for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
            glm::dvec3 centre{0.0};
            double mean_u = 0.0;
            for (std::size_t k = 0; k < 3; ++k) {
                const Vertex& v = mesh.vertices[mesh.indices[t + k]];
                centre += glm::dvec3(v.position);
                mean_u += v.uv.x / 3.0;
            }
            ASSERT_LT(wrapped_distance(mean_u, sphere_u(centre)), 0.02) << "triangle " << t / 3;
        }
        check_uv_winding(mesh);
    }
}

// Copies differ only in u, by exactly one turn (the seam) or anything (the poles).
TEST(MeshUv, SphereCopiesKeepPositionAndNormal) {
    for (int level = 0; level <= 4; ++level) {
        SCOPED_TRACE(level);
        const Mesh mesh = make_sphere(level);
        std::map<PositionKey, const Vertex*> first;
        std::size_t copies = 0;
        for (const Vertex& v : mesh.vertices) {
            const auto [it, inserted] = first.try_emplace(position_key(v), &v);
            if (inserted) continue;
            ++copies;
            ASSERT_EQ(it->second->normal, v.normal);
            ASSERT_EQ(it->second->uv.y, v.uv.y);
            if (!on_axis(v)) {
                ASSERT_NEAR(std::abs(it->second->uv.x - v.uv.x), 1.0, 1e-6);
            }
        }
        EXPECT_EQ(copies, kSphereCopies[static_cast<std::size_t>(level)]);
    }
}

TEST(MeshUv, CubeFacesSpanTheUnitSquare) {
    const double h = kCubeHalfExtent;
    for (int level = 0; level <= 3; ++level) {
        SCOPED_TRACE(level);
        const Mesh mesh = make_cube(level);
        const float n = static_cast<float>(1 << level);
        check_uvs_in_unit_square(mesh);
        check_uv_winding(mesh);
        std::map<std::tuple<float, float, float>, std::set<std::pair<float, float>>> corners;
        for (const Vertex& v : mesh.vertices) {
            // On the grid: multiples of 1 / 2^level, exactly.
            ASSERT_EQ(v.uv.x * n, std::round(v.uv.x * n));
            ASSERT_EQ(v.uv.y * n, std::round(v.uv.y * n));
            const bool corner_uv =
                (v.uv.x == 0.0f || v.uv.x == 1.0f) && (v.uv.y == 0.0f || v.uv.y == 1.0f);
            const glm::dvec3 p = glm::dvec3(v.position);
            const bool corner_position = std::abs(std::abs(p.x) - h) < kEps &&
                                         std::abs(std::abs(p.y) - h) < kEps &&
                                         std::abs(std::abs(p.z) - h) < kEps;
            ASSERT_EQ(corner_uv, corner_position);
            if (corner_uv) corners[{v.normal.x, v.normal.y, v.normal.z}].insert({v.uv.x, v.uv.y});
        }
        ASSERT_EQ(corners.size(), 6U);
        for (const auto& [normal, uvs] : corners) {
            EXPECT_EQ(uvs, (std::set<std::pair<float, float>>{{0, 0}, {1, 0}, {0, 1}, {1, 1}}));
        }
    }
}

TEST(MeshUv, PlaneSpansTheUnitSquare) {
    const double h = kPlaneHalfExtent;
    for (int level = 0; level <= 3; ++level) {
        SCOPED_TRACE(level);
        const Mesh mesh = make_plane(level);
        check_uvs_in_unit_square(mesh);
        check_uv_winding(mesh);
        std::set<std::pair<float, float>> corners;
        for (const Vertex& v : mesh.vertices) {
            const glm::dvec3 p = glm::dvec3(v.position);
            ASSERT_NEAR(v.uv.x, 0.5 + 0.5 * p.x / h, 1e-6);
            ASSERT_NEAR(v.uv.y, 0.5 + 0.5 * p.y / h, 1e-6);
            if (std::abs(std::abs(p.x) - h) < kEps && std::abs(std::abs(p.y) - h) < kEps) {
                corners.insert({v.uv.x, v.uv.y});
            }
        }
        EXPECT_EQ(corners, (std::set<std::pair<float, float>>{{0, 0}, {1, 0}, {0, 1}, {1, 1}}));
        EXPECT_EQ(mesh.vertices.front().uv, glm::vec2(0.0f, 0.0f));
        EXPECT_EQ(mesh.vertices.back().uv, glm::vec2(1.0f, 1.0f));
    }
}

TEST(MeshUv, TorusWrapsOnceEachWayWithDoubledSeams) {
    const double two_pi = 2.0 * std::numbers::pi;
    for (int level = 0; level <= 4; ++level) {
        SCOPED_TRACE(level);
        const Mesh mesh = make_torus(level);
        check_uvs_in_unit_square(mesh);
        check_uv_winding(mesh);
        const glm::dvec2 span = max_uv_span(mesh);
        EXPECT_LT(span.x, 0.5);
        EXPECT_LT(span.y, 0.5);
        for (const Vertex& v : mesh.vertices) {
            const glm::dvec3 p = glm::dvec3(v.position);
            const double rho = std::sqrt(p.x * p.x + p.y * p.y);
            ASSERT_LT(wrapped_distance(v.uv.x, std::atan2(p.y, p.x) / two_pi), 1e-6);
            ASSERT_LT(wrapped_distance(v.uv.y, std::atan2(p.z, rho - kTorusRingRadius) / two_pi),
                      1e-6);
        }
        // The copies along the seams: same position and normal, u or v (or both) one apart.
        std::map<PositionKey, const Vertex*> first;
        for (const Vertex& v : mesh.vertices) {
            const auto [it, inserted] = first.try_emplace(position_key(v), &v);
            if (inserted) continue;
            ASSERT_EQ(it->second->normal, v.normal);
            const glm::vec2 d = glm::abs(it->second->uv - v.uv);
            ASSERT_TRUE((d.x == 0.0f || d.x == 1.0f) && (d.y == 0.0f || d.y == 1.0f));
        }
    }
}

TEST(MeshUv, MakeMeshKeepsUvs) {
    for (const Shape shape : {Shape::Sphere, Shape::Cube, Shape::Plane, Shape::Torus}) {
        const Mesh a = make_mesh(shape, 2);
        const Mesh b = shape == Shape::Sphere ? make_sphere(2)
                       : shape == Shape::Cube ? make_cube(2)
                       : shape == Shape::Plane ? make_plane(2)
                                               : make_torus(2);
        ASSERT_EQ(a.vertices.size(), b.vertices.size());
        for (std::size_t i = 0; i < a.vertices.size(); ++i) {
            ASSERT_EQ(a.vertices[i].uv, b.vertices[i].uv);
        }
    }
}

}  // namespace
}  // namespace phonglab

namespace phonglab {
namespace {

// measure_normal_spread: the widest corner-normal angle of a triangle, the widest face-to-corner
// angle, the longest edge, triangles of no area left out.
TEST(NormalSpread, IsTheWidestAnglesAndEdgeOfTheTrianglesWithArea) {
    const NormalSpread cube = measure_normal_spread(make_cube(0));
    EXPECT_EQ(cube.triangles, 12u);
    EXPECT_NEAR(cube.corner_spread, 0.0, 1e-7) << "the cube's corners have their face's normal";
    EXPECT_NEAR(cube.face_offset, 0.0, 1e-7);

    Mesh tilted;
    const float a = 0.3f;  // corner 1's normal tilted by 0.3 rad about y, corner 2's by 0.1 about x
    tilted.vertices = {{{0, 0, 0}, {0, 0, 1}, {0, 0}},
                       {{1, 0, 0}, {std::sin(a), 0, std::cos(a)}, {0, 0}},
                       {{0, 2, 0}, {0, -std::sin(0.1f), std::cos(0.1f)}, {0, 0}},
                       {{5, 5, 5}, {0, 0, 1}, {0, 0}}};
    tilted.indices = {0, 1, 2, 0, 0, 3};  // the second triangle has no area
    const NormalSpread s = measure_normal_spread(tilted);
    EXPECT_EQ(s.triangles, 1u);
    // Corner 1 against corner 2: cos = -sin(0.3) * 0 + ... = cos(0.3) cos(0.1).
    EXPECT_NEAR(s.corner_spread, std::acos(std::cos(0.3) * std::cos(0.1)), 1e-6);
    EXPECT_NEAR(s.face_offset, 0.3, 1e-6);
    EXPECT_NEAR(s.longest_edge, std::sqrt(5.0), 1e-6);

    const CustomMesh custom = make_custom_mesh("tilted", tilted);
    ASSERT_TRUE(custom.spread.has_value());
    EXPECT_EQ(custom.spread->triangles, 1u);
}

}  // namespace
}  // namespace phonglab

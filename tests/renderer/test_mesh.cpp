#include "renderer/mesh.hpp"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <map>
#include <utility>

namespace phonglab {
namespace {

constexpr double kEps = 1e-6;

glm::dvec3 to_d(const glm::vec3& v) { return glm::dvec3{v}; }

std::size_t pow4(int level) { return std::size_t{1} << (2 * level); }
std::size_t pow2(int level) { return std::size_t{1} << level; }

std::size_t triangle_count(const Mesh& mesh) { return mesh.indices.size() / 3; }

// Index range, unit normals and outward (counter-clockwise) winding, for any shape.
void check_common(const Mesh& mesh) {
    ASSERT_FALSE(mesh.vertices.empty());
    ASSERT_EQ(mesh.indices.size() % 3, 0U);
    for (const std::uint32_t i : mesh.indices) ASSERT_LT(i, mesh.vertices.size());

    for (const Vertex& v : mesh.vertices) {
        ASSERT_NEAR(glm::length(to_d(v.normal)), 1.0, kEps);
    }

    for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
        const Vertex& a = mesh.vertices[mesh.indices[t]];
        const Vertex& b = mesh.vertices[mesh.indices[t + 1]];
        const Vertex& c = mesh.vertices[mesh.indices[t + 2]];
        const glm::dvec3 face = glm::cross(to_d(b.position) - to_d(a.position),
                                           to_d(c.position) - to_d(a.position));
        const glm::dvec3 normal = to_d(a.normal) + to_d(b.normal) + to_d(c.normal);
        ASSERT_GT(glm::dot(face, normal), 0.0) << "triangle " << t / 3 << " winds inwards";
    }
}

// Every undirected edge used by exactly two triangles, and each directed edge exactly once
// (consistent orientation).
void check_closed(const Mesh& mesh) {
    std::map<std::pair<std::uint32_t, std::uint32_t>, int> undirected;
    std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
    for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
        for (std::size_t k = 0; k < 3; ++k) {
            const std::uint32_t a = mesh.indices[t + k];
            const std::uint32_t b = mesh.indices[t + (k + 1) % 3];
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

TEST(Mesh, SphereCountsAndGeometry) {
    for (int level = 0; level <= 5; ++level) {
        SCOPED_TRACE(level);
        const Mesh mesh = make_sphere(level);
        EXPECT_EQ(triangle_count(mesh), 20 * pow4(level));
        EXPECT_EQ(mesh.vertices.size(), 10 * pow4(level) + 2);
        check_common(mesh);
        for (const Vertex& v : mesh.vertices) {
            const glm::dvec3 p = to_d(v.position);
            ASSERT_NEAR(glm::length(p), kSphereRadius, kEps);
            ASSERT_NEAR(glm::length(glm::normalize(p) - to_d(v.normal)), 0.0, kEps);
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
            const glm::dvec3 p = to_d(v.position);
            const glm::dvec3 nrm = to_d(v.normal);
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
            const glm::dvec3 p = to_d(v.position);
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
        check_common(mesh);
        for (const Vertex& v : mesh.vertices) {
            const glm::dvec3 p = to_d(v.position);
            const double rho = std::sqrt(p.x * p.x + p.y * p.y);
            const double d = rho - big_r;
            ASSERT_NEAR(d * d + p.z * p.z - small_r * small_r, 0.0, kEps);
            const glm::dvec3 centre = big_r * glm::normalize(glm::dvec3{p.x, p.y, 0.0});
            const glm::dvec3 expected = glm::normalize(p - centre);
            ASSERT_NEAR(glm::length(expected - to_d(v.normal)), 0.0, 1e-5);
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

}  // namespace
}  // namespace phonglab

#include "core/geometry/mesh_teapot.hpp"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace phonglab {
namespace {

struct Counts {
    int level;
    int segments;
    std::size_t vertices;
    std::size_t triangles;
};

// 32 * (s + 1)^2 vertices, 64 * s^2 - 8 * s triangles (8 patches with a collapsed edge).
constexpr Counts kCounts[] = {
    {0, 2, 288, 240},
    {1, 4, 800, 992},
    {2, 8, 2592, 4032},
    {3, 16, 9248, 16256},
};

const Vertex& max_by(const Mesh& mesh, double (*key)(const Vertex&)) {
    return *std::max_element(mesh.vertices.begin(), mesh.vertices.end(),
                             [key](const Vertex& a, const Vertex& b) { return key(a) < key(b); });
}

TEST(Teapot, SegmentsAndClamping) {
    EXPECT_EQ(teapot_segments(0), 2);
    EXPECT_EQ(teapot_segments(3), 16);
    EXPECT_EQ(teapot_segments(-5), 2);
    EXPECT_EQ(teapot_segments(kMaxTessellation), 256);
    EXPECT_EQ(teapot_segments(99), 256);
    const Mesh clamped = make_teapot(-1);
    EXPECT_EQ(clamped.vertices.size(), 288U);
    EXPECT_EQ(clamped.indices.size(), 3U * 240U);
}

TEST(Teapot, Counts) {
    for (const Counts& c : kCounts) {
        SCOPED_TRACE(c.level);
        const Mesh mesh = make_teapot(c.level);
        EXPECT_EQ(teapot_segments(c.level), c.segments);
        EXPECT_EQ(mesh.vertices.size(), c.vertices);
        EXPECT_EQ(mesh.indices.size(), 3 * c.triangles);
        for (const std::uint32_t i : mesh.indices) ASSERT_LT(i, mesh.vertices.size());
    }
}

TEST(Teapot, NormalsAreFiniteAndUnit) {
    for (const Counts& c : kCounts) {
        SCOPED_TRACE(c.level);
        const Mesh mesh = make_teapot(c.level);
        for (const Vertex& v : mesh.vertices) {
            ASSERT_TRUE(std::isfinite(v.normal.x) && std::isfinite(v.normal.y) &&
                        std::isfinite(v.normal.z));
            ASSERT_TRUE(std::isfinite(v.position.x) && std::isfinite(v.position.y) &&
                        std::isfinite(v.position.z));
            ASSERT_NEAR(glm::length(glm::dvec3(v.normal)), 1.0, 1e-6);
        }
    }
}

// Every triangle has non-zero area and winds counter-clockwise around its vertex normals
// (the same criterion as the built-in shapes' test), and for nearly all no vertex normal
// faces away from the triangle.
TEST(Teapot, WindingAgreesWithNormals) {
    for (const Counts& c : kCounts) {
        SCOPED_TRACE(c.level);
        const Mesh mesh = make_teapot(c.level);
        std::size_t rough = 0;
        for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
            const Vertex& a = mesh.vertices[mesh.indices[t]];
            const Vertex& b = mesh.vertices[mesh.indices[t + 1]];
            const Vertex& d = mesh.vertices[mesh.indices[t + 2]];
            const glm::dvec3 face = glm::cross(glm::dvec3(b.position) - glm::dvec3(a.position),
                                               glm::dvec3(d.position) - glm::dvec3(a.position));
            ASSERT_GT(glm::length(face), 0.0) << "zero-area triangle " << t / 3;
            const glm::dvec3 normal = glm::dvec3(a.normal) + glm::dvec3(b.normal) + glm::dvec3(d.normal);
            ASSERT_GT(glm::dot(face, normal), 0.0) << "triangle " << t / 3 << " winds inwards";
            const glm::dvec3 f = glm::normalize(face);
            for (const Vertex* v : {&a, &b, &d}) {
                if (glm::dot(f, glm::dvec3(v->normal)) < 0.0) {
                    ++rough;
                    break;
                }
            }
        }
        // Levels 0 and 1 have a few triangles across the spout's lip and the knob, where the
        // surface turns a lot within one quad (16 of 240 and 4 of 992 at the time of writing).
        const std::size_t triangles = mesh.indices.size() / 3;
        EXPECT_LE(rough, c.level == 0 ? triangles / 10 : c.level == 1 ? triangles / 100 : 0U);
    }
}

TEST(Teapot, FitsTheUnitSphere) {
    for (const Counts& c : kCounts) {
        SCOPED_TRACE(c.level);
        const Mesh mesh = make_teapot(c.level);
        double radius = 0.0;
        glm::dvec3 lo{1e9};
        glm::dvec3 hi{-1e9};
        for (const Vertex& v : mesh.vertices) {
            radius = std::max(radius, glm::length(glm::dvec3(v.position)));
            lo = glm::min(lo, glm::dvec3(v.position));
            hi = glm::max(hi, glm::dvec3(v.position));
        }
        EXPECT_LE(radius, 1.0 + 1e-6);
        EXPECT_GT(radius, 0.95);
        // Centred: the bounding box is (nearly: it is measured on the finest level) symmetric.
        EXPECT_NEAR(lo.y, -hi.y, 1e-3);
        EXPECT_NEAR(lo.z, -hi.z, 1e-6);
        EXPECT_NEAR(lo.x, -hi.x, 5e-3);
    }
}

TEST(Teapot, SpoutTowardsPlusXHandleTowardsMinusX) {
    const Mesh mesh = make_teapot(3);
    const auto y_key = [](const Vertex& v) { return static_cast<double>(v.position.y); };
    const double top = y_key(max_by(mesh, y_key));
    const double bottom = y_key(max_by(mesh, [](const Vertex& v) {
        return -static_cast<double>(v.position.y);
    }));
    const double third = (top - bottom) / 3.0;

    // The spout's tip is the farthest point along +x, in the mirror plane, high up (the tip is
    // at 2.4 of the 3.15 units of the data's height: the upper third).
    const Vertex& spout = max_by(mesh, [](const Vertex& v) { return static_cast<double>(v.position.x); });
    EXPECT_GT(spout.position.x, 0.9);
    EXPECT_NEAR(spout.position.z, 0.0, 1e-3);
    EXPECT_GT(spout.position.y, bottom + 2.0 * third);

    // The handle's outermost point is along -x, in the middle third of the height.
    const Vertex& handle =
        max_by(mesh, [](const Vertex& v) { return -static_cast<double>(v.position.x); });
    EXPECT_LT(handle.position.x, -0.9);
    EXPECT_NEAR(handle.position.z, 0.0, 1e-3);
    EXPECT_GT(handle.position.y, bottom + third);
    EXPECT_LT(handle.position.y, top - third);
    EXPECT_LT(handle.normal.x, -0.9);  // facing away from the body

    // The body is wider across z than the pot is tall, but less than the spout-to-handle span.
    const Vertex& side = max_by(mesh, [](const Vertex& v) { return static_cast<double>(v.position.z); });
    EXPECT_LT(side.position.z, 0.9 * spout.position.x);
    EXPECT_GT(side.normal.z, 0.9);
}

TEST(Teapot, LidUpBottomDown) {
    for (const Counts& c : kCounts) {
        SCOPED_TRACE(c.level);
        const Mesh mesh = make_teapot(c.level);
        const auto y_key = [](const Vertex& v) { return static_cast<double>(v.position.y); };
        const Vertex& lid = max_by(mesh, y_key);
        // The knob's apex is on the teapot's axis, which the bounding box centring puts a
        // little off x = 0 (the spout reaches farther out than the handle).
        EXPECT_NEAR(lid.position.x, 0.0, 0.1);
        EXPECT_NEAR(lid.position.z, 0.0, 1e-6);
        const Vertex& base = max_by(mesh, [](const Vertex& v) { return -static_cast<double>(v.position.y); });
        EXPECT_NEAR(base.position.x, lid.position.x, 1e-5);
        EXPECT_NEAR(base.position.z, 0.0, 1e-6);

        // Every vertex at the two poles (where the patch derivatives vanish) has the axis as
        // its normal, pointing out.
        std::size_t apex = 0;
        std::size_t centre = 0;
        for (const Vertex& v : mesh.vertices) {
            if (v.position.y > lid.position.y - 1e-6f) {
                ++apex;
                EXPECT_GT(v.normal.y, 0.999f);
            }
            if (v.position.y < base.position.y + 1e-6f &&
                std::abs(v.position.x - base.position.x) < 1e-5f && std::abs(v.position.z) < 1e-5f) {
                ++centre;
                EXPECT_LT(v.normal.y, -0.999f);
            }
        }
        const auto ring = static_cast<std::size_t>(4 * (teapot_segments(c.level) + 1));
        EXPECT_EQ(apex, ring);    // 4 patches meet at the apex, each with a whole collapsed edge
        EXPECT_EQ(centre, ring);  // likewise at the bottom's centre
    }
}

// For every vertex (x, y, z) there is one at (x, y, -z) with the mirrored normal.
TEST(Teapot, SymmetricAboutTheXYPlane) {
    for (const Counts& c : kCounts) {
        SCOPED_TRACE(c.level);
        const Mesh mesh = make_teapot(c.level);
        std::vector<Vertex> sorted = mesh.vertices;
        std::sort(sorted.begin(), sorted.end(),
                  [](const Vertex& a, const Vertex& b) { return a.position.x < b.position.x; });
        constexpr float kTolerance = 1e-5f;
        for (const Vertex& v : mesh.vertices) {
            const glm::vec3 mirror{v.position.x, v.position.y, -v.position.z};
            const glm::vec3 mirror_normal{v.normal.x, v.normal.y, -v.normal.z};
            auto it = std::lower_bound(
                sorted.begin(), sorted.end(), mirror.x - kTolerance,
                [](const Vertex& a, float x) { return a.position.x < x; });
            bool found = false;
            for (; it != sorted.end() && it->position.x <= mirror.x + kTolerance; ++it) {
                if (glm::length(it->position - mirror) < kTolerance &&
                    glm::length(it->normal - mirror_normal) < 1e-3f) {
                    found = true;
                    break;
                }
            }
            ASSERT_TRUE(found) << "no mirror image of (" << v.position.x << ", " << v.position.y
                               << ", " << v.position.z << ")";
        }
    }
}

// Outward normals, checked without knowing the shape: from each vertex cast a ray along its
// normal and one against it. A vertex where only the ray against the normal escapes the
// teapot has an inward normal; where only the ray along it escapes, an outward one.
bool ray_hits(const glm::dvec3& origin, const glm::dvec3& dir, const glm::dvec3& a,
              const glm::dvec3& b, const glm::dvec3& c) {
    const glm::dvec3 e1 = b - a;
    const glm::dvec3 e2 = c - a;
    const glm::dvec3 p = glm::cross(dir, e2);
    const double det = glm::dot(e1, p);
    if (std::abs(det) < 1e-15) return false;
    const double inv = 1.0 / det;
    const glm::dvec3 s = origin - a;
    const double u = glm::dot(s, p) * inv;
    if (u < 0.0 || u > 1.0) return false;
    const glm::dvec3 q = glm::cross(s, e1);
    const double v = glm::dot(dir, q) * inv;
    if (v < 0.0 || u + v > 1.0) return false;
    return glm::dot(e2, q) * inv > 1e-4;
}

TEST(Teapot, NormalsPointOutwards) {
    const Mesh mesh = make_teapot(1);
    const auto escapes = [&mesh](const glm::dvec3& origin, const glm::dvec3& dir) {
        for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
            if (ray_hits(origin, dir, glm::dvec3(mesh.vertices[mesh.indices[t]].position),
                         glm::dvec3(mesh.vertices[mesh.indices[t + 1]].position),
                         glm::dvec3(mesh.vertices[mesh.indices[t + 2]].position))) {
                return false;
            }
        }
        return true;
    };
    std::size_t outward = 0;
    std::size_t inward = 0;
    for (const Vertex& v : mesh.vertices) {
        const glm::dvec3 p = glm::dvec3(v.position);
        const glm::dvec3 n = glm::dvec3(v.normal);
        const bool out = escapes(p + 1e-3 * n, n);
        const bool in = escapes(p - 1e-3 * n, -n);
        if (out && !in) ++outward;
        if (in && !out) ++inward;
    }
    EXPECT_EQ(inward, 0U);
    EXPECT_GT(outward, mesh.vertices.size() * 3 / 4);
}

// Vertex (i, j) of every patch has texture coordinates (i, j) / segments, exactly, and every
// triangle winds counter-clockwise in texture space as it does seen from outside, so a
// texture reads unmirrored on every patch.
TEST(Teapot, UvsAreThePatchParameters) {
    for (const Counts& c : kCounts) {
        SCOPED_TRACE(c.level);
        const Mesh mesh = make_teapot(c.level);
        const auto row = static_cast<std::size_t>(c.segments + 1);
        const auto segments = static_cast<double>(c.segments);
        ASSERT_EQ(mesh.vertices.size(), static_cast<std::size_t>(kTeapotPatchCount) * row * row);
        for (std::size_t k = 0; k < mesh.vertices.size(); ++k) {
            const std::size_t i = (k % (row * row)) / row;
            const std::size_t j = k % row;
            ASSERT_EQ(mesh.vertices[k].uv,
                      glm::vec2(static_cast<double>(i) / segments,
                                static_cast<double>(j) / segments))
                << "vertex " << k;
        }
        for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
            const glm::dvec2 a{mesh.vertices[mesh.indices[t]].uv};
            const glm::dvec2 b{mesh.vertices[mesh.indices[t + 1]].uv};
            const glm::dvec2 d{mesh.vertices[mesh.indices[t + 2]].uv};
            const double area = (b.x - a.x) * (d.y - a.y) - (b.y - a.y) * (d.x - a.x);
            ASSERT_GT(area, 0.0) << "triangle " << t / 3;
            // Each triangle stays inside one patch.
            ASSERT_EQ(mesh.indices[t] / (row * row), mesh.indices[t + 1] / (row * row));
            ASSERT_EQ(mesh.indices[t] / (row * row), mesh.indices[t + 2] / (row * row));
        }
    }
}

TEST(Teapot, PatchOfAVertexAndTheSceneLevels) {
    // make_mesh's tessellation t draws make_teapot(max(t - 2, 0)); a vertex's patch is its block.
    EXPECT_EQ(teapot_level(0), 0);
    EXPECT_EQ(teapot_level(2), 0);
    EXPECT_EQ(teapot_level(7), 5);
    for (const Counts& c : kCounts) {
        const auto row = static_cast<std::uint32_t>(c.segments + 1);
        EXPECT_EQ(teapot_patch_of(c.level, 0), 0);
        EXPECT_EQ(teapot_patch_of(c.level, row * row - 1), 0);
        EXPECT_EQ(teapot_patch_of(c.level, row * row), 1);
        EXPECT_EQ(teapot_patch_of(c.level, std::uint32_t(c.vertices - 1)), kTeapotPatchCount - 1);
    }
}

TEST(Teapot, SurfaceTangentsAndControlPointsAgreeWithThePoint) {
    for (int patch = 0; patch < kTeapotPatchCount; ++patch) {
        for (const auto& [u, v] : {std::pair(0.3, 0.6), std::pair(0.9, 0.1), std::pair(0.5, 0.5)}) {
            SCOPED_TRACE(patch);
            const TeapotSurface s = teapot_surface(patch, u, v);
            EXPECT_LT(glm::length(s.point - teapot_point(patch, u, v)), 1e-14);
            // Central differences (error ~h^2 times the third derivative).
            const double h = 1e-5;
            const glm::dvec3 du = (teapot_point(patch, u + h, v) - teapot_point(patch, u - h, v)) / (2 * h);
            const glm::dvec3 dv = (teapot_point(patch, u, v + h) - teapot_point(patch, u, v - h)) / (2 * h);
            EXPECT_LT(glm::length(s.du - du), 1e-7);
            EXPECT_LT(glm::length(s.dv - dv), 1e-7);
            // The control points' Bernstein sum is the same point.
            const auto points = teapot_control_points(patch);
            const auto b = [](int i, double t) {
                const double c[4] = {1, 3, 3, 1};
                return c[i] * std::pow(t, i) * std::pow(1 - t, 3 - i);
            };
            glm::dvec3 sum(0.0);
            for (int i = 0; i < 4; ++i)
                for (int j = 0; j < 4; ++j) sum += b(i, u) * b(j, v) * points[std::size_t(4 * i + j)];
            EXPECT_LT(glm::length(sum - s.point), 1e-14);
            // The outward normal is the tangents' cross product.
            if (glm::length(glm::cross(s.du, s.dv)) > 1e-6) {
                EXPECT_GT(glm::dot(glm::normalize(glm::cross(s.du, s.dv)), teapot_normal(patch, u, v)), 1 - 1e-12);
            }
        }
    }
}

TEST(Teapot, RefiningATrianglesHitLandsOnThePatchAlongTheRay) {
    // Rays from an eye through points of level 3's triangles (one in every 7), refined from the
    // triangle's t and parameters: the point is on the patch and on the ray to 1e-12, its
    // parameters near the start, and the normal there differs from the interpolated one.
    const Mesh mesh = make_teapot(3);
    const glm::dvec3 eye(0.4, 1.1, 3.0);
    int refined = 0, tried = 0;
    double moved = 0;
    for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 21) {
        const Vertex& a = mesh.vertices[mesh.indices[t]];
        const Vertex& b = mesh.vertices[mesh.indices[t + 1]];
        const Vertex& c = mesh.vertices[mesh.indices[t + 2]];
        const glm::dvec3 p = (glm::dvec3(a.position) + glm::dvec3(b.position) + glm::dvec3(c.position)) / 3.0;
        const glm::dvec2 uv = (glm::dvec2(a.uv) + glm::dvec2(b.uv) + glm::dvec2(c.uv)) / 3.0;
        const glm::dvec3 direction = p - eye;  // t = 1 at the triangle's point
        const int patch = teapot_patch_of(3, mesh.indices[t]);
        const glm::dvec3 face = glm::cross(glm::dvec3(b.position - a.position), glm::dvec3(c.position - a.position));
        if (std::abs(glm::dot(glm::normalize(face), glm::normalize(direction))) < 0.2) continue;  // grazing
        ++tried;
        const auto hit = refine_teapot_hit(patch, eye, direction, glm::dvec3(uv, 1.0), kTeapotRefineIterations, 0);
        if (!hit) continue;
        ++refined;
        const glm::dvec3 x = hit->x;
        EXPECT_EQ(hit->patch, patch);  // (no crossing asked for)
        const glm::dvec3 on_ray = eye + x.z * direction;
        EXPECT_LT(glm::length(on_ray - teapot_surface(patch, x.x, x.y).point), 1e-12) << "triangle " << t / 3;
        EXPECT_LT(std::abs(x.x - uv.x) + std::abs(x.y - uv.y), 0.05) << "triangle " << t / 3;
        EXPECT_NEAR(x.z, 1.0, 0.05);
        moved = std::max(moved, glm::length(on_ray - p));
    }
    ASSERT_GT(tried, 100);
    EXPECT_GE(refined, tried * 95 / 100) << refined << " of " << tried;
    EXPECT_GT(moved, 1e-3);  // level 3's triangles lie that far off the surface
}

TEST(Teapot, RefiningGivesUpOnARayAlongTheSurface) {
    // A ray in the tangent plane (parallel to the surface at the start) has no Newton step.
    const TeapotSurface s = teapot_surface(5, 0.5, 0.5);
    const glm::dvec3 origin = s.point - s.du;
    EXPECT_FALSE(refine_teapot_hit(5, origin, s.du, glm::dvec3(0.5, 0.5, 1.0), kTeapotRefineIterations, kTeapotRefineIterations));
    // A start far from where the ray meets the patch takes a step larger than kTeapotRefineStep.
    const glm::dvec3 normal = glm::normalize(glm::cross(s.du, s.dv));
    EXPECT_TRUE(refine_teapot_hit(5, s.point + normal, -normal, glm::dvec3(0.5, 0.5, 1.0), kTeapotRefineIterations, kTeapotRefineIterations));
    EXPECT_FALSE(refine_teapot_hit(5, s.point + normal, -normal, glm::dvec3(0.05, 0.95, 1.0), kTeapotRefineIterations, kTeapotRefineIterations));
}

// Patch parameters `depth` inside edge `edge` (0: v = 0, 1: u = 1, 2: v = 1, 3: u = 0), at
// `along` on it.
glm::dvec2 inside_edge(int edge, double along, double depth) {
    return edge == 0 ? glm::dvec2(along, depth) : edge == 1 ? glm::dvec2(1.0 - depth, along)
         : edge == 2 ? glm::dvec2(along, 1.0 - depth) : glm::dvec2(depth, along);
}

TEST(Teapot, SharedEdgesAreNeighboursBothWays) {
    // Each patch edge that another patch shares names it, and it names this one back, along the
    // same points; the poles (the knob's top, the bottom's centre) have none.
    int shared = 0;
    for (int patch = 0; patch < kTeapotPatchCount; ++patch) {
        for (int edge = 0; edge < 4; ++edge) {
            const auto n = teapot_neighbour(patch, edge);
            if (!n) continue;
            ++shared;
            const auto back = teapot_neighbour(n->patch, n->edge);
            ASSERT_TRUE(back) << patch << " " << edge;
            EXPECT_EQ(back->patch, patch);
            EXPECT_EQ(back->edge, edge);
            EXPECT_EQ(back->reversed, n->reversed);
            for (const double s : {0.0, 0.3, 1.0}) {
                const glm::dvec2 mine = inside_edge(edge, s, 0.0);
                const glm::dvec2 theirs = inside_edge(n->edge, n->reversed ? 1.0 - s : s, 0.0);
                EXPECT_LT(glm::length(teapot_surface(patch, mine.x, mine.y).point -
                                      teapot_surface(n->patch, theirs.x, theirs.y).point), 1e-12);
            }
        }
    }
    // (32 patches, 128 edges: the poles and the open ends share none.)
    EXPECT_GT(shared, 80);
    EXPECT_LT(shared, 128);
    const auto codes = teapot_neighbour_codes();
    for (int i = 0; i < 4 * kTeapotPatchCount; ++i) {
        const auto n = teapot_neighbour(i / 4, i % 4);
        EXPECT_EQ(codes[std::size_t(i)], n ? n->patch * 8 + n->edge * 2 + (n->reversed ? 1 : 0) : -1);
    }
}

TEST(Teapot, ARayPastItsPatchsEdgeCrossesToTheNeighbour) {
    // A ray aimed at a point just inside patch q's shared edge, started from the other patch's
    // parameters just inside that edge: without crossing it ends on the extension (past the
    // edge, within the slack); crossing, it lands on q where it truly meets the surface.
    int tried = 0;
    for (int patch = 0; patch < kTeapotPatchCount; ++patch) {
        for (int edge = 0; edge < 4; ++edge) {
            const auto n = teapot_neighbour(patch, edge);
            if (!n) continue;
            const double along = 0.37, depth = 0.004;
            const double theirs = n->reversed ? 1.0 - along : along;
            const glm::dvec2 target = inside_edge(n->edge, theirs, depth);
            const TeapotSurface s = teapot_surface(n->patch, target.x, target.y);
            const glm::dvec3 normal = glm::normalize(glm::cross(s.du, s.dv));
            const glm::dvec3 eye = s.point + 2.0 * normal;  // straight down onto it
            const glm::dvec2 start = inside_edge(edge, along, 0.001);
            const auto stay = refine_teapot_hit(patch, eye, -normal, glm::dvec3(start, 2.0), kTeapotRefineIterations, 0);
            const auto cross = refine_teapot_hit(patch, eye, -normal, glm::dvec3(start, 2.0), kTeapotRefineIterations,
                                                 kTeapotRefineIterations);
            if (!stay || !cross) continue;  // (a start too far off for Newton's steps)
            ++tried;
            EXPECT_EQ(stay->patch, patch);
            EXPECT_EQ(cross->patch, n->patch) << patch << " " << edge;
            EXPECT_LT(std::abs(cross->x.x - target.x) + std::abs(cross->x.y - target.y), 1e-9) << patch << " " << edge;
            EXPECT_NEAR(cross->x.z, 2.0, 1e-9);
        }
    }
    EXPECT_GT(tried, 60);
}

TEST(Teapot, TheEdgeQuadsTrianglesComeLast) {
    // From teapot_border_first_index on, exactly the triangles with a corner on their patch's
    // edge (the exact teapot's crossing program draws those).
    for (const int level : {0, 1, 3}) {
        SCOPED_TRACE(level);
        const Mesh mesh = make_teapot(level);
        const std::size_t border = teapot_border_first_index(level);
        ASSERT_LE(border, mesh.indices.size());
        ASSERT_EQ(border % 3, 0u);
        for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
            const bool on = teapot_vertex_on_border(level, mesh.indices[t]) || teapot_vertex_on_border(level, mesh.indices[t + 1]) ||
                            teapot_vertex_on_border(level, mesh.indices[t + 2]);
            EXPECT_EQ(on, t >= border) << "triangle " << t / 3;
        }
    }
}

}  // namespace
}  // namespace phonglab

#include "renderer/mesh_obj.hpp"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <utility>
#include <vector>
#include <chrono>
#include <optional>
#include <thread>

#ifndef PHONGLAB_SOURCE_DIR
#error "PHONGLAB_SOURCE_DIR must name the source tree (the build defines it)"
#endif

namespace phonglab {
namespace {

std::filesystem::path fixture(const std::string& name) {
    return std::filesystem::path{PHONGLAB_SOURCE_DIR} / "tests" / "renderer" / "fixtures" / name;
}

glm::dvec3 to_d(const glm::vec3& v) { return glm::dvec3{v}; }

bool starts_with(const std::string& text, const std::string& prefix) {
    return text.rfind(prefix, 0) == 0;
}

double max_radius(const Mesh& mesh) {
    double radius = 0.0;
    for (const Vertex& v : mesh.vertices) radius = std::max(radius, glm::length(to_d(v.position)));
    return radius;
}

// Index range, finite unit normals, and every triangle counter-clockwise around its normals.
void check_mesh(const Mesh& mesh) {
    ASSERT_FALSE(mesh.vertices.empty());
    ASSERT_EQ(mesh.indices.size() % 3, 0U);
    for (const std::uint32_t i : mesh.indices) ASSERT_LT(i, mesh.vertices.size());
    for (const Vertex& v : mesh.vertices) {
        ASSERT_TRUE(std::isfinite(v.normal.x) && std::isfinite(v.normal.y) &&
                    std::isfinite(v.normal.z));
        ASSERT_NEAR(glm::length(to_d(v.normal)), 1.0, 1e-6);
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

ObjLoadResult load_ok(const std::string& name, bool normalize = true) {
    ObjLoadResult result = load_obj(fixture(name), normalize);
    EXPECT_TRUE(result.mesh.has_value()) << result.error;
    EXPECT_TRUE(result.error.empty()) << result.error;
    return result;
}

void expect_error(const std::string& name, const std::string& what) {
    const std::filesystem::path path = fixture(name);
    const ObjLoadResult result = load_obj(path);
    EXPECT_FALSE(result.mesh.has_value());
    EXPECT_TRUE(starts_with(result.error, path.string() + ":")) << result.error;
    EXPECT_NE(result.error.find(what), std::string::npos) << result.error;
}

TEST(LoadObj, CubeWithNormals) {
    const ObjLoadResult result = load_ok("cube.obj");
    ASSERT_TRUE(result.mesh);
    const Mesh& mesh = *result.mesh;
    EXPECT_TRUE(result.warnings.empty());
    EXPECT_EQ(mesh.indices.size(), 3U * 12U);
    EXPECT_EQ(mesh.vertices.size(), 24U);  // 8 corners x 3 face normals each
    check_mesh(mesh);
    EXPECT_NEAR(max_radius(mesh), 1.0, 1e-6);
    // Centred at the origin: corners at +-1/sqrt(3), normals the file's axis normals.
    const double h = 1.0 / std::sqrt(3.0);
    for (const Vertex& v : mesh.vertices) {
        for (int k = 0; k < 3; ++k) EXPECT_NEAR(std::abs(v.position[k]), h, 1e-6);
        const glm::dvec3 n = to_d(v.normal);
        EXPECT_NEAR(std::abs(n.x) + std::abs(n.y) + std::abs(n.z), 1.0, 1e-6);
        EXPECT_NEAR(glm::dot(n, to_d(v.position)), h, 1e-6);  // on its face, pointing out
    }
}

TEST(LoadObj, CubeWithoutNormalisationKeepsFileCoordinates) {
    const ObjLoadResult result = load_ok("cube.obj", /*normalize=*/false);
    ASSERT_TRUE(result.mesh);
    for (const Vertex& v : result.mesh->vertices) {
        for (int k = 0; k < 3; ++k) {
            EXPECT_TRUE(v.position[k] == 1.0f || v.position[k] == 3.0f) << v.position[k];
        }
    }
}

TEST(LoadObj, TetrahedronGetsOutwardSmoothNormals) {
    const ObjLoadResult result = load_ok("tetrahedron.obj");
    ASSERT_TRUE(result.mesh);
    const Mesh& mesh = *result.mesh;
    EXPECT_EQ(mesh.indices.size(), 3U * 4U);
    EXPECT_EQ(mesh.vertices.size(), 4U);  // one smooth normal per position
    check_mesh(mesh);
    EXPECT_NEAR(max_radius(mesh), 1.0, 1e-6);
    // The regular tetrahedron's bounding box centre is its centre, so after normalisation
    // every vertex is on the unit sphere and its smooth normal (the average of the three
    // equal-area faces around it) points straight away from the centre.
    for (const Vertex& v : mesh.vertices) {
        EXPECT_NEAR(glm::length(to_d(v.position)), 1.0, 1e-6);
        EXPECT_NEAR(glm::dot(to_d(v.normal), to_d(v.position)), 1.0, 1e-5);
    }
}

TEST(LoadObj, QuadIsTriangulated) {
    const ObjLoadResult result = load_ok("quad.obj");
    ASSERT_TRUE(result.mesh);
    const Mesh& mesh = *result.mesh;
    EXPECT_EQ(mesh.indices.size(), 3U * 2U);
    EXPECT_EQ(mesh.vertices.size(), 4U);
    check_mesh(mesh);
    EXPECT_NEAR(max_radius(mesh), 1.0, 1e-6);
    for (const Vertex& v : mesh.vertices) {
        EXPECT_NEAR(v.normal.z, 1.0, 1e-6);
        EXPECT_NEAR(v.position.z, 0.0, 1e-6);  // the plane z = 2 is centred to z = 0
        EXPECT_NEAR(std::abs(v.position.x), std::sqrt(0.5), 1e-6);
    }
}

TEST(LoadObj, HexagonWithRelativeIndicesIsTriangulated) {
    const ObjLoadResult result = load_ok("hexagon.obj");
    ASSERT_TRUE(result.mesh);
    const Mesh& mesh = *result.mesh;
    EXPECT_EQ(mesh.indices.size(), 3U * 4U);
    EXPECT_EQ(mesh.vertices.size(), 6U);
    check_mesh(mesh);
    EXPECT_NEAR(max_radius(mesh), 1.0, 1e-6);
    for (const Vertex& v : mesh.vertices) EXPECT_NEAR(v.normal.z, 1.0, 1e-6);
}

TEST(LoadObj, BadPositionIndexNamesPathAndLine) {
    expect_error("bad_index.obj", ":7: position index 5 out of range");
}

TEST(LoadObj, BadIndexInAQuadIsAnErrorToo) {
    // tinyobjloader drops such a quad with only a warning.
    expect_error("bad_index_quad.obj", ":7: position index 9 out of range");
}

TEST(LoadObj, TextureCoordinatesAreReadAsWritten) {
    const ObjLoadResult result = load_ok("quad_uv.obj", /*normalize=*/false);
    ASSERT_TRUE(result.mesh);
    const Mesh& mesh = *result.mesh;
    EXPECT_TRUE(result.warnings.empty());
    EXPECT_EQ(mesh.indices.size(), 3U * 2U);
    ASSERT_EQ(mesh.vertices.size(), 4U);
    check_mesh(mesh);
    // Corner position -> the vt it names (v not flipped; the third vt component dropped).
    const std::map<std::pair<float, float>, glm::vec2> expected = {
        {{0.0f, 0.0f}, {0.25f, 0.0f}},
        {{1.0f, 0.0f}, {1.0f, 0.0f}},
        {{1.0f, 1.0f}, {1.0f, 1.0f}},
        {{0.0f, 1.0f}, {0.0f, 1.0f}},
    };
    for (const Vertex& v : mesh.vertices) {
        const auto it = expected.find({v.position.x, v.position.y});
        ASSERT_NE(it, expected.end()) << v.position.x << ", " << v.position.y;
        EXPECT_EQ(v.uv, it->second) << v.position.x << ", " << v.position.y;
    }
}

TEST(LoadObj, FilesWithoutTextureCoordinatesGiveZeros) {
    for (const char* name : {"cube.obj", "tetrahedron.obj", "quad.obj", "hexagon.obj"}) {
        SCOPED_TRACE(name);
        const ObjLoadResult result = load_ok(name);
        ASSERT_TRUE(result.mesh);
        for (const Vertex& v : result.mesh->vertices) ASSERT_EQ(v.uv, glm::vec2(0.0f));
    }
}

TEST(LoadObj, APositionWithTwoTextureCoordinatesIsTwoVertices) {
    const ObjLoadResult result = load_ok("uv_seam.obj", /*normalize=*/false);
    ASSERT_TRUE(result.mesh);
    const Mesh& mesh = *result.mesh;
    EXPECT_EQ(mesh.indices.size(), 3U * 2U);
    // Positions 1 and 4 once each, 2 once (the same vt in both triangles), 3 twice.
    ASSERT_EQ(mesh.vertices.size(), 5U);
    check_mesh(mesh);
    const auto corner = [&mesh](std::size_t k) { return mesh.vertices[mesh.indices[k]]; };
    EXPECT_EQ(mesh.indices[1], mesh.indices[3]);  // position 2 shared
    EXPECT_NE(mesh.indices[2], mesh.indices[5]);  // position 3 split
    EXPECT_EQ(corner(2).position, corner(5).position);
    EXPECT_EQ(corner(2).normal, corner(5).normal);
    EXPECT_EQ(corner(0).uv, glm::vec2(0.0f, 0.0f));
    EXPECT_EQ(corner(1).uv, glm::vec2(0.5f, 0.0f));
    EXPECT_EQ(corner(2).uv, glm::vec2(0.0f, 0.5f));
    EXPECT_EQ(corner(4).uv, glm::vec2(0.5f, 0.5f));
    EXPECT_EQ(corner(5).uv, glm::vec2(1.0f, 0.75f));
}

TEST(LoadObj, BadTextureCoordinateIndexNamesPathAndLine) {
    const std::filesystem::path path = fixture("bad_texcoord_index.obj");
    EXPECT_EQ(load_obj(path).error,
              path.string() +
                  ":8: texture coordinate index 3 out of range (the file has 2 texture "
                  "coordinates)");
    const std::filesystem::path relative = fixture("bad_texcoord_index_with_normal.obj");
    EXPECT_EQ(load_obj(relative).error,
              relative.string() +
                  ":7: texture coordinate index -3 out of range (the file has 1 texture "
                  "coordinate)");
}

TEST(LoadObj, InfiniteTextureCoordinateIsAnError) {
    const std::filesystem::path path = fixture("infinite_texcoord.obj");
    EXPECT_EQ(load_obj(path).error, path.string() + ": a texture coordinate is not a finite number");
}

TEST(LoadObj, BadNormalIndexNamesPathAndLine) {
    expect_error("bad_normal_index.obj", ":7: normal index 2 out of range");
}

TEST(LoadObj, ZeroIndexIsAParseError) {
    expect_error("zero_index.obj", ":6: malformed `f' line");
}

TEST(LoadObj, EmptyFileHasNoFaces) {
    const std::filesystem::path path = fixture("empty.obj");
    const ObjLoadResult result = load_obj(path);
    EXPECT_FALSE(result.mesh.has_value());
    EXPECT_EQ(result.error, path.string() + ": no faces");
}

TEST(LoadObj, PositionsOnlyHaveNoFaces) {
    const std::filesystem::path path = fixture("no_faces.obj");
    EXPECT_EQ(load_obj(path).error, path.string() + ": no faces");
}

TEST(LoadObj, MissingFile) {
    expect_error("does_not_exist.obj", ": no such file");
}

TEST(LoadObj, DirectoryIsNotARegularFile) {
    const std::filesystem::path path = fixture("");
    const ObjLoadResult result = load_obj(path);
    EXPECT_FALSE(result.mesh.has_value());
    EXPECT_TRUE(starts_with(result.error, path.string() + ": not a regular file")) << result.error;
}

TEST(LoadObj, TooManyTriangles) {
    const std::filesystem::path path = fixture("cube.obj");
    EXPECT_TRUE(load_obj(path, true, 12).mesh.has_value());
    const ObjLoadResult result = load_obj(path, true, 11);
    EXPECT_FALSE(result.mesh.has_value());
    EXPECT_EQ(result.error, path.string() + ": too many triangles: 12 (at most 11)");
    EXPECT_EQ(kMaxObjTriangles, 20'000'000U);
}

// Writes `mesh` as OBJ to a temporary file: each vertex a `v`, and with_normals a `vn`,
// with_uvs a `vt`, all with the vertex's index; or, weld_positions (without normals or
// uvs), one `v` per distinct position, as a modelling program would write the same surface.
std::filesystem::path write_obj(const Mesh& mesh, const std::string& name, bool with_normals,
                                bool with_uvs = false, bool weld_positions = false) {
    const std::filesystem::path path = std::filesystem::path{::testing::TempDir()} / name;
    std::ofstream out{path};
    char line[160];
    std::vector<std::uint32_t> position_of(mesh.vertices.size());
    std::map<std::array<float, 3>, std::uint32_t> welded;
    for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
        const Vertex& v = mesh.vertices[i];
        const std::array<float, 3> key{v.position.x, v.position.y, v.position.z};
        const auto [it, inserted] =
            welded.try_emplace(key, static_cast<std::uint32_t>(weld_positions ? welded.size() : i));
        position_of[i] = weld_positions ? it->second : static_cast<std::uint32_t>(i);
        if (weld_positions && !inserted) continue;
        std::snprintf(line, sizeof line, "v %.9g %.9g %.9g\n", static_cast<double>(v.position.x),
                      static_cast<double>(v.position.y), static_cast<double>(v.position.z));
        out << line;
        if (with_normals) {
            std::snprintf(line, sizeof line, "vn %.9g %.9g %.9g\n",
                          static_cast<double>(v.normal.x), static_cast<double>(v.normal.y),
                          static_cast<double>(v.normal.z));
            out << line;
        }
        if (with_uvs) {
            std::snprintf(line, sizeof line, "vt %.9g %.9g\n", static_cast<double>(v.uv.x),
                          static_cast<double>(v.uv.y));
            out << line;
        }
    }
    for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
        out << 'f';
        for (std::size_t k = 0; k < 3; ++k) {
            const std::uint32_t vertex = mesh.indices[t + k];
            const std::uint32_t i = vertex + 1;  // OBJ counts from 1
            out << ' ' << position_of[vertex] + 1;
            if (with_uvs) out << '/' << i;
            if (with_normals) out << (with_uvs ? "/" : "//") << i;
        }
        out << '\n';
    }
    return path;
}

TEST(LoadObj, TorusRoundTripsWithNormals) {
    const Mesh torus = make_torus(2);
    const std::filesystem::path path = write_obj(torus, "phonglab_torus_normals.obj", true);
    const ObjLoadResult result = load_obj(path, /*normalize=*/false);
    std::filesystem::remove(path);
    ASSERT_TRUE(result.mesh) << result.error;
    const Mesh& mesh = *result.mesh;
    EXPECT_EQ(mesh.vertices.size(), torus.vertices.size());
    ASSERT_EQ(mesh.indices.size(), torus.indices.size());
    for (std::size_t k = 0; k < mesh.indices.size(); ++k) {
        const Vertex& got = mesh.vertices[mesh.indices[k]];
        const Vertex& want = torus.vertices[torus.indices[k]];
        ASSERT_EQ(got.position, want.position) << "corner " << k;
        ASSERT_NEAR(glm::length(to_d(got.normal) - to_d(want.normal)), 0.0, 1e-6) << "corner " << k;
        ASSERT_EQ(got.uv, glm::vec2(0.0f)) << "corner " << k;  // no vt in the file
    }
}

TEST(LoadObj, SphereRoundTripsWithUvsAndNormals) {
    const Mesh sphere = make_sphere(2);
    const std::filesystem::path path =
        write_obj(sphere, "phonglab_sphere_uvs.obj", /*with_normals=*/true, /*with_uvs=*/true);
    const ObjLoadResult result = load_obj(path, /*normalize=*/false);
    std::filesystem::remove(path);
    ASSERT_TRUE(result.mesh) << result.error;
    const Mesh& mesh = *result.mesh;
    // The seam and pole copies differ from their originals only in uv: they stay apart.
    EXPECT_EQ(mesh.vertices.size(), sphere.vertices.size());
    ASSERT_EQ(mesh.indices.size(), sphere.indices.size());
    for (std::size_t k = 0; k < mesh.indices.size(); ++k) {
        const Vertex& got = mesh.vertices[mesh.indices[k]];
        const Vertex& want = sphere.vertices[sphere.indices[k]];
        ASSERT_EQ(got.position, want.position) << "corner " << k;
        ASSERT_EQ(got.uv, want.uv) << "corner " << k;
    }
}

TEST(LoadObj, TorusWithoutNormalsGetsSmoothNormals) {
    const Mesh torus = make_torus(3);
    const std::filesystem::path path =
        write_obj(torus, "phonglab_torus_plain.obj", /*with_normals=*/false, /*with_uvs=*/false,
                  /*weld_positions=*/true);
    const ObjLoadResult result = load_obj(path);
    std::filesystem::remove(path);
    ASSERT_TRUE(result.mesh) << result.error;
    const Mesh& mesh = *result.mesh;
    // One vertex per position: the torus's seam copies (which differ only in uv) are one.
    EXPECT_EQ(mesh.vertices.size(), 48U * 24U);
    EXPECT_EQ(torus.vertices.size(), 49U * 25U);
    ASSERT_EQ(mesh.indices.size(), torus.indices.size());
    check_mesh(mesh);
    EXPECT_NEAR(max_radius(mesh), 1.0, 1e-6);  // the torus already spans radius 1
    for (std::size_t k = 0; k < mesh.indices.size(); ++k) {
        const Vertex& got = mesh.vertices[mesh.indices[k]];
        const Vertex& want = torus.vertices[torus.indices[k]];
        ASSERT_NEAR(glm::length(to_d(got.position) - to_d(want.position)), 0.0, 1e-6);
        ASSERT_GT(glm::dot(to_d(got.normal), to_d(want.normal)), 0.99) << "corner " << k;
    }
}

// A grid of n x n quads (2 n^2 triangles) as an OBJ file, removed with the object: big enough
// that progress is reported often.
struct GridObj {
    std::filesystem::path path;
    GridObj(const std::string& name, int n) : path(std::filesystem::path{::testing::TempDir()} / name) {
        std::ofstream out{path};
        for (int j = 0; j <= n; ++j) {
            for (int i = 0; i <= n; ++i) out << "v " << i << ' ' << j << ' ' << (i * j) % 7 << '\n';
        }
        for (int j = 0; j < n; ++j) {
            for (int i = 0; i < n; ++i) {
                const int a = j * (n + 1) + i + 1, b = a + 1, c = a + n + 1, d = c + 1;
                out << "f " << a << ' ' << b << ' ' << d << "\nf " << a << ' ' << d << ' ' << c << '\n';
            }
        }
    }
    ~GridObj() { std::filesystem::remove(path); }
    GridObj(const GridObj&) = delete;
    GridObj& operator=(const GridObj&) = delete;
};

TEST(LoadObj, ProgressRisesToOneAndTheParseIsSixtyPercent) {
    const GridObj grid("progress.obj", 300);  // 180,000 triangles, ~5 MB
    const std::filesystem::path& path = grid.path;
    std::vector<double> reports;
    const ObjLoadResult result = load_obj(path, true, kMaxObjTriangles, [&](double f) {
        reports.push_back(f);
        return true;
    });
    ASSERT_TRUE(result.mesh.has_value()) << result.error;
    EXPECT_EQ(result.mesh->indices.size(), 3u * 180000u);
    ASSERT_GE(reports.size(), 20u) << "about every 1% of the file";
    EXPECT_TRUE(std::is_sorted(reports.begin(), reports.end()));
    EXPECT_GE(reports.front(), 0.0);
    EXPECT_LT(reports.front(), 0.1);
    EXPECT_DOUBLE_EQ(reports.back(), 1.0);
    EXPECT_NE(std::find(reports.begin(), reports.end(), 0.6), reports.end()) << "the parse ends at 60%";
    EXPECT_NE(std::find(reports.begin(), reports.end(), 0.75), reports.end()) << "the triangles at 75%";
    EXPECT_GE(std::count_if(reports.begin(), reports.end(), [](double f) { return f > 0.75 && f < 1.0; }), 10)
        << "the vertices report as they go";
}

TEST(LoadObj, ALoadCanBeCancelled) {
    const GridObj grid("cancel.obj", 300);
    const std::filesystem::path& path = grid.path;
    int calls = 0;
    const ObjLoadResult result = load_obj(path, true, kMaxObjTriangles, [&](double f) {
        ++calls;
        return f < 0.3;
    });
    EXPECT_FALSE(result.mesh.has_value());
    EXPECT_EQ(result.error, path.string() + ": cancelled");
    EXPECT_LT(calls, 40) << "the parse went on after it was told to stop";
}

TEST(LoadObj, AFileOverTheByteLimitIsRefusedBeforeItIsRead) {
    // A sparse file: kMaxObjFileBytes + 1 bytes long, no disk used; reading it would take minutes.
    const std::filesystem::path path = std::filesystem::path{::testing::TempDir()} / "huge.obj";
    { std::ofstream(path) << "v 0 0 0\n"; }
    std::filesystem::resize_file(path, kMaxObjFileBytes + 1);
    const ObjLoadResult result = load_obj(path);
    EXPECT_FALSE(result.mesh.has_value());
    EXPECT_EQ(result.error, path.string() + ": the file is " + std::to_string(kMaxObjFileBytes + 1) + " bytes (at most " +
                                std::to_string(kMaxObjFileBytes) + ")");
    std::filesystem::remove(path);
}

TEST(ObjLoadJob, LoadsOnItsOwnThreadAndGivesTheResultOnce) {
    const GridObj grid("job.obj", 200);
    const std::filesystem::path& path = grid.path;
    ObjLoadJob job(path);
    std::optional<ObjLoadResult> result;
    for (int i = 0; i < 20000 && !result; ++i) {
        result = job.poll();
        if (!result) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    ASSERT_TRUE(result.has_value()) << "not done after 20 s";
    ASSERT_TRUE(result->mesh.has_value()) << result->error;
    EXPECT_EQ(result->mesh->indices.size(), 3u * 80000u);
    EXPECT_DOUBLE_EQ(job.progress(), 1.0);
    EXPECT_FALSE(job.poll().has_value()) << "given twice";
    // The same as a load on this thread.
    EXPECT_EQ(load_obj(path).mesh->indices, result->mesh->indices);
}

TEST(ObjLoadJob, DestroyingARunningJobCancelsItAndWaits) {
    // Whether it stops at the next 1% or had finished, the destructor returns with the thread
    // gone (under the sanitizer build, with every block freed).
    const GridObj grid("job-cancel.obj", 400);  // 320,000 triangles
    const std::filesystem::path& path = grid.path;
    for (int i = 0; i < 3; ++i) {
        const ObjLoadJob job(path);
    }
}

}  // namespace
}  // namespace phonglab

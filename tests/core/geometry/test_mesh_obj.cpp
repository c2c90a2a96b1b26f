#include "core/geometry/mesh_obj.hpp"
#include "tests/support/grid_obj.hpp"
#include "tests/support/result_test_support.hpp"
#include "tests/support/temp_dir.hpp"
#include "tests/support/text_files.hpp"

#include <gtest/gtest.h>

#include <glm/common.hpp>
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
#include <future>
#include <memory>
#include <numeric>
#include <optional>
#include <system_error>
#include <thread>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#ifndef PHONGLAB_SOURCE_DIR
#error "PHONGLAB_SOURCE_DIR must name the source tree (the build defines it)"
#endif

namespace phonglab {
namespace {

using phonglab::testing::error_message;

std::filesystem::path fixture(const std::string& name) {
    return std::filesystem::path{PHONGLAB_SOURCE_DIR} / "tests" / "core" / "geometry" / "fixtures" / name;
}

bool starts_with(const std::string& text, const std::string& prefix) {
    return text.rfind(prefix, 0) == 0;
}

double max_radius(const Mesh& mesh) {
    double radius = 0.0;
    for (const Vertex& v : mesh.vertices) radius = std::max(radius, glm::length(glm::dvec3(v.position)));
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
        ASSERT_NEAR(glm::length(glm::dvec3(v.normal)), 1.0, 1e-6);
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

ObjLoadResult load_ok(const std::string& name, bool normalize = true) {
    ObjLoadResult result = load_obj(fixture(name), normalize);
    EXPECT_TRUE(result.mesh.ok()) << error_message(result.mesh);
    EXPECT_TRUE(error_message(result.mesh).empty()) << error_message(result.mesh);
    return result;
}

void expect_error(const std::string& name, const std::string& what) {
    const std::filesystem::path path = fixture(name);
    const ObjLoadResult result = load_obj(path);
    EXPECT_FALSE(result.mesh.ok());
    EXPECT_TRUE(starts_with(error_message(result.mesh), path.string() + ":")) << error_message(result.mesh);
    EXPECT_NE(error_message(result.mesh).find(what), std::string::npos) << error_message(result.mesh);
}

TEST(LoadObj, CubeWithNormals) {
    const ObjLoadResult result = load_ok("cube.obj");
    ASSERT_TRUE(result.mesh.ok());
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
        const glm::dvec3 n = glm::dvec3(v.normal);
        EXPECT_NEAR(std::abs(n.x) + std::abs(n.y) + std::abs(n.z), 1.0, 1e-6);
        EXPECT_NEAR(glm::dot(n, glm::dvec3(v.position)), h, 1e-6);  // on its face, pointing out
    }
}

TEST(LoadObj, CubeWithoutNormalisationKeepsFileCoordinates) {
    const ObjLoadResult result = load_ok("cube.obj", /*normalize=*/false);
    ASSERT_TRUE(result.mesh.ok());
    for (const Vertex& v : result.mesh->vertices) {
        for (int k = 0; k < 3; ++k) {
            EXPECT_TRUE(v.position[k] == 1.0f || v.position[k] == 3.0f) << v.position[k];
        }
    }
}

TEST(LoadObj, TetrahedronGetsOutwardSmoothNormals) {
    const ObjLoadResult result = load_ok("tetrahedron.obj");
    ASSERT_TRUE(result.mesh.ok());
    const Mesh& mesh = *result.mesh;
    EXPECT_EQ(mesh.indices.size(), 3U * 4U);
    EXPECT_EQ(mesh.vertices.size(), 4U);  // one smooth normal per position
    check_mesh(mesh);
    EXPECT_NEAR(max_radius(mesh), 1.0, 1e-6);
    // The regular tetrahedron's bounding box centre is its centre, so after normalisation
    // every vertex is on the unit sphere and its smooth normal (the average of the three
    // equal-area faces around it) points straight away from the centre.
    for (const Vertex& v : mesh.vertices) {
        EXPECT_NEAR(glm::length(glm::dvec3(v.position)), 1.0, 1e-6);
        EXPECT_NEAR(glm::dot(glm::dvec3(v.normal), glm::dvec3(v.position)), 1.0, 1e-5);
    }
}

TEST(LoadObj, QuadIsTriangulated) {
    const ObjLoadResult result = load_ok("quad.obj");
    ASSERT_TRUE(result.mesh.ok());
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
    ASSERT_TRUE(result.mesh.ok());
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
    ASSERT_TRUE(result.mesh.ok());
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
        ASSERT_TRUE(result.mesh.ok());
        for (const Vertex& v : result.mesh->vertices) ASSERT_EQ(v.uv, glm::vec2(0.0f));
    }
}

TEST(LoadObj, APositionWithTwoTextureCoordinatesIsTwoVertices) {
    const ObjLoadResult result = load_ok("uv_seam.obj", /*normalize=*/false);
    ASSERT_TRUE(result.mesh.ok());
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
    EXPECT_EQ(error_message(load_obj(path).mesh),
              path.string() +
                  ":8: texture coordinate index 3 out of range (the file has 2 texture "
                  "coordinates)");
    const std::filesystem::path relative = fixture("bad_texcoord_index_with_normal.obj");
    EXPECT_EQ(error_message(load_obj(relative).mesh),
              relative.string() +
                  ":7: texture coordinate index -3 out of range (the file has 1 texture "
                  "coordinate)");
}

TEST(LoadObj, InfiniteTextureCoordinateIsAnError) {
    const std::filesystem::path path = fixture("infinite_texcoord.obj");
    EXPECT_EQ(error_message(load_obj(path).mesh), path.string() + ":5: vt: \"1e999\" is too large for a float (at most 3.4e38)");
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
    EXPECT_FALSE(result.mesh.ok());
    EXPECT_EQ(error_message(result.mesh), path.string() + ": no faces");
}

TEST(LoadObj, PositionsOnlyHaveNoFaces) {
    const std::filesystem::path path = fixture("no_faces.obj");
    EXPECT_EQ(error_message(load_obj(path).mesh), path.string() + ": no faces");
}

TEST(LoadObj, MissingFile) {
    expect_error("does_not_exist.obj", ": no such file");
}

TEST(LoadObj, DirectoryIsNotARegularFile) {
    const std::filesystem::path path = fixture("");
    const ObjLoadResult result = load_obj(path);
    EXPECT_FALSE(result.mesh.ok());
    EXPECT_EQ(error_message(result.mesh), path.string() + ": is a directory, not a regular file");
}

TEST(LoadObj, TooManyTriangles) {
    const std::filesystem::path path = fixture("cube.obj");
    EXPECT_TRUE(load_obj(path, true, 12).mesh.ok());
    const ObjLoadResult result = load_obj(path, true, 11);
    EXPECT_FALSE(result.mesh.ok());
    EXPECT_EQ(error_message(result.mesh), path.string() + ": too many triangles: 12 (at most 11)");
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
    ASSERT_TRUE(result.mesh.ok()) << error_message(result.mesh);
    const Mesh& mesh = *result.mesh;
    EXPECT_EQ(mesh.vertices.size(), torus.vertices.size());
    ASSERT_EQ(mesh.indices.size(), torus.indices.size());
    for (std::size_t k = 0; k < mesh.indices.size(); ++k) {
        const Vertex& got = mesh.vertices[mesh.indices[k]];
        const Vertex& want = torus.vertices[torus.indices[k]];
        ASSERT_EQ(got.position, want.position) << "corner " << k;
        ASSERT_NEAR(glm::length(glm::dvec3(got.normal) - glm::dvec3(want.normal)), 0.0, 1e-6) << "corner " << k;
        ASSERT_EQ(got.uv, glm::vec2(0.0f)) << "corner " << k;  // no vt in the file
    }
}

TEST(LoadObj, SphereRoundTripsWithUvsAndNormals) {
    const Mesh sphere = make_sphere(2);
    const std::filesystem::path path =
        write_obj(sphere, "phonglab_sphere_uvs.obj", /*with_normals=*/true, /*with_uvs=*/true);
    const ObjLoadResult result = load_obj(path, /*normalize=*/false);
    std::filesystem::remove(path);
    ASSERT_TRUE(result.mesh.ok()) << error_message(result.mesh);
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
    ASSERT_TRUE(result.mesh.ok()) << error_message(result.mesh);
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
        ASSERT_NEAR(glm::length(glm::dvec3(got.position) - glm::dvec3(want.position)), 0.0, 1e-6);
        ASSERT_GT(glm::dot(glm::dvec3(got.normal), glm::dvec3(want.normal)), 0.99) << "corner " << k;
    }
}

// A grid of n x n quads (2 n^2 triangles) as an OBJ file, removed with the object: big enough
// that progress is reported often.
struct GridObj {
    std::filesystem::path path;
    GridObj(const std::string& name, int n) : path(std::filesystem::path{::testing::TempDir()} / name) {
        testing_obj::write_grid_obj(path, n);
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
    ASSERT_TRUE(result.mesh.ok()) << error_message(result.mesh);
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
    EXPECT_FALSE(result.mesh.ok());
    EXPECT_EQ(error_message(result.mesh), path.string() + ": cancelled");
    EXPECT_LT(calls, 40) << "the parse went on after it was told to stop";
}

TEST(LoadObj, AFileOverTheByteLimitIsRefusedBeforeItIsRead) {
    // A sparse file: kMaxObjFileBytes + 1 bytes long, no disk used; reading it would take minutes.
    const std::filesystem::path path = std::filesystem::path{::testing::TempDir()} / "huge.obj";
    { std::ofstream(path) << "v 0 0 0\n"; }
    std::filesystem::resize_file(path, kMaxObjFileBytes + 1);
    const ObjLoadResult result = load_obj(path);
    EXPECT_FALSE(result.mesh.ok());
    EXPECT_EQ(error_message(result.mesh), path.string() + ": the file is " + std::to_string(kMaxObjFileBytes + 1) +
                                " bytes, over the " + std::to_string(kMaxObjFileBytes) + "-byte limit for OBJ files");
    std::filesystem::remove(path);
}

// ---------------------------------------------------------------------------------------------
// Nothing lost, nothing hung: the opening path, strict numbers, triangulation. Files the tests write live in a folder of their own.
// ---------------------------------------------------------------------------------------------

// A fresh folder under the test temp dir, removed with the object. Its name holds the process
// id: ctest runs each test in a process of its own, two at a time, and tests share names.
struct TempFolder {
    std::filesystem::path path;
    explicit TempFolder(const std::string& name)
        : path(std::filesystem::path{::testing::TempDir()} /
               ("phonglab_obj_" + name + "_" + std::to_string(::getpid()))) {
        std::filesystem::remove_all(path);
        std::filesystem::create_directories(path);
    }
    ~TempFolder() {
        std::error_code ec;
        std::filesystem::remove_all(path, ec);
    }
    TempFolder(const TempFolder&) = delete;
    TempFolder& operator=(const TempFolder&) = delete;
    std::filesystem::path write(const std::string& name, const std::string& text) const {
        const std::filesystem::path file = path / name;
        std::filesystem::create_directories(file.parent_path());
        std::ofstream(file, std::ios::binary) << text;
        return file;
    }
};

// load_obj on a thread of its own, given `limit`: a load that blocks (opening a FIFO) or runs
// away (reading /dev/zero) fails the test instead of hanging it. Nothing when it did not finish
// in time (the thread is left to the end of the process).
std::optional<ObjLoadResult> load_within(const std::filesystem::path& path,
                                         std::chrono::seconds limit = std::chrono::seconds{20}) {
    auto promise = std::make_shared<std::promise<ObjLoadResult>>();
    std::future<ObjLoadResult> done = promise->get_future();
    std::thread([promise, path] { promise->set_value(load_obj(path)); }).detach();
    if (done.wait_for(limit) != std::future_status::ready) return std::nullopt;
    return done.get();
}

// A message that is safe to print: one line, no control bytes, not a flood.
void expect_printable_line(const std::string& message) {
    EXPECT_LT(message.size(), 300U) << message.size() << " bytes";
    for (const char c : message) {
        ASSERT_GE(static_cast<unsigned char>(c), 0x20) << "a control byte in: " << message.substr(0, 300);
        ASSERT_NE(static_cast<unsigned char>(c), 0x7F) << message.substr(0, 300);
    }
}

constexpr const char* kTriangle = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";

// --- One opening path --------------------------------------------------------------------------

TEST(LoadObj, AFifoIsRefusedAtOnceWithOneLine) {
    const TempFolder folder("fifo");
    const std::filesystem::path path = folder.path / "pipe.obj";
    ASSERT_EQ(::mkfifo(path.c_str(), 0600), 0);
    const std::optional<ObjLoadResult> result = load_within(path, std::chrono::seconds{10});
    if (!result) {
        const int writer = ::open(path.c_str(), O_WRONLY | O_NONBLOCK);  // let the reader go
        if (writer >= 0) ::close(writer);
        FAIL() << "load_obj waited on the FIFO";
    }
    EXPECT_FALSE(result->mesh.ok());
    EXPECT_EQ(error_message(result->mesh), path.string() + ": is a FIFO (named pipe), not a regular file");
}

TEST(LoadObj, ADeviceIsRefusedAtOnce) {
    const std::optional<ObjLoadResult> result = load_within("/dev/zero", std::chrono::seconds{10});
    ASSERT_TRUE(result.has_value()) << "load_obj read /dev/zero";
    EXPECT_FALSE(result->mesh.ok());
    EXPECT_EQ(error_message(result->mesh), "/dev/zero: is a character device, not a regular file");
}

// --- mtllib: held to the same checks, a warning at worst -----------------------------------------

// An OBJ whose line 3 is `mtllib <name>`, and the warnings of loading it (which must succeed).
std::vector<std::string> mtllib_warnings(const TempFolder& folder, const std::string& name,
                                         std::filesystem::path* obj_path = nullptr) {
    const std::filesystem::path path =
        folder.write("model.obj", "# a triangle\n# and a material library\nmtllib " + name + "\n" + kTriangle);
    if (obj_path) *obj_path = path;
    const std::optional<ObjLoadResult> result = load_within(path);
    if (!result) {
        ADD_FAILURE() << "mtllib " << name << ": the load did not finish";
        return {};
    }
    EXPECT_TRUE(result->mesh.ok()) << error_message(result->mesh);
    for (const std::string& w : result->warnings) expect_printable_line(w);
    return result->warnings;
}

TEST(LoadObj, MtllibNamingADeviceIsAWarningNotARunawayRead) {
    const TempFolder folder("mtl_device");
    std::filesystem::path obj;
    std::vector<std::string> warnings = mtllib_warnings(folder, "/dev/zero", &obj);
    EXPECT_EQ(warnings,
              std::vector<std::string>{obj.string() +
                                       ":3: mtllib /dev/zero: is a character device, not a regular file; "
                                       "materials ignored"});
    // The same through a relative name (a link beside the OBJ file).
    std::filesystem::create_symlink("/dev/zero", folder.path / "zero.mtl");
    warnings = mtllib_warnings(folder, "zero.mtl", &obj);
    EXPECT_EQ(warnings,
              std::vector<std::string>{obj.string() +
                                       ":3: mtllib zero.mtl: is a character device, not a regular file; "
                                       "materials ignored"});
}

TEST(LoadObj, MtllibNamingAFifoIsAWarningNotAHang) {
    const TempFolder folder("mtl_fifo");
    ASSERT_EQ(::mkfifo((folder.path / "pipe.mtl").c_str(), 0600), 0);
    const std::filesystem::path path = folder.write("model.obj", std::string("mtllib pipe.mtl\n") + kTriangle);
    const std::optional<ObjLoadResult> result = load_within(path, std::chrono::seconds{10});
    if (!result) {
        const int writer = ::open((folder.path / "pipe.mtl").c_str(), O_WRONLY | O_NONBLOCK);
        if (writer >= 0) ::close(writer);
        FAIL() << "load_obj waited on the FIFO that mtllib names";
    }
    ASSERT_TRUE(result->mesh.ok()) << error_message(result->mesh);
    EXPECT_EQ(result->warnings, std::vector<std::string>{path.string() +
                                                         ":1: mtllib pipe.mtl: is a FIFO (named pipe), not a "
                                                         "regular file; materials ignored"});
}

TEST(LoadObj, MissingOrDirectoryMtllibIsAWarningNamingTheLine) {
    const TempFolder folder("mtl_missing");
    std::filesystem::path obj;
    std::vector<std::string> warnings = mtllib_warnings(folder, "missing.mtl", &obj);
    EXPECT_EQ(warnings,
              std::vector<std::string>{obj.string() + ":3: mtllib missing.mtl: no such file; materials ignored"});
    std::filesystem::create_directories(folder.path / "folder.mtl");
    warnings = mtllib_warnings(folder, "folder.mtl", &obj);
    EXPECT_EQ(warnings,
              std::vector<std::string>{obj.string() +
                                       ":3: mtllib folder.mtl: is a directory, not a regular file; materials "
                                       "ignored"});
}

TEST(LoadObj, MtllibOverTheSizeLimitIsRefusedBeforeItIsRead) {
    const TempFolder folder("mtl_huge");
    const std::filesystem::path mtl = folder.write("huge.mtl", "newmtl a\n");
    std::filesystem::resize_file(mtl, kMaxMtlFileBytes + 1);  // sparse
    std::filesystem::path obj;
    const std::vector<std::string> warnings = mtllib_warnings(folder, "huge.mtl", &obj);
    EXPECT_EQ(warnings,
              std::vector<std::string>{obj.string() + ":3: mtllib huge.mtl: the file is " +
                                       std::to_string(kMaxMtlFileBytes + 1) + " bytes, over the " +
                                       std::to_string(kMaxMtlFileBytes) +
                                       "-byte limit for MTL files; materials ignored"});
    EXPECT_EQ(kMaxMtlFileBytes, std::uintmax_t{64} << 20U);
}

TEST(LoadObj, RelativeMtllibIsReadFromTheObjFolderAndAGoodOneIsSilent) {
    const TempFolder folder("mtl_relative");
    const std::filesystem::path mtl = folder.write("sub/mats/good.mtl", "newmtl red\nKd 1 0 0\n");
    folder.write("sub/other.mtl", "newmtl blue\r\nKd 0 0 1\r\n");
    const std::filesystem::path path = folder.write(
        "sub/model.obj", std::string("mtllib mats/good.mtl\nusemtl red\n# again\nmtllib other.mtl mats/good.mtl\n") +
                             kTriangle);
    const std::optional<ObjLoadResult> result = load_within(path);
    ASSERT_TRUE(result.has_value());
    ASSERT_TRUE(result->mesh.ok()) << error_message(result->mesh);
    EXPECT_TRUE(result->warnings.empty()) << result->warnings.front();
    // Each library once, in the order named, with its text as the file holds it (parsed later,
    // by presets/obj_materials.hpp).
    ASSERT_EQ(result->libraries.size(), 2U);
    EXPECT_EQ(result->libraries[0].name, "mats/good.mtl");
    EXPECT_EQ(result->libraries[0].path, path.parent_path() / "mats/good.mtl");
    EXPECT_TRUE(std::filesystem::equivalent(result->libraries[0].path, mtl));
    EXPECT_EQ(result->libraries[0].line, 1U);
    EXPECT_EQ(result->libraries[0].text, "newmtl red\nKd 1 0 0\n");
    EXPECT_EQ(result->libraries[1].name, "other.mtl");
    EXPECT_EQ(result->libraries[1].line, 4U);
    EXPECT_EQ(result->libraries[1].text, "newmtl blue\r\nKd 0 0 1\r\n");
}

TEST(LoadObj, MtllibWarningsQuoteTheNameSafely) {
    const TempFolder folder("mtl_escape");
    std::filesystem::path obj;
    const std::vector<std::string> warnings = mtllib_warnings(folder, "\x1b]0;pwned\x07.mtl", &obj);
    ASSERT_EQ(warnings.size(), 1U);
    EXPECT_EQ(warnings[0], obj.string() + ":3: mtllib \\x1b]0;pwned\\x07.mtl: no such file; materials ignored");
    const std::vector<std::string> long_name = mtllib_warnings(folder, std::string(1 << 20, 'm'));
    ASSERT_EQ(long_name.size(), 1U);
}

TEST(LoadObj, AtMostSixteenMaterialLibrariesAreRead) {
    const TempFolder folder("mtl_many");
    std::string text;
    for (int k = 0; k < 20; ++k) text += "mtllib missing" + std::to_string(k) + ".mtl\n";
    const std::filesystem::path path = folder.write("many.obj", text + kTriangle);
    const ObjLoadResult result = load_obj(path);
    ASSERT_TRUE(result.mesh.ok()) << error_message(result.mesh);
    ASSERT_EQ(result.warnings.size(), 17U);
    EXPECT_EQ(result.warnings[15], path.string() + ":16: mtllib missing15.mtl: no such file; materials ignored");
    EXPECT_EQ(result.warnings[16], path.string() +
                                       ":17: mtllib missing16.mtl: more than 16 material libraries; this and later "
                                       "ones ignored");
}

// --- Strict numbers ----------------------------------------------------------------------------

struct BadStatement {
    const char* statement;
    const char* message;  // after "<path>:5: "
};

constexpr BadStatement kBadStatements[] = {
    {"v nan 0 0", "v: \"nan\" is not a finite number"},
    {"v inf 0 0", "v: \"inf\" is not a finite number"},
    {"v 0 -infinity 0", "v: \"-infinity\" is not a finite number"},
    {"v abc 0 0", "v: \"abc\" is not a number"},
    {"v 1 2", "v: expected 3 numbers (x y z; or x y z w, or x y z r g b), got 2"},
    {"v 1 2 3 4 5", "v: expected 3 numbers (x y z; or x y z w, or x y z r g b), got 5"},
    {"v 1e39 0 0", "v: \"1e39\" is too large for a float (at most 3.4e38)"},
    {"v 0 0 -1e999", "v: \"-1e999\" is too large for a float (at most 3.4e38)"},
    {"v 0x10 0 0", "v: \"0x10\" is not a number"},
    {"v 1,5 0 0", "v: \"1,5\" is not a number"},
    {"v 1 2 3abc", "v: \"3abc\" is not a number"},
    {"vt abc 0", "vt: \"abc\" is not a number"},
    {"vt", "vt: expected 1 to 3 numbers (u [v [w]]), got 0"},
    {"vt 0 0 0 0", "vt: expected 1 to 3 numbers (u [v [w]]), got 4"},
    {"vt 1e999 0", "vt: \"1e999\" is too large for a float (at most 3.4e38)"},
    {"vn 0 nan 1", "vn: \"nan\" is not a finite number"},
    {"vn 0 1", "vn: expected 3 numbers (x y z), got 2"},
    {"vn 0 0 1 0", "vn: expected 3 numbers (x y z), got 4"},
    {"f 1 2 x", "malformed `f' line: \"x\" is not an index"},
    {"f 1 2 3.5", "malformed `f' line: \"3.5\" is not an index"},
    {"f 1/1/1/1 2 3", "malformed `f' line: \"1/1/1/1\" is not a corner (v, v/vt, v//vn or v/vt/vn)"},
    {"f 1 2 /1", "malformed `f' line: \"/1\" is not a corner (v, v/vt, v//vn or v/vt/vn)"},
    {"f 1 2 99999999999", "malformed `f' line: \"99999999999\" is not an index"},
};

TEST(LoadObj, EveryNumberIsParsedStrictly) {
    const TempFolder folder("strict");
    for (const BadStatement& bad : kBadStatements) {
        SCOPED_TRACE(bad.statement);
        const std::filesystem::path path = folder.write(
            "bad.obj", std::string("# line 1\nv 0 0 0\nv 1 0 0\nv 0 1 0\n") + bad.statement +
                           "\nvt 0 0\nvn 0 0 1\nf 1/1/1 2/1/1 3/1/1\n");
        const ObjLoadResult result = load_obj(path);
        EXPECT_FALSE(result.mesh.ok());
        EXPECT_EQ(error_message(result.mesh), path.string() + ":5: " + bad.message);
    }
}

TEST(LoadObj, LegalVertexFormsStillLoad) {
    const TempFolder folder("legal");
    // A byte order mark, w, vertex colours, a one-component vt, signs, exponents, leading and
    // trailing dots, tabs, CRLF, trailing comments: legal OBJ, loaded as written (w and colours
    // ignored).
    const std::filesystem::path path = folder.write(
        "legal.obj",
        "\xEF\xBB\xBFv 0 0 0 1\r\n"
        "v\t+1.0   0 0   0.5 0.25 1  # a red-ish vertex\n"
        "v 0 1. .0\n"
        "v -.5 -2.5e-1 1E0 1\n"
        "vt 0.5\n"
        "vt 0.25 0.75 0\n"
        "vn 0 0 1\n"
        "f 1/1/1 2/2/1 3/1/1\n"
        "f 1 3 4\n");
    const ObjLoadResult result = load_obj(path, /*normalize=*/false);
    ASSERT_TRUE(result.mesh.ok()) << error_message(result.mesh);
    EXPECT_TRUE(result.warnings.empty()) << result.warnings.front();
    const Mesh& mesh = *result.mesh;
    ASSERT_EQ(mesh.indices.size(), 6U);
    const auto corner = [&mesh](std::size_t k) { return mesh.vertices[mesh.indices[k]]; };
    EXPECT_EQ(corner(1).position, glm::vec3(1.0f, 0.0f, 0.0f));
    EXPECT_EQ(corner(0).uv, glm::vec2(0.5f, 0.0f));
    EXPECT_EQ(corner(1).uv, glm::vec2(0.25f, 0.75f));
    EXPECT_EQ(corner(5).position, glm::vec3(-0.5f, -0.25f, 1.0f));
}

TEST(LoadObj, OtherStatementsPassThroughAndUnknownOnesAreNamedOnce) {
    const TempFolder folder("statements");
    const std::filesystem::path path = folder.write(
        "statements.obj",
        "o thing\ng part one\ns 1\nusemtl none\nv 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 2\np 3\n"
        "s off\nf 1 2 3\ncstype bspline\ndeg 3\n");
    const ObjLoadResult result = load_obj(path);
    ASSERT_TRUE(result.mesh.ok()) << error_message(result.mesh);
    EXPECT_EQ(result.warnings,
              std::vector<std::string>{path.string() +
                                       ":12: ignored 2 lines phonglab does not read, the first \"cstype\""});
}

// --- Messages ------------------------------------------------------------------------------------

TEST(LoadObj, MessagesQuoteTheFileSafely) {
    const TempFolder folder("messages");
    const std::string big(1 << 20, '7');
    const std::vector<std::string> statements{"v \x1b]0;pwned\x07 0 0", "v 1 " + big + "x 0", "f 1 2 \x1b[2J",
                                              "f 1 2 " + big, "vt " + std::string(1 << 20, 'a')};
    for (const std::string& statement : statements) {
        SCOPED_TRACE(statement.substr(0, 40));
        const std::filesystem::path path = folder.write("bad.obj", std::string(kTriangle) + statement + "\n");
        const ObjLoadResult result = load_obj(path);
        EXPECT_FALSE(result.mesh.ok());
        EXPECT_TRUE(starts_with(error_message(result.mesh), path.string() + ":5: ")) << error_message(result.mesh).substr(0, 300);
        expect_printable_line(error_message(result.mesh));
    }
    // An unknown keyword of 10 MB, and one with escapes: warnings, short and clean.
    for (const std::string& keyword : {std::string(10 << 20, 'k'), std::string("\x1b]0;pwned\x07")}) {
        const std::filesystem::path path = folder.write("odd.obj", std::string(kTriangle) + keyword + " 1 2\n");
        const ObjLoadResult result = load_obj(path);
        ASSERT_TRUE(result.mesh.ok()) << error_message(result.mesh).substr(0, 300);
        ASSERT_EQ(result.warnings.size(), 1U);
        expect_printable_line(result.warnings[0]);
    }
}

// --- Triangulation -------------------------------------------------------------------------------

using Polygon2 = std::vector<glm::dvec2>;

double signed_area(const Polygon2& polygon) {
    double twice = 0.0;
    for (std::size_t i = 0; i < polygon.size(); ++i) {
        const glm::dvec2& a = polygon[i];
        const glm::dvec2& b = polygon[(i + 1) % polygon.size()];
        twice += a.x * b.y - a.y * b.x;
    }
    return 0.5 * twice;
}

// A strictly convex polygon with integer corners (exact in a float): its edges are the
// primitive vectors (a, b) with a^2 + b^2 <= r^2 in order of angle.
Polygon2 lattice_convex_polygon(int r) {
    std::vector<glm::ivec2> edges;
    for (int a = -r; a <= r; ++a) {
        for (int b = -r; b <= r; ++b) {
            if ((a != 0 || b != 0) && a * a + b * b <= r * r && std::gcd(a, b) == 1) edges.emplace_back(a, b);
        }
    }
    std::sort(edges.begin(), edges.end(), [](const glm::ivec2& p, const glm::ivec2& q) {
        return std::atan2(p.y, p.x) < std::atan2(q.y, q.x);
    });
    Polygon2 polygon;
    glm::dvec2 at{0.0};
    for (const glm::ivec2& e : edges) {
        polygon.push_back(at);
        at += glm::dvec2(e);
    }
    return polygon;
}

// A star: the tips of lattice_convex_polygon(r) scaled by 4, and between each two a corner half
// way from the centre to the middle of their edge (integers still).
Polygon2 lattice_star_polygon(int r) {
    Polygon2 tips = lattice_convex_polygon(r);
    glm::dvec2 centre{0.0};
    for (glm::dvec2& t : tips) {
        t *= 4.0;
        centre += t;
    }
    centre = 2.0 * glm::round(centre / double(tips.size()) / 2.0);  // even coordinates
    Polygon2 star;
    for (std::size_t k = 0; k < tips.size(); ++k) {
        const glm::dvec2 middle = 0.5 * (tips[k] + tips[(k + 1) % tips.size()]);
        star.push_back(tips[k]);
        star.push_back(centre + 0.5 * (middle - centre));
    }
    return star;
}

// `polygon` as one face; the plane z = 0 (x y 0), or "xz" (x 0 y), optionally written clockwise.
std::filesystem::path write_polygon(const TempFolder& folder, const Polygon2& polygon, bool in_xz = false) {
    std::string text;
    char line[96];
    for (const glm::dvec2& p : polygon) {
        if (in_xz) std::snprintf(line, sizeof line, "v %.17g 0 %.17g\n", p.x, p.y);
        else std::snprintf(line, sizeof line, "v %.17g %.17g 0\n", p.x, p.y);
        text += line;
    }
    text += "# the face\nf";
    for (std::size_t k = 0; k < polygon.size(); ++k) text += ' ' + std::to_string(k + 1);
    text += '\n';
    return folder.write("polygon.obj", text);
}

bool inside(const Polygon2& polygon, glm::dvec2 p) {  // even-odd rule
    bool in = false;
    for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
        const glm::dvec2& a = polygon[i];
        const glm::dvec2& b = polygon[j];
        if ((a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x) in = !in;
    }
    return in;
}

// Loads `polygon` as one face and checks its triangulation: N - 2 triangles, all wound as the
// polygon is, areas adding up to the polygon's, each triangle's centroid inside the polygon.
void check_triangulation(const Polygon2& polygon, bool in_xz = false, bool check_inside = true) {
    const TempFolder folder("polygon");
    const std::filesystem::path path = write_polygon(folder, polygon, in_xz);
    const ObjLoadResult result = load_obj(path, /*normalize=*/false);
    ASSERT_TRUE(result.mesh.ok()) << error_message(result.mesh);
    EXPECT_TRUE(result.warnings.empty()) << result.warnings.front();
    const Mesh& mesh = *result.mesh;
    ASSERT_EQ(mesh.indices.size(), 3 * (polygon.size() - 2));
    const double area = signed_area(polygon);
    double sum = 0.0;
    for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
        std::array<glm::dvec2, 3> p;
        for (std::size_t k = 0; k < 3; ++k) {
            const glm::vec3& q = mesh.vertices[mesh.indices[t + k]].position;
            p[k] = in_xz ? glm::dvec2(q.x, q.z) : glm::dvec2(q.x, q.y);
        }
        // In the polygon's own coordinates (x y, or x z): wound as the polygon is.
        const double twice = (p[1].x - p[0].x) * (p[2].y - p[0].y) - (p[1].y - p[0].y) * (p[2].x - p[0].x);
        ASSERT_GT(twice * area, 0.0) << "triangle " << t / 3 << " is wound against the polygon";
        sum += 0.5 * twice;
        if (check_inside) {
            ASSERT_TRUE(inside(polygon, (p[0] + p[1] + p[2]) / 3.0)) << "triangle " << t / 3 << " lies outside";
        }
    }
    EXPECT_NEAR(sum, area, 1e-9 * std::abs(area));
}

TEST(LoadObj, AHundredThousandCornerConvexPolygonIsAFan) {
    const Polygon2 polygon = lattice_convex_polygon(229);
    ASSERT_GE(polygon.size(), 100'000U);
    for (const glm::dvec2& p : polygon) ASSERT_LT(std::max(std::abs(p.x), std::abs(p.y)), 16'777'216.0);
    check_triangulation(polygon, false, /*check_inside=*/false);
}

TEST(LoadObj, ATwentyThousandCornerStarIsEarClipped) {
    const Polygon2 star = lattice_star_polygon(72);
    ASSERT_GE(star.size(), 19'000U);
    ASSERT_LE(star.size(), 21'000U);
    check_triangulation(star, false, /*check_inside=*/false);
    Polygon2 reversed(star.rbegin(), star.rend());
    check_triangulation(reversed, /*in_xz=*/true, /*check_inside=*/false);
}

TEST(LoadObj, ConcavePolygonsHaveNoTriangleOutside) {
    const Polygon2 u_shape{{0, 0}, {3, 0}, {3, 3}, {2, 3}, {2, 1}, {1, 1}, {1, 3}, {0, 3}};
    const Polygon2 l_shape{{0, 0}, {4, 0}, {4, 1}, {1, 1}, {1, 4}, {0, 4}};
    // A comb: five teeth, corners on the spine collinear.
    Polygon2 comb{{0, 0}, {10, 0}};
    for (int k = 4; k >= 0; --k) {
        comb.push_back({2 * k + 2, 5});
        comb.push_back({2 * k + 1, 5});
        comb.push_back({2 * k + 1, 1});
        if (k > 0) comb.push_back({2 * k, 1});
    }
    comb.push_back({0, 1});
    for (const Polygon2* polygon : std::vector<const Polygon2*>{&u_shape, &l_shape, &comb}) {
        SCOPED_TRACE(polygon->size());
        check_triangulation(*polygon);
        check_triangulation(Polygon2(polygon->rbegin(), polygon->rend()));
        check_triangulation(*polygon, /*in_xz=*/true);
        // Each starting corner.
        Polygon2 rotated = *polygon;
        for (std::size_t k = 1; k < rotated.size(); ++k) {
            std::rotate(rotated.begin(), rotated.begin() + 1, rotated.end());
            check_triangulation(rotated);
        }
    }
}

// A band of width 2 along a square spiral of `turns` segments (left turns, lengths 4, 4, 8, 8,
// 12, ...), integers: its only ears are near its two ends at first.
Polygon2 spiral_polygon(int turns) {
    const std::array<glm::dvec2, 4> direction{{{1, 0}, {0, 1}, {-1, 0}, {0, -1}}};
    const auto left = [](glm::dvec2 d) { return glm::dvec2(-d.y, d.x); };
    std::vector<glm::dvec2> centre{{0, 0}};
    for (int i = 0; i < turns; ++i) centre.push_back(centre.back() + double(4 * (i / 2 + 1)) * direction[i % 4]);
    Polygon2 outer, inner;
    for (std::size_t k = 0; k < centre.size(); ++k) {
        const glm::dvec2 in = left(direction[(k == 0 ? 0 : k - 1) % 4]);
        const glm::dvec2 out = left(direction[std::min<std::size_t>(k, centre.size() - 2) % 4]);
        const glm::dvec2 offset = in == out ? in : in + out;
        outer.push_back(centre[k] - offset);
        inner.push_back(centre[k] + offset);
    }
    outer.insert(outer.end(), inner.rbegin(), inner.rend());
    return outer;
}

// A comb of `teeth` teeth 50 high on a straight back: every triangle of the back is a sliver.
Polygon2 comb_polygon(int teeth) {
    Polygon2 comb{{0, 0}, {2 * teeth, 0}};
    for (int k = teeth - 1; k >= 0; --k) {
        comb.push_back({2 * k + 2, 50});
        comb.push_back({2 * k + 1, 50});
        comb.push_back({2 * k + 1, 1});
        if (k > 0) comb.push_back({2 * k, 1});
    }
    comb.push_back({0, 1});
    return comb;
}

TEST(LoadObj, SpiralsAndCombsAreEarClipped) {
    check_triangulation(spiral_polygon(60));
    check_triangulation(comb_polygon(300));
    // Big ones (without the quadratic inside check): near linear, no fallback to a fan.
    const Polygon2 spiral = spiral_polygon(10'000);
    ASSERT_EQ(spiral.size(), 20'002U);
    check_triangulation(spiral, false, /*check_inside=*/false);
    check_triangulation(comb_polygon(5'000), false, /*check_inside=*/false);
}

TEST(LoadObj, ASelfIntersectingPolygonTerminatesWithAWarning) {
    // Random corners in random order: crossing itself everywhere.
    Polygon2 polygon;
    std::uint32_t seed = 12345;
    const auto next = [&seed] {
        seed = seed * 1664525u + 1013904223u;
        return double(seed >> 16U) / 65536.0 * 1000.0;
    };
    for (int k = 0; k < 5000; ++k) polygon.push_back({std::floor(next()), std::floor(next())});
    const TempFolder folder("tangle");
    const std::filesystem::path path = write_polygon(folder, polygon);
    const ObjLoadResult result = load_obj(path, /*normalize=*/false);
    ASSERT_TRUE(result.mesh.ok()) << error_message(result.mesh);
    EXPECT_LE(result.mesh->indices.size(), 3 * (polygon.size() - 2));
    ASSERT_FALSE(result.warnings.empty());
    EXPECT_NE(std::find_if(result.warnings.begin(), result.warnings.end(),
                           [&](const std::string& w) {
                               return starts_with(w, path.string() + ":5002: a polygon of 5000 corners");
                           }),
              result.warnings.end())
        << result.warnings.front();
}

TEST(LoadObj, QuadsSplitAlongTheirShorterDiagonalAsBefore) {
    const TempFolder folder("quads");
    // A kite whose diagonal 2-4 is shorter than 1-3, and one whose 1-3 is shorter.
    const std::filesystem::path path = folder.write(
        "quads.obj", "v 0 0 0\nv 2 -1 0\nv 4 0 0\nv 2 1 0\nf 1 2 3 4\nv 0 0 1\nv 1 -2 1\nv 2 0 1\nv 1 2 1\nf 5 6 7 8\n");
    const ObjLoadResult result = load_obj(path, /*normalize=*/false);
    ASSERT_TRUE(result.mesh.ok()) << error_message(result.mesh);
    std::vector<glm::vec3> corners;
    for (const std::uint32_t i : result.mesh->indices) corners.push_back(result.mesh->vertices[i].position);
    const std::vector<glm::vec3> expected{{0, 0, 0}, {2, -1, 0}, {2, 1, 0}, {2, -1, 0}, {4, 0, 0}, {2, 1, 0},
                                          {0, 0, 1}, {1, -2, 1}, {2, 0, 1}, {0, 0, 1}, {2, 0, 1}, {1, 2, 1}};
    EXPECT_EQ(corners, expected);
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
    ASSERT_TRUE(result->mesh.ok()) << error_message(result->mesh);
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

// ---------------------------------------------------------------------------------------------
// usemtl: each material's triangles together, as the mesh's groups
// ---------------------------------------------------------------------------------------------

class ObjMaterials : public ::testing::Test {
protected:
    void SetUp() override {
        const auto made = phonglab::testing::make_temp_dir(std::filesystem::temp_directory_path(), "obj-materials");
        ASSERT_TRUE(made.ok()) << made.error().message;
        dir_ = *made;
    }
    void TearDown() override {
        std::error_code ec;
        if (!dir_.empty()) std::filesystem::remove_all(dir_, ec);
    }
    Mesh load(const std::string& text) {
        const std::filesystem::path path = dir_ / "m.obj";
        phonglab::testing::write_text(path, text);
        ObjLoadResult result = load_obj(path, false);
        EXPECT_TRUE(result.mesh.ok()) << error_message(result.mesh);
        return result.mesh.ok() ? std::move(result.mesh).value() : Mesh{};
    }
    std::filesystem::path dir_;
};

// Four unit squares side by side (x from 0 to 4), one quad each, in the order the text gives.
std::string squares(const std::vector<std::string>& before_each) {
    std::string text;
    for (int x = 0; x <= 4; ++x) text += "v " + std::to_string(x) + " 0 0\nv " + std::to_string(x) + " 1 0\n";
    for (std::size_t i = 0; i < before_each.size(); ++i) {
        const int a = int(i) * 2 + 1;  // (i, 0), (i, 1), (i+1, 0), (i+1, 1) are a, a+1, a+2, a+3
        text += before_each[i] + "f " + std::to_string(a) + " " + std::to_string(a + 2) + " " + std::to_string(a + 3) +
                " " + std::to_string(a + 1) + "\n";
    }
    return text;
}

// The x of the centre of each triangle, in the order the mesh draws them.
std::vector<int> square_of_each_triangle(const Mesh& mesh) {
    std::vector<int> out;
    for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
        const float x = (mesh.vertices[mesh.indices[t]].position.x + mesh.vertices[mesh.indices[t + 1]].position.x +
                         mesh.vertices[mesh.indices[t + 2]].position.x) / 3.0f;
        out.push_back(int(std::floor(x)));
    }
    return out;
}

TEST_F(ObjMaterials, EachMaterialsTrianglesAreOneGroupInTheOrderTheyFirstAppear) {
    const Mesh mesh = load(squares({"usemtl red\n", "usemtl blue\n", "usemtl red\n", "usemtl  blue  \n"}));
    ASSERT_EQ(mesh.indices.size(), 4u * 6u);
    EXPECT_EQ(mesh.groups, (std::vector<MeshGroup>{{"red", 0, 12}, {"blue", 12, 12}}));
    EXPECT_EQ(square_of_each_triangle(mesh), (std::vector<int>{0, 0, 2, 2, 1, 1, 3, 3}))
        << "red's squares (0 and 2), then blue's (1 and 3), each in the file's order";
    check_mesh(mesh);
}

TEST_F(ObjMaterials, FacesBeforeAnyUsemtlAreTheUnnamedGroup) {
    const Mesh mesh = load(squares({"", "usemtl a\n", "usemtl\n", "usemtl a\nusemtl b\n"}));
    EXPECT_EQ(mesh.groups, (std::vector<MeshGroup>{{"", 0, 12}, {"a", 12, 6}, {"b", 18, 6}}))
        << "a usemtl without a name is the unnamed group again; a usemtl without faces is no group";
    EXPECT_EQ(square_of_each_triangle(mesh), (std::vector<int>{0, 0, 2, 2, 1, 1, 3, 3}));
}

TEST_F(ObjMaterials, WithoutUsemtlThereAreNoGroupsAndTheFilesOrder) {
    const Mesh mesh = load(squares({"", "", "g part\n", "o thing\ns 1\n"}));
    EXPECT_TRUE(mesh.groups.empty());
    EXPECT_EQ(square_of_each_triangle(mesh), (std::vector<int>{0, 0, 1, 1, 2, 2, 3, 3}));
}

TEST_F(ObjMaterials, ANameThatIsNotUtf8IsReadAsWindows1252AsTheMtlReaderReadsIt) {
    const Mesh mesh = load(squares({"usemtl Caf\xe9\n", "usemtl Caf\xc3\xa9\n"}));
    EXPECT_EQ(mesh.groups, (std::vector<MeshGroup>{{"Caf\u00e9", 0, 12}})) << "both name the same material";
}

}  // namespace
}  // namespace phonglab

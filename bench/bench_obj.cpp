#include "bench/bench_obj.hpp"

#include "bench/bench_report.hpp"
#include "core/geometry/mesh_obj.hpp"
#include "core/scene/params.hpp"
#include "presets/obj_materials.hpp"
#include "renderer/gl/debug.hpp"
#include "renderer/gl/offscreen_target.hpp"
#include "renderer/gl/phong_renderer.hpp"
#include "renderer/gl/renderer_seams.hpp"
#include "renderer/headless/headless_context.hpp"

#include <nlohmann/json.hpp>
#include <tiny_obj_loader.h>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <stdexcept>
#include <vector>

#include <unistd.h>

namespace phonglab {
namespace {

namespace fs = std::filesystem;

// The generated model: where it is and what it holds.
struct ObjModel {
    fs::path obj, mtl;
    int grid = 0;      // quads a side
    int usemtl = 0;    // statements in the file
    std::uintmax_t bytes = 0;
};

// Appends numbers as an exporter writes them ("0.123457"), without iostreams.
struct Writer {
    std::string text;
    void number(double v) {
        char buffer[32];
        const auto end = std::to_chars(buffer, buffer + sizeof buffer, v, std::chars_format::fixed, 6).ptr;
        text.append(buffer, end);
    }
    void line(const char* keyword, double a, double b, double c = NAN) {
        text += keyword;
        for (const double v : {a, b, c}) {
            if (std::isnan(v)) break;
            text += ' ';
            number(v);
        }
        text += '\n';
    }
};

// A grid of `grid` x `grid` quads over a bumpy surface, two triangles a quad, f v/vt/vn; the
// rows in 2 * materials runs, run r in material r % materials.
ObjModel write_model(const fs::path& folder, int triangles, int materials) {
    ObjModel m;
    m.grid = std::max(1, int(std::lround(std::sqrt(triangles / 2.0))));
    m.obj = folder / "bench.obj";
    m.mtl = folder / "bench.mtl";
    const int n = m.grid, side = n + 1;
    Writer w;
    w.text.reserve(std::size_t(side) * side * 100 + std::size_t(n) * n * 80);
    w.text += "# phonglab bench --obj-materials\nmtllib bench.mtl\n";
    for (int y = 0; y < side; ++y) {
        for (int x = 0; x < side; ++x) {
            const double u = double(x) / n, v = double(y) / n;
            const double h = 0.05 * std::sin(12.0 * u) * std::cos(9.0 * v);
            w.line("v", 2.0 * u - 1.0, h, 2.0 * v - 1.0);
            w.line("vt", u, v);
            const glm::dvec3 normal = glm::normalize(glm::dvec3(-0.3 * std::cos(12.0 * u) * std::cos(9.0 * v), 1.0,
                                                                0.225 * std::sin(12.0 * u) * std::sin(9.0 * v)));
            w.line("vn", normal.x, normal.y, normal.z);
        }
    }
    const int runs = std::min(n, 2 * materials);
    int current = -1;
    for (int y = 0; y < n; ++y) {
        const int run = int(std::int64_t(y) * runs / n);
        if (run != current) {
            current = run;
            w.text += "usemtl m" + std::to_string(run % materials) + "\n";
            ++m.usemtl;
        }
        for (int x = 0; x < n; ++x) {
            const int a = y * side + x + 1, b = a + 1, c = a + side + 1, d = a + side;
            const int quad[2][3] = {{a, d, c}, {a, c, b}};
            for (const auto& tri : quad) {
                w.text += 'f';
                for (int k = 0; k < 3; ++k) {
                    const std::string i = std::to_string(tri[k]);
                    w.text += ' ' + i + '/' + i + '/' + i;
                }
                w.text += '\n';
            }
        }
    }
    std::ofstream(m.obj, std::ios::binary) << w.text;
    std::string mtl;
    for (int i = 0; i < materials; ++i) {
        const double t = double(i) / std::max(1, materials - 1);
        char block[256];
        std::snprintf(block, sizeof block, "newmtl m%d\nKa 0.05 0.05 0.05\nKd %.3f %.3f %.3f\nKs 0.4 0.4 0.4\nNs %.0f\n\n",
                      i, 0.2 + 0.7 * t, 0.8 - 0.5 * t, 0.3, 8.0 + 120.0 * t);
        mtl += block;
    }
    std::ofstream(m.mtl, std::ios::binary) << mtl;
    std::error_code ec;
    m.bytes = fs::file_size(m.obj, ec);
    if (ec || m.bytes < w.text.size()) throw std::runtime_error(m.obj.string() + ": cannot write the model");
    return m;
}

double elapsed_ms(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

struct Results {
    double phonglab_load_ms = 0, tinyobj_load_ms = 0;
    double many_ms = 0, one_ms = 0;
    int edits = 0;
    std::size_t uploads_during_edits = 0;
    std::size_t triangles = 0, materials = 0;
    std::string renderer;
};

// Loads the file both ways, `rounds` times each alternating (after one of each to warm the
// page cache); returns phonglab's mesh and materials.
std::pair<CustomMesh, std::vector<NamedMaterial>> time_loads(const ObjModel& model, int rounds, Results& r) {
    std::vector<double> ours, theirs;
    std::optional<CustomMesh> mesh;
    std::vector<NamedMaterial> materials;
    for (int round = 0; round <= rounds; ++round) {
        auto start = std::chrono::steady_clock::now();
        ObjLoadResult obj = load_obj(model.obj);
        if (!obj.mesh) throw std::runtime_error(obj.mesh.error().message);
        ObjMaterials read = read_obj_materials(model.obj.string(), *obj.mesh, obj.libraries);
        const double phonglab_ms = elapsed_ms(start);

        start = std::chrono::steady_clock::now();
        tinyobj::attrib_t attrib;
        std::vector<tinyobj::shape_t> shapes;
        std::vector<tinyobj::material_t> tiny_materials;
        std::string warn, err;
        const std::string folder = model.obj.parent_path().string() + "/";
        if (!tinyobj::LoadObj(&attrib, &shapes, &tiny_materials, &warn, &err, model.obj.c_str(), folder.c_str(), true)) {
            throw std::runtime_error("tinyobjloader: " + err);
        }
        const double tinyobj_ms = elapsed_ms(start);
        if (round > 0) {
            ours.push_back(phonglab_ms);
            theirs.push_back(tinyobj_ms);
        }
        if (!mesh) {
            materials = std::move(read.materials);
            mesh = CustomMesh{"bench-materials", std::move(*obj.mesh), std::nullopt};
        }
        std::cerr << "." << std::flush;
    }
    r.phonglab_load_ms = summarize(ours).median;
    r.tinyobj_load_ms = summarize(theirs).median;
    return {std::move(*mesh), std::move(materials)};
}

void time_frames(const CustomMesh& many, const std::vector<NamedMaterial>& materials, int width, int height,
                 int frames, Results& r) {
    CustomMesh one{"bench-one-material", many.mesh, many.spread};
    one.mesh.groups.clear();
    Scene scene;
    scene.camera.elevation_deg = 35;
    scene.camera.azimuth_deg = 20;
    Scene in_materials = scene;
    in_materials.mesh_materials = materials;
    gl::PhongRenderer renderer;
    const gl::OffscreenTarget target(width, height);
    const auto frame = [&](const Scene& s, const CustomMesh& mesh) {
        const auto start = std::chrono::steady_clock::now();
        renderer.render(s, target, &mesh);
        glFinish();
        return elapsed_ms(start);
    };
    std::vector<double> many_ms, one_ms;
    for (int f = 0; f < frames + 2; ++f) {
        const double a = frame(in_materials, many), b = frame(scene, one);
        if (f >= 2) {
            many_ms.push_back(a);
            one_ms.push_back(b);
        }
    }
    r.many_ms = summarize(many_ms).median;
    r.one_ms = summarize(one_ms).median;
    // Edits: a material's values change every frame, as a slider drag does.
    const std::size_t before = gl::RendererSeams(renderer).mesh_uploads();
    r.edits = 20;
    for (int e = 0; e < r.edits; ++e) {
        NamedMaterial& m = in_materials.mesh_materials[std::size_t(e) % in_materials.mesh_materials.size()];
        m.material.diffuse = glm::vec3(0.05f * float(e % 20), 0.5f, 0.2f);
        m.material.shininess = 4.0f + float(e);
        frame(in_materials, many);
    }
    r.uploads_during_edits = gl::RendererSeams(renderer).mesh_uploads() - before;
}

void print(const Results& r, const ObjModel& m, int width, int height, int frames, bool json) {
    const double load_ratio = r.phonglab_load_ms / r.tinyobj_load_ms, frame_ratio = r.many_ms / r.one_ms;
    if (json) {
        nlohmann::ordered_json j = {
            {"triangles", r.triangles}, {"materials", r.materials}, {"usemtl", m.usemtl},
            {"file_bytes", m.bytes}, {"size", {width, height}}, {"frames", frames}, {"renderer", r.renderer},
            {"load_ms", {{"phonglab", r.phonglab_load_ms}, {"tinyobjloader", r.tinyobj_load_ms}, {"ratio", load_ratio}}},
            {"frame_ms", {{"materials", r.many_ms}, {"one_material", r.one_ms}, {"ratio", frame_ratio}}},
            {"edits", {{"frames", r.edits}, {"mesh_uploads", r.uploads_during_edits}}}};
        std::cout << j.dump(2) << std::endl;
        return;
    }
    std::printf("phonglab bench --obj-materials: %zu triangles (a %dx%d grid, v/vt/vn), %zu materials in %d usemtl runs,\n"
                "a %.1f MB OBJ; %dx%d, on %s. Medians, timed round-robin in this run.\n\n",
                r.triangles, m.grid, m.grid, r.materials, m.usemtl, double(m.bytes) / 1e6, width, height, r.renderer.c_str());
    std::printf("load   phonglab (load_obj + read_obj_materials) %8.1f ms   tinyobjloader LoadObj %8.1f ms   ratio %.2f (target <= 1.5)\n",
                r.phonglab_load_ms, r.tinyobj_load_ms, load_ratio);
    std::printf("frame  in its %zu materials %8.2f ms   in one material %8.2f ms   ratio %.2f (target <= 1.2; %d frames each)\n",
                r.materials, r.many_ms, r.one_ms, frame_ratio, frames);
    std::printf("edit   %d frames, a material's values changed before each: %zu mesh uploads (target 0)\n", r.edits,
                r.uploads_during_edits);
}

}  // namespace

int run_obj_materials_bench(const std::string& size_text, int frames, int triangles, int materials, bool json) {
    const auto size = parse_image_size(size_text);
    if (!size) {
        std::cerr << "phonglab bench: --size: expected WIDTHxHEIGHT such as 1024x768, got \"" << size_text << "\"\n";
        return 2;
    }
    const fs::path folder = fs::temp_directory_path() / ("phonglab-bench-obj-" + std::to_string(::getpid()));
    Results results;
    ObjModel model;
    int status = 0;
    try {
        fs::create_directories(folder);
        std::cerr << "writing the model" << std::flush;
        model = write_model(folder, triangles, materials);
        std::cerr << ", loading" << std::flush;
        auto [mesh, named] = time_loads(model, 3, results);
        results.triangles = mesh.mesh.indices.size() / 3;
        results.materials = named.size();
        std::cerr << " drawing" << std::endl;
        HeadlessGl gl = create_headless_context();
        results.renderer = renderer_and_backend(gl);
        time_frames(mesh, named, size->first, size->second, frames, results);
    } catch (const gl::GlError& e) {
        std::cerr << "phonglab bench --obj-materials: " << e.what() << '\n';
        status = 1;
    } catch (const std::exception& e) {
        std::cerr << "phonglab bench --obj-materials: " << e.what() << '\n';
        status = 1;
    }
    std::error_code ec;
    fs::remove_all(folder, ec);
    if (status == 0) print(results, model, size->first, size->second, frames, json);
    return status;
}

}  // namespace phonglab

// Each tessellation level against the truth: for each scene, each level's interior max (8-bit
// levels) and, in brackets, how far its triangles' outline may lie inside the true one (the
// projected radius times the level's sagitta, in pixels), the teapot drawn as the exact teapot,
// exact-torus the torus as the exact torus, the other shapes per fragment. What the budget's
// outline allowances (quality_budget.cpp, kOutlinePx, exact_teapot_outline_px and
// exact_torus_outline_px) are measured on.
//   phonglab_levels_probe [--shape teapot|sphere|torus|exact-torus|squashed] [SIZE ...]
//   (square pictures; default the teapot, at 64 256 1024)
// Twelve scenes a size: sh 4, 256 and 1e5; the default light or bench --budget's point light
// and two spots; the default camera or from above (elevation 40, azimuth 30), as bench --budget.
#include "bench/bench_budget.hpp"
#include "core/imaging/image_compare.hpp"
#include "core/scene/camera.hpp"
#include "core/scene/quality_budget.hpp"
#include "renderer/gl/offscreen_target.hpp"
#include "renderer/gl/phong_renderer.hpp"
#include "renderer/headless/headless_context.hpp"
#include "renderer/reference/reference_renderer.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

using namespace phonglab;

int main(int argc, char** argv) {
    std::vector<int> sizes;
    std::string shape = "teapot";
    bool usable = true;
    for (int i = 1; i < argc && usable; ++i) {
        const std::string arg = argv[i];
        if (arg == "--shape" && i + 1 < argc) {
            shape = argv[++i];
            continue;
        }
        const int size = std::atoi(arg.c_str());
        usable = size >= 8 && size <= 8192;
        sizes.push_back(size);
    }
    if (!usable || (shape != "teapot" && shape != "sphere" && shape != "torus" && shape != "exact-torus" && shape != "squashed")) {
        std::fprintf(stderr, "usage: %s [--shape teapot|sphere|torus|exact-torus|squashed] [SIZE ...] (8 to 8192 px)\n", argv[0]);
        return 2;
    }
    if (sizes.empty()) sizes = {64, 256, 1024};
    HeadlessGl gl = create_headless_context();
    gl::PhongRenderer renderer;
    for (const int size : sizes)
    for (const float sh : {4.0f, 256.0f, 100000.0f})
    for (const bool spots : {false, true})
    for (const bool above : {false, true}) {
        Scene scene;
        scene.shape = shape == "teapot" ? Shape::Teapot : shape == "torus" || shape == "exact-torus" ? Shape::Torus : Shape::Sphere;
        if (shape == "squashed") scene.transform.scale = {1.0, 0.5, 1.0};
        scene.material.shininess = sh;
        scene.quality.max_error = 0;
        scene.quality.auto_tessellation = false;
        scene.quality.frequency = ShadingFrequency::Fragment;
        if (spots) scene.lights = budget_spot_lights();
        if (above) {
            scene.camera.elevation_deg = 40;
            scene.camera.azimuth_deg = 30;
        }
        const gl::OffscreenTarget target(size, size);
        const ReferenceImage truth = render_reference(scene, size, size, ReferenceGeometry::Analytic);
        const Image expected = encode_reference(truth, scene.output);
        const std::vector<PixelRegion> regions = reference_regions(truth);
        const double radius = projected_radius_px(scene, size, size);
        std::printf("%5d px, sh %6g, %s, %s:", size, double(sh), spots ? "point + 2 spots" : "default light  ",
                    above ? "from above" : "default   ");
        for (int level = shape == "exact-torus" ? 2 : 3; level <= kMaxTessellation; ++level) {
            Scene drawn = scene;
            drawn.quality.exact_teapot = scene.shape == Shape::Teapot;
            drawn.quality.exact_torus = shape == "exact-torus";
            drawn.tessellation = level;
            renderer.render(drawn, target);
            const int error = compare_images(target.read_pixels(), expected, regions).interior.max_delta;
            // (The sagitta as the budget takes it, for the unscaled shape.)
            const double sagitta = level_sagitta(scene.shape, level);
            std::printf("  L%d %3d (%.2f px)", level, error, radius * sagitta);
        }
        std::printf("\n");
        std::fflush(stdout);
    }
    return 0;
}

// Where a quality's error lies: draws a preset at one quality, renders the analytic truth and
// the same quality's reference, and writes the three pictures and a map of |delta| against the
// truth (interior pixels red, brighter the larger, silhouette pixels blue), with the GPU's
// interior max against the same quality's reference and the interior's largest errors against
// the truth printed where they are.
//   phonglab_error_map_probe PRESET WxH FREQUENCY LEVEL OUT_PREFIX
// (FREQUENCY flat, vertex or fragment; LEVEL 0-7, exact for the ray-cast sphere, or exact:N for
// the exact teapot or torus on level N's triangles.)
#include "core/imaging/image_compare.hpp"
#include "core/imaging/png_io.hpp"
#include "core/scene/params.hpp"
#include "presets/preset_io.hpp"
#include "renderer/gl/offscreen_target.hpp"
#include "renderer/gl/phong_renderer.hpp"
#include "renderer/headless/headless_context.hpp"
#include "renderer/reference/reference_renderer.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <tuple>
#include <vector>

using namespace phonglab;

int main(int argc, char** argv) {
    if (argc != 6) {
        std::fprintf(stderr, "usage: %s PRESET WxH FREQUENCY LEVEL OUT_PREFIX\n", argv[0]);
        return 2;
    }
    auto preset = load_preset(argv[1]);
    if (!preset) {
        std::fprintf(stderr, "%s\n", preset.error().message.c_str());
        return 1;
    }
    int width = 0, height = 0;
    if (std::sscanf(argv[2], "%dx%d", &width, &height) != 2 || width < 1 || height < 1) return 2;
    Scene scene = preset->scene;
    scene.quality.max_error = 0;
    scene.quality.auto_tessellation = false;
    const std::string frequency = argv[3], level = argv[4], prefix = argv[5];
    scene.quality.frequency = frequency == "flat" ? ShadingFrequency::Flat
                              : frequency == "vertex" ? ShadingFrequency::Vertex
                                                      : ShadingFrequency::Fragment;
    // "exact": the exact sphere; "exact:N": the exact teapot or torus on level N's triangles.
    scene.quality.exact_sphere = level == "exact";
    scene.quality.exact_teapot = scene.quality.exact_torus = level.rfind("exact:", 0) == 0;
    if (level != "exact") scene.tessellation = std::atoi(level.c_str() + (scene.quality.exact_teapot ? 6 : 0));

    HeadlessGl gl = create_headless_context();
    const gl::OffscreenTarget target(width, height);
    gl::PhongRenderer renderer;
    renderer.render(scene, target);
    const Image drawn = target.read_pixels();
    const ReferenceImage truth = render_reference(scene, width, height, ReferenceGeometry::Analytic);
    const Image expected = encode_reference(truth, scene.output);
    const std::vector<PixelRegion> regions = reference_regions(truth);

    Image map(width, height);
    std::vector<std::tuple<int, int, int>> worst;  // delta, x, y
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            const std::uint8_t* a = drawn.at(x, y);
            const std::uint8_t* b = expected.at(x, y);
            int delta = 0;
            for (int c = 0; c < 3; ++c) delta = std::max(delta, std::abs(int(a[c]) - int(b[c])));
            std::uint8_t* m = map.at(x, y);
            const PixelRegion r = regions[truth.index(x, y)];
            const int shade = std::min(255, delta == 0 ? 0 : 40 + delta * 8);
            m[0] = r == PixelRegion::Interior ? std::uint8_t(shade) : 0;
            m[1] = r == PixelRegion::Interior ? std::uint8_t(delta == 0 ? 30 : 0) : 0;
            m[2] = r == PixelRegion::Silhouette ? std::uint8_t(std::max(60, shade)) : 0;
            m[3] = 255;
            if (r == PixelRegion::Interior) worst.emplace_back(delta, x, y);
        }
    }
    // The same quality's reference (the triangles drawn, in double): what the GPU's arithmetic adds.
    const Image same = encode_reference(render_reference(scene, width, height, ReferenceGeometry::SameTriangles), scene.output);
    int same_max = 0;
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            if (regions[truth.index(x, y)] != PixelRegion::Interior) continue;
            for (int c = 0; c < 3; ++c) same_max = std::max(same_max, std::abs(int(drawn.at(x, y)[c]) - int(same.at(x, y)[c])));
        }
    }
    std::printf("interior max against the same quality's reference: %d\n", same_max);
    if (!write_png(prefix + "-same.png", same)) return 1;
    std::sort(worst.rbegin(), worst.rend());
    for (std::size_t i = 0; i < std::min<std::size_t>(10, worst.size()); ++i) {
        std::printf("interior |delta| %d at (%d, %d)\n", std::get<0>(worst[i]), std::get<1>(worst[i]),
                    std::get<2>(worst[i]));
    }
    for (const auto& [name, image] : {std::pair("drawn", &drawn), std::pair("truth", &expected), std::pair("delta", static_cast<const Image*>(&map))}) {
        if (!write_png(prefix + "-" + name + ".png", *image)) return 1;
    }
    return 0;
}

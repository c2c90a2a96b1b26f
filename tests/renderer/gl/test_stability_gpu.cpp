// The model at the extremes on the GPU (README "At the extremes"): the sweeps of
// renderer/reference/stability.hpp through the shading probe, with the material and light as uniforms,
// as folded constants, and with everything folded; random inputs from the whole domain; the
// stable power against the naive one; and whole pictures at extreme shininesses, lights and
// scales, in uniform and folded programs, against the double reference.
//
// Tolerances: probe results are 32-bit floats, held to stability::within() (4e-6 of the
// point's colour scale plus the inputs' own conditioning) against double on the same float
// inputs; pictures to 2 levels in the interior and 0 in the background, as
// test_phong_vs_reference.cpp (llvmpipe, Mesa 22.3).
#include "tests/support/gl_test_support.hpp"

#include "renderer/gl/phong_renderer.hpp"
#include "renderer/gl/renderer_seams.hpp"
#include "renderer/gl/shading_probe.hpp"
#include "core/imaging/image_compare.hpp"
#include "core/scene/params.hpp"
#include "renderer/reference/reference_renderer.hpp"
#include "renderer/reference/stability.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

namespace phonglab {
namespace {

using gl::ProbeFolding;
using gl::ProbeSettings;
using stability::Group;
using stability::ShadingInput;

std::vector<ShadingInput> inputs_of(const Group& g) {
    std::vector<ShadingInput> inputs;
    for (const stability::Point& p : g.points) inputs.push_back(p.input);
    return inputs;
}

// Every point of every group through the probe; returns the results, one vector per group.
std::vector<std::vector<glm::vec4>> check_on_gpu(const std::vector<Group>& groups, ProbeFolding folding) {
    testing::gl_context();
    gl::ShadingProbe probe;
    std::vector<std::vector<glm::vec4>> all;
    int failures = 0, points = 0;
    for (const Group& g : groups) {
        ProbeSettings settings;
        settings.specular = g.specular;
        settings.folding = folding;
        const std::vector<glm::vec4> results = probe.evaluate(g.material, g.light, inputs_of(g), settings);
        for (std::size_t i = 0; i < g.points.size(); ++i) {
            ++points;
            std::string why;
            if (!stability::within(stability::expected(g, g.points[i]), glm::dvec3(glm::vec3(results[i])),
                                   double(results[i].w), &why) &&
                ++failures <= 10) {
                ADD_FAILURE() << g.name << " / " << g.points[i].name << ": " << why;
            }
        }
        all.push_back(results);
    }
    EXPECT_EQ(failures, 0) << "of " << points << " points";
    return all;
}

TEST(StabilityGpu, EveryExtremeWithUniforms) {
    check_on_gpu(stability::extreme_groups(), ProbeFolding::Uniforms);
}

TEST(StabilityGpu, FoldedConstantsGiveWhatUniformsGive) {
    // The Phong groups at default colours with the light at 45 degrees, at the horizon and
    // behind: one program each, material and light folded.
    std::vector<Group> groups;
    for (Group& g : stability::extreme_groups()) {
        const bool light = g.name.ends_with("light 45deg") || g.name.ends_with("light horizon") ||
                           g.name.ends_with("light behind");
        if (g.specular == SpecularModel::Phong && light) groups.push_back(std::move(g));
    }
    ASSERT_EQ(groups.size(), 21u);
    const auto folded = check_on_gpu(groups, ProbeFolding::Scene);
    const auto uniforms = check_on_gpu(groups, ProbeFolding::Uniforms);
    std::size_t identical = 0, total = 0;
    for (std::size_t g = 0; g < groups.size(); ++g) {
        for (std::size_t i = 0; i < folded[g].size(); ++i, ++total) identical += folded[g][i] == uniforms[g][i];
    }
    std::cout << "[stability-gpu] folded material and light: " << identical << " of " << total
              << " results bit-identical to the uniform program's" << std::endl;
}

TEST(StabilityGpu, EverythingFoldedOnePointAtATime) {
    // One program per point, so every operation may be folded at compile time: the unit
    // normal's four views at each swept shininess, and every kind of normal once.
    std::vector<Group> groups;
    for (Group& g : stability::extreme_singles()) {
        std::vector<stability::Point> kept;
        for (stability::Point& p : g.points) {
            const bool unit = p.name.rfind("unit n", 0) == 0;
            if ((unit && g.name.find("light 45deg") != std::string::npos) ||
                (g.name.find("sh 32,") != std::string::npos && p.name.find("v along r") != std::string::npos) ||
                (g.name == "Phong, sh 1, light 45deg" && p.name.find("v along r") != std::string::npos)) {
                kept.push_back(std::move(p));
            }
        }
        g.points = std::move(kept);
        if (!g.points.empty()) groups.push_back(std::move(g));
    }
    check_on_gpu(groups, ProbeFolding::All);
}

TEST(StabilityGpu, RandomInputsFromTheWholeDomain) {
    // 48 random materials and lights x 256 points: 12,288 random evaluations.
    check_on_gpu(stability::random_groups(1213, 48, 256), ProbeFolding::Uniforms);
}

TEST(StabilityGpu, TheStablePowerKeepsItsDigitsAtHighShininess) {
    testing::gl_context();
    gl::ShadingProbe probe;
    for (double sh : {1e3, 1e4, 1e5}) {
        const std::vector<ShadingInput> inputs = stability::highlight_inputs(sh, 16384, 5);
        Material m;
        m.shininess = static_cast<float>(sh);
        Light light;
        light.direction = stability::kHighlightLight;
        stability::PowerError error[2];
        for (PowerForm form : {PowerForm::Stable, PowerForm::Naive}) {
            ProbeSettings settings;
            settings.power = form;
            const std::vector<glm::vec4> out = probe.evaluate(m, light, inputs, settings);
            std::vector<double> specular;
            for (const glm::vec4& r : out) specular.push_back(double(r.w));
            error[int(form)] = stability::power_error(inputs, specular, sh);
        }
        std::cout << "[stability-gpu] sh " << sh << ": max |delta| naive " << error[1].max << ", stable "
                  << error[0].max << std::endl;
        EXPECT_LE(error[0].max, stability::float_tolerance(sh)) << sh;
        EXPECT_GT(error[1].max, 10 * error[0].max) << sh;
    }
}

TEST(StabilityGpu, TheOutputMappingOfTheBoundIsFiniteAndMatchesTheCpu) {
    testing::gl_context();
    gl::ShadingProbe probe;
    for (const Group& g : stability::extreme_groups()) {
        if (g.name.find("HDR") == std::string::npos || g.name.find("sh 1,") == std::string::npos) continue;
        for (ToneMap t : {ToneMap::Clamp, ToneMap::Reinhard}) {
            for (Encoding e : {Encoding::Linear, Encoding::Srgb}) {
                ProbeSettings settings;
                settings.specular = g.specular;
                settings.mapped = true;
                settings.output = {t, e};
                const std::vector<glm::vec4> out = probe.evaluate(g.material, g.light, inputs_of(g), settings);
                for (std::size_t i = 0; i < out.size(); ++i) {
                    // The mapping is monotone: the allowed range maps to the allowed range.
                    const stability::Expected x = stability::expected(g, g.points[i]);
                    const glm::dvec3 low = map_output(x.low, settings.output), high = map_output(x.high, settings.output);
                    for (int c = 0; c < 3; ++c) {
                        ASSERT_TRUE(out[i][c] >= 0.0f && out[i][c] <= 1.0f) << g.name << " / " << g.points[i].name;
                        EXPECT_GE(double(out[i][c]), low[c] - 2e-6) << g.name << " / " << g.points[i].name;
                        EXPECT_LE(double(out[i][c]), high[c] + 2e-6) << g.name << " / " << g.points[i].name;
                    }
                }
            }
        }
    }
}

// --- whole pictures -------------------------------------------------------------------------

constexpr int kProbeSize = 96;

Comparison compare_with_reference(gl::PhongRenderer& renderer, const Scene& scene, Image* picture = nullptr) {
    const Image actual = renderer.render_image(scene, kProbeSize, kProbeSize);
    const ReferenceImage reference = render_reference(scene, kProbeSize, kProbeSize, ReferenceGeometry::SameTriangles);
    const Image expected = encode_reference(reference, scene.output);
    if (picture) *picture = actual;
    return compare_images(actual, expected, classify_regions(kProbeSize, kProbeSize, reference.covered));
}

struct PictureCase {
    std::string name;
    Scene scene;
};

std::vector<PictureCase> picture_cases() {
    std::vector<PictureCase> cases;
    for (float sh : stability::swept_shininesses()) {
        for (const auto& [light_name, direction] :
             {std::pair{"light 45deg", glm::vec3(-1, 1, 1)}, std::pair{"grazing light", glm::vec3(1.0f, 0.0f, 0.0f)},
              std::pair{"light behind", glm::vec3(0.3f, 0.2f, -1.0f)}}) {
            Scene s;
            s.material.shininess = sh;
            s.lights[0].direction = direction;
            cases.push_back({"sh " + std::to_string(sh) + ", " + light_name, s});
        }
    }
    Scene hdr;
    hdr.material.diffuse = hdr.material.specular = hdr.material.ambient = hdr.material.emissive =
        glm::vec3(float(kMaxColourComponent));
    hdr.lights[0].diffuse = hdr.lights[0].specular = glm::vec3(float(kMaxColourComponent));
    hdr.output.tone_map = ToneMap::Reinhard;
    cases.push_back({"colours at the HDR bound, Reinhard", hdr});
    for (const auto& [scale_name, scale, rotation] :
         {std::tuple{"scale 1e-4", glm::dvec3(1e-4), glm::dvec3(0)},
          std::tuple{"scale 1e4 (the camera inside)", glm::dvec3(1e4), glm::dvec3(0)},
          std::tuple{"scale (1e4, 1, 1e-4)", glm::dvec3(1e4, 1, 1e-4), glm::dvec3(0)},
          std::tuple{"scale (1e-4, 1, 1) turned 60deg", glm::dvec3(1e-4, 1, 1), glm::dvec3(0, 60, 0)},
          std::tuple{"scale (3, 1e-4, 1) turned", glm::dvec3(3, 1e-4, 1), glm::dvec3(50, 20, 10)}}) {
        Scene s;
        s.transform.scale = scale;
        s.transform.rotation_deg = rotation;
        cases.push_back({scale_name, s});
    }
    return cases;
}

TEST(StabilityGpuPictures, ExtremeScenesMatchTheReferenceWithUniformsAndFoldedConstants) {
    testing::gl_context();
    gl::PhongRenderer uniforms, folded;
    gl::RendererSeams(folded).set_fold_constants(true);
    for (const PictureCase& c : picture_cases()) {
        ASSERT_TRUE(validate(c.scene).ok()) << c.name;
        Image a, b;
        const Comparison cu = compare_with_reference(uniforms, c.scene, &a);
        const Comparison cf = compare_with_reference(folded, c.scene, &b);
        for (const Comparison* cmp : {&cu, &cf}) {
            EXPECT_LE(cmp->interior.max_delta, 2) << c.name << (cmp == &cf ? " (folded)" : "") << ": " << cmp->summary();
            EXPECT_EQ(cmp->background.max_delta, 0) << c.name << ": " << cmp->summary();
        }
        const Comparison same = compare_images(a, b, std::vector<PixelRegion>(std::size_t(kProbeSize) * kProbeSize, PixelRegion::Interior));
        EXPECT_LE(same.interior.max_delta, 1) << c.name << ": uniform against folded: " << same.summary();
        if (cu.interior.max_delta > 2) testing::write_failure_images("stability-" + c.name, a, a);
    }
}

TEST(StabilityGpuPictures, ShininessGoingToZeroReachesTheShininessZeroPicture) {
    testing::gl_context();
    gl::PhongRenderer renderer;
    Scene s;
    s.material.shininess = 0.0f;
    const Image at_zero = renderer.render_image(s, kProbeSize, kProbeSize);
    const std::vector<PixelRegion> all(std::size_t(kProbeSize) * kProbeSize, PixelRegion::Interior);
    for (float sh : {1e-3f, 1e-4f, 1e-5f, 1e-6f}) {
        s.material.shininess = sh;
        const Comparison c = compare_images(renderer.render_image(s, kProbeSize, kProbeSize), at_zero, all);
        EXPECT_LE(c.interior.max_delta, 1) << sh << ": " << c.summary();
    }
}

TEST(StabilityGpuPictures, ADegenerateModelMatrixIsRefusedBeforeTheDraw) {
    testing::gl_context();
    gl::PhongRenderer renderer;
    Scene s;
    s.transform.scale = {1.0, 0.0, 1.0};
    gl::OffscreenTarget target(8, 8);
    EXPECT_THROW(renderer.render(s, target), std::invalid_argument);
    EXPECT_THROW(render_reference(s, 8, 8, ReferenceGeometry::SameTriangles), std::invalid_argument);
}

}  // namespace
}  // namespace phonglab

// The model at the extremes of its domain, on the CPU in float and double (README "At the
// extremes"): the sweeps of renderer/reference/stability.hpp, the documented values at each edge,
// continuity in shininess and across the horizon, and what the stable power buys.
#include "core/scene/camera.hpp"
#include "core/scene/params.hpp"
#include "tests/support/result_test_support.hpp"
#include "renderer/reference/phong_reference.hpp"
#include "renderer/reference/stability.hpp"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include <algorithm>
#include <cmath>
#include <utility>

namespace phonglab {
namespace {

using phonglab::testing::error_message;

using glm::dvec3;
using stability::Group;
using stability::Point;

bool finite(const dvec3& c) { return std::isfinite(c.x) && std::isfinite(c.y) && std::isfinite(c.z); }

// Every point of every group: double is finite; float is finite and within tolerance of
// double (of either one-sided value on a step).
void check_groups(const std::vector<Group>& groups) {
    int failures = 0, points = 0;
    for (const Group& g : groups) {
        for (const Point& p : g.points) {
            ++points;
            const stability::Expected e = stability::expected(g, p);
            ASSERT_TRUE(finite(e.colour)) << g.name << " / " << p.name;
            const dvec3 colour(shade_terms<float>(g.material, g.light, p.input.n, p.input.v, g.specular).sum());
            const double specular = shading_factors<float>(g.material, g.light, p.input.n, p.input.v, g.specular).y;
            std::string why;
            if (!stability::within(e, colour, specular, &why) && ++failures <= 10) {
                ADD_FAILURE() << g.name << " / " << p.name << ": " << why;
            }
        }
    }
    EXPECT_EQ(failures, 0) << "of " << points << " points";
}

TEST(StabilitySweep, EveryExtremeIsFiniteAndFloatAgreesWithDouble) {
    const std::vector<Group> groups = stability::extreme_groups();
    ASSERT_EQ(groups.size(), 2u * 2u * 7u * 7u);  // models x colours x shininesses x lights
    check_groups(groups);
}

TEST(StabilitySweep, RandomInputsFromTheWholeDomain) {
    // 400 materials and lights x 50 points: 20,000 random evaluations.
    check_groups(stability::random_groups(20261213, 400, 50));
}

// --- the documented value at each edge ----------------------------------------------------

Material white(float shininess) {
    Material m;
    m.ambient = m.emissive = glm::vec3(0.0f);
    m.diffuse = m.specular = glm::vec3(1.0f);
    m.shininess = shininess;
    return m;
}

Light light_towards(glm::vec3 direction) {
    Light l;
    l.direction = direction;
    l.ambient = glm::vec3(0.0f);
    l.diffuse = l.specular = glm::vec3(1.0f);
    return l;
}

template <class T>
glm::vec<2, T, glm::defaultp> factors(float shininess, glm::vec3 l, glm::vec3 n, glm::vec3 v) {
    return shading_factors<T>(white(shininess), light_towards(l), Vec3<T>(n), Vec3<T>(v));
}

template <class T>
class Edges : public ::testing::Test {};
using Precisions = ::testing::Types<float, double>;
TYPED_TEST_SUITE(Edges, Precisions);

TYPED_TEST(Edges, ShininessZeroIsOneWhereTheMirrorDirectionFacesTheViewerAndZeroElsewhere) {
    using T = TypeParam;
    const glm::vec3 l(0, 1, 1), n(0, 0, 1);  // r = (0, -1, 1)/sqrt2
    EXPECT_EQ(factors<T>(0, l, n, {0, -1, 3}).y, T(1));   // r.v > 0
    EXPECT_EQ(factors<T>(0, l, n, {0, 1, -1}).y, T(0));   // r.v = -1
    EXPECT_EQ(factors<T>(0, l, n, {1, 0, 0}).y, T(0));    // r.v = 0 exactly: 0^0 := 0
}

TYPED_TEST(Edges, TheCosineAtOneZeroAndMinusOne) {
    using T = TypeParam;
    const glm::vec3 l(0, 0, 1), n(0, 0, 1);  // r = l
    for (float sh : {1e-6f, 0.5f, 1.0f, 128.0f, 1e4f, 1e5f}) {
        EXPECT_EQ(factors<T>(sh, l, n, {0, 0, 5}).y, T(1)) << sh;   // r.v = 1: 1^sh
        EXPECT_EQ(factors<T>(sh, l, n, {1, 0, 0}).y, T(0)) << sh;   // r.v = 0: 0^sh
        EXPECT_EQ(factors<T>(sh, l, n, {0, 0, -1}).y, T(0)) << sh;  // r.v = -1: clamped to 0
    }
}

TYPED_TEST(Edges, LightExactlyAtTheHorizonGivesNoDiffuseAndNoHighlight) {
    using T = TypeParam;
    // n.l = 0: r = -l, and v = -l would see a full highlight without the gate.
    const auto f = factors<T>(32, {1, 0, 0}, {0, 0, 1}, {-1, 0, 0});
    EXPECT_EQ(f.x, T(0));
    EXPECT_EQ(f.y, T(0));
    // Behind: the same.
    const auto behind = factors<T>(32, {1, 0, -1}, {0, 0, 1}, {-1, 0, -1});
    EXPECT_EQ(behind.x, T(0));
    EXPECT_EQ(behind.y, T(0));
}

TYPED_TEST(Edges, TinyAndHugeNormalsKeepTheirDirection) {
    using T = TypeParam;
    const glm::vec3 l(-1, 1, 1), unit = glm::normalize(glm::vec3(0.2f, 0.3f, 1.0f)), v(0.1f, 0.2f, 1.0f);
    const auto expected = factors<T>(32, l, unit, v);
    for (float length : {1e-20f, 1e-29f, 1e20f, 1e30f}) {
        const auto f = factors<T>(32, l, unit * length, v * (1.0f / length));
        EXPECT_NEAR(double(f.x), double(expected.x), 1e-6) << length;
        EXPECT_NEAR(double(f.y), double(expected.y), 1e-5) << length;
    }
}

TYPED_TEST(Edges, ZeroAndNonFiniteVectorsHaveNoDirection) {
    using T = TypeParam;
    const T nan = std::numeric_limits<T>::quiet_NaN(), inf = std::numeric_limits<T>::infinity();
    for (const Vec3<T>& x : {Vec3<T>(0), Vec3<T>(T(1e-31), T(-1e-30), T(0)), Vec3<T>(nan, 0, 1), Vec3<T>(inf, 0, 1),
                             Vec3<T>(-inf, inf, 0)}) {
        EXPECT_EQ(Model<T>::safe_normalize(x), Vec3<T>(0));
    }
    // A normal without direction: ambient and emissive only, whatever the view.
    Material m;
    m.emissive = glm::vec3(0.25f);
    const Light light;
    const Vec3<T> c = shade_terms<T>(m, light, Vec3<T>(nan, 0, 1), Vec3<T>(0, 0, 1)).sum();
    const dvec3 expected = dvec3(light.ambient) * dvec3(m.ambient) + dvec3(m.emissive);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(double(c[i]), expected[i], 1e-7);
    // A view without direction: no highlight (the reflection has nothing to meet).
    EXPECT_EQ(factors<T>(32, {0, 0, 1}, {0, 0, 1}, {0, 0, 0}).y, T(0));
}

// What the renderer folds on the CPU once per draw is the formula it replaces: the attenuation
// as (1 / k_c) / (1 + k_l' d + k_q' d^2), the cone as (c - cos_outer) times a scale, a point
// light's distance from its normalisation.
TEST(Edges, FoldedAttenuationConeAndDistanceAreTheFormulaTheyReplace) {
    using M = Model<double>;
    for (const dvec3 k : {dvec3(1, 0, 0), dvec3(1, 0.1, 0.05), dvec3(1e-3, 0, 0), dvec3(1e-3, 2, 5), dvec3(3, 0.5, 0)}) {
        const dvec3 f = M::attenuation_folded(k);
        for (double d : {0.0, 1e-6, 0.5, 1.0, 3.7, 1e3, 1e8}) {
            const double expected = 1.0 / (k.x + k.y * d + k.z * d * d);
            EXPECT_NEAR(f.x * M::falloff_at({f.y, f.z}, d), expected, 1e-14 * expected) << k.x << " " << d;
        }
    }
    for (const auto& [inner, outer] : {std::pair(8.0, 14.0), std::pair(0.0, 90.0), std::pair(20.0, 20.5)}) {
        const double ci = std::cos(glm::radians(inner)), co = std::cos(glm::radians(outer));
        const double scale = M::spot_cone_scale(ci, co);
        for (double t = -0.2; t <= 1.2; t += 0.05) {
            const double c = co + t * (ci - co);
            const double u = std::clamp((c - co) / (ci - co), 0.0, 1.0);
            EXPECT_NEAR(M::spot_cone(c, co, scale), u * u * (3 - 2 * u), 1e-12) << inner << " " << t;
        }
    }
    // Equal cones: a hard edge.
    EXPECT_EQ(M::spot_cone_scale(0.9, 0.9), 0.0);
    EXPECT_EQ(M::spot_cone(0.9, 0.9, 0.0), 1.0);
    EXPECT_EQ(M::spot_cone(0.8999999, 0.9, 0.0), 0.0);
    for (const double length : {1e-25, 1e-10, 1.0, 7.5, 1e15, 1e30}) {
        const dvec3 x = length * dvec3(0.3, -0.4, 1.2);
        const auto unit = M::safe_normalize_length(x);
        EXPECT_NEAR(unit.w, glm::length(x), 1e-15 * glm::length(x)) << length;
        EXPECT_NEAR(glm::length(dvec3(unit)), 1.0, 1e-15) << length;
    }
    // No direction: a length within sqrt(3) of the largest component (0 and 1e-31 here), or not finite.
    EXPECT_LE(M::safe_normalize_length(dvec3(1e-31, 0, 0)).w, 1e-30);
    EXPECT_FALSE(std::isfinite(M::safe_normalize_length(dvec3(INFINITY, 0, 0)).w));
}

TEST(Edges, ColoursAtTheBoundStayFiniteThroughEveryOutputMapping) {
    const float bound = static_cast<float>(kMaxColourComponent);
    Material m;
    m.ambient = m.diffuse = m.specular = m.emissive = glm::vec3(bound);
    Light l;
    l.ambient = l.diffuse = l.specular = glm::vec3(bound);
    const Vec3<float> c = shade_terms<float>(m, l, {0, 0, 1}, {0, 0, 1}).sum();
    // 3 bound^2 + bound is the largest linear value: far below half float's 65504 (RGBA16F).
    EXPECT_LE(double(c.x), 3 * kMaxColourComponent * kMaxColourComponent + kMaxColourComponent);
    EXPECT_LT(3 * kMaxColourComponent * kMaxColourComponent + kMaxColourComponent, 65504.0);
    for (ToneMap t : {ToneMap::Clamp, ToneMap::Reinhard}) {
        for (Encoding e : {Encoding::Linear, Encoding::Srgb}) {
            const Vec3<float> out = map_output(c, OutputSettings{t, e});
            EXPECT_TRUE(out.x >= 0.0f && out.x <= 1.0f) << out.x;
        }
    }
}

// --- continuity ---------------------------------------------------------------------------

TYPED_TEST(Edges, ShininessGoingToZeroReachesShininessZeroSmoothly) {
    using T = TypeParam;
    const glm::vec3 l = stability::kHighlightLight;
    int checked = 0;
    for (const stability::ShadingInput& in : stability::highlight_inputs(20.0, 200, 7)) {
        // |x^sh - x^0| = |1 - e^(sh ln x)| <= sh |ln x|: the image at sh -> 0 approaches sh = 0.
        const double x = std::max(double(shading_factors<double>(white(1), light_towards(l), dvec3(in.n), dvec3(in.v)).y), 0.0);
        if (!(x > 1e-6)) continue;  // at the r.v = 0 step itself, rounding decides
        const T at_zero = factors<T>(0.0f, l, in.n, in.v).y;
        double previous = 1.0;
        for (float sh : {1e-2f, 1e-3f, 1e-4f, 1e-5f, 1e-6f}) {
            const double gap = std::abs(double(factors<T>(sh, l, in.n, in.v).y) - double(at_zero));
            EXPECT_LE(gap, double(sh) * std::abs(std::log(x)) * 1.01 + 1e-6) << sh;
            EXPECT_LE(gap, previous + 1e-7);
            previous = gap;
        }
        ++checked;
    }
    EXPECT_GT(checked, 100);
}

TYPED_TEST(Edges, CrossingTheHorizonJumpsOnlyByTheDocumentedHighlight) {
    using T = TypeParam;
    // The light tilts from 0.02 rad above the horizon to 0.02 below, in 1e-4 rad steps. The
    // diffuse factor sin(elevation) is continuous; the specular term drops from its value at
    // n.l -> 0+, max(-l.v, 0)^sh, to 0 at the crossing, and nowhere else.
    const glm::vec3 n(0, 0, 1);
    const glm::vec3 v = glm::normalize(glm::vec3(-1.0f, 0.0f, 0.05f));
    for (float sh : {1.0f, 8.0f, 128.0f}) {
        double previous_diffuse = 0, previous_specular = 0;
        int jumps = 0;
        for (int k = 200; k >= -200; --k) {
            const double elevation = k * 1e-4;
            const glm::vec3 l(float(std::cos(elevation)), 0.0f, float(std::sin(elevation)));
            const auto f = factors<T>(sh, l, n, v);
            if (k < 200) {
                EXPECT_LE(std::abs(double(f.x) - previous_diffuse), 1.01e-4) << k;
                const double step = std::abs(double(f.y) - previous_specular);
                if (k == 0) {
                    // The jump: the whole highlight at n.l -> 0+ (r -> -l), here (-l.v)^sh.
                    const double documented = std::pow(std::max(-double(glm::dot(glm::vec3(1, 0, 0), v)), 0.0), sh);
                    EXPECT_NEAR(step, documented, 0.02 * documented + 1e-5) << sh;
                    ++jumps;
                } else {
                    EXPECT_LE(step, 0.02 * sh * 1e-4 * 60 + 1e-5) << "sh " << sh << " k " << k;
                }
            }
            previous_diffuse = f.x;
            previous_specular = f.y;
        }
        EXPECT_EQ(jumps, 1);
    }
}

// --- the stable power ----------------------------------------------------------------------

TEST(StablePower, IsAccurateWhereTheNaiveFormLosesDigits) {
    // Float evaluation of the specular factor against double, over the highlight of each
    // shininess. The naive error grows like 1e-7 sh; the stable one like 1e-7 sqrt(sh).
    for (double sh : {1e3, 1e4, 1e5}) {
        const std::vector<stability::ShadingInput> inputs = stability::highlight_inputs(sh, 20000, 11);
        const stability::PowerError naive =
            stability::power_error(inputs, stability::cpu_float_specular(inputs, sh, PowerForm::Naive), sh);
        const stability::PowerError stable =
            stability::power_error(inputs, stability::cpu_float_specular(inputs, sh, PowerForm::Stable), sh);
        EXPECT_LE(stable.max, stability::float_tolerance(sh)) << sh;
        EXPECT_GT(naive.max, 10 * stable.max) << sh;
        EXPECT_GT(naive.max, 2e-8 * sh) << sh;  // the naive form really is that bad
    }
}

TEST(StablePower, LogOfOneMinusIsAccurateOnBothSidesOfTheSeriesLimit) {
    using M = Model<double>;
    // The series (below 1/16) to 4e-16 relative; the logarithm above it to the rounding of
    // 1 - d (1.1e-16 absolute, so 2e-15 relative at d = 1/16).
    for (double d : {0.0, 1e-300, 1e-12, 1e-6, 0.01, 0.0624999}) {
        EXPECT_NEAR(M::log_one_minus(d), std::log1p(-d), 4e-16 * std::abs(std::log1p(-d)) + 1e-300) << d;
    }
    for (double d : {0.0625, 0.0625001, 0.5, 0.999}) {
        EXPECT_NEAR(M::log_one_minus(d), std::log1p(-d), 2e-15 * std::abs(std::log1p(-d))) << d;
    }
    // In float the series has six terms (what the shaders compile): within float's rounding of
    // the double value below the limit too.
    for (float d : {1e-30f, 1e-12f, 1e-6f, 0.01f, 0.03f, 0.0624999f}) {
        const double exact = std::log1p(-double(d));
        EXPECT_NEAR(double(Model<float>::log_one_minus(d)), exact, 2.4e-7 * std::abs(exact)) << d;
    }
    EXPECT_EQ(M::pow_one_minus(1.0, 5.0), 0.0);
    EXPECT_EQ(M::pow_one_minus(2.0, 0.0), 0.0);  // x = -1: max(x, 0)^0 = 0^0 := 0
    EXPECT_EQ(M::pow_one_minus(0.5, 0.0), 1.0);
    EXPECT_EQ(M::pow_one_minus(std::nan(""), 3.0), 0.0);
}

// --- the boundary of the domain ------------------------------------------------------------

TEST(Domain, ADegenerateModelMatrixIsRefusedBeforeAnythingIsInverted) {
    Transform t;
    t.scale = {1e-4, 1e-4, 1e-4};  // the smallest valid volume
    EXPECT_TRUE(check_model_matrix(model_matrix(t)).ok());
    t.scale = {1e-4, 1e4, 1e-4};  // strongly non-uniform: fine
    t.rotation_deg = {30, 60, 10};
    EXPECT_TRUE(check_model_matrix(model_matrix(t)).ok());
    t.scale = {0, 1, 1};
    EXPECT_EQ(error_message(check_model_matrix(model_matrix(t))),
              "the model matrix is degenerate: |det| = 0 is below 1e-13, too small to invert");
    t.scale = {1, 1, 1};
    t.translation = {std::nan(""), 0, 0};
    EXPECT_EQ(error_message(check_model_matrix(model_matrix(t))), "the model matrix has a non-finite entry");

    Scene scene;
    scene.transform.scale = {1e-5, 1, 1};
    EXPECT_EQ(error_message(validate(scene)),
              "view.model.scale: component [0] must be a number in [0.0001, 10000], got 1e-05");
    scene.transform.scale = {1e-4, 1e-4, 1e-4};
    EXPECT_TRUE(validate(scene).ok());
}

TEST(Domain, ShininessAndLightBounds) {
    Scene scene;
    scene.material.shininess = static_cast<float>(kMaxShininess);
    EXPECT_TRUE(validate(scene).ok());
    scene.material.shininess = 2e5f;
    EXPECT_EQ(error_message(validate(scene)), "material.shininess: must be a number in [0, 100000], got 200000");
    scene = Scene{};
    scene.lights[0].direction = {1e-31f, -9e-31f, 0.0f};
    EXPECT_EQ(error_message(validate(scene)),
              "light.direction: must be a non-zero direction (a component larger than 1e-30 in size)");
    scene.lights[0].direction = {2e-30f, 0.0f, 0.0f};
    EXPECT_TRUE(validate(scene).ok());
    scene.lights[0].direction = {9e29f, -9e29f, 0.0f};  // 1e30f rounds above 1e30
    EXPECT_TRUE(validate(scene).ok());
}

}  // namespace
}  // namespace phonglab

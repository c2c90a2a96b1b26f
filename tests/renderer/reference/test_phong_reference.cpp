// shade() against values computed by hand, term by term, in float and double.
#include "renderer/reference/phong_reference.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace phonglab {
namespace {

Material black_material() {
    Material m;
    m.ambient = m.diffuse = m.specular = m.emissive = glm::vec3(0.0f);
    m.shininess = 8.0f;
    return m;
}

Light black_light(glm::vec3 direction) {
    Light l;
    l.direction = direction;
    l.ambient = l.diffuse = l.specular = glm::vec3(0.0f);
    return l;
}

template <class T>
class ShadeTest : public ::testing::Test {
protected:
    // Float carries ~1e-7 relative error through a few operations; double ~1e-16.
    static constexpr double kTolerance = std::is_same_v<T, float> ? 2e-6 : 1e-14;
    void expect_near(const Vec3<T>& actual, glm::dvec3 expected) {
        for (int i = 0; i < 3; ++i) {
            EXPECT_NEAR(double(actual[i]), expected[i], kTolerance) << "component " << i;
        }
    }
    const Vec3<T> up{T(0), T(0), T(1)};
};
using Precisions = ::testing::Types<float, double>;
TYPED_TEST_SUITE(ShadeTest, Precisions);

TYPED_TEST(ShadeTest, DiffuseAloneHeadOnIsProductOfColours) {
    using T = TypeParam;
    Material m = black_material();
    m.diffuse = {0.5f, 0.25f, 1.0f};
    Light l = black_light({0, 0, 5});  // not unit length: shade normalises
    l.diffuse = {1.0f, 2.0f, 0.5f};
    this->expect_near(shade<T>(m, l, this->up, this->up), {0.5, 0.5, 0.5});
}

TYPED_TEST(ShadeTest, DiffuseAloneAt45DegreesIsScaledByCosine) {
    using T = TypeParam;
    Material m = black_material();
    m.diffuse = {1.0f, 0.5f, 0.25f};
    Light l = black_light({0, 1, 1});
    l.diffuse = {1, 1, 1};
    const double c = 1.0 / std::sqrt(2.0);
    this->expect_near(shade<T>(m, l, this->up, this->up), {c, 0.5 * c, 0.25 * c});
}

TYPED_TEST(ShadeTest, SpecularAloneFollowsReflectedRay) {
    using T = TypeParam;
    // l = (0,1,1)/sqrt2, n = z: n.l = 1/sqrt2, r = 2n(n.l) - l = (0,-1,1)/sqrt2,
    // v = z: r.v = 1/sqrt2, (1/sqrt2)^8 = 1/16.
    Material m = black_material();
    m.specular = {1.0f, 0.5f, 2.0f};
    m.shininess = 8.0f;
    Light l = black_light({0, 1, 1});
    l.specular = {0.5f, 1.0f, 1.0f};
    this->expect_near(shade<T>(m, l, this->up, this->up), {0.5 / 16, 0.5 / 16, 2.0 / 16});
    // Looking straight down the mirror direction gives the full highlight.
    const Vec3<T> mirror{T(0), T(-1), T(1)};
    this->expect_near(shade<T>(m, l, this->up, mirror), {0.5, 0.5, 2.0});
}

TYPED_TEST(ShadeTest, AmbientAloneIgnoresGeometry) {
    using T = TypeParam;
    Material m = black_material();
    m.ambient = {0.25f, 0.5f, 0.75f};
    Light l = black_light({0, 0, -1});  // light from behind: still ambient
    l.ambient = {0.5f, 0.5f, 0.25f};
    this->expect_near(shade<T>(m, l, this->up, this->up), {0.125, 0.25, 0.1875});
}

TYPED_TEST(ShadeTest, EmissiveAloneIsAdded) {
    using T = TypeParam;
    Material m = black_material();
    m.emissive = {0.25f, 0.0f, 3.0f};  // HDR emission survives shading
    this->expect_near(shade<T>(m, black_light({0, 0, -1}), this->up, this->up), {0.25, 0.0, 3.0});
}

TYPED_TEST(ShadeTest, AllFourTermsAddUp) {
    using T = TypeParam;
    Material m;
    m.ambient = {0.1f, 0.2f, 0.3f};
    m.diffuse = {0.5f, 0.5f, 0.5f};
    m.specular = {1.0f, 1.0f, 1.0f};
    m.emissive = {0.01f, 0.02f, 0.03f};
    m.shininess = 8.0f;
    Light l;
    l.direction = {0, 1, 1};
    l.ambient = {1, 1, 1};
    l.diffuse = {1, 1, 1};
    l.specular = {1, 1, 1};
    const double c = 1.0 / std::sqrt(2.0);
    const double f = double(0.01f), g = double(0.02f), h = double(0.03f);
    const double a0 = double(0.1f), a1 = double(0.2f), a2 = double(0.3f);
    this->expect_near(shade<T>(m, l, this->up, this->up),
                      {0.5 * c + 1.0 / 16 + a0 + f, 0.5 * c + 1.0 / 16 + a1 + g,
                       0.5 * c + 1.0 / 16 + a2 + h});
    const PhongTerms<T> terms = shade_terms<T>(m, l, this->up, this->up);
    this->expect_near(terms.diffuse, {0.5 * c, 0.5 * c, 0.5 * c});
    this->expect_near(terms.specular, {1.0 / 16, 1.0 / 16, 1.0 / 16});
}

TYPED_TEST(ShadeTest, NoHighlightOnTheUnlitSide) {
    using T = TypeParam;
    Material m = black_material();
    m.specular = m.diffuse = glm::vec3(1.0f);
    m.shininess = 1.0f;
    // Grazing light: n.l = 0, so r = -l; a viewer along -l would see r.v = 1 without the gate.
    Light l = black_light({1, 0, 0});
    l.specular = l.diffuse = glm::vec3(1.0f);
    const Vec3<T> along_minus_l{T(-1), T(0), T(0)};
    this->expect_near(shade<T>(m, l, this->up, along_minus_l), {0, 0, 0});
    // Light from behind the surface.
    l.direction = {0.0f, 0.3f, -1.0f};
    this->expect_near(shade<T>(m, l, this->up, this->up), {0, 0, 0});
}

TYPED_TEST(ShadeTest, ShininessZeroIsFlatSpecularWhereTheMirrorDirectionFacesTheViewer) {
    using T = TypeParam;
    Material m = black_material();
    m.specular = {0.5f, 0.5f, 0.5f};
    m.shininess = 0.0f;
    Light l = black_light({0, 1, 1});
    l.specular = glm::vec3(1.0f);
    // r.v > 0: x^0 = 1. r.v < 0 (the viewer opposite the mirror direction): max(r.v, 0)^0 is
    // 0^0 := 0, the limit of 0^sh as sh goes to 0, so shininess 0 is that limit of the image.
    this->expect_near(shade<T>(m, l, this->up, this->up), {0.5, 0.5, 0.5});
    const Vec3<T> away{T(0), T(1), T(-1)};
    this->expect_near(shade<T>(m, l, this->up, away), {0.0, 0.0, 0.0});
}

TYPED_TEST(ShadeTest, ZeroVectorsGiveAmbientAndEmissiveOnlyAndNoNaN) {
    using T = TypeParam;
    Material m;  // defaults: every term non-zero except emission
    m.emissive = {0.1f, 0.1f, 0.1f};
    Light l;
    const Vec3<T> zero{T(0)};
    const Vec3<T> result = shade<T>(m, l, zero, this->up);
    const glm::dvec3 expected = glm::dvec3(l.ambient) * glm::dvec3(m.ambient) + glm::dvec3(m.emissive);
    this->expect_near(result, expected);
    const Vec3<T> tiny{T(1e-31), T(-1e-31), T(0)};  // components at most 1e-30: no direction
    this->expect_near(shade<T>(m, l, tiny, zero), expected);
    Light no_direction = l;
    no_direction.direction = glm::vec3(0.0f);
    this->expect_near(shade<T>(m, no_direction, this->up, this->up), expected);
}

TEST(SafePow, DefinesZeroToTheZeroAsTheLimitFromAbove) {
    EXPECT_EQ(safe_pow(0.0, 0.0), 0.0);
    EXPECT_EQ(safe_pow(0.0, 5.0), 0.0);
    EXPECT_EQ(safe_pow(0.0f, 0.0f), 0.0f);
    EXPECT_EQ(safe_pow(-0.5f, 2.0f), 0.0f);  // never a NaN from a negative base
    EXPECT_EQ(safe_pow(0.5f, 0.0f), 1.0f);
    EXPECT_DOUBLE_EQ(safe_pow(0.5, 2.0), 0.25);
}

TEST(OutputMapping, ClampReinhardAndSrgb) {
    OutputSettings clamp{ToneMap::Clamp, Encoding::Linear};
    EXPECT_EQ(map_output(glm::dvec3(2.0, 0.5, -1.0), clamp), glm::dvec3(1.0, 0.5, 0.0));
    OutputSettings reinhard{ToneMap::Reinhard, Encoding::Linear};
    EXPECT_EQ(map_output(glm::dvec3(1.0, 3.0, 0.0), reinhard), glm::dvec3(0.5, 0.75, 0.0));
    OutputSettings srgb{ToneMap::Clamp, Encoding::Srgb};
    const glm::dvec3 encoded = map_output(glm::dvec3(0.0, 0.002, 0.5), srgb);
    EXPECT_EQ(encoded.x, 0.0);
    EXPECT_NEAR(encoded.y, 0.002 * 12.92, 1e-15);
    EXPECT_NEAR(encoded.z, 0.7353569830524495, 1e-12);  // 1.055 * 0.5^(1/2.4) - 0.055
    EXPECT_EQ(quantize_unorm8(0.5), 128);  // 127.5 rounds to nearest, away from zero
    EXPECT_EQ(quantize_unorm8(1.7), 255);
    EXPECT_EQ(quantize_unorm8(-0.1), 0);
}

}  // namespace
}  // namespace phonglab

#include "renderer/params.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>

namespace phonglab {
namespace {

TEST(ParamTable, CoversEveryParameterOnceWithSaneRanges) {
    std::set<ParamId> seen;
    std::set<std::string_view> keys;
    for (const ParamSpec& spec : param_table()) {
        EXPECT_TRUE(seen.insert(spec.id).second) << spec.key;
        EXPECT_TRUE(keys.insert(spec.key).second) << spec.key;
        EXPECT_LT(spec.min, spec.max) << spec.key;
        EXPECT_FALSE(spec.label.empty()) << spec.key;
        EXPECT_EQ(&param_spec(spec.id), &spec);
    }
    EXPECT_EQ(seen.size(), std::size_t(ParamId::Background) + 1);
    EXPECT_EQ(param_spec(ParamId::MaterialSpecular).symbol, "m_s");
    EXPECT_EQ(param_spec(ParamId::LightAmbient).symbol, "s_a");
    EXPECT_TRUE(param_spec(ParamId::Shininess).logarithmic);
}

TEST(ParamTable, DefaultsAreInsideTheirRanges) {
    EXPECT_EQ(validate(Scene{}), std::nullopt);
    for (const ParamSpec& spec : param_table()) {
        const glm::dvec3 value = default_param(spec.id);
        const int components = is_vector(spec.kind) ? 3 : 1;
        for (int i = 0; i < components; ++i) {
            EXPECT_GE(value[i], spec.min) << spec.key;
            EXPECT_LE(value[i], spec.max) << spec.key;
        }
    }
}

TEST(ParamTable, GetAndSetRoundTripEveryParameter) {
    for (const ParamSpec& spec : param_table()) {
        Scene scene;
        glm::dvec3 value = is_vector(spec.kind) ? glm::dvec3(0.25, 0.5, 2.0) : glm::dvec3(2.0, 0, 0);
        set_param(scene, spec.id, value);
        EXPECT_EQ(get_param(scene, spec.id), value) << spec.key;
        EXPECT_NE(scene, Scene{}) << spec.key << " did not change the scene";
    }
}

TEST(ParamValidation, RefusesOutOfRangeAndNonFiniteValues) {
    const ParamSpec& sh = param_spec(ParamId::Shininess);
    EXPECT_EQ(check_scalar(sh, 0.0), std::nullopt);
    EXPECT_EQ(check_scalar(sh, kMaxShininess), std::nullopt);
    EXPECT_EQ(*check_scalar(sh, -1.0), "must be a number in [0, 100000], got -1");
    EXPECT_TRUE(check_scalar(sh, std::nextafter(kMaxShininess, 1e9)).has_value());
    EXPECT_TRUE(check_scalar(sh, std::numeric_limits<double>::quiet_NaN()).has_value());
    EXPECT_TRUE(check_scalar(sh, std::numeric_limits<double>::infinity()).has_value());
    const ParamSpec& level = param_spec(ParamId::Tessellation);
    EXPECT_EQ(*check_scalar(level, 2.5), "must be an integer in [0, 7], got 2.5");
    const ParamSpec& colour = param_spec(ParamId::MaterialDiffuse);
    EXPECT_EQ(*check_vec3(colour, {0.5, -0.1, 0.5}), "component [1] must be a number in [0, 64], got -0.1");
    EXPECT_EQ(check_vec3(colour, {0.0, 64.0, 1.5}), std::nullopt);  // HDR up to the bound
    const ParamSpec& direction = param_spec(ParamId::LightDirection);
    EXPECT_EQ(*check_vec3(direction, {0, 0, 0}), "must be a non-zero direction (a component larger than 1e-30 in size)");
}

TEST(ParamValidation, ValidateNamesTheKey) {
    Scene scene;
    scene.material.shininess = -3.0f;
    EXPECT_EQ(*validate(scene), "material.shininess: must be a number in [0, 100000], got -3");
    scene = Scene{};
    scene.model.scale = {1.0, 0.0, 1.0};
    EXPECT_EQ(validate(scene)->rfind("view.model.scale: component [1]", 0), 0u);
}

}  // namespace
}  // namespace phonglab

#include "core/scene/params.hpp"
#include "tests/support/result_test_support.hpp"

#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <limits>
#include <set>
#include <string>
#include <vector>

namespace phonglab {
namespace {

using phonglab::testing::error_message;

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
    EXPECT_EQ(seen.size(), std::size_t(ParamId::MaxEdgeError) + 1);
    EXPECT_EQ(param_spec(ParamId::MaterialSpecular).symbol, "m_s");
    EXPECT_EQ(param_spec(ParamId::LightAmbient).symbol, "s_a");
    EXPECT_TRUE(param_spec(ParamId::Shininess).logarithmic);
    // The shininess slider travels over the values people use; the range is wider.
    EXPECT_EQ(slider_range(param_spec(ParamId::Shininess)), (std::pair<double, double>{1.0, 2048.0}));
    for (const ParamSpec& spec : param_table()) {
        const auto [low, high] = slider_range(spec);
        EXPECT_GE(low, spec.min) << spec.key;
        EXPECT_LE(high, spec.max) << spec.key;
        EXPECT_LT(low, high) << spec.key;
    }
}

TEST(ParamTable, DefaultsAreInsideTheirRanges) {
    EXPECT_TRUE(validate(Scene{}).ok());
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
    EXPECT_TRUE(check_scalar(sh, 0.0).ok());
    EXPECT_TRUE(check_scalar(sh, kMaxShininess).ok());
    EXPECT_EQ(error_message(check_scalar(sh, -1.0)), "must be a number in [0, 100000], got -1");
    EXPECT_FALSE(check_scalar(sh, std::nextafter(kMaxShininess, 1e9)).ok());
    EXPECT_FALSE(check_scalar(sh, std::numeric_limits<double>::quiet_NaN()).ok());
    EXPECT_FALSE(check_scalar(sh, std::numeric_limits<double>::infinity()).ok());
    const ParamSpec& level = param_spec(ParamId::Tessellation);
    EXPECT_EQ(error_message(check_scalar(level, 2.5)), "must be an integer in [0, 7], got 2.5");
    const ParamSpec& colour = param_spec(ParamId::MaterialDiffuse);
    EXPECT_EQ(error_message(check_vec3(colour, {0.5, -0.1, 0.5})), "component [1] must be a number in [0, 64], got -0.1");
    EXPECT_TRUE(check_vec3(colour, {0.0, 64.0, 1.5}).ok());  // HDR up to the bound
    const ParamSpec& direction = param_spec(ParamId::LightDirection);
    EXPECT_EQ(error_message(check_vec3(direction, {0, 0, 0})), "must be a non-zero direction (a component larger than 1e-30 in size)");
}

TEST(ParamValidation, ValidateNamesTheKey) {
    Scene scene;
    scene.material.shininess = -3.0f;
    EXPECT_EQ(error_message(validate(scene)), "material.shininess: must be a number in [0, 100000], got -3");
    scene = Scene{};
    scene.transform.scale = {1.0, 0.0, 1.0};
    EXPECT_EQ(error_message(validate(scene)).rfind("view.model.scale: component [1]", 0), 0u);
}


// ---------------------------------------------------------------------------------------------
// Ranges are checked in double, on the value as read, and messages print exact numbers
// ---------------------------------------------------------------------------------------------

// Every spec of both tables (the parameters and the fields of point and spot lights).
std::vector<ParamSpec> every_spec() {
    std::vector<ParamSpec> specs(param_table().begin(), param_table().end());
    specs.insert(specs.end(), light_field_table().begin(), light_field_table().end());
    return specs;
}

// The numbers a message prints, in order: "[a, b], got c" -> a, b, c (each must read back whole).
std::vector<double> numbers_in(const std::string& message) {
    std::vector<double> numbers;
    const auto open = message.find('[', message.find("in ["));
    const auto comma = message.find(", ", open);
    const auto close = message.find(']', comma);
    const auto got = message.find(", got ", close);
    if (open == std::string::npos || comma == std::string::npos || close == std::string::npos ||
        got == std::string::npos) {
        ADD_FAILURE() << "not a range message: " << message;
        return numbers;
    }
    for (const std::string& text : {message.substr(open + 1, comma - open - 1), message.substr(comma + 2, close - comma - 2),
                                   message.substr(got + 6)}) {
        double value = 0;
        const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
        EXPECT_TRUE(ec == std::errc{} && end == text.data() + text.size()) << "\"" << text << "\" in: " << message;
        numbers.push_back(value);
    }
    return numbers;
}

TEST(ParamEdges, EveryEdgeOfBothTables) {
    constexpr double kInf = std::numeric_limits<double>::infinity();
    for (const ParamSpec& spec : every_spec()) {
        SCOPED_TRACE(std::string(spec.key));
        EXPECT_TRUE(check_scalar(spec, spec.min).ok()) << "the exact min is in range";
        EXPECT_TRUE(check_scalar(spec, spec.max).ok()) << "the exact max is in range";
        for (const double beyond : {std::nextafter(spec.min, -kInf), std::nextafter(spec.max, kInf)}) {
            const Status problem = check_scalar(spec, beyond);
            ASSERT_FALSE(problem.ok()) << "the next double beyond an edge is refused";
            // The message prints the range ends and the value exactly: what it says is why.
            const std::string& message = problem.error().message;
            const std::vector<double> n = numbers_in(message);
            ASSERT_EQ(n.size(), 3u);
            EXPECT_EQ(n[0], spec.min) << message;
            EXPECT_EQ(n[1], spec.max) << message;
            EXPECT_EQ(n[2], beyond) << message;
            EXPECT_TRUE(n[2] < n[0] || n[2] > n[1]) << "the value printed is outside the range printed: " << message;
        }
    }
}

TEST(ParamEdges, TheDirectionEdgeIsAcceptedAndItsNeighbourNamedExactly) {
    const ParamSpec& direction = param_spec(ParamId::LightDirection);
    EXPECT_TRUE(check_vec3(direction, {1e30, -1e30, 0}).ok());
    EXPECT_EQ(error_message(check_vec3(direction, {std::nextafter(1e30, 2e30), 0, 0})),
              "component [0] must be a number in [-1e+30, 1e+30], got 1.0000000000000002e+30");
    EXPECT_EQ(error_message(check_scalar(param_spec(ParamId::Shininess), std::nextafter(kMaxShininess, 1e9))),
              "must be a number in [0, 100000], got 100000.00000000001");
    // The smallest direction: in double, on the value as given.
    EXPECT_FALSE(check_vec3(direction, {kMinDirectionComponent, 0, 0}).ok());
    EXPECT_TRUE(check_vec3(direction, {std::nextafter(kMinDirectionComponent, 1.0), 0, 0}).ok());
}

// No value can pass in double and become infinite (or leave the range's float) when a field
// that stores floats rounds it: every range end is a finite float.
TEST(ParamEdges, EveryRangeFitsInAFloat) {
    for (const ParamSpec& spec : every_spec()) {
        SCOPED_TRACE(std::string(spec.key));
        EXPECT_LE(spec.max, double(std::numeric_limits<float>::max()));
        EXPECT_GE(spec.min, -double(std::numeric_limits<float>::max()));
        EXPECT_TRUE(std::isfinite(static_cast<float>(spec.max)));
        EXPECT_TRUE(std::isfinite(static_cast<float>(spec.min)));
    }
}

// A field that stores a float holds what the edge rounds to (1e30 becomes 1.0000000150474662e30):
// validate() takes it as in range, so that whatever passed the check before rounding passes
// validate() after it.
TEST(ParamEdges, AFloatFieldHoldingARoundedEdgeIsValid) {
    for (const ParamSpec& spec : param_table()) {
        SCOPED_TRACE(std::string(spec.key));
        if (spec.kind == ParamKind::Integer) continue;
        for (const double edge : {spec.min, spec.max}) {
            Scene scene;
            const glm::dvec3 value = is_vector(spec.kind) ? glm::dvec3(edge) : glm::dvec3(edge, 0, 0);
            ASSERT_TRUE((is_vector(spec.kind) ? check_vec3(spec, value) : check_scalar(spec, value.x)).ok());
            set_param(scene, spec.id, value);
            EXPECT_TRUE(validate(scene).ok()) << "edge " << edge << " stored as " << get_param(scene, spec.id).x;
        }
    }
    Scene scene;
    scene.lights[0].direction = {1e30f, -1e30f, 0.0f};  // each rounds above 1e30 in size
    EXPECT_TRUE(validate(scene).ok());
    scene.lights[0].position = {1e4f, -1e4f, 0.0f};
    scene.lights[0].attenuation = {1000.0f, 1000.0f, 1000.0f};
    EXPECT_TRUE(validate(scene).ok());
    // Beyond the float an edge rounds to: refused, the float printed as the shortest that reads
    // back as it.
    scene.lights[0].direction = {2e30f, 0.0f, 0.0f};
    EXPECT_EQ(error_message(validate(scene)), "light.direction: component [0] must be a number in [-1e+30, 1e+30], got 2e+30");
    scene = Scene{};
    scene.material.diffuse = {0.5f, -0.1f, 0.5f};
    EXPECT_EQ(error_message(validate(scene)), "material.diffuse: component [1] must be a number in [0, 64], got -0.1");
}

// The shading tells a direction from none in float, against 1e-30f (1.0000000031710769e-30):
// a direction held as floats needs a component above that, which 1e-30f itself is not (in
// double it is above 1e-30).
TEST(ParamEdges, AFloatDirectionIsCheckedAsTheShadingChecksIt) {
    EXPECT_FALSE(has_float_direction({1e-30f, 0.0, -1e-30f}));
    EXPECT_TRUE(has_float_direction({0.0, std::nextafter(1e-30f, 1.0f), 0.0}));
    EXPECT_TRUE(has_float_direction({0.0, 0.0, -2e-30f}));
    Scene scene;
    scene.lights[0].direction = {1e-30f, 0.0f, 0.0f};
    EXPECT_EQ(error_message(validate(scene)),
              "light.direction: must be a non-zero direction (a component larger than 1e-30 in size)");
    scene.lights[0].direction = {std::nextafter(1e-30f, 1.0f), 0.0f, 0.0f};
    EXPECT_TRUE(validate(scene).ok());
}

}  // namespace
}  // namespace phonglab

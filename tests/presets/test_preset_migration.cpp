// Version 0 (the pre-release layout) to version 1: the fixture, the step on its own, and errors
// that name the keys as the old file wrote them.
#include "tests/support/preset_test_support.hpp"

#include "presets/preset_migration.hpp"

namespace {

using namespace preset_test;
using nlohmann::json;

// A version 0 preset on one line; `extra` goes before the closing brace (start it with a comma).
std::string v0(const std::string& extra = "") {
    return R"({"version": 0, "ka": [0.1, 0.2, 0.3], "kd": [0.4, 0.5, 0.6], "ks": [0.7, 0.8, 0.9], )"
           R"("ke": [0, 0, 0.25], "ns": 12.5)" +
           extra + "}";
}

TEST(PresetMigration, V0FixtureLoadsAsTheLibrarysGold) {
    const Scene base = distinctive_scene();
    const Preset old = expect_preset(load_preset(fixture("v0-gold.json"), base));
    const Preset gold = expect_preset(load_preset(library_file("gold.json"), base));
    EXPECT_EQ(old.file_version, 0);
    EXPECT_EQ(gold.file_version, 1);
    EXPECT_TRUE(old.warnings.empty());
    EXPECT_EQ(old.scene.material, gold.scene.material);
    EXPECT_EQ(old.scene.material.shininess, 51.2f);
    EXPECT_EQ(old.scene.lights[0].direction, glm::vec3(0.0f, 3.0f, 3.0f));
    // Version 0 had only the direction: the rest of the light, and the view, are the base's.
    EXPECT_EQ(old.scene.lights[0].ambient, base.lights[0].ambient);
    EXPECT_EQ(old.scene.lights[0].diffuse, base.lights[0].diffuse);
    EXPECT_EQ(old.scene.camera, base.camera);
    EXPECT_EQ(old.sections, (phonglab::PresetSections{.light = true, .view = false}));
    EXPECT_TRUE(old.name.empty());
}

TEST(PresetMigration, SavingAMigratedPresetWritesTheCurrentVersion) {
    Preset old = expect_preset(load_preset(fixture("v0-gold.json")));
    old.name = "gold";
    const auto text = phonglab::serialize_preset(old);
    ASSERT_TRUE(text.ok());
    const Preset now = expect_preset(parse_preset(text.value(), "now.json"));
    EXPECT_EQ(now.file_version, phonglab::kPresetVersion);
    EXPECT_EQ(now.scene.material, old.scene.material);
    EXPECT_EQ(now.scene.lights, old.scene.lights);
    EXPECT_TRUE(contains(text.value(), "\"version\": 1,\n")) << text.value();
}

TEST(PresetMigration, V0WithoutALightKeepsTheBaseLight) {
    const Scene base = distinctive_scene();
    const Preset p = expect_preset(parse_preset(v0(), "old.json", base));
    EXPECT_EQ(p.scene.material.ambient, glm::vec3(0.1f, 0.2f, 0.3f));
    EXPECT_EQ(p.scene.material.emissive, glm::vec3(0.0f, 0.0f, 0.25f));
    EXPECT_EQ(p.scene.material.shininess, 12.5f);
    EXPECT_EQ(p.scene.lights, base.lights);
    EXPECT_FALSE(p.sections.light);
}

TEST(PresetMigration, AFormatKeyInAVersion0FileIsAccepted) {
    const std::string text = R"({"format": "phonglab.preset", )" + v0().substr(1);
    const Preset p = expect_preset(parse_preset(text, "old.json"));
    EXPECT_TRUE(p.warnings.empty());
    EXPECT_EQ(p.file_version, 0);
}

// ---------------------------------------------------------------------------------------------
// Errors and warnings point at the old keys
// ---------------------------------------------------------------------------------------------

TEST(PresetMigration, ErrorsNameTheKeysAsTheFileWroteThem) {
    std::string text = replace(v0(), "\"ns\": 12.5", "\"ns\": \"high\"");
    EXPECT_EQ(expect_parse_error(text, ""),
              "test.json:" + at(text, "\"high\"") + ": /ns: must be a number in [0, 100000], got \"high\"");
    text = replace(v0(), "[0.4, 0.5, 0.6]", "[0.4, 0.5]");
    EXPECT_EQ(expect_parse_error(text, ""),
              "test.json:" + at(text, "[0.4, 0.5]") + ": /kd: must be an array of 3 numbers, got 2 elements: [0.4, 0.5]");
    text = replace(v0(), "[0.1, 0.2, 0.3]", "[0.1, -0.2, 0.3]");
    EXPECT_EQ(expect_parse_error(text, ""),
              "test.json:" + at(text, "-0.2") + ": /ka/1: must be a number in [0, 64], got -0.2");
    text = v0(R"(, "light_dir": [0, 0, 0])");
    EXPECT_EQ(expect_parse_error(text, ""),
              "test.json:" + at(text, "[0, 0, 0]") + ": /light_dir: must be a non-zero direction (a component larger than 1e-30 in size)");
    text = v0(R"(, "light_dir": "up")");
    EXPECT_EQ(expect_parse_error(text, ""),
              "test.json:" + at(text, "\"up\"") + ": /light_dir: must be an array of 3 numbers, got \"up\"");
    text = replace(v0(), "\"ns\": 12.5", "\"ns\": 1e400");
    EXPECT_EQ(expect_parse_error(text, ""),
              "test.json:" + at(text, "1e400") +
                  ": /ns: the number 1e400 is out of the range of a double (not a finite number)");
}

TEST(PresetMigration, MissingKeysAreTheOldOnes) {
    const std::string text = replace(v0(), R"("ks": [0.7, 0.8, 0.9], )", "");
    EXPECT_EQ(expect_parse_error(text, ""), "test.json:1:1: /: missing required key \"ks\" (version 0 layout)");
    // A version 1 layout that says version 0 is read as version 0.
    const std::string v1_as_v0 = replace(minimal(), R"("version": 1)", R"("version": 0)");
    EXPECT_EQ(expect_parse_error(v1_as_v0, ""), "test.json:1:1: /: missing required key \"ka\" (version 0 layout)");
}

TEST(PresetMigration, UnknownKeysWarnUnderTheirOldNames) {
    const std::string text = v0(R"(, "name": "old", "material": {"ambient": [1, 1, 1]})");
    const Preset p = expect_preset(parse_preset(text, "old.json"));
    const std::vector<std::string> expected{
        "old.json:" + at(text, "\"name\"") + ": /name: unknown key, ignored",
        "old.json:" + at(text, "\"material\"") + ": /material: unknown key, ignored",
    };
    EXPECT_EQ(p.warnings, expected);
    EXPECT_EQ(p.scene.material.ambient, glm::vec3(0.1f, 0.2f, 0.3f));
}

TEST(PresetMigration, VersionNewerThanTheProgramIsNotMigrated) {
    const std::string text = replace(v0(), R"("version": 0)", R"("version": 2)");
    // Too new comes first, "format" or not: what the reader needs is a newer program.
    EXPECT_EQ(expect_parse_error(text, ""),
              "test.json:1:13: /version: version 2 is newer than this program, which reads preset versions 0 to 1");
    const std::string with_format = R"({"format": "phonglab.preset", )" + text.substr(1);
    EXPECT_EQ(expect_parse_error(with_format, ""),
              "test.json:" + at(with_format, "2,") +
                  ": /version: version 2 is newer than this program, which reads preset versions 0 to 1");
}

// ---------------------------------------------------------------------------------------------
// The step and the loop on their own
// ---------------------------------------------------------------------------------------------

TEST(PresetMigration, TheV0StepMovesEveryKey) {
    const json old = json::parse(R"({"version": 0, "ka": [1, 2, 3], "kd": [4, 5, 6], "ks": [7, 8, 9],
                                     "ke": [0, 0, 1], "ns": 10, "light_dir": [0, 3, 3], "x": 1})");
    phonglab::detail::PointerMap map;
    std::vector<std::string> ignored;
    const json now = phonglab::detail::migrate_v0_to_v1(old, map, ignored).value();
    const json expected = json::parse(R"({"format": "phonglab.preset", "version": 1,
        "material": {"ambient": [1, 2, 3], "diffuse": [4, 5, 6], "specular": [7, 8, 9], "emissive": [0, 0, 1],
                     "shininess": 10},
        "light": {"direction": [0, 3, 3]}})");
    EXPECT_EQ(now, expected);
    EXPECT_EQ(ignored, std::vector<std::string>{"/x"});
    EXPECT_EQ(map.before("/material/shininess"), "/ns");
    EXPECT_EQ(map.before("/material/ambient/2"), "/ka/2");
    EXPECT_EQ(map.before("/light/direction/0"), "/light_dir/0");
    EXPECT_EQ(map.before("/material"), "");
    EXPECT_EQ(map.before("/light"), "");
    EXPECT_EQ(map.before("/version"), "/version");
    EXPECT_EQ(map.before("/format"), "");  // there was none
}

TEST(PresetMigration, PointerMapRulesMatchWholeSegments) {
    phonglab::detail::PointerMap map;
    map.add("/a", "/x");
    map.add("/a/b", "/y");
    EXPECT_EQ(map.before("/a"), "/x");
    EXPECT_EQ(map.before("/a/c"), "/x/c");
    EXPECT_EQ(map.before("/a/b/1"), "/y/1");  // the longest rule
    EXPECT_EQ(map.before("/ab"), "/ab");      // not a segment of "/a"
    EXPECT_EQ(map.before("/z"), "/z");
}

TEST(PresetMigration, TheLoopAppliesOneStepPerVersion) {
    const json old = json::parse(v0());
    phonglab::detail::MigrationLog log;
    const json now = phonglab::detail::migrate(old, 0, log).value();
    EXPECT_EQ(log.steps.size(), static_cast<std::size_t>(phonglab::kPresetVersion));
    EXPECT_EQ(now.at("version"), phonglab::kPresetVersion);
    EXPECT_EQ(log.in_file("/material/diffuse/1"), "/kd/1");

    phonglab::detail::MigrationLog none;
    const json current = json::parse(minimal());
    EXPECT_EQ(phonglab::detail::migrate(current, phonglab::kPresetVersion, none).value(), current);
    EXPECT_TRUE(none.steps.empty());
    EXPECT_EQ(none.in_file("/material/diffuse/1"), "/material/diffuse/1");
}

TEST(PresetMigration, AStepFailureNamesTheFilesPointer) {
    phonglab::detail::MigrationLog log;
    const auto migrated = phonglab::detail::migrate(json::parse(R"({"version": 0, "ka": [1, 1, 1]})"), 0, log);
    if (migrated.ok()) {
        ADD_FAILURE() << "expected a MigrationFailure";
    } else {
        const phonglab::detail::MigrationFailure& failure = migrated.error();
        EXPECT_EQ(failure.pointer, "");
        EXPECT_EQ(failure.why, "missing required key \"kd\" (version 0 layout)");
    }
}

TEST(PresetMigration, V0LightDirIsTheFirstLightsDirectionAndSavesAsLights) {
    Scene base = distinctive_scene();
    phonglab::Light point;
    point.type = phonglab::LightType::Point;
    point.position = {1.0f, 2.0f, 3.0f};
    base.lights.push_back(point);
    const Preset p = expect_preset(parse_preset(v0(R"(, "light_dir": [0, 3, 3])"), "v0.json", base));
    ASSERT_EQ(p.scene.lights.size(), 2u) << "the other lights stay";
    phonglab::Light first = base.lights[0];
    first.direction = {0.0f, 3.0f, 3.0f};
    EXPECT_EQ(p.scene.lights[0], first);
    EXPECT_EQ(p.scene.lights[1], point);
    EXPECT_TRUE(p.sections.light);
    // Saving writes version 1 with the whole list.
    const auto saved = phonglab::serialize_preset(p);
    ASSERT_TRUE(saved.ok());
    const std::string& text = saved.value();
    EXPECT_TRUE(contains(text, "\"version\": 1,")) << text;
    EXPECT_TRUE(contains(text, "\"lights\": [\n")) << text;
    EXPECT_TRUE(contains(text, "\"type\": \"point\"")) << text;
    const Preset back = expect_preset(parse_preset(text, "v1.json"));
    EXPECT_EQ(back.scene.lights, p.scene.lights);
}

}  // namespace

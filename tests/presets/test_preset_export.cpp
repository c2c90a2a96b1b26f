// Export to MTL, GLSL/C++ and three.js, and MTL import.
#include "presets/preset_export.hpp"

#include <nlohmann/json.hpp>
#include <gtest/gtest.h>

#include <filesystem>

namespace phonglab {
namespace {

Material gold() {
    Material m;
    m.ambient = {0.24725f, 0.1995f, 0.0745f};
    m.diffuse = {0.75164f, 0.60648f, 0.22648f};
    m.specular = {0.628281f, 0.555802f, 0.366065f};
    m.emissive = {0.0f, 0.0f, 0.0f};
    m.shininess = 51.2f;
    return m;
}

MtlImport imported(const std::variant<MtlImport, MtlError>& result) {
    if (const auto* error = std::get_if<MtlError>(&result)) ADD_FAILURE() << error->message;
    const auto* ok = std::get_if<MtlImport>(&result);
    return ok ? *ok : MtlImport{};
}

std::string error_of(const std::variant<MtlImport, MtlError>& result) {
    const auto* error = std::get_if<MtlError>(&result);
    return error ? error->message : std::string("(no error)");
}

TEST(MtlExport, WritesThePhongStatements) {
    const ExportResult r = export_mtl("gold", gold());
    EXPECT_NE(r.text.find("newmtl gold\n"), std::string::npos) << r.text;
    EXPECT_NE(r.text.find("Kd 0.75164 0.60648 0.22648\n"), std::string::npos) << r.text;
    EXPECT_NE(r.text.find("Ks 0.628281 0.555802 0.366065\n"), std::string::npos) << r.text;
    EXPECT_NE(r.text.find("Ns 51.2\n"), std::string::npos) << r.text;
    EXPECT_NE(r.text.find("illum 2\n"), std::string::npos) << r.text;
    EXPECT_NE(r.text.find("d 1\n"), std::string::npos) << r.text;
    EXPECT_TRUE(r.warnings.empty());
}

TEST(MtlRoundTrip, EveryLibraryMaterialComesBackExactly) {
    // Floats are printed as the shortest text that reads back as the same float, so
    // JSON -> MTL -> JSON loses nothing a float holds.
    int count = 0;
    for (const LibraryEntry& entry : list_library(library_dir())) {
        PresetResult loaded = load_preset(entry.path);
        ASSERT_TRUE(std::holds_alternative<Preset>(loaded)) << entry.path;
        const Material& m = std::get<Preset>(loaded).scene.material;
        const MtlImport back = imported(parse_mtl(export_mtl(entry.name, m).text, "x.mtl"));
        ASSERT_EQ(back.materials.size(), 1u) << entry.name;
        EXPECT_EQ(back.materials[0].material, m) << entry.name;
        ++count;
    }
    EXPECT_GE(count, 25);
}

TEST(MtlImport, SeveralMaterialsWarningsAndDefaults) {
    const std::string text =
        "# two materials\n"
        "newmtl first\n"
        "Kd 0.5\n"  // one value: grey
        "Ks 1 1 1\n"
        "Ns 10\n"
        "map_Kd wood.png\n"
        "\n"
        "newmtl second one\n"
        "Ka 0.1 0.2 0.3\n"
        "illum 1\n";
    const MtlImport r = imported(parse_mtl(text, "two.mtl"));
    ASSERT_EQ(r.materials.size(), 2u);
    EXPECT_EQ(r.materials[0].name, "first");
    EXPECT_EQ(r.materials[0].material.diffuse, glm::vec3(0.5f));
    EXPECT_EQ(r.materials[0].material.shininess, 10.0f);
    EXPECT_EQ(r.materials[1].name, "second one");
    EXPECT_EQ(r.materials[1].material.ambient, glm::vec3(0.1f, 0.2f, 0.3f));
    EXPECT_EQ(r.materials[1].material.diffuse, glm::vec3(0.0f)) << "unset colours are black";
    ASSERT_EQ(r.warnings.size(), 2u);
    EXPECT_EQ(r.warnings[0], "two.mtl:6: \"map_Kd\" is not used by phonglab, ignored");
    EXPECT_EQ(r.warnings[1], "two.mtl:10: illum 1 read as illum 2 (Phong with highlights)");
}

TEST(MtlImport, BadInputIsAnErrorNamingFileAndLine) {
    EXPECT_EQ(error_of(parse_mtl("Kd 1 1 1\n", "a.mtl")), "a.mtl:1: \"Kd\" before any newmtl");
    EXPECT_EQ(error_of(parse_mtl("newmtl x\nKd 1 1\n", "a.mtl")), "a.mtl:2: Kd: expected 3 number(s), got 2");
    EXPECT_EQ(error_of(parse_mtl("newmtl x\nKs 1 -1 1\n", "a.mtl")),
              "a.mtl:2: Ks: component [1] must be a number in [0, 64], got -1");
    EXPECT_EQ(error_of(parse_mtl("newmtl x\nNs lots\n", "a.mtl")), "a.mtl:2: Ns: not a number: \"lots\"");
    EXPECT_EQ(error_of(parse_mtl("newmtl x\nNs 1e9\n", "a.mtl")),
              "a.mtl:2: Ns: must be a number in [0, 100000], got 1000000000");
    EXPECT_EQ(error_of(parse_mtl("newmtl x\nKd spectral a.rfl\n", "a.mtl")),
              "a.mtl:2: Kd: only RGB values are supported, got \"spectral\"");
    EXPECT_EQ(error_of(parse_mtl("# nothing\n", "a.mtl")), "a.mtl: no newmtl in the file");
    EXPECT_EQ(error_of(parse_mtl("newmtl\n", "a.mtl")), "a.mtl:1: newmtl needs a name");
    EXPECT_EQ(error_of(load_mtl("/nonexistent/x.mtl")), "/nonexistent/x.mtl: no such file");
    EXPECT_EQ(error_of(load_mtl(std::filesystem::temp_directory_path())),
              std::filesystem::temp_directory_path().string() + ": not a regular file");
}

TEST(ThreejsExport, IsMeshPhongMaterialJsonWithSrgbHexColours) {
    Material m;
    m.diffuse = {1.0f, 0.5f, 0.0f};  // sRGB-encoded: 255, 188, 0
    m.specular = {0.0f, 0.0f, 1.0f};
    m.emissive = {2.0f, 1.0f, 0.0f};  // HDR: carried as emissiveIntensity 2 and colour (1, 0.5, 0)
    m.ambient = {0.1f, 0.1f, 0.1f};
    m.shininess = 20.0f;
    const ExportResult r = export_threejs("orange \"hot\"", m);
    const auto json = nlohmann::json::parse(r.text);
    EXPECT_EQ(json["type"], "MeshPhongMaterial");
    EXPECT_EQ(json["name"], "orange \"hot\"");
    EXPECT_EQ(json["color"], (255 << 16) | (188 << 8) | 0);
    EXPECT_EQ(json["specular"], 255);
    EXPECT_EQ(json["shininess"], 20.0);
    EXPECT_EQ(json["emissive"], (255 << 16) | (188 << 8) | 0);
    EXPECT_EQ(json["emissiveIntensity"], 2.0);
    ASSERT_EQ(r.warnings.size(), 1u);
    EXPECT_NE(r.warnings[0].find("m_a"), std::string::npos) << r.warnings[0];
}

TEST(GlslExport, EveryNumberIsAFloatLiteral) {
    const ExportResult r = export_glsl("9 lives", Material{});
    EXPECT_NE(r.text.find("const Material m_9_lives = Material("), std::string::npos) << r.text;
    EXPECT_NE(r.text.find("vec3(0.0, 0.0, 0.0)"), std::string::npos) << r.text;
    EXPECT_NE(r.text.find("    32.0);"), std::string::npos) << r.text;
    EXPECT_NE(r.text.find("{0.0f, 0.0f, 0.0f}, 32.0f};"), std::string::npos) << r.text;
}

TEST(ExportFormat, ParsesItsNames) {
    ExportFormat f{};
    EXPECT_TRUE(parse_export_format("threejs", f));
    EXPECT_EQ(f, ExportFormat::Threejs);
    EXPECT_FALSE(parse_export_format("fbx", f));
}

}  // namespace
}  // namespace phonglab

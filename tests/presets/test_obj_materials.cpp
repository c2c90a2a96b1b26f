// An OBJ's own materials: its libraries (as load_obj read them) parsed, each usemtl group given
// the material of its name, and one warning for what is missing.
#include "presets/obj_materials.hpp"

#include "core/imaging/png_io.hpp"
#include "core/support/atomic_file.hpp"
#include "tests/support/temp_dir.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <cerrno>

namespace phonglab {
namespace {

// A mesh whose groups are named `names`, `triangles` each (no vertices: only the groups matter).
Mesh grouped(const std::vector<std::string>& names, std::uint32_t triangles = 2) {
    Mesh mesh;
    for (const std::string& name : names) {
        mesh.groups.push_back(MeshGroup{name, std::uint32_t(mesh.indices.size()), triangles * 3});
        mesh.indices.resize(mesh.indices.size() + triangles * 3);
    }
    return mesh;
}

MaterialLibrary library(const std::string& name, std::size_t line, const std::string& text) {
    return MaterialLibrary{name, std::filesystem::path("/models/scene") / name, line, text};
}

TEST(ObjMaterials, EachGroupGetsTheMaterialOfItsNameInTheGroupsOrder) {
    const ObjMaterials m = read_obj_materials(
        "model.obj", grouped({"", "blue", "red"}),
        {library("a.mtl", 1, "newmtl red\nKd 1 0 0\nNs 10\nnewmtl unused\nKd 0 1 0\n"),
         library("b.mtl", 2, "newmtl blue\nKd 0 0 1\nKs 0.5 0.5 0.5\nNs 64\n")});
    ASSERT_EQ(m.materials.size(), 2U);
    EXPECT_EQ(m.materials[0].name, "blue");
    EXPECT_EQ(m.materials[0].material.diffuse, glm::vec3(0, 0, 1));
    EXPECT_EQ(m.materials[0].material.specular, glm::vec3(0.5f));
    EXPECT_EQ(m.materials[0].material.shininess, 64.0f);
    EXPECT_EQ(m.materials[1].name, "red");
    EXPECT_EQ(m.materials[1].material.diffuse, glm::vec3(1, 0, 0));
    EXPECT_TRUE(m.warnings.empty()) << m.warnings.front();
}

TEST(ObjMaterials, MissingNamesAreOneWarningAndTheMtlReadersWarningsPassThrough) {
    const ObjMaterials m = read_obj_materials(
        "model.obj", grouped({"red", "green", "gr\x1b[2Jey"}, 3),
        {library("a.mtl", 4, "newmtl red\nKd 1 0 0\nNi 1.5\n")});
    ASSERT_EQ(m.materials.size(), 1U);
    const std::vector<std::string> expected = {
        "/models/scene/a.mtl:3: \"Ni\" is not used by phonglab, ignored",
        "model.obj: usemtl \"green\" (3 triangles) and \"gr\\x1b[2Jey\" (3 triangles): no such material in "
        "\"a.mtl\"; drawn with the current material",
    };
    EXPECT_EQ(m.warnings, expected);
    const ObjMaterials none = read_obj_materials("model.obj", grouped({"red"}), {});
    EXPECT_EQ(none.warnings, std::vector<std::string>{"model.obj: usemtl \"red\" (2 triangles): no mtllib is read; "
                                                      "drawn with the current material"});
}

TEST(ObjMaterials, ALibraryThatDoesNotParseIsAWarningAndTheOthersAreRead) {
    const ObjMaterials m = read_obj_materials(
        "model.obj", grouped({"red", "blue"}),
        {library("empty.mtl", 1, "# no material here\n"), library("b.mtl", 2, "newmtl blue\nKd 0 0 1\n"),
         library("first.mtl", 3, "newmtl red\nKd 1 0 0\n"), library("again.mtl", 4, "newmtl red\nKd 0.5 0 0\n")});
    ASSERT_EQ(m.materials.size(), 2U);
    EXPECT_EQ(m.materials[0].name, "red");
    EXPECT_EQ(m.materials[0].material.diffuse, glm::vec3(1, 0, 0)) << "the first definition of a name";
    ASSERT_EQ(m.warnings.size(), 2U);
    EXPECT_EQ(m.warnings[0].rfind("model.obj:1: mtllib \"empty.mtl\": /models/scene/empty.mtl", 0), 0U) << m.warnings[0];
    EXPECT_NE(m.warnings[0].find("; its materials ignored"), std::string::npos) << m.warnings[0];
    EXPECT_EQ(m.warnings[1], "/models/scene/again.mtl:1: newmtl \"red\" is defined before (/models/scene/first.mtl:1); "
                             "the first is used");
}

TEST(ObjMaterials, AMapPathIsMadeAbsoluteFromItsMtlFolder) {
    const ObjMaterials m = read_obj_materials(
        "model.obj", grouped({"wood", "steel"}),
        {MaterialLibrary{"mats/a.mtl", "/models/scene/mats/a.mtl", 1,
                         "newmtl wood\nKd 1 1 1\nmap_Kd ..\\textures\\oak.png\nnewmtl steel\nKd 0.5 0.5 0.5\n"
                         "map_Kd /abs/steel.png\n"}});
    ASSERT_EQ(m.materials.size(), 2U);
    EXPECT_EQ(m.materials[0].material.diffuse_texture, "/models/scene/textures/oak.png");
    EXPECT_EQ(m.materials[1].material.diffuse_texture, "/abs/steel.png");
    EXPECT_TRUE(m.warnings.empty()) << m.warnings.front();
}

TEST(ObjMaterials, AMeshWithoutGroupsHasNoMaterialsAndNoWarnings) {
    const ObjMaterials m = read_obj_materials("model.obj", Mesh{}, {library("a.mtl", 1, "not an mtl\n")});
    EXPECT_TRUE(m.materials.empty());
    EXPECT_TRUE(m.warnings.empty());
}

// Saving back: the MTL files on disk, edited in place.
class SaveObjMaterials : public ::testing::Test {
protected:
    void SetUp() override {
        Result<std::filesystem::path> made = testing::make_temp_dir(testing::test_output_root(), "obj-materials");
        ASSERT_TRUE(made.ok());
        dir_ = *made;
    }
    void TearDown() override {
        std::filesystem::remove_all(dir_);
    }
    MaterialLibrary write(const std::string& name, const std::string& text) {
        std::ofstream(dir_ / name, std::ios::binary) << text;
        return MaterialLibrary{name, dir_ / name, 1, text};
    }
    static std::string contents(const std::filesystem::path& path) {
        std::ifstream in(path, std::ios::binary);
        std::ostringstream text;
        text << in.rdbuf();
        return text.str();
    }
    std::filesystem::path dir_;
};

const std::string kA = "# a\r\nnewmtl red\r\nKd 1 0 0\r\nillum 2\r\n";
const std::string kB = "newmtl blue\n\tKd 0 0 1\n\tNs 10\n";

TEST_F(SaveObjMaterials, OnlyTheLibraryOfAnEditedMaterialIsWrittenAndOnlyItsValues) {
    std::vector<MaterialLibrary> libraries = {write("a.mtl", kA), write("b.mtl", kB)};
    const ObjMaterials read = read_obj_materials("m.obj", grouped({"red", "blue"}), libraries);
    ASSERT_EQ(read.materials.size(), 2U);
    EXPECT_EQ(read.library, (std::vector<std::size_t>{0, 1}));
    EXPECT_EQ(read.triangles, (std::vector<std::uint32_t>{2, 2}));
    std::vector<NamedMaterial> edited = read.materials;
    edited[1].material.diffuse = {0.5f, 0.25f, 1.0f};
    Result<std::vector<std::string>> saved = save_obj_materials(libraries, read.library, edited);
    ASSERT_TRUE(saved.ok()) << saved.error().message;
    EXPECT_EQ(*saved, std::vector<std::string>{"b.mtl: Kd of \"blue\""});
    EXPECT_EQ(contents(dir_ / "a.mtl"), kA);
    EXPECT_EQ(contents(dir_ / "b.mtl"), "newmtl blue\n\tKd 0.5 0.25 1\n\tNs 10\n");
    EXPECT_EQ(libraries[1].text, contents(dir_ / "b.mtl"));
    // Saved again, unchanged: nothing to write.
    saved = save_obj_materials(libraries, read.library, edited);
    ASSERT_TRUE(saved.ok());
    EXPECT_TRUE(saved->empty());
}

TEST_F(SaveObjMaterials, AFileChangedOnDiskSinceItWasReadIsNeverWrittenOver) {
    std::vector<MaterialLibrary> libraries = {write("a.mtl", kA), write("b.mtl", kB)};
    const ObjMaterials read = read_obj_materials("m.obj", grouped({"red", "blue"}), libraries);
    std::vector<NamedMaterial> edited = read.materials;
    edited[0].material.shininess = 40;
    edited[1].material.shininess = 50;
    const std::string theirs = kB + "# another program's line\n";
    std::ofstream(dir_ / "b.mtl", std::ios::binary) << theirs;
    const Result<std::vector<std::string>> saved = save_obj_materials(libraries, read.library, edited);
    ASSERT_FALSE(saved.ok());
    EXPECT_NE(saved.error().message.find("b.mtl: changed on disk since the model was loaded"), std::string::npos)
        << saved.error().message;
    EXPECT_EQ(contents(dir_ / "a.mtl"), kA) << "nothing is written when one file cannot be";
    EXPECT_EQ(contents(dir_ / "b.mtl"), theirs);
}

TEST_F(SaveObjMaterials, AWriteThatFailsLeavesTheFileAsItWas) {
    std::vector<MaterialLibrary> libraries = {write("a.mtl", kA)};
    const ObjMaterials read = read_obj_materials("m.obj", grouped({"red"}), libraries);
    std::vector<NamedMaterial> edited = read.materials;
    edited[0].material.emissive = {1, 1, 1};
    // The disk fills up half-way through the new text.
    set_write_fault_hook([](WriteStep step) { return step == WriteStep::Write ? ENOSPC : 0; });
    const Result<std::vector<std::string>> saved = save_obj_materials(libraries, read.library, edited);
    set_write_fault_hook({});
    ASSERT_FALSE(saved.ok());
    EXPECT_NE(saved.error().message.find("a.mtl: cannot save:"), std::string::npos) << saved.error().message;
    EXPECT_EQ(contents(dir_ / "a.mtl"), kA);
    EXPECT_EQ(libraries[0].text, kA);
}

TEST_F(SaveObjMaterials, ATexturePathInAnotherCaseReadsTheOneFileItMatches) {
    std::filesystem::create_directories(dir_ / "Textures");
    ASSERT_TRUE(write_png(dir_ / "Textures" / "sp_luk.JPG.png", Image(2, 2)).ok());
    ASSERT_TRUE(write_png(dir_ / "Textures" / "twin.png", Image(2, 2)).ok());
    ASSERT_TRUE(write_png(dir_ / "Textures" / "TWIN.png", Image(2, 2)).ok());
    Material spelt, twin, none;
    spelt.diffuse_texture = (dir_ / "textures" / "SP_LUK.JPG.PNG").string();
    twin.diffuse_texture = (dir_ / "Textures" / "Twin.png").string();
    none.diffuse_texture = (dir_ / "Textures" / "gone.png").string();
    std::vector<std::string> warnings;
    const std::map<std::string, Image> textures =
        load_material_textures("m.obj", {{"a", spelt}, {"b", twin}, {"c", none}}, warnings);
    ASSERT_EQ(textures.size(), 1U);
    EXPECT_EQ(textures.begin()->first, spelt.diffuse_texture) << "kept by the path the material names";
    ASSERT_EQ(warnings.size(), 3U);
    EXPECT_NE(warnings[0].find("\"b\""), std::string::npos) << "two files match: no guess";
    EXPECT_NE(warnings[0].find("drawn without its texture"), std::string::npos) << warnings[0];
    EXPECT_NE(warnings[1].find("drawn without its texture"), std::string::npos) << warnings[1];
    // Those read in another case are one warning, however many.
    EXPECT_NE(warnings[2].find("m.obj: material \"a\": map_Kd "), std::string::npos) << warnings[2];
    EXPECT_NE(warnings[2].find("textures/SP_LUK.JPG.PNG: read " + (dir_ / "Textures/sp_luk.JPG.png").string() +
                               " (the MTL spells it in another case)"),
              std::string::npos)
        << warnings[2];
}

}  // namespace
}  // namespace phonglab

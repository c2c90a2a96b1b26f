// An OBJ's own materials: its libraries (as load_obj read them) parsed, each usemtl group given
// the material of its name, and one warning for what is missing.
#include "presets/obj_materials.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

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

}  // namespace
}  // namespace phonglab

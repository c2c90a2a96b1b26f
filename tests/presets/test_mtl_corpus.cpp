// The MTL corpus (tests/presets/mtl_corpus/): files as Blender, 3ds Max, Mineways, SketchUp,
// assimp and Maya write them, and one by hand with the odd statements, each read with the
// materials and the warnings (by kind) expected. README "Export and import" has the table.
#include "presets/mtl_reader.hpp"
#include "tests/support/mtl_test_support.hpp"
#include "tests/support/text_files.hpp"

#include <gtest/gtest.h>

#include <map>
#include <string>
#include <vector>

namespace phonglab {
namespace {

using Kinds = std::map<std::string, std::size_t>;

struct CorpusFile {
    const char* file;
    std::vector<std::string> names;  // the materials, in order
    Kinds warnings;
};

MtlImport corpus(const std::string& file) {
    return testing::imported(load_mtl(testing::source_dir() / "tests" / "presets" / "mtl_corpus" / file));
}

TEST(MtlCorpus, EveryFileReadsWithTheMaterialsAndWarningsExpected) {
    const std::vector<CorpusFile> table = {
        {"blender.mtl", {"Floor", "Glass", "Lamp"},
         {{"unused statement", 1}, {"unused map", 1}, {"transparency", 1}, {"illum", 2}}},
        {"3dsmax.mtl", {"Caf\u00e9 Br\u00fcgge", "Material #25"},
         {{"not UTF-8", 1}, {"unused statement", 2}, {"unused map", 1}, {"unreadable value", 1}}},
        {"mineways.mtl", {"Stone", "Grass_Block", "Water"},
         {{"outside a material", 1}, {"illum", 3}, {"texture", 1}, {"unused map", 1}, {"transparency", 1}}},
        {"sketchup.mtl", {"FrontColor", "_Wood_Cherry_Original_"}, {{"Ks without Ns", 2}}},
        {"assimp.mtl", {"DefaultMaterial", "Gold"}, {}},
        {"maya.mtl", {"lambert2SG", "blinn1SG", "phong1SG"},
         {{"illum", 3}, {"texture", 1}, {"unused statement", 2}, {"clamped value", 2}}},
        {"hand.mtl", {"one", "two"}, {{"outside a material", 3}, {"unreadable value", 2}, {"transparency", 1}}},
    };
    for (const CorpusFile& row : table) {
        SCOPED_TRACE(row.file);
        const MtlImport r = corpus(row.file);
        std::vector<std::string> names;
        for (const MtlMaterial& m : r.materials) names.push_back(m.name);
        EXPECT_EQ(names, row.names);
        EXPECT_EQ(r.warnings_by_kind, row.warnings) << describe_warning_kinds(r.warnings_by_kind);
        std::size_t count = 0;
        for (const auto& [kind, n] : row.warnings) count += n;
        EXPECT_EQ(r.warnings.size(), count) << "every warning is shown (none over the cap)";
        for (const std::string& w : r.warnings) EXPECT_TRUE(testing::printable_line(w)) << w;
    }
}

TEST(MtlCorpus, TheValuesThatMatter) {
    const MtlImport blender = corpus("blender.mtl");
    ASSERT_EQ(blender.materials.size(), 3u);
    EXPECT_EQ(blender.materials[0].material.diffuse_texture, "textures/oak floor.png");
    EXPECT_EQ(blender.materials[0].material.shininess, 225.0f);
    EXPECT_EQ(blender.materials[2].material.emissive, glm::vec3(12.0f, 10.8f, 8.4f)) << "HDR emission kept";

    const MtlImport max = corpus("3dsmax.mtl");
    ASSERT_EQ(max.materials.size(), 2u);
    EXPECT_EQ(max.materials[0].material.diffuse_texture, "maps/brick.jpg");
    EXPECT_TRUE(max.materials[0].material.texture_ambient) << "map_Ka names the map_Kd's file";
    EXPECT_EQ(max.materials[1].material.diffuse, glm::vec3(0.0f)) << "Kd 1.#QNAN is skipped";
    EXPECT_EQ(max.materials[1].material.ambient, glm::vec3(0.2f)) << "RGBA: the fourth number ignored";

    const MtlImport mineways = corpus("mineways.mtl");
    ASSERT_EQ(mineways.materials.size(), 3u);
    EXPECT_EQ(mineways.materials[1].material.diffuse, glm::vec3(1.0f)) << "Kd 0 with a map_Kd: the texture shows";
    EXPECT_EQ(mineways.materials[1].material.diffuse_texture, "tex/grass.png");

    const MtlImport maya = corpus("maya.mtl");
    ASSERT_EQ(maya.materials.size(), 3u);
    EXPECT_EQ(maya.materials[0].material.diffuse_texture, "sourceimages/file.tga") << "-s 1 1 1 -o 0 0 0 skipped";
    EXPECT_EQ(maya.materials[2].material.shininess, 100000.0f);
    EXPECT_EQ(maya.materials[2].material.emissive, glm::vec3(0.1f, 0.0f, 0.0f));

    const MtlImport hand = corpus("hand.mtl");
    ASSERT_EQ(hand.materials.size(), 2u);
    EXPECT_EQ(hand.materials[0].material.diffuse, glm::vec3(0.5f));
    EXPECT_EQ(hand.materials[0].material.specular, glm::vec3(0.25f));
    EXPECT_EQ(hand.materials[1].material.diffuse, glm::vec3(1.0f)) << "the unnamed newmtl's Kd is not two's";
}

}  // namespace
}  // namespace phonglab

// Writing an OBJ's edited materials back into their MTL file: only the statements phonglab
// models change, every other byte stays.
#include "presets/mtl_rewrite.hpp"

#include "presets/mtl_reader.hpp"

#include <gtest/gtest.h>

#include <random>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace phonglab {
namespace {

// A file as exporters write them: a BOM, CRLF, a header comment, tabs, RGBA, statements phonglab
// does not model, a trailing comment, blank lines between materials.
const std::string kScene =
    "\xEF\xBB\xBF# Blender MTL File: 'scene.blend'\r\n"
    "# Material Count: 3\r\n"
    "\r\n"
    "newmtl red\r\n"
    "\tNs 96.078431\r\n"
    "\tKa 1.000000 1.000000 1.000000\r\n"
    "\tKd 0.640000 0.000000 0.000000 1.0\r\n"
    "\tKs 0.500000 0.500000 0.500000\r\n"
    "\tNi 1.000000\r\n"
    "\td 1.000000\r\n"
    "\tillum 2\r\n"
    "\r\n"
    "newmtl Material #25\r\n"
    "\tKd 0.1 0.2 0.3   # the blue one\r\n"
    "\tKs 0 0 0\r\n"
    "\tmap_Bump -bm 0.5 bump.png\r\n"
    "\r\n"
    "newmtl bare\r\n";

std::vector<std::string> lines_of(const std::string& text) {
    std::vector<std::string> lines;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    return lines;
}

std::vector<NamedMaterial> as_read(const std::string& text, Encoding colours = Encoding::Linear) {
    Result<MtlImport> read = parse_mtl(text, "scene.mtl", colours);
    EXPECT_TRUE(read.ok()) << (read.ok() ? "" : read.error().message);
    std::vector<NamedMaterial> out;
    if (!read.ok()) return out;
    for (const MtlMaterial& m : read->materials) out.push_back({m.name, m.material});
    return out;
}

TEST(MtlRewrite, MaterialsAsReadWriteTheFileBackByteForByte) {
    const Result<MtlRewrite> same = rewrite_mtl(kScene, "scene.mtl", as_read(kScene));
    ASSERT_TRUE(same.ok()) << same.error().message;
    EXPECT_EQ(same->text, kScene);
    EXPECT_TRUE(same->changed.empty());
    EXPECT_TRUE(same->not_found.empty());
}

TEST(MtlRewrite, AnEditedValueChangesItsOwnLineAndNoOther) {
    std::vector<NamedMaterial> edited = as_read(kScene);
    ASSERT_EQ(edited.size(), 3U);
    edited[1].material.diffuse = glm::vec3(0.25f, 0.5f, 1.0f);
    edited[1].material.shininess = 12.5f;  // it has no Ns: one is added after its last statement
    const Result<MtlRewrite> out = rewrite_mtl(kScene, "scene.mtl", edited);
    ASSERT_TRUE(out.ok()) << out.error().message;
    const std::vector<std::string> before = lines_of(kScene), after = lines_of(out->text);
    ASSERT_EQ(after.size(), before.size() + 1);
    for (std::size_t i = 0; i < before.size(); ++i) {
        const std::size_t j = i <= 15 ? i : i + 1;  // the added line comes after line 16
        if (i == 13) {
            EXPECT_EQ(after[j], "\tKd 0.25 0.5 1 # the blue one\r");
        } else {
            EXPECT_EQ(after[j], before[i]) << "line " << i + 1;
        }
    }
    EXPECT_EQ(after[16], "\tNs 12.5\r");
    EXPECT_EQ(out->changed, (std::vector<std::string>{"Kd of \"Material #25\"", "Ns of \"Material #25\""}));
    // And the file reads back as edited.
    EXPECT_EQ(as_read(out->text), edited);
}

TEST(MtlRewrite, AStatementAMaterialLacksIsAddedAfterItsLastOneEvenAtTheEndOfTheFile) {
    std::vector<NamedMaterial> edited = as_read(kScene);
    edited[2].material.emissive = glm::vec3(2.0f, 0.0f, 0.5f);
    const Result<MtlRewrite> out = rewrite_mtl(kScene, "scene.mtl", edited);
    ASSERT_TRUE(out.ok()) << out.error().message;
    EXPECT_EQ(out->text, kScene + "Ke 2 0 0.5\r\n");

    const std::string no_end = "newmtl a\nKd 1 1 1";
    std::vector<NamedMaterial> a = as_read(no_end);
    a[0].material.specular = glm::vec3(0.5f);
    const Result<MtlRewrite> added = rewrite_mtl(no_end, "a.mtl", a);
    ASSERT_TRUE(added.ok());
    EXPECT_EQ(added->text, "newmtl a\nKd 1 1 1\nKs 0.5 0.5 0.5");
}

TEST(MtlRewrite, OnlyTheFirstOfTwoMaterialsOfOneNameIsWrittenAsReadersReadOnlyIt) {
    const std::string text = "newmtl m\nKd 1 0 0\nnewmtl m\nKd 0 1 0\n";
    const Result<MtlRewrite> out = rewrite_mtl(text, "a.mtl", {{"m", as_read(text)[0].material}});
    ASSERT_TRUE(out.ok());
    std::vector<NamedMaterial> edited = {as_read(text)[0]};
    edited[0].material.diffuse = glm::vec3(0, 0, 1);
    const Result<MtlRewrite> blue = rewrite_mtl(text, "a.mtl", edited);
    ASSERT_TRUE(blue.ok());
    EXPECT_EQ(blue->text, "newmtl m\nKd 0 0 1\nnewmtl m\nKd 0 1 0\n");
}

TEST(MtlRewrite, AnUnreadableOrRepeatedStatementIsWhereTheValueGoes) {
    // The last Kd is the one a reader keeps: it is the one rewritten; an unreadable one is replaced.
    const std::string text = "newmtl m\nKd 1 0 0\nKd 1.#QNAN 0 0\nKs spectral a.rfl\n";
    std::vector<NamedMaterial> edited = as_read(text);
    edited[0].material.diffuse = glm::vec3(0.5f);
    edited[0].material.specular = glm::vec3(0.125f);
    const Result<MtlRewrite> out = rewrite_mtl(text, "a.mtl", edited);
    ASSERT_TRUE(out.ok());
    EXPECT_EQ(out->text, "newmtl m\nKd 1 0 0\nKd 0.5 0.5 0.5\nKs 0.125 0.125 0.125\n");
}

TEST(MtlRewrite, ANameTheFileDoesNotHoldIsListedAndNothingElseChanges) {
    const Result<MtlRewrite> out = rewrite_mtl(kScene, "scene.mtl", {{"green", Material{}}});
    ASSERT_TRUE(out.ok());
    EXPECT_EQ(out->text, kScene);
    EXPECT_EQ(out->not_found, std::vector<std::string>{"green"});
    EXPECT_FALSE(rewrite_mtl("Kd 1 1 1\n", "a.mtl", {}).ok());  // no material: parse_mtl's error
}

// Whatever values are written, the file reads them back exactly, in either colour encoding.
TEST(MtlRewrite, EveryWrittenValueReadsBackAsTheSameFloat) {
    std::mt19937 random(7);
    std::uniform_real_distribution<float> colour(0.0f, 4.0f), shininess(0.0f, 2000.0f), tiny(0.0f, 1e-6f);
    for (const Encoding colours : {Encoding::Linear, Encoding::Srgb}) {
        const std::string text = "newmtl a\nKa 0 0 0\nKd 0 0 0\nKs 0 0 0\nKe 0 0 0\nNs 1\nnewmtl b\n";
        for (int round = 0; round < 200; ++round) {
            std::vector<NamedMaterial> edited = as_read(text, colours);
            for (NamedMaterial& m : edited) {
                Material& v = m.material;
                for (glm::vec3* c : {&v.ambient, &v.diffuse, &v.specular, &v.emissive}) {
                    *c = glm::vec3(colour(random), round % 5 == 0 ? tiny(random) : colour(random), round % 3 == 0 ? 0.0f : colour(random));
                }
                v.shininess = round % 7 == 0 ? 100000.0f : shininess(random);
            }
            const Result<MtlRewrite> out = rewrite_mtl(text, "a.mtl", edited, colours);
            ASSERT_TRUE(out.ok());
            ASSERT_EQ(as_read(out->text, colours), edited) << out->text;
            // Plain decimals, as every MTL reader takes them: no exponent.
            ASSERT_FALSE(std::regex_search(out->text, std::regex("[0-9.][eE]"))) << out->text;
        }
    }
}

}  // namespace
}  // namespace phonglab

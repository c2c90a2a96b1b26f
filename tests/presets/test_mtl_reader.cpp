// presets/mtl_reader: MTL files as real exporters write them, read leniently (each bad statement
// a warning naming file and line), and the file-level errors.
#include "presets/mtl_reader.hpp"
#include "presets/preset_export.hpp"
#include "core/imaging/srgb.hpp"
#include "tests/support/mtl_test_support.hpp"
#include "tests/support/text_files.hpp"

#include <gtest/gtest.h>

#include <map>
#include <string>
#include <tuple>
#include <vector>

namespace phonglab {
namespace {

using testing::error_of;
using testing::imported;
using testing::printable_line;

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
    EXPECT_EQ(r.materials[0].material.diffuse_texture, "wood.png");
    EXPECT_EQ(r.materials[1].material.diffuse_texture, "");
    ASSERT_EQ(r.warnings.size(), 1u);
    EXPECT_EQ(r.warnings[0], "two.mtl:10: illum 1 read as illum 2 (Phong with highlights)");
}

// Only the file as a whole is an error: no material, or a file that cannot be read.
TEST(MtlImport, BadFilesAreAnErrorNamingTheFile) {
    EXPECT_EQ(error_of(parse_mtl("# nothing\n", "a.mtl")), "a.mtl: no newmtl in the file");
    EXPECT_EQ(error_of(parse_mtl("Kd 1 1 1\n", "a.mtl")), "a.mtl: no newmtl in the file");
    EXPECT_EQ(error_of(parse_mtl("newmtl\n", "a.mtl")), "a.mtl: no newmtl in the file");
    EXPECT_EQ(error_of(load_mtl("/nonexistent/x.mtl")), "/nonexistent/x.mtl: no such file");
    EXPECT_EQ(error_of(load_mtl(std::filesystem::temp_directory_path())),
              std::filesystem::temp_directory_path().string() + ": is a directory, not a regular file");
}

// One line never loses a file: each bad statement is a warning naming file and line, and is
// skipped; the material keeps what it had and the others are read.
TEST(MtlImport, ABadStatementIsAWarningAndIsSkipped) {
    const std::string text =
        "newmtl x\n"
        "Kd 1 1\n"                // 1
        "Ns lots\n"               // 2
        "Kd spectral a.rfl\n"     // 3
        "Ka xyz 1 1 1\n"          // 4
        "Kd 1.#QNAN 0 0\n"        // 5: NaN as MSVC's printf writes it (3ds Max exports)
        "Ks 0.5 0.5 0.5\n"
        "Ns 10\n"
        "newmtl y\n"
        "Kd 0.25 0.5 0.75\n";
    const MtlImport r = imported(parse_mtl(text, "a.mtl"));
    ASSERT_EQ(r.materials.size(), 2u);
    EXPECT_EQ(r.materials[0].material.diffuse, glm::vec3(0.0f)) << "no Kd could be read: black";
    EXPECT_EQ(r.materials[0].material.specular, glm::vec3(0.5f));
    EXPECT_EQ(r.materials[0].material.shininess, 10.0f);
    EXPECT_EQ(r.materials[1].material.diffuse, glm::vec3(0.25f, 0.5f, 0.75f));
    const std::vector<std::string> expected = {
        "a.mtl:2: Kd: expected 3 number(s), got 2; the statement is ignored",
        "a.mtl:3: Ns: not a number: \"lots\"; the statement is ignored",
        "a.mtl:4: Kd: only RGB values are read, got \"spectral\"; the statement is ignored",
        "a.mtl:5: Ka: only RGB values are read, got \"xyz\"; the statement is ignored",
        "a.mtl:6: Kd: not a number: \"1.#QNAN\"; the statement is ignored",
    };
    EXPECT_EQ(r.warnings, expected);
}

TEST(MtlImport, ValuesOutsideTheRangeAreClampedWithAWarning) {
    const MtlImport r = imported(parse_mtl("newmtl x\nKs 1 -0.0001 1\nKe 100 0 0\nNs 200000\nKd 0.5\n", "a.mtl"));
    ASSERT_EQ(r.materials.size(), 1u);
    EXPECT_EQ(r.materials[0].material.specular, glm::vec3(1.0f, 0.0f, 1.0f));
    EXPECT_EQ(r.materials[0].material.emissive, glm::vec3(64.0f, 0.0f, 0.0f));
    EXPECT_EQ(r.materials[0].material.shininess, 100000.0f);
    const std::vector<std::string> expected = {
        "a.mtl:2: Ks component [1]: -0.0001 is outside [0, 64], read as 0",
        "a.mtl:3: Ke component [0]: 100 is outside [0, 64], read as 64",
        "a.mtl:4: Ns: 200000 is outside [0, 100000], read as 100000",
    };
    EXPECT_EQ(r.warnings, expected);
}

// What real exporters write: a title line without '#' (Mineways), mtllib before the first
// newmtl, RGBA colours, '+' signs, `d -halo`, tabs and CR line ends, a '#' inside a name.
TEST(MtlImport, WhatRealExportersWriteIsRead) {
    const std::string text =
        "\xEF\xBB\xBFWavefront OBJ material file\r\n"
        "mtllib other.mtl\r\n"
        "newmtl Material #25\r\n"
        "\tKa 0.2 0.2 0.2 1.0\r\n"
        "\tKd +0.5 0.25 0.125   # a trailing comment\r\n"
        "\td -halo 1\r\n"
        "\tNs 20\r\n"
        "\tKs 0.1 0.1 0.1\r\n"
        "newmtl  two words  \n"
        "Kd 1 1 1\n";
    const MtlImport r = imported(parse_mtl(text, "a.mtl"));
    ASSERT_EQ(r.materials.size(), 2u);
    EXPECT_EQ(r.materials[0].name, "Material #25");
    EXPECT_EQ(r.materials[0].material.ambient, glm::vec3(0.2f));
    EXPECT_EQ(r.materials[0].material.diffuse, glm::vec3(0.5f, 0.25f, 0.125f));
    EXPECT_EQ(r.materials[0].material.shininess, 20.0f);
    EXPECT_EQ(r.materials[1].name, "two words");
    const std::vector<std::string> expected = {
        "a.mtl:1: \"Wavefront\" before any newmtl, ignored (and any more up to the first newmtl)",
    };
    EXPECT_EQ(r.warnings, expected);
}

TEST(MtlImport, KsWithoutAShininessIsAWarning) {
    const MtlImport r = imported(parse_mtl("newmtl a\nKs 1 1 1\nnewmtl b\nKs 1 1 1\nNs 0\nnewmtl c\nNs 0\n", "a.mtl"));
    ASSERT_EQ(r.materials.size(), 3u);
    const std::vector<std::string> expected = {
        "a.mtl:1: newmtl \"a\": Ks without Ns: shininess 0, the highlight covers the whole lit side",
        "a.mtl:3: newmtl \"b\": Ks without a shininess (Ns 0): shininess 0, the highlight covers the whole lit side",
    };
    EXPECT_EQ(r.warnings, expected);
}

// A file of bad lines holds no more than kMaxMtlWarnings warnings, and says how many it left out.
TEST(MtlImport, WarningsAreCappedAndTheRestCounted) {
    std::string text = "newmtl x\n";
    for (std::size_t i = 0; i < kMaxMtlWarnings + 500; ++i) text += "Kd x\n";
    const MtlImport r = imported(parse_mtl(text, "a.mtl"));
    ASSERT_EQ(r.warnings.size(), kMaxMtlWarnings + 1);
    EXPECT_EQ(r.warnings.front(), "a.mtl:2: Kd: not a number: \"x\"; the statement is ignored");
    EXPECT_EQ(r.warnings.back(), "a.mtl: 500 more warnings not shown");
    EXPECT_EQ(r.warnings_by_kind, (std::map<std::string, std::size_t>{{"unreadable value", kMaxMtlWarnings + 500}}))
        << "the summary counts every warning, those not shown too";
}

TEST(MtlImport, ANewmtlWithoutANameSkipsItsStatementsOnly) {
    const MtlImport r = imported(parse_mtl("newmtl a\nKd 1 0 0\nnewmtl\nKd 0 1 0\nNs 5\nnewmtl b\nKd 0 0 1\n", "a.mtl"));
    ASSERT_EQ(r.materials.size(), 2u);
    EXPECT_EQ(r.materials[0].material.diffuse, glm::vec3(1, 0, 0));
    EXPECT_EQ(r.materials[1].material.diffuse, glm::vec3(0, 0, 1));
    const std::vector<std::string> expected = {
        "a.mtl:3: newmtl without a name, ignored with its statements",
        "a.mtl:4: \"Kd\" in a material without a name, ignored (and the rest of it)",
    };
    EXPECT_EQ(r.warnings, expected);
}

// ---------------------------------------------------------------------------------------------
// What a message shows of an MTL file is escaped and cut; NUL bytes and UTF-16/32 are refused
// ---------------------------------------------------------------------------------------------

TEST(MtlMessages, ControlBytesInKeywordsAndValuesAreEscaped) {
    const std::string title = "\x1b]0;pwned\x07";  // sets a terminal's title when printed
    const auto warnings = [](const std::string& text) { return imported(parse_mtl(text, "a.mtl")).warnings; };
    EXPECT_EQ(warnings(title + " 1\nnewmtl x\n"),
              std::vector<std::string>{"a.mtl:1: \"\\x1b]0;pwned\\x07\" before any newmtl, ignored (and any more up to "
                                       "the first newmtl)"});
    EXPECT_EQ(warnings("newmtl x\n" + title + " 1\nillum 2\n"),
              std::vector<std::string>{"a.mtl:2: \"\\x1b]0;pwned\\x07\" is not used by phonglab, ignored"});
    EXPECT_EQ(warnings("newmtl x\nNs \x1b[31mred\n"),
              std::vector<std::string>{"a.mtl:2: Ns: not a number: \"\\x1b[31mred\"; the statement is ignored"});
    EXPECT_EQ(warnings("newmtl x\nKd \xff 1 1\n"),
              std::vector<std::string>{"a.mtl:2: Kd: not a number: \"\\xff\"; the statement is ignored"});
    // The file's own name too.
    EXPECT_EQ(error_of(parse_mtl("# nothing\n", "a\x1b[2J.mtl")), "a\\x1b[2J.mtl: no newmtl in the file");
}

TEST(MtlMessages, AHugeKeywordOrValueIsCutToOneShortLine) {
    const std::string huge(1 << 20, 'k');
    const MtlImport r = imported(parse_mtl("newmtl x\n" + huge + "\x1b 1\n", "a.mtl"));
    ASSERT_EQ(r.warnings.size(), 1u);
    EXPECT_LT(r.warnings[0].size(), 300u) << r.warnings[0].substr(0, 300);
    EXPECT_TRUE(printable_line(r.warnings[0])) << r.warnings[0].substr(0, 300);
    EXPECT_NE(r.warnings[0].find("(1048577 bytes)"), std::string::npos) << r.warnings[0].substr(0, 300);
    for (const std::string& text : {huge + " 1\nnewmtl x\n", "newmtl x\nNs " + huge + "\n",
                                    "newmtl x\nKd spectral " + huge + "\n", "newmtl x\nillum 2\nKa xyz\n" + huge + "\n"}) {
        for (const std::string& message : imported(parse_mtl(text, "a.mtl")).warnings) {
            EXPECT_LT(message.size(), 300u) << message.substr(0, 300);
            EXPECT_TRUE(printable_line(message)) << message.substr(0, 300);
        }
    }
}

TEST(MtlEncoding, ANulByteIsRefusedAtItsLineAndColumn) {
    EXPECT_EQ(error_of(parse_mtl(std::string("newmtl x\nKd 1 \0 1\n", 18), "a.mtl")),
              "a.mtl:2:6: a NUL byte; MTL files must be UTF-8 text without NUL bytes");
    EXPECT_EQ(error_of(parse_mtl(std::string("newmtl x\n\0garbage", 17), "a.mtl")),
              "a.mtl:2:1: a NUL byte; MTL files must be UTF-8 text without NUL bytes");
}

TEST(MtlEncoding, Utf16AndUtf32AreNamed) {
    const std::string text = "newmtl x\nKd 1 1 1\n";
    for (const auto& [unit_width, unit_big_endian, name] : {std::tuple{2, false, "UTF-16LE"}, std::tuple{2, true, "UTF-16BE"},
                                                            std::tuple{4, false, "UTF-32LE"}, std::tuple{4, true, "UTF-32BE"}}) {
        const int width = unit_width;  // named copies: a lambda captures them (clang 14 cannot capture a binding)
        const bool big_endian = unit_big_endian;
        for (const bool bom : {true, false}) {
            std::string wide;
            const auto unit = [&](unsigned value) {
                for (int i = 0; i < width; ++i) {
                    wide.push_back(static_cast<char>((value >> (8 * (big_endian ? width - 1 - i : i))) & 0xFFu));
                }
            };
            if (bom) unit(0xFEFFu);
            for (const char c : text) unit(static_cast<unsigned char>(c));
            EXPECT_EQ(error_of(parse_mtl(wide, "a.mtl")), std::string("a.mtl: the file is ") + name + "; MTL files must be UTF-8")
                << (bom ? "with" : "without") << " a byte order mark";
        }
    }
    // UTF-8's own byte order mark is fine.
    EXPECT_EQ(imported(parse_mtl("\xEF\xBB\xBF" + text, "a.mtl")).materials.size(), 1u);
}


// ---------------------------------------------------------------------------------------------
// What phonglab does not model: one warning per keyword, with the count
// ---------------------------------------------------------------------------------------------

TEST(MtlImport, AnUnusedStatementOrMapIsOneWarningPerKeyword) {
    const std::string text =
        "newmtl a\n"
        "Ni 1.45\n"
        "map_Ks spec.png\n"
        "newmtl b\n"
        "Ni 1.5\n"
        "bump -bm 0.5 b.png\n"
        "map_Ks spec.png\n"
        "Ni 1\n";
    const MtlImport r = imported(parse_mtl(text, "a.mtl"));
    const std::vector<std::string> expected = {
        "a.mtl:2: \"Ni\" is not used by phonglab, ignored (3 statements in the file)",
        "a.mtl:3: \"map_Ks\" is not used by phonglab, ignored (2 statements in the file)",
        "a.mtl:6: \"bump\" is not used by phonglab, ignored",
    };
    EXPECT_EQ(r.warnings, expected);
    EXPECT_EQ(r.warnings_by_kind, (std::map<std::string, std::size_t>{{"unused statement", 1}, {"unused map", 2}}));
    EXPECT_EQ(describe_warning_kinds(r.warnings_by_kind), "2 unused map, 1 unused statement");
}

// ---------------------------------------------------------------------------------------------
// map_Kd: the diffuse texture
// ---------------------------------------------------------------------------------------------

TEST(MtlDiffuseMap, ThePathIsTheRestOfTheLineAfterItsOptions) {
    const std::string text =
        "newmtl plain\nKd 0.8 0.8 0.8\nmap_Kd wood.png\n"
        "newmtl spaced\nKd 1 1 1\nmap_Kd -blendu on -clamp off textures/old oak.png\n"
        "newmtl windows\nKd 1 1 1\nmap_Kd maps\\stone.tga\r\n"
        "newmtl scaled\nKd 1 1 1\nmap_Kd -s 2 2 1 -o 0.5 tiles.png\n"
        "newmtl numbered\nKd 1 1 1\nmap_Kd -s 2 2.png\n"
        "newmtl empty\nKd 1 1 1\nmap_Kd -clamp on\n";
    const MtlImport r = imported(parse_mtl(text, "a.mtl"));
    ASSERT_EQ(r.materials.size(), 6u);
    EXPECT_EQ(r.materials[0].material.diffuse_texture, "wood.png");
    EXPECT_EQ(r.materials[0].material.diffuse, glm::vec3(0.8f)) << "Kd multiplies the texture, as written";
    EXPECT_EQ(r.materials[1].material.diffuse_texture, "textures/old oak.png");
    EXPECT_EQ(r.materials[2].material.diffuse_texture, "maps/stone.tga") << "'\\' as Windows exporters write it";
    EXPECT_EQ(r.materials[3].material.diffuse_texture, "tiles.png");
    EXPECT_EQ(r.materials[4].material.diffuse_texture, "2.png") << "-s takes one to three numbers";
    EXPECT_EQ(r.materials[5].material.diffuse_texture, "");
    const std::vector<std::string> expected = {
        "a.mtl:12: map_Kd: option \"-s 2 2 1\" is not modelled, ignored",
        "a.mtl:12: map_Kd: option \"-o 0.5\" is not modelled, ignored",
        "a.mtl:15: map_Kd: option \"-s 2\" is not modelled, ignored",
        "a.mtl:18: map_Kd without a file name; the statement is ignored",
    };
    EXPECT_EQ(r.warnings, expected);
}

// Whatever blanks end a line ("\r\t" before the "\n", a form feed) end the path or name as they
// end a number: they are no part of it, so an export of it reads back as the same material.
TEST(MtlDiffuseMap, BlanksAtTheEndOfTheLineAreNoPartOfThePathOrName) {
    const MtlImport r = imported(parse_mtl(
        "newmtl tab \r\t\nKd 1 1 1\nmap_Kd maps\\brick.png\r\t\nnewmtl\tff\f\r\nmap_Kd\v b.png \f\n", "a.mtl"));
    ASSERT_EQ(r.materials.size(), 2u);
    EXPECT_EQ(r.materials[0].name, "tab");
    EXPECT_EQ(r.materials[0].material.diffuse_texture, "maps/brick.png");
    EXPECT_EQ(r.materials[1].name, "ff");
    EXPECT_EQ(r.materials[1].material.diffuse_texture, "b.png");
    const MtlImport back = imported(parse_mtl(export_mtl("tab", r.materials[0].material).text, "back.mtl"));
    ASSERT_EQ(back.materials.size(), 1u);
    EXPECT_EQ(back.materials[0].material, r.materials[0].material);
}

// A CR or form feed between a map's words separates them as a space does (found by the MTL
// fuzzer: the options ended at the CR, the path began with it, and its export read back without).
TEST(MtlDiffuseMap, ACarriageReturnBetweenAMapsWordsIsABlank) {
    const MtlImport r = imported(parse_mtl("newmtl a\nKd 1 1 1\nmap_Kd -s 1 1 1 \ro 0 0 0 tex/file.tga\n", "a.mtl"));
    ASSERT_EQ(r.materials.size(), 1u);
    EXPECT_EQ(r.materials[0].material.diffuse_texture, "o 0 0 0 tex/file.tga");
    const MtlImport back = imported(parse_mtl(export_mtl("a", r.materials[0].material).text, "back.mtl"));
    ASSERT_EQ(back.materials.size(), 1u);
    EXPECT_EQ(back.materials[0].material, r.materials[0].material);
}

// A texture-only material (Kd black or missing, as some exporters write them) shows its texture.
TEST(MtlDiffuseMap, ABlackOrMissingKdBecomesWhiteWithAWarning) {
    const MtlImport r = imported(parse_mtl(
        "newmtl black\nKd 0 0 0\nmap_Kd a.png\nnewmtl none\nmap_Kd b.png\nnewmtl untextured\nKd 0 0 0\n", "a.mtl"));
    ASSERT_EQ(r.materials.size(), 3u);
    EXPECT_EQ(r.materials[0].material.diffuse, glm::vec3(1.0f));
    EXPECT_EQ(r.materials[1].material.diffuse, glm::vec3(1.0f));
    EXPECT_EQ(r.materials[2].material.diffuse, glm::vec3(0.0f)) << "no texture: black is what it says";
    const std::vector<std::string> expected = {
        "a.mtl:1: newmtl \"black\": Kd is black with a map_Kd: read as Kd 1 1 1, so that the texture's colour shows",
        "a.mtl:4: newmtl \"none\": no Kd with a map_Kd: read as Kd 1 1 1, so that the texture's colour shows",
    };
    EXPECT_EQ(r.warnings, expected);
    EXPECT_EQ(r.warnings_by_kind, (std::map<std::string, std::size_t>{{"texture", 2}}));
}

TEST(MtlDiffuseMap, MapKaOfTheSameFileTexturesTheAmbientToo) {
    const MtlImport r = imported(parse_mtl(
        "newmtl same\nKd 1 1 1\nmap_Ka wood.png\nmap_Kd wood.png\nnewmtl other\nKd 1 1 1\nmap_Kd wood.png\nmap_Ka dirt.png\n",
        "a.mtl"));
    ASSERT_EQ(r.materials.size(), 2u);
    EXPECT_TRUE(r.materials[0].material.texture_ambient);
    EXPECT_FALSE(r.materials[1].material.texture_ambient);
    EXPECT_EQ(r.warnings, std::vector<std::string>{"a.mtl:8: \"map_Ka\" is not used by phonglab, ignored"});
}

// ---------------------------------------------------------------------------------------------
// Names that are not UTF-8 (3ds Max, Windows tools): read as Windows-1252
// ---------------------------------------------------------------------------------------------

TEST(MtlNames, ANameThatIsNotUtf8IsReadAsWindows1252) {
    const MtlImport r = imported(parse_mtl("newmtl Caf\xe9 \x80 \x93quoted\x94\nKd 1 1 1\nmap_Kd D\xfcrer.png\n"
                                           "newmtl Caf\xc3\xa9\n",
                                           "a.mtl"));
    ASSERT_EQ(r.materials.size(), 2u);
    EXPECT_EQ(r.materials[0].name, "Caf\u00e9 \u20ac \u201cquoted\u201d");
    EXPECT_EQ(r.materials[0].material.diffuse_texture, "D\u00fcrer.png");
    EXPECT_EQ(r.materials[1].name, "Caf\u00e9") << "UTF-8 as it is";
    const std::vector<std::string> expected = {
        "a.mtl:1: newmtl \"Caf\\xe9 \\x80 \\x93quoted\\x94\" is not UTF-8: read as Windows-1252, "
        "\"Caf\u00e9 \u20ac \u201cquoted\u201d\"",
        "a.mtl:3: map_Kd path \"D\\xfcrer.png\" is not UTF-8: read as Windows-1252, \"D\u00fcrer.png\"",
    };
    EXPECT_EQ(r.warnings, expected);
    for (const std::string& w : r.warnings) EXPECT_TRUE(printable_line(w)) << w;
}

// ---------------------------------------------------------------------------------------------
// Colour spaces: linear (phonglab, assimp, tinyobjloader) or sRGB (three.js's MTLLoader)
// ---------------------------------------------------------------------------------------------

TEST(MtlColourSpace, SrgbColoursAreDecodedToLinear) {
    const std::string text = "newmtl x\nKa 0.2 0.2 0.2\nKd 0.5 1 0\nKs 0.04\nKe 2 0 0\nNs 10\n";
    const MtlImport linear = imported(parse_mtl(text, "a.mtl", Encoding::Linear));
    const MtlImport srgb = imported(parse_mtl(text, "a.mtl", Encoding::Srgb));
    ASSERT_EQ(srgb.materials.size(), 1u);
    EXPECT_EQ(linear.materials[0].material.diffuse, glm::vec3(0.5f, 1.0f, 0.0f));
    const Material& m = srgb.materials[0].material;
    EXPECT_EQ(m.diffuse, glm::vec3(float(srgb_to_linear(0.5)), 1.0f, 0.0f));
    EXPECT_NEAR(m.diffuse.x, 0.214041, 1e-6);
    EXPECT_EQ(m.ambient, glm::vec3(float(srgb_to_linear(0.2))));
    EXPECT_NEAR(m.specular.x, 0.04 / 12.92, 1e-9) << "the linear toe";
    EXPECT_NEAR(m.emissive.x, 4.9538, 1e-3) << "the curve goes on past 1";
    EXPECT_EQ(m.shininess, 10.0f) << "Ns is not a colour";
    EXPECT_TRUE(srgb.warnings.empty());
}

TEST(MtlColourSpace, AnSrgbValueIsClampedAfterItIsDecoded) {
    const MtlImport r = imported(parse_mtl("newmtl x\nKe 7 0 0\n", "a.mtl", Encoding::Srgb));
    ASSERT_EQ(r.materials.size(), 1u);
    EXPECT_EQ(r.materials[0].material.emissive.x, 64.0f);
    ASSERT_EQ(r.warnings.size(), 1u);
    EXPECT_EQ(r.warnings[0].rfind("a.mtl:2: Ke component [0] (sRGB 7, linear): ", 0), 0u) << r.warnings[0];
    EXPECT_NE(r.warnings[0].find(" is outside [0, 64], read as 64"), std::string::npos) << r.warnings[0];
}

// Export in sRGB, import in sRGB: the library's materials come back within a float's rounding.
TEST(MtlColourSpace, SrgbExportReadsBackAsTheSameColours) {
    Material m;
    m.ambient = {0.24725f, 0.1995f, 0.0745f};
    m.diffuse = {0.75164f, 0.60648f, 0.001f};
    m.specular = {0.628281f, 0.555802f, 0.366065f};
    m.emissive = {3.0f, 0.0f, 0.5f};
    const ExportResult out = export_mtl("gold", m, Encoding::Srgb);
    EXPECT_NE(out.text.find("(sRGB-encoded colours, as three.js's MTLLoader reads them)"), std::string::npos) << out.text;
    EXPECT_NE(out.text.find("Kd 0.8"), std::string::npos) << "0.75164 linear is 0.88 sRGB: " << out.text;
    const MtlImport back = imported(parse_mtl(out.text, "x.mtl", Encoding::Srgb));
    ASSERT_EQ(back.materials.size(), 1u);
    const Material& b = back.materials[0].material;
    for (const auto& [got, want] : {std::pair{b.ambient, m.ambient}, std::pair{b.diffuse, m.diffuse},
                                    std::pair{b.specular, m.specular}, std::pair{b.emissive, m.emissive}}) {
        for (int i = 0; i < 3; ++i) EXPECT_NEAR(got[i], want[i], 2e-7 * std::max(1.0f, want[i])) << i;
    }
    EXPECT_EQ(b.shininess, m.shininess);
}

TEST(MtlExport, ATextureIsWrittenAsMapKd) {
    Material m;
    m.diffuse_texture = "textures/wood.png";
    EXPECT_NE(export_mtl("x", m).text.find("\nmap_Kd textures/wood.png\n"), std::string::npos);
    EXPECT_EQ(export_mtl("x", m).text.find("map_Ka"), std::string::npos);
    m.texture_ambient = true;
    const MtlImport back = imported(parse_mtl(export_mtl("x", m).text, "x.mtl"));
    ASSERT_EQ(back.materials.size(), 1u);
    EXPECT_EQ(back.materials[0].material, m);
    EXPECT_EQ(export_glsl("x", m).warnings, std::vector<std::string>{"the diffuse texture is not carried by a GLSL snippet"});
}

}  // namespace
}  // namespace phonglab

// Export to MTL, GLSL/C++ and three.js, and MTL import.
#include "presets/preset_export.hpp"
#include "tests/support/child_with_deadline.hpp"
#include "tests/support/temp_dir.hpp"

#include <nlohmann/json.hpp>
#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <thread>
#include <tuple>

#include <fcntl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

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

MtlImport imported(const Result<MtlImport>& result) {
    if (!result.ok()) ADD_FAILURE() << result.error().message;
    return result.ok() ? result.value() : MtlImport{};
}

std::string error_of(const Result<MtlImport>& result) {
    return result.ok() ? std::string("(no error)") : result.error().message;
}

std::string error_of_import(const Result<ImportReport>& result) {
    return result.ok() ? std::string("(no error)") : result.error().message;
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
        ASSERT_TRUE(loaded.ok()) << entry.path;
        const Material& m = loaded.value().scene.material;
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
    for (std::size_t i = 0; i < kMaxMtlWarnings + 500; ++i) text += "Ni 1.5\n";
    const MtlImport r = imported(parse_mtl(text, "a.mtl"));
    ASSERT_EQ(r.warnings.size(), kMaxMtlWarnings + 1);
    EXPECT_EQ(r.warnings.front(), "a.mtl:2: \"Ni\" is not used by phonglab, ignored");
    EXPECT_EQ(r.warnings.back(), "a.mtl: 500 more warnings not shown");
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

// Whether `text` is one line that a terminal shows as it is: no byte below 0x20, no DEL.
bool printable_line(const std::string& text) {
    return std::none_of(text.begin(), text.end(), [](char c) {
        return static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) == 0x7F;
    });
}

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

// What a material's name can do to the text exported for it: nothing but be its name.
TEST(MtlMessages, ANameCannotBreakTheCommentItIsQuotedIn) {
    const std::string name = "evil\nnewmtl injected\n\x1b]0;t\x07";
    const ExportResult mtl = export_mtl(name, gold());
    std::size_t newmtl = 0;
    for (std::size_t at = 0; (at = mtl.text.find("\nnewmtl ", at)) != std::string::npos; ++at) ++newmtl;
    EXPECT_EQ(newmtl, 1u) << mtl.text;
    EXPECT_EQ(mtl.text.find('\x1b'), std::string::npos) << mtl.text;
    const MtlImport back = imported(parse_mtl(mtl.text, "x.mtl"));
    ASSERT_EQ(back.materials.size(), 1u);
    EXPECT_EQ(back.materials[0].material, gold());
    const ExportResult glsl = export_glsl("x\n#error injected", gold());
    EXPECT_EQ(glsl.text.find("\n#error"), std::string::npos) << glsl.text;
}

TEST(MtlEncoding, ANulByteIsRefusedAtItsLineAndColumn) {
    EXPECT_EQ(error_of(parse_mtl(std::string("newmtl x\nKd 1 \0 1\n", 18), "a.mtl")),
              "a.mtl:2:6: a NUL byte; MTL files must be UTF-8 text without NUL bytes");
    EXPECT_EQ(error_of(parse_mtl(std::string("newmtl x\n\0garbage", 17), "a.mtl")),
              "a.mtl:2:1: a NUL byte; MTL files must be UTF-8 text without NUL bytes");
}

TEST(MtlEncoding, Utf16AndUtf32AreNamed) {
    const std::string text = "newmtl x\nKd 1 1 1\n";
    for (const auto& [width, big_endian, name] : {std::tuple{2, false, "UTF-16LE"}, std::tuple{2, true, "UTF-16BE"},
                                                  std::tuple{4, false, "UTF-32LE"}, std::tuple{4, true, "UTF-32BE"}}) {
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

class MtlFiles : public ::testing::Test {
protected:
    void SetUp() override {
        const auto made =
            phonglab::testing::make_temp_dir(std::filesystem::temp_directory_path(), "mtl-files");
        ASSERT_TRUE(made.ok()) << made.error().message;
        dir_ = *made;
    }
    void TearDown() override {
        std::error_code ec;
        if (!dir_.empty()) std::filesystem::remove_all(dir_, ec);
    }
    static void write(const std::filesystem::path& path, const std::string& text) {
        std::ofstream out(path, std::ios::binary);
        out << text;
        ASSERT_TRUE(out.good()) << path;
    }
    static std::string read(const std::filesystem::path& path) {
        std::ifstream in(path, std::ios::binary);
        return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    }
    std::filesystem::path dir_;
};

// Read through the one opening path (core/support/file_read.hpp): a FIFO is refused at once, and
// the size limit is checked before a byte is read.
TEST_F(MtlFiles, AFifoIsRefusedWithoutBlocking) {
    const std::filesystem::path path = dir_ / "pipe.mtl";
    ASSERT_EQ(::mkfifo(path.c_str(), 0600), 0) << std::strerror(errno);
    const auto outcome = phonglab::testing_child::run([&] { return error_of(load_mtl(path)); }, std::chrono::seconds(5));
    ASSERT_TRUE(outcome.finished) << "load_mtl blocked on a FIFO: " << outcome.text;
    EXPECT_EQ(outcome.text, path.string() + ": is a FIFO (named pipe), not a regular file");
    EXPECT_EQ(error_of(load_mtl("/dev/zero")), "/dev/zero: is a character device, not a regular file");
}

TEST_F(MtlFiles, OverTheSizeLimit) {
    const std::filesystem::path path = dir_ / "big.mtl";
    write(path, "newmtl x\n");
    std::filesystem::resize_file(path, kMaxMtlBytes + 1);  // sparse: costs no disk
    EXPECT_EQ(error_of(load_mtl(path)), path.string() + ": the file is " + std::to_string(kMaxMtlBytes + 1) +
                                            " bytes, over the 67108864-byte limit for MTL files");
    std::filesystem::resize_file(path, 9);
    EXPECT_EQ(imported(load_mtl(path)).materials.size(), 1u);
}

// ---------------------------------------------------------------------------------------------
// import_mtl: an existing file is never replaced unless asked to; never the MTL itself
// ---------------------------------------------------------------------------------------------

MtlImport materials(const std::vector<std::string>& names) {
    std::string text;
    for (const std::string& name : names) text += "newmtl " + name + "\nKd 0.5 0.25 0.125\nNs 10\n";
    return imported(parse_mtl(text, "lib.mtl"));
}

ImportReport imported_files(const Result<ImportReport>& result) {
    if (!result.ok()) ADD_FAILURE() << result.error().message;
    return result.ok() ? result.value() : ImportReport{};
}

TEST_F(MtlFiles, ImportNumbersPastExistingFilesAndKeepsThemByteIdentical) {
    const std::filesystem::path out = dir_ / "out";
    std::filesystem::create_directory(out);
    write(out / "gold.json", "my own gold, not even JSON");
    write(out / "gold-2.json", "{}");
    write(out / "jade.json", "jade");
    const ImportReport r = imported_files(import_mtl(materials({"gold", "gold", "jade", "ruby"}), dir_ / "lib.mtl", out, false));
    ASSERT_TRUE(r.errors.empty()) << r.errors.front();
    ASSERT_EQ(r.written.size(), 4u);
    // Each takes the next name that is neither on disk nor given to an earlier material; `kept`
    // is the first existing file it passed over.
    EXPECT_EQ(r.written[0].path, out / "gold-3.json");
    EXPECT_EQ(r.written[0].kept, out / "gold.json");
    EXPECT_EQ(r.written[1].path, out / "gold-4.json");
    EXPECT_EQ(r.written[1].kept, out / "gold.json");
    EXPECT_EQ(r.written[2].path, out / "jade-2.json");
    EXPECT_EQ(r.written[2].kept, out / "jade.json");
    EXPECT_EQ(r.written[3].path, out / "ruby.json");
    EXPECT_TRUE(r.written[3].kept.empty());
    EXPECT_EQ(describe_kept(r.written[0]), (out / "gold.json").string() + " exists; wrote " + (out / "gold-3.json").string());
    EXPECT_EQ(read(out / "gold.json"), "my own gold, not even JSON");
    EXPECT_EQ(read(out / "gold-2.json"), "{}");
    EXPECT_EQ(read(out / "jade.json"), "jade");
    for (const ImportedFile& file : r.written) {
        PresetResult loaded = load_preset(file.path);
        ASSERT_TRUE(loaded.ok()) << loaded.error().message;
        EXPECT_EQ(loaded.value().scene.material.diffuse, glm::vec3(0.5f, 0.25f, 0.125f));
    }
}

// A clash inside the MTL alone is numbered as it always was, without a word.
TEST_F(MtlFiles, ImportNumbersAClashInsideTheMtlPastAnExistingFile) {
    const std::filesystem::path out = dir_ / "out";
    std::filesystem::create_directory(out);
    write(out / "gold-2.json", "mine");
    const ImportReport r = imported_files(import_mtl(materials({"gold", "gold"}), dir_ / "lib.mtl", out, false));
    ASSERT_EQ(r.written.size(), 2u);
    EXPECT_EQ(r.written[0].path, out / "gold.json");
    EXPECT_TRUE(r.written[0].kept.empty());
    EXPECT_EQ(r.written[1].path, out / "gold-3.json");
    EXPECT_EQ(r.written[1].kept, out / "gold-2.json");
    EXPECT_EQ(read(out / "gold-2.json"), "mine");
}

// Anything there counts as taken: a folder, a symbolic link (dangling too), a FIFO.
TEST_F(MtlFiles, ImportNeverWritesOverAnythingThatExists) {
    const std::filesystem::path out = dir_ / "out";
    std::filesystem::create_directory(out);
    std::filesystem::create_directory(out / "a.json");
    std::filesystem::create_symlink("nowhere.json", out / "b.json");
    ASSERT_EQ(::mkfifo((out / "c.json").c_str(), 0600), 0);
    const ImportReport r = imported_files(import_mtl(materials({"a", "b", "c"}), dir_ / "lib.mtl", out, false));
    ASSERT_TRUE(r.errors.empty()) << r.errors.front();
    ASSERT_EQ(r.written.size(), 3u);
    EXPECT_EQ(r.written[0].path, out / "a-2.json");
    EXPECT_EQ(r.written[1].path, out / "b-2.json");
    EXPECT_EQ(r.written[2].path, out / "c-2.json");
    EXPECT_TRUE(std::filesystem::is_symlink(out / "b.json"));
    EXPECT_FALSE(std::filesystem::exists(out / "nowhere.json"));
}

TEST_F(MtlFiles, ImportWithReplaceWritesOverExistingPresets) {
    const std::filesystem::path out = dir_ / "out";
    std::filesystem::create_directory(out);
    write(out / "gold.json", "old");
    const ImportReport r = imported_files(import_mtl(materials({"gold", "gold"}), dir_ / "lib.mtl", out, true));
    ASSERT_TRUE(r.errors.empty()) << r.errors.front();
    ASSERT_EQ(r.written.size(), 2u);
    EXPECT_EQ(r.written[0].path, out / "gold.json");
    EXPECT_TRUE(r.written[0].kept.empty());
    EXPECT_EQ(r.written[1].path, out / "gold-2.json");  // clashes inside the MTL are still numbered
    EXPECT_NE(read(out / "gold.json"), "old");
    EXPECT_TRUE(load_preset(out / "gold.json").ok());
}

// The MTL itself is never an output, however it is spelt: by default it is an existing file
// like any other (numbered past), with replace the whole import is refused before anything is
// written.
TEST_F(MtlFiles, ImportNeverWritesOverTheMtlItself) {
    const std::filesystem::path out = dir_ / "out";
    std::filesystem::create_directory(out);
    const std::string text = "newmtl gold\nKd 1 1 1\nnewmtl ruby\nKd 1 0 0\n";
    write(out / "gold.json", text);  // an MTL file that happens to have this name
    std::filesystem::create_symlink(out / "gold.json", dir_ / "lib.mtl");
    for (const std::filesystem::path& input : {out / "gold.json", dir_ / "lib.mtl", out / "." / "gold.json"}) {
        SCOPED_TRACE(input.string());
        const MtlImport mtl = imported(load_mtl(input));
        EXPECT_EQ(error_of_import(import_mtl(mtl, input, out, true)),
                  (out / "gold.json").string() + ": is the MTL file being imported; not replaced (nothing written)");
        EXPECT_FALSE(std::filesystem::exists(out / "ruby.json")) << "nothing is written";
        EXPECT_EQ(read(out / "gold.json"), text);
    }
    const ImportReport r = imported_files(import_mtl(imported(load_mtl(dir_ / "lib.mtl")), dir_ / "lib.mtl", out, false));
    ASSERT_EQ(r.written.size(), 2u);
    EXPECT_EQ(r.written[0].path, out / "gold-2.json");
    EXPECT_EQ(read(out / "gold.json"), text);
}

// Another process creates the very file a save is about to publish, between the check of which
// names are free and the last step (simulated by the fault hook at WriteStep::Rename, which finds
// the target's name from the temporary file beside it). The racer's file stays byte-identical and
// the material takes the next free number.
TEST_F(MtlFiles, ImportTakesTheNextNumberWhenAFileAppearsBeforeItIsPublished) {
    const std::filesystem::path out = dir_ / "out";
    std::filesystem::create_directory(out);
    write(out / "gold.json", "my own gold");
    std::vector<std::filesystem::path> raced;
    set_save_fault_hook([&](SaveStep step) {
        if (step != SaveStep::Rename || !raced.empty()) return 0;
        for (const auto& entry : std::filesystem::directory_iterator(out)) {
            const std::string name = entry.path().filename().string();
            if (!is_atomic_temp_name(name)) continue;
            raced.push_back(out / name.substr(1, name.rfind(".tmp-") - 1));
            write(raced.back(), "the racer's bytes");
        }
        return 0;
    });
    const auto result = import_mtl(materials({"gold", "ruby"}), dir_ / "lib.mtl", out, false);
    set_save_fault_hook({});
    const ImportReport r = imported_files(result);
    ASSERT_EQ(raced, std::vector<std::filesystem::path>{out / "gold-2.json"});
    ASSERT_TRUE(r.errors.empty()) << r.errors.front();
    ASSERT_EQ(r.written.size(), 2u);
    EXPECT_EQ(r.written[0].path, out / "gold-3.json");
    EXPECT_EQ(r.written[0].kept, out / "gold.json");
    EXPECT_EQ(r.written[1].path, out / "ruby.json");
    EXPECT_EQ(read(out / "gold.json"), "my own gold");
    EXPECT_EQ(read(out / "gold-2.json"), "the racer's bytes");
    EXPECT_TRUE(load_preset(out / "gold-3.json").ok());
}

// A material that cannot be saved is named (escaped) with its line; the others are written.
TEST_F(MtlFiles, ImportNamesAMaterialThatCannotBeSaved) {
    const std::filesystem::path out = dir_ / "out";
    std::filesystem::create_directory(out);
    const MtlImport mtl = imported(parse_mtl("newmtl ok\nKd 1 1 1\nnewmtl caf\xe9\x1b[2J\nKd 1 1 1\n", "lib.mtl"));
    const ImportReport r = imported_files(import_mtl(mtl, dir_ / "lib.mtl", out, false));
    ASSERT_EQ(r.written.size(), 1u);
    EXPECT_EQ(r.written[0].path, out / "ok.json");
    ASSERT_EQ(r.errors.size(), 1u);
    EXPECT_EQ(r.errors[0], "lib.mtl:3: newmtl \"caf\\xe9\\x1b[2J\": " + (out / "caf[2J.json").string() +
                               ": cannot save: the name is not valid UTF-8 (nothing was written)");
    EXPECT_TRUE(printable_line(r.errors[0])) << r.errors[0];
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

// Export to MTL, GLSL/C++ and three.js, and MTL import.
#include "presets/preset_export.hpp"
#include "tests/support/child_with_deadline.hpp"
#include "tests/support/temp_dir.hpp"
#include "tests/support/mtl_test_support.hpp"
#include "tests/support/text_files.hpp"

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

using testing::error_of;
using testing::imported;
using testing::printable_line;

Material gold() {
    Material m;
    m.ambient = {0.24725f, 0.1995f, 0.0745f};
    m.diffuse = {0.75164f, 0.60648f, 0.22648f};
    m.specular = {0.628281f, 0.555802f, 0.366065f};
    m.emissive = {0.0f, 0.0f, 0.0f};
    m.shininess = 51.2f;
    return m;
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
    // parse_mtl transcodes names that are not UTF-8; a reader of its own may not.
    MtlImport mtl = imported(parse_mtl("newmtl ok\nKd 1 1 1\nnewmtl other\nKd 1 1 1\n", "lib.mtl"));
    mtl.materials[1].name = "caf\xe9\x1b[2J";
    mtl.materials[1].origin = "lib.mtl:3";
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

// `phonglab import` and `phonglab export` from the command line: nothing that exists is replaced
// without --force, and no output is ever the input itself.
#include "tests/support/run_phonglab.hpp"
#include "tests/support/text_files.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using phonglab::testing::one_line;
using phonglab::testing::write_text;
using phonglab::testing::describe;
using phonglab::testing::read_text;
using phonglab::testing::run_phonglab;
using phonglab::testing::RunResult;

fs::path library_preset(const std::string& name) {
    return fs::path(PHONGLAB_SOURCE_DIR) / "presets" / "library" / name;
}

// The lines of `text`, without their '\n'.
std::vector<std::string> lines(const std::string& text) {
    std::vector<std::string> out;
    std::size_t start = 0;
    for (std::size_t end; (end = text.find('\n', start)) != std::string::npos; start = end + 1) {
        out.push_back(text.substr(start, end - start));
    }
    if (start < text.size()) out.push_back(text.substr(start));
    return out;
}

class ImportCli : public phonglab::testing::CliTest {
protected:
    ImportCli() : CliTest("import-cli") {}

    void SetUp() override {
        CliTest::SetUp();
        write_text(work_ / "lib.mtl", "newmtl gold\nKd 0.75 0.6 0.22\nNs 51.2\nnewmtl ruby\nKd 0.61 0.04 0.04\nNs 76.8\n");
        fs::create_directory(work_ / "out");
    }

    RunResult run(const std::vector<std::string>& args) { return run_phonglab(args, work_, capture_); }
};

TEST_F(ImportCli, AnExistingFileIsKeptByteIdenticalAndTheNewOneNumbered) {
    const std::string mine = read_text(library_preset("jade.json"));
    write_text(work_ / "out" / "gold.json", mine);
    write_text(work_ / "out" / "ruby.json", "not even JSON");
    const RunResult r = run({"import", "lib.mtl", "-o", "out", "--verbose"});
    ASSERT_EQ(r.exit_code, 0) << describe(r);
    EXPECT_EQ(r.out, "out/gold-2.json\nout/ruby-2.json\n") << describe(r);
    EXPECT_EQ(lines(r.err), (std::vector<std::string>{
                                "phonglab import: out/gold.json exists; wrote out/gold-2.json",
                                "phonglab import: out/ruby.json exists; wrote out/ruby-2.json",
                                "phonglab import: lib.mtl: 2 materials, 2 presets written to out (2 numbered beside an "
                                "existing file); no warnings"}))
        << describe(r);
    EXPECT_EQ(read_text(work_ / "out" / "gold.json"), mine);
    EXPECT_EQ(read_text(work_ / "out" / "ruby.json"), "not even JSON");
    EXPECT_NE(read_text(work_ / "out" / "gold-2.json").find("\"name\": \"gold\""), std::string::npos);

    // Again: the next free number, the earlier imports kept too.
    const std::string first = read_text(work_ / "out" / "gold-2.json");
    const RunResult again = run({"import", "lib.mtl", "-o", "out"});
    ASSERT_EQ(again.exit_code, 0) << describe(again);
    EXPECT_EQ(again.out, "out/gold-3.json\nout/ruby-3.json\n") << describe(again);
    EXPECT_EQ(again.err, "phonglab import: lib.mtl: 2 materials, 2 presets written to out (2 numbered beside an "
                         "existing file); no warnings\n") << "without --verbose: the summary alone";
    EXPECT_EQ(read_text(work_ / "out" / "gold-2.json"), first);
}

TEST_F(ImportCli, ForceReplacesExistingPresets) {
    write_text(work_ / "out" / "gold.json", "old");
    const RunResult r = run({"import", "lib.mtl", "-o", "out", "--force"});
    ASSERT_EQ(r.exit_code, 0) << describe(r);
    EXPECT_EQ(r.out, "out/gold.json\nout/ruby.json\n") << describe(r);
    EXPECT_EQ(r.err, "phonglab import: lib.mtl: 2 materials, 2 presets written to out (1 replaced, as --force asks); "
                     "no warnings\n") << describe(r);
    EXPECT_NE(read_text(work_ / "out" / "gold.json").find("\"name\": \"gold\""), std::string::npos);
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(work_ / "out")) names.push_back(entry.path().filename().string());
    std::sort(names.begin(), names.end());
    EXPECT_EQ(names, (std::vector<std::string>{"gold.json", "ruby.json"})) << "no temporary file is left";
}

// An MTL file that is itself in the folder, under a name an output would take.
TEST_F(ImportCli, TheMtlFileIsNeverAnOutput) {
    const std::string text = read_text(work_ / "lib.mtl");
    fs::rename(work_ / "lib.mtl", work_ / "out" / "gold.json");
    for (const std::string input : {"out/gold.json", "./out/gold.json", "out/../out/gold.json"}) {
        const RunResult r = run({"import", input, "-o", "out", "--force"});
        EXPECT_EQ(r.exit_code, 2) << describe(r);
        EXPECT_EQ(r.err, "phonglab import: out/gold.json: is the MTL file being imported; not replaced (nothing written)\n")
            << describe(r);
        EXPECT_EQ(read_text(work_ / "out" / "gold.json"), text);
        EXPECT_FALSE(fs::exists(work_ / "out" / "ruby.json")) << "nothing is written";
    }
    const RunResult r = run({"import", "out/gold.json", "-o", "out"});
    ASSERT_EQ(r.exit_code, 0) << describe(r);
    EXPECT_EQ(r.out, "out/gold-2.json\nout/ruby.json\n") << describe(r);
    EXPECT_EQ(read_text(work_ / "out" / "gold.json"), text);
}

// A real scene's file: one summary line counting the warnings by kind; --verbose lists each.
TEST_F(ImportCli, OneSummaryLineAndEveryWarningWithVerbose) {
    std::string text = "# Blender MTL File\n";
    for (int i = 0; i < 40; ++i) {
        text += "newmtl m" + std::to_string(i) + "\nNs 225\nKa 1 1 1\nKd 0.8 0.8 0.8\nKs 0.5 0.5 0.5\nKe 0 0 0\n"
                "Ni 1.45\nd 1\nillum 3\nmap_Bump n.png\n";
    }
    write_text(work_ / "scene.mtl", text);
    const RunResult r = run({"import", "scene.mtl", "-o", "new/folder"});
    ASSERT_EQ(r.exit_code, 0) << describe(r);
    EXPECT_EQ(lines(r.out).size(), 40u) << describe(r);
    EXPECT_TRUE(fs::is_regular_file(work_ / "new" / "folder" / "m39.json")) << "the folder is made";
    EXPECT_EQ(r.err, "phonglab import: scene.mtl: 40 materials, 40 presets written to new/folder; 42 warnings: "
                     "40 illum, 1 unused map, 1 unused statement (--verbose lists them)\n") << describe(r);
    const RunResult verbose = run({"import", "scene.mtl", "-o", "again", "-v"});
    ASSERT_EQ(verbose.exit_code, 0) << describe(verbose);
    const std::vector<std::string> err = lines(verbose.err);
    ASSERT_EQ(err.size(), 43u) << describe(verbose);
    EXPECT_EQ(err[0], "phonglab import: warning: scene.mtl:8: \"Ni\" is not used by phonglab, ignored (40 statements in the file)");
    EXPECT_EQ(err[42], "phonglab import: scene.mtl: 40 materials, 40 presets written to again; 42 warnings: "
                       "40 illum, 1 unused map, 1 unused statement");
}

// The folder: made when missing, refused when it is a file; a bad --colour-space is one line.
TEST_F(ImportCli, TheOutputFolderAndTheColourSpace) {
    write_text(work_ / "file", "x");
    RunResult r = run({"import", "lib.mtl", "-o", "file"});
    EXPECT_EQ(r.exit_code, 2) << describe(r);
    EXPECT_EQ(r.err, "phonglab import: -o file: not a folder\n") << describe(r);
    EXPECT_EQ(read_text(work_ / "file"), "x");
    r = run({"import", "lib.mtl", "-o", "out", "--colour-space", "rgb"});
    EXPECT_EQ(r.exit_code, 2) << describe(r);
    EXPECT_EQ(r.err, "phonglab import: --colour-space: must be linear or srgb, got \"rgb\"\n") << describe(r);
    EXPECT_TRUE(fs::is_empty(work_ / "out"));
    r = run({"export", "gold", "--format", "threejs", "--colour-space", "srgb"});
    EXPECT_EQ(r.exit_code, 2) << describe(r);
    EXPECT_TRUE(one_line(r.err)) << describe(r);
    r = run({"import", "lib.mtl", "-o", "out", "--colour-space", "srgb"});
    ASSERT_EQ(r.exit_code, 0) << describe(r);
    EXPECT_NE(read_text(work_ / "out" / "gold.json").find("0.5225"), std::string::npos)
        << "Kd 0.75 (sRGB) is 0.5225 linear: " << read_text(work_ / "out" / "gold.json");
}

// map_Kd's path is relative to the MTL's folder; the preset names it from its own folder.
TEST_F(ImportCli, ATexturePathIsMadeRelativeToThePreset) {
    fs::create_directories(work_ / "models" / "tex");
    write_text(work_ / "models" / "tex" / "wood.png", "not read by import");
    write_text(work_ / "models" / "wood.mtl", "newmtl wood\nKd 1 1 1\nmap_Kd tex\\wood.png\nnewmtl gone\nKd 1 1 1\nmap_Kd nope.png\n"
                                              "newmtl shouted\nKd 1 1 1\nmap_Kd TEX\\WOOD.PNG\n");
    const RunResult r = run({"import", "models/wood.mtl", "-o", "presets", "--verbose"});
    ASSERT_EQ(r.exit_code, 0) << describe(r);
    EXPECT_NE(read_text(work_ / "presets" / "wood.json").find("\"diffuse_texture\": \"../models/tex/wood.png\""),
              std::string::npos) << read_text(work_ / "presets" / "wood.json");
    EXPECT_NE(r.err.find("phonglab import: warning: models/wood.mtl:4: newmtl \"gone\": map_Kd: " +
                         (work_ / "models" / "nope.png").string() + ": no such file; the preset names it all the same\n"),
              std::string::npos) << describe(r);
    // A path in another case (an MTL from Windows): the preset names the file there is.
    EXPECT_NE(read_text(work_ / "presets" / "shouted.json").find("\"diffuse_texture\": \"../models/tex/wood.png\""),
              std::string::npos) << read_text(work_ / "presets" / "shouted.json");
    EXPECT_NE(r.err.find("phonglab import: warning: models/wood.mtl:7: newmtl \"shouted\": map_Kd: WOOD.PNG is " +
                         (work_ / "models" / "tex" / "wood.png").string() +
                         " (the MTL spells it in another case); the preset names that file\n"),
              std::string::npos) << describe(r);
    EXPECT_NE(r.err.find("; 2 warnings: 2 texture\n"), std::string::npos) << describe(r);
    // And back out: export names the texture from where the MTL is written.
    const RunResult out = run({"export", "presets/wood.json", "--format", "mtl", "-o", "models/back.mtl"});
    ASSERT_EQ(out.exit_code, 0) << describe(out);
    EXPECT_NE(read_text(work_ / "models" / "back.mtl").find("\nmap_Kd tex/wood.png\n"), std::string::npos)
        << read_text(work_ / "models" / "back.mtl");
}

// `export -o` the very preset it reads, by any name: refused, the preset byte-identical.
TEST_F(ImportCli, ExportNeverWritesOverItsInput) {
    const std::string text = read_text(library_preset("gold.json"));
    write_text(work_ / "P.json", text);
    fs::create_symlink("P.json", work_ / "link.json");
    fs::create_hard_link(work_ / "P.json", work_ / "hard.json");
    for (const std::string& output :
         std::vector<std::string>{"P.json", "./P.json", "link.json", "hard.json", (work_ / "P.json").string()}) {
        const RunResult r = run({"export", "P.json", "--format", "mtl", "-o", output});
        EXPECT_EQ(r.exit_code, 2) << output << "\n" << describe(r);
        EXPECT_EQ(lines(r.err).size(), 1u) << describe(r);
        EXPECT_NE(r.err.find("-o " + output + ": is the preset being exported; not replaced"), std::string::npos)
            << describe(r);
        EXPECT_EQ(read_text(work_ / "P.json"), text) << output;
    }
    EXPECT_TRUE(fs::is_symlink(work_ / "link.json"));
    // Another file is written as before.
    const RunResult r = run({"export", "P.json", "--format", "mtl", "-o", "P.mtl"});
    EXPECT_EQ(r.exit_code, 0) << describe(r);
    EXPECT_NE(read_text(work_ / "P.mtl").find("newmtl gold"), std::string::npos);
}

}  // namespace

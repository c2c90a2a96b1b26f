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
    const RunResult r = run({"import", "lib.mtl", "-o", "out"});
    ASSERT_EQ(r.exit_code, 0) << describe(r);
    EXPECT_EQ(r.out, "out/gold-2.json\nout/ruby-2.json\n") << describe(r);
    EXPECT_EQ(lines(r.err), (std::vector<std::string>{"phonglab import: out/gold.json exists; wrote out/gold-2.json",
                                                      "phonglab import: out/ruby.json exists; wrote out/ruby-2.json"}))
        << describe(r);
    EXPECT_EQ(read_text(work_ / "out" / "gold.json"), mine);
    EXPECT_EQ(read_text(work_ / "out" / "ruby.json"), "not even JSON");
    EXPECT_NE(read_text(work_ / "out" / "gold-2.json").find("\"name\": \"gold\""), std::string::npos);

    // Again: the next free number, the earlier imports kept too.
    const std::string first = read_text(work_ / "out" / "gold-2.json");
    const RunResult again = run({"import", "lib.mtl", "-o", "out"});
    ASSERT_EQ(again.exit_code, 0) << describe(again);
    EXPECT_EQ(again.out, "out/gold-3.json\nout/ruby-3.json\n") << describe(again);
    EXPECT_EQ(read_text(work_ / "out" / "gold-2.json"), first);
}

TEST_F(ImportCli, ForceReplacesExistingPresets) {
    write_text(work_ / "out" / "gold.json", "old");
    const RunResult r = run({"import", "lib.mtl", "-o", "out", "--force"});
    ASSERT_EQ(r.exit_code, 0) << describe(r);
    EXPECT_EQ(r.out, "out/gold.json\nout/ruby.json\n") << describe(r);
    EXPECT_EQ(r.err, "") << describe(r);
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

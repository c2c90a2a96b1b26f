// End-to-end tests of `phonglab diff`: the real binary, run as a child process (fork/exec, no
// shell), with its stdout, stderr and exit code captured. Every test works in a fresh temporary
// directory that is also the child's working directory; the inputs are written with write_png.
#include "core/imaging/image.hpp"
#include "core/imaging/png_io.hpp"
#include "tests/support/images.hpp"
#include "tests/support/run_phonglab.hpp"
#include "tests/support/text_files.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cerrno>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <fcntl.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#ifndef PHONGLAB_EXE
#error "PHONGLAB_EXE must name the phonglab binary"
#endif

extern char** environ;

namespace fs = std::filesystem;
using phonglab::testing::one_line;
using phonglab::testing::must_read_png;
using phonglab::testing::must_write_png;
using phonglab::Image;
using phonglab::PngText;

using phonglab::testing::describe;
using phonglab::testing::solid_image;
using phonglab::testing::read_text;
using phonglab::testing::run_phonglab;
using phonglab::testing::RunResult;

namespace {


// One line on stderr, ending in a newline.
std::string preset_json(int shininess) {
    return R"({"format": "phonglab.preset", "version": 1, "name": "t", "material": {)"
           R"("ambient": [0.8, 0.3, 0.2], "diffuse": [0.8, 0.3, 0.2], "specular": [0.5, 0.5, 0.5], )"
           R"("emissive": [0, 0, 0], "shininess": )" +
           std::to_string(shininess) + "}}";
}

class DiffCli : public phonglab::testing::CliTest {
protected:
    DiffCli() : CliTest("diff-cli") {}

    RunResult diff(std::vector<std::string> args) {
        args.insert(args.begin(), "diff");
        return run_phonglab(args, work_, capture_);
    }

    void write(const std::string& name, const Image& image, const PngText& text = {}) {
        must_write_png(work_ / name, image, text);
    }

    // a.png and b.png: 8x6 grey, b with one pixel 3 levels brighter in green at (5, 2).
    void write_pair() {
        const Image a = solid_image(8, 6, 100, 100, 100);
        Image b = a;
        b.at(5, 2)[1] = 103;
        write("a.png", a);
        write("b.png", b);
    }

};

TEST_F(DiffCli, IdenticalImagesExitZero) {
    write("a.png", solid_image(8, 6, 10, 20, 30));
    write("b.png", solid_image(8, 6, 10, 20, 30));
    const RunResult r = diff({"a.png", "b.png"});
    EXPECT_EQ(r.exit_code, 0) << describe(r);
    EXPECT_NE(r.out.find("PSNR            inf dB"), std::string::npos) << describe(r);
    EXPECT_NE(r.out.find("result          PASS"), std::string::npos) << describe(r);
    EXPECT_NE(r.out.find("settings: not recorded"), std::string::npos) << describe(r);
    EXPECT_EQ(r.err, "");
}

TEST_F(DiffCli, DifferentImagesExitOneAndWriteAHeatMap) {
    write_pair();
    const RunResult r = diff({"a.png", "b.png", "-o", "diff.png"});
    EXPECT_EQ(r.exit_code, 1) << describe(r);
    EXPECT_NE(r.out.find("worst pixel     (5, 2)"), std::string::npos) << describe(r);
    EXPECT_NE(r.out.find("result          FAIL"), std::string::npos) << describe(r);
    ASSERT_TRUE(fs::is_regular_file(work_ / "diff.png")) << describe(r);
    const Image heat = must_read_png(work_ / "diff.png");
    EXPECT_GT(heat.height, 6);
    const std::uint8_t* hot = heat.at(5, 2);
    EXPECT_GT(hot[0] + hot[1] + hot[2], 60);
    const std::uint8_t* cold = heat.at(0, 0);
    EXPECT_EQ(cold[0] + cold[1] + cold[2], 0);
}

TEST_F(DiffCli, ThresholdsDecideTheExitCode) {
    write_pair();
    EXPECT_EQ(diff({"a.png", "b.png", "--max-delta", "3"}).exit_code, 0);
    EXPECT_EQ(diff({"a.png", "b.png", "--max-delta", "2"}).exit_code, 1);
    // 1 pixel of 48 over threshold.
    EXPECT_EQ(diff({"a.png", "b.png", "--max-fail-fraction", "0.03"}).exit_code, 0);
    EXPECT_EQ(diff({"a.png", "b.png", "--max-fail-fraction", "0.02"}).exit_code, 1);
    // Mean |delta| = 3 / 144.
    EXPECT_EQ(diff({"a.png", "b.png", "--max-delta", "3", "--mean-delta", "0.03"}).exit_code, 0);
    EXPECT_EQ(diff({"a.png", "b.png", "--max-delta", "3", "--mean-delta", "0.02"}).exit_code, 1);
}

TEST_F(DiffCli, AaTolerantPassesAShiftedEdge) {
    Image a = solid_image(10, 4, 0, 0, 0), b = solid_image(10, 4, 0, 0, 0);
    for (int y = 0; y < 4; ++y) {
        for (int x = 5; x < 10; ++x) a.at(x, y)[0] = a.at(x, y)[1] = a.at(x, y)[2] = 255;
        for (int x = 6; x < 10; ++x) b.at(x, y)[0] = b.at(x, y)[1] = b.at(x, y)[2] = 255;
    }
    write("a.png", a);
    write("b.png", b);
    EXPECT_EQ(diff({"a.png", "b.png"}).exit_code, 1);
    const RunResult r = diff({"a.png", "b.png", "--aa-tolerant"});
    EXPECT_EQ(r.exit_code, 0) << describe(r);
}

TEST_F(DiffCli, SizesThatDifferAreAnError) {
    write("a.png", solid_image(64, 64, 0, 0, 0));
    write("b.png", solid_image(32, 32, 0, 0, 0));
    const RunResult r = diff({"a.png", "b.png"});
    EXPECT_EQ(r.exit_code, 2) << describe(r);
    EXPECT_EQ(r.err, "phonglab diff: a.png is 64x64, b.png is 32x32\n");
    EXPECT_EQ(r.out, "");
}

TEST_F(DiffCli, MissingFileIsAnError) {
    write("a.png", solid_image(4, 4, 0, 0, 0));
    const RunResult r = diff({"a.png", "missing.png"});
    EXPECT_EQ(r.exit_code, 2) << describe(r);
    EXPECT_TRUE(one_line(r.err)) << describe(r);
    EXPECT_NE(r.err.find("missing.png"), std::string::npos) << describe(r);
    EXPECT_EQ(r.out, "");
}

TEST_F(DiffCli, TruncatedPngIsAnErrorNamingThePath) {
    write("a.png", solid_image(16, 16, 0, 0, 0));
    write("full.png", solid_image(16, 16, 1, 2, 3));
    std::string bytes = read_text(work_ / "full.png");
    ASSERT_GT(bytes.size(), 40u);
    bytes.resize(bytes.size() / 2);
    {
        std::ofstream out(work_ / "cut.png", std::ios::binary);
        out << bytes;
    }
    const RunResult r = diff({"a.png", "cut.png"});
    EXPECT_EQ(r.exit_code, 2) << describe(r);
    EXPECT_TRUE(one_line(r.err)) << describe(r);
    EXPECT_NE(r.err.find("cut.png"), std::string::npos) << describe(r);
    EXPECT_EQ(r.out, "");
}

TEST_F(DiffCli, BadThresholdsAreErrors) {
    write_pair();
    for (const std::vector<std::string>& extra : std::vector<std::vector<std::string>>{
             {"--max-delta", "-1"},
             {"--max-delta", "256"},
             {"--max-delta", "1.5"},
             {"--mean-delta", "nan"},
             {"--mean-delta", "inf"},
             {"--mean-delta", "-0.5"},
             {"--max-fail-fraction", "1.5"},
             {"--max-fail-fraction", "-0.1"},
             {"--max-fail-fraction", "nan"},
         }) {
        std::vector<std::string> args{"a.png", "b.png"};
        args.insert(args.end(), extra.begin(), extra.end());
        const RunResult r = diff(args);
        EXPECT_EQ(r.exit_code, 2) << extra[0] << " " << extra[1] << "\n" << describe(r);
        EXPECT_TRUE(one_line(r.err)) << describe(r);
        EXPECT_NE(r.err.find(extra[0]), std::string::npos) << describe(r);
        EXPECT_EQ(r.out, "");
    }
}

TEST_F(DiffCli, HeatMapThatCannotBeWrittenIsAnError) {
    write_pair();
    const RunResult r = diff({"a.png", "b.png", "-o", "no-such-folder/diff.png"});
    EXPECT_EQ(r.exit_code, 2) << describe(r);
    EXPECT_TRUE(one_line(r.err)) << describe(r);
    EXPECT_NE(r.err.find("no-such-folder/diff.png"), std::string::npos) << describe(r);
}

TEST_F(DiffCli, JsonReportParses) {
    write_pair();
    const RunResult r = diff({"a.png", "b.png", "--json", "--max-delta", "1"});
    EXPECT_EQ(r.exit_code, 1) << describe(r);
    nlohmann::json j;
    ASSERT_NO_THROW(j = nlohmann::json::parse(r.out)) << describe(r);
    for (const char* key : {"pass", "identical", "width", "height", "pixels", "max_delta",
                            "max_delta_any", "mean_delta", "mean_delta_all", "psnr_db",
                            "over_threshold", "over_fraction", "worst", "options",
                            "settings_compared", "settings_differ"}) {
        EXPECT_TRUE(j.contains(key)) << key << "\n" << r.out;
    }
    EXPECT_EQ(j["pass"], false);
    EXPECT_EQ(j["width"], 8);
    EXPECT_EQ(j["max_delta"], nlohmann::json::parse("[0, 3, 0]"));
    EXPECT_EQ(j["worst"]["x"], 5);
    EXPECT_EQ(j["worst"]["y"], 2);
    EXPECT_EQ(j["over_threshold"], 1);
    EXPECT_EQ(j["options"]["max_delta"], 1);
    EXPECT_TRUE(j["settings_differ"].empty());

    write("c.png", solid_image(8, 6, 100, 100, 100));
    const RunResult same = diff({"a.png", "c.png", "--json"});
    EXPECT_EQ(same.exit_code, 0) << describe(same);
    const auto js = nlohmann::json::parse(same.out);
    EXPECT_EQ(js["psnr_db"], "inf");
    EXPECT_EQ(js["pass"], true);
}

TEST_F(DiffCli, ListsTheSettingsThatDiffer) {
    const Image image = solid_image(8, 8, 50, 60, 70);
    write("a.png", image, {{"phonglab.preset", preset_json(32)}});
    write("b.png", image, {{"phonglab.preset", preset_json(64)}});
    const RunResult r = diff({"a.png", "b.png"});
    EXPECT_EQ(r.exit_code, 0) << describe(r);  // the pixels are the same
    EXPECT_NE(r.out.find("settings differ: /material/shininess: 32 -> 64"), std::string::npos)
        << describe(r);

    const RunResult rj = diff({"a.png", "b.png", "--json"});
    EXPECT_EQ(rj.exit_code, 0) << describe(rj);
    const auto j = nlohmann::json::parse(rj.out);
    ASSERT_EQ(j["settings_differ"].size(), 1u) << rj.out;
    EXPECT_EQ(j["settings_differ"][0]["pointer"], "/material/shininess");
    EXPECT_EQ(j["settings_differ"][0]["a"], 32);
    EXPECT_EQ(j["settings_differ"][0]["b"], 64);
    EXPECT_EQ(j["settings_compared"], nlohmann::json::parse(R"(["phonglab.preset"])"));

    write("c.png", image, {{"phonglab.preset", preset_json(32)}});
    const RunResult same = diff({"a.png", "c.png"});
    EXPECT_NE(same.out.find("settings: identical (phonglab.preset)"), std::string::npos)
        << describe(same);
    write("d.png", image);
    const RunResult one = diff({"a.png", "d.png"});
    EXPECT_NE(one.out.find("settings: phonglab.preset recorded in a.png only"), std::string::npos)
        << describe(one);
}

}  // namespace

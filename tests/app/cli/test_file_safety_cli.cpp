// File safety end to end: no command may write over a file it reads, every flag that was not
// given leaves the file's value alone, and a property test over random command lines drawn
// from every command and flag, with inputs from a corpus of valid, damaged and special files.
#include "core/imaging/image.hpp"
#include "core/imaging/png_io.hpp"
#include "tests/support/images.hpp"
#include "tests/support/run_phonglab.hpp"
#include "tests/support/text_files.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <random>
#include <set>
#include <string>
#include <vector>

#include <sys/stat.h>

namespace fs = std::filesystem;
using phonglab::testing::default_preset;
using phonglab::testing::source_dir;
using phonglab::testing::write_text;
using phonglab::testing::one_line;
using phonglab::testing::must_read_png;
using phonglab::testing::must_write_png;
using phonglab::Image;
using phonglab::testing::describe;
using phonglab::testing::read_text;
using phonglab::testing::run_phonglab;
using phonglab::testing::RunResult;
using phonglab::testing::RunSettings;

namespace {

// Every channel of every pixel, alpha included, is v.
Image solid(int w, int h, std::uint8_t v) {
    return phonglab::testing::solid_image(w, h, v, v, v, v);
}

// One line on stderr.
class FileSafetyCli : public phonglab::testing::CliTest {
protected:
    FileSafetyCli() : CliTest("phonglab-file-safety-cli") {}
    RunResult run(const std::vector<std::string>& args, RunSettings settings = {}) {
        if (settings.timeout_s == 0) settings.timeout_s = 60;
        return run_phonglab(args, work_, capture_, settings);
    }
};

}  // namespace

TEST_F(FileSafetyCli, DiffNeverWritesItsHeatMapOverAnInput) {
    must_write_png(work_ / "a.png", solid(4, 4, 10));
    must_write_png(work_ / "b.png", solid(4, 4, 200));
    fs::create_symlink("a.png", work_ / "link.png");
    fs::create_hard_link(work_ / "b.png", work_ / "hard.png");
    const std::string a = read_text(work_ / "a.png"), b = read_text(work_ / "b.png");
    for (const char* output : {"b.png", "./b.png", "a.png", "link.png", "hard.png", "../work/a.png"}) {
        SCOPED_TRACE(output);
        const RunResult r = run({"diff", "a.png", "b.png", "-o", output});
        EXPECT_EQ(r.exit_code, 2) << describe(r);
        EXPECT_TRUE(one_line(r.err)) << r.err;
        EXPECT_NE(r.err.find("itself"), std::string::npos) << r.err;
        EXPECT_EQ(read_text(work_ / "a.png"), a);
        EXPECT_EQ(read_text(work_ / "b.png"), b);
    }
    const RunResult ok = run({"diff", "a.png", "b.png", "-o", "heat.png"});
    EXPECT_EQ(ok.exit_code, 1) << describe(ok);  // they differ; the heat map is written
    EXPECT_TRUE(fs::exists(work_ / "heat.png"));
}

TEST_F(FileSafetyCli, DiffRefusesAHeatMapTallerThanItsOwnReaderTakes) {
    // 1 x 16384: the map and its legend strip would be over 16384 rows, which read_png refuses.
    must_write_png(work_ / "a.png", solid(1, phonglab::kMaxPngSide, 10));
    must_write_png(work_ / "b.png", solid(1, phonglab::kMaxPngSide, 12));
    RunResult r = run({"diff", "a.png", "b.png", "-o", "heat.png"});
    EXPECT_EQ(r.exit_code, 2) << describe(r);
    EXPECT_TRUE(one_line(r.err)) << r.err;
    EXPECT_NE(r.err.find("over the 16384 pixels a side"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(work_ / "heat.png"));
    // Without -o the comparison runs.
    r = run({"diff", "a.png", "b.png", "--max-delta", "2"});
    EXPECT_EQ(r.exit_code, 0) << describe(r);
}

TEST_F(FileSafetyCli, BenchNeverWritesOverItsPreset) {
    fs::copy_file(default_preset(), work_ / "p.json");
    const std::string before = read_text(work_ / "p.json");
    for (const std::vector<std::string>& args :
         {std::vector<std::string>{"bench", "p.json", "--csv", "p.json"}, {"bench", "p.json", "--plot", "./p.json"},
          {"bench", "p.json", "--csv", "x.csv", "--plot", "x.csv"}}) {
        const RunResult r = run(args);
        EXPECT_EQ(r.exit_code, 2) << describe(r);
        EXPECT_TRUE(one_line(r.err)) << r.err;
        EXPECT_EQ(read_text(work_ / "p.json"), before);
        EXPECT_FALSE(fs::exists(work_ / "x.csv"));
    }
}

TEST_F(FileSafetyCli, RenderNeverWritesOverItsTextureOrItsObj) {
    must_write_png(work_ / "tex.png", solid(2, 2, 128));
    std::string preset = read_text(default_preset());
    const std::string material = "\"material\": {";
    ASSERT_NE(preset.find(material), std::string::npos);
    preset.insert(preset.find(material) + material.size(), "\n    \"diffuse_texture\": \"tex.png\",");
    write_text(work_ / "p.json", preset);
    fs::copy_file(source_dir() / "tests" / "core" / "geometry" / "fixtures" / "cube.obj", work_ / "cube.obj");
    const std::string texture = read_text(work_ / "tex.png"), obj = read_text(work_ / "cube.obj");

    RunResult r = run({"render", "p.json", "--size", "8x8", "-o", "tex.png"});
    EXPECT_EQ(r.exit_code, 2) << describe(r);
    EXPECT_NE(r.err.find("which this picture reads"), std::string::npos) << r.err;
    r = run({"render", "--texture", "tex.png", "--size", "8x8", "-o", "./tex.png"});
    EXPECT_EQ(r.exit_code, 2) << describe(r);
    r = run({"render", "--obj", "cube.obj", "--size", "8x8", "-o", "cube.obj"});
    EXPECT_EQ(r.exit_code, 2) << describe(r);
    EXPECT_EQ(read_text(work_ / "tex.png"), texture);
    EXPECT_EQ(read_text(work_ / "cube.obj"), obj);
}

TEST_F(FileSafetyCli, AFlagThatWasNotGivenNeverOverridesTheScreenshotsMsaa) {
    RunResult r = run({"render", "--size", "32x32", "--msaa", "4", "-o", "shot.png"});
    ASSERT_EQ(r.exit_code, 0) << describe(r);
    r = run({"render", "shot.png", "-o", "again.png"});
    ASSERT_EQ(r.exit_code, 0) << describe(r);
    EXPECT_TRUE(read_text(work_ / "shot.png") == read_text(work_ / "again.png"))
        << "re-rendering an anti-aliased screenshot gave other bytes";
    // A preset's own view.quality.msaa likewise.
    std::string preset = read_text(default_preset());
    const std::string lights = "\n  \"lights\": [";
    ASSERT_NE(preset.find(lights), std::string::npos);
    preset.insert(preset.find(lights), "\n  \"view\": {\"quality\": {\"msaa\": 4}},");
    write_text(work_ / "aa.json", preset);
    r = run({"render", "aa.json", "--size", "32x32", "-o", "from-preset.png"});
    ASSERT_EQ(r.exit_code, 0) << describe(r);
    r = run({"render", "--size", "32x32", "--msaa", "4", "-o", "from-flag.png"});
    ASSERT_EQ(r.exit_code, 0) << describe(r);
    const Image a = must_read_png(work_ / "from-preset.png");
    const Image b = must_read_png(work_ / "from-flag.png");
    EXPECT_TRUE(a.pixels == b.pixels) << "the preset's msaa 4 was not used";
    // And an explicit flag still wins.
    r = run({"render", "shot.png", "--msaa", "1", "-o", "aliased.png"});
    ASSERT_EQ(r.exit_code, 0) << describe(r);
    EXPECT_FALSE(must_read_png(work_ / "aliased.png").pixels == must_read_png(work_ / "shot.png").pixels);
}

TEST_F(FileSafetyCli, ABatchSkipsHiddenAndTemporaryFilesAndEscapesTheNamesItShows) {
    fs::create_directory(work_ / "in");
    fs::create_directory(work_ / "out");
    const fs::path lib = source_dir() / "presets" / "library";
    fs::copy_file(lib / "gold.json", work_ / "in" / "gold.json");
    fs::copy_file(lib / "ruby.json", work_ / "in" / ".hidden.json");
    fs::copy_file(lib / "jade.json", work_ / "in" / ".jade.json.tmp-4242-0");
    write_text(work_ / "in" / "bad\x1b]0;title\x07.json", "{ not json");
    const RunResult r = run({"render", "in", "-o", "out", "--size", "8x8"});
    EXPECT_EQ(r.exit_code, 2) << describe(r);
    EXPECT_NE(r.out.find("1 of 2 rendered"), std::string::npos) << describe(r);
    EXPECT_TRUE(fs::exists(work_ / "out" / "gold.png"));
    EXPECT_FALSE(fs::exists(work_ / "out" / ".hidden.png"));
    for (const char c : r.err) EXPECT_FALSE(c == '\x1b' || c == '\x07') << "a raw control byte reached stderr: " << r.err;
    EXPECT_NE(r.err.find("bad\\x1b]0;title\\x07.json"), std::string::npos) << r.err;
}

TEST_F(FileSafetyCli, BenchOfAScreenshotUsesItsSizeUnlessSizeIsGiven) {
    RunResult r = run({"render", "--size", "16x8", "-o", "shot.png"});
    ASSERT_EQ(r.exit_code, 0) << describe(r);
    r = run({"bench", "shot.png", "--frames", "1", "--modes", "fragment/phong/L1", "--json"});
    ASSERT_EQ(r.exit_code, 0) << describe(r);
    EXPECT_NE(r.out.find("\"width\": 16,\n  \"height\": 8,"), std::string::npos) << r.out.substr(0, 300);
    r = run({"bench", "shot.png", "--size", "8x4", "--frames", "1", "--modes", "fragment/phong/L1", "--json"});
    ASSERT_EQ(r.exit_code, 0) << describe(r);
    EXPECT_NE(r.out.find("\"width\": 8,\n  \"height\": 4,"), std::string::npos) << r.out.substr(0, 300);
}

TEST_F(FileSafetyCli, AScreenshotOfAnObjRendersAgainFromAnotherFolder) {
    fs::create_directory(work_ / "models");
    fs::create_directory(work_ / "elsewhere");
    fs::copy_file(source_dir() / "tests" / "core" / "geometry" / "fixtures" / "cube.obj", work_ / "models" / "cube.obj");
    RunResult r = run({"render", "--obj", "models/cube.obj", "--size", "16x16", "-o", "shot.png"});
    ASSERT_EQ(r.exit_code, 0) << describe(r);
    phonglab::PngText text;
    (void)must_read_png(work_ / "shot.png", &text);
    EXPECT_NE(text["phonglab.render"].find((work_ / "models" / "cube.obj").string()), std::string::npos)
        << "the OBJ is not recorded as an absolute path: " << text["phonglab.render"];
    RunSettings elsewhere;
    r = run_phonglab({"render", (work_ / "shot.png").string(), "-o", "again.png"}, work_ / "elsewhere", capture_,
                     elsewhere);
    ASSERT_EQ(r.exit_code, 0) << describe(r);
    EXPECT_TRUE(read_text(work_ / "shot.png") == read_text(work_ / "elsewhere" / "again.png"));
    // The OBJ gone: the message names the screenshot's record of it, not a flag never given.
    fs::remove(work_ / "models" / "cube.obj");
    r = run({"render", "shot.png", "-o", "third.png"});
    EXPECT_EQ(r.exit_code, 2) << describe(r);
    EXPECT_EQ(r.err.find("--obj"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("shot.png: phonglab.render: obj: "), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("cube.obj: no such file"), std::string::npos) << r.err;
}

TEST_F(FileSafetyCli, TheShaderFaultHookReachesTheDefaultScenesProgram) {
    // The default scene's program is built when the renderer starts, before the hook is set.
    RunSettings broken;
    broken.extra_env = {"PHONGLAB_BREAK_SHADER=#define LIGHT_COUNT"};
    const RunResult r = run({"render", "--size", "8x8", "-o", "x.png"}, broken);
    EXPECT_EQ(r.exit_code, 2) << describe(r);
    EXPECT_NE(r.err.find("not_declared_on_purpose"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(work_ / "x.png"));
}

// ---------------------------------------------------------------------------------------------
// The property test. Random command lines from every command and flag, with arguments drawn
// from a corpus of valid, damaged and special files and from values in and out of range. Each
// run must end within 10 s with exit 0, 1 or 2, with no sanitizer report and no temporary file
// left, and every file that was there before must be byte-identical unless it was the named
// output (or inside the named output folder) of a run that succeeded. PHONGLAB_CLI_CASES sets
// how many (default 120) and PHONGLAB_CLI_SEED the seed (default 14).
// ---------------------------------------------------------------------------------------------

namespace {

struct Corpus {
    std::vector<std::string> presets;   // things given where a preset or PNG is read
    std::vector<std::string> pngs;      // where a PNG is read (diff)
    std::vector<std::string> objs;      // --obj
    std::vector<std::string> mtls;      // import
    std::vector<std::string> textures;  // --texture
    std::vector<std::string> outputs;   // where a file is written: new names and existing files
    std::vector<std::string> folders;   // where a folder is written
};

// Every regular file under `dir` (not following links), with its bytes.
std::map<std::string, std::string> snapshot(const fs::path& dir) {
    std::map<std::string, std::string> files;
    for (auto it = fs::recursive_directory_iterator(dir); it != fs::recursive_directory_iterator(); ++it) {
        if (it->is_symlink()) continue;
        if (it->is_regular_file()) files[fs::relative(it->path(), dir).string()] = read_text(it->path());
    }
    return files;
}

Corpus make_corpus(const fs::path& work) {
    Corpus c;
    const fs::path lib = source_dir() / "presets" / "library";
    fs::copy_file(lib / "default.json", work / "default.json");
    fs::copy_file(lib / "gold.json", work / "gold.json");
    std::string text = read_text(lib / "gold.json");
    write_text(work / "truncated.json", text.substr(0, text.size() / 2));
    write_text(work / "nul.json", text + std::string("\0garbage", 8));
    write_text(work / "empty.json", "");
    write_text(work / "range.json", R"({"format": "phonglab.preset", "version": 1, "material": {"ambient": [0,0,0],
        "diffuse": [1e39, 0, 0], "specular": [0,0,0], "emissive": [0,0,0], "shininess": -1}})");
    std::string textured = text;
    textured.insert(textured.find("\"material\": {") + 13, "\n \"diffuse_texture\": \"fifo\",");
    write_text(work / "fifo-texture.json", textured);
    textured = text;
    textured.insert(textured.find("\"material\": {") + 13, "\n \"diffuse_texture\": \"/dev/zero\",");
    write_text(work / "zero-texture.json", textured);
    ::mkfifo((work / "fifo").c_str(), 0600);
    fs::create_directory(work / "folder");
    fs::create_directory(work / "out");
    fs::create_symlink("gold.json", work / "link.json");
    fs::create_symlink("missing.json", work / "dangling.json");
    must_write_png(work / "plain.png", solid(8, 8, 90));
    must_write_png(work / "other.png", solid(8, 8, 99));
    must_write_png(work / "wide.png", solid(16, 8, 90));
    const std::string png = read_text(work / "plain.png");
    write_text(work / "cut.png", png.substr(0, png.size() / 2));
    // A 16384 x 16384 IHDR in a file of a few bytes (its CRC is wrong too).
    std::string forged = png;
    for (const int at : {16, 20}) {
        forged[std::size_t(at)] = 0;
        forged[std::size_t(at) + 1] = 0;
        forged[std::size_t(at) + 2] = 0x40;
        forged[std::size_t(at) + 3] = 0;
    }
    write_text(work / "forged.png", forged);
    fs::copy_file(source_dir() / "tests" / "core" / "geometry" / "fixtures" / "cube.obj", work / "cube.obj");
    write_text(work / "nan.obj", "v nan 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    write_text(work / "zero-mtl.obj", "mtllib /dev/zero\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    write_text(work / "lib.mtl", "newmtl gold\nKa 0.2 0.1 0\nKd 0.8 0.6 0.2\nKs 1 1 1\nNs 50\n");
    write_text(work / "bad.mtl", "newmtl \x1b]0;title\x07\nKd abc\n");

    c.presets = {"default.json", "gold.json", "truncated.json", "nul.json", "empty.json", "range.json",
                 "fifo-texture.json", "zero-texture.json", "fifo", "folder", "link.json", "dangling.json",
                 "plain.png", "cut.png", "forged.png", "/dev/zero", "missing.json", "shot.png"};
    c.pngs = {"plain.png", "other.png", "wide.png", "cut.png", "forged.png", "fifo", "folder", "/dev/zero",
              "gold.json", "missing.png", "shot.png"};
    c.objs = {"cube.obj", "nan.obj", "zero-mtl.obj", "fifo", "folder", "/dev/zero", "missing.obj", "gold.json"};
    c.mtls = {"lib.mtl", "bad.mtl", "fifo", "folder", "/dev/zero", "empty.json", "missing.mtl"};
    c.textures = {"plain.png", "cut.png", "forged.png", "fifo", "folder", "/dev/zero", "missing.png"};
    c.outputs = {"new.png", "new.json", "new.csv", "out/new.png", "gold.json", "plain.png", "cube.obj", "fifo",
                 "folder", "link.json", "dangling.json", "missing/x.png", "/dev/null", ".hidden.png", ""};
    c.folders = {"out", "folder", "new-folder", "gold.json", "fifo"};
    return c;
}

struct CommandLine {
    std::vector<std::string> args;
    std::set<std::string> outputs;  // files a successful run may write (relative to work)
    bool one_is_success = false;    // diff: exit 1 is a comparison that found differences
};

CommandLine random_command(std::mt19937& rng, const Corpus& c) {
    const auto pick = [&](const std::vector<std::string>& from) {
        return from[std::uniform_int_distribution<std::size_t>(0, from.size() - 1)(rng)];
    };
    const auto chance = [&](double p) { return std::uniform_real_distribution<double>(0, 1)(rng) < p; };
    const std::vector<std::string> sizes = {"8x8", "8x8", "16x8", "1x1", "0x0", "9000x1", "abc", "8x", "-8x8"};
    CommandLine line;
    auto& a = line.args;
    const auto output = [&](const char* flag, const std::vector<std::string>& from) {
        const std::string path = pick(from);
        a.insert(a.end(), {flag, path});
        line.outputs.insert(path);
    };
    switch (std::uniform_int_distribution<int>(0, 6)(rng)) {
        case 0:
        case 1: {  // render: one input or a batch
            a.push_back("render");
            const int inputs = chance(0.2) ? 2 : (chance(0.1) ? 0 : 1);
            for (int i = 0; i < inputs; ++i) a.push_back(pick(c.presets));
            if (inputs > 1 || chance(0.1)) {
                output("-o", c.folders);
            } else {
                output("-o", c.outputs);
            }
            a.insert(a.end(), {"--size", chance(0.9) ? pick(sizes) : "512x512"});
            if (chance(0.3)) a.insert(a.end(), {"--shape", pick({"sphere", "cube", "plane", "torus", "teapot", "cone"})});
            if (chance(0.2)) a.insert(a.end(), {"--tessellation", pick({"0", "3", "7", "8", "-1", "x"})});
            if (chance(0.2)) a.insert(a.end(), {"--tone-map", pick({"clamp", "reinhard", "aces"})});
            if (chance(0.2)) a.insert(a.end(), {"--encoding", pick({"linear", "srgb", "gamma"})});
            if (chance(0.2)) a.insert(a.end(), {"--shading", pick({"flat", "vertex", "fragment", "pixel"})});
            if (chance(0.2)) a.insert(a.end(), {"--specular", pick({"phong", "blinn", "ggx"})});
            if (chance(0.2)) a.insert(a.end(), {"--msaa", pick({"1", "4", "8", "2", "x"})});
            if (chance(0.3)) a.insert(a.end(), {"--obj", pick(c.objs)});
            if (chance(0.3)) a.insert(a.end(), {"--texture", pick(c.textures)});
            for (const char* flag : {"--auto-tessellation", "--exact-sphere", "--float-target", "--texture-ambient",
                                     "--generic-shader"}) {
                if (chance(0.1)) a.push_back(flag);
            }
            break;
        }
        case 2:  // diff
            a = {"diff", pick(c.pngs), pick(c.pngs)};
            line.one_is_success = true;
            if (chance(0.5)) output("-o", c.outputs);
            if (chance(0.3)) a.insert(a.end(), {"--max-delta", pick({"0", "5", "255", "256", "-1", "x"})});
            if (chance(0.2)) a.insert(a.end(), {"--mean-delta", pick({"0", "0.5", "nan", "-1", "1e400"})});
            if (chance(0.2)) a.insert(a.end(), {"--max-fail-fraction", pick({"0", "0.5", "1", "2", "inf"})});
            if (chance(0.3)) a.push_back("--json");
            if (chance(0.3)) a.push_back("--aa-tolerant");
            break;
        case 3:  // export
            a = {"export", pick(c.presets), "--format", pick({"mtl", "glsl", "threejs", "obj"})};
            if (chance(0.6)) output("-o", c.outputs);
            break;
        case 4:  // import
            a = {"import", pick(c.mtls)};
            output("-o", c.folders);
            if (chance(0.3)) a.push_back("--force");
            break;
        case 5:  // bench, kept small
            a = {"bench"};
            if (chance(0.6)) a.push_back(pick(c.presets));
            a.insert(a.end(), {"--size", pick({"8x8", "16x16", "0x0", "x"}), "--frames", pick({"1", "2", "0", "-1"}),
                               "--modes", pick({"fragment/phong/L1", "vertex/blinn/L2,flat/phong/L1", "nonsense", "fragment/phong/L0"})});
            if (chance(0.3)) output("--csv", c.outputs);
            if (chance(0.3)) output("--plot", c.outputs);
            if (chance(0.2)) a.push_back("--json");
            break;
        default: {  // presets, edit without a display, unknown commands and flags
            const std::vector<std::vector<std::string>> others = {
                {"presets"}, {"edit", pick(c.presets)}, {"frobnicate"}, {"render", "--no-such-flag"}, {"--help"}, {}};
            a = others[std::uniform_int_distribution<std::size_t>(0, others.size() - 1)(rng)];
            break;
        }
    }
    return line;
}

bool has_temp_file(const fs::path& dir) {
    for (auto it = fs::recursive_directory_iterator(dir); it != fs::recursive_directory_iterator(); ++it) {
        if (it->path().filename().string().find(".tmp-") != std::string::npos) return true;
    }
    return false;
}

int env_int(const char* name, int fallback) {
    const char* text = std::getenv(name);
    return text != nullptr && *text != '\0' ? std::atoi(text) : fallback;
}

}  // namespace

TEST_F(FileSafetyCli, RandomCommandLinesOverHostileFilesNeverHangLoseDataOrCrash) {
    const Corpus corpus = make_corpus(work_);
    // One real screenshot in the corpus, so re-rendering and diffing one is among the cases.
    ASSERT_EQ(run({"render", "gold.json", "--size", "8x8", "-o", "shot.png"}).exit_code, 0);

    const int cases = env_int("PHONGLAB_CLI_CASES", 120);
    const int seed = env_int("PHONGLAB_CLI_SEED", 14);
    std::mt19937 rng(static_cast<std::mt19937::result_type>(seed));
    RunSettings settings;
    settings.timeout_s = 10;
    settings.extra_env = {"DISPLAY=", "WAYLAND_DISPLAY="};  // edit: no display, so it exits at once
    for (int i = 0; i < cases; ++i) {
        const CommandLine line = random_command(rng, corpus);
        std::string shown = "phonglab";
        for (const std::string& arg : line.args) shown += " '" + arg + "'";
        SCOPED_TRACE("case " + std::to_string(i) + " (seed " + std::to_string(seed) + "): " + shown);

        const std::map<std::string, std::string> before = snapshot(work_);
        const RunResult r = run_phonglab(line.args, work_, capture_, settings);
        EXPECT_FALSE(r.timed_out) << describe(r);
        EXPECT_FALSE(r.signalled) << describe(r);
        EXPECT_TRUE(r.exit_code == 0 || r.exit_code == 1 || r.exit_code == 2) << describe(r);
        for (const char* report : {"AddressSanitizer", "LeakSanitizer", "runtime error:", "terminate called"}) {
            EXPECT_EQ(r.err.find(report), std::string::npos) << describe(r);
        }
        EXPECT_FALSE(has_temp_file(work_)) << describe(r);

        const std::map<std::string, std::string> after = snapshot(work_);
        for (const auto& entry : before) {
            const std::string& name = entry.first;  // named: the lambda captures it
            const std::string& bytes = entry.second;
            const bool named_output = std::any_of(line.outputs.begin(), line.outputs.end(), [&](const std::string& o) {
                return !o.empty() && (name == o || name.rfind(o + "/", 0) == 0 ||
                                      (fs::exists(work_ / o) && fs::exists(work_ / name) &&
                                       fs::equivalent(work_ / o, work_ / name)));
            });
            const bool succeeded = r.exit_code == 0 || (line.one_is_success && r.exit_code == 1);
            if (named_output && succeeded) continue;
            const auto it = after.find(name);
            EXPECT_TRUE(it != after.end() && it->second == bytes)
                << name << " was " << (it == after.end() ? "removed" : "changed") << "\n" << describe(r);
        }
        // The corpus stays the corpus: what a successful run replaced is put back.
        for (const auto& [name, bytes] : before) {
            const auto it = after.find(name);
            if (it == after.end() || it->second != bytes) write_text(work_ / name, bytes);
        }
        if (::testing::Test::HasFailure()) break;  // one failing case is enough to read
    }
}

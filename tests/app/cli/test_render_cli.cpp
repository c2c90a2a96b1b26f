// End-to-end tests of `phonglab render`: the real binary, run as a child process (fork/exec, no
// shell), with its stdout, stderr and exit code captured. Every test works in a fresh temporary
// directory that is also the child's working directory.
#include "core/imaging/image.hpp"
#include "core/imaging/png_io.hpp"
#include "tests/support/images.hpp"
#include "tests/support/run_phonglab.hpp"
#include "tests/support/grid_obj.hpp"
#include "tests/support/text_files.hpp"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <ostream>
#include <string>
#include <utility>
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
using phonglab::testing::write_text;
using phonglab::testing::default_preset;
using phonglab::testing::source_dir;
using phonglab::testing::must_read_png;
using phonglab::testing::must_write_png;
using phonglab::Image;

using phonglab::testing::describe;
using phonglab::testing::read_text;
using phonglab::testing::run_phonglab;
using phonglab::testing::RunResult;

namespace {

// ---------------------------------------------------------------------------------------------
// Helpers
// ---------------------------------------------------------------------------------------------

std::vector<std::string> dir_entries(const fs::path& dir) {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}


// Brightness (R + G + B) of every pixel, and helpers over quadrants.
int brightness(const Image& img, int x, int y) {
    const std::uint8_t* p = img.at(x, y);
    return p[0] + p[1] + p[2];
}

double mean_brightness(const Image& img, int x0, int y0, int x1, int y1) {
    double sum = 0.0;
    for (int y = y0; y < y1; ++y) {
        for (int x = x0; x < x1; ++x) sum += brightness(img, x, y);
    }
    return sum / (static_cast<double>(x1 - x0) * static_cast<double>(y1 - y0));
}

struct Pixel {
    int x = 0;
    int y = 0;
};

Pixel brightest(const Image& img) {
    Pixel best;
    int best_value = -1;
    for (int y = 0; y < img.height; ++y) {
        for (int x = 0; x < img.width; ++x) {
            if (const int b = brightness(img, x, y); b > best_value) {
                best_value = b;
                best = {x, y};
            }
        }
    }
    return best;
}

// A small texture: a 2-colour checkerboard of 8-pixel squares, opaque.
Image checker_texture(int width, int height) {
    Image image(width, height);
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            std::uint8_t* p = image.at(x, y);
            const bool light = ((x / 8) + (y / 8)) % 2 == 0;
            p[0] = light ? 230 : 40;
            p[1] = light ? 200 : 60;
            p[2] = light ? 120 : 30;
            p[3] = 255;
        }
    }
    return image;
}

// default.json with `members` ("\"diffuse_texture\": \"wood.png\"") added to its material.
std::string preset_text_with_texture(const std::string& members) {
    std::string text = read_text(default_preset());
    const std::string from = "\"shininess\": 32";
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << "default.json no longer has " << from;
    if (at != std::string::npos) text.replace(at, from.size(), from + ",\n    " + members);
    return text;
}

// The "phonglab.preset" chunk of a PNG, parsed ({} and a failure when there is none).
nlohmann::json embedded_preset(const fs::path& png) {
    phonglab::PngText text;
    try {
        (void)must_read_png(png, &text);
    } catch (const std::exception& e) {
        ADD_FAILURE() << png << ": " << e.what();
        return {};
    }
    const auto it = text.find("phonglab.preset");
    if (it == text.end()) {
        ADD_FAILURE() << png << ": no phonglab.preset chunk";
        return {};
    }
    return nlohmann::json::parse(it->second);
}

// ---------------------------------------------------------------------------------------------
// Fixture: a fresh working directory per test (plus a separate one for the captured output).
// ---------------------------------------------------------------------------------------------

class RenderCli : public phonglab::testing::CliTest {
protected:
    RenderCli() : CliTest("render-cli") {}

    RunResult run(const std::vector<std::string>& args) { return run_phonglab(args, work_, capture_); }

    // Renders and reads back the picture; fails the test if the command did not succeed.
    Image render_ok(std::vector<std::string> args, const std::string& output) {
        args.insert(args.begin(), "render");
        args.push_back("-o");
        args.push_back(output);
        const RunResult r = run(args);
        EXPECT_EQ(r.exit_code, 0) << describe(r);
        EXPECT_EQ(r.out, output + "\n") << describe(r);
        if (r.exit_code != 0) return {};
        const fs::path path = fs::path(output).is_absolute() ? fs::path(output) : work_ / output;
        EXPECT_TRUE(fs::is_regular_file(path)) << path;
        try {
            return must_read_png(path);
        } catch (const std::exception& e) {
            ADD_FAILURE() << e.what();
            return {};
        }
    }

    // A copy of default.json with the light direction replaced.
    fs::path preset_with_light(const std::string& name, const std::string& direction) {
        std::string text = read_text(default_preset());
        const std::string from = "\"direction\": [-1, 1, 1]";
        const auto at = text.find(from);
        EXPECT_NE(at, std::string::npos) << "default.json no longer has " << from;
        if (at != std::string::npos) text.replace(at, from.size(), "\"direction\": " + direction);
        const fs::path path = work_ / name;
        write_text(path, text);
        return path;
    }

};

// A command that must fail with exit code 2, one non-empty line on stderr containing every
// `keywords` entry, nothing on stdout, and no change at all to the working directory (no
// output file, no leftover temporary file).
void expect_usage_error(const RunResult& r, const std::vector<std::string>& before,
                        const fs::path& work, const std::vector<std::string>& keywords) {
    EXPECT_EQ(r.exit_code, 2) << describe(r);
    EXPECT_FALSE(r.signalled) << describe(r);
    EXPECT_TRUE(r.out.empty()) << describe(r);
    ASSERT_FALSE(r.err.empty()) << describe(r);
    EXPECT_EQ(r.err.back(), '\n') << describe(r);
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "expected a single line\n" << describe(r);
    EXPECT_NE(r.err.find_first_not_of(" \t\n"), std::string::npos) << describe(r);
    for (const std::string& k : keywords) {
        EXPECT_NE(r.err.find(k), std::string::npos) << "stderr does not mention \"" << k << "\"\n" << describe(r);
    }
    EXPECT_EQ(dir_entries(work), before) << "the working directory changed\n" << describe(r);
}

// ---------------------------------------------------------------------------------------------
// Success
// ---------------------------------------------------------------------------------------------

TEST_F(RenderCli, DefaultsRenderAt512x512AndPrintThePath) {
    const Image img = render_ok({}, "x.png");
    EXPECT_EQ(img.width, 512);
    EXPECT_EQ(img.height, 512);
    ASSERT_EQ(img.pixels.size(), 512u * 512u * 4u);
    // Something was drawn: the centre (on the sphere) differs from the corner (background).
    EXPECT_NE(brightness(img, 256, 256), brightness(img, 0, 0));
    EXPECT_EQ(dir_entries(work_), (std::vector<std::string>{"x.png"}));  // no temporary left
}

TEST_F(RenderCli, SizeOptionSetsWidthAndHeight) {
    const Image img = render_ok({"--size", "64x32"}, "small.png");
    EXPECT_EQ(img.width, 64);
    EXPECT_EQ(img.height, 32);
}

TEST_F(RenderCli, AbsoluteOutputPathIsPrintedAsGiven) {
    const std::string out = (work_ / "abs.png").string();
    const Image img = render_ok({"--size", "16x16"}, out);
    EXPECT_EQ(img.width, 16);
}

TEST_F(RenderCli, ReplacesAnExistingOutputFile) {
    write_text(work_ / "old.png", "not a png");
    const Image img = render_ok({"--size", "8x8"}, "old.png");
    EXPECT_EQ(img.width, 8);
    EXPECT_EQ(dir_entries(work_), (std::vector<std::string>{"old.png"}));
}

TEST_F(RenderCli, EveryShapeToneMapAndEncodingRenders) {
    for (const char* shape : {"sphere", "cube", "plane", "torus", "teapot"}) {
        const Image img = render_ok({"--size", "32x32", "--shape", shape, "--tessellation", "2"},
                                    std::string(shape) + ".png");
        EXPECT_EQ(img.width, 32) << shape;
    }
    const Image a = render_ok({"--size", "32x32", "--tone-map", "reinhard", "--encoding", "srgb"}, "a.png");
    const Image b = render_ok({"--size", "32x32", "--tone-map", "clamp", "--encoding", "linear"}, "b.png");
    EXPECT_EQ(a.width, 32);
    EXPECT_NE(a, b) << "reinhard/srgb should change the pixels";
}

// A silhouette budget chooses MSAA: the outline softens (pixels between the sphere's and the
// background's colours appear), the interior stays as it is.
TEST_F(RenderCli, AnEdgeBudgetAntialiasesTheOutline) {
    const Image hard = render_ok({"--size", "64x64"}, "hard.png");
    const Image soft = render_ok({"--size", "64x64", "--max-edge-error", "4"}, "soft.png");
    ASSERT_EQ(soft.width, 64);
    EXPECT_EQ(brightness(hard, 32, 32), brightness(soft, 32, 32));
    int changed = 0;
    for (int y = 0; y < 64; ++y) {
        for (int x = 0; x < 64; ++x) changed += brightness(hard, x, y) != brightness(soft, x, y);
    }
    EXPECT_GT(changed, 40) << "the outline is as hard as without the budget";
    EXPECT_LT(changed, 64 * 64 / 4) << "more than the outline changed";
}

TEST_F(RenderCli, TessellationLimitsAreAccepted) {
    render_ok({"--size", "16x16", "--tessellation", "0"}, "t0.png");
    render_ok({"--size", "16x16", "--tessellation", "7"}, "t7.png");
}

// ---------------------------------------------------------------------------------------------
// Orientation: light from the upper left front lights the upper left of the sphere.
// ---------------------------------------------------------------------------------------------

TEST_F(RenderCli, DefaultPresetIsLitFromTheUpperLeft) {
    const Image img = render_ok({default_preset().string(), "--size", "96x96"}, "default.png");
    ASSERT_EQ(img.width, 96);
    ASSERT_EQ(img.height, 96);
    const Pixel p = brightest(img);
    EXPECT_LT(p.x, 48) << "brightest pixel at (" << p.x << ", " << p.y << ")";
    EXPECT_LT(p.y, 48) << "brightest pixel at (" << p.x << ", " << p.y << ")";
    const double top_left = mean_brightness(img, 0, 0, 48, 48);
    const double top_right = mean_brightness(img, 48, 0, 96, 48);
    const double bottom_right = mean_brightness(img, 48, 48, 96, 96);
    const double bottom_left = mean_brightness(img, 0, 48, 48, 96);
    EXPECT_GT(top_left, bottom_right) << "up-down or diagonal flip";
    EXPECT_GT(top_left, top_right) << "left-right mirror";
    EXPECT_GT(top_left, bottom_left) << "up-down flip";
}

TEST_F(RenderCli, LightFromLowerRightLightsTheLowerRight) {
    const fs::path preset = preset_with_light("lower-right.json", "[1, -1, 1]");
    const Image img = render_ok({preset.filename().string(), "--size", "96x96"}, "lower-right.png");
    ASSERT_EQ(img.width, 96);
    const Pixel p = brightest(img);
    EXPECT_GE(p.x, 48) << "brightest pixel at (" << p.x << ", " << p.y << ")";
    EXPECT_GE(p.y, 48) << "brightest pixel at (" << p.x << ", " << p.y << ")";
    EXPECT_GT(mean_brightness(img, 48, 48, 96, 96), mean_brightness(img, 0, 0, 48, 48));
}

// ---------------------------------------------------------------------------------------------
// Determinism
// ---------------------------------------------------------------------------------------------

TEST_F(RenderCli, SameInputGivesByteIdenticalFiles) {
    const std::vector<std::string> args{default_preset().string(), "--size", "80x60", "--shape", "torus"};
    render_ok(args, "one.png");
    render_ok(args, "two.png");
    const std::string one = read_text(work_ / "one.png");
    const std::string two = read_text(work_ / "two.png");
    ASSERT_FALSE(one.empty());
    EXPECT_TRUE(one == two) << "two renders of the same scene differ";
}

// --timings: one line per picture naming every step with its milliseconds, the same bytes as
// without it, and a float target (the tone-mapping program, built only when wanted) too.
TEST_F(RenderCli, TimingsNameEveryStepAndChangeNothing) {
    for (const std::vector<std::string>& extra : {std::vector<std::string>{}, std::vector<std::string>{"--float-target"}}) {
        std::vector<std::string> args{"render", default_preset().string(), "--size", "64x48"};
        args.insert(args.end(), extra.begin(), extra.end());
        std::vector<std::string> timed = args;
        timed.insert(timed.end(), {"--timings", "-o", "timed.png"});
        args.insert(args.end(), {"-o", "plain.png"});
        const RunResult plain = run(args);
        ASSERT_EQ(plain.exit_code, 0) << describe(plain);
        EXPECT_TRUE(plain.err.empty()) << describe(plain);
        const RunResult r = run(timed);
        ASSERT_EQ(r.exit_code, 0) << describe(r);
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << describe(r);
        EXPECT_EQ(r.err.rfind("phonglab render: timings (ms) of timed.png: ", 0), 0u) << describe(r);
        for (const char* step : {"scene ", "context ", "renderer ", "select ", "program ", "first draw ", "draw ",
                                 "read-back ", "png ", "in process since the command began "}) {
            const std::size_t at = r.err.find(step);
            ASSERT_NE(at, std::string::npos) << step << '\n' << describe(r);
            const std::string number = r.err.substr(at + std::strlen(step), r.err.find_first_of(",;\n", at) - at - std::strlen(step));
            EXPECT_GE(std::stod(number), 0.0) << step;
        }
        EXPECT_EQ(must_read_png(work_ / "timed.png").pixels, must_read_png(work_ / "plain.png").pixels);
    }
}

// ---------------------------------------------------------------------------------------------
// Bad usage and bad input: exit 2, one line on stderr, nothing written.
// ---------------------------------------------------------------------------------------------

struct BadCase {
    const char* name;
    std::vector<std::string> args;      // after "render"; "OUT" is replaced by the output path
    std::vector<std::string> keywords;  // each must appear in the message
};

// Names the case in test listings instead of dumping its bytes.
void PrintTo(const BadCase& c, std::ostream* os) { *os << c.name; }

// Files the bad cases refer to, created in the working directory before each run.
void make_inputs(const fs::path& work) {
    fs::create_directory(work / "a-directory.json");
    write_text(work / "broken.json", "{\n  \"format\": \"phonglab.preset\",\n  oops\n}\n");
    std::string text = read_text(default_preset());
    const std::string from = "\"shininess\": 32";
    const auto at = text.find(from);
    ASSERT_NE(at, std::string::npos);
    text.replace(at, from.size(), "\"shininess\": -1");
    write_text(work / "negative-shininess.json", text);
    fs::create_directory(work / "existing-dir");
    // Textures: a file that is no image, a PNG cut short, presets naming a missing texture and
    // one of the wrong type.
    write_text(work / "corrupt.png", "not an image at all\n");
    must_write_png(work / "truncated.png", checker_texture(64, 64));
    fs::resize_file(work / "truncated.png", 60);
    write_text(work / "texture-missing.json", preset_text_with_texture("\"diffuse_texture\": \"maps/missing.png\""));
    write_text(work / "texture-number.json", preset_text_with_texture("\"diffuse_texture\": 5"));
    write_text(work / "texture-empty.json", preset_text_with_texture("\"diffuse_texture\": \"\""));
}

class RenderCliBad : public RenderCli, public ::testing::WithParamInterface<BadCase> {};

TEST_P(RenderCliBad, ExitsWithTwoAndWritesNothing) {
    make_inputs(work_);
    std::vector<std::string> args{"render"};
    for (const std::string& a : GetParam().args) args.push_back(a == "OUT" ? "out.png" : a);
    const std::vector<std::string> before = dir_entries(work_);
    const RunResult r = run(args);
    expect_usage_error(r, before, work_, GetParam().keywords);
    EXPECT_FALSE(fs::exists(work_ / "out.png"));
}

const BadCase kBadCases[] = {
    {"UnknownOption", {"-o", "OUT", "--bogus"}, {"--bogus"}},
    {"MissingOutput", {}, {"output"}},
    {"MissingOutputWithPreset", {"a.json"}, {"output"}},
    {"OutputWithoutValue", {"-o"}, {"output"}},
    {"SizeZero", {"-o", "OUT", "--size", "0x10"}, {"--size", "0x10"}},
    {"SizeNotANumber", {"-o", "OUT", "--size", "abc"}, {"--size", "abc"}},
    {"SizeTooLarge", {"-o", "OUT", "--size", "10x99999"}, {"--size", "10x99999"}},
    {"SizeNegative", {"-o", "OUT", "--size", "-4x4"}, {"--size"}},
    {"SizeTrailingJunk", {"-o", "OUT", "--size", "4x4x4"}, {"--size"}},
    {"SizeHuge", {"-o", "OUT", "--size", "99999999999999999999x4"}, {"--size"}},
    {"ShapeUnknown", {"-o", "OUT", "--shape", "cone"}, {"--shape", "cone"}},
    {"TessellationTooHigh", {"-o", "OUT", "--tessellation", "99"}, {"--tessellation", "99"}},
    {"TessellationNegative", {"-o", "OUT", "--tessellation", "-1"}, {"--tessellation"}},
    {"TessellationNotANumber", {"-o", "OUT", "--tessellation", "many"}, {"--tessellation"}},
    {"ToneMapUnknown", {"-o", "OUT", "--tone-map", "foo"}, {"--tone-map", "foo"}},
    {"EncodingUnknown", {"-o", "OUT", "--encoding", "foo"}, {"--encoding", "foo"}},
    {"PresetMissing", {"no-such-preset.json", "-o", "OUT"}, {"no-such-preset.json"}},
    {"PresetIsADirectory", {"a-directory.json", "-o", "OUT"}, {"a-directory.json"}},
    {"PresetInvalidJson", {"broken.json", "-o", "OUT"}, {"broken.json:3:3", "JSON"}},
    {"PresetNegativeShininess", {"negative-shininess.json", "-o", "OUT"},
     {"negative-shininess.json", "/material/shininess"}},
    {"OutputFolderMissing", {"-o", "no-such-folder/out.png"}, {"-o", "no-such-folder"}},
    {"OutputIsADirectory", {"-o", "existing-dir"}, {"-o", "existing-dir", "directory"}},
    {"OutputIsADirectoryWithSlash", {"-o", "existing-dir/"}, {"-o", "existing-dir"}},
    {"OutputEmpty", {"-o", ""}, {}},
    {"TextureMissing", {"-o", "OUT", "--texture", "no-such.png"},
     {"--texture: no-such.png: cannot open: No such file or directory"}},
    {"TextureNotAnImage", {"-o", "OUT", "--texture", "corrupt.png"},
     {"--texture: corrupt.png: not an image stb_image can read"}},
    {"TextureTruncated", {"-o", "OUT", "--texture", "truncated.png"}, {"--texture: truncated.png: "}},
    {"TextureIsADirectory", {"-o", "OUT", "--texture", "existing-dir"}, {"--texture: existing-dir: is a directory"}},
    {"TextureEmptyName", {"-o", "OUT", "--texture", ""}, {"--texture: the file name is empty"}},
    {"TextureWithoutValue", {"-o", "OUT", "--texture"}, {"--texture"}},
    {"PresetTextureMissing", {"texture-missing.json", "-o", "OUT"},
     {"texture-missing.json: /material/diffuse_texture: maps/missing.png: cannot open: No such file or directory"}},
    {"PresetTextureNotAString", {"texture-number.json", "-o", "OUT"},
     {"texture-number.json:", "/material/diffuse_texture: must be a non-empty string (an image file path), got 5"}},
    {"PresetTextureEmpty", {"texture-empty.json", "-o", "OUT"},
     {"texture-empty.json:", "/material/diffuse_texture: must be a non-empty string (an image file path), got \"\""}},
};

INSTANTIATE_TEST_SUITE_P(Cases, RenderCliBad, ::testing::ValuesIn(kBadCases),
                         [](const ::testing::TestParamInfo<BadCase>& param_info) { return std::string(param_info.param.name); });

TEST_F(RenderCli, OutputIntoMissingFolderCreatesNoFolder) {
    const RunResult r = run({"render", "-o", "missing/deeper/out.png", "--size", "8x8"});
    EXPECT_EQ(r.exit_code, 2) << describe(r);
    EXPECT_FALSE(fs::exists(work_ / "missing"));
}

// A preset whose number overflows a double is bad input, not a crash.
TEST_F(RenderCli, PresetWithOverflowingNumberIsAUsageError) {
    std::string text = read_text(default_preset());
    const std::string from = "\"shininess\": 32";
    const auto at = text.find(from);
    ASSERT_NE(at, std::string::npos);
    text.replace(at, from.size(), "\"shininess\": 1e400");
    write_text(work_ / "overflow.json", text);
    const std::vector<std::string> before = dir_entries(work_);
    const RunResult r = run({"render", "overflow.json", "-o", "out.png"});
    expect_usage_error(r, before, work_, {"overflow.json"});
}

// A preset with an unknown key still renders; the warning goes to stderr.
TEST_F(RenderCli, PresetWithUnknownKeyWarnsAndRenders) {
    std::string text = read_text(default_preset());
    const auto at = text.find("\"name\"");
    ASSERT_NE(at, std::string::npos);
    text.insert(at, "\"colour_scheme\": 1,\n  ");
    write_text(work_ / "extra.json", text);
    const RunResult r = run({"render", "extra.json", "-o", "out.png", "--size", "8x8"});
    EXPECT_EQ(r.exit_code, 0) << describe(r);
    EXPECT_EQ(r.out, "out.png\n");
    EXPECT_NE(r.err.find("colour_scheme"), std::string::npos) << describe(r);
    EXPECT_NE(r.err.find("warning"), std::string::npos) << describe(r);
    EXPECT_TRUE(fs::is_regular_file(work_ / "out.png"));
}

// ---------------------------------------------------------------------------------------------
// An existing output file survives a failed command byte for byte.
// ---------------------------------------------------------------------------------------------

TEST_F(RenderCli, FailedCommandLeavesExistingOutputUntouched) {
    render_ok({"--size", "16x16"}, "keep.png");
    const std::string original = read_text(work_ / "keep.png");
    ASSERT_FALSE(original.empty());
    make_inputs(work_);
    const std::vector<std::string> before = dir_entries(work_);

    const std::vector<std::vector<std::string>> failing{
        {"render", "-o", "keep.png", "--shape", "cone"},
        {"render", "-o", "keep.png", "--size", "0x0"},
        {"render", "-o", "keep.png", "--tessellation", "8"},
        {"render", "-o", "keep.png", "--tone-map", "foo"},
        {"render", "-o", "keep.png", "--encoding", "foo"},
        {"render", "-o", "keep.png", "--bogus"},
        {"render", "-o", "keep.png", "--max-edge-error", "33"},
        {"render", "-o", "keep.png", "--max-edge-error", "-1"},
        {"render", "broken.json", "-o", "keep.png"},
        {"render", "negative-shininess.json", "-o", "keep.png"},
        {"render", "no-such-preset.json", "-o", "keep.png"},
    };
    for (const auto& args : failing) {
        const RunResult r = run(args);
        EXPECT_EQ(r.exit_code, 2) << args[args.size() - 1] << "\n" << describe(r);
        EXPECT_TRUE(read_text(work_ / "keep.png") == original) << "keep.png changed: " << describe(r);
        EXPECT_EQ(dir_entries(work_), before) << describe(r);
    }
}

// ---------------------------------------------------------------------------------------------
// Diffuse textures: the preset's (relative to the preset's folder) or --texture's (relative to
// the working folder), loaded before anything is drawn, recorded in the picture's metadata.
// ---------------------------------------------------------------------------------------------

TEST_F(RenderCli, TextureErrorsAreOneExactLineAndWriteNothing) {
    fs::create_directory(work_ / "presets");
    write_text(work_ / "presets" / "wood.json", preset_text_with_texture("\"diffuse_texture\": \"maps/wood.png\""));
    write_text(work_ / "corrupt.png", "not an image at all\n");
    const std::vector<std::string> before = dir_entries(work_);
    RunResult r = run({"render", "--texture", "missing.png", "-o", "out.png"});
    EXPECT_EQ(r.exit_code, 2) << describe(r);
    EXPECT_EQ(r.err, "phonglab render: --texture: missing.png: cannot open: No such file or directory\n");
    EXPECT_TRUE(r.out.empty()) << describe(r);
    // The preset's texture is looked for beside the preset, and named as it was looked for.
    r = run({"render", "presets/wood.json", "-o", "out.png"});
    EXPECT_EQ(r.exit_code, 2) << describe(r);
    EXPECT_EQ(r.err, "phonglab render: presets/wood.json: /material/diffuse_texture: presets/maps/wood.png: "
                     "cannot open: No such file or directory\n");
    r = run({"render", "presets/wood.json", "--texture", "corrupt.png", "-o", "out.png"});
    EXPECT_EQ(r.exit_code, 2) << describe(r);
    EXPECT_EQ(r.err.rfind("phonglab render: --texture: corrupt.png: not an image stb_image can read: ", 0), 0u) << r.err;
    EXPECT_EQ(dir_entries(work_), before);
    // An existing output survives a bad texture byte for byte.
    render_ok({"--size", "8x8"}, "keep.png");
    const std::string original = read_text(work_ / "keep.png");
    r = run({"render", "--texture", "corrupt.png", "-o", "keep.png"});
    EXPECT_EQ(r.exit_code, 2) << describe(r);
    EXPECT_TRUE(read_text(work_ / "keep.png") == original);
}

TEST_F(RenderCli, APresetsTextureIsFoundBesideThePresetAndRecordedInTheMetadata) {
    fs::create_directories(work_ / "presets" / "maps");
    must_write_png(work_ / "presets" / "maps" / "wood.png", checker_texture(32, 32));
    write_text(work_ / "presets" / "wood.json",
               preset_text_with_texture("\"diffuse_texture\": \"maps/wood.png\",\n    \"texture_ambient\": true"));
    const Image image = render_ok({"presets/wood.json", "--size", "24x24", "--tessellation", "2"}, "wood.png");
    EXPECT_EQ(image.width, 24);
    const nlohmann::json preset = embedded_preset(work_ / "wood.png");
    const nlohmann::json& material = preset["material"];
    ASSERT_TRUE(material.contains("diffuse_texture")) << preset.dump(2);
    // Absolute in the picture, so that the PNG renders again from anywhere.
    const fs::path recorded = material["diffuse_texture"].get<std::string>();
    EXPECT_TRUE(recorded.is_absolute()) << recorded;
    EXPECT_TRUE(fs::equivalent(recorded, work_ / "presets" / "maps" / "wood.png")) << recorded;
    EXPECT_EQ(material["texture_ambient"], true) << preset.dump(2);
    // In the canonical text, right after the shininess.
    phonglab::PngText text;
    (void)must_read_png(work_ / "wood.png", &text);
    EXPECT_NE(text["phonglab.preset"].find("\"shininess\": 32,\n    \"diffuse_texture\": \"" + recorded.string() +
                                          "\",\n    \"texture_ambient\": true\n  },\n"),
              std::string::npos)
        << text["phonglab.preset"];
}

TEST_F(RenderCli, TextureOptionOverridesThePresetsAndIsRecorded) {
    must_write_png(work_ / "checker.png", checker_texture(16, 16));
    // The preset's own texture does not exist: --texture replaces it, so it is never looked for.
    write_text(work_ / "missing.json", preset_text_with_texture("\"diffuse_texture\": \"nowhere.png\""));
    render_ok({"missing.json", "--texture", "checker.png", "--texture-ambient", "--size", "16x16"}, "a.png");
    nlohmann::json material = embedded_preset(work_ / "a.png")["material"];
    ASSERT_TRUE(material.contains("diffuse_texture")) << material.dump(2);
    EXPECT_TRUE(fs::path(material["diffuse_texture"].get<std::string>()).is_absolute()) << material.dump(2);
    EXPECT_TRUE(fs::equivalent(material["diffuse_texture"].get<std::string>(), work_ / "checker.png")) << material.dump(2);
    EXPECT_EQ(material["texture_ambient"], true);
    // Without a preset too; without --texture-ambient the flag stays off.
    render_ok({"--texture", (work_ / "checker.png").string(), "--size", "16x16"}, "b.png");
    material = embedded_preset(work_ / "b.png")["material"];
    EXPECT_TRUE(fs::equivalent(material.value("diffuse_texture", ""), work_ / "checker.png")) << material.dump(2);
    EXPECT_EQ(material["texture_ambient"], false);
    // --texture-ambient without any texture changes nothing and records nothing.
    render_ok({"--texture-ambient", "--size", "16x16"}, "c.png");
    material = embedded_preset(work_ / "c.png")["material"];
    EXPECT_FALSE(material.contains("diffuse_texture")) << material.dump(2);
    EXPECT_FALSE(material.contains("texture_ambient")) << material.dump(2);
}

TEST_F(RenderCli, ATexturedScreenshotRendersAgainFromAnotherFolderToTheSameBytes) {
    fs::create_directories(work_ / "presets" / "maps");
    fs::create_directory(work_ / "shots");
    must_write_png(work_ / "presets" / "maps" / "wood.png", checker_texture(32, 16));
    write_text(work_ / "presets" / "wood.json", preset_text_with_texture("\"diffuse_texture\": \"maps/wood.png\""));
    RunResult r = run({"render", "presets/wood.json", "--size", "20x20", "--tessellation", "2", "-o", "shots/shot.png"});
    ASSERT_EQ(r.exit_code, 0) << describe(r);
    r = run({"render", "shots/shot.png", "-o", "again.png"});
    ASSERT_EQ(r.exit_code, 0) << describe(r);
    EXPECT_TRUE(read_text(work_ / "shots" / "shot.png") == read_text(work_ / "again.png"));
    // With the texture gone the screenshot is refused, naming the file.
    fs::remove(work_ / "presets" / "maps" / "wood.png");
    r = run({"render", "shots/shot.png", "-o", "third.png"});
    EXPECT_EQ(r.exit_code, 2) << describe(r);
    EXPECT_NE(r.err.find("shots/shot.png: /material/diffuse_texture: "), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("wood.png: cannot open: No such file or directory"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(work_ / "third.png"));
}

TEST_F(RenderCli, ABatchLoadsEachPresetsTextureAndReportsABadOne) {
    fs::create_directories(work_ / "in" / "maps");
    fs::create_directory(work_ / "out");
    must_write_png(work_ / "in" / "maps" / "one.png", checker_texture(16, 16));
    must_write_png(work_ / "in" / "maps" / "two.png", checker_texture(8, 8));
    write_text(work_ / "in" / "a-one.json", preset_text_with_texture("\"diffuse_texture\": \"maps/one.png\""));
    write_text(work_ / "in" / "b-plain.json", read_text(default_preset()));
    write_text(work_ / "in" / "c-missing.json", preset_text_with_texture("\"diffuse_texture\": \"maps/none.png\""));
    write_text(work_ / "in" / "d-two.json", preset_text_with_texture("\"diffuse_texture\": \"maps/two.png\""));
    write_text(work_ / "in" / "e-one-again.json", preset_text_with_texture("\"diffuse_texture\": \"maps/one.png\""));
    const RunResult r = run({"render", "in", "-o", "out", "--size", "12x12", "--tessellation", "1"});
    EXPECT_EQ(r.exit_code, 2) << describe(r);
    EXPECT_NE(r.err.find("1 of 5 failed"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("in/c-missing.json: /material/diffuse_texture: in/maps/none.png: cannot open"), std::string::npos)
        << r.err;
    EXPECT_FALSE(fs::exists(work_ / "out" / "c-missing.png"));
    const auto texture_of = [&](const char* png) {
        return embedded_preset(work_ / "out" / png)["material"].value("diffuse_texture", std::string());
    };
    EXPECT_TRUE(fs::equivalent(texture_of("a-one.png"), work_ / "in" / "maps" / "one.png"));
    EXPECT_EQ(texture_of("b-plain.png"), "") << "a preset without a texture gets none from the one before";
    EXPECT_TRUE(fs::equivalent(texture_of("d-two.png"), work_ / "in" / "maps" / "two.png"));
    EXPECT_TRUE(fs::equivalent(texture_of("e-one-again.png"), work_ / "in" / "maps" / "one.png"));
}

// ---------------------------------------------------------------------------------------------
// Help
// ---------------------------------------------------------------------------------------------

TEST_F(RenderCli, RenderHelpListsEveryOption) {
    const RunResult r = run({"render", "--help"});
    EXPECT_EQ(r.exit_code, 0) << describe(r);
    for (const char* option : {"-o", "--output", "--size", "--shape", "--tessellation", "--tone-map", "--encoding",
                               "--texture", "--texture-ambient"}) {
        EXPECT_NE(r.out.find(option), std::string::npos) << "help does not list " << option << "\n" << describe(r);
    }
    for (const char* word : {"sphere", "cube", "plane", "torus", "teapot", "clamp", "reinhard", "linear", "srgb", "512x512"}) {
        EXPECT_NE(r.out.find(word), std::string::npos) << "help does not mention " << word << "\n" << describe(r);
    }
    EXPECT_TRUE(dir_entries(work_).empty());
}

TEST_F(RenderCli, TopLevelHelpNamesTheRenderCommand) {
    const RunResult r = run({"--help"});
    EXPECT_EQ(r.exit_code, 0) << describe(r);
    EXPECT_NE(r.out.find("render"), std::string::npos) << describe(r);
}

// With no command phonglab opens the editor (tests/app/editor/test_editor_x11.cpp covers that); an
// unknown command is a usage error.
TEST_F(RenderCli, UnknownSubcommandIsAUsageError) {
    const RunResult r = run({"paint"});
    EXPECT_EQ(r.exit_code, 2) << describe(r);
    EXPECT_FALSE(r.err.empty()) << describe(r);
    EXPECT_TRUE(dir_entries(work_).empty());
}

// `phonglab export`, `import` and `presets`.
TEST_F(RenderCli, ExportImportRoundTripThroughTheCommandLine) {
    const fs::path gold = source_dir() / "presets" / "library" / "gold.json";
    RunResult r = run({"export", gold.string(), "--format", "mtl", "-o", "gold.mtl"});
    ASSERT_EQ(r.exit_code, 0) << describe(r);
    fs::create_directory(work_ / "imported");
    r = run({"import", "gold.mtl", "-o", "imported"});
    ASSERT_EQ(r.exit_code, 0) << describe(r);
    EXPECT_EQ(r.out, "imported/gold.json\n") << describe(r);
    // The imported preset holds the very material block of the original (canonical text), and
    // no light: an imported material keeps the user's light.
    const auto material_block = [](const fs::path& path) {
        std::ifstream in(path);
        const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        const auto start = text.find("\"material\"");
        return start == std::string::npos ? std::string() : text.substr(start, text.find('}', start) - start);
    };
    EXPECT_FALSE(material_block(gold).empty());
    EXPECT_EQ(material_block(work_ / "imported" / "gold.json"), material_block(gold));
    std::ifstream imported_file(work_ / "imported" / "gold.json");
    const std::string imported_text((std::istreambuf_iterator<char>(imported_file)), std::istreambuf_iterator<char>());
    EXPECT_EQ(imported_text.find("\"light\""), std::string::npos) << imported_text;

    r = run({"export", gold.string(), "--format", "threejs"});
    EXPECT_EQ(r.exit_code, 0) << describe(r);
    EXPECT_NE(r.out.find("\"type\": \"MeshPhongMaterial\""), std::string::npos) << r.out;
    EXPECT_NE(r.err.find("m_a"), std::string::npos) << "the ambient loss is reported: " << r.err;

    r = run({"presets"});
    EXPECT_EQ(r.exit_code, 0) << describe(r);
    EXPECT_NE(r.out.find("emerald"), std::string::npos) << r.out;
}

// A preset's name, as `phonglab presets` lists it, stands for its file in export and render
// (app/cli/preset_names.hpp); the user's preset folder is one of the test's own.
TEST_F(RenderCli, ExportAndRenderTakeABuiltInPresetsName) {
    phonglab::testing::RunSettings settings;
    settings.extra_env = {"XDG_DATA_HOME=" + (work_ / "data").string()};
    const auto run_with = [&](const std::vector<std::string>& args) { return run_phonglab(args, work_, capture_, settings); };
    const fs::path gold = source_dir() / "presets" / "library" / "gold.json";
    const RunResult by_path = run_with({"export", gold.string(), "--format", "mtl"});
    const RunResult by_name = run_with({"export", "gold", "--format", "mtl"});
    ASSERT_EQ(by_name.exit_code, 0) << describe(by_name);
    EXPECT_EQ(by_name.out, by_path.out);

    RunResult r = run_with({"render", "black plastic", "-o", "by-name.png", "--size", "32x32"});
    ASSERT_EQ(r.exit_code, 0) << describe(r);
    r = run_with({"render", (source_dir() / "presets" / "library" / "black-plastic.json").string(), "-o", "by-path.png",
                  "--size", "32x32"});
    ASSERT_EQ(r.exit_code, 0) << describe(r);
    EXPECT_EQ(must_read_png(work_ / "by-name.png").pixels, must_read_png(work_ / "by-path.png").pixels);

    // Two names, into a folder: each picture named for its file.
    fs::create_directory(work_ / "shots");
    r = run_with({"render", "gold", "emerald", "-o", "shots", "--size", "16x16"});
    ASSERT_EQ(r.exit_code, 0) << describe(r);
    EXPECT_TRUE(fs::is_regular_file(work_ / "shots" / "gold.png"));
    EXPECT_TRUE(fs::is_regular_file(work_ / "shots" / "emerald.png"));

    // A name nothing holds: one line saying so, exit 2, nothing written.
    r = run_with({"render", "goldd", "-o", "none.png"});
    EXPECT_EQ(r.exit_code, 2) << describe(r);
    EXPECT_EQ(r.err, "phonglab render: goldd: no such file, and no preset by that name (`phonglab presets` lists "
                     "them)\n");
    EXPECT_FALSE(fs::exists(work_ / "none.png"));
    r = run_with({"export", "goldd", "--format", "mtl", "-o", "none.mtl"});
    EXPECT_EQ(r.exit_code, 2) << describe(r);
    EXPECT_NE(r.err.find("no preset by that name"), std::string::npos) << describe(r);
    EXPECT_FALSE(fs::exists(work_ / "none.mtl"));
}

TEST_F(RenderCli, ExportAndImportRefuseBadInput) {
    RunResult r = run({"export", default_preset().string(), "--format", "fbx"});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("--format"), std::string::npos) << r.err;
    r = run({"export", "missing.json", "--format", "mtl"});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("missing.json"), std::string::npos) << r.err;
    // A bad statement is a warning: the material is still written, and the exit status is 0.
    { std::ofstream(work_ / "bad.mtl") << "newmtl x\nKd 1 1\n"; }
    r = run({"import", "bad.mtl", "-o", ".", "--verbose"});
    EXPECT_EQ(r.exit_code, 0) << describe(r);
    EXPECT_NE(r.err.find("bad.mtl:2: Kd: expected 3 number(s), got 2; the statement is ignored"), std::string::npos)
        << r.err;
    EXPECT_TRUE(fs::is_regular_file(work_ / "x.json"));
    // A file with no material at all is an error.
    { std::ofstream(work_ / "empty.mtl") << "# nothing\nKd 1 1 1\n"; }
    r = run({"import", "empty.mtl", "-o", "."});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("empty.mtl: no newmtl in the file"), std::string::npos) << r.err;
    r = run({"import", "bad.mtl", "-o", "bad.mtl/presets"});
    EXPECT_EQ(r.exit_code, 2) << "a folder that cannot be made: " << describe(r);
}

TEST_F(RenderCli, RendersAnObjFileAndRefusesABadOne) {
    const fs::path fixtures = source_dir() / "tests" / "core" / "geometry" / "fixtures";
    const Image image = render_ok({"--obj", (fixtures / "cube.obj").string(), "--size", "48x48"}, "obj.png");
    EXPECT_EQ(image.width, 48);
    const RunResult r = run({"render", "--obj", (fixtures / "bad_index.obj").string(), "-o", "bad.png"});
    EXPECT_EQ(r.exit_code, 2) << describe(r);
    EXPECT_NE(r.err.find("bad_index.obj:"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(work_ / "bad.png"));
}

// An OBJ's mtllib is read and each usemtl group drawn in its material: the picture shows the
// MTL's red and blue; without the MTL (a copy of the OBJ alone) the same faces are all the
// preset's colour, and the names the MTL lacks are one warning.
TEST_F(RenderCli, AnObjIsDrawnInItsOwnMaterials) {
    const fs::path fixtures = source_dir() / "tests" / "renderer" / "gl" / "fixtures";
    // The default view looks at the +z face: one triangle of it red, the other blue.
    std::vector<std::string> args = {"render", "--obj", (fixtures / "three_materials.obj").string(), "-o", "own.png",
                                     "--size", "48x48"};
    RunResult r = run(args);
    ASSERT_EQ(r.exit_code, 0) << describe(r);
    EXPECT_NE(r.err.find("phonglab render: warning: " + (fixtures / "three_materials.obj").string() +
                         ": usemtl \"missing\" (2 triangles): no such material in \"three_materials.mtl\"; drawn "
                         "with the current material"),
              std::string::npos)
        << r.err;
    fs::copy_file(fixtures / "three_materials.obj", work_ / "alone.obj");
    args[2] = "alone.obj";
    args[4] = "alone.png";
    r = run(args);
    ASSERT_EQ(r.exit_code, 0) << describe(r);
    EXPECT_NE(r.err.find("alone.obj:3: mtllib three_materials.mtl: no such file; materials ignored"), std::string::npos)
        << r.err;
    const Image own = must_read_png(work_ / "own.png"), alone = must_read_png(work_ / "alone.png");
    // Count the pixels that are clearly red (r > 2b) and clearly blue (b > 2r) in each.
    const auto count = [](const Image& image, bool red) {
        int n = 0;
        for (std::size_t i = 0; i + 3 < image.pixels.size(); i += 4) {
            const int red_level = image.pixels[i], blue_level = image.pixels[i + 2];
            n += red ? (red_level > 2 * blue_level + 20) : (blue_level > 2 * red_level + 20);
        }
        return n;
    };
    EXPECT_GT(count(own, true), 100) << "the MTL's red faces";
    EXPECT_GT(count(own, false), 100) << "the MTL's blue faces";
    EXPECT_EQ(count(alone, false), 0) << "without the MTL no face is blue";
}

// A material's map_Kd, relative to its MTL's folder (not the OBJ's, nor the working folder), is
// drawn; one that cannot be read is a warning, and the face shows the material's colour.
TEST_F(RenderCli, AnObjsMaterialTexturesAreDrawnFromTheMtlsFolder) {
    fs::create_directories(work_ / "model" / "mats" / "tex");
    std::ofstream(work_ / "model" / "quad.obj")
        << "mtllib mats/quad.mtl\nv -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
           "usemtl green\nf 1/1 2/2 3/3 4/4\n";
    const auto mtl = [&](const std::string& map) {
        std::ofstream(work_ / "model" / "mats" / "quad.mtl") << "newmtl green\nKa 0 0 0\nKd 1 1 1\nKs 0 0 0\n" << map;
    };
    must_write_png(work_ / "model" / "mats" / "tex" / "green.png", phonglab::testing::solid_image(2, 2, 0, 255, 0));
    mtl("map_Kd tex\\green.png\n");
    RunResult r = run({"render", "--obj", "model/quad.obj", "--size", "32x32", "-o", "textured.png"});
    ASSERT_EQ(r.exit_code, 0) << describe(r);
    EXPECT_EQ(r.err, "") << "nothing to warn of";
    const Image textured = must_read_png(work_ / "textured.png");
    const std::uint8_t* centre = textured.at(16, 16);
    EXPECT_EQ(centre[0], 0);
    EXPECT_GT(centre[1], 100);
    EXPECT_EQ(centre[2], 0);

    mtl("map_Kd tex/missing.png\n");
    r = run({"render", "--obj", "model/quad.obj", "--size", "32x32", "-o", "plain.png"});
    ASSERT_EQ(r.exit_code, 0) << describe(r);
    EXPECT_NE(r.err.find("model/quad.obj: material \"green\": map_Kd "), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("missing.png"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("; drawn without its texture"), std::string::npos) << r.err;
    const Image plain = must_read_png(work_ / "plain.png");
    const std::uint8_t* white = plain.at(16, 16);
    EXPECT_GT(white[0], 100) << "Kd 1 1 1 without its texture";
    EXPECT_EQ(white[0], white[1]);
    EXPECT_EQ(white[1], white[2]);
    // Nor may the picture replace the MTL or the texture it reads.
    mtl("map_Kd tex/green.png\n");
    r = run({"render", "--obj", "model/quad.obj", "--size", "32x32", "-o", "model/mats/tex/green.png"});
    EXPECT_EQ(r.exit_code, 2) << describe(r);
    EXPECT_NE(r.err.find("which this picture reads"), std::string::npos) << r.err;
}

// Off a terminal (stderr is a file here) a big OBJ's load reports as batch progress does: plain
// lines, one at each tenth; a small file's says nothing.
TEST_F(RenderCli, ObjProgressOffATerminalIsAFewPlainLines) {
    phonglab::testing_obj::write_grid_obj(work_ / "grid.obj", 300);  // 180,000 triangles, about 4.5 MB
    RunResult r = run({"render", "--obj", "grid.obj", "--size", "16x16", "-o", "grid.png"});
    ASSERT_EQ(r.exit_code, 0) << describe(r);
    EXPECT_EQ(r.err.find('\r'), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find('\033'), std::string::npos) << r.err;
    std::vector<std::string> lines;
    for (std::size_t start = 0, end = 0; start < r.err.size(); start = end + 1) {
        end = std::min(r.err.find('\n', start), r.err.size());
        const std::string line = r.err.substr(start, end - start);
        if (line.find("loading") != std::string::npos) lines.push_back(line);
    }
    ASSERT_GE(lines.size(), 3U) << r.err;
    EXPECT_LE(lines.size(), 10U) << r.err;
    for (const std::string& line : lines) {
        EXPECT_EQ(line.rfind("phonglab render: loading grid.obj: ", 0), 0U) << line;
        EXPECT_EQ(line.back(), '%') << line;
    }
    EXPECT_EQ(lines.back(), "phonglab render: loading grid.obj: 100%");

    const fs::path cube = source_dir() / "tests" / "core" / "geometry" / "fixtures" / "cube.obj";
    r = run({"render", "--obj", cube.string(), "--size", "16x16", "-o", "cube.png"});
    ASSERT_EQ(r.exit_code, 0) << describe(r);
    EXPECT_EQ(r.err.find("loading"), std::string::npos) << r.err;
}

// Self-describing screenshots and batches.
TEST_F(RenderCli, AScreenshotCarriesItsSettingsAndRendersAgainToTheSameBytes) {
    const fs::path gold = source_dir() / "presets" / "library" / "gold.json";
    RunResult r = run({"render", gold.string(), "--size", "40x30", "--shape", "torus", "-o", "shot.png"});
    ASSERT_EQ(r.exit_code, 0) << describe(r);
    phonglab::PngText text;
    (void)must_read_png(work_ / "shot.png", &text);
    ASSERT_TRUE(text.count("phonglab.preset")) << "no preset chunk";
    ASSERT_TRUE(text.count("phonglab.render")) << "no render chunk";
    EXPECT_NE(text["phonglab.preset"].find("\"shape\": \"torus\""), std::string::npos) << text["phonglab.preset"];
    EXPECT_NE(text["phonglab.render"].find("llvmpipe"), std::string::npos) << text["phonglab.render"];
    // No --size: the screenshot's own size; same scene: the same bytes, metadata included.
    r = run({"render", "shot.png", "-o", "again.png"});
    ASSERT_EQ(r.exit_code, 0) << describe(r);
    std::ifstream a(work_ / "shot.png", std::ios::binary), b(work_ / "again.png", std::ios::binary);
    const std::string bytes_a((std::istreambuf_iterator<char>(a)), {}), bytes_b((std::istreambuf_iterator<char>(b)), {});
    EXPECT_FALSE(bytes_a.empty());
    EXPECT_TRUE(bytes_a == bytes_b) << "re-rendering a screenshot must give the same file";
}

TEST_F(RenderCli, APngWithoutPhonglabSettingsIsRefused) {
    phonglab::Image plain(4, 4);
    must_write_png(work_ / "plain.png", plain);
    const RunResult r = run({"render", "plain.png", "-o", "out.png"});
    EXPECT_EQ(r.exit_code, 2) << describe(r);
    EXPECT_NE(r.err.find("plain.png: not a phonglab screenshot"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(work_ / "out.png"));
}

TEST_F(RenderCli, ABatchKeepsGoingPastABadFileAndReportsItAtTheEnd) {
    fs::create_directory(work_ / "in");
    fs::create_directory(work_ / "out");
    const fs::path library = source_dir() / "presets" / "library";
    fs::copy_file(library / "gold.json", work_ / "in" / "a-gold.json");
    fs::copy_file(library / "jade.json", work_ / "in" / "c-jade.json");
    { std::ofstream(work_ / "in" / "b-broken.json") << "{ not json"; }
    const RunResult r = run({"render", "in", "-o", "out", "--size", "16x16"});
    EXPECT_EQ(r.exit_code, 2) << describe(r);
    EXPECT_TRUE(fs::exists(work_ / "out" / "a-gold.png"));
    EXPECT_TRUE(fs::exists(work_ / "out" / "c-jade.png")) << "the batch stopped at the bad file";
    EXPECT_FALSE(fs::exists(work_ / "out" / "b-broken.png"));
    EXPECT_NE(r.err.find("1 of 3 failed"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("b-broken.json:1:"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("3/3 c-jade.json"), std::string::npos) << "plain progress lines when not a TTY: " << r.err;
    EXPECT_NE(r.out.find("2 of 3 rendered"), std::string::npos) << r.out;
}

// An environment variable set for the commands run in one scope (the child inherits it).
class ScopedEnv {
public:
    ScopedEnv(const char* name, const char* value) : name_(name) { ::setenv(name, value, 1); }
    ~ScopedEnv() { ::unsetenv(name_); }
    ScopedEnv(const ScopedEnv&) = delete;
    ScopedEnv& operator=(const ScopedEnv&) = delete;

private:
    const char* name_;
};

// Faults in the GL layer: exit 2, the reason on stderr, no file written or replaced.
TEST_F(RenderCli, AHeadlessContextThatCannotBeMadeExitsTwoAndReplacesNothing) {
    render_ok({"--size", "8x8"}, "keep.png");
    const std::string original = read_text(work_ / "keep.png");
    const std::vector<std::string> before = dir_entries(work_);
    // Mesa told to offer OpenGL 3.0 at most: the backend the tests pin (tests/CMakeLists.txt)
    // cannot make the 3.3 core context.
    const ScopedEnv old_gl("MESA_GL_VERSION_OVERRIDE", "3.0");
    const RunResult r = run({"render", "--size", "8x8", "-o", "keep.png"});
    EXPECT_EQ(r.exit_code, 2) << describe(r);
    EXPECT_EQ(r.err, PHONGLAB_HAVE_OSMESA ? "phonglab render: OSMesa: could not create an OpenGL 3.3 core context "
                                            "(OSMesaCreateContextAttribs failed)\n"
                                          : "phonglab render: egl-surfaceless: could not create an OpenGL 3.3 core "
                                            "context (EGL_BAD_MATCH)\n");
    EXPECT_TRUE(r.out.empty()) << describe(r);
    EXPECT_TRUE(read_text(work_ / "keep.png") == original);
    EXPECT_EQ(dir_entries(work_), before);
}

TEST_F(RenderCli, AShaderVariantThatDoesNotCompileFailsItsOwnPictureOnly) {
    fs::create_directory(work_ / "in");
    fs::create_directory(work_ / "out");
    std::string glowing = read_text(default_preset());
    const std::string black = "\"emissive\": [0, 0, 0]";
    ASSERT_NE(glowing.find(black), std::string::npos);
    glowing.replace(glowing.find(black), black.size(), "\"emissive\": [0.2, 0.1, 0]");
    fs::copy_file(default_preset(), work_ / "in" / "a-plain.json");
    write_text(work_ / "in" / "b-glowing.json", glowing);
    fs::copy_file(default_preset(), work_ / "in" / "c-plain.json");
    // The test hook (app/fault_injection.hpp): programs with an emissive term do not compile.
    const ScopedEnv broken("PHONGLAB_BREAK_SHADER", "#define TERM_EMISSIVE");
    RunResult r = run({"render", "in/b-glowing.json", "--size", "8x8", "-o", "glow.png"});
    EXPECT_EQ(r.exit_code, 2) << describe(r);
    EXPECT_TRUE(r.out.empty()) << describe(r);
    EXPECT_FALSE(fs::exists(work_ / "glow.png"));
    // The driver's log, and the generated line it names.
    EXPECT_EQ(r.err.rfind("phonglab render: phong[", 0), 0u) << r.err;
    EXPECT_NE(r.err.find("].frag: compilation failed\n"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("error: `not_declared_on_purpose' undeclared"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(" | float phonglab_injected_fault = not_declared_on_purpose;"), std::string::npos) << r.err;
    // In a batch the others are drawn, as without the fault.
    r = run({"render", "in", "-o", "out", "--size", "8x8"});
    EXPECT_EQ(r.exit_code, 2) << describe(r);
    EXPECT_TRUE(fs::exists(work_ / "out" / "a-plain.png"));
    EXPECT_FALSE(fs::exists(work_ / "out" / "b-glowing.png"));
    EXPECT_TRUE(fs::exists(work_ / "out" / "c-plain.png")) << "the batch stopped at the broken variant";
    EXPECT_NE(r.err.find("1 of 3 failed"), std::string::npos) << r.err;
    EXPECT_NE(r.out.find("2 of 3 rendered"), std::string::npos) << r.out;
}

TEST_F(RenderCli, BatchOutputNamesNeverClashAndNeverReplaceAnInput) {
    const fs::path library = source_dir() / "presets" / "library";
    for (const char* d : {"a", "b", "c", "out"}) fs::create_directory(work_ / d);
    fs::copy_file(library / "gold.json", work_ / "a" / "gold.json");
    fs::copy_file(library / "ruby.json", work_ / "b" / "gold.json");
    fs::copy_file(library / "jade.json", work_ / "c" / "gold-2.json");
    RunResult r = run({"render", "a/gold.json", "b/gold.json", "c/gold-2.json", "-o", "out", "--size", "8x8"});
    ASSERT_EQ(r.exit_code, 0) << describe(r);
    std::size_t outputs = 0;
    for (const auto& e : fs::directory_iterator(work_ / "out")) outputs += e.path().extension() == ".png";
    EXPECT_EQ(outputs, 3u) << "an output was written over another";

    // A screenshot re-rendered into its own folder must not replace itself.
    r = run({"render", "a/gold.json", "-o", "a/shot.png", "--size", "8x8"});
    ASSERT_EQ(r.exit_code, 0) << describe(r);
    r = run({"render", "a/shot.png", "-o", "a/shot.png"});
    EXPECT_EQ(r.exit_code, 2) << describe(r);
    EXPECT_NE(r.err.find("is the input itself"), std::string::npos) << r.err;
}

TEST_F(RenderCli, ADamagedScreenshotChunkIsAnErrorNotACrash) {
    phonglab::Image image(4, 4);
    phonglab::PngText text;
    {
        std::ifstream in(source_dir() / "presets" / "library" / "default.json");
        text["phonglab.preset"] = std::string((std::istreambuf_iterator<char>(in)), {});
    }
    for (const char* chunk : {R"({"terms": {"diffuse": 1}})", R"({"obj": 5})", R"({"model": {"translation": [1e300, 0, 0]}})"}) {
        text["phonglab.render"] = chunk;
        must_write_png(work_ / "bad.png", image, text);
        const RunResult r = run({"render", "bad.png", "-o", "out.png"});
        EXPECT_EQ(r.exit_code, 2) << chunk << ": " << describe(r);
        EXPECT_NE(r.err.find("bad.png [phonglab.render]: /"), std::string::npos) << r.err;
        EXPECT_FALSE(fs::exists(work_ / "out.png"));
    }
}

TEST_F(RenderCli, BenchMeasuresTheChosenModesAgainstTheTruth) {
    RunResult r = run({"bench", "--size", "32x32", "--frames", "1", "--modes", "fragment/phong/L3,flat/blinn/L1",
                       "--json", "--csv", "b.csv", "--plot", "b.svg"});
    ASSERT_EQ(r.exit_code, 0) << describe(r);
    const auto json = nlohmann::json::parse(r.out);
    ASSERT_EQ(json["results"].size(), 2u) << r.out;
    EXPECT_TRUE(json["baseline"].is_object());
    // Finer, per-fragment shading is closer to the truth than coarse flat shading.
    const auto mean = [&](std::size_t i) { return json["results"][i]["interior"]["mean_delta"].get<double>(); };
    const bool first_is_fragment = json["results"][0]["mode"] == "fragment/phong/L3";
    EXPECT_LT(mean(first_is_fragment ? 0 : 1), mean(first_is_fragment ? 1 : 0)) << r.out;
    EXPECT_TRUE(fs::exists(work_ / "b.csv"));
    EXPECT_TRUE(fs::exists(work_ / "b.svg"));
    r = run({"bench", "--modes", "fragment/phong/L9"});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("unknown mode \"fragment/phong/L9\""), std::string::npos) << r.err;
}

TEST_F(RenderCli, TheGenericShaderDrawsTheSamePicture) {
    const Image specialised = render_ok({"--size", "64x64"}, "a.png");
    const Image generic = render_ok({"--size", "64x64", "--generic-shader"}, "b.png");
    ASSERT_EQ(specialised.pixels.size(), generic.pixels.size());
    int worst = 0;
    for (std::size_t i = 0; i < specialised.pixels.size(); ++i) {
        worst = std::max(worst, std::abs(int(specialised.pixels[i]) - int(generic.pixels[i])));
    }
    EXPECT_LE(worst, 1);
}

TEST_F(RenderCli, BenchStabilityMeasuresNaiveAgainstStable) {
    RunResult r = run({"bench", "--stability", "--points", "2048", "--json"});
    ASSERT_EQ(r.exit_code, 0) << describe(r);
    const auto json = nlohmann::json::parse(r.out);
    ASSERT_EQ(json["rows"].size(), 8u) << r.out;  // 1e3, 1e4, 1e5, 1e6 x naive, stable
    for (std::size_t i = 0; i < 8; i += 2) {
        const auto& naive = json["rows"][i];
        const auto& stable = json["rows"][i + 1];
        ASSERT_EQ(naive["form"], "naive");
        ASSERT_EQ(stable["form"], "stable");
        for (const char* where : {"cpu_float", "gpu"}) {
            EXPECT_LT(stable[where]["max"].get<double>() * 10, naive[where]["max"].get<double>())
                << naive["shininess"] << " " << where;
        }
    }
    ASSERT_EQ(json["pictures"].size(), 3u);
    EXPECT_LE(json["pictures"][2]["stable"]["max_levels"].get<int>(), 1) << r.out;
    r = run({"bench", "--stability", "--modes", "fragment/phong/L3"});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("--stability takes no preset"), std::string::npos) << r.err;
}

TEST_F(RenderCli, BenchObjMaterialsLoadsDrawsAndEditsAModelInManyMaterials) {
    RunResult r = run({"bench", "--obj-materials", "--triangles", "2000", "--materials", "4", "--size", "64x48",
                       "--frames", "1", "--json"});
    ASSERT_EQ(r.exit_code, 0) << describe(r);
    const auto json = nlohmann::json::parse(r.out);
    EXPECT_EQ(json["triangles"], 2048) << r.out;  // a 32 x 32 grid
    EXPECT_EQ(json["materials"], 4);
    EXPECT_EQ(json["usemtl"], 8);  // each material in two runs of rows
    EXPECT_GT(json["load_ms"]["phonglab"].get<double>(), 0.0);
    EXPECT_GT(json["load_ms"]["tinyobjloader"].get<double>(), 0.0);
    EXPECT_GT(json["frame_ms"]["materials"].get<double>(), 0.0);
    EXPECT_EQ(json["edits"]["mesh_uploads"], 0) << "a material edit uploads no geometry";
    r = run({"bench", "--obj-materials", "--modes", "fragment/phong/L3"});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("--obj-materials takes no preset"), std::string::npos) << r.err;
    r = run({"bench", "--triangles", "5"});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("--triangles and --materials are for --obj-materials"), std::string::npos) << r.err;
}

TEST_F(RenderCli, BenchBudgetJudgesTheSelectorAgainstTheTruthAndTheOracle) {
    RunResult r = run({"bench", "--budget", "--quick", "--frames", "1", "--json"});
    ASSERT_EQ(r.exit_code, 0) << describe(r);
    const auto json = nlohmann::json::parse(r.out);
    EXPECT_EQ(json["scenes"], 2);
    ASSERT_EQ(json["rows"].size(), 8U) << r.out;  // two scenes, budgets 1, 2, 4, 8
    for (const auto& row : json["rows"]) {
        EXPECT_LE(row["chosen_error"].get<double>(), row["budget"].get<double>()) << row.dump();
        EXPECT_FALSE(row["oracle"].is_null()) << row.dump();
    }
    EXPECT_EQ(json["rows"][4]["chosen"], "exact") << "the sphere is drawn exact";
    r = run({"bench", "--budget", "--size", "64x64"});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("--budget takes no preset, --size"), std::string::npos) << r.err;
}

}  // namespace

// Editor soak: the real editor, in a window under Xvfb, runs a 2,000-frame script of
// random slider changes (a `set` nearly every frame: colours, shininess, light direction, camera,
// scale, background, now and then an undo or a redo) with a new feature set every 50
// frames: save, open one of six presets written here (light types and counts, shape, shading
// frequency, Blinn, MSAA, float target, a texture, the exact sphere), a terms switch and an A/B
// compare mode. The script's `memory` verb (app/editor/editor_script.hpp) ends each 50-frame block: the
// editor waits for the GL (glFinish), then appends malloc's bytes in use and VmRSS, and the GL
// errors glGetError and KHR_debug found since the last sample, or that the status bar shows.
//
// As tests/renderer/gl/test_soak.cpp learned, memory is compared as peaks over two windows after a
// warm-up, never sample against sample: the first 400 frames meet all eight feature states in
// turn (and fill the 256-step undo history), then frames 401-1,200 and 1,201-2,000 each go
// through every state twice, in shuffled order, and the second window's peak may exceed the
// first's by at most kMaxInUseGrowthKiB (malloc) and kMaxResidentGrowthKiB (resident). No GL
// error may show at any sample. A leak of L bytes a frame raises the second peak by ~800 L: one
// of 8 KiB measured +6.1 MiB in use and fails. Measured without one (idle and with two busy
// processes beside): in use -0.9 to +2.3 MiB, which is a slow warm-up that flattens by frame
// ~2,000 (a longer run repeats its values pass for pass), and resident +2 to +16 MiB, in the
// ~13 MiB steps in which the heap grows; hence the bounds. README, "Editor soak".
//
// Needs Xvfb (and xdotool, which the other X11 tests need too and this one uses to wait for the
// server). Without them it skips, except under CI (CI=true), where it fails.
#include "core/imaging/png_io.hpp"
#include "tests/support/images.hpp"
#include "tests/support/temp_dir.hpp"
#include "tests/support/x11_child.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace phonglab {
namespace {

namespace fs = std::filesystem;
using testing::must_write_png;
using namespace std::chrono_literals;
using testing::Child;
using testing::read_text;
using testing::wait_until;

// Growth allowed between the two windows' peaks (calibration: README, "Soak").
constexpr long kMaxInUseGrowthKiB = 4 * 1024;
constexpr long kMaxResidentGrowthKiB = 24 * 1024;

constexpr int kFrames = 2000, kBlock = 50, kWarmUp = 400, kSplit = 1200;

// The six presets the feature states open, each a different program and mesh.
void write_presets(const fs::path& dir) {
    const std::string material =
        R"("material": {"ambient": [0.2, 0.1, 0.1], "diffuse": [0.8, 0.3, 0.2], "specular": [0.5, 0.5, 0.5],
                       "emissive": [0, 0, 0], "shininess": 32)";
    const auto preset = [&](const std::string& name, const std::string& extra_material, const std::string& lights,
                            const std::string& view) {
        std::ofstream(dir / (name + ".json"))
            << R"({"format": "phonglab.preset", "version": 1, "name": ")" << name << "\", " << material
            << extra_material << "}, \"lights\": [" << lights << "], \"view\": {" << view << "}}\n";
    };
    const std::string directional = R"({"type": "directional", "direction": [-1, 1, 1]})";
    const std::string point = R"({"type": "point", "position": [2, 2, 2], "attenuation": [1, 0.1, 0.01]})";
    const std::string spot =
        R"({"type": "spot", "position": [0, 2, 3], "direction": [0, 2, 3], "inner_deg": 15, "outer_deg": 25})";
    // Every preset names its whole view and quality: what a file leaves out keeps the editor's
    // current value, and a state must not inherit (say) MSAA from the one before, or what memory
    // it holds would depend on the order the states came in.
    const auto view = [](const char* shape, int tessellation, const std::string& quality, const char* output) {
        return std::string("\"shape\": \"") + shape + "\", \"tessellation\": " + std::to_string(tessellation) +
               ", \"quality\": {\"auto_tessellation\": false, " + quality + "}, \"output\": {" + output + "}";
    };
    const std::string plain_output = R"("tone_map": "clamp", "encoding": "linear")";
    const auto quality = [](const char* shading, const char* specular, bool exact, int msaa, bool float_target) {
        return std::string("\"shading\": \"") + shading + "\", \"specular\": \"" + specular +
               "\", \"exact_sphere\": " + (exact ? "true" : "false") + ", \"msaa\": " + std::to_string(msaa) +
               ", \"float_target\": " + (float_target ? "true" : "false");
    };
    preset("v0", "", directional, view("sphere", 3, quality("fragment", "phong", false, 1, false), plain_output.c_str()));
    preset("v1", "", directional + ", " + point,
           view("torus", 2, quality("vertex", "phong", false, 1, false), plain_output.c_str()));
    preset("v2", "", spot + ", " + directional,
           view("cube", 1, quality("fragment", "blinn", false, 4, false), plain_output.c_str()));
    preset("v3", "", point + ", " + point + ", " + spot,
           view("teapot", 2, quality("flat", "phong", false, 1, false), plain_output.c_str()));
    preset("v4", R"(, "diffuse_texture": "soak-texture.png")", directional,
           view("sphere", 2, quality("fragment", "phong", false, 1, true), R"("tone_map": "reinhard", "encoding": "srgb")"));
    preset("v5", "", point, view("sphere", 3, quality("fragment", "phong", true, 1, false), plain_output.c_str()));
    Image texture(8, 8);
    for (std::size_t i = 0; i < texture.pixels.size(); ++i) texture.pixels[i] = std::uint8_t(i * 37 | 3);
    must_write_png(dir / "soak-texture.png", texture);
}

// A feature state: a preset, the terms and the A/B compare mode.
struct State {
    const char* preset;
    const char* terms;
    const char* compare;  // "b": no comparison (A cleared)
};
constexpr State kStates[] = {
    {"v0", "1 1 1 1", "b"},    {"v1", "1 1 1 1", "b"},     {"v2", "1 0 1 1", "split"}, {"v3", "1 1 1 1", "b"},
    {"v4", "1 1 1 0", "b"},    {"v5", "1 1 1 1", "diff"},  {"v0", "0 1 1 1", "b"},     {"v3", "1 1 0 1", "side-by-side"},
};
constexpr int kStateCount = int(std::size(kStates));

// 2,000 lines, one a frame (every verb here takes exactly one frame): blocks of 50, each a
// feature change, random `set`s, and a `memory` sample as its last frame. Fixed seed.
std::string make_script(std::uint32_t seed) {
    std::mt19937 random(seed);
    const auto uniform = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(random); };
    const auto number = [](double v) {
        std::ostringstream s;
        s.precision(6);
        s << v;
        return s.str();
    };
    const auto colour = [&](double hi) { return number(uniform(0, hi)) + " " + number(uniform(0, hi)) + " " + number(uniform(0, hi)); };
    // Which state each block opens: the warm-up meets all eight in turn, then each window goes
    // through every state twice, shuffled, so both windows' peaks cover the same states.
    std::vector<int> order;
    for (int s = 0; s < kStateCount; ++s) order.push_back(s);
    std::vector<int> states(order);
    while (int(states.size()) < kFrames / kBlock) {
        std::shuffle(order.begin(), order.end(), random);
        states.insert(states.end(), order.begin(), order.end());
    }
    std::ostringstream script;
    script << "# editor soak, seed " << seed << ": one line a frame\n";
    for (int block = 0; block < kFrames / kBlock; ++block) {
        const State& state = kStates[states[std::size_t(block)]];
        script << "# frames " << block * kBlock + 1 << "-" << (block + 1) * kBlock << ": state "
               << states[std::size_t(block)] << "\n";
        std::vector<std::string> lines{"save soak.json", std::string("open ") + state.preset + ".json",
                                       std::string("terms ") + state.terms};
        if (std::string(state.compare) == "b") {
            lines.insert(lines.end(), {"clear-a", "compare b"});
        } else {
            lines.insert(lines.end(), {"pin-a", std::string("compare ") + state.compare});
        }
        // Close up first: the shape fills the picture, so whatever llvmpipe and ImGui grow to fit
        // the most covered pixels they grow to in the warm-up, not when a window's random values
        // first come near it.
        lines.insert(lines.end(), {"set view.camera.distance 2", "set view.camera.fov_y_deg 20",
                                   "set view.model.scale 1.5 1.5 1.5"});
        while (int(lines.size()) < kBlock - 1) {
            const double pick = uniform(0, 100);
            std::string line;
            if (pick < 12) line = "set material.diffuse " + colour(1.5);
            else if (pick < 20) line = "set material.specular " + colour(1.5);
            else if (pick < 26) line = "set material.ambient " + colour(1);
            else if (pick < 30) line = "set material.emissive " + colour(0.3);
            else if (pick < 42) line = "set material.shininess " + number(std::pow(10.0, uniform(-1, 3.5)));
            else if (pick < 50) line = "set light.diffuse " + colour(2);
            else if (pick < 55) line = "set light.specular " + colour(2);
            else if (pick < 59) line = "set light.ambient " + colour(0.5);
            else if (pick < 69) line = "set light.direction " + number(uniform(-1, 1)) + " " + number(uniform(-1, 1)) + " " + number(uniform(0.1, 1));
            else if (pick < 75) line = "set view.camera.azimuth_deg " + number(uniform(-180, 180));
            else if (pick < 80) line = "set view.camera.elevation_deg " + number(uniform(-60, 60));
            else if (pick < 84) line = "set view.camera.distance " + number(uniform(2, 6));
            else if (pick < 87) line = "set view.camera.fov_y_deg " + number(uniform(20, 80));
            else if (pick < 90) line = "set view.model.scale " + number(uniform(0.5, 1.5)) + " " + number(uniform(0.5, 1.5)) + " " + number(uniform(0.5, 1.5));
            else if (pick < 93) line = "set view.background " + colour(0.3);
            else if (pick < 97) line = "undo";
            else line = "redo";
            lines.push_back(line);
        }
        lines.push_back("memory memory.txt");
        for (const std::string& line : lines) script << line << '\n';
    }
    script << "quit!\n";
    return script.str();
}

// Mesa's GLX paces a swap-interval-1 swap at the (Xvfb's emulated) refresh rate, which would make
// the 2,000 frames take 40 s whatever they cost; the soak wants them as fast as they draw.
std::vector<std::string> with_vblank_off(std::vector<std::string> env) {
    env.push_back("vblank_mode=0");
    return env;
}

struct Sample {
    int frame = 0;
    long in_use = 0, resident = 0;  // KiB
    int gl_errors = 0;
};

TEST(EditorSoakX11, TwoThousandFramesOfRandomSliderChangesKeepMemoryFlatAndGlClean) {
#if defined(PHONGLAB_SANITIZE)
    GTEST_SKIP() << "under AddressSanitizer malloc's counts and resident memory mean nothing (its quarantine "
                    "holds freed blocks); LeakSanitizer checks for leaks there";
#endif
    REQUIRE_X11_TOOLS();
    const fs::path dir = testing::make_test_dir("editor-soak");

    // Xvfb as EditorX11 starts it, on other display numbers (the two may run at once).
    testing::XvfbDisplay xvfb = testing::start_xvfb(dir, 401);
    const std::vector<std::string>& env = xvfb.env;
    const bool started = !xvfb.display.empty();
    ASSERT_TRUE(started) << "Xvfb did not start: " << read_text(dir / "xvfb.log");

    write_presets(dir);
    std::ofstream(dir / "script.txt") << make_script(9);
    const auto start = std::chrono::steady_clock::now();
    Child editor = Child::spawn({PHONGLAB_EXE, "edit", (dir / "v0.json").string(), "--script",
                                 (dir / "script.txt").string(), "--window", "400x300"},
                                with_vblank_off(env), dir / "editor.log", dir);
    const int exit_code = editor.wait_for(180s);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const std::string log = read_text(dir / "editor.log");
    ASSERT_EQ(exit_code, 0) << log;
    EXPECT_EQ(log.find("phonglab edit:"), std::string::npos) << log;

    std::vector<Sample> samples;
    std::string gl_error_lines;
    std::istringstream lines(read_text(dir / "memory.txt"));
    for (std::string line; std::getline(lines, line);) {
        if (line.rfind("gl-error: ", 0) == 0) {
            gl_error_lines += line + '\n';
            continue;
        }
        Sample s;
        std::istringstream words(line);
        std::string k1, k2, k3, k4;
        ASSERT_TRUE(words >> k1 >> s.frame >> k2 >> s.in_use >> k3 >> s.resident >> k4 >> s.gl_errors) << line;
        ASSERT_EQ(k1 + k2 + k3 + k4, "framein_use_kibresident_kibgl_errors") << line;
        samples.push_back(s);
    }
    ASSERT_EQ(samples.size(), std::size_t(kFrames / kBlock)) << read_text(dir / "memory.txt");
    int gl_errors = 0;
    Sample first, second;  // peaks over (kWarmUp, kSplit] and (kSplit, kFrames]
    int first_count = 0, second_count = 0;
    std::ostringstream series;  // every sample, for a failure's message
    for (const Sample& s : samples) {
        series << s.frame << ": " << s.in_use << "/" << s.resident << " KiB\n";
        gl_errors += s.gl_errors;
        if (s.frame <= kWarmUp) continue;
        Sample& peak = s.frame <= kSplit ? first : second;
        (s.frame <= kSplit ? first_count : second_count) += 1;
        peak.in_use = std::max(peak.in_use, s.in_use);
        peak.resident = std::max(peak.resident, s.resident);
    }
    EXPECT_EQ(gl_errors, 0) << gl_error_lines;
    EXPECT_EQ(samples.back().frame, kFrames);
    EXPECT_EQ(first_count, (kSplit - kWarmUp) / kBlock);
    EXPECT_EQ(second_count, (kFrames - kSplit) / kBlock);
    std::cout << "[editor-soak] " << kFrames << " frames in " << seconds << " s; peaks over frames " << kWarmUp
              << "-" << kSplit << " and " << kSplit << "-" << kFrames << ": in use " << first.in_use << " and "
              << second.in_use << " KiB (growth " << second.in_use - first.in_use << "), resident "
              << first.resident << " and " << second.resident << " KiB (growth "
              << second.resident - first.resident << "); at frame " << samples.front().frame << ": in use "
              << samples.front().in_use << ", resident " << samples.front().resident << " KiB; GL errors "
              << gl_errors << std::endl;
    ASSERT_GT(first.in_use, 0);
    ASSERT_GT(first.resident, 0);
    EXPECT_LE(second.in_use - first.in_use, kMaxInUseGrowthKiB) << "frame: in use/resident\n" << series.str();
    EXPECT_LE(second.resident - first.resident, kMaxResidentGrowthKiB) << "frame: in use/resident\n" << series.str();
    if (!::testing::Test::HasFailure()) fs::remove_all(dir);
}

}  // namespace
}  // namespace phonglab

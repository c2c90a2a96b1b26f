// The editor end to end, in a real window under Xvfb, driven by real X input events (xdotool):
// open a preset, screenshot (F12), drag the s_d intensity slider, screenshot again, check the
// lit region got brighter, quit with Ctrl+Q, answer the unsaved-changes question with D
// (discard) and check the process exits 0. Also: the editor's screenshot is the very picture
// `phonglab render` writes, and `phonglab edit` with no display says so.
//
// Needs Xvfb and xdotool (scripts/install-deps.sh installs them). Without them the tests skip
// with a message, except under CI (CI=true), where they fail.
#include "core/imaging/png_io.hpp"
#include "tests/support/images.hpp"
#include "tests/support/temp_dir.hpp"
#include "tests/support/x11_child.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>

#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>
#include <utility>

#include <fcntl.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace phonglab {
namespace {

namespace fs = std::filesystem;
using testing::must_read_png;
using namespace std::chrono_literals;
using testing::Child;
using testing::on_path;
using testing::read_text;
using testing::wait_until;

class EditorX11 : public ::testing::Test {
protected:
    void SetUp() override {
        REQUIRE_X11_TOOLS();
        dir_ = testing::make_test_dir("editor-x11");
        testing::XvfbDisplay x = testing::start_xvfb(dir_);
        xvfb_ = std::move(x.server);
        display_ = x.display;
        env_ = std::move(x.env);
        ASSERT_FALSE(display_.empty()) << "Xvfb did not start: " << read_text(dir_ / "xvfb.log");
    }
    void TearDown() override {
        if (!HasFailure() && !dir_.empty()) fs::remove_all(dir_);
    }

    int xdotool(const std::vector<std::string>& args) {
        std::vector<std::string> argv{"xdotool"};
        argv.insert(argv.end(), args.begin(), args.end());
        Child c = Child::spawn(argv, env_, dir_ / "xdotool.log", dir_);
        return c.wait_for(10s);
    }

    // The item log the editor writes with --widget-rects: name -> centre.
    std::optional<std::pair<int, int>> widget(const std::string& name) {
        std::istringstream in(read_text(dir_ / "rects.txt"));
        std::string line;
        while (std::getline(in, line)) {
            std::istringstream words(line);
            std::string key;
            float x0, y0, x1, y1;
            // Names may contain spaces: the four numbers are the last words.
            const auto last = line.rfind(' ', line.rfind(' ', line.rfind(' ', line.rfind(' ') - 1) - 1) - 1);
            key = line.substr(0, last);
            std::istringstream numbers(line.substr(last));
            if (key == name && (numbers >> x0 >> y0 >> x1 >> y1)) {
                return std::pair{int((x0 + x1) / 2), int((y0 + y1) / 2)};
            }
        }
        return std::nullopt;
    }
    // The widget's centre once the layout has settled: the same in three reads 150 ms apart (on a
    // loaded machine the first frames' layout can still move before the window's last resize).
    std::optional<std::pair<int, int>> settled_widget(const std::string& name) {
        std::optional<std::pair<int, int>> last;
        int same = 0;
        for (int tries = 0; tries < 130 && same < 2; ++tries) {
            std::this_thread::sleep_for(std::chrono::milliseconds(150));
            const auto now = widget(name);
            same = now && now == last ? same + 1 : 0;
            last = now;
        }
        return last;
    }

    fs::path dir_;
    std::string display_;
    std::vector<std::string> env_;
    Child xvfb_;
};

// Mean of the pixels that are not background (the shape), over RGB.
double shape_mean(const Image& image) {
    const std::uint8_t* bg = image.at(0, 0);
    double sum = 0;
    std::size_t count = 0;
    for (int y = 0; y < image.height; ++y) {
        for (int x = 0; x < image.width; ++x) {
            const std::uint8_t* p = image.at(x, y);
            if (p[0] == bg[0] && p[1] == bg[1] && p[2] == bg[2]) continue;
            sum += p[0] + p[1] + p[2];
            ++count;
        }
    }
    return count ? sum / (3.0 * double(count)) : 0.0;
}

TEST_F(EditorX11, SliderDragThroughRealXEventsBrightensThePreview) {
    const fs::path preset = fs::path(PHONGLAB_SOURCE_DIR) / "presets/library/default.json";
    Child editor = Child::spawn({PHONGLAB_EXE, "edit", preset.string(), "--widget-rects",
                                 (dir_ / "rects.txt").string(), "--window", "1280x800"},
                                env_, dir_ / "editor.log", dir_);
    ASSERT_TRUE(wait_until([&] { return widget("Light/s_d diffuse/intensity").has_value(); }, 20s))
        << "the editor never drew its light panel:\n" << read_text(dir_ / "editor.log");
    ASSERT_EQ(xdotool({"search", "--sync", "--name", "phonglab"}), 0);

    const fs::path shot = dir_ / "phonglab-screenshot.png";
    // Focus and F12: the first screenshot.
    const auto [px, py] = *widget("Preview/preview");
    ASSERT_EQ(xdotool({"mousemove", std::to_string(px), std::to_string(py)}), 0);
    ASSERT_EQ(xdotool({"key", "F12"}), 0);
    ASSERT_TRUE(wait_until([&] { return fs::exists(shot); }, 10s)) << read_text(dir_ / "editor.log");
    const Image before = must_read_png(shot);
    fs::remove(shot);

    // The same picture `phonglab render` writes for the same preset, size, camera and quality
    // (the editor's first view is anti-aliased).
    Child render = Child::spawn({PHONGLAB_EXE, "render", preset.string(), "--msaa", "4", "-o", (dir_ / "render.png").string()},
                                env_, dir_ / "render.log", dir_);
    ASSERT_EQ(render.wait_for(30s), 0) << read_text(dir_ / "render.log");
    EXPECT_EQ(must_read_png(dir_ / "render.png"), before) << "editor screenshot differs from render";

    // Lower s_d first is impossible from 1.0 to the left edge?  No: drag the intensity slider of
    // s_d to the right, from x1.0 towards x4: the diffuse term grows.
    const auto [ix, iy] = *widget("Light/s_d diffuse/intensity");
    ASSERT_EQ(xdotool({"mousemove", std::to_string(ix), std::to_string(iy)}), 0);
    ASSERT_EQ(xdotool({"mousedown", "1"}), 0);
    for (int step = 1; step <= 5; ++step) {
        ASSERT_EQ(xdotool({"mousemove", std::to_string(ix + 12 * step), std::to_string(iy)}), 0);
    }
    ASSERT_EQ(xdotool({"mouseup", "1"}), 0);
    ASSERT_EQ(xdotool({"mousemove", std::to_string(px), std::to_string(py)}), 0);
    ASSERT_EQ(xdotool({"key", "F12"}), 0);
    ASSERT_TRUE(wait_until([&] { return fs::exists(shot); }, 10s)) << read_text(dir_ / "editor.log");
    const Image after = must_read_png(shot);
    EXPECT_GT(shape_mean(after), shape_mean(before) + 5.0)
        << "raising s_d must brighten the lit shape: before " << shape_mean(before) << ", after "
        << shape_mean(after);

    // Quit: the scene is dirty, so the editor asks; D discards, the process exits 0.
    ASSERT_EQ(xdotool({"key", "ctrl+q"}), 0);
    EXPECT_EQ(editor.wait_for(1500ms), -1) << "quit without asking about unsaved changes";
    ASSERT_TRUE(wait_until([&] { return widget("Unsaved changes/discard").has_value(); }, 10s));
    ASSERT_EQ(xdotool({"key", "d"}), 0);
    EXPECT_EQ(editor.wait_for(15s), 0) << read_text(dir_ / "editor.log");
    // Window size and the panels' splits persist in the user's config folder.
    const std::string settings = read_text(dir_ / "config/phonglab/window.json");
    EXPECT_NE(settings.find("\"layout\""), std::string::npos) << settings;
}

// Typing fast loses nothing: a value typed into a field with every key pressed and released
// within a millisecond, then Enter, and F12, all land (Dear ImGui 1.86 alone samples keys once a
// frame and drops such taps; window_input.hpp feeds them a frame at a time).
TEST_F(EditorX11, KeysTappedFasterThanFramesAllLand) {
    const fs::path preset = fs::path(PHONGLAB_SOURCE_DIR) / "presets/library/default.json";
    Child editor = Child::spawn({PHONGLAB_EXE, "edit", preset.string(), "--widget-rects", (dir_ / "rects.txt").string(),
                                 "--window", "1280x800"},
                                env_, dir_ / "editor.log", dir_);
    ASSERT_TRUE(wait_until([&] { return widget("Material/sh exact").has_value(); }, 20s)) << read_text(dir_ / "editor.log");
    ASSERT_EQ(xdotool({"search", "--sync", "--name", "phonglab"}), 0);
    const auto [fx, fy] = *widget("Material/sh exact");
    ASSERT_EQ(xdotool({"mousemove", std::to_string(fx), std::to_string(fy), "click", "1"}), 0);
    ASSERT_EQ(xdotool({"key", "--delay", "1", "ctrl+a", "BackSpace", "7", "7", "period", "5", "Return"}), 0);
    const auto [px, py] = *widget("Preview/preview");
    ASSERT_EQ(xdotool({"mousemove", std::to_string(px), std::to_string(py), "key", "--delay", "1", "F12"}), 0);
    const fs::path shot = dir_ / "phonglab-screenshot.png";
    ASSERT_TRUE(wait_until([&] { return fs::exists(shot); }, 10s)) << "F12 was lost:\n" << read_text(dir_ / "editor.log");
    PngText text;
    ASSERT_TRUE(read_png(shot, &text).ok());
    EXPECT_NE(text["phonglab.preset"].find("\"shininess\": 77.5"), std::string::npos) << text["phonglab.preset"];
    // F12 again: a file of its own beside the first, which stays as it was.
    const std::string first = read_text(shot);
    ASSERT_EQ(xdotool({"key", "F12"}), 0);
    ASSERT_TRUE(wait_until([&] { return fs::exists(dir_ / "phonglab-screenshot-2.png"); }, 10s))
        << "the second F12 wrote no phonglab-screenshot-2.png:\n" << read_text(dir_ / "editor.log");
    EXPECT_EQ(read_text(shot), first) << "F12 replaced the earlier screenshot";
    ASSERT_EQ(xdotool({"key", "ctrl+q"}), 0);
    ASSERT_TRUE(wait_until([&] { return widget("Unsaved changes/discard").has_value(); }, 10s));
    ASSERT_EQ(xdotool({"key", "d"}), 0);
    EXPECT_EQ(editor.wait_for(15s), 0) << read_text(dir_ / "editor.log");
}

TEST_F(EditorX11, ScriptEditsSavesAndUndoes) {
    std::ofstream(dir_ / "script.txt") << "# a demo script\n"
                                          "set material.shininess 64\n"
                                          "set light.diffuse 2 1 0.5\n"
                                          "wait 2\n"
                                          "undo\n"
                                          "save " << (dir_ / "saved.json").string() << "\n"
                                          "wait 2\n"
                                          "quit\n";
    Child editor = Child::spawn({PHONGLAB_EXE, "edit", "--script", (dir_ / "script.txt").string()},
                                env_, dir_ / "editor.log", dir_);
    // Saved, so quit does not ask: the editor exits by itself.
    ASSERT_EQ(editor.wait_for(30s), 0) << read_text(dir_ / "editor.log");
    const std::string saved = read_text(dir_ / "saved.json");
    EXPECT_NE(saved.find("\"shininess\": 64"), std::string::npos) << saved;
    // Each script line runs in its own frame, so each set is its own undo step: undo took back
    // only the light change.
    EXPECT_EQ(saved.find("\"diffuse\": [2, 1, 0.5]"), std::string::npos) << saved;
}

TEST_F(EditorX11, AnObjFileShowsInThePreviewAsRenderDrawsIt) {
    const fs::path obj = fs::path(PHONGLAB_SOURCE_DIR) / "tests/core/geometry/fixtures/tetrahedron.obj";
    std::ofstream(dir_ / "script.txt") << "obj " << obj.string() << "\nwait 2\nscreenshot shot.png 64x64\nwait 2\nquit\n";
    Child editor = Child::spawn({PHONGLAB_EXE, "edit", "--script", (dir_ / "script.txt").string()},
                                env_, dir_ / "editor.log", dir_);
    ASSERT_EQ(editor.wait_for(30s), 0) << read_text(dir_ / "editor.log");
    Child render = Child::spawn({PHONGLAB_EXE, "render", (fs::path(PHONGLAB_SOURCE_DIR) / "presets/library/default.json").string(),
                                 "--obj", obj.string(), "--size", "64x64", "--msaa", "4", "-o", "render.png"},
                                env_, dir_ / "render.log", dir_);
    ASSERT_EQ(render.wait_for(30s), 0) << read_text(dir_ / "render.log");
    EXPECT_EQ(must_read_png(dir_ / "shot.png"), must_read_png(dir_ / "render.png"));
}

// The lines of a file, each with its end.
std::vector<std::string> lines_of(const std::string& text) {
    std::vector<std::string> lines;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    return lines;
}

// An OBJ's own materials edited in place, as an artist does it: load a two-material OBJ, click
// the second material on the model in the preview, drag the shininess slider, Ctrl+S. The MTL
// changes in that material's Ns line alone; every other byte (CRLF, comments, tabs) stays.
TEST_F(EditorX11, AClickOnAMaterialOfTheModelADragAndSaveChangeThatMaterialInItsMtlOnly) {
    const fs::path fixtures = fs::path(PHONGLAB_SOURCE_DIR) / "tests/app/editor/fixtures";
    fs::copy_file(fixtures / "two_materials.obj", dir_ / "two_materials.obj");
    fs::copy_file(fixtures / "two_materials.mtl", dir_ / "two_materials.mtl");
    const std::string before = read_text(dir_ / "two_materials.mtl");
    std::ofstream(dir_ / "script.txt") << "obj " << (dir_ / "two_materials.obj").string() << "\nwait 3\n";
    Child editor = Child::spawn({PHONGLAB_EXE, "edit", "--script", (dir_ / "script.txt").string(), "--widget-rects",
                                 (dir_ / "rects.txt").string(), "--window", "1280x800"},
                                env_, dir_ / "editor.log", dir_);
    ASSERT_TRUE(wait_until([&] { return widget("Material/material right").has_value(); }, 20s))
        << "the model's materials were never listed:\n" << read_text(dir_ / "editor.log");
    ASSERT_EQ(xdotool({"search", "--sync", "--name", "phonglab"}), 0);

    // The right half of the quad: the picture's centre, a fifth of its smaller side to the right.
    const std::string rects = read_text(dir_ / "rects.txt");
    ASSERT_NE(rects.find("Preview/preview "), std::string::npos);
    std::istringstream rect(rects.substr(rects.find("Preview/preview ") + 16));
    float x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    ASSERT_TRUE(rect >> x0 >> y0 >> x1 >> y1);
    const int cx = int((x0 + x1) / 2 + std::min(x1 - x0, y1 - y0) / 5), cy = int((y0 + y1) / 2);
    ASSERT_EQ(xdotool({"mousemove", std::to_string(cx), std::to_string(cy), "click", "1"}), 0);
    // The editor takes the events in order: the pick comes before the drag. Had it picked
    // nothing, the drag would edit the current material and the MTL would not change.
    const auto [sx, sy] = *widget("Material/sh shininess");
    ASSERT_EQ(xdotool({"mousemove", std::to_string(sx), std::to_string(sy)}), 0);
    ASSERT_EQ(xdotool({"mousedown", "1"}), 0);
    for (int step = 1; step <= 5; ++step) {
        ASSERT_EQ(xdotool({"mousemove", std::to_string(sx + 10 * step), std::to_string(sy)}), 0);
    }
    ASSERT_EQ(xdotool({"mouseup", "1"}), 0);
    ASSERT_EQ(xdotool({"key", "ctrl+s"}), 0);
    ASSERT_TRUE(wait_until([&] { return read_text(dir_ / "two_materials.mtl") != before; }, 10s))
        << "Ctrl+S did not write the MTL:\n" << read_text(dir_ / "editor.log");

    const std::vector<std::string> old_lines = lines_of(before), new_lines = lines_of(read_text(dir_ / "two_materials.mtl"));
    ASSERT_EQ(new_lines.size(), old_lines.size());
    for (std::size_t i = 0; i < old_lines.size(); ++i) {
        if (old_lines[i] == "\tNs 20\r" && i > 8) {  // right's Ns (left's is line 6)
            EXPECT_NE(new_lines[i], old_lines[i]);
            EXPECT_TRUE(new_lines[i].starts_with("\tNs ") && new_lines[i].ends_with("\r")) << new_lines[i];
        } else {
            EXPECT_EQ(new_lines[i], old_lines[i]) << "line " << i + 1;
        }
    }
    // Saved: Ctrl+Q quits without asking.
    ASSERT_EQ(xdotool({"key", "ctrl+q"}), 0);
    EXPECT_EQ(editor.wait_for(15s), 0) << read_text(dir_ / "editor.log");
}

// A screenshot of an OBJ in materials edited but not saved holds them: `phonglab render SHOT.png`
// draws the same picture, though the MTL on disk still says otherwise.
TEST_F(EditorX11, AScreenshotOfAModelInEditedMaterialsRendersAgainAsItWas) {
    const fs::path fixtures = fs::path(PHONGLAB_SOURCE_DIR) / "tests/app/editor/fixtures";
    fs::copy_file(fixtures / "two_materials.obj", dir_ / "two_materials.obj");
    fs::copy_file(fixtures / "two_materials.mtl", dir_ / "two_materials.mtl");
    std::ofstream(dir_ / "script.txt") << "obj " << (dir_ / "two_materials.obj").string()
                                       << "\nwait 2\nmaterial right\nset material.diffuse 0.1 0.9 0.2\n"
                                          "set material.emissive 0.2 0 0\nwait 2\nscreenshot shot.png 96x64\nwait 2\n"
                                          "materials-to presets\nwait 2\nquit!\n";
    fs::create_directories(dir_ / "presets");
    std::ofstream(dir_ / "presets" / "left.json") << "mine\n";
    Child editor = Child::spawn({PHONGLAB_EXE, "edit", "--script", (dir_ / "script.txt").string()}, env_,
                                dir_ / "editor.log", dir_);
    ASSERT_EQ(editor.wait_for(30s), 0) << read_text(dir_ / "editor.log");
    Child render = Child::spawn({PHONGLAB_EXE, "render", "shot.png", "-o", "again.png"}, env_, dir_ / "render.log", dir_);
    ASSERT_EQ(render.wait_for(30s), 0) << read_text(dir_ / "render.log");
    const Image shot = must_read_png(dir_ / "shot.png");
    EXPECT_EQ(must_read_png(dir_ / "again.png"), shot);
    // And the edit shows: the right half is green, as the MTL's blue is not.
    const std::uint8_t* right = shot.at(3 * shot.width / 4 - 4, shot.height / 2);
    EXPECT_GT(int(right[1]), int(right[2]) + 40) << int(right[0]) << " " << int(right[1]) << " " << int(right[2]);
    EXPECT_EQ(read_text(dir_ / "two_materials.mtl"), read_text(fixtures / "two_materials.mtl"));
    // Save As's folder of presets: one a material, as edited; a file there is never replaced.
    EXPECT_EQ(read_text(dir_ / "presets" / "left.json"), "mine\n");
    EXPECT_NE(read_text(dir_ / "presets" / "left-2.json").find("\"name\": \"left\""), std::string::npos);
    const std::string right_preset = read_text(dir_ / "presets" / "right.json");
    EXPECT_NE(right_preset.find("\"emissive\": [0.2, 0, 0]"), std::string::npos) << right_preset;
}

TEST_F(EditorX11, PinnedAAgainstAChangedBDiffersOnlyWhereTheChangeShows) {
    // Shininess only changes the highlight (upper left, towards the light): the heat map must
    // light up there and stay black on the background and on the far, dark side.
    std::ofstream(dir_ / "script.txt") << "wait 3\npin-a\nset material.shininess 128\ncompare diff\nwait 3\n"
                                          "diff-shot diff.png\nwait 1\nquit!\n";
    Child editor = Child::spawn({PHONGLAB_EXE, "edit", "--script", (dir_ / "script.txt").string(), "--window", "1280x800"},
                                env_, dir_ / "editor.log", dir_);
    ASSERT_EQ(editor.wait_for(30s), 0) << read_text(dir_ / "editor.log");
    const Image diff = must_read_png(dir_ / "diff.png");
    ASSERT_GT(diff.width, 100);
    // The picture is a square-ish preview above the legend; the sphere sits in its middle.
    const int w = diff.width;
    const int h = std::min(diff.height, w);  // stay above the legend
    const auto lit = [&](int x, int y) {
        const std::uint8_t* p = diff.at(x, y);
        return p[0] + p[1] + p[2] > 0;
    };
    EXPECT_FALSE(lit(2, 2)) << "background corner";
    EXPECT_FALSE(lit(w - 3, 2)) << "background corner";
    int upper_left = 0, lower_right = 0;
    for (int y = 0; y < h * 9 / 10; ++y) {
        for (int x = 0; x < w; ++x) {
            if (!lit(x, y)) continue;
            if (x < w / 2 && y < h / 2) ++upper_left;
            if (x > w / 2 && y > h / 2) ++lower_right;
        }
    }
    EXPECT_GT(upper_left, 200) << "the highlight region must differ";
    EXPECT_EQ(lower_right, 0) << "the dark side must not differ";
}

// The diff view's FLIP map: the same change seen perceptually, on magma (background black
// (0, 0, 4) where nothing changed, the highlight lit), a different picture from the |delta| map.
TEST_F(EditorX11, TheDiffViewsFlipMapLightsTheChangeOnMagma) {
    std::ofstream(dir_ / "script.txt") << "wait 3\npin-a\nset material.shininess 128\ncompare diff\nwait 3\n"
                                          "diff-shot abs.png\ndiff-map flip\nwait 3\ndiff-shot flip.png\nwait 1\nquit!\n";
    Child editor = Child::spawn({PHONGLAB_EXE, "edit", "--script", (dir_ / "script.txt").string(), "--window", "1280x800"},
                                env_, dir_ / "editor.log", dir_);
    ASSERT_EQ(editor.wait_for(30s), 0) << read_text(dir_ / "editor.log");
    const Image abs = must_read_png(dir_ / "abs.png");
    const Image flip = must_read_png(dir_ / "flip.png");
    ASSERT_EQ(flip.width, abs.width);
    ASSERT_EQ(flip.height, abs.height);
    EXPECT_NE(flip.pixels, abs.pixels);
    const auto rgb = [&](int x, int y) {
        const std::uint8_t* p = flip.at(x, y);
        return std::array<int, 3>{p[0], p[1], p[2]};
    };
    EXPECT_EQ(rgb(2, 2), (std::array<int, 3>{0, 0, 4})) << "background: FLIP 0";
    const int w = flip.width, h = std::min(flip.height, w);
    int bright = 0;
    for (int y = 0; y < h / 2; ++y) {
        for (int x = 0; x < w / 2; ++x) {
            const auto c = rgb(x, y);
            if (c[0] + c[1] + c[2] > 200) ++bright;
        }
    }
    EXPECT_GT(bright, 100) << "the highlight region must light up";
}

TEST_F(EditorX11, ABuiltInPresetIsNeverSavedOverAndASaveAsNamesItAfterItsFileAndKeepsItsBlocks) {
    const fs::path library = fs::path(PHONGLAB_SOURCE_DIR) / "presets" / "library";
    const std::string before = read_text(library / "black-plastic.json");
    std::ofstream(dir_ / "script.txt") << "open " << (library / "black-plastic.json").string() << "\n"
                                          "wait 2\nset material.shininess 40\nwait 2\n"
                                          "save " << (library / "black-plastic.json").string() << "\n"
                                          "wait 2\nsave mine.json\nwait 2\nquit\n";
    Child editor = Child::spawn({PHONGLAB_EXE, "edit", "--script", (dir_ / "script.txt").string()},
                                env_, dir_ / "editor.log", dir_);
    ASSERT_EQ(editor.wait_for(30s), 0) << read_text(dir_ / "editor.log");
    EXPECT_EQ(read_text(library / "black-plastic.json"), before) << "the built-in preset was written over";
    const std::string mine = read_text(dir_ / "mine.json");
    // Saved under another name, the preset is named after its file: the browser never shows two
    // "black plastic" tiles.
    EXPECT_NE(mine.find("\"name\": \"mine\""), std::string::npos) << mine;
    EXPECT_NE(mine.find("\"shininess\": 40"), std::string::npos) << mine;
    EXPECT_EQ(mine.find("\"view\""), std::string::npos) << "a block the file never had was added:\n" << mine;
}

// Browsing materials keeps the rig, as in a material library: a click on a preset applies its
// material only (one undo step, never a Save/Discard question, although the first click left
// the scene changed), a shift-click brings its lights too. Real clicks and keys (xdotool).
TEST_F(EditorX11, ClickingPresetsAppliesTheirMaterialsAndKeepsAThreeLightRig) {
    std::string rig = read_text(fs::path(PHONGLAB_SOURCE_DIR) / "presets/library/default.json");
    const std::string light = "\"type\": \"directional\"";
    ASSERT_NE(rig.find(light), std::string::npos);
    const std::size_t open = rig.find('{', rig.find("\"lights\""));
    const std::size_t close = rig.find('}', open);
    const std::string one = rig.substr(open, close - open + 1);
    std::string point = one, spot = one;
    point.replace(point.find(light), light.size(), "\"type\": \"point\"");
    spot.replace(spot.find(light), light.size(), "\"type\": \"spot\"");
    rig.replace(open, close - open + 1, one + ", " + point + ", " + spot);
    std::ofstream(dir_ / "rig.json") << rig;
    const auto lights_in = [](const std::string& text) {
        std::size_t count = 0;
        for (std::size_t at = text.find("\"type\""); at != std::string::npos; at = text.find("\"type\"", at + 1)) ++count;
        return count;
    };
    ASSERT_EQ(lights_in(rig), 3u);

    Child editor = Child::spawn({PHONGLAB_EXE, "edit", (dir_ / "rig.json").string(), "--widget-rects",
                                 (dir_ / "rects.txt").string(), "--window", "1280x800"},
                                env_, dir_ / "editor.log", dir_);
    ASSERT_TRUE(wait_until([&] { return widget("Presets/preset chrome").has_value(); }, 20s))
        << "the presets were never drawn:\n" << read_text(dir_ / "editor.log");
    ASSERT_EQ(xdotool({"search", "--sync", "--name", "phonglab"}), 0);
    const auto click = [&](const std::string& name, bool shift) {
        const auto [x, y] = *settled_widget("Presets/preset " + name);
        std::vector<std::string> args{"mousemove", std::to_string(x), std::to_string(y)};
        if (shift) args.insert(args.end(), {"keydown", "shift"});
        args.insert(args.end(), {"click", "1"});
        if (shift) args.insert(args.end(), {"keyup", "shift"});
        return xdotool(args);
    };
    const auto saved_with = [&](const std::string& text) {
        return wait_until([&] { return read_text(dir_ / "rig.json").find(text) != std::string::npos; }, 10s);
    };
    ASSERT_EQ(click("brass", false), 0);
    ASSERT_EQ(click("chrome", false), 0);  // the scene is changed now: still no question
    ASSERT_EQ(xdotool({"key", "ctrl+s"}), 0);
    ASSERT_TRUE(saved_with("\"shininess\": 76.8")) << read_text(dir_ / "rig.json") << read_text(dir_ / "editor.log");
    EXPECT_EQ(lights_in(read_text(dir_ / "rig.json")), 3u) << read_text(dir_ / "rig.json");
    // One undo step per click: back to brass's material.
    ASSERT_EQ(xdotool({"key", "ctrl+z", "ctrl+s"}), 0);
    ASSERT_TRUE(saved_with("\"shininess\": 27.89")) << read_text(dir_ / "rig.json");
    EXPECT_EQ(lights_in(read_text(dir_ / "rig.json")), 3u);
    // Shift: the preset's own light too.
    ASSERT_EQ(click("gold", true), 0);
    ASSERT_EQ(xdotool({"key", "ctrl+s"}), 0);
    ASSERT_TRUE(saved_with("\"shininess\": 51.2")) << read_text(dir_ / "rig.json");
    EXPECT_EQ(lights_in(read_text(dir_ / "rig.json")), 1u) << read_text(dir_ / "rig.json");
    ASSERT_EQ(xdotool({"key", "ctrl+q"}), 0);
    EXPECT_EQ(editor.wait_for(20s), 0) << read_text(dir_ / "editor.log");
}

// The light rig the gizmo tests drag: a directional, a point and a spot light, each handle in
// the default camera's picture.
const char* const kHandleRig = R"({"format": "phonglab.preset", "version": 1, "name": "rig",
  "material": {"ambient": [0.8, 0.3, 0.2], "diffuse": [0.8, 0.3, 0.2], "specular": [0.5, 0.5, 0.5],
               "emissive": [0, 0, 0], "shininess": 32},
  "lights": [
    {"type": "directional", "direction": [-1, 1, 1], "position": [2, 2, 2], "ambient": [0, 0, 0], "diffuse": [0.5, 0.5, 0.5], "specular": [0.5, 0.5, 0.5], "attenuation": [1, 0, 0], "inner_deg": 15, "outer_deg": 25},
    {"type": "point", "direction": [-1, 1, 1], "position": [0.5, 0.4, 1.0], "ambient": [0, 0, 0], "diffuse": [0.5, 0.5, 0.5], "specular": [0.5, 0.5, 0.5], "attenuation": [1, 0, 0], "inner_deg": 15, "outer_deg": 25},
    {"type": "spot", "direction": [-0.5, 0.3, 1.2], "position": [-0.5, 0.3, 1.2], "ambient": [0, 0, 0], "diffuse": [0.5, 0.5, 0.5], "specular": [0.5, 0.5, 0.5], "attenuation": [1, 0, 0], "inner_deg": 15, "outer_deg": 25}]})";

TEST_F(EditorX11, DraggingAHandleMovesItsLightAndAResizeKeepsEveryPanelOnScreen) {
    std::ofstream(dir_ / "rig.json") << kHandleRig;
    Child editor = Child::spawn({PHONGLAB_EXE, "edit", (dir_ / "rig.json").string(), "--widget-rects",
                                 (dir_ / "rects.txt").string(), "--window", "1280x800"},
                                env_, dir_ / "editor.log", dir_);
    ASSERT_TRUE(wait_until([&] { return widget("Preview/light 2 position").has_value(); }, 20s))
        << "the point light's handle was never drawn:\n" << read_text(dir_ / "editor.log");
    ASSERT_EQ(xdotool({"search", "--sync", "--name", "phonglab"}), 0);
    // Where the handle is once the preview has its size (the first frames draw it smaller).
    std::optional<std::pair<int, int>> handle;
    ASSERT_TRUE(wait_until([&] {
        const auto before = widget("Preview/light 2 position");
        std::this_thread::sleep_for(300ms);
        handle = widget("Preview/light 2 position");
        return before == handle;
    }, 10s));
    const int x = handle->first, y = handle->second;  // (clang 14 captures no structured binding)
    // Pressed, dragged and released with no delay between the events: the input queue keeps
    // the press, each move and the release apart.
    std::vector<std::string> drag{"mousemove", std::to_string(x), std::to_string(y), "mousedown", "1"};
    for (int dx = 15; dx <= 90; dx += 15) drag.insert(drag.end(), {"mousemove", std::to_string(x + dx), std::to_string(y)});
    drag.insert(drag.end(), {"mouseup", "1"});
    ASSERT_EQ(xdotool(drag), 0);
    ASSERT_TRUE(wait_until([&] { return widget("Preview/light 2 position").value_or(std::pair{x, y}).first > x + 80; }, 10s))
        << "the handle did not follow the pointer";
    ASSERT_EQ(xdotool({"key", "ctrl+s"}), 0);
    // Saved over rig.json: the point light's position changed.
    const auto saved_rig = [&] { return nlohmann::json::parse(read_text(dir_ / "rig.json"), nullptr, false); };
    const auto moved = [&] {
        const nlohmann::json j = saved_rig();
        return j.is_object() && j.at("lights").at(1).at("position").at(0).get<double>() != 0.5;
    };
    ASSERT_TRUE(wait_until(moved, 10s)) << read_text(dir_ / "rig.json");
    const nlohmann::json saved = saved_rig();
    const auto& position = saved.at("lights").at(1).at("position");
    EXPECT_GT(position.at(0).get<double>(), 0.7) << saved.dump();  // to the right of 0.5
    EXPECT_NEAR(position.at(1).get<double>(), 0.4, 0.01) << saved.dump();
    EXPECT_NEAR(position.at(2).get<double>(), 1.0, 0.01) << saved.dump();

    // A smaller window: every panel inside it.
    ASSERT_EQ(xdotool({"search", "--name", "phonglab", "windowsize", "1024", "640"}), 0);
    const auto panels_inside = [&](float w, float h) {
        std::istringstream in(read_text(dir_ / "rects.txt"));
        std::string line;
        int panels = 0;
        while (std::getline(in, line)) {
            const auto at = line.find("/panel ");
            if (at == std::string::npos) continue;
            std::istringstream numbers(line.substr(at + 7));
            float x0, y0, x1, y1;
            if (!(numbers >> x0 >> y0 >> x1 >> y1) || x0 < 0 || y0 < 0 || x1 > w || y1 > h) return false;
            ++panels;
        }
        return panels == 6;
    };
    EXPECT_TRUE(wait_until([&] { return panels_inside(1024, 640); }, 10s)) << read_text(dir_ / "rects.txt");
    ASSERT_EQ(xdotool({"key", "ctrl+q"}), 0);
    EXPECT_EQ(editor.wait_for(20s), 0) << read_text(dir_ / "editor.log");
}

TEST_F(EditorX11, DroppedFilesOpenAsTheirKindSays) {
    std::ofstream(dir_ / "rig.json") << kHandleRig;
    // A picture with no phonglab metadata: a texture.
    Image wood(4, 4);
    for (int i = 0; i < 4 * 4 * 4; ++i) wood.pixels[std::size_t(i)] = std::uint8_t(40 * (i % 5));
    ASSERT_TRUE(write_png(dir_ / "wood.png", wood));
    std::ofstream(dir_ / "script.txt") << "drop rig.json\nwait 3\ndrop wood.png notes.txt\nwait 3\nsave out.json\n"
                                          "wait 2\nquit!\n";
    Child editor = Child::spawn({PHONGLAB_EXE, "edit", "--script", (dir_ / "script.txt").string()}, env_,
                                dir_ / "editor.log", dir_);
    ASSERT_EQ(editor.wait_for(30s), 0) << read_text(dir_ / "editor.log");
    const nlohmann::json out = nlohmann::json::parse(read_text(dir_ / "out.json"));
    EXPECT_EQ(out.at("lights").size(), 3u) << "the dropped preset was not opened: " << out.dump();
    const std::string texture = out.at("material").value("diffuse_texture", std::string());
    EXPECT_NE(texture.find("wood.png"), std::string::npos) << out.dump();
}

// A pinned A is drawn on B's shape and model transform: after pinning, a change to the model's
// scale alone leaves the two halves of side by side the same picture (captions aside).
TEST_F(EditorX11, APinnedAFollowsBsShapeUnlessItKeepsItsOwn) {
    std::ofstream(dir_ / "script.txt") << "wait 3\npin-a\nset view.model.scale 1.3 0.8 1\ncompare side-by-side\n"
                                          "wait 4\nwindow-shot ab.png\nwait 1\nquit!\n";
    Child editor = Child::spawn({PHONGLAB_EXE, "edit", "--script", (dir_ / "script.txt").string(), "--widget-rects",
                                 (dir_ / "rects.txt").string(), "--window", "1280x800"},
                                env_, dir_ / "editor.log", dir_);
    ASSERT_EQ(editor.wait_for(30s), 0) << read_text(dir_ / "editor.log");
    const Image shot = must_read_png(dir_ / "ab.png");
    std::istringstream in(read_text(dir_ / "rects.txt"));
    std::string line;
    float x0 = -1, y0 = 0, x1 = 0, y1 = 0;
    while (std::getline(in, line)) {
        if (line.rfind("Preview/preview ", 0) == 0) std::istringstream(line.substr(16)) >> x0 >> y0 >> x1 >> y1;
    }
    ASSERT_GE(x0, 0) << read_text(dir_ / "rects.txt");
    const int half = int(x1 - x0) / 2;
    int differing = 0, shape = 0;
    // The panel's border covers the picture's first and last column.
    for (int y = int(y0) + 30; y < int(y1) - 1; ++y) {
        for (int x = 1; x < half - 1; ++x) {
            const std::uint8_t* a = shot.at(int(x0) + x, y);
            const std::uint8_t* b = shot.at(int(x0) + half + x, y);
            if (a[0] != b[0] || a[1] != b[1] || a[2] != b[2]) ++differing;
            if (a[0] > 60) ++shape;
        }
    }
    EXPECT_GT(shape, 2000) << "no model in A's half";
    EXPECT_EQ(differing, 0) << "A was not drawn on B's shape";
}

// The presets' thumbnails are drawn under the editor's lights: a blue light turns brass blue.
TEST_F(EditorX11, ThumbnailsAreDrawnUnderTheCurrentLights) {
    std::ofstream(dir_ / "script.txt") << "wait 20\nwindow-shot white.png\nset light.diffuse 0.1 0.3 1\n"
                                          "set light.specular 0.1 0.3 1\nwait 30\nwindow-shot blue.png\nquit!\n";
    Child editor = Child::spawn({PHONGLAB_EXE, "edit", "--script", (dir_ / "script.txt").string(), "--widget-rects",
                                 (dir_ / "rects.txt").string(), "--window", "1280x800"},
                                env_, dir_ / "editor.log", dir_);
    ASSERT_EQ(editor.wait_for(30s), 0) << read_text(dir_ / "editor.log");
    const auto tile = widget("Presets/preset brass");
    ASSERT_TRUE(tile.has_value()) << read_text(dir_ / "rects.txt");
    // Blue over red across the tile's middle.
    const auto blueness = [&](const Image& shot) {
        double red = 0, blue = 0;
        for (int y = tile->second - 20; y <= tile->second + 20; ++y) {
            for (int x = tile->first - 20; x <= tile->first + 20; ++x) {
                red += shot.at(x, y)[0];
                blue += shot.at(x, y)[2];
            }
        }
        return blue / std::max(1.0, red);
    };
    const double white = blueness(must_read_png(dir_ / "white.png"));
    const double blue = blueness(must_read_png(dir_ / "blue.png"));
    EXPECT_LT(white, 0.6) << "brass under white light is yellow";
    EXPECT_GT(blue, 2.0 * white) << "brass's thumbnail did not follow the light: " << white << " -> " << blue;
}

TEST_F(EditorX11, AFailedOpenLeavesTheEditedStateAsItWas) {
    std::ofstream(dir_ / "broken.json") << "{\"format\": \"phonglab.preset\", \"version\": 1, \"material\": 3}";
    std::ofstream(dir_ / "script.txt") << "set material.shininess 50\nwait 2\nopen broken.json\nwait 1\n"
                                          "compare b\nwait 2\nsave kept.json\nwait 2\nquit\n";
    Child editor = Child::spawn({PHONGLAB_EXE, "edit", "--script", (dir_ / "script.txt").string()},
                                env_, dir_ / "editor.log", dir_);
    ASSERT_EQ(editor.wait_for(30s), 0) << read_text(dir_ / "editor.log");
    const std::string kept = read_text(dir_ / "kept.json");
    EXPECT_NE(kept.find("\"shininess\": 50"), std::string::npos) << kept;
    // Still the default preset's material: the broken file replaced nothing.
    EXPECT_NE(kept.find("\"diffuse\": [0.8, 0.3, 0.2]"), std::string::npos) << kept;
}

// A shader variant that does not compile (the test hook of app/fault_injection.hpp breaks every
// program with an emissive term): the editor says why once, on stderr with the driver's log and
// the source line, keeps the preview's last picture, and goes on working when the edit is undone.
TEST_F(EditorX11, AShaderThatDoesNotCompileKeepsThePreviewAndTheEditorRunning) {
    std::vector<std::string> env = env_;
    env.push_back("PHONGLAB_BREAK_SHADER=#define TERM_EMISSIVE");
    std::ofstream(dir_ / "script.txt") << "wait 3\npin-a\nwait 1\ncompare diff\nwait 3\ndiff-shot same.png\n"
                                          "set material.emissive 0.3 0.2 0\nwait 4\ndiff-shot broken.png\n"
                                          "set material.emissive 0 0 0\nset material.shininess 128\nwait 4\n"
                                          "diff-shot mended.png\nsave kept.json\nwait 2\nquit\n";
    Child editor = Child::spawn({PHONGLAB_EXE, "edit", "--script", (dir_ / "script.txt").string()}, env,
                                dir_ / "editor.log", dir_);
    ASSERT_EQ(editor.wait_for(30s), 0) << read_text(dir_ / "editor.log");
    const std::string log = read_text(dir_ / "editor.log");
    const std::string failed = "].frag: compilation failed\n";
    ASSERT_NE(log.find(failed), std::string::npos) << log;
    EXPECT_EQ(log.find(failed), log.rfind(failed)) << "reported more than once:\n" << log;
    EXPECT_NE(log.find(" | float phonglab_injected_fault = not_declared_on_purpose;"), std::string::npos) << log;
    // The diff of B against A pinned before the edit: the same while the variant was broken (B
    // kept its picture), another once the emissive term was gone and shininess moved.
    const Image same = must_read_png(dir_ / "same.png");
    EXPECT_TRUE(must_read_png(dir_ / "broken.png") == same) << "the preview changed while its program did not build";
    EXPECT_FALSE(must_read_png(dir_ / "mended.png") == same) << "the preview stopped following edits";
    EXPECT_NE(read_text(dir_ / "kept.json").find("\"shininess\": 128"), std::string::npos);
}

// A texture file that does not load (corrupt): the editor goes on, draws the plain colour, and
// keeps the scene as the preset gave it (the texture's name included), so a save loses nothing.
TEST_F(EditorX11, ACorruptTextureLeavesThePlainColourAndTheSceneAsItWas) {
    std::ofstream(dir_ / "corrupt.png") << "\x89PNG\r\n\x1a\n but nothing after the signature";
    std::string textured = read_text(fs::path(PHONGLAB_SOURCE_DIR) / "presets/library/default.json");
    const std::string anchor = "\"shininess\": 32";
    ASSERT_NE(textured.find(anchor), std::string::npos);
    textured.replace(textured.find(anchor), anchor.size(), anchor + ", \"diffuse_texture\": \"corrupt.png\"");
    std::ofstream(dir_ / "textured.json") << textured;
    std::ofstream(dir_ / "script.txt") << "open textured.json\nwait 3\nscreenshot shot.png 96x96\nwait 2\n"
                                          "save kept.json\nwait 2\nquit\n";
    Child editor = Child::spawn({PHONGLAB_EXE, "edit", "--script", (dir_ / "script.txt").string()}, env_,
                                dir_ / "editor.log", dir_);
    ASSERT_EQ(editor.wait_for(30s), 0) << read_text(dir_ / "editor.log");
    // The plain colour: what `render` draws of the preset without a texture.
    Child render = Child::spawn({PHONGLAB_EXE, "render", (fs::path(PHONGLAB_SOURCE_DIR) / "presets/library/default.json").string(),
                                 "--size", "96x96", "--msaa", "4", "-o", (dir_ / "plain.png").string()},
                                env_, dir_ / "render.log", dir_);
    ASSERT_EQ(render.wait_for(30s), 0) << read_text(dir_ / "render.log");
    EXPECT_TRUE(must_read_png(dir_ / "shot.png") == must_read_png(dir_ / "plain.png"));
    EXPECT_NE(read_text(dir_ / "kept.json").find("\"diffuse_texture\": \"corrupt.png\""), std::string::npos)
        << read_text(dir_ / "kept.json");
    // The command line refuses it outright.
    Child refused = Child::spawn({PHONGLAB_EXE, "render", (dir_ / "textured.json").string(), "-o", (dir_ / "no.png").string()},
                                 env_, dir_ / "refused.log", dir_);
    EXPECT_EQ(refused.wait_for(30s), 2);
    EXPECT_NE(read_text(dir_ / "refused.log").find("corrupt.png: not an image stb_image can read"), std::string::npos)
        << read_text(dir_ / "refused.log");
    EXPECT_FALSE(fs::exists(dir_ / "no.png"));
}

TEST_F(EditorX11, ThePictureDiffFollowsEditsMadeInAnotherMode) {
    std::ofstream(dir_ / "script.txt") << "wait 2\nscreenshot a.png 200x150\nwait 2\nload-a a.png\nwait 1\n"
                                          "compare diff\nset material.diffuse 0.5 0.5 0.5\nwait 3\ndiff-shot d1.png\n"
                                          "compare split\nset material.diffuse 0.1 0.1 0.1\nwait 3\n"
                                          "compare diff\nwait 3\ndiff-shot d2.png\nquit!\n";
    Child editor = Child::spawn({PHONGLAB_EXE, "edit", "--script", (dir_ / "script.txt").string()},
                                env_, dir_ / "editor.log", dir_);
    ASSERT_EQ(editor.wait_for(30s), 0) << read_text(dir_ / "editor.log");
    EXPECT_FALSE(must_read_png(dir_ / "d1.png") == must_read_png(dir_ / "d2.png")) << "the diff went stale";
}

TEST_F(EditorX11, ScriptNumbersAreCheckedBeforeTheWindowOpens) {
    for (const char* line : {"wait 99999999999", "wait 2.5", "terms 1 1 1 x", "time-preview 0"}) {
        std::ofstream(dir_ / "bad.txt") << line << "\n";
        Child editor = Child::spawn({PHONGLAB_EXE, "edit", "--script", (dir_ / "bad.txt").string()},
                                    env_, dir_ / "editor.log", dir_);
        EXPECT_EQ(editor.wait_for(20s), 2) << line << ": " << read_text(dir_ / "editor.log");
        EXPECT_NE(read_text(dir_ / "editor.log").find("bad.txt:1: usage:"), std::string::npos) << read_text(dir_ / "editor.log");
    }
}

TEST_F(EditorX11, MeasureAccuracyComparesThePreviewWithTheTruth) {
    std::ofstream(dir_ / "script.txt") << "wait 3\nmeasure-accuracy\nwait 2\nset view.tessellation 1\nwait 2\n"
                                          "measure-accuracy\nwait 2\nquit!\n";
    Child editor = Child::spawn({PHONGLAB_EXE, "edit", "--script", (dir_ / "script.txt").string()},
                                env_, dir_ / "editor.log", dir_);
    ASSERT_EQ(editor.wait_for(60s), 0) << read_text(dir_ / "editor.log");
    // Two lines, "... interior max M, mean X; ...": level 4 is close to the truth, level 1 far.
    std::istringstream lines(read_text(dir_ / "editor.log"));
    std::vector<double> means;
    for (std::string line; std::getline(lines, line);) {
        const auto at = line.find("interior max ");
        if (line.rfind("measure-accuracy:", 0) != 0 || at == std::string::npos) continue;
        means.push_back(std::stod(line.substr(line.find("mean ", at) + 5)));
    }
    ASSERT_EQ(means.size(), 2u) << read_text(dir_ / "editor.log");
    EXPECT_LT(means[0], 0.3);
    EXPECT_GT(means[1], means[0] * 5) << "a coarse sphere must measure worse";
}

TEST_F(EditorX11, TheQualityModeIsRememberedBetweenRuns) {
    fs::create_directories(dir_ / "config" / "phonglab");
    std::ofstream(dir_ / "config" / "phonglab" / "window.json")
        << R"({"width": 1280, "height": 800, "quality": {"shading": "flat", "specular": "blinn", "msaa": 4}})";
    std::ofstream(dir_ / "script.txt") << "wait 2\nscreenshot shot.png 32x32\nwait 2\nquit!\n";
    Child editor = Child::spawn({PHONGLAB_EXE, "edit", "--script", (dir_ / "script.txt").string()},
                                env_, dir_ / "editor.log", dir_);
    ASSERT_EQ(editor.wait_for(30s), 0) << read_text(dir_ / "editor.log");
    phonglab::PngText text;
    (void)must_read_png(dir_ / "shot.png", &text);
    EXPECT_NE(text["phonglab.preset"].find("\"shading\": \"flat\""), std::string::npos) << text["phonglab.preset"];
    EXPECT_NE(text["phonglab.preset"].find("\"msaa\": 4"), std::string::npos) << text["phonglab.preset"];
    const std::string saved = read_text(dir_ / "config" / "phonglab" / "window.json");
    EXPECT_NE(saved.find("\"specular\": \"blinn\""), std::string::npos) << saved;
}

TEST_F(EditorX11, ABadScriptLineIsAUsageErrorNamingTheLine) {
    std::ofstream(dir_ / "bad.txt") << "wait 1\nset material.shininess high\n";
    Child editor = Child::spawn({PHONGLAB_EXE, "edit", "--script", (dir_ / "bad.txt").string()},
                                env_, dir_ / "editor.log", dir_);
    EXPECT_EQ(editor.wait_for(20s), 2);
    EXPECT_NE(read_text(dir_ / "editor.log").find("bad.txt:2: not a number: \"high\""), std::string::npos)
        << read_text(dir_ / "editor.log");
}

// Every file the editor reads at start-up goes through the one opening path: a FIFO put where
// the recovery file, the window settings or the script is must be refused at once, not waited on.
TEST_F(EditorX11, FifosWhereItsOwnFilesBelongNeverHangTheEditor) {
    fs::create_directories(dir_ / "state/phonglab");
    fs::create_directories(dir_ / "config/phonglab");
    ASSERT_EQ(::mkfifo((dir_ / "state/phonglab/recovery.json").c_str(), 0600), 0);
    ASSERT_EQ(::mkfifo((dir_ / "config/phonglab/window.json").c_str(), 0600), 0);
    ASSERT_EQ(::mkfifo((dir_ / "script-fifo").c_str(), 0600), 0);
    Child fifo_script = Child::spawn({PHONGLAB_EXE, "edit", "--script", (dir_ / "script-fifo").string()}, env_,
                                     dir_ / "script.log", dir_);
    EXPECT_EQ(fifo_script.wait_for(20s), 2) << read_text(dir_ / "script.log");
    EXPECT_NE(read_text(dir_ / "script.log").find("is a FIFO (named pipe), not a regular file"), std::string::npos);

    std::ofstream(dir_ / "quit.txt") << "wait 2\nscreenshot shot.png 16x16\nwait 2\nquit!\n";
    Child editor = Child::spawn({PHONGLAB_EXE, "edit", "--script", (dir_ / "quit.txt").string()}, env_,
                                dir_ / "editor.log", dir_);
    EXPECT_EQ(editor.wait_for(60s), 0) << read_text(dir_ / "editor.log");
    EXPECT_TRUE(fs::exists(dir_ / "shot.png")) << read_text(dir_ / "editor.log");
    EXPECT_TRUE(fs::is_fifo(dir_ / "state/phonglab/recovery.json")) << "the FIFO was replaced or removed";
}

TEST_F(EditorX11, AfterAKillTheNextStartRestoresTheUnsavedSceneExactly) {
    const fs::path mine = dir_ / "mine.json";
    fs::copy_file(fs::path(PHONGLAB_SOURCE_DIR) / "presets/library/default.json", mine);
    const fs::path recovery = dir_ / "state/phonglab/recovery.json";
    const std::string edits = "set material.shininess 77\nset light.diffuse 2 1 0.5\nset material.specular 0.25 0.5 0.75\n";

    // Edit, let the autosave write the recovery file, then die without a chance to clean up.
    std::ofstream(dir_ / "crash.txt") << edits << "wait 1000000\n";
    Child crashed = Child::spawn({PHONGLAB_EXE, "edit", mine.string(), "--script", (dir_ / "crash.txt").string()},
                                 env_, dir_ / "crash.log", dir_);
    ASSERT_TRUE(wait_until([&] { return read_text(recovery).find("0.25, 0.5, 0.75") != std::string::npos; }, 20s))
        << "no recovery file after the edits:\n" << read_text(dir_ / "crash.log") << read_text(recovery);
    kill(crashed.pid, SIGKILL);
    EXPECT_EQ(crashed.wait_for(5s), 128 + SIGKILL);
    const std::string kept = read_text(recovery);
    EXPECT_NE(kept.find("\"file\": \"" + mine.string() + "\""), std::string::npos) << kept;
    EXPECT_NE(kept.find("\"dirty\": true"), std::string::npos) << kept;
    EXPECT_NE(mine.string(), recovery.string());

    // A scripted run that does not answer must leave the recovery file as it is. It makes the
    // reference: the same edits, saved.
    // Both saves go to a file of the same name (a Save As names the preset after its file).
    fs::create_directories(dir_ / "expected");
    fs::create_directories(dir_ / "restored");
    std::ofstream(dir_ / "reference.txt") << edits << "wait 2\nsave expected/scene.json\nwait 2\nquit\n";
    Child reference = Child::spawn({PHONGLAB_EXE, "edit", mine.string(), "--script", (dir_ / "reference.txt").string()},
                                   env_, dir_ / "reference.log", dir_);
    ASSERT_EQ(reference.wait_for(30s), 0) << read_text(dir_ / "reference.log");
    EXPECT_EQ(read_text(recovery), kept) << "a scripted run lost or changed the recovery file";

    // The next start restores it: the saved scene is the edited one, byte for byte.
    std::ofstream(dir_ / "restore.txt") << "recovery restore\nwait 2\nsave restored/scene.json\nwait 2\nquit\n";
    Child restored = Child::spawn({PHONGLAB_EXE, "edit", "--script", (dir_ / "restore.txt").string()},
                                  env_, dir_ / "restore.log", dir_);
    ASSERT_EQ(restored.wait_for(30s), 0) << read_text(dir_ / "restore.log");
    EXPECT_NE(read_text(dir_ / "expected" / "scene.json").find("\"shininess\": 77"), std::string::npos);
    EXPECT_EQ(read_text(dir_ / "restored" / "scene.json"), read_text(dir_ / "expected" / "scene.json"));
    EXPECT_FALSE(fs::exists(recovery)) << "a clean exit must remove the recovery file";
    EXPECT_EQ(read_text(mine), read_text(fs::path(PHONGLAB_SOURCE_DIR) / "presets/library/default.json"))
        << "the user's preset was written to";
}

TEST(EditorNoDisplay, SaysSoAndExitsOne) {
    // `phonglab edit` and plain `phonglab` (which opens the editor) alike.
    for (const std::vector<std::string>& args :
         {std::vector<std::string>{PHONGLAB_EXE, "edit"}, std::vector<std::string>{PHONGLAB_EXE}}) {
        const fs::path out = fs::temp_directory_path() / ("phonglab-nodisplay-" + std::to_string(getpid()));
        Child editor = Child::spawn(args, {"DISPLAY=", "WAYLAND_DISPLAY="}, out, fs::temp_directory_path());
        EXPECT_EQ(editor.wait_for(20s), 1) << args.size();
        const std::string text = read_text(out);
        fs::remove(out);
        EXPECT_NE(text.find("phonglab edit: no display"), std::string::npos) << text;
        EXPECT_EQ(text.find("GLFW"), std::string::npos) << "a GLFW error leaked: " << text;
    }
}

}  // namespace
}  // namespace phonglab

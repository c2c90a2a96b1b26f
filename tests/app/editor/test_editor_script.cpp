// The editor's script (app/editor/editor_script.hpp): every form load() accepts, every line it
// refuses with the message it gives, and what step() does with the editor, without a window.
#include "app/editor/editor_script.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <utility>

#include <unistd.h>

namespace phonglab {
namespace {

namespace fs = std::filesystem;

class EditorScriptTest : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::path(::testing::TempDir()) /
               ("phonglab-editor-script-" + std::to_string(getpid()));
        fs::create_directories(dir_);
        path_ = dir_ / "script.txt";
    }
    void TearDown() override {
        std::error_code ec;
        fs::remove_all(dir_, ec);
    }

    Status load(const std::string& text) {
        std::ofstream(path_, std::ios::binary) << text;
        return script_.load(path_);
    }
    // The message load() gives for `text`, empty when it loads.
    std::string refusal(const std::string& text) {
        EditorScript fresh;
        std::ofstream(path_, std::ios::binary) << text;
        const Status loaded = fresh.load(path_);
        return loaded ? std::string() : loaded.error().message;
    }
    std::string at(int line) const { return path_.string() + ":" + std::to_string(line) + ": "; }

    fs::path dir_;
    fs::path path_;
    EditorScript script_;
};

ui::Editor make_editor() { return ui::Editor(Scene{}, std::nullopt, fs::temp_directory_path()); }

TEST_F(EditorScriptTest, AcceptsEveryCommandInEachOfItsForms) {
    const char* const lines[] = {
        "wait 0",
        "wait 1000000",
        "set material.shininess 64",
        "set material.shininess -0.5e1",
        "set light.diffuse 1 0.5 0",
        "terms 1 0 1 0",
        "terms 0 0 0 0",
        "screenshot shot.png",
        "screenshot shot.png 64x32",
        "window-shot window.png",
        "time-preview 1",
        "time-preview 10000 64x64",
        "open a.json",
        "add-light",
        "add-light spot",
        "apply-material gold.json",
        "apply-material gold.json with-lights",
        "drop a.json",
        "drop mesh.obj mesh.mtl wood.jpg",
        "window-size 1024x640",
        "export mtl out.mtl",
        "export threejs out.threejs.json",
        "window-size 320x240",
        "drag-gizmo 1 direction 10 -20",
        "drag-gizmo 8 position 0.5 0",
        "drag-gizmo 2 aim -3 4e1",
        "save a.json",
        "obj mesh.obj",
        "pin-a",
        "clear-a",
        "load-a a.png",
        "compare side-by-side",
        "compare split",
        "compare flip",
        "compare b",
        "compare diff",
        "diff-map flip",
        "diff-map abs",
        "diff-shot diff.png",
        "measure-accuracy",
        "recovery restore",
        "recovery discard",
        "memory memory.txt",
        "undo",
        "redo",
        "new",
        "quit",
        "quit!",
    };
    for (const char* line : lines) EXPECT_EQ(refusal(std::string(line) + "\n"), "") << line;
}

TEST_F(EditorScriptTest, SkipsBlankLinesAndCommentsAndCountsThemInLineNumbers) {
    EXPECT_EQ(refusal("\n   \n# a comment\n  #indented comment\n\twait 1  \n"), "");
    EXPECT_EQ(refusal("# one\n\nwait 1\nbogus\n"), at(4) + "unknown command \"bogus\"");
    EXPECT_EQ(refusal("wait 1"), "");  // the last line needs no newline
}

TEST_F(EditorScriptTest, RefusesEachBadLineWithItsMessage) {
    const std::pair<const char*, std::string> cases[] = {
        {"wait", "usage: wait N (frames, 0 to 1000000)"},
        {"wait -1", "usage: wait N (frames, 0 to 1000000)"},
        {"wait 1000001", "usage: wait N (frames, 0 to 1000000)"},
        {"wait 2x", "usage: wait N (frames, 0 to 1000000)"},
        {"wait 1 2", "usage: wait N (frames, 0 to 1000000)"},
        {"add-light torch", "usage: add-light [directional|point|spot|rect]"},
        {"add-light point spot", "usage: add-light [directional|point|spot|rect]"},
        {"apply-material", "usage: apply-material PATH [with-lights]"},
        {"apply-material gold.json lights", "usage: apply-material PATH [with-lights]"},
        {"drop", "usage: drop PATH..."},
        {"export obj out.obj", "usage: export mtl|glsl|threejs PATH"},
        {"export mtl", "usage: export mtl|glsl|threejs PATH"},
        {"window-size", "usage: window-size WxH (at least 320x240)"},
        {"window-size 319x240", "usage: window-size WxH (at least 320x240)"},
        {"window-size 1024", "usage: window-size WxH (at least 320x240)"},
        {"drag-gizmo 1 position 10", "usage: drag-gizmo N direction|position|aim DX DY (light N from 1, pixels)"},
        {"drag-gizmo 0 position 10 0", "usage: drag-gizmo N direction|position|aim DX DY (light N from 1, pixels)"},
        {"drag-gizmo 9 position 10 0", "usage: drag-gizmo N direction|position|aim DX DY (light N from 1, pixels)"},
        {"drag-gizmo 1 colour 10 0", "usage: drag-gizmo N direction|position|aim DX DY (light N from 1, pixels)"},
        {"drag-gizmo 1 aim ten 0", "usage: drag-gizmo N direction|position|aim DX DY (light N from 1, pixels)"},
        {"set", "usage: set KEY X [Y Z]"},
        {"set material.shininess", "usage: set KEY X [Y Z]"},
        {"set no.such.key 1", "unknown parameter \"no.such.key\""},
        {"set material.shininess 1 2 3", "material.shininess takes 1 number(s)"},
        {"set light.diffuse 1", "light.diffuse takes 3 number(s)"},
        {"set material.shininess ten", "not a number: \"ten\""},
        {"set light.diffuse 1 0x2 3", "not a number: \"0x2\""},
        {"terms 1 0 1", "usage: terms D S A E (each 0 or 1)"},
        {"terms 1 0 1 2", "usage: terms D S A E (each 0 or 1)"},
        {"time-preview", "usage: time-preview N [WxH] (N draws, 1 to 10000)"},
        {"time-preview 0", "usage: time-preview N [WxH] (N draws, 1 to 10000)"},
        {"time-preview 10001", "usage: time-preview N [WxH] (N draws, 1 to 10000)"},
        {"time-preview 5 64", "usage: time-preview N [WxH] (N draws, 1 to 10000)"},
        {"screenshot", "usage: screenshot PATH [WxH]"},
        {"screenshot a.png 0x0", "usage: screenshot PATH [WxH]"},
        {"screenshot a.png 64x32 more", "usage: screenshot PATH [WxH]"},
        {"compare", "usage: compare side-by-side|split|flip|b|diff"},
        {"compare sideways", "usage: compare side-by-side|split|flip|b|diff"},
        {"pin-a now", "usage: pin-a"},
        {"clear-a now", "usage: clear-a"},
        {"measure-accuracy twice", "usage: measure-accuracy"},
        {"open", "usage: open PATH"},
        {"save a.json b.json", "usage: save PATH"},
        {"window-shot", "usage: window-shot PATH"},
        {"obj", "usage: obj PATH"},
        {"load-a", "usage: load-a PATH"},
        {"diff-shot", "usage: diff-shot PATH"},
        {"diff-map ssim", "usage: diff-map abs|flip"},
        {"diff-map", "usage: diff-map abs|flip"},
        {"memory", "usage: memory PATH"},
        {"recovery", "usage: recovery restore|discard"},
        {"recovery maybe", "usage: recovery restore|discard"},
        {"undo 2", "usage: undo"},
        {"redo 2", "usage: redo"},
        {"new file", "usage: new"},
        {"quit now", "usage: quit"},
        {"quit! now", "usage: quit!"},
        {"Wait 1", "unknown command \"Wait\""},
    };
    for (const auto& [line, message] : cases) {
        EXPECT_EQ(refusal(std::string("wait 1\n") + line + "\n"), at(2) + message) << line;
    }
}

TEST_F(EditorScriptTest, AFileThatCannotBeReadIsRefusedNamingIt) {
    EditorScript script;
    const Status loaded = script.load(dir_ / "missing.txt");
    ASSERT_FALSE(loaded.ok());
    EXPECT_EQ(loaded.error().message.rfind((dir_ / "missing.txt").string() + ": ", 0), 0u)
        << loaded.error().message;
}

TEST_F(EditorScriptTest, StepsRunOneCommandPerFrameAndWaitCountsFrames) {
    ASSERT_TRUE(load("set material.shininess 64\nwait 2\nsave out.json\nquit!\n").ok());
    ui::Editor editor = make_editor();
    EXPECT_FALSE(script_.finished());
    script_.step(editor);
    EXPECT_EQ(editor.scene().material.shininess, 64.0f);
    script_.step(editor);  // wait 2: this frame and the next two pass
    EXPECT_FALSE(script_.step(editor).commands.save);
    EXPECT_FALSE(script_.step(editor).commands.save);
    const EditorScript::Step save = script_.step(editor);
    ASSERT_TRUE(save.commands.save);
    EXPECT_EQ(*save.commands.save, fs::path("out.json"));
    EXPECT_FALSE(save.force_quit);
    EXPECT_TRUE(script_.step(editor).force_quit);
    EXPECT_TRUE(script_.finished());
}

TEST_F(EditorScriptTest, StepsCarryTheirArguments) {
    ASSERT_TRUE(load("screenshot a.png 64x32\ntime-preview 7 30x20\ntime-preview 3\n"
                     "window-shot w.png\nmemory m.txt\nterms 0 1 0 1\n").ok());
    ui::Editor editor = make_editor();
    const EditorScript::Step shot = script_.step(editor);
    ASSERT_TRUE(shot.commands.screenshot);
    EXPECT_EQ(shot.commands.screenshot->path, fs::path("a.png"));
    EXPECT_EQ(shot.commands.screenshot->width, 64);
    EXPECT_EQ(shot.commands.screenshot->height, 32);
    const EditorScript::Step timed = script_.step(editor);
    ASSERT_TRUE(timed.time_preview);
    EXPECT_EQ(timed.time_preview->frames, 7);
    EXPECT_EQ(timed.time_preview->width, 30);
    EXPECT_EQ(timed.time_preview->height, 20);
    const EditorScript::Step window_sized = script_.step(editor);
    ASSERT_TRUE(window_sized.time_preview);
    EXPECT_EQ(window_sized.time_preview->width, 0);  // the window's size
    EXPECT_EQ(script_.step(editor).window_shot, fs::path("w.png"));
    const EditorScript::Step memory = script_.step(editor);
    ASSERT_TRUE(memory.memory);
    EXPECT_EQ(memory.memory->path, fs::path("m.txt"));
    EXPECT_EQ(memory.memory->frame, 5);
    EXPECT_EQ(memory.memory->status, "");
    script_.step(editor);
    const TermSwitches& terms = editor.scene().terms;
    EXPECT_EQ(terms, (TermSwitches{false, true, false, true}));
}

TEST_F(EditorScriptTest, AValueOutOfRangeIsRefusedWhenItRuns) {
    ASSERT_TRUE(load("wait 0\nset material.shininess 200000\n").ok());
    ui::Editor editor = make_editor();
    const float before = editor.scene().material.shininess;
    script_.step(editor);
    const EditorScript::Step step = script_.step(editor);
    ASSERT_TRUE(step.error);
    EXPECT_EQ(step.error->message,
              at(2) + "material.shininess: must be a number in [0, 100000], got 200000");
    EXPECT_EQ(editor.scene().material.shininess, before);
}

TEST_F(EditorScriptTest, RecoveryWithoutAnOfferIsAnErrorWhenItRuns) {
    ASSERT_TRUE(load("recovery restore\n").ok());
    ui::Editor editor = make_editor();
    const EditorScript::Step step = script_.step(editor);
    ASSERT_TRUE(step.error);
    EXPECT_EQ(step.error->message, at(1) + "recovery: no recovery file was found at start");
}

TEST_F(EditorScriptTest, AMemorySampleIsAppendedAsOneLinePerError) {
    const fs::path out = dir_ / "memory.txt";
    ASSERT_TRUE(append_memory_sample({out, 3, ""}, {}).ok());
    ASSERT_TRUE(append_memory_sample({out, 4, "GL_INVALID_ENUM"}, {"a\nb"}).ok());
    std::ifstream in(out);
    std::string line;
    ASSERT_TRUE(std::getline(in, line));
    EXPECT_EQ(line.rfind("frame 3 in_use_kib ", 0), 0u) << line;
    EXPECT_NE(line.find(" gl_errors 0"), std::string::npos) << line;
    ASSERT_TRUE(std::getline(in, line));
    EXPECT_EQ(line.rfind("frame 4 ", 0), 0u) << line;
    EXPECT_NE(line.find(" gl_errors 2"), std::string::npos) << line;
    ASSERT_TRUE(std::getline(in, line));
    EXPECT_EQ(line, "gl-error: a b");
    ASSERT_TRUE(std::getline(in, line));
    EXPECT_EQ(line, "gl-error: status bar: GL_INVALID_ENUM");
}

TEST_F(EditorScriptTest, AMemorySampleThatCannotBeWrittenSaysWhere) {
    const fs::path out = dir_ / "no-such-folder" / "memory.txt";
    const Status sampled = append_memory_sample({out, 1, ""}, {});
    ASSERT_FALSE(sampled.ok());
    EXPECT_EQ(sampled.error().message, out.string() + ": cannot write the memory sample");
}

}  // namespace
}  // namespace phonglab

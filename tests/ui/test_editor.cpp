// The editor's frame logic with ImGui and no backend: undo steps per completed edit, the dirty
// marker, confirmation before discarding changes, and that a failure changes nothing.
#include "imgui_harness.hpp"

#include "ui/editor.hpp"

#include <gtest/gtest.h>

namespace phonglab {
namespace {

using testing::ImGuiHarness;

struct EditorFixture : ::testing::Test {
    ImGuiHarness imgui;
    ui::Editor editor{Scene{}, std::filesystem::path("/presets/mine.json"), "/user/presets"};
    ui::FrameStats stats;
    std::vector<ui::PresetEntry> presets;
    ui::Commands last;
    // A key tapped between two frames, as the window system reports it.
    void press_key(int key, bool ctrl = false, bool shift = false) {
        editor.key_pressed(key, ctrl, shift);
        imgui.frame(ui);
        imgui.frame(ui);
    }
    std::function<void()> ui = [this] {
        const ui::Commands c = editor.frame({}, stats, presets);
        if (c.open) last.open = c.open;
        if (c.save) last.save = c.save;
        if (c.screenshot) last.screenshot = c.screenshot;
        last.quit |= c.quit;
    };
};

TEST_F(EditorFixture, ADragIsOneUndoStepAndUndoRestores) {
    imgui.frame(ui);
    imgui.frame(ui);
    const ui::Rect r = imgui.rect("Material/sh shininess");
    ASSERT_GT(r.x1, r.x0);
    const std::size_t steps_before = editor.history().size();
    imgui.drag(ui, ImGuiHarness::centre(r), ImVec2(r.x1 - 5, ImGuiHarness::centre(r).y), 12);
    const float dragged = editor.scene().material.shininess;
    EXPECT_GT(dragged, 1000.0f);
    EXPECT_EQ(editor.history().size(), steps_before + 1) << "a 12-frame drag must be one step";
    EXPECT_TRUE(editor.dirty());
    EXPECT_EQ(editor.title(), "mine.json* - phonglab");

    press_key('Z', /*ctrl=*/true);
    EXPECT_EQ(editor.scene().material.shininess, 32.0f);
    EXPECT_FALSE(editor.dirty());
    press_key('Z', /*ctrl=*/true, /*shift=*/true);
    EXPECT_EQ(editor.scene().material.shininess, dragged);
    press_key('Z', true);
    press_key('Y', true);  // Ctrl+Y redoes too
    EXPECT_EQ(editor.scene().material.shininess, dragged);
}

TEST_F(EditorFixture, QuitWhenCleanIsImmediateWhenDirtyAsksFirst) {
    imgui.frame(ui);
    editor.request_quit();
    imgui.frame(ui);
    EXPECT_TRUE(last.quit);

    last = {};
    editor.scene().material.diffuse = {0, 0, 1};
    imgui.frame(ui);
    editor.request_quit();
    imgui.frame(ui);
    imgui.frame(ui);
    EXPECT_FALSE(last.quit) << "unsaved changes must not be dropped without asking";
    const ui::Rect cancel = imgui.rect("Unsaved changes/cancel");
    ASSERT_GT(cancel.x1, cancel.x0) << "the confirmation did not open";
    imgui.click(ui, ImGuiHarness::centre(cancel));
    EXPECT_FALSE(last.quit);

    editor.request_quit();
    imgui.frame(ui);
    imgui.frame(ui);
    const ui::Rect discard = imgui.rect("Unsaved changes/discard");
    imgui.click(ui, ImGuiHarness::centre(discard));
    EXPECT_TRUE(last.quit);
}

TEST_F(EditorFixture, SaveFromTheConfirmationSavesThenContinues) {
    editor.scene().material.diffuse = {0, 0, 1};
    imgui.frame(ui);
    editor.request_quit();
    imgui.frame(ui);
    imgui.frame(ui);
    imgui.click(ui, ImGuiHarness::centre(imgui.rect("Unsaved changes/save")));
    ASSERT_TRUE(last.save.has_value());
    EXPECT_EQ(*last.save, "/presets/mine.json");
    EXPECT_FALSE(last.quit) << "quit waits for the save to succeed";
    editor.saved(*last.save);
    imgui.frame(ui);
    EXPECT_TRUE(last.quit);
    EXPECT_FALSE(editor.dirty());
}

TEST_F(EditorFixture, AFailedSaveOrLoadChangesNothing) {
    editor.scene().material.shininess = 5;
    imgui.frame(ui);
    const Scene before = editor.scene();
    editor.failed("/presets/mine.json: cannot save: No space left on device");
    imgui.frame(ui);
    EXPECT_EQ(editor.scene(), before);
    EXPECT_TRUE(editor.dirty());
    EXPECT_EQ(editor.status(), "/presets/mine.json: cannot save: No space left on device");

    editor.open("/presets/other.json");  // dirty: asks first
    imgui.frame(ui);
    imgui.frame(ui);
    imgui.click(ui, ImGuiHarness::centre(imgui.rect("Unsaved changes/discard")));
    ASSERT_TRUE(last.open.has_value());
    EXPECT_EQ(*last.open, "/presets/other.json");
    editor.failed("/presets/other.json:3:4: /material: not valid JSON");
    imgui.frame(ui);
    EXPECT_EQ(editor.scene(), before);
    EXPECT_EQ(editor.file(), std::filesystem::path("/presets/mine.json"));
}

TEST_F(EditorFixture, ALoadIsOneUndoStep) {
    imgui.frame(ui);
    Scene gold;
    gold.material.diffuse = {0.75f, 0.6f, 0.23f};
    editor.loaded(gold, "/presets/gold.json");
    imgui.frame(ui);
    EXPECT_EQ(editor.title(), "gold.json - phonglab");
    press_key('Z', true);
    EXPECT_EQ(editor.scene().material, Material{});
}

TEST_F(EditorFixture, F12AsksForAScreenshotAtTheChosenSize) {
    editor.screenshot_settings() = {"shot.png", 320, 200};
    imgui.frame(ui);
    press_key(ui::keys::kF12);
    ASSERT_TRUE(last.screenshot.has_value());
    EXPECT_EQ(last.screenshot->path, "shot.png");
    EXPECT_EQ(last.screenshot->width, 320);
    EXPECT_EQ(last.screenshot->height, 200);
}

}  // namespace
}  // namespace phonglab

// The editor's frame logic with ImGui and no backend: undo steps per completed edit, the dirty
// marker, confirmation before discarding changes, and that a failure changes nothing.
#include "tests/support/imgui_harness.hpp"

#include "ui/editor.hpp"
#include "ui/recovery.hpp"

#include <gtest/gtest.h>
#include <imgui.h>

namespace phonglab {
namespace {

using testing::ImGuiHarness;

struct EditorFixture : ::testing::Test {
    ImGuiHarness imgui;
    ui::Editor editor{Scene{}, std::filesystem::path("/presets/mine.json"), "/user/presets"};
    ui::FrameStats stats;
    std::vector<ui::PresetEntry> presets;
    ui::Commands last;
    ui::PreviewFrame preview;  // what the preview shows (nothing: no picture to click on)
    // A key tapped between two frames, as the window system reports it.
    void press_key(int key, bool ctrl = false, bool shift = false) {
        editor.key_pressed(key, ctrl, shift);
        imgui.frame(ui);
        imgui.frame(ui);
    }
    std::function<void()> ui = [this] {
        const ui::Commands c = editor.frame(preview, stats, presets);
        if (c.open) last.open = c.open;
        if (c.save) last.save = c.save;
        if (c.screenshot) last.screenshot = c.screenshot;
        if (c.recovery) last.recovery = c.recovery;
        if (c.reload) last.reload = c.reload;
        if (c.pick) last.pick = c.pick;
        if (c.materials_to_folder) last.materials_to_folder = c.materials_to_folder;
        last.save_materials |= c.save_materials;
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

// Esc cancels: the Open and Save As dialogs, and a colour editor's context menu.
TEST_F(EditorFixture, EscCancelsEveryDialogAndMenu) {
    const auto any_popup = [] {
        return ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId | ImGuiPopupFlags_AnyPopupLevel);
    };
    imgui.frame(ui);
    for (const bool shift : {false, true}) {  // Ctrl+O: Open; Ctrl+Shift+S: Save As
        press_key(shift ? 'S' : 'O', /*ctrl=*/true, shift);
        ASSERT_TRUE(any_popup()) << (shift ? "Save As" : "Open") << " did not open";
        press_key(ui::keys::kEscape);
        EXPECT_FALSE(any_popup()) << (shift ? "Save As" : "Open") << " stayed open";
    }
    EXPECT_FALSE(last.open.has_value());
    EXPECT_FALSE(last.save.has_value());
    const ui::Rect r = imgui.rect("Material/m_d diffuse");
    ASSERT_GT(r.x1, r.x0);
    imgui.right_click(ui, ImGuiHarness::centre(r));
    ASSERT_TRUE(any_popup()) << "no menu on a right-click";
    press_key(ui::keys::kEscape);
    EXPECT_FALSE(any_popup());
    EXPECT_FALSE(editor.dirty());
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

// An OBJ's materials come in as its files hold them: the editor stays clean, and neither undo
// nor showing the shape again keeps a stale one.
TEST_F(EditorFixture, AnObjsMaterialsAreNoEditAndGoWithTheObj) {
    imgui.frame(ui);
    const std::vector<NamedMaterial> materials = {{"red", Material{}}};
    editor.obj_shown(std::filesystem::path("/models/cube.obj"), materials);
    imgui.frame(ui);
    EXPECT_EQ(editor.scene().mesh_materials, materials);
    EXPECT_FALSE(editor.dirty());
    EXPECT_FALSE(editor.history().can_undo());
    editor.obj_shown(std::nullopt);
    imgui.frame(ui);
    EXPECT_TRUE(editor.scene().mesh_materials.empty());
    EXPECT_FALSE(editor.dirty());
}

// Two materials of a model, as the app shows them.
std::vector<NamedMaterial> two_materials() {
    Material red, blue;
    red.diffuse = {1, 0, 0};
    blue.diffuse = {0, 0, 1};
    return {{"red", red}, {"blue", blue}};
}

TEST_F(EditorFixture, TheMaterialsListChoosesWhatTheMaterialPanelEdits) {
    imgui.frame(ui);
    editor.obj_shown(std::filesystem::path("/models/two.obj"), two_materials(), {12, 30}, 2);
    imgui.frame(ui);
    imgui.frame(ui);
    const ui::Rect blue = imgui.rect("Material/material blue");
    ASSERT_GT(blue.x1, blue.x0) << "no row for the material";
    imgui.click(ui, ImGuiHarness::centre(blue));
    EXPECT_EQ(editor.selected_material(), 1);
    EXPECT_EQ(&editor.edited_material(), &editor.scene().mesh_materials[1].material);

    // A drag on the panel's slider edits blue alone, as one undo step; the preset is untouched.
    const Scene before = editor.scene();
    const ui::Rect r = imgui.rect("Material/sh shininess");
    imgui.drag(ui, ImGuiHarness::centre(r), ImVec2(r.x1 - 5, ImGuiHarness::centre(r).y), 12);
    EXPECT_NE(editor.scene().mesh_materials[1].material.shininess, before.mesh_materials[1].material.shininess);
    EXPECT_EQ(editor.scene().mesh_materials[0], before.mesh_materials[0]);
    EXPECT_EQ(editor.scene().material, before.material);
    EXPECT_TRUE(editor.materials_dirty());
    EXPECT_FALSE(editor.preset_dirty());
    EXPECT_TRUE(editor.dirty());
    press_key('Z', true);
    EXPECT_EQ(editor.scene().mesh_materials, before.mesh_materials);
    EXPECT_FALSE(editor.dirty());
    press_key('Z', true, true);
    EXPECT_TRUE(editor.materials_dirty());

    // Save writes the MTL alone when only the model's materials changed.
    press_key('S', true);
    EXPECT_TRUE(last.save_materials);
    EXPECT_FALSE(last.save.has_value());
    editor.materials_saved("saved");
    imgui.frame(ui);
    EXPECT_FALSE(editor.dirty());

    // The current material's row goes back to the preset's material.
    imgui.click(ui, ImGuiHarness::centre(imgui.rect("Material/material current material")));
    EXPECT_EQ(editor.selected_material(), -1);
}

TEST_F(EditorFixture, AClickOnTheModelPicksItsMaterialAndADragDoesNot) {
    imgui.frame(ui);
    editor.obj_shown(std::filesystem::path("/models/two.obj"), two_materials(), {12, 30});
    preview = {nullptr, 400, 300};
    imgui.frame(ui);
    imgui.frame(ui);
    const ui::Rect area = imgui.rect("Preview/preview");
    ASSERT_GT(area.x1, area.x0);
    const ImVec2 at(area.x0 + 100, area.y0 + 80);
    imgui.click(ui, at);
    ASSERT_TRUE(last.pick.has_value()) << "a click on the model asks what is under it";
    EXPECT_NEAR(last.pick->x, 100, 1.0);
    EXPECT_NEAR(last.pick->y, 80, 1.0);
    EXPECT_EQ(last.pick->width, 400);
    EXPECT_EQ(last.pick->height, 300);
    editor.picked(std::string("blue"));
    EXPECT_EQ(editor.selected_material(), 1);
    editor.picked(std::nullopt);  // the background: nothing changes
    EXPECT_EQ(editor.selected_material(), 1);
    editor.picked(std::string(""));  // faces drawn with the current material
    EXPECT_EQ(editor.selected_material(), -1);

    last = {};
    imgui.drag(ui, at, ImVec2(at.x + 40, at.y + 10), 8);  // an orbit, not a pick
    EXPECT_FALSE(last.pick.has_value());
}

TEST_F(EditorFixture, QuitWithUnsavedMaterialsOfTheModelSavesThemFirstWhenAsked) {
    imgui.frame(ui);
    editor.obj_shown(std::filesystem::path("/models/two.obj"), two_materials(), {12, 30});
    editor.scene().mesh_materials[1].material.diffuse = {0, 1, 0};
    imgui.frame(ui);
    editor.request_quit();
    imgui.frame(ui);
    imgui.frame(ui);
    EXPECT_FALSE(last.quit) << "unsaved materials must not be dropped without asking";
    imgui.click(ui, ImGuiHarness::centre(imgui.rect("Unsaved changes/save")));
    EXPECT_TRUE(last.save_materials);
    EXPECT_FALSE(last.save.has_value()) << "the preset did not change: only the MTL is written";
    EXPECT_FALSE(last.quit) << "quit waits for the MTL to be written";
    editor.materials_saved("saved");
    imgui.frame(ui);
    EXPECT_TRUE(last.quit);
}

TEST_F(EditorFixture, AModelsMaterialsStayWhenAPresetIsOpenedOrANewOneStarted) {
    imgui.frame(ui);
    editor.obj_shown(std::filesystem::path("/models/two.obj"), two_materials(), {12, 30});
    editor.scene().mesh_materials[0].material.shininess = 5;  // an edit not saved yet
    imgui.frame(ui);
    Scene preset;
    preset.material.diffuse = {0, 1, 0};
    editor.loaded(preset, "/presets/green.json");
    EXPECT_EQ(editor.scene().material.diffuse, glm::vec3(0, 1, 0));
    ASSERT_EQ(editor.scene().mesh_materials.size(), 2U);
    EXPECT_EQ(editor.scene().mesh_materials[0].material.shininess, 5.0f);
    EXPECT_TRUE(editor.materials_dirty()) << "opening a preset does not save the model's materials";
    EXPECT_FALSE(editor.preset_dirty());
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

TEST(Autosave, WritesOnlyWhatIsDirtyAndNewAndRemovesWhenClean) {
    ui::Autosave autosave(3.0);
    Scene scene;
    // Clean and idle: nothing to do, and the loop may sleep for good.
    EXPECT_EQ(autosave.decide(scene, false, 0, 0.0), ui::AutosaveAction::None);
    EXPECT_FALSE(autosave.wake_in(scene, false, 0.0).has_value());
    // The first completed edit is written at once.
    scene.material.shininess = 77;
    EXPECT_EQ(autosave.decide(scene, true, 1, 1.0), ui::AutosaveAction::Write);
    autosave.wrote(scene, 1, 1.0, true);
    EXPECT_TRUE(autosave.file_written());
    // Written and unchanged: idle, no writes, no wake-ups.
    EXPECT_EQ(autosave.decide(scene, true, 1, 100.0), ui::AutosaveAction::None);
    EXPECT_FALSE(autosave.wake_in(scene, true, 100.0).has_value());
    // A change still in progress (a drag: no completed edit) waits for the interval...
    scene.material.shininess = 78;
    EXPECT_EQ(autosave.decide(scene, true, 1, 2.0), ui::AutosaveAction::None);
    ASSERT_TRUE(autosave.wake_in(scene, true, 2.0).has_value());
    EXPECT_NEAR(*autosave.wake_in(scene, true, 2.0), 2.0, 1e-9);
    EXPECT_EQ(autosave.decide(scene, true, 1, 4.0), ui::AutosaveAction::Write);
    // ... and a completed edit is written at once.
    EXPECT_EQ(autosave.decide(scene, true, 2, 2.5), ui::AutosaveAction::Write);
    autosave.wrote(scene, 2, 2.5, true);
    // A failed write is retried after the interval, not in a busy loop.
    scene.material.shininess = 79;
    autosave.wrote(scene, 3, 3.0, false);
    EXPECT_EQ(autosave.decide(scene, true, 3, 3.1), ui::AutosaveAction::None);
    EXPECT_NEAR(*autosave.wake_in(scene, true, 3.1), 2.9, 1e-9);
    // Clean again (saved, or undone back to the file): the file goes.
    EXPECT_EQ(autosave.decide(scene, false, 4, 5.0), ui::AutosaveAction::Remove);
    autosave.removed();
    EXPECT_EQ(autosave.decide(scene, false, 4, 6.0), ui::AutosaveAction::None);
    // Held (an earlier run's file awaits an answer): neither written nor removed.
    autosave.hold(true);
    EXPECT_EQ(autosave.decide(scene, true, 9, 9.0), ui::AutosaveAction::None);
    EXPECT_FALSE(autosave.wake_in(scene, true, 9.0).has_value());
}

TEST_F(EditorFixture, RestoringARecoveryIsOneDirtyUndoStepWithTheOriginalFile) {
    imgui.frame(ui);
    editor.offer_recovery({"mine.json (/presets/mine.json)", "2024-05-01 14:03:12"});
    imgui.frame(ui);
    imgui.frame(ui);
    const ui::Rect restore = imgui.rect("Recover unsaved changes/restore");
    ASSERT_GT(restore.x1, restore.x0) << "the recovery question did not open";
    imgui.click(ui, ImGuiHarness::centre(restore));
    ASSERT_TRUE(last.recovery.has_value());
    EXPECT_EQ(*last.recovery, ui::RecoveryChoice::Restore);
    EXPECT_FALSE(editor.recovery_offered());

    const std::size_t steps = editor.history().size();
    Scene recovered;
    recovered.material.shininess = 77;
    recovered.camera.distance = 5;
    editor.recovered(recovered, std::filesystem::path("/presets/other.json"), std::nullopt, Scene{});
    imgui.frame(ui);
    EXPECT_EQ(editor.scene(), recovered) << "the exact scene, camera included";
    EXPECT_EQ(editor.history().size(), steps + 1);
    EXPECT_TRUE(editor.dirty());
    EXPECT_EQ(editor.file(), std::filesystem::path("/presets/other.json"));
    EXPECT_EQ(editor.title(), "other.json* - phonglab");
    press_key('Z', true);
    EXPECT_EQ(editor.scene().material.shininess, 32.0f);
    press_key('Z', true, true);
    EXPECT_EQ(editor.scene().material.shininess, 77.0f);

    // Unreadable file on disk: dirty all the same, until saved.
    editor.recovered(Scene{}, std::filesystem::path("/presets/gone.json"), std::nullopt, std::nullopt);
    EXPECT_TRUE(editor.dirty());
    editor.saved("/presets/gone.json");
    EXPECT_FALSE(editor.dirty());
}

TEST_F(EditorFixture, DiscardingARecoveryAndAScriptAnswer) {
    editor.offer_recovery({"an untitled preset", "2024-05-01 14:03:12"});
    imgui.frame(ui);
    imgui.frame(ui);
    imgui.click(ui, ImGuiHarness::centre(imgui.rect("Recover unsaved changes/discard")));
    ASSERT_TRUE(last.recovery.has_value());
    EXPECT_EQ(*last.recovery, ui::RecoveryChoice::Discard);
    EXPECT_EQ(editor.scene(), Scene{});
    EXPECT_FALSE(editor.answer_recovery(ui::RecoveryChoice::Restore)) << "nothing is offered any more";

    // A script's offer is not shown; the script answers.
    last = {};
    editor.offer_recovery({"an untitled preset", "now"}, /*show=*/false);
    imgui.frame(ui);
    imgui.frame(ui);
    EXPECT_FALSE(ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId)) << "a script run must not show the dialog";
    EXPECT_FALSE(last.recovery.has_value());
    EXPECT_TRUE(editor.recovery_offered());
    EXPECT_TRUE(editor.answer_recovery(ui::RecoveryChoice::Restore));
    imgui.frame(ui);
    ASSERT_TRUE(last.recovery.has_value());
    EXPECT_EQ(*last.recovery, ui::RecoveryChoice::Restore);
}

TEST_F(EditorFixture, AnExternalChangeWithNoUnsavedChangesReloads) {
    imgui.frame(ui);
    editor.file_changed_on_disk();
    imgui.frame(ui);
    imgui.frame(ui);
    const ui::Rect reload = imgui.rect("File changed on disk/reload");
    ASSERT_GT(reload.x1, reload.x0) << "the reload question did not open";
    imgui.click(ui, ImGuiHarness::centre(reload));
    ASSERT_TRUE(last.reload.has_value());
    EXPECT_EQ(*last.reload, "/presets/mine.json");
    Scene changed;
    changed.material.shininess = 12;
    const std::size_t steps = editor.history().size();
    editor.loaded(changed, *last.reload);
    imgui.frame(ui);
    EXPECT_EQ(editor.scene(), changed);
    EXPECT_FALSE(editor.dirty());
    EXPECT_EQ(editor.history().size(), steps + 1) << "a reload is one undo step";
}

TEST_F(EditorFixture, AnExternalChangeNeverOverwritesUnsavedEditsOrTheFileSilently) {
    editor.scene().material.shininess = 5;
    imgui.frame(ui);
    imgui.frame(ui);
    const Scene mine = editor.scene();
    editor.file_changed_on_disk();
    imgui.frame(ui);
    imgui.frame(ui);
    EXPECT_EQ(editor.scene(), mine) << "nothing happens before the user answers";
    EXPECT_FALSE(last.reload.has_value());
    const ui::Rect keep = imgui.rect("File changed on disk/keep mine");
    ASSERT_GT(keep.x1, keep.x0);
    imgui.click(ui, ImGuiHarness::centre(keep));
    EXPECT_FALSE(last.reload.has_value());
    EXPECT_EQ(editor.scene(), mine);
    EXPECT_TRUE(editor.dirty());
    EXPECT_TRUE(editor.changed_on_disk());
    EXPECT_NE(editor.status().find("changed on disk"), std::string::npos) << editor.status();
    EXPECT_EQ(editor.title(), "mine.json* (changed on disk) - phonglab");

    // Ctrl+S does not write over the changed file: it asks where (as Save As).
    press_key('S', true);
    EXPECT_FALSE(last.save.has_value()) << "saved over a file changed on disk without asking";
    // Saving (after the question) clears the mark.
    editor.saved("/presets/mine.json");
    EXPECT_FALSE(editor.changed_on_disk());
}

}  // namespace
}  // namespace phonglab

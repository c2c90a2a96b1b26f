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
        if (c.load_obj) last.load_obj = c.load_obj;
        if (c.export_material) last.export_material = c.export_material;
        if (c.dropped_png) last.dropped_png = c.dropped_png;
        if (c.apply_material) last.apply_material = c.apply_material;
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

// A rig whose handles all show in the preview (a 500x400 picture of the default camera).
Scene rig_scene() {
    Scene scene;
    Light point;
    point.type = LightType::Point;
    point.position = glm::vec3(0.5f, 0.4f, 1.0f);
    Light spot;
    spot.type = LightType::Spot;
    spot.position = glm::vec3(-0.5f, 0.3f, 1.2f);
    spot.direction = spot.position;
    scene.lights = {scene.lights.front(), point, spot};
    return scene;
}

TEST_F(EditorFixture, DraggingALightsHandleMovesItSelectsItAndIsOneUndoStep) {
    editor.loaded(rig_scene(), "/presets/mine.json");
    preview = ui::PreviewFrame{nullptr, 500, 400};
    imgui.frame(ui);
    imgui.frame(ui);
    const Scene before = editor.scene();
    const std::size_t steps = editor.history().size();
    for (const char* handle : {"light 1 direction", "light 2 position", "light 3 position", "light 3 aim"}) {
        EXPECT_GT(imgui.rect(std::string("Preview/") + handle).x1, 0) << handle << " not drawn";
    }
    const ui::Rect r = imgui.rect("Preview/light 2 position");
    imgui.drag(ui, ImGuiHarness::centre(r), ImVec2(ImGuiHarness::centre(r).x + 60, ImGuiHarness::centre(r).y), 8);
    const Light& moved = editor.scene().lights[1];
    EXPECT_GT(moved.position.x, before.lights[1].position.x + 0.1f) << "60 px to the right";
    EXPECT_NEAR(moved.position.y, before.lights[1].position.y, 1e-3f);
    EXPECT_EQ(editor.scene().camera, before.camera) << "a handle's drag must not orbit";
    EXPECT_EQ(editor.selected_light(), 1);
    EXPECT_EQ(editor.history().size(), steps + 1);
    // Its handle followed the pointer.
    EXPECT_NEAR(ImGuiHarness::centre(imgui.rect("Preview/light 2 position")).x, ImGuiHarness::centre(r).x + 60, 1.0f);

    // The directional light's handle: dragged down, its light comes from lower.
    const ui::Rect sun = imgui.rect("Preview/light 1 direction");
    imgui.drag(ui, ImGuiHarness::centre(sun), ImVec2(ImGuiHarness::centre(sun).x, ImGuiHarness::centre(sun).y + 50), 8);
    EXPECT_LT(editor.scene().lights[0].direction.y, glm::normalize(before.lights[0].direction).y - 0.1f);
    EXPECT_EQ(editor.selected_light(), 0);

    press_key('Z', true);
    press_key('Z', true);
    EXPECT_EQ(editor.scene().lights, before.lights);
    // Away from the handles, a drag orbits as before.
    imgui.drag(ui, ImVec2(ImGuiHarness::centre(r).x - 120, ImGuiHarness::centre(r).y + 150),
               ImVec2(ImGuiHarness::centre(r).x - 60, ImGuiHarness::centre(r).y + 150), 4);
    EXPECT_NE(editor.scene().camera, before.camera);
    EXPECT_EQ(editor.scene().lights, before.lights);
}

TEST_F(EditorFixture, TheDragGizmoVerbMovesAsTheMouseDoes) {
    editor.loaded(rig_scene(), "/presets/mine.json");
    preview = ui::PreviewFrame{nullptr, 500, 400};
    imgui.frame(ui);
    imgui.frame(ui);
    const Light before = editor.scene().lights[2];
    ASSERT_TRUE(editor.drag_gizmo(2, GizmoHandle::Aim, 30, 0));
    EXPECT_EQ(editor.scene().lights[2].position, before.position);
    EXPECT_NE(editor.scene().lights[2].direction, before.direction);
    EXPECT_EQ(editor.selected_light(), 2);
    EXPECT_FALSE(editor.drag_gizmo(1, GizmoHandle::Aim, 30, 0)) << "a point light has no aim";
    EXPECT_FALSE(editor.drag_gizmo(0, GizmoHandle::Position, 30, 0)) << "a directional light has no position";
    EXPECT_FALSE(editor.drag_gizmo(7, GizmoHandle::Position, 30, 0));
}

TEST_F(EditorFixture, ADroppedFileOpensByItsKind) {
    imgui.frame(ui);
    editor.drop({"/in/other.json"});
    imgui.frame(ui);
    EXPECT_EQ(last.open, std::filesystem::path("/in/other.json")) << "a clean editor opens at once";
    editor.drop({"/in/teapot.OBJ", "/in/shot.png", "/in/brass.mtl"});
    imgui.frame(ui);
    EXPECT_EQ(last.load_obj, std::filesystem::path("/in/teapot.OBJ"));
    EXPECT_EQ(last.dropped_png, std::filesystem::path("/in/shot.png"));
    ASSERT_TRUE(last.apply_material.has_value());
    EXPECT_EQ(last.apply_material->path, std::filesystem::path("/in/brass.mtl"));
    EXPECT_FALSE(last.apply_material->with_lights);

    const std::size_t steps = editor.history().size();
    editor.drop({"/in/wood.JPG"});
    imgui.frame(ui);
    EXPECT_EQ(editor.scene().material.diffuse_texture, "/in/wood.JPG");
    EXPECT_EQ(editor.history().size(), steps + 1);
    press_key('Z', true);
    EXPECT_EQ(editor.scene().material.diffuse_texture, "");

    const Scene before = editor.scene();
    editor.drop({"/in/notes.txt"});
    imgui.frame(ui);
    EXPECT_EQ(editor.scene(), before);
    EXPECT_NE(editor.status().find("/in/notes.txt: cannot open a \".txt\" file"), std::string::npos) << editor.status();
}

TEST_F(EditorFixture, ThePanelsReflowWithTheWindowAndTheSplitsDrag) {
    for (const ImVec2 size : {ImVec2(1280, 800), ImVec2(1024, 640), ImVec2(1920, 1080), ImVec2(3840, 2160)}) {
        ImGui::GetIO().DisplaySize = size;
        imgui.frame(ui);
        imgui.frame(ui);
        for (const char* panel : {"Light", "Material", "Preview", "Presets", "View", "Stats"}) {
            const ui::Rect r = imgui.rect(std::string(panel) + "/panel");
            EXPECT_TRUE((ui::Rect{0, 0, size.x, size.y}.contains(r))) << panel << " at " << size.x << "x" << size.y;
            EXPECT_GT(r.width(), 200) << panel << " at " << size.x;
        }
    }
    ImGui::GetIO().DisplaySize = ImVec2(1280, 800);
    imgui.frame(ui);
    imgui.frame(ui);
    const ui::Rect gap = imgui.rect("##layout/splitter left");
    ASSERT_GT(gap.x1, gap.x0);
    const float light_width = imgui.rect("Light/panel").width();
    imgui.drag(ui, ImGuiHarness::centre(gap), ImVec2(ImGuiHarness::centre(gap).x + 80, ImGuiHarness::centre(gap).y), 6);
    EXPECT_NEAR(imgui.rect("Light/panel").width(), light_width + 80, 1.0f);
    EXPECT_NE(editor.layout_splits(), ui::LayoutSplits{});
    editor.reset_layout();
    imgui.frame(ui);
    EXPECT_NEAR(imgui.rect("Light/panel").width(), light_width, 0.01f);
}

TEST_F(EditorFixture, CtrlEExportsTheMaterialInTheFormatChosen) {
    imgui.frame(ui);
    press_key('E', true);
    imgui.frame(ui);
    const ui::Rect glsl = imgui.rect("Export material/export GLSL / C++ constants");
    ASSERT_GT(glsl.x1, glsl.x0) << "Ctrl+E opened no dialog";
    imgui.click(ui, ImGuiHarness::centre(glsl));
    press_key(ui::keys::kEnter);
    ASSERT_TRUE(last.export_material.has_value());
    EXPECT_EQ(last.export_material->format, ui::ExportKind::Glsl);
    EXPECT_EQ(last.export_material->path, std::filesystem::path("/presets/mine.glsl")) << "named after the file";
    // Esc cancels it.
    last.export_material.reset();
    press_key('E', true);
    imgui.frame(ui);
    press_key(ui::keys::kEscape);
    press_key(ui::keys::kEnter);
    EXPECT_FALSE(last.export_material.has_value());
}

TEST_F(EditorFixture, F1ShowsEveryShortcutAndEscClosesIt) {
    imgui.frame(ui);
    press_key(ui::keys::kF1);
    EXPECT_TRUE(editor.shortcuts_shown());
    imgui.frame(ui);
    const ui::Rect overlay = imgui.rect("Shortcuts (F1 or Esc to close)/panel");
    EXPECT_GT(overlay.width(), 300);
    EXPECT_TRUE((ui::Rect{0, 0, 1280, 800}.contains(overlay)));
    press_key(ui::keys::kEscape);
    EXPECT_FALSE(editor.shortcuts_shown());
    press_key(ui::keys::kF1);
    press_key(ui::keys::kF1);
    EXPECT_FALSE(editor.shortcuts_shown()) << "F1 again closes it";
}

// The Open dialog's file browser, over a listing the test makes up: presets and screenshots
// only, folders first, ".." to go up; arrows and Enter, or a double click, open.
TEST_F(EditorFixture, TheOpenDialogBrowsesFoldersByKeyboardAndMouse) {
    std::vector<std::filesystem::path> listed;
    editor.set_directory_lister([&](const std::filesystem::path& folder) {
        listed.push_back(folder);
        ui::DirListing l;
        if (folder == "/user/presets") {
            l.entries = {{"sub", true}, {"gold.json", false}, {"notes.txt", false}, {"shot.PNG", false}};
        } else if (folder == "/user/presets/sub") {
            l.entries = {{"brass.json", false}};
        }
        return l;
    });
    imgui.frame(ui);
    press_key('O', true);
    imgui.frame(ui);
    ASSERT_EQ(listed, (std::vector<std::filesystem::path>{"/user/presets"}));
    EXPECT_GT(imgui.rect("Open preset/entry gold.json").x1, 0);
    EXPECT_GT(imgui.rect("Open preset/entry shot.PNG").x1, 0);
    EXPECT_EQ(imgui.rect("Open preset/entry notes.txt").x1, -1) << "a .txt is no preset";
    // Down: ".." then "sub/"; Enter goes into it.
    press_key(ui::keys::kDown);
    press_key(ui::keys::kDown);
    press_key(ui::keys::kEnter);
    imgui.frame(ui);
    ASSERT_EQ(listed.back(), std::filesystem::path("/user/presets/sub"));
    EXPECT_FALSE(last.open.has_value());
    press_key(ui::keys::kDown);
    press_key(ui::keys::kDown);  // brass.json, after ".."
    press_key(ui::keys::kEnter);
    ASSERT_TRUE(last.open.has_value());
    EXPECT_EQ(*last.open, std::filesystem::path("/user/presets/sub/brass.json"));

    // The mouse: a double click on a file opens it.
    last.open.reset();
    press_key('O', true);
    imgui.frame(ui);
    const ui::Rect gold = imgui.rect("Open preset/entry gold.json");
    ASSERT_GT(gold.x1, gold.x0);
    ImGuiIO& io = ImGui::GetIO();
    io.MousePos = ImGuiHarness::centre(gold);
    imgui.frame(ui);
    for (int i = 0; i < 2; ++i) {
        io.MouseDown[0] = true;
        imgui.frame(ui);
        io.MouseDown[0] = false;
        imgui.frame(ui);
    }
    ASSERT_TRUE(last.open.has_value());
    EXPECT_EQ(*last.open, std::filesystem::path("/user/presets/gold.json"));
}

// A handle's drag ends with undo (it would write its light back over the state undo brings),
// and a click that grabbed a handle picks no material on the model.
TEST_F(EditorFixture, UndoEndsAHandlesDragAndAGrabIsNoPick) {
    editor.loaded(rig_scene(), "/presets/mine.json");
    editor.obj_shown(std::filesystem::path("/m.obj"), {NamedMaterial{"skin", Material{}}}, {10}, 0);
    preview = ui::PreviewFrame{nullptr, 500, 400};
    imgui.frame(ui);
    imgui.frame(ui);
    const Scene before = editor.scene();
    const ui::Rect r = imgui.rect("Preview/light 2 position");
    const ImVec2 at = ImGuiHarness::centre(r);
    ImGuiIO& io = ImGui::GetIO();
    io.MousePos = at;
    imgui.frame(ui);
    io.MouseDown[0] = true;
    imgui.frame(ui);
    io.MousePos = ImVec2(at.x + 40, at.y);
    imgui.frame(ui);
    imgui.frame(ui);  // the first move is one step (committed at release), so undo has one to take back
    ASSERT_NE(editor.scene().lights[1].position, before.lights[1].position);
    editor.key_pressed('Z', true, false);
    imgui.frame(ui);
    const glm::vec3 undone = editor.scene().lights[1].position;
    io.MousePos = ImVec2(at.x + 80, at.y);
    imgui.frame(ui);
    io.MouseDown[0] = false;
    imgui.frame(ui);
    EXPECT_EQ(editor.scene().lights[1].position, undone) << "the drag went on after undo";
    // A click on a handle: the light is selected, no material is picked.
    last.pick.reset();
    imgui.click(ui, ImGuiHarness::centre(imgui.rect("Preview/light 3 position")));
    EXPECT_EQ(editor.selected_light(), 2);
    EXPECT_FALSE(last.pick.has_value()) << "a grab picked the material under the handle";
}

// In Open, a path typed after an entry was selected is what Enter opens.
TEST_F(EditorFixture, AFileTypedInTheBrowserWinsOverTheEntrySelected) {
    editor.set_directory_lister([](const std::filesystem::path&) {
        ui::DirListing l;
        l.entries = {{"gold.json", false}};
        return l;
    });
    imgui.frame(ui);
    press_key('O', true);
    imgui.frame(ui);
    const ui::Rect gold = imgui.rect("Open preset/entry gold.json");
    ASSERT_GT(gold.x1, gold.x0);
    imgui.click(ui, ImGuiHarness::centre(gold));
    const ui::Rect field = imgui.rect("Open preset/file");
    imgui.click(ui, ImVec2(field.x1 - 40, ImGuiHarness::centre(field).y));
    ImGui::GetIO().AddInputCharacter('x');
    imgui.frame(ui);
    press_key(ui::keys::kEnter);
    ASSERT_TRUE(last.open.has_value());
    EXPECT_EQ(last.open->filename(), std::filesystem::path("gold.jsonx"));
}

// Save As's other field (the OBJ's materials folder) keeps its keys: Down there moves no
// selection in the browser and leaves the path alone.
TEST_F(EditorFixture, KeysTypedInSaveAsFolderFieldStayThere) {
    editor.set_directory_lister([](const std::filesystem::path&) {
        ui::DirListing l;
        l.entries = {{"gold.json", false}};
        return l;
    });
    editor.obj_shown(std::filesystem::path("/m.obj"), {NamedMaterial{"skin", Material{}}}, {10}, 0);
    imgui.frame(ui);
    press_key('S', true, true);
    imgui.frame(ui);
    const ui::Rect field = imgui.rect("Save preset as/folder field");
    ASSERT_GT(field.x1, field.x0);
    imgui.click(ui, ImGuiHarness::centre(field));
    press_key(ui::keys::kDown);
    EXPECT_EQ(editor.file_browser().selected(), -1) << "Down in the folder field moved the browser";
    // In the path field, Down does move it.
    imgui.click(ui, ImGuiHarness::centre(imgui.rect("Save preset as/file")));
    press_key(ui::keys::kDown);
    EXPECT_EQ(editor.file_browser().selected(), 0);
    EXPECT_FALSE(last.save.has_value());
    press_key(ui::keys::kEscape);
}

}  // namespace
}  // namespace phonglab

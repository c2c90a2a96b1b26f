#include "ui/history.hpp"

#include <gtest/gtest.h>

namespace phonglab {
namespace {

TEST(History, OneStepPerCommitUndoRedoAndTheCameraStaysPut) {
    Scene scene;
    ui::History history(scene);
    EXPECT_FALSE(history.can_undo());
    EXPECT_FALSE(history.commit(scene)) << "nothing changed";

    scene.material.shininess = 64;
    EXPECT_TRUE(history.commit(scene));
    scene.lights[0].diffuse = {2, 2, 2};
    EXPECT_TRUE(history.commit(scene));
    scene.camera.azimuth_deg = 40;  // view state: no step of its own
    EXPECT_FALSE(history.commit(scene));

    EXPECT_TRUE(history.undo(scene));
    EXPECT_EQ(scene.lights[0].diffuse, Light{}.diffuse);
    EXPECT_EQ(scene.material.shininess, 64);
    EXPECT_EQ(scene.camera.azimuth_deg, 40) << "undo must not move the camera";
    EXPECT_TRUE(history.undo(scene));
    EXPECT_EQ(scene.material.shininess, 32);
    EXPECT_FALSE(history.undo(scene));
    EXPECT_TRUE(history.redo(scene));
    EXPECT_EQ(scene.material.shininess, 64);

    // A new edit after an undo drops what could be redone.
    scene.material.diffuse = {0, 1, 0};
    EXPECT_TRUE(history.commit(scene));
    EXPECT_FALSE(history.can_redo());
}

// A model's materials arrive in every step: undo goes back through the edits, not past the load.
TEST(History, AModelsMaterialsAreInEveryStep) {
    Scene scene;
    ui::History history(scene);
    scene.material.shininess = 64;
    ASSERT_TRUE(history.commit(scene));
    const std::vector<NamedMaterial> materials = {{"red", Material{}}, {"blue", Material{}}};
    history.set_mesh_materials(materials);
    scene.mesh_materials = materials;
    EXPECT_FALSE(history.commit(scene)) << "their arrival is no step";
    scene.mesh_materials[1].material.diffuse = {0, 0, 1};
    EXPECT_TRUE(history.commit(scene)) << "an edit of one of them is";
    EXPECT_TRUE(history.undo(scene));
    EXPECT_EQ(scene.mesh_materials, materials);
    EXPECT_TRUE(history.undo(scene));
    EXPECT_EQ(scene.material.shininess, 32);
    EXPECT_EQ(scene.mesh_materials, materials);
}

TEST(History, KeepsAtMostItsLimit) {
    Scene scene;
    ui::History history(scene, 4);
    for (int i = 1; i <= 10; ++i) {
        scene.material.shininess = float(i);
        history.commit(scene);
    }
    EXPECT_EQ(history.size(), 4u);
    int undone = 0;
    while (history.undo(scene)) ++undone;
    EXPECT_EQ(undone, 3);
    EXPECT_EQ(scene.material.shininess, 7.0f);
}

}  // namespace
}  // namespace phonglab

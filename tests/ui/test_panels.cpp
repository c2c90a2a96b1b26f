// Panel logic with ImGui and no backend: feed input, run frames, assert on the parameters.
#include "tests/support/imgui_harness.hpp"

#include "core/scene/params.hpp"
#include "core/scene/quality_budget.hpp"
#include "ui/direction.hpp"
#include "ui/panels.hpp"
#include "ui/preview_panel.hpp"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

namespace phonglab {
namespace {

using testing::ImGuiHarness;

TEST(LightPanel, DraggingTheIntensityScalesTheColourKeepingItsHue) {
    ImGuiHarness imgui;
    Light light;
    light.diffuse = {1.0f, 0.5f, 0.25f};
    bool changed = false;
    const auto ui = [&] { ImGuiHarness::in_window("Light", [&] { changed |= ui::draw_light_panel(light); }); };
    imgui.frame(ui);
    const ui::Rect r = imgui.rect("Light/s_d diffuse/intensity");
    ASSERT_GT(r.x1, r.x0) << "the intensity slider was not drawn";
    imgui.drag(ui, ImGuiHarness::centre(r), ImVec2(r.x1 - 2, ImGuiHarness::centre(r).y));
    EXPECT_TRUE(changed);
    EXPECT_GT(light.diffuse.x, 1.5f) << "dragging right should raise the intensity above 1 (HDR)";
    EXPECT_NEAR(light.diffuse.y / light.diffuse.x, 0.5f, 1e-5f);
    EXPECT_NEAR(light.diffuse.z / light.diffuse.x, 0.25f, 1e-5f);
    EXPECT_LE(light.diffuse.x, float(kMaxColourComponent));
    EXPECT_EQ(light.specular, Light{}.specular) << "another parameter moved";
}

TEST(LightPanel, DraggingOnTheSphereWidgetMovesTheLight) {
    ImGuiHarness imgui;
    Light light;
    const auto ui = [&] { ImGuiHarness::in_window("Light", [&] { ui::draw_light_panel(light); }); };
    imgui.frame(ui);
    const ui::Rect r = imgui.rect("Light/##light_direction");
    ASSERT_GT(r.x1, r.x0);
    const ImVec2 c = ImGuiHarness::centre(r);
    const float radius = (r.x1 - r.x0) / 2;
    // Press in the middle (the light straight at the camera), drag half-way to the right edge.
    imgui.drag(ui, c, ImVec2(c.x + radius * 0.5f, c.y));
    const glm::dvec3 d = glm::normalize(glm::dvec3(light.direction));
    EXPECT_NEAR(d.x, 0.5, 0.03);
    EXPECT_NEAR(d.y, 0.0, 0.03);
    EXPECT_GT(d.z, 0.8);
}

TEST(LightPanel, AzimuthSliderTurnsTheLightTowardsPlusX) {
    ImGuiHarness imgui;
    Light light;
    light.direction = {0, 0, 1};
    const auto ui = [&] { ImGuiHarness::in_window("Light", [&] { ui::draw_light_panel(light); }); };
    imgui.frame(ui);
    const ui::Rect r = imgui.rect("Light/azimuth");
    ASSERT_GT(r.x1, r.x0);
    // The item's rectangle holds the slider frame and its label: press near the left end of
    // the frame (about -180 degrees), then drag a little right: the azimuth rises, so the light
    // swings from behind (-z) round through -x.
    const ImVec2 c = ImGuiHarness::centre(r);
    imgui.drag(ui, ImVec2(r.x0 + 1, c.y), ImVec2(r.x0 - 500, c.y));
    glm::dvec3 d = glm::normalize(glm::dvec3(light.direction));
    EXPECT_NEAR(d.z, -1.0, 1e-6) << "azimuth -180: the light is straight behind";
    imgui.drag(ui, ImVec2(r.x0 + 1, c.y), ImVec2(r.x0 + 40, c.y));
    d = glm::normalize(glm::dvec3(light.direction));
    EXPECT_LT(d.x, -0.05) << "azimuth a little above -180: towards -x";
    EXPECT_NEAR(d.y, 0.0, 1e-6) << "elevation untouched";
    EXPECT_NEAR(ui::angles_of(glm::dvec3(1, 0, 1)).azimuth_deg, 45.0, 1e-12);
}

TEST(Direction, DiscMapsToHemispheresAndSnapsToTheHorizon) {
    const glm::dvec3 front = ui::direction_from_disc(0.6, 0.0, false);
    EXPECT_NEAR(front.z, 0.8, 1e-12);
    const glm::dvec3 back = ui::direction_from_disc(0.6, 0.0, true);
    EXPECT_NEAR(back.z, -0.8, 1e-12);
    const glm::dvec3 outside = ui::direction_from_disc(3.0, 4.0, false);
    EXPECT_NEAR(outside.x, 0.6, 1e-12);
    EXPECT_NEAR(outside.y, 0.8, 1e-12);
    EXPECT_EQ(outside.z, 0.0);
    for (double az : {-170.0, -45.0, 0.0, 30.0, 120.0}) {
        for (double el : {-80.0, 0.0, 45.0}) {
            const ui::Angles a = ui::angles_of(ui::direction_of({az, el}));
            EXPECT_NEAR(a.azimuth_deg, az, 1e-9);
            EXPECT_NEAR(a.elevation_deg, el, 1e-9);
        }
    }
}

// A rect light's edges as width, height, facing and spin, and back: the same edges (at right
// angles), facing u x v; spin 0 lays u horizontal (+x for a light facing straight down).
TEST(RectFrame, EdgesRoundTripThroughSizeFacingAndSpin) {
    glm::dvec3 u, v;
    ui::rect_edges_of(ui::RectFrame{}, u, v);  // 1 x 1, facing +z, spin 0
    EXPECT_NEAR(glm::length(glm::cross(u, v) - glm::dvec3(0, 0, 1)), 0.0, 1e-12);
    ui::RectFrame down;
    down.facing = {0.0, -90.0};
    ui::rect_edges_of(down, u, v);
    EXPECT_NEAR(glm::length(u - glm::dvec3(1, 0, 0)), 0.0, 1e-12) << "spin 0 facing down: u along +x";
    EXPECT_NEAR(glm::length(v - glm::dvec3(0, 0, 1)), 0.0, 1e-12) << "the default edges of a new rect light";
    for (const double az : {-150.0, 0.0, 70.0}) {
        for (const double el : {-60.0, 0.0, 30.0}) {
            for (const double spin : {-120.0, 0.0, 45.0}) {
                const ui::RectFrame frame{2.5, 0.4, {az, el}, spin};
                ui::rect_edges_of(frame, u, v);
                EXPECT_NEAR(glm::dot(u, v), 0.0, 1e-12);
                EXPECT_NEAR(glm::length(glm::normalize(glm::cross(u, v)) - ui::direction_of({az, el})), 0.0, 1e-12);
                const ui::RectFrame back = ui::rect_frame_of(u, v);
                EXPECT_NEAR(back.width, 2.5, 1e-12);
                EXPECT_NEAR(back.height, 0.4, 1e-12);
                EXPECT_NEAR(back.facing.azimuth_deg, az, 1e-9);
                EXPECT_NEAR(back.facing.elevation_deg, el, 1e-9);
                EXPECT_NEAR(back.spin_deg, spin, 1e-9);
            }
        }
    }
}

// The Material panel alone in a window, its shininess slider found after a first frame.
struct ShininessSlider : ::testing::Test {
    ImGuiHarness imgui;
    Material material;
    TermSwitches terms;
    std::function<void()> ui = [this] {
        ImGuiHarness::in_window("Material", [this] { ui::draw_material_panel(material, terms); });
    };
    ui::Rect r;
    void SetUp() override {
        imgui.frame(ui);
        r = imgui.rect("Material/sh shininess");
        ASSERT_GT(r.x1, r.x0);
    }
};

TEST_F(ShininessSlider, IsLogarithmicAndClamped) {
    ASSERT_GT(r.x1, r.x0);
    // The travel is 1..2048, logarithmic: half-way along the frame is sqrt(2048) = 45, not 1024
    // (the item's rectangle holds the label too, so its centre lies past the frame's: ~130), and
    // a tenth of the width moves a value 2.1x, where the 0.001..1e5 travel moved it about 7x.
    imgui.click(ui, ImGuiHarness::centre(r));
    EXPECT_GT(material.shininess, 20.0f);
    EXPECT_LT(material.shininess, 250.0f);
    imgui.drag(ui, ImGuiHarness::centre(r), ImVec2(r.x1 + 300, ImGuiHarness::centre(r).y));
    EXPECT_EQ(material.shininess, 2048.0f);
    imgui.drag(ui, ImGuiHarness::centre(r), ImVec2(r.x0 - 300, ImGuiHarness::centre(r).y));
    EXPECT_EQ(material.shininess, 1.0f);
    // The rest of the range is typed (the exact field takes 0 to 1e5): the slider leaves a
    // value outside its travel alone until it is dragged.
    material.shininess = 50000.0f;
    imgui.frame(ui);
    imgui.frame(ui);
    EXPECT_EQ(material.shininess, 50000.0f);
    material.shininess = 0.25f;
    imgui.frame(ui);
    EXPECT_EQ(material.shininess, 0.25f);
}

// Shift during a drag: a tenth of the pointer's move. 60 px of a logarithmic 1..2048 slider is
// a large factor; with shift the same move is a ratio of about 2048^(0.1 * 60 / width).
TEST_F(ShininessSlider, ShiftDragsItInFineSteps) {
    const ImVec2 at = ImGuiHarness::centre(r);
    imgui.click(ui, at);
    const float start = material.shininess;
    imgui.drag(ui, at, ImVec2(at.x + 60, at.y), 6);
    const float coarse = material.shininess / start;
    EXPECT_GT(coarse, 2.0f);
    imgui.click(ui, at);
    ASSERT_EQ(material.shininess, start);
    // Pressed without shift (the value jumps to the pointer, as before), then shift held.
    ImGuiIO& io = ImGui::GetIO();
    io.MousePos = at;
    imgui.frame(ui);
    io.MouseDown[0] = true;
    imgui.frame(ui);
    io.KeyShift = true;
    for (int i = 1; i <= 6; ++i) {
        io.MousePos = ImVec2(at.x + 10.0f * float(i), at.y);
        imgui.frame(ui);
    }
    const float fine = material.shininess / start;
    io.MouseDown[0] = false;
    io.KeyShift = false;
    imgui.frame(ui);
    EXPECT_GT(fine, 1.0f);
    EXPECT_NEAR(std::log(fine), 0.1 * std::log(coarse), 0.35 * 0.1 * std::log(coarse)) << "a tenth as fast";
}

// View's quality: manual, within N levels of the truth, or exact (the smallest budget).
TEST(ViewPanel, QualityIsManualWithinNLevelsOrExact) {
    ImGuiHarness imgui;
    Scene scene;
    const auto ui = [&] { ImGuiHarness::in_window("View", [&] { ui::draw_view_panel(scene); }); };
    imgui.frame(ui);
    EXPECT_EQ(imgui.rect("View/max error").x1, -1) << "manual: no budget slider";
    imgui.click(ui, ImGuiHarness::centre(imgui.rect("View/quality exact")));
    EXPECT_EQ(scene.quality.max_error, kMinErrorBudget);
    imgui.click(ui, ImGuiHarness::centre(imgui.rect("View/quality within")));
    EXPECT_EQ(scene.quality.max_error, 1.0);
    imgui.frame(ui);
    const ui::Rect slider = imgui.rect("View/max error");
    ASSERT_GT(slider.x1, slider.x0);
    // Dragged to its left end the budget stays above the exact one: still "within".
    imgui.drag(ui, ImGuiHarness::centre(slider), ImVec2(slider.x0 - 200, ImGuiHarness::centre(slider).y));
    EXPECT_GT(scene.quality.max_error, kMinErrorBudget);
    EXPECT_LT(scene.quality.max_error, 0.6);
    imgui.click(ui, ImGuiHarness::centre(imgui.rect("View/quality manual")));
    EXPECT_EQ(scene.quality.max_error, 0.0);
}

// A right-click on a colour editor opens its sRGB hex menu (the floats are linear; three.js and
// the web write sRGB hex); without it no such field exists.
TEST(MaterialPanel, ARightClickOnAColourOpensItsSrgbHexField) {
    ImGuiHarness imgui;
    glm::vec3 colour{0.752f, 0.606f, 0.226f};
    const auto ui = [&] {
        ImGuiHarness::in_window("C", [&] { ui::colour_edit("m_d diffuse", colour, "m_d - material diffuse", false); });
    };
    const auto hex_field = [] {
        for (const auto& [name, rect] : ui::ItemLog::instance().items()) {
            if (name.size() > 9 && name.compare(name.size() - 9, 9, "/sRGB hex") == 0) return true;
        }
        return false;
    };
    imgui.frame(ui);
    EXPECT_FALSE(hex_field());
    const ui::Rect r = imgui.rect("C/m_d diffuse");
    ASSERT_GT(r.x1, r.x0);
    imgui.right_click(ui, ImGuiHarness::centre(r));
    EXPECT_TRUE(hex_field());
    EXPECT_EQ(colour, glm::vec3(0.752f, 0.606f, 0.226f)) << "opening the menu changes nothing";
}

TEST(MaterialPanel, ColourEditorClampsToTheTable) {
    ImGuiHarness imgui;
    glm::vec3 colour{0.5f, 0.5f, 0.5f};
    const auto ui = [&] {
        ImGuiHarness::in_window("C", [&] { ui::colour_edit("m_d diffuse", colour, "m_d - material diffuse", false); });
    };
    imgui.frame(ui);
    const ui::Rect r = imgui.rect("C/m_d diffuse");
    ASSERT_GT(r.x1, r.x0);
    // The first drag field is R: drag far to the left, it must stop at 0, not go negative.
    const ImVec2 red(r.x0 + 10, ImGuiHarness::centre(r).y);
    imgui.drag(ui, red, ImVec2(red.x - 2000, red.y), 20);
    EXPECT_EQ(colour.x, 0.0f);
    EXPECT_EQ(colour.y, 0.5f);
}

TEST(PreviewPanel, DragOrbitsWheelZoomsDoubleClickResets) {
    ImGuiHarness imgui;
    Camera camera;
    ui::PreviewResult result;
    const auto ui = [&] {
        ImGuiHarness::in_window("Preview", [&] { result = ui::draw_preview({}, camera); });
    };
    imgui.frame(ui);
    EXPECT_GT(result.wanted_width, 100);
    EXPECT_GT(result.wanted_height, 100);
    const ui::Rect r = imgui.rect("Preview/preview");
    const ImVec2 c = ImGuiHarness::centre(r);
    imgui.drag(ui, c, ImVec2(c.x + 50, c.y + 25));
    EXPECT_NEAR(camera.azimuth_deg, -20.0, 1e-4);  // 0.4 degrees per pixel, drag right turns left
    EXPECT_NEAR(camera.elevation_deg, 10.0, 1e-4);
    ImGui::GetIO().MouseWheel = 2.0f;
    imgui.frame(ui);
    EXPECT_NEAR(camera.distance, 3.0 * 0.81, 1e-9);
    // Double click: two presses within the double-click time.
    ImGuiIO& io = ImGui::GetIO();
    io.MousePos = c;
    for (int i = 0; i < 2; ++i) {
        io.MouseDown[0] = true;
        imgui.frame(ui);
        io.MouseDown[0] = false;
        imgui.frame(ui);
    }
    EXPECT_EQ(camera, Camera{});
}

TEST(Orbit, ElevationStopsShortOfThePoles) {
    Camera c;
    ui::orbit(c, 0, 10000);
    EXPECT_EQ(c.elevation_deg, param_spec(ParamId::CameraElevation).max);
    ui::zoom(c, -1000);
    EXPECT_EQ(c.distance, param_spec(ParamId::CameraDistance).max);
}

TEST(MaterialPanel, TermCheckboxesIsolateATerm) {
    ImGuiHarness imgui;
    Material material;
    TermSwitches terms;
    bool changed = false;
    const auto ui = [&] {
        ImGuiHarness::in_window("Material", [&] { changed |= ui::draw_material_panel(material, terms); });
    };
    imgui.frame(ui);
    for (const char* name : {"term diffuse", "term ambient", "term emissive"}) {
        const ui::Rect r = imgui.rect(std::string("Material/") + name);
        ASSERT_GT(r.x1, r.x0) << name;
        imgui.click(ui, ImVec2(r.x0 + 6, ImGuiHarness::centre(r).y));
    }
    EXPECT_TRUE(changed);
    EXPECT_EQ(terms, (TermSwitches{false, true, false, false})) << "specular alone should remain";
    EXPECT_EQ(material, Material{}) << "switching terms must not touch the material";
}

TEST(LightsPanel, AddDuplicateReorderAndDeleteLights) {
    ImGuiHarness imgui;
    std::vector<Light> lights(1);
    int selected = 0;
    bool changed = false;
    const auto ui = [&] {
        ImGuiHarness::in_window("Light", [&] { changed |= ui::draw_lights_panel(lights, selected); });
    };
    imgui.frame(ui);
    const auto press = [&](const char* name) {
        imgui.frame(ui);
        const ui::Rect r = imgui.rect(std::string("Light/") + name);
        ASSERT_GT(r.x1, r.x0) << name << " was not drawn";
        changed = false;
        imgui.click(ui, ImGuiHarness::centre(r));
    };
    press("add light");
    ASSERT_EQ(lights.size(), 2u);
    EXPECT_TRUE(changed);
    EXPECT_EQ(lights[1].type, LightType::Point);  // the second light is a point light, in view
    EXPECT_EQ(selected, 1);
    press("duplicate light");
    ASSERT_EQ(lights.size(), 3u);
    EXPECT_EQ(lights[2], lights[1]);
    EXPECT_EQ(selected, 2);
    lights[2].diffuse = {0.2f, 0.4f, 0.6f};
    press("light up");
    EXPECT_EQ(selected, 1);
    EXPECT_EQ(lights[1].diffuse, glm::vec3(0.2f, 0.4f, 0.6f));
    press("light 1");
    EXPECT_EQ(selected, 0);
    press("delete light");
    ASSERT_EQ(lights.size(), 2u);
    EXPECT_EQ(lights[0].diffuse, glm::vec3(0.2f, 0.4f, 0.6f));
    // At most kMaxLights: the add button does nothing at the limit.
    lights.assign(std::size_t(kMaxLights), Light{});
    press("add light");
    EXPECT_EQ(lights.size(), std::size_t(kMaxLights));
    EXPECT_FALSE(changed);
    // Deleting every light leaves an empty list (emissive only), and the panel still draws.
    for (int i = 0; i < kMaxLights; ++i) press("delete light");
    EXPECT_TRUE(lights.empty());
    EXPECT_EQ(selected, -1);
    EXPECT_TRUE(validate_lights(lights).ok());
}

TEST(LightsPanel, TheSpotConeCannotInvert) {
    ImGuiHarness imgui;
    Light light;
    light.type = LightType::Spot;
    const auto ui = [&] { ImGuiHarness::in_window("Light", [&] { ui::draw_light_panel(light); }); };
    imgui.frame(ui);
    const ui::Rect r = imgui.rect("Light/k_c k_l k_q");
    ASSERT_GT(r.x1, r.x0) << "a spot shows its attenuation";
    // Drag k_c far to the left: it stops at the minimum, never 0.
    const ImVec2 kc(r.x0 + 10, ImGuiHarness::centre(r).y);
    imgui.drag(ui, kc, ImVec2(kc.x - 3000, kc.y), 20);
    EXPECT_EQ(light.attenuation.x, float(kMinConstantAttenuation));
    light.inner_deg = 80.0f;
    light.outer_deg = 10.0f;
    imgui.frame(ui);
    EXPECT_LE(light.inner_deg, light.outer_deg);
    std::vector<Light> one{light};
    EXPECT_TRUE(validate_lights(one).ok());
}

TEST(LightMarkers, ProjectWherePixelsAre) {
    Camera camera;  // eye (0, 0, 3) looking at the origin
    const auto centre = ui::project_to_picture(camera, {0, 0, 0}, 200, 100);
    ASSERT_TRUE(centre);
    EXPECT_NEAR(centre->x, 100.0f, 1e-3f);
    EXPECT_NEAR(centre->y, 50.0f, 1e-3f);
    const auto up = ui::project_to_picture(camera, {0, 0.5f, 0}, 200, 100);
    ASSERT_TRUE(up);
    EXPECT_LT(up->y, 50.0f);  // y down in the picture
    EXPECT_FALSE(ui::project_to_picture(camera, {0, 0, 4}, 200, 100));  // behind the eye
}

}  // namespace
}  // namespace phonglab

namespace phonglab {
namespace {

// A light marker is faint where the model hides its light: inside the model's bounding sphere,
// or behind it from the eye; in front of it or beside it, it is drawn as it is.
TEST(LightMarkers, TheModelHidesTheLightsInsideAndBehindIt) {
    const glm::dvec3 eye(0.0, 0.0, 3.0), centre(0.0);
    EXPECT_TRUE(ui::hidden_by_model(eye, {0.2, 0.1, 0.3}, centre, 1.0));    // inside
    EXPECT_TRUE(ui::hidden_by_model(eye, {0.3, 0.2, -2.0}, centre, 1.0));   // behind
    EXPECT_FALSE(ui::hidden_by_model(eye, {0.3, 0.2, 1.6}, centre, 1.0));   // in front
    EXPECT_FALSE(ui::hidden_by_model(eye, {2.0, 0.0, -1.0}, centre, 1.0));  // behind, but seen past the silhouette
    EXPECT_TRUE(ui::hidden_by_model(eye, {1.4, 0.0, -1.0}, centre, 1.0));   // just behind the silhouette (0.99 from the line)
    EXPECT_FALSE(ui::hidden_by_model(eye, {0.0, 0.0, -2.0}, {5.0, 0.0, 0.0}, 1.0));  // the model elsewhere
    EXPECT_TRUE(ui::hidden_by_model(eye, {0.0, 0.0, -3.0}, centre, 0.5));   // a smaller model still in the way
}

}  // namespace
}  // namespace phonglab

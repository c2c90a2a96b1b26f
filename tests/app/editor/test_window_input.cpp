// The window's input fed to Dear ImGui a frame at a time: a tap between two frames, or a press,
// drag and release within one, reaches the UI as it happened.
#include "app/editor/window_input.hpp"

#include <GLFW/glfw3.h>
#include <imgui.h>

#include <gtest/gtest.h>

namespace phonglab {
namespace {

using Kind = KeyQueue::Event::Kind;

struct WindowInput : ::testing::Test {
    void SetUp() override { ImGui::CreateContext(); }
    void TearDown() override { ImGui::DestroyContext(); }
    ImGuiIO& io() { return ImGui::GetIO(); }
    KeyQueue queue;
};

TEST_F(WindowInput, AKeyTappedBetweenTwoFramesIsDownForOneFrameThenUp) {
    queue.push({Kind::Key, GLFW_KEY_ENTER, true});
    queue.push({Kind::Key, GLFW_KEY_ENTER, false});
    queue.feed(io());
    EXPECT_TRUE(io().KeysDown[GLFW_KEY_ENTER]) << "the press is its own frame";
    EXPECT_TRUE(queue.pending());
    queue.feed(io());
    EXPECT_FALSE(io().KeysDown[GLFW_KEY_ENTER]);
    EXPECT_FALSE(queue.pending());
}

TEST_F(WindowInput, APressDragAndReleaseInOneFrameArePressThenDragThenRelease) {
    queue.push({Kind::Move, 0, false, 10, 20});
    queue.push({Kind::Button, 0, true});
    queue.push({Kind::Move, 0, false, 30, 20});
    queue.push({Kind::Move, 0, false, 50, 20});  // merges with the one before
    queue.push({Kind::Button, 0, false});
    queue.feed(io());
    EXPECT_TRUE(io().MouseDown[0]);
    EXPECT_EQ(io().MousePos.x, 10.0f) << "pressed where the pointer was then";
    queue.feed(io());
    EXPECT_TRUE(io().MouseDown[0]);
    EXPECT_EQ(io().MousePos.x, 50.0f) << "dragged";
    queue.feed(io());
    EXPECT_FALSE(io().MouseDown[0]);
    EXPECT_FALSE(queue.pending());
}

TEST_F(WindowInput, CtrlAndALetterTypedFastAreAShortcutDownTogether) {
    queue.push({Kind::Key, GLFW_KEY_LEFT_CONTROL, true});
    queue.push({Kind::Key, GLFW_KEY_A, true, 0, 0, true});
    queue.push({Kind::Key, GLFW_KEY_A, false});
    queue.push({Kind::Key, GLFW_KEY_LEFT_CONTROL, false});
    queue.feed(io());
    EXPECT_TRUE(io().KeyCtrl);
    EXPECT_FALSE(io().KeysDown[GLFW_KEY_A]) << "one press a frame";
    queue.feed(io());
    EXPECT_TRUE(io().KeyCtrl);
    EXPECT_TRUE(io().KeysDown[GLFW_KEY_A]);
    ASSERT_EQ(queue.presses.size(), 2U) << "the shortcuts get each press in its frame";
    EXPECT_EQ(queue.presses[1].key, GLFW_KEY_A);
    queue.feed(io());
    EXPECT_FALSE(io().KeysDown[GLFW_KEY_A]);
    EXPECT_FALSE(io().KeyCtrl);
}

// xdotool's "keydown shift click 1 keyup shift" on a slow frame: all four events arrive between
// two frames. The release that makes the click must still see shift held.
TEST_F(WindowInput, AModifierHeldOverAClickIsHeldInTheFramesThatSeeTheClick) {
    queue.push({Kind::Key, GLFW_KEY_LEFT_SHIFT, true});
    queue.push({Kind::Button, 0, true});
    queue.push({Kind::Button, 0, false});
    queue.push({Kind::Key, GLFW_KEY_LEFT_SHIFT, false});
    queue.feed(io());
    EXPECT_TRUE(io().MouseDown[0]);
    EXPECT_TRUE(io().KeyShift);
    queue.feed(io());
    EXPECT_FALSE(io().MouseDown[0]) << "released: Dear ImGui's click";
    EXPECT_TRUE(io().KeyShift) << "shift was let go after the button, so it waits for the next frame";
    queue.feed(io());
    EXPECT_FALSE(io().KeyShift);
    EXPECT_FALSE(queue.pending());
}

// A modifier let go before the button: the click that follows is a plain one.
TEST_F(WindowInput, AModifierLetGoBeforeTheReleaseIsUpForTheClick) {
    queue.push({Kind::Key, GLFW_KEY_LEFT_CONTROL, true});
    queue.push({Kind::Button, 0, true});
    queue.feed(io());
    EXPECT_TRUE(io().KeyCtrl);
    queue.push({Kind::Key, GLFW_KEY_LEFT_CONTROL, false});
    queue.push({Kind::Button, 0, false});
    queue.feed(io());
    EXPECT_FALSE(io().MouseDown[0]);
    EXPECT_FALSE(io().KeyCtrl);
    EXPECT_FALSE(queue.pending());
}

TEST_F(WindowInput, TextGoesThroughAndALostFocusReleasesWhatWasHeld) {
    queue.push({Kind::Char, 'h'});
    queue.push({Kind::Char, 'i'});
    queue.push({Kind::Key, GLFW_KEY_LEFT_SHIFT, true});
    queue.feed(io());
    EXPECT_EQ(io().InputQueueCharacters.Size, 2);
    EXPECT_TRUE(io().KeyShift);
    queue.push({Kind::Focus, 0, false});
    queue.feed(io());
    EXPECT_FALSE(io().KeyShift) << "no release comes once the focus is elsewhere";
}

TEST_F(WindowInput, ScrollsAddUpAndTheWheelIsFedOnce) {
    queue.push({Kind::Scroll, 0, false, 0, 1});
    queue.push({Kind::Scroll, 0, false, 0, 2});
    queue.feed(io());
    EXPECT_EQ(io().MouseWheel, 3.0f);
}

}  // namespace
}  // namespace phonglab

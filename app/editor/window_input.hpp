// The window's input as GLFW reports it, queued, and fed to Dear ImGui a frame at a time so that
// no tap is lost. Dear ImGui 1.86 samples the state of each key and button once a frame (its GLFW
// backend polls the buttons and the pointer then), so a press and release between two frames
// vanish, and a press, a drag and a release in one frame become a click where the drag ended.
// Here every event waits its turn: each frame takes the queue's events in order until one would
// change a key or button already changed this frame, press a second key, change a key or move
// the pointer after a button changed, move the pointer again, or release a button after the
// pointer moved (as Dear ImGui 1.87's "trickled" input queue does). The key presses a frame
// takes also go to the editor's shortcuts (ui::Editor::key_pressed), in the same frame.
#pragma once

#include <deque>
#include <string>
#include <vector>

struct GLFWwindow;
struct ImGuiIO;

namespace phonglab {

struct KeyQueue {
    struct Press {
        int key;
        bool ctrl, shift;
    };
    std::vector<Press> presses;  // for the shortcuts: the presses feed() gave Dear ImGui, taken every frame
    bool focus_gained = false;   // the window got the focus back: look at the open file
    std::vector<std::string> dropped;  // files dropped on the window since the last frame

    // One event for Dear ImGui.
    struct Event {
        enum class Kind : unsigned char { Key, Char, Button, Move, Scroll, Focus } kind;
        int code = 0;       // Key: the GLFW key; Char: the code point; Button: the button
        bool down = false;  // Key, Button: pressed; Focus: gained
        double x = 0, y = 0;  // Move: the pointer (-FLT_MAX when it left); Scroll: the offsets
        bool ctrl = false, shift = false;  // Key: the modifiers as GLFW gave them
    };
    std::deque<Event> events;
    void push(const Event& e);  // consecutive moves and scrolls merge

    // Feeds one frame's share of the queue to `io` (after the backend's NewFrame, whose polled
    // pointer and buttons it replaces) and keeps the rest for the next frames.
    void feed(ImGuiIO& io);
    bool pending() const { return !events.empty() || !dropped.empty(); }

private:
    bool keys_down_[512] = {};
    bool buttons_down_[5] = {};
    float pointer_x_ = -3.402823466e+38f, pointer_y_ = -3.402823466e+38f;
};

// Makes `queue` the window's user pointer and installs the key, character, button, pointer,
// scroll, focus and drop callbacks that fill it (Dear ImGui's backend installs none of its own).
void listen_for_keys(GLFWwindow* window, KeyQueue& queue);
// Removes the user pointer again, before the window or the queue goes.
void stop_listening(GLFWwindow* window);

}  // namespace phonglab

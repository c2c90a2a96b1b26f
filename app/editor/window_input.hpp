// Key presses and focus changes as GLFW reports them, queued for the editor's loop (shortcuts run
// from these: see ui::Editor::key_pressed).
#pragma once

#include <vector>

struct GLFWwindow;

namespace phonglab {

struct KeyQueue {
    struct Press {
        int key;
        bool ctrl, shift;
    };
    std::vector<Press> presses;
    bool focus_gained = false;  // the window got the focus back: look at the open file
};

// Makes `queue` the window's user pointer and installs the key and focus callbacks that fill it
// (before ImGui's backend, which chains to them).
void listen_for_keys(GLFWwindow* window, KeyQueue& queue);
// Removes the user pointer again, before the window or the queue goes.
void stop_listening(GLFWwindow* window);

}  // namespace phonglab

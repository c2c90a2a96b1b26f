#include "app/editor/window_input.hpp"

#include "ui/editor.hpp"

#include <GLFW/glfw3.h>

namespace phonglab {
namespace {

static_assert(ui::keys::kF12 == GLFW_KEY_F12 && ui::keys::kEscape == GLFW_KEY_ESCAPE &&
              ui::keys::kEnter == GLFW_KEY_ENTER && GLFW_KEY_S == 'S' && GLFW_KEY_Z == 'Z');

void on_focus(GLFWwindow* window, int focused) {
    auto* queue = static_cast<KeyQueue*>(glfwGetWindowUserPointer(window));
    if (queue && focused) queue->focus_gained = true;
}

void on_key(GLFWwindow* window, int key, int, int action, int mods) {
    if (action != GLFW_PRESS) return;
    auto* queue = static_cast<KeyQueue*>(glfwGetWindowUserPointer(window));
    if (queue) {
        queue->presses.push_back(
            {key, (mods & GLFW_MOD_CONTROL) != 0, (mods & GLFW_MOD_SHIFT) != 0});
    }
}

}  // namespace

void listen_for_keys(GLFWwindow* window, KeyQueue& queue) {
    glfwSetWindowUserPointer(window, &queue);
    glfwSetKeyCallback(window, on_key);
    glfwSetWindowFocusCallback(window, on_focus);
}

void stop_listening(GLFWwindow* window) { glfwSetWindowUserPointer(window, nullptr); }

}  // namespace phonglab

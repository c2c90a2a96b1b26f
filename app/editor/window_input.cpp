#include "app/editor/window_input.hpp"

#include "ui/editor.hpp"

#include <GLFW/glfw3.h>
#include <imgui.h>

#include <algorithm>
#include <cfloat>
#include <iterator>

namespace phonglab {
namespace {

static_assert(ui::keys::kF12 == GLFW_KEY_F12 && ui::keys::kF1 == GLFW_KEY_F1 && ui::keys::kUp == GLFW_KEY_UP &&
              ui::keys::kDown == GLFW_KEY_DOWN && ui::keys::kEscape == GLFW_KEY_ESCAPE &&
              ui::keys::kEnter == GLFW_KEY_ENTER && GLFW_KEY_S == 'S' && GLFW_KEY_Z == 'Z');

using Kind = KeyQueue::Event::Kind;

KeyQueue* queue_of(GLFWwindow* window) { return static_cast<KeyQueue*>(glfwGetWindowUserPointer(window)); }

void on_focus(GLFWwindow* window, int focused) {
    if (KeyQueue* queue = queue_of(window)) {
        if (focused) queue->focus_gained = true;
        queue->push({Kind::Focus, 0, focused != 0});
    }
}

void on_key(GLFWwindow* window, int key, int, int action, int mods) {
    KeyQueue* queue = queue_of(window);
    if (!queue || action == GLFW_REPEAT) return;
    queue->push({Kind::Key, key, action == GLFW_PRESS, 0, 0, (mods & GLFW_MOD_CONTROL) != 0, (mods & GLFW_MOD_SHIFT) != 0});
}

void on_char(GLFWwindow* window, unsigned int c) {
    if (KeyQueue* queue = queue_of(window)) queue->push({Kind::Char, int(c)});
}

void on_button(GLFWwindow* window, int button, int action, int) {
    if (KeyQueue* queue = queue_of(window)) queue->push({Kind::Button, button, action == GLFW_PRESS});
}

void on_pointer(GLFWwindow* window, double x, double y) {
    if (KeyQueue* queue = queue_of(window)) queue->push({Kind::Move, 0, false, x, y});
}

void on_enter(GLFWwindow* window, int entered) {
    KeyQueue* queue = queue_of(window);
    if (!queue) return;
    if (entered) {
        double x = 0, y = 0;
        glfwGetCursorPos(window, &x, &y);
        queue->push({Kind::Move, 0, false, x, y});
    } else {
        queue->push({Kind::Move, 0, false, -FLT_MAX, -FLT_MAX});
    }
}

void on_scroll(GLFWwindow* window, double x, double y) {
    if (KeyQueue* queue = queue_of(window)) queue->push({Kind::Scroll, 0, false, x, y});
}

void on_drop(GLFWwindow* window, int count, const char** paths) {
    KeyQueue* queue = queue_of(window);
    if (!queue) return;
    for (int i = 0; i < count; ++i) {
        if (paths[i]) queue->dropped.emplace_back(paths[i]);
    }
}

}  // namespace

void KeyQueue::push(const Event& e) {
    if (!events.empty() && events.back().kind == e.kind && (e.kind == Kind::Move || e.kind == Kind::Scroll)) {
        Event& last = events.back();
        last.x = e.kind == Kind::Move ? e.x : last.x + e.x;
        last.y = e.kind == Kind::Move ? e.y : last.y + e.y;
        return;
    }
    events.push_back(e);
}

void KeyQueue::feed(ImGuiIO& io) {
    bool keys_changed[512] = {};
    bool buttons_changed[5] = {};
    bool any_button_changed = false, moved = false, pressed = false;
    float wheel_x = 0, wheel_y = 0;
    while (!events.empty()) {
        const Event& e = events.front();
        if (e.kind == Kind::Key && e.code >= 0 && e.code < 512) {
            // One press a frame: what a press does (Enter closing a field) is seen by the next.
            // A key that changes after a button did waits too: the frame that sees a click sees
            // the modifiers as they were when the button changed (shift-click on a slow frame).
            if (keys_changed[e.code] || (e.down && pressed) || any_button_changed) break;
            pressed |= e.down;
            keys_changed[e.code] = true;
            keys_down_[e.code] = e.down;
            // The shortcuts see the press in the frame Dear ImGui does (a text field that Enter
            // closes is closed by then).
            if (e.down) presses.push_back({e.code, e.ctrl, e.shift});
        } else if (e.kind == Kind::Button && e.code >= 0 && e.code < 5) {
            // A drag's last move is seen while the button is still held (a press may follow one).
            if (buttons_changed[e.code] || (moved && !e.down)) break;
            buttons_changed[e.code] = any_button_changed = true;
            buttons_down_[e.code] = e.down;
        } else if (e.kind == Kind::Move) {
            // The pointer stays where a button changed until the next frame.
            if (any_button_changed || moved) break;
            moved = true;
            pointer_x_ = float(e.x);
            pointer_y_ = float(e.y);
        } else if (e.kind == Kind::Char) {
            if (e.code > 0 && e.code <= 0x10FFFF) io.AddInputCharacter(unsigned(e.code));
        } else if (e.kind == Kind::Scroll) {
            wheel_x += float(e.x);
            wheel_y += float(e.y);
        } else if (e.kind == Kind::Focus) {
            io.AddFocusEvent(e.down);
            if (!e.down) {  // no release comes for what was held when the focus went
                std::fill(std::begin(keys_down_), std::end(keys_down_), false);
                std::fill(std::begin(buttons_down_), std::end(buttons_down_), false);
            }
        }
        events.pop_front();
    }
    for (int k = 0; k < 512; ++k) io.KeysDown[k] = keys_down_[k];
    io.KeyCtrl = keys_down_[GLFW_KEY_LEFT_CONTROL] || keys_down_[GLFW_KEY_RIGHT_CONTROL];
    io.KeyShift = keys_down_[GLFW_KEY_LEFT_SHIFT] || keys_down_[GLFW_KEY_RIGHT_SHIFT];
    io.KeyAlt = keys_down_[GLFW_KEY_LEFT_ALT] || keys_down_[GLFW_KEY_RIGHT_ALT];
    io.KeySuper = keys_down_[GLFW_KEY_LEFT_SUPER] || keys_down_[GLFW_KEY_RIGHT_SUPER];
    for (int b = 0; b < 5; ++b) io.MouseDown[b] = buttons_down_[b];
    io.MousePos = ImVec2(pointer_x_, pointer_y_);
    io.MouseWheel += wheel_y;
    io.MouseWheelH += wheel_x;
}

void listen_for_keys(GLFWwindow* window, KeyQueue& queue) {
    glfwSetWindowUserPointer(window, &queue);
    glfwSetKeyCallback(window, on_key);
    glfwSetCharCallback(window, on_char);
    glfwSetMouseButtonCallback(window, on_button);
    glfwSetCursorPosCallback(window, on_pointer);
    glfwSetCursorEnterCallback(window, on_enter);
    glfwSetScrollCallback(window, on_scroll);
    glfwSetWindowFocusCallback(window, on_focus);
    glfwSetDropCallback(window, on_drop);
}

void stop_listening(GLFWwindow* window) { glfwSetWindowUserPointer(window, nullptr); }

}  // namespace phonglab

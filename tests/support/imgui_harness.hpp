// Dear ImGui with no backend (as imgui's example_null): the test feeds io, runs frames and
// asserts on what the panels changed. No window, no GL; io.IniFilename = nullptr.
#pragma once

#include "ui/item_log.hpp"

#include <imgui.h>

#include <functional>
#include <string>

namespace phonglab::testing {

class ImGuiHarness {
public:
    ImGuiHarness() {
        context_ = ImGui::CreateContext();
        ImGuiIO& io = ImGui::GetIO();
        io.IniFilename = nullptr;
        io.DisplaySize = ImVec2(1280, 800);
        io.DeltaTime = 1.0f / 60.0f;
        unsigned char* pixels = nullptr;
        int w = 0, h = 0;
        io.Fonts->GetTexDataAsRGBA32(&pixels, &w, &h);
        ui::ItemLog::instance().enable(true);
        ui::ItemLog::instance().clear();  // each test sees only the items its own frames drew
    }
    ~ImGuiHarness() {
        ui::ItemLog::instance().enable(false);
        ImGui::DestroyContext(context_);
    }
    ImGuiHarness(const ImGuiHarness&) = delete;
    ImGuiHarness& operator=(const ImGuiHarness&) = delete;

    void frame(const std::function<void()>& ui) {
        ImGui::NewFrame();
        ui();
        ImGui::Render();
        // Key presses last one frame, like a real tap.
        ImGuiIO& io = ImGui::GetIO();
        for (bool& down : io.KeysDown) down = false;
        io.MouseWheel = 0.0f;
    }
    // A window with fixed place and size for a panel under test.
    static void in_window(const char* name, const std::function<void()>& body) {
        ImGui::SetNextWindowPos(ImVec2(0, 0), ImGuiCond_Always);
        ImGui::SetNextWindowSize(ImVec2(500, 700), ImGuiCond_Always);
        ImGui::Begin(name);
        body();
        ImGui::End();
    }

    ui::Rect rect(const std::string& name) const {
        const auto& items = ui::ItemLog::instance().items();
        auto it = items.find(name);
        return it == items.end() ? ui::Rect{-1, -1, -1, -1} : it->second;
    }
    static ImVec2 centre(const ui::Rect& r) { return ImVec2((r.x0 + r.x1) / 2, (r.y0 + r.y1) / 2); }

    // Presses at `from`, moves to `to` over `steps` frames, releases: one complete drag.
    void drag(const std::function<void()>& ui, ImVec2 from, ImVec2 to, int steps = 6) {
        ImGuiIO& io = ImGui::GetIO();
        io.MousePos = from;
        frame(ui);
        io.MouseDown[0] = true;
        frame(ui);
        for (int i = 1; i <= steps; ++i) {
            const float t = float(i) / float(steps);
            io.MousePos = ImVec2(from.x + (to.x - from.x) * t, from.y + (to.y - from.y) * t);
            frame(ui);
        }
        io.MouseDown[0] = false;
        frame(ui);
        frame(ui);
    }
    void click(const std::function<void()>& ui, ImVec2 at) { drag(ui, at, at, 1); }
    // A right-button press and release at `at`.
    void right_click(const std::function<void()>& ui, ImVec2 at) {
        ImGuiIO& io = ImGui::GetIO();
        io.MousePos = at;
        frame(ui);
        io.MouseDown[1] = true;
        frame(ui);
        io.MouseDown[1] = false;
        frame(ui);
        frame(ui);
    }


private:
    ImGuiContext* context_ = nullptr;
};

}  // namespace phonglab::testing

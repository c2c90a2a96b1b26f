#include "ui/item_log.hpp"

#include <imgui.h>
#include <imgui_internal.h>

#include <sstream>

namespace phonglab::ui {

ItemLog& ItemLog::instance() {
    static ItemLog log;
    return log;
}

void ItemLog::note_last_item(const std::string& name) {
    if (!enabled_) return;
    const ImVec2 lo = ImGui::GetItemRectMin(), hi = ImGui::GetItemRectMax();
    note_rect(name, Rect{lo.x, lo.y, hi.x, hi.y});
}

void ItemLog::note_rect(const std::string& name, const Rect& r) {
    if (!enabled_) return;
    // Named by the panel, not by a child region within it (whose name ImGui makes up).
    const ImGuiWindow* window = ImGui::GetCurrentWindowRead();
    if (window && window->RootWindow) window = window->RootWindow;
    items_[std::string(window ? window->Name : "?") + "/" + name] = r;
}

void ItemLog::note_window() {
    if (!enabled_) return;
    const ImGuiWindow* window = ImGui::GetCurrentWindowRead();
    if (!window) return;
    const ImVec2 lo = window->Pos, hi(window->Pos.x + window->Size.x, window->Pos.y + window->Size.y);
    items_[std::string(window->Name) + "/panel"] = Rect{lo.x, lo.y, hi.x, hi.y};
}

std::string ItemLog::to_text() const {
    std::ostringstream out;
    for (const auto& [name, r] : items_) {
        out << name << ' ' << r.x0 << ' ' << r.y0 << ' ' << r.x1 << ' ' << r.y1 << '\n';
    }
    return out.str();
}

}  // namespace phonglab::ui

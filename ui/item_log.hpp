// Where widgets are on screen, for tests that drive the editor with real X input (xdotool):
// panels note each parameter widget's rectangle under a stable name, and the app writes the
// log out when asked (`phonglab edit --widget-rects FILE`). Off, noting costs a branch.
#pragma once

#include "ui/rect.hpp"

#include <map>
#include <string>

namespace phonglab::ui {

class ItemLog {
public:
    static ItemLog& instance();
    void enable(bool on) { enabled_ = on; }
    void clear() { items_.clear(); }
    bool enabled() const { return enabled_; }
    // Notes the last ImGui item's rectangle as `name` (within the current window's name).
    void note_last_item(const std::string& name);
    // Notes `r` as `name` (within the current window's name), for what is not an item.
    void note_rect(const std::string& name, const Rect& r);
    // Notes the current window's rectangle as "WINDOW/panel".
    void note_window();
    const std::map<std::string, Rect>& items() const { return items_; }
    // One line per item: "name x0 y0 x1 y1", in window pixels.
    std::string to_text() const;

private:
    bool enabled_ = false;
    std::map<std::string, Rect> items_;
};

}  // namespace phonglab::ui

// Where widgets are on screen, for tests that drive the editor with real X input (xdotool):
// panels note each parameter widget's rectangle under a stable name, and the app writes the
// log out when asked (`phonglab edit --widget-rects FILE`). Off, noting costs a branch.
#pragma once

#include <map>
#include <string>

namespace phonglab::ui {

struct Rect {
    float x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    friend bool operator==(const Rect&, const Rect&) = default;
};

class ItemLog {
public:
    static ItemLog& instance();
    void enable(bool on) { enabled_ = on; }
    void clear() { items_.clear(); }
    bool enabled() const { return enabled_; }
    // Notes the last ImGui item's rectangle as `name` (within the current window's name).
    void note_last_item(const std::string& name);
    const std::map<std::string, Rect>& items() const { return items_; }
    // One line per item: "name x0 y0 x1 y1", in window pixels.
    std::string to_text() const;

private:
    bool enabled_ = false;
    std::map<std::string, Rect> items_;
};

}  // namespace phonglab::ui

// A rectangle on screen, in window pixels (y down): [x0, x1) x [y0, y1).
#pragma once

namespace phonglab::ui {

struct Rect {
    float x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    float width() const { return x1 - x0; }
    float height() const { return y1 - y0; }
    bool contains(const Rect& r) const { return r.x0 >= x0 && r.y0 >= y0 && r.x1 <= x1 && r.y1 <= y1; }
    bool overlaps(const Rect& r) const { return r.x0 < x1 && x0 < r.x1 && r.y0 < y1 && y0 < r.y1; }
    friend bool operator==(const Rect&, const Rect&) = default;
};

}  // namespace phonglab::ui

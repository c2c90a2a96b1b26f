#include "ui/history.hpp"

namespace phonglab::ui {

History::History(const Scene& initial, std::size_t max_steps)
    : steps_{initial}, max_steps_(max_steps < 2 ? 2 : max_steps) {}

bool History::same_edit(const Scene& a, const Scene& b) {
    Scene b_with_a_camera = b;
    b_with_a_camera.camera = a.camera;
    return a == b_with_a_camera;
}

bool History::commit(const Scene& current) {
    if (same_edit(steps_[cursor_], current)) return false;
    steps_.resize(cursor_ + 1);
    steps_.push_back(current);
    if (steps_.size() > max_steps_) steps_.erase(steps_.begin());
    cursor_ = steps_.size() - 1;
    return true;
}

void History::set_mesh_materials(const std::vector<NamedMaterial>& materials) {
    for (Scene& step : steps_) step.mesh_materials = materials;
}

void History::restore(Scene& scene) const {
    const Camera camera = scene.camera;
    scene = steps_[cursor_];
    scene.camera = camera;
}

bool History::undo(Scene& scene) {
    if (!can_undo()) return false;
    --cursor_;
    restore(scene);
    return true;
}

bool History::redo(Scene& scene) {
    if (!can_redo()) return false;
    ++cursor_;
    restore(scene);
    return true;
}

void History::reset(const Scene& scene) {
    steps_.assign(1, scene);
    cursor_ = 0;
}

}  // namespace phonglab::ui

// Undo / redo of the edited scene. A step is committed when an edit is complete: the editor
// calls commit() once per frame with no widget active, so a slider drag or a colour edit is one
// step however many frames it took, and a preset load is one step too. The camera is view state,
// not an edit: it is neither undone nor part of a step.
#pragma once

#include "core/scene/scene.hpp"

#include <cstddef>
#include <vector>

namespace phonglab::ui {

class History {
public:
    explicit History(const Scene& initial, std::size_t max_steps = 256);

    // Records `current` as a new step if it differs (camera aside) from the last one. Returns
    // whether a step was added; a new step discards everything that could be redone.
    bool commit(const Scene& current);

    bool can_undo() const { return cursor_ > 0; }
    bool can_redo() const { return cursor_ + 1 < steps_.size(); }
    // Move one step back or forward; `scene` gets that step's edits and keeps its own camera.
    bool undo(Scene& scene);
    bool redo(Scene& scene);

    // A model's own materials (Scene::mesh_materials) as they come with it, in every step: loading
    // a model is no edit to undo, but editing its materials afterwards is.
    void set_mesh_materials(const std::vector<NamedMaterial>& materials);
    // Forget every step and start again from `scene` (after New or Open, if wanted).
    void reset(const Scene& scene);

    std::size_t size() const { return steps_.size(); }

    // Scenes equal but for the camera.
    static bool same_edit(const Scene& a, const Scene& b);

private:
    void restore(Scene& scene) const;

    std::vector<Scene> steps_;
    std::size_t cursor_ = 0;  // index of the step the scene is at
    std::size_t max_steps_;
};

}  // namespace phonglab::ui

#include "app/editor/thumbnails.hpp"

#include "app/cli/preset_files.hpp"
#include "renderer/gl/loader.hpp"
#include "renderer/gl/window_frame.hpp"

#include <variant>

namespace phonglab {

bool Thumbnails::render_missing(std::vector<ui::PresetEntry>& entries, gl::PhongRenderer& renderer,
                                int budget, std::string& problem) {
    bool missing = false;
    for (ui::PresetEntry& entry : entries) {
        if (entry.thumbnail) continue;
        if (auto it = targets_.find(entry.path); it != targets_.end()) {
            entry.thumbnail = ui::texture_id(it->second->colour_texture());
            continue;
        }
        if (budget-- <= 0) {
            missing = true;
            continue;
        }
        Scene scene;
        PresetResult result = load_preset(entry.path);
        if (result.ok()) scene = result.value().scene;
        scene.shape = Shape::Sphere;
        scene.camera = Camera{};
        // A mid grey behind the sphere: on the panel's near-black a black material's tile was
        // only its highlight (black plastic, obsidian), and no tile's colour is judged against black.
        scene.background = glm::vec3(kThumbnailBackground);
        auto target = std::make_unique<gl::OffscreenTarget>(kSize, kSize);
        try {
            renderer.render(scene, *target);
        } catch (const gl::GlError& e) {
            problem = e.what();
            gl::clear_target(*target, glm::vec4(0.0f));
        }
        entry.thumbnail = ui::texture_id(target->colour_texture());
        targets_[entry.path] = std::move(target);
    }
    return missing;
}

}  // namespace phonglab

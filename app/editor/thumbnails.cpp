#include "app/editor/thumbnails.hpp"

#include "app/cli/preset_files.hpp"
#include "renderer/gl/loader.hpp"
#include "renderer/gl/window_frame.hpp"

#include <variant>

namespace phonglab {

Scene Thumbnails::thumbnail_scene(const Scene& live, const Material& material) {
    Scene scene = live;
    // The sphere, centred: tiles compare materials, not the shape shown or where it was moved.
    scene.shape = Shape::Sphere;
    scene.transform = Transform{};
    scene.material = material;
    // Colours only: the renderer holds the edited material's texture, not the presets'.
    scene.material.diffuse_texture.clear();
    scene.material.texture_ambient = false;
    scene.mesh_materials.clear();
    // A mid grey behind the sphere: on the panel's near-black a black material's tile was only
    // its highlight (black plastic, obsidian), and no tile's colour is judged against black.
    scene.background = glm::vec3(kThumbnailBackground);
    // 64 pixels: no anti-aliasing, and the automatic tessellation's level for that size.
    scene.quality.msaa = 1;
    scene.quality.max_edge_error = 0.0;  // (a silhouette budget would choose samples again)
    return scene;
}

bool Thumbnails::render_missing(std::vector<ui::PresetEntry>& entries, gl::PhongRenderer& renderer, const Scene& live,
                                int budget, std::string& problem) {
    const Scene view = thumbnail_scene(live, Material{});
    // A change of the lights or view is drawn once it holds for a frame: a drag redraws nothing.
    const bool settled = last_view_ && *last_view_ == view;
    last_view_ = view;
    bool missing = false;
    for (ui::PresetEntry& entry : entries) {
        auto it = thumbnails_.find(entry.path);
        const bool stale = it != thumbnails_.end() && !(it->second.drawn_under == view);
        if (it != thumbnails_.end()) entry.thumbnail = ui::texture_id(it->second.target->colour_texture());
        if (it != thumbnails_.end() && !stale) continue;
        if ((stale && !settled) || budget-- <= 0) {
            missing = true;
            continue;
        }
        if (it == thumbnails_.end()) {
            Thumbnail made;
            PresetResult result = load_preset(entry.path);
            if (result.ok()) made.material = result.value().scene.material;
            made.target = std::make_unique<gl::OffscreenTarget>(kSize, kSize);
            it = thumbnails_.emplace(entry.path, std::move(made)).first;
        }
        Thumbnail& t = it->second;
        t.drawn_under = view;
        const Scene scene = thumbnail_scene(live, t.material);
        try {
            renderer.render(scene, *t.target);
        } catch (const gl::GlError& e) {
            problem = e.what();
            gl::clear_target(*t.target, glm::vec4(0.0f));
        }
        entry.thumbnail = ui::texture_id(t.target->colour_texture());
    }
    return missing;
}

}  // namespace phonglab

// Thumbnails of the preset browser's entries: each preset's material on the sphere (at the
// origin, unscaled) under the editor's current lights, camera and quality, so browsing is comparing under the user's rig.
// Rendered a few per frame, so start-up stays quick; when the lights or view change, each is
// drawn again once the change has settled (not on every frame of a drag).
#pragma once

#include "renderer/gl/offscreen_target.hpp"
#include "renderer/gl/phong_renderer.hpp"
#include "ui/editor.hpp"

#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace phonglab {

class Thumbnails {
public:
    static constexpr int kSize = 64;
    // The grey behind each thumbnail's sphere: 0.18, which the default (linear) output writes
    // as 46 of 255, where the scene's default background is 13.
    static constexpr float kThumbnailBackground = 0.18f;

    // Renders at most `budget` thumbnails that are missing or were drawn under other lights or
    // another view than `live`'s; returns whether any are still to draw. A thumbnail GL fails
    // to draw stays blank (it is not tried again for that view) and says why in `problem`.
    bool render_missing(std::vector<ui::PresetEntry>& entries, gl::PhongRenderer& renderer, const Scene& live,
                        int budget, std::string& problem);

    // A file that changed: its thumbnail is made again.
    void forget(const std::filesystem::path& path) { thumbnails_.erase(path); }

    // The scene a thumbnail of `material` is drawn from, under `live`'s lights and view.
    static Scene thumbnail_scene(const Scene& live, const Material& material);

private:
    struct Thumbnail {
        std::unique_ptr<gl::OffscreenTarget> target;
        Material material;  // the preset's, read once
        Scene drawn_under;  // thumbnail_scene(live, {}) when it was drawn
    };
    std::map<std::filesystem::path, Thumbnail> thumbnails_;
    std::optional<Scene> last_view_;  // the last call's, to see whether a change has settled
};

}  // namespace phonglab

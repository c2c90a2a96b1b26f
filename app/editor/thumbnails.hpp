// Thumbnails of the preset browser's entries, rendered a few per frame so start-up stays quick.
#pragma once

#include "renderer/gl/offscreen_target.hpp"
#include "renderer/gl/phong_renderer.hpp"
#include "ui/editor.hpp"

#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace phonglab {

class Thumbnails {
public:
    static constexpr int kSize = 64;
    // The grey behind each thumbnail's sphere: 0.18, which the default (linear) output writes
    // as 46 of 255, where the scene's default background is 13.
    static constexpr float kThumbnailBackground = 0.18f;

    // Renders at most `budget` missing thumbnails; returns whether any are still missing. A
    // thumbnail GL fails to draw stays blank (it is not tried again) and says why in `problem`.
    bool render_missing(std::vector<ui::PresetEntry>& entries, gl::PhongRenderer& renderer,
                        int budget, std::string& problem);

    // A file that changed: its thumbnail is made again.
    void forget(const std::filesystem::path& path) { targets_.erase(path); }

private:
    std::map<std::filesystem::path, std::unique_ptr<gl::OffscreenTarget>> targets_;
};

}  // namespace phonglab

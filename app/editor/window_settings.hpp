// What the editor remembers between runs (the recent files aside, recent_files.hpp): the window's
// size, the panels' proportions and the quality mode last used, in config_dir() / "window.json".
#pragma once

#include "core/scene/scene.hpp"
#include "ui/layout.hpp"

#include <filesystem>
#include <optional>
#include <string>

namespace phonglab {

struct WindowGeometry {
    int width = 1280;
    int height = 800;
    ui::LayoutSplits layout;
    std::optional<Quality> quality;
};

// The settings in `file`; the defaults where it is missing or damaged (not worth a word).
WindowGeometry load_geometry(const std::filesystem::path& file);
// Writes them atomically, creating the folder; a file that cannot be written costs only the
// remembered size: no message.
void save_geometry(const std::filesystem::path& file, const WindowGeometry& g);
// --window WxH, from 320x240 to kMaxImageSide: false (g unchanged) when out of range.
bool parse_window_size(const std::string& text, WindowGeometry& g);

}  // namespace phonglab

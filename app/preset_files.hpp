// The editor's view of preset files: the browser's list and saving the edited scene.
#pragma once

#include "renderer/model.hpp"
#include "ui/editor.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace phonglab {

// Built-in presets first (sorted by name), then the user's; unreadable files are left out.
std::vector<ui::PresetEntry> list_presets(const std::filesystem::path& library,
                                          const std::filesystem::path& user);

// Saves the scene as a preset named after the file; returns an error message, or nothing.
std::optional<std::string> save_scene(const std::filesystem::path& path, const Scene& scene);

}  // namespace phonglab

// The editor's view of preset files: the browser's list, what the open file stores, and
// saving the edited scene as that file would store it.
#pragma once

#include "core/support/result.hpp"

#include "presets/preset_io.hpp"
#include "core/scene/scene.hpp"
#include "ui/editor.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace phonglab {

// Built-in presets first (sorted by name), then the user's; unreadable files are left out.
std::vector<ui::PresetEntry> list_presets(const std::filesystem::path& library,
                                          const std::filesystem::path& user);

// What the editor's open file holds besides the scene: its name and which blocks it has.
struct OpenFile {
    std::string name;
    PresetSections sections;  // a new file: every block
};

// The name a preset saved as `path` gets: the file's stem, '-' and '_' read as spaces
// ("warm-gold.json": "warm gold"), as the built-in library names its files.
std::string preset_name_of_file(const std::filesystem::path& path);

// Whether Save may write over `path`: not a built-in preset, not a PNG screenshot.
bool can_save_in_place(const std::filesystem::path& path);

// Two scenes are the same as far as a file with these sections stores them (so an edit the
// file cannot keep, a model rotation say, does not mark the editor dirty).
bool same_when_saved(const OpenFile& file, const Scene& a, const Scene& b);

// Saves the scene with the open file's name and blocks.
Status save_scene(const std::filesystem::path& path, const Scene& scene, const OpenFile& file);

}  // namespace phonglab

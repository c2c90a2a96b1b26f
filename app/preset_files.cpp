#include "app/preset_files.hpp"

#include "presets/preset_io.hpp"

namespace phonglab {

std::vector<ui::PresetEntry> list_presets(const std::filesystem::path& library,
                                          const std::filesystem::path& user) {
    std::vector<ui::PresetEntry> entries;
    for (const auto& [dir, built_in] : {std::pair{library, true}, std::pair{user, false}}) {
        for (const LibraryEntry& found : list_library(dir)) {
            ui::PresetEntry entry;
            entry.name = found.name;
            entry.path = found.path;
            entry.built_in = built_in;
            entries.push_back(std::move(entry));
        }
    }
    return entries;
}

std::optional<std::string> save_scene(const std::filesystem::path& path, const Scene& scene) {
    if (auto error = save_preset(path, path.stem().string(), scene)) return error->message;
    return std::nullopt;
}

}  // namespace phonglab

#include "app/cli/preset_files.hpp"

#include <algorithm>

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

bool can_save_in_place(const std::filesystem::path& path) {
    std::error_code ec;
    const auto file = std::filesystem::weakly_canonical(path, ec);
    const auto library = std::filesystem::weakly_canonical(library_dir(), ec);
    const auto [end, unused] = std::mismatch(library.begin(), library.end(), file.begin(), file.end());
    const bool in_library = end == library.end();
    return !in_library && path.extension() != ".png";
}

bool same_when_saved(const OpenFile& file, const Scene& a, const Scene& b) {
    const auto text = [&](const Scene& scene) {
        Preset preset;
        preset.name = file.name;
        preset.scene = scene;
        preset.sections = file.sections;
        const auto serialized = serialize_preset(preset);
        return serialized.ok() ? serialized.value() : serialized.error().message;
    };
    return text(a) == text(b);
}

std::string preset_name_of_file(const std::filesystem::path& path) {
    std::string name = path.stem().string();
    std::replace(name.begin(), name.end(), '-', ' ');
    std::replace(name.begin(), name.end(), '_', ' ');
    return name;
}

Status save_scene(const std::filesystem::path& path, const Scene& scene, const OpenFile& file) {
    Preset preset;
    preset.name = file.name.empty() ? path.stem().string() : file.name;
    preset.scene = scene;
    preset.sections = file.sections;
    if (const auto saved = save_preset(path, preset); !saved.ok()) return Error{saved.error().message};
    return {};
}

}  // namespace phonglab

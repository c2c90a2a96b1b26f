// File -> Open Recent: the presets and screenshots last opened or saved, newest first, kept in
// config_dir() / "recent.json" between runs.
#pragma once

#include <cstddef>
#include <filesystem>
#include <vector>

namespace phonglab {

inline constexpr std::size_t kMaxRecentFiles = 10;

// The list in `file`, without the files that are gone; empty where it is missing or damaged
// (not worth a word).
std::vector<std::filesystem::path> load_recent_files(const std::filesystem::path& file);
// `path` (made absolute) first, once, at most kMaxRecentFiles in all.
void remember_recent_file(std::vector<std::filesystem::path>& recent, const std::filesystem::path& path);
// Writes the list atomically; a file that cannot be written costs only the list: no message.
void save_recent_files(const std::filesystem::path& file, const std::vector<std::filesystem::path>& recent);

}  // namespace phonglab

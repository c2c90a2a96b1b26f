// The file browser's listing of a folder (ui/file_browser.hpp): its subfolders and files,
// hidden names (".x") and phonglab's own temporary files left out.
#pragma once

#include "ui/file_browser.hpp"

#include <filesystem>

namespace phonglab {

// Folders first, then files, each sorted by name; a folder that cannot be read gives its error.
// At most kMaxListedEntries entries (the error then says how many were left out).
inline constexpr std::size_t kMaxListedEntries = 5000;
ui::DirListing list_directory(const std::filesystem::path& folder);

}  // namespace phonglab

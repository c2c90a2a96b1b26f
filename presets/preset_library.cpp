// The built-in library: where it is and what is in it.
#include "presets/preset_io.hpp"

#include "presets/preset_detail.hpp"

#include <algorithm>
#include <system_error>
#include <tuple>

#ifndef PHONGLAB_PRESET_LIBRARY_DIR
#error "PHONGLAB_PRESET_LIBRARY_DIR must be defined (presets/CMakeLists.txt)"
#endif

namespace phonglab {

std::filesystem::path library_dir() { return std::filesystem::path(PHONGLAB_PRESET_LIBRARY_DIR); }

std::vector<LibraryEntry> list_library(const std::filesystem::path& dir, std::vector<std::string>* problems) {
    namespace fs = std::filesystem;
    std::vector<LibraryEntry> entries;
    const auto report = [&](std::string message) {
        if (problems) problems->push_back(std::move(message));
    };
    std::error_code ec;
    fs::directory_iterator it(dir, ec);
    if (ec) {
        report(detail::message_label(dir.string()) + ": cannot list the folder: " + ec.message());
        return entries;
    }
    for (const fs::directory_iterator end; it != end; it.increment(ec)) {
        if (ec) {
            report(detail::message_label(dir.string()) + ": cannot list the folder: " + ec.message());
            break;
        }
        const fs::path& path = it->path();
        const std::string file_name = path.filename().string();
        // Hidden files are never listed, and so never a stale temporary file of an atomic write
        // (".gold.json.tmp-PID-N", core/support/atomic_file.cpp): it may hold a whole valid preset,
        // but it is no one's data.
        if (path.extension() != ".json" || file_name.starts_with(".")) continue;
        std::error_code type_ec;
        if (!it->is_regular_file(type_ec)) continue;  // never open FIFOs or devices here
        const PresetResult result = load_preset(path);
        if (!result.ok()) {
            report(result.error().message);
            continue;
        }
        const Preset& preset = result.value();
        entries.push_back(LibraryEntry{preset.name.empty() ? path.stem().string() : preset.name, path});
    }
    std::sort(entries.begin(), entries.end(), [](const LibraryEntry& a, const LibraryEntry& b) {
        return std::tie(a.name, a.path) < std::tie(b.name, b.path);
    });
    return entries;
}

}  // namespace phonglab

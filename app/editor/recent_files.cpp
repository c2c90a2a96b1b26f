#include "app/editor/recent_files.hpp"

#include "core/support/atomic_file.hpp"
#include "core/support/file_read.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdint>
#include <string>
#include <system_error>

namespace phonglab {

std::vector<std::filesystem::path> load_recent_files(const std::filesystem::path& file) {
    std::vector<std::filesystem::path> recent;
    const Result<std::string> text = read_regular_file(file, std::uintmax_t{1} << 20, "recent files");
    if (!text) return recent;
    const nlohmann::json json = nlohmann::json::parse(*text, nullptr, false);
    if (!json.is_object() || !json.contains("files") || !json["files"].is_array()) return recent;
    for (const nlohmann::json& entry : json["files"]) {
        if (!entry.is_string()) continue;
        const std::filesystem::path path(entry.get<std::string>());
        std::error_code ec;
        if (path.is_absolute() && std::filesystem::is_regular_file(path, ec) &&
            std::find(recent.begin(), recent.end(), path) == recent.end() && recent.size() < kMaxRecentFiles) {
            recent.push_back(path);
        }
    }
    return recent;
}

void remember_recent_file(std::vector<std::filesystem::path>& recent, const std::filesystem::path& path) {
    std::error_code ec;
    std::filesystem::path absolute = std::filesystem::absolute(path, ec);
    if (ec) return;
    absolute = absolute.lexically_normal();
    recent.erase(std::remove(recent.begin(), recent.end(), absolute), recent.end());
    recent.insert(recent.begin(), absolute);
    if (recent.size() > kMaxRecentFiles) recent.resize(kMaxRecentFiles);
}

void save_recent_files(const std::filesystem::path& file, const std::vector<std::filesystem::path>& recent) {
    std::error_code ec;
    std::filesystem::create_directories(file.parent_path(), ec);
    nlohmann::json files = nlohmann::json::array();
    for (const std::filesystem::path& path : recent) files.push_back(path.string());
    (void)write_file_atomically(file, nlohmann::json{{"files", files}}.dump(2) + "\n");
}

}  // namespace phonglab

#include "app/editor/recovery.hpp"

#include "app/user_dirs.hpp"
#include "presets/preset_io.hpp"
#include "core/support/atomic_file.hpp"
#include "core/support/file_read.hpp"

#include <nlohmann/json.hpp>

#include <ctime>
#include <fstream>
#include <iterator>
#include <sstream>

namespace phonglab {
namespace {

constexpr const char* kFormat = "phonglab.recovery";
constexpr int kVersion = 1;

nlohmann::json path_or_null(const std::optional<std::filesystem::path>& path) {
    return path ? nlohmann::json(path->string()) : nlohmann::json(nullptr);
}

std::optional<std::filesystem::path> path_from(const nlohmann::json& json, const char* key) {
    const auto it = json.find(key);
    if (it == json.end() || it->is_null()) return std::nullopt;
    return std::filesystem::path(it->get<std::string>());
}

std::uint64_t fnv1a(const std::string& bytes) {
    std::uint64_t h = 1469598103934665603ull;
    for (const char c : bytes) {
        h ^= std::uint8_t(c);
        h *= 1099511628211ull;
    }
    return h;
}

}  // namespace

std::filesystem::path recovery_path() { return state_dir() / "recovery.json"; }

Result<std::string> recovery_text(const Recovery& recovery) {
    Preset preset;
    preset.name = recovery.open_file.name;
    preset.scene = recovery.scene;
    preset.sections = PresetSections{};  // every block: the exact scene
    auto serialized = serialize_preset(preset);
    if (!serialized.ok()) return Error{serialized.error().message};
    const nlohmann::json json{{"format", kFormat},
                              {"version", kVersion},
                              {"time", recovery.time},
                              {"file", path_or_null(recovery.file)},
                              {"origin", path_or_null(recovery.origin)},
                              {"dirty", recovery.dirty},
                              {"name", recovery.open_file.name},
                              {"sections",
                               {{"light", recovery.open_file.sections.light}, {"view", recovery.open_file.sections.view}}},
                              {"preset", serialized.value()}};
    return json.dump(1) + "\n";
}

Result<Recovery> parse_recovery(const std::string& text, const std::string& label) {
    try {
        const auto json = nlohmann::json::parse(text);
        if (!json.is_object() || json.value("format", std::string()) != kFormat ||
            json.value("version", 0) != kVersion) {
            return Error{label + ": not a phonglab recovery file (version " +
                         std::to_string(kVersion) + ")"};
        }
        Recovery recovery;
        recovery.time = json.at("time").get<std::int64_t>();
        recovery.file = path_from(json, "file");
        recovery.origin = path_from(json, "origin");
        recovery.dirty = json.at("dirty").get<bool>();
        recovery.open_file.name = json.at("name").get<std::string>();
        recovery.open_file.sections.light = json.at("sections").at("light").get<bool>();
        recovery.open_file.sections.view = json.at("sections").at("view").get<bool>();
        PresetResult preset = parse_preset(json.at("preset").get<std::string>(), label + " (preset)");
        if (!preset.ok()) return preset.error();
        recovery.scene = preset.value().scene;
        return recovery;
    } catch (const nlohmann::json::exception& e) {
        return Error{label + ": damaged recovery file: " + e.what()};
    }
}

Status write_recovery(const std::filesystem::path& path, const Recovery& recovery) {
    const Result<std::string> text = recovery_text(recovery);
    if (!text) return text.error();
    std::error_code ec;
    std::filesystem::create_directories(path.parent_path(), ec);
    if (const auto written = write_file_atomically(path, *text); !written) {
        return Error{path.string() + ": cannot keep the unsaved changes: " + written.error().describe()};
    }
    return {};
}

Result<std::optional<Recovery>> read_recovery(const std::filesystem::path& path) {
    std::error_code ec;
    if (!std::filesystem::exists(std::filesystem::symlink_status(path, ec))) {
        return std::optional<Recovery>();
    }
    // Through the one opening path: a FIFO or device put there is refused, never waited on.
    Result<std::string> file = read_regular_file(path, kMaxRecoveryBytes, "recovery files");
    if (!file) return Error{path.string() + ": cannot read the recovery file: " + file.error().message};
    Result<Recovery> recovery = parse_recovery(*file, path.string());
    if (!recovery) return recovery.error();
    return std::optional<Recovery>(std::move(*recovery));
}

std::string format_local_time(std::int64_t unix_seconds) {
    const std::time_t t = std::time_t(unix_seconds);
    std::tm local{};
    localtime_r(&t, &local);
    char buffer[32];
    std::strftime(buffer, sizeof buffer, "%Y-%m-%d %H:%M:%S", &local);
    return buffer;
}

FileStamp stamp_file(const std::filesystem::path& path) {
    FileStamp stamp;
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) return stamp;
    stamp.size = std::filesystem::file_size(path, ec);
    if (ec) return stamp;
    stamp.mtime = std::filesystem::last_write_time(path, ec);
    if (ec) return stamp;
    Result<std::string> file = read_regular_file(path, kMaxStampedBytes, "change detection");
    if (!file) return stamp;
    const std::string& text = *file;
    stamp.exists = true;
    stamp.size = text.size();
    stamp.hash = fnv1a(text);
    return stamp;
}

bool changed_since(const std::filesystem::path& path, FileStamp& known) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) return false;  // gone: nothing to reload
    const auto size = std::filesystem::file_size(path, ec);
    if (ec) return false;
    const auto mtime = std::filesystem::last_write_time(path, ec);
    if (ec) return false;
    if (known.exists && size == known.size && mtime == known.mtime) return false;
    const FileStamp now = stamp_file(path);
    if (!now.exists) return false;
    const bool changed = !known.exists || now.hash != known.hash || now.size != known.size;
    known = now;
    return changed;
}

}  // namespace phonglab

// The editor's crash-recovery file and the open file's on-disk stamp (see README "The editor";
// when to write is ui/recovery.hpp's Autosave).
//
// $XDG_STATE_HOME/phonglab/recovery.json (default ~/.local/state/phonglab/recovery.json), written
// atomically (write_file_atomically), never the user's preset file:
//
//   {"format": "phonglab.recovery", "version": 1, "time": 1714572192,
//    "file": "/home/me/.local/share/phonglab/presets/mine.json",   (null: no save target)
//    "origin": null,          (the read-only file it came from: a built-in preset, a PNG)
//    "dirty": true, "name": "mine", "sections": {"light": true, "view": false},
//    "preset": "<the scene as the canonical preset text, every section>"}
//
// "name" and "sections" are the open file's (what a Save writes); "preset" holds every block so
// the scene comes back exactly; "time" is Unix seconds.
#pragma once

#include "app/cli/preset_files.hpp"
#include "core/scene/scene.hpp"
#include "core/support/result.hpp"

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

namespace phonglab {

std::filesystem::path recovery_path();  // state_dir() / "recovery.json"

struct Recovery {
    Scene scene;
    std::optional<std::filesystem::path> file;
    std::optional<std::filesystem::path> origin;
    OpenFile open_file;
    bool dirty = true;
    std::int64_t time = 0;  // Unix seconds
};

// The file's text; an error when the scene cannot be serialised (out of range).
Result<std::string> recovery_text(const Recovery& recovery);
// Reads one back; an error naming the file (`label`) when it is not a recovery file.
Result<Recovery> parse_recovery(const std::string& text, const std::string& label);

// Writes `recovery` to `path` atomically (creating the folder); an error naming the file.
Status write_recovery(const std::filesystem::path& path, const Recovery& recovery);
// The largest recovery file read (it holds one canonical preset, at most 1 MiB, and a few fields).
inline constexpr std::uintmax_t kMaxRecoveryBytes = std::uintmax_t{4} << 20;
// The recovery at `path`: nullopt when there is no file there, an error naming the file when it
// cannot be read or is not a recovery file.
Result<std::optional<Recovery>> read_recovery(const std::filesystem::path& path);

// "2024-05-01 14:03:12", local time.
std::string format_local_time(std::int64_t unix_seconds);

// What a file on disk is, to notice another program changing it: existence, size, mtime and a
// hash of the content (so a touch that keeps the bytes is not a change).
struct FileStamp {
    bool exists = false;
    std::uintmax_t size = 0;
    std::filesystem::file_time_type mtime{};
    std::uint64_t hash = 0;
};
// Files over kMaxStampedBytes (or not regular files) are stamped as absent: never read whole.
inline constexpr std::uintmax_t kMaxStampedBytes = std::uintmax_t{64} << 20;
FileStamp stamp_file(const std::filesystem::path& path);
// Whether the file's content now differs from `known`: size and mtime first; when they differ,
// the content hash decides. `known` becomes the current stamp, so one change is reported once. A
// file that has gone is not a change to offer to reload (Save writes it again).
bool changed_since(const std::filesystem::path& path, FileStamp& known);

}  // namespace phonglab

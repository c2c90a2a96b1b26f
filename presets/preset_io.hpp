// phonglab preset files ("format": "phonglab.preset", "version": 1): loading (strict, with
// messages naming file, line:column and JSON pointer), migration of older versions, canonical
// atomic saving, safe file names, and the built-in library. See README "Preset format" and
// presets/phonglab.preset.schema.json.
//
// Loading never changes anything but its result: a failed load leaves the caller's scene
// untouched. Saving never leaves a half-written file: the target is either replaced whole or
// left byte-identical.
#pragma once

#include "core/support/atomic_file.hpp"
#include "core/support/result.hpp"
#include "core/scene/scene.hpp"

#include <cstdint>
#include <filesystem>
#include <functional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace phonglab {

// The version this program writes, and the newest it reads (it reads every one from 0 up).
inline constexpr int kPresetVersion = 1;
inline constexpr std::string_view kPresetFormat = "phonglab.preset";
inline constexpr std::uintmax_t kMaxPresetBytes = 1u << 20;  // 1 MiB

// Which optional blocks a preset file has. A loaded preset says what its file had; saving writes
// the blocks that are set (the material is always written). A new Preset writes everything.
// `light` is the light section: "lights" (or the old "light" block) in a file; saving writes
// "lights", the whole list (possibly empty), never "light".
struct PresetSections {
    bool light = true;
    bool view = true;

    friend bool operator==(const PresetSections&, const PresetSections&) = default;
};

struct Preset {
    std::string name;
    Scene scene;  // material always; lights and view from the file where given, else the base
    std::vector<std::string> warnings;  // "<file>:<line>:<column>: <pointer>: unknown key, ignored"
    PresetSections sections;
    int file_version = kPresetVersion;  // the version the file was written in (< 1: migrated)
};

// A loaded preset, or why there is none: an Error whose message is one line,
// "<file>[:<line>:<column>]: [<json pointer>: ]<what is wrong>".
using PresetResult = Result<Preset>;

// `base` gives the values of everything the file leaves out (light and view are optional).
// Errors name the file (the path, or `file_label`), the line and column (1-based, columns in
// characters) and the JSON pointer ("/" for the document) of the offending value; a missing key
// is reported at the object that lacks it. Files must be regular files of at most
// kMaxPresetBytes; FIFOs and devices are refused without blocking. Every number is checked
// against its range (core/scene/params.hpp) as the file writes it, in double, before a field that
// holds floats rounds it. The text must be UTF-8: a file in UTF-16 or UTF-32 (by its byte order
// mark, or by the zero bytes of its first character) is refused naming the encoding ("x.json:
// the file is UTF-16LE; presets must be UTF-8"), a NUL byte anywhere at its line:column. What a
// message quotes of a file (the file's name, a value, a key) has control bytes and invalid UTF-8
// escaped (core/support/utf8.hpp), and long values are cut.
PresetResult load_preset(const std::filesystem::path& path, const Scene& base = Scene{});
PresetResult parse_preset(const std::string& text, const std::string& file_label,
                          const Scene& base = Scene{});

// Every key of a version 1 preset the loader knows, as JSON pointers ("/material/shininess"),
// objects before their members, in the canonical (saving) order. Leaf parameters are the keys of
// the parameter table (core/scene/params.hpp) with '.' read as '/'. An array of objects is its
// pointer, then "<pointer>/*" (every element), then "<pointer>/*/<member>" ("/lights/*/type").
// "/light" and its members are the old single-light block: read, never written.
struct PresetKey {
    std::string_view pointer;
    bool required;  // required whenever its enclosing object is present
};
std::span<const PresetKey> preset_keys();

// Where a preset's "material.diffuse_texture" is: an absolute path as it is, a relative one
// joined to the folder of `preset_file` (the preset, or the phonglab PNG it was read from).
// Purely lexical: nothing is looked up on disk. The Material keeps the text as the file gives
// it; callers resolve it when they load the image.
std::filesystem::path resolve_texture_path(const std::filesystem::path& preset_file, const std::string& texture);

// ---------------------------------------------------------------------------------------------
// Saving
// ---------------------------------------------------------------------------------------------

struct SaveError {
    std::string message;  // "<path>: cannot save: <why>", one line
    bool exists = false;  // Replace::Never: something is at the path (and is unchanged)
};

// The canonical text of a preset: 2-space indent, keys in the order of preset_keys(), arrays on
// one line, every float as the shortest decimal that reads back as the same float (doubles
// likewise), a trailing newline. Loading it gives back the same values, so
// save -> load -> save is byte-identical. Fails (and writes nothing) when the scene is out of
// range (params.hpp), or the name or the diffuse texture path is not valid UTF-8 (or the path
// holds a NUL), or the text would be over kMaxPresetBytes (it would never load again). "diffuse_texture" and "texture_ambient" are written only with a texture.
Result<std::string, SaveError> serialize_preset(const Preset& preset);

// Writes serialize_preset(preset) to `path` atomically: a new file beside the target
// (O_CREAT|O_EXCL), written, flushed, fsync'ed and closed, then renamed over the target, then the
// folder is fsync'ed (best effort: the file is in place by then). On any failure the previous
// file is byte-identical and no temporary file is left. Refuses to replace anything but a
// regular file (directories, symbolic links, FIFOs, devices). An existing target's permission
// bits are kept. With Replace::Never nothing at `path` is ever replaced, not even a file another
// process creates there while the save is under way (core/support/atomic_file.hpp): the error then
// says `exists` ("<path>: cannot save: exists; not replaced (the existing file is unchanged)").
Result<void, SaveError> save_preset(const std::filesystem::path& path, const Preset& preset,
                                    Replace replace = Replace::Allowed);
// A preset named `name` holding `scene`, every block written.
Result<void, SaveError> save_preset(const std::filesystem::path& path, std::string_view name,
                                    const Scene& scene);

// Test seam for every atomic write (core/support/atomic_file.hpp): the hook returns an errno to
// make a step fail. For tests only.
using SaveStep = WriteStep;
using SaveFaultHook = WriteFaultHook;
inline void set_save_fault_hook(SaveFaultHook hook) { set_write_fault_hook(std::move(hook)); }

// A file name stem (no extension) for a preset name: letters, digits and most punctuation are
// kept (UTF-8 too), spaces become '-', path separators and the characters Windows forbids
// (<>:"/\|?*) become '-', control characters and invalid UTF-8 are dropped, runs of '-' and
// of '.' collapse to one (so no ".."), leading '.', '-' and trailing '.', '-' are removed,
// Windows device names (CON, NUL, COM1, ...) get a leading '_', at most kMaxFileStemBytes
// bytes (cut between characters); empty -> "untitled". "black plastic" -> "black-plastic".
inline constexpr std::size_t kMaxFileStemBytes = 100;
std::string sanitize_file_name(std::string_view name);

// ---------------------------------------------------------------------------------------------
// The built-in library (presets/library/)
// ---------------------------------------------------------------------------------------------

struct LibraryEntry {
    std::string name;             // the preset's "name" (the file's stem when it has none)
    std::filesystem::path path;

    friend bool operator==(const LibraryEntry&, const LibraryEntry&) = default;
};

// Where the built-in library is: PHONGLAB_PRESET_LIBRARY_DIR, fixed at compile time (the
// source tree's presets/library).
std::filesystem::path library_dir();

// The loadable presets ("*.json" regular files, not hidden) directly in `dir`, sorted by name,
// then path. Being hidden, a stale temporary file of an atomic write (".gold.json.tmp-PID-N")
// is never listed, whatever it holds. Files that do not load are left out; their errors (and a
// missing or unreadable folder) go to `problems` when given.
std::vector<LibraryEntry> list_library(const std::filesystem::path& dir,
                                       std::vector<std::string>* problems = nullptr);

}  // namespace phonglab

// Reading phonglab preset files ("format": "phonglab.preset", "version": 1). See README
// "Preset format". Loading never changes anything but its result: a failed load leaves the
// caller's scene untouched.
#pragma once

#include "renderer/model.hpp"

#include <filesystem>
#include <string>
#include <variant>
#include <vector>

namespace phonglab {

inline constexpr int kPresetVersion = 1;
inline constexpr std::uintmax_t kMaxPresetBytes = 1u << 20;  // 1 MiB

struct Preset {
    std::string name;
    Scene scene;  // material always; light and view from the file where given, else defaults
    std::vector<std::string> warnings;  // unknown keys, each "<file>: <pointer>: unknown key"
};

struct PresetError {
    std::string message;  // "<file>[:line:column]: <json pointer>: <what is wrong>"
};

using PresetResult = std::variant<Preset, PresetError>;

// `base` gives the values of everything the file leaves out (light and view are optional).
PresetResult load_preset(const std::filesystem::path& path, const Scene& base = Scene{});
PresetResult parse_preset(const std::string& text, const std::string& file_label,
                          const Scene& base = Scene{});

}  // namespace phonglab

#include "app/user_dirs.hpp"

#include <cstdlib>

namespace phonglab {
namespace {

std::filesystem::path xdg(const char* variable, const char* fallback_under_home) {
    if (const char* value = std::getenv(variable); value && *value) return value;
    const char* home = std::getenv("HOME");
    return std::filesystem::path(home && *home ? home : ".") / fallback_under_home;
}

}  // namespace

std::filesystem::path config_dir() { return xdg("XDG_CONFIG_HOME", ".config") / "phonglab"; }
std::filesystem::path user_preset_dir() { return xdg("XDG_DATA_HOME", ".local/share") / "phonglab" / "presets"; }
std::filesystem::path state_dir() { return xdg("XDG_STATE_HOME", ".local/state") / "phonglab"; }

}  // namespace phonglab

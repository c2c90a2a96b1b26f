// Where phonglab keeps per-user files (XDG base directories): the editor's window size and
// panel layout in $XDG_CONFIG_HOME/phonglab (default ~/.config/phonglab), the user's presets in
// $XDG_DATA_HOME/phonglab/presets (default ~/.local/share/phonglab/presets), the editor's crash
// recovery file in $XDG_STATE_HOME/phonglab (default ~/.local/state/phonglab).
#pragma once

#include <filesystem>

namespace phonglab {

std::filesystem::path config_dir();
std::filesystem::path user_preset_dir();
std::filesystem::path state_dir();

}  // namespace phonglab

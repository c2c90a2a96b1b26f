// `phonglab export`, `phonglab import` and `phonglab presets`.
#pragma once

#include <string>

namespace CLI {
class App;
}

namespace phonglab {

struct PresetCommandOptions {
    std::string input;
    std::string output;
    std::string format;
    bool force = false;  // import: replace existing presets in the folder
};

struct PresetCommands {
    CLI::App* export_command = nullptr;
    CLI::App* import_command = nullptr;
    CLI::App* presets_command = nullptr;
};

PresetCommands add_preset_commands(CLI::App& app, PresetCommandOptions& options);
// Exit codes: 0 success, 2 bad usage or input (one line on stderr naming the file).
// export: -o is never the preset itself (the same file by device and inode: through symbolic and
// hard links and any spelling), refused with nothing written.
// import: an existing file in the folder is never replaced without --force: the material takes
// the next free -N and stderr says so, one line per file ("DIR/gold.json exists; wrote
// DIR/gold-2.json"); with --force existing presets are replaced atomically, but never the MTL
// file itself (presets/preset_export.hpp import_mtl).
// presets: names and paths are printed with control bytes escaped.
int run_export(const PresetCommandOptions& options);
int run_import(const PresetCommandOptions& options);
int run_list_presets();

}  // namespace phonglab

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
    bool force = false;    // import: replace existing presets in the folder
    bool verbose = false;  // import: every warning and every numbered file, not only the summary
    std::string colour_space = "linear";  // import, export --format mtl: the MTL's colours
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
// import: the folder is made when missing. Each preset written is a line on stdout; stderr has
// one summary line ("lib.mtl: 12 materials, 12 presets written to DIR; 3 warnings: 2 clamped
// value, 1 unused map (--verbose lists them)"), and with --verbose every warning and every file
// numbered beside an existing one ("DIR/gold.json exists; wrote DIR/gold-2.json"). An existing
// file in the folder is never replaced without --force: the material takes the next free -N;
// with --force existing presets are replaced atomically (the summary counts them), but never the
// MTL file itself (presets/preset_export.hpp import_mtl). Exit 0 when every material was
// written, warnings or not; 2 when one was not (each named on stderr) or the file or folder is
// unusable.
// presets: names and paths are printed with control bytes escaped.
int run_export(const PresetCommandOptions& options);
int run_import(const PresetCommandOptions& options);
int run_list_presets();

}  // namespace phonglab

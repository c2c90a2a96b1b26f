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
};

struct PresetCommands {
    CLI::App* export_command = nullptr;
    CLI::App* import_command = nullptr;
    CLI::App* presets_command = nullptr;
};

PresetCommands add_preset_commands(CLI::App& app, PresetCommandOptions& options);
// Exit codes: 0 success, 2 bad usage or input (one line on stderr naming the file).
int run_export(const PresetCommandOptions& options);
int run_import(const PresetCommandOptions& options);
int run_list_presets();

}  // namespace phonglab

#include "app/preset_commands.hpp"

#include "app/user_dirs.hpp"
#include "presets/preset_export.hpp"
#include "presets/preset_io.hpp"
#include "renderer/atomic_file.hpp"

#include <CLI/CLI.hpp>

#include <iostream>
#include <set>

namespace phonglab {

PresetCommands add_preset_commands(CLI::App& app, PresetCommandOptions& options) {
    PresetCommands commands;
    commands.export_command = app.add_subcommand(
        "export", "Write a preset's material for another tool: Wavefront MTL, a GLSL/C++ snippet, "
                  "or three.js MeshPhongMaterial JSON");
    commands.export_command->add_option("preset", options.input, "Preset file (.json)")->required();
    commands.export_command->add_option("--format", options.format, "mtl, glsl or threejs")->required();
    commands.export_command->add_option("-o,--output", options.output, "File to write (default: stdout)");

    commands.import_command = app.add_subcommand(
        "import", "Turn every material of a Wavefront .mtl file into a preset in a folder");
    commands.import_command->add_option("mtl", options.input, "MTL file")->required();
    commands.import_command->add_option("-o,--output", options.output, "Folder for the presets")->required();

    commands.presets_command = app.add_subcommand("presets", "List the built-in preset library and your own presets");
    return commands;
}

int run_export(const PresetCommandOptions& options) {
    ExportFormat format{};
    if (!parse_export_format(options.format, format)) {
        std::cerr << "phonglab export: --format: must be mtl, glsl or threejs, got \"" << options.format << "\"\n";
        return 2;
    }
    PresetResult loaded = load_preset(options.input);
    if (auto* error = std::get_if<PresetError>(&loaded)) {
        std::cerr << "phonglab export: " << error->message << '\n';
        return 2;
    }
    const Preset& preset = std::get<Preset>(loaded);
    const std::string name = preset.name.empty() ? std::filesystem::path(options.input).stem().string() : preset.name;
    const ExportResult result = export_material(format, name, preset.scene.material);
    for (const std::string& warning : result.warnings) {
        std::cerr << "phonglab export: warning: " << options.input << ": " << warning << '\n';
    }
    if (options.output.empty()) {
        std::cout << result.text;
        return 0;
    }
    if (auto failure = write_file_atomically(options.output, result.text)) {
        std::cerr << "phonglab export: " << options.output << ": cannot write: " << failure->describe() << '\n';
        return 2;
    }
    std::cout << options.output << '\n';
    return 0;
}

int run_import(const PresetCommandOptions& options) {
    auto parsed = load_mtl(options.input);
    if (auto* error = std::get_if<MtlError>(&parsed)) {
        std::cerr << "phonglab import: " << error->message << '\n';
        return 2;
    }
    const MtlImport& mtl = std::get<MtlImport>(parsed);
    for (const std::string& warning : mtl.warnings) std::cerr << "phonglab import: warning: " << warning << '\n';
    const std::filesystem::path folder(options.output);
    std::error_code ec;
    if (!std::filesystem::is_directory(folder, ec)) {
        std::cerr << "phonglab import: -o " << options.output << ": not a folder\n";
        return 2;
    }
    // Every file name is decided before anything is written: two materials whose names
    // sanitise alike get -2, -3, ...
    std::set<std::string> taken;
    std::vector<std::filesystem::path> paths;
    for (const MtlMaterial& m : mtl.materials) {
        const std::string stem = sanitize_file_name(m.name);
        std::string candidate = stem;
        for (int n = 2; !taken.insert(candidate).second; ++n) candidate = stem + "-" + std::to_string(n);
        paths.push_back(folder / (candidate + ".json"));
    }
    int exit_code = 0;
    for (std::size_t i = 0; i < mtl.materials.size(); ++i) {
        Preset preset;
        preset.name = mtl.materials[i].name;
        preset.scene.material = mtl.materials[i].material;
        preset.sections = {false, false};  // a material alone: light and view stay the user's
        if (auto error = save_preset(paths[i], preset)) {
            std::cerr << "phonglab import: " << error->message << '\n';
            exit_code = 2;
            continue;
        }
        std::cout << paths[i].string() << '\n';
    }
    return exit_code;
}

int run_list_presets() {
    for (const auto& [title, dir] : {std::pair{"built-in", library_dir()}, std::pair{"yours", user_preset_dir()}}) {
        std::vector<std::string> problems;
        const std::vector<LibraryEntry> entries = list_library(dir, &problems);
        std::cout << title << " (" << dir.string() << "): " << entries.size() << '\n';
        for (const LibraryEntry& e : entries) std::cout << "  " << e.name << "\t" << e.path.string() << '\n';
        for (const std::string& p : problems) std::cerr << "phonglab presets: " << p << '\n';
    }
    return 0;
}

}  // namespace phonglab

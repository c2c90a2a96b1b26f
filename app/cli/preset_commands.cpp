#include "app/cli/preset_commands.hpp"

#include "app/user_dirs.hpp"
#include "app/cli/preset_names.hpp"
#include "presets/preset_export.hpp"
#include "presets/preset_io.hpp"
#include "core/support/atomic_file.hpp"
#include "core/support/file_read.hpp"
#include "core/support/utf8.hpp"

#include <CLI/CLI.hpp>

#include <iostream>

namespace phonglab {
namespace {

// A path as messages show it: control bytes escaped (a folder's file names can hold ESC).
std::string shown(const std::string& path) { return printable_field(path, 4096); }

}  // namespace

PresetCommands add_preset_commands(CLI::App& app, PresetCommandOptions& options) {
    PresetCommands commands;
    commands.export_command = app.add_subcommand(
        "export", "Write a preset's material for another tool: Wavefront MTL, a GLSL/C++ snippet, "
                  "or three.js MeshPhongMaterial JSON");
    commands.export_command->add_option("preset", options.input, "Preset file (.json), or a preset's name as `phonglab presets` lists it")->required();
    commands.export_command->add_option("--format", options.format, "mtl, glsl or threejs")->required();
    commands.export_command->add_option("-o,--output", options.output, "File to write (default: stdout)");

    commands.import_command = app.add_subcommand(
        "import", "Turn every material of a Wavefront .mtl file into a preset in a folder");
    commands.import_command->add_option("mtl", options.input, "MTL file")->required();
    commands.import_command->add_option("-o,--output", options.output, "Folder for the presets")->required();
    commands.import_command->add_flag("--force", options.force,
                                      "Replace presets that exist in the folder (default: number the new ones, gold-2.json)");

    commands.presets_command = app.add_subcommand("presets", "List the built-in preset library and your own presets");
    return commands;
}

int run_export(const PresetCommandOptions& options) {
    ExportFormat format{};
    if (!parse_export_format(options.format, format)) {
        std::cerr << "phonglab export: --format: must be mtl, glsl or threejs, got \"" << printable_field(options.format) << "\"\n";
        return 2;
    }
    const Result<std::filesystem::path> input = resolve_preset(options.input);
    if (!input.ok()) {
        std::cerr << "phonglab export: " << input.error().message << '\n';
        return 2;
    }
    if (!options.output.empty() && same_file(options.output, input.value().string())) {
        std::cerr << "phonglab export: -o " << shown(options.output)
                  << ": is the preset being exported; not replaced (nothing written)\n";
        return 2;
    }
    const PresetResult loaded = load_preset(input.value());
    if (!loaded.ok()) {
        std::cerr << "phonglab export: " << loaded.error().message << '\n';
        return 2;
    }
    const Preset& preset = loaded.value();
    const std::string name = preset.name.empty() ? input.value().stem().string() : preset.name;
    const ExportResult result = export_material(format, name, preset.scene.material);
    for (const std::string& warning : result.warnings) {
        std::cerr << "phonglab export: warning: " << shown(input.value().string()) << ": " << warning << '\n';
    }
    if (options.output.empty()) {
        std::cout << result.text;
        return 0;
    }
    if (const auto written = write_file_atomically(options.output, result.text); !written) {
        std::cerr << "phonglab export: " << shown(options.output) << ": cannot write: "
                  << written.error().describe() << '\n';
        return 2;
    }
    std::cout << shown(options.output) << '\n';
    return 0;
}

int run_import(const PresetCommandOptions& options) {
    const Result<MtlImport> parsed = load_mtl(options.input);
    if (!parsed.ok()) {
        std::cerr << "phonglab import: " << parsed.error().message << '\n';
        return 2;
    }
    const MtlImport& mtl = parsed.value();
    for (const std::string& warning : mtl.warnings) std::cerr << "phonglab import: warning: " << warning << '\n';
    const std::filesystem::path folder(options.output);
    std::error_code ec;
    if (!std::filesystem::is_directory(folder, ec)) {
        std::cerr << "phonglab import: -o " << shown(options.output) << ": not a folder\n";
        return 2;
    }
    const Result<ImportReport> imported = import_mtl(mtl, options.input, folder, options.force);
    if (!imported.ok()) {
        std::cerr << "phonglab import: " << imported.error().message << '\n';
        return 2;
    }
    const ImportReport& report = imported.value();
    for (const ImportedFile& file : report.written) {
        if (!file.kept.empty()) std::cerr << "phonglab import: " << describe_kept(file) << '\n';
        std::cout << shown(file.path.string()) << '\n';
    }
    for (const std::string& error : report.errors) std::cerr << "phonglab import: " << error << '\n';
    return report.errors.empty() ? 0 : 2;
}

int run_list_presets() {
    for (const auto& [title, dir] : {std::pair{"built-in", library_dir()}, std::pair{"yours", user_preset_dir()}}) {
        std::vector<std::string> problems;
        const std::vector<LibraryEntry> entries = list_library(dir, &problems);
        std::cout << title << " (" << shown(dir.string()) << "): " << entries.size() << '\n';
        for (const LibraryEntry& e : entries) {
            // A preset's name is the file's data: it may hold ESC.
            std::cout << "  " << printable_field(e.name, 200) << "\t" << shown(e.path.string()) << '\n';
        }
        for (const std::string& p : problems) std::cerr << "phonglab presets: " << p << '\n';
    }
    return 0;
}

}  // namespace phonglab

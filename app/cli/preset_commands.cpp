#include "app/cli/preset_commands.hpp"

#include "app/user_dirs.hpp"
#include "app/cli/preset_names.hpp"
#include "presets/preset_export.hpp"
#include "presets/preset_io.hpp"
#include "core/support/atomic_file.hpp"
#include "core/support/file_read.hpp"
#include "core/support/utf8.hpp"

#include <CLI/CLI.hpp>

#include <filesystem>
#include <iostream>
#include <map>
#include <vector>

namespace phonglab {
namespace {

// A path as messages show it: control bytes escaped (a folder's file names can hold ESC).
std::string shown(const std::string& path) { return printable_field(path, 4096); }

// --colour-space: "linear" or "srgb"; false (with the message printed) for anything else.
bool parse_colour_space(const char* command, const std::string& text, Encoding& out) {
    if (parse_encoding(text, out)) return true;
    std::cerr << "phonglab " << command << ": --colour-space: must be linear or srgb, got \"" << printable_field(text) << "\"\n";
    return false;
}

// The output folder of an import, made (with its parents) when missing.
Status make_folder(const std::filesystem::path& folder) {
    std::error_code ec;
    if (std::filesystem::is_directory(folder, ec)) return {};
    if (std::filesystem::exists(std::filesystem::symlink_status(folder, ec))) return Error{"not a folder"};
    std::filesystem::create_directories(folder, ec);
    if (ec) return Error{"cannot make the folder: " + ec.message()};
    return {};
}

// "lib.mtl: 12 materials, 11 presets written to out (1 numbered beside an existing file); 3
// warnings: 2 clamped value, 1 unused map (--verbose lists them)"
std::string import_summary(const PresetCommandOptions& options, const MtlImport& mtl, const ImportReport& report,
                           std::size_t numbered, std::size_t replaced) {
    std::map<std::string, std::size_t> kinds = mtl.warnings_by_kind;
    if (!report.warnings.empty()) kinds["texture"] += report.warnings.size();
    std::size_t warnings = 0;
    for (const auto& [kind, count] : kinds) warnings += count;
    std::string line = shown(options.input) + ": " + std::to_string(mtl.materials.size()) + " material" +
                       (mtl.materials.size() == 1 ? "" : "s") + ", " + std::to_string(report.written.size()) +
                       " preset" + (report.written.size() == 1 ? "" : "s") + " written to " + shown(options.output);
    std::vector<std::string> notes;
    if (numbered > 0) notes.push_back(std::to_string(numbered) + " numbered beside an existing file");
    if (replaced > 0) notes.push_back(std::to_string(replaced) + " replaced, as --force asks");
    if (!report.errors.empty()) notes.push_back(std::to_string(report.errors.size()) + " not written");
    for (std::size_t i = 0; i < notes.size(); ++i) line += (i == 0 ? " (" : ", ") + notes[i] + (i + 1 == notes.size() ? ")" : "");
    if (warnings == 0) return line + "; no warnings";
    line += "; " + std::to_string(warnings) + " warning" + (warnings == 1 ? "" : "s") + ": " + describe_warning_kinds(kinds);
    return options.verbose ? line : line + " (--verbose lists them)";
}

}  // namespace

PresetCommands add_preset_commands(CLI::App& app, PresetCommandOptions& options) {
    PresetCommands commands;
    commands.export_command = app.add_subcommand(
        "export", "Write a preset's material for another tool: Wavefront MTL, a GLSL/C++ snippet, "
                  "or three.js MeshPhongMaterial JSON");
    commands.export_command->add_option("preset", options.input, "Preset file (.json), or a preset's name as `phonglab presets` lists it")->required();
    commands.export_command->add_option("--format", options.format, "mtl, glsl or threejs")->required();
    commands.export_command->add_option("-o,--output", options.output, "File to write (default: stdout)");
    commands.export_command->add_option("--colour-space", options.colour_space,
                                        "mtl: linear (default; assimp, tinyobjloader) or srgb (three.js's MTLLoader)");

    commands.import_command = app.add_subcommand(
        "import", "Turn every material of a Wavefront .mtl file into a preset in a folder");
    commands.import_command->add_option("mtl", options.input, "MTL file")->required();
    commands.import_command->add_option("-o,--output", options.output, "Folder for the presets")->required();
    commands.import_command->add_flag("--force", options.force,
                                      "Replace presets that exist in the folder (default: number the new ones, gold-2.json)");
    commands.import_command->add_option("--colour-space", options.colour_space,
                                        "How the file's colours are encoded: linear (default; assimp, tinyobjloader) "
                                        "or srgb (three.js's MTLLoader)");
    commands.import_command->add_flag("-v,--verbose", options.verbose, "Print every warning, not only the summary");

    commands.presets_command = app.add_subcommand("presets", "List the built-in preset library and your own presets");
    return commands;
}

int run_export(const PresetCommandOptions& options) {
    ExportFormat format{};
    if (!parse_export_format(options.format, format)) {
        std::cerr << "phonglab export: --format: must be mtl, glsl or threejs, got \"" << printable_field(options.format) << "\"\n";
        return 2;
    }
    Encoding colours{};
    if (!parse_colour_space("export", options.colour_space, colours)) return 2;
    if (format != ExportFormat::Mtl && colours != Encoding::Linear) {
        std::cerr << "phonglab export: --colour-space: only for --format mtl (GLSL is linear, three.js JSON sRGB hex)\n";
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
    Material material = preset.scene.material;
    if (!material.diffuse_texture.empty()) {
        // The texture's path as the written file's folder (or, to stdout, this folder) reaches it.
        const std::filesystem::path folder =
            options.output.empty() ? std::filesystem::path(".") : std::filesystem::absolute(options.output).parent_path();
        material.diffuse_texture = path_from_folder(folder, resolve_texture_path(input.value(), material.diffuse_texture));
    }
    const ExportResult result = export_material(format, name, material, colours);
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
    Encoding colours{};
    if (!parse_colour_space("import", options.colour_space, colours)) return 2;
    const Result<MtlImport> parsed = load_mtl(options.input, colours);
    if (!parsed.ok()) {
        std::cerr << "phonglab import: " << parsed.error().message << '\n';
        return 2;
    }
    const MtlImport& mtl = parsed.value();
    const std::filesystem::path folder(options.output);
    if (const Status made = make_folder(folder); !made.ok()) {
        std::cerr << "phonglab import: -o " << shown(options.output) << ": " << made.error().message << '\n';
        return 2;
    }
    const Result<ImportReport> imported = import_mtl(mtl, options.input, folder, options.force);
    if (!imported.ok()) {
        std::cerr << "phonglab import: " << imported.error().message << '\n';
        return 2;
    }
    const ImportReport& report = imported.value();
    if (options.verbose) {
        for (const std::string& warning : mtl.warnings) std::cerr << "phonglab import: warning: " << warning << '\n';
        for (const std::string& warning : report.warnings) std::cerr << "phonglab import: warning: " << warning << '\n';
    }
    std::size_t numbered = 0;
    std::size_t replaced = 0;
    for (const ImportedFile& file : report.written) {
        if (!file.kept.empty()) {
            ++numbered;
            if (options.verbose) std::cerr << "phonglab import: " << describe_kept(file) << '\n';
        }
        if (file.replaced) ++replaced;
        std::cout << shown(file.path.string()) << '\n';
    }
    for (const std::string& error : report.errors) std::cerr << "phonglab import: " << error << '\n';
    std::cerr << "phonglab import: " << import_summary(options, mtl, report, numbered, replaced) << '\n';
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

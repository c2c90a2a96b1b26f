// phonglab's command line: wires the renderer, the presets and the editor together.
#include "app/bench_command.hpp"
#include "app/diff_command.hpp"
#include "app/editor_app.hpp"
#include "app/preset_commands.hpp"
#include "app/render_command.hpp"

#include <CLI/CLI.hpp>

#include <iostream>

int main(int argc, char** argv) {
    CLI::App app{"phonglab: tweak Phong materials and lights, and prove what they look like.\n"
                 "With no command, opens the editor (phonglab edit)."};
    phonglab::RenderOptions render_options;
    phonglab::EditOptions edit_options;
    CLI::App* render = phonglab::add_render_command(app, render_options);
    CLI::App* edit = phonglab::add_edit_command(app, edit_options);
    phonglab::PresetCommandOptions preset_options;
    const phonglab::PresetCommands preset_commands = phonglab::add_preset_commands(app, preset_options);
    phonglab::DiffCommandOptions diff_options;
    CLI::App* diff = phonglab::add_diff_command(app, diff_options);
    phonglab::BenchOptions bench_options;
    CLI::App* bench = phonglab::add_bench_command(app, bench_options);
    app.require_subcommand(0, 1);

    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        std::cerr << "phonglab: " << e.what() << " (see phonglab --help)\n";
        return 2;
    }
    if (render->parsed()) return phonglab::run_render(render_options);
    if (diff->parsed()) return phonglab::run_diff(diff_options);
    if (bench->parsed()) return phonglab::run_bench(bench_options);
    if (preset_commands.export_command->parsed()) return phonglab::run_export(preset_options);
    if (preset_commands.import_command->parsed()) return phonglab::run_import(preset_options);
    if (preset_commands.presets_command->parsed()) return phonglab::run_list_presets();
    (void)edit;
    return phonglab::run_editor(edit_options);
}

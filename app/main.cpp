// phonglab's command line: wires the renderer, the presets and the editor together.
#include "bench/bench_command.hpp"
#include "app/cli/diff_command.hpp"
#include "app/cli/info_command.hpp"
#include "app/editor/editor_app.hpp"
#include "app/cli/preset_commands.hpp"
#include "app/cli/render_command.hpp"

#include <CLI/CLI.hpp>

#include <exception>
#include <iostream>
#include <new>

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
    phonglab::InfoOptions info_options;
    CLI::App* info = phonglab::add_info_command(app, info_options);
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
    // No exception leaves main: each command reports its own failures (exit 2 for bad input,
    // 1 for GL); anything that still escapes one is a bug or the machine running out of memory,
    // and ends as exit 1 with one line, never as std::terminate's abort (134).
    const char* command = "phonglab edit";
    try {
        if (render->parsed()) {
            command = "phonglab render";
            return phonglab::run_render(render_options);
        }
        if (diff->parsed()) {
            command = "phonglab diff";
            return phonglab::run_diff(diff_options);
        }
        if (bench->parsed()) {
            command = "phonglab bench";
            return phonglab::run_bench(bench_options);
        }
        if (info->parsed()) {
            command = "phonglab info";
            return phonglab::run_info(info_options);
        }
        if (preset_commands.export_command->parsed()) {
            command = "phonglab export";
            return phonglab::run_export(preset_options);
        }
        if (preset_commands.import_command->parsed()) {
            command = "phonglab import";
            return phonglab::run_import(preset_options);
        }
        if (preset_commands.presets_command->parsed()) {
            command = "phonglab presets";
            return phonglab::run_list_presets();
        }
        (void)edit;
        return phonglab::run_editor(edit_options);
    } catch (const std::bad_alloc&) {
        std::cerr << command << ": out of memory\n";
    } catch (const std::exception& e) {
        std::cerr << command << ": internal error: " << e.what() << '\n';
    } catch (...) {
        std::cerr << command << ": internal error (an unknown exception)\n";
    }
    return 1;
}

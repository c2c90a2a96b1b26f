// phonglab's command line: wires the renderer, the presets and (later) the editor together.
#include "app/render_command.hpp"

#include <CLI/CLI.hpp>

#include <iostream>

int main(int argc, char** argv) {
    CLI::App app{"phonglab: tweak Phong materials and lights, and prove what they look like"};
    app.require_subcommand(1);
    phonglab::RenderOptions render_options;
    CLI::App* render = phonglab::add_render_command(app, render_options);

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
    return 2;
}

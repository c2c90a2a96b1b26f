#include "app/cli/info_command.hpp"

#include "renderer/headless/headless_context.hpp"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <string>
#include <vector>

namespace phonglab {
namespace {

std::string environment(const char* name) {
    const char* value = std::getenv(name);
    return value ? value : "";
}

// What the environment's options (or auto) make, or why nothing.
struct Chosen {
    std::string backend, renderer, error;
};

Chosen chosen_by_environment() {
    Chosen c;
    try {
        const HeadlessGl gl = create_headless_context(headless_options_from_environment());
        c.backend = gl.backend;
        c.renderer = gl.info.renderer + ", " + gl.info.version;
    } catch (const gl::GlError& error) {
        c.error = error.what();
    }
    return c;
}

}  // namespace

CLI::App* add_info_command(CLI::App& app, InfoOptions& options) {
    CLI::App* info = app.add_subcommand(
        "info", "List the headless backends this build has, the EGL devices, which start and with what GL");
    info->add_flag("--json", options.json, "Print it as JSON");
    return info;
}

int run_info(const InfoOptions& options) {
    const std::vector<BackendReport> reports = probe_backends();
    const Chosen chosen = chosen_by_environment();
    bool any = false;
    for (const BackendReport& r : reports) any = any || r.started;
    std::vector<std::string> built;
    if (osmesa_built()) built.push_back("osmesa");
    if (egl_built()) built.push_back("egl");
    if (options.json) {
        nlohmann::json out = {{"version", PHONGLAB_VERSION},
                              {"built", built},
                              {"environment",
                               {{"PHONGLAB_BACKEND", environment("PHONGLAB_BACKEND")},
                                {"PHONGLAB_EGL_DEVICE", environment("PHONGLAB_EGL_DEVICE")}}},
                              {"chosen", {{"backend", chosen.backend}, {"renderer", chosen.renderer}, {"error", chosen.error}}},
                              {"backends", nlohmann::json::array()}};
        for (const BackendReport& r : reports) {
            out["backends"].push_back({{"name", r.name}, {"detail", r.detail}, {"started", r.started},
                                       {"renderer", r.renderer}, {"version", r.version}, {"error", r.error}});
        }
        std::cout << out.dump(2) << '\n';
        return any ? 0 : 1;
    }
    std::cout << "phonglab " << PHONGLAB_VERSION << "\nheadless backends built:";
    for (const std::string& b : built) std::cout << ' ' << b;
    const std::string backend = environment("PHONGLAB_BACKEND"), device = environment("PHONGLAB_EGL_DEVICE");
    std::cout << "\nPHONGLAB_BACKEND=" << (backend.empty() ? "(unset: auto)" : backend)
              << " PHONGLAB_EGL_DEVICE=" << (device.empty() ? "(unset)" : device) << '\n';
    for (const BackendReport& r : reports) {
        std::cout << "  " << std::left << std::setw(17) << r.name << std::setw(10) << (r.started ? "starts" : "fails");
        if (r.started) {
            std::cout << r.renderer << ", " << r.version;
        } else {
            std::cout << r.error;
        }
        if (!r.detail.empty()) std::cout << " [" << r.detail << "]";
        std::cout << '\n';
    }
    if (chosen.error.empty()) {
        std::cout << "render and bench use: " << chosen.backend << " (" << chosen.renderer << ")\n";
    } else {
        std::cout << "render and bench cannot draw: " << chosen.error << '\n';
    }
    return any ? 0 : 1;
}

}  // namespace phonglab

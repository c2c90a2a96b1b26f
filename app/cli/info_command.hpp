// `phonglab info`: what this build can draw headless with, on this machine: the backends it was
// built with, each EGL device, which of them start and with what GL, and which one auto picks.
#pragma once

namespace CLI {
class App;
}

namespace phonglab {

struct InfoOptions {
    bool json = false;
};

CLI::App* add_info_command(CLI::App& app, InfoOptions& options);
// 0 when at least one backend starts, 1 when none does.
int run_info(const InfoOptions& options);

}  // namespace phonglab

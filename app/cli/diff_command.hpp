// `phonglab diff A.png B.png`: how far apart two pictures are (core/imaging/image_diff.hpp), a
// heat map of where, and which recorded settings differ.
#pragma once

#include <optional>
#include <string>

namespace CLI {
class App;
}

namespace phonglab {

struct DiffCommandOptions {
    std::string a, b;                    // the two PNG files
    std::string output;                  // -o DIFF.png: the heat map; empty: none
    std::string max_delta = "0";         // --max-delta N, levels 0-255 (parsed by run_diff)
    std::optional<std::string> mean_delta;  // --mean-delta X >= 0; absent: not checked
    std::string max_fail_fraction = "0"; // --max-fail-fraction F in [0, 1]
    bool json = false;                   // --json: the report as JSON on stdout
    bool aa_tolerant = false;            // --aa-tolerant
};

CLI::App* add_diff_command(CLI::App& app, DiffCommandOptions& options);
// Returns the process exit code: 0 within tolerance, 1 not within tolerance, 2 bad usage or
// input (missing, unreadable or corrupt PNG, sizes differ, bad threshold, heat map not
// written). The report goes to stdout; errors to stderr, one line each, "phonglab diff: ...".
int run_diff(const DiffCommandOptions& options);

}  // namespace phonglab

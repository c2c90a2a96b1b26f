#include "app/cli/diff_command.hpp"
#include "app/cli/usage_error.hpp"

#include "core/support/file_read.hpp"
#include "core/imaging/image_diff.hpp"
#include "core/imaging/png_io.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <iostream>
#include <limits>
#include <string_view>
#include <system_error>

namespace phonglab {
namespace {

bool parse_whole(std::string_view text, auto& out) {
    if (text.empty()) return false;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), out);
    return ec == std::errc{} && end == text.data() + text.size();
}

int parse_max_delta(const std::string& text) {
    int value = 0;
    if (!parse_whole(text, value) || value < 0 || value > 255) {
        throw UsageError{"--max-delta: must be an integer in [0, 255] (8-bit levels), got \"" + text + "\""};
    }
    return value;
}

double parse_number(const std::string& option, const std::string& text, double max) {
    double value = 0.0;
    const bool ok = parse_whole(text, value) && std::isfinite(value) && value >= 0.0 && value <= max;
    if (!ok) {
        const std::string range = std::isinf(max) ? "a finite number >= 0" : "a number in [0, 1]";
        throw UsageError{option + ": must be " + range + ", got \"" + text + "\""};
    }
    return value;
}

DiffOptions parse_options(const DiffCommandOptions& options) {
    DiffOptions out;
    out.max_delta = parse_max_delta(options.max_delta);
    if (options.mean_delta) {
        out.mean_delta = parse_number("--mean-delta", *options.mean_delta,
                                      std::numeric_limits<double>::infinity());
    }
    out.max_fail_fraction = parse_number("--max-fail-fraction", options.max_fail_fraction, 1.0);
    out.aa_tolerant = options.aa_tolerant;
    return out;
}

std::string size_text(const Image& image) {
    return std::to_string(image.width) + "x" + std::to_string(image.height);
}

}  // namespace

CLI::App* add_diff_command(CLI::App& app, DiffCommandOptions& options) {
    CLI::App* diff = app.add_subcommand(
        "diff", "Compare two PNGs of the same size: per-channel |delta| (RGB, alpha ignored), "
                "PSNR, a heat map; exit 0 within tolerance, 1 not, 2 on error");
    diff->add_option("a", options.a, "First PNG")->required();
    diff->add_option("b", options.b, "Second PNG")->required();
    diff->add_option("-o,--output", options.output,
                     "Write a heat map of the max-channel |delta| (with a legend below) to this PNG");
    diff->add_option("--max-delta", options.max_delta,
                     "A pixel fails when its max-channel |delta| exceeds N levels (0-255)")
        ->type_name("N")
        ->capture_default_str();
    diff->add_option("--mean-delta", options.mean_delta,
                     "Also fail when the mean |delta| over all pixels and channels exceeds X "
                     "(default: not checked)")
        ->type_name("X");
    diff->add_option("--max-fail-fraction", options.max_fail_fraction,
                     "Pass while at most this fraction (0-1) of the pixels fails")
        ->type_name("F")
        ->capture_default_str();
    diff->add_flag("--json", options.json, "Print the report as JSON on stdout");
    diff->add_flag("--aa-tolerant", options.aa_tolerant,
                   "A failing pixel still matches when its colour is within --max-delta of a "
                   "pixel in the 3x3 neighbourhood of the other image, both ways (edges moved by "
                   "up to 1 px)");
    return diff;
}

int run_diff(const DiffCommandOptions& options) {
    DiffOptions diff_options;
    try {
        diff_options = parse_options(options);
    } catch (const UsageError& error) {
        std::cerr << "phonglab diff: " << error.message << '\n';
        return 2;
    }

    if (!options.output.empty()) {
        const std::filesystem::path inputs[] = {options.a, options.b};
        if (const auto input = replaced_input(options.output, inputs)) {
            std::cerr << "phonglab diff: -o " << options.output << ": is the input " << input->string()
                      << " itself; write the heat map elsewhere (nothing was written)\n";
            return 2;
        }
    }

    PngText a_text, b_text;
    Result<Image> read_a = read_png(options.a, &a_text);
    if (!read_a) {
        std::cerr << "phonglab diff: " << read_a.error().message << '\n';
        return 2;
    }
    Result<Image> read_b = read_png(options.b, &b_text);
    if (!read_b) {
        std::cerr << "phonglab diff: " << read_b.error().message << '\n';
        return 2;
    }
    const Image a = std::move(read_a).value();
    const Image b = std::move(read_b).value();
    if (a.width != b.width || a.height != b.height) {
        std::cerr << "phonglab diff: " << options.a << " is " << size_text(a) << ", " << options.b
                  << " is " << size_text(b) << '\n';
        return 2;
    }

    if (!options.output.empty()) {
        // The heat map is the picture plus a legend strip: it must still be a PNG phonglab reads.
        const auto [map_width, map_height] = heat_map_size(a.width, a.height);
        if (map_width > kMaxPngSide || map_height > kMaxPngSide) {
            std::cerr << "phonglab diff: -o " << options.output << ": the heat map of " << size_text(a)
                      << " pictures with its legend would be " << map_width << "x" << map_height
                      << ", over the " << kMaxPngSide
                      << " pixels a side phonglab reads; compare without -o (nothing was written)\n";
            return 2;
        }
    }

    const DiffMetrics metrics = compare(a, b, diff_options);
    const bool pass = within_tolerance(metrics, diff_options);
    const SettingsComparison settings = compare_settings(a_text, b_text);

    if (!options.output.empty()) {
        const Status written =
            write_png(options.output, heat_map(a, b, std::max(1, metrics.max_delta_any)));
        if (!written) {
            std::cerr << "phonglab diff: -o: " << written.error().message << '\n';
            return 2;
        }
    }

    if (options.json) {
        std::cout << metrics_json(metrics, diff_options, pass, &settings);
    } else {
        std::cout << metrics_text(metrics, diff_options, pass);
        if (!options.output.empty()) std::cout << "heat map        " << options.output << '\n';
        std::cout << settings_text(settings, options.a, options.b);
    }
    std::cout.flush();
    return pass ? 0 : 1;
}

}  // namespace phonglab

#include "bench/bench_report.hpp"

#include "core/support/number_text.hpp"
#include "core/support/utf8.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <stdexcept>
#include <string_view>
#include <system_error>

namespace phonglab {
namespace {

using OrderedJson = nlohmann::ordered_json;

// ---------------------------------------------------------------------------------------------
// Number formatting: std::to_chars only (locale-independent, deterministic).
// ---------------------------------------------------------------------------------------------

std::string non_finite(double value) {
    if (std::isnan(value)) return "nan";
    return value > 0 ? "inf" : "-inf";
}

// Fixed notation with `decimals` digits after the point; "-0.000" is printed "0.000".
std::string fixed(double value, int decimals) {
    if (!std::isfinite(value)) return non_finite(value);
    if (value == 0.0) value = 0.0;  // folds -0 into +0
    std::array<char, 512> buffer{};
    const auto [end, error] = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value,
                                            std::chars_format::fixed, decimals);
    if (error != std::errc{}) return non_finite(std::numeric_limits<double>::quiet_NaN());
    std::string text(buffer.data(), end);
    // A value that rounds to zero must not read "-0.00".
    if (text.front() == '-' && text.find_first_not_of("-0.") == std::string::npos) text.erase(0, 1);
    return text;
}

// The shortest text that reads back as the same double; -0 is printed "0".
std::string shortest(double value) { return shortest_decimal(value == 0.0 ? 0.0 : value); }

// An integer as an integer, anything else with 2 decimals.
std::string integer_or_fixed2(double value) {
    if (std::isfinite(value) && value == std::floor(value) && std::abs(value) < 1e15) {
        return fixed(value, 0);
    }
    return fixed(value, 2);
}

// ---------------------------------------------------------------------------------------------
// Per-result derived values
// ---------------------------------------------------------------------------------------------

bool has_time(const BenchResult& result) {
    return std::any_of(result.frame_ms.begin(), result.frame_ms.end(),
                       [](double v) { return !std::isnan(v); });
}

bool has_samples(const std::vector<double>& samples) {
    return std::any_of(samples.begin(), samples.end(), [](double v) { return !std::isnan(v); });
}

double median_time(const BenchResult& result) { return summarize(result.frame_ms).median; }

double axis_error(const BenchResult& result, ErrorAxis axis) {
    return axis == ErrorAxis::flip ? result.flip_mean : result.interior.mean_delta;
}

// Whether the result can be placed on the (time, error) plane.
bool placeable(const BenchResult& result, ErrorAxis axis) {
    return has_time(result) && !std::isnan(median_time(result)) && !std::isnan(axis_error(result, axis));
}

// The baseline median when a ratio can be formed against it.
std::optional<double> baseline_median(const BenchReport& report) {
    if (!report.baseline || !has_time(*report.baseline)) return std::nullopt;
    const double median = median_time(*report.baseline);
    if (!(median > 0.0) || !std::isfinite(median)) return std::nullopt;
    return median;
}

// The textbook row's median when a ratio can be formed against it.
std::optional<double> textbook_median(const BenchReport& report) {
    if (!report.textbook || !has_time(*report.textbook)) return std::nullopt;
    const double median = median_time(*report.textbook);
    return median > 0.0 ? std::optional<double>(median) : std::nullopt;
}

std::optional<double> ratio_of(const BenchResult& result, const std::optional<double>& base) {
    if (!base || !has_time(result)) return std::nullopt;
    return median_time(result) / *base;
}

// Result indices sorted by median time ascending; ties by mode, then input order; results
// without frame samples last (in input order).
std::vector<std::size_t> time_order(const std::vector<BenchResult>& results) {
    std::vector<std::size_t> order(results.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::vector<double> medians(results.size());
    std::vector<bool> timed(results.size());
    for (std::size_t i = 0; i < results.size(); ++i) {
        timed[i] = has_time(results[i]);
        medians[i] = timed[i] ? median_time(results[i]) : 0.0;
    }
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        if (timed[a] != timed[b]) return bool(timed[a]);
        if (timed[a] && medians[a] != medians[b]) return medians[a] < medians[b];
        return results[a].mode < results[b].mode;
    });
    return order;
}

// ---------------------------------------------------------------------------------------------
// Text helpers
// ---------------------------------------------------------------------------------------------

std::string pad(const std::string& text, std::size_t width, bool left_align) {
    const std::size_t w = utf8_width(text);
    if (w >= width) return text;
    const std::string fill(width - w, ' ');
    return left_align ? text + fill : fill + text;
}

std::string csv_field(const std::string& text) {
    if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
    std::string quoted = "\"";
    for (char c : text) {
        if (c == '"') quoted += '"';
        quoted += c;
    }
    quoted += '"';
    return quoted;
}

std::string xml_escape(std::string_view text) {
    std::string out;
    out.reserve(text.size());
    for (char c : text) {
        switch (c) {
            case '&': out += "&amp;"; break;
            case '<': out += "&lt;"; break;
            case '>': out += "&gt;"; break;
            case '"': out += "&quot;"; break;
            case '\'': out += "&apos;"; break;
            default:
                // XML 1.0 forbids most control characters, even escaped.
                if (static_cast<unsigned char>(c) < 0x20u && c != '\t' && c != '\n' && c != '\r') {
                    out += '?';
                } else {
                    out += c;
                }
        }
    }
    return out;
}

// ---------------------------------------------------------------------------------------------
// JSON helpers
// ---------------------------------------------------------------------------------------------

OrderedJson json_number(double value) {
    if (std::isnan(value)) return nullptr;
    if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
    return value;
}

OrderedJson json_samples(const std::vector<double>& samples, bool null_when_empty) {
    if (null_when_empty && samples.empty()) return nullptr;
    const TimeSummary s = summarize(samples);
    OrderedJson values = OrderedJson::array();
    for (double v : samples) values.push_back(json_number(v));
    OrderedJson j = OrderedJson::object();
    j["count"] = samples.size();
    j["median"] = json_number(s.median);
    j["p10"] = json_number(s.p10);
    j["p90"] = json_number(s.p90);
    j["min"] = json_number(s.min);
    j["max"] = json_number(s.max);
    j["samples"] = std::move(values);
    return j;
}

OrderedJson json_errors(const ErrorStats& e) {
    OrderedJson j = OrderedJson::object();
    j["max_delta"] = e.max_delta;
    j["mean_delta"] = json_number(e.mean_delta);
    j["p99_delta"] = json_number(e.p99_delta);
    j["psnr_db"] = json_number(e.psnr_db);
    j["pixels"] = e.pixels;
    return j;
}

OrderedJson json_result(const BenchResult& r, bool pareto, const std::optional<double>& ratio,
                        const std::optional<double>& textbook_ratio) {
    OrderedJson j = OrderedJson::object();
    j["mode"] = r.mode;
    j["triangles"] = r.triangles;
    j["pareto"] = pareto;
    j["ratio"] = ratio ? json_number(*ratio) : OrderedJson(nullptr);
    j["frame_ms"] = json_samples(r.frame_ms, false);
    j["gpu_ms"] = json_samples(r.gpu_ms, true);
    j["submit_ms"] = json_samples(r.submit_ms, true);
    j["interior"] = json_errors(r.interior);
    j["silhouette"] = json_errors(r.silhouette);
    j["flip_mean"] = json_number(r.flip_mean);
    j["textbook_ratio"] = textbook_ratio ? json_number(*textbook_ratio) : OrderedJson(nullptr);
    return j;
}

// ---------------------------------------------------------------------------------------------
// SVG helpers
// ---------------------------------------------------------------------------------------------

// A "nice" step (1, 2 or 5 x 10^k) that splits [0, max] into at most ~6 intervals.
double nice_step(double max) {
    const double raw = max / 5.0;
    const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
    const double fraction = raw / magnitude;
    double nice = 10.0;
    if (fraction <= 1.0) nice = 1.0;
    else if (fraction <= 2.0) nice = 2.0;
    else if (fraction <= 5.0) nice = 5.0;
    return nice * magnitude;
}

// Decimals needed to print multiples of `step` exactly enough.
int decimals_for(double step) {
    const double d = -std::floor(std::log10(step) + 1e-9);
    return d > 0 ? static_cast<int>(std::min(d, 12.0)) : 0;
}

struct LinearAxis {
    double max = 1.0, step = 0.2;
    int decimals = 1;
};

LinearAxis linear_axis(double data_max) {
    LinearAxis axis;
    if (!(data_max > 0.0) || !std::isfinite(data_max)) return axis;  // 0 .. 1 by 0.2
    axis.step = nice_step(data_max);
    const double intervals = std::max(1.0, std::ceil(data_max / axis.step - 1e-9));
    axis.max = intervals * axis.step;
    axis.decimals = decimals_for(axis.step);
    return axis;
}

std::string svg_num(double value) { return fixed(value, 2); }

}  // namespace

// ---------------------------------------------------------------------------------------------
// Statistics
// ---------------------------------------------------------------------------------------------

TimeSummary summarize(const std::vector<double>& samples) {
    std::vector<double> v;
    v.reserve(samples.size());
    for (double s : samples) {
        if (!std::isnan(s)) v.push_back(s);
    }
    TimeSummary summary;
    if (v.empty()) return summary;
    std::sort(v.begin(), v.end());
    const auto percentile = [&v](double p) {
        const double h = static_cast<double>(v.size() - 1) * p;
        const double lower = std::floor(h);
        const auto i = static_cast<std::size_t>(lower);
        if (i + 1 >= v.size()) return v.back();
        const double t = h - lower;
        if (t == 0.0) return v[i];
        return v[i] + t * (v[i + 1] - v[i]);
    };
    summary.median = percentile(0.5);
    summary.p10 = percentile(0.1);
    summary.p90 = percentile(0.9);
    summary.min = v.front();
    summary.max = v.back();
    return summary;
}

ErrorStats error_stats(const Image& a, const Image& b, const std::vector<std::uint8_t>& mask) {
    return delta_stats(a, b, mask);
}

std::vector<bool> pareto_front(const std::vector<BenchResult>& results, ErrorAxis axis) {
    const std::size_t n = results.size();
    std::vector<bool> ok(n);
    std::vector<double> time(n), error(n);
    for (std::size_t i = 0; i < n; ++i) {
        ok[i] = placeable(results[i], axis);
        time[i] = ok[i] ? median_time(results[i]) : 0.0;
        error[i] = axis_error(results[i], axis);
    }
    std::vector<bool> front(n, false);
    for (std::size_t i = 0; i < n; ++i) {
        if (!ok[i]) continue;
        bool dominated = false;
        for (std::size_t j = 0; j < n && !dominated; ++j) {
            if (j == i || !ok[j]) continue;
            dominated = time[j] <= time[i] && error[j] <= error[i] &&
                        (time[j] < time[i] || error[j] < error[i]);
        }
        front[i] = !dominated;
    }
    return front;
}

// ---------------------------------------------------------------------------------------------
// Table
// ---------------------------------------------------------------------------------------------

namespace {

using TableRow = std::vector<std::string>;

const TableRow& table_header() {
    static const TableRow header{"", "mode", "median ms", "p10-p90 ms", "ratio",
                                 "gpu ms", "submit ms", "int max", "int mean",
                                 "int p99", "int PSNR", "sil max", "sil mean",
                                 "sil p99", "FLIP", "tris", "x tb"};
    return header;
}

std::string median_or_dash(const std::vector<double>& samples) {
    return has_samples(samples) ? fixed(summarize(samples).median, 3) : std::string("-");
}

TableRow table_row(const BenchResult& r, const std::string& mark, const std::optional<double>& base,
                   const std::optional<double>& textbook) {
    const TimeSummary t = summarize(r.frame_ms);
    const bool timed = has_time(r);
    const std::optional<double> ratio = ratio_of(r, base);
    const std::optional<double> over_textbook = ratio_of(r, textbook);
    return TableRow{
        mark,
        r.mode,
        timed ? fixed(t.median, 3) : "-",
        timed ? fixed(t.p10, 3) + "-" + fixed(t.p90, 3) : "-",
        ratio ? fixed(*ratio, 2) : "-",
        median_or_dash(r.gpu_ms),
        median_or_dash(r.submit_ms),
        std::to_string(r.interior.max_delta),
        fixed(r.interior.mean_delta, 3),
        integer_or_fixed2(r.interior.p99_delta),
        fixed(r.interior.psnr_db, 2),
        std::to_string(r.silhouette.max_delta),
        fixed(r.silhouette.mean_delta, 3),
        integer_or_fixed2(r.silhouette.p99_delta),
        std::isnan(r.flip_mean) ? std::string("-") : fixed(r.flip_mean, 4),
        std::to_string(r.triangles),
        over_textbook ? fixed(*over_textbook, 2) : "-",
    };
}

// Each column as wide as its widest cell, the header included, in code points.
std::vector<std::size_t> column_widths(const std::vector<TableRow>& rows) {
    const TableRow& header = table_header();
    std::vector<std::size_t> widths(header.size(), 0);
    for (std::size_t c = 0; c < header.size(); ++c) widths[c] = utf8_width(header[c]);
    for (const auto& row : rows) {
        for (std::size_t c = 0; c < header.size(); ++c) {
            widths[c] = std::max(widths[c], utf8_width(row[c]));
        }
    }
    return widths;
}

// Columns 0 (mark) and 1 (mode) are text, left-aligned; the rest are numbers.
std::string table_line(const TableRow& cells, const std::vector<std::size_t>& widths) {
    std::string text;
    for (std::size_t c = 0; c < widths.size(); ++c) {
        if (c > 0) text += "  ";
        text += pad(cells[c], widths[c], c <= 1);
    }
    while (!text.empty() && text.back() == ' ') text.pop_back();
    return text + "\n";
}

// "title | machine | WxH | N frames", the empty parts left out.
std::string context_line(const BenchReport& report) {
    std::vector<std::string> parts;
    if (!report.title.empty()) parts.push_back(report.title);
    if (!report.machine.empty()) parts.push_back(report.machine);
    if (report.width > 0 && report.height > 0) {
        parts.push_back(std::to_string(report.width) + "x" + std::to_string(report.height));
    }
    if (report.frames > 0) parts.push_back(std::to_string(report.frames) + " frames");
    std::string context;
    for (std::size_t i = 0; i < parts.size(); ++i) {
        if (i > 0) context += " | ";
        context += parts[i];
    }
    return context + "\n";
}

std::string table_legend(const BenchReport& report, const std::optional<double>& base) {
    std::string legend =
        std::string("* = Pareto-optimal (no other mode is as fast and as accurate: median frame time vs ") +
        (report.axis == ErrorAxis::flip ? "mean FLIP" : "interior mean |d|") + "); ratio = median / baseline median";
    if (report.baseline) {
        legend += " (b = baseline " + report.baseline->mode +
                  (base ? ", " + fixed(*base, 3) + " ms" : std::string(", no usable time")) + ")";
    } else {
        legend += " (no baseline: '-')";
    }
    if (report.textbook) {
        const std::optional<double> textbook = textbook_median(report);
        legend += "; x tb = median / the textbook shader's (t = " + report.textbook->mode +
                  (textbook ? ", " + fixed(*textbook, 3) + " ms" : std::string(", no usable time")) +
                  ": per-fragment Phong as a tutorial writes it, one directional light, no guards)";
    }
    legend += "; errors in 8-bit levels, int = interior, sil = silhouette; FLIP = mean LDR-FLIP of the picture";
    return legend + "\n";
}

}  // namespace

std::string format_table(const BenchReport& report) {
    const std::vector<bool> front = pareto_front(report.results, report.axis);
    const std::optional<double> base = baseline_median(report);
    const std::optional<double> textbook = textbook_median(report);

    std::vector<TableRow> rows;
    if (report.baseline) rows.push_back(table_row(*report.baseline, "b", base, textbook));
    if (report.textbook) rows.push_back(table_row(*report.textbook, "t", base, textbook));
    for (std::size_t i : time_order(report.results)) {
        rows.push_back(table_row(report.results[i], front[i] ? "*" : "", base, textbook));
    }
    const std::vector<std::size_t> widths = column_widths(rows);

    std::string out;
    if (!report.title.empty() || !report.machine.empty()) out += context_line(report);
    out += table_line(table_header(), widths);
    std::size_t total = 0;
    for (std::size_t c = 0; c < widths.size(); ++c) total += widths[c] + (c > 0 ? 2 : 0);
    out += std::string(total, '-') + "\n";
    for (const auto& row : rows) out += table_line(row, widths);
    out += table_legend(report, base);
    return out;
}

// ---------------------------------------------------------------------------------------------
// CSV
// ---------------------------------------------------------------------------------------------

std::string to_csv(const BenchReport& report) {
    const std::vector<bool> front = pareto_front(report.results, report.axis);
    const std::optional<double> base = baseline_median(report);
    const std::optional<double> textbook = textbook_median(report);

    std::string out =
        "kind,mode,frames,median_ms,p10_ms,p90_ms,min_ms,max_ms,ratio,gpu_median_ms,gpu_p10_ms,"
        "gpu_p90_ms,submit_median_ms,submit_p10_ms,submit_p90_ms,pareto,interior_max,"
        "interior_mean,interior_p99,interior_psnr_db,interior_pixels,silhouette_max,"
        "silhouette_mean,silhouette_p99,silhouette_psnr_db,silhouette_pixels,triangles,flip_mean,"
        "textbook_ratio\n";

    const auto stats3 = [](const std::vector<double>& samples, std::string& row) {
        if (!has_samples(samples)) {
            row += ",,,";
            return;
        }
        const TimeSummary s = summarize(samples);
        row += "," + shortest(s.median) + "," + shortest(s.p10) + "," + shortest(s.p90);
    };
    const auto errors = [](const ErrorStats& e, std::string& row) {
        row += "," + std::to_string(e.max_delta) + "," + shortest(e.mean_delta) + "," +
               shortest(e.p99_delta) + "," + shortest(e.psnr_db) + "," + std::to_string(e.pixels);
    };
    const auto add = [&](const BenchResult& r, const char* kind, bool pareto) {
        std::string row = std::string(kind) + "," + csv_field(r.mode) + "," +
                          std::to_string(r.frame_ms.size());
        if (has_time(r)) {
            const TimeSummary t = summarize(r.frame_ms);
            row += "," + shortest(t.median) + "," + shortest(t.p10) + "," + shortest(t.p90) + "," +
                   shortest(t.min) + "," + shortest(t.max);
        } else {
            row += ",,,,,";
        }
        const std::optional<double> ratio = ratio_of(r, base);
        row += "," + (ratio ? shortest(*ratio) : std::string());
        stats3(r.gpu_ms, row);
        stats3(r.submit_ms, row);
        row += pareto ? ",1" : ",0";
        errors(r.interior, row);
        errors(r.silhouette, row);
        row += "," + std::to_string(r.triangles);
        row += "," + (std::isnan(r.flip_mean) ? std::string() : shortest(r.flip_mean));
        const std::optional<double> over_textbook = ratio_of(r, textbook);
        row += "," + (over_textbook ? shortest(*over_textbook) : std::string());
        out += row + "\n";
    };

    if (report.baseline) add(*report.baseline, "baseline", false);
    if (report.textbook) add(*report.textbook, "textbook", false);
    for (std::size_t i = 0; i < report.results.size(); ++i) {
        add(report.results[i], "mode", front[i]);
    }
    return out;
}

// ---------------------------------------------------------------------------------------------
// JSON
// ---------------------------------------------------------------------------------------------

std::string to_json(const BenchReport& report) {
    const std::vector<bool> front = pareto_front(report.results, report.axis);
    const std::optional<double> base = baseline_median(report);

    OrderedJson j = OrderedJson::object();
    j["title"] = report.title;
    j["machine"] = report.machine;
    j["width"] = report.width;
    j["height"] = report.height;
    j["frames"] = report.frames;
    const std::optional<double> textbook = textbook_median(report);
    j["baseline"] = report.baseline ? json_result(*report.baseline, false,
                                                  base ? std::optional<double>(1.0) : std::nullopt,
                                                  ratio_of(*report.baseline, textbook))
                                    : OrderedJson(nullptr);
    j["textbook"] = report.textbook ? json_result(*report.textbook, false, ratio_of(*report.textbook, base),
                                                  textbook ? std::optional<double>(1.0) : std::nullopt)
                                    : OrderedJson(nullptr);
    OrderedJson results = OrderedJson::array();
    OrderedJson pareto_modes = OrderedJson::array();
    for (std::size_t i = 0; i < report.results.size(); ++i) {
        const BenchResult& r = report.results[i];
        results.push_back(json_result(r, front[i], ratio_of(r, base), ratio_of(r, textbook)));
        if (front[i]) pareto_modes.push_back(r.mode);
    }
    j["results"] = std::move(results);
    j["pareto_modes"] = std::move(pareto_modes);
    j["pareto_axis"] = report.axis == ErrorAxis::flip ? "flip" : "abs";
    // Invalid UTF-8 in a mode or title is replaced rather than thrown on.
    return j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

// ---------------------------------------------------------------------------------------------
// SVG
// ---------------------------------------------------------------------------------------------

namespace {

constexpr double kSvgWidth = 860, kSvgHeight = 560;
constexpr double kLeft = 90, kRight = 40, kTop = 80, kBottom = 70;
constexpr double kPlotW = kSvgWidth - kLeft - kRight, kPlotH = kSvgHeight - kTop - kBottom;

// A result drawn on the plot: its median time, its interior mean |delta|, its index.
struct SvgPoint {
    double time, error;
    std::size_t index;
};

// The axes: x linear from 0 or log10 over whole decades, y linear from 0.
struct SvgAxes {
    bool log_x = false;
    double x_lo = 0, x_hi = 1;
    LinearAxis x_linear;
    int decade_lo = 0, decade_hi = 0;
    LinearAxis y_axis;

    double sx(double t) const {
        const double v = log_x ? std::log10(t) : t;
        return kLeft + (v - x_lo) / (x_hi - x_lo) * kPlotW;
    }
    double sy(double e) const { return kTop + kPlotH - e / y_axis.max * kPlotH; }
};

// The results that can be drawn: placeable, with a finite time and error.
std::vector<SvgPoint> svg_points_of(const BenchReport& report) {
    std::vector<SvgPoint> points;
    for (std::size_t i = 0; i < report.results.size(); ++i) {
        const BenchResult& r = report.results[i];
        if (!placeable(r, report.axis)) continue;
        const double t = median_time(r);
        const double e = axis_error(r, report.axis);
        if (!std::isfinite(t) || !std::isfinite(e)) continue;
        points.push_back({t, e, i});
    }
    return points;
}

std::optional<double> svg_baseline_time(const BenchReport& report) {
    if (!report.baseline || !has_time(*report.baseline)) return std::nullopt;
    const double t = median_time(*report.baseline);
    if (!std::isfinite(t)) return std::nullopt;
    return t;
}

// The axes over the plotted times (results and baseline) and errors.
SvgAxes svg_axes(const std::vector<SvgPoint>& points, const std::optional<double>& baseline_time) {
    std::vector<double> times;
    for (const SvgPoint& p : points) times.push_back(p.time);
    if (baseline_time) times.push_back(*baseline_time);
    double t_min = 0, t_max = 0;
    if (!times.empty()) {
        t_min = *std::min_element(times.begin(), times.end());
        t_max = *std::max_element(times.begin(), times.end());
    }
    SvgAxes axes;
    axes.log_x = !times.empty() && t_min > 0.0 && t_max / t_min > 20.0;
    if (axes.log_x) {
        axes.decade_lo = static_cast<int>(std::floor(std::log10(t_min) + 1e-12));
        axes.decade_hi = static_cast<int>(std::ceil(std::log10(t_max) - 1e-12));
        if (axes.decade_hi <= axes.decade_lo) axes.decade_hi = axes.decade_lo + 1;
        axes.x_lo = axes.decade_lo;
        axes.x_hi = axes.decade_hi;
    } else {
        axes.x_linear = linear_axis(t_max);
        axes.x_lo = 0;
        axes.x_hi = axes.x_linear.max;
    }
    double e_max = 0;
    for (const SvgPoint& p : points) e_max = std::max(e_max, p.error);
    axes.y_axis = linear_axis(e_max);
    return axes;
}

// The <svg> element, its title and background, the title line and the machine line.
std::string svg_heading(const BenchReport& report) {
    std::string s;
    s += "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" +
         fixed(kSvgWidth, 0) + "\" height=\"" + fixed(kSvgHeight, 0) + "\" viewBox=\"0 0 " +
         fixed(kSvgWidth, 0) + " " + fixed(kSvgHeight, 0) +
         "\" font-family=\"sans-serif\" font-size=\"12\">\n";
    s += "<title>" + xml_escape(report.title.empty() ? "phonglab bench" : report.title) +
         "</title>\n";
    s += "<rect x=\"0\" y=\"0\" width=\"" + fixed(kSvgWidth, 0) + "\" height=\"" +
         fixed(kSvgHeight, 0) + "\" fill=\"#ffffff\"/>\n";

    s += "<text x=\"" + svg_num(kSvgWidth / 2) +
         "\" y=\"28\" text-anchor=\"middle\" font-size=\"18\" font-weight=\"bold\">" +
         xml_escape(report.title.empty() ? "phonglab bench" : report.title) + "</text>\n";
    std::string sub = report.machine;
    if (report.width > 0 && report.height > 0) {
        sub += std::string(sub.empty() ? "" : " | ") + std::to_string(report.width) + "x" +
               std::to_string(report.height);
    }
    if (report.frames > 0) {
        sub += std::string(sub.empty() ? "" : " | ") + std::to_string(report.frames) + " frames";
    }
    s += "<text class=\"machine\" x=\"" + svg_num(kSvgWidth / 2) +
         "\" y=\"50\" text-anchor=\"middle\" fill=\"#555555\">" + xml_escape(sub) + "</text>\n";
    return s;
}

// The two axis lines, then the grid, the ticks and the tick labels of both axes.
std::string svg_grid(const SvgAxes& axes) {
    std::string s;
    s += "<g class=\"axes\" stroke=\"#000000\" stroke-width=\"1\">\n";
    s += "<line x1=\"" + svg_num(kLeft) + "\" y1=\"" + svg_num(kTop + kPlotH) + "\" x2=\"" +
         svg_num(kLeft + kPlotW) + "\" y2=\"" + svg_num(kTop + kPlotH) + "\"/>\n";
    s += "<line x1=\"" + svg_num(kLeft) + "\" y1=\"" + svg_num(kTop) + "\" x2=\"" + svg_num(kLeft) +
         "\" y2=\"" + svg_num(kTop + kPlotH) + "\"/>\n";
    s += "</g>\n";

    std::string grid, ticks, labels;
    const auto x_tick = [&](double px, const std::string& label) {
        grid += "<line x1=\"" + svg_num(px) + "\" y1=\"" + svg_num(kTop) + "\" x2=\"" + svg_num(px) +
                "\" y2=\"" + svg_num(kTop + kPlotH) + "\"/>\n";
        ticks += "<line x1=\"" + svg_num(px) + "\" y1=\"" + svg_num(kTop + kPlotH) + "\" x2=\"" +
                 svg_num(px) + "\" y2=\"" + svg_num(kTop + kPlotH + 5) + "\"/>\n";
        labels += "<text x=\"" + svg_num(px) + "\" y=\"" + svg_num(kTop + kPlotH + 19) +
                  "\" text-anchor=\"middle\">" + xml_escape(label) + "</text>\n";
    };
    if (axes.log_x) {
        for (int k = axes.decade_lo; k <= axes.decade_hi; ++k) {
            x_tick(axes.sx(std::pow(10.0, k)), fixed(std::pow(10.0, k), k < 0 ? -k : 0));
        }
    } else {
        const int n = static_cast<int>(std::lround(axes.x_linear.max / axes.x_linear.step));
        for (int i = 0; i <= n; ++i) {
            const double v = i * axes.x_linear.step;
            x_tick(axes.sx(v), fixed(v, axes.x_linear.decimals));
        }
    }
    const int n = static_cast<int>(std::lround(axes.y_axis.max / axes.y_axis.step));
    for (int i = 0; i <= n; ++i) {
        const double v = i * axes.y_axis.step;
        const double py = axes.sy(v);
        grid += "<line x1=\"" + svg_num(kLeft) + "\" y1=\"" + svg_num(py) + "\" x2=\"" +
                svg_num(kLeft + kPlotW) + "\" y2=\"" + svg_num(py) + "\"/>\n";
        ticks += "<line x1=\"" + svg_num(kLeft - 5) + "\" y1=\"" + svg_num(py) + "\" x2=\"" +
                 svg_num(kLeft) + "\" y2=\"" + svg_num(py) + "\"/>\n";
        labels += "<text x=\"" + svg_num(kLeft - 8) + "\" y=\"" + svg_num(py + 4) +
                  "\" text-anchor=\"end\">" + fixed(v, axes.y_axis.decimals) + "</text>\n";
    }
    s += "<g class=\"grid\" stroke=\"#e0e0e0\" stroke-width=\"1\">\n" + grid + "</g>\n";
    s += "<g class=\"ticks\" stroke=\"#000000\" stroke-width=\"1\">\n" + ticks + "</g>\n";
    s += "<g class=\"tick-labels\">\n" + labels + "</g>\n";
    return s;
}

std::string svg_axis_labels(const SvgAxes& axes, ErrorAxis error) {
    std::string s;
    s += "<text class=\"x-label\" x=\"" + svg_num(kLeft + kPlotW / 2) + "\" y=\"" +
         svg_num(kSvgHeight - 22) + "\" text-anchor=\"middle\">median frame time (ms, " +
         std::string(axes.log_x ? "log10" : "linear") + " scale)</text>\n";
    s += "<text class=\"y-label\" x=\"" + svg_num(22) + "\" y=\"" + svg_num(kTop + kPlotH / 2) +
         "\" text-anchor=\"middle\" transform=\"rotate(-90 " + svg_num(22) + " " +
         svg_num(kTop + kPlotH / 2) +
         ")\">" +
         (error == ErrorAxis::flip ? std::string("mean \xEA\x9F\xBBLIP of the picture (linear scale)")
                                   : std::string("interior mean |\xCE\x94| (8-bit levels, linear scale)")) +
         "</text>\n";
    return s;
}

// The baseline's dashed vertical line and its label.
std::string svg_baseline(const SvgAxes& axes, const BenchResult& baseline, double time) {
    const double px = axes.sx(time);
    std::string s;
    s += "<g class=\"baseline\">\n<line x1=\"" + svg_num(px) + "\" y1=\"" + svg_num(kTop) +
         "\" x2=\"" + svg_num(px) + "\" y2=\"" + svg_num(kTop + kPlotH) +
         "\" stroke=\"#888888\" stroke-width=\"1\" stroke-dasharray=\"4 3\"/>\n";
    s += "<text x=\"" + svg_num(px + 4) + "\" y=\"" + svg_num(kTop + 12) +
         "\" fill=\"#666666\">baseline " + xml_escape(baseline.mode) + " (" + fixed(time, 3) +
         " ms)</text>\n</g>\n";
    return s;
}

// The Pareto front: a step line through the front points in time order.
std::string svg_front(const SvgAxes& axes, const std::vector<SvgPoint>& points,
                      const std::vector<bool>& front) {
    std::vector<SvgPoint> front_points;
    for (const SvgPoint& p : points) {
        if (front[p.index]) front_points.push_back(p);
    }
    std::stable_sort(front_points.begin(), front_points.end(),
                     [](const SvgPoint& a, const SvgPoint& b) {
                         if (a.time != b.time) return a.time < b.time;
                         return a.error > b.error;
                     });
    std::string steps;
    for (std::size_t i = 0; i < front_points.size(); ++i) {
        if (i > 0) {
            steps += " " + svg_num(axes.sx(front_points[i].time)) + "," +
                     svg_num(axes.sy(front_points[i - 1].error));
        }
        steps += (i > 0 ? " " : "") + svg_num(axes.sx(front_points[i].time)) + "," +
                 svg_num(axes.sy(front_points[i].error));
    }
    return "<polyline class=\"pareto-front\" fill=\"none\" stroke=\"#d62728\" stroke-width=\"1.5\" "
           "points=\"" + steps + "\"/>\n";
}

// One circle and one label per point.
std::string svg_markers(const SvgAxes& axes, const std::vector<SvgPoint>& points,
                        const std::vector<bool>& front, const BenchReport& report) {
    std::string s = "<g class=\"points\">\n";
    for (const SvgPoint& p : points) {
        const double px = axes.sx(p.time), py = axes.sy(p.error);
        const bool on_front = front[p.index];
        s += "<circle cx=\"" + svg_num(px) + "\" cy=\"" + svg_num(py) + "\" r=\"4\" fill=\"" +
             (on_front ? "#d62728" : "#1f77b4") + "\" stroke=\"#000000\" stroke-width=\"0.5\"/>\n";
        const bool right_side = px > kLeft + kPlotW * 0.75;
        s += "<text x=\"" + svg_num(right_side ? px - 7 : px + 7) + "\" y=\"" + svg_num(py - 6) +
             "\"" + (right_side ? " text-anchor=\"end\"" : "") + ">" +
             xml_escape(report.results[p.index].mode) + "</text>\n";
    }
    s += "</g>\n";
    return s;
}

std::string svg_legend() {
    std::string s = "<g class=\"legend\">\n";
    // Swatches are squares, so that the only <circle> elements are the results' points.
    s += "<rect x=\"" + svg_num(kLeft + 6) + "\" y=\"" + svg_num(kTop - 18) +
         "\" width=\"8\" height=\"8\" fill=\"#d62728\"/>\n";
    s += "<text x=\"" + svg_num(kLeft + 18) + "\" y=\"" + svg_num(kTop - 10) +
         "\">Pareto-optimal (step line: Pareto front)</text>\n";
    s += "<rect x=\"" + svg_num(kLeft + 286) + "\" y=\"" + svg_num(kTop - 18) +
         "\" width=\"8\" height=\"8\" fill=\"#1f77b4\"/>\n";
    s += "<text x=\"" + svg_num(kLeft + 298) + "\" y=\"" + svg_num(kTop - 10) +
         "\">dominated</text>\n";
    s += "</g>\n";
    return s;
}

}  // namespace

std::string to_svg(const BenchReport& report) {
    const std::vector<bool> front = pareto_front(report.results, report.axis);
    const std::vector<SvgPoint> points = svg_points_of(report);
    const std::optional<double> baseline_time = svg_baseline_time(report);
    const SvgAxes axes = svg_axes(points, baseline_time);

    std::string s = svg_heading(report);
    s += svg_grid(axes);
    s += svg_axis_labels(axes, report.axis);
    if (baseline_time) s += svg_baseline(axes, *report.baseline, *baseline_time);
    s += svg_front(axes, points, front);
    s += svg_markers(axes, points, front, report);
    s += svg_legend();
    if (points.empty()) {
        s += "<text x=\"" + svg_num(kLeft + kPlotW / 2) + "\" y=\"" + svg_num(kTop + kPlotH / 2) +
             "\" text-anchor=\"middle\" fill=\"#888888\">no results</text>\n";
    }
    s += "</svg>\n";
    return s;
}

}  // namespace phonglab

// `phonglab bench`'s reporting half: timing summaries, error statistics against the ground
// truth, the Pareto front of time against error, and the table / CSV / JSON / SVG reports.
// GL-free and CLI-free: the timing loop (GL, timer queries) lives elsewhere and fills
// BenchResult; this file only does arithmetic and formatting.
//
// Determinism. format_table, to_csv, to_json and to_svg are pure functions of their input:
// the same BenchReport always gives the same bytes (no clocks, no locale: every number goes
// through std::to_chars, never printf/iostreams, so LC_NUMERIC cannot change a decimal point).
//
// Units. Times are milliseconds. Error values are |a - b| in 8-bit levels (0-255) of one of
// R, G, B (alpha ignored), as in `phonglab diff` (core/imaging/image_diff.hpp).
#pragma once

#include "core/imaging/image.hpp"
#include "core/imaging/image_metrics.hpp"

#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace phonglab {

// The error of one region of a render (core/imaging/image_metrics.hpp): max_delta, mean_delta,
// p99_delta and psnr_db over the masked pixels' R, G, B, and pixels, the masked pixels.
using ErrorStats = DeltaStats;

struct BenchResult {
    std::string mode;              // e.g. "fragment/phong/L4"
    std::vector<double> frame_ms;  // every timed frame (wall time incl. glFinish)
    std::vector<double> gpu_ms;    // may be empty when timer queries are unavailable
    std::vector<double> submit_ms; // CPU time to submit the frame's commands
    ErrorStats interior, silhouette;
    // The mean LDR-ꟻLIP error of the whole picture against the truth (core/imaging/flip.hpp,
    // the default 67 pixels per degree): the perceptual axis. NaN: not measured.
    double flip_mean = std::numeric_limits<double>::quiet_NaN();
    std::size_t triangles = 0;
};

// Which error the Pareto front and the SVG plot use: the interior mean |delta| (8-bit levels),
// or the perceptual mean ꟻLIP.
enum class ErrorAxis { abs, flip };

struct TimeSummary {
    double median = 0, p10 = 0, p90 = 0, min = 0, max = 0;
};

// Median, 10th and 90th percentile, min and max of `samples`. Percentiles interpolate
// linearly between order statistics (Hyndman & Fan type 7, numpy's default, R's default):
// with the n sorted values v[0..n-1], percentile p is at h = (n - 1) p, i.e.
// v[floor h] + (h - floor h) (v[floor h + 1] - v[floor h]). So the median of an even count is
// the mean of the two middle values. NaN samples are ignored; no (non-NaN) samples -> zeros.
TimeSummary summarize(const std::vector<double>& samples);

// Error statistics of a against b over the pixels i where mask[i] != 0 (row-major,
// mask.size() == width * height). Per pixel and channel the value is |a - b| of R, G, B;
// alpha is ignored. Over the 3 * pixels values:
//   max_delta  the largest;
//   mean_delta their mean;
//   p99_delta  the nearest-rank 99th percentile: sorted ascending, the value at 1-based rank
//              ceil(0.99 * count) (so with fewer than 100 values it is the maximum; e.g. one
//              value of 5 among 30 gives 5, and among 300 gives 0). Always one of the values.
//   psnr_db    10 log10(255^2 / MSE) with MSE the mean of the squared values; +inf when every
//              value is 0 (identical) and when no pixel is masked (pixels = 0, all zeros).
// Throws std::invalid_argument when a and b differ in size or the mask has the wrong length.
ErrorStats error_stats(const Image& a, const Image& b, const std::vector<std::uint8_t>& mask);

// Whether each result is on the Pareto front of (median frame time, error): the error the
// interior mean |delta| (ErrorAxis::abs) or flip_mean (ErrorAxis::flip);
// both to be minimised: result i is on the front when no other result j has
// time_j <= time_i and error_j <= error_i with at least one of them strictly smaller.
// Ties: results with equal time AND equal error do not dominate each other, so equal points
// are all on the front (or all off it, when something else dominates them). A result with no
// frame samples, or with a NaN median or NaN error, can be placed nowhere: it is never on the
// front and dominates nothing. Same length and order as `results`. The baseline is not a
// BenchResult of the list and takes no part.
std::vector<bool> pareto_front(const std::vector<BenchResult>& results, ErrorAxis axis = ErrorAxis::abs);

struct BenchReport {
    std::string title;    // e.g. "phonglab bench: sphere, tessellation 4"
    std::string machine;  // e.g. "llvmpipe (LLVM 15.0.6, 256 bits); 16 CPUs"
    int width = 0, height = 0;
    int frames = 0;       // timed frames per mode (after warm-up)
    std::optional<BenchResult> baseline;  // the same geometry with a constant-colour shader
    // The same geometry with per-fragment Phong as a tutorial writes it (one directional
    // light, no guards): every mode's price over the textbook, the "x tb" column.
    std::optional<BenchResult> textbook;
    std::vector<BenchResult> results;
    ErrorAxis axis = ErrorAxis::abs;      // the front's and the plot's error
};

// The aligned text table, each line ending in '\n':
//   [context line: "title | machine | WxH | N frames", the empty parts left out; omitted when
//    title and machine are both empty]
//   header line
//   rule line of '-'
//   the baseline row, when there is one (mark column "b"), then the textbook row ("t")
//   one row per result, sorted by median frame time ascending (ties: by mode, then input
//   order; results with no frame samples last), mark column "*" on the Pareto front
//   legend line
// Columns: mark, mode, median ms, p10-p90 ms, ratio (median / baseline median, 2 decimals;
// "-" without a baseline or when its median is not > 0), gpu ms (median, "-" without
// samples), submit ms (median, "-" without samples), int max, int mean, int p99, int PSNR,
// sil max, sil mean, sil p99, FLIP (flip_mean, 4 decimals, "-" when not measured), tris,
// x tb (median / textbook median, 2 decimals; "-" without a textbook row).
// Times have 3 decimals, mean |delta| 3, PSNR 2 ("inf"
// when identical), p99 is printed as an integer when it is one (else 2 decimals). Text
// columns are left-aligned, numbers right-aligned, two spaces apart; widths count UTF-8 code
// points.
std::string format_table(const BenchReport& report);

// CSV: one header row, then the baseline row (kind "baseline") and the textbook row (kind
// "textbook") when there are, then one
// row per result (kind "mode") in input order. Lines end in "\n" (LF). Fields needing it
// (',', '"', CR or LF; in practice the mode) are quoted per RFC 4180, '"' doubled. Numbers are
// the shortest text that reads back as the same double (std::to_chars); PSNR +inf is "inf";
// a statistic without samples (gpu, submit, frame) is an empty field; ratio is empty without
// a baseline; pareto is 1 / 0 (0 for the baseline). Columns:
//   kind,mode,frames,median_ms,p10_ms,p90_ms,min_ms,max_ms,ratio,gpu_median_ms,gpu_p10_ms,
//   gpu_p90_ms,submit_median_ms,submit_p10_ms,submit_p90_ms,pareto,interior_max,
//   interior_mean,interior_p99,interior_psnr_db,interior_pixels,silhouette_max,
//   silhouette_mean,silhouette_p99,silhouette_psnr_db,silhouette_pixels,triangles,flip_mean,
//   textbook_ratio
// (flip_mean empty when not measured, textbook_ratio without a textbook row)
std::string to_csv(const BenchReport& report);

// JSON: one object, 2-space indent, trailing newline, keys in this order:
//   title, machine, width, height, frames,
//   baseline: a result object or null, textbook: a result object or null,
//   results: [result object, ...] in input order,
//   pareto_modes: [mode, ...] of the front, in input order.
// A result object: mode, triangles, pareto (bool; false for the baseline),
//   ratio (median / baseline median; null without a usable baseline, and for the baseline 1),
//   frame_ms, gpu_ms, submit_ms: {count, median, p10, p90, min, max, samples: [...]}
//     (gpu_ms / submit_ms are null when they have no samples),
//   interior, silhouette: {max_delta, mean_delta, p99_delta, psnr_db, pixels}, flip_mean
//   (null when not measured), textbook_ratio (median / textbook median, or null); and at the
//   end of the report, pareto_axis: "abs" or "flip".
// Infinities are the strings "inf" / "-inf"; a NaN is null.
std::string to_json(const BenchReport& report);

// A self-contained SVG 1.1 document (no scripts, no external references, UTF-8, starts with
// "<svg", ends with "</svg>\n"), 860 x 560 px: a scatter of the report's error (y, linear
// from 0) against median frame time (x). The x axis is linear from 0, or log10 when every
// plotted time is > 0 and max / min > 20 (the axis label says "linear" or "log10"); the
// plotted times are the results' medians and the baseline's (drawn as a dashed vertical line
// labelled "baseline"). Axes carry "nice" ticks (1, 2, 5 x 10^k; decades on a log axis) with
// labels. Each result with frame samples is one <circle> (front points filled red, others
// blue) with a <text> label of its mode; results without frame samples are not drawn. The
// Pareto front is one <polyline class="pareto-front"> stepping through the front points in
// time order: right at the error of one point to the time of the next, then down to its
// error (the boundary of the dominated region). Title, then a line with the machine, size and
// frame count. Text is XML-escaped (& < > " '); control characters become '?'.
std::string to_svg(const BenchReport& report);

}  // namespace phonglab

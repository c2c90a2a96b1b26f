// renderer/bench_report: timing summaries, error statistics, the Pareto front, and the table,
// CSV, JSON and SVG reports of `phonglab bench`.
#include "bench/bench_report.hpp"
#include "tests/support/images.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

using phonglab::BenchReport;
using phonglab::BenchResult;
using phonglab::error_stats;
using phonglab::ErrorAxis;
using phonglab::ErrorStats;
using phonglab::format_table;
using phonglab::Image;
using phonglab::testing::solid_image;
using phonglab::pareto_front;
using phonglab::summarize;
using phonglab::TimeSummary;
using phonglab::to_csv;
using phonglab::to_json;
using phonglab::to_svg;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

BenchResult make_result(const std::string& mode, std::vector<double> frames, double mean_error) {
    BenchResult r;
    r.mode = mode;
    r.frame_ms = std::move(frames);
    r.submit_ms = {0.1, 0.2, 0.3};
    r.interior.mean_delta = mean_error;
    r.interior.max_delta = 7;
    r.interior.p99_delta = 3;
    r.interior.psnr_db = 41.5;
    r.interior.pixels = 1000;
    r.silhouette.mean_delta = 2.5;
    r.silhouette.max_delta = 40;
    r.silhouette.p99_delta = 30;
    r.silhouette.psnr_db = 25.0;
    r.silhouette.pixels = 100;
    r.triangles = 1280;
    return r;
}

std::vector<std::string> split_lines(const std::string& text) {
    std::vector<std::string> lines;
    std::string line;
    std::istringstream in(text);
    while (std::getline(in, line)) lines.push_back(line);
    return lines;
}

// A minimal RFC 4180 record parser (one line, no embedded line breaks needed here).
std::vector<std::string> parse_csv_line(const std::string& line) {
    std::vector<std::string> fields;
    std::string field;
    bool quoted = false;
    for (std::size_t i = 0; i < line.size(); ++i) {
        const char c = line[i];
        if (quoted) {
            if (c == '"') {
                if (i + 1 < line.size() && line[i + 1] == '"') {
                    field += '"';
                    ++i;
                } else {
                    quoted = false;
                }
            } else {
                field += c;
            }
        } else if (c == '"') {
            quoted = true;
        } else if (c == ',') {
            fields.push_back(field);
            field.clear();
        } else {
            field += c;
        }
    }
    fields.push_back(field);
    return fields;
}

std::size_t count_of(const std::string& text, const std::string& needle) {
    std::size_t n = 0;
    for (std::size_t pos = text.find(needle); pos != std::string::npos;
         pos = text.find(needle, pos + needle.size())) {
        ++n;
    }
    return n;
}

// The data rows of the table (between the rule line and the legend).
std::vector<std::string> table_rows(const std::string& table) {
    const std::vector<std::string> lines = split_lines(table);
    std::vector<std::string> rows;
    bool in_rows = false;
    for (std::size_t i = 0; i + 1 < lines.size(); ++i) {  // the last line is the legend
        if (in_rows) rows.push_back(lines[i]);
        if (!lines[i].empty() && lines[i].find_first_not_of('-') == std::string::npos) {
            in_rows = true;
        }
    }
    return rows;
}

std::vector<std::string> words(const std::string& line) {
    std::vector<std::string> out;
    std::istringstream in(line);
    std::string w;
    while (in >> w) out.push_back(w);
    return out;
}

BenchReport sample_report() {
    BenchReport report;
    report.title = "bench: sphere L4";
    report.machine = "llvmpipe (LLVM 15)";
    report.width = 256;
    report.height = 256;
    report.frames = 3;
    report.baseline = make_result("constant", {0.9, 1.0, 1.1}, 90.0);
    report.results.push_back(make_result("slow-accurate", {3.9, 4.0, 4.1}, 0.5));  // front
    report.results.push_back(make_result("fast-rough", {1.4, 1.5, 1.6}, 3.0));     // front
    report.results.push_back(make_result("dominated", {4.5, 5.0, 5.5}, 4.0));       // off
    report.results.push_back(make_result("mid", {2.0, 2.0, 2.0}, 1.0));             // front
    return report;
}

// ---------------------------------------------------------------------------------------------
// summarize
// ---------------------------------------------------------------------------------------------

TEST(Summarize, EmptyIsZeros) {
    const TimeSummary s = summarize({});
    EXPECT_EQ(s.median, 0.0);
    EXPECT_EQ(s.p10, 0.0);
    EXPECT_EQ(s.p90, 0.0);
    EXPECT_EQ(s.min, 0.0);
    EXPECT_EQ(s.max, 0.0);
}

TEST(Summarize, OddCountMedianIsTheMiddleValue) {
    const TimeSummary s = summarize({5.0, 1.0, 3.0, 2.0, 4.0});
    EXPECT_DOUBLE_EQ(s.median, 3.0);
    EXPECT_DOUBLE_EQ(s.min, 1.0);
    EXPECT_DOUBLE_EQ(s.max, 5.0);
    // h = 4 * 0.1 = 0.4 -> 1 + 0.4 * (2 - 1); h = 3.6 -> 4 + 0.6 * (5 - 4).
    EXPECT_DOUBLE_EQ(s.p10, 1.4);
    EXPECT_DOUBLE_EQ(s.p90, 4.6);
}

TEST(Summarize, EvenCountMedianIsTheMeanOfTheMiddleTwo) {
    const TimeSummary s = summarize({4.0, 1.0, 3.0, 2.0});
    EXPECT_DOUBLE_EQ(s.median, 2.5);
    // h = 3 * 0.1 = 0.3 -> 1.3; h = 2.7 -> 3.7.
    EXPECT_DOUBLE_EQ(s.p10, 1.3);
    EXPECT_DOUBLE_EQ(s.p90, 3.7);
}

TEST(Summarize, ElevenValuesHitOrderStatisticsExactly) {
    std::vector<double> v;
    for (int i = 10; i >= 0; --i) v.push_back(10.0 * i);  // 0, 10, ..., 100 (shuffled order)
    const TimeSummary s = summarize(v);
    EXPECT_DOUBLE_EQ(s.p10, 10.0);
    EXPECT_DOUBLE_EQ(s.median, 50.0);
    EXPECT_DOUBLE_EQ(s.p90, 90.0);
}

TEST(Summarize, SingleSampleAndNaNsIgnored) {
    const TimeSummary one = summarize({7.25});
    EXPECT_EQ(one.median, 7.25);
    EXPECT_EQ(one.p10, 7.25);
    EXPECT_EQ(one.p90, 7.25);
    const TimeSummary with_nan = summarize({std::nan(""), 1.0, 3.0});
    EXPECT_DOUBLE_EQ(with_nan.median, 2.0);
    EXPECT_EQ(summarize({std::nan("")}).median, 0.0);
}

// ---------------------------------------------------------------------------------------------
// error_stats
// ---------------------------------------------------------------------------------------------

TEST(ErrorStats, IdenticalImagesAreZeroAndInfinitePsnr) {
    const Image a = solid_image(4, 4, 10, 20, 30);
    const std::vector<std::uint8_t> mask(16, 1);
    const ErrorStats e = error_stats(a, a, mask);
    EXPECT_EQ(e.pixels, 16u);
    EXPECT_EQ(e.max_delta, 0);
    EXPECT_EQ(e.mean_delta, 0.0);
    EXPECT_EQ(e.p99_delta, 0.0);
    EXPECT_EQ(e.psnr_db, kInf);
}

TEST(ErrorStats, OneChannelOffByFiveAmongTenMaskedPixels) {
    // 5x4 = 20 pixels; the left half (x < 2, plus two of x == 2) ... simpler: the first 10 in
    // row-major order are masked.
    const Image a = solid_image(5, 4, 100, 100, 100);
    Image b = a;
    b.at(3, 1)[1] = 105;  // pixel index 8: masked, green off by 5
    b.at(2, 3)[0] = 0;    // pixel index 17: unmasked, ignored
    b.at(4, 3)[2] = 255;  // pixel index 19: unmasked, ignored
    b.at(0, 0)[3] = 0;    // alpha is ignored
    std::vector<std::uint8_t> mask(20, 0);
    for (int i = 0; i < 10; ++i) mask[i] = 1;

    const ErrorStats e = error_stats(a, b, mask);
    EXPECT_EQ(e.pixels, 10u);
    EXPECT_EQ(e.max_delta, 5);
    EXPECT_DOUBLE_EQ(e.mean_delta, 5.0 / 30.0);
    // Nearest rank: ceil(0.99 * 30) = 30, the largest of the 30 values.
    EXPECT_EQ(e.p99_delta, 5.0);
    EXPECT_DOUBLE_EQ(e.psnr_db, 10.0 * std::log10(255.0 * 255.0 / (25.0 / 30.0)));

    // Symmetric.
    const ErrorStats r = error_stats(b, a, mask);
    EXPECT_EQ(r.max_delta, e.max_delta);
    EXPECT_EQ(r.mean_delta, e.mean_delta);
    EXPECT_EQ(r.psnr_db, e.psnr_db);
}

TEST(ErrorStats, P99IsNearestRank) {
    // 100 pixels = 300 values; one value of 9: rank ceil(297) = 297 is still 0.
    const Image a = solid_image(10, 10, 50, 50, 50);
    Image b = a;
    b.at(5, 5)[0] = 59;
    const std::vector<std::uint8_t> mask(100, 1);
    EXPECT_EQ(error_stats(a, b, mask).p99_delta, 0.0);
    EXPECT_EQ(error_stats(a, b, mask).max_delta, 9);
    // Four pixels fully off by 9 (12 values) reach rank 297 (the top 12 are 289..300).
    for (int x = 0; x < 4; ++x) {
        for (int c = 0; c < 3; ++c) b.at(x, 0)[c] = 59;
    }
    EXPECT_EQ(error_stats(a, b, mask).p99_delta, 9.0);
}

TEST(ErrorStats, UnmaskedDifferencesIgnoredAndEmptyMask) {
    const Image a = solid_image(3, 3, 0, 0, 0);
    const Image b = solid_image(3, 3, 255, 255, 255);
    const ErrorStats none = error_stats(a, b, std::vector<std::uint8_t>(9, 0));
    EXPECT_EQ(none.pixels, 0u);
    EXPECT_EQ(none.max_delta, 0);
    EXPECT_EQ(none.mean_delta, 0.0);
    EXPECT_EQ(none.psnr_db, kInf);

    const ErrorStats all = error_stats(a, b, std::vector<std::uint8_t>(9, 255));
    EXPECT_EQ(all.max_delta, 255);
    EXPECT_DOUBLE_EQ(all.mean_delta, 255.0);
    EXPECT_DOUBLE_EQ(all.psnr_db, 0.0);
}

TEST(ErrorStats, SizeMismatchThrows) {
    const Image a = solid_image(3, 3, 0, 0, 0);
    const Image b = solid_image(3, 2, 0, 0, 0);
    EXPECT_THROW(error_stats(a, b, std::vector<std::uint8_t>(9, 1)), std::invalid_argument);
    EXPECT_THROW(error_stats(a, a, std::vector<std::uint8_t>(8, 1)), std::invalid_argument);
}

// ---------------------------------------------------------------------------------------------
// pareto_front
// ---------------------------------------------------------------------------------------------

TEST(ParetoFront, DominatedPointsAreOff) {
    std::vector<BenchResult> r;
    r.push_back(make_result("a", {1.0}, 5.0));  // fastest: front
    r.push_back(make_result("b", {2.0}, 2.0));  // front
    r.push_back(make_result("c", {3.0}, 0.5));  // most accurate: front
    r.push_back(make_result("d", {2.5}, 3.0));  // dominated by b
    r.push_back(make_result("e", {3.0}, 0.7));  // same time as c, worse: dominated
    r.push_back(make_result("f", {1.0}, 6.0));  // same time as a, worse: dominated
    EXPECT_EQ(pareto_front(r), (std::vector<bool>{true, true, true, false, false, false}));
}

// On the perceptual axis the front is of (time, mean ꟻLIP): a mode whose |delta| is worse but
// whose picture looks closer can be on it, and a mode without a ꟻLIP value is nowhere.
TEST(ParetoFront, OnTheFlipAxisTheFrontIsOfTheFlipMean) {
    std::vector<BenchResult> r;
    r.push_back(make_result("fast", {1.0}, 0.3));  // abs: front; flip: dominated by "vertex"
    r.push_back(make_result("vertex", {1.0}, 0.5));
    r.push_back(make_result("slow", {3.0}, 0.1));
    r.push_back(make_result("unmeasured", {0.5}, 9.0));
    r[0].flip_mean = 0.02;
    r[1].flip_mean = 0.01;
    r[2].flip_mean = 0.005;
    EXPECT_EQ(pareto_front(r), (std::vector<bool>{true, false, true, true}));
    EXPECT_EQ(pareto_front(r, ErrorAxis::flip), (std::vector<bool>{false, true, true, false}));

    BenchReport report = sample_report();
    report.results[0].flip_mean = 0.0125;
    report.axis = ErrorAxis::flip;
    const std::string table = format_table(report);
    EXPECT_NE(table.find("0.0125"), std::string::npos) << table;
    EXPECT_NE(table.find("vs mean FLIP"), std::string::npos) << table;
    const auto j = nlohmann::json::parse(to_json(report));
    EXPECT_EQ(j["pareto_axis"], "flip");
    EXPECT_DOUBLE_EQ(j["results"][0]["flip_mean"].get<double>(), 0.0125);
    EXPECT_TRUE(j["results"][1]["flip_mean"].is_null());
    EXPECT_NE(to_svg(report).find("LIP of the picture"), std::string::npos);
}

TEST(ParetoFront, EqualPointsAreBothOnTheFront) {
    std::vector<BenchResult> r;
    r.push_back(make_result("x", {2.0}, 1.0));
    r.push_back(make_result("y", {2.0}, 1.0));
    r.push_back(make_result("z", {3.0}, 1.0));  // dominated by both (slower, same error)
    EXPECT_EQ(pareto_front(r), (std::vector<bool>{true, true, false}));
    // Equal points that something else dominates are both off.
    r.push_back(make_result("w", {1.0}, 0.5));
    EXPECT_EQ(pareto_front(r), (std::vector<bool>{false, false, false, true}));
}

TEST(ParetoFront, UntimedResultsAreNeverOnTheFrontAndDominateNothing) {
    std::vector<BenchResult> r;
    r.push_back(make_result("untimed", {}, 0.0));
    r.push_back(make_result("timed", {4.0}, 9.0));
    EXPECT_EQ(pareto_front(r), (std::vector<bool>{false, true}));
    EXPECT_TRUE(pareto_front({}).empty());
}

// ---------------------------------------------------------------------------------------------
// format_table
// ---------------------------------------------------------------------------------------------

TEST(FormatTable, SortedByTimeWithFrontMarkedAndRatios) {
    const std::string table = format_table(sample_report());
    const std::vector<std::string> rows = table_rows(table);
    ASSERT_EQ(rows.size(), 5u);  // baseline + 4

    // Baseline row first, mark "b", ratio 1.00.
    const std::vector<std::string> base = words(rows[0]);
    ASSERT_GE(base.size(), 6u);
    EXPECT_EQ(base[0], "b");
    EXPECT_EQ(base[1], "constant");
    EXPECT_EQ(base[2], "1.000");
    EXPECT_EQ(base[4], "1.00");

    // Then by median ascending: fast-rough 1.5, mid 2.0, slow-accurate 4.0, dominated 5.0.
    const std::vector<std::string> expected_modes{"fast-rough", "mid", "slow-accurate",
                                                  "dominated"};
    const std::vector<std::string> expected_ratio{"1.50", "2.00", "4.00", "5.00"};
    const std::vector<bool> expected_front{true, true, true, false};
    for (std::size_t i = 0; i < 4; ++i) {
        const std::vector<std::string> w = words(rows[i + 1]);
        const std::size_t m = expected_front[i] ? 1 : 0;  // an empty mark column has no word
        ASSERT_GT(w.size(), m + 3) << rows[i + 1];
        if (expected_front[i]) {
            EXPECT_EQ(w[0], "*") << rows[i + 1];
        }
        EXPECT_EQ(w[m], expected_modes[i]);
        EXPECT_EQ(w[m + 3], expected_ratio[i]) << rows[i + 1];
        EXPECT_EQ(rows[i + 1].front(), expected_front[i] ? '*' : ' ');
    }

    // Header, legend, context line.
    const std::vector<std::string> lines = split_lines(table);
    EXPECT_EQ(lines[0], "bench: sphere L4 | llvmpipe (LLVM 15) | 256x256 | 3 frames");
    EXPECT_NE(lines[1].find("median ms"), std::string::npos);
    EXPECT_NE(lines[1].find("ratio"), std::string::npos);
    EXPECT_NE(lines[1].find("int PSNR"), std::string::npos);
    EXPECT_NE(lines.back().find("Pareto"), std::string::npos);
    EXPECT_NE(lines.back().find("ratio = median / baseline median"), std::string::npos);
}

TEST(FormatTable, ColumnsAreAligned) {
    const std::string table = format_table(sample_report());
    const std::vector<std::string> lines = split_lines(table);
    // The header and every row end at the same column (the right-aligned triangles column).
    const std::size_t width = lines[1].size();
    for (const std::string& row : table_rows(table)) EXPECT_EQ(row.size(), width) << row;
    // "median ms" right edge matches each row's median value right edge.
    const std::size_t header_end = lines[1].find("median ms") + std::string("median ms").size();
    for (const std::string& row : table_rows(table)) {
        EXPECT_EQ(row[header_end - 1], '0') << row;  // x.x00 / x.500: ends in a digit there
        EXPECT_EQ(row[header_end], ' ') << row;
    }
}

TEST(FormatTable, NoBaselineGivesDashRatioAndMissingGpuIsDash) {
    BenchReport report = sample_report();
    report.baseline.reset();
    report.results[0].gpu_ms = {0.5, 0.7, 0.6};
    const std::string table = format_table(report);
    const std::vector<std::string> rows = table_rows(table);
    ASSERT_EQ(rows.size(), 4u);
    for (const std::string& row : rows) {
        const std::vector<std::string> w = words(row);
        const std::size_t m = w[0] == "*" ? 1 : 0;
        EXPECT_EQ(w[m + 3], "-") << row;
        if (w[m] == "slow-accurate") {
            EXPECT_EQ(w[m + 4], "0.600") << row;
        } else {
            EXPECT_EQ(w[m + 4], "-") << row;
        }
    }
}

TEST(FormatTable, IsDeterministicAndShowsInfinitePsnr) {
    BenchReport report = sample_report();
    report.results[1].interior.psnr_db = kInf;
    EXPECT_EQ(format_table(report), format_table(report));
    EXPECT_NE(format_table(report).find(" inf "), std::string::npos);
}

// ---------------------------------------------------------------------------------------------
// CSV
// ---------------------------------------------------------------------------------------------

TEST(Csv, ParsesBackWithQuotedModes) {
    BenchReport report = sample_report();
    report.results[0].mode = "vertex, gouraud";
    report.results[1].mode = "say \"hi\"";
    const std::string csv = to_csv(report);
    const std::vector<std::string> lines = split_lines(csv);
    ASSERT_EQ(lines.size(), 6u);  // header + baseline + 4
    const std::vector<std::string> header = parse_csv_line(lines[0]);
    EXPECT_EQ(header.size(), 29u);
    EXPECT_EQ(header.back(), "textbook_ratio");
    EXPECT_EQ(header[0], "kind");
    EXPECT_EQ(header[1], "mode");
    for (const std::string& line : lines) {
        EXPECT_EQ(parse_csv_line(line).size(), header.size()) << line;
    }
    EXPECT_NE(csv.find("\"vertex, gouraud\""), std::string::npos);
    EXPECT_NE(csv.find("\"say \"\"hi\"\"\""), std::string::npos);

    const auto column = [&](const std::string& name) {
        for (std::size_t i = 0; i < header.size(); ++i) {
            if (header[i] == name) return i;
        }
        ADD_FAILURE() << "no column " << name;
        return std::size_t{0};
    };
    const std::vector<std::string> base = parse_csv_line(lines[1]);
    EXPECT_EQ(base[0], "baseline");
    EXPECT_EQ(base[1], "constant");
    EXPECT_EQ(base[column("pareto")], "0");
    EXPECT_EQ(base[column("ratio")], "1");

    const std::vector<std::string> first = parse_csv_line(lines[2]);
    EXPECT_EQ(first[0], "mode");
    EXPECT_EQ(first[1], "vertex, gouraud");
    EXPECT_EQ(first[column("frames")], "3");
    EXPECT_EQ(first[column("median_ms")], "4");
    EXPECT_EQ(std::stod(first[column("ratio")]), 4.0);
    EXPECT_EQ(first[column("pareto")], "1");
    EXPECT_EQ(first[column("gpu_median_ms")], "");  // no timer queries
    EXPECT_EQ(first[column("submit_median_ms")], "0.2");
    EXPECT_EQ(first[column("interior_psnr_db")], "41.5");
    EXPECT_EQ(first[column("triangles")], "1280");
    EXPECT_EQ(parse_csv_line(lines[2 + 1])[1], "say \"hi\"");
    EXPECT_EQ(parse_csv_line(lines[2 + 2])[column("pareto")], "0");  // "dominated"
    EXPECT_EQ(csv, to_csv(report));
}

// The textbook row: after the baseline in the table ("t"), every row's median over its median
// in the last column ("x tb"), a CSV row of kind "textbook" and a textbook_ratio column, a JSON
// object of its own and a textbook_ratio per result; without one, "-", empty and null.
TEST(Textbook, EveryRowIsPricedOverTheTextbookShader) {
    BenchReport report = sample_report();
    report.textbook = make_result("textbook", {1.9, 2.0, 2.1}, 0.5);
    const std::vector<std::string> lines = split_lines(format_table(report));
    ASSERT_GE(lines.size(), 8u);
    EXPECT_NE(lines[1].find("x tb"), std::string::npos) << lines[1];
    EXPECT_EQ(lines[3].rfind("b  constant", 0), 0u) << lines[3];
    EXPECT_EQ(lines[4].rfind("t  textbook", 0), 0u) << lines[4];
    const auto last_cell = [](const std::string& line) { return line.substr(line.find_last_of(' ') + 1); };
    EXPECT_EQ(last_cell(lines[3]), "0.50");  // 1.0 / 2.0
    EXPECT_EQ(last_cell(lines[4]), "1.00");
    EXPECT_EQ(last_cell(lines[5]), "0.75");  // fast-rough, 1.5 ms: the fastest result comes first
    EXPECT_NE(lines.back().find("x tb = median / the textbook shader's (t = textbook, 2.000 ms"), std::string::npos)
        << lines.back();

    const std::vector<std::string> csv = split_lines(to_csv(report));
    ASSERT_EQ(csv.size(), 7u);  // header, baseline, textbook, 4 results
    EXPECT_EQ(parse_csv_line(csv[2])[0], "textbook");
    EXPECT_EQ(parse_csv_line(csv[2]).back(), "1");
    EXPECT_EQ(parse_csv_line(csv[3]).back(), "2");  // slow-accurate, 4 ms

    const nlohmann::json j = nlohmann::json::parse(to_json(report));
    EXPECT_EQ(j.at("textbook").at("mode"), "textbook");
    EXPECT_EQ(j.at("textbook").at("ratio").get<double>(), 2.0);  // over the constant baseline
    EXPECT_EQ(j.at("results").at(0).at("textbook_ratio").get<double>(), 2.0);
    EXPECT_EQ(j.at("baseline").at("textbook_ratio").get<double>(), 0.5);

    report.textbook.reset();
    EXPECT_EQ(last_cell(split_lines(format_table(report))[3]), "-");
    EXPECT_EQ(parse_csv_line(split_lines(to_csv(report))[2]).back(), "");
    EXPECT_TRUE(nlohmann::json::parse(to_json(report)).at("textbook").is_null());
    EXPECT_TRUE(nlohmann::json::parse(to_json(report)).at("results").at(0).at("textbook_ratio").is_null());
}

// ---------------------------------------------------------------------------------------------
// JSON
// ---------------------------------------------------------------------------------------------

TEST(Json, ParsesWithTheKeys) {
    BenchReport report = sample_report();
    report.results[2].interior.psnr_db = kInf;
    report.results[3].gpu_ms = {0.25, 0.5};
    const nlohmann::json j = nlohmann::json::parse(to_json(report));
    for (const char* key :
         {"title", "machine", "width", "height", "frames", "baseline", "results", "pareto_modes"}) {
        EXPECT_TRUE(j.contains(key)) << key;
    }
    EXPECT_EQ(j["width"], 256);
    EXPECT_EQ(j["frames"], 3);
    EXPECT_EQ(j["baseline"]["mode"], "constant");
    EXPECT_EQ(j["baseline"]["ratio"], 1.0);
    ASSERT_EQ(j["results"].size(), 4u);
    const nlohmann::json& r0 = j["results"][0];
    for (const char* key : {"mode", "triangles", "pareto", "ratio", "frame_ms", "gpu_ms",
                            "submit_ms", "interior", "silhouette"}) {
        EXPECT_TRUE(r0.contains(key)) << key;
    }
    EXPECT_EQ(r0["mode"], "slow-accurate");
    EXPECT_EQ(r0["pareto"], true);
    EXPECT_DOUBLE_EQ(r0["ratio"].get<double>(), 4.0);
    EXPECT_DOUBLE_EQ(r0["frame_ms"]["median"].get<double>(), 4.0);
    EXPECT_EQ(r0["frame_ms"]["samples"].size(), 3u);
    EXPECT_TRUE(r0["gpu_ms"].is_null());
    for (const char* key : {"max_delta", "mean_delta", "p99_delta", "psnr_db", "pixels"}) {
        EXPECT_TRUE(r0["interior"].contains(key)) << key;
        EXPECT_TRUE(r0["silhouette"].contains(key)) << key;
    }
    EXPECT_EQ(j["results"][2]["interior"]["psnr_db"], "inf");
    EXPECT_EQ(j["results"][2]["pareto"], false);
    EXPECT_DOUBLE_EQ(j["results"][3]["gpu_ms"]["median"].get<double>(), 0.375);
    EXPECT_EQ(j["pareto_modes"],
              (nlohmann::json{"slow-accurate", "fast-rough", "mid"}));

    report.baseline.reset();
    const nlohmann::json nb = nlohmann::json::parse(to_json(report));
    EXPECT_TRUE(nb["baseline"].is_null());
    EXPECT_TRUE(nb["results"][0]["ratio"].is_null());
}

// ---------------------------------------------------------------------------------------------
// SVG
// ---------------------------------------------------------------------------------------------

TEST(Svg, WellFormedEnoughWithOneCirclePerResultAndTheFront) {
    const BenchReport report = sample_report();
    const std::string svg = to_svg(report);
    EXPECT_EQ(svg.rfind("<svg", 0), 0u);
    ASSERT_GE(svg.size(), 7u);
    EXPECT_EQ(svg.substr(svg.size() - 7), "</svg>\n");
    EXPECT_EQ(count_of(svg, "<circle"), report.results.size());
    EXPECT_EQ(count_of(svg, "<polyline"), 1u);
    EXPECT_NE(svg.find("class=\"pareto-front\""), std::string::npos);
    EXPECT_NE(svg.find("linear scale)"), std::string::npos);  // 1.0 .. 5.0: ratio 5, linear
    EXPECT_NE(svg.find("bench: sphere L4"), std::string::npos);
    EXPECT_NE(svg.find("llvmpipe (LLVM 15)"), std::string::npos);
    for (const BenchResult& r : report.results) {
        EXPECT_NE(svg.find(">" + r.mode + "</text>"), std::string::npos) << r.mode;
    }
    // Balanced: every opened element is closed (self-closing or by its end tag).
    EXPECT_EQ(count_of(svg, "<text"), count_of(svg, "</text>"));
    EXPECT_EQ(count_of(svg, "<g"), count_of(svg, "</g>"));
    EXPECT_EQ(svg, to_svg(report));  // deterministic
}

TEST(Svg, FrontStepLineGoesThroughTheFrontPoints) {
    BenchReport report;
    report.results.push_back(make_result("a", {1.0}, 4.0));
    report.results.push_back(make_result("b", {2.0}, 2.0));
    report.results.push_back(make_result("c", {4.0}, 1.0));
    report.results.push_back(make_result("d", {3.0}, 3.0));  // dominated
    const std::string svg = to_svg(report);
    const std::size_t p = svg.find("points=\"");
    ASSERT_NE(p, std::string::npos);
    const std::string points = svg.substr(p + 8, svg.find('"', p + 8) - (p + 8));
    // a, (b.x, a.y), b, (c.x, b.y), c: 5 vertices.
    EXPECT_EQ(words(points).size(), 5u) << points;
}

TEST(Svg, EscapesLabelsAndUsesLogAxisForWideRanges) {
    BenchReport report;
    report.title = "t<1>";
    report.machine = "m&'\"";
    report.results.push_back(make_result("a<b&c", {0.1}, 2.0));
    report.results.push_back(make_result("wide", {50.0}, 0.1));
    const std::string svg = to_svg(report);
    EXPECT_NE(svg.find("a&lt;b&amp;c"), std::string::npos);
    EXPECT_EQ(svg.find("a<b&c"), std::string::npos);
    EXPECT_NE(svg.find("t&lt;1&gt;"), std::string::npos);
    EXPECT_NE(svg.find("m&amp;&apos;&quot;"), std::string::npos);
    EXPECT_NE(svg.find("log10 scale)"), std::string::npos);  // 50 / 0.1 = 500 > 20
    EXPECT_EQ(count_of(svg, "<circle"), 2u);
    EXPECT_EQ(svg.substr(svg.size() - 7), "</svg>\n");
}

TEST(Svg, EmptyReportIsStillADocument) {
    const std::string svg = to_svg(BenchReport{});
    EXPECT_EQ(svg.rfind("<svg", 0), 0u);
    EXPECT_EQ(svg.substr(svg.size() - 7), "</svg>\n");
    EXPECT_EQ(count_of(svg, "<circle"), 0u);
    EXPECT_NE(svg.find("no results"), std::string::npos);
}

}  // namespace

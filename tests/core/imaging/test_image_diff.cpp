// renderer/image_diff: metrics, tolerance edges, the anti-aliasing tolerant match, the heat map
// and its legend, the JSON and text reports, and the recorded-settings difference.
#include "core/imaging/image_diff.hpp"
#include "tests/support/images.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

using phonglab::compare;
using phonglab::compare_settings;
using phonglab::DiffMetrics;
using phonglab::testing::solid_image;
using phonglab::DiffOptions;
using phonglab::heat_colour;
using phonglab::heat_map;
using phonglab::heat_map_legend_height;
using phonglab::Image;
using phonglab::json_differences;
using phonglab::metrics_json;
using phonglab::metrics_text;
using phonglab::PngText;
using phonglab::SettingDifference;
using phonglab::within_tolerance;

namespace {

void set(Image& image, int x, int y, std::uint8_t r, std::uint8_t g, std::uint8_t b) {
    std::uint8_t* p = image.at(x, y);
    p[0] = r;
    p[1] = g;
    p[2] = b;
    p[3] = 255;
}

// Black left of column `edge`, white from it on, with a grey anti-aliased column at `edge`.
Image edge_image(int w, int h, int edge) {
    Image image = solid_image(w, h, 0, 0, 0);
    for (int y = 0; y < h; ++y) {
        for (int x = edge; x < w; ++x) set(image, x, y, 255, 255, 255);
        set(image, edge, y, 128, 128, 128);
    }
    return image;
}

int rgb_sum(const Image& image, int x, int y) {
    const std::uint8_t* p = image.at(x, y);
    return p[0] + p[1] + p[2];
}

double luma(const std::array<std::uint8_t, 3>& c) { return 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2]; }

}  // namespace

// ---------------------------------------------------------------------------------------------
// Metrics
// ---------------------------------------------------------------------------------------------

TEST(ImageDiff, IdenticalImagesHaveZeroDifferenceAndInfinitePsnr) {
    const Image a = solid_image(7, 5, 10, 200, 30);
    const DiffOptions options;
    const DiffMetrics m = compare(a, a, options);
    EXPECT_EQ(m.width, 7);
    EXPECT_EQ(m.height, 5);
    EXPECT_EQ(m.pixels, 35u);
    EXPECT_EQ(m.max_delta_any, 0);
    for (int c = 0; c < 3; ++c) {
        EXPECT_EQ(m.max_delta[c], 0);
        EXPECT_EQ(m.mean_delta[c], 0.0);
    }
    EXPECT_EQ(m.mean_delta_all, 0.0);
    EXPECT_TRUE(std::isinf(m.psnr_db) && m.psnr_db > 0);
    EXPECT_EQ(m.over_threshold, 0u);
    EXPECT_EQ(m.over_fraction, 0.0);
    EXPECT_EQ(m.worst_x, -1);
    EXPECT_EQ(m.worst_y, -1);
    EXPECT_TRUE(m.identical());
    EXPECT_TRUE(within_tolerance(m, options));
}

TEST(ImageDiff, OnePixelOffByOneLevelIsFoundWithItsPosition) {
    const Image a = solid_image(8, 4, 10, 20, 30);
    Image b = a;
    b.at(5, 2)[1] = 21;
    const DiffOptions options;
    const DiffMetrics m = compare(a, b, options);
    EXPECT_EQ(m.max_delta[0], 0);
    EXPECT_EQ(m.max_delta[1], 1);
    EXPECT_EQ(m.max_delta[2], 0);
    EXPECT_EQ(m.max_delta_any, 1);
    EXPECT_DOUBLE_EQ(m.mean_delta[1], 1.0 / 32.0);
    EXPECT_EQ(m.mean_delta[0], 0.0);
    EXPECT_DOUBLE_EQ(m.mean_delta_all, 1.0 / (3.0 * 32.0));
    EXPECT_NEAR(m.psnr_db, 10.0 * std::log10(255.0 * 255.0 * 96.0), 1e-9);
    EXPECT_EQ(m.worst_x, 5);
    EXPECT_EQ(m.worst_y, 2);
    EXPECT_EQ(m.worst_a, (std::array<std::uint8_t, 4>{10, 20, 30, 255}));
    EXPECT_EQ(m.worst_b, (std::array<std::uint8_t, 4>{10, 21, 30, 255}));
    EXPECT_EQ(m.over_threshold, 1u);
    EXPECT_DOUBLE_EQ(m.over_fraction, 1.0 / 32.0);
    EXPECT_FALSE(m.identical());
    EXPECT_FALSE(within_tolerance(m, options)) << "with the defaults any difference fails";
}

TEST(ImageDiff, AlphaIsIgnored) {
    const Image a = solid_image(3, 3, 1, 2, 3, 255);
    const Image b = solid_image(3, 3, 1, 2, 3, 0);
    const DiffMetrics m = compare(a, b, DiffOptions{});
    EXPECT_TRUE(m.identical());
    EXPECT_TRUE(within_tolerance(m, DiffOptions{}));
}

TEST(ImageDiff, WorstPixelIsTheFirstOfTheLargest) {
    Image a = solid_image(4, 4, 100, 100, 100);
    Image b = a;
    b.at(1, 0)[0] = 103;
    b.at(3, 1)[2] = 110;  // the largest, first in row order
    b.at(0, 3)[1] = 90;   // as large, later
    const DiffMetrics m = compare(a, b, DiffOptions{});
    EXPECT_EQ(m.max_delta_any, 10);
    EXPECT_EQ(m.worst_x, 3);
    EXPECT_EQ(m.worst_y, 1);
    EXPECT_EQ(m.max_delta[0], 3);
    EXPECT_EQ(m.max_delta[1], 10);
    EXPECT_EQ(m.max_delta[2], 10);
    EXPECT_EQ(m.over_threshold, 3u);
}

// ---------------------------------------------------------------------------------------------
// Tolerance edges
// ---------------------------------------------------------------------------------------------

TEST(ImageDiff, MaxDeltaExactlyEqualPassesAndOneLessFails) {
    const Image a = solid_image(4, 4, 50, 50, 50);
    Image b = a;
    b.at(2, 2)[0] = 55;
    DiffOptions options;
    options.max_delta = 5;
    EXPECT_TRUE(within_tolerance(compare(a, b, options), options));
    EXPECT_EQ(compare(a, b, options).over_threshold, 0u);
    options.max_delta = 4;
    EXPECT_FALSE(within_tolerance(compare(a, b, options), options));
    EXPECT_EQ(compare(a, b, options).over_threshold, 1u);
}

TEST(ImageDiff, FailFractionExactlyAtTheLimitPasses) {
    const Image a = solid_image(4, 4, 0, 0, 0);
    Image b = a;
    for (int x = 0; x < 4; ++x) b.at(x, 1)[2] = 9;  // 4 of 16 pixels
    DiffOptions options;
    options.max_fail_fraction = 0.25;
    DiffMetrics m = compare(a, b, options);
    EXPECT_EQ(m.over_threshold, 4u);
    EXPECT_TRUE(within_tolerance(m, options));
    options.max_fail_fraction = 0.2499;
    EXPECT_FALSE(within_tolerance(m, options));

    // A fraction that is not exact in binary: 3 of 10 pixels against 0.3.
    const Image c = solid_image(10, 1, 0, 0, 0);
    Image d = c;
    for (int x = 0; x < 3; ++x) d.at(x, 0)[0] = 1;
    options.max_fail_fraction = 0.3;
    EXPECT_TRUE(within_tolerance(compare(c, d, options), options));
    options.max_fail_fraction = 0.29;
    EXPECT_FALSE(within_tolerance(compare(c, d, options), options));
}

TEST(ImageDiff, MeanDeltaExactlyAtTheLimitPasses) {
    const Image a = solid_image(2, 2, 0, 0, 0);
    Image b = a;
    b.at(0, 0)[0] = 12;  // mean over 4 pixels x 3 channels = 1
    DiffOptions options;
    options.max_delta = 255;  // no pixel is over threshold: only the mean decides
    options.mean_delta = 1.0;
    DiffMetrics m = compare(a, b, options);
    EXPECT_DOUBLE_EQ(m.mean_delta_all, 1.0);
    EXPECT_TRUE(within_tolerance(m, options));
    options.mean_delta = 0.99;
    EXPECT_FALSE(within_tolerance(m, options));
    options.mean_delta = std::numeric_limits<double>::infinity();
    EXPECT_TRUE(within_tolerance(m, options));
}

// ---------------------------------------------------------------------------------------------
// Anti-aliasing tolerant matching
// ---------------------------------------------------------------------------------------------

TEST(ImageDiff, AaTolerantPassesAnEdgeShiftedByOnePixel) {
    const Image a = edge_image(12, 6, 5);
    const Image b = edge_image(12, 6, 6);
    DiffOptions plain;
    const DiffMetrics pm = compare(a, b, plain);
    EXPECT_EQ(pm.over_threshold, 12u) << "two columns of 6 differ";
    EXPECT_FALSE(within_tolerance(pm, plain));

    DiffOptions aa;
    aa.aa_tolerant = true;
    const DiffMetrics am = compare(a, b, aa);
    EXPECT_EQ(am.over_threshold, 0u);
    EXPECT_TRUE(within_tolerance(am, aa));
    // The plain statistics do not change.
    EXPECT_EQ(am.max_delta_any, pm.max_delta_any);
    EXPECT_EQ(am.mean_delta_all, pm.mean_delta_all);
    EXPECT_EQ(am.worst_x, pm.worst_x);
    // Symmetric.
    EXPECT_EQ(compare(b, a, aa).over_threshold, 0u);
}

TEST(ImageDiff, AaTolerantStillFailsAShiftOfTwoPixels) {
    const Image a = edge_image(12, 6, 4);
    const Image b = edge_image(12, 6, 6);
    DiffOptions aa;
    aa.aa_tolerant = true;
    EXPECT_GT(compare(a, b, aa).over_threshold, 0u);
    EXPECT_FALSE(within_tolerance(compare(a, b, aa), aa));
}

TEST(ImageDiff, AaTolerantStillFailsANewColour) {
    const Image a = edge_image(12, 6, 5);
    Image b = edge_image(12, 6, 6);
    set(b, 2, 3, 255, 0, 0);  // red exists nowhere in a
    DiffOptions aa;
    aa.aa_tolerant = true;
    const DiffMetrics m = compare(a, b, aa);
    EXPECT_EQ(m.over_threshold, 1u);
    EXPECT_FALSE(within_tolerance(m, aa));
}

TEST(ImageDiff, AaTolerantIsOneSidedProof) {
    // A single white pixel in b on black: its neighbourhood in a has no white (condition 2
    // fails) although a's black exists right next to it in b (condition 1 holds).
    const Image a = solid_image(5, 5, 0, 0, 0);
    Image b = a;
    set(b, 2, 2, 255, 255, 255);
    DiffOptions aa;
    aa.aa_tolerant = true;
    EXPECT_EQ(compare(a, b, aa).over_threshold, 1u);
    EXPECT_EQ(compare(b, a, aa).over_threshold, 1u);
}

TEST(ImageDiff, AaTolerantUsesMaxDeltaForTheNeighbourMatch) {
    Image a = edge_image(12, 6, 5);
    Image b = edge_image(12, 6, 6);
    for (int y = 0; y < 6; ++y) {
        for (int x = 0; x < 12; ++x) {
            if (b.at(x, y)[0] == 255) b.at(x, y)[0] = 252;  // b's white is 3 levels off
        }
    }
    DiffOptions aa;
    aa.aa_tolerant = true;
    aa.max_delta = 2;
    EXPECT_GT(compare(a, b, aa).over_threshold, 0u);
    aa.max_delta = 3;
    EXPECT_EQ(compare(a, b, aa).over_threshold, 0u);
}

// ---------------------------------------------------------------------------------------------
// Heat map
// ---------------------------------------------------------------------------------------------

TEST(ImageDiff, HeatMapShowsAOneLevelDifferenceAndKeepsEqualPixelsBlack) {
    const Image a = solid_image(16, 10, 100, 100, 100);
    Image b = a;
    b.at(3, 4)[2] = 101;
    b.at(9, 7)[0] = 0;  // a large difference, so the scale is wide
    for (const int scale : {1, 100, 255}) {
        const Image h = heat_map(a, b, scale);
        EXPECT_GT(rgb_sum(h, 3, 4), 60) << "scale " << scale;
        EXPECT_EQ(rgb_sum(h, 0, 0), 0);
        EXPECT_EQ(rgb_sum(h, 15, 9), 0);
        EXPECT_EQ(h.at(0, 0)[3], 255);
    }
    const Image h = heat_map(a, b, 100);
    EXPECT_EQ(h.at(9, 7)[0], 255);  // 100 levels at scale 100: white
    EXPECT_EQ(h.at(9, 7)[1], 255);
    EXPECT_EQ(h.at(9, 7)[2], 255);
}

TEST(ImageDiff, HeatRampIsOrderedByLightness) {
    EXPECT_EQ(heat_colour(0, 255), (std::array<std::uint8_t, 3>{0, 0, 0}));
    EXPECT_EQ(heat_colour(255, 255), (std::array<std::uint8_t, 3>{255, 255, 255}));
    EXPECT_EQ(heat_colour(300, 255), (std::array<std::uint8_t, 3>{255, 255, 255}));
    double previous = 0.0;
    for (int level = 1; level <= 255; ++level) {
        const auto c = heat_colour(level, 255);
        EXPECT_GT(c[0] + c[1] + c[2], 60) << level;
        EXPECT_GE(luma(c), previous - 0.5) << "level " << level;
        previous = luma(c);
    }
}

TEST(ImageDiff, HeatMapHasALegendBelow) {
    for (const int w : {4, 64, 300, 512}) {
        const Image a = solid_image(w, 8, 0, 0, 0);
        Image b = a;
        b.at(0, 0)[0] = 40;
        const Image h = heat_map(a, b, 40);
        EXPECT_GT(h.height, a.height);
        EXPECT_EQ(h.height, a.height + heat_map_legend_height(w));
        EXPECT_EQ(h.width, std::max(w, 64));
        // The legend holds the black swatch, the white end of the ramp, the dark blue of level
        // 1, and white ink (ticks and digits) below the bar.
        bool black = false, white = false, blue = false;
        int ink_below_bar = 0;
        const int unit = (heat_map_legend_height(w) - 1) / 20;
        const int bar_top = a.height + 1 + 2 * unit, bar_bottom = bar_top + 8 * unit;
        const auto level1 = heat_colour(1, 40);
        for (int y = a.height; y < h.height; ++y) {
            for (int x = 0; x < h.width; ++x) {
                const std::uint8_t* p = h.at(x, y);
                const bool in_bar = y >= bar_top && y < bar_bottom;
                if (in_bar && p[0] == 0 && p[1] == 0 && p[2] == 0) black = true;
                if (in_bar && p[0] == 255 && p[1] == 255 && p[2] == 255) white = true;
                if (in_bar && p[0] == level1[0] && p[1] == level1[1] && p[2] == level1[2]) blue = true;
                if (y >= bar_bottom && p[0] == 255 && p[1] == 255 && p[2] == 255) ++ink_below_bar;
            }
        }
        EXPECT_TRUE(black) << w;
        EXPECT_TRUE(white) << w;
        EXPECT_TRUE(blue) << w;
        // "0", "1", "20", "40": at least 4 glyphs of >= 7 lit cells each.
        EXPECT_GE(ink_below_bar, 4 * 7 * unit * unit) << w;
        // The swatch's "0" and the ramp's "1" stand apart (they once read as "01"): the columns
        // of ink below the ticks, left to right, have a gap of at least 3 units after the first.
        const int text_top = bar_bottom + 3 * unit;
        std::vector<bool> inked(std::size_t(h.width), false);
        for (int y = text_top; y < h.height; ++y) {
            for (int x = 0; x < h.width; ++x) {
                const std::uint8_t* p = h.at(x, y);
                if (p[0] == 255 && p[1] == 255 && p[2] == 255) inked[std::size_t(x)] = true;
            }
        }
        int first_end = -1, second_start = -1;
        for (int x = 0; x < h.width; ++x) {
            if (inked[std::size_t(x)] && first_end < 0 && (x + 1 == h.width || !inked[std::size_t(x + 1)])) first_end = x;
            if (first_end >= 0 && x > first_end && inked[std::size_t(x)]) {
                second_start = x;
                break;
            }
        }
        ASSERT_GE(second_start, 0) << w;
        EXPECT_GE(second_start - first_end - 1, 3 * unit) << "the 0 and the 1 touch at width " << w;
    }
}

// ---------------------------------------------------------------------------------------------
// Reports
// ---------------------------------------------------------------------------------------------

TEST(ImageDiff, JsonReportHasStableKeys) {
    const Image a = solid_image(8, 4, 10, 20, 30);
    Image b = a;
    b.at(5, 2)[1] = 21;
    DiffOptions options;
    const DiffMetrics m = compare(a, b, options);
    const auto j = nlohmann::json::parse(metrics_json(m, options, false));
    for (const char* key : {"pass", "identical", "width", "height", "pixels", "max_delta", "max_delta_any",
                            "mean_delta", "mean_delta_all", "psnr_db", "over_threshold",
                            "over_fraction", "worst", "options"}) {
        EXPECT_TRUE(j.contains(key)) << key;
    }
    EXPECT_FALSE(j.contains("settings_differ"));
    EXPECT_EQ(j["pass"], false);
    EXPECT_EQ(j["max_delta"], nlohmann::json::parse("[0, 1, 0]"));
    EXPECT_EQ(j["max_delta_any"], 1);
    EXPECT_EQ(j["pixels"], 32);
    EXPECT_EQ(j["worst"]["x"], 5);
    EXPECT_EQ(j["worst"]["y"], 2);
    EXPECT_EQ(j["worst"]["b"], nlohmann::json::parse("[10, 21, 30, 255]"));
    EXPECT_TRUE(j["psnr_db"].is_number());
    EXPECT_TRUE(j["options"]["mean_delta"].is_null());
    EXPECT_EQ(j["options"]["aa_tolerant"], false);

    const auto same = nlohmann::json::parse(metrics_json(compare(a, a, options), options, true));
    EXPECT_EQ(same["psnr_db"], "inf");
    EXPECT_TRUE(same["worst"].is_null());
    EXPECT_EQ(same["identical"], true);
}

TEST(ImageDiff, TextReportIsAlignedAndSaysTheResult) {
    const Image a = solid_image(8, 4, 10, 20, 30);
    const std::string same = metrics_text(compare(a, a, DiffOptions{}), DiffOptions{}, true);
    EXPECT_NE(same.find("PSNR            inf dB\n"), std::string::npos) << same;
    EXPECT_NE(same.find("result          PASS\n"), std::string::npos) << same;
    EXPECT_NE(same.find("mean-delta not checked"), std::string::npos) << same;
    Image b = a;
    b.at(5, 2)[1] = 21;
    const std::string diff = metrics_text(compare(a, b, DiffOptions{}), DiffOptions{}, false);
    EXPECT_NE(diff.find("worst pixel     (5, 2): a 10 20 30 255, b 10 21 30 255\n"),
              std::string::npos)
        << diff;
    EXPECT_NE(diff.find("result          FAIL\n"), std::string::npos) << diff;
}

// ---------------------------------------------------------------------------------------------
// Settings
// ---------------------------------------------------------------------------------------------

TEST(ImageDiff, JsonDifferencesRecurseIntoObjectsAndArrays) {
    const auto d = json_differences(
        "phonglab.preset",
        R"({"material": {"shininess": 32, "diffuse": [0.8, 0.3, 0.2]}, "name": "a", "x/y~": 1,
            "list": [1, 2], "same": 32})",
        R"({"material": {"shininess": 64, "diffuse": [0.8, 0.5, 0.2]}, "name": "a", "x/y~": 2,
            "list": [1, 2, 3], "same": 32.0, "extra": true})");
    ASSERT_EQ(d.size(), 5u);
    // Sorted keys: extra, list, material, name, same, x/y~.
    EXPECT_EQ(d[0].pointer, "/extra");
    EXPECT_EQ(d[0].a, "");
    EXPECT_EQ(d[0].b, "true");
    EXPECT_EQ(d[1].pointer, "/list/2");
    EXPECT_EQ(d[1].a, "");
    EXPECT_EQ(d[1].b, "3");
    EXPECT_EQ(d[2].pointer, "/material/diffuse/1");
    EXPECT_EQ(d[2].a, "0.3");
    EXPECT_EQ(d[2].b, "0.5");
    EXPECT_EQ(d[3].pointer, "/material/shininess");
    EXPECT_EQ(d[3].a, "32");
    EXPECT_EQ(d[3].b, "64");
    EXPECT_EQ(d[4].pointer, "/x~1y~0");
    for (const SettingDifference& x : d) EXPECT_EQ(x.chunk, "phonglab.preset");

    EXPECT_TRUE(json_differences("k", R"({"a": [1, {"b": 2}]})", R"({"a": [1, {"b": 2}]})").empty());
    const auto bad = json_differences("k", "not json", "{}");
    ASSERT_EQ(bad.size(), 1u);
    EXPECT_EQ(bad[0].pointer, "");
    EXPECT_EQ(bad[0].a, "\"not json\"");
}

TEST(ImageDiff, CompareSettingsOnlyComparesChunksBothCarry) {
    const PngText a{{"phonglab.preset", R"({"material": {"shininess": 32}})"},
                    {"phonglab.render", R"({"width": 64})"},
                    {"Software", "x"}};
    const PngText b{{"phonglab.preset", R"({"material": {"shininess": 64}})"}, {"Software", "y"}};
    const auto s = compare_settings(a, b);
    EXPECT_EQ(s.compared, std::vector<std::string>{"phonglab.preset"});
    EXPECT_EQ(s.only_in_a, std::vector<std::string>{"phonglab.render"});
    EXPECT_TRUE(s.only_in_b.empty());
    ASSERT_EQ(s.differences.size(), 1u);
    const std::string text = phonglab::settings_text(s, "a.png", "b.png");
    EXPECT_EQ(text,
              "settings differ: /material/shininess: 32 -> 64 (phonglab.preset)\n"
              "settings: phonglab.render recorded in a.png only\n");
    EXPECT_EQ(phonglab::settings_text(compare_settings({}, {}), "a", "b"), "settings: not recorded\n");
    EXPECT_EQ(phonglab::settings_text(compare_settings(b, b), "a", "b"),
              "settings: identical (phonglab.preset)\n");

    const Image img = solid_image(2, 2, 0, 0, 0);
    const auto j = nlohmann::json::parse(
        metrics_json(compare(img, img, DiffOptions{}), DiffOptions{}, true, &s));
    ASSERT_EQ(j["settings_differ"].size(), 1u);
    EXPECT_EQ(j["settings_differ"][0]["pointer"], "/material/shininess");
    EXPECT_EQ(j["settings_differ"][0]["chunk"], "phonglab.preset");
    EXPECT_EQ(j["settings_differ"][0]["a"], 32);
    EXPECT_EQ(j["settings_differ"][0]["b"], 64);
    EXPECT_EQ(j["settings_compared"], nlohmann::json::parse(R"(["phonglab.preset"])"));
}

// Helpers shared by the preset tests (tests/presets/test_*.cpp).
#pragma once

#include "presets/preset_io.hpp"

#include "core/scene/scene.hpp"
#include "core/scene/params.hpp"
#include "tests/support/temp_dir.hpp"
#include "tests/support/text_files.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <unistd.h>

namespace preset_test {

namespace fs = std::filesystem;
using phonglab::load_preset;
using phonglab::parse_preset;
using phonglab::Preset;
using phonglab::PresetResult;
using phonglab::Scene;
using phonglab::testing::read_text;
using phonglab::testing::write_text;


// ---------------------------------------------------------------------------------------------
// Helpers
// ---------------------------------------------------------------------------------------------

inline fs::path default_path() {
    return phonglab::testing::default_preset();
}

// A minimal valid preset: format, version and a complete material; `extra` is spliced in
// after the material (start it with a comma).
inline std::string minimal(const std::string& material_extra = "", const std::string& extra = "") {
    return R"({"format": "phonglab.preset", "version": 1, "material": {)"
           R"("ambient": [0.1, 0.2, 0.3], "diffuse": [0.4, 0.5, 0.6], "specular": [0.7, 0.8, 0.9], )"
           R"("emissive": [0, 0, 0.25], "shininess": 12.5)" +
           material_extra + "}" + extra + "}";
}

// Replaces the first occurrence of `from`; fails the test if there is none.
inline std::string replace(std::string text, const std::string& from, const std::string& to) {
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << "no \"" << from << "\" in the text";
    if (at != std::string::npos) text.replace(at, from.size(), to);
    return text;
}

inline std::string default_text() { return read_text(default_path()); }

// A scene nobody would get by accident, to see what survives a load.
inline Scene distinctive_scene() {
    Scene s;
    s.material.ambient = {0.01f, 0.02f, 0.03f};
    s.material.shininess = 77.0f;
    s.lights[0].direction = {0.25f, -0.5f, 2.0f};
    s.lights[0].ambient = {0.33f, 0.34f, 0.35f};
    s.lights[0].diffuse = {2.0f, 3.0f, 4.0f};
    s.lights[0].specular = {0.6f, 0.7f, 0.8f};
    s.shape = phonglab::Shape::Cube;
    s.tessellation = 6;
    s.background = {0.9f, 0.8f, 0.7f};
    s.camera.distance = 7.5;
    s.camera.azimuth_deg = 30.0;
    s.camera.elevation_deg = -20.0;
    s.camera.fov_y_deg = 60.0;
    s.transform.scale = {2.0, 2.0, 2.0};
    s.output.tone_map = phonglab::ToneMap::Reinhard;
    s.output.encoding = phonglab::Encoding::Srgb;
    s.quality = {phonglab::ShadingFrequency::Vertex, phonglab::SpecularModel::Blinn};
    return s;
}

inline Preset expect_preset(const PresetResult& r) {
    if (!r.ok()) {
        ADD_FAILURE() << "expected a preset, got error: " << r.error().message;
        return {};
    }
    return r.value();
}

// The error message of a result that must be an error ("" and a failure otherwise).
inline std::string expect_error(const PresetResult& r) {
    if (!r.ok()) {
        const std::string& message = r.error().message;
        EXPECT_FALSE(message.empty());
        EXPECT_EQ(message.find('\n'), std::string::npos) << "one line: " << message;
        return message;
    }
    ADD_FAILURE() << "expected an error, got a preset";
    return "";
}

inline bool starts_with(const std::string& s, const std::string& prefix) { return s.rfind(prefix, 0) == 0; }
inline bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

// Parses `text` with a distinctive base and checks it is an error naming `label` and `part`.
inline std::string expect_parse_error(const std::string& text, const std::string& part) {
    const Scene base = distinctive_scene();
    const Scene copy = base;
    PresetResult r = Preset{};
    EXPECT_NO_THROW(r = parse_preset(text, "test.json", base)) << text;
    const std::string message = expect_error(r);
    EXPECT_TRUE(starts_with(message, "test.json")) << message;
    EXPECT_TRUE(contains(message, part)) << "\"" << part << "\" not in: " << message;
    EXPECT_EQ(base, copy) << "the base scene changed";
    return message;
}

class TempDir : public ::testing::Test {
protected:
    void SetUp() override {
        const auto made = phonglab::testing::make_temp_dir(fs::temp_directory_path(), "preset-io");
        ASSERT_TRUE(made.ok()) << made.error().message;
        dir_ = *made;
    }
    void TearDown() override {
        std::error_code ec;
        if (!dir_.empty()) fs::remove_all(dir_, ec);
    }
    fs::path dir_;
};

// "LINE:COLUMN" (1-based; columns count UTF-8 characters) of the first `needle` in `text` at or
// after `from`; fails the test when there is none. Written independently of the library's.
inline std::string at(const std::string& text, const std::string& needle, std::size_t from = 0) {
    const auto offset = text.find(needle, from);
    EXPECT_NE(offset, std::string::npos) << "no \"" << needle << "\" in the text";
    if (offset == std::string::npos) return "?";
    int line = 1, column = 1;
    for (std::size_t i = 0; i < offset; ++i) {
        const auto c = static_cast<unsigned char>(text[i]);
        if (c == '\n') {
            ++line;
            column = 1;
        } else if ((c & 0xC0) != 0x80) {
            ++column;
        }
    }
    return std::to_string(line) + ":" + std::to_string(column);
}

// The names in a folder, sorted (hidden ones too).
inline std::vector<std::string> names_in(const fs::path& dir) {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(dir)) names.push_back(entry.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

inline fs::path library_file(const std::string& name) {
    return fs::path(PHONGLAB_SOURCE_DIR) / "presets" / "library" / name;
}

inline fs::path fixture(const std::string& name) {
    return fs::path(PHONGLAB_SOURCE_DIR) / "tests" / "presets" / "fixtures" / name;
}

}  // namespace preset_test

#pragma once
// Small file helpers every kind of test uses: whole files as text, the checkout's root and the
// built-in default preset. PHONGLAB_SOURCE_DIR is defined for every test target (tests/CMakeLists.txt).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace phonglab::testing {

// The whole file, byte for byte; empty when it cannot be read.
inline std::string read_text(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Writes `text` as the whole file; a failed write fails the test (call it under ASSERT_NO_FATAL_FAILURE
// where the rest of the test depends on the file).
inline void write_text(const std::filesystem::path& p, const std::string& text) {
    std::ofstream out(p, std::ios::binary);
    out << text;
    ASSERT_TRUE(out.good()) << "cannot write " << p;
}

// The checkout's root, and the built-in default preset in it.
inline std::filesystem::path source_dir() { return PHONGLAB_SOURCE_DIR; }
inline std::filesystem::path default_preset() { return source_dir() / "presets" / "library" / "default.json"; }

// Whether `text` is exactly one line: non-empty, its only '\n' at the end.
inline bool one_line(const std::string& text) {
    return !text.empty() && text.back() == '\n' && text.find('\n') == text.size() - 1;
}

}  // namespace phonglab::testing

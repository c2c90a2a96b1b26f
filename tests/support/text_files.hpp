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

// Whether `text` is one line that a terminal shows as it is: no byte below 0x20, no DEL.
inline bool printable_line(const std::string& text) {
    for (const char c : text) {
        if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) == 0x7F) return false;
    }
    return true;
}

}  // namespace phonglab::testing

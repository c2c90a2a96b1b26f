// Temporary folders for tests: a new, empty folder made with mkdtemp(3).
#pragma once

#include "core/support/result.hpp"

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <string_view>
#include <system_error>

namespace phonglab::testing {

// Where tests put their folders: $PHONGLAB_TEST_OUTPUT_DIR (ctest sets it; created when
// missing), else the system's temporary folder.
inline std::filesystem::path test_output_root() {
    if (const char* dir = std::getenv("PHONGLAB_TEST_OUTPUT_DIR"); dir != nullptr && *dir != '\0') {
        std::error_code ec;
        std::filesystem::create_directories(dir, ec);
        if (!ec) return dir;
    }
    return std::filesystem::temp_directory_path();
}

// A new, empty folder "<root>/<prefix>-XXXXXX" (the X's made unique), or why there is none.
// The caller removes it (std::filesystem::remove_all).
inline Result<std::filesystem::path> make_temp_dir(const std::filesystem::path& root,
                                                   std::string_view prefix) {
    std::string pattern = (root / (std::string(prefix) + "-XXXXXX")).string();
    if (::mkdtemp(pattern.data()) == nullptr) {
        return Error{"mkdtemp " + pattern + ": " + std::strerror(errno)};
    }
    return std::filesystem::path(pattern);
}

}  // namespace phonglab::testing

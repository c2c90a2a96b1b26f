// Helpers shared by the MTL tests (tests/presets/test_mtl_reader.cpp, test_preset_export.cpp).
#pragma once

#include "presets/mtl_reader.hpp"

#include <gtest/gtest.h>

#include <string>

namespace phonglab::testing {

// What parse_mtl or load_mtl read; a failure of the test (and nothing read) when it is an error.
inline MtlImport imported(const Result<MtlImport>& result) {
    if (!result.ok()) ADD_FAILURE() << result.error().message;
    return result.ok() ? result.value() : MtlImport{};
}

// The error's message, or "(no error)".
inline std::string error_of(const Result<MtlImport>& result) {
    return result.ok() ? std::string("(no error)") : result.error().message;
}

}  // namespace phonglab::testing

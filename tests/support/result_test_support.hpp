// Reading a Result (core/support/result.hpp) in a test.
#pragma once

#include "core/support/result.hpp"

#include <string>

namespace phonglab::testing {

// The message of a failed result, "" for a success: what a test compares a failure's words with.
template <class T, class E>
std::string error_message(const Result<T, E>& result) {
    return result.ok() ? std::string() : result.error().message;
}

}  // namespace phonglab::testing

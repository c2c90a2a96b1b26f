#pragma once
// What the render and diff commands throw, inside app/cli/, for a bad option or input; each
// catches it at its own boundary and prints the message (README, "Command line").
#include <string>

namespace phonglab {

struct UsageError {
    std::string message;
};

}  // namespace phonglab

// GPU time of a stretch of commands (GL_TIME_ELAPSED queries, core since 3.3), read without
// stalling: a result is picked up on a later frame, once the driver says it is available.
#pragma once

#include "renderer/gl/handles.hpp"

#include <array>
#include <optional>

namespace phonglab::gl {

class GpuTimer {
public:
    GpuTimer();
    void begin();
    void end();
    // The most recent finished measurement, in milliseconds, if any finished since last asked.
    std::optional<double> poll_ms();

private:
    static constexpr std::size_t kQueries = 3;
    std::array<Query, kQueries> queries_;
    std::array<bool, kQueries> pending_{};
    std::size_t next_ = 0;
    bool running_ = false;
};

}  // namespace phonglab::gl

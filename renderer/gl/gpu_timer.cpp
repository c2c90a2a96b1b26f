#include "renderer/gl/gpu_timer.hpp"

namespace phonglab::gl {

GpuTimer::GpuTimer() {
    for (Query& q : queries_) q = make_query();
}

void GpuTimer::begin() {
    if (running_ || pending_[next_]) return;  // all queries in flight: skip this measurement
    glBeginQuery(GL_TIME_ELAPSED, queries_[next_].id());
    running_ = true;
}

void GpuTimer::end() {
    if (!running_) return;
    glEndQuery(GL_TIME_ELAPSED);
    pending_[next_] = true;
    next_ = (next_ + 1) % kQueries;
    running_ = false;
}

std::optional<double> GpuTimer::poll_ms() {
    std::optional<double> latest;
    for (std::size_t k = 0; k < kQueries; ++k) {
        const std::size_t i = (next_ + k) % kQueries;  // oldest first
        if (!pending_[i]) continue;
        GLint available = 0;
        glGetQueryObjectiv(queries_[i].id(), GL_QUERY_RESULT_AVAILABLE, &available);
        if (!available) break;
        GLuint64 nanoseconds = 0;
        glGetQueryObjectui64v(queries_[i].id(), GL_QUERY_RESULT, &nanoseconds);
        pending_[i] = false;
        latest = double(nanoseconds) * 1e-6;
    }
    return latest;
}

}  // namespace phonglab::gl

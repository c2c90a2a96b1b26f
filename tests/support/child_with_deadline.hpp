// Runs a reader in a forked child with a deadline, for the tests of readers that must neither
// block (a FIFO, a device) nor allocate what a file merely claims: a regression fails the test
// instead of hanging the suite, and the child's peak memory is its own, not the test binary's.
#pragma once

#include <chrono>
#include <csignal>
#include <cstdio>
#include <exception>
#include <fstream>
#include <functional>
#include <string>

#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

namespace phonglab::testing_child {

struct Outcome {
    bool finished = false;       // false: still running at the deadline, killed
    std::string text;            // what the function returned (or "exception: <what>")
    long peak_growth_kib = 0;    // VmHWM when it returned minus VmHWM when it started
    double seconds = 0;          // how long the function took, in the child
};

inline long peak_rss_kib() {
    std::ifstream in("/proc/self/status");
    std::string line;
    while (std::getline(in, line)) {
        if (line.rfind("VmHWM:", 0) == 0) return std::stol(line.substr(6));
    }
    return -1;
}

// `fn` runs in a child process; its result comes back through a pipe. Nothing the child does
// (gtest assertions included) reaches the parent except that result.
inline Outcome run(const std::function<std::string()>& fn, std::chrono::milliseconds deadline) {
    Outcome outcome;
    int fds[2];
    if (::pipe(fds) != 0) {
        outcome.text = "pipe() failed";
        return outcome;
    }
    const pid_t child = ::fork();
    if (child < 0) {
        ::close(fds[0]);
        ::close(fds[1]);
        outcome.text = "fork() failed";
        return outcome;
    }
    if (child == 0) {
        ::close(fds[0]);
        const long before = peak_rss_kib();
        const auto start = std::chrono::steady_clock::now();
        std::string text;
        try {
            text = fn();
        } catch (const std::exception& e) {
            text = std::string("exception: ") + e.what();
        } catch (...) {
            text = "exception: (not a std::exception)";
        }
        const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        const std::string message = std::to_string(peak_rss_kib() - before) + "\n" + std::to_string(seconds) + "\n" + text;
        std::size_t done = 0;
        while (done < message.size()) {
            const ssize_t n = ::write(fds[1], message.data() + done, message.size() - done);
            if (n <= 0) break;
            done += static_cast<std::size_t>(n);
        }
        ::_exit(0);
    }
    ::close(fds[1]);
    const auto end = std::chrono::steady_clock::now() + deadline;
    std::string received;
    bool eof = false;
    while (!eof) {
        const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(end - std::chrono::steady_clock::now());
        if (left.count() <= 0) break;
        pollfd p{fds[0], POLLIN, 0};
        if (::poll(&p, 1, static_cast<int>(left.count())) <= 0) continue;
        char buffer[4096];
        const ssize_t n = ::read(fds[0], buffer, sizeof buffer);
        if (n <= 0) {
            eof = true;
        } else {
            received.append(buffer, static_cast<std::size_t>(n));
        }
    }
    ::close(fds[0]);
    int status = 0;
    if (!eof) {
        ::kill(child, SIGKILL);
        ::waitpid(child, &status, 0);
        outcome.text = "still running after " + std::to_string(deadline.count()) + " ms";
        return outcome;
    }
    ::waitpid(child, &status, 0);
    const std::size_t first = received.find('\n');
    const std::size_t second = first == std::string::npos ? first : received.find('\n', first + 1);
    if (second == std::string::npos) {
        outcome.text = "the child died without an answer";
        return outcome;
    }
    outcome.finished = true;
    outcome.peak_growth_kib = std::stol(received.substr(0, first));
    outcome.seconds = std::stod(received.substr(first + 1, second - first - 1));
    outcome.text = received.substr(second + 1);
    return outcome;
}

}  // namespace phonglab::testing_child

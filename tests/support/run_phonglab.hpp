// Running the real phonglab binary from a test: fork/exec (no shell), this process's
// environment (ctest's LP_NUM_THREADS, GALLIUM_DRIVER, ...), stdout and stderr captured to
// files. Shared by the command-line tests in tests/app/.
#pragma once

#include "tests/support/temp_dir.hpp"
#include "tests/support/text_files.hpp"

#include <gtest/gtest.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <fcntl.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#ifndef PHONGLAB_EXE
#error "PHONGLAB_EXE must name the phonglab binary"
#endif

extern char** environ;

namespace phonglab::testing {

namespace fs = std::filesystem;

struct RunResult {
    int exit_code = -1;   // the exit status, or 128 + signal number when killed by a signal
    bool signalled = false;
    bool timed_out = false;  // killed after RunSettings::timeout_s
    std::string out;
    std::string err;
};

// Runs PHONGLAB_EXE with `args` (argv[1..]) in `cwd`, inheriting this process's environment
// (ctest sets LP_NUM_THREADS, GALLIUM_DRIVER, ...) plus `extra_env` ("NAME=value", overriding).
// stdout and stderr go to files in `capture`, which must not be `cwd`, so the captures never
// show up in the directory under test. With `timeout_s` > 0 a run still going then is killed
// (SIGKILL) and reported as timed out.
struct RunSettings {
    double timeout_s = 0;                // 0: wait as long as it takes
    std::vector<std::string> extra_env;  // "NAME=value"
    std::string stdin_file = "/dev/null";
};

inline RunResult run_phonglab(const std::vector<std::string>& args, const fs::path& cwd,
                              const fs::path& capture, const RunSettings& settings) {
    const fs::path out_path = capture / "stdout.txt";
    const fs::path err_path = capture / "stderr.txt";

    std::vector<std::string> storage;
    storage.reserve(args.size() + 1);
    storage.emplace_back(PHONGLAB_EXE);
    for (const std::string& a : args) storage.push_back(a);
    std::vector<char*> argv;
    for (std::string& s : storage) argv.push_back(s.data());
    argv.push_back(nullptr);

    // The environment, built before the fork (the child may only make async-signal-safe calls).
    std::vector<std::string> env_storage;
    for (char** e = environ; *e != nullptr; ++e) {
        const std::string entry = *e;
        const std::string name = entry.substr(0, entry.find('='));
        bool overridden = false;
        for (const std::string& extra : settings.extra_env) overridden |= extra.substr(0, extra.find('=')) == name;
        if (!overridden) env_storage.push_back(entry);
    }
    for (const std::string& extra : settings.extra_env) env_storage.push_back(extra);
    std::vector<char*> envp;
    for (std::string& s : env_storage) envp.push_back(s.data());
    envp.push_back(nullptr);

    const pid_t pid = ::fork();
    if (pid < 0) {
        ADD_FAILURE() << "fork failed: " << std::strerror(errno);
        return {};
    }
    if (pid == 0) {
        // Child: only async-signal-safe calls from here on.
        const int out_fd = ::open(out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
        const int err_fd = ::open(err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
        const int in_fd = ::open(settings.stdin_file.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
        if (out_fd < 0 || err_fd < 0 || in_fd < 0) ::_exit(126);
        if (::dup2(in_fd, 0) < 0 || ::dup2(out_fd, 1) < 0 || ::dup2(err_fd, 2) < 0) ::_exit(126);
        if (::chdir(cwd.c_str()) != 0) ::_exit(126);
        ::execve(argv[0], argv.data(), envp.data());
        ::_exit(127);
    }
    int status = 0;
    RunResult result;
    const auto start = std::chrono::steady_clock::now();
    for (;;) {
        const pid_t done = ::waitpid(pid, &status, settings.timeout_s > 0 ? WNOHANG : 0);
        if (done == pid) break;
        if (done < 0) {
            if (errno == EINTR) continue;
            ADD_FAILURE() << "waitpid failed: " << std::strerror(errno);
            return {};
        }
        const std::chrono::duration<double> waited = std::chrono::steady_clock::now() - start;
        if (waited.count() > settings.timeout_s) {
            ::kill(pid, SIGKILL);
            result.timed_out = true;
        }
        ::usleep(5000);
    }
    if (WIFEXITED(status)) {
        result.exit_code = WEXITSTATUS(status);
    } else if (WIFSIGNALED(status)) {
        result.signalled = true;
        result.exit_code = 128 + WTERMSIG(status);
    }
    result.out = read_text(out_path);
    result.err = read_text(err_path);
    return result;
}

inline RunResult run_phonglab(const std::vector<std::string>& args, const fs::path& cwd,
                              const fs::path& capture) {
    return run_phonglab(args, cwd, capture, RunSettings{});
}

inline std::string describe(const RunResult& r) {
    return "exit " + std::to_string(r.exit_code) + (r.signalled ? " (killed by a signal)" : "") +
           (r.timed_out ? " (timed out)" : "") +
           "\n--- stdout ---\n" + r.out + "--- stderr ---\n" + r.err + "--------------";
}

// A fresh working directory per test (under $PHONGLAB_TEST_OUTPUT_DIR when set), plus a
// separate one for the captured output, removed afterwards.
class CliTest : public ::testing::Test {
protected:
    explicit CliTest(const char* prefix) : prefix_(prefix) {}
    void SetUp() override {
        const Result<fs::path> made = make_temp_dir(test_output_root(), prefix_);
        ASSERT_TRUE(made.ok()) << made.error().message;
        root_ = *made;
        work_ = root_ / "work";
        capture_ = root_ / "capture";
        fs::create_directory(work_);
        fs::create_directory(capture_);
    }

    void TearDown() override {
        std::error_code ec;
        if (!root_.empty()) fs::remove_all(root_, ec);
    }

    fs::path root_, work_, capture_;

private:
    const char* prefix_;
};

}  // namespace phonglab::testing

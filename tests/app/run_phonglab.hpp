// Running the real phonglab binary from a test: fork/exec (no shell), this process's
// environment (ctest's LP_NUM_THREADS, GALLIUM_DRIVER, ...), stdout and stderr captured to
// files. Shared by the command-line tests in tests/app/.
#pragma once

#include <gtest/gtest.h>

#include <cerrno>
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

inline std::string read_text(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

struct RunResult {
    int exit_code = -1;   // the exit status, or 128 + signal number when killed by a signal
    bool signalled = false;
    std::string out;
    std::string err;
};

// Runs PHONGLAB_EXE with `args` (argv[1..]) in `cwd`, inheriting this process's environment
// (ctest sets LP_NUM_THREADS, GALLIUM_DRIVER, ...). stdout and stderr go to files in `capture`,
// which must not be `cwd`, so the captures never show up in the directory under test.
inline RunResult run_phonglab(const std::vector<std::string>& args, const fs::path& cwd,
                       const fs::path& capture) {
    const fs::path out_path = capture / "stdout.txt";
    const fs::path err_path = capture / "stderr.txt";

    std::vector<std::string> storage;
    storage.reserve(args.size() + 1);
    storage.emplace_back(PHONGLAB_EXE);
    for (const std::string& a : args) storage.push_back(a);
    std::vector<char*> argv;
    for (std::string& s : storage) argv.push_back(s.data());
    argv.push_back(nullptr);

    const pid_t pid = ::fork();
    if (pid < 0) {
        ADD_FAILURE() << "fork failed: " << std::strerror(errno);
        return {};
    }
    if (pid == 0) {
        // Child: only async-signal-safe calls from here on.
        const int out_fd = ::open(out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
        const int err_fd = ::open(err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
        const int null_fd = ::open("/dev/null", O_RDONLY | O_CLOEXEC);
        if (out_fd < 0 || err_fd < 0 || null_fd < 0) ::_exit(126);
        if (::dup2(null_fd, 0) < 0 || ::dup2(out_fd, 1) < 0 || ::dup2(err_fd, 2) < 0) ::_exit(126);
        if (::chdir(cwd.c_str()) != 0) ::_exit(126);
        ::execve(argv[0], argv.data(), environ);
        ::_exit(127);
    }
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0) {
        if (errno != EINTR) {
            ADD_FAILURE() << "waitpid failed: " << std::strerror(errno);
            return {};
        }
    }
    RunResult result;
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

inline std::string describe(const RunResult& r) {
    return "exit " + std::to_string(r.exit_code) + (r.signalled ? " (killed by a signal)" : "") +
           "\n--- stdout ---\n" + r.out + "--- stderr ---\n" + r.err + "--------------";
}

// A fresh working directory per test (under $PHONGLAB_TEST_OUTPUT_DIR when set), plus a
// separate one for the captured output, removed afterwards.
class CliTest : public ::testing::Test {
protected:
    explicit CliTest(const char* prefix) : prefix_(prefix) {}
    void SetUp() override {
        fs::path root = fs::temp_directory_path();
        if (const char* dir = std::getenv("PHONGLAB_TEST_OUTPUT_DIR"); dir != nullptr && *dir != '\0') {
            std::error_code ec;
            fs::create_directories(dir, ec);
            if (!ec) root = dir;
        }
        std::string tmpl = (root / (std::string(prefix_) + "-XXXXXX")).string();
        ASSERT_NE(::mkdtemp(tmpl.data()), nullptr) << "mkdtemp " << tmpl << ": " << std::strerror(errno);
        root_ = tmpl;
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

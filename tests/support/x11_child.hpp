// What the editor's X11 tests share (tests/app/editor/test_editor_x11.cpp, test_editor_soak_x11.cpp):
// child processes (Xvfb, the editor, xdotool) with extra environment and their output in a
// file, waiting for things, the check that Xvfb and xdotool exist, a folder for a test's files
// and starting an Xvfb server.
#pragma once

#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace phonglab::testing {

inline bool on_path(const char* tool) {
    const std::string command = std::string("command -v ") + tool + " >/dev/null 2>&1";
    return std::system(command.c_str()) == 0;
}

// Skips the test without Xvfb or xdotool, but fails it under CI (CI=true).
#define REQUIRE_X11_TOOLS()                                                                      \
    do {                                                                                         \
        if (!::phonglab::testing::on_path("Xvfb") || !::phonglab::testing::on_path("xdotool")) { \
            const char* ci = std::getenv("CI");                                                  \
            if (ci && std::string(ci) == "true") FAIL() << "Xvfb or xdotool missing under CI";   \
            GTEST_SKIP() << "Xvfb or xdotool not installed (scripts/install-deps.sh)";           \
        }                                                                                        \
    } while (0)

// A child process with arguments and extra environment; stdout/stderr to files.
struct Child {
    pid_t pid = -1;
    Child() = default;
    Child(Child&& other) noexcept : pid(std::exchange(other.pid, -1)) {}
    Child& operator=(Child&& other) noexcept {
        std::swap(pid, other.pid);
        return *this;
    }
    // Asks politely (SIGTERM: Xvfb removes its lock and socket), then insists.
    ~Child() {
        if (pid <= 0) return;
        kill(pid, SIGTERM);
        if (wait_for(std::chrono::milliseconds(3000)) == -1) {
            kill(pid, SIGKILL);
            waitpid(pid, nullptr, 0);
        }
    }
    static Child spawn(const std::vector<std::string>& argv, const std::vector<std::string>& env,
                       const std::filesystem::path& out, const std::filesystem::path& cwd, int keep_fd = -1) {
        std::vector<std::string> environment;
        for (char** e = environ; *e; ++e) environment.emplace_back(*e);
        for (const std::string& extra : env) {
            const std::string key = extra.substr(0, extra.find('=') + 1);
            std::erase_if(environment, [&](const std::string& e) { return e.rfind(key, 0) == 0; });
            if (extra.back() != '=') environment.push_back(extra);  // "NAME=" unsets NAME
        }
        Child child;
        child.pid = fork();
        if (child.pid == 0) {
            if (chdir(cwd.c_str()) != 0) _exit(127);
            const int fd = open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
            dup2(fd, 1);
            dup2(fd, 2);
            if (keep_fd >= 0) dup2(keep_fd, 3);
            std::vector<char*> args, envp;
            for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
            args.push_back(nullptr);
            for (const std::string& e : environment) envp.push_back(const_cast<char*>(e.c_str()));
            envp.push_back(nullptr);
            execvpe(args[0], args.data(), envp.data());
            _exit(127);
        }
        return child;
    }
    bool running() {
        int status = 0;
        if (pid <= 0) return false;
        if (waitpid(pid, &status, WNOHANG) == 0) return true;
        pid = -1;  // exited, and reaped
        return false;
    }
    // Exit status, or -1 if it did not exit in time.
    int wait_for(std::chrono::milliseconds timeout) {
        const auto end = std::chrono::steady_clock::now() + timeout;
        while (std::chrono::steady_clock::now() < end) {
            int status = 0;
            if (waitpid(pid, &status, WNOHANG) == pid) {
                pid = -1;
                return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
            }
            std::this_thread::sleep_for(std::chrono::milliseconds(20));
        }
        return -1;
    }
};

inline std::string read_text(const std::filesystem::path& path) {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

template <class Predicate>
bool wait_until(Predicate done, std::chrono::milliseconds timeout) {
    const auto end = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < end) {
        if (done()) return true;
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    return done();
}

// A new folder "<stem>-XXXXXX" for one test's files, in PHONGLAB_TEST_OUTPUT_DIR (or /tmp).
inline std::filesystem::path make_test_dir(const std::string& stem) {
    const char* variable = std::getenv("PHONGLAB_TEST_OUTPUT_DIR");
    const std::filesystem::path base = variable ? variable : "/tmp";
    std::filesystem::create_directories(base);
    std::string pattern = (base / (stem + "-XXXXXX")).string();
    return mkdtemp(pattern.data());
}

// An Xvfb server (1280x800x24, no TCP) and what its clients need in their environment:
// DISPLAY, and XDG_CONFIG_HOME, XDG_DATA_HOME and XDG_STATE_HOME in the test's folder.
struct XvfbDisplay {
    Child server;
    std::string display;            // ":N"; empty when no server started
    std::vector<std::string> env;
};

// Starts Xvfb in `dir` (its output in xvfb.log) on a display number no server holds (no lock
// file), different per process (and per `offset`, for two tests that may run at once); when the
// server still cannot start (a race with another test), tries the next number, 20 in all. A
// server has started once xdotool can talk to it.
inline XvfbDisplay start_xvfb(const std::filesystem::path& dir, int offset = 0) {
    using namespace std::chrono_literals;
    XvfbDisplay x;
    const auto xdotool_ok = [&] {
        Child c = Child::spawn({"xdotool", "getmouselocation"}, x.env, dir / "xdotool.log", dir);
        return c.wait_for(10s) == 0;
    };
    for (int attempt = 0; attempt < 20 && x.display.empty(); ++attempt) {
        const int number = 100 + int((getpid() * 7 + attempt * 13 + offset) % 800);
        if (std::filesystem::exists("/tmp/.X" + std::to_string(number) + "-lock")) continue;
        const std::string candidate = ":" + std::to_string(number);
        x.server = Child::spawn(
            {"Xvfb", candidate, "-screen", "0", "1280x800x24", "-nolisten", "tcp"}, {},
            dir / "xvfb.log", dir);
        x.env = {"DISPLAY=" + candidate, "XDG_CONFIG_HOME=" + (dir / "config").string(),
                 "XDG_DATA_HOME=" + (dir / "data").string(),
                 "XDG_STATE_HOME=" + (dir / "state").string()};
        if (wait_until([&] { return x.server.running() && xdotool_ok(); }, 10s)) {
            x.display = candidate;
        }
    }
    return x;
}

}  // namespace phonglab::testing

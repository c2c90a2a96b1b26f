// What the editor's X11 tests share (tests/app/editor/test_editor_x11.cpp, test_editor_soak_x11.cpp):
// child processes (Xvfb, the editor, xdotool) with extra environment and their output in a
// file, waiting for things, and the check that Xvfb and xdotool exist.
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

}  // namespace phonglab::testing

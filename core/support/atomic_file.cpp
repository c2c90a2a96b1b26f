#include "core/support/atomic_file.hpp"
#include "core/support/utf8.hpp"

#include <atomic>
#include <cerrno>
#include <climits>
#include <csignal>
#include <cstring>
#include <mutex>
#include <string>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace phonglab {

std::string WriteFailure::describe() const {
    return why + (replacing || exists ? " (the existing file is unchanged)" : " (nothing was written)");
}

const char* describe_not_regular(unsigned mode) {
    if (S_ISDIR(mode)) return "is a directory, not a regular file";
    if (S_ISFIFO(mode)) return "is a FIFO (named pipe), not a regular file";
    if (S_ISCHR(mode)) return "is a character device, not a regular file";
    if (S_ISBLK(mode)) return "is a block device, not a regular file";
    if (S_ISSOCK(mode)) return "is a socket, not a regular file";
    if (S_ISLNK(mode)) return "is a symbolic link, not a regular file";
    return "is not a regular file";
}

bool is_atomic_temp_name(std::string_view name) {
    if (name.size() < 2 || name.front() != '.') return false;
    // ".NAME.tmp-" then digits, '-', digits.
    const std::size_t at = name.rfind(".tmp-");
    if (at == std::string_view::npos || at == 0) return false;
    const std::string_view tail = name.substr(at + 5);
    const std::size_t dash = tail.find('-');
    if (dash == std::string_view::npos || dash == 0 || dash + 1 == tail.size()) return false;
    for (std::size_t i = 0; i < tail.size(); ++i) {
        if (i != dash && (tail[i] < '0' || tail[i] > '9')) return false;
    }
    return true;
}

namespace {

WriteFaultHook& fault_hook() {
    static WriteFaultHook hook;
    return hook;
}

int injected(WriteStep step) {
    const WriteFaultHook& hook = fault_hook();
    return hook ? hook(step) : 0;
}

std::atomic<unsigned long> temp_counter{0};

bool& link_fallback_forced() {
    static bool forced = false;
    return forced;
}

// Moves `from` to `to` only where nothing is at `to`, atomically: 0, or the errno (EEXIST when
// something is there). RENAME_NOREPLACE where the file system has it; elsewhere a hard link,
// which fails with EEXIST just as atomically, then the temporary name is removed (the file is
// in place by then whatever that unlink says).
int publish_without_replacing(const char* from, const char* to) {
    int err = EINVAL;
    if (!link_fallback_forced()) {
        if (::renameat2(AT_FDCWD, from, AT_FDCWD, to, RENAME_NOREPLACE) == 0) return 0;
        err = errno;
    }
    if (err != EINVAL && err != ENOSYS) return err;
    if (::link(from, to) != 0) return errno;
    (void)::unlink(from);
    return 0;
}

// ---------------------------------------------------------------------------------------------
// Temporary files that an interrupt must not leave behind. Each write registers its temporary
// file's path in a slot while the file exists; SIGINT, SIGTERM and SIGHUP remove every
// registered file, then the signal takes its usual course (the handler is reset and the signal
// raised again, so the exit status still says which signal it was). Slots are fixed arrays and
// atomics, so the handler does nothing that is not async-signal-safe (unlink, signal, raise).
// Only signals whose disposition was the default are taken over: a signal the program ignores
// (nohup) stays ignored, one somebody else handles is chained to after the clean-up.
// ---------------------------------------------------------------------------------------------

constexpr int kTempSlots = 32;
struct TempSlot {
    std::atomic<int> state{0};  // 0 free, 1 being filled or emptied, 2 holds a live temporary file
    char path[PATH_MAX] = {};
};
TempSlot temp_slots[kTempSlots];

constexpr int kCleanedSignals[] = {SIGINT, SIGTERM, SIGHUP};
struct sigaction previous_actions[3];

void remove_registered_temp_files() {
    for (TempSlot& slot : temp_slots) {
        if (slot.state.load() == 2) ::unlink(slot.path);
    }
}

extern "C" void on_interrupt(int signal_number) {
    const int saved = errno;
    remove_registered_temp_files();
    for (int i = 0; i < 3; ++i) {
        if (kCleanedSignals[i] != signal_number) continue;
        const struct sigaction& before = previous_actions[i];
        const bool chained_info = (before.sa_flags & SA_SIGINFO) != 0;
        if (!chained_info && before.sa_handler != SIG_DFL && before.sa_handler != SIG_IGN) {
            before.sa_handler(signal_number);  // somebody else's handler: it decides what follows
            errno = saved;
            return;
        }
    }
    std::signal(signal_number, SIG_DFL);
    std::raise(signal_number);
    errno = saved;
}

void install_interrupt_cleanup() {
    static std::once_flag once;
    std::call_once(once, [] {
        for (int i = 0; i < 3; ++i) {
            struct sigaction current {};
            if (::sigaction(kCleanedSignals[i], nullptr, &current) != 0) continue;
            if ((current.sa_flags & SA_SIGINFO) == 0 && current.sa_handler == SIG_IGN) continue;
            if ((current.sa_flags & SA_SIGINFO) != 0) continue;  // a three-argument handler: leave it be
            previous_actions[i] = current;
            struct sigaction action {};
            action.sa_handler = on_interrupt;
            sigemptyset(&action.sa_mask);
            for (const int other : kCleanedSignals) sigaddset(&action.sa_mask, other);
            action.sa_flags = SA_RESTART;
            (void)::sigaction(kCleanedSignals[i], &action, nullptr);
        }
    });
}

// The slot `path` was registered in, or -1 when every slot is taken (then an interrupt can
// leave that one file behind; never seen with fewer than kTempSlots writes at once).
int register_temp_file(const std::string& path) {
    if (path.size() >= PATH_MAX) return -1;
    for (int i = 0; i < kTempSlots; ++i) {
        int expected = 0;
        if (!temp_slots[i].state.compare_exchange_strong(expected, 1)) continue;
        std::memcpy(temp_slots[i].path, path.c_str(), path.size() + 1);
        temp_slots[i].state.store(2);
        return i;
    }
    return -1;
}

void unregister_temp_file(int slot) {
    if (slot < 0) return;
    temp_slots[slot].state.store(1);
    temp_slots[slot].path[0] = '\0';
    temp_slots[slot].state.store(0);
}

// The temporary file of a save: closed and removed unless it was renamed into place.
struct TempFile {
    std::string path;
    int fd = -1;
    int slot = -1;  // its registration for the interrupt clean-up
    bool renamed = false;
    TempFile() = default;
    TempFile(const TempFile&) = delete;
    TempFile& operator=(const TempFile&) = delete;
    ~TempFile() {
        if (fd >= 0) ::close(fd);
        if (!renamed && !path.empty()) ::unlink(path.c_str());
        unregister_temp_file(slot);
    }
};

// Writes all of `data`; false with errno set on failure.
bool write_all(int fd, std::string_view data) {
    if (const int err = injected(WriteStep::Write)) {
        const std::string_view half = data.substr(0, data.size() / 2);
        [[maybe_unused]] const bool ignored = ::write(fd, half.data(), half.size()) >= 0;
        errno = err;
        return false;
    }
    while (!data.empty()) {
        const ssize_t n = ::write(fd, data.data(), data.size());
        if (n < 0) {
            if (errno == EINTR) continue;
            return false;
        }
        if (n == 0) {
            errno = EIO;
            return false;
        }
        data.remove_prefix(static_cast<std::size_t>(n));
    }
    return true;
}


}  // namespace

void set_write_fault_hook(WriteFaultHook hook) { fault_hook() = std::move(hook); }
void set_no_replace_link_fallback(bool forced) { link_fallback_forced() = forced; }

Result<void, WriteFailure> write_file_atomically(const std::filesystem::path& path, std::string_view text,
                                                 Replace replace) {
    bool replacing = false;
    const auto fail = [&](const std::string& why) { return WriteFailure{why, replacing}; };
    const auto exists = [&] { return WriteFailure{"exists; not replaced", false, true}; };

    const std::string file_name = path.filename().string();
    if (file_name.empty() || file_name == "." || file_name == "..") return fail("not a file name");
    struct stat target {};
    if (::lstat(path.c_str(), &target) == 0) {
        if (replace == Replace::Never) return exists();
        replacing = true;
        if (S_ISLNK(target.st_mode)) return fail("is a symbolic link; refusing to replace it with a file");
        if (!S_ISREG(target.st_mode)) return fail(std::string(describe_not_regular(target.st_mode)) + "; refusing to replace it");
    } else if (errno != ENOENT) {
        return fail(std::strerror(errno));
    }
    const std::filesystem::path folder = path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");

    // The temporary file, beside the target so that the rename stays within one file system.
    install_interrupt_cleanup();
    TempFile tmp;
    int err = 0;
    for (int attempt = 0; attempt < 100; ++attempt) {
        const std::string candidate =
            (folder / ("." + std::string(cut_utf8(file_name, 64)) + ".tmp-" + std::to_string(::getpid()) + "-" +
                       std::to_string(temp_counter.fetch_add(1))))
                .string();
        err = injected(WriteStep::CreateTemp);
        if (err == 0) {
            const int fd = ::open(candidate.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC | O_NOCTTY, 0666);
            if (fd >= 0) {
                // Registered once it is ours (O_EXCL), never before: an interrupt must not
                // remove a file of the same name that somebody else made.
                tmp.fd = fd;
                tmp.path = candidate;
                tmp.slot = register_temp_file(candidate);
                break;
            }
            err = errno;
        }
        if (err != EEXIST) break;
    }
    if (tmp.fd < 0) return fail("cannot create a temporary file in " + folder.string() + ": " + std::strerror(err));
    if (replacing) (void)::fchmod(tmp.fd, target.st_mode & 07777);  // keep the file's permissions

    if (!write_all(tmp.fd, text)) return fail("cannot write the temporary file: " + std::string(std::strerror(errno)));
    err = injected(WriteStep::Sync);
    if (err == 0 && ::fsync(tmp.fd) != 0) err = errno;
    if (err != 0) return fail("cannot sync the temporary file: " + std::string(std::strerror(err)));
    err = injected(WriteStep::Close);
    const int fd = tmp.fd;
    tmp.fd = -1;
    if (::close(fd) != 0 && err == 0) err = errno;
    if (err != 0) return fail("cannot close the temporary file: " + std::string(std::strerror(err)));

    err = injected(WriteStep::Rename);
    if (err == 0 && replace == Replace::Never) {
        err = publish_without_replacing(tmp.path.c_str(), path.c_str());
    } else if (err == 0 && ::rename(tmp.path.c_str(), path.c_str()) != 0) {
        err = errno;
    }
    // Created meanwhile by somebody else, after the check above: left as it is.
    if (err == EEXIST && replace == Replace::Never) return exists();
    if (err != 0) return fail("cannot move the temporary file into place: " + std::string(std::strerror(err)));
    tmp.renamed = true;
    unregister_temp_file(tmp.slot);
    tmp.slot = -1;

    // Make the rename durable. Best effort: the new file is in place whatever happens here.
    const int dir = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (dir >= 0) {
        (void)::fsync(dir);
        ::close(dir);
    }
    return {};
}

}  // namespace phonglab

#include "renderer/atomic_file.hpp"
#include "renderer/utf8.hpp"

#include <atomic>
#include <cerrno>
#include <cstring>
#include <string>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace phonglab {

std::string WriteFailure::describe() const {
    return why + (replacing ? " (the existing file is unchanged)" : " (nothing was written)");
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

// The temporary file of a save: closed and removed unless it was renamed into place.
struct TempFile {
    std::string path;
    int fd = -1;
    bool renamed = false;
    TempFile() = default;
    TempFile(const TempFile&) = delete;
    TempFile& operator=(const TempFile&) = delete;
    ~TempFile() {
        if (fd >= 0) ::close(fd);
        if (!renamed && !path.empty()) ::unlink(path.c_str());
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

std::optional<WriteFailure> write_file_atomically(const std::filesystem::path& path, std::string_view text) {
    bool replacing = false;
    const auto fail = [&](const std::string& why) { return WriteFailure{why, replacing}; };

    const std::string file_name = path.filename().string();
    if (file_name.empty() || file_name == "." || file_name == "..") return fail("not a file name");
    struct stat target {};
    if (::lstat(path.c_str(), &target) == 0) {
        replacing = true;
        if (S_ISLNK(target.st_mode)) return fail("is a symbolic link; refusing to replace it with a file");
        if (!S_ISREG(target.st_mode)) return fail(std::string(describe_not_regular(target.st_mode)) + "; refusing to replace it");
    } else if (errno != ENOENT) {
        return fail(std::strerror(errno));
    }
    const std::filesystem::path folder = path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");

    // The temporary file, beside the target so that the rename stays within one file system.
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
                tmp.fd = fd;
                tmp.path = candidate;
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
    if (err == 0 && ::rename(tmp.path.c_str(), path.c_str()) != 0) err = errno;
    if (err != 0) return fail("cannot move the temporary file into place: " + std::string(std::strerror(err)));
    tmp.renamed = true;

    // Make the rename durable. Best effort: the new file is in place whatever happens here.
    const int dir = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (dir >= 0) {
        (void)::fsync(dir);
        ::close(dir);
    }
    return std::nullopt;
}

}  // namespace phonglab

#include "core/support/file_read.hpp"

#include "core/support/atomic_file.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <system_error>
#include <utility>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace phonglab {

std::string over_size_limit(std::uintmax_t size, std::uintmax_t max_bytes, std::string_view what) {
    return "the file is " + std::to_string(size) + " bytes, over the " + std::to_string(max_bytes) +
           "-byte limit for " + std::string(what);
}

InputFile::InputFile(InputFile&& other) noexcept
    : fd_(std::exchange(other.fd_, -1)),
      size_(other.size_),
      max_bytes_(other.max_bytes_),
      read_(other.read_),
      what_(std::move(other.what_)),
      error_(std::move(other.error_)) {}

InputFile& InputFile::operator=(InputFile&& other) noexcept {
    if (this != &other) {
        if (fd_ >= 0) ::close(fd_);
        fd_ = std::exchange(other.fd_, -1);
        size_ = other.size_;
        max_bytes_ = other.max_bytes_;
        read_ = other.read_;
        what_ = std::move(other.what_);
        error_ = std::move(other.error_);
    }
    return *this;
}

InputFile::~InputFile() {
    if (fd_ >= 0) ::close(fd_);
}

InputFile InputFile::open(const std::filesystem::path& path, std::uintmax_t max_bytes, std::string_view what) {
    InputFile file;
    file.max_bytes_ = max_bytes;
    file.what_ = std::string(what);
    const auto fail = [&file](std::string why) {
        if (file.fd_ >= 0) ::close(file.fd_);
        file.fd_ = -1;
        file.error_ = std::move(why);
        return std::move(file);
    };
    if (path.empty()) return fail("no file name given");
    // O_NONBLOCK: opening a FIFO must not wait for a writer; the type is checked right after.
    const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC);
    if (fd < 0) {
        const int err = errno;
        if (err == ENOENT) return fail("no such file");
        if (err == ENOTDIR) return fail("no such file (a part of the path is not a folder)");
        return fail(std::string("cannot open: ") + std::strerror(err));
    }
    file.fd_ = fd;
    struct stat st {};
    if (::fstat(fd, &st) != 0) return fail(std::string("cannot read: ") + std::strerror(errno));
    if (!S_ISREG(st.st_mode)) return fail(describe_not_regular(st.st_mode));
    file.size_ = static_cast<std::uintmax_t>(st.st_size);
    if (file.size_ > max_bytes) return fail(over_size_limit(file.size_, max_bytes, what));
    const int flags = ::fcntl(fd, F_GETFL);
    if (flags >= 0) (void)::fcntl(fd, F_SETFL, flags & ~O_NONBLOCK);
    return file;
}

long long InputFile::read(char* out, std::size_t n) {
    if (fd_ < 0) return -1;
    for (;;) {
        const ssize_t got = ::read(fd_, out, n);
        if (got < 0) {
            if (errno == EINTR) continue;
            error_ = std::string("read error: ") + std::strerror(errno);
            return -1;
        }
        read_ += static_cast<std::uintmax_t>(got);
        if (read_ > max_bytes_) {
            error_ = over_size_limit(read_, max_bytes_, what_) + " (and growing)";
            return -1;
        }
        return static_cast<long long>(got);
    }
}

std::optional<std::string> InputFile::read_all() {
    std::string text;
    if (size_ > read_) text.reserve(static_cast<std::size_t>(size_ - read_));
    char buffer[65536];
    for (;;) {
        const long long got = read(buffer, sizeof buffer);
        if (got < 0) return std::nullopt;
        if (got == 0) return text;
        text.append(buffer, static_cast<std::size_t>(got));
    }
}

Result<std::string> read_regular_file(const std::filesystem::path& path, std::uintmax_t max_bytes,
                                      std::string_view what) {
    InputFile file = InputFile::open(path, max_bytes, what);
    if (!file.is_open()) return Error{file.error()};
    std::optional<std::string> bytes = file.read_all();
    if (!bytes) return Error{file.error()};
    return std::move(*bytes);
}

std::string errno_text(int err) { return std::error_code(err, std::generic_category()).message(); }

bool same_file(const std::filesystem::path& a, const std::filesystem::path& b) {
    struct stat sa {};
    struct stat sb {};
    if (::stat(a.c_str(), &sa) != 0 || ::stat(b.c_str(), &sb) != 0) return false;
    return sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
}

std::optional<std::filesystem::path> replaced_input(const std::filesystem::path& output,
                                                    std::span<const std::filesystem::path> inputs) {
    for (const std::filesystem::path& input : inputs) {
        if (!input.empty() && same_file(output, input)) return input;
    }
    return std::nullopt;
}

namespace {

bool same_but_for_case(const std::string& a, const std::string& b) {
    return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
               return std::tolower(static_cast<unsigned char>(x)) == std::tolower(static_cast<unsigned char>(y));
           });
}

}  // namespace

std::string extension_lower(const std::filesystem::path& path) {
    std::string ext = path.extension().string();
    for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
    return ext;
}

std::optional<std::filesystem::path> find_in_another_case(const std::filesystem::path& path) {
    std::filesystem::path at = path.root_path();
    for (const std::filesystem::path& part : path.relative_path()) {
        std::error_code ec;
        if (std::filesystem::exists(at / part, ec)) {
            at /= part;
            continue;
        }
        std::optional<std::filesystem::path> match;
        const std::filesystem::path folder = at.empty() ? std::filesystem::path(".") : at;  // a relative path
        for (std::filesystem::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
            if (!same_but_for_case(it->path().filename().string(), part.string())) continue;
            if (match) return std::nullopt;  // two candidates: not a guess to make
            match = at / it->path().filename();
        }
        if (!match) return std::nullopt;
        at = *match;
    }
    return at;
}

}  // namespace phonglab

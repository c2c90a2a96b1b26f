// The one way phonglab opens a file for reading. Every file the tool reads — presets, PNGs,
// textures, OBJ and MTL files, scripts, recovery files, and every file one of those names —
// goes through here, so that each gets the same checks before a byte is read:
//   - opened with O_NONBLOCK, then fstat'ed: a FIFO, device, socket or directory is refused at
//     once (opening a FIFO never waits for a writer, reading /dev/zero never starts);
//   - its size (from that fstat) is held to the caller's limit before anything is read, and the
//     read itself stops one byte past the limit, should the file grow meanwhile.
// Errors are one line without the path ("is a FIFO (named pipe), not a regular file"); callers
// put their own label in front ("<path>: ...", "<path>:<line>: ...").
#pragma once

#include "core/support/result.hpp"

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace phonglab {

// A regular file open for reading. Move-only; closes its descriptor.
class InputFile {
public:
    InputFile() = default;
    InputFile(InputFile&& other) noexcept;
    InputFile& operator=(InputFile&& other) noexcept;
    InputFile(const InputFile&) = delete;
    InputFile& operator=(const InputFile&) = delete;
    ~InputFile();

    // `what` names the kind of file in the size message: "the file is 2000000 bytes, over the
    // 1048576-byte limit for presets". On failure `error` says why (no path) and the file is
    // closed.
    static InputFile open(const std::filesystem::path& path, std::uintmax_t max_bytes,
                          std::string_view what);

    bool is_open() const { return fd_ >= 0; }
    const std::string& error() const { return error_; }
    std::uintmax_t size() const { return size_; }  // as fstat said when it was opened

    // Up to `n` bytes into `out`: the count, 0 at the end, -1 on a read error (then error() says
    // why) or once more than the limit has been read (error() says so).
    long long read(char* out, std::size_t n);
    // The rest of the file (at most the limit); nothing on a read error or past the limit.
    std::optional<std::string> read_all();

private:
    int fd_ = -1;
    std::uintmax_t size_ = 0;
    std::uintmax_t max_bytes_ = 0;
    std::uintmax_t read_ = 0;
    std::string what_;
    std::string error_;
};

// The whole of a regular file of at most `max_bytes`, or why not (the message names no path:
// the caller puts the file's name in front).
Result<std::string> read_regular_file(const std::filesystem::path& path, std::uintmax_t max_bytes,
                            std::string_view what);

// A file's extension in ASCII lower case ("a.PNG": ".png"), which decides what kind it is.
std::string extension_lower(const std::filesystem::path& path);

// The one existing file that `path` (absolute) names but for the ASCII case of its letters,
// part by part (a path an MTL written on Windows gives: "SP_LUK.JPG" for sp_luk.JPG); nothing
// when a part matches no entry of its folder, or several (never a guess between two).
std::optional<std::filesystem::path> find_in_another_case(const std::filesystem::path& path);

// What errno `err` means, as std::error_code words it ("No such file or directory").
std::string errno_text(int err);

// "the file is 2000000 bytes, over the 1048576-byte limit for presets"
std::string over_size_limit(std::uintmax_t size, std::uintmax_t max_bytes, std::string_view what);

// True when `a` and `b` are the same existing file (device and inode, so through symbolic
// links, hard links and any spelling of the path). False when either does not exist.
bool same_file(const std::filesystem::path& a, const std::filesystem::path& b);

// The first of `inputs` that writing `output` would replace (same_file), if any. Every command
// that writes asks this of each output before it starts, so that no run can lose a file it
// was given to read: `diff A.png B.png -o B.png`, `export P.json -o ./P.json`, a symbolic link
// or hard link to an input.
std::optional<std::filesystem::path> replaced_input(const std::filesystem::path& output,
                                                    std::span<const std::filesystem::path> inputs);

}  // namespace phonglab

// Writing a file so that nothing is ever lost: the bytes go to a new temporary file beside the
// target (O_CREAT|O_EXCL), are written, fsync'ed and closed, then the temporary is renamed over
// the target and the folder is fsync'ed (best effort: the file is in place by then). On any
// failure the previous file is byte-identical and no temporary file is left. Only regular files
// are replaced (never a directory, symbolic link, FIFO or device); an existing file keeps its
// permission bits. Presets, exports and PNGs are all written through here.
//
// With Replace::Never the write creates the target and never replaces anything: the last step
// publishes the temporary file only where nothing is at the target, atomically
// (renameat2 with RENAME_NOREPLACE, or link(2) then unlink of the temporary name where the file
// system does not support that flag), so a file another process creates at the target at any
// moment, up to the last instant, is left as it is and the failure says `exists`.
#pragma once

#include "core/support/result.hpp"

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <string_view>

namespace phonglab {

enum class Replace : unsigned char {
    Allowed,  // an existing regular file is replaced (atomically)
    Never,    // only a new file is created; anything at the target (a file, folder, link) stays
};

struct WriteFailure {
    std::string why;         // "cannot write the temporary file: No space left on device"
    bool replacing = false;  // an existing file was there (and is unchanged)
    bool exists = false;     // Replace::Never only: something is at the target (and is unchanged)

    // "<why> (the existing file is unchanged)" or "<why> (nothing was written)".
    std::string describe() const;
};

Result<void, WriteFailure> write_file_atomically(const std::filesystem::path& path, std::string_view data,
                                                 Replace replace = Replace::Allowed);

// True for the name of one of write_file_atomically's temporary files (".NAME.tmp-PID-N"). An
// interrupt (SIGINT, SIGTERM, SIGHUP) removes the temporary files of the writes under way;
// only SIGKILL or a crash can leave one, and every listing of presets and pictures skips
// these names, so such a file is never taken for data.
bool is_atomic_temp_name(std::string_view file_name);

// "is a directory, not a regular file", "is a FIFO (named pipe), not a regular file", ...
const char* describe_not_regular(unsigned mode);

// Test seam: the hook is asked before each step and returns an errno value to make that step
// fail as if the system call had (ENOSPC at Write: the first half of the bytes is written,
// then the write fails), or 0 to let it run. Not thread-safe; for tests only.
enum class WriteStep : unsigned char { CreateTemp, Write, Sync, Close, Rename };
using WriteFaultHook = std::function<int(WriteStep)>;
void set_write_fault_hook(WriteFaultHook hook);  // an empty hook switches it off
// Test seam: Replace::Never publishes through link(2) + unlink, as where renameat2 answers
// EINVAL or ENOSYS (file systems without RENAME_NOREPLACE). Not thread-safe; for tests only.
void set_no_replace_link_fallback(bool forced);

}  // namespace phonglab

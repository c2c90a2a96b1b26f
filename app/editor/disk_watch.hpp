// Notices another program changing the editor's open file: the file's stamp (app/editor/
// recovery.hpp's FileStamp) taken when it was opened or saved, compared on focus and every couple
// of seconds while the editor is awake.
#pragma once

#include "app/editor/recovery.hpp"

#include <filesystem>
#include <optional>

namespace phonglab {

class DiskWatch {
public:
    // How often an awake editor looks whether the open file changed on disk (and on every focus).
    static constexpr double kCheckSeconds = 2.0;

    DiskWatch(const std::optional<std::filesystem::path>& file, double now);

    // The file (or none) as it is on disk now: opened, saved, reloaded or restored.
    void restamp(const std::optional<std::filesystem::path>& file);
    // Whether the open file `file` changed on disk since it was last looked at. A file other than
    // the one stamped is stamped instead (not a change); the same one is looked at when the window
    // got the focus back or kCheckSeconds have passed since the last look.
    bool changed(const std::optional<std::filesystem::path>& file, bool focus_gained, double now);

private:
    std::optional<std::filesystem::path> stamped_;
    FileStamp stamp_;
    double last_check_;
};

}  // namespace phonglab

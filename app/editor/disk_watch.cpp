#include "app/editor/disk_watch.hpp"

namespace phonglab {

DiskWatch::DiskWatch(const std::optional<std::filesystem::path>& file, double now)
    : last_check_(now) {
    restamp(file);
}

void DiskWatch::restamp(const std::optional<std::filesystem::path>& file) {
    stamped_ = file;
    stamp_ = stamped_ ? stamp_file(*stamped_) : FileStamp{};
}

bool DiskWatch::changed(const std::optional<std::filesystem::path>& file, bool focus_gained,
                        double now) {
    if (file != stamped_) {
        restamp(file);
        return false;
    }
    if (!stamped_ || (!focus_gained && now - last_check_ < kCheckSeconds)) return false;
    last_check_ = now;
    return changed_since(*stamped_, stamp_);
}

}  // namespace phonglab

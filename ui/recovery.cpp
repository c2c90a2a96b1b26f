#include "ui/recovery.hpp"

#include <algorithm>

namespace phonglab::ui {

AutosaveAction Autosave::decide(const Scene& scene, bool dirty, std::uint64_t edits, double now) const {
    if (held_) return AutosaveAction::None;
    if (!dirty) return exists_ ? AutosaveAction::Remove : AutosaveAction::None;
    if (written_ && *written_ == scene) return AutosaveAction::None;
    if (!tried_at_ || edits != edits_at_write_ || now - *tried_at_ >= interval_) return AutosaveAction::Write;
    return AutosaveAction::None;
}

std::optional<double> Autosave::wake_in(const Scene& scene, bool dirty, double now) const {
    if (held_ || !dirty) return std::nullopt;
    if (written_ && *written_ == scene) return std::nullopt;
    if (!tried_at_) return 0.0;
    return std::max(0.0, *tried_at_ + interval_ - now);
}

void Autosave::wrote(const Scene& scene, std::uint64_t edits, double now, bool ok) {
    tried_at_ = now;
    edits_at_write_ = edits;
    if (ok) {
        written_ = scene;
        exists_ = true;
    }
}

}  // namespace phonglab::ui

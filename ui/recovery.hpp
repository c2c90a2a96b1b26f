// When the editor writes its crash-recovery file (see README "The editor"). Pure logic: the app
// does the file I/O (app/editor/recovery.hpp) and asks this what to do after each frame.
//
// - Write when the state is dirty and differs from what was last written, and either an edit
//   completed since the last write (an undo step, an undo/redo, a load) or `interval` seconds
//   passed since it (a long drag is saved every few seconds).
// - Remove when the state is clean (saved, or undone back to the file) and a file was written.
// - Nothing while held: a recovery file from an earlier run is waiting for the user's answer.
// - wake_in() says how long the loop may sleep before a write falls due; nullopt: nothing is
//   pending, sleep until an event (glfwWaitEvents), so an idle editor uses no CPU.
#pragma once

#include "core/scene/scene.hpp"

#include <cstdint>
#include <optional>

namespace phonglab::ui {

enum class AutosaveAction : unsigned char { None, Write, Remove };

class Autosave {
public:
    explicit Autosave(double interval_seconds = 3.0) : interval_(interval_seconds) {}

    void hold(bool held) { held_ = held; }
    bool held() const { return held_; }

    // `edits` counts completed edits (Editor::edits()); `now` is in seconds, any epoch.
    AutosaveAction decide(const Scene& scene, bool dirty, std::uint64_t edits, double now) const;
    std::optional<double> wake_in(const Scene& scene, bool dirty, double now) const;

    // The outcome of a Write the app tried: on failure the next try waits a whole interval.
    void wrote(const Scene& scene, std::uint64_t edits, double now, bool ok);
    void removed() {
        exists_ = false;
        written_.reset();
    }
    // The recovery file on disk already holds `scene` (it was just restored from it).
    void adopt(const Scene& scene, std::uint64_t edits, double now) { wrote(scene, edits, now, true); }
    bool file_written() const { return exists_; }

private:
    double interval_;
    std::optional<Scene> written_;  // what the file holds
    std::uint64_t edits_at_write_ = ~std::uint64_t(0);
    std::optional<double> tried_at_;
    bool exists_ = false;
    bool held_ = false;
};

}  // namespace phonglab::ui

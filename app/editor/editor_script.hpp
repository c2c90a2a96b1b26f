// `phonglab edit --script FILE`: drives the editor one command per frame, for tests and demos.
//
//   wait N                  let N frames pass
//   set KEY X [Y Z]         set a parameter by its table key (core/scene/params.cpp), validated
//   terms D S A E           switch terms on (1) or off (0): diffuse specular ambient emissive
//   screenshot PATH [WxH]   save the preview as a PNG (as F12 does)
//   window-shot PATH        save the whole window, UI included, as a PNG (for docs and demos)
//   time-preview N [WxH]    draw the preview N times at WxH (default: the window's size) with
//                           glFinish after each, and print the median time on stdout
//   open PATH | save PATH   as the File menu
//   obj PATH                draw this OBJ file instead of the shape (as View's Load OBJ)
//   pin-a | clear-a         pin the current state as A / forget A
//   load-a PATH             A := the picture in a PNG
//   compare MODE            side-by-side, split, flip, b or diff
//   diff-shot PATH          save the diff heat map (with its legend) as a PNG
//   measure-accuracy        as Stats' Measure accuracy (the metrics go to stdout)
//   recovery restore|discard  answer the start-up offer of a recovery file (a script run never
//                           shows the dialog; without this line the file is left untouched)
//   memory PATH             wait for the GL to finish (glFinish) and append one line to PATH:
//                           "frame N in_use_kib X resident_kib Y gl_errors E" (malloc's bytes in
//                           use, VmRSS, and the GL errors found since the last check, each then
//                           on its own "gl-error: ..." line), for the editor soak test
//   add-light [TYPE]        as the Light panel's add (placed apart, aimed at the model)
//   apply-material PATH [with-lights]  as a click (shift-click) on a preset
//   drag-gizmo N H DX DY    drag light N's handle H (direction, position or aim) in the preview
//                           by DX, DY pixels, as the mouse does
//   drop PATH...            as files dropped on the window
//   export FORMAT PATH      as File -> Export material: mtl, glsl or threejs
//   window-size WxH         resize the window (the panels reflow)
//   undo | redo | new
//   quit                    as the window's close button (asks when there are unsaved changes)
//   quit!                   quit without asking
// Blank lines and lines starting with # are skipped.
#pragma once

#include "core/support/result.hpp"
#include "ui/editor.hpp"

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace phonglab {

// The largest script load() reads (a FIFO, a device or a bigger file is refused unread).
inline constexpr std::uintmax_t kMaxScriptBytes = std::uintmax_t{16} << 20;

class EditorScript {
public:
    // Reads and checks every line; the error is "FILE:LINE: why" for the first bad one.
    Status load(const std::filesystem::path& path);
    bool finished() const { return next_ >= lines_.size() && wait_ == 0; }

    struct Step {
        ui::Commands commands;
        bool force_quit = false;
        std::optional<std::filesystem::path> window_shot;
        std::optional<std::filesystem::path> diff_shot;
        std::optional<std::pair<int, int>> window_size;
        struct Timing {
            int frames;
            int width, height;  // 0: the window's framebuffer size
        };
        std::optional<Timing> time_preview;
        // `memory PATH`: the app waits for the GL (glFinish), then calls append_memory_sample.
        struct Memory {
            std::filesystem::path path;
            int frame;           // frames the script has run, this one included
            std::string status;  // the status bar's text when it shows a GL error, else empty
        };
        std::optional<Memory> memory;
        std::optional<Error> error;  // a value refused at run time: "FILE:LINE: why"
    };
    // Runs the next command (or counts down a wait) against the editor.
    Step step(ui::Editor& editor);

private:
    struct Line {
        int number;
        std::vector<std::string> words;
    };
    Status check(const Line& line) const;  // the error says why, without the file and line

    std::filesystem::path path_;
    std::vector<Line> lines_;
    std::size_t next_ = 0;
    int wait_ = 0;
    int frame_ = 0;
};

// Appends the `memory` line (and a "gl-error: ..." line for each of gl_errors and for a GL error
// in the status bar) to memory.path. Called after glFinish: llvmpipe frees the scenes it queued
// once they are drawn, so what is measured is the editor's own memory (tests/renderer/gl/test_soak.cpp).
// The error says that the file could not be written.
Status append_memory_sample(const EditorScript::Step::Memory& memory,
                            const std::vector<std::string>& gl_errors);

}  // namespace phonglab

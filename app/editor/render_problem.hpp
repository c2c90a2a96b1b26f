// A GL failure of the editor's preview (a program that does not build, a framebuffer or texture
// GL refuses): the whole message (for a shader, the driver's log with the generated source lines)
// on stderr, and one line of it in the status bar, once per distinct message.
#pragma once

#include "ui/editor.hpp"

#include <string>

namespace phonglab {

class RenderProblem {
public:
    void report(ui::Editor& editor, const std::string& message);
    void clear() { last_.clear(); }  // a draw succeeded: the next failure is reported again

private:
    std::string last_;
};

}  // namespace phonglab

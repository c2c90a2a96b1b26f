#include "app/editor/render_problem.hpp"

#include <iostream>
#include <sstream>

namespace phonglab {
namespace {

// The first line, and for a driver's log its first error (without the stage's name).
std::string gist(const std::string& message) {
    std::istringstream in(message);
    std::string out, line;
    std::getline(in, out);
    while (std::getline(in, line)) {
        if (line.find("error") == std::string::npos) continue;
        const std::size_t named = line.find(": ");
        out += ": " + (named == std::string::npos ? line : line.substr(named + 2));
        break;
    }
    return out;
}

}  // namespace

void RenderProblem::report(ui::Editor& editor, const std::string& message) {
    if (message == last_) return;
    last_ = message;
    std::cerr << "phonglab edit: " << message << '\n';
    editor.failed(gist(message) +
                  " (the preview keeps its last picture; the whole message is on stderr)");
}

}  // namespace phonglab

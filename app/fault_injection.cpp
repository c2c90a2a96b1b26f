#include "app/fault_injection.hpp"

#include "renderer/gl/renderer_seams.hpp"

#include <cstdlib>
#include <string>

namespace phonglab {

void inject_faults_from_environment(gl::PhongRenderer& renderer) {
    const char* text = std::getenv("PHONGLAB_BREAK_SHADER");
    if (!text || !*text) return;
    gl::RendererSeams seams(renderer);
    seams.set_source_hook([needle = std::string(text)](std::string& source, const std::string& stage) {
        if (!stage.ends_with(".frag") || source.find(needle) == std::string::npos) return;
        // After the last #define line: the variant's own lines, before the shared library.
        std::size_t at = source.find('\n');  // after #version
        for (std::size_t next = at; (next = source.find("\n#define ", at)) != std::string::npos && next == at;) {
            at = source.find('\n', next + 1);
        }
        source.insert(at + 1, "float phonglab_injected_fault = not_declared_on_purpose;  // PHONGLAB_BREAK_SHADER\n");
    });
}

}  // namespace phonglab

#include "renderer/gl/program_cache.hpp"

#include "renderer/gl/debug.hpp"
#include "renderer/gl/phong_renderer.hpp"
#include "renderer/gl/shader.hpp"

#include "phonglab_shaders.hpp"

#include <algorithm>

namespace phonglab::gl {

namespace {

// The variant's source of one stage: version, defines, the shared code, the stage's file.
std::string assemble(const std::string& defines, std::string_view stage) {
    return "#version 330 core\n" + defines + shader_library() + "\n" + std::string(stage);
}

}  // namespace

const Program& ProgramCache::get(const ShaderFeatures& features, const std::string& folded) {
    const std::string defines = shader_defines(features) + folded;
    // Least recently used last out: the one found moves to the back of the order.
    if (auto it = programs_.find(defines); it != programs_.end()) {
        order_.erase(std::find(order_.begin(), order_.end(), defines));
        order_.push_back(defines);
        return it->second;
    }
    // A variant that failed once fails again the same way: its error, without a recompile.
    if (auto it = failed_.find(defines); it != failed_.end()) throw ShaderError(it->second);
    const std::string name =
        "phong[" + describe(features) + (folded.empty() ? "" : ", folded") + "]";
    std::string vertex_source = assemble(defines + "#define STAGE_VERTEX\n", phonglab_shaders::phong_vert);
    std::string fragment_source = assemble(defines + "#define STAGE_FRAGMENT\n", phonglab_shaders::phong_frag);
    if (source_hook_) {
        source_hook_(vertex_source, name + ".vert");
        source_hook_(fragment_source, name + ".frag");
    }
    Program program;
    try {
        const Shader vertex = compile_shader(GL_VERTEX_SHADER, vertex_source, name + ".vert");
        const Shader fragment = compile_shader(GL_FRAGMENT_SHADER, fragment_source, name + ".frag");
        program = link_program(vertex, fragment, name);
    } catch (const ShaderError& e) {
        // Only what the compiler or linker said is remembered: a GL error left over from some
        // other call (below) must not mark a good variant as failed for good.
        if (failed_.size() >= kMaxPrograms) failed_.erase(failed_.begin());
        failed_.emplace(defines, e.what());
        throw;
    }
    check_errors("PhongRenderer: building the program");
    ++compiled_;
    while (programs_.size() >= kMaxPrograms) drop(order_.front());
    order_.push_back(defines);
    return programs_.emplace(defines, std::move(program)).first->second;
}

Program ProgramCache::take(const std::string& defines) {
    Program program = std::move(programs_.at(defines));
    drop(defines);
    return program;
}

void ProgramCache::put(const std::string& defines, Program program) {
    order_.push_back(defines);
    programs_.emplace(defines, std::move(program));
}

void ProgramCache::set_source_hook(SourceHook hook) {
    source_hook_ = std::move(hook);
    failed_.clear();  // what failed may have failed because of the hook
    // The programs built so far (the default scene's, from the constructor) were built without
    // it: drop them, so that every program drawn from now on is the hook's.
    programs_.clear();
    order_.clear();
}

void ProgramCache::defer(const ShaderFeatures& features) {
    if (!failed_.contains(shader_defines(features))) pending_ = features;
}

void ProgramCache::build_pending() {
    if (!pending_) return;
    const ShaderFeatures features = *pending_;
    pending_.reset();  // built or failed, it is not pending any more
    get(features);
}

void ProgramCache::drop(std::string defines) {
    programs_.erase(defines);
    order_.erase(std::remove(order_.begin(), order_.end(), defines), order_.end());
    if (on_drop_) on_drop_(defines);
}

}  // namespace phonglab::gl

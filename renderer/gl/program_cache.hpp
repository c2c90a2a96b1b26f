// The phong programs of PhongRenderer, by feature set: built on first use and kept (the least
// recently used dropped first), a failed build remembered with its error, the source hook that
// edits every stage compiled (fault injection), and deferral (a feature set left for an idle
// moment, drawn meanwhile by the generic program).
#pragma once

#include "renderer/gl/handles.hpp"
#include "renderer/shader_features.hpp"

#include <cstddef>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace phonglab::gl {

class ProgramCache {
public:
    static constexpr std::size_t kMaxPrograms = 24;
    // Edits the source of one stage ("phong[...].vert" or ".frag") before it is compiled.
    using SourceHook = std::function<void(std::string& source, const std::string& stage_name)>;
    // Told the #define lines of each program that leaves the cache (dropped or taken out).
    using DropListener = std::function<void(const std::string& defines)>;

    explicit ProgramCache(DropListener on_drop = {}) : on_drop_(std::move(on_drop)) {}

    // The program of `features` (and `folded`, the folded_scene_defines() of a scene or empty),
    // built on first use; the one found becomes the most recently used. A build that does not
    // compile or link throws ShaderError and is remembered: asking again throws the same error.
    const Program& get(const ShaderFeatures& features, const std::string& folded = {});
    bool holds(const std::string& defines) const { return programs_.contains(defines); }
    bool has_failed(const std::string& defines) const { return failed_.contains(defines); }
    void forget_failure(const std::string& defines) { failed_.erase(defines); }

    // Takes a held program out of the cache, and puts one in as the most recently used (without
    // dropping any): the speed check holds its builds outside while it measures them.
    Program take(const std::string& defines);
    void put(const std::string& defines, Program program);

    // Drops every program held and every failure remembered: what is built from now on is
    // built with `hook` (empty: none).
    void set_source_hook(SourceHook hook);

    int compiled() const { return compiled_; }
    std::size_t held() const { return programs_.size(); }

    // Deferral: with it on, a feature set without a program waits in pending() until
    // build_pending(). The flag alone: PhongRenderer builds the fallback when it is switched on.
    void set_deferring(bool defer) { defer_ = defer; }
    bool deferring() const { return defer_; }
    // Leaves `features` for build_pending(), unless its build has failed before.
    void defer(const ShaderFeatures& features);
    bool has_pending() const { return pending_.has_value(); }
    // Builds the pending feature set's program; it is not pending after, built or failed.
    void build_pending();

private:
    void drop(std::string defines);  // a copy: it may name an element of order_

    std::map<std::string, Program> programs_;    // by their #define lines
    std::vector<std::string> order_;             // their keys, least recently used first
    std::map<std::string, std::string> failed_;  // #define lines -> the error they gave
    SourceHook source_hook_;
    DropListener on_drop_;
    int compiled_ = 0;
    bool defer_ = false;
    std::optional<ShaderFeatures> pending_;
};

}  // namespace phonglab::gl

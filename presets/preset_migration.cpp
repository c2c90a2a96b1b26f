#include "presets/preset_migration.hpp"

#include "presets/json_position_index.hpp"
#include "presets/preset_io.hpp"

#include <array>

namespace phonglab::detail {
namespace {

using nlohmann::json;

bool has_prefix(const std::string& pointer, const std::string& prefix) {
    if (prefix.empty()) return true;
    if (pointer.compare(0, prefix.size(), prefix) != 0) return false;
    return pointer.size() == prefix.size() || pointer[prefix.size()] == '/';
}

// Index v of the table is the step from version v to v + 1.
constexpr std::array<MigrationStep, kPresetVersion> kSteps{
    migrate_v0_to_v1,
};

}  // namespace

void PointerMap::add(std::string now, std::string then) {
    rules_.emplace_back(std::move(now), std::move(then));
}

std::string PointerMap::before(const std::string& pointer) const {
    const std::pair<std::string, std::string>* best = nullptr;
    for (const auto& rule : rules_) {
        if (has_prefix(pointer, rule.first) && (!best || rule.first.size() > best->first.size())) {
            best = &rule;
        }
    }
    if (!best) return pointer;
    return best->second + pointer.substr(best->first.size());
}

std::string MigrationLog::in_file(const std::string& pointer) const {
    std::string p = pointer;
    for (auto it = steps.rbegin(); it != steps.rend(); ++it) p = it->before(p);
    return p;
}

MigrationResult migrate_v0_to_v1(const json& doc, PointerMap& map,
                                 std::vector<std::string>& ignored) {
    static constexpr std::array<std::pair<const char*, const char*>, 5> kMaterial{{
        {"ka", "ambient"},
        {"kd", "diffuse"},
        {"ks", "specular"},
        {"ke", "emissive"},
        {"ns", "shininess"},
    }};
    json material = json::object();
    for (const auto& [old_key, new_key] : kMaterial) {
        const auto it = doc.find(old_key);
        if (it == doc.end()) {
            return MigrationFailure{"", std::string("missing required key \"") + old_key +
                                            "\" (version 0 layout)"};
        }
        material[new_key] = *it;
        map.add(std::string("/material/") + new_key, std::string("/") + old_key);
    }
    json out = json::object();
    out["format"] = "phonglab.preset";
    out["version"] = 1;
    out["material"] = std::move(material);
    map.add("/format", doc.contains("format") ? "/format" : "");
    map.add("/version", "/version");
    map.add("/material", "");
    if (const auto it = doc.find("light_dir"); it != doc.end()) {
        out["light"] = json{{"direction", *it}};
        map.add("/light", "");
        map.add("/light/direction", "/light_dir");
    }
    for (const auto& item : doc.items()) {
        const std::string& key = item.key();
        bool known = key == "version" || key == "format" || key == "light_dir";
        for (const auto& entry : kMaterial) known = known || key == entry.first;
        if (!known) ignored.push_back("/" + escape_pointer_segment(key));
    }
    return out;
}

MigrationResult migrate(json doc, int from_version, MigrationLog& log) {
    log.from_version = from_version;
    for (int version = from_version; version < kPresetVersion; ++version) {
        PointerMap map;
        std::vector<std::string> ignored;
        MigrationResult step = kSteps[static_cast<std::size_t>(version)](doc, map, ignored);
        if (!step.ok()) {
            MigrationFailure failure = step.error();
            failure.pointer = log.in_file(failure.pointer);
            return failure;
        }
        doc = std::move(step).value();
        for (const std::string& pointer : ignored) log.ignored.push_back(log.in_file(pointer));
        log.steps.push_back(std::move(map));
    }
    return doc;
}

}  // namespace phonglab::detail

// Older preset layouts, brought up to the current one a version at a time. Internal to
// phonglab_presets (and its tests); see README "Preset format" for what each version was.
#pragma once

#include "core/support/result.hpp"

#include <nlohmann/json.hpp>

#include <string>
#include <utility>
#include <vector>

namespace phonglab::detail {

// Where a value of a migrated document was in the document before the step: rules "pointer
// prefix now" -> "pointer prefix then", longest prefix wins, whole segments only.
class PointerMap {
public:
    void add(std::string now, std::string then);
    std::string before(const std::string& pointer) const;

private:
    std::vector<std::pair<std::string, std::string>> rules_;
};

// What a step could not carry over or found wrong. Pointers are in the step's input document.
struct MigrationFailure {
    std::string pointer;
    std::string why;
};

struct MigrationLog {
    int from_version = 0;
    std::vector<PointerMap> steps;       // one per step applied, oldest first
    std::vector<std::string> ignored;    // pointers (in the file) of keys left behind, in order

    // The pointer in the file of a pointer in the migrated document.
    std::string in_file(const std::string& pointer) const;
};

// One step, version N to N + 1. `doc` is an object of version N; keys the step does not know go
// to `ignored` (pointers in `doc`). Fails with a MigrationFailure.
using MigrationResult = Result<nlohmann::json, MigrationFailure>;
using MigrationStep = MigrationResult (*)(const nlohmann::json& doc, PointerMap& map,
                                          std::vector<std::string>& ignored);

// Version 0, the pre-release layout: a flat object, no "format",
//   {"version": 0, "ka": [r,g,b], "kd": [...], "ks": [...], "ke": [...], "ns": 51.2,
//    "light_dir": [x,y,z]}          (light_dir optional)
// to version 1: ka/kd/ks/ke/ns -> /material/ambient, diffuse, specular, emissive, shininess;
// light_dir -> /light/direction. Types and ranges are left to the version 1 reader.
MigrationResult migrate_v0_to_v1(const nlohmann::json& doc, PointerMap& map,
                                 std::vector<std::string>& ignored);

// Applies the steps from `from_version` (0 <= from_version <= kPresetVersion) up to
// kPresetVersion, one after the other, and records each step's pointer map in `log`. Fails with
// the first step's MigrationFailure, its pointer already translated to the file's.
MigrationResult migrate(nlohmann::json doc, int from_version, MigrationLog& log);

}  // namespace phonglab::detail

// The scenes `phonglab bench --specialisation` times, shared with the hand-run fixture
// bench/probes/jit_placement_probe.cpp. GL-free.
#pragma once

#include "core/scene/scene.hpp"

#include <vector>

namespace phonglab {

struct BenchScene {
    const char* name;
    Scene scene;
};

// One directional light (the default scene); 1 directional + 4 point + 3 spot lights; the
// default scene with the specular term off. In that order.
std::vector<BenchScene> specialisation_bench_scenes();

}  // namespace phonglab

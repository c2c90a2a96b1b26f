// `phonglab bench --budget`: the accuracy budget's proof. A grid of scenes (sizes, shininess,
// shapes including a non-uniformly scaled sphere, a directional light or a point and two spots,
// two cameras) is drawn in every quality (flat, vertex and fragment at levels 0-7, and the
// exact sphere and the exact teapot) and each picture measured against the analytic truth and timed; then for each
// budget the quality the selector chooses (quality_budget.hpp) is checked against the truth and
// against the oracle: the fastest quality that met the budget, found by brute force.
#pragma once

#include "core/scene/scene.hpp"

#include <string>
#include <vector>

namespace phonglab {

// The grid's "point + 2 spots": a point light above right and two spots from either side.
std::vector<Light> budget_spot_lights();

// `quick`: two small scenes (for the test suite). Exit codes: 0 done, 1 no GL context.
// `only`: just the scenes whose names contain it (empty: all); none matching is a usage error (2).
int run_budget_bench(bool quick, const std::string& only, int frames, bool json);

}  // namespace phonglab

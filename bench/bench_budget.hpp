// `phonglab bench --budget`: the accuracy budget's proof. A grid of scenes (sizes, shininess,
// shapes including a non-uniformly scaled sphere, a directional light or a point and two spots,
// two cameras) is drawn in every quality (flat, vertex and fragment at levels 0-7, and the
// exact sphere) and each picture measured against the analytic truth and timed; then for each
// budget the quality the selector chooses (quality_budget.hpp) is checked against the truth and
// against the oracle: the fastest quality that met the budget, found by brute force.
#pragma once

namespace phonglab {

// `quick`: two small scenes (for the test suite). Exit codes: 0 done, 1 no GL context.
int run_budget_bench(bool quick, int frames, bool json);

}  // namespace phonglab

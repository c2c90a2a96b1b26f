// `phonglab bench --stability`: the specular power in float, naive against stable, measured
// against double at high shininess, on the CPU and on the GPU (through the shading probe).
#pragma once

namespace phonglab {

// Prints the table (or JSON). `points`: inputs per shininess. Exit codes: 0 done, 1 no GL context.
int run_stability_bench(bool json, int points);

}  // namespace phonglab

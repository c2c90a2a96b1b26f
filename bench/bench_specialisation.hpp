// `phonglab bench --specialisation`: frame times of the specialised shaders against the
// generic über-shader, for one directional light, for 1 + 4 point + 3 spot lights, and with the
// specular term off, timed round-robin in one run.
#pragma once

#include <string>

namespace phonglab {

// Exit codes: 0 done, 2 bad size, 1 no GL context.
int run_specialisation_bench(const std::string& size, int frames, bool json);

}  // namespace phonglab

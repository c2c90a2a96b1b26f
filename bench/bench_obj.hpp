// `phonglab bench --obj-materials`: an OBJ of real size in many materials, timed. A file is
// generated (a bumpy grid of N triangles with v, vt and vn, in M materials, each used in two
// runs of rows as exporters write them, and its MTL), then, round-robin in one run:
//   load:  phonglab's load_obj + read_obj_materials against tinyobjloader's LoadObj (with its MTL)
//          of the same file;
//   frame: the mesh drawn in its M materials (a draw range and its uniforms each) against the
//          same mesh in one material;
//   edit:  material values changed between frames: how many times the mesh is uploaded (none).
#pragma once

#include <string>

namespace phonglab {

// Exit codes: 0 done, 2 bad size, 1 no GL context or the file cannot be written or read.
int run_obj_materials_bench(const std::string& size, int frames, int triangles, int materials, bool json);

}  // namespace phonglab

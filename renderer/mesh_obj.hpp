// Triangle meshes from Wavefront OBJ files (parsed by tinyobjloader), in the conventions of
// mesh.hpp: counter-clockwise triangles (as the file winds them), unit normals, and by
// default the shape centred and scaled into the unit sphere.
#pragma once

#include "renderer/mesh.hpp"

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace phonglab {

inline constexpr std::size_t kMaxObjTriangles = 20'000'000;

struct ObjLoadResult {
    std::optional<Mesh> mesh;           // set exactly when the file loaded
    std::string error;                  // empty on success; else "<path>: <what>" or
                                        // "<path>:<line>: <what>"
    std::vector<std::string> warnings;  // each "<path>: <what>" (or "<path>:<line>: <what>")
};

// Loads every face of every object/group in the file into one mesh:
//   - polygons are triangulated (quads along their shorter diagonal, larger polygons by ear
//     clipping), keeping the file's winding;
//   - a corner's normal is the file's (vn) normal when the corner names one, otherwise the
//     smooth normal: the area-weighted average of the face normals of all triangles that use
//     the same position index; a zero/non-finite normal is replaced by the triangle's own
//     normal, or (0, 0, 1) if that is zero too, so no normal is ever NaN;
//   - zero-area triangles are dropped (with a warning);
//   - a corner's texture coordinates are the file's (vt) u and v as written (OBJ's v runs
//     up, as GL's does; a third vt component is ignored), or (0, 0) when it names none;
//   - identical (position index, texture coordinate index, normal) corners become one
//     vertex, so a position whose faces name different vt stays several vertices;
//   - normalize_to_unit_sphere: the bounding box of the used positions is centred at the
//     origin and the mesh scaled so its farthest vertex is at distance 1.
// Materials and colours are ignored. Errors: a missing or unreadable file, not a regular
// file, a parse failure, a position, texture coordinate or normal index out of range, no
// faces, more than max_triangles triangles, non-finite positions or texture coordinates, or
// (when normalising) all vertices at one point.
ObjLoadResult load_obj(const std::filesystem::path& path, bool normalize_to_unit_sphere = true);
ObjLoadResult load_obj(const std::filesystem::path& path, bool normalize_to_unit_sphere,
                       std::size_t max_triangles);

}  // namespace phonglab

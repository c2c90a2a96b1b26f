// Triangle meshes from Wavefront OBJ files (parsed by tinyobjloader), in the conventions of
// mesh.hpp: counter-clockwise triangles (as the file winds them), unit normals, and by
// default the shape centred and scaled into the unit sphere.
#pragma once

#include "renderer/mesh.hpp"

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <filesystem>
#include <optional>
#include <string>
#include <thread>
#include <vector>

namespace phonglab {

inline constexpr std::size_t kMaxObjTriangles = 20'000'000;
// Files larger than this are refused before they are read (a 20-million-triangle OBJ with
// normals and texture coordinates is about 1.5 GB; one of positions and faces about 0.7 GB).
inline constexpr std::uintmax_t kMaxObjFileBytes = std::uintmax_t{2} << 30U;
// A material library (mtllib) larger than this is not read (a warning; materials are ignored).
inline constexpr std::uintmax_t kMaxMtlFileBytes = std::uintmax_t{64} << 20U;

// How far a load has got, 0 to 1 (parsing the file is the first 60%), called every 1-4% or so;
// returning false cancels the load (its result: the error "<path>: cancelled").
using ObjProgress = std::function<bool(double fraction)>;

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
// faces, more than max_triangles triangles (or a file over kMaxObjFileBytes), non-finite positions or texture coordinates, or
// (when normalising) all vertices at one point.
ObjLoadResult load_obj(const std::filesystem::path& path, bool normalize_to_unit_sphere = true);
ObjLoadResult load_obj(const std::filesystem::path& path, bool normalize_to_unit_sphere,
                       std::size_t max_triangles, const ObjProgress& progress = {});

// A load_obj() on a thread of its own, for the editor, which keeps drawing (and showing how far
// the load has got) while a big file loads. Destroying the job cancels the load and waits for
// its thread.
class ObjLoadJob {
public:
    explicit ObjLoadJob(std::filesystem::path path, bool normalize_to_unit_sphere = true,
                        std::size_t max_triangles = kMaxObjTriangles);
    ~ObjLoadJob();
    ObjLoadJob(const ObjLoadJob&) = delete;
    ObjLoadJob& operator=(const ObjLoadJob&) = delete;

    const std::filesystem::path& path() const { return path_; }
    double progress() const { return progress_.load(std::memory_order_relaxed); }  // 0 to 1
    // The result once the load has finished (moved out: the first call after that gets it,
    // later ones nothing); nothing while it runs.
    std::optional<ObjLoadResult> poll();

private:
    std::filesystem::path path_;
    std::atomic<double> progress_{0.0};
    std::atomic<bool> cancel_{false};
    std::atomic<bool> done_{false};
    bool taken_ = false;
    ObjLoadResult result_;
    std::thread thread_;  // last: it starts when everything above exists
};

}  // namespace phonglab

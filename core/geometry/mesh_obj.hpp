// Triangle meshes from Wavefront OBJ files, in the conventions of mesh.hpp: counter-clockwise
// triangles (as the file winds them), unit normals, and by default the shape centred and scaled
// into the unit sphere.
//
// The parser is phonglab's own (mesh_obj.cpp), strict, and reads the statements phonglab uses:
// v, vt, vn, f and usemtl; o, g, s, l and p are passed over, mtllib's files are read (below), anything
// else is ignored with one warning. The file is opened through InputFile (file_read.hpp), so a
// FIFO, device or folder is refused at once and the size limit is checked before a byte is read,
// and streamed (read once, in chunks). Every message that quotes the file's bytes quotes them
// through printable_field (utf8.hpp): escaped, and cut.
#pragma once

#include "core/geometry/mesh.hpp"
#include "core/support/result.hpp"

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
// Real ones are kilobytes; one per material, each a few lines.
inline constexpr std::uintmax_t kMaxMtlFileBytes = std::uintmax_t{64} << 20U;

// How far a load has got, 0 to 1 (parsing the file is the first 60%), called every 1-4% or so;
// returning false cancels the load (its result: the error "<path>: cancelled").
using ObjProgress = std::function<bool(double fraction)>;

// A material library an OBJ's mtllib names, as read: its text, which the core does not parse
// (presets/obj_materials.hpp reads its materials).
struct MaterialLibrary {
    std::string name;             // as the mtllib statement gives it
    std::filesystem::path path;   // where it was read: from the OBJ file's folder when relative
    std::size_t line = 0;         // the OBJ's line that names it
    std::string text;
};

// The mesh, or why the file did not load, and beside it the warnings, which a file that fails
// may have given too (an mtllib that cannot be read, before a face index out of range).
struct ObjLoadResult {
    Result<Mesh> mesh;                  // the error: "<path>: <what>" or "<path>:<line>: <what>"
    std::vector<std::string> warnings;  // each "<path>: <what>" (or "<path>:<line>: <what>")
    std::vector<MaterialLibrary> libraries;  // those read, in the order the file names them
};

// Loads every face of every object/group in the file into one mesh:
//   - numbers are read strictly: a v is x y z (or x y z w, or x y z r g b; w and colours are
//     ignored), a vt u [v [w]], a vn x y z, each a finite float; an f corner is v, v/vt, v//vn
//     or v/vt/vn, each a non-zero index (negative: counted back from the last element read);
//     anything else is an error naming the line ("model.obj:12: v: \"abc\" is not a number");
//   - polygons are triangulated keeping the file's winding: a quad along its shorter diagonal
//     (as tinyobjloader, which phonglab used before, split them), a larger polygon by a fan when
//     it is convex, or convex but for float rounding, in its plane (Newell's normal), else by ear
//     clipping (near O(N log N): a k-d tree over the reflex corners). A polygon that crosses or
//     folds onto itself, where no ear is left, is finished as a fan, with a warning naming its
//     line; a face of fewer than 3 corners is dropped with a warning;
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
//   - usemtl: each material's triangles are written together, in the order the materials first
//     appear (the file's order within each), as Mesh::groups (named as written, trimmed; a name
//     that is not UTF-8 read as Windows-1252, as presets/mtl_reader.hpp reads newmtl names);
//     faces before the first usemtl are the group "". Without usemtl: no groups, the file's order.
// Each mtllib file is opened as the OBJ file is (through InputFile: a regular file of at most
// kMaxMtlFileBytes; a relative name from the OBJ file's folder; at most 16 of them) and its text
// returned in `libraries`, unparsed; one that cannot be read is a warning
// ("model.obj:3: mtllib x.mtl: no such file; materials ignored"), never an error.
// Errors: a missing or unreadable file, not a regular file, a file over kMaxObjFileBytes, a
// malformed statement or number, a position, texture coordinate or normal index out of range,
// no faces, more than max_triangles triangles, or (when normalising) all vertices at one point.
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
    std::optional<ObjLoadResult> result_;  // set by the thread when it is done
    std::thread thread_;  // last: it starts when everything above exists
};

}  // namespace phonglab

// Self-describing screenshots: every PNG that `phonglab render` or the editor writes carries,
// in PNG text chunks, everything needed to make it again:
//   "phonglab.preset": the scene as a canonical preset (presets/preset_io.hpp), every block;
//   "phonglab.render": what a preset does not hold, as JSON: the image size, the model's
//                      rotation and translation, the camera target, the term switches, whether
//                      the tessellation level is automatic, the OBJ
//                      file drawn instead of the shape (if any) and its materials as they were
//                      drawn (Scene::mesh_materials, when it has its own), and the GL renderer,
//                      version and backend and phonglab version it was made with (informative
//                      only).
// `phonglab render SHOT.png` and `phonglab edit SHOT.png` read them back.
#pragma once

#include "presets/preset_io.hpp"
#include "core/imaging/png_io.hpp"

#include <cstddef>
#include <filesystem>
#include <string>

namespace phonglab {

inline constexpr const char* kShotPresetKey = "phonglab.preset";
inline constexpr const char* kShotRenderKey = "phonglab.render";
// A screenshot of an OBJ drawn in its own materials holds them in phonglab.render "materials"
// (what the editor had, edits included): at most this many, names of at most this many bytes.
inline constexpr std::size_t kMaxShotMaterials = 65536;
inline constexpr std::size_t kMaxShotMaterialName = 4096;

struct ShotSettings {
    int width = 0, height = 0;
    std::string obj;  // empty: the scene's shape
    std::string gl_renderer, gl_version;
    // How the context was made: "osmesa", "egl-surfaceless", "egl-device N" headless, "window"
    // in the editor (renderer/headless/headless_context.hpp).
    std::string gl_backend;
};

PngText shot_text(const std::string& name, const Scene& scene, const ShotSettings& settings);

// Reads a preset file or a phonglab PNG (recognised by its signature, read through InputFile:
// a FIFO or a device is refused at once, in load_preset()'s words). For a PNG, `settings` (when
// given, and only on success) receives its size, OBJ and GL strings. Errors name the file:
//   "not a phonglab screenshot (no "phonglab.preset" text chunk)": a PNG with neither chunk;
//   "damaged screenshot metadata: ...": a text chunk libpng dropped (a CRC error, compressed
//     text inflating past kMaxPngTextBytes, more than kMaxPngTextChunks chunks), or only one
//     of phonglab's two chunks;
//   "<file> [phonglab.render]: <pointer>: ...": a field of phonglab.render missing or bad. The
//     size (1 to kMaxImageSide a side), model, camera, terms and OBJ are required, as every
//     screenshot has them; the quality switches may be missing (the preset's then stand); a
//     key this version does not know is a warning in the preset's `warnings`.
// A text chunk over kMaxPngTextChunkBytes is refused unread (core/imaging/png_io.hpp).
PresetResult load_scene_file(const std::filesystem::path& path, const Scene& base = Scene{},
                             ShotSettings* settings = nullptr);

}  // namespace phonglab

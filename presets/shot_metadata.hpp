// Self-describing screenshots: every PNG that `phonglab render` or the editor writes carries,
// in PNG text chunks, everything needed to make it again:
//   "phonglab.preset": the scene as a canonical preset (presets/preset_io.hpp), every block;
//   "phonglab.render": what a preset does not hold, as JSON: the image size, the model's
//                      rotation and translation, the camera target, the term switches, whether
//                      the tessellation level is automatic, the OBJ
//                      file drawn instead of the shape (if any), and the GL renderer and
//                      version and phonglab version it was made with (informative only).
// `phonglab render SHOT.png` and `phonglab edit SHOT.png` read them back.
#pragma once

#include "presets/preset_io.hpp"
#include "renderer/png_io.hpp"

#include <filesystem>
#include <string>

namespace phonglab {

inline constexpr const char* kShotPresetKey = "phonglab.preset";
inline constexpr const char* kShotRenderKey = "phonglab.render";

struct ShotSettings {
    int width = 0, height = 0;
    std::string obj;  // empty: the scene's shape
    std::string gl_renderer, gl_version;
};

PngText shot_text(const std::string& name, const Scene& scene, const ShotSettings& settings);

// Reads a preset file or a phonglab PNG (recognised by its signature). For a PNG, `settings`
// (when given) receives its size, OBJ and GL strings. Errors name the file; a PNG without
// phonglab's chunks is an error ("not a phonglab screenshot").
PresetResult load_scene_file(const std::filesystem::path& path, const Scene& base = Scene{},
                             ShotSettings* settings = nullptr);

}  // namespace phonglab

// The accuracy budget's choice for rect lights: among the exact integrals, the representative
// point and the grids, the cheapest whose error the model itself measures within the budget.
//
// How it measures: at 128 points of the visible half of the unit sphere around the model's
// centre (every shape and OBJ is drawn within it) and 64 more in a 20-degree cap around each rect
// light's highlight, the picture's value (the output mapping included, in 8-bit levels) of every
// mode is compared with the exact one's, all with renderer/shaders/phong_model.glsl in double. The cost order is the one `phonglab bench
// --rect` measured (llvmpipe, 256²): grid n costs about 1.5 + 0.13 n² ms, the point 13 ms, the
// exact mode 13 + 0.17 sh ms for integer sh up to 128 and about 22 ms otherwise. The exact mode (within 1 level of the truth) is the fallback. The
// light gets half the budget: the shape's error (quality_budget.hpp) adds to it.
#pragma once

#include "core/scene/quality_budget.hpp"
#include "core/scene/scene.hpp"

#include <string>

namespace phonglab {

struct RectChoice {
    RectMode mode = RectMode::Exact;
    int grid = 1;
    double measured_error = 0.0;  // the probe's largest difference from exact, levels
};

// The choice for `scene` (which has a budget, Quality::max_error > 0, and a rect light): the
// cheapest mode measured within half the budget.
RectChoice choose_rect_mode(const Scene& scene);
// The largest difference in 8-bit levels between `mode` (grid n) and the exact integrals over
// the probe's points.
double rect_mode_error(const Scene& scene, RectMode mode, int grid);

// The scene as drawn (core's drawn_scene), and with a budget and a rect light its rect mode as
// choose_rect_mode says: what both renderers and the editor's Stats draw.
Scene drawn_scene_with_rect_lights(const Scene& scene, int width, int height, const CustomMesh* custom);

}  // namespace phonglab

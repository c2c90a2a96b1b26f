#include "core/geometry/mesh_teapot.hpp"

#include "core/geometry/mesh_building.hpp"

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <utility>
#include <vector>

namespace phonglab {

namespace {

constexpr int kTeapotPointCount = 306;

// Martin Newell's teapot (1975), the 32-patch / 306-point dataset as published by Frank Crow
// ("The Origins of the Teapot", IEEE Computer Graphics and Applications 7(1), 1987) and
// distributed in Steve Baker's "teaset" files. Indices are zero-based here (the published
// table counts from 1). Patch k's control point (row r, column c) is
// kPoints[kPatches[k][4 * r + c]]; the data is z-up, spout towards +x. Points 204, 205, 215
// and 222 (three of them 0.002 off the lid's apex) are part of the table but unused.
constexpr std::array<std::array<std::uint16_t, 16>, kTeapotPatchCount> kPatches = {{
    // rim
    {{  0,   1,   2,   3,   4,   5,   6,   7,   8,   9,  10,  11,  12,  13,  14,  15}},
    {{  3,  16,  17,  18,   7,  19,  20,  21,  11,  22,  23,  24,  15,  25,  26,  27}},
    {{ 18,  28,  29,  30,  21,  31,  32,  33,  24,  34,  35,  36,  27,  37,  38,  39}},
    {{ 30,  40,  41,   0,  33,  42,  43,   4,  36,  44,  45,   8,  39,  46,  47,  12}},
    // upper body
    {{ 12,  13,  14,  15,  48,  49,  50,  51,  52,  53,  54,  55,  56,  57,  58,  59}},
    {{ 15,  25,  26,  27,  51,  60,  61,  62,  55,  63,  64,  65,  59,  66,  67,  68}},
    {{ 27,  37,  38,  39,  62,  69,  70,  71,  65,  72,  73,  74,  68,  75,  76,  77}},
    {{ 39,  46,  47,  12,  71,  78,  79,  48,  74,  80,  81,  52,  77,  82,  83,  56}},
    // lower body
    {{ 56,  57,  58,  59,  84,  85,  86,  87,  88,  89,  90,  91,  92,  93,  94,  95}},
    {{ 59,  66,  67,  68,  87,  96,  97,  98,  91,  99, 100, 101,  95, 102, 103, 104}},
    {{ 68,  75,  76,  77,  98, 105, 106, 107, 101, 108, 109, 110, 104, 111, 112, 113}},
    {{ 77,  82,  83,  56, 107, 114, 115,  84, 110, 116, 117,  88, 113, 118, 119,  92}},
    // handle
    {{120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 134, 135}},
    {{123, 136, 137, 120, 127, 138, 139, 124, 131, 140, 141, 128, 135, 142, 143, 132}},
    {{132, 133, 134, 135, 144, 145, 146, 147, 148, 149, 150, 151,  68, 152, 153, 154}},
    {{135, 142, 143, 132, 147, 155, 156, 144, 151, 157, 158, 148, 154, 159, 160,  68}},
    // spout
    {{161, 162, 163, 164, 165, 166, 167, 168, 169, 170, 171, 172, 173, 174, 175, 176}},
    {{164, 177, 178, 161, 168, 179, 180, 165, 172, 181, 182, 169, 176, 183, 184, 173}},
    {{173, 174, 175, 176, 185, 186, 187, 188, 189, 190, 191, 192, 193, 194, 195, 196}},
    {{176, 183, 184, 173, 188, 197, 198, 185, 192, 199, 200, 189, 196, 201, 202, 193}},
    // lid knob
    {{203, 203, 203, 203, 206, 207, 208, 209, 210, 210, 210, 210, 211, 212, 213, 214}},
    {{203, 203, 203, 203, 209, 216, 217, 218, 210, 210, 210, 210, 214, 219, 220, 221}},
    {{203, 203, 203, 203, 218, 223, 224, 225, 210, 210, 210, 210, 221, 226, 227, 228}},
    {{203, 203, 203, 203, 225, 229, 230, 206, 210, 210, 210, 210, 228, 231, 232, 211}},
    // lid
    {{211, 212, 213, 214, 233, 234, 235, 236, 237, 238, 239, 240, 241, 242, 243, 244}},
    {{214, 219, 220, 221, 236, 245, 246, 247, 240, 248, 249, 250, 244, 251, 252, 253}},
    {{221, 226, 227, 228, 247, 254, 255, 256, 250, 257, 258, 259, 253, 260, 261, 262}},
    {{228, 231, 232, 211, 256, 263, 264, 233, 259, 265, 266, 237, 262, 267, 268, 241}},
    // bottom
    {{269, 269, 269, 269, 278, 279, 280, 281, 274, 275, 276, 277, 270, 271, 272, 273}},
    {{269, 269, 269, 269, 281, 288, 289, 290, 277, 285, 286, 287, 273, 282, 283, 284}},
    {{269, 269, 269, 269, 290, 297, 298, 299, 287, 294, 295, 296, 284, 291, 292, 293}},
    {{269, 269, 269, 269, 299, 304, 305, 278, 296, 302, 303, 274, 293, 300, 301, 270}},
}};

constexpr std::array<std::array<double, 3>, kTeapotPointCount> kPoints = {{
    {1.4, 0, 2.4}, {1.4, -0.784, 2.4}, {0.784, -1.4, 2.4},  // 0
    {0, -1.4, 2.4}, {1.3375, 0, 2.53125}, {1.3375, -0.749, 2.53125},  // 3
    {0.749, -1.3375, 2.53125}, {0, -1.3375, 2.53125}, {1.4375, 0, 2.53125},  // 6
    {1.4375, -0.805, 2.53125}, {0.805, -1.4375, 2.53125}, {0, -1.4375, 2.53125},  // 9
    {1.5, 0, 2.4}, {1.5, -0.84, 2.4}, {0.84, -1.5, 2.4},  // 12
    {0, -1.5, 2.4}, {-0.784, -1.4, 2.4}, {-1.4, -0.784, 2.4},  // 15
    {-1.4, 0, 2.4}, {-0.749, -1.3375, 2.53125}, {-1.3375, -0.749, 2.53125},  // 18
    {-1.3375, 0, 2.53125}, {-0.805, -1.4375, 2.53125}, {-1.4375, -0.805, 2.53125},  // 21
    {-1.4375, 0, 2.53125}, {-0.84, -1.5, 2.4}, {-1.5, -0.84, 2.4},  // 24
    {-1.5, 0, 2.4}, {-1.4, 0.784, 2.4}, {-0.784, 1.4, 2.4},  // 27
    {0, 1.4, 2.4}, {-1.3375, 0.749, 2.53125}, {-0.749, 1.3375, 2.53125},  // 30
    {0, 1.3375, 2.53125}, {-1.4375, 0.805, 2.53125}, {-0.805, 1.4375, 2.53125},  // 33
    {0, 1.4375, 2.53125}, {-1.5, 0.84, 2.4}, {-0.84, 1.5, 2.4},  // 36
    {0, 1.5, 2.4}, {0.784, 1.4, 2.4}, {1.4, 0.784, 2.4},  // 39
    {0.749, 1.3375, 2.53125}, {1.3375, 0.749, 2.53125}, {0.805, 1.4375, 2.53125},  // 42
    {1.4375, 0.805, 2.53125}, {0.84, 1.5, 2.4}, {1.5, 0.84, 2.4},  // 45
    {1.75, 0, 1.875}, {1.75, -0.98, 1.875}, {0.98, -1.75, 1.875},  // 48
    {0, -1.75, 1.875}, {2, 0, 1.35}, {2, -1.12, 1.35},  // 51
    {1.12, -2, 1.35}, {0, -2, 1.35}, {2, 0, 0.9},  // 54
    {2, -1.12, 0.9}, {1.12, -2, 0.9}, {0, -2, 0.9},  // 57
    {-0.98, -1.75, 1.875}, {-1.75, -0.98, 1.875}, {-1.75, 0, 1.875},  // 60
    {-1.12, -2, 1.35}, {-2, -1.12, 1.35}, {-2, 0, 1.35},  // 63
    {-1.12, -2, 0.9}, {-2, -1.12, 0.9}, {-2, 0, 0.9},  // 66
    {-1.75, 0.98, 1.875}, {-0.98, 1.75, 1.875}, {0, 1.75, 1.875},  // 69
    {-2, 1.12, 1.35}, {-1.12, 2, 1.35}, {0, 2, 1.35},  // 72
    {-2, 1.12, 0.9}, {-1.12, 2, 0.9}, {0, 2, 0.9},  // 75
    {0.98, 1.75, 1.875}, {1.75, 0.98, 1.875}, {1.12, 2, 1.35},  // 78
    {2, 1.12, 1.35}, {1.12, 2, 0.9}, {2, 1.12, 0.9},  // 81
    {2, 0, 0.45}, {2, -1.12, 0.45}, {1.12, -2, 0.45},  // 84
    {0, -2, 0.45}, {1.5, 0, 0.225}, {1.5, -0.84, 0.225},  // 87
    {0.84, -1.5, 0.225}, {0, -1.5, 0.225}, {1.5, 0, 0.15},  // 90
    {1.5, -0.84, 0.15}, {0.84, -1.5, 0.15}, {0, -1.5, 0.15},  // 93
    {-1.12, -2, 0.45}, {-2, -1.12, 0.45}, {-2, 0, 0.45},  // 96
    {-0.84, -1.5, 0.225}, {-1.5, -0.84, 0.225}, {-1.5, 0, 0.225},  // 99
    {-0.84, -1.5, 0.15}, {-1.5, -0.84, 0.15}, {-1.5, 0, 0.15},  // 102
    {-2, 1.12, 0.45}, {-1.12, 2, 0.45}, {0, 2, 0.45},  // 105
    {-1.5, 0.84, 0.225}, {-0.84, 1.5, 0.225}, {0, 1.5, 0.225},  // 108
    {-1.5, 0.84, 0.15}, {-0.84, 1.5, 0.15}, {0, 1.5, 0.15},  // 111
    {1.12, 2, 0.45}, {2, 1.12, 0.45}, {0.84, 1.5, 0.225},  // 114
    {1.5, 0.84, 0.225}, {0.84, 1.5, 0.15}, {1.5, 0.84, 0.15},  // 117
    {-1.6, 0, 2.025}, {-1.6, -0.3, 2.025}, {-1.5, -0.3, 2.25},  // 120
    {-1.5, 0, 2.25}, {-2.3, 0, 2.025}, {-2.3, -0.3, 2.025},  // 123
    {-2.5, -0.3, 2.25}, {-2.5, 0, 2.25}, {-2.7, 0, 2.025},  // 126
    {-2.7, -0.3, 2.025}, {-3, -0.3, 2.25}, {-3, 0, 2.25},  // 129
    {-2.7, 0, 1.8}, {-2.7, -0.3, 1.8}, {-3, -0.3, 1.8},  // 132
    {-3, 0, 1.8}, {-1.5, 0.3, 2.25}, {-1.6, 0.3, 2.025},  // 135
    {-2.5, 0.3, 2.25}, {-2.3, 0.3, 2.025}, {-3, 0.3, 2.25},  // 138
    {-2.7, 0.3, 2.025}, {-3, 0.3, 1.8}, {-2.7, 0.3, 1.8},  // 141
    {-2.7, 0, 1.575}, {-2.7, -0.3, 1.575}, {-3, -0.3, 1.35},  // 144
    {-3, 0, 1.35}, {-2.5, 0, 1.125}, {-2.5, -0.3, 1.125},  // 147
    {-2.65, -0.3, 0.9375}, {-2.65, 0, 0.9375}, {-2, -0.3, 0.9},  // 150
    {-1.9, -0.3, 0.6}, {-1.9, 0, 0.6}, {-3, 0.3, 1.35},  // 153
    {-2.7, 0.3, 1.575}, {-2.65, 0.3, 0.9375}, {-2.5, 0.3, 1.125},  // 156
    {-1.9, 0.3, 0.6}, {-2, 0.3, 0.9}, {1.7, 0, 1.425},  // 159
    {1.7, -0.66, 1.425}, {1.7, -0.66, 0.6}, {1.7, 0, 0.6},  // 162
    {2.6, 0, 1.425}, {2.6, -0.66, 1.425}, {3.1, -0.66, 0.825},  // 165
    {3.1, 0, 0.825}, {2.3, 0, 2.1}, {2.3, -0.25, 2.1},  // 168
    {2.4, -0.25, 2.025}, {2.4, 0, 2.025}, {2.7, 0, 2.4},  // 171
    {2.7, -0.25, 2.4}, {3.3, -0.25, 2.4}, {3.3, 0, 2.4},  // 174
    {1.7, 0.66, 0.6}, {1.7, 0.66, 1.425}, {3.1, 0.66, 0.825},  // 177
    {2.6, 0.66, 1.425}, {2.4, 0.25, 2.025}, {2.3, 0.25, 2.1},  // 180
    {3.3, 0.25, 2.4}, {2.7, 0.25, 2.4}, {2.8, 0, 2.475},  // 183
    {2.8, -0.25, 2.475}, {3.525, -0.25, 2.49375}, {3.525, 0, 2.49375},  // 186
    {2.9, 0, 2.475}, {2.9, -0.15, 2.475}, {3.45, -0.15, 2.5125},  // 189
    {3.45, 0, 2.5125}, {2.8, 0, 2.4}, {2.8, -0.15, 2.4},  // 192
    {3.2, -0.15, 2.4}, {3.2, 0, 2.4}, {3.525, 0.25, 2.49375},  // 195
    {2.8, 0.25, 2.475}, {3.45, 0.15, 2.5125}, {2.9, 0.15, 2.475},  // 198
    {3.2, 0.15, 2.4}, {2.8, 0.15, 2.4}, {0, 0, 3.15},  // 201
    {0, -0.002, 3.15}, {0.002, 0, 3.15}, {0.8, 0, 3.15},  // 204
    {0.8, -0.45, 3.15}, {0.45, -0.8, 3.15}, {0, -0.8, 3.15},  // 207
    {0, 0, 2.85}, {0.2, 0, 2.7}, {0.2, -0.112, 2.7},  // 210
    {0.112, -0.2, 2.7}, {0, -0.2, 2.7}, {-0.002, 0, 3.15},  // 213
    {-0.45, -0.8, 3.15}, {-0.8, -0.45, 3.15}, {-0.8, 0, 3.15},  // 216
    {-0.112, -0.2, 2.7}, {-0.2, -0.112, 2.7}, {-0.2, 0, 2.7},  // 219
    {0, 0.002, 3.15}, {-0.8, 0.45, 3.15}, {-0.45, 0.8, 3.15},  // 222
    {0, 0.8, 3.15}, {-0.2, 0.112, 2.7}, {-0.112, 0.2, 2.7},  // 225
    {0, 0.2, 2.7}, {0.45, 0.8, 3.15}, {0.8, 0.45, 3.15},  // 228
    {0.112, 0.2, 2.7}, {0.2, 0.112, 2.7}, {0.4, 0, 2.55},  // 231
    {0.4, -0.224, 2.55}, {0.224, -0.4, 2.55}, {0, -0.4, 2.55},  // 234
    {1.3, 0, 2.55}, {1.3, -0.728, 2.55}, {0.728, -1.3, 2.55},  // 237
    {0, -1.3, 2.55}, {1.3, 0, 2.4}, {1.3, -0.728, 2.4},  // 240
    {0.728, -1.3, 2.4}, {0, -1.3, 2.4}, {-0.224, -0.4, 2.55},  // 243
    {-0.4, -0.224, 2.55}, {-0.4, 0, 2.55}, {-0.728, -1.3, 2.55},  // 246
    {-1.3, -0.728, 2.55}, {-1.3, 0, 2.55}, {-0.728, -1.3, 2.4},  // 249
    {-1.3, -0.728, 2.4}, {-1.3, 0, 2.4}, {-0.4, 0.224, 2.55},  // 252
    {-0.224, 0.4, 2.55}, {0, 0.4, 2.55}, {-1.3, 0.728, 2.55},  // 255
    {-0.728, 1.3, 2.55}, {0, 1.3, 2.55}, {-1.3, 0.728, 2.4},  // 258
    {-0.728, 1.3, 2.4}, {0, 1.3, 2.4}, {0.224, 0.4, 2.55},  // 261
    {0.4, 0.224, 2.55}, {0.728, 1.3, 2.55}, {1.3, 0.728, 2.55},  // 264
    {0.728, 1.3, 2.4}, {1.3, 0.728, 2.4}, {0, 0, 0},  // 267
    {1.5, 0, 0.15}, {1.5, 0.84, 0.15}, {0.84, 1.5, 0.15},  // 270
    {0, 1.5, 0.15}, {1.5, 0, 0.075}, {1.5, 0.84, 0.075},  // 273
    {0.84, 1.5, 0.075}, {0, 1.5, 0.075}, {1.425, 0, 0},  // 276
    {1.425, 0.798, 0}, {0.798, 1.425, 0}, {0, 1.425, 0},  // 279
    {-0.84, 1.5, 0.15}, {-1.5, 0.84, 0.15}, {-1.5, 0, 0.15},  // 282
    {-0.84, 1.5, 0.075}, {-1.5, 0.84, 0.075}, {-1.5, 0, 0.075},  // 285
    {-0.798, 1.425, 0}, {-1.425, 0.798, 0}, {-1.425, 0, 0},  // 288
    {-1.5, -0.84, 0.15}, {-0.84, -1.5, 0.15}, {0, -1.5, 0.15},  // 291
    {-1.5, -0.84, 0.075}, {-0.84, -1.5, 0.075}, {0, -1.5, 0.075},  // 294
    {-1.425, -0.798, 0}, {-0.798, -1.425, 0}, {0, -1.425, 0},  // 297
    {0.84, -1.5, 0.15}, {1.5, -0.84, 0.15}, {0.84, -1.5, 0.075},  // 300
    {1.5, -0.84, 0.075}, {0.798, -1.425, 0}, {1.425, -0.798, 0},  // 303
}};

// A patch's control points in phonglab's frame, indexed [u][v] with u along the data's
// columns and v along its rows: P(u, v) = sum B_c(u) B_r(v) point(r, c). With that choice
// cross(dP/du, dP/dv) points out of the teapot on all 32 patches; the dataset is consistently
// oriented (the bottom included), which the test checks by casting rays along both sides of
// every normal. The data's z-up frame maps to y-up by (x, y, z) -> (x, z, -y): a proper
// rotation, so it keeps every patch's orientation, keeps the spout on +x and turns the data's
// mirror plane y = 0 into z = 0.
using ControlNet = std::array<std::array<glm::dvec3, 4>, 4>;
using Basis = std::array<double, 4>;
using Curve = std::array<glm::dvec3, 4>;

ControlNet control_net(int patch) {
    ControlNet net{};
    const auto& indices = kPatches[static_cast<std::size_t>(patch)];
    for (std::size_t r = 0; r < 4; ++r) {
        for (std::size_t c = 0; c < 4; ++c) {
            const auto& p = kPoints[indices[4 * r + c]];
            net[c][r] = glm::dvec3{p[0], p[2], -p[1]};
        }
    }
    return net;
}

Basis bernstein(double t) {
    const double s = 1.0 - t;
    return {s * s * s, 3.0 * t * s * s, 3.0 * t * t * s, t * t * t};
}

Basis bernstein_derivative(double t) {
    const double s = 1.0 - t;
    return {-3.0 * s * s, 3.0 * s * s - 6.0 * t * s, 6.0 * t * s - 3.0 * t * t, 3.0 * t * t};
}

// The curve in v at a fixed u: its control points are net[0..3][k] blended with `bu`.
Curve blend_u(const ControlNet& net, const Basis& bu) {
    Curve curve{};
    for (std::size_t c = 0; c < 4; ++c) {
        curve[c] = bu[0] * net[0][c] + bu[1] * net[1][c] + bu[2] * net[2][c] + bu[3] * net[3][c];
    }
    return curve;
}

glm::dvec3 blend(const Curve& curve, const Basis& bv) {
    return bv[0] * curve[0] + bv[1] * curve[1] + bv[2] * curve[2] + bv[3] * curve[3];
}

glm::dvec3 evaluate_cross(const ControlNet& net, double u, double v) {
    const Basis bu = bernstein(u);
    const Basis bv = bernstein(v);
    const glm::dvec3 du = blend(blend_u(net, bernstein_derivative(u)), bv);
    const glm::dvec3 dv = blend(blend_u(net, bu), bernstein_derivative(v));
    return glm::cross(du, dv);
}

// |dP/du x dP/dv| below this (data units; the teapot is about 6 units long, and the
// smallest genuine value on the finest grid is about 3e-2) means a degenerate point.
constexpr double kDegenerateCross = 1e-9;

// The unit normal cross(dP/du, dP/dv) / |...| at (u, v), the outward one. At a degenerate
// point (a collapsed edge, where dP/dv or dP/du vanishes) the normal is taken slightly inside
// the patch, which converges to the surface's normal there.
glm::dvec3 natural_normal(const ControlNet& net, double u, double v) {
    glm::dvec3 n = evaluate_cross(net, u, v);
    double length = glm::length(n);
    for (double nudge = 1e-4; !(length > kDegenerateCross) && nudge < 0.2; nudge *= 10.0) {
        const double un = u < 0.5 ? u + nudge : u - nudge;
        const double vn = v < 0.5 ? v + nudge : v - nudge;
        n = evaluate_cross(net, un, vn);
        length = glm::length(n);
    }
    if (!(length > kDegenerateCross) || !std::isfinite(length)) return glm::dvec3{0.0, 1.0, 0.0};
    return n / length;
}

bool same_points(const std::array<glm::dvec3, 4>& points) {
    return points[1] == points[0] && points[2] == points[0] && points[3] == points[0];
}

// Which boundary edges of a patch collapse to a single point.
struct CollapsedEdges {
    bool u0 = false;  // net[0][*]
    bool u1 = false;  // net[3][*]
    bool v0 = false;  // net[*][0]
    bool v1 = false;  // net[*][3]
};

CollapsedEdges collapsed_edges(const ControlNet& net) {
    CollapsedEdges edges;
    edges.u0 = same_points(net[0]);
    edges.u1 = same_points(net[3]);
    edges.v0 = same_points({net[0][0], net[1][0], net[2][0], net[3][0]});
    edges.v1 = same_points({net[0][3], net[1][3], net[2][3], net[3][3]});
    return edges;
}

// Centre (of the bounding box) and scale (to radius 1) of the surface, measured on the
// finest grid. Every level's grid (2 << level segments) is a subset of it, evaluated the
// same way, so no level's vertex lies outside the unit sphere (up to float rounding) and the
// placement does not change with the level.
struct Placement {
    glm::dvec3 centre{0.0};
    double scale = 1.0;
};

template <typename Visit>
void for_each_finest_sample(Visit&& visit) {
    const int segments = 2 << kMaxTessellation;
    std::vector<Basis> basis(static_cast<std::size_t>(segments + 1));
    for (int k = 0; k <= segments; ++k) {
        basis[static_cast<std::size_t>(k)] =
            bernstein(static_cast<double>(k) / static_cast<double>(segments));
    }
    for (int patch = 0; patch < kTeapotPatchCount; ++patch) {
        const ControlNet net = control_net(patch);
        for (const Basis& bu : basis) {
            const Curve curve = blend_u(net, bu);
            for (const Basis& bv : basis) visit(blend(curve, bv));
        }
    }
}

const Placement& placement() {
    static const Placement value = [] {
        glm::dvec3 lo{std::numeric_limits<double>::max()};
        glm::dvec3 hi{std::numeric_limits<double>::lowest()};
        for_each_finest_sample([&](const glm::dvec3& p) {
            lo = glm::min(lo, p);
            hi = glm::max(hi, p);
        });
        Placement result;
        result.centre = 0.5 * (lo + hi);
        double radius2 = 0.0;
        for_each_finest_sample([&](const glm::dvec3& p) {
            const glm::dvec3 d = p - result.centre;
            radius2 = std::max(radius2, glm::dot(d, d));
        });
        result.scale = 1.0 / std::sqrt(radius2);
        return result;
    }();
    return value;
}

using mesh_building::make_vertex;
using mesh_building::push_triangle;

// How well triangle (a, b, c) agrees with its vertex normals: the cosine between its face
// normal and the sum of the three vertex normals (1 best, <= 0 facing the wrong way).
double agreement(const Mesh& mesh, std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    const glm::dvec3 pa{mesh.vertices[a].position};
    const glm::dvec3 face = glm::cross(glm::dvec3{mesh.vertices[b].position} - pa,
                                       glm::dvec3{mesh.vertices[c].position} - pa);
    const glm::dvec3 normal = glm::dvec3{mesh.vertices[a].normal} +
                              glm::dvec3{mesh.vertices[b].normal} +
                              glm::dvec3{mesh.vertices[c].normal};
    const double lengths = glm::length(face) * glm::length(normal);
    return lengths > 0.0 ? glm::dot(face, normal) / lengths : -1.0;
}

}  // namespace

int teapot_segments(int level) {
    return 2 << std::clamp(level, kMinTessellation, kMaxTessellation);
}

glm::dvec3 teapot_normal(int patch, double u, double v) {
    constexpr double lo = -kTeapotRefineSlack, hi = 1.0 + kTeapotRefineSlack;
    return natural_normal(control_net(std::clamp(patch, 0, kTeapotPatchCount - 1)), std::clamp(u, lo, hi),
                          std::clamp(v, lo, hi));
}

glm::dvec3 teapot_point(int patch, double u, double v) {
    return teapot_surface(patch, std::clamp(u, 0.0, 1.0), std::clamp(v, 0.0, 1.0)).point;
}

TeapotSurface teapot_surface(int patch, double u, double v) {
    const ControlNet net = control_net(std::clamp(patch, 0, kTeapotPatchCount - 1));
    const Placement& place = placement();
    const Basis bu = bernstein(u), bv = bernstein(v);
    TeapotSurface s;
    s.point = (blend(blend_u(net, bu), bv) - place.centre) * place.scale;
    s.du = blend(blend_u(net, bernstein_derivative(u)), bv) * place.scale;
    s.dv = blend(blend_u(net, bu), bernstein_derivative(v)) * place.scale;
    return s;
}

std::array<glm::dvec3, 16> teapot_control_points(int patch) {
    const ControlNet net = control_net(std::clamp(patch, 0, kTeapotPatchCount - 1));
    const Placement& place = placement();
    std::array<glm::dvec3, 16> points{};
    for (std::size_t i = 0; i < 4; ++i) {
        for (std::size_t j = 0; j < 4; ++j) points[4 * i + j] = (net[i][j] - place.centre) * place.scale;
    }
    return points;
}

namespace {

// Edge e's four control points, in the order its parameter runs (u along edges 0 and 2, v along
// 1 and 3).
std::array<glm::dvec3, 4> edge_points(const ControlNet& net, int edge) {
    std::array<glm::dvec3, 4> points{};
    for (std::size_t k = 0; k < 4; ++k) {
        points[k] = edge == 0 ? net[k][0] : edge == 1 ? net[3][k] : edge == 2 ? net[k][3] : net[0][k];
    }
    return points;
}

using NeighbourTable = std::array<std::optional<TeapotNeighbour>, 4 * kTeapotPatchCount>;

const NeighbourTable& neighbour_table() {
    static const NeighbourTable table = [] {
        NeighbourTable t{};
        const auto same = [](const glm::dvec3& a, const glm::dvec3& b) { return glm::length(a - b) < 1e-9; };
        for (int p = 0; p < kTeapotPatchCount; ++p) {
            for (int e = 0; e < 4; ++e) {
                const auto mine = edge_points(control_net(p), e);
                if (same(mine[0], mine[3]) && same(mine[1], mine[2]) && same(mine[0], mine[1])) continue;  // a pole
                for (int q = 0; q < kTeapotPatchCount && !t[std::size_t(4 * p + e)]; ++q) {
                    for (int f = 0; f < 4 && q != p; ++f) {
                        const auto theirs = edge_points(control_net(q), f);
                        bool forward = true, backward = true;
                        for (std::size_t k = 0; k < 4; ++k) {
                            forward = forward && same(mine[k], theirs[k]);
                            backward = backward && same(mine[k], theirs[3 - k]);
                        }
                        if (forward || backward) {
                            t[std::size_t(4 * p + e)] = TeapotNeighbour{q, f, !forward};
                            break;
                        }
                    }
                }
            }
        }
        return t;
    }();
    return table;
}

// Newton's steps on one patch: the end, and the last step; nothing where a step fails.
std::optional<std::pair<glm::dvec3, glm::dvec3>> newton_on_patch(int patch, const glm::dvec3& origin,
                                                                  const glm::dvec3& direction, glm::dvec3 x,
                                                                  int iterations) {
    // Each step solves [dP/du dP/dv -direction] (du, dv, dt) = origin + t direction - P by
    // Cramer's rule; the determinant is -dot(dP/du x dP/dv, direction), 0 where the ray grazes.
    glm::dvec3 step{0.0};
    for (int k = 0; k < iterations; ++k) {
        const TeapotSurface s = teapot_surface(patch, x.x, x.y);
        const glm::dvec3 f = origin + x.z * direction - s.point;
        const glm::dvec3 normal = glm::cross(s.du, s.dv);
        const double det = -glm::dot(normal, direction);
        if (!(std::abs(det) > kTeapotGrazing * glm::length(normal) * glm::length(direction))) return std::nullopt;
        step = glm::dvec3{-glm::dot(glm::cross(s.dv, direction), f) / det,
                          -glm::dot(glm::cross(direction, s.du), f) / det, glm::dot(normal, f) / det};
        if (!(std::abs(step.x) <= kTeapotRefineStep && std::abs(step.y) <= kTeapotRefineStep)) return std::nullopt;
        x += step;
        if (std::abs(step.x) + std::abs(step.y) < 1e-13) break;
    }
    return std::pair{x, step};
}

}  // namespace

std::optional<TeapotNeighbour> teapot_neighbour(int patch, int edge) {
    if (patch < 0 || patch >= kTeapotPatchCount || edge < 0 || edge > 3) return std::nullopt;
    return neighbour_table()[std::size_t(4 * patch + edge)];
}

std::array<int, 4 * kTeapotPatchCount> teapot_neighbour_codes() {
    std::array<int, 4 * kTeapotPatchCount> codes{};
    for (std::size_t i = 0; i < codes.size(); ++i) {
        const auto& n = neighbour_table()[i];
        codes[i] = n ? n->patch * 8 + n->edge * 2 + (n->reversed ? 1 : 0) : -1;
    }
    return codes;
}

std::optional<TeapotHit> refine_teapot_hit(int patch, const glm::dvec3& origin, const glm::dvec3& direction,
                                           const glm::dvec3& start, int iterations, int across_iterations) {
    auto end = newton_on_patch(patch, origin, direction, start, iterations);
    if (!end) return std::nullopt;
    const glm::dvec3 x = end->first;  // (a copy: `end` may be the neighbour's below)
    // Past an edge (the one it is farthest past) the patch shares: across it.
    const double past[4] = {-x.y, x.x - 1.0, x.y - 1.0, -x.x};
    const int edge = int(std::max_element(past, past + 4) - past);
    if (past[edge] > 0.0 && across_iterations > 0) {
        if (const auto n = teapot_neighbour(patch, edge)) {
            double along = std::clamp(edge == 0 || edge == 2 ? x.x : x.y, 0.0, 1.0);
            if (n->reversed) along = 1.0 - along;
            const double in = std::min(past[edge], 0.5);
            const glm::dvec2 uv = n->edge == 0 ? glm::dvec2(along, in)
                                  : n->edge == 1 ? glm::dvec2(1.0 - in, along)
                                  : n->edge == 2 ? glm::dvec2(along, 1.0 - in)
                                                 : glm::dvec2(in, along);
            patch = n->patch;
            end = newton_on_patch(patch, origin, direction, glm::dvec3(uv, x.z), across_iterations);
            if (!end) return std::nullopt;
        }
    }
    const glm::dvec3& e = end->first;
    const glm::dvec3& step = end->second;
    if (!(std::abs(step.x) + std::abs(step.y) <= kTeapotSettledStep) || e.x < -kTeapotRefineSlack ||
        e.y < -kTeapotRefineSlack || e.x > 1.0 + kTeapotRefineSlack || e.y > 1.0 + kTeapotRefineSlack) {
        return std::nullopt;
    }
    return TeapotHit{patch, e};
}

int teapot_level(int tessellation) { return std::max(tessellation - 2, 0); }

std::size_t teapot_border_first_index(int level) {
    // The inner quads are never along a collapsed edge: two triangles each.
    const auto inner = static_cast<std::size_t>(std::max(teapot_segments(level) - 2, 0));
    return static_cast<std::size_t>(kTeapotPatchCount) * inner * inner * 6;
}

bool teapot_vertex_on_border(int level, std::uint32_t vertex) {
    const auto row = static_cast<std::uint32_t>(teapot_segments(level) + 1);
    const std::uint32_t k = vertex % (row * row), i = k / row, j = k % row;
    return i == 0 || j == 0 || i + 1 == row || j + 1 == row;
}

int teapot_patch_of(int level, std::uint32_t vertex) {
    const auto row = static_cast<std::uint32_t>(teapot_segments(level) + 1);
    return static_cast<int>(vertex / (row * row));
}

Mesh make_teapot(int level) {
    const int segments = teapot_segments(level);
    const auto row = static_cast<std::uint32_t>(segments + 1);
    const auto count = static_cast<std::uint32_t>(segments);
    const Placement& place = placement();

    std::vector<Basis> basis(row);
    for (std::uint32_t k = 0; k < row; ++k) {
        basis[k] = bernstein(static_cast<double>(k) / static_cast<double>(segments));
    }

    Mesh mesh;
    mesh.vertices.reserve(static_cast<std::size_t>(kTeapotPatchCount) * row * row);
    mesh.indices.reserve(static_cast<std::size_t>(kTeapotPatchCount) * 6 * count * count);
    std::vector<std::uint32_t> border;

    for (int patch = 0; patch < kTeapotPatchCount; ++patch) {
        const ControlNet net = control_net(patch);

        // Vertex (i, j) at u = i / segments, v = j / segments, which are also its texture
        // coordinates.
        const auto base = static_cast<std::uint32_t>(mesh.vertices.size());
        for (std::uint32_t i = 0; i < row; ++i) {
            const double u = static_cast<double>(i) / static_cast<double>(segments);
            const Curve curve = blend_u(net, basis[i]);
            for (std::uint32_t j = 0; j < row; ++j) {
                const double v = static_cast<double>(j) / static_cast<double>(segments);
                const glm::dvec3 p = (blend(curve, basis[j]) - place.centre) * place.scale;
                mesh.vertices.push_back(make_vertex(p, natural_normal(net, u, v), {u, v}));
            }
        }

        // Quad (i, j): a = (i, j), b = (i + 1, j), c = (i + 1, j + 1), d = (i, j + 1), and
        // cross(b - a, d - a) ~ dP/du x dP/dv, the outward normal. Along a collapsed edge the
        // quad is a triangle: of (a, b, c), (a, c, d) the one with two coincident corners is
        // left out. Otherwise the quad is split along the diagonal whose two triangles agree
        // better with the vertex normals (a-c unless b-d is clearly better), which matters on
        // coarse levels where the surface turns a lot within one quad (the spout's lip).
        const CollapsedEdges collapsed = collapsed_edges(net);
        const auto push_quad = [&](std::uint32_t i, std::uint32_t j) {
            const std::uint32_t a = base + i * row + j;
            const std::uint32_t b = a + row;
            const std::uint32_t c = b + 1;
            const std::uint32_t d = a + 1;
            const bool skip_abc = (collapsed.u1 && i + 1 == count) || (collapsed.v0 && j == 0);
            const bool skip_acd = (collapsed.u0 && i == 0) || (collapsed.v1 && j + 1 == count);
            if (skip_abc || skip_acd) {
                if (!skip_abc) push_triangle(mesh, a, b, c);
                if (!skip_acd) push_triangle(mesh, a, c, d);
                return;
            }
            const double ac = std::min(agreement(mesh, a, b, c), agreement(mesh, a, c, d));
            const double bd = std::min(agreement(mesh, a, b, d), agreement(mesh, b, c, d));
            if (bd > ac + 1e-6) {
                push_triangle(mesh, a, b, d);
                push_triangle(mesh, b, c, d);
            } else {
                push_triangle(mesh, a, b, c);
                push_triangle(mesh, a, c, d);
            }
        };
        for (std::uint32_t i = 0; i < count; ++i) {
            for (std::uint32_t j = 0; j < count; ++j) {
                const std::size_t first = mesh.indices.size();
                push_quad(i, j);
                // The quads along the patch's edges go after every patch's inner ones.
                if (i == 0 || j == 0 || i + 1 == count || j + 1 == count) {
                    border.insert(border.end(), mesh.indices.begin() + std::ptrdiff_t(first), mesh.indices.end());
                    mesh.indices.resize(first);
                }
            }
        }
    }
    mesh.indices.insert(mesh.indices.end(), border.begin(), border.end());
    return mesh;
}

}  // namespace phonglab

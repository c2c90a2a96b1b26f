// The sRGB transfer function (IEC 61966-2-1) in double, for values outside the shaders: texels
// the CPU reference decodes, colours files give as sRGB (MTL for three.js, three.js's hex).
// Both curves are extended past [0, 1] as written (the linear part below 0, the power above 1),
// so HDR values keep their order. The shaders' own copy is Model<T>::srgb_encode
// (renderer/shaders/phong_model.glsl), which the reference runs as written.
#pragma once

#include <cmath>

namespace phonglab {

inline double srgb_to_linear(double c) { return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4); }
inline double linear_to_srgb(double c) { return c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055; }

}  // namespace phonglab

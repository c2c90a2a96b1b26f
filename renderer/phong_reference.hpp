// The CPU reference of the Phong model: the ground truth every GPU result is measured against.
// Header-only and GL-free; templated so float reproduces the GPU's arithmetic and double is the
// truth. Names follow shaders/phong.frag so the two read side by side, and the guards below
// are the same guards, written the same way, as the shader's.
//
//   I = max(n.l, 0) s_d*m_d + max(r.v, 0)^sh s_s*m_s + s_a*m_a + m_e,   r = 2n(n.l) - l
//
// Guards (README "Guard semantics"):
//   * safe_normalize(x) is x/|x|, and the zero vector when |x|^2 <= kMinLengthSquared (GLSL
//     leaves normalize(0) undefined; Mesa gives NaN). A zero normal therefore lights only the
//     ambient and emissive terms.
//   * safe_pow(x, e) for x = max(r.v, 0): x^e for x > 0; for x == 0 it is 1 when e == 0 and 0
//     otherwise (GLSL leaves pow(0, y) undefined for y <= 0). So shininess 0 gives a flat
//     specular of s_s*m_s over the whole lit side, the limit of x^e as e -> 0.
//   * The specular term is zero where n.l <= 0: no highlight on the unlit side.
//   * The result is clamped below at 0 per channel (inputs are non-negative by validation,
//     so this changes nothing for valid scenes; it keeps a pixel from ever going negative).
#pragma once

#include "renderer/model.hpp"

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include <algorithm>
#include <cmath>

namespace phonglab {

template <class T>
using Vec3 = glm::vec<3, T, glm::defaultp>;

// Squared lengths at or below this are "no direction". Chosen well above float's smallest
// normal (1.2e-38) so 1/sqrt never overflows, and far below any real normal or light vector.
inline constexpr double kMinLengthSquared = 1e-30;

template <class T>
Vec3<T> safe_normalize(const Vec3<T>& x) {
    const T length_squared = glm::dot(x, x);
    if (!(length_squared > T(kMinLengthSquared))) return Vec3<T>(T(0));
    return x * (T(1) / std::sqrt(length_squared));
}

template <class T>
T safe_pow(T x, T e) {
    if (x > T(0)) return std::pow(x, e);
    return e == T(0) ? T(1) : T(0);
}

template <class T>
struct PhongTerms {
    Vec3<T> diffuse{0};   // max(n.l,0) s_d*m_d
    Vec3<T> specular{0};  // max(r.v,0)^sh s_s*m_s, gated by n.l > 0
    Vec3<T> ambient{0};   // s_a*m_a
    Vec3<T> emissive{0};  // m_e

    Vec3<T> sum() const {
        return glm::max(diffuse + specular + ambient + emissive, Vec3<T>(T(0)));
    }
    // The sum of the terms that are switched on (a switched-off term contributes exactly 0).
    Vec3<T> sum(const TermSwitches& on) const {
        const Vec3<T> zero(T(0));
        return glm::max((on.diffuse ? diffuse : zero) + (on.specular ? specular : zero) +
                            (on.ambient ? ambient : zero) + (on.emissive ? emissive : zero),
                        zero);
    }
};

// n: surface normal, v: direction from the surface towards the eye; neither need be unit
// length (both are safe-normalised here, as in the shader). l comes from the light.
// SpecularModel::Blinn uses max(n.h, 0)^(4 sh), h = normalize(l + v), with the same gate.
template <class T>
PhongTerms<T> shade_terms(const Material& material, const DirectionalLight& light, Vec3<T> n,
                          Vec3<T> v, SpecularModel model = SpecularModel::Phong) {
    n = safe_normalize(n);
    v = safe_normalize(v);
    const Vec3<T> l = safe_normalize(Vec3<T>(light.direction));

    const T n_dot_l = glm::dot(n, l);
    const T diffuse_factor = std::max(n_dot_l, T(0));
    T specular_factor = T(0);
    if (n_dot_l > T(0)) {
        if (model == SpecularModel::Blinn) {
            const Vec3<T> h = safe_normalize(l + v);
            specular_factor = safe_pow(std::max(glm::dot(n, h), T(0)), T(4) * T(material.shininess));
        } else {
            const Vec3<T> r = T(2) * n_dot_l * n - l;
            specular_factor = safe_pow(std::max(glm::dot(r, v), T(0)), T(material.shininess));
        }
    }

    PhongTerms<T> terms;
    terms.diffuse = diffuse_factor * Vec3<T>(light.diffuse) * Vec3<T>(material.diffuse);
    terms.specular = specular_factor * Vec3<T>(light.specular) * Vec3<T>(material.specular);
    terms.ambient = Vec3<T>(light.ambient) * Vec3<T>(material.ambient);
    terms.emissive = Vec3<T>(material.emissive);
    return terms;
}

template <class T>
Vec3<T> shade(const Material& material, const DirectionalLight& light, Vec3<T> n, Vec3<T> v) {
    return shade_terms(material, light, n, v).sum();
}

// Output mapping, identical to the end of phong.frag: tone map (what happens above 1), then
// encoding. Returns a value in [0, 1] per channel; the 8-bit pixel is round(255 * value).
template <class T>
T srgb_encode(T c) {
    return c <= T(0.0031308) ? T(12.92) * c : T(1.055) * std::pow(c, T(1) / T(2.4)) - T(0.055);
}

template <class T>
Vec3<T> map_output(Vec3<T> c, const OutputSettings& output) {
    c = glm::max(c, Vec3<T>(T(0)));
    if (output.tone_map == ToneMap::Reinhard) {
        c = c / (Vec3<T>(T(1)) + c);
    } else {
        c = glm::min(c, Vec3<T>(T(1)));
    }
    if (output.encoding == Encoding::Srgb) {
        c = Vec3<T>(srgb_encode(c.x), srgb_encode(c.y), srgb_encode(c.z));
    }
    return c;
}

// What an 8-bit unsigned-normalised render target stores for a value in [0, 1]:
// round to nearest (the conversion the GL specification prefers and llvmpipe does).
inline unsigned char quantize_unorm8(double c) {
    const double clamped = std::clamp(c, 0.0, 1.0);
    return static_cast<unsigned char>(std::lround(clamped * 255.0));
}

}  // namespace phonglab

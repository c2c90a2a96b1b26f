// The CPU reference of the Phong model: the ground truth every GPU result is measured against.
// Header-only and GL-free; templated so float reproduces the GPU's arithmetic and double is the
// truth. The guards and factors are not restated here: renderer/shaders/phong_model.glsl is
// included below, the same text the shaders compile (README "At the extremes").
//
//   I = max(n.l, 0) s_d*m_d + max(r.v, 0)^sh s_s*m_s + s_a*m_a + m_e,   r = 2n(n.l) - l
#pragma once

#include "core/scene/scene.hpp"

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

namespace phonglab {

template <class T>
using Vec3 = glm::vec<3, T, glm::defaultp>;

// phong_model.glsl compiled as C++ in precision T: its functions become static members, and
// the GLSL built-ins it calls are the members below.
template <class T>
struct Model {
    using real = T;
    using vec2 = glm::vec<2, T, glm::defaultp>;
    using vec3 = Vec3<T>;
    using vec4 = glm::vec<4, T, glm::defaultp>;

    static T dot(const vec3& a, const vec3& b) { return glm::dot(a, b); }
    static T abs(T x) { return std::abs(x); }
    static T max(T a, T b) { return a < b ? b : a; }
    static T min(T a, T b) { return b < a ? b : a; }
    static T sqrt(T x) { return std::sqrt(x); }
    static vec3 max(const vec3& a, const vec3& b) { return vec3(max(a.x, b.x), max(a.y, b.y), max(a.z, b.z)); }
    static vec3 min(const vec3& a, const vec3& b) {
        return vec3(b.x < a.x ? b.x : a.x, b.y < a.y ? b.y : a.y, b.z < a.z ? b.z : a.z);
    }
    static T inversesqrt(T x) { return T(1) / std::sqrt(x); }
    static T pow(T x, T e) { return std::pow(x, e); }
    static T exp(T x) { return std::exp(x); }
    static T log(T x) { return std::log(x); }
    static T atan(T y, T x) { return std::atan2(y, x); }
    static T cos(T x) { return std::cos(x); }
    static vec3 cross(const vec3& a, const vec3& b) { return glm::cross(a, b); }

#define PL_FN static
#define PL_CONST static constexpr
#define PL_REAL(x) static_cast<T>(x)
#define PL_IN_ARRAY(type, name, size) const type (&name)[size]
#define PL_INOUT_ARRAY(type, name, size) type (&name)[size]
#define PL_CPP
// The log series' terms: what the precision needs (phong_model.glsl, log_one_minus).
#define PL_LOG_SERIES_TERMS (sizeof(T) > 4 ? 12 : 6)
#include "renderer/shaders/phong_model.glsl"
#undef PL_LOG_SERIES_TERMS
#undef PL_CPP
#undef PL_INOUT_ARRAY
#undef PL_IN_ARRAY
#undef PL_REAL
#undef PL_CONST
#undef PL_FN
};

template <class T>
Vec3<T> safe_normalize(const Vec3<T>& x) { return Model<T>::safe_normalize(x); }

template <class T>
T safe_pow(T x, T e) { return Model<T>::safe_pow(x, e); }

// How the specular power is evaluated: Stable (what phonglab draws) measures 1 - cos as
// |a - b|^2 / 2; Naive is pow(max(a.b, 0), sh), kept for `phonglab bench --stability`.
enum class PowerForm : unsigned char { Stable, Naive };

// How rect lights are drawn (Quality::rect_mode, rect_grid): Exact by default, as the truth is.
struct RectDraw {
    RectMode mode = RectMode::Exact;
    int grid = 1;
};
inline RectDraw rect_draw_of(const Quality& q) {
    return {q.rect_mode, q.rect_mode == RectMode::Grid ? q.rect_grid : 1};
}

template <class T>
struct PhongTerms {
    Vec3<T> diffuse{0};   // sum over the lights of w max(n.l,0) s_d*m_d
    Vec3<T> specular{0};  // w max(r.v,0)^sh s_s*m_s, gated by n.l > 0
    Vec3<T> ambient{0};   // w s_a*m_a
    Vec3<T> emissive{0};  // m_e
    // (w: each light's weight, its attenuation times its cone; 1 for a directional light)

    // The sum of the terms that are switched on (a switched-off term contributes exactly 0),
    // clamped to [0, kMaxLinear] as in the shader.
    Vec3<T> sum(const TermSwitches& on = {}) const {
        const Vec3<T> zero(T(0));
        const Vec3<T> total = (on.diffuse ? diffuse : zero) + (on.specular ? specular : zero) +
                              (on.ambient ? ambient : zero) + (on.emissive ? emissive : zero);
        return Model<T>::min(Model<T>::max(total, zero), Vec3<T>(Model<T>::kMaxLinear));
    }
};

// One light's factors at surface point p: x the diffuse factor max(n.l, 0), y the gated
// specular power, z the light's weight (attenuation times cone). n: surface normal, v: from
// the surface towards the eye; neither need be unit length (both are safe-normalised here, as
// in the shader). SpecularModel::Blinn uses max(n.h, 0)^(4 sh), h = normalize(l + v).
template <class T>
Vec3<T> light_factors(const Material& material, const Light& light, const Vec3<T>& p, const Vec3<T>& n,
                      const Vec3<T>& v, SpecularModel model = SpecularModel::Phong, PowerForm form = PowerForm::Stable,
                      RectDraw rect = {}) {
    using M = Model<T>;
    const T cos_outer = static_cast<T>(cone_cosine(light.outer_deg));
    return M::light_factors(static_cast<int>(light.type), Vec3<T>(light.position),
                            M::safe_normalize(Vec3<T>(light.direction)), M::attenuation_folded(Vec3<T>(light.attenuation)),
                            cos_outer, M::spot_cone_scale(static_cast<T>(cone_cosine(light.inner_deg)), cos_outer),
                            Vec3<T>(light.edge_u), Vec3<T>(light.edge_v), int(rect.mode), rect.grid, p,
                            M::safe_normalize(n),
                            M::safe_normalize(v), T(material.shininess), model == SpecularModel::Blinn,
                            form == PowerForm::Stable, true);
}

// The diffuse and specular factors (x, y) of a directional light (no position needed).
template <class T>
glm::vec<2, T, glm::defaultp> shading_factors(const Material& material, const Light& light, Vec3<T> n,
                                              Vec3<T> v, SpecularModel model = SpecularModel::Phong,
                                              PowerForm form = PowerForm::Stable) {
    const Vec3<T> f = light_factors(material, light, Vec3<T>(T(0)), n, v, model, form);
    return {f.x, f.y};
}

// The terms of one light at p (the origin by default: enough for a directional light).
template <class T>
PhongTerms<T> shade_terms(const Material& material, const Light& light, Vec3<T> n, Vec3<T> v,
                          SpecularModel model = SpecularModel::Phong, PowerForm form = PowerForm::Stable,
                          Vec3<T> p = Vec3<T>(T(0)), RectDraw rect = {}) {
    const Vec3<T> f = light_factors(material, light, p, n, v, model, form, rect);
    PhongTerms<T> terms;
    terms.diffuse = f.z * f.x * Vec3<T>(light.diffuse) * Vec3<T>(material.diffuse);
    terms.specular = f.z * f.y * Vec3<T>(light.specular) * Vec3<T>(material.specular);
    terms.ambient = f.z * Vec3<T>(light.ambient) * Vec3<T>(material.ambient);
    terms.emissive = Vec3<T>(material.emissive);
    return terms;
}

// Every light's terms at p, summed (the emissive term once).
template <class T>
PhongTerms<T> shade_lights(const Material& material, const std::vector<Light>& lights, const Vec3<T>& p,
                           const Vec3<T>& n, const Vec3<T>& v, SpecularModel model = SpecularModel::Phong,
                           PowerForm form = PowerForm::Stable, RectDraw rect = {}) {
    PhongTerms<T> total;
    total.emissive = Vec3<T>(material.emissive);
    for (const Light& light : lights) {
        const PhongTerms<T> t = shade_terms(material, light, n, v, model, form, p, rect);
        total.diffuse += t.diffuse;
        total.specular += t.specular;
        total.ambient += t.ambient;
    }
    return total;
}

template <class T>
Vec3<T> shade(const Material& material, const Light& light, Vec3<T> n, Vec3<T> v) {
    return shade_terms(material, light, n, v).sum();
}

// Output mapping, identical to the end of phong.frag (the same map_colour): tone map (what
// happens above 1), then encoding. Returns a value in [0, 1] per channel; the 8-bit pixel is
// round(255 * value).
template <class T>
T srgb_encode(T c) { return Model<T>::srgb_encode(c); }

template <class T>
Vec3<T> map_output(Vec3<T> c, const OutputSettings& output) {
    return Model<T>::map_colour(c, output.tone_map == ToneMap::Reinhard, output.encoding == Encoding::Srgb);
}

// What an 8-bit unsigned-normalised render target stores for a value in [0, 1]:
// round to nearest (the conversion the GL specification prefers and llvmpipe does).
inline unsigned char quantize_unorm8(double c) {
    const double clamped = std::clamp(c, 0.0, 1.0);
    return static_cast<unsigned char>(std::lround(clamped * 255.0));
}

}  // namespace phonglab

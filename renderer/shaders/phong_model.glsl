// The Phong model's guards and factors, written once for both the shader and the CPU reference.
//
// This file is GLSL and C++ at the same time. The shaders get it after a prefix that defines
//   real = float,  PL_FN = (nothing),  PL_CONST = const,  PL_REAL(x) = float(x)
// and renderer/reference/phong_reference.hpp includes it inside `template <class T> struct Model` with
//   real = T,  PL_FN = static,  PL_CONST = static constexpr,  PL_REAL(x) = static_cast<T>(x)
// and the GLSL built-ins it uses (dot, abs, max, min, sqrt, inversesqrt, pow, exp, log) as
// static members forwarding to glm and <cmath>. So use only those built-ins here, write every
// literal as PL_REAL(...), define each function before its first use, and pass variants as
// bool arguments (a shader passes constants, which its compiler folds).
//
// What each guard gives is documented in README.md, "At the extremes". None of them depends on
// GLSL behaviour that the specification leaves undefined (pow(0, y), normalize(0)), so a value
// arriving as a uniform and the same value folded as a constant give the same result.

// Largest finite float, and the component size below which a vector has no direction. 1e-30 is
// far above float's denormals (which GPUs flush to zero), so 1/m below never overflows.
PL_CONST real kMaxFinite = PL_REAL(3.402823466e38);
PL_CONST real kMinComponent = PL_REAL(1e-30);

PL_FN bool all_finite(vec3 x) {
    // NaN fails every comparison, so it counts as not finite too.
    return abs(x.x) <= kMaxFinite && abs(x.y) <= kMaxFinite && abs(x.z) <= kMaxFinite;
}

// x / |x|; the zero vector when x has no direction (its largest component is at most
// kMinComponent in size) or is not finite. The division by the largest component first keeps
// dot() from overflowing (|x| near 1e20) or flushing to zero (|x| near 1e-20).
PL_FN vec3 safe_normalize(vec3 x) {
    real m = max(max(abs(x.x), abs(x.y)), abs(x.z));
    if (!(m > kMinComponent) || !all_finite(x)) return vec3(PL_REAL(0));
    vec3 s = x / m;
    return s * inversesqrt(dot(s, s));
}

// x^e for x > 0, and 0 for x <= 0 (also at e = 0: so shininess 0 is the limit of shininess
// going to 0 from above). pow() is only ever called with a positive base.
PL_FN real safe_pow(real x, real e) {
    return x > PL_REAL(0) ? pow(x, e) : PL_REAL(0);
}

// log(1 - d) for 0 <= d < 1 without forming 1 - d where that loses digits: the series
// -(d + d^2/2 + ... + d^12/12) below 1/16 (truncation below 3e-16 relative, so it serves the
// double reference as well), the logarithm above.
PL_CONST real kSeriesLimit = PL_REAL(0.0625);

PL_FN real log_one_minus(real d) {
    if (d >= kSeriesLimit) return log(PL_REAL(1) - d);
    real s = PL_REAL(1) / PL_REAL(12);
    s = PL_REAL(1) / PL_REAL(11) + d * s;
    s = PL_REAL(1) / PL_REAL(10) + d * s;
    s = PL_REAL(1) / PL_REAL(9) + d * s;
    s = PL_REAL(1) / PL_REAL(8) + d * s;
    s = PL_REAL(1) / PL_REAL(7) + d * s;
    s = PL_REAL(1) / PL_REAL(6) + d * s;
    s = PL_REAL(1) / PL_REAL(5) + d * s;
    s = PL_REAL(1) / PL_REAL(4) + d * s;
    s = PL_REAL(1) / PL_REAL(3) + d * s;
    s = PL_REAL(1) / PL_REAL(2) + d * s;
    s = PL_REAL(1) + d * s;
    return -d * s;
}

// (1 - d)^e with d = 1 - cos given directly: the stable form of x^e for x near 1.
PL_FN real pow_one_minus(real d, real e) {
    if (!(d < PL_REAL(1))) return PL_REAL(0);  // x <= 0 (and a NaN d)
    if (e == PL_REAL(0)) return PL_REAL(1);
    return exp(e * log_one_minus(max(d, PL_REAL(0))));
}

// The specular power of the cosine between unit vectors a and b, a.b clamped at 0.
// stable: 1 - a.b = |a - b|^2 / 2, which keeps its digits where a.b is near 1 (the naive
// 1 - a.b cancels: float's error in a.b, about 6e-8, is multiplied by the exponent).
// b must be unit length or zero; zero gives 0.
PL_FN real specular_power(vec3 a, vec3 b, real e, bool stable) {
    if (!(dot(b, b) > PL_REAL(0.5))) return PL_REAL(0);
    if (stable) {
        vec3 c = a - b;
        return pow_one_minus(PL_REAL(0.5) * dot(c, c), e);
    }
    return safe_pow(max(dot(a, b), PL_REAL(0)), e);
}

PL_CONST real kMinHalfVectorSquared = PL_REAL(1e-10);

// The two factors of the model at one point, for unit (or zero) n, l and v:
//   x = max(n.l, 0)                                   the diffuse factor
//   y = max(r.v, 0)^sh, r = 2n(n.l) - l               the specular factor (Phong), or
//     = max(n.h, 0)^(4 sh), h = normalize(l + v)      (blinn),
//       and 0 where n.l <= 0: no highlight on the unlit side.
PL_FN vec2 phong_factors(vec3 n, vec3 l, vec3 v, real shininess, bool blinn, bool stable) {
    real n_dot_l = dot(n, l);
    real specular = PL_REAL(0);
    if (n_dot_l > PL_REAL(0)) {
        if (blinn) {
            // h has no reliable direction where v is within 1e-5 rad of -l (l + v is all
            // rounding there): no highlight.
            vec3 l_plus_v = l + v;
            if (dot(l_plus_v, l_plus_v) > kMinHalfVectorSquared) {
                specular = specular_power(n, safe_normalize(l_plus_v), PL_REAL(4) * shininess, stable);
            }
        } else {
            specular = specular_power(PL_REAL(2) * n_dot_l * n - l, v, shininess, stable);
        }
    }
    return vec2(max(n_dot_l, PL_REAL(0)), specular);
}

// --- Lights ---------------------------------------------------------------------------------
// Light types, as LightType in core/scene/scene.hpp.
PL_CONST int kDirectional = 0;
PL_CONST int kPoint = 1;
PL_CONST int kSpot = 2;

// 1 / (k_c + k_l d + k_q d^2). Validation keeps k_c >= 1e-3; the floor here only makes the
// guard unconditional.
PL_CONST real kMinAttenuationDenominator = PL_REAL(1e-6);

PL_FN real attenuation_at(vec3 k, real d) {
    return PL_REAL(1) / max(k.x + (k.y + k.z * d) * d, kMinAttenuationDenominator);
}

// The spot's cone at a direction whose cosine to the axis is c: 0 outside the outer cone, 1
// inside the inner, a smoothstep between (written out: GLSL's smoothstep is undefined when its
// edges meet). Equal cones are a hard edge.
PL_FN real spot_cone(real c, real cos_inner, real cos_outer) {
    real width = cos_inner - cos_outer;
    if (!(width > PL_REAL(1e-7))) return c >= cos_outer ? PL_REAL(1) : PL_REAL(0);
    real t = min(max((c - cos_outer) / width, PL_REAL(0)), PL_REAL(1));
    return t * t * (PL_REAL(3) - PL_REAL(2) * t);
}

// One light at surface point p with unit (or zero) n and v: x the diffuse factor, y the
// specular factor, z the light's weight (attenuation times cone; 1 for a directional light),
// which multiplies all three of its terms. `axis`: the light's direction, unit length (towards
// the light: for a spot, from what it lights back to it). A point exactly at a point light has
// no l: no diffuse, no highlight. `with_specular` false skips the power (a specular term that is
// off or black).
PL_FN vec3 light_factors(int type, vec3 position, vec3 axis, vec3 k, real cos_inner, real cos_outer, vec3 p,
                         vec3 n, vec3 v, real shininess, bool blinn, bool stable, bool with_specular) {
    vec3 l = axis;
    real weight = PL_REAL(1);
    if (type != kDirectional) {
        vec3 to_light = position - p;
        l = safe_normalize(to_light);
        weight = attenuation_at(k, sqrt(dot(to_light, to_light)));
        if (type == kSpot) weight = weight * spot_cone(dot(l, axis), cos_inner, cos_outer);
    }
    vec2 f = phong_factors(n, l, v, shininess, blinn, stable);
    return vec3(f.x, with_specular ? f.y : PL_REAL(0), weight);
}

// The largest linear value a colour is given: half float's maximum, what an RGBA16F target holds.
PL_CONST real kMaxLinear = PL_REAL(65504);

// The output mapping: tone map (what happens above 1), then the encoding. In [0, 1].
PL_FN real srgb_encode(real c) {
    return c <= PL_REAL(0.0031308) ? PL_REAL(12.92) * c
                                   : PL_REAL(1.055) * pow(c, PL_REAL(1) / PL_REAL(2.4)) - PL_REAL(0.055);
}

PL_FN vec3 map_colour(vec3 c, bool reinhard, bool srgb) {
    c = max(c, vec3(PL_REAL(0)));
    if (reinhard) {
        c = c / (vec3(PL_REAL(1)) + c);
    } else {
        c = min(c, vec3(PL_REAL(1)));
    }
    if (srgb) c = vec3(srgb_encode(c.x), srgb_encode(c.y), srgb_encode(c.z));
    return c;
}

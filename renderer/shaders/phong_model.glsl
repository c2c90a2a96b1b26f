// The Phong model's guards and factors, written once for both the shader and the CPU reference.
//
// This file is GLSL and C++ at the same time. The shaders get it after a prefix that defines
//   real = float,  PL_FN = (nothing),  PL_CONST = const,  PL_REAL(x) = float(x)
// and renderer/reference/phong_reference.hpp includes it inside `template <class T> struct Model` with
//   real = T,  PL_FN = static,  PL_CONST = static constexpr,  PL_REAL(x) = static_cast<T>(x)
// and the GLSL built-ins it uses (dot, cross, abs, max, min, sqrt, inversesqrt, pow, exp, log,
// cos, two-argument atan) as static members forwarding to glm and <cmath>; array parameters are
// PL_IN_ARRAY / PL_INOUT_ARRAY (GLSL `T name[N]` / `inout T name[N]`, C++ references to
// arrays). So use only those built-ins here, write every literal as PL_REAL(...), define each
// function before its first use, and pass variants as bool arguments (a shader passes
// constants, which its compiler folds).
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

// (x / |x|, |x|); (0, 0, 0, m) when x has no direction (its largest component m is at most
// kMinComponent in size: |x| is within a factor sqrt(3) of m) or is not finite (m infinite or
// NaN). The division by the largest component first keeps dot() from overflowing (|x| near
// 1e20) or flushing to zero (|x| near 1e-20). A point light's distance comes from here too: one
// square root for both.
PL_FN vec4 safe_normalize_length(vec3 x) {
    real m = max(max(abs(x.x), abs(x.y)), abs(x.z));
    if (!(m > kMinComponent) || !all_finite(x)) return vec4(PL_REAL(0), PL_REAL(0), PL_REAL(0), m);
    vec3 s = x / m;
    real q = dot(s, s);  // in [1, 3]
    real r = inversesqrt(q);
    return vec4(s * r, m * (q * r));
}

// x / |x|; the zero vector when x has no direction or is not finite (safe_normalize_length).
PL_FN vec3 safe_normalize(vec3 x) {
    vec4 unit = safe_normalize_length(x);
    return vec3(unit.x, unit.y, unit.z);
}

// x^e for x > 0, and 0 for x <= 0 (also at e = 0: so shininess 0 is the limit of shininess
// going to 0 from above). pow() is only ever called with a positive base.
PL_FN real safe_pow(real x, real e) {
    return x > PL_REAL(0) ? pow(x, e) : PL_REAL(0);
}

// log(1 - d) for 0 <= d < 1 without forming 1 - d where that loses digits: the series
// -(d + d^2/2 + ... + d^K/K) below 1/16, the logarithm above. K = kLogSeriesTerms is what the
// precision needs: the first term left out is below (1/16)^K / (K + 1) of the sum, 8.5e-9 at
// K = 6 (float's unit roundoff is 6e-8: the shaders) and 3e-16 at K = 12 (double's is 1.1e-16:
// the reference). Six terms and not twelve in the shaders: the bench's eight lights at 1024x1024
// ran 24.1 ms against 26.1, one light 8.9 against 9.2 (bench/probes/jit_placement_probe, llvmpipe).
PL_CONST real kSeriesLimit = PL_REAL(0.0625);
PL_CONST int kLogSeriesTerms = PL_LOG_SERIES_TERMS;

PL_FN real log_one_minus(real d) {
    if (d >= kSeriesLimit) return log(PL_REAL(1) - d);
    real s = PL_REAL(1) / real(kLogSeriesTerms);
    for (int k = kLogSeriesTerms - 1; k >= 1; --k) s = PL_REAL(1) / real(k) + d * s;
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
PL_CONST int kRect = 3;

// The attenuation 1 / (k_c + k_l d + k_q d^2), written as (1 / k_c) / (1 + (k_l' + k_q' d) d)
// with k' = k / k_c: attenuation_folded gives (1 / k_c, k_l / k_c, k_q / k_c) once per light,
// and the weight is its x times falloff_at(its yz, d). The renderer computes it in double on
// the CPU and multiplies 1 / k_c into the light's colour products, so a fragment reads two
// values and not three, and divides once. Validation keeps k_c >= 1e-3; the floor here only
// makes the guard unconditional.
PL_CONST real kMinAttenuationDenominator = PL_REAL(1e-6);

PL_FN vec3 attenuation_folded(vec3 k) {
    real inverse = PL_REAL(1) / max(k.x, kMinAttenuationDenominator);
    return vec3(inverse, k.y * inverse, k.z * inverse);
}

PL_FN real falloff_at(vec2 k, real d) {
    return PL_REAL(1) / max(PL_REAL(1) + (k.x + k.y * d) * d, kMinAttenuationDenominator);
}

// The spot's cone at a direction whose cosine to the axis is c: 0 outside the outer cone, 1
// inside the inner, a smoothstep between (written out: GLSL's smoothstep is undefined when its
// edges meet). Equal cones are a hard edge. `scale` is spot_cone_scale's, once per light on the
// CPU: 1 / (cos_inner - cos_outer), or 0 for a hard edge (cones closer than 1e-7).
PL_FN real spot_cone_scale(real cos_inner, real cos_outer) {
    real width = cos_inner - cos_outer;
    return width > PL_REAL(1e-7) ? PL_REAL(1) / width : PL_REAL(0);
}

PL_FN real spot_cone(real c, real cos_outer, real scale) {
    if (!(scale > PL_REAL(0))) return c >= cos_outer ? PL_REAL(1) : PL_REAL(0);
    real t = min(max((c - cos_outer) * scale, PL_REAL(0)), PL_REAL(1));
    return t * t * (PL_REAL(3) - PL_REAL(2) * t);
}

// --- Rectangle lights -----------------------------------------------------------------------
// A rectangle with centre c and full edge vectors u and v, emitting from the side of u x v only.
// Each term is the point light's integrated over the rectangle's solid angle as seen from p:
//   ambient  s_a m_a  ∫ dω                         over all of it (from its emitting side),
//   diffuse  s_d m_d  ∫ n.ω dω                     over the part above the surface (n.ω > 0),
//   specular s_s m_s  ∫ max(r_v.ω, 0)^sh dω        over that part, r_v = 2n(n.v) - v,
// in closed form: the polygon (corners relative to p) is clipped to the half-spaces, then the
// solid angle is a sum of triangle angles (Van Oosterom and Strackee), ∫ n.ω dω Lambert's sum over
// the edges, and the axial moment ∫ (w.ω)^k dω Arvo's recurrence over k (SIGGRAPH 1995):
//   τ_0 = Ω,  τ_1 = -1/2 Σ_i Θ_i (w.e_i),
//   τ_k = ((k-1) τ_{k-2} - Σ_i (w.e_i) I_{k-1,i}) / (k+1),
//   I_j,i = ∫_0^Θ_i (w.u(t))^j dt along edge i's arc u(t) from corner a to corner b:
//   I_0 = Θ, I_1 = [-(w.u')]_0^Θ, I_j = ((j-1) R^2 I_{j-2} - [(w.u)^{j-1} (w.u')]_0^Θ) / j,
//   R^2 = (w.a)^2 + (w.u'(0))^2, u' = e x u,
// e_i the unit normal of edge i's great circle (a_i x b_i, the corners counter-clockwise seen
// from p). Above k = 128, and between integers, the same integral as one over the boundary
// (Green's theorem about w; see axial_moment_boundary), whose cost does not grow with k.
// Compiled in the shaders only where a scene has a rectangle light (RECT_LIGHTS); always in C++.
#if defined(RECT_LIGHTS) || defined(PL_CPP)
PL_CONST int kMaxPolygon = 6;  // a quadrilateral clipped by two planes through p
// Exponents the recurrence takes (integers up to this); above, and between integers, the
// boundary integral.
PL_CONST int kMaxRecurrence = 128;
PL_CONST real kRectPlaneGuard = PL_REAL(1e-5);
PL_CONST real kTwoPi = PL_REAL(6.283185307179586);

// Keeps the part of the polygon (corners relative to p) where dot(w, x) >= 0: Sutherland-Hodgman
// against a plane through p. A convex polygon gains at most one corner.
PL_FN int clip_polygon(PL_INOUT_ARRAY(vec3, poly, 6), int count, vec3 w) {
    vec3 kept[6];
    int n = 0;
    for (int i = 0; i < count; ++i) {
        vec3 a = poly[i];
        vec3 b = poly[(i + 1) % count];
        real da = dot(w, a);
        real db = dot(w, b);
        if (da >= PL_REAL(0) && n < kMaxPolygon) {
            kept[n] = a;
            n = n + 1;
        }
        if ((da >= PL_REAL(0)) != (db >= PL_REAL(0)) && n < kMaxPolygon) {
            kept[n] = a + (da / (da - db)) * (b - a);
            n = n + 1;
        }
    }
    for (int i = 0; i < n; ++i) poly[i] = kept[i];
    return n;
}

// The solid angle of a convex polygon of unit corners: its fan's triangles, each
// 2 atan(a.(b x c), 1 + a.b + a.c + b.c).
PL_FN real polygon_solid_angle(PL_IN_ARRAY(vec3, poly, 6), int count) {
    real omega = PL_REAL(0);
    for (int i = 1; i + 1 < count; ++i) {
        vec3 a = poly[0];
        vec3 b = poly[i];
        vec3 c = poly[i + 1];
        real num = dot(a, cross(b, c));
        real den = PL_REAL(1) + dot(a, b) + dot(a, c) + dot(b, c);
        // atan(0, 0) is undefined in GLSL: a degenerate triangle adds nothing.
        if (num != PL_REAL(0) || den != PL_REAL(0)) omega = omega + PL_REAL(2) * atan(num, den);
    }
    return abs(omega);
}

// One edge of a polygon of unit corners, a to b, as the axial moments see it about the axis w:
// the unit normal of its great circle (zero for a zero edge), its angle, and the height w.u(t)
// at its start and its rate there (u' = e x u).
struct EdgeArc {
    vec3 e;
    real theta;
    real ca;
    real cb;
};

PL_FN EdgeArc edge_arc(vec3 a, vec3 b, vec3 w) {
    EdgeArc arc;
    vec3 axb = cross(a, b);
    real s = sqrt(dot(axb, axb));
    real c = dot(a, b);
    arc.theta = s > PL_REAL(0) || c != PL_REAL(0) ? atan(s, c) : PL_REAL(0);  // a zero corner: no edge
    arc.e = s > PL_REAL(1e-30) ? axb / s : vec3(PL_REAL(0));
    arc.ca = dot(w, a);
    arc.cb = dot(w, cross(arc.e, a));
    return arc;
}

// 16-point Gauss-Legendre on [-1, 1]: node and weight i of the positive half (i in 0..7).
PL_FN vec2 gauss_legendre_16(int i) {
    if (i == 0) return vec2(PL_REAL(0.0950125098376374), PL_REAL(0.1894506104550685));
    if (i == 1) return vec2(PL_REAL(0.2816035507792589), PL_REAL(0.1826034150449236));
    if (i == 2) return vec2(PL_REAL(0.4580167776572274), PL_REAL(0.1691565193950025));
    if (i == 3) return vec2(PL_REAL(0.6178762444026438), PL_REAL(0.1495959888165767));
    if (i == 4) return vec2(PL_REAL(0.7554044083550030), PL_REAL(0.1246289712555339));
    if (i == 5) return vec2(PL_REAL(0.8656312023878318), PL_REAL(0.0951585116824928));
    if (i == 6) return vec2(PL_REAL(0.9445750230732326), PL_REAL(0.0622535239386479));
    return vec2(PL_REAL(0.9894009349916499), PL_REAL(0.0271524594117541));
}

// ∫_lo^hi (1 - z^(e+1)) / (1 - z^2) dt with z = r cos(t - peak), by 16-point Gauss-Legendre.
PL_FN real lobe_panel(real lo, real hi, real r, real peak, real e) {
    if (!(hi > lo)) return PL_REAL(0);
    real mid = PL_REAL(0.5) * (lo + hi);
    real half_width = PL_REAL(0.5) * (hi - lo);
    real sum = PL_REAL(0);
    for (int i = 0; i < 16; ++i) {
        vec2 gw = gauss_legendre_16(i < 8 ? i : i - 8);
        real t = mid + (i < 8 ? gw.x : -gw.x) * half_width;
        real c = cos(t - peak);
        real z = min(max(r * c, PL_REAL(0)), PL_REAL(1));
        real one_minus_z2 = PL_REAL(1) - z * z;
        // Near z = 1 the ratio tends to (e + 1) / 2.
        real g = one_minus_z2 > PL_REAL(1e-7) ? (PL_REAL(1) - pow(z, e + PL_REAL(1))) / one_minus_z2
                                             : PL_REAL(0.5) * (e + PL_REAL(1));
        sum = sum + gw.y * g;
    }
    return sum * half_width;
}

// ∫ max(w.ω, 0)^e dω for any e >= 0 as a boundary integral (Green's theorem around w, dσ = dz dφ):
//   τ = (2π [w inside] + Σ_i (Δφ_i - (w.e_i) J_i)) / (e + 1),
//   J_i = ∫_0^Θ_i (1 - z^(e+1)) / (1 - z^2) dt along edge i, z = w.u(t) = R cos(t - t*),
// Δφ_i the edge's turn of azimuth about w (the part 1/(1 - z^2), in closed form). J's integrand
// is smooth but narrows to 1/sqrt(e) about the edge's point nearest w, so it is integrated in
// panels split there. The cost does not grow with e. For the polygon as axial_moment takes it.
PL_FN real axial_moment_boundary(PL_IN_ARRAY(vec3, poly, 6), int count, vec3 w, real e) {
    real sum = PL_REAL(0);
    bool inside = true;
    real width = PL_REAL(1) / sqrt(e + PL_REAL(1));
    for (int i = 0; i < count; ++i) {
        vec3 a = poly[i];
        vec3 b = poly[(i + 1) % count];
        EdgeArc arc = edge_arc(a, b, w);
        if (!(dot(arc.e, arc.e) > PL_REAL(0))) continue;  // a zero edge
        real theta = arc.theta;
        real we = dot(w, arc.e);
        if (!(we < PL_REAL(0))) inside = false;
        real r = sqrt(arc.ca * arc.ca + arc.cb * arc.cb);
        real peak = r > PL_REAL(0) ? atan(arc.cb, arc.ca) : PL_REAL(0);
        // Δφ: the corners projected onto the plane across w.
        vec3 pa = a - dot(w, a) * w;
        vec3 pb = b - dot(w, b) * w;
        real turn_y = dot(w, cross(pa, pb));
        real turn_x = dot(pa, pb);
        real turn = turn_y != PL_REAL(0) || turn_x != PL_REAL(0) ? atan(turn_y, turn_x) : PL_REAL(0);
        // Panels: [0, Θ] split at t* +- width and t* +- 6 width.
        real cuts[6];
        cuts[0] = PL_REAL(0);
        cuts[1] = min(max(peak - PL_REAL(6) * width, PL_REAL(0)), theta);
        cuts[2] = min(max(peak - width, PL_REAL(0)), theta);
        cuts[3] = min(max(peak + width, PL_REAL(0)), theta);
        cuts[4] = min(max(peak + PL_REAL(6) * width, PL_REAL(0)), theta);
        cuts[5] = theta;
        real j = PL_REAL(0);
        for (int k = 0; k < 5; ++k) j = j + lobe_panel(cuts[k], cuts[k + 1], r, peak, e);
        sum = sum + turn - we * j;
    }
    return ((inside ? kTwoPi : PL_REAL(0)) + sum) / (e + PL_REAL(1));
}

// ∫ max(w.ω, 0)^top dω over a convex polygon of unit corners, counter-clockwise seen from the
// origin, already clipped to w.x >= 0, omega its solid angle, by Arvo's recurrence over k = 0..top.
PL_FN real axial_moment_recurrence(PL_IN_ARRAY(vec3, poly, 6), int count, vec3 w, real omega, int top) {
    real we[6];     // w.e_i
    real ca[6];     // w.a_i: (w.u)(0)
    real cb[6];     // w.(e_i x a_i): (w.u')(0)
    real r2[6];     // ca^2 + cb^2
    real fe[6];     // w.b_i: (w.u)(Θ)
    real ge[6];     // w.(e_i x b_i): (w.u')(Θ)
    real i2[6];     // I_{j-2}
    real i1[6];     // I_{j-1}
    real pfe[6];    // fe^{j-1}
    real pca[6];    // ca^{j-1}
    real lambert = PL_REAL(0);
    for (int i = 0; i < count; ++i) {
        vec3 a = poly[i];
        vec3 b = poly[(i + 1) % count];
        EdgeArc arc = edge_arc(a, b, w);
        real theta = arc.theta;
        vec3 ei = arc.e;
        we[i] = dot(w, ei);
        ca[i] = arc.ca;
        cb[i] = arc.cb;
        r2[i] = ca[i] * ca[i] + cb[i] * cb[i];
        fe[i] = dot(w, b);
        ge[i] = dot(w, cross(ei, b));
        i2[i] = theta;             // I_0
        i1[i] = cb[i] - ge[i];     // I_1 = (w.u')(0) - (w.u')(Θ)
        pfe[i] = fe[i];
        pca[i] = ca[i];
        lambert = lambert - PL_REAL(0.5) * theta * we[i];
    }
    // The recurrence up to k = top.
    if (top <= 0) return omega;
    real tau_m2 = omega;    // τ_{k-2}
    real tau_m1 = lambert;  // τ_{k-1}
    for (int k = 2; k <= top; ++k) {
        real edges = PL_REAL(0);
        for (int i = 0; i < count; ++i) {
            if (k >= 3) {
                // I_{k-1} from I_{k-3}: j = k - 1.
                real j = real(k - 1);
                real next = ((j - PL_REAL(1)) * r2[i] * i2[i] - (pfe[i] * ge[i] - pca[i] * cb[i])) / j;
                i2[i] = i1[i];
                i1[i] = next;
                pfe[i] = pfe[i] * fe[i];
                pca[i] = pca[i] * ca[i];
            }
            edges = edges + we[i] * i1[i];
        }
        real tau = (real(k - 1) * tau_m2 - edges) / real(k + 1);
        tau_m2 = tau_m1;
        tau_m1 = tau;
    }
    return max(tau_m1, PL_REAL(0));
}

// ∫ max(w.ω, 0)^e dω over a convex polygon of unit corners, counter-clockwise seen from the
// origin, already clipped to w.x >= 0; omega its solid angle; e >= 0. Integers up to
// kMaxRecurrence by Arvo's recurrence (cost linear in e), every other e by the boundary integral
// (cost independent of e); the two agree to 1e-13 where both apply.
PL_FN real axial_moment(PL_IN_ARRAY(vec3, poly, 6), int count, vec3 w, real omega, real e) {
    e = max(e, PL_REAL(0));
    if (e > real(kMaxRecurrence) || real(int(e)) != e) return max(axial_moment_boundary(poly, count, w, e), PL_REAL(0));
    return axial_moment_recurrence(poly, count, w, omega, int(e));
}

// A rectangle light's factors at p for unit (or zero) n and v, in light_factors' form: x the
// diffuse integral over Ω, y the specular one over Ω, z = Ω (so that z (s_a m_a + x s_d m_d +
// y s_s m_s) is the three integrals). All zero where p is not on the emitting side, or the
// rectangle has no area.
PL_FN vec3 rect_factors(vec3 centre, vec3 u, vec3 v_edge, vec3 p, vec3 n, vec3 v, real shininess,
                        bool with_specular) {
    vec3 normal = cross(u, v_edge);
    vec3 rel = centre - p;
    // In front of the emitting side by more than kRectPlaneGuard of the rectangle's size: on
    // (or within rounding of) the light's plane the corners' directions are coplanar and the
    // solid angle is ill-conditioned; there the light is seen edge-on, and gives nothing.
    real size = sqrt(sqrt(dot(normal, normal)));
    real height = dot(-rel, safe_normalize(normal));
    if (!(height > kRectPlaneGuard * size) || !all_finite(rel) || !all_finite(normal)) return vec3(PL_REAL(0));
    vec3 poly[6];
    poly[0] = rel - PL_REAL(0.5) * u - PL_REAL(0.5) * v_edge;
    poly[1] = poly[0] + u;
    poly[2] = poly[1] + v_edge;
    poly[3] = poly[0] + v_edge;
    vec3 unit[6];
    for (int i = 0; i < 4; ++i) unit[i] = safe_normalize(poly[i]);
    real omega = min(polygon_solid_angle(unit, 4), kTwoPi);  // a rectangle covers at most a hemisphere
    if (!(omega > PL_REAL(0))) return vec3(PL_REAL(0));
    // Above the surface.
    int count = clip_polygon(poly, 4, n);
    if (count < 3) return vec3(PL_REAL(0), PL_REAL(0), omega);
    for (int i = 0; i < count; ++i) unit[i] = safe_normalize(poly[i]);
    real diffuse = axial_moment(unit, count, n, polygon_solid_angle(unit, count), PL_REAL(1));
    real specular = PL_REAL(0);
    if (with_specular) {
        vec3 r = PL_REAL(2) * dot(n, v) * n - v;
        count = clip_polygon(poly, count, r);
        if (count >= 3 && dot(r, r) > PL_REAL(0.5)) {
            for (int i = 0; i < count; ++i) unit[i] = safe_normalize(poly[i]);
            specular = axial_moment(unit, count, r, polygon_solid_angle(unit, count), shininess);
        }
    }
    return vec3(max(diffuse, PL_REAL(0)) / omega, specular / omega, omega);
}

// The fast modes, in the same form. A grid of n x n point lights at the cells' centres, each
// the cell's area seen from p (its solid angle ΔΩ = area cos θ_L / d^2): every term a sum over
// the grid, the solid angle too.
PL_FN vec3 rect_grid_factors(vec3 centre, vec3 u, vec3 v_edge, vec3 p, vec3 n, vec3 v, real shininess,
                             bool with_specular, int grid) {
    vec3 normal = cross(u, v_edge);
    vec3 unit_normal = safe_normalize(normal);
    vec3 rel = centre - p;
    real size = sqrt(sqrt(dot(normal, normal)));
    if (!(dot(-rel, unit_normal) > kRectPlaneGuard * size) || !all_finite(rel) || !all_finite(normal)) {
        return vec3(PL_REAL(0));
    }
    int side = grid > 1 ? grid : 1;
    real cells = real(side);
    real cell_area = sqrt(dot(normal, normal)) / (cells * cells);
    vec3 corner = rel - PL_REAL(0.5) * u - PL_REAL(0.5) * v_edge;
    real omega = PL_REAL(0);
    real diffuse = PL_REAL(0);
    real specular = PL_REAL(0);
    for (int i = 0; i < side; ++i) {
        for (int j = 0; j < side; ++j) {
            vec3 d = corner + ((real(i) + PL_REAL(0.5)) / cells) * u + ((real(j) + PL_REAL(0.5)) / cells) * v_edge;
            vec3 l = safe_normalize(d);
            real d2 = dot(d, d);
            real cos_light = -dot(unit_normal, l);
            if (!(cos_light > PL_REAL(0)) || !(d2 > PL_REAL(0))) continue;
            real dw = cell_area * cos_light / d2;
            vec2 f = phong_factors(n, l, v, shininess, false, true);
            omega = omega + dw;
            diffuse = diffuse + dw * f.x;
            specular = specular + (with_specular ? dw * f.y : PL_REAL(0));
        }
    }
    if (!(omega > PL_REAL(0))) return vec3(PL_REAL(0));
    return vec3(diffuse / omega, specular / omega, omega);
}

// The representative point: the ambient and diffuse integrals exact; the highlight that of a
// point light at the rectangle's point nearest the reflected view ray r_v, its power scaled by
// min(Ω above the surface, 2π / (sh + 1)) - the lobe's own solid angle, so that a light wider
// than the lobe gives the whole lobe's energy and a smaller one the point light's.
PL_FN vec3 rect_point_factors(vec3 centre, vec3 u, vec3 v_edge, vec3 p, vec3 n, vec3 v, real shininess,
                              bool with_specular) {
    vec3 exact = rect_factors(centre, u, v_edge, p, n, v, shininess, false);
    if (!(exact.z > PL_REAL(0)) || !with_specular) return exact;
    vec3 r = PL_REAL(2) * dot(n, v) * n - v;
    vec3 unit_normal = safe_normalize(cross(u, v_edge));
    vec3 rel = centre - p;
    real height = dot(-rel, unit_normal);  // > 0: p is in front
    real towards = -dot(r, unit_normal);
    // Where r_v meets the light's plane; a ray leaving it: the point along r_v at the centre's
    // distance, dropped onto the plane.
    vec3 hit = towards > PL_REAL(1e-6) ? (height / towards) * r : sqrt(dot(rel, rel)) * r;
    vec3 local = hit - rel;
    local = local - dot(local, unit_normal) * unit_normal;
    real uu = max(dot(u, u), PL_REAL(1e-30));
    real vv = max(dot(v_edge, v_edge), PL_REAL(1e-30));
    real a = min(max(dot(local, u) / uu, PL_REAL(-0.5)), PL_REAL(0.5));
    real b = min(max(dot(local, v_edge) / vv, PL_REAL(-0.5)), PL_REAL(0.5));
    vec3 l = safe_normalize(rel + a * u + b * v_edge);
    vec2 f = phong_factors(n, l, v, shininess, false, true);
    // Ω of the part above the surface.
    vec3 poly[6];
    poly[0] = rel - PL_REAL(0.5) * u - PL_REAL(0.5) * v_edge;
    poly[1] = poly[0] + u;
    poly[2] = poly[1] + v_edge;
    poly[3] = poly[0] + v_edge;
    int count = clip_polygon(poly, 4, n);
    vec3 unit[6];
    for (int i = 0; i < count; ++i) unit[i] = safe_normalize(poly[i]);
    real above = count >= 3 ? polygon_solid_angle(unit, count) : PL_REAL(0);
    real lobe = kTwoPi / (max(shininess, PL_REAL(0)) + PL_REAL(1));
    return vec3(exact.x, f.y * min(above, lobe) / exact.z, exact.z);
}

// A rect light in the chosen mode: kRectExact, kRectPoint or kRectGrid (n x n).
PL_CONST int kRectExact = 0;
PL_CONST int kRectPoint = 1;
PL_CONST int kRectGrid = 2;

PL_FN vec3 rect_mode_factors(int mode, int grid, vec3 centre, vec3 u, vec3 v_edge, vec3 p, vec3 n, vec3 v,
                             real shininess, bool with_specular) {
    if (mode == kRectPoint) return rect_point_factors(centre, u, v_edge, p, n, v, shininess, with_specular);
    if (mode == kRectGrid) return rect_grid_factors(centre, u, v_edge, p, n, v, shininess, with_specular, grid);
    return rect_factors(centre, u, v_edge, p, n, v, shininess, with_specular);
}
#endif

// One light at surface point p with unit (or zero) n and v: x the diffuse factor, y the
// specular factor, z the light's weight (attenuation times cone; 1 for a directional light),
// which multiplies all three of its terms. `axis`: the light's direction, unit length (towards
// the light: for a spot, from what it lights back to it). `k`: attenuation_folded's (the shaders
// pass 1 for its x, having multiplied it into the colour products); `cone_scale`:
// spot_cone_scale's. A point exactly at a point light has no l: no diffuse, no highlight.
// `with_specular` false skips the power (a specular term that is off or black).
// A rect light (`position` its centre, edge_u and edge_v its edges) is drawn in rect_mode
// (kRectExact, kRectPoint, kRectGrid with rect_grid x rect_grid points); its highlight is the
// Phong lobe about r_v whatever `blinn` says.
PL_FN vec3 light_factors(int type, vec3 position, vec3 axis, vec3 k, real cos_outer, real cone_scale, vec3 edge_u,
                         vec3 edge_v, int rect_mode, int rect_grid, vec3 p, vec3 n, vec3 v, real shininess,
                         bool blinn, bool stable, bool with_specular) {
#if defined(RECT_LIGHTS) || defined(PL_CPP)
    if (type == kRect) {
        return rect_mode_factors(rect_mode, rect_grid, position, edge_u, edge_v, p, n, v, shininess, with_specular);
    }
#endif
    vec3 l = axis;
    real weight = PL_REAL(1);
    if (type != kDirectional) {
        vec4 to_light = safe_normalize_length(position - p);
        l = vec3(to_light.x, to_light.y, to_light.z);
        weight = k.x * falloff_at(vec2(k.y, k.z), to_light.w);
        if (type == kSpot) weight = weight * spot_cone(dot(l, axis), cos_outer, cone_scale);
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

#if defined(EXACT_TORUS) || defined(PL_CPP)
// The exact torus (Quality::exact_torus): the ring of radius `ring` about the z axis, in the xy
// plane, and the tube of radius `tube` about it (core/geometry/mesh.hpp's torus). Its distance
// function is |g(p)| - tube with g(p) = p - ring (p.x, p.y, 0) / |(p.x, p.y)|: from the ring's
// nearest point to p, so g is also the outward normal at the surface point nearest p.
PL_FN vec3 torus_gradient(vec3 p, real ring) {
    real rho = sqrt(p.x * p.x + p.y * p.y);
    real s = rho > kMinComponent ? PL_REAL(1) - ring / rho : PL_REAL(0);
    return vec3(p.x * s, p.y * s, p.z);
}

// The most one step may move the point, in the tube's radii (kTorusMaxStep), and the last step
// that counts as settled (kTorusSettled): the triangle's point lies within its sagittas of the
// surface (about 0.06 of the tube's radius at level 2, 0.02 at level 3), and from there Newton's
// steps shrink quadratically.
PL_CONST real kTorusMaxStep = PL_REAL(0.5);
PL_CONST real kTorusSettled = PL_REAL(1e-3);

// `steps` of Newton's method on the distance along the ray o + t d, from t (the triangle's
// point): (t, 1) where every step was taken (none grazing, none over kTorusMaxStep tube radii)
// and the last within kTorusSettled of them; else (the t given, 0). Object space; d need not be
// of unit length (the steps are measured in object units).
PL_FN vec2 torus_newton(vec3 o, vec3 d, real t, int steps, real ring, real tube) {
    real length_d = sqrt(dot(d, d));
    real moved = t;
    real last = PL_REAL(0);
    bool settled = length_d > kMinComponent;
    for (int k = 0; k < steps; ++k) {
        vec3 g = torus_gradient(o + moved * d, ring);
        real length_g = sqrt(dot(g, g));
        real slope = dot(g, d);  // the distance's rate along t, times length_g
        settled = settled && length_g > kMinComponent && abs(slope) > PL_REAL(1e-4) * length_g * length_d;
        real step = settled ? -(length_g - tube) * length_g / slope : PL_REAL(0);
        last = abs(step) * length_d;
        settled = settled && last <= kTorusMaxStep * tube;
        if (settled) moved = moved + step;
    }
    settled = settled && last <= kTorusSettled * tube;
    return settled ? vec2(moved, PL_REAL(1)) : vec2(t, PL_REAL(0));
}
#endif

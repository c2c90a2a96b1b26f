// Rectangle lights in phong_model.glsl (compiled here as Model<double>): the closed forms
// (solid angle, Lambert's polygon sum, Arvo's axial moments after clipping) against adaptive
// quadrature over the rectangle and a seeded Monte Carlo, the point-light limit, the extremes,
// and the accuracy budget's choice among the modes (rect_budget.hpp).
#include "renderer/reference/phong_reference.hpp"

#include "core/imaging/image_compare.hpp"
#include "renderer/reference/rect_budget.hpp"
#include "renderer/reference/reference_renderer.hpp"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <cmath>
#include <functional>
#include <utility>
#include <random>

namespace phonglab {
namespace {

using M = Model<double>;
using V = glm::dvec3;

struct Rect {
    V centre, u, v;
};

// ∫ g(ω) dω over the rectangle seen from p (its emitting side), as an integral over its area:
// dω = (n_L . (p - q)) / |p - q|^3 dA. Adaptive: a cell's 10x10 Gauss-Legendre product rule
// against its four quarters', until they agree to `tolerance` relative (or 12 levels deep).
double gauss_x(int i) {
    static const double x[10] = {-0.9739065285171717, -0.8650633666889845, -0.6794095682990244,
                                 -0.4333953941292472, -0.1488743389816312, 0.1488743389816312,
                                 0.4333953941292472,  0.6794095682990244,  0.8650633666889845,
                                 0.9739065285171717};
    return x[i];
}
double gauss_w(int i) {
    static const double w[10] = {0.0666713443086881, 0.1494513491505806, 0.2190863625159820,
                                 0.2692667193099963, 0.2955242247147529, 0.2955242247147529,
                                 0.2692667193099963, 0.2190863625159820, 0.1494513491505806,
                                 0.0666713443086881};
    return w[i];
}

double cell_rule(const std::function<double(double, double)>& f, double s0, double s1, double t0, double t1) {
    double sum = 0.0;
    for (int i = 0; i < 10; ++i) {
        for (int j = 0; j < 10; ++j) {
            const double s = 0.5 * (s0 + s1) + 0.5 * (s1 - s0) * gauss_x(i);
            const double t = 0.5 * (t0 + t1) + 0.5 * (t1 - t0) * gauss_x(j);
            sum += gauss_w(i) * gauss_w(j) * f(s, t);
        }
    }
    return sum * 0.25 * (s1 - s0) * (t1 - t0);
}

double adaptive(const std::function<double(double, double)>& f, double s0, double s1, double t0, double t1,
                double whole, double tolerance, int depth) {
    const double sm = 0.5 * (s0 + s1), tm = 0.5 * (t0 + t1);
    const double q[4] = {cell_rule(f, s0, sm, t0, tm), cell_rule(f, sm, s1, t0, tm), cell_rule(f, s0, sm, tm, t1),
                         cell_rule(f, sm, s1, tm, t1)};
    const double parts = q[0] + q[1] + q[2] + q[3];
    if (depth >= 12 || std::abs(parts - whole) <= tolerance) return parts;
    return adaptive(f, s0, sm, t0, tm, q[0], tolerance / 2, depth + 1) +
           adaptive(f, sm, s1, t0, tm, q[1], tolerance / 2, depth + 1) +
           adaptive(f, s0, sm, tm, t1, q[2], tolerance / 2, depth + 1) +
           adaptive(f, sm, s1, tm, t1, q[3], tolerance / 2, depth + 1);
}

// Over the part s0 <= s <= 1 of the rectangle (s along u from its corner centre - u/2 - v/2).
double integrate(const Rect& r, const V& p, const std::function<double(const V&)>& g, double tolerance,
                 double s0 = 0.0) {
    const V normal = glm::cross(r.u, r.v);
    const V corner = r.centre - 0.5 * r.u - 0.5 * r.v;
    const auto f = [&](double s, double t) {
        const V d = corner + s * r.u + t * r.v - p;
        const double len = std::sqrt(glm::dot(d, d));
        return g(d / len) * glm::dot(normal, -d) / (len * len * len);
    };
    const double whole = cell_rule(f, s0, 1, 0, 1);
    return adaptive(f, s0, 1, 0, 1, whole, tolerance * std::max(std::abs(whole), 1e-300), 0);
}

struct Closed {
    double ambient, diffuse, specular;  // Ω, ∫ n.ω, ∫ max(r.ω, 0)^sh (above the surface)
};

Closed closed_form(const Rect& r, const V& p, const V& n, const V& view, double shininess) {
    const V f = M::rect_factors(r.centre, r.u, r.v, p, M::safe_normalize(n), M::safe_normalize(view), shininess, true);
    return {f.z, f.x * f.z, f.y * f.z};
}

V reflected(const V& n, const V& view) {
    const V nn = glm::normalize(n), vv = glm::normalize(view);
    return 2.0 * glm::dot(nn, vv) * nn - vv;
}

// The rectangle of the smooth cases, its edges in the order that makes u x v point at the
// surface point (the origin): the side it emits from.
Rect smooth_case() {
    const Rect rect{{0.3, 2.0, 0.4}, {1.2, 0.0, 0.1}, {0.0, 0.2, 0.9}};
    const bool towards = glm::dot(glm::cross(rect.u, rect.v), -rect.centre) > 0;
    return {rect.centre, towards ? rect.u : rect.v, towards ? rect.v : rect.u};
}

// A rectangle whose every direction from p lies above the surface and within 90 degrees of r:
// the integrands are smooth, so quadrature converges to 1e-12 and the closed forms must agree
// to 1e-9 relative.
TEST(RectLight, ClosedFormsMatchQuadratureTo1e9WhereNothingIsClipped) {
    const V p{0.0, 0.0, 0.0}, n{0.1, 1.0, 0.05}, view{-0.3, 1.0, 0.2};
    const Rect facing = smooth_case();
    const V r = reflected(n, view);
    ASSERT_GT(glm::dot(glm::cross(facing.u, facing.v), p - facing.centre), 0.0);
    for (const double sh : {0.0, 1.0, 2.0, 3.0, 8.0, 17.0, 64.0, 200.0, 512.0}) {
        const Closed c = closed_form(facing, p, n, view, sh);
        const double ambient = integrate(facing, p, [](const V&) { return 1.0; }, 1e-13);
        const double diffuse = integrate(facing, p, [&](const V& w) { return glm::dot(glm::normalize(n), w); }, 1e-13);
        const double specular =
            integrate(facing, p, [&](const V& w) { return std::pow(std::max(glm::dot(r, w), 0.0), sh); }, 1e-13);
        EXPECT_NEAR(c.ambient, ambient, 1e-9 * ambient) << "sh " << sh;
        EXPECT_NEAR(c.diffuse, diffuse, 1e-9 * diffuse) << "sh " << sh;
        EXPECT_NEAR(c.specular, specular, 1e-9 * specular) << "sh " << sh;
    }
}

// The polygon rect_factors integrates the highlight over, for the smooth case: the rectangle
// seen from the origin, clipped to r_v.
struct Clipped {
    V unit[6];
    int count = 0;
    double omega = 0.0;
};

Clipped clipped_towards(const Rect& rect, const V& w) {
    Clipped c;
    V poly[6] = {rect.centre - 0.5 * rect.u - 0.5 * rect.v, rect.centre + 0.5 * rect.u - 0.5 * rect.v,
                 rect.centre + 0.5 * rect.u + 0.5 * rect.v, rect.centre - 0.5 * rect.u + 0.5 * rect.v, V(0), V(0)};
    c.count = M::clip_polygon(poly, 4, w);
    for (int i = 0; i < c.count; ++i) c.unit[i] = M::safe_normalize(poly[i]);
    c.omega = M::polygon_solid_angle(c.unit, c.count);
    return c;
}

// Above k = 128, and between integers, the axial moment is the boundary integral (Green's
// theorem about w). Where both apply it agrees with Arvo's recurrence to 1e-12 relative, the
// lobe inside the rectangle or off to one side.
TEST(RectLight, TheBoundaryIntegralIsTheRecurrence) {
    const Rect facing = smooth_case();
    const V n{0.1, 1.0, 0.05}, view{-0.3, 1.0, 0.2};
    for (const V& w : {reflected(n, view), glm::normalize(facing.centre)}) {
        const Clipped c = clipped_towards(facing, w);
        for (const int k : {0, 1, 2, 3, 8, 64, 128, 300, 512}) {
            const double recurrence = M::axial_moment_recurrence(c.unit, c.count, w, c.omega, k);
            const double boundary = M::axial_moment_boundary(c.unit, c.count, w, double(k));
            EXPECT_NEAR(boundary, recurrence, 1e-12 * recurrence) << "k " << k;
        }
    }
}

// Non-integer and large exponents against the quadrature: within 1e-9 relative.
TEST(RectLight, NonIntegerAndLargeExponentsMatchQuadrature) {
    const V p{0.0, 0.0, 0.0}, n{0.1, 1.0, 0.05}, view{-0.3, 1.0, 0.2};
    const Rect facing = smooth_case();
    const V r = reflected(n, view);
    for (const double sh : {0.5, 1.5, 10.5, 63.5, 129.0, 777.7, 1000.0}) {
        const double expected =
            integrate(facing, p, [&](const V& w) { return std::pow(std::max(glm::dot(r, w), 0.0), sh); }, 1e-13);
        EXPECT_NEAR(closed_form(facing, p, n, view, sh).specular, expected, 1e-9 * expected) << "sh " << sh;
    }
}

// At shininess 1e4 and 1e5 the lobe is 0.6 and 0.2 degrees wide: aimed inside the rectangle,
// far from its edges, the moment is the whole lobe's 2π / (sh + 1); aimed at an edge's middle,
// exactly half of it (a great circle through w halves z^sh). In double and in float.
TEST(RectLight, AtHugeExponentsTheLobeIsWholeInsideAndHalfOnAnEdge) {
    const Rect facing = smooth_case();
    const V corner = facing.centre - 0.5 * facing.u - 0.5 * facing.v;
    const V inside = glm::normalize(facing.centre);
    const V on_edge = glm::normalize(corner + 0.5 * facing.v);  // the middle of the edge from the corner along v
    for (const double sh : {1e4, 1e5}) {
        const Clipped whole = clipped_towards(facing, inside);
        EXPECT_NEAR(M::axial_moment(whole.unit, whole.count, inside, whole.omega, sh) * (sh + 1) / (2 * 3.14159265358979323846),
                    1.0, 1e-9) << "sh " << sh;
        const Clipped half = clipped_towards(facing, on_edge);
        EXPECT_NEAR(M::axial_moment(half.unit, half.count, on_edge, half.omega, sh) * (sh + 1) / 3.14159265358979323846,
                    1.0, 1e-6) << "sh " << sh;
        glm::vec3 unit_f[6];
        for (int i = 0; i < whole.count; ++i) unit_f[i] = glm::vec3(whole.unit[i]);
        const float f = Model<float>::axial_moment(unit_f, whole.count, glm::vec3(inside), float(whole.omega), float(sh));
        EXPECT_NEAR(double(f) * (sh + 1) / (2 * 3.14159265358979323846), 1.0, 1e-4) << "float, sh " << sh;
    }
}

// In float (the GPU's arithmetic) the closed forms keep their absolute accuracy: within 1e-6 of
// the solid angle of double's over sh 0 to 1e5. (The recurrence's relative accuracy goes where τ
// is tiny: the sum alternates, so a lobe far from the rectangle comes out as rounding, ~1e-7 Ω.)
TEST(RectLight, FloatKeepsTheRecurrencesAbsoluteAccuracy) {
    const glm::dvec3 c{0.3, 2.0, 0.4}, n{0.1, 1.0, 0.05}, view{-0.3, 1.0, 0.2};
    glm::dvec3 u{0.0, 0.2, 0.9}, v{1.2, 0.0, 0.1};
    if (glm::dot(glm::cross(u, v), -c) < 0) std::swap(u, v);
    for (const double sh : {0.0, 1.0, 8.0, 64.0, 128.0, 255.5, 512.0, 1e4, 1e5}) {
        const V d = M::rect_factors(c, u, v, V(0.0), glm::normalize(n), glm::normalize(view), sh, true);
        const glm::vec3 f = Model<float>::rect_factors(glm::vec3(c), glm::vec3(u), glm::vec3(v), glm::vec3(0.0f),
                                                       glm::vec3(glm::normalize(n)), glm::vec3(glm::normalize(view)),
                                                       float(sh), true);
        EXPECT_NEAR(double(f.y) * double(f.z), d.y * d.z, 1e-6 * d.z) << "sh " << sh;
        EXPECT_NEAR(double(f.x) * double(f.z), d.x * d.z, 1e-6 * d.z) << "sh " << sh;
    }
}

// The solid angle of a 2a x 2b rectangle seen from distance d on its axis:
// 4 asin(ab / sqrt((a^2 + d^2)(b^2 + d^2))).
TEST(RectLight, SolidAngleOnTheAxisHasItsClosedForm) {
    for (const double d : {1e-3, 0.1, 1.0, 10.0, 1e4}) {
        const double a = 0.5, b = 1.5;
        const Rect rect{{0.0, 0.0, d}, {0.0, 2 * b, 0.0}, {2 * a, 0.0, 0.0}};  // u x v = -z: towards p
        const Closed c = closed_form(rect, V(0.0), {0.0, 0.0, 1.0}, {0.0, 0.0, 1.0}, 1.0);
        const double expected = 4.0 * std::asin(a * b / std::sqrt((a * a + d * d) * (b * b + d * d)));
        EXPECT_NEAR(c.ambient, expected, 1e-12 * expected) << "d " << d;
    }
}

// A rectangle straddling the surface's plane y = 0 along one of its own lines (s = 0.4): the
// closed forms clip it; the quadrature integrates the part above, smooth, to 1e-12.
TEST(RectLight, ThePartBelowTheSurfaceIsClippedExactly) {
    const Rect rect{{0.0, 0.2, 1.5}, {0.0, 2.0, 0.0}, {1.6, 0.0, 0.0}};  // u x v = -z; y from -0.8 to 1.2
    const V p{0.0, 0.0, 0.0}, n{0.0, 1.0, 0.0}, view{0.0, 0.3, -1.0};
    const V r = reflected(n, view);
    for (const double sh : {1.0, 4.0, 30.0}) {
        const Closed c = closed_form(rect, p, n, view, sh);
        const double diffuse = integrate(rect, p, [&](const V& w) { return w.y; }, 1e-13, 0.4);
        const double specular =
            integrate(rect, p, [&](const V& w) { return std::pow(std::max(glm::dot(r, w), 0.0), sh); }, 1e-13, 0.4);
        EXPECT_NEAR(c.diffuse, diffuse, 1e-9 * diffuse) << "sh " << sh;
        EXPECT_NEAR(c.specular, specular, 1e-9 * specular) << "sh " << sh;
        EXPECT_NEAR(c.ambient, integrate(rect, p, [](const V&) { return 1.0; }, 1e-13), 1e-9 * c.ambient);
    }
}

// A seeded Monte Carlo over the rectangle's area, the integrands clipped as the model clips
// them: within four standard errors.
TEST(RectLight, SeededMonteCarloAgrees) {
    const Rect rect{{0.4, 1.0, 1.0}, {0.0, 1.5, -0.4}, {1.1, 0.0, 0.3}};
    const V p{0.0, 0.0, 0.0}, n{0.2, 1.0, 0.1}, view{0.5, 0.6, 1.0};
    const V nn = glm::normalize(n), r = reflected(n, view);
    const V normal = glm::cross(rect.u, rect.v);
    ASSERT_GT(glm::dot(normal, p - rect.centre), 0.0);
    const double area = std::sqrt(glm::dot(normal, normal));
    std::mt19937_64 rng(20261222);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const int samples = 400000;
    double sum[3] = {}, sum2[3] = {};
    for (int i = 0; i < samples; ++i) {
        const V q = rect.centre + (unit(rng) - 0.5) * rect.u + (unit(rng) - 0.5) * rect.v;
        const V d = q - p;
        const double len = std::sqrt(glm::dot(d, d));
        const V w = d / len;
        const double jac = glm::dot(normal, -d) / (len * len * len);  // dω per unit (s, t)
        const double above = glm::dot(nn, w) > 0 ? 1.0 : 0.0;
        const double v[3] = {jac, jac * std::max(glm::dot(nn, w), 0.0),
                             jac * above * std::pow(std::max(glm::dot(r, w), 0.0), 16.0)};
        for (int k = 0; k < 3; ++k) {
            sum[k] += v[k];
            sum2[k] += v[k] * v[k];
        }
    }
    (void)area;
    const Closed c = closed_form(rect, p, n, view, 16.0);
    const double got[3] = {c.ambient, c.diffuse, c.specular};
    for (int k = 0; k < 3; ++k) {
        const double mean = sum[k] / samples;
        const double error = std::sqrt((sum2[k] / samples - mean * mean) / samples);
        EXPECT_NEAR(got[k], mean, 4.0 * error) << "term " << k;
        EXPECT_GT(got[k], 0.0);
    }
}

// Shrunk about its centre with its colours scaled to keep colour x area, each term tends to a
// point light's at the centre with attenuation (0, 0, 1) times the emitter's cosine.
TEST(RectLight, ASmallRectangleIsAPointLightTimesTheEmittersCosine) {
    const V centre{0.7, 1.6, 1.1}, u0{0.0, 0.4, -0.9}, v0{1.0, 0.3, 0.0};
    const V p{0.0, 0.1, 0.0}, n{0.1, 1.0, 0.3}, view{0.2, 0.5, 1.0};
    const V nn = glm::normalize(n), vv = glm::normalize(view);
    const V normal = glm::cross(u0, v0);
    const double sign = glm::dot(normal, p - centre) > 0 ? 1.0 : -1.0;
    const V u = u0, v = sign > 0 ? v0 : -v0;
    const double cos_emitter = std::abs(glm::dot(glm::normalize(normal), glm::normalize(p - centre)));
    for (const double sh : {1.0, 8.0, 64.0}) {
        // 1 / d^2: k_c at its floor (1e-6 of the d^2 term, far below the tolerance).
        const V point = M::light_factors(M::kPoint, centre, V(0.0), M::attenuation_folded(V(0.0, 0.0, 1.0)), 0.0, 0.0,
                                         V(0.0), V(0.0), 0,
                                         1, p, nn, vv, sh, false, true, true);
        const double expected[3] = {point.z * cos_emitter, point.x * point.z * cos_emitter,
                                    point.y * point.z * cos_emitter};
        for (const double scale : {1e-2, 1e-3}) {
            const Rect small{centre, scale * u, scale * v};
            const double area = scale * scale * std::sqrt(glm::dot(normal, normal));
            const Closed c = closed_form(small, p, nn, vv, sh);
            const double got[3] = {c.ambient / area, c.diffuse / area, c.specular / area};
            for (int k = 0; k < 3; ++k) {
                // Relative O(scale^2); a term far below the ambient one (a highlight's tail,
                // 1e-29 at sh 64) to 1e-12 of that.
                const double tolerance = std::max(20.0 * scale * scale * expected[k], 1e-12 * expected[0]);
                EXPECT_NEAR(got[k], expected[k], tolerance)
                    << "sh " << sh << ", scale " << scale << ", term " << k;
            }
        }
    }
}

TEST(RectLight, NothingFromBehindOrWithoutArea) {
    const Rect rect{{0.0, 0.0, 2.0}, {0.0, 1.0, 0.0}, {1.0, 0.0, 0.0}};  // u x v = -z: lights z < 2
    const V n{0.0, 0.0, 1.0};
    EXPECT_GT(closed_form(rect, V(0.0), n, n, 8.0).ambient, 0.0);
    const Closed behind = closed_form(rect, V(0.0, 0.0, 3.0), -n, -n, 8.0);
    EXPECT_EQ(behind.ambient, 0.0);
    EXPECT_EQ(behind.diffuse, 0.0);
    const Rect line{rect.centre, rect.u, V(0.0)};
    EXPECT_EQ(closed_form(line, V(0.0), n, n, 8.0).ambient, 0.0);
    // The point on the light's plane: not in front of it.
    EXPECT_EQ(closed_form(rect, V(5.0, 0.0, 2.0), n, n, 8.0).ambient, 0.0);
}

}  // namespace
}  // namespace phonglab

namespace phonglab {
namespace {

// The extremes, in float and double: rectangles from 1e-20 to 1e20 across at distances from
// 1e-20 to 1e20, grazing and straddling, the point on the light's plane and on its corners,
// shininess 0 to 1e5: every factor finite and >= 0, the ambient one at most the hemisphere's 2π.
template <class T>
void expect_finite_everywhere() {
    using MT = Model<T>;
    using VT = glm::vec<3, T, glm::defaultp>;
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    const double sizes[] = {1e-20, 1e-6, 1.0, 1e6, 1e20};
    const double distances[] = {0.0, 1e-20, 1e-6, 1.0, 1e6, 1e20};
    const double exponents[] = {0.0, 0.5, 1.0, 7.3, 512.0, 1e3, 1e5};
    int checked = 0;
    for (const double size : sizes) {
        for (const double distance : distances) {
            for (int trial = 0; trial < 8; ++trial) {
                const VT u = VT(T(size * unit(rng)), T(size * unit(rng)), T(size * unit(rng)));
                const VT v = VT(T(size * unit(rng)), T(size * unit(rng)), T(size * unit(rng)));
                const VT centre = VT(T(distance * unit(rng)), T(distance * unit(rng)), T(distance * unit(rng)));
                const VT n = MT::safe_normalize(VT(T(unit(rng)), T(unit(rng)), T(unit(rng))));
                const VT view = MT::safe_normalize(VT(T(unit(rng)), T(unit(rng)), T(unit(rng))));
                // The point at the centre, at a corner, on the plane, and off it.
                const VT points[] = {VT(T(0)), centre, centre + T(0.5) * u + T(0.5) * v, centre + T(3) * u,
                                     centre + MT::cross(u, v)};
                for (const VT& p : points) {
                    for (const double sh : exponents) {
                        const VT f = MT::rect_factors(centre, u, v, p, n, view, T(sh), true);
                        for (int k = 0; k < 3; ++k) {
                            ASSERT_TRUE(std::isfinite(double(f[k])) && f[k] >= T(0))
                                << "size " << size << " distance " << distance << " sh " << sh << " factor " << k;
                        }
                        ASSERT_LE(double(f.z), 2.0 * 3.14159265358979 + 1e-3);
                        ++checked;
                    }
                }
            }
        }
    }
    EXPECT_EQ(checked, 5 * 6 * 8 * 5 * 7);
}

TEST(RectLight, FiniteAndNonNegativeAtTheExtremes) {
    expect_finite_everywhere<float>();
    expect_finite_everywhere<double>();
}

}  // namespace
}  // namespace phonglab


namespace phonglab {
namespace {

// The sphere under a side x side rect light 2 units away, facing it, with shininess sh.
Scene budget_scene(float side, float sh, double budget) {
    Scene scene;
    Light light;
    light.type = LightType::Rect;
    light.position = {0.0f, 1.6f, 1.2f};
    light.edge_u = {side, 0.0f, 0.0f};
    light.edge_v = {0.0f, -0.6f * side, 0.8f * side};
    light.ambient = glm::vec3(0.0f);
    light.diffuse = light.specular = glm::vec3(3.0f);
    scene.lights = {light};
    scene.material.shininess = sh;
    scene.quality.exact_sphere = true;
    scene.quality.max_error = budget;
    return scene;
}

// A budget takes the cheapest mode the probe measures within half of it, and what is drawn then
// stays within the budget against the truth; a budget no fast mode meets keeps the exact one.
TEST(RectBudget, TheCheapestModeWithinTheBudgetAndThePictureWithinIt) {
    const Scene loose = budget_scene(0.25f, 8.0f, 4.0);
    const RectChoice choice = choose_rect_mode(loose);
    EXPECT_NE(choice.mode, RectMode::Exact) << "a small light at sh 8 needs no exact integral for 4 levels";
    EXPECT_LE(choice.measured_error, 2.0);
    EXPECT_NEAR(rect_mode_error(loose, choice.mode, choice.grid), choice.measured_error, 1e-12);

    Scene truth_scene = loose;
    truth_scene.quality.max_error = 0.0;
    const ReferenceImage truth = render_reference(truth_scene, 64, 64, ReferenceGeometry::Analytic);
    const ReferenceImage drawn = render_reference(loose, 64, 64, ReferenceGeometry::SameTriangles);
    const Comparison c = compare_images(encode_reference(drawn, loose.output), encode_reference(truth, loose.output),
                                        reference_regions(truth));
    EXPECT_LE(c.interior.max_delta, 4) << c.summary();

    EXPECT_EQ(choose_rect_mode(budget_scene(3.0f, 512.0f, 0.05)).mode, RectMode::Exact);
    // Without a budget the scene's own mode stands.
    Scene manual = loose;
    manual.quality.max_error = 0.0;
    manual.quality.rect_mode = RectMode::Point;
    EXPECT_EQ(drawn_scene_with_rect_lights(manual, 64, 64, nullptr).quality.rect_mode, RectMode::Point);
}

}  // namespace
}  // namespace phonglab

#include "renderer/reference/stability.hpp"

#include "core/scene/params.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <sstream>

namespace phonglab::stability {
namespace {

using glm::dvec3;

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();

// A unit normal in no special position, so float rounding is exercised.
dvec3 base_normal() { return glm::normalize(dvec3(0.3, -0.4, 0.866)); }

// Two unit vectors completing n to an orthonormal frame.
std::pair<dvec3, dvec3> frame(const dvec3& n) {
    const dvec3 helper = std::abs(n.x) < 0.9 ? dvec3(1, 0, 0) : dvec3(0, 1, 0);
    const dvec3 t = glm::normalize(glm::cross(helper, n));
    return {t, glm::cross(n, t)};
}

std::string number(double value) {
    std::ostringstream out;
    out << value;
    return out.str();
}

struct NamedLight {
    std::string name;
    dvec3 direction;  // towards the light, not necessarily unit
    bool horizon = false;
};

std::vector<NamedLight> swept_lights(const dvec3& n) {
    const dvec3 t = frame(n).first;
    const auto at = [&](double elevation) { return std::cos(elevation) * t + std::sin(elevation) * n; };
    const double deg = std::numbers::pi / 180.0;
    return {
        {"overhead", n},
        {"45deg", at(45 * deg)},
        {"horizon", at(0.0), true},
        {"1e-3 above the horizon", at(1e-3)},
        {"behind", at(-30 * deg)},
        {"45deg, length 1e-25", 1e-25 * at(45 * deg)},
        {"45deg, length 1e25", 1e25 * at(45 * deg)},
    };
}

Group make_group(std::string name, float shininess, const dvec3& light_direction, bool hdr, SpecularModel model) {
    Group g;
    g.name = std::move(name);
    g.material.shininess = shininess;
    g.light.direction = glm::vec3(light_direction);
    g.specular = model;
    if (hdr) {
        const glm::vec3 bound(static_cast<float>(kMaxColourComponent));
        g.material.ambient = g.material.diffuse = g.material.specular = g.material.emissive = bound;
        g.light.ambient = g.light.diffuse = g.light.specular = bound;
    }
    return g;
}

// The points of a group: normals of every kind, each seen along the views that matter.
std::vector<Point> extreme_points(const dvec3& n, const dvec3& light_direction, bool light_on_horizon,
                                  SpecularModel model) {
    const dvec3 l = glm::normalize(light_direction);
    const dvec3 r = 2.0 * glm::dot(n, l) * n - l;
    dvec3 perpendicular = glm::cross(r, n);
    if (glm::dot(perpendicular, perpendicular) < 1e-12) perpendicular = frame(n).first;
    perpendicular = glm::normalize(perpendicular);
    struct View {
        const char* name;
        dvec3 v;
        bool step;
    };
    const View views[] = {{"v along r", 2.5 * r, false},
                          {"v perpendicular to r", 2.5 * perpendicular, true},
                          // For Blinn, v = -r puts h in the tangent plane: n.h = 0.
                          {"v opposite r", -2.5 * r, model == SpecularModel::Blinn},
                          {"v along n", 2.5 * n, false}};
    const glm::vec3 nf(n);
    struct Normal {
        const char* name;
        glm::vec3 n;
        bool has_direction;
    };
    const Normal normals[] = {{"unit n", nf, true},
                              {"zero n", glm::vec3(0.0f), false},
                              {"n of length 1e-20", nf * 1e-20f, true},
                              {"n of length 1e20", nf * 1e20f, true},
                              {"n below the no-direction bound", nf * 1e-31f, false},
                              {"NaN in n", {kNaN, nf.y, nf.z}, false},
                              {"infinite n", {kInf, nf.y, nf.z}, false}};
    std::vector<Point> points;
    for (const Normal& normal : normals) {
        for (const View& view : views) {
            points.push_back({std::string(normal.name) + ", " + view.name, {normal.n, glm::vec3(view.v)},
                              normal.has_direction && (view.step || light_on_horizon)});
        }
    }
    return points;
}

double uniform(std::mt19937_64& random, double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(random);
}

dvec3 random_direction(std::mt19937_64& random) {
    std::normal_distribution<double> gauss;
    for (;;) {
        const dvec3 d(gauss(random), gauss(random), gauss(random));
        const double length = glm::length(d);
        if (length > 1e-6) return d / length;
    }
}

// A vector of a random direction and a length from 1e-25 to 1e25, zero with `zero_odds`.
glm::vec3 random_vector(std::mt19937_64& random, double zero_odds) {
    if (uniform(random, 0, 1) < zero_odds) return glm::vec3(0.0f);
    return glm::vec3(random_direction(random) * std::pow(10.0, uniform(random, -25, 25)));
}

glm::vec3 random_colour(std::mt19937_64& random) {
    glm::vec3 c;
    for (int i = 0; i < 3; ++i) {
        c[i] = uniform(random, 0, 1) < 0.1 ? 0.0f
                                           : static_cast<float>(std::pow(10.0, uniform(random, -3, std::log10(kMaxColourComponent))));
    }
    return c;
}

// v at angle acos(1 - u / e) from r (u in [0, 30]): where the power e^-u is far from 0.
dvec3 near_highlight(std::mt19937_64& random, const dvec3& r, double e) {
    // At most 1.9: d = 2 would be v = -r exactly, on Blinn's n.h = 0 step.
    const double d = std::min(uniform(random, 0, 30) / std::max(e, 1e-30), 1.9);
    const double theta = std::acos(1.0 - d);
    dvec3 w = glm::cross(r, random_direction(random));
    if (glm::dot(w, w) < 1e-12) w = frame(r).first;
    w = glm::normalize(w);
    return std::cos(theta) * r + std::sin(theta) * w;
}

double exponent_of(const Group& g) {
    return g.specular == SpecularModel::Blinn ? 4.0 * double(g.material.shininess) : double(g.material.shininess);
}

// How far the specular factor can move when n, l and v are rounded to float, whatever evaluates
// it: the cosine x (r.v, or n.h for Blinn) moves by eps (sqrt(2d) + eps), d = 1 - x, with eps
// about 1.5e-7 rad of direction (more for Blinn's h where l + v is short, 1.2e-7 / |l + v|),
// and the power moves by e x^(e-1) times that. Small near x = 1 for the stable form (sqrt(2d)),
// large where x is tiny and e < 1 (the power is steep near 0 there).
double conditioning_slack(const Group& group, const dvec3& n_in, const dvec3& v_in) {
    using M = Model<double>;
    const dvec3 n = M::safe_normalize(n_in), v = M::safe_normalize(v_in);
    const dvec3 l = M::safe_normalize(dvec3(group.light.direction));
    const double e = exponent_of(group);
    if (!(glm::dot(n, n) > 0.5) || !(glm::dot(v, v) > 0.5) || !(glm::dot(n, l) > 0.0) || e == 0.0) return 0.0;
    double eps = 1.5e-7;
    dvec3 a = 2.0 * glm::dot(n, l) * n - l, b = v;
    if (group.specular == SpecularModel::Blinn) {
        const double length = glm::length(l + v);
        if (!(length > 0.0)) return 0.0;
        eps += 1.2e-7 / length;
        a = n;
        b = (l + v) / length;
    }
    const double d = std::min(0.5 * glm::dot(a - b, a - b), 1.0);
    const double x = std::max(1.0 - d, eps);
    return std::min(1.0, e * std::pow(x, e - 1.0) * eps * (std::sqrt(2.0 * d) + eps));
}

}  // namespace

std::vector<float> swept_shininesses() {
    return {0.0f, 1e-6f, 0.5f, 1.0f, 128.0f, 1e4f, static_cast<float>(kMaxShininess)};
}

std::vector<Group> extreme_groups() {
    const dvec3 n = base_normal();
    std::vector<Group> groups;
    for (SpecularModel model : {SpecularModel::Phong, SpecularModel::Blinn}) {
        for (bool hdr : {false, true}) {
            for (float sh : swept_shininesses()) {
                for (const NamedLight& light : swept_lights(n)) {
                    Group g = make_group(std::string(to_string(model)) + ", sh " + number(sh) + ", light " + light.name +
                                             (hdr ? ", colours at the HDR bound" : ""),
                                         sh, light.direction, hdr, model);
                    g.points = extreme_points(n, light.direction, light.horizon, g.specular);
                    groups.push_back(std::move(g));
                }
            }
        }
    }
    return groups;
}

std::vector<Group> extreme_singles() {
    const dvec3 n = base_normal();
    const std::vector<NamedLight> lights = swept_lights(n);
    std::vector<Group> groups;
    for (float sh : swept_shininesses()) {
        Group g = make_group("Phong, sh " + number(sh) + ", light 45deg", sh, lights[1].direction, false,
                             SpecularModel::Phong);
        g.points = extreme_points(n, lights[1].direction, false, g.specular);
        groups.push_back(std::move(g));
    }
    for (const NamedLight& light : lights) {
        Group g = make_group("Phong, sh 32, light " + light.name + ", colours at the HDR bound", 32.0f, light.direction,
                             true, SpecularModel::Phong);
        g.points = extreme_points(n, light.direction, light.horizon, g.specular);
        g.points.resize(4);  // the unit normal's views
        groups.push_back(std::move(g));
    }
    return groups;
}

std::vector<Group> random_groups(std::uint64_t seed, int count, int points_per_group) {
    std::mt19937_64 random(seed);
    std::vector<Group> groups;
    for (int gi = 0; gi < count; ++gi) {
        Group g;
        g.name = "random group " + std::to_string(gi) + " (seed " + std::to_string(seed) + ")";
        g.specular = uniform(random, 0, 1) < 0.5 ? SpecularModel::Phong : SpecularModel::Blinn;
        const double pick = uniform(random, 0, 1);
        g.material.shininess = pick < 0.05   ? 0.0f
                               : pick < 0.1 ? static_cast<float>(kMaxShininess)
                                            : static_cast<float>(std::pow(10.0, uniform(random, -6, std::log10(kMaxShininess))));
        g.material.ambient = random_colour(random);
        g.material.diffuse = random_colour(random);
        g.material.specular = random_colour(random);
        g.material.emissive = random_colour(random);
        g.light.ambient = random_colour(random);
        g.light.diffuse = random_colour(random);
        g.light.specular = random_colour(random);
        g.light.direction = random_vector(random, 0.0);
        const dvec3 l = glm::normalize(dvec3(g.light.direction));
        for (int pi = 0; pi < points_per_group; ++pi) {
            Point p;
            p.name = "point " + std::to_string(pi);
            p.input.n = random_vector(random, 0.03);
            p.input.v = random_vector(random, 0.03);
            if (uniform(random, 0, 1) < 0.3 && glm::dot(p.input.n, p.input.n) > 0.0f) {
                // A third of the points in the highlight, where the power is not 0 or 1.
                const dvec3 n = glm::normalize(dvec3(p.input.n));
                const dvec3 r = 2.0 * glm::dot(n, l) * n - l;
                p.input.v = glm::vec3(near_highlight(random, r, exponent_of(g)) * std::pow(10.0, uniform(random, -20, 20)));
            }
            g.points.push_back(std::move(p));
        }
        groups.push_back(std::move(g));
    }
    return groups;
}

Expected expected(const Group& group, const Point& point) {
    const auto colour_at = [&](const dvec3& n, const dvec3& v) {
        return shade_terms<double>(group.material, group.light, n, v, group.specular).sum();
    };
    const auto specular_at = [&](const dvec3& n, const dvec3& v) {
        return shading_factors<double>(group.material, group.light, n, v, group.specular).y;
    };
    const dvec3 n(point.input.n), v(point.input.v);
    Expected e;
    e.colour = e.low = e.high = colour_at(n, v);
    e.specular = e.specular_low = e.specular_high = specular_at(n, v);
    if (point.on_step) {
        // The one-sided values: n tilted towards and away from l (across n.l = 0), v moved along
        // r (across r.v = 0), each by 1e-6 of its length.
        const dvec3 nu = Model<double>::safe_normalize(n);
        const dvec3 vu = Model<double>::safe_normalize(v);
        const dvec3 l = Model<double>::safe_normalize(dvec3(group.light.direction));
        const dvec3 r = 2.0 * glm::dot(nu, l) * nu - l;
        for (double dn : {-1e-6, 0.0, 1e-6}) {
            for (double dv : {-1e-6, 0.0, 1e-6}) {
                const dvec3 n2 = nu + dn * l, v2 = vu + dv * r;
                const dvec3 c = colour_at(n2, v2);
                e.low = glm::min(e.low, c);
                e.high = glm::max(e.high, c);
                const double s = specular_at(n2, v2);
                e.specular_low = std::min(e.specular_low, s);
                e.specular_high = std::max(e.specular_high, s);
            }
        }
    }
    const Material& m = group.material;
    const Light& li = group.light;
    e.specular_slack = conditioning_slack(group, n, v);
    e.specular_colour = dvec3(li.specular) * dvec3(m.specular);
    e.scale = dvec3(li.diffuse) * dvec3(m.diffuse) + dvec3(li.specular) * dvec3(m.specular) +
              dvec3(li.ambient) * dvec3(m.ambient) + dvec3(m.emissive);
    return e;
}

double float_tolerance(double exponent) {
    // float's rounding through normalisation, dot products and products of colours: a few
    // 1e-7; the stable power adds about 6e-8 sqrt(e) (README "At the extremes").
    return 4e-6 + 2e-7 * std::sqrt(std::max(exponent, 0.0));
}

bool within(const Expected& e, const glm::dvec3& colour, double specular, std::string* why) {
    const double tolerance = kFloatRounding;
    std::ostringstream out;
    bool ok = true;
    for (int i = 0; i < 3; ++i) {
        if (!std::isfinite(e.low[i]) || !std::isfinite(e.high[i]) || !std::isfinite(e.specular)) {
            out << "the double reference itself is not finite; ";
            ok = false;
        }
        const double allowed = tolerance * e.scale[i] + e.specular_slack * e.specular_colour[i] + 1e-30;
        if (!std::isfinite(colour[i]) || colour[i] < e.low[i] - allowed || colour[i] > e.high[i] + allowed) {
            out << "colour[" << i << "] = " << colour[i] << ", expected " << e.colour[i];
            if (e.low[i] != e.high[i]) out << " (between " << e.low[i] << " and " << e.high[i] << ")";
            out << " +- " << allowed << "; ";
            ok = false;
        }
    }
    const double specular_allowed = tolerance + e.specular_slack;
    if (!std::isfinite(specular) || specular < e.specular_low - specular_allowed ||
        specular > e.specular_high + specular_allowed) {
        out << "specular factor = " << specular << ", expected " << e.specular << " in [" << e.specular_low << ", "
            << e.specular_high << "] +- " << specular_allowed;
        ok = false;
    }
    if (why) *why = out.str();
    return ok;
}

std::vector<ShadingInput> highlight_inputs(double shininess, int count, std::uint64_t seed) {
    std::mt19937_64 random(seed);
    const dvec3 l(kHighlightLight);
    std::vector<ShadingInput> inputs;
    inputs.reserve(std::size_t(count));
    while (int(inputs.size()) < count) {
        const dvec3 n = random_direction(random);
        if (glm::dot(n, l) < 0.2) continue;
        const dvec3 r = 2.0 * glm::dot(n, l) * n - l;
        std::mt19937_64 angle(random());
        const double d = uniform(angle, 0, 20) / shininess;  // x^sh = e^-u, u in [0, 20]
        dvec3 w = glm::normalize(glm::cross(r, random_direction(random)));
        const double theta = std::acos(1.0 - std::min(d, 2.0));
        inputs.push_back({glm::vec3(n), glm::vec3(std::cos(theta) * r + std::sin(theta) * w)});
    }
    return inputs;
}

PowerError power_error(const std::vector<ShadingInput>& inputs, const std::vector<double>& specular, double shininess,
                       SpecularModel model) {
    PowerError error;
    for (std::size_t i = 0; i < inputs.size(); ++i) {
        // The truth: the same float inputs, in double (where either form is exact to ~1e-10).
        const double truth = Model<double>::phong_factors(
            Model<double>::safe_normalize(dvec3(inputs[i].n)), dvec3(kHighlightLight),
            Model<double>::safe_normalize(dvec3(inputs[i].v)), shininess, model == SpecularModel::Blinn, true).y;
        const double delta = std::abs(specular[i] - truth);
        error.max = std::max(error.max, delta);
        error.mean += delta;
    }
    if (!inputs.empty()) error.mean /= double(inputs.size());
    return error;
}

std::vector<double> cpu_float_specular(const std::vector<ShadingInput>& inputs, double shininess, PowerForm form,
                                       SpecularModel model) {
    std::vector<double> out;
    out.reserve(inputs.size());
    using M = Model<float>;
    for (const ShadingInput& in : inputs) {
        out.push_back(double(M::phong_factors(M::safe_normalize(in.n), kHighlightLight, M::safe_normalize(in.v),
                                              static_cast<float>(shininess), model == SpecularModel::Blinn,
                                              form == PowerForm::Stable)
                                 .y));
    }
    return out;
}

}  // namespace phonglab::stability

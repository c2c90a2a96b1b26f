#include "bench/bench_scenes.hpp"

namespace phonglab {
namespace {

Light point_light(glm::vec3 position, glm::vec3 colour) {
    Light l;
    l.type = LightType::Point;
    l.position = position;
    l.diffuse = l.specular = colour;
    l.ambient = 0.03f * colour;
    l.attenuation = {1.0f, 0.1f, 0.05f};
    return l;
}

Light spot_light(glm::vec3 position, glm::vec3 colour, float inner, float outer) {
    Light l = point_light(position, colour);
    l.type = LightType::Spot;
    l.direction = position;  // aimed at the origin
    l.inner_deg = inner;
    l.outer_deg = outer;
    return l;
}

}  // namespace

std::vector<BenchScene> specialisation_bench_scenes() {
    Scene one;  // the default: one directional light
    Scene eight;
    eight.lights = {Light{},
                    point_light({1.5f, 1.5f, 2.0f}, {1.0f, 0.6f, 0.3f}),
                    point_light({-1.8f, -0.5f, 1.5f}, {0.3f, 0.6f, 1.0f}),
                    point_light({0.0f, -2.0f, 1.0f}, {0.4f, 1.0f, 0.4f}),
                    point_light({0.3f, 0.2f, 1.8f}, {0.8f, 0.8f, 0.8f}),
                    spot_light({0.0f, 0.0f, 3.0f}, {1.0f, 1.0f, 0.6f}, 8.0f, 14.0f),
                    spot_light({2.5f, 0.5f, 1.0f}, {0.6f, 0.2f, 1.0f}, 10.0f, 20.0f),
                    spot_light({-1.0f, 2.5f, 1.5f}, {1.0f, 0.3f, 0.3f}, 5.0f, 25.0f)};
    Scene no_specular;
    no_specular.terms.specular = false;
    return {{"1 directional light", one}, {"1 directional + 4 point + 3 spot", eight}, {"specular off", no_specular}};
}

}  // namespace phonglab

#include "renderer/shader_features.hpp"

#include "core/geometry/mesh.hpp"
#include "core/geometry/mesh_teapot.hpp"

#include <glm/common.hpp>

#include <algorithm>
#include <cstdio>

namespace phonglab {
namespace {

bool black(const glm::vec3& c) { return !(c.x > 0.0f || c.y > 0.0f || c.z > 0.0f); }

// Whether the product of the material colour and some light's colour can be non-zero.
template <class LightColour>
bool lit(const glm::vec3& material, const std::vector<Light>& lights, LightColour colour) {
    if (black(material)) return false;
    for (const Light& light : lights) {
        if (!black(colour(light))) return true;
    }
    return false;
}

}  // namespace

ShaderFeatures shader_features(const Scene& scene, ShaderMode mode) {
    ShaderFeatures f;
    f.mode = mode;
    f.frequency = scene.quality.frequency;
    f.specular_model = scene.quality.specular;
    f.exact_sphere = scene.quality.exact_sphere && scene.shape == Shape::Sphere;
    if (f.exact_sphere) f.frequency = ShadingFrequency::Fragment;
    f.sphere_coverage = f.exact_sphere && scene.quality.msaa > 1;
    f.exact_teapot = uses_exact_teapot(scene);
    if (f.exact_teapot) f.frequency = ShadingFrequency::Fragment;
    f.exact_torus = uses_exact_torus(scene);
    if (f.exact_torus) f.frequency = ShadingFrequency::Fragment;
    f.linear_output = scene.quality.float_target;
    for_each_material(scene, [&](const Material& m) {
        f.texture |= !m.diffuse_texture.empty();
        f.texture_ambient |= !m.diffuse_texture.empty() && m.texture_ambient;
    });
    for (const Light& light : scene.lights) f.rect_lights |= light.type == LightType::Rect;
    if (f.rect_lights) {
        f.rect_mode = scene.quality.rect_mode;
        f.rect_grid = f.rect_mode == RectMode::Grid ? std::clamp(scene.quality.rect_grid, 1, kMaxRectGrid) : 1;
    } else {
        f.rect_grid = 1;
    }
    if (mode == ShaderMode::Generic) return f;
    for (const Light& light : scene.lights) f.lights.push_back(light.type);
    // A term is compiled in when any material the draw may use (a custom mesh's groups may each
    // have their own) can give it.
    const TermSwitches& on = scene.terms;
    f.diffuse = f.specular = f.ambient = f.emissive = false;
    for_each_material(scene, [&](const Material& m) {
        f.diffuse |= on.diffuse && lit(m.diffuse, scene.lights, [](const Light& l) { return l.diffuse; });
        f.specular |= on.specular && lit(m.specular, scene.lights, [](const Light& l) { return l.specular; });
        f.ambient |= on.ambient && lit(m.ambient, scene.lights, [](const Light& l) { return l.ambient; });
        f.emissive |= on.emissive && !black(m.emissive);
    });
    f.output = scene.output;
    return f;
}

namespace {

struct LightField {
    const char* name;  // the Light struct's member (phong_common.glsl)
    const char* type;  // GLSL type
    int components;
};

// What a light of `type` reads per fragment, its colour products (only those of terms compiled
// in) first.
std::vector<LightField> fields_read(LightType type, const ShaderFeatures& f) {
    std::vector<LightField> out;
    if (f.diffuse) out.push_back({"sd_md", "vec3", 3});
    if (f.specular) out.push_back({"ss_ms", "vec3", 3});
    if (f.ambient) out.push_back({"sa_ma", "vec3", 3});
    switch (type) {
        case LightType::Directional: out.push_back({"direction", "vec3", 3}); break;
        case LightType::Point:
            out.push_back({"position", "vec3", 3});
            out.push_back({"falloff", "vec2", 2});
            break;
        case LightType::Spot:
            out.push_back({"position", "vec3", 3});
            out.push_back({"direction", "vec3", 3});
            out.push_back({"falloff", "vec2", 2});
            out.push_back({"cos_outer", "float", 1});
            out.push_back({"cone_scale", "float", 1});
            break;
        case LightType::Rect:
            out.push_back({"position", "vec3", 3});
            out.push_back({"edge_u", "vec3", 3});
            out.push_back({"edge_v", "vec3", 3});
            break;
    }
    return out;
}

// light_colour's arguments (phong_common.glsl), in its order.
constexpr LightField kAllFields[] = {
    {"position", "vec3", 3}, {"direction", "vec3", 3}, {"falloff", "vec2", 2}, {"cos_outer", "float", 1},
    {"cone_scale", "float", 1}, {"edge_u", "vec3", 3}, {"edge_v", "vec3", 3}, {"sa_ma", "vec3", 3},
    {"sd_md", "vec3", 3},    {"ss_ms", "vec3", 3},
};

// LIGHT_<i>_VALUES: where light i's values are read from, each the uniform or a flat varying within
// the budget (light by light, in the scene's order); and the varyings' declarations and the
// vertex shader's copies, when there are any.
std::string light_field_defines(const ShaderFeatures& f) {
    const bool flat_possible = f.flat_components > 0 && f.frequency != ShadingFrequency::Vertex && !f.baseline &&
                               !f.textbook;
    int budget = flat_possible ? f.flat_components : 0;
    std::string d, declarations, copies;
    for (std::size_t i = 0; i < f.lights.size(); ++i) {
        const std::string light = std::to_string(i);
        std::vector<std::string> flat;
        for (const LightField& field : fields_read(f.lights[i], f)) {
            if (field.components > budget) continue;
            budget -= field.components;
            flat.emplace_back(field.name);
            const std::string varying = "v_light_" + light + "_" + field.name;
            declarations += std::string(" FLAT_VARYING ") + field.type + " " + varying + ";";
            copies += " " + varying + " = u_lights[" + light + "]." + field.name + ";";
        }
        std::string values;
        for (const LightField& field : kAllFields) {
            const bool is_flat = std::find(flat.begin(), flat.end(), field.name) != flat.end();
            values += (values.empty() ? "" : ", ") +
                      (is_flat ? "v_light_" + light + "_" + field.name : "u_lights[" + light + "]." + field.name);
        }
        d += "#define LIGHT_" + light + "_VALUES " + values + "\n";
    }
    if (!declarations.empty()) {
        d += "#define FLAT_LIGHT_VARYINGS" + declarations + "\n#define FLAT_LIGHT_COPIES" + copies + "\n";
    }
    return d;
}

}  // namespace

std::string shader_defines(const ShaderFeatures& f) {
    std::string d;
    switch (f.frequency) {
        case ShadingFrequency::Flat: d += "#define SHADING_FLAT\n"; break;
        case ShadingFrequency::Vertex: d += "#define SHADING_VERTEX\n"; break;
        case ShadingFrequency::Fragment: d += "#define SHADING_FRAGMENT\n"; break;
    }
    if (f.specular_model == SpecularModel::Blinn) d += "#define SPECULAR_BLINN\n";
    if (f.exact_sphere) d += "#define EXACT_SPHERE\n";
    if (f.exact_sphere && f.sphere_coverage) d += "#define SPHERE_COVERAGE\n";
    if (f.exact_teapot) d += "#define EXACT_TEAPOT\n#define TEAPOT_STEPS " + std::to_string(kTeapotGpuSteps) + "\n#define TEAPOT_ACROSS_STEPS " + std::to_string(kTeapotGpuAcrossSteps) + "\n";
    if (f.exact_teapot && f.teapot_points_flat) d += "#define TEAPOT_POINTS_FLAT\n";
    if (f.exact_teapot && f.teapot_crossing) d += "#define TEAPOT_CROSSING\n";
    if (f.exact_torus) {
        char torus[160];
        std::snprintf(torus, sizeof torus, "#define EXACT_TORUS\n#define TORUS_STEPS %d\n#define TORUS_RING %.9g\n#define TORUS_TUBE %.9g\n",
                      kTorusGpuSteps, kTorusRingRadius, kTorusTubeRadius);
        d += torus;
    }
    if (f.linear_output) d += "#define LINEAR_OUTPUT\n";
    if (f.baseline) d += "#define BASELINE_CONSTANT\n";
    if (f.textbook) d += "#define BASELINE_TEXTBOOK\n";
    if (f.naive_power) d += "#define NAIVE_POWER\n";
    if (f.texture) d += "#define TEXTURE_DIFFUSE\n";
    if (f.texture_ambient) d += "#define TEXTURE_AMBIENT\n";
    if (f.rect_lights) {
        d += "#define RECT_LIGHTS\n#define RECT_MODE " + std::to_string(int(f.rect_mode)) + "\n#define RECT_GRID " +
             std::to_string(f.rect_grid) + "\n";
    }
    if (f.mode == ShaderMode::Generic) return d + "#define GENERIC_SHADER\n";
    d += "#define LIGHT_COUNT " + std::to_string(f.lights.size()) + "\n";
    for (std::size_t i = 0; i < f.lights.size(); ++i) {
        d += "#define LIGHT_TYPE_" + std::to_string(i) + " " + std::to_string(int(f.lights[i])) + "\n";
    }
    d += light_field_defines(f);
    if (f.diffuse) d += "#define TERM_DIFFUSE\n";
    if (f.specular) d += "#define TERM_SPECULAR\n";
    if (f.ambient) d += "#define TERM_AMBIENT\n";
    if (f.emissive) d += "#define TERM_EMISSIVE\n";
    if (f.output.tone_map == ToneMap::Reinhard) d += "#define OUTPUT_REINHARD\n";
    if (f.output.encoding == Encoding::Srgb) d += "#define OUTPUT_SRGB\n";
    return d;
}

std::string describe(const ShaderFeatures& f) {
    std::string s = std::string(to_string(f.frequency)) + "/" + std::string(to_string(f.specular_model));
    if (f.exact_sphere) s += f.sphere_coverage ? ", exact sphere (coverage)" : ", exact sphere";
    if (f.exact_teapot) s += ", exact teapot";
    if (f.exact_torus) s += ", exact torus";
    if (f.linear_output) s += ", rgba16f";
    if (f.baseline) s += ", baseline";
    if (f.textbook) s += ", textbook";
    if (f.naive_power) s += ", naive power";
    if (f.texture) s += f.texture_ambient ? ", texture (diffuse, ambient)" : ", texture";
    if (f.rect_lights && f.rect_mode != RectMode::Exact) {
        s += f.rect_mode == RectMode::Grid ? ", rect grid " + std::to_string(f.rect_grid) : std::string(", rect point");
    }
    if (f.mode == ShaderMode::Generic) return s + (f.rect_lights ? ", rect lights, generic" : ", generic");
    int count[4] = {0, 0, 0, 0};
    for (LightType t : f.lights) ++count[int(t)];
    std::string lights;
    for (LightType t : {LightType::Directional, LightType::Point, LightType::Spot, LightType::Rect}) {
        if (count[int(t)] == 0) continue;
        if (!lights.empty()) lights += " + ";
        lights += std::to_string(count[int(t)]) + " " + std::string(to_string(t));
    }
    s += ", " + (lights.empty() ? std::string("no lights") : lights);
    if (f.output.tone_map != ToneMap::Clamp) s += ", " + std::string(to_string(f.output.tone_map));
    if (f.output.encoding != Encoding::Linear) s += ", " + std::string(to_string(f.output.encoding));
    for (const auto& [on, name] : {std::pair{f.diffuse, "diffuse"}, std::pair{f.specular, "specular"},
                                   std::pair{f.ambient, "ambient"}, std::pair{f.emissive, "emissive"}}) {
        if (!on) s += std::string(", no ") + name;
    }
    return s;
}

}  // namespace phonglab

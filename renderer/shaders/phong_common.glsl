// Shared by phong.vert, phong.frag and tonemap.frag (after the #version line, the variant's
// #defines and phong_model.glsl, whose guards and factors are the CPU reference's too):
//   I = max(n.l,0) s_d*m_d + spec s_s*m_s + s_a*m_a + m_e,
//   spec = max(r.v,0)^sh with r = 2n(n.l) - l            (Phong), or
//        = max(n.h,0)^(4 sh) with h = normalize(l + v)   (SPECULAR_BLINN),
//   zero where n.l <= 0.
// FOLDED_MATERIAL and FOLDED_LIGHT, when defined, are the scene's values as constructor
// expressions: the values are then constants the compiler folds, not uniforms.

struct Material {
    vec3 ambient;   // m_a
    vec3 diffuse;   // m_d
    vec3 specular;  // m_s
    vec3 emissive;  // m_e
    float shininess;
};
struct DirectionalLight {
    vec3 direction;  // l, unit length, towards the light (normalised on the CPU)
    vec3 ambient;    // s_a
    vec3 diffuse;    // s_d
    vec3 specular;   // s_s
};

#ifdef FOLDED_MATERIAL
const Material u_material = FOLDED_MATERIAL;
const DirectionalLight u_light = FOLDED_LIGHT;
#else
uniform Material u_material;
uniform DirectionalLight u_light;
#endif
uniform vec3 u_eye;
uniform vec4 u_terms;     // 1 or 0: diffuse, specular, ambient, emissive switched on
uniform int u_tone_map;   // 0 clamp, 1 Reinhard
uniform int u_encoding;   // 0 linear, 1 sRGB

#ifdef SPECULAR_BLINN
const bool kBlinn = true;
#else
const bool kBlinn = false;
#endif
#ifdef NAIVE_POWER
const bool kStablePower = false;  // pow(max(r.v, 0), sh): only for measuring what stable buys
#else
const bool kStablePower = true;
#endif

// The linear colour of a surface point with normal n seen along v (towards the eye); neither
// needs to be unit length.
vec3 phong(vec3 n, vec3 v) {
    vec2 f = phong_factors(safe_normalize(n), u_light.direction, safe_normalize(v), u_material.shininess,
                           kBlinn, kStablePower);
    vec3 diffuse = f.x * u_light.diffuse * u_material.diffuse;
    vec3 specular = f.y * u_light.specular * u_material.specular;
    vec3 ambient = u_light.ambient * u_material.ambient;
    return max(u_terms.x * diffuse + u_terms.y * specular + u_terms.z * ambient +
               u_terms.w * u_material.emissive, vec3(0.0));
}

vec3 map_output(vec3 c) {
    return map_colour(c, u_tone_map == 1, u_encoding == 1);
}

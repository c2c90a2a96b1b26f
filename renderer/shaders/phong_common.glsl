// Shared by phong.vert, phong.frag, tonemap.frag and probe.frag (after the #version line, the
// variant's #defines and phong_model.glsl, whose guards and factors are the CPU reference's too):
//   I = m_e + sum over the lights of w (s_a*m_a + max(n.l,0) s_d*m_d + spec s_s*m_s),
//   spec = max(r.v,0)^sh with r = 2n(n.l) - l            (Phong), or
//        = max(n.h,0)^(4 sh) with h = normalize(l + v)   (SPECULAR_BLINN),
//   zero where n.l <= 0; w the light's attenuation times its spot cone (1 for directional);
//   a rect light's three terms are integrals over its solid angle (phong_model.glsl).
//
// Two ways to build it (renderer/shader_features.hpp writes the #defines):
//   specialised: LIGHT_COUNT lights of types LIGHT_TYPE_0.. unrolled below, and only the terms
//     named by TERM_DIFFUSE, TERM_SPECULAR, TERM_AMBIENT, TERM_EMISSIVE;
//   GENERIC_SHADER: up to 8 lights of any type in a loop (u_light_count, each light's type a
//     uniform), every term computed and weighted by u_terms.
// FOLDED_MATERIAL and FOLDED_LIGHTS, when defined, are the scene's values as constructor
// expressions: constants the compiler folds, instead of uniforms.

struct Material {
    vec3 ambient;   // m_a
    vec3 diffuse;   // m_d
    vec3 specular;  // m_s
    vec3 emissive;  // m_e
    float shininess;
};
// What is constant per draw reaches the shader computed once on the CPU in double
// (set_shading_uniforms): a light's colours multiplied by the material's (three loads and three
// products fewer per light and fragment) and, for a point or spot light, by 1 / k_c; the
// falloff and the cone as phong_model.glsl's attenuation_folded and spot_cone_scale give them.
struct Light {
    vec3 position;     // point and spot
    vec3 direction;    // unit: towards a directional light; a spot's axis, towards the spot
    vec3 sa_ma;        // s_a * m_a  (point and spot: / k_c)
    vec3 sd_md;        // s_d * m_d  (ditto)
    vec3 ss_ms;        // s_s * m_s  (ditto)
    vec2 falloff;      // k_l / k_c, k_q / k_c
    float cos_outer;   // spot cone: the cosine of the outer half-angle,
    float cone_scale;  //   1 / (cos_inner - cos_outer), 0 for a hard edge
    vec3 edge_u;       // rect: the two full edge vectors (position is its centre)
    vec3 edge_v;
    int type;          // kDirectional, kPoint, kSpot, kRect
};

#ifdef GENERIC_SHADER
#define LIGHT_ARRAY_SIZE 8
#else
#define LIGHT_ARRAY_SIZE LIGHT_COUNT
#endif

#ifdef FOLDED_MATERIAL
const Material u_material = FOLDED_MATERIAL;
#if LIGHT_ARRAY_SIZE > 0
const Light u_lights[LIGHT_ARRAY_SIZE] = FOLDED_LIGHTS;
#endif
#else
uniform Material u_material;
#if LIGHT_ARRAY_SIZE > 0
uniform Light u_lights[LIGHT_ARRAY_SIZE];
#endif
#endif
// Where a specialised shader reads light i's values (LIGHT_<i>_VALUES, light_colour's arguments
// from position to ss_ms: renderer/shader_features.cpp writes them): the uniforms, or flat varyings that the vertex
// shader copies the uniforms into (FLAT_LIGHT_VARYINGS, FLAT_LIGHT_COPIES), as many as the
// renderer's budget allows (ShaderFeatures::flat_components). On llvmpipe (Mesa 22.3) every
// uniform component a fragment shader reads is an 8-lane gather with a bounds check, about 20
// instructions, in every invocation (README, "The speed check"); a flat varying is the
// triangle's value, loaded once. Eight lights at 1024x1024 ran 49 ms with uniforms and 32 ms so
// (README, "Quality modes and phonglab bench"). Elsewhere the renderer keeps uniforms.
#ifdef FLAT_LIGHT_VARYINGS
#if defined(STAGE_VERTEX)
#define FLAT_VARYING flat out
#elif defined(STAGE_FRAGMENT)
#define FLAT_VARYING flat in
#else
#error "FLAT_LIGHT_VARYINGS needs STAGE_VERTEX or STAGE_FRAGMENT"
#endif
FLAT_LIGHT_VARYINGS
#endif

uniform vec3 u_eye;
uniform int u_light_count;  // GENERIC_SHADER: how many of u_lights exist
uniform vec4 u_terms;       // GENERIC_SHADER: 1 or 0: diffuse, specular, ambient, emissive on
uniform int u_tone_map;     // 0 clamp, 1 Reinhard
uniform int u_encoding;     // 0 linear, 1 sRGB
#ifdef TEXTURE_AMBIENT
// 1: the texture multiplies m_a too; 0: not (a mesh group whose own material does not ask it,
// drawn by the same program as one that does).
uniform float u_texture_ambient;
#endif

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
// How rect lights are drawn (RECT_MODE: 0 exact, 1 representative point, 2 a RECT_GRID x
// RECT_GRID grid of point lights); compiled in, in both the specialised and the generic shader.
#ifdef RECT_MODE
const int kRectDrawMode = RECT_MODE;
const int kRectGridSide = RECT_GRID;
#else
const int kRectDrawMode = 0;
const int kRectGridSide = 1;
#endif
#if defined(GENERIC_SHADER) || defined(TERM_SPECULAR)
const bool kSpecularTerm = true;
#else
const bool kSpecularTerm = false;  // the power is never computed
#endif

// One light's colour at p (n and v unit or zero), its three products weighted by kd, ks and ka
// (1, 0, or the diffuse texture's colour); `type` a constant in specialised shaders, and the
// light's values (from `position` to `ss_ms`) as LIGHT_<i>_VALUES gives them there.
vec3 light_colour(int type, vec3 position, vec3 direction, vec2 falloff, float cos_outer, float cone_scale,
                  vec3 edge_u, vec3 edge_v, vec3 sa_ma, vec3 sd_md, vec3 ss_ms, vec3 p, vec3 n, vec3 v, vec3 kd,
                  vec3 ks, vec3 ka) {
    // 1 / k_c is in the products already.
    vec3 f = light_factors(type, position, direction, vec3(1.0, falloff), cos_outer, cone_scale, edge_u, edge_v,
                           kRectDrawMode, kRectGridSide, p, n, v, u_material.shininess, kBlinn, kStablePower,
                           kSpecularTerm);
    vec3 c = vec3(0.0);
#ifdef GENERIC_SHADER
    c += u_terms.x * f.x * sd_md * kd;
    c += u_terms.y * f.y * ss_ms * ks;
    c += u_terms.z * sa_ma * ka;
#else
#ifdef TERM_DIFFUSE
    c += f.x * sd_md * kd;
#endif
#ifdef TERM_SPECULAR
    c += f.y * ss_ms * ks;
#endif
#ifdef TERM_AMBIENT
    c += sa_ma * ka;
#endif
#endif
    return f.z * c;
}



// The lights' sum at surface point p with normal n seen along v (towards the eye; neither needs
// to be unit length), their products weighted by kd, ks and ka, plus m_e when `emissive`; not
// clamped.
vec3 light_sum(vec3 p, vec3 n, vec3 v, vec3 kd, vec3 ks, vec3 ka, bool emissive) {
    n = safe_normalize(n);
    v = safe_normalize(v);
    vec3 sum = vec3(0.0);
#ifdef GENERIC_SHADER
    for (int i = 0; i < LIGHT_ARRAY_SIZE; ++i) {
        if (i >= u_light_count) break;
        Light l = u_lights[i];
        sum += light_colour(l.type, l.position, l.direction, l.falloff, l.cos_outer, l.cone_scale, l.edge_u,
                            l.edge_v, l.sa_ma, l.sd_md, l.ss_ms, p, n, v, kd, ks, ka);
    }
    if (emissive) sum += u_terms.w * u_material.emissive;
#else
#if LIGHT_COUNT > 0
    sum += light_colour(LIGHT_TYPE_0, LIGHT_0_VALUES, p, n, v, kd, ks, ka);
#endif
#if LIGHT_COUNT > 1
    sum += light_colour(LIGHT_TYPE_1, LIGHT_1_VALUES, p, n, v, kd, ks, ka);
#endif
#if LIGHT_COUNT > 2
    sum += light_colour(LIGHT_TYPE_2, LIGHT_2_VALUES, p, n, v, kd, ks, ka);
#endif
#if LIGHT_COUNT > 3
    sum += light_colour(LIGHT_TYPE_3, LIGHT_3_VALUES, p, n, v, kd, ks, ka);
#endif
#if LIGHT_COUNT > 4
    sum += light_colour(LIGHT_TYPE_4, LIGHT_4_VALUES, p, n, v, kd, ks, ka);
#endif
#if LIGHT_COUNT > 5
    sum += light_colour(LIGHT_TYPE_5, LIGHT_5_VALUES, p, n, v, kd, ks, ka);
#endif
#if LIGHT_COUNT > 6
    sum += light_colour(LIGHT_TYPE_6, LIGHT_6_VALUES, p, n, v, kd, ks, ka);
#endif
#if LIGHT_COUNT > 7
    sum += light_colour(LIGHT_TYPE_7, LIGHT_7_VALUES, p, n, v, kd, ks, ka);
#endif
#ifdef TERM_EMISSIVE
    if (emissive) sum += u_material.emissive;
#endif
#endif
    return sum;
}

vec3 clamp_linear(vec3 c) { return min(max(c, vec3(0.0)), vec3(kMaxLinear)); }

// The linear colour of surface point p with normal n seen along v, `texel` the diffuse
// texture's linear colour there (1 without a texture).
vec3 phong(vec3 p, vec3 n, vec3 v, vec3 texel) {
#ifdef TEXTURE_AMBIENT
    vec3 ka = u_texture_ambient > 0.5 ? texel : vec3(1.0);
#else
    vec3 ka = vec3(1.0);
#endif
    return clamp_linear(light_sum(p, n, v, texel, vec3(1.0), ka, true));
}

// Gouraud with a texture: the part of the colour the texture multiplies (the m_d terms, and
// the m_a terms with TEXTURE_AMBIENT) and the rest, each interpolated from the vertices.
vec3 phong_textured_part(vec3 p, vec3 n, vec3 v) {
#ifdef TEXTURE_AMBIENT
    return light_sum(p, n, v, vec3(1.0), vec3(0.0), vec3(u_texture_ambient), false);
#else
    return light_sum(p, n, v, vec3(1.0), vec3(0.0), vec3(0.0), false);
#endif
}
vec3 phong_plain_part(vec3 p, vec3 n, vec3 v) {
#ifdef TEXTURE_AMBIENT
    return light_sum(p, n, v, vec3(0.0), vec3(1.0), vec3(1.0 - u_texture_ambient), true);
#else
    return light_sum(p, n, v, vec3(0.0), vec3(1.0), vec3(1.0), true);
#endif
}

// The output mapping: from u_tone_map and u_encoding in the generic shader, compiled in
// (OUTPUT_REINHARD, OUTPUT_SRGB) in a specialised one.
vec3 map_output(vec3 c) {
#ifdef GENERIC_SHADER
    return map_colour(c, u_tone_map == 1, u_encoding == 1);
#else
#ifdef OUTPUT_REINHARD
    const bool reinhard = true;
#else
    const bool reinhard = false;
#endif
#ifdef OUTPUT_SRGB
    const bool srgb = true;
#else
    const bool srgb = false;
#endif
    return map_colour(c, reinhard, srgb);
#endif
}

// Shared by phong.vert and phong.frag (prepended to both, after the #version line and the
// variant's #defines). The guards are those of renderer/phong_reference.hpp, written the same
// way:
//   I = max(n.l,0) s_d*m_d + spec s_s*m_s + s_a*m_a + m_e,
//   spec = max(r.v,0)^sh with r = 2n(n.l) - l            (Phong), or
//        = max(n.h,0)^(4 sh) with h = normalize(l + v)   (SPECULAR_BLINN),
//   zero where n.l <= 0.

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

uniform Material u_material;
uniform DirectionalLight u_light;
uniform vec3 u_eye;
uniform vec4 u_terms;     // 1 or 0: diffuse, specular, ambient, emissive switched on
uniform int u_tone_map;   // 0 clamp, 1 Reinhard
uniform int u_encoding;   // 0 linear, 1 sRGB

const float kMinLengthSquared = 1e-30;

vec3 safe_normalize(vec3 x) {
    float length_squared = dot(x, x);
    if (!(length_squared > kMinLengthSquared)) return vec3(0.0);
    return x * (1.0 / sqrt(length_squared));
}

float safe_pow(float x, float e) {
    if (x > 0.0) return pow(x, e);
    return e == 0.0 ? 1.0 : 0.0;
}

// The linear colour of a surface point with normal n seen along v (towards the eye); neither
// needs to be unit length.
vec3 phong(vec3 n, vec3 v) {
    n = safe_normalize(n);
    v = safe_normalize(v);
    vec3 l = u_light.direction;

    float n_dot_l = dot(n, l);
    float diffuse_factor = max(n_dot_l, 0.0);
    float specular_factor = 0.0;
    if (n_dot_l > 0.0) {
#ifdef SPECULAR_BLINN
        vec3 h = safe_normalize(l + v);
        specular_factor = safe_pow(max(dot(n, h), 0.0), 4.0 * u_material.shininess);
#else
        vec3 r = 2.0 * n_dot_l * n - l;
        specular_factor = safe_pow(max(dot(r, v), 0.0), u_material.shininess);
#endif
    }

    vec3 diffuse = diffuse_factor * u_light.diffuse * u_material.diffuse;
    vec3 specular = specular_factor * u_light.specular * u_material.specular;
    vec3 ambient = u_light.ambient * u_material.ambient;
    return max(u_terms.x * diffuse + u_terms.y * specular + u_terms.z * ambient +
               u_terms.w * u_material.emissive, vec3(0.0));
}

float srgb_encode(float c) {
    return c <= 0.0031308 ? 12.92 * c : 1.055 * pow(c, 1.0 / 2.4) - 0.055;
}

vec3 map_output(vec3 c) {
    c = max(c, vec3(0.0));
    if (u_tone_map == 1) {
        c = c / (vec3(1.0) + c);
    } else {
        c = min(c, vec3(1.0));
    }
    if (u_encoding == 1) {
        c = vec3(srgb_encode(c.r), srgb_encode(c.g), srgb_encode(c.b));
    }
    return c;
}

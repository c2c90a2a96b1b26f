#version 330 core
// World-space Phong, per fragment:
//   I = max(n.l,0) s_d*m_d + max(r.v,0)^sh s_s*m_s + s_a*m_a + m_e,   r = 2n(n.l) - l
// The guards are those of renderer/phong_reference.hpp, written the same way.

in vec3 v_world_position;
in vec3 v_world_normal;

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
uniform int u_tone_map;   // 0 clamp, 1 Reinhard
uniform int u_encoding;   // 0 linear, 1 sRGB
uniform vec4 u_terms;     // 1 or 0: diffuse, specular, ambient, emissive switched on

out vec4 frag_colour;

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

void main() {
    vec3 n = safe_normalize(v_world_normal);
    vec3 v = safe_normalize(u_eye - v_world_position);
    vec3 l = u_light.direction;

    float n_dot_l = dot(n, l);
    float diffuse_factor = max(n_dot_l, 0.0);
    float specular_factor = 0.0;
    if (n_dot_l > 0.0) {
        vec3 r = 2.0 * n_dot_l * n - l;
        specular_factor = safe_pow(max(dot(r, v), 0.0), u_material.shininess);
    }

    vec3 diffuse = diffuse_factor * u_light.diffuse * u_material.diffuse;
    vec3 specular = specular_factor * u_light.specular * u_material.specular;
    vec3 ambient = u_light.ambient * u_material.ambient;
    vec3 colour = max(u_terms.x * diffuse + u_terms.y * specular + u_terms.z * ambient +
                      u_terms.w * u_material.emissive, vec3(0.0));
    frag_colour = vec4(map_output(colour), 1.0);
}

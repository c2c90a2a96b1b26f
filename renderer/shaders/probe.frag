// The shading probe (renderer/gl/shading_probe.hpp): evaluates the model of phong_model.glsl at
// arbitrary inputs, one per pixel of an RGBA32F target, so what the GPU computes can be
// compared with the CPU reference number by number. rgb: phong(0, n, v) with the scene's
// lights, linear, or mapped with PROBE_MAPPED; a: the first light's specular factor. PROBE_N and PROBE_V, when defined, are the inputs as
// constants (one pixel), so the compiler can fold the whole evaluation.

uniform sampler2D u_normals;  // RGB32F: the n of each pixel, as the fragment shader would get it
uniform sampler2D u_views;    // RGB32F: the v (towards the eye)

out vec4 frag_colour;

void main() {
#ifdef PROBE_N
    vec3 n = PROBE_N;
    vec3 v = PROBE_V;
#else
    ivec2 p = ivec2(gl_FragCoord.xy);
    vec3 n = texelFetch(u_normals, p, 0).xyz;
    vec3 v = texelFetch(u_views, p, 0).xyz;
#endif
    Light light = u_lights[0];
    vec3 f = light_factors(light.type, light.position, light.direction, vec3(1.0, light.falloff), light.cos_outer,
                           light.cone_scale, light.edge_u, light.edge_v, kRectDrawMode, kRectGridSide, vec3(0.0), safe_normalize(n),
                           safe_normalize(v), u_material.shininess, kBlinn, kStablePower, true);
    vec3 c = phong(vec3(0.0), n, v, vec3(1.0));
#ifdef PROBE_MAPPED
    c = map_output(c);
#endif
    frag_colour = vec4(c, f.y);
}

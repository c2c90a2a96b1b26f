// World-space Phong, vertex stage: positions and normals to world space. The normal matrix
// transpose(inverse(mat3(model))) comes from the CPU, computed in double once per draw.
// SHADING_VERTEX (Gouraud) evaluates the model here and interpolates the colour.

layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;

uniform mat4 u_model;
uniform mat4 u_view_projection;
uniform mat3 u_normal_matrix;

out vec3 v_world_position;
out vec3 v_world_normal;
#ifdef SHADING_VERTEX
out vec3 v_colour;  // linear, before the output mapping
#endif

void main() {
    vec4 world = u_model * vec4(a_position, 1.0);
    v_world_position = world.xyz;
    v_world_normal = u_normal_matrix * a_normal;
#ifdef SHADING_VERTEX
    v_colour = phong(v_world_normal, u_eye - world.xyz);
#endif
    gl_Position = u_view_projection * world;
}

// World-space Phong, vertex stage: positions and normals to world space. The normal matrix
// transpose(inverse(mat3(model))) comes from the CPU, computed in double once per draw.
// SHADING_VERTEX (Gouraud) evaluates the model here and interpolates the colour.

layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec2 a_uv;

uniform mat4 u_model;
uniform mat4 u_view_projection;
uniform mat3 u_normal_matrix;

out vec3 v_world_position;
out vec3 v_world_normal;
#ifdef EXACT_SPHERE
out vec3 v_object_position;  // on the bounding box of the unit sphere
#endif
#ifdef EXACT_TEAPOT
uniform int u_teapot_patch_vertices;  // make_teapot's vertices a patch, (segments + 1)^2
out vec3 v_object_position;           // on the triangle
flat out int v_patch;  // the patch the triangle is on
#ifdef TEAPOT_POINTS_FLAT
// Every patch's control points, 16 a patch (mesh_teapot.hpp's teapot_control_points), and the
// patches across their edges (as phong.frag declares them).
layout(std140) uniform TeapotPoints {
    vec4 u_teapot_points[512];
    ivec4 u_teapot_neighbours[32];
};
flat out vec3 v_teapot_points[16];  // the control points of the patch the triangle is on
#endif
#endif
#ifdef EXACT_TORUS
out vec3 v_object_position;  // on the triangle
#endif
out vec2 v_uv;
#ifdef SHADING_VERTEX
out vec3 v_colour;  // linear, before the output mapping (TEXTURE_DIFFUSE: the untextured part)
#ifdef TEXTURE_DIFFUSE
out vec3 v_textured;  // the part the texture multiplies
#endif
#endif

void main() {
#ifdef EXACT_SPHERE
    // The cube mesh (half-extent 1/sqrt(3)) blown up to the unit sphere's bounding box.
    vec3 object = a_position * 1.7320508075688772;
    v_object_position = object;
    vec4 world = u_model * vec4(object, 1.0);
#else
    vec4 world = u_model * vec4(a_position, 1.0);
#endif
#ifdef EXACT_TEAPOT
    v_object_position = a_position;
    int patch_index = gl_VertexID / u_teapot_patch_vertices;  // every corner's the same
    v_patch = patch_index;
#ifdef TEAPOT_POINTS_FLAT
    for (int k = 0; k < 16; ++k) v_teapot_points[k] = u_teapot_points[16 * patch_index + k].xyz;
#endif
#endif
#ifdef EXACT_TORUS
    v_object_position = a_position;
#endif
    v_world_position = world.xyz;
    v_world_normal = u_normal_matrix * a_normal;
    v_uv = a_uv;
#ifdef SHADING_VERTEX
#ifdef TEXTURE_DIFFUSE
    v_colour = phong_plain_part(world.xyz, v_world_normal, u_eye - world.xyz);
    v_textured = phong_textured_part(world.xyz, v_world_normal, u_eye - world.xyz);
#else
    v_colour = phong(world.xyz, v_world_normal, u_eye - world.xyz, vec3(1.0));
#endif
#endif
#ifdef FLAT_LIGHT_COPIES
    FLAT_LIGHT_COPIES
#endif
    gl_Position = u_view_projection * world;
}

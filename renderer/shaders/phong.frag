// World-space Phong, per fragment (Phong shading) by default; SHADING_FLAT shades with the
// triangle's own normal, SHADING_VERTEX outputs the colour interpolated from the vertices.

in vec3 v_world_position;
in vec3 v_world_normal;
#ifdef SHADING_VERTEX
in vec3 v_colour;
#endif

out vec4 frag_colour;

void main() {
#if defined(BASELINE_CONSTANT)
    // The benchmark's baseline: the same geometry and pixels, no lighting at all.
    vec3 colour = u_material.diffuse;
#elif defined(SHADING_VERTEX)
    vec3 colour = v_colour;
#elif defined(SHADING_FLAT)
    // The face's normal from the screen-space derivatives of the position, turned to the side
    // the triangle's winding calls outside (what the CPU reference's cross(b - a, c - a) is).
    vec3 face = cross(dFdx(v_world_position), dFdy(v_world_position));
    vec3 colour = phong(gl_FrontFacing ? face : -face, u_eye - v_world_position);
#else
    vec3 colour = phong(v_world_normal, u_eye - v_world_position);
#endif
    frag_colour = vec4(map_output(colour), 1.0);
}

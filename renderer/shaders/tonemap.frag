// The output mapping of an RGBA16F picture into the RGBA8 target: what phong.frag does at its
// end when the target is 8-bit, done here after the HDR values (and a multisample resolve)
// survived in floating point.
in vec2 v_uv;
uniform sampler2D u_linear;
out vec4 frag_colour;

void main() {
    frag_colour = vec4(map_output(texture(u_linear, v_uv).rgb), 1.0);
}

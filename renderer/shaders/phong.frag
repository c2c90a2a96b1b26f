// World-space Phong, per fragment (Phong shading) by default; SHADING_FLAT shades with the
// triangle's own normal, SHADING_VERTEX outputs the colour interpolated from the vertices.

in vec3 v_world_position;
in vec3 v_world_normal;
in vec2 v_uv;
#ifdef SHADING_VERTEX
in vec3 v_colour;
#ifdef TEXTURE_DIFFUSE
in vec3 v_textured;
#endif
#endif
#ifdef TEXTURE_DIFFUSE
uniform sampler2D u_diffuse_texture;  // sRGB texels, linear when sampled; repeats
#endif
#if defined(EXACT_SPHERE) || defined(EXACT_TEAPOT) || defined(EXACT_TORUS)
uniform mat4 u_model;
#endif
#ifdef EXACT_TORUS
in vec3 v_object_position;
uniform mat4 u_inverse_model;
uniform mat3 u_normal_matrix;
#endif
#ifdef EXACT_SPHERE
in vec3 v_object_position;
uniform mat4 u_inverse_model;
uniform mat3 u_normal_matrix;
uniform mat4 u_view_projection;
#endif

#ifdef EXACT_TEAPOT
in vec3 v_object_position;
uniform mat4 u_inverse_model;
uniform mat3 u_normal_matrix;
// The patch's control point (i, j), the coefficient of B_i(u) B_j(v), at [4 i + j]:
// mesh_teapot.hpp's teapot_control_points, placed as make_teapot places its vertices.
flat in int v_patch;
#ifdef TEAPOT_POINTS_FLAT
flat in vec3 v_teapot_points[16];  // the patch's, from phong.vert
#endif
layout(std140) uniform TeapotPoints {
    vec4 u_teapot_points[512];  // patch p's at [16 p + 4 i + j]
    // Patch p's neighbours across its edges v = 0, u = 1, v = 1, u = 0: mesh_teapot.hpp's
    // teapot_neighbour_codes (q * 8 + edge * 2 + reversed, or -1).
    ivec4 u_teapot_neighbours[32];
};

// The patch's point and tangents dP/du, dP/dv at uv, from its 16 control points.
void teapot_surface(const vec3 c[16], vec2 uv, out vec3 p, out vec3 du, out vec3 dv) {
    vec2 s = 1.0 - uv;
    vec4 bu = vec4(s.x * s.x * s.x, 3.0 * uv.x * s.x * s.x, 3.0 * uv.x * uv.x * s.x, uv.x * uv.x * uv.x);
    vec4 bv = vec4(s.y * s.y * s.y, 3.0 * uv.y * s.y * s.y, 3.0 * uv.y * uv.y * s.y, uv.y * uv.y * uv.y);
    vec4 dbu = vec4(-3.0 * s.x * s.x, 3.0 * s.x * s.x - 6.0 * uv.x * s.x, 6.0 * uv.x * s.x - 3.0 * uv.x * uv.x,
                    3.0 * uv.x * uv.x);
    vec4 dbv = vec4(-3.0 * s.y * s.y, 3.0 * s.y * s.y - 6.0 * uv.y * s.y, 6.0 * uv.y * s.y - 3.0 * uv.y * uv.y,
                    3.0 * uv.y * uv.y);
    p = du = dv = vec3(0.0);
    for (int i = 0; i < 4; ++i) {
        vec3 row = bv.x * c[4 * i] + bv.y * c[4 * i + 1] + bv.z * c[4 * i + 2] + bv.w * c[4 * i + 3];
        vec3 row_dv = dbv.x * c[4 * i] + dbv.y * c[4 * i + 1] + dbv.z * c[4 * i + 2] + dbv.w * c[4 * i + 3];
        p += bu[i] * row;
        du += dbu[i] * row;
        dv += bu[i] * row_dv;
    }
}

// `steps` of Newton's method on P(uv) = o + t d from x = (uv, t): whether every step was taken
// (none grazing, none over 0.25 in u or v); delta, the last.
bool teapot_newton(const vec3 c[16], vec3 o, vec3 d, int steps, inout vec3 x, out vec3 delta) {
    bool settled = true;
    delta = vec3(0.0);
    for (int k = 0; k < steps; ++k) {
        vec3 p, du, dv;
        teapot_surface(c, x.xy, p, du, dv);
        vec3 f = o + x.z * d - p;
        vec3 n = cross(du, dv);
        float det = -dot(n, d);
        settled = settled && abs(det) > 1e-6 * length(n) * length(d);  // kTeapotGrazing
        delta = vec3(-dot(cross(dv, d), f), -dot(cross(d, du), f), dot(n, f)) / det;
        settled = settled && abs(delta.x) <= 0.25 && abs(delta.y) <= 0.25;
        if (settled) x += delta;
    }
    return settled;
}
#endif
#ifdef BASELINE_TEXTBOOK
uniform vec3 u_textbook[4];
#endif

out vec4 frag_colour;

// The diffuse texture's linear colour at uv, with the gradients the mip level comes from.
vec3 texel_at(vec2 uv, vec2 dx, vec2 dy) {
#ifdef TEXTURE_DIFFUSE
    return textureGrad(u_diffuse_texture, uv, dx, dy).rgb;
#else
    return vec3(1.0);
#endif
}

void main() {
#if defined(EXACT_SPHERE)
    // Ray-cast the unit sphere in object space, from the eye through this box fragment; the
    // nearer root in front of the eye, with the stable pair of roots.
    vec3 o = (u_inverse_model * vec4(u_eye, 1.0)).xyz;
    vec3 d = v_object_position - o;
    float a = dot(d, d);
    float half_b = dot(o, d);
    float c = dot(o, o) - 1.0;
    float discriminant = half_b * half_b - a * c;
#ifdef SPHERE_COVERAGE
    // Multisampled: how far this pixel's centre lies outside the outline, in pixels (the ray's
    // closest approach to the centre less the radius, over its rate across the screen; before
    // any discard, as derivatives need every fragment of the quad), turned into the part of
    // the pixel the disc covers, which goes out as alpha and alpha-to-coverage makes samples:
    // the box's fragments run once a pixel, so the outline would otherwise be as hard as with
    // one sample.
    vec3 closest = o - (half_b / a) * d;
    float miss = length(closest) - 1.0;
    float coverage = clamp(0.5 - miss / max(length(vec2(dFdx(miss), dFdy(miss))), 1e-12), 0.0, 1.0);
    vec3 p;
    if (discriminant < 0.0) {
        // Missed, on an outline pixel: the rim point nearest the ray stands for the covered part.
        if (!(coverage > 0.0 && dot(closest - o, d) > 0.0)) discard;
        p = normalize(closest);
    } else {
        float q = -(half_b + (half_b < 0.0 ? -1.0 : 1.0) * sqrt(discriminant));
        float t0 = q / a, t1 = c / q;
        float t = min(t0, t1) > 0.0 ? min(t0, t1) : max(t0, t1);
        if (!(t > 0.0)) discard;
        p = o + t * d;
    }
#else
    if (discriminant < 0.0) discard;
    float q = -(half_b + (half_b < 0.0 ? -1.0 : 1.0) * sqrt(discriminant));
    float t0 = q / a, t1 = c / q;
    float t = min(t0, t1) > 0.0 ? min(t0, t1) : max(t0, t1);
    if (!(t > 0.0)) discard;
    vec3 p = o + t * d;
#endif
    vec3 world = (u_model * vec4(p, 1.0)).xyz;
    vec4 clip = u_view_projection * vec4(world, 1.0);
    gl_FragDepth = clip.z / clip.w * 0.5 + 0.5;
    // The sphere's own texture coordinates (core/geometry/mesh.hpp's): u from the longitude, v from
    // the latitude. Their gradients come from whichever of u and u + 0.5 (mod 1) is continuous
    // here, so the seam at the back does not pick the coarsest mip level.
    const float kPi = 3.14159265358979;
    float longitude = atan(p.x, p.z) / (2.0 * kPi);
    vec2 uv = vec2(0.5 + longitude, 0.5 + asin(clamp(p.y, -1.0, 1.0)) / kPi);
    vec2 alt = vec2(fract(longitude + 1.0), uv.y);
    vec2 dx = dFdx(uv), dy = dFdy(uv), dx2 = dFdx(alt), dy2 = dFdy(alt);
    if (abs(dx2.x) + abs(dy2.x) < abs(dx.x) + abs(dy.x)) {
        dx = dx2;
        dy = dy2;
    }
    vec3 colour = phong(world, u_normal_matrix * p, u_eye - world, texel_at(uv, dx, dy));
#elif defined(EXACT_TEAPOT)
    // The fragment's ray moved onto the surface by Newton's method from the triangle's point
    // (t = 1) and parameters: mesh_teapot.hpp's refine_teapot_hit, in float and TEAPOT_STEPS
    // (kTeapotGpuSteps) steps; with TEAPOT_CROSSING (the program that draws the triangles of the
    // patches' edge quads) TEAPOT_ACROSS_STEPS more on the neighbouring patch where they end
    // past an edge it shares; and the patch's normal where they end. Where the steps do not
    // settle (a grazing ray, a pole), the triangle's point with its patch's normal at its
    // parameters, as there. The triangle's depth stands: the reference's visibility is the
    // triangles' too.
    vec3 c[16];
#ifdef TEAPOT_POINTS_FLAT
    for (int k = 0; k < 16; ++k) c[k] = v_teapot_points[k];
#else
    for (int k = 0; k < 16; ++k) c[k] = u_teapot_points[16 * v_patch + k].xyz;
#endif
    vec3 o = (u_inverse_model * vec4(u_eye, 1.0)).xyz;
    vec3 d = v_object_position - o;
    vec3 x = vec3(v_uv, 1.0), delta;
    bool settled = teapot_newton(c, o, d, TEAPOT_STEPS, x, delta);
#ifdef TEAPOT_CROSSING
    // (The triangles of the patches' edge quads.) Past an edge (the one farthest past) a patch
    // shares: across it, once.
    int patch = v_patch;
    vec4 past = vec4(-x.y, x.x - 1.0, x.y - 1.0, -x.x);
    float most = max(max(past.x, past.y), max(past.z, past.w));
    if (settled && most > 0.0) {
        int edge = past.x == most ? 0 : past.y == most ? 1 : past.z == most ? 2 : 3;
        int code = u_teapot_neighbours[v_patch][edge];
        if (code >= 0) {
            float along = clamp(edge == 0 || edge == 2 ? x.x : x.y, 0.0, 1.0);
            if ((code & 1) != 0) along = 1.0 - along;
            float inside = min(most, 0.5);
            int to = (code >> 1) & 3;
            x.xy = to == 0 ? vec2(along, inside) : to == 1 ? vec2(1.0 - inside, along)
                 : to == 2 ? vec2(along, 1.0 - inside) : vec2(inside, along);
            patch = code >> 3;
            for (int k = 0; k < 16; ++k) c[k] = u_teapot_points[16 * patch + k].xyz;
            settled = teapot_newton(c, o, d, TEAPOT_ACROSS_STEPS, x, delta);
        }
    }
#endif
    const float kSlack = 0.02;  // kTeapotRefineSlack
    settled = settled && abs(delta.x) + abs(delta.y) <= 0.01 && all(greaterThanEqual(x.xy, vec2(-kSlack))) &&
              all(lessThanEqual(x.xy, vec2(1.0 + kSlack)));
    if (!settled) {
        x = vec3(v_uv, 1.0);
#ifdef TEAPOT_CROSSING
        if (patch != v_patch) {
#ifdef TEAPOT_POINTS_FLAT
            for (int k = 0; k < 16; ++k) c[k] = v_teapot_points[k];
#else
            for (int k = 0; k < 16; ++k) c[k] = u_teapot_points[16 * v_patch + k].xyz;
#endif
        }
#endif
    }
    vec2 uv = x.xy;
    vec3 p, du, dv;
    teapot_surface(c, uv, p, du, dv);
    vec3 normal = cross(du, dv);
    // At a pole (a collapsed edge) the normal a hair inside the patch, as natural_normal takes it.
    for (float nudge = 1e-4; !(length(normal) > 1e-6) && nudge < 0.2; nudge *= 10.0) {
        teapot_surface(c, uv + mix(vec2(nudge), vec2(-nudge), greaterThanEqual(uv, vec2(0.5))), p, du, dv);
        normal = cross(du, dv);
    }
    vec3 world = (u_model * vec4(o + x.z * d, 1.0)).xyz;
    vec3 colour = phong(world, u_normal_matrix * normal, u_eye - world, texel_at(uv, dFdx(v_uv), dFdy(v_uv)));
#elif defined(EXACT_TORUS)
    // The fragment's ray moved onto the torus by TORUS_STEPS (kTorusGpuSteps) of Newton's method
    // on its distance, from the triangle's point (t = 1), and shaded with the torus's normal
    // there; where they do not settle (a grazing ray, a ray past the inner outline), the
    // triangle's point with the normal of the torus's point nearest it. The triangle's depth
    // stands, as the reference's visibility is the triangles' too.
    vec3 o = (u_inverse_model * vec4(u_eye, 1.0)).xyz;
    vec3 d = v_object_position - o;
    float t = torus_newton(o, d, 1.0, TORUS_STEPS, TORUS_RING, TORUS_TUBE).x;
    vec3 p = o + t * d;
    vec3 world = (u_model * vec4(p, 1.0)).xyz;
    vec3 colour = phong(world, u_normal_matrix * torus_gradient(p, TORUS_RING), u_eye - world,
                        texel_at(v_uv, dFdx(v_uv), dFdy(v_uv)));
#elif defined(BASELINE_CONSTANT)
    // The benchmark's baseline: the same geometry and pixels, no lighting at all.
    vec3 colour = u_material.diffuse;
#elif defined(BASELINE_TEXTBOOK)
    // The benchmark's second baseline: per-fragment Phong as a tutorial writes it, for one
    // directional light (u_textbook: towards the light, s_a, s_d, s_s): no guards, the power
    // as pow() of the clamped cosine.
    vec3 norm = normalize(v_world_normal);
    vec3 light_dir = normalize(u_textbook[0]);
    vec3 view_dir = normalize(u_eye - v_world_position);
    vec3 reflect_dir = reflect(-light_dir, norm);
    float diff = max(dot(norm, light_dir), 0.0);
    float spec = pow(max(dot(view_dir, reflect_dir), 0.0), u_material.shininess);
    vec3 colour = u_textbook[1] * u_material.ambient + diff * u_textbook[2] * u_material.diffuse +
                  spec * u_textbook[3] * u_material.specular + u_material.emissive;
#elif defined(SHADING_VERTEX) && defined(TEXTURE_DIFFUSE)
    vec3 colour = clamp_linear(v_colour + texel_at(v_uv, dFdx(v_uv), dFdy(v_uv)) * v_textured);
#elif defined(SHADING_VERTEX)
    vec3 colour = v_colour;
#elif defined(SHADING_FLAT)
    // The face's normal from the screen-space derivatives of the position, turned to the side
    // the triangle's winding calls outside (what the CPU reference's cross(b - a, c - a) is).
    vec3 face = cross(dFdx(v_world_position), dFdy(v_world_position));
    vec3 colour = phong(v_world_position, gl_FrontFacing ? face : -face, u_eye - v_world_position,
                        texel_at(v_uv, dFdx(v_uv), dFdy(v_uv)));
#else
    vec3 colour = phong(v_world_position, v_world_normal, u_eye - v_world_position,
                        texel_at(v_uv, dFdx(v_uv), dFdy(v_uv)));
#endif
#ifdef SPHERE_COVERAGE
    float alpha = coverage;
#else
    float alpha = 1.0;
#endif
#ifdef LINEAR_OUTPUT
    frag_colour = vec4(colour, alpha);  // an RGBA16F target: mapped later (tonemap.frag)
#else
    frag_colour = vec4(map_output(colour), alpha);
#endif
}

#include "renderer/reference/reference_renderer.hpp"

#include "core/scene/quality_budget.hpp"
#include "renderer/reference/rect_budget.hpp"

#include "core/scene/camera.hpp"
#include "core/geometry/mesh_teapot.hpp"
#include "core/imaging/image_compare.hpp"
#include "core/imaging/srgb.hpp"
#include "renderer/reference/phong_reference.hpp"

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/matrix.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <stdexcept>
#include <tuple>
#include <limits>
#include <optional>
#include <vector>

namespace phonglab {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

struct Ray {
    glm::dvec3 origin;
    glm::dvec3 direction;  // world space, unit length
};

struct Hit {
    double t = kInfinity;
    glm::dvec3 position{0.0};  // world space
    glm::dvec3 normal{0.0};    // world space, not normalised
    glm::dvec2 uv{0.0};        // texture coordinates
};

// Where each pixel's ray hit the surface, for the truth's inner edges (mark_inner_edges).
struct SurfaceRecord {
    std::vector<glm::dvec3> position;  // world space
    std::vector<glm::dvec3> normal;    // world space, unit length
};

}  // namespace

glm::dvec3 sample_texture(const Image& image, const glm::dvec2& uv) {
    // GL_LINEAR on the base level with GL_REPEAT, texels decoded from sRGB before filtering;
    // GL's row t = 0 is the image's last row.
    const auto wrap = [](int i, int n) { return ((i % n) + n) % n; };
    const double x = uv.x * image.width - 0.5, y = uv.y * image.height - 0.5;
    const int x0 = static_cast<int>(std::floor(x)), y0 = static_cast<int>(std::floor(y));
    const double fx = x - x0, fy = y - y0;
    const auto texel = [&](int i, int j) {
        const std::uint8_t* p = &image.pixels[(std::size_t(image.height - 1 - wrap(j, image.height)) * std::size_t(image.width) +
                                                std::size_t(wrap(i, image.width))) * 4];
        return glm::dvec3(srgb_to_linear(p[0] / 255.0), srgb_to_linear(p[1] / 255.0), srgb_to_linear(p[2] / 255.0));
    };
    return (1 - fy) * ((1 - fx) * texel(x0, y0) + fx * texel(x0 + 1, y0)) +
           fy * ((1 - fx) * texel(x0, y0 + 1) + fx * texel(x0 + 1, y0 + 1));
}

namespace {

// Shared by both geometries: camera rays through pixel centres, shading of a hit.
class PixelSetup {
public:
    PixelSetup(const Scene& scene, int width, int height, const Image* texture,
               const std::map<std::string, const Image*>* mesh_textures = nullptr)
        : scene_(scene), texture_(scene.material.diffuse_texture.empty() ? nullptr : texture),
          mesh_textures_(mesh_textures), width_(width),
          height_(height), eye_(eye_position(scene.camera)),
          view_projection_(projection_matrix(scene.camera, double(width) / double(height)) *
                           view_matrix(scene.camera)),
          inverse_view_projection_(glm::inverse(view_projection_)),
          forward_(glm::normalize(scene.camera.target - eye_)) {
        // Every pixel centre's ray, computed once: the triangle loop asks for the same pixel once
        // per triangle whose bounding box covers it.
        rays_.reserve(std::size_t(width) * std::size_t(height));
        for (int y = 0; y < height; ++y) {
            for (int x = 0; x < width; ++x) rays_.push_back(ray_at(x + 0.5, y + 0.5));
        }
    }

    const Ray& ray(int x, int y) const { return rays_[std::size_t(y) * std::size_t(width_) + std::size_t(x)]; }
    // Through any point of the picture (pixel units, y down).
    Ray ray_at(double px, double py) const {
        const double ndc_x = px / width_ * 2.0 - 1.0;
        const double ndc_y = 1.0 - py / height_ * 2.0;
        const glm::dvec4 far_point = inverse_view_projection_ * glm::dvec4(ndc_x, ndc_y, 1.0, 1.0);
        return {eye_, glm::normalize(glm::dvec3(far_point) / far_point.w - eye_)};
    }

    // Pixel coordinates (x right, y down) of a world point, or nothing behind the near plane.
    std::optional<glm::dvec2> project(const glm::dvec3& world) const {
        const glm::dvec4 clip = view_projection_ * glm::dvec4(world, 1.0);
        if (clip.w <= scene_.camera.near_plane) return std::nullopt;
        return glm::dvec2((clip.x / clip.w + 1.0) * 0.5 * width_,
                          (1.0 - clip.y / clip.w) * 0.5 * height_);
    }

    bool in_depth_range(const Ray& ray, double t) const {
        // Depth along the view axis, as the GL clip planes test it.
        const double depth = t * glm::dot(ray.direction, forward_);
        return depth >= scene_.camera.near_plane && depth <= scene_.camera.far_plane;
    }

    // The model at a point, with the scene's specular model, or always Phong's for the truth;
    // the texture (when there is one) at uv multiplies m_d (and m_a with texture_ambient).
    // `material`: the scene's (the default), or one of its mesh_materials, with its own texture.
    glm::dvec3 shade_at(const glm::dvec3& position, const glm::dvec3& normal, bool truth, const glm::dvec2& uv,
                        const Material* material = nullptr) const {
        const SpecularModel model = truth ? SpecularModel::Phong : scene_.quality.specular;
        Material m = material ? *material : scene_.material;
        if (const Image* texture = texture_of(material ? *material : scene_.material)) {
            const glm::dvec3 texel = sample_texture(*texture, uv);
            m.diffuse = glm::vec3(glm::dvec3(m.diffuse) * texel);
            if (m.texture_ambient) m.ambient = glm::vec3(glm::dvec3(m.ambient) * texel);
        }
        const RectDraw rect = truth ? RectDraw{} : rect_draw_of(scene_.quality);
        return shade_lights<double>(m, scene_.lights, position, normal, eye_ - position, model, PowerForm::Stable, rect)
            .sum(scene_.terms);
    }
    glm::dvec3 shade_hit(const Hit& hit, bool truth) const { return shade_at(hit.position, hit.normal, truth, hit.uv); }

    // Gouraud with a texture: the part of a vertex's colour the texture multiplies, and the rest.
    std::pair<glm::dvec3, glm::dvec3> vertex_parts(const glm::dvec3& position, const glm::dvec3& normal,
                                                   const Material& material) const {
        const auto raw = [&](const Material& m) {
            const PhongTerms<double> t =
                shade_lights<double>(m, scene_.lights, position, normal, eye_ - position, scene_.quality.specular,
                                     PowerForm::Stable, rect_draw_of(scene_.quality));
            const TermSwitches& on = scene_.terms;
            return (on.diffuse ? t.diffuse : glm::dvec3(0.0)) + (on.specular ? t.specular : glm::dvec3(0.0)) +
                   (on.ambient ? t.ambient : glm::dvec3(0.0)) + (on.emissive ? t.emissive : glm::dvec3(0.0));
        };
        Material textured = material, plain = material;
        textured.specular = textured.emissive = glm::vec3(0.0f);
        if (!textured.texture_ambient) textured.ambient = glm::vec3(0.0f);
        plain.diffuse = glm::vec3(0.0f);
        if (plain.texture_ambient) plain.ambient = glm::vec3(0.0f);
        return {raw(textured), raw(plain)};
    }
    const Image* texture() const { return texture_; }
    // The texture a material is drawn with: the scene's own for its material, a mesh material's
    // by its path (mesh_textures), or none.
    const Image* texture_of(const Material& m) const {
        if (&m == &scene_.material) return texture_;
        if (!mesh_textures_ || m.diffuse_texture.empty()) return nullptr;
        const auto it = mesh_textures_->find(m.diffuse_texture);
        return it == mesh_textures_->end() ? nullptr : it->second;
    }
    ShadingFrequency frequency() const { return scene_.quality.frequency; }

    const glm::dvec3& eye() const { return eye_; }

private:
    const Scene& scene_;
    const Image* texture_;
    const std::map<std::string, const Image*>* mesh_textures_;
    int width_;
    int height_;
    glm::dvec3 eye_;
    glm::dmat4 view_projection_;
    glm::dmat4 inverse_view_projection_;
    glm::dvec3 forward_;     // the unit view axis
    std::vector<Ray> rays_;  // ray(x, y), row by row
};

// Möller–Trumbore; returns t and the barycentric weights of b and c.
std::optional<glm::dvec3> intersect_triangle(const Ray& ray, const glm::dvec3& a,
                                             const glm::dvec3& b, const glm::dvec3& c) {
    const glm::dvec3 ab = b - a;
    const glm::dvec3 ac = c - a;
    const glm::dvec3 p = glm::cross(ray.direction, ac);
    const double det = glm::dot(ab, p);
    if (std::abs(det) < 1e-300) return std::nullopt;
    const double inv_det = 1.0 / det;
    const glm::dvec3 s = ray.origin - a;
    const double u = glm::dot(s, p) * inv_det;
    if (u < 0.0 || u > 1.0) return std::nullopt;
    const glm::dvec3 q = glm::cross(s, ab);
    const double v = glm::dot(ray.direction, q) * inv_det;
    if (v < 0.0 || u + v > 1.0) return std::nullopt;
    const double t = glm::dot(ac, q) * inv_det;
    if (t <= 0.0) return std::nullopt;
    return glm::dvec3(t, u, v);
}

// The distance in pixels from p to the nearest of the triangle's three edge lines.
double distance_to_edges(const glm::dvec2& p, const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c) {
    double nearest = kInfinity;
    const glm::dvec2 corners[3] = {a, b, c};
    for (int e = 0; e < 3; ++e) {
        const glm::dvec2 from = corners[e], edge = corners[(e + 1) % 3] - from;
        const double length = glm::length(edge);
        if (length > 0.0) nearest = std::min(nearest, std::abs(edge.x * (p.y - from.y) - edge.y * (p.x - from.x)) / length);
    }
    return nearest;
}

// The exact surface where a triangle is hit: given the triangle's corners and the ray, it
// moves the hit (its t, position, normal and texture coordinates, interpolated on the
// triangle) onto the surface. Null: the interpolated vertex normals.
using ExactSurface = std::function<void(const std::array<std::uint32_t, 3>& corners, const Ray& ray, Hit& hit)>;

// From which of the teapot's triangles a hit may cross to the neighbouring patch.
enum class Across { FromEdgeQuads, FromAll };

// The teapot's: the hit refined onto the patch the triangle is on (refine_teapot_hit, from the
// triangle's t and patch parameters, `steps` of Newton's; `across_steps` more on the
// neighbouring patch where they end past an edge it shares, from the triangles `across` says)
// and the patch's normal where it ends. Where the refinement does not settle, the triangle's
// point with its patch's normal at its interpolated parameters. `level`: make_teapot's level of
// the triangles drawn. The GPU's mode: kTeapotGpuSteps, kTeapotGpuAcrossSteps, from the edge
// quads (as PhongRenderer draws them); the truth: kTeapotRefineIterations, from all.
ExactSurface teapot_exact_surface(const Scene& scene, int level, int steps, int across_steps, Across across) {
    const glm::dmat4 model = model_matrix(scene.transform);
    const glm::dmat4 inverse_model = glm::inverse(model);
    const glm::dmat3 normals = normal_matrix(model);
    return [=](const std::array<std::uint32_t, 3>& corners, const Ray& ray, Hit& hit) {
        int patch = teapot_patch_of(level, corners[0]);
        const bool may_cross = across == Across::FromAll ||
                               std::any_of(corners.begin(), corners.end(),
                                           [&](std::uint32_t v) { return teapot_vertex_on_border(level, v); });
        const glm::dvec3 origin(inverse_model * glm::dvec4(ray.origin, 1.0));
        const glm::dvec3 direction(inverse_model * glm::dvec4(ray.direction, 0.0));
        if (const auto x = refine_teapot_hit(patch, origin, direction, glm::dvec3(hit.uv, hit.t), steps,
                                             may_cross ? across_steps : 0)) {
            patch = x->patch;
            hit.uv = glm::dvec2(x->x.x, x->x.y);
            hit.t = x->x.z;
            hit.position = ray.origin + x->x.z * ray.direction;
        }
        hit.normal = normals * teapot_normal(patch, hit.uv.x, hit.uv.y);
    };
}

// The exact torus's (Quality::exact_torus): the hit moved onto the torus by the shader's lines
// (phong_model.glsl's torus_newton, kTorusGpuSteps steps from the triangle's t) and the torus's
// normal there; where they do not settle, the triangle's point with the normal of the torus's
// point nearest it.
ExactSurface torus_exact_surface(const Scene& scene) {
    const glm::dmat4 model = model_matrix(scene.transform);
    const glm::dmat4 inverse_model = glm::inverse(model);
    const glm::dmat3 normals = normal_matrix(model);
    return [=](const std::array<std::uint32_t, 3>&, const Ray& ray, Hit& hit) {
        const glm::dvec3 origin(inverse_model * glm::dvec4(ray.origin, 1.0));
        const glm::dvec3 direction(inverse_model * glm::dvec4(ray.direction, 0.0));
        const double t =
            Model<double>::torus_newton(origin, direction, hit.t, kTorusGpuSteps, kTorusRingRadius, kTorusTubeRadius).x;
        hit.t = t;
        hit.position = ray.origin + t * ray.direction;
        hit.normal = normals * Model<double>::torus_gradient(origin + t * direction, kTorusRingRadius);
    };
}

// One run's triangles, indices [first, end), in `material`; vertex colours (Gouraud) computed.
void draw_run(const PixelSetup& setup, ReferenceImage& out, std::vector<double>& nearest, const Mesh& mesh,
              const std::vector<glm::dvec3>& world, const std::vector<glm::dvec3>& world_normal,
              const std::vector<glm::dvec3>& vertex_colour, const std::vector<glm::dvec3>& vertex_textured,
              std::size_t first, std::size_t end, const Material& material, const ExactSurface* exact_surface,
              SurfaceRecord* record) {
    const ShadingFrequency frequency = setup.frequency();
    const Image* texture = setup.texture_of(material);
    for (std::size_t tri = first; tri + 2 < end; tri += 3) {
        const std::uint32_t ia = mesh.indices[tri], ib = mesh.indices[tri + 1],
                            ic = mesh.indices[tri + 2];
        // Screen bounding box of the triangle, one pixel of margin; whole image if it crosses
        // the near plane.
        int x0 = 0, y0 = 0, x1 = out.width - 1, y1 = out.height - 1;
        const auto pa = setup.project(world[ia]), pb = setup.project(world[ib]),
                   pc = setup.project(world[ic]);
        if (pa && pb && pc) {
            const glm::dvec2 lo = glm::min(*pa, glm::min(*pb, *pc));
            const glm::dvec2 hi = glm::max(*pa, glm::max(*pb, *pc));
            x0 = std::max(x0, static_cast<int>(std::floor(lo.x)) - 1);
            y0 = std::max(y0, static_cast<int>(std::floor(lo.y)) - 1);
            x1 = std::min(x1, static_cast<int>(std::ceil(hi.x)) + 1);
            y1 = std::min(y1, static_cast<int>(std::ceil(hi.y)) + 1);
        }
        for (int y = y0; y <= y1; ++y) {
            for (int x = x0; x <= x1; ++x) {
                const Ray& ray = setup.ray(x, y);
                const auto hit = intersect_triangle(ray, world[ia], world[ib], world[ic]);
                const std::size_t i = out.index(x, y);
                if (!hit || hit->x >= nearest[i] || !setup.in_depth_range(ray, hit->x)) continue;
                nearest[i] = hit->x;
                if (frequency == ShadingFrequency::Flat && pa && pb && pc) {
                    out.on_edge[i] = distance_to_edges(glm::dvec2(x + 0.5, y + 0.5), *pa, *pb, *pc) < 0.01;
                }
                const double wb = hit->y, wc = hit->z, wa = 1.0 - wb - wc;
                Hit h;
                h.t = hit->x;
                h.position = wa * world[ia] + wb * world[ib] + wc * world[ic];
                h.uv = wa * glm::dvec2(mesh.vertices[ia].uv) + wb * glm::dvec2(mesh.vertices[ib].uv) +
                       wc * glm::dvec2(mesh.vertices[ic].uv);
                if (frequency == ShadingFrequency::Vertex) {
                    out.linear[i] = wa * vertex_colour[ia] + wb * vertex_colour[ib] + wc * vertex_colour[ic];
                    if (texture) {
                        const glm::dvec3 part = wa * vertex_textured[ia] + wb * vertex_textured[ib] + wc * vertex_textured[ic];
                        out.linear[i] = glm::clamp(out.linear[i] + sample_texture(*texture, h.uv) * part, 0.0, 65504.0);
                    }
                } else {
                    if (frequency == ShadingFrequency::Flat) {
                        h.normal = glm::cross(world[ib] - world[ia], world[ic] - world[ia]);
                    } else if (exact_surface) {
                        (*exact_surface)({ia, ib, ic}, ray, h);
                    } else {
                        h.normal = wa * world_normal[ia] + wb * world_normal[ib] + wc * world_normal[ic];
                    }
                    out.linear[i] = setup.shade_at(h.position, h.normal, false, h.uv, &material);
                    if (record) {
                        record->position[i] = h.position;
                        record->normal[i] = glm::normalize(h.normal);
                    }
                }
                out.covered[i] = 1;
            }
        }
    }
}

// `truth_mesh`: drawn instead of the scene's (or the custom) mesh, on `exact_surface`.
void render_same_triangles(const Scene& scene, const PixelSetup& setup, ReferenceImage& out,
                           std::vector<double>& nearest, const CustomMesh* custom,
                           const Mesh* truth_mesh = nullptr, const ExactSurface* exact_surface = nullptr,
                           SurfaceRecord* record = nullptr) {
    Mesh built;
    const int level = effective_tessellation(scene, out.width, out.height);
    if (!custom && !truth_mesh) built = make_mesh(scene.shape, level);
    const Mesh& mesh = truth_mesh ? *truth_mesh : custom ? custom->mesh : built;
    const glm::dmat4 model = model_matrix(scene.transform);
    const glm::dmat3 normals = normal_matrix(model);
    // The exact teapot and the exact torus (Quality::exact_teapot, exact_torus): the shader's
    // lines, on the scene's triangles.
    ExactSurface own;
    if (!custom && !truth_mesh && scene.quality.frequency == ShadingFrequency::Fragment) {
        if (uses_exact_teapot(scene)) {
            own = teapot_exact_surface(scene, teapot_level(level), kTeapotGpuSteps, kTeapotGpuAcrossSteps, Across::FromEdgeQuads);
        } else if (uses_exact_torus(scene)) {
            own = torus_exact_surface(scene);
        }
        if (own) exact_surface = &own;
    }

    std::vector<glm::dvec3> world(mesh.vertices.size());
    std::vector<glm::dvec3> world_normal(mesh.vertices.size());
    for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
        world[i] = glm::dvec3(model * glm::dvec4(glm::dvec3(mesh.vertices[i].position), 1.0));
        world_normal[i] = normals * glm::dvec3(mesh.vertices[i].normal);
    }
    // The runs of triangles drawn in one material: each group with its own (Scene::mesh_materials,
    // as PhongRenderer draws them), or all of them in the scene's.
    std::vector<MeshGroup> runs = mesh.groups;
    const bool grouped = custom && !truth_mesh && !mesh.groups.empty() && !scene.mesh_materials.empty();
    if (!grouped) runs = {MeshGroup{"", 0, std::uint32_t(mesh.indices.size())}};
    // Gouraud: the model at the vertices, its colour interpolated as the GPU interpolates; for
    // each run, at the vertices it uses, with its material.
    const ShadingFrequency frequency = scene.quality.frequency;
    std::vector<glm::dvec3> vertex_colour, vertex_textured;
    std::vector<std::size_t> coloured_for;  // the run (+1) each vertex's colour is for
    if (frequency == ShadingFrequency::Vertex) {
        vertex_colour.resize(world.size());
        vertex_textured.resize(world.size());
        coloured_for.assign(world.size(), 0);
    }
    for (std::size_t run = 0; run < runs.size(); ++run) {
        const Material& material = grouped ? material_of_group(scene, runs[run].material) : scene.material;
        const bool textured = setup.texture_of(material) != nullptr;
        const std::size_t end = std::min(mesh.indices.size(), std::size_t(runs[run].first) + runs[run].count);
        if (frequency == ShadingFrequency::Vertex) {
            for (std::size_t k = runs[run].first; k < end; ++k) {
                const std::uint32_t i = mesh.indices[k];
                if (coloured_for[i] == run + 1) continue;
                coloured_for[i] = run + 1;
                if (textured) {
                    std::tie(vertex_textured[i], vertex_colour[i]) = setup.vertex_parts(world[i], world_normal[i], material);
                } else {
                    vertex_colour[i] = setup.shade_at(world[i], world_normal[i], false, glm::dvec2(0.0), &material);
                    vertex_textured[i] = glm::dvec3(0.0);
                }
            }
        }
        draw_run(setup, out, nearest, mesh, world, world_normal, vertex_colour, vertex_textured, runs[run].first, end,
                 material, exact_surface, record);
    }
}


// Exact shapes, intersected in object space. `direction` need not be unit length; t is in
// units of it, so the world hit is model * (origin + t direction) for the same t.
struct ObjectHit {
    double t;
    glm::dvec3 position;
    glm::dvec3 normal;
};

std::optional<ObjectHit> intersect_sphere(const glm::dvec3& o, const glm::dvec3& d) {
    const double a = glm::dot(d, d);
    const double half_b = glm::dot(o, d);
    const double c = glm::dot(o, o) - kSphereRadius * kSphereRadius;
    const double discriminant = half_b * half_b - a * c;
    if (discriminant < 0.0) return std::nullopt;
    const double root = std::sqrt(discriminant);
    // Numerically stable pair of roots.
    const double q = -(half_b + std::copysign(root, half_b));
    double t0 = q / a, t1 = c / q;
    if (t0 > t1) std::swap(t0, t1);
    const double t = t0 > 0.0 ? t0 : t1;
    if (!(t > 0.0)) return std::nullopt;
    const glm::dvec3 p = o + t * d;
    return ObjectHit{t, p, p / kSphereRadius};
}

std::optional<ObjectHit> intersect_box(const glm::dvec3& o, const glm::dvec3& d, double h,
                                       bool flat) {
    double t_near = -kInfinity, t_far = kInfinity;
    int axis_near = 0;
    for (int axis = 0; axis < 3; ++axis) {
        if (flat && axis == 2) continue;
        if (d[axis] == 0.0) {
            if (std::abs(o[axis]) > h) return std::nullopt;
            continue;
        }
        double ta = (-h - o[axis]) / d[axis], tb = (h - o[axis]) / d[axis];
        if (ta > tb) std::swap(ta, tb);
        if (ta > t_near) {
            t_near = ta;
            axis_near = axis;
        }
        t_far = std::min(t_far, tb);
    }
    if (flat) {
        // The plane z = 0 within the square: one intersection, normal +z whichever side.
        if (d.z == 0.0) return std::nullopt;
        const double t = -o.z / d.z;
        if (!(t > 0.0) || t < t_near || t > t_far) return std::nullopt;
        return ObjectHit{t, o + t * d, glm::dvec3(0.0, 0.0, 1.0)};
    }
    if (t_near > t_far || t_far <= 0.0 || t_near <= 0.0) return std::nullopt;
    glm::dvec3 normal(0.0);
    normal[axis_near] = d[axis_near] > 0.0 ? -1.0 : 1.0;
    return ObjectHit{t_near, o + t_near * d, normal};
}

double torus_distance(const glm::dvec3& p) {
    const double ring = std::sqrt(p.x * p.x + p.y * p.y) - kTorusRingRadius;
    return std::sqrt(ring * ring + p.z * p.z) - kTorusTubeRadius;
}

std::optional<ObjectHit> intersect_torus(const glm::dvec3& o, const glm::dvec3& d_raw) {
    // Sphere tracing of the exact signed distance, in object space with a unit direction,
    // started where the ray enters the bounding sphere.
    const double scale = glm::length(d_raw);
    const glm::dvec3 d = d_raw / scale;
    const double bound = kTorusRingRadius + kTorusTubeRadius;
    const double half_b = glm::dot(o, d);
    const double c = glm::dot(o, o) - bound * bound;
    const double discriminant = half_b * half_b - c;
    if (discriminant < 0.0) return std::nullopt;
    const double t_exit = -half_b + std::sqrt(discriminant);
    double t = std::max(0.0, -half_b - std::sqrt(discriminant));
    for (int step = 0; step < 2000 && t <= t_exit; ++step) {
        const double distance = torus_distance(o + t * d);
        if (distance < 1e-13) {
            const glm::dvec3 p = o + t * d;
            const glm::dvec3 ring_point =
                kTorusRingRadius * glm::normalize(glm::dvec3(p.x, p.y, 0.0));
            return ObjectHit{t / scale, p, glm::normalize(p - ring_point)};
        }
        t += distance;
    }
    return std::nullopt;
}

// The exact shape along one ray: the shaded colour, or nothing for a miss.
class AnalyticCaster {
public:
    AnalyticCaster(const Scene& scene, const PixelSetup& setup)
        : scene_(scene), setup_(setup), model_(model_matrix(scene.transform)), inverse_model_(glm::inverse(model_)),
          normals_(normal_matrix(model_)), origin_(glm::dvec3(inverse_model_ * glm::dvec4(setup.eye(), 1.0))) {}

    std::optional<ObjectHit> intersect(const Ray& ray) const {
        const glm::dvec3 direction = glm::dvec3(inverse_model_ * glm::dvec4(ray.direction, 0.0));
        std::optional<ObjectHit> hit;
        switch (scene_.shape) {
            case Shape::Sphere: hit = intersect_sphere(origin_, direction); break;
            case Shape::Cube: hit = intersect_box(origin_, direction, kCubeHalfExtent, false); break;
            case Shape::Plane: hit = intersect_box(origin_, direction, kPlaneHalfExtent, true); break;
            case Shape::Torus: hit = intersect_torus(origin_, direction); break;
            case Shape::Teapot: break;  // no exact form: render_reference uses the triangles
        }
        if (!hit || !setup_.in_depth_range(ray, hit->t)) return std::nullopt;
        return hit;
    }

    std::optional<glm::dvec3> cast(const Ray& ray, bool truth) const {
        const std::optional<ObjectHit> hit = intersect(ray);
        if (!hit) return std::nullopt;
        return shade(*hit, truth);
    }

    glm::dvec3 world_position(const ObjectHit& hit) const { return glm::dvec3(model_ * glm::dvec4(hit.position, 1.0)); }
    glm::dvec3 world_normal(const ObjectHit& hit) const { return glm::normalize(normals_ * hit.normal); }

    // The shaded colour of a hit intersect() found.
    glm::dvec3 shade(const ObjectHit& hit, bool truth) const {
        Hit h;
        h.t = hit.t;
        h.position = glm::dvec3(model_ * glm::dvec4(hit.position, 1.0));
        h.normal = normals_ * hit.normal;
        if (scene_.shape == Shape::Sphere) {  // the mesh's sphere mapping (mesh.hpp)
            const glm::dvec3& p = hit.position;
            const double pi = 3.14159265358979323846;
            h.uv = glm::dvec2(0.5 + std::atan2(p.x, p.z) / (2 * pi), 0.5 + std::asin(std::clamp(p.y, -1.0, 1.0)) / pi);
        }
        return setup_.shade_hit(h, truth);
    }

private:
    const Scene& scene_;
    const PixelSetup& setup_;
    glm::dmat4 model_, inverse_model_;
    glm::dmat3 normals_;
    glm::dvec3 origin_;
};

// Whether a crease of the shape (a cube's edge) passes within 0.01 px of the pixel's centre,
// along either axis (a diagonal crease within 0.007 px):
// the faces either side have different colours, and which one the GPU's rasteriser gives the
// pixel is a tie the reference cannot predict (as on_edge is for flat shading).
bool on_crease(const AnalyticCaster& caster, const PixelSetup& setup, const ObjectHit& centre, int x, int y) {
    constexpr double kNear = 0.01;
    for (const auto& [dx, dy] : {std::pair(kNear, 0.0), std::pair(-kNear, 0.0), std::pair(0.0, kNear), std::pair(0.0, -kNear)}) {
        const std::optional<ObjectHit> near = caster.intersect(setup.ray_at(x + 0.5 + dx, y + 0.5 + dy));
        if (near && near->normal != centre.normal) return true;
    }
    return false;
}

// Inside the outline, a surface that hides part of itself (the torus's near tube over its far
// side, the teapot's spout over its body) or cuts through itself (where the spout meets the
// body) has edges that tessellation moves, as it moves the outline: by the sagitta, and with
// colours as different as the outline's. (An OBJ's truth is its own triangles, so nothing moves
// its edges, but which side of one a pixel centre right on it falls is the rasteriser's tie, as
// on the outline.) Both pixels either side of such an edge are marked
// on_edge (so they count as silhouette pixels): 4-neighbours whose hits are not on one smooth
// piece, that is, each lies farther than 2% of the model's size from the other's tangent plane
// along its ray, or their normals differ by more than 0.5 rad. (Tested: the torus seen nearly
// edge-on gets such pixels, and the sphere, which has no inner edge, none.)
void mark_inner_edges(const Scene& scene, const PixelSetup& setup, const SurfaceRecord& record,
                      ReferenceImage& out) {
    const glm::dvec3 scale = glm::abs(glm::dvec3(scene.transform.scale));
    const double tolerance = 0.02 * std::max({scale.x, scale.y, scale.z});
    const double min_cos = std::cos(0.5);
    // How far the ray of pixel q passes from where p's tangent plane predicts it.
    const auto off_plane = [&](std::size_t p, std::size_t q, const Ray& ray_q) {
        const glm::dvec3& n = record.normal[p];
        const double along = glm::dot(ray_q.direction, n);
        if (std::abs(along) < 1e-9) return kInfinity;
        const double t_pred = glm::dot(record.position[p] - ray_q.origin, n) / along;
        return std::abs(glm::length(record.position[q] - ray_q.origin) - t_pred);
    };
    std::vector<std::uint8_t> edge(out.on_edge.size(), 0);
    for (int y = 0; y < out.height; ++y) {
        for (int x = 0; x < out.width; ++x) {
            const std::size_t p = out.index(x, y);
            if (!out.covered[p]) continue;
            for (const auto& [dx, dy] : {std::pair(1, 0), std::pair(0, 1)}) {
                if (x + dx >= out.width || y + dy >= out.height) continue;
                const std::size_t q = out.index(x + dx, y + dy);
                if (!out.covered[q]) continue;
                const bool apart = std::min(off_plane(p, q, setup.ray(x + dx, y + dy)),
                                            off_plane(q, p, setup.ray(x, y))) > tolerance;
                const bool turned = glm::dot(record.normal[p], record.normal[q]) < min_cos;
                if (apart || turned) edge[p] = edge[q] = 1;
            }
        }
    }
    for (std::size_t i = 0; i < edge.size(); ++i) out.on_edge[i] |= edge[i];
}

// The teapot's truth: its Bezier surface, which has no closed-form intersection. The rays hit a
// grid of 128 quads a patch side (kTeapotTruthGrid: 4 times level 7's triangles, which lie
// within 4e-5 of the bounding radius from the surface, measured), each hit is moved onto the
// patch by Newton's method (teapot_exact_surface) and shaded there with the surface's exact
// normal, per fragment, Phong. The grid decides only which patch a ray meets first.
constexpr int kTeapotTruthGrid = 6;  // make_teapot's own level: 2 << 6 = 128 quads a side

const Mesh& teapot_truth_mesh() {
    static const Mesh mesh = make_teapot(kTeapotTruthGrid);
    return mesh;
}

void render_teapot_truth(const Scene& scene_as_given, int width, int height, const Image* texture,
                         ReferenceImage& out) {
    Scene scene = scene_as_given;
    scene.quality.frequency = ShadingFrequency::Fragment;
    scene.quality.specular = SpecularModel::Phong;
    const PixelSetup setup(scene, width, height, texture);
    const ExactSurface exact = teapot_exact_surface(scene, kTeapotTruthGrid, kTeapotRefineIterations, kTeapotRefineIterations, Across::FromAll);
    std::vector<double> nearest(out.linear.size(), kInfinity);
    SurfaceRecord record{std::vector<glm::dvec3>(out.linear.size()), std::vector<glm::dvec3>(out.linear.size())};
    render_same_triangles(scene, setup, out, nearest, nullptr, &teapot_truth_mesh(), &exact, &record);
    mark_inner_edges(scene, setup, record, out);
}

void render_analytic(const Scene& scene, const PixelSetup& setup, ReferenceImage& out, bool truth) {
    const AnalyticCaster caster(scene, setup);
    // The torus hides part of itself: its inner edges (mark_inner_edges). (The sphere never
    // does; the cube's creases are the GPU's own, found by on_crease.)
    const bool inner_edges = truth && scene.shape == Shape::Torus;
    SurfaceRecord record;
    if (inner_edges) record = {std::vector<glm::dvec3>(out.linear.size()), std::vector<glm::dvec3>(out.linear.size())};
    for (int y = 0; y < out.height; ++y) {
        for (int x = 0; x < out.width; ++x) {
            const std::optional<ObjectHit> hit = caster.intersect(setup.ray(x, y));
            if (!hit) continue;
            const std::size_t i = out.index(x, y);
            out.linear[i] = caster.shade(*hit, truth);
            out.covered[i] = 1;
            if (scene.shape == Shape::Cube) out.on_edge[i] = on_crease(caster, setup, *hit, x, y) ? 1 : 0;
            if (inner_edges) {
                record.position[i] = caster.world_position(*hit);
                record.normal[i] = caster.world_normal(*hit);
            }
        }
    }
    if (inner_edges) mark_inner_edges(scene, setup, record, out);
}

}  // namespace

ReferenceImage render_reference(const Scene& scene_as_given, int width, int height,
                                ReferenceGeometry geometry, const CustomMesh* custom, const Image* texture,
                                const std::map<std::string, const Image*>* mesh_textures) {
    // With an accuracy budget, the same triangles and frequency as the GPU draws for it.
    Scene scene = drawn_scene_with_rect_lights(scene_as_given, width, height, custom);
    if (!custom && (uses_exact_teapot(scene) || uses_exact_torus(scene))) scene.quality.frequency = ShadingFrequency::Fragment;
    if (const Status drawable = check_model_matrix(model_matrix(scene.transform)); !drawable.ok()) {
        throw std::invalid_argument("render_reference: " + drawable.error().message);
    }
    ReferenceImage out;
    out.width = width;
    out.height = height;
    const std::size_t count = static_cast<std::size_t>(width) * height;
    out.linear.assign(count, glm::dvec3(scene.background));
    out.covered.assign(count, 0);
    out.on_edge.assign(count, 0);
    const PixelSetup setup(scene, width, height, texture, mesh_textures);
    // The exact sphere mode draws the analytic sphere: its "same triangles" are the exact shape,
    // shaded with the scene's specular model.
    const bool exact_sphere = scene.quality.exact_sphere && scene.shape == Shape::Sphere && !custom;
    if (exact_sphere) {
        render_analytic(scene, setup, out, geometry == ReferenceGeometry::Analytic);
    } else if (geometry == ReferenceGeometry::Analytic && !custom && scene.shape == Shape::Teapot) {
        render_teapot_truth(scene, width, height, texture, out);
    } else if (geometry == ReferenceGeometry::SameTriangles || custom || !has_analytic_form(scene.shape) ||
               (setup.texture() && scene.shape != Shape::Sphere)) {
        // (Textured, only the sphere's mapping has a closed form: the others use their triangles'.)
        std::vector<double> nearest(count, kInfinity);
        // An OBJ as the truth hides parts of itself too (the bunny's ears before its back): its
        // inner edges, as the torus's and the teapot's.
        const bool inner_edges = custom && geometry == ReferenceGeometry::Analytic;
        SurfaceRecord record;
        if (inner_edges) record = {std::vector<glm::dvec3>(count), std::vector<glm::dvec3>(count)};
        render_same_triangles(scene, setup, out, nearest, custom, nullptr, nullptr, inner_edges ? &record : nullptr);
        if (inner_edges) mark_inner_edges(scene, setup, record, out);
    } else {
        render_analytic(scene, setup, out, true);
    }
    return out;
}

std::vector<PixelRegion> reference_regions(const ReferenceImage& reference) {
    std::vector<PixelRegion> regions = classify_regions(reference.width, reference.height, reference.covered);
    for (std::size_t i = 0; i < regions.size() && i < reference.on_edge.size(); ++i) {
        if (reference.on_edge[i] && regions[i] == PixelRegion::Interior) regions[i] = PixelRegion::Silhouette;
    }
    return regions;
}

Image encode_truth_with_smooth_edges(const Scene& scene, const ReferenceImage& truth, int samples_per_axis) {
    Image image = encode_reference(truth, scene.output);
    if (samples_per_axis <= 1 || !has_analytic_form(scene.shape)) return image;
    const PixelSetup setup(scene, truth.width, truth.height, nullptr);  // (the bench: untextured)
    const AnalyticCaster caster(scene, setup);
    const std::vector<PixelRegion> regions = classify_regions(truth.width, truth.height, truth.covered);
    const glm::dvec3 background = map_output(glm::dvec3(scene.background), scene.output);
    const int n = samples_per_axis;
    for (int y = 0; y < truth.height; ++y) {
        for (int x = 0; x < truth.width; ++x) {
            if (regions[truth.index(x, y)] != PixelRegion::Silhouette) continue;
            // The mean of n x n stratified samples of the output-mapped colour, as a
            // multisample resolve averages the stored (mapped) samples.
            glm::dvec3 sum(0.0);
            for (int sy = 0; sy < n; ++sy) {
                for (int sx = 0; sx < n; ++sx) {
                    const auto c = caster.cast(setup.ray_at(x + (sx + 0.5) / n, y + (sy + 0.5) / n), true);
                    sum += c ? map_output(*c, scene.output) : background;
                }
            }
            const glm::dvec3 mean = sum / double(n * n);
            std::uint8_t* px = image.at(x, y);
            px[0] = quantize_unorm8(mean.x);
            px[1] = quantize_unorm8(mean.y);
            px[2] = quantize_unorm8(mean.z);
        }
    }
    return image;
}

Image encode_reference(const ReferenceImage& reference, const OutputSettings& output) {
    Image image(reference.width, reference.height);
    for (int y = 0; y < reference.height; ++y) {
        for (int x = 0; x < reference.width; ++x) {
            const glm::dvec3 c = map_output(reference.linear[reference.index(x, y)], output);
            std::uint8_t* px = image.at(x, y);
            px[0] = quantize_unorm8(c.x);
            px[1] = quantize_unorm8(c.y);
            px[2] = quantize_unorm8(c.z);
            px[3] = 255;
        }
    }
    return image;
}

}  // namespace phonglab

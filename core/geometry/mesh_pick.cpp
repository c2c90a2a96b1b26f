#include "core/geometry/mesh_pick.hpp"

#include "core/scene/camera.hpp"

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include <limits>

namespace phonglab {

std::optional<std::size_t> pick_triangle(const Mesh& mesh, const Transform& transform, const Camera& camera,
                                         int width, int height, double x, double y) {
    if (width <= 0 || height <= 0) return std::nullopt;
    // The ray in the mesh's own space: the pixel's points on the near and far planes, unprojected.
    // An affine model keeps the ray's parameter, so t orders the hits as the depth buffer does.
    const glm::dmat4 model = model_matrix(transform);
    const glm::dmat4 to_model =
        glm::inverse(projection_matrix(camera, double(width) / double(height)) * view_matrix(camera) * model);
    const double ndc_x = 2.0 * x / width - 1.0, ndc_y = 1.0 - 2.0 * y / height;
    const glm::dvec4 near4 = to_model * glm::dvec4(ndc_x, ndc_y, -1.0, 1.0);
    const glm::dvec4 far4 = to_model * glm::dvec4(ndc_x, ndc_y, 1.0, 1.0);
    const glm::dvec3 origin = glm::dvec3(near4) / near4.w;
    const glm::dvec3 direction = glm::dvec3(far4) / far4.w - origin;  // t in [0, 1]: near to far

    std::optional<std::size_t> nearest;
    double nearest_t = std::numeric_limits<double>::infinity();
    for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        // Möller-Trumbore, both faces.
        const glm::dvec3 a(mesh.vertices[mesh.indices[t]].position);
        const glm::dvec3 e1 = glm::dvec3(mesh.vertices[mesh.indices[t + 1]].position) - a;
        const glm::dvec3 e2 = glm::dvec3(mesh.vertices[mesh.indices[t + 2]].position) - a;
        const glm::dvec3 p = glm::cross(direction, e2);
        const double det = glm::dot(e1, p);
        if (det == 0.0) continue;
        const glm::dvec3 s = origin - a;
        const double u = glm::dot(s, p) / det;
        if (u < 0.0 || u > 1.0) continue;
        const glm::dvec3 q = glm::cross(s, e1);
        const double v = glm::dot(direction, q) / det;
        if (v < 0.0 || u + v > 1.0) continue;
        const double hit = glm::dot(e2, q) / det;
        if (hit >= 0.0 && hit <= 1.0 && hit < nearest_t) {
            nearest_t = hit;
            nearest = t / 3;
        }
    }
    return nearest;
}

std::string group_of_triangle(const Mesh& mesh, std::size_t triangle) {
    const std::size_t index = triangle * 3;
    for (const MeshGroup& g : mesh.groups) {
        if (index >= g.first && index < std::size_t(g.first) + g.count) return g.material;
    }
    return "";
}

}  // namespace phonglab

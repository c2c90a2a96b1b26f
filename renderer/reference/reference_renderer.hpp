// CPU reference images in double precision, two ways:
//   * SameTriangles: ray-casts the very triangles the GPU draws (mesh.hpp, model transform
//     applied), interpolating their vertex normals with the ray's barycentric coordinates
//     (perspective-correct by construction). It differs from the GPU only in arithmetic, so it
//     isolates the shading.
//     It follows the scene's quality mode (flat, Gouraud or per-fragment; Phong or Blinn).
//   * Analytic: ray-casts the exact shape (sphere, cube, plane, torus) with its exact normal,
//     evaluating the Phong model per pixel whatever the quality mode: the truth every mode's
//     error is measured against.
//     The ground truth: it measures everything, tessellation included. The teapot, defined
//     by its Bezier patches, has no closed-form intersection: its rays hit a grid 128 quads a
//     patch side (4 times the finest level's triangles) and are shaded with the patches' exact
//     normal at the hit's parameters.
// Pixel (x, y), y counted from the top, is sampled at its centre, as GL rasterises.
#pragma once

#include "core/imaging/image.hpp"
#include "core/imaging/image_compare.hpp"
#include "core/geometry/mesh.hpp"
#include "core/scene/scene.hpp"

#include <glm/vec3.hpp>

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace phonglab {

enum class ReferenceGeometry : std::uint8_t { SameTriangles, Analytic };

struct ReferenceImage {
    int width = 0;
    int height = 0;
    std::vector<glm::dvec3> linear;     // shaded colour before output mapping; background if no hit
    std::vector<std::uint8_t> covered;  // 1 where a ray hit the surface
    // 1 where the pixel centre is within 0.01 px of an edge between faces of different colours:
    // with flat shading, an edge of the triangle that covers it; on the analytic cube, one of
    // its creases. Which face the GPU's rasteriser (fixed-point, 1/256 px) gives the pixel is a
    // tie the reference cannot predict.
    std::vector<std::uint8_t> on_edge;

    std::size_t index(int x, int y) const { return static_cast<std::size_t>(y) * width + x; }
};

// For SameTriangles the mesh is make_mesh(scene.shape, scene.tessellation), or `custom` when
// given; a custom mesh (an OBJ) is its own truth, so Analytic gives its triangles too. Throws
// std::invalid_argument for a model matrix check_model_matrix() refuses (camera.hpp).
// `texture`: the pixels of the material's diffuse texture (used only when the material names
// one), sampled as the GPU samples a magnified texture: bilinear on the base level, repeating,
// sRGB texels linearised before filtering (minified, the GPU's mipmaps differ: see README).
// `mesh_textures`: the textures of the custom mesh's own materials (Scene::mesh_materials), by
// each material's diffuse_texture (as PhongRenderer::set_mesh_textures takes them); a material
// whose texture is not there is drawn in its colour alone.
ReferenceImage render_reference(const Scene& scene, int width, int height,
                                ReferenceGeometry geometry, const CustomMesh* custom = nullptr,
                                const Image* texture = nullptr,
                                const std::map<std::string, const Image*>* mesh_textures = nullptr);

// One texel lookup as above, at GL texture coordinates uv (t = 0 the image's last row).
glm::dvec3 sample_texture(const Image& image, const glm::dvec2& uv);

// classify_regions() of the reference's coverage, with its on-edge pixels (flat shading, the
// cube's creases) as Silhouette too: reported, not asserted.
std::vector<PixelRegion> reference_regions(const ReferenceImage& reference);

// Output mapping (map_output) and 8-bit quantisation, exactly as the GPU's render target.
Image encode_reference(const ReferenceImage& reference, const OutputSettings& output);

// The ground truth picture for silhouettes too: `truth` (an Analytic render of `scene`) encoded,
// with every silhouette pixel replaced by the mean of samples_per_axis^2 stratified sub-pixel
// samples of the output-mapped exact shape, the edge a perfectly antialiased picture has.
Image encode_truth_with_smooth_edges(const Scene& scene, const ReferenceImage& truth, int samples_per_axis);

}  // namespace phonglab

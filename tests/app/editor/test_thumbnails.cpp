// The preset browser's tiles: each drawn under the live lights and camera on the sphere, at 64
// pixels without anti-aliasing, whatever budget the live scene holds.
#include "app/editor/thumbnails.hpp"

#include "core/scene/quality_budget.hpp"

#include <gtest/gtest.h>

namespace phonglab {
namespace {

TEST(Thumbnails, ATileIsTheSphereInTheMaterialWithoutAntiAliasing) {
    Scene live;
    live.shape = Shape::Torus;
    live.transform.scale = {2.0, 1.0, 1.0};
    live.quality.msaa = 4;
    live.quality.max_edge_error = 2;  // the live preview's silhouette budget
    live.lights[0].diffuse = {0.2f, 0.4f, 0.6f};
    Material gold;
    gold.shininess = 51.2f;
    const Scene tile = Thumbnails::thumbnail_scene(live, gold);
    EXPECT_EQ(tile.shape, Shape::Sphere);
    EXPECT_EQ(tile.transform, Transform{});
    EXPECT_EQ(tile.material, gold);
    EXPECT_EQ(tile.lights, live.lights);
    EXPECT_EQ(tile.camera, live.camera);
    EXPECT_EQ(drawn_scene(tile, 64, 64, nullptr).quality.msaa, 1) << "the budget chose samples for a tile";
}

}  // namespace
}  // namespace phonglab

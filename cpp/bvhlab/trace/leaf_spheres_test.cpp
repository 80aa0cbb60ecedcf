#include "bvhlab/trace/leaf_spheres.h"

#include <gtest/gtest.h>

#include <vector>

#include "bvhlab/pkd/build.h"
#include "bvhlab/scene/scene_family.h"

namespace bvhlab {
namespace {

TEST(LeafSpheres, AnArrayIsReadAsItIs) {
  const std::vector<Sphere> spheres{{{1, 2, 3}, 0.5f}, {{4, 5, 6}, 0.25f}};
  const LeafSpheres leaves(spheres);
  ASSERT_EQ(leaves.size(), 2u);
  EXPECT_EQ(leaves[1].center.y, 5.0f);
  EXPECT_EQ(leaves[1].radius, 0.25f);
}

TEST(LeafSpheres, APkdTreesNodeIsItsSphere) {
  for (const char* family : {"uniform", "mixed_radii"}) {
    const Scene scene = make_scene(*find_scene_family(family), 3000);
    const PkdTree tree = make_pkd_tree(scene.spheres);
    const LeafSpheres leaves(tree.view());
    ASSERT_EQ(leaves.size(), scene.spheres.size());
    for (std::size_t i = 0; i < leaves.size(); ++i) {
      const Sphere& want = scene.spheres[tree.nodes[i].id()];
      ASSERT_EQ(leaves[i].center.x, want.center.x) << family << " node " << i;
      ASSERT_EQ(leaves[i].center.y, want.center.y) << family << " node " << i;
      ASSERT_EQ(leaves[i].center.z, want.center.z) << family << " node " << i;
      ASSERT_EQ(leaves[i].radius, want.radius) << family << " node " << i;
    }
  }
}

}  // namespace
}  // namespace bvhlab

#include "bvhlab/pkd/traverse.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "bvhlab/homework/traverse.h"
#include "bvhlab/pkd/build.h"
#include "bvhlab/scene/scene_family.h"
#include "bvhlab/testing/testing.h"
#include "bvhlab/trace/traversals.h"

namespace bvhlab {
namespace {

std::vector<Hit> trace_all(const PkdView& tree, std::span<const Ray> rays, Query query,
                           std::vector<TraversalStats>* stats = nullptr) {
  std::vector<Hit> hits;
  for (const Ray& ray : rays) {
    TraversalStats counted;
    NoStats none;
    if (stats != nullptr) {
      hits.push_back(query == Query::closest ? trace_pkd<Query::closest>(tree, ray, counted)
                                             : trace_pkd<Query::any>(tree, ray, counted));
      stats->push_back(counted);
    } else {
      hits.push_back(query == Query::closest ? trace_pkd<Query::closest>(tree, ray, none)
                                             : trace_pkd<Query::any>(tree, ray, none));
    }
  }
  return hits;
}

/* Every registered line of the P-k-d tree this CPU runs (the packets, timed and counted) finds
   the single-ray traversal's nearest hits bit for bit, node included, and a hit for any-hit
   exactly where there is one. */
void expect_every_line_as_the_single_ray(const PkdTree& tree, std::span<const Ray> rays,
                                         std::span<const Hit> single, const std::string& what) {
  const TreeView view{tree.view()};
  for (const Traversal* line : test::lines_of(TreeKind::pkd)) {
    if (!line->supported()) continue;
    std::vector<TraversalStats> stats;
    for (const std::vector<Hit>& got :
         {test::trace_all(*line, view, rays),
          test::trace_all_counted(*line, view, rays, Query::closest, stats)})
      for (std::size_t i = 0; i < rays.size(); ++i) {
        ASSERT_EQ(got[i].prim, single[i].prim) << what << " " << line->name << " ray " << i;
        ASSERT_EQ(got[i].leaf, single[i].leaf) << what << " " << line->name << " ray " << i;
        if (got[i].prim != kNoHit) {
          ASSERT_EQ(got[i].t, single[i].t) << what << " " << line->name << " ray " << i;
        }
      }
    const std::vector<Hit> any = test::trace_all(*line, view, rays, Query::any);
    for (std::size_t i = 0; i < rays.size(); ++i) {
      ASSERT_EQ(any[i].prim == kNoHit, single[i].prim == kNoHit)
          << what << " " << line->name << " any-hit, ray " << i;
      if (any[i].prim == kNoHit) continue;
      const PkdNode& node = tree.nodes[any[i].leaf];  // the hit is its node's sphere, at its t
      ASSERT_EQ(node.id(), any[i].prim) << what << " " << line->name << " ray " << i;
      ASSERT_EQ(intersect({node.center, tree.view().radius_of(any[i].leaf)}, rays[i], rays[i].tmax),
                any[i].t)
          << what << " " << line->name << " any-hit, ray " << i;
    }
  }
}

/* The float brute force bit for bit (sphere and t), and the double one except where the ray is
   ill-conditioned (grazing or a near tie); a hit's node holds its sphere. */
void expect_brute_force(std::span<const Sphere> spheres, const PkdTree& tree,
                        std::span<const Ray> rays, const std::string& what) {
  const std::vector<test::Reference> refs = test::references(spheres, rays);
  std::vector<TraversalStats> stats;
  const std::vector<Hit> timed = trace_all(tree.view(), rays, Query::closest);
  const std::vector<Hit> counted = trace_all(tree.view(), rays, Query::closest, &stats);
  int failures = 0, ill = 0;
  for (std::size_t i = 0; i < rays.size(); ++i) {
    for (const Hit& got : {timed[i], counted[i]}) {
      const Hit& fb = refs[i].fb;
      const bool float_ok = got.prim == fb.prim && (fb.prim == kNoHit || got.t == fb.t);
      if (got.prim != kNoHit) {
        EXPECT_EQ(tree.nodes[got.leaf].id(), got.prim) << what;
      }
      if (float_ok && got.prim == refs[i].db.prim) continue;
      if (float_ok && ill_conditioned(spheres, rays[i], got.prim, refs[i].db.prim)) {
        ++ill;
        continue;
      }
      if (++failures <= 5)
        ADD_FAILURE() << what << " ray " << i << ": got " << got.prim << " t " << got.t
                      << ", float brute " << fb.prim << " t " << fb.t << ", double brute "
                      << refs[i].db.prim;
    }
    EXPECT_LE(stats[i].nodes_visited, tree.nodes.size()) << what;
  }
  EXPECT_EQ(failures, 0) << what;
  EXPECT_LE(ill, int(rays.size()) / 500) << what << ": too many rays excused as ill-conditioned";
  expect_every_line_as_the_single_ray(tree, rays, timed, what);
}

std::vector<Ray> test_rays(std::span<const Sphere> spheres, uint64_t seed) {
  std::vector<Ray> rays = test::camera_rays(test::small_camera());
  const std::vector<Ray> hard = test::hard_rays(spheres, seed);
  rays.insert(rays.end(), hard.begin(), hard.end());
  return rays;
}

TEST(PkdTraverse, EverySizeAndSplitMatchesBruteForce) {
  for (const PkdSplit split : {PkdSplit::cycling, PkdSplit::longest})
    for (const uint32_t n : {1u, 2u, 3u, 10u, 100u, 1000u, 5000u}) {
      const Scene scene = make_uniform_scene(n);
      expect_brute_force(scene.spheres, make_pkd_tree(scene.spheres, {split}),
                         test_rays(scene.spheres, n),
                         "n " + std::to_string(n) + (split == PkdSplit::cycling ? "" : " longest"));
    }
}

TEST(PkdTraverse, EveryFamilyMatchesBruteForce) {
  for (const SceneFamily& family : scene_families()) {
    const Scene scene = make_scene(family, 1025);
    for (const PkdSplit split : {PkdSplit::cycling, PkdSplit::longest})
      expect_brute_force(scene.spheres, make_pkd_tree(scene.spheres, {split}),
                         test_rays(scene.spheres, 1025), std::string(family.name));
  }
}

TEST(PkdTraverse, AnyHitFindsAHitExactlyWhereThereIsOne) {
  for (const SceneFamily& family : scene_families()) {
    const Scene scene = make_scene(family, 3000);
    const PkdTree tree = make_pkd_tree(scene.spheres);
    const std::vector<Ray> rays = test_rays(scene.spheres, 7);
    const std::vector<Hit> any = trace_all(tree.view(), rays, Query::any);
    for (std::size_t i = 0; i < rays.size(); ++i) {
      const Hit ref = test::brute_force(scene.spheres, rays[i]);
      ASSERT_EQ(any[i].prim == kNoHit, ref.prim == kNoHit) << family.name << " ray " << i;
      if (any[i].prim != kNoHit) {
        EXPECT_EQ(intersect(scene.spheres[any[i].prim], rays[i], rays[i].tmax), any[i].t);
      }
    }
  }
}

// Beyond the top 16 levels a subtree's reach is its ancestor's bound: correct, only looser.
TEST(PkdTraverse, DeepSubtreesOfMixedRadiiMatchBruteForce) {
  const Scene scene = make_scene(*find_scene_family("mixed_radii"), 70000);
  std::vector<Ray> rays = test::hard_rays(scene.spheres, 70000);
  rays.resize(600);
  expect_brute_force(scene.spheres, make_pkd_tree(scene.spheres), rays, "mixed_radii 70000");
}

// Spheres on a lattice: split planes through rows of centres, rays along them.
TEST(PkdTraverse, RaysInSplitPlanesOfALatticeMatchBruteForce) {
  std::vector<Sphere> spheres;
  for (int x = 0; x < 8; ++x)
    for (int y = 0; y < 8; ++y)
      for (int z = 0; z < 8; ++z) spheres.push_back({{x / 8.0f, y / 8.0f, z / 8.0f}, 0.03f});
  std::vector<Ray> rays = test::hard_rays(spheres, 8);
  for (int a = 0; a < 3; ++a)
    for (int i = 0; i < 8; ++i) {
      Vec3 o{i / 8.0f, i / 8.0f, i / 8.0f}, d{0, 0, 0};
      o[a] = -1.0f;
      d[a] = 1.0f;
      rays.push_back({o, d});
      o[(a + 1) % 3] += 0.03f;  // tangent to a row
      rays.push_back({o, d});
    }
  for (const PkdSplit split : {PkdSplit::cycling, PkdSplit::longest})
    expect_brute_force(spheres, make_pkd_tree(spheres, {split}), rays, "lattice");
}

// Each sphere twice, at i and i + n: every hit is an exact tie, which goes to the lower index.
TEST(PkdTraverse, DuplicateSpheresTieToTheLowerIndex) {
  const Scene base = make_uniform_scene(500);
  std::vector<Sphere> spheres(base.spheres.begin(), base.spheres.end());
  spheres.insert(spheres.end(), base.spheres.begin(), base.spheres.end());
  const PkdTree tree = make_pkd_tree(spheres);
  const std::vector<Ray> rays = test::camera_rays(test::small_camera());
  expect_brute_force(spheres, tree, rays, "duplicates");
  for (const Hit& h : trace_all(tree.view(), rays, Query::closest))
    EXPECT_TRUE(h.prim == kNoHit || h.prim < 500);
}

// The root's cell is the scene's box: a ray that passes it by, or points away, visits nothing.
TEST(PkdTraverse, ARayOutsideTheScenesBoxVisitsNoNode) {
  const Scene scene = make_uniform_scene(1000);
  const PkdTree tree = make_pkd_tree(scene.spheres);
  for (const Ray& ray : {Ray{{0.5f, 0.5f, -1.5f}, {0, 0, -1}}, Ray{{2.0f, 0.5f, -1.5f}, {0, 0, 1}},
                         Ray{{0.5f, 3.0f, 0.5f}, normalize({1, 1, 0})}}) {
    TraversalStats stats;
    EXPECT_EQ(trace_pkd<Query::closest>(tree.view(), ray, stats).prim, kNoHit);
    EXPECT_EQ(stats.nodes_visited, 0u);
  }
  TraversalStats stats;
  EXPECT_NE(trace_pkd<Query::closest>(tree.view(), {{0.5f, 0.5f, -1.5f}, {0, 0, 1}}, stats).prim,
            kNoHit);
  EXPECT_GT(stats.nodes_visited, 0u);
}

TEST(PkdTraverse, EmptyTreeMisses) {
  NoStats none;
  EXPECT_EQ(trace_pkd<Query::closest>(PkdView{}, Ray{{0, 0, 0}, {0, 0, 1}}, none).prim, kNoHit);
  EXPECT_EQ(trace_pkd<Query::any>(PkdView{}, Ray{{0, 0, 0}, {0, 0, 1}}, none).prim, kNoHit);
}

}  // namespace
}  // namespace bvhlab

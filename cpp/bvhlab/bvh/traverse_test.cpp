#include "bvhlab/bvh/traverse.h"

#include <gtest/gtest.h>

#include <map>
#include <memory>
#include <string>
#include <tuple>
#include <vector>

#include "bvhlab/bvh/wide/wide_bvh.h"
#include "bvhlab/scene/scene_family.h"
#include "bvhlab/testing/bvh_testing.h"
#include "bvhlab/testing/testing.h"
#include "bvhlab/trace/trace.h"

namespace bvhlab {
namespace {

/* One builder's tree in one configuration, binary and wide, with its leaf-ordered spheres. */
struct Trees {
  std::string name;
  Bvh bvh;
  WideBvh wide;
  std::vector<Sphere> leaf_spheres;

  TreeView view(TreeKind kind) const {
    if (kind == TreeKind::wide_bvh) return WideView{wide.nodes, wide.prim_ids, leaf_spheres};
    return BvhView{bvh.nodes, bvh.prim_ids, leaf_spheres};
  }
};

std::vector<Trees> all_trees(std::span<const Sphere> spheres) {
  const std::vector<Aabb> boxes = test::sphere_boxes(spheres);
  std::vector<Trees> out;
  for (const BvhBuilderInfo& b : bvh_builders()) {
    for (const BvhConfig& config : test::test_configs()) {
      Bvh bvh = b.build(boxes, config);
      WideBvh wide = collapse_to_wide(bvh);
      std::vector<Sphere> leaf = bvh_leaf_spheres(bvh.prim_ids, spheres);
      out.push_back({std::string(b.name) + "/leaf" + std::to_string(config.max_leaf_size),
                     std::move(bvh), std::move(wide), std::move(leaf)});
    }
  }
  return out;
}

/* A scene with every builder's trees, its pixels' and its hard rays, and both brute forces'
   answers to them: made once per scene, shared by every traversal's tests. */
struct Fixture {
  std::vector<Sphere> spheres;
  std::vector<Trees> trees;
  std::vector<Ray> pixels, hard;
  std::vector<test::Reference> pixel_refs, hard_refs;
};

const Fixture& fixture(const std::string& key, std::span<const Sphere> spheres, uint64_t seed) {
  static std::map<std::string, std::unique_ptr<Fixture>> made;
  auto& f = made[key];
  if (!f) {
    f = std::make_unique<Fixture>();
    f->spheres.assign(spheres.begin(), spheres.end());
    f->trees = all_trees(f->spheres);
    f->pixels = test::camera_rays(test::small_camera());
    f->pixel_refs = test::references(f->spheres, f->pixels);
    f->hard = test::hard_rays(f->spheres, seed);
    f->hard_refs = test::references(f->spheres, f->hard);
  }
  return *f;
}
const Fixture& uniform(uint32_t n) {
  return fixture("uniform" + std::to_string(n), make_uniform_scene(n).spheres, n);
}

/* The float brute force bit for bit (prim and t), and the double one unless `allow_ill` and the
   ray is ill-conditioned; returns the failures. */
int mismatches(std::span<const Sphere> spheres, std::span<const Ray> rays, std::span<const Hit> got,
               std::span<const test::Reference> refs, bool allow_ill, const std::string& what,
               int& ill) {
  int failures = 0;
  for (std::size_t i = 0; i < rays.size(); ++i) {
    const Hit& fb = refs[i].fb;
    const bool float_ok = got[i].prim == fb.prim && (fb.prim == kNoHit || got[i].t == fb.t);
    const bool double_ok = got[i].prim == refs[i].db.prim;
    if (float_ok && double_ok) continue;
    if (float_ok && allow_ill && ill_conditioned(spheres, rays[i], got[i].prim, refs[i].db.prim)) {
      ++ill;
      continue;
    }
    if (++failures <= 5)
      ADD_FAILURE() << what << " ray " << i << ": got " << got[i].prim << " t " << got[i].t
                    << ", float brute " << fb.prim << " t " << fb.t << ", double brute "
                    << refs[i].db.prim;
  }
  return failures;
}

/* The explicit BVHs' traversals, binary and 8-wide, one test each so that one this CPU lacks
   shows as skipped. */
std::vector<const Traversal*> bvh_lines() {
  std::vector<const Traversal*> out = test::lines_of(TreeKind::bvh);
  for (const Traversal* t : test::lines_of(TreeKind::wide_bvh)) out.push_back(t);
  return out;
}

/* Every tree of the fixture by one traversal, timed and counted, on the pixels (exact: no
   allowance for ill-conditioning) or the hard rays. `also(what, hits)` checks more. */
template <class Also = void (*)(const std::string&, const std::vector<Hit>&)>
void expect_matches(
    const Traversal& t, const Fixture& f, bool hard,
    Also also = [](const std::string&, const std::vector<Hit>&) {}) {
  const std::vector<Ray>& rays = hard ? f.hard : f.pixels;
  const std::vector<test::Reference>& refs = hard ? f.hard_refs : f.pixel_refs;
  int ill = 0, total = 0;
  for (const Trees& trees : f.trees) {
    const TreeView view = trees.view(t.tree);
    const std::string what = trees.name + " " + std::string(t.name);
    const std::vector<Hit> hits =
        hard ? test::trace_all(t, view, rays)
             : trace_frame(view, test::small_camera(), t, 2).hits;  // pixels via the frame
    std::vector<TraversalStats> work;
    const std::vector<Hit> counted = test::trace_all_counted(t, view, rays, Query::closest, work);
    EXPECT_EQ(mismatches(f.spheres, rays, hits, refs, hard, what, ill), 0) << what;
    EXPECT_EQ(mismatches(f.spheres, rays, counted, refs, hard, what + " counted", ill), 0) << what;
    also(what, hits);
    total += 2 * int(rays.size());
  }
  EXPECT_LE(ill, total / 1000) << "too many rays excused as ill-conditioned";
}

class BvhTraversal : public testing::TestWithParam<std::tuple<const Traversal*, uint32_t>> {
 protected:
  void SetUp() override {
    if (!line().supported()) GTEST_SKIP() << line().name << ": not on this CPU";
  }
  const Traversal& line() const { return *std::get<0>(GetParam()); }
};

INSTANTIATE_TEST_SUITE_P(SceneSizes, BvhTraversal,
                         testing::Combine(testing::ValuesIn(bvh_lines()),
                                          testing::Values(1, 2, 3, 7, 8, 9, 1000, 1023, 1025,
                                                          4096)),
                         [](const auto& info) {
                           return std::string(std::get<0>(info.param)->name) + "_n" +
                                  std::to_string(std::get<1>(info.param));
                         });

TEST_P(BvhTraversal, EveryPixelMatchesBruteForce) {
  expect_matches(line(), uniform(std::get<1>(GetParam())), false);
}

TEST_P(BvhTraversal, StressRaysMatchBruteForce) {
  expect_matches(line(), uniform(std::get<1>(GetParam())), true);
}

class BvhTraversalFamily
    : public testing::TestWithParam<std::tuple<const Traversal*, std::string>> {
 protected:
  void SetUp() override {
    if (!line().supported()) GTEST_SKIP() << line().name << ": not on this CPU";
  }
  const Traversal& line() const { return *std::get<0>(GetParam()); }
};

INSTANTIATE_TEST_SUITE_P(Families, BvhTraversalFamily,
                         testing::Combine(testing::ValuesIn(bvh_lines()),
                                          testing::Values("uniform", "clustered", "mixed_radii",
                                                          "ground")),
                         [](const auto& info) {
                           return std::string(std::get<0>(info.param)->name) + "_" +
                                  std::get<1>(info.param);
                         });

/* Every builder's trees on every scene family. */
TEST_P(BvhTraversalFamily, EveryPixelMatchesBruteForce) {
  const std::string& family = std::get<1>(GetParam());
  expect_matches(
      line(), fixture(family, make_scene(*find_scene_family(family), 1025).spheres, 1025), false);
}

class BvhLine : public testing::TestWithParam<const Traversal*> {
 protected:
  void SetUp() override {
    if (!GetParam()->supported()) GTEST_SKIP() << GetParam()->name << ": not on this CPU";
  }
  const Traversal& line() const { return *GetParam(); }
};

INSTANTIATE_TEST_SUITE_P(Registry, BvhLine, testing::ValuesIn(bvh_lines()),
                         [](const auto& info) { return std::string(info.param->name); });

/* Tiles of 4x4 pixels, with partial tiles at the edges (98 = 24 * 4 + 2), give the single-ray
   frame for any thread count, and the counted frame gives it too with each ray's own work. */
TEST_P(BvhLine, FramesOfPartialTilesAreTheSingleRayFrame) {
  const Scene scene = make_uniform_scene(20000);
  Camera camera;
  camera.width = 98;
  camera.height = 61;
  const Trees t = std::move(all_trees(scene.spheres).front());
  const std::vector<Hit> single =
      test::trace_all(*find_traversal("binary"), t.view(TreeKind::bvh), test::camera_rays(camera));
  for (int threads : {1, 2, 3}) {
    const Frame frame = trace_frame(t.view(line().tree), camera, line(), threads);
    ASSERT_EQ(frame.hits.size(), single.size());
    for (std::size_t i = 0; i < single.size(); ++i) {
      ASSERT_EQ(frame.hits[i].prim, single[i].prim) << "pixel " << i;
      ASSERT_EQ(frame.hits[i].t, single[i].t) << "pixel " << i;
    }
  }
  FrameCost cost;
  const Frame counted = trace_frame_counted(t.view(line().tree), camera, line(), cost, 2);
  for (std::size_t i = 0; i < single.size(); ++i) {
    ASSERT_EQ(counted.hits[i].prim, single[i].prim) << "pixel " << i;
    // Every ray tests the root's box (or boxes); a hit ray has also tested its sphere.
    ASSERT_GE(cost.box_tests[i], 1u) << "pixel " << i;
  }
  EXPECT_GE(cost.total.sphere_tests, hit_pixels(single));
  EXPECT_EQ(cost.box_tests.size(), single.size());
}

// Each sphere twice, at i and i + n: every hit is an exact tie, which goes to the lower index.
TEST_P(BvhLine, DuplicateSpheresTieToTheLowerIndex) {
  const Scene base = make_uniform_scene(500);
  std::vector<Sphere> spheres(base.spheres.begin(), base.spheres.end());
  spheres.insert(spheres.end(), base.spheres.begin(), base.spheres.end());
  expect_matches(line(), fixture("duplicates", spheres, 500), false,
                 [](const std::string& what, const std::vector<Hit>& hits) {
                   for (const Hit& h : hits) ASSERT_TRUE(h.prim == kNoHit || h.prim < 500) << what;
                 });
}

TEST_P(BvhLine, EmptyTreeMisses) {
  const TreeView empty = line().tree == TreeKind::wide_bvh ? TreeView(WideView{}) : BvhView{};
  for (const Query q : kQueries)
    EXPECT_EQ(trace_one(line(), empty, Ray{{0, 0, 0}, {0, 0, 1}}, q).prim, kNoHit);
}

}  // namespace
}  // namespace bvhlab

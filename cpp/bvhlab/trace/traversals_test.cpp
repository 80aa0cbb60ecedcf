#include "bvhlab/trace/traversals.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "bvhlab/geom/reference.h"
#include "bvhlab/geom/slab.h"
#include "bvhlab/testing/testing.h"
#include "bvhlab/testing/trees.h"
#include "bvhlab/trace/trace.h"
#include "bvhlab/util/cpu_features.h"

namespace bvhlab {
namespace {

using test::lines_of;

std::vector<const Traversal*> every_line() {
  std::vector<const Traversal*> out;
  for (const Traversal& t : traversals()) out.push_back(&t);
  return out;
}

TEST(TraversalRegistry, EachKindAndAliasIsOneRunEndingPortable) {
  std::set<int> kinds_seen;
  for (std::size_t i = 0; i < traversals().size(); ++i) {
    const Traversal& t = traversals()[i];
    if (i == 0 || traversals()[i - 1].tree != t.tree) {
      EXPECT_TRUE(kinds_seen.insert(int(t.tree)).second) << t.name << ": its kind ran before";
    }
  }
  for (const int k : kinds_seen) {
    const auto lines = lines_of(TreeKind(k));
    EXPECT_EQ(lines.back()->supported, &cpu_has_any) << "the last line must run on any CPU";
    const Traversal* first = nullptr;
    for (const Traversal* t : lines)
      if (first == nullptr && t->supported()) first = t;
    EXPECT_EQ(&fastest_traversal(TreeKind(k)), first);
  }
  std::set<std::string_view> aliases_seen;
  for (std::size_t i = 0; i < traversals().size(); ++i) {
    const std::string_view a = traversals()[i].alias;
    if (!a.empty() && (i == 0 || traversals()[i - 1].alias != a)) {
      EXPECT_TRUE(aliases_seen.insert(a).second) << a << " is not one run";
    }
  }
  EXPECT_EQ(kinds_seen.count(int(TreeKind::embree)), BVHLAB_WITH_EMBREE ? 1u : 0u);
}

TEST(TraversalRegistry, HomeworkLinesAreEveryTraversalWithEveryBoxTest) {
  const std::vector<std::string_view> want = std::apply(
      [](auto... slab) { return std::vector<std::string_view>{slab.kName...}; }, Slabs{});
  EXPECT_EQ(slab_names(), want);
  EXPECT_EQ(slab_names().front(), kDefaultSlab);
  std::set<std::pair<std::string_view, std::string_view>> lines;
  for (const Traversal& t : traversals()) {
    EXPECT_TRUE(lines.insert({t.name, t.slab}).second) << t.name << "/" << t.slab << " twice";
    EXPECT_EQ(t.takes_slab, t.tree == TreeKind::homework) << t.name;
    EXPECT_EQ(t.counts(), t.tree != TreeKind::embree) << t.name;
    for (const Query q : kQueries) EXPECT_TRUE(t.supports(q)) << t.name;
  }
  for (const std::string_view name : traversal_names(TreeKind::homework)) {
    for (const std::string_view slab : slab_names()) {
      const Traversal* t = find_traversal(name, slab);
      ASSERT_NE(t, nullptr) << name << "/" << slab;
      EXPECT_TRUE(t->name == name && t->slab == slab && t->takes_slab);
    }
  }
  EXPECT_EQ(lines_of(TreeKind::homework).size(),
            traversal_names(TreeKind::homework).size() * slab_names().size());
}

TEST(TraversalRegistry, LookupByNameAliasAndBoxTest) {
  ASSERT_NE(find_traversal(kDefaultTraversal), nullptr);
  EXPECT_EQ(find_traversal("recursive")->slab, kDefaultSlab);
  EXPECT_EQ(find_traversal("recursive", "smits")->slab, "smits");
  EXPECT_EQ(find_traversal("no such traversal"), nullptr);
  EXPECT_EQ(find_traversal("recursive", "no such slab"), nullptr);
  EXPECT_EQ(find_traversal("binary", "smits"), find_traversal("binary")) << "no box test choice";
  EXPECT_TRUE(takes_slab("recursive"));
  EXPECT_FALSE(takes_slab("binary"));
  EXPECT_FALSE(takes_slab("packet16"));
  EXPECT_FALSE(takes_slab("no such traversal"));
  for (const auto& [alias, kind] :
       {std::pair{"packet16", TreeKind::bvh}, std::pair{"wide8", TreeKind::wide_bvh}}) {
    const Traversal* t = find_traversal(alias);
    ASSERT_NE(t, nullptr) << alias;
    EXPECT_TRUE(t->supported() && t->alias == alias && t->tree == kind) << alias;
    for (const Traversal* line : lines_of(kind))
      if (line->alias == alias && line->supported()) {
        EXPECT_EQ(t, line) << alias << " is its first supported line";
        break;
      }
  }
  const std::vector<std::string_view> all = all_traversal_names();
  EXPECT_EQ(std::set<std::string_view>(all.begin(), all.end()).size(), all.size());
  std::size_t per_kind = 0;
  for (const TreeKind k :
       {TreeKind::homework, TreeKind::bvh, TreeKind::wide_bvh, TreeKind::embree, TreeKind::pkd})
    per_kind += traversal_names(k).size();
  EXPECT_EQ(per_kind, all.size());
  EXPECT_EQ(traversal_aliases(TreeKind::bvh),
            (std::vector<std::string_view>{"packet16", "sorted_packet16"}));
}

TEST(TraversalRegistry, PacketLinesAreThoseThatTraceRaysTogether) {
  for (const Traversal& t : traversals()) {
    EXPECT_GE(t.rays_per_packet, 1) << t.name;
    EXPECT_EQ(t.traces_packets(), t.rays_per_packet > 1) << t.name;
    // A batch is cut into chunks of whole packets.
    EXPECT_EQ(kBatchChunk % std::size_t(t.rays_per_packet), 0u) << t.name;
    // The packet16 lines, sorted or not, the P-k-d tree's and Embree's rtcIntersect16 trace 16
    // rays together; no other line does.
    const bool sixteen = t.alias == "packet16" || t.alias == "sorted_packet16" ||
                         t.alias == "pkd_packet16" || t.name == "rtcIntersect16";
    EXPECT_EQ(t.rays_per_packet, sixteen ? 16 : 1) << t.name;
  }
  EXPECT_EQ(packet_traversal_names(TreeKind::bvh),
            (std::vector<std::string_view>{"packet16_avx512", "packet16_scalar",
                                           "sorted_packet16_avx512", "sorted_packet16_scalar"}));
  EXPECT_TRUE(packet_traversal_names(TreeKind::homework).empty());
  EXPECT_TRUE(packet_traversal_names(TreeKind::wide_bvh).empty());
  std::vector<std::string_view> every_kind;
  for (const TreeKind k :
       {TreeKind::homework, TreeKind::bvh, TreeKind::wide_bvh, TreeKind::embree, TreeKind::pkd})
    for (const std::string_view name : packet_traversal_names(k)) every_kind.push_back(name);
  EXPECT_EQ(all_packet_traversal_names(), every_kind);
  EXPECT_EQ(packet_traversal_names(TreeKind::pkd),
            (std::vector<std::string_view>{"pkd_packet16_avx512", "pkd_packet16_scalar"}));
  EXPECT_EQ(every_kind.size(), BVHLAB_WITH_EMBREE ? 7u : 6u);
}

/* Rays and both brute forces' answers over one scene, made once per size. */
struct Fixture {
  test::EveryTree trees;
  std::vector<Ray> rays;
  std::vector<test::Reference> refs;
};

const Fixture& fixture(uint32_t n) {
  static std::map<uint32_t, std::unique_ptr<Fixture>> made;
  auto& slot = made[n];
  if (!slot) {
    const Scene scene = make_uniform_scene(n);
    slot = std::make_unique<Fixture>(Fixture{test::EveryTree(scene.spheres), {}, {}});
    slot->rays = test::hard_rays(slot->trees.spheres(), n);
    Camera camera;
    camera.width = camera.height = 40;
    const std::vector<Ray> pixels = test::camera_rays(camera);
    slot->rays.insert(slot->rays.end(), pixels.begin(), pixels.end());
    slot->refs = test::references(slot->trees.spheres(), slot->rays);
  }
  return *slot;
}

constexpr uint32_t kSizes[] = {1, 9, 1000, 4096};

/* Whether a sphere's answer to `ray` may flip with rounding: the ray grazes it, or meets it at
   t equal to tmin or tmax within float precision. */
bool may_flip(std::span<const Sphere> spheres, const Ray& ray, uint32_t prim) {
  if (prim >= spheres.size()) return false;
  const RefSphereHit h = intersect_double(spheres[prim], ray);
  const RefSphereHit open = intersect_double(spheres[prim], Ray{ray.origin, ray.dir});
  constexpr double kTie = 1e-5;
  const auto near = [&](double t, double bound) {
    return std::isfinite(bound) && std::abs(t - bound) <= kTie * std::max(1.0, std::abs(t));
  };
  return std::abs(h.margin) < 1e-4 || near(open.t, ray.tmin) || near(open.t, ray.tmax) ||
         near(h.t, ray.tmax);
}

class EveryLine : public testing::TestWithParam<const Traversal*> {
 protected:
  void SetUp() override {
    if (!GetParam()->supported()) GTEST_SKIP() << GetParam()->name << ": not on this CPU";
  }
  const Traversal& line() const { return *GetParam(); }
};

INSTANTIATE_TEST_SUITE_P(Registry, EveryLine, testing::ValuesIn(every_line()),
                         [](const auto& info) { return test::line_name(*info.param); });

// Occluded iff a sphere is hit in [tmin, tmax]: bit for bit as the float brute force (bvhlab's
// lines), and as the double one unless the deciding sphere may flip with rounding; the sphere
// named must be one the ray hits, at the t given.
TEST_P(EveryLine, AnyHitIsOcclusion) {
  const bool ours = line().tree != TreeKind::embree;
  int ill = 0, total = 0;
  for (const uint32_t n : kSizes) {
    const Fixture& f = fixture(n);
    const std::span<const Sphere> spheres = f.trees.spheres();
    const std::vector<Hit> hits =
        test::trace_all(line(), f.trees.view(line().tree), f.rays, Query::any);
    int failures = 0;
    for (std::size_t i = 0; i < f.rays.size(); ++i) {
      const Ray& ray = f.rays[i];
      const Hit& h = hits[i];
      const bool occluded = h.prim != kNoHit;
      if (ours && occluded) {
        ASSERT_LT(h.prim, n) << "ray " << i;
        EXPECT_EQ(h.t, intersect(spheres[h.prim], ray, ray.tmax)) << "ray " << i;
      }
      if (!ours) {
        EXPECT_TRUE(h.prim == kNoHit || h.prim == kOccluded) << "ray " << i;
      }
      const bool float_ok = !ours || occluded == (f.refs[i].fb.prim != kNoHit);
      const bool double_ok = occluded == (f.refs[i].db.prim != kNoHit);
      ++total;
      if (float_ok && double_ok) continue;
      if (float_ok &&
          (may_flip(spheres, ray, h.prim) || may_flip(spheres, ray, f.refs[i].db.prim) ||
           may_flip(spheres, ray, f.refs[i].fb.prim))) {
        ++ill;
        continue;
      }
      if (++failures <= 5)
        ADD_FAILURE() << "n=" << n << " ray " << i << ": occluded " << occluded << " (" << h.prim
                      << "), float brute " << f.refs[i].fb.prim << ", double brute "
                      << f.refs[i].db.prim;
    }
    EXPECT_EQ(failures, 0) << "n=" << n;
  }
  EXPECT_LE(ill, total / 1000) << "too many rays excused as ill-conditioned";
}

// An early exit is real: over many rays any-hit does less work than closest-hit, and with a ray
// at a time no ray does more. (In a packet a lane's path depends on the other lanes, whose early
// exits can change the order it meets the nodes in, so there only the total is bounded.)
// Without an early exit, any-hit is closest-hit's answer exactly.
TEST_P(EveryLine, AnyHitExitsEarlyOrSaysItDoesNot) {
  const Fixture& f = fixture(4096);
  const TreeView tree = f.trees.view(line().tree);
  const std::vector<Hit> closest = test::trace_all(line(), tree, f.rays, Query::closest);
  const std::vector<Hit> any = test::trace_all(line(), tree, f.rays, Query::any);
  if (!line().any_exits_early) {
    for (std::size_t i = 0; i < f.rays.size(); ++i)
      ASSERT_TRUE(any[i].prim == closest[i].prim && any[i].t == closest[i].t) << "ray " << i;
  }
  if (!line().counts()) return;
  std::vector<TraversalStats> closest_work, any_work;
  test::trace_all_counted(line(), tree, f.rays, Query::closest, closest_work);
  test::trace_all_counted(line(), tree, f.rays, Query::any, any_work);
  uint64_t closest_total = 0, any_total = 0;
  for (std::size_t i = 0; i < f.rays.size(); ++i) {
    const uint64_t c = closest_work[i].box_tests + closest_work[i].sphere_tests;
    const uint64_t a = any_work[i].box_tests + any_work[i].sphere_tests;
    if (!line().traces_packets()) {
      ASSERT_LE(a, c) << "ray " << i;
    }
    closest_total += c, any_total += a;
  }
  if (line().any_exits_early) {
    EXPECT_LT(any_total, closest_total);
  } else {
    EXPECT_EQ(any_total, closest_total);
  }
}

// The answers do not depend on the thread count or on counting, for either query.
TEST_P(EveryLine, ThreadsAndCountingChangeNoAnswer) {
  const Fixture& f = fixture(1000);
  const TreeView tree = f.trees.view(line().tree);
  for (const Query q : kQueries) {
    const std::vector<Hit> one = test::trace_all(line(), tree, f.rays, q, 1);
    std::vector<std::vector<Hit>> others{test::trace_all(line(), tree, f.rays, q, 3)};
    std::vector<TraversalStats> work;
    if (line().counts())
      others.push_back(test::trace_all_counted(line(), tree, f.rays, q, work, 2));
    for (const std::vector<Hit>& other : others)
      for (std::size_t i = 0; i < one.size(); ++i)
        ASSERT_TRUE(other[i].prim == one[i].prim && other[i].t == one[i].t)
            << kQueryNames[int(q)] << " ray " << i;
  }
}

// The primary batch maps back to the pixels: an image whose size is no multiple of the tile's is
// every pixel's own ray, traced alone.
TEST_P(EveryLine, FrameIsEveryPixelsRay) {
  const Fixture& f = fixture(1000);
  const TreeView tree = f.trees.view(line().tree);
  Camera camera;
  camera.width = 37;
  camera.height = 22;
  const std::vector<Hit> want = test::trace_all(line(), tree, test::camera_rays(camera));
  for (const int threads : {1, 2}) {
    const Frame frame = trace_frame(tree, camera, line(), threads);
    ASSERT_EQ(frame.hits.size(), want.size());
    for (std::size_t i = 0; i < want.size(); ++i)
      ASSERT_TRUE(frame.hits[i].prim == want[i].prim && frame.hits[i].t == want[i].t)
          << "pixel " << i;
    EXPECT_GT(hit_pixels(frame.hits), 0u);
  }
}

TEST_P(EveryLine, EmptyTreeMisses) {
  const std::vector<Sphere> none;
  const test::EveryTree empty(none);
  const Ray rays[] = {{{0, 0, 0}, {0, 0, 1}}, {{0.5f, 0.5f, -2}, {0, 0, 1}}};
  for (const Query q : kQueries)
    for (const Hit& h : test::trace_all(line(), empty.view(line().tree), rays, q))
      EXPECT_EQ(h.prim, kNoHit) << kQueryNames[int(q)];
}

}  // namespace
}  // namespace bvhlab

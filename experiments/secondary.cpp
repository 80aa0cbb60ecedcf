// Secondary rays, where a renderer spends its time: from every hit pixel of the 512x512 image,
// spp diffuse rays (trace/diffuse.h: seeded, cosine-weighted about the normal), made once from
// the reference image before any clock starts, the very same array for every structure. Each
// is traced for the nearest hit and for occlusion (any hit) by the homework tree (its recursive
// traversal, one ray at a time), the binned-SAH BVH (16 consecutive rays a packet, and packets of
// the batch sorted for coherence), its 8-wide collapse (single rays, SIMD node and leaf tests) and
// Intel Embree 3 (rtcIntersect1 / rtcOccluded1 and the 16-ray rtcIntersect16 / rtcOccluded16,
// hinted incoherent), and the balanced P-k-d tree (Wald et al. 2015: the spheres as nodes, no
// boxes; its single ray, the bottom levels a SIMD block at a time), on each thread count. Every
// answer is checked first against the homework tree's recursive traversal (itself checked against
// double-precision brute force by the tests): bvhlab's nearest hits bit for bit (sphere and t) and
// its occlusion flags all alike; Embree's on at least 99.9% of the rays (t within 1e-4, relative
// above t = 1), the rest grazing as for primary rays.

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "bench/diffuse_workload.h"
#include "bench/harness.h"
#include "bench/timed.h"
#include "bvhlab/bvh/wide/wide_bvh.h"
#include "bvhlab/trace/frame_diff.h"
#include "bvhlab/trace/trace.h"
#include "cli/exit_code.h"
#include "embree/embree_spheres.h"

namespace bvhlab::bench {
namespace {

constexpr double kEmbreeAgreement = 0.999;
// Embree's own sphere test rounds otherwise than bvhlab's: t within 1e-4, relative above t = 1.
constexpr HitTolerance kEmbreeT{1e-4, 1e-4};

/* The rays of one (n, spp), the reference's nearest hits to them (diffuse_workload.h) and its
   answers for occlusion. */
struct Workload {
  DiffuseWorkload diffuse;
  std::vector<Hit> occluded;
  const std::vector<Ray>& rays() const { return diffuse.rays; }
  const std::vector<Hit>& answers(Query q) const {
    return q == Query::any ? occluded : diffuse.nearest;
  }
};

/* One structure, kept alive for its benchmarks. */
struct Structure {
  std::string builder, leaf; /* leaf: most spheres a leaf holds; empty for Embree and P-k-d */
  TreeView tree;
  std::shared_ptr<const void> keep;
};

/* The share of rays whose answer matches the reference's: frame_diff.h's hits_agree for the
   nearest hit, the flag for occlusion. */
double agreement(std::span<const Hit> want, std::span<const Hit> got, Query query,
                 HitTolerance tolerance) {
  std::size_t same = 0;
  for (std::size_t i = 0; i < want.size(); ++i)
    same += query == Query::any ? (want[i].prim != kNoHit) == (got[i].prim != kNoHit)
                                : hits_agree(want[i], got[i], tolerance);
  return want.empty() ? 1.0 : double(same) / double(want.size());
}

/* Exits with status 3 unless the line answers the workload as required (see the top). */
double require_answers(const std::string& variant, const Workload& w, Query query,
                       std::span<const Hit> got, bool embree) {
  const double share = agreement(w.answers(query), got, query, embree ? kEmbreeT : HitTolerance{});
  const double required = embree ? kEmbreeAgreement : 1.0;
  if (share >= required) return share;
  std::fprintf(stderr,
               "bvhlab bench: %s (%s) answers %.6f of the secondary rays as the reference does, "
               "at least %.4f required: not timed\n",
               variant.c_str(), kQueryNames[int(query)], share, required);
  std::exit(int(cli::ExitCode::verification));
}

void add_line(uint64_t n, uint64_t spp, const std::shared_ptr<const Workload>& w,
              const Structure& s, const Traversal& t, const std::vector<uint64_t>& thread_counts) {
  const bool embree = t.tree == TreeKind::embree;
  for (const Query query : kQueries) {
    std::vector<Hit> got(w->rays().size());
    t.trace(s.tree, w->rays(), query, got, 1);
    const std::string variant = s.builder + "/" + std::string(t.name);
    const double share = require_answers(variant, *w, query, got, embree);
    double box_tests = std::nan("");
    if (t.counts()) {
      std::vector<TraversalStats> stats(w->rays().size());
      t.trace_counted(s.tree, w->rays(), query, got, stats, 1);
      require_answers(variant + " counted", *w, query, got, embree);
      uint64_t sum = 0;
      for (const TraversalStats& st : stats) sum += st.box_tests;
      box_tests = double(sum) / double(w->rays().size());
    }
    const double hits = double(hit_pixels(got));
    for (const uint64_t threads : thread_counts) {
      if (t.tree == TreeKind::homework && threads > 1)
        continue;  // the homework's one ray at a time
      // Embree's leaves are its own and the P-k-d tree has none: no leaf field.
      const std::string structure =
          s.leaf.empty() ? bench_name("BM_Secondary", {{"builder", s.builder}})
                         : bench_name("BM_Secondary", {{"builder", s.builder}, {"leaf", s.leaf}});
      const std::string name = bench_name(structure, {{"traversal", std::string(t.name)},
                                                      {"query", kQueryNames[int(query)]},
                                                      {"spp", std::to_string(spp)},
                                                      {"threads", std::to_string(threads)},
                                                      {"n", std::to_string(n)}});
      add_benchmark(name,
                    [w, s, &t, query, threads, share, box_tests, hits](benchmark::State& state) {
                      time_rays(state, s.tree, t, w->rays(), query, int(threads));
                      state.counters["agreement"] = share;
                      state.counters["hits"] = hits;
                      if (!std::isnan(box_tests)) state.counters["box_tests_per_ray"] = box_tests;
                    })
          ->UseRealTime()
          ->Unit(benchmark::kMillisecond);
    }
  }
}

void register_all(ExperimentArgs& args) {
  const auto sizes = args.integers("spheres", {1000000, 10000000}, 1, Node::kMaxPrims - 1);
  const auto spps = args.integers("spp", {4}, 1, 1024);
  const auto thread_counts = args.integers("threads", {1, 2}, 1, 256);
  // Leaves of up to 16 spheres: the packets trace these rays faster with them than with 8.
  const auto leaves = args.integers("leaf", {16}, 1, BvhConfig::kMaxLeafSize);
  // The homework tree is timed only up to this N (it is everyone's reference at every N): a
  // ray at a time, its 10^7 nearest-hit trace takes seconds a repetition.
  const uint64_t homework_max_spheres = args.integer("homework_max_spheres", UINT64_MAX);
  // Single rays down the binary tree ("binary") trace at about half the packets' speed here.
  const auto bvh_lines = args.words("bvh_traversals", {"packet16", "sorted_packet16"});
  const auto wide_lines = args.words("wide_traversals", {"wide8"});
  // Its packets clip one interval a lane at each plane: on incoherent rays the lanes part at once.
  const auto pkd_lines = args.words("pkd_traversals", {"pkd_avx512", "pkd"});
  // The P-k-d tree is timed only up to this N too, a ray at a time as the homework tree.
  const uint64_t pkd_max_spheres = args.integer("pkd_max_spheres", UINT64_MAX);
  args.reject_unused();
  const std::vector<const Traversal*> bvh = supported_traversals(bvh_lines, TreeKind::bvh);
  const std::vector<const Traversal*> wide = supported_traversals(wide_lines, TreeKind::wide_bvh);
  const std::vector<const Traversal*> pkd = supported_traversals(pkd_lines, TreeKind::pkd);
  const Traversal& reference = traversal_named("recursive");
  const std::vector<const Traversal*> embree_lines =
      supported_traversals(registered_traversals(TreeKind::embree), TreeKind::embree);
  static const embree::Device device(embree::Config{embree::Quality::medium, 1, false});

  for (const uint64_t n : sizes) {
    progress("N = " + std::to_string(n) + ": the homework tree, its image and the structures");
    const Scene& scene = scene_of(n);
    auto homework = std::make_shared<Prepared>(prepare(n, "homework"));
    std::vector<Structure> structures;
    if (n <= homework_max_spheres)
      structures.push_back({"homework", "1", homework->view(), homework});
    for (const uint64_t leaf : leaves) {
      auto b = std::make_shared<PreparedBvh>(
          prepare_bvh(n, bvh_builder_named("sah_binned"), {uint32_t(leaf), 16}));
      auto w = std::make_shared<WideBvh>(collapse_to_wide(b->bvh));
      const WideView wide_view{w->nodes, w->prim_ids, b->leaf_spheres};
      structures.push_back({"sah_binned", std::to_string(leaf), b->view(), b});
      structures.push_back(
          {"sah_binned_wide8", std::to_string(leaf), wide_view,
           std::make_shared<std::pair<std::shared_ptr<PreparedBvh>, std::shared_ptr<WideBvh>>>(b,
                                                                                               w)});
    }
    if (n <= pkd_max_spheres) {
      auto p = std::make_shared<PkdTree>(prepare_pkd(n, pkd_builder_named("pkd")));
      structures.push_back({"pkd", "", p->view(), p});
    }
    auto e =
        std::make_shared<embree::EmbreeSpheres>(device, scene.spheres, embree::Quality::medium);
    structures.push_back({"embree_medium", "", TreeView(e.get()), e});

    for (const uint64_t spp : spps) {
      progress("N = " + std::to_string(n) + ", spp = " + std::to_string(spp) +
               ": the diffuse rays and the reference's answers");
      auto w = std::make_shared<Workload>();
      w->diffuse = diffuse_workload(*homework, n, "uniform", spp);
      w->occluded.resize(w->rays().size());
      reference.trace(homework->view(), w->rays(), Query::any, w->occluded, 2);
      for (const Structure& s : structures) {
        progress("N = " + std::to_string(n) + ", spp = " + std::to_string(spp) + ": " + s.builder +
                 (s.leaf.empty() ? "" : " leaf " + s.leaf) + ", every traversal");
        const std::vector<const Traversal*>& lines =
            s.tree.kind() == TreeKind::homework   ? std::vector<const Traversal*>{&reference}
            : s.tree.kind() == TreeKind::bvh      ? bvh
            : s.tree.kind() == TreeKind::wide_bvh ? wide
            : s.tree.kind() == TreeKind::pkd      ? pkd
                                                  : embree_lines;
        for (const Traversal* t : lines) add_line(n, spp, w, s, *t, thread_counts);
      }
    }
  }
}

}  // namespace
}  // namespace bvhlab::bench

int main(int argc, char** argv) {
  return bvhlab::bench::run_experiment(argc, argv, "secondary", bvhlab::bench::register_all);
}

// Intel Embree 3 as the baseline: its build (one thread) and its traces, every registered one
// (single rays by rtcIntersect1, 16-ray packets by rtcIntersect16 over 4x4 tiles), beside bvhlab's
// homework build and its recursive and near-child-first traversals, and beside bvhlab's explicit
// BVHs (their builds, and their traces by 4x4 packets with the fastest kernel this CPU has), on
// the same scene and rays, in one run. Embree's image is checked first, pixel by pixel against
// bvhlab's homework tree (itself the reference image bit for bit), t within 1e-4 relative: every
// pixel up to N = 10^4, and above it at least 99.99% of them.

#include <cstdio>
#include <cstdlib>
#include <optional>
#include <stdexcept>

#include "bench/harness.h"
#include "bench/timed.h"
#include "bvhlab/bvh/wide/quality.h"
#include "bvhlab/homework/quality.h"
#include "bvhlab/trace/frame_diff.h"
#include "cli/exit_code.h"
#include "embree/embree_spheres.h"

namespace bvhlab::bench {
namespace {

using embree::EmbreeSpheres;
using embree::Quality;

constexpr uint64_t kExactUpTo = 10000;    // Embree's float code may differ at silhouettes above
constexpr double kMinAgreement = 0.9999;  // the share of pixels that must agree above it
// Embree's own sphere test rounds otherwise than bvhlab's: the band its tests allow t.
constexpr HitTolerance kEmbreeT{1e-4};

/* Exits with status 3 unless Embree's frame may stand for the reference image (see the top);
   returns the share of pixels that agree with bvhlab's homework tree, `ours`. */
double require_agreement(const std::string& variant, uint64_t n, const Frame& frame,
                         const Frame& ours) {
  const FrameDiff diff = diff_frames(ours, frame, kEmbreeT);
  const double share = diff.agreement();
  if (n <= kExactUpTo ? diff.same() : share >= kMinAgreement) return share;
  std::fprintf(stderr,
               "bvhlab bench: %s disagrees with bvhlab's homework tree at N=%llu: %s (agreement "
               "%.6f, at least %.4f required): not timed\n",
               variant.c_str(), (unsigned long long)n, diff.summary().c_str(), share,
               n <= kExactUpTo ? 1.0 : kMinAgreement);
  std::exit(int(cli::ExitCode::verification));
}

/* Embree's own statistics of its tree, as counters (Embree's SAH: see embree_stats.h). */
void set_embree_counters(benchmark::State& state, const embree::TreeStats& s, double share) {
  state.counters["embree_sah"] = s.sah;
  state.counters["embree_leaf_sah"] = s.leaf_sah;
  state.counters["depth"] = double(s.depth);
  state.counters["nodes"] = double(s.nodes);
  state.counters["leaves"] = double(s.leaves);
  state.counters["bytes_per_prim"] = s.bytes_per_prim;
  state.counters["agreement"] = share;
}

/* Times Embree's build as time_build times bvhlab's cold one: the spheres into Embree's vertex
   buffer, the geometry and scene commits; the device (its thread pool) exists beforehand and
   the scene is released after the clock stops. */
void time_embree_build(benchmark::State& state, const embree::Device& device,
                       std::span<const Sphere> spheres, Quality quality) {
  for (auto _ : state) {
    std::optional<EmbreeSpheres> scene;
    state.SetIterationTime(seconds_of([&] { scene.emplace(device, spheres, quality); }));
    benchmark::DoNotOptimize(scene);
    benchmark::ClobberMemory();
  }
  state.counters["n"] = double(spheres.size());
}

std::string count(uint64_t n) {
  return std::to_string(n);
}

void register_all(ExperimentArgs& args) {
  const auto sizes = args.integers("spheres", {10000, 1000000, 10000000}, 1, Node::kMaxPrims - 1);
  const auto quality_words = args.words("qualities", {"medium", "high"});
  // Qualities after the first are timed only up to this N: Embree 3.13.5 builds spheres the same
  // way at every quality (the embree_sah counters show it), and a 10^7 build takes seconds.
  const uint64_t others_up_to = args.integer("other_qualities_up_to", UINT64_MAX);
  // Builds are timed only up to this N: the goals compare builds at 10^6, and single-thread
  // builds at 10^7 take seconds each (homework_table times the homework's there).
  const uint64_t builds_up_to = args.integer("builds_up_to", UINT64_MAX);
  const auto traversals = args.words("traversals", registered_traversals(TreeKind::homework));
  // Explicit BVHs (default configuration), each built and traced up to builds_up_to; above it
  // only the first is, for its trace (a sweep-SAH build at 10^7 takes a quarter of a minute).
  std::vector<std::string> every_bvh_builder;
  for (const BvhBuilderInfo& b : bvh_builders()) every_bvh_builder.emplace_back(b.name);
  const auto bvh_names = args.words("bvh_builders", every_bvh_builder);
  args.reject_unused();
  std::vector<Quality> qualities;
  for (const std::string& word : quality_words) {
    try {
      qualities.push_back(embree::quality_named(word));
    } catch (const std::invalid_argument& e) {
      usage_error(e.what());
    }
  }
  supported_traversals(traversals, TreeKind::homework);  // known names of the homework tree only
  std::vector<const BvhBuilderInfo*> bvh_builders;
  for (const std::string& name : bvh_names) bvh_builders.push_back(&bvh_builder_named(name));
  const BuilderInfo& homework = builder_named("homework");
  const Traversal& packets = fastest_traversal(TreeKind::bvh);
  const std::vector<const Traversal*> embree_traversals =
      supported_traversals(registered_traversals(TreeKind::embree), TreeKind::embree);

  // One thread for every Embree measurement; the verbose device's builds are never timed.
  static const embree::Device timed_device(embree::Config{Quality::medium, 1, false});
  static const embree::Device verbose_device(embree::Config{Quality::medium, 1, true});

  for (const uint64_t n : sizes) {
    progress("N = " + count(n) + ": bvhlab's homework tree and its images");
    const Scene& scene = scene_of(n);
    auto p = std::make_shared<Prepared>(prepare(n, "homework"));
    const Frame ours = trace_frame(p->view(), Camera{}, traversal_named("recursive"));
    require_reference_image("homework/recursive/williams", n, ours);
    const double sah = tree_quality(p->tree.nodes, p->leaf_spheres).sah_cost;

    if (n <= builds_up_to)
      add_benchmark(bench_name("BM_Build", {{"builder", "homework"}, {"n", count(n)}}),
                    [n, &homework, sah](benchmark::State& state) {
                      time_build(state, n, homework, BuildConfig{}, BuildMode::cold);
                      state.counters["sah"] = sah;
                    })
          ->UseManualTime()
          ->Unit(benchmark::kMillisecond);
    for (const std::string& name : traversals) {
      const Traversal& traversal = traversal_named(name);
      require_reference_image(name, n, trace_frame(p->view(), Camera{}, traversal));
      const TreeCounters counters = tree_counters(*p, traversal);
      add_benchmark(bench_name("BM_Trace", {{"builder", "homework"},
                                            {"traversal", name},
                                            {"slab", "williams"},
                                            {"n", count(n)}}),
                    [p, &traversal, counters, sah](benchmark::State& state) {
                      time_trace(state, p->view(), traversal);
                      set_counters(state, counters);
                      state.counters["sah"] = sah;
                      state.counters["agreement"] = 1.0;
                    })
          ->Unit(benchmark::kMillisecond);
    }

    for (std::size_t b = 0; b < bvh_builders.size(); ++b) {
      if (b > 0 && n > builds_up_to) continue;
      const BvhBuilderInfo& builder = *bvh_builders[b];
      progress("N = " + count(n) + ": " + std::string(builder.name) + " tree and its image");
      auto v = std::make_shared<PreparedBvh>(prepare_bvh(n, builder));
      const std::string name(builder.name);
      require_reference_image(name + "/" + std::string(packets.name), n,
                              trace_frame(v->view(), Camera{}, packets));
      // Its SAH in Embree's cost model (bvh/wide/quality.h), beside Embree's own embree_sah.
      const double sah = embree_scale_sah(collapse_to_wide(v->bvh));
      if (n <= builds_up_to)
        add_benchmark(bench_name("BM_Build", {{"builder", name}, {"n", count(n)}}),
                      [n, &builder, sah](benchmark::State& state) {
                        time_bvh_build(state, n, builder, BvhConfig{});
                        state.counters["embree_sah"] = sah;
                      })
            ->UseManualTime()
            ->Unit(benchmark::kMillisecond);
      add_benchmark(bench_name("BM_Trace", {{"builder", name},
                                            {"traversal", std::string(packets.name)},
                                            {"slab", "williams"},
                                            {"n", count(n)}}),
                    [v, &packets](benchmark::State& state) {
                      time_trace(state, v->view(), packets);
                      state.counters["agreement"] = 1.0;
                    })
          ->Unit(benchmark::kMillisecond);
    }

    for (std::size_t q = 0; q < qualities.size(); ++q) {
      if (q > 0 && n > others_up_to) continue;
      const Quality quality = qualities[q];
      const std::string builder = "embree_" + std::string(embree::quality_name(quality));
      progress("N = " + count(n) + ": " + builder + "'s tree and its images");
      auto e = std::make_shared<EmbreeSpheres>(verbose_device, scene.spheres, quality);
      if (!e->stats()) {
        std::fprintf(stderr, "bvhlab bench: no statistics in Embree's verbose output\n");
        std::exit(3);
      }
      const embree::TreeStats stats = *e->stats();
      const TreeView tree(static_cast<const EmbreeSpheres*>(e.get()));
      // The build's agreement is its first (fastest) traversal's, the only one checked for the
      // qualities after the first, which build the same tree.
      const auto agreement_of = [&](const Traversal& t) {
        return require_agreement(builder + "/" + std::string(t.name), n,
                                 trace_frame(tree, Camera{}, t), ours);
      };
      const double first = agreement_of(*embree_traversals.front());
      if (n <= builds_up_to)
        add_benchmark(bench_name("BM_Build", {{"builder", builder}, {"n", count(n)}}),
                      [&scene, quality, stats, first](benchmark::State& state) {
                        time_embree_build(state, timed_device, scene.spheres, quality);
                        set_embree_counters(state, stats, first);
                      })
            ->UseManualTime()
            ->Unit(benchmark::kMillisecond);
      if (q > 0) continue;  // the same tree: its traces are the first quality's
      for (const Traversal* t : embree_traversals) {
        const double share = t == embree_traversals.front() ? first : agreement_of(*t);
        add_benchmark(bench_name("BM_Trace", {{"builder", builder},
                                              {"traversal", std::string(t->name)},
                                              {"slab", "embree"},
                                              {"n", count(n)}}),
                      [e, tree, t, stats, share](benchmark::State& state) {
                        time_trace(state, tree, *t);
                        set_embree_counters(state, stats, share);
                      })
            ->Unit(benchmark::kMillisecond);
      }
    }
  }
}

}  // namespace
}  // namespace bvhlab::bench

int main(int argc, char** argv) {
  return bvhlab::bench::run_experiment(argc, argv, "embree", bvhlab::bench::register_all);
}

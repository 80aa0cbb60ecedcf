// The homework: "The bounding-box intersection test is probably the bottleneck here. I used my
// own function for this, which I wrote to minimize the number of branches ... I tried Brian's
// code in place of mine, and mine seemed to do a little better." Every box test, measured twice:
// over a fixed batch of ray-box pairs at controlled hit rates (branch prediction is the point),
// and in situ, tracing the whole image with each. Each first agrees with the double-precision
// reference on the batch, and gives the reference image. Whether the box test is the bottleneck
// is the in-situ ablation's to say: the same image through the same traversal with the
// homework's test evaluated twice at every box, whose extra time is the test's own cost there.

#include <algorithm>
#include <tuple>
#include <vector>

#include "bench/harness.h"
#include "bench/timed.h"
#include "bvhlab/geom/reference.h"
#include "bvhlab/geom/rng.h"
#include "bvhlab/geom/slab.h"

namespace bvhlab::bench {
namespace {

constexpr std::size_t kPairs = 4096;

struct Pair {
  Aabb box;
  RayInv ray;
};

float uniform(SplitMix64& rng, float lo, float hi) {
  return lo + (hi - lo) * rng.next_float();
}

/* kPairs random ray-box pairs of which hit_percent % hit, in random order; pairs the double
   reference finds within 1e-4 of grazing are left out, so every correct test agrees on all. */
std::vector<Pair> make_batch(int hit_percent) {
  SplitMix64 rng(kDefaultSeed + uint64_t(hit_percent));
  std::vector<Pair> hits, misses;
  const std::size_t want_hits = kPairs * std::size_t(hit_percent) / 100;
  while (hits.size() < want_hits || misses.size() < kPairs - want_hits) {
    const Vec3 c{uniform(rng, 0, 1), uniform(rng, 0, 1), uniform(rng, 0, 1)};
    const Vec3 h{uniform(rng, 0.01f, 0.2f), uniform(rng, 0.01f, 0.2f), uniform(rng, 0.01f, 0.2f)};
    const Aabb box{c - h, c + h};
    const Vec3 origin{uniform(rng, -1, 2), uniform(rng, -1, 2), -1.5f};
    const Vec3 target{c.x + uniform(rng, -0.4f, 0.4f), c.y + uniform(rng, -0.4f, 0.4f), c.z};
    const Ray ray{origin, normalize(target - origin)};
    const RefBoxEntry ref = box_entry_double(box, ray, 0.0, kInfD);
    if (std::abs(ref.hi - ref.lo) < 1e-4) continue;
    auto& side = ref.entry != kInfD ? hits : misses;
    if (side.size() < (ref.entry != kInfD ? want_hits : kPairs - want_hits))
      side.push_back({box, RayInv(ray)});
  }
  hits.insert(hits.end(), misses.begin(), misses.end());
  for (std::size_t i = hits.size() - 1; i > 0; --i) std::swap(hits[i], hits[rng.next() % (i + 1)]);
  return hits;
}

template <class Slab>
std::size_t count_hits(const std::vector<Pair>& batch) {
  std::size_t hits = 0;
  for (const Pair& p : batch) hits += Slab::entry(p.box, p.ray, 0.0f, kMissed) != kMissed;
  return hits;
}

template <class Slab>
void register_slab(const std::vector<uint64_t>& rates, const std::vector<uint64_t>& sizes,
                   const std::vector<std::string>& only) {
  const std::string name = Slab::kName;
  if (std::find(only.begin(), only.end(), name) == only.end()) return;
  for (const uint64_t rate : rates) {
    auto batch = std::make_shared<std::vector<Pair>>(make_batch(int(rate)));
    if (count_hits<Slab>(*batch) != kPairs * rate / 100)
      usage_error(name + " disagrees with the double-precision reference on the batch");
    add_benchmark(bench_name("BM_SlabBatch", {{"slab", name}, {"hit_rate", std::to_string(rate)}}),
                  [batch](benchmark::State& state) {
                    for (auto _ : state) benchmark::DoNotOptimize(count_hits<Slab>(*batch));
                    state.counters["pairs"] = double(kPairs);
                  })
        ->Unit(benchmark::kMicrosecond);
  }
  for (const uint64_t n : sizes) {
    auto p = std::make_shared<Prepared>(prepare(n, "homework"));
    const Traversal& traversal = traversal_named("recursive", name);
    require_reference_image("recursive/" + name, n, trace_frame(p->view(), Camera{}, traversal));
    const TreeCounters counters = tree_counters(*p, traversal);
    add_benchmark(bench_name("BM_Trace", {{"builder", "homework"},
                                          {"traversal", "recursive"},
                                          {"slab", name},
                                          {"n", std::to_string(n)}}),
                  [p, &traversal, counters](benchmark::State& state) {
                    time_trace(state, p->view(), traversal);
                    set_counters(state, counters);
                  })
        ->Unit(benchmark::kMillisecond);
  }
}

/* The ablation at each n: recursive/williams with each box test made twice (SlabTwice), timed
   and counted as BM_Trace, whatever --slabs lists. */
void register_box_test_twice(const std::vector<uint64_t>& sizes) {
  const Traversal& twice = box_test_twice_traversal();
  for (const uint64_t n : sizes) {
    auto p = std::make_shared<Prepared>(prepare(n, "homework"));
    require_reference_image("recursive/williams with the box test twice", n,
                            trace_frame(p->view(), Camera{}, twice));
    const TreeCounters counters = tree_counters(*p, twice);
    add_benchmark(bench_name("BM_BoxTestTwice", {{"builder", "homework"},
                                                 {"traversal", "recursive"},
                                                 {"slab", "williams"},
                                                 {"n", std::to_string(n)}}),
                  [p, &twice, counters](benchmark::State& state) {
                    time_trace(state, p->view(), twice);
                    set_counters(state, counters);
                  })
        ->Unit(benchmark::kMillisecond);
  }
}

void register_all(ExperimentArgs& args) {
  const auto rates = args.integers("hit_rates", {10, 50, 90}, 0, 100);
  const auto sizes = args.integers("spheres", {10000, 1000000}, 1, Node::kMaxPrims - 1);
  std::vector<std::string> every;  // slab.h's Slabs, as the registry lists them
  for (const std::string_view name : slab_names()) every.emplace_back(name);
  const auto only = args.words("slabs", every);
  args.reject_unused();
  for (const std::string& name : only) traversal_named("recursive", name);  // known names only
  progress("checking every box test on the batches and the images");
  std::apply([&](auto... slab) { (register_slab<decltype(slab)>(rates, sizes, only), ...); },
             Slabs{});
  register_box_test_twice(sizes);
}

}  // namespace
}  // namespace bvhlab::bench

int main(int argc, char** argv) {
  return bvhlab::bench::run_experiment(argc, argv, "slab_test", bvhlab::bench::register_all);
}

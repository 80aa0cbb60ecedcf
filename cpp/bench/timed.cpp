#include "timed.h"

#include <algorithm>
#include <cmath>

#include <vector>

#include "args.h"
#include "bvhlab/util/parallel.h"
#include "harness.h"

namespace bvhlab::bench {

BuildMode build_mode_named(std::string_view name) {
  for (std::size_t i = 0; i < std::size(kBuildModes); ++i)
    if (kBuildModes[i] == name) return BuildMode(i);
  usage_error("unknown build mode '" + std::string(name) + "' (cold, cold4k, warm)");
}

namespace {

/* The preprocessing every build benchmark times: boxes into slots, build, leaf-ordered spheres,
   each on config.threads threads. */
void preprocess(const Scene& scene, const BuilderInfo& builder, const BuildConfig& config,
                std::span<Node> slots, std::span<Sphere> leaf_spheres) {
  const std::span<const Sphere> spheres = scene.spheres;
  fill_slots(scene, slots, config.threads);
  builder.build(slots, config);
  parallel_for(slots.size(), config.threads,
               [&](std::size_t i) { leaf_spheres[i] = spheres[slots[i].prim()]; });
}

/* Seconds of `batch` cold builds, each into fresh buffers, read by one clock span; the buffers
   are made empty before it and freed after it, untimed. */
template <template <class> class Buf>
double cold_builds(const Scene& scene, const BuilderInfo& builder, const BuildConfig& config,
                   std::size_t batch) {
  const std::size_t n = scene.spheres.size();
  std::vector<Buf<Node>> slots(batch);
  std::vector<Buf<Sphere>> leaf_spheres(batch);
  const double seconds = seconds_of([&] {
    for (std::size_t b = 0; b < batch; ++b) {
      slots[b].resize(n);
      leaf_spheres[b].resize(n);
      preprocess(scene, builder, config, slots[b], leaf_spheres[b]);
      benchmark::DoNotOptimize(slots[b].data());
      benchmark::DoNotOptimize(leaf_spheres[b].data());
    }
    benchmark::ClobberMemory();
  });
  return seconds;  // the buffers are freed here, after the clock stopped
}

/* Seconds of `batch` warm builds: into the same buffers each time. */
double warm_builds(const Scene& scene, const BuilderInfo& builder, const BuildConfig& config,
                   std::span<Node> slots, std::span<Sphere> leaf_spheres, std::size_t batch) {
  return seconds_of([&] {
    for (std::size_t b = 0; b < batch; ++b) {
      preprocess(scene, builder, config, slots, leaf_spheres);
      benchmark::DoNotOptimize(slots.data());
      benchmark::DoNotOptimize(leaf_spheres.data());
      benchmark::ClobberMemory();
    }
  });
}

/* Seconds of `batch` builds in `mode`. */
double builds(const Scene& scene, const BuilderInfo& builder, const BuildConfig& config,
              BuildMode mode, std::span<Node> slots, std::span<Sphere> leaf_spheres,
              std::size_t batch) {
  switch (mode) {
    case BuildMode::cold:
      return cold_builds<FreshBuffer>(scene, builder, config, batch);
    case BuildMode::cold4k:
      return cold_builds<SmallPageBuffer>(scene, builder, config, batch);
    case BuildMode::warm:
      break;
  }
  return warm_builds(scene, builder, config, slots, leaf_spheres, batch);
}

/* How many builds one clock reading spans: enough for 10 us, so that the clock's own cost
   (some 20 ns a reading here) is not what a build of a few spheres measures. Sized from one
   build in the mode timed (a warm build of one sphere is a third of a cold one); from 4096
   spheres on, a build takes far longer than 10 us and is not run an extra time to know it. */
std::size_t builds_per_reading(const Scene& scene, const BuilderInfo& builder,
                               const BuildConfig& config, BuildMode mode, std::span<Node> slots,
                               std::span<Sphere> leaf_spheres) {
  constexpr double kSpan = 10e-6;
  constexpr std::size_t kSurelyLong = 4096;
  if (scene.spheres.size() >= kSurelyLong) return 1;
  const double one = builds(scene, builder, config, mode, slots, leaf_spheres, 1);
  return std::size_t(std::clamp(std::ceil(kSpan / std::max(one, 1e-9)), 1.0, 10000.0));
}

}  // namespace

void time_build(benchmark::State& state, uint64_t n, const BuilderInfo& builder,
                const BuildConfig& config, BuildMode mode, std::string_view family) {
  const Scene& scene = scene_of(n, family);
  Buffer<Node> slots(n);
  Buffer<Sphere> leaf_spheres(n);
  const std::size_t batch = builds_per_reading(scene, builder, config, mode, slots, leaf_spheres);
  for (auto _ : state) {
    state.SetIterationTime(builds(scene, builder, config, mode, slots, leaf_spheres, batch) /
                           double(batch));
  }
  state.counters["n"] = double(n);
  state.counters["builds_per_reading"] = double(batch);
}

void time_bvh_build(benchmark::State& state, uint64_t n, const BvhBuilderInfo& builder,
                    const BvhConfig& config, std::string_view family) {
  const Scene& scene = scene_of(n, family);
  std::vector<Aabb> boxes(n);
  std::vector<Sphere> leaf_spheres(n);
  for (auto _ : state) {
    state.SetIterationTime(seconds_of([&] {
      parallel_for(n, config.threads, [&](std::size_t i) { boxes[i] = bounds(scene.spheres[i]); });
      const Bvh bvh = builder.build(boxes, config);
      gather_bvh_spheres(bvh.prim_ids, scene.spheres, leaf_spheres, config.threads);
      benchmark::DoNotOptimize(bvh.nodes.data());
    }));
    benchmark::DoNotOptimize(leaf_spheres.data());
    benchmark::ClobberMemory();
  }
  state.counters["n"] = double(n);
}

void time_pkd_build(benchmark::State& state, uint64_t n, const PkdBuilderInfo& builder,
                    std::string_view family, int threads) {
  const std::span<const Sphere> spheres = scene_of(n, family).spheres;
  for (auto _ : state) {
    PkdTree tree;
    state.SetIterationTime(seconds_of([&] {
      tree = make_pkd_tree(spheres, {builder.split, kDefaultCutoff, threads});
    }));
    benchmark::DoNotOptimize(tree.nodes.data());
    benchmark::ClobberMemory();
  }
  state.counters["n"] = double(n);
}

void time_trace(benchmark::State& state, const TreeView& tree, const Traversal& traversal,
                int threads) {
  time_trace(state, tree, traversal, Camera{}, threads);
}

void time_trace(benchmark::State& state, const TreeView& tree, const Traversal& traversal,
                const Camera& camera, int threads) {
  time_frames(state, camera,
              [&](const Camera& c) { return trace_frame(tree, c, traversal, threads); });
  state.counters["rays"] = double(camera.width) * camera.height;
  state.counters["rays_per_second"] = {state.counters["rays"],
                                       benchmark::Counter::kIsIterationInvariantRate};
}

void time_rays(benchmark::State& state, const TreeView& tree, const Traversal& traversal,
               std::span<const Ray> rays, Query query, int threads) {
  std::vector<Hit> hits(rays.size());
  for (auto _ : state) {
    traversal.trace(tree, rays, query, hits, threads);
    benchmark::DoNotOptimize(hits.data());
    benchmark::ClobberMemory();
  }
  state.counters["rays"] = double(rays.size());
  state.counters["rays_per_second"] = {state.counters["rays"],
                                       benchmark::Counter::kIsIterationInvariantRate};
}

TreeCounters tree_counters(const Prepared& prepared, const Traversal& traversal,
                           const Camera& camera) {
  FrameCost cost;
  const Frame frame = trace_frame_counted(prepared.view(), camera, traversal, cost);
  const double rays = double(frame.hits.size());
  const uint64_t n = prepared.tree.leaf_count();
  return {double(2 * n - 1),
          double(tree_depth(n)),
          double(prepared.tree.bytes()),
          double(cost.total.box_tests) / rays,
          double(cost.total.sphere_tests) / rays,
          double(cost.total.nodes_visited) / rays};
}

void set_counters(benchmark::State& state, const TreeCounters& c) {
  state.counters["nodes"] = c.nodes;
  state.counters["depth"] = c.depth;
  state.counters["bytes"] = c.bytes;
  state.counters["box_tests_per_ray"] = c.box_tests_per_ray;
  state.counters["sphere_tests_per_ray"] = c.sphere_tests_per_ray;
  state.counters["nodes_visited_per_ray"] = c.nodes_visited_per_ray;
}

std::string bench_name(std::string_view base,
                       std::initializer_list<std::pair<std::string_view, std::string>> fields) {
  std::string name(base);
  for (const auto& [key, value] : fields) (((name += '/') += key) += ':') += value;
  return name;
}

}  // namespace bvhlab::bench

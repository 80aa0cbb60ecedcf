#pragma once
// The timed bodies the experiments share: a build (cold or warm) and a trace of the image.

#include <benchmark/benchmark.h>

#include <initializer_list>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <utility>

#include "prepared.h"

namespace bvhlab::bench {

/* How a build meets its memory. cold: fresh buffers each time, huge pages (page faults timed);
   cold4k: the same with 4 KiB pages; warm: buffers reused, no page faults. */
enum class BuildMode { cold, cold4k, warm };
inline constexpr std::string_view kBuildModes[] = {"cold", "cold4k", "warm"};
BuildMode build_mode_named(std::string_view name);

/* Times the preprocessing: the spheres' boxes into the slots, the build, and the gather of the
   spheres into leaf order, on config.threads threads. The scene is made beforehand, untimed.
   Cold builds take fresh pages from the kernel each time (FreshBuffer, SmallPageBuffer). */
void time_build(benchmark::State& state, uint64_t n, const BuilderInfo& builder,
                const BuildConfig& config, BuildMode mode, std::string_view family = "uniform");

/* Times an explicit BVH's preprocessing, warm: the spheres' boxes, the build and the gather of
   the spheres into leaf order, on config.threads threads; the box and sphere buffers are reused,
   the builder's own allocations (its Bvh and scratch) are timed, on the pages the page pool
   kept from the builds before (the first maps fresh ones). */
void time_bvh_build(benchmark::State& state, uint64_t n, const BvhBuilderInfo& builder,
                    const BvhConfig& config, std::string_view family = "uniform");

/* Times the P-k-d tree's build from the spheres, as make_pkd_tree makes it: the nodes from the
   spheres, the build, and the radii where they differ, into new buffers each time, on the pages
   the page pool kept from the builds before. */
void time_pkd_build(benchmark::State& state, uint64_t n, const PkdBuilderInfo& builder,
                    std::string_view family = "uniform", int threads = 1);

/* The image traced by `trace(camera)` once an iteration, kept from the optimiser. */
template <class Trace>
void time_frames(benchmark::State& state, const Camera& camera, Trace trace) {
  for (auto _ : state) {
    Frame frame = trace(camera);
    benchmark::DoNotOptimize(frame.hits.data());
    benchmark::ClobberMemory();
  }
}

/* Times tracing the whole image (trace_frame: making the primary batch and tracing it) through
   any registered traversal of the tree's kind, with the default camera or the one given. */
void time_trace(benchmark::State& state, const TreeView& tree, const Traversal& traversal,
                int threads = 1);
void time_trace(benchmark::State& state, const TreeView& tree, const Traversal& traversal,
                const Camera& camera, int threads = 1);

/* Times answering `rays` (made beforehand) through the traversal, on `threads` threads, the
   answers kept from the optimiser; counters rays and rays_per_second. */
void time_rays(benchmark::State& state, const TreeView& tree, const Traversal& traversal,
               std::span<const Ray> rays, Query query, int threads = 1);

/* The tree's shape and its cost per ray over the camera's image, as benchmark counters
   (measured once, untimed). */
struct TreeCounters {
  double nodes, depth, bytes, box_tests_per_ray, sphere_tests_per_ray, nodes_visited_per_ray;
};
TreeCounters tree_counters(const Prepared& prepared, const Traversal& traversal,
                           const Camera& camera = {});
void set_counters(benchmark::State& state, const TreeCounters& c);

/* "BM_Base/key:value/key:value": names the analysis parses into columns. */
std::string bench_name(std::string_view base,
                       std::initializer_list<std::pair<std::string_view, std::string>> fields);

}  // namespace bvhlab::bench

// The homework's table: preprocessing (the build) and ray tracing timed apart, in the homework's
// configuration (quickselect, cutoff 8, cycling axes, recursive traversal, Williams box test),
// for its rows N = 1 ... 5*10^5 and the 10^6 and 10^7 it could not run. The homework does not
// say its image size: 512 x 512 is the assumption, and the trace is timed at other square sizes
// too, for how the share of preprocessing moves with it.

#include <algorithm>
#include <cstdio>
#include <cstdlib>

#include "bench/harness.h"
#include "bench/timed.h"
#include "bvhlab/trace/frame_diff.h"
#include "cli/exit_code.h"

namespace bvhlab::bench {
namespace {

/* The size the reference images have (the default Camera's). */
constexpr uint64_t kReferenceSize = 512;

Camera square_camera(uint64_t size) {
  Camera camera;
  camera.width = camera.height = int(size);
  return camera;
}

/* There is a reference image at 512 x 512 only: at another size the stack traversal's image,
   bit for bit, is the second opinion (the same tree and arithmetic, visited in another order,
   agreeing with the reference at 512). Exits with status 3 otherwise. */
void require_stack_image(const Prepared& p, uint64_t n, const Camera& camera, const Frame& frame) {
  const Frame stack = trace_frame(p.view(), camera, traversal_named("stack"));
  const FrameDiff diff = diff_frames(stack, frame);
  if (diff.same()) return;
  std::fprintf(stderr,
               "bvhlab bench: homework/recursive/williams at %dx%d gives another image than the "
               "stack traversal at N=%llu (%s): not timed\n",
               camera.width, camera.height, (unsigned long long)n, diff.summary().c_str());
  std::exit(int(cli::ExitCode::verification));
}

void register_all(ExperimentArgs& args) {
  const auto sizes =
      args.integers("spheres", {1, 10, 100, 1000, 10000, 100000, 500000, 1000000, 10000000}, 1,
                    Node::kMaxPrims - 1);
  const auto modes = args.words("modes", {"cold", "cold4k", "warm"});
  // 4 KiB pages only up to this N: they show the cost of page faults at every size below, and
  // a cold4k build at 10^7 takes seconds each.
  const uint64_t small_pages_max = args.integers("cold4k_max_spheres", {UINT64_MAX}).front();
  // Square image sizes to trace: the first listed at every N, the others only up to
  // images_max_spheres (each is traced three more times to register: the check, the stack's
  // image and the counters).
  const auto images = args.integers("images", {kReferenceSize}, 16, 4096);
  const uint64_t images_max = args.integers("images_max_spheres", {UINT64_MAX}).front();
  args.reject_unused();
  for (std::size_t i = 0; i < images.size(); ++i)
    if (std::count(images.begin(), images.begin() + i, images[i]) > 0)
      usage_error("--images lists " + std::to_string(images[i]) + " twice");
  const BuilderInfo& builder = builder_named("homework");
  const Traversal& traversal = traversal_named("recursive");
  for (const uint64_t n : sizes) {
    progress("N = " + std::to_string(n) + ": reference image and tree");
    auto prepared = std::make_shared<Prepared>(prepare(n, builder.name));
    require_reference_image("homework/recursive/williams", n,
                            trace_frame(prepared->view(), Camera{}, traversal));
    const TreeCounters counters = tree_counters(*prepared, traversal);
    for (const std::string& mode : modes) {
      const BuildMode m = build_mode_named(mode);
      if (m == BuildMode::cold4k && n > small_pages_max) continue;
      add_benchmark(
          bench_name(
              "BM_Build",
              {{"builder", "homework"}, {"cutoff", "8"}, {"mode", mode}, {"n", std::to_string(n)}}),
          [n, &builder, m, counters](benchmark::State& state) {
            time_build(state, n, builder, BuildConfig{}, m);
            set_counters(state, counters);
          })
          ->UseManualTime()
          ->Unit(benchmark::kMillisecond);
    }
    for (const uint64_t size : images) {
      if (size != images.front() && n > images_max) continue;
      const Camera camera = square_camera(size);
      TreeCounters image_counters = counters;
      if (size != kReferenceSize) {
        require_stack_image(*prepared, n, camera, trace_frame(prepared->view(), camera, traversal));
        image_counters = tree_counters(*prepared, traversal, camera);
      }
      add_benchmark(bench_name("BM_Trace", {{"builder", "homework"},
                                            {"traversal", "recursive"},
                                            {"slab", "williams"},
                                            {"image", std::to_string(size)},
                                            {"n", std::to_string(n)}}),
                    [prepared, &traversal, camera, image_counters](benchmark::State& state) {
                      time_trace(state, prepared->view(), traversal, camera);
                      set_counters(state, image_counters);
                    })
          ->Unit(benchmark::kMillisecond);
    }
  }
}

}  // namespace
}  // namespace bvhlab::bench

int main(int argc, char** argv) {
  return bvhlab::bench::run_experiment(argc, argv, "homework_table", bvhlab::bench::register_all);
}

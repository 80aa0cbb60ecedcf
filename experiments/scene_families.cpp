// The homework's last paragraph: "for more 'realistic' ray-tracing problems, a good structure
// (that is, better than the one I used) could certainly pay off many times over." On each scene
// family (uniform, and the clustered, mixed-radii and ground scenes where median splits are
// known to struggle), the homework tree (its fastest traversal) against SAH and LBVH trees traced
// by 4x4 ray packets (bvhlab's fastest): the cold build of everything a trace needs, and the trace
// of one image. The analysis turns the two into break-even: how many images (samples per pixel) pay
// for the better build. And the render the homework calls "realistic": after the primary image,
// spp diffuse rays from every hit pixel (trace/diffuse.h), their nearest hits by the same
// traversals. A 64-spp render of the homework tree takes seconds at 10^6, so the rays timed are
// those of every row_stride-th row (the very rays the whole render has there); the analysis
// scales their time by the whole render's ray count. Every trace is checked first: the image
// pixel by pixel, the diffuse rays' nearest hits bit for bit against the homework tree's
// recursive traversal. Beside them the homework tree's boxless descendant, the balanced P-k-d tree
// (Wald et al. 2015; its fastest traversal), whose split planes are widened by a per-subtree
// radius bound where the radii differ.

#include <memory>

#include "bench/diffuse_workload.h"
#include "bench/harness.h"
#include "bench/timed.h"
#include "bvhlab/bvh/bvh.h"
#include "bvhlab/scene/scene_family.h"

namespace bvhlab::bench {
namespace {

/* A build's name without a traversal (nullptr), a trace's with it and its box test. */
std::string fields_name(std::string_view base, const std::string& builder, const Traversal* t,
                        const std::string& family, uint64_t n) {
  if (t == nullptr)
    return bench_name(base, {{"builder", builder}, {"scene", family}, {"n", std::to_string(n)}});
  return bench_name(base, {{"builder", builder},
                           {"traversal", std::string(t->name)},
                           {"slab", std::string(t->slab)},
                           {"scene", family},
                           {"n", std::to_string(n)}});
}

/* The secondary trace of the render, after its check. */
void add_secondary(const std::string& builder, const std::string& family, uint64_t n,
                   const std::shared_ptr<const DiffuseWorkload>& w, const TreeView& tree,
                   const std::shared_ptr<const void>& keep, const Traversal& traversal) {
  const std::string line = builder + "/" + std::string(traversal.name);
  require_nearest_hits(line + " (" + family + ")", *w, tree, traversal, 2);
  const std::string name =
      bench_name("BM_Secondary", {{"builder", builder},
                                  {"traversal", std::string(traversal.name)},
                                  {"slab", std::string(traversal.slab)},
                                  {"scene", family},
                                  {"spp", std::to_string(w->spp)},
                                  {"row_stride", std::to_string(w->row_stride)},
                                  {"n", std::to_string(n)}});
  add_benchmark(name,
                [w, tree, keep, &traversal](benchmark::State& state) {
                  time_rays(state, tree, traversal, w->rays, Query::closest);
                  state.counters["image_rays"] = w->image_rays;
                })
      ->UseRealTime()
      ->Unit(benchmark::kMillisecond);
}

void add_homework(uint64_t n, const std::string& family, const std::shared_ptr<Prepared>& p,
                  const std::shared_ptr<const DiffuseWorkload>& w) {
  const Traversal& traversal = fastest_traversal(TreeKind::homework);
  const std::string name(traversal.name);
  require_reference_image("homework/" + name, n, trace_frame(p->view(), Camera{}, traversal),
                          family);
  add_benchmark(fields_name("BM_Build", "homework", nullptr, family, n),
                [n, family](benchmark::State& state) {
                  time_build(state, n, builder_named("homework"), {}, BuildMode::cold, family);
                })
      ->UseManualTime()
      ->Unit(benchmark::kMillisecond);
  add_benchmark(
      fields_name("BM_Trace", "homework", &traversal, family, n),
      [p, &traversal](benchmark::State& state) { time_trace(state, p->view(), traversal); })
      ->Unit(benchmark::kMillisecond);
  add_secondary("homework", family, n, w, p->view(), p, traversal);
}

void add_bvh(uint64_t n, const std::string& family, const BvhBuilderInfo& builder,
             const std::shared_ptr<const DiffuseWorkload>& w) {
  const std::string name(builder.name);
  const Traversal& packets = fastest_traversal(TreeKind::bvh);
  auto p = std::make_shared<PreparedBvh>(prepare_bvh(n, builder, {}, family));
  require_reference_image(name + "/" + std::string(packets.name), n,
                          trace_frame(p->view(), Camera{}, packets), family);
  add_benchmark(
      fields_name("BM_Build", name, nullptr, family, n),
      [n, family, &builder](benchmark::State& state) {
        for (auto _ : state) {
          PreparedBvh built;
          state.SetIterationTime(seconds_of([&] { built = prepare_bvh(n, builder, {}, family); }));
          benchmark::DoNotOptimize(built.bvh.nodes.data());
        }
      })
      ->UseManualTime()
      ->Unit(benchmark::kMillisecond);
  add_benchmark(fields_name("BM_Trace", name, &packets, family, n), [p, &packets](
                                                                        benchmark::State& state) {
    time_trace(state, p->view(), packets);
  })->Unit(benchmark::kMillisecond);
  add_secondary(name, family, n, w, p->view(), p, packets);
}

void add_pkd(uint64_t n, const std::string& family, const PkdBuilderInfo& builder,
             const std::shared_ptr<const DiffuseWorkload>& w) {
  const std::string name(builder.name);
  const Traversal& traversal = fastest_traversal(TreeKind::pkd);
  auto p = std::make_shared<PkdTree>(prepare_pkd(n, builder, family));
  require_reference_image(name + "/" + std::string(traversal.name), n,
                          trace_frame(p->view(), Camera{}, traversal), family);
  add_benchmark(
      fields_name("BM_Build", name, nullptr, family, n),
      [n, family, &builder](benchmark::State& state) { time_pkd_build(state, n, builder, family); })
      ->UseManualTime()
      ->Unit(benchmark::kMillisecond);
  add_benchmark(fields_name("BM_Trace", name, &traversal, family, n), [p, &traversal](
                                                                          benchmark::State& state) {
    time_trace(state, p->view(), traversal);
  })->Unit(benchmark::kMillisecond);
  add_secondary(name, family, n, w, p->view(), p, traversal);
}

void register_all(ExperimentArgs& args) {
  const auto sizes = args.integers("spheres", {1000000}, 1, Node::kMaxPrims - 1);
  std::vector<std::string> every_family, every_builder;  // the registries' names
  for (const SceneFamily& f : scene_families()) every_family.emplace_back(f.name);
  for (const BvhBuilderInfo& b : bvh_builders()) every_builder.emplace_back(b.name);
  const auto families = args.words("scenes", every_family);
  const auto names = args.words("builders", every_builder);
  std::vector<std::string> every_pkd;
  for (const PkdBuilderInfo& b : pkd_builders()) every_pkd.emplace_back(b.name);
  const auto pkd_names = args.words("pkd_builders", every_pkd);
  // The homework's "more than one sample per pixel": by default as many as a realistic image takes.
  const uint64_t spp = args.integer("spp", 64, 1, 1024);
  const uint64_t row_stride = args.integer("row_stride", 16, 1, Camera{}.height);
  args.reject_unused();
  std::vector<const BvhBuilderInfo*> builders;
  for (const std::string& name : names) {
    builders.push_back(find_bvh_builder(name));
    if (builders.back() == nullptr) usage_error("unknown BVH builder '" + name + "'");
  }
  std::vector<const PkdBuilderInfo*> pkds;
  for (const std::string& name : pkd_names) pkds.push_back(&pkd_builder_named(name));
  for (const std::string& family : families) scene_of(1, family);  // known names only
  for (const uint64_t n : sizes) {
    for (const std::string& family : families) {
      progress("N = " + std::to_string(n) + ", " + family +
               ": every tree's image and the render's diffuse rays");
      auto homework = std::make_shared<Prepared>(prepare(n, "homework", {}, family));
      auto w = std::make_shared<const DiffuseWorkload>(
          diffuse_workload(*homework, n, family, spp, row_stride));
      add_homework(n, family, homework, w);
      for (const BvhBuilderInfo* b : builders) add_bvh(n, family, *b, w);
      for (const PkdBuilderInfo* b : pkds) add_pkd(n, family, *b, w);
    }
  }
}

}  // namespace
}  // namespace bvhlab::bench

int main(int argc, char** argv) {
  return bvhlab::bench::run_experiment(argc, argv, "scene_families", bvhlab::bench::register_all);
}

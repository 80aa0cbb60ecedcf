// bvhlab-render: builds a tree over one of the seeded scenes, traces one image and prints what
// it cost as one JSON object. Bad input: one line on stderr, exit status 2, no file written.

#include <chrono>
#include <iostream>
#include <limits>

#include "bvhlab/image.h"
#include "bvhlab/json.h"
#include "bvhlab/memory.h"
#include "bvhlab/parallel.h"
#include "bvhlab/trace.h"
#include "render_request.h"

namespace {

using namespace bvhlab;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

void write_or_throw(const std::string& error) {
  if (!error.empty()) throw cli::UsageError(error);
}

/* The scene is never held in scene order: the slots get each sphere's box straight from the
   family's definition, and after the build the spheres are made again in leaf order. */
struct Built {
  CompleteTree tree;
  Buffer<Sphere> leaf_spheres;
  double seconds;
};

Built build(const cli::RenderRequest& r) {
  const SceneParams params = r.scene->params(r.spheres, r.seed);
  const auto start = Clock::now();
  Built b{CompleteTree{Buffer<Node>(r.spheres)}, Buffer<Sphere>(r.spheres), 0};
  std::span<Node> slots = b.tree.nodes;
  parallel_for(r.spheres, r.threads, [&](std::size_t i) {
    slots[i] = {bounds(r.scene->sphere(params, i)), uint32_t(i)};
  });
  r.builder->build(slots, r.config);
  parallel_for(r.spheres, r.threads, [&](std::size_t i) {
    b.leaf_spheres[i] = r.scene->sphere(params, slots[i].prim());
  });
  b.seconds = seconds_since(start);
  return b;
}

int run(int argc, char** argv) {
  const uint64_t baseline_rss = current_rss_bytes().value_or(0);
  cli::Options opt = cli::render_options();
  opt.parse(argc, argv);
  if (opt.given("help")) {
    std::cout << "usage: bvhlab-render [options]\n" << opt.help();
    return 0;
  }
  if (opt.given("list")) {
    std::cout << cli::list_json() << "\n";
    return 0;
  }
  const cli::RenderRequest r = cli::render_request(opt);

  const Built built = build(r);
  const SceneView view{built.tree.nodes, built.leaf_spheres};
  const auto trace_start = Clock::now();
  const Frame frame = trace_frame(view, r.camera, *r.traversal, r.threads);
  const double trace_seconds = seconds_since(trace_start);

  FrameCost cost;
  if (r.counts) {
    const Frame counted = trace_frame_counted(view, r.camera, *r.traversal, cost, r.threads);
    if (checksum(counted.hits) != checksum(frame.hits))
      throw std::runtime_error("the counted trace disagrees with the timed one");
  }
  if (!r.out.empty()) write_or_throw(write_render(r.out, frame, built.leaf_spheres, r.camera));
  if (!r.hierarchy.empty())
    write_or_throw(write_hierarchy(r.hierarchy, frame, built.leaf_spheres, r.camera,
                                   built.tree.nodes, r.levels));
  if (!r.heatmap.empty())
    write_or_throw(write_heatmap(r.heatmap, cost.box_tests, r.camera.width, r.camera.height));

  const double rays = double(frame.hits.size());
  const double no_count = std::numeric_limits<double>::quiet_NaN();  // written as null
  const uint64_t peak = peak_rss_bytes().value_or(0);
  JsonObject json;
  json.add("scene", r.scene->name).add("spheres", r.spheres).add("seed", r.seed);
  json.add("width", r.camera.width).add("height", r.camera.height);
  json.add("builder", r.builder->name).add("cutoff", uint64_t{r.config.cutoff});
  json.add("cutoff_from", r.cutoff_from);
  json.add("traversal", r.traversal->name).add("slab", r.traversal->slab).add("threads", r.threads);
  json.add("build_seconds", built.seconds).add("trace_seconds", trace_seconds);
  json.add("checksum", checksum(frame.hits)).add("hit_pixels", hit_pixels(frame.hits));
  json.add("nodes", 2 * r.spheres - 1).add("depth", tree_depth(r.spheres));
  json.add("box_tests_per_ray", r.counts ? double(cost.total.box_tests) / rays : no_count);
  json.add("sphere_tests_per_ray", r.counts ? double(cost.total.sphere_tests) / rays : no_count);
  json.add("bytes", uint64_t{built.tree.bytes()});
  json.add("peak_rss_bytes", peak).add("baseline_rss_bytes", baseline_rss);
  json.add("peak_bytes_per_sphere", double(peak - std::min(peak, baseline_rss)) / double(r.spheres));
  std::cout << json.str() << "\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const bvhlab::cli::UsageError& e) {
    std::cerr << "bvhlab-render: " << e.what() << "\n";
    return 2;
  } catch (const std::bad_alloc&) {
    std::cerr << "bvhlab-render: out of memory\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "bvhlab-render: " << e.what() << "\n";
    return 1;
  }
}

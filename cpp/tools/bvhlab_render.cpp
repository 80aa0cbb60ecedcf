// bvhlab-render: builds a tree over the homework's scene, traces one image and prints what it
// cost as one JSON object. Bad input: one line on stderr, exit status 2, no file written.

#include <unistd.h>

#include <charconv>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <limits>
#include <sstream>

#include "bvhlab/build.h"
#include "bvhlab/image.h"
#include "bvhlab/json.h"
#include "bvhlab/memory.h"
#include "bvhlab/scene.h"
#include "bvhlab/trace.h"
#include "bvhlab/tuned.h"
#include "options.h"

namespace {

using namespace bvhlab;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

std::string join(const std::vector<std::string_view>& names) {
  std::string out;
  for (std::string_view n : names) out += (out.empty() ? "" : ", ") + std::string(n);
  return out;
}

/* Fails now, before any work, if `path`'s directory cannot take a new file. */
void check_writable(const std::string& option, const std::string& path) {
  if (path.empty()) return;
  std::filesystem::path dir = std::filesystem::path(path).parent_path();
  if (dir.empty()) dir = ".";
  if (!std::filesystem::is_directory(dir) || access(dir.c_str(), W_OK) != 0)
    throw cli::UsageError("--" + option + " " + path + ": directory " + dir.string() +
                          " does not exist or is not writable");
}

/* "1,3,5" as depths from 0 to 63. */
std::vector<int> depth_list(const std::string& text) {
  std::vector<int> depths;
  std::stringstream items(text);
  for (std::string item; std::getline(items, item, ',');) {
    int d = -1;
    const auto [end, ec] = std::from_chars(item.data(), item.data() + item.size(), d);
    if (item.empty() || ec != std::errc() || end != item.data() + item.size() || d < 0 || d > 63)
      throw cli::UsageError("--levels must be depths from 0 to 63 separated by commas, got '" +
                            text + "'");
    depths.push_back(d);
  }
  return depths;
}

std::vector<std::string_view> builder_names() {
  std::vector<std::string_view> names;
  for (const BuilderInfo& b : builders()) names.push_back(b.name);
  return names;
}

/* Throws naming the option when `name` is not among `known`. */
void require_known(const std::string& option, const std::string& name,
                   const std::vector<std::string_view>& known) {
  for (std::string_view k : known)
    if (k == name) return;
  throw cli::UsageError("unknown --" + option + " '" + name + "' (one of " + join(known) + ")");
}

cli::Options declare_options() {
  cli::Options o;
  o.value("spheres", "1000", "number of spheres N");
  o.value("seed", std::to_string(kDefaultSeed), "scene seed (splitmix64)");
  o.value("width", "512", "image width in pixels");
  o.value("height", "512", "image height in pixels");
  o.value("builder", std::string(builders().front().name), "tree builder: " + join(builder_names()));
  const auto tuned = tuned_cutoff();
  o.value("cutoff", std::to_string(tuned ? tuned->cutoff : kDefaultCutoff),
          "insertion-sort breakpoint, 1 to 1024" +
              (tuned ? " (tuned: " + tuned->source.string() + ")" : std::string()));
  o.value("traversal", std::string(kDefaultTraversal), "traversal: " + join(traversal_names()));
  o.value("slab", std::string(kDefaultSlab), "box test: " + join(slab_names()));
  o.value("threads", "1", "tracing threads");
  o.value("out", "", "shaded render to write (.png)");
  o.value("heatmap", "", "heatmap of box tests per pixel to write (.png)");
  o.value("hierarchy", "", "render with the boxes of tree levels drawn over it (.png)");
  o.value("levels", "1,3,5", "the tree depths --hierarchy draws, 0 the root");
  o.flag("no-counts", "skip the second, counting trace (box tests per ray, heatmap)");
  o.flag("help", "print this help");
  return o;
}

int run(int argc, char** argv) {
  const uint64_t baseline_rss = current_rss_bytes().value_or(0);
  cli::Options opt = declare_options();
  opt.parse(argc, argv);
  if (opt.given("help")) {
    std::cout << "usage: bvhlab-render [options]\n" << opt.help();
    return 0;
  }
  const uint64_t n = opt.integer("spheres", 1, Node::kMaxPrims - 1);
  const uint64_t seed = opt.integer("seed", 0, UINT64_MAX);
  Camera camera{int(opt.integer("width", 1, 16384)), int(opt.integer("height", 1, 16384))};
  require_known("builder", opt.text("builder"), builder_names());
  require_known("traversal", opt.text("traversal"), traversal_names());
  require_known("slab", opt.text("slab"), slab_names());
  const BuilderInfo* builder = find_builder(opt.text("builder"));
  const BuildConfig config{opt.integer("cutoff", 1, kMaxCutoff)};
  const Traversal* traversal = find_traversal(opt.text("traversal"), opt.text("slab"));
  const int threads = int(opt.integer("threads", 1, 256));
  check_writable("out", opt.text("out"));
  check_writable("heatmap", opt.text("heatmap"));
  check_writable("hierarchy", opt.text("hierarchy"));
  const std::vector<int> levels = depth_list(opt.text("levels"));

  const uint64_t needed = estimate_render_bytes(n, camera.width, camera.height, true);
  const auto available = available_memory_bytes();
  if (available && needed > *available)
    throw cli::UsageError("--spheres " + std::to_string(n) + " needs about " +
                          std::to_string(needed >> 20) + " MiB, but only " +
                          std::to_string(*available >> 20) + " MiB are available");

  Scene scene = make_uniform_scene(n, seed);

  const auto build_start = Clock::now();
  CompleteTree tree{Buffer<Node>(n)};
  for (uint64_t i = 0; i < n; ++i) tree.nodes[i] = {bounds(scene.spheres[i]), uint32_t(i)};
  builder->build(tree.nodes, config);
  const Buffer<Sphere> leaf_spheres = spheres_in_leaf_order(tree.nodes, scene.spheres);
  const double build_seconds = seconds_since(build_start);
  Buffer<Sphere>().swap(scene.spheres);  // leaf_spheres has them all now

  const SceneView view{tree.nodes, leaf_spheres};
  const auto trace_start = Clock::now();
  const Frame frame = trace_frame(view, camera, *traversal, threads);
  const double trace_seconds = seconds_since(trace_start);

  const bool counts = !opt.given("no-counts");
  if (!counts && !opt.text("heatmap").empty())
    throw cli::UsageError("--heatmap needs the counting trace that --no-counts skips");
  FrameCost cost;
  if (counts) {
    const Frame counted = trace_frame_counted(view, camera, *traversal, cost, threads);
    if (checksum(counted.hits) != checksum(frame.hits))
      throw std::runtime_error("the counted trace disagrees with the timed one");
  }

  if (!opt.text("out").empty()) {
    if (auto e = write_render(opt.text("out"), frame, leaf_spheres, camera); !e.empty())
      throw cli::UsageError(e);
  }
  if (!opt.text("hierarchy").empty()) {
    if (auto e = write_hierarchy(opt.text("hierarchy"), frame, leaf_spheres, camera, tree.nodes,
                                 levels);
        !e.empty())
      throw cli::UsageError(e);
  }
  if (!opt.text("heatmap").empty()) {
    if (auto e = write_heatmap(opt.text("heatmap"), cost.box_tests, camera.width, camera.height);
        !e.empty())
      throw cli::UsageError(e);
  }

  const double rays = double(frame.hits.size());
  const uint64_t peak = peak_rss_bytes().value_or(0);
  JsonObject json;
  json.add("spheres", n).add("seed", seed).add("width", camera.width).add("height", camera.height);
  json.add("builder", builder->name).add("cutoff", uint64_t{config.cutoff});
  json.add("cutoff_from", opt.given("cutoff") ? "option" : tuned_cutoff() ? "tuned" : "default");
  json.add("traversal", traversal->name).add("slab", traversal->slab).add("threads", threads);
  json.add("build_seconds", build_seconds).add("trace_seconds", trace_seconds);
  json.add("checksum", checksum(frame.hits)).add("hit_pixels", hit_pixels(frame.hits));
  json.add("nodes", 2 * n - 1).add("depth", tree_depth(n));
  const double no_count = std::numeric_limits<double>::quiet_NaN();  // written as null
  json.add("box_tests_per_ray", counts ? double(cost.total.box_tests) / rays : no_count);
  json.add("sphere_tests_per_ray", counts ? double(cost.total.sphere_tests) / rays : no_count);
  json.add("bytes", uint64_t{tree.bytes()});
  json.add("peak_rss_bytes", peak).add("baseline_rss_bytes", baseline_rss);
  json.add("peak_bytes_per_sphere", double(peak - std::min(peak, baseline_rss)) / double(n));
  std::cout << json.str() << "\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const cli::UsageError& e) {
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

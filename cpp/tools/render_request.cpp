#include "render_request.h"

#include <unistd.h>

#include <charconv>
#include <filesystem>
#include <sstream>

#include "bvhlab/bvh/packet/traverse.h"
#include "bvhlab/bvh/wide/traverse.h"
#include "bvhlab/io/json.h"
#include "bvhlab/io/memory.h"
#include "bvhlab/io/tuned.h"

namespace bvhlab::cli {

namespace {

std::string join(const std::vector<std::string_view>& names) {
  std::string out;
  for (std::string_view n : names) out += (out.empty() ? "" : ", ") + std::string(n);
  return out;
}

std::vector<std::string_view> builder_names() {
  std::vector<std::string_view> names;
  for (const BuilderInfo& b : builders()) names.push_back(b.name);
  for (const BvhBuilderInfo& b : bvh_builders()) names.push_back(b.name);
  return names;
}

/* The explicit BVH's traversals: binary, 4x4-ray packets and 8-wide, each of the last two with
   the fastest kernel this CPU has or a named one. */
std::vector<std::string_view> bvh_traversal_names() {
  std::vector<std::string_view> names{"binary", "packet16"};
  for (const PacketTraversal& t : packet_traversals()) names.push_back(t.name);
  names.push_back("wide8");
  for (const WideTraversal& w : wide_traversals()) names.push_back(w.name);
  return names;
}

const std::vector<std::string_view> kEmbreeTraversals{"rtcIntersect1", "rtcIntersect16"};

std::vector<std::string_view> scene_names() {
  std::vector<std::string_view> names;
  for (const SceneFamily& f : scene_families()) names.push_back(f.name);
  return names;
}

/* Throws naming the option when `name` is not among `known`. */
void require_known(const std::string& option, const std::string& name,
                   const std::vector<std::string_view>& known) {
  for (std::string_view k : known)
    if (k == name) return;
  throw UsageError("unknown --" + option + " '" + name + "' (one of " + join(known) + ")");
}

/* Fails now, before any work, if `path`'s directory cannot take a new file. */
void check_writable(const std::string& option, const std::string& path) {
  if (path.empty()) return;
  std::filesystem::path dir = std::filesystem::path(path).parent_path();
  if (dir.empty()) dir = ".";
  if (!std::filesystem::is_directory(dir) || access(dir.c_str(), W_OK) != 0)
    throw UsageError("--" + option + " " + path + ": directory " + dir.string() +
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
      throw UsageError("--levels must be depths from 0 to 63 separated by commas, got '" + text +
                       "'");
    depths.push_back(d);
  }
  return depths;
}

std::string json_names(const std::vector<std::string_view>& names) {
  std::string out = "[";
  for (std::string_view n : names) out += (out.size() > 1 ? ", " : "") + JsonObject::quoted(n);
  return out + "]";
}

/* Peak bytes a sphere while building, by structure: the homework tree's slot and leaf sphere;
   a BVH's input boxes, builder's scratch, nodes (up to two a sphere with leaves of one), ids,
   leaf spheres and 8-wide copy; Embree's scene copy and its own tree, allowed generously. */
uint64_t bytes_per_sphere(const RenderRequest& r) {
  if (r.embree) return 16 + 112;
  if (r.bvh_builder != nullptr)
    return 24 + r.bvh_builder->scratch_bytes_per_prim + 64 + 4 + 16 + 40;
  return kCompleteTreeBytesPerSphere;
}

}  // namespace

Options render_options() {
  Options o;
  o.value("scene", "uniform", "scene family: " + join(scene_names()));
  o.value("spheres", "1000", "number of spheres N");
  o.value("seed", std::to_string(kDefaultSeed), "scene seed (splitmix64)");
  o.value("width", "512", "image width in pixels");
  o.value("height", "512", "image height in pixels");
  o.value("builder", std::string(builders().front().name),
          "tree builder: " + join(builder_names()));
  o.value("leaf-size", std::to_string(BvhConfig{}.max_leaf_size),
          "most spheres a leaf of an explicit BVH holds, 1 to " +
              std::to_string(BvhConfig::kMaxLeafSize));
  o.value("bins", "16", "binned SAH's bins per axis, 8 to 32");
  o.flag("embree", "trace the same scene with Intel Embree instead (one build thread)");
  const auto tuned = tuned_cutoff();
  o.value("cutoff", std::to_string(tuned ? tuned->cutoff : kDefaultCutoff),
          "insertion-sort breakpoint, 1 to 1024" +
              (tuned ? " (tuned: " + tuned->source.string() + ")" : std::string()));
  o.value("traversal", "",
          "traversal: " + join(traversal_names()) + " for the homework's tree (default " +
              std::string(kDefaultTraversal) + "); " + join(bvh_traversal_names()) +
              " for an explicit BVH (default packet16); " + join(kEmbreeTraversals) +
              " with --embree");
  o.value("slab", std::string(kDefaultSlab), "box test: " + join(slab_names()));
  o.value("threads", "1", "threads for the build and the trace (the same image for any count)");
  o.value("out", "", "shaded render to write (.png)");
  o.value("heatmap", "", "heatmap of box tests per pixel to write (.png)");
  o.value("hierarchy", "", "render with the boxes of tree levels drawn over it (.png)");
  o.value("levels", "1,3,5", "the tree depths --hierarchy draws, 0 the root");
  o.flag("no-counts", "skip the second, counting trace (box tests per ray, heatmap)");
  o.flag("list", "print the scenes, builders, traversals and box tests as JSON, and stop");
  o.flag("help", "print this help");
  return o;
}

RenderRequest render_request(const Options& opt) {
  require_known("scene", opt.text("scene"), scene_names());
  require_known("builder", opt.text("builder"), builder_names());
  require_known("slab", opt.text("slab"), slab_names());
  RenderRequest r;
  r.builder_name = opt.text("builder");
  r.builder = find_builder(r.builder_name);
  r.bvh_builder = find_bvh_builder(r.builder_name);
  r.embree = opt.given("embree");
  r.traversal = opt.text("traversal");
  if (r.embree) {
    r.builder = nullptr, r.bvh_builder = nullptr, r.builder_name = "embree";
    if (r.traversal.empty()) r.traversal = kEmbreeTraversals.front();
    require_known("traversal", r.traversal, kEmbreeTraversals);
  } else if (r.bvh_builder != nullptr) {
    if (r.traversal.empty()) r.traversal = "packet16";
    require_known("traversal", r.traversal, bvh_traversal_names());
    const WideTraversal* wide = find_wide_traversal(r.traversal);
    const PacketTraversal* packet = find_packet_traversal(r.traversal);
    if ((wide != nullptr && !wide->supported()) || (packet != nullptr && !packet->supported()))
      throw UsageError("--traversal " + r.traversal + " needs an instruction set this CPU lacks");
  } else {
    if (r.traversal.empty()) r.traversal = kDefaultTraversal;
    require_known("traversal", r.traversal, traversal_names());
  }
  r.slab = opt.text("slab");
  r.bvh_config.max_leaf_size = uint32_t(opt.integer("leaf-size", 1, BvhConfig::kMaxLeafSize));
  r.bvh_config.bins = uint32_t(opt.integer("bins", BvhConfig::kMinBins, BvhConfig::kMaxBins));
  r.scene = find_scene_family(opt.text("scene"));
  r.spheres = opt.integer("spheres", 1, Node::kMaxPrims - 1);
  r.seed = opt.integer("seed", 0, UINT64_MAX);
  r.camera = Camera{int(opt.integer("width", 1, 16384)), int(opt.integer("height", 1, 16384))};
  r.threads = int(opt.integer("threads", 1, 256));
  r.config = BuildConfig{opt.integer("cutoff", 1, kMaxCutoff), r.threads};
  r.cutoff_from = opt.given("cutoff") ? "option" : tuned_cutoff() ? "tuned" : "default";
  r.counts = !opt.given("no-counts") && !r.embree;
  r.out = opt.text("out");
  r.heatmap = opt.text("heatmap");
  r.hierarchy = opt.text("hierarchy");
  r.levels = depth_list(opt.text("levels"));
  if (!r.counts && !r.heatmap.empty())
    throw UsageError("--heatmap needs a counting trace, which --no-counts and --embree lack");
  if (r.builder == nullptr && !r.hierarchy.empty())
    throw UsageError("--hierarchy draws the homework's tree, not " + r.builder_name + "'s");
  check_writable("out", r.out);
  check_writable("heatmap", r.heatmap);
  check_writable("hierarchy", r.hierarchy);
  const uint64_t needed = estimate_render_bytes(r.spheres, bytes_per_sphere(r), r.camera.width,
                                                r.camera.height, r.counts);
  const auto available = available_memory_bytes();
  if (available && needed > *available)
    throw UsageError("--spheres " + std::to_string(r.spheres) + " needs about " +
                     std::to_string(needed >> 20) + " MiB, but only " +
                     std::to_string(*available >> 20) + " MiB are available");
  return r;
}

std::string list_json() {
  return "{\"scenes\": " + json_names(scene_names()) +
         ", \"builders\": " + json_names(builder_names()) +
         ", \"traversals\": " + json_names(traversal_names()) +
         ", \"bvh_traversals\": " + json_names(bvh_traversal_names()) +
         ", \"embree_traversals\": " + json_names(kEmbreeTraversals) +
         ", \"slabs\": " + json_names(slab_names()) + "}";
}

}  // namespace bvhlab::cli

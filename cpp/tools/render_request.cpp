#include "render_request.h"

#include <charconv>
#include <filesystem>
#include <sstream>

#include "accel.h"
#include "bvhlab/io/file_sink.h"
#include "bvhlab/io/image.h"
#include "bvhlab/io/json.h"
#include "bvhlab/io/tuned.h"
#include "bvhlab/pkd/build.h"
#include "bvhlab/trace/registries.h"
#include "bvhlab/trace/traversals.h"
#include "render_help.h"
#include "render_memory.h"

namespace bvhlab::cli {

namespace {

std::vector<std::string_view> builder_names() {
  std::vector<std::string_view> names;
  for (const BuilderInfo& b : builders()) names.push_back(b.name);
  for (const BvhBuilderInfo& b : bvh_builders()) names.push_back(b.name);
  for (const PkdBuilderInfo& b : pkd_builders()) names.push_back(b.name);
  return names;
}

/* The registry's names and aliases of some tree kinds. */
std::vector<std::string_view> names_of(std::initializer_list<TreeKind> kinds) {
  std::vector<std::string_view> names;
  for (TreeKind kind : kinds) {
    for (std::string_view a : traversal_aliases(kind)) names.push_back(a);
    for (std::string_view n : traversal_names(kind)) names.push_back(n);
  }
  return names;
}

/* The explicit BVH's traversals: binary, 4x4-ray packets and 8-wide, each of the last two with
   the fastest kernel this CPU has (the alias) or a named one. */
std::vector<std::string_view> bvh_traversal_names() {
  return names_of({TreeKind::bvh, TreeKind::wide_bvh});
}

constexpr bool kWithEmbree = BVHLAB_WITH_EMBREE;

/* The P-k-d tree's single rays. */
constexpr std::string_view kDefaultPkdTraversal = "pkd";

/* Embree's single rays, the default before its packets were registered. */
constexpr std::string_view kDefaultEmbreeTraversal = "rtcIntersect1";

/* Embree's traversals; none where it was not built. */
const std::vector<std::string_view> kEmbreeTraversals =
    kWithEmbree ? names_of({TreeKind::embree}) : std::vector<std::string_view>{};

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
  throw UsageError("unknown --" + option + " '" + name + "' (one of " + comma_list(known) + ")");
}

/* Fails now, before any work, on an output that could not be written: an extension that is no
   image format, a directory that cannot take the file, two outputs naming one file; and on a
   report that could not be (stdout closed). */
void check_outputs(const RenderRequest& r) {
  const std::vector<OutputRequest> outputs = render_outputs(r);
  for (const OutputRequest& o : outputs)
    if (const std::string problem = image_extension_problem(o.path); !problem.empty())
      throw UsageError(o.label + " " + o.path.string() + ": " + problem);
  try {
    bvhlab::check_outputs(outputs);
  } catch (const OutputError& e) {
    if (e.usage) throw UsageError(e.what());
    throw Failure(ExitCode::io, e.what());
  }
  if (stdout_was_closed()) throw Failure(ExitCode::io, "cannot write the report: stdout is closed");
}

/* The tuned cutoff, if the tuned file is there; a file that is there but wrong is refused. */
std::optional<TunedCutoff> checked_tuned_cutoff() {
  try {
    return tuned_cutoff();
  } catch (const TunedFileError& e) {
    throw Failure(e.unreadable ? ExitCode::io : ExitCode::usage, e.what());
  }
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

/* The registries as the benchmarks' results record them (trace/registries.h). */
std::string registries_json() {
  JsonObject out;
  for (const auto& [key, names] : registry_names()) out.add(key, names);
  return out.str();
}

/* Throws naming the first option given that the tree asked for would ignore. */
void refuse_inapplicable(const Options& opt, const RenderRequest& r) {
  if (r.embree && !kWithEmbree)
    throw UsageError(
        "--embree: this bvhlab-render was built without Embree "
        "(-DBVHLAB_WITH_EMBREE=OFF)");
  const std::string tree = r.embree ? "Embree" : r.builder_name;
  const auto refuse = [&](const std::string& option, const std::string& why) {
    if (opt.given(option)) throw UsageError("--" + option + " does not apply: " + why);
  };
  if (r.embree) refuse("builder", "--embree builds Embree's own tree");
  if (r.builder == nullptr || r.embree)
    refuse("slab", tree + " has its own box test; --slab chooses the homework tree's");
  if ((r.builder == nullptr && r.pkd_builder == nullptr) || r.embree)
    refuse("cutoff",
           "the insertion-sort breakpoint is the homework builders' and the P-k-d "
           "tree's, not " +
               tree + "'s");
  if (r.pkd_builder != nullptr && !r.embree) {
    refuse("heatmap", "it counts box tests, and the P-k-d tree tests none");
    refuse("secondary-heatmap", "it counts box tests, and the P-k-d tree tests none");
  }
  if (r.bvh_builder == nullptr || r.embree)
    refuse("leaf-size", "leaves of several spheres are explicit BVHs', not " + tree + "'s");
  else if (r.bvh_builder->fixed_leaf_size != 0)
    refuse("leaf-size", tree + "'s leaves hold " + std::to_string(r.bvh_builder->fixed_leaf_size) +
                            " sphere each, whatever the option says");
  if (r.builder_name != "sah_binned" || r.embree)
    refuse("bins", "only sah_binned bins, not " + tree);
  if (!opt.given("hierarchy")) refuse("levels", "it chooses what --hierarchy draws");
}

}  // namespace

std::unique_ptr<Options> render_options() {
  auto o = std::make_unique<Options>(
      "bvhlab-render",
      "Builds a tree (the homework's, an explicit BVH, the P-k-d tree, or Embree's) over one "
      "of the seeded scenes, traces one image (and, with --secondary, diffuse rays from its hits), "
      "prints "
      "what it cost as one JSON object and writes the images asked for. Options take their "
      "value as --name VALUE or --name=VALUE.");
  o->value("scene", "uniform", "NAME", "scene family: " + comma_list(scene_names()));
  o->value("spheres", "1000", "N", "number of spheres N");
  o->value("seed", std::to_string(kDefaultSeed), "N", "scene seed (splitmix64)");
  o->value("width", "512", "N", "image width in pixels");
  o->value("height", "512", "N", "image height in pixels");
  o->value("builder", std::string(builders().front().name), "NAME",
           "tree builder: " + comma_list(builder_names()));
  o->value("leaf-size", std::to_string(BvhConfig{}.max_leaf_size), "N",
           "most spheres a leaf of an explicit BVH holds, 1 to " +
               std::to_string(BvhConfig::kMaxLeafSize));
  o->value("bins", std::to_string(BvhConfig{}.bins), "N",
           "binned SAH's bins per axis, " + std::to_string(BvhConfig::kMinBins) + " to " +
               std::to_string(BvhConfig::kMaxBins) + " (sah_binned only)");
  o->flag("embree", kWithEmbree
                        ? "trace the same scene with Intel Embree instead (one build thread)"
                        : "trace with Intel Embree (not available: built without Embree)");
  // Named, not read: help and the version work whatever the tuned file holds.
  o->value("cutoff", "", "N",
           "the insertion-sort breakpoint of the homework builders and the P-k-d tree, 1 to " +
               std::to_string(kMaxCutoff) + " (default: the \"cutoff\" of " +
               tuned_path().string() + " where that file exists, else " +
               std::to_string(kDefaultCutoff) + ")");
  o->value("traversal", "", "NAME",
           "traversal: " + comma_list(traversal_names()) + " for the homework's tree (default " +
               std::string(kDefaultTraversal) + "); " + comma_list(bvh_traversal_names()) +
               " for an explicit BVH (default packet16); " + comma_list(names_of({TreeKind::pkd})) +
               " for the P-k-d tree (default " + std::string(kDefaultPkdTraversal) + "); " +
               comma_list(kEmbreeTraversals) + " with --embree (default " +
               std::string(kDefaultEmbreeTraversal) + ")");
  o->value("slab", std::string(kDefaultSlab), "NAME",
           "the homework's tree's box test: " + comma_list(slab_names()));
  o->value("threads", "1", "N",
           "threads for the build and the trace (the same image for any count)");
  const std::string formats = " (" + image_extensions() + ")";
  o->value("out", "", "PATH", "shaded render to write" + formats);
  o->value("heatmap", "", "PATH", "heatmap of box tests per pixel to write" + formats);
  o->value("hierarchy", "", "PATH", "render with the boxes of tree levels drawn over it" + formats);
  o->value("levels", "1,3,5", "LIST", "the tree depths --hierarchy draws, 0 the root");
  add_secondary_options(*o);
  o->flag("no-counts", "skip the second, counting trace (box tests per ray, heatmap)");
  o->flag("list", "print the scenes, builders, traversals and box tests as JSON, and stop");
  o->flag("version", "print the version and the commit this program was built from, and stop");
  o->footer(std::string(kJsonFieldsHelp) + "\n" + kExitCodesHelp);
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
  r.pkd_builder = find_pkd_builder(r.builder_name);
  r.embree = opt.given("embree");
  r.traversal = opt.text("traversal");
  refuse_inapplicable(opt, r);
  if (r.embree) {
    r.builder = nullptr, r.bvh_builder = nullptr, r.builder_name = "embree";
    if (r.traversal.empty()) r.traversal = kDefaultEmbreeTraversal;
    require_known("traversal", r.traversal, kEmbreeTraversals);
  } else if (r.pkd_builder != nullptr) {
    if (r.traversal.empty()) r.traversal = kDefaultPkdTraversal;
    require_known("traversal", r.traversal, names_of({TreeKind::pkd}));
  } else if (r.bvh_builder != nullptr) {
    if (r.traversal.empty()) r.traversal = "packet16";
    require_known("traversal", r.traversal, bvh_traversal_names());
  } else {
    if (r.traversal.empty()) r.traversal = kDefaultTraversal;
    require_known("traversal", r.traversal, traversal_names());
  }
  r.slab = opt.text("slab");
  // Before any work: a build of minutes must not end in an illegal instruction.
  if (const Traversal* t = find_traversal(r.traversal, r.slab); t != nullptr && !t->supported())
    throw UsageError("--traversal " + r.traversal + " needs an instruction set this CPU lacks");
  r.bvh_config.max_leaf_size = uint32_t(opt.integer("leaf-size", 1, BvhConfig::kMaxLeafSize));
  r.bvh_config.bins = uint32_t(opt.integer("bins", BvhConfig::kMinBins, BvhConfig::kMaxBins));
  r.scene = find_scene_family(opt.text("scene"));
  r.spheres = opt.integer("spheres", 1, Node::kMaxPrims - 1);
  r.seed = opt.integer("seed", 0, UINT64_MAX);
  r.camera = Camera{int(opt.integer("width", 1, 16384)), int(opt.integer("height", 1, 16384))};
  r.threads = int(opt.integer("threads", 1, 256));
  r.bvh_config.threads = r.threads;
  const std::optional<TunedCutoff> tuned = checked_tuned_cutoff();
  r.config.threads = r.threads;
  r.config.cutoff = opt.given("cutoff") ? opt.integer("cutoff", 1, kMaxCutoff)
                    : tuned             ? tuned->cutoff
                                        : kDefaultCutoff;
  r.cutoff_from = opt.given("cutoff") ? "option" : tuned ? "tuned" : "default";
  r.counts = !opt.given("no-counts") && !r.embree;
  r.out = opt.text("out");
  r.heatmap = opt.text("heatmap");
  r.hierarchy = opt.text("hierarchy");
  r.levels = depth_list(opt.text("levels"));
  r.secondary = secondary_request(opt, r.traversal, r.slab, r.counts);
  if (!r.counts && !r.heatmap.empty())
    throw UsageError("--heatmap needs a counting trace, which --no-counts and --embree lack");
  if (r.builder == nullptr && !r.hierarchy.empty())
    throw UsageError("--hierarchy draws the homework's tree, not " + r.builder_name + "'s");
  check_outputs(r);
  check_render_memory(r);
  return r;
}

std::vector<OutputRequest> render_outputs(const RenderRequest& r) {
  std::vector<OutputRequest> outputs;
  for (const auto& [label, path] :
       {std::pair{"--out", &r.out}, std::pair{"--heatmap", &r.heatmap},
        std::pair{"--hierarchy", &r.hierarchy}, std::pair{"--ao", &r.secondary.ao},
        std::pair{"--secondary-heatmap", &r.secondary.heatmap}})
    if (!path->empty()) outputs.push_back({label, *path});
  return outputs;
}

std::string list_json() {
  return "{\"scenes\": " + json_names(scene_names()) +
         ", \"builders\": " + json_names(builder_names()) +
         ", \"traversals\": " + json_names(traversal_names()) +
         ", \"bvh_traversals\": " + json_names(bvh_traversal_names()) +
         ", \"pkd_traversals\": " + json_names(names_of({TreeKind::pkd})) +
         ", \"embree_traversals\": " + json_names(kEmbreeTraversals) +
         ", \"traversal_registry\": " + traversal_registry_json() +
         ", \"secondary_traversals\": " + json_names(secondary_traversal_names()) +
         ", \"slabs\": " + json_names(slab_names()) +
         ", \"max_spheres\": " + std::to_string(Node::kMaxPrims - 1) +
         ", \"registries\": " + registries_json() + "}";
}

}  // namespace bvhlab::cli

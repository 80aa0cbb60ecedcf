#include "secondary_request.h"

#include "bvhlab/trace/traversals.h"

namespace bvhlab::cli {

namespace {

constexpr std::string_view kKinds[] = {"diffuse", "occlusion"};
constexpr int kMaxSpp = 1024;

}  // namespace

void add_secondary_options(Options& o) {
  o.value("secondary", "", "KIND",
          "after the image, trace spp diffuse rays from each hit pixel (cosine-weighted about "
          "the normal, seeded): diffuse (closest hit) or occlusion (any hit)");
  o.value("spp", "4", "N", "diffuse rays a hit pixel, 1 to " + std::to_string(kMaxSpp));
  o.value("secondary-traversal", "", "NAME",
          "the traversal of the diffuse rays, of the image's tree (default: the image's)");
  o.value("ao", "", "PATH",
          "ambient occlusion to write: each pixel's share of unoccluded rays (needs "
          "--secondary occlusion)");
  o.value("secondary-heatmap", "", "PATH",
          "heatmap of box tests per diffuse ray, each pixel's mean, to write (needs a count)");
}

std::vector<std::string_view> secondary_traversal_names() {
  return all_traversal_names();
}

SecondaryRequest secondary_request(const Options& opt, const std::string& image_traversal,
                                   const std::string& slab, bool counts) {
  SecondaryRequest s;
  if (!opt.given("secondary")) {
    for (const std::string option : {"spp", "secondary-traversal", "ao", "secondary-heatmap"})
      if (opt.given(option))
        throw UsageError("--" + option +
                         " does not apply: it sets the diffuse rays of "
                         "--secondary, which is not given");
    return s;
  }
  s.kind = opt.text("secondary");
  if (s.kind != kKinds[0] && s.kind != kKinds[1])
    throw UsageError("unknown --secondary '" + s.kind + "' (one of diffuse, occlusion)");
  const Traversal* found = find_traversal(image_traversal, slab);
  if (found == nullptr) throw UsageError("unknown --traversal '" + image_traversal + "'");
  const Traversal& image = *found;
  s.query = s.kind == "diffuse" ? Query::closest : Query::any;
  s.spp = int(opt.integer("spp", 1, kMaxSpp));
  s.traversal =
      opt.given("secondary-traversal") ? opt.text("secondary-traversal") : std::string(image.name);
  const Traversal* t = find_traversal(s.traversal, image.slab);
  const std::string kind(tree_kind_name(image.tree));
  if (t == nullptr || t->tree != image.tree)
    throw UsageError("--secondary-traversal '" + s.traversal + "' is not a traversal of the " +
                     kind + " tree the image is traced in (one of " +
                     comma_list(traversal_names(image.tree)) + ")");
  if (!t->supported())
    throw UsageError("--secondary-traversal " + s.traversal +
                     " needs an instruction set this CPU lacks");
  if (!t->supports(s.query))
    throw UsageError("--secondary-traversal " + s.traversal + " cannot answer " + s.kind + " rays");
  s.traversal = std::string(t->name);
  s.ao = opt.text("ao");
  if (!s.ao.empty() && s.query != Query::any)
    throw UsageError("--ao draws occlusion rays: it needs --secondary occlusion");
  s.heatmap = opt.text("secondary-heatmap");
  if (!s.heatmap.empty() && !(counts && t->counts()))
    throw UsageError(
        "--secondary-heatmap needs a counting trace, which --no-counts and "
        "--embree lack");
  return s;
}

}  // namespace bvhlab::cli

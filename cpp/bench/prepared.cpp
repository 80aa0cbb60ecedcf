#include "prepared.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <memory>
#include <utility>

#include "args.h"
#include "bvhlab/geom/reference.h"
#include "bvhlab/geom/rng.h"
#include "bvhlab/scene/scene_family.h"
#include "bvhlab/trace/frame_diff.h"
#include "bvhlab/util/parallel.h"
#include "cli/exit_code.h"

namespace bvhlab::bench {

const Scene& scene_of(uint64_t n, std::string_view family) {
  static std::map<std::pair<uint64_t, std::string>, std::unique_ptr<Scene>> scenes;
  auto& slot = scenes[{n, std::string(family)}];
  if (slot) return *slot;
  const SceneFamily* f = find_scene_family(family);
  if (f == nullptr) usage_error("unknown scene family '" + std::string(family) + "'");
  slot = std::make_unique<Scene>(make_scene(*f, n));
  return *slot;
}

void fill_slots(const Scene& scene, std::span<Node> slots, int threads) {
  const std::span<const Sphere> spheres = scene.spheres;
  parallel_for(slots.size(), threads, [&](std::size_t i) {
    slots[i] = {bounds(spheres[i]), uint32_t(i)};
  });
}

Prepared prepare(uint64_t n, std::string_view builder, const BuildConfig& config,
                 std::string_view family) {
  const Scene& scene = scene_of(n, family);
  Prepared p{Scene{{}, scene.seed}, CompleteTree{Buffer<Node>(n)}, {}};
  fill_slots(scene, p.tree.nodes);
  builder_named(builder).build(p.tree.nodes, config);
  p.leaf_spheres = spheres_in_leaf_order(p.tree.nodes, scene.spheres);
  return p;
}

PreparedBvh prepare_bvh(uint64_t n, const BvhBuilderInfo& builder, const BvhConfig& config,
                        std::string_view family) {
  const Scene& scene = scene_of(n, family);
  std::vector<Aabb> boxes(n);
  for (uint64_t i = 0; i < n; ++i) boxes[i] = bounds(scene.spheres[i]);
  PreparedBvh p{builder.build(boxes, config), {}};
  p.leaf_spheres = bvh_leaf_spheres(p.bvh.prim_ids, scene.spheres);
  return p;
}

PkdTree prepare_pkd(uint64_t n, const PkdBuilderInfo& builder, std::string_view family,
                    int threads) {
  return make_pkd_tree(scene_of(n, family).spheres, {builder.split, kDefaultCutoff, threads});
}

const Frame& reference_image(uint64_t n, std::string_view family) {
  static std::map<std::pair<uint64_t, std::string>, Frame> images;
  const std::pair<uint64_t, std::string> key{n, std::string(family)};
  if (const auto it = images.find(key); it != images.end()) return it->second;
  const Prepared p = prepare(n, "homework", {}, family);
  const Camera camera;
  Frame frame = trace_frame(p.view(), camera, traversal_named("recursive"));
  // Spot-check pixels spread over the image against double-precision brute force: a budget of
  // about 3*10^7 sphere tests (a tenth of a second), and never fewer than 16 pixels. The tests
  // compare whole images with brute force; this guards the reference at sizes they cannot reach.
  const std::size_t pixels = frame.hits.size();
  const std::size_t samples = std::clamp<std::size_t>(std::size_t(3e7 / double(n)), 16, pixels);
  const std::span<const Sphere> spheres = scene_of(n, family).spheres;
  SplitMix64 rng(n);
  for (std::size_t s = 0; s < samples; ++s) {
    const std::size_t i =
        std::min(pixels - 1, s * pixels / samples + rng.next() % (pixels / samples));
    const Ray ray = camera.primary_ray(int(i % camera.width), int(i / camera.width));
    const RefHit ref = brute_force_double(spheres, ray);
    const uint32_t got = frame.hits[i].prim;
    if (got != ref.prim && !ill_conditioned(spheres, ray, got, ref.prim)) {
      std::fprintf(stderr,
                   "bvhlab bench: the reference image at N=%llu disagrees with double-precision "
                   "brute force at pixel %zu (sphere %u, brute force %u)\n",
                   (unsigned long long)n, i, got, ref.prim);
      std::exit(int(cli::ExitCode::verification));
    }
  }
  return images[key] = std::move(frame);
}

void require_reference_image(std::string_view variant, uint64_t n, const Frame& frame,
                             std::string_view family) {
  const FrameDiff diff = diff_frames(reference_image(n, family), frame);
  if (diff.same()) return;
  std::fprintf(stderr,
               "bvhlab bench: %.*s gives another image than the reference at N=%llu, scene %.*s "
               "(%s): not timed\n",
               int(variant.size()), variant.data(), (unsigned long long)n, int(family.size()),
               family.data(), diff.summary().c_str());
  std::exit(int(cli::ExitCode::verification));
}

const BuilderInfo& builder_named(std::string_view name) {
  if (const BuilderInfo* b = find_builder(name)) return *b;
  usage_error("unknown builder '" + std::string(name) + "'");
}

const Traversal& traversal_named(std::string_view name, std::string_view slab) {
  if (const Traversal* t = find_traversal(name, slab)) return *t;
  usage_error("unknown traversal '" + std::string(name) + "' with box test '" + std::string(slab) +
              "'");
}

std::vector<std::string> registered_traversals(TreeKind kind) {
  std::vector<std::string> names;
  for (const std::string_view name : traversal_names(kind)) names.emplace_back(name);
  return names;
}

std::vector<const Traversal*> supported_traversals(const std::vector<std::string>& names,
                                                   TreeKind kind) {
  std::vector<const Traversal*> out;
  for (const std::string& name : names) {
    const Traversal& t = traversal_named(name);
    if (t.tree != kind)
      usage_error("traversal '" + name + "' is of the " + std::string(tree_kind_name(t.tree)) +
                  " tree, not the " + std::string(tree_kind_name(kind)));
    if (t.supported()) out.push_back(&t);
  }
  return out;
}

const BvhBuilderInfo& bvh_builder_named(std::string_view name) {
  if (const BvhBuilderInfo* b = find_bvh_builder(name)) return *b;
  usage_error("unknown builder '" + std::string(name) + "'");
}

const PkdBuilderInfo& pkd_builder_named(std::string_view name) {
  if (const PkdBuilderInfo* b = find_pkd_builder(name)) return *b;
  usage_error("unknown P-k-d builder '" + std::string(name) + "'");
}

}  // namespace bvhlab::bench

// A program of another project: through the installed package, builds a BVH over the uniform
// scene and traces the centre pixel's ray, then builds the homework tree, finds the "recursive"
// traversal in the registry (bvhlab::traversals) and traces a row of pixels' rays through it;
// every hit is checked against the double-precision brute force. Exit status 0 if all agree.
#include <cstdio>
#include <span>
#include <vector>

#include "bvhlab/bvh/bvh.h"
#include "bvhlab/bvh/traverse.h"
#include "bvhlab/geom/camera.h"
#include "bvhlab/geom/reference.h"
#include "bvhlab/geom/slab.h"
#include "bvhlab/homework/build.h"
#include "bvhlab/scene/scene.h"
#include "bvhlab/trace/trace.h"

namespace {

using namespace bvhlab;

bool bvh_agrees(const Scene& scene, std::span<const Aabb> boxes, const Ray& ray) {
  const Bvh bvh = build_sah_binned(boxes, BvhConfig{});
  const std::vector<Sphere> leaf_spheres = bvh_leaf_spheres(bvh.prim_ids, scene.spheres);
  NoStats none{};
  const Hit hit = trace_bvh<SlabWilliams, Query::closest>(
      BvhView{bvh.nodes, bvh.prim_ids, leaf_spheres}, ray, none);
  const RefHit expected = brute_force_double(scene.spheres, ray);
  std::printf("bvh: %zu nodes; centre ray hits sphere %u, brute force %u\n", bvh.nodes.size(),
              hit.prim, expected.prim);
  return hit.prim == expected.prim && hit.prim != kNoHit;
}

/* The registry's line by name, over the homework's tree: `rays` rays across the centre row. */
bool registry_agrees(const Scene& scene, std::span<const Aabb> boxes, const Camera& camera,
                     int rays) {
  const Traversal* traversal = find_traversal("recursive");
  if (traversal == nullptr) {
    std::printf("registry: no traversal named recursive\n");
    return false;
  }
  const CompleteTree tree = build_tree(builders()[0], boxes);
  const Buffer<Sphere> leaf_spheres = spheres_in_leaf_order(tree.nodes, scene.spheres);
  const TreeView view = SceneView{tree.nodes, leaf_spheres};
  int agree = 0, hits = 0;
  for (int i = 0; i < rays; ++i) {
    const Ray ray = camera.primary_ray(camera.width * (2 * i + 1) / (2 * rays), camera.height / 2);
    const Hit hit = trace_one(*traversal, view, ray);
    agree += hit.prim == brute_force_double(scene.spheres, ray).prim;
    hits += hit.prim != kNoHit;
  }
  std::printf("registry: %zu traversals; %.*s/%.*s agrees with brute force on %d of %d rays, "
              "%d hits\n",
              traversals().size(), int(traversal->name.size()), traversal->name.data(),
              int(traversal->slab.size()), traversal->slab.data(), agree, rays, hits);
  return agree == rays && hits > 0;
}

}  // namespace

int main() {
  const Scene scene = make_uniform_scene(1000);
  std::vector<Aabb> boxes;
  for (const Sphere& s : scene.spheres) boxes.push_back(bounds(s));
  const Camera camera;
  const Ray centre = camera.primary_ray(camera.width / 2, camera.height / 2);
  const bool bvh_ok = bvh_agrees(scene, boxes, centre);
  const bool registry_ok = registry_agrees(scene, boxes, camera, 16);
  return bvh_ok && registry_ok ? 0 : 1;
}

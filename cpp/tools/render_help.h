#pragma once
// What bvhlab-render's help says of the JSON report it prints.

namespace bvhlab::cli {

/* The JSON report's fields, one line each, for --help. */
inline constexpr const char* kJsonFieldsHelp =
    "Output: one JSON object on stdout, with these fields:\n"
    "  scene, spheres, seed   the scene family, its sphere count N and its seed\n"
    "  width, height          the image in pixels, one primary ray a pixel\n"
    "  builder                the tree's builder, or embree\n"
    "  cutoff                 the insertion-sort breakpoint\n"
    "  cutoff_from            where it came from: option, tuned or default\n"
    "  leaf_size              most spheres a leaf holds (explicit BVHs only)\n"
    "  traversal              the traversal that traced the image\n"
    "  slab                   the box test it used (embree for Embree)\n"
    "  threads                threads for the build and the trace\n"
    "  build_seconds          from the scene's definition to a tree ready to trace\n"
    "  trace_seconds          tracing the image (the timed, not the counting, trace)\n"
    "  checksum               sum over the pixels of the hit sphere's index + 1\n"
    "  hit_pixels             pixels whose ray hits a sphere\n"
    "  nodes                  the tree's nodes (null for Embree)\n"
    "  depth                  the tree's depth, root 0 (null where not known)\n"
    "  box_tests_per_ray      box tests a ray, counted (null if not counted)\n"
    "  sphere_tests_per_ray   sphere tests a ray, counted (likewise)\n"
    "  bytes                  the tree's size in bytes (null for Embree)\n"
    "  secondary, spp         --secondary's kind, its rays a hit pixel (null: none)\n"
    "  secondary_traversal    the traversal that traced them\n"
    "  secondary_rays         diffuse rays traced: spp a pixel whose ray hit\n"
    "  secondary_seconds      tracing them alone (made before the clock starts)\n"
    "  secondary_hits         rays that hit (diffuse) or are occluded (occlusion)\n"
    "  secondary_checksum     sum of the hit sphere's index + 1 (null: occlusion)\n"
    "  secondary_box_tests_per_ray  box tests a diffuse ray (null if not counted)\n"
    "  peak_rss_bytes         the process's peak resident memory\n"
    "  baseline_rss_bytes     its resident memory at the start, before any work\n"
    "  peak_bytes_per_sphere  (peak_rss_bytes - baseline_rss_bytes) / spheres\n"
    "  commit                 the git commit this program was built from\n";

}  // namespace bvhlab::cli

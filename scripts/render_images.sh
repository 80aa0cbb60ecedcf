#!/usr/bin/env bash
# The report's images, made by bvhlab's own tool: renders at a few N, the homework's "images of
# the hierarchy", heatmaps of box tests per pixel for the homework tree and its variant, and,
# from diffuse secondary rays, ambient occlusion (16 rays a hit pixel) of the uniform and the
# ground scenes and the box tests per diffuse ray.
#   scripts/render_images.sh RENDER_TOOL OUT_DIR
set -euo pipefail
render=$1 out=$2
mkdir -p "$out"
echo "images: rendering into $out/"
for n in 100 10000 1000000; do
  "$render" --spheres "$n" --out "$out/render-$n.png" > /dev/null
done
for n in 1000 100000; do
  "$render" --spheres "$n" --hierarchy "$out/hierarchy-$n.png" --levels 1,3,6 --no-counts > /dev/null
done
for b in homework longest_axis; do
  "$render" --spheres 100000 --builder "$b" --heatmap "$out/heatmap-$b-100000.png" > /dev/null
done
for scene in uniform ground; do
  "$render" --spheres 1000000 --scene "$scene" --builder sah_binned --traversal wide8 \
    --secondary occlusion --spp 16 --ao "$out/ao-$scene-1000000.png" --no-counts > /dev/null
done
"$render" --spheres 1000000 --builder sah_binned --traversal wide8 --secondary diffuse --spp 4 \
  --secondary-heatmap "$out/secondary-heatmap-uniform-1000000.png" > /dev/null

#!/usr/bin/env bash
# The report's images, made by bvhlab's own tool: renders at a few N, the homework's "images of
# the hierarchy", and heatmaps of box tests per pixel for the homework tree and its variant.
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

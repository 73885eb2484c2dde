#!/usr/bin/env bash
# Regenerates the README's images in docs/images/ with the phong binary given (make docs).
# Soft back end throughout, so that the images are the same on every machine.
#   scripts/docs-images.sh build/release/phong
set -euo pipefail
phong="${1:?usage: scripts/docs-images.sh PATH/TO/phong}"
out=docs/images
mkdir -p "$out"
view=(--backend soft --eye 20,18,20)

"$phong" render --backend soft -o "$out/teapot.png"
# A coarse sphere and a tight highlight: what per-vertex lighting loses is plain to see.
for mode in none vertex fragment; do
  "$phong" render builtin:sphere:8 --shininess 40 "${view[@]}" --size 400x300 --shading "$mode" -o "$out/shading-$mode.png"
done
for what in lighting shading; do
  "$phong" compare "${view[@]}" --size 320x240 --what "$what" -o "$out/compare-$what.png"
done
"$phong" compare "${view[@]}" --size 320x240 --what specular --shininess 20 -o "$out/compare-specular.png"
"$phong" compare "${view[@]}" --size 320x240 --what msaa -o "$out/compare-msaa.png"
"$phong" compare --backend soft --scene examples/teapot-on-plane.json --size 320x240 --what shadows \
  -o "$out/compare-shadows.png"
"$phong" render "${view[@]}" --size 320x240 --aov diffuse,specular,ambient,normal,view,reflect,ndotl,rdotv,depth,uv \
  -o "$out/aov.png"
"$phong" probe --eye 20,18,20 --size 320x240 --pixel 170,120 > docs/probe-example.txt # always soft's rules
"$phong" turntable "${view[@]}" --size 200x150 --frames 72 --fps 12 -o "$out/turntable.gif"
echo "phong: wrote the images in $out/ and docs/probe-example.txt"

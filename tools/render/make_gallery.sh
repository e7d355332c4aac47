#!/usr/bin/env bash
# Regenerates the pictures of docs/gallery.md (docs/img/gallery/) with
# build/eigenhand: the shipped hands at rest, grasps of the shipped pools, a
# contact sheet, simulated grasps of the shipped hands on shipped objects and
# one closing as an animation. Deterministic: the same build gives the same
# files. Needs rsvg-convert (librsvg2-bin) and ImageMagick's convert.
#
#     tools/render/make_gallery.sh [BUILD_DIR]      (from the top of the repository)
set -euo pipefail
build=${1:-build}
eh="$build/eigenhand"
out=docs/img/gallery
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for tool in rsvg-convert convert; do
  command -v "$tool" >/dev/null || { echo "make_gallery: $tool not found (install librsvg2-bin and imagemagick)" >&2; exit 1; }
done
mkdir -p "$out"

# A picture as PNG only: render to the scratch folder, keep the PNG.
png() {
  local name=$1
  shift
  "$eh" render "$@" -o "$work/$name.svg" --png
  cp "$work/$name.png" "$out/$name.png"
}

for design in gripper2f sdm4f barrett3f human20; do
  png "rest-$design" --design "designs/$design" --rest
done

png gripper2f-pinch --pool pools/gripper2f-basics.yaml --grasp pinch-cyl-r025
png gripper2f-unbalanced --pool pools/gripper2f-basics.yaml --grasp unbalanced-offset
png gripper2f-wrap --pool pools/gripper2f-basics.yaml --grasp envelop-box-w081-h029
png gripper2f-basics-sheet --pool pools/gripper2f-basics.yaml --view front --threads 2
png household-2f-sheet --pool pools/household-2f.yaml --view front --columns 10 --threads 2

# Simulated grasps: candidate 0 of 20 starts of each hand on a shipped object.
simulated() {
  local name=$1 design=$2 object=$3
  "$eh" simulate --design "designs/$design" --object "pools/objects/$object.obj" --candidate 0 -n 20 -q \
    --json "$work/$name.json" --trace "$work/$name.csv"
  png "$name" --design "designs/$design" --simulate-json "$work/$name.json"
}
simulated sdm4f-cylinder sdm4f cylinder
simulated sdm4f-mug sdm4f mug
simulated barrett3f-mug barrett3f mug
simulated human20-glass human20 glass

# The SDM hand closing on the cylinder, 12 frames.
"$eh" render --design designs/sdm4f --simulate-json "$work/sdm4f-cylinder.json" --trace "$work/sdm4f-cylinder.csv" \
  --frames 12 -o "$work/sdm4f-closing.svg"
cp "$work/sdm4f-closing.gif" "$out/sdm4f-closing.gif"
echo "make_gallery: $(ls "$out" | wc -l) files in $out"

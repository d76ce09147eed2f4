#!/usr/bin/env bash
# Regenerates the samples in this folder from the scenes hairdig synthesises (what is generated
# stays generated): bash resources/samples/generate.sh build/hairdig
#   demo_photo_strokes.json  five guide strokes traced from the truth of `hairdig demo`'s photo
#                            (photo.png, 1024 px, wavy preset, seed 1)
#   demo_braid_lines.json    the three scale lines (width, period, thickness) of the braid scan
#                            `hairdig synth braid` makes (the braid of `hairdig demo`, seed 1)
set -euo pipefail
hairdig=$(realpath "$1")
here=$(cd "$(dirname "$0")" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cd "$tmp"
"$hairdig" demo --cases none --out demo >/dev/null
# The strokes do not depend on the database: a two-style one keeps this quick.
mkdir styles
"$hairdig" synth hairstyle --preset wavy --strands 300 --seed 7 --out styles/wavy.hair >/dev/null
"$hairdig" synth hairstyle --preset straight-short --strands 300 --seed 8 --out styles/short.hair >/dev/null
"$hairdig" database --from styles --out db.hdb --regrow 300 --stored 300 --voxel 8 >/dev/null
"$hairdig" single-view --photo demo/photo.png --camera demo/photo_camera.json --truth demo/truth.hair \
  --trace-strokes 5 --db db.hdb --strands 300 --no-shapes --out sv >/dev/null 2>&1
cp sv/strokes.json "$here/demo_photo_strokes.json"
"$hairdig" synth braid --out braid >/dev/null
cp braid/lines.json "$here/demo_braid_lines.json"
echo "wrote $here/demo_photo_strokes.json and $here/demo_braid_lines.json"

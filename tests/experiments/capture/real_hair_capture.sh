#!/usr/bin/env bash
# Capture on real, artist-made hair (../shared/data/realhair: the TressFX ponytail, MIT, and
# Sintel's hair, CC BY 3.0 Blender Foundation): each guide-level groom is densified with
# `hairdig densify` on its own head, scanned with `synth scan`, captured with and without --head,
# and scored against the densified truth; the scalp-growth baseline beside it. Prints one table.
# Usage: real_hair_capture.sh HAIRDIG_BINARY [REALHAIR_DIR] [WORK_DIR]
# Env: STRANDS_SINTEL (10000), STRANDS_TRESSFX (20000), CAPTURE_ARGS (extra capture flags).
set -euo pipefail
hd=${1:?usage: real_hair_capture.sh HAIRDIG_BINARY [REALHAIR_DIR] [WORK_DIR]}
src=${2:-$(dirname "$0")/../../../../shared/data/realhair}
work=${3:-$(mktemp -d)}
mkdir -p "$work"
score() {  # pred truth visible head scalp -> "P@3 Rvis@3 F1@3 rooted"
  "$hd" eval --pred "$1" --truth "$2" --visible "$3" --head "$4" --scalp "$5" 2>/dev/null |
    python3 -c 'import json,sys; d=json.load(sys.stdin); t=[x for x in d["thresholds"] if x["distance_mm"]==3][0]
print("%.3f %.3f %.3f %.3f" % (t["precision"], t["recall_visible"], t["f1"], d["rooted_fraction"]))'
}
printf "%-18s %-24s %6s %6s %6s %7s\n" hair method P@3 Rvis@3 F1@3 rooted
for name in sintel tressfx_ponytail; do
  guides="$src/$name.data" head="$src/${name}_head.obj"
  strands=$([ "$name" = sintel ] && echo "${STRANDS_SINTEL:-10000}" || echo "${STRANDS_TRESSFX:-20000}")
  d="$work/$name" && mkdir -p "$d"
  "$hd" densify --in "$guides" --out "$d/truth.hair" --strands "$strands" --points 32 --head "$head" 2>/dev/null
  scalp="$d/truth.scalp.txt"
  "$hd" synth scan --hairstyle "$d/truth.hair" --head "$head" --scalp "$scalp" --out "$d/scan.ply" --visible-out "$d/visible.ply" 2>/dev/null
  # shellcheck disable=SC2086
  "$hd" capture --cloud "$d/scan.ply" --head "$head" --scalp "$scalp" --strands "$strands" --out "$d/capture_head.hair" \
    --baseline-out "$d/baseline.hair" ${CAPTURE_ARGS:-} 2>/dev/null
  # shellcheck disable=SC2086
  "$hd" capture --cloud "$d/scan.ply" --strands "$strands" --out "$d/capture_fitted.hair" ${CAPTURE_ARGS:-} 2>"$d/capture_fitted.log" || true
  for m in capture_head baseline capture_fitted; do
    [ -f "$d/$m.hair" ] || { printf "%-18s %-24s failed (see %s)\n" "$name" "$m" "$d/capture_fitted.log"; continue; }
    printf "%-18s %-24s %s\n" "$name" "$m" "$(score "$d/$m.hair" "$d/truth.hair" "$d/visible.ply" "$head" "$scalp")"
  done
done

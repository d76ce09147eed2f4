#!/usr/bin/env bash
# The layering rule of the design card, checked on the sources: no chapter library
# (algorithms/braid, capture, singleview, volume, polystrip) includes a header of another chapter
# or of the ground-truth generators (algorithms/synth); the shared libraries include no chapter
# (algorithms/common: only itself; algorithms/scene: itself and common; algorithms/database, the
# built-in single-view database synthesised by the generators: itself, singleview, synth, scene
# and common). Chapters share code only through common/ and scene/; only algorithms/pipeline/
# (the orchestration layer), gui/ and tests/ may include several chapters.
# Usage: check_layers.sh SOURCE_DIR      exit 0 when the rule holds, 1 listing every violation
#        check_layers.sh --self-test     checks that a violating tree is caught
set -euo pipefail

# Known exceptions (listed file by file, one target): none today.
exceptions=()

check_tree() {
  local root="$1"
  # One grep over the algorithms folders, one awk for the rule: file, line and the included folder.
  (cd "$root" && grep -rnE '^[[:space:]]*#[[:space:]]*include[[:space:]]*[<"]algorithms/[a-z_]+/' \
       algorithms --include='*.h' --include='*.cpp' --include='*.hpp' || true) |
    awk -v exceptions="$(printf '%s\n' "${exceptions[@]}")" '
      BEGIN {
        n = split("braid capture singleview volume polystrip", ch, " ")
        for (i = 1; i <= n; ++i) allowed[ch[i]] = ch[i] " common scene"
        allowed["common"] = "common"
        allowed["scene"] = "scene common"
        allowed["database"] = "database singleview synth scene common"
        m = split(exceptions, ex, "\n")
        for (i = 1; i <= m; ++i) if (ex[i] != "") excused[ex[i]] = 1
        bad = 0
      }
      {
        file = $0; sub(/:.*/, "", file)
        split(file, parts, "/"); dir = parts[2]
        if (!(dir in allowed)) next
        target = $0; sub(/.*include[[:space:]]*[<"]algorithms\//, "", target); sub(/\/.*/, "", target)
        if ((" " allowed[dir] " ") ~ (" " target " ")) next
        if ((file " " target) in excused) next
        printf "layering: %s includes algorithms/%s/ (algorithms/%s may include only: %s)\n", file, target, dir, allowed[dir] > "/dev/stderr"
        bad = 1
      }
      END { exit bad }'
}

if [ "${1:-}" = "--self-test" ]; then
  tmp="$(mktemp -d)"
  trap 'rm -rf "$tmp"' EXIT
  mkdir -p "$tmp/algorithms/capture" "$tmp/algorithms/common"
  printf '#include "algorithms/common/KdTree.h"\n' >"$tmp/algorithms/capture/Fine.h"
  check_tree "$tmp" 2>/dev/null || { echo "self-test: a tree that keeps the rule was rejected" >&2; exit 1; }
  printf '#include "algorithms/singleview/OrientationMap2D.h"\n' >"$tmp/algorithms/capture/Bad.cpp"
  if check_tree "$tmp" 2>/dev/null; then echo "self-test: capture -> singleview was not caught" >&2; exit 1; fi
  rm "$tmp/algorithms/capture/Bad.cpp"
  printf '#  include <algorithms/capture/StrandIcp.h>\n' >"$tmp/algorithms/common/Bad.h"
  if check_tree "$tmp" 2>/dev/null; then echo "self-test: common -> capture was not caught" >&2; exit 1; fi
  echo "self-test: violations are caught"
  exit 0
fi

root="${1:-$(dirname "$0")/..}"
if check_tree "$root"; then
  echo "layering: every chapter includes only itself, common/ and scene/"
else
  exit 1
fi

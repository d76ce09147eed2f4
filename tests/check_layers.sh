#!/usr/bin/env bash
# The layering rule of the design card, checked on the sources: no chapter library
# (algorithms/braid, capture, singleview, volume, polystrip) includes a header of another chapter
# or of the ground-truth generators (algorithms/synth); the shared libraries include no chapter
# (algorithms/common: only itself; algorithms/scene: itself and common). Chapters share code only
# through common/ and scene/; only algorithms/pipeline/ (the orchestration layer), gui/ and tests/
# may include several chapters.
# Usage: check_layers.sh SOURCE_DIR      exit 0 when the rule holds, 1 listing every violation
#        check_layers.sh --self-test     checks that a violating tree is caught
set -euo pipefail

# Known exception (one file, one target): the default hairstyle database of chapter 5 is
# synthesised from synth's presets; it leaves singleview/ when the default database recipe does.
exceptions=("algorithms/singleview/HairstyleDatabase.h synth")

check_tree() {
  local root="$1" status=0
  check_dir() {  # check_dir DIR ALLOWED...
    local dir="$1"; shift
    local allowed=" $* "
    [ -d "$root/algorithms/$dir" ] || return 0
    while IFS= read -r line; do
      local file="${line%%:*}" target
      target="$(sed -n 's/.*#[[:space:]]*include[[:space:]]*[<"]algorithms\/\([a-z_]*\)\/.*/\1/p' <<<"$line")"
      [ -n "$target" ] || continue
      [[ "$allowed" == *" $target "* ]] && continue
      local excused=0
      for e in "${exceptions[@]}"; do [ "$e" = "$file $target" ] && excused=1; done
      [ $excused -eq 1 ] && continue
      echo "layering: $file includes algorithms/$target/ (algorithms/$dir may include only:$allowed)" >&2
      status=1
    done < <(cd "$root" && grep -rnE '^[[:space:]]*#[[:space:]]*include[[:space:]]*[<"]algorithms/' \
                 "algorithms/$dir" --include='*.h' --include='*.cpp' --include='*.hpp' || true)
  }
  for c in braid capture singleview volume polystrip; do check_dir "$c" "$c" common scene; done
  check_dir common common
  check_dir scene scene common
  return $status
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

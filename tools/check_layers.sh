#!/usr/bin/env bash
# The module map, enforced (docs/architecture.md): what each folder's code may
# include. Usage: tools/check_layers.sh [ROOT] checks the tree at ROOT (the
# repository by default); tools/check_layers.sh --self-test checks that a
# tree with forbidden includes is refused.
set -uo pipefail

# Wings of sim/, lowest first: a wing includes its own files and lower wings.
wings=(scenario:0 core:0 mesh:1 elastic:2 contact:3 dynamics:4 analysis:5 protocol:6 io:7)
rank_of() {
  local w
  for w in "${wings[@]}"; do [ "${w%%:*}" = "$1" ] && { echo "${w##*:}"; return; }; done
  echo -1
}

check_tree() {
  local root=$1 bad=0 file line target wing twing
  while IFS= read -r file; do
    local rel=${file#"$root"/} top=${file#"$root"/}
    top=${top%%/*}
    while IFS= read -r line; do
      target=$(sed -E 's/^[[:space:]]*#[[:space:]]*include[[:space:]]*[<"]([^">]+)[">].*/\1/' <<<"$line")
      case "$top:$target" in
        sim:render/* | sim:app/* | common:sim/* | common:render/* | common:app/* | render:app/* | render:sim/*)
          echo "layering: $rel includes $target ($top may not include ${target%%/*})"; bad=1 ;;
        sim:GL/* | sim:GLFW/* | sim:imgui* | sim:*osmesa* | common:GL/* | common:GLFW/* | common:imgui* | render:GLFW/* | render:imgui*)
          echo "layering: $rel includes $target (no window or GL headers in $top)"; bad=1 ;;
      esac
      if [ "$top" = sim ] && [[ $target == sim/*/* ]]; then
        wing=${rel#sim/}
        wing=${wing%%/*}
        twing=${target#sim/}
        twing=${twing%%/*}
        if [ "$wing" != "$twing" ]; then
          local r1 r2
          r1=$(rank_of "$wing")
          r2=$(rank_of "$twing")
          if [ "$r1" -lt 0 ] || [ "$r2" -lt 0 ] || [ "$r2" -ge "$r1" ]; then
            echo "layering: $rel includes $target (sim/$wing may include only lower wings)"; bad=1
          fi
        fi
      fi
      if [ "$top" = sim ] && [[ $target == sim/* ]] && [[ $target != sim/*/* ]]; then
        echo "layering: $rel includes $target (sim's headers live in its wings)"; bad=1
      fi
    done < <(grep -E '^[[:space:]]*#[[:space:]]*include' "$file")
  done < <(find "$root/sim" "$root/common" "$root/render" -name '*.h' -o -name '*.cpp' 2>/dev/null)
  return $bad
}

if [ "${1:-}" = --self-test ]; then
  tmp=$(mktemp -d)
  trap 'rm -rf "$tmp"' EXIT
  mkdir -p "$tmp/sim/core" "$tmp/sim/dynamics" "$tmp/render" "$tmp/common"
  echo '#include "sim/core/random.h"' > "$tmp/sim/dynamics/ok.h"
  check_tree "$tmp" > /dev/null || { echo "self-test: a lawful tree was refused"; exit 1; }
  fails=0
  for bad in 'sim/core/x.h:#include "sim/dynamics/simulation.h"' 'sim/core/x.h:#include "render/colormap.h"' \
             'sim/core/x.h:#include <GLFW/glfw3.h>' 'render/x.h:#include "app/main.h"' \
             'common/x.h:#include "sim/core/random.h"' 'sim/core/x.h:#include "sim/random.h"'; do
    rm -f "$tmp"/sim/core/x.h "$tmp"/render/x.h "$tmp"/common/x.h
    echo "${bad#*:}" > "$tmp/${bad%%:*}"
    if check_tree "$tmp" > /dev/null; then echo "self-test: not refused: ${bad%%:*} with ${bad#*:}"; fails=1; fi
  done
  [ $fails = 0 ] && echo "layering self-test: 6 forbidden includes refused"
  exit $fails
fi

root=${1:-$(cd "$(dirname "$0")/.." && pwd)}
if check_tree "$root"; then
  echo "layering: sim, common and render include only what the module map allows"
else
  exit 1
fi

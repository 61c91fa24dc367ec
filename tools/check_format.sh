#!/usr/bin/env bash
# Fails when a tracked C++ file differs from the layout .clang-format sets.
set -euo pipefail
cd "$(dirname "$0")/.."
if ! command -v clang-format >/dev/null; then
  echo "clang-format is missing: ./setup.sh test installs it (package clang-format)"
  exit 1
fi
if git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
  mapfile -t files < <(git ls-files '*.h' '*.cpp')
else
  mapfile -t files < <(find app common render sim tests -name '*.h' -o -name '*.cpp')
fi
clang-format --dry-run --Werror "${files[@]}"
echo "format: ${#files[@]} C++ files match .clang-format"

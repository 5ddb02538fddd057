#!/usr/bin/env bash
# Applies the project's .clang-format (VTK's style, 100 columns) to every tracked C++ file, or with
# --check lists the files that differ from it and exits 1 if any does.
#   scripts/format.sh [--check]
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
cd "$here"
formatter=$(command -v clang-format-14 || command -v clang-format || true)
if [[ -z "$formatter" ]]; then
  echo "format.sh: clang-format not found (Debian: apt-get install clang-format-14)" >&2
  exit 2
fi
if git rev-parse --git-dir >/dev/null 2>&1; then
  mapfile -t files < <(git ls-files '*.h' '*.cxx' '*.h.in' '*.cxx.in')
else # a source tree without git (an archive): the project's own folders
  mapfile -t files < <(find Apps Examples Modules Testing bench -type f \( -name '*.h' -o \
    -name '*.cxx' -o -name '*.h.in' -o -name '*.cxx.in' \) | sort)
fi
if [[ ${#files[@]} -eq 0 ]]; then
  echo "format.sh: no C++ files found" >&2
  exit 2
fi
if [[ "${1:-}" == --check ]]; then
  bad=0
  for f in "${files[@]}"; do
    if ! "$formatter" --style=file "$f" | cmp -s - "$f"; then
      echo "not formatted: $f"
      bad=1
    fi
  done
  exit $bad
fi
"$formatter" --style=file -i "${files[@]}"

#!/usr/bin/env bash
# Regenerates baseline images from fresh renders, for the image tests named on the command line
# (e.g. TestMedVisComposite), or for every image test that owns its baseline when none is named.
# vtkTesting writes the rendered image only when a comparison fails, so each baseline is moved
# aside while its test runs. Look at every image before committing it: a baseline is a claim
# that the picture is right.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=${MEDVIS_BUILD_DIR:-$here/build}
baselines="$here/Testing/Baseline"
cd "$build"
if [ $# -eq 0 ]; then
  set -- $(ctest -N | sed -n 's/.*MedVis\.Image\.\(TestMedVis[A-Za-z]*\)$/\1/p' | grep -v Fails)
fi
for name in "$@"; do
  if [ ! -f "$baselines/$name.png" ]; then
    echo "skipping $name: it has no baseline of its own (it borrows another test's)" >&2
    continue
  fi
  aside=$(mktemp)
  mv "$baselines/$name.png" "$aside"
  rm -f "$build/Testing/Temporary/$name.png"
  env -u DISPLAY ctest -R "^MedVis\.Image\.$name\$" >/dev/null 2>&1 || true
  if [ -f "$build/Testing/Temporary/$name.png" ]; then
    cp "$build/Testing/Temporary/$name.png" "$baselines/$name.png"
    rm -f "$aside"
    echo "updated Testing/Baseline/$name.png"
  else
    mv "$aside" "$baselines/$name.png"
    echo "no fresh image for $name: baseline kept" >&2
  fi
done

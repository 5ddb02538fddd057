#!/usr/bin/env bash
# Builds the medvis wheel for pip's vtk==9.5.0 (issue 18; pyproject.toml, README "pip") into
# build-vtk95/dist (or $MEDVIS_WHEEL_DIST), and prints the wheel's path on its last line.
#   1. scripts/vtk95-sdk.sh: the stand-in VTK 9.5.0 SDK, DCMTK built static with the wheel's
#      libstdc++ ABI, and the pinned wheels of requirements/ (network the first time only);
#   2. a build venv (build-vtk95/wheel-venv) with the pinned build backend of
#      requirements/wheel-build.txt, installed from those wheels (--no-index);
#   3. `pip wheel --no-build-isolation --no-deps .` in it: scikit-build-core configures this tree
#      with MEDVIS_WHEEL=ON against the SDK (VTK_DIR, DCMTK_DIR) in build-wheel/<tag> (kept, so a
#      second run rebuilds only what changed). No network in steps 2 and 3.
# Usage: scripts/build-wheel.sh   (MEDVIS_JOBS: parallel jobs, default 2)
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
sdk=${MEDVIS_VTK95_SDK:-$here/build-vtk95/sdk}
dist=${MEDVIS_WHEEL_DIST:-$here/build-vtk95/dist}
venv=${MEDVIS_WHEEL_VENV:-$here/build-vtk95/wheel-venv}
python=${MEDVIS_PYTHON_EXECUTABLE:-/usr/bin/python3}
"$here/scripts/vtk95-sdk.sh" "$sdk" >&2
# shellcheck source=/dev/null
. "$sdk/sdk.env"
if [ ! -x "$venv/bin/python" ] || ! cmp -s "$here/requirements/wheel-build.txt" "$venv/.pins"; then
  echo "build-wheel: build venv $venv (requirements/wheel-build.txt)" >&2
  rm -rf "$venv"
  "$python" -m venv "$venv"
  "$venv/bin/python" -m pip install -q --no-index --only-binary=:all: \
    --find-links "$sdk/wheels" -r "$here/requirements/wheel-build.txt" >&2
  cp "$here/requirements/wheel-build.txt" "$venv/.pins"
fi
mkdir -p "$dist"
rm -f "$dist"/medvis-*.whl
launcher=()
command -v ccache >/dev/null &&
  launcher=(--config-settings=cmake.define.CMAKE_CXX_COMPILER_LAUNCHER=ccache --config-settings=cmake.define.CMAKE_C_COMPILER_LAUNCHER=ccache)
echo "build-wheel: pip wheel (VTK_DIR=$VTK_DIR)" >&2
# (PIP_NO_INDEX: with --no-deps and no isolation pip needs no index; this makes sure of it.)
(cd "$here" && PIP_NO_INDEX=1 CMAKE_BUILD_PARALLEL_LEVEL=${MEDVIS_JOBS:-2} \
  "$venv/bin/python" -m pip wheel -q --no-build-isolation --no-deps -w "$dist" \
  --config-settings=cmake.define.VTK_DIR="$VTK_DIR" --config-settings=cmake.define.DCMTK_DIR="$DCMTK_DIR" \
  --config-settings=cmake.define.Python3_EXECUTABLE="$venv/bin/python" "${launcher[@]}" . >&2)
wheel=$(ls "$dist"/medvis-*.whl)
echo "$wheel"

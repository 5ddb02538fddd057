#!/usr/bin/env bash
# scripts/test.sh --vtk 9.5: the suite built against pip's VTK 9.5.0 (issue 18) in its own folder,
# build-vtk95/build or $MEDVIS_VTK95_BUILD_DIR, beside the Debian VTK 9.1 build (the default).
# scripts/vtk95-sdk.sh first assembles the stand-in SDK in build-vtk95/sdk (cached: downloads
# and DCMTK are built once). Then VolumeRaycast, Presets, DICOMSeries, VolumeIO, RenderingEGL,
# the Python package, the applications and examples are built with -D_GLIBCXX_USE_CXX11_ABI=0 (the
# wheel's libstdc++ ABI) and ctest runs, with DISPLAY unset, every test that applies to 9.5
# against the 9.1 baselines. docs/TESTING.md lists the tests that do not apply and why.
# scripts/build-wheel.sh builds the medvis wheel first (build-vtk95/dist): MedVis.Wheel.* install
# it with pip's vtk==9.5.0 into a fresh venv and render the CT through it (EGL, OSMesa).
#   CMAKE_BUILD_PARALLEL_LEVEL, CTEST_PARALLEL_LEVEL  jobs (default: nproc). Other arguments go
#   to ctest (e.g. -R Raycast).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=${MEDVIS_VTK95_BUILD_DIR:-$here/build-vtk95/build}
sdk=${MEDVIS_VTK95_SDK:-$here/build-vtk95/sdk}
start=$(date +%s)
"$here/scripts/install-deps.sh"
"$here/scripts/vtk95-sdk.sh" "$sdk"
sdk_done=$(date +%s)
echo "VTK 9.5 leg: SDK ready after $((sdk_done - start)) s"
dist=${MEDVIS_WHEEL_DIST:-$here/build-vtk95/dist}
MEDVIS_VTK95_SDK=$sdk MEDVIS_WHEEL_DIST=$dist MEDVIS_JOBS=${CMAKE_BUILD_PARALLEL_LEVEL:-$(nproc)} \
  "$here/scripts/build-wheel.sh" >/dev/null
wheel_done=$(date +%s)
echo "VTK 9.5 leg: wheel built after $((wheel_done - start)) s"
# shellcheck source=/dev/null
. "$sdk/sdk.env"
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
# The Qt viewer and the ParaView plugin are Debian-only (no Qt in the wheel; ParaView has its own
# VTK 9.2).
cmake -S "$here" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DPython3_EXECUTABLE=/usr/bin/python3 "${launcher[@]}" \
  -DVTK_DIR="$VTK_DIR" -DDCMTK_DIR="$DCMTK_DIR" -DMEDVIS_BUILD_VIEWER=OFF \
  -DCMAKE_CXX_FLAGS="-D_GLIBCXX_USE_CXX11_ABI=0" \
  "-DMEDVIS_WHEEL_FIND_LINKS=$dist;$sdk/wheels" -DMEDVIS_VTK_PYTHON_SITE="$MEDVIS_VTK95_SITE" \
  >"$build.configure.log" ||
  { cat "$build.configure.log"; exit 1; }
cmake --build "$build" --parallel "${CMAKE_BUILD_PARALLEL_LEVEL:-$(nproc)}"
built=$(date +%s)
echo "VTK 9.5 leg: modules built after $((built - start)) s"
# The Python tests put only our package's folder on PYTHONPATH and run /usr/bin/python3, which
# would then import Debian's VTK 9.1: the wheel's vtkmodules go into that folder beside medvis.
# MedVis.Web.Browser runs the web venv (build-web-venv: Debian's Python, --system-site-packages)
# with the same PYTHONPATH, which comes before the system site packages, so its processes load
# the wheel's VTK too; its test_vtk_in_process.py checks that (version, one libvtk* folder).
pysite=$build/lib/python3/dist-packages
ln -sfn "$MEDVIS_VTK95_SITE/vtkmodules" "$pysite/vtkmodules"
ln -sf "$MEDVIS_VTK95_SITE/vtk.py" "$pysite/vtk.py"
cd "$build"
status=0
# pip's VTK 9.5 runs vtkSMPTools sequentially by default (Debian's 9.1: TBB); STDThread, which the
# wheel also has, lets the reference raycaster use every core as on 9.1 (the numeric tests would
# otherwise take several times as long here).
env -u DISPLAY -u XAUTHORITY -u WAYLAND_DISPLAY VTK_SMP_BACKEND_IN_USE=STDThread \
  ctest --output-on-failure -j "${CTEST_PARALLEL_LEVEL:-$(nproc)}" "$@" || status=$?
# (build = SDK + wheel + modules; bench/vtk95-leg.sh parses both lines.)
echo "VTK 9.5 leg: build $((built - start)) s, tests $(($(date +%s) - built)) s"
echo "VTK 9.5 leg steps: sdk $((sdk_done - start)) s, wheel $((wheel_done - sdk_done)) s, modules $((built - wheel_done)) s"
exit $status

#!/usr/bin/env bash
# Installs the Debian 12 packages the build, the tests and the examples need (as root), and
# nothing when they are all present already.
set -euo pipefail
here=$(dirname "$0")
packages=(
  build-essential cmake ninja-build
  libvtk9-dev vtk9 python3-vtk9          # VTK 9.1 with its wrapping tools and Python module
  libvtk9-qt-dev qtbase5-dev             # the Qt viewer (QVTKOpenGLNativeWidget, Qt 5.15)
  libjsoncpp-dev                         # preset files (VTK::jsoncpp; also a libvtk9-dev dependency)
  libglm-dev                             # CPU-side geometry
  libdcmtk-dev dcmtk                     # DICOM input (MedVis::DICOMSeries)
  xvfb xauth libgl1-mesa-dri libegl-dev  # headless OpenGL (Mesa llvmpipe); Xvfb only for the viewer
  libx11-dev                             # the viewer checks its X display before Qt can abort
  python3-dev python3-numpy python3-pytest
  clang libclang-rt-14-dev llvm-14       # the fuzz tests (MedVis.Fuzz.*): libFuzzer, ASan, UBSan, symbolizer
  clang-format-14                        # MedVis.Style.Format: every C++ file in .clang-format's style
  paraview paraview-dev                  # the ParaView plugin (Plugins/ParaView): ParaView 5.11, its own VTK 9.2
  openmpi-bin                            # mpiexec for the plugin's multi-rank tests
  curl dpkg-dev python3-pip python3-venv # the VTK 9.5 leg (scripts/vtk95-sdk.sh): wheels, DCMTK source
  libosmesa6                             # the VTK 9.5 leg: pip VTK's OSMesa window (MedVis.OSMesa.*)
)
# python3-paraview (pvbatch's and pvpython's `paraview` package) conflicts with python3-vtk9 (both
# ship `vtkmodules`): installing it would remove python3-vtk9 and libvtk9-dev. It is unpacked
# instead, never installed, into this private prefix (docs/PARAVIEW.md).
paraview_prefix=${MEDVIS_PARAVIEW_PYTHON_PREFIX:-/opt/medvis-paraview}
paraview_python_ok() {
  [ -f "$paraview_prefix/usr/lib/python3/dist-packages/paraview/simple.py" ] &&
    [ "$(cat "$paraview_prefix/version" 2>/dev/null)" = \
      "$(dpkg-query -W -f='${Version}' paraview 2>/dev/null)" ]
}
unpack_paraview_python() {
  paraview_python_ok && return 0
  local version tmp
  version=$(dpkg-query -W -f='${Version}' paraview)
  tmp=$(mktemp -d)
  chmod a+rwx "$tmp" # apt-get download fetches as the _apt user
  echo "unpacking python3-paraview $version into $paraview_prefix (not installed: it conflicts with python3-vtk9)"
  # (apt-get update first when the package lists are gone, as in a slimmed container image.)
  (cd "$tmp" && { apt-get download -q "python3-paraview=$version" ||
    { apt-get update -q && apt-get download -q "python3-paraview=$version"; }; })
  rm -rf "$paraview_prefix"
  mkdir -p "$paraview_prefix"
  dpkg-deb -x "$tmp"/python3-paraview_*.deb "$paraview_prefix"
  echo "$version" >"$paraview_prefix/version"
  rm -rf "$tmp"
}
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  if ! paraview_python_ok; then
    if [ "$(id -u)" -ne 0 ]; then
      echo "error: python3-paraview is not unpacked in $paraview_prefix; run as root" >&2
      exit 1
    fi
    unpack_paraview_python
  fi
  # medvis-web's venv last: it checks that it sees Debian's VTK (python3-vtk9, above).
  exec "$here/install-web-deps.sh" # chromium(-driver), the pinned venv
fi
if [ "$(id -u)" -ne 0 ]; then
  echo "error: missing packages (${missing[*]}); run as root or install them with apt-get" >&2
  exit 1
fi
echo "installing: ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
apt-get update -q
apt-get install -y -q --no-install-recommends "${missing[@]}"
unpack_paraview_python
# medvis-web's venv last: it checks that it sees Debian's VTK (python3-vtk9, above), which a fresh
# machine has only now.
exec "$here/install-web-deps.sh" # chromium(-driver), the pinned venv

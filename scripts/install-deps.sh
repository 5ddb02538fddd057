#!/usr/bin/env bash
# Installs the Debian 12 packages the build, the tests and the examples need (as root), and
# nothing when they are all present already.
set -euo pipefail
"$(dirname "$0")/install-web-deps.sh" # medvis-web: chromium(-driver), its pinned venv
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
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi
if [ "$(id -u)" -ne 0 ]; then
  echo "error: missing packages (${missing[*]}); run as root or install them with apt-get" >&2
  exit 1
fi
echo "installing: ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
apt-get update -q
apt-get install -y -q --no-install-recommends "${missing[@]}"

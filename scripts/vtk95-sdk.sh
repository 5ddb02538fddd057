#!/usr/bin/env bash
# Assembles a stand-in VTK 9.5.0 SDK for Linux in the build tree (never committed), issue 18:
# PyPI has no Linux vtk-sdk, only macOS wheels of 9.5.0. The stand-in is
#   - the Linux `vtk==9.5.0` wheel (libraries, Python package): unpacked into $sdk/site,
#   - the macOS `vtk-sdk==9.5.0` wheel's headers and CMake package, its imported libraries
#     re-pointed at the Linux wheel's vtkmodules/libvtk*.so, Cocoa dropped, the OpenGL
#     configuration switched to X + EGL, three Linux headers added (../shared/third_party/vtk-9.5.0),
#   - VTK 9.5.0's wrapping tools built from ../shared/third_party/vtk-9.5.0/Wrapping/Tools and
#     linked to the wheel's libvtkWrappingTools.so,
#   - DCMTK 3.6.7 from Debian's source package, static, -D_GLIBCXX_USE_CXX11_ABI=0: the x86_64
#     vtk wheels use the old libstdc++ string ABI, so Debian's libdcmtk cannot be linked.
# Every step is skipped when its result is already there (downloads and DCMTK are built once).
# Usage: scripts/vtk95-sdk.sh [SDK_DIR]   (default build-vtk95/sdk; prints nothing else on success
# but the steps it ran). Needs network to PyPI and deb.debian.org the first time only.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
sdk=${1:-${MEDVIS_VTK95_SDK:-$here/build-vtk95/sdk}}
mkdir -p "$sdk"
sdk=$(cd "$sdk" && pwd)
third_party=${MEDVIS_VTK95_THIRD_PARTY:-$here/../shared/third_party/vtk-9.5.0}
python=${MEDVIS_PYTHON_EXECUTABLE:-/usr/bin/python3}
jobs=${MEDVIS_JOBS:-2}
vtk_version=9.5.0
dcmtk_version=3.6.7
dcmtk_debian=3.6.7-9~deb12u4
wheels=$sdk/wheels
mkdir -p "$wheels"
log() { echo "vtk95-sdk: $*"; }

# --- 1. the two wheels (cached) -------------------------------------------------------------
pyver=$("$python" -c 'import sys; print("%d%d" % sys.version_info[:2])')
if ! ls "$wheels"/vtk-$vtk_version-cp$pyver-*manylinux*x86_64.whl >/dev/null 2>&1; then
  log "downloading vtk==$vtk_version (Linux, cp$pyver)"
  "$python" -m pip download -q --no-deps --platform manylinux2014_x86_64 \
    --python-version "$pyver" --only-binary=:all: "vtk==$vtk_version" -d "$wheels"
fi
if ! ls "$wheels"/vtk_sdk-$vtk_version-*macosx*.whl >/dev/null 2>&1; then
  log "downloading vtk-sdk==$vtk_version (macOS: the only platform PyPI has)"
  "$python" -m pip download -q --no-deps --platform macosx_11_0_arm64 --python-version 3.10 \
    --only-binary=:all: "vtk-sdk==$vtk_version" -d "$wheels"
fi
# The pinned wheels of the medvis wheel's build backend and of what `pip install medvis` brings
# (requirements/wheel-build.txt, wheel-runtime.txt): downloaded once, so that
# scripts/build-wheel.sh and the MedVis.Wheel.* tests install them with --no-index (no network).
# Re-downloaded only when a requirements file changes (its checksum beside the wheels).
pins=$(cat "$here/requirements/wheel-build.txt" "$here/requirements/wheel-runtime.txt" | sha256sum | cut -c1-16)
if [ "$(cat "$wheels/.pins" 2>/dev/null)" != "$pins" ]; then
  log "downloading the pinned wheels of requirements/wheel-build.txt and wheel-runtime.txt"
  "$python" -m pip download -q --no-deps --only-binary=:all: -d "$wheels" \
    -r "$here/requirements/wheel-build.txt" -r "$here/requirements/wheel-runtime.txt"
  echo "$pins" >"$wheels/.pins"
fi
linux_wheel=$(ls "$wheels"/vtk-$vtk_version-cp$pyver-*manylinux*x86_64.whl | head -1)
sdk_wheel=$(ls "$wheels"/vtk_sdk-$vtk_version-*macosx*.whl | head -1)

# --- 2. DCMTK from Debian's source package, static, old string ABI (cached) -----------------
dcmtk=$sdk/dcmtk
if [ ! -f "$dcmtk/lib/cmake/dcmtk/DCMTKConfig.cmake" ]; then
  src=$sdk/dcmtk-src
  mkdir -p "$src"
  pool=http://deb.debian.org/debian/pool/main/d/dcmtk
  for f in "dcmtk_$dcmtk_debian.dsc" "dcmtk_$dcmtk_version.orig.tar.gz" \
    "dcmtk_$dcmtk_debian.debian.tar.xz"; do
    [ -f "$src/$f" ] || { log "downloading $f"; curl -fsSL -o "$src/$f" "$pool/$f"; }
  done
  if [ ! -f "$src/tree/CMakeLists.txt" ]; then
    rm -rf "$src/tree"
    # The .dsc's checksums are verified; its signature is not (no Debian keyring needed).
    (cd "$src" && dpkg-source -q --no-check -x "dcmtk_$dcmtk_debian.dsc" tree >/dev/null)
  fi
  log "building DCMTK $dcmtk_version (ofstd oflog dcmdata dcmimgle dcmimage dcmjpeg dcmjpls)"
  # Options as Debian's (STL, C++17, private tags, zlib) except: static, PIC, no apps, no
  # TIFF/PNG/XML/OpenSSL/ICU, and the built-in dictionary (the wheel carries no dicom.dic).
  cmake -S "$src/tree" -B "$src/build" -G Ninja -Wno-dev \
    -DCMAKE_BUILD_TYPE=Release -DCMAKE_INSTALL_PREFIX="$dcmtk" \
    -DCMAKE_CXX_FLAGS="-D_GLIBCXX_USE_CXX11_ABI=0" -DCMAKE_CXX_STANDARD=17 \
    -DCMAKE_POSITION_INDEPENDENT_CODE=ON -DBUILD_SHARED_LIBS=OFF -DBUILD_APPS=OFF \
    -DDCMTK_MODULES="ofstd;oflog;dcmdata;dcmimgle;dcmimage;dcmjpeg;dcmjpls" \
    -DDCMTK_ENABLE_STL=ON -DDCMTK_ENABLE_PRIVATE_TAGS=ON -DDCMTK_DEFAULT_DICT=builtin \
    -DDCMTK_WITH_ZLIB=ON -DDCMTK_WITH_TIFF=OFF -DDCMTK_WITH_PNG=OFF -DDCMTK_WITH_XML=OFF \
    -DDCMTK_WITH_OPENSSL=OFF -DDCMTK_WITH_SNDFILE=OFF -DDCMTK_WITH_ICONV=OFF \
    -DDCMTK_WITH_ICU=OFF -DDCMTK_WITH_WRAP=OFF -DDCMTK_WITH_OPENJPEG=OFF \
    -DDCMTK_WITH_DOXYGEN=OFF -DDCMTK_ENABLE_MANPAGES=OFF \
    -DCMAKE_INSTALL_DATADIC=share/dcmtk >"$src/configure.log" # (a Debian patch needs it)
  ninja -C "$src/build" -j "$jobs" install >"$src/build.log"
fi

# --- 3. the Linux wheel: VTK's libraries and Python package ---------------------------------
site=$sdk/site
if [ ! -f "$site/vtkmodules/libvtkCommonCore.so" ]; then
  log "unpacking $(basename "$linux_wheel")"
  rm -rf "$site" && mkdir -p "$site"
  (cd "$site" && "$python" -m zipfile -e "$linux_wheel" .)
fi
libs=$site/vtkmodules

# --- 4. the macOS SDK's headers and CMake package, made Linux's --------------------------------
content=$sdk/content
vtk_dir=$content/vtk-$vtk_version.data/headers/cmake
headers=$content/vtk-$vtk_version.data/headers/vtk-9.5
if [ ! -f "$sdk/.sdk-ready" ]; then
  log "unpacking $(basename "$sdk_wheel") (headers, CMake package)"
  rm -rf "$content" && mkdir -p "$content"
  tmp=$(mktemp -d)
  (cd "$tmp" && "$python" -m zipfile -e "$sdk_wheel" . &&
    mv vtk_sdk/content/vtk-$vtk_version.data "$content/")
  rm -rf "$tmp"
  # Linux-only headers the macOS SDK lacks.
  cp "$third_party/Rendering/OpenGL2/vtkEGLRenderWindow.h" \
    "$third_party/Rendering/OpenGL2/vtkXOpenGLRenderWindow.h" \
    "$third_party/Rendering/UI/vtkXRenderWindowInteractor.h" "$headers/"
  # The wheel's window system: X with EGL (and OSMesa) windows instead of Cocoa.
  sed -i 's|^#define VTK_USE_COCOA$|#define VTK_USE_X\n#define VTK_OPENGL_HAS_EGL\n#define VTK_OPENGL_HAS_OSMESA|' \
    "$headers/vtkRenderingOpenGLConfigure.h"
  # Imported libraries: the macOS .dylibs -> the Linux wheel's vtkmodules/lib*.so (no version
  # suffix there); the wrapping tools -> the ones built below; Cocoa dropped; the Python module
  # library of cp310 -> the Linux wheel's Python version.
  pydot=$("$python" -c 'import sys; print("%d.%d" % sys.version_info[:2])')
  ext=$("$python" -c 'import sysconfig; print(sysconfig.get_config_var("EXT_SUFFIX"))')
  # (Viskores' targets, beside VTK's, are loaded by the package too.)
  find "$vtk_dir" -name '*-release.cmake' | while read -r f; do
    sed -i -E \
      -e "s|\\\$\\{_IMPORT_PREFIX\\}/build/lib[^\"]*/\\.dylibs/lib([A-Za-z0-9_.-]+)\\.dylib|$libs/lib\\1.so|g" \
      -e "s|@rpath/lib([A-Za-z0-9_.-]+)\\.dylib|lib\\1.so|g" \
      -e "s|\\\$\\{_IMPORT_PREFIX\\}/bin/|$sdk/bin/|g" \
      -e "s|\\\$\\{_IMPORT_PREFIX\\}/\\./vtkmodules/([A-Za-z0-9_]+)\\.cpython-310-darwin\\.so|$libs/\\1$ext|g" \
      -e "s|WrappingPythonCore3\\.10|WrappingPythonCore$pydot|g" "$f"
  done
  find "$vtk_dir" -name '*argets.cmake' -exec sed -i \
    -e 's|;-framework Cocoa||g; s|-framework Cocoa;||g; s|"-framework Cocoa"|""|g' {} +
  sed -i -E "s|WrappingPythonCore3\\.10|WrappingPythonCore$pydot|g" "$vtk_dir"/*.cmake
  touch "$sdk/.sdk-ready"
fi

# --- 5. VTK 9.5.0's wrapping tools, linked to the wheel's libvtkWrappingTools.so -------------
tools=$third_party/Wrapping/Tools
mkdir -p "$sdk/bin"
build_tool() {
  local name=$1
  shift
  [ -x "$sdk/bin/$name" ] && return 0
  log "building $name"
  local srcs=()
  for s in "$@"; do srcs+=("$tools/$s"); done
  cc -O2 -o "$sdk/bin/$name" -I"$tools" -I"$headers" "${srcs[@]}" \
    -L"$libs" -lvtkWrappingTools -Wl,-rpath,"$libs"
}
build_tool vtkWrapHierarchy vtkWrapHierarchy.c
build_tool vtkWrapPython vtkWrapPython.c vtkWrapPythonClass.c vtkWrapPythonConstant.c \
  vtkWrapPythonEnum.c vtkWrapPythonMethod.c vtkWrapPythonMethodDef.c vtkWrapPythonNamespace.c \
  vtkWrapPythonNumberProtocol.c vtkWrapPythonOverload.c vtkWrapPythonProperty.c \
  vtkWrapPythonTemplate.c vtkWrapPythonType.c
build_tool vtkWrapPythonInit vtkWrapPythonInit.c
# The package imports these too, but we never run them (no Java, no serialization wrapping, no
# GL probe): stand-ins that say so, so that a build which did call one fails loudly.
for name in vtkParseJava vtkWrapJava vtkWrapSerDes vtkProbeOpenGLVersion; do
  [ -x "$sdk/bin/$name" ] && continue
  printf '#!/bin/sh\necho "%s is not part of the stand-in VTK 9.5 SDK (scripts/vtk95-sdk.sh)" >&2\nexit 1\n' \
    "$name" >"$sdk/bin/$name"
  chmod +x "$sdk/bin/$name"
done

# What the build needs to know (scripts/test.sh --vtk 9.5 reads it).
cat >"$sdk/sdk.env" <<ENV
VTK_DIR=$vtk_dir
MEDVIS_VTK95_SITE=$site
DCMTK_DIR=$dcmtk/lib/cmake/dcmtk
ENV
log "ready: $sdk (VTK_DIR=$vtk_dir)"

#!/usr/bin/env bash
# Whether LeakSanitizer reports DCMTK's codec registrations at exit, with a shared and a static
# DCMTK, with and without the reader's exit-time cleanup (bench/dcmtk_codec_leak.cxx): the proof
# behind the cleanup in Modules/DICOMSeries/Private/vtkMedVisDICOMPixelDecoder.cxx. Writes
# bench/results/dcmtk-codec-leak.md. Needs clang (scripts/install-deps.sh), Debian's libdcmtk-dev
# and the static DCMTK of scripts/vtk95-sdk.sh (build-vtk95/sdk/dcmtk).
#   bench/dcmtk_codec_leak.sh
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
static=${MEDVIS_VTK95_SDK:-$here/build-vtk95/sdk}/dcmtk
out=$here/bench/results/dcmtk-codec-leak.md
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
src=$here/bench/dcmtk_codec_leak.cxx
[ -f "$static/lib/libdcmdata.a" ] || { echo "no static DCMTK in $static (run scripts/vtk95-sdk.sh)" >&2; exit 1; }
cxx=(clang++ -std=c++17 -fsanitize=address -g -O1)
"${cxx[@]}" "$src" -o "$work/shared" -ldcmjpls -ldcmjpeg -ldcmdata -loflog -lofstd
"${cxx[@]}" -D_GLIBCXX_USE_CXX11_ABI=0 -I"$static/include" "$src" -o "$work/static" -L"$static/lib" \
  -ldcmjpls -ldcmjpeg -lijg8 -lijg12 -lijg16 -ldcmimage -ldcmimgle -ldcmdata -loflog -lofstd \
  -ldcmtkcharls -lz -lpthread
symbolizer=/usr/lib/llvm-14/bin/llvm-symbolizer
{
  echo "# DCMTK's codec registrations under LeakSanitizer: shared and static DCMTK"
  echo
  echo "Written by \`bench/dcmtk_codec_leak.sh\` on $(hostname), $(date -u '+%Y-%m-%d %H:%M UTC'), $(clang++ --version | head -1)."
  echo "Program: \`bench/dcmtk_codec_leak.cxx\` (registers the RLE, JPEG and JPEG-LS decoders as the reader does, then exits)."
  echo "Shared: Debian's libdcmtk $(dpkg-query -W -f='${Version}' libdcmtk17 2>/dev/null || echo '?'); static: \`scripts/vtk95-sdk.sh\`'s DCMTK 3.6.7 (\`-D_GLIBCXX_USE_CXX11_ABI=0\`)."
  echo
  echo "| DCMTK | reader's exit-time cleanup | exit code | LeakSanitizer |"
  echo "|---|---|---|---|"
  for kind in shared static; do
    for mode in none cleanup; do
      rc=0
      ASAN_OPTIONS=detect_leaks=1 ASAN_SYMBOLIZER_PATH=$symbolizer "$work/$kind" "$mode" >"$work/log" 2>&1 || rc=$?
      summary=$(grep -m1 '^SUMMARY' "$work/log" || echo "no report")
      frame=$(grep -m1 -o 'in DcmCodecList::registerCodec' "$work/log" || true)
      echo "| $kind | $([ "$mode" = cleanup ] && echo yes || echo no) | $rc | $summary${frame:+ (allocated $frame)} |"
    done
  done
  echo
  echo "Why: each registered decoder is a \`DcmCodecList\` entry (operator new) that only DCMTK's static"
  echo "list \`DcmCodecList::registeredCodecs\` points to. In the executable (static DCMTK) that list is"
  echo "destroyed before LeakSanitizer's exit check, leaving the entries unreachable; a shared library's"
  echo "static objects are still alive at the check, so the same entries, never freed either, are not"
  echo "reported. The reader's \`std::atexit\` cleanup, registered after the codecs, runs before the"
  echo "list's destructor and frees them (DCMTK's cleanup() deletes them; only the static case lets LSan show it)."
} >"$out"
cat "$out"

#!/usr/bin/env bash
# Installs what medvis-web and its browser test need, and nothing when it is all there already:
# Debian's chromium and chromium-driver (headless browser for the test) and the Debian Python
# packages the venv reuses (as root), then a venv that sees Debian's VTK 9.1 and our built
# `medvis` package (--system-site-packages) with the pinned PyPI packages of
# Apps/medvis-web/requirements.txt. Nothing is downloaded when medvis-web or the test runs.
# The venv: $MEDVIS_WEB_VENV, by default build-web-venv/ in the repository (git ignores build*/).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
requirements="$here/Apps/medvis-web/requirements.txt"
venv=${MEDVIS_WEB_VENV:-$here/build-web-venv}
packages=(
  chromium chromium-driver   # the browser test (Selenium drives chromium headless)
  python3-venv               # python3 -m venv
  python3-numpy python3-pil python3-packaging python3-yaml python3-more-itertools
  python3-msgpack python3-idna python3-sortedcontainers   # trame's and selenium's other deps
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -ne 0 ]; then
  if [ "$(id -u)" -ne 0 ]; then
    echo "error: missing packages (${missing[*]}); run as root or install them with apt-get" >&2
    exit 1
  fi
  echo "installing: ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -q
  apt-get install -y -q --no-install-recommends "${missing[@]}"
fi
# The venv is current when it holds a copy of the requirements it was made from.
stamp="$venv/medvis-web-requirements.txt"
if [ -x "$venv/bin/python" ] && cmp -s "$requirements" "$stamp"; then
  exit 0
fi
echo "medvis-web: installing $requirements into $venv"
rm -rf "$venv"
/usr/bin/python3 -m venv --system-site-packages "$venv"
# --no-deps: the file is the whole pinned set (the rest comes from Debian, above).
"$venv/bin/python" -m pip install -q --no-input --disable-pip-version-check --no-deps \
  -r "$requirements"
# pip check would also judge Debian's own packages; importing what medvis-web uses is the test.
"$venv/bin/python" -c "import trame, trame_vuetify, trame_rca, selenium, aiohttp, PIL, numpy, \
vtkmodules.vtkRenderingCore" || { echo "error: the medvis-web venv $venv is incomplete" >&2; exit 1; }
cp "$requirements" "$stamp"

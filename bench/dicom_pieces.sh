#!/usr/bin/env bash
# One rank's peak memory reading its piece of the whole-body CT, 1, 2 and 4 pieces (a fresh
# process per row): writes bench/results/dicom-pieces.md (bench/dicom_pieces.py says how).
#   MEDVIS_BUILD_DIR=<build> bench/dicom_pieces.sh
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=${MEDVIS_BUILD_DIR:-$here/build}
data=${MEDVIS_DICOM_DATA:-$here/../shared/data}/ct-wholebody-tcga-thca
export PYTHONPATH="$build/lib/python3/dist-packages"
cat "$data"/*.dcm >/dev/null # page cache: every row reads from memory
exec /usr/bin/python3 "$here/bench/dicom_pieces.py" --data "$data" \
  --out "$here/bench/results/dicom-pieces.md" "$@"

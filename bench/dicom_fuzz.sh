#!/usr/bin/env bash
# Fuzzes the DICOM reader's single-file decode path for a while (default 60 s): bench/fuzz.sh
# dicom, kept under its old name. The ctest entry MedVis.Fuzz.DICOM runs a fixed budget.
#   MEDVIS_BUILD_DIR=<build> bench/dicom_fuzz.sh [seconds]
exec "$(dirname "$0")/fuzz.sh" dicom "${1:-60}"

# The viewer's scripted self-test, its screenshots compared with Testing/Baseline. Qt's window
# needs X: each test that starts the viewer gets an Xvfb of its own (MEDVIS_WITH_X).
set(medvis_viewer_runner "${CMAKE_CURRENT_SOURCE_DIR}/run_viewer_test.py")
set(medvis_viewer_env
  "PYTHONPATH=${CMAKE_BINARY_DIR}/${MEDVIS_PYTHON_SITE}"
  "QT_QPA_PLATFORM=xcb")
set(medvis_viewer_shots composite mip preset windowlevel clip cutaway slices mesh)

# On the built-in phantom: always runs (512x384: about 20 renders and 6 mouse drags must stay
# well under 30 s on llvmpipe with the suite running beside it).
add_test(NAME MedVis.Viewer.SelfTest.Phantom
  COMMAND ${MEDVIS_WITH_X} "${MEDVIS_PYTHON_EXECUTABLE}" "${medvis_viewer_runner}"
          --viewer "$<TARGET_FILE:medvis-viewer>"
          --out "${CMAKE_BINARY_DIR}/Testing/Temporary/viewer-phantom"
          --baselines "${MEDVIS_BASELINE_DIR}" --prefix ViewerPhantom
          --compare "${PROJECT_SOURCE_DIR}/Testing/compare_png.py" --view-size 512x384
          --shots ${medvis_viewer_shots})
# On the real whole-body CT: Skipped (125) when MEDVIS_DATA_DIR lacks it. A smaller view: a frame
# of the 512x512x269 CT takes about 2 s at 640x480 on llvmpipe.
add_test(NAME MedVis.Viewer.SelfTest.RealCT
  COMMAND ${MEDVIS_WITH_X} "${MEDVIS_PYTHON_EXECUTABLE}" "${medvis_viewer_runner}"
          --viewer "$<TARGET_FILE:medvis-viewer>"
          --out "${CMAKE_BINARY_DIR}/Testing/Temporary/viewer-ct"
          --baselines "${MEDVIS_BASELINE_DIR}" --prefix ViewerCT
          --compare "${PROJECT_SOURCE_DIR}/Testing/compare_png.py"
          --data "${MEDVIS_DATA_DIR}/ct-wholebody-tcga-thca" --skip-missing
          --view-size 320x240
          --shots ${medvis_viewer_shots})
set_tests_properties(MedVis.Viewer.SelfTest.Phantom MedVis.Viewer.SelfTest.RealCT PROPERTIES
  LABELS "viewer;image" ENVIRONMENT "${medvis_viewer_env}" TIMEOUT 240
  SKIP_RETURN_CODE ${MEDVIS_SKIP_RETURN_CODE}
  PASS_REGULAR_EXPRESSION "viewer test passed")

# A label map over the phantom (MedVisSelfTest::runLabels): written as NIfTI with a RAS qform,
# opened as File > Open label map does, the panel's rows checked, label 2 hidden and label 3
# faded without a volume or mask upload (the mapper's counters), restored byte for byte, and a
# label map on another box refused. Both pictures against baselines.
add_test(NAME MedVis.Viewer.SelfTest.Labels
  COMMAND ${MEDVIS_WITH_X} "${MEDVIS_PYTHON_EXECUTABLE}" "${medvis_viewer_runner}"
          --viewer "$<TARGET_FILE:medvis-viewer>"
          --out "${CMAKE_BINARY_DIR}/Testing/Temporary/viewer-labels"
          --baselines "${MEDVIS_BASELINE_DIR}" --prefix ViewerLabels
          --compare "${PROJECT_SOURCE_DIR}/Testing/compare_png.py" --view-size 320x240
          --labels-test --shots shown hidden)
set_tests_properties(MedVis.Viewer.SelfTest.Labels PROPERTIES
  LABELS "viewer;image" ENVIRONMENT "${medvis_viewer_env}" TIMEOUT 120
  PASS_REGULAR_EXPRESSION "viewer test passed")

# A second series over the MR brain series (MedVisSelfTest::runOverlay, issue 19): a copy of the
# MR resampled onto another grid at test time opened as the overlay (MR-Angio preset), its window
# changed through the overlay panel (no upload, no shader build), a clip plane; the windowed and
# clipped pictures against the reference raycaster, all three against baselines; opacity, shading
# refused, removal (the first picture again byte for byte). Skipped (125) when MEDVIS_DATA_DIR
# lacks the MR. (A step of 0.25 mm, for the reference: slow on llvmpipe, minutes when loaded.)
add_test(NAME MedVis.Viewer.SelfTest.Overlay
  COMMAND ${MEDVIS_WITH_X} "${MEDVIS_PYTHON_EXECUTABLE}" "${medvis_viewer_runner}"
          --viewer "$<TARGET_FILE:medvis-viewer>"
          --out "${CMAKE_BINARY_DIR}/Testing/Temporary/viewer-overlay"
          --baselines "${MEDVIS_BASELINE_DIR}" --prefix ViewerOverlay
          --compare "${PROJECT_SOURCE_DIR}/Testing/compare_png.py"
          --data "${MEDVIS_DATA_DIR}/mr-brain-t1post-btp" --skip-missing
          --view-size 320x240 --overlay-test --timeout 280 --shots fused windowed clipped)
set_tests_properties(MedVis.Viewer.SelfTest.Overlay PROPERTIES
  LABELS "viewer;image" ENVIRONMENT "${medvis_viewer_env}" TIMEOUT 300
  SKIP_RETURN_CODE ${MEDVIS_SKIP_RETURN_CODE}
  PASS_REGULAR_EXPRESSION "viewer test passed")

# Bad data on the command line: a message and exit code 2, never a crash and never a pass.
add_test(NAME MedVis.Viewer.BadInput
  COMMAND ${MEDVIS_WITH_X} "${MEDVIS_PYTHON_EXECUTABLE}" "${medvis_viewer_runner}"
          --viewer "$<TARGET_FILE:medvis-viewer>"
          --out "${CMAKE_BINARY_DIR}/Testing/Temporary/viewer-bad"
          --expect-bad-input)
set_tests_properties(MedVis.Viewer.BadInput PROPERTIES
  LABELS "viewer" ENVIRONMENT "${medvis_viewer_env}" TIMEOUT 60
  PASS_REGULAR_EXPRESSION "bad input refused")

# Proofs that the comparison cannot pass silently: a missing baseline (the "screenshot" is an
# existing image) and a missing screenshot (against an existing baseline).
add_test(NAME MedVis.Viewer.MissingBaselineFails
  COMMAND "${MEDVIS_PYTHON_EXECUTABLE}" "${medvis_viewer_runner}"
          --compare-only --out "${MEDVIS_BASELINE_DIR}"
          --baselines "${CMAKE_BINARY_DIR}/Testing/no-such-baselines" --prefix Missing
          --compare "${PROJECT_SOURCE_DIR}/Testing/compare_png.py" --shots ViewerPhantomComposite
          --expect-missing)
add_test(NAME MedVis.Viewer.MissingScreenshotFails
  COMMAND "${MEDVIS_PYTHON_EXECUTABLE}" "${medvis_viewer_runner}"
          --compare-only --out "${CMAKE_BINARY_DIR}/Testing/no-such-screenshots"
          --baselines "${MEDVIS_BASELINE_DIR}" --prefix ViewerPhantom
          --compare "${PROJECT_SOURCE_DIR}/Testing/compare_png.py" --shots composite --expect-missing)
set_tests_properties(MedVis.Viewer.MissingBaselineFails MedVis.Viewer.MissingScreenshotFails
  PROPERTIES LABELS "viewer" ENVIRONMENT "${medvis_viewer_env}"
  PASS_REGULAR_EXPRESSION "failed as expected")

# --labels without a file: the usage message and exit code 2, before any display is needed.
add_test(NAME MedVis.Viewer.LabelsNeedFile
  COMMAND "${MEDVIS_PYTHON_EXECUTABLE}"
          "${PROJECT_SOURCE_DIR}/Apps/medvis-render/Testing/run_medvis_render.py" --rc 2
          --match "^medvis-viewer: --labels needs a label map file"
          -- "$<TARGET_FILE:medvis-viewer>" --labels)
set_tests_properties(MedVis.Viewer.LabelsNeedFile PROPERTIES LABELS "viewer;headless" TIMEOUT 60
  ENVIRONMENT "DISPLAY=;QT_QPA_PLATFORM=xcb")

# --overlay-window without --overlay, and a bad --overlay-opacity: the usage message and exit
# code 2, before any display is needed.
add_test(NAME MedVis.Viewer.OverlayNeedsPath
  COMMAND "${MEDVIS_PYTHON_EXECUTABLE}"
          "${PROJECT_SOURCE_DIR}/Apps/medvis-render/Testing/run_medvis_render.py" --rc 2
          --match "^medvis-viewer: --overlay-preset, --overlay-window and --overlay-opacity need --overlay PATH"
          -- "$<TARGET_FILE:medvis-viewer>" --overlay-window 900,1000)
add_test(NAME MedVis.Viewer.OverlayBadOpacity
  COMMAND "${MEDVIS_PYTHON_EXECUTABLE}"
          "${PROJECT_SOURCE_DIR}/Apps/medvis-render/Testing/run_medvis_render.py" --rc 2
          --match "^medvis-viewer: --overlay-opacity wants a factor 0..1"
          -- "$<TARGET_FILE:medvis-viewer>" --overlay x.vti --overlay-opacity 1.5)
set_tests_properties(MedVis.Viewer.OverlayNeedsPath MedVis.Viewer.OverlayBadOpacity PROPERTIES
  LABELS "viewer;headless" TIMEOUT 60 ENVIRONMENT "DISPLAY=;QT_QPA_PLATFORM=xcb")

# The installed viewer starts from bin/ (it finds the MedVis libraries through its RPATH).
add_test(NAME MedVis.Install.Viewer
  COMMAND "${CMAKE_BINARY_DIR}/test-install/${CMAKE_INSTALL_BINDIR}/medvis-viewer" --help)
set_tests_properties(MedVis.Install.Viewer PROPERTIES
  FIXTURES_REQUIRED medvis_installed LABELS "install;viewer"
  PASS_REGULAR_EXPRESSION "usage: medvis-viewer")

# No display, or one that cannot be reached: a message and exit code 3, never Qt's abort (qFatal).
# These run WITHOUT an X server on purpose.
set(medvis_run_checked "${PROJECT_SOURCE_DIR}/Apps/medvis-render/Testing/run_medvis_render.py")
add_test(NAME MedVis.Viewer.NoDisplay
  COMMAND "${MEDVIS_PYTHON_EXECUTABLE}" "${medvis_run_checked}" --rc 3
          --match "^medvis-viewer: no X display: DISPLAY is not set"
          -- "$<TARGET_FILE:medvis-viewer>")
set_tests_properties(MedVis.Viewer.NoDisplay PROPERTIES LABELS "viewer;headless" TIMEOUT 60
  ENVIRONMENT "DISPLAY=;QT_QPA_PLATFORM=xcb")
add_test(NAME MedVis.Viewer.UnreachableDisplay
  COMMAND "${MEDVIS_PYTHON_EXECUTABLE}" "${medvis_run_checked}" --rc 3
          --match "^medvis-viewer: cannot connect to the X display \":4242\""
          -- "$<TARGET_FILE:medvis-viewer>")
set_tests_properties(MedVis.Viewer.UnreachableDisplay PROPERTIES LABELS "viewer;headless" TIMEOUT 60
  ENVIRONMENT "DISPLAY=:4242;QT_QPA_PLATFORM=xcb")
# True geometry by default: a gantry-tilted and an unevenly spaced CT series of a ball (written at
# test time by Testing/MedVisMakeOddSeries, fixture medvis_odd_series) opened from the left, the
# note in the status bar checked, then View > Show raw slice stack flipped (same camera) and back.
# The ball's silhouette is measured in both screenshots (principal axes ratio): round (<= 1.03)
# in true geometry, visibly not (>= 1.10) raw. The *Raw tests start with --raw-geometry.
set(medvis_odd "${MEDVIS_ODD_SERIES_DIR}")
foreach(case IN ITEMS Tilted TiltedRaw Uneven UnevenRaw)
  if(case MATCHES "^Tilted")
    set(folder "${medvis_odd}/tilted")
    set(corrected "geometry: corrected gantry tilt of 20\\.0 deg \\(slices shifted in-plane by up to 28\\.4 mm")
    set(raw "geometry: raw slice stack: gantry tilt of 20\\.0 deg not corrected")
  else()
    set(folder "${medvis_odd}/uneven")
    set(corrected "geometry: resampled uneven slice spacing 1\\.0-2\\.5 mm to 1\\.0 mm \\(63 -> 81 slices\\)")
    set(raw "geometry: raw slice stack: uneven slice spacing 1\\.0-2\\.5 mm not resampled")
  endif()
  if(case MATCHES "Raw$")
    set(flags --raw-geometry)
    set(first "${raw}")
    set(second "${corrected}")
    set(start_bounds 1.10 100)
    set(toggled_bounds 1.0 1.03)
  else()
    set(flags "")
    set(first "${corrected}")
    set(second "${raw}")
    set(start_bounds 1.0 1.03)
    set(toggled_bounds 1.10 100)
  endif()
  string(TOLOWER "${case}" lower)
  add_test(NAME MedVis.Viewer.Geometry.${case}
    COMMAND ${MEDVIS_WITH_X} "${MEDVIS_PYTHON_EXECUTABLE}" "${medvis_viewer_runner}"
            --viewer "$<TARGET_FILE:medvis-viewer>"
            --out "${CMAKE_BINARY_DIR}/Testing/Temporary/viewer-geometry-${lower}"
            --geometry-test ${flags} --data "${folder}" --view-size 320x240
            --match "status bar: ${first}"
            --match "status bar after the switch: ${second}"
            --match "checks, 0 failed"
            --roundness geometry-start ${start_bounds}
            --roundness geometry-toggled ${toggled_bounds})
  set_tests_properties(MedVis.Viewer.Geometry.${case} PROPERTIES
    LABELS "viewer;geometry" ENVIRONMENT "${medvis_viewer_env}" TIMEOUT 120
    FIXTURES_REQUIRED medvis_odd_series
    PASS_REGULAR_EXPRESSION "viewer geometry test passed")
endforeach()

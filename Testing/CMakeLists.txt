# Project-level tests: the install tree works for a downstream CMake project and for Python, and
# the examples run. (The module's own tests live in Modules/VolumeRaycast/Testing.)
set(medvis_prefix "${CMAKE_BINARY_DIR}/test-install")
set(medvis_downstream "${CMAKE_BINARY_DIR}/test-downstream")

add_test(NAME MedVis.Install
  COMMAND "${CMAKE_COMMAND}" --install "${CMAKE_BINARY_DIR}" --prefix "${medvis_prefix}")
set_tests_properties(MedVis.Install PROPERTIES FIXTURES_SETUP medvis_installed LABELS "install")

# (The same VTK and compiler flags as this build: VTK_DIR is Debian's 9.1 by default, the stand-in
# 9.5 SDK with the wheel's libstdc++ ABI flag in the 9.5 leg.)
add_test(NAME MedVis.Downstream.Configure
  COMMAND "${CMAKE_COMMAND}" -S "${CMAKE_CURRENT_SOURCE_DIR}/Downstream" -B "${medvis_downstream}"
          -G "${CMAKE_GENERATOR}" -DCMAKE_BUILD_TYPE=Release
          "-DMedVis_DIR=${medvis_prefix}/${MEDVIS_CMAKE_DESTINATION}" "-DVTK_DIR=${VTK_DIR}"
          "-DCMAKE_CXX_FLAGS=${CMAKE_CXX_FLAGS}")
add_test(NAME MedVis.Downstream.Build COMMAND "${CMAKE_COMMAND}" --build "${medvis_downstream}")
add_test(NAME MedVis.Downstream.Run COMMAND "${medvis_downstream}/MedVisDownstream")
set_tests_properties(MedVis.Downstream.Configure PROPERTIES
  FIXTURES_REQUIRED medvis_installed FIXTURES_SETUP medvis_downstream_configured LABELS "install")
set_tests_properties(MedVis.Downstream.Build PROPERTIES
  FIXTURES_REQUIRED "medvis_installed;medvis_downstream_configured"
  FIXTURES_SETUP medvis_downstream_built LABELS "install" TIMEOUT 300)
set_tests_properties(MedVis.Downstream.Run PROPERTIES
  FIXTURES_REQUIRED "medvis_installed;medvis_downstream_built" LABELS "install"
  PASS_REGULAR_EXPRESSION "downstream: rendered vtkMedVisRaycastMapper")

# The installed Python package, with nothing from the build tree on the path.
add_test(NAME MedVis.Install.Python
  COMMAND "${MEDVIS_PYTHON_EXECUTABLE}" -c
    "import medvis, vtkmodules.vtkRenderingCore as rc; m = medvis.vtkMedVisRaycastMapper(); assert medvis.__file__.startswith('${medvis_prefix}'), medvis.__file__; assert m.IsA('vtkVolumeMapper'); print('installed python ok', medvis.__file__)")
set(medvis_installed_pythonpath "${medvis_prefix}/${MEDVIS_PYTHON_SITE}")
if(MEDVIS_VTK_PYTHON_SITE)
  string(APPEND medvis_installed_pythonpath ":${MEDVIS_VTK_PYTHON_SITE}")
endif()
set_tests_properties(MedVis.Install.Python PROPERTIES
  ENVIRONMENT "PYTHONPATH=${medvis_installed_pythonpath}"
  FIXTURES_REQUIRED medvis_installed LABELS "install;python"
  PASS_REGULAR_EXPRESSION "installed python ok")

# The examples run and produce what they promise.
add_test(NAME MedVis.Example.RenderPhantom
  COMMAND MedVisRenderPhantom --phantom-size 64 --size 200x200 --frames 2
          --out "${CMAKE_BINARY_DIR}/Testing/Temporary/example-render-phantom")
set_tests_properties(MedVis.Example.RenderPhantom PROPERTIES LABELS "example"
  PASS_REGULAR_EXPRESSION "minip +-> .*phantom-minip.png")
add_test(NAME MedVis.Example.RenderPhantomBadArgs COMMAND MedVisRenderPhantom --size 12xfoo)
set_tests_properties(MedVis.Example.RenderPhantomBadArgs PROPERTIES LABELS "example" WILL_FAIL TRUE)
add_test(NAME MedVis.Example.Minimal COMMAND MedVisMinimalExample)
set_tests_properties(MedVis.Example.Minimal PROPERTIES LABELS "example")
add_test(NAME MedVis.Example.PythonMinimal
  COMMAND "${MEDVIS_PYTHON_EXECUTABLE}" "${PROJECT_SOURCE_DIR}/Examples/Python/minimal.py")
set_tests_properties(MedVis.Example.PythonMinimal PROPERTIES LABELS "example;python"
  ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/${MEDVIS_PYTHON_SITE}")

# The clip-plane widget examples render one headless snapshot of the clipped head.
add_test(NAME MedVis.Example.ClipPlaneWidget
  COMMAND MedVisClipPlaneWidget --phantom-size 64
          --snapshot "${CMAKE_BINARY_DIR}/Testing/Temporary/example-clip-plane-widget.png")
set_tests_properties(MedVis.Example.ClipPlaneWidget PROPERTIES LABELS "example"
  PASS_REGULAR_EXPRESSION "wrote .*example-clip-plane-widget.png")
add_test(NAME MedVis.Example.PythonClipPlaneWidget
  COMMAND "${MEDVIS_PYTHON_EXECUTABLE}" "${PROJECT_SOURCE_DIR}/Examples/Python/clip_plane_widget.py"
          --phantom-size 64
          --snapshot "${CMAKE_BINARY_DIR}/Testing/Temporary/example-clip-plane-widget-py.png")
set_tests_properties(MedVis.Example.PythonClipPlaneWidget PROPERTIES LABELS "example;python"
  ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/${MEDVIS_PYTHON_SITE}"
  PASS_REGULAR_EXPRESSION "wrote .*example-clip-plane-widget-py.png")
set_tests_properties(MedVis.Example.ClipPlaneWidget PROPERTIES FIXTURES_SETUP medvis_clip_snapshot)
set_tests_properties(MedVis.Example.PythonClipPlaneWidget PROPERTIES
  FIXTURES_SETUP medvis_clip_snapshot_py)
# The cropping-box examples: a vtkBoxWidget2 drives the cropping region planes.
add_test(NAME MedVis.Example.CroppingBoxWidget
  COMMAND MedVisCroppingBoxWidget --phantom-size 64
          --snapshot "${CMAKE_BINARY_DIR}/Testing/Temporary/example-cropping-box-widget.png")
set_tests_properties(MedVis.Example.CroppingBoxWidget PROPERTIES LABELS "example"
  PASS_REGULAR_EXPRESSION "wrote .*example-cropping-box-widget.png"
  FIXTURES_SETUP medvis_crop_snapshot)
add_test(NAME MedVis.Example.PythonCroppingBoxWidget
  COMMAND "${MEDVIS_PYTHON_EXECUTABLE}" "${PROJECT_SOURCE_DIR}/Examples/Python/cropping_box_widget.py"
          --phantom-size 64
          --snapshot "${CMAKE_BINARY_DIR}/Testing/Temporary/example-cropping-box-widget-py.png")
set_tests_properties(MedVis.Example.PythonCroppingBoxWidget PROPERTIES LABELS "example;python"
  ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/${MEDVIS_PYTHON_SITE}"
  PASS_REGULAR_EXPRESSION "wrote .*example-cropping-box-widget-py.png"
  FIXTURES_SETUP medvis_crop_snapshot_py)
# ... and the snapshots are compared with their baselines (a missing file fails).
foreach(pair IN ITEMS "ClipPlaneWidget|example-clip-plane-widget|medvis_clip_snapshot"
                      "PythonClipPlaneWidget|example-clip-plane-widget-py|medvis_clip_snapshot_py"
                      "CroppingBoxWidget|example-cropping-box-widget|medvis_crop_snapshot"
                      "PythonCroppingBoxWidget|example-cropping-box-widget-py|medvis_crop_snapshot_py")
  string(REPLACE "|" ";" pair "${pair}")
  list(GET pair 0 name)
  list(GET pair 1 file)
  list(GET pair 2 fixture)
  add_test(NAME MedVis.Example.${name}.Baseline
    COMMAND "${MEDVIS_PYTHON_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/compare_png.py"
            "${CMAKE_BINARY_DIR}/Testing/Temporary/${file}.png"
            "${MEDVIS_BASELINE_DIR}/Example${name}.png")
  set_tests_properties(MedVis.Example.${name}.Baseline PROPERTIES LABELS "example;image"
    FIXTURES_REQUIRED ${fixture}
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/${MEDVIS_PYTHON_SITE}")
endforeach()

# ---- Windowing, DICOM to PNG, a mesh inside the volume: C++ and Python run the same scene and
# are held to the SAME baseline (Testing/Baseline/Example<Name>.png). Each run goes through
# run_medvis_render.py: the exact exit code, the messages, the comparison (a missing image or
# baseline fails) and --requires (exit 125, Skipped, when the real CT is absent).
set(medvis_run "${PROJECT_SOURCE_DIR}/Apps/medvis-render/Testing/run_medvis_render.py")
set(medvis_example_out "${CMAKE_BINARY_DIR}/Testing/Temporary/examples")
file(MAKE_DIRECTORY "${medvis_example_out}")
set(medvis_example_py "${PROJECT_SOURCE_DIR}/Examples/Python")
# medvis_example_test(<name> [RC n] [HEADLESS | X11] [MATCH regex...] [CHECKS ...] COMMAND ...)
# HEADLESS: DISPLAY set empty (the EGL window even where ctest runs with a display); X11: an X
# window inside an Xvfb of the test's own (MEDVIS_WITH_X). Otherwise the suite's environment
# (scripts/test.sh: DISPLAY unset, the EGL window).
function(medvis_example_test name)
  cmake_parse_arguments(arg "HEADLESS;X11" "RC" "MATCH;CHECKS;COMMAND" ${ARGN})
  if(NOT DEFINED arg_RC)
    set(arg_RC 0)
  endif()
  set(checks --rc ${arg_RC})
  foreach(m IN LISTS arg_MATCH)
    list(APPEND checks --match "${m}")
  endforeach()
  set(with_x)
  set(env "PYTHONPATH=${CMAKE_BINARY_DIR}/${MEDVIS_PYTHON_SITE}")
  set(labels "example;image")
  if(arg_HEADLESS)
    list(APPEND env "DISPLAY=") # empty DISPLAY: the EGL window, no X server
    list(APPEND labels headless)
  elseif(arg_X11)
    set(with_x ${MEDVIS_WITH_X})
    list(APPEND labels x11)
  endif()
  add_test(NAME MedVis.Example.${name}
    COMMAND ${with_x} "${MEDVIS_PYTHON_EXECUTABLE}" "${medvis_run}" ${checks} ${arg_CHECKS} -- ${arg_COMMAND})
  set_tests_properties(MedVis.Example.${name} PROPERTIES TIMEOUT 300 LABELS "${labels}"
    ENVIRONMENT "${env}" SKIP_RETURN_CODE ${MEDVIS_SKIP_RETURN_CODE})
endfunction()

foreach(lang IN ITEMS Cxx Python)
  if(lang STREQUAL "Cxx")
    set(prefix "")
    set(windowing "$<TARGET_FILE:MedVisWindowing>")
    set(dicom "$<TARGET_FILE:MedVisDICOMToPNG>")
    set(mesh "$<TARGET_FILE:MedVisMeshInVolume>")
    set(labelmap "$<TARGET_FILE:MedVisLabelMap>")
  else()
    set(prefix "Python")
    set(windowing "${MEDVIS_PYTHON_EXECUTABLE}" "${medvis_example_py}/windowing.py")
    set(dicom "${MEDVIS_PYTHON_EXECUTABLE}" "${medvis_example_py}/dicom_to_png.py")
    set(mesh "${MEDVIS_PYTHON_EXECUTABLE}" "${medvis_example_py}/mesh_in_volume.py")
    set(labelmap "${MEDVIS_PYTHON_EXECUTABLE}" "${medvis_example_py}/label_map.py")
  endif()
  set(o "${medvis_example_out}/${lang}")
  # A preset, then three windows: the counters must not move.
  medvis_example_test(${prefix}Windowing
    MATCH "^soft tissue +W +400 L +40: drew 1" "^bone +W +1800 L +400: drew 1"
          "^lung +W +1500 L +-600: drew 1"
          "preset CT-Soft-Tissue; volume uploads 1 -> 1, transfer function uploads 1 -> 1: unchanged"
    CHECKS --compare "${o}-windowing.png" "${MEDVIS_BASELINE_DIR}/ExampleWindowing.png"
    COMMAND ${windowing} --phantom-size 96 -o "${o}-windowing.png")
  # The real CT series with a preset (Skipped without MEDVIS_DATA_DIR).
  medvis_example_test(${prefix}DICOMToPNG
    MATCH "series 1 of [0-9]+: [0-9]+x[0-9]+x[0-9]+, modality CT" "preset CT-Bone: wrote "
    CHECKS --requires "${MEDVIS_DATA_DIR}/ct-wholebody-tcga-thca"
           --compare "${o}-dicom.png" "${MEDVIS_BASELINE_DIR}/ExampleDICOMToPNG.png"
    COMMAND ${dicom} "${MEDVIS_DATA_DIR}/ct-wholebody-tcga-thca" --size 200 -o "${o}-dicom.png")
  # A label map by thresholds over the phantom (palette colours, an opacity of their own for the
  # small structures), cut open; a missing label file is refused.
  medvis_example_test(${prefix}LabelMap
    MATCH "^labels: 1, 2, 3 \\(3\\)" "wrote .* \\(drew 1, mask uploads 1\\)"
    CHECKS --compare "${o}-labelmap.png" "${MEDVIS_BASELINE_DIR}/ExampleLabelMap.png"
    COMMAND ${labelmap} --phantom-size 96 --snapshot "${o}-labelmap.png")
  medvis_example_test(${prefix}LabelMapMissingFile RC 1
    MATCH "no-such-labels.nii.gz: not a readable file"
    CHECKS --absent "${o}-never.png"
    COMMAND ${labelmap} --phantom-size 32 --labels "${o}-no-such-labels.nii.gz"
            --snapshot "${o}-never.png")
  # Not a DICOM folder: a message and exit code 1, and no output file.
  medvis_example_test(${prefix}DICOMToPNGNoSeries RC 1
    MATCH "no readable DICOM series in .*Presets"
    CHECKS --absent "${o}-never.png"
    COMMAND ${dicom} "${PROJECT_SOURCE_DIR}/Presets" -o "${o}-never.png")
  # The instrument inside the head: composite (in an X window; the Headless twin below through
  # EGL, and the two pictures must be identical) and isosurface.
  medvis_example_test(${prefix}MeshInVolume X11
    MATCH "wrote .* \\(composite, vtkXOpenGLRenderWindow\\)"
    CHECKS --compare "${o}-mesh.png" "${MEDVIS_BASELINE_DIR}/ExampleMeshInVolume.png"
    COMMAND ${mesh} --phantom-size 96 --snapshot "${o}-mesh.png")
  medvis_example_test(${prefix}MeshInVolumeIso
    MATCH "wrote .* \\(isosurface 500 HU, "
    CHECKS --compare "${o}-mesh-iso.png" "${MEDVIS_BASELINE_DIR}/ExampleMeshInVolumeIso.png"
    COMMAND ${mesh} --phantom-size 96 --iso --snapshot "${o}-mesh-iso.png")
  # With DISPLAY empty: the EGL window, the same pictures.
  medvis_example_test(${prefix}MeshInVolumeHeadless HEADLESS
    MATCH "wrote .* \\(composite, ${MEDVIS_HEADLESS_WINDOW}\\)"
    CHECKS --compare "${o}-mesh-egl.png" "${MEDVIS_BASELINE_DIR}/ExampleMeshInVolume.png"
    COMMAND ${mesh} --phantom-size 96 --snapshot "${o}-mesh-egl.png")
  medvis_example_test(${prefix}WindowingHeadless HEADLESS
    MATCH "unchanged" "wrote .* \\(${MEDVIS_HEADLESS_WINDOW}\\)"
    CHECKS --compare "${o}-windowing-egl.png" "${MEDVIS_BASELINE_DIR}/ExampleWindowing.png"
    COMMAND ${windowing} --phantom-size 96 -o "${o}-windowing-egl.png")
  set_tests_properties(MedVis.Example.${prefix}MeshInVolume PROPERTIES
    FIXTURES_SETUP medvis_${lang}_mesh_x11)
  set_tests_properties(MedVis.Example.${prefix}MeshInVolumeHeadless PROPERTIES
    FIXTURES_SETUP medvis_${lang}_mesh_egl)
  add_test(NAME MedVis.Example.${prefix}MeshInVolumeXEqualsEGL
    COMMAND "${MEDVIS_PYTHON_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/compare_png.py"
            "${o}-mesh.png" "${o}-mesh-egl.png" --max-rmse 0 --max-error 0)
  set_tests_properties(MedVis.Example.${prefix}MeshInVolumeXEqualsEGL PROPERTIES
    LABELS "example;x11;image" FIXTURES_REQUIRED "medvis_${lang}_mesh_x11;medvis_${lang}_mesh_egl"
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/${MEDVIS_PYTHON_SITE}")
endforeach()
# Proof that these comparisons catch a wrong picture: the composite mesh scene against the
# isosurface baseline must fail.
medvis_example_test(MeshInVolumeWrongBaselineFails
  CHECKS --compare "${medvis_example_out}/mesh-wrong.png"
                   "${MEDVIS_BASELINE_DIR}/ExampleMeshInVolumeIso.png" --expect-different
  COMMAND "$<TARGET_FILE:MedVisMeshInVolume>" --phantom-size 96
          --snapshot "${medvis_example_out}/mesh-wrong.png")

# Two volumes in one picture (issue 19): a synthetic PET over the head phantom, from Python.
medvis_example_test(PythonFusion
  MATCH "inputs: CT \\(96, 96, 96\\), PET \\(48, 48, 48\\), overlays 1" "wrote .* \\(drew 1, volume uploads 2\\)"
  CHECKS --compare "${medvis_example_out}/fusion-py.png" "${MEDVIS_BASELINE_DIR}/ExampleFusion.png"
  COMMAND "${MEDVIS_PYTHON_EXECUTABLE}" "${medvis_example_py}/fusion.py" --phantom-size 96
          --snapshot "${medvis_example_out}/fusion-py.png")

medvis_example_test(Fusion
  MATCH "inputs: CT \\(96, 96, 96\\), PET \\(48, 48, 48\\), overlays 1" "wrote .* \\(drew 1, volume uploads 2\\)"
  CHECKS --compare "${medvis_example_out}/fusion.png" "${MEDVIS_BASELINE_DIR}/ExampleFusion.png"
  COMMAND "$<TARGET_FILE:MedVisFusion>" --phantom-size 96 --snapshot "${medvis_example_out}/fusion.png")

# --mesh: a surface written as STL and read back (the same picture from C++ and Python).
add_test(NAME MedVis.Example.WriteSTL
  COMMAND "${MEDVIS_PYTHON_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/write_example_mesh.py"
          "${medvis_example_out}/mesh.stl")
set_tests_properties(MedVis.Example.WriteSTL PROPERTIES LABELS "example"
  FIXTURES_SETUP medvis_example_stl)
medvis_example_test(MeshInVolumeSTL
  MATCH "wrote .* \\(composite, "
  CHECKS --compare "${medvis_example_out}/mesh-stl.png" "${MEDVIS_BASELINE_DIR}/ExampleMeshInVolumeSTL.png"
  COMMAND "$<TARGET_FILE:MedVisMeshInVolume>" --phantom-size 96 --mesh "${medvis_example_out}/mesh.stl"
          --snapshot "${medvis_example_out}/mesh-stl.png")
medvis_example_test(PythonMeshInVolumeSTL
  MATCH "wrote .* \\(composite, "
  CHECKS --compare "${medvis_example_out}/mesh-stl-py.png" "${MEDVIS_BASELINE_DIR}/ExampleMeshInVolumeSTL.png"
  COMMAND "${MEDVIS_PYTHON_EXECUTABLE}" "${medvis_example_py}/mesh_in_volume.py" --phantom-size 96
          --mesh "${medvis_example_out}/mesh.stl" --snapshot "${medvis_example_out}/mesh-stl-py.png")
medvis_example_test(MeshInVolumeBadMesh RC 1 MATCH "not .stl, .ply or .obj"
  COMMAND "$<TARGET_FILE:MedVisMeshInVolume>" --mesh "${PROJECT_SOURCE_DIR}/README.md"
          --snapshot "${medvis_example_out}/never.png")
set_tests_properties(MedVis.Example.MeshInVolumeSTL MedVis.Example.PythonMeshInVolumeSTL
  PROPERTIES FIXTURES_REQUIRED medvis_example_stl)

# ---- True geometry by default: a gantry-tilted and an unevenly spaced CT series of a ball,
# written at test time into the build tree (MedVisMakeOddSeries, DCMTK, through the DICOM tests'
# generator MedVisDICOMTestWriter.h), opened by medvis-render, the DICOM examples and the viewer.
# Each picture is measured: the ball's silhouette must be round (principal axes ratio <= 1.03)
# by default and visibly not (>= 1.10) with --raw-geometry. The camera looks from the patient's
# side (azimuth 90), across the tilt's shear.
find_package(DCMTK REQUIRED)
add_executable(MedVisMakeOddSeries MedVisMakeOddSeries.cxx)
target_link_libraries(MedVisMakeOddSeries PRIVATE
  DCMTK::dcmdata DCMTK::dcmjpeg DCMTK::dcmjpls VTK::CommonCore)
target_include_directories(MedVisMakeOddSeries PRIVATE
  "${PROJECT_SOURCE_DIR}/Modules/DICOMSeries/Testing/Cxx")
add_test(NAME MedVis.OddSeries.Generate
  COMMAND MedVisMakeOddSeries "${MEDVIS_ODD_SERIES_DIR}" --tilt 20)
set_tests_properties(MedVis.OddSeries.Generate PROPERTIES LABELS "dicom;geometry"
  FIXTURES_SETUP medvis_odd_series PASS_REGULAR_EXPRESSION "wrote tilted \\(20 deg\\)")

set(medvis_round 1.0 1.03)
set(medvis_not_round 1.10 100)
foreach(lang IN ITEMS Cxx Python)
  if(lang STREQUAL "Cxx")
    set(prefix "")
    set(dicom "$<TARGET_FILE:MedVisDICOMToPNG>")
  else()
    set(prefix "Python")
    set(dicom "${MEDVIS_PYTHON_EXECUTABLE}" "${medvis_example_py}/dicom_to_png.py")
  endif()
  set(o "${medvis_example_out}/${lang}")
  medvis_example_test(${prefix}DICOMToPNGTilted HEADLESS
    MATCH "^geometry: corrected gantry tilt of 20\\.0 deg \\(slices shifted in-plane by up to 28\\.4 mm, resampled to an orthogonal 96x96x40 grid of 1x1x2 mm\\)$"
          "preset CT-Bone: wrote "
    CHECKS --roundness "${o}-tilted.png" ${medvis_round}
    COMMAND ${dicom} "${MEDVIS_ODD_SERIES_DIR}/tilted" --azimuth 90 --size 256 -o "${o}-tilted.png")
  medvis_example_test(${prefix}DICOMToPNGTiltedRaw HEADLESS
    MATCH "^geometry: raw slice stack \\(--raw-geometry\\): gantry tilt of 20\\.0 deg not corrected"
    CHECKS --roundness "${o}-tilted-raw.png" ${medvis_not_round}
    COMMAND ${dicom} "${MEDVIS_ODD_SERIES_DIR}/tilted" --azimuth 90 --size 256 --raw-geometry
            -o "${o}-tilted-raw.png")
  medvis_example_test(${prefix}DICOMToPNGUneven HEADLESS
    MATCH "^geometry: resampled uneven slice spacing 1\\.0-2\\.5 mm to 1\\.0 mm \\(63 -> 81 slices\\)$"
    CHECKS --roundness "${o}-uneven.png" ${medvis_round}
    COMMAND ${dicom} "${MEDVIS_ODD_SERIES_DIR}/uneven" --azimuth 90 --size 256 -o "${o}-uneven.png")
  medvis_example_test(${prefix}DICOMToPNGUnevenRaw HEADLESS
    MATCH "^geometry: raw slice stack \\(--raw-geometry\\): uneven slice spacing 1\\.0-2\\.5 mm not resampled \\(raw stack at the mean 1\\.29 mm\\)$"
    CHECKS --roundness "${o}-uneven-raw.png" ${medvis_not_round}
    COMMAND ${dicom} "${MEDVIS_ODD_SERIES_DIR}/uneven" --azimuth 90 --size 256 --raw-geometry
            -o "${o}-uneven-raw.png")
  foreach(t IN ITEMS Tilted TiltedRaw Uneven UnevenRaw)
    set_tests_properties(MedVis.Example.${prefix}DICOMToPNG${t} PROPERTIES
      FIXTURES_REQUIRED medvis_odd_series LABELS "example;geometry;headless")
  endforeach()
endforeach()

# ---- Soak test of the mapper (bench/soak.cxx, issue 12 part 6): one mapper, random changes every
# frame, GL errors / garbage pixels / background outside the footprint / counters / resident memory
# checked. The full 10,000-frame run is bench/soak.sh; ctest runs 300 frames headless (EGL), and
# proves with injected faults that each kind of check can fail.
add_executable(MedVisSoak "${PROJECT_SOURCE_DIR}/bench/soak.cxx")
target_link_libraries(MedVisSoak PRIVATE
  MedVis::VolumeRaycast $<TARGET_NAME_IF_EXISTS:MedVis::RenderingEGL> VTK::RenderingOpenGL2 VTK::FiltersSources
  VTK::CommonSystem $<TARGET_NAME_IF_EXISTS:VTK::opengl> $<TARGET_NAME_IF_EXISTS:VTK::glad>)
vtk_module_autoinit(TARGETS MedVisSoak MODULES VTK::RenderingOpenGL2)
# Warm-up: the first 50% of the frames (the mapper's 16 compiled shader variants and glibc's
# arenas fill in the first 100-200 frames; the full run's 10% is 1000 frames).
add_test(NAME MedVis.Soak
  COMMAND MedVisSoak --frames 300 --seed 12 --warmup-fraction 0.5 --progress 100
          --report "${CMAKE_BINARY_DIR}/Testing/Temporary/soak-300.md")
set_tests_properties(MedVis.Soak PROPERTIES LABELS "soak;headless" TIMEOUT 400
  ENVIRONMENT "DISPLAY=" PASS_REGULAR_EXPRESSION "soak: passed")
# The same checks on the window's own 8-bit framebuffer (no render pass).
add_test(NAME MedVis.Soak.Plain
  COMMAND MedVisSoak --frames 240 --seed 7 --warmup-fraction 0.5 --plain)
set_tests_properties(MedVis.Soak.Plain PROPERTIES LABELS "soak;headless" TIMEOUT 300
  ENVIRONMENT "DISPLAY=" PASS_REGULAR_EXPRESSION "soak: passed")
# Each check must be able to fail: a GL error during the frame (left for glGetError, or consumed
# by a glGetError inside the frame: only KHR_debug sees it), a NaN inside the footprint, a wrong
# colour outside it, a 1 MiB-per-frame leak after the warm-up (30 MiB over 30 frames). The first
# four isolate their check from the memory one (--max-rss-growth-mb 1e6); each passes only if
# violations of its kind, and no other, were found.
foreach(inject IN ITEMS glerror consumed-glerror garbage background)
  string(REPLACE "consumed-glerror" "glerror" kind "${inject}")
  add_test(NAME MedVis.Soak.Detects.${inject}
    COMMAND MedVisSoak --frames 30 --seed 3 --max-rss-growth-mb 1e6 --inject ${inject}
            --expect-violation ${kind})
endforeach()
add_test(NAME MedVis.Soak.Detects.leak
  COMMAND MedVisSoak --frames 60 --seed 3 --warmup-fraction 0.5 --inject leak
          --expect-violation rss)
set_tests_properties(MedVis.Soak.Detects.glerror MedVis.Soak.Detects.consumed-glerror
  MedVis.Soak.Detects.garbage MedVis.Soak.Detects.background MedVis.Soak.Detects.leak PROPERTIES LABELS "soak;headless"
  TIMEOUT 300 ENVIRONMENT "DISPLAY=" PASS_REGULAR_EXPRESSION "-> ok")

# Fuzzing: the libFuzzer targets of bench/, built with clang and run for a fixed budget.
add_subdirectory(Fuzz)

# The installed medvis wheel in a fresh venv (VTK 9.5 leg: scripts/test-vtk95.sh sets the folders).
set(MEDVIS_WHEEL_FIND_LINKS "" CACHE STRING
  "Folders holding the built medvis wheel and its pinned dependencies (enables MedVis.Wheel.*)")
if(MEDVIS_WHEEL_FIND_LINKS)
  add_subdirectory(Wheel)
endif()

# ---- Style: every tracked C++ file as the project's .clang-format (VTK's style) writes it
# (scripts/format.sh applies it; this test lists the files that differ).
add_test(NAME MedVis.Style.Format COMMAND "${PROJECT_SOURCE_DIR}/scripts/format.sh" --check)
set_tests_properties(MedVis.Style.Format PROPERTIES LABELS "style")

# The ParaView plugin (Plugins/ParaView): built and driven through pvbatch with 1, 2 and 4 ranks
# when ParaView 5.11 is installed, one "Skipped" test otherwise.
include("${PROJECT_SOURCE_DIR}/Plugins/ParaView/Testing/MedVisParaViewTests.cmake")

# All C++ tests share one driver executable. Image tests are registered by hand (not with
# vtk_add_test_cxx) so that several scenes of one source file each get their own test, their
# own baseline in the top-level Testing/Baseline/, and always a -V: a scene without a baseline
# cannot pass silently (MedVisTestHelpers.h turns "not run" into a failure).
set(medvis_cxx_tests
  TestMedVisRaycastScenes.cxx
  TestMedVisRaycastAnalytic.cxx
  TestMedVisRaycastWindowing.cxx
  TestMedVisRaycastBadInput.cxx
  TestMedVisRaycastClipping.cxx
  TestMedVisRaycastCropping.cxx
  TestMedVisRaycastSkipping.cxx
  TestMedVisRaycastSurfaces.cxx
  TestMedVisSurfacesReference.cxx
  TestMedVisRaycastLifetime.cxx
  TestMedVisStress.cxx
  TestMedVisReferenceRaycaster.cxx
  TestMedVisParityVTK.cxx
  TestMedVisRayGeometry.cxx
  TestMedVisHeadPhantomSource.cxx
  TestMedVisImageMetrics.cxx
  TestMedVisAnalyticPhantomSource.cxx
  TestMedVisReferenceSurfaces.cxx
  TestMedVisShadingParityVTK.cxx
  TestMedVisBrickGrid.cxx
  TestMedVisClipPlaneSet.cxx
  TestMedVisRaycastExtremes.cxx
  TestMedVisWorkCounters.cxx
  TestMedVisRaycastMasks.cxx
  TestMedVisLabelBoundaryVTK.cxx
  TestMedVisLabelMapCT.cxx
  TestMedVisRenderToImage.cxx
  TestMedVisImageSampleDistance.cxx
  TestMedVisRaycastComponents.cxx
  TestMedVisRaycastBricking.cxx
  TestMedVisRaycastBrickingLimits.cxx
  TestMedVisRaycastMaskComponents.cxx
  TestMedVisSceneDepthStencil.cxx
  TestMedVisGhostPieces.cxx
  TestMedVisExtremeDepth.cxx
  TestMedVisRaycastOverlays.cxx
  TestMedVisShrinkStackFilter.cxx
  )
vtk_test_cxx_executable(MedVisVolumeRaycastCxxTests medvis_cxx_tests RENDERING_FACTORY)
# The module's private helpers are tested directly; the shared test helpers live in Testing/Cxx.
target_include_directories(MedVisVolumeRaycastCxxTests PRIVATE
  "${CMAKE_CURRENT_SOURCE_DIR}/../.." "${CMAKE_CURRENT_BINARY_DIR}/../..")
target_link_libraries(MedVisVolumeRaycastCxxTests PRIVATE medvis_test_helpers)

set(driver "$<TARGET_FILE:MedVisVolumeRaycastCxxTests>")
set(temporary "${CMAKE_BINARY_DIR}/Testing/Temporary")
file(MAKE_DIRECTORY "${temporary}")
# vtkTesting prints ERROR / "ERR|" lines for VTK errors; a test that did not expect one fails.
set(medvis_fail_regex "ERR\\|;ERROR: In ;Failed Image Test")

# medvis_scene_test(<name> <scene> [BASELINE <png name>] [RMSE <r> MAX <e>] [WILL_FAIL]
#                   [NO_BASELINE] [NUMERIC_PROOF])
# Besides vtkTesting's comparison (threshold 0.05, which lets 1-2% shader errors through), every
# scene with a baseline is compared numerically with it: RMSE and largest channel error over the
# footprint, in 8-bit steps, must stay within the bounds of Testing/Cxx/MedVisImageBounds.cmake (a little
# above the measured error, bench/results/image-bounds.md), or RMSE / MAX when given.
include("${MEDVIS_IMAGE_BOUNDS}")
function(medvis_scene_test name scene)
  cmake_parse_arguments(arg "WILL_FAIL;NO_BASELINE;NUMERIC_PROOF" "BASELINE;RMSE;MAX" "" ${ARGN})
  if(NOT arg_BASELINE)
    set(arg_BASELINE "${name}")
  endif()
  set(valid -V "${MEDVIS_BASELINE_DIR}/${arg_BASELINE}.png")
  if(arg_NO_BASELINE)
    set(valid)
  endif()
  set(bounds)
  if(NOT arg_NO_BASELINE)
    if(NOT DEFINED arg_RMSE OR NOT DEFINED arg_MAX)
      # The scene's own bounds (MedVisImageBounds.cmake); a scene without any is an error.
      medvis_image_bounds(${name} arg_RMSE arg_MAX)
    endif()
    set(bounds -max-rmse ${arg_RMSE} -max-error ${arg_MAX})
  endif()
  # vtkTesting names its output after the baseline: a test borrowing another test's baseline
  # writes into a folder of its own so that it never overwrites that test's fresh image.
  set(output "${temporary}")
  if(NOT arg_BASELINE STREQUAL name)
    set(output "${temporary}/${name}")
    file(MAKE_DIRECTORY "${output}")
  endif()
  add_test(NAME MedVis.Image.${name}
    COMMAND ${driver} TestMedVisRaycastScenes -scene ${scene} ${valid} ${bounds} -T "${output}")
  set_tests_properties(MedVis.Image.${name} PROPERTIES TIMEOUT 120 LABELS "image")
  if(arg_WILL_FAIL)
    # Proof tests: the comparison must run and must reject the image.
    set_tests_properties(MedVis.Image.${name} PROPERTIES WILL_FAIL TRUE)
  elseif(arg_NUMERIC_PROOF)
    # Proof test of the numeric comparison: it must reject the image, vtkTesting must accept it.
    set_tests_properties(MedVis.Image.${name} PROPERTIES
      PASS_REGULAR_EXPRESSION "beyond the numeric bounds" FAIL_REGULAR_EXPRESSION "Failed Image Test")
  else()
    set_tests_properties(MedVis.Image.${name} PROPERTIES FAIL_REGULAR_EXPRESSION "${medvis_fail_regex}")
  endif()
endfunction()

medvis_scene_test(TestMedVisComposite composite)
medvis_scene_test(TestMedVisMaximumIntensity mip)
medvis_scene_test(TestMedVisMinimumIntensity minip)
medvis_scene_test(TestMedVisAverageIntensity average)
medvis_scene_test(TestMedVisAdditive additive)
medvis_scene_test(TestMedVisNearest nearest)
medvis_scene_test(TestMedVisWindow window)
medvis_scene_test(TestMedVisWindowOverrides window-overrides)
medvis_scene_test(TestMedVisCameraInside inside)
medvis_scene_test(TestMedVisParallel parallel)
medvis_scene_test(TestMedVisOpaqueMesh mesh)
medvis_scene_test(TestMedVisObliqueAnisotropic oblique)
# Clip planes (issue 4): keep, cut-away (octant, wedge), 256 planes, a transformed volume, a mesh.
medvis_scene_test(TestMedVisClipKeep clip-keep)
medvis_scene_test(TestMedVisClipCutAway clip-cutaway)
medvis_scene_test(TestMedVisClipWedge clip-wedge)
medvis_scene_test(TestMedVisClipSphere256 clip-sphere)
medvis_scene_test(TestMedVisClipVolumeMatrix clip-volume-matrix)
medvis_scene_test(TestMedVisClipMesh clip-mesh)
# Surfaces (issue 7): shaded composite (headlight; two scene lights), gradient opacity,
# isosurfaces (two values), an isosurface intersecting a mesh.
# These five baselines predate the shading changes of ba013c1 (gradients one-sided at the faces,
# n = -g, headlight along the rays, clamped colour): the pictures differ from them by an RMSE of
# 2.9-12.1/255 (measured), well inside vtkTesting's 0.05 but far from tight. Their numeric
# bounds are the measured error + 10% until the baselines are regenerated (then they can be
# tightened like the others).
medvis_scene_test(TestMedVisShaded shaded)
medvis_scene_test(TestMedVisShadedLights shaded-lights)
medvis_scene_test(TestMedVisGradientOpacity gradient-opacity)
medvis_scene_test(TestMedVisIsoSurface iso)
medvis_scene_test(TestMedVisIsoSurfaceMesh iso-mesh)
# DRR (all tissue; bone window), a 2D transfer function isolating the skull's boundary, an
# isosurface and a shaded composite with clip planes.
medvis_scene_test(TestMedVisDRR drr)
medvis_scene_test(TestMedVisDRRBone drr-bone)
medvis_scene_test(TestMedVisBoundaryTF tf2d)
medvis_scene_test(TestMedVisIsoSurfaceClip iso-clip)
medvis_scene_test(TestMedVisShadedClip shaded-clip)
# Cropping (VTK's cross preset) and slice blending (an oblique slice, windowed, clipped).
medvis_scene_test(TestMedVisCropCross crop-cross)
medvis_scene_test(TestMedVisSliceOblique slice-oblique)
# The same head 1e6 mm from the world origin must give the very same picture.
medvis_scene_test(TestMedVisFarOrigin faraway BASELINE TestMedVisComposite)
# The same head moved by a vtkVolume matrix (rotation + translation) with the camera following.
medvis_scene_test(TestMedVisVolumeMatrix volume-matrix BASELINE TestMedVisComposite)
# A wrong baseline must fail, and so must a missing one (vtkTesting's NOT_RUN is not a pass).
medvis_scene_test(TestMedVisWrongBaselineFails composite BASELINE TestMedVisMaximumIntensity WILL_FAIL RMSE 0.15 MAX 2)
medvis_scene_test(TestMedVisMissingBaselineFails composite NO_BASELINE WILL_FAIL)
medvis_scene_test(TestMedVisAbsentBaselineFileFails composite BASELINE DoesNotExist WILL_FAIL RMSE 0.15 MAX 2)
# The numeric comparison catches what vtkTesting's threshold lets through: the composite scene
# with the opacity unit distance 2% shorter (the opacity-correction exponent 2% too large) must
# pass vtkTesting against the composite baseline and fail the numeric bounds.
medvis_scene_test(TestMedVisNumericCatchesOpacity2pc composite-opacity-2pc
  BASELINE TestMedVisComposite RMSE 0.15 MAX 2 NUMERIC_PROOF)

foreach(test IN ITEMS TestMedVisRaycastAnalytic TestMedVisRaycastWindowing
    TestMedVisRaycastBadInput TestMedVisRaycastClipping TestMedVisRaycastLifetime TestMedVisRayGeometry
    TestMedVisRaycastSkipping TestMedVisRaycastSurfaces TestMedVisSurfacesReference
    TestMedVisHeadPhantomSource TestMedVisImageMetrics TestMedVisAnalyticPhantomSource
    TestMedVisBrickGrid TestMedVisClipPlaneSet TestMedVisRaycastExtremes TestMedVisWorkCounters
    TestMedVisRaycastMasks TestMedVisLabelBoundaryVTK
    TestMedVisRenderToImage TestMedVisImageSampleDistance TestMedVisSceneDepthStencil
    TestMedVisGhostPieces TestMedVisExtremeDepth
    TestMedVisShrinkStackFilter)
  add_test(NAME MedVis.${test} COMMAND ${driver} ${test} -T "${temporary}")
  set_tests_properties(MedVis.${test} PROPERTIES TIMEOUT 180 LABELS "numeric")
endforeach()
# These tests provoke errors on purpose and check them with observers; the rest must be clean.
foreach(test IN ITEMS TestMedVisRaycastAnalytic TestMedVisRaycastLifetime TestMedVisRayGeometry
    TestMedVisRaycastClipping TestMedVisRaycastSkipping
    TestMedVisHeadPhantomSource TestMedVisImageMetrics TestMedVisAnalyticPhantomSource
    TestMedVisBrickGrid TestMedVisClipPlaneSet TestMedVisRaycastExtremes TestMedVisWorkCounters
    TestMedVisRaycastMasks TestMedVisLabelBoundaryVTK
    TestMedVisRenderToImage TestMedVisImageSampleDistance TestMedVisSceneDepthStencil
    TestMedVisGhostPieces TestMedVisExtremeDepth
    TestMedVisShrinkStackFilter)
  set_tests_properties(MedVis.${test} PROPERTIES FAIL_REGULAR_EXPRESSION "${medvis_fail_regex}")
endforeach()

# Cropping and slice blending (issue 15): every preset, slices, grazing rays, clip planes, against
# the reference with the stress suite's bounds; exact equalities (skipping, all-on, extracted VOI).
add_test(NAME MedVis.TestMedVisRaycastCropping
  COMMAND ${driver} TestMedVisRaycastCropping -T "${temporary}")
set_tests_properties(MedVis.TestMedVisRaycastCropping PROPERTIES TIMEOUT 400 LABELS "numeric"
  FAIL_REGULAR_EXPRESSION "${medvis_fail_regex}")

# Multi-component data (issue 15): each group against the reference, and two baseline scenes.
foreach(group IN ITEMS independent dependent surfaces isosurface slice windows skipping bad
    tf2d)
  add_test(NAME MedVis.TestMedVisRaycastComponents.${group}
    COMMAND ${driver} TestMedVisRaycastComponents -group ${group} -T "${temporary}")
  set_tests_properties(MedVis.TestMedVisRaycastComponents.${group} PROPERTIES TIMEOUT 600
    LABELS "numeric" FAIL_REGULAR_EXPRESSION "${medvis_fail_regex}")
endforeach()
# Binary masks and label maps over multi-component data, every mode, against the reference;
# .labels: label maps over dependent components, label gradient opacity and label-aware skipping.
add_test(NAME MedVis.TestMedVisRaycastMaskComponents
  COMMAND ${driver} TestMedVisRaycastMaskComponents -T "${temporary}")
set_tests_properties(MedVis.TestMedVisRaycastMaskComponents PROPERTIES TIMEOUT 300
  LABELS "numeric" FAIL_REGULAR_EXPRESSION "${medvis_fail_regex}")
add_test(NAME MedVis.TestMedVisRaycastMaskComponents.labels
  COMMAND ${driver} TestMedVisRaycastMaskComponents -group labels -T "${temporary}")
set_tests_properties(MedVis.TestMedVisRaycastMaskComponents.labels PROPERTIES TIMEOUT 300
  LABELS "numeric" FAIL_REGULAR_EXPRESSION "${medvis_fail_regex}")
foreach(scene IN ITEMS rgba independent)
  set(name TestMedVisComponents-${scene})
  add_test(NAME MedVis.Image.${name}
    COMMAND ${driver} TestMedVisRaycastComponents -scene ${scene}
      -V "${MEDVIS_BASELINE_DIR}/${name}.png" -T "${temporary}")
  set_tests_properties(MedVis.Image.${name} PROPERTIES TIMEOUT 120 LABELS "image"
    FAIL_REGULAR_EXPRESSION "${medvis_fail_regex}")
endforeach()

# Bricked volumes (issue 16): bricked against one texture (max 1/255) on the phantom, stress
# views and the real CT; a volume beyond GL_MAX_3D_TEXTURE_SIZE against the reference; bad input;
# the real CT 4x beyond the GL limit (beyond).
foreach(group IN ITEMS phantom stress ct limits beyond)
  add_test(NAME MedVis.TestMedVisRaycastBricking.${group}
    COMMAND ${driver} TestMedVisRaycastBricking -group ${group} -data "${MEDVIS_DATA_DIR}"
      -T "${temporary}")
  set_tests_properties(MedVis.TestMedVisRaycastBricking.${group} PROPERTIES TIMEOUT 400
    LABELS "numeric" FAIL_REGULAR_EXPRESSION "${medvis_fail_regex}"
    SKIP_RETURN_CODE ${MEDVIS_SKIP_RETURN_CODE})
endforeach()
# A real volume 4x beyond the GL limit (.beyond): the CT reduced 4x in plane and stacked along z
# to 4x GL_MAX_3D_TEXTURE_SIZE (8339 slices, 273 MB on llvmpipe) in memory; about 1.3 GB at its
# peak (the reference raycaster's float copy included): never beside the other real-scale tests.
set_tests_properties(MedVis.TestMedVisRaycastBricking.beyond PROPERTIES
  RESOURCE_LOCK medvis-real-scale-memory)

# Bad input for bricks (issue 16, item 5): budgets below the coarsest level, axes beyond 2^16,
# one texture beyond 2^31 - 1 bytes: one clear error, nothing drawn, no GL error.
add_test(NAME MedVis.TestMedVisRaycastBrickingLimits
  COMMAND ${driver} TestMedVisRaycastBrickingLimits -T "${temporary}")
set_tests_properties(MedVis.TestMedVisRaycastBrickingLimits PROPERTIES TIMEOUT 300
  LABELS "numeric" FAIL_REGULAR_EXPRESSION "${medvis_fail_regex}")

# The numerical-stability stress suite: every case against the reference raycaster.
add_test(NAME MedVis.Stress COMMAND ${driver} TestMedVisStress -T "${temporary}")
set_tests_properties(MedVis.Stress PROPERTIES TIMEOUT 600 LABELS "stress"
  FAIL_REGULAR_EXPRESSION "${medvis_fail_regex}")
add_test(NAME MedVis.TestMedVisReferenceRaycaster
  COMMAND ${driver} TestMedVisReferenceRaycaster -T "${temporary}")
set_tests_properties(MedVis.TestMedVisReferenceRaycaster PROPERTIES TIMEOUT 300 LABELS "numeric"
  FAIL_REGULAR_EXPRESSION "${medvis_fail_regex}")
# The reference's surface modes (issue 7) against exact answers, and VTK's GPU mapper with
# shading on beside it (informational RMSE, needs a window).
add_test(NAME MedVis.TestMedVisReferenceSurfaces
  COMMAND ${driver} TestMedVisReferenceSurfaces -T "${temporary}")
set_tests_properties(MedVis.TestMedVisReferenceSurfaces PROPERTIES TIMEOUT 300 LABELS "numeric"
  FAIL_REGULAR_EXPRESSION "${medvis_fail_regex}")
add_test(NAME MedVis.ShadingParityVTK COMMAND ${driver} TestMedVisShadingParityVTK -T "${temporary}")
set_tests_properties(MedVis.ShadingParityVTK PROPERTIES TIMEOUT 300 LABELS "numeric"
  FAIL_REGULAR_EXPRESSION "${medvis_fail_regex}")
# Parity with VTK's GPU mapper on the phantoms and the real CT (../shared/data).
add_test(NAME MedVis.ParityVTK
  COMMAND ${driver} TestMedVisParityVTK -data "${MEDVIS_DATA_DIR}" -T "${temporary}")
set_tests_properties(MedVis.ParityVTK PROPERTIES TIMEOUT 400 LABELS "numeric"
  FAIL_REGULAR_EXPRESSION "${medvis_fail_regex}" SKIP_RETURN_CODE ${MEDVIS_SKIP_RETURN_CODE})
# A label map derived from the real CT at test time, over the CT (TestMedVisLabelMapCT.cxx says
# how), against its baseline.
add_test(NAME MedVis.Image.TestMedVisLabelMapCT
  COMMAND ${driver} TestMedVisLabelMapCT -data "${MEDVIS_DATA_DIR}"
    -V "${MEDVIS_BASELINE_DIR}/TestMedVisLabelMapCT.png" -T "${temporary}"
    -max-rmse 0.3 -max-error 4)
set_tests_properties(MedVis.Image.TestMedVisLabelMapCT PROPERTIES TIMEOUT 300 LABELS "image"
  FAIL_REGULAR_EXPRESSION "${medvis_fail_regex}" SKIP_RETURN_CODE ${MEDVIS_SKIP_RETURN_CODE})

# Several inputs in one picture (issue 19): identical inputs against one, against the reference
# (rotated, shifted, differently spaced grids, no overlap, camera inside, clip planes, MIP, MinIP,
# three overlays), shaded inputs against the reference, windowing without uploads, skipping exact (on = off), refused setups; a synthetic PET derived from the
# real CT fused over it (TestMedVisRaycastOverlays.cxx says how) against its baseline and the
# reference.
foreach(group IN ITEMS same reference shading windowing skipping bad)
  add_test(NAME MedVis.TestMedVisRaycastOverlays.${group}
    COMMAND ${driver} TestMedVisRaycastOverlays -group ${group} -T "${temporary}")
  set_tests_properties(MedVis.TestMedVisRaycastOverlays.${group} PROPERTIES TIMEOUT 300
    LABELS "numeric" FAIL_REGULAR_EXPRESSION "${medvis_fail_regex}")
endforeach()
add_test(NAME MedVis.Image.TestMedVisOverlayPETCT
  COMMAND ${driver} TestMedVisRaycastOverlays -group petct -data "${MEDVIS_DATA_DIR}"
    -V "${MEDVIS_BASELINE_DIR}/TestMedVisOverlayPETCT.png" -T "${temporary}"
    -max-rmse 0.3 -max-error 4)
set_tests_properties(MedVis.Image.TestMedVisOverlayPETCT PROPERTIES TIMEOUT 300 LABELS "image"
  FAIL_REGULAR_EXPRESSION "${medvis_fail_regex}" SKIP_RETURN_CODE ${MEDVIS_SKIP_RETURN_CODE})
# The same fusion with both inputs shaded (each its own gradient and material): its baseline and
# the reference.
add_test(NAME MedVis.Image.TestMedVisOverlayPETCTShaded
  COMMAND ${driver} TestMedVisRaycastOverlays -group petct -shade -data "${MEDVIS_DATA_DIR}"
    -V "${MEDVIS_BASELINE_DIR}/TestMedVisOverlayPETCTShaded.png" -T "${temporary}"
    -max-rmse 0.3 -max-error 4)
set_tests_properties(MedVis.Image.TestMedVisOverlayPETCTShaded PROPERTIES TIMEOUT 300
  LABELS "image" FAIL_REGULAR_EXPRESSION "${medvis_fail_regex}"
  SKIP_RETURN_CODE ${MEDVIS_SKIP_RETURN_CODE})

# A representative subset of the image scenes (which run through the EGL window: DISPLAY is
# unset) rendered again in other windows against the SAME baselines, threshold and numeric bounds;
# -window makes each fail unless that window drew it.
# - MedVis.X11.<Scene>: VTK's X window, each in an Xvfb of its own (MEDVIS_WITH_X).
# - MedVis.OSMesa.<Scene>: VTK's OSMesa window (vtkOSOpenGLRenderWindow, Mesa's libOSMesa, no X
#   server and no EGL), chosen with VTK_DEFAULT_OPENGL_WINDOW. Only where VTK is built with OSMesa
#   (pip's VTK 9.4+: the 9.5 leg installs libosmesa6); Debian's 9.1 is not (docs/HEADLESS.md).
set(medvis_window_scenes
  "composite|TestMedVisComposite" "mip|TestMedVisMaximumIntensity"
  "minip|TestMedVisMinimumIntensity" "window|TestMedVisWindow" "mesh|TestMedVisOpaqueMesh"
  "clip-cutaway|TestMedVisClipCutAway")
set(medvis_window_kinds "X11|vtkXOpenGLRenderWindow")
# (Asked of the compiler with VTK's usage requirements: VTK 9.5's config lists its headers in
# file sets, not as include folders of the target.)
include(CheckCXXSymbolExists)
set(CMAKE_REQUIRED_LIBRARIES VTK::RenderingOpenGL2)
set(CMAKE_REQUIRED_QUIET ON)
check_cxx_symbol_exists(VTK_OPENGL_HAS_OSMESA "vtkRenderingOpenGLConfigure.h" MEDVIS_VTK_HAS_OSMESA)
unset(CMAKE_REQUIRED_LIBRARIES)
unset(CMAKE_REQUIRED_QUIET)
if(MEDVIS_VTK_HAS_OSMESA)
  list(APPEND medvis_window_kinds "OSMesa|vtkOSOpenGLRenderWindow")
endif()
foreach(kind IN LISTS medvis_window_kinds)
  string(REPLACE "|" ";" kind "${kind}")
  list(GET kind 0 prefix)
  list(GET kind 1 window_class)
  string(TOLOWER "${prefix}" folder)
  file(MAKE_DIRECTORY "${temporary}/${folder}")
  foreach(pair IN LISTS medvis_window_scenes)
    string(REPLACE "|" ";" pair "${pair}")
    list(GET pair 0 scene)
    list(GET pair 1 baseline)
    string(REPLACE "TestMedVis" "" name "${baseline}")
    medvis_image_bounds(${baseline} max_rmse max_error)
    set(command ${driver} TestMedVisRaycastScenes -scene ${scene}
      -V "${MEDVIS_BASELINE_DIR}/${baseline}.png" -max-rmse ${max_rmse} -max-error ${max_error}
      -window ${window_class} -T "${temporary}/${folder}")
    if(prefix STREQUAL "X11")
      add_test(NAME MedVis.X11.${name} COMMAND ${MEDVIS_WITH_X} ${command})
      set_tests_properties(MedVis.X11.${name} PROPERTIES LABELS "x11;image")
    else()
      add_test(NAME MedVis.${prefix}.${name} COMMAND ${command})
      set_tests_properties(MedVis.${prefix}.${name} PROPERTIES LABELS "osmesa;image;headless"
        ENVIRONMENT "DISPLAY=;VTK_DEFAULT_OPENGL_WINDOW=${window_class}")
    endif()
    set_tests_properties(MedVis.${prefix}.${name} PROPERTIES TIMEOUT 120
      FAIL_REGULAR_EXPRESSION "${medvis_fail_regex}")
  endforeach()
endforeach()

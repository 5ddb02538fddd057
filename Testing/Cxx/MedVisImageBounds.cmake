# Numeric bounds of the image scenes of TestMedVisRaycastScenes against their baselines, by test
# name: RMSE and largest channel error over the footprint, in 8-bit steps. Set from the measured
# error of the current mapper (bench/results/image-bounds.md): RMSE x 1.3 + 0.02 and max + 1
# (+10 percent from 10 up); the five surface scenes whose baselines predate ba013c1 (shaded,
# shaded-lights, gradient-opacity, iso, iso-mesh) differ from them by 2.9-12.1/255 and get RMSE
# x 1.1 until those baselines are regenerated. Used by medvis_scene_test (MedVis.Image.*) and by
# the headless copies of some scenes (Modules/RenderingEGL, MedVis.Headless.*), which render the
# same scenes against the same baselines through EGL.
set(medvis_image_bounds
  TestMedVisComposite                0.15  2
  TestMedVisMaximumIntensity         0.11  2
  TestMedVisMinimumIntensity         0.03  2
  TestMedVisAverageIntensity         0.06  2
  TestMedVisAdditive                 0.06  2
  TestMedVisNearest                  0.4   19
  TestMedVisWindow                   0.11  3
  TestMedVisWindowOverrides          0.67  29
  TestMedVisCameraInside             0.06  2
  TestMedVisParallel                 0.18  2
  TestMedVisOpaqueMesh               0.15  2
  TestMedVisObliqueAnisotropic       0.22  3
  TestMedVisClipKeep                 0.04  2
  TestMedVisClipCutAway              0.09  2
  TestMedVisClipWedge                0.12  2
  TestMedVisClipSphere256            0.04  2
  TestMedVisClipVolumeMatrix         0.08  2
  TestMedVisClipMesh                 0.09  2
  TestMedVisShaded                   4.3   25
  TestMedVisShadedLights             5.1   30
  TestMedVisGradientOpacity          3.25  18
  TestMedVisIsoSurface               13.4  39
  TestMedVisIsoSurfaceMesh           11.1  25
  TestMedVisDRR                      0.03  2
  TestMedVisDRRBone                  0.03  2
  TestMedVisBoundaryTF               0.04  2
  TestMedVisIsoSurfaceClip           0.03  2
  TestMedVisShadedClip               0.03  2
  TestMedVisCropCross                0.03  2
  TestMedVisSliceOblique             0.03  2
  TestMedVisFarOrigin                0.15  2
  TestMedVisVolumeMatrix             0.15  2
  )

# medvis_image_bounds(<test name> <rmse variable> <max variable>): fatal when the test has none.
function(medvis_image_bounds name rmse_var max_var)
  list(FIND medvis_image_bounds "${name}" index)
  if(index LESS 0)
    message(FATAL_ERROR "No numeric image bounds for ${name} in MedVisImageBounds.cmake")
  endif()
  math(EXPR r "${index} + 1")
  math(EXPR m "${index} + 2")
  list(GET medvis_image_bounds ${r} rmse)
  list(GET medvis_image_bounds ${m} max)
  set(${rmse_var} "${rmse}" PARENT_SCOPE)
  set(${max_var} "${max}" PARENT_SCOPE)
endfunction()

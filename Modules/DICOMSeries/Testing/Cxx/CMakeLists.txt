# One driver for the DICOM reader's C++ tests. The generator (MedVisDICOMTestWriter.h) writes
# DICOM files with DCMTK at test time, so the tests link DCMTK's encoders too; the real series
# come from MEDVIS_DATA_DIR (the tests report Skipped, exit code 125, when it is missing).
set(medvis_dicom_tests
  TestMedVisDICOMSeriesGenerated.cxx
  TestMedVisDICOMSeriesBadInput.cxx
  TestMedVisDICOMSeriesRealData.cxx
  TestMedVisDICOMSeriesRender.cxx
  TestMedVisDICOMSurfaceScenes.cxx
  TestMedVisDICOMSliceGeometry.cxx
  TestMedVisDICOMScanner.cxx
  TestMedVisDICOMPixelDecoder.cxx
  TestMedVisDICOMOutputType.cxx
  TestMedVisDICOMResample.cxx
  TestMedVisDICOMSeriesPieces.cxx
  TestMedVisDICOMFusionMR.cxx
  )
vtk_test_cxx_executable(MedVisDICOMSeriesCxxTests medvis_dicom_tests RENDERING_FACTORY)
find_package(DCMTK REQUIRED)
target_link_libraries(MedVisDICOMSeriesCxxTests PRIVATE DCMTK::dcmdata DCMTK::dcmjpeg DCMTK::dcmjpls)
# The shared test helpers (Testing/Cxx: image comparison that cannot pass silently, error
# observer, the 2D transfer function), and the reader's private steps
# ("Private/vtkMedVisDICOM*.h"), which the step tests call directly.
target_link_libraries(MedVisDICOMSeriesCxxTests PRIVATE medvis_test_helpers)
# vtkImageReslice for the MR + MR fusion's moved copy.
target_link_libraries(MedVisDICOMSeriesCxxTests PRIVATE VTK::ImagingCore)
target_include_directories(MedVisDICOMSeriesCxxTests PRIVATE "${PROJECT_SOURCE_DIR}/Modules/DICOMSeries")

set(driver "$<TARGET_FILE:MedVisDICOMSeriesCxxTests>")
set(temporary "${CMAKE_BINARY_DIR}/Testing/Temporary")
set(medvis_dicom_data "${MEDVIS_DATA_DIR}")
file(MAKE_DIRECTORY "${temporary}")
set(medvis_fail_regex "ERR\\|;ERROR: In ;Failed Image Test")

foreach(test IN ITEMS Generated BadInput)
  add_test(NAME MedVis.DICOM.${test}
    COMMAND ${driver} TestMedVisDICOMSeries${test} -T "${temporary}")
  set_tests_properties(MedVis.DICOM.${test} PROPERTIES TIMEOUT 180 LABELS "dicom"
    FAIL_REGULAR_EXPRESSION "CHECK FAILED")
endforeach()
# One test per step of the reader (Private/): small generated inputs, no real data.
foreach(step IN ITEMS SliceGeometry Scanner PixelDecoder OutputType Resample)
  add_test(NAME MedVis.DICOM.Step.${step}
    COMMAND ${driver} TestMedVisDICOM${step} -T "${temporary}")
  set_tests_properties(MedVis.DICOM.Step.${step} PROPERTIES TIMEOUT 60 LABELS "dicom"
    FAIL_REGULAR_EXPRESSION "CHECK FAILED")
endforeach()
# Pieces (issue 17): a piece request reads only its slices, its values equal the whole read's;
# generated series, and the real CT when MEDVIS_DATA_DIR holds it.
add_test(NAME MedVis.DICOM.Pieces
  COMMAND ${driver} TestMedVisDICOMSeriesPieces -D "${medvis_dicom_data}" -T "${temporary}")
set_tests_properties(MedVis.DICOM.Pieces PROPERTIES TIMEOUT 120 LABELS "dicom"
  FAIL_REGULAR_EXPRESSION "CHECK FAILED")
add_test(NAME MedVis.DICOM.RealData
  COMMAND ${driver} TestMedVisDICOMSeriesRealData -D "${medvis_dicom_data}")
set_tests_properties(MedVis.DICOM.RealData PROPERTIES TIMEOUT 300 LABELS "dicom"
  FAIL_REGULAR_EXPRESSION "CHECK FAILED;ERROR: " SKIP_RETURN_CODE ${MEDVIS_SKIP_RETURN_CODE})
# The whole-body CT through our mapper, against a baseline (-V always given: no silent pass).
add_test(NAME MedVis.Image.TestMedVisDICOMWholeBodyBone
  COMMAND ${driver} TestMedVisDICOMSeriesRender -D "${medvis_dicom_data}"
          -V "${MEDVIS_BASELINE_DIR}/TestMedVisDICOMWholeBodyBone.png" -T "${temporary}")
set_tests_properties(MedVis.Image.TestMedVisDICOMWholeBodyBone PROPERTIES TIMEOUT 300
  LABELS "image;dicom" FAIL_REGULAR_EXPRESSION "${medvis_fail_regex}"
  SKIP_RETURN_CODE ${MEDVIS_SKIP_RETURN_CODE})
# The surface modes on the whole-body CT (issue 7), one test and one baseline per scene:
# TestMedVisCT<Name>.png (no digits in the names: scripts/update-baselines.sh lists [A-Za-z]*).
# The 2D transfer function's region (BoundaryTF) comes from the gradient histogram.
foreach(pair IN ITEMS Skin:skin Bone:bone ShadedBone:shaded-bone DRR:drr
    BoundaryTF:tf2d)
  string(REPLACE ":" ";" pair "${pair}")
  list(GET pair 0 name)
  list(GET pair 1 scene)
  add_test(NAME MedVis.Image.TestMedVisCT${name}
    COMMAND ${driver} TestMedVisDICOMSurfaceScenes -scene ${scene} -D "${medvis_dicom_data}"
            -V "${MEDVIS_BASELINE_DIR}/TestMedVisCT${name}.png" -T "${temporary}")
  set_tests_properties(MedVis.Image.TestMedVisCT${name} PROPERTIES TIMEOUT 120
    LABELS "image;dicom" FAIL_REGULAR_EXPRESSION "${medvis_fail_regex}"
    SKIP_RETURN_CODE ${MEDVIS_SKIP_RETURN_CODE})
endforeach()
# MR + MR fusion (issue 19): the MR brain series over a copy of itself moved by a known rigid
# motion and resampled onto another grid (TestMedVisDICOMFusionMR.cxx says how): a geometric
# check that a 5 mm error fails, the fused scene (clip plane, overlay window) against the
# reference and its baseline.
add_test(NAME MedVis.Image.TestMedVisOverlayMRMR
  COMMAND ${driver} TestMedVisDICOMFusionMR -D "${medvis_dicom_data}"
          -V "${MEDVIS_BASELINE_DIR}/TestMedVisOverlayMRMR.png" -T "${temporary}")
set_tests_properties(MedVis.Image.TestMedVisOverlayMRMR PROPERTIES TIMEOUT 300
  LABELS "image;dicom" FAIL_REGULAR_EXPRESSION "${medvis_fail_regex}"
  SKIP_RETURN_CODE ${MEDVIS_SKIP_RETURN_CODE})

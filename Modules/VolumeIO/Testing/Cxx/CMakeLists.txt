# The guarded volume reader: every format read back exactly, and each corruption refused with its
# message (never a crash, never a volume).
set(medvis_volumeio_tests
  TestMedVisVolumeFileReader.cxx
  )
vtk_test_cxx_executable(MedVisVolumeIOCxxTests medvis_volumeio_tests)
target_link_libraries(MedVisVolumeIOCxxTests PRIVATE medvis_test_helpers)
set(temporary "${CMAKE_BINARY_DIR}/Testing/Temporary")
file(MAKE_DIRECTORY "${temporary}")
add_test(NAME MedVis.VolumeIO.Reader
  COMMAND $<TARGET_FILE:MedVisVolumeIOCxxTests> TestMedVisVolumeFileReader -T "${temporary}")
set_tests_properties(MedVis.VolumeIO.Reader PROPERTIES TIMEOUT 120 LABELS "io"
  FAIL_REGULAR_EXPRESSION "check failed")

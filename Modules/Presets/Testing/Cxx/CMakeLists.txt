# The preset library's C++ tests: loading, applying, windowing (function and pixel level), errors.
set(medvis_preset_tests
  TestMedVisPresetLibrary.cxx
  TestMedVisPresetWindowing.cxx
  )
vtk_test_cxx_executable(MedVisPresetsCxxTests medvis_preset_tests RENDERING_FACTORY)
# The shared test helpers (Testing/Cxx: error observer, captures, the head framing).
target_link_libraries(MedVisPresetsCxxTests PRIVATE medvis_test_helpers)

set(driver "$<TARGET_FILE:MedVisPresetsCxxTests>")
set(temporary "${CMAKE_BINARY_DIR}/Testing/Temporary")
file(MAKE_DIRECTORY "${temporary}")
# The tests watch every error they provoke; any other one (or a failed check) fails them.
set(medvis_fail_regex "ERR\\|;ERROR: In ;check failed")
add_test(NAME MedVis.Presets.Library COMMAND ${driver} TestMedVisPresetLibrary -T "${temporary}")
add_test(NAME MedVis.Presets.Windowing COMMAND ${driver} TestMedVisPresetWindowing -T "${temporary}")
set_tests_properties(MedVis.Presets.Library MedVis.Presets.Windowing PROPERTIES
  TIMEOUT 180 LABELS "presets" FAIL_REGULAR_EXPRESSION "${medvis_fail_regex}")

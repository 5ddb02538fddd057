# Headless rendering (label `headless`): these tests run with DISPLAY empty, which the factory
# treats as unset, so that vtkRenderWindow::New() is the EGL window even where ctest itself runs
# with a display. The x11 ones render the same scenes in an X window, each in an Xvfb of its own
# (MEDVIS_WITH_X), against the same baselines.
set(medvis_egl_tests
  TestMedVisEGLRenderWindow.cxx
  )
vtk_test_cxx_executable(MedVisRenderingEGLCxxTests medvis_egl_tests RENDERING_FACTORY)
# The shared test helpers (Testing/Cxx: image comparison that cannot pass silently, error
# observer, captures).
target_link_libraries(MedVisRenderingEGLCxxTests PRIVATE medvis_test_helpers)

set(driver "$<TARGET_FILE:MedVisRenderingEGLCxxTests>")
set(temporary "${CMAKE_BINARY_DIR}/Testing/Temporary")
file(MAKE_DIRECTORY "${temporary}/headless")
set(medvis_fail_regex "ERR\\|;ERROR: In ;Failed Image Test")
set(headless_env "DISPLAY=")

add_test(NAME MedVis.Headless.EGLRenderWindow
  COMMAND ${driver} TestMedVisEGLRenderWindow -mode window -T "${temporary}/headless")
# The multisampled mesh scene: one baseline, rendered under X and through EGL.
add_test(NAME MedVis.Headless.MeshMultisampled
  COMMAND ${driver} TestMedVisEGLRenderWindow -mode msaa
          -V "${MEDVIS_BASELINE_DIR}/TestMedVisMeshMultisampled.png" -T "${temporary}/headless")
add_test(NAME MedVis.X11.MeshMultisampled
  COMMAND ${MEDVIS_WITH_X} ${driver} TestMedVisEGLRenderWindow -mode msaa
          -V "${MEDVIS_BASELINE_DIR}/TestMedVisMeshMultisampled.png" -T "${temporary}")
set_tests_properties(MedVis.Headless.EGLRenderWindow MedVis.Headless.MeshMultisampled
  PROPERTIES ENVIRONMENT "${headless_env}" LABELS "headless" TIMEOUT 180
  FAIL_REGULAR_EXPRESSION "${medvis_fail_regex}")
set_tests_properties(MedVis.X11.MeshMultisampled PROPERTIES LABELS "image;x11" TIMEOUT 120
  FAIL_REGULAR_EXPRESSION "${medvis_fail_regex}")

# No usable EGL display: a clean error, no crash. (1) a device index that does not exist,
# (2) a malformed index, (3) no EGL driver at all (libglvnd finds no vendor library).
foreach(case IN ITEMS
    "NoDevice|MEDVIS_EGL_DEVICE_INDEX=99|EGL device 99 requested"
    "BadDeviceIndex|MEDVIS_EGL_DEVICE_INDEX=first|is not a device index"
    "NoEGLDriver|__EGL_VENDOR_LIBRARY_FILENAMES=${temporary}/headless/none.json|no EGL display could be initialized")
  string(REPLACE "|" ";" case "${case}")
  list(GET case 0 name)
  list(GET case 1 variable)
  list(GET case 2 expected)
  # The test checks that the error it observed says `expected` (and exits non-zero otherwise).
  add_test(NAME MedVis.Headless.${name}
    COMMAND ${driver} TestMedVisEGLRenderWindow -mode errors -expect "${expected}"
            -T "${temporary}/headless")
  set_tests_properties(MedVis.Headless.${name} PROPERTIES
    ENVIRONMENT "${headless_env};${variable}" LABELS "headless" TIMEOUT 60
    FAIL_REGULAR_EXPRESSION "${medvis_fail_regex}")
endforeach()
# (The X window copies of the image scenes, MedVis.X11.<Scene>, are in
# Modules/VolumeRaycast/Testing/Cxx: they apply to every VTK, with or without this module.)

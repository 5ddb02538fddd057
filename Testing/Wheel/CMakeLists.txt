# `pip install` of the medvis wheel (issue 18), in the VTK 9.5 leg only: scripts/test-vtk95.sh
# builds the wheel (scripts/build-wheel.sh) and configures with MEDVIS_WHEEL_FIND_LINKS, the
# folders holding it and the pinned wheels of its dependencies. No network: pip installs with
# --no-index from those folders. A missing wheel fails MedVis.Wheel.Install (never a skip).
set(medvis_wheel_venv "${CMAKE_BINARY_DIR}/Testing/Temporary/wheel-venv")
set(medvis_wheel_temp "${CMAKE_BINARY_DIR}/Testing/Temporary/wheel")
file(MAKE_DIRECTORY "${medvis_wheel_temp}")
set(links)
foreach(dir IN LISTS MEDVIS_WHEEL_FIND_LINKS)
  list(APPEND links --find-links "${dir}")
endforeach()
add_test(NAME MedVis.Wheel.Install
  COMMAND "${MEDVIS_PYTHON_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/wheel_venv.py"
          --venv "${medvis_wheel_venv}"
          --requirements "${PROJECT_SOURCE_DIR}/requirements/wheel-runtime.txt" ${links})
set_tests_properties(MedVis.Wheel.Install PROPERTIES
  FIXTURES_SETUP medvis_wheel_venv LABELS "wheel;python" TIMEOUT 300
  PASS_REGULAR_EXPRESSION "venv ready: ")

# The renders run the venv's interpreter with a clean environment: DISPLAY and PYTHONPATH unset
# (env -u), nothing from the build tree. EGL: VTK's own vtkEGLRenderWindow (VTK 9.4+ falls back to
# it without a display). OSMesa: VTK_DEFAULT_OPENGL_WINDOW picks vtkOSOpenGLRenderWindow (Mesa's
# libOSMesa, package libosmesa6), which must draw the EGL run's picture exactly.
set(medvis_wheel_python "${medvis_wheel_venv}/bin/python")
set(medvis_wheel_args "${CMAKE_CURRENT_SOURCE_DIR}/render_ct.py" --data "${MEDVIS_DATA_DIR}"
  --baseline "${MEDVIS_BASELINE_DIR}/TestMedVisDICOMWholeBodyBone.png")
add_test(NAME MedVis.Wheel.EGL
  COMMAND env -u DISPLAY -u PYTHONPATH -u VTK_DEFAULT_OPENGL_WINDOW "${medvis_wheel_python}"
          ${medvis_wheel_args} --window vtkEGLRenderWindow --temp "${medvis_wheel_temp}/egl"
          --out "${medvis_wheel_temp}/ct-egl.png")
add_test(NAME MedVis.Wheel.OSMesa
  COMMAND env -u DISPLAY -u PYTHONPATH VTK_DEFAULT_OPENGL_WINDOW=vtkOSOpenGLRenderWindow
          "${medvis_wheel_python}" ${medvis_wheel_args} --window vtkOSOpenGLRenderWindow
          --temp "${medvis_wheel_temp}/osmesa" --same-as "${medvis_wheel_temp}/ct-egl.png")
file(MAKE_DIRECTORY "${medvis_wheel_temp}/egl" "${medvis_wheel_temp}/osmesa")
set_tests_properties(MedVis.Wheel.EGL PROPERTIES
  FIXTURES_REQUIRED medvis_wheel_venv FIXTURES_SETUP medvis_wheel_egl_picture)
set_tests_properties(MedVis.Wheel.OSMesa PROPERTIES
  FIXTURES_REQUIRED "medvis_wheel_venv;medvis_wheel_egl_picture")
set_tests_properties(MedVis.Wheel.EGL MedVis.Wheel.OSMesa PROPERTIES
  LABELS "wheel;python;headless;dicom" TIMEOUT 300 SKIP_RETURN_CODE ${MEDVIS_SKIP_RETURN_CODE}
  FAIL_REGULAR_EXPRESSION "ERR\\|;ERROR" PASS_REGULAR_EXPRESSION "passed: vtk")

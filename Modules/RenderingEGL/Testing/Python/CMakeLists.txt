# `import medvis` with DISPLAY empty: vtkRenderWindow() is the EGL window and renders the mapper
# like the X test's baseline.
add_test(NAME MedVis.Headless.Python
  COMMAND "${MEDVIS_PYTHON_EXECUTABLE}" -m pytest -q -p no:cacheprovider
          "${CMAKE_CURRENT_SOURCE_DIR}/test_headless.py"
  WORKING_DIRECTORY "${CMAKE_BINARY_DIR}")
set_tests_properties(MedVis.Headless.Python PROPERTIES
  ENVIRONMENT "DISPLAY=;PYTHONPATH=${CMAKE_BINARY_DIR}/${MEDVIS_PYTHON_SITE};MEDVIS_BASELINE_DIR=${MEDVIS_BASELINE_DIR};MEDVIS_TEMP_DIR=${CMAKE_BINARY_DIR}/Testing/Temporary/headless"
  TIMEOUT 300
  LABELS "headless;python")

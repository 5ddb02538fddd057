# pytest of the wrapped preset library with Debian's interpreter, `medvis` from the build tree.
add_test(NAME MedVis.Presets.Python
  COMMAND "${MEDVIS_PYTHON_EXECUTABLE}" -m pytest -q -rs -p no:cacheprovider
          "${CMAKE_CURRENT_SOURCE_DIR}"
  WORKING_DIRECTORY "${CMAKE_BINARY_DIR}")
set_tests_properties(MedVis.Presets.Python PROPERTIES
  ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/${MEDVIS_PYTHON_SITE}"
  TIMEOUT 120 LABELS "python;presets")

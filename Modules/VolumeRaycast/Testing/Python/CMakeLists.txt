# pytest with Debian's interpreter (vtk_add_test_python needs a VTK::vtkpython target that Debian
# does not export). The package is imported from the build tree.
add_test(NAME MedVis.Python
  COMMAND "${MEDVIS_PYTHON_EXECUTABLE}" -m pytest -q -p no:cacheprovider
          "${CMAKE_CURRENT_SOURCE_DIR}"
  WORKING_DIRECTORY "${CMAKE_BINARY_DIR}")
set_tests_properties(MedVis.Python PROPERTIES
  ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/${MEDVIS_PYTHON_SITE};MEDVIS_BASELINE_DIR=${MEDVIS_BASELINE_DIR};MEDVIS_TEMP_DIR=${CMAKE_BINARY_DIR}/Testing/Temporary"
  TIMEOUT 300
  LABELS "python")

# Issue 16's real scale through the package: the CT stacked 8x along z in memory (512x512x2152,
# 1.1 GB), bricked with no setting, one copy against the 1x CT, and the CT reduced 4x in plane and
# stacked to 4x GL_MAX_3D_TEXTURE_SIZE (stacked_ct.py says what). Its own entry, headless (DISPLAY
# empty: the EGL window): about 70 s and 3 GB of memory here (2 cores).
add_test(NAME MedVis.Python.StackedCT
  COMMAND "${MEDVIS_PYTHON_EXECUTABLE}" -m pytest -q -s -p no:cacheprovider
          "${CMAKE_CURRENT_SOURCE_DIR}/stacked_ct.py"
  WORKING_DIRECTORY "${CMAKE_BINARY_DIR}")
set_tests_properties(MedVis.Python.StackedCT PROPERTIES
  ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/${MEDVIS_PYTHON_SITE};MEDVIS_DATA_DIR=${MEDVIS_DATA_DIR};DISPLAY="
  TIMEOUT 600
  # About 3 GB at its peak: never beside the other real-scale test (MedVis.Render.CTStack8).
  RESOURCE_LOCK medvis-real-scale-memory
  LABELS "python;headless")

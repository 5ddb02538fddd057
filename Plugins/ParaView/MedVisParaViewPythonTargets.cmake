# Debian's ParaView CMake config imports the files of python3-paraview (the Python modules
# VTK::vtk*Python and ParaView::*Python, the pvpython program) and stops with an error when they
# are absent. python3-paraview cannot be installed beside python3-vtk9 (both ship `vtkmodules`;
# scripts/install-deps.sh unpacks it privately instead), and the plugin uses none of those files.
# When they are absent, the three import files concerned are read here, their existence check
# dropped, and the copies included first: the config then finds every target defined and skips
# its own copy. The targets are the same, pointing where Debian would install them.
if(EXISTS "/usr/lib/python3/dist-packages/paraview/simple.py")
  return() # python3-paraview is installed: nothing to do
endif()
set(medvis_paraview_cmake_dir "${ParaView_DIR}")
if(NOT medvis_paraview_cmake_dir)
  set(medvis_paraview_cmake_dir "/usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/paraview-5.11")
endif()
foreach(name IN ITEMS vtk/VTKPython-targets ParaViewPython-targets ParaViewTools-targets)
  set(original "${medvis_paraview_cmake_dir}/${name}.cmake")
  if(NOT EXISTS "${original}")
    continue()
  endif()
  get_filename_component(original_dir "${original}" DIRECTORY)
  file(READ "${original}" content)
  string(REPLACE "\${CMAKE_CURRENT_LIST_FILE}" "${original}" content "${content}")
  string(REPLACE "\${CMAKE_CURRENT_LIST_DIR}" "${original_dir}" content "${content}")
  string(REPLACE "foreach(_cmake_target IN LISTS _cmake_import_check_targets)"
    "foreach(_cmake_target IN LISTS _medvis_no_existence_check)" content "${content}")
  get_filename_component(copy_name "${name}" NAME)
  set(copy "${CMAKE_BINARY_DIR}/medvis-paraview-targets/${copy_name}.cmake")
  file(WRITE "${copy}" "${content}")
  include("${copy}")
endforeach()

# The wrapping hierarchy files of ParaView's VTK modules are python3-paraview's too: point the
# modules at the private copy (called after find_package(ParaView)).
set(MEDVIS_PARAVIEW_PYTHON_PREFIX "/opt/medvis-paraview" CACHE PATH
  "Where scripts/install-deps.sh unpacked python3-paraview (not installed: it conflicts with python3-vtk9)")
function(medvis_paraview_use_private_hierarchies)
  get_property(targets DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}" PROPERTY IMPORTED_TARGETS)
  set(missing)
  foreach(target IN LISTS targets)
    get_property(hierarchy TARGET "${target}" PROPERTY "INTERFACE_vtk_module_hierarchy")
    if(NOT hierarchy OR EXISTS "${hierarchy}")
      continue()
    endif()
    set(private "${MEDVIS_PARAVIEW_PYTHON_PREFIX}${hierarchy}")
    if(EXISTS "${private}")
      set_property(TARGET "${target}" PROPERTY "INTERFACE_vtk_module_hierarchy" "${private}")
    else()
      list(APPEND missing "${hierarchy}")
    endif()
  endforeach()
  if(missing)
    list(GET missing 0 first)
    message(FATAL_ERROR "ParaView's wrapping hierarchy files are missing (${first}, ...): they "
      "come with python3-paraview; scripts/install-deps.sh unpacks it into "
      "MEDVIS_PARAVIEW_PYTHON_PREFIX (${MEDVIS_PARAVIEW_PYTHON_PREFIX}).")
  endif()
endfunction()

set(classes
  vtkMedVisPresetLibrary)

# The preset files live in the top-level Presets/ folder (data, not code). The library finds them
# in the source tree when run from the build tree, and beside itself once installed.
# (Relative to this folder, not PROJECT_SOURCE_DIR: the ParaView plugin builds this module from
# its own CMake project.)
get_filename_component(MEDVIS_PRESET_SOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../../Presets" ABSOLUTE)
if(DEFINED MEDVIS_PRESET_DESTINATION) # (the wheel's: medvis/presets, beside the library)
  set(medvis_preset_destination "${MEDVIS_PRESET_DESTINATION}")
else()
  set(medvis_preset_destination "${CMAKE_INSTALL_DATADIR}/medvis/presets")
endif()
set(MEDVIS_PRESET_INSTALL_DIR "${CMAKE_INSTALL_PREFIX}/${medvis_preset_destination}")
file(RELATIVE_PATH MEDVIS_PRESET_RELATIVE_INSTALL_DIR
  "${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR}"
  "${CMAKE_INSTALL_PREFIX}/${medvis_preset_destination}")
configure_file(vtkMedVisPresetPaths.h.in
  "${CMAKE_CURRENT_BINARY_DIR}/vtkMedVisPresetPaths.h" @ONLY)

vtk_module_add_module(MedVis::Presets
  CLASSES         ${classes}
  PRIVATE_HEADERS "${CMAKE_CURRENT_BINARY_DIR}/vtkMedVisPresetPaths.h")

file(GLOB medvis_preset_files CONFIGURE_DEPENDS "${MEDVIS_PRESET_SOURCE_DIR}/*.json")
install(FILES ${medvis_preset_files}
  DESTINATION "${medvis_preset_destination}"
  COMPONENT runtime)

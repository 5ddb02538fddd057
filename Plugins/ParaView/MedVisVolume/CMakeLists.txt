# The plugin: the project's VolumeRaycast module (its vtk.module and sources, unchanged) and the
# representation module, client-server wrapped, with the representation's proxy XML.
paraview_add_plugin(MedVisVolume
  REQUIRED_ON_SERVER
  VERSION           "${PROJECT_VERSION}"
  MODULES           MedVis::VolumeRaycast MedVis::ParaViewVolume
  MODULE_FILES      "${MEDVIS_SOURCE_DIR}/Modules/VolumeRaycast/vtk.module"
                    "${CMAKE_CURRENT_SOURCE_DIR}/Representation/vtk.module"
  XML_DOCUMENTATION OFF)

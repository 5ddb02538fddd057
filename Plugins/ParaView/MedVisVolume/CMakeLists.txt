# The plugin: the project's VolumeRaycast, Presets and DICOMSeries modules (their vtk.module and sources,
# unchanged; DICOMSeries links DCMTK privately) and the representation module, client-server
# wrapped, with the proxy XML of the representation, the head phantom and the DICOM reader.
paraview_add_plugin(MedVisVolume
  REQUIRED_ON_SERVER
  VERSION           "${PROJECT_VERSION}"
  MODULES           MedVis::VolumeRaycast MedVis::Presets MedVis::DICOMSeries
                    MedVis::ParaViewVolume
  MODULE_FILES      "${MEDVIS_SOURCE_DIR}/Modules/VolumeRaycast/vtk.module"
                    "${MEDVIS_SOURCE_DIR}/Modules/Presets/vtk.module"
                    "${MEDVIS_SOURCE_DIR}/Modules/DICOMSeries/vtk.module"
                    "${CMAKE_CURRENT_SOURCE_DIR}/Representation/vtk.module"
  # The modules' own Testing/ folders belong to the standalone build (they use its helpers, e.g.
  # MedVisImageBounds.cmake); BUILD_TESTING OFF does not keep vtk_module_build out of them once
  # every TEST_DEPENDS module is found in ParaView's VTK (MedVis::RenderingEGL is only optional).
  MODULE_ARGS       TEST_DIRECTORY_NAME NONE
  XML_DOCUMENTATION OFF)

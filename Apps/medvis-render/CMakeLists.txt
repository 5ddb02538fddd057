add_executable(medvis-render medvis-render.cxx)
target_link_libraries(medvis-render PRIVATE
  MedVis::Presets MedVis::DICOMSeries MedVis::VolumeIO MedVis::VolumeRaycast $<TARGET_NAME_IF_EXISTS:MedVis::RenderingEGL>
  VTK::RenderingOpenGL2 VTK::RenderingCore VTK::IOImage VTK::CommonDataModel
  VTK::CommonSystem)
vtk_module_autoinit(TARGETS medvis-render MODULES VTK::RenderingOpenGL2)
install(TARGETS medvis-render RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}" COMPONENT runtime)

if(BUILD_TESTING)
  add_subdirectory(Testing)
endif()

# Runnable examples. The C++ ones are built with the project (so they cannot rot) and installed;
# the Python ones run with /usr/bin/python3 once the package is on PYTHONPATH.
set(medvis_examples
  MedVisRenderPhantom
  MedVisMinimalExample)
foreach(example IN LISTS medvis_examples)
  add_executable(${example} Cxx/${example}.cxx)
  target_link_libraries(${example} PRIVATE
    MedVis::VolumeRaycast $<TARGET_NAME_IF_EXISTS:MedVis::RenderingEGL> VTK::RenderingOpenGL2 VTK::IOImage VTK::ImagingCore VTK::CommonSystem)
  vtk_module_autoinit(TARGETS ${example} MODULES VTK::RenderingOpenGL2)
endforeach()
# The clip-plane example drives a clip plane with a 3D widget.
add_executable(MedVisClipPlaneWidget Cxx/MedVisClipPlaneWidget.cxx)
target_link_libraries(MedVisClipPlaneWidget PRIVATE
  MedVis::VolumeRaycast $<TARGET_NAME_IF_EXISTS:MedVis::RenderingEGL> VTK::RenderingOpenGL2 VTK::InteractionWidgets VTK::InteractionStyle
  VTK::IOImage)
vtk_module_autoinit(TARGETS MedVisClipPlaneWidget
  MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle VTK::InteractionWidgets)
# The cropping example drives the cropping region planes with a vtkBoxWidget2.
add_executable(MedVisCroppingBoxWidget Cxx/MedVisCroppingBoxWidget.cxx)
target_link_libraries(MedVisCroppingBoxWidget PRIVATE
  MedVis::VolumeRaycast $<TARGET_NAME_IF_EXISTS:MedVis::RenderingEGL> VTK::RenderingOpenGL2 VTK::InteractionWidgets VTK::InteractionStyle
  VTK::IOImage)
vtk_module_autoinit(TARGETS MedVisCroppingBoxWidget
  MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle VTK::InteractionWidgets)
# A label map over the phantom (thresholds, or a label file through MedVis::VolumeIO).
add_executable(MedVisLabelMap Cxx/MedVisLabelMap.cxx)
target_link_libraries(MedVisLabelMap PRIVATE
  MedVis::VolumeRaycast MedVis::VolumeIO $<TARGET_NAME_IF_EXISTS:MedVis::RenderingEGL> VTK::RenderingOpenGL2 VTK::IOImage
  VTK::InteractionStyle)
vtk_module_autoinit(TARGETS MedVisLabelMap MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle)
# Two volumes in one picture: a synthetic PET over the phantom (the overlays of issue 19).
add_executable(MedVisFusion Cxx/MedVisFusion.cxx)
target_link_libraries(MedVisFusion PRIVATE
  MedVis::VolumeRaycast $<TARGET_NAME_IF_EXISTS:MedVis::RenderingEGL> VTK::RenderingOpenGL2 VTK::IOImage
  VTK::InteractionStyle VTK::CommonTransforms)
vtk_module_autoinit(TARGETS MedVisFusion MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle)
install(TARGETS MedVisRenderPhantom RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}" COMPONENT runtime)

# Windowing, DICOM to PNG and a mesh inside the volume. With DISPLAY unset or empty
# vtkRenderWindow::New() gives an EGL window (no X server needed): ours through
# MedVis::RenderingEGL on VTK 9.1, VTK's own vtkEGLRenderWindow on 9.4+ (where the module is not
# built: every example links it only if it exists).
find_package(VTK 9.1 REQUIRED COMPONENTS IOGeometry IOPLY)
add_executable(MedVisWindowing Cxx/MedVisWindowing.cxx)
target_link_libraries(MedVisWindowing PRIVATE
  MedVis::VolumeRaycast MedVis::Presets $<TARGET_NAME_IF_EXISTS:MedVis::RenderingEGL>
  VTK::RenderingOpenGL2 VTK::FiltersCore VTK::IOImage)
add_executable(MedVisDICOMToPNG Cxx/MedVisDICOMToPNG.cxx)
target_link_libraries(MedVisDICOMToPNG PRIVATE
  MedVis::VolumeRaycast MedVis::Presets MedVis::DICOMSeries $<TARGET_NAME_IF_EXISTS:MedVis::RenderingEGL>
  VTK::RenderingOpenGL2 VTK::IOImage)
add_executable(MedVisMeshInVolume Cxx/MedVisMeshInVolume.cxx)
target_link_libraries(MedVisMeshInVolume PRIVATE
  MedVis::VolumeRaycast $<TARGET_NAME_IF_EXISTS:MedVis::RenderingEGL>
  VTK::RenderingOpenGL2 VTK::FiltersCore VTK::FiltersSources VTK::IOGeometry VTK::IOPLY
  VTK::IOImage VTK::InteractionStyle)
vtk_module_autoinit(TARGETS MedVisWindowing MedVisDICOMToPNG MODULES VTK::RenderingOpenGL2)
vtk_module_autoinit(TARGETS MedVisMeshInVolume
  MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle)

# medvis-viewer: a Qt 5 desktop viewer (QVTKOpenGLNativeWidget) on vtkMedVisRaycastMapper.
# Its VTK components and Qt are found in the top-level CMakeLists.txt (MEDVIS_BUILD_VIEWER).
if(NOT MEDVIS_BUILD_VIEWER)
  return()
endif()

set(CMAKE_AUTOMOC ON)
find_package(X11 REQUIRED) # the display check before QApplication (MedVisDisplayCheck)
set(medvis_viewer_sources
  main.cxx
  MedVisViewerWindow.cxx
  MedVisDataLoader.cxx
  MedVisSeriesChooserDialog.cxx
  MedVisHistogram.cxx
  MedVisTransferFunctionEditor.cxx
  MedVisClipPlaneManager.cxx
  MedVisLabelPanel.cxx
  MedVisOverlayPanel.cxx
  MedVisTriPlanarSlices.cxx
  MedVisPresetAdapter.cxx
  MedVisScreenshot.cxx
  MedVisDisplayCheck.cxx
  MedVisSelfTest.cxx
  vtkMedVisViewerInteractorStyle.cxx)
add_executable(medvis-viewer ${medvis_viewer_sources})
target_link_libraries(medvis-viewer PRIVATE
  MedVis::VolumeRaycast MedVis::DICOMSeries MedVis::VolumeIO
  VTK::GUISupportQt VTK::IOXML VTK::IOGeometry VTK::IOPLY VTK::IOImage VTK::InteractionWidgets
  VTK::InteractionStyle VTK::RenderingAnnotation VTK::RenderingFreeType VTK::RenderingImage
  VTK::RenderingOpenGL2 VTK::RenderingVolume VTK::ImagingCore VTK::FiltersSources
  VTK::FiltersGeneral VTK::FiltersCore VTK::CommonTransforms
  Qt5::Widgets Qt5::OpenGL X11::X11)
# The preset menu reads MedVis::Presets when that module is part of the build; without it the
# menu says so (one adapter class hides the difference).
if(TARGET MedVis::Presets)
  target_link_libraries(medvis-viewer PRIVATE MedVis::Presets)
  target_compile_definitions(medvis-viewer PRIVATE MEDVIS_VIEWER_HAVE_PRESETS=1)
  set(medvis_viewer_presets ON)
else()
  set(medvis_viewer_presets OFF)
endif()
vtk_module_autoinit(TARGETS medvis-viewer MODULES
  VTK::RenderingOpenGL2 VTK::InteractionStyle VTK::RenderingFreeType)
install(TARGETS medvis-viewer RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}" COMPONENT runtime)

if(BUILD_TESTING)
  add_subdirectory(Testing)
endif()

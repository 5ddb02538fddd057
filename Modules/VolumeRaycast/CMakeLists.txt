set(classes
  vtkMedVisAnalyticPhantomSource
  vtkMedVisGradientHistogram
  vtkMedVisHeadPhantomSource
  vtkMedVisImageMetrics
  vtkMedVisRaycastMapper
  vtkMedVisReferenceRaycaster)

# Every GLSL file lives in the top-level Shaders/ folder and is embedded at build time
# (no shader source in C++ string literals). Symbols carry the medvis_ prefix because
# vtk_encode_string makes them global.
set(shaders
  medvis_raycast_vs
  medvis_raycast_fs)
set(shader_sources)
set(shader_headers)
foreach(shader IN LISTS shaders)
  vtk_encode_string(
    INPUT         "${MEDVIS_SHADER_DIR}/${shader}.glsl"
    NAME          "${shader}"
    EXPORT_SYMBOL "VTKMEDVISVOLUMERAYCAST_NO_EXPORT"
    EXPORT_HEADER "vtkMedVisVolumeRaycastModule.h"
    HEADER_OUTPUT header
    SOURCE_OUTPUT source)
  list(APPEND shader_sources "${source}")
  list(APPEND shader_headers "${header}")
endforeach()

vtk_module_add_module(MedVis::VolumeRaycast
  CLASSES         ${classes}
  SOURCES         ${shader_sources} vtkMedVisRayGeometry.cxx vtkMedVisClassification.cxx
                  vtkMedVisBrickGrid.cxx vtkMedVisClipPlanes.cxx vtkMedVisShading.cxx
                  vtkMedVisRaycastProgram.cxx Private/vtkMedVisShaderSource.cxx
  PRIVATE_HEADERS ${shader_headers} vtkMedVisRayGeometry.h vtkMedVisClassification.h
                  vtkMedVisBrickGrid.h vtkMedVisClipPlanes.h vtkMedVisShading.h
                  vtkMedVisGLResourceGuard.h vtkMedVisRaycastProgram.h
                  Private/vtkMedVisShaderSource.h)

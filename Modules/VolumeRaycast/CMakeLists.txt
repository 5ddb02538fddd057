set(classes
  vtkMedVisAnalyticPhantomSource
  vtkMedVisGradientHistogram
  vtkMedVisHeadPhantomSource
  vtkMedVisImageMetrics
  vtkMedVisLabelPalette
  vtkMedVisRaycastMapper
  vtkMedVisReferenceRaycaster
  vtkMedVisShrinkStackFilter)

# Every GLSL file lives in the top-level Shaders/ folder and is embedded at build time
# (no shader source in C++ string literals). Symbols carry the medvis_ prefix because
# vtk_encode_string makes them global. medvis_raycast_fs holds the ray loop; the other
# medvis_raycast_* parts are joined into it at its //MEDVIS:: tags (Private/vtkMedVisShaderSource).
set(shaders
  medvis_raycast_vs
  medvis_raycast_fs
  medvis_raycast_common
  medvis_raycast_mask
  medvis_raycast_clipping
  medvis_raycast_cropping
  medvis_raycast_bricks
  medvis_raycast_shading
  medvis_raycast_composite
  medvis_raycast_mip
  medvis_raycast_average
  medvis_raycast_additive
  medvis_raycast_isosurface
  medvis_raycast_drr
  medvis_raycast_slice
  medvis_raycast_components
  medvis_raycast_atlas
  medvis_raycast_pieces
  medvis_raycast_overlays
  medvis_proxy_vs
  medvis_proxy_fs
  medvis_upscale_fs)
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

# The mapper's stages and helpers: private headers in Private/, not wrapped, not installed.
set(private_classes
  vtkMedVisBrickAtlas
  vtkMedVisBrickGrid
  vtkMedVisBrickProxy
  vtkMedVisBrickResidency
  vtkMedVisBrickPyramid
  vtkMedVisClassification
  vtkMedVisClipPlanes
  vtkMedVisCropping
  vtkMedVisComponents
  vtkMedVisFrameTimer
  vtkMedVisGLResourceRegistry
  vtkMedVisGLStateGuard
  vtkMedVisGhostExtent
  vtkMedVisLabelBricks
  vtkMedVisLookupTexture
  vtkMedVisMask
  vtkMedVisMaskTexture
  vtkMedVisMaskUniforms
  vtkMedVisOffscreenTarget
  vtkMedVisOverlays
  vtkMedVisOverlayTextures
  vtkMedVisOverlayBricks
  vtkMedVisParallelFor
  vtkMedVisRaycastProgram
  vtkMedVisRaycastUniforms
  vtkMedVisRayGeometry
  vtkMedVisReferenceComponents
  vtkMedVisReferenceOverlays
  vtkMedVisRenderRequest
  vtkMedVisSceneDepth
  vtkMedVisShaderSource
  vtkMedVisShaderVariantCache
  vtkMedVisShading
  vtkMedVisSlicePlane
  vtkMedVisTransferFunction2D
  vtkMedVisVolumeTexture
  vtkMedVisWorkCounters)
set(private_sources)
set(private_headers Private/vtkMedVisGLResourceGuard.h Private/vtkMedVisOpenGL.h)
foreach(class IN LISTS private_classes)
  list(APPEND private_sources "Private/${class}.cxx")
  list(APPEND private_headers "Private/${class}.h")
endforeach()

vtk_module_add_module(MedVis::VolumeRaycast
  CLASSES         ${classes}
  SOURCES         ${shader_sources} ${private_sources}
  PRIVATE_HEADERS ${shader_headers} ${private_headers})

set(classes
  vtkMedVisEGLRenderWindow
  vtkMedVisHeadlessFactory)

vtk_module_add_module(MedVis::RenderingEGL
  CLASSES ${classes})

# Debian's VTK 9.1 is built for X only (no VTK_OPENGL_HAS_EGL): the EGL context is ours, linked
# against libglvnd's libEGL (package libegl-dev), which dispatches to Mesa or the NVIDIA driver.
vtk_module_find_package(PACKAGE OpenGL COMPONENTS EGL)
vtk_module_link(MedVis::RenderingEGL PRIVATE OpenGL::EGL)

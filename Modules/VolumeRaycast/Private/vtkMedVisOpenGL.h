/**
 * @file   vtkMedVisOpenGL.h
 * @brief  The one place that picks VTK's OpenGL loader: GLEW up to VTK 9.3, glad from 9.4.
 *
 * VTK 9.4 replaced GLEW (`vtk_glew.h`, `GLEW_VERSION_3_3`, `GLEW_ARB_*`) with glad
 * (`vtk_glad.h`, `GLAD_GL_VERSION_3_3`, `GLAD_GL_ARB_*`); the GL entry points themselves keep
 * their names. Every file of ours that calls GL includes this header instead of either loader
 * and asks for versions and extensions through the MEDVIS_GL_HAS_* macros below, so the same
 * source builds against Debian's VTK 9.1 and pip's VTK 9.5 (issue 18). It does not load
 * anything: the render window has done that before any of our code runs (the EGL window's own
 * loader call is in Modules/RenderingEGL). Costs nothing at run time (macros and a flag read).
 */
#ifndef vtkMedVisOpenGL_h
#define vtkMedVisOpenGL_h

#include "vtkVersionMacros.h"

#if VTK_VERSION_NUMBER >= VTK_VERSION_CHECK(9, 4, 0)
#include "vtk_glad.h" // IWYU pragma: export
#define MEDVIS_GL_HAS_VERSION_3_3 (GLAD_GL_VERSION_3_3 != 0)
#define MEDVIS_GL_HAS_ARB_timer_query (GLAD_GL_ARB_timer_query != 0)
#define MEDVIS_GL_HAS_ARB_shader_storage_buffer_object                                             \
  (GLAD_GL_ARB_shader_storage_buffer_object != 0)
#define MEDVIS_GL_HAS_VERSION_4_3 (GLAD_GL_VERSION_4_3 != 0)
#define MEDVIS_GL_HAS_ARB_copy_image (GLAD_GL_ARB_copy_image != 0)
#else
#include "vtk_glew.h" // IWYU pragma: export
#define MEDVIS_GL_HAS_VERSION_3_3 (GLEW_VERSION_3_3 != 0)
#define MEDVIS_GL_HAS_ARB_timer_query (GLEW_ARB_timer_query != 0)
#define MEDVIS_GL_HAS_ARB_shader_storage_buffer_object (GLEW_ARB_shader_storage_buffer_object != 0)
#define MEDVIS_GL_HAS_VERSION_4_3 (GLEW_VERSION_4_3 != 0)
#define MEDVIS_GL_HAS_ARB_copy_image (GLEW_ARB_copy_image != 0)
#endif

#endif
// VTK-HeaderTest-Exclude: vtkMedVisOpenGL.h

#include "Private/vtkMedVisShaderSource.h"

#include "medvis_proxy_fs.h"
#include "medvis_proxy_vs.h"
#include "medvis_raycast_additive.h"
#include "medvis_raycast_atlas.h"
#include "medvis_raycast_average.h"
#include "medvis_raycast_bricks.h"
#include "medvis_raycast_clipping.h"
#include "medvis_raycast_common.h"
#include "medvis_raycast_components.h"
#include "medvis_raycast_composite.h"
#include "medvis_raycast_cropping.h"
#include "medvis_raycast_drr.h"
#include "medvis_raycast_fs.h"
#include "medvis_raycast_isosurface.h"
#include "medvis_raycast_mask.h"
#include "medvis_raycast_mip.h"
#include "medvis_raycast_overlays.h"
#include "medvis_raycast_pieces.h"
#include "medvis_raycast_shading.h"
#include "medvis_raycast_slice.h"
#include "medvis_raycast_vs.h"

#include "Private/vtkMedVisCropping.h" // CropMaxSegments
#include "vtkMedVisRaycastMapper.h"    // WorkCounters
#include "vtkShaderProgram.h"

#include <sstream>

namespace
{
// raycast::ProxyNone as a GLSL literal that reads back as the very same float.
std::string ProxyNoneLiteral()
{
  std::ostringstream s;
  s.precision(9);
  s << std::scientific << medvis::raycast::ProxyNone;
  return s.str();
}

// Our shaders' system header: desktop GLSL 1.50 (OpenGL 3.2 core, the least the EGL and the X
// windows create). The shaders use `texture()`, `in`/`out` and no precision qualifiers, so the
// version line is all they need of what VTK's cache would insert.
const char* const SystemHeader = "#version 150\n";
}

namespace medvis
{
unsigned int ResolveVTKTags(std::string& vertex, std::string& fragment)
{
  // VTK binds fragment output N of a program with N outputs to the name fragOutputN
  // (vtkShaderProgram::Link); our fragment shaders write gl_FragData[0] only.
  vtkShaderProgram::Substitute(vertex, "//VTK::System::Dec", SystemHeader);
  vtkShaderProgram::Substitute(fragment, "//VTK::System::Dec", SystemHeader);
  vtkShaderProgram::Substitute(fragment, "gl_FragData[0]", "fragOutput0");
  vtkShaderProgram::Substitute(fragment, "//VTK::Output::Dec", "out vec4 fragOutput0;\n");
  return 1;
}

std::string ProxyVertexShader()
{
  return medvis_proxy_vs;
}

std::string ProxyFragmentShader()
{
  std::string source = medvis_proxy_fs;
  vtkShaderProgram::Substitute(source, "//VTK::Output::Dec",
    "#define MEDVIS_PROXY_NONE " + ProxyNoneLiteral() + "\n//VTK::Output::Dec");
  return source;
}

const char* RaycastVertexShader()
{
  return medvis_raycast_vs;
}

std::string RaycastFragmentShader(const std::string& variantDefines)
{
  std::ostringstream defines;
  defines << "#define MEDVIS_TABLE_SIZE " << raycast::TableSize << "\n"
          << "#define MEDVIS_PLANE_ROW " << raycast::PlaneRow << "\n"
          << "#define MEDVIS_GRADIENT_TABLE_SIZE " << raycast::GradientTableSize << "\n"
          << "#define MEDVIS_PLANE_ROW_SHIFT " << raycast::PlaneRowShift << "\n"
          << "#define MEDVIS_LIGHT_DIRECTIONAL " << raycast::LightDirectional << "\n"
          << "#define MEDVIS_LIGHT_POSITIONAL " << raycast::LightPositional << "\n"
          << "#define MEDVIS_LIGHT_HEADLIGHT " << raycast::LightHeadlight << "\n"
          << "#define MEDVIS_LIGHT_NO_CONE " << raycast::LightNoCone << "\n"
          << "#define MEDVIS_PROXY_NONE " << ProxyNoneLiteral() << "\n"
          << "#define MEDVIS_CROP_MAX_SEGMENTS " << CropMaxSegments << "\n"
          << "#define MEDVIS_WORK_FRAGMENTS " << vtkMedVisRaycastMapper::WORK_FRAGMENTS << "\n"
          << "#define MEDVIS_WORK_RAYS " << vtkMedVisRaycastMapper::WORK_RAYS << "\n"
          << "#define MEDVIS_WORK_SAMPLES " << vtkMedVisRaycastMapper::WORK_SAMPLES << "\n"
          << "#define MEDVIS_WORK_VISIBLE " << vtkMedVisRaycastMapper::WORK_VISIBLE_SAMPLES << "\n"
          << "#define MEDVIS_WORK_BRICKS " << vtkMedVisRaycastMapper::WORK_BRICKS_VISITED << "\n"
          << "#define MEDVIS_WORK_LEAPS " << vtkMedVisRaycastMapper::WORK_BRICKS_LEAPT << "\n"
          << "#define MEDVIS_WORK_COUNT " << vtkMedVisRaycastMapper::WORK_COUNTER_COUNT << "\n"
          << variantDefines
          // An extension directive must precede every other token of the shader: here, before
          // the first declaration.
          << "#ifdef MEDVIS_COUNT_WORK\n"
          << "#extension GL_ARB_shader_storage_buffer_object : require\n"
          << "#endif\n"
          // Smooth label boundaries gather the mask's corners where the driver can
          // (medvis_raycast_mask.glsl; core in GL 4.0, 8 texel fetches without).
          << "#ifdef MEDVIS_MASK_SMOOTH\n#extension GL_ARB_texture_gather : enable\n#endif\n";
  // Every blend mode's file goes in: each is wrapped in #ifdef MEDVIS_BLEND_<mode>, so the
  // preprocessor keeps the variant's own.
  std::string blend;
  // (components first: it also holds the isosurface's hooks for multi-component data.)
  for (const char* part : { medvis_raycast_components, medvis_raycast_composite, medvis_raycast_mip,
         medvis_raycast_average, medvis_raycast_additive, medvis_raycast_isosurface,
         medvis_raycast_drr, medvis_raycast_slice })
  {
    blend += part;
    blend += "\n";
  }
  std::string source = medvis_raycast_fs;
  vtkShaderProgram::Substitute(source, "//MEDVIS::Defines", defines.str());
  vtkShaderProgram::Substitute(source, "//MEDVIS::Common", medvis_raycast_common);
  vtkShaderProgram::Substitute(source, "//MEDVIS::Atlas", medvis_raycast_atlas);
  vtkShaderProgram::Substitute(source, "//MEDVIS::Mask", medvis_raycast_mask);
  vtkShaderProgram::Substitute(source, "//MEDVIS::Clipping", medvis_raycast_clipping);
  vtkShaderProgram::Substitute(source, "//MEDVIS::Cropping", medvis_raycast_cropping);
  vtkShaderProgram::Substitute(source, "//MEDVIS::Bricks", medvis_raycast_bricks);
  vtkShaderProgram::Substitute(source, "//MEDVIS::Shading", medvis_raycast_shading);
  vtkShaderProgram::Substitute(source, "//MEDVIS::Pieces", medvis_raycast_pieces);
  vtkShaderProgram::Substitute(source, "//MEDVIS::Overlays", medvis_raycast_overlays);
  vtkShaderProgram::Substitute(source, "//MEDVIS::Blend", blend);
  return source;
}
}

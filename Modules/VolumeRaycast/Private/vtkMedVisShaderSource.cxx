#include "Private/vtkMedVisShaderSource.h"

#include "medvis_raycast_additive.h"
#include "medvis_raycast_average.h"
#include "medvis_raycast_bricks.h"
#include "medvis_raycast_clipping.h"
#include "medvis_raycast_common.h"
#include "medvis_raycast_composite.h"
#include "medvis_raycast_drr.h"
#include "medvis_raycast_fs.h"
#include "medvis_raycast_isosurface.h"
#include "medvis_raycast_mip.h"
#include "medvis_raycast_shading.h"
#include "medvis_raycast_vs.h"

#include "vtkShaderProgram.h"

#include <sstream>

namespace medvis
{
const char* RaycastVertexShader()
{
  return medvis_raycast_vs;
}

std::string RaycastFragmentShader(const std::string& variantDefines)
{
  std::ostringstream defines;
  defines << "#define MEDVIS_TABLE_SIZE " << raycast::TableSize << "\n"
          << "#define MEDVIS_PLANE_ROW " << raycast::PlaneRow << "\n"
          << "#define MEDVIS_PLANE_ROW_SHIFT " << raycast::PlaneRowShift << "\n"
          << "#define MEDVIS_LIGHT_DIRECTIONAL " << raycast::LightDirectional << "\n"
          << "#define MEDVIS_LIGHT_POSITIONAL " << raycast::LightPositional << "\n"
          << "#define MEDVIS_LIGHT_HEADLIGHT " << raycast::LightHeadlight << "\n"
          << "#define MEDVIS_LIGHT_NO_CONE " << raycast::LightNoCone << "\n"
          << variantDefines;
  // Every blend mode's file goes in: each is wrapped in #ifdef MEDVIS_BLEND_<mode>, so the
  // preprocessor keeps the variant's own.
  std::string blend;
  for (const char* part : { medvis_raycast_composite, medvis_raycast_mip, medvis_raycast_average,
         medvis_raycast_additive, medvis_raycast_isosurface, medvis_raycast_drr })
  {
    blend += part;
    blend += "\n";
  }
  std::string source = medvis_raycast_fs;
  vtkShaderProgram::Substitute(source, "//MEDVIS::Defines", defines.str());
  vtkShaderProgram::Substitute(source, "//MEDVIS::Common", medvis_raycast_common);
  vtkShaderProgram::Substitute(source, "//MEDVIS::Clipping", medvis_raycast_clipping);
  vtkShaderProgram::Substitute(source, "//MEDVIS::Bricks", medvis_raycast_bricks);
  vtkShaderProgram::Substitute(source, "//MEDVIS::Shading", medvis_raycast_shading);
  vtkShaderProgram::Substitute(source, "//MEDVIS::Blend", blend);
  return source;
}
}

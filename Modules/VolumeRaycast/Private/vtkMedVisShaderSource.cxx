#include "Private/vtkMedVisShaderSource.h"

#include "medvis_raycast_fs.h"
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
          << variantDefines;
  std::string source = medvis_raycast_fs;
  vtkShaderProgram::Substitute(source, "//MEDVIS::Defines", defines.str());
  return source;
}
}

#include "Private/vtkMedVisMaskUniforms.h"

#include "Private/vtkMedVisGLResourceRegistry.h"

#include "vtkDataArray.h"
#include "vtkShaderProgram.h"

namespace medvis
{
//------------------------------------------------------------------------------
void BindLabelExtras(vtkMedVisGLResourceRegistry& registry, vtkShaderProgram* program,
  const MaskSetUp& mask, const vtkMedVisRaycastUniforms::Textures& textures)
{
  if (mask.Labels && mask.Outside)
  {
    registry.Bind(program, "in_labelOutside", textures.LabelOutside);
  }
  if (mask.Labels && mask.GradientOpacity)
  {
    registry.Bind(program, "in_labelGradient", textures.LabelGradient);
  }
}

//------------------------------------------------------------------------------
void SetLabelExtras(vtkShaderProgram* program, const MaskSetUp& mask,
  const vtkMedVisRaycastUniforms::Textures& textures, double gradientScale)
{
  if (mask.Smooth)
  {
    // Smooth boundaries read z pairs (vtkMedVisMaskTexture): the bits of one label.
    program->SetUniformi("in_maskPairShift", 8 * mask.Values->GetDataTypeSize());
  }
  if (mask.Labels && mask.Outside)
  {
    program->SetUniform2f("in_labelOutsideOpacity", textures.LabelOutsideOpacity);
  }
  if (mask.Labels && mask.GradientOpacity)
  {
    // |g| in the functions' units over the table's domain: texture coordinate along a row.
    program->SetUniformf(
      "in_labelGradientScale", static_cast<float>(gradientScale / textures.LabelGradientDomain));
  }
}
}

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
  const vtkMedVisRaycastUniforms::Textures& textures, double gradientScale, bool ownFunctions)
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
  if (mask.Labels && ownFunctions)
  {
    // Which labels have their own colour / scalar opacity (vtkMedVisMask.h: dependent RGBA
    // data and 2D transfer functions read them in place of the direct colour or the table).
    int color[8], opacity[8];
    for (int w = 0; w < 8; ++w)
    {
      color[w] = static_cast<int>(mask.OwnColor[w]); // the same 32 bits, as GLSL's int
      opacity[w] = static_cast<int>(mask.OwnOpacity[w]);
    }
    program->SetUniform1iv("in_labelOwnColor", 8, color);
    program->SetUniform1iv("in_labelOwnOpacity", 8, opacity);
  }
  if (mask.Labels && mask.GradientOpacity)
  {
    // |g| in the functions' units over the table's domain: texture coordinate along a row.
    program->SetUniformf(
      "in_labelGradientScale", static_cast<float>(gradientScale / textures.LabelGradientDomain));
  }
}
}

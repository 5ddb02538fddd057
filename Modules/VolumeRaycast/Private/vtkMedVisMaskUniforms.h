/**
 * @file   vtkMedVisMaskUniforms.h
 * @brief  The label-map extras' bindings and uniforms: label rows outside the window and label
 *         gradient opacity (private; vtkMedVisRaycastUniforms calls them).
 *
 * What it does: binds in_labelOutside and in_labelGradient and sets their uniforms when the
 * mask's set-up says they apply (medvis::MaskSetUp Outside, GradientOpacity: the same flags
 * the shader variant reads, MEDVIS_LABEL_OUTSIDE and MEDVIS_LABEL_GO), and for dependent RGBA
 * data and 2D transfer functions the labels that have functions of their own.
 *
 * What it does not: upload (vtkMedVisMaskTexture does) or decide anything.
 *
 * Cost: at most two bindings and four uniforms per frame.
 */
#ifndef vtkMedVisMaskUniforms_h
#define vtkMedVisMaskUniforms_h

#include "Private/vtkMedVisMask.h"
#include "Private/vtkMedVisRaycastUniforms.h"

class vtkMedVisGLResourceRegistry;
class vtkShaderProgram;

namespace medvis
{
/** Binds the label extras `mask` needs (call with a label map or a binary mask alike). */
void BindLabelExtras(vtkMedVisGLResourceRegistry& registry, vtkShaderProgram* program,
  const MaskSetUp& mask, const vtkMedVisRaycastUniforms::Textures& textures);

/**
 * Sets their uniforms (and, with smooth boundaries, the bits of one label in a z pair of the
 * mask texture); `gradientScale` turns |g| (data units per world unit, over the window)
 * into the functions' units, as for the property's gradient opacity (several components: that of
 * the component the labels mix into). `ownFunctions`: the data is dependent RGBA, or the frame
 * uses a 2D transfer function: which labels have a colour and a scalar-opacity function of their
 * own (in_labelOwnColor, in_labelOwnOpacity).
 */
void SetLabelExtras(vtkShaderProgram* program, const MaskSetUp& mask,
  const vtkMedVisRaycastUniforms::Textures& textures, double gradientScale, bool ownFunctions);
}

#endif

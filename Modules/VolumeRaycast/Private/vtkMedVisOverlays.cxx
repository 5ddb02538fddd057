#include "Private/vtkMedVisOverlays.h"

#include "Private/vtkMedVisShading.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkMatrix4x4.h"
#include "vtkMedVisRaycastMapper.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace medvis
{
//------------------------------------------------------------------------------
bool RegistrationUsable(const glm::dmat4& m, std::string& why)
{
  for (int c = 0; c < 4; ++c)
  {
    for (int r = 0; r < 4; ++r)
    {
      if (!std::isfinite(m[c][r]))
      {
        why = "it holds a non-finite element";
        return false;
      }
    }
  }
  if (m[0][3] != 0.0 || m[1][3] != 0.0 || m[2][3] != 0.0 || m[3][3] != 1.0)
  {
    why = "it is not affine (its last row must be 0 0 0 1)";
    return false;
  }
  const glm::dmat3 linear(m);
  const double scale = glm::length(linear[0]) * glm::length(linear[1]) * glm::length(linear[2]);
  if (!(scale > 0.0) || !(std::abs(glm::determinant(linear)) > 1e-12 * scale))
  {
    why = "it is singular (it flattens the overlay's box)";
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
bool SetUpOverlays(vtkMedVisRaycastMapper* mapper, vtkVolume* volume, const OverlayMainInput& main,
  OverlaySetUp& out, std::string& problem)
{
  out = OverlaySetUp();
  if (mapper->GetNumberOfOverlays() == 0)
  {
    return true;
  }
  auto refuse = [&](const std::string& what)
  {
    problem = "With overlays (several inputs): " + what;
    out = OverlaySetUp();
    return false;
  };
  // What several inputs do not support (Private/vtkMedVisOverlays.h).
  const int blend = main.BlendMode;
  if (blend != vtkVolumeMapper::COMPOSITE_BLEND &&
    blend != vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND &&
    blend != vtkVolumeMapper::MINIMUM_INTENSITY_BLEND)
  {
    return refuse("only composite, maximum and minimum intensity blending are supported.");
  }
  if (main.Components != 1)
  {
    return refuse("input 0 has several components; every input must have one.");
  }
  if (main.Mask)
  {
    return refuse("masks and label maps are not supported.");
  }
  if (main.TwoD)
  {
    return refuse("2D transfer functions are not supported.");
  }
  if (main.Cropping)
  {
    return refuse("cropping is not supported.");
  }
  const vtkMatrix4x4* volumeMatrix = volume->GetMatrix();
  out.MainFrames = ComputeVolumeFrames(main.Image, volumeMatrix);
  out.BoxMin = out.MainFrames.TextureBoxMin;
  out.BoxMax = out.MainFrames.TextureBoxMax;
  for (int input = 1; input <= MaxOverlays; ++input)
  {
    vtkImageData* image = mapper->GetOverlayInput(input);
    if (!image)
    {
      continue;
    }
    std::ostringstream name;
    name << "overlay " << input << ": ";
    OverlayInput o;
    o.Input = input;
    o.Image = image;
    int extent[6];
    image->GetExtent(extent);
    if (extent[1] < extent[0] || extent[3] < extent[2] || extent[5] < extent[4])
    {
      return refuse(name.str() + "its image has an empty extent.");
    }
    vtkDataArray* scalars = image->GetPointData()->GetScalars();
    if (!scalars)
    {
      return refuse(name.str() + "its image has no point scalars.");
    }
    if (scalars->GetNumberOfComponents() != 1)
    {
      std::ostringstream msg;
      msg << name.str() << "its scalars have " << scalars->GetNumberOfComponents()
          << " components; every input must have one.";
      return refuse(msg.str());
    }
    if (!ChooseEncoding(scalars->GetDataType(), o.Encoding))
    {
      return refuse(name.str() + "unsupported scalar type " + scalars->GetDataTypeAsString() +
        ": use 8/16/32/64-bit integers, float or double.");
    }
    for (int a = 0; a < 3; ++a)
    {
      o.Dims[a] = extent[2 * a + 1] - extent[2 * a] + 1;
    }
    if (scalars->GetNumberOfTuples() < static_cast<vtkIdType>(o.Dims[0]) * o.Dims[1] * o.Dims[2])
    {
      return refuse(name.str() + "its scalars hold fewer values than its extent has points.");
    }
    o.Scalars = scalars;
    o.Property = mapper->GetOverlayProperty(input);
    if (!o.Property)
    {
      return refuse(name.str() + "it has no vtkVolumeProperty (SetOverlayProperty).");
    }
    if (!SetUpClassification(o.Property, nullptr, o.Classes))
    {
      return refuse(name.str() + "its property has no colour or scalar opacity function.");
    }
    if (o.Property->GetTransferFunctionMode() == vtkVolumeProperty::TF_2D)
    {
      return refuse(name.str() + "2D transfer functions are not supported.");
    }
    // Shading and gradient opacity: composite only, as for one input (MIP and MinIP ignore
    // them); its own material and function. (GetGradientOpacity creates a default function on
    // a property that has none: asked only where one is set.)
    const bool composite = blend == vtkVolumeMapper::COMPOSITE_BLEND;
    o.GradientOpacity = composite && medvis::HasEffectiveGradientOpacity(o.Property, 0);
    o.GradientFunction = o.GradientOpacity ? o.Property->GetGradientOpacity(0) : nullptr;
    o.Shade = composite && o.Property->GetShade(0) != 0;
    o.Material[0] = o.Property->GetAmbient(0);
    o.Material[1] = o.Property->GetDiffuse(0);
    o.Material[2] = o.Property->GetSpecular(0);
    o.Material[3] = o.Property->GetSpecularPower(0);
    double window[2];
    mapper->GetOverlayWindow(input, window);
    o.Classes.Window[0] = window[0];
    o.Classes.Window[1] = window[1];
    o.GradientScale = (o.Classes.FunctionRange[1] - o.Classes.FunctionRange[0]) /
      (o.Classes.Window[1] - o.Classes.Window[0]);
    o.UnitDistance = std::max(1e-12, o.Property->GetScalarOpacityUnitDistance(0));
    // Registration (overlay data -> input 0's data frame), then the vtkVolume's matrix.
    glm::dmat4 registration(1.0);
    if (vtkMatrix4x4* m = mapper->GetOverlayMatrix(input))
    {
      registration = ToGlm(m);
    }
    std::string why;
    if (!RegistrationUsable(registration, why))
    {
      return refuse(name.str() + "its registration matrix is unusable: " + why + ".");
    }
    vtkNew<vtkMatrix4x4> placement;
    vtkMatrix4x4* registrationMatrix = mapper->GetOverlayMatrix(input);
    if (registrationMatrix)
    {
      vtkMatrix4x4::Multiply4x4(volumeMatrix, registrationMatrix, placement);
    }
    else
    {
      placement->DeepCopy(volumeMatrix);
    }
    o.Frames = ComputeVolumeFrames(image, placement);
    o.FromMainTexture = TextureToTexture(out.MainFrames, o.Frames);
    o.FromMainIndex = IndexToIndex(out.MainFrames, o.Frames);
    o.GradientToWorld = IndexGradientToWorld(o.Frames.IndexToWorld);
    // Its box in input 0's texture frame: the union box grows to hold its corners.
    const glm::dmat4 toMain = glm::inverse(o.FromMainTexture);
    for (int corner = 0; corner < 8; ++corner)
    {
      const glm::dvec3& lo = o.Frames.TextureBoxMin;
      const glm::dvec3& hi = o.Frames.TextureBoxMax;
      const glm::dvec3 q(
        corner & 1 ? hi.x : lo.x, corner & 2 ? hi.y : lo.y, corner & 4 ? hi.z : lo.z);
      const glm::dvec3 p = glm::dvec3(toMain * glm::dvec4(q, 1.0));
      out.BoxMin = glm::min(out.BoxMin, p);
      out.BoxMax = glm::max(out.BoxMax, p);
    }
    out.Inputs.push_back(o);
  }
  return true;
}
}

#include "Private/vtkMedVisComponents.h"

#include "vtkDataArray.h"
#include "vtkMedVisRaycastMapper.h"
#include "vtkPiecewiseFunction.h"
#include "vtkVolumeMapper.h"
#include "vtkVolumeProperty.h"

#include <sstream>

namespace medvis
{
//------------------------------------------------------------------------------
bool CheckComponents(vtkVolumeProperty* property, int count, int blendMode,
  bool vtkNotUsed(twoD), // (2D transfer functions: every composite case below takes them)
  std::string& problem, const char* arrayName)
{
  std::ostringstream msg;
  msg << "The scalars '" << (arrayName ? arrayName : "") << "' have " << count << " components";
  if (count < 1 || count > 4)
  {
    problem = msg.str() + ": 1 to 4 components are supported.";
    return false;
  }
  if (count == 1)
  {
    return true;
  }
  const bool independent = property->GetIndependentComponents() != 0;
  if (!independent && count == 3)
  {
    problem = msg.str() +
      " with IndependentComponents off: dependent components are 2 (colour, opacity) or 4 "
      "(RGB, opacity). Turn IndependentComponents on, or add an opacity component.";
    return false;
  }
  const bool composite = blendMode == vtkVolumeMapper::COMPOSITE_BLEND;
  const bool iso = blendMode == vtkVolumeMapper::ISOSURFACE_BLEND;
  if (!independent && iso)
  {
    // VTK 9.1's GPU mapper tests component 0 (a colour component) against the iso values and
    // colours the crossing as if every component held the iso value, so that the opacity
    // component plays no part: nothing meaningful to reproduce.
    problem = msg.str() +
      " with IndependentComponents off: isosurfaces of dependent components have no meaning "
      "(VTK 9.1 has none either). Turn IndependentComponents on: the surface is then the one "
      "of the component of largest ComponentWeight.";
    return false;
  }
  if (!independent && !composite && !DependentProjection(blendMode))
  {
    problem = msg.str() +
      " with IndependentComponents off: only composite, maximum, minimum, average and additive "
      "blending are supported for them.";
    return false;
  }
  if (blendMode == vtkMedVisRaycastMapper::DRR_BLEND)
  {
    // Our own mode: the attenuation of one field of Hounsfield units; several components have
    // no attenuation to add up.
    problem = msg.str() +
      ": DRR integrates one attenuation field (Hounsfield units). Render one component "
      "(vtkImageExtractComponents) or use another blend mode.";
    return false;
  }
  if (!composite && !iso && blendMode != vtkVolumeMapper::SLICE_BLEND &&
    blendMode != vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND &&
    blendMode != vtkVolumeMapper::MINIMUM_INTENSITY_BLEND &&
    blendMode != vtkVolumeMapper::AVERAGE_INTENSITY_BLEND &&
    blendMode != vtkVolumeMapper::ADDITIVE_BLEND)
  {
    problem = msg.str() +
      ": only composite, maximum, minimum, average, additive, isosurface and slice blending "
      "support multi-component data.";
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
int IsoSurfaceComponent(vtkVolumeProperty* property, int count)
{
  int best = 0;
  for (int i = 1; i < count; ++i)
  {
    if (property->GetComponentWeight(i) > property->GetComponentWeight(best))
    {
      best = i;
    }
  }
  return best;
}

//------------------------------------------------------------------------------
bool DependentProjection(int blendMode)
{
  if (blendMode == vtkVolumeMapper::SLICE_BLEND)
  {
    return true; // (the slice's one sample, as the projections' extreme)
  }
  return blendMode == vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND ||
    blendMode == vtkVolumeMapper::MINIMUM_INTENSITY_BLEND ||
    blendMode == vtkVolumeMapper::AVERAGE_INTENSITY_BLEND ||
    blendMode == vtkVolumeMapper::ADDITIVE_BLEND;
}

//------------------------------------------------------------------------------
bool ComponentsLeap(int blendMode)
{
  return blendMode == vtkVolumeMapper::COMPOSITE_BLEND ||
    blendMode == vtkVolumeMapper::ADDITIVE_BLEND ||
    blendMode == vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND ||
    blendMode == vtkVolumeMapper::MINIMUM_INTENSITY_BLEND ||
    blendMode == vtkVolumeMapper::AVERAGE_INTENSITY_BLEND ||
    blendMode == vtkVolumeMapper::ISOSURFACE_BLEND;
}

//------------------------------------------------------------------------------
bool ComponentsShade(vtkVolumeProperty* property, int count, int blendMode)
{
  if (blendMode == vtkVolumeMapper::ISOSURFACE_BLEND)
  {
    return property->GetShade(IsoSurfaceComponent(property, count)) != 0;
  }
  if (blendMode != vtkVolumeMapper::COMPOSITE_BLEND)
  {
    return false;
  }
  const int functions = property->GetIndependentComponents() ? count : 1;
  for (int i = 0; i < functions; ++i)
  {
    if (property->GetShade(i))
    {
      return true;
    }
  }
  return false;
}

//------------------------------------------------------------------------------
const char* ComponentsBlendName(int blendMode)
{
  switch (blendMode)
  {
    case vtkVolumeMapper::COMPOSITE_BLEND:
      return "ComponentsComposite";
    case vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND:
      return "ComponentsMaximumIntensity";
    case vtkVolumeMapper::MINIMUM_INTENSITY_BLEND:
      return "ComponentsMinimumIntensity";
    case vtkVolumeMapper::AVERAGE_INTENSITY_BLEND:
      return "ComponentsAverageIntensity";
    case vtkVolumeMapper::ADDITIVE_BLEND:
      return "ComponentsAdditive";
    case vtkVolumeMapper::ISOSURFACE_BLEND:
      // medvis_raycast_isosurface.glsl's loop, with the hooks of medvis_raycast_components.glsl
      return "IsoSurface";
    case vtkVolumeMapper::SLICE_BLEND:
      return "Slice"; // medvis_raycast_slice.glsl's, with its sliceColor hook
    default:
      return nullptr;
  }
}

//------------------------------------------------------------------------------
void DirectColorRange(int scalarType, double range[2])
{
  switch (scalarType)
  {
    case VTK_UNSIGNED_CHAR:
    case VTK_CHAR:
    case VTK_SIGNED_CHAR:
    case VTK_UNSIGNED_SHORT:
    case VTK_SHORT:
      range[0] = vtkDataArray::GetDataTypeMin(scalarType);
      range[1] = vtkDataArray::GetDataTypeMax(scalarType);
      return;
    default:
      range[0] = 0.0;
      range[1] = 1.0;
  }
}

//------------------------------------------------------------------------------
namespace
{
// The 2D transfer functions' tables (one per component; dependent components: one), and each
// unset window's default: the component's finite data range (VTK's value axis), as for one
// component (direct RGB colour keeps its 1D default, read without a table).
bool SetUpComponentTables2D(vtkVolumeProperty* property, vtkMedVisRaycastMapper* mapper,
  vtkDataArray* scalars, Components& out, std::string& problem)
{
  if (!SetUpTransferFunction2D(property, out.Rows, out.Tables2D, problem))
  {
    return false;
  }
  for (int i = 0; i < out.Count; ++i)
  {
    if (!(mapper && mapper->GetWindowIsSet(i)) && !(out.DirectColor && i < 3))
    {
      double range[2];
      scalars->GetFiniteRange(range, i);
      out.Window[i][0] = range[0];
      out.Window[i][1] = range[1] > range[0] ? range[1] : range[0] + 1.0;
    }
  }
  return true;
}
}

//------------------------------------------------------------------------------
bool SetUpComponents(vtkVolumeProperty* property, vtkMedVisRaycastMapper* mapper,
  vtkDataArray* scalars, int blendMode, Components& out, std::string& problem)
{
  out = Components();
  out.Count = scalars->GetNumberOfComponents();
  out.Independent = out.Count == 1 || property->GetIndependentComponents() != 0;
  out.Rows = out.Independent ? out.Count : 1;
  out.DirectColor = !out.Independent && out.Count == 4;
  for (int r = 0; r < out.Rows; ++r)
  {
    if (!SetUpClassification(property, mapper, out.Tables[r], r))
    {
      std::ostringstream msg;
      msg << "The volume property has no colour or scalar opacity function for component " << r
          << ".";
      problem = msg.str();
      return false;
    }
    out.AnyOverrides = out.AnyOverrides || out.Tables[r].HasOverrides;
  }
  const double u0 = std::max(1e-12, property->GetScalarOpacityUnitDistance(0));
  for (int i = 0; i < out.Count; ++i)
  {
    // Defaults: the range of the functions the component reads.
    const Classification& table = out.Tables[out.Independent ? i : 0];
    out.Window[i][0] = table.FunctionRange[0];
    out.Window[i][1] = table.FunctionRange[1];
    if (out.DirectColor && i < 3)
    {
      DirectColorRange(scalars->GetDataType(), out.Window[i]);
    }
    if (mapper && mapper->GetWindowIsSet(i))
    {
      mapper->GetWindow(i, out.Window[i]);
    }
    out.Weight[i] = out.Independent ? property->GetComponentWeight(i) : 1.0;
    out.UnitDistance[i] = std::max(1e-12, property->GetScalarOpacityUnitDistance(i));
    out.SigmaScale[i] = out.Independent ? u0 / out.UnitDistance[i] : 1.0;
  }
  // 2D transfer functions (composite; vtkMedVisTransferFunction2D.h): one table per table row,
  // whose value axis spans the window, else the finite data range.
  out.TwoD = out.Count > 1 && blendMode == vtkVolumeMapper::COMPOSITE_BLEND &&
    property->GetTransferFunctionMode() == vtkVolumeProperty::TF_2D;
  if (out.TwoD && !SetUpComponentTables2D(property, mapper, scalars, out, problem))
  {
    return false;
  }
  for (int r = 0; r < out.Rows; ++r)
  {
    out.Tables[r].Window[0] = out.Window[r][0];
    out.Tables[r].Window[1] = out.Window[r][1];
  }
  // Surfaces: composite and isosurface (the projections ignore them, as for one component).
  const bool iso = blendMode == vtkVolumeMapper::ISOSURFACE_BLEND;
  out.IsoComponent = iso && out.Independent ? IsoSurfaceComponent(property, out.Count) : 0;
  if (out.Count > 1 && (blendMode == vtkVolumeMapper::COMPOSITE_BLEND || iso))
  {
    for (int i = 0; i < out.Count; ++i)
    {
      if (!out.Independent && i != out.Count - 1)
      {
        continue; // dependent: the opacity component carries the sample's surface
      }
      if (iso && i != out.IsoComponent)
      {
        continue; // the surface is that of one component
      }
      const int from = out.Independent ? i : 0;
      out.Shade[i] = property->GetShade(from) != 0;
      out.Material[i][0] = property->GetAmbient(from);
      out.Material[i][1] = property->GetDiffuse(from);
      out.Material[i][2] = property->GetSpecular(from);
      out.Material[i][3] = property->GetSpecularPower(from);
      if (!out.TwoD && HasEffectiveGradientOpacity(property, from))
      {
        out.GradientOpacity[i] = property->GetGradientOpacity(from);
      }
      const Classification& table = out.Tables[from];
      out.GradientScale[i] =
        (table.FunctionRange[1] - table.FunctionRange[0]) / (out.Window[i][1] - out.Window[i][0]);
      out.AnyShade = out.AnyShade || out.Shade[i];
      out.AnyGradientOpacity = out.AnyGradientOpacity || out.GradientOpacity[i];
    }
  }
  return true;
}
}

#include "Private/vtkMedVisClassification.h"

#include "vtkColorTransferFunction.h"
#include "vtkMedVisRaycastMapper.h"
#include "vtkPiecewiseFunction.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <vector>

namespace medvis
{
//------------------------------------------------------------------------------
bool SetUpClassification(
  vtkVolumeProperty* property, vtkMedVisRaycastMapper* mapper, Classification& out, int functions)
{
  out = Classification();
  out.ColorChannels = property->GetColorChannels(functions);
  out.ColorFunction = out.ColorChannels == 1
    ? static_cast<vtkObject*>(property->GetGrayTransferFunction(functions))
    : static_cast<vtkObject*>(property->GetRGBTransferFunction(functions));
  out.OpacityFunction = property->GetScalarOpacity(functions);
  if (!out.ColorFunction || !out.OpacityFunction)
  {
    return false;
  }
  double colorRange[2];
  bool colorClamped;
  if (out.ColorChannels == 1)
  {
    auto* gray = static_cast<vtkPiecewiseFunction*>(out.ColorFunction);
    gray->GetRange(colorRange);
    colorClamped = gray->GetClamping() != 0;
  }
  else
  {
    auto* rgb = static_cast<vtkColorTransferFunction*>(out.ColorFunction);
    rgb->GetRange(colorRange);
    colorClamped = rgb->GetClamping() != 0;
  }
  double opacityRange[2];
  out.OpacityFunction->GetRange(opacityRange);
  out.FunctionRange[0] = std::min(colorRange[0], opacityRange[0]);
  out.FunctionRange[1] = std::max(colorRange[1], opacityRange[1]);
  if (!(out.FunctionRange[1] > out.FunctionRange[0]))
  {
    out.FunctionRange[1] = out.FunctionRange[0] + 1.0; // a single-point function is constant
  }
  out.Window[0] = out.FunctionRange[0];
  out.Window[1] = out.FunctionRange[1];
  const bool opacityClamped = out.OpacityFunction->GetClamping() != 0;

  bool useBelowC = !colorClamped, useAboveC = !colorClamped;
  bool useBelowA = !opacityClamped, useAboveA = !opacityClamped;
  if (mapper)
  {
    if (mapper->GetWindowIsSet())
    {
      double w[2];
      mapper->GetWindow(w);
      out.Window[0] = w[0];
      out.Window[1] = w[1];
    }
    if (mapper->GetUseBelowWindowColor())
    {
      std::copy(mapper->GetBelowWindowColor(), mapper->GetBelowWindowColor() + 3, out.Below);
      useBelowC = true;
    }
    if (mapper->GetUseAboveWindowColor())
    {
      std::copy(mapper->GetAboveWindowColor(), mapper->GetAboveWindowColor() + 3, out.Above);
      useAboveC = true;
    }
    if (mapper->GetUseBelowWindowOpacity())
    {
      out.Below[3] = mapper->GetBelowWindowOpacity();
      useBelowA = true;
    }
    if (mapper->GetUseAboveWindowOpacity())
    {
      out.Above[3] = mapper->GetAboveWindowOpacity();
      useAboveA = true;
    }
  }
  for (int i = 0; i < 3; ++i)
  {
    out.BelowMask[i] = useBelowC ? 1.0 : 0.0;
    out.AboveMask[i] = useAboveC ? 1.0 : 0.0;
  }
  out.BelowMask[3] = useBelowA ? 1.0 : 0.0;
  out.AboveMask[3] = useAboveA ? 1.0 : 0.0;
  out.HasOverrides = useBelowC || useAboveC || useBelowA || useAboveA;
  return true;
}

//------------------------------------------------------------------------------
namespace
{
template <typename T>
void Sample(const Classification& c, int n, T* rgba)
{
  std::vector<T> rgb(static_cast<size_t>(n) * 3), alpha(static_cast<size_t>(n));
  const double x0 = c.FunctionRange[0], x1 = c.FunctionRange[1];
  if (c.ColorChannels == 1)
  {
    static_cast<vtkPiecewiseFunction*>(c.ColorFunction)->GetTable(x0, x1, n, rgb.data(), 3);
    for (int i = 0; i < n; ++i)
    {
      rgb[3 * i + 1] = rgb[3 * i + 2] = rgb[3 * i];
    }
  }
  else
  {
    static_cast<vtkColorTransferFunction*>(c.ColorFunction)->GetTable(x0, x1, n, rgb.data());
  }
  c.OpacityFunction->GetTable(x0, x1, n, alpha.data());
  for (int i = 0; i < n; ++i)
  {
    for (int k = 0; k < 3; ++k)
    {
      rgba[4 * i + k] = std::min(T(1), std::max(T(0), rgb[3 * i + k]));
    }
    rgba[4 * i + 3] = std::min(T(1), std::max(T(0), alpha[i]));
  }
}
}

void SampleFunctions(const Classification& c, int n, float* rgba)
{
  Sample(c, n, rgba);
}

void SampleFunctions(const Classification& c, int n, double* rgba)
{
  Sample(c, n, rgba);
}
}

bool medvis::HasEffectiveGradientOpacity(vtkVolumeProperty* property, int component)
{
  if (!property->HasGradientOpacity(component) || property->GetDisableGradientOpacity(component))
  {
    return false;
  }
  // Only a function with nodes, all at 1, changes nothing (one without nodes evaluates to 0).
  vtkPiecewiseFunction* f = property->GetGradientOpacity(component);
  if (!f || f->GetSize() == 0)
  {
    return true;
  }
  double node[4];
  for (int i = 0; i < f->GetSize(); ++i)
  {
    f->GetNodeValue(i, node);
    if (node[1] != 1.0)
    {
      return true;
    }
  }
  return false;
}

//------------------------------------------------------------------------------
void medvis::TableFlatEnds(const float* rgba, int n, int& below, int& above)
{
  auto same = [&](int a, int b)
  { return std::equal(&rgba[4 * a], &rgba[4 * a] + 4, &rgba[4 * b]); };
  below = 0;
  while (below + 1 < n && same(below + 1, 0))
  {
    ++below;
  }
  above = n - 1;
  while (above > 0 && same(above - 1, n - 1))
  {
    --above;
  }
}

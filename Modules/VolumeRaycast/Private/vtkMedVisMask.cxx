#include "Private/vtkMedVisMask.h"

#include "vtkColorTransferFunction.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkMatrix3x3.h"
#include "vtkMedVisRaycastMapper.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

namespace medvis
{
//------------------------------------------------------------------------------
bool CheckMaskComponents(
  const MaskSetUp& mask, vtkVolumeProperty* property, int components, std::string& problem)
{
  // Binary masks and label maps go with every component layout the components support
  // (medvis::CheckComponents refuses the others), label maps with 2D transfer functions with
  // one component.
  if (components > 1 && mask.Enabled && mask.Labels &&
    property->GetTransferFunctionMode() == vtkVolumeProperty::TF_2D)
  {
    problem = "Label maps with 2D transfer functions (TF_2D) are supported with one component; "
              "with several components, label maps with 1D functions and binary masks with "
              "either are.";
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
bool SetUpMask(vtkMedVisRaycastMapper* mapper, vtkImageData* volume, vtkVolumeProperty* property,
  int blend, MaskSetUp& out, std::string& problem)
{
  out = MaskSetUp();
  vtkImageData* mask = mapper ? mapper->GetMaskInput() : nullptr;
  if (!mask)
  {
    return true;
  }
  // Binary masks apply in every mode (VTK 9.1's); label maps in composite blending with 1D
  // functions only (VTK 9.1's GPU mapper classifies with labels in composite only).
  const bool labels = mapper->GetMaskType() == vtkMedVisRaycastMapper::LabelMapMaskType;
  if (labels && blend != vtkVolumeMapper::COMPOSITE_BLEND)
  {
    problem = "Label maps are supported with composite blending only (as VTK's GPU mapper); "
              "binary masks with every mode.";
    return false;
  }
  vtkDataArray* values = mask->GetPointData()->GetScalars();
  if (!values || values->GetNumberOfComponents() != 1)
  {
    problem = "The mask input needs one component of point scalars.";
    return false;
  }
  const int type = values->GetDataType();
  if (type != VTK_UNSIGNED_CHAR && type != VTK_UNSIGNED_SHORT && type != VTK_CHAR &&
    type != VTK_SIGNED_CHAR && type != VTK_SHORT)
  {
    problem = std::string("The mask's scalars are ") + values->GetDataTypeAsString() +
      ": masks and label maps must be 8- or 16-bit integers.";
    return false;
  }
  if (type != VTK_UNSIGNED_CHAR && type != VTK_UNSIGNED_SHORT && values->GetRange(0)[0] < 0.0)
  {
    problem = "The mask holds negative values: labels must be >= 0.";
    return false;
  }
  int vext[6], mext[6];
  volume->GetExtent(vext);
  mask->GetExtent(mext);
  int vdims[3];
  for (int a = 0; a < 3; ++a)
  {
    vdims[a] = vext[2 * a + 1] - vext[2 * a] + 1;
    out.Dims[a] = mext[2 * a + 1] - mext[2 * a] + 1;
    if (out.Dims[a] < 1)
    {
      problem = "The mask input has an empty extent.";
      return false;
    }
  }
  if (values->GetNumberOfTuples() < static_cast<vtkIdType>(out.Dims[0]) * out.Dims[1] * out.Dims[2])
  {
    problem = "The mask's scalars hold fewer values than its extent has points.";
    return false;
  }
  // The same direction, the same first and last points (the same world box).
  double* vd = volume->GetDirectionMatrix()->GetData();
  double* md = mask->GetDirectionMatrix()->GetData();
  double spacing[3];
  volume->GetSpacing(spacing);
  const double tolerance =
    1e-3 * std::min(std::abs(spacing[0]), std::min(std::abs(spacing[1]), std::abs(spacing[2])));
  bool fits = true;
  for (int i = 0; i < 9; ++i)
  {
    fits = fits && std::abs(vd[i] - md[i]) < 1e-6;
  }
  double v0[3], v1[3], m0[3], m1[3];
  volume->TransformIndexToPhysicalPoint(vext[0], vext[2], vext[4], v0);
  volume->TransformIndexToPhysicalPoint(vext[1], vext[3], vext[5], v1);
  mask->TransformIndexToPhysicalPoint(mext[0], mext[2], mext[4], m0);
  mask->TransformIndexToPhysicalPoint(mext[1], mext[3], mext[5], m1);
  for (int a = 0; a < 3; ++a)
  {
    fits = fits && std::abs(v0[a] - m0[a]) <= tolerance && std::abs(v1[a] - m1[a]) <= tolerance;
  }
  if (!fits)
  {
    std::ostringstream msg;
    msg << "The mask does not cover the volume's world box: its direction and its first and "
           "last points must be the volume's (volume from ("
        << v0[0] << ", " << v0[1] << ", " << v0[2] << ") to (" << v1[0] << ", " << v1[1] << ", "
        << v1[2] << "), mask from (" << m0[0] << ", " << m0[1] << ", " << m0[2] << ") to (" << m1[0]
        << ", " << m1[1] << ", " << m1[2] << ")).";
    problem = msg.str();
    return false;
  }
  for (int a = 0; a < 3; ++a)
  {
    out.IndexScale[a] = vdims[a] > 1 ? (out.Dims[a] - 1.0) / (vdims[a] - 1.0) : 0.0;
  }
  out.Labels = labels;
  out.Smooth = mapper->GetSmoothLabelBoundaries();
  out.BlendFactor = mapper->GetMaskBlendFactor();
  out.Image = mask;
  out.Values = values;
  out.Rows = 1;
  if (out.Labels)
  {
    for (int label : property->GetLabelMapLabels())
    {
      if (label < 1 || label > MaxFunctionLabel)
      {
        std::ostringstream msg;
        msg << "Label " << label << " has functions: labels with their own functions must lie in"
            << " 1.." << MaxFunctionLabel << " (label 0 is the property's own functions).";
        problem = msg.str();
        return false;
      }
      out.Rows = std::max(out.Rows, label + 1);
    }
  }
  out.Mapper = mapper;
  if (out.Labels)
  {
    // Labels with a colour / scalar-opacity function of their own (dependent RGBA data reads
    // their colour in place of the direct colour; 2D transfer functions theirs in place of the
    // table's).
    for (int label = 1; label < out.Rows; ++label)
    {
      if (property->GetLabelColor(label))
      {
        out.OwnColor[label >> 5] |= 1u << (label & 31);
      }
      if (property->GetLabelScalarOpacity(label))
      {
        out.OwnOpacity[label >> 5] |= 1u << (label & 31);
      }
    }
    // Gradient opacity applies in composite (isosurface blending never reaches here with a
    // mask), the property's with 1D functions only (a 2D table holds its own), and
    // DisableGradientOpacity turns off both.
    const bool gradientModes =
      blend == vtkVolumeMapper::COMPOSITE_BLEND && !property->GetDisableGradientOpacity(0);
    out.PropertyGradientOpacity = gradientModes &&
      property->GetTransferFunctionMode() == vtkVolumeProperty::TF_1D &&
      property->HasGradientOpacity(0);
    for (int label = 1; label < out.Rows && gradientModes; ++label)
    {
      out.GradientOpacity = out.GradientOpacity || property->GetLabelGradientOpacity(label);
    }
    // Rows whose values outside the window are not simply their end entries.
    Classification main;
    if (SetUpClassification(property, mapper, main))
    {
      for (int label = 1; label < out.Rows && !out.Outside; ++label)
      {
        const Classification c = LabelClassification(property, main, out, label);
        for (int k = 0; k < 4; ++k)
        {
          out.Outside = out.Outside || c.BelowMask[k] > 0.0 || c.AboveMask[k] > 0.0;
        }
      }
    }
  }
  out.Enabled = true;
  return true;
}

//------------------------------------------------------------------------------
namespace
{
// Whether a colour function (vtkColorTransferFunction or gray vtkPiecewiseFunction) clamps.
bool ColorClamped(vtkObject* function, int channels)
{
  if (channels == 1)
  {
    return static_cast<vtkPiecewiseFunction*>(function)->GetClamping() != 0;
  }
  return static_cast<vtkColorTransferFunction*>(function)->GetClamping() != 0;
}
}

Classification LabelClassification(
  vtkVolumeProperty* property, const Classification& main, const MaskSetUp& mask, int label)
{
  Classification c = main;
  if (vtkColorTransferFunction* color = property->GetLabelColor(label))
  {
    c.ColorFunction = color;
    c.ColorChannels = 3;
  }
  if (vtkPiecewiseFunction* opacity = property->GetLabelScalarOpacity(label))
  {
    c.OpacityFunction = opacity;
  }
  // Window overrides as the property's table has them (vtkMedVisClassification.h), from the
  // mapper's settings and the row's own functions' clamping.
  vtkMedVisRaycastMapper* mapper = mask.Mapper;
  const bool colorClamped = ColorClamped(c.ColorFunction, c.ColorChannels);
  const bool opacityClamped = c.OpacityFunction->GetClamping() != 0;
  const bool belowColor = mapper && mapper->GetUseBelowWindowColor();
  const bool aboveColor = mapper && mapper->GetUseAboveWindowColor();
  const bool belowOpacity = mapper && mapper->GetUseBelowWindowOpacity();
  const bool aboveOpacity = mapper && mapper->GetUseAboveWindowOpacity();
  for (int k = 0; k < 3; ++k)
  {
    c.Below[k] = belowColor ? mapper->GetBelowWindowColor()[k] : 0.0;
    c.Above[k] = aboveColor ? mapper->GetAboveWindowColor()[k] : 0.0;
    c.BelowMask[k] = belowColor || !colorClamped ? 1.0 : 0.0;
    c.AboveMask[k] = aboveColor || !colorClamped ? 1.0 : 0.0;
  }
  c.Below[3] = belowOpacity ? mapper->GetBelowWindowOpacity() : 0.0;
  c.Above[3] = aboveOpacity ? mapper->GetAboveWindowOpacity() : 0.0;
  c.BelowMask[3] = belowOpacity || !opacityClamped ? 1.0 : 0.0;
  c.AboveMask[3] = aboveOpacity || !opacityClamped ? 1.0 : 0.0;
  c.HasOverrides = false;
  for (int k = 0; k < 4; ++k)
  {
    c.HasOverrides = c.HasOverrides || c.BelowMask[k] > 0.0 || c.AboveMask[k] > 0.0;
  }
  return c;
}

//------------------------------------------------------------------------------
void SampleLabelTable(vtkVolumeProperty* property, const Classification& main,
  const MaskSetUp& mask, int width, float* rgba)
{
  for (int row = 0; row < mask.Rows; ++row)
  {
    // Row 0: the property's own table, as the mapper samples it (vtkMedVisRaycastMapper's
    // UpdateTables): the shader classifies every sample of a label map through this one table,
    // one fetch whatever the sample's label (medvis_raycast_mask.glsl, classifyMasked).
    SampleFunctions(row == 0 ? main : LabelClassification(property, main, mask, row), width,
      rgba + static_cast<size_t>(row) * width * 4);
  }
}

//------------------------------------------------------------------------------
void SampleLabelOutside(vtkVolumeProperty* property, const Classification& main,
  const MaskSetUp& mask, const float* rows, int width, float* outside)
{
  for (int row = 0; row < mask.Rows; ++row)
  {
    const int label = std::max(1, row);
    const Classification c = LabelClassification(property, main, mask, label);
    const float* first = rows + static_cast<size_t>(label) * width * 4;
    const float* last = first + static_cast<size_t>(width - 1) * 4;
    float* below = outside + static_cast<size_t>(row) * 8;
    for (int k = 0; k < 4; ++k)
    {
      below[k] = c.BelowMask[k] > 0.0 ? static_cast<float>(c.Below[k]) : first[k];
      below[4 + k] = c.AboveMask[k] > 0.0 ? static_cast<float>(c.Above[k]) : last[k];
    }
  }
}

//------------------------------------------------------------------------------
vtkPiecewiseFunction* LabelGradientOpacity(
  vtkVolumeProperty* property, const MaskSetUp& mask, int label)
{
  vtkPiecewiseFunction* own =
    label >= 1 && label < mask.Rows ? property->GetLabelGradientOpacity(label) : nullptr;
  if (own)
  {
    return own;
  }
  return mask.PropertyGradientOpacity ? property->GetGradientOpacity(0) : nullptr;
}

double LabelGradientDomain(vtkVolumeProperty* property, const MaskSetUp& mask)
{
  double domain = 0.0;
  for (int label = 0; label < mask.Rows; ++label)
  {
    if (vtkPiecewiseFunction* f = LabelGradientOpacity(property, mask, label))
    {
      double range[2];
      f->GetRange(range);
      domain = std::max(domain, range[1]);
    }
  }
  return domain > 0.0 ? domain : 1.0;
}

void SampleLabelGradientTable(
  vtkVolumeProperty* property, const MaskSetUp& mask, int width, double domain, float* values)
{
  for (int row = 0; row < mask.Rows; ++row)
  {
    float* out = values + static_cast<size_t>(row) * width;
    vtkPiecewiseFunction* f = LabelGradientOpacity(property, mask, row);
    for (int i = 0; i < width; ++i)
    {
      // GetValue: beyond a function's last node its last value holds (or 0 without Clamping).
      out[i] = f ? static_cast<float>(f->GetValue(domain * i / (width - 1.0))) : 1.f;
    }
  }
}

//------------------------------------------------------------------------------
namespace
{
int ValueAt(const MaskSetUp& mask, int i, int j, int k)
{
  i = std::min(mask.Dims[0] - 1, std::max(0, i));
  j = std::min(mask.Dims[1] - 1, std::max(0, j));
  k = std::min(mask.Dims[2] - 1, std::max(0, k));
  const vtkIdType id = (static_cast<vtkIdType>(k) * mask.Dims[1] + j) * mask.Dims[0] + i;
  const int v = static_cast<int>(mask.Values->GetComponent(id, 0));
  return mask.Labels ? v : (v != 0 ? 1 : 0);
}
}

double SampleWeight(const MaskSetUp& mask, int label)
{
  return !mask.Enabled || mask.Labels || label != 0 ? 1.0 : 1.0 - mask.BlendFactor;
}

bool SampleKept(const MaskSetUp& mask, int label)
{
  return !mask.Enabled || mask.Labels || label != 0;
}

int LabelAt(const MaskSetUp& mask, const glm::dvec3& m)
{
  glm::dvec3 x;
  for (int a = 0; a < 3; ++a)
  {
    x[a] = std::min<double>(mask.Dims[a] - 1, std::max(0.0, m[a]));
  }
  if (!mask.Smooth)
  {
    return ValueAt(mask, static_cast<int>(std::floor(x.x + 0.5)),
      static_cast<int>(std::floor(x.y + 0.5)), static_cast<int>(std::floor(x.z + 0.5)));
  }
  const glm::dvec3 f0 = glm::floor(x);
  const glm::dvec3 w = x - f0;
  int labels[8];
  double weights[8];
  for (int c = 0; c < 8; ++c)
  {
    const int o[3] = { c & 1, (c >> 1) & 1, c >> 2 };
    labels[c] = ValueAt(mask, static_cast<int>(f0.x) + o[0], static_cast<int>(f0.y) + o[1],
      static_cast<int>(f0.z) + o[2]);
    weights[c] = (o[0] ? w.x : 1.0 - w.x) * (o[1] ? w.y : 1.0 - w.y) * (o[2] ? w.z : 1.0 - w.z);
  }
  int best = labels[0];
  double bestWeight = -1.0;
  for (int c = 0; c < 8; ++c)
  {
    double sum = 0.0;
    for (int d = 0; d < 8; ++d)
    {
      sum += labels[d] == labels[c] ? weights[d] : 0.0;
    }
    if (sum > bestWeight)
    {
      bestWeight = sum;
      best = labels[c];
    }
  }
  return best;
}
}

/**
 * @file   vtkMedVisClassification.h
 * @brief  How a vtkVolumeProperty and a mapper's window become value -> colour and opacity.
 *
 * Shared by vtkMedVisRaycastMapper (which samples the functions into a GPU table) and
 * vtkMedVisReferenceRaycaster (which samples them much finer, in double), so that both classify
 * a value the same way:
 *   t = (v - lo) / (hi - lo) with [lo, hi] the window (by default the functions' range);
 *   t in [0, 1] reads the functions over their own range, both functions sharing one domain
 *   (the union of the colour and opacity ranges);
 *   t < 0 / t > 1 take the functions' first / last values unless overridden per channel by the
 *   mapper's Below/Above window colour and opacity, or (as VTK does outside a function's range)
 *   by 0 when that function's Clamping is off.
 */
#ifndef vtkMedVisClassification_h
#define vtkMedVisClassification_h

class vtkMedVisRaycastMapper;
class vtkObject;
class vtkPiecewiseFunction;
class vtkVolumeProperty;

namespace medvis
{
struct Classification
{
  vtkObject* ColorFunction = nullptr; // vtkColorTransferFunction, or vtkPiecewiseFunction (gray)
  vtkPiecewiseFunction* OpacityFunction = nullptr;
  int ColorChannels = 3;
  double FunctionRange[2] = { 0.0, 1.0 }; // the domain t in [0, 1] spans
  double Window[2] = { 0.0, 1.0 };        // [lo, hi] in data values
  double Below[4] = { 0, 0, 0, 0 };       // override values (rgb, opacity) for t < 0 ...
  double Above[4] = { 0, 0, 0, 0 };       // ... and t > 1
  double BelowMask[4] = { 0, 0, 0, 0 };   // 1 where the override replaces the end value
  double AboveMask[4] = { 0, 0, 0, 0 };
  bool HasOverrides = false;
};

/**
 * Reads the property's component-0 functions, their shared range, and the window and overrides
 * of `mapper` (nullptr: no window, no overrides). False when a function is missing.
 * `functions` picks the property's functions of another component index (multi-component data
 * with IndependentComponents, vtkMedVisComponents.h); the window is still component 0's.
 */
bool SetUpClassification(vtkVolumeProperty* property, vtkMedVisRaycastMapper* mapper,
  Classification& out, int functions = 0);

/**
 * Whether the gradient opacity of `component` of `property` changes anything: set, not disabled,
 * and not 1 everywhere (VTK creates such a default function, e.g. in
 * vtkVolumeProperty::DeepCopy). One definition for the mapper, the reference raycaster, several
 * components and several inputs.
 */
bool HasEffectiveGradientOpacity(vtkVolumeProperty* property, int component);

/** Samples colour and opacity at `n` points spanning FunctionRange end to end, RGBA interleaved. */
void SampleFunctions(const Classification& c, int n, float* rgba);
void SampleFunctions(const Classification& c, int n, double* rgba);

/**
 * The flat ends of a table of `n` RGBA entries (from SampleFunctions): `below` = the last entry
 * equal to the first, `above` = the first entry equal to the last. Every value up to `below`
 * (from `above`) classifies as the first (last) entry does: MIP and MinIP stop there, and the
 * brick proxy keeps the bricks that reach past them.
 */
void TableFlatEnds(const float* rgba, int n, int& below, int& above);

/** Entries of the reference raycaster's tables (SampleFunctions at this many points). */
constexpr int ReferenceTableSize = 65536;

/**
 * The reference's classification of a window-normalised value t (not NaN): colour (not
 * premultiplied) and opacity per unit distance, linear between the ReferenceTableSize entries
 * of `table` (RGBA interleaved, from SampleFunctions), t clamped to [0, 1], then beyond the
 * window the overrides of `c` where they are set.
 */
inline void ClassifyReference(
  const double* table, const Classification& c, double t, double rgba[4])
{
  const double x = (t < 0.0 ? 0.0 : (t > 1.0 ? 1.0 : t)) * (ReferenceTableSize - 1);
  const int i =
    static_cast<int>(x) < ReferenceTableSize - 2 ? static_cast<int>(x) : ReferenceTableSize - 2;
  const double f = x - i;
  const double* a = &table[4 * static_cast<long long>(i)];
  for (int k = 0; k < 4; ++k)
  {
    rgba[k] = a[k] + f * (a[k + 4] - a[k]);
  }
  if (t < 0.0 || t > 1.0)
  {
    const double* value = t < 0.0 ? c.Below : c.Above;
    const double* mask = t < 0.0 ? c.BelowMask : c.AboveMask;
    for (int k = 0; k < 4; ++k)
    {
      rgba[k] = mask[k] > 0.0 ? value[k] : rgba[k];
    }
  }
}
}

#endif

/**
 * @file   vtkMedVisComponents.h
 * @brief  Multi-component data (2-4 components): which functions and window each component
 *         reads, and how one sample's components combine (private; mapper and reference).
 *
 * What it does: checks what the mapper supports for data of 2-4 components (CheckComponents),
 * reads each component's functions and window (SetUpComponents), and defines per sample how the
 * components combine (ClassifySample, CombineProjection, CombineDependentProjection,
 * IsoSurfaceComponent), in double for
 * vtkMedVisReferenceRaycaster; Shaders/medvis_raycast_components.glsl computes the same in float.
 *
 * The definitions (VTK 9.1's vtkVolumeProperty meaning; vtkVolumeShaderComposer.h's rules):
 *  - IndependentComponents on: component i reads the property's functions of index i (colour or
 *    gray, scalar opacity) over its own window, giving colour c_i and opacity a_i per
 *    ScalarOpacityUnitDistance(i). Composite: with sigma_i = -ln(1 - a_i) * u0 / u_i (optical
 *    depth per unit distance of component 0) and w_i = ComponentWeight(i), a sample has
 *    extinction sigma = sum_{w_i > 0} sigma_i^2 / sum_i w_i sigma_i and emits
 *    sum_i w_i sigma_i c_i, i.e. colour emission / sigma and opacity per unit distance
 *    1 - exp(-sigma). That is VTK's per-sample combination (alpha = sum a_i^2 / sum w_i a_i,
 *    premultiplied colour = sum w_i a_i c_i over step-corrected a_i) in the limit of small steps,
 *    so that, as for one component, the picture does not depend on the step (a component of
 *    opacity 1 makes the sample opaque, as that limit does). As VTK's, a sample's colour is not
 *    clamped (with several components its premultiplied colour may exceed its opacity, and the
 *    accumulated colour 1: the pixel is clamped to [0, 1] when written). The difference: VTK
 *    combines step-corrected opacities, so its picture changes with the step and reaches ours
 *    as the step shrinks (bench/results/components-parity.md: 0.44-0.59/255 RMSE at 0.1 voxel
 *    for 2-4 components).
 *    MIP / MinIP: the extreme of each component along the ray, each classified by its own
 *    functions; premultiplied colour sum w_i a_i c_i and opacity sum w_i a_i, clamped to 1
 *    (VTK's MIP; VTK's MinIP adds a_i^2 w_i to the blue channel instead of the opacity, which we
 *    take for a slip and do not copy).
 *    Average: per component the mean of a_i t_i over its samples inside AverageIPScalarRange;
 *    grey = clamp(sum w_i mean_i, 0, 1) over the components that have such samples.
 *    Additive: per component the integral of a_i / u_i t_i along the ray;
 *    grey = clamp(sum w_i sum_i, 0, 1). (The mapper integrates it with composite's trapezoidal
 *    rule, second order in the step, where the single-component mode keeps VTK's rectangles.)
 *    Isosurface (VTK 9.1's rule): the surface of one component m, the one of largest
 *    ComponentWeight (the first of equal ones; IsoSurfaceComponent), where its value crosses
 *    one of the property's iso values (one list, vtkVolumeProperty::GetIsoSurfaceValues, in
 *    m's data units; VTK normalises them with component 0's scalar range, the same where the
 *    components' ranges agree), i.e. m's one-component isosurface: crossings refined, m's row,
 *    gradient, shading and gradient opacity, the depth of the first visible crossing. The other
 *    components play no part (as in VTK).
 *    Slice: the plane's one sample combined as MIP combines its extremes (our definition: VTK
 *    9.1's slice shader has no independent-component path).
 *  - IndependentComponents off: 2 components: colour from component 0 and opacity
 *    from component 1, both through the component-0 functions, each over its own window;
 *    4 components: RGB = components 0-2 over their windows (clamped to [0, 1]), opacity from
 *    component 3 through the component-0 opacity function. Composite as above; MIP / MinIP
 *    (VTK's): the first sample whose opacity component is the extreme, in that sample's colour
 *    at the opacity of the extreme, premultiplied (CombineDependentProjection; VTK 9.1 compares
 *    the fourth channel, which for 2 components is a 2-channel texture's constant 1, and so
 *    shows the first sample: we take the opacity component for 2 as for 4); average and
 *    additive (VTK's): component 0's value t_0 (clamped to [0, 1]) weighted by the opacity
 *    component's opacity, averaged over the samples whose component 0 lies inside
 *    AverageIPScalarRange, or integrated per unit distance of component 0; slice: the plane's
 *    sample as MIP's extreme (VTK's). 3 dependent components: refused (VTK has no meaning for
 *    them either); isosurfaces: refused (VTK 9.1 tests component 0, a colour component, and
 *    colours the crossing as if every component held the iso value: no meaning to copy).
 *    The opacity is corrected with the component-0
 *    ScalarOpacityUnitDistance, as vtkFixedPointVolumeRayCastMapper does; VTK 9.1's GPU mapper
 *    takes that of the opacity component's index instead (1 or 3, default 1:
 *    vtkVolumeInputHelper::UpdateOpacityTransferFunction), and maps each RGB component over
 *    its finite data range (vtkVolumeTexture's scale and bias) where ours reads its window
 *    (SetWindow(c, ...)): set the unit distance on both indices and the windows to the data
 *    ranges to compare (bench/components_parity.py, scene 4du).
 *  - Surfaces (composite; isosurface: component m's alone): each component's gradient g_i (central
 * differences of its own field, as vtkMedVisShading.h defines them for one), its gradient opacity
 * a_i *= GO_i(|g_i| s_i) (s_i its functions' range / its window's width) and its shading (the
 * property's Shade(i), Ambient(i), Diffuse(i), Specular(i), SpecularPower(i), normal -g_i / |g_i|)
 * apply to c_i and a_i before they combine, as VTK's computeColor(scalar, opacity, i) does;
 * dependent components take the opacity component's gradient and the component-0 settings. Refused
 * with several components (a clear error, nothing drawn): DRR (our own mode integrates one
 * attenuation field). 2D transfer functions (composite; vtkMedVisTransferFunction2D.h defines
 * the axes, the windows default to the finite data ranges there): independent, table i in place
 * of component i's colour and opacity functions, read at its t and |g_i|; dependent, table 0 in
 * place of the component-0 functions, read at each component's t (2: colour from component 0,
 * opacity from component 1; 4: RGB direct, opacity from component 3) and the opacity component's
 * |g| (VTK 9.1 takes component 0's gradient, and for 2 components the colour texel's opacity: a
 * slip, not copied); no gradient-opacity function (the table holds it); shading and the
 * combination as above; as for one component, no cut-face shading and no empty-space skipping
 * with them (the visibility depends on the gradient). Masks and label maps over several components:
 * vtkMedVisMask.h. Cut faces (composite, SetCutFaceShading): within the thickness every shaded
 * component takes the clip plane's normal for its shading (its gradient opacity keeps its
 * gradient), as for one component. Empty-space skipping, exact (ComponentsLeap;
 * medvis_raycast_components.glsl): composite and additive leap a brick when every component of
 * weight > 0, or the dependent opacity component, is transparent over its range (also the brick
 * proxy's parts on the CPU); MIP / MinIP when every component (dependent: the opacity component)
 * has found a value its range over the brick cannot beat, or is NaN all over it; average when every
 * component's range misses its AverageIPScalarRange (dependent: component 0's, or a component is
 * NaN all over); isosurface when the surface's component's range holds no iso value. Slices take no
 * samples to leap.
 *
 * What it does not: touch OpenGL, or report (it returns messages).
 *
 * Cost: per frame one classification set-up per component; no allocation beyond small vectors.
 */
#ifndef vtkMedVisComponents_h
#define vtkMedVisComponents_h

#include "Private/vtkMedVisClassification.h"
#include "Private/vtkMedVisTransferFunction2D.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

class vtkDataArray;
class vtkMedVisRaycastMapper;
class vtkPiecewiseFunction;
class vtkVolumeProperty;

namespace medvis
{
struct Components
{
  int Count = 1;
  bool Independent = true;
  int Rows = 1;             // lookup-table rows: Count (independent) or 1
  Classification Tables[4]; // row r: the functions of property index r
  double Window[4][2] = { { 0, 1 }, { 0, 1 }, { 0, 1 }, { 0, 1 } }; // per component, data units
  double Weight[4] = { 1, 1, 1, 1 };
  double SigmaScale[4] = { 1, 1, 1, 1 }; // u0 / u_i
  double UnitDistance[4] = { 1, 1, 1, 1 };
  bool DirectColor = false; // dependent 4 components: components 0-2 are RGB
  // Surfaces (composite): per component whether it is shaded and with which material (ambient,
  // diffuse, specular, specular power), and its gradient-opacity function (nullptr: none)
  // looked up at |g| * GradientScale (|g| in its functions' units). Dependent components: only
  // the opacity component (Count - 1) has them, from the property's component-0 settings.
  bool Shade[4] = { false, false, false, false };
  double Material[4][4] = { { 0.1, 0.7, 0.2, 10 }, { 0.1, 0.7, 0.2, 10 }, { 0.1, 0.7, 0.2, 10 },
    { 0.1, 0.7, 0.2, 10 } };
  vtkPiecewiseFunction* GradientOpacity[4] = { nullptr, nullptr, nullptr, nullptr };
  double GradientScale[4] = { 1, 1, 1, 1 };
  bool AnyShade = false;
  bool AnyGradientOpacity = false;
  bool AnyOverrides = false; // some row's values beyond its window are overridden
  int IsoComponent = 0;      // isosurface blending: the component whose surface is drawn
  bool TwoD = false;         // composite with 2D transfer functions (vtkMedVisTransferFunction2D.h)
  TransferFunction2D Tables2D; // ... one per component
};

/** Whether the mapper supports `count` components in this mode; `problem` says why not. */
bool CheckComponents(vtkVolumeProperty* property, int count, int blendMode, bool twoD,
  std::string& problem, const char* arrayName);

/**
 * Each component's functions and window (the mapper's per-component windows, or the defaults of
 * SetWindow(int, ...)), and for composite blending its shading and gradient opacity; false with
 * `problem` when a function is missing. Values beyond a component's window take the mapper's
 * Below/Above window colour and opacity where set, or 0 where the row's function has Clamping
 * off (vtkMedVisClassification.h, per row).
 */
bool SetUpComponents(vtkVolumeProperty* property, vtkMedVisRaycastMapper* mapper,
  vtkDataArray* scalars, int blendMode, Components& out, std::string& problem);

/** Whether some component of `count` that `blendMode` shades is shaded (composite: any;
 * isosurface: the surface's component; the projections shade nothing). */
bool ComponentsShade(vtkVolumeProperty* property, int count, int blendMode);

/**
 * Isosurface blending of independent components: the component whose surface is drawn, VTK
 * 9.1's choice (the largest ComponentWeight, the first of equal ones).
 */
int IsoSurfaceComponent(vtkVolumeProperty* property, int count);

/** Whether dependent components support `blendMode` beyond composite (the projections). */
bool DependentProjection(int blendMode);

/**
 * Whether multi-component data leaps over empty space in `blendMode` (exact, inside the ray loop,
 * medvis_raycast_components.glsl): composite and additive (transparent bricks; the brick proxy
 * too), MIP and MinIP (bricks that cannot beat the running extremes), average (bricks whose
 * samples all miss AverageIPScalarRange) and isosurface (bricks whose range of the surface's
 * component holds no iso value). The proxy serves composite and additive only.
 */
bool ComponentsLeap(int blendMode);

/**
 * The shader's blend mode name for multi-component data (MEDVIS_BLEND_Components<mode>,
 * Shaders/medvis_raycast_components.glsl), nullptr for a mode it lacks.
 */
const char* ComponentsBlendName(int blendMode);

/** The default window of a direct-colour component (dependent RGBA) of `scalarType`. */
void DirectColorRange(int scalarType, double range[2]);

/** Composite's optical depth per unit distance of an opacity per unit distance (finite). */
inline double OpticalDepth(double alpha)
{
  return -std::log(std::max(1.0 - alpha, 1e-30));
}

/**
 * Composite: the colour (not premultiplied) and the optical depth sigma per unit distance of
 * component 0 (+inf: opaque) of one sample whose window-normalised component values are t (NaN:
 * that component is transparent). `lookup(row, t, rgba)` classifies t through the table row;
 * `surface(component, rgba)` then applies that component's gradient opacity and shading (for
 * dependent components once, to the sample's colour and opacity, as the opacity component's),
 * where the component is visible. `direct(rgb)` (dependent RGBA only) may replace the direct
 * colour before the surface applies (a label's colour, vtkMedVisMask.h).
 * A component of opacity 1 has infinite sigma: the sample is opaque, with the colour the limit
 * gives (w_sum * sum w_j c_j / n over the n opaque components j of weight sum w_sum).
 */
template <typename Lookup, typename Surface, typename Direct>
void ClassifySample(const Components& c, const double t[4], const Lookup& lookup,
  const Surface& surface, const Direct& direct, double out[4])
{
  out[0] = out[1] = out[2] = out[3] = 0.0;
  double rgba[4];
  if (!c.Independent)
  {
    const int alphaFrom = c.Count - 1;
    if (std::isnan(t[alphaFrom]))
    {
      return;
    }
    lookup(0, t[alphaFrom], rgba);
    const double alpha = rgba[3];
    if (!(alpha > 0.0))
    {
      return;
    }
    if (c.DirectColor)
    {
      for (int k = 0; k < 3; ++k)
      {
        rgba[k] = std::isnan(t[k]) ? 0.0 : std::min(1.0, std::max(0.0, t[k]));
      }
      direct(rgba);
    }
    else if (!std::isnan(t[0]))
    {
      lookup(0, t[0], rgba);
    }
    else
    {
      rgba[0] = rgba[1] = rgba[2] = 0.0;
    }
    rgba[3] = alpha;
    surface(alphaFrom, rgba);
    std::copy(rgba, rgba + 3, out);
    out[3] = !(rgba[3] > 0.0) ? 0.0 : (rgba[3] >= 1.0 ? HUGE_VAL : OpticalDepth(rgba[3]));
    return;
  }
  double weighted = 0.0, squares = 0.0, emission[3] = { 0, 0, 0 };
  double opaque = 0.0, opaqueWeight = 0.0, opaqueEmission[3] = { 0, 0, 0 };
  for (int i = 0; i < c.Count; ++i)
  {
    const double w = c.Weight[i];
    if (std::isnan(t[i]) || w <= 0.0)
    {
      continue;
    }
    lookup(i, t[i], rgba);
    if (rgba[3] > 0.0)
    {
      surface(i, rgba);
    }
    if (!(rgba[3] > 0.0))
    {
      continue;
    }
    if (rgba[3] >= 1.0)
    {
      opaque += 1.0;
      opaqueWeight += w;
      for (int k = 0; k < 3; ++k)
      {
        opaqueEmission[k] += w * rgba[k];
      }
      continue;
    }
    const double sigma = OpticalDepth(rgba[3]) * c.SigmaScale[i];
    weighted += w * sigma;
    squares += sigma * sigma;
    for (int k = 0; k < 3; ++k)
    {
      emission[k] += w * sigma * rgba[k];
    }
  }
  if (opaque > 0.0)
  {
    for (int k = 0; k < 3; ++k)
    {
      out[k] = opaqueWeight * opaqueEmission[k] / opaque;
    }
    out[3] = HUGE_VAL;
    return;
  }
  if (!(weighted > 0.0) || !(squares > 0.0))
  {
    return;
  }
  const double sigma = squares / weighted;
  for (int k = 0; k < 3; ++k)
  {
    out[k] = emission[k] / sigma; // not clamped, as VTK's (the pixel is, when written)
  }
  out[3] = sigma;
}

/** ClassifySample without a `direct` colour hook (the direct RGB as it is). */
template <typename Lookup, typename Surface>
void ClassifySample(const Components& c, const double t[4], const Lookup& lookup,
  const Surface& surface, double out[4])
{
  ClassifySample(
    c, t, lookup, surface, [](double*) {}, out);
}

/**
 * MIP / MinIP: the premultiplied pixel of per-component extremes t (NaN: the component had no
 * sample), each classified through its own row.
 */
template <typename Lookup>
void CombineProjection(const Components& c, const double t[4], const Lookup& lookup, double out[4])
{
  out[0] = out[1] = out[2] = out[3] = 0.0;
  for (int i = 0; i < c.Count; ++i)
  {
    if (std::isnan(t[i]))
    {
      continue;
    }
    double rgba[4];
    lookup(i, t[i], rgba);
    for (int k = 0; k < 3; ++k)
    {
      out[k] += c.Weight[i] * rgba[3] * rgba[k];
    }
    out[3] += c.Weight[i] * rgba[3];
  }
  for (int k = 0; k < 4; ++k)
  {
    out[k] = std::min(1.0, out[k]);
  }
}

/**
 * MIP / MinIP of dependent components: the premultiplied pixel of the first sample whose opacity
 * component is the extreme `extreme` (t of the opacity component), `at` all its components' t:
 * opacity through row 0 at the extreme, colour that sample's (2 components: component 0 through
 * row 0; 4: RGB direct, clamped to [0, 1]; NaN: black).
 */
template <typename Lookup>
void CombineDependentProjection(
  const Components& c, double extreme, const double at[4], const Lookup& lookup, double out[4])
{
  double rgba[4];
  lookup(0, extreme, rgba);
  const double alpha = rgba[3];
  if (c.DirectColor)
  {
    for (int k = 0; k < 3; ++k)
    {
      rgba[k] = std::isnan(at[k]) ? 0.0 : std::min(1.0, std::max(0.0, at[k]));
    }
  }
  else if (!std::isnan(at[0]))
  {
    lookup(0, at[0], rgba);
  }
  else
  {
    rgba[0] = rgba[1] = rgba[2] = 0.0;
  }
  for (int k = 0; k < 3; ++k)
  {
    out[k] = std::min(1.0, rgba[k] * alpha);
  }
  out[3] = std::min(1.0, alpha);
}
}

#endif

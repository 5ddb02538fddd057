/**
 * @file   vtkMedVisTransferFunction2D.h
 * @brief  2D transfer functions of multi-component data: one table per component, stacked in
 *         one texture, and their axes (private; mapper and reference).
 *
 * What it does: checks and gathers the property's 2D tables (vtkVolumeProperty::
 * SetTransferFunction2D(i, image), float RGBA nx x ny x 1, VTK 9.1's meaning: x the component's
 * value, y its gradient magnitude) for data of 2-4 independent components, or the one table of
 * dependent components (SetUpTransferFunction2D), stacks them into one RGBA texture
 * (StackTransferFunction2D: table i in rows FirstRow[i] .. FirstRow[i] + ny_i - 1, columns 0 ..
 * nx_i - 1, values clamped to [0, 1]), and reads them in double as the GPU's bilinear filter does
 * (LookupTransferFunction2D), for vtkMedVisReferenceRaycaster.
 *
 * The definition (the one-component 2D transfer function's, per component, as VTK 9.1 reads table
 * i with component i's value and gradient, vtkVolumeShaderComposer.h's ComputeColor2D /
 * ComputeOpacity2D): component i's colour and opacity per ScalarOpacityUnitDistance(i) are table
 * i's texel at x = (v_i - lo_i) / (hi_i - lo_i), y = |g_i| / GradientMax(hi_i - lo_i), both
 * clamped to [0, 1], read bilinearly between texel centres ((k + 0.5) / n); [lo_i, hi_i] is
 * component i's window when set (SetWindow(i, lo, hi)), else its finite data range (VTK's axis);
 * g_i the world-space gradient of component i's own field (vtkMedVisShading.h's central
 * differences); GradientMax(w) = 0.25 w / mean spacing
 * (vtkMedVisReferenceRaycaster::TransferFunction2DGradientMax: VTK's 0.25 * range in its
 * per-average-spacing gradient units). Windowing therefore stretches both axes of every table
 * (value and gradient magnitude in units of the window), as for one component, and costs
 * uniforms only (the window's two per component, and the top of its gradient axis). The components'
 * colours and opacities then combine with ComponentWeight as the 1D ones do (vtkMedVisComponents.h,
 * composite); shading per component with its own gradient and material; no gradient-opacity
 * function (the tables hold it, as in VTK). Dependent components read table 0 at each component's x
 * and the opacity component's y (vtkMedVisComponents.h).
 *
 * What it does not: upload (the mapper's vtkMedVisLookupTexture does), or report (it returns
 * messages).
 *
 * Cost: a pointer walk per frame; one copy of the tables' texels when they change (the texture
 * holds the widest table's width times all tables' rows, RGBA floats). In the shader: every
 * sample takes the gradients of all components (six fetches of the volume), visible or not,
 * since the opacity depends on them; no empty-space skipping (as for one component).
 */
#ifndef vtkMedVisTransferFunction2D_h
#define vtkMedVisTransferFunction2D_h

#include <string>
#include <vector>

class vtkImageData;
class vtkVolumeProperty;

namespace medvis
{
struct TransferFunction2D
{
  int Count = 0;                                                    // tables (one per component)
  vtkImageData* Images[4] = { nullptr, nullptr, nullptr, nullptr }; // property index i
  int Dims[4][2] = { { 0, 0 }, { 0, 0 }, { 0, 0 }, { 0, 0 } };      // nx, ny
  int FirstRow[4] = { 0, 0, 0, 0 }; // table i's first row in the stacked texture
  int Width = 0;                    // stacked texture: the widest table ...
  int Height = 0;                   // ... and the tables' rows together
};

/**
 * Gathers tables 0 .. count - 1 of `property`; false with `problem` (naming the component) when
 * one is missing or not a float RGBA nx x ny x 1 image.
 */
bool SetUpTransferFunction2D(
  vtkVolumeProperty* property, int count, TransferFunction2D& out, std::string& problem);

/** The stacked texels (Width x Height RGBA floats, row-major, values clamped to [0, 1]). */
void StackTransferFunction2D(const TransferFunction2D& tables, std::vector<float>& texels);

/**
 * Where table k's (x, y) in [0, 1]^2 lies in the stacked texture: u = x * map[0] + map[2],
 * v = y * map[1] + map[3], the texel centres of the table's first and last column and row.
 */
void TransferFunction2DMap(const TransferFunction2D& tables, int k, double map[4]);

/**
 * Table k at (x, y) (each clamped to [0, 1]), read from `texels` (StackTransferFunction2D's) as
 * the GPU's bilinear filter reads the stacked texture (in double).
 */
void LookupTransferFunction2D(const TransferFunction2D& tables, const std::vector<float>& texels,
  int k, double x, double y, double rgba[4]);

/** The mean of the absolute spacings (the gradient axis' unit), 1 when it is 0. */
double MeanSpacing(vtkImageData* image);
}

#endif

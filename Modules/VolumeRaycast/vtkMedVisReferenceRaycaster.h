/**
 * @class   vtkMedVisReferenceRaycaster
 * @brief   CPU ground truth for volume rendering: the same optical model as the mapper, in double.
 *
 * Given a renderer (its active camera and viewport size), a vtkVolume (input image, property,
 * matrix) and the settings of a vtkMedVisRaycastMapper (blend mode, window, below/above window
 * overrides, AverageIPScalarRange), Render() produces the premultiplied RGBA picture the mapper
 * should produce over a black background, as a float vtkImageData of the viewport's size, pixel
 * (0,0) at the lower left as in the framebuffer.
 *
 * The optical model is the continuum limit of the mapper's:
 *  - composite: C = integral of c(s) tau(s) exp(-integral tau) ds with extinction
 *    tau = -ln(1 - a(v)) / ScalarOpacityUnitDistance, i.e. the mapper's step-corrected opacity
 *    1-(1-a)^(d/u) in the limit of small steps;
 *  - maximum / minimum intensity: the extreme of the interpolated value along the ray
 *    (entry and exit points included), then classified once;
 *  - average: the mean of opacity * t over the ray length inside AverageIPScalarRange;
 *  - additive: the integral of a(v)/u * t ds, clamped to 1;
 * with t the window-normalised value and a, c the transfer functions stretched over the window,
 * exactly as the mapper defines them. NaN samples are transparent (and ignored by the
 * projections), +-Inf are above / below the window: the mapper follows the same rule.
 *
 * Sampling: the field is the exact trilinear (or nearest) interpolation of the voxels, in double.
 * Rays are integrated with the midpoint rule at StepsPerVoxel samples per voxel (default 16,
 * i.e. a step of 1/16 voxel along the ray in index space), segment lengths exact at the box
 * faces; projections also sample the entry and exit points. Halving the step changes the
 * composite pictures of the test phantoms by less than 1e-4 (checked by
 * TestMedVisReferenceRaycaster), so the reference's own error is negligible against 1/255.
 * The transfer functions are read through a 65536-entry double table over their range
 * (linear between entries), which resolves VTK's piecewise-linear functions to better than
 * 1e-5 except at exact step discontinuities.
 *
 * Cost: shading, gradient opacity and 2D transfer functions add six field samples (the
 * gradient) per sample: a shaded 64x64 view of a 64^3 head takes a few seconds on two cores.
 * Rays in parallel with vtkSMPTools; bricks of 8^3 cells whose value range is fully
 * transparent are leapt over exactly (composite, additive). About a few seconds for 256x256 of a
 * 128^3 head on two cores; an 812x812 reference of a 256^3 volume takes tens of seconds to
 * minutes. Memory: one double (or float, when that is exact) copy of the scalars.
 *
 * Clip planes: the mapper's planes and clipping mode (keep / cut-away), moved into index space
 * in double; each ray's visible segments are computed exactly (medvis::ClipSegments) and
 * integrated one after the other, as the mapper does. Degenerate planes are left out.
 * The data box is closed: a ray lying in a face plane samples that face's voxels; a ray lying in
 * a clip or crop plane takes the plane's side the definitions give (medvis::RayRounding: within
 * double rounding), and the mapper's float rays do the same (TestMedVisStress face-* cases).
 *
 * Surfaces inside the volume (issue 7). Definitions in one place, vtkMedVisShading.h:
 *  - gradient g: central differences of the interpolated field over +-1 voxel along each index
 *    axis (one-sided inside the box at its faces), taken to world space with the inverse
 *    transpose of IndexToWorld (direction matrix, spacing and the vtkVolume matrix), in scalar
 *    units per world unit; computed per sample, no gradient volume;
 *  - shading (property Shade on; composite and isosurface): Blinn-Phong with the renderer's
 *    lights (or SetLights), normal n = -g/|g|, VTK 9.1's model for its default headlight, see
 *    vtkMedVisShading.h for the formula and the deliberate differences;
 *  - gradient opacity (property->HasGradientOpacity(), TF_1D, composite and isosurface): the
 *    opacity is multiplied by GradientOpacity(|g| * (function range width / window width)),
 *    i.e. |g| in the functions' units, the window stretching gradients as it stretches values.
 * Composite with shading is the "composite surface" mode.
 *
 * Isosurface (VTK_ISO_SURFACE, property->GetIsoSurfaceValues(), any number): every crossing of
 * an iso value along the exact (trilinear or nearest) field is found by bracketing at the step
 * (1/StepsPerVoxel voxel; a step whose ends lie on one side of an iso value that the voxels of
 * the cells it touches span is halved and scanned again, down to 1/512 of the step, which
 * catches a surface grazed twice within a step) and bisection to 1e-7 voxel; the crossings are
 * composited front to
 * back, each with the colour and opacity of the (windowed) functions at the iso value, not
 * corrected for any distance (a surface), shaded with the gradient at the hit, as VTK 9.1's iso
 * mode composites its crossings. Iso values are data values: the window changes their colour
 * and opacity, not where the surfaces are. GetDepth() holds the first visible crossing's window
 * depth per pixel (the value gl_FragDepth takes: 0.5 z_ndc + 0.5 with the camera's clipping
 * range), 1 where the ray hits nothing.
 *
 * DRR (digitally reconstructed radiograph, blend mode DRR_BLEND): mu(v) = MuWater *
 * max(0, 1 + v / 1000) per world unit (v in HU, world units in mm, MuWater in 1/mm), integrated
 * along the visible segments (midpoint rule at the step, lengths in world units), and the pixel
 * is grey = alpha = 1 - exp(-integral mu ds): white where attenuation is high, black without
 * any (a white emissive medium of extinction mu, i.e. composite in the limit). A window, when
 * set on the mapper, applies to HU before mu: values below its lower bound do not attenuate
 * (e.g. a bone-only radiograph), values above the upper bound attenuate as the upper bound
 * (no metal dominance). Without a set window every value attenuates by its HU.
 *
 * 2D transfer function (property TransferFunctionMode TF_2D, SetTransferFunction2D with a
 * float RGBA nx x ny x 1 image, VTK 9.1 semantics; composite): colour and opacity (per unit
 * distance, like the 1D opacity) are read bilinearly with texel centres at (i + 0.5) / n and
 * edge clamping at x = (v - lo) / (hi - lo) and y = |g| / TransferFunction2DGradientMax, where
 * [lo, hi] is the mapper's window when set, else the data's finite scalar range (VTK's axis),
 * and the y axis spans 0 .. 0.25 (hi - lo) / mean spacing (VTK 9.1's 0.25 * range in its
 * per-average-spacing gradient units). Shading applies on the table's colour; the 1D gradient
 * opacity does not apply (the table holds it). No space leaping in this mode.
 *
 * Clip planes with shading (composite): with CutFaceShading on, samples within
 * CutFaceThickness voxels (index units along the ray) after a cut face are shaded with the
 * plane's normal (facing the eye) instead of the data gradient, so that a cut shows a flat lit
 * face.
 *
 * Cropping (the volume's mapper's SetCropping, region planes and flags): the definition of
 * Private/vtkMedVisCropping.h, in index space and double; each ray's clipped segments are cut by
 * the visible regions (adjacent cells merged) and integrated one after the other, as the mapper
 * does.
 *
 * Slice (SLICE_BLEND, the property's slice function, a vtkPlane in world coordinates;
 * Private/vtkMedVisSlicePlane.h): the ray's crossing with the plane, if it lies in a visible
 * segment, sampled exactly (trilinear or nearest) and classified: (rgb * a, a) with the
 * opacity not corrected for any distance, no shading. A missing or non-plane function: an error.
 *
 * Masks (binary: every mode; label maps: composite): the mapper's mask input, type,
 * MaskBlendFactor and
 * SmoothLabelBoundaries, by the definition of Private/vtkMedVisMask.h (label at the sample's
 * point in the mask's own index frame, nearest or largest interpolated indicator; label rows
 * blended with the property's functions, with the window overrides of label rows and label
 * gradient opacity). No space leaping with a mask.
 *
 * Multi-component data (2-4 components): the definitions of Private/vtkMedVisComponents.h
 * (per-component functions, windows and ComponentWeight with IndependentComponents on;
 * colour + opacity and RGBA with it off; shading and gradient opacity per component in
 * composite and isosurface blending; 2D transfer functions, one table per independent component
 * or one for dependent ones, Private/vtkMedVisTransferFunction2D.h, read bilinearly in double from
 * the same stacked texels the mapper uploads), integrated by
 * Private/vtkMedVisReferenceComponents.h: midpoint rule at the step, no adaptive refinement and no
 * leaping there, slices on the plane; isosurfaces of independent components are, by definition, the
 * one-component isosurface of the surface's component (rendered by this class's own iso rays, depth
 * included); binary masks and label maps over them as Private/vtkMedVisMask.h defines them (the
 * mask's label at each midpoint).
 *
 * Several inputs (the mapper's overlays, inputs 1..3; composite, MIP, MinIP): the definitions of
 * Private/vtkMedVisOverlays.h (each input in its own index frame, its own functions, window and
 * unit distance; optical depths added per sample; MIP/MinIP per-input extremes combined),
 * integrated by Private/vtkMedVisReferenceOverlays.h at 1/StepsPerVoxel of the finest input's
 * smallest spacing; no depth image there (all 1).
 *
 * Not modelled (yet): opaque scene geometry, the mapper's GlobalSampleLattice (samples start
 * at each segment's entry, the mapper's default), ghost cells (the mapper's rays span a piece's
 * own cells only; here every cell is drawn), and for multi-component
 * data label maps over dependent components, label gradient opacity
 * and the depth image outside isosurfaces (DRR and dependent isosurfaces have no meaning
 * there): Render() refuses what the mapper refuses.
 */
#ifndef vtkMedVisReferenceRaycaster_h
#define vtkMedVisReferenceRaycaster_h

#include "vtkMedVisVolumeRaycastModule.h" // For export macro
#include "vtkObject.h"
#include "vtkSmartPointer.h" // For the output

class vtkDataArray;
class vtkImageData;
class vtkLightCollection;
class vtkMedVisRaycastMapper;
class vtkRenderer;
class vtkVolume;
class vtkVolumeMapper;

class VTKMEDVISVOLUMERAYCAST_EXPORT vtkMedVisReferenceRaycaster : public vtkObject
{
public:
  static vtkMedVisReferenceRaycaster* New();
  vtkTypeMacro(vtkMedVisReferenceRaycaster, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** The renderer whose active camera and viewport size (tiled) are used. */
  void SetRenderer(vtkRenderer* renderer);
  vtkGetObjectMacro(Renderer, vtkRenderer);
  ///@}

  ///@{
  /** The volume: its mapper's input image, its property and its matrix. */
  void SetVolume(vtkVolume* volume);
  vtkGetObjectMacro(Volume, vtkVolume);
  ///@}

  ///@{
  /**
   * The mapper whose settings (blend mode, window, overrides, AverageIPScalarRange) are
   * reproduced. When unset, the volume's mapper is used if it is a vtkMedVisRaycastMapper,
   * otherwise its blend mode with the window at the functions' range (VTK's own mappers).
   */
  void SetSettingsFrom(vtkMedVisRaycastMapper* mapper);
  vtkGetObjectMacro(SettingsFrom, vtkMedVisRaycastMapper);
  ///@}

  /**
   * Blend mode value for the digitally reconstructed radiograph (set it on the mapper whose
   * settings are reproduced; VTK's own modes are 0..6).
   */
  enum
  {
    DRR_BLEND = 32
  };

  ///@{
  /**
   * Lights used for shading, in world coordinates as vtkLight places them (headlight, camera
   * and scene lights). nullptr (default): the renderer's lights, or VTK's automatic headlight
   * when none is switched on.
   */
  void SetLights(vtkLightCollection* lights);
  vtkGetObjectMacro(Lights, vtkLightCollection);
  ///@}

  ///@{
  /** Attenuation of water for DRR_BLEND, per world unit (default 0.02 /mm, about 70 keV). */
  vtkSetClampMacro(MuWater, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(MuWater, double);
  ///@}

  ///@{
  /**
   * Shade cut faces with the clip plane's normal (default off): samples within
   * CutFaceThickness voxels (default 1, index units along the ray) after a cut face.
   */
  vtkSetMacro(CutFaceShading, bool);
  vtkGetMacro(CutFaceShading, bool);
  vtkBooleanMacro(CutFaceShading, bool);
  vtkSetClampMacro(CutFaceThickness, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(CutFaceThickness, double);
  ///@}

  /**
   * Top of the 2D transfer function's gradient axis, in scalar units per world unit, for a
   * value axis of width `valueAxisWidth` and images of mean spacing `averageSpacing`:
   * 0.25 * valueAxisWidth / averageSpacing.
   */
  static double TransferFunction2DGradientMax(double valueAxisWidth, double averageSpacing);

  ///@{
  /** Samples per voxel along the rays (default 16, at least 1). */
  vtkSetClampMacro(StepsPerVoxel, int, 1, 4096);
  vtkGetMacro(StepsPerVoxel, int);
  ///@}

  ///@{
  /** Output size in pixels; 0 (default) = the renderer's viewport size. */
  vtkSetVector2Macro(Size, int);
  vtkGetVector2Macro(Size, int);
  ///@}

  ///@{
  /**
   * Traces only the pixels on every PixelStride-th row and every PixelStride-th column of the
   * picture (default 1: every pixel), about 2/PixelStride of them, for tests of very large
   * viewports whose reference would otherwise dominate the suite: a lattice of whole rows and
   * whole columns, so that a defect along a row or a column of the picture (a tile seam, a
   * precision edge) still crosses traced pixels. The other pixels are left transparent black
   * with depth 1, and GetTracedPixels() says which were traced; score against such a picture
   * with vtkMedVisImageMetrics::SetScoredPixels. One-input, one-component scenes only: with
   * several components or inputs every pixel is traced (GetTracedPixels says so).
   */
  vtkSetClampMacro(PixelStride, int, 1, 4096);
  vtkGetMacro(PixelStride, int);
  ///@}

  /** Renders; false (with an error) when the scene cannot be rendered. */
  bool Render();

  /**
   * Which pixels the last Render() traced: unsigned char, one component, the picture's size;
   * 1 traced, 0 left black (PixelStride).
   */
  vtkImageData* GetTracedPixels();

  /** The last picture: float RGBA, premultiplied, over black. */
  vtkImageData* GetOutput();

  /**
   * Window depth of the last picture (float, one component "Depth", same size; 0.5 z_ndc + 0.5
   * with the camera's clipping range), the definition of the mapper's RenderToImage depth image:
   * composite, the first sample whose opacity is > 0 (the midpoint of the first visible
   * segment of the integration); isosurface, the first visible crossing; MIP and MinIP, the
   * first sample (in ray order) of the extreme, where its colour has opacity > 0; average,
   * additive and DRR, the entry of the first visible segment where the pixel is drawn; slice,
   * the plane's crossing where its colour has opacity > 0; 1 where the ray shows nothing.
   */
  vtkImageData* GetDepth();

  /** Wall-clock seconds of the last Render(). */
  vtkGetMacro(RenderTime, double);

protected:
  vtkMedVisReferenceRaycaster();
  ~vtkMedVisReferenceRaycaster() override;

  vtkRenderer* Renderer;
  vtkVolume* Volume;
  vtkMedVisRaycastMapper* SettingsFrom;
  vtkLightCollection* Lights;
  int StepsPerVoxel;
  int Size[2];
  int PixelStride;
  double MuWater;
  bool CutFaceShading;
  double CutFaceThickness;
  double RenderTime;
  vtkSmartPointer<vtkImageData> Output;
  vtkSmartPointer<vtkImageData> Depth;
  vtkSmartPointer<vtkImageData> TracedPixels;

private:
  // TracedPixels for a width x height picture traced at `stride` (1: every pixel).
  void SetTracedPixels(int width, int height, int stride);
  bool RenderComponents(vtkVolumeMapper* mapper, vtkMedVisRaycastMapper* settings,
    vtkImageData* image, vtkDataArray* scalars, int blend);
  bool RenderOverlays(
    vtkVolumeMapper* mapper, vtkMedVisRaycastMapper* settings, vtkImageData* image, int blend);

  vtkMedVisReferenceRaycaster(const vtkMedVisReferenceRaycaster&) = delete;
  void operator=(const vtkMedVisReferenceRaycaster&) = delete;
};

#endif

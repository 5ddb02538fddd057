#include "Private/vtkMedVisRenderRequest.h"

#include "Private/vtkMedVisSlicePlane.h"

#include "Private/vtkMedVisOpenGL.h"
#include "vtkCamera.h"
#include "vtkContourValues.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkMedVisRaycastMapper.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkRenderer.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

//------------------------------------------------------------------------------
const char* vtkMedVisRenderRequest::BlendModeName(int mode)
{
  switch (mode)
  {
    case vtkVolumeMapper::COMPOSITE_BLEND:
      return "Composite";
    case vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND:
      return "MaximumIntensity";
    case vtkVolumeMapper::MINIMUM_INTENSITY_BLEND:
      return "MinimumIntensity";
    case vtkVolumeMapper::AVERAGE_INTENSITY_BLEND:
      return "AverageIntensity";
    case vtkVolumeMapper::ADDITIVE_BLEND:
      return "Additive";
    case vtkVolumeMapper::ISOSURFACE_BLEND:
      return "IsoSurface";
    case vtkVolumeMapper::SLICE_BLEND:
      return "Slice";
    case vtkMedVisRaycastMapper::DRR_BLEND:
      return "DRR";
    default:
      return "Unknown";
  }
}

//------------------------------------------------------------------------------
bool vtkMedVisRenderRequest::CheckInput(
  vtkMedVisRaycastMapper* mapper, vtkVolume* volume, Input& out, std::string& problem)
{
  out = Input();
  // ---- The input ----
  if (mapper->GetNumberOfInputConnections(0) == 0)
  {
    problem = "No input: connect a vtkImageData with SetInputConnection or SetInputData.";
    return false;
  }
  mapper->GetInputAlgorithm()->Update();
  vtkImageData* image = vtkImageData::SafeDownCast(mapper->GetInput());
  if (!image)
  {
    problem = "The input is not a vtkImageData: only image data can be raycast.";
    return false;
  }
  out.Image = image;
  int* extent = out.Extent;
  image->GetExtent(extent);
  if (extent[1] < extent[0] || extent[3] < extent[2] || extent[5] < extent[4])
  {
    problem = "The input image has an empty extent: nothing to render.";
    return false;
  }
  int cellFlag = 0;
  vtkDataArray* scalars = vtkAbstractMapper::GetScalars(image, mapper->GetScalarMode(),
    mapper->GetArrayAccessMode(), mapper->GetArrayId(), mapper->GetArrayName(), cellFlag);
  if (!scalars)
  {
    problem = "The input image has no scalars to render.";
    return false;
  }
  if (cellFlag)
  {
    problem = "Cell scalars are not supported: the raycaster needs point scalars.";
    return false;
  }
  out.Components = scalars->GetNumberOfComponents();
  if (out.Components < 1 || out.Components > 4)
  {
    std::ostringstream msg;
    msg << "The scalars '" << (scalars->GetName() ? scalars->GetName() : "") << "' have "
        << scalars->GetNumberOfComponents() << " components: 1 to 4 are supported.";
    problem = msg.str();
    return false;
  }
  if (!medvis::ChooseEncoding(scalars->GetDataType(), out.Encoding))
  {
    std::ostringstream msg;
    msg << "Unsupported scalar type " << scalars->GetDataTypeAsString()
        << ": use 8/16/32/64-bit integers, float or double.";
    problem = msg.str();
    return false;
  }
  out.Scalars = scalars;
  out.Dims[0] = extent[1] - extent[0] + 1;
  out.Dims[1] = extent[3] - extent[2] + 1;
  out.Dims[2] = extent[5] - extent[4] + 1;
  out.Voxels = static_cast<vtkIdType>(out.Dims[0]) * out.Dims[1] * out.Dims[2];
  if (scalars->GetNumberOfTuples() < out.Voxels)
  {
    problem = "The scalars hold fewer values than the image extent has points.";
    return false;
  }

  // ---- The property and the mode ----
  vtkVolumeProperty* property = volume->GetProperty();
  if (!property)
  {
    problem = "The volume has no vtkVolumeProperty.";
    return false;
  }
  out.Property = property;
  const int blendMode = mapper->GetBlendMode();
  out.BlendMode = blendMode;
  if (blendMode != vtkVolumeMapper::COMPOSITE_BLEND &&
    blendMode != vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND &&
    blendMode != vtkVolumeMapper::MINIMUM_INTENSITY_BLEND &&
    blendMode != vtkVolumeMapper::AVERAGE_INTENSITY_BLEND &&
    blendMode != vtkVolumeMapper::ADDITIVE_BLEND &&
    blendMode != vtkVolumeMapper::ISOSURFACE_BLEND && blendMode != vtkVolumeMapper::SLICE_BLEND &&
    blendMode != vtkMedVisRaycastMapper::DRR_BLEND)
  {
    problem = std::string("Blend mode ") + BlendModeName(blendMode) +
      " is not supported yet: use composite, maximum, minimum, average, additive, isosurface, "
      "slice or DRR.";
    return false;
  }
  if (blendMode == vtkVolumeMapper::SLICE_BLEND)
  {
    // A missing, non-plane or degenerate slice function draws nothing (checked in world space).
    glm::dvec4 plane;
    if (!medvis::SlicePlaneIn(property->GetSliceFunction(), glm::dmat4(1.0), plane, problem))
    {
      return false;
    }
  }
  if (blendMode == vtkVolumeMapper::ISOSURFACE_BLEND)
  {
    vtkContourValues* contours = property->GetIsoSurfaceValues();
    for (int i = 0; contours && i < contours->GetNumberOfContours(); ++i)
    {
      if (std::isfinite(contours->GetValue(i)))
      {
        out.IsoValues.push_back(contours->GetValue(i));
      }
    }
    if (out.IsoValues.empty())
    {
      problem = "Isosurface blending needs at least one finite iso value: "
                "property->GetIsoSurfaceValues()->SetValue(0, value).";
      return false;
    }
  }
  // 2D transfer functions (value x |gradient|) drive composite blending; other modes use the
  // 1D functions, as the reference raycaster does.
  const bool composite = blendMode == vtkVolumeMapper::COMPOSITE_BLEND;
  const bool iso = blendMode == vtkVolumeMapper::ISOSURFACE_BLEND;
  out.TwoD = composite && property->GetTransferFunctionMode() == vtkVolumeProperty::TF_2D;
  out.Table2D = out.TwoD ? property->GetTransferFunction2D(0) : nullptr;
  if (out.TwoD && out.Components == 1) // (several: one table each, medvis::SetUpComponents)
  {
    int tdims[3] = { 0, 0, 0 };
    if (out.Table2D)
    {
      out.Table2D->GetDimensions(tdims);
    }
    vtkDataArray* t2 = out.Table2D ? out.Table2D->GetPointData()->GetScalars() : nullptr;
    if (!t2 || t2->GetDataType() != VTK_FLOAT || t2->GetNumberOfComponents() != 4 || tdims[0] < 1 ||
      tdims[1] < 1 || tdims[2] != 1)
    {
      problem =
        "The 2D transfer function (TF_2D) must be a float RGBA vtkImageData of nx x ny x 1.";
      return false;
    }
  }
  // Shading and gradient opacity apply where VTK applies them: shading to composite and
  // isosurface blending, gradient opacity to composite (projections ignore both, as VTK's do).
  out.Shade = property->GetShade(0) && (composite || iso);
  out.GradientOpacity =
    (composite || iso) && !out.TwoD && medvis::HasEffectiveGradientOpacity(property, 0);
  // What multi-component data supports (vtkMedVisComponents.h).
  if (out.Components > 1 &&
    !medvis::CheckComponents(
      property, out.Components, blendMode, out.TwoD, problem, scalars->GetName()))
  {
    return false;
  }
  if (out.Components > 1)
  {
    // Per component (vtkMedVisComponents.h): any shaded component brings the lights; the
    // gradient opacities are the components' own (In.Comp), not the single table's.
    out.Shade = medvis::ComponentsShade(property, out.Components, blendMode);
    out.GradientOpacity = false;
  }
  // (A 2D transfer function's visibility depends on the gradient too: no leaping there; a slice
  // takes one sample per ray: nothing to leap over. Multi-component data leaps in every mode it
  // has, with per-component brick ranges: medvis_raycast_components.glsl.)
  out.WantSkipping = mapper->GetEmptySpaceSkipping() != 0 && !out.TwoD &&
    blendMode != vtkVolumeMapper::SLICE_BLEND &&
    (out.Components == 1 || medvis::ComponentsLeap(blendMode));
  if (!medvis::SetUpMask(mapper, image, property, blendMode, out.Mask, problem) ||
    !medvis::CheckMaskComponents(out.Mask, property, out.Components, problem))
  {
    return false;
  }
  // Overlays (inputs 1..3, vtkMedVisOverlays.h): what they refuse, their frames; skipping with
  // them: composite leaps over input 0's bricks only where every overlay's range there is
  // invisible too (vtkMedVisOverlayBricks.h), and composite, MIP and MinIP use the brick proxy
  // of the bricks where some input can show anything (vtkMedVisBrickProxy's AlsoVisible).
  medvis::OverlayMainInput main;
  main.Image = image;
  main.Components = out.Components;
  main.BlendMode = blendMode;
  main.Mask = out.Mask.Enabled;
  main.TwoD = out.TwoD;
  main.Shade = out.Shade;
  main.GradientOpacity = out.GradientOpacity;
  main.Cropping = mapper->GetCropping() != 0;
  if (!medvis::SetUpOverlays(mapper, volume, main, out.Overlays, problem))
  {
    return false;
  }
  out.WantSkipping = out.WantSkipping &&
    (!out.Overlays.Enabled() || blendMode == vtkVolumeMapper::COMPOSITE_BLEND ||
      blendMode == vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND ||
      blendMode == vtkVolumeMapper::MINIMUM_INTENSITY_BLEND);
  return true;
}

//------------------------------------------------------------------------------
bool vtkMedVisRenderRequest::CheckLimits(
  Input& input, vtkIdType budget, int testingBrickSize, std::string& problem)
{
  const int* dims = input.Dims;
  GLint max3D = 0;
  glGetIntegerv(GL_MAX_3D_TEXTURE_SIZE, &max3D);
  const vtkIdType volumeBytes = input.Voxels * input.Encoding.BytesPerVoxel * input.Components;
  const bool overGL = dims[0] > max3D || dims[1] > max3D || dims[2] > max3D;
  const bool overBudget = budget > 0 && volumeBytes > budget;
  // One texture (the volume's or the atlas) of more than 2^31 - 1 bytes is refused: texel byte
  // offsets beyond that overflow the signed 32-bit index math of OpenGL implementations (Mesa's
  // llvmpipe refuses such textures, lp_limits.h: "we always use 32bit offsets").
  const vtkIdType maxTextureBytes = VTK_INT_MAX;
  const bool overAddress = volumeBytes > maxTextureBytes;
  input.Atlas = medvis::AtlasLayout();
  if (!overGL && !overBudget && !overAddress && testingBrickSize <= 0)
  {
    return true; // one 3D texture
  }
  std::ostringstream why;
  why << "The volume (" << dims[0] << "x" << dims[1] << "x" << dims[2] << ", " << volumeBytes
      << " bytes)";
  if (overGL)
  {
    why << " exceeds GL_MAX_3D_TEXTURE_SIZE = " << max3D << " of this OpenGL implementation";
  }
  else if (overBudget)
  {
    why << " needs more than the budget MaximumTextureMemory = " << budget << " bytes";
  }
  else if (overAddress)
  {
    why << " exceeds the " << maxTextureBytes << " bytes one texture can address";
  }
  else
  {
    why << " is bricked for testing";
  }
  // Bricks in one atlas (vtkMedVisBrickAtlas.h). Texture positions are 32-bit floats: beyond
  // 2^16 voxels along an axis their step exceeds 1/256 voxel, and the page table's integer math
  // would no longer be exact, so such volumes are refused rather than drawn wrong.
  constexpr int MaxAxis = 1 << 16;
  if (dims[0] > MaxAxis || dims[1] > MaxAxis || dims[2] > MaxAxis)
  {
    why << ", and an axis of more than " << MaxAxis
        << " voxels cannot be addressed exactly by 32-bit texture positions, bricked or not.";
    problem = why.str();
    return false;
  }
  // 256-voxel bricks: 1.2% overlap, and a page table of a few hundred texels for 1-2 GB volumes.
  const int brickSize = testingBrickSize > 0 ? testingBrickSize : std::min(256, max3D - 1);
  std::string atlasProblem;
  const int texelBytes = input.Encoding.BytesPerVoxel * input.Components; // every component
  if (!medvis::PlanAtlas(dims, brickSize, max3D, texelBytes, input.Atlas, atlasProblem))
  {
    why << "; in bricks: " << atlasProblem;
    problem = why.str();
    return false;
  }
  auto bytesOf = [](const medvis::AtlasLayout& a) { return a.Bytes + a.BrickCount() * 16; };
  const vtkIdType fullBytes = bytesOf(input.Atlas);
  // Over the budget: a level per brick (vtkMedVisBrickAtlas.h) in the slots the budget holds,
  // every brick at least at the coarsest level (1/8 per axis). A slot holds N^3 voxels at every
  // level, so a volume of few bricks (one brick's slot over the budget) takes bricks half as
  // large, down to 16 voxels, until its coarsest level fits.
  if (budget > 0 && fullBytes > budget)
  {
    const int rule = input.BlendMode == vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND
      ? medvis::AtlasLayout::Maximum
      : (input.BlendMode == vtkVolumeMapper::MINIMUM_INTENSITY_BLEND ? medvis::AtlasLayout::Minimum
                                                                     : medvis::AtlasLayout::Sample);
    vtkIdType coarsestBytes = 0;
    bool planned = false;
    for (int n = brickSize; !planned && n >= std::min(brickSize, 16); n /= 2)
    {
      medvis::AtlasLayout levels;
      vtkIdType needs = 0;
      planned = medvis::PlanAtlas(dims, n, max3D, texelBytes, levels, atlasProblem) &&
        medvis::PlanLevels(levels, max3D, texelBytes, budget, maxTextureBytes, rule, needs);
      coarsestBytes = n == brickSize ? needs : coarsestBytes;
      if (planned)
      {
        input.Atlas = levels;
      }
    }
    if (!planned)
    {
      why << "; its bricks need " << fullBytes << " bytes at full resolution and " << coarsestBytes
          << " at the coarsest level (1/8 per axis), more than the budget "
             "MaximumTextureMemory = "
          << budget << " bytes.";
      problem = why.str();
      input.Atlas = medvis::AtlasLayout();
      return false;
    }
  }
  if (input.Atlas.Bytes > maxTextureBytes)
  {
    why << "; its atlas needs " << input.Atlas.Bytes << " bytes at full resolution, more than the "
        << maxTextureBytes
        << " bytes one texture can address with 32-bit offsets (a budget MaximumTextureMemory "
           "below that stores a coarser level).";
    problem = why.str();
    input.Atlas = medvis::AtlasLayout();
    return false;
  }
  if (input.Overlays.Enabled())
  {
    why << "; bricked volumes are not supported with overlays (several inputs): resample it.";
    problem = why.str();
    input.Atlas = medvis::AtlasLayout();
    return false;
  }
  input.Atlas.Bricked = true;
  return true;
}

//------------------------------------------------------------------------------
bool vtkMedVisRenderRequest::ComputeGeometry(vtkMedVisRaycastMapper* mapper, vtkRenderer* renderer,
  vtkVolume* volume, const Input& input, Geometry& out)
{
  out.Frames = medvis::ComputeVolumeFrames(input.Image, volume->GetMatrix());
  const medvis::VolumeFrames& frames = out.Frames;
  vtkCamera* camera = renderer->GetActiveCamera();
  const double aspect = renderer->GetTiledAspectRatio();
  const glm::dmat4 worldToNdc =
    medvis::ToGlm(camera->GetCompositeProjectionTransformMatrix(aspect, -1.0, 1.0));
  out.TextureToNdc = worldToNdc * frames.TextureToWorld;
  out.NdcToTexture = glm::inverse(out.TextureToNdc);
  const double* eye = camera->GetPosition();
  out.EyeS = medvis::EyeRayParameter(out.NdcToTexture,
    glm::inverse(frames.TextureToWorld) * glm::dvec4(eye[0], eye[1], eye[2], 1.0));

  // Clip planes, world -> texture space in double (they follow the vtkVolume's matrix because
  // TextureToWorld includes it), degenerate ones dropped, useless ones left out.
  // (With overlays the rays span every input's box: the box holding them all, input 0's texture
  // frame, is the one planes are culled against and the screen rectangle covers.)
  const bool overlays = input.Overlays.Enabled();
  const glm::dvec3 boxMin = overlays ? input.Overlays.BoxMin : frames.TextureBoxMin;
  const glm::dvec3 boxMax = overlays ? input.Overlays.BoxMax : frames.TextureBoxMax;
  medvis::PrepareClipPlanes(mapper->GetClippingPlanes(), frames.TextureToWorld, boxMin, boxMax,
    mapper->GetClippingMode() == vtkMedVisRaycastMapper::CLIPPING_MODE_CUT_AWAY ? 1 : 0, out.Clip);
  // Cropping regions and the slice plane, in texture space (their one definition each:
  // vtkMedVisCropping.h, vtkMedVisSlicePlane.h).
  out.Crop = medvis::CropRegionsInTexture(
    medvis::CropRegionsInIndex(mapper, input.Image), frames.Dimensions);
  if (input.BlendMode == vtkVolumeMapper::SLICE_BLEND)
  {
    std::string unused; // CheckInput reported the plane's problems
    medvis::SlicePlaneIn(
      input.Property->GetSliceFunction(), frames.TextureToWorld, out.SlicePlane, unused);
  }

  int* vp = out.Viewport;
  renderer->GetTiledSizeAndOrigin(&vp[0], &vp[1], &vp[2], &vp[3]);
  if (vp[0] <= 0 || vp[1] <= 0 ||
    !medvis::ProjectBoxToViewport(out.TextureToNdc, boxMin, boxMax, vp[0], vp[1], out.Rect))
  {
    return false; // nothing of the volume is in view
  }
  out.MinSpacing = std::numeric_limits<double>::infinity();
  for (int axis = 0; axis < 3; ++axis)
  {
    // World length of one voxel step along each index axis (includes the volume's scale).
    out.MinSpacing = std::min(out.MinSpacing, glm::length(glm::dvec3(frames.IndexToWorld[axis])));
  }
  return true;
}

//------------------------------------------------------------------------------
namespace
{
// Whether some of the data box lies at or before the near plane: a ray may then start inside
// the visible bricks without crossing any of their faces.
bool NearPlaneCutsBox(
  const vtkMedVisRenderRequest::Geometry& geo, const glm::dvec3& lo, const glm::dvec3& hi)
{
  for (int corner = 0; corner < 8; ++corner)
  {
    const glm::dvec4 p(
      corner & 1 ? hi.x : lo.x, corner & 2 ? hi.y : lo.y, corner & 4 ? hi.z : lo.z, 1.0);
    const glm::dvec4 ndc = geo.TextureToNdc * p;
    if (!(ndc.w > 0.0) || ndc.z / ndc.w <= -1.0 + 1e-6)
    {
      return true;
    }
  }
  return false;
}
}

//------------------------------------------------------------------------------
vtkMedVisRenderRequest vtkMedVisRenderRequest::Resolve(vtkMedVisRaycastMapper* mapper,
  vtkRenderer* renderer, Input input, const medvis::Classification& classification,
  Geometry geometry, const Resources& resources)
{
  vtkMedVisRenderRequest r;
  r.In = std::move(input);
  r.Classification = classification;
  r.Geo = std::move(geometry);
  r.Res = resources;
  const int blend = r.In.BlendMode;
  const bool composite = blend == vtkVolumeMapper::COMPOSITE_BLEND;
  const bool prefixModes = composite || blend == vtkVolumeMapper::ADDITIVE_BLEND;
  r.Iso = blend == vtkVolumeMapper::ISOSURFACE_BLEND;
  r.DRR = blend == vtkMedVisRaycastMapper::DRR_BLEND;
  r.Average = blend == vtkVolumeMapper::AVERAGE_INTENSITY_BLEND;
  // Composite and additive rays decide a brick's visibility with the table's prefix: no
  // prefix, no leaping.
  r.Skipping = r.In.WantSkipping && resources.Bricks && (resources.Prefix || !prefixModes);
  r.UsePrefix = r.Skipping && prefixModes;
  r.UseDepth = resources.SceneDepth;
  r.CountWork = resources.WorkCounters;
  r.DepthOut = resources.DepthOut;
  // The proxy of visible bricks (it knows which modes it serves: vtkMedVisBrickProxy::RuleFor).
  // (Not for MIP and MinIP with a mask: the proxy counts the samples outside its span as one
  // value beyond the window, which a mask may leave out: vtkMedVisMask.h. Multi-component data:
  // composite and additive only.)
  // (With overlays its bricks include theirs, and the mapper leaves it out where an overlay may
  // show anything beyond input 0's bricks: vtkMedVisBrickProxy's AlsoVisible.)
  r.Proxy = resources.Proxy && r.Skipping && (r.In.Components == 1 || prefixModes) &&
    !(r.In.Mask.Enabled &&
      (blend == vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND ||
        blend == vtkVolumeMapper::MINIMUM_INTENSITY_BLEND));
  // Leaping inside the loop: not for MIP and MinIP, where deciding per brick whether it can beat
  // the ray's extreme cost more than it saved at every step measured (bench/results/perf.md).
  const bool extremes = blend == vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND ||
    blend == vtkVolumeMapper::MINIMUM_INTENSITY_BLEND;
  r.Leap = r.Skipping && (!extremes || r.In.Components > 1); // (several: vtkMedVisComponents.h)
  // The near plane may start rays inside the union of visible bricks without a crossing where
  // it cuts the data box or the faces' box (with overlays, bricks reach beyond the data box).
  r.ProxyFallback = r.Proxy &&
    (NearPlaneCutsBox(r.Geo, r.Geo.Frames.TextureBoxMin, r.Geo.Frames.TextureBoxMax) ||
      NearPlaneCutsBox(
        r.Geo, glm::make_vec3(resources.ProxyBoxMin), glm::make_vec3(resources.ProxyBoxMax)));
  r.Clipping = !r.Geo.Clip.Planes.empty();
  r.CutAway = mapper->GetClippingMode() == vtkMedVisRaycastMapper::CLIPPING_MODE_CUT_AWAY;
  // Several inputs (vtkMedVisOverlays.h): any shaded input brings the lights; each input is
  // shaded, or not, by its own property (the variant compiles the shaded ones only).
  r.OverlayShade = r.In.Overlays.ShadeMask();
  r.Lit = r.In.Shade || r.OverlayShade != 0;
  r.CutFaces = r.Lit && composite && !r.In.TwoD && r.Clipping && mapper->GetCutFaceShading();
  r.NeedGradient = r.In.Shade || r.In.GradientOpacity || r.In.TwoD || r.Iso ||
    r.In.Comp.AnyGradientOpacity || (r.In.Mask.Enabled && r.In.Mask.GradientOpacity);
  r.Cropping = r.Geo.Crop.Enabled;
  r.Slice = blend == vtkVolumeMapper::SLICE_BLEND;
  r.CheckNaN = r.In.Encoding.IsFloat();
  for (const medvis::OverlayInput& o : r.In.Overlays.Inputs)
  {
    r.CheckNaN = r.CheckNaN || o.Encoding.IsFloat(); // an overlay's NaN samples too
  }
  r.Jitter = mapper->GetUseJittering() != 0;
  r.GlobalLattice = mapper->GetGlobalSampleLattice() != 0;
  r.GhostFaces = r.GlobalLattice && medvis::HasCutFaces(r.Geo.Frames);
  // (One input of one component: other inputs and components composite their own extremes.)
  r.ExtremeDepth = mapper->GetExtremeInDepth() != 0 && !r.DepthOut && r.In.Components == 1 &&
    r.In.Overlays.Inputs.empty() &&
    (blend == vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND ||
      blend == vtkVolumeMapper::MINIMUM_INTENSITY_BLEND);
  r.Masked = r.In.Mask.Enabled;
  // With a mask, leaping reads each brick's labels (without them it decides with the union of
  // every label's visibility: exact, coarser).
  // (Multi-component data leaps by its components' ranges, a binary mask only takes away; a
  // label map's rows mix into row 0, whose component reads the bricks' label sets.)
  r.MaskBricks = r.Masked && r.Leap && resources.LabelBricks && prefixModes &&
    (r.In.Components == 1 || r.In.Mask.Labels);
  if (r.Lit)
  {
    medvis::SetUpLighting(r.In.Property, renderer, nullptr, r.Lighting);
  }

  const bool overlays = r.In.Overlays.Enabled();
  const glm::dvec3 boxDiagonal = glm::dmat3(r.Geo.Frames.TextureToWorld) *
    (overlays ? r.In.Overlays.BoxMax - r.In.Overlays.BoxMin
              : r.Geo.Frames.TextureBoxMax - r.Geo.Frames.TextureBoxMin);
  r.MaxSteps =
    static_cast<int>(std::min(1e7, std::ceil(glm::length(boxDiagonal) / resources.Step) + 2.0));

  // Window: the classification's (set, or the functions' range); the 2D table's value axis
  // spans the data's finite range when no window is set (VTK's).
  r.Window[0] = classification.Window[0];
  r.Window[1] = classification.Window[1];
  if (r.In.TwoD && !mapper->GetWindowIsSet())
  {
    double range[2];
    r.In.Scalars->GetFiniteRange(range, 0);
    r.Window[0] = range[0];
    r.Window[1] = range[1] > range[0] ? range[1] : range[0] + 1.0;
  }
  r.Width = r.Window[1] - r.Window[0];
  return r;
}

//------------------------------------------------------------------------------
vtkMedVisShaderVariant vtkMedVisRenderRequest::Variant() const
{
  // Only the features this frame uses are compiled in. Outside the window a value takes the
  // functions' end entries, unless overridden (vtkMedVisClassification.h): a variant of its
  // own, so plain scenes skip the test.
  vtkMedVisShaderVariant v;
  v.BlendName = BlendModeName(this->In.BlendMode);
  v.SceneDepth = this->UseDepth;
  v.WindowOverrides =
    this->Classification.HasOverrides || (this->In.Components > 1 && this->In.Comp.AnyOverrides);
  v.CheckNaN = this->CheckNaN; // only float textures can hold NaN
  v.ClipCutAway = this->Clipping && this->CutAway;
  v.ClipKeep = this->Clipping && !this->CutAway;
  v.Bricks = this->Skipping;
  v.Leap = this->Leap;
  v.Jitter = this->Jitter;
  v.GlobalLattice = this->GlobalLattice;
  v.GhostFaces = this->GhostFaces;
  // Lights (VTK's, in world coordinates): the count is part of the variant; with none switched
  // on and no automatic headlight, one dark light (the ambient term alone).
  v.Lights = this->Lit ? std::max<int>(1, static_cast<int>(this->Lighting.Lights.size())) : 0;
  // With overlays: which inputs shade (no gradient code for the others).
  v.MainUnshaded = this->Lit && !this->In.Shade;
  v.OverlayShade = this->OverlayShade;
  v.OverlayGradientOpacity = this->In.Overlays.GradientOpacityMask();
  v.GradientOpacity = this->In.GradientOpacity;
  v.IsoCount = this->Iso ? static_cast<int>(this->In.IsoValues.size()) : 0;
  v.TransferFunction2D = this->In.TwoD;
  v.CutFaces = this->CutFaces;
  v.Crop = this->Cropping;
  v.CountWork = this->CountWork;
  v.Proxy = this->Proxy;
  v.Mask = this->Masked ? (this->In.Mask.Labels ? 2 : 1) : 0;
  v.MaskSmooth = this->Masked && this->In.Mask.Smooth;
  v.MaskBricks = this->MaskBricks;
  v.LabelOutside = this->Masked && this->In.Mask.Outside;
  v.LabelGradientOpacity = this->Masked && this->In.Mask.GradientOpacity;
  v.LabelMix = this->Masked && this->In.Mask.Labels && this->In.Mask.BlendFactor < 1.0;
  v.DepthOut = this->DepthOut;
  v.ExtremeDepth = this->ExtremeDepth;
  v.Components = this->In.Components;
  v.Independent = this->In.Components == 1 || this->In.Comp.Independent;
  v.ComponentGradientOpacity = this->In.Components > 1 && this->In.Comp.AnyGradientOpacity;
  v.Atlas = this->In.Atlas.Bricked;
  v.Overlays = static_cast<int>(this->In.Overlays.Inputs.size());
  if (v.Components > 1)
  {
    v.BlendName = medvis::ComponentsBlendName(this->In.BlendMode);
  }
  return v;
}

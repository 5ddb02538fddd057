/**
 * @class   vtkMedVisRaycastMapper
 * @brief   Volume mapper running MedVis's own GLSL raycaster, with windowed opacity.
 *
 * A drop-in replacement for vtkGPUVolumeRayCastMapper on vtkImageData of 1-4 components:
 * the same vtkVolume, vtkVolumeProperty (colour or gray function, scalar opacity,
 * ScalarOpacityUnitDistance, nearest/linear interpolation), camera and blend mode give the
 * same picture. It is not built on VTK's GPU mapper: it owns its OpenGL objects and its ray
 * loop (Shaders/medvis_raycast_fs.glsl), which is what lets it do what VTK's cannot:
 *
 *  - Windowing without rebuilding anything. SetWindow(lo, hi) stretches the transfer
 *    functions over [lo, hi] at render time (two uniforms): no texture upload and no shader
 *    build, which GetVolumeUploadCount(), GetTransferFunctionUploadCount() and
 *    GetShaderBuildCount() make checkable. Values outside the window take the functions'
 *    end values, or the Below/Above window colour and opacity overrides.
 *  - A correct MinIP, exact per-ray box intervals robust for axis-parallel rays, and rays
 *    built in double-precision volume-local frames (far-from-origin data renders cleanly).
 *
 *  - Clip planes without limit: any number of oblique planes (vtkAbstractMapper's
 *    AddClippingPlane / SetClippingPlanes, world coordinates, following the vtkVolume's
 *    matrix), in keep mode (VTK's meaning) or cut-away mode (the planes' convex region is
 *    removed; a ray may keep two segments). Each ray's visible interval is computed from the
 *    planes before marching, so a cut face shows the data exactly on the plane. The planes live
 *    in a small RGBA32F texture re-uploaded only when they change (GetClippingPlaneUploadCount):
 *    moving a plane costs no shader build and no volume upload. Planes with a zero or
 *    non-finite normal/origin are ignored with a warning (once per cause).
 *
 * Blend modes: composite (front to back, early ray termination), maximum, minimum, average
 * and additive intensity, isosurface (VTK_ISO_SURFACE: the property's iso values, several at
 * once, each crossing refined on the interpolated field to far below a step, shaded, writing
 * the depth buffer), and DRR_BLEND (a digitally reconstructed radiograph, SetMuWater).
 * MIP and MinIP can write their extreme as depth instead (ExtremeInDepth, off by default), for
 * compositors that keep the nearest depth (ParaView's ranks).
 * Surfaces without a gradient volume: gradients come from the 3D texture on the fly (central
 * differences, world-space through the spacing, direction and volume matrices;
 * vtkMedVisShading.h defines them and the lighting), for shading (the property's Shade,
 * Ambient, Diffuse, Specular, SpecularPower with the renderer's lights: headlight, camera and
 * scene lights, positional and spot lights), gradient-magnitude opacity, and 2D transfer
 * functions over value x |gradient| (vtkVolumeProperty::SetTransferFunction2D, composite).
 * Multi-component data (2-4 components, every scalar type above, one 2-4 channel texture in the
 * scalars' native precision): with the property's IndependentComponents on, each component
 * goes through its own functions (vtkVolumeProperty index 0-3) over its own window
 * (SetWindow(component, lo, hi)), weighted by ComponentWeight, in composite, MIP, MinIP,
 * average, additive, isosurface and slice blending; off, 2 components are colour (component 0)
 * + opacity (component 1) and 4 are RGB + opacity, in composite, MIP, MinIP (the sample whose
 * opacity component is extreme, in its own colour), average, additive (component 0's value
 * weighted by the opacity component's opacity) and slice blending. How the components combine
 * per sample (VTK's rules, and where and why we differ: composite combines optical depths so
 * that the picture does not depend on the step, and reaches VTK's as its step shrinks; VTK's
 * MinIP colour slip and its 2-component dependent MIP, which compares a channel the texture
 * does not hold, are not copied) is defined in Private/vtkMedVisComponents.h; the reference
 * raycaster computes the same. Composite shades each component with its own gradient,
 * material and gradient-opacity function (dependent components: the opacity component's
 * gradient). Isosurfaces of independent components are VTK 9.1's: the surface of the
 * component of largest ComponentWeight (the first of equal ones) at the property's iso
 * values in that component's data units (VTK normalises them with component 0's range, the
 * same where the ranges agree), refined, shaded and depth-written as for one component with
 * that component's row, material, gradient and gradient opacity. Slices of independent
 * components (VTK 9.1's slice shader has no independent-component path: our definition)
 * combine the plane's one sample as MIP combines its extremes. The window overrides and
 * cropping apply to every component. Refused with an error, nothing drawn: isosurfaces of
 * dependent components (VTK 9.1 tests component 0, a colour, against the iso values: no
 * meaning, refused as VTK has none), DRR (our own mode integrates one attenuation field in
 * Hounsfield units; extract one component), 3 dependent components (VTK has no meaning for
 * them either) and more than 4 components. 2D transfer functions (composite) of independent
 * components: one table per component (vtkVolumeProperty::SetTransferFunction2D(i, image), VTK
 * 9.1's), read at the component's value over its window (default: its finite data range, as for
 * one component) and its own gradient magnitude over 0 .. 0.25 window width / mean spacing (the
 * window stretches both axes: two uniforms per component, no upload), combined with
 * ComponentWeight and shaded per component as the 1D ones, no gradient-opacity function (the
 * tables hold it, as in VTK); the tables are stacked in one RGBA32F texture, re-uploaded only
 * when one changes (Private/vtkMedVisTransferFunction2D.h). A component without its table is an
 * error (VTK 9.1 draws it with an unbound texture). Dependent components read the one table of
 * index 0 (VTK 9.1's): 2 components the colour at component 0's value and the opacity at
 * component 1's, 4 components RGB direct and the opacity at component 3's, both at the opacity
 * component's gradient magnitude and shaded with it (our dependent definition; VTK 9.1 reads the
 * table at component 0's gradient, and for 2 components takes the sample's opacity from the
 * colour component's texel, which we take for a slip). Masks and label maps over
 * several components: see the masks paragraph below.
 * Cut-face shading (composite) shades every shaded component with the plane's normal near the
 * cut, as for one component.
 * Dependent components take the component-0 ScalarOpacityUnitDistance, VTK's GPU mapper that of
 * the opacity component (1 or 3), and it stretches RGB over the data's range: see
 * vtkMedVisComponents.h.
 * Multi-component frames skip empty space in every mode above but slice, exact, inside the ray
 * loop (the brick grid holds each component's range): composite and additive leap where every
 * component that adds opacity is transparent over its range under its own table row and window
 * (one visibility prefix row per table row, rebuilt with the tables; the brick proxy keeps the
 * bricks the same rule leaves visible), MIP and MinIP where no component's range can beat its
 * running extreme (dependent: the opacity component's; a tie keeps the first sample), average
 * where every component's range misses AverageIPScalarRange (dependent: component 0's), and
 * isosurfaces where the surface's component's range holds no iso value.
 * Cut faces of clip planes can be shaded with the plane's normal (SetCutFaceShading).
 *
 * Cropping (vtkVolumeMapper's SetCropping, SetCroppingRegionPlanes, SetCroppingRegionFlags,
 * every preset and any set of the 27 flags), VTK 9.1's meaning: region planes in the data
 * frame along the index axes (origin + spacing * index), region x + 3y + 9z visible where its
 * bit is set (Private/vtkMedVisCropping.h). Exact like clip planes: each ray's visible
 * segments (box, near plane, clip planes) are cut at the region planes before marching,
 * adjacent visible cells merged (an all-on crop samples exactly as none), the first sample of
 * a segment on its crop face; skipping and the proxy only restrict further (images identical
 * with them on or off). Moving the planes or changing the flags sets uniforms only.
 *
 * Slice blending (SetBlendModeToSlice, vtkVolumeProperty::SetSliceFunction with a vtkPlane in
 * world coordinates): each ray shows the value where it crosses the plane, if that point is
 * visible (box, clip planes, cropping, opaque geometry), sampled with the property's
 * interpolation and classified with the window: (rgb * a, a), a the scalar opacity not
 * corrected for any distance, as VTK 9.1's GPU mapper; unlike VTK's, no shading and the
 * crossing clipped and cropped (Shaders/medvis_raycast_slice.glsl). A missing, non-plane or
 * degenerate slice function is an error and draws nothing.
 *
 * Masks and label maps (VTK 9.1's API: SetMaskInput, SetMaskType, MaskBlendFactor,
 * vtkVolumeProperty::SetLabelColor / SetLabelScalarOpacity / SetLabelGradientOpacity per label,
 * label 0 meaning "not masked"; the definition is in Private/vtkMedVisMask.h). Binary masks
 * apply in every blend mode, as VTK 9.1's: composite multiplies the opacity outside by
 * 1 - MaskBlendFactor (1D or 2D transfer functions); average, additive and DRR weigh a sample
 * outside by 1 - MaskBlendFactor; MIP, MinIP, isosurface and slice leave a sample (crossing,
 * slice point) outside out, whatever the factor; at the default factor 1 every mode is VTK's
 * (VTK ignores the factor for binary masks). Label maps apply in composite blending, as in VTK
 * 9.1's GPU mapper, whose other modes ignore the labels: ours refuses a label map with another
 * mode (an error, nothing drawn). With 1D transfer functions a label's functions mix into the
 * property's; with a 2D transfer function (one component; several: refused) a label with a row
 * takes its own colour and scalar opacity where it has them, else the table's, mixed by
 * MaskBlendFactor, label rows read at the table's value axis (our definition,
 * Private/vtkMedVisMask.h; label gradient opacity on the label's share only).
 * With multi-component data (Private/vtkMedVisMask.h): binary masks in every mode the
 * components support (composite, MIP, MinIP, average, additive, isosurface, slice; independent
 * and dependent components), by the same rule applied to the combined sample (composite: its
 * opacity per unit distance times 1 - MaskBlendFactor outside; average and additive: each
 * component's terms weighed so; the others leave samples outside out); label maps in composite
 * over every layout the components support, a label's colour and scalar opacity taking the
 * place of the property's functions of index 0 where those are read (mixed by
 * MaskBlendFactor): independent, component 0's row at component 0's value, the other components
 * as without labels; dependent 2 components, the colour at component 0's value and the opacity
 * at component 1's; dependent RGBA, the opacity at component 3's value, and the colour, for a
 * label with a colour function of its own, read at component 3's value in place of the direct
 * RGB (without one the direct RGB stays: the property's colour is the direct RGB there). VTK 9.1
 * reads the label's functions at component 0's value whatever the layout (for dependent data a
 * colour channel): not copied. Label gradient opacity with several components: the component
 * the labels mix into (independent: 0; dependent: the opacity component) takes the label rule
 * with its own gradient, in place of its own gradient opacity. Empty-space skipping stays exact
 * and label-aware with them (the labels' component reads the bricks' label sets, the others
 * their own rows; images identical with skipping and the proxy on or off). Cost over the
 * components alone: the mask fetch per sample, one label-table fetch per row-0 look-up of a
 * labelled sample (dependent 2 components: two) and, leaping, one label-set and two prefix
 * fetches per brick look-up.
 * TestMedVisRaycastMaskComponents (and its group labels) holds them to the reference.
 * Supported geometry: a
 * mask with one 8- or 16-bit integer component (values >= 0) and the volume's direction matrix
 * whose first and last points are the volume's (the same world box): on the volume's grid, or
 * with its own dimensions and spacing, sampled in its own index frame. Any other mask (another
 * box, direction or type) and a label function on a label outside 1..255 are refused with an
 * error and nothing is drawn. A label without functions (or without one of them) uses the
 * property's own (VTK's fallback).
 * Beyond VTK: label boundaries at sub-voxel precision (SmoothLabelBoundaries, default on; the
 * label whose trilinearly interpolated indicator is largest: the 8 corner labels in one
 * textureGather call per sample instead of 1 texel fetch, 8 fetches without
 * GL_ARB_texture_gather; for it the mask texture holds z pairs, twice the mask's voxel bytes,
 * nearest boundaries once), and MaskBlendFactor on binary masks (above; VTK ignores it there, its
 * default 1 gives VTK's picture). Empty-space skipping stays exact (images identical with it on
 * or off, in every mode with a binary mask; MIP and MinIP with a mask do without the brick
 * proxy) and
 * label-aware: each brick knows the labels its samples can read (a 32-bit set per brick, built
 * once per mask upload and brick level, with a visibility-prefix row per distinct set: two
 * fetches per brick look-up), and is leapt only when every one of them is transparent over the
 * brick's value range (labels >= 31 share one conservative bit, beyond 64 distinct sets a brick
 * takes the row of every label). A label map classifies each sample with one table fetch (the
 * label table's row 0 is the property's table; at a MaskBlendFactor below 1, a shader variant
 * of its own, two). What a label map costs against the volume alone:
 * bench/results/perf.md, "A label map over the CT against the CT alone" (on llvmpipe still
 * above issue 15's 1.3x: the mask fetch and the per-brick label sets are paid by every
 * sample and brick look-up, Shaders/medvis_raycast_mask.glsl). The brick
 * proxy stays exact but coarser: it counts a brick visible when the property's table or any
 * label row is visible for its values.
 * vtkVolumeProperty::SetLabelGradientOpacity: each label's gradient-magnitude opacity, VTK's
 * formula (each part of the MaskBlendFactor mix takes its own before mixing); a label without
 * one keeps the property's gradient opacity where that applies (VTK gives such a label none),
 * DisableGradientOpacity turns off both (VTK's). One row per label in a gradient-opacity table,
 * rebuilt only when a label's or the property's function changes; a shader variant of its own
 * (two more filtered fetches per visible sample). Window overrides (Below/AboveWindowColor and
 * Opacity) act on label rows as on the property's table, and a label's own function without
 * Clamping gives 0 outside the window (its rows' outside values, resolved per row, re-sampled
 * when an override changes, never for a window). TestMedVisRaycastMasks holds both to the
 * reference raycaster.
 * Platform limit seen on Mesa's llvmpipe: it ends a shader invocation's loops after 65535
 * iterations in all, so a ray of more samples than that is cut short there. Loops per sample
 * count too: the smooth label rule is written out for this reason (TestMedVisStress
 * "labels-long-rays"); shading's gradient and light loops and the isosurface loops still count.
 *
 * Render to image and image-space level of detail (as vtkGPUVolumeRayCastMapper's
 * RenderToImage, GetColorImage, GetDepthImage, ImageSampleDistance and its minimum and maximum):
 * both draw the ray pass into an offscreen target of the mapper's own (colour and depth, sized to
 * the ray grid, floor(viewport / image sample distance)). With RenderToImage the window is left
 * untouched and the target is read back into the colour and depth images (the depth of the first
 * visible sample, per mode: see SetRenderToImage; vtkMedVisReferenceRaycaster::GetDepth has the
 * same definition). Otherwise a grid coarser (or finer) than the pixels is upscaled bilinearly
 * into the window, premultiplied "over" what is drawn there; isosurfaces write the depth of the
 * four texels read (their bilinear blend where all four hit, else the nearest), so geometry drawn
 * later still intersects them, though at the coarse grid's precision (TestMedVisImageSampleDistance
 * prints the median and 95th-percentile depth difference against full resolution). Opaque
 * geometry occludes on the coarse grid (its depth resolved to the grid's texels, nearest), so
 * the volume may bleed up to one ray spacing over an occluder's edge; a multisampled window
 * cannot be resolved onto a coarser grid, and there the volume is drawn without occlusion (with
 * a warning). At image sample distance 1 without RenderToImage no target is used: the rays go
 * straight into the window, bit for bit as before. While interacting (AutoAdjustSampleDistances)
 * the frame timer's work reduction is shared between the two levers: the step grows first, up to
 * twice the still step, then the image distance takes the rest, then the step again
 * (vtkMedVisFrameTimer::Share): at equal work, past about twice the still step a coarser grid
 * with a step of two gave a smaller error than a longer step alone (TestMedVisImageSampleDistance
 * -measure prints the comparison on the head phantom; bench/results/perf.md, "Image-space against
 * step-based level of detail", compares the two on the real CT).
 *
 * Several inputs in one picture (issue 19: PET/CT, MR/CT fusion): besides its input (input 0,
 * with the vtkVolume's property and matrix) the mapper takes up to 3 overlays (inputs 1..3:
 * SetOverlayInputData / SetOverlayInputConnection), each with its own grid (origin, spacing,
 * direction matrix, extent, scalar type), vtkVolumeProperty (SetOverlayProperty), registration
 * matrix (SetOverlayMatrix: overlay data frame -> input 0's data frame; the vtkVolume's matrix
 * then places the fused scene) and window (SetOverlayWindow: uniforms only, no upload). Every
 * ray samples all inputs at the same positions on one step, each in its own texture frame, an
 * input contributing only inside its own box (the ray spans the union of the boxes); composite
 * adds the inputs' optical depths per sample (two identical inputs draw what one draws with half
 * the unit distance), MIP and MinIP take each input's extreme and combine them into one pixel
 * (Private/vtkMedVisOverlays.h defines both; vtkMedVisReferenceRaycaster renders the same). Clip
 * planes (world) cut every input. Why not VTK's vtkMultiVolume with input ports: VTK 9.1's
 * vtkMultiVolume computes its bounds only for a vtkGPUVolumeRayCastMapper (a SafeDownCast in
 * vtkMultiVolume::GetBounds), so it cannot drive another mapper; the overlay calls are plain
 * methods that also work from Python. With overlays, refused (an error, nothing drawn): blend
 * modes other than composite, MIP and MinIP, multi-component inputs, masks, cropping, 2D transfer
 * functions, bricked (atlas) volumes, an overlay without a property, with other than one
 * component, or with a singular or non-affine registration matrix. Shading and gradient opacity
 * work with overlays (composite): each input whose property shades is shaded with its own
 * gradient (in its own texture and index frame, turned into world normals through its own
 * matrices) and its own material under the renderer's lights, the others stay flat; each
 * input's gradient-opacity function scales its own opacity at its own |gradient|; the colours
 * combine as above (Private/vtkMedVisOverlays.h, where it differs from VTK 9.1's multi-volume
 * shading too). Only frames with such an input compile gradient code, and only for the inputs
 * that need it. Composite rays leap over a brick of input 0 only where input 0
 * and every overlay are invisible there (each overlay's value range over input 0's bricks, Private/
 * vtkMedVisOverlayBricks.h, built when an overlay's data or registration changes, judged per
 * frame by its own table and window: exact, a window change still uploads nothing), and over
 * the stretches of a ray beyond input 0's bricks where no overlay can show anything there (each
 * overlay's value range beyond them, built with those ranges); the brick proxy (composite, MIP,
 * MinIP) starts and ends rays at the bricks where some input can show anything, and is left out
 * where an overlay may show anything beyond input 0's bricks (exact either way). The window
 * overrides (Below/AboveWindow*) apply to input 0 only. Cost per overlay: its voxels in their
 * native precision, a 64 KiB table and its 16 KiB visibility prefix on the GPU, 8 bytes per brick
 * of input 0; per sample where it may show something one multiply-add per axis (its ray is set up
 * once per ray), a box test and, where it covers the sample, one 3D and one table fetch; the
 * logarithms of the combination only where two or more inputs colour a sample; an overlay that
 * shades or has a gradient opacity six more 3D fetches (and the lighting sum) where visible
 * (bench/results/fusion.md measures one input against two on the real CT against the 1.6x
 * target, with what a frame's work goes to).
 *
 * Skipped work: a min/max brick grid lets rays leap over bricks that cannot change their pixel
 * (EmptySpaceSkipping, exact), and the proxy of the visible bricks starts and stops each ray at
 * the bricks that can show anything (ProxyGeometry, exact); composite rays stop at
 * EarlyRayTerminationThreshold, MIP/MinIP rays once they reach the table's flat end (or leave
 * the window, where an override is set); while the camera moves the step grows to meet the
 * render window's desired update rate (MaximumInteractiveSampleDistanceFactor). Each feature
 * combination is its own shader variant, built when first needed; the 16 most recently used stay
 * compiled, older ones are released entirely (a program holds megabytes of driver memory; the
 * mapper owns its programs, so VTK's shader cache does not keep their sources either).
 *
 * Volumes larger than one 3D texture (issue 16): a volume (1-4 components) beyond
 * GL_MAX_3D_TEXTURE_SIZE along any axis (2048 on llvmpipe) is drawn, with no user setting,
 * from a brick atlas: bricks of 256^3 voxels with one voxel of overlap in one atlas texture in
 * the scalars' precision (every component in the slot's channels), and a page table the one
 * ray loop reads per fetch
 * (Private/vtkMedVisBrickAtlas.h says why an atlas and not one pass per brick, and its cost).
 * The largest real volume rendered so far: the shared whole-body CT reduced 4x in plane (mean
 * of 4x4 voxels) and stacked along z to 128x128x8339 int16 (273 MB), 4.07x llvmpipe's limit,
 * from 33 bricks of 128x128x256 (texture 1.033x the voxel bytes), with no setting; it matches the
 * reference raycaster (composite, MIP) and a part of it equals one texture of that part within
 * 1/255 (TestMedVisRaycastBricking -group beyond); and 512x512x2152 (1.1 GB, 1.05x the limit).
 * Every blend mode, clip planes, cropping, shading, isosurfaces, skipping and windowing (no
 * upload) work unchanged; TestMedVisRaycastBricking holds bricked images to the single
 * texture's within 1/255 and prints the differences. Over MaximumTextureMemory each brick is
 * drawn at a level of its own (1/1, 1/2, 1/4 or 1/8 per axis; an octree whose coarser bricks
 * cover 2^3 finer ones in slots of the same size): every visible brick at least at 1/8, then
 * refined one child brick at a time, those in the view frustum, the nearest and the coarsest
 * first, while the slots the budget holds last (far bricks stay coarser; Private/
 * vtkMedVisBrickResidency.h); a coarser voxel is the finer voxel at its place (MIP the maximum,
 * MinIP the minimum of its 3^3 neighbourhood), and
 * gradients there difference over the level's own voxels. A still frame re-plans the same and
 * uploads nothing; a moving camera uploads the bricks that became finer (a slot whose brick is
 * no longer drawn is reused). GetAtlasLevel, GetResidentBrickCountAtLevel and
 * GetDrawnBrickCountAtLevel report it; TestMedVisRaycastBricking prints the image error against
 * full resolution. Only what can be seen is resident: for composite and additive
 * of one component (no mask, no 2D table, skipping on) a brick whose values are all transparent
 * under the table and the window is not uploaded (exact: it reads as its minimum; shaded, the
 * visible bricks' face neighbours stay resident for the gradients, and the texture keeps every
 * slot: shaded, uploads are saved, not memory); a window that reveals bricks
 * uploads just those, one that hides uploads nothing (GetResidentBrickCount,
 * GetLastUploadedBrickCount, GetVolumeTextureBytes; Private/vtkMedVisBrickResidency.h). Not
 * supported yet: filtering across level seams (where a fine brick meets a coarse one the field
 * steps between their values; making the finer brick's face texels the coarser level's field,
 * continuous across the seam, was tried and left out: on the phantom's level-per-brick views it
 * changed the error against full resolution by +0.02/255 RMSE at most, the seams are not where
 * the coarse levels' error lies), axes beyond 2^16 voxels (refused), and more than one atlas
 * texture (a volume whose atlas exceeds the GL limit cubed, or one texture of more than
 * 2^31 - 1 bytes, whose texel offsets overflow 32-bit index math, is refused; a budget below
 * that stores coarser levels; TestMedVisRaycastBrickingLimits). A shading caveat: exactly on the
 * voxel lattice next to an edge, an atlas position about 1e-5 voxel off turns one texture's
 * gradient of exactly 0 (unlit) into a tiny one (lit); TestMedVisRaycastBricking -group stress
 * prints it.
 *
 * Cost: the scalars are uploaded once in their native precision (1 byte per voxel for 8-bit
 * data, 2 for 16-bit, 4 for float, int32 and double are converted to float; times the number
 * of components) and again only
 * when the input changes; the colour+opacity table is 4096 RGBA floats (64 KiB), rebuilt only
 * when the functions change (with a 16 KiB visibility prefix of it; multi-component data adds
 * 64 KiB per component, one row each, and 16 KiB of prefix per row); the brick grid adds 2
 * codes per brick and component (0.4% of 16-bit voxel bytes at 8^3) and one CPU pass over the
 * voxels per upload; the offscreen target (RenderToImage or an image sample distance other than 1)
 * 8 bytes per pixel of the ray grid, and per frame one clear and either one textured quad over the
 * volume's rectangle or one read-back of both images. Per frame: one blit of the depth buffer when
 * opaque geometry is in the renderer (multisampled windows included), one full-screen pass clipped
 * to the volume's screen rectangle, and per ray one loop over the clip planes (when there are any),
 * one grid fetch per brick crossed and one texture fetch and one table fetch per sample in visible
 * bricks; six more texture fetches per visible sample when a gradient is needed (shading, gradient
 * opacity, 2D transfer function), and about a dozen per surface crossing for refinement.
 */
#ifndef vtkMedVisRaycastMapper_h
#define vtkMedVisRaycastMapper_h

#include "vtkMedVisVolumeRaycastModule.h" // For export macro
#include "vtkVolumeMapper.h"

#include <memory> // For std::unique_ptr

class vtkAlgorithmOutput;
class vtkImageData;
class vtkMatrix4x4;
class vtkRenderer;
class vtkVolume;
class vtkVolumeProperty;
class vtkWindow;

class VTKMEDVISVOLUMERAYCAST_EXPORT vtkMedVisRaycastMapper : public vtkVolumeMapper
{
public:
  static vtkMedVisRaycastMapper* New();
  vtkTypeMacro(vtkMedVisRaycastMapper, vtkVolumeMapper);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Distance between samples along a ray in world units (default 1.0), used when
   * AutoAdjustSampleDistances and LockSampleDistanceToInputSpacing are off.
   */
  vtkSetClampMacro(SampleDistance, double, 1e-9, 1e9);
  vtkGetMacro(SampleDistance, double);
  ///@}

  ///@{
  /**
   * As in vtkGPUVolumeRayCastMapper (default on): for a still render the sample distance is
   * the smallest voxel spacing in world units (including the vtkVolume's scale).
   */
  vtkSetClampMacro(AutoAdjustSampleDistances, vtkTypeBool, 0, 1);
  vtkGetMacro(AutoAdjustSampleDistances, vtkTypeBool);
  vtkBooleanMacro(AutoAdjustSampleDistances, vtkTypeBool);
  ///@}

  ///@{
  /**
   * As in vtkGPUVolumeRayCastMapper (default off; used when AutoAdjustSampleDistances is off):
   * the sample distance snaps to vtkVolumeMapper::SpacingAdjustedSampleDistance (half the mean
   * spacing, shorter for volumes under 100 voxels across).
   */
  vtkSetClampMacro(LockSampleDistanceToInputSpacing, vtkTypeBool, 0, 1);
  vtkGetMacro(LockSampleDistanceToInputSpacing, vtkTypeBool);
  vtkBooleanMacro(LockSampleDistanceToInputSpacing, vtkTypeBool);
  ///@}

  /** The sample distance (world units) used by the last render. */
  vtkGetMacro(ActualSampleDistance, double);

  ///@{
  /**
   * Composite rays stop once their opacity exceeds this value (default 0.998, so the
   * skipped remainder changes a pixel by less than half an 8-bit step). 1 disables it.
   */
  vtkSetClampMacro(EarlyRayTerminationThreshold, double, 0.5, 1.0);
  vtkGetMacro(EarlyRayTerminationThreshold, double);
  ///@}

  /**
   * Blend modes beyond VTK's: DRR_BLEND renders a digitally reconstructed radiograph (the same
   * value as vtkMedVisReferenceRaycaster::DRR_BLEND). SetBlendMode(DRR_BLEND) or
   * SetBlendModeToDRR().
   */
  enum
  {
    DRR_BLEND = 32
  };
  void SetBlendModeToDRR() { this->SetBlendMode(DRR_BLEND); }

  ///@{
  /**
   * DRR: the pixel is 1 - exp(-integral of mu ds), white where the attenuation is high, with
   * mu = MuWater * max(0, 1 + v / 1000) for a value v in HU, per world unit (default 0.02 per mm,
   * water at about 70 keV). With a window set, values below its lower bound do not attenuate
   * and values above its upper bound attenuate as the upper bound (a bone or soft-tissue DRR).
   */
  vtkSetClampMacro(MuWater, double, 0.0, 1e6);
  vtkGetMacro(MuWater, double);
  ///@}

  ///@{
  /**
   * Cut faces of clip planes, shaded composite (default off): samples within CutFaceThickness
   * voxels (default 1, index units along the ray) after a ray enters through a clip plane are
   * shaded with the plane's normal (facing the eye) instead of the data's gradient, so that a
   * cut shows as a flat lit face. (Not in 2D transfer-function mode.)
   */
  vtkSetMacro(CutFaceShading, vtkTypeBool);
  vtkGetMacro(CutFaceShading, vtkTypeBool);
  vtkBooleanMacro(CutFaceShading, vtkTypeBool);
  vtkSetClampMacro(CutFaceThickness, double, 0.0, 1e9);
  vtkGetMacro(CutFaceThickness, double);
  ///@}

  ///@{
  /**
   * Empty-space skipping (default on). A min/max grid of BrickSize^3-voxel bricks (default 8) and
   * its coarser levels, built on the CPU (vtkSMPTools) once per volume upload, lets rays leap
   * over bricks that
   * cannot change their pixel: bricks whose values are all transparent under the current
   * transfer function and window (composite, additive), whose maximum cannot beat the ray's
   * current maximum (MIP; minimum for MinIP), or whose values all miss AverageIPScalarRange
   * (average). The decision is made per frame in the shader from the window and a table derived
   * from the transfer function, so neither a window change nor a transfer-function change
   * rebuilds the grid. Leaping lands on exactly the samples a full march takes: the picture
   * does not change. MIP (MinIP) rays also stop once they reach a value above (below) the
   * window, since every such value gives the same pixel.
   */
  vtkSetMacro(EmptySpaceSkipping, vtkTypeBool);
  vtkGetMacro(EmptySpaceSkipping, vtkTypeBool);
  vtkBooleanMacro(EmptySpaceSkipping, vtkTypeBool);
  vtkSetClampMacro(BrickSize, int, 2, 64);
  vtkGetMacro(BrickSize, int);
  ///@}

  /**
   * Bricks of the pyramid (BrickSize and up to three levels twice as coarse each) the last frame
   * leapt with: the level whose bricks hold about 2 samples at the frame's step (8 for the modes
   * the brick proxy does not serve).
   */
  vtkGetMacro(LastBrickSize, int);

  ///@{
  /**
   * Proxy geometry of the visible bricks (default on; used with EmptySpaceSkipping by composite
   * and additive blending, and by MIP and MinIP of integer data). Before the rays, the faces
   * bounding the bricks that can show anything under the table and the window are rasterised,
   * so that each ray starts one voxel before its first visible brick and stops one voxel after
   * its last, and a pixel whose ray meets none costs one texel fetch instead of a march through
   * empty bricks. For MIP and MinIP a brick "shows" when a value in it reaches past the table's
   * flat end beyond the window. The picture is the one of a full march. The faces are rebuilt on
   * the CPU when the table, the window or the brick level changes (one pass over the bricks, no
   * texture); a frame draws them into a 16-byte-per-pixel target, unless more than 90% of the
   * bricks are visible (the pass would cost more than it saves). MIP and MinIP do not leap
   * inside the ray loop: it cost more than it saved at every step measured.
   */
  vtkSetMacro(ProxyGeometry, bool);
  vtkGetMacro(ProxyGeometry, bool);
  vtkBooleanMacro(ProxyGeometry, bool);
  ///@}
  /** Faces the last frame's proxy drew and its visible bricks (0 when the frame drew none). */
  vtkGetMacro(LastProxyFaceCount, vtkIdType);
  vtkGetMacro(LastProxyVisibleBricks, vtkIdType);

  ///@{
  /**
   * Jittered ray starts (default off, as vtkGPUVolumeRayCastMapper's UseJittering): each pixel
   * starts its samples at its own fraction of a step (interleaved gradient noise, a fixed
   * pattern so that a still scene does not flicker), trading the wood-grain banding of coarse
   * steps for fine noise. The entry and exit points stay exact; the integrated thickness does
   * not change.
   */
  vtkSetClampMacro(UseJittering, vtkTypeBool, 0, 1);
  vtkGetMacro(UseJittering, vtkTypeBool);
  vtkBooleanMacro(UseJittering, vtkTypeBool);
  ///@}

  ///@{
  /**
   * Global sample lattice (default off: each segment's samples start at its entry point). On,
   * every ray's samples lie at whole steps from the near plane (shifted by the pixel's jitter
   * when UseJittering is on), whatever box the ray enters: pieces of one volume drawn by
   * separate mappers (ParaView's ranks) sample the points one mapper would sample for the whole.
   * The entry and exit samples stay exact (the trapezoidal rule keeps the thickness). Like
   * jitter, it moves the samples against the data, so at coarse steps the picture changes about
   * as much as with UseJittering (the composite test scene at its one-voxel step).
   * A piece of a distributed volume delivered with ghost cells (the cell ghost array
   * vtkGhostType, DUPLICATECELL; or the point one) is drawn over its own cells only, the ghosts
   * kept in the texture for gradients and interpolation (Private/vtkMedVisGhostExtent.h), with or
   * without the lattice. With it, a face with ghosts beyond it (a cut between two pieces) takes
   * no exact sample: the segment's end moves to the first lattice point at or beyond the face,
   * which the neighbour's segment starts on, so the pieces composited front to back by "over"
   * give the whole's picture (TestMedVisGhostPieces: two ghost layers for shading at steps up to
   * one voxel, one without gradients).
   */
  vtkSetClampMacro(GlobalSampleLattice, vtkTypeBool, 0, 1);
  vtkGetMacro(GlobalSampleLattice, vtkTypeBool);
  vtkBooleanMacro(GlobalSampleLattice, vtkTypeBool);
  ///@}

  ///@{
  /**
   * ExtremeInDepth (default off): MIP and MinIP write the extreme they found as the fragment's
   * depth instead of leaving the depth alone, so that a compositor that keeps the nearest
   * depth per pixel keeps the extreme over all pieces of a distributed volume (IceT's z-buffer
   * compositing under ParaView: the "MedVis Volume" representation turns it on with more than
   * one rank). Depth = 0.5 (1 - t) for MIP, 0.5 t for MinIP, t the window-normalised extreme
   * clamped to [0, 1] (every value beyond the window classifies alike, so ties show the same
   * colour); always below the cleared depth 1, so a dark extreme is still written. The depth
   * then means a value, not a place: opaque geometry in the same framebuffer would be hidden or
   * shown wrongly by it, so the caller must keep other geometry out (the representation
   * refuses that case). Ignored by the other modes, multi-component data, overlays and
   * RenderToImage (whose depth image is the extreme's position). Its own shader variant
   * (MEDVIS_EXTREME_DEPTH), compiled only when it is on.
   */
  vtkSetClampMacro(ExtremeInDepth, vtkTypeBool, 0, 1);
  vtkGetMacro(ExtremeInDepth, vtkTypeBool);
  vtkBooleanMacro(ExtremeInDepth, vtkTypeBool);
  ///@}

  ///@{
  /**
   * Interactive level of detail, with AutoAdjustSampleDistances on. While the render window
   * asks for interactive frames (the vtkVolume's allocated render time, set from
   * vtkRenderWindow::DesiredUpdateRate as for VTK's mappers, is below one second), the sample
   * distance grows by up to this factor (default 4; 1 disables) until the measured time of a
   * frame fits the allocated time (the GPU time, or the wall-clock period between consecutive
   * interactive frames where that is longer: llvmpipe's timer queries miss its work); a still
   * render (the interactor's StillUpdateRate) is drawn at full quality.
   * GetLastSampleDistanceFactor() says what the last frame used.
   */
  vtkSetClampMacro(MaximumInteractiveSampleDistanceFactor, double, 1.0, 16.0);
  vtkGetMacro(MaximumInteractiveSampleDistanceFactor, double);
  vtkGetMacro(LastSampleDistanceFactor, double);
  ///@}

  ///@{
  /**
   * Image-space level of detail, as vtkGPUVolumeRayCastMapper's (same defaults and clamps):
   * pixels between rays. With AutoAdjustSampleDistances off, every frame casts its rays on a
   * grid ImageSampleDistance pixels apart (default 1: one ray per pixel; 2: one per 2 x 2
   * pixels; below 1 several per pixel), into an offscreen target of floor(viewport /
   * distance) pixels that is upscaled bilinearly into the window (premultiplied "over" what
   * is drawn there). With it on, ImageSampleDistance is not used: still frames cast one ray
   * per pixel, and interactive frames share the frame timer's work reduction between the step
   * (up to MaximumInteractiveSampleDistanceFactor) and the image distance, within
   * [MinimumImageSampleDistance, MaximumImageSampleDistance] (defaults 1 and 10): the step
   * grows first, to twice the still step, then the image distance on the ladder 1.5, 2, 3, 4,
   * 6, 8, ..., then the step again (see the class doc for why in that order).
   * GetLastImageSampleDistance() says what the last frame used. At distance 1 without
   * RenderToImage the rays are drawn straight into the window, as before.
   */
  vtkSetClampMacro(ImageSampleDistance, float, 0.1f, 100.0f);
  vtkGetMacro(ImageSampleDistance, float);
  vtkSetClampMacro(MinimumImageSampleDistance, float, 0.1f, 100.0f);
  vtkGetMacro(MinimumImageSampleDistance, float);
  vtkSetClampMacro(MaximumImageSampleDistance, float, 0.1f, 100.0f);
  vtkGetMacro(MaximumImageSampleDistance, float);
  vtkGetMacro(LastImageSampleDistance, double);
  ///@}

  ///@{
  /**
   * Render to image (default off), as vtkGPUVolumeRayCastMapper's: the volume is drawn into the
   * mapper's own target instead of the window (the window's framebuffer is left untouched), and
   * after the render GetColorImage() holds its premultiplied RGBA (4 x unsigned char, over
   * transparent black: the volume alone, VTK's "ignores other props"; opaque geometry in the
   * renderer still occludes it) and GetDepthImage() its window depth (0.5 z_ndc + 0.5 with the
   * camera's clipping range, the value the depth buffer would hold): composite, the first
   * sample whose opacity after the transfer functions (and gradient opacity) is > 0;
   * isosurface, the first visible crossing (as the depth the window path writes); MIP and
   * MinIP, the first sample that gave the extreme, where the extreme's colour is not fully
   * transparent (rays then do not stop at the table's flat end); average, additive and DRR, the
   * entry of the ray's first visible segment (box face, clip plane or near plane); slice, the
   * plane's crossing where its colour is not fully transparent; 1 where the ray shows nothing. The
   * images have the ray grid's size: the viewport's, or floor(viewport / image sample distance).
   * Each frame reads both back (a pipeline stall). DepthImageScalarType: VTK_FLOAT (default, depth
   * in [0, 1]), VTK_UNSIGNED_SHORT or VTK_UNSIGNED_CHAR (scaled to the type's maximum, rounded).
   * ClampDepthToBackface (default off, VTK's): a ray that meets the data box but shows nothing gets
   * the depth of the box's far face (or the far plane) instead of 1; the brick proxy is then not
   * used (it discards such rays). Rays that miss the box, or whose box segment is clipped away
   * entirely or hidden by opaque geometry, keep 1. After a render that drew nothing both images are
   * empty.
   */
  vtkSetMacro(RenderToImage, vtkTypeBool);
  vtkGetMacro(RenderToImage, vtkTypeBool);
  vtkBooleanMacro(RenderToImage, vtkTypeBool);
  vtkSetMacro(DepthImageScalarType, int);
  vtkGetMacro(DepthImageScalarType, int);
  void SetDepthImageScalarTypeToUnsignedChar() { this->SetDepthImageScalarType(VTK_UNSIGNED_CHAR); }
  void SetDepthImageScalarTypeToUnsignedShort()
  {
    this->SetDepthImageScalarType(VTK_UNSIGNED_SHORT);
  }
  void SetDepthImageScalarTypeToFloat() { this->SetDepthImageScalarType(VTK_FLOAT); }
  vtkSetMacro(ClampDepthToBackface, vtkTypeBool);
  vtkGetMacro(ClampDepthToBackface, vtkTypeBool);
  vtkBooleanMacro(ClampDepthToBackface, vtkTypeBool);
  /** Copies the last RenderToImage frame's colour (or depth) image into `image`. */
  void GetColorImage(vtkImageData* image);
  void GetDepthImage(vtkImageData* image);
  ///@}

  /**
   * GPU time of the last measured ray-casting pass in seconds (an OpenGL timer query, read back
   * without stalling one frame later), or -1 where the implementation has no timer queries.
   */
  vtkGetMacro(LastDrawTime, double);

  ///@{
  /**
   * Windowed opacity. Each sample value v maps to t = (v - lo) / (hi - lo), and t in [0, 1]
   * spans the transfer functions' own scalar range, so both functions are stretched over
   * the window. Changing the window costs two uniforms: no texture upload, no shader build.
   * lo >= hi or a non-finite bound is rejected with an error and the previous window kept.
   * SetWindowLevel(width, centre) is the radiologist's form of the same.
   */
  void SetWindow(double lo, double hi);
  void SetWindowLevel(double window, double level);
  /** Forget the window: it follows the transfer functions' range again (the default). */
  void ResetWindow();
  /** True when a window was set; otherwise the window is the functions' range. */
  bool GetWindowIsSet() const { return this->WindowIsSet; }
  /** The window last set, or the functions' range used by the last render when none is. */
  void GetWindow(double window[2]) const;
  double* GetWindow() VTK_SIZEHINT(2);
  /**
   * The window this mapper applies to `property` now: the one set, or else the range of the
   * property's colour and opacity functions together (what t in [0, 1] spans), worked out as
   * the renderer does (vtkMedVisClassification), before any render. False, window untouched,
   * when the property lacks a colour or scalar opacity function.
   */
  bool GetEffectiveWindow(vtkVolumeProperty* property, double window[2]);
  ///@}

  ///@{
  /**
   * Per-component windows of multi-component data (component 0..3; component 0 is the window
   * above: SetWindow(0, lo, hi) == SetWindow(lo, hi)). Each component's values map to its own
   * t = (v - lo) / (hi - lo); changing any of them costs two uniforms per component, no upload
   * and no shader build. Unset, a component's window is the range of the functions it reads
   * (its own with IndependentComponents, the property's component-0 functions otherwise), or
   * for the RGB components of dependent 4-component data the scalar type's range for 8- and
   * 16-bit integers and [0, 1] for other types (vtkMedVisComponents.h). A bad component index
   * or window is rejected with an error.
   */
  void SetWindow(int component, double lo, double hi);
  void ResetWindow(int component);
  bool GetWindowIsSet(int component) const;
  /** The window set for `component`, or the one the last render used when none is. */
  void GetWindow(int component, double window[2]) const;
  ///@}

  ///@{
  /**
   * Overrides for values below / above the window. Unset (the default), such values take
   * the functions' first / last entry (or 0 opacity where the opacity function's Clamping
   * is off, as VTK does outside a function's range).
   */
  void SetBelowWindowOpacity(double opacity);
  void SetAboveWindowOpacity(double opacity);
  void SetBelowWindowColor(double r, double g, double b);
  void SetAboveWindowColor(double r, double g, double b);
  void ClearBelowWindowOpacity();
  void ClearAboveWindowOpacity();
  void ClearBelowWindowColor();
  void ClearAboveWindowColor();
  vtkGetMacro(BelowWindowOpacity, double);
  vtkGetMacro(AboveWindowOpacity, double);
  vtkGetVector3Macro(BelowWindowColor, double);
  vtkGetVector3Macro(AboveWindowColor, double);
  vtkGetMacro(UseBelowWindowOpacity, bool);
  vtkGetMacro(UseAboveWindowOpacity, bool);
  vtkGetMacro(UseBelowWindowColor, bool);
  vtkGetMacro(UseAboveWindowColor, bool);
  ///@}

  ///@{
  /**
   * Budget for the volume texture in bytes (default 0: only the OpenGL limits apply).
   * A volume above GL_MAX_3D_TEXTURE_SIZE (or above the budget) is drawn from a brick atlas
   * (bricks of 256^3 voxels, no user setting; Private/vtkMedVisBrickAtlas.h), 1-4
   * components. When the full-resolution atlas exceeds the budget, the atlas has as many
   * slots as the budget holds and each brick is drawn at a level of its own (1/1, 1/2, 1/4 or
   * 1/8 per axis; the near ones finest; GetAtlasLevel, GetDrawnBrickCountAtLevel); when even
   * every brick at 1/8 does not fit (with bricks down to 16 voxels), or the atlas exceeds the GL
   * limit cubed or 2^31 - 1 bytes (with no budget below that), the volume is refused with an
   * error.
   */
  vtkSetClampMacro(MaximumTextureMemory, vtkIdType, 0, VTK_ID_MAX);
  vtkGetMacro(MaximumTextureMemory, vtkIdType);
  ///@}

  ///@{
  /**
   * Testing knob: > 0 draws every volume from a brick atlas of bricks of this many
   * core voxels per axis, even where one texture would do (default 0: bricks only where needed).
   * Bricked images equal single-texture images (TestMedVisRaycastBricking).
   */
  vtkSetClampMacro(BrickSizeForTesting, int, 0, 4096);
  vtkGetMacro(BrickSizeForTesting, int);
  ///@}

  enum ClippingModes
  {
    CLIPPING_MODE_KEEP = 0,    ///< keep where every plane's normal side holds (VTK's meaning)
    CLIPPING_MODE_CUT_AWAY = 1 ///< remove the convex region where every plane's side holds
  };

  ///@{
  /**
   * How the clipping planes (vtkAbstractMapper::ClippingPlanes) act; default keep. Cut-away
   * removes the convex region bounded by the planes, e.g. three planes through the centre cut
   * an octant out of the head. With no usable plane nothing is clipped in either mode.
   */
  vtkSetClampMacro(ClippingMode, int, CLIPPING_MODE_KEEP, CLIPPING_MODE_CUT_AWAY);
  vtkGetMacro(ClippingMode, int);
  void SetClippingModeToKeep() { this->SetClippingMode(CLIPPING_MODE_KEEP); }
  void SetClippingModeToCutAway() { this->SetClippingMode(CLIPPING_MODE_CUT_AWAY); }
  ///@}

  ///@{
  /**
   * Work counters, for tests and profiling: volume texture uploads, transfer-function table
   * uploads, shader programs built, clip-plane texture uploads. They only grow
   * (ReleaseGraphicsResources keeps them).
   */
  vtkGetMacro(VolumeUploadCount, vtkIdType);
  vtkGetMacro(TransferFunctionUploadCount, vtkIdType);
  vtkGetMacro(ShaderBuildCount, vtkIdType);
  vtkGetMacro(ClippingPlaneUploadCount, vtkIdType);
  /** Min/max brick grids built (once per volume upload and brick size, when skipping is on). */
  vtkGetMacro(BrickGridBuildCount, vtkIdType);
  ///@}

  /** Seconds the last brick-grid build took on the CPU. */
  vtkGetMacro(LastBrickGridBuildTime, double);

  /**
   * Number of clip planes the last render's shader looped over: degenerate planes, and planes
   * whose kept side holds the whole data box (they change nothing), are left out.
   */
  vtkGetMacro(LastClippingPlaneCount, int);

  /**
   * Bytes of GPU memory this mapper holds now: volume, colour/opacity table and its visibility
   * prefix, brick grid, clip planes, depth copy, the brick proxy's target and faces, the work
   * counters.
   */
  vtkIdType GetGPUMemoryBytes() const;
  /**
   * Of those, the bytes that scale with the viewport, not with the volume: the brick proxy's
   * target (16 bytes per pixel, where a frame drew it) and the scene-depth copy (4 per pixel).
   */
  vtkIdType GetViewportBufferBytes() const;
  /**
   * Bytes of the volume texture alone (the voxel bytes, in the texture's precision), or of the
   * brick atlas and its page table when the volume is bricked.
   */
  vtkIdType GetVolumeTextureBytes() const;
  /**
   * Bricks resident in the brick atlas now, at any level (0: the volume is one texture, or
   * none). Over the budget a slot holds one brick of one level (GetResidentBrickCountAtLevel).
   */
  vtkIdType GetResidentBrickCount() const;
  /**
   * Of those, the bricks of level `level` (1 full resolution, 2, 4, 8: 1/2, 1/4, 1/8 per axis):
   * over the budget each brick is drawn at a level of its own (far bricks coarser), and bricks
   * no longer drawn stay resident until their slot is needed.
   */
  vtkIdType GetResidentBrickCountAtLevel(int level) const;
  /**
   * Bricks of level `level` the last frame drew from (each covers level^3 bricks of full
   * resolution; resident bricks kept but not drawn left out).
   */
  vtkIdType GetDrawnBrickCountAtLevel(int level) const;
  /** Bricks of the atlas the last frame uploaded (those it needed and lacked; 0 when none). */
  vtkGetMacro(LastUploadedBrickCount, vtkIdType);
  /** Core voxels per axis of the atlas's bricks (0 when the volume is not bricked). */
  int GetAtlasBrickSize() const;
  /**
   * The coarsest level the last frame drew from: 1 full resolution, 2, 4 or 8 (1/2, 1/4, 1/8
   * per axis) when the full-resolution atlas exceeds MaximumTextureMemory (a level per brick:
   * GetDrawnBrickCountAtLevel); 0 when not bricked.
   */
  int GetAtlasLevel() const;

  /** Number of OpenGL objects (textures, programs, vertex arrays) this mapper holds now. */
  int GetNumberOfGraphicsResources() const;

  /** What the instrumented shader counts per frame (GetLastWorkCount). */
  enum WorkCounters
  {
    WORK_FRAGMENTS = 0,   ///< fragments the ray pass ran for (the pixels of its rectangle)
    WORK_RAYS,            ///< fragments whose ray has a visible segment and was marched
    WORK_SAMPLES,         ///< samples taken (fetched and blended)
    WORK_VISIBLE_SAMPLES, ///< samples that changed the pixel (composite: opacity > 0; MIP/MinIP:
                          ///< a new extreme not beyond the window's far side (below it for
                          ///< MIP); isosurface: a visible crossing; average, additive, DRR: every
                          ///< sample taken into the sum)
    WORK_BRICKS_VISITED,  ///< brick look-ups of empty-space skipping
    WORK_BRICKS_LEAPT,    ///< of those, bricks leapt over
    WORK_COUNTER_COUNT
  };

  ///@{
  /**
   * Work measurement, for benchmarks and tests (default off). With it on, each frame is drawn by
   * an instrumented variant of the shader that also adds its per-ray counts (WorkCounters) into
   * a GPU buffer with atomics; the buffer is read back after the pass, which stalls the
   * pipeline, so a counted frame's time is not the uncounted frame's. The picture is the same.
   * Needs GL_ARB_shader_storage_buffer_object (OpenGL 4.3; Mesa's llvmpipe has it); without it
   * a warning is given once and the frame is drawn uncounted.
   */
  vtkSetMacro(WorkCounting, bool);
  vtkGetMacro(WorkCounting, bool);
  vtkBooleanMacro(WorkCounting, bool);
  ///@}
  /** A counter of the last frame, or -1 when that frame was not counted. */
  vtkIdType GetLastWorkCount(int counter) const;

  ///@{
  /**
   * Mask input, as vtkGPUVolumeRayCastMapper's (see the class doc): a binary mask (0 outside,
   * anything else inside) or a label map (label 0: the property's functions; label L > 0: the
   * property's label functions, blended with MaskBlendFactor). nullptr (default): no mask.
   */
  void SetMaskInput(vtkImageData* mask);
  vtkGetObjectMacro(MaskInput, vtkImageData);
  enum
  {
    BinaryMaskType = 0,
    LabelMapMaskType
  };
  /** Default LabelMapMaskType, as VTK's. */
  vtkSetClampMacro(MaskType, int, BinaryMaskType, LabelMapMaskType);
  vtkGetMacro(MaskType, int);
  void SetMaskTypeToBinary() { this->SetMaskType(BinaryMaskType); }
  void SetMaskTypeToLabelMap() { this->SetMaskType(LabelMapMaskType); }
  /**
   * Label maps: (1 - f) * property + f * label functions, on colour and opacity (VTK's); binary
   * masks: opacity outside times (1 - f) in composite, a sample outside weighs (1 - f) in
   * average, additive and DRR; MIP, MinIP, isosurface and slice ignore it. Default 1.
   */
  vtkSetClampMacro(MaskBlendFactor, float, 0.0f, 1.0f);
  vtkGetMacro(MaskBlendFactor, float);
  /**
   * Sub-voxel label boundaries (default on): the label whose trilinearly interpolated
   * indicator is largest among the 8 voxels around a sample; off: the nearest voxel's (VTK's).
   */
  vtkSetMacro(SmoothLabelBoundaries, bool);
  vtkGetMacro(SmoothLabelBoundaries, bool);
  vtkBooleanMacro(SmoothLabelBoundaries, bool);
  /** Mask texture uploads (once per mask and change of its values). */
  vtkGetMacro(MaskUploadCount, vtkIdType);
  ///@}

  ///@{
  /**
   * Overlays: inputs 1..3 beside the mapper's input (see the class doc and
   * Private/vtkMedVisOverlays.h). An overlay is present while it has data (SetOverlayInputData or
   * SetOverlayInputConnection; nullptr removes the data); it then needs a property. Its
   * registration matrix maps its data frame into input 0's data frame (nullptr: identity). Its
   * window stretches its functions as SetWindow does input 0's (unset: its functions' range);
   * changing it costs uniforms only. A bad input number is an error.
   */
  void SetOverlayInputData(int input, vtkImageData* image);
  void SetOverlayInputConnection(int input, vtkAlgorithmOutput* output);
  /** The overlay's image (its pipeline updated), or nullptr. */
  vtkImageData* GetOverlayInput(int input);
  void SetOverlayProperty(int input, vtkVolumeProperty* property);
  vtkVolumeProperty* GetOverlayProperty(int input);
  void SetOverlayMatrix(int input, vtkMatrix4x4* registration);
  vtkMatrix4x4* GetOverlayMatrix(int input);
  void SetOverlayWindow(int input, double lo, double hi);
  void ResetOverlayWindow(int input);
  bool GetOverlayWindowIsSet(int input);
  /** The window set for the overlay, or its functions' range when none is (false: no such). */
  bool GetOverlayWindow(int input, double window[2]);
  /** Removes data, property, matrix and window of the overlay. */
  void RemoveOverlay(int input);
  /** Overlays that have data now. */
  int GetNumberOfOverlays();
  ///@}

  /** Bounds of input 0, grown to hold every overlay's box (its registration applied). */
  double* GetBounds() override;
  void GetBounds(double bounds[6]) override { this->Superclass::GetBounds(bounds); }

  /** Whether the last Render() drew the volume (false after an error or an empty view). */
  vtkGetMacro(LastRenderDrew, bool);

  void Render(vtkRenderer* ren, vtkVolume* vol) override;
  void ReleaseGraphicsResources(vtkWindow* window) override;

protected:
  vtkMedVisRaycastMapper();
  ~vtkMedVisRaycastMapper() override;

  double SampleDistance;
  vtkTypeBool AutoAdjustSampleDistances;
  vtkTypeBool LockSampleDistanceToInputSpacing;
  double ActualSampleDistance;
  double EarlyRayTerminationThreshold;
  vtkTypeBool EmptySpaceSkipping;
  int BrickSize;
  int LastBrickSize;
  double MuWater;
  vtkTypeBool CutFaceShading;
  double CutFaceThickness;
  vtkTypeBool UseJittering;
  vtkTypeBool GlobalSampleLattice = 0;
  vtkTypeBool ExtremeInDepth = 0;
  double MaximumInteractiveSampleDistanceFactor;
  double LastSampleDistanceFactor;
  float ImageSampleDistance;
  float MinimumImageSampleDistance;
  float MaximumImageSampleDistance;
  double LastImageSampleDistance;
  vtkTypeBool RenderToImage;
  int DepthImageScalarType;
  vtkTypeBool ClampDepthToBackface;
  double LastDrawTime;
  double LastBrickGridBuildTime;
  vtkIdType BrickGridBuildCount;

  bool WindowIsSet;
  double Window[2];
  double LastFunctionRange[2];
  bool ComponentWindowIsSet[4];     // components 1..3 (0: WindowIsSet)
  double ComponentWindow[4][2];     // components 1..3 (0: Window)
  double LastComponentWindow[4][2]; // what the last render used, per component
  bool UseBelowWindowOpacity;
  bool UseAboveWindowOpacity;
  bool UseBelowWindowColor;
  bool UseAboveWindowColor;
  double BelowWindowOpacity;
  double AboveWindowOpacity;
  double BelowWindowColor[3];
  double AboveWindowColor[3];

  vtkIdType MaximumTextureMemory;
  int BrickSizeForTesting;
  vtkIdType VolumeUploadCount;
  vtkIdType TransferFunctionUploadCount;
  vtkIdType ShaderBuildCount;
  vtkIdType ClippingPlaneUploadCount;
  int ClippingMode;
  int LastClippingPlaneCount;
  bool LastRenderDrew;
  bool WorkCounting;
  bool ProxyGeometry;
  vtkIdType LastProxyFaceCount;
  vtkIdType LastProxyVisibleBricks;
  vtkIdType LastUploadedBrickCount;
  vtkIdType LastWorkCounts[WORK_COUNTER_COUNT];
  vtkImageData* MaskInput;
  int MaskType;
  float MaskBlendFactor;
  bool SmoothLabelBoundaries;
  vtkIdType MaskUploadCount;

private:
  vtkMedVisRaycastMapper(const vtkMedVisRaycastMapper&) = delete;
  void operator=(const vtkMedVisRaycastMapper&) = delete;

  class vtkInternals;
  std::unique_ptr<vtkInternals> Internals;
};

#endif

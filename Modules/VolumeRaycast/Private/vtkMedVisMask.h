/**
 * @file   vtkMedVisMask.h
 * @brief  What a mask input means: its checks, its index frame, the label at a point and the
 *         classification with labels (private, shared by the mapper and the reference).
 *
 * One definition for vtkMedVisRaycastMapper (GLSL: Shaders/medvis_raycast_mask.glsl) and
 * vtkMedVisReferenceRaycaster (double, here):
 *  - Geometry: the mask is a vtkImageData with one integer point-scalar component (8- or 16-bit,
 *    values >= 0) and the volume's direction matrix, whose first and last points coincide with
 *    the volume's (the same world box; tolerance 1e-3 of the smallest volume spacing). Its own
 *    dimensions and spacing may differ: volume index i maps to mask index
 *    m = i * (maskDims - 1) / (volumeDims - 1) per axis (its own index frame). Anything else is
 *    refused with a message.
 *  - Label at a point (mask index m, clamped to the mask): binary masks read 0 as outside (label
 *    0) and any other value as inside (label 1); label maps read the value. With smooth
 *    boundaries (the default) the label is the one whose trilinearly interpolated indicator is
 *    largest among the labels of the 8 voxels around m (ties: the first in corner order x, y, z
 *    fastest first), so that a label's boundary is its indicator's level set instead of VTK's
 *    nearest-voxel staircase; without, the nearest voxel's label (VTK's).
 *  - Binary masks in every mode. VTK 9.1's GPU mapper skips every sample outside a binary mask,
 *    whatever the mode, and ignores MaskBlendFactor for them; ours: composite multiplies the
 *    opacity outside by 1 - MaskBlendFactor (with 1D or 2D transfer functions); the modes that
 *    sum samples weigh a sample outside by 1 - MaskBlendFactor (average: in its sum and its
 *    count; additive: its term; DRR: its attenuation); the modes where a sample counts whole
 *    leave a sample outside out, whatever the factor (MIP, MinIP: it is no candidate; an
 *    isosurface crossing outside is no surface; a slice point outside shows nothing). At the
 *    default factor 1 every mode is VTK's (SampleWeight, SampleKept).
 *  - Multi-component data (2-4 components, vtkMedVisComponents.h): binary masks in every mode
 *    the components support, by the same rule applied to the combined sample (composite: the
 *    sample's opacity per unit distance 1 - exp(-sigma) times 1 - MaskBlendFactor outside;
 *    average, additive: each component's term and count weighed so; MIP, MinIP, isosurface,
 *    slice: samples outside left out), VTK 9.1's meaning at the default factor 1 (its GPU mapper
 *    skips samples outside a binary mask whatever the number of components). Label maps over
 *    several components (composite): a label's functions take the place of the functions table
 *    row 0 holds, read where that row is read, so that a label recolours what the property's
 *    component-0 functions colour, and the other components keep their own rows:
 *     - independent components: a sample of label L > 0 reads component 0's row as
 *       (1 - f) * row_0(t_0) + f * label_L(t_0), the other components' rows as they are, and the
 *       components then combine as without labels (label 0: the components' own combination);
 *     - dependent, 2 components: the one row is read twice, at the colour component's t_0 for
 *       the colour and at the opacity component's t_1 for the opacity; a label L > 0 mixes its
 *       row into both, (1 - f) * row_0 + f * label_L, each at its own component's value;
 *     - dependent, 4 components (RGB direct): the opacity (1 - f) * a_0(t_3) + f * a_L(t_3); the
 *       colour (1 - f) * rgb + f * c_L(t_3) for a label with a colour function of its own, read
 *       at the opacity component's value (the only one the functions read), the direct RGB for a
 *       label without one (the property's colour, VTK's fallback, is the direct RGB here).
 *    VTK 9.1's GPU mapper looks the label's functions up at component 0's value whatever the
 *    layout ("single component scalar for label texture lookup"), which for dependent data is a
 *    colour channel (red for RGBA) read as if it were the opacity's: not copied. Label gradient
 *    opacity with several components: the component row 0 belongs to (independent: component 0;
 *    dependent: the opacity component) takes the label rule below, with its own gradient g
 *    scaled into its functions' units as its own gradient opacity is, in place of its own
 *    gradient opacity (the property's part with the property's function of index 0, the one
 *    that component reads; the label's share with the label's); the other components keep
 *    theirs. Empty-space skipping stays exact and label-aware: row 0's component is visible over
 *    a brick where the brick's label set is (vtkMedVisLabelBricks, with row 0 as the property's
 *    opacity), the other components by their own rows; the brick proxy ORs every label row's
 *    opacity into row 0's visibility (exact, coarser).
 *  - Label maps: composite blending only (VTK 9.1's GPU mapper classifies with labels in
 *    composite only; other modes ignore the labels there): other modes are refused with a
 *    message. With 2D transfer functions (one component; several: refused,
 *    CheckMaskComponents): a sample of label L > 0 with a row takes
 *    (1 - f) * table(t, |g|) + f * own, own being the label's colour function's colour where
 *    it has one, else the table's colour, and the label's scalar opacity where it has one, else
 *    the table's opacity; label rows are sampled over the property's function range and read at
 *    the table's t (its value axis: the window, or the data's finite range), as the 1D functions
 *    are stretched over the window (our definition: VTK 9.1's label look-up reads 1D label
 *    tables beside the 1D functions, and we copy nothing of it for 2D tables). Label gradient
 *    opacity there: the label's own function on its share (below), none on the table's part
 *    (the table holds it).
 *  - Classification (composite): label maps: label 0, and labels above the largest label with
 *    functions, take the property's functions; a label L > 0 takes
 *    (1 - f) * property(t) + f * label_L(t) on colour and opacity (f = MaskBlendFactor, VTK's
 *    formula), label_L being the label's colour and scalar-opacity functions sampled over the
 *    property's function range (VTK samples them over the volume's range), read at t clamped to
 *    [0, 1]. A label missing one of its functions uses the property's for it (VTK's fallback).
 *  - Window overrides on label rows (the same meaning as the property's table,
 *    vtkMedVisClassification.h): outside the window (t < 0, t > 1) a label row takes its first /
 *    last entry, unless overridden per channel by the mapper's Below/Above window colour and
 *    opacity, or by 0 where that label's own function (its colour or its scalar opacity; the
 *    property's where it has none) has Clamping off. Resolved per row on the CPU
 *    (SampleLabelOutside): two RGBA values per row.
 *  - Label gradient opacity (vtkVolumeProperty::SetLabelGradientOpacity, composite, not with
 *    DisableGradientOpacity; with 2D transfer functions the property's part takes none): with g the
 * sample's gradient in the functions' units (as the property's gradient opacity reads it), the
 * opacity is (1 - f) * a_property * go_property(|g|) + f * a_label * go_label(|g|), VTK's formula:
 * each part of the mix takes its own gradient opacity before mixing. go_label is the label's own
 *    function; a label without one (and label 0) takes the property's gradient opacity where it
 *    applies, else none (factor 1). VTK gives a label without its own function no gradient
 *    opacity at all (and never the property's to a label > 0); ours keeps the property's, as for
 *    colour and scalar opacity, so that one function set on one label changes only that label.
 */
#ifndef vtkMedVisMask_h
#define vtkMedVisMask_h

#include "Private/vtkMedVisClassification.h"

#include <glm/glm.hpp>

#include <string>
#include <vector>

class vtkDataArray;
class vtkImageData;
class vtkMedVisRaycastMapper;
class vtkPiecewiseFunction;
class vtkVolumeProperty;

namespace medvis
{
/** Largest label value that may carry its own functions (rows of the label table). */
constexpr int MaxFunctionLabel = 255;

struct MaskSetUp
{
  bool Enabled = false; // a mask applies to this frame
  bool Labels = false;  // label map (else binary)
  bool Smooth = true;   // sub-voxel label boundaries
  double BlendFactor = 1.0;
  vtkImageData* Image = nullptr;
  vtkDataArray* Values = nullptr;
  int Dims[3] = { 0, 0, 0 };
  glm::dvec3 IndexScale{ 1.0 }; // volume index -> mask index: m = i * IndexScale
  int Rows = 1;                 // label table rows: labels 0 .. Rows - 1 (row 0: the property's)
  vtkMedVisRaycastMapper* Mapper = nullptr; // whose window overrides label rows take
  // Label maps only (false for binary masks):
  bool GradientOpacity = false;         // some label row has its own gradient opacity
  bool PropertyGradientOpacity = false; // ... and the property's applies (label 0, fallback)
  bool Outside = false; // some row's values outside the window are not its end entries
  unsigned int OwnColor[8] = { 0, 0, 0, 0, 0, 0, 0, 0 };   // bit L: label L has a colour function
  unsigned int OwnOpacity[8] = { 0, 0, 0, 0, 0, 0, 0, 0 }; // ... a scalar-opacity function
};

/**
 * The mask of `mapper` for a volume of `volume` image under `property` and blend mode `blend`:
 * false with `problem` when it does not fit. No mask set: true, Enabled false.
 */
bool SetUpMask(vtkMedVisRaycastMapper* mapper, vtkImageData* volume, vtkVolumeProperty* property,
  int blend, MaskSetUp& out, std::string& problem);

/**
 * Whether the mask `mask` (SetUpMask's) goes with data of `components` components under
 * `property` (above): binary masks and label maps go with every layout the components support;
 * false with `problem` otherwise.
 */
bool CheckMaskComponents(
  const MaskSetUp& mask, vtkVolumeProperty* property, int components, std::string& problem);

/**
 * The classification of label `label` (1 .. Rows - 1): its functions, or the property's, with
 * the window overrides of label rows (above).
 */
Classification LabelClassification(
  vtkVolumeProperty* property, const Classification& main, const MaskSetUp& mask, int label);

/**
 * The label table: Rows rows of `width` RGBA entries over the property's function range; row 0
 * the property's own table (SampleFunctions of `main`), row L label L's (LabelClassification).
 */
void SampleLabelTable(vtkVolumeProperty* property, const Classification& main,
  const MaskSetUp& mask, int width, float* rgba);

/**
 * Per row of the label table `rows` (Rows x `width` RGBA), its values below and above the
 * window: 2 RGBA per row (below, above), row 0 a copy of row 1 (never read).
 */
void SampleLabelOutside(vtkVolumeProperty* property, const Classification& main,
  const MaskSetUp& mask, const float* rows, int width, float* outside);

/**
 * Label `label`'s gradient-opacity function (1 .. Rows - 1; 0 and others: the property's): its
 * own, else the property's where that applies, else nullptr (factor 1).
 */
vtkPiecewiseFunction* LabelGradientOpacity(
  vtkVolumeProperty* property, const MaskSetUp& mask, int label);

/** The |gradient| (functions' units) the label gradient-opacity table spans: [0, domain]. */
double LabelGradientDomain(vtkVolumeProperty* property, const MaskSetUp& mask);

/** The label gradient-opacity table: Rows rows of `width` factors over [0, domain]. */
void SampleLabelGradientTable(
  vtkVolumeProperty* property, const MaskSetUp& mask, int width, double domain, float* values);

/**
 * Binary masks in the other modes: the weight of a sample of label `label` where the mode sums
 * samples (average, additive, DRR; composite's opacity with a 2D transfer function): 1 inside,
 * 1 - MaskBlendFactor outside. 1 without a mask or with a label map.
 */
double SampleWeight(const MaskSetUp& mask, int label);
/** ... and whether it counts where a sample counts whole (MIP, MinIP, isosurface, slice). */
bool SampleKept(const MaskSetUp& mask, int label);

/** The label (0 outside for binary masks) at mask index m, as defined above (double). */
int LabelAt(const MaskSetUp& mask, const glm::dvec3& maskIndex);
}

#endif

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
 *  - Classification (composite): binary masks multiply the opacity outside by
 *    1 - MaskBlendFactor (VTK ignores the factor for binary masks; at its default 1 the two agree:
 *    outside is invisible). Label maps: label 0, and labels above the largest label with
 *    functions, take the property's functions; a label L > 0 takes
 *    (1 - f) * property(t) + f * label_L(t) on colour and opacity (f = MaskBlendFactor, VTK's
 *    formula), label_L being the label's colour and scalar-opacity functions sampled over the
 *    property's function range (VTK samples them over the volume's range), read at t clamped to
 *    [0, 1] (window overrides apply to the property's functions only). A label missing one of its
 *    functions uses the property's for it (VTK's fallback).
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
  int Rows = 1;                 // label table rows: labels 0 .. Rows - 1 (row 0 unused)
};

/**
 * The mask of `mapper` for a volume of `volume` image under `property` and blend mode `blend`:
 * false with `problem` when it does not fit. No mask set: true, Enabled false.
 */
bool SetUpMask(vtkMedVisRaycastMapper* mapper, vtkImageData* volume, vtkVolumeProperty* property,
  int blend, MaskSetUp& out, std::string& problem);

/** The classification of label `label` (1 .. Rows - 1): its functions, or the property's. */
Classification LabelClassification(
  vtkVolumeProperty* property, const Classification& main, int label);

/** The label table: Rows rows of `width` RGBA entries over the property's function range. */
void SampleLabelTable(
  vtkVolumeProperty* property, const Classification& main, int rows, int width, float* rgba);

/** The label (0 outside for binary masks) at mask index m, as defined above (double). */
int LabelAt(const MaskSetUp& mask, const glm::dvec3& maskIndex);
}

#endif

/**
 * @file   vtkMedVisOverlayBricks.h
 * @brief  Empty-space skipping with overlays: each overlay's value range over each of input 0's
 *         bricks (private, CPU).
 *
 * Input 0's brick grid (vtkMedVisBrickGrid.h) holds per brick the range of input 0's values a
 * sample inside it can read. With overlays a brick may be leapt over only where no overlay can
 * show anything either, so for every brick of input 0 (its full index box, one voxel wider on
 * every side) and every overlay this builds the range of the overlay's texture values (the value
 * its sampler returns: (data - Offset) / Scale of its encoding) over every overlay voxel a
 * trilinear or nearest sample anywhere in that box can read: the box's 8 corners are taken into
 * the overlay's index frame through its FromMainIndex (registration and both grids), their
 * bounding box widened by one voxel and clamped to the overlay's extent. A brick that no overlay
 * voxel can reach gets min > max (empty). NaN voxels are ignored. Like input 0's grid it does not
 * know the transfer functions or the windows: the shader decides per frame (uniforms only) from
 * each overlay's visibility prefix (Shaders/medvis_raycast_overlays.glsl), so an overlay window
 * change never rebuilds it.
 *
 * Conservative (never skips what an overlay could colour: the bounding box of a rotated brick is
 * larger than the brick); exact pictures, only less skipping where an overlay is rotated.
 *
 * Beyond the bricks: where an overlay reaches past input 0's brick cover ([0, Dims * BrickSize]
 * in input 0's index frame; rays span the union of the boxes), the shader has no brick of input
 * 0 to judge the overlay by, so this also gives each overlay's range over the voxels a sample
 * outside the cover can read (its voxels within one overlay voxel, mapped into input 0's index
 * frame, plus one voxel, of the cover's outside): rays leap over such stretches too where that
 * range is invisible (a registered overlay's border of air around input 0, fusion.md).
 *
 * Cost: per overlay, for each of input 0's bricks, one pass over the overlay voxels under the
 * brick's bounding box (about the overlay's voxels times the box inflation, a few times; split
 * over vtkSMPTools threads), and one pass over its voxels for the outside range (and whether it
 * holds NaN); stored as two
 * floats per brick and overlay (and two per overlay). Rebuilt when an overlay's data, its
 * registration or input 0's grid or brick level changes.
 */
#ifndef vtkMedVisOverlayBricks_h
#define vtkMedVisOverlayBricks_h

#include "Private/vtkMedVisBrickGrid.h"
#include "Private/vtkMedVisOverlays.h"

namespace medvis
{
/**
 * The overlays' ranges over the bricks of `mainLevel` (input 0's grid at the frame's level:
 * its BrickSize and Dims): `out` gets the same Dims and BrickSize, Components = the number of
 * overlays (in the order of overlays.Inputs), CodeType VTK_FLOAT, (min, max) texture values.
 * `encodings[k]` is overlay k's texture encoding. `outside` gets two floats per overlay: its
 * (min, max) texture values readable from outside the cover (min > max: none). `holdsNaN`
 * gets one flag per overlay: 1 where some voxel is NaN (MIP and MinIP then do without the brick
 * proxy: a NaN sample must not count as a value). False for an unsupported scalar type.
 */
bool BuildOverlayBricks(const OverlaySetUp& overlays, const TextureEncoding* encodings,
  const BrickGrid& mainLevel, BrickGrid& out, std::vector<float>& outside,
  std::vector<unsigned char>& holdsNaN);
}

#endif

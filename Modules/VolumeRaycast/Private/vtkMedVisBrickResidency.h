/**
 * @file   vtkMedVisBrickResidency.h
 * @brief  Which bricks of the atlas must be resident this frame (private).
 *
 * What it does: the residency rule of issue 16's item 2. A brick of the atlas
 * (vtkMedVisBrickAtlas) needs to be resident only when a value in its slot may show anything:
 * where the brick proxy's Opacity rule (vtkMedVisBrickProxy::BrickMayBeVisible, one table entry
 * wider than the shader's own test) says so over the slot's range, under the current table and
 * window. A brick that is not resident reads as its minimum (medvis_raycast_atlas.glsl), which is
 * transparent like every value of it, so the picture is the very one of a full atlas. When
 * gradients are needed (shading, gradient opacity) a visible brick's six face neighbours are
 * resident too: a gradient at a sample reads one voxel along each axis, into the neighbour.
 *
 * The rule applies to composite and additive on one component, without a mask or a 2D transfer
 * function, with the visibility prefix at hand (empty-space skipping on); in every other case
 * (MIP, MinIP, average, DRR, isosurfaces, slices, several components, masks) every brick is
 * resident: there a transparent value still changes the picture, or the visibility is not the
 * table's alone.
 *
 * A level per brick (issue 16's item 2), when every brick at full resolution exceeds the budget
 * (AtlasLayout::Levels > 1): AssignLevels draws every wanted brick at the coarsest level
 * (s = 8: one slot per 8^3 finest bricks), then refines, most important first, while the
 * atlas's slots last: one child of a brick drawn at level s (the level-s/2 brick over a
 * 2^3 block of its bricks) takes the wanted bricks inside it over, for one slot more (none when
 * it was the parent's last user: the parent's slot goes). Importance is s over the distance
 * from the eye to the child's world box (the angle one of its voxels spans, up to the spacing:
 * the eye inside a brick refines it first), a billion times less outside the view frustum, so
 * the bricks in view refine first and every one goes a level finer before any goes two, except
 * where it is much farther: far bricks stay coarser. Deterministic: a still frame draws what
 * the last one did (no upload); a moving camera re-plans and uploads the bricks that became
 * finer.
 *
 * What it does not: upload, evict or grow anything (vtkMedVisBrickAtlas::Update does). A window
 * or table change that hides bricks evicts none (no upload; the memory stays until the volume
 * changes); one that reveals bricks makes the atlas upload just those.
 *
 * Cost: per frame one prefix look-up per brick (a few dozen for 256^3 bricks of a 1 GB volume)
 * and, shaded, six neighbour marks per visible brick; over the budget a priority queue over the
 * bricks of every level (n log n, n about 1.15x the bricks); the upload of the bricks that go up.
 */
#ifndef vtkMedVisBrickResidency_h
#define vtkMedVisBrickResidency_h

#include "Private/vtkMedVisBrickProxy.h"

#include <vector>

class vtkMedVisBrickAtlas;

namespace medvis
{
struct AtlasLayout;

/**
 * `wanted[k]` = 1 for each brick of `atlas` (prepared) that must be resident under
 * `visibility` (the Opacity rule, values in data units: CodeScale 1, CodeOffset 0), widened by
 * the face neighbours when `gradients`; `visibility` null: every brick (wanted left empty).
 * Returns the count of wanted bricks.
 */
long long WantedBricks(const vtkMedVisBrickAtlas& atlas,
  const vtkMedVisBrickProxy::Visibility* visibility, bool gradients,
  std::vector<unsigned char>& wanted);

/**
 * Over the budget (layout.Levels > 1): `levels[k]` = the level index (s = 2^levels[k]) wanted
 * finest brick k is drawn at, -1 for the others (`wanted` empty: every brick), within the
 * layout's SlotCount() slots, most important bricks finest (above). `indexToWorld`: the
 * volume's voxel index to world matrix (column-major 4x4), `eye` the camera's world position,
 * `worldToClip` its world to clip matrix (row-major 4x4, vtkCamera's composite projection;
 * null: every brick in view).
 * Returns the slots the plan takes, -1 when even the coarsest level's wanted bricks do not fit.
 * At full resolution (Levels 1): `levels` empty, returns the wanted count.
 */
long long AssignLevels(const AtlasLayout& layout, const int dims[3],
  const std::vector<unsigned char>& wanted, const double indexToWorld[16], const double eye[3],
  const double* worldToClip, std::vector<signed char>& levels);
}

#endif

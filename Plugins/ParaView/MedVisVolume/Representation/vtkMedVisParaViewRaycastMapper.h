/**
 * @class   vtkMedVisParaViewRaycastMapper
 * @brief   vtkMedVisRaycastMapper as "MedVis Volume" uses it under ParaView, plus a test hook that
 *          saves what this rank drew.
 *
 * What it does: renders exactly as vtkMedVisRaycastMapper. When PieceImagePrefix is set, after
 * each frame that drew the volume it reads this rank's viewport back (8-bit RGBA, premultiplied,
 * as the mapper blended it into a cleared buffer) and writes `<prefix>-rank<r>.png`,
 * `<prefix>-rank<r>.depth` (its depth buffer, raw 32-bit floats, rows bottom up: what IceT's
 * z-buffer compositing compares for MIP and MinIP), `<prefix>-rank<r>.txt` (the piece's own
 * bounds, for the visibility order) and `<prefix>-rank<r>.piece` (lines "extent" with the
 * piece's extent, ghosts included, "own" with its own extent, and "decoded-slices" with the
 * count its reader reported in the field data array NumberOfDecodedSlices, -1 without one: what
 * each rank read, vtkMedVisDICOMSeriesReader's slab pieces). The tests composite
 * those pictures front to back on the CPU and compare them with the 1-rank picture: our pieces'
 * seams measured apart from ParaView's parallel image path, which changes the pictures it
 * composites (docs/PARAVIEW.md, "How the ranks' pictures combine").
 *
 * What it does not: anything when PieceImagePrefix is empty (the default; users never set it).
 * Cost: none by default; with the hook two glReadPixels and four files per frame.
 */
#ifndef vtkMedVisParaViewRaycastMapper_h
#define vtkMedVisParaViewRaycastMapper_h

#include "vtkMedVisParaViewVolumeModule.h" // for the export macro
#include "vtkMedVisRaycastMapper.h"

class VTKMEDVISPARAVIEWVOLUME_EXPORT vtkMedVisParaViewRaycastMapper : public vtkMedVisRaycastMapper
{
public:
  static vtkMedVisParaViewRaycastMapper* New();
  vtkTypeMacro(vtkMedVisParaViewRaycastMapper, vtkMedVisRaycastMapper);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** Test hook: where each rank saves what it drew (empty, the default: nothing is saved). */
  vtkSetStringMacro(PieceImagePrefix);
  vtkGetStringMacro(PieceImagePrefix);

  /** The piece's own (non-ghost) bounds, written beside its picture. */
  vtkSetVector6Macro(PieceBounds, double);

  /**
   * What the piece is, written beside its picture: its extent (ghosts included), its own
   * extent and the slices its reader decoded (-1: not reported).
   */
  void SetPieceInput(const int extent[6], const int own[6], int decodedSlices);

  void Render(vtkRenderer* ren, vtkVolume* vol) override;

protected:
  vtkMedVisParaViewRaycastMapper() = default;
  ~vtkMedVisParaViewRaycastMapper() override;

  char* PieceImagePrefix = nullptr;
  double PieceBounds[6] = { 0, -1, 0, -1, 0, -1 };
  int PieceExtent[6] = { 0, -1, 0, -1, 0, -1 };
  int PieceOwnExtent[6] = { 0, -1, 0, -1, 0, -1 };
  int PieceDecodedSlices = -1;

private:
  vtkMedVisParaViewRaycastMapper(const vtkMedVisParaViewRaycastMapper&) = delete;
  void operator=(const vtkMedVisParaViewRaycastMapper&) = delete;
};

#endif

/**
 * @class   vtkMedVisParaViewRaycastMapper
 * @brief   vtkMedVisRaycastMapper as "MedVis Volume" uses it under ParaView, plus a test hook that
 *          saves what this rank drew.
 *
 * What it does: renders exactly as vtkMedVisRaycastMapper. When PieceImagePrefix is set, after
 * each frame that drew the volume it reads this rank's viewport back (8-bit RGBA, premultiplied,
 * as the mapper blended it into a cleared buffer) and writes `<prefix>-rank<r>.png`,
 * `<prefix>-rank<r>.depth` (its depth buffer, raw 32-bit floats, rows bottom up: what IceT's
 * z-buffer compositing compares for MIP and MinIP) and `<prefix>-rank<r>.txt` (the piece's own
 * bounds, for the visibility order). The tests composite
 * those pictures front to back on the CPU and compare them with the 1-rank picture: our pieces'
 * seams measured apart from ParaView's parallel image path, which changes the pictures it
 * composites (docs/PARAVIEW.md, "How the ranks' pictures combine").
 *
 * What it does not: anything when PieceImagePrefix is empty (the default; users never set it).
 * Cost: none by default; with the hook two glReadPixels and two files per frame.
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

  void Render(vtkRenderer* ren, vtkVolume* vol) override;

protected:
  vtkMedVisParaViewRaycastMapper() = default;
  ~vtkMedVisParaViewRaycastMapper() override;

  char* PieceImagePrefix = nullptr;
  double PieceBounds[6] = { 0, -1, 0, -1, 0, -1 };

private:
  vtkMedVisParaViewRaycastMapper(const vtkMedVisParaViewRaycastMapper&) = delete;
  void operator=(const vtkMedVisParaViewRaycastMapper&) = delete;
};

#endif

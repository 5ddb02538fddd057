/**
 * @class   vtkMedVisLabelPalette
 * @brief   The label colours the MedVis applications and examples give a label map, and the
 *          per-label opacity and visibility they set, all through vtkVolumeProperty's label
 *          functions.
 *
 * One definition shared by medvis-render (--labels), medvis-viewer's label panel and the
 * examples: label L >= 1 gets colour L - 1 of a fixed palette of 8 (repeating), as a constant
 * colour function over the window [lo, hi] the mapper applies. A label's opacity is the
 * property's scalar opacity scaled by a factor in [0, 1] (1: as the property shows it, 0: hidden),
 * stored as the label's own scalar-opacity function (a scaled copy of the property's points).
 *
 * What it does not do: it does not touch the mapper, the mask or the volume (changes cost a label
 * table upload, never a volume or mask upload); label 0 and labels above 255 keep the property's
 * functions; gradient opacity is not set per label (the mapper has none for labels). A scaled
 * copy does not follow later edits of the property's opacity: apply the factor again
 * (vtkMedVisLabelPalette::SetOpacity) after such an edit.
 *
 * Cost: FindLabels reads every value once; the setters build functions of a few points.
 */
#ifndef vtkMedVisLabelPalette_h
#define vtkMedVisLabelPalette_h

#include "vtkMedVisVolumeRaycastModule.h" // For export macro
#include "vtkObject.h"

class vtkDataArray;
class vtkIntArray;
class vtkVolumeProperty;

class VTKMEDVISVOLUMERAYCAST_EXPORT vtkMedVisLabelPalette : public vtkObject
{
public:
  static vtkMedVisLabelPalette* New();
  vtkTypeMacro(vtkMedVisLabelPalette, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** Number of distinct colours before the palette repeats. */
  static int GetNumberOfColors() { return 8; }

  /** The palette colour of a label (>= 1; label 0 gives the first colour too). */
  static void GetColor(int label, double rgb[3]);

  /**
   * The labels 1..255 present in the first component of `values`, ascending, into `labels`
   * (cleared first). Returns how many.
   */
  static int FindLabels(vtkDataArray* values, vtkIntArray* labels);

  /** Gives `label` its palette colour as a constant colour function over [lo, hi]. */
  static void SetColor(vtkVolumeProperty* property, int label, double lo, double hi);

  /**
   * Gives `label` the property's scalar opacity scaled by `factor` (clamped to [0, 1]) as its
   * own scalar-opacity function (0: the label is invisible).
   */
  static void SetOpacity(vtkVolumeProperty* property, int label, double factor);

  /** The colours of every label present in `values`; returns how many (FindLabels). */
  static int SetColors(
    vtkVolumeProperty* property, vtkDataArray* values, double lo, double hi, vtkIntArray* labels);

protected:
  vtkMedVisLabelPalette() = default;
  ~vtkMedVisLabelPalette() override = default;

private:
  vtkMedVisLabelPalette(const vtkMedVisLabelPalette&) = delete;
  void operator=(const vtkMedVisLabelPalette&) = delete;
};

#endif

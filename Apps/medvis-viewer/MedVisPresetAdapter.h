/**
 * @class   MedVisPresetAdapter
 * @brief   The viewer's one door to rendering presets (MedVis::Presets' vtkMedVisPresetLibrary).
 *
 * The preset menu and the self-test talk only to this class. When the viewer is built with
 * MedVis::Presets (MEDVIS_VIEWER_HAVE_PRESETS), it loads the library's built-in presets and applies
 * them to the volume property and the mapper (transfer functions, blend mode, window/level).
 * Built without that module it reports IsAvailable() false with a reason, and the menu says so.
 */
#ifndef MedVisPresetAdapter_h
#define MedVisPresetAdapter_h

#include "vtkSmartPointer.h"

#include <QString>

class vtkMedVisRaycastMapper;
class vtkObject;
class vtkVolumeProperty;

class MedVisPresetAdapter
{
public:
  MedVisPresetAdapter();
  ~MedVisPresetAdapter();

  bool IsAvailable() const { return this->Available; }
  /** Why there are no presets (empty when IsAvailable()). */
  QString GetUnavailableReason() const { return this->Reason; }

  int GetNumberOfPresets() const;
  /** True when a preset of that name (case-insensitive) exists. */
  bool HasPreset(const QString& name) const;
  QString GetName(int i) const;
  QString GetDescription(int i) const;
  QString GetModality(int i) const;
  /** The preset's own window/level; false when it has none. */
  bool GetWindowLevel(const QString& name, double& window, double& level) const;
  /** The preset's blend mode (vtkVolumeMapper::BlendModes), -1 when unknown. */
  int GetBlendMode(const QString& name) const;

  /**
   * Applies preset `name` to `property` and `mapper` (its window/level unless `window` > 0, then
   * that one). False with `error` when the preset is unknown or could not be applied.
   */
  bool Apply(const QString& name, vtkVolumeProperty* property, vtkMedVisRaycastMapper* mapper,
    QString& error, double window = 0.0, double level = 0.0);

private:
  MedVisPresetAdapter(const MedVisPresetAdapter&) = delete;
  void operator=(const MedVisPresetAdapter&) = delete;

  vtkSmartPointer<vtkObject> Library; // a vtkMedVisPresetLibrary when available
  bool Available = false;
  QString Reason;
};

#endif

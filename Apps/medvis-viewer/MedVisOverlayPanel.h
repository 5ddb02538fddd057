/**
 * @class   MedVisOverlayPanel
 * @brief   The viewer's overlay panel: a second series fused over the volume (the mapper's
 *          overlay input 1) with its own preset, window/level and opacity.
 *
 * The overlay is placed by its own geometry (origin, spacing, direction matrix) in the same
 * patient frame as the volume: the mapper's registration matrix stays the identity, which is
 * right for two series of one frame of reference (a PET/CT, two MR sequences of one session).
 * Its look: a preset (the modality's own, "MR-Angio" for MR, or any preset from the combo box)
 * applied to its own property through a scratch mapper, whose window then becomes the overlay's
 * window (vtkMedVisRaycastMapper::SetOverlayWindow: uniforms only, never an upload); without
 * presets in the build, a red ramp over its data range. Opacity: a factor 0..1 on the preset's
 * opacity function (a scaled copy: one table upload per change, not the volume).
 *
 * Shading: a switch of its own (the overlay's property; off when an overlay opens, kept across
 * preset changes): its own gradient and material under the view's lights, whatever the volume
 * does (Private/vtkMedVisOverlays.h in the VolumeRaycast module).
 *
 * It does not read files (MedVisViewerWindow::openOverlay does) and does not decide what the
 * volume may do with an overlay (the window keeps the blend mode to composite, MIP or MinIP,
 * which the mapper needs with overlays; the volume's shading stays the volume's).
 * Cost: the overlay's voxels once on the GPU beside the volume's, and per sample one more
 * texture and table fetch where it covers the ray.
 */
#ifndef MedVisOverlayPanel_h
#define MedVisOverlayPanel_h

#include "vtkNew.h"
#include "vtkSmartPointer.h"

#include <QWidget>

class MedVisPresetAdapter;
class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QSlider;
class vtkImageData;
class vtkMedVisRaycastMapper;
class vtkPiecewiseFunction;
class vtkVolumeProperty;

class MedVisOverlayPanel : public QWidget
{
  Q_OBJECT
public:
  MedVisOverlayPanel(
    vtkMedVisRaycastMapper* mapper, MedVisPresetAdapter* presets, QWidget* parent = nullptr);
  ~MedVisOverlayPanel() override;

  /**
   * Shows `image` (one component) as the overlay, named `name`, with the preset for `modality`
   * (or `preset` when not empty), opacity 1. False with `error` (and no overlay) when the
   * preset cannot be applied.
   */
  bool setOverlay(vtkImageData* image, const QString& name, const QString& modality,
    const QString& preset, QString& error);
  /** No overlay (the mapper's overlay input is removed). */
  void clear();
  bool hasOverlay() const { return this->Image != nullptr; }
  QString name() const { return this->Name; }

  /** Another preset's functions and window (the opacity factor stays). */
  bool setPreset(const QString& name, QString& error);
  QString preset() const { return this->Preset; }
  /** The overlay's window (width > 0) in its data units: uniforms only. */
  bool setWindowLevel(double window, double level);
  /** The window the mapper applies to the overlay now, [lo, hi]. */
  void window(double window[2]) const;
  /** Factor on the preset's opacity, clamped to 0..1. */
  void setOpacity(double factor);
  double opacity() const { return this->Opacity; }
  vtkVolumeProperty* property() const;
  /** The overlay shaded (composite; MIP and MinIP ignore it) or not: a shader variant. */
  void setShading(bool on);
  bool shading() const { return this->Shading; }

signals:
  /** The overlay or its look changed: the view should render. */
  void overlayChanged();
  void openFolderRequested();
  void openFileRequested();

private:
  void applyOpacity();
  void syncControls();
  void onWindowLevelEdited();

  vtkMedVisRaycastMapper* Mapper;
  MedVisPresetAdapter* Presets;
  vtkSmartPointer<vtkImageData> Image;
  vtkNew<vtkVolumeProperty> Property;
  vtkNew<vtkPiecewiseFunction> PresetOpacity; // the preset's opacity, unscaled
  vtkNew<vtkPiecewiseFunction> ScaledOpacity; // what the property holds: times Opacity
  QString Name;
  QString Preset;
  double Opacity = 1.0;
  bool Shading = false;
  bool Syncing = false;

  QLabel* NameLabel = nullptr;
  QComboBox* PresetBox = nullptr;
  QDoubleSpinBox* WindowBox = nullptr;
  QDoubleSpinBox* LevelBox = nullptr;
  QSlider* OpacitySlider = nullptr;
  QCheckBox* ShadingBox = nullptr;
  QPushButton* RemoveButton = nullptr;
};

#endif

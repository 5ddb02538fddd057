/**
 * @class   MedVisViewerWindow
 * @brief   The viewer's main window: a QVTKOpenGLNativeWidget 3D view of one volume rendered by
 *          vtkMedVisRaycastMapper, with menus, a control panel, a transfer-function editor and a
 *          status bar.
 *
 * It owns the scene (renderer, volume, property, mapper, overlay text, meshes) and wires the
 * helpers together: MedVisDataLoader (input), vtkMedVisViewerInteractorStyle (mouse),
 * MedVisTransferFunctionEditor, MedVisClipPlaneManager, MedVisTriPlanarSlices, MedVisPresetAdapter.
 * Every user action is also a public method, so that the scripted self-test (MedVisSelfTest) runs
 * the same code as the menus. Errors go to a message box, or, when not interactive (self-test),
 * to stderr and lastError(); they never end the program.
 *
 * A DICOM series opens in its true geometry (gantry tilt corrected, uneven slice spacing
 * resampled); the status bar says what was corrected. View > "Show raw slice stack" (and
 * `--raw-geometry` on the command line) shows the slices as stored instead.
 *
 * A label map (File > Open label map, `--labels FILE` on the command line) goes over the volume
 * as the mapper's label-map mask; MedVisLabelPanel lists its labels (swatch, visibility,
 * opacity) and changes only the property's label functions.
 *
 * A second series fused over the volume (File > Open overlay..., the Overlay group of the
 * controls, `--overlay PATH` on the command line): the mapper's overlay input 1 in the same
 * patient frame, with its own preset, window/level (no upload) and opacity (MedVisOverlayPanel).
 * While it is shown the volume is unshaded and blended by composite, MIP or MinIP, and no label
 * map goes over it (the mapper refuses those with overlays: the viewer says so instead). Opening
 * another volume removes it.
 *
 * Renders are coalesced: requestRender() schedules one render on the next event-loop turn however
 * many changes arrive. The status bar shows the window/level, the last frame time and the mapper's
 * upload counters after every render.
 */
#ifndef MedVisViewerWindow_h
#define MedVisViewerWindow_h

#include "MedVisDataLoader.h"
#include "MedVisPresetAdapter.h"

#include "vtkNew.h"
#include "vtkSmartPointer.h"

#include <QElapsedTimer>
#include <QMainWindow>
#include <memory>
#include <vector>

class MedVisClipPlaneManager;
class MedVisLabelPanel;
class MedVisOverlayPanel;
class MedVisTransferFunctionEditor;
class MedVisTriPlanarSlices;
class QAction;
class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QSlider;
class QVTKOpenGLNativeWidget;
class vtkActor;
class vtkGenericOpenGLRenderWindow;
class vtkMedVisRaycastMapper;
class vtkMedVisViewerInteractorStyle;
class vtkObject;
class vtkRenderer;
class vtkTextActor;
class vtkVolume;
class vtkVolumeProperty;

class MedVisViewerWindow : public QMainWindow
{
  Q_OBJECT
public:
  explicit MedVisViewerWindow(QWidget* parent = nullptr);
  ~MedVisViewerWindow() override;

  /** Interactive (default): errors in message boxes, a chooser for multi-series folders. */
  void setInteractive(bool interactive) { this->Interactive = interactive; }
  bool isInteractive() const { return this->Interactive; }

  ///@{
  /** Loading; false (error reported) when nothing was loaded; the previous volume stays. */
  bool openPath(const QString& path); // a folder (DICOM) or a volume file
  bool openDICOMFolder(const QString& folder);
  bool openVolumeFile(const QString& path);
  bool openPhantom(int size = 128);
  bool loadMesh(const QString& path);
  bool hasVolume() const;
  /**
   * A label map over the volume (same formats; 8- or 16-bit integers on the volume's box, which
   * the mapper checks at once): labels in the palette colours (vtkMedVisLabelPalette) and listed
   * in the label panel. False (error reported, no labels) when it cannot be shown.
   */
  bool openLabelFile(const QString& path);
  void clearLabels();
  MedVisLabelPanel* labelPanel() const { return this->LabelPanel; }
  /**
   * Raw geometry (the "Show raw slice stack" menu switch): DICOM slices as stored, without the
   * gantry-tilt correction and the resampling of uneven spacing. A DICOM series on screen is
   * read again at once (the camera stays); false, with the switch unchanged, when that fails.
   */
  bool setRawGeometry(bool raw);
  bool rawGeometry() const { return this->Loader.GetRawGeometry(); }
  QAction* rawGeometryAction() const { return this->RawGeometryAction; }
  /** What the reader corrected in the series on screen, or left as stored (raw); "" if nothing. */
  QString geometryNote() const { return this->GeometryNote; }
  /** The status bar's geometry field as shown. */
  QString geometryStatusText() const;
  ///@}

  ///@{
  /**
   * A second series over the volume (a DICOM folder or a volume file), its look the preset
   * `preset` (empty: the modality's, see MedVisOverlayPanel). False (error reported, no
   * overlay) without a volume, with a label map shown, or when it cannot be read.
   */
  bool openOverlay(const QString& path, const QString& preset = QString());
  void removeOverlay();
  bool hasOverlay() const;
  MedVisOverlayPanel* overlayPanel() const { return this->OverlayPanel; }
  ///@}

  ///@{
  /** Rendering settings. */
  void setBlendMode(int mode); // vtkVolumeMapper::BlendModes, composite .. additive
  int blendMode() const;
  bool applyPreset(const QString& name);
  /** Gradient shading of the volume (vtkVolumeProperty::Shade, the renderer's lights). */
  void setShading(bool on);
  void setWindowLevel(double window, double level);
  void resetWindowLevel();
  /** The window [lo, hi] in data units the mapper applies now. */
  void currentWindow(double window[2]) const;
  enum CameraView
  {
    Anterior = 0,
    LeftLateral = 1,
    Superior = 2
  };
  void resetCamera(int view = Anterior);
  ///@}

  ///@{
  /** Clip planes and slices. */
  int addClipPlane(); // through the volume centre, facing the camera
  void removeActiveClipPlane();
  void setCutAway(bool cutAway);
  void setSlicesVisible(bool visible);
  void setSlicePosition(int axis, double fraction);
  void setSlicesFollowClipPlane(bool follow);
  /** Grey window of the reslice planes (their own: the volume's window shapes its colours). */
  void setSliceWindowLevel(double window, double level);
  ///@}

  ///@{
  /** Output and rendering. */
  bool saveScreenshot(const QString& path);       // the 3D view, rendered now
  bool saveWindowScreenshot(const QString& path); // the whole window
  /** Renders now (synchronously); the frame time in seconds. */
  double renderNow();
  void requestRender();
  vtkIdType renderCount() const { return this->RenderCount; }
  double lastFrameSeconds() const { return this->LastFrameSeconds; }
  ///@}

  QString lastError() const { return this->LastError; }
  QString overlayText() const;
  QString statusText() const;

  QVTKOpenGLNativeWidget* view() const { return this->View; }
  vtkMedVisRaycastMapper* mapper() const;
  vtkVolume* volume() const;
  /** The corner text (window/level, mode); shown by default. */
  void setAnnotationVisible(bool visible);
  vtkVolumeProperty* volumeProperty() const;
  vtkRenderer* renderer() const;
  vtkMedVisViewerInteractorStyle* interactorStyle() const;
  MedVisTransferFunctionEditor* transferFunctionEditor() const { return this->Editor; }
  MedVisClipPlaneManager* clipPlanes() const { return this->ClipPlanes; }
  MedVisTriPlanarSlices* slices() const { return this->Slices.get(); }
  const MedVisPresetAdapter& presets() const { return this->Presets; }
  int numberOfMeshes() const { return static_cast<int>(this->Meshes.size()); }

private slots:
  void onOpenFolder();
  void onOpenFile();
  void onOpenLabels();
  void onOpenOverlayFolder();
  void onOpenOverlayFile();
  void onLoadMesh();
  void onSaveScreenshot();
  void onWindowLevelEdited();
  void onAbout();

private:
  void buildScene();
  void buildMenus();
  void buildControls();
  bool takeVolume(MedVisVolume& volume);
  void setDefaultProperty(const MedVisVolume& volume);
  void reportError(const QString& title, const QString& text);
  void updateWindowLevelDisplay();
  void updateStatus();
  void syncModeControls();
  void syncSlicesToClipPlane();
  void onRenderEvent(vtkObject*, unsigned long event, void*);
  void onStyleWindowLevel(vtkObject*, unsigned long event, void*);

  bool Interactive = true;
  QString LastError;
  MedVisDataLoader Loader;
  MedVisPresetAdapter Presets;

  QVTKOpenGLNativeWidget* View = nullptr;
  vtkNew<vtkGenericOpenGLRenderWindow> RenderWindow;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkMedVisRaycastMapper> Mapper;
  vtkNew<vtkVolume> Volume;
  vtkNew<vtkVolumeProperty> Property;
  vtkNew<vtkTextActor> Overlay;
  vtkNew<vtkMedVisViewerInteractorStyle> Style;
  vtkSmartPointer<vtkImageData> Image;
  std::vector<vtkSmartPointer<vtkActor>> Meshes;
  std::unique_ptr<MedVisTriPlanarSlices> Slices;
  MedVisClipPlaneManager* ClipPlanes = nullptr;
  MedVisTransferFunctionEditor* Editor = nullptr;
  MedVisLabelPanel* LabelPanel = nullptr;
  MedVisOverlayPanel* OverlayPanel = nullptr;
  MedVisDataLoader OverlayLoader; // its own scan state: the volume's folder stays re-readable
  QString VolumeName;
  double DataRange[2] = { 0.0, 1.0 };
  QString GeometryNote;
  // The DICOM series on screen (folder, index), read again when the raw switch changes; -1: the
  // volume did not come from a DICOM folder.
  QString DICOMFolder;
  int DICOMSeries = -1;

  // Controls kept in step with the state.
  std::vector<QAction*> ModeActions;
  QComboBox* ModeBox = nullptr;
  QDoubleSpinBox* WindowBox = nullptr;
  QDoubleSpinBox* LevelBox = nullptr;
  QDoubleSpinBox* SliceWindowBox = nullptr;
  QDoubleSpinBox* SliceLevelBox = nullptr;
  QCheckBox* ShadingBox = nullptr;
  QCheckBox* CutAwayBox = nullptr;
  QCheckBox* HandlesBox = nullptr;
  QCheckBox* SlicesBox = nullptr;
  QCheckBox* FollowBox = nullptr;
  QSlider* SliceSliders[3] = { nullptr, nullptr, nullptr };
  QAction* SlicesAction = nullptr;
  QAction* CutAwayAction = nullptr;
  QAction* RawGeometryAction = nullptr;
  QLabel* GeometryLabel = nullptr;
  QLabel* WindowLevelLabel = nullptr;
  QLabel* FrameLabel = nullptr;
  QLabel* CounterLabel = nullptr;
  bool Syncing = false;

  bool RenderPending = false;
  QElapsedTimer FrameTimer;
  double LastFrameSeconds = 0.0;
  vtkIdType RenderCount = 0;
};

#endif

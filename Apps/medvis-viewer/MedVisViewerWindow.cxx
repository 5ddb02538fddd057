#include "MedVisViewerWindow.h"

#include "MedVisClipPlaneManager.h"
#include "MedVisHistogram.h"
#include "MedVisLabelPanel.h"
#include "MedVisOverlayPanel.h"
#include "MedVisScreenshot.h"
#include "MedVisSeriesChooserDialog.h"
#include "MedVisTransferFunctionEditor.h"
#include "MedVisTriPlanarSlices.h"
#include "vtkMedVisViewerInteractorStyle.h"

#include "QVTKOpenGLNativeWidget.h"
#include "vtkActor.h"
#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkCommand.h"
#include "vtkGenericOpenGLRenderWindow.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkMedVisHeadPhantomSource.h"
#include "vtkMedVisLabelPalette.h"
#include "vtkMedVisRaycastMapper.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPlane.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"
#include "vtkTextActor.h"
#include "vtkTextProperty.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QPushButton>
#include <QSlider>
#include <QStatusBar>
#include <QTimer>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>

namespace
{
const char* const ModeNames[] = { "Composite", "MIP", "MinIP", "Average", "Additive" };
const char* const SliceNames[] = { "Plane i (sagittal)", "Plane j (coronal)", "Plane k (axial)" };
constexpr int SliderSteps = 1000;
}

MedVisViewerWindow::MedVisViewerWindow(QWidget* parent)
  : QMainWindow(parent)
{
  this->setWindowTitle("MedVis Viewer");
  this->buildScene();
  this->buildControls();
  this->buildMenus();
  this->updateWindowLevelDisplay();
  this->updateStatus();
}

MedVisViewerWindow::~MedVisViewerWindow()
{
  // The widgets and slices hold the interactor and the renderer: go before them.
  delete this->ClipPlanes;
  this->ClipPlanes = nullptr;
  this->Slices.reset();
}

vtkMedVisRaycastMapper* MedVisViewerWindow::mapper() const
{
  return this->Mapper;
}

vtkVolume* MedVisViewerWindow::volume() const
{
  return this->Volume;
}

void MedVisViewerWindow::setAnnotationVisible(bool visible)
{
  this->Overlay->SetVisibility(visible ? 1 : 0);
  this->requestRender();
}

vtkVolumeProperty* MedVisViewerWindow::volumeProperty() const
{
  return this->Property;
}

vtkRenderer* MedVisViewerWindow::renderer() const
{
  return this->Renderer;
}

vtkMedVisViewerInteractorStyle* MedVisViewerWindow::interactorStyle() const
{
  return this->Style;
}

bool MedVisViewerWindow::hasVolume() const
{
  return this->Image != nullptr;
}

//------------------------------------------------------------------------------
void MedVisViewerWindow::buildScene()
{
  this->View = new QVTKOpenGLNativeWidget(this);
  this->View->setRenderWindow(this->RenderWindow);
  this->RenderWindow->AddRenderer(this->Renderer);
  this->Renderer->SetBackground(0.08, 0.08, 0.1);
  this->Volume->SetMapper(this->Mapper);
  this->Volume->SetProperty(this->Property);
  this->Volume->VisibilityOff();
  this->Renderer->AddVolume(this->Volume);

  this->Overlay->GetTextProperty()->SetFontSize(15);
  this->Overlay->GetTextProperty()->SetColor(1.0, 0.9, 0.3);
  this->Overlay->GetTextProperty()->SetFontFamilyToCourier();
  this->Overlay->SetDisplayPosition(10, 10);
  this->Overlay->PickableOff();
  this->Renderer->AddViewProp(this->Overlay);

  this->Style->SetMapper(this->Mapper);
  this->View->interactor()->SetInteractorStyle(this->Style);
  this->Style->AddObserver(
    vtkCommand::WindowLevelEvent, this, &MedVisViewerWindow::onStyleWindowLevel);
  this->Style->AddObserver(
    vtkCommand::EndWindowLevelEvent, this, &MedVisViewerWindow::onStyleWindowLevel);
  this->RenderWindow->AddObserver(vtkCommand::StartEvent, this, &MedVisViewerWindow::onRenderEvent);
  this->RenderWindow->AddObserver(vtkCommand::EndEvent, this, &MedVisViewerWindow::onRenderEvent);

  this->Slices.reset(new MedVisTriPlanarSlices(this->Renderer));
  this->ClipPlanes = new MedVisClipPlaneManager(this->Mapper, this->View->interactor(), this);
  connect(this->ClipPlanes, &MedVisClipPlaneManager::planesChanged, this,
    [this]()
    {
      this->syncSlicesToClipPlane();
      this->requestRender();
    });

  this->setCentralWidget(this->View);
}

void MedVisViewerWindow::buildControls()
{
  auto* panel = new QWidget(this);
  auto* layout = new QVBoxLayout(panel);

  // Rendering: blend mode and window/level (typed values, as in a PACS).
  auto* rendering = new QGroupBox("Rendering", panel);
  auto* form = new QFormLayout(rendering);
  this->ModeBox = new QComboBox(rendering);
  for (const char* name : ModeNames)
  {
    this->ModeBox->addItem(name);
  }
  connect(this->ModeBox, QOverload<int>::of(&QComboBox::currentIndexChanged), this,
    [this](int mode)
    {
      if (!this->Syncing)
      {
        this->setBlendMode(mode);
      }
    });
  form->addRow("Mode", this->ModeBox);
  this->ShadingBox = new QCheckBox("Shading (gradient lighting)", rendering);
  connect(this->ShadingBox, &QCheckBox::toggled, this,
    [this](bool on)
    {
      if (!this->Syncing)
      {
        this->setShading(on);
      }
    });
  form->addRow(this->ShadingBox);
  this->WindowBox = new QDoubleSpinBox(rendering);
  this->WindowBox->setRange(1e-3, 1e7);
  this->WindowBox->setDecimals(1);
  this->LevelBox = new QDoubleSpinBox(rendering);
  this->LevelBox->setRange(-1e7, 1e7);
  this->LevelBox->setDecimals(1);
  connect(this->WindowBox, &QDoubleSpinBox::editingFinished, this,
    &MedVisViewerWindow::onWindowLevelEdited);
  connect(this->LevelBox, &QDoubleSpinBox::editingFinished, this,
    &MedVisViewerWindow::onWindowLevelEdited);
  form->addRow("Window", this->WindowBox);
  form->addRow("Level", this->LevelBox);
  auto* resetWL = new QPushButton("Reset window/level", rendering);
  connect(resetWL, &QPushButton::clicked, this, &MedVisViewerWindow::resetWindowLevel);
  form->addRow(resetWL);
  form->addRow(new QLabel("<small>Right drag in the view: horizontal = width, "
                          "vertical = level</small>",
    rendering));
  layout->addWidget(rendering);

  // Clip planes.
  auto* clipping = new QGroupBox("Clip planes", panel);
  auto* clipLayout = new QVBoxLayout(clipping);
  auto* clipButtons = new QHBoxLayout;
  auto* add = new QPushButton("Add", clipping);
  auto* remove = new QPushButton("Remove", clipping);
  connect(add, &QPushButton::clicked, this, [this]() { this->addClipPlane(); });
  connect(remove, &QPushButton::clicked, this, &MedVisViewerWindow::removeActiveClipPlane);
  clipButtons->addWidget(add);
  clipButtons->addWidget(remove);
  clipLayout->addLayout(clipButtons);
  this->CutAwayBox = new QCheckBox("Cut away (remove the region)", clipping);
  connect(this->CutAwayBox, &QCheckBox::toggled, this,
    [this](bool on)
    {
      if (!this->Syncing)
      {
        this->setCutAway(on);
      }
    });
  clipLayout->addWidget(this->CutAwayBox);
  this->HandlesBox = new QCheckBox("Show plane handles", clipping);
  this->HandlesBox->setChecked(true);
  connect(this->HandlesBox, &QCheckBox::toggled, this,
    [this](bool on) { this->ClipPlanes->SetWidgetsVisible(on); });
  clipLayout->addWidget(this->HandlesBox);
  layout->addWidget(clipping);

  // Reslice planes.
  auto* slicing = new QGroupBox("Reslice planes", panel);
  auto* sliceLayout = new QVBoxLayout(slicing);
  this->SlicesBox = new QCheckBox("Show three planes", slicing);
  connect(this->SlicesBox, &QCheckBox::toggled, this,
    [this](bool on)
    {
      if (!this->Syncing)
      {
        this->setSlicesVisible(on);
      }
    });
  sliceLayout->addWidget(this->SlicesBox);
  this->FollowBox = new QCheckBox("Follow the active clip plane", slicing);
  connect(this->FollowBox, &QCheckBox::toggled, this,
    [this](bool on)
    {
      if (!this->Syncing)
      {
        this->setSlicesFollowClipPlane(on);
      }
    });
  sliceLayout->addWidget(this->FollowBox);
  auto* sliceWL = new QHBoxLayout;
  this->SliceWindowBox = new QDoubleSpinBox(slicing);
  this->SliceWindowBox->setRange(1e-3, 1e7);
  this->SliceWindowBox->setDecimals(0);
  this->SliceLevelBox = new QDoubleSpinBox(slicing);
  this->SliceLevelBox->setRange(-1e7, 1e7);
  this->SliceLevelBox->setDecimals(0);
  auto sliceEdited = [this]()
  {
    if (!this->Syncing)
    {
      this->setSliceWindowLevel(this->SliceWindowBox->value(), this->SliceLevelBox->value());
    }
  };
  connect(this->SliceWindowBox, &QDoubleSpinBox::editingFinished, this, sliceEdited);
  connect(this->SliceLevelBox, &QDoubleSpinBox::editingFinished, this, sliceEdited);
  sliceWL->addWidget(new QLabel("W", slicing));
  sliceWL->addWidget(this->SliceWindowBox, 1);
  sliceWL->addWidget(new QLabel("L", slicing));
  sliceWL->addWidget(this->SliceLevelBox, 1);
  sliceLayout->addLayout(sliceWL);
  for (int a = 0; a < 3; ++a)
  {
    auto* row = new QHBoxLayout;
    auto* visible = new QCheckBox(slicing);
    visible->setChecked(true);
    visible->setToolTip("Show this plane");
    connect(visible, &QCheckBox::toggled, this,
      [this, a](bool on)
      {
        this->Slices->SetPlaneVisible(a, on);
        this->requestRender();
      });
    row->addWidget(visible);
    row->addWidget(new QLabel(SliceNames[a], slicing));
    this->SliceSliders[a] = new QSlider(Qt::Horizontal, slicing);
    this->SliceSliders[a]->setRange(0, SliderSteps);
    this->SliceSliders[a]->setValue(SliderSteps / 2);
    connect(this->SliceSliders[a], &QSlider::valueChanged, this,
      [this, a](int v)
      {
        if (!this->Syncing)
        {
          this->setSlicePosition(a, static_cast<double>(v) / SliderSteps);
        }
      });
    row->addWidget(this->SliceSliders[a], 1);
    sliceLayout->addLayout(row);
  }
  layout->addWidget(slicing);

  // Label map over the volume.
  auto* labels = new QGroupBox("Labels", panel);
  auto* labelLayout = new QVBoxLayout(labels);
  auto* openLabels = new QPushButton("Open label map...", labels);
  connect(openLabels, &QPushButton::clicked, this, &MedVisViewerWindow::onOpenLabels);
  labelLayout->addWidget(openLabels);
  this->LabelPanel = new MedVisLabelPanel(labels);
  connect(
    this->LabelPanel, &MedVisLabelPanel::labelsChanged, this, &MedVisViewerWindow::requestRender);
  labelLayout->addWidget(this->LabelPanel);
  layout->addWidget(labels);

  // A second series fused over the volume.
  auto* fusion = new QGroupBox("Overlay (second series)", panel);
  auto* fusionLayout = new QVBoxLayout(fusion);
  this->OverlayPanel = new MedVisOverlayPanel(this->Mapper, &this->Presets, fusion);
  connect(this->OverlayPanel, &MedVisOverlayPanel::overlayChanged, this,
    &MedVisViewerWindow::requestRender);
  connect(this->OverlayPanel, &MedVisOverlayPanel::openFolderRequested, this,
    &MedVisViewerWindow::onOpenOverlayFolder);
  connect(this->OverlayPanel, &MedVisOverlayPanel::openFileRequested, this,
    &MedVisViewerWindow::onOpenOverlayFile);
  fusionLayout->addWidget(this->OverlayPanel);
  layout->addWidget(fusion);

  // Surfaces.
  auto* surfaces = new QGroupBox("Surfaces", panel);
  auto* surfaceLayout = new QVBoxLayout(surfaces);
  auto* loadMesh = new QPushButton("Load mesh (STL/OBJ/PLY)...", surfaces);
  connect(loadMesh, &QPushButton::clicked, this, &MedVisViewerWindow::onLoadMesh);
  surfaceLayout->addWidget(loadMesh);
  layout->addWidget(surfaces);
  layout->addStretch(1);

  auto* controls = new QDockWidget("Controls", this);
  controls->setObjectName("controls");
  controls->setWidget(panel);
  controls->setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetFloatable);
  this->addDockWidget(Qt::RightDockWidgetArea, controls);

  this->Editor = new MedVisTransferFunctionEditor(this);
  connect(this->Editor, &MedVisTransferFunctionEditor::functionsChanged, this,
    &MedVisViewerWindow::requestRender);
  // The label opacities are scaled copies of the volume's: follow its edits.
  connect(this->Editor, &MedVisTransferFunctionEditor::functionsChanged, this->LabelPanel,
    &MedVisLabelPanel::refresh);
  auto* tf =
    new QDockWidget("Transfer function (opacity over the log histogram; colour bar)", this);
  tf->setObjectName("transfer-function");
  tf->setWidget(this->Editor);
  tf->setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetFloatable);
  this->addDockWidget(Qt::BottomDockWidgetArea, tf);

  this->WindowLevelLabel = new QLabel(this);
  this->FrameLabel = new QLabel(this);
  this->CounterLabel = new QLabel(this);
  this->GeometryLabel = new QLabel(this);
  this->GeometryLabel->setToolTip("How the DICOM series' geometry was corrected; "
                                  "View > Show raw slice stack shows the slices as stored");
  this->GeometryLabel->hide();
  this->FrameLabel->setMinimumWidth(110);
  this->statusBar()->addWidget(this->WindowLevelLabel);
  this->statusBar()->addWidget(this->FrameLabel);
  this->statusBar()->addWidget(this->GeometryLabel, 1);
  this->statusBar()->addPermanentWidget(this->CounterLabel);
}

void MedVisViewerWindow::buildMenus()
{
  QMenu* file = this->menuBar()->addMenu("&File");
  file->addAction(
    "Open &folder (DICOM)...", this, &MedVisViewerWindow::onOpenFolder, QKeySequence("Ctrl+O"));
  file->addAction(
    "Open &volume file (.vti .mha .nrrd .nii)...", this, &MedVisViewerWindow::onOpenFile);
  file->addAction("Load built-in &phantom", this,
    [this]()
    {
      if (this->openPhantom())
      {
        this->requestRender();
      }
    });
  file->addAction("Open &label map over the volume...", this, &MedVisViewerWindow::onOpenLabels);
  file->addAction(
    "Open &overlay series (DICOM folder)...", this, &MedVisViewerWindow::onOpenOverlayFolder);
  file->addAction("Open overlay volume f&ile...", this, &MedVisViewerWindow::onOpenOverlayFile);
  file->addAction("&Remove overlay", this, &MedVisViewerWindow::removeOverlay);
  file->addAction("Load &mesh (STL/OBJ/PLY)...", this, &MedVisViewerWindow::onLoadMesh);
  file->addSeparator();
  file->addAction("Save &screenshot (PNG)...", this, &MedVisViewerWindow::onSaveScreenshot,
    QKeySequence("Ctrl+S"));
  file->addSeparator();
  file->addAction("&Quit", this, &QWidget::close, QKeySequence("Ctrl+Q"));

  QMenu* view = this->menuBar()->addMenu("&View");
  view->addAction("&Anterior", this, [this]() { this->resetCamera(Anterior); });
  view->addAction("&Left lateral", this, [this]() { this->resetCamera(LeftLateral); });
  view->addAction("&Superior", this, [this]() { this->resetCamera(Superior); });
  view->addSeparator();
  view->addSeparator();
  this->RawGeometryAction =
    view->addAction("Show &raw slice stack (no tilt or spacing correction)");
  this->RawGeometryAction->setCheckable(true);
  this->RawGeometryAction->setStatusTip(
    "DICOM: show the slices as stored, stacked along their normal, without correcting a gantry "
    "tilt or resampling uneven slice spacing");
  connect(this->RawGeometryAction, &QAction::toggled, this,
    [this](bool on)
    {
      if (!this->Syncing)
      {
        this->setRawGeometry(on);
      }
    });
  view->addSeparator();
  this->SlicesAction = view->addAction("Show reslice &planes");
  this->SlicesAction->setCheckable(true);
  connect(this->SlicesAction, &QAction::toggled, this,
    [this](bool on)
    {
      if (!this->Syncing)
      {
        this->setSlicesVisible(on);
      }
    });

  QMenu* mode = this->menuBar()->addMenu("&Mode");
  auto* group = new QActionGroup(this);
  for (int m = 0; m < 5; ++m)
  {
    QAction* action = mode->addAction(ModeNames[m]);
    action->setCheckable(true);
    action->setShortcut(QKeySequence(QString("Ctrl+%1").arg(m + 1)));
    group->addAction(action);
    connect(action, &QAction::triggered, this, [this, m]() { this->setBlendMode(m); });
    this->ModeActions.push_back(action);
  }
  this->ModeActions[0]->setChecked(true);

  QMenu* presets = this->menuBar()->addMenu("&Presets");
  if (!this->Presets.IsAvailable())
  {
    QAction* none = presets->addAction(QString("(%1)").arg(this->Presets.GetUnavailableReason()));
    none->setEnabled(false);
  }
  else
  {
    // One submenu per modality, in the library's order.
    std::map<QString, QMenu*> byModality;
    for (int i = 0; i < this->Presets.GetNumberOfPresets(); ++i)
    {
      const QString name = this->Presets.GetName(i);
      QString modality = this->Presets.GetModality(i);
      if (modality.isEmpty())
      {
        modality = "Other";
      }
      QMenu*& sub = byModality[modality];
      if (!sub)
      {
        sub = presets->addMenu(modality);
      }
      QAction* action = sub->addAction(name);
      action->setToolTip(this->Presets.GetDescription(i));
      action->setStatusTip(this->Presets.GetDescription(i));
      connect(action, &QAction::triggered, this, [this, name]() { this->applyPreset(name); });
    }
  }

  QMenu* clip = this->menuBar()->addMenu("&Clip");
  clip->addAction(
    "&Add plane", this, [this]() { this->addClipPlane(); }, QKeySequence("Ctrl+P"));
  clip->addAction("&Remove active plane", this, &MedVisViewerWindow::removeActiveClipPlane);
  clip->addAction("Remove a&ll planes", this, [this]() { this->ClipPlanes->RemoveAllPlanes(); });
  this->CutAwayAction = clip->addAction("&Cut away");
  this->CutAwayAction->setCheckable(true);
  connect(this->CutAwayAction, &QAction::toggled, this,
    [this](bool on)
    {
      if (!this->Syncing)
      {
        this->setCutAway(on);
      }
    });

  QMenu* help = this->menuBar()->addMenu("&Help");
  help->addAction("&Controls and about", this, &MedVisViewerWindow::onAbout);
}

//------------------------------------------------------------------------------
void MedVisViewerWindow::reportError(const QString& title, const QString& text)
{
  this->LastError = text;
  if (this->Interactive)
  {
    QMessageBox::critical(this, title, text);
  }
  else
  {
    std::cerr << "ERROR: " << title.toStdString() << ": " << text.toStdString() << std::endl;
  }
}

bool MedVisViewerWindow::openPath(const QString& path)
{
  QFileInfo info(path);
  if (info.isDir())
  {
    return this->openDICOMFolder(path);
  }
  if (info.exists())
  {
    return this->openVolumeFile(path);
  }
  this->reportError("Cannot open", QString("%1 does not exist").arg(path));
  return false;
}

bool MedVisViewerWindow::openDICOMFolder(const QString& folder)
{
  QString error;
  QApplication::setOverrideCursor(Qt::WaitCursor);
  const bool scanned = this->Loader.OpenDICOMFolder(folder, error);
  QApplication::restoreOverrideCursor();
  if (!scanned)
  {
    this->reportError("Cannot open the folder", error);
    return false;
  }
  int index = this->Loader.GetDefaultSeries();
  if (this->Loader.GetSeries().size() > 1 && this->Interactive)
  {
    index = MedVisSeriesChooserDialog::choose(this->Loader.GetSeries(), index, this);
    if (index < 0)
    {
      return false; // cancelled: not an error
    }
  }
  MedVisVolume volume;
  QApplication::setOverrideCursor(Qt::WaitCursor);
  const bool read = this->Loader.ReadDICOMSeries(index, volume, error);
  QApplication::restoreOverrideCursor();
  if (!read)
  {
    this->reportError("Cannot read the series", error);
    return false;
  }
  this->takeVolume(volume);
  this->DICOMFolder = folder;
  this->DICOMSeries = index;
  return true;
}

bool MedVisViewerWindow::setRawGeometry(bool raw)
{
  const bool before = this->Loader.GetRawGeometry();
  auto syncAction = [this](bool on)
  {
    this->Syncing = true;
    this->RawGeometryAction->setChecked(on);
    this->Syncing = false;
  };
  syncAction(raw);
  if (raw == before)
  {
    return true;
  }
  this->Loader.SetRawGeometry(raw);
  if (this->DICOMSeries < 0)
  {
    return true; // applies to the next DICOM series opened
  }
  // Read the series on screen again with the other geometry; the camera stays where it is, so
  // that the two can be compared.
  QString error;
  MedVisVolume volume;
  QApplication::setOverrideCursor(Qt::WaitCursor);
  bool read = true;
  if (this->Loader.GetFolder() != this->DICOMFolder)
  {
    read = this->Loader.OpenDICOMFolder(this->DICOMFolder, error); // another folder was tried since
  }
  read = read && this->Loader.ReadDICOMSeries(this->DICOMSeries, volume, error);
  QApplication::restoreOverrideCursor();
  if (!read)
  {
    this->Loader.SetRawGeometry(before);
    syncAction(before);
    this->reportError("Cannot read the series again", error);
    return false;
  }
  vtkCamera* camera = this->Renderer->GetActiveCamera();
  double position[3], focal[3], up[3];
  camera->GetPosition(position);
  camera->GetFocalPoint(focal);
  camera->GetViewUp(up);
  const double angle = camera->GetViewAngle();
  const double scale = camera->GetParallelScale();
  this->takeVolume(volume);
  camera->SetPosition(position);
  camera->SetFocalPoint(focal);
  camera->SetViewUp(up);
  camera->SetViewAngle(angle);
  camera->SetParallelScale(scale);
  this->requestRender();
  return true;
}

QString MedVisViewerWindow::geometryStatusText() const
{
  return this->GeometryLabel->isHidden() ? QString() : this->GeometryLabel->text();
}

bool MedVisViewerWindow::openVolumeFile(const QString& path)
{
  MedVisVolume volume;
  QString error;
  QApplication::setOverrideCursor(Qt::WaitCursor);
  const bool read = MedVisDataLoader::ReadVolumeFile(path, volume, error);
  QApplication::restoreOverrideCursor();
  if (!read)
  {
    this->reportError("Cannot open the file", error);
    return false;
  }
  this->DICOMSeries = -1;
  return this->takeVolume(volume);
}

void MedVisViewerWindow::clearLabels()
{
  this->Mapper->SetMaskInput(nullptr);
  this->LabelPanel->clear();
}

bool MedVisViewerWindow::openLabelFile(const QString& path)
{
  const QString title = "Cannot show the label map";
  if (!this->hasVolume())
  {
    this->reportError(title, "Open a volume first: a label map goes over one.");
    return false;
  }
  if (this->hasOverlay())
  {
    this->reportError(title,
      "Remove the overlay first: the mapper shows no label map together "
      "with an overlay.");
    return false;
  }
  MedVisVolume labels;
  QString error;
  QApplication::setOverrideCursor(Qt::WaitCursor);
  const bool read = MedVisDataLoader::ReadVolumeFile(path, labels, error);
  QApplication::restoreOverrideCursor();
  if (!read)
  {
    this->reportError(title, error);
    return false;
  }
  const int type = labels.Image->GetPointData()->GetScalars()->GetDataType();
  if (type != VTK_UNSIGNED_CHAR && type != VTK_SIGNED_CHAR && type != VTK_CHAR &&
    type != VTK_UNSIGNED_SHORT && type != VTK_SHORT)
  {
    this->reportError(title,
      QString("%1: a label map holds 8- or 16-bit integers, not %2")
        .arg(path, labels.Image->GetPointData()->GetScalars()->GetDataTypeAsString()));
    return false;
  }
  this->clearLabels();
  vtkNew<vtkIntArray> found;
  vtkMedVisLabelPalette::FindLabels(labels.Image->GetPointData()->GetScalars(), found);
  std::vector<int> present;
  for (vtkIdType i = 0; i < found->GetNumberOfValues(); ++i)
  {
    present.push_back(found->GetValue(i));
  }
  double range[2];
  this->Mapper->GetEffectiveWindow(this->Property, range);
  this->Mapper->SetMaskInput(labels.Image);
  this->Mapper->SetMaskTypeToLabelMap();
  this->LabelPanel->setLabels(this->Property, present, range[0], range[1]);
  // The mapper is the one judge of the geometry (the volume's box and direction): render once
  // and take its message when it refuses the mask.
  QString refused;
  auto catcher = vtkSmartPointer<vtkCallbackCommand>::New();
  catcher->SetClientData(&refused);
  catcher->SetCallback(
    [](vtkObject*, unsigned long, void* client, void* data)
    {
      auto* text = static_cast<QString*>(client);
      if (text->isEmpty())
      {
        *text = QString::fromUtf8(data ? static_cast<const char*>(data) : "the mapper failed");
      }
    });
  const unsigned long tag = this->Mapper->AddObserver(vtkCommand::ErrorEvent, catcher);
  this->renderNow();
  this->Mapper->RemoveObserver(tag);
  if (!refused.isEmpty() || !this->Mapper->GetLastRenderDrew())
  {
    this->clearLabels();
    const int cut = refused.indexOf("): ");
    this->reportError(
      title, QString("%1: %2").arg(path, cut >= 0 ? refused.mid(cut + 3).trimmed() : refused));
    this->requestRender();
    return false;
  }
  this->statusBar()->showMessage(
    QString("labels: %1, %2 labels").arg(QFileInfo(path).fileName()).arg(present.size()), 4000);
  return true;
}

bool MedVisViewerWindow::hasOverlay() const
{
  return this->OverlayPanel && this->OverlayPanel->hasOverlay();
}

void MedVisViewerWindow::removeOverlay()
{
  this->OverlayPanel->clear();
  this->requestRender();
}

bool MedVisViewerWindow::openOverlay(const QString& path, const QString& preset)
{
  const QString title = "Cannot show the overlay";
  if (!this->hasVolume())
  {
    this->reportError(title, "Open a volume first: an overlay goes over one.");
    return false;
  }
  if (this->Mapper->GetMaskInput())
  {
    this->reportError(title,
      "Remove the label map first: the mapper shows no label map "
      "together with an overlay.");
    return false;
  }
  MedVisVolume overlay;
  QString error;
  QFileInfo info(path);
  QApplication::setOverrideCursor(Qt::WaitCursor);
  bool read = false;
  if (info.isDir())
  {
    this->OverlayLoader.SetRawGeometry(this->Loader.GetRawGeometry());
    read = this->OverlayLoader.OpenDICOMFolder(path, error) &&
      this->OverlayLoader.ReadDICOMSeries(this->OverlayLoader.GetDefaultSeries(), overlay, error);
  }
  else if (info.exists())
  {
    read = MedVisDataLoader::ReadVolumeFile(path, overlay, error);
  }
  else
  {
    error = QString("%1 does not exist").arg(path);
  }
  QApplication::restoreOverrideCursor();
  if (!read)
  {
    this->reportError(title, error);
    return false;
  }
  if (!this->OverlayPanel->setOverlay(overlay.Image, overlay.Name,
        overlay.Hounsfield ? QString("CT") : overlay.Modality, preset, error))
  {
    this->reportError(title, error);
    return false;
  }
  // What the mapper takes with an overlay: composite, MIP or MinIP (shaded or not).
  if (this->Mapper->GetBlendMode() > vtkVolumeMapper::MINIMUM_INTENSITY_BLEND)
  {
    this->setBlendMode(vtkVolumeMapper::COMPOSITE_BLEND);
  }
  this->statusBar()->showMessage(QString("overlay: %1").arg(overlay.Name), 4000);
  this->requestRender();
  return true;
}

bool MedVisViewerWindow::openPhantom(int size)
{
  MedVisVolume volume;
  QString error;
  if (!MedVisDataLoader::MakePhantom(size, volume, error))
  {
    this->reportError("Cannot build the phantom", error);
    return false;
  }
  this->DICOMSeries = -1;
  return this->takeVolume(volume);
}

void MedVisViewerWindow::setDefaultProperty(const MedVisVolume& volume)
{
  // A new volume starts from a clean mapper state: no window, no overrides, composite.
  this->Mapper->ResetWindow();
  this->Mapper->ClearBelowWindowOpacity();
  this->Mapper->ClearAboveWindowOpacity();
  this->Mapper->ClearBelowWindowColor();
  this->Mapper->ClearAboveWindowColor();
  this->Mapper->SetBlendMode(vtkVolumeMapper::COMPOSITE_BLEND);
  if (volume.Phantom)
  {
    // The project's look for the phantom (translucent soft tissue, lesions picked out, ivory bone).
    vtkMedVisHeadPhantomSource::ApplyCTProperty(this->Property);
    return;
  }
  // Real data: the preset a radiologist starts from for the modality, when presets are built in.
  const QString preset = volume.Hounsfield ? "CT-Bone"
    : volume.Modality == "MR"              ? "MR-Default"
                                           : "";
  QString error;
  if (!preset.isEmpty() && this->Presets.HasPreset(preset) &&
    this->Presets.Apply(preset, this->Property, this->Mapper, error))
  {
    return;
  }
  if (volume.Hounsfield)
  {
    vtkMedVisHeadPhantomSource::ApplyCTProperty(this->Property);
    return;
  }
  // Anything else: a grey ramp over the data range, the lowest fifth transparent.
  const double lo = this->DataRange[0], hi = this->DataRange[1];
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(lo, 0.0, 0.0, 0.0);
  color->AddRGBPoint(hi, 1.0, 1.0, 1.0);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(lo, 0.0);
  opacity->AddPoint(lo + 0.2 * (hi - lo), 0.0);
  opacity->AddPoint(hi, 0.3);
  this->Property->SetColor(color);
  this->Property->SetScalarOpacity(opacity);
  this->Property->SetInterpolationTypeToLinear();
  double spacing[3];
  volume.Image->GetSpacing(spacing);
  this->Property->SetScalarOpacityUnitDistance(std::min({ spacing[0], spacing[1], spacing[2] }));
}

bool MedVisViewerWindow::takeVolume(MedVisVolume& volume)
{
  this->Image = volume.Image;
  this->VolumeName = volume.Name;
  this->GeometryNote = volume.GeometryNote;
  this->GeometryLabel->setText(this->GeometryNote.isEmpty()
      ? QString()
      : QString("geometry: %1%2")
          .arg(this->Loader.GetRawGeometry() ? "raw slice stack: " : "", this->GeometryNote));
  this->GeometryLabel->setVisible(!this->GeometryNote.isEmpty());
  this->Image->GetScalarRange(this->DataRange);
  if (!(this->DataRange[1] > this->DataRange[0]))
  {
    this->DataRange[1] = this->DataRange[0] + 1.0;
  }
  this->clearLabels();         // a label map belongs to the volume it was opened over
  this->OverlayPanel->clear(); // and so does an overlay
  this->Mapper->SetInputData(this->Image);
  this->setDefaultProperty(volume);
  this->syncModeControls();
  this->Syncing = true;
  this->ShadingBox->setChecked(this->Property->GetShade() != 0);
  this->Syncing = false;
  this->Volume->VisibilityOn();
  this->Style->SetDataRange(this->DataRange);

  MedVisHistogram histogram;
  histogram.Compute(this->Image, 256);
  this->Editor->setHistogram(histogram);
  this->Editor->setFunctions(
    this->Property->GetRGBTransferFunction(0), this->Property->GetScalarOpacity(0));

  double bounds[6];
  this->Image->GetBounds(bounds);
  this->ClipPlanes->RemoveAllPlanes();
  this->ClipPlanes->SetBounds(bounds);
  this->Slices->SetInput(this->Image);
  this->Syncing = true;
  for (QSlider* slider : this->SliceSliders)
  {
    slider->setValue(SliderSteps / 2);
  }
  this->FollowBox->setChecked(false);
  this->Syncing = false;
  if (volume.SliceWindow > 0.0)
  {
    this->setSliceWindowLevel(volume.SliceWindow, volume.SliceLevel);
  }
  else if (volume.Hounsfield)
  {
    this->setSliceWindowLevel(400.0, 40.0); // soft tissue
  }
  else
  {
    this->setSliceWindowLevel(
      this->DataRange[1] - this->DataRange[0], 0.5 * (this->DataRange[0] + this->DataRange[1]));
  }

  this->setWindowTitle(QString("MedVis Viewer — %1").arg(this->VolumeName));
  this->updateWindowLevelDisplay();
  this->resetCamera(Anterior);
  return true;
}

bool MedVisViewerWindow::loadMesh(const QString& path)
{
  QString error;
  vtkSmartPointer<vtkPolyData> mesh = MedVisDataLoader::ReadMesh(path, error);
  if (!mesh)
  {
    this->reportError("Cannot load the mesh", error);
    return false;
  }
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(mesh);
  mapper->ScalarVisibilityOff();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(0.35, 0.75, 0.95);
  actor->GetProperty()->SetSpecular(0.3);
  actor->PickableOff();
  this->Renderer->AddActor(actor);
  this->Meshes.push_back(actor);
  this->requestRender();
  return true;
}

//------------------------------------------------------------------------------
void MedVisViewerWindow::setBlendMode(int mode)
{
  if (mode < vtkVolumeMapper::COMPOSITE_BLEND || mode > vtkVolumeMapper::ADDITIVE_BLEND)
  {
    return;
  }
  if (this->hasOverlay() && mode > vtkVolumeMapper::MINIMUM_INTENSITY_BLEND)
  {
    this->reportError("Cannot change the mode",
      "With an overlay the mapper blends by composite, MIP or MinIP only.");
    this->syncModeControls();
    return;
  }
  this->Mapper->SetBlendMode(mode);
  this->syncModeControls();
  this->updateWindowLevelDisplay();
  this->requestRender();
}

int MedVisViewerWindow::blendMode() const
{
  return this->Mapper->GetBlendMode();
}

void MedVisViewerWindow::syncModeControls()
{
  this->Syncing = true;
  const int mode = this->Mapper->GetBlendMode();
  if (mode >= 0 && mode < static_cast<int>(this->ModeActions.size()))
  {
    this->ModeActions[mode]->setChecked(true);
    this->ModeBox->setCurrentIndex(mode);
  }
  this->Syncing = false;
}

bool MedVisViewerWindow::applyPreset(const QString& name)
{
  QString error;
  if (!this->Presets.Apply(name, this->Property, this->Mapper, error))
  {
    this->reportError("Cannot apply the preset", error);
    return false;
  }
  if (this->hasOverlay())
  {
    // What the mapper takes with an overlay: composite, MIP or MinIP (shaded or not).
    if (this->Mapper->GetBlendMode() > vtkVolumeMapper::MINIMUM_INTENSITY_BLEND)
    {
      this->Mapper->SetBlendMode(vtkVolumeMapper::COMPOSITE_BLEND);
    }
  }
  // The preset may have replaced the function objects: edit the ones the property holds now.
  this->Editor->setFunctions(
    this->Property->GetRGBTransferFunction(0), this->Property->GetScalarOpacity(0));
  this->LabelPanel->refresh();
  this->syncModeControls();
  this->updateWindowLevelDisplay();
  this->Syncing = true;
  this->ShadingBox->setChecked(this->Property->GetShade() != 0);
  this->Syncing = false;
  this->statusBar()->showMessage(QString("preset: %1").arg(name), 4000);
  this->requestRender();
  return true;
}

void MedVisViewerWindow::setShading(bool on)
{
  this->Property->SetShade(on ? 1 : 0); // (with an overlay too: each input its own switch)
  this->Syncing = true;
  this->ShadingBox->setChecked(on);
  this->Syncing = false;
  this->requestRender();
}

void MedVisViewerWindow::setWindowLevel(double window, double level)
{
  if (!(window > 0.0))
  {
    return;
  }
  this->Mapper->SetWindowLevel(window, level);
  this->updateWindowLevelDisplay();
  this->requestRender();
}

void MedVisViewerWindow::resetWindowLevel()
{
  this->Mapper->ResetWindow();
  this->updateWindowLevelDisplay();
  this->requestRender();
}

void MedVisViewerWindow::onWindowLevelEdited()
{
  if (!this->Syncing)
  {
    this->setWindowLevel(this->WindowBox->value(), this->LevelBox->value());
  }
}

void MedVisViewerWindow::currentWindow(double window[2]) const
{
  // The mapper's own definition (the window set, or the functions' shared range).
  if (!this->Mapper->GetEffectiveWindow(this->Property, window))
  {
    window[0] = 0.0;
    window[1] = 1.0;
  }
}

QString MedVisViewerWindow::overlayText() const
{
  return QString::fromUtf8(this->Overlay->GetInput() ? this->Overlay->GetInput() : "");
}

QString MedVisViewerWindow::statusText() const
{
  return this->WindowLevelLabel->text() + " | " + this->FrameLabel->text() + " | " +
    this->CounterLabel->text();
}

void MedVisViewerWindow::updateWindowLevelDisplay()
{
  double window[2];
  this->currentWindow(window);
  const double width = window[1] - window[0];
  const double level = 0.5 * (window[0] + window[1]);
  const int mode = this->Mapper->GetBlendMode();
  const QString text = QString("W %1  L %2\n%3")
                         .arg(width, 0, 'f', 0)
                         .arg(level, 0, 'f', 0)
                         .arg(mode >= 0 && mode < 5 ? ModeNames[mode] : "?");
  this->Overlay->SetInput(text.toUtf8().constData());
  this->WindowLevelLabel->setText(
    QString("W/L %1 / %2").arg(width, 0, 'f', 1).arg(level, 0, 'f', 1));
  this->Syncing = true;
  this->WindowBox->setValue(width);
  this->LevelBox->setValue(level);
  this->Syncing = false;
  this->Editor->setWindow(window[0], window[1]);
}

void MedVisViewerWindow::setSliceWindowLevel(double window, double level)
{
  if (!(window > 0.0))
  {
    return;
  }
  this->Slices->SetWindowLevel(window, level);
  this->Syncing = true;
  this->SliceWindowBox->setValue(window);
  this->SliceLevelBox->setValue(level);
  this->Syncing = false;
  this->requestRender();
}

void MedVisViewerWindow::updateStatus()
{
  this->FrameLabel->setText(QString("frame %1 ms").arg(this->LastFrameSeconds * 1000.0, 0, 'f', 0));
  this->CounterLabel->setText(QString("uploads: volume %1, TF %2, planes %3; shaders %4")
                                .arg(this->Mapper->GetVolumeUploadCount())
                                .arg(this->Mapper->GetTransferFunctionUploadCount())
                                .arg(this->Mapper->GetClippingPlaneUploadCount())
                                .arg(this->Mapper->GetShaderBuildCount()));
}

void MedVisViewerWindow::onStyleWindowLevel(vtkObject*, unsigned long, void*)
{
  // Called for each drag step, before the interactor renders.
  this->updateWindowLevelDisplay();
}

void MedVisViewerWindow::onRenderEvent(vtkObject*, unsigned long event, void*)
{
  if (event == vtkCommand::StartEvent)
  {
    // The overlay scales with the view (15 points at 480 pixels high).
    const int height = this->RenderWindow->GetSize()[1];
    this->Overlay->GetTextProperty()->SetFontSize(std::min(std::max(height / 32, 9), 28));
    this->FrameTimer.start();
    return;
  }
  this->LastFrameSeconds =
    this->FrameTimer.isValid() ? this->FrameTimer.nsecsElapsed() * 1e-9 : 0.0;
  ++this->RenderCount;
  this->updateStatus();
}

//------------------------------------------------------------------------------
void MedVisViewerWindow::resetCamera(int view)
{
  if (!this->Image)
  {
    return;
  }
  double bounds[6];
  this->Image->GetBounds(bounds);
  const double centre[3] = { 0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]),
    0.5 * (bounds[4] + bounds[5]) };
  vtkCamera* camera = this->Renderer->GetActiveCamera();
  camera->SetFocalPoint(centre);
  // Patient coordinates (DICOM LPS, the phantom alike): x to the patient's left, y posterior,
  // z to the head. Anterior: looking from the front, head up, patient's left on screen right.
  switch (view)
  {
    case LeftLateral:
      camera->SetPosition(centre[0] + 1.0, centre[1], centre[2]);
      camera->SetViewUp(0.0, 0.0, 1.0);
      break;
    case Superior:
      camera->SetPosition(centre[0], centre[1], centre[2] + 1.0);
      camera->SetViewUp(0.0, -1.0, 0.0);
      break;
    default:
      camera->SetPosition(centre[0], centre[1] - 1.0, centre[2]);
      camera->SetViewUp(0.0, 0.0, 1.0);
      break;
  }
  camera->SetViewAngle(30.0);
  this->Renderer->ResetCamera(bounds);
  camera->Zoom(1.2);
  this->requestRender();
}

int MedVisViewerWindow::addClipPlane()
{
  if (!this->Image)
  {
    this->reportError("No volume", "Load a volume before adding a clip plane.");
    return -1;
  }
  double bounds[6];
  this->Image->GetBounds(bounds);
  const double centre[3] = { 0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]),
    0.5 * (bounds[4] + bounds[5]) };
  // Facing the viewer: the kept side is away from the camera, so the cut face shows.
  double direction[3];
  this->Renderer->GetActiveCamera()->GetDirectionOfProjection(direction);
  const int index = this->ClipPlanes->AddPlane(centre, direction);
  return index;
}

void MedVisViewerWindow::removeActiveClipPlane()
{
  this->ClipPlanes->RemovePlane(this->ClipPlanes->GetActivePlane());
}

void MedVisViewerWindow::setCutAway(bool cutAway)
{
  this->ClipPlanes->SetCutAway(cutAway);
  this->Syncing = true;
  this->CutAwayBox->setChecked(cutAway);
  this->CutAwayAction->setChecked(cutAway);
  this->Syncing = false;
}

void MedVisViewerWindow::setSlicesVisible(bool visible)
{
  this->Slices->SetVisible(visible);
  this->Syncing = true;
  this->SlicesBox->setChecked(visible);
  this->SlicesAction->setChecked(visible);
  this->Syncing = false;
  this->requestRender();
}

void MedVisViewerWindow::setSlicePosition(int axis, double fraction)
{
  if (axis < 0 || axis > 2)
  {
    return;
  }
  this->Slices->SetPosition(axis, fraction);
  this->Syncing = true;
  this->SliceSliders[axis]->setValue(static_cast<int>(std::lround(fraction * SliderSteps)));
  this->Syncing = false;
  this->requestRender();
}

void MedVisViewerWindow::setSlicesFollowClipPlane(bool follow)
{
  if (follow)
  {
    if (!this->ClipPlanes->GetPlane(this->ClipPlanes->GetActivePlane()))
    {
      this->reportError("No clip plane", "Add a clip plane for the reslice planes to follow.");
      follow = false;
    }
  }
  if (!follow)
  {
    this->Slices->StopFollowing();
  }
  this->Syncing = true;
  this->FollowBox->setChecked(follow);
  this->Syncing = false;
  for (QSlider* slider : this->SliceSliders)
  {
    slider->setEnabled(!follow);
  }
  if (follow)
  {
    this->Slices->FollowPlane(
      this->ClipPlanes->GetPlane(this->ClipPlanes->GetActivePlane())->GetOrigin(),
      this->ClipPlanes->GetPlane(this->ClipPlanes->GetActivePlane())->GetNormal());
  }
  this->requestRender();
}

void MedVisViewerWindow::syncSlicesToClipPlane()
{
  if (!this->FollowBox->isChecked())
  {
    return;
  }
  vtkPlane* plane = this->ClipPlanes->GetPlane(this->ClipPlanes->GetActivePlane());
  if (plane)
  {
    this->Slices->FollowPlane(plane->GetOrigin(), plane->GetNormal());
  }
  else
  {
    this->setSlicesFollowClipPlane(false);
  }
}

//------------------------------------------------------------------------------
void MedVisViewerWindow::requestRender()
{
  if (this->RenderPending)
  {
    return;
  }
  this->RenderPending = true;
  QTimer::singleShot(0, this,
    [this]()
    {
      if (!this->RenderPending)
      {
        return; // renderNow() came first
      }
      this->RenderPending = false;
      this->Renderer->ResetCameraClippingRange();
      this->RenderWindow->Render();
    });
}

double MedVisViewerWindow::renderNow()
{
  this->RenderPending = false;
  this->Renderer->ResetCameraClippingRange();
  this->RenderWindow->Render();
  return this->LastFrameSeconds;
}

bool MedVisViewerWindow::saveScreenshot(const QString& path)
{
  QString error;
  this->renderNow();
  if (!medvis::SaveRenderWindowPNG(this->RenderWindow, path, error))
  {
    this->reportError("Cannot save the screenshot", error);
    return false;
  }
  return true;
}

bool MedVisViewerWindow::saveWindowScreenshot(const QString& path)
{
  QString error;
  this->renderNow(); // the widget grab shows the last VTK frame: make it the current state
  if (!medvis::SaveWidgetPNG(this, path, error))
  {
    this->reportError("Cannot save the screenshot", error);
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
void MedVisViewerWindow::onOpenFolder()
{
  const QString folder = QFileDialog::getExistingDirectory(this, "Open a DICOM folder");
  if (!folder.isEmpty() && this->openDICOMFolder(folder))
  {
    this->requestRender();
  }
}

void MedVisViewerWindow::onOpenFile()
{
  const QString path = QFileDialog::getOpenFileName(this, "Open a volume", QString(),
    "Volumes (*.vti *.mha *.mhd *.nrrd *.nhdr *.nii *.nii.gz);;All files (*)");
  if (!path.isEmpty() && this->openVolumeFile(path))
  {
    this->requestRender();
  }
}

void MedVisViewerWindow::onOpenLabels()
{
  const QString path = QFileDialog::getOpenFileName(this, "Open a label map over the volume",
    QString(), "Label maps (*.nii *.nii.gz *.nrrd *.nhdr *.vti *.mha *.mhd);;All files (*)");
  if (!path.isEmpty() && this->openLabelFile(path))
  {
    this->requestRender();
  }
}

void MedVisViewerWindow::onOpenOverlayFolder()
{
  const QString folder = QFileDialog::getExistingDirectory(this, "Open an overlay DICOM folder");
  if (!folder.isEmpty() && this->openOverlay(folder))
  {
    this->requestRender();
  }
}

void MedVisViewerWindow::onOpenOverlayFile()
{
  const QString path = QFileDialog::getOpenFileName(this, "Open an overlay volume", QString(),
    "Volumes (*.vti *.mha *.mhd *.nrrd *.nhdr *.nii *.nii.gz);;All files (*)");
  if (!path.isEmpty() && this->openOverlay(path))
  {
    this->requestRender();
  }
}

void MedVisViewerWindow::onLoadMesh()
{
  const QString path = QFileDialog::getOpenFileName(
    this, "Load a surface mesh", QString(), "Meshes (*.stl *.obj *.ply);;All files (*)");
  if (!path.isEmpty())
  {
    this->loadMesh(path);
  }
}

void MedVisViewerWindow::onSaveScreenshot()
{
  QString path = QFileDialog::getSaveFileName(
    this, "Save a screenshot of the 3D view", "medvis-screenshot.png", "PNG images (*.png)");
  if (path.isEmpty())
  {
    return;
  }
  if (!path.endsWith(".png", Qt::CaseInsensitive))
  {
    path += ".png";
  }
  if (this->saveScreenshot(path))
  {
    this->statusBar()->showMessage(QString("saved %1").arg(path), 4000);
  }
}

void MedVisViewerWindow::onAbout()
{
  QMessageBox::about(this, "MedVis Viewer",
    "<p><b>MedVis Viewer</b>: volume rendering with vtkMedVisRaycastMapper.</p>"
    "<p>Left drag: rotate. Middle drag (or Shift+left): pan. Wheel: zoom. "
    "Right drag: window/level (horizontal = width, vertical = level).</p>"
    "<p>Clip planes: drag the plane's normal arrow or its centre.</p>");
}

#include "MedVisOverlayPanel.h"

#include "MedVisPresetAdapter.h"

#include "vtkColorTransferFunction.h"
#include "vtkImageData.h"
#include "vtkMedVisRaycastMapper.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkVolumeProperty.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSlider>

#include <algorithm>
#include <cmath>

namespace
{
constexpr int OverlayInput = 1; // the mapper's overlay input the panel drives
constexpr int SliderSteps = 100;
}

MedVisOverlayPanel::MedVisOverlayPanel(
  vtkMedVisRaycastMapper* mapper, MedVisPresetAdapter* presets, QWidget* parent)
  : QWidget(parent)
  , Mapper(mapper)
  , Presets(presets)
{
  auto* form = new QFormLayout(this);
  form->setContentsMargins(0, 0, 0, 0);
  auto* buttons = new QHBoxLayout;
  auto* folder = new QPushButton("Open folder...", this);
  auto* file = new QPushButton("Open file...", this);
  this->RemoveButton = new QPushButton("Remove", this);
  connect(folder, &QPushButton::clicked, this, &MedVisOverlayPanel::openFolderRequested);
  connect(file, &QPushButton::clicked, this, &MedVisOverlayPanel::openFileRequested);
  connect(this->RemoveButton, &QPushButton::clicked, this,
    [this]()
    {
      this->clear();
      emit this->overlayChanged();
    });
  buttons->addWidget(folder);
  buttons->addWidget(file);
  buttons->addWidget(this->RemoveButton);
  form->addRow(buttons);
  this->NameLabel = new QLabel(this);
  form->addRow(this->NameLabel);

  this->PresetBox = new QComboBox(this);
  for (int i = 0; this->Presets && i < this->Presets->GetNumberOfPresets(); ++i)
  {
    this->PresetBox->addItem(this->Presets->GetName(i));
  }
  connect(this->PresetBox, QOverload<int>::of(&QComboBox::currentIndexChanged), this,
    [this](int)
    {
      if (this->Syncing || !this->hasOverlay())
      {
        return;
      }
      QString error;
      if (this->setPreset(this->PresetBox->currentText(), error))
      {
        emit this->overlayChanged();
      }
    });
  form->addRow("Preset", this->PresetBox);
  this->WindowBox = new QDoubleSpinBox(this);
  this->WindowBox->setRange(1e-3, 1e7);
  this->WindowBox->setDecimals(1);
  this->LevelBox = new QDoubleSpinBox(this);
  this->LevelBox->setRange(-1e7, 1e7);
  this->LevelBox->setDecimals(1);
  connect(this->WindowBox, &QDoubleSpinBox::editingFinished, this,
    &MedVisOverlayPanel::onWindowLevelEdited);
  connect(this->LevelBox, &QDoubleSpinBox::editingFinished, this,
    &MedVisOverlayPanel::onWindowLevelEdited);
  form->addRow("Window", this->WindowBox);
  form->addRow("Level", this->LevelBox);
  this->OpacitySlider = new QSlider(Qt::Horizontal, this);
  this->OpacitySlider->setRange(0, SliderSteps);
  this->OpacitySlider->setValue(SliderSteps);
  connect(this->OpacitySlider, &QSlider::valueChanged, this,
    [this](int v)
    {
      if (!this->Syncing && this->hasOverlay())
      {
        this->setOpacity(static_cast<double>(v) / SliderSteps);
        emit this->overlayChanged();
      }
    });
  form->addRow("Opacity", this->OpacitySlider);
  this->ShadingBox = new QCheckBox("Shaded", this);
  connect(this->ShadingBox, &QCheckBox::toggled, this,
    [this](bool on)
    {
      if (!this->Syncing && this->hasOverlay())
      {
        this->setShading(on);
        emit this->overlayChanged();
      }
    });
  form->addRow(this->ShadingBox);
  this->Property->SetScalarOpacity(this->ScaledOpacity);
  this->syncControls();
}

MedVisOverlayPanel::~MedVisOverlayPanel() = default;

vtkVolumeProperty* MedVisOverlayPanel::property() const
{
  return this->Property;
}

bool MedVisOverlayPanel::setOverlay(vtkImageData* image, const QString& name,
  const QString& modality, const QString& preset, QString& error)
{
  this->clear();
  if (!image || !image->GetPointData() || image->GetNumberOfScalarComponents() != 1)
  {
    error = "the overlay needs one scalar component";
    return false;
  }
  this->Image = image;
  this->Name = name;
  this->Opacity = 1.0;
  // The preset asked for, else the modality's: MR-Angio picks out the brightest MR values in red,
  // a PET-like look; CT-Bone for CT.
  QString chosen = preset;
  if (chosen.isEmpty() && this->Presets && this->Presets->IsAvailable())
  {
    chosen = modality == "CT" ? "CT-Bone" : "MR-Angio";
  }
  if (!chosen.isEmpty())
  {
    if (!this->setPreset(chosen, error))
    {
      this->clear();
      return false;
    }
  }
  else
  {
    // No presets built in: a red ramp over the data range, its lowest half transparent.
    double range[2];
    image->GetScalarRange(range);
    vtkNew<vtkColorTransferFunction> color;
    color->AddRGBPoint(range[0], 0.5, 0.0, 0.0);
    color->AddRGBPoint(range[1], 1.0, 0.9, 0.6);
    this->Property->SetColor(color);
    this->PresetOpacity->RemoveAllPoints();
    this->PresetOpacity->AddPoint(range[0], 0.0);
    this->PresetOpacity->AddPoint(0.5 * (range[0] + range[1]), 0.0);
    this->PresetOpacity->AddPoint(range[1], 0.8);
    this->Property->SetInterpolationTypeToLinear();
    this->Mapper->ResetOverlayWindow(OverlayInput);
    this->Preset.clear();
  }
  this->Shading = false; // a new overlay opens unshaded (the switch turns it on)
  this->Property->SetShade(0);
  this->applyOpacity();
  this->Mapper->SetOverlayInputData(OverlayInput, image);
  this->Mapper->SetOverlayProperty(OverlayInput, this->Property);
  this->Mapper->SetOverlayMatrix(OverlayInput, nullptr); // one patient frame: identity
  this->syncControls();
  return true;
}

void MedVisOverlayPanel::clear()
{
  this->Mapper->RemoveOverlay(OverlayInput);
  this->Image = nullptr;
  this->Name.clear();
  this->Preset.clear();
  this->Opacity = 1.0;
  this->syncControls();
}

bool MedVisOverlayPanel::setPreset(const QString& name, QString& error)
{
  if (!this->Presets || !this->Presets->HasPreset(name))
  {
    error = QString("no preset named \"%1\"").arg(name);
    return false;
  }
  // Through a scratch mapper: the preset's window lands there and goes on as the overlay's.
  vtkNew<vtkMedVisRaycastMapper> scratch;
  if (!this->Presets->Apply(name, this->Property, scratch, error))
  {
    return false;
  }
  this->Preset = name;
  this->PresetOpacity->DeepCopy(this->Property->GetScalarOpacity());
  this->Property->SetScalarOpacity(this->ScaledOpacity);
  this->Property->SetShade(this->Shading ? 1 : 0); // (presets do not shade: the switch does)
  if (scratch->GetWindowIsSet())
  {
    double w[2];
    scratch->GetWindow(w);
    this->Mapper->SetOverlayWindow(OverlayInput, w[0], w[1]);
  }
  else
  {
    this->Mapper->ResetOverlayWindow(OverlayInput);
  }
  this->applyOpacity();
  this->syncControls();
  return true;
}

bool MedVisOverlayPanel::setWindowLevel(double window, double level)
{
  if (!this->hasOverlay() || !(window > 0.0) || !std::isfinite(level))
  {
    return false;
  }
  this->Mapper->SetOverlayWindow(OverlayInput, level - 0.5 * window, level + 0.5 * window);
  this->syncControls();
  return true;
}

void MedVisOverlayPanel::window(double window[2]) const
{
  if (!this->Mapper->GetOverlayWindow(OverlayInput, window))
  {
    window[0] = 0.0;
    window[1] = 1.0;
  }
}

void MedVisOverlayPanel::setOpacity(double factor)
{
  this->Opacity = std::min(1.0, std::max(0.0, factor));
  this->applyOpacity();
  this->syncControls();
}

void MedVisOverlayPanel::setShading(bool on)
{
  this->Shading = on;
  this->Property->SetShade(on ? 1 : 0);
  this->syncControls();
}

void MedVisOverlayPanel::applyOpacity()
{
  // The preset's nodes, their opacities times the factor (midpoints and sharpness kept).
  this->ScaledOpacity->RemoveAllPoints();
  this->ScaledOpacity->SetClamping(this->PresetOpacity->GetClamping());
  for (int i = 0; i < this->PresetOpacity->GetSize(); ++i)
  {
    double node[4];
    this->PresetOpacity->GetNodeValue(i, node);
    this->ScaledOpacity->AddPoint(node[0], node[1] * this->Opacity, node[2], node[3]);
  }
}

void MedVisOverlayPanel::onWindowLevelEdited()
{
  if (!this->Syncing && this->setWindowLevel(this->WindowBox->value(), this->LevelBox->value()))
  {
    emit this->overlayChanged();
  }
}

void MedVisOverlayPanel::syncControls()
{
  this->Syncing = true;
  const bool on = this->hasOverlay();
  this->NameLabel->setText(on ? this->Name : QString("no overlay (File > Open overlay...)"));
  this->PresetBox->setEnabled(on && this->PresetBox->count() > 0);
  this->WindowBox->setEnabled(on);
  this->LevelBox->setEnabled(on);
  this->OpacitySlider->setEnabled(on);
  this->ShadingBox->setEnabled(on);
  this->ShadingBox->setChecked(this->Shading);
  this->RemoveButton->setEnabled(on);
  const int index = this->PresetBox->findText(this->Preset);
  if (index >= 0)
  {
    this->PresetBox->setCurrentIndex(index);
  }
  if (on)
  {
    double w[2];
    this->window(w);
    this->WindowBox->setValue(w[1] - w[0]);
    this->LevelBox->setValue(0.5 * (w[0] + w[1]));
  }
  this->OpacitySlider->setValue(static_cast<int>(std::lround(this->Opacity * SliderSteps)));
  this->Syncing = false;
}

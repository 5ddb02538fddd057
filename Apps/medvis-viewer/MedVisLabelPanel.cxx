#include "MedVisLabelPanel.h"

#include "vtkMedVisLabelPalette.h"
#include "vtkVolumeProperty.h"

#include <QCheckBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QSlider>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace
{
constexpr int SliderSteps = 100;
}

MedVisLabelPanel::MedVisLabelPanel(QWidget* parent)
  : QWidget(parent)
{
  this->Layout = new QVBoxLayout(this);
  this->Layout->setContentsMargins(0, 0, 0, 0);
  this->Empty = new QLabel("no label map (File > Open label map...)", this);
  this->Layout->addWidget(this->Empty);
}

void MedVisLabelPanel::clear()
{
  for (Row& row : this->Rows)
  {
    delete row.Widget;
  }
  this->Rows.clear();
  this->Property = nullptr;
  this->Empty->show();
}

void MedVisLabelPanel::setLabels(
  vtkVolumeProperty* property, const std::vector<int>& labels, double lo, double hi)
{
  this->clear();
  this->Property = property;
  this->Empty->setVisible(labels.empty());
  for (int label : labels)
  {
    Row row;
    row.Label = label;
    double rgb[3];
    vtkMedVisLabelPalette::GetColor(label, rgb);
    row.Color = QColor::fromRgbF(rgb[0], rgb[1], rgb[2]);
    row.Widget = new QWidget(this);
    auto* line = new QHBoxLayout(row.Widget);
    line->setContentsMargins(0, 0, 0, 0);
    row.Swatch = new QLabel(row.Widget);
    row.Swatch->setFixedSize(16, 16);
    row.Swatch->setStyleSheet(
      QString("background-color: %1; border: 1px solid black;").arg(row.Color.name()));
    row.Visible = new QCheckBox(QString("label %1").arg(label), row.Widget);
    row.Visible->setChecked(true);
    row.Opacity = new QSlider(Qt::Horizontal, row.Widget);
    row.Opacity->setRange(0, SliderSteps);
    row.Opacity->setValue(SliderSteps);
    row.Opacity->setToolTip("opacity: the volume's opacity times this factor");
    line->addWidget(row.Swatch);
    line->addWidget(row.Visible);
    line->addWidget(row.Opacity, 1);
    this->Layout->addWidget(row.Widget);
    vtkMedVisLabelPalette::SetColor(property, label, lo, hi);
    this->Rows.push_back(row);
    connect(row.Visible, &QCheckBox::toggled, this,
      [this, label](bool on)
      {
        if (!this->Syncing)
        {
          this->setLabelVisible(label, on);
        }
      });
    connect(row.Opacity, &QSlider::valueChanged, this,
      [this, label](int v)
      {
        if (!this->Syncing)
        {
          this->setLabelOpacity(label, static_cast<double>(v) / SliderSteps);
        }
      });
  }
  this->refresh();
}

std::vector<int> MedVisLabelPanel::labels() const
{
  std::vector<int> out;
  for (const Row& row : this->Rows)
  {
    out.push_back(row.Label);
  }
  return out;
}

const MedVisLabelPanel::Row* MedVisLabelPanel::find(int label) const
{
  for (const Row& row : this->Rows)
  {
    if (row.Label == label)
    {
      return &row;
    }
  }
  return nullptr;
}

void MedVisLabelPanel::apply(const Row& row)
{
  const double factor =
    row.Visible->isChecked() ? static_cast<double>(row.Opacity->value()) / SliderSteps : 0.0;
  vtkMedVisLabelPalette::SetOpacity(this->Property, row.Label, factor);
}

bool MedVisLabelPanel::setLabelVisible(int label, bool visible)
{
  const Row* row = this->find(label);
  if (!row)
  {
    return false;
  }
  this->Syncing = true;
  row->Visible->setChecked(visible);
  this->Syncing = false;
  this->apply(*row);
  emit labelsChanged();
  return true;
}

bool MedVisLabelPanel::setLabelOpacity(int label, double opacity)
{
  const Row* row = this->find(label);
  if (!row)
  {
    return false;
  }
  this->Syncing = true;
  row->Opacity->setValue(
    static_cast<int>(std::lround(std::min(1.0, std::max(0.0, opacity)) * SliderSteps)));
  this->Syncing = false;
  this->apply(*row);
  emit labelsChanged();
  return true;
}

bool MedVisLabelPanel::isLabelVisible(int label) const
{
  const Row* row = this->find(label);
  return row && row->Visible->isChecked();
}

double MedVisLabelPanel::labelOpacity(int label) const
{
  const Row* row = this->find(label);
  return row ? static_cast<double>(row->Opacity->value()) / SliderSteps : 0.0;
}

QColor MedVisLabelPanel::swatchColor(int label) const
{
  const Row* row = this->find(label);
  return row ? row->Color : QColor(Qt::black);
}

void MedVisLabelPanel::refresh()
{
  if (!this->Property)
  {
    return;
  }
  for (const Row& row : this->Rows)
  {
    this->apply(row);
  }
}

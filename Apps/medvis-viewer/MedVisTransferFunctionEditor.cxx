#include "MedVisTransferFunctionEditor.h"

#include "MedVisHistogram.h"

#include "vtkColorTransferFunction.h"
#include "vtkPiecewiseFunction.h"

#include <QColorDialog>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>

#include <algorithm>
#include <cmath>

namespace
{
constexpr double PickRadius = 7.0;
constexpr double BarHeight = 16.0;
constexpr double MarkerHeight = 9.0;
}

MedVisTransferFunctionEditor::MedVisTransferFunctionEditor(QWidget* parent)
  : QWidget(parent)
{
  this->setMouseTracking(false);
  this->setToolTip("Opacity: click to add, drag to move, right-click to remove.\n"
                   "Colour bar: drag a marker, double-click it to change its colour, "
                   "double-click the bar to add one, right-click to remove.");
}

void MedVisTransferFunctionEditor::setHistogram(const MedVisHistogram& histogram)
{
  this->Bins.resize(histogram.GetNumberOfBins());
  for (int b = 0; b < histogram.GetNumberOfBins(); ++b)
  {
    this->Bins[b] = histogram.GetCount(b);
  }
  this->LargestBin = histogram.GetLargestCount();
  this->AxisRange[0] = histogram.GetMinimum();
  this->AxisRange[1] = histogram.GetMaximum();
  if (!(this->AxisRange[1] > this->AxisRange[0]))
  {
    this->AxisRange[1] = this->AxisRange[0] + 1.0;
  }
  this->update();
}

void MedVisTransferFunctionEditor::setFunctions(
  vtkColorTransferFunction* color, vtkPiecewiseFunction* opacity)
{
  this->Color = color;
  this->Opacity = opacity;
  this->DragOpacity = this->DragColor = -1;
  this->updateDomain();
  this->update();
}

void MedVisTransferFunctionEditor::updateDomain()
{
  // The shared domain of both functions, as vtkMedVisRaycastMapper takes it (their union).
  double lo = 1e300, hi = -1e300;
  if (this->Color && this->Color->GetSize() > 0)
  {
    const double* r = this->Color->GetRange();
    lo = std::min(lo, r[0]);
    hi = std::max(hi, r[1]);
  }
  if (this->Opacity && this->Opacity->GetSize() > 0)
  {
    const double* r = this->Opacity->GetRange();
    lo = std::min(lo, r[0]);
    hi = std::max(hi, r[1]);
  }
  if (lo > hi)
  {
    lo = 0.0;
    hi = 1.0;
  }
  this->Domain[0] = lo;
  this->Domain[1] = hi > lo ? hi : lo + 1.0;
}

void MedVisTransferFunctionEditor::setWindow(double lo, double hi)
{
  if (hi > lo)
  {
    this->Window[0] = lo;
    this->Window[1] = hi;
    this->update();
  }
}

QRectF MedVisTransferFunctionEditor::plotRect() const
{
  return QRectF(8.0, 6.0, std::max(10.0, this->width() - 16.0),
    std::max(10.0, this->height() - 6.0 - BarHeight - MarkerHeight - 24.0));
}

QRectF MedVisTransferFunctionEditor::colorBarRect() const
{
  const QRectF plot = this->plotRect();
  return QRectF(plot.left(), plot.bottom() + 4.0, plot.width(), BarHeight);
}

double MedVisTransferFunctionEditor::valueToX(double v) const
{
  const QRectF r = this->plotRect();
  return r.left() +
    (v - this->AxisRange[0]) / (this->AxisRange[1] - this->AxisRange[0]) * r.width();
}

double MedVisTransferFunctionEditor::xToValue(double x) const
{
  const QRectF r = this->plotRect();
  return this->AxisRange[0] +
    (x - r.left()) / r.width() * (this->AxisRange[1] - this->AxisRange[0]);
}

double MedVisTransferFunctionEditor::opacityToY(double a) const
{
  const QRectF r = this->plotRect();
  return r.bottom() - std::sqrt(std::min(std::max(a, 0.0), 1.0)) * r.height();
}

double MedVisTransferFunctionEditor::yToOpacity(double y) const
{
  const QRectF r = this->plotRect();
  const double s = std::min(std::max((r.bottom() - y) / r.height(), 0.0), 1.0);
  return s * s;
}

double MedVisTransferFunctionEditor::functionToValue(double f) const
{
  return this->Window[0] +
    (f - this->Domain[0]) / (this->Domain[1] - this->Domain[0]) *
    (this->Window[1] - this->Window[0]);
}

double MedVisTransferFunctionEditor::valueToFunction(double v) const
{
  return this->Domain[0] +
    (v - this->Window[0]) / (this->Window[1] - this->Window[0]) *
    (this->Domain[1] - this->Domain[0]);
}

int MedVisTransferFunctionEditor::opacityPointCount() const
{
  return this->Opacity ? this->Opacity->GetSize() : 0;
}

bool MedVisTransferFunctionEditor::opacityPoint(int i, double& value, double& opacity) const
{
  if (i < 0 || i >= this->opacityPointCount())
  {
    return false;
  }
  double node[4];
  this->Opacity->GetNodeValue(i, node);
  value = this->functionToValue(node[0]);
  opacity = node[1];
  return true;
}

QPointF MedVisTransferFunctionEditor::opacityPointPosition(int i) const
{
  double value = 0, opacity = 0;
  if (!this->opacityPoint(i, value, opacity))
  {
    return QPointF(-1, -1);
  }
  return QPointF(this->valueToX(value), this->opacityToY(opacity));
}

bool MedVisTransferFunctionEditor::moveOpacityPoint(int i, double value, double opacity)
{
  const int n = this->opacityPointCount();
  if (i < 0 || i >= n)
  {
    return false;
  }
  double node[4];
  this->Opacity->GetNodeValue(i, node);
  // End points keep their x (the domain); inner points stay strictly between their neighbours,
  // so that indices do not change under the mouse.
  if (i > 0 && i < n - 1)
  {
    double prev[4], next[4];
    this->Opacity->GetNodeValue(i - 1, prev);
    this->Opacity->GetNodeValue(i + 1, next);
    const double eps = 1e-6 * (this->Domain[1] - this->Domain[0]);
    node[0] = std::min(std::max(this->valueToFunction(value), prev[0] + eps), next[0] - eps);
  }
  node[1] = std::min(std::max(opacity, 0.0), 1.0);
  this->Opacity->SetNodeValue(i, node);
  this->update();
  emit functionsChanged();
  return true;
}

int MedVisTransferFunctionEditor::addOpacityPoint(double value, double opacity)
{
  if (!this->Opacity)
  {
    return -1;
  }
  const double f = this->valueToFunction(value);
  if (!(f > this->Domain[0] && f < this->Domain[1]))
  {
    return -1; // outside the functions' domain: the end points own that
  }
  const int index = this->Opacity->AddPoint(f, std::min(std::max(opacity, 0.0), 1.0));
  this->update();
  emit functionsChanged();
  return index;
}

bool MedVisTransferFunctionEditor::removeOpacityPoint(int i)
{
  const int n = this->opacityPointCount();
  if (i <= 0 || i >= n - 1)
  {
    return false; // the end points hold the domain
  }
  double node[4];
  this->Opacity->GetNodeValue(i, node);
  this->Opacity->RemovePoint(node[0]);
  this->update();
  emit functionsChanged();
  return true;
}

int MedVisTransferFunctionEditor::colorPointCount() const
{
  return this->Color ? this->Color->GetSize() : 0;
}

bool MedVisTransferFunctionEditor::colorPoint(int i, double& value, QColor& color) const
{
  if (i < 0 || i >= this->colorPointCount())
  {
    return false;
  }
  double node[6];
  this->Color->GetNodeValue(i, node);
  value = this->functionToValue(node[0]);
  color = QColor::fromRgbF(node[1], node[2], node[3]);
  return true;
}

bool MedVisTransferFunctionEditor::setColorPoint(int i, double value, const QColor& color)
{
  const int n = this->colorPointCount();
  if (i < 0 || i >= n)
  {
    return false;
  }
  double node[6];
  this->Color->GetNodeValue(i, node);
  if (i > 0 && i < n - 1)
  {
    double prev[6], next[6];
    this->Color->GetNodeValue(i - 1, prev);
    this->Color->GetNodeValue(i + 1, next);
    const double eps = 1e-6 * (this->Domain[1] - this->Domain[0]);
    node[0] = std::min(std::max(this->valueToFunction(value), prev[0] + eps), next[0] - eps);
  }
  node[1] = color.redF();
  node[2] = color.greenF();
  node[3] = color.blueF();
  this->Color->SetNodeValue(i, node);
  this->update();
  emit functionsChanged();
  return true;
}

int MedVisTransferFunctionEditor::addColorPoint(double value, const QColor& color)
{
  if (!this->Color)
  {
    return -1;
  }
  const double f = this->valueToFunction(value);
  if (!(f > this->Domain[0] && f < this->Domain[1]))
  {
    return -1;
  }
  const int index = this->Color->AddRGBPoint(f, color.redF(), color.greenF(), color.blueF());
  this->update();
  emit functionsChanged();
  return index;
}

bool MedVisTransferFunctionEditor::removeColorPoint(int i)
{
  const int n = this->colorPointCount();
  if (i <= 0 || i >= n - 1)
  {
    return false;
  }
  double node[6];
  this->Color->GetNodeValue(i, node);
  this->Color->RemovePoint(node[0]);
  this->update();
  emit functionsChanged();
  return true;
}

int MedVisTransferFunctionEditor::hitOpacityPoint(const QPointF& p) const
{
  int best = -1;
  double bestDistance = PickRadius;
  for (int i = 0; i < this->opacityPointCount(); ++i)
  {
    const QPointF q = this->opacityPointPosition(i);
    const double d = std::hypot(q.x() - p.x(), q.y() - p.y());
    if (d <= bestDistance)
    {
      best = i;
      bestDistance = d;
    }
  }
  return best;
}

int MedVisTransferFunctionEditor::hitColorPoint(const QPointF& p) const
{
  const QRectF bar = this->colorBarRect();
  if (p.y() < bar.top() - 2 || p.y() > bar.bottom() + MarkerHeight + 2)
  {
    return -1;
  }
  int best = -1;
  double bestDistance = PickRadius;
  for (int i = 0; i < this->colorPointCount(); ++i)
  {
    double node[6];
    this->Color->GetNodeValue(i, node);
    const double d = std::abs(this->valueToX(this->functionToValue(node[0])) - p.x());
    if (d <= bestDistance)
    {
      best = i;
      bestDistance = d;
    }
  }
  return best;
}

void MedVisTransferFunctionEditor::editColor(int i)
{
  double node[6];
  this->Color->GetNodeValue(i, node);
  const QColor chosen = QColorDialog::getColor(
    QColor::fromRgbF(node[1], node[2], node[3]), this, "Colour of the point");
  if (chosen.isValid())
  {
    this->setColorPoint(i, this->functionToValue(node[0]), chosen);
  }
}

void MedVisTransferFunctionEditor::mousePressEvent(QMouseEvent* event)
{
  const QPointF p = event->localPos();
  if (!this->Opacity || !this->Color)
  {
    return;
  }
  const int colorHit = this->hitColorPoint(p);
  if (colorHit >= 0)
  {
    if (event->button() == Qt::RightButton)
    {
      this->removeColorPoint(colorHit);
    }
    else if (event->button() == Qt::LeftButton)
    {
      this->DragColor = colorHit;
    }
    return;
  }
  if (!this->plotRect().adjusted(-PickRadius, -PickRadius, PickRadius, PickRadius).contains(p))
  {
    return;
  }
  const int hit = this->hitOpacityPoint(p);
  if (event->button() == Qt::RightButton)
  {
    if (hit >= 0)
    {
      this->removeOpacityPoint(hit);
    }
    return;
  }
  if (event->button() != Qt::LeftButton)
  {
    return;
  }
  this->DragOpacity =
    hit >= 0 ? hit : this->addOpacityPoint(this->xToValue(p.x()), this->yToOpacity(p.y()));
}

void MedVisTransferFunctionEditor::mouseMoveEvent(QMouseEvent* event)
{
  const QPointF p = event->localPos();
  if (this->DragOpacity >= 0)
  {
    this->moveOpacityPoint(this->DragOpacity, this->xToValue(p.x()), this->yToOpacity(p.y()));
  }
  else if (this->DragColor >= 0)
  {
    double node[6];
    this->Color->GetNodeValue(this->DragColor, node);
    this->setColorPoint(
      this->DragColor, this->xToValue(p.x()), QColor::fromRgbF(node[1], node[2], node[3]));
  }
}

void MedVisTransferFunctionEditor::mouseReleaseEvent(QMouseEvent*)
{
  this->DragOpacity = this->DragColor = -1;
}

void MedVisTransferFunctionEditor::mouseDoubleClickEvent(QMouseEvent* event)
{
  const QPointF p = event->localPos();
  if (!this->Color || event->button() != Qt::LeftButton)
  {
    return;
  }
  this->DragColor = this->DragOpacity = -1;
  const int hit = this->hitColorPoint(p);
  if (hit >= 0)
  {
    this->editColor(hit);
    return;
  }
  const QRectF bar = this->colorBarRect();
  if (p.y() >= bar.top() && p.y() <= bar.bottom() + MarkerHeight)
  {
    double rgb[3];
    const double value = this->xToValue(p.x());
    this->Color->GetColor(this->valueToFunction(value), rgb);
    const int added = this->addColorPoint(value, QColor::fromRgbF(rgb[0], rgb[1], rgb[2]));
    if (added >= 0)
    {
      this->editColor(added);
    }
  }
}

void MedVisTransferFunctionEditor::paintEvent(QPaintEvent*)
{
  QPainter painter(this);
  painter.setRenderHint(QPainter::Antialiasing, true);
  painter.fillRect(this->rect(), QColor(38, 38, 44));
  const QRectF plot = this->plotRect();
  painter.fillRect(plot, QColor(20, 20, 24));

  // The window [lo, hi] the functions are stretched over.
  const double wx0 = std::max(this->valueToX(this->Window[0]), plot.left());
  const double wx1 = std::min(this->valueToX(this->Window[1]), plot.right());
  if (wx1 > wx0)
  {
    painter.fillRect(QRectF(wx0, plot.top(), wx1 - wx0, plot.height()), QColor(55, 60, 80));
  }

  // Log histogram.
  if (!this->Bins.empty() && this->LargestBin > 0)
  {
    const double logMax = std::log1p(static_cast<double>(this->LargestBin));
    const double bw = plot.width() / this->Bins.size();
    QPainterPath bars;
    bars.moveTo(plot.left(), plot.bottom());
    for (size_t b = 0; b < this->Bins.size(); ++b)
    {
      const double h = std::log1p(static_cast<double>(this->Bins[b])) / logMax * plot.height();
      bars.lineTo(plot.left() + b * bw, plot.bottom() - h);
      bars.lineTo(plot.left() + (b + 1) * bw, plot.bottom() - h);
    }
    bars.lineTo(plot.right(), plot.bottom());
    bars.closeSubpath();
    painter.fillPath(bars, QColor(120, 120, 128, 160));
  }

  // Opacity scale: sqrt axis, ticks at 0.01, 0.1, 0.5.
  painter.setPen(QPen(QColor(70, 70, 80), 1, Qt::DotLine));
  QFont small = painter.font();
  small.setPointSizeF(std::max(6.0, small.pointSizeF() - 2));
  painter.setFont(small);
  for (double a : { 0.01, 0.1, 0.5 })
  {
    const double y = this->opacityToY(a);
    painter.drawLine(QPointF(plot.left(), y), QPointF(plot.right(), y));
    painter.drawText(QPointF(plot.left() + 2, y - 2), QString::number(a));
  }

  if (this->Opacity && this->Color && this->Opacity->GetSize() > 0)
  {
    // The opacity polyline, flat beyond the end points (the mapper takes the end values there).
    QPainterPath line;
    const int n = this->Opacity->GetSize();
    const QPointF first = this->opacityPointPosition(0);
    line.moveTo(plot.left(), first.y());
    for (int i = 0; i < n; ++i)
    {
      line.lineTo(this->opacityPointPosition(i));
    }
    line.lineTo(plot.right(), this->opacityPointPosition(n - 1).y());
    painter.save();
    painter.setClipRect(plot);
    painter.setPen(QPen(QColor(240, 240, 240), 1.5));
    painter.drawPath(line);
    for (int i = 0; i < n; ++i)
    {
      double node[4], rgb[3];
      this->Opacity->GetNodeValue(i, node);
      this->Color->GetColor(node[0], rgb);
      painter.setPen(QPen(Qt::white, 1));
      painter.setBrush(QColor::fromRgbF(rgb[0], rgb[1], rgb[2]));
      painter.drawEllipse(this->opacityPointPosition(i), 4.5, 4.5);
    }
    painter.restore();

    // Colour bar, as the mapper applies it along the axis.
    const QRectF bar = this->colorBarRect();
    for (int x = static_cast<int>(bar.left()); x < static_cast<int>(bar.right()); ++x)
    {
      double f = this->valueToFunction(this->xToValue(x + 0.5));
      f = std::min(std::max(f, this->Domain[0]), this->Domain[1]);
      double rgb[3];
      this->Color->GetColor(f, rgb);
      painter.setPen(QColor::fromRgbF(rgb[0], rgb[1], rgb[2]));
      painter.drawLine(QPointF(x + 0.5, bar.top()), QPointF(x + 0.5, bar.bottom()));
    }
    painter.setPen(QPen(QColor(200, 200, 200), 1));
    for (int i = 0; i < this->Color->GetSize(); ++i)
    {
      double node[6];
      this->Color->GetNodeValue(i, node);
      const double x = this->valueToX(this->functionToValue(node[0]));
      if (x < bar.left() - 1 || x > bar.right() + 1)
      {
        continue;
      }
      QPolygonF marker;
      marker << QPointF(x, bar.bottom()) << QPointF(x - 5, bar.bottom() + MarkerHeight)
             << QPointF(x + 5, bar.bottom() + MarkerHeight);
      painter.setBrush(QColor::fromRgbF(node[1], node[2], node[3]));
      painter.drawPolygon(marker);
    }
  }

  // Axis labels: the data range and the window.
  painter.setPen(QColor(210, 210, 210));
  const double textY = this->height() - 6.0;
  painter.drawText(QPointF(plot.left(), textY), QString::number(this->AxisRange[0], 'g', 5));
  const QString hiText = QString::number(this->AxisRange[1], 'g', 5);
  painter.drawText(
    QPointF(plot.right() - painter.fontMetrics().horizontalAdvance(hiText), textY), hiText);
  const QString windowText = QString("window %1 .. %2  (log histogram, opacity on a sqrt scale)")
                               .arg(this->Window[0], 0, 'f', 0)
                               .arg(this->Window[1], 0, 'f', 0);
  painter.drawText(
    QPointF(plot.center().x() - painter.fontMetrics().horizontalAdvance(windowText) / 2, textY),
    windowText);
}

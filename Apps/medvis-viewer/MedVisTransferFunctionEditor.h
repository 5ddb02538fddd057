/**
 * @class   MedVisTransferFunctionEditor
 * @brief   Qt widget that edits the volume's opacity and colour functions over the data's
 *          (log) histogram.
 *
 * The x axis is the data range of the loaded volume, in data units (HU for CT). The functions
 * are drawn where vtkMedVisRaycastMapper applies them: their own domain [f0, f1] stretched over
 * the current window [lo, hi] (setWindow), so a window/level drag in the 3D view visibly slides
 * and stretches them over the histogram, and what is under a point is what it colours.
 *
 * Opacity (upper area, on a square-root scale so that the small opacities of volume rendering
 * stay editable): left click adds a point and drags it, left drag moves a point (its x stays
 * between its neighbours'), right click removes it. The end points only move vertically, which
 * keeps the functions' domain, and with it the window mapping, fixed while editing.
 * Colour (the bar below): drag a marker to move it, double-click a marker to change its colour,
 * double-click the bar to add a colour point, right click a marker to remove it.
 * Every change is made on the vtkColorTransferFunction / vtkPiecewiseFunction given to
 * setFunctions() and announced by functionsChanged() (the viewer re-renders: the mapper rebuilds
 * its 64 KiB table, the volume texture is untouched).
 */
#ifndef MedVisTransferFunctionEditor_h
#define MedVisTransferFunctionEditor_h

#include "vtkSmartPointer.h"

#include <QColor>
#include <QPointF>
#include <QRectF>
#include <QWidget>
#include <cstdint>
#include <vector>

class MedVisHistogram;
class vtkColorTransferFunction;
class vtkPiecewiseFunction;

class MedVisTransferFunctionEditor : public QWidget
{
  Q_OBJECT
public:
  explicit MedVisTransferFunctionEditor(QWidget* parent = nullptr);

  /** The histogram to draw; its range is the x axis. */
  void setHistogram(const MedVisHistogram& histogram);
  /** The functions to edit (the volume property's own). */
  void setFunctions(vtkColorTransferFunction* color, vtkPiecewiseFunction* opacity);
  /** Where the functions' domain is drawn: the mapper's window [lo, hi] in data units. */
  void setWindow(double lo, double hi);

  ///@{
  /** The edits the mouse makes, callable directly (the self-test uses both). */
  int opacityPointCount() const;
  /** Point `i` in widget coordinates. */
  QPointF opacityPointPosition(int i) const;
  /** Data value (display axis) and opacity of point i. */
  bool opacityPoint(int i, double& value, double& opacity) const;
  bool moveOpacityPoint(int i, double value, double opacity);
  int addOpacityPoint(double value, double opacity);
  bool removeOpacityPoint(int i);
  int colorPointCount() const;
  /** Data value (display axis) and colour of colour point i. */
  bool colorPoint(int i, double& value, QColor& color) const;
  bool setColorPoint(int i, double value, const QColor& color);
  int addColorPoint(double value, const QColor& color);
  bool removeColorPoint(int i);
  ///@}

  QSize sizeHint() const override { return QSize(640, 170); }
  QSize minimumSizeHint() const override { return QSize(240, 110); }

signals:
  void functionsChanged();

protected:
  void paintEvent(QPaintEvent*) override;
  void mousePressEvent(QMouseEvent*) override;
  void mouseMoveEvent(QMouseEvent*) override;
  void mouseReleaseEvent(QMouseEvent*) override;
  void mouseDoubleClickEvent(QMouseEvent*) override;

private:
  QRectF plotRect() const;
  QRectF colorBarRect() const;
  double valueToX(double v) const;
  double xToValue(double x) const;
  double opacityToY(double a) const;
  double yToOpacity(double y) const;
  double functionToValue(double f) const; // function domain -> data value on the axis
  double valueToFunction(double v) const;
  void updateDomain();
  int hitOpacityPoint(const QPointF& p) const;
  int hitColorPoint(const QPointF& p) const;
  void editColor(int i);

  vtkSmartPointer<vtkColorTransferFunction> Color;
  vtkSmartPointer<vtkPiecewiseFunction> Opacity;
  std::vector<std::int64_t> Bins;
  std::int64_t LargestBin = 0;
  double AxisRange[2] = { 0.0, 1.0 };
  double Window[2] = { 0.0, 1.0 };
  double Domain[2] = { 0.0, 1.0 }; // the functions' shared range
  int DragOpacity = -1;
  int DragColor = -1;
};

#endif

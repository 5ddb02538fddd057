/**
 * @class   MedVisLabelPanel
 * @brief   The viewer's label-map panel: one row per label present (colour swatch, visibility
 *          checkbox, opacity slider) acting on the volume property's label functions.
 *
 * Colours and opacities go through vtkMedVisLabelPalette, the definition medvis-render and the
 * examples use: a label's colour is its palette colour, its opacity the property's scalar opacity
 * times the slider (0..1), 0 while hidden. A change sets that one label's scalar-opacity function
 * and emits labelsChanged(): the mapper re-uploads its small label table, never the volume or
 * the mask (MedVisSelfTest checks the counters). refresh() applies the factors again after the
 * property's own opacity changed (preset, editor), since the label functions are scaled copies.
 *
 * It does not read files or set the mapper's mask: MedVisViewerWindow::openLabelFile does.
 */
#ifndef MedVisLabelPanel_h
#define MedVisLabelPanel_h

#include <QWidget>
#include <vector>

class QCheckBox;
class QLabel;
class QSlider;
class QVBoxLayout;
class vtkVolumeProperty;

class MedVisLabelPanel : public QWidget
{
  Q_OBJECT
public:
  explicit MedVisLabelPanel(QWidget* parent = nullptr);

  /** Rows for `labels` (ascending, 1..255) on `property`: all visible, opacity 1. */
  void setLabels(vtkVolumeProperty* property, const std::vector<int>& labels, double lo, double hi);
  /** No labels (the rows go). */
  void clear();

  std::vector<int> labels() const;
  bool setLabelVisible(int label, bool visible); // false when the label has no row
  bool setLabelOpacity(int label, double opacity);
  bool isLabelVisible(int label) const;
  double labelOpacity(int label) const;
  /** The swatch's colour of a label (black when it has no row). */
  QColor swatchColor(int label) const;
  /** Applies every row's factor again (after the property's scalar opacity changed). */
  void refresh();

signals:
  void labelsChanged();

private:
  struct Row
  {
    int Label = 0;
    QWidget* Widget = nullptr;
    QLabel* Swatch = nullptr;
    QCheckBox* Visible = nullptr;
    QSlider* Opacity = nullptr;
    QColor Color;
  };
  const Row* find(int label) const;
  void apply(const Row& row);

  vtkVolumeProperty* Property = nullptr;
  QVBoxLayout* Layout = nullptr;
  QLabel* Empty = nullptr;
  std::vector<Row> Rows;
  bool Syncing = false;
};

#endif

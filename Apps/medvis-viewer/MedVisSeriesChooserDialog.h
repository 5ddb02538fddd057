/**
 * @class   MedVisSeriesChooserDialog
 * @brief   Asks which series to open when a DICOM folder holds several.
 *
 * A table of the series (description, modality, matrix, slices, UID) with the default (the one
 * with the most slices) selected; double-click or OK opens, Cancel opens nothing.
 */
#ifndef MedVisSeriesChooserDialog_h
#define MedVisSeriesChooserDialog_h

#include "MedVisDataLoader.h"

#include <QDialog>

class QTableWidget;

class MedVisSeriesChooserDialog : public QDialog
{
  Q_OBJECT
public:
  MedVisSeriesChooserDialog(
    const std::vector<MedVisSeriesInfo>& series, int preselected, QWidget* parent = nullptr);

  /** The row chosen (-1 when none). */
  int selectedSeries() const;

  /** Runs the dialog; the chosen index, or -1 when cancelled. */
  static int choose(const std::vector<MedVisSeriesInfo>& series, int preselected, QWidget* parent);

private:
  QTableWidget* Table;
};

#endif

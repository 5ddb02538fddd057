#include "MedVisSeriesChooserDialog.h"

#include <QDialogButtonBox>
#include <QHeaderView>
#include <QLabel>
#include <QTableWidget>
#include <QVBoxLayout>

MedVisSeriesChooserDialog::MedVisSeriesChooserDialog(
  const std::vector<MedVisSeriesInfo>& series, int preselected, QWidget* parent)
  : QDialog(parent)
{
  this->setWindowTitle("Choose a series");
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(new QLabel(QString("The folder holds %1 image series:").arg(series.size())));
  this->Table = new QTableWidget(static_cast<int>(series.size()), 5, this);
  this->Table->setHorizontalHeaderLabels(
    { "Description", "Modality", "Matrix", "Slices", "Series Instance UID" });
  this->Table->setSelectionBehavior(QAbstractItemView::SelectRows);
  this->Table->setSelectionMode(QAbstractItemView::SingleSelection);
  this->Table->setEditTriggers(QAbstractItemView::NoEditTriggers);
  this->Table->verticalHeader()->setVisible(false);
  for (int i = 0; i < static_cast<int>(series.size()); ++i)
  {
    const MedVisSeriesInfo& s = series[i];
    const QStringList cells = { s.Description.isEmpty() ? QString("(no description)")
                                                        : s.Description,
      s.Modality, QString("%1 x %2").arg(s.Columns).arg(s.Rows), QString::number(s.Slices), s.UID };
    for (int c = 0; c < cells.size(); ++c)
    {
      this->Table->setItem(i, c, new QTableWidgetItem(cells[c]));
    }
  }
  this->Table->resizeColumnsToContents();
  this->Table->horizontalHeader()->setStretchLastSection(true);
  if (preselected >= 0 && preselected < this->Table->rowCount())
  {
    this->Table->selectRow(preselected);
  }
  layout->addWidget(this->Table);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Open | QDialogButtonBox::Cancel, this);
  connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  connect(
    this->Table, &QTableWidget::cellDoubleClicked, this, [this](int, int) { this->accept(); });
  layout->addWidget(buttons);
  this->resize(720, 320);
}

int MedVisSeriesChooserDialog::selectedSeries() const
{
  const auto rows = this->Table->selectionModel()->selectedRows();
  return rows.isEmpty() ? -1 : rows.first().row();
}

int MedVisSeriesChooserDialog::choose(
  const std::vector<MedVisSeriesInfo>& series, int preselected, QWidget* parent)
{
  MedVisSeriesChooserDialog dialog(series, preselected, parent);
  if (dialog.exec() != QDialog::Accepted)
  {
    return -1;
  }
  return dialog.selectedSeries();
}

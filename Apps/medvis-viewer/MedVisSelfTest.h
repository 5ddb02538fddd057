/**
 * @class   MedVisSelfTest
 * @brief   The viewer's scripted self-test (`medvis-viewer --self-test OUTDIR [data]`).
 *
 * Drives a shown MedVisViewerWindow through what a user does, with the same public methods the
 * menus call and, for the mouse, synthesized Qt events sent to the widgets: load (the data given,
 * or the phantom), every blend mode, an opacity point dragged in the transfer-function editor, a
 * preset, a right-button window/level drag in the 3D view, a clip plane added and moved and
 * cut-away toggled, the three reslice planes (independent, then following the clip plane), a
 * generated STL mesh through the volume, and bad input (missing path, empty folder, junk files)
 * that must be refused with the previous volume kept. After each action it checks the mapper
 * (drew, counters) and logs the counters and frame time; screenshots go to OUTDIR (ctest compares
 * them with Testing/Baseline). Any failed check makes the exit code 1; a data argument that cannot
 * be loaded makes it 2 (125 with --skip-missing when the path does not exist).
 */
#ifndef MedVisSelfTest_h
#define MedVisSelfTest_h

#include <QPoint>
#include <QString>
#include <QStringList>
#include <vector>

class MedVisViewerWindow;
class QWidget;

class MedVisSelfTest
{
public:
  MedVisSelfTest(MedVisViewerWindow* window, const QString& outDir, const QString& data);

  /** Runs every step; the process exit code (0 when every check passed). */
  int run();

  /**
   * The geometry switch on a DICOM series that needs a correction (gantry tilt, uneven spacing):
   * opens it (raw or not, as the command line set), checks the note in the status bar, takes
   * the screenshot "geometry-start" from the left, flips View > Show raw slice stack and takes
   * "geometry-toggled" (same camera), flips it back and checks the first volume returns. ctest
   * measures the ball's roundness in both screenshots. Exit code as run().
   */
  int runGeometry();

  /**
   * The label map over the phantom (96^3): writes a NIfTI label map derived by HU thresholds
   * (RAS qform/sform, reversed slices), opens it through the window as the menu does, checks the
   * panel (labels, swatches), takes "shown", hides label 2 ("hidden"), fades label 3, checks that
   * neither the volume nor the mask was uploaded again, restores (the "shown" picture again, byte
   * for byte), then refuses a label map on another box and a missing file. Exit code as run().
   */
  int runLabels();

  /**
   * A second series over the data given (the MR brain series in ctest): takes "base" (the
   * volume alone), writes a copy of the volume resampled by vtkImageReslice onto another grid
   * (axis-aligned, 0.9 x 1.1 x 2.2 mm, in the same patient frame) to OUTDIR/overlay-copy.vti,
   * opens it as File > Open overlay does with the MR-Angio preset ("fused"), changes the
   * overlay's window through the panel with no upload and no shader build ("windowed"), adds a
   * clip plane ("clipped"); the last two against vtkMedVisReferenceRaycaster (RMSE 1.5, max 12
   * of 255, the corner text and plane handles hidden), all three against baselines (ctest). Then
   * the opacity factor (the picture changes, the volume is not uploaded), shading refused while the
   * overlay is shown, and removing the overlay and the plane gives "base" again byte for byte. Exit
   * code as run().
   */
  int runOverlay();

  /** The screenshots run() writes, without folder and extension. */
  static QStringList screenshotNames();

private:
  bool check(bool condition, const QString& what);
  void log(const QString& line);
  void logCounters(const QString& step);
  bool screenshot(const QString& name, const QString& step); // renders, checks, writes
  double render(const QString& step);
  void drag(QWidget* widget, Qt::MouseButton button, QPoint from, QPoint to, int steps);
  bool waitForView();
  // The output folder exists and the GL view is up (messages on stderr otherwise).
  bool prepare();
  // The view's last screenshot `name` against the reference raycaster of the scene now.
  bool againstReference(const QString& name, const QString& step);

  MedVisViewerWindow* Window;
  QString OutDir;
  QString Data;
  int Failures = 0;
  int Checks = 0;
  std::vector<double> FrameTimes;
};

#endif

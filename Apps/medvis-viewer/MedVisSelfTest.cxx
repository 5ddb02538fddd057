#include "MedVisSelfTest.h"

#include "MedVisClipPlaneManager.h"
#include "MedVisDataLoader.h"
#include "MedVisLabelPanel.h"
#include "MedVisOverlayPanel.h"
#include "MedVisSeriesChooserDialog.h"
#include "MedVisTransferFunctionEditor.h"
#include "MedVisTriPlanarSlices.h"
#include "MedVisViewerWindow.h"
#include "vtkMedVisViewerInteractorStyle.h"

#include "QVTKOpenGLNativeWidget.h"
#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkCylinderSource.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkImageReslice.h"
#include "vtkImageSlice.h"
#include "vtkMath.h"
#include "vtkMatrix3x3.h"
#include "vtkMatrix4x4.h"
#include "vtkMedVisImageMetrics.h"
#include "vtkMedVisLabelPalette.h"
#include "vtkMedVisRaycastMapper.h"
#include "vtkMedVisReferenceRaycaster.h"
#include "vtkMetaImageWriter.h"
#include "vtkNIFTIImageWriter.h"
#include "vtkNew.h"
#include "vtkPNGReader.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPlane.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSTLWriter.h"
#include "vtkSmartPointer.h"
#include "vtkTransform.h"
#include "vtkTransformPolyDataFilter.h"
#include "vtkTriangleFilter.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtkXMLImageDataWriter.h"

#include <QAction>
#include <QApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QMouseEvent>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <iostream>

namespace
{
const char* const ModeNames[] = { "composite", "mip", "minip", "average", "additive" };

void Pump(int milliseconds = 0)
{
  QElapsedTimer timer;
  timer.start();
  do
  {
    QApplication::processEvents(QEventLoop::AllEvents, 20);
  } while (timer.elapsed() < milliseconds);
}
}

MedVisSelfTest::MedVisSelfTest(
  MedVisViewerWindow* window, const QString& outDir, const QString& data)
  : Window(window)
  , OutDir(outDir)
  , Data(data)
{
}

QStringList MedVisSelfTest::screenshotNames()
{
  return { "composite", "mip", "preset", "windowlevel", "clip", "cutaway", "slices", "mesh" };
}

void MedVisSelfTest::log(const QString& line)
{
  std::cout << "[self-test] " << line.toStdString() << std::endl;
}

bool MedVisSelfTest::check(bool condition, const QString& what)
{
  ++this->Checks;
  if (!condition)
  {
    ++this->Failures;
    std::cout << "[self-test] FAILED: " << what.toStdString() << std::endl;
  }
  return condition;
}

void MedVisSelfTest::logCounters(const QString& step)
{
  vtkMedVisRaycastMapper* m = this->Window->mapper();
  this->log(QString("%1: volume uploads %2, transfer-function uploads %3, clip-plane uploads %4, "
                    "shader builds %5, frame %6 ms")
              .arg(step)
              .arg(m->GetVolumeUploadCount())
              .arg(m->GetTransferFunctionUploadCount())
              .arg(m->GetClippingPlaneUploadCount())
              .arg(m->GetShaderBuildCount())
              .arg(this->Window->lastFrameSeconds() * 1000.0, 0, 'f', 1));
}

double MedVisSelfTest::render(const QString& step)
{
  Pump(); // let widget updates run first (a pending coalesced render is taken over)
  const double seconds = this->Window->renderNow();
  this->FrameTimes.push_back(seconds);
  this->check(this->Window->mapper()->GetLastRenderDrew(), step + ": the mapper drew the volume");
  this->logCounters(step);
  return seconds;
}

bool MedVisSelfTest::screenshot(const QString& name, const QString& step)
{
  Pump();
  const QString path = QDir(this->OutDir).filePath(name + ".png");
  QFile::remove(path);
  const bool ok = this->Window->saveScreenshot(path); // renders first
  this->FrameTimes.push_back(this->Window->lastFrameSeconds());
  this->check(this->Window->mapper()->GetLastRenderDrew(), step + ": the mapper drew the volume");
  this->logCounters(step);
  this->check(ok && QFileInfo(path).size() > 0, QString("screenshot %1 written").arg(path));
  if (ok)
  {
    this->log(QString("wrote %1").arg(path));
  }
  return ok;
}

void MedVisSelfTest::drag(
  QWidget* widget, Qt::MouseButton button, QPoint from, QPoint to, int steps)
{
  QMouseEvent press(
    QEvent::MouseButtonPress, from, widget->mapToGlobal(from), button, button, Qt::NoModifier);
  QApplication::sendEvent(widget, &press);
  Pump();
  for (int s = 1; s <= steps; ++s)
  {
    const QPoint p = from + (to - from) * s / steps;
    QMouseEvent move(
      QEvent::MouseMove, p, widget->mapToGlobal(p), Qt::NoButton, button, Qt::NoModifier);
    QApplication::sendEvent(widget, &move);
    Pump();
  }
  QMouseEvent release(
    QEvent::MouseButtonRelease, to, widget->mapToGlobal(to), button, Qt::NoButton, Qt::NoModifier);
  QApplication::sendEvent(widget, &release);
  Pump();
}

bool MedVisSelfTest::waitForView()
{
  QElapsedTimer timer;
  timer.start();
  while (!this->Window->view()->isValid() && timer.elapsed() < 10000)
  {
    Pump(20);
  }
  return this->Window->view()->isValid();
}

bool MedVisSelfTest::prepare()
{
  if (!QDir().mkpath(this->OutDir))
  {
    std::cerr << "ERROR: cannot create " << this->OutDir.toStdString() << std::endl;
    return false;
  }
  if (!this->waitForView())
  {
    std::cerr << "ERROR: the OpenGL view did not initialise (no GL 3.2 context?)" << std::endl;
    return false;
  }
  return true;
}

int MedVisSelfTest::run()
{
  QElapsedTimer total;
  total.start();
  if (!this->prepare())
  {
    return 2;
  }
  vtkMedVisRaycastMapper* mapper = this->Window->mapper();
  const QSize viewSize = this->Window->view()->size();
  this->log(QString("3D view %1x%2").arg(viewSize.width()).arg(viewSize.height()));

  // 1. Load.
  QElapsedTimer loadTimer;
  loadTimer.start();
  const bool loaded =
    this->Data.isEmpty() ? this->Window->openPhantom(128) : this->Window->openPath(this->Data);
  if (!loaded)
  {
    std::cerr << "ERROR: cannot load "
              << (this->Data.isEmpty() ? "the phantom" : this->Data.toStdString()) << ": "
              << this->Window->lastError().toStdString() << std::endl;
    return 2;
  }
  this->log(QString("loaded %1 in %2 s")
              .arg(this->Window->windowTitle())
              .arg(loadTimer.elapsed() / 1000.0));
  this->screenshot("composite", "load");
  this->check(mapper->GetVolumeUploadCount() == 1, "one volume upload after loading");

  // 2. Every blend mode.
  for (int mode = 4; mode >= 0; --mode)
  {
    this->Window->setBlendMode(mode);
    if (mode == 1)
    {
      this->screenshot("mip", "mode mip");
    }
    else
    {
      this->render(QString("mode %1").arg(ModeNames[mode]));
    }
    this->check(mapper->GetBlendMode() == mode, QString("blend mode %1 set").arg(ModeNames[mode]));
    this->check(this->Window->overlayText().contains(mode == 0 ? "Composite"
                    : mode == 1                                ? "MIP"
                    : mode == 2                                ? "MinIP"
                    : mode == 3                                ? "Average"
                                                               : "Additive"),
      "the overlay names the mode");
  }
  this->check(mapper->GetVolumeUploadCount() == 1, "mode switches upload no volume");

  // 3. The transfer-function editor: drag an inner opacity point up with the mouse.
  MedVisTransferFunctionEditor* editor = this->Window->transferFunctionEditor();
  {
    const int n = editor->opacityPointCount();
    int inner = -1;
    for (int i = 1; i < n - 1 && inner < 0; ++i)
    {
      const QPointF p = editor->opacityPointPosition(i);
      if (p.x() > 10 && p.x() < editor->width() - 10)
      {
        inner = i;
      }
    }
    if (this->check(inner > 0, "the editor shows an inner opacity point"))
    {
      double value0, opacity0;
      editor->opacityPoint(inner, value0, opacity0);
      const vtkIdType tf0 = mapper->GetTransferFunctionUploadCount();
      const vtkIdType vol0 = mapper->GetVolumeUploadCount();
      const QPoint from = editor->opacityPointPosition(inner).toPoint();
      this->drag(editor, Qt::LeftButton, from, from - QPoint(0, 12), 3);
      double value1, opacity1;
      editor->opacityPoint(inner, value1, opacity1);
      this->log(QString("editor: point %1 at %2 dragged from opacity %3 to %4")
                  .arg(inner)
                  .arg(value0, 0, 'f', 1)
                  .arg(opacity0, 0, 'f', 4)
                  .arg(opacity1, 0, 'f', 4));
      this->check(opacity1 > opacity0, "dragging an opacity point up raises its opacity");
      this->render("opacity edited");
      this->check(mapper->GetTransferFunctionUploadCount() > tf0,
        "the edit reached the mapper (transfer-function table uploaded)");
      this->check(mapper->GetVolumeUploadCount() == vol0, "the edit uploaded no volume");
    }
  }

  // 3b. Colour points: recolour an inner one, add one and remove it again (the API the colour
  // bar's mouse handling calls; the colour dialog itself is not driven).
  {
    vtkColorTransferFunction* color = this->Window->volumeProperty()->GetRGBTransferFunction(0);
    const int n = editor->colorPointCount();
    const vtkIdType tf0 = mapper->GetTransferFunctionUploadCount();
    if (this->check(n >= 3, "the colour function has an inner point"))
    {
      double value0 = 0, dummy = 0, node[6];
      QColor before;
      editor->colorPoint(1, value0, before);
      this->check(editor->setColorPoint(1, value0, QColor(0, 255, 0)), "colour point 1 recoloured");
      color->GetNodeValue(1, node);
      this->check(
        node[2] > 0.99 && node[1] < 0.01 && node[3] < 0.01, "the colour point turned green");
      editor->setColorPoint(1, value0, before);
      double lo = 0, hi = 0;
      editor->opacityPoint(0, lo, dummy);
      editor->opacityPoint(editor->opacityPointCount() - 1, hi, dummy);
      const int added = editor->addColorPoint(0.5 * (lo + hi), QColor(0, 0, 255));
      this->check(added >= 0 && editor->colorPointCount() == n + 1, "a colour point was added");
      this->check(editor->removeColorPoint(added) && editor->colorPointCount() == n,
        "the colour point was removed");
      this->render("colour edited");
      this->check(
        mapper->GetTransferFunctionUploadCount() > tf0, "the colour edit reached the mapper");
    }
  }

  // 4. A preset.
  const MedVisPresetAdapter& presets = this->Window->presets();
  if (presets.IsAvailable())
  {
    // Not the one the data opened with: CT-Bone on the phantom (its homogeneous soft tissue is a
    // solid egg under soft-tissue presets), CT-Soft-Tissue on real data (which opens with CT-Bone);
    // else the first composite preset of the modality.
    const QString wanted = this->Data.isEmpty() ? "CT-Bone" : "CT-Soft-Tissue";
    QString chosen = presets.HasPreset(wanted) ? wanted : QString();
    for (int i = 0; i < presets.GetNumberOfPresets() && chosen.isEmpty(); ++i)
    {
      if (presets.GetModality(i).compare("CT", Qt::CaseInsensitive) == 0 &&
        presets.GetBlendMode(presets.GetName(i)) == 0)
      {
        chosen = presets.GetName(i);
      }
    }
    if (chosen.isEmpty())
    {
      chosen = presets.GetName(0);
    }
    double presetW = 0, presetL = 0;
    presets.GetWindowLevel(chosen, presetW, presetL);
    const bool applied = this->Window->applyPreset(chosen);
    this->check(applied, QString("preset %1 applied").arg(chosen));
    double applied2[2];
    mapper->GetWindow(applied2);
    this->check(mapper->GetWindowIsSet() &&
        std::abs((applied2[1] - applied2[0]) - presetW) < 1e-6 * presetW &&
        std::abs(0.5 * (applied2[0] + applied2[1]) - presetL) < 1e-6 * std::max(1.0, presetW),
      QString("the preset's window/level (%1/%2) is the mapper's").arg(presetW).arg(presetL));
    this->check(
      mapper->GetBlendMode() == presets.GetBlendMode(chosen), "the preset's blend mode is set");
    this->screenshot("preset", QString("preset %1").arg(chosen));
    this->log(QString("preset %1: %2").arg(chosen, this->Window->overlayText().replace('\n', ' ')));
  }
  else
  {
    this->check(false, QString("presets available (%1)").arg(presets.GetUnavailableReason()));
  }
  this->Window->setBlendMode(0);

  // 4b. Shading on (one render), then off again for the rest.
  {
    const vtkIdType vol0 = mapper->GetVolumeUploadCount();
    this->Window->setShading(true);
    this->render("shading on");
    this->check(this->Window->volumeProperty()->GetShade() == 1, "shading switched on");
    this->check(mapper->GetVolumeUploadCount() == vol0, "shading uploaded no volume");
    this->Window->setShading(false);
  }

  // 5. Window/level: a right-button drag in the 3D view, 4 steps right and up.
  {
    QVTKOpenGLNativeWidget* view = this->Window->view();
    double window0[2];
    mapper->GetWindow(window0);
    const double w0 = window0[1] - window0[0], l0 = 0.5 * (window0[0] + window0[1]);
    const vtkIdType vol0 = mapper->GetVolumeUploadCount();
    const vtkIdType tf0 = mapper->GetTransferFunctionUploadCount();
    const vtkIdType shaders0 = mapper->GetShaderBuildCount();
    const vtkIdType renders0 = this->Window->renderCount();
    const QPoint centre(view->width() / 2, view->height() / 2);
    const QPoint delta(-view->width() / 20, -view->height() / 48); // narrower, higher level
    QElapsedTimer dragTimer;
    dragTimer.start();
    this->drag(view, Qt::RightButton, centre, centre + delta, 4);
    const double dragSeconds = dragTimer.elapsed() / 1000.0;
    double window1[2];
    mapper->GetWindow(window1);
    const double w1 = window1[1] - window1[0], l1 = 0.5 * (window1[0] + window1[1]);
    const double* range = this->Window->interactorStyle()->GetDataRange();
    const int* size = this->Window->renderer()->GetSize();
    const double expectW = w0 + delta.x() * (range[1] - range[0]) / size[0];
    const double expectL = l0 - delta.y() * (range[1] - range[0]) / size[1]; // Qt y runs down
    const vtkIdType dragRenders = this->Window->renderCount() - renders0;
    this->log(QString("window/level drag: W/L %1/%2 -> %3/%4 (expected %5/%6), %7 renders in %8 s; "
                      "volume uploads %9 -> %10, transfer-function uploads %11 -> %12, shader "
                      "builds %13 -> %14")
                .arg(w0, 0, 'f', 1)
                .arg(l0, 0, 'f', 1)
                .arg(w1, 0, 'f', 1)
                .arg(l1, 0, 'f', 1)
                .arg(expectW, 0, 'f', 1)
                .arg(expectL, 0, 'f', 1)
                .arg(dragRenders)
                .arg(dragSeconds)
                .arg(vol0)
                .arg(mapper->GetVolumeUploadCount())
                .arg(tf0)
                .arg(mapper->GetTransferFunctionUploadCount())
                .arg(shaders0)
                .arg(mapper->GetShaderBuildCount()));
    const double tolerance = 1e-6 * (range[1] - range[0]) + 1e-9;
    this->check(mapper->GetWindowIsSet(), "the drag set a window");
    this->check(std::abs(w1 - expectW) <= tolerance, "width follows the horizontal motion");
    this->check(std::abs(l1 - expectL) <= tolerance, "level follows the vertical motion");
    this->check(dragRenders >= 4, "the view re-rendered live during the drag");
    this->check(mapper->GetVolumeUploadCount() == vol0, "no volume upload while dragging");
    this->check(mapper->GetTransferFunctionUploadCount() == tf0,
      "no transfer-function upload while dragging");
    this->check(mapper->GetShaderBuildCount() == shaders0, "no shader build while dragging");
    const QString expected = QString("W %1  L %2").arg(w1, 0, 'f', 0).arg(l1, 0, 'f', 0);
    this->check(this->Window->overlayText().startsWith(expected),
      QString("the overlay shows the window (%1)").arg(expected));
    this->log(QString("status bar: %1").arg(this->Window->statusText()));
    this->screenshot("windowlevel", "after window/level");
  }

  // 6. Camera: left drag rotates, the wheel zooms (through the interactor style).
  {
    QVTKOpenGLNativeWidget* view = this->Window->view();
    vtkCamera* camera = this->Window->renderer()->GetActiveCamera();
    double before[3], focal[3];
    camera->GetPosition(before);
    camera->GetFocalPoint(focal);
    const double distance0 = camera->GetDistance();
    const QPoint centre(view->width() / 2, view->height() / 2);
    this->drag(
      view, Qt::LeftButton, centre, centre + QPoint(view->width() / 8, -view->height() / 16), 2);
    double after[3];
    camera->GetPosition(after);
    const double moved = std::sqrt(vtkMath::Distance2BetweenPoints(before, after));
    this->log(
      QString("left drag: camera moved %1 mm around the focal point").arg(moved, 0, 'f', 1));
    this->check(moved > 1e-3 * distance0, "left drag rotated the camera");
    this->check(std::abs(camera->GetDistance() - distance0) < 1e-6 * distance0,
      "rotation kept the distance to the focal point");
    double focal0[3], focal1[3];
    camera->GetFocalPoint(focal0);
    this->drag(view, Qt::MiddleButton, centre, centre + QPoint(view->width() / 16, 0), 2);
    camera->GetFocalPoint(focal1);
    const double panned = std::sqrt(vtkMath::Distance2BetweenPoints(focal0, focal1));
    this->log(QString("middle drag: focal point moved %1 mm").arg(panned, 0, 'f', 1));
    this->check(panned > 1e-3 * distance0, "middle drag panned the camera");
    QWheelEvent wheel(QPointF(centre), QPointF(view->mapToGlobal(centre)), QPoint(0, 0),
      QPoint(0, -120), Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false); // one notch back
    QApplication::sendEvent(view, &wheel);
    this->render("wheel zoom");
    this->log(QString("wheel: distance %1 -> %2 mm")
                .arg(distance0, 0, 'f', 1)
                .arg(camera->GetDistance(), 0, 'f', 1));
    this->check(camera->GetDistance() > distance0, "the wheel zoomed out");
  }

  // 7. Clip planes: one added and moved (keep: the cut face shows), then a second one and
  // cut-away (a wedge taken out of the front).
  {
    const vtkIdType vol0 = mapper->GetVolumeUploadCount();
    const int index = this->Window->addClipPlane();
    this->check(index == 0, "a clip plane was added");
    this->render("clip plane added");
    const vtkIdType shaders0 = mapper->GetShaderBuildCount();
    const vtkIdType planes0 = mapper->GetClippingPlaneUploadCount();
    double bounds[6];
    this->Window->mapper()->GetInput()->GetBounds(bounds);
    const double origin[3] = { 0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]),
      0.5 * (bounds[4] + bounds[5]) };
    const double normal[3] = { -0.45, 0.75, -0.5 };
    this->Window->clipPlanes()->SetPlane(index, origin, normal);
    this->screenshot("clip", "clip plane moved");
    this->check(mapper->GetClippingPlaneUploadCount() > planes0, "moving the plane re-uploaded it");
    this->check(mapper->GetShaderBuildCount() == shaders0, "moving the plane built no shader");
    this->check(mapper->GetLastClippingPlaneCount() == 1, "the shader clipped with one plane");
    // The whole window (menus, panel, editor over the histogram) in this state: the README's
    // picture.
    const QString whole = QDir(this->OutDir).filePath("viewer-window.png");
    this->check(this->Window->saveWindowScreenshot(whole), "window screenshot written");

    const double left[3] = { 0.6, -0.8, 0.0 }, right[3] = { -0.6, -0.8, 0.0 };
    this->Window->clipPlanes()->SetPlane(index, origin, left);
    this->check(this->Window->addClipPlane() == 1, "a second clip plane was added");
    this->Window->clipPlanes()->SetPlane(1, origin, right);
    this->Window->setCutAway(true);
    this->screenshot("cutaway", "cut-away");
    this->check(mapper->GetClippingMode() == vtkMedVisRaycastMapper::CLIPPING_MODE_CUT_AWAY,
      "cut-away mode set");
    this->check(mapper->GetLastClippingPlaneCount() == 2, "the shader clipped with two planes");
    this->check(mapper->GetVolumeUploadCount() == vol0, "clipping uploaded no volume");
    this->Window->clipPlanes()->RemovePlane(1);
    this->Window->clipPlanes()->SetPlane(index, origin, normal);
    this->Window->setCutAway(false);
  }

  // 8. Reslice planes: shown, moved by their sliders' setter, then following the clip plane.
  {
    this->Window->setSlicesVisible(true);
    // Positions through the body of the real CT too (it lies in the posterior part of its field).
    this->Window->setSlicePosition(2, 0.6);
    this->Window->setSlicePosition(1, 0.62);
    this->Window->setSlicePosition(0, 0.4);
    this->screenshot("slices", "slices");
    MedVisTriPlanarSlices* slices = this->Window->slices();
    for (int a = 0; a < 3; ++a)
    {
      this->check(slices->GetSlice(a)->GetVisibility() == 1, QString("slice %1 visible").arg(a));
    }
    this->Window->setSlicesFollowClipPlane(true);
    this->render("slices following the clip plane");
    vtkPlane* clip = this->Window->clipPlanes()->GetPlane(0);
    vtkPlane* first = slices->GetSlicePlane(0);
    double n1[3], n2[3];
    clip->GetNormal(n1);
    first->GetNormal(n2);
    const double dot = std::abs(n1[0] * n2[0] + n1[1] * n2[1] + n1[2] * n2[2]) /
      std::sqrt((n1[0] * n1[0] + n1[1] * n1[1] + n1[2] * n1[2]) *
        (n2[0] * n2[0] + n2[1] * n2[1] + n2[2] * n2[2]));
    this->check(std::abs(dot - 1.0) < 1e-9, "the first slice lies on the clip plane");
    this->Window->setSlicesFollowClipPlane(false);
  }

  // 9. A mesh through the volume: a rod, written as STL here and loaded like a user's file.
  {
    double bounds[6];
    mapper->GetInput()->GetBounds(bounds);
    const double extent =
      std::max({ bounds[1] - bounds[0], bounds[3] - bounds[2], bounds[5] - bounds[4] });
    vtkNew<vtkCylinderSource> rod;
    rod->SetRadius(0.04 * extent);
    rod->SetHeight(1.3 * extent);
    rod->SetResolution(32);
    vtkNew<vtkTransform> place;
    place->Translate(
      0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]), 0.5 * (bounds[4] + bounds[5]));
    place->RotateZ(35.0);
    place->RotateX(60.0);
    vtkNew<vtkTransformPolyDataFilter> moved;
    moved->SetTransform(place);
    moved->SetInputConnection(rod->GetOutputPort());
    vtkNew<vtkTriangleFilter> triangles;
    triangles->SetInputConnection(moved->GetOutputPort());
    const QString stl = QDir(this->OutDir).filePath("rod.stl");
    vtkNew<vtkSTLWriter> writer;
    writer->SetInputConnection(triangles->GetOutputPort());
    writer->SetFileName(stl.toUtf8().constData());
    writer->SetFileTypeToBinary();
    this->check(writer->Write() == 1, "the test mesh was written");
    this->Window->setSlicesVisible(false);
    this->check(this->Window->loadMesh(stl), "the STL mesh was loaded");
    this->check(this->Window->numberOfMeshes() == 1, "one mesh in the scene");
    this->screenshot("mesh", "mesh");
  }

  // 10. Bad input is refused, the volume stays.
  {
    vtkDataSet* before = mapper->GetInput();
    const QString empty = QDir(this->OutDir).filePath("empty-folder");
    QDir().mkpath(empty);
    const QString junkVolume = QDir(this->OutDir).filePath("junk.vti");
    const QString junkMesh = QDir(this->OutDir).filePath("junk.stl");
    for (const QString& path : { junkVolume, junkMesh })
    {
      QFile f(path);
      f.open(QIODevice::WriteOnly);
      f.write("this is not a volume nor a mesh\n");
    }
    this->check(!this->Window->openPath(QDir(this->OutDir).filePath("does-not-exist")),
      "a missing path is refused");
    this->log(QString("expected refusal: %1").arg(this->Window->lastError()));
    this->check(!this->Window->openDICOMFolder(empty), "a folder without DICOM is refused");
    this->log(QString("expected refusal: %1").arg(this->Window->lastError().replace('\n', ' ')));
    this->check(!this->Window->openVolumeFile(junkVolume), "a junk .vti is refused");
    this->log(QString("expected refusal: %1").arg(this->Window->lastError().replace('\n', ' ')));
    this->check(!this->Window->loadMesh(junkMesh), "a junk .stl is refused");
    this->log(QString("expected refusal: %1").arg(this->Window->lastError().replace('\n', ' ')));
    this->check(!this->Window->saveScreenshot(QDir(this->OutDir).filePath("no-such-dir/x.png")),
      "a screenshot into a missing folder is refused");
    this->check(mapper->GetInput() == before, "the volume was kept");
    this->render("after bad input");
  }

  // 11. The other volume formats (phantom run: writing the 140 MB CT three times would triple the
  // test's time): the volume written as .vti, .mha and .nrrd (raw, written here: VTK 9.1 has no
  // NRRD writer), each opened like a user's file and compared.
  if (this->Data.isEmpty())
  {
    vtkSmartPointer<vtkImageData> original = vtkSmartPointer<vtkImageData>::New();
    original->DeepCopy(vtkImageData::SafeDownCast(mapper->GetInput()));
    int dims[3];
    original->GetDimensions(dims);
    double range[2];
    original->GetScalarRange(range);
    const QString vti = QDir(this->OutDir).filePath("volume.vti");
    const QString mha = QDir(this->OutDir).filePath("volume.mha");
    const QString nrrd = QDir(this->OutDir).filePath("volume.nrrd");
    vtkNew<vtkXMLImageDataWriter> vtiWriter;
    vtiWriter->SetInputData(original);
    vtiWriter->SetFileName(vti.toUtf8().constData());
    vtiWriter->SetCompressorTypeToNone(); // speed: this checks the reader, not zlib
    this->check(vtiWriter->Write() == 1, "volume.vti written");
    vtkNew<vtkMetaImageWriter> mhaWriter;
    mhaWriter->SetInputData(original);
    mhaWriter->SetFileName(mha.toUtf8().constData());
    mhaWriter->SetCompression(false);
    mhaWriter->Write();
    this->check(mhaWriter->GetErrorCode() == 0, "volume.mha written");
    {
      QFile f(nrrd);
      const bool open = f.open(QIODevice::WriteOnly);
      double spacing[3], origin[3];
      original->GetSpacing(spacing);
      original->GetOrigin(origin);
      const QString header =
        QString("NRRD0004\ntype: %1\ndimension: 3\nsizes: %2 %3 %4\n"
                "space dimension: 3\nspace directions: (%5,0,0) (0,%6,0) (0,0,%7)\n"
                "space origin: (%8,%9,%10)\nencoding: raw\nendian: little\n\n")
          .arg(original->GetScalarType() == VTK_SHORT ? "short" : "unknown")
          .arg(dims[0])
          .arg(dims[1])
          .arg(dims[2])
          .arg(spacing[0])
          .arg(spacing[1])
          .arg(spacing[2])
          .arg(origin[0])
          .arg(origin[1])
          .arg(origin[2]);
      f.write(header.toLatin1());
      f.write(static_cast<const char*>(original->GetScalarPointer()),
        static_cast<qint64>(original->GetNumberOfPoints()) * original->GetScalarSize());
      this->check(open && original->GetScalarType() == VTK_SHORT, "volume.nrrd written");
    }
    for (const QString& path : { vti, mha, nrrd })
    {
      const bool opened = this->Window->openPath(path);
      this->check(opened, QString("%1 opened").arg(QFileInfo(path).fileName()));
      if (!opened)
      {
        continue;
      }
      auto* image = vtkImageData::SafeDownCast(mapper->GetInput());
      int d[3];
      image->GetDimensions(d);
      double r[2];
      image->GetScalarRange(r);
      this->check(d[0] == dims[0] && d[1] == dims[1] && d[2] == dims[2] && r[0] == range[0] &&
          r[1] == range[1],
        QString("%1 holds the same %2x%3x%4 volume, range %5..%6 (got %7x%8x%9, %10..%11)")
          .arg(QFileInfo(path).fileName())
          .arg(dims[0])
          .arg(dims[1])
          .arg(dims[2])
          .arg(range[0])
          .arg(range[1])
          .arg(d[0])
          .arg(d[1])
          .arg(d[2])
          .arg(r[0])
          .arg(r[1]));
    }
    this->render("after opening volume.nrrd");
  }

  // 12. A folder holding two series (real data only: a few files of this series and of the chest
  // CT beside it, linked into one folder): both are listed, the chooser shows them with the larger
  // one selected, and the non-interactive open reads that one.
  const QFileInfo dataInfo(this->Data);
  const QDir chest(dataInfo.absoluteDir().filePath("ct-chest-midrc-ricord-1a"));
  if (dataInfo.isDir() && chest.exists())
  {
    const QString mixed = QDir(this->OutDir).filePath("two-series");
    QDir(mixed).removeRecursively();
    QDir().mkpath(mixed);
    const QStringList body =
      QDir(this->Data).entryList({ "*.dcm" }, QDir::Files, QDir::Name).mid(100, 3);
    const QStringList lungs = chest.entryList({ "*.dcm" }, QDir::Files, QDir::Name).mid(100, 5);
    for (const QString& f : body)
    {
      QFile::link(QDir(this->Data).absoluteFilePath(f), QDir(mixed).filePath("body-" + f));
    }
    for (const QString& f : lungs)
    {
      QFile::link(chest.absoluteFilePath(f), QDir(mixed).filePath("chest-" + f));
    }
    MedVisDataLoader loader;
    QString error;
    const bool scanned = loader.OpenDICOMFolder(mixed, error);
    this->check(scanned && loader.GetSeries().size() == 2,
      QString("two series found in the mixed folder (%1)")
        .arg(scanned ? loader.GetSeries().size() : 0));
    if (scanned && loader.GetSeries().size() == 2)
    {
      const int preferred = loader.GetDefaultSeries();
      this->check(
        loader.GetSeries()[preferred].Slices == 5, "the default series is the larger one");
      MedVisSeriesChooserDialog dialog(loader.GetSeries(), preferred, this->Window);
      dialog.show();
      Pump();
      this->check(dialog.selectedSeries() == preferred, "the chooser preselects the larger series");
      dialog.accept();
      for (const MedVisSeriesInfo& info : loader.GetSeries())
      {
        this->log(QString("series: %1 (%2, %3x%4x%5)")
                    .arg(info.Description, info.Modality)
                    .arg(info.Columns)
                    .arg(info.Rows)
                    .arg(info.Slices));
      }
      this->check(this->Window->openDICOMFolder(mixed), "the mixed folder opened");
      int d[3];
      vtkImageData::SafeDownCast(mapper->GetInput())->GetDimensions(d);
      this->check(d[2] == 5, QString("the larger series was read (%1 slices)").arg(d[2]));
    }
  }

  std::vector<double> times = this->FrameTimes;
  std::sort(times.begin(), times.end());
  const double median = times.empty() ? 0.0 : times[times.size() / 2];
  this->log(QString("%1 renders, median frame %2 ms, slowest %3 ms; total %4 s")
              .arg(times.size())
              .arg(median * 1000.0, 0, 'f', 1)
              .arg(times.empty() ? 0.0 : times.back() * 1000.0, 0, 'f', 1)
              .arg(total.elapsed() / 1000.0));
  this->log(QString("%1 checks, %2 failed").arg(this->Checks).arg(this->Failures));
  return this->Failures == 0 ? 0 : 1;
}

namespace
{
// The same dimensions and voxel for voxel the same values.
bool SameVolume(vtkImageData* a, vtkImageData* b)
{
  if (!a || !b)
  {
    return false;
  }
  int da[3], db[3];
  a->GetDimensions(da);
  b->GetDimensions(db);
  vtkDataArray* sa = a->GetPointData()->GetScalars();
  vtkDataArray* sb = b->GetPointData()->GetScalars();
  return da[0] == db[0] && da[1] == db[1] && da[2] == db[2] && sa && sb &&
    sa->GetDataType() == sb->GetDataType() && sa->GetNumberOfValues() == sb->GetNumberOfValues() &&
    std::memcmp(sa->GetVoidPointer(0), sb->GetVoidPointer(0),
      static_cast<size_t>(sa->GetNumberOfValues()) * sa->GetDataTypeSize()) == 0;
}

bool SaysRaw(const QString& note)
{
  return note.contains("not corrected") || note.contains("not resampled");
}

bool SaysCorrected(const QString& note)
{
  return (note.startsWith("corrected") || note.startsWith("resampled")) && !SaysRaw(note);
}
}

int MedVisSelfTest::runGeometry()
{
  if (!this->prepare())
  {
    return 2;
  }
  vtkMedVisRaycastMapper* mapper = this->Window->mapper();
  QAction* rawSwitch = this->Window->rawGeometryAction();
  const bool rawAtStart = this->Window->rawGeometry();
  this->log(QString("geometry test on %1, raw geometry %2 at start")
              .arg(this->Data, rawAtStart ? "on" : "off"));
  this->check(rawSwitch && rawSwitch->isCheckable() && rawSwitch->isChecked() == rawAtStart,
    "View > Show raw slice stack shows the command line's choice");

  // 1. Open: the note says what was corrected (or, raw, what was left as stored).
  if (!this->Window->openPath(this->Data))
  {
    std::cerr << "ERROR: cannot load " << this->Data.toStdString() << ": "
              << this->Window->lastError().toStdString() << std::endl;
    return 2;
  }
  const QString note0 = this->Window->geometryNote();
  this->log(QString("status bar: %1").arg(this->Window->geometryStatusText()));
  this->check(!note0.isEmpty(), "the series needed a geometry correction: a note is shown");
  this->check(rawAtStart ? SaysRaw(note0) : SaysCorrected(note0),
    QString("the note says the geometry was %1: \"%2\"")
      .arg(rawAtStart ? "left as stored" : "corrected", note0));
  this->check(!note0.isEmpty() && this->Window->geometryStatusText().contains(note0),
    "the status bar shows the note");
  vtkSmartPointer<vtkImageData> first = vtkImageData::SafeDownCast(mapper->GetInput());
  this->Window->resetCamera(MedVisViewerWindow::LeftLateral);
  this->screenshot("geometry-start", "geometry: opened");
  double position0[3];
  this->Window->renderer()->GetActiveCamera()->GetPosition(position0);
  const vtkIdType uploads0 = mapper->GetVolumeUploadCount();

  // 2. The menu switch, as a click on it: the series is read again the other way.
  rawSwitch->trigger();
  const QString note1 = this->Window->geometryNote();
  this->log(QString("status bar after the switch: %1").arg(this->Window->geometryStatusText()));
  this->check(this->Window->rawGeometry() == !rawAtStart && rawSwitch->isChecked() == !rawAtStart,
    "the switch flipped the raw geometry");
  this->check(rawAtStart ? SaysCorrected(note1) : SaysRaw(note1),
    QString("the note follows the switch: \"%1\"").arg(note1));
  this->check(
    this->Window->geometryStatusText().contains(note1), "the status bar shows the new note");
  auto* second = vtkImageData::SafeDownCast(mapper->GetInput());
  this->check(second && second != first && !SameVolume(first, second),
    "the series was read again into a different volume");
  double position1[3];
  this->Window->renderer()->GetActiveCamera()->GetPosition(position1);
  this->check(std::sqrt(vtkMath::Distance2BetweenPoints(position0, position1)) < 1e-9,
    "the camera stayed where it was");
  this->screenshot("geometry-toggled", "geometry: switched");
  this->check(mapper->GetVolumeUploadCount() > uploads0, "the new volume was uploaded");

  // 3. Back: the first volume again, voxel for voxel.
  rawSwitch->trigger();
  this->check(this->Window->rawGeometry() == rawAtStart, "the switch flipped back");
  this->check(this->Window->geometryNote() == note0, "the first note is back");
  this->check(SameVolume(first, vtkImageData::SafeDownCast(mapper->GetInput())),
    "switching back gives the first volume voxel for voxel");
  this->render("geometry: switched back");

  // 4. A volume that is not DICOM has nothing to correct: no note.
  this->check(this->Window->openPhantom(32), "the phantom opened");
  this->check(
    this->Window->geometryNote().isEmpty() && this->Window->geometryStatusText().isEmpty(),
    "no geometry note for the phantom");

  this->log(QString("%1 checks, %2 failed").arg(this->Checks).arg(this->Failures));
  return this->Failures == 0 ? 0 : 1;
}

int MedVisSelfTest::runLabels()
{
  if (!this->prepare())
  {
    return 2;
  }
  vtkMedVisRaycastMapper* mapper = this->Window->mapper();
  MedVisLabelPanel* panel = this->Window->labelPanel();
  if (!this->check(this->Window->openPhantom(96), "the phantom opened"))
  {
    return 1;
  }
  this->render("labels: phantom");

  // 1. A label map of the phantom by HU thresholds (1 bone > 300, 2 soft tissue 0..300, 3 the
  // left half's soft tissue below the middle), written as NIfTI the way a RAS tool writes our
  // LPS box: qform and sform x and y negated, slices reversed (qfac -1).
  auto* image = vtkImageData::SafeDownCast(mapper->GetInput());
  vtkNew<vtkImageData> labels;
  labels->SetDimensions(image->GetDimensions());
  labels->SetSpacing(image->GetSpacing());
  labels->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  int dims[3];
  image->GetDimensions(dims);
  vtkDataArray* hu = image->GetPointData()->GetScalars();
  auto* out = static_cast<unsigned char*>(labels->GetScalarPointer());
  for (vtkIdType i = 0; i < image->GetNumberOfPoints(); ++i)
  {
    const double v = hu->GetComponent(i, 0);
    const vtkIdType x = i % dims[0], z = i / (vtkIdType(dims[0]) * dims[1]);
    out[i] = v > 300.0 ? 1 : (v > 0.0 ? (x > dims[0] / 2 && z < dims[2] / 2 ? 3 : 2) : 0);
  }
  double origin[3];
  image->GetOrigin(origin);
  vtkNew<vtkMatrix4x4> toRAS;
  toRAS->SetElement(0, 0, -1.0);
  toRAS->SetElement(1, 1, -1.0);
  toRAS->SetElement(0, 3, -origin[0]);
  toRAS->SetElement(1, 3, -origin[1]);
  toRAS->SetElement(2, 3, origin[2]);
  const QString path = QDir(this->OutDir).filePath("phantom-labels.nii.gz");
  {
    vtkNew<vtkNIFTIImageWriter> writer;
    writer->SetInputData(labels);
    writer->SetFileName(path.toUtf8().constData());
    writer->SetQFac(-1.0);
    writer->SetQFormMatrix(toRAS);
    writer->SetSFormMatrix(toRAS);
    writer->Write();
    this->check(writer->GetErrorCode() == 0, "phantom-labels.nii.gz written");
  }

  // 2. Opened over the volume: the panel lists labels 1, 2, 3 with their palette colours.
  const vtkIdType volumeUploads = mapper->GetVolumeUploadCount();
  this->check(this->Window->openLabelFile(path),
    "the label map opened over the phantom: " + this->Window->lastError());
  this->check(mapper->GetMaskInput() != nullptr &&
      mapper->GetMaskType() == vtkMedVisRaycastMapper::LabelMapMaskType,
    "the mapper has the label map as its mask");
  this->check(panel->labels() == std::vector<int>({ 1, 2, 3 }), "the panel lists labels 1, 2, 3");
  for (int label : { 1, 2, 3 })
  {
    double rgb[3];
    vtkMedVisLabelPalette::GetColor(label, rgb);
    this->check(panel->swatchColor(label) == QColor::fromRgbF(rgb[0], rgb[1], rgb[2]) &&
        panel->isLabelVisible(label) && panel->labelOpacity(label) == 1.0,
      QString("label %1: palette swatch, visible, opacity 1").arg(label));
  }
  this->screenshot("shown", "labels: shown");
  this->check(mapper->GetVolumeUploadCount() == volumeUploads,
    "opening the label map did not upload the volume again");
  const vtkIdType masks = mapper->GetMaskUploadCount();
  this->check(masks >= 1, "the mask was uploaded");

  // 3. Label 2 hidden, label 3 at a third: only the label functions change, no volume or mask
  // upload.
  this->check(panel->setLabelVisible(2, false), "label 2 hidden");
  this->screenshot("hidden", "labels: label 2 hidden");
  this->check(panel->setLabelOpacity(3, 0.33), "label 3 at opacity 0.33");
  this->render("labels: label 3 at a third");
  this->check(
    mapper->GetVolumeUploadCount() == volumeUploads && mapper->GetMaskUploadCount() == masks,
    QString("hiding and fading labels uploaded neither the volume (%1 -> %2) nor the mask "
            "(%3 -> %4)")
      .arg(volumeUploads)
      .arg(mapper->GetVolumeUploadCount())
      .arg(masks)
      .arg(mapper->GetMaskUploadCount()));
  vtkPiecewiseFunction* hidden = this->Window->volumeProperty()->GetLabelScalarOpacity(2);
  this->check(hidden && hidden->GetSize() > 0 && hidden->GetRange()[1] >= hidden->GetRange()[0],
    "label 2 has its own (zero) opacity function");
  if (hidden)
  {
    double top = 0.0;
    for (int i = 0; i < hidden->GetSize(); ++i)
    {
      double node[4];
      hidden->GetNodeValue(i, node);
      top = std::max(top, node[1]);
    }
    this->check(top == 0.0, "label 2's opacity is zero everywhere while hidden");
  }

  // 4. Back to all shown at full opacity: the first picture again, pixel for pixel.
  panel->setLabelVisible(2, true);
  panel->setLabelOpacity(3, 1.0);
  this->screenshot("restored", "labels: restored");
  QFile a(QDir(this->OutDir).filePath("shown.png")), b(QDir(this->OutDir).filePath("restored.png"));
  this->check(
    a.open(QIODevice::ReadOnly) && b.open(QIODevice::ReadOnly) && a.readAll() == b.readAll(),
    "restoring every label gives the first picture again");

  // 5. Refused: a label map on another box (the mapper's message), a float image, a missing
  // file; each leaves no mask and an empty panel, and the volume still draws.
  labels->SetOrigin(origin[0] + 40.0, origin[1], origin[2]);
  const QString shifted = QDir(this->OutDir).filePath("labels-shifted.vti");
  {
    vtkNew<vtkXMLImageDataWriter> writer;
    writer->SetInputData(labels);
    writer->SetFileName(shifted.toUtf8().constData());
    this->check(writer->Write() == 1, "labels-shifted.vti written");
  }
  this->check(!this->Window->openLabelFile(shifted) &&
      this->Window->lastError().contains("does not cover the volume's world box"),
    "a label map on another box is refused with the mapper's reason: " + this->Window->lastError());
  this->check(!mapper->GetMaskInput() && panel->labels().empty(), "no labels after the refusal");
  this->check(!this->Window->openLabelFile(QDir(this->OutDir).filePath("no-such-labels.nii")),
    "a missing label file is refused");
  this->render("labels: refused, the volume alone");

  this->log(QString("%1 checks, %2 failed").arg(this->Checks).arg(this->Failures));
  return this->Failures == 0 ? 0 : 1;
}

//------------------------------------------------------------------------------
bool MedVisSelfTest::againstReference(const QString& name, const QString& step)
{
  vtkNew<vtkPNGReader> png;
  const QByteArray path = QDir(this->OutDir).filePath(name + ".png").toUtf8();
  png->SetFileName(path.constData());
  png->Update();
  vtkNew<vtkMedVisReferenceRaycaster> reference;
  reference->SetRenderer(this->Window->renderer());
  reference->SetVolume(this->Window->volume());
  reference->SetStepsPerVoxel(4);
  int* size = this->Window->renderer()->GetRenderWindow()->GetSize();
  reference->SetSize(size[0], size[1]);
  vtkNew<vtkMedVisImageMetrics> metrics;
  // The reference draws on black; the view's background is its own dark grey.
  double background[3];
  this->Window->renderer()->GetBackground(background);
  const bool rendered = reference->Render();
  bool compared = false;
  if (rendered && png->GetOutput()->GetNumberOfPoints() > 0)
  {
    // Composite the reference (premultiplied RGBA) over the view's background, as the view does.
    vtkImageData* ref = reference->GetOutput();
    vtkNew<vtkImageData> over;
    over->SetDimensions(ref->GetDimensions());
    over->AllocateScalars(VTK_DOUBLE, 3);
    vtkDataArray* in = ref->GetPointData()->GetScalars();
    vtkDataArray* out = over->GetPointData()->GetScalars();
    for (vtkIdType i = 0; i < ref->GetNumberOfPoints(); ++i)
    {
      const double a = in->GetComponent(i, 3);
      for (int c = 0; c < 3; ++c)
      {
        out->SetComponent(i, c, in->GetComponent(i, c) + (1.0 - a) * background[c]);
      }
    }
    metrics->SetBackgroundThreshold(
      std::max({ background[0], background[1], background[2] }) + 2.0 / 255.0);
    compared = metrics->Compare(png->GetOutput(), over) != 0;
  }
  const double rmse = 255.0 * metrics->GetRMSE(), worst = 255.0 * metrics->GetMaximumError();
  this->log(QString("%1 against the reference (%2 s): RMSE %3/255 (bound 1.5), max %4/255 (bound "
                    "12), footprint %5")
              .arg(step)
              .arg(reference->GetRenderTime(), 0, 'f', 1)
              .arg(rmse, 0, 'f', 2)
              .arg(worst, 0, 'f', 1)
              .arg(metrics->GetNumberOfFootprintPixels()));
  return this->check(
    compared && metrics->GetNumberOfFootprintPixels() > 2000 && rmse <= 1.5 && worst <= 12.0,
    step + ": the view against the reference raycaster");
}

int MedVisSelfTest::runOverlay()
{
  if (!this->prepare())
  {
    return 2;
  }
  if (!this->Window->openPath(this->Data))
  {
    std::cerr << "cannot load " << this->Data.toStdString() << ": "
              << this->Window->lastError().toStdString() << std::endl;
    return 2;
  }
  vtkMedVisRaycastMapper* mapper = this->Window->mapper();
  MedVisOverlayPanel* panel = this->Window->overlayPanel();
  // A fine fixed step, so that the view may be held to the reference (the viewer's own step is
  // the mapper's default); the corner text is not part of the volume.
  mapper->AutoAdjustSampleDistancesOff();
  mapper->SetSampleDistance(0.25);
  this->Window->setAnnotationVisible(false);
  this->screenshot("base", "overlay: the volume alone");

  // 1. The copy: the volume resampled onto an axis-aligned grid of its own over its world box
  // (vtkImageReslice of the volume handed over with an identity direction matrix and origin 0;
  // reslice axes: the copy's points -> the volume's index-aligned frame).
  auto* image = vtkImageData::SafeDownCast(mapper->GetInput());
  int dims[3];
  image->GetDimensions(dims);
  const double* sp = image->GetSpacing();
  const double* o = image->GetOrigin();
  vtkNew<vtkMatrix4x4> toWorld; // index-aligned frame -> world (the volume's data frame)
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      toWorld->SetElement(r, c, image->GetDirectionMatrix()->GetElement(r, c));
    }
    toWorld->SetElement(r, 3, o[r]);
  }
  double lo[3] = { 1e300, 1e300, 1e300 }, hi[3] = { -1e300, -1e300, -1e300 };
  for (int corner = 0; corner < 8; ++corner)
  {
    const double a[4] = { (corner & 1) ? (dims[0] - 1) * sp[0] : 0.0,
      (corner & 2) ? (dims[1] - 1) * sp[1] : 0.0, (corner & 4) ? (dims[2] - 1) * sp[2] : 0.0, 1.0 };
    double w[4];
    toWorld->MultiplyPoint(a, w);
    for (int k = 0; k < 3; ++k)
    {
      lo[k] = std::min(lo[k], w[k]);
      hi[k] = std::max(hi[k], w[k]);
    }
  }
  const double spacing[3] = { 0.9, 1.1, 2.2 };
  int extent[6];
  for (int k = 0; k < 3; ++k)
  {
    extent[2 * k] = 0;
    extent[2 * k + 1] = static_cast<int>(std::ceil((hi[k] - lo[k]) / spacing[k]));
  }
  vtkNew<vtkMatrix4x4> axes;
  vtkMatrix4x4::Invert(toWorld, axes);
  vtkNew<vtkImageData> aligned;
  aligned->ShallowCopy(image);
  aligned->SetOrigin(0.0, 0.0, 0.0);
  const double identity[9] = { 1, 0, 0, 0, 1, 0, 0, 0, 1 };
  aligned->SetDirectionMatrix(identity);
  vtkNew<vtkImageReslice> reslice;
  reslice->SetInputData(aligned);
  reslice->SetResliceAxes(axes);
  reslice->SetInterpolationModeToLinear();
  reslice->SetBackgroundLevel(0.0);
  reslice->SetOutputSpacing(spacing[0], spacing[1], spacing[2]);
  reslice->SetOutputOrigin(lo[0], lo[1], lo[2]);
  reslice->SetOutputExtent(extent);
  reslice->Update();
  const QString copyPath = QDir(this->OutDir).filePath("overlay-copy.vti");
  {
    vtkNew<vtkXMLImageDataWriter> writer;
    writer->SetInputConnection(reslice->GetOutputPort());
    writer->SetFileName(copyPath.toUtf8().constData());
    this->check(writer->Write() == 1, "overlay-copy.vti written");
  }

  // 2. Opened as the menu does, with its own preset.
  const vtkIdType volumeUploads = mapper->GetVolumeUploadCount();
  this->check(this->Window->openOverlay(copyPath, "MR-Angio"),
    "the copy opened as an overlay: " + this->Window->lastError());
  this->check(this->Window->hasOverlay() && mapper->GetNumberOfOverlays() == 1 &&
      mapper->GetOverlayProperty(1) == panel->property() && panel->preset() == "MR-Angio",
    "the mapper has the copy as overlay 1 with the panel's property, preset MR-Angio");
  this->screenshot("fused", "overlay: fused");
  this->check(mapper->GetVolumeUploadCount() == volumeUploads + 1,
    QString("the overlay was uploaded once, the volume not again (%1 -> %2 uploads)")
      .arg(volumeUploads)
      .arg(mapper->GetVolumeUploadCount()));
  // (Held to the reference after the window change and with the plane below; this picture to
  // its baseline: each reference frame costs seconds on llvmpipe.)

  // 3. The overlay's window through the panel: uniforms only.
  double w[2];
  panel->window(w);
  this->log(QString("overlay window of the preset: %1..%2").arg(w[0]).arg(w[1]));
  const vtkIdType volumes = mapper->GetVolumeUploadCount();
  const vtkIdType tables = mapper->GetTransferFunctionUploadCount();
  const vtkIdType shaders = mapper->GetShaderBuildCount();
  this->check(panel->setWindowLevel(900.0, 1000.0), "the overlay window set to W 900, L 1000");
  this->screenshot("windowed", "overlay: windowed");
  panel->window(w);
  this->check(w[0] == 550.0 && w[1] == 1450.0, "the mapper's overlay window is 550..1450");
  this->check(mapper->GetVolumeUploadCount() == volumes &&
      mapper->GetTransferFunctionUploadCount() == tables &&
      mapper->GetShaderBuildCount() == shaders,
    QString("the overlay window uploaded nothing and built no shader (volumes %1 -> %2, tables %3 "
            "-> %4, shaders %5 -> %6)")
      .arg(volumes)
      .arg(mapper->GetVolumeUploadCount())
      .arg(tables)
      .arg(mapper->GetTransferFunctionUploadCount())
      .arg(shaders)
      .arg(mapper->GetShaderBuildCount()));
  QFile fused(QDir(this->OutDir).filePath("fused.png"));
  QFile windowed(QDir(this->OutDir).filePath("windowed.png"));
  this->check(fused.open(QIODevice::ReadOnly) && windowed.open(QIODevice::ReadOnly) &&
      fused.readAll() != windowed.readAll(),
    "the overlay window changed the picture");
  this->againstReference("windowed", "overlay: windowed");

  // 4. A clip plane (world) cuts both inputs.
  this->Window->addClipPlane();
  this->Window->clipPlanes()->SetWidgetsVisible(false);
  this->screenshot("clipped", "overlay: clip plane");
  this->againstReference("clipped", "overlay: clip plane");

  // 5. Shading with the overlay (each input its own switch): the volume and the overlay shaded,
  // no upload, the picture changed and held to the reference; then both off again.
  this->Window->setShading(true);
  panel->setShading(true);
  this->screenshot("shaded", "overlay: both shaded");
  this->check(this->Window->volumeProperty()->GetShade() == 1 &&
      panel->property()->GetShade() == 1 && mapper->GetLastRenderDrew() &&
      mapper->GetVolumeUploadCount() == volumes,
    "the volume and the overlay shaded, drawn, no volume uploaded: " + this->Window->lastError());
  QFile clipped(QDir(this->OutDir).filePath("clipped.png"));
  QFile shaded(QDir(this->OutDir).filePath("shaded.png"));
  this->check(clipped.open(QIODevice::ReadOnly) && shaded.open(QIODevice::ReadOnly) &&
      clipped.readAll() != shaded.readAll(),
    "shading changed the fused picture");
  this->againstReference("shaded", "overlay: both shaded");
  panel->setShading(false);
  this->Window->setShading(false);

  // 6. Opacity (a table upload, no volume upload), removal.
  panel->setOpacity(0.4);
  this->render("overlay: opacity 0.4");
  this->check(mapper->GetVolumeUploadCount() == volumes && panel->opacity() == 0.4,
    "the opacity factor uploaded no volume");
  this->Window->removeOverlay();
  this->Window->removeActiveClipPlane();
  this->check(
    !this->Window->hasOverlay() && mapper->GetNumberOfOverlays() == 0, "the overlay is gone");
  this->screenshot("removed", "overlay: removed");
  QFile base(QDir(this->OutDir).filePath("base.png"));
  QFile removed(QDir(this->OutDir).filePath("removed.png"));
  this->check(base.open(QIODevice::ReadOnly) && removed.open(QIODevice::ReadOnly) &&
      base.readAll() == removed.readAll(),
    "without the overlay and the plane the first picture comes back byte for byte");

  this->log(QString("%1 checks, %2 failed").arg(this->Checks).arg(this->Failures));
  return this->Failures == 0 ? 0 : 1;
}

// medvis-viewer: a desktop volume viewer on vtkMedVisRaycastMapper.
//
//   medvis-viewer [--raw-geometry] [--labels FILE] [--overlay PATH [--overlay-preset NAME]
//                 [--overlay-window W,L] [--overlay-opacity F]] [DICOM-folder | volume file]
//                 (no argument: the phantom)
//   medvis-viewer --self-test OUTDIR [--view-size WxH] [--skip-missing] [DATA]
//                 scripted test of every action (MedVisSelfTest), exit code 0 = passed
//   medvis-viewer --self-test OUTDIR --geometry-test [--raw-geometry] DICOM-folder
//                 scripted test of the raw-geometry switch on a tilted or unevenly spaced series
//   medvis-viewer --self-test OUTDIR --labels-test
//                 scripted test of a label map over the phantom (label panel, counters)
//   medvis-viewer --self-test OUTDIR --overlay-test [--view-size WxH] DATA
//                 scripted test of a second series over DATA (overlay panel, window, clip plane,
//                 against the reference raycaster)
//
// --raw-geometry starts with View > "Show raw slice stack" on: DICOM slices as stored, without
// the gantry-tilt correction and the resampling of uneven spacing that are on by default.
// Exit codes: 0 closed (or self-test passed), 1 self-test failed, 2 usage or bad input,
// 3 no display to show the window on, 125 self-test data missing (skipped).
#include "MedVisDisplayCheck.h"
#include "MedVisOverlayPanel.h"
#include "MedVisSelfTest.h"
#include "MedVisViewerWindow.h"

#include "QVTKOpenGLNativeWidget.h"

#include <QApplication>
#include <QFileInfo>
#include <QSurfaceFormat>
#include <QTimer>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <iostream>

namespace
{
int Usage(const char* why)
{
  if (why)
  {
    std::fprintf(stderr, "medvis-viewer: %s\n", why);
  }
  std::fprintf(stderr,
    "usage: medvis-viewer [--raw-geometry] [--labels FILE]\n"
    "                     [--overlay PATH [--overlay-preset NAME] [--overlay-window W,L]\n"
    "                      [--overlay-opacity F]]\n"
    "                     [DICOM-folder | volume.vti|.mha|.mhd|.nrrd|.nhdr|.nii|.nii.gz]\n"
    "       medvis-viewer --self-test OUTDIR [--view-size WxH] [--skip-missing] [DATA]\n"
    "       medvis-viewer --self-test OUTDIR --geometry-test [--raw-geometry] DICOM-folder\n"
    "       medvis-viewer --self-test OUTDIR --labels-test\n"
    "       medvis-viewer --self-test OUTDIR --overlay-test [--view-size WxH] DATA\n"
    "--labels FILE: a label map over the volume (8- or 16-bit integers on its box), listed in\n"
    "the Labels panel (colour, visibility, opacity per label).\n"
    "--overlay PATH: a second series (DICOM folder or volume file) fused over the volume in the\n"
    "same patient frame, with its own preset (default: MR-Angio, CT-Bone for CT), window\n"
    "W,L in its data units and opacity F (0..1, a factor on the preset's); the Overlay group of\n"
    "the controls changes them.\n"
    "--raw-geometry: show DICOM slices as stored (no gantry-tilt correction, no resampling of\n"
    "uneven slice spacing; both are on by default). View > Show raw slice stack switches it.\n");
  return why ? 2 : 0;
}
}

int main(int argc, char* argv[])
{
  QString selfTestDir, data, labels;
  bool selfTest = false, skipMissing = false, rawGeometry = false, geometryTest = false;
  bool labelsTest = false, overlayTest = false;
  QString overlay, overlayPreset;
  double overlayWindow = 0.0, overlayLevel = 0.0, overlayOpacity = -1.0;
  int viewWidth = 640, viewHeight = 480;
  for (int i = 1; i < argc; ++i)
  {
    if (!std::strcmp(argv[i], "--help") || !std::strcmp(argv[i], "-h"))
    {
      return Usage(nullptr);
    }
    else if (!std::strcmp(argv[i], "--self-test"))
    {
      if (i + 1 >= argc)
      {
        return Usage("--self-test needs an output folder");
      }
      selfTest = true;
      selfTestDir = QString::fromLocal8Bit(argv[++i]);
    }
    else if (!std::strcmp(argv[i], "--view-size") && i + 1 < argc)
    {
      char tail = 0;
      if (std::sscanf(argv[++i], "%dx%d%c", &viewWidth, &viewHeight, &tail) != 2 ||
        viewWidth < 64 || viewHeight < 64 || viewWidth > 4096 || viewHeight > 4096)
      {
        return Usage("--view-size wants WxH, 64..4096 each");
      }
    }
    else if (!std::strcmp(argv[i], "--skip-missing"))
    {
      skipMissing = true;
    }
    else if (!std::strcmp(argv[i], "--raw-geometry"))
    {
      rawGeometry = true;
    }
    else if (!std::strcmp(argv[i], "--geometry-test"))
    {
      geometryTest = true;
    }
    else if (!std::strcmp(argv[i], "--labels-test"))
    {
      labelsTest = true;
    }
    else if (!std::strcmp(argv[i], "--overlay-test"))
    {
      overlayTest = true;
    }
    else if (!std::strcmp(argv[i], "--overlay") || !std::strcmp(argv[i], "--overlay-preset"))
    {
      if (i + 1 >= argc)
      {
        return Usage((std::string(argv[i]) + " needs a value").c_str());
      }
      (!std::strcmp(argv[i], "--overlay") ? overlay : overlayPreset) =
        QString::fromLocal8Bit(argv[i + 1]);
      ++i;
    }
    else if (!std::strcmp(argv[i], "--overlay-window"))
    {
      char tail = 0;
      if (i + 1 >= argc ||
        std::sscanf(argv[i + 1], "%lf,%lf%c", &overlayWindow, &overlayLevel, &tail) != 2 ||
        !(overlayWindow > 0.0) || !std::isfinite(overlayWindow) || !std::isfinite(overlayLevel))
      {
        return Usage("--overlay-window wants W,L with a width W > 0, e.g. 1200,1300");
      }
      ++i;
    }
    else if (!std::strcmp(argv[i], "--overlay-opacity"))
    {
      char tail = 0;
      if (i + 1 >= argc || std::sscanf(argv[i + 1], "%lf%c", &overlayOpacity, &tail) != 1 ||
        !(overlayOpacity >= 0.0 && overlayOpacity <= 1.0))
      {
        return Usage("--overlay-opacity wants a factor 0..1");
      }
      ++i;
    }
    else if (!std::strcmp(argv[i], "--labels"))
    {
      if (i + 1 >= argc)
      {
        return Usage("--labels needs a label map file");
      }
      labels = QString::fromLocal8Bit(argv[++i]);
    }
    else if (argv[i][0] == '-' && argv[i][1] == '-')
    {
      return Usage((std::string("unknown option ") + argv[i]).c_str());
    }
    else if (data.isEmpty())
    {
      data = QString::fromLocal8Bit(argv[i]);
    }
    else
    {
      return Usage("more than one data argument");
    }
  }
  if (overlay.isEmpty() &&
    (!overlayPreset.isEmpty() || overlayWindow > 0.0 || overlayOpacity >= 0.0))
  {
    return Usage("--overlay-preset, --overlay-window and --overlay-opacity need --overlay PATH");
  }
  if (overlayTest && (!selfTest || data.isEmpty()))
  {
    return Usage("--overlay-test needs --self-test OUTDIR and the data to fuse");
  }
  if (geometryTest && (!selfTest || data.isEmpty()))
  {
    return Usage("--geometry-test needs --self-test OUTDIR and a DICOM folder");
  }
  if (selfTest && skipMissing && !data.isEmpty() && !QFileInfo::exists(data))
  {
    // ctest's SKIP_RETURN_CODE: the real data is optional, its absence is not a pass.
    std::cout << "SKIPPED: " << data.toStdString() << " does not exist (set MEDVIS_DATA_DIR)"
              << std::endl;
    return 125;
  }

  // Qt aborts (qFatal) when its X display cannot be opened: report that instead.
  std::string noDisplay;
  if (!medvis::CanReachDisplay(noDisplay))
  {
    std::fprintf(stderr, "medvis-viewer: %s\n", noDisplay.c_str());
    return 3;
  }

  // QVTKOpenGLNativeWidget needs a 3.2 core context: set before the application exists.
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  QApplication app(argc, argv);
  QApplication::setApplicationName("medvis-viewer");

  MedVisViewerWindow window;
  window.setRawGeometry(rawGeometry);
  if (selfTest)
  {
    // Small fixed 3D view: stable screenshots, and Mesa's llvmpipe is slow.
    window.setInteractive(false);
    window.view()->setFixedSize(viewWidth, viewHeight);
    window.show();
    int code = 1;
    QTimer::singleShot(0,
      [&]()
      {
        MedVisSelfTest test(&window, selfTestDir, data);
        code = geometryTest ? test.runGeometry()
          : labelsTest      ? test.runLabels()
          : overlayTest     ? test.runOverlay()
                            : test.run();
        app.exit(code);
      });
    app.exec();
    return code;
  }

  window.resize(1200, 850);
  window.show();
  QTimer::singleShot(0,
    [&]()
    {
      if (data.isEmpty())
      {
        window.openPhantom(160);
      }
      else
      {
        window.openPath(data);
      }
      if (!labels.isEmpty() && window.hasVolume())
      {
        window.openLabelFile(labels);
      }
      if (!overlay.isEmpty() && window.hasVolume() && window.openOverlay(overlay, overlayPreset))
      {
        if (overlayWindow > 0.0)
        {
          window.overlayPanel()->setWindowLevel(overlayWindow, overlayLevel);
        }
        if (overlayOpacity >= 0.0)
        {
          window.overlayPanel()->setOpacity(overlayOpacity);
        }
      }
      window.requestRender();
    });
  return app.exec();
}

// Shared pieces of the MedVis C++ tests: image comparison that cannot pass silently, an error
// observer, pixel read-back, and the standard head scene.
#ifndef MedVisTestHelpers_h
#define MedVisTestHelpers_h

#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkCommand.h"
#include "vtkImageData.h"
#include "vtkMedVisHeadPhantomSource.h"
#include "vtkMedVisShrinkStackFilter.h"
#if __has_include("vtkMedVisHeadlessFactory.h") // drivers that link MedVis::RenderingEGL
#include "vtkMedVisHeadlessFactory.h"
#define MEDVIS_TEST_HEADLESS_FACTORY 1
#endif
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkTesting.h"
#include "vtkUnsignedCharArray.h"
#include "vtkVolume.h"
#include "vtkVolumeMapper.h"
#include "vtkVolumeProperty.h"
#include "vtkWindowToImageFilter.h"

#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <iterator>
#include <sstream>
#include <string>

namespace medvistest
{
// With DISPLAY unset or empty, vtkRenderWindow::New() gives the EGL window (docs/HEADLESS.md). The
// library registers its factory when it loads; this reference keeps it linked and registered.
#ifdef MEDVIS_TEST_HEADLESS_FACTORY
inline const bool HeadlessFactoryRegistered = vtkMedVisHeadlessFactory::Install();
#endif

// Failed checks of this test process (each ctest entry runs one test function in its own process).
inline int& Failures()
{
  static int failures = 0;
  return failures;
}

// Checks of this test process, passed or not.
inline int& Checks()
{
  static int checks = 0;
  return checks;
}

// Old-versus-new image comparison (scripts/compare-builds.py). With MEDVIS_CAPTURE_DIR set, every
// capture and every baseline comparison of this process also writes its RGB image there as a PPM,
// named after the process's arguments (paths reduced to their file names, so two build trees give
// the same names) and a sequence number. Unset, nothing is written and nothing is read back twice.
inline std::string CaptureName()
{
  std::ifstream cmdline("/proc/self/cmdline", std::ios::binary);
  std::string all((std::istreambuf_iterator<char>(cmdline)), std::istreambuf_iterator<char>());
  std::string readable;
  std::uint64_t hash = 1469598103934665603ull; // FNV-1a over the reduced arguments
  size_t start = all.find('\0'); // skip argv[0]: the driver's path differs between trees
  while (start != std::string::npos && start + 1 < all.size())
  {
    const size_t end = all.find('\0', start + 1);
    std::string arg = all.substr(start + 1, end == std::string::npos ? end : end - start - 1);
    const size_t slash = arg.find_last_of('/');
    if (slash != std::string::npos)
    {
      arg = arg.substr(slash + 1);
    }
    for (char c : arg)
    {
      hash = (hash ^ static_cast<unsigned char>(c)) * 1099511628211ull;
    }
    hash = (hash ^ 0xffu) * 1099511628211ull;
    if (readable.size() < 60)
    {
      for (char c : arg)
      {
        readable += (std::isalnum(static_cast<unsigned char>(c)) || c == '.') ? c : '_';
      }
      readable += '-';
    }
    start = end;
  }
  std::ostringstream name;
  name << readable.substr(0, 60) << std::hex << hash;
  return name.str();
}

inline void KeepCapture(vtkImageData* image)
{
  const char* dir = std::getenv("MEDVIS_CAPTURE_DIR");
  if (!dir || !*dir || !image)
  {
    return;
  }
  static int sequence = 0;
  static const std::string base = CaptureName();
  int dims[3];
  image->GetDimensions(dims);
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  if (!scalars || scalars->GetNumberOfComponents() < 3)
  {
    return;
  }
  std::ostringstream path;
  path << dir << "/" << base << "-" << sequence++ << ".ppm";
  std::ofstream out(path.str(), std::ios::binary);
  out << "P6\n" << dims[0] << " " << dims[1] << "\n255\n";
  for (vtkIdType i = 0; i < scalars->GetNumberOfTuples(); ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      const double v = scalars->GetComponent(i, c);
      out.put(static_cast<char>(static_cast<unsigned char>(v < 0 ? 0 : (v > 255 ? 255 : v))));
    }
  }
}
}

namespace medvistest
{
// RGB pixels of the window's back buffer after a render.
inline vtkSmartPointer<vtkImageData> CaptureWindow(vtkRenderWindow* window)
{
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->ShouldRerenderOff();
  grab->Update();
  vtkSmartPointer<vtkImageData> image = vtkSmartPointer<vtkImageData>::New();
  image->DeepCopy(grab->GetOutput());
  return image;
}
}

// A check that reports and counts instead of aborting, so one run lists every failing check;
// `what` is streamed into the message. (The message avoids the words ctest treats as VTK errors.)
#define MEDVIS_CHECK_MSG(cond, what)                                                               \
  do                                                                                               \
  {                                                                                                \
    ++medvistest::Checks();                                                                        \
    if (!(cond))                                                                                   \
    {                                                                                              \
      ++medvistest::Failures();                                                                    \
      std::ostringstream medvisCheckMessage;                                                       \
      medvisCheckMessage << what;                                                                  \
      std::cerr << __FILE__ << ":" << __LINE__ << ": check failed: " #cond << " -- "               \
                << medvisCheckMessage.str() << "\n";                                               \
    }                                                                                              \
  } while (false)
#define CHECK(cond) MEDVIS_CHECK_MSG(cond, "")

namespace medvistest
{
// Runs vtkTesting's regression comparison and accepts only PASSED: a missing -V (NOT_RUN), a
// missing file or a different image all fail. `threshold` is vtkTesting's image error.
inline int CompareWithBaseline(int argc, char* argv[], vtkRenderWindow* window, double threshold)
{
  vtkNew<vtkTesting> testing;
  for (int i = 0; i < argc; ++i)
  {
    testing->AddArgument(argv[i]);
  }
  if (!testing->IsValidImageSpecified())
  {
    std::cerr << "ERROR: no baseline image given (-V): the image comparison did not run, which "
                 "is a failure here, never a pass.\n";
    return EXIT_FAILURE;
  }
  testing->SetRenderWindow(window);
  if (std::getenv("MEDVIS_CAPTURE_DIR"))
  {
    KeepCapture(CaptureWindow(window));
  }
  const int result = testing->RegressionTestAndCaptureOutput(threshold, std::cout);
  if (result != vtkTesting::PASSED)
  {
    std::cerr << "ERROR: image comparison against " << testing->GetValidImageFileName()
              << " returned " << result << " (1 = passed).\n";
    return EXIT_FAILURE;
  }
  return EXIT_SUCCESS;
}

// Counts the errors and warnings an object emits (and keeps them off the console).
class ErrorObserver : public vtkCommand
{
public:
  static ErrorObserver* New() { return new ErrorObserver; }
  void Execute(vtkObject*, unsigned long event, void* data) override
  {
    const char* text = static_cast<const char*>(data);
    if (event == vtkCommand::ErrorEvent)
    {
      ++this->Errors;
      this->LastError = text ? text : "";
    }
    else if (event == vtkCommand::WarningEvent)
    {
      ++this->Warnings;
      this->LastWarning = text ? text : "";
    }
  }
  void Watch(vtkObject* object)
  {
    object->AddObserver(vtkCommand::ErrorEvent, this);
    object->AddObserver(vtkCommand::WarningEvent, this);
  }
  void Reset()
  {
    this->Errors = this->Warnings = 0;
    this->LastError.clear();
    this->LastWarning.clear();
  }
  int Errors = 0;
  int Warnings = 0;
  std::string LastError;
  std::string LastWarning;
};

// RGB pixels of the window's back buffer after a render (kept for scripts/compare-builds.py).
inline vtkSmartPointer<vtkImageData> Capture(vtkRenderWindow* window)
{
  vtkSmartPointer<vtkImageData> image = CaptureWindow(window);
  KeepCapture(image);
  return image;
}

// One channel of a pixel of a captured image, in [0, 1].
inline double Pixel(vtkImageData* image, int x, int y, int channel = 0)
{
  auto* values = static_cast<unsigned char*>(image->GetScalarPointer(x, y, 0));
  return values[channel] / 255.0;
}

// Largest difference of any channel of two captures (in [0, 1]); 1 when sizes differ.
inline double MaxDifference(vtkImageData* a, vtkImageData* b)
{
  int da[3], db[3];
  a->GetDimensions(da);
  b->GetDimensions(db);
  if (da[0] != db[0] || da[1] != db[1])
  {
    return 1.0;
  }
  vtkDataArray* sa = a->GetPointData()->GetScalars();
  vtkDataArray* sb = b->GetPointData()->GetScalars();
  double worst = 0.0;
  for (vtkIdType i = 0; i < sa->GetNumberOfValues(); ++i)
  {
    worst = std::max(worst,
      std::abs(sa->GetVariantValue(i).ToDouble() - sb->GetVariantValue(i).ToDouble()) / 255.0);
  }
  return worst;
}

// A window made for deterministic tests: no multisampling, fixed size.
inline void SetUpWindow(vtkRenderWindow* window, int width, int height)
{
  window->SetMultiSamples(0);
  window->SetSize(width, height);
}

// One volume in one renderer in one window of `width` x `height` (SetUpWindow): the scene most
// tests draw. The caller keeps the mapper and the property; the camera is the renderer's.
struct VolumeScene
{
  vtkNew<vtkVolume> Volume;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkRenderWindow> Window;

  VolumeScene(vtkVolumeMapper* mapper, vtkVolumeProperty* property, int width, int height)
  {
    this->Volume->SetMapper(mapper);
    this->Volume->SetProperty(property);
    this->Renderer->AddVolume(this->Volume);
    SetUpWindow(this->Window, width, height);
    this->Window->AddRenderer(this->Renderer);
  }
};

// The CT property the head phantom is always shown with (one definition, in the library).
inline void MakeHeadProperty(vtkVolumeProperty* property)
{
  vtkMedVisHeadPhantomSource::ApplyCTProperty(property);
}

// Grey ramp over [lo, hi] with constant opacity: for projections (MIP, MinIP, average).
inline void MakeGreyProperty(vtkVolumeProperty* property, double lo, double hi, double alpha)
{
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(lo, 0.0, 0.0, 0.0);
  color->AddRGBPoint(hi, 1.0, 1.0, 1.0);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(lo, alpha);
  opacity->AddPoint(hi, alpha);
  property->SetColor(color);
  property->SetScalarOpacity(opacity);
  property->SetInterpolationTypeToLinear();
}

// The standard view of the head: from the front-left, a little above, head up (+z).
inline void FrameHead(vtkRenderer* renderer)
{
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(0.0, 0.0, 0.0);
  camera->SetPosition(0.0, -1.0, 0.0);
  camera->SetViewUp(0.0, 0.0, 1.0);
  camera->Azimuth(-35.0);
  camera->Elevation(20.0);
  renderer->ResetCamera();
  camera->Zoom(1.5);
}

// `image` reduced `shrink` times in plane by block means and repeated `copies` times along z
// (vtkMedVisShrinkStackFilter: issue 16's real-scale volumes, built in memory). Null when the
// memory cannot be had.
inline vtkSmartPointer<vtkImageData> ShrinkStack(vtkImageData* image, int shrink, int copies)
{
  vtkNew<vtkMedVisShrinkStackFilter> filter;
  filter->SetInputData(image);
  filter->SetShrinkFactor(shrink);
  filter->SetCopies(copies);
  filter->Update();
  vtkSmartPointer<vtkImageData> out = filter->GetOutput();
  return out->GetNumberOfPoints() > 0 ? out : nullptr;
}
}

#endif

// The main job on the built-in data: renders the CT-like head phantom with
// vtkMedVisRaycastMapper in composite, MIP and MinIP, writes one PNG per mode and prints how long
// the frames took (first frame, with upload and shader build, and the median of a rotating
// camera). Runs wherever an X server (Xvfb is fine) is available.
//
//   MedVisRenderPhantom [--phantom-size N] [--size WxH] [--frames N] [--out DIR]
#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkExtractVOI.h"
#include "vtkImageData.h"
#include "vtkMedVisHeadPhantomSource.h"
#if __has_include("vtkMedVisHeadlessFactory.h") // MedVis::RenderingEGL: VTK < 9.4 only
#include "vtkMedVisHeadlessFactory.h"
#endif
#include "vtkMedVisRaycastMapper.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkPiecewiseFunction.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtkWindowToImageFilter.h"
#include "vtksys/SystemTools.hxx"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

namespace
{
double Now()
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

int Usage(const char* why)
{
  std::fprintf(stderr,
    "error: %s\nusage: MedVisRenderPhantom [--phantom-size N (16..1024, default 256)] "
    "[--size WxH (default 812x812)] [--frames N (1..1000, default 10)] [--out DIR (default "
    "medvis-output)]\n",
    why);
  return 2;
}

bool ParseInt(const char* text, int lo, int hi, int& value)
{
  char* end = nullptr;
  const long v = std::strtol(text, &end, 10);
  if (!text[0] || *end || v < lo || v > hi)
  {
    return false;
  }
  value = static_cast<int>(v);
  return true;
}

// CT colours and opacities for the phantom: translucent soft tissue, ivory bone.
void CTProperty(vtkVolumeProperty* property)
{
  vtkMedVisHeadPhantomSource::ApplyCTProperty(property);
}

// Grey ramp over [lo, hi], opaque: what MIP and MinIP display.
void GreyProperty(vtkVolumeProperty* property, double lo, double hi)
{
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(lo, 0, 0, 0);
  color->AddRGBPoint(hi, 1, 1, 1);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(lo, 1.0);
  opacity->AddPoint(hi, 1.0);
  property->SetColor(color);
  property->SetScalarOpacity(opacity);
  property->SetInterpolationTypeToLinear();
}

bool WritePNG(vtkRenderWindow* window, const std::string& path)
{
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->ReadFrontBufferOff();
  grab->ShouldRerenderOff();
  vtkNew<vtkPNGWriter> writer;
  // Written beside the target and renamed, so a failure never leaves half a PNG behind.
  const std::string partial = path + ".partial";
  writer->SetFileName(partial.c_str());
  writer->SetInputConnection(grab->GetOutputPort());
  writer->Write();
  if (writer->GetErrorCode() != 0 || std::rename(partial.c_str(), path.c_str()) != 0)
  {
    std::remove(partial.c_str());
    return false;
  }
  return true;
}
}

int main(int argc, char* argv[])
{
  int phantomSize = 256, width = 812, height = 812, frames = 10;
  std::string outDir = "medvis-output";
  for (int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    const char* value = i + 1 < argc ? argv[i + 1] : nullptr;
    if (arg == "-h" || arg == "--help")
    {
      Usage("help requested");
      return 0;
    }
    if (!value)
    {
      return Usage(("missing value after " + arg).c_str());
    }
    if (arg == "--phantom-size")
    {
      if (!ParseInt(value, 16, 1024, phantomSize))
        return Usage("--phantom-size needs an integer in 16..1024");
    }
    else if (arg == "--size")
    {
      const char* x = std::strchr(value, 'x');
      if (!x || !ParseInt(std::string(value, x).c_str(), 16, 8192, width) ||
        !ParseInt(x + 1, 16, 8192, height))
        return Usage("--size needs WxH with 16..8192 pixels each, e.g. 812x812");
    }
    else if (arg == "--frames")
    {
      if (!ParseInt(value, 1, 1000, frames))
        return Usage("--frames needs an integer in 1..1000");
    }
    else if (arg == "--out")
    {
      outDir = value;
    }
    else
    {
      return Usage(("unknown option " + arg).c_str());
    }
    ++i;
  }
  if (!vtksys::SystemTools::MakeDirectory(outDir))
  {
    std::fprintf(stderr, "error: cannot create the output folder %s\n", outDir.c_str());
    return 1;
  }

  double t0 = Now();
  vtkNew<vtkMedVisHeadPhantomSource> phantom;
  phantom->SetDimensions(phantomSize, phantomSize, phantomSize);
  phantom->Update();
  std::printf("phantom: %d^3 int16 CT head (Hounsfield units), generated in %.2f s\n", phantomSize,
    Now() - t0);

  // MinIP of the whole head would show the air around it; clinically MinIP is taken over a
  // slab inside the body, so it gets the central block of the brain (ventricles dark).
  const int a = static_cast<int>(phantomSize * 0.3), b = phantomSize - 1 - a;
  vtkNew<vtkExtractVOI> brain;
  brain->SetInputConnection(phantom->GetOutputPort());
  brain->SetVOI(a, b, a, b, a, b);
  brain->Update();

#if __has_include("vtkMedVisHeadlessFactory.h")
  vtkMedVisHeadlessFactory::Install(); // no DISPLAY: render through EGL
#endif
  vtkNew<vtkRenderWindow> window;
  window->SetSize(width, height);
  window->SetMultiSamples(0);
  vtkNew<vtkRenderer> renderer;
  window->AddRenderer(renderer);

  struct Mode
  {
    const char* Name;
    int Blend;
  };
  const Mode modes[] = { { "composite", vtkVolumeMapper::COMPOSITE_BLEND },
    { "mip", vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND },
    { "minip", vtkVolumeMapper::MINIMUM_INTENSITY_BLEND } };
  for (const Mode& mode : modes)
  {
    vtkNew<vtkMedVisRaycastMapper> mapper;
    vtkNew<vtkVolumeProperty> property;
    mapper->SetBlendMode(mode.Blend);
    if (mode.Blend == vtkVolumeMapper::COMPOSITE_BLEND)
    {
      mapper->SetInputConnection(phantom->GetOutputPort());
      CTProperty(property);
    }
    else if (mode.Blend == vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND)
    {
      mapper->SetInputConnection(phantom->GetOutputPort());
      GreyProperty(property, -200, 1200);
    }
    else
    {
      mapper->SetInputConnection(brain->GetOutputPort());
      GreyProperty(property, -20, 60);
    }
    vtkNew<vtkVolume> volume;
    volume->SetMapper(mapper);
    volume->SetProperty(property);
    renderer->RemoveAllViewProps();
    renderer->AddVolume(volume);
    vtkCamera* camera = renderer->GetActiveCamera();
    camera->SetFocalPoint(0, 0, 0);
    camera->SetPosition(0, -1, 0);
    camera->SetViewUp(0, 0, 1);
    camera->Azimuth(-35);
    camera->Elevation(20);
    renderer->ResetCamera();
    camera->Zoom(mode.Blend == vtkVolumeMapper::MINIMUM_INTENSITY_BLEND ? 1.0 : 1.4);

    double start = Now();
    window->Render();
    window->WaitForCompletion();
    const double first = Now() - start;
    if (!mapper->GetLastRenderDrew())
    {
      std::fprintf(
        stderr, "error: the mapper drew nothing in %s mode (see the errors above)\n", mode.Name);
      return 1;
    }
    const std::string path = outDir + "/phantom-" + mode.Name + ".png";
    if (!WritePNG(window, path))
    {
      std::fprintf(stderr, "error: could not write %s\n", path.c_str());
      return 1;
    }
    std::vector<double> times;
    for (int f = 0; f < frames; ++f)
    {
      camera->Azimuth(360.0 / frames);
      start = Now();
      window->Render();
      window->WaitForCompletion();
      times.push_back(Now() - start);
    }
    std::sort(times.begin(), times.end());
    std::printf("%-9s -> %s  first frame %.3f s (upload + shader build), median of %d rotating "
                "frames %.3f s, %dx%d\n",
      mode.Name, path.c_str(), first, frames, times[times.size() / 2], width, height);
  }
  return 0;
}

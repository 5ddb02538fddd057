// Image-space level of detail (issue 15, item 5): rays on a grid ImageSampleDistance pixels
// apart into the offscreen target, upscaled bilinearly into the window. Checked: distance 1 is
// today's image to the bit (the target is not even used); distances 2 and 4 against the
// full-resolution picture and against the reference raycaster on the same grid (the target's
// own picture, through RenderToImage, and the window's after the upscale against the reference
// upscaled the same way on the CPU); the work counters show the rays dropping by distance^2; an
// isosurface's depth at distance 2 against distance 1; AutoAdjustSampleDistances gives an
// interactive frame a distance > 1 and a still frame 1.
//   TestMedVisImageSampleDistance [-measure]  (-measure: the two levers at equal work, printed)
#include "MedVisOffscreenCompare.h"
#include "MedVisTestHelpers.h"
#include "Private/vtkMedVisFrameTimer.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkContourValues.h"
#include "vtkCubeSource.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkMedVisHeadPhantomSource.h"
#include "vtkMedVisRaycastMapper.h"
#include "vtkMedVisReferenceRaycaster.h"
#include "vtkPointData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <chrono>
#include <cstdio>
#include <cstring>

namespace
{
int& failures = medvistest::Failures();
using Mapper = vtkMedVisRaycastMapper;
constexpr int Width = 120;
constexpr int Height = 100;

struct Frame
{
  vtkSmartPointer<vtkImageData> Shot;
  vtkIdType Fragments = -1;
  vtkIdType Rays = -1;
  vtkIdType Samples = -1;
  double Seconds = 0.0;
};

Frame Counted(vtkRenderWindow* window, Mapper* mapper)
{
  Frame f;
  mapper->WorkCountingOn();
  window->Render();
  f.Fragments = mapper->GetLastWorkCount(Mapper::WORK_FRAGMENTS);
  f.Rays = mapper->GetLastWorkCount(Mapper::WORK_RAYS);
  f.Samples = mapper->GetLastWorkCount(Mapper::WORK_SAMPLES);
  mapper->WorkCountingOff();
  const auto start = std::chrono::steady_clock::now();
  window->Render();
  f.Seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  f.Shot = medvistest::Capture(window);
  return f;
}

// Window depth of a capture's pixels (vtkRenderWindow::GetZbufferData), as a float image.
vtkSmartPointer<vtkImageData> WindowDepth(vtkRenderWindow* window)
{
  vtkNew<vtkFloatArray> z;
  window->GetZbufferData(0, 0, Width - 1, Height - 1, z);
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(Width, Height, 1);
  image->GetPointData()->SetScalars(z);
  return image;
}

// The two levers at the same work on the head: the step grown by `step`, the image distance by
// `image` (work ~ 1 / (step * image^2)); error against the finest still picture.
void Measure(vtkRenderWindow* window, Mapper* mapper, double baseStep)
{
  mapper->SetSampleDistance(0.25 * baseStep);
  mapper->SetImageSampleDistance(1.0f);
  const Frame truth = Counted(window, mapper);
  std::printf("| step factor | image distance | samples | rays | RMSE vs step/4 | max | ms |\n");
  const double levers[][2] = { { 1, 1 }, { 2, 1 }, { 4, 1 }, { 1, 2 }, { 2, 2 }, { 8, 1 },
    { 2, 1.5 }, { 1, 3 }, { 4, 2 }, { 16, 1 }, { 1, 4 }, { 4, 3 }, { 2, 3 }, { 16, 2 }, { 4, 4 } };
  for (const auto& l : levers)
  {
    mapper->SetSampleDistance(baseStep * l[0]);
    mapper->SetImageSampleDistance(static_cast<float>(l[1]));
    const Frame f = Counted(window, mapper);
    const medvistest::ColorError e = medvistest::CompareColor(f.Shot, truth.Shot);
    std::printf("| %.1f | %.1f | %lld | %lld | %.2f | %.0f | %.1f |\n", l[0], l[1],
      static_cast<long long>(f.Samples), static_cast<long long>(f.Rays), e.Rmse, e.Max,
      1e3 * f.Seconds);
  }
  mapper->SetSampleDistance(baseStep);
  mapper->SetImageSampleDistance(1.0f);
}
}

int TestMedVisImageSampleDistance(int argc, char* argv[])
{
  bool measure = false;
  for (int i = 1; i < argc; ++i)
  {
    measure = measure || !std::strcmp(argv[i], "-measure");
  }
  vtkNew<vtkMedVisHeadPhantomSource> head;
  head->SetDimensions(64, 64, 64);
  head->Update();
  const double voxel = head->GetPhysicalSize() / 63.0;

  vtkNew<Mapper> mapper;
  mapper->SetInputConnection(head->GetOutputPort());
  mapper->AutoAdjustSampleDistancesOff();
  mapper->SetSampleDistance(0.5 * voxel);
  vtkNew<vtkVolumeProperty> property;
  medvistest::MakeHeadProperty(property);
  medvistest::VolumeScene scene(mapper, property, Width, Height);
  vtkRenderWindow* window = scene.Window;
  vtkRenderer* renderer = scene.Renderer;
  medvistest::FrameHead(renderer);
  if (measure)
  {
    Measure(window, mapper, voxel);
    return EXIT_SUCCESS;
  }

  // How the frame timer's reduction is shared: the step to 2 first, then the image distance on
  // its ladder (nearest rung), then the step; the clamps hold.
  using Timer = vtkMedVisFrameTimer;
  auto shares =
    [](double r, double maxStep, double minImage, double maxImage, double step, double image)
  {
    const Timer::Levels l = Timer::Share(r, maxStep, minImage, maxImage);
    MEDVIS_CHECK_MSG(std::abs(l.StepFactor - step) < 1e-9 && l.ImageDistance == image,
      "Share(" << r << ", " << maxStep << ", " << minImage << ", " << maxImage << ") = step "
               << l.StepFactor << ", image " << l.ImageDistance);
  };
  shares(1.0, 4.0, 1.0, 10.0, 1.0, 1.0);
  shares(2.0, 4.0, 1.0, 10.0, 2.0, 1.0);
  shares(4.0, 4.0, 1.0, 10.0, 4.0 / 2.25, 1.5);
  shares(8.0, 4.0, 1.0, 10.0, 2.0, 2.0);
  shares(400.0, 4.0, 1.0, 10.0, 4.0, 8.0);
  shares(8.0, 4.0, 1.0, 1.0, 4.0, 1.0);  // no image-space level of detail: the step alone
  shares(8.0, 1.0, 1.0, 10.0, 1.0, 3.0); // no step level of detail: the grid alone (9 >= 8)
  shares(1.0, 4.0, 2.0, 10.0, 1.0, 2.0); // the minimum distance holds while interacting

  // Distance 1 is today's path: the same picture and work, before and after coarser frames.
  CHECK(mapper->GetImageSampleDistance() == 1.0f);
  const Frame full = Counted(window, mapper);
  CHECK(mapper->GetLastImageSampleDistance() == 1.0);
  const vtkIdType directBytes = mapper->GetViewportBufferBytes();
  Frame coarse[2];
  const double distances[2] = { 2.0, 4.0 };
  for (int k = 0; k < 2; ++k)
  {
    mapper->SetImageSampleDistance(static_cast<float>(distances[k]));
    coarse[k] = Counted(window, mapper);
    CHECK(mapper->GetLastImageSampleDistance() == distances[k]);
    CHECK(mapper->GetLastRenderDrew());
  }
  mapper->SetImageSampleDistance(1.0f);
  const Frame again = Counted(window, mapper);
  MEDVIS_CHECK_MSG(medvistest::MaxDifference(full.Shot, again.Shot) == 0.0,
    "distance 1 after coarser frames differs by "
      << 255.0 * medvistest::MaxDifference(full.Shot, again.Shot) << "/255");
  CHECK(
    again.Fragments == full.Fragments && again.Rays == full.Rays && again.Samples == full.Samples);
  CHECK(mapper->GetViewportBufferBytes() >= directBytes);

  // Rays and fragments drop by about distance^2 (the footprint's edge adds a rim of rays).
  std::printf("distance 1: %lld fragments, %lld rays, %lld samples\n",
    static_cast<long long>(full.Fragments), static_cast<long long>(full.Rays),
    static_cast<long long>(full.Samples));
  for (int k = 0; k < 2; ++k)
  {
    const double d2 = distances[k] * distances[k];
    const double rayRatio = full.Rays / static_cast<double>(std::max<vtkIdType>(1, coarse[k].Rays));
    const double fragmentRatio =
      full.Fragments / static_cast<double>(std::max<vtkIdType>(1, coarse[k].Fragments));
    std::printf("distance %.0f: %lld fragments (1/%.2f), %lld rays (1/%.2f), %lld samples\n",
      distances[k], static_cast<long long>(coarse[k].Fragments), fragmentRatio,
      static_cast<long long>(coarse[k].Rays), rayRatio, static_cast<long long>(coarse[k].Samples));
    MEDVIS_CHECK_MSG(rayRatio > 0.8 * d2 && rayRatio < 1.2 * d2,
      "distance " << distances[k] << ": rays fell by " << rayRatio << ", not about " << d2);
    CHECK(fragmentRatio > 0.7 * d2 && fragmentRatio < 1.2 * d2);
  }

  // Against the full-resolution picture: what the coarser grid loses on the phantom's sharp
  // edges at 120 x 100 (bounds: the measured RMSE 8.8 and 15.0 / 255, a quarter above them).
  const double fullRmseBound[2] = { 11.0, 19.0 };
  for (int k = 0; k < 2; ++k)
  {
    const medvistest::ColorError e = medvistest::CompareColor(coarse[k].Shot, full.Shot);
    std::printf("distance %.0f vs full resolution: RMSE %.2f, max %.0f (8-bit)\n", distances[k],
      e.Rmse, e.Max);
    MEDVIS_CHECK_MSG(e.Pixels == Width * Height && e.Rmse > 0.0 && e.Rmse <= fullRmseBound[k],
      "distance " << distances[k] << " vs full: RMSE " << e.Rmse);
  }

  // Against the reference on the same grid: the target's picture (RenderToImage) and the
  // window's after the upscale against the reference upscaled the same way on the CPU. Each
  // grid pixel is one ray as at full resolution, so the bound is the full-resolution picture's
  // own error against the reference (measured here, each run) with a quarter more; the grid's
  // pictures hold relatively more edge pixels, where the errors are.
  vtkNew<vtkMedVisReferenceRaycaster> fullReference;
  fullReference->SetRenderer(renderer);
  fullReference->SetVolume(scene.Volume);
  fullReference->SetSettingsFrom(mapper);
  fullReference->SetStepsPerVoxel(8);
  CHECK(fullReference->Render());
  const medvistest::ColorError fullError =
    medvistest::CompareColor(full.Shot, fullReference->GetOutput());
  std::printf(
    "distance 1 vs reference: RMSE %.2f max %.0f (8-bit)\n", fullError.Rmse, fullError.Max);
  CHECK(fullError.Pixels == Width * Height && fullError.Rmse > 0.0);
  const double rmseBound = 1.25 * fullError.Rmse, maxBound = 1.25 * fullError.Max;
  for (int k = 0; k < 2; ++k)
  {
    const int gw = static_cast<int>(Width / distances[k]);
    const int gh = static_cast<int>(Height / distances[k]);
    mapper->SetImageSampleDistance(static_cast<float>(distances[k]));
    mapper->RenderToImageOn();
    window->Render();
    vtkNew<vtkImageData> grid;
    mapper->GetColorImage(grid);
    mapper->RenderToImageOff();
    window->Render();
    vtkSmartPointer<vtkImageData> shot = medvistest::Capture(window);
    int dims[3];
    grid->GetDimensions(dims);
    MEDVIS_CHECK_MSG(dims[0] == gw && dims[1] == gh,
      "grid of distance " << distances[k] << ": " << dims[0] << " x " << dims[1]);
    vtkNew<vtkMedVisReferenceRaycaster> reference;
    reference->SetRenderer(renderer);
    reference->SetVolume(scene.Volume);
    reference->SetSettingsFrom(mapper);
    reference->SetStepsPerVoxel(8);
    reference->SetSize(gw, gh);
    if (!reference->Render())
    {
      MEDVIS_CHECK_MSG(false, "the reference did not render");
      continue;
    }
    const medvistest::ColorError onGrid = medvistest::CompareColor(grid, reference->GetOutput());
    vtkSmartPointer<vtkImageData> upscaled =
      medvistest::Upscale(reference->GetOutput(), Width, Height);
    const medvistest::ColorError inWindow = medvistest::CompareColor(shot, upscaled);
    std::printf("distance %.0f vs reference: grid %dx%d RMSE %.2f max %.0f; window RMSE %.2f max "
                "%.0f (8-bit)\n",
      distances[k], gw, gh, onGrid.Rmse, onGrid.Max, inWindow.Rmse, inWindow.Max);
    MEDVIS_CHECK_MSG(onGrid.Pixels == gw * gh && onGrid.Rmse <= rmseBound && onGrid.Max <= maxBound,
      "grid vs reference: RMSE " << onGrid.Rmse << " max " << onGrid.Max);
    MEDVIS_CHECK_MSG(
      inWindow.Pixels == Width * Height && inWindow.Rmse <= rmseBound && inWindow.Max <= maxBound,
      "window vs upscaled reference: RMSE " << inWindow.Rmse << " max " << inWindow.Max);
  }
  mapper->SetImageSampleDistance(1.0f);

  // Isosurface depth at distance 2. The target's depth (RenderToImage) is the reference's on the
  // same grid; the window gets it through the upscale (the bilinear blend of the four texels the
  // colour lookup reads where all four hold a surface, else the nearest: the shader's rule,
  // redone on the CPU here to the depth buffer's precision); against the full-resolution depth
  // it differs by what a grid twice as coarse cannot know (measured and printed: a median of
  // about 0.7 voxel on this small view, large at the silhouettes of inner layers).
  mapper->SetBlendModeToIsoSurface();
  property->GetIsoSurfaceValues()->SetNumberOfContours(1);
  property->GetIsoSurfaceValues()->SetValue(0, 500.0);
  window->Render();
  vtkSmartPointer<vtkImageData> isoFull = WindowDepth(window);
  mapper->SetImageSampleDistance(2.0f);
  window->Render();
  vtkSmartPointer<vtkImageData> isoCoarse = WindowDepth(window);
  mapper->RenderToImageOn();
  window->Render();
  vtkNew<vtkImageData> gridDepth;
  mapper->GetDepthImage(gridDepth);
  mapper->RenderToImageOff();
  int gd[3];
  gridDepth->GetDimensions(gd);
  vtkNew<vtkMedVisReferenceRaycaster> isoReference;
  isoReference->SetRenderer(renderer);
  isoReference->SetVolume(scene.Volume);
  isoReference->SetSettingsFrom(mapper);
  isoReference->SetSize(Width / 2, Height / 2);
  CHECK(gd[0] == Width / 2 && gd[1] == Height / 2 && isoReference->Render());
  const medvistest::DepthError g =
    medvistest::CompareDepth(renderer, gridDepth, isoReference->GetDepth());
  std::printf("isosurface depth on the grid of distance 2 vs reference: %lld pixels both hit, "
              "%lld one only; median %.3f mm, 95%% %.3f mm\n",
    g.Both, g.OnlyOne, g.MedianWorld, g.P95World);
  CHECK(g.Both > 500 && g.OnlyOne <= 0.01 * g.Both && g.MedianWorld <= 0.01 * voxel);
  vtkDataArray* gz = gridDepth->GetPointData()->GetScalars();
  double worst = 0.0;
  for (int y = 0; y < Height && gz; ++y)
  {
    for (int x = 0; x < Width; ++x)
    {
      const double px = (x + 0.5) / Width * gd[0] - 0.5, py = (y + 0.5) / Height * gd[1] - 0.5;
      const int bx = static_cast<int>(std::floor(px)), by = static_cast<int>(std::floor(py));
      double nearest = 1.0, blended = 0.0;
      int hits = 0;
      for (int k = 0; k < 4; ++k)
      {
        const int cx = std::min(gd[0] - 1, std::max(0, bx + (k & 1)));
        const int cy = std::min(gd[1] - 1, std::max(0, by + (k >> 1)));
        const double z = gz->GetComponent(static_cast<vtkIdType>(cy) * gd[0] + cx, 0);
        blended +=
          ((k & 1) ? px - bx : 1.0 - (px - bx)) * ((k >> 1) ? py - by : 1.0 - (py - by)) * z;
        hits += z < 1.0 ? 1 : 0;
        nearest = std::min(nearest, z);
      }
      const double expected = hits == 4 ? blended : nearest;
      const double got = isoCoarse->GetPointData()->GetScalars()->GetComponent(y * Width + x, 0);
      worst = std::max(worst, std::abs(got - expected));
    }
  }
  MEDVIS_CHECK_MSG(gz && worst <= 1e-5, "upscaled depth off its definition by " << worst);
  const medvistest::DepthError d = medvistest::CompareDepth(renderer, isoCoarse, isoFull);
  std::printf("isosurface depth in the window, distance 2 vs 1: %lld pixels both hit, %lld one "
              "only; median %.3f mm, 95%% %.3f mm, mean %.3f mm, max %.3f mm (voxel %.3f mm)\n",
    d.Both, d.OnlyOne, d.MedianWorld, d.P95World, d.MeanWorld, d.MaxWorld, voxel);
  CHECK(d.Both > 2000 && d.OnlyOne < 0.1 * d.Both && d.MedianWorld < voxel);
  mapper->SetImageSampleDistance(1.0f);
  mapper->SetBlendModeToComposite();

  // Opaque geometry occludes on the coarse grid: inside a box in front of the head (more than
  // one ray spacing from its edge) the window shows the box alone, as without the volume.
  {
    vtkSmartPointer<vtkActor> actor = medvistest::AddOccluderBox(renderer);
    renderer->ResetCameraClippingRange();
    scene.Volume->VisibilityOff();
    window->Render();
    vtkSmartPointer<vtkImageData> boxOnly = medvistest::Capture(window);
    scene.Volume->VisibilityOn();
    mapper->SetImageSampleDistance(2.0f);
    window->Render();
    vtkSmartPointer<vtkImageData> withVolume = medvistest::Capture(window);
    mapper->SetImageSampleDistance(1.0f);
    long long inside = 0, changed = 0, outside = 0;
    auto box = [&](int x, int y)
    {
      return x >= 0 && y >= 0 && x < Width && y < Height &&
        medvistest::Pixel(boxOnly, x, y, 1) > 0.5 && medvistest::Pixel(boxOnly, x, y, 0) < 0.5;
    };
    for (int y = 0; y < Height; ++y)
    {
      for (int x = 0; x < Width; ++x)
      {
        bool deep = true;
        for (int dy = -3; dy <= 3 && deep; ++dy)
        {
          for (int dx = -3; dx <= 3 && deep; ++dx)
          {
            deep = box(x + dx, y + dy);
          }
        }
        bool differs = false;
        for (int c = 0; c < 3; ++c)
        {
          differs = differs ||
            medvistest::Pixel(boxOnly, x, y, c) != medvistest::Pixel(withVolume, x, y, c);
        }
        inside += deep ? 1 : 0;
        changed += deep && differs ? 1 : 0;
        outside += !box(x, y) && differs ? 1 : 0;
      }
    }
    std::printf("occlusion at distance 2: %lld pixels deep inside the box, %lld changed; %lld "
                "pixels outside show the volume\n",
      inside, changed, outside);
    CHECK(inside > 200 && changed == 0 && outside > 1000);
    renderer->RemoveActor(actor);
    renderer->ResetCameraClippingRange();
  }

  // AutoAdjust: an interactive frame (10 us asked: no renderer makes it) casts fewer rays, a
  // still one casts one per pixel again.
  mapper->AutoAdjustSampleDistancesOn();
  mapper->SetImageSampleDistance(3.0f); // not used with AutoAdjust
  window->SetDesiredUpdateRate(0.0001);
  window->Render();
  CHECK(mapper->GetLastImageSampleDistance() == 1.0);
  vtkSmartPointer<vtkImageData> still = medvistest::Capture(window);
  window->SetDesiredUpdateRate(1e5);
  for (int i = 0; i < 8; ++i)
  {
    window->Render();
  }
  std::printf("AutoAdjust, interactive: image distance %.2f, step factor %.2f\n",
    mapper->GetLastImageSampleDistance(), mapper->GetLastSampleDistanceFactor());
  CHECK(mapper->GetLastImageSampleDistance() > 1.0);
  CHECK(mapper->GetLastImageSampleDistance() <= mapper->GetMaximumImageSampleDistance());
  CHECK(mapper->GetLastSampleDistanceFactor() > 1.0);
  mapper->SetMaximumImageSampleDistance(2.0f);
  window->Render();
  CHECK(mapper->GetLastImageSampleDistance() == 2.0);
  window->SetDesiredUpdateRate(0.0001);
  window->Render();
  CHECK(
    mapper->GetLastImageSampleDistance() == 1.0 && mapper->GetLastSampleDistanceFactor() == 1.0);
  MEDVIS_CHECK_MSG(medvistest::MaxDifference(still, medvistest::Capture(window)) == 0.0,
    "the still frame after interaction differs from the one before");
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}

// The work counters (WorkCounting, issue 14) count what the ray loop does, and counting does not
// change the picture. An axis-aligned box seen straight on gives counts known in advance (every
// footprint pixel one ray, every ray the same number of samples); on the head, skipping leaves
// the samples that change the pixel exactly as they are and only removes the others.
#include "MedVisTestHelpers.h"

#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkImageData.h"
#include "vtkMedVisHeadPhantomSource.h"
#include "vtkMedVisRaycastMapper.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"

#include <cmath>
#include <cstdio>
#include <string>

namespace
{
int& failures = medvistest::Failures();
using Mapper = vtkMedVisRaycastMapper;

struct Counts
{
  vtkIdType V[Mapper::WORK_COUNTER_COUNT];
};

// Renders one counted frame and returns its counters and its picture.
Counts CountedFrame(vtkRenderWindow* window, Mapper* mapper, vtkSmartPointer<vtkImageData>* shot)
{
  mapper->WorkCountingOn();
  window->Render();
  Counts c;
  for (int k = 0; k < Mapper::WORK_COUNTER_COUNT; ++k)
  {
    c.V[k] = mapper->GetLastWorkCount(k);
  }
  if (shot)
  {
    *shot = medvistest::Capture(window);
  }
  mapper->WorkCountingOff();
  return c;
}

void Print(const char* what, const Counts& c)
{
  std::printf("%-34s fragments %lld rays %lld samples %lld visible %lld bricks %lld leapt %lld\n",
    what, static_cast<long long>(c.V[Mapper::WORK_FRAGMENTS]),
    static_cast<long long>(c.V[Mapper::WORK_RAYS]),
    static_cast<long long>(c.V[Mapper::WORK_SAMPLES]),
    static_cast<long long>(c.V[Mapper::WORK_VISIBLE_SAMPLES]),
    static_cast<long long>(c.V[Mapper::WORK_BRICKS_VISITED]),
    static_cast<long long>(c.V[Mapper::WORK_BRICKS_LEAPT]));
}

// Pixels of a capture with any channel above zero.
vtkIdType LitPixels(vtkImageData* image)
{
  vtkDataArray* s = image->GetPointData()->GetScalars();
  vtkIdType lit = 0;
  for (vtkIdType i = 0; i < s->GetNumberOfTuples(); ++i)
  {
    bool any = false;
    for (int c = 0; c < s->GetNumberOfComponents(); ++c)
    {
      any = any || s->GetComponent(i, c) > 0.0;
    }
    lit += any ? 1 : 0;
  }
  return lit;
}

// A uniform 40x30x20 box seen straight down its z axis in parallel projection: every pixel of
// its footprint casts one ray through the whole depth of 19 voxels, and every sample is visible.
// `halfEmpty`: the voxels from x = 24 on are 0 and transparent, so that the brick proxy is drawn;
// then only the picture is checked (rays along the box's faces and along the empty half's face).
void CheckBox(bool halfEmpty)
{
  vtkNew<vtkImageData> image;
  image->SetDimensions(40, 30, 20);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  auto* v = static_cast<unsigned char*>(image->GetScalarPointer());
  for (int i = 0; i < 40 * 30 * 20; ++i)
  {
    v[i] = halfEmpty && i % 40 >= 24 ? 0 : 100;
  }
  vtkNew<Mapper> mapper;
  mapper->SetInputData(image);
  mapper->AutoAdjustSampleDistancesOff();
  mapper->SetSampleDistance(0.5);
  vtkNew<vtkVolumeProperty> property;
  medvistest::MakeGreyProperty(property, 0.0, 255.0, 0.02); // faint: no ray terminates early
  if (halfEmpty)
  {
    vtkPiecewiseFunction* opacity = property->GetScalarOpacity();
    opacity->AddPoint(0.0, 0.0);
    opacity->AddPoint(50.0, 0.0);
  }
  medvistest::VolumeScene scene(mapper, property, 120, 100);
  vtkRenderer* renderer = scene.Renderer;
  vtkRenderWindow* window = scene.Window;
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->ParallelProjectionOn();
  camera->SetFocalPoint(19.5, 14.5, 9.5);
  camera->SetPosition(19.5, 14.5, 200.0);
  camera->SetViewUp(0.0, 1.0, 0.0);
  camera->SetParallelScale(30.0);
  renderer->ResetCameraClippingRange();

  mapper->ProxyGeometryOff();
  window->Render();
  vtkSmartPointer<vtkImageData> noProxy = medvistest::Capture(window);
  mapper->ProxyGeometryOn();
  window->Render();
  CHECK(mapper->GetLastWorkCount(Mapper::WORK_SAMPLES) == -1); // not counted
  vtkSmartPointer<vtkImageData> plain = medvistest::Capture(window);
  // Rays along the box's faces sample the data on them: the proxy of the visible bricks must not
  // lose them (its faces on the data box stand half a voxel outside it).
  MEDVIS_CHECK_MSG(medvistest::MaxDifference(plain, noProxy) == 0.0,
    "box: the proxy changed the picture by " << 255.0 * medvistest::MaxDifference(plain, noProxy)
                                             << "/255");
  std::printf("box%s: %lld proxy faces, %lld lit pixels\n", halfEmpty ? ", half empty" : "",
    static_cast<long long>(mapper->GetLastProxyFaceCount()),
    static_cast<long long>(LitPixels(plain)));
  if (halfEmpty)
  {
    CHECK(mapper->GetLastProxyFaceCount() > 0);
    CHECK(LitPixels(plain) > 500);
    return;
  }
  // Every brick visible: the proxy would save nothing and is not drawn.
  CHECK(mapper->GetLastProxyFaceCount() == 0);
  vtkSmartPointer<vtkImageData> counted;
  const Counts c = CountedFrame(window, mapper, &counted);
  Print("box, straight on", c);
  MEDVIS_CHECK_MSG(medvistest::MaxDifference(plain, counted) == 0.0,
    "counting changed the picture by " << 255.0 * medvistest::MaxDifference(plain, counted));
  // One fragment per pixel of the pass's rectangle, one ray per lit pixel.
  const vtkIdType lit = LitPixels(plain);
  MEDVIS_CHECK_MSG(
    c.V[Mapper::WORK_RAYS] == lit, "rays " << c.V[Mapper::WORK_RAYS] << ", lit pixels " << lit);
  CHECK(lit > 1000);
  CHECK(c.V[Mapper::WORK_FRAGMENTS] >= c.V[Mapper::WORK_RAYS]);
  CHECK(c.V[Mapper::WORK_FRAGMENTS] <= 120 * 100);
  // Depth 19 at step 0.5: the entry sample, then 38 steps, the last on the exit point; when
  // float rounding leaves the 38th step a hair short of the exit, the exit point is one more
  // sample (40). Either way every ray takes the same number.
  const vtkIdType rays = std::max<vtkIdType>(1, c.V[Mapper::WORK_RAYS]);
  const vtkIdType perRay = c.V[Mapper::WORK_SAMPLES] / rays;
  MEDVIS_CHECK_MSG(c.V[Mapper::WORK_SAMPLES] % rays == 0 && (perRay == 39 || perRay == 40),
    "samples per ray " << static_cast<double>(c.V[Mapper::WORK_SAMPLES]) / rays
                       << ", expected 39 or 40 on every ray");
  CHECK(c.V[Mapper::WORK_VISIBLE_SAMPLES] == c.V[Mapper::WORK_SAMPLES]);
  // A uniform box is visible everywhere: skipping visits bricks and leaps none.
  CHECK(c.V[Mapper::WORK_BRICKS_VISITED] > 0);
  CHECK(c.V[Mapper::WORK_BRICKS_LEAPT] == 0);
  mapper->EmptySpaceSkippingOff();
  const Counts off = CountedFrame(window, mapper, nullptr);
  CHECK(off.V[Mapper::WORK_SAMPLES] == c.V[Mapper::WORK_SAMPLES]);
  CHECK(off.V[Mapper::WORK_BRICKS_VISITED] == 0);
}

// The head: skipping on and off take the very same visible samples; skipping takes fewer in all.
// `proxy` 1: the frame draws the proxy of visible bricks, which also saves rays and brick visits;
// 0: it does not (every brick visible, or a mode it does not serve); -1: either.
// `extremes`: MIP or MinIP, which leap inside the loop only without the proxy.
void CheckHead(const char* what, vtkRenderWindow* window, Mapper* mapper, bool expectLeaps,
  int proxy, bool extremes = false)
{
  mapper->EmptySpaceSkippingOff();
  vtkSmartPointer<vtkImageData> fullShot;
  const Counts full = CountedFrame(window, mapper, &fullShot);
  mapper->EmptySpaceSkippingOn();
  mapper->ProxyGeometryOff();
  vtkSmartPointer<vtkImageData> noProxyShot;
  const Counts noProxy = CountedFrame(window, mapper, &noProxyShot);
  CHECK(mapper->GetLastProxyFaceCount() == 0);
  mapper->ProxyGeometryOn();
  window->Render();
  MEDVIS_CHECK_MSG(proxy < 0 || (mapper->GetLastProxyFaceCount() > 0) == (proxy == 1),
    what << ": proxy faces " << mapper->GetLastProxyFaceCount());
  vtkSmartPointer<vtkImageData> plain = medvistest::Capture(window);
  vtkSmartPointer<vtkImageData> skipShot;
  const Counts skip = CountedFrame(window, mapper, &skipShot);
  Print((std::string(what) + ", full march").c_str(), full);
  Print((std::string(what) + ", skipping, no proxy").c_str(), noProxy);
  Print((std::string(what) + ", skipping").c_str(), skip);
  MEDVIS_CHECK_MSG(medvistest::MaxDifference(noProxyShot, skipShot) == 0.0,
    what << ": the proxy changed the picture");
  // Without the proxy every ray in the box is marched; with it, only those meeting visible bricks.
  CHECK(noProxy.V[Mapper::WORK_RAYS] == full.V[Mapper::WORK_RAYS]);
  if (!extremes)
  {
    CHECK(noProxy.V[Mapper::WORK_SAMPLES] == skip.V[Mapper::WORK_SAMPLES]);
  }
  else
  {
    // The proxy cuts the rays to the bricks that reach into the window; no leaps inside.
    CHECK(skip.V[Mapper::WORK_SAMPLES] <= full.V[Mapper::WORK_SAMPLES]);
    CHECK(skip.V[Mapper::WORK_BRICKS_VISITED] == 0);
  }
  // (MIP and MinIP count a new extreme inside the window as visible; with the proxy, values in
  // the table's flat end are not taken at all, so they may count fewer.)
  CHECK(
    extremes || noProxy.V[Mapper::WORK_VISIBLE_SAMPLES] == skip.V[Mapper::WORK_VISIBLE_SAMPLES]);
  if (proxy == 1 && expectLeaps && !extremes)
  {
    MEDVIS_CHECK_MSG(skip.V[Mapper::WORK_RAYS] < noProxy.V[Mapper::WORK_RAYS] &&
        skip.V[Mapper::WORK_BRICKS_VISITED] < noProxy.V[Mapper::WORK_BRICKS_VISITED],
      what << ": the proxy saved no rays or brick visits");
  }
  MEDVIS_CHECK_MSG(
    medvistest::MaxDifference(plain, skipShot) == 0.0, what << ": counting changed the picture");
  MEDVIS_CHECK_MSG(
    medvistest::MaxDifference(fullShot, skipShot) == 0.0, what << ": skipping changed the picture");
  CHECK(full.V[Mapper::WORK_FRAGMENTS] == skip.V[Mapper::WORK_FRAGMENTS]);
  CHECK(skip.V[Mapper::WORK_RAYS] <= full.V[Mapper::WORK_RAYS]);
  MEDVIS_CHECK_MSG(extremes
      ? skip.V[Mapper::WORK_VISIBLE_SAMPLES] <= full.V[Mapper::WORK_VISIBLE_SAMPLES]
      : full.V[Mapper::WORK_VISIBLE_SAMPLES] == skip.V[Mapper::WORK_VISIBLE_SAMPLES],
    what << ": visible samples " << full.V[Mapper::WORK_VISIBLE_SAMPLES] << " full, "
         << skip.V[Mapper::WORK_VISIBLE_SAMPLES] << " skipping");
  CHECK(skip.V[Mapper::WORK_VISIBLE_SAMPLES] <= skip.V[Mapper::WORK_SAMPLES]);
  CHECK(skip.V[Mapper::WORK_VISIBLE_SAMPLES] > 0);
  CHECK(full.V[Mapper::WORK_BRICKS_VISITED] == 0 && full.V[Mapper::WORK_BRICKS_LEAPT] == 0);
  CHECK(skip.V[Mapper::WORK_BRICKS_LEAPT] <= skip.V[Mapper::WORK_BRICKS_VISITED]);
  if (expectLeaps && !extremes)
  {
    CHECK(skip.V[Mapper::WORK_BRICKS_LEAPT] > 0);
    MEDVIS_CHECK_MSG(skip.V[Mapper::WORK_SAMPLES] < full.V[Mapper::WORK_SAMPLES],
      what << ": skipping took " << skip.V[Mapper::WORK_SAMPLES] << " samples, the full march "
           << full.V[Mapper::WORK_SAMPLES]);
  }
}
}

int TestMedVisWorkCounters(int, char*[])
{
  CheckBox(false);
  CheckBox(true);

  vtkNew<vtkMedVisHeadPhantomSource> phantom;
  phantom->SetDimensions(80, 88, 72);
  vtkNew<Mapper> mapper;
  mapper->SetInputConnection(phantom->GetOutputPort());
  mapper->AutoAdjustSampleDistancesOff();
  mapper->SetSampleDistance(0.8);
  vtkNew<vtkVolumeProperty> property;
  medvistest::MakeHeadProperty(property);
  medvistest::VolumeScene scene(mapper, property, 140, 140);
  vtkRenderWindow* window = scene.Window;
  vtkVolume* volume = scene.Volume;
  medvistest::FrameHead(scene.Renderer);

  CheckHead("composite, CT look", window, mapper, true, 1);
  mapper->SetWindow(300.0, 1500.0);
  CheckHead("composite, bone window", window, mapper, true, 1);
  mapper->ResetWindow();
  vtkNew<vtkVolumeProperty> grey;
  medvistest::MakeGreyProperty(grey, -1000.0, 1100.0, 0.05);
  volume->SetProperty(grey);
  mapper->SetBlendMode(vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND);
  CheckHead("MIP", window, mapper, false, 0, true); // every brick reaches into the window
  // A bone window: only the bricks reaching above 300 HU are kept, the rays are cut to them.
  mapper->SetWindow(300.0, 1100.0);
  CheckHead("MIP, bone window", window, mapper, false, 1, true);
  mapper->ResetWindow();
  mapper->SetBlendMode(vtkVolumeMapper::MINIMUM_INTENSITY_BLEND);
  CheckHead("MinIP", window, mapper, false, 0, true);
  mapper->SetWindow(-1000.0, -500.0);
  CheckHead("MinIP, air window", window, mapper, false, -1, true);
  mapper->ResetWindow();
  mapper->SetBlendMode(vtkVolumeMapper::ADDITIVE_BLEND);
  CheckHead("additive", window, mapper, false, 0); // every brick visible: nothing to save
  // Not counting again: the counters say so.
  window->Render();
  CHECK(mapper->GetLastWorkCount(Mapper::WORK_RAYS) == -1);
  CHECK(mapper->GetLastWorkCount(99) == -1);

  std::printf("%d checks, %d failure(s)\n", medvistest::Checks(), failures);
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}

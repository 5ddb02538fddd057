// GL objects follow their context: a mapper that outlives its render window has its objects
// freed by the window before the context dies, and is then destroyed without touching the dead
// window (no dangling pointer, no GL call on a dead context). At most 16 shader variants stay
// compiled (each program holds megabytes of driver memory; bench/soak found the growth), the
// least recently used is rebuilt when needed again, and ReleaseGraphicsResources frees them all.
#include "MedVisTestHelpers.h"

#include "Private/vtkMedVisOpenGL.h"
#include "vtkMedVisHeadPhantomSource.h"
#include "vtkMedVisRaycastMapper.h"

#include <algorithm>
#include <cstdio>

namespace
{
int& failures = medvistest::Failures();

bool RenderIn(vtkRenderWindow* window, vtkMedVisRaycastMapper* mapper)
{
  vtkNew<vtkVolumeProperty> property;
  medvistest::MakeHeadProperty(property);
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(property);
  vtkNew<vtkRenderer> renderer;
  renderer->AddVolume(volume);
  medvistest::SetUpWindow(window, 64, 64);
  window->AddRenderer(renderer);
  medvistest::FrameHead(renderer);
  window->Render();
  return mapper->GetLastRenderDrew();
}

// GL program objects alive in the current context (names are small integers here).
int LivePrograms()
{
  int count = 0;
  for (GLuint name = 1; name < 4096; ++name)
  {
    count += glIsProgram(name) == GL_TRUE ? 1 : 0;
  }
  return count;
}

void CheckVariantCap(vtkAlgorithm* source)
{
  vtkNew<vtkRenderWindow> window;
  medvistest::SetUpWindow(window, 48, 48);
  vtkNew<vtkRenderer> renderer;
  window->AddRenderer(renderer);
  vtkNew<vtkMedVisRaycastMapper> mapper;
  mapper->SetInputConnection(source->GetOutputPort());
  vtkNew<vtkVolumeProperty> property;
  medvistest::MakeHeadProperty(property);
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(property);
  renderer->AddVolume(volume);
  medvistest::FrameHead(renderer);
  volume->SetVisibility(0);
  window->Render();
  window->MakeCurrent();
  const int vtkPrograms = LivePrograms(); // the window's own, before any of ours
  volume->SetVisibility(1);
  window->Render();
  CHECK(mapper->GetLastRenderDrew());
  vtkSmartPointer<vtkImageData> first = medvistest::Capture(window);
  const vtkIdType builds = mapper->GetShaderBuildCount();

  // 23 more variants: 6 blend modes x jitter x skipping, less the first (composite, no jitter,
  // skipping on).
  const int modes[] = { vtkVolumeMapper::COMPOSITE_BLEND, vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND,
    vtkVolumeMapper::MINIMUM_INTENSITY_BLEND, vtkVolumeMapper::AVERAGE_INTENSITY_BLEND,
    vtkVolumeMapper::ADDITIVE_BLEND, vtkMedVisRaycastMapper::DRR_BLEND };
  int variants = 1, peak = 0;
  for (int mode : modes)
  {
    for (int jitter = 0; jitter < 2; ++jitter)
    {
      for (int skipping = 1; skipping >= 0; --skipping)
      {
        if (mode == vtkVolumeMapper::COMPOSITE_BLEND && !jitter && skipping)
        {
          continue;
        }
        mapper->SetBlendMode(mode);
        mapper->SetUseJittering(jitter);
        mapper->SetEmptySpaceSkipping(skipping);
        window->Render();
        CHECK(mapper->GetLastRenderDrew());
        ++variants;
        window->MakeCurrent();
        peak = std::max(peak, LivePrograms() - vtkPrograms);
      }
    }
  }
  std::printf("%d variants built (%lld builds), at most %d of our programs alive at once, %d GL "
              "objects held\n",
    variants, static_cast<long long>(mapper->GetShaderBuildCount() - builds + 1), peak,
    mapper->GetNumberOfGraphicsResources());
  CHECK(variants == 24);
  CHECK(mapper->GetShaderBuildCount() == builds + 23);
  // The cap of 16 ray-pass variants, and the brick proxy's one program where a frame drew it.
  MEDVIS_CHECK_MSG(
    peak == 16 || peak == 16 + 1, peak << " programs alive, expected the cap of 16 (+ 1)");
  CHECK(mapper->GetNumberOfGraphicsResources() <= 13 + 5 + 2 * 16);

  // The first variant was the least recently used: rebuilt, and the same picture.
  mapper->SetBlendMode(vtkVolumeMapper::COMPOSITE_BLEND);
  mapper->SetUseJittering(0);
  mapper->SetEmptySpaceSkipping(1);
  window->Render();
  CHECK(mapper->GetLastRenderDrew());
  CHECK(mapper->GetShaderBuildCount() == builds + 24);
  vtkSmartPointer<vtkImageData> again = medvistest::Capture(window);
  MEDVIS_CHECK_MSG(medvistest::MaxDifference(first, again) == 0.0,
    "the rebuilt variant differs by " << medvistest::MaxDifference(first, again));

  // ReleaseGraphicsResources frees every program of ours, not only the mapper's helpers.
  mapper->ReleaseGraphicsResources(window);
  window->MakeCurrent();
  const int left = LivePrograms() - vtkPrograms;
  MEDVIS_CHECK_MSG(left == 0, left << " of our programs alive after ReleaseGraphicsResources");
  CHECK(mapper->GetNumberOfGraphicsResources() == 0);
  renderer->RemoveAllViewProps();
  window->Finalize();
}
}

int TestMedVisRaycastLifetime(int, char*[])
{
  vtkNew<vtkMedVisHeadPhantomSource> phantom;
  phantom->SetDimensions(32, 32, 32);
  auto mapper = vtkSmartPointer<vtkMedVisRaycastMapper>::New();
  mapper->SetInputConnection(phantom->GetOutputPort());

  {
    auto first = vtkSmartPointer<vtkRenderWindow>::New();
    CHECK(RenderIn(first, mapper));
    CHECK(mapper->GetNumberOfGraphicsResources() >= 4);
    first->Finalize();
    // The window's release of its resources reached the mapper.
    CHECK(mapper->GetNumberOfGraphicsResources() == 0);
    CHECK(mapper->GetGPUMemoryBytes() == 0);
  }
  std::printf(
    "after the first window is gone: %d GL objects held\n", mapper->GetNumberOfGraphicsResources());

  // The mapper outlives its window: destroying it now must not touch the dead window or its
  // context (the guard forgot both when the window released it). A second window is not opened:
  // creating X windows one after another in a process is what flakes under Xvfb here.
  CHECK(mapper->GetVolumeUploadCount() == 1);
  mapper = nullptr;

  CheckVariantCap(phantom);
  std::printf("%d failure(s)\n", failures);
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}

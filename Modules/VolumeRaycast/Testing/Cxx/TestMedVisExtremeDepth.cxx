// ExtremeInDepth (issue 17, item 4): MIP and MinIP write their extreme as depth, so that a
// compositor that keeps the nearest depth (IceT's z-buffer mode under ParaView's ranks) keeps
// the global extreme. On a grey ramp over the window the colour is the window-normalised extreme
// t, so every drawn pixel's depth must be 0.5 (1 - t) for MIP and 0.5 t for MinIP (within the
// 8-bit rounding of the colour), below the cleared 1; the picture must be the same as without it,
// and without it MIP and MinIP must leave the depth buffer alone.
#include "MedVisTestHelpers.h"

#include "vtkImageData.h"
#include "vtkMedVisHeadPhantomSource.h"
#include "vtkMedVisRaycastMapper.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

namespace
{
int& failures = medvistest::Failures();

void Check(bool ok, const char* what)
{
  ++medvistest::Checks();
  if (!ok)
  {
    std::printf("FAILED: %s\n", what);
    ++failures;
  }
}

constexpr int Size = 96;

struct Frame
{
  vtkSmartPointer<vtkImageData> Image;
  std::vector<float> Depth;
};

Frame Draw(vtkImageData* head, int mode, bool extremeInDepth)
{
  vtkNew<vtkMedVisRaycastMapper> mapper;
  mapper->SetInputData(head);
  mapper->SetBlendMode(mode);
  mapper->SetExtremeInDepth(extremeInDepth ? 1 : 0);
  vtkNew<vtkVolumeProperty> property;
  // The grey ramp spans the window (the functions' range): colour = t.
  medvistest::MakeGreyProperty(property, -1000.0, 1000.0, 1.0);
  medvistest::VolumeScene scene(mapper, property, Size, Size);
  scene.Renderer->SetBackground(0.0, 0.0, 0.0);
  medvistest::FrameHead(scene.Renderer);
  scene.Window->Render();
  Frame frame;
  frame.Image = medvistest::Capture(scene.Window);
  frame.Depth.resize(static_cast<size_t>(Size) * Size);
  scene.Window->GetZbufferData(0, 0, Size - 1, Size - 1, frame.Depth.data());
  scene.Window->Finalize();
  return frame;
}
}

int TestMedVisExtremeDepth(int, char*[])
{
  vtkNew<vtkMedVisHeadPhantomSource> source;
  source->SetDimensions(48, 48, 48);
  source->Update();
  vtkImageData* head = source->GetOutput();

  for (int mode :
    { vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND, vtkVolumeMapper::MINIMUM_INTENSITY_BLEND })
  {
    const bool mip = mode == vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND;
    const char* name = mip ? "MIP" : "MinIP";
    const Frame plain = Draw(head, mode, false);
    const Frame encoded = Draw(head, mode, true);

    int drawn = 0;
    int plainWrote = 0;
    double worst = 0.0;
    float nearest = 1.0f;
    for (int y = 0; y < Size; ++y)
    {
      for (int x = 0; x < Size; ++x)
      {
        const size_t i = static_cast<size_t>(y) * Size + x;
        plainWrote += plain.Depth[i] < 1.0f ? 1 : 0;
        if (encoded.Depth[i] >= 1.0f)
        {
          continue; // nothing drawn here (no ray met the box, or the fragment was discarded)
        }
        ++drawn;
        const double t = medvistest::Pixel(encoded.Image, x, y, 0);
        const double expected = mip ? 0.5 * (1.0 - t) : 0.5 * t;
        worst = std::max(worst, std::abs(encoded.Depth[i] - expected));
        nearest = std::min(nearest, encoded.Depth[i]);
      }
    }
    const double picture = medvistest::MaxDifference(plain.Image, encoded.Image);
    std::printf("%s: %d pixels with an encoded depth (nearest %.4f), largest |depth - expected| "
                "%.5f (in t: %.2f/255); without ExtremeInDepth %d pixels wrote a depth; pictures "
                "with and without differ by %.0f/255\n",
      name, drawn, nearest, worst, 2.0 * worst * 255.0, plainWrote, 255.0 * picture);
    Check(drawn > Size * Size / 10, "the projection covers a tenth of the view or more");
    // 8-bit colour: t is known to half a step; the depth within one step of t.
    Check(worst <= 0.5 / 255.0, "every drawn pixel's depth encodes its extreme");
    Check(nearest >= 0.0f && nearest <= 0.5f, "encoded depths lie in [0, 0.5]");
    Check(plainWrote == 0, "without ExtremeInDepth the depth buffer is left alone");
    Check(picture == 0.0, "the picture does not change with ExtremeInDepth");
  }
  std::printf("%d of %d checks failed\n", failures, medvistest::Checks());
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}

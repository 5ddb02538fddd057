// Bad input for bricked volumes (issue 16, item 5): what the brick atlas cannot hold is refused
// with one clear error (once per cause), nothing is drawn (every pixel is the background), no GL
// error is left behind, no brick stays resident, and a good volume draws again afterwards:
//   - a budget (MaximumTextureMemory) below even the coarsest level (1/8 per axis), for a volume
//     within GL_MAX_3D_TEXTURE_SIZE and for one 4x beyond it;
//   - an axis of more than 2^16 voxels along y and along z (x: TestMedVisRaycastBricking -group
//     limits), which 32-bit float texture positions and the page table cannot address exactly;
//   - one texture of more than 2^31 - 1 bytes, whose texel offsets overflow 32-bit index math:
//     2048 x 2048 x 513 bytes (every axis within the GL limit: one texture would be tried
//     before), 65536 x 32769 x 1 bytes (more voxels than an int32 counts, every axis within 2^16)
//     and
//     65536 x 12288 x 2 bytes (1.5 GiB of voxels, but its atlas of bricks of 256 x 256 x 2 voxels
//     in slots of 257 x 257 x 3 texels needs 2.43e9 bytes); with a budget below 2^31 bytes the
//     latter draws at a coarser level instead.
// The large volumes are anonymous zero pages (mmap): the test reads them but never needs their
// memory.
#include "MedVisTestHelpers.h"

#include "Private/vtkMedVisOpenGL.h"
#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkImageData.h"
#include "vtkMedVisRaycastMapper.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkShortArray.h"
#include "vtkUnsignedCharArray.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <string>

#include <sys/mman.h>

namespace
{
int& failures = medvistest::Failures();

const double Background[3] = { 0.2, 0.4, 0.6 };

// A bright rod along x (int16), `length` x 24 x 20 voxels: long enough to exceed the GL limit.
vtkSmartPointer<vtkImageData> MakeRod(int length)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(length, 24, 20);
  image->SetSpacing(0.02, 0.5, 0.5);
  image->AllocateScalars(VTK_SHORT, 1);
  auto* v = static_cast<short*>(image->GetScalarPointer());
  for (int z = 0; z < 20; ++z)
    for (int y = 0; y < 24; ++y)
      for (int x = 0; x < length; ++x)
      {
        const double r = std::hypot(y - 11.5, z - 9.5) / 10.0;
        *v++ = static_cast<short>(r < 1.0 ? 900 : -1000);
      }
  return image;
}

// A `dims` volume of unsigned bytes, all zero, on anonymous pages that are only read (the zero
// page): no memory is committed for it. Unmapped by the destructor.
struct ZeroVolume
{
  vtkSmartPointer<vtkImageData> Image;
  void* Pages = nullptr;
  size_t Bytes = 0;

  ZeroVolume(int nx, int ny, int nz)
  {
    this->Bytes = static_cast<size_t>(nx) * ny * nz;
    this->Pages = mmap(nullptr, this->Bytes, PROT_READ | PROT_WRITE,
      MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE, -1, 0);
    if (this->Pages == MAP_FAILED)
    {
      this->Pages = nullptr;
      return;
    }
    vtkNew<vtkUnsignedCharArray> values;
    values->SetArray(static_cast<unsigned char*>(this->Pages), static_cast<vtkIdType>(this->Bytes),
      /*save: not VTK's to free*/ 1);
    values->SetName("zero");
    this->Image = vtkSmartPointer<vtkImageData>::New();
    this->Image->SetDimensions(nx, ny, nz);
    this->Image->GetPointData()->SetScalars(values);
  }
  ~ZeroVolume()
  {
    this->Image = nullptr;
    if (this->Pages)
    {
      munmap(this->Pages, this->Bytes);
    }
  }
  ZeroVolume(const ZeroVolume&) = delete;
  void operator=(const ZeroVolume&) = delete;
};

// Every pixel of the capture is the background (to 1/255): nothing of the volume was drawn.
bool OnlyBackground(vtkImageData* shot, long long& others)
{
  vtkDataArray* s = shot->GetPointData()->GetScalars();
  const int nc = s->GetNumberOfComponents();
  others = 0;
  for (vtkIdType i = 0; i < s->GetNumberOfTuples(); ++i)
  {
    for (int c = 0; c < 3 && c < nc; ++c)
    {
      if (std::abs(s->GetComponent(i, c) - 255.0 * Background[c]) > 1.0)
      {
        ++others;
        break;
      }
    }
  }
  return others == 0;
}
}

int TestMedVisRaycastBrickingLimits(int, char*[])
{
  vtkNew<vtkRenderWindow> window;
  medvistest::SetUpWindow(window, 160, 80);
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(Background[0], Background[1], Background[2]);
  window->AddRenderer(renderer);
  vtkNew<vtkMedVisRaycastMapper> mapper;
  vtkNew<medvistest::ErrorObserver> observer;
  observer->Watch(mapper);
  vtkNew<vtkVolumeProperty> property;
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(-1000.0, 1.0, 0.9, 0.6);
  color->AddRGBPoint(1000.0, 1.0, 0.9, 0.6);
  vtkNew<vtkPiecewiseFunction> opacity;
  // Every value is visible (the zero volumes too): a volume that drew would show.
  opacity->AddPoint(-1000.0, 0.0);
  opacity->AddPoint(-999.0, 0.5);
  opacity->AddPoint(1000.0, 0.5);
  property->SetColor(color);
  property->SetScalarOpacity(opacity);
  property->SetInterpolationTypeToLinear();
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(property);
  renderer->AddVolume(volume);

  // A first frame, for a context to ask the limit of; a good volume draws.
  vtkSmartPointer<vtkImageData> small = MakeRod(64);
  mapper->SetInputData(small);
  renderer->ResetCamera();
  window->Render();
  CHECK(mapper->GetLastRenderDrew() && observer->Errors == 0);
  GLint max3D = 0;
  glGetIntegerv(GL_MAX_3D_TEXTURE_SIZE, &max3D);
  std::printf("GL_MAX_3D_TEXTURE_SIZE = %d\n", max3D);
  vtkSmartPointer<vtkImageData> rod = MakeRod(4 * max3D + 37);

  // The input is set, the camera framed, one frame rendered: one error that says `needle`,
  // nothing drawn, no GL error, no brick resident, no texture; the next frame reports nothing new.
  auto expectRefused = [&](const char* what, const char* needle, vtkImageData* input)
  {
    mapper->SetInputData(input);
    renderer->ResetCamera();
    observer->Reset();
    window->Render();
    const bool drew = mapper->GetLastRenderDrew();
    const std::string& e = observer->LastError;
    const size_t colon = e.find("): ");
    std::printf("%-48s says: %s", what, colon == std::string::npos ? "" : e.c_str() + colon + 3);
    MEDVIS_CHECK_MSG(!drew, what << ": drew");
    MEDVIS_CHECK_MSG(observer->Errors == 1, what << ": " << observer->Errors << " errors");
    MEDVIS_CHECK_MSG(e.find(needle) != std::string::npos,
      what << ": the error does not say '" << needle << "': " << e);
    MEDVIS_CHECK_MSG(glGetError() == GL_NO_ERROR, what << ": a GL error was left behind");
    long long others = 0;
    MEDVIS_CHECK_MSG(OnlyBackground(medvistest::Capture(window), others),
      what << ": " << others << " pixels are not the background");
    CHECK(mapper->GetResidentBrickCount() == 0);
    CHECK(mapper->GetVolumeTextureBytes() == 0);
    window->Render();
    MEDVIS_CHECK_MSG(observer->Errors == 1, what << ": reported again");
    CHECK(!mapper->GetLastRenderDrew());
    CHECK(glGetError() == GL_NO_ERROR);
  };
  auto expectDrawn = [&](const char* what, vtkImageData* input)
  {
    mapper->SetInputData(input);
    renderer->ResetCamera();
    observer->Reset();
    window->Render();
    MEDVIS_CHECK_MSG(mapper->GetLastRenderDrew() && observer->Errors == 0,
      what << ": did not draw: " << observer->LastError);
    CHECK(glGetError() == GL_NO_ERROR);
    long long others = 0;
    OnlyBackground(medvistest::Capture(window), others);
    MEDVIS_CHECK_MSG(others > 100, what << ": only " << others << " pixels of the volume");
  };

  // ---- Budgets below the coarsest level ----
  // 64 x 24 x 20 int16 at 1/8: 8 x 3 x 3 voxels in one slot of 9 x 4 x 4 texels, 288 bytes.
  mapper->SetMaximumTextureMemory(200);
  expectRefused("budget 200 B, a volume within the GL limit", "coarsest level", small);
  mapper->SetMaximumTextureMemory(1);
  expectRefused("budget 1 B, 4x the GL limit", "coarsest level", rod);
  mapper->SetMaximumTextureMemory(0);
  expectDrawn("4x the GL limit, no budget", rod);

  // ---- Axes beyond 2^16 voxels ----
  for (int axis = 1; axis < 3; ++axis)
  {
    int d[3] = { 2, 2, 2 };
    d[axis] = (1 << 16) + 1;
    vtkNew<vtkImageData> tooLong;
    tooLong->SetDimensions(d);
    tooLong->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
    std::memset(tooLong->GetScalarPointer(), 0, static_cast<size_t>(d[0]) * d[1] * d[2]);
    expectRefused(axis == 1 ? "2^16 + 1 voxels along y" : "2^16 + 1 voxels along z",
      "cannot be addressed", tooLong);
  }

  // ---- One texture beyond 2^31 - 1 bytes ----
  {
    ZeroVolume cube(2048, 2048, 513); // 2^31 + 2^22 voxels, every axis within the GL limit
    MEDVIS_CHECK_MSG(cube.Image, "mmap of " << cube.Bytes << " bytes failed");
    if (cube.Image)
    {
      expectRefused("2048 x 2048 x 513 bytes (> 2^31 bytes)",
        "exceeds the 2147483647 bytes one texture can address", cube.Image);
    }
  }
  {
    ZeroVolume huge(1 << 16, (1 << 15) + 1, 1); // 2^31 + 2^16 voxels
    MEDVIS_CHECK_MSG(huge.Image, "mmap of " << huge.Bytes << " bytes failed");
    if (huge.Image)
    {
      expectRefused(
        "65536 x 32769 x 1 bytes (> 2^31 voxels)", "one texture can address", huge.Image);
    }
  }
  {
    ZeroVolume flat(1 << 16, 12288, 2); // 1.5 GiB of voxels, 12288 bricks of 256 x 256 x 2
    MEDVIS_CHECK_MSG(flat.Image, "mmap of " << flat.Bytes << " bytes failed");
    if (flat.Image)
    {
      expectRefused("65536 x 12288 x 2 bytes (atlas > 2^31 bytes)",
        "one texture can address with 32-bit offsets", flat.Image);
      // What the error suggests: a budget below 2^31 bytes stores a coarser level.
      const vtkIdType budget = vtkIdType(1) << 30;
      mapper->SetMaximumTextureMemory(budget);
      expectDrawn("65536 x 12288 x 2 bytes, budget 2^30 B", flat.Image);
      std::printf("65536 x 12288 x 2 bytes, budget %lld B: level 1/%d, %lld bricks, %lld texture "
                  "bytes\n",
        static_cast<long long>(budget), mapper->GetAtlasLevel(),
        static_cast<long long>(mapper->GetResidentBrickCount()),
        static_cast<long long>(mapper->GetVolumeTextureBytes()));
      CHECK(mapper->GetAtlasLevel() >= 2);
      CHECK(mapper->GetVolumeTextureBytes() > 0 && mapper->GetVolumeTextureBytes() <= budget);
      mapper->SetMaximumTextureMemory(0);
      mapper->SetInputData(small); // before the pages go
      mapper->ReleaseGraphicsResources(window);
    }
  }

  // And it recovers: a good volume draws again, and everything is released at the end.
  expectDrawn("a good volume after the refusals", rod);
  mapper->ReleaseGraphicsResources(window);
  CHECK(mapper->GetNumberOfGraphicsResources() == 0);
  std::printf("%d checks, %d failed\n", medvistest::Checks(), failures);
  return failures == 0 && medvistest::Checks() > 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}

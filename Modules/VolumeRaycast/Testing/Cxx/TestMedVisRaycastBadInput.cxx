// Bad input gets a clear error naming the problem, nothing drawn, no crash and no GL error left
// behind; the mapper recovers when the input is fixed; ReleaseGraphicsResources frees every GL
// object it holds.
#include "MedVisTestHelpers.h"

#include "Private/vtkMedVisOpenGL.h"
#include "vtkMedVisRaycastMapper.h"
#include "vtkPlane.h"

#include <cstdio>
#include <functional>
#include <limits>

namespace
{
int& failures = medvistest::Failures();

vtkSmartPointer<vtkImageData> Cube(int n, int type, int components = 1)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(n, n, n);
  image->AllocateScalars(type, components);
  vtkDataArray* s = image->GetPointData()->GetScalars();
  for (vtkIdType i = 0; i < s->GetNumberOfValues(); ++i)
  {
    s->SetVariantValue(i, vtkVariant(1));
  }
  return image;
}

double Brightest(vtkImageData* shot)
{
  double m = 0.0;
  vtkDataArray* s = shot->GetPointData()->GetScalars();
  for (vtkIdType i = 0; i < s->GetNumberOfValues(); ++i)
  {
    m = std::max(m, s->GetVariantValue(i).ToDouble());
  }
  return m / 255.0;
}
}

int TestMedVisRaycastBadInput(int, char*[])
{
  vtkNew<vtkRenderWindow> window;
  medvistest::SetUpWindow(window, 64, 64);
  vtkNew<vtkRenderer> renderer;
  window->AddRenderer(renderer);
  vtkNew<vtkVolumeProperty> property;
  medvistest::MakeGreyProperty(property, 0.0, 1.0, 1.0);

  // Renders `setup`'s mapper once (twice to check the error is not repeated every frame) and
  // checks: an error containing `keyword`, nothing drawn, black picture, no GL error.
  auto expectError = [&](const char* name, const char* keyword,
                       const std::function<void(vtkMedVisRaycastMapper*)>& setup)
  {
    // The 2D-function case needs a property in TF_2D mode with a table VTK 9.1 accepts but that
    // is not a 2D table (8 x 8 x 2); all others use the plain one.
    vtkNew<vtkVolumeProperty> twoD;
    twoD->DeepCopy(property);
    vtkNew<vtkImageData> table;
    table->SetDimensions(8, 8, 2);
    table->AllocateScalars(VTK_FLOAT, 4);
    twoD->SetTransferFunction2D(table);
    // VTK 9.1's SetTransferFunction2D also switches the mode to TF_2D; 9.5's no longer does.
    twoD->SetTransferFunctionMode(vtkVolumeProperty::TF_2D);
    const bool use2D = std::string(keyword) == "TF_2D";
    vtkNew<vtkMedVisRaycastMapper> mapper;
    vtkNew<medvistest::ErrorObserver> observer;
    observer->Watch(mapper);
    setup(mapper);
    vtkNew<vtkVolume> volume;
    volume->SetMapper(mapper);
    volume->SetProperty(use2D ? twoD.Get() : property.Get());
    renderer->AddVolume(volume);
    renderer->GetActiveCamera()->SetPosition(0, 0, 100);
    renderer->GetActiveCamera()->SetFocalPoint(0, 0, 0);
    renderer->ResetCamera(-10, 10, -10, 10, -10, 10);
    window->Render();
    window->Render();
    if (!mapper->GetInput())
    {
      // Without an input the renderer culls the volume (its bounds are undefined), so the
      // mapper is asked directly, as a renderer that does not cull would.
      window->MakeCurrent();
      mapper->Render(renderer, volume);
      mapper->Render(renderer, volume);
    }
    const double brightest = Brightest(medvistest::Capture(window));
    const GLenum glError = glGetError();
    const bool named = observer->LastError.find(keyword) != std::string::npos;
    std::printf("%-28s errors %d, drew %d, brightest %.3f, GL error 0x%x: %s\n", name,
      observer->Errors, mapper->GetLastRenderDrew() ? 1 : 0, brightest, glError,
      observer->LastError.c_str());
    CHECK(observer->Errors == 1); // reported once, not once per frame
    CHECK(named);
    CHECK(!mapper->GetLastRenderDrew());
    CHECK(brightest == 0.0);
    CHECK(glError == GL_NO_ERROR);
    renderer->RemoveVolume(volume);
    mapper->ReleaseGraphicsResources(window);
    CHECK(mapper->GetNumberOfGraphicsResources() == 0);
  };

  // A first valid render so that a context exists and GL limits can be queried.
  vtkNew<vtkMedVisRaycastMapper> good;
  good->SetInputData(Cube(8, VTK_UNSIGNED_CHAR));
  vtkNew<vtkVolume> goodVolume;
  goodVolume->SetMapper(good);
  goodVolume->SetProperty(property);
  renderer->AddVolume(goodVolume);
  renderer->ResetCamera();
  window->Render();
  CHECK(good->GetLastRenderDrew());
  GLint max3D = 0;
  glGetIntegerv(GL_MAX_3D_TEXTURE_SIZE, &max3D);
  std::printf("GL_MAX_3D_TEXTURE_SIZE = %d\n", max3D);

  // ---- ReleaseGraphicsResources frees everything; rendering again rebuilds it -------------
  const int held = good->GetNumberOfGraphicsResources();
  std::printf("graphics resources held after a render: %d, GPU bytes %lld\n", held,
    static_cast<long long>(good->GetGPUMemoryBytes()));
  CHECK(held >= 6); // volume, table, visibility prefix, brick grid, program, vertex array
  // Voxels, the RGBA32F table, its R32F visibility prefix, one brick's (min, max) bytes. (The
  // one brick is visible: no brick proxy is drawn, it would save nothing.)
  MEDVIS_CHECK_MSG(good->GetLastProxyFaceCount() == 0, good->GetLastProxyFaceCount() << " faces");
  CHECK(good->GetGPUMemoryBytes() == 8 * 8 * 8 + 4096 * 16 + 4096 * 4 + 2);
  CHECK(good->GetVolumeTextureBytes() == 8 * 8 * 8);
  // Live GL texture names before and after the release: the mapper's volume, table, prefix and
  // brick textures must be gone (the window keeps textures of its own).
  auto liveTextures = []()
  {
    int live = 0;
    for (GLuint name = 1; name < 1024; ++name)
    {
      live += glIsTexture(name) ? 1 : 0;
    }
    return live;
  };
  const int texturesBefore = liveTextures();
  const vtkIdType uploads = good->GetVolumeUploadCount();
  const vtkIdType builds = good->GetShaderBuildCount();
  good->ReleaseGraphicsResources(window);
  CHECK(good->GetNumberOfGraphicsResources() == 0);
  CHECK(good->GetGPUMemoryBytes() == 0);
  CHECK(glGetError() == GL_NO_ERROR);
  const int texturesAfter = liveTextures();
  std::printf("live GL textures: %d before ReleaseGraphicsResources, %d after\n", texturesBefore,
    texturesAfter);
  CHECK(texturesBefore - texturesAfter == 4);
  window->Render();
  CHECK(good->GetLastRenderDrew());
  CHECK(good->GetVolumeUploadCount() == uploads + 1);
  CHECK(good->GetShaderBuildCount() == builds + 1);
  renderer->RemoveVolume(goodVolume);
  window->Render();

  // ---- Each bad input ------------------------------------------------------------------------
  expectError("no input", "No input", [](vtkMedVisRaycastMapper*) {});
  expectError("empty extent", "empty extent",
    [](vtkMedVisRaycastMapper* m)
    {
      vtkNew<vtkImageData> empty;
      empty->SetExtent(0, -1, 0, -1, 0, -1);
      m->SetInputData(empty);
    });
  expectError("no scalars", "no scalars",
    [](vtkMedVisRaycastMapper* m)
    {
      vtkNew<vtkImageData> bare;
      bare->SetDimensions(4, 4, 4);
      m->SetInputData(bare);
    });
  // (1-4 components render since issue 15: TestMedVisRaycastComponents; five do not.)
  expectError("five components", "components",
    [](vtkMedVisRaycastMapper* m) { m->SetInputData(Cube(8, VTK_UNSIGNED_CHAR, 5)); });
  expectError("bit scalars", "Unsupported scalar type",
    [](vtkMedVisRaycastMapper* m) { m->SetInputData(Cube(8, VTK_BIT)); });
  // (A volume beyond the limit is drawn in bricks since issue 16, 1-4 components:
  // TestMedVisRaycastBricking; not when even the coarsest level's bricks exceed the budget, as
  // with 64 bytes here: the error says both.)
  expectError("above GL_MAX_3D_TEXTURE_SIZE", "GL_MAX_3D_TEXTURE_SIZE",
    [max3D](vtkMedVisRaycastMapper* m)
    {
      vtkNew<vtkImageData> wide;
      wide->SetDimensions(max3D + 1, 2, 2);
      wide->AllocateScalars(VTK_UNSIGNED_CHAR, 2);
      m->SetInputData(wide);
      m->SetMaximumTextureMemory(64);
    });
  expectError("above the memory budget", "MaximumTextureMemory",
    [](vtkMedVisRaycastMapper* m)
    {
      m->SetInputData(Cube(16, VTK_UNSIGNED_SHORT));
      // (Since issue 16 a volume over the budget goes to a coarser level of bricks when one fits:
      // 64 bytes is below even the 1/8 level's atlas of 2^3 voxels, 70 bytes.)
      m->SetMaximumTextureMemory(64);
    });
  // (Isosurface blending without an iso value: TestMedVisRaycastSurfaces.)
  // (Slice blending with a non-plane function and cropping: TestMedVisRaycastCropping.)
  expectError("slice blend without a slice function", "slice function",
    [](vtkMedVisRaycastMapper* m)
    {
      m->SetInputData(Cube(8, VTK_UNSIGNED_CHAR));
      m->SetBlendModeToSlice();
    });

  expectError("2D transfer function 8x8x2", "TF_2D",
    [](vtkMedVisRaycastMapper* m) { m->SetInputData(Cube(8, VTK_UNSIGNED_CHAR)); });

  // ---- Shading is supported: drawn with it, and with no warning or error -----------------
  {
    vtkNew<vtkMedVisRaycastMapper> mapper;
    vtkNew<medvistest::ErrorObserver> observer;
    observer->Watch(mapper);
    mapper->SetInputData(Cube(8, VTK_UNSIGNED_CHAR));
    vtkNew<vtkVolumeProperty> shaded;
    shaded->SetColor(property->GetRGBTransferFunction());
    shaded->SetScalarOpacity(property->GetScalarOpacity());
    shaded->ShadeOn();
    vtkNew<vtkVolume> volume;
    volume->SetMapper(mapper);
    volume->SetProperty(shaded);
    renderer->AddVolume(volume);
    renderer->ResetCamera();
    window->Render();
    window->Render();
    std::printf("shading on: drew %d, warnings %d, errors %d\n",
      mapper->GetLastRenderDrew() ? 1 : 0, observer->Warnings, observer->Errors);
    CHECK(mapper->GetLastRenderDrew());
    CHECK(observer->Warnings == 0 && observer->Errors == 0);
    CHECK(glGetError() == GL_NO_ERROR);
    renderer->RemoveVolume(volume);
    mapper->ReleaseGraphicsResources(window);
  }

  // ---- Clip planes are supported; degenerate ones are ignored with one warning --------------
  // A zero normal and a NaN origin: the planes are left out (the cube is drawn whole), one
  // warning however many frames, no error, no GL error.
  {
    vtkNew<vtkMedVisRaycastMapper> mapper;
    vtkNew<medvistest::ErrorObserver> observer;
    observer->Watch(mapper);
    mapper->SetInputData(Cube(8, VTK_UNSIGNED_CHAR));
    vtkNew<vtkPlane> zero;
    zero->SetNormal(0.0, 0.0, 0.0);
    vtkNew<vtkPlane> nan;
    nan->SetNormal(1.0, 0.0, 0.0);
    nan->SetOrigin(std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0);
    mapper->AddClippingPlane(zero);
    mapper->AddClippingPlane(nan);
    // A property of its own: the shading case's DeepCopy gave `property` a gradient-opacity
    // function, whose (unrelated) warning would be counted here.
    vtkNew<vtkVolumeProperty> plain;
    medvistest::MakeGreyProperty(plain, 0.0, 1.0, 1.0);
    vtkNew<vtkVolume> volume;
    volume->SetMapper(mapper);
    volume->SetProperty(plain);
    renderer->AddVolume(volume);
    renderer->ResetCamera();
    window->Render();
    window->Render();
    window->Render();
    std::printf("degenerate clip planes: drew %d, planes used %d, warnings %d: %s\n",
      mapper->GetLastRenderDrew() ? 1 : 0, mapper->GetLastClippingPlaneCount(), observer->Warnings,
      observer->LastWarning.c_str());
    CHECK(mapper->GetLastRenderDrew());
    CHECK(mapper->GetLastClippingPlaneCount() == 0);
    CHECK(observer->Warnings == 1 && observer->Errors == 0);
    CHECK(observer->LastWarning.find("zero normal") != std::string::npos);
    CHECK(Brightest(medvistest::Capture(window)) > 0.5);
    CHECK(glGetError() == GL_NO_ERROR);

    // Two opposite half-spaces that exclude each other remove everything: nothing drawn, no
    // warning, no error, no GL error; in cut-away mode the same pair removes nothing.
    mapper->RemoveAllClippingPlanes();
    vtkNew<vtkPlane> left;
    left->SetOrigin(2.0, 0.0, 0.0);
    left->SetNormal(-1.0, 0.0, 0.0); // keep x <= 2
    vtkNew<vtkPlane> right;
    right->SetOrigin(5.0, 0.0, 0.0);
    right->SetNormal(1.0, 0.0, 0.0); // keep x >= 5
    mapper->AddClippingPlane(left);
    mapper->AddClippingPlane(right);
    observer->Reset();
    window->Render();
    std::printf("everything clipped away: brightest %g, warnings %d, errors %d\n",
      Brightest(medvistest::Capture(window)), observer->Warnings, observer->Errors);
    CHECK(Brightest(medvistest::Capture(window)) == 0.0);
    CHECK(observer->Warnings == 0 && observer->Errors == 0);
    CHECK(glGetError() == GL_NO_ERROR);
    mapper->SetClippingModeToCutAway();
    window->Render();
    CHECK(Brightest(medvistest::Capture(window)) > 0.5);
    CHECK(glGetError() == GL_NO_ERROR);
    renderer->RemoveVolume(volume);
    mapper->ReleaseGraphicsResources(window);
    CHECK(mapper->GetNumberOfGraphicsResources() == 0);
  }

  // ---- Recovery: the same mapper renders once its input is fixed --------------------------
  {
    vtkNew<vtkMedVisRaycastMapper> mapper;
    vtkNew<medvistest::ErrorObserver> observer;
    observer->Watch(mapper);
    mapper->SetInputData(Cube(8, VTK_UNSIGNED_CHAR, 5));
    vtkNew<vtkVolume> volume;
    volume->SetMapper(mapper);
    volume->SetProperty(property);
    renderer->AddVolume(volume);
    renderer->ResetCamera();
    window->Render();
    CHECK(!mapper->GetLastRenderDrew());
    mapper->SetInputData(Cube(8, VTK_UNSIGNED_CHAR));
    window->Render();
    CHECK(mapper->GetLastRenderDrew());
    CHECK(Brightest(medvistest::Capture(window)) > 0.5);
    CHECK(observer->Errors == 1);
    renderer->RemoveVolume(volume);
    mapper->ReleaseGraphicsResources(window);
  }

  CHECK(glGetError() == GL_NO_ERROR);
  std::printf("%d failure(s)\n", failures);
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}

// vtkMedVisEGLRenderWindow and vtkMedVisHeadlessFactory, without any X server (ctest runs it
// with DISPLAY empty). Modes (-mode):
//   window   selection by DISPLAY, creation and GL strings, two windows at once (identical
//            pixels, destroying one keeps the other), 20 create/render/destroy cycles, the
//            mapper's GL objects freed by Finalize and ReleaseGraphicsResources, multisampling
//            with an opaque mesh (the mapper's depth copy).
//   msaa     the mesh scene with the default 8 multisamples, compared with a baseline (-V):
//            run under X and headless against the same picture.
//   errors   no usable EGL display (ctest sets MEDVIS_EGL_DEVICE_INDEX out of range, or hides
//            every EGL driver): a clean error, no crash, no GL call, zeros read back.
#include "MedVisTestHelpers.h"

#include "Private/vtkMedVisOpenGL.h"
#include "vtkActor.h"
#include "vtkCylinderSource.h"
#include "vtkGenericRenderWindowInteractor.h"
#include "vtkMedVisEGLRenderWindow.h"
#include "vtkMedVisHeadlessFactory.h"
#include "vtkMedVisRaycastMapper.h"
#include "vtkObjectFactoryCollection.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkVersionMacros.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

namespace
{
int& failures = medvistest::Failures();

struct Scene
{
  vtkNew<vtkMedVisRaycastMapper> Mapper;
  vtkNew<vtkVolumeProperty> Property;
  vtkNew<vtkVolume> Volume;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkActor> Rod;
  vtkNew<vtkPolyDataMapper> RodMapper;
  vtkNew<vtkCylinderSource> RodSource;

  Scene(vtkImageData* head, bool withRod)
  {
    medvistest::MakeHeadProperty(this->Property);
    this->Mapper->SetInputData(head);
    this->Volume->SetMapper(this->Mapper);
    this->Volume->SetProperty(this->Property);
    this->Renderer->SetBackground(0.0, 0.0, 0.0);
    this->Renderer->AddVolume(this->Volume);
    if (withRod)
    {
      // The opaque rod of the `mesh` scene: the volume must stop at its surface.
      this->RodSource->SetRadius(12.0);
      this->RodSource->SetHeight(260.0);
      this->RodSource->SetResolution(48);
      this->RodMapper->SetInputConnection(this->RodSource->GetOutputPort());
      this->Rod->SetMapper(this->RodMapper);
      this->Rod->GetProperty()->SetColor(0.2, 0.6, 1.0);
      this->Rod->RotateZ(60.0);
      this->Rod->RotateX(20.0);
      this->Renderer->AddActor(this->Rod);
    }
    medvistest::FrameHead(this->Renderer);
  }
};

vtkSmartPointer<vtkImageData> MakeHead(int size)
{
  vtkNew<vtkMedVisHeadPhantomSource> phantom;
  phantom->SetDimensions(size, size, size);
  phantom->SetSupersampling(size >= 128 ? 2 : 1);
  phantom->Update();
  return phantom->GetOutput();
}

bool NoGLError(const char* where)
{
  const GLenum error = glGetError();
  if (error != GL_NO_ERROR)
  {
    std::fprintf(stderr, "GL error 0x%x left after %s\n", error, where);
    return false;
  }
  return true;
}

// Renders `scene` in `window` at `size` and returns the RGB capture.
vtkSmartPointer<vtkImageData> RenderScene(
  vtkRenderWindow* window, Scene& scene, int size, int multiSamples = 0)
{
  window->SetMultiSamples(multiSamples);
  window->SetSize(size, size);
  window->AddRenderer(scene.Renderer);
  window->Render();
  return medvistest::Capture(window);
}

// Fraction of pixels whose largest channel difference exceeds `tolerance` (in [0, 1]).
double FractionDifferent(vtkImageData* a, vtkImageData* b, double tolerance)
{
  int dims[3];
  a->GetDimensions(dims);
  vtkDataArray* sa = a->GetPointData()->GetScalars();
  vtkDataArray* sb = b->GetPointData()->GetScalars();
  const vtkIdType pixels = static_cast<vtkIdType>(dims[0]) * dims[1];
  vtkIdType different = 0;
  for (vtkIdType p = 0; p < pixels; ++p)
  {
    for (int c = 0; c < 3; ++c)
    {
      if (std::abs(sa->GetComponent(p, c) - sb->GetComponent(p, c)) / 255.0 > tolerance)
      {
        ++different;
        break;
      }
    }
  }
  return static_cast<double>(different) / static_cast<double>(pixels);
}

// Mean of the red channel, in [0, 1]: "something was drawn".
double MeanRed(vtkImageData* image)
{
  vtkDataArray* s = image->GetPointData()->GetScalars();
  double sum = 0.0;
  for (vtkIdType p = 0; p < s->GetNumberOfTuples(); ++p)
  {
    sum += s->GetComponent(p, 0);
  }
  return sum / (255.0 * static_cast<double>(s->GetNumberOfTuples()));
}

void CheckSelection()
{
  // The factory is registered and first in line (it declines when a display exists).
  CHECK(vtkMedVisHeadlessFactory::IsInstalled());
  vtkObjectFactoryCollection* factories = vtkObjectFactory::GetRegisteredFactories();
  MEDVIS_CHECK_MSG(vtkMedVisHeadlessFactory::SafeDownCast(factories->GetItemAsObject(0)) != nullptr,
    "the headless factory is not the first registered factory");

  const char* saved = std::getenv("DISPLAY");
  const std::string savedDisplay = saved ? saved : "";

  unsetenv("DISPLAY");
  {
    vtkSmartPointer<vtkRenderWindow> window = vtkSmartPointer<vtkRenderWindow>::New();
    MEDVIS_CHECK_MSG(window && window->IsA("vtkMedVisEGLRenderWindow"),
      "DISPLAY unset gives " << (window ? window->GetClassName() : "nothing"));
    vtkSmartPointer<vtkRenderWindowInteractor> interactor =
      vtkSmartPointer<vtkRenderWindowInteractor>::New();
    MEDVIS_CHECK_MSG(interactor && !interactor->IsA("vtkXRenderWindowInteractor"),
      "DISPLAY unset gives the interactor " << interactor->GetClassName());
    std::printf("DISPLAY unset: %s, %s\n", window->GetClassName(), interactor->GetClassName());
  }
  setenv("DISPLAY", "", 1);
  {
    vtkNew<vtkRenderWindow> window;
    MEDVIS_CHECK_MSG(
      window->IsA("vtkMedVisEGLRenderWindow"), "DISPLAY empty gives " << window->GetClassName());
  }
  // A display name (never connected to here: the window is not rendered) gives VTK's own window.
  setenv("DISPLAY", ":4242", 1);
  {
    vtkNew<vtkRenderWindow> window;
#if VTK_VERSION_NUMBER >= VTK_VERSION_CHECK(9, 4, 0)
    // VTK 9.4+ tries the X display first and, when it cannot be opened, falls back to its own
    // EGL window (9.1 has only the X window): either is VTK's own, never ours.
    const bool vtkOwn = window->IsA("vtkXOpenGLRenderWindow") || window->IsA("vtkEGLRenderWindow");
#else
    const bool vtkOwn = window->IsA("vtkXOpenGLRenderWindow");
#endif
    MEDVIS_CHECK_MSG(vtkOwn && !window->IsA("vtkMedVisEGLRenderWindow"),
      "DISPLAY set gives " << window->GetClassName());
    std::printf("DISPLAY=:4242: %s\n", window->GetClassName());
  }
  // Unregistered, the factory no longer answers; registered again, it answers first again.
  unsetenv("DISPLAY");
  vtkMedVisHeadlessFactory::Uninstall();
  CHECK(!vtkMedVisHeadlessFactory::IsInstalled());
  {
    vtkNew<vtkRenderWindow> window;
    CHECK(!window->IsA("vtkMedVisEGLRenderWindow"));
  }
  CHECK(vtkMedVisHeadlessFactory::Install());
  {
    vtkNew<vtkRenderWindow> window;
    CHECK(window->IsA("vtkMedVisEGLRenderWindow"));
  }
  if (saved)
  {
    setenv("DISPLAY", savedDisplay.c_str(), 1);
  }
  else
  {
    unsetenv("DISPLAY");
  }
}

int TestWindow()
{
  CheckSelection();
  unsetenv("DISPLAY");
  const int baseContexts = vtkMedVisEGLRenderWindow::GetNumberOfLiveContexts();

  // ---- Creation, GL version and renderer ----
  {
    vtkNew<vtkRenderWindow> generic;
    auto* window = vtkMedVisEGLRenderWindow::SafeDownCast(generic);
    CHECK(window != nullptr);
    if (!window)
    {
      return EXIT_FAILURE;
    }
    vtkNew<medvistest::ErrorObserver> errors;
    errors->Watch(window);
    vtkNew<vtkRenderer> renderer;
    renderer->SetBackground(0.25, 0.5, 0.75);
    window->AddRenderer(renderer);
    window->SetSize(64, 48);
    window->SetOffScreenRendering(0); // cannot be shown: stays offscreen
    window->Render();
    CHECK(window->HasContext());
    CHECK(window->GetOffScreenRendering() == 1);
    CHECK(errors->Errors == 0);
    CHECK(NoGLError("the first render"));
    int major = 0, minor = 0;
    window->GetOpenGLVersion(major, minor);
    MEDVIS_CHECK_MSG(major * 10 + minor >= 32, "OpenGL " << major << "." << minor);
    const std::string capabilities = window->ReportCapabilities();
    CHECK(capabilities.find("OpenGL version string:") != std::string::npos);
    CHECK(capabilities.find("EGL version string:") != std::string::npos);
    const std::string renderString = window->GetOpenGLRendererString();
    CHECK(!renderString.empty());
    CHECK(!window->GetEGLPlatform().empty());
    CHECK(window->SupportsOpenGL() == 1);
    std::printf("EGL platform: %s; OpenGL %d.%d; renderer: %s; %d EGL device(s)\n",
      window->GetEGLPlatform().c_str(), major, minor, renderString.c_str(),
      window->GetNumberOfDevices());
    std::printf("%s", capabilities.substr(0, capabilities.find("OpenGL extensions:")).c_str());
    // The clear colour reached the pixels read back.
    auto image = medvistest::Capture(window);
    int dims[3];
    image->GetDimensions(dims);
    CHECK(dims[0] == 64 && dims[1] == 48);
    MEDVIS_CHECK_MSG(std::abs(medvistest::Pixel(image, 10, 10, 2) - 0.75) < 0.01,
      "blue " << medvistest::Pixel(image, 10, 10, 2));
    CHECK(vtkMedVisEGLRenderWindow::GetNumberOfLiveContexts() == baseContexts + 1);
    // SetSize on a live window: the next frame has the new size.
    window->SetSize(100, 80);
    window->Render();
    image = medvistest::Capture(window);
    image->GetDimensions(dims);
    MEDVIS_CHECK_MSG(
      dims[0] == 100 && dims[1] == 80, "resized capture " << dims[0] << "x" << dims[1]);
    MEDVIS_CHECK_MSG(std::abs(medvistest::Pixel(image, 99, 79, 2) - 0.75) < 0.01,
      "blue at the new corner " << medvistest::Pixel(image, 99, 79, 2));
    CHECK(NoGLError("a resize"));
    window->Finalize();
    CHECK(!window->HasContext());
    CHECK(vtkMedVisEGLRenderWindow::GetNumberOfLiveContexts() == baseContexts);
    // Finalized, it renders again on demand.
    window->Render();
    CHECK(window->HasContext());
    CHECK(NoGLError("a render after Finalize"));
  }
  CHECK(vtkMedVisEGLRenderWindow::GetNumberOfLiveContexts() == baseContexts);

  vtkSmartPointer<vtkImageData> head = MakeHead(64);
  const int size = 120;

  // ---- Two windows alive at once, the same pixels; destroying one keeps the other ----
  vtkSmartPointer<vtkImageData> reference;
  {
    Scene sceneA(head, false);
    Scene sceneB(head, false);
    vtkNew<vtkRenderWindow> a;
    auto b = vtkSmartPointer<vtkRenderWindow>::New();
    auto imageA = RenderScene(a, sceneA, size);
    auto imageB = RenderScene(b, sceneB, size);
    CHECK(sceneA.Mapper->GetLastRenderDrew() && sceneB.Mapper->GetLastRenderDrew());
    CHECK(vtkMedVisEGLRenderWindow::GetNumberOfLiveContexts() == baseContexts + 2);
    MEDVIS_CHECK_MSG(MeanRed(imageA) > 0.02, "mean red " << MeanRed(imageA));
    MEDVIS_CHECK_MSG(medvistest::MaxDifference(imageA, imageB) == 0.0,
      "two EGL windows differ by " << medvistest::MaxDifference(imageA, imageB));
    reference = imageA;
    // Destroying B (it shares A's EGL display) must leave A's context alive.
    b = nullptr;
    CHECK(vtkMedVisEGLRenderWindow::GetNumberOfLiveContexts() == baseContexts + 1);
    a->Render();
    auto again = medvistest::Capture(a);
    MEDVIS_CHECK_MSG(medvistest::MaxDifference(imageA, again) == 0.0,
      "after the other window was destroyed the image differs by "
        << medvistest::MaxDifference(imageA, again));
    CHECK(NoGLError("two windows"));
  }
  CHECK(vtkMedVisEGLRenderWindow::GetNumberOfLiveContexts() == baseContexts);

  // ---- The device platform (EGL_PLATFORM_DEVICE_EXT), the NVIDIA driver's way: every EGL
  // device by index (Mesa has one, its software device) ----
  {
    vtkNew<vtkMedVisEGLRenderWindow> probe;
    const int devices = probe->GetNumberOfDevices();
    std::printf("%d EGL device(s)\n", devices);
    for (int device = 0; device < devices; ++device)
    {
      Scene scene(head, false);
      vtkNew<vtkMedVisEGLRenderWindow> window;
      window->SetDeviceIndex(device);
      auto image = RenderScene(window, scene, size);
      MEDVIS_CHECK_MSG(window->GetEGLPlatform() == "device " + std::to_string(device),
        "platform " << window->GetEGLPlatform());
      std::printf("device %d: %s, max difference to the automatic choice %g\n", device,
        window->GetOpenGLRendererString().c_str(), medvistest::MaxDifference(reference, image));
      CHECK(scene.Mapper->GetLastRenderDrew());
      CHECK(NoGLError("a render on an EGL device"));
    }
  }

  // ---- 20 windows created, rendered and destroyed one after another ----
  {
    int identical = 0;
    for (int cycle = 0; cycle < 20; ++cycle)
    {
      Scene scene(head, false);
      vtkNew<vtkRenderWindow> window;
      auto image = RenderScene(window, scene, size);
      if (medvistest::MaxDifference(reference, image) == 0.0 && scene.Mapper->GetLastRenderDrew())
      {
        ++identical;
      }
      if (cycle % 2 == 0)
      {
        window->Finalize(); // half of them explicitly, half by the destructor
      }
    }
    MEDVIS_CHECK_MSG(identical == 20, identical << " of 20 cycles gave the reference image");
    CHECK(vtkMedVisEGLRenderWindow::GetNumberOfLiveContexts() == baseContexts);
    std::printf("20 create/render/destroy cycles: %d identical\n", identical);
  }

  // ---- The mapper's GL objects follow the window's context ----
  {
    Scene scene(head, false);
    auto window = vtkSmartPointer<vtkRenderWindow>::New();
    RenderScene(window, scene, 64);
    CHECK(scene.Mapper->GetNumberOfGraphicsResources() >= 4);
    // Released on a live window (what VTK does on a context change) ...
    window->ReleaseGraphicsResources(window);
    MEDVIS_CHECK_MSG(scene.Mapper->GetNumberOfGraphicsResources() == 0,
      scene.Mapper->GetNumberOfGraphicsResources() << " GL objects left after release");
    // ... rebuilt by the next render, and freed by Finalize before the context dies.
    window->Render();
    CHECK(scene.Mapper->GetLastRenderDrew());
    CHECK(scene.Mapper->GetNumberOfGraphicsResources() >= 4);
    window->Finalize();
    CHECK(scene.Mapper->GetNumberOfGraphicsResources() == 0);
    CHECK(scene.Mapper->GetGPUMemoryBytes() == 0);
    window = nullptr; // the mapper outlives its window
  }

  // ---- Multisampling (VTK's default 8) with an opaque mesh: the depth copy of the mapper ----
  {
    Scene plain(head, true);
    Scene msaa(head, true);
    vtkNew<vtkRenderWindow> w0;
    vtkNew<vtkRenderWindow> w8;
    auto image0 = RenderScene(w0, plain, 200, 0);
    auto image8 = RenderScene(w8, msaa, 200, 8);
    // VTK lowers the request to GL_MAX_SAMPLES (4 on llvmpipe), the X window alike.
    std::printf("multisamples: 8 requested, %d used\n", w8->GetMultiSamples());
    CHECK(w8->GetMultiSamples() > 1);
    CHECK(msaa.Mapper->GetLastRenderDrew());
    CHECK(NoGLError("the multisampled mesh scene"));
    // Only the edges may differ; a volume drawn over the rod (no depth) or no volume at all would
    // change a large part of the picture.
    const double different = FractionDifferent(image0, image8, 0.1);
    std::printf("multisampled vs single-sampled mesh scene: %.2f%% of the pixels differ > 0.1\n",
      100.0 * different);
    MEDVIS_CHECK_MSG(different < 0.03, 100.0 * different << "% of the pixels differ");
    MEDVIS_CHECK_MSG(
      medvistest::MaxDifference(image0, image8) > 0.0, "multisampling changed nothing (is it on?)");
  }
  CHECK(vtkMedVisEGLRenderWindow::GetNumberOfLiveContexts() == baseContexts);

  std::printf("%d check(s), %d failure(s)\n", medvistest::Checks(), failures);
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}

int TestMultisampledImage(int argc, char* argv[])
{
  vtkSmartPointer<vtkImageData> head = MakeHead(128);
  Scene scene(head, true);
  vtkNew<vtkRenderWindow> window;
  window->SetMultiSamples(8);
  window->SetSize(300, 300);
  window->AddRenderer(scene.Renderer);
  window->Render();
  std::printf("window: %s, %d multisamples\n", window->GetClassName(), window->GetMultiSamples());
  if (!scene.Mapper->GetLastRenderDrew() || !NoGLError("the multisampled mesh scene"))
  {
    std::fprintf(stderr, "ERROR: the mapper drew nothing or left a GL error\n");
    return EXIT_FAILURE;
  }
  return medvistest::CompareWithBaseline(argc, argv, window, 0.05);
}

int TestErrors(const std::string& expected)
{
  unsetenv("DISPLAY");
  std::printf("MEDVIS_EGL_DEVICE_INDEX=%s __EGL_VENDOR_LIBRARY_FILENAMES=%s\n",
    std::getenv("MEDVIS_EGL_DEVICE_INDEX") ? std::getenv("MEDVIS_EGL_DEVICE_INDEX") : "(unset)",
    std::getenv("__EGL_VENDOR_LIBRARY_FILENAMES") ? std::getenv("__EGL_VENDOR_LIBRARY_FILENAMES")
                                                  : "(unset)");
  vtkSmartPointer<vtkImageData> head = MakeHead(32);
  for (int attempt = 0; attempt < 2; ++attempt)
  {
    Scene scene(head, false);
    vtkNew<vtkRenderWindow> window;
    CHECK(window->IsA("vtkMedVisEGLRenderWindow"));
    vtkNew<medvistest::ErrorObserver> errors;
    errors->Watch(window);
    window->SetSize(40, 40);
    window->AddRenderer(scene.Renderer);
    window->Render();
    window->Render(); // the same failure is reported once per window
    MEDVIS_CHECK_MSG(errors->Errors == 1, errors->Errors << " errors");
    // (Printed from the message on: the "ERROR: In" header would trip ctest's error regex.)
    const size_t start = errors->LastError.find("Cannot render");
    std::printf(
      "error: %s\n", errors->LastError.substr(start == std::string::npos ? 0 : start).c_str());
    MEDVIS_CHECK_MSG(errors->LastError.find(expected) != std::string::npos,
      "the error does not say '" << expected << "'");
    auto* egl = vtkMedVisEGLRenderWindow::SafeDownCast(window);
    CHECK(egl && !egl->HasContext());
    CHECK(!scene.Mapper->GetLastRenderDrew());
    CHECK(std::string(window->ReportCapabilities()).find("No EGL context") != std::string::npos);
    CHECK(window->SupportsOpenGL() == 0);
    auto* eglWindow = vtkMedVisEGLRenderWindow::SafeDownCast(window);
    CHECK(eglWindow && eglWindow->GetOpenGLSupportMessage().find(expected) != std::string::npos);
    // Read-back gives zeros and an error code, never garbage or a crash.
    vtkNew<vtkUnsignedCharArray> pixels;
    CHECK(window->GetPixelData(0, 0, 39, 39, 1, pixels) == VTK_ERROR);
    bool zeros = pixels->GetNumberOfValues() == 40 * 40 * 3;
    for (vtkIdType i = 0; zeros && i < pixels->GetNumberOfValues(); ++i)
    {
      zeros = pixels->GetValue(i) == 0;
    }
    CHECK(zeros);
    float depth[4] = { 1.0f, 1.0f, 1.0f, 1.0f };
    CHECK(window->GetZbufferData(0, 0, 1, 1, depth) == VTK_ERROR && depth[3] == 0.0f);
    window->Finalize();
  }
  CHECK(vtkMedVisEGLRenderWindow::GetNumberOfLiveContexts() == 0);
  std::printf("%d check(s), %d failure(s)\n", medvistest::Checks(), failures);
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
}

int TestMedVisEGLRenderWindow(int argc, char* argv[])
{
  std::string mode = "window";
  std::string expected = "EGL";
  for (int i = 1; i + 1 < argc; ++i)
  {
    if (std::strcmp(argv[i], "-mode") == 0)
    {
      mode = argv[i + 1];
    }
    else if (std::strcmp(argv[i], "-expect") == 0)
    {
      expected = argv[i + 1];
    }
  }
  if (mode == "window")
  {
    return TestWindow();
  }
  if (mode == "msaa")
  {
    return TestMultisampledImage(argc, argv);
  }
  if (mode == "errors")
  {
    return TestErrors(expected);
  }
  std::fprintf(stderr, "ERROR: unknown mode %s\n", mode.c_str());
  return EXIT_FAILURE;
}

// The scene-depth copy with a depth + stencil framebuffer (issue 17, item 3): ParaView renders
// into 24-bit depth + 8-bit stencil, and the mapper used to warn and draw the volume over opaque
// geometry there. The head with an opaque sphere half inside it, drawn in a stencil-capable window,
// must give the picture of the same scene in a window without stencil, bit for bit: no warning,
// and the sphere in front of the head drawn in its own colour (the rays stop at its depth).
#include "MedVisTestHelpers.h"

#include "Private/vtkMedVisOpenGL.h"
#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkImageData.h"
#include "vtkMedVisHeadPhantomSource.h"
#include "vtkMedVisRaycastMapper.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSphereSource.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <cstdio>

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

struct Frame
{
  vtkSmartPointer<vtkImageData> Image;
  int DepthBits = 0;
  int StencilBits = 0;
  int Warnings = 0;
  std::string LastWarning;
  int SphereCentre[2] = { 0, 0 };
};

// The head and an opaque unlit red sphere on its near side (centre on the head's surface, so
// that the camera sees the sphere's front half in front of the head and the head in front of
// its back half), drawn once into a window with or without stencil.
Frame Draw(vtkImageData* head, bool stencil)
{
  vtkNew<vtkMedVisRaycastMapper> mapper;
  mapper->SetInputData(head);
  vtkNew<vtkVolumeProperty> property;
  medvistest::MakeHeadProperty(property);
  medvistest::VolumeScene scene(mapper, property, 120, 120);
  scene.Window->SetStencilCapable(stencil ? 1 : 0);
  scene.Renderer->SetBackground(0.0, 0.0, 0.0);
  medvistest::FrameHead(scene.Renderer);

  double centre[3];
  scene.Renderer->GetActiveCamera()->GetDirectionOfProjection(centre);
  const double radius = 0.2 * head->GetLength();
  for (double& c : centre)
  {
    c *= -0.35 * head->GetLength(); // toward the camera, about on the head's near surface
  }
  vtkNew<vtkSphereSource> sphere;
  sphere->SetCenter(centre);
  sphere->SetRadius(radius);
  sphere->SetThetaResolution(48);
  sphere->SetPhiResolution(48);
  vtkNew<vtkPolyDataMapper> sphereMapper;
  sphereMapper->SetInputConnection(sphere->GetOutputPort());
  vtkNew<vtkActor> sphereActor;
  sphereActor->SetMapper(sphereMapper);
  sphereActor->GetProperty()->SetColor(1.0, 0.0, 0.0);
  sphereActor->GetProperty()->SetAmbient(1.0);
  sphereActor->GetProperty()->SetDiffuse(0.0);
  sphereActor->GetProperty()->SetSpecular(0.0);
  scene.Renderer->AddActor(sphereActor);

  vtkNew<medvistest::ErrorObserver> observer;
  observer->Watch(mapper);
  scene.Window->Render();

  Frame frame;
  frame.Warnings = observer->Warnings + observer->Errors;
  frame.LastWarning = observer->LastWarning + observer->LastError;
  // The depth format the frame was drawn into (what the mapper copied from).
  auto* window = vtkOpenGLRenderWindow::SafeDownCast(scene.Window);
  window->MakeCurrent();
  window->GetRenderFramebuffer()->Bind(GL_READ_FRAMEBUFFER);
  glGetFramebufferAttachmentParameteriv(GL_READ_FRAMEBUFFER, GL_DEPTH_ATTACHMENT,
    GL_FRAMEBUFFER_ATTACHMENT_DEPTH_SIZE, &frame.DepthBits);
  glGetFramebufferAttachmentParameteriv(GL_READ_FRAMEBUFFER, GL_DEPTH_ATTACHMENT,
    GL_FRAMEBUFFER_ATTACHMENT_STENCIL_SIZE, &frame.StencilBits);
  frame.Image = medvistest::Capture(scene.Window);

  // The pixel of the sphere's centre (its nearest point to the camera lies in front of the head).
  double display[3];
  scene.Renderer->SetWorldPoint(centre[0], centre[1], centre[2], 1.0);
  scene.Renderer->WorldToDisplay();
  scene.Renderer->GetDisplayPoint(display);
  frame.SphereCentre[0] = static_cast<int>(display[0]);
  frame.SphereCentre[1] = static_cast<int>(display[1]);
  scene.Window->Finalize();
  return frame;
}
}

int TestMedVisSceneDepthStencil(int, char*[])
{
  vtkNew<vtkMedVisHeadPhantomSource> source;
  source->SetDimensions(64, 64, 64);
  source->Update();
  vtkImageData* head = source->GetOutput();

  const Frame plain = Draw(head, false);
  const Frame stencil = Draw(head, true);
  std::printf("without stencil: %d depth bits, %d stencil bits, %d warnings\n", plain.DepthBits,
    plain.StencilBits, plain.Warnings);
  std::printf("with stencil:    %d depth bits, %d stencil bits, %d warnings%s%s\n",
    stencil.DepthBits, stencil.StencilBits, stencil.Warnings, stencil.Warnings ? ": " : "",
    stencil.LastWarning.c_str());
  Check(plain.StencilBits == 0, "the plain window has no stencil");
  Check(stencil.StencilBits == 8 && stencil.DepthBits == 24,
    "the stencil-capable window renders into 24-bit depth + 8-bit stencil (the case under test)");
  Check(plain.Warnings == 0, "no warning without stencil");
  Check(stencil.Warnings == 0, "no warning with stencil (the scene depth was copied)");

  // The sphere in front of the head keeps its own colour: the rays stop at its depth.
  for (const Frame* frame : { &plain, &stencil })
  {
    const int x = frame->SphereCentre[0], y = frame->SphereCentre[1];
    const double r = medvistest::Pixel(frame->Image, x, y, 0);
    const double g = medvistest::Pixel(frame->Image, x, y, 1);
    const double b = medvistest::Pixel(frame->Image, x, y, 2);
    std::printf("%s: pixel (%d, %d) at the sphere's centre = (%.0f, %.0f, %.0f)/255\n",
      frame == &plain ? "without stencil" : "with stencil", x, y, 255 * r, 255 * g, 255 * b);
    Check(r >= 254.0 / 255.0 && g <= 1.0 / 255.0 && b <= 1.0 / 255.0,
      "the sphere in front of the head is drawn unblended (the volume stops at its depth)");
  }

  // The two windows agree to the last bit.
  const double difference = medvistest::MaxDifference(plain.Image, stencil.Image);
  std::printf("largest channel difference with and without stencil: %.0f/255\n", 255 * difference);
  Check(difference == 0.0, "the same picture with and without stencil");

  std::printf("%d of %d checks failed\n", failures, medvistest::Checks());
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}

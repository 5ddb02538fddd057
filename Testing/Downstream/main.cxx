// Renders the phantom with the installed mapper; prints a line the test looks for.
#include <vtkMedVisHeadPhantomSource.h>
#if __has_include(<vtkMedVisHeadlessFactory.h>) // MedVis::RenderingEGL: VTK < 9.4 only
#include <vtkMedVisHeadlessFactory.h>
#endif
#include <vtkMedVisRaycastMapper.h>
#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkVolume.h>

#include <cstdio>

int main()
{
#if __has_include(<vtkMedVisHeadlessFactory.h>)
  vtkMedVisHeadlessFactory::Install(); // ctest runs it with DISPLAY unset: an EGL window
#endif
  vtkNew<vtkMedVisHeadPhantomSource> head;
  head->SetDimensions(32, 32, 32);
  vtkNew<vtkMedVisRaycastMapper> mapper;
  mapper->SetInputConnection(head->GetOutputPort());
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  vtkNew<vtkRenderer> renderer;
  renderer->AddVolume(volume);
  vtkNew<vtkRenderWindow> window;
  window->SetSize(64, 64);
  window->AddRenderer(renderer);
  window->Render();
  if (!mapper->GetLastRenderDrew())
  {
    std::fprintf(stderr, "downstream: the mapper drew nothing\n");
    return 1;
  }
  std::printf("downstream: rendered %s\n", mapper->GetClassName());
  return 0;
}

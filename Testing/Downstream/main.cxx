// Renders the phantom with the installed mapper; prints a line the test looks for.
#include <vtkMedVisHeadPhantomSource.h>
#include <vtkMedVisHeadlessFactory.h>
#include <vtkMedVisRaycastMapper.h>
#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkVolume.h>

#include <cstdio>

int main()
{
  vtkMedVisHeadlessFactory::Install(); // ctest runs it with DISPLAY unset: an EGL window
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

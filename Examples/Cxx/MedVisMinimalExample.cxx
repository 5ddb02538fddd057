// The README's ten lines: vtkMedVisRaycastMapper dropped into a plain VTK volume pipeline.
#include <vtkColorTransferFunction.h>
#include <vtkMedVisHeadPhantomSource.h>
#if __has_include(<vtkMedVisHeadlessFactory.h>) // MedVis::RenderingEGL: VTK < 9.4 only
#include <vtkMedVisHeadlessFactory.h>
#endif
#include <vtkMedVisRaycastMapper.h>
#include <vtkNew.h>
#include <vtkPiecewiseFunction.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkVolume.h>
#include <vtkVolumeProperty.h>

int main()
{
#if __has_include(<vtkMedVisHeadlessFactory.h>)
  vtkMedVisHeadlessFactory::Install(); // no DISPLAY: an EGL window
#endif
  vtkNew<vtkMedVisHeadPhantomSource> head; // CT-like phantom in HU
  vtkNew<vtkMedVisRaycastMapper> mapper;   // instead of vtkGPUVolumeRayCastMapper
  mapper->SetInputConnection(head->GetOutputPort());
  mapper->SetWindowLevel(2000, 500); // windowing: no texture rebuild
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(0, 0, 0, 0);
  color->AddRGBPoint(1, 1, 0.9, 0.8);
  vtkNew<vtkPiecewiseFunction> opacity; // functions on [0, 1], stretched
  opacity->AddPoint(0.5, 0);            //   over the window at render time
  opacity->AddPoint(1, 0.3);
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->GetProperty()->SetColor(color);
  volume->GetProperty()->SetScalarOpacity(opacity);
  vtkNew<vtkRenderer> renderer;
  renderer->AddVolume(volume);
  vtkNew<vtkRenderWindow> window;
  window->AddRenderer(renderer);
  window->Render();
  return mapper->GetLastRenderDrew() ? 0 : 1;
}

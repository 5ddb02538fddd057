#include "vtkMedVisViewerInteractorStyle.h"

#include "vtkCallbackCommand.h"
#include "vtkInteractorStyleImage.h" // VTKIS_WINDOW_LEVEL
#include "vtkMedVisRaycastMapper.h"
#include "vtkObjectFactory.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkMedVisViewerInteractorStyle);

vtkMedVisViewerInteractorStyle::vtkMedVisViewerInteractorStyle() = default;

void vtkMedVisViewerInteractorStyle::OnRightButtonDown()
{
  vtkRenderWindowInteractor* rwi = this->Interactor;
  if (!rwi || !this->Mapper)
  {
    return;
  }
  const int* pos = rwi->GetEventPosition();
  this->FindPokedRenderer(pos[0], pos[1]);
  if (!this->CurrentRenderer)
  {
    return;
  }
  // The window as the last render used it: the one set, or the functions' range.
  double window[2];
  this->Mapper->GetWindow(window);
  this->StartWindow = window[1] - window[0];
  this->StartLevel = 0.5 * (window[0] + window[1]);
  this->CurrentWindow = this->StartWindow;
  this->CurrentLevel = this->StartLevel;
  this->StartPosition[0] = pos[0];
  this->StartPosition[1] = pos[1];
  this->WindowLevelActive = true;
  this->GrabFocus(this->EventCallbackCommand);
  // Interactive frames while dragging (the mapper's level of detail), a still one at the end.
  this->StartState(VTKIS_WINDOW_LEVEL);
  this->InvokeEvent(vtkCommand::StartWindowLevelEvent, nullptr);
}

void vtkMedVisViewerInteractorStyle::OnMouseMove()
{
  if (!this->WindowLevelActive)
  {
    this->Superclass::OnMouseMove();
    return;
  }
  vtkRenderWindowInteractor* rwi = this->Interactor;
  const int* pos = rwi->GetEventPosition();
  const int* size = this->CurrentRenderer->GetSize();
  const double range = std::max(this->DataRange[1] - this->DataRange[0], 1e-12);
  // VTK's y grows upwards: moving the mouse up raises the level.
  const double dx = pos[0] - this->StartPosition[0];
  const double dy = pos[1] - this->StartPosition[1];
  const double perPixelX = this->SensitivityScale * range / std::max(size[0], 1);
  const double perPixelY = this->SensitivityScale * range / std::max(size[1], 1);
  this->CurrentWindow = std::max(this->StartWindow + dx * perPixelX, 1e-3 * range);
  this->CurrentLevel = this->StartLevel + dy * perPixelY;
  this->Mapper->SetWindowLevel(this->CurrentWindow, this->CurrentLevel);
  this->InvokeEvent(vtkCommand::WindowLevelEvent, nullptr);
  rwi->Render();
}

void vtkMedVisViewerInteractorStyle::OnRightButtonUp()
{
  if (!this->WindowLevelActive)
  {
    return;
  }
  this->WindowLevelActive = false;
  this->InvokeEvent(vtkCommand::EndWindowLevelEvent, nullptr);
  this->StopState(); // renders once at the still update rate
  this->ReleaseFocus();
}

void vtkMedVisViewerInteractorStyle::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "DataRange: " << this->DataRange[0] << " " << this->DataRange[1] << "\n";
  os << indent << "SensitivityScale: " << this->SensitivityScale << "\n";
  os << indent << "WindowLevelActive: " << this->WindowLevelActive << "\n";
  os << indent << "CurrentWindow: " << this->CurrentWindow << "\n";
  os << indent << "CurrentLevel: " << this->CurrentLevel << "\n";
}

/**
 * @class   vtkMedVisViewerInteractorStyle
 * @brief   Mouse mapping of the viewer's 3D view, as in clinical workstations.
 *
 * Left drag rotates (trackball camera), middle drag pans, the wheel zooms (all from
 * vtkInteractorStyleTrackballCamera), and right drag changes window/level: horizontal motion
 * changes the width (right = wider), vertical motion the level (up = higher). The new window goes
 * straight to vtkMedVisRaycastMapper::SetWindowLevel, which costs two shader uniforms: no texture
 * and no table is rebuilt while dragging. StartWindowLevelEvent, WindowLevelEvent and
 * EndWindowLevelEvent are fired so that the viewer can show the values live. The drag runs at the
 * interactor's desired (interactive) update rate, so the mapper may lengthen its sample step
 * while dragging; releasing the button renders once at the still rate, at full quality.
 *
 * Sensitivity: one pixel is SensitivityScale * (data range) / (view size) data units, so the whole
 * data range is one view width (height) of motion at scale 1 (the default). The width never goes
 * below 1e-3 of the data range.
 */
#ifndef vtkMedVisViewerInteractorStyle_h
#define vtkMedVisViewerInteractorStyle_h

#include "vtkInteractorStyleTrackballCamera.h"

class vtkMedVisRaycastMapper;

class vtkMedVisViewerInteractorStyle : public vtkInteractorStyleTrackballCamera
{
public:
  static vtkMedVisViewerInteractorStyle* New();
  vtkTypeMacro(vtkMedVisViewerInteractorStyle, vtkInteractorStyleTrackballCamera);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** The mapper whose window is dragged (not reference counted: the viewer owns both). */
  void SetMapper(vtkMedVisRaycastMapper* mapper) { this->Mapper = mapper; }

  /** The data range that scales the motion. */
  vtkSetVector2Macro(DataRange, double);
  vtkGetVector2Macro(DataRange, double);

  vtkSetClampMacro(SensitivityScale, double, 1e-6, 1e6);
  vtkGetMacro(SensitivityScale, double);

  /** True while a right-button window/level drag is going on. */
  vtkGetMacro(WindowLevelActive, bool);

  /** Width and centre of the window as last set by a drag. */
  vtkGetMacro(CurrentWindow, double);
  vtkGetMacro(CurrentLevel, double);

  void OnRightButtonDown() override;
  void OnRightButtonUp() override;
  void OnMouseMove() override;

protected:
  vtkMedVisViewerInteractorStyle();
  ~vtkMedVisViewerInteractorStyle() override = default;

  vtkMedVisRaycastMapper* Mapper = nullptr;
  double DataRange[2] = { 0.0, 1.0 };
  double SensitivityScale = 1.0;
  bool WindowLevelActive = false;
  int StartPosition[2] = { 0, 0 };
  double StartWindow = 1.0;
  double StartLevel = 0.5;
  double CurrentWindow = 1.0;
  double CurrentLevel = 0.5;

private:
  vtkMedVisViewerInteractorStyle(const vtkMedVisViewerInteractorStyle&) = delete;
  void operator=(const vtkMedVisViewerInteractorStyle&) = delete;
};

#endif

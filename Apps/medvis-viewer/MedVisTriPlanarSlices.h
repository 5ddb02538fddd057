/**
 * @class   MedVisTriPlanarSlices
 * @brief   Three mutually orthogonal grey-value reslice planes shown inside the 3D view.
 *
 * Each plane is a vtkImageSlice drawn by a vtkImageResliceMapper on its own vtkPlane. They are
 * opaque geometry, so vtkMedVisRaycastMapper composites the volume against their depth: the
 * volume in front of a plane covers it, the volume behind it is hidden. Two ways to place them:
 *  - independent: along the data's own i, j, k axes (axial, coronal, sagittal for an axial
 *    stack), each at a fraction 0..1 of the extent (one slider each in the viewer);
 *  - following a clip plane: the first plane lies on the clip plane, the other two are
 *    orthogonal to it and to each other, all three through the clip plane's origin (an
 *    oblique MPR that moves with the cut).
 * The grey mapping is a window/level in data units (the viewer passes its own).
 *
 * Cost: each render reslices three planes on the CPU at screen resolution.
 */
#ifndef MedVisTriPlanarSlices_h
#define MedVisTriPlanarSlices_h

#include "vtkSmartPointer.h"

class vtkImageData;
class vtkImageSlice;
class vtkImageResliceMapper;
class vtkPlane;
class vtkRenderer;

class MedVisTriPlanarSlices
{
public:
  explicit MedVisTriPlanarSlices(vtkRenderer* renderer);
  ~MedVisTriPlanarSlices();

  /** The volume to slice; planes go back to the centre, independent mode. */
  void SetInput(vtkImageData* image);

  void SetVisible(bool visible);
  bool GetVisible() const { return this->Visible; }
  /** Shows or hides one plane (0..2) while the set is visible. */
  void SetPlaneVisible(int axis, bool visible);
  bool GetPlaneVisible(int axis) const { return this->PlaneVisible[axis]; }

  /** Independent mode: plane `axis` (0 = i, 1 = j, 2 = k) at `fraction` (0..1) of the extent. */
  void SetPosition(int axis, double fraction);
  double GetPosition(int axis) const { return this->Fraction[axis]; }

  /** Follow mode: the three planes through `origin`, the first with `normal`. */
  void FollowPlane(const double origin[3], const double normal[3]);
  /** Back to independent mode at the current fractions. */
  void StopFollowing();
  bool GetFollowing() const { return this->Following; }

  void SetWindowLevel(double window, double level);

  vtkImageSlice* GetSlice(int axis) const;
  vtkPlane* GetSlicePlane(int axis) const;

private:
  MedVisTriPlanarSlices(const MedVisTriPlanarSlices&) = delete;
  void operator=(const MedVisTriPlanarSlices&) = delete;
  void UpdateIndependentPlane(int axis);
  void UpdateVisibility();

  vtkRenderer* Renderer;
  vtkSmartPointer<vtkImageData> Image;
  vtkSmartPointer<vtkImageSlice> Slices[3];
  vtkSmartPointer<vtkImageResliceMapper> Mappers[3];
  vtkSmartPointer<vtkPlane> Planes[3];
  double Fraction[3] = { 0.5, 0.5, 0.5 };
  bool PlaneVisible[3] = { true, true, true };
  bool Visible = false;
  bool Following = false;
};

#endif

#include "MedVisTriPlanarSlices.h"

#include "vtkImageData.h"
#include "vtkImageProperty.h"
#include "vtkImageResliceMapper.h"
#include "vtkImageSlice.h"
#include "vtkMath.h"
#include "vtkMatrix3x3.h"
#include "vtkPlane.h"
#include "vtkRenderer.h"

#include <algorithm>
#include <cmath>

MedVisTriPlanarSlices::MedVisTriPlanarSlices(vtkRenderer* renderer)
  : Renderer(renderer)
{
  for (int a = 0; a < 3; ++a)
  {
    this->Planes[a] = vtkSmartPointer<vtkPlane>::New();
    this->Mappers[a] = vtkSmartPointer<vtkImageResliceMapper>::New();
    this->Mappers[a]->SetSlicePlane(this->Planes[a]);
    this->Mappers[a]->SliceFacesCameraOff();
    this->Mappers[a]->SliceAtFocalPointOff();
    this->Slices[a] = vtkSmartPointer<vtkImageSlice>::New();
    this->Slices[a]->SetMapper(this->Mappers[a]);
    vtkImageProperty* property = this->Slices[a]->GetProperty();
    property->SetInterpolationTypeToLinear();
    property->SetOpacity(1.0);
    this->Slices[a]->VisibilityOff();
    this->Slices[a]->PickableOff();
    this->Renderer->AddViewProp(this->Slices[a]);
  }
}

MedVisTriPlanarSlices::~MedVisTriPlanarSlices()
{
  for (int a = 0; a < 3; ++a)
  {
    this->Renderer->RemoveViewProp(this->Slices[a]);
  }
}

void MedVisTriPlanarSlices::SetInput(vtkImageData* image)
{
  this->Image = image;
  this->Following = false;
  for (int a = 0; a < 3; ++a)
  {
    this->Mappers[a]->SetInputData(image);
    this->Fraction[a] = 0.5;
    this->UpdateIndependentPlane(a);
  }
  this->UpdateVisibility();
}

void MedVisTriPlanarSlices::SetVisible(bool visible)
{
  this->Visible = visible;
  this->UpdateVisibility();
}

void MedVisTriPlanarSlices::SetPlaneVisible(int axis, bool visible)
{
  if (axis >= 0 && axis < 3)
  {
    this->PlaneVisible[axis] = visible;
    this->UpdateVisibility();
  }
}

void MedVisTriPlanarSlices::UpdateVisibility()
{
  for (int a = 0; a < 3; ++a)
  {
    this->Slices[a]->SetVisibility(this->Visible && this->PlaneVisible[a] && this->Image ? 1 : 0);
  }
}

void MedVisTriPlanarSlices::SetPosition(int axis, double fraction)
{
  if (axis < 0 || axis > 2)
  {
    return;
  }
  this->Fraction[axis] = std::min(std::max(fraction, 0.0), 1.0);
  if (!this->Following)
  {
    this->UpdateIndependentPlane(axis);
  }
}

void MedVisTriPlanarSlices::UpdateIndependentPlane(int axis)
{
  if (!this->Image)
  {
    return;
  }
  // The plane through index position `fraction` of the extent along `axis`, its normal the
  // data's axis direction in world coordinates (the direction matrix's column).
  int extent[6];
  this->Image->GetExtent(extent);
  double ijk[3];
  for (int a = 0; a < 3; ++a)
  {
    ijk[a] = 0.5 * (extent[2 * a] + extent[2 * a + 1]);
  }
  ijk[axis] = extent[2 * axis] + this->Fraction[axis] * (extent[2 * axis + 1] - extent[2 * axis]);
  double origin[3];
  this->Image->TransformContinuousIndexToPhysicalPoint(ijk, origin);
  vtkMatrix3x3* direction = this->Image->GetDirectionMatrix();
  double normal[3] = { direction->GetElement(0, axis), direction->GetElement(1, axis),
    direction->GetElement(2, axis) };
  this->Planes[axis]->SetOrigin(origin);
  this->Planes[axis]->SetNormal(normal);
}

void MedVisTriPlanarSlices::FollowPlane(const double origin[3], const double normal[3])
{
  double n[3] = { normal[0], normal[1], normal[2] };
  if (vtkMath::Normalize(n) <= 0.0)
  {
    return;
  }
  this->Following = true;
  // Complete n to an orthonormal frame with the world axis least aligned with it.
  int least = 0;
  for (int a = 1; a < 3; ++a)
  {
    if (std::abs(n[a]) < std::abs(n[least]))
    {
      least = a;
    }
  }
  double e[3] = { 0, 0, 0 };
  e[least] = 1.0;
  double u[3], v[3];
  vtkMath::Cross(n, e, u);
  vtkMath::Normalize(u);
  vtkMath::Cross(n, u, v);
  const double* normals[3] = { n, u, v };
  for (int a = 0; a < 3; ++a)
  {
    this->Planes[a]->SetOrigin(origin[0], origin[1], origin[2]);
    this->Planes[a]->SetNormal(normals[a][0], normals[a][1], normals[a][2]);
  }
}

void MedVisTriPlanarSlices::StopFollowing()
{
  this->Following = false;
  for (int a = 0; a < 3; ++a)
  {
    this->UpdateIndependentPlane(a);
  }
}

void MedVisTriPlanarSlices::SetWindowLevel(double window, double level)
{
  for (int a = 0; a < 3; ++a)
  {
    this->Slices[a]->GetProperty()->SetColorWindow(window);
    this->Slices[a]->GetProperty()->SetColorLevel(level);
  }
}

vtkImageSlice* MedVisTriPlanarSlices::GetSlice(int axis) const
{
  return (axis >= 0 && axis < 3) ? this->Slices[axis].Get() : nullptr;
}

vtkPlane* MedVisTriPlanarSlices::GetSlicePlane(int axis) const
{
  return (axis >= 0 && axis < 3) ? this->Planes[axis].Get() : nullptr;
}

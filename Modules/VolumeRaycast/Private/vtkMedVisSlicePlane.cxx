#include "Private/vtkMedVisSlicePlane.h"

#include "vtkPlane.h"

#include <cmath>

namespace medvis
{
//------------------------------------------------------------------------------
bool SlicePlaneIn(vtkImplicitFunction* function, const glm::dmat4& frameToWorld, glm::dvec4& plane,
  std::string& problem)
{
  plane = glm::dvec4(0.0);
  vtkPlane* slice = vtkPlane::SafeDownCast(function);
  if (!slice)
  {
    problem = function ? std::string("The slice function is a ") + function->GetClassName() +
        ": slice blending needs a vtkPlane (vtkVolumeProperty::SetSliceFunction)."
                       : std::string("Slice blending needs a slice function: "
                                     "vtkVolumeProperty::SetSliceFunction(a vtkPlane).");
    return false;
  }
  double n[3], o[3];
  slice->GetNormal(n);
  slice->GetOrigin(o);
  bool finite = true;
  for (int k = 0; k < 3; ++k)
  {
    finite = finite && std::isfinite(n[k]) && std::isfinite(o[k]);
  }
  // As for clip planes: x = M u turns n.x + d = 0 into (M^T (n, d)).u = 0.
  const glm::dvec4 world(n[0], n[1], n[2], -(n[0] * o[0] + n[1] * o[1] + n[2] * o[2]));
  const glm::dvec4 p = glm::transpose(frameToWorld) * world;
  const double length = glm::length(glm::dvec3(p));
  if (!finite || !(length > 0.0) || !std::isfinite(length) || !std::isfinite(p.w))
  {
    problem = "The slice plane has a zero or non-finite normal or origin: nothing to slice.";
    return false;
  }
  plane = p / length;
  return true;
}

//------------------------------------------------------------------------------
bool SliceCrossing(
  const glm::dvec4& plane, const glm::dvec3& origin, const glm::dvec3& dir, double& s)
{
  const double den = glm::dot(glm::dvec3(plane), dir);
  if (den == 0.0)
  {
    return false;
  }
  s = -(glm::dot(glm::dvec3(plane), origin) + plane.w) / den;
  return true;
}
}

#include "Private/vtkMedVisGhostExtent.h"

#include "vtkCellData.h"
#include "vtkDataSetAttributes.h"
#include "vtkImageData.h"
#include "vtkPointData.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>

namespace medvis
{
namespace
{
// The first and the last tuple of `ghosts` without `flag`; false when every tuple has it.
bool FirstAndLastOwned(
  vtkUnsignedCharArray* ghosts, unsigned char flag, vtkIdType& first, vtkIdType& last)
{
  const vtkIdType n = ghosts->GetNumberOfTuples();
  const unsigned char* values = ghosts->GetPointer(0);
  first = 0;
  while (first < n && (values[first] & flag))
  {
    ++first;
  }
  if (first == n)
  {
    return false;
  }
  last = n - 1;
  while (values[last] & flag)
  {
    --last;
  }
  return true;
}

// Structured coordinates (x fastest) of tuple `id` of a grid of `dims`.
void Coordinates(vtkIdType id, const int dims[3], int ijk[3])
{
  ijk[0] = static_cast<int>(id % dims[0]);
  ijk[1] = static_cast<int>((id / dims[0]) % dims[1]);
  ijk[2] = static_cast<int>(id / (static_cast<vtkIdType>(dims[0]) * dims[1]));
}
}

//------------------------------------------------------------------------------
bool NonGhostExtent(vtkImageData* image, int extent[6])
{
  image->GetExtent(extent);
  int pointDims[3];
  image->GetDimensions(pointDims);
  // Cells: the owned cells' box, [first cell, last cell + 1] in points (a flat axis, one point
  // thick, keeps its extent).
  auto* cellGhosts = vtkUnsignedCharArray::SafeDownCast(
    image->GetCellData()->GetArray(vtkDataSetAttributes::GhostArrayName()));
  int cellDims[3];
  for (int axis = 0; axis < 3; ++axis)
  {
    cellDims[axis] = std::max(pointDims[axis] - 1, 1);
  }
  const vtkIdType cellCount =
    static_cast<vtkIdType>(cellDims[0]) * cellDims[1] * static_cast<vtkIdType>(cellDims[2]);
  if (cellGhosts && cellGhosts->GetNumberOfComponents() == 1 &&
    cellGhosts->GetNumberOfTuples() == cellCount)
  {
    vtkIdType first, last;
    if (!FirstAndLastOwned(cellGhosts, vtkDataSetAttributes::DUPLICATECELL, first, last))
    {
      return false;
    }
    int lo[3], hi[3];
    Coordinates(first, cellDims, lo);
    Coordinates(last, cellDims, hi);
    for (int axis = 0; axis < 3; ++axis)
    {
      if (pointDims[axis] > 1)
      {
        const int base = extent[2 * axis];
        extent[2 * axis] = base + lo[axis];
        extent[2 * axis + 1] = base + hi[axis] + 1;
      }
    }
    return true;
  }
  // Points only: the owned points' box.
  auto* pointGhosts = vtkUnsignedCharArray::SafeDownCast(
    image->GetPointData()->GetArray(vtkDataSetAttributes::GhostArrayName()));
  if (pointGhosts && pointGhosts->GetNumberOfComponents() == 1 &&
    pointGhosts->GetNumberOfTuples() == image->GetNumberOfPoints())
  {
    vtkIdType first, last;
    if (!FirstAndLastOwned(pointGhosts, vtkDataSetAttributes::DUPLICATEPOINT, first, last))
    {
      return false;
    }
    int lo[3], hi[3];
    Coordinates(first, pointDims, lo);
    Coordinates(last, pointDims, hi);
    for (int axis = 0; axis < 3; ++axis)
    {
      const int base = extent[2 * axis];
      extent[2 * axis] = base + lo[axis];
      extent[2 * axis + 1] = base + hi[axis];
    }
    return true;
  }
  return false;
}
}

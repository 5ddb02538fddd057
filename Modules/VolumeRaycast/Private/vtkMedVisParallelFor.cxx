#include "Private/vtkMedVisParallelFor.h"

#include "vtkSMPTools.h"

namespace
{
// vtkSMPTools takes the functor by reference and may copy nothing: a thin adaptor is enough.
struct Body
{
  const medvis::ParallelBody& Function;
  void operator()(vtkIdType begin, vtkIdType end) const { this->Function(begin, end); }
};
}

void medvis::ParallelFor(vtkIdType first, vtkIdType last, const ParallelBody& body)
{
  Body adaptor{ body };
  vtkSMPTools::For(first, last, adaptor);
}

void medvis::ParallelFor(vtkIdType first, vtkIdType last, vtkIdType grain, const ParallelBody& body)
{
  Body adaptor{ body };
  vtkSMPTools::For(first, last, grain, adaptor);
}

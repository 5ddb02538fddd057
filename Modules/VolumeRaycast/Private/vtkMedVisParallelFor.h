/**
 * @file   vtkMedVisParallelFor.h
 * @brief  vtkSMPTools::For behind one non-template call (private).
 *
 * What it does: runs `body(begin, end)` over sub-ranges of [first, last) on VTK's SMP backend
 * (whichever vtkSMPTools selects at run time, VTK_SMP_BACKEND_IN_USE), exactly as
 * vtkSMPTools::For would with a lambda; vtkSMPThreadLocal works inside `body` as usual.
 *
 * Why it exists: every vtkSMPTools::For call instantiates VTK 9.1's For for each compiled-in
 * backend (Sequential, STDThread, TBB in Debian's build), once per functor type. Called from a
 * template over the 14 scalar types of vtkTemplateMacro (times code types), that was 42
 * instantiations and 40 s of compile time for one 265-line file (vtkMedVisBrickGrid.cxx). Here
 * the backends are instantiated once, for std::function, in vtkMedVisParallelFor.cxx.
 *
 * What it does not: functors with Initialize()/Reduce() (vtkSMPTools detects those members;
 * keep thread-local state in vtkSMPThreadLocal and reduce after the call instead).
 *
 * Cost: one indirect call per chunk (chunks are thousands of items), nothing per item.
 */
#ifndef vtkMedVisParallelFor_h
#define vtkMedVisParallelFor_h

#include "vtkType.h"

#include <functional>

namespace medvis
{
using ParallelBody = std::function<void(vtkIdType begin, vtkIdType end)>;

// vtkSMPTools::For(first, last, body): the backend picks the grain.
void ParallelFor(vtkIdType first, vtkIdType last, const ParallelBody& body);
// vtkSMPTools::For(first, last, grain, body).
void ParallelFor(vtkIdType first, vtkIdType last, vtkIdType grain, const ParallelBody& body);
}

#endif

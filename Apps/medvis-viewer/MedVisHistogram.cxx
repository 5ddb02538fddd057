#include "MedVisHistogram.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkPointData.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"
#include "vtkType.h"

#include <algorithm>
#include <cmath>

namespace
{
template <typename T>
struct CountValues
{
  const T* Values;
  double Minimum;
  double Scale; // bins per data unit
  int Bins;
  std::vector<std::int64_t>* Total;
  vtkSMPThreadLocal<std::vector<std::int64_t>> Local;

  void Initialize() { this->Local.Local().assign(this->Bins, 0); }
  void operator()(vtkIdType begin, vtkIdType end)
  {
    std::vector<std::int64_t>& counts = this->Local.Local();
    for (vtkIdType i = begin; i < end; ++i)
    {
      const double v = static_cast<double>(this->Values[i]);
      int bin = static_cast<int>((v - this->Minimum) * this->Scale);
      bin = std::min(std::max(bin, 0), this->Bins - 1);
      ++counts[bin];
    }
  }
  void Reduce()
  {
    this->Total->assign(this->Bins, 0);
    for (const auto& counts : this->Local)
    {
      for (int b = 0; b < this->Bins; ++b)
      {
        (*this->Total)[b] += counts[b];
      }
    }
  }
};

template <typename T>
void CountAll(const T* values, vtkIdType n, double minimum, double scale, int bins,
  std::vector<std::int64_t>* total)
{
  CountValues<T> counter{ values, minimum, scale, bins, total, {} };
  vtkSMPTools::For(0, n, counter);
}
}

bool MedVisHistogram::Compute(vtkImageData* image, int bins)
{
  this->Counts.clear();
  vtkDataArray* scalars = image ? image->GetPointData()->GetScalars() : nullptr;
  if (!scalars || scalars->GetNumberOfTuples() == 0 || scalars->GetNumberOfComponents() != 1 ||
    bins < 1)
  {
    return false;
  }
  scalars->GetRange(this->Range);
  const double width = this->Range[1] - this->Range[0];
  const double scale = width > 0 ? bins / width : 0.0;
  switch (scalars->GetDataType())
  {
    vtkTemplateMacro(CountAll(static_cast<const VTK_TT*>(scalars->GetVoidPointer(0)),
      scalars->GetNumberOfTuples(), this->Range[0], scale, bins, &this->Counts));
    default:
      return false;
  }
  return !this->Counts.empty();
}

std::int64_t MedVisHistogram::GetLargestCount() const
{
  return this->Counts.empty() ? 0 : *std::max_element(this->Counts.begin(), this->Counts.end());
}

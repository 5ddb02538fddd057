#include "Private/vtkMedVisDICOMOutputType.h"

#include "vtkType.h"

#include <algorithm>
#include <cmath>

namespace medvis
{
namespace dicom
{
namespace
{
bool IsInteger(double v)
{
  return std::abs(v - std::round(v)) < 1e-6;
}
}

StoredRange DeclaredRange(int bitsStored, bool isSigned, double slope, double intercept)
{
  StoredRange r;
  r.Min = isSigned ? -std::ldexp(1.0, bitsStored - 1) : 0.0;
  r.Max = isSigned ? std::ldexp(1.0, bitsStored - 1) - 1 : std::ldexp(1.0, bitsStored) - 1;
  r.Slope = slope;
  r.Intercept = intercept;
  return r;
}

int ChooseScalarType(const std::vector<StoredRange>& slices, RangeSource source)
{
  bool integer = true;
  double lo = 0, hi = 0;
  for (size_t k = 0; k < slices.size(); ++k)
  {
    const StoredRange& s = slices[k];
    const double a = s.Min * s.Slope + s.Intercept, b = s.Max * s.Slope + s.Intercept;
    lo = k ? std::min(lo, std::min(a, b)) : std::min(a, b);
    hi = k ? std::max(hi, std::max(a, b)) : std::max(a, b);
    integer = integer && IsInteger(s.Slope) && IsInteger(s.Intercept);
  }
  if (integer && lo >= VTK_SHORT_MIN && hi <= VTK_SHORT_MAX)
  {
    return VTK_SHORT;
  }
  if (integer && lo >= 0 && hi <= VTK_UNSIGNED_SHORT_MAX)
  {
    return VTK_UNSIGNED_SHORT;
  }
  if (integer && source == RangeSource::Declared)
  {
    // Declared range too wide (e.g. signed 16 bit plus an intercept); real CT values fit int16.
    return VTK_SHORT;
  }
  return VTK_FLOAT;
}
}
}

#include "vtkMedVisImageMetrics.h"

#include "vtkAOSDataArrayTemplate.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkType.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <vector>

vtkStandardNewMacro(vtkMedVisImageMetrics);
vtkCxxSetObjectMacro(vtkMedVisImageMetrics, FootprintMask, vtkImageData);
vtkCxxSetObjectMacro(vtkMedVisImageMetrics, ScoredPixels, vtkImageData);

namespace
{
// Error thresholds of the fractions, with room for the rounding of k/255 - m/255 in double
// and of k/255 stored as float (1e-6 is 1/4000 of a level).
const double Level1 = 1.0 / 255.0 + 1e-6;
const double Level4 = 4.0 / 255.0 + 1e-6;
// How far outside [0, 1] a float value may be before it counts as garbage.
const double RangeSlack = 1e-6;

// Copies every component of `array` into `out` as doubles, uchar divided by 255.
template <typename T>
void LoadTyped(vtkDataArray* array, bool bytes, std::vector<double>& out)
{
  const vtkIdType count = array->GetNumberOfValues();
  out.resize(static_cast<size_t>(count));
  if (auto* aos = vtkAOSDataArrayTemplate<T>::FastDownCast(array))
  {
    const T* values = aos->GetPointer(0);
    for (vtkIdType i = 0; i < count; ++i)
    {
      out[i] = bytes ? values[i] / 255.0 : static_cast<double>(values[i]);
    }
    return;
  }
  // Any other memory layout: slower, same values.
  const int nc = array->GetNumberOfComponents();
  for (vtkIdType t = 0; t < array->GetNumberOfTuples(); ++t)
  {
    for (int c = 0; c < nc; ++c)
    {
      const double v = array->GetComponent(t, c);
      out[t * nc + c] = bytes ? v / 255.0 : v;
    }
  }
}

bool Load(vtkDataArray* array, std::vector<double>& out)
{
  switch (array->GetDataType())
  {
    case VTK_UNSIGNED_CHAR:
      LoadTyped<unsigned char>(array, true, out);
      return true;
    case VTK_FLOAT:
      LoadTyped<float>(array, false, out);
      return true;
    case VTK_DOUBLE:
      LoadTyped<double>(array, false, out);
      return true;
    default:
      return false;
  }
}

bool IsGarbage(double v)
{
  return !std::isfinite(v) || v < -RangeSlack || v > 1.0 + RangeSlack;
}
}

//------------------------------------------------------------------------------
vtkMedVisImageMetrics::vtkMedVisImageMetrics()
  : FootprintMask(nullptr)
  , ScoredPixels(nullptr)
  , BackgroundThreshold(1.0 / 512.0)
{
  this->ResetResults();
  this->Summary = "no comparison yet";
}

//------------------------------------------------------------------------------
vtkMedVisImageMetrics::~vtkMedVisImageMetrics()
{
  this->SetFootprintMask(nullptr);
  this->SetScoredPixels(nullptr);
}

//------------------------------------------------------------------------------
void vtkMedVisImageMetrics::ResetResults()
{
  this->RMSE = 0.0;
  this->MaximumError = 0.0;
  this->PSNR = GetMaximumPSNR();
  this->FractionAbove1 = 0.0;
  this->FractionAbove4 = 0.0;
  this->NumberOfGarbagePixels = 0;
  this->NumberOfReferenceGarbagePixels = 0;
  this->NumberOfFootprintPixels = 0;
  this->MaximumErrorPosition[0] = this->MaximumErrorPosition[1] = -1;
  this->NumberOfComparedComponents = 0;
}

//------------------------------------------------------------------------------
int vtkMedVisImageMetrics::Compare(vtkImageData* test, vtkImageData* reference)
{
  this->ResetResults();
  this->Modified();
  auto fail = [this](const std::string& why)
  {
    this->Summary = "comparison failed: " + why;
    vtkErrorMacro(<< why);
    return 0;
  };
  if (!test || !reference)
  {
    return fail(std::string("Compare needs two images, got a null ") +
      (!test ? "test" : "reference") + " image.");
  }
  vtkImageData* images[2] = { test, reference };
  const char* names[2] = { "test", "reference" };
  vtkDataArray* scalars[2];
  int dims[2][3];
  for (int n = 0; n < 2; ++n)
  {
    images[n]->GetDimensions(dims[n]);
    scalars[n] = images[n]->GetPointData()->GetScalars();
    if (!scalars[n] || scalars[n]->GetNumberOfTuples() == 0)
    {
      return fail(std::string("The ") + names[n] + " image has no point scalars.");
    }
    const int type = scalars[n]->GetDataType();
    if (type != VTK_UNSIGNED_CHAR && type != VTK_FLOAT && type != VTK_DOUBLE)
    {
      return fail(std::string("The ") + names[n] + " image's scalar type is " +
        scalars[n]->GetDataTypeAsString() +
        "; only unsigned char, float and double are supported.");
    }
    const int nc = scalars[n]->GetNumberOfComponents();
    if (nc != 3 && nc != 4)
    {
      return fail(std::string("The ") + names[n] + " image has " + std::to_string(nc) +
        " components; 3 (RGB) or 4 (RGBA) are supported.");
    }
    if (dims[n][2] != 1)
    {
      return fail(std::string("The ") + names[n] + " image is 3D (" + std::to_string(dims[n][0]) +
        "x" + std::to_string(dims[n][1]) + "x" + std::to_string(dims[n][2]) +
        "); Compare takes 2D images.");
    }
  }
  if (dims[0][0] != dims[1][0] || dims[0][1] != dims[1][1])
  {
    return fail("The images differ in size: test " + std::to_string(dims[0][0]) + "x" +
      std::to_string(dims[0][1]) + ", reference " + std::to_string(dims[1][0]) + "x" +
      std::to_string(dims[1][1]) + ".");
  }
  const int width = dims[0][0];
  const vtkIdType pixels = static_cast<vtkIdType>(dims[0][0]) * dims[0][1];
  if (scalars[0]->GetNumberOfTuples() != pixels || scalars[1]->GetNumberOfTuples() != pixels)
  {
    return fail("The images' scalars do not match their dimensions.");
  }

  // A one-component unsigned char image of the images' size, or a failure message.
  auto check = [&](vtkImageData* image, const char* what, vtkDataArray*& array) -> std::string
  {
    array = nullptr;
    if (!image)
    {
      return std::string();
    }
    int md[3];
    image->GetDimensions(md);
    array = image->GetPointData()->GetScalars();
    if (!array || array->GetDataType() != VTK_UNSIGNED_CHAR || array->GetNumberOfComponents() != 1)
    {
      return std::string("The ") + what + " must have one component of unsigned char scalars.";
    }
    if (md[0] != dims[0][0] || md[1] != dims[0][1] || md[2] != 1 ||
      array->GetNumberOfTuples() != pixels)
    {
      return std::string("The ") + what + " is " + std::to_string(md[0]) + "x" +
        std::to_string(md[1]) + "x" + std::to_string(md[2]) + ", the images " +
        std::to_string(dims[0][0]) + "x" + std::to_string(dims[0][1]) + ".";
    }
    return std::string();
  };
  vtkDataArray* maskScalars = nullptr;
  vtkDataArray* scoredScalars = nullptr;
  std::string problem = check(this->FootprintMask, "footprint mask", maskScalars);
  if (problem.empty())
  {
    problem = check(this->ScoredPixels, "scored-pixel mask", scoredScalars);
  }
  if (!problem.empty())
  {
    return fail(problem);
  }
  auto pointer = [](vtkDataArray* array) -> const unsigned char*
  {
    auto* typed = vtkAOSDataArrayTemplate<unsigned char>::FastDownCast(array);
    return typed ? typed->GetPointer(0) : nullptr;
  };
  const unsigned char* mask = pointer(maskScalars);
  const unsigned char* scored = pointer(scoredScalars);

  std::vector<double> t, r;
  Load(scalars[0], t);
  Load(scalars[1], r);
  const int tc = scalars[0]->GetNumberOfComponents();
  const int rc = scalars[1]->GetNumberOfComponents();
  const int nc = (tc == 4 && rc == 4) ? 4 : 3;
  const bool testCanHoldGarbage = scalars[0]->GetDataType() != VTK_UNSIGNED_CHAR;
  const bool referenceCanHoldGarbage = scalars[1]->GetDataType() != VTK_UNSIGNED_CHAR;
  const double threshold = this->BackgroundThreshold;

  double sumSquares = 0.0;
  double worst = -1.0;
  vtkIdType worstPixel = -1;
  vtkIdType footprint = 0, above1 = 0, above4 = 0, garbage = 0, referenceGarbage = 0;
  for (vtkIdType p = 0; p < pixels; ++p)
  {
    const double* tv = &t[static_cast<size_t>(p * tc)];
    const double* rv = &r[static_cast<size_t>(p * rc)];
    bool testGarbage = false, referenceIsGarbage = false;
    if (testCanHoldGarbage)
    {
      for (int c = 0; c < tc; ++c)
      {
        testGarbage = testGarbage || IsGarbage(tv[c]);
      }
    }
    if (referenceCanHoldGarbage)
    {
      for (int c = 0; c < rc; ++c)
      {
        referenceIsGarbage = referenceIsGarbage || IsGarbage(rv[c]);
      }
    }
    garbage += testGarbage ? 1 : 0;
    if (scoredScalars && (scored ? scored[p] : scoredScalars->GetComponent(p, 0)) == 0)
    {
      continue; // not scored (a reference that did not trace it)
    }
    referenceGarbage += referenceIsGarbage ? 1 : 0;

    bool inside;
    if (maskScalars)
    {
      inside = (mask ? mask[p] : maskScalars->GetComponent(p, 0)) != 0;
    }
    else
    {
      inside = testGarbage || referenceIsGarbage;
      for (int c = 0; c < nc && !inside; ++c)
      {
        inside = tv[c] > threshold || rv[c] > threshold;
      }
    }
    if (!inside)
    {
      continue;
    }
    ++footprint;
    double pixelWorst = 0.0;
    for (int c = 0; c < nc; ++c)
    {
      // Non-finite values are scored as the full scale so that the statistics stay finite.
      const double e =
        (std::isfinite(tv[c]) && std::isfinite(rv[c])) ? std::abs(tv[c] - rv[c]) : 1.0;
      sumSquares += e * e;
      pixelWorst = std::max(pixelWorst, e);
    }
    if (pixelWorst > worst)
    {
      worst = pixelWorst;
      worstPixel = p;
    }
    above1 += pixelWorst > Level1 ? 1 : 0;
    above4 += pixelWorst > Level4 ? 1 : 0;
  }

  this->NumberOfComparedComponents = nc;
  this->NumberOfGarbagePixels = garbage;
  this->NumberOfReferenceGarbagePixels = referenceGarbage;
  this->NumberOfFootprintPixels = footprint;
  if (footprint > 0)
  {
    this->RMSE = std::sqrt(sumSquares / (static_cast<double>(footprint) * nc));
    this->MaximumError = worst;
    this->MaximumErrorPosition[0] = static_cast<int>(worstPixel % width);
    this->MaximumErrorPosition[1] = static_cast<int>(worstPixel / width);
    this->FractionAbove1 = static_cast<double>(above1) / footprint;
    this->FractionAbove4 = static_cast<double>(above4) / footprint;
  }
  this->PSNR = this->RMSE > 0.0 ? std::min(GetMaximumPSNR(), 20.0 * std::log10(1.0 / this->RMSE))
                                : GetMaximumPSNR();

  std::ostringstream line;
  line << std::setprecision(4) << "RMSE " << this->RMSE << " max " << this->MaximumError << " at ("
       << this->MaximumErrorPosition[0] << ", " << this->MaximumErrorPosition[1] << ") PSNR ";
  if (this->RMSE == 0.0)
  {
    line << GetMaximumPSNR() << " dB (identical)";
  }
  else
  {
    line << std::fixed << std::setprecision(2) << this->PSNR << " dB";
  }
  line << std::fixed << std::setprecision(2) << " >1/255 " << 100.0 * this->FractionAbove1
       << "% >4/255 " << 100.0 * this->FractionAbove4 << "% garbage " << garbage;
  if (referenceGarbage)
  {
    line << " (reference garbage " << referenceGarbage << ")";
  }
  line << " footprint " << footprint << " px (" << (nc == 4 ? "RGBA" : "RGB") << ")";
  this->Summary = line.str();
  return 1;
}

//------------------------------------------------------------------------------
void vtkMedVisImageMetrics::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FootprintMask: " << this->FootprintMask << "\n";
  os << indent << "ScoredPixels: " << this->ScoredPixels << "\n";
  os << indent << "BackgroundThreshold: " << this->BackgroundThreshold << "\n";
  os << indent << "RMSE: " << this->RMSE << "\n";
  os << indent << "MaximumError: " << this->MaximumError << "\n";
  os << indent << "MaximumErrorPosition: " << this->MaximumErrorPosition[0] << " "
     << this->MaximumErrorPosition[1] << "\n";
  os << indent << "PSNR: " << this->PSNR << "\n";
  os << indent << "FractionAbove1: " << this->FractionAbove1 << "\n";
  os << indent << "FractionAbove4: " << this->FractionAbove4 << "\n";
  os << indent << "NumberOfGarbagePixels: " << this->NumberOfGarbagePixels << "\n";
  os << indent << "NumberOfReferenceGarbagePixels: " << this->NumberOfReferenceGarbagePixels
     << "\n";
  os << indent << "NumberOfFootprintPixels: " << this->NumberOfFootprintPixels << "\n";
  os << indent << "NumberOfComparedComponents: " << this->NumberOfComparedComponents << "\n";
  os << indent << "Summary: " << this->Summary << "\n";
}

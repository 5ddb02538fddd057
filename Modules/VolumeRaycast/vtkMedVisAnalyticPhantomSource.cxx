#include "vtkMedVisAnalyticPhantomSource.h"

#include "Private/vtkMedVisParallelFor.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <cmath>
#include <limits>

vtkStandardNewMacro(vtkMedVisAnalyticPhantomSource);

namespace
{
const double Pi = 3.14159265358979323846;

bool SupportedType(int type)
{
  return type == VTK_FLOAT || type == VTK_DOUBLE || type == VTK_UNSIGNED_CHAR || type == VTK_SHORT;
}

// round(value * scale) clamped to T's range; NaN goes to the lowest value.
template <typename T>
T Quantize(double value, double scale)
{
  const double lo = static_cast<double>(std::numeric_limits<T>::lowest());
  const double hi = static_cast<double>(std::numeric_limits<T>::max());
  const double x = value * scale;
  if (!(x >= lo))
  {
    return std::numeric_limits<T>::lowest();
  }
  if (x >= hi)
  {
    return std::numeric_limits<T>::max();
  }
  return static_cast<T>(std::lround(x));
}
}

//------------------------------------------------------------------------------
vtkMedVisAnalyticPhantomSource::vtkMedVisAnalyticPhantomSource()
  : Phantom(MARSCHNER_LOBB)
  , Dimensions{ 41, 41, 41 }
  , PhysicalSize{ 2.0, 2.0, 2.0 }
  , Center{ 0.0, 0.0, 0.0 }
  , OutputScalarType(VTK_FLOAT)
  , ScalarScale(255.0)
  , Value(1.0)
  , RampOffset(0.5)
  , RampSlope(0.5)
  , RampAxis(0)
  , SphereRadius(0.5)
  , SphereShellWidth(0.25)
  , MarschnerLobbFrequency(6.0)
  , MarschnerLobbAlpha(0.25)
{
  this->SetNumberOfInputPorts(0);
}

//------------------------------------------------------------------------------
const char* vtkMedVisAnalyticPhantomSource::GetPhantomAsString()
{
  switch (this->Phantom)
  {
    case CONSTANT_BOX:
      return "ConstantBox";
    case LINEAR_RAMP:
      return "LinearRamp";
    case SPHERE:
      return "Sphere";
    default:
      return "MarschnerLobb";
  }
}

//------------------------------------------------------------------------------
double vtkMedVisAnalyticPhantomSource::EvaluateMarschnerLobb(
  double x, double y, double z, double frequency, double alpha)
{
  const double r = std::sqrt(x * x + y * y);
  const double rhoR = std::cos(2.0 * Pi * frequency * std::cos(Pi * r / 2.0));
  return (1.0 - std::sin(Pi * z / 2.0) + alpha * (1.0 + rhoR)) / (2.0 * (1.0 + alpha));
}

//------------------------------------------------------------------------------
double vtkMedVisAnalyticPhantomSource::EvaluateSphereProfile(
  double r, double radius, double shellWidth)
{
  if (r <= radius)
  {
    return 1.0;
  }
  if (r >= radius + shellWidth)
  {
    return 0.0;
  }
  return 0.5 * (1.0 + std::cos(Pi * (r - radius) / shellWidth));
}

//------------------------------------------------------------------------------
double vtkMedVisAnalyticPhantomSource::EvaluateAt(double x, double y, double z) const
{
  const double p[3] = { x, y, z };
  switch (this->Phantom)
  {
    case CONSTANT_BOX:
      return this->Value;
    case LINEAR_RAMP:
      return this->RampOffset + this->RampSlope * p[this->RampAxis];
    case SPHERE:
    {
      const double dx = x - this->Center[0], dy = y - this->Center[1], dz = z - this->Center[2];
      return this->Value *
        EvaluateSphereProfile(
          std::sqrt(dx * dx + dy * dy + dz * dz), this->SphereRadius, this->SphereShellWidth);
    }
    default:
    {
      double q[3];
      for (int a = 0; a < 3; ++a)
      {
        q[a] = (p[a] - this->Center[a]) / (0.5 * this->PhysicalSize[a]);
      }
      return EvaluateMarschnerLobb(
        q[0], q[1], q[2], this->MarschnerLobbFrequency, this->MarschnerLobbAlpha);
    }
  }
}

//------------------------------------------------------------------------------
double vtkMedVisAnalyticPhantomSource::EvaluateStoredAt(double x, double y, double z) const
{
  const double v = this->EvaluateAt(x, y, z);
  switch (this->OutputScalarType)
  {
    case VTK_FLOAT:
      return static_cast<double>(static_cast<float>(v));
    case VTK_UNSIGNED_CHAR:
      return Quantize<unsigned char>(v, this->ScalarScale);
    case VTK_SHORT:
      return Quantize<short>(v, this->ScalarScale);
    default:
      return v;
  }
}

//------------------------------------------------------------------------------
int vtkMedVisAnalyticPhantomSource::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  for (int a = 0; a < 3; ++a)
  {
    if (this->Dimensions[a] < 1)
    {
      vtkErrorMacro("Dimensions must be at least 1 along every axis, got "
        << this->Dimensions[0] << "x" << this->Dimensions[1] << "x" << this->Dimensions[2]);
      return 0;
    }
    if (!(this->PhysicalSize[a] > 0.0) || !std::isfinite(this->PhysicalSize[a]))
    {
      vtkErrorMacro("PhysicalSize must be positive and finite, got "
        << this->PhysicalSize[0] << " " << this->PhysicalSize[1] << " " << this->PhysicalSize[2]);
      return 0;
    }
  }
  if (!SupportedType(this->OutputScalarType))
  {
    vtkErrorMacro("OutputScalarType " << this->OutputScalarType
                                      << " is not supported; use float, double, unsigned char "
                                         "or short.");
    return 0;
  }
  if (!(this->ScalarScale > 0.0) || !std::isfinite(this->ScalarScale))
  {
    vtkErrorMacro("ScalarScale must be positive and finite, got " << this->ScalarScale);
    return 0;
  }
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  const int extent[6] = { 0, this->Dimensions[0] - 1, 0, this->Dimensions[1] - 1, 0,
    this->Dimensions[2] - 1 };
  double spacing[3], origin[3];
  for (int a = 0; a < 3; ++a)
  {
    if (this->Dimensions[a] == 1)
    {
      spacing[a] = this->PhysicalSize[a];
      origin[a] = this->Center[a];
    }
    else
    {
      spacing[a] = this->PhysicalSize[a] / (this->Dimensions[a] - 1);
      origin[a] = this->Center[a] - 0.5 * this->PhysicalSize[a];
    }
  }
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  outInfo->Set(vtkDataObject::SPACING(), spacing, 3);
  outInfo->Set(vtkDataObject::ORIGIN(), origin, 3);
  vtkDataObject::SetPointDataActiveScalarInfo(outInfo, this->OutputScalarType, 1);
  return 1;
}

//------------------------------------------------------------------------------
namespace
{
// Fills the output's extent with source->EvaluateStoredAt at every sample's world point
// (origin + index * spacing, as vtkImageData::GetPoint computes it).
template <typename T>
void Fill(const vtkMedVisAnalyticPhantomSource* source, vtkImageData* output)
{
  int extent[6];
  output->GetExtent(extent);
  double origin[3], spacing[3];
  output->GetOrigin(origin);
  output->GetSpacing(spacing);
  const vtkIdType nx = extent[1] - extent[0] + 1;
  const vtkIdType ny = extent[3] - extent[2] + 1;
  const vtkIdType nz = extent[5] - extent[4] + 1;
  T* values = static_cast<T*>(output->GetScalarPointer());
  medvis::ParallelFor(0, nz,
    [&](vtkIdType zBegin, vtkIdType zEnd)
    {
      for (vtkIdType k = zBegin; k < zEnd; ++k)
      {
        const double z = origin[2] + spacing[2] * (extent[4] + k);
        for (vtkIdType j = 0; j < ny; ++j)
        {
          const double y = origin[1] + spacing[1] * (extent[2] + j);
          T* row = values + (k * ny + j) * nx;
          for (vtkIdType i = 0; i < nx; ++i)
          {
            const double x = origin[0] + spacing[0] * (extent[0] + i);
            row[i] = static_cast<T>(source->EvaluateStoredAt(x, y, z));
          }
        }
      }
    });
}
}

//------------------------------------------------------------------------------
void vtkMedVisAnalyticPhantomSource::ExecuteDataWithInformation(
  vtkDataObject* outputObject, vtkInformation* outInfo)
{
  vtkImageData* output = this->AllocateOutputData(outputObject, outInfo);
  if (!output || !output->GetPointData()->GetScalars() ||
    output->GetScalarType() != this->OutputScalarType)
  {
    vtkErrorMacro("Could not allocate the phantom's output.");
    return;
  }
  output->GetPointData()->GetScalars()->SetName(this->GetPhantomAsString());
  switch (this->OutputScalarType)
  {
    case VTK_FLOAT:
      Fill<float>(this, output);
      break;
    case VTK_DOUBLE:
      Fill<double>(this, output);
      break;
    case VTK_UNSIGNED_CHAR:
      Fill<unsigned char>(this, output);
      break;
    case VTK_SHORT:
      Fill<short>(this, output);
      break;
    default:
      vtkErrorMacro("OutputScalarType " << this->OutputScalarType << " is not supported.");
  }
}

//------------------------------------------------------------------------------
void vtkMedVisAnalyticPhantomSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Phantom: " << this->GetPhantomAsString() << "\n";
  os << indent << "Dimensions: " << this->Dimensions[0] << " " << this->Dimensions[1] << " "
     << this->Dimensions[2] << "\n";
  os << indent << "PhysicalSize: " << this->PhysicalSize[0] << " " << this->PhysicalSize[1] << " "
     << this->PhysicalSize[2] << "\n";
  os << indent << "Center: " << this->Center[0] << " " << this->Center[1] << " " << this->Center[2]
     << "\n";
  os << indent << "OutputScalarType: " << vtkImageScalarTypeNameMacro(this->OutputScalarType)
     << "\n";
  os << indent << "ScalarScale: " << this->ScalarScale << "\n";
  os << indent << "Value: " << this->Value << "\n";
  os << indent << "RampOffset: " << this->RampOffset << "\n";
  os << indent << "RampSlope: " << this->RampSlope << "\n";
  os << indent << "RampAxis: " << this->RampAxis << "\n";
  os << indent << "SphereRadius: " << this->SphereRadius << "\n";
  os << indent << "SphereShellWidth: " << this->SphereShellWidth << "\n";
  os << indent << "MarschnerLobbFrequency: " << this->MarschnerLobbFrequency << "\n";
  os << indent << "MarschnerLobbAlpha: " << this->MarschnerLobbAlpha << "\n";
}

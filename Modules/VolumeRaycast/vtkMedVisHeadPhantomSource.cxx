#include "vtkMedVisHeadPhantomSource.h"

#include "Private/vtkMedVisParallelFor.h"
#include "vtkColorTransferFunction.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkShortArray.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <cmath>
#include <vector>

vtkStandardNewMacro(vtkMedVisHeadPhantomSource);

namespace
{
// One ellipsoid of the phantom: semi-axes, centre (normalised frame), rotation about z in
// degrees, and the HU value it adds to everything inside it (the Shepp-Logan model is additive).
struct Ellipsoid
{
  double A, B, C;
  double X0, Y0, Z0;
  double PhiDeg;
  double AddHU;
};

// Shapes from the 3D Shepp-Logan phantom of Kak & Slaney, plus a scalp layer; CT values are ours.
const Ellipsoid Ellipsoids[] = {
  { 0.7200, 0.9500, 0.8400, 0.00, 0.0000, 0.00, 0.0, 1040.0 },  // scalp: -1000 -> 40 HU
  { 0.6900, 0.9200, 0.8100, 0.00, 0.0000, 0.00, 0.0, 960.0 },   // skull: 40 -> 1000 HU
  { 0.6624, 0.8740, 0.7800, 0.00, -0.0184, 0.00, 0.0, -960.0 }, // brain: 1000 -> 40 HU
  { 0.1100, 0.3100, 0.2200, 0.22, 0.0000, 0.00, -18.0, -35.0 }, // right ventricle: 5 HU
  { 0.1600, 0.4100, 0.2800, -0.22, 0.0000, 0.00, 18.0, -35.0 }, // left ventricle: 5 HU
  { 0.2100, 0.2500, 0.4100, 0.00, 0.3500, -0.15, 0.0, 30.0 },   // lesion: 70 HU
  { 0.0460, 0.0460, 0.0500, 0.00, 0.1000, 0.25, 0.0, 20.0 },    // small lesion: 60 HU
  { 0.0460, 0.0460, 0.0500, 0.00, -0.1000, 0.25, 0.0, 20.0 },   // small lesion: 60 HU
  { 0.0460, 0.0230, 0.0500, -0.08, -0.6050, 0.00, 0.0, 600.0 }, // calcification: 640 HU
  { 0.0230, 0.0230, 0.0200, 0.00, -0.6060, 0.00, 0.0, 600.0 },  // calcification: 640 HU
  { 0.0230, 0.0460, 0.0200, 0.06, -0.6050, 0.00, 0.0, 600.0 },  // calcification: 640 HU
};
const double AirHU = -1000.0;
}

//------------------------------------------------------------------------------
vtkMedVisHeadPhantomSource::vtkMedVisHeadPhantomSource()
  : Dimensions{ 128, 128, 128 }
  , PhysicalSize(200.0)
  , Center{ 0.0, 0.0, 0.0 }
  , Supersampling(2)
{
  this->SetNumberOfInputPorts(0);
}

//------------------------------------------------------------------------------
namespace
{
// The ellipsoids prepared for fast point tests: rotation terms and reciprocal semi-axes computed
// once, and a bounding box that rejects most points before any arithmetic.
struct PreparedEllipsoid
{
  double Cos, Sin, InvA, InvB, InvC, X0, Y0, Z0, AddHU;
  double Lo[3], Hi[3];
};

const std::vector<PreparedEllipsoid>& Prepared()
{
  static const std::vector<PreparedEllipsoid> prepared = []()
  {
    std::vector<PreparedEllipsoid> out;
    for (const Ellipsoid& e : Ellipsoids)
    {
      const double phi = e.PhiDeg * (3.14159265358979323846 / 180.0);
      PreparedEllipsoid p;
      p.Cos = std::cos(phi);
      p.Sin = std::sin(phi);
      p.InvA = 1.0 / e.A;
      p.InvB = 1.0 / e.B;
      p.InvC = 1.0 / e.C;
      p.X0 = e.X0;
      p.Y0 = e.Y0;
      p.Z0 = e.Z0;
      p.AddHU = e.AddHU;
      // Half-extents of the rotated ellipse in x and y.
      const double hx = std::sqrt(e.A * e.A * p.Cos * p.Cos + e.B * e.B * p.Sin * p.Sin);
      const double hy = std::sqrt(e.A * e.A * p.Sin * p.Sin + e.B * e.B * p.Cos * p.Cos);
      p.Lo[0] = e.X0 - hx;
      p.Hi[0] = e.X0 + hx;
      p.Lo[1] = e.Y0 - hy;
      p.Hi[1] = e.Y0 + hy;
      p.Lo[2] = e.Z0 - e.C;
      p.Hi[2] = e.Z0 + e.C;
      out.push_back(p);
    }
    return out;
  }();
  return prepared;
}
}

double vtkMedVisHeadPhantomSource::EvaluateNormalized(double x, double y, double z)
{
  double hu = AirHU;
  for (const PreparedEllipsoid& e : Prepared())
  {
    if (x < e.Lo[0] || x > e.Hi[0] || y < e.Lo[1] || y > e.Hi[1] || z < e.Lo[2] || z > e.Hi[2])
    {
      continue;
    }
    const double dx = x - e.X0, dy = y - e.Y0, dz = z - e.Z0;
    // The point in the ellipsoid's own (rotated, unit-sphere) frame.
    const double u = (e.Cos * dx + e.Sin * dy) * e.InvA;
    const double v = (-e.Sin * dx + e.Cos * dy) * e.InvB;
    const double w = dz * e.InvC;
    if (u * u + v * v + w * w <= 1.0)
    {
      hu += e.AddHU;
    }
  }
  return hu;
}

//------------------------------------------------------------------------------
void vtkMedVisHeadPhantomSource::ApplyCTProperty(vtkVolumeProperty* property)
{
  if (!property)
  {
    return;
  }
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(-1000.0, 0.0, 0.0, 0.0);
  color->AddRGBPoint(-200.0, 0.55, 0.25, 0.15);
  color->AddRGBPoint(40.0, 0.88, 0.60, 0.50);
  color->AddRGBPoint(80.0, 0.95, 0.35, 0.30);
  color->AddRGBPoint(400.0, 1.0, 0.90, 0.75);
  color->AddRGBPoint(1000.0, 1.0, 1.0, 0.95);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(-1000.0, 0.0);
  opacity->AddPoint(-100.0, 0.0);
  opacity->AddPoint(40.0, 0.006);
  opacity->AddPoint(55.0, 0.006);
  opacity->AddPoint(65.0, 0.15); // lesions (60-70 HU)
  opacity->AddPoint(75.0, 0.006);
  opacity->AddPoint(100.0, 0.0);
  opacity->AddPoint(400.0, 0.02);
  opacity->AddPoint(1000.0, 0.15);
  property->SetColor(color);
  property->SetScalarOpacity(opacity);
  property->SetInterpolationTypeToLinear();
  property->SetScalarOpacityUnitDistance(2.0);
}

//------------------------------------------------------------------------------
int vtkMedVisHeadPhantomSource::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  for (int i = 0; i < 3; ++i)
  {
    if (this->Dimensions[i] < 2)
    {
      vtkErrorMacro("Dimensions must be at least 2 along every axis, got "
        << this->Dimensions[0] << "x" << this->Dimensions[1] << "x" << this->Dimensions[2]);
      return 0;
    }
  }
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  const int extent[6] = { 0, this->Dimensions[0] - 1, 0, this->Dimensions[1] - 1, 0,
    this->Dimensions[2] - 1 };
  double spacing[3], origin[3];
  for (int i = 0; i < 3; ++i)
  {
    spacing[i] = this->PhysicalSize / (this->Dimensions[i] - 1);
    origin[i] = this->Center[i] - 0.5 * this->PhysicalSize;
  }
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  outInfo->Set(vtkDataObject::SPACING(), spacing, 3);
  outInfo->Set(vtkDataObject::ORIGIN(), origin, 3);
  vtkDataObject::SetPointDataActiveScalarInfo(outInfo, VTK_SHORT, 1);
  return 1;
}

//------------------------------------------------------------------------------
void vtkMedVisHeadPhantomSource::ExecuteDataWithInformation(
  vtkDataObject* outputObject, vtkInformation* outInfo)
{
  vtkImageData* output = this->AllocateOutputData(outputObject, outInfo);
  if (!output || !output->GetPointData()->GetScalars())
  {
    vtkErrorMacro("Could not allocate the phantom's output.");
    return;
  }
  output->GetPointData()->GetScalars()->SetName("HU");
  short* values = static_cast<short*>(output->GetScalarPointer());
  int extent[6];
  output->GetExtent(extent);
  const int nx = extent[1] - extent[0] + 1;
  const int ny = extent[3] - extent[2] + 1;
  const int nz = extent[5] - extent[4] + 1;
  const int n = this->Supersampling;
  // Normalised coordinate of index i along an axis with `dim` samples: [-1, 1] end to end.
  const int dims[3] = { this->Dimensions[0], this->Dimensions[1], this->Dimensions[2] };
  auto normalized = [&dims](int axis, double index)
  { return -1.0 + 2.0 * index / (dims[axis] - 1); };

  medvis::ParallelFor(0, nz,
    [&](vtkIdType zBegin, vtkIdType zEnd)
    {
      for (vtkIdType k = zBegin; k < zEnd; ++k)
      {
        for (int j = 0; j < ny; ++j)
        {
          short* row = values + (k * ny + j) * static_cast<vtkIdType>(nx);
          for (int i = 0; i < nx; ++i)
          {
            double sum = 0.0;
            for (int sk = 0; sk < n; ++sk)
            {
              for (int sj = 0; sj < n; ++sj)
              {
                for (int si = 0; si < n; ++si)
                {
                  // Sub-samples spread evenly over the voxel's cell around its centre.
                  const double oi = (si + 0.5) / n - 0.5;
                  const double oj = (sj + 0.5) / n - 0.5;
                  const double ok = (sk + 0.5) / n - 0.5;
                  sum += EvaluateNormalized(normalized(0, extent[0] + i + oi),
                    normalized(1, extent[2] + j + oj), normalized(2, extent[4] + k + ok));
                }
              }
            }
            row[i] = static_cast<short>(std::lround(sum / (n * n * n)));
          }
        }
      }
    });
}

//------------------------------------------------------------------------------
void vtkMedVisHeadPhantomSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Dimensions: " << this->Dimensions[0] << " " << this->Dimensions[1] << " "
     << this->Dimensions[2] << "\n";
  os << indent << "PhysicalSize: " << this->PhysicalSize << "\n";
  os << indent << "Center: " << this->Center[0] << " " << this->Center[1] << " " << this->Center[2]
     << "\n";
  os << indent << "Supersampling: " << this->Supersampling << "\n";
}

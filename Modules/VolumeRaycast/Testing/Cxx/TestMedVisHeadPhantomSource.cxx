// Unit tests of vtkMedVisHeadPhantomSource: output type and geometry as documented, known
// Hounsfield values (air, brain, skull, ventricles, lesion, calcification), agreement with
// EvaluateNormalized, partial volume with supersampling, bad dimensions, and speed.
#include "MedVisTestHelpers.h"

#include "vtkDataArray.h"
#include "vtkExecutive.h"
#include "vtkImageData.h"
#include "vtkMatrix3x3.h"
#include "vtkMedVisHeadPhantomSource.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkSMPTools.h"
#include "vtkType.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <string>

namespace
{
int& Failures = medvistest::Failures();
int& Checks = medvistest::Checks();
#define PHANTOM_CHECK(cond, what) MEDVIS_CHECK_MSG(cond, what)

bool Near(double a, double b, double tol)
{
  return std::abs(a - b) <= tol;
}

// HU of sample (i, j, k) (extent starts at 0).
int Value(vtkImageData* image, int i, int j, int k)
{
  return static_cast<int>(*static_cast<short*>(image->GetScalarPointer(i, j, k)));
}

// Normalised coordinate of sample i of `dim`, as documented: [-1, 1] end to end.
double Normalized(int i, int dim)
{
  return -1.0 + 2.0 * i / (dim - 1);
}

void CheckGeometry(const char* label, vtkMedVisHeadPhantomSource* source, vtkImageData* image)
{
  int dims[3];
  source->GetDimensions(dims);
  const double size = source->GetPhysicalSize();
  double center[3];
  source->GetCenter(center);

  PHANTOM_CHECK(image->GetScalarType() == VTK_SHORT,
    label << ": scalar type " << image->GetScalarTypeAsString() << ", expected short");
  PHANTOM_CHECK(image->GetNumberOfScalarComponents() == 1,
    label << ": " << image->GetNumberOfScalarComponents() << " components");
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  PHANTOM_CHECK(scalars && scalars->GetDataType() == VTK_SHORT,
    label << ": point scalars missing or not a short array");
  PHANTOM_CHECK(
    scalars && scalars->GetNumberOfTuples() == static_cast<vtkIdType>(dims[0]) * dims[1] * dims[2],
    label << ": " << (scalars ? scalars->GetNumberOfTuples() : -1) << " scalar tuples");

  int outDims[3], extent[6];
  image->GetDimensions(outDims);
  image->GetExtent(extent);
  double spacing[3], origin[3], bounds[6];
  image->GetSpacing(spacing);
  image->GetOrigin(origin);
  image->GetBounds(bounds);
  for (int a = 0; a < 3; ++a)
  {
    PHANTOM_CHECK(outDims[a] == dims[a],
      label << ": output dimension " << a << " is " << outDims[a] << ", expected " << dims[a]);
    PHANTOM_CHECK(extent[2 * a] == 0 && extent[2 * a + 1] == dims[a] - 1,
      label << ": extent axis " << a << " is " << extent[2 * a] << ".." << extent[2 * a + 1]);
    const double expectSpacing = size / (dims[a] - 1);
    PHANTOM_CHECK(Near(spacing[a], expectSpacing, 1e-12 * expectSpacing),
      label << ": spacing " << a << " is " << spacing[a] << ", expected " << expectSpacing);
    const double expectOrigin = center[a] - 0.5 * size;
    PHANTOM_CHECK(Near(origin[a], expectOrigin, 1e-12 * std::max(1.0, std::abs(expectOrigin))),
      label << ": origin " << a << " is " << origin[a] << ", expected " << expectOrigin);
    // The head's cube is PhysicalSize mm centred on Center, end sample to end sample.
    PHANTOM_CHECK(Near(bounds[2 * a], center[a] - 0.5 * size, 1e-9 * size) &&
        Near(bounds[2 * a + 1], center[a] + 0.5 * size, 1e-9 * size),
      label << ": bounds axis " << a << " are " << bounds[2 * a] << ".." << bounds[2 * a + 1]);
  }
  // No rotated direction matrix.
  const double* dir = image->GetDirectionMatrix()->GetData();
  PHANTOM_CHECK(dir[0] == 1 && dir[4] == 1 && dir[8] == 1 && dir[1] == 0 && dir[2] == 0 &&
      dir[3] == 0 && dir[5] == 0 && dir[6] == 0 && dir[7] == 0,
    label << ": direction matrix is not the identity");
}

// Every sample within the documented HU range; returns min and max.
void CheckRange(const char* label, vtkImageData* image)
{
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  if (!scalars)
  {
    PHANTOM_CHECK(scalars, label << ": no scalars");
    return;
  }
  const short* v = static_cast<const short*>(scalars->GetVoidPointer(0));
  short lo = v[0], hi = v[0];
  for (vtkIdType i = 0; i < scalars->GetNumberOfTuples(); ++i)
  {
    lo = std::min(lo, v[i]);
    hi = std::max(hi, v[i]);
  }
  std::cout << label << ": HU range [" << lo << ", " << hi << "]\n";
  PHANTOM_CHECK(lo >= -1000 && hi <= 1640,
    label << ": HU range [" << lo << ", " << hi << "] not within [-1000, 1640]");
  PHANTOM_CHECK(lo == -1000, label << ": no air at all (min " << lo << ")");
  PHANTOM_CHECK(hi >= 1000, label << ": no bone at all (max " << hi << ")");
}

//------------------------------------------------------------------------------
void TestDefaults()
{
  vtkNew<vtkMedVisHeadPhantomSource> source;
  int dims[3];
  source->GetDimensions(dims);
  double center[3];
  source->GetCenter(center);
  PHANTOM_CHECK(dims[0] == 128 && dims[1] == 128 && dims[2] == 128,
    "default Dimensions " << dims[0] << "x" << dims[1] << "x" << dims[2]);
  PHANTOM_CHECK(
    source->GetPhysicalSize() == 200.0, "default PhysicalSize " << source->GetPhysicalSize());
  PHANTOM_CHECK(center[0] == 0.0 && center[1] == 0.0 && center[2] == 0.0,
    "default Center " << center[0] << " " << center[1] << " " << center[2]);
  PHANTOM_CHECK(
    source->GetSupersampling() == 2, "default Supersampling " << source->GetSupersampling());
  // Clamps as documented.
  source->SetSupersampling(0);
  PHANTOM_CHECK(source->GetSupersampling() == 1, "Supersampling 0 not clamped to 1");
  source->SetSupersampling(20);
  PHANTOM_CHECK(source->GetSupersampling() == 8, "Supersampling 20 not clamped to 8");
}

//------------------------------------------------------------------------------
void TestKnownValues()
{
  // 129 samples: the centre and the normalised coordinates k/64 - 1 are sample points.
  vtkNew<vtkMedVisHeadPhantomSource> source;
  vtkNew<medvistest::ErrorObserver> errors;
  errors->Watch(source);
  errors->Watch(source->GetExecutive());
  source->SetDimensions(129, 129, 129);
  source->SetSupersampling(1);
  source->Update();
  PHANTOM_CHECK(errors->Errors == 0 && errors->Warnings == 0,
    "129^3 run reported " << errors->Errors << " errors, " << errors->Warnings
                          << " warnings: " << errors->LastError << errors->LastWarning);
  vtkImageData* image = source->GetOutput();
  CheckGeometry("129^3 default geometry", source, image);
  CheckRange("129^3 Supersampling 1", image);

  // Air in all eight corners.
  for (int corner = 0; corner < 8; ++corner)
  {
    const int i = (corner & 1) ? 128 : 0, j = (corner & 2) ? 128 : 0, k = (corner & 4) ? 128 : 0;
    PHANTOM_CHECK(Value(image, i, j, k) == -1000,
      "corner (" << i << "," << j << "," << k << ") is " << Value(image, i, j, k)
                 << " HU, expected air -1000");
  }
  struct Expect
  {
    const char* What;
    int I, J, K;
    int HU;
  };
  // Normalised coordinate of index n is n/64 - 1. Each point lies well inside its region:
  const Expect expectations[] = {
    { "centre (brain)", 64, 64, 64, 40 },           // (0, 0, 0)
    { "skull, anterior", 64, 121, 64, 1000 },       // y = 0.890625 in (0.8556, 0.92)
    { "skull, lateral", 107, 64, 64, 1000 },        // x = 0.671875 in (0.6623, 0.69)
    { "skull, top", 64, 64, 115, 1000 },            // z = 0.796875 in (0.7798, 0.81)
    { "scalp, lateral", 110, 64, 64, 40 },          // x = 0.71875 in (0.69, 0.72)
    { "air beside the head", 112, 64, 64, -1000 },  // x = 0.75 > 0.72
    { "right ventricle", 78, 64, 64, 5 },           // x = 0.21875, centre 0.22
    { "left ventricle", 50, 64, 64, 5 },            // x = -0.21875, centre -0.22
    { "lesion", 64, 86, 54, 70 },                   // (0, 0.34375, -0.15625)
    { "small lesion", 64, 70, 80, 60 },             // (0, 0.09375, 0.25)
    { "calcification", 59, 25, 64, 640 },           // (-0.078125, -0.609375, 0)
    { "brain between ventricles", 64, 64, 70, 40 }, // (0, 0, 0.09375)
  };
  for (const Expect& e : expectations)
  {
    const int got = Value(image, e.I, e.J, e.K);
    PHANTOM_CHECK(got == e.HU,
      e.What << " at sample (" << e.I << "," << e.J << "," << e.K << ") = normalised ("
             << Normalized(e.I, 129) << ", " << Normalized(e.J, 129) << ", " << Normalized(e.K, 129)
             << ") is " << got << " HU, expected " << e.HU);
    const double evaluated = vtkMedVisHeadPhantomSource::EvaluateNormalized(
      Normalized(e.I, 129), Normalized(e.J, 129), Normalized(e.K, 129));
    PHANTOM_CHECK(evaluated == e.HU,
      e.What << ": EvaluateNormalized gives " << evaluated << ", expected " << e.HU);
  }
  // The world centre (Center) is the sample nearest (0, 0, 0) mm.
  double p[3];
  int centreIjk[3] = { 64, 64, 64 };
  image->GetPoint(image->ComputePointId(centreIjk), p);
  PHANTOM_CHECK(Near(p[0], 0.0, 1e-9) && Near(p[1], 0.0, 1e-9) && Near(p[2], 0.0, 1e-9),
    "sample (64,64,64) is at " << p[0] << " " << p[1] << " " << p[2] << " mm, expected 0 0 0");

  // With Supersampling 1 every sample is a point sample: a line through the scalp shows no
  // value other than the tissue classes (no partial volume).
  for (int i = 0; i < 129; ++i)
  {
    const int v = Value(image, i, 64, 64);
    PHANTOM_CHECK(v == -1000 || v == 40 || v == 1000 || v == 5,
      "Supersampling 1: sample (" << i << ",64,64) has partial-volume value " << v);
  }
}

//------------------------------------------------------------------------------
void TestAgreesWithEvaluate()
{
  // Anisotropic dimensions, a moved centre and another size: every sample at Supersampling 1
  // is EvaluateNormalized of its normalised coordinate.
  vtkNew<vtkMedVisHeadPhantomSource> source;
  source->SetDimensions(33, 41, 29);
  source->SetPhysicalSize(150.0);
  source->SetCenter(10.0, -20.0, 30.0);
  source->SetSupersampling(1);
  source->Update();
  vtkImageData* image = source->GetOutput();
  CheckGeometry("33x41x29 moved", source, image);
  CheckRange("33x41x29 Supersampling 1", image);
  int bad = 0, badWorld = 0;
  const int dims[3] = { 33, 41, 29 };
  for (int k = 0; k < dims[2]; ++k)
  {
    for (int j = 0; j < dims[1]; ++j)
    {
      for (int i = 0; i < dims[0]; ++i)
      {
        const double x = Normalized(i, dims[0]), y = Normalized(j, dims[1]),
                     z = Normalized(k, dims[2]);
        const long expected = std::lround(vtkMedVisHeadPhantomSource::EvaluateNormalized(x, y, z));
        const int got = Value(image, i, j, k);
        if (got != expected && bad++ < 5)
        {
          PHANTOM_CHECK(got == expected,
            "sample (" << i << "," << j << "," << k << ") is " << got << " HU, EvaluateNormalized("
                       << x << ", " << y << ", " << z << ") gives " << expected);
        }
        // The sample's world position maps to the same normalised point:
        // (world - Center) / (PhysicalSize / 2).
        int ijk[3] = { i, j, k };
        double w[3];
        image->GetPoint(image->ComputePointId(ijk), w);
        const double n[3] = { (w[0] - 10.0) / 75.0, (w[1] + 20.0) / 75.0, (w[2] - 30.0) / 75.0 };
        if (!(Near(n[0], x, 1e-12) && Near(n[1], y, 1e-12) && Near(n[2], z, 1e-12)) &&
          badWorld++ < 5)
        {
          PHANTOM_CHECK(false,
            "sample (" << i << "," << j << "," << k << ") at world " << w[0] << " " << w[1] << " "
                       << w[2] << " is normalised " << n[0] << " " << n[1] << " " << n[2]
                       << ", expected " << x << " " << y << " " << z);
        }
      }
    }
  }
  PHANTOM_CHECK(bad == 0, bad << " samples differ from EvaluateNormalized");
  PHANTOM_CHECK(badWorld == 0, badWorld << " samples sit at the wrong world point");
}

//------------------------------------------------------------------------------
void TestPartialVolume()
{
  vtkNew<vtkMedVisHeadPhantomSource> source;
  source->SetDimensions(129, 129, 129);
  source->SetSupersampling(2);
  source->Update();
  vtkImageData* image = source->GetOutput();
  CheckGeometry("129^3 Supersampling 2", source, image);
  CheckRange("129^3 Supersampling 2", image);

  // Voxel (110, 64, 64) is centred at x = 0.71875, 0.0078 inside the scalp's surface x = 0.72;
  // its 2x2x2 sub-samples sit at x = 0.71484 (scalp, 40 HU) and x = 0.72266 (air): the mean
  // is (4 * 40 - 4 * 1000) / 8 = -480 HU.
  const int boundary = Value(image, 110, 64, 64);
  PHANTOM_CHECK(boundary > -1000 && boundary < 40,
    "Supersampling 2: boundary voxel (110,64,64) is " << boundary
                                                      << " HU, expected a partial volume value");
  PHANTOM_CHECK(boundary == -480,
    "Supersampling 2: boundary voxel (110,64,64) is " << boundary << " HU, expected -480");
  // Away from boundaries the values are the tissue classes.
  PHANTOM_CHECK(Value(image, 64, 64, 64) == 40,
    "Supersampling 2: centre is " << Value(image, 64, 64, 64) << " HU, expected 40");
  PHANTOM_CHECK(Value(image, 0, 0, 0) == -1000,
    "Supersampling 2: corner is " << Value(image, 0, 0, 0) << " HU, expected -1000");
  PHANTOM_CHECK(Value(image, 64, 121, 64) == 1000,
    "Supersampling 2: anterior skull is " << Value(image, 64, 121, 64) << " HU, expected 1000");
  // Along the whole lateral line, some voxel other than the checked one is intermediate too
  // (the other side of the head, and the skull's edges).
  int intermediate = 0;
  for (int i = 0; i < 129; ++i)
  {
    const int v = Value(image, i, 64, 64);
    if (v != -1000 && v != 40 && v != 1000 && v != 5)
    {
      ++intermediate;
    }
  }
  std::cout << "Supersampling 2: " << intermediate << " partial-volume voxels on the line y=z=0\n";
  PHANTOM_CHECK(intermediate >= 2,
    "Supersampling 2: only " << intermediate << " partial-volume voxels on a line");
}

//------------------------------------------------------------------------------
void TestBadDimensions()
{
  const int bad[][3] = { { 1, 64, 64 }, { 64, 0, 64 }, { 64, 64, -3 } };
  for (const auto& d : bad)
  {
    vtkNew<vtkMedVisHeadPhantomSource> source;
    vtkNew<medvistest::ErrorObserver> errors;
    errors->Watch(source);
    // The executive reports the failed request too; keep it off the console as well.
    vtkNew<medvistest::ErrorObserver> executiveErrors;
    executiveErrors->Watch(source->GetExecutive());
    source->SetDimensions(d[0], d[1], d[2]);
    source->Update();
    PHANTOM_CHECK(errors->Errors >= 1,
      "Dimensions " << d[0] << "x" << d[1] << "x" << d[2] << " gave no error on the source");
    PHANTOM_CHECK(errors->LastError.find("Dimensions") != std::string::npos,
      "Dimensions " << d[0] << "x" << d[1] << "x" << d[2] << ": unexpected error text '"
                    << errors->LastError << "'");
    vtkImageData* out = source->GetOutput();
    PHANTOM_CHECK(out != nullptr, "no output object after bad Dimensions");
    if (out)
    {
      std::cout << "Dimensions " << d[0] << "x" << d[1] << "x" << d[2] << ": " << errors->Errors
                << " source error(s), " << executiveErrors->Errors << " executive error(s), "
                << out->GetNumberOfPoints() << " output points\n";
      PHANTOM_CHECK(out->GetNumberOfPoints() == 0 || out->GetPointData()->GetScalars() == nullptr,
        "bad Dimensions still produced " << out->GetNumberOfPoints() << " points of data");
    }
    // The same source works again once the dimensions are valid.
    errors->Reset();
    executiveErrors->Reset();
    source->SetDimensions(8, 8, 8);
    source->SetSupersampling(1);
    source->Update();
    PHANTOM_CHECK(errors->Errors == 0 && executiveErrors->Errors == 0,
      "valid Dimensions after bad ones still report errors: " << errors->LastError
                                                              << executiveErrors->LastError);
    PHANTOM_CHECK(source->GetOutput()->GetNumberOfPoints() == 512,
      "valid Dimensions after bad ones give " << source->GetOutput()->GetNumberOfPoints()
                                              << " points, expected 512");
  }
}

//------------------------------------------------------------------------------
void TestSpeed()
{
  vtkNew<vtkMedVisHeadPhantomSource> source;
  source->SetDimensions(128, 128, 128);
  source->SetSupersampling(2);
  const auto start = std::chrono::steady_clock::now();
  source->Update();
  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << "128^3 at Supersampling 2: " << seconds << " s (vtkSMPTools backend "
            << vtkSMPTools::GetBackend() << ", " << vtkSMPTools::GetEstimatedNumberOfThreads()
            << " threads)\n";
  PHANTOM_CHECK(seconds < 10.0, "128^3 at Supersampling 2 took " << seconds << " s (limit 10 s)");
  CheckGeometry("128^3 Supersampling 2", source, source->GetOutput());
  CheckRange("128^3 Supersampling 2", source->GetOutput());
}
}

int TestMedVisHeadPhantomSource(int, char*[])
{
  TestDefaults();
  TestKnownValues();
  TestAgreesWithEvaluate();
  TestPartialVolume();
  TestBadDimensions();
  TestSpeed();
  std::cout << "TestMedVisHeadPhantomSource: " << Checks << " checks, " << Failures << " failed\n";
  return Failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}

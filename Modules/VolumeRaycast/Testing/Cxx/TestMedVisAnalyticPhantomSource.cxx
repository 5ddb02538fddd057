// Unit tests of vtkMedVisAnalyticPhantomSource: defaults and geometry as documented, every
// phantom's samples equal to its analytic function (EvaluateAt, and formulas written out again
// here) at the grid points, the Marschner-Lobb signal at 41^3 over [-1, 1]^3 within [0, 1],
// an exactly linear ramp, quantised unsigned char / short variants, bad parameters, and speed.
#include "MedVisTestHelpers.h"

#include "vtkDataArray.h"
#include "vtkExecutive.h"
#include "vtkImageData.h"
#include "vtkMatrix3x3.h"
#include "vtkMedVisAnalyticPhantomSource.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkSMPTools.h"
#include "vtkType.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <iostream>
#include <sstream>
#include <string>

namespace
{
int& Failures = medvistest::Failures();
int& Checks = medvistest::Checks();
#define PHANTOM_CHECK(cond, what) MEDVIS_CHECK_MSG(cond, what)

const double Pi = 3.14159265358979323846;

bool Near(double a, double b, double tol)
{
  return std::abs(a - b) <= tol;
}

double Sample(vtkImageData* image, vtkIdType id)
{
  return image->GetPointData()->GetScalars()->GetComponent(id, 0);
}

// The paper's formula, written out again (Marschner & Lobb 1994, eq. for rho), on [-1, 1]^3.
double MarschnerLobb(double x, double y, double z)
{
  const double fM = 6.0, alpha = 0.25;
  const double r = std::sqrt(x * x + y * y);
  const double rhoR = std::cos(2.0 * Pi * fM * std::cos(Pi * r / 2.0));
  return (1.0 - std::sin(Pi * z / 2.0) + alpha * (1.0 + rhoR)) / (2.0 * (1.0 + alpha));
}

// Runs the source with error observers on it and its executive; returns the errors seen.
int Run(vtkMedVisAnalyticPhantomSource* source, std::string* lastError = nullptr)
{
  vtkNew<medvistest::ErrorObserver> errors;
  vtkNew<medvistest::ErrorObserver> executiveErrors;
  errors->Watch(source);
  executiveErrors->Watch(source->GetExecutive());
  source->Update();
  source->RemoveObservers(vtkCommand::ErrorEvent);
  source->RemoveObservers(vtkCommand::WarningEvent);
  source->GetExecutive()->RemoveObservers(vtkCommand::ErrorEvent);
  source->GetExecutive()->RemoveObservers(vtkCommand::WarningEvent);
  if (lastError)
  {
    *lastError = errors->LastError;
  }
  return errors->Errors + errors->Warnings;
}

// Geometry as documented: origin = Center - Size/2, spacing = Size/(n-1), bounds end to end.
void CheckGeometry(const char* label, vtkMedVisAnalyticPhantomSource* source, vtkImageData* image)
{
  int dims[3], got[3];
  double size[3], center[3], origin[3], spacing[3], bounds[6];
  source->GetDimensions(dims);
  source->GetPhysicalSize(size);
  source->GetCenter(center);
  image->GetDimensions(got);
  image->GetOrigin(origin);
  image->GetSpacing(spacing);
  image->GetBounds(bounds);
  PHANTOM_CHECK(image->GetScalarType() == source->GetOutputScalarType() &&
      image->GetNumberOfScalarComponents() == 1,
    label << ": scalars " << image->GetScalarTypeAsString() << " x "
          << image->GetNumberOfScalarComponents());
  PHANTOM_CHECK(image->GetPointData()->GetScalars() &&
      std::string(image->GetPointData()->GetScalars()->GetName()) == source->GetPhantomAsString(),
    label << ": scalars not named after the phantom");
  for (int a = 0; a < 3; ++a)
  {
    PHANTOM_CHECK(got[a] == dims[a], label << ": dimension " << a << " is " << got[a]);
    if (dims[a] == 1)
    {
      PHANTOM_CHECK(origin[a] == center[a] && spacing[a] == size[a],
        label << ": single-sample axis " << a << ": origin " << origin[a] << ", spacing "
              << spacing[a]);
      continue;
    }
    const double tol = 1e-12 * std::max(1.0, std::abs(center[a]) + size[a]);
    PHANTOM_CHECK(Near(spacing[a], size[a] / (dims[a] - 1), tol),
      label << ": spacing " << a << " is " << spacing[a]);
    PHANTOM_CHECK(Near(bounds[2 * a], center[a] - 0.5 * size[a], tol) &&
        Near(bounds[2 * a + 1], center[a] + 0.5 * size[a], tol),
      label << ": bounds " << a << " are " << bounds[2 * a] << ".." << bounds[2 * a + 1]
            << ", expected " << center[a] - 0.5 * size[a] << ".." << center[a] + 0.5 * size[a]);
  }
  const double* dir = image->GetDirectionMatrix()->GetData();
  PHANTOM_CHECK(dir[0] == 1 && dir[4] == 1 && dir[8] == 1 && dir[1] == 0 && dir[2] == 0 &&
      dir[3] == 0 && dir[5] == 0 && dir[6] == 0 && dir[7] == 0,
    label << ": direction matrix is not the identity");
}

// Every sample equals EvaluateStoredAt of its world point (bit for bit), is within the output
// type's rounding of EvaluateAt, and within `tol` of `exact` (an independent formula).
void CheckSamples(const char* label, vtkMedVisAnalyticPhantomSource* source, vtkImageData* image,
  const std::function<double(const double*)>& exact, double tol)
{
  int bad = 0, badExact = 0, badFormula = 0;
  double worstFormula = 0.0;
  const int type = source->GetOutputScalarType();
  for (vtkIdType id = 0; id < image->GetNumberOfPoints(); ++id)
  {
    double p[3];
    image->GetPoint(id, p);
    const double v = Sample(image, id);
    const double stored = source->EvaluateStoredAt(p);
    const double value = source->EvaluateAt(p);
    if (v != stored && bad++ < 3)
    {
      PHANTOM_CHECK(v == stored,
        label << ": sample " << id << " at " << p[0] << " " << p[1] << " " << p[2] << " is " << v
              << ", EvaluateStoredAt gives " << stored);
    }
    // The value stored against the exact value: float rounding, or half a quantisation step.
    double allowed = 0.0;
    if (type == VTK_FLOAT)
    {
      allowed = 6e-8 * std::abs(value);
    }
    else if (type == VTK_UNSIGNED_CHAR || type == VTK_SHORT)
    {
      allowed = 0.5 + 1e-9;
    }
    // Integer types: the scaled value, clamped to the type's range.
    double scaled = value;
    if (type == VTK_UNSIGNED_CHAR)
    {
      scaled = std::min(255.0, std::max(0.0, value * source->GetScalarScale()));
    }
    else if (type == VTK_SHORT)
    {
      scaled = std::min(32767.0, std::max(-32768.0, value * source->GetScalarScale()));
    }
    if (!(std::abs(v - scaled) <= allowed) && badExact++ < 3)
    {
      PHANTOM_CHECK(false,
        label << ": sample " << id << " is " << v << ", exact value " << scaled << " (allowed "
              << allowed << ")");
    }
    if (exact)
    {
      const double e = std::abs(value - exact(p));
      worstFormula = std::max(worstFormula, e);
      if (!(e <= tol) && badFormula++ < 3)
      {
        PHANTOM_CHECK(false,
          label << ": EvaluateAt " << value << " vs the formula " << exact(p) << " at " << p[0]
                << " " << p[1] << " " << p[2]);
      }
    }
  }
  std::cout << label << ": " << image->GetNumberOfPoints()
            << " samples, largest difference from the written-out formula " << worstFormula << "\n";
  PHANTOM_CHECK(bad == 0, label << ": " << bad << " samples differ from EvaluateStoredAt");
  PHANTOM_CHECK(badExact == 0, label << ": " << badExact << " samples off the exact value");
  PHANTOM_CHECK(badFormula == 0, label << ": " << badFormula << " values off the formula");
}

//------------------------------------------------------------------------------
void TestDefaults()
{
  vtkNew<vtkMedVisAnalyticPhantomSource> source;
  int dims[3];
  double size[3], center[3];
  source->GetDimensions(dims);
  source->GetPhysicalSize(size);
  source->GetCenter(center);
  PHANTOM_CHECK(source->GetPhantom() == vtkMedVisAnalyticPhantomSource::MARSCHNER_LOBB &&
      std::string(source->GetPhantomAsString()) == "MarschnerLobb",
    "default phantom " << source->GetPhantomAsString());
  PHANTOM_CHECK(dims[0] == 41 && dims[1] == 41 && dims[2] == 41,
    "default Dimensions " << dims[0] << "x" << dims[1] << "x" << dims[2]);
  PHANTOM_CHECK(size[0] == 2 && size[1] == 2 && size[2] == 2, "default PhysicalSize");
  PHANTOM_CHECK(center[0] == 0 && center[1] == 0 && center[2] == 0, "default Center");
  PHANTOM_CHECK(source->GetOutputScalarType() == VTK_FLOAT, "default type not float");
  PHANTOM_CHECK(source->GetScalarScale() == 255.0, "default ScalarScale");
  PHANTOM_CHECK(source->GetValue() == 1.0, "default Value");
  PHANTOM_CHECK(
    source->GetRampOffset() == 0.5 && source->GetRampSlope() == 0.5 && source->GetRampAxis() == 0,
    "default ramp");
  PHANTOM_CHECK(
    source->GetSphereRadius() == 0.5 && source->GetSphereShellWidth() == 0.25, "default sphere");
  PHANTOM_CHECK(
    source->GetMarschnerLobbFrequency() == 6.0 && source->GetMarschnerLobbAlpha() == 0.25,
    "default Marschner-Lobb parameters");
  source->SetPhantom(17);
  PHANTOM_CHECK(source->GetPhantom() == vtkMedVisAnalyticPhantomSource::MARSCHNER_LOBB,
    "Phantom 17 not clamped");
  source->SetRampAxis(-1);
  PHANTOM_CHECK(source->GetRampAxis() == 0, "RampAxis -1 not clamped");
  source->SetSphereShellWidth(-1);
  PHANTOM_CHECK(source->GetSphereShellWidth() == 0, "SphereShellWidth -1 not clamped");
  std::ostringstream printed;
  source->Print(printed);
  PHANTOM_CHECK(printed.str().find("MarschnerLobbFrequency: 6") != std::string::npos &&
      printed.str().find("OutputScalarType: float") != std::string::npos,
    "PrintSelf:\n"
      << printed.str());
}

//------------------------------------------------------------------------------
void TestMarschnerLobb()
{
  vtkNew<vtkMedVisAnalyticPhantomSource> source;
  PHANTOM_CHECK(Run(source) == 0, "default run reported errors");
  vtkImageData* image = source->GetOutput();
  CheckGeometry("Marschner-Lobb 41^3", source, image);
  double bounds[6], spacing[3];
  image->GetBounds(bounds);
  image->GetSpacing(spacing);
  PHANTOM_CHECK(image->GetNumberOfPoints() == 41 * 41 * 41,
    "Marschner-Lobb: " << image->GetNumberOfPoints() << " points");
  for (int a = 0; a < 3; ++a)
  {
    PHANTOM_CHECK(
      bounds[2 * a] == -1.0 && Near(bounds[2 * a + 1], 1.0, 1e-15) && Near(spacing[a], 0.05, 1e-17),
      "Marschner-Lobb: axis " << a << " spans " << bounds[2 * a] << ".." << bounds[2 * a + 1]
                              << " at spacing " << spacing[a]);
  }
  // The grid point i of 41 is at -1 + i / 20: compare with the paper's formula there.
  CheckSamples(
    "Marschner-Lobb float", source, image,
    [](const double* p) { return MarschnerLobb(p[0], p[1], p[2]); }, 1e-14);
  double range[2];
  image->GetPointData()->GetScalars()->GetRange(range);
  std::cout << "Marschner-Lobb 41^3: range [" << range[0] << ", " << range[1] << "]\n";
  PHANTOM_CHECK(range[0] >= 0.0 && range[1] <= 1.0,
    "Marschner-Lobb: range [" << range[0] << ", " << range[1] << "] not within [0, 1]");
  PHANTOM_CHECK(range[0] < 0.02 && range[1] > 0.98,
    "Marschner-Lobb: range [" << range[0] << ", " << range[1] << "] does not nearly fill [0, 1]");
  // Known values: centre 0.6, top centre 0.2, bottom centre 1.
  auto at = [&](int i, int j, int k)
  {
    int ijk[3] = { i, j, k };
    return Sample(image, image->ComputePointId(ijk));
  };
  PHANTOM_CHECK(Near(at(20, 20, 20), 0.6, 1e-7), "ML centre " << at(20, 20, 20));
  PHANTOM_CHECK(Near(at(20, 20, 40), 0.2, 1e-7), "ML top " << at(20, 20, 40));
  PHANTOM_CHECK(Near(at(20, 20, 0), 1.0, 1e-7), "ML bottom " << at(20, 20, 0));
  PHANTOM_CHECK(Near(vtkMedVisAnalyticPhantomSource::EvaluateMarschnerLobb(0, 0, 0), 0.6, 1e-15),
    "static EvaluateMarschnerLobb(0,0,0) "
      << vtkMedVisAnalyticPhantomSource::EvaluateMarschnerLobb(0, 0, 0));
  // The signal on a finer sampling stays within [0, 1] too (the formula's range).
  double lo = 1.0, hi = 0.0;
  for (int k = 0; k <= 200; ++k)
  {
    for (int i = 0; i <= 200; ++i)
    {
      const double v = vtkMedVisAnalyticPhantomSource::EvaluateMarschnerLobb(
        i / 100.0 - 1.0, 0.3, k / 100.0 - 1.0);
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  }
  PHANTOM_CHECK(lo >= 0.0 && hi <= 1.0, "ML fine range [" << lo << ", " << hi << "]");

  // Moved and resized: the signal follows the box (normalised frame).
  source->SetCenter(100.0, -50.0, 7.0);
  source->SetPhysicalSize(41.0, 20.0, 10.0);
  source->SetDimensions(33, 17, 9);
  source->SetOutputScalarTypeToDouble();
  PHANTOM_CHECK(Run(source) == 0, "moved run reported errors");
  CheckGeometry("Marschner-Lobb moved", source, source->GetOutput());
  CheckSamples(
    "Marschner-Lobb moved double", source, source->GetOutput(),
    [](const double* p)
    { return MarschnerLobb((p[0] - 100.0) / 20.5, (p[1] + 50.0) / 10.0, (p[2] - 7.0) / 5.0); },
    1e-12);
  // Other parameters reach the formula.
  source->SetMarschnerLobbFrequency(3.0);
  source->SetMarschnerLobbAlpha(1.0);
  const double p[3] = { 100.0 + 0.3 * 20.5, -50.0, 7.0 - 0.4 * 5.0 };
  PHANTOM_CHECK(
    Near(source->EvaluateAt(p),
      vtkMedVisAnalyticPhantomSource::EvaluateMarschnerLobb(0.3, 0.0, -0.4, 3.0, 1.0), 1e-12),
    "Marschner-Lobb f_M 3, alpha 1: " << source->EvaluateAt(p));
}

//------------------------------------------------------------------------------
void TestConstantBox()
{
  vtkNew<vtkMedVisAnalyticPhantomSource> source;
  source->SetPhantomToConstantBox();
  source->SetDimensions(7, 5, 3);
  source->SetPhysicalSize(3.0, 2.0, 1.0);
  source->SetCenter(-4.0, 2.0, 1e5);
  PHANTOM_CHECK(Run(source) == 0, "box run reported errors");
  CheckGeometry("box", source, source->GetOutput());
  CheckSamples(
    "box 1.0", source, source->GetOutput(), [](const double*) { return 1.0; }, 0.0);
  double range[2];
  source->GetOutput()->GetPointData()->GetScalars()->GetRange(range);
  PHANTOM_CHECK(range[0] == 1.0 && range[1] == 1.0, "box range " << range[0] << " " << range[1]);
  source->SetValue(0.3);
  source->SetOutputScalarTypeToDouble();
  Run(source);
  source->GetOutput()->GetPointData()->GetScalars()->GetRange(range);
  PHANTOM_CHECK(
    range[0] == 0.3 && range[1] == 0.3, "box 0.3 range " << range[0] << " " << range[1]);
  CheckSamples(
    "box 0.3 double", source, source->GetOutput(), [](const double*) { return 0.3; }, 0.0);
  // Outside the box the function is still the constant (the box is the volume's bounds).
  PHANTOM_CHECK(source->EvaluateAt(1e9, 0, 0) == 0.3, "box EvaluateAt far away");
}

//------------------------------------------------------------------------------
void TestLinearRamp()
{
  for (int axis = 0; axis < 3; ++axis)
  {
    vtkNew<vtkMedVisAnalyticPhantomSource> source;
    source->SetPhantomToLinearRamp();
    source->SetRampAxis(axis);
    source->SetRampOffset(-3.0);
    source->SetRampSlope(0.25);
    source->SetDimensions(11, 13, 17);
    source->SetPhysicalSize(10.0, 24.0, 8.0);
    source->SetCenter(5.0, -2.0, 3.0);
    source->SetOutputScalarTypeToDouble();
    PHANTOM_CHECK(Run(source) == 0, "ramp run reported errors");
    vtkImageData* image = source->GetOutput();
    const std::string label = "ramp axis " + std::to_string(axis);
    CheckGeometry(label.c_str(), source, image);
    CheckSamples(
      label.c_str(), source, image, [axis](const double* p) { return -3.0 + 0.25 * p[axis]; },
      1e-15);
    // Exactly linear: constant across the other axes, a constant step along the axis.
    double spacing[3];
    image->GetSpacing(spacing);
    const double step = 0.25 * spacing[axis];
    int dims[3];
    image->GetDimensions(dims);
    double worstStep = 0.0;
    bool constantAcross = true;
    for (int k = 0; k < dims[2]; ++k)
    {
      for (int j = 0; j < dims[1]; ++j)
      {
        for (int i = 0; i < dims[0]; ++i)
        {
          int ijk[3] = { i, j, k };
          const double v = Sample(image, image->ComputePointId(ijk));
          int first[3] = { i, j, k };
          for (int a = 0; a < 3; ++a)
          {
            if (a != axis)
            {
              first[a] = 0;
            }
          }
          constantAcross = constantAcross && v == Sample(image, image->ComputePointId(first));
          if (ijk[axis] > 0)
          {
            int prev[3] = { i, j, k };
            --prev[axis];
            worstStep =
              std::max(worstStep, std::abs(v - Sample(image, image->ComputePointId(prev)) - step));
          }
        }
      }
    }
    PHANTOM_CHECK(constantAcross, label << ": values vary across the other axes");
    PHANTOM_CHECK(
      worstStep <= 1e-14, label << ": steps differ from " << step << " by up to " << worstStep);
    // The end values: a + b * (Center -+ Size / 2).
    double range[2];
    image->GetPointData()->GetScalars()->GetRange(range);
    const double c[3] = { 5.0, -2.0, 3.0 }, s[3] = { 10.0, 24.0, 8.0 };
    PHANTOM_CHECK(Near(range[0], -3.0 + 0.25 * (c[axis] - 0.5 * s[axis]), 1e-14) &&
        Near(range[1], -3.0 + 0.25 * (c[axis] + 0.5 * s[axis]), 1e-14),
      label << ": range " << range[0] << ".." << range[1]);
  }
  // Float output and the default ramp (0.5 + 0.5 x: 0 .. 1 over [-1, 1]).
  vtkNew<vtkMedVisAnalyticPhantomSource> source;
  source->SetPhantomToLinearRamp();
  Run(source);
  CheckSamples(
    "default ramp float", source, source->GetOutput(),
    [](const double* p) { return 0.5 + 0.5 * p[0]; }, 1e-15);
  double range[2];
  source->GetOutput()->GetPointData()->GetScalars()->GetRange(range);
  PHANTOM_CHECK(
    range[0] == 0.0 && range[1] == 1.0, "default ramp range " << range[0] << ".." << range[1]);
}

//------------------------------------------------------------------------------
void TestSphere()
{
  using Source = vtkMedVisAnalyticPhantomSource;
  // The profile: 1 inside R, 0 beyond R + W, half way 0.5, C1 at both ends.
  PHANTOM_CHECK(Source::EvaluateSphereProfile(0.0, 0.5, 0.25) == 1.0 &&
      Source::EvaluateSphereProfile(0.5, 0.5, 0.25) == 1.0 &&
      Source::EvaluateSphereProfile(0.75, 0.5, 0.25) == 0.0 &&
      Source::EvaluateSphereProfile(3.0, 0.5, 0.25) == 0.0 &&
      Near(Source::EvaluateSphereProfile(0.625, 0.5, 0.25), 0.5, 1e-15),
    "sphere profile values");
  const double h = 1e-6;
  PHANTOM_CHECK(Near(Source::EvaluateSphereProfile(0.5 + h, 0.5, 0.25), 1.0, 1e-9) &&
      Near(Source::EvaluateSphereProfile(0.75 - h, 0.5, 0.25), 0.0, 1e-9),
    "sphere profile not C1 at the shell's ends");
  PHANTOM_CHECK(Source::EvaluateSphereProfile(0.5, 0.5, 0.0) == 1.0 &&
      Source::EvaluateSphereProfile(0.5 + 1e-12, 0.5, 0.0) == 0.0,
    "sphere with W = 0 is not a step");

  vtkNew<Source> source;
  source->SetPhantomToSphere();
  source->SetValue(2.0);
  source->SetSphereRadius(0.5);
  source->SetSphereShellWidth(0.3);
  source->SetCenter(1.0, 2.0, 3.0);
  PHANTOM_CHECK(Run(source) == 0, "sphere run reported errors");
  vtkImageData* image = source->GetOutput();
  CheckGeometry("sphere", source, image);
  auto profile = [](const double* p)
  {
    const double dx = p[0] - 1.0, dy = p[1] - 2.0, dz = p[2] - 3.0;
    const double r = std::sqrt(dx * dx + dy * dy + dz * dz);
    if (r <= 0.5)
    {
      return 2.0;
    }
    if (r >= 0.8)
    {
      return 0.0;
    }
    return 2.0 * 0.5 * (1.0 + std::cos(Pi * (r - 0.5) / 0.3));
  };
  CheckSamples("sphere float", source, image, profile, 1e-14);
  auto at = [&](int i, int j, int k)
  {
    int ijk[3] = { i, j, k };
    return Sample(image, image->ComputePointId(ijk));
  };
  // Centre, corner, and the sample at r = 0.65 = R + W / 2 (index 33: x = 1 - 1 + 33/20).
  PHANTOM_CHECK(at(20, 20, 20) == 2.0, "sphere centre " << at(20, 20, 20));
  PHANTOM_CHECK(at(0, 0, 0) == 0.0, "sphere corner " << at(0, 0, 0));
  PHANTOM_CHECK(Near(at(33, 20, 20), 1.0, 1e-6), "sphere half way " << at(33, 20, 20));
  PHANTOM_CHECK(Near(at(20, 7, 20), 1.0, 1e-6), "sphere half way (y) " << at(20, 7, 20));
}

//------------------------------------------------------------------------------
void TestQuantised()
{
  // Unsigned char, scale 255: Marschner-Lobb within half a level of the exact value.
  vtkNew<vtkMedVisAnalyticPhantomSource> source;
  source->SetOutputScalarTypeToUnsignedChar();
  PHANTOM_CHECK(Run(source) == 0, "uchar run reported errors");
  CheckGeometry("ML uchar", source, source->GetOutput());
  CheckSamples("ML uchar", source, source->GetOutput(), nullptr, 0.0);
  double range[2];
  source->GetOutput()->GetPointData()->GetScalars()->GetRange(range);
  PHANTOM_CHECK(
    range[0] >= 0 && range[1] == 255, "ML uchar range " << range[0] << ".." << range[1]);

  // Short with scale 1000 on a ramp running past the type's range: clamped at both ends.
  source->SetPhantomToLinearRamp();
  source->SetOutputScalarTypeToShort();
  source->SetScalarScale(1000.0);
  source->SetRampOffset(0.0);
  source->SetRampSlope(40.0); // -40 .. 40 -> -40000 .. 40000
  PHANTOM_CHECK(Run(source) == 0, "short run reported errors");
  vtkImageData* image = source->GetOutput();
  CheckGeometry("ramp short", source, image);
  int clampedLow = 0, clampedHigh = 0, bad = 0;
  for (vtkIdType id = 0; id < image->GetNumberOfPoints(); ++id)
  {
    double p[3];
    image->GetPoint(id, p);
    const double x = 40.0 * p[0] * 1000.0;
    const double expect = x <= -32768.0 ? -32768.0 : x >= 32767.0 ? 32767.0 : std::lround(x);
    clampedLow += expect == -32768.0 ? 1 : 0;
    clampedHigh += expect == 32767.0 ? 1 : 0;
    if (Sample(image, id) != expect && bad++ < 3)
    {
      PHANTOM_CHECK(false,
        "ramp short: sample " << id << " is " << Sample(image, id) << ", expected " << expect);
    }
  }
  PHANTOM_CHECK(bad == 0, "ramp short: " << bad << " samples off round(value * 1000)");
  PHANTOM_CHECK(clampedLow > 0 && clampedHigh > 0,
    "ramp short: no clamped samples (" << clampedLow << ", " << clampedHigh << ")");
  // x = -1 + i / 20: value 40 x, stored round(40000 x); i = 17: x = -0.15 -> -6000.
  int ijk[3] = { 17, 0, 0 };
  PHANTOM_CHECK(Sample(image, image->ComputePointId(ijk)) == -6000.0,
    "ramp short at i = 17: " << Sample(image, image->ComputePointId(ijk)));

  // Unsigned char of negative values clamps to 0; a box of 0.5 at scale 255 rounds to 128.
  source->SetOutputScalarTypeToUnsignedChar();
  source->SetScalarScale(255.0);
  source->SetRampSlope(1.0); // -1 .. 1
  Run(source);
  source->GetOutput()->GetPointData()->GetScalars()->GetRange(range);
  PHANTOM_CHECK(
    range[0] == 0 && range[1] == 255, "uchar ramp range " << range[0] << ".." << range[1]);
  CheckSamples("ramp uchar clamped", source, source->GetOutput(), nullptr, 0.0);
  source->SetPhantomToConstantBox();
  source->SetValue(0.5);
  Run(source);
  source->GetOutput()->GetPointData()->GetScalars()->GetRange(range);
  PHANTOM_CHECK(range[0] == 128 && range[1] == 128, "uchar box 0.5 " << range[0]);
}

//------------------------------------------------------------------------------
void TestBadParameters()
{
  struct Case
  {
    const char* What;
    std::function<void(vtkMedVisAnalyticPhantomSource*)> Set;
    const char* Expect;
  };
  const Case cases[] = {
    { "Dimensions 0", [](vtkMedVisAnalyticPhantomSource* s) { s->SetDimensions(0, 41, 41); },
      "Dimensions" },
    { "Dimensions -3", [](vtkMedVisAnalyticPhantomSource* s) { s->SetDimensions(41, 41, -3); },
      "Dimensions" },
    { "PhysicalSize 0", [](vtkMedVisAnalyticPhantomSource* s) { s->SetPhysicalSize(2, 0, 2); },
      "PhysicalSize" },
    { "PhysicalSize -1", [](vtkMedVisAnalyticPhantomSource* s) { s->SetPhysicalSize(-1, 2, 2); },
      "PhysicalSize" },
    { "int output", [](vtkMedVisAnalyticPhantomSource* s) { s->SetOutputScalarType(VTK_INT); },
      "OutputScalarType" },
    { "ScalarScale 0", [](vtkMedVisAnalyticPhantomSource* s) { s->SetScalarScale(0.0); },
      "ScalarScale" },
  };
  for (const Case& c : cases)
  {
    vtkNew<vtkMedVisAnalyticPhantomSource> source;
    c.Set(source);
    std::string last;
    const int errors = Run(source, &last);
    PHANTOM_CHECK(errors >= 1, c.What << ": no error");
    PHANTOM_CHECK(last.find(c.Expect) != std::string::npos,
      c.What << ": error text '" << last << "' lacks '" << c.Expect << "'");
    vtkImageData* out = source->GetOutput();
    PHANTOM_CHECK(out && (out->GetNumberOfPoints() == 0 || !out->GetPointData()->GetScalars()),
      c.What << ": still produced " << (out ? out->GetNumberOfPoints() : -1) << " points");
    // Repaired, the same source works.
    source->SetDimensions(4, 4, 4);
    source->SetPhysicalSize(2, 2, 2);
    source->SetOutputScalarTypeToFloat();
    source->SetScalarScale(255.0);
    PHANTOM_CHECK(Run(source) == 0 && source->GetOutput()->GetNumberOfPoints() == 64,
      c.What << ": repaired source gives " << source->GetOutput()->GetNumberOfPoints()
             << " points");
  }
  std::cout << "bad parameters: each reported an error\n";

  // One sample along an axis is allowed: it sits at Center (a 1xNxN slice, a 1x1x1 voxel).
  vtkNew<vtkMedVisAnalyticPhantomSource> slice;
  slice->SetPhantomToLinearRamp();
  slice->SetDimensions(1, 8, 8);
  slice->SetCenter(0.25, 0.0, 0.0);
  PHANTOM_CHECK(Run(slice) == 0 && slice->GetOutput()->GetNumberOfPoints() == 64,
    "1x8x8: " << slice->GetOutput()->GetNumberOfPoints() << " points");
  CheckGeometry("1x8x8", slice, slice->GetOutput());
  CheckSamples(
    "1x8x8 ramp", slice, slice->GetOutput(), [](const double*) { return 0.5 + 0.5 * 0.25; }, 1e-15);
  slice->SetDimensions(1, 1, 1);
  slice->SetPhantomToSphere();
  PHANTOM_CHECK(Run(slice) == 0 && slice->GetOutput()->GetNumberOfPoints() == 1 &&
      Sample(slice->GetOutput(), 0) == 1.0,
    "1x1x1 sphere: " << slice->GetOutput()->GetNumberOfPoints() << " points");
}

//------------------------------------------------------------------------------
void TestSpeed()
{
  vtkNew<vtkMedVisAnalyticPhantomSource> source;
  source->SetDimensions(128, 128, 128);
  const auto start = std::chrono::steady_clock::now();
  source->Update();
  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << "128^3 Marschner-Lobb float: " << seconds << " s (vtkSMPTools backend "
            << vtkSMPTools::GetBackend() << ", " << vtkSMPTools::GetEstimatedNumberOfThreads()
            << " threads)\n";
  PHANTOM_CHECK(seconds < 5.0, "128^3 Marschner-Lobb took " << seconds << " s (limit 5 s)");
  CheckGeometry("128^3", source, source->GetOutput());
}
}

int TestMedVisAnalyticPhantomSource(int, char*[])
{
  TestDefaults();
  TestMarschnerLobb();
  TestConstantBox();
  TestLinearRamp();
  TestSphere();
  TestQuantised();
  TestBadParameters();
  TestSpeed();
  std::cout << "TestMedVisAnalyticPhantomSource: " << Checks << " checks, " << Failures
            << " failed\n";
  return Failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}

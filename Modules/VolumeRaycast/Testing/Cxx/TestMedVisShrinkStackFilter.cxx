// Unit tests of vtkMedVisShrinkStackFilter: block means with edge blocks and rounding as
// documented, any scalar type and component count, copies byte for byte, the geometry (origin on
// the first block's centre along a rotated direction matrix, an extent not starting at 0), the
// pipeline information agreeing with the data, and an input without scalars refused.
#include "MedVisTestHelpers.h"

#include "vtkDataArray.h"
#include "vtkExecutive.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkMatrix3x3.h"
#include "vtkMedVisShrinkStackFilter.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkType.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <iostream>

namespace
{
int& Failures = medvistest::Failures();
int& Checks = medvistest::Checks();
#define STACK_CHECK(cond, what) MEDVIS_CHECK_MSG(cond, what)

// A 5x3x2 volume whose voxel (i, j, k), component c, is V(i, j, k) (c + 1), extent starting at
// `start` (V stays within 0..74.5: unsigned char holds three components of it).
double V(int i, int j, int k)
{
  return 10.0 * i + 7.0 * j + 20.0 * k + (i == 4 && j == 2 ? 0.5 : 0.0);
}

vtkSmartPointer<vtkImageData> MakeVolume(int dataType, int components, const int start[3])
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetExtent(start[0], start[0] + 4, start[1], start[1] + 2, start[2], start[2] + 1);
  image->SetOrigin(10.0, -20.0, 30.0);
  image->SetSpacing(0.5, 0.75, 2.0);
  image->AllocateScalars(dataType, components);
  vtkDataArray* s = image->GetPointData()->GetScalars();
  s->SetName("values");
  vtkIdType t = 0;
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 5; ++i, ++t)
        for (int c = 0; c < components; ++c)
        {
          s->SetComponent(t, c, V(i, j, k) * (c + 1));
        }
  return image;
}

// The documented mean of the block (x, y) at slice k, component c (edge blocks: what they have).
double BlockMean(int f, int x, int y, int k, int c)
{
  double sum = 0.0;
  int n = 0;
  for (int j = y * f; j < std::min(3, (y + 1) * f); ++j)
    for (int i = x * f; i < std::min(5, (x + 1) * f); ++i, ++n)
    {
      sum += V(i, j, k) * (c + 1);
    }
  return sum / n;
}

void TestMeansAndCopies(int dataType, int components, bool rotated)
{
  const int start[3] = { 2, -1, 3 };
  vtkSmartPointer<vtkImageData> input = MakeVolume(dataType, components, start);
  // (An integer input holds V as its array stores it; the expected means below are computed
  // from the stored values.)
  if (rotated)
  {
    // 90 degrees about z: x -> +y, y -> -x.
    const double d[9] = { 0, -1, 0, 1, 0, 0, 0, 0, 1 };
    input->SetDirectionMatrix(d);
  }
  const int f = 2, copies = 3;
  vtkNew<vtkMedVisShrinkStackFilter> filter;
  filter->SetInputData(input);
  filter->SetShrinkFactor(f);
  filter->SetCopies(copies);
  filter->UpdateInformation();
  int whole[6];
  filter->GetOutputInformation(0)->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), whole);
  filter->Update();
  vtkImageData* out = filter->GetOutput();
  const std::string label = std::string(vtkImageScalarTypeNameMacro(dataType)) + " x" +
    std::to_string(components) + (rotated ? " rotated" : "");

  int d[3];
  out->GetDimensions(d);
  STACK_CHECK(d[0] == 3 && d[1] == 2 && d[2] == 6,
    label << ": dimensions " << d[0] << "x" << d[1] << "x" << d[2] << ", expected 3x2x6");
  int e[6];
  out->GetExtent(e);
  STACK_CHECK(std::equal(e, e + 6, whole),
    label << ": the data's extent differs from the pipeline's whole extent");
  STACK_CHECK(out->GetScalarType() == dataType && out->GetNumberOfScalarComponents() == components,
    label << ": type/components not kept");
  vtkDataArray* s = out->GetPointData()->GetScalars();
  STACK_CHECK(s && s->GetName() && std::string(s->GetName()) == "values", label << ": name lost");

  // Geometry: the output's index 0 is the first block's centre, i.e. input index
  // (start + 0.5, start + 0.5, start) mapped by origin + D * (index * spacing).
  const double* o = out->GetOrigin();
  const double* sp = out->GetSpacing();
  const double idx[3] = { (start[0] + 0.5) * 0.5, (start[1] + 0.5) * 0.75, start[2] * 2.0 };
  double expected[3];
  vtkMatrix3x3* m = input->GetDirectionMatrix();
  for (int r = 0; r < 3; ++r)
  {
    expected[r] = input->GetOrigin()[r] + m->GetElement(r, 0) * idx[0] +
      m->GetElement(r, 1) * idx[1] + m->GetElement(r, 2) * idx[2];
  }
  STACK_CHECK(std::abs(o[0] - expected[0]) < 1e-12 && std::abs(o[1] - expected[1]) < 1e-12 &&
      std::abs(o[2] - expected[2]) < 1e-12,
    label << ": origin " << o[0] << "," << o[1] << "," << o[2] << ", expected " << expected[0]
          << "," << expected[1] << "," << expected[2]);
  STACK_CHECK(sp[0] == 1.0 && sp[1] == 1.5 && sp[2] == 2.0, label << ": spacing");
  bool sameDirection = true;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
    {
      sameDirection &= out->GetDirectionMatrix()->GetElement(r, c) == m->GetElement(r, c);
    }
  STACK_CHECK(sameDirection, label << ": direction matrix not kept");
  // The same world point: the input's voxel (start + 0.5, ...) is where the output's origin is.
  double world[3];
  out->TransformContinuousIndexToPhysicalPoint(0.0, 0.0, 0.0, world);
  double inWorld[3];
  input->TransformContinuousIndexToPhysicalPoint(start[0] + 0.5, start[1] + 0.5, start[2], inWorld);
  STACK_CHECK(std::abs(world[0] - inWorld[0]) < 1e-12 && std::abs(world[1] - inWorld[1]) < 1e-12,
    label << ": the output's first voxel is not at the first block's centre");

  // Values: copy q's slice k is the block mean of the input's slice k (integers rounded half
  // away from zero), against the input's stored values.
  vtkDataArray* in = input->GetPointData()->GetScalars();
  int bad = 0;
  for (int q = 0; q < copies; ++q)
    for (int k = 0; k < 2; ++k)
      for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 3; ++x)
          for (int c = 0; c < components; ++c)
          {
            double sum = 0.0;
            int n = 0;
            for (int j = y * f; j < std::min(3, (y + 1) * f); ++j)
              for (int i = x * f; i < std::min(5, (x + 1) * f); ++i, ++n)
              {
                sum += in->GetComponent((k * 3 + j) * 5 + i, c);
              }
            double want = sum / n;
            if (dataType != VTK_FLOAT && dataType != VTK_DOUBLE)
            {
              want = std::round(want);
            }
            const vtkIdType t = ((static_cast<vtkIdType>(q) * 2 + k) * 2 + y) * 3 + x;
            const double got = s->GetComponent(t, c);
            if (std::abs(got - want) > (dataType == VTK_FLOAT ? 1e-4 : 0.0))
            {
              if (bad++ < 3)
              {
                std::cerr << label << ": copy " << q << " (" << x << "," << y << "," << k
                          << ") component " << c << ": " << got << ", expected " << want << "\n";
              }
            }
          }
  STACK_CHECK(bad == 0, label << ": " << bad << " wrong values");
  // The documented means themselves (a check of the test's arithmetic on the float case).
  if (dataType == VTK_FLOAT && components == 1)
  {
    STACK_CHECK(std::abs(s->GetComponent(2, 0) - BlockMean(f, 2, 0, 0, 0)) < 1e-4,
      label << ": the edge block (one column wide) is not the mean of its own voxels");
  }
}

// Half-way means round away from zero (std::round), for negative values too.
void TestRounding()
{
  vtkNew<vtkImageData> input;
  input->SetDimensions(2, 2, 1);
  input->AllocateScalars(VTK_SHORT, 1);
  auto* v = static_cast<short*>(input->GetScalarPointer());
  v[0] = -3;
  v[1] = -2;
  v[2] = -2;
  v[3] = -3; // mean -2.5 -> -3
  vtkNew<vtkMedVisShrinkStackFilter> filter;
  filter->SetInputData(input);
  filter->SetShrinkFactor(2);
  filter->Update();
  const short got = *static_cast<short*>(filter->GetOutput()->GetScalarPointer());
  STACK_CHECK(got == -3, "mean -2.5 gave " << got << ", expected -3 (half away from zero)");
}

// Factor 1 and one copy: the input's values and geometry, unchanged.
void TestIdentity()
{
  const int start[3] = { 0, 0, 0 };
  vtkSmartPointer<vtkImageData> input = MakeVolume(VTK_SHORT, 1, start);
  vtkNew<vtkMedVisShrinkStackFilter> filter;
  filter->SetInputData(input);
  filter->Update();
  vtkImageData* out = filter->GetOutput();
  STACK_CHECK(out->GetNumberOfPoints() == input->GetNumberOfPoints() &&
      std::memcmp(out->GetScalarPointer(), input->GetScalarPointer(), 30 * sizeof(short)) == 0,
    "factor 1, one copy: values changed");
  const double* o = out->GetOrigin();
  STACK_CHECK(o[0] == 10.0 && o[1] == -20.0 && o[2] == 30.0, "factor 1, one copy: origin moved");
}

void TestNoScalars()
{
  vtkNew<vtkImageData> input;
  input->SetDimensions(4, 4, 4);
  vtkNew<vtkMedVisShrinkStackFilter> filter;
  vtkNew<medvistest::ErrorObserver> errors;
  errors->Watch(filter);
  vtkNew<medvistest::ErrorObserver> executiveErrors;
  executiveErrors->Watch(filter->GetExecutive());
  filter->SetInputData(input);
  filter->SetShrinkFactor(2);
  filter->Update();
  STACK_CHECK(
    errors->Errors >= 1 && errors->LastError.find("no point scalars") != std::string::npos,
    "an input without scalars gave no clear error: '" << errors->LastError << "'");
  STACK_CHECK(filter->GetOutput()->GetNumberOfPoints() == 0 ||
      filter->GetOutput()->GetPointData()->GetScalars() == nullptr,
    "an input without scalars gave an output with scalars");
}
}

int TestMedVisShrinkStackFilter(int, char*[])
{
  for (bool rotated : { false, true })
  {
    TestMeansAndCopies(VTK_SHORT, 1, rotated);
    TestMeansAndCopies(VTK_FLOAT, 1, rotated);
  }
  TestMeansAndCopies(VTK_UNSIGNED_CHAR, 2, false);
  TestMeansAndCopies(VTK_SHORT, 3, true);
  TestRounding();
  TestIdentity();
  TestNoScalars();
  std::cout << "TestMedVisShrinkStackFilter: " << Checks << " checks, " << Failures << " failed\n";
  return Failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}

// Unit tests of vtkMedVisImageMetrics: identical images, a known set of perturbed pixels (exact
// maximum, position, RMSE, PSNR and fractions), uchar/float/double equivalence, NaN/Inf/out-of-
// range pixels counted as garbage, the automatic footprint and a footprint mask, RGB vs RGBA,
// images that cannot be compared (an error each, return 0), and the cost on a large image.
#include "MedVisTestHelpers.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkMedVisImageMetrics.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"
#include "vtkType.h"

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <limits>
#include <sstream>
#include <string>

namespace
{
int& Failures = medvistest::Failures();
int& Checks = medvistest::Checks();
#define METRICS_CHECK(cond, what) MEDVIS_CHECK_MSG(cond, what)

bool Near(double a, double b, double tol)
{
  return std::abs(a - b) <= tol;
}

// A w x h image of `nc` components of `type`, every value `raw` (a uchar level or a float).
vtkSmartPointer<vtkImageData> MakeImage(int w, int h, int nc, int type, double raw)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(w, h, 1);
  image->AllocateScalars(type, nc);
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  for (vtkIdType i = 0; i < scalars->GetNumberOfValues(); ++i)
  {
    scalars->SetVariantValue(i, vtkVariant(raw));
  }
  return image;
}

void Set(vtkImageData* image, int i, int j, int c, double raw)
{
  image->SetScalarComponentFromDouble(i, j, 0, c, raw);
}

// The same image with every value converted: uchar level k -> k / 255 in `type`.
vtkSmartPointer<vtkImageData> ToReal(vtkImageData* bytes, int type)
{
  int d[3];
  bytes->GetDimensions(d);
  const int nc = bytes->GetNumberOfScalarComponents();
  auto image = MakeImage(d[0], d[1], nc, type, 0.0);
  vtkDataArray* in = bytes->GetPointData()->GetScalars();
  vtkDataArray* out = image->GetPointData()->GetScalars();
  for (vtkIdType i = 0; i < in->GetNumberOfValues(); ++i)
  {
    const double v = in->GetVariantValue(i).ToDouble() / 255.0;
    if (type == VTK_FLOAT)
    {
      out->SetVariantValue(i, vtkVariant(static_cast<float>(v)));
    }
    else
    {
      out->SetVariantValue(i, vtkVariant(v));
    }
  }
  return image;
}

// Copies every result of a metrics object for comparisons between runs.
struct Results
{
  double RMSE, Max, PSNR, F1, F4;
  vtkIdType Garbage, Footprint;
  int Position[2];
  explicit Results(vtkMedVisImageMetrics* m)
    : RMSE(m->GetRMSE())
    , Max(m->GetMaximumError())
    , PSNR(m->GetPSNR())
    , F1(m->GetFractionAbove1())
    , F4(m->GetFractionAbove4())
    , Garbage(m->GetNumberOfGarbagePixels())
    , Footprint(m->GetNumberOfFootprintPixels())
  {
    m->GetMaximumErrorPosition(this->Position);
  }
};

void CheckSame(const char* label, const Results& a, const Results& b, double tol)
{
  METRICS_CHECK(Near(a.RMSE, b.RMSE, tol) && Near(a.Max, b.Max, tol) &&
      Near(a.PSNR, b.PSNR, tol * 1e6) && a.F1 == b.F1 && a.F4 == b.F4 && a.Garbage == b.Garbage &&
      a.Footprint == b.Footprint && a.Position[0] == b.Position[0] &&
      a.Position[1] == b.Position[1],
    label << ": RMSE " << a.RMSE << " vs " << b.RMSE << ", max " << a.Max << " vs " << b.Max
          << ", PSNR " << a.PSNR << " vs " << b.PSNR << ", fractions " << a.F1 << "/" << a.F4
          << " vs " << b.F1 << "/" << b.F4 << ", garbage " << a.Garbage << " vs " << b.Garbage
          << ", footprint " << a.Footprint << " vs " << b.Footprint << ", position "
          << a.Position[0] << "," << a.Position[1] << " vs " << b.Position[0] << ","
          << b.Position[1]);
}

//------------------------------------------------------------------------------
void TestIdentical()
{
  vtkNew<vtkMedVisImageMetrics> metrics;
  METRICS_CHECK(std::string(metrics->GetSummary()) == "no comparison yet",
    "summary before any Compare is '" << metrics->GetSummary() << "'");
  METRICS_CHECK(metrics->GetBackgroundThreshold() == 1.0 / 512.0,
    "default BackgroundThreshold " << metrics->GetBackgroundThreshold());
  METRICS_CHECK(metrics->GetFootprintMask() == nullptr, "a footprint mask by default");

  // 32x24 RGBA float: a gradient over the left half, black on the right.
  auto a = MakeImage(32, 24, 4, VTK_FLOAT, 0.0);
  vtkIdType lit = 0;
  for (int j = 0; j < 24; ++j)
  {
    for (int i = 0; i < 16; ++i)
    {
      Set(a, i, j, 0, (i + 1) / 16.0);
      Set(a, i, j, 1, (j + 1) / 24.0);
      Set(a, i, j, 3, 0.5);
      ++lit;
    }
  }
  vtkNew<vtkImageData> b;
  b->DeepCopy(a);
  METRICS_CHECK(metrics->Compare(a, b) == 1, "Compare of identical images did not return 1");
  METRICS_CHECK(metrics->GetRMSE() == 0.0, "identical: RMSE " << metrics->GetRMSE());
  METRICS_CHECK(metrics->GetMaximumError() == 0.0, "identical: max " << metrics->GetMaximumError());
  METRICS_CHECK(metrics->GetPSNR() == 999.0 &&
      metrics->GetPSNR() == vtkMedVisImageMetrics::GetMaximumPSNR() &&
      std::isfinite(metrics->GetPSNR()),
    "identical: PSNR " << metrics->GetPSNR() << ", documented as the finite 999 dB");
  METRICS_CHECK(metrics->GetFractionAbove1() == 0.0 && metrics->GetFractionAbove4() == 0.0,
    "identical: fractions " << metrics->GetFractionAbove1() << " " << metrics->GetFractionAbove4());
  METRICS_CHECK(metrics->GetNumberOfGarbagePixels() == 0,
    "identical: garbage " << metrics->GetNumberOfGarbagePixels());
  METRICS_CHECK(metrics->GetNumberOfFootprintPixels() == lit,
    "identical: footprint " << metrics->GetNumberOfFootprintPixels() << ", expected " << lit);
  METRICS_CHECK(metrics->GetNumberOfComparedComponents() == 4,
    "identical RGBA: " << metrics->GetNumberOfComparedComponents() << " compared components");
  const std::string summary = metrics->GetSummary();
  std::cout << "identical: " << summary << "\n";
  METRICS_CHECK(summary.find("identical") != std::string::npos &&
      summary.find("999") != std::string::npos &&
      summary.find("footprint 384") != std::string::npos,
    "identical: summary '" << summary << "'");
  // Comparing an image with itself is fine too.
  METRICS_CHECK(metrics->Compare(a, a) == 1 && metrics->GetRMSE() == 0.0,
    "an image against itself: RMSE " << metrics->GetRMSE());

  // Two black images: an empty footprint, nothing to score.
  auto black = MakeImage(8, 8, 3, VTK_UNSIGNED_CHAR, 0.0);
  METRICS_CHECK(metrics->Compare(black, black) == 1, "black images: Compare failed");
  int pos[2];
  metrics->GetMaximumErrorPosition(pos);
  METRICS_CHECK(metrics->GetNumberOfFootprintPixels() == 0 && metrics->GetRMSE() == 0.0 &&
      metrics->GetPSNR() == 999.0 && pos[0] == -1 && pos[1] == -1,
    "black images: footprint " << metrics->GetNumberOfFootprintPixels() << ", RMSE "
                               << metrics->GetRMSE() << ", position " << pos[0] << "," << pos[1]);

  std::ostringstream printed;
  metrics->Print(printed);
  METRICS_CHECK(printed.str().find("NumberOfFootprintPixels: 0") != std::string::npos &&
      printed.str().find("PSNR: 999") != std::string::npos,
    "PrintSelf output lacks the results:\n"
      << printed.str());
}

//------------------------------------------------------------------------------
// The uchar reference of the perturbation tests (20x10 RGB, every level 100) and the test image
// with four perturbed pixels: +10 levels at (7, 3) G, +1 at (2, 5) R, +4 at (15, 8) B, -2 at
// (0, 0) R.
vtkSmartPointer<vtkImageData> PerturbReference()
{
  return MakeImage(20, 10, 3, VTK_UNSIGNED_CHAR, 100.0);
}
vtkSmartPointer<vtkImageData> PerturbTest()
{
  auto test = MakeImage(20, 10, 3, VTK_UNSIGNED_CHAR, 100.0);
  Set(test, 7, 3, 1, 110.0);
  Set(test, 2, 5, 0, 101.0);
  Set(test, 15, 8, 2, 104.0);
  Set(test, 0, 0, 0, 98.0);
  return test;
}

void CheckPerturbation(const char* label, vtkMedVisImageMetrics* metrics, double tol)
{
  const double rmse = std::sqrt((100.0 + 1.0 + 16.0 + 4.0) / (255.0 * 255.0) / (200.0 * 3.0));
  int pos[2];
  metrics->GetMaximumErrorPosition(pos);
  METRICS_CHECK(Near(metrics->GetMaximumError(), 10.0 / 255.0, tol),
    label << ": max " << metrics->GetMaximumError() << ", expected 10/255 = " << 10.0 / 255.0);
  METRICS_CHECK(pos[0] == 7 && pos[1] == 3,
    label << ": max at (" << pos[0] << ", " << pos[1] << "), expected (7, 3)");
  METRICS_CHECK(Near(metrics->GetRMSE(), rmse, tol),
    label << ": RMSE " << metrics->GetRMSE() << ", expected " << rmse);
  METRICS_CHECK(Near(metrics->GetPSNR(), 20.0 * std::log10(1.0 / rmse), 1e-6),
    label << ": PSNR " << metrics->GetPSNR() << ", expected " << 20.0 * std::log10(1.0 / rmse));
  // +1 level is not above 1/255; +4 and -2 are above 1/255 but not above 4/255.
  METRICS_CHECK(metrics->GetFractionAbove1() == 3.0 / 200.0,
    label << ": FractionAbove1 " << metrics->GetFractionAbove1() << ", expected 3/200");
  METRICS_CHECK(metrics->GetFractionAbove4() == 1.0 / 200.0,
    label << ": FractionAbove4 " << metrics->GetFractionAbove4() << ", expected 1/200");
  METRICS_CHECK(metrics->GetNumberOfFootprintPixels() == 200,
    label << ": footprint " << metrics->GetNumberOfFootprintPixels() << ", expected 200");
  METRICS_CHECK(metrics->GetNumberOfGarbagePixels() == 0,
    label << ": garbage " << metrics->GetNumberOfGarbagePixels());
  METRICS_CHECK(metrics->GetNumberOfComparedComponents() == 3,
    label << ": " << metrics->GetNumberOfComparedComponents() << " compared components");
}

void TestPerturbation()
{
  vtkNew<vtkMedVisImageMetrics> metrics;
  auto reference = PerturbReference();
  auto test = PerturbTest();
  METRICS_CHECK(metrics->Compare(test, reference) == 1, "perturbation: Compare failed");
  std::cout << "perturbation: " << metrics->GetSummary() << "\n";
  CheckPerturbation("uchar perturbation", metrics, 1e-15);
  const Results bytes(metrics);
  // The metrics are symmetric in the two images.
  metrics->Compare(reference, test);
  CheckSame("swapped images", Results(metrics), bytes, 0.0);

  // A single pixel: exact maximum, position and fractions.
  auto one = MakeImage(20, 10, 3, VTK_UNSIGNED_CHAR, 100.0);
  Set(one, 19, 9, 2, 0.0);
  metrics->Compare(one, reference);
  int pos[2];
  metrics->GetMaximumErrorPosition(pos);
  METRICS_CHECK(metrics->GetMaximumError() == 100.0 / 255.0 && pos[0] == 19 && pos[1] == 9 &&
      metrics->GetFractionAbove1() == 1.0 / 200.0 && metrics->GetFractionAbove4() == 1.0 / 200.0,
    "one pixel: max " << metrics->GetMaximumError() << " at " << pos[0] << "," << pos[1]
                      << ", fractions " << metrics->GetFractionAbove1() << " "
                      << metrics->GetFractionAbove4());
  METRICS_CHECK(Near(metrics->GetRMSE(), (100.0 / 255.0) / std::sqrt(600.0), 1e-15),
    "one pixel: RMSE " << metrics->GetRMSE());

  // The first pixel in memory order wins a tie.
  auto tie = MakeImage(20, 10, 3, VTK_UNSIGNED_CHAR, 100.0);
  Set(tie, 5, 6, 0, 120.0);
  Set(tie, 3, 2, 1, 80.0);
  metrics->Compare(tie, reference);
  metrics->GetMaximumErrorPosition(pos);
  METRICS_CHECK(pos[0] == 3 && pos[1] == 2,
    "tie: max at " << pos[0] << "," << pos[1] << ", expected the first, (3, 2)");

  // Every uchar pair differing by exactly one level stays out of FractionAbove1, and by four
  // levels out of FractionAbove4, whatever the rounding of k/255 - m/255.
  auto levels = MakeImage(256, 1, 3, VTK_UNSIGNED_CHAR, 0.0);
  auto levelsUp1 = MakeImage(256, 1, 3, VTK_UNSIGNED_CHAR, 0.0);
  auto levelsUp4 = MakeImage(256, 1, 3, VTK_UNSIGNED_CHAR, 0.0);
  for (int i = 0; i < 256; ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      Set(levels, i, 0, c, i);
      Set(levelsUp1, i, 0, c, std::min(255, i + 1));
      Set(levelsUp4, i, 0, c, std::min(255, i + 4));
    }
  }
  metrics->Compare(levelsUp1, levels);
  METRICS_CHECK(
    metrics->GetFractionAbove1() == 0.0 && Near(metrics->GetMaximumError(), 1.0 / 255.0, 1e-15),
    "one level everywhere: FractionAbove1 " << metrics->GetFractionAbove1() << ", max "
                                            << metrics->GetMaximumError());
  metrics->Compare(levelsUp4, levels);
  METRICS_CHECK(metrics->GetFractionAbove4() == 0.0 && metrics->GetFractionAbove1() > 0.98,
    "four levels everywhere: FractionAbove4 " << metrics->GetFractionAbove4() << ", FractionAbove1 "
                                              << metrics->GetFractionAbove1());
  // ... while a little more than one or four levels (1e-5, a 400th of a level) counts.
  auto base = MakeImage(2, 1, 3, VTK_DOUBLE, 0.5);
  auto above = MakeImage(2, 1, 3, VTK_DOUBLE, 0.5);
  Set(above, 0, 0, 0, 0.5 + 1.0 / 255.0 + 1e-5);
  Set(above, 1, 0, 2, 0.5 - 4.0 / 255.0 - 1e-5);
  metrics->Compare(above, base);
  METRICS_CHECK(metrics->GetFractionAbove1() == 1.0 && metrics->GetFractionAbove4() == 0.5,
    "just above one / four levels: fractions " << metrics->GetFractionAbove1() << " "
                                               << metrics->GetFractionAbove4());
}

//------------------------------------------------------------------------------
void TestTypeEquivalence()
{
  vtkNew<vtkMedVisImageMetrics> metrics;
  auto referenceBytes = PerturbReference();
  auto testBytes = PerturbTest();
  metrics->Compare(testBytes, referenceBytes);
  const Results bytes(metrics);

  // Double images holding k / 255 give the very same numbers.
  auto referenceDouble = ToReal(referenceBytes, VTK_DOUBLE);
  auto testDouble = ToReal(testBytes, VTK_DOUBLE);
  METRICS_CHECK(metrics->Compare(testDouble, referenceDouble) == 1, "double: Compare failed");
  CheckPerturbation("double perturbation", metrics, 1e-15);
  CheckSame("double vs uchar", Results(metrics), bytes, 0.0);

  // Float images holding k / 255 (rounded to float): the same within float precision.
  auto referenceFloat = ToReal(referenceBytes, VTK_FLOAT);
  auto testFloat = ToReal(testBytes, VTK_FLOAT);
  METRICS_CHECK(metrics->Compare(testFloat, referenceFloat) == 1, "float: Compare failed");
  CheckPerturbation("float perturbation", metrics, 1e-7);
  CheckSame("float vs uchar", Results(metrics), bytes, 1e-7);

  // Mixed types: a uchar capture against a double or float reference.
  METRICS_CHECK(metrics->Compare(testBytes, referenceDouble) == 1, "uchar vs double failed");
  CheckSame("uchar test vs double reference", Results(metrics), bytes, 0.0);
  METRICS_CHECK(metrics->Compare(testFloat, referenceBytes) == 1, "float vs uchar failed");
  CheckSame("float test vs uchar reference", Results(metrics), bytes, 1e-7);
  std::cout << "float test vs uchar reference: " << metrics->GetSummary() << "\n";
}

//------------------------------------------------------------------------------
void TestGarbage()
{
  vtkNew<vtkMedVisImageMetrics> metrics;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  auto reference = MakeImage(16, 16, 4, VTK_FLOAT, 0.5);
  auto test = MakeImage(16, 16, 4, VTK_FLOAT, 0.5);
  Set(test, 1, 1, 0, nan);      // garbage
  Set(test, 2, 2, 1, inf);      // garbage
  Set(test, 3, 3, 2, -inf);     // garbage
  Set(test, 4, 4, 3, 1.5);      // garbage (alpha)
  Set(test, 5, 5, 0, -0.01);    // garbage
  Set(test, 6, 6, 0, 1 + 5e-7); // within 1e-6 of [0, 1]: not garbage
  Set(test, 7, 7, 1, -5e-7);    // not garbage
  METRICS_CHECK(metrics->Compare(test, reference) == 1, "garbage: Compare failed");
  std::cout << "garbage: " << metrics->GetSummary() << "\n";
  METRICS_CHECK(metrics->GetNumberOfGarbagePixels() == 5,
    "garbage: " << metrics->GetNumberOfGarbagePixels() << " pixels, expected 5");
  METRICS_CHECK(metrics->GetNumberOfReferenceGarbagePixels() == 0,
    "garbage: reference garbage " << metrics->GetNumberOfReferenceGarbagePixels());
  // Non-finite channels score as error 1: every statistic stays finite.
  METRICS_CHECK(std::isfinite(metrics->GetRMSE()) && std::isfinite(metrics->GetPSNR()) &&
      metrics->GetMaximumError() == 1.0,
    "garbage: RMSE " << metrics->GetRMSE() << ", PSNR " << metrics->GetPSNR() << ", max "
                     << metrics->GetMaximumError() << " (expected finite, max 1)");
  int pos[2];
  metrics->GetMaximumErrorPosition(pos);
  METRICS_CHECK(pos[0] == 1 && pos[1] == 1, "garbage: max at " << pos[0] << "," << pos[1]);
  // Errors: 3 x 1 (NaN, +Inf, -Inf), 1.0 (alpha 1.5), 0.51, 0.5+5e-7, 0.5+5e-7.
  const double expectSquares = 3.0 + 1.0 + 0.51 * 0.51 + 2.0 * (0.5 + 5e-7) * (0.5 + 5e-7);
  METRICS_CHECK(Near(metrics->GetRMSE(), std::sqrt(expectSquares / (256.0 * 4.0)), 1e-7),
    "garbage: RMSE " << metrics->GetRMSE() << ", expected "
                     << std::sqrt(expectSquares / (256.0 * 4.0)));
  METRICS_CHECK(metrics->GetFractionAbove4() == 7.0 / 256.0,
    "garbage: FractionAbove4 " << metrics->GetFractionAbove4() << ", expected 7/256");

  // Swapped, the garbage is the reference's.
  metrics->Compare(reference, test);
  METRICS_CHECK(
    metrics->GetNumberOfGarbagePixels() == 0 && metrics->GetNumberOfReferenceGarbagePixels() == 5,
    "swapped garbage: test " << metrics->GetNumberOfGarbagePixels() << ", reference "
                             << metrics->GetNumberOfReferenceGarbagePixels());

  // Garbage is counted over the whole image, inside or outside the footprint: a NaN on
  // black background joins the automatic footprint, and a mask that leaves it out still counts.
  auto blackReference = MakeImage(10, 10, 3, VTK_DOUBLE, 0.0);
  auto blackTest = MakeImage(10, 10, 3, VTK_DOUBLE, 0.0);
  for (int j = 2; j < 4; ++j)
  {
    for (int i = 2; i < 4; ++i)
    {
      for (int c = 0; c < 3; ++c)
      {
        Set(blackReference, i, j, c, 0.25);
        Set(blackTest, i, j, c, 0.25);
      }
    }
  }
  Set(blackTest, 8, 8, 2, nan);
  Set(blackTest, 9, 9, 0, -2.0);
  metrics->Compare(blackTest, blackReference);
  METRICS_CHECK(
    metrics->GetNumberOfGarbagePixels() == 2 && metrics->GetNumberOfFootprintPixels() == 6,
    "garbage on background: garbage " << metrics->GetNumberOfGarbagePixels() << ", footprint "
                                      << metrics->GetNumberOfFootprintPixels()
                                      << " (expected 2 and 4 + 2)");
  auto mask = MakeImage(10, 10, 1, VTK_UNSIGNED_CHAR, 0.0);
  Set(mask, 2, 2, 0, 1.0);
  metrics->SetFootprintMask(mask);
  metrics->Compare(blackTest, blackReference);
  METRICS_CHECK(metrics->GetNumberOfGarbagePixels() == 2 &&
      metrics->GetNumberOfFootprintPixels() == 1 && metrics->GetRMSE() == 0.0,
    "garbage outside the mask: garbage " << metrics->GetNumberOfGarbagePixels() << ", footprint "
                                         << metrics->GetNumberOfFootprintPixels() << ", RMSE "
                                         << metrics->GetRMSE());
  metrics->SetFootprintMask(nullptr);

  // Unsigned char cannot hold garbage.
  auto bytes = MakeImage(4, 4, 4, VTK_UNSIGNED_CHAR, 255.0);
  metrics->Compare(bytes, bytes);
  METRICS_CHECK(metrics->GetNumberOfGarbagePixels() == 0,
    "uchar garbage " << metrics->GetNumberOfGarbagePixels());
}

//------------------------------------------------------------------------------
void TestFootprint()
{
  vtkNew<vtkMedVisImageMetrics> metrics;
  // Black 10x10 RGB with a 4x4 block of 0.5; the test differs by 1/1024 at one black pixel
  // (below the default threshold 1/512: not in the footprint) and by 0.1 inside the block.
  auto reference = MakeImage(10, 10, 3, VTK_DOUBLE, 0.0);
  for (int j = 3; j < 7; ++j)
  {
    for (int i = 3; i < 7; ++i)
    {
      for (int c = 0; c < 3; ++c)
      {
        Set(reference, i, j, c, 0.5);
      }
    }
  }
  vtkNew<vtkImageData> test;
  test->DeepCopy(reference);
  Set(test, 0, 9, 1, 1.0 / 1024.0);
  Set(test, 4, 4, 0, 0.6);
  metrics->Compare(test, reference);
  METRICS_CHECK(metrics->GetNumberOfFootprintPixels() == 16,
    "default footprint: " << metrics->GetNumberOfFootprintPixels() << " pixels, expected 16");
  METRICS_CHECK(Near(metrics->GetRMSE(), 0.1 / std::sqrt(48.0), 1e-12),
    "default footprint: RMSE " << metrics->GetRMSE() << ", expected " << 0.1 / std::sqrt(48.0));
  METRICS_CHECK(metrics->GetFractionAbove1() == 1.0 / 16.0,
    "default footprint: FractionAbove1 " << metrics->GetFractionAbove1());

  // A pixel lit in the test image only (the reference black) is in the footprint.
  Set(test, 9, 0, 2, 3.0 / 512.0);
  metrics->Compare(test, reference);
  METRICS_CHECK(metrics->GetNumberOfFootprintPixels() == 17,
    "lit in the test only: footprint " << metrics->GetNumberOfFootprintPixels() << ", expected 17");

  // Threshold 0: every nonzero pixel counts, the 1/1024 one too.
  metrics->SetBackgroundThreshold(0.0);
  metrics->Compare(test, reference);
  METRICS_CHECK(metrics->GetNumberOfFootprintPixels() == 18,
    "threshold 0: footprint " << metrics->GetNumberOfFootprintPixels() << ", expected 18");
  metrics->SetBackgroundThreshold(2.0);
  METRICS_CHECK(metrics->GetBackgroundThreshold() == 1.0, "threshold not clamped to 1");
  metrics->SetBackgroundThreshold(1.0 / 512.0);

  // A mask: exactly its nonzero pixels, black or not, error or not.
  auto mask = MakeImage(10, 10, 1, VTK_UNSIGNED_CHAR, 0.0);
  Set(mask, 4, 4, 0, 255.0); // the 0.1 error
  Set(mask, 5, 5, 0, 1.0);   // no error
  Set(mask, 0, 9, 0, 7.0);   // black, 1/1024 error
  Set(mask, 1, 1, 0, 1.0);   // black both
  metrics->SetFootprintMask(mask);
  METRICS_CHECK(metrics->GetFootprintMask() == mask, "GetFootprintMask is not the mask set");
  METRICS_CHECK(metrics->Compare(test, reference) == 1, "mask: Compare failed");
  std::cout << "mask: " << metrics->GetSummary() << "\n";
  METRICS_CHECK(metrics->GetNumberOfFootprintPixels() == 4,
    "mask: footprint " << metrics->GetNumberOfFootprintPixels() << ", expected 4");
  METRICS_CHECK(metrics->GetFractionAbove1() == 0.25 && metrics->GetFractionAbove4() == 0.25,
    "mask: fractions " << metrics->GetFractionAbove1() << " " << metrics->GetFractionAbove4());
  const double expect = std::sqrt((0.01 + 1.0 / (1024.0 * 1024.0)) / 12.0);
  METRICS_CHECK(Near(metrics->GetRMSE(), expect, 1e-12),
    "mask: RMSE " << metrics->GetRMSE() << ", expected " << expect);
  // A mask excluding the error: nothing wrong.
  Set(mask, 4, 4, 0, 0.0);
  Set(mask, 0, 9, 0, 0.0);
  mask->Modified();
  metrics->Compare(test, reference);
  METRICS_CHECK(metrics->GetNumberOfFootprintPixels() == 2 && metrics->GetRMSE() == 0.0,
    "mask without the errors: footprint " << metrics->GetNumberOfFootprintPixels() << ", RMSE "
                                          << metrics->GetRMSE());
  metrics->SetFootprintMask(nullptr);
  metrics->Compare(test, reference);
  METRICS_CHECK(metrics->GetNumberOfFootprintPixels() == 17,
    "mask removed: footprint " << metrics->GetNumberOfFootprintPixels() << ", expected 17");

  // RGB against RGBA compares RGB only; RGBA against RGBA compares alpha too (and alpha alone
  // puts a pixel in the footprint).
  auto rgba = MakeImage(6, 6, 4, VTK_FLOAT, 0.0);
  auto rgbaOther = MakeImage(6, 6, 4, VTK_FLOAT, 0.0);
  auto rgb = MakeImage(6, 6, 3, VTK_FLOAT, 0.0);
  Set(rgba, 1, 1, 0, 0.5);
  Set(rgbaOther, 1, 1, 0, 0.5);
  Set(rgb, 1, 1, 0, 0.5);
  Set(rgba, 2, 2, 3, 0.75); // alpha only
  Set(rgba, 1, 1, 3, 1.0);
  metrics->Compare(rgba, rgb);
  METRICS_CHECK(metrics->GetNumberOfComparedComponents() == 3 &&
      metrics->GetNumberOfFootprintPixels() == 1 && metrics->GetRMSE() == 0.0,
    "RGBA vs RGB: " << metrics->GetNumberOfComparedComponents() << " components, footprint "
                    << metrics->GetNumberOfFootprintPixels() << ", RMSE " << metrics->GetRMSE());
  metrics->Compare(rgba, rgbaOther);
  int pos[2];
  metrics->GetMaximumErrorPosition(pos);
  METRICS_CHECK(metrics->GetNumberOfComparedComponents() == 4 &&
      metrics->GetNumberOfFootprintPixels() == 2 && metrics->GetMaximumError() == 1.0 &&
      pos[0] == 1 && pos[1] == 1,
    "RGBA vs RGBA: " << metrics->GetNumberOfComparedComponents() << " components, footprint "
                     << metrics->GetNumberOfFootprintPixels() << ", max "
                     << metrics->GetMaximumError() << " at " << pos[0] << "," << pos[1]);

  // Extents that start elsewhere: pixels matched from the extent's start, positions relative.
  auto shifted = MakeImage(20, 10, 3, VTK_UNSIGNED_CHAR, 100.0);
  shifted->SetExtent(30, 49, 5, 14, 0, 0);
  shifted->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  auto plain = PerturbTest();
  {
    vtkDataArray* from = plain->GetPointData()->GetScalars();
    vtkDataArray* to = shifted->GetPointData()->GetScalars();
    for (vtkIdType i = 0; i < from->GetNumberOfValues(); ++i)
    {
      to->SetVariantValue(i, from->GetVariantValue(i));
    }
  }
  METRICS_CHECK(metrics->Compare(shifted, PerturbReference()) == 1, "shifted extent: failed");
  CheckPerturbation("shifted extent", metrics, 1e-15);
}

//------------------------------------------------------------------------------
// Scored pixels (a reference that traced only some pixels): the others are left out of the
// footprint, the errors and the reference's garbage count, not of the test image's garbage count.
void TestScoredPixels()
{
  vtkNew<vtkMedVisImageMetrics> metrics;
  METRICS_CHECK(metrics->GetScoredPixels() == nullptr, "scored pixels set by default");
  auto reference = MakeImage(8, 8, 4, VTK_FLOAT, 0.5);
  vtkNew<vtkImageData> test;
  test->DeepCopy(reference);
  Set(test, 1, 1, 0, 0.9);                                           // an error of 0.4 at (1, 1)
  Set(reference, 2, 2, 1, std::numeric_limits<double>::quiet_NaN()); // reference garbage
  Set(test, 3, 3, 2, std::numeric_limits<double>::infinity());       // test garbage
  auto scored = MakeImage(8, 8, 1, VTK_UNSIGNED_CHAR, 1.0);
  for (const int at : { 1, 2, 3 })
  {
    Set(scored, at, at, 0, 0.0);
  }
  metrics->SetScoredPixels(scored);
  METRICS_CHECK(metrics->GetScoredPixels() == scored, "GetScoredPixels is not the mask set");
  METRICS_CHECK(metrics->Compare(test, reference) == 1, "scored pixels: Compare failed");
  std::cout << "scored pixels: " << metrics->GetSummary() << "\n";
  METRICS_CHECK(metrics->GetNumberOfFootprintPixels() == 61,
    "scored pixels: footprint " << metrics->GetNumberOfFootprintPixels() << ", expected 61");
  METRICS_CHECK(metrics->GetRMSE() == 0.0 && metrics->GetNumberOfReferenceGarbagePixels() == 0,
    "scored pixels: RMSE " << metrics->GetRMSE() << ", reference garbage "
                           << metrics->GetNumberOfReferenceGarbagePixels() << ", expected 0 and 0");
  METRICS_CHECK(metrics->GetNumberOfGarbagePixels() == 1,
    "scored pixels: the test image's garbage outside them is not counted ("
      << metrics->GetNumberOfGarbagePixels() << ")");
  // The error scored again: it counts, among the footprint of the scored pixels.
  Set(scored, 1, 1, 0, 1.0);
  scored->Modified();
  metrics->Compare(test, reference);
  METRICS_CHECK(
    metrics->GetNumberOfFootprintPixels() == 62 && Near(metrics->GetMaximumError(), 0.4, 1e-6),
    "error scored: footprint " << metrics->GetNumberOfFootprintPixels() << ", max "
                               << metrics->GetMaximumError());
  // A mask of the wrong size or type: a failure with a message.
  vtkNew<medvistest::ErrorObserver> errors;
  errors->Watch(metrics);
  metrics->SetScoredPixels(MakeImage(4, 8, 1, VTK_UNSIGNED_CHAR, 1.0));
  METRICS_CHECK(metrics->Compare(test, reference) == 0 && errors->Errors == 1,
    "a scored-pixel mask of the wrong size was accepted");
  metrics->SetScoredPixels(MakeImage(8, 8, 1, VTK_FLOAT, 1.0));
  METRICS_CHECK(metrics->Compare(test, reference) == 0 && errors->Errors == 2,
    "a float scored-pixel mask was accepted");
  metrics->SetScoredPixels(nullptr);
  metrics->Compare(test, reference);
  METRICS_CHECK(metrics->GetNumberOfFootprintPixels() == 64,
    "scored pixels removed: footprint " << metrics->GetNumberOfFootprintPixels());
}

//------------------------------------------------------------------------------
void TestBadInput()
{
  vtkNew<vtkMedVisImageMetrics> metrics;
  vtkNew<medvistest::ErrorObserver> errors;
  errors->Watch(metrics);
  auto good = MakeImage(16, 16, 3, VTK_UNSIGNED_CHAR, 10.0);

  struct Case
  {
    const char* What;
    vtkSmartPointer<vtkImageData> Test, Reference, Mask;
    const char* Expect; // a word of the error text
  };
  auto threeD = vtkSmartPointer<vtkImageData>::New();
  threeD->SetDimensions(16, 16, 2);
  threeD->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  auto noScalars = vtkSmartPointer<vtkImageData>::New();
  noScalars->SetDimensions(16, 16, 1);
  const Case cases[] = {
    { "null test", nullptr, good, nullptr, "null" },
    { "null reference", good, nullptr, nullptr, "null" },
    { "narrower", MakeImage(15, 16, 3, VTK_UNSIGNED_CHAR, 10.0), good, nullptr, "size" },
    { "shorter", good, MakeImage(16, 15, 3, VTK_UNSIGNED_CHAR, 10.0), nullptr, "size" },
    { "short scalars", MakeImage(16, 16, 3, VTK_SHORT, 10.0), good, nullptr, "type" },
    { "int reference", good, MakeImage(16, 16, 3, VTK_INT, 10.0), nullptr, "type" },
    { "one component", MakeImage(16, 16, 1, VTK_FLOAT, 0.5), good, nullptr, "components" },
    { "two components", good, MakeImage(16, 16, 2, VTK_FLOAT, 0.5), nullptr, "components" },
    { "3D image", threeD, good, nullptr, "3D" },
    { "no scalars", noScalars, good, nullptr, "scalars" },
    { "mask of another size", good, good, MakeImage(8, 8, 1, VTK_UNSIGNED_CHAR, 1.0), "mask" },
    { "float mask", good, good, MakeImage(16, 16, 1, VTK_FLOAT, 1.0), "mask" },
    { "RGB mask", good, good, MakeImage(16, 16, 3, VTK_UNSIGNED_CHAR, 1.0), "mask" },
  };
  for (const Case& c : cases)
  {
    // A successful comparison first, so that a failure is seen to reset the results.
    metrics->SetFootprintMask(nullptr);
    metrics->Compare(good, MakeImage(16, 16, 3, VTK_UNSIGNED_CHAR, 30.0));
    errors->Reset();
    metrics->SetFootprintMask(c.Mask);
    const int result = metrics->Compare(c.Test, c.Reference);
    METRICS_CHECK(result == 0, c.What << ": Compare returned " << result << ", expected 0");
    METRICS_CHECK(
      errors->Errors == 1, c.What << ": " << errors->Errors << " errors reported, expected 1");
    METRICS_CHECK(errors->LastError.find(c.Expect) != std::string::npos,
      c.What << ": error text '" << errors->LastError << "' lacks '" << c.Expect << "'");
    const std::string summary = metrics->GetSummary();
    METRICS_CHECK(
      summary.rfind("comparison failed", 0) == 0, c.What << ": summary '" << summary << "'");
    METRICS_CHECK(metrics->GetNumberOfFootprintPixels() == 0 && metrics->GetRMSE() == 0.0 &&
        metrics->GetMaximumError() == 0.0 && metrics->GetNumberOfComparedComponents() == 0,
      c.What << ": results not reset (footprint " << metrics->GetNumberOfFootprintPixels()
             << ", RMSE " << metrics->GetRMSE() << ")");
  }
  // The object works again afterwards.
  errors->Reset();
  metrics->SetFootprintMask(nullptr);
  METRICS_CHECK(metrics->Compare(PerturbTest(), PerturbReference()) == 1 && errors->Errors == 0,
    "Compare after the failures: " << errors->Errors << " errors");
  CheckPerturbation("after the failures", metrics, 1e-15);
}

//------------------------------------------------------------------------------
void TestCost()
{
  // 812x812 RGBA: a float reference against a uchar capture.
  const int n = 812;
  auto reference = MakeImage(n, n, 4, VTK_FLOAT, 0.0);
  auto test = MakeImage(n, n, 4, VTK_UNSIGNED_CHAR, 0.0);
  float* r = static_cast<float*>(reference->GetScalarPointer());
  unsigned char* t = static_cast<unsigned char*>(test->GetScalarPointer());
  for (vtkIdType p = 0; p < static_cast<vtkIdType>(n) * n; ++p)
  {
    for (int c = 0; c < 4; ++c)
    {
      const double v = ((p * 7 + c * 13) % 1000) / 999.0;
      r[4 * p + c] = static_cast<float>(v);
      t[4 * p + c] = static_cast<unsigned char>(std::lround(v * 255.0));
    }
  }
  vtkNew<vtkMedVisImageMetrics> metrics;
  const auto start = std::chrono::steady_clock::now();
  metrics->Compare(test, reference);
  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << "812x812 RGBA uchar vs float: " << seconds << " s; " << metrics->GetSummary()
            << "\n";
  METRICS_CHECK(seconds < 2.0, "812x812 took " << seconds << " s");
  // Rounding to uchar: at most half a level off.
  METRICS_CHECK(
    metrics->GetMaximumError() <= 0.5 / 255.0 + 1e-7 && metrics->GetFractionAbove1() == 0.0,
    "quantisation: max " << metrics->GetMaximumError() << ", FractionAbove1 "
                         << metrics->GetFractionAbove1());
}
}

int TestMedVisImageMetrics(int, char*[])
{
  TestIdentical();
  TestPerturbation();
  TestTypeEquivalence();
  TestGarbage();
  TestFootprint();
  TestScoredPixels();
  TestBadInput();
  TestCost();
  std::cout << "TestMedVisImageMetrics: " << Checks << " checks, " << Failures << " failed\n";
  return Failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}

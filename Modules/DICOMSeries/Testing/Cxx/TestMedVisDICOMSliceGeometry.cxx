// Unit tests of the DICOM reader's geometry step (Private/vtkMedVisDICOMSliceGeometry): sorting
// along the normal, duplicates, uneven spacing and its resampling plan, gantry tilt measured from
// positions and orientation, reversed normals, single slices and the summary line. Pure
// computation on hand-built headers: no file, no DCMTK.
#include "MedVisDICOMStepTest.h"
#include "Private/vtkMedVisDICOMSliceGeometry.h"

#include <cmath>
#include <string>
#include <vector>

namespace
{
using namespace medvis::dicom;
using medvisdicom::Contains;

struct Stack
{
  std::vector<FileHeader> Headers;
  std::vector<Frame> Frames;
};

// One single-frame file per position, orientation `o`, 5 columns x 6 rows, PixelSpacing 0.8\0.5.
Stack Make(const std::vector<std::vector<double>>& positions, const double o[6] = nullptr,
  const std::vector<std::string>& sops = {})
{
  static const double axial[6] = { 1, 0, 0, 0, 1, 0 };
  Stack s;
  for (size_t f = 0; f < positions.size(); ++f)
  {
    FileHeader h;
    h.Path = "file" + std::to_string(f);
    h.SOPInstanceUID = f < sops.size() ? sops[f] : "1.2.3." + std::to_string(f);
    h.Kind = FileKind::Image;
    h.Columns = 5;
    h.Rows = 6;
    h.PixelSpacing[0] = 0.8;
    h.PixelSpacing[1] = 0.5;
    std::copy(o ? o : axial, (o ? o : axial) + 6, h.Orientation);
    Frame fr;
    fr.File = static_cast<int>(f);
    std::copy(positions[f].begin(), positions[f].end(), fr.Position);
    h.Frames.push_back(fr);
    s.Headers.push_back(h);
    s.Frames.push_back(fr);
  }
  return s;
}

bool Compute(SliceGeometry& g, Stack& s)
{
  return g.Compute(s.Headers[0], s.Headers, s.Frames);
}

// Exactly one warning, containing `warning`, and the summary line `summary`.
void CheckMessages(medvisdicom::StepChecker& check, const SliceGeometry& g,
  const std::string& warning, const std::string& summary, const std::string& what)
{
  check(g.Warnings.size() == 1 && Contains(g.Warnings[0], warning),
    what + ": one warning with '" + warning + "'");
  check(g.Summary == summary, what + ": summary '" + g.Summary + "'");
}
}

int TestMedVisDICOMSliceGeometry(int, char*[])
{
  medvisdicom::StepChecker check;

  // Shuffled positions come out sorted along the normal, whatever the file order.
  {
    Stack s = Make({ { 0, 0, 4 }, { 0, 0, 0 }, { 0, 0, 2 }, { 0, 0, 8 }, { 0, 0, 6 } });
    SliceGeometry g;
    check(Compute(g, s), "shuffled: computed (" + g.Error + ")");
    const int files[5] = { 1, 2, 0, 4, 3 };
    int compared = 0;
    for (int k = 0; k < 5 && k < static_cast<int>(s.Frames.size()); ++k, ++compared)
    {
      check(s.Frames[k].File == files[k],
        "shuffled: slice " + std::to_string(k) + " is file " + std::to_string(s.Frames[k].File) +
          ", expected " + std::to_string(files[k]));
      check.Near(s.Frames[k].Projection, 2.0 * k, 1e-12,
        "shuffled: projection of slice " + std::to_string(k));
    }
    check(compared == 5, "shuffled: 5 slices compared");
    check.Near(g.SliceSpacing, 2.0, 1e-12, "shuffled: slice spacing");
    check(!g.UnevenSpacing && !g.GantryTiltDetected && !g.Resample && !g.CorrectTilt,
      "shuffled: even, untilted, nothing to correct");
    check(g.Dimensions[0] == 5 && g.Dimensions[1] == 6 && g.Dimensions[2] == 5,
      "shuffled: dimensions 5x6x5");
    // PixelSpacing is (between rows, between columns): x uses the second value.
    check.Near(g.Spacing[0], 0.5, 0, "shuffled: x spacing");
    check.Near(g.Spacing[1], 0.8, 0, "shuffled: y spacing");
    check.Near(g.Spacing[2], 2.0, 1e-12, "shuffled: z spacing");
    check.Near(g.Origin[2], 0.0, 0, "shuffled: origin is the lowest slice");
    check(g.Summary.empty(), "shuffled: no summary ('" + g.Summary + "')");
    check(g.Warnings.empty(), "shuffled: no warning");
    check.Near(g.MinimumSliceGap, 2.0, 1e-12, "shuffled: smallest gap");
    check.Near(g.MaximumSliceGap, 2.0, 1e-12, "shuffled: largest gap");
  }

  // Reversed normal (column direction -y): the normal is -z, so the highest z comes first.
  {
    const double o[6] = { 1, 0, 0, 0, -1, 0 };
    Stack s = Make({ { 0, 0, 0 }, { 0, 0, 3 }, { 0, 0, 6 } }, o);
    SliceGeometry g;
    check(Compute(g, s), "reversed: computed (" + g.Error + ")");
    check.Near(g.Normal[2], -1.0, 1e-12, "reversed: normal z");
    check(
      s.Frames.front().File == 2 && s.Frames.back().File == 0, "reversed: z = 6 first, z = 0 last");
    check.Near(g.Origin[2], 6.0, 0, "reversed: origin z");
    check.Near(g.SliceSpacing, 3.0, 1e-12, "reversed: spacing positive");
    // Direction columns: row, column, normal.
    check(g.Direction[0] == 1 && g.Direction[4] == -1 && g.Direction[8] == -1,
      "reversed: direction matrix diag(1, -1, -1)");
  }

  // The same image twice is read once (a warning); two images at one position are an error.
  {
    Stack s =
      Make({ { 0, 0, 0 }, { 0, 0, 1 }, { 0, 0, 1 }, { 0, 0, 2 } }, nullptr, { "a", "b", "b", "c" });
    SliceGeometry g;
    check(Compute(g, s), "same image twice: computed (" + g.Error + ")");
    check(s.Frames.size() == 3, "same image twice: 3 slices left");
    check(g.Warnings.size() == 1 && Contains(g.Warnings[0], "'file2' is the same image as 'file1'"),
      "same image twice: one warning naming both files");
    Stack t = Make({ { 0, 0, 0 }, { 0, 0, 1 }, { 0, 0, 1.005 } });
    SliceGeometry h;
    check(!Compute(h, t), "two images at one position: refused");
    check(Contains(h.Error, "'file1' and 'file2' lie at the same position (1 mm along"),
      "two images at one position: error names them ('" + h.Error + "')");
    // A looser tolerance would not see them as one position: outside it they are two slices.
    Stack u = Make({ { 0, 0, 0 }, { 0, 0, 1 }, { 0, 0, 1.005 } });
    SliceGeometry loose;
    loose.Tolerance = 0.001;
    check(Compute(loose, u), "tolerance 0.001: 1 and 1.005 are two slices");
  }

  // Uneven gaps 1, 1, 2.5, 1: measured, warned, summarised; with resampling onto the median.
  {
    const std::vector<std::vector<double>> p = { { 0, 0, 0 }, { 0, 0, 1 }, { 0, 0, 2 },
      { 0, 0, 4.5 }, { 0, 0, 5.5 } };
    Stack s = Make(p);
    SliceGeometry g;
    g.SeriesUID = "9.9";
    check(Compute(g, s), "uneven: computed");
    check(g.UnevenSpacing, "uneven: detected");
    check.Near(g.SliceSpacing, 5.5 / 4, 1e-12, "uneven: mean spacing");
    check.Near(g.SpacingMaxDeviation, 2.5 - 5.5 / 4, 1e-12, "uneven: largest deviation");
    check.Near(g.MinimumSliceGap, 1.0, 1e-12, "uneven: smallest gap");
    check.Near(g.MaximumSliceGap, 2.5, 1e-12, "uneven: largest gap");
    check(!g.Resample && g.Dimensions[2] == 5, "uneven, not resampled: 5 slices");
    CheckMessages(check, g, "series 9.9: uneven slice spacing",
      "uneven slice spacing 1.0-2.5 mm not resampled (raw stack at the mean 1.375 mm)", "uneven");

    Stack r = Make(p);
    SliceGeometry rg;
    rg.ResampleToUniformSpacing = true;
    check(Compute(rg, r), "resampled: computed");
    // Median gap 1 over 5.5 mm: round(5.5) + 1 = 7 slices, 5.5 / 6 mm apart.
    check(rg.Resample && rg.OutputPositions.size() == 7 && rg.Dimensions[2] == 7,
      "resampled: 7 output slices");
    check.Near(rg.SliceSpacing, 5.5 / 6, 1e-12, "resampled: spacing");
    check.Near(rg.Spacing[2], 5.5 / 6, 1e-12, "resampled: grid spacing");
    check.Near(rg.OutputPositions.empty() ? -1.0 : rg.OutputPositions.back(), 5.5, 1e-12,
      "resampled: last output position");
    check(rg.Warnings.empty(), "resampled: no warning");
    check(rg.Summary == "resampled uneven slice spacing 1.0-2.5 mm to 0.917 mm (5 -> 7 slices)",
      "resampled: summary '" + rg.Summary + "'");

    // One tiny gap among large ones would blow the volume up: the plan keeps the slice count.
    // Median gap 0.1 over 20 mm would make 201 slices out of 5.
    Stack t = Make({ { 0, 0, 0 }, { 0, 0, 0.1 }, { 0, 0, 0.2 }, { 0, 0, 0.3 }, { 0, 0, 20 } });
    SliceGeometry tg;
    tg.ResampleToUniformSpacing = true;
    check(Compute(tg, t) && tg.OutputPositions.size() == 5,
      "tiny gaps: 5 slices kept (" + std::to_string(tg.OutputPositions.size()) + ")");
    check.Near(tg.SliceSpacing, 5.0, 1e-12, "tiny gaps: mean spacing");
  }

  // The tolerance decides "uneven" and "tilted": just above it is, just below it is not.
  {
    struct Case
    {
      const char* What;
      std::vector<std::vector<double>> Positions;
      double Tolerance;
      bool Uneven, Tilt;
      double Deviation, Shift;
    };
    const std::vector<std::vector<double>> uneven = { { 0, 0, 0 }, { 0, 0, 1 }, { 0, 0, 2.03 } };
    const std::vector<std::vector<double>> drift = { { 0, 0, 0 }, { 0.01, 0, 1 }, { 0.02, 0, 2 } };
    const std::vector<Case> cases = {
      { "gaps 1 and 1.03, tolerance 0.01", uneven, 0.01, true, false, 0.015, 0 },
      { "gaps 1 and 1.03, tolerance 0.02", uneven, 0.02, false, false, 0.015, 0 },
      { "drift 0.02 mm, tolerance 0.01", drift, 0.01, false, true, 0, 0.02 },
      { "drift 0.02 mm, tolerance 0.05", drift, 0.05, false, false, 0, 0.02 },
      { "drift 0.008 mm, tolerance 0.01", { { 0, 0, 0 }, { 0.004, 0, 1 }, { 0.008, 0, 2 } }, 0.01,
        false, false, 0, 0.008 },
    };
    int ran = 0;
    for (const Case& c : cases)
    {
      Stack st = Make(c.Positions);
      SliceGeometry g;
      g.Tolerance = c.Tolerance;
      check(Compute(g, st), std::string(c.What) + ": computed");
      check(
        g.UnevenSpacing == c.Uneven, std::string(c.What) + ": uneven " + (c.Uneven ? "yes" : "no"));
      check(
        g.GantryTiltDetected == c.Tilt, std::string(c.What) + ": tilt " + (c.Tilt ? "yes" : "no"));
      check.Near(g.SpacingMaxDeviation, c.Deviation, 1e-12, std::string(c.What) + ": deviation");
      check.Near(g.GantryTiltShift, c.Shift, 1e-12, std::string(c.What) + ": shift");
      // An angle is measured even where it stays below the tolerance.
      check(c.Shift == 0 || g.GantryTiltAngle > 0, std::string(c.What) + ": angle measured");
      ++ran;
    }
    check(ran == 5, "tolerance cases: all 5 ran");
  }

  // Gantry tilt of 20 degrees: positions drift along y (the column direction) by tan(20) per mm.
  {
    const double t = std::tan(20.0 * std::acos(-1.0) / 180.0);
    std::vector<std::vector<double>> p;
    for (int k = 0; k < 5; ++k)
    {
      p.push_back({ 0, 2.0 * k * t, 2.0 * k });
    }
    Stack s = Make(p);
    SliceGeometry g;
    g.SeriesUID = "7.7";
    check(Compute(g, s), "tilt: computed");
    check(g.GantryTiltDetected, "tilt: detected");
    check.Near(g.GantryTiltAngle, 20.0, 1e-9, "tilt: angle");
    check.Near(g.GantryTiltShift, 8.0 * t, 1e-9, "tilt: largest shift");
    check.Near(g.SliceSpacing, 2.0, 1e-12, "tilt: spacing along the normal");
    check(!g.CorrectTilt, "tilt, option off: not corrected");
    CheckMessages(check, g, "series 7.7: gantry tilt of 20",
      "gantry tilt of 20.0 deg not corrected (raw sheared stack, in-plane error up to 2.9 mm)",
      "tilt");

    Stack c = Make(p);
    SliceGeometry cg;
    cg.CorrectGantryTilt = true;
    check(Compute(cg, c) && cg.CorrectTilt && cg.Warnings.empty(), "tilt corrected: no warning");
    check(cg.Summary ==
        "corrected gantry tilt of 20.0 deg (slices shifted in-plane by up to 2.9 mm, "
        "resampled to an orthogonal 5x6x5 grid of 0.5x0.8x2 mm)",
      "tilt corrected: summary '" + cg.Summary + "'");
  }

  // Tilt measured against an oblique orientation: sagittal slices (normal along x) drifting in z.
  {
    const double o[6] = { 0, 1, 0, 0, 0, -1 }; // normal = row x column = (-1, 0, 0)
    Stack s = Make({ { 0, 0, 0 }, { -1, 0, 1 }, { -2, 0, 2 } }, o);
    SliceGeometry g;
    check(Compute(g, s), "sagittal tilt: computed");
    check.Near(g.GantryTiltAngle, 45.0, 1e-9, "sagittal tilt: 45 degrees");
    check.Near(g.SliceSpacing, 1.0, 1e-12, "sagittal tilt: spacing along the normal");
    check(s.Frames.front().File == 0, "sagittal tilt: x = 0 first (normal -x)");
  }

  // Orientation whose rows and columns are not orthogonal: an error naming the file.
  {
    const double o[6] = { 1, 0, 0, 0.5, 1, 0 };
    Stack s = Make({ { 0, 0, 0 }, { 0, 0, 1 } }, o);
    SliceGeometry g;
    check(!Compute(g, s) &&
        Contains(g.Error,
          "'file0' has an ImageOrientationPatient whose rows "
          "and columns are not orthogonal unit vectors"),
      "skewed orientation: refused ('" + g.Error + "')");
  }

  // A single slice: the spacing comes from SpacingBetweenSlices, else SliceThickness, else 1.
  {
    Stack s = Make({ { 1, 2, 3 } });
    s.Headers[0].SpacingBetweenSlices = 2.5;
    s.Headers[0].SliceThickness = 3;
    SliceGeometry a;
    check(Compute(a, s), "single slice: computed");
    check.Near(a.SliceSpacing, 2.5, 0, "single slice: SpacingBetweenSlices");
    check(a.Dimensions[2] == 1 && a.Origin[0] == 1 && a.Origin[1] == 2 && a.Origin[2] == 3,
      "single slice: one slice at its position");
    s.Headers[0].SpacingBetweenSlices = 0;
    SliceGeometry b;
    check(Compute(b, s), "single slice: computed again");
    check.Near(b.SliceSpacing, 3.0, 0, "single slice: SliceThickness");
    s.Headers[0].SliceThickness = 0;
    SliceGeometry c;
    check(Compute(c, s), "single slice: computed a third time");
    check.Near(c.SliceSpacing, 1.0, 0, "single slice: 1 mm without either");
  }

  check(FormatMillimetres(1.0) == "1.0" && FormatMillimetres(0.625) == "0.625" &&
      FormatMillimetres(2.0, true) == "2" && FormatMillimetres(-0.0001) == "0.0",
    "FormatMillimetres");
  return check.Done("TestMedVisDICOMSliceGeometry", 60);
}

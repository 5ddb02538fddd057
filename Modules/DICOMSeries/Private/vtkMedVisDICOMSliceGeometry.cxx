#include "Private/vtkMedVisDICOMSliceGeometry.h"

#include "vtkMath.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace medvis
{
namespace dicom
{
std::string FormatMillimetres(double value, bool bare)
{
  char text[64];
  std::snprintf(text, sizeof(text), "%.3f", value);
  std::string s = text;
  while (s.size() > 1 && s.back() == '0' && s[s.size() - 2] != '.')
  {
    s.pop_back();
  }
  if (bare && s.size() > 2 && s.compare(s.size() - 2, 2, ".0") == 0)
  {
    s.resize(s.size() - 2);
  }
  return s == "-0.0" ? "0.0" : s;
}

bool SliceGeometry::Compute(
  const FileHeader& first, const std::vector<FileHeader>& headers, std::vector<Frame>& frames)
{
  if (frames.empty())
  {
    this->Error = "the series has no slices";
    return false;
  }
  if (!this->Orient(first))
  {
    return false;
  }
  this->Sort(frames);
  if (!this->RemoveDuplicates(headers, frames))
  {
    return false;
  }
  const int count = static_cast<int>(frames.size());
  const Frame& f0 = frames.front();
  if (count > 1)
  {
    const std::vector<double> gaps = this->MeasureGaps(frames);
    this->MeasureTilt(frames);
    this->PlanSpacing(frames, gaps);
  }
  else
  {
    this->SliceSpacing = first.SpacingBetweenSlices > 0
      ? first.SpacingBetweenSlices
      : (first.SliceThickness > 0 ? first.SliceThickness : 1.0);
  }
  this->Dimensions[0] = first.Columns;
  this->Dimensions[1] = first.Rows;
  this->Dimensions[2] = this->Resample ? static_cast<int>(this->OutputPositions.size()) : count;
  // PixelSpacing is (between rows, between columns): x (i, along a row) uses the second value.
  this->Spacing[0] = first.PixelSpacing[1];
  this->Spacing[1] = first.PixelSpacing[0];
  this->Spacing[2] = this->SliceSpacing;
  std::copy(f0.Position, f0.Position + 3, this->Origin);
  const double meanGap =
    count > 1 ? (frames.back().Projection - f0.Projection) / (count - 1) : this->SliceSpacing;
  this->Summarize(count, meanGap);
  return true;
}

// Slice normal from the orientation: row x column (DICOM LPS, right-handed).
bool SliceGeometry::Orient(const FileHeader& first)
{
  double row[3] = { first.Orientation[0], first.Orientation[1], first.Orientation[2] };
  double col[3] = { first.Orientation[3], first.Orientation[4], first.Orientation[5] };
  if (vtkMath::Normalize(row) < 1e-6 || vtkMath::Normalize(col) < 1e-6 ||
    std::abs(vtkMath::Dot(row, col)) > 1e-3)
  {
    this->Error = "'" + first.Path +
      "' has an ImageOrientationPatient whose rows and columns are not orthogonal unit vectors";
    return false;
  }
  double* n = this->Normal;
  vtkMath::Cross(row, col, n);
  vtkMath::Normalize(n);
  for (int i = 0; i < 3; ++i)
  {
    this->Direction[3 * i + 0] = row[i];
    this->Direction[3 * i + 1] = col[i];
    this->Direction[3 * i + 2] = n[i];
  }
  return true;
}

void SliceGeometry::Sort(std::vector<Frame>& frames) const
{
  for (Frame& fr : frames)
  {
    fr.Projection = vtkMath::Dot(fr.Position, this->Normal);
  }
  std::stable_sort(frames.begin(), frames.end(),
    [](const Frame& a, const Frame& b) { return a.Projection < b.Projection; });
}

// The same image twice is dropped, two different images at one place are an error.
bool SliceGeometry::RemoveDuplicates(
  const std::vector<FileHeader>& headers, std::vector<Frame>& frames)
{
  for (size_t k = 1; k < frames.size();)
  {
    const Frame& a = frames[k - 1];
    const Frame& b = frames[k];
    if (b.Projection - a.Projection > std::max(this->Tolerance, 1e-6))
    {
      ++k;
      continue;
    }
    const FileHeader& ha = headers[a.File];
    const FileHeader& hb = headers[b.File];
    if (!ha.SOPInstanceUID.empty() && ha.SOPInstanceUID == hb.SOPInstanceUID && a.Index == b.Index)
    {
      this->Warnings.push_back("'" + hb.Path + "' is the same image as '" + ha.Path +
        "' (same SOPInstanceUID); it was read once");
      frames.erase(frames.begin() + k);
      continue;
    }
    std::ostringstream error;
    error << "'" << ha.Path << "' and '" << hb.Path << "'"
          << (a.File == b.File
                 ? " (frames " + std::to_string(a.Index) + " and " + std::to_string(b.Index) + ")"
                 : std::string())
          << " lie at the same position (" << a.Projection
          << " mm along the slice normal): duplicate slices, or a series with several "
             "images per position (time, echoes), which this reader does not split";
    this->Error = error.str();
    return false;
  }
  return true;
}

// Gaps between neighbours along the normal: smallest, largest, largest deviation from the mean.
std::vector<double> SliceGeometry::MeasureGaps(const std::vector<Frame>& frames)
{
  const int count = static_cast<int>(frames.size());
  const double mean = (frames.back().Projection - frames.front().Projection) / (count - 1);
  std::vector<double> gaps;
  for (int k = 1; k < count; ++k)
  {
    const double gap = frames[k].Projection - frames[k - 1].Projection;
    gaps.push_back(gap);
    this->MinimumSliceGap = k == 1 ? gap : std::min(this->MinimumSliceGap, gap);
    this->MaximumSliceGap = std::max(this->MaximumSliceGap, gap);
    this->SpacingMaxDeviation = std::max(this->SpacingMaxDeviation, std::abs(gap - mean));
  }
  this->UnevenSpacing = this->SpacingMaxDeviation > this->Tolerance;
  this->SliceSpacing = mean;
  return gaps;
}

// In-plane drift of the positions: a sheared (gantry-tilted) stack.
void SliceGeometry::MeasureTilt(const std::vector<Frame>& frames)
{
  const double* n = this->Normal;
  const Frame& f0 = frames.front();
  const Frame& fn = frames.back();
  double drift = 0.0;
  for (const Frame& fr : frames)
  {
    double d[3];
    vtkMath::Subtract(fr.Position, f0.Position, d);
    const double along = vtkMath::Dot(d, n);
    for (int i = 0; i < 3; ++i)
    {
      d[i] -= along * n[i];
    }
    drift = std::max(drift, vtkMath::Norm(d));
  }
  double last[3];
  vtkMath::Subtract(fn.Position, f0.Position, last);
  const double along = vtkMath::Dot(last, n);
  double inPlane[3] = { last[0] - along * n[0], last[1] - along * n[1], last[2] - along * n[2] };
  this->GantryTiltAngle = vtkMath::DegreesFromRadians(std::atan2(vtkMath::Norm(inPlane), along));
  this->GantryTiltDetected = drift > this->Tolerance;
  this->GantryTiltShift = drift;
  if (this->GantryTiltDetected && !this->CorrectGantryTilt)
  {
    std::ostringstream warning;
    warning << "series " << this->SeriesUID << ": gantry tilt of " << this->GantryTiltAngle
            << " degrees (sheared stack). Slices are stacked along the normal without "
               "correction, so in-plane positions are off by up to "
            << drift << " mm; CorrectGantryTiltOn() shifts them into place.";
    this->Warnings.push_back(warning.str());
  }
  this->CorrectTilt = this->GantryTiltDetected && this->CorrectGantryTilt;
}

// An uneven stack: the output positions on the median gap, or a warning that the mean is used.
void SliceGeometry::PlanSpacing(const std::vector<Frame>& frames, const std::vector<double>& gaps)
{
  if (!this->UnevenSpacing)
  {
    return;
  }
  const int count = static_cast<int>(frames.size());
  if (!this->ResampleToUniformSpacing)
  {
    std::ostringstream warning;
    warning << "series " << this->SeriesUID << ": uneven slice spacing, the gaps deviate "
            << "by up to " << this->SpacingMaxDeviation << " mm from the mean "
            << this->SliceSpacing
            << " mm used for the volume; ResampleToUniformSpacingOn() resamples "
               "onto a uniform grid.";
    this->Warnings.push_back(warning.str());
    return;
  }
  std::vector<double> sorted = gaps;
  std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
  const double median = sorted[sorted.size() / 2];
  const double extent = frames.back().Projection - frames.front().Projection;
  int slices = static_cast<int>(std::floor(extent / median + 0.5)) + 1;
  // A tiny gap among large ones would blow the volume up: fall back to the mean.
  if (slices > 4 * count)
  {
    slices = count;
  }
  this->SliceSpacing = slices > 1 ? extent / (slices - 1) : this->SliceSpacing;
  this->Resample = true;
  for (int m = 0; m < slices; ++m)
  {
    this->OutputPositions.push_back(m * this->SliceSpacing);
  }
}

// One line for applications: what the geometry options changed, or would have changed.
void SliceGeometry::Summarize(int count, double meanGap)
{
  std::string& summary = this->Summary;
  auto add = [&summary](const std::string& part)
  { summary += (summary.empty() ? "" : "; ") + part; };
  const std::string gapRange = FormatMillimetres(this->MinimumSliceGap) + "-" +
    FormatMillimetres(this->MaximumSliceGap) + " mm";
  if (this->GantryTiltDetected)
  {
    char angle[32], shift[32];
    std::snprintf(angle, sizeof(angle), "%.1f", this->GantryTiltAngle);
    std::snprintf(shift, sizeof(shift), "%.1f", this->GantryTiltShift);
    if (this->CorrectTilt)
    {
      add(std::string("corrected gantry tilt of ") + angle +
        " deg (slices shifted in-plane by up to " + shift + " mm, resampled to an orthogonal " +
        std::to_string(this->Dimensions[0]) + "x" + std::to_string(this->Dimensions[1]) + "x" +
        std::to_string(this->Dimensions[2]) + " grid of " +
        FormatMillimetres(this->Spacing[0], true) + "x" +
        FormatMillimetres(this->Spacing[1], true) + "x" +
        FormatMillimetres(this->Spacing[2], true) + " mm)");
    }
    else
    {
      add(std::string("gantry tilt of ") + angle +
        " deg not corrected (raw sheared stack, in-plane error up to " + shift + " mm)");
    }
  }
  if (this->UnevenSpacing)
  {
    if (this->Resample)
    {
      add("resampled uneven slice spacing " + gapRange + " to " +
        FormatMillimetres(this->SliceSpacing) + " mm (" + std::to_string(count) + " -> " +
        std::to_string(this->Dimensions[2]) + " slices)");
    }
    else
    {
      add("uneven slice spacing " + gapRange + " not resampled (raw stack at the mean " +
        FormatMillimetres(meanGap) + " mm)");
    }
  }
}
}
}

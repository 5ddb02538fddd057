// vtkMedVisDICOMSeriesReader on series generated at test time with DCMTK (MedVisDICOMTestWriter.h),
// one folder per quirk: shuffled names, descending positions, varying rescale, gantry tilt,
// uneven spacing, two series in one folder, multi-frame, non-DICOM files mixed in, compressed
// syntaxes, bit masking, MONOCHROME1, oblique non-square images, progress and abort.
// Most images carry the pattern HU = 100 k + 10 j + i (k = spatial slice index), so each voxel
// value says which slice, row and column it must come from.
#include "MedVisDICOMTestWriter.h"
#include "MedVisTestHelpers.h" // ErrorObserver

#include "vtkCallbackCommand.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkMatrix3x3.h"
#include "vtkMatrix4x4.h"
#include "vtkMedVisDICOMSeriesReader.h"
#include "vtkNew.h"
#include "vtkStringArray.h"

#include <algorithm>
#include <cmath>
#include <random>

namespace
{
using medvisdicom::Image;

double V(vtkImageData* im, int i, int j, int k)
{
  return im->GetScalarComponentAsDouble(i, j, k, 0);
}

// Every voxel of a stack equals the pattern of its spatial slice (HU = 100 k + 10 j + i).
bool PatternHolds(vtkImageData* im, int slices, double step = 100.0)
{
  int d[3];
  im->GetDimensions(d);
  if (d[2] != slices)
  {
    return false;
  }
  for (int k = 0; k < d[2]; ++k)
    for (int j = 0; j < d[1]; ++j)
      for (int i = 0; i < d[0]; ++i)
        if (V(im, i, j, k) != step * k + 10 * j + i)
        {
          std::cerr << "  voxel (" << i << "," << j << "," << k << ") = " << V(im, i, j, k)
                    << ", expected " << step * k + 10 * j + i << "\n";
          return false;
        }
  return true;
}

// A stack of `n` axial slices along +z, `gap` mm apart, the pattern's k = spatial index.
std::vector<Image> Stack(int n, double gap, const std::string& uid = "1.2.826.0.1.3680043.9.7777.1")
{
  std::vector<Image> stack;
  for (int k = 0; k < n; ++k)
  {
    Image im;
    im.SeriesUID = uid;
    im.Position[0] = -10;
    im.Position[1] = 20;
    im.Position[2] = 100 + k * gap;
    im.Pixels = medvisdicom::Pattern(im, k);
    im.InstanceNumber = n - k; // InstanceNumber runs backwards, as in our real CTs
    stack.push_back(im);
  }
  return stack;
}

bool WriteAll(
  const std::string& dir, const std::vector<Image>& images, const std::string& prefix = "im")
{
  bool ok = true;
  for (size_t k = 0; k < images.size(); ++k)
  {
    ok = medvisdicom::Write(dir + "/" + prefix + std::to_string(k) + ".dcm", images[k]) && ok;
  }
  return ok;
}

vtkSmartPointer<vtkMedVisDICOMSeriesReader> Read(
  const std::string& dir, medvistest::ErrorObserver* obs)
{
  auto reader = vtkSmartPointer<vtkMedVisDICOMSeriesReader>::New();
  obs->Watch(reader);
  reader->SetDirectoryName(dir.c_str());
  return reader;
}
}

int TestMedVisDICOMSeriesGenerated(int argc, char* argv[])
{
  medvisdicom::Checker check;
  const std::string root =
    medvisdicom::Folder(medvisdicom::TempRoot(argc, argv), "dicom-generated");
  vtkNew<medvistest::ErrorObserver> obs;

  // --- Shuffled file names and descending positions: order must come from IPP only.
  {
    const std::string dir = medvisdicom::Folder(root, "shuffled");
    std::vector<Image> stack = Stack(7, 2.0);
    // Names in a random order, positions descending in name order for part of them.
    std::vector<int> order = { 4, 0, 6, 2, 5, 1, 3 };
    for (size_t n = 0; n < order.size(); ++n)
    {
      check(medvisdicom::Write(dir + "/z" + std::to_string(n) + ".dcm", stack[order[n]]),
        "write shuffled");
    }
    obs->Reset();
    auto r = Read(dir, obs);
    r->Update();
    vtkImageData* im = r->GetOutput();
    check(obs->Errors == 0 && obs->Warnings == 0,
      "shuffled: no error or warning (" + obs->LastError + obs->LastWarning + ")");
    check(PatternHolds(im, 7), "shuffled: slices in spatial order");
    check(im->GetScalarType() == VTK_SHORT, "shuffled: int16 output for integer HU");
    double s[3], o[3];
    im->GetSpacing(s);
    im->GetOrigin(o);
    check(std::abs(s[0] - 0.5) < 1e-9 && std::abs(s[1] - 0.8) < 1e-9 && std::abs(s[2] - 2.0) < 1e-9,
      "shuffled: spacing x = column spacing (0.5), y = row spacing (0.8), z from positions (2)");
    check(o[0] == -10 && o[1] == 20 && o[2] == 100, "shuffled: origin = lowest slice's IPP");
    check(!r->GetUnevenSpacing() && r->GetSpacingMaxDeviation() < 1e-9, "shuffled: even spacing");
    check(r->GetNumberOfWindowPresets() == 2 && r->GetWindowCenter(1) == 300 &&
        r->GetWindowWidth(0) == 400,
      "shuffled: window presets 40/400 and 300/1500");
    check(std::string(r->GetModality()) == "CT" && std::string(r->GetPatientPosition()) == "HFS",
      "shuffled: modality and patient position");
    vtkFieldData* fd = im->GetFieldData();
    check(fd->GetAbstractArray("Modality") && fd->GetAbstractArray("WindowCenter") &&
        fd->GetAbstractArray("PatientMatrix") && fd->GetAbstractArray("SeriesInstanceUID"),
      "shuffled: metadata in field data");
    check(r->GetSortedFileNames()->GetNumberOfValues() == 7 &&
        r->GetSortedFileNames()->GetValue(0).find("z1.dcm") != std::string::npos,
      "shuffled: sorted file list starts with the lowest slice (z1.dcm)");
    // Serial decode gives the same volume.
    auto serial = Read(dir, obs);
    serial->ParallelDecodeOff();
    serial->Update();
    check(PatternHolds(serial->GetOutput(), 7), "shuffled: serial decode equals parallel decode");
  }

  // --- Varying rescale per slice (integer): values exact, output int16; slope 0 read as 1.
  {
    const std::string dir = medvisdicom::Folder(root, "rescale-int");
    std::vector<Image> stack = Stack(4, 3.0);
    // Slice 1: slope -1, intercept 2000 (stored = 2000 - HU): same HU, another rescale.
    stack[1].Slope = -1;
    stack[1].Intercept = 2000;
    for (auto& p : stack[1].Pixels)
      p = static_cast<std::uint16_t>(2000 - (p - 1024));
    // Slice 2: slope 0 (a writer's bug): read as 1 with intercept -1024.
    stack[2].Slope = 0;
    // Slice 3: intercept -1000 with stored shifted by -24: same HU, different rescale.
    stack[3].Intercept = -1000;
    for (auto& p : stack[3].Pixels)
      p = static_cast<std::uint16_t>(p - 24);
    check(WriteAll(dir, stack), "write rescale-int");
    obs->Reset();
    auto r = Read(dir, obs);
    r->Update();
    check(PatternHolds(r->GetOutput(), 4), "rescale-int: per-slice rescale applied, slope 0 as 1");
    check(r->GetRescaleVaries(), "rescale-int: RescaleVaries reported");
    check(r->GetOutput()->GetScalarType() == VTK_SHORT, "rescale-int: still int16");
  }

  // --- Non-integer slope: float output, values exact.
  {
    const std::string dir = medvisdicom::Folder(root, "rescale-float");
    std::vector<Image> stack = Stack(3, 3.0);
    for (auto& im : stack)
    {
      im.Slope = 0.5;
      im.Intercept = -512;
    }
    check(WriteAll(dir, stack), "write rescale-float");
    auto r = Read(dir, obs);
    r->Update();
    check(
      r->GetOutput()->GetScalarType() == VTK_FLOAT, "rescale-float: float output for slope 0.5");
    // HU = 0.5 (1024 + 100 k + 10 j + i) - 512 = 50 k + 5 j + 0.5 i
    check(V(r->GetOutput(), 3, 2, 1) == 50 + 10 + 1.5, "rescale-float: voxel (3,2,1) = 61.5");
  }

  // --- Gantry tilt: each slice's IPP moves +1 mm in y per 2 mm in z (26.565 degrees). Stored
  // values follow the physical row, so a corrected volume has the same value at the same (i, j).
  {
    const std::string dir = medvisdicom::Folder(root, "tilt");
    std::vector<Image> stack = Stack(5, 2.0);
    for (int k = 0; k < 5; ++k)
    {
      Image& im = stack[k];
      im.PixelSpacing[0] = 1.0; // 1 mm between rows, so a 1 mm shift is exactly one row
      im.Position[1] = 20 + k;
      im.Rows = 8;
      im.Pixels.assign(8 * 5, 0);
      for (int j = 0; j < 8; ++j)
        for (int i = 0; i < 5; ++i)
          im.Pixels[j * 5 + i] =
            static_cast<std::uint16_t>(1024 + 10 * (j + k) + i); // physical row j + k
    }
    check(WriteAll(dir, stack), "write tilt");
    obs->Reset();
    auto r = Read(dir, obs);
    r->Update();
    check(r->GetGantryTiltDetected(), "tilt: detected");
    check(std::abs(r->GetGantryTiltAngle() - 26.56505) < 1e-3,
      "tilt: angle atan(1/2) = 26.565 degrees, got " + std::to_string(r->GetGantryTiltAngle()));
    check(obs->Warnings == 1 && obs->LastWarning.find("gantry tilt") != std::string::npos,
      "tilt: one warning about the uncorrected tilt");
    check(
      V(r->GetOutput(), 2, 3, 4) == 10 * (3 + 4) + 2, "tilt: uncorrected voxel (2,3,4) as stored");
    check(std::abs(r->GetSliceSpacing() - 2.0) < 1e-9, "tilt: spacing along the normal is 2 mm");
    check(std::abs(r->GetGantryTiltShift() - 4.0) < 1e-9,
      "tilt: largest in-plane shift 4 mm, got " + std::to_string(r->GetGantryTiltShift()));
    check(std::string(r->GetGeometrySummary()) ==
        "gantry tilt of 26.6 deg not corrected (raw sheared stack, in-plane error up to 4.0 mm)",
      std::string("tilt: summary of the uncorrected tilt, got \"") + r->GetGeometrySummary() +
        "\"");
    obs->Reset();
    auto c = Read(dir, obs);
    c->CorrectGantryTiltOn();
    c->Update();
    vtkImageData* im = c->GetOutput();
    bool exact = true;
    for (int k = 0; k < 5; ++k)
      for (int j = k; j < 8; ++j)
        for (int i = 0; i < 5; ++i)
          exact = exact && V(im, i, j, k) == 10 * j + i;
    check(exact, "tilt: corrected slices agree in patient space (value 10 j + i at every k)");
    check(V(im, 1, 0, 2) == 0, "tilt: rows shifted in from outside get the minimum (0 here)");
    check(obs->Warnings == 0, "tilt: no warning when corrected");
    c->CorrectGantryTiltOff();
    c->Update();
    check(V(c->GetOutput(), 2, 3, 4) == 10 * (3 + 4) + 2,
      "tilt: correction switched off again gives the slices as stored");
    c->CorrectGantryTiltOn();
    c->Update();
    check(V(c->GetOutput(), 2, 5, 4) == 10 * 5 + 2, "tilt: and on again, corrected");
    check(std::string(c->GetGeometrySummary()) ==
        "corrected gantry tilt of 26.6 deg (slices shifted in-plane by up to 4.0 mm, resampled to "
        "an orthogonal 5x8x5 grid of 0.5x1x2 mm)",
      std::string("tilt: summary of the correction, got \"") + c->GetGeometrySummary() + "\"");
  }

  // --- Uneven spacing: a missing slice (gaps 2, 2, 4, 2).
  {
    const std::string dir = medvisdicom::Folder(root, "uneven");
    std::vector<Image> stack = Stack(5, 2.0);
    stack[3].Position[2] = 100 + 8;
    stack[4].Position[2] = 100 + 10;
    check(WriteAll(dir, stack), "write uneven");
    obs->Reset();
    auto r = Read(dir, obs);
    r->Update();
    check(r->GetUnevenSpacing(), "uneven: detected");
    check(std::abs(r->GetSpacingMaxDeviation() - 1.5) < 1e-9,
      "uneven: max deviation |4 - 2.5| = 1.5 mm, got " +
        std::to_string(r->GetSpacingMaxDeviation()));
    check(obs->Warnings == 1 && obs->LastWarning.find("uneven") != std::string::npos,
      "uneven: one warning");
    check(
      std::abs(r->GetSliceSpacing() - 2.5) < 1e-9, "uneven: mean spacing 2.5 without resampling");
    check(r->GetMinimumSliceGap() == 2.0 && r->GetMaximumSliceGap() == 4.0, "uneven: gaps 2..4 mm");
    check(std::string(r->GetGeometrySummary()) ==
        "uneven slice spacing 2.0-4.0 mm not resampled (raw stack at the mean 2.5 mm)",
      std::string("uneven: summary without resampling, got \"") + r->GetGeometrySummary() + "\"");
    auto u = Read(dir, obs);
    u->ResampleToUniformSpacingOn();
    u->Update();
    int d[3];
    u->GetOutput()->GetDimensions(d);
    check(d[2] == 6 && std::abs(u->GetOutput()->GetSpacing()[2] - 2.0) < 1e-9,
      "uneven: resampled onto 6 slices of 2 mm");
    check(V(u->GetOutput(), 1, 1, 3) == 250 + 11,
      "uneven: interpolated slice at z=6 is the mean of z=4 and z=8 (261)");
    check(V(u->GetOutput(), 1, 1, 5) == 400 + 11 && V(u->GetOutput(), 1, 1, 2) == 200 + 11,
      "uneven: original slices kept");
    check(std::string(u->GetGeometrySummary()) ==
        "resampled uneven slice spacing 2.0-4.0 mm to 2.0 mm (5 -> 6 slices)",
      std::string("uneven: summary of the resampling, got \"") + u->GetGeometrySummary() + "\"");
    // The same reader with the option off again (an application's "raw" switch), then on.
    u->ResampleToUniformSpacingOff();
    u->Update();
    u->GetOutput()->GetDimensions(d);
    check(d[2] == 5 && std::abs(u->GetOutput()->GetSpacing()[2] - 2.5) < 1e-9 &&
        V(u->GetOutput(), 1, 1, 3) == 300 + 11,
      "uneven: resampling switched off again gives the 5 slices as stored, got " +
        std::to_string(d[2]));
    u->ResampleToUniformSpacingOn();
    u->Update();
    u->GetOutput()->GetDimensions(d);
    check(d[2] == 6 && V(u->GetOutput(), 1, 1, 3) == 250 + 11, "uneven: and on again, 6 slices");
  }

  // --- Two series in one folder: the larger by default, the other by UID or index.
  {
    const std::string dir = medvisdicom::Folder(root, "two-series");
    check(WriteAll(dir, Stack(5, 2.0, "1.2.826.0.1.3680043.9.7777.10"), "a"), "write a");
    std::vector<Image> b = Stack(3, 1.0, "1.2.826.0.1.3680043.9.7777.20");
    for (auto& im : b)
      im.Description = "second";
    check(WriteAll(dir, b, "b"), "write b");
    obs->Reset();
    auto r = Read(dir, obs);
    r->Update();
    check(r->GetNumberOfSeries() == 2, "two-series: two series listed");
    check(r->GetOutput()->GetDimensions()[2] == 5, "two-series: the larger is the default");
    int second = std::string(r->GetSeriesUID(0)) == "1.2.826.0.1.3680043.9.7777.20" ? 0 : 1;
    check(r->GetSeriesNumberOfSlices(second) == 3 &&
        std::string(r->GetSeriesDescriptionOf(second)) == "second" &&
        std::string(r->GetSeriesModality(second)) == "CT" && r->GetSeriesColumns(second) == 5 &&
        r->GetSeriesRows(second) == 6,
      "two-series: list gives slices, description, modality, size");
    r->SetSeriesInstanceUID("1.2.826.0.1.3680043.9.7777.20");
    r->Update();
    check(r->GetOutput()->GetDimensions()[2] == 3 &&
        std::abs(r->GetOutput()->GetSpacing()[2] - 1.0) < 1e-9,
      "two-series: SetSeriesInstanceUID picks the other");
    check(std::string(r->GetSeriesDescription()) == "second", "two-series: its description");
    check(obs->Errors == 0, "two-series: no error");
  }

  // --- Multi-frame enhanced CT: one file, 4 frames with descending positions.
  {
    const std::string dir = medvisdicom::Folder(root, "multiframe");
    Image im;
    im.Rows = 6;
    im.Columns = 5;
    std::vector<std::vector<double>> positions;
    for (int f = 0; f < 4; ++f)
    {
      const int k = 3 - f; // frame 0 is the top slice
      positions.push_back({ -10.0, 20.0, 50.0 + 1.5 * k });
      std::vector<std::uint16_t> p = medvisdicom::Pattern(im, k);
      im.Pixels.insert(im.Pixels.end(), p.begin(), p.end());
    }
    check(medvisdicom::WriteEnhanced(dir + "/enhanced.dcm", im, positions), "write enhanced");
    obs->Reset();
    auto r = Read(dir, obs);
    r->Update();
    check(obs->Errors == 0, "multiframe: no error (" + obs->LastError + ")");
    check(PatternHolds(r->GetOutput(), 4), "multiframe: 4 frames in spatial order");
    check(std::abs(r->GetOutput()->GetSpacing()[2] - 1.5) < 1e-9 &&
        r->GetOutput()->GetOrigin()[2] == 50.0,
      "multiframe: spacing 1.5 and origin from the per-frame positions");
    check(r->GetSeriesNumberOfSlices(0) == 4, "multiframe: 4 slices listed");
    // The same enhanced file, RLE compressed.
    im.Transfer = EXS_RLELossless;
    const std::string rle = medvisdicom::Folder(root, "multiframe-rle");
    check(medvisdicom::WriteEnhanced(rle + "/enhanced.dcm", im, positions), "write enhanced rle");
    auto c = Read(rle, obs);
    c->Update();
    check(PatternHolds(c->GetOutput(), 4), "multiframe-rle: RLE multi-frame frames decoded");
  }

  // --- Non-DICOM files mixed in: skipped with one warning that counts them.
  {
    const std::string dir = medvisdicom::Folder(root, "mixed-files");
    check(WriteAll(dir, Stack(3, 2.0)), "write mixed");
    std::ofstream(dir + "/notes.txt") << "not an image\n";
    std::ofstream(dir + "/thumb.png", std::ios::binary) << "\x89PNG\r\n\x1a\n0000000000000000";
    std::ofstream(dir + "/empty.dat");
    obs->Reset();
    auto r = Read(dir, obs);
    r->Update();
    check(r->GetNumberOfSkippedFiles() == 3, "mixed-files: 3 files skipped");
    check(obs->Warnings == 1 &&
        obs->LastWarning.find("skipped 3 file(s) that are not DICOM") != std::string::npos,
      "mixed-files: exactly one warning that counts them: " + obs->LastWarning);
    check(PatternHolds(r->GetOutput(), 3), "mixed-files: the series is read");
  }

  // --- Compressed transfer syntaxes on signed data with negative values: exact.
  {
    const E_TransferSyntax syntaxes[] = { EXS_JPEGProcess14SV1, EXS_JPEGProcess14, EXS_RLELossless,
      EXS_JPEGLSLossless };
    for (E_TransferSyntax ts : syntaxes)
    {
      const std::string name = std::string("compressed-") + DcmXfer(ts).getXferID();
      const std::string dir = medvisdicom::Folder(root, name);
      std::vector<Image> stack = Stack(3, 2.0);
      for (int k = 0; k < 3; ++k)
      {
        Image& im = stack[k];
        im.Transfer = ts;
        im.BitsStored = 16;
        im.HighBit = 15;
        im.PixelRepresentation = 1;
        im.Intercept = 0;
        for (int p = 0; p < im.Rows * im.Columns; ++p)
        {
          const int hu = 100 * k + 10 * (p / im.Columns) + p % im.Columns;
          im.Pixels[p] =
            static_cast<std::uint16_t>(static_cast<std::int16_t>(p % 2 ? hu : -hu - 2000));
        }
      }
      check(WriteAll(dir, stack), "write " + name);
      obs->Reset();
      auto r = Read(dir, obs);
      r->Update();
      vtkImageData* im = r->GetOutput();
      bool exact = im->GetDimensions()[2] == 3;
      for (int k = 0; exact && k < 3; ++k)
        for (int j = 0; j < 6; ++j)
          for (int i = 0; i < 5; ++i)
          {
            const int hu = 100 * k + 10 * j + i;
            exact = exact && V(im, i, j, k) == ((j * 5 + i) % 2 ? hu : -hu - 2000);
          }
      check(exact && obs->Errors == 0,
        name + ": signed values decoded exactly (" + obs->LastError + ")");
      check(std::string(r->GetTransferSyntaxUID()) == DcmXfer(ts).getXferID(),
        name + ": transfer syntax reported");
    }
  }

  // --- JPEG baseline (lossy, 8 bit): decoded, close to the original.
  {
    const std::string dir = medvisdicom::Folder(root, "jpeg-baseline");
    std::vector<Image> stack = Stack(2, 2.0);
    for (int k = 0; k < 2; ++k)
    {
      Image& im = stack[k];
      im.Rows = im.Columns = 16;
      im.BitsAllocated = im.BitsStored = 8;
      im.HighBit = 7;
      im.Intercept = 0;
      im.Transfer = EXS_JPEGProcess1;
      im.Pixels.assign(256, 0);
      for (int p = 0; p < 256; ++p)
        im.Pixels[p] = static_cast<std::uint16_t>(60 + 4 * (p % 16) + 2 * (p / 16) + 20 * k);
    }
    check(WriteAll(dir, stack), "write jpeg-baseline");
    auto r = Read(dir, obs);
    r->Update();
    double worst = 0;
    vtkImageData* im = r->GetOutput();
    for (int k = 0; k < 2; ++k)
      for (int j = 0; j < 16; ++j)
        for (int i = 0; i < 16; ++i)
          worst = std::max(worst, std::abs(V(im, i, j, k) - (60 + 4 * i + 2 * j + 20 * k)));
    check(im->GetDimensions()[2] == 2 && worst <= 6,
      "jpeg-baseline: lossy 8-bit within 6 of the original, worst " + std::to_string(worst));
  }

  // --- BitsStored masking (garbage above HighBit), 12-bit signed sign extension, MONOCHROME1.
  {
    const std::string dir = medvisdicom::Folder(root, "bits");
    std::vector<Image> stack = Stack(2, 2.0);
    for (auto& im : stack)
      for (auto& p : im.Pixels)
        p = static_cast<std::uint16_t>(p | 0xF000); // overlay bits
    check(WriteAll(dir, stack), "write bits");
    auto r = Read(dir, obs);
    r->Update();
    check(PatternHolds(r->GetOutput(), 2), "bits: bits above HighBit masked off");

    const std::string sdir = medvisdicom::Folder(root, "signed12");
    std::vector<Image> s = Stack(2, 2.0);
    for (auto& im : s)
    {
      im.PixelRepresentation = 1;
      im.Intercept = 0;
      for (auto& p : im.Pixels)
        p = static_cast<std::uint16_t>(
          (-static_cast<int>(p - 1024) - 1) & 0x0FFF); // 12-bit two's complement
    }
    check(WriteAll(sdir, s), "write signed12");
    auto rs = Read(sdir, obs);
    rs->Update();
    check(
      V(rs->GetOutput(), 2, 3, 1) == -(100 + 30 + 2) - 1, "signed12: sign bit 11 extended (-133)");

    const std::string mdir = medvisdicom::Folder(root, "monochrome1");
    std::vector<Image> m = Stack(2, 2.0);
    for (auto& im : m)
    {
      im.Photometric = "MONOCHROME1";
      im.Intercept = 0;
    }
    check(WriteAll(mdir, m), "write monochrome1");
    auto rm = Read(mdir, obs);
    rm->Update();
    check(V(rm->GetOutput(), 2, 3, 1) == 4095 - (1024 + 132),
      "monochrome1: inverted within 12 bits (4095 - v)");
    check(
      std::string(rm->GetPhotometricInterpretation()) == "MONOCHROME1", "monochrome1: reported");
  }

  // --- Pixel padding reported; oblique, non-square image geometry.
  {
    const std::string dir = medvisdicom::Folder(root, "oblique");
    std::vector<Image> stack = Stack(3, 4.0);
    const double a = vtkMath::RadiansFromDegrees(30.0);
    // Rows along (cos a, sin a, 0), columns along (0, 0, -1): a sagittal-ish oblique plane.
    const double row[3] = { std::cos(a), std::sin(a), 0 }, col[3] = { 0, 0, -1 };
    double nrm[3];
    vtkMath::Cross(row, col, nrm);
    for (int k = 0; k < 3; ++k)
    {
      Image& im = stack[k];
      std::copy(row, row + 3, im.Orientation);
      std::copy(col, col + 3, im.Orientation + 3);
      im.Rows = 7;
      im.Columns = 4;
      im.Pixels = medvisdicom::Pattern(im, k);
      im.HasPadding = true;
      im.Padding = 0;
      for (int c = 0; c < 3; ++c)
        im.Position[c] = 5 + 4.0 * k * nrm[c];
    }
    check(WriteAll(dir, stack), "write oblique");
    auto r = Read(dir, obs);
    r->Update();
    vtkImageData* im = r->GetOutput();
    check(
      im->GetDimensions()[0] == 4 && im->GetDimensions()[1] == 7, "oblique: 4 columns x 7 rows");
    vtkMatrix3x3* d = im->GetDirectionMatrix();
    bool dirOk = true;
    for (int c = 0; c < 3; ++c)
      dirOk = dirOk && std::abs(d->GetElement(c, 0) - row[c]) < 1e-9 &&
        std::abs(d->GetElement(c, 1) - col[c]) < 1e-9 &&
        std::abs(d->GetElement(c, 2) - nrm[c]) < 1e-9;
    check(dirOk, "oblique: direction columns = row, column, normal");
    check(PatternHolds(im, 3), "oblique: slices in order along the normal");
    double p[3];
    im->TransformIndexToPhysicalPoint(3, 6, 2, p);
    double expect[3];
    for (int c = 0; c < 3; ++c)
      expect[c] = 5 + 8.0 * nrm[c] + 3 * 0.5 * row[c] + 6 * 0.8 * col[c];
    check(std::abs(p[0] - expect[0]) < 1e-9 && std::abs(p[1] - expect[1]) < 1e-9 &&
        std::abs(p[2] - expect[2]) < 1e-9,
      "oblique: index (3,6,2) maps to IPP + 3 dx row + 6 dy col + 8 n");
    vtkMatrix4x4* pm = r->GetPatientMatrix();
    check(std::abs(pm->GetElement(0, 0) - 0.5 * row[0]) < 1e-12 &&
        std::abs(pm->GetElement(2, 1) - 0.8 * col[2]) < 1e-12 && pm->GetElement(0, 3) == 5,
      "oblique: patient matrix = direction * spacing, origin");
    check(r->GetHasPixelPadding() && r->GetPixelPaddingValue() == 0 &&
        r->GetRescaledPixelPaddingValue() == -1024,
      "oblique: padding 0 reported, rescaled -1024");
  }

  // --- Progress events and abort.
  {
    const std::string dir = medvisdicom::Folder(root, "progress");
    check(WriteAll(dir, Stack(40, 1.0)), "write progress");
    auto r = Read(dir, obs);
    int events = 0;
    vtkNew<vtkCallbackCommand> progress;
    progress->SetClientData(&events);
    progress->SetCallback(
      [](vtkObject*, unsigned long, void* cd, void*) { ++*static_cast<int*>(cd); });
    r->AddObserver(vtkCommand::ProgressEvent, progress);
    r->Update();
    check(events >= 3, "progress: several ProgressEvents (" + std::to_string(events) + ")");
    auto a = Read(dir, obs);
    vtkNew<vtkCallbackCommand> abort;
    abort->SetCallback([](vtkObject* caller, unsigned long, void*, void*)
      { static_cast<vtkAlgorithm*>(caller)->SetAbortExecute(1); });
    a->AddObserver(vtkCommand::ProgressEvent, abort);
    a->Update();
    check(a->GetOutput()->GetNumberOfPoints() == 0, "abort: no volume after AbortExecute");
  }

  return check.Failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}

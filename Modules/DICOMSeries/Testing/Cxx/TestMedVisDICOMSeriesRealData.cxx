// vtkMedVisDICOMSeriesReader on the three real series of ../shared/data (-D <data folder>).
// Fails, loudly, when the data folder is missing: in this repository it is always there.
//
// How the expected values were obtained (independently of this reader), DCMTK 3.6.7:
// - geometry: `dcmdump +P 0020,0032 +P 0020,0037 +P 0028,0030 <file>` on the first and last
//   file of each series (and the series README.md tables, checked the same way);
// - voxel values: `dcmdump +W <dir> <file>` wrote each file's raw PixelData (the chest CT after
//   `dcmdjpeg <file> <dec>`), read with numpy as little-endian uint16/int16, shape (rows, cols),
//   value at [row, col]; HU = stored * slope + intercept from dcmdump's RescaleSlope/Intercept;
// - HU range: min/max over all files' raw PixelData the same way, then rescaled.
// Slice index k: whole-body CT file 1-NNN lies at z = -798 - 2.5 (NNN - 1), so k = 269 - NNN;
// chest CT file 1-NNN at z = -31.75 - 1.25 (NNN - 1), k = 255 - NNN; MR file 1-NN, k = NN - 1.
#include "MedVisDICOMTestWriter.h" // Checker
#include "MedVisTestHelpers.h"     // ErrorObserver

#include "vtkImageData.h"
#include "vtkMatrix3x3.h"
#include "vtkMedVisDICOMSeriesReader.h"
#include "vtkNew.h"
#include "vtkStringArray.h"

#include <cmath>
#include <filesystem>

namespace
{
struct Voxel
{
  int I, J, K; // column, row, sorted slice
  double HU;
  const char* How;
};

struct Expected
{
  const char* Folder;
  int Dims[3];
  double Spacing[3];
  double Origin[3];
  double Direction[9]; // row-major 3x3, columns = row dir, column dir, normal
  double Range[2];
  int Type;
  const char* Modality;
  std::vector<Voxel> Voxels;
};
}

int TestMedVisDICOMSeriesRealData(int argc, char* argv[])
{
  std::string data;
  for (int i = 1; i + 1 < argc; ++i)
  {
    if (std::string(argv[i]) == "-D")
    {
      data = argv[i + 1];
    }
  }
  if (data.empty() || !std::filesystem::is_directory(data + "/ct-wholebody-tcga-thca"))
  {
    std::cerr << "SKIPPED: the real DICOM data was not found at '" << data
              << "' (MEDVIS_DATA_DIR, passed with -D): reported as skipped, not passed.\n";
    return 125;
  }
  medvisdicom::Checker check;

  // MR normal = row x column of IOP 0.99808053354361\0.01024095353456\0.06107676671215\
  // -1.68246e-11\0.98623243279598\-0.1653650159536 (from dcmdump of 1-01.dcm).
  const double r[3] = { 0.99808053354361, 0.01024095353456, 0.06107676671215 };
  const double c[3] = { -1.68246e-11, 0.98623243279598, -0.1653650159536 };
  double n[3];
  vtkMath::Cross(r, c, n);
  vtkMath::Normalize(n);

  std::vector<Expected> cases = {
    { "ct-wholebody-tcga-thca", { 512, 512, 269 }, { 0.9765625, 0.9765625, 2.5 },
      { -249.51171875, -465.51171875, -1468 }, // IPP of 1-269.dcm (the lowest slice)
      { 1, 0, 0, 0, 1, 0, 0, 0, 1 }, { 0 - 1024, 4091 - 1024 }, VTK_SHORT, "CT",
      { { 256, 256, 134, 1041 - 1024, "1-135.dcm raw[256,256] = 1041" },
        { 300, 100, 134, 15 - 1024, "1-135.dcm raw[100,300] = 15" },
        { 250, 200, 268, 1861 - 1024, "1-001.dcm raw[200,250] = 1861" },
        { 130, 160, 268, 26 - 1024, "1-001.dcm raw[160,130] = 26" } } },
    { "ct-chest-midrc-ricord-1a", { 512, 512, 255 }, { 0.703125, 0.703125, 1.25 },
      { -192.2, -180.0, -349.25 }, // IPP of 1-255.dcm
      { 1, 0, 0, 0, 1, 0, 0, 0, 1 }, { -2000 - 1024, 2881 - 1024 }, VTK_SHORT, "CT",
      { { 256, 256, 127, 1076 - 1024, "1-128.dcm (dcmdjpeg) raw[256,256] = 1076" },
        { 300, 100, 127, 138 - 1024, "1-128.dcm raw[100,300] = 138" },
        { 250, 200, 254, 914 - 1024, "1-001.dcm raw[200,250] = 914" },
        { 0, 0, 254, -2000 - 1024, "1-001.dcm raw[0,0] = -2000 (padding)" } } },
    { "mr-brain-t1post-btp", { 260, 320, 24 }, { 0.6875, 0.6875, 6.5 },
      { -83.300318105973, -115.80639758755, -61.452879924303 }, // IPP of 1-01.dcm
      { r[0], c[0], n[0], r[1], c[1], n[1], r[2], c[2], n[2] }, { 0, 2505 }, VTK_SHORT, "MR",
      { { 256, 256, 12, 12, "1-13.dcm raw[256,256] = 12 (no rescale tags: slope 1, intercept 0)" },
        { 259, 100, 12, 1, "1-13.dcm raw[100,259] = 1" },
        { 130, 160, 12, 439, "1-13.dcm raw[160,130] = 439" },
        { 250, 200, 0, 1448, "1-01.dcm raw[200,250] = 1448" } } },
  };

  for (const Expected& e : cases)
  {
    const std::string name = e.Folder;
    vtkNew<vtkMedVisDICOMSeriesReader> reader;
    vtkNew<medvistest::ErrorObserver> obs;
    obs->Watch(reader);
    reader->SetDirectoryName((data + "/" + e.Folder).c_str());
    reader->Update();
    vtkImageData* im = reader->GetOutput();
    check(obs->Errors == 0, name + ": no error (" + obs->LastError + ")");
    // The folders hold README.md, SHA256SUMS and a licence: one warning counting three files.
    check(obs->Warnings == 1 && reader->GetNumberOfSkippedFiles() == 3,
      name + ": one warning for the 3 non-DICOM files (" + obs->LastWarning + ")");
    int d[3];
    im->GetDimensions(d);
    check(d[0] == e.Dims[0] && d[1] == e.Dims[1] && d[2] == e.Dims[2],
      name + ": dimensions " + std::to_string(d[0]) + "x" + std::to_string(d[1]) + "x" +
        std::to_string(d[2]));
    const double* s = im->GetSpacing();
    // In-plane spacing is exact (PixelSpacing); z comes from IPP differences (1e-5 mm allows for
    // the MR's oblique, 14-digit positions).
    check(std::abs(s[0] - e.Spacing[0]) < 1e-12 && std::abs(s[1] - e.Spacing[1]) < 1e-12 &&
        std::abs(s[2] - e.Spacing[2]) < 1e-5,
      name + ": spacing " + std::to_string(s[0]) + ", " + std::to_string(s[1]) + ", " +
        std::to_string(s[2]));
    const double* o = im->GetOrigin();
    check(std::abs(o[0] - e.Origin[0]) < 1e-9 && std::abs(o[1] - e.Origin[1]) < 1e-9 &&
        std::abs(o[2] - e.Origin[2]) < 1e-9,
      name + ": origin = IPP of the lowest slice");
    vtkMatrix3x3* m = im->GetDirectionMatrix();
    bool dirOk = true;
    for (int i = 0; i < 9; ++i)
    {
      dirOk = dirOk && std::abs(m->GetElement(i / 3, i % 3) - e.Direction[i]) < 1e-6;
    }
    check(dirOk, name + ": direction matrix from IOP");
    check(im->GetScalarType() == e.Type, name + ": int16 output");
    double range[2];
    im->GetScalarRange(range);
    check(range[0] == e.Range[0] && range[1] == e.Range[1],
      name + ": HU range " + std::to_string(range[0]) + ".." + std::to_string(range[1]));
    for (const Voxel& v : e.Voxels)
    {
      const double got = im->GetScalarComponentAsDouble(v.I, v.J, v.K, 0);
      check(got == v.HU,
        name + ": voxel from " + v.How + " -> " + std::to_string(v.HU) + ", got " +
          std::to_string(got));
    }
    check(
      !reader->GetUnevenSpacing() && !reader->GetGantryTiltDetected(), name + ": even, untilted");
    check(std::string(reader->GetModality()) == e.Modality, name + ": modality");
    check(std::string(reader->GetPatientPosition()) == "HFS", name + ": patient position HFS");
  }

  // Per-series metadata from the READMEs (dcmdump): window presets, padding, syntax, description.
  {
    vtkNew<vtkMedVisDICOMSeriesReader> wb;
    vtkNew<medvistest::ErrorObserver> obs;
    obs->Watch(wb);
    wb->SetDirectoryName((data + "/ct-wholebody-tcga-thca").c_str());
    wb->UpdateInformation();
    check(wb->GetNumberOfSeries() == 1 && wb->GetSeriesNumberOfSlices(0) == 269 &&
        std::string(wb->GetSeriesUID(0)) ==
          "1.3.6.1.4.1.14519.5.2.1.8421.4019.300005422129984897627436835056",
      "whole-body: one series of 269 slices, its UID");
    check(std::string(wb->GetSeriesDescription()) == "CT_Skull_To_Thigh  5.0  B30f",
      "whole-body: description (dcmdump: two spaces each)");
    check(wb->GetNumberOfWindowPresets() == 2 && wb->GetWindowCenter(0) == 40 &&
        wb->GetWindowWidth(0) == 300 && wb->GetWindowCenter(1) == 300 &&
        wb->GetWindowWidth(1) == 1500,
      "whole-body: window presets 40/300 and 300/1500");
    check(wb->GetRescaleIntercept() == -1024 && wb->GetRescaleSlope() == 1 &&
        wb->GetBitsStored() == 12 && wb->GetPixelRepresentation() == 0 && !wb->GetHasPixelPadding(),
      "whole-body: rescale 1/-1024, 12 bits unsigned, no padding");
    check(std::abs(wb->GetSliceSpacing() - 2.5) < 1e-9,
      "whole-body: 2.5 mm from IPP, not the 5 mm SliceThickness");
    check(std::string(wb->GetSortedFileNames()->GetValue(0)).find("1-269.dcm") != std::string::npos,
      "whole-body: first slice is 1-269.dcm (file names run downwards)");

    vtkNew<vtkMedVisDICOMSeriesReader> chest;
    obs->Watch(chest);
    chest->SetDirectoryName((data + "/ct-chest-midrc-ricord-1a").c_str());
    chest->UpdateInformation();
    check(std::string(chest->GetTransferSyntaxUID()) == "1.2.840.10008.1.2.4.70",
      "chest: JPEG lossless SV1");
    check(chest->GetHasPixelPadding() && chest->GetPixelPaddingValue() == -2000 &&
        chest->GetRescaledPixelPaddingValue() == -3024 && chest->GetPixelRepresentation() == 1,
      "chest: padding -2000 stored, -3024 HU, signed");
  }
  return check.Failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}

// Unit tests of the DICOM reader's scanner (Private/vtkMedVisDICOMScanner): listing the input,
// one header read into a FileHeader, files that are not DICOM or hold no image skipped (and
// counted, and named), grouping by SeriesInstanceUID and splitting what cannot share a volume,
// and choosing the series. Tiny DICOM files are written with DCMTK into a temporary folder.
#include "MedVisDICOMStepTest.h"
#include "MedVisDICOMTestWriter.h"
#include "Private/vtkMedVisDICOMScanner.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace
{
using namespace medvis::dicom;
using medvisdicom::Contains;
using medvisdicom::Image;

const char* const UIDA = "1.2.826.0.1.3680043.9.7777.21";
const char* const UIDB = "1.2.826.0.1.3680043.9.7777.22";
const char* const UIDE = "1.2.826.0.1.3680043.9.7777.23";

bool WriteAt(const std::string& path, const std::string& uid, double z, int rows = 6)
{
  Image im;
  im.SeriesUID = uid;
  im.Rows = rows;
  im.Position[2] = z;
  im.Pixels = medvisdicom::Pattern(im, static_cast<int>(z));
  return medvisdicom::Write(path, im);
}

int CountFiles(const std::vector<SeriesGroup>& series, const std::string& uid)
{
  int n = 0;
  for (const SeriesGroup& g : series)
  {
    n += g.UID == uid ? static_cast<int>(g.Files.size()) : 0;
  }
  return n;
}
}

int TestMedVisDICOMScanner(int argc, char* argv[])
{
  medvisdicom::StepChecker check;
  const std::string dir = medvisdicom::Folder(medvisdicom::TempRoot(argc, argv), "steps-scanner");
  auto at = [&dir](const char* name) { return (std::filesystem::path(dir) / name).string(); };

  // Series A: 3 slices and one odd 5x7 image of the same UID; series B: 2 slices; series E: one
  // enhanced file of 3 frames; a text file; a DICOM file without pixel data.
  bool written = true;
  for (int k = 0; k < 3; ++k)
  {
    written = WriteAt(at(("a" + std::to_string(k) + ".dcm").c_str()), UIDA, k) && written;
  }
  written = WriteAt(at("a3-rows.dcm"), UIDA, 3, 7) && written;
  written = WriteAt(at("b0.dcm"), UIDB, 0) && WriteAt(at("b1.dcm"), UIDB, 1) && written;
  {
    Image im;
    im.SeriesUID = UIDE;
    std::vector<std::uint16_t> pixels;
    for (int f = 0; f < 3; ++f)
    {
      const auto p = medvisdicom::Pattern(im, f);
      pixels.insert(pixels.end(), p.begin(), p.end());
    }
    im.Pixels = pixels;
    written =
      medvisdicom::WriteEnhanced(at("e.dcm"), im, { { 0, 0, 0 }, { 0, 0, 2 }, { 0, 0, 4 } }) &&
      written;
  }
  {
    Image im;
    im.SeriesUID = UIDA;
    im.WritePixelData = false;
    written = medvisdicom::Write(at("nopixels.dcm"), im) && written;
  }
  std::ofstream(at("notes.txt")) << "not an image, not DICOM\n";
  check(written, "all test files written");

  // Listing: sorted names of the folder's files; given names win; errors say why.
  std::vector<std::string> paths;
  std::string source;
  check(Scanner::ListFiles({}, dir.c_str(), paths, source).empty(), "list the folder");
  check(paths.size() == 9, "9 files listed (" + std::to_string(paths.size()) + ")");
  check(std::is_sorted(paths.begin(), paths.end()), "listed files sorted by name");
  check(source == "directory '" + dir + "'", "source names the folder ('" + source + "')");
  std::vector<std::string> given;
  check(Scanner::ListFiles({ at("b1.dcm"), at("b0.dcm") }, dir.c_str(), given, source).empty() &&
      given.size() == 2 && given[0] == at("b1.dcm") && source == "2 given files",
    "given file names win over the folder, in their order");
  check(Contains(Scanner::ListFiles({}, at("missing").c_str(), given, source),
          "cannot list directory '" + at("missing") + "': "),
    "a missing folder: cannot list it");
  check(Scanner::ListFiles({}, nullptr, given, source) ==
      "no input: call SetDirectoryName() or SetFileNames()",
    "no input at all");

  // One header.
  check(Scanner::LooksLikeDICOM(at("a0.dcm")) && !Scanner::LooksLikeDICOM(at("notes.txt")) &&
      !Scanner::LooksLikeDICOM(at("missing")),
    "LooksLikeDICOM: Part 10 file yes, text and missing file no");
  {
    const FileHeader h = Scanner::ReadHeader(at("a2.dcm"));
    check(h.Kind == FileKind::Image && h.SeriesUID == UIDA, "a2: an image of series A");
    check(h.Rows == 6 && h.Columns == 5 && h.BitsAllocated == 16 && h.BitsStored == 12 &&
        h.HighBit == 11 && h.PixelRepresentation == 0 && h.Samples == 1,
      "a2: matrix and bit layout");
    check(h.Modality == "CT" && h.Photometric == "MONOCHROME2" && h.PatientPosition == "HFS" &&
        h.Description == "generated",
      "a2: strings without padding");
    check(h.PixelSpacing[0] == 0.8 && h.PixelSpacing[1] == 0.5, "a2: PixelSpacing in DICOM order");
    check(h.WindowCenter.size() == 2 && h.WindowCenter[1] == 300 && h.WindowWidth[1] == 1500,
      "a2: two window presets");
    check(h.Frames.size() == 1 && h.Frames[0].Position[2] == 2 && h.Frames[0].Slope == 1 &&
        h.Frames[0].Intercept == -1024,
      "a2: one frame at z = 2, rescale 1 / -1024");
    check(h.Broken.empty() && h.TransferSyntax == "1.2.840.10008.1.2.1",
      "a2: intact, explicit little endian ('" + h.TransferSyntax + "')");
  }
  {
    const FileHeader e = Scanner::ReadHeader(at("e.dcm"));
    check(e.Kind == FileKind::Image && e.NumberOfFrames == 3 && e.Frames.size() == 3,
      "enhanced: 3 frames");
    check(e.Frames.size() == 3 && e.Frames[1].Index == 1 && e.Frames[2].Position[2] == 4,
      "enhanced: per-frame positions");
    check(Scanner::ReadHeader(at("notes.txt")).Kind == FileKind::NotDICOM, "text file: NotDICOM");
    const FileHeader n = Scanner::ReadHeader(at("nopixels.dcm"));
    check(n.Kind == FileKind::NoImage && Contains(n.Problem, "it has no PixelData"),
      "no pixel data: NoImage ('" + n.Problem + "')");
  }

  // The whole scan, serial and parallel: the same groups, the same messages.
  check(Scanner::ListFiles({}, dir.c_str(), paths, source).empty(), "list again");
  for (bool parallel : { false, true })
  {
    const std::string how = parallel ? "parallel scan: " : "serial scan: ";
    const Scanner::Result r = Scanner::Scan(paths, source, parallel);
    check(r.Error.empty(), how + "no error ('" + r.Error + "')");
    check(r.Headers.size() == 9, how + "one header per file");
    check(r.NumberOfSkippedFiles == 2,
      how + "2 files skipped (" + std::to_string(r.NumberOfSkippedFiles) + ")");
    check(r.Series.size() == 4, how + "4 groups (" + std::to_string(r.Series.size()) + ")");
    check(CountFiles(r.Series, UIDA) == 4 && CountFiles(r.Series, UIDB) == 2 &&
        CountFiles(r.Series, UIDE) == 1,
      how + "files grouped by SeriesInstanceUID");
    if (r.Series.size() == 4)
    {
      check(r.Series[0].UID == UIDA && r.Series[0].Files.size() == 3 && r.Series[0].Rows == 6,
        how + "group 0: the three 5x6 images of A");
      check(r.Series[1].UID == UIDA && r.Series[1].Files.size() == 1 && r.Series[1].Rows == 7,
        how + "group 1: the 5x7 image of A, split off");
      check(r.Series[3].UID == UIDE && r.Series[3].NumberOfFrames == 3,
        how + "group 3: the enhanced file counts 3 slices");
    }
    const std::string all = [&r]()
    {
      std::string s;
      for (const auto& w : r.Warnings)
        s += w + " | ";
      return s;
    }();
    check(r.Warnings.size() == 3, how + "3 warnings: " + all);
    check(
      Contains(all, "skipped 1 file(s) that are not DICOM in directory '" + dir + "': notes.txt"),
      how + "the text file is named");
    check(Contains(all, "skipped DICOM file '" + at("nopixels.dcm") + "': it has no PixelData"),
      how + "the file without pixels is named");
    check(Contains(all,
            std::string("series ") + UIDA +
              " mixes images that cannot share one volume; it was split: '" + at("a3-rows.dcm") +
              "' has 5x7 pixels where the rest has 5x6"),
      how + "the split is explained");

    // Choosing: the largest (first of equals), by UID, by index; UID wins over index.
    std::string error;
    check(Scanner::Choose(r.Series, "", -1, error) == 0, how + "default: the largest group");
    check(Scanner::Choose(r.Series, UIDB, -1, error) == 2, how + "by UID");
    check(Scanner::Choose(r.Series, "", 3, error) == 3, how + "by index");
    check(Scanner::Choose(r.Series, UIDA, 3, error) == 0, how + "UID wins over index");
    check(Scanner::Choose(r.Series, "9.9", -1, error) == -1 &&
        Contains(error, "series 9.9 is not among the series found: "),
      how + "unknown UID ('" + error + "')");
    check(Scanner::Choose(r.Series, "", 4, error) == -1 &&
        error == "SeriesIndex 4 is out of range: 4 series found",
      how + "index out of range ('" + error + "')");
  }

  // Grouping alone, on hand-built headers: orientation and modality split a UID too.
  {
    std::vector<FileHeader> headers(4);
    for (size_t f = 0; f < headers.size(); ++f)
    {
      headers[f].Kind = FileKind::Image;
      headers[f].Path = "h" + std::to_string(f);
      headers[f].SeriesUID = "5.5";
      headers[f].Modality = "CT";
      headers[f].Rows = headers[f].Columns = 4;
      headers[f].Frames.resize(1);
    }
    headers[2].Orientation[0] = 0; // rows along y
    headers[2].Orientation[1] = 1;
    headers[3].Modality = "MR";
    headers.emplace_back(); // NotDICOM: left out
    std::vector<std::string> warnings;
    const std::vector<SeriesGroup> groups = Scanner::Group(headers, warnings);
    check(groups.size() == 3 && groups[0].Files.size() == 2, "group: 3 groups, the first of 2");
    check(warnings.size() == 1 &&
        Contains(warnings[0], "'h2' has another ImageOrientationPatient than the rest") &&
        Contains(warnings[0], "'h3' has modality MR where the rest has CT"),
      "group: one warning naming both reasons");
  }

  // An empty folder: no image found, and it says the folder is empty.
  {
    const std::string empty = medvisdicom::Folder(dir, "empty");
    std::vector<std::string> none;
    check(Scanner::ListFiles({}, empty.c_str(), none, source).empty() && none.empty(),
      "empty folder: listed, nothing in it");
    const Scanner::Result r = Scanner::Scan(none, source, true);
    check(r.Error == "found no DICOM image in directory '" + empty + "' (it is empty)",
      "empty folder: '" + r.Error + "'");
  }
  return check.Done("TestMedVisDICOMScanner", 50);
}

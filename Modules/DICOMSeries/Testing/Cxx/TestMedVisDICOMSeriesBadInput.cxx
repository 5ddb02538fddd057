// Bad input for vtkMedVisDICOMSeriesReader: each case must give a clear error or warning that
// names the file and the problem, never a crash, and never a volume returned as if all was well.
#include "MedVisDICOMTestWriter.h"

#include "vtkErrorCode.h"
#include "vtkImageData.h"
#include "vtkMedVisDICOMSeriesReader.h"
#include "vtkNew.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"

#include <filesystem>
#include <fstream>
#include <iterator>

namespace
{
using medvisdicom::Image;

std::vector<Image> Stack(int n, const std::string& uid = "1.2.826.0.1.3680043.9.7777.5")
{
  std::vector<Image> stack;
  for (int k = 0; k < n; ++k)
  {
    Image im;
    im.SeriesUID = uid;
    im.Position[2] = 2.0 * k;
    im.Pixels = medvisdicom::Pattern(im, k);
    stack.push_back(im);
  }
  return stack;
}

bool WriteAll(const std::string& dir, const std::vector<Image>& images)
{
  bool ok = true;
  for (size_t k = 0; k < images.size(); ++k)
  {
    ok = medvisdicom::Write(dir + "/s" + std::to_string(k) + ".dcm", images[k]) && ok;
  }
  return ok;
}

}

int TestMedVisDICOMSeriesBadInput(int argc, char* argv[])
{
  medvisdicom::Checker check;
  const std::string root = medvisdicom::Folder(medvisdicom::TempRoot(argc, argv), "dicom-bad");
  vtkNew<medvisdicom::Messages> obs;
  auto read = [&](const std::string& dir)
  {
    auto reader = vtkSmartPointer<vtkMedVisDICOMSeriesReader>::New();
    obs->Reset();
    obs->Watch(reader);
    reader->SetDirectoryName(dir.c_str());
    reader->Update();
    return reader;
  };
  auto empty = [](vtkMedVisDICOMSeriesReader* r)
  { return r->GetOutput()->GetNumberOfPoints() == 0; };

  // CanReadFile (what ParaView's reader factory asks before it offers the reader for a folder):
  // a folder with DICOM files among others yes; a folder of other files, an empty folder, a
  // file (even a DICOM one: the reader takes folders there), no name or a missing path no.
  {
    vtkNew<vtkMedVisDICOMSeriesReader> r;
    const std::string dicom = medvisdicom::Folder(root, "can-read");
    check(WriteAll(dicom, Stack(2)), "write can-read");
    std::ofstream(dicom + "/README.txt") << "not DICOM\n";
    const std::string other = medvisdicom::Folder(root, "can-read-other");
    std::ofstream(other + "/notes.txt") << "not DICOM either\n";
    const std::string none = medvisdicom::Folder(root, "can-read-empty");
    check(r->CanReadFile(dicom.c_str()) == 1, "CanReadFile: a folder with DICOM files");
    check(r->CanReadFile(other.c_str()) == 0, "CanReadFile: a folder of other files");
    check(r->CanReadFile(none.c_str()) == 0, "CanReadFile: an empty folder");
    check(r->CanReadFile((dicom + "/s0.dcm").c_str()) == 0, "CanReadFile: a file");
    check(r->CanReadFile(nullptr) == 0 && r->CanReadFile((root + "/missing").c_str()) == 0,
      "CanReadFile: no name, a missing path");
  }

  // Truncated file: the pixel data ends early. Error naming the file, no volume.
  {
    const std::string dir = medvisdicom::Folder(root, "truncated");
    check(WriteAll(dir, Stack(4)), "write truncated");
    const std::string victim = dir + "/s2.dcm";
    std::filesystem::resize_file(victim, std::filesystem::file_size(victim) - 21);
    auto r = read(dir);
    check(obs->Errors.size() == 1 && obs->Any({ "s2.dcm", "truncated", "no volume" }),
      "truncated: an error names s2.dcm as truncated: " + obs->All());
    check(empty(r) && r->GetErrorCode() != vtkErrorCode::NoError, "truncated: no volume");
    // Truncated in the middle of the header: skipped as unreadable, with a warning naming it.
    const std::string head = medvisdicom::Folder(root, "truncated-header");
    check(WriteAll(head, Stack(3)), "write truncated-header");
    std::filesystem::resize_file(head + "/s0.dcm", 300);
    auto h = read(head);
    check(obs->Any({ "s0.dcm" }) && (empty(h) || h->GetOutput()->GetDimensions()[2] == 2),
      "truncated-header: a message names s0.dcm, and no crash: " + obs->All());
  }

  // A length field that claims more than the whole file (found by fuzzing: a PixelPaddingValue of
  // 4 GiB, which DCMTK allocated when the reader asked for the value): the element is dropped
  // unread, and reading the series fails naming the file and the field.
  {
    const std::string dir = medvisdicom::Folder(root, "impossible-length");
    std::vector<Image> stack = Stack(3);
    stack[1].HasPadding = true;
    check(WriteAll(dir, stack), "write impossible-length");
    const std::string victim = dir + "/s1.dcm";
    std::string bytes;
    {
      std::ifstream in(victim, std::ios::binary);
      bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    }
    // (0028,0120) US, 2-byte length -> OW with the 4-byte length 0xF82F3002.
    const std::string us("\x28\x00\x20\x01US\x02\x00", 8);
    const size_t at = bytes.find(us);
    check(at != std::string::npos, "impossible-length: PixelPaddingValue written");
    if (at != std::string::npos)
    {
      bytes.replace(at, 8, std::string("\x28\x00\x20\x01OW\x00\x00\x02\x30\x2f\xf8", 12));
      std::ofstream(victim, std::ios::binary | std::ios::trunc) << bytes;
    }
    auto r = read(dir);
    check(obs->Errors.size() == 1 && obs->Any({ "s1.dcm", "(0028,0120) claims 4163842050 bytes" }),
      "impossible-length: an error names s1.dcm and the field: " + obs->All());
    check(empty(r), "impossible-length: no volume");
  }

  // Missing PixelData in one file: skipped with a warning naming it; the rest is read.
  {
    const std::string dir = medvisdicom::Folder(root, "no-pixels");
    std::vector<Image> stack = Stack(4);
    stack[1].WritePixelData = false;
    check(WriteAll(dir, stack), "write no-pixels");
    auto r = read(dir);
    check(obs->Errors.empty() && obs->Any({ "s1.dcm", "no PixelData" }),
      "no-pixels: a warning names s1.dcm and the missing PixelData: " + obs->All());
    check(r->GetOutput()->GetDimensions()[2] == 3 && r->GetNumberOfSkippedFiles() == 1,
      "no-pixels: 3 slices read, 1 skipped");
    check(r->GetUnevenSpacing(), "no-pixels: the gap it leaves is reported");
    // A folder of nothing but such files: an error.
    const std::string only = medvisdicom::Folder(root, "only-no-pixels");
    std::vector<Image> bare = Stack(2);
    for (auto& im : bare)
      im.WritePixelData = false;
    check(WriteAll(only, bare), "write only-no-pixels");
    auto r2 = read(only);
    check(obs->Errors.size() == 1 && obs->Any({ "no DICOM image" }) && empty(r2),
      "only-no-pixels: error, no volume: " + obs->All());
  }

  // Rows/columns differ within a series: the odd file is split off with a warning naming it.
  {
    const std::string dir = medvisdicom::Folder(root, "matrix");
    std::vector<Image> stack = Stack(4);
    stack[2].Rows = 4;
    stack[2].Columns = 4;
    stack[2].Pixels.assign(16, 1024);
    check(WriteAll(dir, stack), "write matrix");
    auto r = read(dir);
    check(obs->Errors.empty() && obs->Any({ "s2.dcm", "4x4 pixels" }),
      "matrix: a warning names s2.dcm and its 4x4 size: " + obs->All());
    check(r->GetNumberOfSeries() == 2 && r->GetOutput()->GetDimensions()[2] == 3 &&
        r->GetOutput()->GetDimensions()[0] == 5,
      "matrix: split into two groups, the 3-slice 5x6 group read");
  }

  // Duplicate positions: two different images at one place is an error naming both files.
  {
    const std::string dir = medvisdicom::Folder(root, "duplicate");
    std::vector<Image> stack = Stack(4);
    stack[3].Position[2] = stack[1].Position[2];
    check(WriteAll(dir, stack), "write duplicate");
    auto r = read(dir);
    check(obs->Errors.size() == 1 && obs->Any({ "s1.dcm", "s3.dcm", "same position" }),
      "duplicate: error names s1.dcm and s3.dcm: " + obs->All());
    check(empty(r) && r->GetErrorCode() != vtkErrorCode::NoError,
      "duplicate: no volume, error code set");
    // The same file twice (same SOPInstanceUID) is read once, with a warning.
    const std::string same = medvisdicom::Folder(root, "same-image");
    std::vector<Image> s = Stack(3);
    s[1].SOPInstanceUID = "1.2.826.0.1.3680043.9.7777.5.1";
    check(WriteAll(same, s), "write same-image");
    check(medvisdicom::Write(same + "/copy.dcm", s[1]), "write copy");
    auto r2 = read(same);
    check(obs->Warnings.size() == 1 && obs->Any({ "copy.dcm", "same image" }) &&
        r2->GetOutput()->GetDimensions()[2] == 3,
      "same-image: read once with a warning: " + obs->All());
  }

  // Empty directory, missing directory, no input at all.
  {
    const std::string dir = medvisdicom::Folder(root, "empty");
    auto r = read(dir);
    check(obs->Errors.size() == 1 && obs->Any({ "empty" }) && empty(r),
      "empty: error says the folder is empty: " + obs->All());
    auto m = read(root + "/does-not-exist");
    check(obs->Errors.size() == 1 && obs->Any({ "does-not-exist" }) && empty(m),
      "missing dir: error names it: " + obs->All());
    auto none = vtkSmartPointer<vtkMedVisDICOMSeriesReader>::New();
    obs->Reset();
    obs->Watch(none);
    none->Update();
    check(obs->Errors.size() == 1 && obs->Any({ "SetDirectoryName" }) && empty(none),
      "no input: error: " + obs->All());
    // Only non-DICOM files.
    const std::string junk = medvisdicom::Folder(root, "junk");
    std::ofstream(junk + "/a.txt") << "hello";
    auto j = read(junk);
    check(obs->Errors.size() == 1 && obs->Warnings.size() == 1 &&
        obs->Any({ "not DICOM", "a.txt" }) && empty(j),
      "junk: one warning (skipped) and one error (no image): " + obs->All());
  }

  // Mixed modalities under one SeriesInstanceUID: split with a warning naming the file.
  {
    const std::string dir = medvisdicom::Folder(root, "modalities");
    std::vector<Image> stack = Stack(4);
    stack[0].Modality = "MR";
    check(WriteAll(dir, stack), "write modalities");
    auto r = read(dir);
    check(obs->Warnings.size() == 1 && obs->Any({ "s0.dcm", "modality MR" }),
      "modalities: warning names s0.dcm and its modality: " + obs->All());
    check(r->GetOutput()->GetDimensions()[2] == 3 && std::string(r->GetModality()) == "CT",
      "modalities: the CT part read");
  }

  // JPEG 2000: a clear error that the free DCMTK cannot decode it.
  {
    const std::string dir = medvisdicom::Folder(root, "jpeg2000");
    Image im;
    check(medvisdicom::WriteJPEG2000(dir + "/j2k.dcm", im), "write j2k");
    auto r = read(dir);
    check(obs->Errors.size() == 1 && obs->Any({ "j2k.dcm", "JPEG 2000", "free DCMTK" }),
      "jpeg2000: error names the file and says free DCMTK lacks JPEG 2000: " + obs->All());
    check(empty(r), "jpeg2000: no volume");
  }

  // A UID that is not there; a corrupt compressed stream.
  {
    const std::string dir = medvisdicom::Folder(root, "uid");
    check(WriteAll(dir, Stack(2)), "write uid");
    auto r = vtkSmartPointer<vtkMedVisDICOMSeriesReader>::New();
    obs->Reset();
    obs->Watch(r);
    r->SetDirectoryName(dir.c_str());
    r->SetSeriesInstanceUID("9.9.9");
    r->Update();
    check(obs->Errors.size() == 1 && obs->Any({ "9.9.9" }) && empty(r),
      "uid: error names the missing UID: " + obs->All());

    const std::string bad = medvisdicom::Folder(root, "corrupt-jpeg");
    std::vector<Image> stack = Stack(2);
    for (auto& im : stack)
      im.Transfer = EXS_JPEGProcess14SV1;
    check(WriteAll(bad, stack), "write corrupt-jpeg");
    // Overwrite the middle of the last file's compressed stream with garbage.
    const std::string victim = bad + "/s1.dcm";
    const auto size = std::filesystem::file_size(victim);
    {
      std::fstream f(victim, std::ios::in | std::ios::out | std::ios::binary);
      f.seekp(static_cast<std::streamoff>(size - 40));
      const char garbage[24] = { 0 };
      f.write(garbage, sizeof(garbage));
    }
    auto c = read(bad);
    check(empty(c) ? (obs->Errors.size() == 1 && obs->Any({ "s1.dcm" }))
                   : c->GetOutput()->GetDimensions()[2] == 2,
      "corrupt-jpeg: an error naming s1.dcm, or (when the codec shrugs) no crash: " + obs->All());
  }

  return check.Failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}

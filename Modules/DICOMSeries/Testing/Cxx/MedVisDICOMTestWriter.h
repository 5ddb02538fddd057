// Test-side DICOM generator: writes small single-frame and enhanced multi-frame files with DCMTK
// (into the build tree at test time), each with exactly the quirk a test needs. Not part of the
// library: the reader must never depend on how these files were made.
#ifndef MedVisDICOMTestWriter_h
#define MedVisDICOMTestWriter_h

#include "dcmtk/config/osconfig.h" // must come before any other DCMTK header
#include "dcmtk/dcmdata/dcdatset.h"
#include "dcmtk/dcmdata/dcdeftag.h"
#include "dcmtk/dcmdata/dcfilefo.h"
#include "dcmtk/dcmdata/dcpixel.h"
#include "dcmtk/dcmdata/dcpixseq.h"
#include "dcmtk/dcmdata/dcpxitem.h"
#include "dcmtk/dcmdata/dcrleerg.h"
#include "dcmtk/dcmdata/dcuid.h"
#include "dcmtk/dcmjpeg/djencode.h"
#include "dcmtk/dcmjpls/djencode.h"

#include "vtkCommand.h"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace medvisdicom
{
// Counts failed checks and names them; a test returns EXIT_FAILURE when any failed.
struct Checker
{
  int Failures = 0;
  void operator()(bool ok, const std::string& what)
  {
    if (!ok)
    {
      ++this->Failures;
      std::cerr << "CHECK FAILED: " << what << "\n";
    }
  }
};

// Records every error and warning of the objects it watches (the last one alone is not enough
// when a reader reports several things).
class Messages : public vtkCommand
{
public:
  static Messages* New() { return new Messages; }
  void Execute(vtkObject*, unsigned long event, void* data) override
  {
    const std::string text = data ? static_cast<const char*>(data) : "";
    (event == vtkCommand::ErrorEvent ? this->Errors : this->Warnings).push_back(text);
  }
  void Watch(vtkObject* object)
  {
    object->AddObserver(vtkCommand::ErrorEvent, this);
    object->AddObserver(vtkCommand::WarningEvent, this);
  }
  void Reset()
  {
    this->Errors.clear();
    this->Warnings.clear();
  }
  // True when one of the recorded messages (errors and warnings) contains every part.
  bool Any(std::initializer_list<const char*> parts) const
  {
    for (const auto* list : { &this->Errors, &this->Warnings })
      for (const std::string& m : *list)
      {
        bool all = true;
        for (const char* p : parts)
          all = all && m.find(p) != std::string::npos;
        if (all)
          return true;
      }
    return false;
  }
  std::string All() const
  {
    std::string s;
    for (const auto* list : { &this->Errors, &this->Warnings })
      for (const std::string& m : *list)
        s += m + " | ";
    return s;
  }
  std::vector<std::string> Errors, Warnings;
};

inline std::string NewUID()
{
  char uid[100];
  dcmGenerateUniqueIdentifier(uid, SITE_INSTANCE_UID_ROOT);
  return uid;
}

inline std::string Join(const double* v, int n)
{
  std::ostringstream s;
  s.precision(12);
  for (int i = 0; i < n; ++i)
  {
    s << (i ? "\\" : "") << v[i];
  }
  return s.str();
}

// One image (or, with Frames > 1 and WriteEnhanced, the template of a multi-frame image).
struct Image
{
  std::string SeriesUID = "1.2.826.0.1.3680043.9.7777.1";
  std::string SOPInstanceUID; // generated when empty
  std::string Modality = "CT";
  std::string Description = "generated";
  double Position[3] = { 0, 0, 0 };
  double Orientation[6] = { 1, 0, 0, 0, 1, 0 };
  double PixelSpacing[2] = { 0.8, 0.5 }; // between rows (y), between columns (x)
  int Rows = 6, Columns = 5;
  bool WriteRescale = true;
  double Slope = 1.0, Intercept = -1024.0;
  int BitsAllocated = 16, BitsStored = 12, HighBit = 11, PixelRepresentation = 0;
  std::string Photometric = "MONOCHROME2";
  bool WritePixelData = true;
  bool HasPadding = false;
  int Padding = 0;
  int InstanceNumber = 1;
  E_TransferSyntax Transfer = EXS_LittleEndianExplicit;
  std::vector<std::uint16_t> Pixels; // Rows*Columns per frame, row by row, stored bit patterns
};

// Pattern used by most tests: stored = 1024 + 100 k + 10 j + i, so that HU = 100 k + 10 j + i
// and each voxel says where it came from (k the spatial slice index, j the row, i the column).
inline std::vector<std::uint16_t> Pattern(const Image& im, int k)
{
  std::vector<std::uint16_t> p(static_cast<size_t>(im.Rows) * im.Columns);
  for (int j = 0; j < im.Rows; ++j)
  {
    for (int i = 0; i < im.Columns; ++i)
    {
      p[j * im.Columns + i] = static_cast<std::uint16_t>(1024 + 100 * k + 10 * j + i);
    }
  }
  return p;
}

inline void RegisterEncoders()
{
  static bool done = false;
  if (!done)
  {
    DJEncoderRegistration::registerCodecs();
    DJLSEncoderRegistration::registerCodecs();
    DcmRLEEncoderRegistration::registerCodecs();
    done = true;
  }
}

inline void PutCommon(DcmDataset* ds, const Image& im, const char* sopClass)
{
  const std::string sop = im.SOPInstanceUID.empty() ? NewUID() : im.SOPInstanceUID;
  ds->putAndInsertString(DCM_SOPClassUID, sopClass);
  ds->putAndInsertString(DCM_SOPInstanceUID, sop.c_str());
  ds->putAndInsertString(DCM_StudyInstanceUID, "1.2.826.0.1.3680043.9.7777");
  ds->putAndInsertString(DCM_SeriesInstanceUID, im.SeriesUID.c_str());
  ds->putAndInsertString(DCM_Modality, im.Modality.c_str());
  ds->putAndInsertString(DCM_SeriesDescription, im.Description.c_str());
  ds->putAndInsertString(DCM_PatientPosition, "HFS");
  ds->putAndInsertString(DCM_InstanceNumber, std::to_string(im.InstanceNumber).c_str());
  ds->putAndInsertString(DCM_WindowCenter, "40\\300");
  ds->putAndInsertString(DCM_WindowWidth, "400\\1500");
  ds->putAndInsertUint16(DCM_SamplesPerPixel, 1);
  ds->putAndInsertString(DCM_PhotometricInterpretation, im.Photometric.c_str());
  ds->putAndInsertUint16(DCM_Rows, static_cast<Uint16>(im.Rows));
  ds->putAndInsertUint16(DCM_Columns, static_cast<Uint16>(im.Columns));
  ds->putAndInsertUint16(DCM_BitsAllocated, static_cast<Uint16>(im.BitsAllocated));
  ds->putAndInsertUint16(DCM_BitsStored, static_cast<Uint16>(im.BitsStored));
  ds->putAndInsertUint16(DCM_HighBit, static_cast<Uint16>(im.HighBit));
  ds->putAndInsertUint16(DCM_PixelRepresentation, static_cast<Uint16>(im.PixelRepresentation));
  if (im.HasPadding)
  {
    if (im.PixelRepresentation)
    {
      ds->putAndInsertSint16(DCM_PixelPaddingValue, static_cast<Sint16>(im.Padding));
    }
    else
    {
      ds->putAndInsertUint16(DCM_PixelPaddingValue, static_cast<Uint16>(im.Padding));
    }
  }
}

inline bool PutPixels(DcmDataset* ds, const Image& im)
{
  if (!im.WritePixelData)
  {
    return true;
  }
  if (im.BitsAllocated == 8)
  {
    std::vector<Uint8> bytes(im.Pixels.begin(), im.Pixels.end());
    return ds->putAndInsertUint8Array(DCM_PixelData, bytes.data(), bytes.size()).good();
  }
  return ds->putAndInsertUint16Array(DCM_PixelData, im.Pixels.data(), im.Pixels.size()).good();
}

inline bool Save(DcmFileFormat& file, const std::string& path, E_TransferSyntax transfer)
{
  DcmDataset* ds = file.getDataset();
  if (transfer == EXS_JPEGLSLossless || transfer == EXS_JPEGLSLossy)
  {
    // DCMTK 3.6.7's JPEG-LS encoder writes a byte past its buffer (valgrind:
    // DJLSEncoderBase::fixPaddingIfNecessary), which crashed or corrupted about one run in
    // fifteen of this test. It runs in a child process (dcmcjpls, from the dcmtk package), so
    // the reader under test never shares a heap with it.
    const std::string plain = path + ".plain.dcm";
    if (file.saveFile(plain.c_str(), EXS_LittleEndianExplicit).bad())
    {
      std::cerr << "generator: cannot write " << plain << "\n";
      return false;
    }
    const std::string command = std::string("dcmcjpls ") +
      (transfer == EXS_JPEGLSLossless ? "--encode-lossless" : "--encode-nearlossless") + " '" +
      plain + "' '" + path + "'";
    const int rc = std::system(command.c_str());
    std::remove(plain.c_str());
    if (rc != 0)
    {
      std::cerr << "generator: '" << command << "' failed (" << rc << ")\n";
      return false;
    }
    return true;
  }
  if (DcmXfer(transfer).isEncapsulated())
  {
    RegisterEncoders();
    if (ds->chooseRepresentation(transfer, nullptr).bad() || !ds->canWriteXfer(transfer))
    {
      std::cerr << "generator: cannot encode " << path << " as " << DcmXfer(transfer).getXferName()
                << "\n";
      return false;
    }
  }
  OFCondition status = file.saveFile(path.c_str(), transfer);
  if (status.bad())
  {
    std::cerr << "generator: cannot write " << path << ": " << status.text() << "\n";
  }
  return status.good();
}

// A classic single-frame CT/MR image.
inline bool Write(const std::string& path, const Image& im)
{
  DcmFileFormat file;
  DcmDataset* ds = file.getDataset();
  PutCommon(ds, im, im.Modality == "MR" ? UID_MRImageStorage : UID_CTImageStorage);
  ds->putAndInsertString(DCM_ImagePositionPatient, Join(im.Position, 3).c_str());
  ds->putAndInsertString(DCM_ImageOrientationPatient, Join(im.Orientation, 6).c_str());
  ds->putAndInsertString(DCM_PixelSpacing, Join(im.PixelSpacing, 2).c_str());
  ds->putAndInsertString(DCM_SliceThickness, "5");
  if (im.WriteRescale)
  {
    ds->putAndInsertString(DCM_RescaleSlope, Join(&im.Slope, 1).c_str());
    ds->putAndInsertString(DCM_RescaleIntercept, Join(&im.Intercept, 1).c_str());
  }
  if (!PutPixels(ds, im))
  {
    return false;
  }
  return Save(file, path, im.Transfer);
}

// An enhanced CT image: one file, one frame per position, geometry in functional groups
// (orientation, pixel spacing and rescale shared; position per frame).
inline bool WriteEnhanced(
  const std::string& path, const Image& im, const std::vector<std::vector<double>>& positions)
{
  DcmFileFormat file;
  DcmDataset* ds = file.getDataset();
  PutCommon(ds, im, UID_EnhancedCTImageStorage);
  ds->putAndInsertString(DCM_NumberOfFrames, std::to_string(positions.size()).c_str());
  DcmItem* shared = nullptr;
  ds->findOrCreateSequenceItem(DCM_SharedFunctionalGroupsSequence, shared, 0);
  DcmItem* item = nullptr;
  shared->findOrCreateSequenceItem(DCM_PixelMeasuresSequence, item, 0);
  item->putAndInsertString(DCM_PixelSpacing, Join(im.PixelSpacing, 2).c_str());
  item->putAndInsertString(DCM_SliceThickness, "2");
  shared->findOrCreateSequenceItem(DCM_PlaneOrientationSequence, item, 0);
  item->putAndInsertString(DCM_ImageOrientationPatient, Join(im.Orientation, 6).c_str());
  shared->findOrCreateSequenceItem(DCM_PixelValueTransformationSequence, item, 0);
  item->putAndInsertString(DCM_RescaleSlope, Join(&im.Slope, 1).c_str());
  item->putAndInsertString(DCM_RescaleIntercept, Join(&im.Intercept, 1).c_str());
  item->putAndInsertString(DCM_RescaleType, "HU");
  for (size_t f = 0; f < positions.size(); ++f)
  {
    DcmItem* frame = nullptr;
    ds->findOrCreateSequenceItem(DCM_PerFrameFunctionalGroupsSequence, frame, -2);
    frame->findOrCreateSequenceItem(DCM_PlanePositionSequence, item, 0);
    item->putAndInsertString(DCM_ImagePositionPatient, Join(positions[f].data(), 3).c_str());
  }
  if (!PutPixels(ds, im))
  {
    return false;
  }
  return Save(file, path, im.Transfer);
}

// A file that claims JPEG 2000 and holds one (meaningless) fragment: enough for a reader to
// have to say that it cannot decode it.
inline bool WriteJPEG2000(const std::string& path, const Image& im)
{
  DcmFileFormat file;
  DcmDataset* ds = file.getDataset();
  PutCommon(ds, im, UID_CTImageStorage);
  ds->putAndInsertString(DCM_ImagePositionPatient, Join(im.Position, 3).c_str());
  ds->putAndInsertString(DCM_ImageOrientationPatient, Join(im.Orientation, 6).c_str());
  ds->putAndInsertString(DCM_PixelSpacing, Join(im.PixelSpacing, 2).c_str());
  auto* sequence = new DcmPixelSequence(DCM_PixelSequenceTag);
  sequence->insert(new DcmPixelItem(DCM_PixelItemTag)); // empty basic offset table
  auto* fragment = new DcmPixelItem(DCM_PixelItemTag);
  std::vector<Uint8> junk(64, 0xAB);
  fragment->putUint8Array(junk.data(), static_cast<unsigned long>(junk.size()));
  sequence->insert(fragment);
  auto* pixels = new DcmPixelData(DCM_PixelData);
  pixels->putOriginalRepresentation(EXS_JPEG2000LosslessOnly, nullptr, sequence);
  ds->insert(pixels);
  return file.saveFile(path.c_str(), EXS_JPEG2000LosslessOnly).good();
}

// A fresh, empty folder under `root`.
inline std::string Folder(const std::string& root, const std::string& name)
{
  const std::filesystem::path dir = std::filesystem::path(root) / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

inline std::string TempRoot(int argc, char* argv[])
{
  for (int i = 1; i + 1 < argc; ++i)
  {
    if (std::string(argv[i]) == "-T")
    {
      return argv[i + 1];
    }
  }
  return std::filesystem::temp_directory_path().string();
}
}

#endif

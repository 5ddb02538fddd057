#include "vtkMedVisDICOMSeriesReader.h"

#include "vtkDoubleArray.h"
#include "vtkErrorCode.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkMath.h"
#include "vtkMatrix3x3.h"
#include "vtkMatrix4x4.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkSMPTools.h"
#include "vtkShortArray.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"
#include "vtkUnsignedShortArray.h"

#include "dcmtk/config/osconfig.h" // must come before any other DCMTK header
#include "dcmtk/dcmdata/dcdatset.h"
#include "dcmtk/dcmdata/dcdeftag.h"
#include "dcmtk/dcmdata/dcdict.h"
#include "dcmtk/dcmdata/dcfcache.h"
#include "dcmtk/dcmdata/dcfilefo.h"
#include "dcmtk/dcmdata/dcmetinf.h"
#include "dcmtk/dcmdata/dcpixel.h"
#include "dcmtk/dcmdata/dcsequen.h"
#include "dcmtk/dcmdata/dcrledrg.h"
#include "dcmtk/dcmdata/dcxfer.h"
#include "dcmtk/dcmjpeg/djdecode.h"
#include "dcmtk/dcmjpls/djdecode.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <memory>
#include <type_traits>
#include <sstream>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkMedVisDICOMSeriesReader);

namespace
{
// DCMTK's decoders are registered once per process and never deregistered: deregistering while
// another reader (or the host application) decodes would pull the codec from under it.
// The registration functions are idempotent, so a host that registered them too is fine.
void RegisterCodecsOnce()
{
  static const bool registered = []() {
    DcmRLEDecoderRegistration::registerCodecs();
    DJDecoderRegistration::registerCodecs();
    DJLSDecoderRegistration::registerCodecs();
    return true;
  }();
  (void)registered;
}

bool IsJPEG2000(const std::string& uid)
{
  // 4.90-4.93: JPEG 2000 (and Part 2); 4.201-4.203: HTJ2K. None of them is in the free DCMTK.
  static const char* const uids[] = { "1.2.840.10008.1.2.4.90", "1.2.840.10008.1.2.4.91",
    "1.2.840.10008.1.2.4.92", "1.2.840.10008.1.2.4.93", "1.2.840.10008.1.2.4.201",
    "1.2.840.10008.1.2.4.202", "1.2.840.10008.1.2.4.203" };
  for (const char* u : uids)
  {
    if (uid == u)
    {
      return true;
    }
  }
  return false;
}

// One image plane: a single-frame file or one frame of a multi-frame file.
struct Frame
{
  int File = -1;
  int Index = 0; // frame number inside the file
  double Position[3] = { 0, 0, 0 };
  double Slope = 1.0;
  double Intercept = 0.0;
  double Projection = 0.0; // position along the slice normal, mm
  // Filled while decoding: the range of the normalised stored values.
  int StoredMin = 0;
  int StoredMax = 0;
};

enum class FileKind
{
  NotDICOM,
  Unreadable,
  NoImage,
  Image
};

struct FileHeader
{
  std::string Path;
  FileKind Kind = FileKind::NotDICOM;
  std::string Problem; // why a DICOM file was skipped
  std::string Broken;  // an image whose pixel data is damaged: its series cannot be read
  std::string SeriesUID, SOPInstanceUID, Modality, Description, PatientPosition, Photometric;
  std::string TransferSyntax;
  int Rows = 0, Columns = 0, NumberOfFrames = 1;
  int BitsAllocated = 0, BitsStored = 0, HighBit = 0, PixelRepresentation = 0, Samples = 1;
  double Orientation[6] = { 1, 0, 0, 0, 1, 0 };
  double PixelSpacing[2] = { 1, 1 }; // DICOM order: between rows, between columns
  double SliceThickness = 0.0, SpacingBetweenSlices = 0.0;
  std::vector<double> WindowCenter, WindowWidth;
  bool HasPadding = false;
  double Padding = 0.0;
  std::vector<Frame> Frames;
};

struct SeriesGroup
{
  std::string UID;
  std::vector<int> Files;
  int Rows = 0, Columns = 0;
  double Orientation[6];
  std::string Modality;
  int NumberOfFrames = 0;
};

std::string Str(DcmItem* item, const DcmTagKey& tag)
{
  OFString value;
  if (item->findAndGetOFStringArray(tag, value).good())
  {
    std::string s = value.c_str();
    // DICOM pads strings with spaces (or NUL for UIDs); trailing blanks are not part of values.
    while (!s.empty() && (s.back() == ' ' || s.back() == '\0'))
    {
      s.pop_back();
    }
    return s;
  }
  return std::string();
}

bool Num(DcmItem* item, const DcmTagKey& tag, double& value, unsigned long pos = 0)
{
  Float64 v;
  if (item->findAndGetFloat64(tag, v, pos).good() && std::isfinite(v))
  {
    value = v;
    return true;
  }
  return false;
}

int Count(DcmItem* item, const DcmTagKey& tag)
{
  DcmElement* element = nullptr;
  if (item->findAndGetElement(tag, element).good() && element)
  {
    return static_cast<int>(element->getVM());
  }
  return 0;
}

// The first item of a sequence nested in `item` (e.g. a functional group's macro), or null.
DcmItem* Nested(DcmItem* item, const DcmTagKey& sequence)
{
  DcmItem* nested = nullptr;
  if (item && item->findAndGetSequenceItem(sequence, nested, 0).good())
  {
    return nested;
  }
  return nullptr;
}

bool ReadVector(DcmItem* item, const DcmTagKey& tag, double* out, int n)
{
  if (!item || Count(item, tag) < n)
  {
    return false;
  }
  for (int i = 0; i < n; ++i)
  {
    if (!Num(item, tag, out[i], i))
    {
      return false;
    }
  }
  return true;
}

// A file is taken for DICOM when it has the Part 10 preamble ("DICM" at 128) or starts like a raw
// little-endian dataset (group 0002 or 0008, as old ACR-NEMA-style files do). Anything else is
// skipped without asking DCMTK, which would try to parse any bytes as an implicit-VR dataset.
bool LooksLikeDICOM(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  if (!in)
  {
    return false;
  }
  unsigned char head[132];
  in.read(reinterpret_cast<char*>(head), sizeof(head));
  const std::streamsize n = in.gcount();
  if (n == 132 && std::memcmp(head + 128, "DICM", 4) == 0)
  {
    return true;
  }
  if (n >= 8)
  {
    const unsigned group = head[0] | (head[1] << 8);
    const unsigned element = head[2] | (head[3] << 8);
    return (group == 0x0002 || group == 0x0008) && element < 0x0100;
  }
  return false;
}

void ReadFrameGroups(DcmItem* groups, double* position, bool& hasPosition, double* orientation,
  bool& hasOrientation, double* spacing, double& thickness, double& slope, double& intercept,
  bool& hasRescale)
{
  if (!groups)
  {
    return;
  }
  if (ReadVector(Nested(groups, DCM_PlanePositionSequence), DCM_ImagePositionPatient, position, 3))
  {
    hasPosition = true;
  }
  if (ReadVector(
        Nested(groups, DCM_PlaneOrientationSequence), DCM_ImageOrientationPatient, orientation, 6))
  {
    hasOrientation = true;
  }
  if (DcmItem* measures = Nested(groups, DCM_PixelMeasuresSequence))
  {
    ReadVector(measures, DCM_PixelSpacing, spacing, 2);
    Num(measures, DCM_SliceThickness, thickness);
  }
  if (DcmItem* transform = Nested(groups, DCM_PixelValueTransformationSequence))
  {
    double s, i;
    if (Num(transform, DCM_RescaleSlope, s) && Num(transform, DCM_RescaleIntercept, i))
    {
      slope = s;
      intercept = i;
      hasRescale = true;
    }
  }
}

// Removes the elements (or items) whose length field claims more bytes than the whole file: a
// corrupted length. Values over 4 KiB are loaded on first use, and DCMTK then allocates the claimed
// length (4 GiB for a 266-byte file: padding-length-4gb.dcm of Testing/Fuzz/make_dicom_findings.py, found by
// fuzzing). Returns what was removed ("" if nothing); `removable` is false when such an object sits
// where it cannot be taken out (then nothing of the file may be read).
std::string RemoveImpossibleLengths(DcmItem* root, Uint32 fileSize, bool& removable)
{
  std::vector<std::pair<DcmObject*, DcmObject*>> found; // (container, object)
  DcmStack stack;
  while (root->nextObject(stack, OFTrue).good())
  {
    DcmObject* object = stack.top();
    // The length field as read from the file: getLength() would compute it, and for strings load
    // the value first (the very allocation this prevents).
    const Uint32 length = object->getLengthField();
    if (length == DCM_UndefinedLength || length <= fileSize)
    {
      continue;
    }
    bool inside = false; // in an object already found: it goes with it
    for (unsigned long i = 1; i < stack.card() && !inside; ++i)
    {
      for (const auto& f : found)
      {
        inside = inside || f.second == stack.elem(i);
      }
    }
    if (!inside)
    {
      found.emplace_back(stack.card() > 1 ? stack.elem(1) : root, object);
    }
  }
  std::string what;
  for (const auto& f : found)
  {
    std::ostringstream text;
    text << f.second->getTag() << " claims " << f.second->getLengthField() << " bytes";
    what += (what.empty() ? "" : ", ") + text.str();
    const DcmEVR container = f.first->ident();
    if (f.first == root || container == EVR_item || container == EVR_dataset ||
      container == EVR_metainfo)
    {
      delete static_cast<DcmItem*>(f.first)->remove(f.second);
    }
    else if (container == EVR_SQ && f.second->ident() == EVR_item)
    {
      delete static_cast<DcmSequenceOfItems*>(f.first)->remove(static_cast<DcmItem*>(f.second));
    }
    else
    {
      removable = false;
    }
  }
  return what;
}

// Parses one file's header (pixel data is left on disk: values over 4 KiB are not loaded).
FileHeader ReadHeader(const std::string& path)
{
  FileHeader h;
  h.Path = path;
  if (!LooksLikeDICOM(path))
  {
    return h;
  }
  DcmFileFormat file;
  OFCondition status = file.loadFile(path.c_str(), EXS_Unknown, EGL_noChange, 4096);
  DcmDataset* ds = file.getDataset();
  std::string lengths; // corrupted length fields, removed before any value is read
  {
    std::error_code ec;
    const std::uintmax_t bytes = std::filesystem::file_size(path, ec);
    const Uint32 fileSize = ec ? 0 : static_cast<Uint32>(std::min<std::uintmax_t>(bytes, 0xFFFFFFFEu));
    bool removable = true;
    for (DcmItem* root : { static_cast<DcmItem*>(file.getMetaInfo()), static_cast<DcmItem*>(ds) })
    {
      const std::string removed = root ? RemoveImpossibleLengths(root, fileSize, removable) : "";
      lengths += (lengths.empty() || removed.empty() ? "" : ", ") + removed;
    }
    if (!lengths.empty())
    {
      lengths = "corrupted length fields (" + lengths + ", the file has " +
        std::to_string(fileSize) + " bytes)";
    }
    if (!removable)
    {
      h.Kind = FileKind::Unreadable;
      h.Problem = lengths;
      return h;
    }
  }
  if (status.bad())
  {
    // A file cut short after its header (the common truncation) still says which series it
    // belongs to: it stays in that series as broken, so reading the series fails instead of
    // quietly leaving a hole. Without a usable header it is skipped as unreadable.
    if (ds && !Str(ds, DCM_SeriesInstanceUID).empty() && ds->tagExists(DCM_Rows) &&
      ds->tagExists(DCM_ImagePositionPatient))
    {
      h.Broken = std::string("DCMTK cannot parse it (") + status.text() +
        "): the file is truncated or damaged";
    }
    else
    {
      h.Kind = FileKind::Unreadable;
      h.Problem = std::string("DCMTK cannot parse it (") + status.text() + ")" +
        (lengths.empty() ? "" : ": " + lengths);
      return h;
    }
  }
  if (!lengths.empty())
  {
    // The file stays in its series as broken: reading the series fails and says why.
    h.Broken += (h.Broken.empty() ? "" : "; ") + lengths;
  }
  h.TransferSyntax = Str(file.getMetaInfo(), DCM_TransferSyntaxUID);
  if (h.TransferSyntax.empty())
  {
    h.TransferSyntax = DcmXfer(ds->getOriginalXfer()).getXferID();
  }
  if (h.Broken.empty() && !ds->tagExists(DCM_PixelData))
  {
    h.Kind = FileKind::NoImage;
    h.Problem = "it has no PixelData (not an image: a report, a presentation state, ...)";
    return h;
  }
  h.Kind = FileKind::Image;
  h.SeriesUID = Str(ds, DCM_SeriesInstanceUID);
  h.SOPInstanceUID = Str(ds, DCM_SOPInstanceUID);
  h.Modality = Str(ds, DCM_Modality);
  h.Description = Str(ds, DCM_SeriesDescription);
  h.PatientPosition = Str(ds, DCM_PatientPosition);
  h.Photometric = Str(ds, DCM_PhotometricInterpretation);
  Uint16 u16 = 0;
  auto getU16 = [&](const DcmTagKey& tag, int& out) {
    if (ds->findAndGetUint16(tag, u16).good())
    {
      out = u16;
      return true;
    }
    return false;
  };
  if (!getU16(DCM_Rows, h.Rows) || !getU16(DCM_Columns, h.Columns) || h.Rows == 0 ||
    h.Columns == 0)
  {
    h.Kind = FileKind::NoImage;
    h.Problem = "Rows or Columns is missing or zero";
    return h;
  }
  getU16(DCM_BitsAllocated, h.BitsAllocated);
  if (!getU16(DCM_BitsStored, h.BitsStored))
  {
    h.BitsStored = h.BitsAllocated;
  }
  if (!getU16(DCM_HighBit, h.HighBit))
  {
    h.HighBit = h.BitsStored - 1;
  }
  getU16(DCM_PixelRepresentation, h.PixelRepresentation);
  getU16(DCM_SamplesPerPixel, h.Samples);
  Sint32 frames = 1;
  if (ds->findAndGetSint32(DCM_NumberOfFrames, frames).good() && frames > 1)
  {
    h.NumberOfFrames = frames;
  }
  for (int i = 0, n = Count(ds, DCM_WindowCenter); i < n; ++i)
  {
    double c, w;
    if (Num(ds, DCM_WindowCenter, c, i) && Num(ds, DCM_WindowWidth, w, i))
    {
      h.WindowCenter.push_back(c);
      h.WindowWidth.push_back(w);
    }
  }
  Sint16 s16;
  if (h.PixelRepresentation == 1 && ds->findAndGetSint16(DCM_PixelPaddingValue, s16).good())
  {
    h.HasPadding = true;
    h.Padding = s16;
  }
  else if (ds->findAndGetUint16(DCM_PixelPaddingValue, u16).good())
  {
    h.HasPadding = true;
    h.Padding = u16;
  }

  // Classic (single-frame) attributes first; an enhanced file's functional groups override them.
  double position[3] = { 0, 0, 0 };
  bool hasPosition = ReadVector(ds, DCM_ImagePositionPatient, position, 3);
  bool hasOrientation = ReadVector(ds, DCM_ImageOrientationPatient, h.Orientation, 6);
  ReadVector(ds, DCM_PixelSpacing, h.PixelSpacing, 2);
  Num(ds, DCM_SliceThickness, h.SliceThickness);
  Num(ds, DCM_SpacingBetweenSlices, h.SpacingBetweenSlices);
  double slope = 1.0, intercept = 0.0;
  bool hasRescale = false;
  if (Num(ds, DCM_RescaleSlope, slope))
  {
    hasRescale = true;
  }
  Num(ds, DCM_RescaleIntercept, intercept);

  DcmItem* shared = Nested(ds, DCM_SharedFunctionalGroupsSequence);
  ReadFrameGroups(shared, position, hasPosition, h.Orientation, hasOrientation, h.PixelSpacing,
    h.SliceThickness, slope, intercept, hasRescale);

  DcmSequenceOfItems* perFrame = nullptr;
  ds->findAndGetSequence(DCM_PerFrameFunctionalGroupsSequence, perFrame);
  const bool enhanced = perFrame && perFrame->card() > 0;
  if (enhanced && static_cast<int>(perFrame->card()) != h.NumberOfFrames)
  {
    h.Kind = FileKind::NoImage;
    h.Problem = "PerFrameFunctionalGroupsSequence has " + std::to_string(perFrame->card()) +
      " items for " + std::to_string(h.NumberOfFrames) + " frames";
    return h;
  }
  for (int f = 0; f < h.NumberOfFrames; ++f)
  {
    Frame frame;
    frame.Index = f;
    std::copy(position, position + 3, frame.Position);
    bool framePosition = hasPosition;
    double frameSlope = slope, frameIntercept = intercept;
    if (enhanced)
    {
      double orientation[6];
      bool frameOrientation = false;
      std::copy(h.Orientation, h.Orientation + 6, orientation);
      double spacing[2] = { h.PixelSpacing[0], h.PixelSpacing[1] };
      double thickness = h.SliceThickness;
      framePosition = false;
      ReadFrameGroups(perFrame->getItem(f), frame.Position, framePosition, orientation,
        frameOrientation, spacing, thickness, frameSlope, frameIntercept, hasRescale);
      if (frameOrientation)
      {
        if (f == 0)
        {
          std::copy(orientation, orientation + 6, h.Orientation);
          hasOrientation = true;
        }
        else
        {
          for (int i = 0; i < 6; ++i)
          {
            if (std::abs(orientation[i] - h.Orientation[i]) > 1e-4)
            {
              h.Kind = FileKind::NoImage;
              h.Problem = "its frames have different orientations (frame " + std::to_string(f) + ")";
              return h;
            }
          }
        }
      }
      if (f == 0)
      {
        h.PixelSpacing[0] = spacing[0];
        h.PixelSpacing[1] = spacing[1];
        h.SliceThickness = thickness;
      }
    }
    else if (h.NumberOfFrames > 1 && hasPosition)
    {
      // Classic multi-frame (e.g. NM): frames are stacked along the normal from one position.
      const double step = h.SpacingBetweenSlices > 0 ? h.SpacingBetweenSlices : h.SliceThickness;
      if (step <= 0)
      {
        h.Kind = FileKind::NoImage;
        h.Problem = "a multi-frame image without per-frame positions or SpacingBetweenSlices";
        return h;
      }
      double normal[3];
      vtkMath::Cross(h.Orientation, h.Orientation + 3, normal);
      for (int i = 0; i < 3; ++i)
      {
        frame.Position[i] += f * step * normal[i];
      }
    }
    if (!framePosition)
    {
      h.Kind = FileKind::NoImage;
      h.Problem = "ImagePositionPatient is missing" +
        (h.NumberOfFrames > 1 ? " for frame " + std::to_string(f) : std::string());
      return h;
    }
    // Slope 0 would flatten the image to the intercept: it is always a writer's bug, read as 1.
    frame.Slope = frameSlope == 0.0 ? 1.0 : frameSlope;
    frame.Intercept = frameIntercept;
    h.Frames.push_back(frame);
  }
  (void)hasRescale;
  if (!hasOrientation)
  {
    h.Kind = FileKind::NoImage;
    h.Problem = "ImageOrientationPatient is missing";
    return h;
  }
  // Declared length of uncompressed pixel data against what the image needs: a short element is
  // found here, before anything is decoded.
  DcmElement* pixels = nullptr;
  if (h.Broken.empty() && !DcmXfer(ds->getOriginalXfer()).isEncapsulated() &&
    ds->findAndGetElement(DCM_PixelData, pixels).good() && pixels && h.BitsAllocated > 0)
  {
    const std::uint64_t need = std::uint64_t(h.Rows) * h.Columns * h.Samples * h.NumberOfFrames *
      ((h.BitsAllocated + 7) / 8);
    const std::uint64_t have = pixels->getLengthField();
    if (have < need)
    {
      // Kept as an image of its series, so that reading that series fails instead of quietly
      // leaving a hole where this slice belongs.
      h.Broken = "PixelData holds " + std::to_string(have) + " bytes, the image needs " +
        std::to_string(need) + " (truncated file?)";
    }
  }
  return h;
}

bool SameOrientation(const double* a, const double* b)
{
  for (int i = 0; i < 6; ++i)
  {
    if (std::abs(a[i] - b[i]) > 1e-4)
    {
      return false;
    }
  }
  return true;
}

std::string JoinFirst(const std::vector<std::string>& items, size_t n)
{
  std::string s;
  for (size_t i = 0; i < items.size() && i < n; ++i)
  {
    s += (i ? ", " : "") + items[i];
  }
  if (items.size() > n)
  {
    s += ", ... (" + std::to_string(items.size() - n) + " more)";
  }
  return s;
}

// Stored value -> normalised stored value: masked to BitsStored, sign-extended, MONOCHROME1
// inverted within the BitsStored range.
struct StoredFormat
{
  int Shift = 0;
  std::uint32_t Mask = 0xFFFF;
  int Bits = 16;
  bool Signed = false;
  bool Invert = false;
  inline int operator()(std::uint32_t raw) const
  {
    int v = static_cast<int>((raw >> this->Shift) & this->Mask);
    if (this->Signed && (v & (1 << (this->Bits - 1))))
    {
      v -= (1 << this->Bits);
    }
    if (this->Invert)
    {
      v = this->Signed ? -1 - v : static_cast<int>(this->Mask) - v;
    }
    return v;
  }
};

bool IsInteger(double v)
{
  return std::abs(v - std::round(v)) < 1e-6;
}
}

namespace
{
// A length for messages: at least one decimal ("1.0", "2.5"), up to three ("0.625"); `bare`
// drops a trailing ".0" ("1", "2.5"), for grid spacings.
std::string FormatMillimetres(double value, bool bare = false)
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
}

struct vtkMedVisDICOMSeriesReader::Internals
{
  std::vector<FileHeader> Headers;
  std::vector<SeriesGroup> Series;
  bool Scanned = false;
  vtkTimeStamp InputChanged;
  vtkTimeStamp ScanTime;
  std::string ScanError;
  // The selected series, sorted along the normal.
  std::vector<Frame> Frames;
  double Normal[3] = { 0, 0, 1 };
  double Direction[9] = { 1, 0, 0, 0, 1, 0, 0, 0, 1 };
  double Origin[3] = { 0, 0, 0 };
  double Spacing[3] = { 1, 1, 1 };
  int Dimensions[3] = { 0, 0, 0 };
  // Output slice positions along the normal (relative to the first slice) when resampling.
  std::vector<double> OutputPositions;
  bool Resample = false;
  bool CorrectTilt = false;
  // GetGeometrySummary(): what the geometry options changed (or would have changed).
  std::string GeometrySummary;
  std::vector<double> Window[2];
  std::string Modality, Description, PatientPosition, Photometric, TransferSyntax;
};

vtkCxxSetObjectMacro(vtkMedVisDICOMSeriesReader, FileNames, vtkStringArray);

vtkMedVisDICOMSeriesReader::vtkMedVisDICOMSeriesReader()
  : DirectoryName(nullptr)
  , FileNames(nullptr)
  , SeriesInstanceUID(nullptr)
  , SeriesIndex(-1)
  , ResampleToUniformSpacing(false)
  , CorrectGantryTilt(false)
  , PositionTolerance(0.01)
  , ParallelDecode(true)
  , PatientMatrix(vtkMatrix4x4::New())
  , SortedFileNames(vtkStringArray::New())
  , Impl(new Internals)
{
  this->SetNumberOfInputPorts(0);
  this->ResetResults();
}

vtkMedVisDICOMSeriesReader::~vtkMedVisDICOMSeriesReader()
{
  this->SetDirectoryName(nullptr);
  this->SetFileNames(nullptr);
  this->SetSeriesInstanceUID(nullptr);
  this->PatientMatrix->Delete();
  this->SortedFileNames->Delete();
}

void vtkMedVisDICOMSeriesReader::SetDirectoryName(const char* name)
{
  if ((name && this->DirectoryName && std::strcmp(name, this->DirectoryName) == 0) ||
    (!name && !this->DirectoryName))
  {
    return;
  }
  delete[] this->DirectoryName;
  this->DirectoryName = nullptr;
  if (name)
  {
    this->DirectoryName = new char[std::strlen(name) + 1];
    std::strcpy(this->DirectoryName, name);
  }
  this->Impl->InputChanged.Modified();
  this->Modified();
}

void vtkMedVisDICOMSeriesReader::ResetResults()
{
  this->SelectedSeries = -1;
  this->SliceSpacing = 0.0;
  this->SpacingMaxDeviation = 0.0;
  this->UnevenSpacing = false;
  this->GantryTiltAngle = 0.0;
  this->GantryTiltDetected = false;
  this->GantryTiltShift = 0.0;
  this->MinimumSliceGap = 0.0;
  this->MaximumSliceGap = 0.0;
  this->RescaleSlope = 1.0;
  this->RescaleIntercept = 0.0;
  this->RescaleVaries = false;
  this->BitsStored = 0;
  this->PixelRepresentation = 0;
  this->HasPixelPadding = false;
  this->PixelPaddingValue = 0.0;
  this->RescaledPixelPaddingValue = 0.0;
  this->PatientMatrix->Identity();
  this->SortedFileNames->Reset();
  this->Impl->Frames.clear();
  this->Impl->OutputPositions.clear();
  // Set again by each measurement: a resampled read followed by one with the option off must
  // not keep resampling (onto no slices at all).
  this->Impl->Resample = false;
  this->Impl->CorrectTilt = false;
  this->Impl->GeometrySummary.clear();
  this->Impl->Window[0].clear();
  this->Impl->Window[1].clear();
  this->Impl->Modality.clear();
  this->Impl->Description.clear();
  this->Impl->PatientPosition.clear();
  this->Impl->Photometric.clear();
  this->Impl->TransferSyntax.clear();
  this->Impl->Dimensions[0] = this->Impl->Dimensions[1] = this->Impl->Dimensions[2] = 0;
}

bool vtkMedVisDICOMSeriesReader::ScanIfNeeded()
{
  Internals& impl = *this->Impl;
  if (impl.Scanned && impl.ScanTime > impl.InputChanged &&
    (!this->FileNames || impl.ScanTime > this->FileNames->GetMTime()))
  {
    return impl.ScanError.empty();
  }
  impl.Scanned = true;
  impl.ScanTime.Modified();
  impl.ScanError.clear();
  impl.Headers.clear();
  impl.Series.clear();
  this->NumberOfSkippedFiles = 0;

  std::vector<std::string> paths;
  std::string source;
  if (this->FileNames && this->FileNames->GetNumberOfValues() > 0)
  {
    for (vtkIdType i = 0; i < this->FileNames->GetNumberOfValues(); ++i)
    {
      paths.push_back(this->FileNames->GetValue(i));
    }
    source = std::to_string(paths.size()) + " given files";
  }
  else if (this->DirectoryName && *this->DirectoryName)
  {
    source = std::string("directory '") + this->DirectoryName + "'";
    std::error_code ec;
    std::filesystem::directory_iterator it(this->DirectoryName, ec);
    if (ec)
    {
      impl.ScanError = "cannot list " + source + ": " + ec.message();
      return false;
    }
    for (const auto& entry : it)
    {
      std::error_code fec;
      if (entry.is_regular_file(fec))
      {
        paths.push_back(entry.path().string());
      }
    }
    // Directory order is arbitrary: sort so that ties (and the default series) are reproducible.
    std::sort(paths.begin(), paths.end());
  }
  else
  {
    impl.ScanError = "no input: call SetDirectoryName() or SetFileNames()";
    return false;
  }

  if (!dcmDataDict.isDictionaryLoaded())
  {
    impl.ScanError = "DCMTK has no data dictionary loaded (is DCMDICTPATH or the dcmtk package's "
                     "dicom.dic missing?)";
    return false;
  }
  RegisterCodecsOnce();

  impl.Headers.resize(paths.size());
  auto parse = [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType i = begin; i < end; ++i)
    {
      impl.Headers[i] = ReadHeader(paths[i]);
    }
  };
  if (this->ParallelDecode)
  {
    vtkSMPTools::For(0, static_cast<vtkIdType>(paths.size()), 8, parse);
  }
  else
  {
    parse(0, static_cast<vtkIdType>(paths.size()));
  }

  std::vector<std::string> notDicom, skipped;
  for (const FileHeader& h : impl.Headers)
  {
    if (h.Kind == FileKind::NotDICOM)
    {
      notDicom.push_back(std::filesystem::path(h.Path).filename().string());
    }
    else if (h.Kind != FileKind::Image)
    {
      skipped.push_back("'" + h.Path + "': " + h.Problem);
    }
  }
  this->NumberOfSkippedFiles = static_cast<int>(notDicom.size() + skipped.size());
  if (!notDicom.empty())
  {
    vtkWarningMacro(<< "skipped " << notDicom.size() << " file(s) that are not DICOM in "
                    << source << ": " << JoinFirst(notDicom, 5));
  }
  for (size_t i = 0; i < skipped.size() && i < 20; ++i)
  {
    vtkWarningMacro(<< "skipped DICOM file " << skipped[i]);
  }

  // Group by UID, then by what a vtkImageData cannot mix (matrix size, orientation, modality).
  for (int f = 0; f < static_cast<int>(impl.Headers.size()); ++f)
  {
    const FileHeader& h = impl.Headers[f];
    if (h.Kind != FileKind::Image)
    {
      continue;
    }
    SeriesGroup* match = nullptr;
    for (SeriesGroup& g : impl.Series)
    {
      if (g.UID == h.SeriesUID && g.Rows == h.Rows && g.Columns == h.Columns &&
        g.Modality == h.Modality && SameOrientation(g.Orientation, h.Orientation))
      {
        match = &g;
        break;
      }
    }
    if (!match)
    {
      impl.Series.emplace_back();
      match = &impl.Series.back();
      match->UID = h.SeriesUID;
      match->Rows = h.Rows;
      match->Columns = h.Columns;
      match->Modality = h.Modality;
      std::copy(h.Orientation, h.Orientation + 6, match->Orientation);
    }
    match->Files.push_back(f);
    match->NumberOfFrames += static_cast<int>(h.Frames.size());
  }
  // A split UID: name the files of every smaller group and what sets them apart from the largest.
  std::map<std::string, int> largest;
  for (int s = 0; s < static_cast<int>(impl.Series.size()); ++s)
  {
    auto it = largest.find(impl.Series[s].UID);
    if (it == largest.end() || impl.Series[s].NumberOfFrames > impl.Series[it->second].NumberOfFrames)
    {
      largest[impl.Series[s].UID] = s;
    }
  }
  std::map<std::string, std::vector<std::string>> splitReasons;
  for (int s = 0; s < static_cast<int>(impl.Series.size()); ++s)
  {
    const SeriesGroup& g = impl.Series[s];
    const SeriesGroup& ref = impl.Series[largest[g.UID]];
    if (&g == &ref)
    {
      continue;
    }
    std::ostringstream why;
    why << "'" << impl.Headers[g.Files[0]].Path << "'";
    if (g.Files.size() > 1)
    {
      why << " (and " << g.Files.size() - 1 << " more)";
    }
    if (g.Rows != ref.Rows || g.Columns != ref.Columns)
    {
      why << " has " << g.Columns << "x" << g.Rows << " pixels where the rest has " << ref.Columns
          << "x" << ref.Rows;
    }
    else if (g.Modality != ref.Modality)
    {
      why << " has modality " << g.Modality << " where the rest has " << ref.Modality;
    }
    else
    {
      why << " has another ImageOrientationPatient than the rest";
    }
    splitReasons[g.UID].push_back(why.str());
  }
  for (const auto& reason : splitReasons)
  {
    vtkWarningMacro(<< "series " << reason.first
                    << " mixes images that cannot share one volume; it was split: "
                    << JoinFirst(reason.second, 3));
  }
  if (impl.Series.empty())
  {
    impl.ScanError = "found no DICOM image in " + source +
      (paths.empty() ? std::string(" (it is empty)") : std::string());
    return false;
  }
  return true;
}

bool vtkMedVisDICOMSeriesReader::SelectAndMeasure()
{
  Internals& impl = *this->Impl;
  this->ResetResults();

  int chosen = -1;
  const std::string wanted = this->SeriesInstanceUID ? this->SeriesInstanceUID : "";
  for (int s = 0; s < static_cast<int>(impl.Series.size()); ++s)
  {
    const bool eligible = wanted.empty() ? true : impl.Series[s].UID == wanted;
    if (eligible && (chosen < 0 || impl.Series[s].NumberOfFrames > impl.Series[chosen].NumberOfFrames))
    {
      chosen = s;
    }
  }
  if (!wanted.empty() && chosen < 0)
  {
    std::vector<std::string> uids;
    for (const SeriesGroup& g : impl.Series)
    {
      uids.push_back(g.UID);
    }
    vtkErrorMacro(<< "series " << wanted << " is not among the series found: "
                  << JoinFirst(uids, 10));
    return false;
  }
  if (wanted.empty() && this->SeriesIndex >= 0)
  {
    if (this->SeriesIndex >= static_cast<int>(impl.Series.size()))
    {
      vtkErrorMacro(<< "SeriesIndex " << this->SeriesIndex << " is out of range: "
                    << impl.Series.size() << " series found");
      return false;
    }
    chosen = this->SeriesIndex;
  }
  const SeriesGroup& series = impl.Series[chosen];
  const FileHeader& first = impl.Headers[series.Files[0]];

  // Everything a decode needs must agree across the series, else values would be mixed up.
  for (int f : series.Files)
  {
    const FileHeader& h = impl.Headers[f];
    if (!h.Broken.empty())
    {
      vtkErrorMacro(<< "'" << h.Path << "': " << h.Broken << "; no volume is produced");
      return false;
    }
    if (IsJPEG2000(h.TransferSyntax))
    {
      vtkErrorMacro(<< "'" << h.Path << "' is JPEG 2000 compressed (transfer syntax "
                    << h.TransferSyntax
                    << "), which the free DCMTK cannot decode (JPEG 2000 is only in its "
                       "commercial module). Decompress it first, e.g. with gdcmconv --raw.");
      return false;
    }
    if (h.Samples != 1)
    {
      vtkErrorMacro(<< "'" << h.Path << "' has " << h.Samples
                    << " samples per pixel (colour); only grey-scale images are read");
      return false;
    }
    if (h.BitsAllocated != 8 && h.BitsAllocated != 16)
    {
      vtkErrorMacro(<< "'" << h.Path << "' has BitsAllocated " << h.BitsAllocated
                    << "; only 8 and 16 are supported");
      return false;
    }
    if (h.BitsStored < 1 || h.BitsStored > h.BitsAllocated || h.HighBit >= h.BitsAllocated ||
      h.HighBit + 1 < h.BitsStored)
    {
      vtkErrorMacro(<< "'" << h.Path << "' has inconsistent BitsAllocated/BitsStored/HighBit ("
                    << h.BitsAllocated << "/" << h.BitsStored << "/" << h.HighBit << ")");
      return false;
    }
    if (h.Photometric != "MONOCHROME1" && h.Photometric != "MONOCHROME2")
    {
      vtkErrorMacro(<< "'" << h.Path << "' has PhotometricInterpretation '" << h.Photometric
                    << "'; only MONOCHROME1/2 are read");
      return false;
    }
    if (h.PixelSpacing[0] <= 0 || h.PixelSpacing[1] <= 0)
    {
      vtkErrorMacro(<< "'" << h.Path << "' has a non-positive PixelSpacing");
      return false;
    }
    for (const Frame& fr : h.Frames)
    {
      impl.Frames.push_back(fr);
      impl.Frames.back().File = f;
    }
  }

  // Slice normal from the orientation: row x column (DICOM LPS, right-handed).
  double row[3] = { first.Orientation[0], first.Orientation[1], first.Orientation[2] };
  double col[3] = { first.Orientation[3], first.Orientation[4], first.Orientation[5] };
  if (vtkMath::Normalize(row) < 1e-6 || vtkMath::Normalize(col) < 1e-6 ||
    std::abs(vtkMath::Dot(row, col)) > 1e-3)
  {
    vtkErrorMacro(<< "'" << first.Path
                  << "' has an ImageOrientationPatient whose rows and columns are not "
                     "orthogonal unit vectors");
    return false;
  }
  double* n = impl.Normal;
  vtkMath::Cross(row, col, n);
  vtkMath::Normalize(n);
  for (int i = 0; i < 3; ++i)
  {
    impl.Direction[3 * i + 0] = row[i];
    impl.Direction[3 * i + 1] = col[i];
    impl.Direction[3 * i + 2] = n[i];
  }
  for (Frame& fr : impl.Frames)
  {
    fr.Projection = vtkMath::Dot(fr.Position, n);
  }
  std::stable_sort(impl.Frames.begin(), impl.Frames.end(),
    [](const Frame& a, const Frame& b) { return a.Projection < b.Projection; });

  // Duplicates: the same image twice is dropped, two different images at one place are an error.
  const double tol = this->PositionTolerance;
  for (size_t k = 1; k < impl.Frames.size();)
  {
    Frame& a = impl.Frames[k - 1];
    Frame& b = impl.Frames[k];
    if (b.Projection - a.Projection > std::max(tol, 1e-6))
    {
      ++k;
      continue;
    }
    const FileHeader& ha = impl.Headers[a.File];
    const FileHeader& hb = impl.Headers[b.File];
    if (!ha.SOPInstanceUID.empty() && ha.SOPInstanceUID == hb.SOPInstanceUID &&
      a.Index == b.Index)
    {
      vtkWarningMacro(<< "'" << hb.Path << "' is the same image as '" << ha.Path
                      << "' (same SOPInstanceUID); it was read once");
      impl.Frames.erase(impl.Frames.begin() + k);
      continue;
    }
    vtkErrorMacro(<< "'" << ha.Path << "' and '" << hb.Path << "'"
                  << (a.File == b.File ? " (frames " + std::to_string(a.Index) + " and " +
                          std::to_string(b.Index) + ")"
                                       : std::string())
                  << " lie at the same position (" << a.Projection
                  << " mm along the slice normal): duplicate slices, or a series with several "
                     "images per position (time, echoes), which this reader does not split");
    return false;
  }

  const int count = static_cast<int>(impl.Frames.size());
  const Frame& f0 = impl.Frames.front();
  const Frame& fn = impl.Frames.back();
  double spacing = 1.0;
  if (count > 1)
  {
    spacing = (fn.Projection - f0.Projection) / (count - 1);
    std::vector<double> gaps;
    for (int k = 1; k < count; ++k)
    {
      const double gap = impl.Frames[k].Projection - impl.Frames[k - 1].Projection;
      gaps.push_back(gap);
      this->MinimumSliceGap = k == 1 ? gap : std::min(this->MinimumSliceGap, gap);
      this->MaximumSliceGap = std::max(this->MaximumSliceGap, gap);
      this->SpacingMaxDeviation = std::max(this->SpacingMaxDeviation, std::abs(gap - spacing));
    }
    this->UnevenSpacing = this->SpacingMaxDeviation > tol;
    // In-plane drift of the positions: a sheared (gantry-tilted) stack.
    double drift = 0.0;
    for (const Frame& fr : impl.Frames)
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
    this->GantryTiltDetected = drift > tol;
    this->GantryTiltShift = drift;
    if (this->GantryTiltDetected && !this->CorrectGantryTilt)
    {
      vtkWarningMacro(<< "series " << series.UID << ": gantry tilt of " << this->GantryTiltAngle
                      << " degrees (sheared stack). Slices are stacked along the normal without "
                         "correction, so in-plane positions are off by up to "
                      << drift << " mm; CorrectGantryTiltOn() shifts them into place.");
    }
    impl.CorrectTilt = this->GantryTiltDetected && this->CorrectGantryTilt;
    if (this->UnevenSpacing)
    {
      if (this->ResampleToUniformSpacing)
      {
        std::vector<double> sorted = gaps;
        std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
        const double median = sorted[sorted.size() / 2];
        const double extent = fn.Projection - f0.Projection;
        int slices = static_cast<int>(std::floor(extent / median + 0.5)) + 1;
        // A tiny gap among large ones would blow the volume up: fall back to the mean.
        if (slices > 4 * count)
        {
          slices = count;
        }
        spacing = slices > 1 ? extent / (slices - 1) : spacing;
        impl.Resample = true;
        for (int m = 0; m < slices; ++m)
        {
          impl.OutputPositions.push_back(m * spacing);
        }
      }
      else
      {
        vtkWarningMacro(<< "series " << series.UID << ": uneven slice spacing, the gaps deviate "
                        << "by up to " << this->SpacingMaxDeviation << " mm from the mean "
                        << spacing
                        << " mm used for the volume; ResampleToUniformSpacingOn() resamples "
                           "onto a uniform grid.");
      }
    }
  }
  else
  {
    spacing = first.SpacingBetweenSlices > 0 ? first.SpacingBetweenSlices
                                             : (first.SliceThickness > 0 ? first.SliceThickness : 1.0);
  }
  this->SliceSpacing = spacing;

  impl.Dimensions[0] = series.Columns;
  impl.Dimensions[1] = series.Rows;
  impl.Dimensions[2] = impl.Resample ? static_cast<int>(impl.OutputPositions.size()) : count;
  // PixelSpacing is (between rows, between columns): x (i, along a row) uses the second value.
  impl.Spacing[0] = first.PixelSpacing[1];
  impl.Spacing[1] = first.PixelSpacing[0];
  impl.Spacing[2] = spacing;
  std::copy(f0.Position, f0.Position + 3, impl.Origin);

  // One line for applications: what the geometry options changed, or would have changed.
  {
    std::string& summary = impl.GeometrySummary;
    auto add = [&summary](const std::string& part) {
      summary += (summary.empty() ? "" : "; ") + part;
    };
    const double meanGap = count > 1 ? (fn.Projection - f0.Projection) / (count - 1) : spacing;
    const std::string gapRange = FormatMillimetres(this->MinimumSliceGap) + "-" +
      FormatMillimetres(this->MaximumSliceGap) + " mm";
    if (this->GantryTiltDetected)
    {
      char angle[32], shift[32];
      std::snprintf(angle, sizeof(angle), "%.1f", this->GantryTiltAngle);
      std::snprintf(shift, sizeof(shift), "%.1f", this->GantryTiltShift);
      if (impl.CorrectTilt)
      {
        add(std::string("corrected gantry tilt of ") + angle +
          " deg (slices shifted in-plane by up to " + shift +
          " mm, resampled to an orthogonal " + std::to_string(impl.Dimensions[0]) + "x" +
          std::to_string(impl.Dimensions[1]) + "x" + std::to_string(impl.Dimensions[2]) +
          " grid of " + FormatMillimetres(impl.Spacing[0], true) + "x" +
          FormatMillimetres(impl.Spacing[1], true) + "x" +
          FormatMillimetres(impl.Spacing[2], true) + " mm)");
      }
      else
      {
        add(std::string("gantry tilt of ") + angle +
          " deg not corrected (raw sheared stack, in-plane error up to " + shift + " mm)");
      }
    }
    if (this->UnevenSpacing)
    {
      if (impl.Resample)
      {
        add("resampled uneven slice spacing " + gapRange + " to " + FormatMillimetres(spacing) +
          " mm (" + std::to_string(count) + " -> " + std::to_string(impl.Dimensions[2]) +
          " slices)");
      }
      else
      {
        add("uneven slice spacing " + gapRange + " not resampled (raw stack at the mean " +
          FormatMillimetres(meanGap) + " mm)");
      }
    }
  }

  this->PatientMatrix->Identity();
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      this->PatientMatrix->SetElement(r, c, impl.Direction[3 * r + c] * impl.Spacing[c]);
    }
    this->PatientMatrix->SetElement(r, 3, impl.Origin[r]);
  }

  this->SelectedSeries = chosen;
  this->RescaleSlope = f0.Slope;
  this->RescaleIntercept = f0.Intercept;
  for (const Frame& fr : impl.Frames)
  {
    if (fr.Slope != f0.Slope || fr.Intercept != f0.Intercept)
    {
      this->RescaleVaries = true;
    }
    this->SortedFileNames->InsertNextValue(impl.Headers[fr.File].Path);
  }
  const FileHeader& h0 = impl.Headers[f0.File];
  this->BitsStored = h0.BitsStored;
  this->PixelRepresentation = h0.PixelRepresentation;
  this->HasPixelPadding = h0.HasPadding;
  this->PixelPaddingValue = h0.Padding;
  this->RescaledPixelPaddingValue = h0.Padding * f0.Slope + f0.Intercept;
  impl.Window[0] = h0.WindowCenter;
  impl.Window[1] = h0.WindowWidth;
  impl.Modality = h0.Modality;
  impl.Description = h0.Description;
  impl.PatientPosition = h0.PatientPosition;
  impl.Photometric = h0.Photometric;
  impl.TransferSyntax = h0.TransferSyntax;
  return true;
}

int vtkMedVisDICOMSeriesReader::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  const int empty[6] = { 0, -1, 0, -1, 0, -1 };
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), empty, 6);
  this->SetErrorCode(vtkErrorCode::NoError);
  if (!this->ScanIfNeeded())
  {
    this->ResetResults();
    vtkErrorMacro(<< this->Impl->ScanError);
    this->SetErrorCode(vtkErrorCode::FileFormatError);
    return 1;
  }
  if (!this->SelectAndMeasure())
  {
    this->ResetResults();
    this->SetErrorCode(vtkErrorCode::FileFormatError);
    return 1;
  }
  const Internals& impl = *this->Impl;
  const int extent[6] = { 0, impl.Dimensions[0] - 1, 0, impl.Dimensions[1] - 1, 0,
    impl.Dimensions[2] - 1 };
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  outInfo->Set(vtkDataObject::SPACING(), impl.Spacing, 3);
  outInfo->Set(vtkDataObject::ORIGIN(), impl.Origin, 3);
  outInfo->Set(vtkDataObject::DIRECTION(), impl.Direction, 9);
  // Prediction from the headers; RequestData settles the type from the decoded values.
  bool integer = true;
  double lo = 0, hi = 0;
  for (size_t k = 0; k < impl.Frames.size(); ++k)
  {
    const Frame& fr = impl.Frames[k];
    const FileHeader& h = impl.Headers[fr.File];
    const double smin = h.PixelRepresentation ? -std::ldexp(1.0, h.BitsStored - 1) : 0.0;
    const double smax = h.PixelRepresentation ? std::ldexp(1.0, h.BitsStored - 1) - 1
                                              : std::ldexp(1.0, h.BitsStored) - 1;
    const double a = smin * fr.Slope + fr.Intercept, b = smax * fr.Slope + fr.Intercept;
    lo = k ? std::min(lo, std::min(a, b)) : std::min(a, b);
    hi = k ? std::max(hi, std::max(a, b)) : std::max(a, b);
    integer = integer && IsInteger(fr.Slope) && IsInteger(fr.Intercept);
  }
  int type = VTK_FLOAT;
  if (integer && lo >= VTK_SHORT_MIN && hi <= VTK_SHORT_MAX)
  {
    type = VTK_SHORT;
  }
  else if (integer && lo >= 0 && hi <= VTK_UNSIGNED_SHORT_MAX)
  {
    type = VTK_UNSIGNED_SHORT;
  }
  else if (integer)
  {
    // Declared range too wide (e.g. signed 16 bit plus an intercept); real CT values fit int16.
    type = VTK_SHORT;
  }
  vtkDataObject::SetPointDataActiveScalarInfo(outInfo, type, 1);
  return 1;
}

namespace
{
// Linear interpolation between the two input slices around each output position (along the
// normal), in place of `data` (a volume of `count` slices of `plane` values).
template <typename T>
void ResampleSlices(const T* in, T* out, vtkIdType plane, const std::vector<double>& inPos,
  const std::vector<double>& outPos)
{
  vtkSMPTools::For(0, static_cast<vtkIdType>(outPos.size()), [&](vtkIdType b, vtkIdType e) {
    for (vtkIdType m = b; m < e; ++m)
    {
      const double z = outPos[m];
      size_t k = std::upper_bound(inPos.begin(), inPos.end(), z) - inPos.begin();
      k = std::min(std::max<size_t>(k, 1), inPos.size() - 1);
      const double t = std::min(1.0, std::max(0.0, (z - inPos[k - 1]) / (inPos[k] - inPos[k - 1])));
      const T* a = in + (k - 1) * plane;
      const T* c = in + k * plane;
      T* o = out + m * plane;
      for (vtkIdType p = 0; p < plane; ++p)
      {
        const double v = (1.0 - t) * a[p] + t * c[p];
        o[p] = std::is_floating_point<T>::value ? static_cast<T>(v)
                                                : static_cast<T>(std::floor(v + 0.5));
      }
    }
  });
}

// Bilinear in-plane shift of each slice by (dx[k], dy[k]) pixels: out(i, j) = in(i - dx, j - dy).
template <typename T>
void ShiftSlices(const T* in, T* out, int nx, int ny, int nz, const std::vector<double>& dx,
  const std::vector<double>& dy, T fill)
{
  vtkSMPTools::For(0, nz, [&](vtkIdType b, vtkIdType e) {
    for (vtkIdType k = b; k < e; ++k)
    {
      const T* s = in + k * vtkIdType(nx) * ny;
      T* o = out + k * vtkIdType(nx) * ny;
      for (int j = 0; j < ny; ++j)
      {
        const double y = j - dy[k];
        const int y0 = static_cast<int>(std::floor(y));
        const double ty = y - y0;
        for (int i = 0; i < nx; ++i)
        {
          const double x = i - dx[k];
          const int x0 = static_cast<int>(std::floor(x));
          const double tx = x - x0;
          if (x0 < 0 || y0 < 0 || x0 + 1 > nx - 1 || y0 + 1 > ny - 1)
          {
            // Exactly on the last row/column is still inside.
            if (x0 >= 0 && y0 >= 0 && x0 <= nx - 1 && y0 <= ny - 1 && tx == 0 && ty == 0)
            {
              o[vtkIdType(j) * nx + i] = s[vtkIdType(y0) * nx + x0];
            }
            else
            {
              o[vtkIdType(j) * nx + i] = fill;
            }
            continue;
          }
          const T* p = s + vtkIdType(y0) * nx + x0;
          const double v = (1 - ty) * ((1 - tx) * p[0] + tx * p[1]) +
            ty * ((1 - tx) * p[nx] + tx * p[nx + 1]);
          o[vtkIdType(j) * nx + i] = std::is_floating_point<T>::value
            ? static_cast<T>(v)
            : static_cast<T>(std::floor(v + 0.5));
        }
      }
    }
  });
}

}

int vtkMedVisDICOMSeriesReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkImageData* output = vtkImageData::GetData(outInfo);
  output->Initialize();
  Internals& impl = *this->Impl;
  if (impl.Frames.empty() || this->GetErrorCode() != vtkErrorCode::NoError)
  {
    return 1; // RequestInformation has reported why
  }
  const int nx = impl.Dimensions[0], ny = impl.Dimensions[1];
  const int count = static_cast<int>(impl.Frames.size());
  const vtkIdType plane = vtkIdType(nx) * ny;
  const vtkIdType voxels = plane * count;

  // Work units are files (a multi-frame file decodes all its frames with one parse).
  std::map<int, std::vector<int>> framesOfFile; // file -> output slices
  for (int k = 0; k < count; ++k)
  {
    framesOfFile[impl.Frames[k].File].push_back(k);
  }
  std::vector<int> files;
  for (const auto& entry : framesOfFile)
  {
    files.push_back(entry.first);
  }

  // The stored values are decoded straight into this buffer (16 bits per voxel), normalised in
  // place, then rescaled in place (short/ushort output) or into a float array.
  // malloc'ed so that a VTK array can take it over with VTK_DATA_ARRAY_FREE.
  struct FreeDeleter
  {
    void operator()(std::uint16_t* p) const { free(p); }
  };
  std::unique_ptr<std::uint16_t, FreeDeleter> owned(
    static_cast<std::uint16_t*>(malloc(static_cast<size_t>(voxels) * sizeof(std::uint16_t))));
  if (!owned)
  {
    vtkErrorMacro(<< "cannot allocate " << voxels * 2 / (1024 * 1024) << " MiB for the volume");
    this->SetErrorCode(vtkErrorCode::OutOfDiskSpaceError);
    return 1;
  }
  std::uint16_t* buffer = owned.get();

  std::vector<std::string> errors(files.size());
  auto decodeFile = [&](size_t u) {
    const int fileIndex = files[u];
    const FileHeader& h = impl.Headers[fileIndex];
    DcmFileFormat file;
    OFCondition status = file.loadFile(h.Path.c_str(), EXS_Unknown, EGL_noChange, 4096);
    DcmDataset* ds = file.getDataset();
    DcmElement* element = nullptr;
    if (status.good())
    {
      status = ds->findAndGetElement(DCM_PixelData, element);
    }
    DcmPixelData* pixels = element ? OFdynamic_cast(DcmPixelData*, element) : nullptr;
    if (status.bad() || !pixels)
    {
      errors[u] = "'" + h.Path + "': cannot read its PixelData (" + status.text() + ")";
      return;
    }
    StoredFormat format;
    format.Bits = h.BitsStored;
    format.Shift = h.HighBit + 1 - h.BitsStored;
    format.Mask = (h.BitsStored >= 32) ? 0xFFFFFFFFu : ((1u << h.BitsStored) - 1u);
    format.Signed = h.PixelRepresentation == 1;
    format.Invert = h.Photometric == "MONOCHROME1";
    DcmFileCache cache;
    for (int k : framesOfFile[fileIndex])
    {
      Frame& fr = impl.Frames[k];
      std::uint16_t* slot = buffer + k * plane;
      Uint32 startFragment = 0;
      OFString colorModel;
      status = pixels->getUncompressedFrame(ds, static_cast<Uint32>(fr.Index), startFragment, slot,
        static_cast<Uint32>(plane * 2), colorModel, &cache);
      if (status.bad())
      {
        errors[u] = "'" + h.Path + "'" +
          (h.NumberOfFrames > 1 ? " frame " + std::to_string(fr.Index) : std::string()) +
          ": cannot decode its pixel data (DCMTK: " + status.text() + "; transfer syntax " +
          h.TransferSyntax + ")";
        return;
      }
      int lo = std::numeric_limits<int>::max(), hi = std::numeric_limits<int>::min();
      if (h.BitsAllocated == 8)
      {
        // Widen bytes to 16 bits from the end backwards, so that nothing is overwritten early.
        const auto* bytes = reinterpret_cast<const std::uint8_t*>(slot);
        for (vtkIdType p = plane - 1; p >= 0; --p)
        {
          const int v = format(bytes[p]);
          lo = std::min(lo, v);
          hi = std::max(hi, v);
          slot[p] = static_cast<std::uint16_t>(v);
        }
      }
      else
      {
        for (vtkIdType p = 0; p < plane; ++p)
        {
          const int v = format(slot[p]);
          lo = std::min(lo, v);
          hi = std::max(hi, v);
          slot[p] = static_cast<std::uint16_t>(v); // two's complement for signed values
        }
      }
      fr.StoredMin = lo;
      fr.StoredMax = hi;
    }
  };

  // Batches: progress and abort are handled on this thread between them (observers of a GUI
  // must not be called from worker threads).
  const size_t batch = std::max<size_t>(16, files.size() / 20);
  this->UpdateProgress(0.0);
  for (size_t begin = 0; begin < files.size(); begin += batch)
  {
    const size_t end = std::min(files.size(), begin + batch);
    if (this->ParallelDecode)
    {
      vtkSMPTools::For(static_cast<vtkIdType>(begin), static_cast<vtkIdType>(end), 1,
        [&](vtkIdType b, vtkIdType e) {
          for (vtkIdType u = b; u < e; ++u)
          {
            decodeFile(static_cast<size_t>(u));
          }
        });
    }
    else
    {
      for (size_t u = begin; u < end; ++u)
      {
        decodeFile(u);
      }
    }
    for (size_t u = begin; u < end; ++u)
    {
      if (!errors[u].empty())
      {
        vtkErrorMacro(<< errors[u] << "; no volume is produced");
        this->SetErrorCode(vtkErrorCode::FileFormatError);
        return 1;
      }
    }
    this->UpdateProgress(0.9 * static_cast<double>(end) / files.size());
    if (this->GetAbortExecute())
    {
      output->Initialize();
      return 1;
    }
  }

  // The output type that holds every rescaled value exactly.
  bool integer = true;
  double lo = 0, hi = 0;
  for (int k = 0; k < count; ++k)
  {
    const Frame& fr = impl.Frames[k];
    const double a = fr.StoredMin * fr.Slope + fr.Intercept;
    const double b = fr.StoredMax * fr.Slope + fr.Intercept;
    lo = k ? std::min(lo, std::min(a, b)) : std::min(a, b);
    hi = k ? std::max(hi, std::max(a, b)) : std::max(a, b);
    integer = integer && IsInteger(fr.Slope) && IsInteger(fr.Intercept);
  }
  int type = VTK_FLOAT;
  if (integer && lo >= VTK_SHORT_MIN && hi <= VTK_SHORT_MAX)
  {
    type = VTK_SHORT;
  }
  else if (integer && lo >= 0 && hi <= VTK_UNSIGNED_SHORT_MAX)
  {
    type = VTK_UNSIGNED_SHORT;
  }

  vtkSmartPointer<vtkDataArray> scalars;
  vtkSmartPointer<vtkFloatArray> floats;
  if (type == VTK_FLOAT)
  {
    floats = vtkSmartPointer<vtkFloatArray>::New();
    floats->SetNumberOfValues(voxels);
  }
  float* floatOut = floats ? floats->GetPointer(0) : nullptr;
  vtkSMPTools::For(0, count, [&](vtkIdType b, vtkIdType e) {
    for (vtkIdType k = b; k < e; ++k)
    {
      const Frame& fr = impl.Frames[k];
      const bool isSigned = impl.Headers[fr.File].PixelRepresentation == 1;
      std::uint16_t* slot = buffer + k * plane;
      if (floatOut)
      {
        float* o = floatOut + k * plane;
        for (vtkIdType p = 0; p < plane; ++p)
        {
          const double v = isSigned ? static_cast<std::int16_t>(slot[p]) : slot[p];
          o[p] = static_cast<float>(v * fr.Slope + fr.Intercept);
        }
      }
      else
      {
        const long long slope = std::llround(fr.Slope), intercept = std::llround(fr.Intercept);
        if (slope == 1 && intercept == 0)
        {
          continue; // the normalised stored values already are the output values
        }
        for (vtkIdType p = 0; p < plane; ++p)
        {
          const long long v = isSigned ? static_cast<std::int16_t>(slot[p]) : slot[p];
          // Same width in and out: rescaling in place needs no second volume.
          slot[p] = static_cast<std::uint16_t>(v * slope + intercept);
        }
      }
    }
  });
  if (floats)
  {
    owned.reset(); // release the 16-bit volume before anything else is allocated
    scalars = floats;
  }
  else if (type == VTK_SHORT)
  {
    // The buffer becomes the output array: no copy.
    vtkNew<vtkShortArray> shorts;
    shorts->SetArray(reinterpret_cast<short*>(owned.release()), voxels, 0,
      vtkAbstractArray::VTK_DATA_ARRAY_FREE);
    scalars = shorts;
  }
  else
  {
    vtkNew<vtkUnsignedShortArray> ushorts;
    ushorts->SetArray(owned.release(), voxels, 0, vtkAbstractArray::VTK_DATA_ARRAY_FREE);
    scalars = ushorts;
  }
  this->UpdateProgress(0.95);

  // Optional geometry fixes, each one pass into a new array of the same type.
  if (impl.CorrectTilt || impl.Resample)
  {
    std::vector<double> inPos;
    for (const Frame& fr : impl.Frames)
    {
      inPos.push_back(fr.Projection - impl.Frames[0].Projection);
    }
    double range[2];
    scalars->GetRange(range);
    if (impl.CorrectTilt)
    {
      std::vector<double> dx(count), dy(count);
      const double* row = impl.Direction;
      for (int k = 0; k < count; ++k)
      {
        double d[3];
        vtkMath::Subtract(impl.Frames[k].Position, impl.Frames[0].Position, d);
        // Row direction is column 0 of the direction matrix, column direction column 1.
        const double r[3] = { row[0], row[3], row[6] };
        const double c[3] = { row[1], row[4], row[7] };
        dx[k] = vtkMath::Dot(d, r) / impl.Spacing[0];
        dy[k] = vtkMath::Dot(d, c) / impl.Spacing[1];
      }
      vtkSmartPointer<vtkDataArray> shifted;
      shifted.TakeReference(scalars->NewInstance());
      shifted->SetNumberOfTuples(voxels);
      switch (scalars->GetDataType())
      {
        vtkTemplateMacro(ShiftSlices(static_cast<VTK_TT*>(scalars->GetVoidPointer(0)),
          static_cast<VTK_TT*>(shifted->GetVoidPointer(0)), nx, ny, count, dx, dy,
          static_cast<VTK_TT>(range[0])));
      }
      scalars = shifted;
    }
    if (impl.Resample)
    {
      vtkSmartPointer<vtkDataArray> resampled;
      resampled.TakeReference(scalars->NewInstance());
      resampled->SetNumberOfTuples(plane * static_cast<vtkIdType>(impl.OutputPositions.size()));
      switch (scalars->GetDataType())
      {
        vtkTemplateMacro(ResampleSlices(static_cast<const VTK_TT*>(scalars->GetVoidPointer(0)),
          static_cast<VTK_TT*>(resampled->GetVoidPointer(0)), plane, inPos,
          impl.OutputPositions));
      }
      scalars = resampled;
    }
  }

  scalars->SetName("DICOMImage");
  output->SetExtent(0, nx - 1, 0, ny - 1, 0, impl.Dimensions[2] - 1);
  output->SetSpacing(impl.Spacing);
  output->SetOrigin(impl.Origin);
  output->SetDirectionMatrix(impl.Direction);
  output->GetPointData()->SetScalars(scalars);

  // Metadata travels with the data as field data.
  vtkFieldData* field = output->GetFieldData();
  auto addString = [field](const char* name, const std::string& value) {
    vtkNew<vtkStringArray> a;
    a->SetName(name);
    a->InsertNextValue(value);
    field->AddArray(a);
  };
  auto addDoubles = [field](const char* name, const double* values, int n) {
    vtkNew<vtkDoubleArray> a;
    a->SetName(name);
    for (int i = 0; i < n; ++i)
    {
      a->InsertNextValue(values[i]);
    }
    field->AddArray(a);
  };
  const SeriesGroup& series = impl.Series[this->SelectedSeries];
  addString("SeriesInstanceUID", series.UID);
  addString("Modality", impl.Modality);
  addString("SeriesDescription", impl.Description);
  addString("PatientPosition", impl.PatientPosition);
  addString("PhotometricInterpretation", impl.Photometric);
  addString("TransferSyntaxUID", impl.TransferSyntax);
  addDoubles("WindowCenter", impl.Window[0].data(), static_cast<int>(impl.Window[0].size()));
  addDoubles("WindowWidth", impl.Window[1].data(), static_cast<int>(impl.Window[1].size()));
  addDoubles("PatientMatrix", *this->PatientMatrix->Element, 16);
  const double rescale[2] = { this->RescaleSlope, this->RescaleIntercept };
  addDoubles("Rescale", rescale, 2);
  addDoubles("SpacingMaxDeviation", &this->SpacingMaxDeviation, 1);
  addDoubles("GantryTiltAngle", &this->GantryTiltAngle, 1);
  if (this->HasPixelPadding)
  {
    const double padding[2] = { this->PixelPaddingValue, this->RescaledPixelPaddingValue };
    addDoubles("PixelPaddingValue", padding, 2);
  }
  this->UpdateProgress(1.0);
  return 1;
}

const char* vtkMedVisDICOMSeriesReader::GetGeometrySummary()
{
  return this->Impl->GeometrySummary.c_str();
}

int vtkMedVisDICOMSeriesReader::GetNumberOfSeries()
{
  return static_cast<int>(this->Impl->Series.size());
}

const char* vtkMedVisDICOMSeriesReader::GetSeriesUID(int i)
{
  return (i >= 0 && i < this->GetNumberOfSeries()) ? this->Impl->Series[i].UID.c_str() : nullptr;
}

const char* vtkMedVisDICOMSeriesReader::GetSeriesDescriptionOf(int i)
{
  return (i >= 0 && i < this->GetNumberOfSeries())
    ? this->Impl->Headers[this->Impl->Series[i].Files[0]].Description.c_str()
    : nullptr;
}

const char* vtkMedVisDICOMSeriesReader::GetSeriesModality(int i)
{
  return (i >= 0 && i < this->GetNumberOfSeries()) ? this->Impl->Series[i].Modality.c_str()
                                                   : nullptr;
}

int vtkMedVisDICOMSeriesReader::GetSeriesNumberOfSlices(int i)
{
  return (i >= 0 && i < this->GetNumberOfSeries()) ? this->Impl->Series[i].NumberOfFrames : 0;
}

int vtkMedVisDICOMSeriesReader::GetSeriesColumns(int i)
{
  return (i >= 0 && i < this->GetNumberOfSeries()) ? this->Impl->Series[i].Columns : 0;
}

int vtkMedVisDICOMSeriesReader::GetSeriesRows(int i)
{
  return (i >= 0 && i < this->GetNumberOfSeries()) ? this->Impl->Series[i].Rows : 0;
}

vtkMatrix4x4* vtkMedVisDICOMSeriesReader::GetPatientMatrix()
{
  return this->PatientMatrix;
}

const char* vtkMedVisDICOMSeriesReader::GetModality()
{
  return this->Impl->Modality.c_str();
}

const char* vtkMedVisDICOMSeriesReader::GetSeriesDescription()
{
  return this->Impl->Description.c_str();
}

const char* vtkMedVisDICOMSeriesReader::GetPatientPosition()
{
  return this->Impl->PatientPosition.c_str();
}

const char* vtkMedVisDICOMSeriesReader::GetPhotometricInterpretation()
{
  return this->Impl->Photometric.c_str();
}

const char* vtkMedVisDICOMSeriesReader::GetTransferSyntaxUID()
{
  return this->Impl->TransferSyntax.c_str();
}

int vtkMedVisDICOMSeriesReader::GetNumberOfWindowPresets()
{
  return static_cast<int>(this->Impl->Window[0].size());
}

double vtkMedVisDICOMSeriesReader::GetWindowCenter(int i)
{
  return (i >= 0 && i < this->GetNumberOfWindowPresets()) ? this->Impl->Window[0][i] : 0.0;
}

double vtkMedVisDICOMSeriesReader::GetWindowWidth(int i)
{
  return (i >= 0 && i < this->GetNumberOfWindowPresets()) ? this->Impl->Window[1][i] : 0.0;
}

void vtkMedVisDICOMSeriesReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "DirectoryName: " << (this->DirectoryName ? this->DirectoryName : "(none)")
     << "\n";
  os << indent << "FileNames: " << (this->FileNames ? this->FileNames->GetNumberOfValues() : 0)
     << " files\n";
  os << indent << "SeriesInstanceUID: "
     << (this->SeriesInstanceUID ? this->SeriesInstanceUID : "(largest series)") << "\n";
  os << indent << "SeriesIndex: " << this->SeriesIndex << "\n";
  os << indent << "ResampleToUniformSpacing: " << this->ResampleToUniformSpacing << "\n";
  os << indent << "CorrectGantryTilt: " << this->CorrectGantryTilt << "\n";
  os << indent << "PositionTolerance: " << this->PositionTolerance << "\n";
  os << indent << "ParallelDecode: " << this->ParallelDecode << "\n";
  os << indent << "NumberOfSeries: " << this->Impl->Series.size() << "\n";
  os << indent << "SelectedSeries: " << this->SelectedSeries << "\n";
  os << indent << "NumberOfSkippedFiles: " << this->NumberOfSkippedFiles << "\n";
  os << indent << "SliceSpacing: " << this->SliceSpacing << "\n";
  os << indent << "SpacingMaxDeviation: " << this->SpacingMaxDeviation << "\n";
  os << indent << "GantryTiltAngle: " << this->GantryTiltAngle << "\n";
  os << indent << "GantryTiltShift: " << this->GantryTiltShift << "\n";
  os << indent << "MinimumSliceGap: " << this->MinimumSliceGap << "\n";
  os << indent << "MaximumSliceGap: " << this->MaximumSliceGap << "\n";
  os << indent << "GeometrySummary: " << this->Impl->GeometrySummary << "\n";
  os << indent << "Modality: " << this->Impl->Modality << "\n";
  os << indent << "RescaleSlope/Intercept: " << this->RescaleSlope << " / "
     << this->RescaleIntercept << (this->RescaleVaries ? " (varies)" : "") << "\n";
  os << indent << "PatientMatrix:\n";
  this->PatientMatrix->PrintSelf(os, indent.GetNextIndent());
}

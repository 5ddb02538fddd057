#include "Private/vtkMedVisDICOMScanner.h"

#include "vtkMath.h"
#include "vtkSMPTools.h"

#include "dcmtk/config/osconfig.h" // must come before any other DCMTK header
#include "dcmtk/dcmdata/dcdatset.h"
#include "dcmtk/dcmdata/dcdeftag.h"
#include "dcmtk/dcmdata/dcdict.h"
#include "dcmtk/dcmdata/dcfilefo.h"
#include "dcmtk/dcmdata/dcmetinf.h"
#include "dcmtk/dcmdata/dcsequen.h"
#include "dcmtk/dcmdata/dcxfer.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace medvis
{
namespace dicom
{
namespace
{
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
// length (4 GiB for a 266-byte file: padding-length-4gb.dcm of Testing/Fuzz/make_dicom_findings.py,
// found by fuzzing). Returns what was removed ("" if nothing); `removable` is false when such an
// object sits where it cannot be taken out (then nothing of the file may be read).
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

// A file is taken for DICOM when it has the Part 10 preamble ("DICM" at 128) or starts like a raw
// little-endian dataset (group 0002 or 0008, as old ACR-NEMA-style files do). Anything else is
// skipped without asking DCMTK, which would try to parse any bytes as an implicit-VR dataset.
bool Scanner::LooksLikeDICOM(const std::string& path)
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

namespace
{
bool Skip(FileHeader& h, FileKind kind, const std::string& problem)
{
  h.Kind = kind;
  h.Problem = problem;
  return false;
}

// Loads the header (values over 4 KiB stay on disk) and removes corrupted length fields before
// any value is read. False when the file is to be skipped (h says why); a damaged file that still
// names its series goes on, marked Broken.
bool Load(const std::string& path, DcmFileFormat& file, FileHeader& h)
{
  OFCondition status = file.loadFile(path.c_str(), EXS_Unknown, EGL_noChange, 4096);
  DcmDataset* ds = file.getDataset();
  std::string lengths; // corrupted length fields, removed before any value is read
  {
    std::error_code ec;
    const std::uintmax_t bytes = std::filesystem::file_size(path, ec);
    const Uint32 fileSize =
      ec ? 0 : static_cast<Uint32>(std::min<std::uintmax_t>(bytes, 0xFFFFFFFEu));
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
      return Skip(h, FileKind::Unreadable, lengths);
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
      return Skip(h, FileKind::Unreadable,
        std::string("DCMTK cannot parse it (") + status.text() + ")" +
          (lengths.empty() ? "" : ": " + lengths));
    }
  }
  if (!lengths.empty())
  {
    // The file stays in its series as broken: reading the series fails and says why.
    h.Broken += (h.Broken.empty() ? "" : "; ") + lengths;
  }
  return true;
}

// Transfer syntax, identity, matrix, bit layout, frame count, window presets, padding.
bool ReadImageAttributes(DcmFileFormat& file, FileHeader& h)
{
  DcmDataset* ds = file.getDataset();
  h.TransferSyntax = Str(file.getMetaInfo(), DCM_TransferSyntaxUID);
  if (h.TransferSyntax.empty())
  {
    h.TransferSyntax = DcmXfer(ds->getOriginalXfer()).getXferID();
  }
  if (h.Broken.empty() && !ds->tagExists(DCM_PixelData))
  {
    return Skip(h, FileKind::NoImage,
      "it has no PixelData (not an image: a report, a presentation state, ...)");
  }
  h.Kind = FileKind::Image;
  h.SeriesUID = Str(ds, DCM_SeriesInstanceUID);
  h.SOPInstanceUID = Str(ds, DCM_SOPInstanceUID);
  h.Modality = Str(ds, DCM_Modality);
  h.Description = Str(ds, DCM_SeriesDescription);
  h.PatientPosition = Str(ds, DCM_PatientPosition);
  h.Photometric = Str(ds, DCM_PhotometricInterpretation);
  Uint16 u16 = 0;
  auto getU16 = [&](const DcmTagKey& tag, int& out)
  {
    if (ds->findAndGetUint16(tag, u16).good())
    {
      out = u16;
      return true;
    }
    return false;
  };
  if (!getU16(DCM_Rows, h.Rows) || !getU16(DCM_Columns, h.Columns) || h.Rows == 0 || h.Columns == 0)
  {
    return Skip(h, FileKind::NoImage, "Rows or Columns is missing or zero");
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
  return true;
}

// What the classic attributes and the shared functional groups say for every frame.
struct FrameDefaults
{
  double Position[3] = { 0, 0, 0 };
  bool HasPosition = false;
  bool HasOrientation = false;
  double Slope = 1.0, Intercept = 0.0;
  bool HasRescale = false;
};

// One frame of an enhanced file: its functional groups override the defaults; the first frame's
// orientation, pixel spacing and thickness stand for the file, later ones must agree.
bool ReadEnhancedFrame(
  DcmItem* groups, int f, FrameDefaults& defaults, FileHeader& h, Frame& frame, bool& hasPosition)
{
  double orientation[6];
  bool frameOrientation = false;
  std::copy(h.Orientation, h.Orientation + 6, orientation);
  double spacing[2] = { h.PixelSpacing[0], h.PixelSpacing[1] };
  double thickness = h.SliceThickness;
  hasPosition = false;
  ReadFrameGroups(groups, frame.Position, hasPosition, orientation, frameOrientation, spacing,
    thickness, frame.Slope, frame.Intercept, defaults.HasRescale);
  if (frameOrientation)
  {
    if (f == 0)
    {
      std::copy(orientation, orientation + 6, h.Orientation);
      defaults.HasOrientation = true;
    }
    else
    {
      for (int i = 0; i < 6; ++i)
      {
        if (std::abs(orientation[i] - h.Orientation[i]) > 1e-4)
        {
          return Skip(h, FileKind::NoImage,
            "its frames have different orientations (frame " + std::to_string(f) + ")");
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
  return true;
}

// Position, orientation, pixel spacing and rescale of each frame: classic attributes first, an
// enhanced file's functional groups override them; a classic multi-frame file's frames are
// stacked along the normal from its one position.
bool ReadFrames(DcmDataset* ds, FileHeader& h)
{
  FrameDefaults defaults;
  defaults.HasPosition = ReadVector(ds, DCM_ImagePositionPatient, defaults.Position, 3);
  defaults.HasOrientation = ReadVector(ds, DCM_ImageOrientationPatient, h.Orientation, 6);
  ReadVector(ds, DCM_PixelSpacing, h.PixelSpacing, 2);
  Num(ds, DCM_SliceThickness, h.SliceThickness);
  Num(ds, DCM_SpacingBetweenSlices, h.SpacingBetweenSlices);
  if (Num(ds, DCM_RescaleSlope, defaults.Slope))
  {
    defaults.HasRescale = true;
  }
  Num(ds, DCM_RescaleIntercept, defaults.Intercept);

  DcmItem* shared = Nested(ds, DCM_SharedFunctionalGroupsSequence);
  ReadFrameGroups(shared, defaults.Position, defaults.HasPosition, h.Orientation,
    defaults.HasOrientation, h.PixelSpacing, h.SliceThickness, defaults.Slope, defaults.Intercept,
    defaults.HasRescale);

  DcmSequenceOfItems* perFrame = nullptr;
  ds->findAndGetSequence(DCM_PerFrameFunctionalGroupsSequence, perFrame);
  const bool enhanced = perFrame && perFrame->card() > 0;
  if (enhanced && static_cast<int>(perFrame->card()) != h.NumberOfFrames)
  {
    return Skip(h, FileKind::NoImage,
      "PerFrameFunctionalGroupsSequence has " + std::to_string(perFrame->card()) + " items for " +
        std::to_string(h.NumberOfFrames) + " frames");
  }
  for (int f = 0; f < h.NumberOfFrames; ++f)
  {
    Frame frame;
    frame.Index = f;
    std::copy(defaults.Position, defaults.Position + 3, frame.Position);
    bool framePosition = defaults.HasPosition;
    frame.Slope = defaults.Slope;
    frame.Intercept = defaults.Intercept;
    if (enhanced)
    {
      if (!ReadEnhancedFrame(perFrame->getItem(f), f, defaults, h, frame, framePosition))
      {
        return false;
      }
    }
    else if (h.NumberOfFrames > 1 && defaults.HasPosition)
    {
      // Classic multi-frame (e.g. NM): frames are stacked along the normal from one position.
      const double step = h.SpacingBetweenSlices > 0 ? h.SpacingBetweenSlices : h.SliceThickness;
      if (step <= 0)
      {
        return Skip(h, FileKind::NoImage,
          "a multi-frame image without per-frame positions or SpacingBetweenSlices");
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
      return Skip(h, FileKind::NoImage,
        "ImagePositionPatient is missing" +
          (h.NumberOfFrames > 1 ? " for frame " + std::to_string(f) : std::string()));
    }
    // Slope 0 would flatten the image to the intercept: it is always a writer's bug, read as 1.
    frame.Slope = frame.Slope == 0.0 ? 1.0 : frame.Slope;
    h.Frames.push_back(frame);
  }
  if (!defaults.HasOrientation)
  {
    return Skip(h, FileKind::NoImage, "ImageOrientationPatient is missing");
  }
  return true;
}

// Declared length of uncompressed pixel data against what the image needs: a short element is
// found here, before anything is decoded.
void CheckPixelLength(DcmDataset* ds, FileHeader& h)
{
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
}
}

// Parses one file's header (pixel data is left on disk: values over 4 KiB are not loaded).
FileHeader Scanner::ReadHeader(const std::string& path)
{
  FileHeader h;
  h.Path = path;
  if (!LooksLikeDICOM(path))
  {
    return h;
  }
  DcmFileFormat file;
  if (Load(path, file, h) && ReadImageAttributes(file, h) && ReadFrames(file.getDataset(), h))
  {
    CheckPixelLength(file.getDataset(), h);
  }
  return h;
}

std::string Scanner::ListFiles(const std::vector<std::string>& fileNames, const char* directory,
  std::vector<std::string>& paths, std::string& source)
{
  paths.clear();
  if (!fileNames.empty())
  {
    paths = fileNames;
    source = std::to_string(paths.size()) + " given files";
    return std::string();
  }
  if (!directory || !*directory)
  {
    return "no input: call SetDirectoryName() or SetFileNames()";
  }
  source = std::string("directory '") + directory + "'";
  std::error_code ec;
  std::filesystem::directory_iterator it(directory, ec);
  if (ec)
  {
    return "cannot list " + source + ": " + ec.message();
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
  return std::string();
}

Scanner::Result Scanner::Scan(
  const std::vector<std::string>& paths, const std::string& source, bool parallel)
{
  Result result;
  if (!dcmDataDict.isDictionaryLoaded())
  {
    result.Error = "DCMTK has no data dictionary loaded (is DCMDICTPATH or the dcmtk package's "
                   "dicom.dic missing?)";
    return result;
  }
  std::vector<FileHeader>& headers = result.Headers;
  headers.resize(paths.size());
  auto parse = [&](vtkIdType begin, vtkIdType end)
  {
    for (vtkIdType i = begin; i < end; ++i)
    {
      headers[i] = ReadHeader(paths[i]);
    }
  };
  if (parallel)
  {
    vtkSMPTools::For(0, static_cast<vtkIdType>(paths.size()), 8, parse);
  }
  else
  {
    parse(0, static_cast<vtkIdType>(paths.size()));
  }

  std::vector<std::string> notDicom, skipped;
  for (const FileHeader& h : headers)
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
  result.NumberOfSkippedFiles = static_cast<int>(notDicom.size() + skipped.size());
  if (!notDicom.empty())
  {
    result.Warnings.push_back("skipped " + std::to_string(notDicom.size()) +
      " file(s) that are not DICOM in " + source + ": " + JoinFirst(notDicom, 5));
  }
  for (size_t i = 0; i < skipped.size() && i < 20; ++i)
  {
    result.Warnings.push_back("skipped DICOM file " + skipped[i]);
  }

  result.Series = Group(headers, result.Warnings);
  if (result.Series.empty())
  {
    result.Error = "found no DICOM image in " + source +
      (paths.empty() ? std::string(" (it is empty)") : std::string());
  }
  return result;
}

std::vector<SeriesGroup> Scanner::Group(
  const std::vector<FileHeader>& headers, std::vector<std::string>& warnings)
{
  std::vector<SeriesGroup> series;
  // Group by UID, then by what a vtkImageData cannot mix (matrix size, orientation, modality).
  for (int f = 0; f < static_cast<int>(headers.size()); ++f)
  {
    const FileHeader& h = headers[f];
    if (h.Kind != FileKind::Image)
    {
      continue;
    }
    SeriesGroup* match = nullptr;
    for (SeriesGroup& g : series)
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
      series.emplace_back();
      match = &series.back();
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
  for (int s = 0; s < static_cast<int>(series.size()); ++s)
  {
    auto it = largest.find(series[s].UID);
    if (it == largest.end() || series[s].NumberOfFrames > series[it->second].NumberOfFrames)
    {
      largest[series[s].UID] = s;
    }
  }
  std::map<std::string, std::vector<std::string>> splitReasons;
  for (int s = 0; s < static_cast<int>(series.size()); ++s)
  {
    const SeriesGroup& g = series[s];
    const SeriesGroup& ref = series[largest[g.UID]];
    if (&g == &ref)
    {
      continue;
    }
    std::ostringstream why;
    why << "'" << headers[g.Files[0]].Path << "'";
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
    warnings.push_back("series " + reason.first +
      " mixes images that cannot share one volume; it was split: " + JoinFirst(reason.second, 3));
  }
  return series;
}

int Scanner::Choose(
  const std::vector<SeriesGroup>& series, const std::string& uid, int index, std::string& error)
{
  int chosen = -1;
  for (int s = 0; s < static_cast<int>(series.size()); ++s)
  {
    const bool eligible = uid.empty() ? true : series[s].UID == uid;
    if (eligible && (chosen < 0 || series[s].NumberOfFrames > series[chosen].NumberOfFrames))
    {
      chosen = s;
    }
  }
  if (!uid.empty() && chosen < 0)
  {
    std::vector<std::string> uids;
    for (const SeriesGroup& g : series)
    {
      uids.push_back(g.UID);
    }
    error = "series " + uid + " is not among the series found: " + JoinFirst(uids, 10);
    return -1;
  }
  if (uid.empty() && index >= 0)
  {
    if (index >= static_cast<int>(series.size()))
    {
      error = "SeriesIndex " + std::to_string(index) +
        " is out of range: " + std::to_string(series.size()) + " series found";
      return -1;
    }
    chosen = index;
  }
  if (chosen < 0)
  {
    error = "no series found";
  }
  return chosen;
}
}
}

// What the DICOM reader's steps know about one file and one series: plain values, no DCMTK type.
//
// What it does: holds one file's header as the scanner read it (vtkMedVisDICOMFileHeader), one
// image plane of it (vtkMedVisDICOMFrame: a single-frame file or one frame of a multi-frame file)
// and one group of files that can share a volume (vtkMedVisDICOMSeriesGroup). What it does not:
// read, check or compute anything; each step (scanner, slice geometry, pixel decoder) documents
// which fields it fills and which it reads. Cost: none (data only), so that the geometry step
// and its tests need neither DCMTK nor a file.
#ifndef vtkMedVisDICOMHeader_h
#define vtkMedVisDICOMHeader_h

#include <string>
#include <vector>

namespace medvis
{
namespace dicom
{
// One image plane: a single-frame file or one frame of a multi-frame file.
struct Frame
{
  int File = -1; // index of its file in the scan's list of headers
  int Index = 0; // frame number inside the file
  double Position[3] = { 0, 0, 0 };
  double Slope = 1.0;
  double Intercept = 0.0;
  double Projection = 0.0; // position along the slice normal, mm (set by the slice geometry)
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

// "a, b, c, ... (N more)": the first `n` items of a list, for messages.
std::string JoinFirst(const std::vector<std::string>& items, size_t n);
}
}

#endif

#include "vtkMedVisDICOMSeriesReader.h"

#include "Private/vtkMedVisDICOMHeader.h"
#include "Private/vtkMedVisDICOMOutputType.h"
#include "Private/vtkMedVisDICOMPixelDecoder.h"
#include "Private/vtkMedVisDICOMScanner.h"
#include "Private/vtkMedVisDICOMSliceGeometry.h"
#include "Private/vtkMedVisDICOMStackCorrection.h"

#include "vtkDoubleArray.h"
#include "vtkErrorCode.h"
#include "vtkExtentTranslator.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

// The reader is a sequence of steps, each in Private/ with its own tests:
// Scanner (headers, series), SliceGeometry (order, duplicates, spacing, tilt), PixelDecoder
// (decode, normalise, rescale), ChooseScalarType (the output type), StackCorrection (tilt
// correction and uniform resampling). This file runs them and turns their results and
// messages into the reader's API, warnings and errors.
using namespace medvis::dicom;

vtkStandardNewMacro(vtkMedVisDICOMSeriesReader);

struct vtkMedVisDICOMSeriesReader::Internals
{
  std::vector<FileHeader> Headers;
  std::vector<SeriesGroup> Series;
  bool Scanned = false;
  vtkTimeStamp InputChanged;
  vtkTimeStamp ScanTime;
  std::string ScanError;
  // The selected series, sorted along the normal, and its measured geometry.
  std::vector<Frame> Frames;
  SliceGeometry Geometry;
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
  , SlabPieces(false)
  , NumberOfDecodedSlices(0)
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
  // A fresh measurement each time: a resampled read followed by one with the option off must
  // not keep resampling (onto no slices at all).
  this->Impl->Geometry = SliceGeometry();
  this->Impl->Window[0].clear();
  this->Impl->Window[1].clear();
  this->Impl->Modality.clear();
  this->Impl->Description.clear();
  this->Impl->PatientPosition.clear();
  this->Impl->Photometric.clear();
  this->Impl->TransferSyntax.clear();
}

// Step 1: list the files and scan their headers into series, again only when the input changed.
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

  std::vector<std::string> names, paths;
  for (vtkIdType i = 0; this->FileNames && i < this->FileNames->GetNumberOfValues(); ++i)
  {
    names.push_back(this->FileNames->GetValue(i));
  }
  std::string source;
  impl.ScanError = Scanner::ListFiles(names, this->DirectoryName, paths, source);
  if (!impl.ScanError.empty())
  {
    return false;
  }
  Scanner::Result scan = Scanner::Scan(paths, source, this->ParallelDecode);
  for (const std::string& warning : scan.Warnings)
  {
    vtkWarningMacro(<< warning);
  }
  impl.Headers = std::move(scan.Headers);
  impl.Series = std::move(scan.Series);
  this->NumberOfSkippedFiles = scan.NumberOfSkippedFiles;
  impl.ScanError = scan.Error;
  return impl.ScanError.empty();
}

// Step 2: which series to read (SeriesInstanceUID, SeriesIndex or the largest).
bool vtkMedVisDICOMSeriesReader::SelectSeries()
{
  std::string error;
  this->SelectedSeries = Scanner::Choose(this->Impl->Series,
    this->SeriesInstanceUID ? this->SeriesInstanceUID : "", this->SeriesIndex, error);
  if (this->SelectedSeries < 0)
  {
    vtkErrorMacro(<< error);
    return false;
  }
  return true;
}

// Step 3: every file of the series must be decodable the same way; collects its frames.
bool vtkMedVisDICOMSeriesReader::CollectFrames()
{
  Internals& impl = *this->Impl;
  for (int f : impl.Series[this->SelectedSeries].Files)
  {
    const FileHeader& h = impl.Headers[f];
    std::string problem = PixelDecoder::CheckSupported(h);
    if (problem.empty() && (h.PixelSpacing[0] <= 0 || h.PixelSpacing[1] <= 0))
    {
      problem = "'" + h.Path + "' has a non-positive PixelSpacing";
    }
    if (!problem.empty())
    {
      vtkErrorMacro(<< problem);
      return false;
    }
    for (const Frame& fr : h.Frames)
    {
      impl.Frames.push_back(fr);
      impl.Frames.back().File = f;
    }
  }
  return true;
}

// Step 4: order, duplicates, spacing and tilt of the frames, and the output grid.
bool vtkMedVisDICOMSeriesReader::MeasureGeometry()
{
  Internals& impl = *this->Impl;
  const SeriesGroup& series = impl.Series[this->SelectedSeries];
  SliceGeometry& geometry = impl.Geometry;
  geometry.Tolerance = this->PositionTolerance;
  geometry.ResampleToUniformSpacing = this->ResampleToUniformSpacing;
  geometry.CorrectGantryTilt = this->CorrectGantryTilt;
  geometry.SeriesUID = series.UID;
  const bool ok = geometry.Compute(impl.Headers[series.Files[0]], impl.Headers, impl.Frames);
  for (const std::string& warning : geometry.Warnings)
  {
    vtkWarningMacro(<< warning);
  }
  if (!ok)
  {
    vtkErrorMacro(<< geometry.Error);
  }
  return ok;
}

// Step 5: the measurements and metadata of the series as the reader's getters show them.
void vtkMedVisDICOMSeriesReader::PublishSeries()
{
  Internals& impl = *this->Impl;
  const SliceGeometry& g = impl.Geometry;
  this->SliceSpacing = g.SliceSpacing;
  this->SpacingMaxDeviation = g.SpacingMaxDeviation;
  this->UnevenSpacing = g.UnevenSpacing;
  this->GantryTiltAngle = g.GantryTiltAngle;
  this->GantryTiltDetected = g.GantryTiltDetected;
  this->GantryTiltShift = g.GantryTiltShift;
  this->MinimumSliceGap = g.MinimumSliceGap;
  this->MaximumSliceGap = g.MaximumSliceGap;
  this->PatientMatrix->Identity();
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      this->PatientMatrix->SetElement(r, c, g.Direction[3 * r + c] * g.Spacing[c]);
    }
    this->PatientMatrix->SetElement(r, 3, g.Origin[r]);
  }

  const Frame& f0 = impl.Frames.front();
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
}

// Step 6: the output's grid and its scalar type as predicted from the headers.
void vtkMedVisDICOMSeriesReader::SetOutputInformation(vtkInformation* outInfo)
{
  const Internals& impl = *this->Impl;
  const SliceGeometry& g = impl.Geometry;
  const int extent[6] = { 0, g.Dimensions[0] - 1, 0, g.Dimensions[1] - 1, 0, g.Dimensions[2] - 1 };
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  outInfo->Set(vtkDataObject::SPACING(), g.Spacing, 3);
  outInfo->Set(vtkDataObject::ORIGIN(), g.Origin, 3);
  outInfo->Set(vtkDataObject::DIRECTION(), g.Direction, 9);
  // Prediction from the headers; RequestData settles the type from the decoded values.
  std::vector<StoredRange> declared;
  for (const Frame& fr : impl.Frames)
  {
    const FileHeader& h = impl.Headers[fr.File];
    declared.push_back(
      DeclaredRange(h.BitsStored, h.PixelRepresentation != 0, fr.Slope, fr.Intercept));
  }
  vtkDataObject::SetPointDataActiveScalarInfo(
    outInfo, ChooseScalarType(declared, RangeSource::Declared), 1);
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
  this->ResetResults();
  if (!this->SelectSeries() || !this->CollectFrames() || !this->MeasureGeometry())
  {
    this->ResetResults();
    this->SetErrorCode(vtkErrorCode::FileFormatError);
    return 1;
  }
  this->PublishSeries();
  this->SetOutputInformation(outInfo);
  // Pieces (ParaView's ranks, vtkAlgorithm::UpdatePiece/UpdateExtent): RequestData reads only
  // the slices of the update extent, each cut to its rectangle. Not with a tilt correction or a
  // resampling, which mix neighbouring slices into each output slice: then the whole volume is
  // read (by piece 0 only: the executive does not run a source for the other pieces).
  // Slab pieces are cut here (RequestData), not by the executive: see the class doc.
  const SliceGeometry& g = this->Impl->Geometry;
  outInfo->Remove(vtkAlgorithm::CAN_PRODUCE_SUB_EXTENT());
  outInfo->Remove(vtkAlgorithm::CAN_HANDLE_PIECE_REQUEST());
  if (!g.CorrectTilt && !g.Resample)
  {
    outInfo->Set(this->SlabPieces ? vtkAlgorithm::CAN_HANDLE_PIECE_REQUEST()
                                  : vtkAlgorithm::CAN_PRODUCE_SUB_EXTENT(),
      1);
  }
  return 1;
}

// RequestData step 1: the files of the slices ext[4]..ext[5] decoded into `buffer`, each slice
// cut to [ext[0], ext[1]] x [ext[2], ext[3]] (in parallel, by batches: progress and abort are
// handled on this thread between them, since observers of a GUI must not be called from worker
// threads). False on an error (reported) or an abort.
bool vtkMedVisDICOMSeriesReader::DecodeSeries(unsigned short* buffer, const int ext[6])
{
  Internals& impl = *this->Impl;
  const SliceGeometry& g = impl.Geometry;
  PixelDecoder::Slots slots;
  slots.Buffer = buffer;
  slots.Columns = g.Dimensions[0];
  slots.Rows = g.Dimensions[1];
  slots.FirstSlice = ext[4];
  std::copy(ext, ext + 4, slots.Rect);
  // Work units are files (a multi-frame file decodes all its frames with one parse).
  std::map<int, std::vector<int>> framesOfFile; // file -> output slices
  for (int k = ext[4]; k <= ext[5]; ++k)
  {
    framesOfFile[impl.Frames[k].File].push_back(k);
  }
  std::vector<int> files;
  for (const auto& entry : framesOfFile)
  {
    files.push_back(entry.first);
  }
  std::vector<std::string> errors(files.size());
  auto decode = [&](size_t u)
  {
    errors[u] =
      PixelDecoder::DecodeFile(impl.Headers[files[u]], impl.Frames, framesOfFile[files[u]], slots);
  };
  const size_t batch = std::max<size_t>(16, files.size() / 20);
  this->UpdateProgress(0.0);
  for (size_t begin = 0; begin < files.size(); begin += batch)
  {
    const size_t end = std::min(files.size(), begin + batch);
    if (this->ParallelDecode)
    {
      vtkSMPTools::For(static_cast<vtkIdType>(begin), static_cast<vtkIdType>(end), 1,
        [&](vtkIdType b, vtkIdType e)
        {
          for (vtkIdType u = b; u < e; ++u)
          {
            decode(static_cast<size_t>(u));
          }
        });
    }
    else
    {
      for (size_t u = begin; u < end; ++u)
      {
        decode(u);
      }
    }
    for (size_t u = begin; u < end; ++u)
    {
      if (!errors[u].empty())
      {
        vtkErrorMacro(<< errors[u] << "; no volume is produced");
        this->SetErrorCode(vtkErrorCode::FileFormatError);
        return false;
      }
    }
    this->UpdateProgress(0.9 * static_cast<double>(end) / files.size());
    if (this->GetAbortExecute())
    {
      return false;
    }
  }
  return true;
}

// RequestData step 3: tilt correction and uniform resampling, when measured and asked for.
vtkSmartPointer<vtkDataArray> vtkMedVisDICOMSeriesReader::CorrectGeometry(vtkDataArray* scalars)
{
  const Internals& impl = *this->Impl;
  const SliceGeometry& g = impl.Geometry;
  if (!g.CorrectTilt && !g.Resample)
  {
    return scalars;
  }
  StackCorrection correct;
  correct.Columns = g.Dimensions[0];
  correct.Rows = g.Dimensions[1];
  correct.Spacing[0] = g.Spacing[0];
  correct.Spacing[1] = g.Spacing[1];
  for (int i = 0; i < 3; ++i)
  {
    // Row direction is column 0 of the direction matrix, column direction column 1.
    correct.Row[i] = g.Direction[3 * i + 0];
    correct.Column[i] = g.Direction[3 * i + 1];
    correct.Normal[i] = g.Direction[3 * i + 2];
  }
  for (const Frame& fr : impl.Frames)
  {
    correct.Positions.push_back({ fr.Position[0], fr.Position[1], fr.Position[2] });
  }
  correct.CorrectTilt = g.CorrectTilt;
  if (g.Resample)
  {
    correct.OutputPositions = g.OutputPositions;
  }
  return correct(scalars);
}

// RequestData step 4: metadata travels with the data as field data.
void vtkMedVisDICOMSeriesReader::AddFieldData(vtkImageData* output)
{
  const Internals& impl = *this->Impl;
  vtkFieldData* field = output->GetFieldData();
  auto addString = [field](const char* name, const std::string& value)
  {
    vtkNew<vtkStringArray> a;
    a->SetName(name);
    a->InsertNextValue(value);
    field->AddArray(a);
  };
  auto addDoubles = [field](const char* name, const double* values, int n)
  {
    vtkNew<vtkDoubleArray> a;
    a->SetName(name);
    for (int i = 0; i < n; ++i)
    {
      a->InsertNextValue(values[i]);
    }
    field->AddArray(a);
  };
  addString("SeriesInstanceUID", impl.Series[this->SelectedSeries].UID);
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
  vtkNew<vtkIntArray> decoded;
  decoded->SetName("NumberOfDecodedSlices");
  decoded->InsertNextValue(this->NumberOfDecodedSlices);
  field->AddArray(decoded);
  if (this->HasPixelPadding)
  {
    const double padding[2] = { this->PixelPaddingValue, this->RescaledPixelPaddingValue };
    addDoubles("PixelPaddingValue", padding, 2);
  }
}

int vtkMedVisDICOMSeriesReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkImageData* output = vtkImageData::GetData(outInfo);
  output->Initialize();
  this->NumberOfDecodedSlices = 0;
  Internals& impl = *this->Impl;
  if (impl.Frames.empty() || this->GetErrorCode() != vtkErrorCode::NoError)
  {
    return 1; // RequestInformation has reported why
  }
  const SliceGeometry& g = impl.Geometry;
  const int whole[6] = { 0, g.Dimensions[0] - 1, 0, g.Dimensions[1] - 1, 0, g.Dimensions[2] - 1 };
  // The extent to produce: the update extent (clamped to the whole) when pieces are possible
  // (RequestInformation), else the whole volume. The executive has already cut a block piece
  // out of it (CAN_PRODUCE_SUB_EXTENT); a slab piece is cut here (CAN_HANDLE_PIECE_REQUEST).
  int ext[6];
  std::copy(whole, whole + 6, ext);
  const bool slabs = outInfo->Get(vtkAlgorithm::CAN_HANDLE_PIECE_REQUEST()) != 0;
  if ((slabs || outInfo->Get(vtkAlgorithm::CAN_PRODUCE_SUB_EXTENT())) &&
    outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT()))
  {
    outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), ext);
    for (int a = 0; a < 3; ++a)
    {
      ext[2 * a] = std::max(ext[2 * a], whole[2 * a]);
      ext[2 * a + 1] = std::min(ext[2 * a + 1], whole[2 * a + 1]);
    }
    if (ext[0] > ext[1] || ext[2] > ext[3] || ext[4] > ext[5])
    {
      return 1; // an empty piece: nothing to read
    }
  }
  // A slab piece: its own slices (no ghosts) and, around them, the ghost slices it also reads.
  int own[6];
  std::copy(ext, ext + 6, own);
  const int pieces = outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES());
  const int ghosts =
    outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS());
  if (slabs && pieces > 1)
  {
    const int p = outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER());
    int from[6];
    std::copy(ext, ext + 6, from);
    vtkNew<vtkExtentTranslator> translator;
    if (!translator->PieceToExtentThreadSafe(
          p, pieces, 0, from, own, vtkExtentTranslator::Z_SLAB_MODE, 0))
    {
      return 1; // more pieces than slices: nothing left for this one
    }
    translator->PieceToExtentThreadSafe(
      p, pieces, ghosts, from, ext, vtkExtentTranslator::Z_SLAB_MODE, 0);
  }
  const bool piece = !std::equal(ext, ext + 6, whole);
  // The stored slices to decode: the piece's, or every frame (a resampled output has another
  // number of slices than the stack: CorrectGeometry makes them from all the frames).
  int read[6];
  std::copy(ext, ext + 6, read);
  if (!piece)
  {
    read[5] = static_cast<int>(impl.Frames.size()) - 1;
  }
  const vtkIdType plane = vtkIdType(read[1] - read[0] + 1) * (read[3] - read[2] + 1);
  const int slices = read[5] - read[4] + 1;
  const vtkIdType voxels = plane * slices;

  // The stored values are decoded straight into this buffer (16 bits per voxel), normalised in
  // place, then rescaled in place (short/ushort output) or into a float array.
  VolumeBuffer buffer = PixelDecoder::Allocate(voxels);
  if (!buffer)
  {
    vtkErrorMacro(<< "cannot allocate " << voxels * 2 / (1024 * 1024) << " MiB for the volume");
    this->SetErrorCode(vtkErrorCode::OutOfDiskSpaceError);
    return 1;
  }
  if (!this->DecodeSeries(buffer.get(), read))
  {
    output->Initialize();
    return 1;
  }
  this->NumberOfDecodedSlices = slices;
  // The piece's own frames, in its slice order.
  const std::vector<Frame> frames(impl.Frames.begin() + read[4], impl.Frames.begin() + read[5] + 1);
  // The whole volume takes the narrowest type its decoded values fit; a piece the type the
  // headers of every frame allow (UpdateInformation's prediction), so that it does not depend on
  // the piece: every rank's piece has the same type.
  std::vector<StoredRange> ranges;
  for (const Frame& fr : piece ? impl.Frames : frames)
  {
    const FileHeader& h = impl.Headers[fr.File];
    ranges.push_back(piece
        ? DeclaredRange(h.BitsStored, h.PixelRepresentation != 0, fr.Slope, fr.Intercept)
        : StoredRange{ double(fr.StoredMin), double(fr.StoredMax), fr.Slope, fr.Intercept });
  }
  const int type = ChooseScalarType(ranges, piece ? RangeSource::Declared : RangeSource::Decoded);
  vtkSmartPointer<vtkDataArray> scalars =
    PixelDecoder::MakeScalars(buffer, frames, impl.Headers, plane, type);
  this->UpdateProgress(0.95);
  scalars = this->CorrectGeometry(scalars);

  scalars->SetName("DICOMImage");
  output->SetExtent(ext);
  output->SetSpacing(g.Spacing);
  output->SetOrigin(g.Origin);
  output->SetDirectionMatrix(g.Direction);
  output->GetPointData()->SetScalars(scalars);
  if (slabs && !std::equal(own, own + 6, ext))
  {
    // The executive marks ghosts only for pieces it cut itself (CAN_PRODUCE_SUB_EXTENT).
    output->GenerateGhostArray(own);
  }
  this->AddFieldData(output);
  this->UpdateProgress(1.0);
  return 1;
}

int vtkMedVisDICOMSeriesReader::CanReadFile(const char* name)
{
  std::error_code ec;
  if (!name || !std::filesystem::is_directory(name, ec))
  {
    return 0;
  }
  std::vector<std::string> paths;
  std::string source;
  if (!Scanner::ListFiles({}, name, paths, source).empty())
  {
    return 0;
  }
  // A few files decide: a folder of DICOM slices rarely starts with many other files, and the
  // factory asks for every folder opened (so a huge folder of something else costs little).
  const size_t looked = std::min<size_t>(paths.size(), 64);
  for (size_t i = 0; i < looked; ++i)
  {
    if (Scanner::LooksLikeDICOM(paths[i]))
    {
      return 1;
    }
  }
  return 0;
}

const char* vtkMedVisDICOMSeriesReader::GetGeometrySummary()
{
  return this->Impl->Geometry.Summary.c_str();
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
  os << indent << "SlabPieces: " << this->SlabPieces << "\n";
  os << indent << "NumberOfSeries: " << this->Impl->Series.size() << "\n";
  os << indent << "SelectedSeries: " << this->SelectedSeries << "\n";
  os << indent << "NumberOfSkippedFiles: " << this->NumberOfSkippedFiles << "\n";
  os << indent << "NumberOfDecodedSlices: " << this->NumberOfDecodedSlices << "\n";
  os << indent << "SliceSpacing: " << this->SliceSpacing << "\n";
  os << indent << "SpacingMaxDeviation: " << this->SpacingMaxDeviation << "\n";
  os << indent << "GantryTiltAngle: " << this->GantryTiltAngle << "\n";
  os << indent << "GantryTiltShift: " << this->GantryTiltShift << "\n";
  os << indent << "MinimumSliceGap: " << this->MinimumSliceGap << "\n";
  os << indent << "MaximumSliceGap: " << this->MaximumSliceGap << "\n";
  os << indent << "GeometrySummary: " << this->Impl->Geometry.Summary << "\n";
  os << indent << "Modality: " << this->Impl->Modality << "\n";
  os << indent << "RescaleSlope/Intercept: " << this->RescaleSlope << " / "
     << this->RescaleIntercept << (this->RescaleVaries ? " (varies)" : "") << "\n";
  os << indent << "PatientMatrix:\n";
  this->PatientMatrix->PrintSelf(os, indent.GetNextIndent());
}

/**
 * @class   vtkMedVisDICOMSeriesReader
 * @brief   Reads one DICOM image series (a folder or a list of files) into a vtkImageData, on
 * DCMTK.
 *
 * What it does:
 * - Scans the files (SetDirectoryName or SetFileNames), skips those that are not DICOM (one
 *   warning that counts them), groups images by SeriesInstanceUID, split further when the
 *   orientation, the matrix size or the modality differ (a warning names the odd file). The
 *   series found are listed (GetNumberOfSeries, GetSeriesUID(i), ...); the one with the most
 *   slices is read unless SetSeriesInstanceUID (or SetSeriesIndex) picks another.
 * - Sorts slices by ImagePositionPatient projected on the slice normal (row x column of
 *   ImageOrientationPatient), never by file name or InstanceNumber. The slice spacing comes from
 *   those positions, not from SliceThickness. Uneven gaps are reported (GetSpacingMaxDeviation);
 *   ResampleToUniformSpacingOn() interpolates them onto the median gap. A gantry tilt (positions
 *   not along the normal, a sheared stack) is reported (GetGantryTiltAngle);
 *   CorrectGantryTiltOn() shifts each slice in its plane so that the output grid is exact.
 * - Geometry in patient coordinates, DICOM LPS (x to the patient's left, y posterior, z head):
 *   the direction matrix's columns are the row direction, the column direction and the normal,
 *   the origin is the first (lowest along the normal) slice's ImagePositionPatient, i.e. the
 *   centre of its first transmitted pixel. Pixel rows are kept in file order (no flip): index j
 *   runs down the image, along the column direction. GetPatientMatrix() is index -> LPS.
 * - Values: BitsStored/HighBit masking, signed/unsigned, MONOCHROME1 inverted (within the
 *   BitsStored range, before rescaling), RescaleSlope/Intercept applied per slice (slope 0 is
 *   taken as 1). The output type holds the rescaled values exactly: VTK_SHORT when every value is
 *   an integer in [-32768, 32767] (CT in HU), VTK_UNSIGNED_SHORT for integers in [0, 65535],
 *   VTK_FLOAT otherwise. The type is settled from the decoded values, so the type reported by
 *   UpdateInformation() is a prediction from the headers and may change in Update().
 *   PixelPaddingValue is reported (stored and rescaled), not replaced.
 * - Uncompressed, RLE, JPEG (baseline, extended, lossless) and JPEG-LS transfer syntaxes through
 *   DCMTK's codecs; single-frame files and multi-frame (enhanced CT/MR, functional groups) files.
 * - Metadata as getters and as field data of the output (Modality, SeriesDescription,
 *   SeriesInstanceUID, PatientPosition, WindowCenter, WindowWidth, PatientMatrix, ...).
 * - ProgressEvent while decoding, AbortExecute honoured between batches of slices. Files are
 *   decoded in parallel with vtkSMPTools; pixel data is decoded straight into the output array.
 * - Pieces: the reader can produce sub-extents (CAN_PRODUCE_SUB_EXTENT), so a piece request
 *   (ParaView's ranks, UpdatePiece(piece, pieces, ghostLevels), UpdateExtent) reads only the files
 *   of the update extent's slices (ghost slices included) and keeps of each slice only the
 *   extent's rectangle: a rank's memory is its piece's. The values equal the whole read's at the
 *   same indices; the type of a piece is the one the headers allow (the prediction of
 *   UpdateInformation), the same for every piece, where the whole volume takes the narrowest type
 *   of its decoded values (they differ only for e.g. 16-bit stored values whose rescaled range
 *   could leave the short range but does not). Not with CorrectGantryTilt or
 *   ResampleToUniformSpacing in effect (each output slice mixes stored ones): then piece 0 reads
 *   the whole volume and the other pieces are empty (the executive does not run the reader).
 * - Slab pieces (SlabPiecesOn(); ParaView's proxy turns it on): a piece request is cut along the
 *   slice axis only, so that a piece decodes only its own slices and its ghost slices (the
 *   executive's default split cuts the longest axes first: a 512 x 512 x 269 series in-plane,
 *   where every piece decodes every file and keeps its rectangle of each). The reader then
 *   handles the piece request itself (CAN_HANDLE_PIECE_REQUEST instead of
 *   CAN_PRODUCE_SUB_EXTENT) and marks the ghost cells and points (vtkGhostType) itself: VTK's
 *   executive honours vtkExtentTranslator::UPDATE_SPLIT_MODE() when it cuts a piece out of the
 *   update extent, but marks the ghosts of that piece as if it had cut blocks (VTK 9.1 to 9.7,
 *   vtkStreamingDemandDrivenPipeline::ExecuteDataEnd), which would mark a slab's own cells as
 *   ghosts and leave its ghost slices unmarked.
 *
 * What it does not do: colour (SamplesPerPixel > 1), BitsAllocated other than 8 or 16, JPEG 2000
 * (not in the free DCMTK: a clear error), floating-point pixel data, DICOMDIR, 4D series (several
 * images at one position are an error unless they are the same SOPInstanceUID), VOI LUTs or
 * presentation states (window presets are only reported).
 *
 * Cost: one header parse of every file on the first update after the file list changes (pixel
 * data is not read then), then one decode of the chosen series' pixel data (a piece's slices)
 * straight into the output buffer (a piece cut in-plane: one scratch frame per decoding thread).
 * Extra memory beyond the output: one 16-bit copy of the volume only when the output is float, one
 * volume-sized copy when resampling or correcting a tilt.
 */
#ifndef vtkMedVisDICOMSeriesReader_h
#define vtkMedVisDICOMSeriesReader_h

#include "vtkImageAlgorithm.h"
#include "vtkMedVisDICOMSeriesModule.h" // For export macro
#include "vtkSmartPointer.h"            // For the private steps' arrays

#include <memory> // For std::unique_ptr

class vtkDataArray;
class vtkImageData;
class vtkMatrix4x4;
class vtkStringArray;

class VTKMEDVISDICOMSERIES_EXPORT vtkMedVisDICOMSeriesReader : public vtkImageAlgorithm
{
public:
  static vtkMedVisDICOMSeriesReader* New();
  vtkTypeMacro(vtkMedVisDICOMSeriesReader, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * A folder whose files (not its subfolders) are scanned, or an explicit list of files. The
   * list wins when both are set. Setting either forces a new scan.
   */
  void SetDirectoryName(const char* name);
  vtkGetStringMacro(DirectoryName);
  void SetFileNames(vtkStringArray* names);
  vtkGetObjectMacro(FileNames, vtkStringArray);
  ///@}

  /**
   * 1 when `name` is a folder with at least one DICOM file among its first 64 files (by name;
   * Part 10 preamble or a raw dataset, as the scan tells them), else 0. Reads 132 bytes per file
   * it looks at, parses nothing. ParaView's reader factory asks it before it offers this reader
   * for a folder (File > Open, OpenDataFile): the plugin's proxy registers the reader for
   * folders of any name.
   */
  int CanReadFile(const char* name);

  ///@{
  /**
   * Which series to read: by SeriesInstanceUID (the largest group of that UID when it was split)
   * or by index into the list of series found. Empty UID and index -1 (the defaults) choose the
   * series with the most slices. The UID wins when both are set.
   */
  vtkSetStringMacro(SeriesInstanceUID);
  vtkGetStringMacro(SeriesInstanceUID);
  vtkSetMacro(SeriesIndex, int);
  vtkGetMacro(SeriesIndex, int);
  ///@}

  ///@{
  /**
   * Series found by the last scan (valid after UpdateInformation()). Sizes are columns x rows x
   * slices; a multi-frame file counts one slice per frame.
   */
  int GetNumberOfSeries();
  const char* GetSeriesUID(int i);
  const char* GetSeriesDescriptionOf(int i);
  const char* GetSeriesModality(int i);
  int GetSeriesNumberOfSlices(int i);
  int GetSeriesColumns(int i);
  int GetSeriesRows(int i);
  /** Index of the series that was read (-1 when none). */
  vtkGetMacro(SelectedSeries, int);
  /** Files skipped by the last scan because they are not DICOM or hold no readable image. */
  vtkGetMacro(NumberOfSkippedFiles, int);
  /**
   * Slices (frames) the last update decoded: the whole stack, or a piece's own slices and its
   * ghost slices (see "Pieces" in the class doc); 0 before the first update. The output's field
   * data carries it too (array "NumberOfDecodedSlices"), so that code that holds only the data
   * (ParaView's representations, each rank's piece behind ParaView's post filter) can tell what
   * the piece cost. It describes the read that made the output: a file written from it keeps
   * the array, which then says nothing about reading that file.
   */
  vtkGetMacro(NumberOfDecodedSlices, int);
  ///@}

  ///@{
  /**
   * Resample an unevenly spaced stack onto the median gap, linearly between the two nearest
   * slices (default off: the output then uses the mean spacing and the volume is not exact;
   * a warning says so). Integer outputs are rounded.
   */
  vtkSetMacro(ResampleToUniformSpacing, bool);
  vtkGetMacro(ResampleToUniformSpacing, bool);
  vtkBooleanMacro(ResampleToUniformSpacing, bool);
  ///@}

  ///@{
  /**
   * Shift each slice of a gantry-tilted (sheared) stack in its plane, bilinearly, so that voxel
   * positions are exact on an orthogonal grid (default off: slices are stacked along the normal
   * and a warning gives the in-plane error). Pixels shifted in from outside get the minimum.
   */
  vtkSetMacro(CorrectGantryTilt, bool);
  vtkGetMacro(CorrectGantryTilt, bool);
  vtkBooleanMacro(CorrectGantryTilt, bool);
  ///@}

  ///@{
  /**
   * Tolerance in mm for "evenly spaced" (largest gap minus mean gap), for "same position"
   * (duplicates) and for the in-plane drift that counts as a tilt (default 0.01 mm).
   */
  vtkSetClampMacro(PositionTolerance, double, 0.0, 1e3);
  vtkGetMacro(PositionTolerance, double);
  ///@}

  ///@{
  /**
   * Cut piece requests (UpdatePiece(piece, pieces, ghostLevels), ParaView's ranks) into slabs of
   * whole slices, vtkExtentTranslator::Z_SLAB_MODE, ghost slices added along the slice axis only
   * (default off: the executive's block split, the longest axes first). See "Slab pieces" above.
   * An update extent (UpdateExtent, one piece) is read as asked either way; the split of the
   * slice axis falls back to blocks only when there are more pieces than slices.
   */
  vtkSetMacro(SlabPieces, bool);
  vtkGetMacro(SlabPieces, bool);
  vtkBooleanMacro(SlabPieces, bool);
  ///@}

  ///@{
  /** Decode files in parallel with vtkSMPTools (default on). */
  vtkSetMacro(ParallelDecode, bool);
  vtkGetMacro(ParallelDecode, bool);
  vtkBooleanMacro(ParallelDecode, bool);
  ///@}

  ///@{
  /** Geometry of the series that was read (valid after UpdateInformation()). */
  /** Mean distance between neighbouring slices along the normal, in mm. */
  vtkGetMacro(SliceSpacing, double);
  /** Largest |gap - mean gap| in mm; 0 for an even stack. */
  vtkGetMacro(SpacingMaxDeviation, double);
  /** True when SpacingMaxDeviation exceeds PositionTolerance. */
  vtkGetMacro(UnevenSpacing, bool);
  /** Angle in degrees between the slice normal and the line through the slice positions. */
  vtkGetMacro(GantryTiltAngle, double);
  /** True when the positions drift in-plane by more than PositionTolerance. */
  vtkGetMacro(GantryTiltDetected, bool);
  /** Largest in-plane offset of a slice's position from the first slice's, in mm (the shear). */
  vtkGetMacro(GantryTiltShift, double);
  /**
   * Smallest and largest distance between neighbouring slices along the normal as stored, in mm
   * (before any resampling; 0 for a single slice).
   */
  vtkGetMacro(MinimumSliceGap, double);
  vtkGetMacro(MaximumSliceGap, double);
  /**
   * One line saying how the output's geometry differs from the raw stack of slices, for an
   * application to show: what CorrectGantryTilt and ResampleToUniformSpacing corrected, e.g.
   * "corrected gantry tilt of 20.0 deg (slices shifted in-plane by up to 28.4 mm, resampled to
   * an orthogonal 96x96x40 grid of 1x1x2 mm)" or "resampled uneven slice spacing 1.0-2.5 mm to
   * 1.0 mm (51 -> 81 slices)", or what they would have corrected when off, e.g. "gantry tilt of
   * 20.0 deg not corrected (raw sheared stack, in-plane error up to 28.4 mm)". Parts are joined
   * with "; ". Empty for an even, untilted series (nothing to correct). Valid after
   * UpdateInformation(), like the other measurements.
   */
  const char* GetGeometrySummary();
  /** Index (i, j, k) -> LPS patient coordinates in mm, of the output as produced. */
  vtkMatrix4x4* GetPatientMatrix();
  /** The files of the series, in output slice order (a multi-frame file appears per frame). */
  vtkGetObjectMacro(SortedFileNames, vtkStringArray);
  ///@}

  ///@{
  /** Metadata of the series that was read (from its first slice). */
  const char* GetModality();
  const char* GetSeriesDescription();
  const char* GetPatientPosition();
  const char* GetPhotometricInterpretation();
  const char* GetTransferSyntaxUID();
  int GetNumberOfWindowPresets();
  double GetWindowCenter(int i);
  double GetWindowWidth(int i);
  /** Slope and intercept of the first slice; RescaleVaries when any slice differs. */
  vtkGetMacro(RescaleSlope, double);
  vtkGetMacro(RescaleIntercept, double);
  vtkGetMacro(RescaleVaries, bool);
  vtkGetMacro(BitsStored, int);
  vtkGetMacro(PixelRepresentation, int);
  /** PixelPaddingValue as stored and after rescaling (first slice); only when HasPixelPadding. */
  vtkGetMacro(HasPixelPadding, bool);
  vtkGetMacro(PixelPaddingValue, double);
  vtkGetMacro(RescaledPixelPaddingValue, double);
  ///@}

protected:
  vtkMedVisDICOMSeriesReader();
  ~vtkMedVisDICOMSeriesReader() override;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* DirectoryName;
  vtkStringArray* FileNames;
  char* SeriesInstanceUID;
  int SeriesIndex;
  bool ResampleToUniformSpacing;
  bool CorrectGantryTilt;
  double PositionTolerance;
  bool ParallelDecode;
  bool SlabPieces;

  int SelectedSeries;
  int NumberOfSkippedFiles;
  int NumberOfDecodedSlices;
  double SliceSpacing;
  double SpacingMaxDeviation;
  bool UnevenSpacing;
  double GantryTiltAngle;
  bool GantryTiltDetected;
  double GantryTiltShift;
  double MinimumSliceGap;
  double MaximumSliceGap;
  double RescaleSlope;
  double RescaleIntercept;
  bool RescaleVaries;
  int BitsStored;
  int PixelRepresentation;
  bool HasPixelPadding;
  double PixelPaddingValue;
  double RescaledPixelPaddingValue;
  vtkMatrix4x4* PatientMatrix;
  vtkStringArray* SortedFileNames;

private:
  vtkMedVisDICOMSeriesReader(const vtkMedVisDICOMSeriesReader&) = delete;
  void operator=(const vtkMedVisDICOMSeriesReader&) = delete;

  struct Internals;
  std::unique_ptr<Internals> Impl;
  // The steps of RequestInformation (each reports its own errors and warnings). The work is done
  // by the classes of Private/ (scanner, slice geometry, pixel decoder, output type, stack
  // correction); these methods feed them the reader's options and publish their results.
  // Scans the files again only when the file list or the folder changed.
  bool ScanIfNeeded();
  bool SelectSeries();
  bool CollectFrames();
  bool MeasureGeometry();
  void PublishSeries();
  void SetOutputInformation(vtkInformation* outInfo);
  void ResetResults();
  // The steps of RequestData.
  bool DecodeSeries(unsigned short* buffer, const int slicesAndRect[6]);
  vtkSmartPointer<vtkDataArray> CorrectGeometry(vtkDataArray* scalars);
  void AddFieldData(vtkImageData* output);
};

#endif

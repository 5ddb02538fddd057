/**
 * @class   vtkMedVisVolumeFileReader
 * @brief   Reads one volume file (.vti, .mha/.mhd, .nrrd/.nhdr, .nii/.nii.gz) with VTK's own
 *          reader, after checking its header against the bytes the file really holds.
 *
 * VTK 9.1's vtkXMLImageDataReader, vtkMetaImageReader, vtkNrrdReader and vtkNIFTIImageReader
 * trust their headers: a
 * corrupted header or a truncated payload can make them read past a buffer, format a file name
 * with a printf pattern taken from the file, allocate what a size field claims, or leak. This
 * class parses each header itself first, strictly, and hands the file to VTK's reader only when:
 *  - every field that steers the reader's memory (dimensions, element type, channels, data file,
 *    header size, compression, block tables) is well formed and in range; for .vti this covers
 *    every array VTK reads, field data included (the XML is parsed here first, with VTK's own
 *    parser, because vtkXMLImageDataReader reads field data already in RequestInformation);
 *  - uncompressed binary data: the file holds at least the bytes the header promises;
 *  - compressed data: the promised size is within the codec's largest ratio of the compressed
 *    bytes (zlib/gzip 1032:1), and every block the table lists lies inside the file; a
 *    MetaImage's zlib stream is inflated once (counted, not kept: one extra pass over the
 *    compressed bytes) and must end exactly at the promised size, since MetaIO loops forever on
 *    a stream that asks for a preset dictionary;
 *  - text data: the file holds at least two characters per value;
 *  - NIfTI-1 (.nii, .nii.gz through zlib's gz stream): the 348-byte header in either byte order,
 *    dim/datatype/bitpix/pixdim/vox_offset in range and the file (inflated: one extra pass of
 *    zlib over a .nii.gz, nothing kept) holds vox_offset plus the promised samples;
 *  - the volume is at most MaximumBytes.
 * What it cannot vouch for is refused with a message, not guessed at: multi-piece .vti files,
 * NRRD and MetaImage data split over a LIST or a printf pattern of files, byte/line skips, and
 * NRRD text samples in the header's own file (VTK 9.1 returns them as uninitialized memory),
 * NIfTI-2, .hdr/.img pairs, Analyze 7.5, time series (dim[4] > 1), complex/RGB/binary samples
 * and a NIfTI sform/qform with shear.
 *
 * World frame: LPS (x to the patient's left, y posterior, z head), as vtkMedVisDICOMSeriesReader
 * orients DICOM series. .vti/.mha/.nrrd carry no frame VTK 9.1 reads: their origin, spacing (and
 * the .vti/.mha direction) are taken as they are, which is LPS for files written from DICOM
 * (Slicer's NRRD says "space: left-posterior-superior"; VTK's vtkNrrdReader keeps only the
 * lengths of "space directions", not their orientation). NIfTI's qform/sform map to RAS (x right,
 * y anterior): the one conversion (NiftiIndexToLPS in the .cxx) negates x and y and sets the
 * output's origin, spacing and direction matrix from index -> LPS. The sform is used when
 * sform_code > 0, else the qform when qform_code > 0 (nibabel's order); with neither, the index
 * axes scaled by pixdim are the world axes (NIfTI's "method 1"). A qfac of -1 (left-handed index)
 * is undone by VTK's reader (slices reversed) and shows up in the matrix. A NIfTI scl_slope other
 * than 0 or 1 (or an intercept) is applied: the output is then float (double for 64-bit or
 * double samples).
 *
 * Errors are reported with vtkErrorMacro as "<file>: <reason>" (the first one is also kept in
 * GetErrorMessage()); the output is then empty. After a successful Update() the output holds
 * the file's volume with its point scalars (one array, one or more components).
 *
 * medvis-render and medvis-viewer open files through this class, and bench/volume_fuzz.cxx
 * fuzzes it (docs/TESTING.md).
 */
#ifndef vtkMedVisVolumeFileReader_h
#define vtkMedVisVolumeFileReader_h

#include "vtkImageAlgorithm.h"
#include "vtkMedVisVolumeIOModule.h" // For export macro

#include <string> // For ErrorMessage

class vtkAlgorithm;
class vtkCallbackCommand;

class VTKMEDVISVOLUMEIO_EXPORT vtkMedVisVolumeFileReader : public vtkImageAlgorithm
{
public:
  static vtkMedVisVolumeFileReader* New();
  vtkTypeMacro(vtkMedVisVolumeFileReader, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** The file to read; its extension picks the format (case-insensitive). */
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  ///@{
  /**
   * The largest volume (bytes of point data, all arrays) accepted; larger ones are refused
   * before anything is allocated. Default 16 GiB.
   */
  vtkSetClampMacro(MaximumBytes, vtkTypeInt64, 1, VTK_TYPE_INT64_MAX);
  vtkGetMacro(MaximumBytes, vtkTypeInt64);
  ///@}

  /**
   * The format of a file name by its extension: "vti", "mha" (also for .mhd), "nrrd" (also for
   * .nhdr), or nullptr when none of these.
   */
  static const char* GetFormatOfFileName(const char* fileName);

  /** Whether GetFormatOfFileName() knows the extension (1) or not (0). */
  static int CanReadFileName(const char* fileName)
  {
    return GetFormatOfFileName(fileName) != nullptr ? 1 : 0;
  }

  /** Why the last read failed ("" after a success); the same text went to vtkErrorMacro. */
  const char* GetErrorMessage() { return this->ErrorMessage.c_str(); }

protected:
  vtkMedVisVolumeFileReader();
  ~vtkMedVisVolumeFileReader() override;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* FileName = nullptr;
  vtkTypeInt64 MaximumBytes;

private:
  vtkMedVisVolumeFileReader(const vtkMedVisVolumeFileReader&) = delete;
  void operator=(const vtkMedVisVolumeFileReader&) = delete;

  bool Check(vtkInformationVector* outputVector);
  bool Fail(const std::string& why);
  static void ForwardEvent(vtkObject*, unsigned long, void*, void*);

  std::string ErrorMessage;
  std::string ReaderError; // first error the VTK reader reported during this request
  vtkAlgorithm* Reader = nullptr;
  vtkCallbackCommand* Forwarder = nullptr;

  // NIfTI only: the geometry converted to LPS and the value scaling, settled in
  // RequestInformation and applied to the output in RequestData.
  bool Nifti = false;
  double NiftiOrigin[3] = { 0.0, 0.0, 0.0 };
  double NiftiSpacing[3] = { 1.0, 1.0, 1.0 };
  double NiftiDirection[9] = { 1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0 };
  bool NiftiRescale = false;
  double NiftiSlope = 1.0;
  double NiftiIntercept = 0.0;
};

#endif

/**
 * @class   vtkMedVisVolumeFileReader
 * @brief   Reads one volume file (.vti, .mha/.mhd, .nrrd/.nhdr) with VTK's own reader, after
 *          checking its header against the bytes the file really holds.
 *
 * VTK 9.1's vtkXMLImageDataReader, vtkMetaImageReader and vtkNrrdReader trust their headers: a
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
 *  - the volume is at most MaximumBytes.
 * What it cannot vouch for is refused with a message, not guessed at: multi-piece .vti files,
 * NRRD and MetaImage data split over a LIST or a printf pattern of files, byte/line skips, and
 * NRRD text samples in the header's own file (VTK 9.1 returns them as uninitialized memory).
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
};

#endif

/**
 * @class   medvis::dicom::PixelDecoder
 * @brief   The DICOM reader's pixel step: decodes the frames of one file into a 16-bit buffer,
 *          normalises the stored values and rescales them into the output array.
 *
 * What it does: CheckSupported() says why a file's pixels cannot be read (damaged, JPEG 2000,
 * colour, BitsAllocated other than 8/16, inconsistent bit layout, not MONOCHROME1/2). DecodeFile()
 * parses one file with DCMTK and decodes the asked frames (any transfer syntax DCMTK's RLE, JPEG
 * and JPEG-LS codecs know) straight into their slots of the volume buffer (or of a piece's
 * buffer: a range of slices, each cut to a rectangle, through a scratch frame), then Normalise()
 * masks each value to BitsStored, sign-extends it and inverts MONOCHROME1 (8-bit frames are
 * widened to 16 bits in place) and records the frame's stored range. MakeScalars() turns the
 * buffer into the output array of the chosen type: in place for VTK_SHORT/VTK_UNSIGNED_SHORT
 * (the buffer becomes the array, no copy), into a new float array for VTK_FLOAT.
 *
 * What it does not: choose the output type (ChooseScalarType), order slices, report progress or
 * errors itself (messages come back as text), or run in parallel (the reader parallelises over
 * files; DecodeFile is safe to call concurrently for different files and slots).
 *
 * Cost: one DCMTK parse per file and one decode per frame, in the buffer; Normalise and the
 * integer rescale are one pass each in place; float output allocates one float volume and frees
 * the 16-bit buffer.
 */
#ifndef vtkMedVisDICOMPixelDecoder_h
#define vtkMedVisDICOMPixelDecoder_h

#include "Private/vtkMedVisDICOMHeader.h"

#include "vtkDataArray.h"
#include "vtkSmartPointer.h"
#include "vtkType.h"

#include <cstdint>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

namespace medvis
{
namespace dicom
{
// Stored value -> normalised stored value: masked to BitsStored, sign-extended, MONOCHROME1
// inverted within the BitsStored range.
struct StoredFormat
{
  int Shift = 0;
  std::uint32_t Mask = 0xFFFF;
  int Bits = 16;
  bool Signed = false;
  bool Invert = false;
  static StoredFormat Of(const FileHeader& h);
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

// The decoded volume: 16 bits per voxel, malloc'ed so that a VTK array can take it over with
// VTK_DATA_ARRAY_FREE.
struct FreeDeleter
{
  void operator()(std::uint16_t* p) const { free(p); }
};
using VolumeBuffer = std::unique_ptr<std::uint16_t, FreeDeleter>;

class PixelDecoder
{
public:
  /**
   * Registers DCMTK's RLE, JPEG and JPEG-LS decoders, once per process; they are deregistered
   * at exit (std::atexit), never while the process runs.
   */
  static void RegisterCodecs();

  /** True for the JPEG 2000 and HTJ2K transfer syntaxes (not in the free DCMTK). */
  static bool IsJPEG2000(const std::string& transferSyntax);

  /** The reader's error message when `h`'s pixels cannot be read, else "". */
  static std::string CheckSupported(const FileHeader& h);

  /** A buffer of `voxels` 16-bit values (null when out of memory). */
  static VolumeBuffer Allocate(vtkIdType voxels);

  /**
   * Decodes the frames `slices` (indices into `frames`, all of file `h`) into
   * `buffer + slice * plane`, normalised, and sets their StoredMin/StoredMax. Returns "" or the
   * reader's message for the first frame that failed.
   */
  static std::string DecodeFile(const FileHeader& h, std::vector<Frame>& frames,
    const std::vector<int>& slices, std::uint16_t* buffer, vtkIdType plane);

  /**
   * Where DecodeFile(h, frames, slices, slots) writes: frame k (an index into `frames`) goes to
   * `Buffer + (k - FirstSlice) * width * height`, the rectangle [I0, I1] x [J0, J1] of its
   * Columns x Rows pixels, rows in file order (a piece of the volume: vtkMedVisDICOMSeriesReader
   * reading an update extent). An empty rectangle (the default) is the whole frame.
   */
  struct Slots
  {
    std::uint16_t* Buffer = nullptr;
    int Columns = 0;
    int Rows = 0;
    int FirstSlice = 0;
    int Rect[4] = { 0, -1, 0, -1 }; // I0, I1, J0, J1
  };

  /**
   * DecodeFile into a piece's slots. A frame cut to a rectangle is decoded and normalised in a
   * scratch plane of its own (one frame: DCMTK decodes whole frames) and its rectangle copied;
   * StoredMin/StoredMax are then those of the whole frame.
   */
  static std::string DecodeFile(const FileHeader& h, std::vector<Frame>& frames,
    const std::vector<int>& slices, const Slots& slots);

  /**
   * Normalises one decoded frame in place: `slot` holds `plane` values of h.BitsAllocated bits
   * (8-bit values packed, as DCMTK wrote them) and receives 16-bit normalised values (two's
   * complement when signed). `lo`/`hi` receive their range.
   */
  static void Normalise(const StoredFormat& format, int bitsAllocated, std::uint16_t* slot,
    vtkIdType plane, int& lo, int& hi);

  /**
   * The output array of `type` (VTK_SHORT, VTK_UNSIGNED_SHORT or VTK_FLOAT) from the normalised
   * buffer of `frames.size()` slices of `plane` values, each rescaled with its frame's slope and
   * intercept (`headers` says which frames are signed). Takes the buffer over (integer types) or
   * frees it (float).
   */
  static vtkSmartPointer<vtkDataArray> MakeScalars(VolumeBuffer& buffer,
    const std::vector<Frame>& frames, const std::vector<FileHeader>& headers, vtkIdType plane,
    int type);
};
}
}

#endif

#include "Private/vtkMedVisDICOMPixelDecoder.h"

#include "vtkFloatArray.h"
#include "vtkNew.h"
#include "vtkSMPTools.h"
#include "vtkShortArray.h"
#include "vtkUnsignedShortArray.h"

#include "dcmtk/config/osconfig.h" // must come before any other DCMTK header
#include "dcmtk/dcmdata/dcdatset.h"
#include "dcmtk/dcmdata/dcdeftag.h"
#include "dcmtk/dcmdata/dcfcache.h"
#include "dcmtk/dcmdata/dcfilefo.h"
#include "dcmtk/dcmdata/dcpixel.h"
#include "dcmtk/dcmdata/dcrledrg.h"
#include "dcmtk/dcmjpeg/djdecode.h"
#include "dcmtk/dcmjpls/djdecode.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>

namespace medvis
{
namespace dicom
{
// DCMTK's decoders are registered once per process, on the first read, and deregistered only at
// exit: deregistering while another reader (or the host application) decodes would pull the codec
// from under it. The registration functions are idempotent, so a host that registered them too
// is fine (its own cleanup() at exit then finds nothing left to do).
//
// Why the exit-time cleanup, the way DCMTK's own tools end main() with cleanup(): DCMTK keeps each
// codec in a DcmCodecList entry (operator new) that only its static list
// DcmCodecList::registeredCodecs points to. That list is a static object constructed before ours
// and destroyed at exit after the handlers registered later, so without this cleanup its
// destructor frees the list nodes and leaves the nine entries unreachable: LeakSanitizer's
// exit-time check reported them as "288 bytes in 9 allocations" from DcmCodecList::registerCodec
// (MedVis.Fuzz.DICOM on the VTK 9.5 leg, DCMTK linked statically). Registered with std::atexit
// after the registration, so it runs before that list (and DcmCodecList's lock) is destroyed.
namespace
{
void CleanupCodecs()
{
  DJLSDecoderRegistration::cleanup();
  DJDecoderRegistration::cleanup();
  DcmRLEDecoderRegistration::cleanup();
}
}

void PixelDecoder::RegisterCodecs()
{
  static const bool registered = []()
  {
    DcmRLEDecoderRegistration::registerCodecs();
    DJDecoderRegistration::registerCodecs();
    DJLSDecoderRegistration::registerCodecs();
    std::atexit(&CleanupCodecs);
    return true;
  }();
  (void)registered;
}

bool PixelDecoder::IsJPEG2000(const std::string& uid)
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

std::string PixelDecoder::CheckSupported(const FileHeader& h)
{
  const std::string file = "'" + h.Path + "'";
  if (!h.Broken.empty())
  {
    return file + ": " + h.Broken + "; no volume is produced";
  }
  if (IsJPEG2000(h.TransferSyntax))
  {
    return file + " is JPEG 2000 compressed (transfer syntax " + h.TransferSyntax +
      "), which the free DCMTK cannot decode (JPEG 2000 is only in its commercial module). "
      "Decompress it first, e.g. with gdcmconv --raw.";
  }
  if (h.Samples != 1)
  {
    return file + " has " + std::to_string(h.Samples) +
      " samples per pixel (colour); only grey-scale images are read";
  }
  if (h.BitsAllocated != 8 && h.BitsAllocated != 16)
  {
    return file + " has BitsAllocated " + std::to_string(h.BitsAllocated) +
      "; only 8 and 16 are supported";
  }
  if (h.BitsStored < 1 || h.BitsStored > h.BitsAllocated || h.HighBit >= h.BitsAllocated ||
    h.HighBit + 1 < h.BitsStored)
  {
    return file + " has inconsistent BitsAllocated/BitsStored/HighBit (" +
      std::to_string(h.BitsAllocated) + "/" + std::to_string(h.BitsStored) + "/" +
      std::to_string(h.HighBit) + ")";
  }
  if (h.Photometric != "MONOCHROME1" && h.Photometric != "MONOCHROME2")
  {
    return file + " has PhotometricInterpretation '" + h.Photometric +
      "'; only MONOCHROME1/2 are read";
  }
  return std::string();
}

StoredFormat StoredFormat::Of(const FileHeader& h)
{
  StoredFormat format;
  format.Bits = h.BitsStored;
  format.Shift = h.HighBit + 1 - h.BitsStored;
  format.Mask = (h.BitsStored >= 32) ? 0xFFFFFFFFu : ((1u << h.BitsStored) - 1u);
  format.Signed = h.PixelRepresentation == 1;
  format.Invert = h.Photometric == "MONOCHROME1";
  return format;
}

VolumeBuffer PixelDecoder::Allocate(vtkIdType voxels)
{
  return VolumeBuffer(
    static_cast<std::uint16_t*>(malloc(static_cast<size_t>(voxels) * sizeof(std::uint16_t))));
}

void PixelDecoder::Normalise(const StoredFormat& storedFormat, int bitsAllocated,
  std::uint16_t* slot, vtkIdType plane, int& lowest, int& highest)
{
  // Locals, not the references: a store through an int& could alias the format's fields and the
  // range, which would keep the compiler from holding them in registers in this hot loop.
  const StoredFormat format = storedFormat;
  int lo = std::numeric_limits<int>::max(), hi = std::numeric_limits<int>::min();
  if (bitsAllocated == 8)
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
  lowest = lo;
  highest = hi;
}

std::string PixelDecoder::DecodeFile(const FileHeader& h, std::vector<Frame>& frames,
  const std::vector<int>& slices, std::uint16_t* buffer, vtkIdType plane)
{
  // Whole frames from slice 0: the rectangle is empty, a slot is `plane` values.
  Slots slots;
  slots.Buffer = buffer;
  slots.Columns = static_cast<int>(plane);
  slots.Rows = 1;
  return DecodeFile(h, frames, slices, slots);
}

std::string PixelDecoder::DecodeFile(const FileHeader& h, std::vector<Frame>& frames,
  const std::vector<int>& slices, const Slots& slots)
{
  RegisterCodecs();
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
    return "'" + h.Path + "': cannot read its PixelData (" + status.text() + ")";
  }
  const StoredFormat format = StoredFormat::Of(h);
  const vtkIdType plane = static_cast<vtkIdType>(slots.Columns) * slots.Rows;
  const int* r = slots.Rect;
  const bool cut = r[0] <= r[1] && r[2] <= r[3] &&
    (r[0] > 0 || r[2] > 0 || r[1] < slots.Columns - 1 || r[3] < slots.Rows - 1);
  const vtkIdType width = cut ? r[1] - r[0] + 1 : slots.Columns;
  const vtkIdType slotSize = cut ? width * (r[3] - r[2] + 1) : plane;
  // A cut frame is decoded whole into this plane first (DCMTK decodes whole frames).
  VolumeBuffer scratch = cut ? Allocate(plane) : VolumeBuffer();
  if (cut && !scratch)
  {
    return "'" + h.Path + "': cannot allocate one frame to decode";
  }
  DcmFileCache cache;
  for (int k : slices)
  {
    Frame& fr = frames[k];
    std::uint16_t* out = slots.Buffer + (k - slots.FirstSlice) * slotSize;
    std::uint16_t* slot = cut ? scratch.get() : out;
    Uint32 startFragment = 0;
    OFString colorModel;
    status = pixels->getUncompressedFrame(ds, static_cast<Uint32>(fr.Index), startFragment, slot,
      static_cast<Uint32>(plane * 2), colorModel, &cache);
    if (status.bad())
    {
      return "'" + h.Path + "'" +
        (h.NumberOfFrames > 1 ? " frame " + std::to_string(fr.Index) : std::string()) +
        ": cannot decode its pixel data (DCMTK: " + status.text() + "; transfer syntax " +
        h.TransferSyntax + ")";
    }
    Normalise(format, h.BitsAllocated, slot, plane, fr.StoredMin, fr.StoredMax);
    if (cut)
    {
      for (int j = r[2]; j <= r[3]; ++j)
      {
        std::copy(slot + static_cast<vtkIdType>(j) * slots.Columns + r[0],
          slot + static_cast<vtkIdType>(j) * slots.Columns + r[1] + 1, out + (j - r[2]) * width);
      }
    }
  }
  return std::string();
}

vtkSmartPointer<vtkDataArray> PixelDecoder::MakeScalars(VolumeBuffer& buffer,
  const std::vector<Frame>& frames, const std::vector<FileHeader>& headers, vtkIdType plane,
  int type)
{
  const vtkIdType count = static_cast<vtkIdType>(frames.size());
  const vtkIdType voxels = plane * count;
  vtkSmartPointer<vtkFloatArray> floats;
  if (type == VTK_FLOAT)
  {
    floats = vtkSmartPointer<vtkFloatArray>::New();
    floats->SetNumberOfValues(voxels);
  }
  float* floatOut = floats ? floats->GetPointer(0) : nullptr;
  std::uint16_t* data = buffer.get();
  vtkSMPTools::For(0, count,
    [&](vtkIdType b, vtkIdType e)
    {
      for (vtkIdType k = b; k < e; ++k)
      {
        const Frame& fr = frames[k];
        const bool isSigned = headers[fr.File].PixelRepresentation == 1;
        std::uint16_t* slot = data + k * plane;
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
    buffer.reset(); // release the 16-bit volume before anything else is allocated
    return floats;
  }
  if (type == VTK_SHORT)
  {
    // The buffer becomes the output array: no copy.
    vtkNew<vtkShortArray> shorts;
    shorts->SetArray(
      reinterpret_cast<short*>(buffer.release()), voxels, 0, vtkAbstractArray::VTK_DATA_ARRAY_FREE);
    return vtkSmartPointer<vtkDataArray>(shorts.GetPointer());
  }
  vtkNew<vtkUnsignedShortArray> ushorts;
  ushorts->SetArray(buffer.release(), voxels, 0, vtkAbstractArray::VTK_DATA_ARRAY_FREE);
  return vtkSmartPointer<vtkDataArray>(ushorts.GetPointer());
}
}
}

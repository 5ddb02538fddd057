// Unit tests of the DICOM reader's pixel step (Private/vtkMedVisDICOMPixelDecoder): what it
// refuses, the normalisation of stored values (8/16 bit, signed/unsigned, BitsStored masking,
// MONOCHROME1), DCMTK decoding of single-frame, multi-frame and RLE files into their slots, and
// the rescale into short, unsigned short and float arrays. Files are written with DCMTK at test
// time; their headers come from the scanner.
#include "MedVisDICOMStepTest.h"
#include "MedVisDICOMTestWriter.h"
#include "Private/vtkMedVisDICOMPixelDecoder.h"
#include "Private/vtkMedVisDICOMScanner.h"

#include "vtkType.h"

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

namespace
{
using namespace medvis::dicom;
using medvisdicom::Contains;
using medvisdicom::Image;

// Writes `im`, reads its header back and decodes every frame into slots in reverse order (the
// last frame into slot 0), so that a frame landing in the wrong slot shows.
bool Decode(medvisdicom::StepChecker& check, const std::string& path, const Image& im,
  FileHeader& h, std::vector<Frame>& frames, std::vector<std::uint16_t>& buffer,
  bool enhanced = false, int nframes = 1)
{
  std::vector<std::vector<double>> positions;
  for (int f = 0; f < nframes; ++f)
  {
    positions.push_back({ 0, 0, double(f) });
  }
  const bool written =
    enhanced ? medvisdicom::WriteEnhanced(path, im, positions) : medvisdicom::Write(path, im);
  if (!check(written, "wrote " + path))
  {
    return false;
  }
  h = Scanner::ReadHeader(path);
  if (!check(h.Kind == FileKind::Image && PixelDecoder::CheckSupported(h).empty(),
        path + ": a supported image (" + h.Problem + PixelDecoder::CheckSupported(h) + ")"))
  {
    return false;
  }
  frames = h.Frames;
  const vtkIdType plane = vtkIdType(h.Rows) * h.Columns;
  buffer.assign(static_cast<size_t>(plane * frames.size()), 0xDEAD);
  std::vector<int> slots;
  std::vector<Frame> reordered(frames.rbegin(), frames.rend());
  frames = reordered;
  for (int k = 0; k < static_cast<int>(frames.size()); ++k)
  {
    slots.push_back(k);
  }
  const std::string error = PixelDecoder::DecodeFile(h, frames, slots, buffer.data(), plane);
  return check(error.empty(), path + ": decoded (" + error + ")");
}
}

int TestMedVisDICOMPixelDecoder(int argc, char* argv[])
{
  medvisdicom::StepChecker check;
  const std::string dir = medvisdicom::Folder(medvisdicom::TempRoot(argc, argv), "steps-decoder");
  auto at = [&dir](const char* name) { return (std::filesystem::path(dir) / name).string(); };

  // What the decoder refuses, with the reader's messages.
  {
    FileHeader h;
    h.Path = "x.dcm";
    h.BitsAllocated = 16;
    h.BitsStored = 12;
    h.HighBit = 11;
    h.Photometric = "MONOCHROME2";
    check(PixelDecoder::CheckSupported(h).empty(), "supported: 16/12/11 MONOCHROME2");
    FileHeader b = h;
    b.Broken = "PixelData holds 4 bytes";
    check(
      PixelDecoder::CheckSupported(b) == "'x.dcm': PixelData holds 4 bytes; no volume is produced",
      "broken: named");
    FileHeader j = h;
    j.TransferSyntax = "1.2.840.10008.1.2.4.90";
    check(Contains(PixelDecoder::CheckSupported(j),
            "'x.dcm' is JPEG 2000 compressed (transfer "
            "syntax 1.2.840.10008.1.2.4.90)"),
      "JPEG 2000: refused");
    check(PixelDecoder::IsJPEG2000("1.2.840.10008.1.2.4.202") &&
        !PixelDecoder::IsJPEG2000("1.2.840.10008.1.2.4.70"),
      "IsJPEG2000: HTJ2K yes, JPEG lossless no");
    FileHeader c = h;
    c.Samples = 3;
    check(Contains(PixelDecoder::CheckSupported(c), "has 3 samples per pixel (colour)"), "colour");
    FileHeader a = h;
    a.BitsAllocated = 32;
    check(Contains(PixelDecoder::CheckSupported(a), "has BitsAllocated 32; only 8 and 16"),
      "32 bits allocated");
    FileHeader i = h;
    i.HighBit = 10;
    check(Contains(PixelDecoder::CheckSupported(i),
            "inconsistent BitsAllocated/BitsStored/HighBit (16/12/10)"),
      "HighBit below BitsStored");
    FileHeader p = h;
    p.Photometric = "RGB";
    check(Contains(PixelDecoder::CheckSupported(p), "PhotometricInterpretation 'RGB'"), "RGB");
  }

  // Normalisation alone: masking, sign extension, inversion, 8-bit widening.
  {
    FileHeader h;
    h.BitsStored = 12;
    h.HighBit = 11;
    StoredFormat u12 = StoredFormat::Of(h);
    check(u12(0xF123) == 0x123, "12 of 16 bits: the high bits are masked off");
    h.PixelRepresentation = 1;
    StoredFormat s12 = StoredFormat::Of(h);
    check(s12(0x0FFF) == -1 && s12(0x0800) == -2048 && s12(0x07FF) == 2047,
      "signed 12 bits: sign-extended");
    h.Photometric = "MONOCHROME1";
    check(StoredFormat::Of(h)(0x0005) == -6, "signed MONOCHROME1: -1 - v");
    h.PixelRepresentation = 0;
    check(StoredFormat::Of(h)(0x0005) == 4090, "unsigned MONOCHROME1: 4095 - v");
    h.BitsStored = 8;
    h.HighBit = 11; // stored in bits 4-11
    check(StoredFormat::Of(h)(0x0AB0) == 0xFF - 0xAB, "shifted 8 bits at HighBit 11, inverted");

    // 8-bit values packed in the buffer as DCMTK writes them, widened in place.
    std::vector<std::uint16_t> slot(4, 0);
    const std::uint8_t bytes[4] = { 0, 1, 200, 255 };
    std::memcpy(slot.data(), bytes, 4);
    FileHeader e;
    e.BitsStored = 8;
    e.HighBit = 7;
    int lo = 0, hi = 0;
    PixelDecoder::Normalise(StoredFormat::Of(e), 8, slot.data(), 4, lo, hi);
    check(slot[0] == 0 && slot[1] == 1 && slot[2] == 200 && slot[3] == 255 && lo == 0 && hi == 255,
      "8-bit unsigned widened: 0 1 200 255");
    std::memcpy(slot.data(), bytes, 4);
    e.PixelRepresentation = 1;
    PixelDecoder::Normalise(StoredFormat::Of(e), 8, slot.data(), 4, lo, hi);
    check(static_cast<std::int16_t>(slot[2]) == -56 && static_cast<std::int16_t>(slot[3]) == -1 &&
        lo == -56 && hi == 1,
      "8-bit signed widened: 200 -> -56, 255 -> -1 (lo " + std::to_string(lo) + ", hi " +
        std::to_string(hi) + ")");
  }

  // Decoding real files: the pattern 1024 + 100 k + 10 j + i comes back in each frame's slot.
  const int rows = 6, columns = 5;
  auto patternAt = [](int k, int j, int i) { return 1024 + 100 * k + 10 * j + i; };
  {
    Image im;
    im.Pixels = medvisdicom::Pattern(im, 3);
    for (auto& v : im.Pixels)
    {
      v |= 0xF000; // garbage above BitsStored
    }
    FileHeader h;
    std::vector<Frame> frames;
    std::vector<std::uint16_t> buffer;
    if (Decode(check, at("u12.dcm"), im, h, frames, buffer))
    {
      int wrong = 0, compared = 0;
      for (int j = 0; j < rows; ++j)
        for (int i = 0; i < columns; ++i, ++compared)
          wrong += buffer[j * columns + i] != patternAt(3, j, i);
      check(compared == 30 && wrong == 0,
        "u12: the pattern, masked (" + std::to_string(wrong) + " wrong)");
      check(frames[0].StoredMin == patternAt(3, 0, 0) && frames[0].StoredMax == patternAt(3, 5, 4),
        "u12: stored range recorded");
    }
  }
  {
    // Signed 16 bit with negative values.
    Image im;
    im.BitsStored = 16;
    im.HighBit = 15;
    im.PixelRepresentation = 1;
    im.Pixels.resize(rows * columns);
    for (int p = 0; p < rows * columns; ++p)
    {
      im.Pixels[p] = static_cast<std::uint16_t>(static_cast<std::int16_t>(-2000 + 150 * p));
    }
    FileHeader h;
    std::vector<Frame> frames;
    std::vector<std::uint16_t> buffer;
    if (Decode(check, at("s16.dcm"), im, h, frames, buffer))
    {
      int wrong = 0;
      for (int p = 0; p < rows * columns; ++p)
        wrong += static_cast<std::int16_t>(buffer[p]) != -2000 + 150 * p;
      check(wrong == 0, "s16: negative values kept (" + std::to_string(wrong) + " wrong)");
      check(frames[0].StoredMin == -2000 && frames[0].StoredMax == -2000 + 150 * 29,
        "s16: stored range");
    }
  }
  {
    // 8 bit unsigned and 8 bit signed.
    for (int sign = 0; sign < 2; ++sign)
    {
      Image im;
      im.BitsAllocated = 8;
      im.BitsStored = 8;
      im.HighBit = 7;
      im.PixelRepresentation = sign;
      im.Pixels.resize(rows * columns);
      for (int p = 0; p < rows * columns; ++p)
      {
        im.Pixels[p] = static_cast<std::uint16_t>(p * 8 + 7); // 7 .. 239
      }
      FileHeader h;
      std::vector<Frame> frames;
      std::vector<std::uint16_t> buffer;
      const std::string name = sign ? "s8" : "u8";
      if (Decode(check, at((name + ".dcm").c_str()), im, h, frames, buffer))
      {
        int wrong = 0;
        for (int p = 0; p < rows * columns; ++p)
        {
          const int raw = p * 8 + 7;
          const int expected = sign && raw > 127 ? raw - 256 : raw;
          wrong += static_cast<std::int16_t>(buffer[p]) != expected;
        }
        check(wrong == 0, name + ": widened to 16 bits (" + std::to_string(wrong) + " wrong)");
        // Signed: 135 (p = 16) is -121, the lowest; 127 (p = 15) the highest.
        check(frames[0].StoredMin == (sign ? -121 : 7),
          name + ": stored minimum (" + std::to_string(frames[0].StoredMin) + ")");
        check(frames[0].StoredMax == (sign ? 127 : 239),
          name + ": stored maximum (" + std::to_string(frames[0].StoredMax) + ")");
      }
    }
  }
  {
    // Enhanced multi-frame, RLE compressed: 3 frames decoded in reverse slot order.
    Image im;
    im.Transfer = EXS_RLELossless;
    for (int f = 0; f < 3; ++f)
    {
      const auto p = medvisdicom::Pattern(im, f);
      im.Pixels.insert(im.Pixels.end(), p.begin(), p.end());
    }
    FileHeader h;
    std::vector<Frame> frames;
    std::vector<std::uint16_t> buffer;
    if (Decode(check, at("rle-multiframe.dcm"), im, h, frames, buffer, true, 3))
    {
      check(
        h.TransferSyntax == "1.2.840.10008.1.2.5", "multi-frame: RLE ('" + h.TransferSyntax + "')");
      int wrong = 0, compared = 0;
      for (int slot = 0; slot < 3; ++slot)
        for (int j = 0; j < rows; ++j)
          for (int i = 0; i < columns; ++i, ++compared)
            wrong += buffer[(slot * rows + j) * columns + i] != patternAt(2 - slot, j, i);
      check(compared == 90 && wrong == 0,
        "multi-frame: frame f in slot 2 - f (" + std::to_string(wrong) + " wrong)");
      check(frames[0].Index == 2 && frames[0].StoredMin == patternAt(2, 0, 0),
        "multi-frame: each frame's own range");
    }
  }

  // A file that cannot be read: the message names it.
  {
    FileHeader h;
    h.Path = at("missing.dcm");
    std::vector<Frame> frames(1);
    std::uint16_t slot[1];
    check(Contains(PixelDecoder::DecodeFile(h, frames, { 0 }, slot, 1),
            "'" + h.Path + "': cannot read its PixelData ("),
      "missing file: cannot read its PixelData");
  }

  // Rescale into the output array: in place for integers, into floats otherwise.
  {
    std::vector<FileHeader> headers(2);
    headers[1].PixelRepresentation = 1;
    std::vector<Frame> frames(2);
    frames[0].File = 0; // unsigned, slope 2, intercept -1024
    frames[0].Slope = 2;
    frames[0].Intercept = -1024;
    frames[1].File = 1; // signed, identity
    // Rescales the values 0, 1000, -5 (0xFFFB), 7 as two slices of two and compares.
    auto rescaled = [&](int type, const double(&expected)[4], const std::string& what)
    {
      VolumeBuffer buffer = PixelDecoder::Allocate(4);
      if (!check(buffer != nullptr, what + ": allocated 4 voxels"))
      {
        return;
      }
      const std::uint16_t values[4] = { 0, 1000, static_cast<std::uint16_t>(-5), 7 };
      std::memcpy(buffer.get(), values, sizeof(values));
      vtkSmartPointer<vtkDataArray> a = PixelDecoder::MakeScalars(buffer, frames, headers, 2, type);
      check(!buffer && a && a->GetDataType() == type && a->GetNumberOfTuples() == 4,
        what + ": an array of the type asked, the buffer taken over or freed");
      for (int p = 0; a && p < 4 && a->GetNumberOfTuples() == 4; ++p)
      {
        check.Near(a->GetComponent(p, 0), expected[p], 0, what + ": value " + std::to_string(p));
      }
    };
    rescaled(VTK_SHORT, { -1024, 976, -5, 7 }, "short: 2 v - 1024, then signed identity");
    frames[0].Slope = 0.5;
    frames[0].Intercept = 0.25;
    frames[1].Intercept = 0.5;
    rescaled(VTK_FLOAT, { 0.25, 500.25, -4.5, 7.5 }, "float: 0.5 v + 0.25, then signed v + 0.5");
    frames[0].Slope = 1;
    frames[0].Intercept = 0;
    frames[1].File = 0; // both unsigned now
    frames[1].Intercept = 0;
    rescaled(
      VTK_UNSIGNED_SHORT, { 0, 1000, 65531, 7 }, "unsigned short: stored values as they are");
  }
  return check.Done("TestMedVisDICOMPixelDecoder", 30);
}

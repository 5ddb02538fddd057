#include "vtkMedVisVolumeFileReader.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "vtkExecutive.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMatrix3x3.h"
#include "vtkMatrix4x4.h"
#include "vtkMetaImageReader.h"
#include "vtkNIFTIImageHeader.h"
#include "vtkNIFTIImageReader.h"
#include "vtkNew.h"
#include "vtkNrrdReader.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkXMLDataElement.h"
#include "vtkXMLDataParser.h"
#include "vtkXMLImageDataReader.h"
#include "vtk_zlib.h"

#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkMedVisVolumeFileReader);

namespace
{
using Int64 = vtkTypeInt64;
constexpr Int64 Int64Max = std::numeric_limits<Int64>::max();

// zlib (and so gzip) cannot expand more than 1032:1; LZ4 not more than 255:1 (one byte codes at
// most 255 more bytes of a match); LZMA has no small fixed limit, 16384:1 is above what xz reaches
// on constant data. A header that promises more than this of its compressed bytes is corrupt.
constexpr double ZlibRatio = 1032.0;
constexpr double LZ4Ratio = 256.0;
constexpr double LZMARatio = 16384.0;

std::string Trim(const std::string& s)
{
  size_t a = 0;
  size_t b = s.size();
  while (a < b && std::isspace(static_cast<unsigned char>(s[a])))
  {
    ++a;
  }
  while (b > a && std::isspace(static_cast<unsigned char>(s[b - 1])))
  {
    --b;
  }
  return s.substr(a, b - a);
}

std::string Lower(std::string s)
{
  std::transform(s.begin(), s.end(), s.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

std::vector<std::string> Split(const std::string& s)
{
  std::vector<std::string> tokens;
  std::istringstream in(s);
  std::string t;
  while (in >> t)
  {
    tokens.push_back(t);
  }
  return tokens;
}

// A whole token as a decimal integer within [lo, hi]: no trailing text, no overflow.
bool ParseInt(const std::string& token, Int64 lo, Int64 hi, Int64& value)
{
  const std::string t = Trim(token);
  if (t.empty() || t.size() > 20)
  {
    return false;
  }
  errno = 0;
  char* end = nullptr;
  const long long v = std::strtoll(t.c_str(), &end, 10);
  if (errno != 0 || end != t.c_str() + t.size() || v < lo || v > hi)
  {
    return false;
  }
  value = v;
  return true;
}

bool ParseNumber(const std::string& token, double& value)
{
  const std::string t = Trim(token);
  if (t.empty())
  {
    return false;
  }
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(t.c_str(), &end);
  if (errno == ERANGE || end != t.c_str() + t.size() || !std::isfinite(v))
  {
    return false;
  }
  value = v;
  return true;
}

// a * b, false when it passes `cap` (all operands non-negative).
bool MulCapped(Int64 a, Int64 b, Int64 cap, Int64& out)
{
  if (a < 0 || b < 0)
  {
    return false;
  }
  if (a != 0 && b > cap / a)
  {
    return false;
  }
  out = a * b;
  return out <= cap;
}

Int64 FileSize(const std::string& path)
{
  vtksys::SystemTools::Stat_t st;
  if (vtksys::SystemTools::Stat(path, &st) != 0)
  {
    return -1;
  }
  return static_cast<Int64>(st.st_size);
}

bool IsRegularFile(const std::string& path)
{
  return vtksys::SystemTools::FileExists(path, true);
}

// Up to `count` bytes of the file from `offset` (fewer at its end).
std::string ReadBytes(const std::string& path, Int64 offset, Int64 count)
{
  std::string data;
  // Not more than the file holds: a 4 MiB header window is a few bytes for most files.
  count = std::min(count, FileSize(path) - offset);
  std::ifstream in(path, std::ios::in | std::ios::binary);
  if (!in || count <= 0)
  {
    return data;
  }
  in.seekg(offset);
  if (!in)
  {
    return data;
  }
  data.resize(static_cast<size_t>(count));
  in.read(&data[0], count);
  data.resize(static_cast<size_t>(in.gcount()));
  return data;
}

std::string Describe(Int64 bytes)
{
  return std::to_string(bytes) + (bytes == 1 ? " byte" : " bytes");
}

// The decisive test of every format: do the bytes in the file back what the header promises?
enum class Coding
{
  Raw,        // the samples themselves
  Compressed, // zlib, gzip, LZ4, LZMA streams
  Text        // decimal numbers separated by white space
};

bool CheckPayload(Coding coding, Int64 bytes, Int64 samples, Int64 available, double ratio,
  const std::string& where, std::string& why)
{
  if (available < 0)
  {
    why = where + " lies past the end of the file";
    return false;
  }
  switch (coding)
  {
    case Coding::Raw:
      if (available < bytes)
      {
        why = "the header promises " + Describe(bytes) + " of samples but " + where + " holds " +
          Describe(available) + " (truncated?)";
        return false;
      }
      return true;
    case Coding::Compressed:
      if (bytes > 0 && (available <= 0 || static_cast<double>(bytes) > ratio * available + 1024.0))
      {
        why = "the header promises " + Describe(bytes) + " of samples from " + Describe(available) +
          " of compressed data in " + where +
          ", more than the codec can expand (truncated or corrupt)";
        return false;
      }
      return true;
    case Coding::Text:
      // n numbers need at least 2n - 1 characters.
      if (samples > 0 && samples > (available + 1) / 2)
      {
        why = "the header promises " + std::to_string(samples) + " values but " + where +
          " holds " + Describe(available) + " of text (truncated?)";
        return false;
      }
      return true;
  }
  return false;
}

// A MetaImage's zlib stream, inflated once here in pieces (the output is counted, not kept): it
// must be a complete stream that ends exactly at the promised size. MetaIO (VTK 9.1) does not
// check this itself and loops forever on a stream that asks for a preset dictionary (its inflate
// loop only stops on Z_STREAM_END or a negative code); a corrupt stream may also inflate to more
// or fewer bytes than the header says. Cost: one extra pass of zlib over the compressed bytes.
bool CheckZlibStream(const std::string& path, Int64 offset, Int64 compressedBytes, Int64 bytes,
  const std::string& where, std::string& why)
{
  std::ifstream in(path, std::ios::in | std::ios::binary);
  in.seekg(offset);
  if (!in)
  {
    why = "cannot read the compressed data in " + where;
    return false;
  }
  z_stream stream{};
  if (inflateInit(&stream) != Z_OK)
  {
    why = "zlib could not start";
    return false;
  }
  constexpr size_t chunk = 1 << 20;
  std::vector<unsigned char> input(chunk), output(chunk);
  Int64 left = compressedBytes, inflated = 0;
  int code = Z_OK;
  while (code == Z_OK)
  {
    if (stream.avail_in == 0 && left > 0)
    {
      in.read(reinterpret_cast<char*>(input.data()),
        static_cast<std::streamsize>(std::min<Int64>(left, chunk)));
      const Int64 got = in.gcount();
      if (got <= 0)
      {
        break;
      }
      left -= got;
      stream.next_in = input.data();
      stream.avail_in = static_cast<uInt>(got);
    }
    stream.next_out = output.data();
    stream.avail_out = static_cast<uInt>(chunk);
    code = inflate(&stream, Z_NO_FLUSH);
    inflated += static_cast<Int64>(chunk - stream.avail_out);
    if (inflated > bytes)
    {
      break;
    }
    if (code == Z_BUF_ERROR && stream.avail_in == 0 && left > 0)
    {
      code = Z_OK; // more input to come
    }
  }
  const std::string message = stream.msg ? stream.msg : "";
  inflateEnd(&stream);
  if (code == Z_NEED_DICT)
  {
    why = "the compressed data in " + where +
      " ask for a preset dictionary, which a MetaImage cannot give (corrupt)";
    return false;
  }
  if (inflated > bytes)
  {
    why = "the compressed data in " + where + " inflate to more than the " + Describe(bytes) +
      " the header promises (corrupt)";
    return false;
  }
  if (code != Z_STREAM_END)
  {
    why = "the compressed data in " + where +
      (code < 0 && code != Z_BUF_ERROR && !message.empty()
          ? " are corrupt (zlib: " + message + ")"
          : " end before their stream does (truncated or corrupt)");
    return false;
  }
  if (inflated != bytes)
  {
    why = "the compressed data in " + where + " inflate to " + Describe(inflated) +
      " but the header promises " + Describe(bytes) + " (corrupt)";
    return false;
  }
  return true;
}

bool CheckVolumeBytes(Int64 bytes, Int64 maximum, std::string& why)
{
  if (bytes > maximum)
  {
    why =
      "the volume would take " + Describe(bytes) + ", more than the limit of " + Describe(maximum);
    return false;
  }
  return true;
}

// ---------------------------------------------------------------------------------------------
// NRRD, read the way VTK 9.1's vtkNrrdReader reads it (first 4 MiB - 1, the header ends at the
// first blank line, fields "name: value"), refusing what crashes or misleads that reader.
struct NrrdLayout
{
  std::vector<Int64> Sizes;
  int ScalarType = VTK_VOID;
  int Components = 1;
  std::string Encoding = "raw";
  std::string DataFile; // empty: the data follow the header
  Int64 HeaderEnd = 0;
  Int64 Bytes = 0;
};

int NrrdType(const std::string& t)
{
  static const struct
  {
    const char* Name;
    int Type;
  } names[] = { { "signed char", VTK_CHAR }, { "int8", VTK_CHAR }, { "int8_t", VTK_CHAR },
    { "uchar", VTK_UNSIGNED_CHAR }, { "unsigned char", VTK_UNSIGNED_CHAR },
    { "uint8", VTK_UNSIGNED_CHAR }, { "uint8_t", VTK_UNSIGNED_CHAR }, { "short", VTK_SHORT },
    { "short int", VTK_SHORT }, { "signed short", VTK_SHORT }, { "signed short int", VTK_SHORT },
    { "int16", VTK_SHORT }, { "int16_t", VTK_SHORT }, { "ushort", VTK_UNSIGNED_SHORT },
    { "unsigned short", VTK_UNSIGNED_SHORT }, { "unsigned short int", VTK_UNSIGNED_SHORT },
    { "uint16", VTK_UNSIGNED_SHORT }, { "uint16_t", VTK_UNSIGNED_SHORT }, { "int", VTK_INT },
    { "signed int", VTK_INT }, { "int32", VTK_INT }, { "int32_t", VTK_INT },
    { "uint", VTK_UNSIGNED_INT }, { "unsigned int", VTK_UNSIGNED_INT },
    { "uint32", VTK_UNSIGNED_INT }, { "uint32_t", VTK_UNSIGNED_INT },
    { "longlong", VTK_TYPE_INT64 }, { "long long", VTK_TYPE_INT64 },
    { "long long int", VTK_TYPE_INT64 }, { "signed long long", VTK_TYPE_INT64 },
    { "signed long long int", VTK_TYPE_INT64 }, { "int64", VTK_TYPE_INT64 },
    { "int64_t", VTK_TYPE_INT64 }, { "ulonglong", VTK_TYPE_UINT64 },
    { "unsigned long long", VTK_TYPE_UINT64 }, { "unsigned long long int", VTK_TYPE_UINT64 },
    { "uint64", VTK_TYPE_UINT64 }, { "uint64_t", VTK_TYPE_UINT64 }, { "float", VTK_FLOAT },
    { "double", VTK_DOUBLE } };
  for (const auto& n : names)
  {
    if (t == n.Name)
    {
      return n.Type;
    }
  }
  return VTK_VOID;
}

// vtkNrrdReader's "(x,y,z)" parser, as far as its spacing goes.
double NrrdVectorLength(const std::string& token)
{
  std::string s = Trim(token);
  if (s.size() < 2 || s.front() != '(' || s.back() != ')')
  {
    return 0.0;
  }
  s = s.substr(1, s.size() - 2);
  double sum = 0.0;
  std::istringstream in(s);
  std::string part;
  while (std::getline(in, part, ','))
  {
    const double v = std::atof(part.c_str());
    sum += v * v;
  }
  return std::sqrt(sum);
}

bool CheckNrrd(const std::string& path, Int64 maxBytes, NrrdLayout& out, std::string& why)
{
  const Int64 fileSize = FileSize(path);
  const Int64 window = 0x400000 - 1; // what vtkNrrdReader reads of the header
  const std::string buffer = ReadBytes(path, 0, window);
  if (buffer.compare(0, 4, "NRRD") != 0)
  {
    why = "not a NRRD file (it does not start with \"NRRD\")";
    return false;
  }
  // The header ends at the first blank line ("\n\n" or "\n\r\n"), searched from byte 1.
  size_t end = std::string::npos;
  for (size_t i = 1; i < buffer.size(); ++i)
  {
    if (buffer[i] != '\n')
    {
      continue;
    }
    if (i + 1 < buffer.size() && buffer[i + 1] == '\n')
    {
      end = i + 2;
      break;
    }
    if (i + 2 < buffer.size() && buffer[i + 1] == '\r' && buffer[i + 2] == '\n')
    {
      end = i + 3;
      break;
    }
  }
  if (end == std::string::npos && fileSize > window)
  {
    why = "no end of the header (a blank line) in its first 4 MiB";
    return false;
  }
  const std::string header = buffer.substr(0, end == std::string::npos ? buffer.size() : end);
  if (header.back() != '\n')
  {
    // vtkNrrdReader 9.1 loops forever on a last header line without its line end.
    why = "the header's last line has no line end (truncated?)";
    return false;
  }
  if (header.find('\0') != std::string::npos)
  {
    why = "the header holds a NUL byte";
    return false;
  }
  out.HeaderEnd = static_cast<Int64>(header.size());

  std::istringstream lines(header);
  std::string line;
  std::getline(lines, line); // NRRD000x
  int numDimensions = 0;
  bool haveSizes = false;
  std::vector<double> spacing;
  int dataFiles = 0;
  auto dimensionsOK = [&](const char* field)
  {
    if (numDimensions < 1 || numDimensions > 4)
    {
      why = std::string("field \"") + field + "\" with " + std::to_string(numDimensions) +
        " dimensions (needs 1 to 4, given before it)";
      return false;
    }
    return true;
  };
  while (std::getline(lines, line))
  {
    if (line.empty())
    {
      break;
    }
    if (line[0] == '#')
    {
      continue;
    }
    const size_t delm = line.find(": ");
    if (delm == std::string::npos)
    {
      continue; // "key:=value" pairs and other lines are ignored, as vtkNrrdReader does
    }
    const std::string field = line.substr(0, delm);
    const std::string value = Trim(line.substr(delm + 2));
    Int64 n = 0;
    if (field == "dimension")
    {
      if (!ParseInt(value, 1, 4, n))
      {
        why = "dimension \"" + value + "\" (needs 1 to 4)";
        return false;
      }
      numDimensions = static_cast<int>(n);
    }
    else if (field == "sizes")
    {
      if (!dimensionsOK("sizes"))
      {
        return false;
      }
      const std::vector<std::string> tokens = Split(value);
      if (static_cast<int>(tokens.size()) != numDimensions)
      {
        why = "sizes \"" + value + "\" for " + std::to_string(numDimensions) + " dimensions";
        return false;
      }
      out.Sizes.clear();
      for (const std::string& t : tokens)
      {
        if (!ParseInt(t, 1, std::numeric_limits<int>::max(), n))
        {
          why = "sizes \"" + value + "\" (each a whole number from 1)";
          return false;
        }
        out.Sizes.push_back(n);
      }
      haveSizes = true;
    }
    else if (field == "spacings")
    {
      if (!dimensionsOK("spacings"))
      {
        return false;
      }
      const std::vector<std::string> tokens = Split(value);
      spacing.assign(numDimensions, 0.0);
      for (int i = 0; i < numDimensions && i < static_cast<int>(tokens.size()); ++i)
      {
        spacing[i] = std::atof(tokens[i].c_str());
      }
    }
    else if (field == "type")
    {
      out.ScalarType = NrrdType(value);
      if (out.ScalarType == VTK_VOID)
      {
        why = "unsupported type \"" + value + "\"";
        return false;
      }
    }
    else if (field == "encoding")
    {
      const std::string e = Lower(value);
      if (e == "raw")
      {
        out.Encoding = "raw";
      }
      else if (e == "ascii" || e == "txt" || e == "text")
      {
        out.Encoding = "ascii";
      }
      else if (e == "gzip" || e == "gz")
      {
        out.Encoding = "gzip";
      }
      else
      {
        why = "unsupported encoding \"" + value + "\" (raw, ascii or gzip)";
        return false;
      }
    }
    else if (field == "data file" || field == "datafile")
    {
      const std::vector<std::string> tokens = Split(value);
      if (tokens.empty())
      {
        why = "an empty data file field";
        return false;
      }
      if (tokens[0] == "LIST" || tokens.size() >= 4)
      {
        why = "data split over a list or a pattern of files is not supported (\"" + value + "\")";
        return false;
      }
      if (++dataFiles > 1)
      {
        why = "more than one data file field";
        return false;
      }
      out.DataFile = value;
    }
    else if (field == "space")
    {
      if (value.find("time") != std::string::npos)
      {
        why = "a space with time (\"" + value + "\") is not supported";
        return false;
      }
      numDimensions = 3;
    }
    else if (field == "space dimension")
    {
      if (!ParseInt(value, 1, 4, n))
      {
        why = "space dimension \"" + value + "\" (needs 1 to 4)";
        return false;
      }
      numDimensions = static_cast<int>(n);
    }
    else if (field == "space origin")
    {
      if (value.size() < 2 || value.front() != '(' || value.back() != ')')
      {
        why = "space origin \"" + value + "\" (needs \"(x,y,z)\")";
        return false;
      }
    }
    else if (field == "space directions")
    {
      spacing.clear();
      for (const std::string& t : Split(value))
      {
        spacing.push_back(t == "none" ? 0.0 : NrrdVectorLength(t));
      }
    }
    else if (field == "endian")
    {
      if (value != "little" && value != "big")
      {
        why = "endian \"" + value + "\" (little or big)";
        return false;
      }
    }
    else if (field == "line skip" || field == "lineskip" || field == "byte skip" ||
      field == "byteskip")
    {
      if (std::atoi(value.c_str()) != 0)
      {
        why = field + " is not supported";
        return false;
      }
    }
  }
  if (!haveSizes)
  {
    why = "no sizes field";
    return false;
  }
  if (out.ScalarType == VTK_VOID)
  {
    why = "no type field";
    return false;
  }
  // vtkNrrdReader takes the first axis as the components when there are more than 3 axes, when
  // it has at most 9 samples or when its spacing is 0.
  std::vector<Int64> spatial = out.Sizes;
  out.Components = 1;
  if (spatial.size() > 3 || spatial[0] <= 9 || (!spacing.empty() && spacing[0] == 0))
  {
    out.Components = static_cast<int>(spatial[0]);
    spatial.erase(spatial.begin());
  }
  if (spatial.size() < 2 || spatial.size() > 3)
  {
    why = "not a 2D or 3D image (sizes give " + std::to_string(spatial.size()) + " spatial axes)";
    return false;
  }
  Int64 samples = 1;
  for (Int64 s : out.Sizes)
  {
    if (!MulCapped(samples, s, Int64Max / 16, samples))
    {
      why = "the sizes overflow";
      return false;
    }
  }
  if (!MulCapped(samples, vtkDataArray::GetDataTypeSize(out.ScalarType), Int64Max, out.Bytes) ||
    !CheckVolumeBytes(out.Bytes, maxBytes, why))
  {
    if (why.empty())
    {
      why = "the sizes overflow";
    }
    return false;
  }

  std::string dataPath = path;
  Int64 offset = out.HeaderEnd;
  std::string where = "the file after its header";
  if (!out.DataFile.empty())
  {
    dataPath = vtksys::SystemTools::CollapseFullPath(
      out.DataFile, vtksys::SystemTools::GetParentDirectory(path));
    if (!IsRegularFile(dataPath))
    {
      why = "its data file " + dataPath + " does not exist";
      return false;
    }
    offset = 0;
    where = "the data file " + dataPath;
    out.DataFile = dataPath;
  }
  else if (end == std::string::npos)
  {
    why = "no data: the header neither ends with a blank line nor names a data file";
    return false;
  }
  else if (out.Encoding == "ascii")
  {
    // vtkNrrdReader 9.1 parses text samples from the header file's first byte: every value
    // fails, and the volume comes back as uninitialized memory without an error.
    why = "ascii samples in the header's own file are not supported (VTK 9.1 misreads them); "
          "put them in a detached data file";
    return false;
  }
  const Int64 available = FileSize(dataPath) - offset;
  const Coding coding = out.Encoding == "raw"
    ? Coding::Raw
    : (out.Encoding == "gzip" ? Coding::Compressed : Coding::Text);
  return CheckPayload(coding, out.Bytes, samples, available, ZlibRatio, where, why);
}

// ---------------------------------------------------------------------------------------------
// MetaImage (.mha/.mhd), "Key = Value" lines up to ElementDataFile. MetaIO (VTK's copy) copies
// keys and string values into 255-byte buffers and formats file names from patterns: keys,
// values and paths are held to lengths and characters it survives.
struct MetaLayout
{
  Int64 Bytes = 0;
  Int64 Samples = 0;
};

int MetaTypeSize(const std::string& t)
{
  static const struct
  {
    const char* Name;
    int Size;
  } types[] = { { "MET_CHAR", 1 }, { "MET_UCHAR", 1 }, { "MET_SHORT", 2 }, { "MET_USHORT", 2 },
    { "MET_INT", 4 }, { "MET_UINT", 4 }, { "MET_LONG", 4 }, { "MET_ULONG", 4 },
    { "MET_LONG_LONG", 8 }, { "MET_ULONG_LONG", 8 }, { "MET_FLOAT", 4 }, { "MET_DOUBLE", 8 } };
  for (const auto& e : types)
  {
    if (t == e.Name)
    {
      return e.Size;
    }
  }
  return 0;
}

bool ParseBool(const std::string& v, bool& out)
{
  const std::string l = Lower(v);
  if (l == "true" || l == "t" || l == "1")
  {
    out = true;
    return true;
  }
  if (l == "false" || l == "f" || l == "0")
  {
    out = false;
    return true;
  }
  return false;
}

bool CheckMeta(const std::string& path, Int64 maxBytes, MetaLayout& out, std::string& why)
{
  // MetaIO keeps the header's file name in a 255-byte buffer, and the data file's full path too.
  constexpr size_t pathLimit = 250;
  if (path.size() > pathLimit)
  {
    why = "the path is longer than " + std::to_string(pathLimit) +
      " characters (MetaIO cannot hold it)";
    return false;
  }
  const std::string head = ReadBytes(path, 0, 1 << 20);
  size_t pos = 0;
  int lineNumber = 0;
  int ndims = 0;
  std::vector<Int64> dims;
  int typeSize = 0;
  Int64 channels = 1;
  bool binary = true;
  bool compressed = false;
  Int64 compressedSize = -2; // not given
  Int64 headerSize = 0;
  std::string dataFile;
  bool haveDataFile = false;
  std::vector<std::string> seen;
  while (!haveDataFile)
  {
    if (pos >= head.size())
    {
      why = head.size() >= (1u << 20) ? "no ElementDataFile field in the first MiB"
                                      : "no ElementDataFile field (not a MetaImage header?)";
      return false;
    }
    size_t eol = head.find('\n', pos);
    const bool lastLine = eol == std::string::npos;
    if (lastLine)
    {
      eol = head.size();
    }
    std::string line = head.substr(pos, eol - pos);
    pos = lastLine ? eol : eol + 1;
    ++lineNumber;
    const std::string where = "header line " + std::to_string(lineNumber);
    if (line.size() > 4000)
    {
      why = where + " is longer than 4000 characters";
      return false;
    }
    for (unsigned char c : line)
    {
      if ((c < 0x20 && c != '\t' && c != '\r') || c == 0x7f)
      {
        why = where + " holds a control character (not a MetaImage header?)";
        return false;
      }
    }
    if (Trim(line).empty())
    {
      continue;
    }
    const size_t eq = line.find('=');
    if (eq == std::string::npos)
    {
      why = where + " is not \"Key = Value\"";
      return false;
    }
    const std::string key = Trim(line.substr(0, eq));
    const std::string value = Trim(line.substr(eq + 1));
    bool identifier =
      !key.empty() && key.size() <= 64 && std::isalpha(static_cast<unsigned char>(key[0]));
    for (unsigned char c : key)
    {
      identifier = identifier && (std::isalnum(c) || c == '_');
    }
    if (!identifier)
    {
      why = where + ": \"" + key.substr(0, 64) + "\" is not a field name";
      return false;
    }
    const std::string k = Lower(key);
    if (std::find(seen.begin(), seen.end(), k) != seen.end())
    {
      why = where + ": " + key + " given twice";
      return false;
    }
    seen.push_back(k);
    const std::vector<std::string> tokens = Split(value);
    auto numbers = [&](size_t count)
    {
      if (ndims == 0)
      {
        why = where + ": " + key + " before NDims";
        return false;
      }
      double d = 0.0;
      bool ok = tokens.size() == count;
      for (size_t i = 0; ok && i < tokens.size(); ++i)
      {
        ok = ParseNumber(tokens[i], d);
      }
      if (!ok)
      {
        why = where + ": " + key + " \"" + value.substr(0, 80) + "\" (needs " +
          std::to_string(count) + " numbers)";
      }
      return ok;
    };
    Int64 n = 0;
    if (k == "ndims")
    {
      if (!ParseInt(value, 2, 3, n))
      {
        why = where + ": NDims \"" + value.substr(0, 80) + "\" (needs 2 or 3)";
        return false;
      }
      ndims = static_cast<int>(n);
    }
    else if (k == "dimsize")
    {
      if (!numbers(ndims))
      {
        return false;
      }
      dims.clear();
      for (const std::string& t : tokens)
      {
        if (!ParseInt(t, 1, std::numeric_limits<int>::max(), n))
        {
          why = where + ": DimSize \"" + value.substr(0, 80) + "\" (whole numbers from 1)";
          return false;
        }
        dims.push_back(n);
      }
    }
    else if (k == "elementspacing" || k == "elementsize" || k == "offset" || k == "position" ||
      k == "origin" || k == "centerofrotation")
    {
      if (!numbers(ndims))
      {
        return false;
      }
    }
    else if (k == "transformmatrix" || k == "rotation" || k == "orientation")
    {
      if (!numbers(static_cast<size_t>(ndims) * ndims))
      {
        return false;
      }
    }
    else if (k == "elementtype")
    {
      typeSize = MetaTypeSize(value);
      if (typeSize == 0)
      {
        why = where + ": unsupported ElementType \"" + value.substr(0, 80) + "\"";
        return false;
      }
    }
    else if (k == "elementnumberofchannels")
    {
      if (!ParseInt(value, 1, 64, channels))
      {
        why = where + ": ElementNumberOfChannels \"" + value.substr(0, 80) + "\" (1 to 64)";
        return false;
      }
    }
    else if (k == "binarydata" || k == "compresseddata" || k == "binarydatabyteordermsb" ||
      k == "elementbyteordermsb")
    {
      bool b = false;
      if (!ParseBool(value, b))
      {
        why = where + ": " + key + " \"" + value.substr(0, 80) + "\" (True or False)";
        return false;
      }
      if (k == "binarydata")
      {
        binary = b;
      }
      else if (k == "compresseddata")
      {
        compressed = b;
      }
    }
    else if (k == "compresseddatasize")
    {
      if (!ParseInt(value, 0, Int64Max / 2, compressedSize))
      {
        why = where + ": CompressedDataSize \"" + value.substr(0, 80) + "\"";
        return false;
      }
    }
    else if (k == "headersize")
    {
      if (!ParseInt(value, -1, Int64Max / 2, headerSize))
      {
        why = where + ": HeaderSize \"" + value.substr(0, 80) + "\" (-1 or more)";
        return false;
      }
    }
    else if (k == "objecttype")
    {
      if (Lower(value) != "image")
      {
        why = where + ": ObjectType \"" + value.substr(0, 80) + "\" is not Image";
        return false;
      }
    }
    else if (k == "elementdatafile")
    {
      haveDataFile = true;
      dataFile = value;
    }
    else if (value.size() > 200)
    {
      // Any other field: MetaIO copies string values into 255-byte buffers.
      why = where + ": the value of " + key + " is longer than 200 characters";
      return false;
    }
  }
  if (ndims == 0 || dims.empty())
  {
    why = "no NDims or DimSize field before ElementDataFile";
    return false;
  }
  if (typeSize == 0)
  {
    why = "no ElementType field before ElementDataFile";
    return false;
  }
  if (!binary && compressed)
  {
    why = "compressed text data (BinaryData = False with CompressedData = True)";
    return false;
  }
  Int64 samples = channels;
  for (Int64 d : dims)
  {
    if (!MulCapped(samples, d, Int64Max / 16, samples))
    {
      why = "DimSize overflows";
      return false;
    }
  }
  out.Samples = samples;
  out.Bytes = samples * typeSize;
  if (!CheckVolumeBytes(out.Bytes, maxBytes, why))
  {
    return false;
  }

  std::string dataPath = path;
  Int64 offset = static_cast<Int64>(pos);
  std::string where = "the file after its header";
  // MetaIO takes exactly these three spellings for data after the header (any other is a name).
  if (dataFile != "LOCAL" && dataFile != "Local" && dataFile != "local")
  {
    if (dataFile.empty() || dataFile.find('%') != std::string::npos ||
      Lower(dataFile).compare(0, 4, "list") == 0 ||
      std::any_of(
        dataFile.begin(), dataFile.end(), [](unsigned char c) { return std::isspace(c) != 0; }))
    {
      why = "ElementDataFile \"" + dataFile.substr(0, 80) +
        "\": only LOCAL or one file name without spaces is supported (no lists or patterns)";
      return false;
    }
    dataPath = vtksys::SystemTools::CollapseFullPath(
      dataFile, vtksys::SystemTools::GetParentDirectory(path));
    if (dataPath.size() > pathLimit ||
      vtksys::SystemTools::GetParentDirectory(path).size() + dataFile.size() + 1 > pathLimit)
    {
      why = "the data file's path is longer than " + std::to_string(pathLimit) +
        " characters (MetaIO cannot hold it)";
      return false;
    }
    if (!IsRegularFile(dataPath))
    {
      why = "its data file " + dataPath + " does not exist";
      return false;
    }
    offset = 0;
    where = "the data file " + dataPath;
  }
  Int64 available = FileSize(dataPath) - offset;
  if (headerSize > 0)
  {
    available -= headerSize;
  }
  if (compressed)
  {
    if (compressedSize > available)
    {
      why = "CompressedDataSize " + std::to_string(compressedSize) + " but " + where + " holds " +
        Describe(available) + " (truncated?)";
      return false;
    }
    if (compressedSize >= 0)
    {
      available = compressedSize;
    }
    if (available <= 0 && out.Bytes > 0)
    {
      why = "no compressed data in " + where;
      return false;
    }
  }
  const Coding coding = compressed ? Coding::Compressed : (binary ? Coding::Raw : Coding::Text);
  if (!CheckPayload(coding, out.Bytes, samples, available, ZlibRatio, where, why))
  {
    return false;
  }
  return !compressed ||
    CheckZlibStream(
      dataPath, offset + std::max<Int64>(headerSize, 0), available, out.Bytes, where, why);
}

// ---------------------------------------------------------------------------------------------
// VTK XML image data (.vti), checked on the element tree vtkXMLImageDataReader parsed in its
// RequestInformation (the XML up to <AppendedData>) and on the binary headers in the file.
int XMLTypeSize(const char* t)
{
  if (!t)
  {
    return 0;
  }
  static const struct
  {
    const char* Name;
    int Size;
  } types[] = { { "Int8", 1 }, { "UInt8", 1 }, { "Int16", 2 }, { "UInt16", 2 }, { "Int32", 4 },
    { "UInt32", 4 }, { "Int64", 8 }, { "UInt64", 8 }, { "Float32", 4 }, { "Float64", 8 } };
  for (const auto& e : types)
  {
    if (std::strcmp(t, e.Name) == 0)
    {
      return e.Size;
    }
  }
  return 0;
}

bool ParseExtent(const char* text, int extent[6])
{
  if (!text)
  {
    return false;
  }
  const std::vector<std::string> tokens = Split(text);
  if (tokens.size() != 6)
  {
    return false;
  }
  for (int i = 0; i < 6; ++i)
  {
    Int64 v = 0;
    if (!ParseInt(tokens[i], -(Int64(1) << 30), Int64(1) << 30, v))
    {
      return false;
    }
    extent[i] = static_cast<int>(v);
  }
  return extent[0] <= extent[1] && extent[2] <= extent[3] && extent[4] <= extent[5];
}

int Base64Value(unsigned char c)
{
  if (c >= 'A' && c <= 'Z')
    return c - 'A';
  if (c >= 'a' && c <= 'z')
    return c - 'a' + 26;
  if (c >= '0' && c <= '9')
    return c - '0' + 52;
  if (c == '+')
    return 62;
  if (c == '/')
    return 63;
  return -1;
}

// A binary block of the file: raw bytes from `Start`, or base64 text from `Start` to the next
// '<' (inline data) or to the end of the file (appended data).
struct BinaryStream
{
  std::string Path;
  Int64 Start = 0;
  bool Base64 = false;
  Int64 FileSize = 0;

  // Bytes available from Start (decoded bytes for base64).
  Int64 Available() const
  {
    if (!this->Base64)
    {
      return this->FileSize - this->Start;
    }
    Int64 chars = 0;
    std::ifstream in(this->Path, std::ios::in | std::ios::binary);
    in.seekg(this->Start);
    char c;
    while (in.get(c) && c != '<')
    {
      chars += Base64Value(static_cast<unsigned char>(c)) >= 0 ? 1 : 0;
    }
    return chars * 3 / 4;
  }

  // The first `count` bytes of the stream (fewer when it ends first).
  std::string Read(Int64 count) const
  {
    if (!this->Base64)
    {
      return ReadBytes(this->Path, this->Start, count);
    }
    std::string out;
    std::ifstream in(this->Path, std::ios::in | std::ios::binary);
    in.seekg(this->Start);
    unsigned int bits = 0;
    int nbits = 0;
    char c;
    while (static_cast<Int64>(out.size()) < count && in.get(c) && c != '<' && c != '=')
    {
      const int v = Base64Value(static_cast<unsigned char>(c));
      if (v < 0)
      {
        continue; // white space between the characters
      }
      bits = (bits << 6) | static_cast<unsigned int>(v);
      nbits += 6;
      if (nbits >= 8)
      {
        nbits -= 8;
        out.push_back(static_cast<char>((bits >> nbits) & 0xff));
      }
    }
    return out;
  }
};

Int64 Word(const std::string& bytes, size_t index, int wordSize, bool bigEndian)
{
  unsigned long long v = 0;
  for (int b = 0; b < wordSize; ++b)
  {
    const unsigned char c =
      static_cast<unsigned char>(bytes[index * wordSize + (bigEndian ? b : wordSize - 1 - b)]);
    v = (v << 8) | c;
  }
  return v > static_cast<unsigned long long>(Int64Max / 4) ? Int64Max / 4 : static_cast<Int64>(v);
}

// The size header of one binary array: one word (the byte count) when uncompressed, or
// [number of blocks, block size, last block size, compressed size of each block].
// `bytes` is what the array needs; `exact` is false for string arrays, whose size is only known
// from below (one byte per string).
bool CheckBinaryHeader(const BinaryStream& stream, Int64 bytes, bool exact, int wordSize,
  bool bigEndian, double ratio, const std::string& what, std::string& why)
{
  const Int64 available = stream.Available();
  const std::string where = what + " (" + (stream.Base64 ? "base64" : "raw") + " data at byte " +
    std::to_string(stream.Start) + ")";
  if (ratio <= 0.0)
  {
    const std::string h = stream.Read(wordSize);
    if (static_cast<int>(h.size()) < wordSize)
    {
      why = where + ": the data end before their size";
      return false;
    }
    const Int64 size = Word(h, 0, wordSize, bigEndian);
    if (size < bytes)
    {
      why = where + ": " + Describe(size) + " of data where the array needs " + Describe(bytes);
      return false;
    }
    return CheckPayload(Coding::Raw, size, 0, available - wordSize, 0.0, where, why);
  }
  const std::string h3 = stream.Read(3 * wordSize);
  if (static_cast<int>(h3.size()) < 3 * wordSize)
  {
    why = where + ": the data end inside the compression header";
    return false;
  }
  const Int64 blocks = Word(h3, 0, wordSize, bigEndian);
  const Int64 blockSize = Word(h3, 1, wordSize, bigEndian);
  const Int64 lastSize = Word(h3, 2, wordSize, bigEndian);
  if (blocks > (available / wordSize) - 3)
  {
    why = where + ": " + std::to_string(blocks) + " compressed blocks cannot fit in " +
      Describe(available);
    return false;
  }
  if (blocks == 0)
  {
    if (bytes > 0)
    {
      why = where + ": no compressed blocks where the array needs " + Describe(bytes);
      return false;
    }
    // VTK writes an empty array as 0 blocks with a last block of 0. VTK 9.1's parser takes
    // 0 x block size - block size + last block as the data's size when the last block is not 0,
    // and then reads a block that does not exist (a crash the volume fuzzer found).
    if (lastSize != 0)
    {
      why = where + ": no compressed blocks, but a last block of " + Describe(lastSize);
      return false;
    }
    return true;
  }
  if (blockSize <= 0 || lastSize > blockSize ||
    (exact && blockSize > std::max<Int64>(bytes, 1 << 24)) || blockSize > (Int64(1) << 31))
  {
    why = where + ": block size " + std::to_string(blockSize) + ", last block " +
      std::to_string(lastSize) + " for " + Describe(bytes);
    return false;
  }
  Int64 total = 0;
  if (!MulCapped(blocks - 1, blockSize, Int64Max / 4, total))
  {
    why = where + ": the blocks overflow";
    return false;
  }
  total += lastSize > 0 ? lastSize : blockSize;
  if (total < bytes || (exact && total - bytes > blockSize))
  {
    why =
      where + ": the blocks hold " + Describe(total) + " where the array needs " + Describe(bytes);
    return false;
  }
  const Int64 headerBytes = (3 + blocks) * wordSize;
  const std::string h = stream.Read(headerBytes);
  if (static_cast<Int64>(h.size()) < headerBytes)
  {
    why = where + ": the data end inside the compression header";
    return false;
  }
  Int64 compressedTotal = 0;
  for (Int64 b = 0; b < blocks; ++b)
  {
    const Int64 c = Word(h, static_cast<size_t>(3 + b), wordSize, bigEndian);
    const Int64 plain = b + 1 == blocks && lastSize > 0 ? lastSize : blockSize;
    if (c <= 0 || static_cast<double>(plain) > ratio * c + 1024.0)
    {
      why = where + ": block " + std::to_string(b) + " claims " + Describe(plain) + " from " +
        Describe(c) + " of compressed data";
      return false;
    }
    compressedTotal += c;
    if (compressedTotal > available - headerBytes)
    {
      why = where + ": the compressed blocks need " + Describe(compressedTotal) +
        " past the header but the data hold " + Describe(available - headerBytes) + " (truncated?)";
      return false;
    }
  }
  return true;
}

// Before VTK's parser: the attributes of the <VTKFile> tag its parser rejects with errors of its
// own (sent by an object no observer can reach), so that they read as ours.
bool PrecheckVti(const std::string& path, std::string& why)
{
  const std::string head = ReadBytes(path, 0, 1 << 16);
  const size_t start = head.find("<VTKFile");
  const size_t end = start == std::string::npos ? start : head.find('>', start);
  if (end == std::string::npos)
  {
    why = "no <VTKFile> element at the start (not a VTK XML file?)";
    return false;
  }
  const std::string tag = head.substr(start, end - start);
  auto attribute = [&](const char* name, std::string& value)
  {
    const size_t at = tag.find(std::string(" ") + name + "=\"");
    if (at == std::string::npos)
    {
      return false;
    }
    const size_t from = at + std::strlen(name) + 3;
    const size_t to = tag.find('"', from);
    value = tag.substr(from, to == std::string::npos ? std::string::npos : to - from);
    return true;
  };
  std::string value;
  if (attribute("header_type", value) && value != "UInt32" && value != "UInt64")
  {
    why = "header_type \"" + value + "\" (UInt32 or UInt64)";
    return false;
  }
  if (attribute("compressor", value) && value != "vtkZLibDataCompressor" &&
    value != "vtkLZ4DataCompressor" && value != "vtkLZMADataCompressor")
  {
    why = "unknown compressor \"" + value + "\"";
    return false;
  }
  return true;
}

// Collects the first error a VTK object reports (here: the XML parser's); warnings are dropped.
class FirstError : public vtkCommand
{
public:
  static FirstError* New() { return new FirstError; }
  void Execute(vtkObject*, unsigned long event, void* data) override
  {
    if (event == vtkCommand::ErrorEvent && this->Text.empty() && data)
    {
      this->Text = static_cast<const char*>(data);
      const size_t cut = this->Text.find("): ");
      this->Text = cut == std::string::npos ? this->Text : this->Text.substr(cut + 3);
      while (!this->Text.empty() && std::isspace(static_cast<unsigned char>(this->Text.back())))
      {
        this->Text.pop_back();
      }
    }
  }
  std::string Text;
};

// The XML is parsed here, with VTK's own parser, before any vtkXMLImageDataReader exists: that
// reader reads field data arrays already in its RequestInformation (a compression header at a
// bad offset crashed it there), so every array is checked first.
bool CheckVti(const std::string& path, Int64 maxBytes, std::string& why)
{
  std::ifstream in(path, std::ios::in | std::ios::binary);
  vtkNew<vtkXMLDataParser> parser;
  vtkNew<FirstError> errors;
  parser->AddObserver(vtkCommand::ErrorEvent, errors);
  parser->AddObserver(vtkCommand::WarningEvent, errors); // silenced: the checks below decide
  parser->SetStream(&in);
  if (!in || !parser->Parse())
  {
    why = "not well-formed XML" + (errors->Text.empty() ? std::string() : ": " + errors->Text);
    return false;
  }
  vtkXMLDataElement* root = parser->GetRootElement();
  if (!root || !root->GetName() || std::strcmp(root->GetName(), "VTKFile") != 0)
  {
    why = "no VTKFile element";
    return false;
  }
  const char* type = root->GetAttribute("type");
  if (!type || std::strcmp(type, "ImageData") != 0)
  {
    why = std::string("a VTK XML file of type ") + (type ? type : "(none)") + ", not ImageData";
    return false;
  }
  const char* byteOrder = root->GetAttribute("byte_order");
  const bool bigEndian = byteOrder && std::strcmp(byteOrder, "BigEndian") == 0;
  int wordSize = 4;
  if (const char* headerType = root->GetAttribute("header_type"))
  {
    if (std::strcmp(headerType, "UInt64") == 0)
    {
      wordSize = 8;
    }
    else if (std::strcmp(headerType, "UInt32") != 0)
    {
      why = std::string("header_type \"") + headerType + "\" (UInt32 or UInt64)";
      return false;
    }
  }
  double ratio = 0.0; // uncompressed
  if (const char* compressor = root->GetAttribute("compressor"))
  {
    if (std::strcmp(compressor, "vtkZLibDataCompressor") == 0)
    {
      ratio = ZlibRatio;
    }
    else if (std::strcmp(compressor, "vtkLZ4DataCompressor") == 0)
    {
      ratio = LZ4Ratio;
    }
    else if (std::strcmp(compressor, "vtkLZMADataCompressor") == 0)
    {
      ratio = LZMARatio;
    }
    else
    {
      why = std::string("unknown compressor \"") + compressor + "\"";
      return false;
    }
  }
  vtkXMLDataElement* image = root->FindNestedElementWithName("ImageData");
  int whole[6];
  if (!image || !ParseExtent(image->GetAttribute("WholeExtent"), whole))
  {
    why = "no ImageData element with a valid WholeExtent";
    return false;
  }
  vtkXMLDataElement* piece = nullptr;
  for (int i = 0; i < image->GetNumberOfNestedElements(); ++i)
  {
    vtkXMLDataElement* e = image->GetNestedElement(i);
    if (e->GetName() && std::strcmp(e->GetName(), "Piece") == 0)
    {
      if (piece)
      {
        why = "more than one Piece (multi-piece files are not supported)";
        return false;
      }
      piece = e;
    }
  }
  int extent[6];
  if (!piece || !ParseExtent(piece->GetAttribute("Extent"), extent) ||
    !std::equal(extent, extent + 6, whole))
  {
    why = "no Piece whose Extent is the WholeExtent";
    return false;
  }
  Int64 points = 1;
  Int64 cells = 1;
  for (int a = 0; a < 3; ++a)
  {
    const Int64 n = Int64(extent[2 * a + 1]) - extent[2 * a] + 1;
    points *= n;
    cells *= std::max<Int64>(n - 1, 1);
  }
  vtkXMLDataElement* appended = root->FindNestedElementWithName("AppendedData");
  bool appendedBase64 = false;
  if (appended)
  {
    const char* encoding = appended->GetAttribute("encoding");
    if (!encoding || (std::strcmp(encoding, "raw") != 0 && std::strcmp(encoding, "base64") != 0))
    {
      why = "AppendedData without encoding raw or base64";
      return false;
    }
    appendedBase64 = std::strcmp(encoding, "base64") == 0;
  }
  const Int64 fileSize = FileSize(path);
  Int64 total = 0;
  // The arrays VTK reads: the piece's point and cell data, and the image's field data (whose
  // arrays carry their own NumberOfTuples, allocated as given).
  const struct
  {
    const char* Name;
    vtkXMLDataElement* Element;
  } sections[] = { { "PointData", piece->FindNestedElementWithName("PointData") },
    { "CellData", piece->FindNestedElementWithName("CellData") },
    { "FieldData", image->FindNestedElementWithName("FieldData") } };
  for (const auto& section : sections)
  {
    vtkXMLDataElement* data = section.Element;
    if (!data)
    {
      continue;
    }
    const bool field = std::strcmp(section.Name, "FieldData") == 0;
    for (int i = 0; i < data->GetNumberOfNestedElements(); ++i)
    {
      vtkXMLDataElement* array = data->GetNestedElement(i);
      const char* name = array->GetAttribute("Name");
      const std::string what = std::string(section.Name) + " array " + std::to_string(i) +
        (name ? std::string(" \"") + name + "\"" : "");
      const char* type = array->GetAttribute("type");
      // Field data may hold strings (one byte each at least); the volume's arrays are numbers.
      const bool strings = field && type && std::strcmp(type, "String") == 0;
      const int size = strings ? 1 : XMLTypeSize(type);
      if (size == 0)
      {
        why = what + ": type " + (type ? type : "(none)") +
          (field ? " (numeric or String arrays only)" : " (numeric arrays only)");
        return false;
      }
      Int64 tuples = std::strcmp(section.Name, "PointData") == 0 ? points : cells;
      if (field)
      {
        const char* t = array->GetAttribute("NumberOfTuples");
        if (!t || !ParseInt(t, 0, Int64Max / 64, tuples))
        {
          why = what + ": NumberOfTuples \"" + (t ? t : "") + "\"";
          return false;
        }
      }
      Int64 components = 1;
      if (const char* c = array->GetAttribute("NumberOfComponents"))
      {
        if (!ParseInt(c, 1, 64, components))
        {
          why = what + ": NumberOfComponents \"" + c + "\" (1 to 64)";
          return false;
        }
      }
      Int64 values = 0;
      Int64 bytes = 0;
      if (!MulCapped(tuples, components, Int64Max / 16, values) ||
        !MulCapped(values, size, Int64Max / 16, bytes) || (total += bytes) > maxBytes)
      {
        why = "the arrays would take more than the limit of " + Describe(maxBytes);
        return false;
      }
      const char* format = array->GetAttribute("format");
      if (format && std::strcmp(format, "ascii") == 0)
      {
        if (!CheckPayload(Coding::Text, bytes, values, fileSize, 0.0, "the file", why))
        {
          why = what + ": " + why;
          return false;
        }
        continue;
      }
      BinaryStream stream;
      stream.Path = path;
      stream.FileSize = fileSize;
      if (format && std::strcmp(format, "appended") == 0)
      {
        Int64 offset = 0;
        const char* o = array->GetAttribute("offset");
        if (!appended || !o || !ParseInt(o, 0, Int64Max / 4, offset))
        {
          why = what + ": appended data without an AppendedData section or a valid offset";
          return false;
        }
        stream.Start = parser->GetAppendedDataPosition() + offset;
        stream.Base64 = appendedBase64;
      }
      else if (format && std::strcmp(format, "binary") == 0)
      {
        // Inline base64 data: after the start tag, past white space (as vtkXMLDataParser seeks).
        const Int64 tag = array->GetXMLByteIndex();
        const std::string text = ReadBytes(path, tag, 1 << 16);
        const size_t close = text.find('>');
        if (tag < 0 || close == std::string::npos)
        {
          why = what + ": cannot find its inline data";
          return false;
        }
        stream.Start = tag + static_cast<Int64>(close) + 1;
        stream.Base64 = true;
      }
      else
      {
        why = what + ": format " + (format ? format : "(none)") + " (ascii, binary or appended)";
        return false;
      }
      if (stream.Start < 0 || stream.Start >= fileSize)
      {
        why = what + ": its data start past the end of the file (truncated?)";
        return false;
      }
      if (!CheckBinaryHeader(stream, bytes, !strings, wordSize, bigEndian, ratio, what, why))
      {
        return false;
      }
    }
  }
  return true;
}

// ---------------------------------------------------------------------------------------------
// NIfTI-1, one file (.nii, or .nii.gz read through zlib's gz stream as VTK 9.1's
// vtkNIFTIImageReader reads it): the 348-byte header parsed here, in either byte order, and the
// samples it promises counted in the (inflated) file.
struct NiftiLayout
{
  Int64 Dims[3] = { 1, 1, 1 };
  int Components = 1;
  int ScalarType = VTK_VOID;
  Int64 VoxOffset = 352;
  Int64 Bytes = 0;
};

bool IsGzipName(const std::string& path)
{
  return Lower(vtksys::SystemTools::GetFilenameLastExtension(path)) == ".gz";
}

int NiftiType(int datatype, int& bytes)
{
  static const struct
  {
    int Code, Type, Bytes;
  } types[] = { { 2, VTK_UNSIGNED_CHAR, 1 }, { 4, VTK_SHORT, 2 }, { 8, VTK_INT, 4 },
    { 16, VTK_FLOAT, 4 }, { 64, VTK_DOUBLE, 8 }, { 256, VTK_SIGNED_CHAR, 1 },
    { 512, VTK_UNSIGNED_SHORT, 2 }, { 768, VTK_UNSIGNED_INT, 4 }, { 1024, VTK_TYPE_INT64, 8 },
    { 1280, VTK_TYPE_UINT64, 8 } };
  for (const auto& t : types)
  {
    if (t.Code == datatype)
    {
      bytes = t.Bytes;
      return t.Type;
    }
  }
  return VTK_VOID;
}

bool CheckNifti(const std::string& path, Int64 maxBytes, NiftiLayout& out, std::string& why)
{
  gzFile file = gzopen(path.c_str(), "rb");
  if (!file)
  {
    why = "cannot open the file";
    return false;
  }
  unsigned char header[348];
  const int got = gzread(file, header, sizeof(header));
  if (got != static_cast<int>(sizeof(header)))
  {
    gzclose(file);
    why = "the file holds fewer than the 348 bytes of a NIfTI-1 header (truncated?)";
    return false;
  }
  auto raw32 = [&](int at)
  {
    std::uint32_t v;
    std::memcpy(&v, header + at, 4);
    return v;
  };
  auto swap32 = [](std::uint32_t v)
  { return (v >> 24) | ((v >> 8) & 0xff00u) | ((v << 8) & 0xff0000u) | (v << 24); };
  bool swap = false;
  if (raw32(0) != 348u)
  {
    swap = swap32(raw32(0)) == 348u;
    if (!swap)
    {
      gzclose(file);
      why = raw32(0) == 540u || swap32(raw32(0)) == 540u
        ? "a NIfTI-2 header (only NIfTI-1 is supported)"
        : "not a NIfTI-1 file (sizeof_hdr is not 348)";
      return false;
    }
  }
  auto int16 = [&](int at)
  {
    std::uint16_t v;
    std::memcpy(&v, header + at, 2);
    if (swap)
    {
      v = static_cast<std::uint16_t>((v >> 8) | (v << 8));
    }
    return static_cast<int>(static_cast<std::int16_t>(v));
  };
  auto float32 = [&](int at)
  {
    std::uint32_t v = raw32(at);
    if (swap)
    {
      v = swap32(v);
    }
    float f;
    std::memcpy(&f, &v, 4);
    return static_cast<double>(f);
  };
  const std::string magic(reinterpret_cast<const char*>(header + 344), 4);
  if (magic != std::string("n+1\0", 4))
  {
    gzclose(file);
    why = magic == std::string("ni1\0", 4)
      ? "a header whose samples are in a separate .img file (only single .nii files are supported)"
      : "no NIfTI-1 magic \"n+1\" (Analyze 7.5 files are not supported)";
    return false;
  }
  const int rank = int16(40);
  if (rank < 2 || rank > 7)
  {
    gzclose(file);
    why = "dim[0] = " + std::to_string(rank) + " (needs 2 to 7)";
    return false;
  }
  Int64 dim[8] = { rank, 1, 1, 1, 1, 1, 1, 1 };
  for (int i = 1; i <= rank; ++i)
  {
    dim[i] = int16(40 + 2 * i);
    if (dim[i] < 1)
    {
      gzclose(file);
      why = "dim[" + std::to_string(i) + "] = " + std::to_string(dim[i]) + " (needs 1 or more)";
      return false;
    }
  }
  if (dim[4] > 1 || dim[6] > 1 || dim[7] > 1)
  {
    gzclose(file);
    why = "a time series or more than 5 dimensions (dim " + std::to_string(dim[4]) + ", " +
      std::to_string(dim[6]) + ", " + std::to_string(dim[7]) + " past z; not supported)";
    return false;
  }
  if (dim[5] > 64)
  {
    gzclose(file);
    why = "dim[5] = " + std::to_string(dim[5]) + " vector components (1 to 64)";
    return false;
  }
  const int datatype = int16(70);
  int size = 0;
  out.ScalarType = NiftiType(datatype, size);
  if (out.ScalarType == VTK_VOID)
  {
    gzclose(file);
    why = "datatype " + std::to_string(datatype) +
      " (integer or real samples only: no binary, complex or RGB)";
    return false;
  }
  if (int16(72) != 8 * size)
  {
    gzclose(file);
    why = "bitpix " + std::to_string(int16(72)) + " for datatype " + std::to_string(datatype);
    return false;
  }
  for (int i = 1; i <= 3; ++i)
  {
    const double d = float32(76 + 4 * i);
    if (!std::isfinite(d) || (i <= rank && d == 0.0))
    {
      gzclose(file);
      why =
        "pixdim[" + std::to_string(i) + "] = " + std::to_string(d) + " (needs a non-zero spacing)";
      return false;
    }
  }
  const double voxOffset = float32(108);
  if (!std::isfinite(voxOffset) || voxOffset < 352.0 || voxOffset > 1e9 ||
    voxOffset != std::floor(voxOffset))
  {
    gzclose(file);
    why = "vox_offset " + std::to_string(voxOffset) + " (a whole number from 352)";
    return false;
  }
  // scl_slope, scl_inter, the quaternion, its offsets and the sform rows: finite numbers.
  for (int at : { 112, 116, 256, 260, 264, 268, 272, 276, 280, 284, 288, 292, 296, 300, 304, 308,
         312, 316, 320, 324 })
  {
    if (!std::isfinite(float32(at)))
    {
      gzclose(file);
      why = "a scaling or orientation field (byte " + std::to_string(at) + ") is not a number";
      return false;
    }
  }
  out.VoxOffset = static_cast<Int64>(voxOffset);
  out.Components = static_cast<int>(dim[5]);
  Int64 samples = 1;
  for (int i = 1; i <= 5; ++i)
  {
    if (!MulCapped(samples, dim[i], Int64Max / 16, samples))
    {
      gzclose(file);
      why = "the dimensions overflow";
      return false;
    }
  }
  for (int a = 0; a < 3; ++a)
  {
    out.Dims[a] = dim[a + 1];
  }
  if (!MulCapped(samples, size, Int64Max / 16, out.Bytes) ||
    !CheckVolumeBytes(out.Bytes, maxBytes, why))
  {
    gzclose(file);
    if (why.empty())
    {
      why = "the dimensions overflow";
    }
    return false;
  }
  // The samples: counted in the file (one pass of zlib over a .nii.gz, nothing kept).
  Int64 available = 0;
  if (gzdirect(file))
  {
    available = FileSize(path) - static_cast<Int64>(sizeof(header));
  }
  else
  {
    std::vector<char> chunk(1 << 20);
    const Int64 wanted = out.VoxOffset + out.Bytes - static_cast<Int64>(sizeof(header));
    int n = 0;
    while (available < wanted &&
      (n = gzread(file, chunk.data(), static_cast<unsigned>(chunk.size()))) > 0)
    {
      available += n;
    }
    int code = Z_OK;
    const char* message = gzerror(file, &code);
    if (n < 0 || (code != Z_OK && code != Z_BUF_ERROR))
    {
      gzclose(file);
      why = std::string("the compressed data are corrupt (zlib: ") + (message ? message : "") + ")";
      return false;
    }
  }
  gzclose(file);
  available -= out.VoxOffset - static_cast<Int64>(sizeof(header));
  return CheckPayload(Coding::Raw, out.Bytes, samples, std::max<Int64>(available, 0), 0.0,
    IsGzipName(path) ? "the inflated file after vox_offset" : "the file after vox_offset", why);
}

// NIfTI's world (RAS: x right, y anterior, z superior) as ours (LPS, DICOM's patient frame, in
// which vtkMedVisDICOMSeriesReader orients and NRRD files from Slicer are written): x and y
// negated. The one place this conversion is made; see the class doc.
void NiftiIndexToLPS(vtkNIFTIImageReader* reader, vtkInformation* readerInfo, double origin[3],
  double spacing[3], double direction[9], std::string& source)
{
  double dataSpacing[3] = { 1.0, 1.0, 1.0 };
  double dataOrigin[3] = { 0.0, 0.0, 0.0 };
  if (readerInfo->Has(vtkDataObject::SPACING()))
  {
    readerInfo->Get(vtkDataObject::SPACING(), dataSpacing);
  }
  if (readerInfo->Has(vtkDataObject::ORIGIN()))
  {
    readerInfo->Get(vtkDataObject::ORIGIN(), dataOrigin);
  }
  // VTK data coordinates (origin + index * spacing, slices already reversed when qfac is -1)
  // -> RAS: the sform when the file has one (sform_code > 0), else the qform, else none (the
  // index axes scaled by pixdim, NIfTI's "method 1", taken as they are).
  vtkMatrix4x4* toRAS = reader->GetSFormMatrix();
  source = "sform";
  if (!toRAS || reader->GetNIFTIHeader()->GetSFormCode() <= 0)
  {
    toRAS = reader->GetQFormMatrix();
    source = "qform";
    if (!toRAS || reader->GetNIFTIHeader()->GetQFormCode() <= 0)
    {
      toRAS = nullptr;
      source = "none";
    }
  }
  const double flip[3] = { toRAS ? -1.0 : 1.0, toRAS ? -1.0 : 1.0, 1.0 };
  for (int r = 0; r < 3; ++r)
  {
    double o = toRAS ? toRAS->GetElement(r, 3) : 0.0;
    for (int c = 0; c < 3; ++c)
    {
      o += (toRAS ? toRAS->GetElement(r, c) : (r == c ? 1.0 : 0.0)) * dataOrigin[c];
    }
    origin[r] = flip[r] * o;
  }
  // index -> LPS is flip * M * diag(spacing): split into unit columns (direction) and their
  // lengths (spacing).
  for (int c = 0; c < 3; ++c)
  {
    double column[3];
    double length = 0.0;
    for (int r = 0; r < 3; ++r)
    {
      column[r] =
        flip[r] * (toRAS ? toRAS->GetElement(r, c) : (r == c ? 1.0 : 0.0)) * dataSpacing[c];
      length += column[r] * column[r];
    }
    length = std::sqrt(length);
    spacing[c] = length;
    for (int r = 0; r < 3; ++r)
    {
      direction[3 * r + c] = length > 0.0 ? column[r] / length : (r == c ? 1.0 : 0.0);
    }
  }
}

// Whether the direction's columns are orthonormal (a rotation or a reflection, no shear).
bool Orthonormal(const double d[9])
{
  for (int a = 0; a < 3; ++a)
  {
    for (int b = 0; b < 3; ++b)
    {
      double dot = 0.0;
      for (int r = 0; r < 3; ++r)
      {
        dot += d[3 * r + a] * d[3 * r + b];
      }
      if (std::abs(dot - (a == b ? 1.0 : 0.0)) > 1e-4)
      {
        return false;
      }
    }
  }
  return true;
}
}

//----------------------------------------------------------------------------------------------
vtkMedVisVolumeFileReader::vtkMedVisVolumeFileReader()
  : MaximumBytes(Int64(16) << 30)
{
  this->SetNumberOfInputPorts(0);
  this->Forwarder = vtkCallbackCommand::New();
  this->Forwarder->SetClientData(this);
  this->Forwarder->SetCallback(&vtkMedVisVolumeFileReader::ForwardEvent);
}

vtkMedVisVolumeFileReader::~vtkMedVisVolumeFileReader()
{
  this->SetFileName(nullptr);
  if (this->Reader)
  {
    this->Reader->Delete();
  }
  this->Forwarder->Delete();
}

void vtkMedVisVolumeFileReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "MaximumBytes: " << this->MaximumBytes << "\n";
  os << indent << "ErrorMessage: " << this->ErrorMessage << "\n";
}

const char* vtkMedVisVolumeFileReader::GetFormatOfFileName(const char* fileName)
{
  if (!fileName)
  {
    return nullptr;
  }
  const std::string ext = Lower(vtksys::SystemTools::GetFilenameLastExtension(fileName));
  if (ext == ".vti")
  {
    return "vti";
  }
  if (ext == ".mha" || ext == ".mhd")
  {
    return "mha";
  }
  if (ext == ".nrrd" || ext == ".nhdr")
  {
    return "nrrd";
  }
  if (ext == ".nii" ||
    (ext == ".gz" &&
      Lower(vtksys::SystemTools::GetFilenameWithoutLastExtension(fileName)).size() > 4 &&
      Lower(vtksys::SystemTools::GetFilenameLastExtension(
        vtksys::SystemTools::GetFilenameWithoutLastExtension(fileName))) == ".nii"))
  {
    return "nii";
  }
  return nullptr;
}

void vtkMedVisVolumeFileReader::ForwardEvent(
  vtkObject* caller, unsigned long event, void* clientData, void* callData)
{
  auto* self = static_cast<vtkMedVisVolumeFileReader*>(clientData);
  if (event == vtkCommand::ProgressEvent)
  {
    self->UpdateProgress(callData ? *static_cast<double*>(callData) : 0.0);
    return;
  }
  std::string text = callData ? static_cast<const char*>(callData) : "";
  // VTK's messages read "ERROR: In file, line N\nclass (0x...): text": keep the text.
  const size_t cut = text.find("): ");
  if (cut != std::string::npos)
  {
    text = text.substr(cut + 3);
  }
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back())))
  {
    text.pop_back();
  }
  if (event == vtkCommand::ErrorEvent)
  {
    if (vtkExecutive::SafeDownCast(caller))
    {
      text = "VTK's reader failed"; // the executive's message is a dump of the request
    }
    if (self->ReaderError.empty())
    {
      self->ReaderError = text.empty() ? "VTK's reader failed" : text;
    }
  }
  else if (event == vtkCommand::WarningEvent)
  {
    vtkWarningWithObjectMacro(self, << (self->FileName ? self->FileName : "") << ": " << text);
  }
}

bool vtkMedVisVolumeFileReader::Fail(const std::string& why)
{
  if (this->ErrorMessage.empty())
  {
    this->ErrorMessage =
      (this->FileName ? std::string(this->FileName) : std::string("(no file)")) + ": " + why;
  }
  vtkErrorMacro(<< this->ErrorMessage);
  return false;
}

// A refused file is not a pipeline failure: RequestInformation and RequestData return 1 with an
// empty extent and an empty output (the executive would otherwise print its own error dump next
// to ours); the reason is the vtkErrorMacro message and GetErrorMessage().
int vtkMedVisVolumeFileReader::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  const int empty[6] = { 0, -1, 0, -1, 0, -1 };
  outputVector->GetInformationObject(0)->Set(
    vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), empty, 6);
  this->Check(outputVector);
  return 1;
}

bool vtkMedVisVolumeFileReader::Check(vtkInformationVector* outputVector)
{
  this->ErrorMessage.clear();
  this->ReaderError.clear();
  if (this->Reader)
  {
    this->Reader->Delete();
    this->Reader = nullptr;
  }
  if (!this->FileName || !*this->FileName)
  {
    return this->Fail("no file name given");
  }
  const std::string path = this->FileName;
  const char* format = GetFormatOfFileName(this->FileName);
  if (!format)
  {
    return this->Fail("unknown volume format (.vti, .mha, .mhd, .nrrd, .nhdr, .nii or .nii.gz)");
  }
  if (vtksys::SystemTools::FileIsDirectory(path) || !IsRegularFile(path))
  {
    return this->Fail("not a readable file");
  }
  std::string why;
  NrrdLayout nrrdLayout;
  MetaLayout metaLayout;
  NiftiLayout niftiLayout;
  this->Nifti = false;
  if (std::strcmp(format, "nii") == 0)
  {
    if (!CheckNifti(path, this->MaximumBytes, niftiLayout, why))
    {
      return this->Fail(why);
    }
    auto* r = vtkNIFTIImageReader::New();
    r->SetFileName(this->FileName);
    this->Reader = r;
    this->Nifti = true;
  }
  else if (std::strcmp(format, "nrrd") == 0)
  {
    if (!CheckNrrd(path, this->MaximumBytes, nrrdLayout, why))
    {
      return this->Fail(why);
    }
    auto* r = vtkNrrdReader::New();
    r->SetFileName(this->FileName);
    this->Reader = r;
  }
  else if (std::strcmp(format, "mha") == 0)
  {
    if (!CheckMeta(path, this->MaximumBytes, metaLayout, why))
    {
      return this->Fail(why);
    }
    auto* r = vtkMetaImageReader::New();
    r->SetFileName(this->FileName);
    this->Reader = r;
  }
  else
  {
    if (!PrecheckVti(path, why) || !CheckVti(path, this->MaximumBytes, why))
    {
      return this->Fail(why);
    }
    auto* r = vtkXMLImageDataReader::New();
    r->SetFileName(this->FileName);
    this->Reader = r;
  }
  for (unsigned long event :
    { vtkCommand::ErrorEvent, vtkCommand::WarningEvent, vtkCommand::ProgressEvent })
  {
    this->Reader->AddObserver(event, this->Forwarder);
  }
  // The reader's executive reports "returned failure" (with a dump of the request) when the
  // reader fails: caught here too, the reader's own message comes first.
  this->Reader->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, this->Forwarder);
  this->Reader->UpdateInformation();
  if (!this->ReaderError.empty())
  {
    return this->Fail(this->ReaderError);
  }
  vtkInformation* readerInfo = this->Reader->GetOutputInformation(0);
  int extent[6] = { 0, -1, 0, -1, 0, -1 };
  if (readerInfo && readerInfo->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
  {
    readerInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent);
  }
  if (extent[1] < extent[0] || extent[3] < extent[2] || extent[5] < extent[4])
  {
    return this->Fail("the header describes no image");
  }
  if (!vtkXMLImageDataReader::SafeDownCast(this->Reader))
  {
    // VTK's reader must see the volume our parse saw: the bytes checked are the bytes it reads,
    // and its buffer (VTK's type size) is not smaller than what it reads into it.
    auto* image = vtkImageReader2::SafeDownCast(this->Reader);
    Int64 points = 1;
    for (int a = 0; a < 3; ++a)
    {
      points *= Int64(extent[2 * a + 1]) - extent[2 * a] + 1;
    }
    const Int64 vtkBytes = points * image->GetNumberOfScalarComponents() *
      vtkDataArray::GetDataTypeSize(image->GetDataScalarType());
    const Int64 checked = nrrdLayout.Bytes > 0 ? nrrdLayout.Bytes
      : niftiLayout.Bytes > 0                  ? niftiLayout.Bytes
                                               : metaLayout.Bytes;
    if (vtkBytes < checked || ((nrrdLayout.Bytes > 0 || this->Nifti) && vtkBytes != checked))
    {
      return this->Fail("VTK's reader sees a volume of " + Describe(vtkBytes) +
        " where the header describes " + Describe(checked));
    }
    if (auto* nrrd = vtkNrrdReader::SafeDownCast(this->Reader))
    {
      // Raw data after the header are read from VTK's header size on: it must be ours.
      const Int64 vtkHeader = static_cast<Int64>(nrrd->GetHeaderSize());
      if (nrrdLayout.DataFile.empty() && nrrdLayout.Encoding == "raw" &&
        FileSize(path) - vtkHeader < nrrdLayout.Bytes)
      {
        return this->Fail("the header promises " + Describe(nrrdLayout.Bytes) +
          " of samples after " + Describe(vtkHeader) + " of header, more than the file holds");
      }
    }
  }
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  for (vtkInformationDoubleVectorKey* key :
    { vtkDataObject::SPACING(), vtkDataObject::ORIGIN(), vtkDataObject::DIRECTION() })
  {
    if (readerInfo->Has(key))
    {
      outInfo->CopyEntry(readerInfo, key);
    }
  }
  if (readerInfo->Has(vtkDataObject::POINT_DATA_VECTOR()))
  {
    outInfo->CopyEntry(readerInfo, vtkDataObject::POINT_DATA_VECTOR(), 1);
  }
  if (this->Nifti)
  {
    auto* nifti = static_cast<vtkNIFTIImageReader*>(this->Reader);
    std::string source;
    NiftiIndexToLPS(
      nifti, readerInfo, this->NiftiOrigin, this->NiftiSpacing, this->NiftiDirection, source);
    if (!Orthonormal(this->NiftiDirection))
    {
      return this->Fail("the " + source + " has a shear (non-orthogonal axes are not supported)");
    }
    outInfo->Set(vtkDataObject::SPACING(), this->NiftiSpacing, 3);
    outInfo->Set(vtkDataObject::ORIGIN(), this->NiftiOrigin, 3);
    outInfo->Set(vtkDataObject::DIRECTION(), this->NiftiDirection, 9);
    // scl_slope 0 means "no scaling"; otherwise the values are slope * stored + intercept, in
    // float (double for 64-bit and double samples).
    const double slope = nifti->GetRescaleSlope();
    const double intercept = nifti->GetRescaleIntercept();
    this->NiftiRescale = slope != 0.0 && (slope != 1.0 || intercept != 0.0);
    this->NiftiSlope = slope;
    this->NiftiIntercept = intercept;
    if (this->NiftiRescale)
    {
      const int stored = nifti->GetDataScalarType();
      const bool wide =
        stored == VTK_DOUBLE || stored == VTK_TYPE_INT64 || stored == VTK_TYPE_UINT64;
      vtkDataObject::SetPointDataActiveScalarInfo(
        outInfo, wide ? VTK_DOUBLE : VTK_FLOAT, nifti->GetNumberOfScalarComponents());
    }
  }
  return true;
}

int vtkMedVisVolumeFileReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkImageData* output = vtkImageData::GetData(outputVector);
  output->Initialize();
  if (!this->Reader || !this->ErrorMessage.empty())
  {
    // Refused in RequestInformation, which said why. Aborted: no "done" progress.
    this->SetAbortExecute(1);
    return 1;
  }
  this->ReaderError.clear();
  this->Reader->Update();
  vtkImageData* image = vtkImageData::SafeDownCast(this->Reader->GetOutputDataObject(0));
  if (!this->ReaderError.empty())
  {
    this->SetAbortExecute(1);
    this->Fail(this->ReaderError);
    return 1;
  }
  vtkDataArray* scalars = image ? image->GetPointData()->GetScalars() : nullptr;
  if (!scalars)
  {
    this->SetAbortExecute(1);
    this->Fail("no point scalars were read");
    return 1;
  }
  if (scalars->GetNumberOfTuples() != image->GetNumberOfPoints() || image->GetNumberOfPoints() < 1)
  {
    this->SetAbortExecute(1);
    this->Fail("the reader returned " + std::to_string(scalars->GetNumberOfTuples()) +
      " values for " + std::to_string(image->GetNumberOfPoints()) + " points");
    return 1;
  }
  output->ShallowCopy(image);
  if (this->Nifti)
  {
    output->SetOrigin(this->NiftiOrigin);
    output->SetSpacing(this->NiftiSpacing);
    output->SetDirectionMatrix(this->NiftiDirection);
    if (this->NiftiRescale)
    {
      const bool wide = scalars->GetDataType() == VTK_DOUBLE ||
        scalars->GetDataType() == VTK_TYPE_INT64 || scalars->GetDataType() == VTK_TYPE_UINT64;
      vtkSmartPointer<vtkDataArray> scaled = vtkSmartPointer<vtkDataArray>::Take(
        vtkDataArray::CreateDataArray(wide ? VTK_DOUBLE : VTK_FLOAT));
      scaled->SetName(scalars->GetName());
      const int components = scalars->GetNumberOfComponents();
      scaled->SetNumberOfComponents(components);
      scaled->SetNumberOfTuples(scalars->GetNumberOfTuples());
      for (vtkIdType t = 0; t < scalars->GetNumberOfTuples(); ++t)
      {
        for (int c = 0; c < components; ++c)
        {
          scaled->SetComponent(
            t, c, scalars->GetComponent(t, c) * this->NiftiSlope + this->NiftiIntercept);
        }
      }
      output->GetPointData()->SetScalars(scaled);
    }
  }
  return 1;
}

// vtkMedVisVolumeFileReader: the phantom written in every format and encoding it accepts is read
// back sample for sample; each corrupted header and truncated payload is refused with an error
// that names the problem, an empty output and no crash (several of these crash, leak or overflow
// in VTK 9.1's own readers: docs/TESTING.md, "Fuzzing").
#include "MedVisTestHelpers.h" // MEDVIS_CHECK_MSG: checks that count and report
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkMedVisHeadPhantomSource.h"
#include "vtkMedVisVolumeFileReader.h"
#include "vtkMetaImageWriter.h"
#include "vtkNIFTIImageWriter.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkShortArray.h"
#include "vtkStringArray.h"
#include "vtkXMLImageDataWriter.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace
{

class Errors : public vtkCommand
{
public:
  static Errors* New() { return new Errors; }
  void Execute(vtkObject*, unsigned long event, void* data) override
  {
    if (event == vtkCommand::ErrorEvent)
    {
      this->Texts.push_back(data ? static_cast<const char*>(data) : "");
    }
  }
  std::vector<std::string> Texts;
};

std::string Slurp(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void Spit(const std::string& path, const std::string& bytes)
{
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

std::string Replace(std::string text, const std::string& from, const std::string& to)
{
  const size_t at = text.find(from);
  MEDVIS_CHECK_MSG(at != std::string::npos, "\"" << from << "\" is not in the file to corrupt");
  if (at != std::string::npos)
  {
    text.replace(at, from.size(), to);
  }
  return text;
}

struct Read
{
  vtkSmartPointer<vtkImageData> Image;
  std::string Error;
  std::vector<std::string> Reported;
};

Read ReadFile(const std::string& path)
{
  vtkNew<vtkMedVisVolumeFileReader> reader;
  vtkNew<Errors> errors;
  reader->AddObserver(vtkCommand::ErrorEvent, errors);
  reader->SetFileName(path.c_str());
  reader->Update();
  Read r;
  r.Image = reader->GetOutput();
  r.Error = reader->GetErrorMessage();
  r.Reported = errors->Texts;
  return r;
}

// The file reads without an error and holds the phantom's samples.
void ExpectSame(const std::string& path, vtkImageData* phantom)
{
  const Read r = ReadFile(path);
  MEDVIS_CHECK_MSG(
    r.Error.empty() && r.Reported.empty(), path << ": unexpected error: " << r.Error);
  int dims[3] = { 0, 0, 0 };
  r.Image->GetDimensions(dims);
  int expected[3];
  phantom->GetDimensions(expected);
  MEDVIS_CHECK_MSG(dims[0] == expected[0] && dims[1] == expected[1] && dims[2] == expected[2],
    path << ": dimensions " << dims[0] << "x" << dims[1] << "x" << dims[2]);
  vtkDataArray* got = r.Image->GetPointData()->GetScalars();
  vtkDataArray* want = phantom->GetPointData()->GetScalars();
  MEDVIS_CHECK_MSG(got && got->GetNumberOfTuples() == want->GetNumberOfTuples() &&
      got->GetNumberOfComponents() == 1,
    path << ": no scalars or a wrong count");
  if (got && got->GetNumberOfTuples() == want->GetNumberOfTuples())
  {
    vtkIdType differ = 0;
    for (vtkIdType i = 0; i < want->GetNumberOfTuples(); ++i)
    {
      differ += got->GetTuple1(i) != want->GetTuple1(i) ? 1 : 0;
    }
    MEDVIS_CHECK_MSG(differ == 0, path << ": " << differ << " samples differ from the phantom");
  }
}

// The file is refused: an error naming the file and containing `reason`, reported through
// vtkErrorMacro too, and an empty output.
void ExpectRefused(const std::string& path, const std::string& reason)
{
  const Read r = ReadFile(path);
  MEDVIS_CHECK_MSG(r.Error.find(path + ": ") == 0 && r.Error.find(reason) != std::string::npos,
    path << ": the error \"" << r.Error << "\" does not say \"" << reason << "\"");
  MEDVIS_CHECK_MSG(!r.Reported.empty() && r.Reported[0].find(reason) != std::string::npos,
    path << ": the error was not reported through vtkErrorMacro");
  MEDVIS_CHECK_MSG(r.Image->GetNumberOfPoints() == 0,
    path << ": refused, but the output has " << r.Image->GetNumberOfPoints() << " points");
}

std::string NrrdHeader(const std::string& extra, const std::string& sizes = "20 18 16")
{
  return "NRRD0004\ntype: short\ndimension: 3\nsizes: " + sizes +
    "\nendian: little\nspace directions: (1,0,0) (0,1,0) (0,0,1)\n" + extra;
}
}

int TestMedVisVolumeFileReader(int argc, char* argv[])
{
  std::string root = std::filesystem::temp_directory_path().string();
  for (int i = 1; i + 1 < argc; ++i)
  {
    if (std::string(argv[i]) == "-T")
    {
      root = argv[i + 1];
    }
  }
  const std::string dir = root + "/volume-file-reader";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  auto at = [&](const std::string& name) { return dir + "/" + name; };

  vtkNew<vtkMedVisHeadPhantomSource> source;
  source->SetDimensions(20, 18, 16);
  source->SetSupersampling(1);
  source->Update();
  vtkImageData* phantom = source->GetOutput();
  MEDVIS_CHECK_MSG(
    phantom->GetPointData()->GetScalars()->GetDataType() == VTK_SHORT, "phantom type");
  const vtkIdType n = phantom->GetNumberOfPoints();
  const std::string samples(
    static_cast<const char*>(phantom->GetScalarPointer()), static_cast<size_t>(n) * 2);

  // ---- Good files, every encoding the reader accepts.
  struct XMLVariant
  {
    const char* Name;
    int Mode;
    bool Compress;
  };
  for (const XMLVariant& v : { XMLVariant{ "appended-raw.vti", vtkXMLWriter::Appended, false },
         XMLVariant{ "appended-zlib.vti", vtkXMLWriter::Appended, true },
         XMLVariant{ "binary-zlib.vti", vtkXMLWriter::Binary, true },
         XMLVariant{ "binary-raw.vti", vtkXMLWriter::Binary, false },
         XMLVariant{ "ascii.vti", vtkXMLWriter::Ascii, false } })
  {
    vtkNew<vtkXMLImageDataWriter> w;
    w->SetInputData(phantom);
    w->SetFileName(at(v.Name).c_str());
    w->SetDataMode(v.Mode);
    w->SetEncodeAppendedData(false);
    if (!v.Compress)
    {
      w->SetCompressorTypeToNone();
    }
    MEDVIS_CHECK_MSG(w->Write() == 1, "writing " << v.Name);
    ExpectSame(at(v.Name), phantom);
  }
  {
    vtkNew<vtkXMLImageDataWriter> w;
    w->SetInputData(phantom);
    w->SetFileName(at("appended-base64.vti").c_str());
    w->SetEncodeAppendedData(true);
    MEDVIS_CHECK_MSG(w->Write() == 1, "writing appended-base64.vti");
    ExpectSame(at("appended-base64.vti"), phantom);
  }
  {
    // Field data (a number and a string array) beside the scalars: read as well.
    vtkNew<vtkImageData> withFields;
    withFields->ShallowCopy(phantom);
    vtkNew<vtkShortArray> numbers;
    numbers->SetName("numbers");
    numbers->InsertNextValue(7);
    numbers->InsertNextValue(8);
    vtkNew<vtkStringArray> names;
    names->SetName("names");
    names->InsertNextValue("head");
    names->InsertNextValue("phantom");
    withFields->GetFieldData()->AddArray(numbers);
    withFields->GetFieldData()->AddArray(names);
    for (int mode : { vtkXMLWriter::Appended, vtkXMLWriter::Binary, vtkXMLWriter::Ascii })
    {
      const std::string name = "fields-" + std::to_string(mode) + ".vti";
      vtkNew<vtkXMLImageDataWriter> w;
      w->SetInputData(withFields);
      w->SetFileName(at(name).c_str());
      w->SetDataMode(mode);
      w->SetEncodeAppendedData(false);
      MEDVIS_CHECK_MSG(w->Write() == 1, "writing " << name);
      ExpectSame(at(name), phantom);
    }
  }
  for (bool compress : { false, true })
  {
    vtkNew<vtkMetaImageWriter> w;
    w->SetInputData(phantom);
    w->SetFileName(at(compress ? "zlib.mha" : "raw.mha").c_str());
    w->SetCompression(compress);
    w->Write();
    ExpectSame(at(compress ? "zlib.mha" : "raw.mha"), phantom);
  }
  {
    vtkNew<vtkMetaImageWriter> w;
    w->SetInputData(phantom);
    w->SetFileName(at("detached.mhd").c_str());
    w->SetRAWFileName(at("detached.raw").c_str());
    w->SetCompression(false);
    w->Write();
    ExpectSame(at("detached.mhd"), phantom);
  }
  Spit(at("attached.nrrd"), NrrdHeader("encoding: raw\n\n") + samples);
  ExpectSame(at("attached.nrrd"), phantom);
  Spit(at("detached.nhdr"), NrrdHeader("encoding: raw\ndata file: detached-nrrd.raw\n"));
  Spit(at("detached-nrrd.raw"), samples);
  ExpectSame(at("detached.nhdr"), phantom);
  {
    std::string text;
    const short* v = static_cast<const short*>(phantom->GetScalarPointer());
    for (vtkIdType i = 0; i < n; ++i)
    {
      text += std::to_string(v[i]) + (i % 20 == 19 ? "\n" : " ");
    }
    Spit(at("text.nhdr"), NrrdHeader("encoding: ascii\ndata file: text.txt\n"));
    Spit(at("text.txt"), text);
    ExpectSame(at("text.nhdr"), phantom);
  }

  // ---- Truncated payloads: each format, each encoding.
  for (const char* name : { "appended-raw.vti", "appended-zlib.vti", "appended-base64.vti",
         "raw.mha", "zlib.mha", "attached.nrrd" })
  {
    const std::string whole = Slurp(at(name));
    const std::string cut = std::string("truncated-") + name;
    Spit(at(cut), whole.substr(0, whole.size() * 2 / 3));
    ExpectRefused(at(cut), "(truncated?)");
  }
  Spit(at("truncated-attached2.nrrd"), NrrdHeader("encoding: raw\n\n") + samples.substr(0, 999));
  ExpectRefused(at("truncated-attached2.nrrd"), "holds 999 bytes (truncated?)");
  Spit(at("short-data.nhdr"), NrrdHeader("encoding: raw\ndata file: short-nrrd.raw\n"));
  Spit(at("short-nrrd.raw"), samples.substr(0, samples.size() - 2));
  ExpectRefused(at("short-data.nhdr"), "(truncated?)");
  Spit(at("short-raw.mhd"), Replace(Slurp(at("detached.mhd")), "detached.raw", "short-mhd.raw"));
  Spit(at("short-mhd.raw"), samples.substr(0, 100));
  ExpectRefused(at("short-raw.mhd"), "holds 100 bytes (truncated?)");
  Spit(at("short-text.nhdr"), NrrdHeader("encoding: ascii\ndata file: short-text.txt\n"));
  Spit(at("short-text.txt"), "1 2 3\n");
  ExpectRefused(at("short-text.nhdr"), "values but the data file");

  // ---- Corrupted NRRD headers (each of these crashes or misleads vtkNrrdReader 9.1).
  const std::vector<std::pair<std::string, std::string>> nrrd = {
    { "NRRD0004\nencoding: aicsi\n\n1 2 3 4 5\n", "unsupported encoding" },
    { "NRRD0004\ntype: short\nencoding: raw\n\n1234", "no sizes field" },
    { NrrdHeader("encoding: raw\ndata file: \n"), "an empty data file field" },
    { NrrdHeader("encoding: raw\ndata file: %s%s%s%n 1 3 1\n"), "pattern of files" },
    { NrrdHeader("encoding: raw\ndata file: LIST\nslice0.raw\n"), "list or a pattern" },
    { NrrdHeader("encoding: raw\nspace origin: \n\n") + samples, "space origin" },
    { "NRRD0004\ntype: short\ndimension: -7\nsizes: 2 2 2\n\n12345678", "dimension \"-7\"" },
    { "NRRD0004\ntype: short\nspacings: 1 1 1\nsizes: 20 18 16\n\n", "with 0 dimensions" },
    { NrrdHeader("encoding: raw\n\n", "20 18 99999") + samples, "(truncated?)" },
    { NrrdHeader("encoding: raw\n\n", "20 18 16 9 9") + samples, "sizes \"20 18 16 9 9\"" },
    { "NRRD0004\ntype: short\ndimension: 2\nsizes: 2 100000\n\n" + samples,
      "not a 2D or 3D image" },
    { NrrdHeader("encoding: raw\nbyte skip: -1\n\n") + samples, "byte skip is not supported" },
    { NrrdHeader("encoding: gzip\n\n") + "xx", "more than the codec can expand" },
    { NrrdHeader("encoding: raw\ndata file: no-such.raw\n"), "does not exist" },
    { NrrdHeader("encoding: raw\ntype: block\n\n") + samples, "unsupported type \"block\"" },
    { NrrdHeader("encoding: raw\n\n", "20 18 2000000000") + samples, "more than the limit" },
    { NrrdHeader(std::string("encoding: raw\n\0\n\n", 17)) + samples, "NUL byte" },
    { NrrdHeader("encoding: ascii\n\n") + "1 2 3 4\n", "ascii samples in the header's own file" },
    { NrrdHeader("encoding: raw\ndata file: x.raw"), "last line has no line end" },
  };
  for (size_t i = 0; i < nrrd.size(); ++i)
  {
    const std::string path = at("bad-" + std::to_string(i) + ".nrrd");
    Spit(path, nrrd[i].first);
    ExpectRefused(path, nrrd[i].second);
  }

  // ---- Corrupted MetaImage headers (MetaIO overflows its 255-byte buffers on long keys and
  // values, formats data file patterns with sprintf, leaks on a missing data file).
  const std::string mha = Slurp(at("raw.mha"));
  const std::string mhaz = Slurp(at("zlib.mha"));
  std::vector<std::pair<std::string, std::string>> meta = {
    { Replace(mha, "DimSize = 20 18 16", "DimSize = 20 18 1600"), "(truncated?)" },
    { Replace(mha, "DimSize = 20 18 16", "DimSize = 20 18"), "needs 3 numbers" },
    { Replace(mha, "DimSize = 20 18 16", "DimSize = 20 -18 16"), "whole numbers from 1" },
    { Replace(mha, "NDims = 3", "NDims = 300"), "NDims \"300\"" },
    { Replace(mha, "ElementType = MET_SHORT", "ElementType = MET_STRING"),
      "unsupported ElementType" },
    { Replace(mha, "ElementDataFile = LOCAL", "ElementDataFile = missing.raw"), "does not exist" },
    { Replace(mha, "ElementDataFile = LOCAL", "ElementDataFile = x%03d.raw 1 3 1"),
      "no lists or patterns" },
    { Replace(mha, "ElementDataFile = LOCAL", "ElementDataFile = LIST 2D"),
      "no lists or patterns" },
    { Replace(mha, "ObjectType = Image", std::string(300, 'K') + " = Image"),
      "is not a field name" },
    { Replace(mha, "ObjectType = Image", "Comment = " + std::string(300, 'c')), "longer than 200" },
    { Replace(mha, "ObjectType = Image", "False\nCompressedData = True\n\x18\xe5"),
      "not \"Key = Value\"" },
    { Replace(mha, "BinaryData = True", "BinaryData = Maybe"), "(True or False)" },
    { "ObjectType = Image\nNDims = 3\nElementType = MET_SHORT\nElementDataFile = LOCAL\n",
      "no NDims or DimSize" },
    { Replace(mhaz, "CompressedDataSize = ", "CompressedDataSize = 9"), "CompressedDataSize 9" },
    { Replace(mhaz, "DimSize = 20 18 16", "DimSize = 2000 1800 16"),
      "more than the codec can expand" },
    { Replace(mha, "NDims = 3", "NDims = 3\nNDims = 3"), "given twice" },
  };
  // The zlib stream itself (MetaIO loops forever on one that asks for a preset dictionary, and
  // believes the header's size whatever the stream inflates to).
  const std::string local = "ElementDataFile = LOCAL\n";
  const size_t stream = mhaz.find(local) + local.size();
  MEDVIS_CHECK_MSG(
    mhaz.find(local) != std::string::npos && stream + 16 < mhaz.size(), "no zlib stream");
  std::string dictionary = mhaz;
  dictionary[stream] = '\x78';
  dictionary[stream + 1] = '\x3f'; // FDICT set, header check still valid
  meta.push_back({ dictionary, "ask for a preset dictionary" });
  std::string flipped = mhaz;
  flipped[stream + (mhaz.size() - stream) / 2] ^= 0x5a;
  meta.push_back({ flipped, "corrupt" });
  meta.push_back({ Replace(mhaz, "DimSize = 20 18 16", "DimSize = 20 18 15"),
    "inflate to more than the 10800 bytes the header promises" });
  meta.push_back({ Replace(mhaz, "DimSize = 20 18 16", "DimSize = 20 18 17"),
    "inflate to 11520 bytes but the header promises 12240 bytes" });
  for (size_t i = 0; i < meta.size(); ++i)
  {
    const std::string path = at("bad-" + std::to_string(i) + ".mha");
    Spit(path, meta[i].first);
    ExpectRefused(path, meta[i].second);
  }
  {
    // A data file path too long for MetaIO's 255-byte buffer.
    const std::string deep = at(std::string(120, 'd'));
    std::filesystem::create_directories(deep + "/" + std::string(120, 'e'));
    const std::string path = deep + "/" + std::string(120, 'e') + "/long.mha";
    Spit(path, mha);
    ExpectRefused(path, "MetaIO cannot hold it");
  }

  // ---- Corrupted .vti files (vtkXMLImageDataReader 9.1 leaks on a piece smaller than the
  // whole extent and allocates what a compression header claims).
  const std::string vtiRaw = Slurp(at("appended-raw.vti"));
  const std::string vtiZ = Slurp(at("appended-zlib.vti"));
  auto appendedStart = [](const std::string& file)
  { return file.find('_', file.find("<AppendedData")) + 1; };
  const std::vector<std::pair<std::string, std::string>> vti = {
    { Replace(vtiRaw, "Extent=\"0 19 0 17 0 15\"", "Extent=\"1 19 0 17 0 15\""),
      "no Piece whose Extent" },
    { Replace(vtiRaw, "WholeExtent=\"0 19", "WholeExtent=\"0 1900"), "no Piece whose Extent" },
    { Replace(vtiRaw, "type=\"Int16\"", "type=\"String\""), "numeric arrays only" },
    { Replace(vtiRaw, "offset=\"0\"", "offset=\"99999999\""), "past the end of the file" },
    { Replace(vtiRaw, "header_type=\"UInt32\"", "header_type=\"UInt16\""),
      "header_type \"UInt16\"" },
    { Replace(vtiRaw, "<Piece", "<Piece Extent=\"0 19 0 17 0 15\"></Piece><Piece"),
      "more than one Piece" },
    { Replace(vtiRaw, "format=\"appended\"", "format=\"appended\" NumberOfComponents=\"100000\""),
      "NumberOfComponents" },
    { Replace(vtiZ, "compressor=\"vtkZLibDataCompressor\"", "compressor=\"vtkNoSuchCompressor\""),
      "unknown compressor" },
    // Field data arrays are allocated with their own NumberOfTuples (7.2 GB here in VTK 9.1).
    { Replace(vtiRaw, "<Piece",
        "<FieldData><DataArray type=\"Float64\" Name=\"f\" NumberOfTuples=\"900000000\" "
        "format=\"ascii\">1 2</DataArray></FieldData><Piece"),
      "FieldData array 0 \"f\": the header promises 900000000 values" },
    { Replace(vtiRaw, "<Piece",
        "<FieldData><DataArray type=\"Float64\" Name=\"f\" format=\"ascii\">1 "
        "2</DataArray></FieldData><Piece"),
      "FieldData array 0 \"f\": NumberOfTuples \"\"" },
  };
  for (size_t i = 0; i < vti.size(); ++i)
  {
    const std::string path = at("bad-" + std::to_string(i) + ".vti");
    Spit(path, vti[i].first);
    ExpectRefused(path, vti[i].second);
  }
  {
    // The byte count of the raw appended array, then the block table of the zlib one.
    std::string sized = vtiRaw;
    sized[appendedStart(sized) + 3] = '\x7f';
    Spit(at("bad-size.vti"), sized);
    ExpectRefused(at("bad-size.vti"), "(truncated?)");
    std::string blocks = vtiZ;
    blocks[appendedStart(blocks) + 3] = '\x40'; // 2^30 blocks
    Spit(at("bad-blocks.vti"), blocks);
    ExpectRefused(at("bad-blocks.vti"), "compressed blocks cannot fit");
    std::string blockSize = vtiZ;
    blockSize[appendedStart(blockSize) + 7] = '\x40';
    Spit(at("bad-blocksize.vti"), blockSize);
    ExpectRefused(at("bad-blocksize.vti"), "block size");
  }

  // ---- NIfTI (.nii, .nii.gz): the samples back, the geometry from the qform/sform (RAS)
  // converted to our LPS world, each corruption refused.
  {
    // The phantom's LPS box written as NIfTI does: RAS = flip * LPS (flip = diag(-1, -1, 1), a
    // half turn about z), slices reversed in the file (qfac -1) and both forms given.
    double o[3];
    phantom->GetOrigin(o);
    vtkNew<vtkImageData> atZero;
    atZero->ShallowCopy(phantom);
    atZero->SetOrigin(0.0, 0.0, 0.0);
    vtkNew<vtkMatrix4x4> toRAS;
    toRAS->SetElement(0, 0, -1.0);
    toRAS->SetElement(1, 1, -1.0);
    toRAS->SetElement(0, 3, -o[0]);
    toRAS->SetElement(1, 3, -o[1]);
    toRAS->SetElement(2, 3, o[2]);
    auto expectGeometry =
      [&](const std::string& path, std::function<double(int, int, int, int)> corner)
    {
      const Read r = ReadFile(path);
      if (r.Image->GetNumberOfPoints() == 0)
      {
        MEDVIS_CHECK_MSG(false, path << ": not read: " << r.Error);
        return;
      }
      int dims[3];
      r.Image->GetDimensions(dims);
      double worst = 0.0;
      for (int k : { 0, dims[2] - 1 })
        for (int j : { 0, dims[1] - 1 })
          for (int i : { 0, dims[0] - 1 })
          {
            double p[3];
            r.Image->TransformIndexToPhysicalPoint(i, j, k, p);
            for (int a = 0; a < 3; ++a)
            {
              worst = std::max(worst, std::abs(p[a] - corner(i, j, k, a)));
            }
          }
      MEDVIS_CHECK_MSG(worst < 1e-4, path << ": a corner lies " << worst << " mm off in LPS");
    };
    static double so[3], ss[3];
    phantom->GetOrigin(so);
    phantom->GetSpacing(ss);
    auto phantomCorner = [](int i, int j, int k, int a)
    {
      const int ijk[3] = { i, j, k };
      return so[a] + ijk[a] * ss[a];
    };
    for (const char* name : { "phantom.nii", "phantom.nii.gz" })
    {
      vtkNew<vtkNIFTIImageWriter> w;
      w->SetInputData(atZero);
      w->SetFileName(at(name).c_str());
      w->SetQFac(-1.0);
      w->SetQFormMatrix(toRAS);
      w->SetSFormMatrix(toRAS);
      w->Write();
      MEDVIS_CHECK_MSG(w->GetErrorCode() == 0, "writing " << name);
      ExpectSame(at(name), phantom);
      expectGeometry(at(name), phantomCorner);
    }
    {
      // An oblique qform only (30 degrees about x, shifted): index -> LPS follows it.
      vtkNew<vtkMatrix4x4> oblique;
      const double c = std::cos(vtkMath::RadiansFromDegrees(30.0));
      const double s = std::sin(vtkMath::RadiansFromDegrees(30.0));
      oblique->SetElement(1, 1, c);
      oblique->SetElement(1, 2, -s);
      oblique->SetElement(2, 1, s);
      oblique->SetElement(2, 2, c);
      oblique->SetElement(0, 3, 10.0);
      oblique->SetElement(1, 3, -20.0);
      oblique->SetElement(2, 3, 30.0);
      vtkNew<vtkNIFTIImageWriter> w;
      w->SetInputData(atZero);
      w->SetFileName(at("oblique.nii").c_str());
      w->SetQFormMatrix(oblique);
      w->Write();
      auto obliqueCorner = [](int i, int j, int k, int a)
      {
        const double x = i * ss[0], y = j * ss[1], z = k * ss[2];
        const double cc = std::cos(vtkMath::RadiansFromDegrees(30.0));
        const double sn = std::sin(vtkMath::RadiansFromDegrees(30.0));
        const double ras[3] = { x + 10.0, cc * y - sn * z - 20.0, sn * y + cc * z + 30.0 };
        return a < 2 ? -ras[a] : ras[a];
      };
      ExpectSame(at("oblique.nii"), phantom);
      expectGeometry(at("oblique.nii"), obliqueCorner);
    }
    {
      // Both forms, different: the sform wins (sform_code > 0), as the class doc says.
      vtkNew<vtkMatrix4x4> shifted;
      shifted->DeepCopy(toRAS);
      shifted->SetElement(2, 3, o[2] + 50.0);
      vtkNew<vtkNIFTIImageWriter> w;
      w->SetInputData(atZero);
      w->SetFileName(at("both-forms.nii").c_str());
      w->SetQFormMatrix(shifted);
      w->SetSFormMatrix(toRAS);
      w->Write();
      expectGeometry(at("both-forms.nii"), phantomCorner);
    }
    {
      // scl_slope / scl_inter are applied (float output).
      vtkNew<vtkNIFTIImageWriter> w;
      w->SetInputData(atZero);
      w->SetFileName(at("scaled.nii").c_str());
      w->SetRescaleSlope(2.0);
      w->SetRescaleIntercept(-5.0);
      w->Write();
      const Read r = ReadFile(at("scaled.nii"));
      vtkDataArray* got = r.Image->GetPointData()->GetScalars();
      vtkDataArray* want = phantom->GetPointData()->GetScalars();
      MEDVIS_CHECK_MSG(got && got->GetDataType() == VTK_FLOAT &&
          got->GetNumberOfTuples() == want->GetNumberOfTuples(),
        "scaled.nii: float values expected");
      if (got && got->GetNumberOfTuples() == want->GetNumberOfTuples())
      {
        vtkIdType differ = 0;
        for (vtkIdType i = 0; i < want->GetNumberOfTuples(); ++i)
        {
          differ += got->GetTuple1(i) != 2.0 * want->GetTuple1(i) - 5.0 ? 1 : 0;
        }
        MEDVIS_CHECK_MSG(differ == 0, "scaled.nii: " << differ << " values not 2 v - 5");
      }
    }
    const std::string nii = Slurp(at("phantom.nii"));
    const std::string niiz = Slurp(at("phantom.nii.gz"));
    auto patched = [&](size_t offset, const std::string& bytes)
    {
      std::string b = nii;
      b.replace(offset, bytes.size(), bytes);
      return b;
    };
    const std::vector<std::pair<std::string, std::string>> bad = {
      { nii.substr(0, nii.size() * 2 / 3), "the file after vox_offset holds" },
      { nii.substr(0, 200), "fewer than the 348 bytes" },
      { patched(344, std::string("ni1\0", 4)), "separate .img file" },
      { patched(344, std::string("abc\0", 4)), "no NIfTI-1 magic" },
      { patched(40, std::string("\4\0", 2)).replace(48, 2, std::string("\2\0", 2)),
        "a time series" },
      { patched(70, std::string("\x20\0", 2)), "datatype 32" },
      { patched(0, std::string("\x1c\2\0\0", 4)), "NIfTI-2" },
      { patched(42, std::string("\0\x80", 2)), "dim[1] = -32768" },
    };
    for (size_t i = 0; i < bad.size(); ++i)
    {
      const std::string path = at("bad-" + std::to_string(i) + ".nii");
      Spit(path, bad[i].first);
      ExpectRefused(path, bad[i].second);
    }
    Spit(at("truncated.nii.gz"), niiz.substr(0, niiz.size() / 2));
    ExpectRefused(at("truncated.nii.gz"), "the inflated file after vox_offset holds");
  }

  // ---- Not a volume file at all.
  Spit(at("notes.txt"), "not a volume\n");
  ExpectRefused(at("notes.txt"), "unknown volume format");
  Spit(at("notes.gz"), "not a volume\n");
  ExpectRefused(at("notes.gz"), "unknown volume format");
  ExpectRefused(at("absent.vti"), "not a readable file");
  std::filesystem::create_directories(at("folder.nrrd"));
  ExpectRefused(at("folder.nrrd"), "not a readable file");

  std::cout << medvistest::Checks() << " checks, " << medvistest::Failures() << " failed\n";
  return medvistest::Failures() == 0 ? 0 : 1;
}

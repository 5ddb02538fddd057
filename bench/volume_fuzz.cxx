// libFuzzer target over vtkMedVisVolumeFileReader, the guarded loader medvis-render and
// medvis-viewer open .vti/.mha/.mhd/.nrrd/.nhdr files with. Each input is
//   [format byte] [file]                                     (byte % 5 = 0 .vti, 1 .mha, 2 .nrrd)
//   [format byte] [header length, 4 bytes LE] [header] [data] (3 .nhdr, 4 .mhd: detached data)
// written to files in a private folder (the detached data as "data.raw", the name the seeds'
// headers use) and read. A crash, hang, leak or sanitizer report is a bug; errors are the
// expected answer to garbage and are silenced. The reader's source is compiled into this target
// (bench/CMakeLists.txt) so that libFuzzer sees coverage in the guards and ASan/UBSan check them;
// VTK's readers behind them are not instrumented, but their crashes and leaks still show.
// Seeds: Testing/Fuzz/make_fuzz_corpus.py; ctest: MedVis.Fuzz.Volume (docs/TESTING.md).
#include "fuzz_scratch.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkMedVisVolumeFileReader.h"
#include "vtkNew.h"
#include "vtkObject.h"
#include "vtkObjectFactory.h"
#include "vtkOutputWindow.h"
#include "vtkPointData.h"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <sys/stat.h>
#include <unistd.h>

namespace
{
class Silence : public vtkCommand
{
public:
  static Silence* New() { return new Silence; }
  void Execute(vtkObject*, unsigned long, void*) override {}
};

// VTK's messages go nowhere, but they are still sent (vtkObject::GlobalWarningDisplayOff() would
// stop them before the observers, and the reader would not see its VTK reader's errors).
class SilentOutput : public vtkOutputWindow
{
public:
  static SilentOutput* New();
  vtkTypeMacro(SilentOutput, vtkOutputWindow);
  void DisplayText(const char*) override {}
};
vtkStandardNewMacro(SilentOutput);

bool WriteFile(const std::string& path, const uint8_t* data, size_t size)
{
  std::remove(path.c_str()); // a new file, not a truncated one
  FILE* f = std::fopen(path.c_str(), "wb");
  if (!f)
  {
    return false;
  }
  const bool ok = std::fwrite(data, 1, size, f) == size;
  return std::fclose(f) == 0 && ok;
}
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  // A private folder (fuzz_scratch.h). It goes away when the process exits normally (not after
  // a crash: the input is then in libFuzzer's artifact anyway).
  static const std::string dir = []
  {
    std::string d = medvis_fuzz::ScratchPath("medvis-volume-fuzz");
    mkdir(d.c_str(), 0700);
    return d;
  }();
  static const struct Cleanup
  {
    ~Cleanup()
    {
      for (const char* name :
        { "/in.vti", "/in.mha", "/in.nrrd", "/in.nhdr", "/in.mhd", "/data.raw" })
      {
        std::remove((dir + name).c_str());
      }
      rmdir(dir.c_str());
    }
  } cleanup;
  if (size < 1)
  {
    return 0;
  }
  static const char* const extensions[5] = { ".vti", ".mha", ".nrrd", ".nhdr", ".mhd" };
  const int format = data[0] % 5;
  ++data;
  --size;
  const std::string path = dir + "/in" + extensions[format];
  const std::string dataPath = dir + "/data.raw";
  std::remove(dataPath.c_str());
  if (format >= 3)
  {
    if (size < 4)
    {
      return 0;
    }
    uint32_t headerLength = 0;
    for (int i = 3; i >= 0; --i)
    {
      headerLength = (headerLength << 8) | data[i];
    }
    data += 4;
    size -= 4;
    if (headerLength > size)
    {
      headerLength = static_cast<uint32_t>(size);
    }
    if (!WriteFile(path, data, headerLength) ||
      !WriteFile(dataPath, data + headerLength, size - headerLength))
    {
      return 0;
    }
  }
  else if (!WriteFile(path, data, size))
  {
    return 0;
  }
  static const bool silenced = []
  {
    vtkNew<SilentOutput> output;
    vtkOutputWindow::SetInstance(output);
    return true;
  }();
  (void)silenced;
  vtkNew<vtkMedVisVolumeFileReader> reader;
  vtkNew<Silence> silence;
  reader->AddObserver(vtkCommand::ErrorEvent, silence);
  reader->AddObserver(vtkCommand::WarningEvent, silence);
  // Bounded like the fuzzer's memory (-rss_limit_mb): a bigger promise must be refused, not
  // allocated.
  reader->SetMaximumBytes(int64_t(8) << 20);
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkImageData* image = reader->GetOutput();
  const bool failed = *reader->GetErrorMessage() != '\0';
  static const bool verbose = std::getenv("MEDVIS_FUZZ_VERBOSE") != nullptr;
  if (verbose)
  {
    // One line per input (for checking what the seeds do): what was read or why not.
    int dims[3];
    image->GetDimensions(dims);
    std::fprintf(stderr, "volume_fuzz: %s %s\n", extensions[format],
      failed ? reader->GetErrorMessage()
             : (std::to_string(dims[0]) + "x" + std::to_string(dims[1]) + "x" +
                 std::to_string(dims[2]) + " read")
                 .c_str());
  }
  if (!failed)
  {
    // Touch every value, so that a short buffer shows up under ASan.
    vtkDataArray* scalars = image->GetPointData()->GetScalars();
    if (!scalars || scalars->GetNumberOfTuples() != image->GetNumberOfPoints())
    {
      std::fprintf(stderr, "volume_fuzz: success without a full scalar array\n");
      __builtin_trap();
    }
    double range[2];
    scalars->GetRange(range, -1);
  }
  else if (image->GetNumberOfPoints() > 0)
  {
    std::fprintf(stderr, "volume_fuzz: an error with a non-empty output\n");
    __builtin_trap();
  }
  return 0;
}

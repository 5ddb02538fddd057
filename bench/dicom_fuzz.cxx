// libFuzzer target over the single-file decode path of vtkMedVisDICOMSeriesReader: each input is
// written to a file and read as a one-file series (header parse, grouping, geometry, pixel decode
// through DCMTK's codecs, rescale). A crash, hang or sanitizer report is a bug; errors and
// warnings are the expected answer to garbage and are silenced. Built only with clang
// (bench/CMakeLists.txt), run by the ctest entry MedVis.Fuzz.DICOM and bench/dicom_fuzz.sh
// (docs/TESTING.md, "Fuzzing"); seeds: Testing/Fuzz/make_fuzz_corpus.py.
#include "vtkCommand.h"
#include "vtkImageData.h"
#include "vtkMedVisDICOMSeriesReader.h"
#include "vtkNew.h"
#include "vtkObject.h"
#include "vtkStringArray.h"

#include "fuzz_scratch.h"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <unistd.h>

namespace
{
class Silence : public vtkCommand
{
public:
  static Silence* New() { return new Silence; }
  void Execute(vtkObject*, unsigned long, void*) override {}
};
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  static const std::string path = medvis_fuzz::ScratchPath("medvis-dicom-fuzz") + ".dcm";
  static const struct Cleanup
  {
    ~Cleanup() { std::remove(path.c_str()); } // at a normal exit
  } cleanup;
  std::remove(path.c_str()); // a new file, not a truncated one
  if (FILE* f = std::fopen(path.c_str(), "wb"))
  {
    std::fwrite(data, 1, size, f);
    std::fclose(f);
  }
  else
  {
    return 0;
  }
  vtkObject::GlobalWarningDisplayOff();
  vtkNew<vtkMedVisDICOMSeriesReader> reader;
  vtkNew<Silence> silence;
  reader->AddObserver(vtkCommand::ErrorEvent, silence);
  reader->AddObserver(vtkCommand::WarningEvent, silence);
  vtkNew<vtkStringArray> names;
  names->InsertNextValue(path);
  reader->SetFileNames(names);
  reader->ParallelDecodeOff(); // one thread: reproducible and sanitizer-friendly
  reader->Update();
  // Touch the output so that a wrong size shows up under ASan.
  vtkImageData* image = reader->GetOutput();
  double range[2] = { 0.0, 0.0 };
  if (image->GetNumberOfPoints() > 0)
  {
    image->GetScalarRange(range);
  }
  static const bool verbose = std::getenv("MEDVIS_FUZZ_VERBOSE") != nullptr;
  if (verbose)
  {
    // One line per input (for checking what the seeds do).
    int dims[3];
    image->GetDimensions(dims);
    std::fprintf(stderr, "dicom_fuzz: %dx%dx%d, values %g..%g\n", dims[0], dims[1], dims[2],
      range[0], range[1]);
  }
  return 0;
}

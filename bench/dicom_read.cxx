// Benchmark (not a test): reads one DICOM series three ways and prints one CSV line per way:
//   ours  - vtkMedVisDICOMSeriesReader (sorts, rescales to HU, parallel decode)
//   vtk   - VTK's vtkDICOMImageReader (uncompressed only, no rescale to HU by default)
//   dcmtk - DCMTK alone: loadFile + chooseRepresentation + memcpy of each file into one buffer,
//           in directory order, no sorting or rescaling: the floor a DCMTK reader can reach.
// Usage: dicom_read <method> <folder> <runs>. Each method runs in its own process (the script
// starts one per method) so that peak memory (VmHWM) belongs to that method alone.
// Output: method,runs,median_s,min_s,peak_extra_mib,output_mib
#include "vtkDICOMImageReader.h"
#include "vtkImageData.h"
#include "vtkMedVisDICOMSeriesReader.h"
#include "vtkNew.h"

#include "dcmtk/config/osconfig.h"
#include "dcmtk/dcmdata/dcdatset.h"
#include "dcmtk/dcmdata/dcdeftag.h"
#include "dcmtk/dcmdata/dcfilefo.h"

#include <algorithm>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

namespace
{
// Resident-set figures of this process in KiB (Linux /proc/self/status).
long StatusKiB(const char* key)
{
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line))
  {
    if (line.rfind(key, 0) == 0)
    {
      return std::stol(line.substr(std::strlen(key)));
    }
  }
  return -1;
}

double ReadOurs(const std::string& dir)
{
  vtkNew<vtkMedVisDICOMSeriesReader> reader;
  reader->SetDirectoryName(dir.c_str());
  reader->Update();
  return reader->GetOutput()->GetActualMemorySize() / 1024.0;
}

double ReadVTK(const std::string& dir)
{
  vtkNew<vtkDICOMImageReader> reader;
  reader->SetDirectoryName(dir.c_str());
  reader->Update();
  return reader->GetOutput()->GetActualMemorySize() / 1024.0;
}

double ReadDCMTK(const std::string& dir)
{
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(dir))
  {
    if (e.path().extension() == ".dcm")
    {
      files.push_back(e.path().string());
    }
  }
  std::sort(files.begin(), files.end());
  std::vector<Uint16> volume;
  size_t offset = 0;
  for (const std::string& f : files)
  {
    DcmFileFormat file;
    if (file.loadFile(f.c_str()).bad())
    {
      continue;
    }
    DcmDataset* ds = file.getDataset();
    ds->chooseRepresentation(EXS_LittleEndianExplicit, nullptr);
    const Uint16* pixels = nullptr;
    unsigned long count = 0;
    if (ds->findAndGetUint16Array(DCM_PixelData, pixels, &count).bad())
    {
      continue;
    }
    if (volume.empty())
    {
      volume.resize(count * files.size());
    }
    std::memcpy(
      volume.data() + offset, pixels, std::min<size_t>(count, volume.size() - offset) * 2);
    offset += count;
  }
  return volume.size() * 2 / (1024.0 * 1024.0);
}
}

int main(int argc, char* argv[])
{
  if (argc < 4)
  {
    std::cerr << "usage: dicom_read ours|vtk|dcmtk <folder> <runs>\n";
    return 2;
  }
  const std::string method = argv[1], dir = argv[2];
  const int runs = std::max(1, std::atoi(argv[3]));
  double (*read)(const std::string&) = method == "ours" ? ReadOurs
    : method == "vtk"                                   ? ReadVTK
    : method == "dcmtk"                                 ? ReadDCMTK
                                                        : nullptr;
  if (!read)
  {
    std::cerr << "unknown method " << method << "\n";
    return 2;
  }
  const long before = StatusKiB("VmRSS:");
  std::vector<double> times;
  double outputMiB = 0;
  for (int r = 0; r < runs; ++r)
  {
    const auto t0 = std::chrono::steady_clock::now();
    outputMiB = read(dir);
    times.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  const long peak = StatusKiB("VmHWM:");
  std::vector<double> sorted = times;
  std::sort(sorted.begin(), sorted.end());
  const double median = sorted[sorted.size() / 2];
  // Extra peak = peak resident memory above the start, minus the output volume itself.
  const double peakMiB = (peak - before) / 1024.0;
  std::cout << method << "," << runs << "," << median << "," << sorted.front() << ","
            << (peakMiB - outputMiB) << "," << outputMiB << "\n";
  return 0;
}

// medvis-render: renders a volume (a DICOM folder, a .vti/.mha/.mhd/.nrrd/.nhdr/.nii/.nii.gz file,
// or the built-in head phantom) with vtkMedVisRaycastMapper and a preset into a PNG, offscreen, and
// optionally times a rotating camera. Run `medvis-render --help` for the options and the exit
// codes; docs/PRESETS.md describes the presets.
#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkMedVisDICOMSeriesReader.h"
#include "vtkMedVisHeadPhantomSource.h"
#if __has_include("vtkMedVisHeadlessFactory.h") // MedVis::RenderingEGL: VTK < 9.4 only
#include "vtkMedVisHeadlessFactory.h"
#endif
#include "vtkMatrix3x3.h"
#include "vtkMedVisLabelPalette.h"
#include "vtkMedVisPresetLibrary.h"
#include "vtkMedVisRaycastMapper.h"
#include "vtkMedVisShrinkStackFilter.h"
#include "vtkMedVisVolumeFileReader.h"
#include "vtkNew.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPNGWriter.h"
#include "vtkPlane.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkTextureObject.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtkWindowToImageFilter.h"
#include "vtksys/SystemTools.hxx"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <numeric>
#include <string>
#include <vector>

#include <sys/stat.h> // fchmod, umask
#include <unistd.h>   // isatty, access, mkstemp, close

namespace
{
// Distinct exit codes, so that scripts (and the tests) can tell the failures apart.
enum ExitCode
{
  ExitOK = 0,
  ExitRenderFailed = 1,  // no display, OpenGL or mapper error
  ExitUsage = 2,         // unknown option, missing value, extra argument
  ExitBadValue = 3,      // a value that does not parse or is out of range
  ExitMissingPath = 4,   // the input path does not exist
  ExitNoVolume = 5,      // no DICOM series in the folder, unreadable or unsupported file
  ExitUnknownPreset = 6, // unknown preset name, or the presets could not be loaded
  ExitUnwritable = 7     // the output file cannot be written
};

const char* const UsageText =
  "usage: medvis-render [INPUT] [options]\n"
  "\n"
  "INPUT: a DICOM folder, a .vti/.mha/.mhd/.nrrd/.nhdr/.nii/.nii.gz file, or nothing for the\n"
  "built-in CT head phantom (vtkMedVisHeadPhantomSource, Hounsfield units). NIfTI's RAS frame\n"
  "is turned into DICOM's LPS, the world of all inputs. A DICOM series is shown in its\n"
  "true geometry: a gantry tilt is corrected and uneven slice spacing resampled, and one line\n"
  "(\"geometry: ...\") says what was done.\n"
  "\n"
  "  --mode M                composite|mip|minip|average|additive (default: the preset's)\n"
  "  --preset NAME           a preset (--list-presets); default: one for the data's modality\n"
  "                          and the mode\n"
  "  --preset-file FILE      also load the presets of FILE (JSON, docs/PRESETS.md); a\n"
  "                          preset of a built-in name replaces it\n"
  "  --list-presets          list the presets and exit\n"
  "  --window-level W,L      window width and level in data units (HU for CT); default: the\n"
  "                          preset's\n"
  "  --clip px,py,pz,nx,ny,nz  a clip plane through p with normal n (world coordinates, mm);\n"
  "                          repeatable; keeps the normal's side\n"
  "  --cut-away              remove the region bounded by the planes instead\n"
  "  --shade                 shade the volume (gradient lighting, the renderer's headlight;\n"
  "                          composite only: projections ignore it)\n"
  "  --labels FILE           a label map over the volume (.vti/.mha/.mhd/.nrrd/.nhdr/.nii/\n"
  "                          .nii.gz, 8- or 16-bit integers, the volume's box): each label\n"
  "                          1..255 present in colour (a fixed palette), with the preset's\n"
  "                          opacity; label 0 as the preset shows it\n"
  "  --overlay FILE          a second volume fused over the input (a DICOM folder or a\n"
  "                          volume file as INPUT, one component, in the same world frame:\n"
  "                          LPS mm), e.g. a PET over a CT; composite, mip or minip\n"
  "  --overlay-shade         shade the overlay too (its own gradient, the same light)\n"
  "  --overlay-preset NAME   the overlay's preset (default: one for its modality)\n"
  "  --overlay-window W,L    the overlay's window width and level in its data units\n"
  "                          (default: the overlay preset's)\n"
  "  --azimuth DEG           rotate the camera about the view-up axis (default 0: the front)\n"
  "  --elevation DEG         rotate the camera up (default 0)\n"
  "  --zoom F                zoom factor after framing the volume (default 1)\n"
  "  --size WxH              image size in pixels, 16..8192 (default 512x512)\n"
  "  --sample-distance D     ray step in mm (default: the smallest voxel spacing)\n"
  "  --background r,g,b      background colour, each in [0, 1] (default 0,0,0)\n"
  "  --phantom-size N        phantom samples per axis, 16..512 (default 128)\n"
  "  --stack-z N             a testing and benchmark aid: repeat the input N times along z\n"
  "                          (1..64), in memory, e.g. the 512x512x269 CT 8x: 512x512x2152,\n"
  "                          1.1 GB; a volume beyond the GL limit or the memory budget is\n"
  "                          drawn in bricks, and one line (\"bricks: ...\") says how\n"
  "  --shrink-xy F           a testing and benchmark aid: reduce the input in plane (x and y)\n"
  "                          F times (1..16), each voxel the mean of F x F voxels, before\n"
  "                          --stack-z; e.g. --shrink-xy 4 --stack-z 31 turns the CT into\n"
  "                          128x128x8339 (273 MB), 4x beyond a GL limit of 2048 along z\n"
  "  --raw-geometry          show a DICOM series' slices as stored, stacked along their\n"
  "                          normal: no gantry-tilt correction, no resampling of uneven\n"
  "                          spacing (a tilted series then looks sheared)\n"
  "  -o, --output FILE       PNG to write (default medvis-render.png; with --benchmark only\n"
  "                          when given)\n"
  "  --benchmark N           render N frames with the camera rotating and print the\n"
  "                          min/median/mean/max frame time in ms\n"
  "  --quiet                 print only errors (and the benchmark line)\n"
  "  -h, --help              this text\n"
  "\n"
  "Exit codes: 0 done, 1 rendering failed, 2 usage error (unknown option, missing value),\n"
  "3 bad value, 4 input path missing, 5 no volume in the input (no DICOM series, unreadable\n"
  "file), 6 unknown preset, 7 output not writable.\n";

double Now()
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

int Fail(int code, const std::string& message)
{
  std::fprintf(stderr, "medvis-render: error: %s\n", message.c_str());
  if (code == ExitUsage)
  {
    std::fprintf(stderr, "(medvis-render --help lists the options)\n");
  }
  return code;
}

bool ParseDouble(const std::string& text, double& value)
{
  if (text.empty() || std::isspace(static_cast<unsigned char>(text[0])))
  {
    return false;
  }
  char* end = nullptr;
  value = std::strtod(text.c_str(), &end);
  return *end == '\0' && std::isfinite(value);
}

bool ParseInt(const std::string& text, long lo, long hi, int& value)
{
  if (text.empty() || !(std::isdigit(static_cast<unsigned char>(text[0])) || text[0] == '-'))
  {
    return false;
  }
  char* end = nullptr;
  const long v = std::strtol(text.c_str(), &end, 10);
  if (*end != '\0' || v < lo || v > hi)
  {
    return false;
  }
  value = static_cast<int>(v);
  return true;
}

// Exactly `count` comma-separated finite numbers.
bool ParseList(const std::string& text, size_t count, std::vector<double>& values)
{
  values.clear();
  size_t start = 0;
  while (true)
  {
    const size_t comma = text.find(',', start);
    double v;
    if (!ParseDouble(text.substr(start, comma == std::string::npos ? comma : comma - start), v))
    {
      return false;
    }
    values.push_back(v);
    if (comma == std::string::npos)
    {
      break;
    }
    start = comma + 1;
  }
  return values.size() == count;
}

// Collects the errors (and keeps the warnings) an object reports, to print one clear message.
class Messages : public vtkCommand
{
public:
  static Messages* New() { return new Messages; }
  void Execute(vtkObject*, unsigned long event, void* data) override
  {
    std::string text = data ? static_cast<const char*>(data) : "";
    // vtkErrorMacro's text starts with "ERROR: In file, line N\nclass (0x..): ": keep the message.
    const size_t colon = text.find("): ");
    if (colon != std::string::npos)
    {
      text = text.substr(colon + 3);
    }
    while (!text.empty() && (text.back() == '\n' || text.back() == ' '))
    {
      text.pop_back();
    }
    if (event == vtkCommand::ErrorEvent)
    {
      this->Errors.push_back(text);
    }
    else if (this->Suppressed(text))
    {
      return;
    }
    else if (!this->Quiet)
    {
      std::fprintf(stderr, "medvis-render: warning: %s\n", text.c_str());
    }
  }
  void Watch(vtkObject* object)
  {
    object->AddObserver(vtkCommand::ErrorEvent, this);
    object->AddObserver(vtkCommand::WarningEvent, this);
  }
  std::string Joined() const
  {
    std::string all;
    for (const std::string& e : this->Errors)
    {
      all += (all.empty() ? "" : "; ") + e;
    }
    return all;
  }
  bool Suppressed(const std::string& text) const
  {
    return std::any_of(this->Suppress.begin(), this->Suppress.end(),
      [&text](const std::string& part) { return text.find(part) != std::string::npos; });
  }
  std::vector<std::string> Errors;
  // Warnings containing one of these are dropped (another line already says the same).
  std::vector<std::string> Suppress;
  bool Quiet = false;
};

// A progress bar on stderr driven by the reader's ProgressEvent: redrawn in place on a terminal,
// one mark per 5% otherwise (logs stay readable).
class ProgressBar : public vtkCommand
{
public:
  static ProgressBar* New() { return new ProgressBar; }
  void Start(const std::string& what)
  {
    this->What = what;
    this->Tty = isatty(fileno(stderr)) != 0;
    this->Marks = 0;
    this->Started = Now();
    if (!this->Tty)
    {
      std::fprintf(stderr, "loading %s [", what.c_str());
    }
    this->Draw(0.0);
  }
  void Execute(vtkObject*, unsigned long, void* data) override
  {
    this->Draw(data ? *static_cast<double*>(data) : 0.0);
  }
  void Draw(double fraction)
  {
    fraction = std::min(1.0, std::max(0.0, fraction));
    const int width = 30;
    const int filled = static_cast<int>(fraction * width + 0.5);
    if (this->Tty)
    {
      std::string bar(filled, '#');
      bar.resize(width, '.');
      std::fprintf(stderr, "\rloading %s [%s] %3d%%", this->What.c_str(), bar.c_str(),
        static_cast<int>(fraction * 100 + 0.5));
    }
    else
    {
      const int marks = static_cast<int>(fraction * 20);
      for (; this->Marks < marks; ++this->Marks)
      {
        std::fputc('#', stderr);
      }
    }
    std::fflush(stderr);
  }
  void Finish(bool ok)
  {
    if (ok)
    {
      this->Draw(1.0);
    }
    if (this->Tty)
    {
      std::fprintf(stderr, ok ? " %.1f s\n" : " failed\n", Now() - this->Started);
    }
    else
    {
      std::fprintf(stderr, ok ? "] %.1f s\n" : "] failed\n", Now() - this->Started);
    }
  }
  std::string What;
  bool Tty = false;
  int Marks = 0;
  double Started = 0.0;
};

// Writes the window's image to a temporary file in the target's folder and renames it into
// place, so that the target is never a half-written PNG (rename is atomic in one file system).
bool WritePNG(vtkRenderWindow* window, const std::string& path, std::string& why)
{
  std::string dir = vtksys::SystemTools::GetFilenamePath(path);
  if (dir.empty())
  {
    dir = ".";
  }
  std::string pattern = dir + "/.medvis-render-XXXXXX";
  std::vector<char> name(pattern.begin(), pattern.end());
  name.push_back('\0');
  const int fd = mkstemp(name.data());
  if (fd < 0)
  {
    why = "cannot create a temporary file in " + dir + ": " + std::strerror(errno);
    return false;
  }
  // mkstemp creates the file 0600; the PNG gets the permissions a plain create would give.
  const mode_t mask = umask(0);
  umask(mask);
  fchmod(fd, 0666 & ~mask);
  close(fd);
  const std::string partial(name.data());
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->ShouldRerenderOff();
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(partial.c_str());
  writer->SetInputConnection(grab->GetOutputPort());
  writer->Write();
  if (writer->GetErrorCode() != 0)
  {
    std::remove(partial.c_str());
    why = "writing " + partial + " failed (disk full?)";
    return false;
  }
  if (std::rename(partial.c_str(), path.c_str()) != 0)
  {
    why = "cannot rename " + partial + " to " + path + ": " + std::strerror(errno);
    std::remove(partial.c_str());
    return false;
  }
  return true;
}

// Whether `path` can be created or replaced: checked before the (possibly long) load.
bool CheckWritable(const std::string& path, std::string& why)
{
  if (vtksys::SystemTools::FileIsDirectory(path))
  {
    why = path + " is a folder";
    return false;
  }
  std::string dir = vtksys::SystemTools::GetFilenamePath(path);
  if (dir.empty())
  {
    dir = ".";
  }
  if (!vtksys::SystemTools::FileIsDirectory(dir))
  {
    why = "the folder " + dir + " does not exist";
    return false;
  }
  if (access(dir.c_str(), W_OK | X_OK) != 0)
  {
    why = "the folder " + dir + " is not writable";
    return false;
  }
  if (vtksys::SystemTools::FileExists(path) && access(path.c_str(), W_OK) != 0)
  {
    why = path + " exists and is not writable";
    return false;
  }
  return true;
}

struct Options
{
  std::string Input;
  int Mode = -1;
  std::string Preset;
  std::vector<std::string> PresetFiles;
  bool ListPresets = false;
  double Window = 0.0, Level = 0.0;
  std::vector<std::vector<double>> Clips;
  bool CutAway = false;
  bool Shade = false;
  bool OverlayShade = false;
  std::string Labels;
  std::string Overlay;
  std::string OverlayPreset;
  double OverlayWindow = 0.0, OverlayLevel = 0.0;
  double Azimuth = 0.0, Elevation = 0.0, Zoom = 1.0;
  int Width = 512, Height = 512;
  double SampleDistance = 0.0;
  double Background[3] = { 0, 0, 0 };
  int PhantomSize = 128;
  int StackZ = 1;
  int ShrinkXY = 1;
  bool RawGeometry = false;
  std::string Output;
  int Benchmark = 0;
  bool Quiet = false;
};

// Returns -1 when the options are good, else the exit code (after printing why).
int ParseOptions(int argc, char* argv[], Options& o, bool& help)
{
  help = false;
  for (int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    // A value that looks like an option ("--mode --preset X") means the value was forgotten;
    // a single '-' stays allowed for negative numbers ("--azimuth -30").
    auto value = [&](std::string& out) -> bool
    {
      if (i + 1 >= argc || std::strncmp(argv[i + 1], "--", 2) == 0)
      {
        return false;
      }
      out = argv[++i];
      return true;
    };
    std::string v;
    auto needValue = [&]() -> int { return Fail(ExitUsage, "option " + arg + " needs a value"); };
    if (arg == "-h" || arg == "--help")
    {
      help = true;
      return -1;
    }
    else if (arg == "--list-presets")
    {
      o.ListPresets = true;
    }
    else if (arg == "--cut-away")
    {
      o.CutAway = true;
    }
    else if (arg == "--shade")
    {
      o.Shade = true;
    }
    else if (arg == "--overlay-shade")
    {
      o.OverlayShade = true;
    }
    else if (arg == "--quiet")
    {
      o.Quiet = true;
    }
    else if (arg == "--raw-geometry")
    {
      o.RawGeometry = true;
    }
    else if (arg == "--mode")
    {
      if (!value(v))
        return needValue();
      o.Mode = vtkMedVisPresetLibrary::BlendModeFromString(v.c_str());
      if (o.Mode < 0)
        return Fail(
          ExitBadValue, "--mode \"" + v + "\": use composite, mip, minip, average or additive");
    }
    else if (arg == "--preset")
    {
      if (!value(v))
        return needValue();
      o.Preset = v;
    }
    else if (arg == "--preset-file")
    {
      if (!value(v))
        return needValue();
      o.PresetFiles.push_back(v);
    }
    else if (arg == "--labels")
    {
      if (!value(o.Labels))
      {
        return Fail(ExitUsage, "option --labels needs a value");
      }
    }
    else if (arg == "--overlay" || arg == "--overlay-preset")
    {
      if (!value(v))
        return needValue();
      (arg == "--overlay" ? o.Overlay : o.OverlayPreset) = v;
    }
    else if (arg == "--overlay-window")
    {
      std::vector<double> wl;
      if (!value(v))
        return needValue();
      if (!ParseList(v, 2, wl) || !(wl[0] > 0.0))
        return Fail(
          ExitBadValue, "--overlay-window \"" + v + "\": needs W,L with a width W > 0, e.g. 8,4");
      o.OverlayWindow = wl[0];
      o.OverlayLevel = wl[1];
    }
    else if (arg == "--window-level")
    {
      std::vector<double> wl;
      if (!value(v))
        return needValue();
      if (!ParseList(v, 2, wl) || !(wl[0] > 0.0))
        return Fail(
          ExitBadValue, "--window-level \"" + v + "\": needs W,L with a width W > 0, e.g. 400,40");
      o.Window = wl[0];
      o.Level = wl[1];
    }
    else if (arg == "--clip")
    {
      std::vector<double> plane;
      if (!value(v))
        return needValue();
      if (!ParseList(v, 6, plane))
        return Fail(ExitBadValue, "--clip \"" + v + "\": needs px,py,pz,nx,ny,nz (6 numbers)");
      if (std::hypot(plane[3], plane[4], plane[5]) == 0.0)
        return Fail(ExitBadValue, "--clip \"" + v + "\": the normal must not be zero");
      o.Clips.push_back(plane);
    }
    else if (arg == "--azimuth" || arg == "--elevation" || arg == "--zoom" ||
      arg == "--sample-distance")
    {
      double d;
      if (!value(v))
        return needValue();
      if (!ParseDouble(v, d))
        return Fail(ExitBadValue, arg + " \"" + v + "\" is not a number");
      if (arg == "--azimuth")
        o.Azimuth = d;
      else if (arg == "--elevation")
        o.Elevation = d;
      else if (arg == "--zoom")
      {
        if (!(d > 0.0 && d <= 1000.0))
          return Fail(ExitBadValue, "--zoom \"" + v + "\": needs a factor in (0, 1000]");
        o.Zoom = d;
      }
      else
      {
        if (!(d > 0.0 && d <= 1e6))
          return Fail(ExitBadValue, "--sample-distance \"" + v + "\": needs a distance > 0 (mm)");
        o.SampleDistance = d;
      }
    }
    else if (arg == "--size")
    {
      if (!value(v))
        return needValue();
      const size_t x = v.find('x');
      if (x == std::string::npos || !ParseInt(v.substr(0, x), 16, 8192, o.Width) ||
        !ParseInt(v.substr(x + 1), 16, 8192, o.Height))
        return Fail(
          ExitBadValue, "--size \"" + v + "\": needs WxH with 16..8192 pixels each, e.g. 512x512");
    }
    else if (arg == "--background")
    {
      std::vector<double> rgb;
      if (!value(v))
        return needValue();
      if (!ParseList(v, 3, rgb) ||
        std::any_of(rgb.begin(), rgb.end(), [](double c) { return c < 0.0 || c > 1.0; }))
        return Fail(ExitBadValue,
          "--background \"" + v + "\": needs r,g,b with each in [0, 1], e.g. 0.1,0.1,0.2");
      std::copy(rgb.begin(), rgb.end(), o.Background);
    }
    else if (arg == "--phantom-size")
    {
      if (!value(v))
        return needValue();
      if (!ParseInt(v, 16, 512, o.PhantomSize))
        return Fail(ExitBadValue, "--phantom-size \"" + v + "\": needs an integer in 16..512");
    }
    else if (arg == "--stack-z")
    {
      if (!value(v))
        return needValue();
      if (!ParseInt(v, 1, 64, o.StackZ))
        return Fail(ExitBadValue, "--stack-z \"" + v + "\": needs a repeat count in 1..64");
    }
    else if (arg == "--shrink-xy")
    {
      if (!value(v))
        return needValue();
      if (!ParseInt(v, 1, 16, o.ShrinkXY))
        return Fail(ExitBadValue, "--shrink-xy \"" + v + "\": needs a factor in 1..16");
    }
    else if (arg == "-o" || arg == "--output")
    {
      if (!value(v))
        return needValue();
      if (v.empty())
        return Fail(ExitBadValue, "-o needs a file name");
      o.Output = v;
    }
    else if (arg == "--benchmark")
    {
      if (!value(v))
        return needValue();
      if (!ParseInt(v, 1, 100000, o.Benchmark))
        return Fail(ExitBadValue, "--benchmark \"" + v + "\": needs a frame count in 1..100000");
    }
    else if (arg.size() > 1 && arg[0] == '-')
    {
      return Fail(ExitUsage, "unknown option " + arg);
    }
    else if (o.Input.empty())
    {
      o.Input = arg;
    }
    else
    {
      return Fail(ExitUsage, "one input only (got " + o.Input + " and " + arg + ")");
    }
  }
  if (o.Overlay.empty() && (!o.OverlayPreset.empty() || o.OverlayWindow > 0.0 || o.OverlayShade))
  {
    return Fail(
      ExitUsage, "--overlay-preset, --overlay-window and --overlay-shade need --overlay FILE");
  }
  return -1;
}

// `image` reduced `shrink` times in plane (--shrink-xy: each voxel the mean of a block) and then
// repeated `copies` times along z (--stack-z: issue 16's real-scale volumes built in memory), by
// vtkMedVisShrinkStackFilter. Null when the memory cannot be had.
vtkSmartPointer<vtkImageData> ShrinkStack(vtkImageData* image, int shrink, int copies)
{
  vtkNew<vtkMedVisShrinkStackFilter> filter;
  filter->SetInputData(image);
  filter->SetShrinkFactor(shrink);
  filter->SetCopies(copies);
  filter->Update();
  vtkSmartPointer<vtkImageData> out = filter->GetOutput();
  return out->GetNumberOfPoints() > 0 ? out : nullptr;
}

// The modality of data without DICOM tags: CT when it holds Hounsfield-like air values.
std::string GuessModality(vtkImageData* image)
{
  double range[2];
  image->GetPointData()->GetScalars()->GetRange(range);
  return range[0] <= -500.0 ? "CT" : "MR";
}

void ListPresets(vtkMedVisPresetLibrary* presets)
{
  const char* dir = presets->GetBuiltInPresetDirectory();
  std::printf("%d presets from %s\n", presets->GetNumberOfPresets(), dir ? dir : "(none)");
  std::printf(
    "%-20s %-5s %-10s %8s %8s  %s\n", "name", "mod.", "blend", "width", "level", "description");
  for (int i = 0; i < presets->GetNumberOfPresets(); ++i)
  {
    const char* name = presets->GetPresetName(i);
    double w = 0, l = 0;
    presets->GetPresetWindowLevel(name, w, l);
    std::printf("%-20s %-5s %-10s %8g %8g  %s\n", name, presets->GetPresetModality(i),
      vtkMedVisPresetLibrary::BlendModeToString(presets->GetPresetBlendMode(name)), w, l,
      presets->GetPresetDescription(i));
  }
}
}

int main(int argc, char* argv[])
{
  Options opt;
  bool help = false;
  const int parsed = ParseOptions(argc, argv, opt, help);
  if (parsed >= 0)
  {
    return parsed;
  }
  if (help)
  {
    std::fputs(UsageText, stdout);
    return ExitOK;
  }
  auto info = [&](const char* format, auto... args)
  {
    if (!opt.Quiet)
    {
      std::printf(format, args...);
      std::fflush(stdout);
    }
  };

  vtkNew<Messages> presetMessages;
  presetMessages->Quiet = opt.Quiet;
  vtkNew<vtkMedVisPresetLibrary> presets;
  presetMessages->Watch(presets);
  if (!presets->LoadBuiltInPresets() || presets->GetNumberOfPresets() == 0)
  {
    return Fail(ExitUnknownPreset, "cannot load the built-in presets: " + presetMessages->Joined());
  }
  for (const std::string& file : opt.PresetFiles)
  {
    presetMessages->Errors.clear();
    if (!presets->LoadFile(file.c_str()))
    {
      return Fail(
        ExitUnknownPreset, "cannot load presets from " + file + ": " + presetMessages->Joined());
    }
  }
  if (opt.ListPresets)
  {
    ListPresets(presets);
    return ExitOK;
  }
  if (!opt.Preset.empty() && presets->FindPreset(opt.Preset.c_str()) < 0)
  {
    std::string names;
    for (int i = 0; i < presets->GetNumberOfPresets(); ++i)
    {
      names += std::string(i ? ", " : "") + presets->GetPresetName(i);
    }
    return Fail(ExitUnknownPreset, "unknown preset \"" + opt.Preset + "\"; known: " + names);
  }

  const bool writeImage = !opt.Output.empty() || opt.Benchmark == 0;
  if (opt.Output.empty())
  {
    opt.Output = "medvis-render.png";
  }
  std::string why;
  if (writeImage && !CheckWritable(opt.Output, why))
  {
    return Fail(ExitUnwritable, "cannot write " + opt.Output + ": " + why);
  }

  // ---- Input.
  vtkSmartPointer<vtkImageData> image;
  std::string modality = "CT";
  std::string what;
  std::string geometry; // what the DICOM reader corrected (or, raw, would have corrected)
  vtkNew<Messages> readMessages;
  readMessages->Quiet = opt.Quiet;
  vtkNew<ProgressBar> progress;
  if (opt.Input.empty())
  {
    vtkNew<vtkMedVisHeadPhantomSource> phantom;
    phantom->SetDimensions(opt.PhantomSize, opt.PhantomSize, opt.PhantomSize);
    readMessages->Watch(phantom);
    if (!opt.Quiet)
    {
      phantom->AddObserver(vtkCommand::ProgressEvent, progress);
      progress->Start("the head phantom");
    }
    phantom->Update();
    image = phantom->GetOutput();
    what = "head phantom " + std::to_string(opt.PhantomSize) + "^3";
  }
  else
  {
    if (!vtksys::SystemTools::FileExists(opt.Input))
    {
      return Fail(ExitMissingPath, opt.Input + " does not exist");
    }
    vtkSmartPointer<vtkAlgorithm> reader;
    vtkMedVisDICOMSeriesReader* dicom = nullptr;
    vtkMedVisVolumeFileReader* volumeFile = nullptr;
    const std::string name = vtksys::SystemTools::GetFilenameName(opt.Input);
    if (vtksys::SystemTools::FileIsDirectory(opt.Input))
    {
      auto r = vtkSmartPointer<vtkMedVisDICOMSeriesReader>::New();
      r->SetDirectoryName(opt.Input.c_str());
      // True geometry by default: a sheared (gantry-tilted) stack is shifted into place and
      // uneven gaps are resampled. --raw-geometry keeps the stack as stored; the reader's own
      // warnings about it (which name its C++ switches) give way to the "geometry:" line.
      r->SetCorrectGantryTilt(!opt.RawGeometry);
      r->SetResampleToUniformSpacing(!opt.RawGeometry);
      readMessages->Suppress = { "CorrectGantryTiltOn()", "ResampleToUniformSpacingOn()" };
      readMessages->Watch(r);
      r->UpdateInformation();
      if (r->GetNumberOfSeries() == 0 || !readMessages->Errors.empty())
      {
        return Fail(ExitNoVolume,
          "no readable DICOM series in " + opt.Input +
            (readMessages->Errors.empty() ? "" : ": " + readMessages->Joined()));
      }
      dicom = r;
      reader = r;
    }
    else if (vtkMedVisVolumeFileReader::CanReadFileName(opt.Input.c_str()))
    {
      // Headers are checked against the file before VTK's readers see it (a corrupt or
      // truncated file is an error here, never a crash).
      auto r = vtkSmartPointer<vtkMedVisVolumeFileReader>::New();
      r->SetFileName(opt.Input.c_str());
      volumeFile = r;
      reader = r;
    }
    else
    {
      return Fail(ExitNoVolume,
        opt.Input + ": not a DICOM folder nor a .vti/.mha/.mhd/.nrrd/.nhdr/.nii/.nii.gz file");
    }
    if (!dicom)
    {
      readMessages->Watch(reader);
    }
    if (!opt.Quiet)
    {
      reader->AddObserver(vtkCommand::ProgressEvent, progress);
      progress->Start(name);
    }
    reader->Update();
    image = vtkImageData::SafeDownCast(reader->GetOutputDataObject(0));
    const bool ok = readMessages->Errors.empty() && image && image->GetPointData()->GetScalars() &&
      image->GetNumberOfPoints() > 1;
    if (!opt.Quiet)
    {
      progress->Finish(ok);
    }
    if (!ok && volumeFile && *volumeFile->GetErrorMessage())
    {
      // "<file>: <why>", the first problem the header check or VTK's reader found.
      return Fail(
        ExitNoVolume, std::string("could not read a volume from ") + volumeFile->GetErrorMessage());
    }
    if (!ok)
    {
      return Fail(ExitNoVolume,
        "could not read a volume from " + opt.Input +
          (readMessages->Errors.empty() ? "" : ": " + readMessages->Joined()));
    }
    if (dicom)
    {
      geometry = dicom->GetGeometrySummary() ? dicom->GetGeometrySummary() : "";
      modality = dicom->GetModality() && *dicom->GetModality() ? dicom->GetModality() : "";
      if (modality != "CT" && modality != "MR")
      {
        modality = GuessModality(image);
      }
    }
    else
    {
      modality = GuessModality(image);
    }
    what = name;
  }
  if (opt.Input.empty() && !opt.Quiet)
  {
    progress->Finish(true);
  }
  if (image->GetNumberOfScalarComponents() != 1)
  {
    return Fail(ExitNoVolume,
      opt.Input + " has " + std::to_string(image->GetNumberOfScalarComponents()) +
        " components per voxel; medvis-render renders single-component volumes");
  }
  if (opt.ShrinkXY > 1 || opt.StackZ > 1)
  {
    vtkSmartPointer<vtkImageData> reduced = ShrinkStack(image, opt.ShrinkXY, opt.StackZ);
    if (!reduced)
    {
      return Fail(ExitRenderFailed,
        "--shrink-xy " + std::to_string(opt.ShrinkXY) + " --stack-z " + std::to_string(opt.StackZ) +
          ": not enough memory for the volume");
    }
    image = reduced;
    if (opt.ShrinkXY > 1)
    {
      what += " shrunk " + std::to_string(opt.ShrinkXY) + "x in plane (--shrink-xy)";
    }
    if (opt.StackZ > 1)
    {
      what += std::string(opt.ShrinkXY > 1 ? "," : "") + " stacked " + std::to_string(opt.StackZ) +
        "x along z (--stack-z)";
    }
  }
  int dims[3];
  image->GetDimensions(dims);
  double range[2];
  image->GetPointData()->GetScalars()->GetRange(range);
  info("input: %s, %dx%dx%d %s, values %g..%g, modality %s\n", what.c_str(), dims[0], dims[1],
    dims[2], image->GetScalarTypeAsString(), range[0], range[1], modality.c_str());
  if (!geometry.empty())
  {
    info("geometry: %s%s\n", opt.RawGeometry ? "raw slice stack (--raw-geometry): " : "",
      geometry.c_str());
  }

  // ---- Preset and mapper.
  const int blendForDefault = opt.Mode >= 0 ? opt.Mode : vtkVolumeMapper::COMPOSITE_BLEND;
  std::string presetName = opt.Preset;
  if (presetName.empty())
  {
    const char* name = presets->GetDefaultPresetName(modality.c_str(), blendForDefault);
    if (!name)
    {
      return Fail(ExitUnknownPreset, "no preset for modality " + modality + "; name one");
    }
    presetName = name;
  }
  presetName = presets->GetPresetName(presets->FindPreset(presetName.c_str()));

  vtkNew<vtkMedVisRaycastMapper> mapper;
  vtkNew<Messages> renderMessages;
  renderMessages->Quiet = opt.Quiet;
  renderMessages->Watch(mapper);
  mapper->SetInputData(image);
  vtkNew<vtkVolumeProperty> property;
  if (!presets->Apply(presetName.c_str(), property, mapper, opt.Window, opt.Level))
  {
    return Fail(
      ExitUnknownPreset, "cannot apply preset " + presetName + ": " + presetMessages->Joined());
  }
  if (opt.Mode >= 0)
  {
    mapper->SetBlendMode(opt.Mode);
  }
  if (opt.SampleDistance > 0.0)
  {
    mapper->AutoAdjustSampleDistancesOff();
    mapper->LockSampleDistanceToInputSpacingOff();
    mapper->SetSampleDistance(opt.SampleDistance);
  }
  for (const auto& c : opt.Clips)
  {
    vtkNew<vtkPlane> plane;
    plane->SetOrigin(c[0], c[1], c[2]);
    plane->SetNormal(c[3], c[4], c[5]);
    mapper->AddClippingPlane(plane);
  }
  if (opt.CutAway)
  {
    mapper->SetClippingModeToCutAway();
  }
  property->SetShade(opt.Shade ? 1 : 0); // (with an overlay too: vtkMedVisOverlays.h)
  vtkSmartPointer<vtkImageData> labels;
  if (!opt.Labels.empty())
  {
    // A label map over the volume: read with the same header checks as a volume; the mapper
    // checks its type and geometry (an error at the first render otherwise).
    if (!vtksys::SystemTools::FileExists(opt.Labels))
    {
      return Fail(ExitMissingPath, opt.Labels + " does not exist");
    }
    if (!vtkMedVisVolumeFileReader::CanReadFileName(opt.Labels.c_str()))
    {
      return Fail(
        ExitNoVolume, opt.Labels + ": not a .vti/.mha/.mhd/.nrrd/.nhdr/.nii/.nii.gz file");
    }
    vtkNew<vtkMedVisVolumeFileReader> labelReader;
    labelReader->SetFileName(opt.Labels.c_str());
    readMessages->Watch(labelReader);
    labelReader->Update();
    labels = labelReader->GetOutput();
    vtkDataArray* values = labels ? labels->GetPointData()->GetScalars() : nullptr;
    if (!readMessages->Errors.empty() || !values)
    {
      return Fail(ExitNoVolume,
        std::string("could not read a label map from ") +
          (*labelReader->GetErrorMessage() ? labelReader->GetErrorMessage() : opt.Labels.c_str()));
    }
    // Every label 1..255 present gets its palette colour (vtkMedVisLabelPalette, shared with
    // medvis-viewer and the examples); the opacity stays the preset's.
    double range[2];
    mapper->GetEffectiveWindow(property, range);
    vtkNew<vtkIntArray> present;
    const int count =
      vtkMedVisLabelPalette::SetColors(property, values, range[0], range[1], present);
    std::string list;
    for (vtkIdType i = 0; i < present->GetNumberOfValues(); ++i)
    {
      list += (i ? ", " : "") + std::to_string(present->GetValue(i));
    }
    mapper->SetMaskInput(labels);
    mapper->SetMaskTypeToLabelMap();
    info("labels: %s, %d labels (%s)\n", vtksys::SystemTools::GetFilenameName(opt.Labels).c_str(),
      count, list.c_str());
  }
  double window[2];
  mapper->GetWindow(window);
  info("preset: %s, %s, window %g..%g (W %g, L %g)\n", presetName.c_str(),
    vtkMedVisPresetLibrary::BlendModeToString(mapper->GetBlendMode()), window[0], window[1],
    window[1] - window[0], 0.5 * (window[0] + window[1]));
  vtkSmartPointer<vtkImageData> overlay;
  vtkNew<vtkVolumeProperty> overlayProperty;
  if (!opt.Overlay.empty())
  {
    // A second volume over the input (vtkMedVisRaycastMapper's overlay, input 1), in the same
    // world frame: no registration matrix. Read as INPUT is (DICOM folder or volume file).
    if (!vtksys::SystemTools::FileExists(opt.Overlay))
    {
      return Fail(ExitMissingPath, opt.Overlay + " does not exist");
    }
    vtkSmartPointer<vtkAlgorithm> overlayReader;
    std::string overlayModality;
    vtkMedVisVolumeFileReader* overlayFile = nullptr;
    if (vtksys::SystemTools::FileIsDirectory(opt.Overlay))
    {
      auto r = vtkSmartPointer<vtkMedVisDICOMSeriesReader>::New();
      r->SetDirectoryName(opt.Overlay.c_str());
      readMessages->Watch(r);
      r->UpdateInformation();
      if (r->GetNumberOfSeries() == 0 || !readMessages->Errors.empty())
      {
        return Fail(ExitNoVolume, "no readable DICOM series in " + opt.Overlay);
      }
      overlayReader = r;
      r->Update();
      overlayModality = r->GetModality() ? r->GetModality() : "";
    }
    else if (vtkMedVisVolumeFileReader::CanReadFileName(opt.Overlay.c_str()))
    {
      auto r = vtkSmartPointer<vtkMedVisVolumeFileReader>::New();
      r->SetFileName(opt.Overlay.c_str());
      readMessages->Watch(r);
      r->Update();
      overlayFile = r;
      overlayReader = r;
    }
    else
    {
      return Fail(ExitNoVolume,
        opt.Overlay + ": not a DICOM folder nor a .vti/.mha/.mhd/.nrrd/.nhdr/.nii/.nii.gz file");
    }
    overlay = vtkImageData::SafeDownCast(overlayReader->GetOutputDataObject(0));
    if (!readMessages->Errors.empty() || !overlay || !overlay->GetPointData()->GetScalars())
    {
      return Fail(ExitNoVolume,
        "could not read an overlay from " +
          (overlayFile && *overlayFile->GetErrorMessage()
              ? std::string(overlayFile->GetErrorMessage())
              : opt.Overlay));
    }
    if (overlayModality != "CT" && overlayModality != "MR")
    {
      overlayModality = GuessModality(overlay);
    }
    std::string overlayPreset = opt.OverlayPreset;
    if (overlayPreset.empty())
    {
      const char* name = presets->GetDefaultPresetName(overlayModality.c_str(), blendForDefault);
      overlayPreset = name ? name : "";
    }
    if (presets->FindPreset(overlayPreset.c_str()) < 0)
    {
      return Fail(ExitUnknownPreset, "unknown overlay preset \"" + overlayPreset + "\"");
    }
    overlayPreset = presets->GetPresetName(presets->FindPreset(overlayPreset.c_str()));
    // The preset's functions into the overlay's property, its window (or --overlay-window)
    // through a mapper of its own, then onto the overlay.
    vtkNew<vtkMedVisRaycastMapper> presetTarget;
    if (!presets->Apply(overlayPreset.c_str(), overlayProperty, presetTarget, opt.OverlayWindow,
          opt.OverlayLevel))
    {
      return Fail(ExitUnknownPreset, "cannot apply overlay preset " + overlayPreset);
    }
    overlayProperty->SetShade(opt.OverlayShade ? 1 : 0); // its own gradient, the same lights
    double overlayWindow[2];
    presetTarget->GetWindow(overlayWindow);
    mapper->SetOverlayInputData(1, overlay);
    mapper->SetOverlayProperty(1, overlayProperty);
    mapper->SetOverlayWindow(1, overlayWindow[0], overlayWindow[1]);
    int overlayDims[3];
    overlay->GetDimensions(overlayDims);
    info("overlay: %s, %dx%dx%d %s, preset %s, window %g..%g (W %g, L %g)\n",
      vtksys::SystemTools::GetFilenameName(opt.Overlay).c_str(), overlayDims[0], overlayDims[1],
      overlayDims[2], overlay->GetScalarTypeAsString(), overlayPreset.c_str(), overlayWindow[0],
      overlayWindow[1], overlayWindow[1] - overlayWindow[0],
      0.5 * (overlayWindow[0] + overlayWindow[1]));
  }

  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(property);
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(opt.Background);
  renderer->AddVolume(volume);

  // vtkRenderWindow::New() goes through VTK's object factory: with DISPLAY set it gives the X
  // window, with DISPLAY unset or empty an EGL window: on VTK 9.1 MedVis::RenderingEGL's factory
  // gives ours (the library registers it when loaded; Install() also keeps it if the linker
  // dropped the library), on VTK 9.4+ VTK falls back to its own vtkEGLRenderWindow.
#if __has_include("vtkMedVisHeadlessFactory.h")
  vtkMedVisHeadlessFactory::Install();
#endif
  vtkNew<vtkRenderWindow> renderWindow;
  const char* display = std::getenv("DISPLAY");
  if (renderWindow->IsA("vtkXOpenGLRenderWindow") && (!display || !*display))
  {
    return Fail(ExitRenderFailed,
      std::string("no X display (DISPLAY is unset) and the EGL window was not selected (got ") +
        renderWindow->GetClassName() + "): run under xvfb-run -a medvis-render ...");
  }
  info("render window: %s\n", renderWindow->GetClassName());
  renderWindow->SetOffScreenRendering(1);
  renderWindow->SetMultiSamples(0);
  renderWindow->SetSize(opt.Width, opt.Height);
  renderWindow->AddRenderer(renderer);
  renderMessages->Watch(renderWindow);

  // The front view: DICOM world coordinates are LPS, so the camera stands on the patient's
  // anterior side (-y) with the head (+z) up; the phantom uses the same frame.
  vtkCamera* camera = renderer->GetActiveCamera();
  double bounds[6];
  volume->GetBounds(bounds);
  const double centre[3] = { 0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]),
    0.5 * (bounds[4] + bounds[5]) };
  camera->SetFocalPoint(centre);
  camera->SetPosition(centre[0], centre[1] - 1.0, centre[2]);
  camera->SetViewUp(0, 0, 1);
  camera->Azimuth(opt.Azimuth);
  camera->Elevation(opt.Elevation);
  camera->OrthogonalizeViewUp();
  renderer->ResetCamera();
  camera->Zoom(opt.Zoom);
  renderer->ResetCameraClippingRange();

  double start = Now();
  renderWindow->Render();
  renderWindow->WaitForCompletion();
  const double first = Now() - start;
  if (!renderMessages->Errors.empty())
  {
    return Fail(ExitRenderFailed, "rendering failed: " + renderMessages->Joined());
  }
  if (!mapper->GetLastRenderDrew() && !opt.Quiet)
  {
    std::fprintf(stderr, "medvis-render: warning: nothing of the volume is in view\n");
  }
  info("rendered %dx%d in %.1f ms (first frame: upload and shader build)\n", opt.Width, opt.Height,
    first * 1000.0);
  if (mapper->GetResidentBrickCount() > 0)
  {
    const vtkIdType voxelBytes =
      image->GetNumberOfPoints() * image->GetPointData()->GetScalars()->GetDataTypeSize();
    info("bricks: %lld of %d^3 voxels at level 1/%d, %lld texture bytes for %lld voxel bytes\n",
      static_cast<long long>(mapper->GetResidentBrickCount()), mapper->GetAtlasBrickSize(),
      mapper->GetAtlasLevel(), static_cast<long long>(mapper->GetVolumeTextureBytes()),
      static_cast<long long>(voxelBytes));
    // How far beyond one texture the volume is (the limit asked of this OpenGL implementation).
    const int max3D =
      vtkTextureObject::GetMaximumTextureSize3D(vtkOpenGLRenderWindow::SafeDownCast(renderWindow));
    info("texture limit: GL_MAX_3D_TEXTURE_SIZE = %d, the volume's longest axis %d voxels, %.2fx "
         "the limit\n",
      max3D, *std::max_element(dims, dims + 3),
      max3D > 0 ? static_cast<double>(*std::max_element(dims, dims + 3)) / max3D : 0.0);
  }
  if (writeImage)
  {
    if (!WritePNG(renderWindow, opt.Output, why))
    {
      return Fail(ExitUnwritable, "cannot write " + opt.Output + ": " + why);
    }
    info("wrote %s\n", opt.Output.c_str());
  }

  if (opt.Benchmark > 0)
  {
    std::vector<double> ms;
    for (int f = 0; f < opt.Benchmark; ++f)
    {
      camera->Azimuth(360.0 / opt.Benchmark);
      start = Now();
      renderWindow->Render();
      renderWindow->WaitForCompletion();
      ms.push_back((Now() - start) * 1000.0);
    }
    if (!renderMessages->Errors.empty())
    {
      return Fail(ExitRenderFailed, "rendering failed: " + renderMessages->Joined());
    }
    std::vector<double> sorted = ms;
    std::sort(sorted.begin(), sorted.end());
    const size_t n = sorted.size();
    const double median = n % 2 ? sorted[n / 2] : 0.5 * (sorted[n / 2 - 1] + sorted[n / 2]);
    const double mean = std::accumulate(sorted.begin(), sorted.end(), 0.0) / n;
    std::printf("benchmark: %d frames %dx%d %s %s: min %.2f ms, median %.2f ms, mean %.2f ms, "
                "max %.2f ms (first frame %.2f ms)\n",
      opt.Benchmark, opt.Width, opt.Height,
      vtkMedVisPresetLibrary::BlendModeToString(mapper->GetBlendMode()), presetName.c_str(),
      sorted.front(), median, mean, sorted.back(), first * 1000.0);
  }
  return ExitOK;
}

// Soak test of vtkMedVisRaycastMapper (issue 12, part 6): one mapper, N frames, every frame one
// random change drawn from a seeded std::mt19937, and after every frame the checks below. Any
// violation is printed with the frame, the change and the scene's state; the program then exits 1.
//
//   MedVisSoak [--frames N] [--seed S] [--min-size P] [--max-size P] [--warmup-fraction F]
//              [--max-rss-growth-mb M] [--abort-rss-growth-mb M] [--report FILE.md] [--plain]
//              [--progress K] [--stop-on-first]
//              [--inject glerror|consumed-glerror|garbage|background|leak
//               --expect-violation KIND]
//
// Changes (one per frame, weights in kChanges): blend mode (composite, MIP, MinIP, average,
// additive, isosurface with 1-3 values, DRR); window (SetWindow, SetWindowLevel, ResetWindow,
// below/above-window overrides); transfer functions (new or edited colour and opacity points,
// unit distance, gradient opacity on/off, sometimes a 2D transfer function, iso values); clip
// planes (add, remove, move, clear: 0 to 64 world-space planes); keep / cut-away mode; camera
// (outside the volume, perspective or parallel, or inside the volume's box); sample distance
// (auto, locked to the spacing, or a fixed distance of 0.3-3 voxels); shading on/off with a random
// material; jittering on/off; empty-space skipping on/off and its brick size; the input swapped
// between three volumes (int16 CT head phantom 64x56x48, uint8 Marschner-Lobb 41^3, float sphere
// 48x40x32 holding NaN and +-Inf voxels), each with its own range, spacing and place; the window
// resized (min-size..max-size); nearest/linear interpolation; an opaque mesh inside the volume
// on/off (the mapper's depth copy); the vtkVolume's pose (rotation, translation, scale); misc.
// (early-ray-termination threshold, MuWater, cut-face shading, AverageIPScalarRange); and, rarely,
// ReleaseGraphicsResources in the middle of the run (the next frame rebuilds everything).
//
// After every frame:
//  - glGetError() is GL_NO_ERROR right after Render() + glFinish(), and no GL_DEBUG_TYPE_ERROR
//    message was raised during the frame (KHR_debug callback: it also sees errors that some code
//    consumed with its own glGetError), and VTK printed no error or warning (vtkOutputWindow).
//  - The frame is read back as RGBA float. By default the renderer draws through a
//    vtkFramebufferPass with an RGBA32F colour target (checked), so that a NaN, an infinity or a
//    value outside [0, 1] written by the raycaster survives into the read-back (an 8-bit buffer
//    would turn it into a valid-looking byte); --plain renders into the window's own 8-bit
//    framebuffer instead (read back as bytes; then only the footprint test below is meaningful).
//  - Every pixel is finite and within [0, 1] (1e-6 slack) in all 4 channels.
//  - Footprint: for each pixel centre the ray from the near to the far plane (the ray the mapper
//    casts) is unprojected in double through the camera's composite projection, carried into the
//    volume's data frame by the inverse of the vtkVolume's matrix, and intersected with the image
//    bounds (voxel centre to voxel centre, what the mapper renders) grown by 1e-6 of the diagonal,
//    over [near, +infinity) (beyond the far plane too: conservative). Pixels whose ray misses,
//    once the hit mask is dilated by one pixel, must equal the background exactly in all 4
//    channels (the background is measured once at start-up with the volume hidden and checked
//    against the renderer's colour).
//  - Counters: the volume texture's bytes are 0 or exactly one of the three volumes' voxel bytes
//    in its texture precision; the GPU memory is at most the volume + tables + brick grid + clip
//    planes + depth copy it can hold; the GL object count is at most 13 + 2 per shader variant
//    built since the last release, and never above 13 + 2 x 16 (the mapper keeps at most 16
//    variants compiled); after a mid-run ReleaseGraphicsResources both are 0.
// Over the run:
//  - Resident memory (/proc/self/statm) grows by at most --max-rss-growth-mb (default 20 MB) over
//    its value at the end of the warm-up (the first --warmup-fraction of the frames, default 10%),
//    at any frame after it. Warm-up is when the bounded caches fill: the mapper keeps 16 shader
//    variants compiled (about 2.4 MB of llvmpipe memory each) and glibc's arenas grow with them;
//    in the runs measured so far that took 100-700 frames, so short runs need a larger fraction
//    (the 300-frame ctest uses 50%). A growth beyond --abort-rss-growth-mb (default 1024 MB) since
//    the start stops the run, so that a leak cannot exhaust the shared machine.
//  - After the final ReleaseGraphicsResources, GetGPUMemoryBytes() and
//    GetNumberOfGraphicsResources() are 0 (and were not before).
//
// --inject proves that the checks can fail: `glerror` raises GL_INVALID_ENUM during frames (a
// renderer EndEvent observer; `consumed-glerror` clears it again with glGetError, so that only
// the KHR_debug callback can see it), `garbage` puts a NaN into the read-back buffer on a pixel
// inside the footprint, `background` a valid but wrong colour on a pixel outside it, `leak`
// allocates and touches 1 MiB (1.05 MB) per frame after the warm-up and never frees it. With
// --expect-violation KIND the program exits 0 only if violations of that kind (and no other)
// were found. (MB here is 10^6 bytes.)
//
// The summary (stdout, and --report as markdown) lists the frames, the per-change counts, RSS at
// warm-up / end and the largest growth, the frame times, the GL errors and the mapper's counters.
#include "Private/vtkMedVisOpenGL.h"
#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkCommand.h"
#include "vtkContourValues.h"
#include "vtkFloatArray.h"
#include "vtkFramebufferPass.h"
#include "vtkImageData.h"
#include "vtkMatrix4x4.h"
#include "vtkMedVisAnalyticPhantomSource.h"
#include "vtkMedVisHeadPhantomSource.h"
#if __has_include("vtkMedVisHeadlessFactory.h") // MedVis::RenderingEGL: VTK < 9.4 only
#include "vtkMedVisHeadlessFactory.h"
#endif
#include "vtkMedVisRaycastMapper.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOutputWindow.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPlane.h"
#include "vtkPlaneCollection.h"
#include "vtkPointData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderStepsPass.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkSphereSource.h"
#include "vtkTextureObject.h"
#include "vtkUnsignedCharArray.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <unistd.h>

// AddressSanitizer (GCC defines __SANITIZE_ADDRESS__, clang has the feature test).
#if defined(__SANITIZE_ADDRESS__)
#define MEDVIS_SOAK_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define MEDVIS_SOAK_ASAN 1
#endif
#endif
#ifndef MEDVIS_SOAK_ASAN
#define MEDVIS_SOAK_ASAN 0
#endif
#if MEDVIS_SOAK_ASAN
// The sanitizer runtime's allocator statistics (compiler-rt's sanitizer/allocator_interface.h,
// which GCC 12 does not install; the function is in its libasan).
extern "C" size_t __sanitizer_get_current_allocated_bytes();
#endif

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <map>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace
{
//------------------------------------------------------------------------------------------------
// Options
struct Options
{
  int Frames = 10000;
  std::uint32_t Seed = 1;
  int MinSize = 64;
  int MaxSize = 128;
  double WarmupFraction = 0.1;
  double MaxRSSGrowthMB = 20.0;
  double AbortRSSGrowthMB = 1024.0; // stop the run (a violation) before it endangers the machine
  std::string Report;
  bool Plain = false;
  int Progress = 0;
  bool StopOnFirst = false;
  std::string Inject;
  std::string ExpectViolation;
  std::string CommandLine;
};

bool ParseOptions(int argc, char* argv[], Options& o)
{
  for (int i = 0; i < argc; ++i)
  {
    std::string a = argv[i];
    if (i == 0 && a.find_last_of('/') != std::string::npos)
    {
      a = a.substr(a.find_last_of('/') + 1);
    }
    o.CommandLine += (i ? " " : "") + a;
  }
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    auto value = [&](const char* name) -> const char*
    {
      if (i + 1 >= argc)
      {
        std::fprintf(stderr, "soak: %s needs a value\n", name);
        std::exit(2);
      }
      return argv[++i];
    };
    auto integer = [&](const char* name, long lo, long hi) -> long
    {
      const char* v = value(name);
      char* end = nullptr;
      const long n = std::strtol(v, &end, 10);
      if (!end || *end || n < lo || n > hi)
      {
        std::fprintf(
          stderr, "soak: %s \"%s\": expected an integer in [%ld, %ld]\n", name, v, lo, hi);
        std::exit(2);
      }
      return n;
    };
    auto real = [&](const char* name, double lo, double hi) -> double
    {
      const char* v = value(name);
      char* end = nullptr;
      const double x = std::strtod(v, &end);
      if (!end || *end || !(x >= lo && x <= hi))
      {
        std::fprintf(stderr, "soak: %s \"%s\": expected a number in [%g, %g]\n", name, v, lo, hi);
        std::exit(2);
      }
      return x;
    };
    if (a == "--frames")
      o.Frames = static_cast<int>(integer("--frames", 1, 100000000));
    else if (a == "--seed")
      o.Seed = static_cast<std::uint32_t>(integer("--seed", 0, 4294967295L));
    else if (a == "--min-size")
      o.MinSize = static_cast<int>(integer("--min-size", 8, 4096));
    else if (a == "--max-size")
      o.MaxSize = static_cast<int>(integer("--max-size", 8, 4096));
    else if (a == "--warmup-fraction")
      o.WarmupFraction = real("--warmup-fraction", 0.0, 0.9);
    else if (a == "--max-rss-growth-mb")
      o.MaxRSSGrowthMB = real("--max-rss-growth-mb", 0.0, 1e6);
    else if (a == "--abort-rss-growth-mb")
      o.AbortRSSGrowthMB = real("--abort-rss-growth-mb", 1.0, 1e6);
    else if (a == "--report")
      o.Report = value("--report");
    else if (a == "--plain")
      o.Plain = true;
    else if (a == "--progress")
      o.Progress = static_cast<int>(integer("--progress", 0, 100000000));
    else if (a == "--stop-on-first")
      o.StopOnFirst = true;
    else if (a == "--inject")
    {
      o.Inject = value("--inject");
      if (o.Inject != "glerror" && o.Inject != "consumed-glerror" && o.Inject != "garbage" &&
        o.Inject != "background" && o.Inject != "leak")
      {
        std::fprintf(stderr,
          "soak: --inject \"%s\": expected glerror, consumed-glerror, garbage, background or "
          "leak\n",
          o.Inject.c_str());
        return false;
      }
    }
    else if (a == "--expect-violation")
      o.ExpectViolation = value("--expect-violation");
    else if (a == "-h" || a == "--help")
    {
      std::printf("usage: %s [--frames N] [--seed S] [--min-size P] [--max-size P] "
                  "[--warmup-fraction F] [--max-rss-growth-mb M] [--abort-rss-growth-mb M] "
                  "[--report FILE.md] [--plain] "
                  "[--progress K] [--stop-on-first] [--inject "
                  "glerror|consumed-glerror|garbage|background|leak "
                  "--expect-violation KIND]\n",
        argv[0]);
      std::exit(0);
    }
    else
    {
      std::fprintf(stderr, "soak: unknown argument \"%s\" (--help)\n", a.c_str());
      return false;
    }
  }
  if (o.MinSize > o.MaxSize)
  {
    std::fprintf(stderr, "soak: --min-size %d > --max-size %d\n", o.MinSize, o.MaxSize);
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------------------------
// The memory the run watches, in bytes: the resident memory of this process (second field of
// /proc/self/statm, in pages). Under AddressSanitizer (scripts/test.sh --sanitize) the heap the
// process holds instead (__sanitizer_get_current_allocated_bytes: every live malloc, Mesa's
// included): ASan's quarantine keeps freed blocks resident, up to 256 MB by default, which read
// as growth (22-92 MB over the ctest runs' warm-up in the first full sanitizer run); the bound
// stays the same.
long long ResidentBytes()
{
#if MEDVIS_SOAK_ASAN
  return static_cast<long long>(__sanitizer_get_current_allocated_bytes());
#else
  std::ifstream statm("/proc/self/statm");
  long long size = 0, resident = 0;
  statm >> size >> resident;
  return resident * static_cast<long long>(sysconf(_SC_PAGESIZE));
#endif
}

// What ResidentBytes measures, for the summary.
const char* WatchedMemory()
{
  return MEDVIS_SOAK_ASAN ? "heap in use (AddressSanitizer build: its quarantine inflates RSS)"
                          : "resident memory (/proc/self/statm)";
}

double MB(long long bytes)
{
  return static_cast<double>(bytes) / 1e6; // MB = 10^6 bytes
}

//------------------------------------------------------------------------------------------------
// Every error and warning VTK prints, counted (and still shown on stderr).
class CountingOutputWindow : public vtkOutputWindow
{
public:
  static CountingOutputWindow* New();
  vtkTypeMacro(CountingOutputWindow, vtkOutputWindow);
  void DisplayText(const char* text) override { std::fprintf(stderr, "%s", text ? text : ""); }
  void DisplayErrorText(const char* text) override
  {
    ++this->Errors;
    this->Last = text ? text : "";
    std::fprintf(stderr, "soak: VTK error: %s", this->Last.c_str());
  }
  void DisplayWarningText(const char* text) override
  {
    ++this->Warnings;
    this->Last = text ? text : "";
    std::fprintf(stderr, "soak: VTK warning: %s", this->Last.c_str());
  }
  void DisplayGenericWarningText(const char* text) override { this->DisplayWarningText(text); }
  long long Errors = 0;
  long long Warnings = 0;
  std::string Last;
};
vtkStandardNewMacro(CountingOutputWindow);

// GL errors seen through KHR_debug (errors that someone's glGetError consumed are counted too).
struct DebugErrors
{
  long long Count = 0;
  std::string Last;
};

void GLAPIENTRY OnGLDebugMessage(GLenum, GLenum type, GLuint id, GLenum severity, GLsizei length,
  const GLchar* message, const void* user)
{
  if (type != GL_DEBUG_TYPE_ERROR)
  {
    return;
  }
  auto* errors = static_cast<DebugErrors*>(const_cast<void*>(user));
  ++errors->Count;
  std::ostringstream text;
  text << "id " << id << ", severity 0x" << std::hex << severity << std::dec << ": "
       << std::string(message, length > 0 ? static_cast<size_t>(length) : std::strlen(message));
  errors->Last = text.str();
}

const char* GLErrorName(GLenum e)
{
  switch (e)
  {
    case GL_INVALID_ENUM:
      return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE:
      return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION:
      return "GL_INVALID_OPERATION";
    case GL_INVALID_FRAMEBUFFER_OPERATION:
      return "GL_INVALID_FRAMEBUFFER_OPERATION";
    case GL_OUT_OF_MEMORY:
      return "GL_OUT_OF_MEMORY";
    default:
      return "GL error";
  }
}

// --inject glerror: a bad enum during the frame, after the props have drawn; --inject
// consumed-glerror: the same, then cleared with glGetError as code that checks its own calls
// would (only the KHR_debug callback can see it).
class InjectGLError : public vtkCommand
{
public:
  static InjectGLError* New() { return new InjectGLError; }
  void Execute(vtkObject*, unsigned long, void*) override
  {
    glEnable(0x7FFF);
    if (this->Consume)
    {
      while (glGetError() != GL_NO_ERROR)
      {
      }
    }
  }
  bool Consume = false;
};

//------------------------------------------------------------------------------------------------
// The change types, their names and their weights (relative frequencies).
enum Change
{
  kBlend,
  kWindow,
  kTransfer,
  kClipPlanes,
  kClipMode,
  kCamera,
  kSampleDistance,
  kShading,
  kJitter,
  kSkipping,
  kInput,
  kResize,
  kInterpolation,
  kMesh,
  kPose,
  kMisc,
  kRelease,
  kChangeCount
};

struct ChangeInfo
{
  const char* Name;
  double Weight;
};

const std::array<ChangeInfo, kChangeCount> kChanges = { {
  { "blend mode", 8 },
  { "window", 8 },
  { "transfer function", 8 },
  { "clip planes", 8 },
  { "clipping mode", 4 },
  { "camera", 10 },
  { "sample distance", 6 },
  { "shading", 5 },
  { "jitter", 4 },
  { "skipping", 4 },
  { "input volume", 6 },
  { "window size", 6 },
  { "interpolation", 3 },
  { "opaque mesh", 3 },
  { "volume pose", 4 },
  { "misc", 4 },
  { "release resources", 0.5 },
} };

//------------------------------------------------------------------------------------------------
// The three inputs.
struct Input
{
  std::string Name;
  vtkSmartPointer<vtkImageData> Image;
  double Range[2] = { 0, 1 }; // the values transfer functions and windows are drawn over
  vtkIdType TextureBytes = 0; // voxels x bytes per voxel in the texture
  double MinSpacing = 1;
};

Input MakeHead()
{
  vtkNew<vtkMedVisHeadPhantomSource> head;
  head->SetDimensions(64, 56, 48);
  head->SetPhysicalSize(180.0);
  head->SetCenter(0.0, 0.0, 0.0);
  head->SetSupersampling(1);
  head->Update();
  Input in;
  in.Name = "int16 head 64x56x48";
  in.Image = head->GetOutput();
  in.Range[0] = -1000.0;
  in.Range[1] = 1500.0;
  in.TextureBytes = 64 * 56 * 48 * 2;
  return in;
}

Input MakeMarschnerLobb()
{
  vtkNew<vtkMedVisAnalyticPhantomSource> ml;
  ml->SetPhantomToMarschnerLobb();
  ml->SetDimensions(41, 41, 41);
  ml->SetPhysicalSize(60.0, 60.0, 60.0);
  ml->SetCenter(40.0, -25.0, 10.0);
  ml->SetOutputScalarTypeToUnsignedChar();
  ml->Update();
  Input in;
  in.Name = "uint8 Marschner-Lobb 41^3";
  in.Image = ml->GetOutput();
  in.Range[0] = 0.0;
  in.Range[1] = 255.0;
  in.TextureBytes = 41 * 41 * 41;
  return in;
}

Input MakeFloatSphere(std::mt19937& rng)
{
  vtkNew<vtkMedVisAnalyticPhantomSource> sphere;
  sphere->SetPhantomToSphere();
  sphere->SetDimensions(48, 40, 32);
  sphere->SetPhysicalSize(96.0, 60.0, 40.0);
  sphere->SetCenter(-20.0, 15.0, -30.0);
  sphere->SetSphereRadius(18.0);
  sphere->SetSphereShellWidth(10.0);
  sphere->SetOutputScalarTypeToFloat();
  sphere->Update();
  Input in;
  in.Name = "float sphere 48x40x32 with NaN/Inf voxels";
  in.Image = vtkSmartPointer<vtkImageData>::New();
  in.Image->DeepCopy(sphere->GetOutput());
  // A few non-finite voxels, as real float data sometimes holds.
  vtkDataArray* scalars = in.Image->GetPointData()->GetScalars();
  std::uniform_int_distribution<vtkIdType> voxel(0, scalars->GetNumberOfTuples() - 1);
  for (int i = 0; i < 24; ++i)
  {
    const double v = i < 12 ? std::numeric_limits<double>::quiet_NaN()
                            : (i < 18 ? std::numeric_limits<double>::infinity()
                                      : -std::numeric_limits<double>::infinity());
    scalars->SetComponent(voxel(rng), 0, v);
  }
  scalars->Modified();
  in.Range[0] = 0.0;
  in.Range[1] = 1.0;
  in.TextureBytes = 48 * 40 * 32 * 4;
  return in;
}

//------------------------------------------------------------------------------------------------
struct Violation
{
  int Frame;
  std::string Kind; // glerror, vtkerror, garbage, background, counters, rss, release
  std::string Message;
};

struct FrameStats
{
  std::vector<double> Seconds;      // Render() + glFinish() per frame
  std::vector<double> BuildSeconds; // the same, frames that built a shader variant
  long long FootprintPixels = 0, OutsidePixels = 0, CheckedPixels = 0;
  long long FramesDrawn = 0;
};

double Percentile(std::vector<double> v, double p)
{
  if (v.empty())
  {
    return 0.0;
  }
  std::sort(v.begin(), v.end());
  const size_t i =
    static_cast<size_t>(std::min<double>(v.size() - 1, std::floor(p * (v.size() - 1) + 0.5)));
  return v[i];
}

//------------------------------------------------------------------------------------------------
class Soak
{
public:
  explicit Soak(const Options& o)
    : Opt(o)
    , Rng(o.Seed)
  {
  }

  int Run();

private:
  // Random helpers.
  double U(double lo, double hi)
  {
    return std::uniform_real_distribution<double>(lo, hi)(this->Rng);
  }
  int I(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(this->Rng); }
  bool P(double p) { return U(0.0, 1.0) < p; }
  void RandomUnit(double v[3])
  {
    double n = 0.0;
    do
    {
      for (int i = 0; i < 3; ++i)
        v[i] = U(-1.0, 1.0);
      n = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    } while (n < 1e-3 || n > 1.0);
    for (int i = 0; i < 3; ++i)
      v[i] /= n;
  }

  const Input& Current() const { return this->Inputs[this->CurrentInput]; }
  void WorldBox(double bounds[6]) { this->Volume->GetBounds(bounds); }
  double Value(double t) const
  {
    return this->Current().Range[0] + t * (this->Current().Range[1] - this->Current().Range[0]);
  }

  std::string Apply(Change c);
  std::string RandomBlend();
  std::string RandomWindow();
  std::string RandomTransfer();
  std::string RandomClipPlanes();
  std::string RandomCamera();
  std::string RandomSampleDistance();
  std::string RandomShading();
  std::string RandomSkipping();
  std::string RandomInput();
  std::string RandomPose();
  std::string RandomMisc();
  void PlaceMesh();
  std::string State() const;

  bool ReadBack(int width, int height, std::vector<float>& rgba, std::string& problem);
  void Footprint(int width, int height, std::vector<unsigned char>& mask);
  void Report(int frame, const std::string& kind, const std::string& message);
  void WriteReport(double wall, long long rssStart, long long rssWarm, long long rssEnd,
    long long rssPeak, double maxGrowth, int maxGrowthFrame, const std::string& renderer,
    bool releaseOk, int resourcesBefore, long long memoryBefore);

  Options Opt;
  std::mt19937 Rng;
  std::vector<Input> Inputs;
  int CurrentInput = 0;

  vtkNew<vtkRenderWindow> Window;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkMedVisRaycastMapper> Mapper;
  vtkNew<vtkVolume> Volume;
  vtkNew<vtkVolumeProperty> Property;
  vtkNew<vtkPlaneCollection> Planes;
  vtkNew<vtkActor> Mesh;
  vtkNew<vtkSphereSource> MeshSource;
  vtkNew<vtkPolyDataMapper> MeshMapper;
  vtkNew<vtkRenderStepsPass> Steps;
  vtkNew<vtkFramebufferPass> FloatPass;
  vtkSmartPointer<vtkImageData> Table2D;
  int Width = 96, Height = 96;

  std::array<float, 4> Background{};
  DebugErrors GLDebug;
  bool HaveDebugOutput = false;
  CountingOutputWindow* Output = nullptr;

  std::array<long long, kChangeCount> Counts{};
  std::vector<Violation> Violations;
  std::map<std::string, long long> ViolationKinds;
  FrameStats Stats;
  std::vector<std::pair<int, long long>> RSSSamples; // (frame, bytes) for the report
  long long BuildsSinceRelease = 0;
  vtkIdType LastBuilds = 0;
  long long MaxResources = 0, MaxGPUBytes = 0;
  long long ReleasesChecked = 0;
  std::vector<std::unique_ptr<std::vector<char>>> Leak; // --inject leak
};

//------------------------------------------------------------------------------------------------
std::string Soak::RandomBlend()
{
  static const int modes[] = { vtkVolumeMapper::COMPOSITE_BLEND,
    vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND, vtkVolumeMapper::MINIMUM_INTENSITY_BLEND,
    vtkVolumeMapper::AVERAGE_INTENSITY_BLEND, vtkVolumeMapper::ADDITIVE_BLEND,
    vtkVolumeMapper::ISOSURFACE_BLEND, vtkMedVisRaycastMapper::DRR_BLEND };
  static const char* names[] = { "composite", "MIP", "MinIP", "average", "additive", "isosurface",
    "DRR" };
  const int i = I(0, 6);
  this->Mapper->SetBlendMode(modes[i]);
  return names[i];
}

std::string Soak::RandomWindow()
{
  std::ostringstream d;
  const double r0 = this->Current().Range[0], span = this->Current().Range[1] - r0;
  const double k = U(0.0, 1.0);
  if (k < 0.15)
  {
    this->Mapper->ResetWindow();
    d << "reset";
  }
  else if (k < 0.45)
  {
    const double width = span * (P(0.1) ? U(1e-5, 1e-3) : U(0.02, 1.5));
    const double level = r0 + span * U(-0.2, 1.2);
    this->Mapper->SetWindowLevel(width, level);
    d << "W " << width << " L " << level;
  }
  else
  {
    const double lo = r0 + span * U(-0.3, 1.0);
    const double hi = lo + span * (P(0.1) ? U(1e-5, 1e-3) : U(0.01, 1.3));
    this->Mapper->SetWindow(lo, hi);
    d << "[" << lo << ", " << hi << "]";
  }
  if (P(0.3))
  {
    switch (I(0, 5))
    {
      case 0:
        this->Mapper->SetBelowWindowOpacity(U(0, 1));
        d << ", below opacity";
        break;
      case 1:
        this->Mapper->SetAboveWindowOpacity(U(0, 1));
        d << ", above opacity";
        break;
      case 2:
        this->Mapper->SetBelowWindowColor(U(0, 1), U(0, 1), U(0, 1));
        d << ", below colour";
        break;
      case 3:
        this->Mapper->SetAboveWindowColor(U(0, 1), U(0, 1), U(0, 1));
        d << ", above colour";
        break;
      default:
        this->Mapper->ClearBelowWindowOpacity();
        this->Mapper->ClearAboveWindowOpacity();
        this->Mapper->ClearBelowWindowColor();
        this->Mapper->ClearAboveWindowColor();
        d << ", overrides cleared";
        break;
    }
  }
  return d.str();
}

std::string Soak::RandomTransfer()
{
  std::ostringstream d;
  // New function objects, or the current ones edited in place.
  vtkSmartPointer<vtkColorTransferFunction> color = this->Property->GetRGBTransferFunction(0);
  vtkSmartPointer<vtkPiecewiseFunction> opacity = this->Property->GetScalarOpacity(0);
  const bool fresh = P(0.5);
  if (fresh)
  {
    color = vtkSmartPointer<vtkColorTransferFunction>::New();
    opacity = vtkSmartPointer<vtkPiecewiseFunction>::New();
  }
  color->RemoveAllPoints();
  opacity->RemoveAllPoints();
  const int nc = I(1, 6), no = I(1, 7);
  for (int i = 0; i < nc; ++i)
  {
    color->AddRGBPoint(this->Value(U(-0.1, 1.1)), U(0, 1), U(0, 1), U(0, 1));
  }
  const double style = U(0, 1);
  for (int i = 0; i < no; ++i)
  {
    // Mostly translucent, sometimes opaque, sometimes all transparent.
    const double a = style < 0.1 ? 0.0 : (style < 0.25 ? U(0.5, 1.0) : U(0.0, 0.3));
    opacity->AddPoint(this->Value(U(-0.1, 1.1)), a);
  }
  opacity->SetClamping(P(0.8));
  this->Property->SetColor(color);
  this->Property->SetScalarOpacity(opacity);
  this->Property->SetScalarOpacityUnitDistance(this->Current().MinSpacing * U(0.3, 5.0));
  d << (fresh ? "new" : "edited") << " functions, " << nc << " colour / " << no
    << " opacity points";
  // Gradient opacity.
  if (P(0.25))
  {
    vtkNew<vtkPiecewiseFunction> go;
    const double g =
      (this->Current().Range[1] - this->Current().Range[0]) / this->Current().MinSpacing;
    go->AddPoint(0.0, U(0.0, 0.5));
    go->AddPoint(g * U(0.01, 0.5), U(0.3, 1.0));
    this->Property->SetGradientOpacity(go);
    this->Property->SetDisableGradientOpacity(0);
    d << ", gradient opacity";
  }
  else
  {
    this->Property->SetDisableGradientOpacity(P(0.5) ? 1 : 0);
    vtkNew<vtkPiecewiseFunction> one;
    one->AddPoint(0.0, 1.0);
    one->AddPoint(1.0, 1.0);
    this->Property->SetGradientOpacity(one);
  }
  // Sometimes a 2D transfer function (value x |gradient|, float RGBA), used by composite.
  if (P(0.12))
  {
    const int nx = I(1, 64), ny = I(1, 32);
    this->Table2D = vtkSmartPointer<vtkImageData>::New();
    this->Table2D->SetDimensions(nx, ny, 1);
    this->Table2D->AllocateScalars(VTK_FLOAT, 4);
    auto* t = static_cast<float*>(this->Table2D->GetScalarPointer());
    for (int i = 0; i < nx * ny; ++i)
    {
      t[4 * i + 0] = static_cast<float>(U(0, 1));
      t[4 * i + 1] = static_cast<float>(U(0, 1));
      t[4 * i + 2] = static_cast<float>(U(0, 1));
      t[4 * i + 3] = static_cast<float>(P(0.5) ? 0.0 : U(0, 0.3));
    }
    this->Property->SetTransferFunction2D(this->Table2D);
    this->Property->SetTransferFunctionMode(vtkVolumeProperty::TF_2D);
    d << ", 2D table " << nx << "x" << ny;
  }
  else
  {
    this->Property->SetTransferFunctionMode(vtkVolumeProperty::TF_1D);
  }
  // Iso values (used by the isosurface mode).
  const int niso = I(1, 3);
  this->Property->GetIsoSurfaceValues()->SetNumberOfContours(niso);
  for (int i = 0; i < niso; ++i)
  {
    this->Property->GetIsoSurfaceValues()->SetValue(i, this->Value(U(0.05, 0.95)));
  }
  d << ", " << niso << " iso values";
  return d.str();
}

std::string Soak::RandomClipPlanes()
{
  std::ostringstream d;
  const int n = this->Planes->GetNumberOfItems();
  double b[6];
  this->WorldBox(b);
  auto randomPlane = [&]()
  {
    vtkNew<vtkPlane> plane;
    double normal[3];
    this->RandomUnit(normal);
    plane->SetOrigin(U(b[0], b[1]) * 1.2 - 0.1 * (b[0] + b[1]),
      U(b[2], b[3]) * 1.2 - 0.1 * (b[2] + b[3]), U(b[4], b[5]) * 1.2 - 0.1 * (b[4] + b[5]));
    plane->SetNormal(normal);
    return vtkSmartPointer<vtkPlane>(plane.Get());
  };
  const double k = U(0, 1);
  if (n == 0 || (k < 0.45 && n < 64))
  {
    const int add = std::min(64 - n, P(0.1) ? I(8, 64) : I(1, 6));
    for (int i = 0; i < add; ++i)
    {
      this->Planes->AddItem(randomPlane());
    }
    d << "added " << add;
  }
  else if (k < 0.8)
  {
    const int remove = std::min(n, I(1, 8));
    for (int i = 0; i < remove; ++i)
    {
      this->Planes->RemoveItem(I(0, this->Planes->GetNumberOfItems() - 1));
    }
    d << "removed " << remove;
  }
  else if (k < 0.93)
  {
    // Move one plane in place (its MTime changes, the collection's does not).
    vtkPlane* plane = this->Planes->GetItem(I(0, n - 1));
    vtkSmartPointer<vtkPlane> other = randomPlane();
    plane->SetOrigin(other->GetOrigin());
    plane->SetNormal(other->GetNormal());
    d << "moved 1";
  }
  else
  {
    this->Planes->RemoveAllItems();
    d << "cleared";
  }
  this->Mapper->SetClippingPlanes(this->Planes);
  this->Mapper->Modified();
  d << " -> " << this->Planes->GetNumberOfItems() << " planes";
  return d.str();
}

std::string Soak::RandomCamera()
{
  std::ostringstream d;
  vtkCamera* camera = this->Renderer->GetActiveCamera();
  double b[6];
  this->WorldBox(b);
  const double c[3] = { 0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5]) };
  const double r = 0.5 *
    std::sqrt((b[1] - b[0]) * (b[1] - b[0]) + (b[3] - b[2]) * (b[3] - b[2]) +
      (b[5] - b[4]) * (b[5] - b[4]));
  double dir[3], up[3];
  this->RandomUnit(dir);
  do
  {
    this->RandomUnit(up);
  } while (std::abs(dir[0] * up[0] + dir[1] * up[1] + dir[2] * up[2]) > 0.95);
  const bool inside = P(0.2);
  camera->SetParallelProjection(P(0.15) ? 1 : 0);
  if (inside)
  {
    // Eye inside the data box, looking anywhere.
    double eye[3];
    for (int i = 0; i < 3; ++i)
    {
      eye[i] = U(b[2 * i] + 0.05 * (b[2 * i + 1] - b[2 * i]),
        b[2 * i + 1] - 0.05 * (b[2 * i + 1] - b[2 * i]));
    }
    camera->SetPosition(eye);
    camera->SetFocalPoint(eye[0] + r * dir[0], eye[1] + r * dir[1], eye[2] + r * dir[2]);
    camera->SetViewAngle(U(20.0, 90.0));
    camera->SetParallelScale(r * U(0.2, 1.0));
    d << "inside";
  }
  else
  {
    const double dist = r * U(1.1, 5.0);
    double focal[3];
    for (int i = 0; i < 3; ++i)
    {
      focal[i] = c[i] + r * U(-0.3, 0.3);
    }
    camera->SetFocalPoint(focal);
    camera->SetPosition(
      focal[0] + dist * dir[0], focal[1] + dist * dir[1], focal[2] + dist * dir[2]);
    camera->SetViewAngle(U(10.0, 60.0));
    camera->SetParallelScale(r * U(0.3, 1.5));
    d << "outside, " << dist / r << " radii";
  }
  camera->SetViewUp(up);
  camera->OrthogonalizeViewUp();
  this->Renderer->ResetCameraClippingRange();
  d << (camera->GetParallelProjection() ? ", parallel" : ", perspective");
  return d.str();
}

std::string Soak::RandomSampleDistance()
{
  std::ostringstream d;
  const double k = U(0, 1);
  if (k < 0.35)
  {
    this->Mapper->AutoAdjustSampleDistancesOn();
    d << "auto";
  }
  else if (k < 0.5)
  {
    this->Mapper->AutoAdjustSampleDistancesOff();
    this->Mapper->LockSampleDistanceToInputSpacingOn();
    d << "locked to spacing";
  }
  else
  {
    this->Mapper->AutoAdjustSampleDistancesOff();
    this->Mapper->LockSampleDistanceToInputSpacingOff();
    const double voxels = P(0.05) ? U(0.05, 0.3) : U(0.3, 3.0);
    // In world units: the pose's scale is part of it.
    const double* scale = this->Volume->GetScale();
    const double s = this->Current().MinSpacing * std::min({ scale[0], scale[1], scale[2] });
    this->Mapper->SetSampleDistance(voxels * s);
    d << voxels << " voxel";
  }
  return d.str();
}

std::string Soak::RandomShading()
{
  const bool on = !this->Property->GetShade();
  this->Property->SetShade(on ? 1 : 0);
  if (on)
  {
    this->Property->SetAmbient(U(0.0, 0.5));
    this->Property->SetDiffuse(U(0.2, 1.0));
    this->Property->SetSpecular(U(0.0, 1.0));
    this->Property->SetSpecularPower(U(1.0, 100.0));
  }
  return on ? "on" : "off";
}

std::string Soak::RandomSkipping()
{
  std::ostringstream d;
  if (P(0.3))
  {
    static const int sizes[] = { 4, 8, 16 };
    this->Mapper->SetBrickSize(sizes[I(0, 2)]);
    this->Mapper->EmptySpaceSkippingOn();
    d << "on, bricks " << this->Mapper->GetBrickSize();
  }
  else
  {
    this->Mapper->SetEmptySpaceSkipping(!this->Mapper->GetEmptySpaceSkipping());
    d << (this->Mapper->GetEmptySpaceSkipping() ? "on" : "off");
  }
  return d.str();
}

std::string Soak::RandomInput()
{
  int next = this->CurrentInput;
  while (next == this->CurrentInput)
  {
    next = I(0, static_cast<int>(this->Inputs.size()) - 1);
  }
  this->CurrentInput = next;
  this->Mapper->SetInputData(this->Current().Image);
  std::string d = this->Current().Name;
  // The functions and the window follow the new range (half the time: a stale window is a
  // legitimate state too), and the camera looks at the new place.
  d += "; " + this->RandomTransfer();
  if (P(0.5))
  {
    d += "; window " + this->RandomWindow();
  }
  this->PlaceMesh();
  d += "; camera " + this->RandomCamera();
  return d;
}

std::string Soak::RandomPose()
{
  std::ostringstream d;
  if (P(0.3))
  {
    this->Volume->SetOrientation(0, 0, 0);
    this->Volume->SetPosition(0, 0, 0);
    this->Volume->SetScale(1, 1, 1);
    d << "identity";
  }
  else
  {
    this->Volume->SetOrientation(U(-180, 180), U(-90, 90), U(-180, 180));
    this->Volume->SetPosition(U(-50, 50), U(-50, 50), U(-50, 50));
    if (P(0.5))
    {
      this->Volume->SetScale(U(0.5, 2.0), U(0.5, 2.0), U(0.5, 2.0));
    }
    else
    {
      this->Volume->SetScale(1, 1, 1);
    }
    const double* o = this->Volume->GetOrientation();
    const double* s = this->Volume->GetScale();
    d << "rotated (" << o[0] << ", " << o[1] << ", " << o[2] << "), scale (" << s[0] << ", " << s[1]
      << ", " << s[2] << ")";
  }
  this->PlaceMesh();
  d << "; camera " << this->RandomCamera();
  return d.str();
}

std::string Soak::RandomMisc()
{
  std::ostringstream d;
  switch (I(0, 3))
  {
    case 0:
      this->Mapper->SetEarlyRayTerminationThreshold(P(0.2) ? 1.0 : U(0.5, 1.0));
      d << "ERT " << this->Mapper->GetEarlyRayTerminationThreshold();
      break;
    case 1:
      this->Mapper->SetMuWater(U(0.001, 0.1));
      d << "MuWater " << this->Mapper->GetMuWater();
      break;
    case 2:
      this->Mapper->SetCutFaceShading(!this->Mapper->GetCutFaceShading());
      this->Mapper->SetCutFaceThickness(U(0.0, 3.0));
      d << "cut faces " << (this->Mapper->GetCutFaceShading() ? "on" : "off");
      break;
    default:
      if (P(0.3))
      {
        this->Mapper->SetAverageIPScalarRange(VTK_DOUBLE_MIN, VTK_DOUBLE_MAX);
        d << "average range: all";
      }
      else
      {
        const double a = this->Value(U(-0.1, 1.0));
        const double b = a + (this->Current().Range[1] - this->Current().Range[0]) * U(0.0, 1.0);
        this->Mapper->SetAverageIPScalarRange(a, b);
        d << "average range [" << a << ", " << b << "]";
      }
      break;
  }
  return d.str();
}

// The opaque mesh: a ball at the data box's centre, inside the box in any pose.
void Soak::PlaceMesh()
{
  double b[6];
  this->Current().Image->GetBounds(b);
  this->MeshSource->SetCenter(0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5]));
  this->MeshSource->SetRadius(0.2 * std::min({ b[1] - b[0], b[3] - b[2], b[5] - b[4] }));
  this->Mesh->SetUserMatrix(this->Volume->GetMatrix());
}

std::string Soak::Apply(Change c)
{
  switch (c)
  {
    case kBlend:
      return this->RandomBlend();
    case kWindow:
      return this->RandomWindow();
    case kTransfer:
      return this->RandomTransfer();
    case kClipPlanes:
      return this->RandomClipPlanes();
    case kClipMode:
      this->Mapper->SetClippingMode(1 - this->Mapper->GetClippingMode());
      return this->Mapper->GetClippingMode() ? "cut-away" : "keep";
    case kCamera:
      return this->RandomCamera();
    case kSampleDistance:
      return this->RandomSampleDistance();
    case kShading:
      return this->RandomShading();
    case kJitter:
      this->Mapper->SetUseJittering(!this->Mapper->GetUseJittering());
      return this->Mapper->GetUseJittering() ? "on" : "off";
    case kSkipping:
      return this->RandomSkipping();
    case kInput:
      return this->RandomInput();
    case kResize:
    {
      this->Width = I(this->Opt.MinSize, this->Opt.MaxSize);
      this->Height = I(this->Opt.MinSize, this->Opt.MaxSize);
      this->Window->SetSize(this->Width, this->Height);
      return std::to_string(this->Width) + "x" + std::to_string(this->Height);
    }
    case kInterpolation:
      this->Property->SetInterpolationType(
        this->Property->GetInterpolationType() == VTK_LINEAR_INTERPOLATION
          ? VTK_NEAREST_INTERPOLATION
          : VTK_LINEAR_INTERPOLATION);
      return this->Property->GetInterpolationType() == VTK_LINEAR_INTERPOLATION ? "linear"
                                                                                : "nearest";
    case kMesh:
      this->Mesh->SetVisibility(!this->Mesh->GetVisibility());
      return this->Mesh->GetVisibility() ? "shown" : "hidden";
    case kPose:
      return this->RandomPose();
    case kMisc:
      return this->RandomMisc();
    case kRelease:
    {
      this->Mapper->ReleaseGraphicsResources(this->Window);
      std::ostringstream d;
      d << "released: " << this->Mapper->GetNumberOfGraphicsResources() << " GL objects, "
        << this->Mapper->GetGPUMemoryBytes() << " bytes left";
      return d.str();
    }
    default:
      return "?";
  }
}

std::string Soak::State() const
{
  std::ostringstream s;
  vtkCamera* cam = this->Renderer->GetActiveCamera();
  const double* p = cam->GetPosition();
  const double* f = cam->GetFocalPoint();
  double w[2];
  this->Mapper->GetWindow(w);
  s << "input " << this->Current().Name << ", blend " << this->Mapper->GetBlendMode()
    << ", window [" << w[0] << ", " << w[1] << "]"
    << (this->Mapper->GetWindowIsSet() ? "" : " (functions' range)") << ", "
    << this->Planes->GetNumberOfItems() << " planes ("
    << (this->Mapper->GetClippingMode() ? "cut-away" : "keep") << ", "
    << this->Mapper->GetLastClippingPlaneCount() << " in shader), shade "
    << this->Property->GetShade() << ", jitter " << this->Mapper->GetUseJittering() << ", skipping "
    << this->Mapper->GetEmptySpaceSkipping() << " (bricks " << this->Mapper->GetBrickSize()
    << "), TF mode " << this->Property->GetTransferFunctionMode() << ", interpolation "
    << this->Property->GetInterpolationType() << ", mesh " << this->Mesh->GetVisibility()
    << ", step " << this->Mapper->GetActualSampleDistance() << ", size " << this->Width << "x"
    << this->Height << ", camera " << (cam->GetParallelProjection() ? "parallel" : "perspective")
    << " at (" << p[0] << ", " << p[1] << ", " << p[2] << ") -> (" << f[0] << ", " << f[1] << ", "
    << f[2] << "), drew " << this->Mapper->GetLastRenderDrew();
  return s.str();
}

//------------------------------------------------------------------------------------------------
// The frame as RGBA floats, bottom row first.
bool Soak::ReadBack(int width, int height, std::vector<float>& rgba, std::string& problem)
{
  rgba.assign(static_cast<size_t>(width) * height * 4, 0.f);
  auto* gl = vtkOpenGLRenderWindow::SafeDownCast(this->Window);
  gl->MakeCurrent();
  if (this->Opt.Plain)
  {
    vtkNew<vtkUnsignedCharArray> bytes;
    if (this->Window->GetRGBACharPixelData(0, 0, width - 1, height - 1, 0, bytes) != VTK_OK ||
      bytes->GetNumberOfValues() != static_cast<vtkIdType>(rgba.size()))
    {
      problem = "GetRGBACharPixelData failed";
      return false;
    }
    for (size_t i = 0; i < rgba.size(); ++i)
    {
      rgba[i] = bytes->GetValue(static_cast<vtkIdType>(i)) / 255.f;
    }
    return true;
  }
  vtkTextureObject* tex = this->FloatPass->GetColorTexture();
  if (!tex || !tex->GetHandle())
  {
    problem = "the float colour target does not exist";
    return false;
  }
  glBindTexture(GL_TEXTURE_2D, tex->GetHandle());
  GLint w = 0, h = 0, format = 0;
  glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &w);
  glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_HEIGHT, &h);
  glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_INTERNAL_FORMAT, &format);
  if (w != width || h != height || format != GL_RGBA32F)
  {
    glBindTexture(GL_TEXTURE_2D, 0);
    std::ostringstream m;
    m << "the colour target is " << w << "x" << h << " of format 0x" << std::hex << format
      << std::dec << ", expected " << width << "x" << height << " GL_RGBA32F";
    problem = m.str();
    return false;
  }
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_FLOAT, rgba.data());
  glBindTexture(GL_TEXTURE_2D, 0);
  return true;
}

// mask[pixel] = 1 where the pixel's ray may meet the volume's box (dilated by one pixel).
void Soak::Footprint(int width, int height, std::vector<unsigned char>& mask)
{
  std::vector<unsigned char> hit(static_cast<size_t>(width) * height, 0);
  vtkCamera* camera = this->Renderer->GetActiveCamera();
  const double aspect = this->Renderer->GetTiledAspectRatio();
  vtkNew<vtkMatrix4x4> worldToNdc;
  worldToNdc->DeepCopy(camera->GetCompositeProjectionTransformMatrix(aspect, -1.0, 1.0));
  // ndc -> data = inverse(worldToNdc * dataToWorld)
  vtkNew<vtkMatrix4x4> dataToNdc;
  vtkMatrix4x4::Multiply4x4(worldToNdc, this->Volume->GetMatrix(), dataToNdc);
  vtkNew<vtkMatrix4x4> ndcToData;
  vtkMatrix4x4::Invert(dataToNdc, ndcToData);
  double b[6];
  this->Current().Image->GetBounds(b);
  const double diag = std::sqrt(
    (b[1] - b[0]) * (b[1] - b[0]) + (b[3] - b[2]) * (b[3] - b[2]) + (b[5] - b[4]) * (b[5] - b[4]));
  const double margin = 1e-6 * diag;
  for (int i = 0; i < 3; ++i)
  {
    b[2 * i] -= margin;
    b[2 * i + 1] += margin;
  }
  auto unproject = [&](double x, double y, double z, double out[3])
  {
    const double in[4] = { x, y, z, 1.0 };
    double o[4];
    ndcToData->MultiplyPoint(in, o);
    for (int i = 0; i < 3; ++i)
      out[i] = o[i] / o[3];
  };
  for (int j = 0; j < height; ++j)
  {
    for (int i = 0; i < width; ++i)
    {
      const double x = (i + 0.5) / width * 2.0 - 1.0, y = (j + 0.5) / height * 2.0 - 1.0;
      double n[3], f[3];
      unproject(x, y, -1.0, n);
      unproject(x, y, 1.0, f);
      // Segment n + s (f - n), s in [0, +inf), against the slabs.
      double s0 = 0.0, s1 = std::numeric_limits<double>::infinity();
      bool missed = false;
      for (int a = 0; a < 3 && !missed; ++a)
      {
        const double d = f[a] - n[a];
        if (d == 0.0)
        {
          missed = n[a] < b[2 * a] || n[a] > b[2 * a + 1];
          continue;
        }
        double t0 = (b[2 * a] - n[a]) / d, t1 = (b[2 * a + 1] - n[a]) / d;
        if (t0 > t1)
          std::swap(t0, t1);
        s0 = std::max(s0, t0);
        s1 = std::min(s1, t1);
        missed = !(s0 <= s1);
      }
      // A non-finite unprojection (degenerate camera) counts as a hit: nothing is asserted there.
      if (!missed || !std::isfinite(n[0] + n[1] + n[2] + f[0] + f[1] + f[2]))
      {
        hit[static_cast<size_t>(j) * width + i] = 1;
      }
    }
  }
  mask.assign(hit.size(), 0);
  for (int j = 0; j < height; ++j)
  {
    for (int i = 0; i < width; ++i)
    {
      unsigned char m = 0;
      for (int dj = -1; dj <= 1 && !m; ++dj)
      {
        for (int di = -1; di <= 1 && !m; ++di)
        {
          const int ii = i + di, jj = j + dj;
          if (ii >= 0 && jj >= 0 && ii < width && jj < height)
          {
            m = hit[static_cast<size_t>(jj) * width + ii];
          }
        }
      }
      mask[static_cast<size_t>(j) * width + i] = m;
    }
  }
}

void Soak::Report(int frame, const std::string& kind, const std::string& message)
{
  ++this->ViolationKinds[kind];
  if (this->Violations.size() < 20)
  {
    std::fprintf(
      stderr, "soak: VIOLATION (%s) at frame %d: %s\n", kind.c_str(), frame, message.c_str());
  }
  this->Violations.push_back({ frame, kind, message });
}

//------------------------------------------------------------------------------------------------
int Soak::Run()
{
  const auto wallStart = std::chrono::steady_clock::now();
  this->Output = CountingOutputWindow::New();
  vtkOutputWindow::SetInstance(this->Output);

  // Inputs.
  this->Inputs.push_back(MakeHead());
  this->Inputs.push_back(MakeMarschnerLobb());
  this->Inputs.push_back(MakeFloatSphere(this->Rng));
  for (Input& in : this->Inputs)
  {
    double s[3];
    in.Image->GetSpacing(s);
    in.MinSpacing = std::min({ s[0], s[1], s[2] });
  }

  // Scene.
  this->Window->SetMultiSamples(0);
  this->Window->SetSize(this->Width, this->Height);
  this->Window->AddRenderer(this->Renderer);
  this->Renderer->SetBackground(0.1, 0.2, 0.3);
  this->Renderer->SetBackgroundAlpha(1.0);
  if (!this->Opt.Plain)
  {
    this->FloatPass->SetColorFormat(vtkTextureObject::Float32);
    this->FloatPass->SetDelegatePass(this->Steps);
    this->Renderer->SetPass(this->FloatPass);
  }
  this->Volume->SetMapper(this->Mapper);
  this->Volume->SetProperty(this->Property);
  this->Renderer->AddVolume(this->Volume);
  this->MeshSource->SetThetaResolution(16);
  this->MeshSource->SetPhiResolution(12);
  this->MeshMapper->SetInputConnection(this->MeshSource->GetOutputPort());
  this->Mesh->SetMapper(this->MeshMapper);
  this->Mesh->GetProperty()->SetColor(0.9, 0.8, 0.2);
  this->Mesh->SetVisibility(0);
  this->Renderer->AddActor(this->Mesh);
  this->Mapper->SetInputData(this->Current().Image);
  this->Mapper->SetClippingPlanes(this->Planes);
  this->RandomTransfer();
  this->PlaceMesh();
  this->RandomCamera();
  if (this->Opt.Inject == "glerror" || this->Opt.Inject == "consumed-glerror")
  {
    vtkNew<InjectGLError> inject;
    inject->Consume = this->Opt.Inject == "consumed-glerror";
    this->Renderer->AddObserver(vtkCommand::EndEvent, inject);
  }

  // Calibration: the background alone (volume hidden), every pixel the same, equal to the
  // renderer's colour (exactly in float; within half a step in 8 bits).
  this->Volume->SetVisibility(0);
  this->Window->Render();
  this->Volume->SetVisibility(1);
  std::string renderer = "unknown";
  {
    auto* gl = vtkOpenGLRenderWindow::SafeDownCast(this->Window);
    if (!gl)
    {
      std::fprintf(stderr, "soak: not an OpenGL render window\n");
      return 1;
    }
    gl->MakeCurrent();
    const GLubyte* r = glGetString(GL_RENDERER);
    renderer = r ? reinterpret_cast<const char*>(r) : "unknown";
    std::vector<float> rgba;
    std::string problem;
    if (!this->ReadBack(this->Width, this->Height, rgba, problem))
    {
      std::fprintf(stderr, "soak: calibration read-back failed: %s\n", problem.c_str());
      return 1;
    }
    for (int c = 0; c < 4; ++c)
    {
      this->Background[c] = rgba[c];
    }
    for (size_t i = 0; i < rgba.size(); ++i)
    {
      if (rgba[i] != this->Background[i % 4])
      {
        std::fprintf(stderr, "soak: calibration: the background is not uniform\n");
        return 1;
      }
    }
    const double expected[4] = { 0.1, 0.2, 0.3, 1.0 };
    for (int c = 0; c < 4; ++c)
    {
      const double tolerance = this->Opt.Plain ? 0.5 / 255.0 + 1e-6 : 0.0;
      const double want = this->Opt.Plain ? expected[c] : static_cast<float>(expected[c]);
      if (std::abs(this->Background[c] - want) > tolerance)
      {
        std::fprintf(stderr, "soak: calibration: background channel %d is %.9g, expected %.9g\n", c,
          this->Background[c], want);
        return 1;
      }
    }
    // KHR_debug: every GL error raised from here on is counted.
    if (glDebugMessageCallback && glDebugMessageControl)
    {
      glEnable(GL_DEBUG_OUTPUT);
      glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
      glDebugMessageControl(GL_DONT_CARE, GL_DONT_CARE, GL_DONT_CARE, 0, nullptr, GL_FALSE);
      glDebugMessageControl(GL_DONT_CARE, GL_DEBUG_TYPE_ERROR, GL_DONT_CARE, 0, nullptr, GL_TRUE);
      glDebugMessageCallback(OnGLDebugMessage, &this->GLDebug);
      this->HaveDebugOutput = glGetError() == GL_NO_ERROR;
    }
    while (glGetError() != GL_NO_ERROR)
    {
    }
  }
  std::printf("soak: %d frames, seed %u, %d-%d px, %s target, renderer %s, headless %d\n",
    this->Opt.Frames, this->Opt.Seed, this->Opt.MinSize, this->Opt.MaxSize,
    this->Opt.Plain ? "8-bit window" : "RGBA32F", renderer.c_str(),
    // (DISPLAY unset or empty: the EGL window, ours on VTK 9.1, VTK's own on 9.4+.)
    (!std::getenv("DISPLAY") || !*std::getenv("DISPLAY")) ? 1 : 0);
  std::fflush(stdout);

  const int warmup =
    std::max(1, static_cast<int>(std::lround(this->Opt.WarmupFraction * this->Opt.Frames)));
  const long long rssStart = ResidentBytes();
  long long rssWarm = rssStart, rssPeak = rssStart;
  double maxGrowth = 0.0;
  int maxGrowthFrame = -1;
  bool rssViolated = false;
  std::vector<double> weights;
  for (const ChangeInfo& c : kChanges)
  {
    weights.push_back(c.Weight);
  }
  std::discrete_distribution<int> pick(weights.begin(), weights.end());
  const vtkIdType maxVolumeBytes = std::max_element(this->Inputs.begin(), this->Inputs.end(),
    [](const Input& a, const Input& b) {
      return a.TextureBytes < b.TextureBytes;
    })->TextureBytes;
  std::vector<float> rgba;
  std::vector<unsigned char> mask;
  this->LastBuilds = this->Mapper->GetShaderBuildCount();

  for (int frame = 0; frame < this->Opt.Frames; ++frame)
  {
    const Change change = static_cast<Change>(pick(this->Rng));
    ++this->Counts[change];
    const std::string what = this->Apply(change);
    const long long vtkErrors0 = this->Output->Errors, vtkWarnings0 = this->Output->Warnings;
    const long long debug0 = this->GLDebug.Count;
    auto context = [&]()
    { return std::string(kChanges[change].Name) + " (" + what + "); " + this->State(); };

    if (change == kRelease)
    {
      ++this->ReleasesChecked;
      if (this->Mapper->GetNumberOfGraphicsResources() != 0 ||
        this->Mapper->GetGPUMemoryBytes() != 0)
      {
        this->Report(frame, "release", "after ReleaseGraphicsResources: " + what);
      }
      this->BuildsSinceRelease = 0;
    }

    const auto t0 = std::chrono::steady_clock::now();
    this->Window->Render();
    glFinish();
    const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const vtkIdType builds = this->Mapper->GetShaderBuildCount();
    const bool built = builds != this->LastBuilds;
    this->BuildsSinceRelease += builds - this->LastBuilds;
    this->LastBuilds = builds;
    this->Stats.Seconds.push_back(seconds);
    if (built)
    {
      this->Stats.BuildSeconds.push_back(seconds);
    }
    this->Stats.FramesDrawn += this->Mapper->GetLastRenderDrew() ? 1 : 0;

    // GL errors.
    {
      std::string errors;
      for (int n = 0; n < 16; ++n)
      {
        const GLenum e = glGetError();
        if (e == GL_NO_ERROR)
          break;
        errors += std::string(errors.empty() ? "" : ", ") + GLErrorName(e);
      }
      if (!errors.empty())
      {
        this->Report(frame, "glerror", "glGetError after Render: " + errors + "; " + context());
      }
      else if (this->GLDebug.Count != debug0)
      {
        this->Report(frame, "glerror",
          "KHR_debug error during the frame (consumed by a glGetError inside): " +
            this->GLDebug.Last + "; " + context());
      }
    }
    if (this->Output->Errors != vtkErrors0 || this->Output->Warnings != vtkWarnings0)
    {
      this->Report(frame, "vtkerror", "VTK printed: " + this->Output->Last + "; " + context());
    }

    // Pixels.
    std::string problem;
    if (!this->ReadBack(this->Width, this->Height, rgba, problem))
    {
      this->Report(frame, "readback", problem + "; " + context());
    }
    else
    {
      this->Footprint(this->Width, this->Height, mask);
      if (this->Opt.Inject == "garbage" || this->Opt.Inject == "background")
      {
        // garbage: a NaN on the first pixel inside the footprint; background: a valid but wrong
        // colour on the first pixel outside it.
        const unsigned char where = this->Opt.Inject == "garbage" ? 1 : 0;
        for (size_t p = 0; p < mask.size(); ++p)
        {
          if (mask[p] == where)
          {
            rgba[4 * p + 1] = where ? std::numeric_limits<float>::quiet_NaN()
                                    : (this->Background[1] < 0.5f ? 0.75f : 0.25f);
            break;
          }
        }
      }
      long long garbage = 0, background = 0, footprint = 0;
      int firstGarbage = -1, firstBackground = -1;
      for (size_t p = 0; p < mask.size(); ++p)
      {
        const float* px = &rgba[4 * p];
        bool bad = false, differs = false;
        for (int c = 0; c < 4; ++c)
        {
          bad = bad || !std::isfinite(px[c]) || px[c] < -1e-6f || px[c] > 1.0f + 1e-6f;
          differs = differs || !(px[c] == this->Background[c]);
        }
        footprint += mask[p];
        if (bad)
        {
          ++garbage;
          firstGarbage = firstGarbage < 0 ? static_cast<int>(p) : firstGarbage;
        }
        if (!mask[p] && differs)
        {
          ++background;
          firstBackground = firstBackground < 0 ? static_cast<int>(p) : firstBackground;
        }
      }
      this->Stats.FootprintPixels += footprint;
      this->Stats.OutsidePixels += static_cast<long long>(mask.size()) - footprint;
      this->Stats.CheckedPixels += static_cast<long long>(mask.size());
      auto pixel = [&](int p)
      {
        std::ostringstream m;
        m << "(" << p % this->Width << ", " << p / this->Width << ") = (" << rgba[4 * p] << ", "
          << rgba[4 * p + 1] << ", " << rgba[4 * p + 2] << ", " << rgba[4 * p + 3] << ")";
        return m.str();
      };
      if (garbage)
      {
        this->Report(frame, "garbage",
          std::to_string(garbage) + " pixels non-finite or outside [0, 1], first " +
            pixel(firstGarbage) + "; " + context());
      }
      if (background)
      {
        std::ostringstream m;
        m << background << " pixels outside the footprint differ from the background ("
          << this->Background[0] << ", " << this->Background[1] << ", " << this->Background[2]
          << ", " << this->Background[3] << "), first " << pixel(firstBackground) << "; "
          << context();
        this->Report(frame, "background", m.str());
      }
    }
    if (glGetError() != GL_NO_ERROR)
    {
      this->Report(frame, "readback", "GL error raised by the read-back itself");
    }

    // Counters.
    {
      const vtkIdType volumeBytes = this->Mapper->GetVolumeTextureBytes();
      bool known = volumeBytes == 0;
      for (const Input& in : this->Inputs)
        known = known || volumeBytes == in.TextureBytes;
      const long long gpu = this->Mapper->GetGPUMemoryBytes();
      const long long resources = this->Mapper->GetNumberOfGraphicsResources();
      // Volume + its brick grid (at most one code pair per voxel, coarser levels an eighth each)
      // + colour table and prefix + gradient-opacity table + 2D table + 64 planes + depth copy
      // + the brick proxy's target (16 bytes per pixel) and faces (at most 6 faces of 96 bytes
      // per brick of 4^3 voxels or more: below one byte per voxel) + the work counters.
      const long long bound = 3LL * maxVolumeBytes + 4096 * 16 + 4096 * 4 + 1024 * 4 +
        64LL * 32 * 16 + 1024 * 16 + 20LL * this->Opt.MaxSize * this->Opt.MaxSize + 64;
      this->MaxGPUBytes = std::max(this->MaxGPUBytes, gpu);
      this->MaxResources = std::max(this->MaxResources, resources);
      // GL objects: 13 textures, framebuffer and timer query at most, the brick proxy's program,
      // vertex array, vertex buffer, target and framebuffer, the work-counter buffer, and a
      // program with its vertex array per compiled variant (at most 16 are kept compiled).
      const long long objectBound =
        13 + 5 + 1 + 2 * std::min<long long>(16, this->BuildsSinceRelease);
      if (!known || gpu > bound || resources > objectBound)
      {
        std::ostringstream m;
        m << "volume texture " << volumeBytes << " bytes, GPU memory " << gpu << " (bound " << bound
          << "), " << resources << " GL objects (bound " << objectBound << "); " << context();
        this->Report(frame, "counters", m.str());
      }
    }

    // Memory.
    if (this->Opt.Inject == "leak" && frame >= warmup)
    {
      auto block = std::make_unique<std::vector<char>>(1 << 20);
      for (size_t k = 0; k < block->size(); k += 4096)
        (*block)[k] = static_cast<char>(k);
      this->Leak.push_back(std::move(block));
    }
    const long long rss = ResidentBytes();
    rssPeak = std::max(rssPeak, rss);
    if (frame == warmup - 1)
    {
      rssWarm = rss;
    }
    if (frame >= warmup)
    {
      const double growth = MB(rss - rssWarm);
      if (growth > maxGrowth)
      {
        maxGrowth = growth;
        maxGrowthFrame = frame;
      }
      if (growth > this->Opt.MaxRSSGrowthMB && !rssViolated)
      {
        rssViolated = true;
        std::ostringstream m;
        m << "resident memory " << MB(rss) << " MB is " << growth << " MB above its " << MB(rssWarm)
          << " MB at the end of the warm-up (frame " << warmup - 1 << "), more than "
          << this->Opt.MaxRSSGrowthMB << " MB; " << builds << " shader variants built so far";
        this->Report(frame, "rss", m.str());
      }
    }
    const int sampleEvery = std::max(1, this->Opt.Frames / 20);
    if (frame % sampleEvery == 0 || frame == warmup - 1 || frame == this->Opt.Frames - 1)
    {
      this->RSSSamples.emplace_back(frame, rss);
    }
    if (this->Opt.Progress > 0 && (frame + 1) % this->Opt.Progress == 0)
    {
      std::printf("soak: frame %d/%d, RSS %.1f MB, median frame %.1f ms, %lld shader builds, "
                  "%zu violations\n",
        frame + 1, this->Opt.Frames, MB(rss), 1e3 * Percentile(this->Stats.Seconds, 0.5),
        static_cast<long long>(builds), this->Violations.size());
      std::fflush(stdout);
    }
    if (this->Opt.StopOnFirst && !this->Violations.empty())
    {
      break;
    }
    if (MB(rss - rssStart) > this->Opt.AbortRSSGrowthMB)
    {
      std::ostringstream m;
      m << "resident memory grew by " << MB(rss - rssStart) << " MB since the start, more than "
        << this->Opt.AbortRSSGrowthMB << " MB: run stopped";
      this->Report(frame, "rss", m.str());
      break;
    }
  }

  // The final release: everything back to zero (and something was held before).
  const int resourcesBefore = this->Mapper->GetNumberOfGraphicsResources();
  const long long memoryBefore = this->Mapper->GetGPUMemoryBytes();
  this->Mapper->ReleaseGraphicsResources(this->Window);
  const bool releaseOk =
    this->Mapper->GetNumberOfGraphicsResources() == 0 && this->Mapper->GetGPUMemoryBytes() == 0;
  if (!releaseOk)
  {
    std::ostringstream m;
    m << "after the final ReleaseGraphicsResources: "
      << this->Mapper->GetNumberOfGraphicsResources() << " GL objects and "
      << this->Mapper->GetGPUMemoryBytes() << " bytes left";
    this->Report(this->Opt.Frames, "release", m.str());
  }
  if (resourcesBefore == 0 && this->Stats.FramesDrawn > 0)
  {
    this->Report(this->Opt.Frames, "release",
      "the mapper reported 0 GL objects before the final release although it drew");
  }
  const long long rssEnd = ResidentBytes();
  const double wall =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count();

  // Summary.
  const int frames = static_cast<int>(this->Stats.Seconds.size());
  std::printf(
    "soak: summary: %d frames (%lld drew the volume), warm-up %d frames, seed %u, wall %.1f s\n",
    frames, this->Stats.FramesDrawn, warmup, this->Opt.Seed, wall);
  for (int c = 0; c < kChangeCount; ++c)
  {
    std::printf("soak:   %-18s %lld\n", kChanges[c].Name, this->Counts[c]);
  }
  std::printf("soak: memory watched: %s\n", WatchedMemory());
  std::printf("soak: RSS start %.1f MB, after warm-up %.1f MB, end %.1f MB, peak %.1f MB, "
              "max growth after warm-up %.2f MB (frame %d; limit %.1f MB)\n",
    MB(rssStart), MB(rssWarm), MB(rssEnd), MB(rssPeak), maxGrowth, maxGrowthFrame,
    this->Opt.MaxRSSGrowthMB);
  std::printf("soak: frame time median %.2f ms, p90 %.2f ms, max %.2f ms; %zu frames built a "
              "shader variant (median %.1f ms)\n",
    1e3 * Percentile(this->Stats.Seconds, 0.5), 1e3 * Percentile(this->Stats.Seconds, 0.9),
    1e3 * Percentile(this->Stats.Seconds, 1.0), this->Stats.BuildSeconds.size(),
    1e3 * Percentile(this->Stats.BuildSeconds, 0.5));
  std::printf("soak: GL errors %lld (glGetError/KHR_debug), KHR_debug %s, VTK errors %lld, "
              "warnings %lld\n",
    this->ViolationKinds["glerror"], this->HaveDebugOutput ? "on" : "unavailable",
    this->Output->Errors, this->Output->Warnings);
  std::printf("soak: pixels checked %lld (%lld in the footprint, %lld outside), garbage frames "
              "%lld, background violations %lld\n",
    this->Stats.CheckedPixels, this->Stats.FootprintPixels, this->Stats.OutsidePixels,
    this->ViolationKinds["garbage"], this->ViolationKinds["background"]);
  std::printf("soak: mapper: %lld shader builds, %lld volume uploads, %lld TF uploads, %lld "
              "brick grids, %lld plane uploads, max %lld GL objects, max %lld GPU bytes, %lld "
              "mid-run releases; final release: %d objects / %lld bytes -> %d / %lld\n",
    static_cast<long long>(this->Mapper->GetShaderBuildCount()),
    static_cast<long long>(this->Mapper->GetVolumeUploadCount()),
    static_cast<long long>(this->Mapper->GetTransferFunctionUploadCount()),
    static_cast<long long>(this->Mapper->GetBrickGridBuildCount()),
    static_cast<long long>(this->Mapper->GetClippingPlaneUploadCount()), this->MaxResources,
    this->MaxGPUBytes, this->ReleasesChecked, resourcesBefore, memoryBefore,
    this->Mapper->GetNumberOfGraphicsResources(),
    static_cast<long long>(this->Mapper->GetGPUMemoryBytes()));
  std::printf("soak: %zu violations", this->Violations.size());
  for (const auto& k : this->ViolationKinds)
  {
    if (k.second)
      std::printf(", %s %lld", k.first.c_str(), k.second);
  }
  std::printf("\n");

  if (!this->Opt.Report.empty())
  {
    this->WriteReport(wall, rssStart, rssWarm, rssEnd, rssPeak, maxGrowth, maxGrowthFrame, renderer,
      releaseOk, resourcesBefore, memoryBefore);
  }

  this->Renderer->RemoveAllViewProps();
  if (!this->Opt.Plain)
  {
    this->FloatPass->ReleaseGraphicsResources(this->Window);
  }
  this->Window->Finalize();
  vtkOutputWindow::SetInstance(nullptr);
  this->Output->Delete();

  if (!this->Opt.ExpectViolation.empty())
  {
    long long other = 0;
    for (const auto& k : this->ViolationKinds)
      other += k.first == this->Opt.ExpectViolation ? 0 : k.second;
    const long long expected = this->ViolationKinds[this->Opt.ExpectViolation];
    std::printf("soak: expected violations of kind %s: %lld found, %lld of other kinds -> %s\n",
      this->Opt.ExpectViolation.c_str(), expected, other,
      expected > 0 && other == 0 ? "ok" : "NOT ok");
    return expected > 0 && other == 0 ? 0 : 1;
  }
  if (!this->Violations.empty())
  {
    std::fprintf(stderr, "soak: FAILED: %zu violations (first at frame %d: %s: %s)\n",
      this->Violations.size(), this->Violations.front().Frame,
      this->Violations.front().Kind.c_str(), this->Violations.front().Message.c_str());
    return 1;
  }
  std::printf("soak: passed\n");
  return 0;
}

void Soak::WriteReport(double wall, long long rssStart, long long rssWarm, long long rssEnd,
  long long rssPeak, double maxGrowth, int maxGrowthFrame, const std::string& renderer,
  bool releaseOk, int resourcesBefore, long long memoryBefore)
{
  std::ofstream md(this->Opt.Report);
  if (!md)
  {
    std::fprintf(stderr, "soak: cannot write %s\n", this->Opt.Report.c_str());
    return;
  }
  const int frames = static_cast<int>(this->Stats.Seconds.size());
  const int warmup =
    std::max(1, static_cast<int>(std::lround(this->Opt.WarmupFraction * this->Opt.Frames)));
  char buf[512];
  md << "# Soak test of vtkMedVisRaycastMapper (`bench/soak.sh`)\n\n";
  md << "Written by `" << this->Opt.CommandLine << "`. " << frames << " frames, seed "
     << this->Opt.Seed << ", window " << this->Opt.MinSize << "-" << this->Opt.MaxSize << " px, "
     << (this->Opt.Plain ? "the window's 8-bit framebuffer"
                         : "an RGBA32F colour target (vtkFramebufferPass)")
     << ", renderer " << renderer << ", " << std::thread::hardware_concurrency()
     << " CPU cores, wall time " << std::fixed;
  md.precision(1);
  md << wall
     << " s. Every frame one random change (seeded std::mt19937), then the checks listed "
        "in the header of `bench/soak.cxx`: no GL error (glGetError and KHR_debug), no VTK "
        "error or warning, every read-back pixel finite and in [0, 1], every pixel whose ray "
        "misses the volume's box (computed per pixel in double, dilated by one pixel) exactly "
        "the background, the mapper's counters within bounds, and resident memory growing at "
        "most "
     << this->Opt.MaxRSSGrowthMB << " MB after the warm-up (the first " << warmup
     << " frames).\n\n";
  md << "**Result: " << (this->Violations.empty() ? "passed" : "FAILED") << "**, "
     << this->Violations.size() << " violations.\n\n";
  md << "| change | frames |\n|---|---|\n";
  for (int c = 0; c < kChangeCount; ++c)
  {
    md << "| " << kChanges[c].Name << " | " << this->Counts[c] << " |\n";
  }
  md << "\n| figure | value |\n|---|---|\n";
  md << "| frames run / drew the volume | " << frames << " / " << this->Stats.FramesDrawn << " |\n";
  std::snprintf(buf, sizeof buf,
    "| frame time (Render + glFinish) median / p90 / max | %.2f / %.2f / %.2f ms |\n",
    1e3 * Percentile(this->Stats.Seconds, 0.5), 1e3 * Percentile(this->Stats.Seconds, 0.9),
    1e3 * Percentile(this->Stats.Seconds, 1.0));
  md << buf;
  std::snprintf(buf, sizeof buf,
    "| frames that built a shader variant / their median | %zu / %.1f ms |\n",
    this->Stats.BuildSeconds.size(), 1e3 * Percentile(this->Stats.BuildSeconds, 0.5));
  md << buf;
  std::snprintf(buf, sizeof buf,
    "| RSS start / after warm-up / end / peak | %.1f / %.1f / %.1f / %.1f MB |\n", MB(rssStart),
    MB(rssWarm), MB(rssEnd), MB(rssPeak));
  md << buf;
  std::snprintf(buf, sizeof buf,
    "| largest RSS growth after warm-up (limit %.0f MB) | %.2f MB (frame %d) |\n",
    this->Opt.MaxRSSGrowthMB, maxGrowth, maxGrowthFrame);
  md << buf;
  md << "| GL errors (glGetError after each frame, KHR_debug during it) | "
     << this->ViolationKinds["glerror"] << (this->HaveDebugOutput ? "" : " (KHR_debug unavailable)")
     << " |\n";
  md << "| VTK errors / warnings | " << this->Output->Errors << " / " << this->Output->Warnings
     << " |\n";
  md << "| pixels checked (in footprint / outside) | " << this->Stats.CheckedPixels << " ("
     << this->Stats.FootprintPixels << " / " << this->Stats.OutsidePixels << ") |\n";
  md << "| frames with garbage pixels / with non-background pixels outside the footprint | "
     << this->ViolationKinds["garbage"] << " / " << this->ViolationKinds["background"] << " |\n";
  md << "| shader builds / volume uploads / TF uploads / brick grids / plane uploads | "
     << this->Mapper->GetShaderBuildCount() << " / " << this->Mapper->GetVolumeUploadCount()
     << " / " << this->Mapper->GetTransferFunctionUploadCount() << " / "
     << this->Mapper->GetBrickGridBuildCount() << " / "
     << this->Mapper->GetClippingPlaneUploadCount() << " |\n";
  md << "| largest GL object count / GPU memory | " << this->MaxResources << " / "
     << this->MaxGPUBytes << " bytes |\n";
  md << "| mid-run ReleaseGraphicsResources (each checked for 0 / 0) | " << this->ReleasesChecked
     << " |\n";
  md << "| final ReleaseGraphicsResources: GL objects, GPU bytes | " << resourcesBefore << ", "
     << memoryBefore << " -> " << this->Mapper->GetNumberOfGraphicsResources() << ", "
     << this->Mapper->GetGPUMemoryBytes() << (releaseOk ? " (ok)" : " (NOT zero)") << " |\n";
  md << "\nResident memory over the run:\n\n| frame | RSS (MB) |\n|---|---|\n";
  for (const auto& s : this->RSSSamples)
  {
    std::snprintf(buf, sizeof buf, "| %d | %.1f |\n", s.first, MB(s.second));
    md << buf;
  }
  if (!this->Violations.empty())
  {
    md << "\nViolations (first 20):\n\n";
    for (size_t i = 0; i < this->Violations.size() && i < 20; ++i)
    {
      md << "- frame " << this->Violations[i].Frame << ", " << this->Violations[i].Kind << ": "
         << this->Violations[i].Message << "\n";
    }
  }
  std::printf("soak: wrote %s\n", this->Opt.Report.c_str());
}
}

int main(int argc, char* argv[])
{
  Options options;
  if (!ParseOptions(argc, argv, options))
  {
    return 2;
  }
  // With DISPLAY unset or empty, vtkRenderWindow::New() gives the EGL window.
#if __has_include("vtkMedVisHeadlessFactory.h")
  vtkMedVisHeadlessFactory::Install();
#endif
  Soak soak(options);
  return soak.Run();
}

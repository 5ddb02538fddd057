// Benchmark (not a test): run time against error, vtkMedVisRaycastMapper side by side with
// vtkGPUVolumeRayCastMapper and vtkFixedPointVolumeRayCastMapper (bench/perf.sh runs it).
//
//   perf --scene NAME [--data DIR] --mapper medvis|vtkgpu|vtkcpu
//        --mode composite|shaded|iso|mip|minip
//        [--steps 0.5,1,2] [--frames N] [--size W] [--ref-size W] [--ref-cache DIR]
//        [--window-latency N] [--latency-only] [--no-skipping] [--no-proxy] [--brick N]
//        [--no-count]
//        [--interactive] [--expect-window egl|x] [--header]
//
// Scenes: phantom128 (128^3), phantom256 (256^3), phantom512x128, phantom512x256, phantom512x460
// (the seed paper's sizes: the CT head phantom converted to bytes, (HU + 1000) / 8), and ct (the
// real 512x512x269 16-bit whole-body CT in DIR/ct-wholebody-tcga-thca, read with our reader).
// Issue 15's variants of the CT, composite only, ours and VTK's GPU mapper given the same input
// through VTK's own API: ct-base (the CT as it is, the baseline of the variants' run), ct-labels
// and ct-labels-lungs (a label map over it, MaskInput + LabelMapMaskType: label 1 bone
// (HU >= 200), 2 soft tissue (-200 <= HU < 200), 3 lung and airways (-950 <= HU < -200), 0
// everything else (the property's own functions); plain thresholds, no connected components: a
// benchmark needs a realistic label layout, not an anatomically right one. ct-labels keeps the
// bone look's opacity for every label and tints the colours: what the labels cost; in
// ct-labels-lungs soft tissue is hidden and the lungs a faint blue haze),
// ct-comp2 (two independent int16 components: the CT and the CT mirrored left-right, the second
// with the bone look tinted blue), ct-comp4 (dependent RGBA bytes: RGB the bone look's colour of
// the voxel, A = (HU + 1000) / 8 through the bone look's opacity), ct-crop (cropping to the
// sub-volume of the middle 50% x 60% x 60% of the box), ct-isd2 (ImageSampleDistance 2: rays on
// every second pixel in each direction, upscaled), ct-stack1/2/4/8 (issue 16: the CT repeated
// 1, 2, 4, 8 times along z in memory, 512x512x2152 at 8: ours bricks beyond
// GL_MAX_3D_TEXTURE_SIZE on its own, VTK's GPU mapper gets z partitions by hand), ct-beyond4
// (issue 16's "Done when": the CT reduced 4x in plane, each voxel the mean of 4x4, and stacked
// along z to whole copies of at least 4x GL_MAX_3D_TEXTURE_SIZE, asked of the OpenGL
// implementation through a probe window: 128x128x8339 and 273 MB on llvmpipe).
// Properties: composite with a CT bone look, shaded: the same lit by the headlight, iso: an
// opaque shaded bone isosurface at 300 HU, MIP with a grey ramp, MinIP with a grey ramp over a
// 20%-thick coronal slab (two clip planes: MinIP of a whole volume surrounded by air is air).
// Every function spans the data range end to end, where VTK's tables and ours coincide, and no
// mapper uses our window, so all three classify the same way.
//
// Per step (in units of the smallest voxel spacing): one untimed warm-up frame, then N frames at
// size x size with the camera turning 2 degrees per frame, each Render() + WaitForCompletion()
// (glFinish); the median and minimum. Error: one frame at ref-size x ref-size from the first
// camera, scored with vtkMedVisImageMetrics against vtkMedVisReferenceRaycaster at the same size
// (cached in --ref-cache, computed by the first run that needs it): RMSE and maximum error over
// the footprint, in 8-bit steps.
// Work counts (the cost model; --no-count leaves them out): one more untimed frame per step at
// size x size from the first camera. Ours draws it with SetWorkCounting(true), its instrumented
// shader variant, and reports the six WorkCounters (count_kind "counted"); the timed frames are
// never instrumented. VTK's mappers cannot be instrumented: a hidden vtkMedVisRaycastMapper on
// the same volume, property, clip planes and camera in the same window, without empty-space
// skipping, at the same step and with VTK's early-ray-termination threshold, marches what VTK's
// GPU mapper marches (count_kind "full-march-estimate"; for the CPU mapper an upper bound, its
// space leaping being invisible to us). The counting frames of all steps come after every timed
// and error frame of the process (and before the window changes), so that neither the counting
// buffer nor the hidden mapper's textures show in a row's GPU bytes or peak RSS. A counter the
// mapper does not report (-1) leaves its CSV cell empty.
// --window-latency N: N window changes at a step of one voxel, each timed from the change to the
// finished frame; ours by SetWindow, VTK's GPU mapper by rebuilding its functions over the new
// window. --latency-only skips the frame timings.
// --interactive (instead of the steps): the render window asks for 10 frames per second
// (SetDesiredUpdateRate(10)) and each mapper adjusts itself (AutoAdjustSampleDistances on: ours
// and VTK's GPU mapper lengthen the step from one smallest voxel spacing, VTK's CPU mapper casts
// fewer rays, ImageSampleDistance); the camera turns 2 degrees per frame at size x size, 10
// untimed frames to let the adjustment settle, then N timed frames. The last frame is at the
// first camera; it is read back and scored against the reference at size x size (same cache).
// The row (kind "interactive") gives in column lod what the mapper chose for that last frame:
// ours GetLastSampleDistanceFactor(), VTK's GPU mapper the factor on its sample distance
// (1 / ReductionFactor), VTK's CPU mapper its ImageSampleDistance.
// --expect-window egl|x: fail unless vtkRenderWindow::New() gave that window (the EGL window of
// MedVis::RenderingEGL, which its factory hands out with DISPLAY unset, or VTK's X window). The
// window's class is printed on stderr and its kind written in column window.
//
// first_frame_ms: the process's first frame (untimed otherwise: the warm-up frame of the first
// step, or the first interactive frame), Render() + WaitForCompletion() after the input was set:
// the volume's upload (for ours the bricks' too), the shader build and one frame; the same in
// every row of the process. Upload and build alone: first_frame_ms minus a frame's time.
// peak_rss_mb: ru_maxrss of the process after the row's frames (one process per scene and
// mapper in bench/perf.sh, so that a row's peak is its own).
//
// Output: one CSV line per step on stdout (header with --header), diagnostics on stderr.
#include "MedVisTestHelpers.h" // CaptureWindow: the tests' own read-back (Testing/Cxx)
#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkContourValues.h"
#include "vtkFixedPointVolumeRayCastMapper.h"
#include "vtkGPUVolumeRayCastMapper.h"
#include "vtkImageData.h"
#include "vtkImageShiftScale.h"
#include "vtkMedVisDICOMSeriesReader.h"
#include "vtkMedVisHeadPhantomSource.h"
#include "vtkMedVisImageMetrics.h"
#include "vtkMedVisRaycastMapper.h"
#include "vtkMedVisReferenceRaycaster.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLGPUVolumeRayCastMapper.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPlane.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkTextureObject.h"
#include "vtkUnsignedCharArray.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtkXMLImageDataReader.h"
#include "vtkXMLImageDataWriter.h"

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

namespace
{
struct Options
{
  std::string Scene = "phantom128";
  std::string Data;
  std::string Mapper = "medvis";
  std::string Mode = "composite";
  std::vector<double> Steps = { 0.5, 1.0, 2.0 };
  int Frames = 5;
  int Size = 812;
  int RefSize = 406;
  std::string RefCache = ".";
  int WindowLatency = 0;
  bool Skipping = true;
  bool Proxy = true;   // the brick proxy (ProxyGeometry), with skipping
  bool Jitter = false; // ours with jittered ray starts (UseJittering)
  int BrickSize = 0;   // 0: the mapper's default
  bool Header = false;
  bool LatencyOnly = false;
  bool Count = true;        // --no-count: no work-counting frame
  bool Interactive = false; // --interactive: the 10 fps run instead of the steps
  std::string ExpectWindow; // --expect-window egl|x
};

// VTK's GPU mapper as vtkGPUVolumeRayCastMapper::New() makes it (the OpenGL2 implementation),
// with one read-only accessor: the factor it divides its sample distance by while adjusting
// itself to the allocated render time (protected in VTK 9.1, vtkOpenGLGPUVolumeRayCastMapper.h:281
// "double ReductionFactor;"; applied in vtkOpenGLGPUVolumeRayCastMapper.cxx:1507-1509,
// "this->ActualSampleDistance /= static_cast<GLfloat>(this->Parent->ReductionFactor);").
class ProbedGPUMapper : public vtkOpenGLGPUVolumeRayCastMapper
{
public:
  static ProbedGPUMapper* New();
  vtkTypeMacro(ProbedGPUMapper, vtkOpenGLGPUVolumeRayCastMapper);
  double GetReductionFactor() const { return this->ReductionFactor; }

protected:
  ProbedGPUMapper() = default;
  ~ProbedGPUMapper() override = default;

private:
  ProbedGPUMapper(const ProbedGPUMapper&) = delete;
  void operator=(const ProbedGPUMapper&) = delete;
};
vtkStandardNewMacro(ProbedGPUMapper);

// One CSV row of kind frame or interactive (the columns of --header).
struct Row
{
  double StepVoxels = 0.0;
  double MedianMs = 0.0, MinMs = 0.0;
  int RefSize = 0;
  double RMSE = 0.0, MaxErr = 0.0;
  long long Footprint = 0, GPUBytes = -1, TextureBytes = -1;
  double RSS = 0.0;
  std::string Kind = "frame";
  long long Work[vtkMedVisRaycastMapper::WORK_COUNTER_COUNT] = { -1, -1, -1, -1, -1, -1 };
  std::string CountKind; // empty: not counted
  double LOD = -1.0;     // interactive rows only
};

int Usage(const char* why)
{
  std::fprintf(stderr,
    "perf: %s\nusage: perf --scene NAME [--data DIR] --mapper medvis|vtkgpu|vtkcpu "
    "--mode composite|shaded|iso|mip|minip [--steps a,b,..] [--frames N] [--size W] "
    "[--ref-size W] [--ref-cache DIR] [--window-latency N] [--latency-only] [--no-skipping] "
    "[--no-proxy] "
    "[--brick N] [--no-count] [--interactive] [--expect-window egl|x] [--header]\n",
    why);
  return 2;
}

double Seconds(std::chrono::steady_clock::time_point a, std::chrono::steady_clock::time_point b)
{
  return std::chrono::duration<double>(b - a).count();
}

double Median(std::vector<double> v)
{
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n == 0 ? 0.0 : (n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]));
}

// The real CT or one of its issue-15 variants (ct-*).
bool IsCT(const std::string& scene)
{
  return scene == "ct" || scene.rfind("ct-", 0) == 0;
}

// The scene's volume: the phantom as bytes at the paper's sizes, or the real CT in HU.
vtkSmartPointer<vtkImageData> LoadScene(const Options& o, double& valueOfHU0, double& perHU)
{
  int dims[3] = { 0, 0, 0 };
  if (IsCT(o.Scene))
  {
    vtkNew<vtkMedVisDICOMSeriesReader> reader;
    reader->SetDirectoryName((o.Data + "/ct-wholebody-tcga-thca").c_str());
    reader->Update();
    if (reader->GetErrorCode() != 0 || !reader->GetOutput() ||
      reader->GetOutput()->GetNumberOfPoints() == 0)
    {
      return nullptr;
    }
    valueOfHU0 = 0.0;
    perHU = 1.0;
    auto image = vtkSmartPointer<vtkImageData>::New();
    image->ShallowCopy(reader->GetOutput());
    return image;
  }
  if (o.Scene == "phantom128")
    dims[0] = dims[1] = dims[2] = 128;
  else if (o.Scene == "phantom256")
    dims[0] = dims[1] = dims[2] = 256;
  else if (o.Scene == "phantom512x128")
    dims[0] = dims[1] = 512, dims[2] = 128;
  else if (o.Scene == "phantom512x256")
    dims[0] = dims[1] = 512, dims[2] = 256;
  else if (o.Scene == "phantom512x460")
    dims[0] = dims[1] = 512, dims[2] = 460;
  else
    return nullptr;
  vtkNew<vtkMedVisHeadPhantomSource> phantom;
  phantom->SetDimensions(dims);
  phantom->SetSupersampling(1);
  // Bytes as the paper's data: (HU + 1000) / 8, air 0, bone 250.
  vtkNew<vtkImageShiftScale> toBytes;
  toBytes->SetInputConnection(phantom->GetOutputPort());
  toBytes->SetShift(1000.0);
  toBytes->SetScale(1.0 / 8.0);
  toBytes->SetOutputScalarTypeToUnsignedChar();
  toBytes->ClampOverflowOn();
  toBytes->Update();
  valueOfHU0 = 125.0;
  perHU = 1.0 / 8.0;
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->ShallowCopy(toBytes->GetOutput());
  return image;
}

// Functions given in HU, mapped to the data's values and extended to the data range.
void MakeProperty(const Options& o, double hu0, double perHU, const double range[2],
  vtkVolumeProperty* property, double windowHU[2])
{
  auto v = [&](double hu) { return hu0 + perHU * hu; };
  vtkNew<vtkColorTransferFunction> color;
  vtkNew<vtkPiecewiseFunction> opacity;
  struct Point
  {
    double HU, R, G, B, A;
  };
  std::vector<Point> points;
  if (o.Mode == "composite" || o.Mode == "shaded" || o.Mode == "iso")
  {
    // Bone: soft tissue invisible, cancellous bone faint and warm, cortical bone ivory.
    points = { { 120, 0.55, 0.25, 0.15, 0.0 }, { 250, 0.85, 0.55, 0.35, 0.12 },
      { 500, 0.95, 0.85, 0.65, 0.45 }, { 1000, 1.0, 1.0, 0.92, 0.75 } };
    windowHU[0] = 120;
    windowHU[1] = 1000;
  }
  else if (o.Mode == "mip")
  {
    points = { { -200, 0, 0, 0, 1 }, { 1200, 1, 1, 1, 1 } };
    windowHU[0] = -200;
    windowHU[1] = 1200;
  }
  else
  {
    points = { { -1000, 0, 0, 0, 1 }, { 100, 1, 1, 1, 1 } };
    windowHU[0] = -1000;
    windowHU[1] = 100;
  }
  const Point& first = points.front();
  const Point& last = points.back();
  if (v(first.HU) > range[0])
  {
    color->AddRGBPoint(range[0], first.R, first.G, first.B);
    opacity->AddPoint(range[0], first.A);
  }
  for (const Point& p : points)
  {
    color->AddRGBPoint(v(p.HU), p.R, p.G, p.B);
    opacity->AddPoint(v(p.HU), p.A);
  }
  if (v(last.HU) < range[1])
  {
    color->AddRGBPoint(range[1], last.R, last.G, last.B);
    opacity->AddPoint(range[1], last.A);
  }
  property->SetColor(color);
  property->SetScalarOpacity(opacity);
  property->SetInterpolationTypeToLinear();
  property->SetScalarOpacityUnitDistance(2.0);
  if (o.Mode == "shaded" || o.Mode == "iso")
  {
    property->ShadeOn();
    property->SetAmbient(0.2);
    property->SetDiffuse(0.7);
    property->SetSpecular(0.3);
    property->SetSpecularPower(20.0);
  }
  if (o.Mode == "iso")
  {
    // An opaque bone surface at 300 HU.
    vtkPiecewiseFunction* a = property->GetScalarOpacity();
    a->RemoveAllPoints();
    a->AddPoint(range[0], 1.0);
    a->AddPoint(range[1], 1.0);
    property->GetIsoSurfaceValues()->SetValue(0, v(300.0));
  }
}

// ---- Issue 15's variants of the CT (ct-*) -------------------------------------------------------
// The label map of ct-labels: thresholds on HU (see the scene list at the top).
vtkSmartPointer<vtkImageData> MakeLabels(vtkImageData* ct)
{
  auto labels = vtkSmartPointer<vtkImageData>::New();
  labels->CopyStructure(ct);
  labels->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  vtkDataArray* hu = ct->GetPointData()->GetScalars();
  auto* out = static_cast<unsigned char*>(labels->GetScalarPointer());
  const vtkIdType n = ct->GetNumberOfPoints();
  for (vtkIdType i = 0; i < n; ++i)
  {
    const double v = hu->GetTuple1(i);
    out[i] = v >= 200.0 ? 1 : (v >= -200.0 ? 2 : (v >= -950.0 ? 3 : 0));
  }
  return labels;
}

// ct-comp2: the CT and its left-right mirror image as two int16 components.
vtkSmartPointer<vtkImageData> MakeTwoComponents(vtkImageData* ct)
{
  int dims[3];
  ct->GetDimensions(dims);
  auto two = vtkSmartPointer<vtkImageData>::New();
  two->CopyStructure(ct);
  two->AllocateScalars(VTK_SHORT, 2);
  vtkDataArray* hu = ct->GetPointData()->GetScalars();
  auto* out = static_cast<short*>(two->GetScalarPointer());
  for (vtkIdType k = 0; k < dims[2]; ++k)
    for (vtkIdType j = 0; j < dims[1]; ++j)
      for (vtkIdType i = 0; i < dims[0]; ++i)
      {
        const vtkIdType row = (k * dims[1] + j) * dims[0];
        out[2 * (row + i)] = static_cast<short>(hu->GetTuple1(row + i));
        out[2 * (row + i) + 1] = static_cast<short>(hu->GetTuple1(row + dims[0] - 1 - i));
      }
  return two;
}

// ct-comp4: RGBA bytes, RGB the colour `color` gives the voxel's HU, A = (HU + 1000) / 8.
vtkSmartPointer<vtkImageData> MakeRGBA(vtkImageData* ct, vtkColorTransferFunction* color)
{
  auto rgba = vtkSmartPointer<vtkImageData>::New();
  rgba->CopyStructure(ct);
  rgba->AllocateScalars(VTK_UNSIGNED_CHAR, 4);
  vtkDataArray* hu = ct->GetPointData()->GetScalars();
  auto* out = static_cast<unsigned char*>(rgba->GetScalarPointer());
  const vtkIdType n = ct->GetNumberOfPoints();
  auto byte = [](double x)
  { return static_cast<unsigned char>(std::min(255.0, std::max(0.0, x))); };
  for (vtkIdType i = 0; i < n; ++i)
  {
    const double v = hu->GetTuple1(i);
    double c[3];
    color->GetColor(v, c);
    out[4 * i] = byte(255.0 * c[0] + 0.5);
    out[4 * i + 1] = byte(255.0 * c[1] + 0.5);
    out[4 * i + 2] = byte(255.0 * c[2] + 0.5);
    out[4 * i + 3] = byte((v + 1000.0) / 8.0 + 0.5);
  }
  return rgba;
}

// The functions of `property` (component 0, HU) copied with a colour tint, for another
// component or a label.
void CopyFunctions(vtkVolumeProperty* from, double tint[3], vtkColorTransferFunction* color,
  vtkPiecewiseFunction* opacity, double (*x)(double) = nullptr)
{
  vtkColorTransferFunction* c = from->GetRGBTransferFunction();
  vtkPiecewiseFunction* a = from->GetScalarOpacity();
  double node[6];
  for (int i = 0; i < c->GetSize(); ++i)
  {
    c->GetNodeValue(i, node);
    color->AddRGBPoint(
      x ? x(node[0]) : node[0], node[1] * tint[0], node[2] * tint[1], node[3] * tint[2]);
  }
  for (int i = 0; i < a->GetSize(); ++i)
  {
    a->GetNodeValue(i, node);
    opacity->AddPoint(x ? x(node[0]) : node[0], node[1]);
  }
}

// The variant's data, property and mapper settings (both mappers take them through the same
// vtkGPUVolumeRayCastMapper API). Returns false for an unknown variant. `image` may be replaced.
struct Variant
{
  vtkSmartPointer<vtkImageData> Mask; // ct-labels
  bool Crop = false;                  // ct-crop
  double CropPlanes[6] = { 0, 0, 0, 0, 0, 0 };
  float ImageSampleDistance = 1.0f; // ct-isd2
  int Partitions = 0;               // ct-stackN: VTK's GPU mapper's z partitions (by hand)
};

// GL_MAX_3D_TEXTURE_SIZE of the OpenGL implementation the benchmark's windows get (a probe
// window of its own, rendered once: a context to ask).
int MaximumTextureSize3D()
{
  vtkNew<vtkRenderWindow> probe;
  probe->SetOffScreenRendering(1);
  probe->SetMultiSamples(0);
  probe->SetSize(16, 16);
  vtkNew<vtkRenderer> renderer;
  probe->AddRenderer(renderer);
  probe->Render();
  const int max3D =
    vtkTextureObject::GetMaximumTextureSize3D(vtkOpenGLRenderWindow::SafeDownCast(probe));
  probe->Finalize();
  return max3D;
}

bool MakeVariant(const std::string& scene, vtkSmartPointer<vtkImageData>& image,
  vtkVolumeProperty* property, Variant& v)
{
  if (scene == "ct" || scene == "ct-base")
  {
    return true;
  }
  if (scene == "ct-labels")
  {
    // What the label machinery costs: every label keeps the bone look's opacity (the same
    // visible samples as ct-base), bone tinted ivory, soft tissue red, the lungs hidden (the bone
    // look shows nothing there either).
    v.Mask = MakeLabels(image);
    double ivory[3] = { 1.0, 1.0, 0.85 };
    double red[3] = { 1.0, 0.55, 0.5 };
    double none[3] = { 1.0, 1.0, 1.0 };
    vtkNew<vtkColorTransferFunction> boneColor, softColor, lungColor;
    vtkNew<vtkPiecewiseFunction> boneOpacity, softOpacity, lungOpacity;
    CopyFunctions(property, ivory, boneColor, boneOpacity);
    CopyFunctions(property, red, softColor, softOpacity);
    CopyFunctions(property, none, lungColor, lungOpacity);
    property->SetLabelColor(1, boneColor);
    property->SetLabelScalarOpacity(1, boneOpacity);
    property->SetLabelColor(2, softColor);
    property->SetLabelScalarOpacity(2, softOpacity);
    property->SetLabelColor(3, lungColor);
    property->SetLabelScalarOpacity(3, lungOpacity);
    return true;
  }
  if (scene == "ct-labels-lungs")
  {
    // Labels that change the picture: soft tissue hidden, the lungs a faint blue haze (rays no
    // longer stop early in the chest: several times the samples of ct-base).
    v.Mask = MakeLabels(image);
    double white[3] = { 1.0, 1.0, 1.0 };
    vtkNew<vtkColorTransferFunction> boneColor;
    vtkNew<vtkPiecewiseFunction> boneOpacity;
    CopyFunctions(property, white, boneColor, boneOpacity);
    property->SetLabelColor(1, boneColor);
    property->SetLabelScalarOpacity(1, boneOpacity);
    vtkNew<vtkColorTransferFunction> softColor;
    vtkNew<vtkPiecewiseFunction> softOpacity;
    softColor->AddRGBPoint(-1000.0, 0.8, 0.4, 0.3);
    softOpacity->AddPoint(-1000.0, 0.0); // hidden
    property->SetLabelColor(2, softColor);
    property->SetLabelScalarOpacity(2, softOpacity);
    vtkNew<vtkColorTransferFunction> lungColor;
    vtkNew<vtkPiecewiseFunction> lungOpacity;
    lungColor->AddRGBPoint(-950.0, 0.3, 0.5, 1.0);
    lungColor->AddRGBPoint(-200.0, 0.3, 0.5, 1.0);
    lungOpacity->AddPoint(-950.0, 0.0);
    lungOpacity->AddPoint(-700.0, 0.03);
    lungOpacity->AddPoint(-200.0, 0.0);
    property->SetLabelColor(3, lungColor);
    property->SetLabelScalarOpacity(3, lungOpacity);
    return true;
  }
  if (scene == "ct-comp2")
  {
    image = MakeTwoComponents(image);
    double blue[3] = { 0.5, 0.7, 1.0 };
    vtkNew<vtkColorTransferFunction> color;
    vtkNew<vtkPiecewiseFunction> opacity;
    CopyFunctions(property, blue, color, opacity);
    property->IndependentComponentsOn();
    property->SetColor(1, color);
    property->SetScalarOpacity(1, opacity);
    property->SetScalarOpacityUnitDistance(1, property->GetScalarOpacityUnitDistance(0));
    return true;
  }
  if (scene == "ct-comp4")
  {
    image = MakeRGBA(image, property->GetRGBTransferFunction());
    double white[3] = { 1.0, 1.0, 1.0 };
    vtkNew<vtkColorTransferFunction> color;
    vtkNew<vtkPiecewiseFunction> opacity;
    CopyFunctions(property, white, color, opacity,
      [](double hu) { return std::min(255.0, std::max(0.0, (hu + 1000.0) / 8.0)); });
    property->IndependentComponentsOff();
    property->SetColor(color);
    property->SetScalarOpacity(opacity);
    return true;
  }
  if (scene == "ct-crop")
  {
    double b[6];
    image->GetBounds(b);
    const double f[6] = { 0.25, 0.75, 0.2, 0.8, 0.3, 0.9 };
    for (int i = 0; i < 6; ++i)
    {
      const int axis = i / 2;
      v.CropPlanes[i] = b[2 * axis] + f[i] * (b[2 * axis + 1] - b[2 * axis]);
    }
    v.Crop = true;
    return true;
  }
  if (scene == "ct-isd2")
  {
    v.ImageSampleDistance = 2.0f;
    return true;
  }
  // ct-stack1, 2, 4, 8: the CT stacked along z. Ours bricks on its own beyond
  // GL_MAX_3D_TEXTURE_SIZE; VTK's GPU mapper gets ceil(z / 2048) partitions by hand (it refuses
  // larger textures), plus one so that no partition is at the limit.
  // ct-beyond4: the CT reduced 4x in plane and stacked along z to whole copies of at least 4x
  // the GL limit; VTK's GPU mapper gets z partitions of less than the limit by hand.
  if (scene == "ct-beyond4")
  {
    const int max3D = MaximumTextureSize3D();
    int d[3];
    image->GetDimensions(d);
    const int copies = (4 * max3D + d[2] - 1) / d[2];
    if (max3D <= 0 || copies * d[2] > (1 << 16))
    {
      std::fprintf(stderr,
        "perf: ct-beyond4: GL_MAX_3D_TEXTURE_SIZE = %d, 4x that is beyond the "
        "2^16 voxels an axis may have\n",
        max3D);
      return false;
    }
    // Reduced 4x in plane (each voxel the mean of 4x4) and repeated along z.
    image = medvistest::ShrinkStack(image, 4, copies);
    if (!image)
    {
      std::fprintf(stderr, "perf: ct-beyond4: not enough memory for the stacked volume\n");
      return false;
    }
    double centre[3], origin[3];
    image->GetCenter(centre);
    image->GetOrigin(origin);
    image->SetOrigin(origin[0] - centre[0], origin[1] - centre[1], origin[2] - centre[2]);
    image->GetDimensions(d);
    v.Partitions = d[2] / max3D + 1;
    std::fprintf(stderr,
      "ct-beyond4: GL_MAX_3D_TEXTURE_SIZE = %d, %dx%dx%d (%.2fx the limit), "
      "VTK's GPU mapper in %d z partitions\n",
      max3D, d[0], d[1], d[2], static_cast<double>(d[2]) / max3D, v.Partitions);
    return true;
  }
  if (scene.rfind("ct-stack", 0) == 0)
  {
    const int n = std::atoi(scene.c_str() + 8);
    if (n < 1 || n > 16)
    {
      return false;
    }
    image = medvistest::ShrinkStack(image, 1, n);
    if (!image)
    {
      std::fprintf(stderr, "perf: %s: not enough memory for the stacked volume\n", scene.c_str());
      return false;
    }
    // Centred on the world origin again, as every scene (the camera helpers look there).
    double centre[3], origin[3];
    image->GetCenter(centre);
    image->GetOrigin(origin);
    image->SetOrigin(origin[0] - centre[0], origin[1] - centre[1], origin[2] - centre[2]);
    int d[3];
    image->GetDimensions(d);
    v.Partitions = d[2] > 2048 ? d[2] / 2048 + 1 : 0;
    return true;
  }
  return false;
}

// The variant's mapper settings, the same calls on ours and on VTK's GPU mapper.
template <typename Mapper>
void ApplyVariant(const Variant& v, Mapper* m)
{
  if (v.Mask)
  {
    m->SetMaskInput(v.Mask);
    m->SetMaskTypeToLabelMap();
  }
  if (v.Crop)
  {
    m->CroppingOn();
    m->SetCroppingRegionPlanes(const_cast<double*>(v.CropPlanes));
    m->SetCroppingRegionFlagsToSubVolume();
  }
  m->SetImageSampleDistance(v.ImageSampleDistance);
  if constexpr (std::is_base_of<vtkOpenGLGPUVolumeRayCastMapper, Mapper>::value)
  {
    if (v.Partitions > 1)
    {
      m->SetPartitions(1, 1, static_cast<unsigned short>(v.Partitions));
    }
  }
}

// Rebuilds the property's functions so that [lo, hi] (data values) takes the place of the
// functions' own window [w0, w1]: what a VTK application does for a window change.
void RewindowProperty(vtkVolumeProperty* property, vtkVolumeProperty* original, double w0,
  double w1, double lo, double hi)
{
  auto map = [&](double x) { return lo + (x - w0) / (w1 - w0) * (hi - lo); };
  vtkColorTransferFunction* srcC = original->GetRGBTransferFunction();
  vtkPiecewiseFunction* srcO = original->GetScalarOpacity();
  vtkColorTransferFunction* dstC = property->GetRGBTransferFunction();
  vtkPiecewiseFunction* dstO = property->GetScalarOpacity();
  dstC->RemoveAllPoints();
  dstO->RemoveAllPoints();
  double node[6];
  for (int i = 0; i < srcC->GetSize(); ++i)
  {
    srcC->GetNodeValue(i, node);
    dstC->AddRGBPoint(map(node[0]), node[1], node[2], node[3]);
  }
  for (int i = 0; i < srcO->GetSize(); ++i)
  {
    srcO->GetNodeValue(i, node);
    dstO->AddPoint(map(node[0]), node[1]);
  }
}

void PlaceCamera(vtkRenderer* renderer, double azimuth)
{
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(0.0, 0.0, 0.0);
  camera->SetPosition(0.0, -1.0, 0.0);
  camera->SetViewUp(0.0, 0.0, 1.0);
  camera->Azimuth(-20.0 + azimuth);
  camera->Elevation(10.0);
  renderer->ResetCamera();
  camera->Zoom(1.3);
}

// The reference image for the renderer's current camera at size x size (the window must be at
// that size): read from the cache (--ref-cache, named scene-mode-size.vti, for the first camera)
// or computed by vtkMedVisReferenceRaycaster and written there.
vtkSmartPointer<vtkImageData> Reference(
  const Options& o, vtkRenderer* renderer, vtkVolume* volume, int size)
{
  const std::string cacheFile =
    o.RefCache + "/" + o.Scene + "-" + o.Mode + "-" + std::to_string(size) + ".vti";
  {
    std::ifstream probe(cacheFile);
    if (probe.good())
    {
      vtkNew<vtkXMLImageDataReader> reader;
      reader->SetFileName(cacheFile.c_str());
      reader->Update();
      vtkSmartPointer<vtkImageData> cached = reader->GetOutput();
      int dims[3] = { 0, 0, 0 };
      if (cached)
      {
        cached->GetDimensions(dims);
      }
      if (dims[0] == size && dims[1] == size)
      {
        return cached;
      }
      std::fprintf(stderr, "perf: ignoring %s (not %dx%d); computing it again\n", cacheFile.c_str(),
        size, size);
    }
  }
  vtkNew<vtkMedVisReferenceRaycaster> raycaster;
  raycaster->SetRenderer(renderer);
  raycaster->SetVolume(volume);
  raycaster->SetStepsPerVoxel(8);
  const auto t0 = std::chrono::steady_clock::now();
  if (!raycaster->Render())
  {
    std::fprintf(stderr, "perf: the reference raycaster failed\n");
    return nullptr;
  }
  std::fprintf(stderr, "reference %s %s %dx%d: %.1f s\n", o.Scene.c_str(), o.Mode.c_str(), size,
    size, Seconds(t0, std::chrono::steady_clock::now()));
  auto reference = vtkSmartPointer<vtkImageData>::New();
  reference->DeepCopy(raycaster->GetOutput());
  // Written under a temporary name and renamed: a killed run leaves no half-written cache.
  vtkNew<vtkXMLImageDataWriter> writer;
  writer->SetInputData(reference);
  const std::string partial = cacheFile + ".partial";
  writer->SetFileName(partial.c_str());
  if (writer->Write())
  {
    std::rename(partial.c_str(), cacheFile.c_str());
  }
  return reference;
}

// The six work counters of the mapper's last frame, -1 where it reports none.
bool ReadWorkCounts(vtkMedVisRaycastMapper* m, Row& row, const char* kind)
{
  bool any = false;
  for (int c = 0; c < vtkMedVisRaycastMapper::WORK_COUNTER_COUNT; ++c)
  {
    row.Work[c] = static_cast<long long>(m->GetLastWorkCount(c));
    any = any || row.Work[c] >= 0;
  }
  row.CountKind = any ? kind : "";
  return any;
}

std::string Cell(long long v)
{
  return v < 0 ? std::string() : std::to_string(v);
}
}

int main(int argc, char* argv[])
{
  Options o;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    auto next = [&]() -> const char* { return i + 1 < argc ? argv[++i] : nullptr; };
    const char* v = nullptr;
    if (a == "--header")
      o.Header = true;
    else if (a == "--no-skipping")
      o.Skipping = false;
    else if (a == "--no-proxy")
      o.Proxy = false;
    else if (a == "--jitter")
      o.Jitter = true;
    else if (a == "--latency-only")
      o.LatencyOnly = true;
    else if (a == "--no-count")
      o.Count = false;
    else if (a == "--interactive")
      o.Interactive = true;
    else if (!(v = next()))
      return Usage(("missing value for " + a).c_str());
    else if (a == "--scene")
      o.Scene = v;
    else if (a == "--data")
      o.Data = v;
    else if (a == "--mapper")
      o.Mapper = v;
    else if (a == "--mode")
      o.Mode = v;
    else if (a == "--frames")
      o.Frames = std::atoi(v);
    else if (a == "--size")
      o.Size = std::atoi(v);
    else if (a == "--ref-size")
      o.RefSize = std::atoi(v);
    else if (a == "--ref-cache")
      o.RefCache = v;
    else if (a == "--brick")
      o.BrickSize = std::atoi(v);
    else if (a == "--window-latency")
      o.WindowLatency = std::atoi(v);
    else if (a == "--expect-window")
      o.ExpectWindow = v;
    else if (a == "--steps")
    {
      o.Steps.clear();
      std::stringstream ss(v);
      std::string item;
      while (std::getline(ss, item, ','))
        o.Steps.push_back(std::atof(item.c_str()));
    }
    else
      return Usage(("unknown option " + a).c_str());
  }
  if (o.Header)
  {
    std::printf("scene,dims,type,mapper,mode,skipping,step_voxels,size,frames,median_ms,min_ms,"
                "ref_size,rmse,max_err,footprint_px,gpu_bytes,volume_texture_bytes,voxel_bytes,"
                "peak_rss_mb,kind,uploads,fragments,rays,samples,visible_samples,bricks_visited,"
                "bricks_leapt,count_kind,lod,window,jitter,first_frame_ms\n");
    return 0;
  }
  if (o.Mode != "composite" && o.Mode != "shaded" && o.Mode != "iso" && o.Mode != "mip" &&
    o.Mode != "minip")
    return Usage("unknown mode");
  if (o.Mode == "iso" && o.Mapper == "vtkcpu")
    return Usage("vtkFixedPointVolumeRayCastMapper has no isosurface mode");
  if (o.Mapper != "medvis" && o.Mapper != "vtkgpu" && o.Mapper != "vtkcpu")
    return Usage("unknown mapper");
  if (o.Frames < 1 || o.Size < 16 || o.RefSize < 16 || o.Steps.empty())
    return Usage("bad numbers");
  for (double step : o.Steps)
  {
    if (!(step > 0.0))
      return Usage("steps must be positive numbers");
  }
  if (!o.ExpectWindow.empty() && o.ExpectWindow != "egl" && o.ExpectWindow != "x")
    return Usage("--expect-window takes egl or x");
  if (o.Interactive && (o.LatencyOnly || o.WindowLatency > 0))
    return Usage("--interactive runs alone (no --window-latency, --latency-only)");

  double hu0 = 0.0, perHU = 1.0;
  vtkSmartPointer<vtkImageData> image = LoadScene(o, hu0, perHU);
  if (!image)
  {
    std::fprintf(
      stderr, "perf: cannot load scene %s (data folder '%s')\n", o.Scene.c_str(), o.Data.c_str());
    return 1;
  }
  int dims[3];
  image->GetDimensions(dims);
  double spacing[3], range[2], center[3];
  image->GetSpacing(spacing);
  image->GetScalarRange(range);
  image->GetCenter(center);
  // Centre the data on the world origin (the camera helpers look there).
  double origin[3];
  image->GetOrigin(origin);
  image->SetOrigin(origin[0] - center[0], origin[1] - center[1], origin[2] - center[2]);
  const double minSpacing = std::min(spacing[0], std::min(spacing[1], spacing[2]));

  vtkNew<vtkVolumeProperty> property;
  double windowHU[2];
  MakeProperty(o, hu0, perHU, range, property, windowHU);
  // Issue 15's variants of the CT: their data (after the recentring: a label map shares the
  // CT's geometry), functions and mapper settings.
  Variant variant;
  if (IsCT(o.Scene) && (o.Mode != "composite" || o.Mapper == "vtkcpu" || o.Interactive) &&
    o.Scene != "ct")
    return Usage("the ct-* variants run composite, ours and VTK's GPU mapper, not --interactive");
  if (!MakeVariant(o.Scene, image, property, variant))
    return Usage("unknown scene");
  image->GetDimensions(dims); // a variant may have replaced the image (ct-stackN)
  const long long voxelBytes = static_cast<long long>(image->GetNumberOfPoints()) *
    image->GetPointData()->GetScalars()->GetNumberOfComponents() *
    image->GetPointData()->GetScalars()->GetDataTypeSize();

  vtkSmartPointer<vtkVolumeMapper> mapper;
  vtkMedVisRaycastMapper* ours = nullptr;
  ProbedGPUMapper* gpu = nullptr;
  vtkFixedPointVolumeRayCastMapper* cpu = nullptr;
  if (o.Mapper == "medvis")
  {
    auto m = vtkSmartPointer<vtkMedVisRaycastMapper>::New();
    m->AutoAdjustSampleDistancesOff();
    m->SetEmptySpaceSkipping(o.Skipping);
    m->SetProxyGeometry(o.Proxy);
    m->SetUseJittering(o.Jitter ? 1 : 0);
    if (o.BrickSize > 0)
    {
      m->SetBrickSize(o.BrickSize);
    }
    ours = m;
    mapper = m;
  }
  else if (o.Mapper == "vtkgpu")
  {
    auto m = vtkSmartPointer<ProbedGPUMapper>::New();
    m->AutoAdjustSampleDistancesOff();
    m->LockSampleDistanceToInputSpacingOff();
    gpu = m;
    mapper = m;
  }
  else
  {
    auto m = vtkSmartPointer<vtkFixedPointVolumeRayCastMapper>::New();
    m->AutoAdjustSampleDistancesOff();
    m->SetImageSampleDistance(1.0f);
    cpu = m;
    mapper = m;
  }
  mapper->SetInputData(image);
  if (ours)
    ApplyVariant(variant, ours);
  if (gpu)
    ApplyVariant(variant, gpu);
  mapper->SetBlendMode(o.Mode == "composite" || o.Mode == "shaded"
      ? vtkVolumeMapper::COMPOSITE_BLEND
      : (o.Mode == "iso" ? vtkVolumeMapper::ISOSURFACE_BLEND
                         : (o.Mode == "mip" ? vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND
                                            : vtkVolumeMapper::MINIMUM_INTENSITY_BLEND)));
  if (o.Mode == "minip")
  {
    // A coronal slab, 20% of the y extent thick, through the centre.
    const double half = 0.1 * (dims[1] - 1) * spacing[1];
    vtkNew<vtkPlane> front, back;
    front->SetOrigin(0.0, -half, 0.0);
    front->SetNormal(0.0, 1.0, 0.0);
    back->SetOrigin(0.0, half, 0.0);
    back->SetNormal(0.0, -1.0, 0.0);
    mapper->AddClippingPlane(front);
    mapper->AddClippingPlane(back);
  }

  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(property);
  vtkNew<vtkRenderer> renderer;
  renderer->AddVolume(volume);
  vtkNew<vtkRenderWindow> window;
  window->SetMultiSamples(0);
  window->SetOffScreenRendering(1);
  window->AddRenderer(renderer);
  // Which window vtkRenderWindow::New() gave: with MedVis::RenderingEGL linked and DISPLAY unset
  // our EGL window (VTK 9.4+: VTK's own), under an X server VTK's (the factory declines when
  // DISPLAY is set).
  const std::string windowClass = window->GetClassName();
  const std::string windowKind =
    (windowClass == "vtkMedVisEGLRenderWindow" || windowClass == "vtkEGLRenderWindow")
    ? "egl"
    : (windowClass == "vtkXOpenGLRenderWindow" ? "x" : windowClass);
  std::fprintf(stderr, "window: %s (%s)\n", windowClass.c_str(), windowKind.c_str());
  if (!o.ExpectWindow.empty() && o.ExpectWindow != windowKind)
  {
    std::fprintf(stderr,
      "perf: asked for the %s window but vtkRenderWindow::New() gave %s (DISPLAY %s)\n",
      o.ExpectWindow.c_str(), windowClass.c_str(),
      std::getenv("DISPLAY") ? std::getenv("DISPLAY") : "unset");
    return 1;
  }

  char typeName[32];
  std::snprintf(typeName, sizeof(typeName), "%s", image->GetScalarTypeAsString());
  auto rss = []()
  {
    struct rusage usage;
    getrusage(RUSAGE_SELF, &usage);
    return usage.ru_maxrss / 1024.0; // KiB -> MiB
  };

  double firstFrameMs = -1.0; // the process's first frame (upload, shader build, one frame)
  auto firstFrameCell = [&]()
  {
    char cell[32] = "";
    if (firstFrameMs >= 0.0)
    {
      std::snprintf(cell, sizeof(cell), "%.1f", firstFrameMs);
    }
    return std::string(cell);
  };
  // Render() + WaitForCompletion(); the first one of the process is timed (first_frame_ms).
  auto renderFrame = [&]()
  {
    const auto t0 = std::chrono::steady_clock::now();
    window->Render();
    window->WaitForCompletion();
    if (firstFrameMs < 0.0)
    {
      firstFrameMs = 1e3 * Seconds(t0, std::chrono::steady_clock::now());
    }
  };

  auto printRow = [&](const Row& r)
  {
    std::string work;
    for (long long v : r.Work)
    {
      work += Cell(v) + ",";
    }
    char lod[32] = "";
    if (r.LOD > 0.0)
    {
      std::snprintf(lod, sizeof(lod), "%.3g", r.LOD);
    }
    std::printf(
      "%s,%dx%dx%d,%s,%s,%s,%d,%g,%d,%d,%.1f,%.1f,%d,%.3f,%.1f,%lld,%lld,%lld,%lld,%.0f,%s,,"
      "%s%s,%s,%s,%s,%s\n",
      o.Scene.c_str(), dims[0], dims[1], dims[2], typeName, o.Mapper.c_str(), o.Mode.c_str(),
      ours ? (o.Skipping ? (o.Proxy ? 1 : 2) : 0) : -1, r.StepVoxels, o.Size, o.Frames, r.MedianMs,
      r.MinMs, r.RefSize, r.RMSE, r.MaxErr, r.Footprint, r.GPUBytes, r.TextureBytes, voxelBytes,
      r.RSS, r.Kind.c_str(), work.c_str(), r.CountKind.c_str(), lod, windowKind.c_str(),
      ours ? (o.Jitter ? "1" : "0") : "", firstFrameCell().c_str());
    std::fflush(stdout);
  };
  // The error of the frame now in the window against the reference for the current camera at
  // size x size (the window must be at that size).
  auto score = [&](int size, Row& r) -> bool
  {
    vtkSmartPointer<vtkImageData> shot = medvistest::CaptureWindow(window);
    vtkSmartPointer<vtkImageData> reference = Reference(o, renderer, volume, size);
    if (!reference)
    {
      return false;
    }
    vtkNew<vtkMedVisImageMetrics> metrics;
    metrics->Compare(shot, reference);
    r.RefSize = size;
    r.RMSE = metrics->GetRMSE() * 255.0;
    r.MaxErr = metrics->GetMaximumError() * 255.0;
    r.Footprint = static_cast<long long>(metrics->GetNumberOfFootprintPixels());
    // What the volume costs: the viewport-sized buffers (proxy target, depth copy) left out.
    r.GPUBytes = ours
      ? static_cast<long long>(ours->GetGPUMemoryBytes() - ours->GetViewportBufferBytes())
      : -1;
    r.TextureBytes = ours ? static_cast<long long>(ours->GetVolumeTextureBytes()) : -1;
    return true;
  };
  // The OpenGL renderer string on stderr (bench/perf.sh puts it in the report).
  auto reportRenderer = [&]()
  {
    const std::string caps = window->ReportCapabilities();
    const size_t at = caps.find("OpenGL renderer string:");
    if (at != std::string::npos)
    {
      std::fprintf(
        stderr, "renderer: %s\n", caps.substr(at + 24, caps.find('\n', at) - at - 24).c_str());
    }
  };
  const bool compositeLike = o.Mode == "composite" || o.Mode == "shaded" || o.Mode == "iso";

  // ---- Interactive frame time: 10 frames per second asked -------------------------------------
  if (o.Interactive)
  {
    // Every mapper adjusts itself; the still quality is a step of one smallest voxel spacing.
    // The allocated time reaches the volume as in an interactor's interactive render: VTK 9.1's
    // vtkRenderWindow::SetDesiredUpdateRate gives each renderer 1 / (rate * renderers)
    // (Rendering/Core/vtkRenderWindow.cxx:200, "aren->SetAllocatedRenderTime(1.0 / (rate *
    // this->Renderers->GetNumberOfItems()));") and vtkRenderer::AllocateTime shares that among
    // its props (Rendering/Core/vtkRenderer.cxx:611, "aProp->SetAllocatedRenderTime((renderTime
    // / totalTime) * this->AllocatedRenderTime, this);").
    if (ours)
    {
      // Still step: the smallest voxel spacing (AutoAdjust), lengthened by the measured GPU time.
      ours->AutoAdjustSampleDistancesOn();
    }
    if (gpu)
    {
      // VTK 9.1 with AutoAdjust: the step is the smallest world spacing divided by ReductionFactor
      // (1, 0.5, 0.2 or 0.1, from the last frame's time; vtkOpenGLGPUVolumeRayCastMapper.cxx
      // 1479-1510 and ComputeReductionFactor, 2774-2840); ImageSampleDistance stays 1.
      gpu->AutoAdjustSampleDistancesOn();
    }
    if (cpu)
    {
      // VTK 9.1 with AutoAdjust: ImageSampleDistance from the last frame's time (between 1 and
      // 10; vtkFixedPointVolumeRayCastMapper.cxx:1059-1062), and below one second allocated the
      // step becomes InteractiveSampleDistance (1066-1069), here the same one voxel.
      cpu->AutoAdjustSampleDistancesOn();
      cpu->SetSampleDistance(static_cast<float>(minSpacing));
      cpu->SetInteractiveSampleDistance(static_cast<float>(minSpacing));
    }
    window->SetDesiredUpdateRate(10.0);
    window->SetSize(o.Size, o.Size);
    const int warmUp = 10;
    const int total = warmUp + o.Frames;
    auto lodNow = [&]() -> double
    {
      if (ours)
        return ours->GetLastSampleDistanceFactor();
      if (gpu)
        return gpu->GetReductionFactor() > 0.0 ? 1.0 / gpu->GetReductionFactor() : -1.0;
      return cpu->GetImageSampleDistance();
    };
    std::vector<double> times;
    for (int f = 0; f < total; ++f)
    {
      // The last frame is at the first camera (azimuth 0), where the reference is.
      PlaceCamera(renderer, 2.0 * (f - total + 1));
      const auto t0 = std::chrono::steady_clock::now();
      renderFrame();
      const double t = Seconds(t0, std::chrono::steady_clock::now());
      if (f == 0)
      {
        reportRenderer();
      }
      if (f >= warmUp)
      {
        times.push_back(t);
      }
      std::fprintf(stderr, "interactive %s frame %d%s: %.1f ms, lod %.3g\n", o.Mapper.c_str(), f,
        f < warmUp ? " (warm-up)" : "", 1e3 * t, lodNow());
    }
    Row r;
    r.Kind = "interactive";
    r.StepVoxels = 1.0;
    r.MedianMs = 1e3 * Median(times);
    r.MinMs = 1e3 * *std::min_element(times.begin(), times.end());
    r.LOD = lodNow();
    if (ours && r.LOD <= 1.0 && r.MedianMs > 1.5 * 1e3 * volume->GetAllocatedRenderTime())
    {
      // Ours lengthens its step from the GPU time its timer query measured for the last frame;
      // a driver whose query misses the real work (llvmpipe: microseconds for frames of hundreds
      // of milliseconds) leaves it at full quality.
      std::fprintf(stderr,
        "perf: ours kept its full-quality step (factor %g) although frames took %.0f ms against "
        "%.0f ms allocated: its GPU timer query does not see the frame's time on this driver?\n",
        r.LOD, r.MedianMs, 1e3 * volume->GetAllocatedRenderTime());
    }
    if (!score(o.Size, r))
    {
      return 1;
    }
    r.RSS = rss();
    printRow(r);
    return 0;
  }

  std::vector<Row> rows;
  for (double stepVoxels : o.LatencyOnly ? std::vector<double>() : o.Steps)
  {
    const double step = stepVoxels * minSpacing;
    if (ours)
      ours->SetSampleDistance(step);
    if (gpu)
      gpu->SetSampleDistance(static_cast<float>(step));
    if (cpu)
    {
      cpu->SetSampleDistance(static_cast<float>(step));
      cpu->SetInteractiveSampleDistance(static_cast<float>(step));
    }

    // ---- Timing at size x size, camera turning --------------------------------------------
    window->SetSize(o.Size, o.Size);
    PlaceCamera(renderer, 0.0);
    renderFrame();
    if (stepVoxels == o.Steps.front())
    {
      reportRenderer();
    }
    std::vector<double> times;
    for (int f = 0; f < o.Frames; ++f)
    {
      PlaceCamera(renderer, 2.0 * (f + 1));
      const auto t0 = std::chrono::steady_clock::now();
      window->Render();
      window->WaitForCompletion();
      times.push_back(Seconds(t0, std::chrono::steady_clock::now()));
    }
    Row r;
    r.StepVoxels = stepVoxels;
    r.MedianMs = 1e3 * Median(times);
    r.MinMs = 1e3 * *std::min_element(times.begin(), times.end());

    // ---- Error at ref-size x ref-size, first camera ------------------------------------------
    window->SetSize(o.RefSize, o.RefSize);
    PlaceCamera(renderer, 0.0);
    window->Render();
    window->WaitForCompletion();
    if (!score(o.RefSize, r))
    {
      return 1;
    }
    r.RSS = rss();
    rows.push_back(r);
  }

  // ---- Work counts: one more untimed frame per step at size x size, first camera -------------
  // After every timed and error frame of the process (and before the window changes, which
  // change the window and the functions): the counting buffer and, for VTK's mappers, the hidden
  // mapper's textures would otherwise show in the GPU bytes and the peak RSS of the frame rows.
  // Ours draws its instrumented variant; the timed frames never do.
  if (ours && o.Count && !rows.empty())
  {
    window->SetSize(o.Size, o.Size);
    PlaceCamera(renderer, 0.0);
    ours->SetWorkCounting(true);
    for (Row& r : rows)
    {
      ours->SetSampleDistance(r.StepVoxels * minSpacing);
      window->Render();
      window->WaitForCompletion();
      if (!ReadWorkCounts(ours, r, "counted"))
      {
        std::fprintf(stderr, "perf: the mapper reported no work counts (-1); cells left empty\n");
      }
    }
    ours->SetWorkCounting(false);
  }
  // VTK's mappers: the full march of a hidden mapper of ours.
  if (!ours && o.Count && !rows.empty())
  {
    vtkNew<vtkMedVisRaycastMapper> counter;
    counter->SetInputData(image);
    ApplyVariant(variant, counter.GetPointer());
    counter->SetBlendMode(mapper->GetBlendMode());
    counter->SetClippingPlanes(mapper->GetClippingPlanes());
    counter->AutoAdjustSampleDistancesOff();
    counter->SetEmptySpaceSkipping(false);
    if (compositeLike)
    {
      // VTK 9.1's GPU mapper stops a ray once its opacity exceeds 1 - 1/255, in composite and
      // isosurface blending alike (Rendering/VolumeOpenGL2/vtkVolumeShaderComposer.h:2485,
      // "const float g_opacityThreshold = 1.0 - 1.0 / 255.0;", tested at 2592, "if((g_fragColor.a
      // > g_opacityThreshold) || ..."); ours tests the same way (opacity > threshold).
      counter->SetEarlyRayTerminationThreshold(1.0 - 1.0 / 255.0);
    }
    // MIP and MinIP: ours also stops a ray at a value in the table's flat end (or beyond the
    // window), which VTK does not. With any window override set, ours stops only beyond the
    // window; the functions here span the data range, so no value lies beyond it, no ray stops
    // early, and the overrides (for values beyond the window) change nothing else.
    counter->SetBelowWindowOpacity(0.0);
    counter->SetAboveWindowOpacity(0.0);
    counter->SetWorkCounting(true);
    window->SetSize(o.Size, o.Size);
    PlaceCamera(renderer, 0.0);
    volume->SetMapper(counter);
    for (Row& r : rows)
    {
      counter->SetSampleDistance(r.StepVoxels * minSpacing);
      window->Render();
      window->WaitForCompletion();
      if (!ReadWorkCounts(counter, r, "full-march-estimate"))
      {
        std::fprintf(stderr,
          "perf: the counting mapper reported no work counts (-1); cells left "
          "empty\n");
      }
    }
    volume->SetMapper(mapper);
    counter->ReleaseGraphicsResources(window);
  }
  for (const Row& r : rows)
  {
    printRow(r);
  }

  // ---- Window-change latency ------------------------------------------------------------------
  if (o.WindowLatency > 0 && (ours || gpu))
  {
    // Every mapper at the same step: 1 smallest voxel spacing.
    if (ours)
      ours->SetSampleDistance(minSpacing);
    if (gpu)
      gpu->SetSampleDistance(static_cast<float>(minSpacing));
    window->SetSize(o.Size, o.Size);
    PlaceCamera(renderer, 0.0);
    renderFrame();
    // Copies of the functions only (vtkVolumeProperty::DeepCopy would give the source property a
    // gradient-opacity function, and VTK's mapper would then compute gradients).
    vtkNew<vtkVolumeProperty> original;
    vtkNew<vtkColorTransferFunction> originalColor;
    vtkNew<vtkPiecewiseFunction> originalOpacity;
    originalColor->DeepCopy(property->GetRGBTransferFunction());
    originalOpacity->DeepCopy(property->GetScalarOpacity());
    original->SetColor(originalColor);
    original->SetScalarOpacity(originalOpacity);
    const double w0 = hu0 + perHU * windowHU[0], w1 = hu0 + perHU * windowHU[1];
    const double wMin = std::min(range[0], w0), wMax = std::max(range[1], w1);
    std::vector<double> times;
    const vtkIdType uploads =
      ours ? ours->GetVolumeUploadCount() + ours->GetTransferFunctionUploadCount() : 0;
    for (int i = 0; i < o.WindowLatency; ++i)
    {
      // Windows sliding up by 1% of the range each time, width varying.
      const double lo = w0 + 0.01 * (i + 1) * (wMax - wMin);
      const double hi = w1 + 0.015 * (i + 1) * (wMax - wMin);
      const auto t0 = std::chrono::steady_clock::now();
      if (ours)
      {
        // Our functions keep their own range; the window maps it onto [lo', hi'] such that
        // [w0, w1] lands on [lo, hi], exactly what the rebuilt functions below do.
        double fr[2] = { range[0], range[1] };
        vtkColorTransferFunction* c = property->GetRGBTransferFunction();
        c->GetRange(fr);
        const double a = (hi - lo) / (w1 - w0);
        ours->SetWindow(lo + (fr[0] - w0) * a, lo + (fr[1] - w0) * a);
      }
      else
      {
        RewindowProperty(property, original, w0, w1, lo, hi);
      }
      window->Render();
      window->WaitForCompletion();
      times.push_back(Seconds(t0, std::chrono::steady_clock::now()));
    }
    const long long uploadsAfter =
      ours ? ours->GetVolumeUploadCount() + ours->GetTransferFunctionUploadCount() : 0;
    std::printf(
      "%s,%dx%dx%d,%s,%s,%s,%d,%g,%d,%d,%.1f,%.1f,,,,,,,%lld,%.0f,window,%lld,,,,,,,,,%s,%s,%s\n",
      o.Scene.c_str(), dims[0], dims[1], dims[2], typeName, o.Mapper.c_str(), o.Mode.c_str(),
      ours ? (o.Skipping ? (o.Proxy ? 1 : 2) : 0) : -1, 1.0, o.Size, o.WindowLatency,
      1e3 * Median(times), 1e3 * *std::min_element(times.begin(), times.end()), voxelBytes, rss(),
      ours ? static_cast<long long>(uploadsAfter - uploads) : -1LL, windowKind.c_str(),
      ours ? (o.Jitter ? "1" : "0") : "", firstFrameCell().c_str());
  }

  return 0;
}

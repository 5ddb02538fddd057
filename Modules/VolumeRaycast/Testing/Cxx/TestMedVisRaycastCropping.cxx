// Cropping and the slice blend mode (issue 15, items 3 and 4):
//  - the CPU definition (medvis::CropSegments: VTK's region numbering and presets, merging of
//    adjacent visible cells, the segment bound);
//  - every cropping preset, an arbitrary flag set, grazing rays along region planes, a camera
//    inside, cropping with clip planes (keep and cut-away) and with a volume/direction matrix,
//    and slices (oblique, axis-aligned, through a corner, windowed, nearest, with clip planes and
//    cropping, camera inside), each rendered by the mapper and by vtkMedVisReferenceRaycaster
//    and held to the stress suite's bounds (RMSE 1.5, max 12, in 8-bit steps);
//  - exact equalities: skipping and the proxy on/off give identical images with cropping, an
//    all-on crop gives the uncropped image, a cropped box renders like the cropped data
//    (vtkExtractVOI) within 1/255;
//  - moving the region planes costs no shader build and no upload;
//  - bad input: a missing or non-plane slice function is an error and draws nothing.
// One window for all (see PLATFORM.md on Xvfb).
//
//   TestMedVisRaycastCropping [-case NAME]
#include "MedVisReferenceCase.h"

#include "Private/vtkMedVisCropping.h"

#include "Private/vtkMedVisOpenGL.h"
#include "vtkContourValues.h"
#include "vtkExtractVOI.h"
#include "vtkMatrix3x3.h"
#include "vtkMedVisAnalyticPhantomSource.h"
#include "vtkMedVisHeadPhantomSource.h"
#include "vtkMedVisImageMetrics.h"
#include "vtkMedVisRaycastMapper.h"
#include "vtkMedVisReferenceRaycaster.h"
#include "vtkPlane.h"
#include "vtkSphere.h"
#include "vtkTransform.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <vector>

namespace
{
int& failures = medvistest::Failures();

using Scene = medvistest::ReferenceScene;
using medvistest::AxisView;
using medvistest::ClippingRange;
using medvistest::Head;
using medvistest::Plane;
using medvistest::Sphere;
using medvistest::View;

struct Case
{
  const char* Name;
  std::function<void(Scene&)> SetUp;
};

// For slices: every value visible, colour and opacity varying across the range.
void SliceProperty(vtkVolumeProperty* p, double lo = 0.0, double hi = 1.0)
{
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(lo, 0.1, 0.2, 0.9);
  color->AddRGBPoint(0.5 * (lo + hi), 0.9, 0.5, 0.1);
  color->AddRGBPoint(hi, 1.0, 1.0, 1.0);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(lo, 0.3);
  opacity->AddPoint(hi, 1.0);
  p->SetColor(color);
  p->SetScalarOpacity(opacity);
  p->SetInterpolationTypeToLinear();
}

void Crop(Scene& s, double x0, double x1, double y0, double y1, double z0, double z1, int flags)
{
  s.Mapper->CroppingOn();
  s.Mapper->SetCroppingRegionPlanes(x0, x1, y0, y1, z0, z1);
  s.Mapper->SetCroppingRegionFlags(flags);
}

// The default region planes on the sphere's box, off the voxel grid.
void CropDefault(Scene& s, int flags)
{
  Crop(s, 15.3, 44.1, 19.7, 40.2, 12.9, 47.6, flags);
}

void Slice(Scene& s, double ox, double oy, double oz, double nx, double ny, double nz)
{
  vtkNew<vtkPlane> plane;
  plane->SetOrigin(ox, oy, oz);
  plane->SetNormal(nx, ny, nz);
  s.Property->SetSliceFunction(plane);
  s.Mapper->SetBlendModeToSlice();
  SliceProperty(s.Property);
}

std::vector<Case> Cases()
{
  std::vector<Case> cases;
  auto add = [&](const char* name, std::function<void(Scene&)> f) {
    cases.push_back({ name, std::move(f) });
  };

  // ---- Cropping: every preset and an arbitrary set ----------------------------------------
  add("crop-subvolume", [](Scene& s) { CropDefault(s, VTK_CROP_SUBVOLUME); });
  add("crop-fence", [](Scene& s) { CropDefault(s, VTK_CROP_FENCE); });
  add("crop-inverted-fence", // visible corner columns: planes near the centre to see the ball
    [](Scene& s) { Crop(s, 27.0, 35.3, 26.2, 37.1, 12.9, 47.6, VTK_CROP_INVERTED_FENCE); });
  add("crop-cross", [](Scene& s) { CropDefault(s, VTK_CROP_CROSS); });
  add("crop-inverted-cross", [](Scene& s) { CropDefault(s, VTK_CROP_INVERTED_CROSS); });
  add("crop-arbitrary", [](Scene& s) { CropDefault(s, 0x1492822); });
  add("crop-reversed-planes", // p0 > p1 on x: VTK's test leaves the middle cell empty
    [](Scene& s) { Crop(s, 40.0, 20.0, 19.7, 40.2, 12.9, 47.6, 0x7fffffe & ~0x10); });
  add("crop-mip",
    [](Scene& s)
    {
      CropDefault(s, VTK_CROP_INVERTED_CROSS);
      s.Mapper->SetBlendModeToMaximumIntensity();
    });
  add("crop-additive",
    [](Scene& s)
    {
      CropDefault(s, VTK_CROP_FENCE);
      s.Mapper->SetBlendModeToAdditive();
      s.Property->SetScalarOpacityUnitDistance(200.0);
    });
  add("crop-average",
    [](Scene& s)
    {
      CropDefault(s, VTK_CROP_INVERTED_CROSS);
      s.Mapper->SetBlendModeToAverageIntensity();
      // The mapper's average counts samples (VTK's rule), so every segment's entry sample
      // weighs a whole step, the reference weighs by length: cropping cuts rays into short
      // segments, where that difference shows at a quarter voxel (max 17.7/255 measured). At
      // 1/16 voxel what is measured is the crop geometry.
      s.StepVoxels = 1.0 / 16;
    });
  add("crop-iso",
    [](Scene& s)
    {
      CropDefault(s, VTK_CROP_CROSS);
      s.Mapper->SetBlendModeToIsoSurface();
      s.Property->GetIsoSurfaceValues()->SetValue(0, 0.5);
    });
  add("crop-shaded-cutfaces",
    [](Scene& s)
    {
      CropDefault(s, VTK_CROP_FENCE);
      Plane(s, 31, 31, 31, 0.4, -0.7, 0.3);
      s.Property->ShadeOn();
      s.Mapper->CutFaceShadingOn();
    });
  // ---- Grazing: rays along region planes (planes on integer pixel-centre coordinates) -----
  add("crop-grazing-x",
    [](Scene& s)
    {
      AxisView(s, 0, -1);
      Crop(s, 20, 42, 20, 42, 20, 42, VTK_CROP_CROSS);
    });
  add("crop-grazing-z",
    [](Scene& s)
    {
      AxisView(s, 2, 1);
      Crop(s, 14, 40, 22, 46, 18, 44, VTK_CROP_CROSS);
    });
  add("crop-grazing-oblique", // parallel rays within a plane y = const, oblique in it
    [](Scene& s)
    {
      s.Image = Sphere();
      const double p[3] = { 31.0 - 300.0 * 0.8, 31.0, 31.0 - 300.0 * 0.6 },
                   f[3] = { 31.0, 31.0, 31.0 }, up[3] = { 0, 1, 0 };
      View(s, p, f, up, true, 40.0);
      Crop(s, 15.3, 44.1, 31.0, 40.2, 12.9, 47.6, VTK_CROP_FENCE);
    });
  // ---- Camera inside, with clip planes, with matrices -----------------------------------
  add("crop-camera-inside",
    [](Scene& s)
    {
      s.Image = Sphere();
      const double p[3] = { 31, 31, 31 }, f[3] = { 31, 80, 40 }, up[3] = { 0, 0, 1 };
      View(s, p, f, up, false, 90);
      ClippingRange(s, 0.01, 200);
      CropDefault(s, VTK_CROP_INVERTED_CROSS);
    });
  add("crop-clip-keep",
    [](Scene& s)
    {
      CropDefault(s, VTK_CROP_FENCE);
      Plane(s, 31, 31, 31, 0.4, -0.7, 0.3);
    });
  add("crop-clip-cutaway",
    [](Scene& s)
    {
      CropDefault(s, VTK_CROP_CROSS);
      Plane(s, 31, 31, 31, 1, 0, 0);
      Plane(s, 31, 31, 31, 0, -1, 0);
      Plane(s, 31, 31, 31, 0, 0, 1);
      s.Mapper->SetClippingModeToCutAway();
    });
  add("crop-clip-cutaway-noskip",
    [](Scene& s)
    {
      CropDefault(s, VTK_CROP_CROSS);
      Plane(s, 31, 31, 31, 1, 0, 0);
      Plane(s, 31, 31, 31, 0, -1, 0);
      s.Mapper->SetClippingModeToCutAway();
      s.Mapper->EmptySpaceSkippingOff();
    });
  add("crop-direction-matrix",
    [](Scene& s)
    {
      s.Image = Sphere();
      vtkNew<vtkTransform> rotation;
      rotation->RotateZ(30);
      rotation->RotateX(-20);
      vtkNew<vtkMatrix3x3> d;
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
          d->SetElement(r, c, rotation->GetMatrix()->GetElement(r, c));
      s.Image->SetDirectionMatrix(d);
      s.Image->SetOrigin(5, -3, 2);
      s.Volume->RotateY(25);
      Crop(s, 20.3, 49.1, 24.7, 45.2, 17.9, 52.6, VTK_CROP_FENCE);
    });
  add("crop-head",
    [](Scene& s)
    {
      s.Image = Head(64);
      medvistest::MakeHeadProperty(s.Property);
      s.StepVoxels = 1.0 / 16;
      double b[6];
      s.Image->GetBounds(b);
      const double c[3] = { 0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5]) };
      Crop(s, c[0] - 20, c[0] + 15, c[1] - 25, c[1] + 10, c[2] - 10, c[2] + 30, VTK_CROP_FENCE);
    });
  // ---- Slices -------------------------------------------------------------------------------
  add("slice-oblique", [](Scene& s) { Slice(s, 31, 31, 31, 0.3, -0.5, 0.8); });
  add("slice-axis-x", [](Scene& s) { Slice(s, 25.3, 31, 31, 1, 0, 0); });
  add("slice-axis-y", [](Scene& s) { Slice(s, 31, 37.6, 31, 0, 1, 0); });
  add("slice-axis-z", [](Scene& s) { Slice(s, 31, 31, 20.2, 0, 0, -1); });
  add("slice-corner", [](Scene& s) { Slice(s, 10, 10, 10, 1, 1, 1); });
  add("slice-corner-far", [](Scene& s) { Slice(s, 48, 48, 48, 1, 1, 1); });
  add("slice-head-on", // rays perpendicular to the plane
    [](Scene& s)
    {
      AxisView(s, 2, 1);
      // A quarter pixel off the integer grid: no ray lies in a face plane of the box, where
      // float and double may round a ray exactly on the face to opposite sides (the slice's
      // opacity at the data's low end shows such a tie, a translucent composite does not).
      const double* p = s.Camera->GetPosition();
      const double* f = s.Camera->GetFocalPoint();
      s.Camera->SetPosition(p[0] + 0.25, p[1] + 0.25, p[2]);
      s.Camera->SetFocalPoint(f[0] + 0.25, f[1] + 0.25, f[2]);
      Slice(s, 31, 31, 29.5, 0, 0, 1);
    });
  add("slice-nearest",
    [](Scene& s)
    {
      Slice(s, 31, 31, 31, -0.2, 0.6, 0.7);
      s.Property->SetInterpolationTypeToNearest();
    });
  add("slice-window",
    [](Scene& s)
    {
      Slice(s, 31, 31, 31, 0.3, -0.5, 0.8);
      s.Mapper->SetWindow(0.2, 0.6);
    });
  add("slice-head-window",
    [](Scene& s)
    {
      s.Image = Head(64);
      double b[6];
      s.Image->GetBounds(b);
      const double c[3] = { 0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5]) };
      Slice(s, c[0], c[1], c[2], 0.2, -0.3, 0.9);
      SliceProperty(s.Property, -1000.0, 1000.0);
      s.Mapper->SetWindowLevel(200.0, 40.0);
    });
  add("slice-clip-crop",
    [](Scene& s)
    {
      Slice(s, 31, 31, 31, 0.3, -0.5, 0.8);
      Plane(s, 31, 31, 31, 0.7, 0.2, -0.3);
      CropDefault(s, VTK_CROP_INVERTED_CROSS);
    });
  add("slice-cutaway",
    [](Scene& s)
    {
      Slice(s, 31, 31, 31, 0.3, -0.5, 0.8);
      Plane(s, 31, 31, 31, 1, 0, 0);
      Plane(s, 31, 31, 31, 0, -1, 0);
      s.Mapper->SetClippingModeToCutAway();
    });
  add("slice-camera-inside",
    [](Scene& s)
    {
      s.Image = Sphere();
      const double p[3] = { 31, 20, 31 }, f[3] = { 35, 80, 40 }, up[3] = { 0, 0, 1 };
      View(s, p, f, up, false, 90);
      ClippingRange(s, 0.01, 200);
      Slice(s, 31, 40, 31, 0.2, 1.0, -0.1);
    });
  add("slice-volume-matrix",
    [](Scene& s)
    {
      s.Volume->RotateZ(20);
      s.Volume->SetPosition(4, -2, 3);
      Slice(s, 31, 31, 31, 0.3, -0.5, 0.8);
    });
  return cases;
}

// Renders the case with the mapper and the reference and compares them; false when it fails.
bool RunCase(const Case& c, vtkRenderWindow* window, vtkRenderer* renderer)
{
  Scene s;
  const medvistest::ReferenceResult m =
    medvistest::RenderAgainstReference(c.SetUp, window, renderer, s);
  const double rmse = m.Compared ? m.RMSE : -1, maxError = m.Compared ? m.MaxError : -1;
  const long long garbage = m.Compared ? m.Garbage : -1, footprint = m.Footprint;
  // A case whose footprint is empty would compare nothing: it must show something.
  const bool passed = m.Compared && m.Drew && !m.GLError && m.Errors == 0 && garbage == 0 &&
    footprint > 50 && rmse <= s.MaxRMSE && maxError <= s.MaxError;
  std::printf("%-26s rmse %6.3f/%-4g max %6.1f/%-4g garbage %lld footprint %6lld %s\n", c.Name,
    rmse, s.MaxRMSE, maxError, s.MaxError, garbage, footprint, passed ? "ok" : "FAIL");
  std::fflush(stdout);
  if (!passed && m.Compared)
  {
    const int* at = m.Worst;
    const float* r = static_cast<float*>(m.Reference->GetScalarPointer(at[0], at[1], 0));
    std::printf("  worst pixel (%d, %d): mapper %.3f %.3f %.3f, reference %.3f %.3f %.3f %.3f\n",
      at[0], at[1], medvistest::Pixel(m.Shot, at[0], at[1], 0),
      medvistest::Pixel(m.Shot, at[0], at[1], 1), medvistest::Pixel(m.Shot, at[0], at[1], 2), r[0],
      r[1], r[2], r[3]);
  }
  if (!passed)
  {
    std::cerr << "case " << c.Name << " failed: compared " << m.Compared << ", drew " << m.Drew
              << ", GL error " << m.GLError << ", mapper errors " << m.Errors << " (" << m.LastError
              << ")\n";
  }
  return passed;
}

// ---- The CPU definition --------------------------------------------------------------------
void CheckDefinition()
{
  vtkNew<vtkMedVisRaycastMapper> mapper;
  // VTK's presets and numbering (region x + 3y + 9z, bit per region).
  mapper->SetCroppingRegionFlagsToSubVolume();
  CHECK(mapper->GetCroppingRegionFlags() == 0x2000);
  mapper->SetCroppingRegionFlagsToFence();
  CHECK(mapper->GetCroppingRegionFlags() == 0x2ebfeba);
  mapper->SetCroppingRegionFlagsToInvertedFence();
  CHECK(mapper->GetCroppingRegionFlags() == 0x5140145);
  mapper->SetCroppingRegionFlagsToCross();
  CHECK(mapper->GetCroppingRegionFlags() == 0x417410);
  mapper->SetCroppingRegionFlagsToInvertedCross();
  CHECK(mapper->GetCroppingRegionFlags() == 0x7be8bef);

  vtkNew<vtkImageData> image;
  image->SetExtent(0, 10, 0, 10, 0, 10);
  image->SetSpacing(2, 2, 2);
  image->SetOrigin(-10, 0, 0);
  mapper->CroppingOff();
  medvis::CropRegions off = medvis::CropRegionsInIndex(mapper, image);
  CHECK(!off.Enabled);
  mapper->CroppingOn();
  mapper->SetCroppingRegionPlanes(-6, 4, 4, 14, 6, 8);
  mapper->SetCroppingRegionFlagsToSubVolume();
  medvis::CropRegions crop = medvis::CropRegionsInIndex(mapper, image);
  CHECK(crop.Enabled && crop.Lo.x == 2 && crop.Hi.x == 7 && crop.Lo.y == 2 && crop.Hi.y == 7 &&
    crop.Lo.z == 3 && crop.Hi.z == 4);
  CHECK(medvis::CropRegionAt(crop, glm::dvec3(5, 5, 3.5)) == 13);
  CHECK(medvis::CropRegionAt(crop, glm::dvec3(8, 0, 3.5)) == 2 + 9);
  CHECK(medvis::CropRegionAt(crop, glm::dvec3(2, 7, 4)) == 1 + 6 + 18); // planes belong upward

  double seg[2 * medvis::CropMaxSegments];
  // Sub-volume, a ray along x through the centre cell: exactly the cell.
  int n = medvis::CropSegments(crop, glm::dvec3(0, 5, 3.5), glm::dvec3(1, 0, 0), 0, 10, seg);
  CHECK(n == 1 && seg[0] == 2 && seg[1] == 7);
  // Fence along x through the centre row: the centre cell is off, two segments.
  mapper->SetCroppingRegionFlags(0x7ffffff & ~(1 << 13));
  crop = medvis::CropRegionsInIndex(mapper, image);
  n = medvis::CropSegments(crop, glm::dvec3(0, 5, 3.5), glm::dvec3(1, 0, 0), 0, 10, seg);
  CHECK(n == 2 && seg[0] == 0 && seg[1] == 2 && seg[2] == 7 && seg[3] == 10);
  // All on: the interval itself, however many planes the ray crosses (merged).
  mapper->SetCroppingRegionFlags(0x7ffffff);
  crop = medvis::CropRegionsInIndex(mapper, image);
  n = medvis::CropSegments(crop, glm::dvec3(0, 0, 0), glm::dvec3(1, 1, 1), 0.5, 9.5, seg);
  CHECK(n == 1 && seg[0] == 0.5 && seg[1] == 9.5);
  // None on: nothing.
  mapper->SetCroppingRegionFlags(0);
  crop = medvis::CropRegionsInIndex(mapper, image);
  n = medvis::CropSegments(crop, glm::dvec3(0, 0, 0), glm::dvec3(1, 1, 1), 0.5, 9.5, seg);
  CHECK(n == 0);
  // The bound: a diagonal ray through 7 cells with every other one visible gives 4 segments.
  mapper->SetCroppingRegionPlanes(-8, 0, 2, 10, 8, 14); // index cuts 1|5, 1|5, 4|7
  mapper->SetCroppingRegionFlags(0x7ffffff);
  crop = medvis::CropRegionsInIndex(mapper, image);
  const glm::dvec3 o(0, 0.2, 0.4), d(1, 1, 1);
  // The pieces along the ray (cut where it crosses the planes), then every other piece's region
  // switched on.
  double cuts[8] = { 0, 0, 0, 0, 0, 0, 0, 9 };
  for (int a = 0; a < 3; ++a)
  {
    cuts[1 + 2 * a] = (crop.Lo[a] - o[a]) / d[a];
    cuts[2 + 2 * a] = (crop.Hi[a] - o[a]) / d[a];
  }
  std::sort(cuts, cuts + 8);
  int flags = 0;
  for (int k = 0; k < 7; k += 2)
  {
    flags |= 1 << medvis::CropRegionAt(crop, o + 0.5 * (cuts[k] + cuts[k + 1]) * d);
  }
  for (int k = 1; k < 7; k += 2)
  {
    flags &= ~(1 << medvis::CropRegionAt(crop, o + 0.5 * (cuts[k] + cuts[k + 1]) * d));
  }
  mapper->SetCroppingRegionFlags(flags);
  crop = medvis::CropRegionsInIndex(mapper, image);
  n = medvis::CropSegments(crop, o, d, 0, 9, seg);
  std::printf("diagonal through 7 cells, every other one visible: %d segments\n", n);
  CHECK(n == medvis::CropMaxSegments);
  // Negative spacing reverses the axis: the same world cells stay visible.
  vtkNew<vtkImageData> flipped;
  flipped->SetExtent(0, 10, 0, 10, 0, 10);
  flipped->SetSpacing(-2, 2, 2);
  flipped->SetOrigin(10, 0, 0); // x from 10 down to -10: the same box as `image`
  mapper->SetCroppingRegionPlanes(-6, 4, 4, 14, 6, 8);
  mapper->SetCroppingRegionFlags(1 << (0 + 3 + 9)); // the cell x < -6 only
  crop = medvis::CropRegionsInIndex(mapper, flipped);
  // x < -6 is index i > 8 on the flipped axis.
  CHECK(medvis::CropRegionAt(crop, glm::dvec3(9, 5, 3.5)) == 2 + 3 + 9);
  CHECK((crop.Flags >> (2 + 3 + 9)) & 1);
  CHECK(!((crop.Flags >> (0 + 3 + 9)) & 1));
}

// ---- Exact equalities and costs on the head --------------------------------------------------
struct HeadView
{
  vtkNew<vtkMedVisRaycastMapper> Mapper;
  vtkNew<vtkVolumeProperty> Property;
  vtkNew<vtkVolume> Volume;
  vtkNew<vtkCamera> Camera;
  vtkSmartPointer<vtkImageData> Image;
  vtkRenderWindow* Window;
  vtkRenderer* Renderer;

  HeadView(vtkRenderWindow* window, vtkRenderer* renderer)
    : Window(window)
    , Renderer(renderer)
  {
    this->Image = Head(64);
    medvistest::MakeHeadProperty(this->Property);
    this->Mapper->SetInputData(this->Image);
    this->Volume->SetMapper(this->Mapper);
    this->Volume->SetProperty(this->Property);
    renderer->RemoveAllViewProps();
    renderer->SetActiveCamera(this->Camera);
    renderer->AddVolume(this->Volume);
    window->SetSize(96, 96);
    medvistest::FrameHead(renderer);
  }
  ~HeadView() { this->Renderer->RemoveAllViewProps(); }
  vtkSmartPointer<vtkImageData> Shot()
  {
    this->Window->Render();
    CHECK(this->Mapper->GetLastRenderDrew());
    CHECK(glGetError() == GL_NO_ERROR);
    return medvistest::Capture(this->Window);
  }
  // World position of index i along axis a.
  double At(int a, double i) const
  {
    return this->Image->GetOrigin()[a] + this->Image->GetSpacing()[a] * i;
  }
};

void CheckEqualities(vtkRenderWindow* window, vtkRenderer* renderer)
{
  HeadView v(window, renderer);
  vtkNew<medvistest::ErrorObserver> observer;
  observer->Watch(v.Mapper);
  vtkSmartPointer<vtkImageData> uncropped = v.Shot();
  const vtkIdType builds0 = v.Mapper->GetShaderBuildCount();

  // All-on cropping samples exactly as none (adjacent cells merge into the box interval).
  v.Mapper->CroppingOn();
  v.Mapper->SetCroppingRegionPlanes(
    v.At(0, 20.3), v.At(0, 40.7), v.At(1, 15.2), v.At(1, 44.9), v.At(2, 25.5), v.At(2, 33.1));
  v.Mapper->SetCroppingRegionFlags(0x7ffffff);
  const double allOn = medvistest::MaxDifference(uncropped, v.Shot());
  std::printf("all-on crop vs no crop: max difference %g/255\n", allOn * 255);
  CHECK(allOn == 0.0);

  // Skipping and the proxy on/off: identical images with every preset, composite and MIP.
  const int presets[] = { VTK_CROP_SUBVOLUME, VTK_CROP_FENCE, VTK_CROP_INVERTED_FENCE,
    VTK_CROP_CROSS, VTK_CROP_INVERTED_CROSS, 0x1492822 };
  for (int blend : { vtkVolumeMapper::COMPOSITE_BLEND, vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND })
  {
    v.Mapper->SetBlendMode(blend);
    for (int flags : presets)
    {
      v.Mapper->SetCroppingRegionFlags(flags);
      v.Mapper->EmptySpaceSkippingOn();
      v.Mapper->ProxyGeometryOn();
      vtkSmartPointer<vtkImageData> skipping = v.Shot();
      v.Mapper->ProxyGeometryOff();
      vtkSmartPointer<vtkImageData> leaping = v.Shot();
      v.Mapper->EmptySpaceSkippingOff();
      vtkSmartPointer<vtkImageData> full = v.Shot();
      const double d1 = medvistest::MaxDifference(skipping, full);
      const double d2 = medvistest::MaxDifference(leaping, full);
      const double fromUncropped = medvistest::MaxDifference(full, uncropped);
      std::printf("blend %d flags 0x%07x: skipping+proxy vs full %g/255, skipping vs full "
                  "%g/255 (vs uncropped %g/255)\n",
        blend, flags, d1 * 255, d2 * 255, fromUncropped * 255);
      CHECK(d1 == 0.0 && d2 == 0.0);
      CHECK(blend != vtkVolumeMapper::COMPOSITE_BLEND || fromUncropped > 0.05);
    }
  }
  v.Mapper->SetBlendModeToComposite();
  v.Mapper->EmptySpaceSkippingOn();
  v.Mapper->ProxyGeometryOn();

  // The work counters with cropping: a sub-volume takes fewer samples than the whole head, and
  // a slice takes one sample per segment of each ray (the instrumented variants compile too).
  v.Mapper->WorkCountingOn();
  v.Mapper->CroppingOff();
  v.Shot();
  const vtkIdType wholeSamples = v.Mapper->GetLastWorkCount(vtkMedVisRaycastMapper::WORK_SAMPLES);
  v.Mapper->CroppingOn();
  v.Mapper->SetCroppingRegionFlagsToSubVolume();
  v.Shot();
  const vtkIdType cropSamples = v.Mapper->GetLastWorkCount(vtkMedVisRaycastMapper::WORK_SAMPLES);
  v.Mapper->SetBlendModeToSlice();
  vtkNew<vtkPlane> countedSlice;
  countedSlice->SetOrigin(v.At(0, 32), v.At(1, 32), v.At(2, 32));
  countedSlice->SetNormal(0.2, 0.9, 0.1);
  v.Property->SetSliceFunction(countedSlice);
  v.Shot();
  const vtkIdType sliceRays = v.Mapper->GetLastWorkCount(vtkMedVisRaycastMapper::WORK_RAYS);
  const vtkIdType sliceSamples = v.Mapper->GetLastWorkCount(vtkMedVisRaycastMapper::WORK_SAMPLES);
  std::printf("samples: whole head %lld, sub-volume crop %lld; slice: rays %lld, samples %lld\n",
    static_cast<long long>(wholeSamples), static_cast<long long>(cropSamples),
    static_cast<long long>(sliceRays), static_cast<long long>(sliceSamples));
  CHECK(cropSamples > 0 && cropSamples < wholeSamples / 2);
  CHECK(sliceRays > 0 && sliceSamples >= sliceRays && sliceSamples <= 8 * sliceRays);
  v.Mapper->WorkCountingOff();
  v.Mapper->SetBlendModeToComposite();

  // Moving the region planes and changing the flags: uniforms only.
  v.Shot();
  const vtkIdType builds = v.Mapper->GetShaderBuildCount();
  const vtkIdType uploads = v.Mapper->GetVolumeUploadCount();
  for (int i = 0; i < 20; ++i)
  {
    v.Mapper->SetCroppingRegionPlanes(v.At(0, 10 + i), v.At(0, 45), v.At(1, 12 + 0.5 * i),
      v.At(1, 50), v.At(2, 5), v.At(2, 40 - i));
    v.Mapper->SetCroppingRegionFlags(i % 2 ? VTK_CROP_FENCE : VTK_CROP_CROSS);
    v.Shot();
  }
  std::printf("20 crop moves: shader builds %lld -> %lld, volume uploads %lld -> %lld (the first "
              "frame without cropping built %lld)\n",
    static_cast<long long>(builds), static_cast<long long>(v.Mapper->GetShaderBuildCount()),
    static_cast<long long>(uploads), static_cast<long long>(v.Mapper->GetVolumeUploadCount()),
    static_cast<long long>(builds0));
  CHECK(v.Mapper->GetShaderBuildCount() == builds);
  CHECK(v.Mapper->GetVolumeUploadCount() == uploads);

  // A cropped box equals the cropped data: a sub-volume crop on voxel planes against the same
  // voxels extracted (vtkExtractVOI), the same camera, no crop.
  const int voi[6] = { 10, 50, 12, 54, 8, 44 };
  v.Mapper->SetCroppingRegionPlanes(v.At(0, voi[0]), v.At(0, voi[1]), v.At(1, voi[2]),
    v.At(1, voi[3]), v.At(2, voi[4]), v.At(2, voi[5]));
  v.Mapper->SetCroppingRegionFlagsToSubVolume();
  for (int blend : { vtkVolumeMapper::COMPOSITE_BLEND, vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND,
         vtkVolumeMapper::SLICE_BLEND })
  {
    v.Mapper->SetBlendMode(blend);
    vtkNew<vtkPlane> slice;
    slice->SetOrigin(v.At(0, 30), v.At(1, 30), v.At(2, 30));
    slice->SetNormal(0.3, -0.6, 0.7);
    v.Property->SetSliceFunction(slice);
    v.Mapper->CroppingOn();
    vtkSmartPointer<vtkImageData> cropped = v.Shot();
    vtkNew<vtkExtractVOI> extract;
    extract->SetInputData(v.Image);
    extract->SetVOI(voi[0], voi[1], voi[2], voi[3], voi[4], voi[5]);
    extract->Update();
    v.Mapper->CroppingOff();
    v.Mapper->SetInputData(extract->GetOutput());
    vtkSmartPointer<vtkImageData> extracted = v.Shot();
    v.Mapper->SetInputData(v.Image);
    const double d = medvistest::MaxDifference(cropped, extracted);
    std::printf("blend %d: sub-volume crop vs vtkExtractVOI of the same voxels: max difference "
                "%g/255 (vs uncropped %g/255)\n",
      blend, d * 255, medvistest::MaxDifference(cropped, uncropped) * 255);
    CHECK(d <= 1.0 / 255 + 1e-12);
    CHECK(medvistest::MaxDifference(cropped, uncropped) > 0.05);
  }
  CHECK(observer->Errors == 0 && observer->Warnings == 0);
}

// ---- Bad input ---------------------------------------------------------------------------------
// The message of an error event without VTK's "ERROR: In file, line" header (which the test's
// failure regex would take for an unexpected error).
std::string Message(const std::string& text)
{
  const size_t colon = text.find("): ");
  std::string m = colon == std::string::npos ? text : text.substr(colon + 3);
  while (!m.empty() && (m.back() == '\n' || m.back() == ' '))
  {
    m.pop_back();
  }
  return m;
}

void CheckBadInput(vtkRenderWindow* window, vtkRenderer* renderer)
{
  HeadView v(window, renderer);
  vtkNew<medvistest::ErrorObserver> observer;
  observer->Watch(v.Mapper);
  v.Mapper->SetBlendModeToSlice();
  v.Property->SetSliceFunction(nullptr);
  window->Render();
  std::printf("slice without a function: drew %d, errors %d: %s\n",
    v.Mapper->GetLastRenderDrew() ? 1 : 0, observer->Errors, Message(observer->LastError).c_str());
  CHECK(!v.Mapper->GetLastRenderDrew() && observer->Errors == 1);
  CHECK(observer->LastError.find("slice function") != std::string::npos);
  window->Render(); // reported once per cause
  CHECK(observer->Errors == 1);
  vtkNew<vtkSphere> sphere;
  v.Property->SetSliceFunction(sphere);
  window->Render();
  std::printf("slice with a vtkSphere: drew %d, errors %d: %s\n",
    v.Mapper->GetLastRenderDrew() ? 1 : 0, observer->Errors, Message(observer->LastError).c_str());
  CHECK(!v.Mapper->GetLastRenderDrew() && observer->Errors == 2);
  CHECK(observer->LastError.find("vtkPlane") != std::string::npos);
  vtkNew<vtkPlane> zero;
  zero->SetNormal(0, 0, 0);
  v.Property->SetSliceFunction(zero);
  window->Render();
  CHECK(!v.Mapper->GetLastRenderDrew() && observer->Errors == 3);
  // The reference refuses the same.
  vtkNew<vtkMedVisReferenceRaycaster> reference;
  vtkNew<medvistest::ErrorObserver> referenceObserver;
  referenceObserver->Watch(reference);
  reference->SetRenderer(renderer);
  reference->SetVolume(v.Volume);
  reference->SetSize(16, 16);
  CHECK(!reference->Render() && referenceObserver->Errors == 1);
  // A plane: drawn.
  vtkNew<vtkPlane> plane;
  plane->SetOrigin(v.At(0, 32), v.At(1, 32), v.At(2, 32));
  plane->SetNormal(0, 1, 0);
  v.Property->SetSliceFunction(plane);
  window->Render();
  CHECK(v.Mapper->GetLastRenderDrew());
  CHECK(glGetError() == GL_NO_ERROR);
  CHECK(reference->Render());
}
}

int TestMedVisRaycastCropping(int argc, char* argv[])
{
  std::string only;
  for (int i = 1; i + 1 < argc; ++i)
  {
    if (!std::strcmp(argv[i], "-case"))
    {
      only = argv[i + 1];
    }
  }
  vtkNew<vtkRenderWindow> window;
  window->SetMultiSamples(0);
  window->SetOffScreenRendering(1);
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0, 0, 0);
  window->AddRenderer(renderer);

  int ran = 0;
  if (only.empty())
  {
    CheckDefinition();
  }
  for (const Case& c : Cases())
  {
    if (!only.empty() && only != c.Name)
    {
      continue;
    }
    ++ran;
    ++medvistest::Checks();
    if (!RunCase(c, window, renderer))
    {
      ++failures;
    }
  }
  if (only.empty())
  {
    CheckEqualities(window, renderer);
    CheckBadInput(window, renderer);
  }
  renderer->RemoveAllViewProps();
  window->Finalize();
  if (ran == 0)
  {
    std::cerr << "no case named " << only << "\n";
    return EXIT_FAILURE;
  }
  std::printf("%d case(s), %d check(s), %d failure(s)\n", ran, medvistest::Checks(), failures);
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}

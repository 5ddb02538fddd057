// Several inputs in one picture (issue 19; Private/vtkMedVisOverlays.h defines them). Groups:
//   same       two inputs that are the same data on the same grid draw what one input draws with
//              half the opacity unit distance (composite; largest channel difference printed and
//              bounded by 1/255)
//   reference  the mapper against vtkMedVisReferenceRaycaster: overlays rotated, shifted and
//              differently spaced, partial and no overlap, the camera inside one, clip planes
//              (world, cutting every input), MIP and MinIP, another scalar type, three overlays
//   shading    shaded inputs against the reference (each input its own gradient and material,
//              the renderer's lights): both inputs shaded, only the overlay, only input 0, a
//              rotated/shifted overlay with a clip plane (and cut faces), three overlays under
//              two scene lights, an overlay's own direction matrix, gradient opacity (both
//              inputs, the overlay only, under an overlay window), MIP ignoring shading;
//              shading on and off is its own variant
//   windowing  SetOverlayWindow changes the picture with no upload and no shader build, and the
//              result matches the reference
//   skipping   empty-space skipping with overlays (composite) is exact: every reference case,
//              sparse ones and small overlays inside input 0 drawn with EmptySpaceSkipping on
//              (with and without the brick proxy) and off, max difference 0/255; the inner cases
//              draw the proxy (one, the overlay half beyond input 0's box, must not); the bricks
//              leapt over, the proxy's faces and the samples taken printed (work counters)
//   bad        refused setups: an error, nothing drawn, no GL error
//   petct      a synthetic PET derived at test time from the shared whole-body CT, fused over the
//              CT (see PetFromCT): its baseline (-V, -max-rmse, -max-error) and the reference
//              (-shade: both inputs shaded, against their own baseline and the reference)
//   TestMedVisRaycastOverlays -group <name> [-data <shared/data> -V <png> -max-rmse R -max-error E
//                                            -shade]
#include "MedVisReferenceCase.h"

#include "Private/vtkMedVisOpenGL.h"
#include "vtkColorTransferFunction.h"
#include "vtkDICOMImageReader.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkLight.h"
#include "vtkMatrix4x4.h"
#include "vtkMedVisImageMetrics.h"
#include "vtkMedVisRaycastMapper.h"
#include "vtkMedVisReferenceRaycaster.h"
#include "vtkPNGReader.h"

#include "vtkPiecewiseFunction.h"
#include "vtkPlane.h"
#include "vtkPointData.h"
#include "vtkTransform.h"
#include "vtksys/SystemTools.hxx"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <string>
#include <vector>

namespace
{
using medvistest::ReferenceScene;

// Blue-green over [lo, hi], translucent: tells the overlay from the orange input 0.
void OverlayProperty(vtkVolumeProperty* p, double lo = 0.0, double hi = 1.0, double unit = 2.0)
{
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(lo, 0.1, 0.3, 0.9);
  color->AddRGBPoint(hi, 0.2, 1.0, 0.6);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(lo, 0.0);
  opacity->AddPoint(lo + 0.4 * (hi - lo), 0.05);
  opacity->AddPoint(hi, 0.35);
  p->SetColor(color);
  p->SetScalarOpacity(opacity);
  p->SetInterpolationTypeToLinear();
  p->SetScalarOpacityUnitDistance(unit);
}

// Opacity 0 up to `from`, rising to `top` at 1 (the phantoms' range): sparse scenes for skipping.
void TransparentBelow(vtkVolumeProperty* p, double from, double top)
{
  p->GetScalarOpacity()->RemoveAllPoints();
  p->GetScalarOpacity()->AddPoint(0.0, 0.0);
  p->GetScalarOpacity()->AddPoint(from, 0.0);
  p->GetScalarOpacity()->AddPoint(1.0, top);
}

// Rotation by `degrees` about `axis` through `centre`, then a shift: overlay data -> input 0's.
vtkSmartPointer<vtkMatrix4x4> Rigid(
  double degrees, const double axis[3], const double centre[3], const double shift[3])
{
  vtkNew<vtkTransform> t;
  t->PostMultiply();
  t->Translate(-centre[0], -centre[1], -centre[2]);
  t->RotateWXYZ(degrees, axis[0], axis[1], axis[2]);
  t->Translate(centre[0] + shift[0], centre[1] + shift[1], centre[2] + shift[2]);
  vtkSmartPointer<vtkMatrix4x4> m = vtkSmartPointer<vtkMatrix4x4>::New();
  m->DeepCopy(t->GetMatrix());
  return m;
}

// Adds overlay `input` to the case's mapper with its own property (kept alive by the mapper).
vtkVolumeProperty* AddOverlay(ReferenceScene& s, int input, vtkImageData* image,
  vtkMatrix4x4* registration, double lo = 0.0, double hi = 1.0)
{
  vtkNew<vtkVolumeProperty> property;
  OverlayProperty(property, lo, hi);
  s.Mapper->SetOverlayInputData(input, image);
  s.Mapper->SetOverlayProperty(input, property);
  s.Mapper->SetOverlayMatrix(input, registration);
  return property;
}

// A second phantom: the sphere on 24^3 points of spacing 2.5 (box [0, 57.5]^3), a larger ball.
vtkSmartPointer<vtkImageData> OtherSphere(int type = VTK_FLOAT)
{
  return medvistest::Analytic(vtkMedVisAnalyticPhantomSource::SPHERE, 24, 57.5, type, 0.4, 0.2);
}

// A material unlike the default (and unlike input 0's ShadeMaterial), to tell the inputs apart.
void ShadeMaterial(
  vtkVolumeProperty* p, double ambient, double diffuse, double specular, double power)
{
  p->ShadeOn();
  p->SetAmbient(ambient);
  p->SetDiffuse(diffuse);
  p->SetSpecular(specular);
  p->SetSpecularPower(power);
}

// A gradient-opacity function: 0 at |g| = 0 rising to 1 at `full` (per world unit, in the
// functions' units): flat interiors fade, surfaces stay.
vtkSmartPointer<vtkPiecewiseFunction> GradientRamp(double full)
{
  vtkSmartPointer<vtkPiecewiseFunction> f = vtkSmartPointer<vtkPiecewiseFunction>::New();
  f->AddPoint(0.0, 0.1);
  f->AddPoint(full, 1.0);
  return f;
}

struct Case
{
  const char* Name;
  const char* What;
  std::function<void(ReferenceScene&)> SetUp;
};

std::vector<Case> ReferenceCases()
{
  static const double z[3] = { 0, 0, 1 }, tilt[3] = { 1, 1, 0 };
  static const double c[3] = { 28.75, 28.75, 28.75 };
  return {
    { "rotated-shifted",
      "overlay rotated 25 deg and shifted, spacing 2.5 against 2: partial overlap",
      [](ReferenceScene& s)
      {
        const double shift[3] = { 22, 12, -6 };
        AddOverlay(s, 1, OtherSphere(), Rigid(25, tilt, c, shift));
      } },
    { "no-overlap", "overlay beside input 0, touching nothing: the gap between is empty",
      [](ReferenceScene& s)
      {
        const double shift[3] = { 75, 0, 0 };
        AddOverlay(s, 1, OtherSphere(), Rigid(10, z, c, shift));
        s.Width = 96;
      } },
    { "inside-overlay", "camera inside the overlay's box, looking across input 0",
      [](ReferenceScene& s)
      {
        const double shift[3] = { 10, 10, 10 };
        AddOverlay(s, 1, OtherSphere(), Rigid(15, tilt, c, shift));
        const double position[3] = { 45, 40, 42 }, focal[3] = { 20, 25, 30 }, up[3] = { 0, 0, 1 };
        medvistest::View(s, position, focal, up, false, 70.0);
        medvistest::ClippingRange(s, 0.5, 300.0);
      } },
    { "clip-plane", "a world clip plane cuts both inputs",
      [](ReferenceScene& s)
      {
        const double shift[3] = { 22, 12, -6 };
        AddOverlay(s, 1, OtherSphere(), Rigid(25, tilt, c, shift));
        medvistest::Plane(s, 35, 30, 30, -0.6, 0.3, 0.74);
      } },
    { "cut-away", "cut-away clipping across both inputs",
      [](ReferenceScene& s)
      {
        const double shift[3] = { 22, 12, -6 };
        AddOverlay(s, 1, OtherSphere(), Rigid(25, tilt, c, shift));
        medvistest::Plane(s, 40, 30, 30, 1, 0, 0);
        medvistest::Plane(s, 40, 30, 30, 0, -1, 0);
        s.Mapper->SetClippingModeToCutAway();
      } },
    { "mip", "maximum intensity, rotated and shifted overlay",
      [](ReferenceScene& s)
      {
        const double shift[3] = { 22, 12, -6 };
        AddOverlay(s, 1, OtherSphere(), Rigid(25, tilt, c, shift));
        s.Mapper->SetBlendModeToMaximumIntensity();
      } },
    { "minip", "minimum intensity, rotated and shifted overlay, low values visible",
      [](ReferenceScene& s)
      {
        const double shift[3] = { 22, 12, -6 };
        vtkVolumeProperty* p = AddOverlay(s, 1, OtherSphere(), Rigid(25, tilt, c, shift));
        p->GetScalarOpacity()->AddPoint(0.0, 0.3); // the box faces' zeros show
        s.Property->GetScalarOpacity()->AddPoint(0.0, 0.2);
        s.Mapper->SetBlendModeToMinimumIntensity();
      } },
    { "uchar-overlay", "an unsigned char overlay over float input 0, nearest interpolation",
      [](ReferenceScene& s)
      {
        const double shift[3] = { 15, -10, 8 };
        vtkVolumeProperty* p =
          AddOverlay(s, 1, OtherSphere(VTK_UNSIGNED_CHAR), Rigid(-30, z, c, shift), 0.0, 255.0);
        p->SetInterpolationTypeToNearest();
      } },
    { "three-overlays", "three overlays on three grids around input 0",
      [](ReferenceScene& s)
      {
        const double a[3] = { 22, 12, -6 }, b[3] = { -20, 15, 5 }, d[3] = { 5, -25, 18 };
        AddOverlay(s, 1, OtherSphere(), Rigid(25, tilt, c, a));
        AddOverlay(s, 2, OtherSphere(VTK_SHORT), Rigid(-40, z, c, b), 0.0, 255.0);
        AddOverlay(s, 3, medvistest::Sphere(20), Rigid(60, tilt, c, d));
        s.Width = s.Height = 80;
      } },
    { "opaque-overlay", "an overlay reaching opacity 1 where it is dense",
      [](ReferenceScene& s)
      {
        const double shift[3] = { 22, 12, -6 };
        vtkVolumeProperty* p = AddOverlay(s, 1, OtherSphere(), Rigid(25, tilt, c, shift));
        p->GetScalarOpacity()->AddPoint(0.8, 1.0);
        p->GetScalarOpacity()->AddPoint(1.0, 1.0);
      } },
  };
}

int RunReference()
{
  vtkNew<vtkRenderWindow> window;
  window->SetMultiSamples(0);
  window->SetOffScreenRendering(1);
  vtkNew<vtkRenderer> renderer;
  window->AddRenderer(renderer);
  for (const Case& c : ReferenceCases())
  {
    ReferenceScene s;
    const medvistest::ReferenceResult m =
      medvistest::RenderAgainstReference(c.SetUp, window, renderer, s);
    const bool passed = m.Compared && m.Drew && !m.GLError && m.Errors == 0 && m.Garbage == 0 &&
      m.RMSE <= s.MaxRMSE && m.MaxError <= s.MaxError && m.Footprint > 100;
    std::printf("%-16s rmse %6.2f/%-5g max %6.1f/%-5g garbage %lld footprint %6lld  mapper %.2fs "
                "ref %.2fs %s  (%s)\n",
      c.Name, m.RMSE, s.MaxRMSE, m.MaxError, s.MaxError, m.Garbage, m.Footprint, m.MapperSeconds,
      m.ReferenceSeconds, passed ? "ok" : "FAIL", c.What);
    MEDVIS_CHECK_MSG(passed,
      c.Name << ": drew " << m.Drew << ", compared " << m.Compared << ", mapper errors " << m.Errors
             << " (" << m.LastError << "), worst at " << m.Worst[0] << "," << m.Worst[1]);
  }
  return medvistest::Failures() == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}

// One case drawn with skipping on or off (the set-up of RenderAgainstReference, no reference):
// the capture, and the work counters of the frame.
struct SkipShot
{
  vtkSmartPointer<vtkImageData> Shot;
  bool Drew = false;
  int Errors = 0;
  vtkIdType Samples = 0, Visited = 0, Leapt = 0, ProxyFaces = 0;
};

// `proxy`: the brick proxy may be drawn (ProxyGeometry; it is where it pays and no overlay may
// show anything beyond input 0's bricks).
SkipShot RenderSkipping(const std::function<void(ReferenceScene&)>& setUp, vtkRenderWindow* window,
  vtkRenderer* renderer, bool skipping, bool proxy = true)
{
  vtkNew<vtkMedVisRaycastMapper> mapper;
  vtkNew<vtkVolumeProperty> property;
  medvistest::SmoothProperty(property);
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(property);
  vtkNew<vtkCamera> camera;
  renderer->RemoveAllViewProps();
  renderer->SetActiveCamera(camera);
  renderer->AddVolume(volume);
  vtkNew<medvistest::ErrorObserver> observer;
  observer->Watch(mapper);
  ReferenceScene s;
  s.Property = property;
  s.Mapper = mapper;
  s.Volume = volume;
  s.Renderer = renderer;
  s.Camera = camera;
  setUp(s);
  if (!s.Image)
  {
    s.Image = medvistest::Sphere();
  }
  mapper->SetInputData(s.Image);
  window->SetSize(s.Width, s.Height);
  if (s.ResetCamera)
  {
    camera->SetPosition(0.6, -0.5, 0.4);
    camera->SetFocalPoint(0, 0, 0);
    camera->SetViewUp(0, 0, 1);
    renderer->ResetCamera();
  }
  else if (s.NearFar[0] > 0.0)
  {
    camera->SetClippingRange(s.NearFar);
  }
  else
  {
    renderer->ResetCameraClippingRange();
  }
  mapper->AutoAdjustSampleDistancesOff();
  mapper->SetSampleDistance(0.5);
  mapper->SetEmptySpaceSkipping(skipping ? 1 : 0);
  mapper->SetProxyGeometry(proxy);
  mapper->WorkCountingOn();
  window->Render();
  SkipShot r;
  r.ProxyFaces = mapper->GetLastProxyFaceCount();
  r.Drew = mapper->GetLastRenderDrew();
  r.Errors = observer->Errors;
  r.Shot = medvistest::Capture(window);
  r.Samples = mapper->GetLastWorkCount(vtkMedVisRaycastMapper::WORK_SAMPLES);
  r.Visited = mapper->GetLastWorkCount(vtkMedVisRaycastMapper::WORK_BRICKS_VISITED);
  r.Leapt = mapper->GetLastWorkCount(vtkMedVisRaycastMapper::WORK_BRICKS_LEAPT);
  renderer->RemoveAllViewProps();
  return r;
}

int RunSkipping()
{
  vtkNew<vtkRenderWindow> window;
  window->SetMultiSamples(0);
  window->SetOffScreenRendering(1);
  vtkNew<vtkRenderer> renderer;
  window->AddRenderer(renderer);
  std::vector<Case> cases;
  for (const Case& c : ReferenceCases())
  {
    cases.push_back(c);
  }
  // Sparse: both inputs transparent below half their range, the overlay rotated: most bricks of
  // input 0 are empty, and where they are, the overlay's may not be. Returns the overlay's
  // property.
  auto sparse = [](ReferenceScene& s)
  {
    static const double tilt[3] = { 1, 1, 0 }, c[3] = { 28.75, 28.75, 28.75 };
    const double shift[3] = { 22, 12, -6 };
    vtkVolumeProperty* p = AddOverlay(s, 1, OtherSphere(), Rigid(25, tilt, c, shift));
    TransparentBelow(p, 0.5, 0.4);
    TransparentBelow(s.Property, 0.5, 0.3);
    s.Width = s.Height = 96;
    return p;
  };
  cases.push_back({ "sparse", "both inputs transparent below 0.5, rotated overlay",
    [sparse](ReferenceScene& s) { sparse(s); } });
  // Gradient opacity (it only lowers opacity: the leaps stay exact), both inputs, one shaded.
  cases.push_back({ "sparse-go", "as sparse, gradient opacity on both, the overlay shaded",
    [sparse](ReferenceScene& s)
    {
      vtkVolumeProperty* p = sparse(s);
      p->SetGradientOpacity(GradientRamp(0.03));
      ShadeMaterial(p, 0.3, 0.6, 0.6, 40.0);
      s.Property->SetGradientOpacity(GradientRamp(0.04));
    } });
  // Inner: a small ball (box [0, 16]^3, 17^3 points) rotated and placed well inside input 0's
  // box, so that nothing of it lies beyond input 0's bricks and the brick proxy is drawn; input
  // 0 transparent below 0.8 and the overlay below 0.3, so that the overlay shows in bricks where
  // input 0 shows nothing (the proxy must keep them) and few bricks show anything (the proxy
  // pays). Returns the overlay's property.
  auto inner = [](ReferenceScene& s, double z = 22)
  {
    static const double tilt[3] = { 1, 1, 0 }, c[3] = { 8, 8, 8 };
    const double shift[3] = { 10, 12, z - 8 }; // centred at (18, 20, z): beyond input 0's ball
    s.Image = medvistest::Sphere(64);          // box [0, 126]^3: 8 bricks per axis
    vtkVolumeProperty* p = AddOverlay(s, 1,
      medvistest::Analytic(vtkMedVisAnalyticPhantomSource::SPHERE, 17, 16.0, VTK_FLOAT, 0.3, 0.1),
      Rigid(20, tilt, c, shift));
    TransparentBelow(p, 0.3, 0.5);
    TransparentBelow(s.Property, 0.8, 0.3);
    s.Width = s.Height = 96;
    return p;
  };
  cases.push_back({ "inner-sparse", "overlay inside input 0, input 0 transparent below 0.8",
    [inner](ReferenceScene& s) { inner(s); } });
  cases.push_back({ "inner-shaded", "as inner-sparse, the overlay shaded, a clip plane",
    [inner](ReferenceScene& s)
    {
      vtkVolumeProperty* p = inner(s);
      ShadeMaterial(p, 0.3, 0.6, 0.6, 40.0);
      vtkNew<vtkPlane> plane;
      plane->SetOrigin(20, 20, 22);
      plane->SetNormal(0.3, -1, 0.2);
      s.Mapper->AddClippingPlane(plane);
    } });
  cases.push_back({ "inner-inside", "as inner-sparse, the camera inside both boxes",
    [inner](ReferenceScene& s)
    {
      inner(s);
      const double position[3] = { 21, 17, 24 }, focal[3] = { 63, 63, 63 }, up[3] = { 0, 0, 1 };
      medvistest::View(s, position, focal, up, false, 70.0);
      medvistest::ClippingRange(s, 0.5, 300.0);
    } });
  // MIP and MinIP: input 0 unsigned char (float data, whose NaN must not count, keeps MIP and
  // MinIP off the proxy), its table flat below 200 of 255 (MIP) or above 60 (MinIP), so that few
  // of its bricks reach past the flat end; the float overlay inside it as above.
  auto extremes = [inner](ReferenceScene& s, bool mip)
  {
    inner(s);
    s.Image =
      medvistest::Analytic(vtkMedVisAnalyticPhantomSource::SPHERE, 64, 126.0, VTK_UNSIGNED_CHAR);
    const double flat = mip ? 200.0 : 60.0;
    vtkNew<vtkColorTransferFunction> color;
    color->AddRGBPoint(mip ? 0.0 : flat, 0.2, 0.2, 0.3);
    color->AddRGBPoint(mip ? flat : 255.0, 0.2, 0.2, 0.3);
    color->AddRGBPoint(mip ? 255.0 : 0.0, 1.0, 0.9, 0.6);
    vtkNew<vtkPiecewiseFunction> opacity;
    opacity->AddPoint(mip ? 0.0 : flat, 0.1);
    opacity->AddPoint(mip ? flat : 255.0, 0.1);
    opacity->AddPoint(mip ? 255.0 : 0.0, 0.9);
    s.Property->SetColor(color);
    s.Property->SetScalarOpacity(opacity);
    if (mip)
    {
      s.Mapper->SetBlendModeToMaximumIntensity();
    }
    else
    {
      s.Mapper->SetBlendModeToMinimumIntensity();
    }
  };
  cases.push_back({ "inner-mip", "MIP, unsigned char input 0 flat below 200, overlay inside",
    [extremes](ReferenceScene& s) { extremes(s, true); } });
  cases.push_back({ "inner-minip", "MinIP, unsigned char input 0 flat above 60, overlay inside",
    [extremes](ReferenceScene& s) { extremes(s, false); } });
  // One NaN voxel in the overlay (in its empty corner): MIP must not use the proxy.
  cases.push_back({ "inner-mip-nan", "as inner-mip, one overlay voxel NaN",
    [extremes](ReferenceScene& s)
    {
      extremes(s, true);
      vtkImageData* overlay = s.Mapper->GetOverlayInput(1);
      vtkSmartPointer<vtkImageData> copy = vtkSmartPointer<vtkImageData>::New();
      copy->DeepCopy(overlay);
      copy->GetPointData()->GetScalars()->SetTuple1(0, std::nan(""));
      s.Mapper->SetOverlayInputData(1, copy);
    } });
  // The ball half beyond input 0's box (z < 0): what it shows there lies beyond input 0's bricks,
  // so the proxy must not be drawn.
  cases.push_back({ "inner-beyond", "as inner-sparse, the overlay half beyond input 0's box",
    [inner](ReferenceScene& s) { inner(s, -1.0); } });
  vtkIdType leaptInAll = 0, proxiedCases = 0;
  for (const Case& c : cases)
  {
    const SkipShot on = RenderSkipping(c.SetUp, window, renderer, true);
    const SkipShot noProxy = RenderSkipping(c.SetUp, window, renderer, true, false);
    const SkipShot off = RenderSkipping(c.SetUp, window, renderer, false);
    const double diff = medvistest::MaxDifference(on.Shot, off.Shot);
    const double proxyDiff = medvistest::MaxDifference(on.Shot, noProxy.Shot);
    const bool passed = on.Drew && off.Drew && noProxy.Drew && on.Errors == 0 && off.Errors == 0 &&
      noProxy.Errors == 0 && diff == 0.0 && proxyDiff == 0.0 && noProxy.ProxyFaces == 0 &&
      ((std::strcmp(c.Name, "inner-beyond") && std::strcmp(c.Name, "inner-mip-nan")) ||
        on.ProxyFaces == 0);
    std::printf("%-16s skipping on against off: max %.0f/255, against on without the proxy: max "
                "%.0f/255 (both must be 0); proxy faces %lld; bricks visited %lld, leapt %lld; "
                "samples %lld on, %lld without the proxy, %lld off %s\n",
      c.Name, 255.0 * diff, 255.0 * proxyDiff, static_cast<long long>(on.ProxyFaces),
      static_cast<long long>(on.Visited), static_cast<long long>(on.Leapt),
      static_cast<long long>(on.Samples), static_cast<long long>(noProxy.Samples),
      static_cast<long long>(off.Samples), passed ? "ok" : "FAIL");
    MEDVIS_CHECK_MSG(passed, c.Name << ": skipping changes the picture with overlays");
    leaptInAll += on.Leapt;
    proxiedCases += on.ProxyFaces > 0 ? 1 : 0;
  }
  // The comparisons above mean something only where bricks were leapt over and the proxy drawn.
  MEDVIS_CHECK_MSG(leaptInAll > 0, "no brick was leapt over with overlays");
  MEDVIS_CHECK_MSG(proxiedCases >= 4, "the inner cases did not draw the brick proxy");
  return medvistest::Failures() == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}

// One scene for the groups that render by hand: input 0 the sphere, SmoothProperty.
struct Scene
{
  vtkNew<vtkMedVisRaycastMapper> Mapper;
  vtkNew<vtkVolumeProperty> Property;
  vtkSmartPointer<vtkImageData> Image = medvistest::Sphere();
  medvistest::VolumeScene View{ Mapper, Property, 96, 96 };
  vtkNew<medvistest::ErrorObserver> Observer;
  Scene()
  {
    medvistest::SmoothProperty(this->Property);
    this->Mapper->SetInputData(this->Image);
    this->Mapper->AutoAdjustSampleDistancesOff();
    this->Mapper->SetSampleDistance(0.5);
    this->Observer->Watch(this->Mapper);
    this->View.Window->SetOffScreenRendering(1);
    vtkCamera* camera = this->View.Renderer->GetActiveCamera();
    camera->SetPosition(0.6, -0.5, 0.4);
    camera->SetFocalPoint(0, 0, 0);
    camera->SetViewUp(0, 0, 1);
  }
  vtkSmartPointer<vtkImageData> Render()
  {
    this->View.Renderer->ResetCamera();
    this->View.Window->Render();
    return medvistest::Capture(this->View.Window);
  }
};

// The reference of what `scene` shows now, compared with its last capture (8-bit steps).
bool AgainstReference(Scene& scene, vtkImageData* shot, double maxRmse, double maxError)
{
  vtkNew<vtkMedVisReferenceRaycaster> reference;
  reference->SetRenderer(scene.View.Renderer);
  reference->SetVolume(scene.View.Volume);
  reference->SetStepsPerVoxel(8);
  int* size = scene.View.Window->GetSize();
  reference->SetSize(size[0], size[1]);
  vtkNew<vtkMedVisImageMetrics> metrics;
  const bool compared = reference->Render() && metrics->Compare(shot, reference->GetOutput());
  const double rmse = 255.0 * metrics->GetRMSE(), worst = 255.0 * metrics->GetMaximumError();
  std::printf("  against the reference: rmse %.2f/255 (bound %g), max %.1f/255 (bound %g), "
              "footprint %lld\n",
    rmse, maxRmse, worst, maxError, static_cast<long long>(metrics->GetNumberOfFootprintPixels()));
  return compared && metrics->GetNumberOfFootprintPixels() > 100 && rmse <= maxRmse &&
    worst <= maxError;
}

std::vector<Case> ShadingCases()
{
  static const double z[3] = { 0, 0, 1 }, tilt[3] = { 1, 1, 0 };
  static const double c[3] = { 28.75, 28.75, 28.75 };
  static const double shift[3] = { 22, 12, -6 };
  return {
    { "both-shaded", "input 0 and the rotated, shifted overlay shaded, each its own material",
      [](ReferenceScene& s)
      {
        ShadeMaterial(s.Property, 0.2, 0.7, 0.3, 20.0);
        ShadeMaterial(
          AddOverlay(s, 1, OtherSphere(), Rigid(25, tilt, c, shift)), 0.3, 0.6, 0.6, 40.0);
      } },
    { "overlay-shaded", "only the overlay shaded: input 0 stays flat",
      [](ReferenceScene& s)
      {
        ShadeMaterial(
          AddOverlay(s, 1, OtherSphere(), Rigid(25, tilt, c, shift)), 0.3, 0.6, 0.6, 40.0);
      } },
    { "main-shaded", "only input 0 shaded: the overlay stays flat",
      [](ReferenceScene& s)
      {
        ShadeMaterial(s.Property, 0.2, 0.7, 0.3, 20.0);
        AddOverlay(s, 1, OtherSphere(), Rigid(25, tilt, c, shift));
      } },
    { "clip-shaded", "rotated, shifted overlay, a world clip plane, both shaded",
      [](ReferenceScene& s)
      {
        ShadeMaterial(s.Property, 0.2, 0.7, 0.3, 20.0);
        ShadeMaterial(
          AddOverlay(s, 1, OtherSphere(), Rigid(25, tilt, c, shift)), 0.3, 0.6, 0.6, 40.0);
        medvistest::Plane(s, 35, 30, 30, -0.6, 0.3, 0.74);
      } },
    { "cut-faces", "as clip-shaded, the cut faces shaded with the plane's normal",
      [](ReferenceScene& s)
      {
        ShadeMaterial(s.Property, 0.2, 0.7, 0.3, 20.0);
        ShadeMaterial(
          AddOverlay(s, 1, OtherSphere(), Rigid(25, tilt, c, shift)), 0.3, 0.6, 0.6, 40.0);
        medvistest::Plane(s, 35, 30, 30, -0.6, 0.3, 0.74);
        s.Mapper->CutFaceShadingOn();
        s.Mapper->SetCutFaceThickness(2.0);
      } },
    { "three-lights", "three overlays (1 and 3 shaded), a directional and a positional light",
      [](ReferenceScene& s)
      {
        const double a[3] = { 22, 12, -6 }, b[3] = { -20, 15, 5 }, d[3] = { 5, -25, 18 };
        ShadeMaterial(s.Property, 0.2, 0.7, 0.3, 20.0);
        ShadeMaterial(AddOverlay(s, 1, OtherSphere(), Rigid(25, tilt, c, a)), 0.3, 0.6, 0.6, 40.0);
        AddOverlay(s, 2, OtherSphere(VTK_SHORT), Rigid(-40, z, c, b), 0.0, 255.0);
        ShadeMaterial(
          AddOverlay(s, 3, medvistest::Sphere(20), Rigid(60, tilt, c, d)), 0.1, 0.9, 0.2, 10.0);
        vtkNew<vtkLight> key; // directional, from the upper left, warm
        key->SetLightTypeToSceneLight();
        key->SetPosition(-100, -80, 120);
        key->SetFocalPoint(30, 30, 30);
        key->SetColor(1.0, 0.9, 0.8);
        vtkNew<vtkLight> bulb; // positional, near the overlays, attenuated
        bulb->SetLightTypeToSceneLight();
        bulb->PositionalOn();
        bulb->SetConeAngle(180.0);
        bulb->SetPosition(90, -30, 70);
        bulb->SetFocalPoint(30, 30, 30);
        bulb->SetAttenuationValues(1.0, 0.002, 0.0);
        bulb->SetIntensity(0.7);
        s.Renderer->AddLight(key);
        s.Renderer->AddLight(bulb);
        s.Width = s.Height = 80;
      } },
    { "direction-shaded",
      "a shaded overlay with its own direction matrix and anisotropic spacing, registered",
      [](ReferenceScene& s)
      {
        // The sphere on 24 x 24 x 24 points of spacing 2.5 x 2 x 3, its axes turned by 30 deg
        // about z (the normals must turn with them: its gradient goes through its own frame).
        vtkSmartPointer<vtkImageData> image = OtherSphere();
        image->SetSpacing(2.5, 2.0, 3.0);
        const double a = 30.0 * 3.14159265358979323846 / 180.0;
        const double direction[9] = { std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a), 0, 0,
          0, 1 };
        image->SetDirectionMatrix(direction);
        ShadeMaterial(s.Property, 0.2, 0.7, 0.3, 20.0);
        ShadeMaterial(AddOverlay(s, 1, image, Rigid(-20, tilt, c, shift)), 0.3, 0.6, 0.6, 40.0);
      } },
    { "go-both", "gradient opacity on both inputs, both shaded, rotated and shifted overlay",
      [](ReferenceScene& s)
      {
        ShadeMaterial(s.Property, 0.2, 0.7, 0.3, 20.0);
        s.Property->SetGradientOpacity(GradientRamp(0.04));
        vtkVolumeProperty* p = AddOverlay(s, 1, OtherSphere(), Rigid(25, tilt, c, shift));
        ShadeMaterial(p, 0.3, 0.6, 0.6, 40.0);
        p->SetGradientOpacity(GradientRamp(0.03));
      } },
    { "go-overlay", "gradient opacity on the unshaded overlay only, with a clip plane",
      [](ReferenceScene& s)
      {
        vtkVolumeProperty* p = AddOverlay(s, 1, OtherSphere(), Rigid(25, tilt, c, shift));
        p->SetGradientOpacity(GradientRamp(0.03));
        medvistest::Plane(s, 35, 30, 30, -0.6, 0.3, 0.74);
      } },
    { "go-windowed", "overlay gradient opacity under a narrowed overlay window (function units)",
      [](ReferenceScene& s)
      {
        vtkVolumeProperty* p = AddOverlay(s, 1, OtherSphere(), Rigid(25, tilt, c, shift));
        p->SetGradientOpacity(GradientRamp(0.05));
        ShadeMaterial(p, 0.3, 0.6, 0.6, 40.0);
        s.Mapper->SetOverlayWindow(1, 0.1, 0.7);
      } },
    { "mip-shaded", "MIP with both properties shaded: shading plays no part, as for one input",
      [](ReferenceScene& s)
      {
        ShadeMaterial(s.Property, 0.2, 0.7, 0.3, 20.0);
        ShadeMaterial(
          AddOverlay(s, 1, OtherSphere(), Rigid(25, tilt, c, shift)), 0.3, 0.6, 0.6, 40.0);
        s.Mapper->SetBlendModeToMaximumIntensity();
      } },
  };
}

int RunShading()
{
  vtkNew<vtkRenderWindow> window;
  window->SetMultiSamples(0);
  window->SetOffScreenRendering(1);
  vtkNew<vtkRenderer> renderer;
  window->AddRenderer(renderer);
  for (const Case& c : ShadingCases())
  {
    ReferenceScene s;
    const medvistest::ReferenceResult m =
      medvistest::RenderAgainstReference(c.SetUp, window, renderer, s);
    renderer->RemoveAllLights(); // (a case's own lights stay with it)
    const bool passed = m.Compared && m.Drew && !m.GLError && m.Errors == 0 && m.Garbage == 0 &&
      m.RMSE <= s.MaxRMSE && m.MaxError <= s.MaxError && m.Footprint > 100;
    std::printf("%-16s rmse %6.2f/%-5g max %6.1f/%-5g garbage %lld footprint %6lld  mapper %.2fs "
                "ref %.2fs %s  (%s)\n",
      c.Name, m.RMSE, s.MaxRMSE, m.MaxError, s.MaxError, m.Garbage, m.Footprint, m.MapperSeconds,
      m.ReferenceSeconds, passed ? "ok" : "FAIL", c.What);
    MEDVIS_CHECK_MSG(passed,
      c.Name << ": drew " << m.Drew << ", compared " << m.Compared << ", mapper errors " << m.Errors
             << " (" << m.LastError << "), worst at " << m.Worst[0] << "," << m.Worst[1]);
  }
  // Shading is its own variant: turning an overlay's shading on builds one program, turning it
  // off again goes back to the unshaded one (no build) and the unshaded picture, pixel for pixel.
  // Shading changes the picture (the comparisons above can fail).
  {
    Scene s;
    vtkNew<vtkVolumeProperty> p;
    OverlayProperty(p);
    const double tilt[3] = { 1, 1, 0 }, c[3] = { 28.75, 28.75, 28.75 }, shift[3] = { 22, 12, -6 };
    s.Mapper->SetOverlayInputData(1, OtherSphere());
    s.Mapper->SetOverlayProperty(1, p);
    s.Mapper->SetOverlayMatrix(1, Rigid(25, tilt, c, shift));
    vtkSmartPointer<vtkImageData> flat = s.Render();
    const vtkIdType builds = s.Mapper->GetShaderBuildCount();
    ShadeMaterial(p, 0.3, 0.6, 0.6, 40.0);
    vtkSmartPointer<vtkImageData> shaded = s.Render();
    const vtkIdType shadedBuilds = s.Mapper->GetShaderBuildCount() - builds;
    p->ShadeOff();
    vtkSmartPointer<vtkImageData> again = s.Render();
    const vtkIdType againBuilds = s.Mapper->GetShaderBuildCount() - builds - shadedBuilds;
    const double changed = medvistest::MaxDifference(flat, shaded);
    const double back = medvistest::MaxDifference(flat, again);
    std::printf("variants: overlay shading on built %lld program(s), off again %lld; shaded "
                "differs by %.0f/255, unshaded again by %.0f/255 (must be 0)\n",
      static_cast<long long>(shadedBuilds), static_cast<long long>(againBuilds), 255.0 * changed,
      255.0 * back);
    CHECK(s.Mapper->GetLastRenderDrew() && s.Observer->Errors == 0);
    CHECK(shadedBuilds == 1 && againBuilds == 0 && changed > 8.0 / 255.0 && back == 0.0);
  }
  return medvistest::Failures() == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}

int RunSame()
{
  // One input, unit distance 1.
  double one = 0.0;
  {
    Scene a;
    a.Property->SetScalarOpacityUnitDistance(1.0);
    vtkSmartPointer<vtkImageData> single = a.Render();
    CHECK(a.Mapper->GetLastRenderDrew() && a.Observer->Errors == 0);
    // The same data twice on the same grid, unit distance 2 each.
    Scene b;
    b.Property->SetScalarOpacityUnitDistance(2.0);
    vtkNew<vtkVolumeProperty> twin;
    twin->DeepCopy(b.Property);
    b.Mapper->SetOverlayInputData(1, b.Image);
    b.Mapper->SetOverlayProperty(1, twin);
    vtkSmartPointer<vtkImageData> twice = b.Render();
    CHECK(b.Mapper->GetLastRenderDrew() && b.Observer->Errors == 0);
    one = medvistest::MaxDifference(single, twice);
    std::printf("composite: two identical inputs (u = 2) against one (u = 1): max difference "
                "%.2f/255 (bound 1)\n",
      255.0 * one);
    MEDVIS_CHECK_MSG(one <= 1.0 / 255.0 + 1e-9, "two identical inputs differ from one input");
    // And against a picture that is not the same (u = 2 alone): the comparison can fail.
    Scene c;
    c.Property->SetScalarOpacityUnitDistance(2.0);
    const double other = medvistest::MaxDifference(single, c.Render());
    std::printf("  (one input at u = 2 differs by %.1f/255: the check can fail)\n", 255.0 * other);
    CHECK(other > 4.0 / 255.0);
  }
  // Shaded: each input shaded with its own gradient (here the same) and material (the same):
  // the shaded colours are equal, so two identical shaded inputs draw one shaded input at u / 2.
  {
    Scene a;
    a.Property->SetScalarOpacityUnitDistance(1.0);
    ShadeMaterial(a.Property, 0.2, 0.7, 0.4, 20.0);
    vtkSmartPointer<vtkImageData> single = a.Render();
    CHECK(a.Mapper->GetLastRenderDrew() && a.Observer->Errors == 0);
    Scene b;
    b.Property->SetScalarOpacityUnitDistance(2.0);
    ShadeMaterial(b.Property, 0.2, 0.7, 0.4, 20.0);
    vtkNew<vtkVolumeProperty> twin;
    twin->DeepCopy(b.Property);
    b.Mapper->SetOverlayInputData(1, b.Image);
    b.Mapper->SetOverlayProperty(1, twin);
    vtkSmartPointer<vtkImageData> twice = b.Render();
    CHECK(b.Mapper->GetLastRenderDrew() && b.Observer->Errors == 0);
    const double shaded = medvistest::MaxDifference(single, twice);
    std::printf("composite, shaded: two identical shaded inputs (u = 2) against one (u = 1): max "
                "difference %.2f/255 (bound 1)\n",
      255.0 * shaded);
    MEDVIS_CHECK_MSG(
      shaded <= 1.0 / 255.0 + 1e-9, "two identical shaded inputs differ from one shaded input");
    // Against the unshaded single input: shading shows (the check can fail).
    Scene c;
    c.Property->SetScalarOpacityUnitDistance(1.0);
    const double flat = medvistest::MaxDifference(single, c.Render());
    std::printf("  (the unshaded input differs by %.1f/255: the check can fail)\n", 255.0 * flat);
    CHECK(flat > 4.0 / 255.0);
  }
  return medvistest::Failures() == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}

int RunWindowing()
{
  Scene s;
  const double axis[3] = { 1, 1, 0 }, centre[3] = { 28.75, 28.75, 28.75 },
               shift[3] = { 22, 12, -6 };
  vtkNew<vtkVolumeProperty> p;
  OverlayProperty(p);
  s.Mapper->SetOverlayInputData(1, OtherSphere());
  s.Mapper->SetOverlayProperty(1, p);
  s.Mapper->SetOverlayMatrix(1, Rigid(25, axis, centre, shift));
  vtkSmartPointer<vtkImageData> before = s.Render();
  CHECK(s.Mapper->GetLastRenderDrew() && s.Observer->Errors == 0);
  const vtkIdType volumes = s.Mapper->GetVolumeUploadCount();
  const vtkIdType tables = s.Mapper->GetTransferFunctionUploadCount();
  const vtkIdType shaders = s.Mapper->GetShaderBuildCount();
  std::printf("first frame: %lld volume uploads, %lld table uploads, %lld shader builds\n",
    static_cast<long long>(volumes), static_cast<long long>(tables),
    static_cast<long long>(shaders));
  CHECK(volumes == 2 && tables == 2);
  s.Mapper->SetOverlayWindow(1, 0.3, 0.8);
  vtkSmartPointer<vtkImageData> after = s.Render();
  s.Mapper->SetOverlayWindow(1, 0.2, 0.7);
  after = s.Render();
  const double changed = medvistest::MaxDifference(before, after);
  std::printf("after two overlay windows: %lld volume uploads, %lld table uploads, %lld shader "
              "builds more; the picture changed by up to %.1f/255\n",
    static_cast<long long>(s.Mapper->GetVolumeUploadCount() - volumes),
    static_cast<long long>(s.Mapper->GetTransferFunctionUploadCount() - tables),
    static_cast<long long>(s.Mapper->GetShaderBuildCount() - shaders), 255.0 * changed);
  CHECK(s.Mapper->GetVolumeUploadCount() == volumes);
  CHECK(s.Mapper->GetTransferFunctionUploadCount() == tables);
  CHECK(s.Mapper->GetShaderBuildCount() == shaders);
  CHECK(changed > 10.0 / 255.0);
  double w[2] = { 0, 0 };
  CHECK(s.Mapper->GetOverlayWindow(1, w) && w[0] == 0.2 && w[1] == 0.7);
  MEDVIS_CHECK_MSG(AgainstReference(s, after, 1.5, 12.0), "windowed overlay against the reference");
  // Input 0's window and the overlay's are independent.
  s.Mapper->SetWindow(0.1, 0.9);
  vtkSmartPointer<vtkImageData> both = s.Render();
  CHECK(s.Mapper->GetVolumeUploadCount() == volumes);
  MEDVIS_CHECK_MSG(AgainstReference(s, both, 1.5, 12.0), "both windows against the reference");
  // Removing the overlay frees its texture and table: its float voxels and 4096 RGBA floats
  // (skipping off, so that input 0 alone builds no brick grid in their place).
  s.Mapper->EmptySpaceSkippingOff();
  s.Render();
  const vtkIdType bytes = s.Mapper->GetGPUMemoryBytes();
  s.Mapper->RemoveOverlay(1);
  s.Render();
  const vtkIdType expected = 24 * 24 * 24 * 4 + 4096 * 4 * 4;
  std::printf("GPU memory with the overlay %lld bytes, without %lld (expected %lld less)\n",
    static_cast<long long>(bytes), static_cast<long long>(s.Mapper->GetGPUMemoryBytes()),
    static_cast<long long>(expected));
  CHECK(bytes - s.Mapper->GetGPUMemoryBytes() == expected && s.Mapper->GetLastRenderDrew());
  return medvistest::Failures() == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}

int RunBad()
{
  struct Bad
  {
    const char* Name;
    const char* Expect; // a word of the error
    std::function<void(Scene&, vtkVolumeProperty*)> SetUp;
  };
  const std::vector<Bad> cases = {
    { "two-components", "components",
      [](Scene& s, vtkVolumeProperty* p)
      {
        vtkNew<vtkImageData> two;
        two->SetDimensions(8, 8, 8);
        two->AllocateScalars(VTK_FLOAT, 2);
        std::fill_n(static_cast<float*>(two->GetScalarPointer()), 2 * 512, 0.5f);
        s.Mapper->SetOverlayInputData(1, two);
        s.Mapper->SetOverlayProperty(1, p);
      } },
    { "missing-property", "vtkVolumeProperty",
      [](Scene& s, vtkVolumeProperty*) { s.Mapper->SetOverlayInputData(1, OtherSphere()); } },
    { "singular-registration", "singular",
      [](Scene& s, vtkVolumeProperty* p)
      {
        vtkNew<vtkMatrix4x4> m;
        m->SetElement(2, 2, 0.0); // flattens z
        s.Mapper->SetOverlayInputData(1, OtherSphere());
        s.Mapper->SetOverlayProperty(1, p);
        s.Mapper->SetOverlayMatrix(1, m);
      } },
    { "projective-registration", "affine",
      [](Scene& s, vtkVolumeProperty* p)
      {
        vtkNew<vtkMatrix4x4> m;
        m->SetElement(3, 0, 0.01);
        s.Mapper->SetOverlayInputData(1, OtherSphere());
        s.Mapper->SetOverlayProperty(1, p);
        s.Mapper->SetOverlayMatrix(1, m);
      } },
    { "additive", "blending",
      [](Scene& s, vtkVolumeProperty* p)
      {
        s.Mapper->SetOverlayInputData(1, OtherSphere());
        s.Mapper->SetOverlayProperty(1, p);
        s.Mapper->SetBlendModeToAdditive();
      } },
    { "cropping", "cropping",
      [](Scene& s, vtkVolumeProperty* p)
      {
        s.Mapper->SetOverlayInputData(1, OtherSphere());
        s.Mapper->SetOverlayProperty(1, p);
        s.Mapper->CroppingOn();
      } },
    { "no-scalars", "scalars",
      [](Scene& s, vtkVolumeProperty* p)
      {
        vtkNew<vtkImageData> empty;
        empty->SetDimensions(4, 4, 4);
        s.Mapper->SetOverlayInputData(1, empty);
        s.Mapper->SetOverlayProperty(1, p);
      } },
  };
  for (const Bad& b : cases)
  {
    Scene s;
    vtkNew<vtkVolumeProperty> p;
    OverlayProperty(p);
    b.SetUp(s, p);
    s.Render();
    const bool glError = glGetError() != GL_NO_ERROR;
    const bool named = s.Observer->LastError.find(b.Expect) != std::string::npos;
    // The message alone (the observer's text starts with VTK's "ERROR: In file, line" header,
    // which ctest would take for an unexpected error).
    std::string message = s.Observer->LastError;
    const size_t colon = message.find("): ");
    message = colon == std::string::npos ? std::string() : message.substr(colon + 3);
    while (!message.empty() && (message.back() == '\n' || message.back() == ' '))
    {
      message.pop_back();
    }
    std::printf("%-24s drew %d, errors %d, GL error %d: %s\n", b.Name,
      s.Mapper->GetLastRenderDrew() ? 1 : 0, s.Observer->Errors, glError ? 1 : 0, message.c_str());
    MEDVIS_CHECK_MSG(
      !s.Mapper->GetLastRenderDrew() && s.Observer->Errors >= 1 && named && !glError, b.Name);
    // The reference refuses it too.
    vtkNew<vtkMedVisReferenceRaycaster> reference;
    vtkNew<medvistest::ErrorObserver> refObserver;
    refObserver->Watch(reference);
    reference->SetRenderer(s.View.Renderer);
    reference->SetVolume(s.View.Volume);
    reference->SetSize(16, 16);
    MEDVIS_CHECK_MSG(!reference->Render() && refObserver->Errors == 1, b.Name << " (reference)");
  }
  // A bad input number is an error and changes nothing.
  {
    Scene s;
    s.Mapper->SetOverlayInputData(4, OtherSphere());
    s.Mapper->SetOverlayInputData(0, OtherSphere());
    CHECK(s.Observer->Errors == 2 && s.Mapper->GetNumberOfOverlays() == 0);
  }
  return medvistest::Failures() == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}

//------------------------------------------------------------------------------
// The PET/CT scene. The CT: the shared whole-body CT (HU from vtkDICOMImageReader) shrunk by
// block means of 4 x 4 x 2 voxels (128 x 128 x 134 voxels of 3.9 x 3.9 x 5 mm). The PET, derived
// from it at test time (deterministic, our own code):
//  1. a grid of 4 mm voxels over the CT's box, in the PET's own data frame;
//  2. a registration PET data -> CT data: 4 degrees about z and 3 about x through the CT's centre,
//     then a shift of (6, -4, 8) mm (the PET sits a little rotated and shifted, as a PET/CT
//     from two scans would before registration is perfect);
//  3. at each PET voxel the CT's HU at its registered position (trilinear in the shrunk CT;
//     outside the CT: air), mapped to an uptake: air and lung (< -400 HU) 0.1, fat (-400..-50)
//     0.4, soft tissue (-50..300) 1.0, bone (>= 300) 0.6 (SUV-like units);
//  4. three hot spots where the anatomy puts soft tissue: in three axial bands (10-20%, 45-55%,
//     75-85% of the CT's z extent) the centroid of the soft-tissue voxels, each a Gaussian of
//     sigma 14 mm and height 8 times the soft-tissue indicator there (a lesion-like blob that
//     stays in tissue).
// The PET is float; the CT short. Shown: grey CT, a hot-iron PET over SUV 0..10 (windowed 0..9:
// only the hot spots are opaque enough to show), a world clip plane through the CT's centre
// keeping the half z < centre of both inputs (it cuts through the middle hot spot).
vtkSmartPointer<vtkImageData> ShrinkCT(vtkImageData* ct)
{
  int dims[3];
  ct->GetDimensions(dims);
  double spacing[3], origin[3];
  ct->GetSpacing(spacing);
  ct->GetOrigin(origin);
  const int f[3] = { 4, 4, 2 };
  int out[3];
  for (int a = 0; a < 3; ++a)
  {
    out[a] = dims[a] / f[a];
  }
  vtkNew<vtkImageData> image;
  image->SetDimensions(out);
  image->SetSpacing(spacing[0] * f[0], spacing[1] * f[1], spacing[2] * f[2]);
  image->SetOrigin(origin[0] + 0.5 * (f[0] - 1) * spacing[0],
    origin[1] + 0.5 * (f[1] - 1) * spacing[1], origin[2] + 0.5 * (f[2] - 1) * spacing[2]);
  image->AllocateScalars(VTK_SHORT, 1);
  short* dst = static_cast<short*>(image->GetScalarPointer());
  vtkDataArray* src = ct->GetPointData()->GetScalars();
  for (int k = 0; k < out[2]; ++k)
    for (int j = 0; j < out[1]; ++j)
      for (int i = 0; i < out[0]; ++i)
      {
        double sum = 0.0;
        for (int c = 0; c < f[2]; ++c)
          for (int b = 0; b < f[1]; ++b)
            for (int a = 0; a < f[0]; ++a)
            {
              sum += src->GetComponent(
                (static_cast<vtkIdType>(k * f[2] + c) * dims[1] + (j * f[1] + b)) * dims[0] +
                  (i * f[0] + a),
                0);
            }
        const double hu = sum / (f[0] * f[1] * f[2]);
        dst[(static_cast<vtkIdType>(k) * out[1] + j) * out[0] + i] =
          static_cast<short>(std::max(-1024.0, std::min(3071.0, std::round(hu))));
      }
  return image;
}

double TrilinearHU(vtkImageData* ct, const double x[3])
{
  int dims[3];
  ct->GetDimensions(dims);
  double* o = ct->GetOrigin();
  double* sp = ct->GetSpacing();
  const short* v = static_cast<const short*>(ct->GetScalarPointer());
  double idx[3];
  int i0[3];
  double w[3];
  for (int a = 0; a < 3; ++a)
  {
    idx[a] = (x[a] - o[a]) / sp[a];
    if (idx[a] < 0.0 || idx[a] > dims[a] - 1)
    {
      return -1024.0; // outside the CT: air
    }
    i0[a] = std::min(dims[a] - 2, static_cast<int>(std::floor(idx[a])));
    w[a] = idx[a] - i0[a];
  }
  double sum = 0.0;
  for (int c = 0; c < 8; ++c)
  {
    const int ii = i0[0] + (c & 1), jj = i0[1] + ((c >> 1) & 1), kk = i0[2] + ((c >> 2) & 1);
    const double weight =
      ((c & 1) ? w[0] : 1 - w[0]) * ((c & 2) ? w[1] : 1 - w[1]) * ((c & 4) ? w[2] : 1 - w[2]);
    sum += weight * v[(static_cast<vtkIdType>(kk) * dims[1] + jj) * dims[0] + ii];
  }
  return sum;
}

double Uptake(double hu)
{
  return hu < -400.0 ? 0.1 : (hu < -50.0 ? 0.4 : (hu < 300.0 ? 1.0 : 0.6));
}

vtkSmartPointer<vtkImageData> PetFromCT(vtkImageData* ct, vtkMatrix4x4* registration)
{
  double bounds[6];
  ct->GetBounds(bounds);
  const double step = 4.0;
  int dims[3];
  for (int a = 0; a < 3; ++a)
  {
    dims[a] = static_cast<int>(std::floor((bounds[2 * a + 1] - bounds[2 * a]) / step)) + 1;
  }
  vtkNew<vtkImageData> pet;
  pet->SetDimensions(dims);
  pet->SetSpacing(step, step, step);
  pet->SetOrigin(bounds[0], bounds[2], bounds[4]);
  pet->AllocateScalars(VTK_FLOAT, 1);
  float* out = static_cast<float*>(pet->GetScalarPointer());
  const vtkIdType n = static_cast<vtkIdType>(dims[0]) * dims[1] * dims[2];
  std::vector<double> hu(n);
  for (vtkIdType id = 0; id < n; ++id)
  {
    const int i = static_cast<int>(id % dims[0]), j = static_cast<int>((id / dims[0]) % dims[1]),
              k = static_cast<int>(id / (static_cast<vtkIdType>(dims[0]) * dims[1]));
    const double p[4] = { bounds[0] + i * step, bounds[2] + j * step, bounds[4] + k * step, 1.0 };
    double q[4];
    registration->MultiplyPoint(p, q);
    hu[id] = TrilinearHU(ct, q);
    out[id] = static_cast<float>(Uptake(hu[id]));
  }
  // Hot spots: the soft-tissue centroid of three axial bands (PET frame).
  const double bands[3][2] = { { 0.10, 0.20 }, { 0.45, 0.55 }, { 0.75, 0.85 } };
  for (const auto& band : bands)
  {
    double sum[3] = { 0, 0, 0 };
    double count = 0;
    for (vtkIdType id = 0; id < n; ++id)
    {
      const int k = static_cast<int>(id / (static_cast<vtkIdType>(dims[0]) * dims[1]));
      const double fz = static_cast<double>(k) / (dims[2] - 1);
      if (fz < band[0] || fz > band[1] || hu[id] < -50.0 || hu[id] >= 300.0)
      {
        continue;
      }
      sum[0] += id % dims[0];
      sum[1] += (id / dims[0]) % dims[1];
      sum[2] += k;
      count += 1;
    }
    if (count == 0)
    {
      continue;
    }
    const double centre[3] = { sum[0] / count, sum[1] / count, sum[2] / count };
    std::printf("hot spot at PET voxel (%.1f, %.1f, %.1f) from %.0f soft-tissue voxels\n",
      centre[0], centre[1], centre[2], count);
    const double sigma = 14.0 / step; // voxels
    for (vtkIdType id = 0; id < n; ++id)
    {
      const double d[3] = { id % dims[0] - centre[0], (id / dims[0]) % dims[1] - centre[1],
        id / (static_cast<vtkIdType>(dims[0]) * dims[1]) - centre[2] };
      const double r2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
      if (r2 < 16.0 * sigma * sigma && hu[id] >= -50.0 && hu[id] < 300.0)
      {
        out[id] += static_cast<float>(8.0 * std::exp(-0.5 * r2 / (sigma * sigma)));
      }
    }
  }
  return pet;
}

int RunPetCT(int argc, char* argv[], const std::string& data, const std::string& baseline,
  double maxRmse, double maxError, bool shade)
{
  const std::string ctFolder = data + "/ct-wholebody-tcga-thca";
  if (data.empty() || !vtksys::SystemTools::FileIsDirectory(ctFolder))
  {
    std::cerr << "SKIPPED: the real CT (-data, MEDVIS_DATA_DIR) was not found at " << ctFolder
              << ": reported as skipped, not passed.\n";
    return 125;
  }
  if (baseline.empty() || maxRmse < 0.0 || maxError < 0.0)
  {
    std::cerr << "ERROR: -V, -max-rmse and -max-error are required\n";
    return EXIT_FAILURE;
  }
  vtkNew<vtkDICOMImageReader> reader;
  reader->SetDirectoryName(ctFolder.c_str());
  reader->Update();
  vtkSmartPointer<vtkImageData> ct = ShrinkCT(reader->GetOutput());
  double centre[3];
  ct->GetCenter(centre);
  vtkNew<vtkTransform> t;
  t->PostMultiply();
  t->Translate(-centre[0], -centre[1], -centre[2]);
  t->RotateZ(4.0);
  t->RotateX(3.0);
  t->Translate(centre[0] + 6.0, centre[1] - 4.0, centre[2] + 8.0);
  vtkNew<vtkMatrix4x4> registration;
  registration->DeepCopy(t->GetMatrix());
  vtkSmartPointer<vtkImageData> pet = PetFromCT(ct, registration);

  vtkNew<vtkMedVisRaycastMapper> mapper;
  mapper->SetInputData(ct);
  vtkNew<vtkVolumeProperty> property;
  vtkNew<vtkColorTransferFunction> grey;
  grey->AddRGBPoint(-1024.0, 0.0, 0.0, 0.0);
  grey->AddRGBPoint(-200.0, 0.45, 0.45, 0.45);
  grey->AddRGBPoint(300.0, 0.8, 0.8, 0.8);
  grey->AddRGBPoint(1500.0, 1.0, 1.0, 1.0);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(-1024.0, 0.0);
  opacity->AddPoint(-300.0, 0.0);
  opacity->AddPoint(0.0, 0.08);
  opacity->AddPoint(300.0, 0.25);
  opacity->AddPoint(1500.0, 0.6);
  property->SetColor(grey);
  property->SetScalarOpacity(opacity);
  property->SetInterpolationTypeToLinear();
  property->SetScalarOpacityUnitDistance(4.0);

  vtkNew<vtkVolumeProperty> hot;
  vtkNew<vtkColorTransferFunction> iron;
  iron->AddRGBPoint(0.0, 0.0, 0.0, 0.0);
  iron->AddRGBPoint(3.0, 0.8, 0.0, 0.0);
  iron->AddRGBPoint(6.0, 1.0, 0.6, 0.0);
  iron->AddRGBPoint(10.0, 1.0, 1.0, 0.8);
  vtkNew<vtkPiecewiseFunction> uptake;
  uptake->AddPoint(0.0, 0.0);
  uptake->AddPoint(1.5, 0.0);
  uptake->AddPoint(3.0, 0.5);
  uptake->AddPoint(6.0, 0.9);
  uptake->AddPoint(10.0, 1.0);
  hot->SetColor(iron);
  hot->SetScalarOpacity(uptake);
  hot->SetInterpolationTypeToLinear();
  hot->SetScalarOpacityUnitDistance(2.0);
  mapper->SetOverlayInputData(1, pet);
  mapper->SetOverlayProperty(1, hot);
  mapper->SetOverlayMatrix(1, registration);
  mapper->SetOverlayWindow(1, 0.0, 9.0);
  if (shade)
  {
    // Both inputs shaded under the renderer's headlight: the CT's surfaces, the hot spots'
    // blobs with a brighter, glossier material of their own (vtkMedVisOverlays.h).
    ShadeMaterial(property, 0.3, 0.7, 0.2, 10.0);
    ShadeMaterial(hot, 0.5, 0.6, 0.4, 30.0);
  }
  vtkNew<vtkPlane> plane; // keeps the half z < centre of both inputs: it cuts the middle hot spot
  plane->SetOrigin(centre);
  plane->SetNormal(0.0, 0.0, -1.0);
  mapper->AddClippingPlane(plane);

  medvistest::VolumeScene scene(mapper, property, 200, 280);
  vtkNew<medvistest::ErrorObserver> observer;
  observer->Watch(mapper);
  vtkCamera* camera = scene.Renderer->GetActiveCamera();
  camera->SetFocalPoint(0, 0, 0);
  camera->SetPosition(0.3, -1.0, 0.15);
  camera->SetViewUp(0, 0, -1);
  scene.Renderer->ResetCamera();
  camera->Zoom(1.5);
  mapper->AutoAdjustSampleDistancesOff();
  mapper->SetSampleDistance(1.0);
  scene.Window->Render();
  CHECK(mapper->GetLastRenderDrew() && observer->Errors == 0);
  vtkSmartPointer<vtkImageData> shot = medvistest::Capture(scene.Window);

  if (medvistest::CompareWithBaseline(argc, argv, scene.Window, 0.05) != EXIT_SUCCESS)
  {
    return EXIT_FAILURE;
  }
  // Empty-space skipping with the overlay is exact: the same frame without it, pixel for pixel
  // (and the bricks leapt over, so that the comparison means something).
  mapper->WorkCountingOn();
  scene.Window->Render();
  const vtkIdType leapt = mapper->GetLastWorkCount(vtkMedVisRaycastMapper::WORK_BRICKS_LEAPT);
  const vtkIdType samplesOn = mapper->GetLastWorkCount(vtkMedVisRaycastMapper::WORK_SAMPLES);
  mapper->EmptySpaceSkippingOff();
  scene.Window->Render();
  const vtkIdType samplesOff = mapper->GetLastWorkCount(vtkMedVisRaycastMapper::WORK_SAMPLES);
  vtkSmartPointer<vtkImageData> unskipped = medvistest::Capture(scene.Window);
  const double skipDiff = medvistest::MaxDifference(shot, unskipped);
  std::printf("skipping on against off: max %.0f/255 (must be 0), %lld bricks leapt, samples %lld "
              "on, %lld off\n",
    255.0 * skipDiff, static_cast<long long>(leapt), static_cast<long long>(samplesOn),
    static_cast<long long>(samplesOff));
  MEDVIS_CHECK_MSG(skipDiff == 0.0 && leapt > 0 && samplesOn < samplesOff,
    "PET/CT: skipping with the overlay changes the picture or skips nothing");
  mapper->EmptySpaceSkippingOn();
  mapper->WorkCountingOff();
  vtkNew<vtkPNGReader> png;
  if (!png->CanReadFile(baseline.c_str()))
  {
    std::cerr << "ERROR: cannot read the baseline " << baseline << "\n";
    return EXIT_FAILURE;
  }
  png->SetFileName(baseline.c_str());
  png->Update();
  vtkNew<vtkMedVisImageMetrics> metrics;
  const bool compared = metrics->Compare(shot, png->GetOutput());
  const double rmse = 255.0 * metrics->GetRMSE(), worst = 255.0 * metrics->GetMaximumError();
  std::printf("against %s: RMSE %.4f/255 (bound %g), max %.1f/255 (bound %g), footprint %lld\n",
    baseline.c_str(), rmse, maxRmse, worst, maxError,
    static_cast<long long>(metrics->GetNumberOfFootprintPixels()));
  MEDVIS_CHECK_MSG(compared && metrics->GetNumberOfFootprintPixels() > 1000 && rmse <= maxRmse &&
      worst <= maxError,
    "numeric comparison with the baseline");

  // The reference of the same scene (coarser reference steps: 4 per voxel of the CT's 3.9 mm).
  vtkNew<vtkMedVisReferenceRaycaster> reference;
  reference->SetRenderer(scene.Renderer);
  reference->SetVolume(scene.Volume);
  // Shaded: 8 per voxel, as the normals' central differences make the midpoint rule's error at
  // 4 per voxel reach the bound by itself (RMSE 1.00 at 4, 0.79 at 8, 0.76 at 16 when written).
  reference->SetStepsPerVoxel(shade ? 8 : 4);
  reference->SetSize(200, 280);
  vtkNew<vtkMedVisImageMetrics> refMetrics;
  const bool referenced = reference->Render() && refMetrics->Compare(shot, reference->GetOutput());
  const double refRmse = 255.0 * refMetrics->GetRMSE();
  const double refWorst = 255.0 * refMetrics->GetMaximumError();
  std::printf("against the reference (%.1f s): RMSE %.2f/255 (bound 1), max %.1f/255 (bound "
              "8), footprint %lld\n",
    reference->GetRenderTime(), refRmse, refWorst,
    static_cast<long long>(refMetrics->GetNumberOfFootprintPixels()));
  MEDVIS_CHECK_MSG(referenced && refMetrics->GetNumberOfFootprintPixels() > 1000 &&
      refRmse <= 1.0 && refWorst <= 8.0,
    "PET/CT against the reference");
  return medvistest::Failures() == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
}

int TestMedVisRaycastOverlays(int argc, char* argv[])
{
  std::string group, data, baseline;
  double maxRmse = -1.0, maxError = -1.0;
  bool shade = false;
  for (int i = 1; i < argc; ++i)
  {
    if (!std::strcmp(argv[i], "-shade"))
      shade = true;
  }
  for (int i = 1; i + 1 < argc; ++i)
  {
    if (!std::strcmp(argv[i], "-group"))
      group = argv[i + 1];
    else if (!std::strcmp(argv[i], "-data"))
      data = argv[i + 1];
    else if (!std::strcmp(argv[i], "-V"))
      baseline = argv[i + 1];
    else if (!std::strcmp(argv[i], "-max-rmse"))
      maxRmse = std::atof(argv[i + 1]);
    else if (!std::strcmp(argv[i], "-max-error"))
      maxError = std::atof(argv[i + 1]);
  }
  if (group == "same")
    return RunSame();
  if (group == "reference")
    return RunReference();
  if (group == "windowing")
    return RunWindowing();
  if (group == "bad")
    return RunBad();
  if (group == "skipping")
    return RunSkipping();
  if (group == "shading")
    return RunShading();
  if (group == "petct")
    return RunPetCT(argc, argv, data, baseline, maxRmse, maxError, shade);
  std::cerr << "ERROR: -group same|reference|shading|windowing|skipping|bad|petct is required\n";
  return EXIT_FAILURE;
}

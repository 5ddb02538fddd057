// The reference raycaster's surface modes (issue 7) against exact answers: the gradient
// definition on a linear field under spacing, direction matrix and vtkVolume matrix; shading of
// a ramp (a plane-like field: one normal everywhere) under a headlight, scene and camera lights
// against the Lambert/Blinn-Phong formula; gradient opacity on a ramp (with and without a
// window); isosurfaces of the analytic sphere (hit position and normal against the exact
// sphere, several iso values at once, windowing); DRR of a box (1 - exp(-mu L)) with windows;
// 2D transfer functions (exact axes on a ramp, equality with the 1D functions, selecting the
// sphere's boundary); cut faces shaded with the plane normal; convergence on the head.
//
//   TestMedVisReferenceSurfaces [-report FILE.md]   (the report holds the measured figures)
#include "MedVisIsoSurfaceMetrics.h"
#include "MedVisTestHelpers.h"

#include "Private/vtkMedVisRayGeometry.h"
#include "Private/vtkMedVisShading.h"
#include "vtkContourValues.h"
#include "vtkFloatArray.h"
#include "vtkLight.h"
#include "vtkMatrix3x3.h"
#include "vtkMatrix4x4.h"
#include "vtkMedVisAnalyticPhantomSource.h"
#include "vtkMedVisHeadPhantomSource.h"
#include "vtkMedVisImageMetrics.h"
#include "vtkMedVisRaycastMapper.h"
#include "vtkMedVisReferenceRaycaster.h"
#include "vtkPlane.h"
#include "vtkPlaneCollection.h"
#include "vtkTransform.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <random>
#include <sstream>

namespace
{
std::ostringstream report;

void CheckNear(const char* what, double got, double expected, double tol)
{
  const bool ok = std::abs(got - expected) <= tol;
  std::printf("%-60s got %.7f expected %.7f %s\n", what, got, expected, ok ? "ok" : "FAIL");
  MEDVIS_CHECK_MSG(
    ok, what << ": got " << got << ", expected " << expected << " (tol " << tol << ")");
}

void CheckBelow(const char* what, double got, double bound)
{
  const bool ok = got <= bound;
  std::printf("%-60s got %.7f bound %.7f %s\n", what, got, bound, ok ? "ok" : "FAIL");
  MEDVIS_CHECK_MSG(ok, what << ": got " << got << ", bound " << bound);
}

double Channel(vtkImageData* image, int x, int y, int c)
{
  return image->GetScalarComponentAsDouble(x, y, 0, c);
}

// The scene every check uses: a window-less renderer, our mapper for the settings, a reference.
struct Scene
{
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkMedVisRaycastMapper> Mapper;
  vtkNew<vtkVolumeProperty> Property;
  vtkNew<vtkVolume> Volume;
  vtkNew<vtkMedVisReferenceRaycaster> Reference;
  vtkCamera* Camera = nullptr;

  Scene()
  {
    this->Volume->SetMapper(this->Mapper);
    this->Volume->SetProperty(this->Property);
    this->Renderer->AddVolume(this->Volume);
    this->Reference->SetRenderer(this->Renderer);
    this->Reference->SetVolume(this->Volume);
    this->Reference->SetSize(41, 41);
    this->Camera = this->Renderer->GetActiveCamera();
  }

  void Look(const double focal[3], const double direction[3], bool parallel, double distance = 200)
  {
    this->Camera->SetFocalPoint(focal[0], focal[1], focal[2]);
    this->Camera->SetPosition(focal[0] + distance * direction[0],
      focal[1] + distance * direction[1], focal[2] + distance * direction[2]);
    const double up[3] = { std::abs(direction[1]) > 0.9 ? 1.0 : 0.0,
      std::abs(direction[1]) > 0.9 ? 0.0 : 1.0, 0.0 };
    this->Camera->SetViewUp(up[0], up[1], up[2]);
    this->Camera->SetParallelProjection(parallel);
    this->Camera->SetParallelScale(30);
    this->Camera->SetViewAngle(20);
    this->Camera->SetClippingRange(distance - 80, distance + 80);
  }

  bool Render()
  {
    const bool ok = this->Reference->Render();
    MEDVIS_CHECK_MSG(ok, "the reference failed to render");
    return ok;
  }
};

void ConstantColor(
  vtkVolumeProperty* p, double r, double g, double b, double alpha, double lo = 0, double hi = 1)
{
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(lo, r, g, b);
  color->AddRGBPoint(hi, r, g, b);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(lo, alpha);
  opacity->AddPoint(hi, alpha);
  p->SetColor(color);
  p->SetScalarOpacity(opacity);
  p->SetInterpolationTypeToLinear();
}

vtkSmartPointer<vtkImageData> Ramp(int type = VTK_DOUBLE)
{
  // 0 .. 1 along x over 31 mm: |g| = 1/31 per mm everywhere.
  vtkNew<vtkMedVisAnalyticPhantomSource> ramp;
  ramp->SetPhantomToLinearRamp();
  ramp->SetDimensions(32, 8, 8);
  ramp->SetPhysicalSize(31, 7, 7);
  ramp->SetCenter(15.5, 3.5, 3.5);
  ramp->SetRampOffset(0.0);
  ramp->SetRampSlope(1.0 / 31.0);
  ramp->SetOutputScalarType(type);
  ramp->Update();
  return ramp->GetOutput();
}

// ---- 1. The gradient definition -----------------------------------------------------------
void TestGradientDefinition()
{
  // A linear field a.x_data + b on an anisotropic, rotated grid, placed by a vtkVolume matrix
  // with rotation, non-uniform scale and translation: the world gradient is M^-T a exactly,
  // at any point, faces and corners included.
  vtkNew<vtkImageData> image;
  image->SetDimensions(6, 5, 4);
  image->SetSpacing(0.5, 1.0, 2.0);
  image->SetOrigin(1.0, -2.0, 3.0);
  vtkNew<vtkTransform> rotation;
  rotation->RotateWXYZ(37.0, 1.0, 2.0, 0.5);
  vtkNew<vtkMatrix3x3> direction;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      direction->SetElement(r, c, rotation->GetMatrix()->GetElement(r, c));
  image->SetDirectionMatrix(direction);
  image->AllocateScalars(VTK_DOUBLE, 1);
  const glm::dvec3 a(0.3, -1.7, 2.2);
  const double b = 5.0;
  int dims[3];
  image->GetDimensions(dims);
  for (int k = 0; k < dims[2]; ++k)
    for (int j = 0; j < dims[1]; ++j)
      for (int i = 0; i < dims[0]; ++i)
      {
        double p[3];
        const int ijk[3] = { i, j, k };
        image->TransformIndexToPhysicalPoint(ijk, p);
        image->SetScalarComponentFromDouble(
          i, j, k, 0, glm::dot(a, glm::dvec3(p[0], p[1], p[2])) + b);
      }
  vtkNew<vtkTransform> placement;
  placement->Translate(10, 20, 30);
  placement->RotateWXYZ(-20.0, 0.0, 1.0, 1.0);
  placement->Scale(1.0, 2.0, 0.5);
  const medvis::VolumeFrames frames = medvis::ComputeVolumeFrames(image, placement->GetMatrix());
  const glm::dmat3 toWorld = medvis::IndexGradientToWorld(frames.IndexToWorld);
  const glm::dmat3 m = glm::dmat3(medvis::ToGlm(placement->GetMatrix()));
  const glm::dvec3 expected = glm::transpose(glm::inverse(m)) * a;
  const glm::ivec3 n(dims[0], dims[1], dims[2]);
  auto trilinear = [&](const glm::dvec3& q)
  {
    int i0[3], i1[3];
    double w[3];
    for (int ax = 0; ax < 3; ++ax)
    {
      const double x = std::min<double>(n[ax] - 1, std::max(0.0, q[ax]));
      i0[ax] = std::min(n[ax] - 1, static_cast<int>(std::floor(x)));
      i1[ax] = std::min(n[ax] - 1, i0[ax] + 1);
      w[ax] = x - i0[ax];
    }
    double v = 0.0;
    for (int c = 0; c < 8; ++c)
    {
      const int ii = (c & 1) ? i1[0] : i0[0], jj = (c & 2) ? i1[1] : i0[1],
                kk = (c & 4) ? i1[2] : i0[2];
      const double weight =
        ((c & 1) ? w[0] : 1 - w[0]) * ((c & 2) ? w[1] : 1 - w[1]) * ((c & 4) ? w[2] : 1 - w[2]);
      v += weight * image->GetScalarComponentAsDouble(ii, jj, kk, 0);
    }
    return v;
  };
  std::mt19937 rng(7);
  double worst = 0.0;
  for (int t = 0; t < 2000; ++t)
  {
    glm::dvec3 p;
    for (int ax = 0; ax < 3; ++ax)
    {
      std::uniform_real_distribution<double> u(0.0, n[ax] - 1.0);
      p[ax] = u(rng);
      if (t % 4 == 0 && ax == t % 3)
      {
        p[ax] = (t % 8 == 0) ? 0.0 : n[ax] - 1.0; // on a face
      }
    }
    const glm::dvec3 g = toWorld * medvis::IndexGradient(trilinear, p, n);
    worst = std::max(worst, glm::length(g - expected) / glm::length(expected));
  }
  CheckBelow("gradient of a linear field, world frame (relative error)", worst, 1e-12);
  report << "- gradient of a linear field (anisotropic, rotated grid, vtkVolume matrix with "
            "non-uniform scale), 2000 points incl. faces: largest relative error "
         << worst << "\n";
}

// ---- 2. Shading of a ramp: one normal, n = -x ---------------------------------------------
void TestShading()
{
  Scene s;
  s.Mapper->SetInputData(Ramp());
  const double c[3] = { 0.8, 0.6, 0.4 };
  ConstantColor(s.Property, c[0], c[1], c[2], 0.1);
  s.Property->SetScalarOpacityUnitDistance(4.0);
  s.Property->ShadeOn();
  const double ka = 0.2, kd = 0.6, ks = 0.3, power = 8.0;
  s.Property->SetAmbient(ka);
  s.Property->SetDiffuse(kd);
  s.Property->SetSpecular(ks);
  s.Property->SetSpecularPower(power);
  const double focal[3] = { 15.5, 3.5, 3.5 };
  const double theta = 50.0 * 3.14159265358979323846 / 180.0;
  const glm::dvec3 n(-1.0, 0.0, 0.0);
  // Every sample has the same shaded colour c', so rgb = c' * alpha in every pixel.
  auto shadedRatio = [&](int channel)
  {
    vtkImageData* out = s.Reference->GetOutput();
    const double alpha = Channel(out, 20, 20, 3);
    MEDVIS_CHECK_MSG(alpha > 0.05, "the shading probe pixel is empty");
    return Channel(out, 20, 20, channel) / alpha;
  };
  for (int side = 0; side < 2; ++side)
  {
    for (bool twoSided : { true, false })
    {
      // Camera at +x (side 0: looking at the faces n points away from) or -x (side 1).
      const double sign = side == 0 ? 1.0 : -1.0;
      const double dir[3] = { sign * std::cos(theta), 0.0, std::sin(theta) };
      s.Look(focal, dir, true);
      s.Renderer->SetTwoSidedLighting(twoSided);
      s.Render();
      const glm::dvec3 v(dir[0], dir[1], dir[2]);
      const double nv = glm::dot(n, v);
      const double lit = twoSided ? std::abs(nv) : std::max(0.0, nv);
      const double spec = (twoSided || nv > 0.0) ? std::pow(lit, power) : 0.0;
      for (int k = 0; k < 3; ++k)
      {
        const double expected = std::min(1.0, ka * c[k] + kd * lit * c[k] + ks * spec);
        char what[128];
        std::snprintf(what, sizeof(what), "headlight, camera at %sx, %s-sided, channel %d",
          side == 0 ? "+" : "-", twoSided ? "two" : "one", k);
        CheckNear(what, shadedRatio(k), expected, 1e-6);
      }
    }
  }
  s.Renderer->SetTwoSidedLighting(true);

  // Scene lights: a coloured directional light and a dimmer one, summed (Blinn-Phong).
  const double dir[3] = { std::cos(theta), 0.0, std::sin(theta) };
  s.Look(focal, dir, true);
  vtkNew<vtkLight> key, fill;
  key->SetLightTypeToSceneLight();
  key->SetPosition(focal[0] + 100, focal[1] + 100, focal[2]);
  key->SetFocalPoint(focal);
  key->SetIntensity(0.7);
  key->SetDiffuseColor(1.0, 0.5, 0.25);
  key->SetSpecularColor(1.0, 1.0, 1.0);
  fill->SetLightTypeToSceneLight();
  fill->SetPosition(focal[0] - 30, focal[1], focal[2] + 100);
  fill->SetFocalPoint(focal);
  fill->SetIntensity(0.4);
  s.Renderer->AddLight(key);
  s.Renderer->AddLight(fill);
  s.Render();
  const glm::dvec3 v(dir[0], dir[1], dir[2]);
  glm::dvec3 expected(0.0);
  glm::dvec3 diffuse(0.0), specular(0.0);
  for (vtkLight* light : { key.GetPointer(), fill.GetPointer() })
  {
    const glm::dvec3 l = glm::normalize(glm::dvec3(light->GetPosition()[0] - focal[0],
      light->GetPosition()[1] - focal[1], light->GetPosition()[2] - focal[2]));
    const glm::dvec3 h = glm::normalize(l + v);
    const double intensity = light->GetIntensity();
    for (int k = 0; k < 3; ++k)
    {
      diffuse[k] += intensity * light->GetDiffuseColor()[k] * std::abs(glm::dot(n, l));
      specular[k] +=
        intensity * light->GetSpecularColor()[k] * std::pow(std::abs(glm::dot(n, h)), power);
    }
  }
  for (int k = 0; k < 3; ++k)
  {
    expected[k] = std::min(1.0, ka * c[k] + kd * diffuse[k] * c[k] + ks * specular[k]);
    char what[128];
    std::snprintf(what, sizeof(what), "two scene lights (Blinn-Phong sum), channel %d", k);
    CheckNear(what, shadedRatio(k), expected[k], 1e-6);
  }

  // A camera light at the camera (0,0,1) -> (0,0,0) in camera coordinates equals the headlight
  // under a parallel camera.
  s.Renderer->RemoveAllLights();
  vtkNew<vtkLight> cameraLight;
  cameraLight->SetLightTypeToCameraLight();
  cameraLight->SetPosition(0, 0, 1);
  cameraLight->SetFocalPoint(0, 0, 0);
  s.Renderer->AddLight(cameraLight);
  s.Render();
  const double cameraLit = shadedRatio(0);
  s.Renderer->RemoveAllLights();
  s.Render(); // automatic headlight
  CheckNear("camera light at the eye = headlight (parallel)", cameraLit, shadedRatio(0), 1e-9);

  // Shading off: the plain colour.
  s.Property->ShadeOff();
  s.Render();
  CheckNear("shading off: the transfer-function colour", shadedRatio(1), c[1], 1e-6);
}

// ---- 3. Gradient opacity on a ramp --------------------------------------------------------
void TestGradientOpacity()
{
  Scene s;
  s.Mapper->SetInputData(Ramp());
  ConstantColor(s.Property, 1, 1, 1, 0.1);
  s.Property->SetScalarOpacityUnitDistance(4.0);
  vtkNew<vtkPiecewiseFunction> go;
  go->AddPoint(0.0, 0.0);
  go->AddPoint(2.0 / 31.0, 1.0); // GO(1/31) = 0.5
  s.Property->SetGradientOpacity(go);
  const double focal[3] = { 15.5, 3.5, 3.5 };
  const double dir[3] = { 0, 0, 1 };
  s.Look(focal, dir, true);
  s.Render();
  CheckNear("gradient opacity GO(|g|) = 0.5 on the ramp",
    Channel(s.Reference->GetOutput(), 20, 20, 3), 1.0 - std::pow(1.0 - 0.05, 7.0 / 4.0), 1e-6);
  // A window half the functions' width stretches gradients by 2: GO(2/31) = 1.
  s.Mapper->SetWindow(0.0, 0.5);
  s.Render();
  CheckNear("gradient opacity under a window of half width: GO = 1",
    Channel(s.Reference->GetOutput(), 20, 20, 3), 1.0 - std::pow(1.0 - 0.1, 7.0 / 4.0), 1e-6);
  s.Mapper->ResetWindow();
  s.Property->SetDisableGradientOpacity(1);
  s.Render();
  CheckNear("gradient opacity disabled", Channel(s.Reference->GetOutput(), 20, 20, 3),
    1.0 - std::pow(1.0 - 0.1, 7.0 / 4.0), 1e-6);
}

// ---- 4. Isosurfaces of the analytic sphere ------------------------------------------------
struct SphereScene
{
  Scene S;
  vtkNew<vtkMedVisAnalyticPhantomSource> Source;
  double Center[3] = { 20, 20, 20 };
  double R = 10.0, W = 8.0;

  SphereScene(int n = 41)
  {
    // 41^3 samples over 40 mm: 1 mm voxels; s(r) = 1 inside 10 mm, cosine shell to 18 mm.
    this->Source->SetPhantomToSphere();
    this->Source->SetDimensions(n, n, n);
    this->Source->SetPhysicalSize(40, 40, 40);
    this->Source->SetCenter(this->Center);
    this->Source->SetSphereRadius(this->R);
    this->Source->SetSphereShellWidth(this->W);
    this->Source->SetOutputScalarTypeToFloat();
    this->Source->Update();
    this->S.Mapper->SetInputData(this->Source->GetOutput());
    this->S.Mapper->SetBlendModeToIsoSurface();
    this->S.Reference->SetSize(96, 96);
    const double dir[3] = { 0.3, 0.4, 1.0 };
    const double length = std::sqrt(0.09 + 0.16 + 1.0);
    const double unit[3] = { dir[0] / length, dir[1] / length, dir[2] / length };
    this->S.Look(this->Center, unit, false, 150);
    this->S.Camera->SetViewAngle(18);
  }
};

void RedBlue(vtkVolumeProperty* p)
{
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(0.0, 1, 0, 0);
  color->AddRGBPoint(1.0, 0, 0, 1);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0.0, 0.25);
  opacity->AddPoint(1.0, 1.25); // a(t) = 0.25 + t, clamped to 1 by the reference
  opacity->ClampingOn();
  p->SetColor(color);
  p->SetScalarOpacity(opacity);
  p->SetInterpolationTypeToLinear();
}

void TestIsoSurface()
{
  SphereScene sphere;
  Scene& s = sphere.S;
  ConstantColor(s.Property, 1, 1, 1, 1);
  s.Property->ShadeOn();
  s.Property->SetAmbient(0.0);
  s.Property->SetDiffuse(1.0);
  s.Property->SetSpecular(0.0);
  s.Property->GetIsoSurfaceValues()->SetNumberOfContours(1);
  s.Property->GetIsoSurfaceValues()->SetValue(0, 0.5);
  s.Render();
  const double r = medvistest::SphereIsoRadius(0.5, 1.0, sphere.R, sphere.W); // 14 mm
  const medvistest::SphereHitErrors e =
    medvistest::MeasureSphereHits(s.Reference->GetDepth(), s.Camera, sphere.Center, r, 1.0);
  e.Print("reference iso 0.5 on the sphere (r = 14 voxels), 16 steps/voxel");
  // What remains is the trilinear field's own error (the sampled sphere is not the sphere):
  // the hits lie about 0.012 voxel inside; the search itself is exact to 1e-7 voxel.
  CheckBelow("iso hit radial error, max (voxel)", e.MaxRadial, 0.03);
  MEDVIS_CHECK_MSG(e.Missing == 0 && e.Extra == 0 && e.Hits > 2000,
    "iso coverage: " << e.Missing << " missing, " << e.Extra << " extra, " << e.Hits << " hits");
  report << "- isosurface 0.5 of the cosine-shell sphere (exact radius 14 voxels, 41^3 float, "
            "96x96 perspective), reference at 16 steps/voxel: radial error max "
         << e.MaxRadial << " rms " << e.RMSRadial << " mean " << e.MeanSignedRadial
         << " voxel; along-ray max " << e.MaxAlongRay << " rms " << e.RMSAlongRay << " voxel; "
         << e.Hits << " hits, " << e.Missing << " missing, " << e.Extra << " extra\n";

  // The same at a coarse bracketing step: the bisection makes the step irrelevant.
  s.Reference->SetStepsPerVoxel(1);
  s.Render();
  const medvistest::SphereHitErrors coarse =
    medvistest::MeasureSphereHits(s.Reference->GetDepth(), s.Camera, sphere.Center, r, 1.0);
  coarse.Print("reference iso 0.5, 1 step/voxel");
  CheckBelow("iso hit radial error at 1 step/voxel, max (voxel)", coarse.MaxRadial, 0.03);
  report << "- the same with bracketing at 1 step/voxel: radial max " << coarse.MaxRadial << " rms "
         << coarse.RMSRadial << " voxel, " << coarse.Missing << " missing\n";
  s.Reference->SetStepsPerVoxel(16);

  // The floor is the trilinear field's own error: halving the voxel size (81^3 over the same
  // 40 mm) should shrink it about fourfold in mm (h^2), i.e. twofold in voxels. Reported.
  {
    SphereScene fine(81);
    ConstantColor(fine.S.Property, 1, 1, 1, 1);
    fine.S.Property->GetIsoSurfaceValues()->SetValue(0, 0.5);
    fine.S.Render();
    const medvistest::SphereHitErrors f = medvistest::MeasureSphereHits(
      fine.S.Reference->GetDepth(), fine.S.Camera, fine.Center, r, 0.5);
    f.Print("reference iso 0.5, same sphere on 81^3 (0.5 mm voxels)");
    CheckBelow("iso hit radial error on the finer grid, max (its voxels)", f.MaxRadial,
      0.5 * e.MaxRadial + 0.005);
    report << "- the same sphere sampled at 0.5 mm (81^3): radial max " << f.MaxRadial << " rms "
           << f.RMSRadial << " (its) voxel, i.e. " << 0.5 * f.MaxRadial << " mm against "
           << e.MaxRadial << " mm at 1 mm: the trilinear interpolation floor, O(h^2)\n";
  }
  s.Render();

  // Normals: the pixel is |n.v| with the exact sphere normal at the hit.
  vtkImageData* out = s.Reference->GetOutput();
  vtkImageData* depth = s.Reference->GetDepth();
  vtkMatrix4x4* worldToNdc = s.Camera->GetCompositeProjectionTransformMatrix(1.0, -1.0, 1.0);
  double inverse[16];
  vtkMatrix4x4::Invert(&worldToNdc->Element[0][0], inverse);
  const double* eye = s.Camera->GetPosition();
  double worstShade = 0.0, worstAngle = 0.0;
  for (int y = 0; y < 96; ++y)
    for (int x = 0; x < 96; ++x)
    {
      const double z = depth->GetScalarComponentAsDouble(x, y, 0, 0);
      if (z >= 1.0)
        continue;
      const double in[4] = { (x + 0.5) / 96 * 2 - 1, (y + 0.5) / 96 * 2 - 1, 2 * z - 1, 1 };
      double p[4];
      vtkMatrix4x4::MultiplyPoint(inverse, in, p);
      const glm::dvec3 hit(p[0] / p[3], p[1] / p[3], p[2] / p[3]);
      const glm::dvec3 normal = glm::normalize(hit - glm::dvec3(20, 20, 20));
      const glm::dvec3 v = glm::normalize(glm::dvec3(eye[0], eye[1], eye[2]) - hit);
      const double expected = std::abs(glm::dot(normal, v));
      if (expected < 0.2)
        continue; // near the silhouette, where the cosine is steep in the angle
      const double got = Channel(out, x, y, 0);
      worstShade = std::max(worstShade, std::abs(got - expected));
      worstAngle = std::max(
        worstAngle, std::abs(std::acos(std::min(1.0, got)) - std::acos(std::min(1.0, expected))));
    }
  std::printf("iso normals: worst |n.v| error %.6f, worst angle error %.4f degrees\n", worstShade,
    worstAngle * 180.0 / 3.14159265358979323846);
  CheckBelow("iso shading |n.v| against the exact normal, max", worstShade, 0.01);
  report << "- isosurface normals (gradient of the trilinear field, +-1 voxel) against the exact "
            "sphere normal, where |n.v| > 0.2: largest |n.v| error "
         << worstShade << ", largest angle error " << worstAngle * 180.0 / 3.14159265358979323846
         << " degrees\n";

  // Several iso values at once: translucent 0.25 (a = 0.5, outer) over opaque 0.75 (inner).
  RedBlue(s.Property);
  s.Property->ShadeOff();
  s.Property->GetIsoSurfaceValues()->SetNumberOfContours(2);
  s.Property->GetIsoSurfaceValues()->SetValue(0, 0.75);
  s.Property->GetIsoSurfaceValues()->SetValue(1, 0.25);
  s.Render();
  const double rOuter = medvistest::SphereIsoRadius(0.25, 1.0, sphere.R, sphere.W);
  const double rInner = medvistest::SphereIsoRadius(0.75, 1.0, sphere.R, sphere.W);
  const medvistest::SphereHitErrors outer =
    medvistest::MeasureSphereHits(s.Reference->GetDepth(), s.Camera, sphere.Center, rOuter, 1.0);
  outer.Print("two iso values: depth of the outer (0.25) surface");
  CheckBelow("two iso values: outer surface radial error, max (voxel)", outer.MaxRadial, 0.05);
  // Pixels whose ray passes the inner sphere well inside: 0.5 c(0.25) + 0.5 c(0.75).
  double worstInner = 0.0, worstShell = 0.0;
  int innerPixels = 0, shellPixels = 0;
  for (int y = 0; y < 96; ++y)
    for (int x = 0; x < 96; ++x)
    {
      double a[4], b[4];
      const double na[4] = { (x + 0.5) / 96 * 2 - 1, (y + 0.5) / 96 * 2 - 1, -1, 1 };
      const double nb[4] = { na[0], na[1], 1, 1 };
      vtkMatrix4x4::MultiplyPoint(inverse, na, a);
      vtkMatrix4x4::MultiplyPoint(inverse, nb, b);
      glm::dvec3 pa(a[0] / a[3], a[1] / a[3], a[2] / a[3]),
        pb(b[0] / b[3], b[1] / b[3], b[2] / b[3]);
      const glm::dvec3 d = glm::normalize(pb - pa), oc = glm::dvec3(20, 20, 20) - pa;
      const double closest = glm::length(oc - glm::dot(oc, d) * d);
      out = s.Reference->GetOutput();
      if (closest < rInner - 1.0)
      {
        ++innerPixels;
        worstInner = std::max({ worstInner, std::abs(Channel(out, x, y, 0) - 0.5),
          std::abs(Channel(out, x, y, 2) - 0.5), std::abs(Channel(out, x, y, 3) - 1.0) });
      }
      else if (closest > rInner + 1.0 && closest < rOuter - 1.0)
      {
        ++shellPixels; // the outer surface crossed twice: 0.5 + 0.25 of c(0.25)
        worstShell = std::max({ worstShell, std::abs(Channel(out, x, y, 0) - 0.5625),
          std::abs(Channel(out, x, y, 2) - 0.1875), std::abs(Channel(out, x, y, 3) - 0.75) });
      }
    }
  MEDVIS_CHECK_MSG(innerPixels > 500 && shellPixels > 100,
    "iso probe pixels: " << innerPixels << " inner, " << shellPixels << " shell");
  CheckBelow("two iso values, rays through the inner sphere: exact colour", worstInner, 1e-6);
  CheckBelow("two iso values, rays through the outer shell only: exact colour", worstShell, 1e-6);

  // Windowing: the surface stays, its colour and opacity follow the window.
  s.Property->GetIsoSurfaceValues()->SetNumberOfContours(1);
  s.Property->GetIsoSurfaceValues()->SetValue(0, 0.5);
  s.Render();
  vtkNew<vtkImageData> depthBefore;
  depthBefore->DeepCopy(s.Reference->GetDepth());
  const double noWindow = Channel(s.Reference->GetOutput(), 48, 48, 0);
  s.Mapper->SetWindow(0.0, 2.0); // t(0.5) = 0.25: c = (0.75, 0, 0.25), a = 0.5
  s.Render();
  double depthChange = 0.0;
  for (vtkIdType i = 0; i < 96 * 96; ++i)
  {
    depthChange = std::max(depthChange,
      std::abs(s.Reference->GetDepth()->GetPointData()->GetScalars()->GetComponent(i, 0) -
        depthBefore->GetPointData()->GetScalars()->GetComponent(i, 0)));
  }
  CheckNear("iso under a window: depth unchanged (max difference)", depthChange, 0.0, 0.0);
  // The centre ray crosses the surface twice: c a (1 + (1 - a)).
  CheckNear("iso under a window: colour of t(iso) (red)",
    Channel(s.Reference->GetOutput(), 48, 48, 0), 0.75 * 0.5 * 1.5, 1e-6);
  CheckNear("iso without window: colour of t(iso) (red)", noWindow, 0.5 * 0.75 * 1.25, 1e-6);
  s.Mapper->ResetWindow();
}

// ---- 5. DRR of a box ----------------------------------------------------------------------
void TestDRR()
{
  Scene s;
  vtkNew<vtkMedVisAnalyticPhantomSource> box;
  box->SetPhantomToConstantBox();
  box->SetDimensions(32, 32, 32);
  box->SetPhysicalSize(31, 31, 31);
  box->SetCenter(15.5, 15.5, 15.5);
  box->SetOutputScalarTypeToDouble();
  s.Mapper->SetInputConnection(box->GetOutputPort());
  s.Mapper->SetBlendMode(vtkMedVisReferenceRaycaster::DRR_BLEND);
  medvistest::MakeGreyProperty(s.Property, -1000, 3000, 0.5);
  s.Reference->SetMuWater(0.02);
  const double focal[3] = { 15.5, 15.5, 15.5 };
  const double dir[3] = { 0, 0, 1 };
  struct Case
  {
    const char* What;
    double HU;
    bool Window;
    double Lo, Hi;
    double Mu;
  };
  const Case cases[] = { { "DRR of water, 31 mm: 1 - exp(-mu_w L)", 0.0, false, 0, 0, 0.02 },
    { "DRR of 1000 HU: mu = 2 mu_w", 1000.0, false, 0, 0, 0.04 },
    { "DRR of air (-1000 HU): nothing", -1000.0, false, 0, 0, 0.0 },
    { "DRR, window [-1000, 500] clamps 1000 HU to 500", 1000.0, true, -1000, 500, 0.03 },
    { "DRR, window [100, 2000] leaves water out", 0.0, true, 100, 2000, 0.0 } };
  for (bool parallel : { true, false })
  {
    s.Look(focal, dir, parallel);
    for (const Case& c : cases)
    {
      box->SetValue(c.HU);
      if (c.Window)
        s.Mapper->SetWindow(c.Lo, c.Hi);
      else
        s.Mapper->ResetWindow();
      s.Render();
      const double expected = 1.0 - std::exp(-c.Mu * 31.0);
      std::string what = std::string(c.What) + (parallel ? " (parallel)" : " (perspective)");
      CheckNear(what.c_str(), Channel(s.Reference->GetOutput(), 20, 20, 0), expected, 1e-6);
      CheckNear("  alpha = grey", Channel(s.Reference->GetOutput(), 20, 20, 3), expected, 1e-6);
    }
  }
  s.Mapper->ResetWindow();
}

// ---- 6. 2D transfer functions -------------------------------------------------------------
vtkSmartPointer<vtkImageData> Table(int nx, int ny)
{
  auto t = vtkSmartPointer<vtkImageData>::New();
  t->SetDimensions(nx, ny, 1);
  t->AllocateScalars(VTK_FLOAT, 4);
  return t;
}

void TestTransferFunction2D()
{
  Scene s;
  s.Mapper->SetInputData(Ramp());
  ConstantColor(s.Property, 1, 1, 1, 0.1);
  s.Property->SetScalarOpacityUnitDistance(4.0);
  // Ramp 0..1 (data range), |g| = 1/31; y axis top = 0.25 * 1 / 1 mm: y = 4/31.
  vtkSmartPointer<vtkImageData> table = Table(16, 8);
  for (int j = 0; j < 8; ++j)
    for (int i = 0; i < 16; ++i)
    {
      table->SetScalarComponentFromDouble(i, j, 0, 0, (i + 0.5) / 16.0);
      table->SetScalarComponentFromDouble(i, j, 0, 1, j / 7.0);
      table->SetScalarComponentFromDouble(i, j, 0, 2, 0.5);
      table->SetScalarComponentFromDouble(i, j, 0, 3, j == 0 ? 0.2 : (j == 1 ? 0.6 : 0.0));
    }
  s.Property->SetTransferFunction2D(table);
  s.Property->SetTransferFunctionMode(vtkVolumeProperty::TF_2D);
  const double focal[3] = { 15.5, 3.5, 3.5 };
  const double dir[3] = { 0, 0, 1 };
  s.Look(focal, dir, true);
  s.Render();
  const double y =
    (1.0 / 31.0) / vtkMedVisReferenceRaycaster::TransferFunction2DGradientMax(1.0, 1.0);
  const double wy = y * 8 - 0.5; // between rows 0 and 1
  const double a = 0.2 * (1 - wy) + 0.6 * wy;
  const double alpha = 1.0 - std::pow(1.0 - a, 7.0 / 4.0);
  vtkImageData* out = s.Reference->GetOutput();
  CheckNear("2D TF on a ramp: opacity from the |g| axis", Channel(out, 20, 20, 3), alpha, 1e-6);
  CheckNear("2D TF on a ramp: red from the value axis (v = 0.5)", Channel(out, 20, 20, 0) / alpha,
    0.5, 1e-6);
  CheckNear(
    "2D TF on a ramp: green from the |g| axis", Channel(out, 20, 20, 1) / alpha, wy / 7.0, 1e-6);
  // Value axis under a window [0, 2]: v = 0.5 reads x = 0.25, and the y axis doubles (y / 2).
  s.Mapper->SetWindow(0.0, 2.0);
  s.Render();
  out = s.Reference->GetOutput();
  const double wy2 = y / 2 * 8 - 0.5; // below the first row centre: clamped to row 0
  const double a2 = wy2 < 0 ? 0.2 : 0.2 * (1 - wy2) + 0.6 * wy2;
  const double alpha2 = 1.0 - std::pow(1.0 - a2, 7.0 / 4.0);
  CheckNear("2D TF under a window: opacity", Channel(out, 20, 20, 3), alpha2, 1e-6);
  CheckNear("2D TF under a window: red = x of v in the window", Channel(out, 20, 20, 0) / alpha2,
    0.25, 1e-6);
  s.Mapper->ResetWindow();

  // A table constant along y equals the 1D functions through its texel centres.
  SphereScene sphere;
  Scene& t = sphere.S;
  t.Mapper->SetBlendModeToComposite();
  t.Property->SetScalarOpacityUnitDistance(2.0);
  const int nx = 5;
  vtkSmartPointer<vtkImageData> flat = Table(nx, 3);
  vtkNew<vtkColorTransferFunction> color;
  vtkNew<vtkPiecewiseFunction> opacity;
  const double colours[nx][4] = { { 0.1, 0.2, 0.9, 0.0 }, { 0.9, 0.3, 0.1, 0.02 },
    { 0.2, 0.9, 0.4, 0.05 }, { 1.0, 1.0, 0.3, 0.1 }, { 1.0, 1.0, 1.0, 0.3 } };
  double range[2];
  sphere.Source->GetOutput()->GetPointData()->GetScalars()->GetFiniteRange(range, 0);
  for (int i = 0; i < nx; ++i)
  {
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 4; ++k)
        flat->SetScalarComponentFromDouble(i, j, 0, k, colours[i][k]);
    const double v = range[0] + (i + 0.5) / nx * (range[1] - range[0]);
    color->AddRGBPoint(v, colours[i][0], colours[i][1], colours[i][2]);
    opacity->AddPoint(v, colours[i][3]);
  }
  t.Property->SetColor(color);
  t.Property->SetScalarOpacity(opacity);
  t.Property->SetInterpolationTypeToLinear();
  t.Render();
  vtkNew<vtkImageData> oneD;
  oneD->DeepCopy(t.Reference->GetOutput());
  t.Property->SetTransferFunction2D(flat);
  t.Property->SetTransferFunctionMode(vtkVolumeProperty::TF_2D);
  t.Render();
  vtkNew<vtkMedVisImageMetrics> metrics;
  metrics->Compare(t.Reference->GetOutput(), oneD);
  std::printf("2D TF constant in y vs 1D functions: %s\n", metrics->GetSummary());
  CheckBelow(
    "2D TF constant in y = the 1D functions (max error)", metrics->GetMaximumError(), 2e-4);
  MEDVIS_CHECK_MSG(metrics->GetNumberOfFootprintPixels() > 2000, "2D/1D comparison is empty");

  // Selecting the boundary: opacity only at high |g| (the shell), none at |g| = 0.
  vtkSmartPointer<vtkImageData> edge = Table(4, 4);
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i)
    {
      edge->SetScalarComponentFromDouble(i, j, 0, 0, 1.0);
      edge->SetScalarComponentFromDouble(i, j, 0, 1, 0.8);
      edge->SetScalarComponentFromDouble(i, j, 0, 2, 0.2);
      edge->SetScalarComponentFromDouble(i, j, 0, 3, j >= 2 ? 0.5 : 0.0);
    }
  t.Property->SetTransferFunction2D(edge);
  t.Render();
  out = t.Reference->GetOutput();
  const double centre = Channel(out, 48, 48, 3);
  // Every ray through the sphere crosses the shell twice (opaque enough); a ray outside it (a
  // corner) crosses only zero-gradient air, which the table leaves transparent although a 1D
  // function of the value alone could not tell air at the shell's foot from air far away.
  const double corner = Channel(out, 2, 2, 3);
  std::printf("2D TF boundary: centre alpha %.4f, corner alpha %.4f\n", centre, corner);
  MEDVIS_CHECK_MSG(centre > 0.5, "the boundary is not selected: centre alpha " << centre);
  CheckNear("2D TF boundary: zero-gradient air is transparent", corner, 0.0, 0.0);
  // The zero-gradient interior adds nothing: the centre ray stays translucent.
  MEDVIS_CHECK_MSG(centre < 1.0, "centre alpha " << centre);
}

// ---- 7. Cut faces shaded with the plane normal --------------------------------------------
void TestCutFace()
{
  Scene s;
  vtkNew<vtkMedVisAnalyticPhantomSource> box;
  box->SetPhantomToConstantBox();
  box->SetDimensions(32, 32, 32);
  box->SetPhysicalSize(31, 31, 31);
  box->SetCenter(15.5, 15.5, 15.5);
  box->SetOutputScalarTypeToDouble();
  s.Mapper->SetInputConnection(box->GetOutputPort());
  ConstantColor(s.Property, 1, 1, 1, 0.1);
  s.Property->SetScalarOpacityUnitDistance(4.0);
  s.Property->ShadeOn();
  s.Property->SetAmbient(0.3);
  s.Property->SetDiffuse(0.7);
  s.Property->SetSpecular(0.0);
  const double phi = 35.0 * 3.14159265358979323846 / 180.0;
  vtkNew<vtkPlane> plane; // keeps the side below an oblique plane through the centre
  plane->SetOrigin(15.5, 15.5, 15.5);
  plane->SetNormal(0.0, std::sin(phi), -std::cos(phi));
  s.Mapper->AddClippingPlane(plane);
  const double focal[3] = { 15.5, 15.5, 15.5 };
  const double dir[3] = { 0, 0, 1 };
  s.Look(focal, dir, true);
  auto T = [](double d) { return std::pow(0.9, d / 4.0); };
  // Centre ray: enters the kept region at z = 15.5 on the plane, leaves at z = 0.
  s.Render();
  CheckNear("clipped constant box, gradient 0: ambient only",
    Channel(s.Reference->GetOutput(), 20, 20, 0), 0.3 * (1 - T(15.5)), 1e-6);
  s.Reference->CutFaceShadingOn();
  s.Render();
  const double c1 = 0.3 + 0.7 * std::cos(phi);
  CheckNear("cut face shaded with the plane normal (1 voxel)",
    Channel(s.Reference->GetOutput(), 20, 20, 0), c1 * (1 - T(1.0)) + T(1.0) * 0.3 * (1 - T(14.5)),
    1e-6);
  CheckNear(
    "cut face: alpha unchanged", Channel(s.Reference->GetOutput(), 20, 20, 3), 1 - T(15.5), 1e-6);
}

// ---- 8. Convergence of the new modes on the head ------------------------------------------
void TestConvergence()
{
  Scene s;
  vtkNew<vtkMedVisHeadPhantomSource> head;
  head->SetDimensions(64, 64, 64);
  s.Mapper->SetInputConnection(head->GetOutputPort());
  medvistest::MakeHeadProperty(s.Property);
  s.Reference->SetSize(64, 64);
  medvistest::FrameHead(s.Renderer);
  struct Mode
  {
    const char* Name;
    int Blend;
    bool Shade;
  };
  const Mode modes[] = { { "head shaded composite", vtkVolumeMapper::COMPOSITE_BLEND, true },
    { "head isosurface (bone 500 HU, skin -300 HU)", vtkVolumeMapper::ISOSURFACE_BLEND, true },
    { "head DRR", vtkMedVisReferenceRaycaster::DRR_BLEND, false } };
  s.Property->GetIsoSurfaceValues()->SetNumberOfContours(2);
  s.Property->GetIsoSurfaceValues()->SetValue(0, -300);
  s.Property->GetIsoSurfaceValues()->SetValue(1, 500);
  for (const Mode& m : modes)
  {
    s.Mapper->SetBlendMode(m.Blend);
    s.Property->SetShade(m.Shade);
    s.Reference->SetStepsPerVoxel(16);
    s.Render();
    vtkNew<vtkImageData> coarse;
    coarse->DeepCopy(s.Reference->GetOutput());
    const double t16 = s.Reference->GetRenderTime();
    s.Reference->SetStepsPerVoxel(32);
    s.Render();
    vtkNew<vtkMedVisImageMetrics> metrics;
    metrics->Compare(coarse, s.Reference->GetOutput());
    std::printf("%s: 16 vs 32 steps per voxel: max %.6f, rmse %.6f (%.2f s at 16, %.2f s at 32)\n",
      m.Name, metrics->GetMaximumError(), metrics->GetRMSE(), t16, s.Reference->GetRenderTime());
    report << "- " << m.Name << ", 64^3 head, 64x64: 16 vs 32 steps/voxel max change "
           << metrics->GetMaximumError() << ", rmse " << metrics->GetRMSE() << " (" << t16
           << " s at 16 steps)\n";
    // Shaded composite: the adaptive refinement follows the transfer functions, not the
    // normals, which turn within a step across the head's 960 HU edges: 3e-3 (0.8/255) there.
    const std::string what = std::string(m.Name) + ": converged (max change)";
    CheckBelow(what.c_str(), metrics->GetMaximumError(), m.Shade ? 3e-3 : 1e-3);
    MEDVIS_CHECK_MSG(metrics->GetNumberOfFootprintPixels() > 500, m.Name << ": nearly empty");
  }
}
}

int TestMedVisReferenceSurfaces(int argc, char* argv[])
{
  std::string reportFile;
  for (int i = 1; i + 1 < argc; ++i)
  {
    if (!std::strcmp(argv[i], "-report"))
      reportFile = argv[i + 1];
  }
  TestGradientDefinition();
  TestShading();
  TestGradientOpacity();
  TestIsoSurface();
  TestDRR();
  TestTransferFunction2D();
  TestCutFace();
  TestConvergence();
  if (!reportFile.empty())
  {
    std::ofstream md(reportFile);
    md << "# Reference raycaster: surface modes, measured\n\nWritten by "
          "`TestMedVisReferenceSurfaces -report`.\n\n"
       << report.str();
  }
  std::printf("%d of %d check(s) failed\n", medvistest::Failures(), medvistest::Checks());
  return medvistest::Failures() == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}

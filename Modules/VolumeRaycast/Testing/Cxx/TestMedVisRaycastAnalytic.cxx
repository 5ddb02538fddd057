// Numeric tests on volumes whose picture is known exactly: a constant box (composite opacity
// 1-(1-a)^(L/u) through thickness L, for any step), a linear ramp (MIP/MinIP take the value at
// the entry/exit point), constant volumes of every scalar type (the mapping back to data values
// is exact), average/additive closed forms, an opaque plane inside the box, a camera inside.
#include "MedVisTestHelpers.h"

#include "Private/vtkMedVisOpenGL.h"
#include "vtkActor.h"
#include "vtkMatrix4x4.h"
#include "vtkMedVisRaycastMapper.h"
#include "vtkPlaneSource.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"

#include <cstdio>
#include <functional>

namespace
{
int& failures = medvistest::Failures();

// Pixel tolerance: 8-bit quantisation plus half a step of float rounding.
const double Tol = 1.5 / 255.0;

void CheckNear(const char* what, double got, double expected, double tol = Tol)
{
  const bool ok = std::abs(got - expected) <= tol;
  std::printf("%-58s got %.4f expected %.4f %s\n", what, got, expected, ok ? "ok" : "FAIL");
  if (!ok)
  {
    std::cerr << "ERROR: " << what << ": got " << got << ", expected " << expected << " +- " << tol
              << "\n";
    ++failures;
  }
}

// A constant (or ramp) float volume of dims with the given spacing, origin 0.
vtkSmartPointer<vtkImageData> MakeVolume(int nx, int ny, int nz, double sx, double sy, double sz,
  const std::function<double(int, int, int)>& value)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(nx, ny, nz);
  image->SetSpacing(sx, sy, sz);
  image->AllocateScalars(VTK_FLOAT, 1);
  float* v = static_cast<float*>(image->GetScalarPointer());
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        *v++ = static_cast<float>(value(i, j, k));
  return image;
}

struct Rig
{
  vtkNew<vtkRenderWindow> Window;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkMedVisRaycastMapper> Mapper;
  vtkNew<vtkVolume> Volume;
  vtkNew<vtkVolumeProperty> Property;
  Rig()
  {
    medvistest::SetUpWindow(this->Window, 101, 101);
    this->Window->AddRenderer(this->Renderer);
    this->Renderer->SetBackground(0, 0, 0);
    this->Volume->SetMapper(this->Mapper);
    this->Volume->SetProperty(this->Property);
    this->Renderer->AddVolume(this->Volume);
  }
  // Looks at `centre` from `along` (unit axis), parallel or perspective, and returns the red
  // channel of the central pixel after a render.
  double Centre(const double centre[3], const double along[3], bool parallel, int channel = 0)
  {
    vtkCamera* camera = this->Renderer->GetActiveCamera();
    camera->SetFocalPoint(centre[0], centre[1], centre[2]);
    camera->SetPosition(
      centre[0] + 200 * along[0], centre[1] + 200 * along[1], centre[2] + 200 * along[2]);
    camera->SetViewUp(
      std::abs(along[1]) > 0.9 ? 1.0 : 0.0, std::abs(along[1]) > 0.9 ? 0.0 : 1.0, 0);
    camera->SetParallelProjection(parallel);
    camera->SetParallelScale(40.0);
    camera->SetViewAngle(20.0);
    camera->SetClippingRange(100.0, 300.0);
    this->Window->Render();
    vtkSmartPointer<vtkImageData> shot = medvistest::Capture(this->Window);
    return medvistest::Pixel(shot, 50, 50, channel);
  }
};
}

int TestMedVisRaycastAnalytic(int, char*[])
{
  Rig rig;
  vtkMedVisRaycastMapper* mapper = rig.Mapper;
  const double zAxis[3] = { 0, 0, 1 };
  const double xAxis[3] = { 1, 0, 0 };

  // ---- Constant box: opacity through thickness L is 1-(1-a)^(L/u), whatever the step --------
  {
    auto box = MakeVolume(32, 32, 32, 1, 1, 1, [](int, int, int) { return 1.0; });
    mapper->SetInputData(box);
    medvistest::MakeGreyProperty(rig.Property, 0.0, 1.0, 0.1);
    rig.Property->GetRGBTransferFunction()->RemoveAllPoints();
    rig.Property->GetRGBTransferFunction()->AddRGBPoint(0.0, 1, 1, 1);
    rig.Property->GetRGBTransferFunction()->AddRGBPoint(1.0, 1, 1, 1);
    rig.Property->SetScalarOpacityUnitDistance(4.0);
    const double centre[3] = { 15.5, 15.5, 15.5 };
    const double expected = 1.0 - std::pow(0.9, 31.0 / 4.0);
    mapper->AutoAdjustSampleDistancesOn();
    CheckNear("box, auto step, parallel", rig.Centre(centre, zAxis, true), expected);
    CHECK(std::abs(mapper->GetActualSampleDistance() - 1.0) < 1e-12);
    CheckNear("box, auto step, perspective", rig.Centre(centre, zAxis, false), expected);
    mapper->AutoAdjustSampleDistancesOff();
    for (double step : { 0.25, 1.0, 3.3, 7.0, 40.0 })
    {
      mapper->SetSampleDistance(step);
      char label[64];
      std::snprintf(label, sizeof(label), "box, step %.2f, parallel", step);
      CheckNear(label, rig.Centre(centre, zAxis, true), expected);
      CHECK(std::abs(mapper->GetActualSampleDistance() - step) < 1e-6);
    }
    // LockSampleDistanceToInputSpacing snaps to vtkVolumeMapper's spacing-adjusted distance.
    mapper->LockSampleDistanceToInputSpacingOn();
    mapper->SetSampleDistance(7.0);
    CheckNear("box, locked step, parallel", rig.Centre(centre, zAxis, true), expected);
    CHECK(mapper->GetActualSampleDistance() < 1.0);
    mapper->LockSampleDistanceToInputSpacingOff();
    mapper->SetSampleDistance(0.5);

    // Anisotropic spacing: thickness 62 along z.
    auto tall = MakeVolume(32, 32, 32, 1, 1, 2, [](int, int, int) { return 1.0; });
    mapper->SetInputData(tall);
    const double tallCentre[3] = { 15.5, 15.5, 31.0 };
    CheckNear("box 1x1x2 spacing, thickness 62", rig.Centre(tallCentre, zAxis, true),
      1.0 - std::pow(0.9, 62.0 / 4.0));

    // An opaque black plane at z = 10 inside the box: rays stop on it, thickness 21.
    mapper->SetInputData(box);
    vtkNew<vtkPlaneSource> plane;
    plane->SetOrigin(-20, -20, 10);
    plane->SetPoint1(60, -20, 10);
    plane->SetPoint2(-20, 60, 10);
    vtkNew<vtkPolyDataMapper> planeMapper;
    planeMapper->SetInputConnection(plane->GetOutputPort());
    vtkNew<vtkActor> planeActor;
    planeActor->SetMapper(planeMapper);
    planeActor->GetProperty()->SetColor(0, 0, 0);
    planeActor->GetProperty()->SetAmbient(0);
    planeActor->GetProperty()->SetDiffuse(0);
    planeActor->GetProperty()->SetSpecular(0);
    rig.Renderer->AddActor(planeActor);
    CheckNear("box with opaque plane inside, thickness 21", rig.Centre(centre, zAxis, true),
      1.0 - std::pow(0.9, 21.0 / 4.0));
    CheckNear("box with opaque plane, perspective", rig.Centre(centre, zAxis, false),
      1.0 - std::pow(0.9, 21.0 / 4.0));
    // VTK's default window is multisampled (8 samples): its depth cannot be copied, only
    // resolved by a blit. The occlusion must hold there too.
    rig.Window->SetMultiSamples(8);
    CheckNear("box with opaque plane, multisampled window", rig.Centre(centre, zAxis, true),
      1.0 - std::pow(0.9, 21.0 / 4.0));
    rig.Window->SetMultiSamples(0);
    // With an overlay (issue 19): the same box as input 1, same grid and property. Optical
    // depths add, and the plane stops both inputs' rays: 21 of each, 1 - 0.9^(2 * 21 / 4)
    // (without the occlusion it would be 1 - 0.9^(2 * 31 / 4) = 0.962).
    mapper->SetOverlayInputData(1, box);
    mapper->SetOverlayProperty(1, rig.Property);
    CheckNear("box + the same box as overlay, opaque plane inside", rig.Centre(centre, zAxis, true),
      1.0 - std::pow(0.9, 42.0 / 4.0));
    CheckNear("box + the same box as overlay, opaque plane, perspective",
      rig.Centre(centre, zAxis, false), 1.0 - std::pow(0.9, 42.0 / 4.0));
    // The overlay moved 5 down z (registration): it covers z in [-5, 26], so along the ray from
    // z = 31 to the plane at 10 it adds 16: 1 - 0.9^((21 + 16) / 4).
    vtkNew<vtkMatrix4x4> down;
    down->SetElement(2, 3, -5.0);
    mapper->SetOverlayMatrix(1, down);
    CheckNear("box + overlay 5 lower, opaque plane inside", rig.Centre(centre, zAxis, true),
      1.0 - std::pow(0.9, 37.0 / 4.0));
    mapper->RemoveOverlay(1);
    rig.Renderer->RemoveActor(planeActor);

    // Camera inside the box at its centre, looking down -z: rays start on the near plane.
    vtkCamera* camera = rig.Renderer->GetActiveCamera();
    camera->SetParallelProjection(false);
    camera->SetPosition(15.5, 15.5, 15.5);
    camera->SetFocalPoint(15.5, 15.5, 0.0);
    camera->SetViewUp(0, 1, 0);
    camera->SetViewAngle(30.0);
    camera->SetClippingRange(0.25, 100.0);
    rig.Window->Render();
    CheckNear("camera inside the box, thickness 15.25",
      medvistest::Pixel(medvistest::Capture(rig.Window), 50, 50), 1.0 - std::pow(0.9, 15.25 / 4.0));

    // Average and additive of a constant volume: closed forms.
    mapper->SetSampleDistance(1.0);
    medvistest::MakeGreyProperty(rig.Property, -1.0, 3.0, 0.6); // t(1) = 0.5
    mapper->SetBlendModeToAverageIntensity();
    CheckNear("average of a constant: opacity * t", rig.Centre(centre, zAxis, true), 0.6 * 0.5);
    mapper->SetBlendModeToAdditive();
    rig.Property->SetScalarOpacityUnitDistance(62.0);
    CheckNear("additive of a constant: a * L/u * t", rig.Centre(centre, zAxis, true),
      0.6 * (31.0 / 62.0) * 0.5);
    mapper->SetBlendModeToComposite();
  }

  // ---- Linear ramp along x: MIP takes the entry value, MinIP the exit value -------------------
  {
    auto ramp = MakeVolume(32, 8, 8, 1, 1, 1, [](int i, int, int) { return i; });
    mapper->SetInputData(ramp);
    const double centre[3] = { 15.5, 3.5, 3.5 };
    for (int interpolation : { VTK_LINEAR_INTERPOLATION, VTK_NEAREST_INTERPOLATION })
    {
      medvistest::MakeGreyProperty(rig.Property, -10.0, 40.0, 1.0);
      rig.Property->SetInterpolationType(interpolation);
      const char* name = interpolation == VTK_LINEAR_INTERPOLATION ? "linear" : "nearest";
      for (bool parallel : { true, false })
      {
        char label[96];
        mapper->SetBlendModeToMaximumIntensity();
        std::snprintf(label, sizeof(label), "ramp MIP = value 31 at entry (%s, %s)", name,
          parallel ? "parallel" : "perspective");
        CheckNear(label, rig.Centre(centre, xAxis, parallel), (31.0 + 10.0) / 50.0);
        mapper->SetBlendModeToMinimumIntensity();
        std::snprintf(label, sizeof(label), "ramp MinIP = value 0 at exit (%s, %s)", name,
          parallel ? "parallel" : "perspective");
        CheckNear(label, rig.Centre(centre, xAxis, parallel), 10.0 / 50.0);
      }
    }
    // The same through the mapper's window instead of the functions' range.
    medvistest::MakeGreyProperty(rig.Property, 0.0, 1.0, 1.0);
    mapper->SetWindow(-10.0, 40.0);
    mapper->SetBlendModeToMaximumIntensity();
    CheckNear("ramp MIP through SetWindow(-10, 40)", rig.Centre(centre, xAxis, true), 0.82);
    mapper->SetBlendModeToMinimumIntensity();
    CheckNear("ramp MinIP through SetWindow(-10, 40)", rig.Centre(centre, xAxis, true), 0.2);
    mapper->ResetWindow();
  }

  // ---- Every scalar type: the value comes back exactly (window [c-1, c+1] -> grey 0.5) -------
  {
    medvistest::ErrorObserver* observer = medvistest::ErrorObserver::New();
    observer->Watch(mapper);
    struct Case
    {
      int Type;
      double Value;
      bool Warns;
    };
    const Case cases[] = { { VTK_UNSIGNED_CHAR, 0, false }, { VTK_UNSIGNED_CHAR, 255, false },
      { VTK_SIGNED_CHAR, -128, false }, { VTK_SIGNED_CHAR, 127, false },
      { VTK_UNSIGNED_SHORT, 0, false }, { VTK_UNSIGNED_SHORT, 65535, false },
      { VTK_UNSIGNED_SHORT, 1234, false }, { VTK_SHORT, -32768, false },
      { VTK_SHORT, 32767, false }, { VTK_SHORT, -1024, false }, { VTK_FLOAT, -123456.5, false },
      { VTK_FLOAT, 3.25e-3, false }, { VTK_INT, 100000, true }, { VTK_DOUBLE, 12345.25, true } };
    const double centre[3] = { 3.5, 3.5, 3.5 };
    mapper->SetBlendModeToMaximumIntensity();
    for (const Case& c : cases)
    {
      auto image = vtkSmartPointer<vtkImageData>::New();
      image->SetDimensions(8, 8, 8);
      image->AllocateScalars(c.Type, 1);
      vtkDataArray* scalars = image->GetPointData()->GetScalars();
      for (vtkIdType i = 0; i < scalars->GetNumberOfTuples(); ++i)
      {
        scalars->SetComponent(i, 0, c.Value);
      }
      mapper->SetInputData(image);
      medvistest::MakeGreyProperty(rig.Property, c.Value - 1.0, c.Value + 1.0, 1.0);
      observer->Reset();
      char label[96];
      std::snprintf(
        label, sizeof(label), "%s constant %.6g", image->GetScalarTypeAsString(), c.Value);
      CheckNear(label, rig.Centre(centre, zAxis, true), 0.5);
      CHECK(observer->Errors == 0);
      CHECK((observer->Warnings > 0) == c.Warns);
    }
    observer->Delete();
  }

  const GLenum glError = glGetError();
  CHECK(glError == GL_NO_ERROR);
  std::printf("%d failure(s)\n", failures);
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}

// Baseline-image scenes of vtkMedVisRaycastMapper, one per ctest entry (-scene <name>).
// Each renders the CT-like head phantom and compares with Testing/Baseline/<Test>.png twice:
// vtkTesting's regression test (threshold 0.05), and a tight numeric comparison of the same
// window image with the same baseline (vtkMedVisImageMetrics: RMSE and largest channel error
// over the footprint, in 8-bit steps, bounds from -max-rmse R -max-error E). vtkTesting's
// threshold lets a 1-2% shader error through; the numeric bounds, set a little above the
// measured headroom, do not. A scene with a baseline (-V) must be given both bounds.
//
//   TestMedVisRaycastScenes -scene NAME -V BASELINE.png -T DIR -max-rmse R -max-error E
//                           [-window CLASS]
// -window: fail unless vtkRenderWindow::New() gave that class (the X, EGL and OSMesa copies of
// the scenes prove which window drew them).
#include "MedVisTestHelpers.h"
#include "MedVisTransferFunction2D.h"

#include "Private/vtkMedVisOpenGL.h"
#include "vtkActor.h"
#include "vtkColorTransferFunction.h"
#include "vtkContourValues.h"
#include "vtkCylinderSource.h"
#include "vtkDataArray.h"
#include "vtkExtractVOI.h"
#include "vtkImageChangeInformation.h"
#include "vtkLight.h"
#include "vtkMatrix3x3.h"
#include "vtkMedVisHeadPhantomSource.h"
#include "vtkMedVisImageMetrics.h"
#include "vtkMedVisRaycastMapper.h"
#include "vtkPNGReader.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPlane.h"
#include "vtkPointData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkTransform.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace
{
// Dense soft tissue for the clip scenes: the brain is nearly opaque within a few mm, so that a
// cut face reads as a slice of the data on the plane (ventricles dark, lesions red, skull white).
void MakeCutFaceProperty(vtkVolumeProperty* property)
{
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(-1000.0, 0.0, 0.0, 0.0);
  color->AddRGBPoint(0.0, 0.15, 0.2, 0.35);
  color->AddRGBPoint(20.0, 0.3, 0.35, 0.55);
  color->AddRGBPoint(40.0, 0.85, 0.65, 0.55);
  color->AddRGBPoint(65.0, 0.95, 0.25, 0.2);
  color->AddRGBPoint(300.0, 1.0, 0.9, 0.75);
  color->AddRGBPoint(1000.0, 1.0, 1.0, 1.0);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(-1000.0, 0.0);
  opacity->AddPoint(-300.0, 0.0);
  opacity->AddPoint(0.0, 0.3);
  opacity->AddPoint(40.0, 0.4);
  opacity->AddPoint(1000.0, 0.8);
  property->SetColor(color);
  property->SetScalarOpacity(opacity);
  property->SetInterpolationTypeToLinear();
  property->SetScalarOpacityUnitDistance(2.0);
}

// A clip plane through `origin` keeping the side `normal` points to.
void AddPlane(
  vtkMedVisRaycastMapper* mapper, double ox, double oy, double oz, double nx, double ny, double nz)
{
  vtkNew<vtkPlane> plane;
  plane->SetOrigin(ox, oy, oz);
  plane->SetNormal(nx, ny, nz);
  mapper->AddClippingPlane(plane);
}

// Octant facing the camera: the three axis planes through the centre, normals pointing towards
// the camera's side, so that cut-away removes the octant nearest the eye.
void AddCameraOctant(vtkMedVisRaycastMapper* mapper, vtkCamera* camera)
{
  double p[3], f[3];
  camera->GetPosition(p);
  camera->GetFocalPoint(f);
  for (int axis = 0; axis < 3; ++axis)
  {
    double n[3] = { 0.0, 0.0, 0.0 };
    n[axis] = p[axis] > f[axis] ? 1.0 : -1.0;
    AddPlane(mapper, 0.0, 0.0, 0.0, n[0], n[1], n[2]);
  }
}

// `count` planes tangent to the sphere of `radius` about the origin (Fibonacci directions),
// normals inward: keep mode leaves a faceted ball, as in the seeds' sphere cut from planes.
void AddSpherePlanes(vtkMedVisRaycastMapper* mapper, int count, double radius)
{
  const double golden = 3.14159265358979323846 * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < count; ++i)
  {
    const double z = 1.0 - (2.0 * i + 1.0) / count;
    const double r = std::sqrt(1.0 - z * z);
    const double phi = golden * i;
    const double u[3] = { r * std::cos(phi), r * std::sin(phi), z };
    AddPlane(mapper, radius * u[0], radius * u[1], radius * u[2], -u[0], -u[1], -u[2]);
  }
}

// The tight comparison: the window's RGB image against the baseline PNG, both in 8-bit steps.
// Fails when either bound is exceeded, when the images cannot be compared, or when the
// footprint is empty (nothing to compare is not a pass).
int CompareNumerically(
  vtkRenderWindow* window, const std::string& baseline, double maxRmse, double maxError)
{
  vtkNew<vtkPNGReader> reader;
  if (!reader->CanReadFile(baseline.c_str()))
  {
    std::cerr << "ERROR: cannot read the baseline " << baseline << " for the numeric comparison\n";
    return EXIT_FAILURE;
  }
  reader->SetFileName(baseline.c_str());
  reader->Update();
  vtkSmartPointer<vtkImageData> shot = medvistest::Capture(window);
  vtkNew<vtkMedVisImageMetrics> metrics;
  if (!metrics->Compare(shot, reader->GetOutput()))
  {
    std::cerr << "ERROR: the image and " << baseline
              << " cannot be compared: " << metrics->GetSummary() << "\n";
    return EXIT_FAILURE;
  }
  const double rmse = 255.0 * metrics->GetRMSE();
  const double worst = 255.0 * metrics->GetMaximumError();
  std::printf("numeric comparison with %s: RMSE %.4f/255 (bound %g), max %.1f/255 (bound %g), "
              "%.3f%% of pixels > 1/255, footprint %lld px\n",
    baseline.c_str(), rmse, maxRmse, worst, maxError, 100.0 * metrics->GetFractionAbove1(),
    static_cast<long long>(metrics->GetNumberOfFootprintPixels()));
  if (metrics->GetNumberOfFootprintPixels() == 0)
  {
    std::cerr << "ERROR: empty footprint: neither image shows anything\n";
    return EXIT_FAILURE;
  }
  if (!(rmse <= maxRmse) || !(worst <= maxError))
  {
    std::cerr << "ERROR: the image differs from " << baseline << " beyond the numeric bounds\n";
    return EXIT_FAILURE;
  }
  return EXIT_SUCCESS;
}
}

int TestMedVisRaycastScenes(int argc, char* argv[])
{
  std::string scene = "composite";
  std::string baseline;
  std::string expectedWindow;
  double maxRmse = -1.0, maxError = -1.0;
  for (int i = 1; i + 1 < argc; ++i)
  {
    if (std::strcmp(argv[i], "-scene") == 0)
    {
      scene = argv[i + 1];
    }
    else if (std::strcmp(argv[i], "-window") == 0)
    {
      expectedWindow = argv[i + 1];
    }
    else if (std::strcmp(argv[i], "-V") == 0)
    {
      baseline = argv[i + 1];
    }
    else if (std::strcmp(argv[i], "-max-rmse") == 0)
    {
      maxRmse = std::atof(argv[i + 1]);
    }
    else if (std::strcmp(argv[i], "-max-error") == 0)
    {
      maxError = std::atof(argv[i + 1]);
    }
  }
  if (!baseline.empty() && (maxRmse < 0.0 || maxError < 0.0))
  {
    std::cerr << "ERROR: scene " << scene
              << " has a baseline but no numeric bounds "
                 "(-max-rmse, -max-error)\n";
    return EXIT_FAILURE;
  }

  vtkNew<vtkMedVisHeadPhantomSource> phantom;
  phantom->SetDimensions(128, 128, 128);
  phantom->SetSupersampling(2);
  phantom->Update();
  vtkSmartPointer<vtkImageData> image = phantom->GetOutput();

  vtkNew<vtkMedVisRaycastMapper> mapper;
  vtkNew<vtkVolumeProperty> property;
  medvistest::MakeHeadProperty(property);
  mapper->SetInputData(image);
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(property);

  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0.0, 0.0, 0.0);
  renderer->AddVolume(volume);
  vtkNew<vtkRenderWindow> window;
  if (!expectedWindow.empty() && expectedWindow != window->GetClassName())
  {
    std::cerr << "ERROR: vtkRenderWindow::New() gave " << window->GetClassName() << ", not "
              << expectedWindow << "\n";
    return EXIT_FAILURE;
  }
  medvistest::SetUpWindow(window, 300, 300);
  window->AddRenderer(renderer);

  bool framed = false;
  if (scene == "composite")
  {
  }
  else if (scene == "composite-opacity-2pc")
  {
    // The composite scene with every sample's opacity-correction exponent 2% too large (for the
    // proof test of the numeric comparison): vtkTesting's threshold does not see it.
    property->SetScalarOpacityUnitDistance(property->GetScalarOpacityUnitDistance() / 1.02);
  }
  else if (scene == "mip" || scene == "minip" || scene == "average" || scene == "additive")
  {
    // Grey ramps for the projections.
    if (scene == "mip")
    {
      medvistest::MakeGreyProperty(property, -200.0, 1200.0, 1.0);
      mapper->SetBlendModeToMaximumIntensity();
    }
    else if (scene == "minip")
    {
      // A block inside the brain: the darkest value along each ray is brain (40 HU) or the
      // ventricles' CSF (5 HU), never the air around the head.
      vtkNew<vtkExtractVOI> voi;
      voi->SetInputData(image);
      voi->SetVOI(38, 89, 38, 89, 38, 89);
      voi->Update();
      image = voi->GetOutput();
      mapper->SetInputData(image);
      medvistest::MakeGreyProperty(property, -20.0, 60.0, 1.0);
      mapper->SetBlendModeToMinimumIntensity();
    }
    else if (scene == "average")
    {
      medvistest::MakeGreyProperty(property, -1000.0, 1000.0, 1.0);
      mapper->SetBlendModeToAverageIntensity();
      mapper->SetAverageIPScalarRange(-500.0, 3000.0); // average tissue, not the air
    }
    else
    {
      medvistest::MakeGreyProperty(property, -1000.0, 1000.0, 1.0);
      property->SetScalarOpacityUnitDistance(150.0);
      mapper->SetBlendModeToAdditive();
    }
  }
  else if (scene == "nearest")
  {
    property->SetInterpolationTypeToNearest();
    renderer->GetActiveCamera()->Zoom(1.0);
  }
  else if (scene == "window")
  {
    // The functions span [-1000, 1000]; stretched over [-280, 120] soft tissue (40 HU) takes
    // the opacity bone had, and the skull (above the window) the functions' last entry.
    mapper->SetWindow(-280.0, 120.0);
  }
  else if (scene == "window-overrides")
  {
    // Soft-tissue window with the overrides: air/fat below turned off, bone above red and dim.
    mapper->SetWindowLevel(400.0, 40.0);
    mapper->SetBelowWindowOpacity(0.0);
    mapper->SetAboveWindowOpacity(0.05);
    mapper->SetAboveWindowColor(1.0, 0.1, 0.1);
  }
  else if (scene == "inside")
  {
    // Camera inside the head (in the brain, behind the frontal bone) looking back: rays start
    // on the near plane.
    medvistest::FrameHead(renderer);
    vtkCamera* camera = renderer->GetActiveCamera();
    camera->SetPosition(0.0, 20.0, 10.0);
    camera->SetFocalPoint(0.0, -80.0, 10.0);
    camera->SetViewUp(0.0, 0.0, 1.0);
    camera->SetViewAngle(70.0);
    camera->SetClippingRange(0.5, 500.0);
    framed = true;
  }
  else if (scene == "parallel")
  {
    medvistest::FrameHead(renderer);
    renderer->GetActiveCamera()->ParallelProjectionOn();
    renderer->ResetCamera();
    renderer->GetActiveCamera()->Zoom(1.5);
    framed = true;
  }
  else if (scene == "mesh")
  {
    // An opaque rod through the head: rays stop at its surface, the rod hides what is behind.
    vtkNew<vtkCylinderSource> rod;
    rod->SetRadius(12.0);
    rod->SetHeight(260.0);
    rod->SetResolution(48);
    rod->SetCenter(0.0, 0.0, 0.0);
    vtkNew<vtkPolyDataMapper> rodMapper;
    rodMapper->SetInputConnection(rod->GetOutputPort());
    vtkNew<vtkActor> rodActor;
    rodActor->SetMapper(rodMapper);
    rodActor->GetProperty()->SetColor(0.2, 0.6, 1.0);
    rodActor->RotateZ(60.0);
    rodActor->RotateX(20.0);
    renderer->AddActor(rodActor);
  }
  else if (scene == "shaded")
  {
    // Shaded composite ("composite surface"): the CT look lit by the headlight.
    property->ShadeOn();
    property->SetAmbient(0.25);
    property->SetDiffuse(0.75);
    property->SetSpecular(0.35);
    property->SetSpecularPower(24.0);
  }
  else if (scene == "shaded-lights")
  {
    // Two coloured scene lights (one positional spot) instead of the headlight.
    property->ShadeOn();
    property->SetAmbient(0.15);
    property->SetDiffuse(0.85);
    property->SetSpecular(0.3);
    property->SetSpecularPower(16.0);
    medvistest::FrameHead(renderer);
    framed = true;
    vtkNew<vtkLight> warm;
    warm->SetLightTypeToSceneLight();
    warm->SetPosition(-300.0, -300.0, 200.0);
    warm->SetFocalPoint(0.0, 0.0, 0.0);
    warm->SetColor(1.0, 0.75, 0.5);
    vtkNew<vtkLight> spot;
    spot->SetLightTypeToSceneLight();
    spot->PositionalOn();
    spot->SetPosition(250.0, -250.0, 50.0);
    spot->SetFocalPoint(0.0, 0.0, 0.0);
    spot->SetConeAngle(30.0);
    spot->SetColor(0.5, 0.7, 1.0);
    renderer->AddLight(warm);
    renderer->AddLight(spot);
  }
  else if (scene == "gradient-opacity")
  {
    // Gradient-magnitude opacity: the insides of tissues fade, their boundaries stay.
    vtkNew<vtkPiecewiseFunction> gradient;
    gradient->AddPoint(0.0, 0.0);
    gradient->AddPoint(20.0, 0.0);
    gradient->AddPoint(120.0, 1.0);
    property->SetGradientOpacity(gradient);
    property->ShadeOn();
  }
  else if (scene == "iso")
  {
    // Two isosurfaces: translucent skin (-500 HU) over opaque bone (500 HU), shaded.
    vtkNew<vtkColorTransferFunction> color;
    color->AddRGBPoint(-1000.0, 0.9, 0.65, 0.55);
    color->AddRGBPoint(0.0, 0.9, 0.65, 0.55);
    color->AddRGBPoint(400.0, 1.0, 0.98, 0.9);
    color->AddRGBPoint(1100.0, 1.0, 0.98, 0.9);
    vtkNew<vtkPiecewiseFunction> opacity;
    opacity->AddPoint(-1000.0, 0.35);
    opacity->AddPoint(0.0, 0.35);
    opacity->AddPoint(400.0, 1.0);
    opacity->AddPoint(1100.0, 1.0);
    property->SetColor(color);
    property->SetScalarOpacity(opacity);
    property->ShadeOn();
    property->SetAmbient(0.2);
    property->SetDiffuse(0.8);
    property->SetSpecular(0.3);
    property->SetSpecularPower(20.0);
    property->GetIsoSurfaceValues()->SetValue(0, -500.0);
    property->GetIsoSurfaceValues()->SetValue(1, 500.0);
    mapper->SetBlendModeToIsoSurface();
  }
  else if (scene == "iso-mesh")
  {
    // An opaque bone isosurface and a rod through it: each hides the other where it is in
    // front (the rays stop at the rod; the surface writes its depth).
    vtkNew<vtkPiecewiseFunction> opacity;
    opacity->AddPoint(-1000.0, 1.0);
    opacity->AddPoint(1100.0, 1.0);
    property->SetScalarOpacity(opacity);
    property->ShadeOn();
    property->GetIsoSurfaceValues()->SetValue(0, 500.0);
    mapper->SetBlendModeToIsoSurface();
    vtkNew<vtkCylinderSource> rod;
    rod->SetRadius(10.0);
    rod->SetHeight(260.0);
    rod->SetResolution(48);
    vtkNew<vtkPolyDataMapper> rodMapper;
    rodMapper->SetInputConnection(rod->GetOutputPort());
    vtkNew<vtkActor> rodActor;
    rodActor->SetMapper(rodMapper);
    rodActor->GetProperty()->SetColor(0.2, 0.6, 1.0);
    rodActor->RotateZ(60.0);
    rodActor->RotateX(20.0);
    renderer->AddActor(rodActor);
  }
  else if (scene == "oblique")
  {
    // Anisotropic voxels and a direction matrix rotated 30 degrees about z and 20 about x:
    // what an oblique MR acquisition delivers. The head must look like the head, turned.
    vtkNew<vtkImageChangeInformation> change;
    change->SetInputData(image);
    change->SetOutputSpacing(200.0 / 127.0, 1.25 * 200.0 / 127.0, 0.8 * 200.0 / 127.0);
    change->Update();
    image = change->GetOutput();
    vtkNew<vtkTransform> rotation;
    rotation->RotateZ(30.0);
    rotation->RotateX(20.0);
    vtkNew<vtkMatrix3x3> direction;
    for (int r = 0; r < 3; ++r)
    {
      for (int c = 0; c < 3; ++c)
      {
        direction->SetElement(r, c, rotation->GetMatrix()->GetElement(r, c));
      }
    }
    image->SetDirectionMatrix(direction);
    image->SetOrigin(-100.0, -100.0, -100.0);
    mapper->SetInputData(image);
  }
  else if (scene == "faraway")
  {
    // The head 1e6 mm away from the world origin, the camera the same relative to it.
    vtkNew<vtkImageData> moved;
    moved->ShallowCopy(image);
    double origin[3];
    image->GetOrigin(origin);
    moved->SetOrigin(origin[0] + 1.0e6, origin[1] - 1.0e6, origin[2] + 1.0e6);
    image = moved;
    mapper->SetInputData(image);
    vtkCamera* camera = renderer->GetActiveCamera();
    camera->SetFocalPoint(1.0e6, -1.0e6, 1.0e6);
    camera->SetPosition(1.0e6, -1.0e6 - 1.0, 1.0e6);
    camera->SetViewUp(0.0, 0.0, 1.0);
    camera->Azimuth(-35.0);
    camera->Elevation(20.0);
    renderer->ResetCamera();
    camera->Zoom(1.5);
    framed = true;
  }
  else if (scene == "volume-matrix")
  {
    // The head turned and moved by the vtkVolume's matrix, the camera turned and moved with it:
    // the picture must not change.
    medvistest::FrameHead(renderer);
    volume->SetPosition(300.0, -50.0, 120.0);
    volume->RotateZ(90.0);
    volume->RotateX(-30.0);
    vtkCamera* camera = renderer->GetActiveCamera();
    // Apply the same rigid motion to the camera.
    vtkNew<vtkTransform> motion;
    motion->SetMatrix(volume->GetMatrix());
    double p[3], f[3], u[3];
    camera->GetPosition(p);
    camera->GetFocalPoint(f);
    camera->GetViewUp(u);
    double pm[3], fm[3], um[3];
    motion->TransformPoint(p, pm);
    motion->TransformPoint(f, fm);
    motion->TransformVector(u, um);
    camera->SetPosition(pm);
    camera->SetFocalPoint(fm);
    camera->SetViewUp(um);
    renderer->ResetCameraClippingRange();
    framed = true;
  }
  else if (scene == "clip-keep")
  {
    MakeCutFaceProperty(property);
    // Two oblique planes, keep mode: the cut faces show the data exactly on the planes.
    AddPlane(mapper, 0.0, -10.0, 0.0, 0.35, 1.0, 0.25);
    AddPlane(mapper, 0.0, 0.0, 40.0, 0.3, -0.2, -1.0);
  }
  else if (scene == "clip-cutaway")
  {
    MakeCutFaceProperty(property);
    // The octant nearest the eye cut out of the head: the ventricles and lesions inside show.
    medvistest::FrameHead(renderer);
    AddCameraOctant(mapper, renderer->GetActiveCamera());
    mapper->SetClippingModeToCutAway();
    framed = true;
  }
  else if (scene == "clip-wedge")
  {
    MakeCutFaceProperty(property);
    // A wedge (two oblique planes meeting along a line through the head) removed, cut-away.
    AddPlane(mapper, 0.0, 0.0, 0.0, 0.8, -0.6, 0.0);
    AddPlane(mapper, 0.0, 0.0, 0.0, -0.8, -0.6, 0.2);
    mapper->SetClippingModeToCutAway();
  }
  else if (scene == "clip-sphere")
  {
    MakeCutFaceProperty(property);
    // A ball of radius 70 mm cut from 256 tangent planes, keep mode.
    AddSpherePlanes(mapper, 256, 70.0);
  }
  else if (scene == "clip-volume-matrix")
  {
    MakeCutFaceProperty(property);
    // Planes are in world coordinates: on a rotated and scaled vtkVolume the cut stays where
    // the planes are in the world, not where they would be in the data.
    volume->RotateZ(40.0);
    volume->RotateX(-25.0);
    volume->SetScale(1.2, 0.8, 1.0);
    AddPlane(mapper, 0.0, 0.0, 0.0, 1.0, 0.0, 0.2);
    AddPlane(mapper, 0.0, 0.0, 60.0, 0.0, 0.0, -1.0);
    medvistest::FrameHead(renderer);
    renderer->GetActiveCamera()->Zoom(1.3);
    framed = true;
  }
  else if (scene == "clip-mesh")
  {
    MakeCutFaceProperty(property);
    // An opaque rod crossing a head with its near octant cut away: the rod hides the volume
    // behind it and shows through the cut.
    vtkNew<vtkCylinderSource> rod;
    rod->SetRadius(10.0);
    rod->SetHeight(260.0);
    rod->SetResolution(48);
    vtkNew<vtkPolyDataMapper> rodMapper;
    rodMapper->SetInputConnection(rod->GetOutputPort());
    vtkNew<vtkActor> rodActor;
    rodActor->SetMapper(rodMapper);
    rodActor->GetProperty()->SetColor(0.2, 0.6, 1.0);
    rodActor->RotateZ(60.0);
    rodActor->RotateX(20.0);
    renderer->AddActor(rodActor);
    medvistest::FrameHead(renderer);
    AddCameraOctant(mapper, renderer->GetActiveCamera());
    mapper->SetClippingModeToCutAway();
    framed = true;
  }
  else if (scene == "drr" || scene == "drr-bone")
  {
    // Digitally reconstructed radiograph from the front-left. Without a window every tissue
    // attenuates (mu = MuWater (1 + HU / 1000)): a grey head, the skull's rim brightest where
    // the rays run along it. MuWater is lowered from water's 0.02 / mm so that the ~18 cm of
    // head do not saturate. With a bone window [300, 1000] HU the soft tissue does not
    // attenuate and only the skull and the calcifications remain.
    mapper->SetBlendModeToDRR();
    mapper->SetMuWater(0.008);
    if (scene == "drr-bone")
    {
      mapper->SetMuWater(0.02);
      mapper->SetWindow(300.0, 1000.0);
    }
  }
  else if (scene == "tf2d")
  {
    // A 2D transfer function isolating the skull's boundary: opacity only for values between
    // the scalp/brain (40 HU) and the bone (1000 HU), and only where |g| is high (the partial-
    // volume voxels of the skull's two faces). The skull's inside (1000 HU, |g| ~ 0), the scalp's
    // edge with the air (below 250 HU) and the homogeneous brain stay transparent: a hollow
    // shell of two shaded faces.
    double range[2];
    image->GetPointData()->GetScalars()->GetFiniteRange(range, 0);
    const double top = medvistest::TransferFunction2DGradientTop(image, range[0], range[1]);
    const double ivory[3] = { 1.0, 0.92, 0.78 };
    vtkSmartPointer<vtkImageData> table = medvistest::MakeBoxTransferFunction2D(64, 32, range[0],
      range[1], top, 250.0, 800.0, 100.0, 0.35 * top, 1.0e9, 0.1 * top, ivory, 0.5);
    property->SetTransferFunction2D(table);
    property->SetTransferFunctionMode(vtkVolumeProperty::TF_2D);
    property->ShadeOn();
    property->SetAmbient(0.3);
    property->SetDiffuse(0.7);
    property->SetSpecular(0.2);
    property->SetSpecularPower(16.0);
    // The octant nearest the eye cut away: around it the skull's outer face, in the cut its
    // section as two thin rims (outer and inner faces) around a transparent inside, and through
    // it the inner face of the back of the skull; the brain in between adds nothing.
    medvistest::FrameHead(renderer);
    AddCameraOctant(mapper, renderer->GetActiveCamera());
    mapper->SetClippingModeToCutAway();
    framed = true;
  }
  else if (scene == "iso-clip")
  {
    // Opaque skin (-500 HU) and bone (500 HU) isosurfaces with the octant nearest the eye cut
    // away: the skull shows under the cut skin, the brain's calcifications inside the cut
    // skull.
    vtkNew<vtkColorTransferFunction> color;
    color->AddRGBPoint(-1000.0, 0.9, 0.65, 0.55);
    color->AddRGBPoint(0.0, 0.9, 0.65, 0.55);
    color->AddRGBPoint(400.0, 1.0, 0.98, 0.9);
    color->AddRGBPoint(1100.0, 1.0, 0.98, 0.9);
    vtkNew<vtkPiecewiseFunction> opacity;
    opacity->AddPoint(-1000.0, 1.0);
    opacity->AddPoint(1100.0, 1.0);
    property->SetColor(color);
    property->SetScalarOpacity(opacity);
    property->ShadeOn();
    property->SetAmbient(0.2);
    property->SetDiffuse(0.8);
    property->SetSpecular(0.3);
    property->SetSpecularPower(20.0);
    property->GetIsoSurfaceValues()->SetValue(0, -500.0);
    property->GetIsoSurfaceValues()->SetValue(1, 500.0);
    mapper->SetBlendModeToIsoSurface();
    medvistest::FrameHead(renderer);
    AddCameraOctant(mapper, renderer->GetActiveCamera());
    mapper->SetClippingModeToCutAway();
    framed = true;
  }
  else if (scene == "shaded-clip")
  {
    // Shaded composite with an oblique plane (keep mode) through the head: the lit skull and
    // scalp behind the plane, the cut face showing the brain and its ventricles.
    MakeCutFaceProperty(property);
    property->ShadeOn();
    property->SetAmbient(0.3);
    property->SetDiffuse(0.7);
    property->SetSpecular(0.2);
    property->SetSpecularPower(16.0);
    AddPlane(mapper, 0.0, -10.0, 0.0, 0.35, 1.0, 0.25);
  }
  else if (scene == "crop-cross")
  {
    // Cropping (issue 15): VTK's cross preset with region planes around the centre of the head;
    // the crop faces show the data exactly on the planes.
    MakeCutFaceProperty(property);
    double b[6];
    image->GetBounds(b);
    mapper->CroppingOn();
    mapper->SetCroppingRegionPlanes(b[0] + 0.3 * (b[1] - b[0]), b[0] + 0.7 * (b[1] - b[0]),
      b[2] + 0.25 * (b[3] - b[2]), b[2] + 0.6 * (b[3] - b[2]), b[4] + 0.35 * (b[5] - b[4]),
      b[4] + 0.8 * (b[5] - b[4]));
    mapper->SetCroppingRegionFlagsToCross();
  }
  else if (scene == "slice-oblique")
  {
    // Slice blending (issue 15): an oblique plane through the head, a soft-tissue window, a
    // clip plane cutting the slice.
    vtkNew<vtkColorTransferFunction> gray;
    gray->AddRGBPoint(-1000.0, 0.0, 0.0, 0.0);
    gray->AddRGBPoint(1000.0, 1.0, 1.0, 1.0);
    vtkNew<vtkPiecewiseFunction> opaque;
    opaque->AddPoint(-1000.0, 1.0);
    opaque->AddPoint(1000.0, 1.0);
    property->SetColor(gray);
    property->SetScalarOpacity(opaque);
    vtkNew<vtkPlane> slice;
    slice->SetOrigin(0.0, 0.0, 10.0);
    slice->SetNormal(0.2, -0.35, 0.9);
    property->SetSliceFunction(slice);
    mapper->SetBlendModeToSlice();
    mapper->SetWindowLevel(400.0, 40.0);
    AddPlane(mapper, 40.0, 0.0, 0.0, -1.0, 0.3, 0.0);
  }
  else
  {
    std::cerr << "ERROR: unknown scene " << scene << "\n";
    return EXIT_FAILURE;
  }

  if (!framed)
  {
    medvistest::FrameHead(renderer);
  }
  window->Render();

  if (!mapper->GetLastRenderDrew())
  {
    std::cerr << "ERROR: the mapper drew nothing in scene " << scene << "\n";
    return EXIT_FAILURE;
  }
  const GLenum glError = glGetError();
  if (glError != GL_NO_ERROR)
  {
    std::cerr << "ERROR: GL error 0x" << std::hex << glError << " left after rendering\n";
    return EXIT_FAILURE;
  }
  // The numeric comparison reads the frame just drawn; then vtkTesting's (which writes the test
  // image and the difference to -T). Both run, both must pass.
  const int numeric =
    baseline.empty() ? EXIT_SUCCESS : CompareNumerically(window, baseline, maxRmse, maxError);
  const int regression = medvistest::CompareWithBaseline(argc, argv, window, 0.05);
  return regression == EXIT_SUCCESS && numeric == EXIT_SUCCESS ? EXIT_SUCCESS : EXIT_FAILURE;
}

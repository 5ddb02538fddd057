// MR + MR fusion (issue 19): the shared oblique MR brain series (read by
// vtkMedVisDICOMSeriesReader, direction matrix and all) fused with a second copy of itself that
// was moved by a known rigid motion and resampled onto another grid at test time:
//  1. the motion A (base data frame -> the copy's data frame): 8 degrees about the axis
//     (0.3, -0.5, 0.8) through the base's centre, then a shift of (7, -5, 4) mm;
//  2. the copy's grid: axis-aligned in its own frame (identity direction matrix), spacing
//     0.9 x 1.1 x 2.2 mm, over the bounding box of the base's box moved by A;
//  3. its values: vtkImageReslice (linear, background 0) of the base at A^-1 y for each grid
//     point y. vtkImageReslice is given the base as a shallow copy with an identity direction
//     matrix and origin 0 (so that no VTK version's handling of direction matrices matters) and
//     the reslice axes M^-1 A^-1, M the base's index-aligned frame -> its data frame.
// The copy's overlay matrix is then A^-1 (its data frame -> the base's), which puts its
// structures back onto the base's. Checks:
//  - geometry: input 0 made fully transparent, the copy alone (the base's own property) must
//    draw what the base alone draws, both cut 4 mm inside the base's box faces (RMSE <= 2.5/255,
//    at most 3% of the pixels off by more than 4/255; measured 1.67 and 0.7%); with the matrix
//    wrong by 5 mm along x the error must grow clearly (at least 5x the registered RMSE;
//    measured 20.1/255, 12x): the check can fail;
//  - the fused scene (grey base, the copy's bright structures in hot colours under an overlay
//    window, a world clip plane cutting both) against vtkMedVisReferenceRaycaster within the
//    bounds of the overlay reference suite (RMSE 1.5, max 12 in 8-bit steps), and against its
//    baseline (-V).
//   TestMedVisDICOMFusionMR -D <shared/data> -V <png> -T <temporary>
#include "MedVisTestHelpers.h"

#include "vtkColorTransferFunction.h"
#include "vtkImageData.h"
#include "vtkImageReslice.h"
#include "vtkMatrix3x3.h"
#include "vtkMatrix4x4.h"
#include "vtkMedVisDICOMSeriesReader.h"
#include "vtkMedVisImageMetrics.h"
#include "vtkMedVisRaycastMapper.h"
#include "vtkMedVisReferenceRaycaster.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPlane.h"
#include "vtkTransform.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>

namespace
{
// The base's index-aligned frame (origin 0, identity direction, its spacing) -> its data frame.
vtkSmartPointer<vtkMatrix4x4> IndexAlignedToData(vtkImageData* image)
{
  vtkSmartPointer<vtkMatrix4x4> m = vtkSmartPointer<vtkMatrix4x4>::New();
  vtkMatrix3x3* d = image->GetDirectionMatrix();
  const double* o = image->GetOrigin();
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      m->SetElement(r, c, d->GetElement(r, c));
    }
    m->SetElement(r, 3, o[r]);
  }
  return m;
}

// The copy: `base` moved by `motion` (base data -> copy data) on a grid of `spacing`.
vtkSmartPointer<vtkImageData> MovedCopy(
  vtkImageData* base, vtkMatrix4x4* motion, const double spacing[3])
{
  // The base's box corners in its data frame, moved: the copy's grid covers them.
  int dims[3];
  base->GetDimensions(dims);
  const double* sp = base->GetSpacing();
  vtkSmartPointer<vtkMatrix4x4> toData = IndexAlignedToData(base);
  double lo[3] = { std::numeric_limits<double>::max(), std::numeric_limits<double>::max(),
    std::numeric_limits<double>::max() };
  double hi[3] = { -lo[0], -lo[1], -lo[2] };
  for (int c = 0; c < 8; ++c)
  {
    const double aligned[4] = { (c & 1) ? (dims[0] - 1) * sp[0] : 0.0,
      (c & 2) ? (dims[1] - 1) * sp[1] : 0.0, (c & 4) ? (dims[2] - 1) * sp[2] : 0.0, 1.0 };
    double data[4], moved[4];
    toData->MultiplyPoint(aligned, data);
    motion->MultiplyPoint(data, moved);
    for (int a = 0; a < 3; ++a)
    {
      lo[a] = std::min(lo[a], moved[a]);
      hi[a] = std::max(hi[a], moved[a]);
    }
  }
  int extent[6];
  for (int a = 0; a < 3; ++a)
  {
    extent[2 * a] = 0;
    extent[2 * a + 1] = static_cast<int>(std::ceil((hi[a] - lo[a]) / spacing[a]));
  }
  // Reslice axes: copy point y -> A^-1 y (base data) -> M^-1 (base's index-aligned frame).
  vtkNew<vtkMatrix4x4> back;
  vtkMatrix4x4::Invert(motion, back);
  vtkNew<vtkMatrix4x4> fromData;
  vtkMatrix4x4::Invert(toData, fromData);
  vtkNew<vtkMatrix4x4> axes;
  vtkMatrix4x4::Multiply4x4(fromData, back, axes);
  vtkNew<vtkImageData> aligned;
  aligned->ShallowCopy(base);
  aligned->SetOrigin(0.0, 0.0, 0.0);
  const double identity[9] = { 1, 0, 0, 0, 1, 0, 0, 0, 1 };
  aligned->SetDirectionMatrix(identity);
  vtkNew<vtkImageReslice> reslice;
  reslice->SetInputData(aligned);
  reslice->SetResliceAxes(axes);
  reslice->SetInterpolationModeToLinear();
  reslice->SetBackgroundLevel(0.0);
  reslice->SetOutputSpacing(spacing[0], spacing[1], spacing[2]);
  reslice->SetOutputOrigin(lo[0], lo[1], lo[2]);
  reslice->SetOutputExtent(extent);
  reslice->Update();
  vtkSmartPointer<vtkImageData> copy = vtkSmartPointer<vtkImageData>::New();
  copy->DeepCopy(reslice->GetOutput());
  copy->SetDirectionMatrix(identity);
  return copy;
}

// Clip planes `inset` mm inside each face of the image's box (its data frame).
void InsetBox(vtkImageData* image, double inset, vtkMedVisRaycastMapper* mapper)
{
  int dims[3];
  image->GetDimensions(dims);
  const double* sp = image->GetSpacing();
  const double* o = image->GetOrigin();
  vtkMatrix3x3* d = image->GetDirectionMatrix();
  for (int a = 0; a < 3; ++a)
  {
    const double axis[3] = { d->GetElement(0, a), d->GetElement(1, a), d->GetElement(2, a) };
    const double length = (dims[a] - 1) * sp[a];
    for (int side = 0; side < 2; ++side)
    {
      const double along = side == 0 ? inset : length - inset;
      const double sign = side == 0 ? 1.0 : -1.0; // the normal points inwards: that side is kept
      vtkNew<vtkPlane> plane;
      plane->SetOrigin(o[0] + along * axis[0], o[1] + along * axis[1], o[2] + along * axis[2]);
      plane->SetNormal(sign * axis[0], sign * axis[1], sign * axis[2]);
      mapper->AddClippingPlane(plane);
    }
  }
}

// Grey ramp: brain translucent, the bright (enhancing, fatty) structures denser.
void GreyProperty(vtkVolumeProperty* p, double alphaScale)
{
  vtkNew<vtkColorTransferFunction> grey;
  grey->AddRGBPoint(0.0, 0.0, 0.0, 0.0);
  grey->AddRGBPoint(400.0, 0.35, 0.35, 0.38);
  grey->AddRGBPoint(1200.0, 0.75, 0.75, 0.75);
  grey->AddRGBPoint(2505.0, 1.0, 1.0, 1.0);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0.0, 0.0);
  opacity->AddPoint(250.0, 0.0);
  opacity->AddPoint(700.0, 0.04 * alphaScale);
  opacity->AddPoint(1400.0, 0.12 * alphaScale);
  opacity->AddPoint(2505.0, 0.4 * alphaScale);
  p->SetColor(grey);
  p->SetScalarOpacity(opacity);
  p->SetInterpolationTypeToLinear();
  p->SetScalarOpacityUnitDistance(2.0);
}

// Hot colours over the copy's values, opaque only in the top part of its window (under the
// scene's window 100..2000 from data value ~930 on: the brightest 7% of the series).
void HotProperty(vtkVolumeProperty* p)
{
  vtkNew<vtkColorTransferFunction> hot;
  hot->AddRGBPoint(0.0, 0.0, 0.0, 0.0);
  hot->AddRGBPoint(1000.0, 0.7, 0.0, 0.0);
  hot->AddRGBPoint(1800.0, 1.0, 0.6, 0.0);
  hot->AddRGBPoint(2505.0, 1.0, 1.0, 0.7);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0.0, 0.0);
  opacity->AddPoint(1100.0, 0.0);
  opacity->AddPoint(1500.0, 0.25);
  opacity->AddPoint(2505.0, 0.6);
  p->SetColor(hot);
  p->SetScalarOpacity(opacity);
  p->SetInterpolationTypeToLinear();
  p->SetScalarOpacityUnitDistance(2.0);
}

struct Scene
{
  vtkNew<vtkMedVisRaycastMapper> Mapper;
  vtkNew<vtkVolumeProperty> Property;
  medvistest::VolumeScene View{ Mapper, Property, 200, 200 };
  vtkNew<medvistest::ErrorObserver> Observer;
  Scene(vtkImageData* base)
  {
    this->Mapper->SetInputData(base);
    this->Mapper->AutoAdjustSampleDistancesOff();
    this->Mapper->SetSampleDistance(0.5);
    this->Observer->Watch(this->Mapper);
    this->View.Window->SetOffScreenRendering(1);
    vtkCamera* camera = this->View.Renderer->GetActiveCamera();
    // From the patient's front left, above (LPS: -y anterior, +x left, +z head).
    camera->SetFocalPoint(0, 0, 0);
    camera->SetPosition(0.5, -1.0, 0.6);
    camera->SetViewUp(0, 0, 1);
  }
  // Frames input 0's box (the same view whatever the overlays).
  void Frame(vtkImageData* base)
  {
    double b[6];
    base->GetBounds(b);
    this->View.Renderer->ResetCamera(b);
    this->View.Renderer->GetActiveCamera()->Zoom(1.3);
    this->View.Renderer->ResetCameraClippingRange(b);
  }
  vtkSmartPointer<vtkImageData> Render()
  {
    this->View.Window->Render();
    return medvistest::Capture(this->View.Window);
  }
};

struct Score
{
  bool Compared = false;
  double RMSE = 0.0, Max = 0.0, Above4 = 0.0;
  long long Footprint = 0;
};

Score Compare(vtkImageData* test, vtkImageData* reference)
{
  vtkNew<vtkMedVisImageMetrics> metrics;
  Score s;
  s.Compared = metrics->Compare(test, reference) != 0;
  s.RMSE = 255.0 * metrics->GetRMSE();
  s.Max = 255.0 * metrics->GetMaximumError();
  s.Above4 = metrics->GetFractionAbove4();
  s.Footprint = metrics->GetNumberOfFootprintPixels();
  return s;
}
}

int TestMedVisDICOMFusionMR(int argc, char* argv[])
{
  std::string data;
  for (int i = 1; i + 1 < argc; ++i)
  {
    if (std::string(argv[i]) == "-D")
    {
      data = argv[i + 1];
    }
  }
  const std::string folder = data + "/mr-brain-t1post-btp";
  if (data.empty() || !std::filesystem::is_directory(folder))
  {
    std::cerr << "SKIPPED: the real DICOM data was not found at '" << folder
              << "' (MEDVIS_DATA_DIR, passed with -D): reported as skipped, not passed.\n";
    return 125;
  }
  vtkNew<vtkMedVisDICOMSeriesReader> reader;
  reader->SetDirectoryName(folder.c_str());
  reader->Update();
  vtkImageData* base = reader->GetOutput();
  if (base->GetNumberOfPoints() != 260 * 320 * 24)
  {
    std::cerr << "ERROR: the MR series was not read\n";
    return EXIT_FAILURE;
  }

  // The motion A and the moved copy (see the file doc).
  double centre[3];
  base->GetCenter(centre);
  vtkNew<vtkTransform> t;
  t->PostMultiply();
  t->Translate(-centre[0], -centre[1], -centre[2]);
  t->RotateWXYZ(8.0, 0.3, -0.5, 0.8);
  t->Translate(centre[0] + 7.0, centre[1] - 5.0, centre[2] + 4.0);
  vtkNew<vtkMatrix4x4> motion;
  motion->DeepCopy(t->GetMatrix());
  const double spacing[3] = { 0.9, 1.1, 2.2 };
  vtkSmartPointer<vtkImageData> copy = MovedCopy(base, motion, spacing);
  int copyDims[3];
  copy->GetDimensions(copyDims);
  std::printf("base %dx%dx%d (oblique), copy %dx%dx%d at %.1f x %.1f x %.1f mm\n", 260, 320, 24,
    copyDims[0], copyDims[1], copyDims[2], spacing[0], spacing[1], spacing[2]);
  vtkNew<vtkMatrix4x4> registration; // copy data -> base data: A^-1
  vtkMatrix4x4::Invert(motion, registration);
  vtkNew<vtkMatrix4x4> wrong; // 5 mm off along x
  wrong->DeepCopy(registration);
  wrong->SetElement(0, 3, wrong->GetElement(0, 3) + 5.0);

  // 1. Geometry: the copy alone, placed by its matrix, against the base alone. Both are cut
  // 4 mm inside the base's box faces (world clip planes, one per face): at the faces the base
  // ends with the values of its outer voxels, while the copy's linear resampling fades them to
  // its background over one of its voxels, which is not a registration error.
  vtkSmartPointer<vtkImageData> baseAlone, registered, shifted;
  {
    Scene s(base);
    InsetBox(base, 4.0, s.Mapper);
    GreyProperty(s.Property, 1.0);
    s.Frame(base);
    baseAlone = s.Render();
    CHECK(s.Mapper->GetLastRenderDrew() && s.Observer->Errors == 0);
    vtkNew<vtkVolumeProperty> same;
    GreyProperty(same, 1.0);
    GreyProperty(s.Property, 0.0); // input 0 transparent: the picture is the copy's
    s.Mapper->SetOverlayInputData(1, copy);
    s.Mapper->SetOverlayProperty(1, same);
    s.Mapper->SetOverlayMatrix(1, registration);
    registered = s.Render();
    CHECK(s.Mapper->GetLastRenderDrew() && s.Observer->Errors == 0);
    s.Mapper->SetOverlayMatrix(1, wrong);
    shifted = s.Render();
    CHECK(s.Mapper->GetLastRenderDrew() && s.Observer->Errors == 0);
  }
  const Score good = Compare(registered, baseAlone);
  const Score bad = Compare(shifted, baseAlone);
  std::printf("geometry: the registered copy against the base: RMSE %.2f/255 (bound 2.5), "
              "%.1f%% of pixels off by more than 4/255 (bound 3%%), footprint %lld\n",
    good.RMSE, 100.0 * good.Above4, good.Footprint);
  std::printf("          the copy 5 mm off: RMSE %.2f/255 (%.1fx the registered; at least 5x), "
              "%.1f%% off by more than 4/255\n",
    bad.RMSE, bad.RMSE / std::max(good.RMSE, 1e-9), 100.0 * bad.Above4);
  MEDVIS_CHECK_MSG(
    good.Compared && good.Footprint > 5000 && good.RMSE <= 2.5 && good.Above4 <= 0.03,
    "the registered copy does not land on the base");
  MEDVIS_CHECK_MSG(bad.Compared && bad.RMSE >= 5.0 * good.RMSE,
    "a 5 mm registration error does not show: the geometric check cannot fail");

  // 2. The fused scene: windowing and a clip plane, against the reference and the baseline.
  Scene s(base);
  GreyProperty(s.Property, 1.0);
  vtkNew<vtkVolumeProperty> hot;
  HotProperty(hot);
  s.Mapper->SetOverlayInputData(1, copy);
  s.Mapper->SetOverlayProperty(1, hot);
  s.Mapper->SetOverlayMatrix(1, registration);
  s.Mapper->SetOverlayWindow(1, 300.0, 2200.0); // stretches the hot functions over 300..2200
  vtkNew<vtkPlane> plane; // keeps the posterior half (LPS +y): the view looks onto the cut
  plane->SetOrigin(centre);
  plane->SetNormal(0.0, 1.0, 0.0);
  s.Mapper->AddClippingPlane(plane);
  s.Frame(base);
  vtkSmartPointer<vtkImageData> before = s.Render();
  const vtkIdType uploads = s.Mapper->GetVolumeUploadCount();
  s.Mapper->SetOverlayWindow(1, 100.0, 2000.0); // the window the scene shows: no upload
  vtkSmartPointer<vtkImageData> fused = s.Render();
  CHECK(s.Mapper->GetLastRenderDrew() && s.Observer->Errors == 0);
  const double changed = medvistest::MaxDifference(before, fused);
  std::printf("overlay window 300..2200 -> 100..2000: %lld volume uploads more (must be 0), the "
              "picture changed by up to %.1f/255 (at least 8)\n",
    static_cast<long long>(s.Mapper->GetVolumeUploadCount() - uploads), 255.0 * changed);
  CHECK(s.Mapper->GetVolumeUploadCount() == uploads);
  CHECK(changed >= 8.0 / 255.0);

  // The baseline first (the window still holds the fused frame), the reference in any case.
  const int image = medvistest::CompareWithBaseline(argc, argv, s.View.Window, 0.05);
  vtkNew<vtkMedVisReferenceRaycaster> reference;
  reference->SetRenderer(s.View.Renderer);
  reference->SetVolume(s.View.Volume);
  reference->SetStepsPerVoxel(4);
  reference->SetSize(200, 200);
  const bool referenced = reference->Render();
  const Score ref = referenced ? Compare(fused, reference->GetOutput()) : Score();
  std::printf("fused against the reference (%.1f s): RMSE %.2f/255 (bound 1.5), max %.1f/255 "
              "(bound 12), footprint %lld\n",
    reference->GetRenderTime(), ref.RMSE, ref.Max, ref.Footprint);
  MEDVIS_CHECK_MSG(ref.Compared && ref.Footprint > 5000 && ref.RMSE <= 1.5 && ref.Max <= 12.0,
    "MR + MR against the reference");
  if (image != EXIT_SUCCESS)
  {
    return EXIT_FAILURE;
  }
  return medvistest::Failures() == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}

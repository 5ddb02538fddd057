// Multi-component data (issue 15 item 1): 2-, 3- and 4-component volumes, IndependentComponents
// on (composite, MIP, MinIP, average, additive) and off (2: colour + opacity, 4: RGBA), 8-bit,
// 16-bit and float, each picture held to vtkMedVisReferenceRaycaster with the stress suite's
// bounds (mapper step 1/4 voxel, RMSE <= 1.5/255, largest error <= 12/255, no garbage pixel);
// axis-parallel rays; per-component windows that cost no upload and no shader build; component
// weights; a 4-component RGBA volume; dependent components in MIP, MinIP, average and additive;
// isosurfaces of independent components; bad input (5 components, 3 dependent components,
// dependent isosurfaces).
//
// The test volume (MakeComponents): analytic fields on [-1, 1]^3 packed as components, in the
// scalar type's range: 0 a soft ball, 1 a ramp along x, 2 a spherical shell, 3 a ramp along z.
//
// Groups (-group NAME, one ctest entry each): independent, dependent, surfaces, isosurface, slice,
// windows, skipping (empty-space skipping on = off, with leaps), bad, tf2d (2D transfer functions
// of 2-4 independent and of dependent components); -scene NAME renders one
// baseline scene (rgba, independent) and compares it with -V.
#include "MedVisTestHelpers.h"

#include "Private/vtkMedVisComponents.h"
#include "Private/vtkMedVisOpenGL.h"
#include "vtkCamera.h"
#include "vtkContourValues.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkMedVisImageMetrics.h"
#include "vtkMedVisRaycastMapper.h"
#include "vtkMedVisReferenceRaycaster.h"
#include "vtkPlane.h"
#include "vtkPlaneCollection.h"
#include "vtkPointData.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

namespace
{
int& failures = medvistest::Failures();
const int N = 20;    // voxels per axis
const int Size = 48; // pixels per side

// Data value of v = 0 and v = 1 for a scalar type.
void TypeRange(int type, double& lo, double& hi)
{
  switch (type)
  {
    case VTK_UNSIGNED_CHAR:
      lo = 0.0;
      hi = 255.0;
      return;
    case VTK_SHORT:
      lo = -1000.0;
      hi = 3000.0;
      return;
    default:
      lo = -20.0;
      hi = 80.0;
  }
}

double Field(int component, double x, double y, double z)
{
  const double r = std::sqrt(x * x + y * y + z * z);
  switch (component)
  {
    case 0:
      return std::min(1.0, std::max(0.0, 1.0 - r / 0.95));
    case 1:
      return 0.5 + 0.5 * x;
    case 2:
      return std::exp(-std::pow((r - 0.6) / 0.2, 2.0));
    default:
      return 0.5 + 0.45 * z;
  }
}

vtkSmartPointer<vtkImageData> MakeComponents(int type, int count)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(N, N, N);
  image->SetSpacing(1.0, 1.0, 1.0);
  image->SetOrigin(0.0, 0.0, 0.0);
  vtkSmartPointer<vtkDataArray> values =
    vtkSmartPointer<vtkDataArray>::Take(vtkDataArray::CreateDataArray(type));
  values->SetNumberOfComponents(count);
  values->SetNumberOfTuples(static_cast<vtkIdType>(N) * N * N);
  values->SetName("components");
  double lo, hi;
  TypeRange(type, lo, hi);
  for (int k = 0; k < N; ++k)
    for (int j = 0; j < N; ++j)
      for (int i = 0; i < N; ++i)
      {
        const double x = 2.0 * i / (N - 1) - 1.0, y = 2.0 * j / (N - 1) - 1.0,
                     z = 2.0 * k / (N - 1) - 1.0;
        for (int c = 0; c < count; ++c)
        {
          double v = lo + (hi - lo) * Field(c, x, y, z);
          if (type != VTK_FLOAT)
          {
            v = std::round(v);
          }
          values->SetComponent((static_cast<vtkIdType>(k) * N + j) * N + i, c, v);
        }
      }
  image->GetPointData()->SetScalars(values);
  return image;
}

// Independent components: component c red, green, grey (a gray function), yellow over the type's
// range, opacity ramping up from 30% of it.
void MakeIndependentProperty(vtkVolumeProperty* property, int type, int count, double alpha)
{
  double lo, hi;
  TypeRange(type, lo, hi);
  const double colours[4][3] = { { 1, 0.1, 0.1 }, { 0.1, 1, 0.2 }, { 1, 1, 1 }, { 1, 0.9, 0.1 } };
  property->SetIndependentComponents(1);
  for (int c = 0; c < count; ++c)
  {
    if (c == 2)
    {
      vtkNew<vtkPiecewiseFunction> gray;
      gray->AddPoint(lo, 0.2);
      gray->AddPoint(hi, 1.0);
      property->SetColor(c, gray);
    }
    else
    {
      vtkNew<vtkColorTransferFunction> color;
      color->AddRGBPoint(lo, 0.3 * colours[c][0], 0.3 * colours[c][1], 0.3 * colours[c][2]);
      color->AddRGBPoint(hi, colours[c][0], colours[c][1], colours[c][2]);
      property->SetColor(c, color);
    }
    vtkNew<vtkPiecewiseFunction> opacity;
    opacity->AddPoint(lo, 0.0);
    opacity->AddPoint(lo + 0.3 * (hi - lo), 0.0);
    opacity->AddPoint(hi, alpha);
    property->SetScalarOpacity(c, opacity);
  }
  property->SetInterpolationTypeToLinear();
}

// Dependent components: the component-0 functions (a colour ramp, an opacity ramp).
void MakeDependentProperty(vtkVolumeProperty* property, int type, double alpha)
{
  double lo, hi;
  TypeRange(type, lo, hi);
  property->SetIndependentComponents(0);
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(lo, 0.1, 0.2, 0.9);
  color->AddRGBPoint(0.5 * (lo + hi), 0.2, 0.9, 0.3);
  color->AddRGBPoint(hi, 1.0, 0.3, 0.1);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(lo, 0.0);
  opacity->AddPoint(lo + 0.2 * (hi - lo), 0.0);
  opacity->AddPoint(hi, alpha);
  property->SetColor(color);
  property->SetScalarOpacity(opacity);
  property->SetInterpolationTypeToLinear();
}

void Oblique(vtkRenderer* renderer)
{
  vtkCamera* camera = renderer->GetActiveCamera();
  const double c = 0.5 * (N - 1);
  camera->SetFocalPoint(c, c, c);
  camera->SetPosition(c + 40.0, c - 25.0, c + 50.0);
  camera->SetViewUp(0.0, 0.0, 1.0);
  camera->ParallelProjectionOff();
  camera->SetViewAngle(30.0);
  renderer->ResetCameraClippingRange();
}

// Rays exactly along -z through the voxel grid (the stress suite's axis-parallel case).
void AxisParallel(vtkRenderer* renderer)
{
  vtkCamera* camera = renderer->GetActiveCamera();
  const double c = 0.5 * (N - 1);
  camera->SetFocalPoint(c, c, c);
  camera->SetPosition(c, c, c + 100.0);
  camera->SetViewUp(0.0, 1.0, 0.0);
  camera->ParallelProjectionOn();
  camera->SetParallelScale(0.5 * N);
  renderer->ResetCameraClippingRange();
}

// The mapper's picture against the reference's, with the stress suite's bounds.
void CheckAgainstReference(vtkRenderWindow* window, vtkRenderer* renderer, vtkVolume* volume,
  vtkMedVisRaycastMapper* mapper, const std::string& what, bool depth = false)
{
  window->Render();
  MEDVIS_CHECK_MSG(mapper->GetLastRenderDrew(), what << ": the mapper drew nothing");
  MEDVIS_CHECK_MSG(glGetError() == GL_NO_ERROR, what << ": GL error");
  vtkSmartPointer<vtkImageData> shot = medvistest::Capture(window);
  vtkNew<vtkMedVisReferenceRaycaster> reference;
  reference->SetRenderer(renderer);
  reference->SetVolume(volume);
  reference->SetStepsPerVoxel(16);
  const bool referenced = reference->Render();
  MEDVIS_CHECK_MSG(referenced, what << ": the reference did not render");
  if (!referenced)
  {
    return;
  }
  vtkNew<vtkMedVisImageMetrics> metrics;
  const bool compared = metrics->Compare(shot, reference->GetOutput()) != 0;
  MEDVIS_CHECK_MSG(compared, what << ": no comparison");
  const double rmse = 255.0 * metrics->GetRMSE(), worst = 255.0 * metrics->GetMaximumError();
  const vtkIdType garbage =
    metrics->GetNumberOfGarbagePixels() + metrics->GetNumberOfReferenceGarbagePixels();
  std::printf("%-58s rmse %5.2f max %5.1f footprint %5lld garbage %lld\n", what.c_str(), rmse,
    worst, static_cast<long long>(metrics->GetNumberOfFootprintPixels()),
    static_cast<long long>(garbage));
  // The scene has something to compare: a footprint of a good part of the picture.
  MEDVIS_CHECK_MSG(metrics->GetNumberOfFootprintPixels() > Size * Size / 10, what << ": footprint");
  MEDVIS_CHECK_MSG(compared && rmse <= 1.5 && worst <= 12.0 && garbage == 0,
    what << ": " << metrics->GetSummary());
  if (depth)
  {
    // Isosurfaces write the depth of the first visible crossing: the window's depth buffer
    // against the reference's, where both hit; pixels only one of them hits are silhouette
    // pixels, a few.
    std::vector<float> z(static_cast<size_t>(Size) * Size);
    glFinish();
    window->GetZbufferData(0, 0, Size - 1, Size - 1, z.data());
    vtkDataArray* zr = reference->GetDepth()->GetPointData()->GetScalars();
    int both = 0, one = 0;
    double worstZ = 0.0;
    for (int i = 0; i < Size * Size; ++i)
    {
      const bool hitOurs = z[i] < 1.f, hitReference = zr->GetComponent(i, 0) < 1.0;
      if (hitOurs && hitReference)
      {
        ++both;
        worstZ = std::max(worstZ, std::abs(z[i] - zr->GetComponent(i, 0)));
      }
      else if (hitOurs != hitReference)
      {
        ++one;
      }
    }
    std::printf("%-58s depth: %d pixels hit, %d by one only, largest difference %.2e\n",
      what.c_str(), both, one, worstZ);
    MEDVIS_CHECK_MSG(both > Size * Size / 10 && one <= both / 20 && worstZ <= 2e-3,
      what << ": depth: " << both << " hit, " << one << " by one only, largest difference "
           << worstZ);
  }
}

const int Blends[] = { vtkVolumeMapper::COMPOSITE_BLEND, vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND,
  vtkVolumeMapper::MINIMUM_INTENSITY_BLEND, vtkVolumeMapper::AVERAGE_INTENSITY_BLEND,
  vtkVolumeMapper::ADDITIVE_BLEND };
const char* BlendNames[] = { "composite", "MIP", "MinIP", "average", "additive" };
const int Types[] = { VTK_UNSIGNED_CHAR, VTK_SHORT, VTK_FLOAT };
const char* TypeNames[] = { "uint8", "int16", "float" };

struct Scene
{
  vtkNew<vtkRenderWindow> Window;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkVolume> Volume;
  vtkNew<vtkMedVisRaycastMapper> Mapper;
  vtkNew<vtkVolumeProperty> Property;
  vtkNew<medvistest::ErrorObserver> Observer;

  Scene()
  {
    medvistest::SetUpWindow(this->Window, Size, Size);
    this->Renderer->SetBackground(0.0, 0.0, 0.0);
    this->Window->AddRenderer(this->Renderer);
    this->Volume->SetMapper(this->Mapper);
    this->Volume->SetProperty(this->Property);
    this->Renderer->AddVolume(this->Volume);
    this->Observer->Watch(this->Mapper);
    this->Mapper->AutoAdjustSampleDistancesOff();
    this->Mapper->SetSampleDistance(0.25);
    this->Mapper->SetAverageIPScalarRange(-1e9, 1e9);
  }
};

void Independent()
{
  Scene s;
  for (int count = 2; count <= 4; ++count)
  {
    for (int ti = 0; ti < 3; ++ti)
    {
      vtkSmartPointer<vtkImageData> image = MakeComponents(Types[ti], count);
      s.Mapper->SetInputData(image);
      MakeIndependentProperty(s.Property, Types[ti], count, 0.3);
      for (int b = 0; b < 5; ++b)
      {
        s.Mapper->SetBlendMode(Blends[b]);
        Oblique(s.Renderer);
        CheckAgainstReference(s.Window, s.Renderer, s.Volume, s.Mapper,
          std::to_string(count) + " independent, " + TypeNames[ti] + ", " + BlendNames[b]);
      }
      // Native precision per component: the texture holds exactly the voxel bytes.
      const vtkIdType voxelBytes = static_cast<vtkIdType>(N) * N * N * count *
        image->GetPointData()->GetScalars()->GetDataTypeSize();
      MEDVIS_CHECK_MSG(s.Mapper->GetVolumeTextureBytes() == voxelBytes,
        "texture bytes " << s.Mapper->GetVolumeTextureBytes() << " vs voxel bytes " << voxelBytes);
    }
  }
  // Axis-parallel rays through the grid (4 components, float), composite and MIP.
  s.Mapper->SetInputData(MakeComponents(VTK_FLOAT, 4));
  MakeIndependentProperty(s.Property, VTK_FLOAT, 4, 0.3);
  for (int b = 0; b < 2; ++b)
  {
    s.Mapper->SetBlendMode(Blends[b]);
    AxisParallel(s.Renderer);
    CheckAgainstReference(s.Window, s.Renderer, s.Volume, s.Mapper,
      std::string("4 independent, float, axis-parallel rays, ") + BlendNames[b]);
  }
  // Cropping (the mapper's segments, every mode alike): a cross and a sub-volume.
  s.Mapper->SetInputData(MakeComponents(VTK_SHORT, 2));
  MakeIndependentProperty(s.Property, VTK_SHORT, 2, 0.3);
  s.Mapper->SetCropping(1);
  s.Mapper->SetCroppingRegionPlanes(2.5, 16.0, 3.0, 17.5, 1.0, 15.0);
  for (int preset = 0; preset < 2; ++preset)
  {
    if (preset == 0)
    {
      s.Mapper->SetCroppingRegionFlagsToCross();
    }
    else
    {
      s.Mapper->SetCroppingRegionFlagsToSubVolume();
    }
    for (int b = 0; b < 5; ++b)
    {
      s.Mapper->SetBlendMode(Blends[b]);
      Oblique(s.Renderer);
      CheckAgainstReference(s.Window, s.Renderer, s.Volume, s.Mapper,
        std::string("2 independent, int16, cropped (") + (preset == 0 ? "cross" : "sub-volume") +
          "), " + BlendNames[b]);
    }
  }
  s.Mapper->SetCropping(0);

  // Component weights (VTK's): 0.25 and 0 change the picture, and still match the reference.
  s.Mapper->SetInputData(MakeComponents(VTK_UNSIGNED_CHAR, 3));
  MakeIndependentProperty(s.Property, VTK_UNSIGNED_CHAR, 3, 0.3);
  s.Mapper->SetBlendMode(vtkVolumeMapper::COMPOSITE_BLEND);
  Oblique(s.Renderer);
  s.Window->Render();
  vtkSmartPointer<vtkImageData> full = medvistest::Capture(s.Window);
  for (int b = 0; b < 5; b += 1)
  {
    s.Mapper->SetBlendMode(Blends[b]);
    s.Property->SetComponentWeight(0, 0.25);
    s.Property->SetComponentWeight(2, 0.0);
    CheckAgainstReference(s.Window, s.Renderer, s.Volume, s.Mapper,
      std::string("3 independent, uint8, weights 0.25 1 0, ") + BlendNames[b]);
    s.Property->SetComponentWeight(0, 1.0);
    s.Property->SetComponentWeight(2, 1.0);
  }
  s.Mapper->SetBlendMode(vtkVolumeMapper::COMPOSITE_BLEND);
  s.Property->SetComponentWeight(2, 0.0);
  s.Window->Render();
  vtkSmartPointer<vtkImageData> weighted = medvistest::Capture(s.Window);
  MEDVIS_CHECK_MSG(medvistest::MaxDifference(full, weighted) > 0.1,
    "a weight of 0 must remove the component: max difference "
      << medvistest::MaxDifference(full, weighted));
  MEDVIS_CHECK_MSG(s.Observer->Errors == 0, "errors: " << s.Observer->LastError);
}

void Dependent()
{
  Scene s;
  for (int count : { 2, 4 })
  {
    for (int ti = 0; ti < 3; ++ti)
    {
      s.Mapper->SetInputData(MakeComponents(Types[ti], count));
      MakeDependentProperty(s.Property, Types[ti], 0.4);
      s.Mapper->SetBlendMode(vtkVolumeMapper::COMPOSITE_BLEND);
      if (count == 4)
      {
        // RGB direct over each component's window: the type's range for integers, [lo, hi]
        // of the test's encoding for float.
        double lo, hi;
        TypeRange(Types[ti], lo, hi);
        for (int c = 0; c < 3; ++c)
        {
          if (Types[ti] == VTK_FLOAT)
          {
            s.Mapper->SetWindow(c, lo, hi);
          }
          else
          {
            s.Mapper->ResetWindow(c);
          }
        }
      }
      else
      {
        for (int c = 0; c < 4; ++c)
        {
          s.Mapper->ResetWindow(c);
        }
      }
      Oblique(s.Renderer);
      CheckAgainstReference(s.Window, s.Renderer, s.Volume, s.Mapper,
        std::to_string(count) + " dependent, " + TypeNames[ti] + ", composite");
      AxisParallel(s.Renderer);
      CheckAgainstReference(s.Window, s.Renderer, s.Volume, s.Mapper,
        std::to_string(count) + " dependent, " + TypeNames[ti] + ", axis-parallel rays");
      // The projections (VTK 9.1's meaning, vtkMedVisComponents.h): MIP / MinIP take the sample
      // whose opacity component is extreme and show its colour; average and additive weight
      // component 0's value with the opacity component's opacity.
      for (int bi = 1; bi < 5; ++bi)
      {
        double lo, hi;
        TypeRange(Types[ti], lo, hi);
        MakeDependentProperty(s.Property, Types[ti], 0.6);
        if (Blends[bi] == vtkVolumeMapper::MINIMUM_INTENSITY_BLEND)
        {
          // Low opacity values must show: opaque at the bottom, clear at the top.
          vtkNew<vtkPiecewiseFunction> opacity;
          opacity->AddPoint(lo, 0.9);
          opacity->AddPoint(hi, 0.1);
          s.Property->SetScalarOpacity(opacity);
        }
        s.Mapper->SetBlendMode(Blends[bi]);
        const std::string what =
          std::to_string(count) + " dependent, " + TypeNames[ti] + ", " + BlendNames[bi];
        Oblique(s.Renderer);
        CheckAgainstReference(s.Window, s.Renderer, s.Volume, s.Mapper, what);
        // (2 components: the opacity component, a ramp in x, is constant along rays in z, where
        // every sample ties for the extreme and float rounding picks the colour shown.)
        if (count == 4 || bi > 2)
        {
          AxisParallel(s.Renderer);
          CheckAgainstReference(s.Window, s.Renderer, s.Volume, s.Mapper, what + ", axis-parallel");
        }
      }
    }
  }
  MEDVIS_CHECK_MSG(s.Observer->Errors == 0, "errors: " << s.Observer->LastError);
}

// Shading and gradient opacity per component (composite): independent components with their own
// Shade, material and gradient-opacity function, dependent ones with the opacity component's
// gradient; each changes the picture, and the picture matches the reference.
void Surfaces()
{
  Scene s;
  struct Case
  {
    int Count;
    bool Independent;
    int Type;
  };
  const Case cases[] = { { 3, true, VTK_SHORT }, { 2, true, VTK_UNSIGNED_CHAR },
    { 4, true, VTK_FLOAT }, { 2, false, VTK_FLOAT }, { 4, false, VTK_UNSIGNED_CHAR } };
  for (const Case& c : cases)
  {
    double lo, hi;
    TypeRange(c.Type, lo, hi);
    s.Mapper->SetInputData(MakeComponents(c.Type, c.Count));
    vtkNew<vtkVolumeProperty> property;
    s.Volume->SetProperty(property);
    if (c.Independent)
    {
      MakeIndependentProperty(property, c.Type, c.Count, 0.5);
    }
    else
    {
      MakeDependentProperty(property, c.Type, 0.5);
    }
    s.Mapper->SetBlendMode(vtkVolumeMapper::COMPOSITE_BLEND);
    Oblique(s.Renderer);
    s.Window->Render();
    vtkSmartPointer<vtkImageData> flat = medvistest::Capture(s.Window);
    const std::string what = std::to_string(c.Count) +
      (c.Independent ? " independent, " : " dependent, ") +
      TypeNames[c.Type == VTK_FLOAT ? 2 : (c.Type == VTK_SHORT ? 1 : 0)];
    for (int i = 0; i < (c.Independent ? c.Count : 1); ++i)
    {
      if (i % 2 == 0)
      {
        property->SetShade(i, 1);
        property->SetAmbient(i, 0.1 + 0.1 * i);
        property->SetDiffuse(i, 0.7 - 0.1 * i);
        property->SetSpecular(i, 0.3);
        property->SetSpecularPower(i, 12.0 + 8.0 * i);
      }
      if (i % 2 == 1 || !c.Independent)
      {
        vtkNew<vtkPiecewiseFunction> go;
        go->AddPoint(0.0, 0.1);
        go->AddPoint(0.08 * (hi - lo), 1.0);
        property->SetGradientOpacity(i, go);
      }
    }
    CheckAgainstReference(
      s.Window, s.Renderer, s.Volume, s.Mapper, what + ", shaded, gradient opacity");
    vtkSmartPointer<vtkImageData> surfaces = medvistest::Capture(s.Window);
    MEDVIS_CHECK_MSG(medvistest::MaxDifference(flat, surfaces) > 0.05,
      what << ": shading and gradient opacity changed nothing ("
           << medvistest::MaxDifference(flat, surfaces) << ")");
    AxisParallel(s.Renderer);
    CheckAgainstReference(
      s.Window, s.Renderer, s.Volume, s.Mapper, what + ", shaded, gradient opacity, axis-parallel");
    // Cut faces: a clip plane through the data, its face shaded with the plane's normal for
    // every shaded component (SetCutFaceShading); the picture changes and matches the reference.
    Oblique(s.Renderer);
    vtkNew<vtkPlane> cut;
    const double centre = 0.5 * (N - 1);
    cut->SetOrigin(centre + 1.5, centre, centre);
    cut->SetNormal(-0.8, 0.3, -0.5);
    vtkNew<vtkPlaneCollection> planes;
    planes->AddItem(cut);
    s.Mapper->SetClippingPlanes(planes);
    s.Mapper->SetCutFaceShading(0);
    s.Window->Render();
    vtkSmartPointer<vtkImageData> gradientShaded = medvistest::Capture(s.Window);
    s.Mapper->SetCutFaceShading(1);
    s.Mapper->SetCutFaceThickness(1.5);
    // (Steps of 1/8 voxel, as the one-component cut-face test: the band's end is sharp, and
    // falls within a step of where the reference's fine steps put it.)
    s.Mapper->SetSampleDistance(0.125);
    CheckAgainstReference(s.Window, s.Renderer, s.Volume, s.Mapper, what + ", cut face shaded");
    s.Mapper->SetSampleDistance(0.25);
    MEDVIS_CHECK_MSG(
      medvistest::MaxDifference(gradientShaded, medvistest::Capture(s.Window)) > 0.02,
      what << ": cut-face shading changed nothing ("
           << medvistest::MaxDifference(gradientShaded, medvistest::Capture(s.Window)) << ")");
    s.Mapper->SetCutFaceShading(0);
    s.Mapper->RemoveAllClippingPlanes();
  }
  MEDVIS_CHECK_MSG(s.Observer->Errors == 0, "errors: " << s.Observer->LastError);
}

// Isosurface blending of independent components (VTK 9.1's rule: the surface of the component of
// largest ComponentWeight, the first of equal ones, at the property's iso values in that
// component's data units), coloured by its own functions, shaded with its own material and
// gradient, its gradient opacity: against the reference (that component's one-component
// isosurface), depth included; another weight picks another surface; dependent components are
// refused with an error.
void IsoSurfaces()
{
  Scene s;
  struct Case
  {
    int Count;
    int Type;
    double Weights[4];
    int Expect; // the component whose surface is drawn
    bool Shade;
    bool GradientOpacity;
  };
  const Case cases[] = { { 2, VTK_SHORT, { 1.0, 0.5, 0, 0 }, 0, true, false },
    { 2, VTK_FLOAT, { 0.5, 1.0, 0, 0 }, 1, false, true },
    { 3, VTK_SHORT, { 0.5, 0.5, 0.5, 0 }, 0, true, true },
    { 4, VTK_SHORT, { 0.3, 0.5, 1.0, 1.0 }, 2, true, false },
    { 4, VTK_FLOAT, { 0.2, 0.2, 0.2, 0.9 }, 3, true, true } };
  for (const Case& c : cases)
  {
    double lo, hi;
    TypeRange(c.Type, lo, hi);
    s.Mapper->SetInputData(MakeComponents(c.Type, c.Count));
    vtkNew<vtkVolumeProperty> property;
    s.Volume->SetProperty(property);
    MakeIndependentProperty(property, c.Type, c.Count, 0.8);
    for (int i = 0; i < c.Count; ++i)
    {
      // Every surface visible: opacity 0.4 at lo to 1 at hi (no kink at an iso value).
      vtkNew<vtkPiecewiseFunction> opacity;
      opacity->AddPoint(lo, 0.4);
      opacity->AddPoint(hi, 1.0);
      property->SetScalarOpacity(i, opacity);
      property->SetComponentWeight(i, c.Weights[i]);
      property->SetShade(i, c.Shade ? 1 : 0);
      property->SetAmbient(i, 0.15 + 0.05 * i);
      property->SetDiffuse(i, 0.7);
      property->SetSpecular(i, 0.1 + 0.1 * i);
      property->SetSpecularPower(i, 10.0 + 6.0 * i);
      if (c.GradientOpacity)
      {
        vtkNew<vtkPiecewiseFunction> go;
        go->AddPoint(0.0, 0.2);
        go->AddPoint(0.1 * (hi - lo), 1.0);
        property->SetGradientOpacity(i, go);
      }
    }
    // Two surfaces (the outer one translucent where the opacity function is below 1).
    property->GetIsoSurfaceValues()->SetValue(0, lo + 0.15 * (hi - lo));
    property->GetIsoSurfaceValues()->SetValue(1, lo + 0.55 * (hi - lo));
    s.Mapper->SetBlendMode(vtkVolumeMapper::ISOSURFACE_BLEND);
    const std::string what = std::to_string(c.Count) + " independent, " +
      TypeNames[c.Type == VTK_FLOAT ? 2 : (c.Type == VTK_SHORT ? 1 : 0)] +
      ", isosurface of component " + std::to_string(c.Expect);
    MEDVIS_CHECK_MSG(medvis::IsoSurfaceComponent(property, c.Count) == c.Expect,
      what << ": chose component " << medvis::IsoSurfaceComponent(property, c.Count));
    Oblique(s.Renderer);
    CheckAgainstReference(s.Window, s.Renderer, s.Volume, s.Mapper, what, true);
    vtkSmartPointer<vtkImageData> chosen = medvistest::Capture(s.Window);
    if (c.Expect != 1) // (rays along z are parallel to the planes of component 1, a ramp in x)
    {
      AxisParallel(s.Renderer);
      CheckAgainstReference(
        s.Window, s.Renderer, s.Volume, s.Mapper, what + ", axis-parallel", true);
    }
    // Another component's weight raised above (weights are clamped to [0, 1]): its surface.
    const int other = c.Expect == 0 ? 1 : 0;
    property->SetComponentWeight(other, 1.0);
    property->SetComponentWeight(c.Expect, 0.1);
    Oblique(s.Renderer);
    CheckAgainstReference(s.Window, s.Renderer, s.Volume, s.Mapper,
      what + ", weight moved to component " + std::to_string(other), true);
    vtkSmartPointer<vtkImageData> moved = medvistest::Capture(s.Window);
    MEDVIS_CHECK_MSG(medvistest::MaxDifference(chosen, moved) > 0.2,
      what << ": another component's weight changed nothing ("
           << medvistest::MaxDifference(chosen, moved) << ")");
  }
  MEDVIS_CHECK_MSG(s.Observer->Errors == 0, "errors: " << s.Observer->LastError);

  // Dependent components: refused, once, nothing drawn; the reference refuses too.
  s.Observer->Reset();
  s.Mapper->SetInputData(MakeComponents(VTK_UNSIGNED_CHAR, 2));
  vtkNew<vtkVolumeProperty> dependent;
  MakeDependentProperty(dependent, VTK_UNSIGNED_CHAR, 0.8);
  dependent->GetIsoSurfaceValues()->SetValue(0, 100.0);
  s.Volume->SetProperty(dependent);
  s.Window->Render();
  s.Window->Render();
  MEDVIS_CHECK_MSG(!s.Mapper->GetLastRenderDrew(), "dependent isosurface: drew");
  MEDVIS_CHECK_MSG(s.Observer->Errors == 1 &&
      s.Observer->LastError.find("isosurfaces of dependent components") != std::string::npos,
    "dependent isosurface: " << s.Observer->Errors << " errors, last: " << s.Observer->LastError);
  vtkNew<vtkMedVisReferenceRaycaster> reference;
  vtkNew<medvistest::ErrorObserver> referenceObserver;
  referenceObserver->Watch(reference);
  reference->SetRenderer(s.Renderer);
  reference->SetVolume(s.Volume);
  MEDVIS_CHECK_MSG(!reference->Render() && referenceObserver->Errors == 1,
    "dependent isosurface: the reference must refuse it too");
}

// Slice blending with several components (-group slice): the plane's one sample per ray,
// combined as the projections combine their extremes (independent: sum w_i a_i c_i over
// sum w_i a_i; dependent: its colour at the opacity component's opacity), oblique planes, against
// the reference; a plane outside the box shows nothing. DRR, and 2D transfer functions with a
// component's table missing, are refused with an error (nothing drawn).
void Slices()
{
  Scene s;
  struct Case
  {
    int Count;
    bool Independent;
    int Type;
  };
  const Case cases[] = { { 2, true, VTK_UNSIGNED_CHAR }, { 3, true, VTK_SHORT },
    { 4, true, VTK_FLOAT }, { 2, false, VTK_SHORT }, { 4, false, VTK_UNSIGNED_CHAR },
    { 4, false, VTK_FLOAT } };
  const double c = 0.5 * (N - 1);
  for (const Case& k : cases)
  {
    double lo, hi;
    TypeRange(k.Type, lo, hi);
    s.Mapper->SetInputData(MakeComponents(k.Type, k.Count));
    vtkNew<vtkVolumeProperty> property;
    s.Volume->SetProperty(property);
    for (int i = 0; i < 4; ++i)
    {
      s.Mapper->ResetWindow(i);
    }
    if (k.Independent)
    {
      MakeIndependentProperty(property, k.Type, k.Count, 0.8);
      property->SetComponentWeight(0, 0.7);
    }
    else
    {
      MakeDependentProperty(property, k.Type, 0.9);
      if (k.Count == 4 && k.Type == VTK_FLOAT)
      {
        for (int i = 0; i < 3; ++i)
        {
          s.Mapper->SetWindow(i, lo, hi);
        }
      }
    }
    vtkNew<vtkPlane> plane;
    plane->SetOrigin(c + 1.3, c - 0.7, c + 0.4);
    plane->SetNormal(0.4, -0.3, 1.0);
    property->SetSliceFunction(plane);
    s.Mapper->SetBlendMode(vtkVolumeMapper::SLICE_BLEND);
    const std::string what = std::to_string(k.Count) +
      (k.Independent ? " independent, " : " dependent, ") +
      TypeNames[k.Type == VTK_FLOAT ? 2 : (k.Type == VTK_SHORT ? 1 : 0)] + ", slice";
    Oblique(s.Renderer);
    CheckAgainstReference(s.Window, s.Renderer, s.Volume, s.Mapper, what);
    AxisParallel(s.Renderer);
    CheckAgainstReference(s.Window, s.Renderer, s.Volume, s.Mapper, what + ", axis-parallel");
    // Outside the box: nothing.
    plane->SetOrigin(c, c, c + 3.0 * N);
    s.Window->Render();
    vtkSmartPointer<vtkImageData> shot = medvistest::Capture(s.Window);
    double lit = 0.0;
    for (int y = 0; y < Size; ++y)
      for (int x = 0; x < Size; ++x)
        lit = std::max(lit,
          medvistest::Pixel(shot, x, y, 0) + medvistest::Pixel(shot, x, y, 1) +
            medvistest::Pixel(shot, x, y, 2));
    MEDVIS_CHECK_MSG(lit == 0.0, what << ": a plane outside the box drew " << lit);
  }
  MEDVIS_CHECK_MSG(s.Observer->Errors == 0, "errors: " << s.Observer->LastError);

  // Refused with several components: DRR (one attenuation field), 2D transfer functions with
  // component 1's table missing (-group tf2d holds the supported ones to the reference).
  for (int which = 0; which < 2; ++which)
  {
    s.Observer->Reset();
    s.Mapper->SetInputData(MakeComponents(VTK_SHORT, 2));
    vtkNew<vtkVolumeProperty> property;
    MakeIndependentProperty(property, VTK_SHORT, 2, 0.5);
    s.Volume->SetProperty(property);
    vtkNew<vtkImageData> table;
    if (which == 0)
    {
      s.Mapper->SetBlendMode(vtkMedVisRaycastMapper::DRR_BLEND);
    }
    else
    {
      table->SetDimensions(8, 8, 1);
      table->AllocateScalars(VTK_FLOAT, 4);
      property->SetTransferFunction2D(0, table);
      property->SetTransferFunctionMode(vtkVolumeProperty::TF_2D);
      s.Mapper->SetBlendMode(vtkVolumeMapper::COMPOSITE_BLEND);
    }
    const char* expect =
      which == 0 ? "DRR integrates one attenuation field" : "(TF_2D) of component 1 is missing";
    s.Window->Render();
    s.Window->Render();
    MEDVIS_CHECK_MSG(!s.Mapper->GetLastRenderDrew(), expect << ": drew");
    MEDVIS_CHECK_MSG(glGetError() == GL_NO_ERROR, expect << ": GL error");
    MEDVIS_CHECK_MSG(
      s.Observer->Errors == 1 && s.Observer->LastError.find(expect) != std::string::npos,
      expect << ": " << s.Observer->Errors << " errors, last: " << s.Observer->LastError);
  }
}

// A per-component window change costs two uniforms per component: no upload, no shader build;
// the picture changes, and matches the reference with the new window.
void Windows()
{
  Scene s;
  s.Mapper->SetInputData(MakeComponents(VTK_SHORT, 3));
  MakeIndependentProperty(s.Property, VTK_SHORT, 3, 0.3);
  for (int b = 0; b < 5; ++b)
  {
    s.Mapper->SetBlendMode(Blends[b]);
    for (int c = 0; c < 3; ++c)
    {
      s.Mapper->ResetWindow(c);
    }
    Oblique(s.Renderer);
    s.Window->Render();
    s.Window->Render();
    vtkSmartPointer<vtkImageData> before = medvistest::Capture(s.Window);
    const vtkIdType uploads = s.Mapper->GetVolumeUploadCount();
    const vtkIdType tables = s.Mapper->GetTransferFunctionUploadCount();
    const vtkIdType builds = s.Mapper->GetShaderBuildCount();
    double w[2];
    s.Mapper->GetWindow(1, w);
    MEDVIS_CHECK_MSG(w[0] == -1000.0 && w[1] == 3000.0,
      "component 1's default window [" << w[0] << ", " << w[1] << "]");
    s.Mapper->SetWindow(1, -200.0, 2000.0);
    s.Mapper->SetWindow(2, 0.0, 2500.0);
    const std::string what =
      std::string("3 independent, int16, windows 1 and 2 set, ") + BlendNames[b];
    CheckAgainstReference(s.Window, s.Renderer, s.Volume, s.Mapper, what);
    vtkSmartPointer<vtkImageData> after = medvistest::Capture(s.Window);
    MEDVIS_CHECK_MSG(s.Mapper->GetVolumeUploadCount() == uploads, what << ": volume uploads");
    MEDVIS_CHECK_MSG(
      s.Mapper->GetTransferFunctionUploadCount() == tables, what << ": table uploads");
    MEDVIS_CHECK_MSG(s.Mapper->GetShaderBuildCount() == builds, what << ": shader builds");
    MEDVIS_CHECK_MSG(medvistest::MaxDifference(before, after) > 0.02,
      what << ": the window changed nothing (" << medvistest::MaxDifference(before, after) << ")");
    // Component 0's window is today's SetWindow.
    s.Mapper->SetWindow(0, -500.0, 2500.0);
    s.Mapper->GetWindow(w);
    MEDVIS_CHECK_MSG(w[0] == -500.0 && w[1] == 2500.0 && s.Mapper->GetWindowIsSet(),
      "SetWindow(0, ...) is SetWindow(...)");
    s.Mapper->ResetWindow();
  }
  // Beyond each component's window: the mapper's overrides (every component alike) and, for a
  // function with Clamping off, 0 (per component), in every mode.
  s.Mapper->SetWindow(0, 0.0, 2500.0);
  s.Mapper->SetWindow(1, 0.0, 2000.0);
  s.Mapper->SetWindow(2, -500.0, 1500.0);
  s.Mapper->SetBelowWindowOpacity(0.0);
  s.Mapper->SetAboveWindowColor(1.0, 0.0, 1.0);
  s.Mapper->SetAboveWindowOpacity(0.15);
  s.Property->GetScalarOpacity(2)->ClampingOff();
  for (int b = 0; b < 5; ++b)
  {
    s.Mapper->SetBlendMode(Blends[b]);
    s.Window->Render();
    vtkSmartPointer<vtkImageData> before = medvistest::Capture(s.Window);
    const vtkIdType builds = s.Mapper->GetShaderBuildCount();
    CheckAgainstReference(s.Window, s.Renderer, s.Volume, s.Mapper,
      std::string("3 independent, int16, overrides and an unclamped function, ") + BlendNames[b]);
    // Moving a window with overrides on is still two uniforms per component.
    s.Mapper->SetWindow(1, 200.0, 1800.0);
    CheckAgainstReference(s.Window, s.Renderer, s.Volume, s.Mapper,
      std::string("3 independent, int16, overrides, window 1 moved, ") + BlendNames[b]);
    MEDVIS_CHECK_MSG(s.Mapper->GetShaderBuildCount() == builds, "overrides: shader builds");
    MEDVIS_CHECK_MSG(medvistest::MaxDifference(before, medvistest::Capture(s.Window)) > 0.02,
      "overrides: the window changed nothing");
    s.Mapper->SetWindow(1, 0.0, 2000.0);
  }
  s.Mapper->ClearBelowWindowOpacity();
  s.Mapper->ClearAboveWindowColor();
  s.Mapper->ClearAboveWindowOpacity();
  s.Property->GetScalarOpacity(2)->ClampingOn();

  // Bad per-component windows are refused (an error each), the window kept.
  vtkNew<medvistest::ErrorObserver> observer;
  observer->Watch(s.Mapper);
  s.Mapper->SetWindow(1, 5.0, 5.0);
  s.Mapper->SetWindow(4, 0.0, 1.0);
  MEDVIS_CHECK_MSG(observer->Errors == 2, "bad windows: " << observer->Errors << " errors");
  MEDVIS_CHECK_MSG(s.Observer->Errors == 2, "errors: " << s.Observer->LastError);
}

// Empty-space skipping with several components (-group skipping): a volume of four balls, one per
// component at its own place, so that a brick is empty only where every component that adds
// opacity is transparent. Skipping on and off give the same picture (max difference 0) in every
// mode, and composite and additive leap and take fewer samples; a test of component 0 only would
// leap over the other components' balls and change the picture.
vtkSmartPointer<vtkImageData> MakeBalls(int type, int count)
{
  const int n = 40;
  const double centres[4][3] = { { -0.45, -0.45, 0.0 }, { 0.45, 0.45, 0.0 }, { -0.45, 0.45, 0.3 },
    { 0.45, -0.45, -0.3 } };
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(n, n, n);
  image->SetSpacing(0.5, 0.5, 0.5);
  image->SetOrigin(0.0, 0.0, 0.0);
  vtkSmartPointer<vtkDataArray> values =
    vtkSmartPointer<vtkDataArray>::Take(vtkDataArray::CreateDataArray(type));
  values->SetNumberOfComponents(count);
  values->SetNumberOfTuples(static_cast<vtkIdType>(n) * n * n);
  double lo, hi;
  TypeRange(type, lo, hi);
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
      {
        const double p[3] = { 2.0 * i / (n - 1) - 1.0, 2.0 * j / (n - 1) - 1.0,
          2.0 * k / (n - 1) - 1.0 };
        for (int c = 0; c < count; ++c)
        {
          const double d = std::sqrt(std::pow(p[0] - centres[c][0], 2.0) +
            std::pow(p[1] - centres[c][1], 2.0) + std::pow(p[2] - centres[c][2], 2.0));
          double v = lo + (hi - lo) * std::max(0.0, 1.0 - d / 0.45);
          values->SetComponent(
            (static_cast<vtkIdType>(k) * n + j) * n + i, c, type == VTK_FLOAT ? v : std::round(v));
        }
      }
  image->GetPointData()->SetScalars(values);
  return image;
}

struct Work
{
  vtkSmartPointer<vtkImageData> Image;
  vtkIdType Samples = 0, Leaps = 0;
};

Work RenderWork(Scene& s, bool skipping)
{
  s.Mapper->SetEmptySpaceSkipping(skipping ? 1 : 0);
  s.Window->Render();
  Work w;
  w.Image = medvistest::Capture(s.Window);
  w.Samples = s.Mapper->GetLastWorkCount(vtkMedVisRaycastMapper::WORK_SAMPLES);
  w.Leaps = s.Mapper->GetLastWorkCount(vtkMedVisRaycastMapper::WORK_BRICKS_LEAPT);
  return w;
}

// Skipping on equals skipping off; `leaps`: the modes that leap (composite, additive) did.
void CheckSkipping(Scene& s, const std::string& what, bool leaps)
{
  const Work off = RenderWork(s, false);
  const Work on = RenderWork(s, true);
  const double diff = medvistest::MaxDifference(on.Image, off.Image);
  std::printf("%-58s leaps %7lld samples %9lld of %9lld diff %g\n", what.c_str(),
    static_cast<long long>(on.Leaps), static_cast<long long>(on.Samples),
    static_cast<long long>(off.Samples), diff);
  MEDVIS_CHECK_MSG(diff == 0.0, what << ": skipping changed the picture by " << diff);
  MEDVIS_CHECK_MSG(
    medvistest::MaxDifference(on.Image, medvistest::Capture(s.Window)) == 0.0 && off.Samples > 0,
    what << ": nothing rendered");
  if (leaps)
  {
    MEDVIS_CHECK_MSG(on.Leaps > 0 && on.Samples < off.Samples,
      what << ": no leap (" << on.Leaps << ") or no fewer samples (" << on.Samples << " of "
           << off.Samples << ")");
  }
}

// Mode b of the skipping test: Blends[b], or 5 the isosurface of component 1 (its weight the
// largest) at two values; average over values above a tenth of the type's range (the balls'
// background then holds no sample that counts).
void SetSkippingMode(Scene& s, int b, int type)
{
  double lo, hi;
  TypeRange(type, lo, hi);
  s.Mapper->SetAverageIPScalarRange(lo + 0.1 * (hi - lo), hi + 1.0);
  for (int c = 0; c < 4; ++c)
  {
    s.Property->SetComponentWeight(c, b == 5 && c != 1 ? 0.5 : 1.0);
  }
  if (b == 5)
  {
    s.Property->GetIsoSurfaceValues()->SetValue(0, lo + 0.3 * (hi - lo));
    s.Property->GetIsoSurfaceValues()->SetValue(1, lo + 0.7 * (hi - lo));
    s.Mapper->SetBlendMode(vtkVolumeMapper::ISOSURFACE_BLEND);
    return;
  }
  s.Property->GetIsoSurfaceValues()->SetNumberOfContours(0);
  s.Mapper->SetBlendMode(Blends[b]);
}

void Skipping()
{
  Scene s;
  s.Mapper->SetWorkCounting(1);
  s.Mapper->SetSampleDistance(0.125);
  for (int ti = 0; ti < 3; ++ti)
  {
    for (int count = 2; count <= 4; ++count)
    {
      s.Mapper->SetInputData(MakeBalls(Types[ti], count));
      MakeIndependentProperty(s.Property, Types[ti], count, 0.5);
      for (int c = 0; c < 4; ++c)
      {
        s.Mapper->ResetWindow(c);
      }
      Oblique(s.Renderer);
      for (int b = 0; b < 6; ++b)
      {
        SetSkippingMode(s, b, Types[ti]);
        const bool leaps = true; // every mode of several components leaps
        for (int proxy = 0; proxy < 2; ++proxy)
        {
          s.Mapper->SetProxyGeometry(proxy);
          CheckSkipping(s,
            std::to_string(count) + " independent, " + TypeNames[ti] + ", " +
              (b == 5 ? "isosurface" : BlendNames[b]) + (proxy ? ", proxy on" : ", proxy off"),
            leaps);
        }
      }
    }
    for (int count : { 2, 4 })
    {
      s.Mapper->SetInputData(MakeBalls(Types[ti], count));
      MakeDependentProperty(s.Property, Types[ti], 0.5);
      double lo, hi;
      TypeRange(Types[ti], lo, hi);
      for (int c = 0; c < 4; ++c)
      {
        s.Mapper->SetWindow(c, lo, hi);
      }
      for (int b = 0; b < 5; ++b)
      {
        SetSkippingMode(s, b, Types[ti]);
        for (int proxy = 0; proxy < 2; ++proxy)
        {
          s.Mapper->SetProxyGeometry(proxy);
          CheckSkipping(s,
            std::to_string(count) + " dependent, " + TypeNames[ti] + ", " + BlendNames[b] +
              (proxy ? ", proxy on" : ", proxy off"),
            true);
        }
      }
    }
  }
  s.Mapper->SetAverageIPScalarRange(-1e9, 1e9);

  // A component without opacity leaps over its own ball; a visible one stops the leap there
  // (component 1's weight 0: more leaps than with it, the picture still exact).
  s.Mapper->SetInputData(MakeBalls(VTK_SHORT, 2));
  MakeIndependentProperty(s.Property, VTK_SHORT, 2, 0.5);
  for (int c = 0; c < 4; ++c)
  {
    s.Mapper->ResetWindow(c);
  }
  s.Mapper->SetBlendMode(vtkVolumeMapper::COMPOSITE_BLEND);
  // (Leaps counted without the proxy, which cuts the rays to the visible bricks first; with it,
  // its visible bricks follow the same rule.)
  vtkIdType leaps[2], proxyBricks[2];
  for (int alone = 0; alone < 2; ++alone)
  {
    s.Property->SetComponentWeight(1, alone ? 0.0 : 1.0);
    const std::string what =
      std::string("2 independent, int16, ") + (alone ? "weight 1 = 0" : "both weights 1");
    s.Mapper->SetProxyGeometry(1);
    CheckSkipping(s, what + ", proxy on", true);
    proxyBricks[alone] = s.Mapper->GetLastProxyVisibleBricks();
    s.Mapper->SetProxyGeometry(0);
    CheckSkipping(s, what + ", proxy off", true);
    leaps[alone] = s.Mapper->GetLastWorkCount(vtkMedVisRaycastMapper::WORK_BRICKS_LEAPT);
  }
  MEDVIS_CHECK_MSG(leaps[1] > leaps[0],
    "component 1 of weight 0 leaps no more: " << leaps[1] << " vs " << leaps[0]);
  MEDVIS_CHECK_MSG(proxyBricks[1] > 0 && proxyBricks[1] < proxyBricks[0],
    "component 1 of weight 0: proxy bricks " << proxyBricks[1] << " vs " << proxyBricks[0]);
  s.Property->SetComponentWeight(1, 1.0);

  // A window change on component 1 moves its bricks' visibility with two uniforms: no volume or
  // table upload, no brick-grid or shader build, and the picture is still exact.
  s.Mapper->SetEmptySpaceSkipping(1);
  s.Window->Render();
  const vtkIdType uploads = s.Mapper->GetVolumeUploadCount();
  const vtkIdType tables = s.Mapper->GetTransferFunctionUploadCount();
  const vtkIdType builds = s.Mapper->GetShaderBuildCount();
  const vtkIdType grids = s.Mapper->GetBrickGridBuildCount();
  const vtkIdType leapsBefore =
    s.Mapper->GetLastWorkCount(vtkMedVisRaycastMapper::WORK_BRICKS_LEAPT);
  s.Mapper->SetWindow(1, 8000.0, 20000.0); // component 1 mostly below its window's opacity ramp
  s.Window->Render();
  const vtkIdType leapsAfter =
    s.Mapper->GetLastWorkCount(vtkMedVisRaycastMapper::WORK_BRICKS_LEAPT);
  MEDVIS_CHECK_MSG(s.Mapper->GetVolumeUploadCount() == uploads, "window 1: volume uploads");
  MEDVIS_CHECK_MSG(s.Mapper->GetTransferFunctionUploadCount() == tables, "window 1: table uploads");
  MEDVIS_CHECK_MSG(s.Mapper->GetShaderBuildCount() == builds, "window 1: shader builds");
  MEDVIS_CHECK_MSG(s.Mapper->GetBrickGridBuildCount() == grids, "window 1: brick-grid builds");
  MEDVIS_CHECK_MSG(leapsAfter > leapsBefore,
    "window 1: no more leaps (" << leapsAfter << " vs " << leapsBefore << ")");
  CheckSkipping(s, "2 independent, int16, window 1 narrowed", true);
  MEDVIS_CHECK_MSG(s.Observer->Errors == 0, "errors: " << s.Observer->LastError);
}

// 2D transfer functions with several components (-group tf2d; vtkMedVisTransferFunction2D.h):
// one table per component (of its own size, so that the stacked texture's layout is exercised),
// x over the component's window (or finite data range), y over its gradient magnitude; colour
// and opacity both depend on y, so a gradient axis read wrong changes the picture. Dependent
// components (2: colour + opacity, 4: RGB + opacity) read the one table of index 0.
vtkSmartPointer<vtkImageData> MakeTable2D(int component, double alpha, bool useGradient)
{
  const double colours[4][3] = { { 1, 0.1, 0.1 }, { 0.1, 1, 0.2 }, { 0.2, 0.4, 1 },
    { 1, 0.9, 0.1 } };
  const int nx = 24 + 8 * component, ny = 6 + 5 * component;
  auto table = vtkSmartPointer<vtkImageData>::New();
  table->SetDimensions(nx, ny, 1);
  table->AllocateScalars(VTK_FLOAT, 4);
  float* texels = static_cast<float*>(table->GetScalarPointer());
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
    {
      const double x = i / (nx - 1.0), y = useGradient ? j / (ny - 1.0) : 0.5;
      float* t = texels + 4 * (j * nx + i);
      for (int k = 0; k < 3; ++k)
      {
        // Darker at low values, whiter at strong gradients.
        t[k] = static_cast<float>((0.3 + 0.7 * x) * ((1.0 - y) * colours[component][k] + y));
      }
      // Opaque above 30% of the value axis, more so at strong gradients (edges).
      t[3] = static_cast<float>(alpha * std::max(0.0, (x - 0.3) / 0.7) * (0.25 + 0.75 * y));
    }
  return table;
}

void MakeTables2D(vtkVolumeProperty* property, int type, int count, double alpha, bool gradient)
{
  MakeIndependentProperty(property, type, count, alpha); // (the 1D functions stay unused)
  for (int c = 0; c < count; ++c)
  {
    property->SetTransferFunction2D(c, MakeTable2D(c, alpha, gradient));
  }
  property->SetTransferFunctionMode(vtkVolumeProperty::TF_2D);
}

void TwoD()
{
  Scene s;
  // 2, 3 and 4 independent components, int16 and float (and 8-bit for 2), composite, oblique.
  struct Case
  {
    int Count;
    int Type;
  };
  const Case cases[] = { { 2, VTK_SHORT }, { 2, VTK_FLOAT }, { 2, VTK_UNSIGNED_CHAR },
    { 3, VTK_SHORT }, { 3, VTK_FLOAT }, { 4, VTK_SHORT }, { 4, VTK_FLOAT } };
  s.Mapper->SetBlendMode(vtkVolumeMapper::COMPOSITE_BLEND);
  for (const Case& c : cases)
  {
    s.Mapper->SetInputData(MakeComponents(c.Type, c.Count));
    vtkNew<vtkVolumeProperty> property;
    s.Volume->SetProperty(property);
    MakeTables2D(property, c.Type, c.Count, 0.5, true);
    const std::string what = std::to_string(c.Count) + " independent, " +
      TypeNames[c.Type == VTK_FLOAT ? 2 : (c.Type == VTK_SHORT ? 1 : 0)] + ", 2D tables";
    Oblique(s.Renderer);
    CheckAgainstReference(s.Window, s.Renderer, s.Volume, s.Mapper, what);
    vtkSmartPointer<vtkImageData> withGradient = medvistest::Capture(s.Window);
    // The tables' gradient axis counts: the same tables read at one gradient row differ.
    for (int k = 0; k < c.Count; ++k)
    {
      property->SetTransferFunction2D(k, MakeTable2D(k, 0.5, false));
    }
    CheckAgainstReference(s.Window, s.Renderer, s.Volume, s.Mapper, what + ", y constant");
    MEDVIS_CHECK_MSG(medvistest::MaxDifference(withGradient, medvistest::Capture(s.Window)) > 0.05,
      what << ": the gradient axis changed nothing ("
           << medvistest::MaxDifference(withGradient, medvistest::Capture(s.Window)) << ")");
  }
  MEDVIS_CHECK_MSG(s.Observer->Errors == 0, "errors: " << s.Observer->LastError);

  // Dependent components: the one table (index 0) for the colour component (2) and the opacity
  // component, at the opacity component's gradient (4: RGB direct), shaded with it.
  const Case dependent[] = { { 2, VTK_SHORT }, { 4, VTK_FLOAT }, { 4, VTK_UNSIGNED_CHAR } };
  for (const Case& c : dependent)
  {
    s.Mapper->SetInputData(MakeComponents(c.Type, c.Count));
    vtkNew<vtkVolumeProperty> property;
    s.Volume->SetProperty(property);
    MakeDependentProperty(property, c.Type, 0.5);
    property->SetTransferFunction2D(0, MakeTable2D(2, 0.5, true));
    property->SetTransferFunctionMode(vtkVolumeProperty::TF_2D);
    const std::string what = std::to_string(c.Count) + " dependent, " +
      TypeNames[c.Type == VTK_FLOAT ? 2 : (c.Type == VTK_SHORT ? 1 : 0)] + ", 2D table";
    Oblique(s.Renderer);
    CheckAgainstReference(s.Window, s.Renderer, s.Volume, s.Mapper, what);
    vtkSmartPointer<vtkImageData> withGradient = medvistest::Capture(s.Window);
    property->SetTransferFunction2D(0, MakeTable2D(2, 0.5, false));
    CheckAgainstReference(s.Window, s.Renderer, s.Volume, s.Mapper, what + ", y constant");
    MEDVIS_CHECK_MSG(medvistest::MaxDifference(withGradient, medvistest::Capture(s.Window)) > 0.05,
      what << ": the gradient axis changed nothing");
    property->SetShade(0, 1);
    AxisParallel(s.Renderer);
    CheckAgainstReference(
      s.Window, s.Renderer, s.Volume, s.Mapper, what + ", shaded, axis-parallel rays");
  }
  MEDVIS_CHECK_MSG(s.Observer->Errors == 0, "errors: " << s.Observer->LastError);

  // Weights (one component removed, one halved), shading per component with its own material,
  // and the stress suite's axis-parallel rays through the grid.
  s.Mapper->SetInputData(MakeComponents(VTK_FLOAT, 4));
  vtkNew<vtkVolumeProperty> property;
  s.Volume->SetProperty(property);
  MakeTables2D(property, VTK_FLOAT, 4, 0.6, true);
  property->SetComponentWeight(1, 0.0);
  property->SetComponentWeight(2, 0.5);
  Oblique(s.Renderer);
  CheckAgainstReference(
    s.Window, s.Renderer, s.Volume, s.Mapper, "4 independent, float, 2D, weights");
  vtkSmartPointer<vtkImageData> flat = medvistest::Capture(s.Window);
  for (int i = 0; i < 4; i += 2)
  {
    property->SetShade(i, 1);
    property->SetAmbient(i, 0.15 + 0.1 * i);
    property->SetDiffuse(i, 0.7 - 0.1 * i);
    property->SetSpecular(i, 0.3);
    property->SetSpecularPower(i, 12.0 + 8.0 * i);
  }
  CheckAgainstReference(
    s.Window, s.Renderer, s.Volume, s.Mapper, "4 independent, float, 2D, weights, shaded");
  MEDVIS_CHECK_MSG(medvistest::MaxDifference(flat, medvistest::Capture(s.Window)) > 0.05,
    "2D: shading changed nothing");
  AxisParallel(s.Renderer);
  CheckAgainstReference(s.Window, s.Renderer, s.Volume, s.Mapper,
    "4 independent, float, 2D, weights, shaded, axis-parallel rays");
  // Stress: a grazing camera just off an axis, with a clip plane through the data.
  {
    vtkCamera* camera = s.Renderer->GetActiveCamera();
    const double c = 0.5 * (N - 1);
    camera->SetFocalPoint(c, c, c);
    camera->SetPosition(c + 0.01, c + 1e-4, c + 100.0);
    camera->SetViewUp(0.0, 1.0, 0.0);
    camera->ParallelProjectionOn();
    camera->SetParallelScale(0.5 * N);
    s.Renderer->ResetCameraClippingRange();
    vtkNew<vtkPlane> cut;
    cut->SetOrigin(c + 1.5, c, c);
    cut->SetNormal(-0.8, 0.3, -0.5);
    vtkNew<vtkPlaneCollection> planes;
    planes->AddItem(cut);
    s.Mapper->SetClippingPlanes(planes);
    CheckAgainstReference(s.Window, s.Renderer, s.Volume, s.Mapper,
      "4 independent, float, 2D, near-axis rays, clip plane");
    s.Mapper->RemoveAllClippingPlanes();
  }
  // A binary mask (the half x < 9.5 inside) weighs the combined sample outside by
  // 1 - MaskBlendFactor, as with 1D functions (vtkMedVisMask.h).
  {
    Oblique(s.Renderer);
    vtkNew<vtkImageData> mask;
    mask->SetDimensions(N, N, N);
    mask->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
    unsigned char* m = static_cast<unsigned char*>(mask->GetScalarPointer());
    for (vtkIdType i = 0; i < static_cast<vtkIdType>(N) * N * N; ++i)
    {
      m[i] = (i % N) < N / 2 ? 1 : 0;
    }
    s.Mapper->SetMaskInput(mask);
    s.Mapper->SetMaskTypeToBinary();
    s.Mapper->SetMaskBlendFactor(0.7f);
    CheckAgainstReference(s.Window, s.Renderer, s.Volume, s.Mapper,
      "4 independent, float, 2D, binary mask, blend factor 0.7");
    s.Mapper->SetMaskBlendFactor(1.0f);
    s.Mapper->SetMaskInput(nullptr);
  }
  MEDVIS_CHECK_MSG(s.Observer->Errors == 0, "errors: " << s.Observer->LastError);

  // Windows: per component, two uniforms (no upload, no shader build); the value axis and the
  // gradient axis of the component's table follow its window; the default is the data's
  // finite range (VTK's axis), as for one component.
  s.Mapper->SetInputData(MakeComponents(VTK_SHORT, 3));
  vtkNew<vtkVolumeProperty> windowed;
  s.Volume->SetProperty(windowed);
  MakeTables2D(windowed, VTK_SHORT, 3, 0.5, true);
  Oblique(s.Renderer);
  s.Window->Render();
  s.Window->Render();
  double w[2];
  s.Mapper->GetWindow(1, w);
  vtkDataArray* scalars =
    vtkImageData::SafeDownCast(s.Mapper->GetInput())->GetPointData()->GetScalars();
  double range[2];
  scalars->GetFiniteRange(range, 1);
  MEDVIS_CHECK_MSG(w[0] == range[0] && w[1] == range[1],
    "2D: component 1's default window [" << w[0] << ", " << w[1] << "], its data range ["
                                         << range[0] << ", " << range[1] << "]");
  vtkSmartPointer<vtkImageData> before = medvistest::Capture(s.Window);
  const vtkIdType uploads = s.Mapper->GetVolumeUploadCount();
  const vtkIdType tables = s.Mapper->GetTransferFunctionUploadCount();
  const vtkIdType builds = s.Mapper->GetShaderBuildCount();
  s.Mapper->SetWindow(1, -200.0, 2000.0);
  s.Mapper->SetWindow(2, 0.0, 2500.0);
  CheckAgainstReference(
    s.Window, s.Renderer, s.Volume, s.Mapper, "3 independent, int16, 2D, windows 1 and 2 set");
  MEDVIS_CHECK_MSG(s.Mapper->GetVolumeUploadCount() == uploads, "2D windows: volume uploads");
  MEDVIS_CHECK_MSG(
    s.Mapper->GetTransferFunctionUploadCount() == tables, "2D windows: table uploads");
  MEDVIS_CHECK_MSG(s.Mapper->GetShaderBuildCount() == builds, "2D windows: shader builds");
  MEDVIS_CHECK_MSG(medvistest::MaxDifference(before, medvistest::Capture(s.Window)) > 0.02,
    "2D windows: the window changed nothing");
  // A table changed: one upload of the stacked tables, no shader build.
  windowed->SetTransferFunction2D(1, MakeTable2D(1, 0.3, true));
  CheckAgainstReference(
    s.Window, s.Renderer, s.Volume, s.Mapper, "3 independent, int16, 2D, table 1 replaced");
  MEDVIS_CHECK_MSG(s.Mapper->GetTransferFunctionUploadCount() == tables + 1,
    "2D: a replaced table uploads once (" << s.Mapper->GetTransferFunctionUploadCount() - tables
                                          << ")");
  MEDVIS_CHECK_MSG(s.Mapper->GetShaderBuildCount() == builds, "2D: a table change built a shader");
  for (int c = 0; c < 3; ++c)
  {
    s.Mapper->ResetWindow(c);
  }
  MEDVIS_CHECK_MSG(s.Observer->Errors == 0, "errors: " << s.Observer->LastError);

  // Bad input: a component's table missing, or not a 2D RGBA float image; dependent components
  // without their one table. An error (once), nothing drawn, and the reference refuses it too.
  vtkNew<medvistest::ErrorObserver> referenceObserver;
  for (int which = 0; which < 3; ++which)
  {
    s.Observer->Reset();
    s.Mapper->SetInputData(MakeComponents(VTK_SHORT, which == 2 ? 2 : 3));
    vtkNew<vtkVolumeProperty> bad;
    s.Volume->SetProperty(bad);
    // (A table left unset: component 2's in the first case, the dependent one in the last; VTK
    // 9.1 cannot unset one.)
    MakeTables2D(bad, VTK_SHORT, which == 2 ? 0 : (which == 0 ? 2 : 3), 0.5, true);
    const char* expect = "";
    if (which == 0)
    {
      MakeIndependentProperty(bad, VTK_SHORT, 3, 0.5); // (which puts the property in TF_1D)
      bad->SetTransferFunctionMode(vtkVolumeProperty::TF_2D);
      expect = "(TF_2D) of component 2 is missing";
    }
    else if (which == 1)
    {
      vtkNew<vtkImageData> thick; // two slices: not a 2D table (VTK 9.1 accepts it)
      thick->SetDimensions(8, 8, 2);
      thick->AllocateScalars(VTK_FLOAT, 4);
      bad->SetTransferFunction2D(1, thick);
      expect = "(TF_2D) of component 1 is not a float RGBA";
    }
    else
    {
      MakeDependentProperty(bad, VTK_SHORT, 0.5); // (which puts the property in TF_1D)
      bad->SetTransferFunctionMode(vtkVolumeProperty::TF_2D);
      expect = "(TF_2D) of component 0 is missing";
    }
    s.Window->Render();
    s.Window->Render();
    MEDVIS_CHECK_MSG(!s.Mapper->GetLastRenderDrew(), expect << ": drew");
    MEDVIS_CHECK_MSG(glGetError() == GL_NO_ERROR, expect << ": GL error");
    MEDVIS_CHECK_MSG(
      s.Observer->Errors == 1 && s.Observer->LastError.find(expect) != std::string::npos,
      expect << ": " << s.Observer->Errors << " errors, last: " << s.Observer->LastError);
    vtkSmartPointer<vtkImageData> shot = medvistest::Capture(s.Window);
    double lit = 0.0;
    for (int y = 0; y < Size; ++y)
      for (int x = 0; x < Size; ++x)
        lit = std::max(lit, medvistest::Pixel(shot, x, y, 0) + medvistest::Pixel(shot, x, y, 1));
    MEDVIS_CHECK_MSG(lit == 0.0, expect << ": something was drawn");
    vtkNew<vtkMedVisReferenceRaycaster> reference;
    referenceObserver->Reset();
    referenceObserver->Watch(reference);
    reference->SetRenderer(s.Renderer);
    reference->SetVolume(s.Volume);
    MEDVIS_CHECK_MSG(!reference->Render() && referenceObserver->Errors == 1,
      expect << ": the reference must refuse it too");
  }
}

void Bad()
{
  Scene s;
  vtkNew<medvistest::ErrorObserver> referenceObserver;
  struct Case
  {
    const char* What;
    int Count;
    bool Independent;
    const char* Expect;
  };
  const Case cases[] = {
    { "5 components", 5, true, "1 to 4" },
    { "3 dependent components", 3, false, "IndependentComponents off" },
    // (Label maps over dependent components are supported now: TestMedVisRaycastMaskComponents
    // -group labels; it also checks the one label-map refusal left with several components.)
  };
  // A good frame first: a refused one must not draw over it.
  for (const Case& c : cases)
  {
    s.Observer->Reset();
    vtkNew<vtkImageData> image;
    image->SetDimensions(N, N, N);
    vtkNew<vtkFloatArray> values;
    values->SetNumberOfComponents(c.Count);
    values->SetNumberOfTuples(static_cast<vtkIdType>(N) * N * N);
    values->Fill(10.0);
    image->GetPointData()->SetScalars(values);
    s.Mapper->SetInputData(image);
    MakeDependentProperty(s.Property, VTK_FLOAT, 0.4);
    s.Property->SetIndependentComponents(c.Independent);
    Oblique(s.Renderer);
    s.Window->Render();
    MEDVIS_CHECK_MSG(!s.Mapper->GetLastRenderDrew(), c.What << ": drew");
    MEDVIS_CHECK_MSG(glGetError() == GL_NO_ERROR, c.What << ": GL error");
    MEDVIS_CHECK_MSG(
      s.Observer->Errors == 1 && s.Observer->LastError.find(c.Expect) != std::string::npos,
      c.What << ": " << s.Observer->Errors << " errors, last: " << s.Observer->LastError);
    vtkSmartPointer<vtkImageData> shot = medvistest::Capture(s.Window);
    double lit = 0.0;
    for (int y = 0; y < Size; ++y)
      for (int x = 0; x < Size; ++x)
        lit = std::max(lit, medvistest::Pixel(shot, x, y, 0) + medvistest::Pixel(shot, x, y, 1));
    MEDVIS_CHECK_MSG(lit == 0.0, c.What << ": something was drawn");
    // Reported once per cause, not once per frame.
    s.Window->Render();
    MEDVIS_CHECK_MSG(s.Observer->Errors == 1, c.What << ": reported again");
    vtkNew<vtkMedVisReferenceRaycaster> reference;
    referenceObserver->Reset();
    referenceObserver->Watch(reference);
    reference->SetRenderer(s.Renderer);
    reference->SetVolume(s.Volume);
    MEDVIS_CHECK_MSG(!reference->Render() && referenceObserver->Errors == 1,
      c.What << ": the reference must refuse it too");
  }
}

// Baseline scenes: a 4-component RGBA volume, and 3 independent components (composite).
int BaselineScene(const std::string& name, int argc, char* argv[])
{
  Scene s;
  vtkNew<vtkRenderWindow>& window = s.Window;
  window->SetSize(160, 160);
  if (name == "rgba")
  {
    s.Mapper->SetInputData(MakeComponents(VTK_UNSIGNED_CHAR, 4));
    MakeDependentProperty(s.Property, VTK_UNSIGNED_CHAR, 0.4);
  }
  else
  {
    s.Mapper->SetInputData(MakeComponents(VTK_SHORT, 3));
    MakeIndependentProperty(s.Property, VTK_SHORT, 3, 0.3);
  }
  Oblique(s.Renderer);
  window->Render();
  if (!s.Mapper->GetLastRenderDrew() || s.Observer->Errors != 0)
  {
    std::cerr << "ERROR: the scene did not render: " << s.Observer->LastError << "\n";
    return EXIT_FAILURE;
  }
  return medvistest::CompareWithBaseline(argc, argv, window, 0.05);
}
}

int TestMedVisRaycastComponents(int argc, char* argv[])
{
  std::string group, scene;
  for (int i = 1; i + 1 < argc; ++i)
  {
    if (std::strcmp(argv[i], "-group") == 0)
    {
      group = argv[i + 1];
    }
    if (std::strcmp(argv[i], "-scene") == 0)
    {
      scene = argv[i + 1];
    }
  }
  if (!scene.empty())
  {
    return BaselineScene(scene, argc, argv);
  }
  if (group == "independent")
  {
    Independent();
  }
  else if (group == "dependent")
  {
    Dependent();
  }
  else if (group == "surfaces")
  {
    Surfaces();
  }
  else if (group == "slice")
  {
    Slices();
  }
  else if (group == "isosurface")
  {
    IsoSurfaces();
  }
  else if (group == "windows")
  {
    Windows();
  }
  else if (group == "skipping")
  {
    Skipping();
  }
  else if (group == "bad")
  {
    Bad();
  }
  else if (group == "tf2d")
  {
    TwoD();
  }
  else
  {
    std::cerr << "ERROR: no group named '" << group << "'\n";
    return EXIT_FAILURE;
  }
  std::printf("%d checks, %d failure(s)\n", medvistest::Checks(), failures);
  return failures == 0 && medvistest::Checks() > 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}

// Masks with multi-component data (issue 15 items 1-2): a binary mask over 2- and 4-component
// volumes (independent and dependent components) in every mode the components support
// (composite, MIP, MinIP, average, additive, isosurface, slice), at MaskBlendFactor 1 (VTK's
// meaning: samples outside left out) and 0.5, each held to vtkMedVisReferenceRaycaster with the
// stress suite's bounds (RMSE <= 1.5/255, largest error <= 12/255, no garbage pixel); each
// picture differs from the unmasked one (the mask does something); empty-space skipping on and
// off give the same picture. Label maps over 2 and 4 independent components (composite): the
// label's functions mix into component 0's row (vtkMedVisMask.h) at factors 1 and 0.5, nearest
// and sub-voxel boundaries, a label without functions, window overrides, against the reference;
// skipping on = off.
// -group labels: label maps over dependent components (2: colour + opacity, 4: RGB + opacity,
// a label with its own colour and one with only its own opacity), label gradient opacity over
// 2 and 4 independent and dependent components (with and without the property's own gradient
// opacity), each at factors 1 and 0.5 against the reference, and label-aware empty-space
// skipping: skipping and the proxy on = off (max difference 0), and a hidden label's bricks
// leapt (work counters).
//
// The volume: analytic fields on [-1, 1]^3 packed as components (0 a soft ball, 1 a ramp along
// x, 2 a spherical shell, 3 a ramp along z); the mask: a ball off the centre and the slab z > 0.5
// of the box, on the volume's grid (and one case on a finer grid of its own).
#include "MedVisTestHelpers.h"

#include "Private/vtkMedVisOpenGL.h"
#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkContourValues.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkMedVisImageMetrics.h"
#include "vtkMedVisRaycastMapper.h"
#include "vtkMedVisReferenceRaycaster.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPlane.h"
#include "vtkPointData.h"
#include "vtkUnsignedCharArray.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

namespace
{
int& failures = medvistest::Failures();
const int N = 20;    // voxels per axis, spacing 1, origin 0
const int Size = 48; // pixels per side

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

// `count` components, float, values 0..100 (v = 100 * field).
vtkSmartPointer<vtkImageData> MakeComponents(int count)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(N, N, N);
  vtkNew<vtkFloatArray> values;
  values->SetNumberOfComponents(count);
  values->SetNumberOfTuples(static_cast<vtkIdType>(N) * N * N);
  for (int k = 0; k < N; ++k)
    for (int j = 0; j < N; ++j)
      for (int i = 0; i < N; ++i)
      {
        const double x = 2.0 * i / (N - 1) - 1.0, y = 2.0 * j / (N - 1) - 1.0,
                     z = 2.0 * k / (N - 1) - 1.0;
        for (int c = 0; c < count; ++c)
        {
          values->SetComponent(
            (static_cast<vtkIdType>(k) * N + j) * N + i, c, 100.0 * Field(c, x, y, z));
        }
      }
  image->GetPointData()->SetScalars(values);
  return image;
}

// A binary mask on a grid of n points spanning the volume's box: 255 inside a ball off the
// centre or in the slab x > 0.75 of the box (fractions of the box), 0 elsewhere.
vtkSmartPointer<vtkImageData> MakeMask(int n)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(n, n, n);
  const double spacing = (N - 1.0) / (n - 1.0);
  image->SetSpacing(spacing, spacing, spacing);
  vtkNew<vtkUnsignedCharArray> v;
  v->SetNumberOfTuples(static_cast<vtkIdType>(n) * n * n);
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
      {
        const double x = i / (n - 1.0), y = j / (n - 1.0) - 0.5, z = k / (n - 1.0) - 0.5;
        const bool inside = (x - 0.35) * (x - 0.35) + y * y + z * z < 0.3 * 0.3 || x > 0.75;
        v->SetValue((static_cast<vtkIdType>(k) * n + j) * n + i, inside ? 255 : 0);
      }
  image->GetPointData()->SetScalars(v);
  return image;
}

// A label map on the volume's grid: 1 a ball off the centre, 2 the slab z > 0.6, 3 the slab
// x < 0.25 (no functions of its own: the property's), 0 elsewhere (fractions of the box).
vtkSmartPointer<vtkImageData> MakeLabels()
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(N, N, N);
  vtkNew<vtkUnsignedCharArray> v;
  v->SetNumberOfTuples(static_cast<vtkIdType>(N) * N * N);
  for (int k = 0; k < N; ++k)
    for (int j = 0; j < N; ++j)
      for (int i = 0; i < N; ++i)
      {
        const double x = i / (N - 1.0), y = j / (N - 1.0), z = k / (N - 1.0);
        const double dx = x - 0.45, dy = y - 0.5, dz = z - 0.4;
        int label = 0;
        if (dx * dx + dy * dy + dz * dz < 0.28 * 0.28)
          label = 1;
        else if (z > 0.6)
          label = 2;
        else if (x < 0.25)
          label = 3;
        v->SetValue((static_cast<vtkIdType>(k) * N + j) * N + i, static_cast<unsigned char>(label));
      }
  image->GetPointData()->SetScalars(v);
  return image;
}

// Label functions over component 0's values 0..100: a colour ramp to (r, g, b), an opacity
// ramping from `from` to `opacity`.
void LabelFunctions(
  vtkVolumeProperty* property, int label, double r, double g, double b, double opacity, double from)
{
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(0.0, 0.3 * r, 0.3 * g, 0.3 * b);
  color->AddRGBPoint(100.0, r, g, b);
  vtkNew<vtkPiecewiseFunction> alpha;
  alpha->AddPoint(from, 0.0);
  alpha->AddPoint(std::max(from + 1.0, 60.0), opacity);
  alpha->AddPoint(100.0, opacity);
  property->SetLabelColor(label, color);
  property->SetLabelScalarOpacity(label, alpha);
}

// A binary mask on the volume's grid: 255 in the slab x > 0.6 of the box, 0 elsewhere.
vtkSmartPointer<vtkImageData> MakeSlabMask()
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(N, N, N);
  vtkNew<vtkUnsignedCharArray> v;
  v->SetNumberOfTuples(static_cast<vtkIdType>(N) * N * N);
  for (vtkIdType id = 0; id < static_cast<vtkIdType>(N) * N * N; ++id)
  {
    v->SetValue(id, (id % N) / (N - 1.0) > 0.6 ? 255 : 0);
  }
  image->GetPointData()->SetScalars(v);
  return image;
}

// Independent: component c red, green, grey (a gray function), yellow; opacity from 30%.
void IndependentProperty(vtkVolumeProperty* property, int count, double alpha)
{
  const double colours[4][3] = { { 1, 0.1, 0.1 }, { 0.1, 1, 0.2 }, { 1, 1, 1 }, { 1, 0.9, 0.1 } };
  property->SetIndependentComponents(1);
  for (int c = 0; c < count; ++c)
  {
    if (c == 2)
    {
      vtkNew<vtkPiecewiseFunction> gray;
      gray->AddPoint(0.0, 0.2);
      gray->AddPoint(100.0, 1.0);
      property->SetColor(c, gray);
    }
    else
    {
      vtkNew<vtkColorTransferFunction> color;
      color->AddRGBPoint(0.0, 0.3 * colours[c][0], 0.3 * colours[c][1], 0.3 * colours[c][2]);
      color->AddRGBPoint(100.0, colours[c][0], colours[c][1], colours[c][2]);
      property->SetColor(c, color);
    }
    vtkNew<vtkPiecewiseFunction> opacity;
    opacity->AddPoint(0.0, 0.0);
    opacity->AddPoint(30.0, 0.0);
    opacity->AddPoint(100.0, alpha);
    property->SetScalarOpacity(c, opacity);
  }
  property->SetInterpolationTypeToLinear();
}

// Dependent: the component-0 functions (a colour ramp, an opacity ramp from 20%).
void DependentProperty(vtkVolumeProperty* property, double alpha)
{
  property->SetIndependentComponents(0);
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(0.0, 0.1, 0.2, 0.9);
  color->AddRGBPoint(50.0, 0.2, 0.9, 0.3);
  color->AddRGBPoint(100.0, 1.0, 0.3, 0.1);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0.0, 0.0);
  opacity->AddPoint(20.0, 0.0);
  opacity->AddPoint(100.0, alpha);
  property->SetColor(color);
  property->SetScalarOpacity(opacity);
  property->SetInterpolationTypeToLinear();
}

struct Scene
{
  vtkNew<vtkRenderWindow> Window;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkVolume> Volume;
  vtkNew<vtkMedVisRaycastMapper> Mapper;
  vtkSmartPointer<vtkVolumeProperty> Property;
  vtkNew<medvistest::ErrorObserver> Observer;

  // A property without labels (VTK 9.1 has no call that removes a label's functions).
  void FreshProperty()
  {
    this->Property = vtkSmartPointer<vtkVolumeProperty>::New();
    this->Volume->SetProperty(this->Property);
  }

  Scene()
  {
    medvistest::SetUpWindow(this->Window, Size, Size);
    this->Renderer->SetBackground(0.0, 0.0, 0.0);
    this->Window->AddRenderer(this->Renderer);
    this->Volume->SetMapper(this->Mapper);
    this->FreshProperty();
    this->Renderer->AddVolume(this->Volume);
    this->Observer->Watch(this->Mapper);
    this->Mapper->AutoAdjustSampleDistancesOff();
    // An eighth of a voxel: the mask's boundary is a discontinuity of the opacity (as in
    // TestMedVisRaycastMasks).
    this->Mapper->SetSampleDistance(0.125);
    this->Mapper->SetAverageIPScalarRange(-1e9, 1e9);
    this->Camera(false);
  }

  void Camera(bool axisParallel)
  {
    vtkCamera* camera = this->Renderer->GetActiveCamera();
    const double c = 0.5 * (N - 1);
    camera->SetFocalPoint(c, c, c);
    if (axisParallel)
    {
      camera->SetPosition(c, c, c + 100.0);
      camera->SetViewUp(0.0, 1.0, 0.0);
      camera->ParallelProjectionOn();
      camera->SetParallelScale(0.5 * N);
    }
    else
    {
      camera->SetPosition(c + 28.0, c - 18.0, c + 35.0);
      camera->SetViewUp(0.0, 0.0, 1.0);
      camera->ParallelProjectionOff();
      camera->SetViewAngle(30.0);
    }
    this->Renderer->ResetCameraClippingRange();
  }

  vtkSmartPointer<vtkImageData> Shot()
  {
    this->Renderer->ResetCameraClippingRange(); // (the camera was set before the volume)
    this->Window->Render();
    return medvistest::Capture(this->Window);
  }

  // The mapper against the reference with the stress suite's bounds; returns the mapper's shot.
  vtkSmartPointer<vtkImageData> Compare(const std::string& what, int stepsPerVoxel = 16)
  {
    this->Observer->Reset();
    vtkSmartPointer<vtkImageData> shot = this->Shot();
    MEDVIS_CHECK_MSG(this->Mapper->GetLastRenderDrew(), what << ": the mapper drew nothing");
    MEDVIS_CHECK_MSG(glGetError() == GL_NO_ERROR, what << ": GL error");
    MEDVIS_CHECK_MSG(this->Observer->Errors == 0, what << ": " << this->Observer->LastError);
    vtkNew<vtkMedVisReferenceRaycaster> reference;
    reference->SetRenderer(this->Renderer);
    reference->SetVolume(this->Volume);
    reference->SetStepsPerVoxel(stepsPerVoxel);
    const bool referenced = reference->Render();
    MEDVIS_CHECK_MSG(referenced, what << ": the reference did not render");
    if (!referenced)
    {
      return shot;
    }
    vtkNew<vtkMedVisImageMetrics> metrics;
    const bool compared = metrics->Compare(shot, reference->GetOutput()) != 0;
    const double rmse = 255.0 * metrics->GetRMSE(), worst = 255.0 * metrics->GetMaximumError();
    const vtkIdType garbage =
      metrics->GetNumberOfGarbagePixels() + metrics->GetNumberOfReferenceGarbagePixels();
    std::printf("%-52s rmse %5.2f max %5.1f footprint %5lld garbage %lld\n", what.c_str(), rmse,
      worst, static_cast<long long>(metrics->GetNumberOfFootprintPixels()),
      static_cast<long long>(garbage));
    MEDVIS_CHECK_MSG(compared, what << ": no comparison");
    // Something to compare (the two translucent isosurfaces cover some 200 pixels).
    MEDVIS_CHECK_MSG(
      metrics->GetNumberOfFootprintPixels() > Size * Size / 20, what << ": footprint");
    MEDVIS_CHECK_MSG(compared && rmse <= 1.5 && worst <= 12.0 && garbage == 0,
      what << ": " << metrics->GetSummary());
    return shot;
  }
};

// The largest channel difference of two shots (0..1).
double Difference(vtkImageData* a, vtkImageData* b)
{
  return medvistest::MaxDifference(a, b);
}

struct Mode
{
  int Blend;
  const char* Name;
  bool Weighs; // MaskBlendFactor changes it (the modes that sum samples)
};
const Mode Modes[] = { { vtkVolumeMapper::COMPOSITE_BLEND, "composite", true },
  { vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND, "MIP", false },
  { vtkVolumeMapper::MINIMUM_INTENSITY_BLEND, "MinIP", false },
  { vtkVolumeMapper::AVERAGE_INTENSITY_BLEND, "average", true },
  { vtkVolumeMapper::ADDITIVE_BLEND, "additive", true },
  { vtkVolumeMapper::ISOSURFACE_BLEND, "isosurface", false },
  { vtkVolumeMapper::SLICE_BLEND, "slice", false } };

// One scene of `count` components in `mode`: unmasked, then masked at factors 1 and 0.5 against
// the reference, skipping on = off, each masked picture differing from the unmasked one.
void Case(Scene& s, int count, bool independent, const Mode& mode, vtkImageData* mask,
  const std::string& label, const std::vector<double>& factors = { 1.0, 0.5 })
{
  const std::string what =
    std::to_string(count) + (independent ? " independent, " : " dependent, ") + mode.Name + label;
  s.Mapper->SetBlendMode(mode.Blend);
  // The projections: a ray that grazes the mask takes no sample inside it, or a few, where the
  // reference takes its own few: the extreme (or the mean) of a short piece jumps from nothing to
  // its value (as TestMedVisRaycastMasks: 1/8 voxel gave up to 106 8-bit steps on one silhouette
  // pixel of the average). Finer steps in both narrow that band of rays.
  const bool projection = mode.Blend == vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND ||
    mode.Blend == vtkVolumeMapper::MINIMUM_INTENSITY_BLEND ||
    mode.Blend == vtkVolumeMapper::AVERAGE_INTENSITY_BLEND ||
    mode.Blend == vtkVolumeMapper::ADDITIVE_BLEND;
  s.Mapper->SetSampleDistance(projection ? 1.0 / 32 : 0.125);
  s.Mapper->SetMaskInput(nullptr);
  s.Mapper->EmptySpaceSkippingOn();
  vtkSmartPointer<vtkImageData> plain = s.Shot();
  MEDVIS_CHECK_MSG(s.Mapper->GetLastRenderDrew(), what << ", no mask: drew nothing");
  s.Mapper->SetMaskInput(mask);
  s.Mapper->SetMaskTypeToBinary();
  vtkSmartPointer<vtkImageData> atOne;
  for (double factor : factors)
  {
    s.Mapper->SetMaskBlendFactor(static_cast<float>(factor));
    const std::string at = what + ", factor " + (factor == 1.0 ? "1" : "0.5");
    vtkSmartPointer<vtkImageData> masked = s.Compare(at, projection ? 64 : 16);
    // (Average at factor 0.5 moves a normalised mean: a little, but something.)
    const double change = Difference(masked, plain);
    MEDVIS_CHECK_MSG(
      change > (factor == 1.0 ? 0.02 : 0.0), at << ": the mask changes the picture by " << change);
    s.Mapper->EmptySpaceSkippingOff();
    vtkSmartPointer<vtkImageData> unskipped = s.Shot();
    s.Mapper->EmptySpaceSkippingOn();
    s.Mapper->ProxyGeometryOff();
    vtkSmartPointer<vtkImageData> noProxy = s.Shot();
    s.Mapper->ProxyGeometryOn();
    MEDVIS_CHECK_MSG(Difference(masked, unskipped) == 0.0 && Difference(masked, noProxy) == 0.0,
      at << ": skipping on / off differ by " << Difference(masked, unskipped)
         << ", proxy on / off by " << Difference(masked, noProxy));
    if (factor == 1.0)
    {
      atOne = masked;
    }
    else if (atOne)
    {
      // MIP, MinIP, isosurface and slice leave samples outside out whatever the factor.
      const double d = Difference(atOne, masked);
      MEDVIS_CHECK_MSG(
        mode.Weighs ? d > 0.02 : d == 0.0, at << ": factor 1 against 0.5 differ by " << d);
    }
  }
  s.Mapper->SetMaskBlendFactor(1.0f);
  s.Mapper->SetSampleDistance(0.125);
  s.Mapper->SetMaskInput(nullptr);
}

void SetUpMode(Scene& s, const Mode& mode, int count, bool independent)
{
  const bool whole =
    mode.Blend == vtkVolumeMapper::ISOSURFACE_BLEND || mode.Blend == vtkVolumeMapper::SLICE_BLEND;
  const double alpha = whole ? 0.9 : 0.3;
  s.FreshProperty();
  if (independent)
  {
    IndependentProperty(s.Property, count, alpha);
  }
  else
  {
    DependentProperty(s.Property, alpha);
  }
  s.Property->GetIsoSurfaceValues()->SetNumberOfContours(0);
  if (mode.Blend == vtkVolumeMapper::ISOSURFACE_BLEND)
  {
    // Component 0's surfaces (the largest weight, the first of equal ones: VTK's choice).
    s.Property->GetIsoSurfaceValues()->SetValue(0, 45.0);
    s.Property->GetIsoSurfaceValues()->SetValue(1, 80.0);
  }
  vtkNew<vtkPlane> plane;
  const double c = 0.5 * (N - 1);
  plane->SetOrigin(c + 1.3, c - 0.7, c + 0.4);
  plane->SetNormal(0.4, -0.3, 1.0);
  s.Property->SetSliceFunction(plane);
}

// The default group: binary masks over every layout and mode, label maps over independent
// components.
void MasksAndIndependentLabels()
{
  Scene s;
  vtkSmartPointer<vtkImageData> mask = MakeMask(N);
  // Average at factor 1 is the mean over the ray's length inside the mask: a ray grazing the
  // mask's boundary has a short piece inside whose mean jumps from nothing to its value, on
  // whichever pixel the mapper's and the reference's samples disagree about (one pixel of 106
  // 8-bit steps at 1/32 voxel here). Rays parallel to the mask's boundary (axis-parallel rays,
  // a slab along them) have no such pieces: average at factor 1 is held to the reference there,
  // at factor 0.5 (a well-conditioned weighted mean) under the oblique camera with the ball.
  vtkSmartPointer<vtkImageData> slab = MakeSlabMask();
  auto run = [&](int count, bool independent, const Mode& mode)
  {
    if (mode.Blend == vtkVolumeMapper::AVERAGE_INTENSITY_BLEND)
    {
      s.Camera(true);
      Case(s, count, independent, mode, slab, ", axis-parallel rays, slab", { 1.0 });
      s.Camera(false);
      Case(s, count, independent, mode, mask, "", { 0.5 });
      return;
    }
    Case(s, count, independent, mode, mask, "");
  };
  // Independent components, 2 and 4, every mode.
  for (int count : { 2, 4 })
  {
    s.Mapper->SetInputData(MakeComponents(count));
    for (const Mode& mode : Modes)
    {
      SetUpMode(s, mode, count, true);
      run(count, true, mode);
    }
  }
  // Dependent components (2: colour + opacity, 4: RGB + opacity): composite, MIP, average.
  for (int count : { 2, 4 })
  {
    s.Mapper->SetInputData(MakeComponents(count));
    for (int m : { 0, 1, 3 })
    {
      SetUpMode(s, Modes[m], count, false);
      run(count, false, Modes[m]);
    }
  }
  // Axis-parallel rays, and a mask on a finer grid of its own (4 independent, composite, MIP).
  s.Mapper->SetInputData(MakeComponents(4));
  vtkSmartPointer<vtkImageData> fine = MakeMask(2 * N + 3);
  for (int m : { 0, 1 })
  {
    SetUpMode(s, Modes[m], 4, true);
    s.Camera(true);
    Case(s, 4, true, Modes[m], mask, ", axis-parallel rays");
    s.Camera(false);
    Case(s, 4, true, Modes[m], fine, ", mask on its own finer grid");
  }

  // Label maps over independent components (composite): label 1 red and denser, label 2 a
  // green glow visible where component 0's own opacity is 0 (from 5), label 3 without functions.
  vtkSmartPointer<vtkImageData> labels = MakeLabels();
  s.Camera(false);
  for (int count : { 2, 4 })
  {
    s.Mapper->SetInputData(MakeComponents(count));
    SetUpMode(s, Modes[0], count, true);
    s.Mapper->SetBlendMode(vtkVolumeMapper::COMPOSITE_BLEND);
    s.Mapper->SetMaskInput(nullptr);
    vtkSmartPointer<vtkImageData> plain = s.Shot();
    LabelFunctions(s.Property, 1, 1.0, 0.2, 0.1, 0.6, 0.0);
    LabelFunctions(s.Property, 2, 0.1, 1.0, 0.2, 0.2, 5.0);
    s.Mapper->SetMaskInput(labels);
    s.Mapper->SetMaskTypeToLabelMap();
    for (bool smooth : { true, false })
    {
      s.Mapper->SetSmoothLabelBoundaries(smooth);
      for (double factor : { 1.0, 0.5 })
      {
        s.Mapper->SetMaskBlendFactor(static_cast<float>(factor));
        const std::string at = std::to_string(count) + " independent, label map, factor " +
          (factor == 1.0 ? "1" : "0.5") + (smooth ? ", sub-voxel" : ", nearest");
        vtkSmartPointer<vtkImageData> labelled = s.Compare(at);
        const double change = Difference(labelled, plain);
        MEDVIS_CHECK_MSG(change > 0.02, at << ": the labels change the picture by " << change);
        s.Mapper->EmptySpaceSkippingOff();
        vtkSmartPointer<vtkImageData> unskipped = s.Shot();
        s.Mapper->EmptySpaceSkippingOn();
        MEDVIS_CHECK_MSG(Difference(labelled, unskipped) == 0.0,
          at << ": skipping on and off differ by " << Difference(labelled, unskipped));
      }
    }
    // Window overrides reach the label rows: component 0's window narrowed, a colour above it.
    s.Mapper->SetMaskBlendFactor(1.0f);
    s.Mapper->SetWindow(0, 10.0, 70.0);
    s.Mapper->SetAboveWindowColor(0.2, 0.4, 1.0);
    s.Compare(std::to_string(count) + " independent, label map, window 10..70, above colour");
    s.Mapper->ClearAboveWindowColor();
    s.Mapper->SetWindow(0, 0.0, 100.0);
    s.Mapper->SetMaskInput(nullptr);
    s.FreshProperty();
  }
}

// A 2D transfer function over component 0's value and |gradient|: colour from blue to white
// with the gradient, opacity from 30% of the value axis, more at strong gradients.
vtkSmartPointer<vtkImageData> MakeTable2D()
{
  const int nx = 32, ny = 12;
  auto table = vtkSmartPointer<vtkImageData>::New();
  table->SetDimensions(nx, ny, 1);
  table->AllocateScalars(VTK_FLOAT, 4);
  float* texels = static_cast<float*>(table->GetScalarPointer());
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
    {
      const double x = i / (nx - 1.0), y = j / (ny - 1.0);
      float* t = texels + 4 * (j * nx + i);
      t[0] = static_cast<float>((0.3 + 0.7 * x) * (0.2 + 0.8 * y));
      t[1] = static_cast<float>((0.3 + 0.7 * x) * (0.4 + 0.6 * y));
      t[2] = static_cast<float>(0.3 + 0.7 * x);
      t[3] = static_cast<float>(0.4 * std::max(0.0, (x - 0.3) / 0.7) * (0.25 + 0.75 * y));
    }
  return table;
}

// Skipping (and the proxy) on = off for the scene as set up; returns the leaps with skipping on.
vtkIdType CheckLabelSkipping(Scene& s, vtkImageData* labelled, const std::string& at)
{
  s.Mapper->EmptySpaceSkippingOff();
  vtkSmartPointer<vtkImageData> unskipped = s.Shot();
  s.Mapper->EmptySpaceSkippingOn();
  s.Mapper->ProxyGeometryOff();
  vtkSmartPointer<vtkImageData> noProxy = s.Shot();
  s.Mapper->ProxyGeometryOn();
  s.Mapper->WorkCountingOn();
  vtkSmartPointer<vtkImageData> counted = s.Shot();
  const vtkIdType leaps = s.Mapper->GetLastWorkCount(vtkMedVisRaycastMapper::WORK_BRICKS_LEAPT);
  s.Mapper->WorkCountingOff();
  const double dSkip = Difference(labelled, unskipped), dProxy = Difference(labelled, noProxy),
               dCount = Difference(labelled, counted);
  MEDVIS_CHECK_MSG(dSkip == 0.0 && dProxy == 0.0 && dCount == 0.0,
    at << ": skipping on / off differ by " << dSkip << ", proxy on / off by " << dProxy
       << ", counted / not by " << dCount);
  return leaps;
}

// Label maps over dependent components, label gradient opacity over several components and
// label-aware skipping (-group labels; vtkMedVisMask.h).
void LabelsOverComponents()
{
  Scene s;
  vtkSmartPointer<vtkImageData> labels = MakeLabels();
  s.Camera(false);
  // Dependent components: label 1 red and denser (colour and opacity), label 2 a green glow
  // visible where the property's opacity is 0 (2 components: both functions; 4 components: its
  // opacity only, so that it keeps the direct RGB), label 3 without functions.
  for (int count : { 2, 4 })
  {
    s.Mapper->SetInputData(MakeComponents(count));
    SetUpMode(s, Modes[0], count, false);
    s.Mapper->SetBlendMode(vtkVolumeMapper::COMPOSITE_BLEND);
    s.Mapper->SetMaskInput(nullptr);
    vtkSmartPointer<vtkImageData> plain = s.Shot();
    LabelFunctions(s.Property, 1, 1.0, 0.2, 0.1, 0.6, 0.0);
    if (count == 2)
    {
      LabelFunctions(s.Property, 2, 0.1, 1.0, 0.2, 0.2, 5.0);
    }
    else
    {
      vtkNew<vtkPiecewiseFunction> glow;
      glow->AddPoint(5.0, 0.0);
      glow->AddPoint(60.0, 0.2);
      glow->AddPoint(100.0, 0.2);
      s.Property->SetLabelScalarOpacity(2, glow);
    }
    s.Mapper->SetMaskInput(labels);
    s.Mapper->SetMaskTypeToLabelMap();
    // (Sub-voxel boundaries at both factors, nearest at 1: the label rule is the one of
    // independent components, held to the reference there in full.)
    for (bool smooth : { true, false })
    {
      s.Mapper->SetSmoothLabelBoundaries(smooth);
      for (double factor : { 1.0, 0.5 })
      {
        if (!smooth && factor != 1.0)
        {
          continue;
        }
        s.Mapper->SetMaskBlendFactor(static_cast<float>(factor));
        const std::string at = std::to_string(count) + " dependent, label map, factor " +
          (factor == 1.0 ? "1" : "0.5") + (smooth ? ", sub-voxel" : ", nearest");
        vtkSmartPointer<vtkImageData> labelled = s.Compare(at);
        const double change = Difference(labelled, plain);
        MEDVIS_CHECK_MSG(change > 0.02, at << ": the labels change the picture by " << change);
        CheckLabelSkipping(s, labelled, at);
      }
    }
    // Window overrides reach the label rows (the opacity component's window narrowed, a colour
    // above it).
    s.Mapper->SetMaskBlendFactor(1.0f);
    s.Mapper->SetWindow(count - 1, 10.0, 70.0);
    s.Mapper->SetAboveWindowColor(0.2, 0.4, 1.0);
    vtkSmartPointer<vtkImageData> windowed =
      s.Compare(std::to_string(count) + " dependent, label map, window 10..70, above colour");
    CheckLabelSkipping(s, windowed, std::to_string(count) + " dependent, window");
    s.Mapper->ClearAboveWindowColor();
    s.Mapper->SetWindow(count - 1, 0.0, 100.0);
    s.Mapper->SetSmoothLabelBoundaries(true);
    s.Mapper->SetMaskInput(nullptr);
    s.FreshProperty();
  }

  // Label gradient opacity over several components: label 1 fades where component 0's (the
  // opacity component's) gradient is small, label 2 where it is large; with and without the
  // property's own gradient opacity of index 0 (the label component's, and label 0's); the
  // first at factor 1, the second at 0.5 (each part of the mix its own).
  for (bool independent : { true, false })
  {
    for (int count : { 2, 4 })
    {
      for (bool propertyGO : { false, true })
      {
        s.Mapper->SetInputData(MakeComponents(count));
        SetUpMode(s, Modes[0], count, independent);
        s.Mapper->SetBlendMode(vtkVolumeMapper::COMPOSITE_BLEND);
        s.Mapper->SetMaskInput(nullptr);
        LabelFunctions(s.Property, 1, 1.0, 0.2, 0.1, 0.6, 0.0);
        LabelFunctions(s.Property, 2, 0.1, 1.0, 0.2, 0.4, 5.0);
        vtkSmartPointer<vtkImageData> noGO;
        s.Mapper->SetMaskInput(labels);
        s.Mapper->SetMaskTypeToLabelMap();
        s.Mapper->SetMaskBlendFactor(1.0f);
        noGO = s.Shot();
        vtkNew<vtkPiecewiseFunction> rises, falls, property;
        rises->AddPoint(0.0, 0.0);
        rises->AddPoint(12.0, 1.0);
        falls->AddPoint(0.0, 1.0);
        falls->AddPoint(15.0, 0.1);
        property->AddPoint(0.0, 0.2);
        property->AddPoint(20.0, 1.0);
        s.Property->SetLabelGradientOpacity(1, rises);
        s.Property->SetLabelGradientOpacity(2, falls);
        if (propertyGO)
        {
          s.Property->SetGradientOpacity(0, property);
        }
        {
          const double factor = propertyGO ? 0.5 : 1.0;
          s.Mapper->SetMaskBlendFactor(static_cast<float>(factor));
          const std::string at = std::to_string(count) +
            (independent ? " independent" : " dependent") + ", label gradient opacity" +
            (propertyGO ? " + property's" : "") + ", factor " + (factor == 1.0 ? "1" : "0.5");
          vtkSmartPointer<vtkImageData> labelled = s.Compare(at);
          if (factor == 1.0)
          {
            const double change = Difference(labelled, noGO);
            MEDVIS_CHECK_MSG(
              change > 0.02, at << ": the gradient opacity changes the picture by " << change);
          }
          CheckLabelSkipping(s, labelled, at);
        }
        s.Mapper->SetMaskInput(nullptr);
        s.Mapper->SetMaskBlendFactor(1.0f);
        s.FreshProperty();
      }
    }
  }

  // Label-aware leaping: label 2 (the slab z > 0.6) hidden (opacity 0) over dependent
  // components, whose opacity component is visible there without labels: the bricks inside the
  // slab hold label 2 alone and are leapt, the picture is the one without skipping.
  for (int count : { 2, 4 })
  {
    s.Mapper->SetInputData(MakeComponents(count));
    SetUpMode(s, Modes[0], count, false);
    s.Mapper->SetBlendMode(vtkVolumeMapper::COMPOSITE_BLEND);
    LabelFunctions(s.Property, 1, 1.0, 0.2, 0.1, 0.6, 0.0);
    vtkNew<vtkPiecewiseFunction> hidden;
    hidden->AddPoint(0.0, 0.0);
    hidden->AddPoint(100.0, 0.0);
    s.Property->SetLabelScalarOpacity(2, hidden);
    s.Mapper->SetMaskInput(labels);
    s.Mapper->SetMaskTypeToLabelMap();
    const std::string at = std::to_string(count) + " dependent, label 2 hidden";
    vtkSmartPointer<vtkImageData> labelled = s.Compare(at);
    const vtkIdType leaps = CheckLabelSkipping(s, labelled, at);
    std::printf("%-52s leaps %lld\n", at.c_str(), static_cast<long long>(leaps));
    MEDVIS_CHECK_MSG(leaps > 0, at << ": no brick leapt (" << leaps << ")");
    s.Mapper->SetMaskInput(nullptr);
    s.FreshProperty();
  }

  // A label visible where the property's functions are not (dependent, opacity only above 90
  // of 100, label 2 from 5): the brick proxy counts the label rows into row 0's visibility, so
  // the slab's bricks stay in it (proxy on = off), and leaping reads their label sets.
  {
    s.Mapper->SetInputData(MakeComponents(2));
    SetUpMode(s, Modes[0], 2, false);
    vtkNew<vtkPiecewiseFunction> high;
    high->AddPoint(0.0, 0.0);
    high->AddPoint(90.0, 0.0);
    high->AddPoint(100.0, 0.3);
    s.Property->SetScalarOpacity(high);
    s.Mapper->SetBlendMode(vtkVolumeMapper::COMPOSITE_BLEND);
    s.Mapper->SetMaskInput(nullptr);
    vtkSmartPointer<vtkImageData> plain = s.Shot();
    LabelFunctions(s.Property, 2, 0.1, 1.0, 0.2, 0.3, 5.0);
    s.Mapper->SetMaskInput(labels);
    s.Mapper->SetMaskTypeToLabelMap();
    const std::string at = "2 dependent, label visible where the property is not";
    vtkSmartPointer<vtkImageData> labelled = s.Compare(at);
    MEDVIS_CHECK_MSG(Difference(labelled, plain) > 0.1,
      at << ": the label changes the picture by " << Difference(labelled, plain));
    CheckLabelSkipping(s, labelled, at);
    s.Mapper->SetMaskInput(nullptr);
    s.FreshProperty();
  }

  // Label maps with a 2D transfer function (one component, composite; vtkMedVisMask.h): label 1
  // with both functions, label 2 with its opacity only (the table's colour), label 3 with none
  // (the table's), at factors 1 and 0.5, and with label gradient opacity (which changes the
  // picture); over two components refused with a clear error, nothing drawn (and so in the
  // reference).
  s.Mapper->SetInputData(MakeComponents(1));
  vtkSmartPointer<vtkImageData> withoutGO;
  for (bool labelGO : { false, true })
  {
    SetUpMode(s, Modes[0], 1, true);
    s.Property->SetTransferFunction2D(MakeTable2D());
    s.Property->SetTransferFunctionMode(vtkVolumeProperty::TF_2D);
    s.Mapper->SetBlendMode(vtkVolumeMapper::COMPOSITE_BLEND);
    s.Mapper->SetMaskInput(nullptr);
    vtkSmartPointer<vtkImageData> plain = s.Shot();
    LabelFunctions(s.Property, 1, 1.0, 0.2, 0.1, 0.6, 0.0);
    vtkNew<vtkPiecewiseFunction> glow, rises;
    glow->AddPoint(5.0, 0.0);
    glow->AddPoint(60.0, 0.3);
    glow->AddPoint(100.0, 0.3);
    s.Property->SetLabelScalarOpacity(2, glow);
    if (labelGO)
    {
      rises->AddPoint(0.0, 0.0); // (|g| is about 10 over the ball: a factor near 1/4)
      rises->AddPoint(40.0, 1.0);
      s.Property->SetLabelGradientOpacity(1, rises);
      s.Property->SetLabelGradientOpacity(2, rises);
    }
    s.Mapper->SetMaskInput(labels);
    s.Mapper->SetMaskTypeToLabelMap();
    for (double factor : { 1.0, 0.5 })
    {
      if (labelGO && factor != 1.0)
      {
        continue;
      }
      s.Mapper->SetMaskBlendFactor(static_cast<float>(factor));
      const std::string at = std::string("1 component, 2D table, label map") +
        (labelGO ? ", label gradient opacity" : "") + ", factor " + (factor == 1.0 ? "1" : "0.5");
      vtkSmartPointer<vtkImageData> labelled = s.Compare(at);
      const double change = Difference(labelled, plain);
      MEDVIS_CHECK_MSG(change > 0.02, at << ": the labels change the picture by " << change);
      if (factor == 1.0 && !labelGO)
      {
        withoutGO = labelled;
      }
      else if (factor == 1.0 && withoutGO)
      {
        const double go = Difference(labelled, withoutGO);
        MEDVIS_CHECK_MSG(go > 0.02, at << ": the gradient opacity changes the picture by " << go);
      }
    }
    s.Mapper->SetMaskBlendFactor(1.0f);
    s.Mapper->SetMaskInput(nullptr);
    s.FreshProperty();
  }
  {
    s.Mapper->SetInputData(MakeComponents(2));
    SetUpMode(s, Modes[0], 2, true);
    s.Property->SetTransferFunction2D(0, MakeTable2D());
    s.Property->SetTransferFunction2D(1, MakeTable2D());
    s.Property->SetTransferFunctionMode(vtkVolumeProperty::TF_2D);
    LabelFunctions(s.Property, 1, 1.0, 0.2, 0.1, 0.6, 0.0);
    s.Mapper->SetMaskInput(labels);
    s.Mapper->SetMaskTypeToLabelMap();
    const char* what = "label map with 2D tables over 2 components";
    s.Observer->Reset();
    s.Window->Render();
    MEDVIS_CHECK_MSG(!s.Mapper->GetLastRenderDrew(), what << ": drew");
    MEDVIS_CHECK_MSG(glGetError() == GL_NO_ERROR, what << ": GL error");
    MEDVIS_CHECK_MSG(s.Observer->Errors == 1 &&
        s.Observer->LastError.find("supported with one component") != std::string::npos,
      what << ": " << s.Observer->Errors << " errors, last " << s.Observer->LastError);
    vtkNew<vtkMedVisReferenceRaycaster> reference;
    vtkNew<medvistest::ErrorObserver> referenceObserver;
    referenceObserver->Watch(reference);
    reference->SetRenderer(s.Renderer);
    reference->SetVolume(s.Volume);
    MEDVIS_CHECK_MSG(
      !reference->Render() && referenceObserver->Errors == 1, what << ": the reference rendered");
    s.Mapper->SetMaskInput(nullptr);
    s.FreshProperty();
  }
}
}

int TestMedVisRaycastMaskComponents(int argc, char* argv[])
{
  std::string group;
  for (int i = 1; i + 1 < argc; ++i)
  {
    if (std::strcmp(argv[i], "-group") == 0)
    {
      group = argv[i + 1];
    }
  }
  if (group.empty())
  {
    MasksAndIndependentLabels();
  }
  else if (group == "labels")
  {
    LabelsOverComponents();
  }
  else
  {
    std::fprintf(stderr, "ERROR: no group named '%s'\n", group.c_str());
    return EXIT_FAILURE;
  }
  std::printf("%d checks, %d failure(s)\n", medvistest::Checks(), failures);
  return failures == 0 && medvistest::Checks() > 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}

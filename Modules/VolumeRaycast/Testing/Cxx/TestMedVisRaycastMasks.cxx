// Masks and label maps (issue 15 item 2): every mode held to the reference raycaster with the
// stress suite's bounds (RMSE 1.5, max 12, in 8-bit steps): binary masks with blend factors 0,
// 0.5 and 1; a label map of four labels, one hidden, one cut by a clip plane, blended at 1 and
// 0.5, nearest (VTK's) and sub-voxel boundaries, under several cameras; a mask on its own finer
// grid. Then: skipping on and off give the same picture (labels visible where the property's
// functions are transparent); what changes cost (window: nothing; a label function: one table);
// labels far apart in value (3 and 200, 16-bit 3 and 40000: the smooth vote's gathered corners)
// and more distinct brick label sets than vtkMedVisLabelBricks has rows for; bad input: a clear
// error and nothing drawn, or the documented fallback.
#include "MedVisTestHelpers.h"

#include "Private/vtkMedVisOpenGL.h"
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
#include <functional>

namespace
{
constexpr int N = 32; // voxels per axis of the volume, spacing 1, origin 0

// A smooth field: 1000 at the centre falling off as a Gaussian.
vtkSmartPointer<vtkImageData> Field()
{
  vtkNew<vtkImageData> image;
  image->SetDimensions(N, N, N);
  vtkNew<vtkFloatArray> v;
  v->SetNumberOfTuples(static_cast<vtkIdType>(N) * N * N);
  const double c = 0.5 * (N - 1), sigma = 0.4 * N;
  for (int k = 0; k < N; ++k)
    for (int j = 0; j < N; ++j)
      for (int i = 0; i < N; ++i)
      {
        const double r2 = (i - c) * (i - c) + (j - c) * (j - c) + (k - c) * (k - c);
        v->SetValue((static_cast<vtkIdType>(k) * N + j) * N + i,
          static_cast<float>(1000.0 * std::exp(-r2 / (2.0 * sigma * sigma))));
      }
  image->GetPointData()->SetScalars(v);
  return image;
}

// Labels on a grid of `n` points spanning the volume's box [0, N-1]^3: 1 a ball, 2 the slab
// x > 0.62, 3 the slab z < 0.3, 4 a small ball (hidden by its opacity), 0 elsewhere; positions
// as fractions of the box. `binary`: 255 wherever a label is.
vtkSmartPointer<vtkImageData> Labels(int n, bool binary = false, int extraLabel = 0)
{
  vtkNew<vtkImageData> image;
  image->SetDimensions(n, n, n);
  const double spacing = (N - 1.0) / (n - 1.0);
  image->SetSpacing(spacing, spacing, spacing);
  vtkNew<vtkUnsignedCharArray> v;
  v->SetNumberOfTuples(static_cast<vtkIdType>(n) * n * n);
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
      {
        const double x = i / (n - 1.0), y = j / (n - 1.0), z = k / (n - 1.0);
        auto in = [&](double cx, double cy, double cz, double r)
        { return (x - cx) * (x - cx) + (y - cy) * (y - cy) + (z - cz) * (z - cz) < r * r; };
        int label = 0;
        if (in(0.4, 0.45, 0.55, 0.22))
          label = 1;
        else if (x > 0.62)
          label = 2;
        else if (z < 0.3)
          label = 3;
        if (in(0.45, 0.7, 0.55, 0.12))
          label = 4;
        if (extraLabel && in(0.2, 0.8, 0.8, 0.1))
          label = extraLabel;
        v->SetValue((static_cast<vtkIdType>(k) * n + j) * n + i,
          static_cast<unsigned char>(binary ? (label ? 255 : 0) : label));
      }
  image->GetPointData()->SetScalars(v);
  return image;
}

void LabelFunctions(
  vtkVolumeProperty* property, int label, double r, double g, double b, double opacity, double from)
{
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(0.0, 0.3 * r, 0.3 * g, 0.3 * b);
  color->AddRGBPoint(1000.0, r, g, b);
  vtkNew<vtkPiecewiseFunction> alpha;
  alpha->AddPoint(from, 0.0);
  alpha->AddPoint(std::max(from + 1.0, 600.0), opacity);
  alpha->AddPoint(1000.0, opacity);
  property->SetLabelColor(label, color);
  property->SetLabelScalarOpacity(label, alpha);
}

struct Scene
{
  vtkNew<vtkMedVisRaycastMapper> Mapper;
  vtkNew<vtkVolumeProperty> Property;
  medvistest::VolumeScene View{ Mapper, Property, 64, 64 };
  vtkNew<medvistest::ErrorObserver> Observer;
  vtkSmartPointer<vtkImageData> Volume = Field();

  Scene()
  {
    this->Mapper->SetInputData(this->Volume);
    this->Mapper->AutoAdjustSampleDistancesOff();
    // An eighth of a voxel: label boundaries are discontinuities of the opacity, where the
    // mapper's trapezoidal steps err by about a step's optical depth (a quarter voxel gave up to
    // 14 8-bit steps on one pixel of the cut label ball, this case's definition error is below).
    this->Mapper->SetSampleDistance(0.125);
    vtkNew<vtkColorTransferFunction> gray;
    gray->AddRGBPoint(0.0, 0.0, 0.0, 0.0);
    gray->AddRGBPoint(1000.0, 1.0, 1.0, 1.0);
    vtkNew<vtkPiecewiseFunction> alpha;
    alpha->AddPoint(0.0, 0.0);
    alpha->AddPoint(300.0, 0.0);
    alpha->AddPoint(1000.0, 0.08);
    this->Property->SetColor(gray);
    this->Property->SetScalarOpacity(alpha);
    this->Property->SetInterpolationTypeToLinear();
    this->Property->ShadeOff();
    LabelFunctions(this->Property, 1, 1.0, 0.2, 0.1, 0.5, 0.0);
    LabelFunctions(this->Property, 2, 0.1, 1.0, 0.2, 0.15, 100.0);
    LabelFunctions(this->Property, 3, 0.2, 0.3, 1.0, 0.3, 0.0);
    LabelFunctions(this->Property, 4, 1.0, 1.0, 0.0, 0.0, 0.0); // hidden
    this->Observer->Watch(this->Mapper);
    this->Camera(0.6, -0.5, 0.4);
  }

  void Camera(double x, double y, double z)
  {
    vtkCamera* camera = this->View.Renderer->GetActiveCamera();
    camera->SetFocalPoint(0, 0, 0);
    camera->SetPosition(x, y, z);
    camera->SetViewUp(
      std::abs(z) > 0.9 ? 0 : 0, std::abs(z) > 0.9 ? 1 : 0, std::abs(z) > 0.9 ? 0 : 1);
    this->View.Renderer->ResetCamera();
  }

  vtkSmartPointer<vtkImageData> Shot()
  {
    this->View.Window->Render();
    return medvistest::Capture(this->View.Window);
  }

  // The mapper against the reference with the stress suite's bounds.
  void Compare(const char* name, double maxRMSE = 1.5, double maxError = 12.0)
  {
    this->Observer->Reset();
    vtkSmartPointer<vtkImageData> shot = this->Shot();
    const bool drew = this->Mapper->GetLastRenderDrew();
    const bool glError = glGetError() != GL_NO_ERROR;
    vtkNew<vtkMedVisReferenceRaycaster> reference;
    reference->SetRenderer(this->View.Renderer);
    reference->SetVolume(this->View.Volume);
    reference->SetSize(64, 64);
    const bool referenced = reference->Render();
    vtkNew<vtkMedVisImageMetrics> metrics;
    const bool compared = referenced && metrics->Compare(shot, reference->GetOutput());
    const double rmse = metrics->GetRMSE() * 255.0, maxErr = metrics->GetMaximumError() * 255.0;
    std::printf("%-34s rmse %6.3f/%g max %6.2f/%g footprint %lld\n", name, rmse, maxRMSE, maxErr,
      maxError, static_cast<long long>(metrics->GetNumberOfFootprintPixels()));
    MEDVIS_CHECK_MSG(drew && compared && !glError && this->Observer->Errors == 0 &&
        metrics->GetNumberOfFootprintPixels() > 200 && rmse <= maxRMSE && maxErr <= maxError,
      name << ": drew " << drew << " compared " << compared << " GL error " << glError << " errors "
           << this->Observer->Errors << " (" << this->Observer->LastError << ") rmse " << rmse
           << " max " << maxErr);
  }
};
}

int TestMedVisRaycastMasks(int, char*[])
{
  // ---- API defaults (VTK's) ---------------------------------------------------------------------
  {
    vtkNew<vtkMedVisRaycastMapper> m;
    CHECK(m->GetMaskInput() == nullptr);
    CHECK(m->GetMaskType() == vtkMedVisRaycastMapper::LabelMapMaskType);
    CHECK(m->GetMaskBlendFactor() == 1.0f);
    CHECK(m->GetSmoothLabelBoundaries());
    m->SetMaskTypeToBinary();
    CHECK(m->GetMaskType() == vtkMedVisRaycastMapper::BinaryMaskType);
    m->SetMaskBlendFactor(3.0f);
    CHECK(m->GetMaskBlendFactor() == 1.0f);
  }

  Scene s;
  vtkSmartPointer<vtkImageData> labels = Labels(N);
  vtkSmartPointer<vtkImageData> binary = Labels(N, true);

  // ---- Binary masks, blend factors 0, 0.5, 1 ----------------------------------------------------
  s.Mapper->SetMaskTypeToBinary();
  s.Mapper->SetMaskInput(binary);
  vtkSmartPointer<vtkImageData> byFactor[3];
  const float factors[3] = { 0.0f, 0.5f, 1.0f };
  for (int f = 0; f < 3; ++f)
  {
    s.Mapper->SetMaskBlendFactor(factors[f]);
    char name[64];
    std::snprintf(name, sizeof(name), "binary, factor %.1f", factors[f]);
    s.Compare(name);
    byFactor[f] = s.Shot();
  }
  CHECK(medvistest::MaxDifference(byFactor[0], byFactor[2]) > 0.1); // the mask does something
  s.Mapper->SmoothLabelBoundariesOff();
  s.Compare("binary, factor 1, nearest");
  s.Mapper->SmoothLabelBoundariesOn();

  // ---- Label map: 4 labels (4 hidden), factor 1 and 0.5, one label cut by a clip plane --------
  s.Mapper->SetMaskTypeToLabelMap();
  s.Mapper->SetMaskInput(labels);
  s.Mapper->SetMaskBlendFactor(1.0f);
  s.Compare("labels, factor 1");
  vtkSmartPointer<vtkImageData> plain = s.Shot();
  s.Mapper->SetMaskBlendFactor(0.5f);
  s.Compare("labels, factor 0.5");
  s.Mapper->SetMaskBlendFactor(1.0f);
  s.Mapper->SmoothLabelBoundariesOff();
  s.Compare("labels, nearest (VTK's)");
  vtkSmartPointer<vtkImageData> nearest = s.Shot();
  s.Mapper->SmoothLabelBoundariesOn();
  CHECK(medvistest::MaxDifference(plain, nearest) > 0.02); // the boundaries do differ
  vtkNew<vtkPlane> plane;                                  // through label 1's ball
  plane->SetOrigin(0.4 * (N - 1), 0.0, 0.0);
  plane->SetNormal(-1.0, 0.2, 0.1);
  s.Mapper->AddClippingPlane(plane);
  s.Compare("labels, clip plane through label 1");
  s.Mapper->SetClippingModeToCutAway();
  s.Compare("labels, cut-away");
  s.Mapper->SetClippingModeToKeep();
  s.Mapper->RemoveAllClippingPlanes();

  // ---- Label boundaries under several cameras (axis-parallel included) -------------------------
  const double cameras[4][3] = { { 1, 0, 0 }, { 0, 0, 1 }, { -0.3, 0.8, -0.5 }, { 0.7, 0.7, 0.1 } };
  for (const auto& c : cameras)
  {
    s.Camera(c[0], c[1], c[2]);
    char name[64];
    std::snprintf(name, sizeof(name), "labels, camera (%.1f, %.1f, %.1f)", c[0], c[1], c[2]);
    s.Compare(name);
  }
  s.Camera(0.6, -0.5, 0.4);

  // ---- A mask on its own, finer grid over the same box ------------------------------------------
  s.Mapper->SetMaskInput(Labels(2 * N - 1));
  s.Compare("labels on a 2x finer grid");
  s.Mapper->SetMaskInput(Labels(N / 2 + 1));
  s.Compare("labels on a 2x coarser grid");
  s.Mapper->SetMaskInput(labels);

  // ---- A rotated, moved vtkVolume and images whose extents do not start at 0: the labels stay
  // in the volume's frame --------------------------------------------------------------------
  {
    vtkNew<vtkImageData> offsetVolume, offsetLabels;
    offsetVolume->DeepCopy(s.Volume);
    offsetLabels->DeepCopy(labels);
    for (vtkImageData* image : { offsetVolume.GetPointer(), offsetLabels.GetPointer() })
    {
      image->SetExtent(10, 10 + N - 1, -5, -5 + N - 1, 3, 3 + N - 1);
      image->SetOrigin(-10.0, 5.0, -3.0); // the same points in space as before
    }
    s.Mapper->SetInputData(offsetVolume);
    s.Mapper->SetMaskInput(offsetLabels);
    s.View.Volume->SetOrientation(20.0, 35.0, -10.0);
    s.View.Volume->SetPosition(4.0, -3.0, 2.0);
    s.View.Renderer->ResetCamera();
    s.Compare("labels, rotated volume, offset extents");
    s.View.Volume->SetOrientation(0.0, 0.0, 0.0);
    s.View.Volume->SetPosition(0.0, 0.0, 0.0);
    s.Mapper->SetInputData(s.Volume);
    s.Mapper->SetMaskInput(labels);
    s.Camera(0.6, -0.5, 0.4);
  }

  // ---- Skipping on / off: the same picture (label 2 is visible from 100 where the property's
  // functions are transparent up to 300: bricks there must not be leapt) ----------------------
  {
    vtkSmartPointer<vtkImageData> on = s.Shot();
    CHECK(s.Mapper->GetLastBrickSize() > 0);
    s.Mapper->EmptySpaceSkippingOff();
    vtkSmartPointer<vtkImageData> off = s.Shot();
    s.Mapper->EmptySpaceSkippingOn();
    // Label-aware leaping: with the property's functions transparent everywhere and only label
    // 1's ball in the mask (visible from the lowest values), a union of the labels' visibility
    // would keep every brick; the bricks holding only label 0 are leapt, and the picture is the
    // full march's.
    vtkNew<vtkImageData> ball;
    ball->DeepCopy(labels);
    vtkDataArray* b = ball->GetPointData()->GetScalars();
    for (vtkIdType i = 0; i < b->GetNumberOfTuples(); ++i)
    {
      b->SetComponent(i, 0, b->GetComponent(i, 0) == 1 ? 1 : 0);
    }
    vtkNew<vtkPiecewiseFunction> transparent;
    transparent->AddPoint(0.0, 0.0);
    transparent->AddPoint(1000.0, 0.0);
    vtkSmartPointer<vtkPiecewiseFunction> opacity = s.Property->GetScalarOpacity();
    s.Property->SetScalarOpacity(transparent);
    s.Mapper->SetMaskInput(ball);
    s.Mapper->WorkCountingOn();
    vtkSmartPointer<vtkImageData> leaping = s.Shot();
    const vtkIdType visited =
      s.Mapper->GetLastWorkCount(vtkMedVisRaycastMapper::WORK_BRICKS_VISITED);
    const vtkIdType leapt = s.Mapper->GetLastWorkCount(vtkMedVisRaycastMapper::WORK_BRICKS_LEAPT);
    s.Mapper->WorkCountingOff();
    s.Mapper->EmptySpaceSkippingOff();
    vtkSmartPointer<vtkImageData> marching = s.Shot();
    s.Mapper->EmptySpaceSkippingOn();
    std::printf("label-aware leaping: %lld of %lld brick look-ups leapt, max difference %g\n",
      static_cast<long long>(leapt), static_cast<long long>(visited),
      medvistest::MaxDifference(leaping, marching));
    CHECK(visited > 0 && leapt > visited / 4);
    CHECK(medvistest::MaxDifference(leaping, marching) == 0.0 &&
      medvistest::MaxDifference(leaping, on) > 0.05); // (a different scene indeed)
    s.Property->SetScalarOpacity(opacity);
    s.Mapper->SetMaskInput(labels);
    const double d = medvistest::MaxDifference(on, off);
    std::printf("skipping on vs off: max difference %g\n", d);
    CHECK(d == 0.0);
    s.Mapper->ProxyGeometryOff();
    CHECK(medvistest::MaxDifference(on, s.Shot()) == 0.0);
    s.Mapper->ProxyGeometryOn();
  }

  // ---- What changes cost ------------------------------------------------------------------------
  {
    s.Shot();
    const vtkIdType builds = s.Mapper->GetShaderBuildCount();
    const vtkIdType volumes = s.Mapper->GetVolumeUploadCount();
    const vtkIdType masks = s.Mapper->GetMaskUploadCount();
    const vtkIdType tables = s.Mapper->GetTransferFunctionUploadCount();
    s.Mapper->SetWindow(100.0, 900.0);
    s.Shot();
    s.Mapper->SetWindow(0.0, 700.0);
    s.Shot();
    CHECK(s.Mapper->GetTransferFunctionUploadCount() == tables);
    CHECK(s.Mapper->GetMaskUploadCount() == masks);
    CHECK(s.Mapper->GetShaderBuildCount() == builds);
    s.Compare("labels, window [0, 700]");
    s.Mapper->ResetWindow();
    s.Property->GetLabelScalarOpacity(1)->AddPoint(500.0, 0.9);
    s.Shot();
    std::printf("label function change: tables +%lld, masks +%lld, volumes +%lld, builds +%lld\n",
      static_cast<long long>(s.Mapper->GetTransferFunctionUploadCount() - tables),
      static_cast<long long>(s.Mapper->GetMaskUploadCount() - masks),
      static_cast<long long>(s.Mapper->GetVolumeUploadCount() - volumes),
      static_cast<long long>(s.Mapper->GetShaderBuildCount() - builds));
    CHECK(s.Mapper->GetMaskUploadCount() == masks);
    CHECK(s.Mapper->GetVolumeUploadCount() == volumes);
    CHECK(s.Mapper->GetShaderBuildCount() == builds);
    CHECK(s.Mapper->GetTransferFunctionUploadCount() > tables);
    s.Compare("labels, label 1 function changed");
  }

  // ---- 16-bit labels (unsigned and signed): the same picture as 8-bit; the GPU memory holds
  // the mask's voxel bytes, twice with smooth boundaries (each texel a z pair,
  // vtkMedVisMaskTexture), and the label table (5 rows of 4096 RGBA floats) -------------------
  {
    CHECK(s.Mapper->GetSmoothLabelBoundaries());
    vtkSmartPointer<vtkImageData> eight = s.Shot();
    const vtkIdType bytes8 = s.Mapper->GetGPUMemoryBytes();
    // Nearest boundaries keep the mask's own bytes (no pairs): N^3 less.
    s.Mapper->SmoothLabelBoundariesOff();
    s.Shot();
    MEDVIS_CHECK_MSG(s.Mapper->GetGPUMemoryBytes() == bytes8 - static_cast<vtkIdType>(N) * N * N,
      "8-bit labels, nearest: memory " << s.Mapper->GetGPUMemoryBytes() << " against " << bytes8
                                       << " with smooth boundaries");
    s.Mapper->SmoothLabelBoundariesOn();
    for (int type : { VTK_UNSIGNED_SHORT, VTK_SHORT })
    {
      vtkNew<vtkImageData> wide;
      wide->SetDimensions(N, N, N);
      wide->AllocateScalars(type, 1);
      for (vtkIdType i = 0; i < static_cast<vtkIdType>(N) * N * N; ++i)
      {
        wide->GetPointData()->GetScalars()->SetComponent(
          i, 0, labels->GetPointData()->GetScalars()->GetComponent(i, 0));
      }
      s.Mapper->SetMaskInput(wide);
      vtkSmartPointer<vtkImageData> sixteen = s.Shot();
      MEDVIS_CHECK_MSG(s.Mapper->GetLastRenderDrew() &&
          medvistest::MaxDifference(eight, sixteen) == 0.0 &&
          s.Mapper->GetGPUMemoryBytes() == bytes8 + 2 * static_cast<vtkIdType>(N) * N * N,
        "16-bit labels of type " << type << ": memory " << s.Mapper->GetGPUMemoryBytes()
                                 << " against " << bytes8 << " with 8-bit labels");
    }
    // (Viewport buffers aside: the brick proxy's target depends on what the frame skips.)
    auto volumeBytes = [&]
    { return s.Mapper->GetGPUMemoryBytes() - s.Mapper->GetViewportBufferBytes(); };
    s.Mapper->SetMaskInput(nullptr); // removing the mask frees its texture and table
    s.Shot();
    const vtkIdType none = volumeBytes();
    s.Mapper->SetMaskInput(labels);
    s.Shot();
    std::printf("GPU bytes (viewport buffers aside): %lld without the mask, %lld with it\n",
      static_cast<long long>(none), static_cast<long long>(volumeBytes()));
    // (Plus the bricks' label sets and the labels' visibility prefixes, 32 rows of 4096 floats.)
    CHECK(volumeBytes() >=
      none + 2 * static_cast<vtkIdType>(N) * N * N + 5 * 4096 * 16 + 32 * 4096 * 4);
  }

  // ---- Fallback: a label without functions takes the property's ------------------------------
  {
    s.Mapper->SetMaskInput(Labels(N, false, 7));
    vtkSmartPointer<vtkImageData> withSeven = s.Shot();
    s.Mapper->SetMaskInput(labels);
    vtkSmartPointer<vtkImageData> without = s.Shot();
    CHECK(s.Mapper->GetLastRenderDrew());
    CHECK(medvistest::MaxDifference(withSeven, without) == 0.0);
  }

  // ---- Label gradient opacity (vtkVolumeProperty::SetLabelGradientOpacity) -------------------
  // The field's |gradient| peaks near 47 per voxel (at r = sigma): label 1 gets a steep function
  // (nothing below 20, all from 30), label 3 none of its own (the property's, here none).
  {
    s.Mapper->SetMaskInput(labels);
    s.Mapper->SetMaskBlendFactor(1.0f);
    vtkSmartPointer<vtkImageData> none = s.Shot();
    const vtkIdType buildsBefore = s.Mapper->GetShaderBuildCount();
    vtkNew<vtkPiecewiseFunction> steep;
    steep->AddPoint(0.0, 0.0);
    steep->AddPoint(20.0, 0.0);
    steep->AddPoint(30.0, 1.0);
    steep->AddPoint(60.0, 1.0);
    s.Property->SetLabelGradientOpacity(1, steep);
    s.Compare("label 1 steep gradient opacity");
    vtkSmartPointer<vtkImageData> steepShot = s.Shot();
    CHECK(s.Mapper->GetShaderBuildCount() > buildsBefore); // a variant of its own
    CHECK(medvistest::MaxDifference(none, steepShot) > 0.05);
    s.Mapper->SetMaskBlendFactor(0.5f);
    s.Compare("label gradient opacity, factor 0.5");
    s.Mapper->SetMaskBlendFactor(1.0f);
    // The property's gradient opacity too: label 0 and label 3 (no function of its own) take it.
    vtkNew<vtkPiecewiseFunction> soft;
    soft->AddPoint(0.0, 0.2);
    soft->AddPoint(40.0, 1.0);
    s.Property->SetGradientOpacity(soft);
    s.Compare("label and property gradient opacity");
    s.Mapper->SetMaskBlendFactor(0.5f);
    s.Compare("label and property gradient opacity, 0.5");
    s.Mapper->SetMaskBlendFactor(1.0f);
    s.Property->ShadeOn();
    s.Compare("label gradient opacity, shaded");
    s.Property->ShadeOff();
    // Skipping on / off and the proxy: the same picture.
    vtkSmartPointer<vtkImageData> on = s.Shot();
    s.Mapper->EmptySpaceSkippingOff();
    const double skipDifference = medvistest::MaxDifference(on, s.Shot());
    s.Mapper->EmptySpaceSkippingOn();
    std::printf("label gradient opacity, skipping on vs off: max difference %g\n", skipDifference);
    CHECK(skipDifference == 0.0);
    // A window changes no table; a label's gradient-opacity function one, and no shader.
    const vtkIdType tables = s.Mapper->GetTransferFunctionUploadCount();
    const vtkIdType builds = s.Mapper->GetShaderBuildCount();
    s.Mapper->SetWindow(100.0, 900.0);
    s.Shot();
    s.Compare("label gradient opacity, window [100, 900]");
    s.Mapper->ResetWindow();
    s.Shot();
    CHECK(s.Mapper->GetTransferFunctionUploadCount() == tables);
    steep->AddPoint(25.0, 0.2);
    s.Shot();
    std::printf("label gradient-opacity change: tables +%lld, builds +%lld\n",
      static_cast<long long>(s.Mapper->GetTransferFunctionUploadCount() - tables),
      static_cast<long long>(s.Mapper->GetShaderBuildCount() - builds));
    CHECK(s.Mapper->GetTransferFunctionUploadCount() == tables + 1);
    CHECK(s.Mapper->GetShaderBuildCount() == builds);
    // DisableGradientOpacity turns off the labels' too (VTK's): the picture without any.
    s.Property->SetGradientOpacity(nullptr);
    s.Property->DisableGradientOpacityOn();
    CHECK(medvistest::MaxDifference(none, s.Shot()) == 0.0);
    s.Property->DisableGradientOpacityOff();
    s.Property->SetLabelGradientOpacity(1, nullptr);
    CHECK(medvistest::MaxDifference(none, s.Shot()) == 0.0);
  }

  // ---- Window overrides on label rows (Below/AboveWindowColor/Opacity) -------------------------
  // The same meaning as the property's table: outside the window a label row takes its end
  // entry (the window maps the functions' range onto it: below it, every function here is
  // transparent) unless overridden, or 0 where its own function does not clamp.
  {
    s.Mapper->SetMaskInput(labels);
    s.Mapper->SetWindow(300.0, 800.0);
    s.Compare("labels, window [300, 800]");
    vtkSmartPointer<vtkImageData> plainWindow = s.Shot();
    s.Mapper->SetBelowWindowOpacity(0.2);
    s.Compare("labels, below-window opacity 0.2");
    CHECK(medvistest::MaxDifference(plainWindow, s.Shot()) > 0.05);
    s.Mapper->SetAboveWindowColor(1.0, 0.0, 1.0);
    s.Compare("labels, above-window colour");
    s.Mapper->SetMaskBlendFactor(0.5f);
    s.Compare("labels, overrides, factor 0.5");
    s.Mapper->SetMaskBlendFactor(1.0f);
    // Changing an override's value re-samples the rows' outside values only (no shader).
    const vtkIdType builds = s.Mapper->GetShaderBuildCount();
    const vtkIdType tables = s.Mapper->GetTransferFunctionUploadCount();
    s.Mapper->SetWindow(250.0, 750.0);
    s.Shot();
    CHECK(s.Mapper->GetTransferFunctionUploadCount() == tables); // a window: nothing
    s.Mapper->SetAboveWindowColor(0.0, 1.0, 1.0);
    s.Compare("labels, above-window colour changed");
    CHECK(s.Mapper->GetShaderBuildCount() == builds);
    s.Mapper->ClearBelowWindowOpacity();
    s.Mapper->ClearAboveWindowColor();
    s.Mapper->SetWindow(300.0, 800.0);
    CHECK(medvistest::MaxDifference(plainWindow, s.Shot()) == 0.0);
    // A label's own opacity function without clamping: 0 outside the window for that row (above
    // 600, label 3's slab would take its last opacity, 0.3).
    s.Mapper->SetWindow(200.0, 600.0);
    vtkSmartPointer<vtkImageData> clamped = s.Shot();
    s.Property->GetLabelScalarOpacity(3)->ClampingOff();
    s.Compare("labels, label 3 opacity not clamped");
    CHECK(medvistest::MaxDifference(clamped, s.Shot()) > 0.02);
    s.Property->GetLabelScalarOpacity(3)->ClampingOn();
    // Leaping stays exact: the property transparent, label 1 on the half x > 15.5, its row
    // transparent below 950 and the window [950, 1000]: most of that half shows only through
    // the below-window opacity, in bricks of label 1 alone whose values all lie below the window
    // (label 0 takes the override too: a faint haze of 0.05 per unit over the other half).
    vtkNew<vtkImageData> half;
    half->DeepCopy(labels);
    vtkDataArray* b = half->GetPointData()->GetScalars();
    for (vtkIdType i = 0; i < b->GetNumberOfTuples(); ++i)
    {
      b->SetComponent(i, 0, i % N > N / 2 ? 1 : 0);
    }
    vtkNew<vtkPiecewiseFunction> transparent;
    transparent->AddPoint(0.0, 0.0);
    transparent->AddPoint(1000.0, 0.0);
    vtkSmartPointer<vtkPiecewiseFunction> opacity = s.Property->GetScalarOpacity();
    vtkSmartPointer<vtkPiecewiseFunction> labelOpacity = s.Property->GetLabelScalarOpacity(1);
    vtkNew<vtkPiecewiseFunction> high;
    high->AddPoint(0.0, 0.0);
    high->AddPoint(950.0, 0.0);
    high->AddPoint(1000.0, 0.5);
    s.Property->SetScalarOpacity(transparent);
    s.Property->SetLabelScalarOpacity(1, high);
    s.Mapper->SetMaskInput(half);
    s.Mapper->SetWindow(950.0, 1000.0);
    vtkSmartPointer<vtkImageData> noOverride = s.Shot();
    s.Mapper->SetBelowWindowOpacity(0.05);
    s.Mapper->SetBelowWindowColor(0.8, 0.8, 0.2);
    s.Compare("label rows only visible below the window");
    vtkSmartPointer<vtkImageData> leaping = s.Shot();
    s.Mapper->EmptySpaceSkippingOff();
    vtkSmartPointer<vtkImageData> marching = s.Shot();
    s.Mapper->EmptySpaceSkippingOn();
    std::printf("label rows below the window, skipping on vs off: max difference %g\n",
      medvistest::MaxDifference(leaping, marching));
    CHECK(medvistest::MaxDifference(leaping, marching) == 0.0);
    CHECK(medvistest::MaxDifference(leaping, noOverride) > 0.05);
    s.Mapper->ClearBelowWindowOpacity();
    s.Mapper->ClearBelowWindowColor();
    s.Mapper->ResetWindow();
    s.Property->SetScalarOpacity(opacity);
    s.Property->SetLabelScalarOpacity(1, labelOpacity);
    s.Mapper->SetMaskInput(labels);
  }

  // ---- Binary masks in every other mode (vtkMedVisMask.h): samples outside weigh
  // 1 - MaskBlendFactor where the mode sums them (average, additive, DRR, composite with a 2D
  // transfer function), and are left out where a sample counts whole (MIP, MinIP, isosurface,
  // slice). Each against the reference, with skipping (and the proxy) on and off identical.
  {
    s.Mapper->SetMaskTypeToBinary();
    s.Mapper->SetMaskInput(binary);
    vtkSmartPointer<vtkPiecewiseFunction> opacity = s.Property->GetScalarOpacity();
    vtkNew<vtkPiecewiseFunction> ramp; // bright enough for the projections to show
    ramp->AddPoint(0.0, 0.0);
    ramp->AddPoint(200.0, 0.1);
    ramp->AddPoint(1000.0, 1.0);
    vtkNew<vtkPlane> slicePlane;
    slicePlane->SetOrigin(15.0, 16.0, 15.5);
    slicePlane->SetNormal(0.3, -0.5, 0.8);
    s.Property->SetSliceFunction(slicePlane);
    s.Property->GetIsoSurfaceValues()->SetValue(0, 600.0);
    struct Mode
    {
      const char* Name;
      std::function<void()> Set;
      bool Bright; // the ramp's opacity (else the scene's faint one)
      bool Weighs; // MaskBlendFactor changes it
    };
    const Mode modes[] = {
      { "MIP", [&] { s.Mapper->SetBlendModeToMaximumIntensity(); }, true, false },
      { "MinIP", [&] { s.Mapper->SetBlendModeToMinimumIntensity(); }, true, false },
      { "average", [&] { s.Mapper->SetBlendModeToAverageIntensity(); }, true, true },
      { "additive", [&] { s.Mapper->SetBlendModeToAdditive(); }, false, true },
      { "isosurface", [&] { s.Mapper->SetBlendModeToIsoSurface(); }, true, false },
      { "slice", [&] { s.Mapper->SetBlendModeToSlice(); }, true, false },
      { "DRR", [&] { s.Mapper->SetBlendMode(vtkMedVisRaycastMapper::DRR_BLEND); }, false, true },
    };
    for (const Mode& m : modes)
    {
      m.Set();
      // Average: a ray that grazes the mask takes no sample inside it, or a few, where the
      // reference integrates the short length inside: the mean of a short piece jumps from
      // nothing to its value (measured at 1/8 voxel: max 33 8-bit steps on one silhouette
      // pixel). A finer step narrows that band of rays.
      s.Mapper->SetSampleDistance(std::strcmp(m.Name, "average") == 0 ? 1.0 / 32 : 0.125);
      s.Property->SetScalarOpacity(m.Bright ? ramp.GetPointer() : opacity.GetPointer());
      s.Mapper->SetMaskInput(nullptr);
      vtkSmartPointer<vtkImageData> unmasked = s.Shot();
      s.Mapper->SetMaskInput(binary);
      for (float factor : { 1.0f, 0.5f })
      {
        s.Mapper->SetMaskBlendFactor(factor);
        char name[64];
        std::snprintf(name, sizeof(name), "binary, %s, factor %.1f", m.Name, factor);
        s.Compare(name);
        vtkSmartPointer<vtkImageData> on = s.Shot();
        s.Mapper->EmptySpaceSkippingOff();
        vtkSmartPointer<vtkImageData> off = s.Shot();
        s.Mapper->EmptySpaceSkippingOn();
        s.Mapper->ProxyGeometryOff();
        vtkSmartPointer<vtkImageData> noProxy = s.Shot();
        s.Mapper->ProxyGeometryOn();
        MEDVIS_CHECK_MSG(medvistest::MaxDifference(on, off) == 0.0 &&
            medvistest::MaxDifference(on, noProxy) == 0.0,
          name << ": skipping on / off " << medvistest::MaxDifference(on, off)
               << ", proxy on / off " << medvistest::MaxDifference(on, noProxy));
        MEDVIS_CHECK_MSG(
          medvistest::MaxDifference(on, unmasked) > 0.02, name << ": the mask changes nothing");
        if (factor == 1.0f)
        {
          byFactor[0] = on;
        }
        else
        {
          const double d = medvistest::MaxDifference(byFactor[0], on);
          MEDVIS_CHECK_MSG(
            m.Weighs ? d > 0.02 : d == 0.0, name << ": factor 1 against 0.5 differ by " << d);
        }
      }
    }
    // Composite with a 2D transfer function: the opacity outside times 1 - MaskBlendFactor.
    s.Mapper->SetSampleDistance(0.125);
    s.Mapper->SetBlendModeToComposite();
    s.Property->SetScalarOpacity(opacity);
    vtkNew<vtkImageData> table2D;
    table2D->SetDimensions(64, 32, 1);
    table2D->AllocateScalars(VTK_FLOAT, 4);
    auto* texels = static_cast<float*>(table2D->GetScalarPointer());
    for (int j = 0; j < 32; ++j)
    {
      for (int i = 0; i < 64; ++i, texels += 4)
      {
        texels[0] = i / 63.f;
        texels[1] = 0.5f;
        texels[2] = 1.f - i / 63.f;
        texels[3] = i > 20 ? 0.1f * i / 63.f * (0.3f + j / 31.f) : 0.f;
      }
    }
    s.Property->SetTransferFunction2D(table2D);
    s.Property->SetTransferFunctionMode(vtkVolumeProperty::TF_2D);
    for (float factor : { 1.0f, 0.5f })
    {
      s.Mapper->SetMaskBlendFactor(factor);
      char name[64];
      std::snprintf(name, sizeof(name), "binary, 2D transfer function, factor %.1f", factor);
      s.Compare(name);
    }
    s.Property->SetTransferFunctionMode(vtkVolumeProperty::TF_1D);
    s.Mapper->SetMaskBlendFactor(1.0f);
    s.Mapper->SetMaskTypeToLabelMap();
    s.Mapper->SetMaskInput(labels);
  }

  // ---- Label values far apart (3 and 200; 16-bit 3 and 40000, the latter without functions),
  // and many distinct label sets (more than vtkMedVisLabelBricks keeps rows for): held to the
  // reference, and skipping on and off give the same picture (after the fallback case: label 200
  // keeps its functions, VTK's property has no way to remove them) --------------------------
  {
    auto twoLabels = [&](int type, int high)
    {
      vtkNew<vtkImageData> two;
      two->SetDimensions(N, N, N);
      two->AllocateScalars(type, 1);
      vtkDataArray* v = two->GetPointData()->GetScalars();
      for (int k = 0; k < N; ++k)
        for (int j = 0; j < N; ++j)
          for (int i = 0; i < N; ++i)
          {
            const double x = i / (N - 1.0) - 0.45, y = j / (N - 1.0) - 0.5, z = k / (N - 1.0) - 0.5;
            v->SetComponent((static_cast<vtkIdType>(k) * N + j) * N + i, 0,
              x * x + y * y + z * z < 0.3 * 0.3 ? high : 3);
          }
      return vtkSmartPointer<vtkImageData>(two.GetPointer());
    };
    LabelFunctions(s.Property, 200, 1.0, 0.8, 0.1, 0.6, 0.0);
    s.Mapper->SetMaskInput(twoLabels(VTK_UNSIGNED_CHAR, 200));
    s.Compare("labels 3 and 200 (8-bit)");
    s.Mapper->SmoothLabelBoundariesOff();
    s.Compare("labels 3 and 200, nearest");
    s.Mapper->SmoothLabelBoundariesOn();
    s.Mapper->SetMaskInput(twoLabels(VTK_UNSIGNED_SHORT, 40000));
    s.Compare("labels 3 and 40000 (16-bit)");
    s.Camera(0.0, 0.0, 1.0);
    s.Compare("labels 3 and 40000, axis-parallel");
    s.Camera(0.6, -0.5, 0.4);
    // Layers of two slices along z, 3 and 200 in turn, the label's bits shifted into the high
    // half of every z pair (vtkMedVisMaskTexture): each layer face is a vote between the two
    // halves of a texel. 8-bit (GL_R16UI pairs) and 16-bit (GL_R32UI) against the reference and
    // pixel for pixel the same.
    auto layers = [&](int type)
    {
      vtkNew<vtkImageData> layered;
      layered->SetDimensions(N, N, N);
      layered->AllocateScalars(type, 1);
      vtkDataArray* v = layered->GetPointData()->GetScalars();
      for (vtkIdType i = 0; i < static_cast<vtkIdType>(N) * N * N; ++i)
      {
        v->SetComponent(i, 0, (i / (N * N) / 2) % 2 ? 200 : 3);
      }
      return vtkSmartPointer<vtkImageData>(layered.GetPointer());
    };
    s.Mapper->SetMaskInput(layers(VTK_UNSIGNED_CHAR));
    s.Compare("z layers of labels 3 and 200 (8-bit)");
    vtkSmartPointer<vtkImageData> layers8 = s.Shot();
    s.Mapper->SetMaskInput(layers(VTK_UNSIGNED_SHORT));
    s.Compare("z layers of labels 3 and 200 (16-bit)");
    std::printf("z layers, 8-bit against 16-bit labels: max difference %g\n",
      medvistest::MaxDifference(layers8, s.Shot()));
    CHECK(medvistest::MaxDifference(layers8, s.Shot()) == 0.0);
    s.Camera(0.2, 0.9, -0.4);
    s.Compare("z layers of labels 3 and 200, other camera");
    s.Camera(0.6, -0.5, 0.4);

    // Labels 5..28 (5-12 with faint functions of their own, visible where the property's are
    // not; the others the property's), two per 4^3 cell (split at x), on 4-voxel bricks:
    // hundreds of distinct brick label sets.
    for (int label = 5; label <= 12; ++label)
    {
      LabelFunctions(s.Property, label, 0.2 + 0.1 * (label - 5), 0.6, 0.9 - 0.1 * (label - 5), 0.03,
        label % 2 ? 0.0 : 100.0);
    }
    vtkNew<vtkImageData> many;
    many->SetDimensions(N, N, N);
    many->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
    vtkDataArray* m = many->GetPointData()->GetScalars();
    for (int k = 0; k < N; ++k)
      for (int j = 0; j < N; ++j)
        for (int i = 0; i < N; ++i)
        {
          const unsigned cell = (i / 4) * 73856093u ^ (j / 4) * 19349663u ^ (k / 4) * 83492791u;
          const unsigned pick = i % 4 < 2 ? cell % 24u : (cell / 24u) % 24u;
          m->SetComponent((static_cast<vtkIdType>(k) * N + j) * N + i, 0, 5 + pick);
        }
    s.Mapper->SetBrickSize(4);
    s.Mapper->SetMaskInput(many);
    s.Compare("many label sets, 4-voxel bricks");
    vtkSmartPointer<vtkImageData> on = s.Shot();
    CHECK(s.Mapper->GetLastBrickSize() == 4);
    s.Mapper->EmptySpaceSkippingOff();
    vtkSmartPointer<vtkImageData> off = s.Shot();
    s.Mapper->EmptySpaceSkippingOn();
    std::printf("many label sets, skipping on vs off: max difference %g\n",
      medvistest::MaxDifference(on, off));
    CHECK(medvistest::MaxDifference(on, off) == 0.0);
    s.Mapper->SetBrickSize(8);
    s.Mapper->SetMaskInput(labels);
  }

  // ---- Bad input: a clear error, nothing drawn
  // ---------------------------------------------------
  auto refused =
    [&](const char* what, const std::function<void()>& setUp, const std::function<void()>& undo)
  {
    setUp();
    s.Observer->Reset();
    s.Shot();
    MEDVIS_CHECK_MSG(
      !s.Mapper->GetLastRenderDrew() && s.Observer->Errors == 1 && glGetError() == GL_NO_ERROR,
      what << ": drew " << s.Mapper->GetLastRenderDrew() << ", errors " << s.Observer->Errors);
    // The message without vtkErrorMacro's "ERROR: In file, line" prefix (ctest's fail pattern).
    const std::string& e = s.Observer->LastError;
    const size_t at = e.find("): ");
    std::printf("%s: %s", what, at == std::string::npos ? e.c_str() : e.c_str() + at + 3);
    if (undo)
    {
      undo();
      s.Observer->Reset();
      s.Shot();
      MEDVIS_CHECK_MSG(s.Mapper->GetLastRenderDrew() && s.Observer->Errors == 0, what << " undone");
    }
  };
  vtkNew<vtkImageData> shifted;
  shifted->DeepCopy(labels);
  shifted->SetOrigin(2.0, 0.0, 0.0);
  refused(
    "mask on another box", [&] { s.Mapper->SetMaskInput(shifted); },
    [&] { s.Mapper->SetMaskInput(labels); });
  vtkNew<vtkImageData> floats;
  floats->SetDimensions(N, N, N);
  floats->AllocateScalars(VTK_FLOAT, 1);
  refused(
    "float mask", [&] { s.Mapper->SetMaskInput(floats); }, [&] { s.Mapper->SetMaskInput(labels); });
  refused(
    "label map with MIP", [&] { s.Mapper->SetBlendModeToMaximumIntensity(); },
    [&] { s.Mapper->SetBlendModeToComposite(); });
  // (Label maps with a 2D transfer function are no longer refused: TestMedVisRaycastMaskComponents
  // -group labels holds them to the reference.)
  vtkNew<vtkPiecewiseFunction> stray;
  stray->AddPoint(0.0, 1.0);
  // (Last: vtkVolumeProperty keeps a label once it was given a function.)
  refused("label 300 with functions", [&] { s.Property->SetLabelScalarOpacity(300, stray); }, {});
  return medvistest::Failures() == 0 ? 0 : 1;
}

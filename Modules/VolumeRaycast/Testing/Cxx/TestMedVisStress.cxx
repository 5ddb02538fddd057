// The numerical-stability stress suite: named cases at the edges of the geometry, the data and
// the settings, each rendered by vtkMedVisRaycastMapper and by vtkMedVisReferenceRaycaster and
// held to a stated bound (RMSE and maximum error over the footprint, in 8-bit steps), with no GL
// error, no NaN/garbage pixel and no crash. One window for all cases (see PLATFORM.md on Xvfb).
//
//   TestMedVisStress [-case NAME] [-report FILE.md] [-csv FILE.csv]
#include "MedVisReferenceCase.h"

#include "Private/vtkMedVisOpenGL.h"
#include "vtkContourValues.h"
#include "vtkExtractVOI.h"
#include "vtkFloatArray.h"
#include "vtkMatrix3x3.h"
#include "vtkMedVisAnalyticPhantomSource.h"
#include "vtkMedVisHeadPhantomSource.h"
#include "vtkMedVisImageMetrics.h"
#include "vtkMedVisRaycastMapper.h"
#include "vtkMedVisReferenceRaycaster.h"
#include "vtkPlane.h"
#include "vtkPlaneCollection.h"
#include "vtkTransform.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <functional>
#include <iterator>
#include <limits>
#include <string>
#include <vector>

namespace
{
// The scene, phantoms, views and driver shared with TestMedVisRaycastCropping.
using Scene = medvistest::ReferenceScene;
using medvistest::Analytic;
using medvistest::AxisView;
using medvistest::ClippingRange;
// The head's edges jump 960 HU within a voxel across narrow transfer-function features: cases on
// it sample at 1/16 voxel so that what is measured is the geometry, not the sampling.
using medvistest::Head;
using medvistest::Plane;
using medvistest::SmoothProperty;
using medvistest::Sphere;
using medvistest::View;

struct Case
{
  const char* Name;
  const char* What;
  std::function<void(Scene&)> SetUp;
};

// A ball reaching past the box faces: content on every face (only the corners are empty).
vtkSmartPointer<vtkImageData> FaceSphere(int n = 32)
{
  return Analytic(vtkMedVisAnalyticPhantomSource::SPHERE, n, 2.0 * (n - 1), VTK_FLOAT, 0.4, 0.3);
}

// Perspective from z = -100 with the eye in the plane x = `x`, looking along it at FaceSphere: the
// 65 pixels' middle column holds the rays that lie in that plane.
void EyeInPlaneX(Scene& s, double x)
{
  s.Image = FaceSphere();
  s.Width = s.Height = 65;
  const double p[3] = { x, 31, -100 }, f[3] = { x, 31, 31 }, u[3] = { 0, 1, 0 };
  View(s, p, f, u, false, 40);
}

// Multi-component data (issue 15): `s.Image` (one component v in [0, 1], 0 at the box faces)
// packed with derived fields that vanish there too, v, v times the x ramp, 4 v (1 - v) (a shell)
// and v times the z ramp, each component with functions of its own (IndependentComponents on)
// or, `rgba`, as RGB + opacity (off). (Content on the faces: the face-* cases.)
void PackComponents(Scene& s, int count, bool rgba)
{
  vtkImageData* in = s.Image;
  int dims[3];
  in->GetDimensions(dims);
  vtkNew<vtkFloatArray> values;
  values->SetNumberOfComponents(count);
  values->SetNumberOfTuples(in->GetNumberOfPoints());
  vtkDataArray* v = in->GetPointData()->GetScalars();
  for (vtkIdType p = 0; p < in->GetNumberOfPoints(); ++p)
  {
    const int i = static_cast<int>(p % dims[0]);
    const int k = static_cast<int>(p / (static_cast<vtkIdType>(dims[0]) * dims[1]));
    const double value = v->GetTuple1(p);
    const double fields[4] = { value, value * i / std::max(1.0, dims[0] - 1.0),
      4.0 * value * (1.0 - value), value * k / std::max(1.0, dims[2] - 1.0) };
    for (int c = 0; c < count; ++c)
    {
      values->SetComponent(p, c, fields[c]);
    }
  }
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->CopyStructure(in);
  image->GetPointData()->SetScalars(values);
  s.Image = image;
  s.Property->SetIndependentComponents(!rgba);
  const double colours[4][3] = { { 0.9, 0.4, 0.1 }, { 0.2, 0.9, 0.3 }, { 0.3, 0.4, 1.0 },
    { 1.0, 1.0, 0.2 } };
  for (int c = 0; c < (rgba ? 1 : count); ++c)
  {
    vtkNew<vtkColorTransferFunction> color;
    color->AddRGBPoint(0.0, colours[c][0], colours[c][1], colours[c][2]);
    color->AddRGBPoint(1.0, 1.0, 1.0, 1.0);
    vtkNew<vtkPiecewiseFunction> opacity;
    opacity->AddPoint(0.0, 0.0);
    opacity->AddPoint(0.3, 0.02);
    opacity->AddPoint(1.0, 0.25);
    s.Property->SetColor(c, color);
    s.Property->SetScalarOpacity(c, opacity);
    s.Property->SetScalarOpacityUnitDistance(c, 2.0);
  }
  if (rgba)
  {
    for (int c = 0; c < 3; ++c)
    {
      s.Mapper->SetWindow(c, 0.0, 1.0);
    }
  }
}

// 2D transfer functions for PackComponents' independent components (issue 15): component c's
// table (its own size) over its value (x, the finite data range) and gradient magnitude (y), its
// colour whitening and its opacity rising with both.
void PackTables2D(Scene& s, int count)
{
  const double colours[4][3] = { { 0.9, 0.4, 0.1 }, { 0.2, 0.9, 0.3 }, { 0.3, 0.4, 1.0 },
    { 1.0, 1.0, 0.2 } };
  for (int c = 0; c < count; ++c)
  {
    const int nx = 16 + 16 * c, ny = 8 + 4 * c;
    vtkNew<vtkImageData> table;
    table->SetDimensions(nx, ny, 1);
    table->AllocateScalars(VTK_FLOAT, 4);
    float* t = static_cast<float*>(table->GetScalarPointer());
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i, t += 4)
      {
        const double x = i / (nx - 1.0), y = j / (ny - 1.0);
        for (int k = 0; k < 3; ++k)
        {
          t[k] = static_cast<float>((1.0 - x) * colours[c][k] + x);
        }
        t[3] = static_cast<float>(0.25 * x * (0.3 + 0.7 * y));
      }
    s.Property->SetTransferFunction2D(c, table);
  }
  s.Property->SetTransferFunctionMode(vtkVolumeProperty::TF_2D);
}

void Direction(vtkImageData* image, vtkTransform* rotation)
{
  vtkNew<vtkMatrix3x3> d;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      d->SetElement(r, c, rotation->GetMatrix()->GetElement(r, c));
  image->SetDirectionMatrix(d);
}

// `count` planes tangent to the sphere (centre c, radius r), Fibonacci directions, normals
// inward: keep leaves a faceted ball, cut-away removes it.
void SpherePlanes(Scene& s, int count, const double c[3], double r)
{
  const double golden = 3.14159265358979323846 * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < count; ++i)
  {
    const double z = 1.0 - (2.0 * i + 1.0) / count;
    const double rho = std::sqrt(std::max(0.0, 1.0 - z * z));
    const double u[3] = { rho * std::cos(golden * i), rho * std::sin(golden * i), z };
    Plane(s, c[0] + r * u[0], c[1] + r * u[1], c[2] + r * u[2], -u[0], -u[1], -u[2]);
  }
}

// A label map over the volume's box (the volume's direction, first and last points), on the
// volume's grid or on `dims` points of its own; labels by position in the box (fractions f of
// each axis): 1 a ball of radius 0.3 about the centre, 2 the half f_x < 0.5 outside it, 3 the
// rest. Label 1 keeps the property's opacity in blue, label 2 is hidden (a visible/invisible
// boundary through the data), label 3 green with an opacity of its own. Binary: 0 outside the
// ball, 1 inside. Sampled at 1/8 voxel: label boundaries are jumps of the opacity.
void AddLabels(Scene& s, const int* dims = nullptr, bool binary = false)
{
  vtkImageData* v = s.Image;
  int vd[3];
  v->GetDimensions(vd);
  int md[3] = { vd[0], vd[1], vd[2] };
  if (dims)
  {
    std::copy(dims, dims + 3, md);
  }
  vtkNew<vtkImageData> mask;
  mask->SetDimensions(md);
  double spacing[3], origin[3];
  v->GetSpacing(spacing);
  v->GetOrigin(origin);
  for (int a = 0; a < 3; ++a)
  {
    spacing[a] = md[a] > 1 ? spacing[a] * (vd[a] - 1) / (md[a] - 1) : spacing[a];
  }
  mask->SetSpacing(spacing);
  mask->SetOrigin(origin);
  mask->SetDirectionMatrix(v->GetDirectionMatrix());
  mask->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  auto* out = static_cast<unsigned char*>(mask->GetScalarPointer());
  for (int k = 0; k < md[2]; ++k)
    for (int j = 0; j < md[1]; ++j)
      for (int i = 0; i < md[0]; ++i)
      {
        const int ijk[3] = { i, j, k };
        double f[3], r2 = 0.0;
        for (int a = 0; a < 3; ++a)
        {
          f[a] = md[a] > 1 ? static_cast<double>(ijk[a]) / (md[a] - 1) : 0.5;
          r2 += (f[a] - 0.5) * (f[a] - 0.5);
        }
        const bool ball = r2 < 0.09;
        *out++ = binary ? (ball ? 1 : 0) : (ball ? 1 : (f[0] < 0.5 ? 2 : 3));
      }
  s.Mapper->SetMaskInput(mask);
  if (binary)
  {
    s.Mapper->SetMaskTypeToBinary();
  }
  else
  {
    s.Mapper->SetMaskTypeToLabelMap();
    double range[2];
    s.Property->GetScalarOpacity()->GetRange(range);
    vtkNew<vtkColorTransferFunction> blue, green;
    blue->AddRGBPoint(range[0], 0.2, 0.4, 1.0);
    blue->AddRGBPoint(range[1], 0.6, 0.8, 1.0);
    green->AddRGBPoint(range[0], 0.2, 0.8, 0.3);
    green->AddRGBPoint(range[1], 0.8, 1.0, 0.6);
    vtkNew<vtkPiecewiseFunction> hidden, own;
    hidden->AddPoint(range[0], 0.0);
    hidden->AddPoint(range[1], 0.0);
    own->AddPoint(range[0], 0.0);
    own->AddPoint(range[0] + 0.2 * (range[1] - range[0]), 0.08);
    own->AddPoint(range[1], 0.4);
    s.Property->SetLabelColor(1, blue);
    s.Property->SetLabelScalarOpacity(2, hidden);
    s.Property->SetLabelColor(3, green);
    s.Property->SetLabelScalarOpacity(3, own);
  }
  s.StepVoxels = std::min(s.StepVoxels, 0.125);
}

std::vector<Case> Cases()
{
  using P = vtkMedVisAnalyticPhantomSource;
  std::vector<Case> cases;
  auto add = [&](const char* name, const char* what, std::function<void(Scene&)> f) {
    cases.push_back({ name, what, std::move(f) });
  };

  // ---- Rays parallel to faces ---------------------------------------------------------------
  add("axis+x", "parallel rays along +x, centres on face planes",
    [](Scene& s) { AxisView(s, 0, -1); });
  add("axis-x", "parallel rays along -x", [](Scene& s) { AxisView(s, 0, 1); });
  add("axis+y", "parallel rays along +y", [](Scene& s) { AxisView(s, 1, -1); });
  add("axis-y", "parallel rays along -y", [](Scene& s) { AxisView(s, 1, 1); });
  add("axis+z", "parallel rays along +z", [](Scene& s) { AxisView(s, 2, -1); });
  add("axis-z", "parallel rays along -z", [](Scene& s) { AxisView(s, 2, 1); });
  add("axis-mip", "MIP along -z, rays on face planes",
    [](Scene& s)
    {
      AxisView(s, 2, 1);
      s.Mapper->SetBlendModeToMaximumIntensity();
    });

  // ---- Multi-component data along axis-parallel rays (issue 15) ------------------------------
  add("components-axis-z", "3 independent components (sphere, x ramp, shell), along -z",
    [](Scene& s)
    {
      AxisView(s, 2, 1);
      PackComponents(s, 3, false);
    });
  add("components-axis+x-mip", "3 independent components, MIP along +x",
    [](Scene& s)
    {
      AxisView(s, 0, -1);
      PackComponents(s, 3, false);
      s.Mapper->SetBlendModeToMaximumIntensity();
    });
  add("components-rgba-axis-y", "4 dependent components (RGB + opacity), along -y",
    [](Scene& s)
    {
      AxisView(s, 1, 1);
      PackComponents(s, 4, true);
    });
  add("components-iso-axis+x", "3 independent components, isosurface of the shell, along +x",
    [](Scene& s)
    {
      AxisView(s, 0, -1);
      PackComponents(s, 3, false);
      s.Property->SetComponentWeight(0, 0.3);
      s.Property->SetComponentWeight(1, 0.3);
      s.Property->SetComponentWeight(2, 1.0); // VTK's rule: the shell's surface
      s.Property->GetIsoSurfaceValues()->SetValue(0, 0.5);
      s.Property->GetIsoSurfaceValues()->SetValue(1, 0.9);
      s.Property->SetShade(2, 1);
      s.Mapper->SetBlendModeToIsoSurface();
    });
  add("components-tf2d-axis+y", "3 independent components, a 2D transfer function each, along +y",
    [](Scene& s)
    {
      AxisView(s, 1, -1);
      PackComponents(s, 3, false);
      PackTables2D(s, 3);
    });
  add("components-rgba-mip-axis-z", "4 dependent components, MIP of the opacity, along -z",
    [](Scene& s)
    {
      AxisView(s, 2, 1);
      PackComponents(s, 4, true);
      s.Mapper->SetBlendModeToMaximumIntensity();
    });

  // ---- Camera placement ----------------------------------------------------------------------
  add("camera-on-face", "eye exactly on the x=0 face plane",
    [](Scene& s)
    {
      s.Image = Sphere();
      const double p[3] = { 0, 31, 31 }, f[3] = { 62, 20, 40 }, u[3] = { 0, 0, 1 };
      View(s, p, f, u, false, 60);
      ClippingRange(s, 0.01, 200);
    });
  add("camera-on-edge", "eye exactly on the x=0,y=0 edge",
    [](Scene& s)
    {
      s.Image = Sphere();
      const double p[3] = { 0, 0, 31 }, f[3] = { 62, 62, 31 }, u[3] = { 0, 0, 1 };
      View(s, p, f, u, false, 60);
      ClippingRange(s, 0.01, 200);
    });
  add("camera-on-corner", "eye exactly on the corner (0,0,0)",
    [](Scene& s)
    {
      s.Image = Sphere();
      const double p[3] = { 0, 0, 0 }, f[3] = { 62, 62, 62 }, u[3] = { 0, 0, 1 };
      View(s, p, f, u, false, 60);
      ClippingRange(s, 0.01, 200);
    });
  add("camera-inside-near-face", "eye inside, 0.01 voxel from a face, looking in",
    [](Scene& s)
    {
      s.Image = Sphere();
      const double p[3] = { 0.02, 31, 31 }, f[3] = { 62, 31, 31 }, u[3] = { 0, 0, 1 };
      View(s, p, f, u, false, 70);
      ClippingRange(s, 0.001, 200);
    });
  add("camera-inside-centre", "eye at the centre looking out",
    [](Scene& s)
    {
      s.Image = Sphere();
      const double p[3] = { 31, 31, 31 }, f[3] = { 31, 80, 31 }, u[3] = { 0, 0, 1 };
      View(s, p, f, u, false, 90);
      ClippingRange(s, 0.01, 200);
    });
  add("camera-far", "eye 1e4 diagonals away, narrow view",
    [](Scene& s)
    {
      s.Image = Sphere();
      const double d = 1.0e4 * 107.4;
      const double p[3] = { 31 + d * 0.6, 31 - d * 0.48, 31 + d * 0.64 }, f[3] = { 31, 31, 31 },
                   u[3] = { 0, 0, 1 };
      View(s, p, f, u, false, 2.0 * std::atan(60.0 / d) * 180.0 / 3.14159265358979);
    });
  add("camera-near", "eye 0.5 voxel outside a face, near plane 1e-3",
    [](Scene& s)
    {
      s.Image = Sphere();
      const double p[3] = { -1.0, 31, 31 }, f[3] = { 62, 31, 31 }, u[3] = { 0, 0, 1 };
      View(s, p, f, u, false, 100);
      ClippingRange(s, 1e-3, 300);
    });
  add("view-angle-tiny", "perspective with a 0.01 degree view angle",
    [](Scene& s)
    {
      s.Image = Sphere();
      const double d = 62.0 / std::tan(0.005 * 3.14159265358979 / 180.0);
      const double p[3] = { 31, 31 - d, 31 }, f[3] = { 31, 31, 31 }, u[3] = { 0, 0, 1 };
      View(s, p, f, u, false, 0.01);
    });
  add("view-angle-wide", "perspective with a 120 degree view angle, close",
    [](Scene& s)
    {
      s.Image = Sphere();
      const double p[3] = { 31, -20, 31 }, f[3] = { 31, 31, 31 }, u[3] = { 0, 0, 1 };
      View(s, p, f, u, false, 120);
    });

  // ---- Degenerate and extreme volumes ---------------------------------------------------------
  add("volume-1x1x1", "a single voxel (zero-size box)",
    [](Scene& s) { s.Image = Analytic(P::CONSTANT_BOX, 1); });
  add("volume-1xNxN", "one slice (zero thickness)",
    [](Scene& s)
    {
      vtkNew<vtkMedVisAnalyticPhantomSource> src;
      src->SetPhantomToSphere();
      src->SetDimensions(1, 32, 32);
      src->SetPhysicalSize(1, 62, 62);
      src->SetCenter(31, 31, 31);
      src->SetSphereRadius(20);
      src->SetSphereShellWidth(10);
      src->Update();
      s.Image = src->GetOutput();
    });
  add("volume-2x2x2", "eight voxels",
    [](Scene& s)
    {
      s.Image = Analytic(P::LINEAR_RAMP, 2, 2.0);
      s.StepVoxels = 0.05;
    });
  add("spacing-1:1000", "anisotropy 1:1000: a 31000 x 31000 x 1 plate seen at 45 degrees",
    [](Scene& s)
    {
      vtkNew<vtkMedVisAnalyticPhantomSource> src;
      src->SetPhantomToLinearRamp();
      src->SetDimensions(32, 32, 2);
      src->SetPhysicalSize(31, 31, 1);
      src->SetCenter(15.5, 15.5, 0.5);
      src->SetRampSlope(1.0 / 31.0);
      src->SetRampOffset(0.0);
      src->Update();
      s.Image = src->GetOutput();
      s.Image->SetSpacing(1000, 1000, 1);
      s.Image->SetOrigin(0, 0, 0);
      const double p[3] = { 15500, -40000, 40000 }, f[3] = { 15500, 15500, 0.5 },
                   u[3] = { 0, 1, 1 };
      View(s, p, f, u, true, 22000);
    });
  add("spacing-1e-4", "voxels of 1e-4",
    [](Scene& s)
    {
      s.Image = Sphere();
      s.Image->SetSpacing(1e-4, 1e-4, 1e-4);
      s.Property->SetScalarOpacityUnitDistance(2e-4);
    });
  add("spacing-1e3", "voxels of 1e3",
    [](Scene& s)
    {
      s.Image = Sphere();
      s.Image->SetSpacing(1e3, 1e3, 1e3);
      s.Property->SetScalarOpacityUnitDistance(2e3);
    });
  add("origin-1e5", "origin 1e5 from the world origin",
    [](Scene& s)
    {
      s.Image = Sphere();
      s.Image->SetOrigin(1e5, -1e5, 1e5);
    });
  add("origin-1e7", "origin 1e7 from the world origin",
    [](Scene& s)
    {
      s.Image = Sphere();
      s.Image->SetOrigin(1e7, 1e7, -1e7);
    });
  add("direction-oblique", "direction matrix rotated about two axes",
    [](Scene& s)
    {
      s.Image = Head(48);
      s.StepVoxels = 1.0 / 16;
      vtkNew<vtkTransform> r;
      r->RotateZ(27);
      r->RotateX(-41);
      Direction(s.Image, r);
      medvistest::MakeHeadProperty(s.Property);
    });
  add("direction-mirrored", "direction matrix with determinant -1",
    [](Scene& s)
    {
      s.Image = Head(48);
      s.StepVoxels = 1.0 / 16;
      vtkNew<vtkTransform> r;
      r->Scale(1, -1, 1);
      r->RotateZ(20);
      Direction(s.Image, r);
      medvistest::MakeHeadProperty(s.Property);
    });
  add("actor-scale-rotation", "vtkVolume scaled (1,2,0.5) and rotated",
    [](Scene& s)
    {
      s.Image = Head(48);
      s.StepVoxels = 1.0 / 16;
      medvistest::MakeHeadProperty(s.Property);
      s.Volume->SetScale(1.0, 2.0, 0.5);
      s.Volume->RotateY(35);
      s.Volume->RotateZ(-20);
    });

  // ---- Settings -----------------------------------------------------------------------------
  add("window-1e-6", "window of width 1e-6 of the range",
    [](Scene& s)
    {
      s.Image = Sphere();
      s.Mapper->SetWindowLevel(1e-6, 0.5);
    });
  add("tf-one-point", "transfer functions with one point each",
    [](Scene& s)
    {
      s.Image = Sphere();
      vtkNew<vtkColorTransferFunction> c;
      c->AddRGBPoint(0.5, 0.2, 0.7, 1.0);
      vtkNew<vtkPiecewiseFunction> o;
      o->AddPoint(0.5, 0.05);
      s.Property->SetColor(c);
      s.Property->SetScalarOpacity(o);
    });
  add("tf-transparent", "all transparent",
    [](Scene& s)
    {
      s.Image = Sphere();
      s.Property->GetScalarOpacity()->RemoveAllPoints();
      s.Property->GetScalarOpacity()->AddPoint(0, 0);
      s.Property->GetScalarOpacity()->AddPoint(1, 0);
    });
  add("tf-opaque", "all opaque",
    [](Scene& s)
    {
      s.Image = Sphere();
      s.Property->GetScalarOpacity()->RemoveAllPoints();
      s.Property->GetScalarOpacity()->AddPoint(0, 1);
      s.Property->GetScalarOpacity()->AddPoint(1, 1);
    });
  add("nan-inf-voxels", "float data with NaN, +Inf and -Inf voxels",
    [](Scene& s)
    {
      s.Image = Sphere();
      float* v = static_cast<float*>(s.Image->GetScalarPointer());
      const float nan = std::numeric_limits<float>::quiet_NaN();
      const float inf = std::numeric_limits<float>::infinity();
      v[(16 * 32 + 16) * 32 + 16] = nan;
      v[(10 * 32 + 20) * 32 + 12] = inf;
      v[(20 * 32 + 10) * 32 + 22] = -inf;
      for (int i = 0; i < 32; ++i)
      {
        v[(8 * 32 + 24) * 32 + i] = nan; // a NaN rod
      }
    });
  add("nan-mip", "MIP over NaN voxels",
    [](Scene& s)
    {
      s.Image = Sphere();
      float* v = static_cast<float*>(s.Image->GetScalarPointer());
      for (int i = 0; i < 32; ++i)
      {
        v[(16 * 32 + 16) * 32 + i] = std::numeric_limits<float>::quiet_NaN();
      }
      s.Mapper->SetBlendModeToMaximumIntensity();
    });
  add("step-1e-3-voxel", "sample distance 1e-3 voxel",
    [](Scene& s)
    {
      s.Image = Sphere(16);
      s.Width = s.Height = 24;
      s.StepVoxels = 1e-3;
    });
  add("step-10-voxels", "sample distance 10 voxels (coarse on purpose)",
    [](Scene& s)
    {
      s.Image = Sphere();
      s.StepVoxels = 10.0;
      s.MaxRMSE = 40.0; // the price of a 10-voxel step on a smooth sphere, stated
      s.MaxError = 120.0;
    });
  add("viewport-1x1", "a 1x1 viewport",
    [](Scene& s)
    {
      s.Image = Sphere();
      s.Width = s.Height = 1;
    });
  add("viewport-3000x2000", "a 3000x2000 viewport",
    [](Scene& s)
    {
      s.Image = Analytic(P::LINEAR_RAMP, 2, 2.0);
      s.Width = 3000;
      s.Height = 2000;
      s.ReferenceSteps = 8;
      s.StepVoxels = 0.05;
      // Every 8th row and column of the 6 Mpx against the reference (1.4 Mpx, 23%): the whole
      // picture was half of the suite's time; a seam along a row or column still crosses them.
      s.ReferencePixelStride = 8;
    });

  // ---- Modes and data types on the head and Marschner-Lobb -------------------------------------
  add("head-composite", "head phantom, CT property",
    [](Scene& s)
    {
      s.Image = Head();
      s.StepVoxels = 1.0 / 16;
      medvistest::MakeHeadProperty(s.Property);
    });
  add("head-mip", "head phantom, MIP",
    [](Scene& s)
    {
      s.Image = Head();
      s.StepVoxels = 1.0 / 16;
      medvistest::MakeGreyProperty(s.Property, -200, 1200, 1);
      s.Mapper->SetBlendModeToMaximumIntensity();
    });
  add("head-minip", "head phantom, MinIP",
    [](Scene& s)
    {
      // A block inside the brain: over the whole head the minimum is the air around it.
      vtkNew<vtkExtractVOI> voi;
      voi->SetInputData(Head());
      voi->SetVOI(19, 44, 19, 44, 19, 44);
      voi->Update();
      s.Image = voi->GetOutput();
      s.StepVoxels = 1.0 / 16;
      medvistest::MakeGreyProperty(s.Property, -20, 60, 1);
      s.Mapper->SetBlendModeToMinimumIntensity();
    });
  add("head-average", "head phantom, average",
    [](Scene& s)
    {
      s.Image = Head();
      s.StepVoxels = 1.0 / 16;
      medvistest::MakeGreyProperty(s.Property, -1000, 1000, 1);
      s.Mapper->SetBlendModeToAverageIntensity();
    });
  add("head-additive", "head phantom, additive",
    [](Scene& s)
    {
      s.Image = Head();
      s.StepVoxels = 1.0 / 16;
      medvistest::MakeGreyProperty(s.Property, -1000, 1000, 1);
      s.Property->SetScalarOpacityUnitDistance(150);
      s.Mapper->SetBlendModeToAdditive();
    });
  add("head-window-overrides", "head, narrow window with below/above overrides",
    [](Scene& s)
    {
      s.Image = Head();
      s.StepVoxels = 1.0 / 16;
      medvistest::MakeHeadProperty(s.Property);
      s.Mapper->SetWindowLevel(400, 40);
      s.Mapper->SetBelowWindowOpacity(0.0);
      s.Mapper->SetAboveWindowOpacity(0.05);
      s.Mapper->SetAboveWindowColor(1, 0.1, 0.1);
    });
  add("head-nearest", "head, nearest interpolation",
    [](Scene& s)
    {
      s.Image = Head();
      s.StepVoxels = 1.0 / 16;
      medvistest::MakeHeadProperty(s.Property);
      s.Property->SetInterpolationTypeToNearest();
    });
  add("marschner-lobb-composite", "Marschner-Lobb 41^3, composite",
    [](Scene& s)
    {
      s.Image = Analytic(P::MARSCHNER_LOBB, 41, 80.0);
      SmoothProperty(s.Property);
      s.Property->SetScalarOpacityUnitDistance(4.0);
    });
  add("marschner-lobb-mip", "Marschner-Lobb 41^3, MIP",
    [](Scene& s)
    {
      s.Image = Analytic(P::MARSCHNER_LOBB, 41, 80.0);
      medvistest::MakeGreyProperty(s.Property, 0, 1, 1);
      s.Mapper->SetBlendModeToMaximumIntensity();
    });
  add("uchar-data", "unsigned char sphere",
    [](Scene& s)
    {
      s.Image = Analytic(P::SPHERE, 32, 62.0, VTK_UNSIGNED_CHAR);
      SmoothProperty(s.Property, 0, 255);
    });
  add("short-extremes", "int16 data spanning -32768..32767",
    [](Scene& s)
    {
      s.Image = Analytic(P::SPHERE, 32, 62.0, VTK_SHORT);
      short* v = static_cast<short*>(s.Image->GetScalarPointer());
      for (vtkIdType i = 0; i < 32 * 32 * 32; ++i)
      {
        v[i] = static_cast<short>(v[i] * 257 - 32768 + (v[i] > 127 ? 255 : 0));
      }
      SmoothProperty(s.Property, -32768, 32767);
    });

  // ---- Clip planes (issue 4): the mapper's per-ray intervals against the reference's ---------
  // The sphere [0, 62]^3 (centre 31) unless said otherwise; planes in world coordinates.
  static const double centre[3] = { 31.0, 31.0, 31.0 };
  add("clip-0", "empty plane collection",
    [](Scene& s)
    {
      s.Image = Sphere();
      vtkNew<vtkPlaneCollection> none;
      s.Mapper->SetClippingPlanes(none);
    });
  add("clip-1", "one oblique plane through the centre, keep",
    [](Scene& s)
    {
      s.Image = Sphere();
      Plane(s, 31, 31, 31, 1.0, 0.4, -0.3);
    });
  add("clip-6", "oblique box of 6 planes inside the data, keep",
    [](Scene& s)
    {
      s.Image = Sphere();
      vtkNew<vtkTransform> r;
      r->RotateZ(25);
      r->RotateX(35);
      for (int axis = 0; axis < 3; ++axis)
      {
        double u[3] = { 0, 0, 0 };
        u[axis] = 1.0;
        r->TransformVector(u, u);
        for (double sign : { -1.0, 1.0 })
        {
          Plane(s, 31 + sign * 16 * u[0], 31 + sign * 16 * u[1], 31 + sign * 16 * u[2],
            -sign * u[0], -sign * u[1], -sign * u[2]);
        }
      }
    });
  static const char* const sphereCases[] = { "clip-8", "clip-9", "clip-64", "clip-1024" };
  static const int sphereCounts[] = { 8, 9, 64, 1024 };
  for (int k = 0; k < 4; ++k)
  {
    const int count = sphereCounts[k];
    add(sphereCases[k], "planes tangent to a sphere of radius 22, keep",
      [count](Scene& s)
      {
        s.Image = Sphere();
        SpherePlanes(s, count, centre, 22.0);
      });
  }
  add("clip-cutaway-slab", "slab across the view removed: two segments per ray",
    [](Scene& s)
    {
      s.Image = Sphere();
      const double v[3] = { 0.6 / 0.877, -0.5 / 0.877, 0.4 / 0.877 };
      Plane(s, 31 - 5 * v[0], 31 - 5 * v[1], 31 - 5 * v[2], v[0], v[1], v[2]);
      Plane(s, 31 + 5 * v[0], 31 + 5 * v[1], 31 + 5 * v[2], -v[0], -v[1], -v[2]);
      s.Mapper->SetClippingModeToCutAway();
    });
  add("clip-cutaway-octant", "octant towards the eye removed",
    [](Scene& s)
    {
      s.Image = Sphere();
      Plane(s, 31, 31, 31, 1, 0, 0);
      Plane(s, 31, 31, 31, 0, -1, 0);
      Plane(s, 31, 31, 31, 0, 0, 1);
      s.Mapper->SetClippingModeToCutAway();
    });
  add("clip-cutaway-1024", "ball of 1024 planes removed from the centre",
    [](Scene& s)
    {
      s.Image = Sphere();
      SpherePlanes(s, 1024, centre, 15.0);
      s.Mapper->SetClippingModeToCutAway();
    });
  add("clip-degenerate", "zero-normal, NaN and Inf planes ignored, one valid plane",
    [](Scene& s)
    {
      s.Image = Sphere();
      const double nan = std::numeric_limits<double>::quiet_NaN();
      const double inf = std::numeric_limits<double>::infinity();
      Plane(s, 31, 31, 31, 0, 0, 0);
      Plane(s, nan, 31, 31, 1, 0, 0);
      Plane(s, 31, 31, 31, 0, inf, 0);
      Plane(s, 31, 31, 31, 0.3, 1.0, 0.2);
    });
  add("clip-everything", "two disjoint half-spaces: nothing left",
    [](Scene& s)
    {
      s.Image = Sphere();
      Plane(s, 20, 0, 0, -1, 0, 0);
      Plane(s, 40, 0, 0, 1, 0, 0);
    });
  add("clip-cutaway-everything", "cut-away region containing the whole box",
    [](Scene& s)
    {
      s.Image = Sphere();
      for (int axis = 0; axis < 3; ++axis)
      {
        double lo[3] = { 0, 0, 0 }, n[3] = { 0, 0, 0 };
        lo[axis] = -1.0;
        n[axis] = 1.0;
        Plane(s, lo[0], lo[1], lo[2], n[0], n[1], n[2]);
        lo[axis] = 63.0;
        Plane(s, lo[0], lo[1], lo[2], -n[0], -n[1], -n[2]);
      }
      s.Mapper->SetClippingModeToCutAway();
    });
  add("clip-on-faces", "six planes exactly on the box faces, keep (nothing removed)",
    [](Scene& s)
    {
      s.Image = Sphere();
      for (int axis = 0; axis < 3; ++axis)
      {
        double o[3] = { 0, 0, 0 }, n[3] = { 0, 0, 0 };
        n[axis] = 1.0;
        Plane(s, o[0], o[1], o[2], n[0], n[1], n[2]);
        o[axis] = 62.0;
        Plane(s, o[0], o[1], o[2], -n[0], -n[1], -n[2]);
      }
    });
  add("clip-voxel-centres", "plane through a layer of voxel centres, rays along -z",
    [](Scene& s)
    {
      AxisView(s, 2, 1);
      Plane(s, 0, 0, 30, 0, 0, -1); // voxel centres at even z: the first sample sits on them
    });
  add("clip-voxel-centres-oblique", "plane x = 30 through voxel centres, oblique view",
    [](Scene& s)
    {
      s.Image = Sphere();
      Plane(s, 30, 0, 0, 1, 0, 0);
    });
  // Rays exactly parallel to clip planes: parallel projection along each axis and planes whose
  // normals are perpendicular to it (the planes contain the view direction), so that n.d == 0
  // exactly for every ray and each plane keeps or removes whole rays by their side alone. One
  // plane through a line of pixel centres (rays lying in it are kept: side n.u + d >= 0), one
  // between them; keep looking down -x, -y, -z, cut-away looking up +x, +y, +z.
  static const char* const parallelKeep[] = { "clip-parallel-keep-x", "clip-parallel-keep-y",
    "clip-parallel-keep-z" };
  static const char* const parallelCut[] = { "clip-parallel-cutaway-x", "clip-parallel-cutaway-y",
    "clip-parallel-cutaway-z" };
  for (int axis = 0; axis < 3; ++axis)
  {
    add(parallelKeep[axis], "parallel view along an axis, 2 planes containing it, keep",
      [axis](Scene& s)
      {
        AxisView(s, axis, 1);
        const int b = (axis + 1) % 3, c = (axis + 2) % 3;
        double o[3] = { 31, 31, 31 }, n[3] = { 0, 0, 0 };
        o[b] = 24.0; // through pixel centres
        n[b] = 1.0;
        Plane(s, o[0], o[1], o[2], n[0], n[1], n[2]);
        o[b] = 31.0;
        o[c] = 40.25; // between them
        n[b] = 0.0;
        n[c] = -1.0;
        Plane(s, o[0], o[1], o[2], n[0], n[1], n[2]);
        // Measured RMSE 0.29, max 0.6; a flipped side test for parallel rays gives 6.7 / 20.
        s.MaxRMSE = 0.5;
        s.MaxError = 2.0;
      });
    add(parallelCut[axis], "parallel view along an axis, 2 planes containing it, cut-away",
      [axis](Scene& s)
      {
        AxisView(s, axis, -1);
        const int b = (axis + 1) % 3, c = (axis + 2) % 3;
        double o[3] = { 31, 31, 31 }, n[3] = { 0, 0, 0 };
        n[b] = 1.0; // x_b >= 31 (through pixel centres)...
        Plane(s, o[0], o[1], o[2], n[0], n[1], n[2]);
        o[c] = 20.5; // ...and x_c >= 20.5 removed
        n[b] = 0.0;
        n[c] = 1.0;
        Plane(s, o[0], o[1], o[2], n[0], n[1], n[2]);
        s.Mapper->SetClippingModeToCutAway();
        // Measured RMSE 0.30, max 0.6; a flipped side test for parallel rays gives 18 / 71.
        s.MaxRMSE = 0.5;
        s.MaxError = 2.0;
      });
  }
  add("clip-mip-cutaway", "MIP, octant removed",
    [](Scene& s)
    {
      s.Image = Sphere();
      medvistest::MakeGreyProperty(s.Property, 0, 1, 1);
      s.Mapper->SetBlendModeToMaximumIntensity();
      Plane(s, 31, 31, 31, 1, 0, 0);
      Plane(s, 31, 31, 31, 0, -1, 0);
      Plane(s, 31, 31, 31, 0, 0, 1);
      s.Mapper->SetClippingModeToCutAway();
    });
  add("clip-minip-keep", "MinIP inside a 64-plane ball cut into the sphere's shell",
    [](Scene& s)
    {
      // Over the whole box the minimum is the empty corners' 0: kept inside the ball, it is the
      // shell's value where the cut faces reach it.
      s.Image = Sphere();
      medvistest::MakeGreyProperty(s.Property, 0, 1, 1);
      s.Mapper->SetBlendModeToMinimumIntensity();
      SpherePlanes(s, 64, centre, 24.0);
    });
  add("clip-average-cutaway", "average, slab removed (two segments)",
    [](Scene& s)
    {
      s.Image = Sphere();
      medvistest::MakeGreyProperty(s.Property, 0, 1, 1);
      s.Mapper->SetBlendModeToAverageIntensity();
      Plane(s, 25, 0, 0, 1, 0, 0);
      Plane(s, 37, 0, 0, -1, 0, 0);
      s.Mapper->SetClippingModeToCutAway();
    });
  add("clip-additive-cutaway", "additive, slab removed (two segments)",
    [](Scene& s)
    {
      s.Image = Sphere();
      medvistest::MakeGreyProperty(s.Property, 0, 1, 1);
      s.Property->SetScalarOpacityUnitDistance(100);
      s.Mapper->SetBlendModeToAdditive();
      Plane(s, 25, 0, 0, 1, 0, 0);
      Plane(s, 37, 0, 0, -1, 0, 0);
      s.Mapper->SetClippingModeToCutAway();
    });
  add("clip-head-keep", "head, oblique plane through the skull, keep",
    [](Scene& s)
    {
      s.Image = Head();
      s.StepVoxels = 1.0 / 16;
      medvistest::MakeHeadProperty(s.Property);
      Plane(s, 0, 0, 0, 0.6, -0.5, 0.3);
    });
  add("clip-head-cutaway", "head, octant removed",
    [](Scene& s)
    {
      s.Image = Head();
      s.StepVoxels = 1.0 / 16;
      medvistest::MakeHeadProperty(s.Property);
      Plane(s, 0, 0, 0, 1, 0, 0);
      Plane(s, 0, 0, 0, 0, -1, 0);
      Plane(s, 0, 0, 0, 0, 0, 1);
      s.Mapper->SetClippingModeToCutAway();
    });
  add("clip-volume-matrix", "vtkVolume scaled and rotated, planes in world",
    [](Scene& s)
    {
      s.Image = Head(48);
      s.StepVoxels = 1.0 / 16;
      medvistest::MakeHeadProperty(s.Property);
      s.Volume->SetScale(1.0, 2.0, 0.5);
      s.Volume->RotateY(35);
      s.Volume->RotateZ(-20);
      Plane(s, 0, 0, 0, 0.2, -1.0, 0.3);
      Plane(s, 0, 0, 20, 0, 0, -1);
    });
  // ---- Cropping and slices (issue 15; more in TestMedVisRaycastCropping) --------------------
  add("crop-grazing", "cross crop, parallel rays along x inside the region planes",
    [](Scene& s)
    {
      AxisView(s, 0, -1);
      s.Mapper->CroppingOn();
      s.Mapper->SetCroppingRegionPlanes(20, 42, 20, 42, 20, 42);
      s.Mapper->SetCroppingRegionFlagsToCross();
    });
  add("slice-corner", "slice through a corner of the box",
    [](Scene& s)
    {
      s.Image = Sphere();
      medvistest::MakeGreyProperty(s.Property, -1, 1, 0.8); // the low values outside show grey
      vtkNew<vtkPlane> plane;
      plane->SetOrigin(10, 10, 10);
      plane->SetNormal(1, 1, 1);
      s.Property->SetSliceFunction(plane);
      s.Mapper->SetBlendModeToSlice();
    });

  // ---- Label maps and masks (issue 15): label boundaries under every camera of the suite ----
  // (AddLabels over each camera case's volume, composite), then masks on other grids.
  // The axis views put a ray on every integer coordinate, and so, with a label map on the
  // volume's own grid (spacing 2), on every plane midway between two voxels, where two labels'
  // smooth indicators tie (0.5 each): which label such a ray reads is then float rounding
  // (measured RMSE 25, max 238 on axis+-y/z). Their twins take a 33^3 label grid instead, whose
  // midway planes (31 (2j + 1) / 32) hold no ray.
  static const char* const cameraCases[] = { "axis+x", "axis-x", "axis+y", "axis-y", "axis+z",
    "axis-z", "camera-on-face", "camera-on-edge", "camera-on-corner", "camera-inside-near-face",
    "camera-inside-centre", "camera-far", "camera-near", "view-angle-tiny", "view-angle-wide",
    "direction-oblique", "direction-mirrored", "actor-scale-rotation" };
  static std::vector<std::string> labelNames;
  labelNames.clear();
  labelNames.reserve(std::size(cameraCases) + 1);
  for (const char* camera : cameraCases)
  {
    auto it = std::find_if(cases.begin(), cases.end(),
      [camera](const Case& c) { return std::strcmp(c.Name, camera) == 0; });
    if (it == cases.end())
    {
      continue; // a renamed camera case: the count check in the driver catches it
    }
    labelNames.push_back(std::string("labels-") + camera);
    const std::function<void(Scene&)> camSetUp = it->SetUp;
    const bool axis = std::strncmp(camera, "axis", 4) == 0;
    add(labelNames.back().c_str(),
      axis ? "label map on a 33^3 grid (one label hidden), that case's camera"
           : "label map (one label hidden), that case's camera",
      [camSetUp, axis](Scene& s)
      {
        camSetUp(s);
        const int own[3] = { 33, 33, 33 };
        AddLabels(s, axis ? own : nullptr);
      });
  }
  // Long rays: 48^3 head at 1/32 voxel, about 2700 samples a ray. With the smooth label rule
  // written as loops, Mesa's llvmpipe cut the march short (its loop budget per shader
  // invocation, 65535 iterations, went to the 72 per sample): RMSE 54, max 177, even with
  // MaskBlendFactor 0 where labels change nothing (this case), against 0.43 / 2.0 now.
  add("labels-long-rays", "label map at 1/32 voxel on the head, MaskBlendFactor 0",
    [](Scene& s)
    {
      s.Image = Head(48);
      medvistest::MakeHeadProperty(s.Property);
      AddLabels(s);
      s.StepVoxels = 1.0 / 32;
      s.Mapper->SetMaskBlendFactor(0.0);
    });
  add("labels-default-camera", "label map (one label hidden), the default view",
    [](Scene& s)
    {
      s.Image = Sphere();
      AddLabels(s);
    });
  add("labels-other-grid", "label map on its own 20x24x41 grid over the sphere's box",
    [](Scene& s)
    {
      s.Image = Sphere();
      const int dims[3] = { 20, 24, 41 };
      AddLabels(s, dims);
    });
  add("labels-other-grid-oblique", "label map on its own 30^3 grid, oblique head",
    [](Scene& s)
    {
      s.Image = Head(48);
      s.StepVoxels = 1.0 / 16;
      vtkNew<vtkTransform> r;
      r->RotateZ(27);
      r->RotateX(-41);
      Direction(s.Image, r);
      medvistest::MakeHeadProperty(s.Property);
      const int dims[3] = { 30, 30, 30 };
      AddLabels(s, dims);
    });
  // Label gradient opacity and window overrides on label rows (vtkMedVisMask.h).
  // (The sphere's shell: |gradient| up to about 0.17 per world unit.)
  add("mask-label-gradient-opacity",
    "label map on the sphere, label 3 with a steep gradient opacity, the others the property's",
    [](Scene& s)
    {
      s.Image = Sphere();
      AddLabels(s);
      vtkNew<vtkPiecewiseFunction> steep, soft;
      steep->AddPoint(0.0, 0.0);
      steep->AddPoint(0.05, 0.0);
      steep->AddPoint(0.1, 1.0);
      soft->AddPoint(0.0, 0.3);
      soft->AddPoint(0.15, 1.0);
      s.Property->SetLabelGradientOpacity(3, steep);
      s.Property->SetGradientOpacity(soft);
    });
  add("mask-label-window-overrides",
    "label map on the sphere, a narrow window, below-window opacity, above-window colour",
    [](Scene& s)
    {
      s.Image = Sphere();
      AddLabels(s);
      s.Mapper->SetWindow(0.3, 0.7);
      s.Mapper->SetBelowWindowOpacity(0.05);
      s.Mapper->SetAboveWindowColor(1.0, 0.0, 1.0);
    });
  // Binary masks in the other modes (vtkMedVisMask.h: samples outside left out or weighed).
  // HalfMask: AddLabels' binary mask made the half f_x > 0.4 (cuts the sphere's shell).
  auto halfMask = [](Scene& s)
  {
    AddLabels(s, nullptr, true);
    vtkImageData* m = s.Mapper->GetMaskInput();
    int d[3];
    m->GetDimensions(d);
    auto* v = static_cast<unsigned char*>(m->GetScalarPointer());
    for (vtkIdType id = 0; id < static_cast<vtkIdType>(d[0]) * d[1] * d[2]; ++id)
    {
      v[id] = id % d[0] > 0.4 * (d[0] - 1) ? 1 : 0;
    }
    m->Modified();
  };
  add("mask-binary-mip-axis", "binary mask on a 33^3 grid, MIP along -z, rays on face planes",
    [](Scene& s)
    {
      AxisView(s, 2, 1);
      const int dims[3] = { 33, 33, 33 };
      AddLabels(s, dims, true);
      s.Mapper->SetBlendModeToMaximumIntensity();
    });
  add("mask-binary-minip-oblique", "binary mask on its own 30^3 grid, MinIP, oblique head",
    [](Scene& s)
    {
      s.Image = Head(48);
      s.StepVoxels = 1.0 / 16;
      vtkNew<vtkTransform> r;
      r->RotateZ(27);
      r->RotateX(-41);
      Direction(s.Image, r);
      medvistest::MakeHeadProperty(s.Property);
      const int dims[3] = { 30, 30, 30 };
      AddLabels(s, dims, true);
      s.Mapper->SetBlendModeToMinimumIntensity();
    });
  add("mask-binary-drr", "binary mask on the sphere's grid, DRR, MaskBlendFactor 0.5",
    [](Scene& s)
    {
      s.Image = Sphere();
      AddLabels(s, nullptr, true);
      s.Mapper->SetBlendMode(vtkMedVisRaycastMapper::DRR_BLEND);
      s.Mapper->SetMaskBlendFactor(0.5);
    });
  add("mask-binary-additive", "binary mask on its own 20x24x41 grid, additive",
    [](Scene& s)
    {
      s.Image = Sphere();
      const int dims[3] = { 20, 24, 41 };
      AddLabels(s, dims, true);
      s.Mapper->SetBlendModeToAdditive();
    });
  add("mask-binary-isosurface", "binary mask (half the box) cutting the sphere's isosurface 0.5",
    [halfMask](Scene& s)
    {
      s.Image = Sphere();
      halfMask(s);
      s.Property->GetIsoSurfaceValues()->SetValue(0, 0.5);
      s.Mapper->SetBlendModeToIsoSurface();
    });
  add("mask-binary-slice", "binary mask (half the box), oblique slice through the centre",
    [halfMask](Scene& s)
    {
      s.Image = Sphere();
      medvistest::MakeGreyProperty(s.Property, -1, 1, 0.8);
      vtkNew<vtkPlane> plane;
      plane->SetOrigin(31, 30, 32);
      plane->SetNormal(1, 0.7, 1.3);
      s.Property->SetSliceFunction(plane);
      s.Mapper->SetBlendModeToSlice();
      halfMask(s);
    });
  add("mask-binary-other-grid", "binary mask on its own 17x40x23 grid, axis view along -y",
    [](Scene& s)
    {
      AxisView(s, 1, 1);
      const int dims[3] = { 17, 40, 23 };
      AddLabels(s, dims, true);
    });
  // ---- Rays in the box's face planes, content on the faces ----------------------------------
  // The box is closed: a ray lying in a face plane sees that face's voxels (the reference, in
  // double). The mapper's float rays come out a hair off such planes; intersectBox and the clip
  // and crop cuts take a ray parallel to a plane within its rounding as lying in it
  // (Shaders/medvis_raycast_common.glsl). Before, every ray in a far face plane was dropped
  // (RMSE 21, max 225 measured on face-axis+z). The axis views put rays on both faces of the two
  // axes across the view.
  static const char* const faceCases[] = { "face-axis+x", "face-axis-x", "face-axis+y",
    "face-axis-y", "face-axis+z", "face-axis-z" };
  for (int k = 0; k < 6; ++k)
  {
    const int axis = k / 2;
    const double sign = k % 2 ? 1.0 : -1.0;
    add(faceCases[k], "ball past the faces, parallel rays in the face planes",
      [axis, sign](Scene& s)
      {
        AxisView(s, axis, sign);
        s.Image = FaceSphere();
      });
  }
  add("face-axis-mip", "ball past the faces, MIP along -z, rays in the face planes",
    [](Scene& s)
    {
      AxisView(s, 2, 1);
      s.Image = FaceSphere();
      medvistest::MakeGreyProperty(s.Property, 0, 1, 1);
      s.Mapper->SetBlendModeToMaximumIntensity();
    });
  add("face-perspective", "eye in the x=62 face plane looking along it, a column of rays in it",
    [](Scene& s) { EyeInPlaneX(s, 62); });
  add("face-crop", "sub-volume crop with planes on the faces x=0, x=62, y=0, rays in them",
    [](Scene& s)
    {
      // VTK's >= test: a ray in a lower plane lies in the cell above it (kept), a ray in an
      // upper plane in the cell beyond it (cropped away), in the mapper as in the reference.
      AxisView(s, 2, 1);
      s.Image = FaceSphere();
      s.Mapper->CroppingOn();
      s.Mapper->SetCroppingRegionPlanes(0, 62, 0, 44, 10, 62);
      s.Mapper->SetCroppingRegionFlagsToSubVolume();
    });
  add("face-clip-keep", "clip planes in the faces x=0 and x=62 (keep), rays in them",
    [](Scene& s)
    {
      AxisView(s, 1, 1);
      s.Image = FaceSphere();
      Plane(s, 0, 0, 0, 1, 0, 0);
      Plane(s, 62, 0, 0, -1, 0, 0);
    });
  add("face-clip-cutaway", "cut-away x >= 62 (a plane in the face x=62), rays in both x faces",
    [](Scene& s)
    {
      // The removed region is closed: the rays in the face x = 62 go; those in x = 0 stay.
      AxisView(s, 1, -1);
      s.Image = FaceSphere();
      Plane(s, 62, 0, 0, 1, 0, 0);
      s.Mapper->SetClippingModeToCutAway();
    });
  // Rays in a clip or crop plane inside the box. In double too a ray in a plane came out a
  // rounding off it, and the reference cut it there: plane-perspective-clip measured RMSE 51,
  // max 252 (the reference dropped the column the mapper drew), before medvis::RayRounding.
  add("plane-perspective-clip", "eye in a clip plane x=40 (keep x >= 40), a column of rays in it",
    [](Scene& s)
    {
      EyeInPlaneX(s, 40);
      Plane(s, 40, 0, 0, 1, 0, 0);
    });
  add("plane-perspective-crop", "eye in a crop plane x=40 (x >= 40 kept), a column of rays in it",
    [](Scene& s)
    {
      EyeInPlaneX(s, 40);
      s.Mapper->CroppingOn();
      s.Mapper->SetCroppingRegionPlanes(40, 70, -1, 70, -1, 70);
      s.Mapper->SetCroppingRegionFlagsToSubVolume();
    });
  add("plane-parallel-crop-hi", "rays along -z in a crop plane x=40 (x < 40 kept)",
    [](Scene& s)
    {
      AxisView(s, 2, 1);
      s.Image = FaceSphere();
      s.Mapper->CroppingOn();
      s.Mapper->SetCroppingRegionPlanes(-1, 40, -1, 70, -1, 70);
      s.Mapper->SetCroppingRegionFlagsToSubVolume();
    });
  return cases;
}

struct Result
{
  std::string Name, What;
  double RMSE = 0, MaxError = 0, MaxRMSE = 0, MaxAllowed = 0, StepVoxels = 0;
  long long Garbage = 0, Footprint = 0;
  double MapperSeconds = 0, ReferenceSeconds = 0;
  bool GLError = false, Drew = false, Passed = false;
};
}

int TestMedVisStress(int argc, char* argv[])
{
  std::string only, report, csv;
  for (int i = 1; i + 1 < argc; ++i)
  {
    if (!std::strcmp(argv[i], "-case"))
      only = argv[i + 1];
    else if (!std::strcmp(argv[i], "-report"))
      report = argv[i + 1];
    else if (!std::strcmp(argv[i], "-csv"))
      csv = argv[i + 1];
  }

  vtkNew<vtkRenderWindow> window;
  window->SetMultiSamples(0);
  window->SetOffScreenRendering(1);
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0, 0, 0);
  window->AddRenderer(renderer);

  std::vector<Result> results;
  int failures = 0, ran = 0;
  for (const Case& c : Cases())
  {
    if (!only.empty() && only != c.Name)
    {
      continue;
    }
    ++ran;
    Scene s;
    const medvistest::ReferenceResult m =
      medvistest::RenderAgainstReference(c.SetUp, window, renderer, s);
    Result r;
    r.Name = c.Name;
    r.What = c.What;
    r.MaxRMSE = s.MaxRMSE;
    r.MaxAllowed = s.MaxError;
    r.StepVoxels = s.StepVoxels;
    r.MapperSeconds = m.MapperSeconds;
    r.ReferenceSeconds = m.ReferenceSeconds;
    r.Drew = m.Drew;
    r.GLError = m.GLError;
    const bool compared = m.Compared;
    r.RMSE = m.RMSE;
    r.MaxError = m.MaxError;
    r.Garbage = m.Garbage;
    r.Footprint = m.Footprint;
    r.Passed = compared && !r.GLError && m.Errors == 0 && r.Garbage == 0 && r.RMSE <= s.MaxRMSE &&
      r.MaxError <= s.MaxError;
    if (!r.Passed)
    {
      ++failures;
      std::cerr << "ERROR: stress case " << c.Name << " failed: compared " << compared
                << ", GL error " << r.GLError << ", mapper errors " << m.Errors << " ("
                << m.LastError << "), garbage " << r.Garbage << ", RMSE " << r.RMSE << " (bound "
                << s.MaxRMSE << "), max " << r.MaxError << " (bound " << s.MaxError << ")\n";
    }
    std::printf("%-26s rmse %6.2f/%-5g max %6.1f/%-5g garbage %lld footprint %7lld  mapper %.2fs "
                "ref %.2fs %s\n",
      c.Name, r.RMSE, s.MaxRMSE, r.MaxError, s.MaxError, r.Garbage, r.Footprint, r.MapperSeconds,
      r.ReferenceSeconds, r.Passed ? "ok" : "FAIL");
    std::fflush(stdout);
    results.push_back(r);
  }
  renderer->RemoveAllViewProps();
  window->Finalize();

  if (ran == 0)
  {
    std::cerr << "ERROR: no stress case named " << only << "\n";
    return EXIT_FAILURE;
  }
  // Every camera case got its label twin (a renamed camera case would silently drop one).
  const long long labelCases = std::count_if(results.begin(), results.end(),
    [](const Result& r) { return r.Name.rfind("labels-", 0) == 0; });
  if (only.empty() && labelCases != 22)
  {
    std::cerr << "ERROR: " << labelCases << " label-map stress cases ran, 22 expected\n";
    ++failures;
  }
  if (!report.empty())
  {
    std::ofstream md(report);
    md
      << "# Stress suite: vtkMedVisRaycastMapper against vtkMedVisReferenceRaycaster\n\n"
      << "Written by `TestMedVisStress -report` (see `bench/accuracy.sh`). Errors are in 8-bit "
         "steps (1/255) over the footprint; `step` is the mapper's sample distance in units of the "
         "smallest voxel spacing; the reference is converged (see vtkMedVisReferenceRaycaster.h); "
         "Mesa llvmpipe.\n\n"
      << "| case | what | step | RMSE | bound | max | bound | garbage px | footprint px | mapper s "
         "| "
         "reference s | result |\n|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (const Result& r : results)
    {
      char line[512];
      std::snprintf(line, sizeof(line),
        "| %s | %s | %g | %.2f | %g | %.1f | %g | %lld | %lld | %.2f | %.2f | %s |\n",
        r.Name.c_str(), r.What.c_str(), r.StepVoxels, r.RMSE, r.MaxRMSE, r.MaxError, r.MaxAllowed,
        r.Garbage, r.Footprint, r.MapperSeconds, r.ReferenceSeconds, r.Passed ? "pass" : "FAIL");
      md << line;
    }
  }
  if (!csv.empty())
  {
    std::ofstream out(csv);
    out << "case,rmse_255,rmse_bound,max_255,max_bound,garbage,footprint,mapper_s,reference_s,"
           "passed\n";
    for (const Result& r : results)
    {
      out << r.Name << "," << r.RMSE << "," << r.MaxRMSE << "," << r.MaxError << "," << r.MaxAllowed
          << "," << r.Garbage << "," << r.Footprint << "," << r.MapperSeconds << ","
          << r.ReferenceSeconds << "," << (r.Passed ? 1 : 0) << "\n";
    }
  }
  std::printf("%d case(s), %d failed\n", ran, failures);
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}

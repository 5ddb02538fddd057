#include "Private/vtkMedVisReferenceOverlays.h"

#include "Private/vtkMedVisClassification.h"
#include "Private/vtkMedVisClipPlanes.h"
#include "Private/vtkMedVisOverlays.h"
#include "Private/vtkMedVisRayGeometry.h"
#include "Private/vtkMedVisShading.h"

#include "Private/vtkMedVisParallelFor.h"
#include "vtkCamera.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkMedVisRaycastMapper.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkRenderer.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace
{
constexpr int TableSize = medvis::ReferenceTableSize;
constexpr double Inf = std::numeric_limits<double>::infinity();

// One input as the reference reads it: its field (double, its own index frame), its table over
// its functions' range and its window, its unit distance, and the map from input 0's index frame.
struct Input
{
  std::vector<double> Values;
  int Dims[3] = { 0, 0, 0 };
  bool Nearest = false;
  medvis::Classification C;
  std::vector<double> Table;
  double Lo = 0.0, InvWidth = 1.0;
  double UnitDistance = 1.0;
  glm::dmat4 FromMainIndex{ 1.0 };
  bool Shade = false;                // its property shades (composite)
  medvis::Lighting Light;            // the scene's lights, its own material
  glm::dmat3 GradientToWorld{ 1.0 }; // its index gradient -> world
  std::vector<double> GoTable;       // gradient opacity over |g| in [0, GoRange] (none: empty)
  double GoRange = 1.0;
  double GoScale = 1.0; // |g| -> the function's units

  // Its gradient opacity as the mapper's table has it: over [0, the function's last node],
  // clamped beyond (as vtkMedVisReferenceComponents does per component).
  void SetUpGradientOpacity(vtkPiecewiseFunction* f, double scale)
  {
    double range[2];
    f->GetRange(range);
    this->GoRange = range[1] > 0.0 ? range[1] : 1.0;
    this->GoScale = scale;
    this->GoTable.resize(TableSize);
    for (int j = 0; j < TableSize; ++j)
    {
      this->GoTable[j] = f->GetValue(this->GoRange * j / (TableSize - 1.0));
    }
  }

  double GradientOpacity(const glm::dvec3& g) const
  {
    const double x = std::min(1.0, std::max(0.0, glm::length(g) * this->GoScale / this->GoRange)) *
      (TableSize - 1);
    const int i = std::min(TableSize - 2, static_cast<int>(x));
    return this->GoTable[i] + (x - i) * (this->GoTable[i + 1] - this->GoTable[i]);
  }

  void SetUp(vtkImageData* image, vtkVolumeProperty* property)
  {
    int extent[6];
    image->GetExtent(extent);
    for (int a = 0; a < 3; ++a)
    {
      this->Dims[a] = extent[2 * a + 1] - extent[2 * a] + 1;
    }
    vtkDataArray* scalars = image->GetPointData()->GetScalars();
    const vtkIdType n = static_cast<vtkIdType>(this->Dims[0]) * this->Dims[1] * this->Dims[2];
    this->Values.resize(n);
    for (vtkIdType i = 0; i < n; ++i)
    {
      this->Values[i] = scalars->GetComponent(i, 0);
    }
    this->Nearest = property->GetInterpolationType() == VTK_NEAREST_INTERPOLATION;
    this->Table.resize(static_cast<size_t>(TableSize) * 4);
    medvis::SampleFunctions(this->C, TableSize, this->Table.data());
    this->Lo = this->C.Window[0];
    this->InvWidth = 1.0 / (this->C.Window[1] - this->C.Window[0]);
    this->UnitDistance = std::max(1e-12, property->GetScalarOpacityUnitDistance(0));
  }

  double At(int i, int j, int k) const
  {
    return this->Values[(static_cast<size_t>(k) * this->Dims[1] + j) * this->Dims[0] + i];
  }

  // Whether input 0's index point p lies in this input's closed box; q its own index point.
  bool Covers(const glm::dvec3& p, glm::dvec3& q) const
  {
    q = glm::dvec3(this->FromMainIndex * glm::dvec4(p, 1.0));
    for (int a = 0; a < 3; ++a)
    {
      const double eps = 1e-9 * (1.0 + this->Dims[a]);
      if (!(q[a] >= -eps && q[a] <= this->Dims[a] - 1 + eps))
      {
        return false;
      }
    }
    return true;
  }

  // The exact trilinear (or nearest) value at index q (clamped into the box), as a*(1-w)+b*w.
  double Sample(const glm::dvec3& q) const
  {
    int i0[3], i1[3];
    double w[3];
    for (int a = 0; a < 3; ++a)
    {
      const double x = std::min<double>(this->Dims[a] - 1, std::max(0.0, q[a]));
      if (this->Nearest)
      {
        i0[a] = i1[a] = std::min(this->Dims[a] - 1, static_cast<int>(std::floor(x + 0.5)));
        w[a] = 0.0;
        continue;
      }
      i0[a] = std::min(this->Dims[a] - 1, static_cast<int>(std::floor(x)));
      i1[a] = std::min(this->Dims[a] - 1, i0[a] + 1);
      w[a] = x - i0[a];
    }
    auto lerp = [](double a, double b, double t) { return a * (1.0 - t) + b * t; };
    const double c00 = lerp(this->At(i0[0], i0[1], i0[2]), this->At(i1[0], i0[1], i0[2]), w[0]);
    const double c10 = lerp(this->At(i0[0], i1[1], i0[2]), this->At(i1[0], i1[1], i0[2]), w[0]);
    const double c01 = lerp(this->At(i0[0], i0[1], i1[2]), this->At(i1[0], i0[1], i1[2]), w[0]);
    const double c11 = lerp(this->At(i0[0], i1[1], i1[2]), this->At(i1[0], i1[1], i1[2]), w[0]);
    return lerp(lerp(c00, c10, w[1]), lerp(c01, c11, w[1]), w[2]);
  }

  // Window-normalised value at input 0's index point p; false where not covered or NaN.
  bool T(const glm::dvec3& p, double& t) const
  {
    glm::dvec3 q;
    if (!this->Covers(p, q))
    {
      return false;
    }
    t = (this->Sample(q) - this->Lo) * this->InvWidth;
    return !std::isnan(t);
  }

  void Classify(double t, double rgba[4]) const
  {
    medvis::ClassifyReference(this->Table.data(), this->C, t, rgba);
  }

  // World gradient at input 0's index point p (vtkMedVisShading.h's, in this input's own index
  // frame); 0 where a neighbour is NaN (shaded as flat, as the shader does).
  glm::dvec3 Gradient(const glm::dvec3& p) const
  {
    const glm::dvec3 q = glm::dvec3(this->FromMainIndex * glm::dvec4(p, 1.0));
    const glm::ivec3 dims(this->Dims[0], this->Dims[1], this->Dims[2]);
    const glm::dvec3 g = this->GradientToWorld *
      medvis::IndexGradient([this](const glm::dvec3& x) { return this->Sample(x); }, q, dims);
    return std::isnan(g.x) || std::isnan(g.y) || std::isnan(g.z) ? glm::dvec3(0.0) : g;
  }
};
}

namespace medvis
{
bool RenderOverlaysReference(const ReferenceOverlaysScene& scene, float* rgba, std::string& problem)
{
  vtkVolumeProperty* property = scene.Volume->GetProperty();
  const int blend = scene.BlendMode;
  const bool composite = blend == vtkVolumeMapper::COMPOSITE_BLEND;
  vtkDataArray* scalars = scene.Image->GetPointData()->GetScalars();
  // The same checks and frames as the mapper's (vtkMedVisOverlays.h).
  OverlayMainInput main;
  main.Image = scene.Image;
  main.Components = scalars ? scalars->GetNumberOfComponents() : 0;
  main.BlendMode = blend;
  main.Mask = scene.Settings->GetMaskInput() != nullptr;
  main.TwoD = composite && property->GetTransferFunctionMode() == vtkVolumeProperty::TF_2D;
  main.Shade = composite && property->GetShade(0);
  main.GradientOpacity =
    composite && !main.TwoD && medvis::HasEffectiveGradientOpacity(property, 0);
  main.Cropping = scene.Settings->GetCropping() != 0;
  OverlaySetUp setUp;
  if (!SetUpOverlays(scene.Settings, scene.Volume, main, setUp, problem))
  {
    return false;
  }
  std::vector<Input> inputs(1 + setUp.Inputs.size());
  if (!SetUpClassification(property, scene.Settings, inputs[0].C))
  {
    problem = "The volume property has no colour or scalar opacity function.";
    return false;
  }
  inputs[0].SetUp(scene.Image, property);
  // Shading (vtkMedVisOverlays.h): the same lights for all, each input's own material.
  medvis::Lighting lighting;
  medvis::SetUpLighting(property, scene.Renderer, scene.Lights, lighting);
  inputs[0].Shade = composite && lighting.Shade;
  inputs[0].Light = lighting;
  inputs[0].GradientToWorld = IndexGradientToWorld(setUp.MainFrames.IndexToWorld);
  if (main.GradientOpacity)
  {
    const Classification& c0 = inputs[0].C;
    inputs[0].SetUpGradientOpacity(property->GetGradientOpacity(0),
      (c0.FunctionRange[1] - c0.FunctionRange[0]) / (c0.Window[1] - c0.Window[0]));
  }
  double minSpacing = Inf;
  auto smallest = [&](const VolumeFrames& frames)
  {
    for (int a = 0; a < 3; ++a)
    {
      minSpacing = std::min(minSpacing, glm::length(glm::dvec3(frames.IndexToWorld[a])));
    }
  };
  smallest(setUp.MainFrames);
  for (size_t k = 0; k < setUp.Inputs.size(); ++k)
  {
    const OverlayInput& o = setUp.Inputs[k];
    inputs[k + 1].C = o.Classes;
    inputs[k + 1].SetUp(o.Image, o.Property);
    inputs[k + 1].FromMainIndex = o.FromMainIndex;
    inputs[k + 1].Shade = o.Shade;
    inputs[k + 1].Light = lighting;
    inputs[k + 1].Light.Ambient = o.Material[0];
    inputs[k + 1].Light.Diffuse = o.Material[1];
    inputs[k + 1].Light.Specular = o.Material[2];
    inputs[k + 1].Light.SpecularPower = o.Material[3];
    inputs[k + 1].GradientToWorld = o.GradientToWorld;
    if (o.GradientOpacity)
    {
      inputs[k + 1].SetUpGradientOpacity(o.GradientFunction, o.GradientScale);
    }
    smallest(o.Frames);
  }
  const double stepWorld = minSpacing / scene.StepsPerVoxel;

  // Rays in input 0's index frame; clip planes moved there in double.
  const VolumeFrames& frames = setUp.MainFrames;
  const double aspect = static_cast<double>(scene.Width) / scene.Height;
  const glm::dmat4 worldToNdc = ToGlm(
    scene.Renderer->GetActiveCamera()->GetCompositeProjectionTransformMatrix(aspect, -1.0, 1.0));
  const glm::dmat4 ndcToIndex = glm::inverse(worldToNdc * frames.IndexToWorld);
  const glm::dmat3 indexToWorldLinear(frames.IndexToWorld);
  ClipPlaneSet clip;
  TransformClipPlanes(scene.Mapper->GetClippingPlanes(), frames.IndexToWorld, clip);
  const int clipMode = scene.Settings->GetClippingMode();
  const bool mip = blend == vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND;
  bool anyShade = false;
  for (const Input& in : inputs)
  {
    anyShade = anyShade || in.Shade;
  }
  const bool cutFaces = anyShade && scene.CutFaces && !clip.Planes.empty();
  const glm::dmat3 mainGradientToWorld = inputs[0].GradientToWorld;

  medvis::ParallelFor(0, scene.Height,
    [&](vtkIdType yBegin, vtkIdType yEnd)
    {
      std::vector<double> extreme(inputs.size());
      std::vector<char> found(inputs.size());
      for (vtkIdType y = yBegin; y < yEnd; ++y)
      {
        for (int x = 0; x < scene.Width; ++x)
        {
          float* px = rgba + 4 * (y * static_cast<vtkIdType>(scene.Width) + x);
          px[0] = px[1] = px[2] = px[3] = 0.f;
          const double nx = (x + 0.5) / scene.Width * 2.0 - 1.0;
          const double ny = (y + 0.5) / scene.Height * 2.0 - 1.0;
          const glm::dvec4 n = ndcToIndex * glm::dvec4(nx, ny, -1.0, 1.0);
          const glm::dvec4 f = ndcToIndex * glm::dvec4(nx, ny, 1.0, 1.0);
          const glm::dvec3 origin = glm::dvec3(n) / n.w;
          const glm::dvec3 dir = glm::dvec3(f) / f.w - origin;
          // The union of the inputs' box intervals (one s for all: the frames are affine).
          double s0 = Inf, s1 = -Inf;
          std::vector<glm::dvec2> own(inputs.size(), glm::dvec2(Inf, -Inf));
          for (size_t i = 0; i < inputs.size(); ++i)
          {
            const Input& in = inputs[i];
            const glm::dvec3 o = glm::dvec3(in.FromMainIndex * glm::dvec4(origin, 1.0));
            const glm::dvec3 d = glm::dmat3(in.FromMainIndex) * dir;
            double a, b;
            const glm::dvec3 hi(in.Dims[0] - 1, in.Dims[1] - 1, in.Dims[2] - 1);
            if (IntersectRayBox(o, d, glm::dvec3(0.0), hi, a, b) && b >= a)
            {
              own[i] = glm::dvec2(a, b);
              s0 = std::min(s0, a);
              s1 = std::max(s1, b);
            }
          }
          if (!(s1 >= s0))
          {
            continue;
          }
          double segments[4];
          const int segmentCount = ClipSegments(
            clip.Planes, clipMode, origin, dir, std::max(0.0, s0), std::min(1.0, s1), segments);
          const double worldPerS = glm::length(indexToWorldLinear * dir);
          const double ds = stepWorld / worldPerS;
          const glm::dvec3 toEye = -glm::normalize(indexToWorldLinear * dir);
          const double indexPerS = glm::length(dir); // input 0's voxels per unit of s
          double acc[4] = { 0, 0, 0, 0 };
          std::fill(found.begin(), found.end(), 0);
          std::fill(extreme.begin(), extreme.end(), mip ? -Inf : Inf);
          auto takeExtremes = [&](double s)
          {
            const glm::dvec3 p = origin + s * dir;
            for (size_t i = 0; i < inputs.size(); ++i)
            {
              double t;
              if (inputs[i].T(p, t))
              {
                extreme[i] = mip ? std::max(extreme[i], t) : std::min(extreme[i], t);
                found[i] = 1;
              }
            }
          };
          for (int k = 0; k < segmentCount; ++k)
          {
            const double a = segments[2 * k], b = segments[2 * k + 1];
            const int steps = std::max(1, static_cast<int>(std::ceil((b - a) / ds)));
            const double d = (b - a) / steps;
            // A segment that starts on a clip plane: its first voxels' normal (cut faces).
            glm::dvec3 cutNormal(0.0);
            const bool onCutFace = cutFaces && a > std::max(0.0, s0) + 1e-12 &&
              CutFaceNormal(clip.Planes, origin + a * dir, mainGradientToWorld, toEye, cutNormal);
            if (!composite)
            {
              takeExtremes(a);
              takeExtremes(b);
              // Each input also on its own box entry and exit within the segment.
              for (size_t i = 0; i < inputs.size(); ++i)
              {
                const double lo = std::max(own[i].x, a), hi = std::min(own[i].y, b);
                double t;
                for (const double s : { lo, hi })
                {
                  if (lo <= hi && inputs[i].T(origin + s * dir, t))
                  {
                    extreme[i] = mip ? std::max(extreme[i], t) : std::min(extreme[i], t);
                    found[i] = 1;
                  }
                }
              }
            }
            for (int j = 0; j < steps; ++j)
            {
              const double s = a + (j + 0.5) * d;
              if (!composite)
              {
                takeExtremes(s);
                continue;
              }
              // Optical depths add; colours weighted by them; opaque inputs dominate.
              const glm::dvec3 p = origin + s * dir;
              double sigma = 0.0, rgb[3] = { 0, 0, 0 }, opaqueRgb[3] = { 0, 0, 0 };
              int opaque = 0;
              for (const Input& in : inputs)
              {
                double t, c[4];
                if (!in.T(p, t))
                {
                  continue;
                }
                in.Classify(t, c);
                if (c[3] <= 0.0)
                {
                  continue;
                }
                // Gradient opacity first, then shading (vtkMedVisOverlays.h, as for one input).
                glm::dvec3 g(0.0);
                if (in.Shade || !in.GoTable.empty())
                {
                  g = in.Gradient(p);
                }
                if (!in.GoTable.empty())
                {
                  c[3] *= in.GradientOpacity(g);
                  if (c[3] <= 0.0)
                  {
                    continue;
                  }
                }
                if (in.Shade)
                {
                  glm::dvec3 normal(0.0);
                  if (onCutFace && (s - a) * indexPerS < scene.CutFaceThickness)
                  {
                    normal = cutNormal;
                  }
                  else
                  {
                    normal = glm::length(g) > 0.0 ? -glm::normalize(g) : glm::dvec3(0.0);
                  }
                  const glm::dvec3 shaded = Shade(in.Light, glm::dvec3(c[0], c[1], c[2]), normal,
                    glm::dvec3(frames.IndexToWorld * glm::dvec4(p, 1.0)), toEye);
                  c[0] = shaded.x;
                  c[1] = shaded.y;
                  c[2] = shaded.z;
                }
                if (c[3] >= 1.0)
                {
                  ++opaque;
                  for (int q = 0; q < 3; ++q)
                  {
                    opaqueRgb[q] += c[q];
                  }
                  continue;
                }
                const double si = -std::log(1.0 - c[3]) / in.UnitDistance;
                sigma += si;
                for (int q = 0; q < 3; ++q)
                {
                  rgb[q] += si * c[q];
                }
              }
              double alpha = 0.0, color[3] = { 0, 0, 0 };
              if (opaque > 0)
              {
                alpha = 1.0;
                for (int q = 0; q < 3; ++q)
                {
                  color[q] = opaqueRgb[q] / opaque;
                }
              }
              else if (sigma > 0.0)
              {
                alpha = 1.0 - std::exp(-sigma * d * worldPerS);
                for (int q = 0; q < 3; ++q)
                {
                  color[q] = rgb[q] / sigma;
                }
              }
              const double w = (1.0 - acc[3]) * alpha;
              for (int q = 0; q < 3; ++q)
              {
                acc[q] += w * color[q];
              }
              acc[3] += w;
            }
          }
          if (!composite)
          {
            // Each input's classified extreme; opacity 1 - prod (1 - a_i), colour the
            // opacity-weighted mean (vtkMedVisOverlays.h).
            double weight = 0.0, clear = 1.0, rgb[3] = { 0, 0, 0 };
            for (size_t i = 0; i < inputs.size(); ++i)
            {
              if (!found[i])
              {
                continue;
              }
              double c[4];
              inputs[i].Classify(extreme[i], c);
              weight += c[3];
              clear *= 1.0 - std::min(1.0, std::max(0.0, c[3]));
              for (int q = 0; q < 3; ++q)
              {
                rgb[q] += c[3] * c[q];
              }
            }
            const double a = 1.0 - clear;
            for (int q = 0; q < 3; ++q)
            {
              acc[q] = weight > 0.0 ? rgb[q] / weight * a : 0.0;
            }
            acc[3] = a;
          }
          for (int q = 0; q < 4; ++q)
          {
            px[q] = static_cast<float>(std::min(1.0, acc[q]));
          }
        }
      }
    });
  return true;
}
}

#include "Private/vtkMedVisReferenceComponents.h"

#include "Private/vtkMedVisClipPlanes.h"
#include "Private/vtkMedVisComponents.h"
#include "Private/vtkMedVisCropping.h"
#include "Private/vtkMedVisMask.h"
#include "Private/vtkMedVisRayGeometry.h"
#include "Private/vtkMedVisShading.h"
#include "Private/vtkMedVisSlicePlane.h"

#include "Private/vtkMedVisParallelFor.h"
#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkContourValues.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkMatrix4x4.h"
#include "vtkMedVisRaycastMapper.h"
#include "vtkMedVisReferenceRaycaster.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPlaneCollection.h"
#include "vtkPointData.h"
#include "vtkRenderer.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace medvis
{
namespace
{
constexpr int TableSize = medvis::ReferenceTableSize;
constexpr double Inf = std::numeric_limits<double>::infinity();
const double NaN = std::numeric_limits<double>::quiet_NaN();

// Every component's exact field, interpolated as the GPU filters (a * (1 - w) + b * w).
struct ComponentField
{
  std::vector<double> Values; // voxel-major, components interleaved
  int Dims[3] = { 0, 0, 0 };
  int Count = 1;
  bool Nearest = false;

  const double* At(int i, int j, int k) const
  {
    return &this->Values[((static_cast<size_t>(k) * this->Dims[1] + j) * this->Dims[0] + i) *
      this->Count];
  }

  void Sample(const glm::dvec3& p, double out[4]) const
  {
    if (this->Nearest)
    {
      int idx[3];
      for (int a = 0; a < 3; ++a)
      {
        idx[a] = std::min(this->Dims[a] - 1, std::max(0, static_cast<int>(std::floor(p[a] + 0.5))));
      }
      std::copy_n(this->At(idx[0], idx[1], idx[2]), this->Count, out);
      return;
    }
    int i0[3], i1[3];
    double w[3];
    for (int a = 0; a < 3; ++a)
    {
      const double x = std::min<double>(this->Dims[a] - 1, std::max(0.0, p[a]));
      i0[a] = std::min(this->Dims[a] - 1, static_cast<int>(std::floor(x)));
      i1[a] = std::min(this->Dims[a] - 1, i0[a] + 1);
      w[a] = x - i0[a];
    }
    auto lerp = [](double a, double b, double t) { return a * (1.0 - t) + b * t; };
    for (int c = 0; c < this->Count; ++c)
    {
      auto v = [&](int x, int y, int z) { return this->At(x, y, z)[c]; };
      const double c00 = lerp(v(i0[0], i0[1], i0[2]), v(i1[0], i0[1], i0[2]), w[0]);
      const double c10 = lerp(v(i0[0], i1[1], i0[2]), v(i1[0], i1[1], i0[2]), w[0]);
      const double c01 = lerp(v(i0[0], i0[1], i1[2]), v(i1[0], i0[1], i1[2]), w[0]);
      const double c11 = lerp(v(i0[0], i1[1], i1[2]), v(i1[0], i1[1], i1[2]), w[0]);
      out[c] = lerp(lerp(c00, c10, w[1]), lerp(c01, c11, w[1]), w[2]);
    }
  }
};
}

//------------------------------------------------------------------------------
bool RenderComponentsReference(
  const ReferenceComponentsScene& scene, float* out, std::string& problem)
{
  vtkVolumeProperty* property = scene.Volume->GetProperty();
  const int count = scene.Scalars->GetNumberOfComponents();
  const bool twoD = property->GetTransferFunctionMode() == vtkVolumeProperty::TF_2D &&
    scene.BlendMode == vtkVolumeMapper::COMPOSITE_BLEND;
  if (!CheckComponents(property, count, scene.BlendMode, twoD, problem, scene.Scalars->GetName()))
  {
    return false;
  }
  Components comp;
  if (!SetUpComponents(property, scene.Settings, scene.Scalars, scene.BlendMode, comp, problem))
  {
    return false;
  }
  // A binary mask (vtkMedVisMask.h: the same checks and label rule as the mapper's), applied to
  // the combined sample.
  MaskSetUp mask;
  if (!SetUpMask(scene.Settings, scene.Image, property, scene.BlendMode, mask, problem) ||
    !CheckMaskComponents(mask, property, count, problem))
  {
    return false;
  }
  // One fine table per row, read linearly between entries (as the single-component reference).
  std::vector<std::vector<double>> tables(comp.Rows);
  for (int r = 0; r < comp.Rows; ++r)
  {
    tables[r].resize(static_cast<size_t>(TableSize) * 4);
    SampleFunctions(comp.Tables[r], TableSize, tables[r].data());
  }
  // Label maps (vtkMedVisMask.h): label L's row over component 0's window, with its overrides.
  const int labelRows = mask.Enabled && mask.Labels ? mask.Rows : 0;
  std::vector<Classification> labelClassifications(labelRows);
  std::vector<std::vector<double>> labelTables(labelRows);
  for (int label = 1; label < labelRows; ++label)
  {
    labelClassifications[label] = LabelClassification(property, comp.Tables[0], mask, label);
    labelTables[label].resize(static_cast<size_t>(TableSize) * 4);
    SampleFunctions(labelClassifications[label], TableSize, labelTables[label].data());
  }
  auto lookupIn = [&](const std::vector<double>& table, const Classification& cl, double t,
                    double rgba[4]) { ClassifyReference(table.data(), cl, t, rgba); };
  auto lookup = [&](int row, double t, double rgba[4])
  { lookupIn(tables[row], comp.Tables[row], t, rgba); };
  // Label gradient opacity (vtkMedVisMask.h): the component row 0 belongs to takes the label
  // rule in place of its own gradient opacity; per label row its function (label 0: the
  // property's, where it applies), through a table over [0, its last node] as goTables.
  const bool labelGradientOpacity = labelRows > 0 && mask.GradientOpacity;
  const int labelComponent = comp.Independent ? 0 : count - 1;
  std::vector<std::vector<double>> labelGoTables(labelGradientOpacity ? labelRows : 0);
  std::vector<double> labelGoRange(labelGoTables.size(), 1.0);
  for (int label = 0; label < static_cast<int>(labelGoTables.size()); ++label)
  {
    if (vtkPiecewiseFunction* f = LabelGradientOpacity(property, mask, label))
    {
      double range[2];
      f->GetRange(range);
      labelGoRange[label] = range[1] > 0.0 ? range[1] : 1.0;
      labelGoTables[label].resize(TableSize);
      for (int j = 0; j < TableSize; ++j)
      {
        labelGoTables[label][j] = f->GetValue(labelGoRange[label] * j / (TableSize - 1.0));
      }
    }
  }
  auto labelGoLookup = [&](int label, double g)
  {
    const std::vector<double>& table = labelGoTables[label];
    if (table.empty())
    {
      return 1.0; // no function: no gradient opacity
    }
    const double x = std::min(1.0, std::max(0.0, g / labelGoRange[label])) * (TableSize - 1);
    const int i = std::min(TableSize - 2, static_cast<int>(x));
    return table[i] + (x - i) * (table[i + 1] - table[i]);
  };

  // Surfaces: per component its lighting (the renderer's lights, its own material) and its
  // gradient-opacity table over [0, last node].
  Lighting lightings[4];
  std::vector<double> goTables[4];
  double goRange[4] = { 1, 1, 1, 1 };
  for (int c = 0; c < count; ++c)
  {
    SetUpLighting(property, scene.Renderer, scene.Lights, lightings[c]);
    lightings[c].Ambient = comp.Material[c][0];
    lightings[c].Diffuse = comp.Material[c][1];
    lightings[c].Specular = comp.Material[c][2];
    lightings[c].SpecularPower = comp.Material[c][3];
    if (comp.GradientOpacity[c])
    {
      double range[2];
      comp.GradientOpacity[c]->GetRange(range);
      goRange[c] = range[1] > 0.0 ? range[1] : 1.0;
      goTables[c].resize(TableSize);
      for (int j = 0; j < TableSize; ++j)
      {
        goTables[c][j] = comp.GradientOpacity[c]->GetValue(goRange[c] * j / (TableSize - 1.0));
      }
    }
  }
  auto goLookup = [&](int c, double g)
  {
    const double x = std::min(1.0, std::max(0.0, g / goRange[c])) * (TableSize - 1);
    const int i = std::min(TableSize - 2, static_cast<int>(x));
    return goTables[c][i] + (x - i) * (goTables[c][i + 1] - goTables[c][i]);
  };
  const bool surfaces = comp.AnyShade || comp.AnyGradientOpacity;
  // 2D transfer functions (vtkMedVisTransferFunction2D.h): the stacked tables, read as the GPU
  // reads them, and each component's gradient axis over its window.
  std::vector<float> texels2D;
  double gradientMax2D[4] = { 1, 1, 1, 1 };
  if (comp.TwoD)
  {
    StackTransferFunction2D(comp.Tables2D, texels2D);
    for (int c = 0; c < count; ++c)
    {
      gradientMax2D[c] = vtkMedVisReferenceRaycaster::TransferFunction2DGradientMax(
        comp.Window[c][1] - comp.Window[c][0], MeanSpacing(scene.Image));
    }
  }

  ComponentField field;
  const VolumeFrames frames = ComputeVolumeFrames(scene.Image, scene.Volume->GetMatrix());
  for (int a = 0; a < 3; ++a)
  {
    field.Dims[a] = frames.Dimensions[a];
  }
  field.Count = count;
  field.Nearest = property->GetInterpolationType() == VTK_NEAREST_INTERPOLATION;
  const vtkIdType voxels = static_cast<vtkIdType>(field.Dims[0]) * field.Dims[1] * field.Dims[2];
  field.Values.resize(static_cast<size_t>(voxels) * count);
  medvis::ParallelFor(0, voxels,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType v = begin; v < end; ++v)
      {
        for (int c = 0; c < count; ++c)
        {
          field.Values[static_cast<size_t>(v) * count + c] = scene.Scalars->GetComponent(v, c);
        }
      }
    });

  const int blend = scene.BlendMode;
  double averageLo[4] = { 0, 0, 0, 0 }, averageHi[4] = { 0, 0, 0, 0 };
  const double* average =
    (scene.Settings ? static_cast<vtkVolumeMapper*>(scene.Settings) : scene.Mapper)
      ->GetAverageIPScalarRange();
  double lo[4], invWidth[4];
  for (int c = 0; c < count; ++c)
  {
    lo[c] = comp.Window[c][0];
    invWidth[c] = 1.0 / (comp.Window[c][1] - comp.Window[c][0]);
    averageLo[c] = (std::min(average[0], average[1]) - lo[c]) * invWidth[c];
    averageHi[c] = (std::max(average[0], average[1]) - lo[c]) * invWidth[c];
  }
  const double invUnit0 = 1.0 / comp.UnitDistance[0];

  const double aspect = static_cast<double>(scene.Width) / scene.Height;
  const glm::dmat4 worldToNdc = ToGlm(
    scene.Renderer->GetActiveCamera()->GetCompositeProjectionTransformMatrix(aspect, -1.0, 1.0));
  const glm::dmat4 ndcToIndex = glm::inverse(worldToNdc * frames.IndexToWorld);
  const glm::dmat3 indexToWorldLinear(frames.IndexToWorld);
  const glm::dmat3 gradientToWorld = IndexGradientToWorld(frames.IndexToWorld);
  const glm::ivec3 dims(field.Dims[0], field.Dims[1], field.Dims[2]);
  const glm::dvec3 boxMax(field.Dims[0] - 1, field.Dims[1] - 1, field.Dims[2] - 1);
  const double stepIndex = 1.0 / scene.StepsPerVoxel;
  ClipPlaneSet clip;
  TransformClipPlanes(scene.Mapper->GetClippingPlanes(), frames.IndexToWorld, clip);
  vtkMedVisRaycastMapper* clipSettings = vtkMedVisRaycastMapper::SafeDownCast(scene.Mapper);
  const int clipMode = clipSettings ? clipSettings->GetClippingMode() : 0;
  const CropRegions crop = CropRegionsInIndex(scene.Mapper, scene.Image);
  // Slices: the plane in index space (vtkMedVisSlicePlane.h), as for one component.
  const bool slice = blend == vtkVolumeMapper::SLICE_BLEND;
  glm::dvec4 slicePlane(0.0);
  if (slice &&
    !SlicePlaneIn(property->GetSliceFunction(), frames.IndexToWorld, slicePlane, problem))
  {
    return false;
  }

  medvis::ParallelFor(0, scene.Height,
    [&](vtkIdType yBegin, vtkIdType yEnd)
    {
      for (vtkIdType y = yBegin; y < yEnd; ++y)
      {
        for (int x = 0; x < scene.Width; ++x)
        {
          float* px = out + 4 * (y * static_cast<vtkIdType>(scene.Width) + x);
          px[0] = px[1] = px[2] = px[3] = 0.f;
          const double nx = (x + 0.5) / scene.Width * 2.0 - 1.0;
          const double ny = (y + 0.5) / scene.Height * 2.0 - 1.0;
          const glm::dvec4 n = ndcToIndex * glm::dvec4(nx, ny, -1.0, 1.0);
          const glm::dvec4 f = ndcToIndex * glm::dvec4(nx, ny, 1.0, 1.0);
          const glm::dvec3 origin = glm::dvec3(n) / n.w;
          const glm::dvec3 dir = glm::dvec3(f) / f.w - origin;
          double sNear, sFar;
          if (!IntersectRayBox(origin, dir, glm::dvec3(0.0), boxMax, sNear, sFar))
          {
            continue;
          }
          double segments[2 * MaxRaySegments];
          int segmentCount = ClipSegments(clip.Planes, clipMode, origin, dir, std::max(0.0, sNear),
            std::min(1.0, sFar), segments);
          segmentCount = CropAllSegments(crop, origin, dir, segments, segmentCount);
          const double ds = stepIndex / glm::length(dir);
          const double worldPerS = glm::length(indexToWorldLinear * dir);
          const glm::dvec3 toEye = -glm::normalize(indexToWorldLinear * dir);
          // The mask's label at s (index point -> the mask's own index frame).
          auto labelAt = [&](double s)
          { return mask.Enabled ? LabelAt(mask, (origin + s * dir) * mask.IndexScale) : 0; };
          // Window-normalised component values at s.
          auto tAt = [&](double s, double t[4])
          {
            double v[4];
            field.Sample(origin + s * dir, v);
            for (int c = 0; c < 4; ++c)
            {
              t[c] = c < count ? (v[c] - lo[c]) * invWidth[c] : NaN;
            }
          };
          double t[4], rgba[4];
          double sCross;
          if (slice)
          {
            // The crossing's one sample, if visible, combined as the projections' extremes
            // (NaN components transparent).
            if (!SliceCrossing(slicePlane, origin, dir, sCross))
            {
              continue;
            }
            for (int k = 0; k < segmentCount; ++k)
            {
              if (sCross >= segments[2 * k] && sCross <= segments[2 * k + 1])
              {
                if (!SampleKept(mask, labelAt(sCross)))
                {
                  break; // outside a binary mask: transparent
                }
                tAt(sCross, t);
                if (comp.Independent)
                {
                  CombineProjection(comp, t, lookup, rgba);
                }
                else if (std::isnan(t[count - 1]))
                {
                  rgba[0] = rgba[1] = rgba[2] = rgba[3] = 0.0;
                }
                else
                {
                  CombineDependentProjection(comp, t[count - 1], t, lookup, rgba);
                }
                std::copy(rgba, rgba + 4, px);
                break;
              }
            }
          }
          else if (blend == vtkVolumeMapper::COMPOSITE_BLEND)
          {
            double rgb[3] = { 0, 0, 0 }, alpha = 0.0;
            for (int k = 0; k < segmentCount && alpha <= 1.0 - 1e-9; ++k)
            {
              // A segment that starts after the box entry on a clip plane: its samples within
              // the thickness are shaded with the plane's normal (vtkMedVisClipPlanes.h).
              glm::dvec3 cutNormal(0.0);
              const double cutStart = segments[2 * k];
              const bool onCutFace = scene.CutFaces && comp.AnyShade &&
                cutStart > std::max(0.0, sNear) + 1e-12 &&
                CutFaceNormal(
                  clip.Planes, origin + cutStart * dir, gradientToWorld, toEye, cutNormal);
              for (double s = segments[2 * k]; s < segments[2 * k + 1] && alpha <= 1.0 - 1e-9;)
              {
                const double next = std::min(s + ds, segments[2 * k + 1]);
                const double mid = 0.5 * (s + next);
                tAt(mid, t);
                const glm::dvec3 p = origin + mid * dir;
                // A label L > 0 mixes its row into row 0 (vtkMedVisMask.h).
                const int label = labelRows > 0 ? labelAt(mid) : 0;
                auto surface = [&](int c, double color[4])
                {
                  if (!surfaces && !labelGradientOpacity)
                  {
                    return;
                  }
                  auto sampleC = [&](const glm::dvec3& q)
                  {
                    double v[4];
                    field.Sample(q, v);
                    return v[c];
                  };
                  const glm::dvec3 g = gradientToWorld * IndexGradient(sampleC, p, dims);
                  if (labelGradientOpacity && c == labelComponent)
                  {
                    // Each part of the label mix with its own gradient opacity: the label's
                    // share f * a_L(t) of the opacity at this component's value.
                    double share = 0.0;
                    if (label > 0 && label < labelRows)
                    {
                      double l[4];
                      lookupIn(labelTables[label], labelClassifications[label], t[c], l);
                      share = mask.BlendFactor * l[3];
                    }
                    const double x = glm::length(g) * comp.GradientScale[c];
                    color[3] = std::max(0.0, color[3] - share) * labelGoLookup(0, x) +
                      (share > 0.0 ? share * labelGoLookup(label, x) : 0.0);
                  }
                  else if (comp.GradientOpacity[c])
                  {
                    color[3] *= goLookup(c, glm::length(g) * comp.GradientScale[c]);
                  }
                  if (comp.Shade[c] && color[3] > 0.0)
                  {
                    const glm::dvec3 normal =
                      onCutFace && (mid - cutStart) * glm::length(dir) < scene.CutFaceThickness
                      ? cutNormal
                      : (glm::length(g) > 0.0 ? -glm::normalize(g) : glm::dvec3(0.0));
                    const glm::dvec3 world(frames.IndexToWorld * glm::dvec4(p, 1.0));
                    const glm::dvec3 shaded = Shade(
                      lightings[c], glm::dvec3(color[0], color[1], color[2]), normal, world, toEye);
                    color[0] = shaded.x;
                    color[1] = shaded.y;
                    color[2] = shaded.z;
                  }
                };
                auto labelled = [&](int row, double tt, double color[4])
                {
                  lookup(row, tt, color);
                  if (row == 0 && label > 0 && label < labelRows)
                  {
                    double l[4];
                    lookupIn(labelTables[label], labelClassifications[label], tt, l);
                    for (int k = 0; k < 4; ++k)
                    {
                      color[k] = (1.0 - mask.BlendFactor) * color[k] + mask.BlendFactor * l[k];
                    }
                  }
                };
                // 2D transfer functions: table `row` at t and the |gradient| of its component
                // (dependent components: the one table, at the opacity component's gradient).
                auto lookup2D = [&](int row, double tt, double color[4])
                {
                  const int c = comp.Independent ? row : count - 1;
                  auto sampleC = [&](const glm::dvec3& q)
                  {
                    double v[4];
                    field.Sample(q, v);
                    return v[c];
                  };
                  const glm::dvec3 g = gradientToWorld * IndexGradient(sampleC, p, dims);
                  LookupTransferFunction2D(
                    comp.Tables2D, texels2D, row, tt, glm::length(g) / gradientMax2D[c], color);
                };
                if (comp.TwoD)
                {
                  ClassifySample(comp, t, lookup2D, surface, rgba);
                }
                else
                {
                  // Dependent RGBA: a label with a colour function of its own colours the sample
                  // by it at the opacity component's value (vtkMedVisMask.h).
                  auto direct = [&](double color[4])
                  {
                    if (label > 0 && label < labelRows &&
                      (mask.OwnColor[label >> 5] >> (label & 31) & 1u) != 0u)
                    {
                      double l[4];
                      lookupIn(labelTables[label], labelClassifications[label], t[count - 1], l);
                      for (int k = 0; k < 3; ++k)
                      {
                        color[k] = (1.0 - mask.BlendFactor) * color[k] + mask.BlendFactor * l[k];
                      }
                    }
                  };
                  ClassifySample(comp, t, labelled, surface, direct, rgba);
                }
                if (rgba[3] > 0.0)
                {
                  // A binary mask weighs the sample's opacity per unit distance (vtkMedVisMask.h).
                  const double w = SampleWeight(mask, labelAt(mid));
                  if (w < 1.0)
                  {
                    rgba[3] = w > 0.0
                      ? OpticalDepth(w * (std::isinf(rgba[3]) ? 1.0 : 1.0 - std::exp(-rgba[3])))
                      : 0.0;
                  }
                }
                if (rgba[3] > 0.0)
                {
                  const double a = std::isinf(rgba[3])
                    ? 1.0
                    : 1.0 - std::exp(-rgba[3] * (next - s) * worldPerS * invUnit0);
                  for (int c = 0; c < 3; ++c)
                  {
                    rgb[c] += (1.0 - alpha) * a * rgba[c];
                  }
                  alpha += (1.0 - alpha) * a;
                }
                s = next;
              }
            }
            for (int c = 0; c < 3; ++c)
            {
              // Clamped as the framebuffer clamps it: the samples' colours are not.
              px[c] = static_cast<float>(std::min(1.0, rgb[c]));
            }
            px[3] = static_cast<float>(alpha);
          }
          else if (blend == vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND ||
            blend == vtkVolumeMapper::MINIMUM_INTENSITY_BLEND)
          {
            const bool maximum = blend == vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND;
            double extreme[4] = { NaN, NaN, NaN, NaN };
            double at[4] = { NaN, NaN, NaN, NaN }; // dependent: the extreme sample's values
            bool any = false;
            // Samples in ray order (the first of equal extremes is the dependent colour's).
            auto take = [&](double s)
            {
              if (!SampleKept(mask, labelAt(s)))
              {
                return; // outside a binary mask: no candidate
              }
              tAt(s, t);
              if (!comp.Independent)
              {
                const double ta = t[count - 1];
                if (!std::isnan(ta) &&
                  (std::isnan(extreme[0]) || (maximum ? ta > extreme[0] : ta < extreme[0])))
                {
                  extreme[0] = ta;
                  std::copy(t, t + 4, at);
                  any = true;
                }
                return;
              }
              for (int c = 0; c < count; ++c)
              {
                if (!std::isnan(t[c]))
                {
                  extreme[c] = std::isnan(extreme[c])
                    ? t[c]
                    : (maximum ? std::max(extreme[c], t[c]) : std::min(extreme[c], t[c]));
                  any = true;
                }
              }
            };
            for (int k = 0; k < segmentCount; ++k)
            {
              const double s0 = segments[2 * k], s1 = segments[2 * k + 1];
              take(s0);
              for (double s = s0; s < s1;)
              {
                const double len = std::min(ds, s1 - s);
                take(s + 0.5 * len);
                s += len;
              }
              take(s1);
            }
            if (any)
            {
              if (comp.Independent)
              {
                CombineProjection(comp, extreme, lookup, rgba);
              }
              else
              {
                CombineDependentProjection(comp, extreme[0], at, lookup, rgba);
              }
              std::copy(rgba, rgba + 4, px);
            }
          }
          else
          {
            // Average and additive: per component, over the visible segments (midpoint rule).
            double weighted[4] = { 0, 0, 0, 0 }, length[4] = { 0, 0, 0, 0 };
            double sum[4] = { 0, 0, 0, 0 };
            auto total = [&]()
            {
              double g = 0.0;
              for (int c = 0; c < count; ++c)
              {
                g += comp.Weight[c] * sum[c];
              }
              return g;
            };
            const bool additive = blend == vtkVolumeMapper::ADDITIVE_BLEND;
            for (int k = 0; k < segmentCount && !(additive && total() >= 1.0); ++k)
            {
              for (double s = segments[2 * k]; s < segments[2 * k + 1];)
              {
                const double next = std::min(s + ds, segments[2 * k + 1]);
                tAt(0.5 * (s + next), t);
                // A binary mask's weight of the sample's term and length (vtkMedVisMask.h).
                const double w = SampleWeight(mask, labelAt(0.5 * (s + next)));
                if (!comp.Independent)
                {
                  // Dependent (vtkMedVisComponents.h): component 0's value weighted by the
                  // opacity component's opacity, as component 0 of the independent rule.
                  const double ta = t[count - 1];
                  lookup(0, std::isnan(ta) ? 0.0 : ta, rgba);
                  const double alpha = std::isnan(ta) ? 0.0 : rgba[3];
                  t[1] = t[2] = t[3] = NaN;
                  t[0] = std::isnan(ta) ? NaN : t[0];
                  rgba[3] = alpha;
                }
                for (int c = 0; c < count; ++c)
                {
                  if (std::isnan(t[c]))
                  {
                    continue;
                  }
                  if (comp.Independent)
                  {
                    lookup(c, t[c], rgba);
                  }
                  const double value = std::min(1.0, std::max(0.0, t[c]));
                  if (additive)
                  {
                    sum[c] += w * rgba[3] * (next - s) * worldPerS / comp.UnitDistance[c] * value;
                  }
                  else if (t[c] >= averageLo[c] && t[c] <= averageHi[c])
                  {
                    weighted[c] += w * (next - s) * rgba[3] * value;
                    length[c] += w * (next - s);
                  }
                }
                s = next;
                if (additive && total() >= 1.0)
                {
                  break;
                }
              }
            }
            double grey = 0.0;
            bool any = additive;
            for (int c = 0; c < count && !additive; ++c)
            {
              if (length[c] > 0.0)
              {
                grey += comp.Weight[c] * weighted[c] / length[c];
                any = true;
              }
            }
            grey = additive ? total() : grey;
            if (any && segmentCount > 0)
            {
              px[0] = px[1] = px[2] = static_cast<float>(std::min(1.0, std::max(0.0, grey)));
              px[3] = 1.f;
            }
          }
        }
      }
    });
  return true;
}

//------------------------------------------------------------------------------
bool RenderComponentsIsoSurface(const ReferenceComponentsScene& scene,
  vtkSmartPointer<vtkImageData>& rgba, vtkSmartPointer<vtkImageData>& depth, std::string& problem)
{
  vtkVolumeProperty* property = scene.Volume->GetProperty();
  const int count = scene.Scalars->GetNumberOfComponents();
  if (!CheckComponents(property, count, scene.BlendMode, false, problem, scene.Scalars->GetName()))
  {
    return false;
  }
  Components comp;
  if (!SetUpComponents(property, scene.Settings, scene.Scalars, scene.BlendMode, comp, problem))
  {
    return false;
  }
  const int m = comp.IsoComponent;

  // The component alone, on the same grid.
  vtkNew<vtkImageData> image;
  image->CopyStructure(scene.Image);
  vtkSmartPointer<vtkDataArray> values = vtkSmartPointer<vtkDataArray>::Take(
    vtkDataArray::CreateDataArray(scene.Scalars->GetDataType()));
  values->SetNumberOfComponents(1);
  values->SetNumberOfTuples(scene.Scalars->GetNumberOfTuples());
  values->CopyComponent(0, scene.Scalars, m);
  values->SetName("component");
  image->GetPointData()->SetScalars(values);

  // Its functions and material at index 0.
  vtkNew<vtkVolumeProperty> one;
  if (property->GetColorChannels(m) == 1)
  {
    one->SetColor(0, property->GetGrayTransferFunction(m));
  }
  else
  {
    one->SetColor(0, property->GetRGBTransferFunction(m));
  }
  one->SetScalarOpacity(0, property->GetScalarOpacity(m));
  one->SetScalarOpacityUnitDistance(0, property->GetScalarOpacityUnitDistance(m));
  if (comp.GradientOpacity[m])
  {
    one->SetGradientOpacity(0, comp.GradientOpacity[m]);
  }
  one->SetShade(0, property->GetShade(m));
  one->SetAmbient(0, property->GetAmbient(m));
  one->SetDiffuse(0, property->GetDiffuse(m));
  one->SetSpecular(0, property->GetSpecular(m));
  one->SetSpecularPower(0, property->GetSpecularPower(m));
  one->SetInterpolationType(property->GetInterpolationType());
  one->GetIsoSurfaceValues()->DeepCopy(property->GetIsoSurfaceValues());

  // The scene's clip planes, cropping, the component's window and the window overrides.
  vtkNew<vtkMedVisRaycastMapper> mapper;
  mapper->SetInputData(image);
  mapper->SetBlendMode(vtkVolumeMapper::ISOSURFACE_BLEND);
  mapper->SetClippingPlanes(scene.Mapper->GetClippingPlanes());
  mapper->SetCropping(scene.Mapper->GetCropping());
  mapper->SetCroppingRegionPlanes(scene.Mapper->GetCroppingRegionPlanes());
  mapper->SetCroppingRegionFlags(scene.Mapper->GetCroppingRegionFlags());
  if (auto* own = vtkMedVisRaycastMapper::SafeDownCast(scene.Mapper))
  {
    mapper->SetClippingMode(own->GetClippingMode());
  }
  mapper->SetWindow(comp.Window[m][0], comp.Window[m][1]);
  if (vtkMedVisRaycastMapper* s = scene.Settings)
  {
    // A binary mask: a crossing outside is no surface, as for one component (vtkMedVisMask.h).
    mapper->SetMaskInput(s->GetMaskInput());
    mapper->SetMaskType(s->GetMaskType());
    mapper->SetMaskBlendFactor(s->GetMaskBlendFactor());
    mapper->SetSmoothLabelBoundaries(s->GetSmoothLabelBoundaries());
    if (s->GetUseBelowWindowOpacity())
    {
      mapper->SetBelowWindowOpacity(s->GetBelowWindowOpacity());
    }
    if (s->GetUseAboveWindowOpacity())
    {
      mapper->SetAboveWindowOpacity(s->GetAboveWindowOpacity());
    }
    if (s->GetUseBelowWindowColor())
    {
      const double* c = s->GetBelowWindowColor();
      mapper->SetBelowWindowColor(c[0], c[1], c[2]);
    }
    if (s->GetUseAboveWindowColor())
    {
      const double* c = s->GetAboveWindowColor();
      mapper->SetAboveWindowColor(c[0], c[1], c[2]);
    }
  }
  vtkNew<vtkVolume> volume;
  vtkNew<vtkMatrix4x4> matrix;
  matrix->DeepCopy(scene.Volume->GetMatrix());
  volume->SetUserMatrix(matrix);
  volume->SetMapper(mapper);
  volume->SetProperty(one);

  vtkNew<vtkMedVisReferenceRaycaster> reference;
  reference->SetRenderer(scene.Renderer);
  reference->SetVolume(volume);
  reference->SetLights(scene.Lights);
  reference->SetStepsPerVoxel(scene.StepsPerVoxel);
  reference->SetSize(scene.Width, scene.Height);
  if (!reference->Render())
  {
    problem = "The reference of the component's isosurface did not render.";
    return false;
  }
  rgba = reference->GetOutput();
  depth = reference->GetDepth();
  return true;
}
}

#include "vtkMedVisGradientHistogram.h"

#include "Private/vtkMedVisRayGeometry.h"
#include "Private/vtkMedVisShading.h"

#include "Private/vtkMedVisParallelFor.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkSMPThreadLocal.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

vtkStandardNewMacro(vtkMedVisGradientHistogram);

namespace
{
// |g| at every voxel of a typed scalar array, through `visit(index, value, |g|)`.
template <typename T, typename Visit>
void ForEachVoxel(const T* values, const glm::ivec3& dims, const glm::dmat3& gradientToWorld,
  vtkIdType begin, vtkIdType end, const Visit& visit)
{
  const vtkIdType nx = dims.x, nxy = static_cast<vtkIdType>(dims.x) * dims.y;
  auto sample = [&](const glm::dvec3& q)
  {
    // q is a grid point (integer coordinates inside the box): no interpolation needed.
    const vtkIdType i = static_cast<vtkIdType>(q.x + 0.5), j = static_cast<vtkIdType>(q.y + 0.5),
                    k = static_cast<vtkIdType>(q.z + 0.5);
    return static_cast<double>(values[k * nxy + j * nx + i]);
  };
  for (vtkIdType id = begin; id < end; ++id)
  {
    const glm::dvec3 p(static_cast<double>(id % nx), static_cast<double>((id / nx) % dims.y),
      static_cast<double>(id / nxy));
    const glm::dvec3 g = gradientToWorld * medvis::IndexGradient(sample, p, dims);
    visit(id, static_cast<double>(values[id]), glm::length(g));
  }
}

template <typename T>
void Compute(const T* values, const glm::ivec3& dims, const glm::dmat3& gradientToWorld,
  double valueRange[2], double gradientRange[2], bool autoValue, bool autoGradient, int nv, int ng,
  std::vector<double>& counts, vtkIdType& counted)
{
  const vtkIdType n = static_cast<vtkIdType>(dims.x) * dims.y * dims.z;
  if (autoValue || autoGradient)
  {
    // min value, max value, max |g|
    vtkSMPThreadLocal<std::array<double, 3>> extremes(
      std::array<double, 3>{ { VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX, 0.0 } });
    medvis::ParallelFor(0, n,
      [&](vtkIdType begin, vtkIdType end)
      {
        auto& e = extremes.Local();
        ForEachVoxel(values, dims, gradientToWorld, begin, end,
          [&](vtkIdType, double v, double g)
          {
            if (std::isfinite(v))
            {
              e[0] = std::min(e[0], v);
              e[1] = std::max(e[1], v);
            }
            if (std::isfinite(g))
            {
              e[2] = std::max(e[2], g);
            }
          });
      });
    double mn = VTK_DOUBLE_MAX, mx = -VTK_DOUBLE_MAX, gmax = 0.0;
    for (const auto& e : extremes)
    {
      if (e[0] <= e[1])
      {
        mn = std::min(mn, e[0]);
        mx = std::max(mx, e[1]);
      }
      gmax = std::max(gmax, e[2]);
    }
    if (!(mn <= mx))
    {
      mn = 0.0;
      mx = 1.0;
    }
    if (autoValue)
    {
      valueRange[0] = mn;
      valueRange[1] = mx > mn ? mx : mn + 1.0;
    }
    if (autoGradient)
    {
      gradientRange[0] = 0.0;
      gradientRange[1] = gmax > 0.0 ? gmax : 1.0;
    }
  }
  const double v0 = valueRange[0], vScale = nv / (valueRange[1] - valueRange[0]);
  const double g0 = gradientRange[0], gScale = ng / (gradientRange[1] - gradientRange[0]);
  vtkSMPThreadLocal<std::vector<double>> local;
  vtkSMPThreadLocal<vtkIdType> localCounted(0);
  medvis::ParallelFor(0, n,
    [&](vtkIdType begin, vtkIdType end)
    {
      auto& h = local.Local();
      if (h.empty())
      {
        h.assign(static_cast<size_t>(nv) * ng, 0.0);
      }
      vtkIdType& c = localCounted.Local();
      ForEachVoxel(values, dims, gradientToWorld, begin, end,
        [&](vtkIdType, double v, double g)
        {
          if (!std::isfinite(v) || !std::isfinite(g) || v < valueRange[0] || v > valueRange[1] ||
            g < gradientRange[0] || g > gradientRange[1])
          {
            return;
          }
          const int i = std::min(nv - 1, static_cast<int>((v - v0) * vScale));
          const int j = std::min(ng - 1, static_cast<int>((g - g0) * gScale));
          h[static_cast<size_t>(j) * nv + i] += 1.0;
          ++c;
        });
    });
  counts.assign(static_cast<size_t>(nv) * ng, 0.0);
  for (const auto& h : local)
  {
    for (size_t i = 0; i < h.size(); ++i)
    {
      counts[i] += h[i];
    }
  }
  counted = 0;
  for (vtkIdType c : localCounted)
  {
    counted += c;
  }
}
}

//------------------------------------------------------------------------------
vtkMedVisGradientHistogram::vtkMedVisGradientHistogram()
  : ValueBins(256)
  , GradientBins(256)
  , ValueRange{ 0.0, 0.0 }
  , GradientMagnitudeRange{ 0.0, 0.0 }
  , LastValueRange{ 0.0, 0.0 }
  , LastGradientMagnitudeRange{ 0.0, 0.0 }
  , LastCountedVoxels(0)
{
}

//------------------------------------------------------------------------------
int vtkMedVisGradientHistogram::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  return 1;
}

//------------------------------------------------------------------------------
int vtkMedVisGradientHistogram::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  const int extent[6] = { 0, this->ValueBins - 1, 0, this->GradientBins - 1, 0, 0 };
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  vtkDataObject::SetPointDataActiveScalarInfo(outInfo, VTK_FLOAT, 1);
  return 1;
}

//------------------------------------------------------------------------------
int vtkMedVisGradientHistogram::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  // Gradients need the neighbours: always the whole input.
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  if (inInfo->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
  {
    inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(),
      inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()), 6);
  }
  return 1;
}

//------------------------------------------------------------------------------
int vtkMedVisGradientHistogram::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* input = vtkImageData::GetData(inputVector[0]);
  vtkImageData* output = vtkImageData::GetData(outputVector);
  vtkDataArray* scalars = input ? input->GetPointData()->GetScalars() : nullptr;
  if (!scalars || scalars->GetNumberOfComponents() != 1 || scalars->GetNumberOfTuples() == 0)
  {
    vtkErrorMacro("The input needs non-empty one-component point scalars.");
    return 0;
  }
  const bool autoValue = !(this->ValueRange[0] < this->ValueRange[1]);
  const bool autoGradient = !(this->GradientMagnitudeRange[0] < this->GradientMagnitudeRange[1]);
  double valueRange[2] = { this->ValueRange[0], this->ValueRange[1] };
  double gradientRange[2] = { this->GradientMagnitudeRange[0], this->GradientMagnitudeRange[1] };
  const medvis::VolumeFrames frames = medvis::ComputeVolumeFrames(input, nullptr);
  const glm::dmat3 gradientToWorld = medvis::IndexGradientToWorld(frames.IndexToWorld);
  std::vector<double> counts;
  vtkIdType counted = 0;
  const int nv = this->ValueBins, ng = this->GradientBins;
  switch (scalars->GetDataType())
  {
    vtkTemplateMacro(Compute(static_cast<const VTK_TT*>(scalars->GetVoidPointer(0)),
      frames.Dimensions, gradientToWorld, valueRange, gradientRange, autoValue, autoGradient, nv,
      ng, counts, counted));
    default:
      vtkErrorMacro("Unsupported scalar type " << scalars->GetDataTypeAsString());
      return 0;
  }

  output->SetExtent(0, nv - 1, 0, ng - 1, 0, 0);
  const double bw = (valueRange[1] - valueRange[0]) / nv;
  const double bh = (gradientRange[1] - gradientRange[0]) / ng;
  output->SetOrigin(valueRange[0] + 0.5 * bw, gradientRange[0] + 0.5 * bh, 0.0);
  output->SetSpacing(bw, bh, 1.0);
  vtkNew<vtkFloatArray> logCount;
  logCount->SetName("LogCount");
  logCount->SetNumberOfTuples(static_cast<vtkIdType>(nv) * ng);
  for (size_t i = 0; i < counts.size(); ++i)
  {
    logCount->SetValue(static_cast<vtkIdType>(i), static_cast<float>(std::log1p(counts[i])));
  }
  output->GetPointData()->SetScalars(logCount);
  vtkNew<vtkDoubleArray> valueArray, gradientArray;
  valueArray->SetName("ValueRange");
  valueArray->SetNumberOfTuples(2);
  valueArray->SetValue(0, valueRange[0]);
  valueArray->SetValue(1, valueRange[1]);
  gradientArray->SetName("GradientMagnitudeRange");
  gradientArray->SetNumberOfTuples(2);
  gradientArray->SetValue(0, gradientRange[0]);
  gradientArray->SetValue(1, gradientRange[1]);
  output->GetFieldData()->AddArray(valueArray);
  output->GetFieldData()->AddArray(gradientArray);
  std::copy(valueRange, valueRange + 2, this->LastValueRange);
  std::copy(gradientRange, gradientRange + 2, this->LastGradientMagnitudeRange);
  this->LastCountedVoxels = counted;
  return 1;
}

//------------------------------------------------------------------------------
void vtkMedVisGradientHistogram::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ValueBins: " << this->ValueBins << "\n";
  os << indent << "GradientBins: " << this->GradientBins << "\n";
  os << indent << "ValueRange: " << this->ValueRange[0] << " " << this->ValueRange[1] << "\n";
  os << indent << "GradientMagnitudeRange: " << this->GradientMagnitudeRange[0] << " "
     << this->GradientMagnitudeRange[1] << "\n";
  os << indent << "LastValueRange: " << this->LastValueRange[0] << " " << this->LastValueRange[1]
     << "\n";
  os << indent << "LastGradientMagnitudeRange: " << this->LastGradientMagnitudeRange[0] << " "
     << this->LastGradientMagnitudeRange[1] << "\n";
  os << indent << "LastCountedVoxels: " << this->LastCountedVoxels << "\n";
}

#include "vtkMedVisShrinkStackFilter.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMatrix3x3.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

vtkStandardNewMacro(vtkMedVisShrinkStackFilter);

namespace
{
// The output's size and placement, from the input's whole extent and geometry (one definition
// for RequestInformation and RequestData).
struct ShrinkStackGeometry
{
  int In[3];  // input dimensions
  int Out[3]; // output dimensions
  double Origin[3];
  double Spacing[3];

  ShrinkStackGeometry(const int extent[6], const double origin[3], const double spacing[3],
    const double direction[9], int f, int copies)
  {
    for (int a = 0; a < 3; ++a)
    {
      this->In[a] = extent[2 * a + 1] - extent[2 * a] + 1;
    }
    this->Out[0] = (this->In[0] + f - 1) / f;
    this->Out[1] = (this->In[1] + f - 1) / f;
    this->Out[2] = this->In[2] * copies;
    // The output's index 0 is the first block's centre: the input's first voxel (its extent
    // need not start at 0) moved (f - 1) / 2 voxels along x and y, in the direction matrix's
    // frame.
    const double index[3] = { extent[0] + 0.5 * (f - 1), extent[2] + 0.5 * (f - 1),
      static_cast<double>(extent[4]) };
    for (int r = 0; r < 3; ++r)
    {
      this->Origin[r] = origin[r];
      for (int c = 0; c < 3; ++c)
      {
        this->Origin[r] += direction[3 * r + c] * index[c] * spacing[c];
      }
    }
    this->Spacing[0] = spacing[0] * f;
    this->Spacing[1] = spacing[1] * f;
    this->Spacing[2] = spacing[2];
  }
};

// Block means of `in` (dimensions d, nc components) into the first nx * ny * d[2] tuples of out.
template <typename T>
void ShrinkValues(const T* in, const int d[3], int nc, int f, int nx, int ny, T* out)
{
  for (int z = 0; z < d[2]; ++z)
    for (int y = 0; y < ny; ++y)
      for (int x = 0; x < nx; ++x)
        for (int c = 0; c < nc; ++c)
        {
          double sum = 0.0;
          int count = 0;
          for (int j = y * f; j < std::min(d[1], (y + 1) * f); ++j)
            for (int i = x * f; i < std::min(d[0], (x + 1) * f); ++i, ++count)
            {
              sum +=
                static_cast<double>(in[((static_cast<size_t>(z) * d[1] + j) * d[0] + i) * nc + c]);
            }
          const double mean = sum / count;
          *out++ = static_cast<T>(std::numeric_limits<T>::is_integer ? std::round(mean) : mean);
        }
}
}

vtkMedVisShrinkStackFilter::vtkMedVisShrinkStackFilter()
  : ShrinkFactor(1)
  , Copies(1)
{
}

int vtkMedVisShrinkStackFilter::RequestInformation(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  int extent[6];
  inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent);
  double origin[3] = { 0, 0, 0 }, spacing[3] = { 1, 1, 1 };
  double direction[9] = { 1, 0, 0, 0, 1, 0, 0, 0, 1 };
  if (inInfo->Has(vtkDataObject::ORIGIN()))
  {
    inInfo->Get(vtkDataObject::ORIGIN(), origin);
  }
  if (inInfo->Has(vtkDataObject::SPACING()))
  {
    inInfo->Get(vtkDataObject::SPACING(), spacing);
  }
  if (inInfo->Has(vtkDataObject::DIRECTION()))
  {
    inInfo->Get(vtkDataObject::DIRECTION(), direction);
  }
  const ShrinkStackGeometry g(extent, origin, spacing, direction, this->ShrinkFactor, this->Copies);
  const int outExtent[6] = { 0, g.Out[0] - 1, 0, g.Out[1] - 1, 0, g.Out[2] - 1 };
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), outExtent, 6);
  outInfo->Set(vtkDataObject::ORIGIN(), g.Origin, 3);
  outInfo->Set(vtkDataObject::SPACING(), g.Spacing, 3);
  outInfo->Set(vtkDataObject::DIRECTION(), direction, 9);
  return 1;
}

int vtkMedVisShrinkStackFilter::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  // Every output voxel may need any input slice (the copies repeat all of them): the whole input.
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  int extent[6];
  inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent);
  inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), extent, 6);
  return 1;
}

int vtkMedVisShrinkStackFilter::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* input = vtkImageData::GetData(inputVector[0]);
  vtkImageData* output = vtkImageData::GetData(outputVector);
  vtkDataArray* src = input ? input->GetPointData()->GetScalars() : nullptr;
  if (!src || input->GetNumberOfPoints() == 0)
  {
    vtkErrorMacro("The input has no point scalars.");
    return 0;
  }
  const int f = this->ShrinkFactor, n = this->Copies;
  double direction[9];
  std::copy_n(input->GetDirectionMatrix()->GetData(), 9, direction);
  const ShrinkStackGeometry g(
    input->GetExtent(), input->GetOrigin(), input->GetSpacing(), direction, f, n);
  const int nc = src->GetNumberOfComponents();
  const vtkIdType copyTuples = static_cast<vtkIdType>(g.Out[0]) * g.Out[1] * g.In[2];

  vtkSmartPointer<vtkDataArray> values;
  values.TakeReference(src->NewInstance());
  values->SetNumberOfComponents(nc);
  values->SetName(src->GetName());
  // Allocate, not SetNumberOfTuples: a volume too large for the memory is an error, not a crash.
  if (!values->Allocate(copyTuples * nc * n))
  {
    vtkErrorMacro("Not enough memory for " << g.Out[0] << "x" << g.Out[1] << "x" << g.Out[2]
                                           << " voxels of " << nc << " component(s).");
    output->Initialize();
    return 0;
  }
  values->SetNumberOfTuples(copyTuples * n);

  // Step 1: the first copy (reduced, or the input as it is).
  void* first = values->GetVoidPointer(0);
  const size_t copyBytes = static_cast<size_t>(copyTuples) * nc * src->GetDataTypeSize();
  if (f == 1)
  {
    std::memcpy(first, src->GetVoidPointer(0), copyBytes);
  }
  else
  {
    switch (src->GetDataType())
    {
      vtkTemplateMacro(ShrinkValues(static_cast<const VTK_TT*>(src->GetVoidPointer(0)), g.In, nc, f,
        g.Out[0], g.Out[1], static_cast<VTK_TT*>(first)));
      default:
        vtkErrorMacro("Scalars of type " << src->GetDataTypeAsString() << " are not supported.");
        output->Initialize();
        return 0;
    }
  }
  // Step 2: the other copies, byte for byte.
  auto* bytes = static_cast<unsigned char*>(first);
  for (int i = 1; i < n; ++i)
  {
    std::memcpy(bytes + i * copyBytes, first, copyBytes);
  }

  output->SetExtent(0, g.Out[0] - 1, 0, g.Out[1] - 1, 0, g.Out[2] - 1);
  output->SetOrigin(g.Origin);
  output->SetSpacing(g.Spacing);
  output->SetDirectionMatrix(direction);
  output->GetPointData()->SetScalars(values);
  return 1;
}

void vtkMedVisShrinkStackFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ShrinkFactor: " << this->ShrinkFactor << "\n";
  os << indent << "Copies: " << this->Copies << "\n";
}

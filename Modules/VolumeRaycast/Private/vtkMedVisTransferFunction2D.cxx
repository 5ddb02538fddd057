#include "Private/vtkMedVisTransferFunction2D.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkPointData.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace medvis
{
//------------------------------------------------------------------------------
bool SetUpTransferFunction2D(
  vtkVolumeProperty* property, int count, TransferFunction2D& out, std::string& problem)
{
  out = TransferFunction2D();
  for (int i = 0; i < count; ++i)
  {
    vtkImageData* image = property->GetTransferFunction2D(i);
    int dims[3] = { 0, 0, 0 };
    if (image)
    {
      image->GetDimensions(dims);
    }
    vtkDataArray* a = image ? image->GetPointData()->GetScalars() : nullptr;
    if (!a || a->GetDataType() != VTK_FLOAT || a->GetNumberOfComponents() != 4 || dims[0] < 1 ||
      dims[1] < 1 || dims[2] != 1 ||
      a->GetNumberOfTuples() < static_cast<vtkIdType>(dims[0]) * dims[1])
    {
      std::ostringstream msg;
      msg << "The 2D transfer function (TF_2D) of component " << i;
      if (image)
      {
        msg << " is not a float RGBA vtkImageData of nx x ny x 1.";
      }
      else
      {
        msg << " is missing (vtkVolumeProperty::SetTransferFunction2D(" << i
            << ", image), a float RGBA vtkImageData of nx x ny x 1; with IndependentComponents "
               "on every component reads its own table, off all read table 0).";
      }
      problem = msg.str();
      return false;
    }
    out.Images[i] = image;
    out.Dims[i][0] = dims[0];
    out.Dims[i][1] = dims[1];
    out.FirstRow[i] = out.Height;
    out.Height += dims[1];
    out.Width = std::max(out.Width, dims[0]);
  }
  out.Count = count;
  return true;
}

//------------------------------------------------------------------------------
void StackTransferFunction2D(const TransferFunction2D& tables, std::vector<float>& texels)
{
  texels.assign(static_cast<size_t>(tables.Width) * tables.Height * 4, 0.f);
  for (int k = 0; k < tables.Count; ++k)
  {
    vtkDataArray* a = tables.Images[k]->GetPointData()->GetScalars();
    const int nx = tables.Dims[k][0];
    for (int j = 0; j < tables.Dims[k][1]; ++j)
    {
      float* row = &texels[(static_cast<size_t>(tables.FirstRow[k] + j) * tables.Width) * 4];
      for (int i = 0; i < nx; ++i)
      {
        for (int c = 0; c < 4; ++c)
        {
          const double v = a->GetComponent(static_cast<vtkIdType>(j) * nx + i, c);
          row[4 * i + c] = static_cast<float>(std::min(1.0, std::max(0.0, v)));
        }
      }
    }
  }
}

//------------------------------------------------------------------------------
void TransferFunction2DMap(const TransferFunction2D& tables, int k, double map[4])
{
  const double w = tables.Width, h = tables.Height;
  map[0] = (tables.Dims[k][0] - 1.0) / w;
  map[1] = (tables.Dims[k][1] - 1.0) / h;
  map[2] = 0.5 / w;
  map[3] = (tables.FirstRow[k] + 0.5) / h;
}

//------------------------------------------------------------------------------
void LookupTransferFunction2D(const TransferFunction2D& tables, const std::vector<float>& texels,
  int k, double x, double y, double rgba[4])
{
  // Texel coordinates of the (clamped) point: the table's texel centres span its columns
  // 0 .. nx - 1 and rows FirstRow .. FirstRow + ny - 1, so the bilinear footprint stays inside it.
  const double cx = std::min(1.0, std::max(0.0, x)) * (tables.Dims[k][0] - 1.0);
  const double cy =
    tables.FirstRow[k] + std::min(1.0, std::max(0.0, y)) * (tables.Dims[k][1] - 1.0);
  const int x0 = std::min(tables.Dims[k][0] - 1, static_cast<int>(std::floor(cx)));
  const int y0 =
    std::min(tables.FirstRow[k] + tables.Dims[k][1] - 1, static_cast<int>(std::floor(cy)));
  const int x1 = std::min(tables.Dims[k][0] - 1, x0 + 1);
  const int y1 = std::min(tables.FirstRow[k] + tables.Dims[k][1] - 1, y0 + 1);
  const double wx = cx - x0, wy = cy - y0;
  auto at = [&](int i, int j, int c)
  { return static_cast<double>(texels[(static_cast<size_t>(j) * tables.Width + i) * 4 + c]); };
  for (int c = 0; c < 4; ++c)
  {
    const double lo = at(x0, y0, c) * (1.0 - wx) + at(x1, y0, c) * wx;
    const double hi = at(x0, y1, c) * (1.0 - wx) + at(x1, y1, c) * wx;
    rgba[c] = lo * (1.0 - wy) + hi * wy;
  }
}

//------------------------------------------------------------------------------
double MeanSpacing(vtkImageData* image)
{
  double spacing[3];
  image->GetSpacing(spacing);
  const double mean = (std::abs(spacing[0]) + std::abs(spacing[1]) + std::abs(spacing[2])) / 3.0;
  return mean > 0.0 ? mean : 1.0;
}
}

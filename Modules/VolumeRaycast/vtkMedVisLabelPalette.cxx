#include "vtkMedVisLabelPalette.h"

#include "vtkColorTransferFunction.h"
#include "vtkDataArray.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPiecewiseFunction.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <vector>

vtkStandardNewMacro(vtkMedVisLabelPalette);

namespace
{
// Distinct under the composite blend over grey CT: red, green, blue, yellow, violet, cyan,
// orange, grey.
const double Palette[8][3] = { { 0.9, 0.3, 0.25 }, { 0.3, 0.75, 0.3 }, { 0.3, 0.5, 1.0 },
  { 0.95, 0.8, 0.3 }, { 0.8, 0.4, 0.9 }, { 0.3, 0.85, 0.85 }, { 1.0, 0.6, 0.3 },
  { 0.6, 0.6, 0.6 } };
}

void vtkMedVisLabelPalette::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfColors: " << GetNumberOfColors() << "\n";
}

void vtkMedVisLabelPalette::GetColor(int label, double rgb[3])
{
  const double* c = Palette[(std::max(label, 1) - 1) % 8];
  std::copy(c, c + 3, rgb);
}

int vtkMedVisLabelPalette::FindLabels(vtkDataArray* values, vtkIntArray* labels)
{
  if (labels)
  {
    labels->Initialize();
  }
  if (!values)
  {
    return 0;
  }
  std::vector<bool> present(256, false);
  for (vtkIdType i = 0; i < values->GetNumberOfTuples(); ++i)
  {
    const double v = values->GetComponent(i, 0);
    if (v >= 1.0 && v <= 255.0)
    {
      present[static_cast<int>(v)] = true;
    }
  }
  int count = 0;
  for (int label = 1; label < 256; ++label)
  {
    if (present[label])
    {
      ++count;
      if (labels)
      {
        labels->InsertNextValue(label);
      }
    }
  }
  return count;
}

void vtkMedVisLabelPalette::SetColor(vtkVolumeProperty* property, int label, double lo, double hi)
{
  if (!property || label < 1)
  {
    return;
  }
  double c[3];
  GetColor(label, c);
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(lo, c[0], c[1], c[2]);
  color->AddRGBPoint(hi > lo ? hi : lo + 1.0, c[0], c[1], c[2]);
  property->SetLabelColor(label, color);
}

void vtkMedVisLabelPalette::SetOpacity(vtkVolumeProperty* property, int label, double factor)
{
  if (!property || label < 1)
  {
    return;
  }
  factor = std::min(1.0, std::max(0.0, factor));
  vtkPiecewiseFunction* source = property->GetScalarOpacity();
  vtkNew<vtkPiecewiseFunction> opacity;
  const int n = source ? source->GetSize() : 0;
  for (int i = 0; i < n; ++i)
  {
    double node[4]; // x, y, midpoint, sharpness
    source->GetNodeValue(i, node);
    opacity->AddPoint(node[0], node[1] * factor, node[2], node[3]);
  }
  if (n == 0)
  {
    opacity->AddPoint(0.0, 0.0);
  }
  opacity->SetClamping(source ? source->GetClamping() : 1);
  property->SetLabelScalarOpacity(label, opacity);
}

int vtkMedVisLabelPalette::SetColors(
  vtkVolumeProperty* property, vtkDataArray* values, double lo, double hi, vtkIntArray* labels)
{
  vtkNew<vtkIntArray> found;
  vtkIntArray* list = labels ? labels : found.Get();
  const int count = FindLabels(values, list);
  for (vtkIdType i = 0; i < list->GetNumberOfValues(); ++i)
  {
    SetColor(property, list->GetValue(i), lo, hi);
  }
  return count;
}

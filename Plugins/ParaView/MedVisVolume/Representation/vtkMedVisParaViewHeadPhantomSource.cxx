#include "vtkMedVisParaViewHeadPhantomSource.h"

#include "vtkAlgorithm.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"

vtkStandardNewMacro(vtkMedVisParaViewHeadPhantomSource);

//------------------------------------------------------------------------------
int vtkMedVisParaViewHeadPhantomSource::RequestInformation(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  if (!this->Superclass::RequestInformation(request, inputVector, outputVector))
  {
    return 0;
  }
  // ExecuteDataWithInformation fills exactly the update extent from global indices.
  if (this->SplitAcrossRanks)
  {
    outputVector->GetInformationObject(0)->Set(vtkAlgorithm::CAN_PRODUCE_SUB_EXTENT(), 1);
  }
  return 1;
}

//------------------------------------------------------------------------------
void vtkMedVisParaViewHeadPhantomSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SplitAcrossRanks: " << this->SplitAcrossRanks << "\n";
}

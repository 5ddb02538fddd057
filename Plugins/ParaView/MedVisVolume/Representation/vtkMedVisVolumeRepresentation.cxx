#include "vtkMedVisVolumeRepresentation.h"

#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMedVisParaViewRaycastMapper.h"
#include "vtkMultiProcessController.h"
#include "vtkObjectFactory.h"
#include "vtkPVLODVolume.h"
#include "vtkPlane.h"
#include "vtkPlaneCollection.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkVolumeMapper.h"

#include <algorithm>
#include <sstream>

vtkStandardNewMacro(vtkMedVisVolumeRepresentation);

//------------------------------------------------------------------------------
vtkMedVisVolumeRepresentation::vtkMedVisVolumeRepresentation()
{
  // The superclass made ParaView's own mapper; ours replaces it before any data arrives, and
  // every setting the superclass forwards (scalar array, cropping, the property) reaches it.
  auto mapper = vtkSmartPointer<vtkMedVisParaViewRaycastMapper>::New();
  this->MedVisMapper = mapper;
  this->VolumeMapper = mapper;
  // Every rank samples its piece on the lattice one mapper would use for the whole volume (on
  // one rank too, so that 1 and N ranks sample the same points): no seam from restarting the
  // samples at each piece's entry.
  mapper->GlobalSampleLatticeOn();
}

//------------------------------------------------------------------------------
vtkMedVisVolumeRepresentation::~vtkMedVisVolumeRepresentation() = default;

//------------------------------------------------------------------------------
void vtkMedVisVolumeRepresentation::SetMedVisWindow(double lo, double hi)
{
  if (lo < hi)
  {
    this->MedVisMapper->SetWindow(lo, hi);
  }
  else
  {
    this->MedVisMapper->ResetWindow();
  }
  this->Modified();
}

void vtkMedVisVolumeRepresentation::SetMedVisBelowWindowOpacity(double opacity)
{
  if (opacity < 0.0)
  {
    this->MedVisMapper->ClearBelowWindowOpacity();
  }
  else
  {
    this->MedVisMapper->SetBelowWindowOpacity(opacity);
  }
  this->Modified();
}

void vtkMedVisVolumeRepresentation::SetMedVisAboveWindowOpacity(double opacity)
{
  if (opacity < 0.0)
  {
    this->MedVisMapper->ClearAboveWindowOpacity();
  }
  else
  {
    this->MedVisMapper->SetAboveWindowOpacity(opacity);
  }
  this->Modified();
}

void vtkMedVisVolumeRepresentation::SetMedVisBelowWindowColor(double r, double g, double b)
{
  if (r < 0.0)
  {
    this->MedVisMapper->ClearBelowWindowColor();
  }
  else
  {
    this->MedVisMapper->SetBelowWindowColor(r, g, b);
  }
  this->Modified();
}

void vtkMedVisVolumeRepresentation::SetMedVisAboveWindowColor(double r, double g, double b)
{
  if (r < 0.0)
  {
    this->MedVisMapper->ClearAboveWindowColor();
  }
  else
  {
    this->MedVisMapper->SetAboveWindowColor(r, g, b);
  }
  this->Modified();
}

//------------------------------------------------------------------------------
void vtkMedVisVolumeRepresentation::SetMedVisBlendMode(int mode)
{
  // Applied in UpdateMapperParameters, where the number of ranks is known to matter.
  if (this->MedVisBlendMode != mode)
  {
    this->MedVisBlendMode = mode;
    this->Modified();
  }
}

void vtkMedVisVolumeRepresentation::SetMedVisMuWater(double mu)
{
  this->MedVisMapper->SetMuWater(mu);
  this->Modified();
}

void vtkMedVisVolumeRepresentation::SetMedVisSampleDistance(double distance)
{
  if (distance > 0.0)
  {
    this->MedVisMapper->AutoAdjustSampleDistancesOff();
    this->MedVisMapper->SetSampleDistance(distance);
  }
  else
  {
    this->MedVisMapper->AutoAdjustSampleDistancesOn();
  }
  this->Modified();
}

void vtkMedVisVolumeRepresentation::SetMedVisEmptySpaceSkipping(int on)
{
  this->MedVisMapper->SetEmptySpaceSkipping(on != 0);
  this->Modified();
}

void vtkMedVisVolumeRepresentation::SetMedVisJittering(int on)
{
  this->MedVisMapper->SetUseJittering(on != 0);
  this->Modified();
}

//------------------------------------------------------------------------------
void vtkMedVisVolumeRepresentation::AddMedVisClipPlane(
  double ox, double oy, double oz, double nx, double ny, double nz)
{
  vtkNew<vtkPlane> plane;
  plane->SetOrigin(ox, oy, oz);
  plane->SetNormal(nx, ny, nz);
  this->MedVisMapper->AddClippingPlane(plane);
  this->Modified();
}

void vtkMedVisVolumeRepresentation::RemoveAllMedVisClipPlanes()
{
  this->MedVisMapper->RemoveAllClippingPlanes();
  this->Modified();
}

void vtkMedVisVolumeRepresentation::SetMedVisClippingMode(int mode)
{
  this->MedVisMapper->SetClippingMode(mode);
  this->Modified();
}

//------------------------------------------------------------------------------
void vtkMedVisVolumeRepresentation::SetMedVisPieceImagePrefix(const char* prefix)
{
  static_cast<vtkMedVisParaViewRaycastMapper*>(this->MedVisMapper)->SetPieceImagePrefix(prefix);
  this->Modified();
}

//------------------------------------------------------------------------------
bool vtkMedVisVolumeRepresentation::IsRefusedInParallel(int mode, int ranks, std::string& why)
{
  if (ranks <= 1 || mode == vtkVolumeMapper::COMPOSITE_BLEND ||
    mode == vtkVolumeMapper::ISOSURFACE_BLEND)
  {
    return false;
  }
  const char* name = "this blend mode";
  switch (mode)
  {
    case vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND:
      name = "maximum intensity projection";
      break;
    case vtkVolumeMapper::MINIMUM_INTENSITY_BLEND:
      name = "minimum intensity projection";
      break;
    case vtkVolumeMapper::AVERAGE_INTENSITY_BLEND:
      name = "average intensity projection";
      break;
    case vtkVolumeMapper::ADDITIVE_BLEND:
      name = "additive blending";
      break;
    case vtkMedVisRaycastMapper::DRR_BLEND:
      name = "DRR";
      break;
    default:
      break;
  }
  std::ostringstream msg;
  msg << "MedVis Volume: " << name << " is not drawn with " << ranks
      << " ranks: ParaView composites the ranks' images with \"over\", which is wrong for it "
         "(each rank's projection of its piece cannot be blended into the whole one's). Use "
         "composite or isosurface blending, or one rank.";
  why = msg.str();
  return true;
}

//------------------------------------------------------------------------------
void vtkMedVisVolumeRepresentation::UpdateMapperParameters()
{
  this->Superclass::UpdateMapperParameters();
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  const int ranks = controller ? controller->GetNumberOfProcesses() : 1;
  std::string why;
  if (IsRefusedInParallel(this->MedVisBlendMode, ranks, why))
  {
    if (why != this->LastRefusal)
    {
      vtkErrorMacro(<< why);
      this->LastRefusal = why;
    }
    // Never drawn wrong: the volume is hidden (the superclass set the visibility just now).
    this->Actor->SetVisibility(0);
    return;
  }
  this->LastRefusal.clear();
  this->MedVisMapper->SetBlendMode(this->MedVisBlendMode);
}

//------------------------------------------------------------------------------
int vtkMedVisVolumeRepresentation::RequestUpdateExtent(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  if (!this->Superclass::RequestUpdateExtent(request, inputVector, outputVector))
  {
    return 0;
  }
  for (int i = 0; i < inputVector[0]->GetNumberOfInformationObjects(); ++i)
  {
    vtkInformation* info = inputVector[0]->GetInformationObject(i);
    const int asked = info->Has(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS())
      ? info->Get(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS())
      : 0;
    info->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS(),
      std::max(asked, GhostLevels));
  }
  return 1;
}

//------------------------------------------------------------------------------
int vtkMedVisVolumeRepresentation::RequestData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  // The superclass crops the ghosts away (ParaView's volume mappers cannot use them) and takes
  // the bounds of the rest for ordering the ranks; our mapper gets the uncropped piece.
  if (!this->Superclass::RequestData(request, inputVector, outputVector))
  {
    return 0;
  }
  vtkImageData* input = inputVector[0]->GetNumberOfInformationObjects() == 1
    ? vtkImageData::GetData(inputVector[0], 0)
    : nullptr;
  if (input && input->HasAnyGhostCells() && this->Cache)
  {
    vtkNew<vtkImageData> piece;
    piece->ShallowCopy(input);
    this->Cache = piece.GetPointer();
  }
  // The piece's own bounds (the superclass's, without ghosts) for the test hook's pictures.
  static_cast<vtkMedVisParaViewRaycastMapper*>(this->MedVisMapper)
    ->SetPieceBounds(this->DataBounds);
  return 1;
}

//------------------------------------------------------------------------------
void vtkMedVisVolumeRepresentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "MedVisBlendMode: " << this->MedVisBlendMode << "\n";
  os << indent << "GhostLevels: " << GhostLevels << "\n";
  os << indent << "MedVisMapper: " << this->MedVisMapper << "\n";
}

#include "vtkMedVisVolumeRepresentation.h"

#include "Private/vtkMedVisGhostExtent.h" // the piece's own extent
#include "vtkCellData.h"
#include "vtkColorTransferFunction.h"
#include "vtkCommunicator.h"
#include "vtkDataArray.h"
#include "vtkDataSetAttributes.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMath.h"
#include "vtkMedVisParaViewRaycastMapper.h"
#include "vtkMultiProcessController.h"
#include "vtkObjectFactory.h"
#include "vtkOutlineSource.h"
#include "vtkPVLODVolume.h"
#include "vtkPVRenderView.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPlane.h"
#include "vtkPlaneCollection.h"
#include "vtkPointData.h"
#include "vtkProp3D.h"
#include "vtkPropCollection.h"
#include "vtkRenderer.h"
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
  this->MedVisWindowSet = lo < hi;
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
bool vtkMedVisVolumeRepresentation::ComposesByDepth(int mode, int ranks)
{
  return ranks > 1 &&
    (mode == vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND ||
      mode == vtkVolumeMapper::MINIMUM_INTENSITY_BLEND);
}

//------------------------------------------------------------------------------
bool vtkMedVisVolumeRepresentation::IsRefusedInParallel(
  int mode, int ranks, int otherVisibleProps, std::string& why)
{
  if (ComposesByDepth(mode, ranks))
  {
    if (otherVisibleProps == 0)
    {
      return false;
    }
    std::ostringstream msg;
    msg << "MedVis Volume: "
        << (mode == vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND ? "maximum" : "minimum")
        << " intensity projection is not drawn with " << ranks << " ranks beside "
        << otherVisibleProps
        << " other visible 3D object(s) in the view: on several ranks each rank writes its "
           "extreme as depth and IceT keeps the nearest, which other geometry's depth would "
           "corrupt (and which any ordered compositing they need would undo). Hide the other "
           "objects, or use one rank.";
    why = msg.str();
    return true;
  }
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
      << " ranks: ParaView composites the ranks' images with \"over\" (or keeps the nearest "
         "depth), which is wrong for it (each rank's projection of its piece cannot be "
         "combined into the whole one's that way). Use composite, isosurface, maximum or "
         "minimum intensity blending, or one rank.";
  why = msg.str();
  return true;
}

//------------------------------------------------------------------------------
void vtkMedVisVolumeRepresentation::SetMedVisPreset(const char* name)
{
  std::string preset = name ? name : "";
  if (preset == "None")
  {
    preset.clear();
  }
  if (preset != this->MedVisPreset)
  {
    this->MedVisPreset = preset;
    this->Modified();
  }
}

vtkStringArray* vtkMedVisVolumeRepresentation::GetMedVisPresetNames()
{
  if (!this->PresetsLoaded)
  {
    this->Presets->LoadBuiltInPresets(); // (an error names the folder or the file)
    this->PresetsLoaded = true;
  }
  this->PresetNames->Reset();
  this->PresetNames->InsertNextValue("None");
  for (int i = 0; i < this->Presets->GetNumberOfPresets(); ++i)
  {
    this->PresetNames->InsertNextValue(this->Presets->GetPresetName(i));
  }
  return this->PresetNames;
}

void vtkMedVisVolumeRepresentation::SetColor(vtkColorTransferFunction* lut)
{
  this->ParaViewColor = lut;
  this->Superclass::SetColor(lut);
}

void vtkMedVisVolumeRepresentation::SetScalarOpacity(vtkPiecewiseFunction* pwf)
{
  this->ParaViewOpacity = pwf;
  this->Superclass::SetScalarOpacity(pwf);
}

void vtkMedVisVolumeRepresentation::SetScalarOpacityUnitDistance(double distance)
{
  this->ParaViewUnitDistance = distance;
  this->Superclass::SetScalarOpacityUnitDistance(distance);
}

void vtkMedVisVolumeRepresentation::SetInterpolationType(int type)
{
  this->ParaViewInterpolation = type;
  this->Superclass::SetInterpolationType(type);
}

//------------------------------------------------------------------------------
// On every update of the mapper (after the superclass has given the property ParaView's
// functions): the preset's in their place, and its window unless MedVisWindow is set. Every
// rank does the same from the same files, so the ranks draw alike.
void vtkMedVisVolumeRepresentation::ApplyMedVisPreset()
{
  vtkVolumeProperty* property = this->Property;
  if (this->MedVisPreset.empty())
  {
    if (!this->PresetLookName.empty())
    {
      // Back to ParaView's (its proxies set them only when they change).
      this->PresetLookName.clear();
      property->SetColor(this->ParaViewColor);
      property->SetScalarOpacity(this->ParaViewOpacity);
      property->SetInterpolationType(this->ParaViewInterpolation);
      property->SetScalarOpacityUnitDistance(this->ParaViewUnitDistance);
      if (!this->MedVisWindowSet)
      {
        this->MedVisMapper->ResetWindow();
      }
    }
    return;
  }
  if (!this->PresetsLoaded)
  {
    this->GetMedVisPresetNames();
  }
  if (this->PresetLookName != this->MedVisPreset)
  {
    if (this->Presets->FindPreset(this->MedVisPreset.c_str()) < 0 ||
      !this->Presets->ApplyToProperty(this->MedVisPreset.c_str(), this->PresetLook))
    {
      vtkErrorMacro(<< "MedVisPreset: no preset named '" << this->MedVisPreset
                    << "' (the built-in presets: GetMedVisPresetNames); ParaView's colour map "
                       "and opacity function are used.");
      this->MedVisPreset.clear();
      this->ApplyMedVisPreset(); // ParaView's functions back, if an earlier preset had them
      return;
    }
    this->PresetLookName = this->MedVisPreset;
  }
  property->SetColor(this->PresetLook->GetRGBTransferFunction());
  property->SetScalarOpacity(this->PresetLook->GetScalarOpacity());
  property->SetInterpolationType(this->PresetLook->GetInterpolationType());
  property->SetScalarOpacityUnitDistance(this->PresetLook->GetScalarOpacityUnitDistance());
  double window = 0.0, level = 0.0;
  if (!this->MedVisWindowSet &&
    this->Presets->GetPresetWindowLevel(this->MedVisPreset.c_str(), window, level))
  {
    this->MedVisMapper->SetWindow(level - 0.5 * window, level + 0.5 * window);
  }
}

//------------------------------------------------------------------------------
void vtkMedVisVolumeRepresentation::UpdateMapperParameters()
{
  this->Superclass::UpdateMapperParameters();
  this->ApplyMedVisPreset();
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  const int ranks = controller ? controller->GetNumberOfProcesses() : 1;
  // Other visible 3D objects of the view with something to draw on any rank (the
  // depth-composited modes cannot share the view with them). A prop whose piece is empty here
  // may hold geometry on another rank, so the count is reduced over the ranks, and every rank
  // decides alike. (Every rank gets here: ParaView's volume representations require
  // distributed rendering, full and level-of-detail, so every rank renders each frame the view
  // draws, pvbatch's and a pvserver client's alike: still, interactive with and without level
  // of detail, screenshots of another size. MedVis.ParaView.Server2.* check that each server
  // rank drew in each of them.)
  int others = 0;
  std::string names; // of this rank's, for the message
  if (ComposesByDepth(this->MedVisBlendMode, ranks))
  {
    vtkPVRenderView* view = vtkPVRenderView::SafeDownCast(this->GetView());
    vtkPropCollection* props =
      view && view->GetRenderer() ? view->GetRenderer()->GetViewProps() : nullptr;
    vtkCollectionSimpleIterator it;
    if (props)
    {
      props->InitTraversal(it);
    }
    while (vtkProp* prop = props ? props->GetNextProp(it) : nullptr)
    {
      // (An empty prop, e.g. ParaView's selection representation without a selection, has
      // uninitialised bounds.)
      double* bounds = prop != this->Actor && prop->GetVisibility() && vtkProp3D::SafeDownCast(prop)
        ? prop->GetBounds()
        : nullptr;
      if (bounds && vtkMath::AreBoundsInitialized(bounds))
      {
        ++others;
        names += std::string(names.empty() ? "" : ", ") + prop->GetClassName();
      }
    }
    int local = others;
    controller->AllReduce(&local, &others, 1, vtkCommunicator::MAX_OP);
  }
  std::string why;
  if (IsRefusedInParallel(this->MedVisBlendMode, ranks, others, why))
  {
    if (!names.empty())
    {
      why += " (on this rank: " + names + ")";
    }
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
  // MIP and MinIP on several ranks: IceT keeps the nearest depth (ProcessViewRequest asks for
  // no ordered compositing), so each rank writes its extreme as depth.
  this->MedVisMapper->SetExtremeInDepth(ComposesByDepth(this->MedVisBlendMode, ranks) ? 1 : 0);
}

//------------------------------------------------------------------------------
int vtkMedVisVolumeRepresentation::ProcessViewRequest(
  vtkInformationRequestKey* request_type, vtkInformation* inInfo, vtkInformation* outInfo)
{
  if (!this->Superclass::ProcessViewRequest(request_type, inInfo, outInfo))
  {
    return 0;
  }
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  const int ranks = controller ? controller->GetNumberOfProcesses() : 1;
  if (request_type == vtkPVView::REQUEST_UPDATE() && ComposesByDepth(this->MedVisBlendMode, ranks))
  {
    // The superclass asked for ordered compositing ("over" in visibility order); MIP and MinIP
    // want IceT's z-buffer compositing instead, which the view uses when no representation
    // asks for ordered compositing (vtkPVRenderView::Update, vtkIceTCompositePass).
    outInfo->Set(vtkPVRenderView::NEED_ORDERED_COMPOSITING(), 0);
  }
  return 1;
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
  vtkImageData* input = inputVector[0]->GetNumberOfInformationObjects() == 1
    ? vtkImageData::GetData(inputVector[0], 0)
    : nullptr;
  int own[6];
  const bool ghosts = input && input->HasAnyGhostCells() && medvis::NonGhostExtent(input, own);
  if (input)
  {
    // For the test hook: what this rank's piece is and what its reader decoded for it (the
    // MedVis DICOM reader reports its count in field data; other sources do not).
    int extent[6];
    input->GetExtent(extent);
    vtkDataArray* decoded = input->GetFieldData()->GetArray("NumberOfDecodedSlices");
    static_cast<vtkMedVisParaViewRaycastMapper*>(this->MedVisMapper)
      ->SetPieceInput(extent, ghosts ? own : extent,
        decoded && decoded->GetNumberOfTuples() == 1 ? static_cast<int>(decoded->GetTuple1(0))
                                                     : -1);
  }
  if (!ghosts)
  {
    if (!this->Superclass::RequestData(request, inputVector, outputVector))
    {
      return 0;
    }
    static_cast<vtkMedVisParaViewRaycastMapper*>(this->MedVisMapper)
      ->SetPieceBounds(this->DataBounds);
    return 1;
  }
  // A piece with ghost layers. The superclass would crop them away (vtkImageData::Crop, a
  // tuple-by-tuple copy of the piece: most of a rank's update time, bench/results/paraview.md)
  // and take the bounds of the rest; our mapper wants the uncropped piece. So the superclass
  // gets the piece without its ghost arrays (a shallow copy: nothing to crop) and keeps it
  // whole; the ghost arrays go back onto its copy, and the bounds ParaView orders the ranks by
  // are set to the piece's own cells' after it.
  vtkNew<vtkImageData> unmarked;
  unmarked->ShallowCopy(input);
  vtkDataArray* cellGhosts = input->GetCellData()->GetArray(vtkDataSetAttributes::GhostArrayName());
  vtkDataArray* pointGhosts =
    input->GetPointData()->GetArray(vtkDataSetAttributes::GhostArrayName());
  unmarked->GetCellData()->RemoveArray(vtkDataSetAttributes::GhostArrayName());
  unmarked->GetPointData()->RemoveArray(vtkDataSetAttributes::GhostArrayName());
  vtkNew<vtkInformation> info;
  info->Copy(inputVector[0]->GetInformationObject(0));
  info->Set(vtkDataObject::DATA_OBJECT(), unmarked);
  vtkNew<vtkInformationVector> unmarkedVector;
  unmarkedVector->SetInformationObject(0, info);
  vtkInformationVector* unmarkedInputs[1] = { unmarkedVector };
  if (!this->Superclass::RequestData(request, unmarkedInputs, outputVector))
  {
    return 0;
  }
  vtkImageData* cache = vtkImageData::SafeDownCast(this->Cache);
  if (!cache)
  {
    vtkErrorMacro(<< "the superclass kept no image of the piece");
    return 0;
  }
  if (cellGhosts)
  {
    cache->GetCellData()->AddArray(cellGhosts);
  }
  if (pointGhosts)
  {
    cache->GetPointData()->AddArray(pointGhosts);
  }
  // The piece's own bounds (world coordinates, with the image's direction): those of an image
  // of the same geometry over the own extent.
  vtkNew<vtkImageData> ownPiece;
  ownPiece->SetOrigin(input->GetOrigin());
  ownPiece->SetSpacing(input->GetSpacing());
  ownPiece->SetDirectionMatrix(input->GetDirectionMatrix());
  ownPiece->SetExtent(own);
  ownPiece->GetBounds(this->DataBounds);
  this->OutlineSource->SetBounds(this->DataBounds);
  this->OutlineSource->Update();
  static_cast<vtkMedVisParaViewRaycastMapper*>(this->MedVisMapper)
    ->SetPieceBounds(this->DataBounds);
  return 1;
}

//------------------------------------------------------------------------------
void vtkMedVisVolumeRepresentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "MedVisBlendMode: " << this->MedVisBlendMode << "\n";
  os << indent << "MedVisPreset: " << (this->MedVisPreset.empty() ? "None" : this->MedVisPreset)
     << "\n";
  os << indent << "GhostLevels: " << GhostLevels << "\n";
  os << indent << "MedVisMapper: " << this->MedVisMapper << "\n";
}

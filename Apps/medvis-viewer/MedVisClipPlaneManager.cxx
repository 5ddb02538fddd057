#include "MedVisClipPlaneManager.h"

#include "vtkCommand.h"
#include "vtkImplicitPlaneRepresentation.h"
#include "vtkImplicitPlaneWidget2.h"
#include "vtkMedVisRaycastMapper.h"
#include "vtkNew.h"
#include "vtkPlane.h"
#include "vtkPlaneCollection.h"
#include "vtkProperty.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkWidgetEventTranslator.h"

MedVisClipPlaneManager::MedVisClipPlaneManager(
  vtkMedVisRaycastMapper* mapper, vtkRenderWindowInteractor* interactor, QObject* parent)
  : QObject(parent)
  , Mapper(mapper)
  , Interactor(interactor)
{
}

MedVisClipPlaneManager::~MedVisClipPlaneManager()
{
  for (Entry& e : this->Planes)
  {
    e.Widget->Off();
    e.Widget->RemoveObservers(vtkCommand::InteractionEvent);
  }
}

void MedVisClipPlaneManager::SetBounds(const double bounds[6])
{
  for (int i = 0; i < 6; ++i)
  {
    this->Bounds[i] = bounds[i];
  }
  for (Entry& e : this->Planes)
  {
    auto* rep = vtkImplicitPlaneRepresentation::SafeDownCast(e.Widget->GetRepresentation());
    rep->PlaceWidget(this->Bounds);
    rep->SetOrigin(e.Plane->GetOrigin());
    rep->SetNormal(e.Plane->GetNormal());
  }
}

int MedVisClipPlaneManager::AddPlane(const double origin[3], const double normal[3])
{
  Entry e;
  e.Plane = vtkSmartPointer<vtkPlane>::New();
  e.Plane->SetOrigin(origin[0], origin[1], origin[2]);
  e.Plane->SetNormal(normal[0], normal[1], normal[2]);

  vtkNew<vtkImplicitPlaneRepresentation> rep;
  rep->SetPlaceFactor(1.0);
  rep->PlaceWidget(this->Bounds);
  rep->SetOrigin(e.Plane->GetOrigin());
  rep->SetNormal(e.Plane->GetNormal());
  rep->OutlineTranslationOff();
  rep->ScaleEnabledOff();
  rep->SetDrawPlane(false); // the cut face shows where the plane is
  rep->GetNormalProperty()->SetColor(1.0, 0.8, 0.1);
  e.Widget = vtkSmartPointer<vtkImplicitPlaneWidget2>::New();
  e.Widget->SetInteractor(this->Interactor);
  e.Widget->SetRepresentation(rep);
  // Right drag is window/level everywhere in the view, also over a widget.
  e.Widget->GetEventTranslator()->RemoveTranslation(vtkCommand::RightButtonPressEvent);
  e.Widget->GetEventTranslator()->RemoveTranslation(vtkCommand::RightButtonReleaseEvent);
  e.Widget->AddObserver(vtkCommand::InteractionEvent, this, &MedVisClipPlaneManager::OnInteraction);
  e.Widget->AddObserver(
    vtkCommand::StartInteractionEvent, this, &MedVisClipPlaneManager::OnInteraction);
  e.Widget->SetEnabled(this->WidgetsVisible ? 1 : 0);

  this->Mapper->AddClippingPlane(e.Plane);
  this->Planes.push_back(e);
  this->Active = static_cast<int>(this->Planes.size()) - 1;
  emit planesChanged();
  return this->Active;
}

void MedVisClipPlaneManager::RemovePlane(int index)
{
  if (index < 0 || index >= this->GetNumberOfPlanes())
  {
    return;
  }
  Entry& e = this->Planes[index];
  e.Widget->Off();
  e.Widget->RemoveObservers(vtkCommand::InteractionEvent);
  e.Widget->RemoveObservers(vtkCommand::StartInteractionEvent);
  this->Mapper->RemoveClippingPlane(e.Plane);
  this->Planes.erase(this->Planes.begin() + index);
  this->Active = this->Planes.empty() ? -1 : static_cast<int>(this->Planes.size()) - 1;
  emit planesChanged();
}

void MedVisClipPlaneManager::RemoveAllPlanes()
{
  const bool any = !this->Planes.empty();
  for (Entry& e : this->Planes)
  {
    e.Widget->Off();
    e.Widget->RemoveObservers(vtkCommand::InteractionEvent);
    e.Widget->RemoveObservers(vtkCommand::StartInteractionEvent);
    this->Mapper->RemoveClippingPlane(e.Plane);
  }
  this->Planes.clear();
  this->Active = -1;
  if (any)
  {
    emit planesChanged();
  }
}

void MedVisClipPlaneManager::SetPlane(int index, const double origin[3], const double normal[3])
{
  if (index < 0 || index >= this->GetNumberOfPlanes())
  {
    return;
  }
  Entry& e = this->Planes[index];
  e.Plane->SetOrigin(origin[0], origin[1], origin[2]);
  e.Plane->SetNormal(normal[0], normal[1], normal[2]);
  auto* rep = vtkImplicitPlaneRepresentation::SafeDownCast(e.Widget->GetRepresentation());
  rep->SetOrigin(e.Plane->GetOrigin());
  rep->SetNormal(e.Plane->GetNormal());
  this->Active = index;
  emit planesChanged();
}

vtkPlane* MedVisClipPlaneManager::GetPlane(int index) const
{
  return (index >= 0 && index < this->GetNumberOfPlanes()) ? this->Planes[index].Plane.Get()
                                                           : nullptr;
}

void MedVisClipPlaneManager::SetActivePlane(int index)
{
  if (index >= -1 && index < this->GetNumberOfPlanes())
  {
    this->Active = index;
  }
}

void MedVisClipPlaneManager::SetCutAway(bool cutAway)
{
  if (cutAway)
  {
    this->Mapper->SetClippingModeToCutAway();
  }
  else
  {
    this->Mapper->SetClippingModeToKeep();
  }
  emit planesChanged();
}

bool MedVisClipPlaneManager::GetCutAway() const
{
  return this->Mapper->GetClippingMode() == vtkMedVisRaycastMapper::CLIPPING_MODE_CUT_AWAY;
}

void MedVisClipPlaneManager::SetWidgetsVisible(bool visible)
{
  this->WidgetsVisible = visible;
  for (Entry& e : this->Planes)
  {
    e.Widget->SetEnabled(visible ? 1 : 0);
  }
  emit planesChanged();
}

int MedVisClipPlaneManager::IndexOf(vtkObject* widget) const
{
  for (int i = 0; i < this->GetNumberOfPlanes(); ++i)
  {
    if (this->Planes[i].Widget.Get() == widget)
    {
      return i;
    }
  }
  return -1;
}

void MedVisClipPlaneManager::OnInteraction(vtkObject* caller, unsigned long event, void*)
{
  const int index = this->IndexOf(caller);
  if (index < 0)
  {
    return;
  }
  this->Active = index;
  if (event == vtkCommand::InteractionEvent)
  {
    auto* rep =
      vtkImplicitPlaneRepresentation::SafeDownCast(this->Planes[index].Widget->GetRepresentation());
    rep->GetPlane(this->Planes[index].Plane); // Modified() on the plane is all the mapper needs
    emit planesChanged();
  }
}

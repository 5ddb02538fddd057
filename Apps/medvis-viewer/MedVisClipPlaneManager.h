/**
 * @class   MedVisClipPlaneManager
 * @brief   The viewer's oblique clip planes: each one a vtkPlane given to the mapper
 *          (AddClippingPlane) and a vtkImplicitPlaneWidget2 that moves it in the 3D view.
 *
 * Dragging a widget copies its plane into the mapper's plane (the mapper re-uploads a 16-byte
 * plane texel: no shader build, no volume upload) and emits planesChanged(). The plane last
 * touched (or added) is the active one, which Remove acts on and the reslice planes can follow.
 * The widgets ignore the right button, so that right drag stays window/level everywhere.
 * Keep and cut-away modes are the mapper's (SetClippingModeToKeep / ToCutAway).
 *
 * Cost: one widget (a few small actors) per plane; nothing per frame beyond what the mapper does.
 */
#ifndef MedVisClipPlaneManager_h
#define MedVisClipPlaneManager_h

#include "vtkSmartPointer.h"

#include <QObject>
#include <vector>

class vtkImplicitPlaneWidget2;
class vtkMedVisRaycastMapper;
class vtkObject;
class vtkPlane;
class vtkRenderWindowInteractor;

class MedVisClipPlaneManager : public QObject
{
  Q_OBJECT
public:
  MedVisClipPlaneManager(vtkMedVisRaycastMapper* mapper, vtkRenderWindowInteractor* interactor,
    QObject* parent = nullptr);
  ~MedVisClipPlaneManager() override;

  /** Data bounds the widgets are placed in (call when a volume is loaded). */
  void SetBounds(const double bounds[6]);

  /** Adds a plane through `origin` with `normal` (the kept side); returns its index. */
  int AddPlane(const double origin[3], const double normal[3]);
  /** Removes plane `index` (nothing when out of range). */
  void RemovePlane(int index);
  void RemoveAllPlanes();
  int GetNumberOfPlanes() const { return static_cast<int>(this->Planes.size()); }

  /** Moves plane `index` (and its widget) programmatically. */
  void SetPlane(int index, const double origin[3], const double normal[3]);
  vtkPlane* GetPlane(int index) const;

  int GetActivePlane() const { return this->Active; }
  void SetActivePlane(int index);

  void SetCutAway(bool cutAway);
  bool GetCutAway() const;

  /** Shows or hides the widgets (the planes keep clipping). */
  void SetWidgetsVisible(bool visible);
  bool GetWidgetsVisible() const { return this->WidgetsVisible; }

signals:
  /** A plane was added, removed, moved or the mode changed: render again. */
  void planesChanged();

private:
  struct Entry
  {
    vtkSmartPointer<vtkPlane> Plane;
    vtkSmartPointer<vtkImplicitPlaneWidget2> Widget;
  };
  void OnInteraction(vtkObject* caller, unsigned long event, void* data);
  int IndexOf(vtkObject* widget) const;

  vtkMedVisRaycastMapper* Mapper;
  vtkRenderWindowInteractor* Interactor;
  std::vector<Entry> Planes;
  double Bounds[6] = { -1, 1, -1, 1, -1, 1 };
  int Active = -1;
  bool WidgetsVisible = true;
};

#endif

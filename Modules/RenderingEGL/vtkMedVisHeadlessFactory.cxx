#include "vtkMedVisHeadlessFactory.h"

#include "vtkGenericRenderWindowInteractor.h"
#include "vtkMedVisEGLRenderWindow.h"
#include "vtkObjectFactoryCollection.h"
#include "vtkVersionMacros.h"

#include <cstdlib>
#include <cstring>
#include <mutex>

namespace
{
// The one registered instance (the factory collection holds a reference too).
vtkMedVisHeadlessFactory* Instance = nullptr;
std::recursive_mutex InstanceMutex;

vtkObject* CreateHeadlessRenderWindow()
{
  // nullptr: decline, the next factory (RenderingOpenGL2's X window) answers.
  return vtkMedVisHeadlessFactory::IsHeadless() ? vtkMedVisEGLRenderWindow::New() : nullptr;
}

// The interactor the factories after this one would create, by class name ("" if none).
const char* NextInteractorOverride(vtkObjectFactory* self)
{
  vtkObjectFactoryCollection* factories = vtkObjectFactory::GetRegisteredFactories();
  vtkCollectionSimpleIterator it;
  factories->InitTraversal(it);
  while (vtkObjectFactory* factory = factories->GetNextObjectFactory(it))
  {
    if (factory == self)
    {
      continue;
    }
    for (int i = 0; i < factory->GetNumberOfOverrides(); ++i)
    {
      const char* base = factory->GetClassOverrideName(i);
      if (base && std::strcmp(base, "vtkRenderWindowInteractor") == 0 && factory->GetEnableFlag(i))
      {
        const char* name = factory->GetClassOverrideWithName(i);
        return name ? name : "";
      }
    }
  }
  return "";
}

vtkObject* CreateHeadlessInteractor()
{
  if (!vtkMedVisHeadlessFactory::IsHeadless())
  {
    return nullptr;
  }
  // Only the X interactor needs replacing (it opens a display in Initialize and fails without
  // one); an interactor of another factory, e.g. the test driver's, is kept.
  const char* next = NextInteractorOverride(Instance);
  if (std::strcmp(next, "vtkXRenderWindowInteractor") != 0)
  {
    return nullptr;
  }
  return vtkGenericRenderWindowInteractor::New();
}

// Registration when the library is loaded: linking the module or importing medvis suffices.
struct AutoRegister
{
  AutoRegister() { vtkMedVisHeadlessFactory::Install(); }
};
const AutoRegister autoRegister;
}

vtkStandardNewMacro(vtkMedVisHeadlessFactory);

//------------------------------------------------------------------------------
vtkMedVisHeadlessFactory::vtkMedVisHeadlessFactory()
{
  this->RegisterOverride("vtkRenderWindow", "vtkMedVisEGLRenderWindow",
    "EGL render window where DISPLAY is unset (MedVis headless)", 1, CreateHeadlessRenderWindow);
  this->RegisterOverride("vtkRenderWindowInteractor", "vtkGenericRenderWindowInteractor",
    "window-system-free interactor where DISPLAY is unset (MedVis headless)", 1,
    CreateHeadlessInteractor);
}

//------------------------------------------------------------------------------
const char* vtkMedVisHeadlessFactory::GetVTKSourceVersion()
{
  return VTK_SOURCE_VERSION;
}

//------------------------------------------------------------------------------
const char* vtkMedVisHeadlessFactory::GetDescription()
{
  return "MedVis headless factory: EGL render windows where DISPLAY is unset";
}

//------------------------------------------------------------------------------
bool vtkMedVisHeadlessFactory::IsHeadless()
{
  const char* display = std::getenv("DISPLAY");
  return !display || !*display;
}

//------------------------------------------------------------------------------
bool vtkMedVisHeadlessFactory::Install()
{
  std::lock_guard<std::recursive_mutex> lock(InstanceMutex);
  vtkObjectFactoryCollection* factories = vtkObjectFactory::GetRegisteredFactories();
  if (!Instance || !factories->IsItemPresent(Instance))
  {
    // A fresh factory each time: VTK 9.1's RegisterFactory() allocates the factory's library
    // strings anew without freeing earlier ones, so registering the same factory again (after
    // Uninstall()) leaked them (LeakSanitizer, TestMedVisEGLRenderWindow -mode window).
    if (Instance)
    {
      Instance->Delete();
    }
    Instance = vtkMedVisHeadlessFactory::New();
    vtkObjectFactory::RegisterFactory(Instance);
  }
  // First in line: VTK takes the first factory's object, and this one declines with a display.
  // (IsItemPresent answers position + 1, 0 for absent.)
  if (factories->IsItemPresent(Instance) != 1)
  {
    // (Instance keeps its own reference while the collection lets go of it.)
    factories->RemoveItem(Instance);
    factories->InsertItem(-1, Instance);
  }
  return factories->IsItemPresent(Instance) != 0;
}

//------------------------------------------------------------------------------
void vtkMedVisHeadlessFactory::Uninstall()
{
  std::lock_guard<std::recursive_mutex> lock(InstanceMutex);
  if (Instance && vtkObjectFactory::GetRegisteredFactories()->IsItemPresent(Instance))
  {
    vtkObjectFactory::UnRegisterFactory(Instance);
  }
}

//------------------------------------------------------------------------------
bool vtkMedVisHeadlessFactory::IsInstalled()
{
  std::lock_guard<std::recursive_mutex> lock(InstanceMutex);
  return Instance && vtkObjectFactory::GetRegisteredFactories()->IsItemPresent(Instance) != 0;
}

//------------------------------------------------------------------------------
void vtkMedVisHeadlessFactory::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Headless (DISPLAY unset or empty): " << (IsHeadless() ? "yes" : "no") << "\n";
}

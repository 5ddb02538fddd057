/**
 * @file   vtkMedVisGLResourceGuard.h
 * @brief  Frees the mapper's GL objects when their render window goes away first.
 *
 * vtkOpenGLRenderWindow keeps a set of vtkGenericOpenGLResourceFreeCallback objects and calls
 * Release() on each before its context dies (Finalize, destruction). Debian's VTK 9.1 does not
 * install the header that defines that interface (vtkOpenGLResourceFreeCallback.h), so the
 * interface is declared here with the same layout and virtual functions, and the guard that
 * implements it calls back into the mapper. Without it, a mapper outliving its window (common
 * from Python) would free GL names of a dead context, or dereference the dead window.
 */
#ifndef vtkMedVisGLResourceGuard_h
#define vtkMedVisGLResourceGuard_h

#include "vtkOpenGLRenderWindow.h"

#include <functional>

#ifndef vtkOpenGLResourceFreeCallback_h
#define vtkOpenGLResourceFreeCallback_h
// The interface vtkOpenGLRenderWindow calls; must match VTK's own declaration exactly.
class vtkGenericOpenGLResourceFreeCallback
{
public:
  vtkGenericOpenGLResourceFreeCallback()
    : VTKWindow(nullptr)
    , Releasing(false)
  {
  }
  virtual ~vtkGenericOpenGLResourceFreeCallback() = default;
  virtual void Release() = 0;
  virtual void RegisterGraphicsResources(vtkOpenGLRenderWindow* rw) = 0;
  bool IsReleasing() { return this->Releasing; }

protected:
  vtkOpenGLRenderWindow* VTKWindow;
  bool Releasing;
};
#endif

namespace medvis
{
class GLResourceGuard : public vtkGenericOpenGLResourceFreeCallback
{
public:
  explicit GLResourceGuard(std::function<void(vtkWindow*)> release)
    : ReleaseFunction(std::move(release))
  {
  }
  ~GLResourceGuard() override { this->Release(); }

  /** The window whose context holds the resources now (nullptr when none). */
  vtkOpenGLRenderWindow* GetWindow() const { return this->VTKWindow; }

  /** Resources now live in `window`'s context; frees those of a previous window first. */
  void RegisterGraphicsResources(vtkOpenGLRenderWindow* window) override
  {
    if (this->VTKWindow == window)
    {
      return;
    }
    this->Release();
    this->VTKWindow = window;
    if (window)
    {
      window->RegisterGraphicsResources(this);
    }
  }

  /** Frees the resources with their context current, then forgets the window. */
  void Release() override
  {
    if (!this->VTKWindow || this->Releasing)
    {
      return;
    }
    this->Releasing = true;
    this->VTKWindow->PushContext();
    this->ReleaseFunction(this->VTKWindow);
    this->VTKWindow->UnregisterGraphicsResources(this);
    this->VTKWindow->PopContext();
    this->VTKWindow = nullptr;
    this->Releasing = false;
  }

private:
  std::function<void(vtkWindow*)> ReleaseFunction;
};
}

#endif

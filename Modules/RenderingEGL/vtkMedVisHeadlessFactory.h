/**
 * @class   vtkMedVisHeadlessFactory
 * @brief   Object factory: vtkRenderWindow::New() gives an EGL window where there is no X display.
 *
 * With the environment variable DISPLAY unset or empty, `vtkRenderWindow::New()` (C++
 * `vtkNew<vtkRenderWindow>`, Python `vtkRenderWindow()`) returns a vtkMedVisEGLRenderWindow, and
 * `vtkRenderWindowInteractor::New()` a vtkGenericRenderWindowInteractor in place of the X
 * interactor (other interactors, such as the test driver's vtkTestingInteractor, are left
 * alone). With DISPLAY set, the factory declines and VTK's own factories answer as before
 * (vtkXOpenGLRenderWindow). DISPLAY is read at every creation, not once.
 *
 * Registration: the library registers the factory when it is loaded (a static initializer), so
 * linking MedVis::RenderingEGL, or `import medvis` in Python, is enough; Install() does it
 * again explicitly (idempotent). VTK asks registered factories in registration order and takes
 * the first object offered, and RenderingOpenGL2's factory (which offers the X window) is often
 * registered first. Install() therefore moves this factory to the front of
 * vtkObjectFactory::GetRegisteredFactories(); since it declines when a display exists, nothing
 * changes for X sessions. To opt out, Uninstall(), or disable the override with
 * vtkObjectFactory::SetAllEnableFlags(0, "vtkRenderWindow", "vtkMedVisEGLRenderWindow").
 *
 * Cost: one getenv per render window or interactor created.
 */
#ifndef vtkMedVisHeadlessFactory_h
#define vtkMedVisHeadlessFactory_h

#include "vtkMedVisRenderingEGLModule.h" // For export macro
#include "vtkObjectFactory.h"

class VTKMEDVISRENDERINGEGL_EXPORT vtkMedVisHeadlessFactory : public vtkObjectFactory
{
public:
  static vtkMedVisHeadlessFactory* New();
  vtkTypeMacro(vtkMedVisHeadlessFactory, vtkObjectFactory);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  const char* GetVTKSourceVersion() override;
  const char* GetDescription() override;

  /**
   * Registers the factory (once) and puts it first among the registered factories.
   * Returns true when it is registered.
   */
  static bool Install();

  /**
   * Removes the factory: vtkRenderWindow::New() is VTK's again.
   */
  static void Uninstall();

  /**
   * True when the factory is among the registered factories.
   */
  static bool IsInstalled();

  /**
   * True when there is no X display to talk to: DISPLAY unset or empty.
   */
  static bool IsHeadless();

protected:
  vtkMedVisHeadlessFactory();
  ~vtkMedVisHeadlessFactory() override = default;

private:
  vtkMedVisHeadlessFactory(const vtkMedVisHeadlessFactory&) = delete;
  void operator=(const vtkMedVisHeadlessFactory&) = delete;
};

#endif

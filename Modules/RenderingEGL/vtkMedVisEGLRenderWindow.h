/**
 * @class   vtkMedVisEGLRenderWindow
 * @brief   OpenGL render window on EGL, without any X server (headless).
 *
 * Debian's VTK 9.1 is built for X only; this window brings its own EGL context so that VTK (and
 * vtkMedVisRaycastMapper) render where no DISPLAY exists: a CI box, a container, a GPU server.
 * Built with VTK < 9.4 only (the module's vtk.module CONDITION): VTK 9.4+ has its own
 * vtkEGLRenderWindow and falls back to it without a display (docs/HEADLESS.md).
 *
 * What it does: it opens an EGL display, creates an OpenGL core context (4.5 down to 3.2, as the
 * X window asks) and makes it current without any EGL surface. VTK 9.1 renders every frame into
 * its own framebuffer objects anyway, so nothing is blitted to a window: the window is always
 * offscreen (SetShowWindow(true) and SetUseOffScreenBuffers(false) are ignored). Read-back
 * (vtkWindowToImageFilter, vtkTesting) and multisampling work as in the X window.
 *
 * Which display: DeviceIndex >= 0 (vtkRenderWindow::SetDeviceIndex; -1, automatic, is the
 * default here) or the environment variable
 * MEDVIS_EGL_DEVICE_INDEX picks that EGL device (EGL_EXT_platform_device) and nothing else.
 * Otherwise the first hardware device that initializes is used (the NVIDIA driver on a GPU
 * server), then Mesa's surfaceless platform (EGL_MESA_platform_surfaceless, llvmpipe on a CPU
 * machine), then any software device, then EGL's default display. GetEGLPlatform() says which.
 *
 * What it does not do: no on-screen window, no cursor, no events (pair it with
 * vtkGenericRenderWindowInteractor, which vtkMedVisHeadlessFactory hands out), no stereo.
 *
 * Failure: when no display or context can be had, Render() reports one vtkErrorMacro and
 * returns without drawing; pixel read-back returns VTK_ERROR and zeros. Nothing crashes.
 *
 * Cost: one EGL context per window (a few MB with llvmpipe); EGL displays are shared between
 * windows and counted, so that destroying one window never terminates another one's display.
 *
 * Two traps of Debian's VTK handled here (docs/HEADLESS.md): glewInit() returns
 * GLEW_ERROR_NO_GLX_DISPLAY (no X display) after it has loaded every GL entry point through
 * libglvnd, which is accepted; and eglTerminate() on a display shared by windows would kill all
 * their contexts, hence the reference count. With VTK 9.4+ (glad instead of GLEW) the window
 * hands eglGetProcAddress to SetOpenGLSymbolLoader instead; such a VTK has an EGL window of its
 * own, so the 9.5 build does not need this module (docs/HEADLESS.md).
 */
#ifndef vtkMedVisEGLRenderWindow_h
#define vtkMedVisEGLRenderWindow_h

#include "vtkMedVisRenderingEGLModule.h" // For export macro
#include "vtkOpenGLRenderWindow.h"

#include <string> // for GetEGLPlatform

class VTKMEDVISRENDERINGEGL_EXPORT vtkMedVisEGLRenderWindow : public vtkOpenGLRenderWindow
{
public:
  static vtkMedVisEGLRenderWindow* New();
  vtkTypeMacro(vtkMedVisEGLRenderWindow, vtkOpenGLRenderWindow);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * Registers vtkMedVisHeadlessFactory (vtkRenderWindow::New() gives this window when DISPLAY
   * is unset or empty). The library does it when it is loaded; calling again is harmless.
   */
  static void RegisterHeadlessFactory();

  /**
   * True when the environment has no X display (DISPLAY unset or empty).
   */
  static bool IsHeadlessEnvironment();

  ///@{
  /**
   * Create the EGL context (Initialize) and destroy it with every GL resource of the window
   * (Finalize). Both may be called repeatedly; Render() initializes on demand.
   */
  void Initialize() override;
  void Finalize() override;
  ///@}

  /**
   * Renders, or reports an error and returns when there is no context.
   */
  void Render() override;

  ///@{
  /**
   * The frame is resolved into VTK's display framebuffer and stays there (no window to show).
   */
  void Start() override;
  void Frame() override;
  void End() override;
  ///@}

  /**
   * 8 bits per channel (VTK's framebuffers), without querying the default framebuffer, which
   * does not exist without a surface (querying it would leave a GL error).
   */
  int GetColorBufferSizes(int* rgba) override;
  int GetDepthBufferSize() override;

  ///@{
  /**
   * Depth read-back; zeros and VTK_ERROR without a context.
   */
  using Superclass::GetZbufferData;
  int GetZbufferData(int x1, int y1, int x2, int y2, float* z) override;
  ///@}

  ///@{
  /**
   * Context handling (eglMakeCurrent with no surface).
   */
  void MakeCurrent() override;
  void ReleaseCurrent() override;
  bool IsCurrent() override;
  void PushContext() override;
  void PopContext() override;
  void SetForceMakeCurrent() override { this->ForceMakeCurrent = true; }
  ///@}

  /**
   * Always offscreen: showing a window is not possible without a window system.
   */
  void SetShowWindow(bool) override;
  void SetUseOffScreenBuffers(bool) override;

  /**
   * Hands the context over; VTK keeps its GL state per window.
   */
  void WindowRemap() override;

  /**
   * EGL and OpenGL vendor, renderer and version strings, and the extensions.
   */
  const char* ReportCapabilities() override;

  /**
   * The OpenGL renderer string (e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"), empty before the
   * first successful Initialize().
   */
  std::string GetOpenGLRendererString();

  /**
   * How the display was obtained: "device N", "surfaceless", "default", or "" (none yet).
   */
  std::string GetEGLPlatform();

  /**
   * 1 when an OpenGL 3.2 context can be had here. Unlike the superclass's probe, a failing
   * probe stays quiet (the reason is in GetOpenGLSupportMessage()).
   */
  int SupportsOpenGL() override;

  /**
   * True once a context exists and is usable.
   */
  bool HasContext();

  /**
   * Number of EGL devices (EGL_EXT_device_enumeration), 0 when unknown.
   */
  int GetNumberOfDevices() override;

  ///@{
  /**
   * Generic handles: the EGLDisplay and the EGLContext.
   */
  void* GetGenericDisplayId() override;
  void* GetGenericContext() override;
  void* GetGenericWindowId() override { return nullptr; }
  void* GetGenericParentId() override { return nullptr; }
  void* GetGenericDrawable() override { return nullptr; }
  ///@}

  ///@{
  /**
   * Nothing to do without a window system.
   */
  void SetDisplayId(void*) override {}
  void SetWindowId(void*) override {}
  void SetParentId(void*) override {}
  void SetNextWindowId(void*) override {}
  void SetWindowInfo(const char*) override {}
  void SetNextWindowInfo(const char*) override {}
  void SetParentInfo(const char*) override {}
  void SetFullScreen(vtkTypeBool) override {}
  void HideCursor() override {}
  void ShowCursor() override {}
  vtkTypeBool GetEventPending() override { return 0; }
  int* GetScreenSize() VTK_SIZEHINT(2) override;
  vtkTypeBool IsDirect() override { return 1; }
  bool GetPlatformSupportsRenderWindowSharing() override { return true; }
  ///@}

  /**
   * Number of windows alive (with a context) on each EGL display, summed: for tests.
   */
  static int GetNumberOfLiveContexts();

protected:
  vtkMedVisEGLRenderWindow();
  ~vtkMedVisEGLRenderWindow() override;

  void OpenGLInitContext() override;
  int ReadPixels(
    const vtkRecti& rect, int front, int glFormat, int glType, void* data, int right = 0) override;
  void CreateAWindow() override;
  void DestroyWindow() override;

private:
  vtkMedVisEGLRenderWindow(const vtkMedVisEGLRenderWindow&) = delete;
  void operator=(const vtkMedVisEGLRenderWindow&) = delete;

  bool CreateContext();
  bool ReportFailureOnce(const std::string& why);

  class vtkInternals;
  vtkInternals* Internals;
  bool ForceMakeCurrent = false;
};

#endif

#include "vtkMedVisEGLRenderWindow.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkMedVisHeadlessFactory.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLError.h"
#include "vtkOpenGLState.h"
#include "vtkRenderer.h"
#include "vtkRendererCollection.h"
#include "vtkVersionMacros.h"

// VTK 9.4 replaced GLEW with glad: the loader header and the way GL is loaded differ (below).
#if VTK_VERSION_NUMBER >= VTK_VERSION_CHECK(9, 4, 0)
#define MEDVIS_EGL_WINDOW_USES_GLAD 1
#include "vtk_glad.h" // before any other GL header
#else
#define MEDVIS_EGL_WINDOW_USES_GLAD 0
#include "vtk_glew.h" // before any other GL header
#endif

// No X11 types in the EGL headers: this window must not need X at all (and Xlib's macros clash
// with VTK's names).
#define EGL_NO_X11
#define MESA_EGL_NO_X11_HEADERS
#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <map>
#include <mutex>
#include <sstream>
#include <vector>

#if !MEDVIS_EGL_WINDOW_USES_GLAD && !defined(GLEW_ERROR_NO_GLX_DISPLAY)
#define GLEW_ERROR_NO_GLX_DISPLAY 4
#endif

namespace
{
bool HasExtension(const char* list, const char* name)
{
  if (!list)
  {
    return false;
  }
  const size_t length = std::strlen(name);
  for (const char* p = std::strstr(list, name); p; p = std::strstr(p + 1, name))
  {
    const bool startOk = p == list || p[-1] == ' ';
    const bool endOk = p[length] == '\0' || p[length] == ' ';
    if (startOk && endOk)
    {
      return true;
    }
  }
  return false;
}

std::string EGLErrorName(EGLint code)
{
  switch (code)
  {
    case EGL_SUCCESS:
      return "EGL_SUCCESS";
    case EGL_NOT_INITIALIZED:
      return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS:
      return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC:
      return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE:
      return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG:
      return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT:
      return "EGL_BAD_CONTEXT";
    case EGL_BAD_DISPLAY:
      return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH:
      return "EGL_BAD_MATCH";
    case EGL_BAD_PARAMETER:
      return "EGL_BAD_PARAMETER";
    case EGL_BAD_SURFACE:
      return "EGL_BAD_SURFACE";
    default:
      break;
  }
  std::ostringstream name;
  name << "EGL error 0x" << std::hex << code;
  return name.str();
}

// EGL displays are per device (eglGetPlatformDisplayEXT gives every window of a device the same
// handle), and eglTerminate invalidates every context of that display. Windows therefore count
// their uses of a display, and only the last one terminates it.
class DisplayRegistry
{
public:
  static DisplayRegistry& Get()
  {
    static DisplayRegistry registry;
    return registry;
  }

  // eglInitialize on first use; false (and the EGL error) when the display does not initialize.
  bool Acquire(EGLDisplay display, EGLint& error)
  {
    std::lock_guard<std::mutex> lock(this->Mutex);
    auto it = this->Users.find(display);
    if (it != this->Users.end())
    {
      ++it->second;
      return true;
    }
    EGLint major = 0, minor = 0;
    if (eglInitialize(display, &major, &minor) != EGL_TRUE)
    {
      error = eglGetError();
      return false;
    }
    if (major < 1 || (major == 1 && minor < 4))
    {
      // Desktop OpenGL through EGL needs EGL 1.4.
      eglTerminate(display);
      error = EGL_NOT_INITIALIZED;
      return false;
    }
    this->Users[display] = 1;
    return true;
  }

  void Release(EGLDisplay display)
  {
    std::lock_guard<std::mutex> lock(this->Mutex);
    auto it = this->Users.find(display);
    if (it == this->Users.end())
    {
      return;
    }
    if (--it->second == 0)
    {
      this->Users.erase(it);
      eglTerminate(display);
    }
  }

  int CountUsers()
  {
    std::lock_guard<std::mutex> lock(this->Mutex);
    int users = 0;
    for (const auto& entry : this->Users)
    {
      users += entry.second;
    }
    return users;
  }

private:
  std::mutex Mutex;
  std::map<EGLDisplay, int> Users;
};

// The extension entry points, looked up once.
struct EGLEntryPoints
{
  PFNEGLGETPLATFORMDISPLAYEXTPROC GetPlatformDisplay = nullptr;
  PFNEGLQUERYDEVICESEXTPROC QueryDevices = nullptr;
  PFNEGLQUERYDEVICESTRINGEXTPROC QueryDeviceString = nullptr;
  bool Surfaceless = false; // EGL_MESA_platform_surfaceless
  bool Devices = false;     // EGL_EXT_device_enumeration + EGL_EXT_platform_device
  std::string ClientExtensions;

  static const EGLEntryPoints& Get()
  {
    static const EGLEntryPoints entries;
    return entries;
  }

private:
  EGLEntryPoints()
  {
    // Client extensions (EGL_EXT_client_extensions); null when the EGL has none.
    const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    if (!client)
    {
      eglGetError(); // clear EGL_BAD_DISPLAY
      return;
    }
    this->ClientExtensions = client;
    if (HasExtension(client, "EGL_EXT_platform_base"))
    {
      this->GetPlatformDisplay = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
        eglGetProcAddress("eglGetPlatformDisplayEXT"));
    }
    if (HasExtension(client, "EGL_EXT_device_base") ||
      HasExtension(client, "EGL_EXT_device_enumeration"))
    {
      this->QueryDevices =
        reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
      this->QueryDeviceString = reinterpret_cast<PFNEGLQUERYDEVICESTRINGEXTPROC>(
        eglGetProcAddress("eglQueryDeviceStringEXT"));
    }
    this->Surfaceless =
      this->GetPlatformDisplay && HasExtension(client, "EGL_MESA_platform_surfaceless");
    this->Devices = this->GetPlatformDisplay && this->QueryDevices &&
      HasExtension(client, "EGL_EXT_platform_device");
  }
};

std::vector<EGLDeviceEXT> QueryDevices()
{
  const EGLEntryPoints& egl = EGLEntryPoints::Get();
  std::vector<EGLDeviceEXT> devices;
  if (!egl.QueryDevices)
  {
    return devices;
  }
  EGLint count = 0;
  if (egl.QueryDevices(0, nullptr, &count) != EGL_TRUE || count <= 0)
  {
    eglGetError();
    return devices;
  }
  devices.resize(static_cast<size_t>(count));
  if (egl.QueryDevices(count, devices.data(), &count) != EGL_TRUE)
  {
    eglGetError();
    devices.clear();
    return devices;
  }
  devices.resize(static_cast<size_t>(count));
  return devices;
}

// Mesa marks its CPU rasterizer device with EGL_MESA_device_software.
bool IsSoftwareDevice(EGLDeviceEXT device)
{
  const EGLEntryPoints& egl = EGLEntryPoints::Get();
  if (!egl.QueryDeviceString)
  {
    return false;
  }
  const char* extensions = egl.QueryDeviceString(device, EGL_EXTENSIONS);
  if (!extensions)
  {
    eglGetError();
    return false;
  }
  return HasExtension(extensions, "EGL_MESA_device_software");
}

// The device index asked for: the window's DeviceIndex, else MEDVIS_EGL_DEVICE_INDEX, else -1
// (automatic). A malformed variable is an error, not "automatic".
bool RequestedDeviceIndex(int windowIndex, int& index, std::string& error)
{
  index = -1;
  if (windowIndex >= 0)
  {
    index = windowIndex;
    return true;
  }
  const char* text = std::getenv("MEDVIS_EGL_DEVICE_INDEX");
  if (!text || !*text)
  {
    return true;
  }
  char* end = nullptr;
  errno = 0;
  const long value = std::strtol(text, &end, 10);
  if (errno != 0 || end == text || *end != '\0' || value < 0 || value > 1000000)
  {
    error = std::string("MEDVIS_EGL_DEVICE_INDEX='") + text +
      "' is not a device index (a non-negative integer)";
    return false;
  }
  index = static_cast<int>(value);
  return true;
}

// The extension-aware context attributes: core profile, the newest version first (as
// vtkXOpenGLRenderWindow asks GLX for).
const int ContextVersions[][2] = { { 4, 5 }, { 4, 4 }, { 4, 3 }, { 4, 2 }, { 4, 1 }, { 4, 0 },
  { 3, 3 }, { 3, 2 } };

int LiveContexts = 0;
std::mutex LiveContextsMutex;
}

class vtkMedVisEGLRenderWindow::vtkInternals
{
public:
  EGLDisplay Display = EGL_NO_DISPLAY;
  EGLContext Context = EGL_NO_CONTEXT;
  EGLSurface Surface = EGL_NO_SURFACE; // a 1x1 pbuffer only where surfaceless contexts are not
  std::string Platform;
  std::string LastReportedFailure;
  struct SavedContext
  {
    EGLDisplay Display;
    EGLContext Context;
    EGLSurface Draw;
    EGLSurface Read;
  };
  std::vector<SavedContext> ContextStack;

  static void BindOpenGLAPI()
  {
    if (eglQueryAPI() != EGL_OPENGL_API)
    {
      eglBindAPI(EGL_OPENGL_API);
    }
  }

  // Opens (and counts) a display, by the rules of the class doc. False with `error` set.
  bool OpenDisplay(int windowDeviceIndex, std::string& error)
  {
    const EGLEntryPoints& egl = EGLEntryPoints::Get();
    int index = -1;
    if (!RequestedDeviceIndex(windowDeviceIndex, index, error))
    {
      return false;
    }
    std::vector<EGLDeviceEXT> devices;
    if (egl.Devices)
    {
      devices = QueryDevices();
    }
    EGLint code = EGL_SUCCESS;
    auto tryDisplay = [&](EGLDisplay display, const std::string& platform)
    {
      if (display == EGL_NO_DISPLAY)
      {
        code = eglGetError();
        return false;
      }
      if (!DisplayRegistry::Get().Acquire(display, code))
      {
        return false;
      }
      this->Display = display;
      this->Platform = platform;
      return true;
    };
    auto deviceName = [](size_t i)
    {
      std::ostringstream name;
      name << "device " << i;
      return name.str();
    };

    if (index >= 0)
    {
      if (!egl.Devices)
      {
        error = "an EGL device index was requested, but this EGL has no device platform "
                "(EGL_EXT_device_enumeration and EGL_EXT_platform_device)";
        return false;
      }
      if (static_cast<size_t>(index) >= devices.size())
      {
        std::ostringstream msg;
        msg << "EGL device " << index << " requested, but there are " << devices.size()
            << " EGL device(s)";
        error = msg.str();
        return false;
      }
      if (!tryDisplay(egl.GetPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, devices[index], nullptr),
            deviceName(index)))
      {
        std::ostringstream msg;
        msg << "EGL device " << index << " does not initialize (" << EGLErrorName(code) << ")";
        error = msg.str();
        return false;
      }
      return true;
    }

    // Automatic: a hardware device (a GPU), Mesa's surfaceless platform, a software device,
    // the default display.
    for (size_t i = 0; i < devices.size(); ++i)
    {
      if (!IsSoftwareDevice(devices[i]) &&
        tryDisplay(
          egl.GetPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr), deviceName(i)))
      {
        return true;
      }
    }
    if (egl.Surfaceless &&
      tryDisplay(
        egl.GetPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr),
        "surfaceless"))
    {
      return true;
    }
    for (size_t i = 0; i < devices.size(); ++i)
    {
      if (IsSoftwareDevice(devices[i]) &&
        tryDisplay(
          egl.GetPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr), deviceName(i)))
      {
        return true;
      }
    }
    if (tryDisplay(eglGetDisplay(EGL_DEFAULT_DISPLAY), "default"))
    {
      return true;
    }
    std::ostringstream msg;
    msg << "no EGL display could be initialized (" << devices.size() << " EGL device(s), "
        << (egl.Surfaceless ? "" : "no ") << "surfaceless platform, last error "
        << EGLErrorName(code) << ")";
    if (egl.ClientExtensions.empty())
    {
      msg << "; EGL reports no client extensions: is an EGL driver (libegl-mesa0 or the NVIDIA "
             "driver) installed?";
    }
    error = msg.str();
    return false;
  }

  void CloseDisplay()
  {
    if (this->Display != EGL_NO_DISPLAY)
    {
      DisplayRegistry::Get().Release(this->Display);
      this->Display = EGL_NO_DISPLAY;
    }
    this->Platform.clear();
  }
};

vtkStandardNewMacro(vtkMedVisEGLRenderWindow);

//------------------------------------------------------------------------------
vtkMedVisEGLRenderWindow::vtkMedVisEGLRenderWindow()
{
  this->Internals = new vtkInternals;
  // There is no window: every frame stays in VTK's own framebuffers.
  this->ShowWindow = false;
  this->UseOffScreenBuffers = true;
  this->FrameBlitMode = NoBlit;
  // vtkRenderWindow starts at device 0; -1 here means "choose automatically" (class doc).
  this->DeviceIndex = -1;
  // No screen either; what VTK's own EGL window reports.
  this->ScreenSize[0] = 1920;
  this->ScreenSize[1] = 1080;
}

//------------------------------------------------------------------------------
vtkMedVisEGLRenderWindow::~vtkMedVisEGLRenderWindow()
{
  this->Finalize();
  vtkRenderer* renderer;
  vtkCollectionSimpleIterator it;
  this->Renderers->InitTraversal(it);
  while ((renderer = this->Renderers->GetNextRenderer(it)))
  {
    renderer->SetRenderWindow(nullptr);
  }
  delete this->Internals;
}

//------------------------------------------------------------------------------
void vtkMedVisEGLRenderWindow::RegisterHeadlessFactory()
{
  vtkMedVisHeadlessFactory::Install();
}

//------------------------------------------------------------------------------
bool vtkMedVisEGLRenderWindow::IsHeadlessEnvironment()
{
  return vtkMedVisHeadlessFactory::IsHeadless();
}

//------------------------------------------------------------------------------
bool vtkMedVisEGLRenderWindow::ReportFailureOnce(const std::string& why)
{
  // Once per window and reason: a render loop without a context must not flood the log.
  if (why != this->Internals->LastReportedFailure)
  {
    this->Internals->LastReportedFailure = why;
    vtkErrorMacro(<< "Cannot render headless through EGL: " << why);
  }
  return false;
}

//------------------------------------------------------------------------------
bool vtkMedVisEGLRenderWindow::CreateContext()
{
  vtkInternals& in = *this->Internals;
  if (in.Context != EGL_NO_CONTEXT)
  {
    return true;
  }
  std::string error;
  if (!in.OpenDisplay(this->DeviceIndex, error))
  {
    return this->ReportFailureOnce(error);
  }
  if (eglBindAPI(EGL_OPENGL_API) != EGL_TRUE)
  {
    const EGLint code = eglGetError();
    in.CloseDisplay();
    return this->ReportFailureOnce(
      "this EGL does not offer desktop OpenGL (" + EGLErrorName(code) + ")");
  }

  const char* displayExtensions = eglQueryString(in.Display, EGL_EXTENSIONS);
  const bool surfaceless = HasExtension(displayExtensions, "EGL_KHR_surfaceless_context");
  const bool noConfig = HasExtension(displayExtensions, "EGL_KHR_no_config_context") ||
    HasExtension(displayExtensions, "EGL_MESA_configless_context");

  // The config only matters for the pbuffer fallback: VTK draws into its own framebuffers.
  EGLConfig config = nullptr;
  EGLint configs = 0;
  const EGLint withPbuffer[] = { EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE,
    EGL_OPENGL_BIT, EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8, EGL_ALPHA_SIZE, 8,
    EGL_DEPTH_SIZE, 24, EGL_NONE };
  const EGLint anyOpenGL[] = { EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE };
  if (eglChooseConfig(in.Display, withPbuffer, &config, 1, &configs) != EGL_TRUE || configs < 1)
  {
    configs = 0;
    if (surfaceless &&
      (eglChooseConfig(in.Display, anyOpenGL, &config, 1, &configs) != EGL_TRUE || configs < 1))
    {
      configs = 0;
    }
  }
  eglGetError();
  if (configs < 1)
  {
    if (!surfaceless || !noConfig)
    {
      in.CloseDisplay();
      return this->ReportFailureOnce("no EGL config renders OpenGL on " + in.Platform);
    }
    config = EGL_NO_CONFIG_KHR;
  }

  // Share objects with a shared EGL window of the same display, as the X window does with GLX.
  EGLContext shareContext = EGL_NO_CONTEXT;
  auto* shared = vtkMedVisEGLRenderWindow::SafeDownCast(this->SharedRenderWindow);
  if (shared && shared->Internals->Context != EGL_NO_CONTEXT &&
    shared->Internals->Display == in.Display)
  {
    shareContext = shared->Internals->Context;
  }
  EGLint lastError = EGL_SUCCESS;
  for (int pass = 0; pass < 2 && in.Context == EGL_NO_CONTEXT; ++pass)
  {
    for (const auto& version : ContextVersions)
    {
      const EGLint attributes[] = { EGL_CONTEXT_MAJOR_VERSION, version[0],
        EGL_CONTEXT_MINOR_VERSION, version[1], EGL_CONTEXT_OPENGL_PROFILE_MASK,
        EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE };
      in.Context = eglCreateContext(in.Display, config, shareContext, attributes);
      if (in.Context != EGL_NO_CONTEXT)
      {
        break;
      }
      lastError = eglGetError();
    }
    if (shareContext == EGL_NO_CONTEXT)
    {
      break;
    }
    shareContext = EGL_NO_CONTEXT; // second pass: unshared
  }
  if (in.Context == EGL_NO_CONTEXT)
  {
    in.CloseDisplay();
    return this->ReportFailureOnce(
      "no OpenGL 3.2+ core context on " + in.Platform + " (" + EGLErrorName(lastError) + ")");
  }
  if (shared && shareContext != EGL_NO_CONTEXT)
  {
    this->GetState()->SetVBOCache(shared->GetState()->GetVBOCache());
  }

  if (!surfaceless)
  {
    // Without EGL_KHR_surfaceless_context a context needs some surface to be current on.
    const EGLint size[] = { EGL_WIDTH, 1, EGL_HEIGHT, 1, EGL_NONE };
    in.Surface = eglCreatePbufferSurface(in.Display, config, size);
    if (in.Surface == EGL_NO_SURFACE)
    {
      const EGLint code = eglGetError();
      eglDestroyContext(in.Display, in.Context);
      in.Context = EGL_NO_CONTEXT;
      in.CloseDisplay();
      return this->ReportFailureOnce("no surfaceless contexts and no pbuffer on " + in.Platform +
        " (" + EGLErrorName(code) + ")");
    }
  }
  if (eglMakeCurrent(in.Display, in.Surface, in.Surface, in.Context) != EGL_TRUE)
  {
    const EGLint code = eglGetError();
    if (in.Surface != EGL_NO_SURFACE)
    {
      eglDestroySurface(in.Display, in.Surface);
      in.Surface = EGL_NO_SURFACE;
    }
    eglDestroyContext(in.Display, in.Context);
    in.Context = EGL_NO_CONTEXT;
    in.CloseDisplay();
    return this->ReportFailureOnce(
      "eglMakeCurrent failed on " + in.Platform + " (" + EGLErrorName(code) + ")");
  }
  {
    std::lock_guard<std::mutex> lock(LiveContextsMutex);
    ++LiveContexts;
  }
  in.LastReportedFailure.clear();
  this->Mapped = 1;
  this->OwnContext = 1;
  return true;
}

//------------------------------------------------------------------------------
void vtkMedVisEGLRenderWindow::CreateAWindow()
{
  this->CreateContext();
}

//------------------------------------------------------------------------------
void vtkMedVisEGLRenderWindow::Initialize()
{
  if (this->Internals->Context != EGL_NO_CONTEXT && this->Initialized)
  {
    return;
  }
  if (!this->CreateContext())
  {
    return;
  }
  this->MakeCurrent();
  // Tell the renderers about the (new) context, as the X window does.
  vtkRenderer* renderer;
  for (this->Renderers->InitTraversal(); (renderer = this->Renderers->GetNextItem());)
  {
    renderer->SetRenderWindow(nullptr);
    renderer->SetRenderWindow(this);
  }
  this->OpenGLInit();
  if (!this->Initialized)
  {
    // OpenGLInitContext said why; a context VTK cannot use is no context.
    this->DestroyWindow();
    return;
  }
  // Queries of the missing default framebuffer may leave GL errors; none may leak to callers.
  while (glGetError() != GL_NO_ERROR)
  {
  }
}

//------------------------------------------------------------------------------
void vtkMedVisEGLRenderWindow::OpenGLInitContext()
{
#if MEDVIS_EGL_WINDOW_USES_GLAD
  // VTK 9.4+ loads GL through glad from the loader its window names: eglGetProcAddress (Mesa
  // and libglvnd resolve core entry points through it too). The superclass then checks the
  // version and sets Initialized; no GLEW, so no GLX trap.
  this->SetOpenGLSymbolLoader([](void*, const char* name) -> VTKOpenGLAPIProc
    { return reinterpret_cast<VTKOpenGLAPIProc>(eglGetProcAddress(name)); },
    nullptr);
  this->Superclass::OpenGLInitContext();
#else
  // vtkOpenGLRenderWindow::OpenGLInitContext rejects anything but GLEW_OK. Debian's GLEW is the
  // GLX build: glewInit() first loads every GL entry point (through libglvnd, which dispatches
  // to the current EGL context) and then fails in its GLX part for want of an X display. That
  // code, GLEW_ERROR_NO_GLX_DISPLAY, is the success of the GL part here.
  this->ContextCreationTime.Modified();
  if (this->Initialized)
  {
    return;
  }
  const GLenum result = glewInit();
  if (result != GLEW_OK && result != GLEW_ERROR_NO_GLX_DISPLAY)
  {
    vtkErrorMacro(<< "GLEW could not load the OpenGL entry points: "
                  << reinterpret_cast<const char*>(glewGetErrorString(result)));
    this->GlewInitValid = false;
    return;
  }
  if (!GLEW_VERSION_3_2)
  {
    const char* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
    vtkErrorMacro(<< "The EGL context offers OpenGL " << (version ? version : "(none)")
                  << "; VTK needs 3.2 or later.");
    this->GlewInitValid = false;
    return;
  }
  this->GlewInitValid = true;
  this->Initialized = true;

  GLfloat range[2] = { 1.0f, 1.0f };
  this->MaximumHardwareLineWidth = 1.0f;
  glGetFloatv(
    this->LineSmoothing ? GL_SMOOTH_LINE_WIDTH_RANGE : GL_ALIASED_LINE_WIDTH_RANGE, range);
  if (glGetError() == GL_NO_ERROR)
  {
    this->MaximumHardwareLineWidth = range[1];
  }
#endif
}

//------------------------------------------------------------------------------
void vtkMedVisEGLRenderWindow::DestroyWindow()
{
  vtkInternals& in = *this->Internals;
  if (in.Context == EGL_NO_CONTEXT)
  {
    return;
  }
  this->ForceMakeCurrent = true;
  this->MakeCurrent();
  // Frees VTK's framebuffers and shaders, and every mapper's objects registered through
  // vtkGenericOpenGLResourceFreeCallback, while the context is still alive.
  this->ReleaseGraphicsResources(this);
  glFinish();
  vtkInternals::BindOpenGLAPI();
  eglMakeCurrent(in.Display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  eglDestroyContext(in.Display, in.Context);
  in.Context = EGL_NO_CONTEXT;
  if (in.Surface != EGL_NO_SURFACE)
  {
    eglDestroySurface(in.Display, in.Surface);
    in.Surface = EGL_NO_SURFACE;
  }
  in.CloseDisplay();
  in.ContextStack.clear();
  {
    std::lock_guard<std::mutex> lock(LiveContextsMutex);
    --LiveContexts;
  }
  this->Initialized = false;
  this->Mapped = 0;
}

//------------------------------------------------------------------------------
void vtkMedVisEGLRenderWindow::Finalize()
{
  this->DestroyWindow();
}

//------------------------------------------------------------------------------
void vtkMedVisEGLRenderWindow::WindowRemap()
{
  this->Finalize();
  this->Initialize();
}

//------------------------------------------------------------------------------
bool vtkMedVisEGLRenderWindow::HasContext()
{
  return this->Internals->Context != EGL_NO_CONTEXT && this->Initialized;
}

//------------------------------------------------------------------------------
void vtkMedVisEGLRenderWindow::Render()
{
  if (!this->HasContext())
  {
    this->Initialize();
    if (!this->HasContext())
    {
      // Reported by Initialize; nothing is drawn and no GL call is made without a context.
      return;
    }
  }
  this->Superclass::Render();
}

//------------------------------------------------------------------------------
void vtkMedVisEGLRenderWindow::Start()
{
  this->Initialize();
  if (!this->HasContext())
  {
    return;
  }
  // Several windows render in turn on one thread: always rebind this one.
  this->SetForceMakeCurrent();
  this->Superclass::Start();
}

//------------------------------------------------------------------------------
void vtkMedVisEGLRenderWindow::Frame()
{
  if (!this->HasContext())
  {
    return;
  }
  this->MakeCurrent();
  // Resolves the (multisampled) render framebuffer into the display framebuffer; with
  // UseOffScreenBuffers on and NoBlit, nothing goes to the missing default framebuffer.
  this->Superclass::Frame();
}

//------------------------------------------------------------------------------
void vtkMedVisEGLRenderWindow::End()
{
  if (!this->HasContext())
  {
    return;
  }
  this->Superclass::End();
}

//------------------------------------------------------------------------------
void vtkMedVisEGLRenderWindow::SetShowWindow(bool show)
{
  if (show)
  {
    vtkDebugMacro(<< "An EGL window cannot be shown; it stays offscreen.");
  }
  this->Superclass::SetShowWindow(false);
}

//------------------------------------------------------------------------------
void vtkMedVisEGLRenderWindow::SetUseOffScreenBuffers(bool)
{
  this->Superclass::SetUseOffScreenBuffers(true);
}

//------------------------------------------------------------------------------
void vtkMedVisEGLRenderWindow::MakeCurrent()
{
  vtkInternals& in = *this->Internals;
  if (in.Context == EGL_NO_CONTEXT)
  {
    return;
  }
  vtkInternals::BindOpenGLAPI();
  if (this->ForceMakeCurrent || eglGetCurrentContext() != in.Context)
  {
    if (eglMakeCurrent(in.Display, in.Surface, in.Surface, in.Context) != EGL_TRUE)
    {
      vtkErrorMacro(<< "eglMakeCurrent failed: " << EGLErrorName(eglGetError()));
    }
    this->ForceMakeCurrent = false;
  }
}

//------------------------------------------------------------------------------
void vtkMedVisEGLRenderWindow::ReleaseCurrent()
{
  vtkInternals& in = *this->Internals;
  if (in.Context != EGL_NO_CONTEXT && this->IsCurrent())
  {
    eglMakeCurrent(in.Display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  }
}

//------------------------------------------------------------------------------
bool vtkMedVisEGLRenderWindow::IsCurrent()
{
  vtkInternals& in = *this->Internals;
  if (in.Context == EGL_NO_CONTEXT)
  {
    return false;
  }
  vtkInternals::BindOpenGLAPI();
  return eglGetCurrentContext() == in.Context;
}

//------------------------------------------------------------------------------
void vtkMedVisEGLRenderWindow::PushContext()
{
  vtkInternals& in = *this->Internals;
  vtkInternals::BindOpenGLAPI();
  vtkInternals::SavedContext saved = { eglGetCurrentDisplay(), eglGetCurrentContext(),
    eglGetCurrentSurface(EGL_DRAW), eglGetCurrentSurface(EGL_READ) };
  in.ContextStack.push_back(saved);
  if (saved.Context != in.Context)
  {
    this->MakeCurrent();
  }
}

//------------------------------------------------------------------------------
void vtkMedVisEGLRenderWindow::PopContext()
{
  vtkInternals& in = *this->Internals;
  if (in.ContextStack.empty())
  {
    return;
  }
  const vtkInternals::SavedContext saved = in.ContextStack.back();
  in.ContextStack.pop_back();
  vtkInternals::BindOpenGLAPI();
  if (saved.Context == eglGetCurrentContext())
  {
    return;
  }
  if (saved.Context == EGL_NO_CONTEXT)
  {
    if (in.Display != EGL_NO_DISPLAY)
    {
      eglMakeCurrent(in.Display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    }
  }
  else
  {
    eglMakeCurrent(saved.Display, saved.Draw, saved.Read, saved.Context);
  }
}

//------------------------------------------------------------------------------
int vtkMedVisEGLRenderWindow::ReadPixels(
  const vtkRecti& rect, int front, int glFormat, int glType, void* data, int right)
{
  if (!this->HasContext())
  {
    // Callers get defined pixels (zeros) and an error code, never uninitialized memory.
    const size_t components = glFormat == GL_RGBA ? 4 : (glFormat == GL_RGB ? 3 : 1);
    const size_t bytes = glType == GL_FLOAT ? sizeof(float) : 1;
    if (data && rect.GetWidth() > 0 && rect.GetHeight() > 0)
    {
      std::memset(
        data, 0, static_cast<size_t>(rect.GetWidth()) * rect.GetHeight() * components * bytes);
    }
    this->ReportFailureOnce("no context to read pixels from");
    return VTK_ERROR;
  }
  return this->Superclass::ReadPixels(rect, front, glFormat, glType, data, right);
}

//------------------------------------------------------------------------------
int vtkMedVisEGLRenderWindow::GetZbufferData(int x1, int y1, int x2, int y2, float* z)
{
  if (!this->HasContext())
  {
    const int width = std::abs(x2 - x1) + 1;
    const int height = std::abs(y2 - y1) + 1;
    if (z)
    {
      std::memset(z, 0, sizeof(float) * static_cast<size_t>(width) * height);
    }
    this->ReportFailureOnce("no context to read depth from");
    return VTK_ERROR;
  }
  return this->Superclass::GetZbufferData(x1, y1, x2, y2, z);
}

//------------------------------------------------------------------------------
int vtkMedVisEGLRenderWindow::GetColorBufferSizes(int* rgba)
{
  if (!rgba)
  {
    return 0;
  }
  GLint drawFramebuffer = 0;
  if (this->HasContext())
  {
    this->MakeCurrent();
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &drawFramebuffer);
  }
  if (drawFramebuffer != 0)
  {
    return this->Superclass::GetColorBufferSizes(rgba);
  }
  // VTK's framebuffers are RGBA8 (the default framebuffer does not exist here).
  rgba[0] = rgba[1] = rgba[2] = rgba[3] = 8;
  return 32;
}

//------------------------------------------------------------------------------
int vtkMedVisEGLRenderWindow::GetDepthBufferSize()
{
  GLint drawFramebuffer = 0;
  if (this->HasContext())
  {
    this->MakeCurrent();
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &drawFramebuffer);
  }
  if (drawFramebuffer != 0)
  {
    return this->Superclass::GetDepthBufferSize();
  }
  return 32; // VTK's framebuffers have a 32-bit depth attachment
}

//------------------------------------------------------------------------------
int* vtkMedVisEGLRenderWindow::GetScreenSize()
{
  return this->ScreenSize;
}

//------------------------------------------------------------------------------
void* vtkMedVisEGLRenderWindow::GetGenericDisplayId()
{
  return this->Internals->Display;
}

//------------------------------------------------------------------------------
void* vtkMedVisEGLRenderWindow::GetGenericContext()
{
  return this->Internals->Context;
}

//------------------------------------------------------------------------------
int vtkMedVisEGLRenderWindow::SupportsOpenGL()
{
  if (this->OpenGLSupportTested)
  {
    return this->OpenGLSupportResult;
  }
  if (!this->HasContext())
  {
    // vtkOpenGLRenderWindow's probe would print the probe window's errors; this one listens.
    vtkNew<vtkMedVisEGLRenderWindow> probe;
    probe->SetDeviceIndex(this->DeviceIndex);
    vtkNew<vtkCallbackCommand> quiet; // an observed error is not printed
    probe->AddObserver(vtkCommand::ErrorEvent, quiet);
    probe->Initialize();
    if (!probe->HasContext())
    {
      this->OpenGLSupportTested = true;
      this->OpenGLSupportResult = 0;
      this->OpenGLSupportMessage =
        "No OpenGL context through EGL: " + probe->Internals->LastReportedFailure;
      return 0;
    }
  }
  return this->Superclass::SupportsOpenGL();
}

//------------------------------------------------------------------------------
int vtkMedVisEGLRenderWindow::GetNumberOfDevices()
{
  if (!EGLEntryPoints::Get().Devices)
  {
    return 0;
  }
  return static_cast<int>(QueryDevices().size());
}

//------------------------------------------------------------------------------
int vtkMedVisEGLRenderWindow::GetNumberOfLiveContexts()
{
  std::lock_guard<std::mutex> lock(LiveContextsMutex);
  return LiveContexts;
}

//------------------------------------------------------------------------------
std::string vtkMedVisEGLRenderWindow::GetEGLPlatform()
{
  return this->Internals->Platform;
}

//------------------------------------------------------------------------------
std::string vtkMedVisEGLRenderWindow::GetOpenGLRendererString()
{
  if (!this->HasContext())
  {
    return std::string();
  }
  this->MakeCurrent();
  const char* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  return renderer ? renderer : "";
}

//------------------------------------------------------------------------------
const char* vtkMedVisEGLRenderWindow::ReportCapabilities()
{
  std::ostringstream report;
  vtkInternals& in = *this->Internals;
  if (!this->HasContext())
  {
    report << "No EGL context";
    if (!in.LastReportedFailure.empty())
    {
      report << ": " << in.LastReportedFailure;
    }
    report << "\n";
  }
  else
  {
    this->MakeCurrent();
    auto text = [](const char* value) { return value ? value : "(none)"; };
    auto gl = [](GLenum name) { return reinterpret_cast<const char*>(glGetString(name)); };
    report << "EGL platform:  " << in.Platform << "\n";
    report << "EGL version string:  " << text(eglQueryString(in.Display, EGL_VERSION)) << "\n";
    report << "EGL vendor string:  " << text(eglQueryString(in.Display, EGL_VENDOR)) << "\n";
    report << "EGL client APIs:  " << text(eglQueryString(in.Display, EGL_CLIENT_APIS)) << "\n";
    report << "EGL extensions:  " << text(eglQueryString(in.Display, EGL_EXTENSIONS)) << "\n";
    report << "OpenGL vendor string:  " << text(gl(GL_VENDOR)) << "\n";
    report << "OpenGL renderer string:  " << text(gl(GL_RENDERER)) << "\n";
    report << "OpenGL version string:  " << text(gl(GL_VERSION)) << "\n";
    report << "OpenGL extensions:  \n";
    GLint count = 0;
    glGetIntegerv(GL_NUM_EXTENSIONS, &count);
    for (GLint i = 0; i < count; ++i)
    {
      report << "  " << text(reinterpret_cast<const char*>(glGetStringi(GL_EXTENSIONS, i))) << "\n";
    }
  }
  const std::string text = report.str();
  delete[] this->Capabilities;
  this->Capabilities = new char[text.size() + 1];
  std::memcpy(this->Capabilities, text.c_str(), text.size() + 1);
  return this->Capabilities;
}

//------------------------------------------------------------------------------
void vtkMedVisEGLRenderWindow::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "EGLPlatform: "
     << (this->Internals->Platform.empty() ? "(none)" : this->Internals->Platform) << "\n";
  os << indent << "EGLDisplay: " << this->Internals->Display << "\n";
  os << indent << "EGLContext: " << this->Internals->Context << "\n";
  os << indent << "PbufferSurface: " << (this->Internals->Surface != EGL_NO_SURFACE) << "\n";
}

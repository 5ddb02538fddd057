#include "vtkMedVisRaycastMapper.h"

#include "vtkMedVisBrickGrid.h"
#include "vtkMedVisClassification.h"
#include "vtkMedVisClipPlanes.h"
#include "vtkMedVisGLResourceGuard.h"
#include "vtkMedVisRayGeometry.h"
#include "vtkMedVisRaycastProgram.h"
#include "Private/vtkMedVisShaderSource.h"

#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkDataArray.h"
#include "vtkContourValues.h"
#include "vtkImageData.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLError.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPlaneCollection.h"
#include "vtkPointData.h"
#include "vtkProp.h"
#include "vtkPropCollection.h"
#include "vtkRenderer.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtk_glew.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkMedVisRaycastMapper);

namespace
{
// Width of the colour+opacity table (Private/vtkMedVisShaderSource.h): 4096 entries resolve a
// 1 HU step over a 4000 HU CT function; linear filtering between entries makes the lookup
// piecewise linear.
using medvis::raycast::TableSize;

// Entries of the gradient-opacity table (over |gradient| from 0 to the function's last node).
constexpr int GradientOpacitySize = 1024;

// Shader variants kept compiled at once: a program holds megabytes of driver memory (about 2.3 MiB
// each with llvmpipe, measured by bench/soak), and the feature combinations number in the
// thousands, so the least recently used variant beyond this count is released (and rebuilt if
// it is needed again: a recompile, or a hit in the driver's own shader cache).
constexpr size_t MaxCompiledVariants = 16;

// Clip planes are stored in rows of this many texels (the shader's MEDVIS_PLANE_ROW): any
// number of planes fits a 2D texture far below GL_MAX_TEXTURE_SIZE in either direction.
using medvis::raycast::PlaneRow;

// How the 3D texture stores the scalars, and the exact way back to data values:
// value = sample * Scale + Offset (sample as the shader reads it).
struct TextureEncoding
{
  int UploadType = VTK_VOID; // VTK type handed to OpenGL
  unsigned int InternalFormat = 0;
  double Scale = 1.0;
  double Offset = 0.0;
  int BytesPerVoxel = 0;
  bool Converted = false; // the CPU rewrites the values while uploading
  bool LossyConversion = false;
};

// Signed integers go in as unsigned normalised textures shifted by 2^(bits-1): exact for
// every value, including -32768 (an SNORM texture would clamp it to -32767), and linear
// filtering stays linear in the data value.
bool ChooseEncoding(int scalarType, TextureEncoding& enc)
{
  switch (scalarType)
  {
    case VTK_UNSIGNED_CHAR:
      enc = { VTK_UNSIGNED_CHAR, GL_R8, 255.0, 0.0, 1, false, false };
      return true;
    case VTK_CHAR:
    case VTK_SIGNED_CHAR:
      enc = { VTK_UNSIGNED_CHAR, GL_R8, 255.0, -128.0, 1, true, false };
      return true;
    case VTK_UNSIGNED_SHORT:
      enc = { VTK_UNSIGNED_SHORT, GL_R16, 65535.0, 0.0, 2, false, false };
      return true;
    case VTK_SHORT:
      enc = { VTK_UNSIGNED_SHORT, GL_R16, 65535.0, -32768.0, 2, true, false };
      return true;
    case VTK_FLOAT:
      enc = { VTK_FLOAT, GL_R32F, 1.0, 0.0, 4, false, false };
      return true;
    case VTK_INT:
    case VTK_UNSIGNED_INT:
    case VTK_LONG:
    case VTK_UNSIGNED_LONG:
    case VTK_LONG_LONG:
    case VTK_UNSIGNED_LONG_LONG:
    case VTK_ID_TYPE:
    case VTK_DOUBLE:
      enc = { VTK_FLOAT, GL_R32F, 1.0, 0.0, 4, true, true };
      return true;
    default:
      return false;
  }
}

// Converts voxels [begin, end) of `array` into `out` following `enc`.
void ConvertVoxels(vtkDataArray* array, const TextureEncoding& enc, vtkIdType begin,
  vtkIdType end, std::vector<unsigned char>& out)
{
  const vtkIdType count = end - begin;
  out.resize(static_cast<size_t>(count * enc.BytesPerVoxel));
  const int type = array->GetDataType();
  if (type == VTK_SHORT)
  {
    const short* src = static_cast<const short*>(array->GetVoidPointer(0)) + begin;
    unsigned short* dst = reinterpret_cast<unsigned short*>(out.data());
    for (vtkIdType i = 0; i < count; ++i)
    {
      dst[i] = static_cast<unsigned short>(static_cast<int>(src[i]) + 32768);
    }
  }
  else if (type == VTK_CHAR || type == VTK_SIGNED_CHAR)
  {
    const signed char* src = static_cast<const signed char*>(array->GetVoidPointer(0)) + begin;
    unsigned char* dst = out.data();
    for (vtkIdType i = 0; i < count; ++i)
    {
      dst[i] = static_cast<unsigned char>(static_cast<int>(src[i]) + 128);
    }
  }
  else
  {
    float* dst = reinterpret_cast<float*>(out.data());
    for (vtkIdType i = 0; i < count; ++i)
    {
      dst[i] = static_cast<float>(array->GetComponent(begin + i, 0));
    }
  }
}

const char* BlendModeName(int mode)
{
  switch (mode)
  {
    case vtkVolumeMapper::COMPOSITE_BLEND:
      return "Composite";
    case vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND:
      return "MaximumIntensity";
    case vtkVolumeMapper::MINIMUM_INTENSITY_BLEND:
      return "MinimumIntensity";
    case vtkVolumeMapper::AVERAGE_INTENSITY_BLEND:
      return "AverageIntensity";
    case vtkVolumeMapper::ADDITIVE_BLEND:
      return "Additive";
    case vtkVolumeMapper::ISOSURFACE_BLEND:
      return "IsoSurface";
    case vtkVolumeMapper::SLICE_BLEND:
      return "Slice";
    case vtkMedVisRaycastMapper::DRR_BLEND:
      return "DRR";
    default:
      return "Unknown";
  }
}

glm::mat4 ToFloat(const glm::dmat4& m)
{
  return glm::mat4(m);
}
}

//------------------------------------------------------------------------------
// GL objects and the bookkeeping that decides when they must be rebuilt.
class vtkMedVisRaycastMapper::vtkInternals
{
public:
  vtkInternals()
    : Guard([this](vtkWindow* window) { this->ReleaseAll(window); })
  {
  }

  // Knows the window whose context holds our objects, and frees them when it goes away.
  medvis::GLResourceGuard Guard;

  vtkSmartPointer<vtkTextureObject> VolumeTexture;
  TextureEncoding Encoding;
  vtkDataArray* UploadedScalars = nullptr; // identity only, never dereferenced
  vtkMTimeType UploadedScalarsMTime = 0;
  int UploadedDimensions[3] = { 0, 0, 0 };
  int UploadedInterpolation = -1;
  vtkIdType VolumeBytes = 0;

  vtkSmartPointer<vtkTextureObject> TableTexture;
  void* TableColorFunction = nullptr;
  void* TableOpacityFunction = nullptr;
  vtkMTimeType TableColorMTime = 0;
  vtkMTimeType TableOpacityMTime = 0;
  int TableColorChannels = 0;
  double TableRange[2] = { 0.0, 1.0 };

  vtkSmartPointer<vtkTextureObject> DepthTexture;
  vtkSmartPointer<vtkOpenGLFramebufferObject> DepthFramebuffer; // blit target for the depth
  int DepthSize[2] = { 0, 0 };
  int DepthFormat = -1;

  // Clip planes in texture space as last uploaded (compared in double: an unchanged set, even
  // after a Modified() on a plane, costs nothing).
  vtkSmartPointer<vtkTextureObject> PlaneTexture;
  std::vector<glm::dvec4> UploadedPlanes;
  vtkIdType PlaneBytes = 0;
  std::string LastClipProblem;

  // Empty-space skipping: the min/max brick grid (built for one volume upload and brick size)
  // and the transfer function's visibility prefix (rebuilt with the table).
  std::vector<vtkSmartPointer<vtkTextureObject>> BrickTextures; // finest first
  std::vector<medvis::BrickGrid> BrickLevels;
  vtkIdType BricksForUpload = -1;
  vtkSmartPointer<vtkTextureObject> PrefixTexture;
  bool PrefixValid = false;

  // GPU timing of the draw (one timer query, read back a frame later without stalling), and
  // the interactive sample-distance factor it steers.
  unsigned int TimerQuery = 0;
  bool TimerPending = false;
  double InteractiveFactor = 1.0;

  // One program per shader variant (see VariantDefines), at most MaxCompiledVariants of them,
  // with the use count of their last frame (the least recently used one is released first).
  std::map<std::string, std::unique_ptr<vtkMedVisRaycastProgram>> Programs;
  std::map<std::string, vtkIdType> ProgramLastUse;
  vtkIdType ProgramUses = 0;

  // Frees a variant entirely: its GL program and vertex array, and its sources (the programs
  // are ours, not the window's shader cache's, which would keep them until the window dies).
  // The context must be current.
  void ReleaseProgram(std::map<std::string, std::unique_ptr<vtkMedVisRaycastProgram>>::iterator it,
    vtkWindow* window)
  {
    if (it->second)
    {
      it->second->ReleaseGraphicsResources(window);
    }
    this->ProgramLastUse.erase(it->first);
    this->Programs.erase(it);
  }

  // Errors that would otherwise repeat every frame are reported once per cause.
  std::string LastReportedProblem;

  // Gradient-opacity table over |gradient| in [0, GradientRange], rebuilt when the function
  // changes.
  vtkSmartPointer<vtkTextureObject> GradientOpacityTexture;
  void* GradientOpacityFunction = nullptr;
  vtkMTimeType GradientOpacityMTime = 0;
  double GradientRange = 1.0;

  // The 2D transfer function's RGBA table, re-uploaded when the image changes.
  vtkSmartPointer<vtkTextureObject> Table2DTexture;
  void* Table2DImage = nullptr;
  vtkMTimeType Table2DMTime = 0;
  vtkIdType Table2DBytes = 0;

  void ReleaseBricks(vtkWindow* window)
  {
    for (auto& texture : this->BrickTextures)
    {
      texture->ReleaseGraphicsResources(window);
    }
    this->BrickTextures.clear();
    this->BrickLevels.clear();
    this->BricksForUpload = -1;
  }

  void ReleaseAll(vtkWindow* window)
  {
    if (this->VolumeTexture)
    {
      this->VolumeTexture->ReleaseGraphicsResources(window);
    }
    if (this->TableTexture)
    {
      this->TableTexture->ReleaseGraphicsResources(window);
    }
    if (this->DepthTexture)
    {
      this->DepthTexture->ReleaseGraphicsResources(window);
    }
    if (this->DepthFramebuffer)
    {
      this->DepthFramebuffer->ReleaseGraphicsResources(window);
    }
    if (this->PlaneTexture)
    {
      this->PlaneTexture->ReleaseGraphicsResources(window);
    }
    this->ReleaseBricks(window);
    if (this->PrefixTexture)
    {
      this->PrefixTexture->ReleaseGraphicsResources(window);
    }
    if (this->GradientOpacityTexture)
    {
      this->GradientOpacityTexture->ReleaseGraphicsResources(window);
    }
    if (this->Table2DTexture)
    {
      this->Table2DTexture->ReleaseGraphicsResources(window);
    }
    this->Table2DTexture = nullptr;
    this->Table2DImage = nullptr;
    this->Table2DBytes = 0;
    this->GradientOpacityTexture = nullptr;
    this->GradientOpacityFunction = nullptr;
    if (this->TimerQuery)
    {
      // The guard calls this with the owning context current.
      glDeleteQueries(1, &this->TimerQuery);
      this->TimerQuery = 0;
    }
    this->TimerPending = false;
    this->PrefixTexture = nullptr;
    this->PrefixValid = false;
    this->PlaneTexture = nullptr;
    this->UploadedPlanes.clear();
    this->PlaneBytes = 0;
    this->DepthFramebuffer = nullptr;
    this->DepthFormat = -1;
    this->VolumeTexture = nullptr;
    this->TableTexture = nullptr;
    this->DepthTexture = nullptr;
    while (!this->Programs.empty())
    {
      this->ReleaseProgram(this->Programs.begin(), window);
    }
    this->UploadedScalars = nullptr;
    this->UploadedScalarsMTime = 0;
    this->UploadedInterpolation = -1;
    this->VolumeBytes = 0;
    this->TableColorFunction = nullptr;
    this->TableOpacityFunction = nullptr;
    this->DepthSize[0] = this->DepthSize[1] = 0;
  }
};

//------------------------------------------------------------------------------
vtkMedVisRaycastMapper::vtkMedVisRaycastMapper()
  : SampleDistance(1.0)
  , AutoAdjustSampleDistances(1)
  , LockSampleDistanceToInputSpacing(0)
  , ActualSampleDistance(1.0)
  , EarlyRayTerminationThreshold(0.998)
  , EmptySpaceSkipping(1)
  , BrickSize(8)
  , LastBrickSize(0)
  , MuWater(0.02)
  , CutFaceShading(0)
  , CutFaceThickness(1.0)
  , UseJittering(0)
  , MaximumInteractiveSampleDistanceFactor(4.0)
  , LastSampleDistanceFactor(1.0)
  , LastDrawTime(-1.0)
  , LastBrickGridBuildTime(0.0)
  , BrickGridBuildCount(0)
  , WindowIsSet(false)
  , Window{ 0.0, 1.0 }
  , LastFunctionRange{ 0.0, 1.0 }
  , UseBelowWindowOpacity(false)
  , UseAboveWindowOpacity(false)
  , UseBelowWindowColor(false)
  , UseAboveWindowColor(false)
  , BelowWindowOpacity(0.0)
  , AboveWindowOpacity(0.0)
  , BelowWindowColor{ 0.0, 0.0, 0.0 }
  , AboveWindowColor{ 1.0, 1.0, 1.0 }
  , MaximumTextureMemory(0)
  , VolumeUploadCount(0)
  , TransferFunctionUploadCount(0)
  , ShaderBuildCount(0)
  , ClippingPlaneUploadCount(0)
  , ClippingMode(CLIPPING_MODE_KEEP)
  , LastClippingPlaneCount(0)
  , LastRenderDrew(false)
  , Internals(new vtkInternals)
{
}

//------------------------------------------------------------------------------
vtkMedVisRaycastMapper::~vtkMedVisRaycastMapper()
{
  // The guard frees the GL objects with their context current, if that window still lives.
  this->Internals->Guard.Release();
}

//------------------------------------------------------------------------------
void vtkMedVisRaycastMapper::SetWindow(double lo, double hi)
{
  if (!std::isfinite(lo) || !std::isfinite(hi) || !(lo < hi))
  {
    vtkErrorMacro("SetWindow(" << lo << ", " << hi
                               << "): the window needs finite bounds with lo < hi; keeping ["
                               << this->Window[0] << ", " << this->Window[1] << "].");
    return;
  }
  if (this->WindowIsSet && this->Window[0] == lo && this->Window[1] == hi)
  {
    return;
  }
  this->Window[0] = lo;
  this->Window[1] = hi;
  this->WindowIsSet = true;
  this->Modified();
}

//------------------------------------------------------------------------------
void vtkMedVisRaycastMapper::SetWindowLevel(double window, double level)
{
  if (!std::isfinite(window) || !std::isfinite(level) || !(window > 0.0))
  {
    vtkErrorMacro("SetWindowLevel(" << window << ", " << level
                                    << "): the window width must be finite and > 0; keeping ["
                                    << this->Window[0] << ", " << this->Window[1] << "].");
    return;
  }
  this->SetWindow(level - 0.5 * window, level + 0.5 * window);
}

//------------------------------------------------------------------------------
void vtkMedVisRaycastMapper::ResetWindow()
{
  if (this->WindowIsSet)
  {
    this->WindowIsSet = false;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkMedVisRaycastMapper::GetWindow(double window[2]) const
{
  const double* w = this->WindowIsSet ? this->Window : this->LastFunctionRange;
  window[0] = w[0];
  window[1] = w[1];
}

double* vtkMedVisRaycastMapper::GetWindow()
{
  return this->WindowIsSet ? this->Window : this->LastFunctionRange;
}

//------------------------------------------------------------------------------
namespace
{
bool ValidOpacity(vtkObject* self, const char* what, double a)
{
  if (!std::isfinite(a) || a < 0.0 || a > 1.0)
  {
    vtkErrorWithObjectMacro(self, << what << "(" << a << "): an opacity must lie in [0, 1].");
    return false;
  }
  return true;
}

bool ValidColor(vtkObject* self, const char* what, double r, double g, double b)
{
  for (double c : { r, g, b })
  {
    if (!std::isfinite(c) || c < 0.0 || c > 1.0)
    {
      vtkErrorWithObjectMacro(
        self, << what << "(" << r << ", " << g << ", " << b << "): colours must lie in [0, 1].");
      return false;
    }
  }
  return true;
}
}

void vtkMedVisRaycastMapper::SetBelowWindowOpacity(double a)
{
  if (ValidOpacity(this, "SetBelowWindowOpacity", a))
  {
    this->BelowWindowOpacity = a;
    this->UseBelowWindowOpacity = true;
    this->Modified();
  }
}

void vtkMedVisRaycastMapper::SetAboveWindowOpacity(double a)
{
  if (ValidOpacity(this, "SetAboveWindowOpacity", a))
  {
    this->AboveWindowOpacity = a;
    this->UseAboveWindowOpacity = true;
    this->Modified();
  }
}

void vtkMedVisRaycastMapper::SetBelowWindowColor(double r, double g, double b)
{
  if (ValidColor(this, "SetBelowWindowColor", r, g, b))
  {
    this->BelowWindowColor[0] = r;
    this->BelowWindowColor[1] = g;
    this->BelowWindowColor[2] = b;
    this->UseBelowWindowColor = true;
    this->Modified();
  }
}

void vtkMedVisRaycastMapper::SetAboveWindowColor(double r, double g, double b)
{
  if (ValidColor(this, "SetAboveWindowColor", r, g, b))
  {
    this->AboveWindowColor[0] = r;
    this->AboveWindowColor[1] = g;
    this->AboveWindowColor[2] = b;
    this->UseAboveWindowColor = true;
    this->Modified();
  }
}

void vtkMedVisRaycastMapper::ClearBelowWindowOpacity()
{
  this->UseBelowWindowOpacity = false;
  this->Modified();
}

void vtkMedVisRaycastMapper::ClearAboveWindowOpacity()
{
  this->UseAboveWindowOpacity = false;
  this->Modified();
}

void vtkMedVisRaycastMapper::ClearBelowWindowColor()
{
  this->UseBelowWindowColor = false;
  this->Modified();
}

void vtkMedVisRaycastMapper::ClearAboveWindowColor()
{
  this->UseAboveWindowColor = false;
  this->Modified();
}

//------------------------------------------------------------------------------
vtkIdType vtkMedVisRaycastMapper::GetGPUMemoryBytes() const
{
  vtkIdType bytes = this->Internals->VolumeBytes;
  if (this->Internals->TableTexture && this->Internals->TableTexture->GetHandle())
  {
    bytes += static_cast<vtkIdType>(TableSize) * 4 * sizeof(float);
  }
  if (this->Internals->DepthTexture && this->Internals->DepthTexture->GetHandle())
  {
    bytes += static_cast<vtkIdType>(this->Internals->DepthSize[0]) *
      this->Internals->DepthSize[1] * 4;
  }
  if (this->Internals->PlaneTexture && this->Internals->PlaneTexture->GetHandle())
  {
    bytes += this->Internals->PlaneBytes;
  }
  for (size_t l = 0; l < this->Internals->BrickTextures.size(); ++l)
  {
    if (this->Internals->BrickTextures[l]->GetHandle() && l < this->Internals->BrickLevels.size())
    {
      bytes += static_cast<vtkIdType>(this->Internals->BrickLevels[l].GetNumberOfBytes());
    }
  }
  if (this->Internals->PrefixTexture && this->Internals->PrefixTexture->GetHandle())
  {
    bytes += static_cast<vtkIdType>(TableSize) * sizeof(float);
  }
  if (this->Internals->GradientOpacityTexture &&
    this->Internals->GradientOpacityTexture->GetHandle())
  {
    bytes += static_cast<vtkIdType>(GradientOpacitySize) * sizeof(float);
  }
  if (this->Internals->Table2DTexture && this->Internals->Table2DTexture->GetHandle())
  {
    bytes += this->Internals->Table2DBytes;
  }
  return bytes;
}

//------------------------------------------------------------------------------
vtkIdType vtkMedVisRaycastMapper::GetVolumeTextureBytes() const
{
  return this->Internals->VolumeBytes;
}

//------------------------------------------------------------------------------
int vtkMedVisRaycastMapper::GetNumberOfGraphicsResources() const
{
  int count = 0;
  for (vtkTextureObject* tex : { this->Internals->VolumeTexture.Get(),
         this->Internals->TableTexture.Get(), this->Internals->DepthTexture.Get(),
         this->Internals->PlaneTexture.Get(), this->Internals->PrefixTexture.Get(), this->Internals->GradientOpacityTexture.Get(),
         this->Internals->Table2DTexture.Get() })
  {
    if (tex && tex->GetHandle())
    {
      ++count;
    }
  }
  if (this->Internals->DepthFramebuffer && this->Internals->DepthFramebuffer->GetFBOIndex())
  {
    ++count;
  }
  if (this->Internals->TimerQuery)
  {
    ++count;
  }
  for (const auto& texture : this->Internals->BrickTextures)
  {
    count += texture->GetHandle() ? 1 : 0;
  }
  for (const auto& program : this->Internals->Programs)
  {
    // A program and its vertex array object.
    count += program.second && program.second->IsReady() ? 2 : 0;
  }
  return count;
}

//------------------------------------------------------------------------------
void vtkMedVisRaycastMapper::ReleaseGraphicsResources(vtkWindow* window)
{
  vtkInternals& in = *this->Internals;
  if (in.Guard.IsReleasing() || !in.Guard.GetWindow())
  {
    // Called by the guard (context current), or nothing registered: free what there is.
    in.ReleaseAll(window);
    return;
  }
  // Through the guard, which makes the owning context current and unregisters from it.
  in.Guard.Release();
}

//------------------------------------------------------------------------------
bool vtkMedVisRaycastMapper::CopySceneDepth(
  vtkOpenGLRenderWindow* renWin, int x, int y, int width, int height)
{
  vtkInternals& in = *this->Internals;
  // The depth of the framebuffer being rendered (VTK 9.1 renders into its own, multisampled
  // when the window asks for it). A multisampled buffer cannot be copied into a texture, but
  // it can be blitted (resolved) into one of the very same depth format: find that format.
  GLint readFramebuffer = 0;
  glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &readFramebuffer);
  const GLenum attachment = readFramebuffer ? GL_DEPTH_ATTACHMENT : GL_DEPTH;
  GLint objectType = GL_NONE, depthBits = 0, stencilBits = 0, componentType = GL_NONE;
  glGetFramebufferAttachmentParameteriv(
    GL_READ_FRAMEBUFFER, attachment, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE, &objectType);
  if (objectType != GL_NONE)
  {
    glGetFramebufferAttachmentParameteriv(
      GL_READ_FRAMEBUFFER, attachment, GL_FRAMEBUFFER_ATTACHMENT_DEPTH_SIZE, &depthBits);
    glGetFramebufferAttachmentParameteriv(
      GL_READ_FRAMEBUFFER, attachment, GL_FRAMEBUFFER_ATTACHMENT_STENCIL_SIZE, &stencilBits);
    glGetFramebufferAttachmentParameteriv(
      GL_READ_FRAMEBUFFER, attachment, GL_FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE, &componentType);
  }
  int format = -1;
  if (stencilBits == 0)
  {
    if (depthBits == 32)
    {
      format = componentType == GL_FLOAT ? vtkTextureObject::Float32 : vtkTextureObject::Fixed32;
    }
    else if (depthBits == 24)
    {
      format = vtkTextureObject::Fixed24;
    }
    else if (depthBits == 16)
    {
      format = vtkTextureObject::Fixed16;
    }
  }
  auto unsupported = [&]()
  {
    std::ostringstream msg;
    msg << "Cannot read the scene's depth buffer (" << depthBits << " depth bits, " << stencilBits
        << " stencil bits): the volume is drawn without occlusion by opaque geometry.";
    if (msg.str() != in.LastReportedProblem)
    {
      vtkWarningMacro(<< msg.str());
      in.LastReportedProblem = msg.str();
    }
    vtkOpenGLClearErrorMacro();
    return false;
  };
  if (format < 0)
  {
    return unsupported();
  }
  if (!in.DepthTexture)
  {
    in.DepthTexture = vtkSmartPointer<vtkTextureObject>::New();
    in.DepthTexture->SetContext(renWin);
    in.DepthFramebuffer = vtkSmartPointer<vtkOpenGLFramebufferObject>::New();
    in.DepthFramebuffer->SetContext(renWin);
  }
  vtkOpenGLState* state = renWin->GetState();
  state->PushDrawFramebufferBinding();
  in.DepthFramebuffer->Bind(GL_DRAW_FRAMEBUFFER);
  if (!in.DepthTexture->GetHandle() || in.DepthSize[0] != width || in.DepthSize[1] != height ||
    in.DepthFormat != format)
  {
    in.DepthTexture->SetWrapS(vtkTextureObject::ClampToEdge);
    in.DepthTexture->SetWrapT(vtkTextureObject::ClampToEdge);
    in.DepthTexture->SetMinificationFilter(vtkTextureObject::Nearest);
    in.DepthTexture->SetMagnificationFilter(vtkTextureObject::Nearest);
    in.DepthTexture->AllocateDepth(width, height, format);
    in.DepthFramebuffer->AddDepthAttachment(in.DepthTexture);
    glDrawBuffer(GL_NONE); // depth only
    in.DepthSize[0] = width;
    in.DepthSize[1] = height;
    in.DepthFormat = format;
  }
  glBlitFramebuffer(
    x, y, x + width, y + height, 0, 0, width, height, GL_DEPTH_BUFFER_BIT, GL_NEAREST);
  const GLenum error = glGetError();
  state->PopDrawFramebufferBinding();
  if (error != GL_NO_ERROR)
  {
    return unsupported();
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkMedVisRaycastMapper::Render(vtkRenderer* ren, vtkVolume* vol)
{
  this->LastRenderDrew = false;
  vtkInternals& in = *this->Internals;

  vtkOpenGLRenderWindow* renWin =
    ren ? vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow()) : nullptr;
  if (!renWin || !vol)
  {
    vtkErrorMacro("Render needs a renderer in an OpenGL render window and a volume.");
    return;
  }

  // Report a problem once per distinct cause, not once per frame.
  auto fail = [this, &in](const std::string& message)
  {
    if (message != in.LastReportedProblem)
    {
      vtkErrorMacro(<< message);
      in.LastReportedProblem = message;
    }
  };

  // ---- The input ------------------------------------------------------------------------
  if (this->GetNumberOfInputConnections(0) == 0)
  {
    fail("No input: connect a vtkImageData with SetInputConnection or SetInputData.");
    return;
  }
  this->GetInputAlgorithm()->Update();
  vtkImageData* image = vtkImageData::SafeDownCast(this->GetInput());
  if (!image)
  {
    fail("The input is not a vtkImageData: only image data can be raycast.");
    return;
  }
  int extent[6];
  image->GetExtent(extent);
  if (extent[1] < extent[0] || extent[3] < extent[2] || extent[5] < extent[4])
  {
    fail("The input image has an empty extent: nothing to render.");
    return;
  }
  int cellFlag = 0;
  vtkDataArray* scalars = this->GetScalars(image, this->ScalarMode, this->ArrayAccessMode,
    this->ArrayId, this->ArrayName, cellFlag);
  if (!scalars)
  {
    fail("The input image has no scalars to render.");
    return;
  }
  if (cellFlag)
  {
    fail("Cell scalars are not supported: the raycaster needs point scalars.");
    return;
  }
  if (scalars->GetNumberOfComponents() != 1)
  {
    std::ostringstream msg;
    msg << "The scalars '" << (scalars->GetName() ? scalars->GetName() : "") << "' have "
        << scalars->GetNumberOfComponents()
        << " components: only single-component data is supported so far.";
    fail(msg.str());
    return;
  }
  TextureEncoding encoding;
  if (!ChooseEncoding(scalars->GetDataType(), encoding))
  {
    std::ostringstream msg;
    msg << "Unsupported scalar type " << scalars->GetDataTypeAsString()
        << ": use 8/16/32/64-bit integers, float or double.";
    fail(msg.str());
    return;
  }
  const int dims[3] = { extent[1] - extent[0] + 1, extent[3] - extent[2] + 1,
    extent[5] - extent[4] + 1 };
  const vtkIdType voxels = static_cast<vtkIdType>(dims[0]) * dims[1] * dims[2];
  if (scalars->GetNumberOfTuples() < voxels)
  {
    fail("The scalars hold fewer values than the image extent has points.");
    return;
  }

  // ---- The property and the mode ----------------------------------------------------------
  vtkVolumeProperty* property = vol->GetProperty();
  if (!property)
  {
    fail("The volume has no vtkVolumeProperty.");
    return;
  }
  const int blendMode = this->BlendMode;
  if (blendMode != COMPOSITE_BLEND && blendMode != MAXIMUM_INTENSITY_BLEND &&
    blendMode != MINIMUM_INTENSITY_BLEND && blendMode != AVERAGE_INTENSITY_BLEND &&
    blendMode != ADDITIVE_BLEND && blendMode != ISOSURFACE_BLEND && blendMode != DRR_BLEND)
  {
    fail(std::string("Blend mode ") + BlendModeName(blendMode) +
      " is not supported yet: use composite, maximum, minimum, average, additive, isosurface "
      "or DRR.");
    return;
  }
  std::vector<double> isoValues;
  if (blendMode == ISOSURFACE_BLEND)
  {
    vtkContourValues* contours = property->GetIsoSurfaceValues();
    for (int i = 0; contours && i < contours->GetNumberOfContours(); ++i)
    {
      if (std::isfinite(contours->GetValue(i)))
      {
        isoValues.push_back(contours->GetValue(i));
      }
    }
    if (isoValues.empty())
    {
      fail("Isosurface blending needs at least one finite iso value: "
           "property->GetIsoSurfaceValues()->SetValue(0, value).");
      return;
    }
  }
  // 2D transfer functions (value x |gradient|) drive composite blending; other modes use the
  // 1D functions, as the reference raycaster does.
  const bool twoD = blendMode == COMPOSITE_BLEND &&
    property->GetTransferFunctionMode() == vtkVolumeProperty::TF_2D;
  vtkImageData* table2D = twoD ? property->GetTransferFunction2D(0) : nullptr;
  if (twoD)
  {
    int tdims[3] = { 0, 0, 0 };
    if (table2D)
    {
      table2D->GetDimensions(tdims);
    }
    vtkDataArray* t2 = table2D ? table2D->GetPointData()->GetScalars() : nullptr;
    if (!t2 || t2->GetDataType() != VTK_FLOAT || t2->GetNumberOfComponents() != 4 ||
      tdims[0] < 1 || tdims[1] < 1 || tdims[2] != 1)
    {
      fail("The 2D transfer function (TF_2D) must be a float RGBA vtkImageData of nx x ny x 1.");
      return;
    }
  }
  // Shading and gradient opacity apply where VTK applies them: shading to composite and
  // isosurface blending, gradient opacity to composite (projections ignore both, as VTK's do).
  const bool shade =
    property->GetShade(0) && (blendMode == COMPOSITE_BLEND || blendMode == ISOSURFACE_BLEND);
  // A gradient-opacity function that is 1 everywhere changes nothing: no gradients for it (VTK
  // creates such a default one, e.g. in vtkVolumeProperty::DeepCopy).
  auto isConstantOne = [](vtkPiecewiseFunction* f)
  {
    double node[4];
    for (int i = 0; f && i < f->GetSize(); ++i)
    {
      f->GetNodeValue(i, node);
      if (node[1] != 1.0)
      {
        return false;
      }
    }
    return f != nullptr && f->GetSize() > 0;
  };
  const bool gradientOpacity = (blendMode == COMPOSITE_BLEND || blendMode == ISOSURFACE_BLEND) &&
    !twoD && property->HasGradientOpacity(0) && !property->GetDisableGradientOpacity(0) &&
    !isConstantOne(property->GetGradientOpacity(0));
  if (this->Cropping)
  {
    fail("Cropping is not supported yet: turn it off (clip planes do the same and more).");
    return;
  }

  // ---- The GL context and its limits ------------------------------------------------------
  // Objects of another window's context are of no use here: the guard frees them first.
  in.Guard.RegisterGraphicsResources(renWin);
  renWin->MakeCurrent();
  vtkOpenGLClearErrorMacro();

  GLint max3D = 0;
  glGetIntegerv(GL_MAX_3D_TEXTURE_SIZE, &max3D);
  if (dims[0] > max3D || dims[1] > max3D || dims[2] > max3D)
  {
    std::ostringstream msg;
    msg << "The volume (" << dims[0] << "x" << dims[1] << "x" << dims[2]
        << ") exceeds GL_MAX_3D_TEXTURE_SIZE = " << max3D << " of this OpenGL implementation.";
    fail(msg.str());
    return;
  }
  const vtkIdType volumeBytes = voxels * encoding.BytesPerVoxel;
  if (this->MaximumTextureMemory > 0 && volumeBytes > this->MaximumTextureMemory)
  {
    std::ostringstream msg;
    msg << "The volume needs " << volumeBytes << " bytes of texture memory, more than the "
        << "budget MaximumTextureMemory = " << this->MaximumTextureMemory << " bytes.";
    fail(msg.str());
    return;
  }

  // ---- Volume texture: uploaded when the scalars change, never for a window change ---------
  const bool needUpload = !in.VolumeTexture || !in.VolumeTexture->GetHandle() ||
    in.UploadedScalars != scalars || in.UploadedScalarsMTime != scalars->GetMTime() ||
    in.UploadedDimensions[0] != dims[0] || in.UploadedDimensions[1] != dims[1] ||
    in.UploadedDimensions[2] != dims[2] || in.Encoding.InternalFormat != encoding.InternalFormat ||
    in.Encoding.Offset != encoding.Offset;
  if (needUpload)
  {
    if (encoding.LossyConversion)
    {
      vtkWarningMacro("Scalars of type " << scalars->GetDataTypeAsString()
                                         << " are converted to 32-bit float for the GPU; values"
                                            " beyond 2^24 in magnitude lose precision.");
    }
    if (in.VolumeTexture)
    {
      in.VolumeTexture->ReleaseGraphicsResources(renWin);
    }
    in.VolumeTexture = vtkSmartPointer<vtkTextureObject>::New();
    in.VolumeTexture->SetContext(renWin);
    in.VolumeTexture->SetInternalFormat(encoding.InternalFormat);
    in.VolumeTexture->SetWrapS(vtkTextureObject::ClampToEdge);
    in.VolumeTexture->SetWrapT(vtkTextureObject::ClampToEdge);
    in.VolumeTexture->SetWrapR(vtkTextureObject::ClampToEdge);
    bool ok = false;
    if (!encoding.Converted)
    {
      ok = in.VolumeTexture->Create3DFromRaw(
        dims[0], dims[1], dims[2], 1, encoding.UploadType, scalars->GetVoidPointer(0));
    }
    else
    {
      // Allocate, then convert and upload slab by slab: the CPU copy never exceeds a slab.
      ok = in.VolumeTexture->Create3DFromRaw(
        dims[0], dims[1], dims[2], 1, encoding.UploadType, nullptr);
      if (ok)
      {
        in.VolumeTexture->Bind();
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        const vtkIdType sliceVoxels = static_cast<vtkIdType>(dims[0]) * dims[1];
        const int slabSlices = static_cast<int>(std::max<vtkIdType>(1, (1 << 22) / sliceVoxels));
        std::vector<unsigned char> buffer;
        const GLenum glType = encoding.UploadType == VTK_UNSIGNED_CHAR
          ? GL_UNSIGNED_BYTE
          : (encoding.UploadType == VTK_UNSIGNED_SHORT ? GL_UNSIGNED_SHORT : GL_FLOAT);
        for (int z = 0; z < dims[2]; z += slabSlices)
        {
          const int n = std::min(slabSlices, dims[2] - z);
          ConvertVoxels(scalars, encoding, z * sliceVoxels, (z + n) * sliceVoxels, buffer);
          glTexSubImage3D(GL_TEXTURE_3D, 0, 0, 0, z, dims[0], dims[1], n, GL_RED, glType,
            buffer.data());
        }
        in.VolumeTexture->Deactivate();
      }
    }
    const GLenum uploadError = glGetError();
    if (!ok || uploadError != GL_NO_ERROR)
    {
      std::ostringstream msg;
      msg << "Uploading the " << dims[0] << "x" << dims[1] << "x" << dims[2]
          << " volume texture (" << volumeBytes << " bytes) failed"
          << (uploadError == GL_OUT_OF_MEMORY ? ": out of GPU memory." : ".");
      in.VolumeTexture->ReleaseGraphicsResources(renWin);
      in.VolumeTexture = nullptr;
      in.VolumeBytes = 0;
      vtkOpenGLClearErrorMacro();
      fail(msg.str());
      return;
    }
    in.Encoding = encoding;
    in.UploadedScalars = scalars;
    in.UploadedScalarsMTime = scalars->GetMTime();
    std::copy(dims, dims + 3, in.UploadedDimensions);
    in.UploadedInterpolation = -1;
    in.VolumeBytes = volumeBytes;
    ++this->VolumeUploadCount;
  }
  // Interpolation is sampler state: switching it costs no upload.
  const int interpolation = property->GetInterpolationType();
  if (interpolation != in.UploadedInterpolation)
  {
    const int filter =
      interpolation == VTK_NEAREST_INTERPOLATION ? vtkTextureObject::Nearest : vtkTextureObject::Linear;
    in.VolumeTexture->SetMinificationFilter(filter);
    in.VolumeTexture->SetMagnificationFilter(filter);
    in.UploadedInterpolation = interpolation;
  }

  // ---- Brick grid: once per volume upload (and brick size), never for a window or TF change ---
  // (A 2D transfer function's visibility depends on the gradient too: no leaping there.)
  bool skipping = this->EmptySpaceSkipping != 0 && !twoD;
  if (skipping &&
    (in.BrickTextures.empty() || !in.BrickTextures[0]->GetHandle() ||
      in.BricksForUpload != this->VolumeUploadCount ||
      in.BrickLevels[0].BrickSize != this->BrickSize))
  {
    in.ReleaseBricks(renWin);
    // The pyramid: BrickSize, then each level twice as coarse while it has several bricks.
    std::vector<medvis::BrickGrid> levels(1);
    bool ok = medvis::BuildBrickGrid(
      scalars, dims, this->BrickSize, in.Encoding.UploadType, in.Encoding.Offset, levels[0]);
    double seconds = levels[0].BuildSeconds;
    while (ok && levels.size() < 4 &&
      std::max({ levels.back().Dims[0], levels.back().Dims[1], levels.back().Dims[2] }) > 2)
    {
      medvis::BrickGrid coarse;
      medvis::CoarsenBrickGrid(levels.back(), coarse);
      seconds += coarse.BuildSeconds;
      levels.push_back(std::move(coarse));
    }
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    for (size_t l = 0; ok && l < levels.size(); ++l)
    {
      auto texture = vtkSmartPointer<vtkTextureObject>::New();
      texture->SetContext(renWin);
      texture->SetInternalFormat(in.Encoding.UploadType == VTK_UNSIGNED_CHAR
          ? GL_RG8
          : (in.Encoding.UploadType == VTK_UNSIGNED_SHORT ? GL_RG16 : GL_RG32F));
      texture->SetWrapS(vtkTextureObject::ClampToEdge);
      texture->SetWrapT(vtkTextureObject::ClampToEdge);
      texture->SetWrapR(vtkTextureObject::ClampToEdge);
      texture->SetMinificationFilter(vtkTextureObject::Nearest);
      texture->SetMagnificationFilter(vtkTextureObject::Nearest);
      const medvis::BrickGrid& grid = levels[l];
      ok = texture->Create3DFromRaw(grid.Dims[0], grid.Dims[1], grid.Dims[2], 2,
             in.Encoding.UploadType, const_cast<unsigned char*>(grid.Codes.data())) &&
        glGetError() == GL_NO_ERROR;
      in.BrickTextures.push_back(texture);
    }
    if (ok)
    {
      in.BricksForUpload = this->VolumeUploadCount;
      this->LastBrickGridBuildTime = seconds;
      ++this->BrickGridBuildCount;
      for (medvis::BrickGrid& grid : levels)
      {
        grid.Codes.clear(); // the GPU holds them; the sizes stay for the memory report
        grid.Codes.shrink_to_fit();
      }
      in.BrickLevels = std::move(levels);
    }
    else
    {
      in.ReleaseBricks(renWin);
      vtkOpenGLClearErrorMacro();
      vtkWarningMacro("Could not build the empty-space brick grid: rendering without skipping.");
    }
  }
  skipping = skipping && !in.BrickTextures.empty() && in.BrickTextures[0]->GetHandle();

  // ---- Transfer-function table: rebuilt when the functions change, not for a window -------
  medvis::Classification classification;
  if (!medvis::SetUpClassification(property, this, classification))
  {
    fail("The volume property has no colour or scalar opacity function.");
    return;
  }
  vtkObject* colorFunction = classification.ColorFunction;
  vtkPiecewiseFunction* opacityFunction = classification.OpacityFunction;
  const int channels = classification.ColorChannels;
  const bool needTable = !in.TableTexture || !in.TableTexture->GetHandle() ||
    (skipping && !in.PrefixValid) ||
    in.TableColorFunction != colorFunction || in.TableOpacityFunction != opacityFunction ||
    in.TableColorMTime != colorFunction->GetMTime() ||
    in.TableOpacityMTime != opacityFunction->GetMTime() || in.TableColorChannels != channels;
  if (needTable)
  {
    std::vector<float> rgba(TableSize * 4);
    medvis::SampleFunctions(classification, TableSize, rgba.data());
    if (!in.TableTexture)
    {
      in.TableTexture = vtkSmartPointer<vtkTextureObject>::New();
      in.TableTexture->SetContext(renWin);
    }
    in.TableTexture->SetWrapS(vtkTextureObject::ClampToEdge);
    in.TableTexture->SetMinificationFilter(vtkTextureObject::Linear);
    in.TableTexture->SetMagnificationFilter(vtkTextureObject::Linear);
    in.TableTexture->SetInternalFormat(GL_RGBA32F);
    if (!in.TableTexture->Create1DFromRaw(TableSize, 4, VTK_FLOAT, rgba.data()))
    {
      fail("Uploading the transfer-function table failed.");
      return;
    }
    // Visibility prefix of the very table the shader reads: prefix[k] counts the entries 0..k
    // with non-zero opacity (exact in float up to 2^24 entries).
    in.PrefixValid = false;
    if (skipping)
    {
      std::vector<float> prefix(TableSize);
      float count = 0.f;
      for (int k = 0; k < TableSize; ++k)
      {
        count += rgba[4 * k + 3] > 0.f ? 1.f : 0.f;
        prefix[k] = count;
      }
      if (!in.PrefixTexture)
      {
        in.PrefixTexture = vtkSmartPointer<vtkTextureObject>::New();
        in.PrefixTexture->SetContext(renWin);
      }
      in.PrefixTexture->SetWrapS(vtkTextureObject::ClampToEdge);
      in.PrefixTexture->SetMinificationFilter(vtkTextureObject::Nearest);
      in.PrefixTexture->SetMagnificationFilter(vtkTextureObject::Nearest);
      in.PrefixTexture->SetInternalFormat(GL_R32F);
      in.PrefixValid = in.PrefixTexture->Create1DFromRaw(TableSize, 1, VTK_FLOAT, prefix.data());
      if (!in.PrefixValid)
      {
        vtkOpenGLClearErrorMacro();
      }
    }
    in.TableColorFunction = colorFunction;
    in.TableOpacityFunction = opacityFunction;
    in.TableColorMTime = colorFunction->GetMTime();
    in.TableOpacityMTime = opacityFunction->GetMTime();
    in.TableColorChannels = channels;
    in.TableRange[0] = classification.FunctionRange[0];
    in.TableRange[1] = classification.FunctionRange[1];
    ++this->TransferFunctionUploadCount;
  }
  this->LastFunctionRange[0] = in.TableRange[0];
  this->LastFunctionRange[1] = in.TableRange[1];
  if (!in.PrefixValid && (blendMode == COMPOSITE_BLEND || blendMode == ADDITIVE_BLEND))
  {
    skipping = false; // no visibility prefix to decide with
  }

  // ---- 2D transfer function table: uploaded when the image changes ------------------------
  if (twoD &&
    (!in.Table2DTexture || !in.Table2DTexture->GetHandle() || in.Table2DImage != table2D ||
      in.Table2DMTime != table2D->GetMTime()))
  {
    int tdims[3];
    table2D->GetDimensions(tdims);
    if (!in.Table2DTexture)
    {
      in.Table2DTexture = vtkSmartPointer<vtkTextureObject>::New();
      in.Table2DTexture->SetContext(renWin);
    }
    in.Table2DTexture->SetWrapS(vtkTextureObject::ClampToEdge);
    in.Table2DTexture->SetWrapT(vtkTextureObject::ClampToEdge);
    in.Table2DTexture->SetMinificationFilter(vtkTextureObject::Linear);
    in.Table2DTexture->SetMagnificationFilter(vtkTextureObject::Linear);
    in.Table2DTexture->SetInternalFormat(GL_RGBA32F);
    if (!in.Table2DTexture->Create2DFromRaw(tdims[0], tdims[1], 4, VTK_FLOAT,
          table2D->GetPointData()->GetScalars()->GetVoidPointer(0)))
    {
      fail("Uploading the 2D transfer function (TF_2D) failed.");
      return;
    }
    in.Table2DImage = table2D;
    in.Table2DMTime = table2D->GetMTime();
    in.Table2DBytes = static_cast<vtkIdType>(tdims[0]) * tdims[1] * 4 * sizeof(float);
    ++this->TransferFunctionUploadCount;
  }

  // ---- Gradient-opacity table: rebuilt when the function changes ---------------------------
  if (gradientOpacity)
  {
    vtkPiecewiseFunction* go = property->GetGradientOpacity(0);
    if (!in.GradientOpacityTexture || !in.GradientOpacityTexture->GetHandle() ||
      in.GradientOpacityFunction != go || in.GradientOpacityMTime != go->GetMTime())
    {
      double range[2];
      go->GetRange(range);
      // The table spans [0, last node]; beyond it the last value holds (clamped lookup).
      in.GradientRange = range[1] > 0.0 ? range[1] : 1.0;
      std::vector<float> values(GradientOpacitySize);
      for (int i = 0; i < GradientOpacitySize; ++i)
      {
        values[i] = static_cast<float>(
          go->GetValue(in.GradientRange * i / static_cast<double>(GradientOpacitySize - 1)));
      }
      if (!in.GradientOpacityTexture)
      {
        in.GradientOpacityTexture = vtkSmartPointer<vtkTextureObject>::New();
        in.GradientOpacityTexture->SetContext(renWin);
      }
      in.GradientOpacityTexture->SetWrapS(vtkTextureObject::ClampToEdge);
      in.GradientOpacityTexture->SetMinificationFilter(vtkTextureObject::Linear);
      in.GradientOpacityTexture->SetMagnificationFilter(vtkTextureObject::Linear);
      in.GradientOpacityTexture->SetInternalFormat(GL_R32F);
      if (!in.GradientOpacityTexture->Create1DFromRaw(
            GradientOpacitySize, 1, VTK_FLOAT, values.data()))
      {
        fail("Uploading the gradient-opacity table failed.");
        return;
      }
      in.GradientOpacityFunction = go;
      in.GradientOpacityMTime = go->GetMTime();
      ++this->TransferFunctionUploadCount;
    }
  }

  // ---- Frames and rays ----------------------------------------------------------------------
  const medvis::VolumeFrames frames = medvis::ComputeVolumeFrames(image, vol->GetMatrix());
  vtkCamera* camera = ren->GetActiveCamera();
  const double aspect = ren->GetTiledAspectRatio();
  const glm::dmat4 worldToNdc =
    medvis::ToGlm(camera->GetCompositeProjectionTransformMatrix(aspect, -1.0, 1.0));
  const glm::dmat4 textureToNdc = worldToNdc * frames.TextureToWorld;
  const glm::dmat4 ndcToTexture = glm::inverse(textureToNdc);

  // Clip planes, world -> texture space in double (they follow the vtkVolume's matrix because
  // TextureToWorld includes it). Degenerate planes are dropped with a warning once per cause.
  medvis::ClipPlaneSet clip;
  medvis::TransformClipPlanes(this->ClippingPlanes, frames.TextureToWorld, clip);
  if (clip.Problem != in.LastClipProblem && !clip.Problem.empty())
  {
    vtkWarningMacro("Clipping: " << clip.Problem);
  }
  in.LastClipProblem = clip.Problem;
  // Planes whose kept side holds the whole data box change nothing in either mode as long as
  // another plane remains (the box bounds every ray), so the shader never loops over them. If
  // all of them hold the box, keep removes nothing, but cut-away removes everything: one plane
  // is kept for the shader to say so per ray. A plane whose kept side misses the box entirely
  // makes the planes' region miss it: cut-away then removes nothing at all (keep removes
  // everything, which the shader's per-ray intervals already give).
  {
    std::vector<glm::dvec4> useful;
    bool regionMissesBox = false;
    for (const glm::dvec4& p : clip.Planes)
    {
      int inside = 0;
      for (int corner = 0; corner < 8; ++corner)
      {
        const glm::dvec3 c((corner & 1) ? frames.TextureBoxMax.x : frames.TextureBoxMin.x,
          (corner & 2) ? frames.TextureBoxMax.y : frames.TextureBoxMin.y,
          (corner & 4) ? frames.TextureBoxMax.z : frames.TextureBoxMin.z);
        inside += glm::dot(glm::dvec3(p), c) + p.w >= 0.0 ? 1 : 0;
      }
      regionMissesBox = regionMissesBox || inside == 0;
      if (inside < 8)
      {
        useful.push_back(p);
      }
    }
    if (this->ClippingMode == CLIPPING_MODE_CUT_AWAY)
    {
      if (regionMissesBox)
      {
        useful.clear();
      }
      else if (useful.empty() && !clip.Planes.empty())
      {
        useful.push_back(clip.Planes.front()); // the region holds the whole box
      }
    }
    clip.Planes.swap(useful);
  }
  const bool clipping = !clip.Planes.empty();
  this->LastClippingPlaneCount = static_cast<int>(clip.Planes.size());

  int vpWidth = 0, vpHeight = 0, vpX = 0, vpY = 0;
  ren->GetTiledSizeAndOrigin(&vpWidth, &vpHeight, &vpX, &vpY);
  int rect[4];
  if (vpWidth <= 0 || vpHeight <= 0 ||
    !medvis::ProjectBoxToViewport(textureToNdc, frames.TextureBoxMin, frames.TextureBoxMax,
      vpWidth, vpHeight, rect))
  {
    in.LastReportedProblem.clear();
    return; // nothing of the volume is in view
  }

  // Sample distance in world units, with VTK's knobs.
  const glm::dmat3 texToWorldLinear(frames.TextureToWorld);
  double minSpacing = std::numeric_limits<double>::infinity();
  for (int axis = 0; axis < 3; ++axis)
  {
    // World length of one voxel step along each index axis (includes the volume's scale).
    minSpacing = std::min(minSpacing, glm::length(glm::dvec3(frames.IndexToWorld[axis])));
  }
  // As vtkOpenGLGPUVolumeRayCastMapper does for a still render: AutoAdjust steps one smallest
  // voxel spacing; Lock snaps to vtkVolumeMapper's spacing-adjusted distance (half the mean
  // spacing, shortened for small volumes) unless SampleDistance already equals it.
  double step = this->SampleDistance;
  if (this->AutoAdjustSampleDistances)
  {
    step = minSpacing;
  }
  else if (this->LockSampleDistanceToInputSpacing)
  {
    double spacing[3];
    image->GetSpacing(spacing);
    const double adjusted = this->SpacingAdjustedSampleDistance(spacing, extent);
    const double ratio = step / adjusted;
    if (ratio < 0.999 || ratio > 1.001)
    {
      step = adjusted;
    }
  }
  // Interactive level of detail: frame time scales about as 1/step, so the factor follows the
  // ratio of the measured GPU time to the time the renderer allocated to this volume (damped by
  // a square root, since the measurement lags a frame). Still renders use the full quality.
  double factor = 1.0;
  if (this->AutoAdjustSampleDistances)
  {
    const double allocated = vol->GetAllocatedRenderTime();
    const bool interactive = allocated > 0.0 && allocated < 1.0;
    if (!interactive)
    {
      in.InteractiveFactor = 1.0;
    }
    else if (this->LastDrawTime > 0.0)
    {
      in.InteractiveFactor = std::min(this->MaximumInteractiveSampleDistanceFactor,
        std::max(1.0, in.InteractiveFactor * std::sqrt(this->LastDrawTime / allocated)));
    }
    factor = interactive ? in.InteractiveFactor : 1.0;
  }
  this->LastSampleDistanceFactor = factor;
  step *= factor;
  this->ActualSampleDistance = step;
  const glm::dvec3 boxDiagonal = texToWorldLinear * (frames.TextureBoxMax - frames.TextureBoxMin);
  const int maxSteps = static_cast<int>(
    std::min(1e7, std::ceil(glm::length(boxDiagonal) / step) + 2.0));

  // Window: sample -> t in [0, 1] over the window, computed in double.
  double window[2];
  this->GetWindow(window);
  if (twoD && !this->WindowIsSet)
  {
    // The 2D table's value axis spans the data's finite range when no window is set (VTK's).
    double range[2];
    scalars->GetFiniteRange(range, 0);
    window[0] = range[0];
    window[1] = range[1] > range[0] ? range[1] : range[0] + 1.0;
  }
  const double width = window[1] - window[0];
  const float valueToT[3] = { static_cast<float>(in.Encoding.Scale),
    static_cast<float>(in.Encoding.Offset - window[0]), static_cast<float>(1.0 / width) };

  // ---- Opaque geometry: copy the depth buffer only when something can occlude the volume ----
  bool useDepth = false;
  vtkPropCollection* props = ren->GetViewProps();
  vtkCollectionSimpleIterator pit;
  props->InitTraversal(pit);
  while (vtkProp* prop = props->GetNextProp(pit))
  {
    if (prop->GetVisibility() && !prop->IsA("vtkVolume") && !prop->IsA("vtkActor2D") &&
      prop->HasOpaqueGeometry())
    {
      useDepth = true;
      break;
    }
  }
  if (useDepth && !this->CopySceneDepth(renWin, vpX, vpY, vpWidth, vpHeight))
  {
    useDepth = false; // reported once; the volume is drawn without occlusion
  }

  // ---- Shader variant: only the features this scene uses are compiled in ----------------------
  // Outside the window a value takes the functions' end entries, unless overridden (see
  // vtkMedVisClassification.h): a shader variant of its own, so plain scenes skip the test.
  const bool overrides = classification.HasOverrides;
  std::ostringstream defines;
  defines << "#define MEDVIS_BLEND_" << BlendModeName(blendMode) << " 1\n";
  if (useDepth)
  {
    defines << "#define MEDVIS_SCENE_DEPTH 1\n";
  }
  if (overrides)
  {
    defines << "#define MEDVIS_WINDOW_OVERRIDES 1\n";
  }
  if (in.Encoding.InternalFormat == GL_R32F)
  {
    defines << "#define MEDVIS_CHECK_NAN 1\n"; // only float textures can hold NaN
  }
  // Clipping: one coarse bucket per mode, never per plane count (the count is a uniform).
  if (clipping)
  {
    defines << (this->ClippingMode == CLIPPING_MODE_CUT_AWAY ? "#define MEDVIS_CLIP_CUTAWAY 1\n"
                                                             : "#define MEDVIS_CLIP_KEEP 1\n");
  }
  if (skipping)
  {
    defines << "#define MEDVIS_BRICKS 1\n";
  }
  if (this->UseJittering)
  {
    defines << "#define MEDVIS_JITTER 1\n";
  }
  // Lights (VTK's, in world coordinates) for shading: the count is part of the variant.
  struct LightData
  {
    float Toward[3], Position[3], Attenuation[3], ConeExponentPositional[3], Diffuse[3],
      Specular[3];
  };
  std::vector<LightData> lights;
  if (shade)
  {
    vtkLightCollection* collection = ren->GetLights();
    vtkCollectionSimpleIterator lit;
    collection->InitTraversal(lit);
    while (vtkLight* light = collection->GetNextLight(lit))
    {
      if (!light->GetSwitch())
      {
        continue;
      }
      LightData d{};
      d.ConeExponentPositional[2] = light->LightTypeIsHeadlight() ? 2.f : 0.f;
      double pos[3], focal[3];
      light->GetTransformedPosition(pos);
      light->GetTransformedFocalPoint(focal);
      glm::dvec3 toward(pos[0] - focal[0], pos[1] - focal[1], pos[2] - focal[2]);
      toward = glm::length(toward) > 0.0 ? glm::normalize(toward) : glm::dvec3(0.0, 0.0, 1.0);
      const double intensity = light->GetIntensity();
      for (int c = 0; c < 3; ++c)
      {
        d.Toward[c] = static_cast<float>(toward[c]);
        d.Position[c] = static_cast<float>(pos[c]);
        d.Attenuation[c] = static_cast<float>(light->GetAttenuationValues()[c]);
        d.Diffuse[c] = static_cast<float>(light->GetDiffuseColor()[c] * intensity);
        d.Specular[c] = static_cast<float>(light->GetSpecularColor()[c] * intensity);
      }
      const double cone = light->GetConeAngle();
      d.ConeExponentPositional[0] =
        cone < 90.0 ? static_cast<float>(std::cos(vtkMath::RadiansFromDegrees(cone))) : -2.f;
      d.ConeExponentPositional[1] = static_cast<float>(light->GetExponent());
      if (!light->LightTypeIsHeadlight())
      {
        d.ConeExponentPositional[2] = light->GetPositional() ? 1.f : 0.f;
      }
      lights.push_back(d);
    }
    if (lights.empty())
    {
      // No light on: what vtkRenderer would create (a white headlight of intensity 1), or,
      // without automatic light creation, no light at all (the ambient term alone).
      LightData d{};
      if (ren->GetAutomaticLightCreation())
      {
        for (int c = 0; c < 3; ++c)
        {
          d.Diffuse[c] = d.Specular[c] = 1.f;
        }
        d.ConeExponentPositional[0] = -2.f;
        d.ConeExponentPositional[2] = 2.f;
      }
      lights.push_back(d);
    }
    defines << "#define MEDVIS_SHADE 1\n#define MEDVIS_LIGHTS " << lights.size() << "\n";
  }
  if (gradientOpacity)
  {
    defines << "#define MEDVIS_GRADIENT_OPACITY 1\n";
  }
  if (blendMode == ISOSURFACE_BLEND)
  {
    defines << "#define MEDVIS_ISO_COUNT " << isoValues.size() << "\n";
  }
  if (twoD)
  {
    defines << "#define MEDVIS_TF2D 1\n";
  }
  const bool cutFaces = shade && blendMode == COMPOSITE_BLEND && !twoD && clipping &&
    this->CutFaceShading;
  if (cutFaces)
  {
    defines << "#define MEDVIS_CUT_FACES 1\n";
  }
  const std::string key = defines.str();
  auto found = in.Programs.find(key);
  if (found != in.Programs.end() && !found->second->IsReady())
  {
    // Released behind our back (e.g. the context was torn down): rebuilt below, with a vertex
    // array bound to the new program.
    in.ReleaseProgram(found, renWin);
    found = in.Programs.end();
  }
  vtkMedVisRaycastProgram* quad = nullptr;
  if (found == in.Programs.end())
  {
    while (in.Programs.size() >= MaxCompiledVariants)
    {
      auto oldest = in.Programs.begin();
      for (auto it = in.Programs.begin(); it != in.Programs.end(); ++it)
      {
        if (in.ProgramLastUse[it->first] < in.ProgramLastUse[oldest->first])
        {
          oldest = it;
        }
      }
      in.ReleaseProgram(oldest, renWin);
    }
    const std::string fs = medvis::RaycastFragmentShader(key);
    std::unique_ptr<vtkMedVisRaycastProgram> helper(new vtkMedVisRaycastProgram);
    ++this->ShaderBuildCount;
    if (!helper->Build(renWin, medvis::RaycastVertexShader(), fs))
    {
      helper->ReleaseGraphicsResources(renWin);
      fail("The raycasting shader failed to compile or link (see the shader log above).");
      return;
    }
    quad = helper.get();
    in.Programs[key] = std::move(helper);
  }
  else
  {
    quad = found->second.get();
    quad->Use(renWin);
  }
  in.ProgramLastUse[key] = ++in.ProgramUses;
  vtkShaderProgram* program = quad->GetProgram();
  if (!program)
  {
    fail("The raycasting shader program is not available.");
    return;
  }

  // ---- Clip-plane texture: re-uploaded only when the texture-space planes change ------------------
  if (clipping && (!in.PlaneTexture || !in.PlaneTexture->GetHandle() ||
                    in.UploadedPlanes != clip.Planes))
  {
    const int count = static_cast<int>(clip.Planes.size());
    const int texWidth = std::min(count, PlaneRow);
    const int texHeight = (count + PlaneRow - 1) / PlaneRow;
    // Padding texels hold 0.u + 1 >= 0, a plane every point satisfies (never read anyway).
    std::vector<float> texels(static_cast<size_t>(texWidth) * texHeight * 4, 0.f);
    for (size_t i = 3; i < texels.size(); i += 4)
    {
      texels[i] = 1.f;
    }
    for (int i = 0; i < count; ++i)
    {
      for (int c = 0; c < 4; ++c)
      {
        texels[4 * static_cast<size_t>(i) + c] = static_cast<float>(clip.Planes[i][c]);
      }
    }
    if (!in.PlaneTexture)
    {
      in.PlaneTexture = vtkSmartPointer<vtkTextureObject>::New();
      in.PlaneTexture->SetContext(renWin);
    }
    in.PlaneTexture->SetWrapS(vtkTextureObject::ClampToEdge);
    in.PlaneTexture->SetWrapT(vtkTextureObject::ClampToEdge);
    in.PlaneTexture->SetMinificationFilter(vtkTextureObject::Nearest);
    in.PlaneTexture->SetMagnificationFilter(vtkTextureObject::Nearest);
    in.PlaneTexture->SetInternalFormat(GL_RGBA32F);
    if (!in.PlaneTexture->Create2DFromRaw(texWidth, texHeight, 4, VTK_FLOAT, texels.data()))
    {
      in.UploadedPlanes.clear();
      fail("Uploading the clip-plane texture failed.");
      return;
    }
    in.UploadedPlanes = clip.Planes;
    in.PlaneBytes = static_cast<vtkIdType>(texels.size() * sizeof(float));
    ++this->ClippingPlaneUploadCount;
  }

  // ---- Uniforms ----------------------------------------------------------------------------------
  in.VolumeTexture->Activate();
  in.TableTexture->Activate();
  program->SetUniformi("in_volume", in.VolumeTexture->GetTextureUnit());
  program->SetUniformi("in_table", in.TableTexture->GetTextureUnit());
  if (useDepth)
  {
    in.DepthTexture->Activate();
    program->SetUniformi("in_sceneDepth", in.DepthTexture->GetTextureUnit());
  }
  if (clipping)
  {
    in.PlaneTexture->Activate();
    program->SetUniformi("in_planes", in.PlaneTexture->GetTextureUnit());
    program->SetUniformi("in_planeCount", static_cast<int>(clip.Planes.size()));
  }
  const bool usePrefix =
    skipping && (blendMode == COMPOSITE_BLEND || blendMode == ADDITIVE_BLEND);
  // The pyramid level whose bricks hold about 8 samples along a ray at this step (a brick
  // lookup costs about what a few samples do; bricks much larger skip less; 8 was the fastest
  // of 8, 16 and 32 on the real CT with llvmpipe).
  size_t brickLevel = 0;
  if (skipping)
  {
    const double samplesPerVoxel = minSpacing / step;
    while (brickLevel + 1 < in.BrickLevels.size() &&
      in.BrickLevels[brickLevel].BrickSize * samplesPerVoxel < 8.0)
    {
      ++brickLevel;
    }
    this->LastBrickSize = in.BrickLevels[brickLevel].BrickSize;
  }
  if (shade || gradientOpacity || twoD || blendMode == ISOSURFACE_BLEND)
  {
    const float texel[3] = { 1.f / dims[0], 1.f / dims[1], 1.f / dims[2] };
    program->SetUniform3f("in_texelSize", texel);
    // Index-space derivatives -> world-space gradient: the inverse transpose of the linear part
    // of index -> world (spacing, direction matrix, the vtkVolume's matrix).
    glm::mat3 normalMatrix(glm::transpose(glm::inverse(glm::dmat3(frames.IndexToWorld))));
    program->SetUniformMatrix3x3("in_indexToWorldNormal", &normalMatrix[0][0]);
    program->SetUniformf("in_valueScale", static_cast<float>(in.Encoding.Scale));
  }
  if (shade)
  {
    const int n = static_cast<int>(lights.size());
    std::vector<float> toward, position, attenuation, cone, diffuse, specular;
    for (const auto& l : lights)
    {
      toward.insert(toward.end(), l.Toward, l.Toward + 3);
      position.insert(position.end(), l.Position, l.Position + 3);
      attenuation.insert(attenuation.end(), l.Attenuation, l.Attenuation + 3);
      cone.insert(cone.end(), l.ConeExponentPositional, l.ConeExponentPositional + 3);
      diffuse.insert(diffuse.end(), l.Diffuse, l.Diffuse + 3);
      specular.insert(specular.end(), l.Specular, l.Specular + 3);
    }
    program->SetUniform3fv("in_lightToward", n, reinterpret_cast<const float(*)[3]>(toward.data()));
    program->SetUniform3fv(
      "in_lightPosition", n, reinterpret_cast<const float(*)[3]>(position.data()));
    program->SetUniform3fv(
      "in_lightAttenuation", n, reinterpret_cast<const float(*)[3]>(attenuation.data()));
    program->SetUniform3fv(
      "in_lightConeExponentPositional", n, reinterpret_cast<const float(*)[3]>(cone.data()));
    program->SetUniform3fv("in_lightDiffuse", n, reinterpret_cast<const float(*)[3]>(diffuse.data()));
    program->SetUniform3fv(
      "in_lightSpecular", n, reinterpret_cast<const float(*)[3]>(specular.data()));
    const float material[4] = { static_cast<float>(property->GetAmbient(0)),
      static_cast<float>(property->GetDiffuse(0)), static_cast<float>(property->GetSpecular(0)),
      static_cast<float>(property->GetSpecularPower(0)) };
    program->SetUniform4f("in_material", material);
    program->SetUniformi("in_twoSidedLighting", ren->GetTwoSidedLighting() ? 1 : 0);
    glm::mat4 textureToWorld(frames.TextureToWorld);
    program->SetUniformMatrix4x4("in_textureToWorld", &textureToWorld[0][0]);
  }
  if (gradientOpacity)
  {
    in.GradientOpacityTexture->Activate();
    program->SetUniformi("in_gradientOpacity", in.GradientOpacityTexture->GetTextureUnit());
    program->SetUniformf("in_gradientRange", static_cast<float>(in.GradientRange));
    // |g| in the functions' units: stretched by the window as the values are.
    program->SetUniformf("in_gradientScale",
      static_cast<float>((in.TableRange[1] - in.TableRange[0]) / width));
  }
  if (twoD)
  {
    in.Table2DTexture->Activate();
    program->SetUniformi("in_tf2d", in.Table2DTexture->GetTextureUnit());
    double spacing[3];
    image->GetSpacing(spacing);
    const double avgSpacing =
      (std::abs(spacing[0]) + std::abs(spacing[1]) + std::abs(spacing[2])) / 3.0;
    program->SetUniformf("in_tf2dGradientMax",
      static_cast<float>(0.25 * width / (avgSpacing > 0.0 ? avgSpacing : 1.0)));
    int tdims[3];
    table2D->GetDimensions(tdims);
    const float map[4] = { static_cast<float>((tdims[0] - 1.0) / tdims[0]),
      static_cast<float>((tdims[1] - 1.0) / tdims[1]), static_cast<float>(0.5 / tdims[0]),
      static_cast<float>(0.5 / tdims[1]) };
    program->SetUniform4f("in_tf2dMap", map);
  }
  if (cutFaces)
  {
    const float cut[2] = { static_cast<float>(this->CutFaceThickness), 0.f };
    program->SetUniform2f("in_cutFace", cut);
    const float cutDims[3] = { static_cast<float>(dims[0]), static_cast<float>(dims[1]),
      static_cast<float>(dims[2]) };
    program->SetUniform3f("in_cutDims", cutDims);
    glm::mat3 planeNormal(glm::transpose(glm::inverse(texToWorldLinear)));
    program->SetUniformMatrix3x3("in_textureToWorldNormal", &planeNormal[0][0]);
  }
  if (blendMode == DRR_BLEND)
  {
    const float drr[4] = { static_cast<float>(this->MuWater), static_cast<float>(window[0]),
      static_cast<float>(window[1]), this->WindowIsSet ? 1.f : 0.f };
    program->SetUniform4f("in_drr", drr);
  }
  if (blendMode == ISOSURFACE_BLEND)
  {
    std::vector<float> isoT;
    for (double v : isoValues)
    {
      isoT.push_back(static_cast<float>((v - window[0]) / width));
    }
    program->SetUniform1fv("in_isoT", static_cast<int>(isoT.size()), isoT.data());
    glm::mat4 textureToNdcF = ToFloat(textureToNdc);
    program->SetUniformMatrix4x4("in_textureToNdc", &textureToNdcF[0][0]);
  }
  if (skipping)
  {
    in.BrickTextures[brickLevel]->Activate();
    program->SetUniformi("in_bricks", in.BrickTextures[brickLevel]->GetTextureUnit());
    const float volumeDims[3] = { static_cast<float>(dims[0]), static_cast<float>(dims[1]),
      static_cast<float>(dims[2]) };
    program->SetUniform3f("in_volumeDims", volumeDims);
    const medvis::BrickGrid& level = in.BrickLevels[brickLevel];
    const float brickCount[3] = { static_cast<float>(level.Dims[0]),
      static_cast<float>(level.Dims[1]), static_cast<float>(level.Dims[2]) };
    program->SetUniform3f("in_brickCount", brickCount);
    program->SetUniformf("in_brickSize", static_cast<float>(level.BrickSize));
    if (usePrefix)
    {
      in.PrefixTexture->Activate();
      program->SetUniformi("in_visiblePrefix", in.PrefixTexture->GetTextureUnit());
    }
  }

  glm::mat4 ndcToTextureF = ToFloat(ndcToTexture);
  program->SetUniformMatrix4x4("in_ndcToTexture", &ndcToTextureF[0][0]);
  glm::mat3 texToWorldF(texToWorldLinear);
  program->SetUniformMatrix3x3("in_textureToWorldLinear", &texToWorldF[0][0]);
  const float boxMin[3] = { static_cast<float>(frames.TextureBoxMin.x),
    static_cast<float>(frames.TextureBoxMin.y), static_cast<float>(frames.TextureBoxMin.z) };
  const float boxMax[3] = { static_cast<float>(frames.TextureBoxMax.x),
    static_cast<float>(frames.TextureBoxMax.y), static_cast<float>(frames.TextureBoxMax.z) };
  program->SetUniform3f("in_boxMin", boxMin);
  program->SetUniform3f("in_boxMax", boxMax);
  const float viewport[4] = { static_cast<float>(vpX), static_cast<float>(vpY),
    static_cast<float>(vpWidth), static_cast<float>(vpHeight) };
  program->SetUniform4f("in_viewport", viewport);
  program->SetUniformf("in_stepWorld", static_cast<float>(step));
  program->SetUniformi("in_maxSteps", maxSteps);
  program->SetUniformf("in_invUnitDistance",
    static_cast<float>(1.0 / std::max(1e-12, property->GetScalarOpacityUnitDistance(0))));
  program->SetUniform3f("in_valueToT", valueToT);
  // Texel centres of the table: t = 0 -> first entry, t = 1 -> last entry.
  const float tableMap[2] = { static_cast<float>((TableSize - 1.0) / TableSize),
    static_cast<float>(0.5 / TableSize) };
  program->SetUniform2f("in_tableMap", tableMap);
  program->SetUniformf("in_ertThreshold", static_cast<float>(this->EarlyRayTerminationThreshold));
  if (blendMode == AVERAGE_INTENSITY_BLEND)
  {
    // The averaged range, in the same window-normalised units as t.
    const double* avg = this->AverageIPScalarRange;
    const float avgRange[2] = { static_cast<float>((avg[0] - window[0]) / width),
      static_cast<float>((avg[1] - window[0]) / width) };
    program->SetUniform2f("in_averageRange", avgRange);
  }
  if (overrides)
  {
    float below[4], above[4], belowMask[4], aboveMask[4];
    for (int i = 0; i < 4; ++i)
    {
      below[i] = static_cast<float>(classification.Below[i]);
      above[i] = static_cast<float>(classification.Above[i]);
      belowMask[i] = static_cast<float>(classification.BelowMask[i]);
      aboveMask[i] = static_cast<float>(classification.AboveMask[i]);
    }
    program->SetUniform4f("in_belowValue", below);
    program->SetUniform4f("in_aboveValue", above);
    program->SetUniform4f("in_belowMask", belowMask);
    program->SetUniform4f("in_aboveMask", aboveMask);
  }

  // ---- Draw ---------------------------------------------------------------------------------------
  {
    vtkOpenGLState* state = renWin->GetState();
    vtkOpenGLState::ScopedglEnableDisable depthTest(state, GL_DEPTH_TEST);
    vtkOpenGLState::ScopedglEnableDisable blend(state, GL_BLEND);
    vtkOpenGLState::ScopedglEnableDisable cull(state, GL_CULL_FACE);
    vtkOpenGLState::ScopedglEnableDisable scissorTest(state, GL_SCISSOR_TEST);
    vtkOpenGLState::ScopedglDepthMask depthMask(state);
    vtkOpenGLState::ScopedglDepthFunc depthFunc(state);
    vtkOpenGLState::ScopedglBlendFuncSeparate blendFunc(state);
    vtkOpenGLState::ScopedglScissor scissor(state);
    state->vtkglDisable(GL_CULL_FACE);
    if (blendMode == ISOSURFACE_BLEND)
    {
      // Surfaces write their depth (geometry drawn later intersects them); the rays already end
      // at the opaque scene's depth, so every hit passes the test.
      state->vtkglEnable(GL_DEPTH_TEST);
      state->vtkglDepthFunc(GL_LESS);
      state->vtkglDepthMask(GL_TRUE);
    }
    else
    {
      state->vtkglDisable(GL_DEPTH_TEST);
      state->vtkglDepthMask(GL_FALSE);
    }
    state->vtkglEnable(GL_BLEND);
    // The shader writes premultiplied colour: composite "over" what is already drawn.
    state->vtkglBlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    state->vtkglEnable(GL_SCISSOR_TEST);
    state->vtkglScissor(vpX + rect[0], vpY + rect[1], rect[2], rect[3]);
    // GPU time of the pass: the previous frame's query is read once its result is there (no
    // stall); a new one is started only when none is pending.
    const bool timers = GLEW_VERSION_3_3 || GLEW_ARB_timer_query;
    if (timers && in.TimerQuery && in.TimerPending)
    {
      GLint available = 0;
      glGetQueryObjectiv(in.TimerQuery, GL_QUERY_RESULT_AVAILABLE, &available);
      if (available)
      {
        GLuint64 nanoseconds = 0;
        glGetQueryObjectui64v(in.TimerQuery, GL_QUERY_RESULT, &nanoseconds);
        this->LastDrawTime = static_cast<double>(nanoseconds) * 1e-9;
        in.TimerPending = false;
      }
    }
    if (timers && !in.TimerQuery)
    {
      glGenQueries(1, &in.TimerQuery);
    }
    const bool timing = timers && in.TimerQuery && !in.TimerPending;
    if (timing)
    {
      glBeginQuery(GL_TIME_ELAPSED, in.TimerQuery);
    }
    quad->Render();
    if (timing)
    {
      glEndQuery(GL_TIME_ELAPSED);
      in.TimerPending = true;
    }
  }

  in.VolumeTexture->Deactivate();
  in.TableTexture->Deactivate();
  if (useDepth)
  {
    in.DepthTexture->Deactivate();
  }
  if (clipping)
  {
    in.PlaneTexture->Deactivate();
  }
  if (skipping)
  {
    in.BrickTextures[brickLevel]->Deactivate();
  }
  if (usePrefix)
  {
    in.PrefixTexture->Deactivate();
  }
  if (gradientOpacity)
  {
    in.GradientOpacityTexture->Deactivate();
  }
  if (twoD)
  {
    in.Table2DTexture->Deactivate();
  }
  vtkOpenGLCheckErrorMacro("failed after raycasting the volume");
  in.LastReportedProblem.clear();
  this->LastRenderDrew = true;
}

//------------------------------------------------------------------------------
void vtkMedVisRaycastMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SampleDistance: " << this->SampleDistance << "\n";
  os << indent << "AutoAdjustSampleDistances: " << this->AutoAdjustSampleDistances << "\n";
  os << indent << "LockSampleDistanceToInputSpacing: " << this->LockSampleDistanceToInputSpacing
     << "\n";
  os << indent << "ActualSampleDistance: " << this->ActualSampleDistance << "\n";
  os << indent << "EarlyRayTerminationThreshold: " << this->EarlyRayTerminationThreshold << "\n";
  os << indent << "EmptySpaceSkipping: " << this->EmptySpaceSkipping << "\n";
  os << indent << "BrickSize: " << this->BrickSize << "\n";
  os << indent << "LastBrickSize: " << this->LastBrickSize << "\n";
  os << indent << "MuWater: " << this->MuWater << "\n";
  os << indent << "CutFaceShading: " << this->CutFaceShading << "\n";
  os << indent << "CutFaceThickness: " << this->CutFaceThickness << "\n";
  os << indent << "UseJittering: " << this->UseJittering << "\n";
  os << indent << "MaximumInteractiveSampleDistanceFactor: "
     << this->MaximumInteractiveSampleDistanceFactor << "\n";
  os << indent << "LastSampleDistanceFactor: " << this->LastSampleDistanceFactor << "\n";
  os << indent << "LastDrawTime: " << this->LastDrawTime << "\n";
  os << indent << "BrickGridBuildCount: " << this->BrickGridBuildCount << "\n";
  os << indent << "LastBrickGridBuildTime: " << this->LastBrickGridBuildTime << "\n";
  os << indent << "Window: ";
  if (this->WindowIsSet)
  {
    os << "[" << this->Window[0] << ", " << this->Window[1] << "]\n";
  }
  else
  {
    os << "(functions' range)\n";
  }
  os << indent << "BelowWindowOpacity: "
     << (this->UseBelowWindowOpacity ? std::to_string(this->BelowWindowOpacity) : "(unset)")
     << "\n";
  os << indent << "AboveWindowOpacity: "
     << (this->UseAboveWindowOpacity ? std::to_string(this->AboveWindowOpacity) : "(unset)")
     << "\n";
  os << indent << "UseBelowWindowColor: " << this->UseBelowWindowColor << "\n";
  os << indent << "UseAboveWindowColor: " << this->UseAboveWindowColor << "\n";
  os << indent << "MaximumTextureMemory: " << this->MaximumTextureMemory << "\n";
  os << indent << "VolumeUploadCount: " << this->VolumeUploadCount << "\n";
  os << indent << "TransferFunctionUploadCount: " << this->TransferFunctionUploadCount << "\n";
  os << indent << "ShaderBuildCount: " << this->ShaderBuildCount << "\n";
  os << indent << "ClippingMode: "
     << (this->ClippingMode == CLIPPING_MODE_CUT_AWAY ? "cut-away" : "keep") << "\n";
  os << indent << "ClippingPlaneUploadCount: " << this->ClippingPlaneUploadCount << "\n";
  os << indent << "LastClippingPlaneCount: " << this->LastClippingPlaneCount << "\n";
  os << indent << "GPUMemoryBytes: " << this->GetGPUMemoryBytes() << "\n";
}

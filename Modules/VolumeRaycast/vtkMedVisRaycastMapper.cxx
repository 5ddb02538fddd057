#include "vtkMedVisRaycastMapper.h"

#include "Private/vtkMedVisBrickAtlas.h"
#include "Private/vtkMedVisBrickProxy.h"
#include "Private/vtkMedVisBrickPyramid.h"
#include "Private/vtkMedVisBrickResidency.h"
#include "Private/vtkMedVisClassification.h"
#include "Private/vtkMedVisClipPlanes.h"
#include "Private/vtkMedVisComponents.h"
#include "Private/vtkMedVisFrameTimer.h"
#include "Private/vtkMedVisGLResourceGuard.h"
#include "Private/vtkMedVisGLResourceRegistry.h"
#include "Private/vtkMedVisGLStateGuard.h"
#include "Private/vtkMedVisLabelBricks.h"
#include "Private/vtkMedVisLookupTexture.h"
#include "Private/vtkMedVisMaskTexture.h"
#include "Private/vtkMedVisOffscreenTarget.h"
#include "Private/vtkMedVisOverlayTextures.h"
#include "Private/vtkMedVisOverlays.h"
#include "Private/vtkMedVisRaycastProgram.h"
#include "Private/vtkMedVisRaycastUniforms.h"
#include "Private/vtkMedVisRenderRequest.h"
#include "Private/vtkMedVisSceneDepth.h"
#include "Private/vtkMedVisShaderSource.h"
#include "Private/vtkMedVisShaderVariantCache.h"
#include "Private/vtkMedVisVolumeTexture.h"
#include "Private/vtkMedVisWorkCounters.h"

#include "Private/vtkMedVisOpenGL.h"
#include "vtkAlgorithm.h"
#include "vtkAlgorithmOutput.h"
#include "vtkBoundingBox.h"
#include "vtkCamera.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLError.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkRenderer.h"
#include "vtkTextureObject.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkMedVisRaycastMapper);

namespace
{
// Width of the colour+opacity table (Private/vtkMedVisShaderSource.h): 4096 entries resolve a
// 1 HU step over a 4000 HU CT function; linear filtering between entries makes the lookup
// piecewise linear.
using medvis::raycast::TableSize;

// Entries of the gradient-opacity table (Private/vtkMedVisShaderSource.h).
constexpr int GradientOpacitySize = medvis::raycast::GradientTableSize;

// Clip planes are stored in rows of this many texels (the shader's MEDVIS_PLANE_ROW): any
// number of planes fits a 2D texture far below GL_MAX_TEXTURE_SIZE in either direction.
using medvis::raycast::PlaneRow;
}

//------------------------------------------------------------------------------
// The stages that hold GL objects, their registry, and what is reported once per cause.
class vtkMedVisRaycastMapper::vtkInternals
{
public:
  vtkInternals()
    : Table(GL_RGBA32F, true, false)
    , Prefix(GL_R32F, false, false)
    , GradientOpacity(GL_R32F, true, false)
    , Table2D(GL_RGBA32F, true, true)
    , Planes(GL_RGBA32F, false, true)
    , ComponentTables(GL_RGBA32F, true, true)
    , ComponentPrefix(GL_R32F, false, true)
    , ComponentGradientOpacity(GL_R32F, true, true)
    , Guard([this](vtkWindow* window) { this->Registry.ReleaseAll(window); })
  {
    for (vtkMedVisGLResource* resource :
      std::initializer_list<vtkMedVisGLResource*>{ &this->Volume, &this->Table, &this->SceneDepth,
        &this->Planes, &this->Bricks, &this->Prefix, &this->GradientOpacity, &this->Table2D,
        &this->Timer, &this->Programs, &this->Work, &this->Proxy, &this->Mask, &this->LabelBricks,
        &this->Target, &this->ComponentTables, &this->ComponentGradientOpacity,
        &this->ComponentPrefix, &this->Atlas, &this->OverlayTextures })
    {
      this->Registry.Add(resource);
    }
  }

  vtkMedVisVolumeTexture Volume;
  vtkMedVisBrickAtlas Atlas;              // instead of Volume when the request bricks the volume
  vtkMedVisLookupTexture Table;           // colour + opacity, TableSize RGBA entries
  vtkMedVisLookupTexture Prefix;          // visibility prefix of Table (skipping)
  vtkMedVisLookupTexture GradientOpacity; // over |gradient| in [0, Domain[1]]
  vtkMedVisLookupTexture Table2D;         // the 2D transfer function's RGBA image
  vtkMedVisLookupTexture Planes;          // clip planes in texture space
  vtkMedVisLookupTexture ComponentTables; // multi-component: one table row per component
  vtkMedVisLookupTexture ComponentPrefix; // ... and each row's visibility prefix (skipping)
  vtkMedVisLookupTexture ComponentGradientOpacity;   // ... one gradient-opacity row per component
  double ComponentGradientRange[4] = { 1, 1, 1, 1 }; // |gradient| each row spans
  vtkMedVisBrickPyramid Bricks;
  vtkMedVisSceneDepth SceneDepth;
  vtkMedVisFrameTimer Timer;
  vtkMedVisShaderVariantCache Programs;
  vtkMedVisWorkCounters Work;       // WorkCounting only
  vtkMedVisBrickProxy Proxy;        // ProxyGeometry
  vtkMedVisMaskTexture Mask;        // MaskInput: labels and label table
  vtkMedVisLabelBricks LabelBricks; // ... and the bricks' label sets (leaping)
  vtkIdType PrefixUnionVersion = 0; // the Mask union the prefix was built with
  vtkMedVisOffscreenTarget Target;  // RenderToImage, ImageSampleDistance != 1
  vtkNew<vtkImageData> ColorImage;  // RenderToImage's last frame
  vtkNew<vtkImageData> DepthImage;
  std::vector<float> PrefixValues; // the visibility prefix on the CPU, for the proxy
  std::vector<unsigned char> OverlayVisibleBricks; // with overlays, for the proxy (UpdateProxy)
  std::vector<float> ComponentPrefixValues;        // ... of each component row (multi-component)
  int FlatBelow = 0;                        // last table entry equal to the first (for the proxy)
  int FlatAbove = 0;                        // first table entry equal to the last
  vtkMedVisOverlayTextures OverlayTextures; // inputs 1..3: a texture and a table each
  vtkMedVisGLResourceRegistry Registry;     // all of the above

  // Inputs 1..3 as the API set them (vtkMedVisOverlays.h); slot = input - 1.
  struct OverlaySlot
  {
    vtkSmartPointer<vtkImageData> Data;     // SetOverlayInputData, or ...
    vtkSmartPointer<vtkAlgorithm> Producer; // ... SetOverlayInputConnection's producer and port
    int Port = 0;
    vtkSmartPointer<vtkVolumeProperty> Property;
    vtkSmartPointer<vtkMatrix4x4> Matrix;
    bool WindowIsSet = false;
    double Window[2] = { 0.0, 1.0 };
  };
  OverlaySlot Overlays[medvis::MaxOverlays];
  double UnionBounds[6] = { 0, -1, 0, -1, 0, -1 };

  // The encoding of the volume as uploaded (one texture or the atlas).
  const medvis::TextureEncoding& VolumeEncoding() const
  {
    return this->Atlas.IsPrepared() ? this->Atlas.GetEncoding() : this->Volume.GetEncoding();
  }

  // Stages of Render() that only move data between the mapper and the stages above.
  bool UploadVolume(vtkMedVisRaycastMapper* self, vtkOpenGLRenderWindow* window,
    const vtkMedVisRenderRequest::Input& input, std::string& problem);
  bool UpdateTables(vtkMedVisRaycastMapper* self, vtkOpenGLRenderWindow* window,
    const vtkMedVisRenderRequest::Input& input, const medvis::Classification& classification,
    bool wantPrefix, std::string& problem);
  bool UpdateComponentTables(vtkMedVisRaycastMapper* self, vtkOpenGLRenderWindow* window,
    const medvis::Components& components, bool wantPrefix, std::string& problem);
  double SampleDistance(vtkMedVisRaycastMapper* self, vtkVolume* volume,
    const vtkMedVisRenderRequest::Input& input, double minSpacing);
  vtkMedVisRaycastUniforms::Textures Textures(const vtkMedVisRenderRequest& request) const;
  void FlatEndsT(bool overrides, double t[2]) const;
  bool UpdateProxy(vtkMedVisRaycastMapper* self, const vtkMedVisRenderRequest::Input& input,
    const medvis::Classification& classification, size_t level, bool& pays, std::string& problem);
  bool UpdateResidency(vtkMedVisRaycastMapper* self, vtkOpenGLRenderWindow* window,
    vtkRenderer* renderer, vtkVolume* volume, const vtkMedVisRenderRequest::Input& input,
    const medvis::Classification& classification, bool prefixReady, std::string& problem);
  bool PlaceRayGrid(vtkMedVisRaycastMapper* self, vtkMedVisRenderRequest::Geometry& geometry);
  bool FinishOffscreen(vtkMedVisRaycastMapper* self, vtkOpenGLRenderWindow* window,
    const vtkMedVisRenderRequest& request, const int windowViewport[4], const int windowRect[4],
    std::string& problem);

  // Errors (and warnings) that would otherwise repeat every frame are reported once per cause.
  std::string LastReportedProblem;
  std::string LastClipProblem;
  bool WarnedNoWorkCounting = false;

  // Knows the window whose context holds our objects, and frees them when it goes away
  // (declared last: destroyed first, while the stages it releases still exist).
  medvis::GLResourceGuard Guard;
};

//------------------------------------------------------------------------------
namespace
{
using Texels = vtkMedVisLookupTexture::Texels;

// Counts an upload into `count`, or says why it failed.
bool Counted(
  vtkMedVisLookupTexture::Result result, const char* error, vtkIdType& count, std::string& problem)
{
  if (result == vtkMedVisLookupTexture::Failed)
  {
    problem = error;
    return false;
  }
  count += result == vtkMedVisLookupTexture::Uploaded ? 1 : 0;
  return true;
}

// Visibility prefix of the very table the shader reads: prefix[k] counts the entries 0..k with
// non-zero opacity (exact in float up to 2^24 entries), here or in any label row (`labels`, the
// largest label opacity per entry; empty without a label map).
void FillPrefix(const std::vector<float>& rgba, const std::vector<float>& labels, Texels& t)
{
  t.Width = TableSize;
  t.Values.resize(TableSize);
  float count = 0.f;
  for (int k = 0; k < TableSize; ++k)
  {
    count += rgba[4 * k + 3] > 0.f || (!labels.empty() && labels[k] > 0.f) ? 1.f : 0.f;
    t.Values[k] = count;
  }
}

// Whether the brick proxy serves the frame's blend mode (it then picks the finer brick level);
// with overlays composite, MIP and MinIP (the modes that skip with them, vtkMedVisRenderRequest).
bool ProxyServes(const vtkMedVisRenderRequest::Input& input)
{
  int rule = 0;
  return vtkMedVisBrickProxy::RuleFor(input.BlendMode, input.Encoding.IsFloat(), rule) &&
    (!input.Overlays.Enabled() || input.BlendMode != vtkVolumeMapper::ADDITIVE_BLEND);
}

// The gradient-opacity table over [0, last node] (beyond it the last value holds: clamped
// lookup); `range` gets the last node.
void FillGradientTable(vtkPiecewiseFunction* function, Texels& t, double& gradientRange)
{
  double range[2];
  function->GetRange(range);
  gradientRange = range[1] > 0.0 ? range[1] : 1.0;
  t.Width = GradientOpacitySize;
  t.Values.resize(GradientOpacitySize);
  for (int i = 0; i < GradientOpacitySize; ++i)
  {
    t.Values[i] = static_cast<float>(
      function->GetValue(gradientRange * i / static_cast<double>(GradientOpacitySize - 1)));
  }
}

// The key of the clip-plane texture: the texture-space planes compared in double (an unchanged
// set, even after a Modified() on a plane, costs nothing).
vtkMedVisLookupTexture::Key PlaneKey(const std::vector<glm::dvec4>& planes)
{
  vtkMedVisLookupTexture::Key key;
  for (const glm::dvec4& p : planes)
  {
    key.Values.insert(key.Values.end(), { p.x, p.y, p.z, p.w });
  }
  return key;
}
}

//------------------------------------------------------------------------------
namespace
{
// Keeps the offscreen target bound for the ray pass (none: nothing to do).
struct TargetBinding
{
  vtkMedVisOffscreenTarget* Target;
  vtkOpenGLRenderWindow* Window;
  ~TargetBinding()
  {
    if (this->Target)
    {
      this->Target->End(this->Window);
    }
  }
};
}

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
  , ImageSampleDistance(1.0f)
  , MinimumImageSampleDistance(1.0f)
  , MaximumImageSampleDistance(10.0f)
  , LastImageSampleDistance(1.0)
  , RenderToImage(0)
  , DepthImageScalarType(VTK_FLOAT)
  , ClampDepthToBackface(0)
  , LastDrawTime(-1.0)
  , LastBrickGridBuildTime(0.0)
  , BrickGridBuildCount(0)
  , WindowIsSet(false)
  , Window{ 0.0, 1.0 }
  , LastFunctionRange{ 0.0, 1.0 }
  , ComponentWindowIsSet{ false, false, false, false }
  , ComponentWindow{ { 0.0, 1.0 }, { 0.0, 1.0 }, { 0.0, 1.0 }, { 0.0, 1.0 } }
  , LastComponentWindow{ { 0.0, 1.0 }, { 0.0, 1.0 }, { 0.0, 1.0 }, { 0.0, 1.0 } }
  , UseBelowWindowOpacity(false)
  , UseAboveWindowOpacity(false)
  , UseBelowWindowColor(false)
  , UseAboveWindowColor(false)
  , BelowWindowOpacity(0.0)
  , AboveWindowOpacity(0.0)
  , BelowWindowColor{ 0.0, 0.0, 0.0 }
  , AboveWindowColor{ 1.0, 1.0, 1.0 }
  , MaximumTextureMemory(0)
  , BrickSizeForTesting(0)
  , VolumeUploadCount(0)
  , TransferFunctionUploadCount(0)
  , ShaderBuildCount(0)
  , ClippingPlaneUploadCount(0)
  , ClippingMode(CLIPPING_MODE_KEEP)
  , LastClippingPlaneCount(0)
  , LastRenderDrew(false)
  , WorkCounting(false)
  , ProxyGeometry(true)
  , LastProxyFaceCount(0)
  , LastProxyVisibleBricks(0)
  , LastUploadedBrickCount(0)
  , MaskInput(nullptr)
  , MaskType(LabelMapMaskType)
  , MaskBlendFactor(1.0f)
  , SmoothLabelBoundaries(true)
  , MaskUploadCount(0)
  , Internals(new vtkInternals)
{
  std::fill(std::begin(this->LastWorkCounts), std::end(this->LastWorkCounts), vtkIdType(-1));
}

//------------------------------------------------------------------------------
vtkIdType vtkMedVisRaycastMapper::GetLastWorkCount(int counter) const
{
  return counter >= 0 && counter < WORK_COUNTER_COUNT ? this->LastWorkCounts[counter] : -1;
}

//------------------------------------------------------------------------------
vtkMedVisRaycastMapper::~vtkMedVisRaycastMapper()
{
  // The guard frees the GL objects with their context current, if that window still lives.
  this->Internals->Guard.Release();
  this->SetMaskInput(nullptr);
}

//------------------------------------------------------------------------------
vtkCxxSetObjectMacro(vtkMedVisRaycastMapper, MaskInput, vtkImageData);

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
void vtkMedVisRaycastMapper::SetWindow(int component, double lo, double hi)
{
  if (component < 0 || component > 3)
  {
    vtkErrorMacro("SetWindow(" << component << ", ...): components are 0 to 3.");
    return;
  }
  if (component == 0)
  {
    this->SetWindow(lo, hi);
    return;
  }
  double* w = this->ComponentWindow[component];
  if (!std::isfinite(lo) || !std::isfinite(hi) || !(lo < hi))
  {
    vtkErrorMacro("SetWindow(" << component << ", " << lo << ", " << hi
                               << "): the window needs finite bounds with lo < hi; keeping ["
                               << w[0] << ", " << w[1] << "].");
    return;
  }
  if (this->ComponentWindowIsSet[component] && w[0] == lo && w[1] == hi)
  {
    return;
  }
  w[0] = lo;
  w[1] = hi;
  this->ComponentWindowIsSet[component] = true;
  this->Modified();
}

void vtkMedVisRaycastMapper::ResetWindow(int component)
{
  if (component == 0)
  {
    this->ResetWindow();
  }
  else if (component > 0 && component < 4 && this->ComponentWindowIsSet[component])
  {
    this->ComponentWindowIsSet[component] = false;
    this->Modified();
  }
}

bool vtkMedVisRaycastMapper::GetWindowIsSet(int component) const
{
  if (component == 0)
  {
    return this->WindowIsSet;
  }
  return component > 0 && component < 4 && this->ComponentWindowIsSet[component];
}

void vtkMedVisRaycastMapper::GetWindow(int component, double window[2]) const
{
  if (component <= 0 || component > 3)
  {
    this->GetWindow(window);
    return;
  }
  const double* w = this->ComponentWindowIsSet[component] ? this->ComponentWindow[component]
                                                          : this->LastComponentWindow[component];
  window[0] = w[0];
  window[1] = w[1];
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

bool vtkMedVisRaycastMapper::GetEffectiveWindow(vtkVolumeProperty* property, double window[2])
{
  medvis::Classification classification;
  if (!property || !medvis::SetUpClassification(property, this, classification))
  {
    return false;
  }
  window[0] = classification.Window[0];
  window[1] = classification.Window[1];
  return true;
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
  return this->Internals->Registry.GetGPUMemoryBytes();
}

//------------------------------------------------------------------------------
vtkIdType vtkMedVisRaycastMapper::GetViewportBufferBytes() const
{
  return this->Internals->Proxy.GetTargetBytes() + this->Internals->SceneDepth.GetGPUMemoryBytes() +
    this->Internals->Target.GetGPUMemoryBytes();
}

//------------------------------------------------------------------------------
void vtkMedVisRaycastMapper::GetColorImage(vtkImageData* image)
{
  if (image)
  {
    image->DeepCopy(this->Internals->ColorImage);
  }
}

void vtkMedVisRaycastMapper::GetDepthImage(vtkImageData* image)
{
  if (image)
  {
    image->DeepCopy(this->Internals->DepthImage);
  }
}

//------------------------------------------------------------------------------
vtkIdType vtkMedVisRaycastMapper::GetVolumeTextureBytes() const
{
  return this->Internals->Volume.GetBytes() + this->Internals->Atlas.GetBytes();
}

vtkIdType vtkMedVisRaycastMapper::GetResidentBrickCount() const
{
  return this->Internals->Atlas.GetResidentBricks();
}

int vtkMedVisRaycastMapper::GetAtlasBrickSize() const
{
  const vtkMedVisBrickAtlas& atlas = this->Internals->Atlas;
  return atlas.GetBytes() > 0 ? atlas.GetLayout().BrickSize : 0;
}

int vtkMedVisRaycastMapper::GetAtlasLevel() const
{
  const vtkMedVisBrickAtlas& atlas = this->Internals->Atlas;
  return atlas.GetBytes() > 0 ? atlas.GetCoarsestDrawnLevel() : 0;
}

namespace
{
// Level index l of level s = 2^l (1, 2, 4, 8), -1 for any other s.
int LevelIndex(int level)
{
  for (int l = 0; l < vtkMedVisBrickAtlas::MaxLevels; ++l)
  {
    if (level == 1 << l)
    {
      return l;
    }
  }
  return -1;
}
}

vtkIdType vtkMedVisRaycastMapper::GetResidentBrickCountAtLevel(int level) const
{
  return this->Internals->Atlas.GetResidentBricks(LevelIndex(level));
}

vtkIdType vtkMedVisRaycastMapper::GetDrawnBrickCountAtLevel(int level) const
{
  return this->Internals->Atlas.GetDrawnBricks(LevelIndex(level));
}

//------------------------------------------------------------------------------
int vtkMedVisRaycastMapper::GetNumberOfGraphicsResources() const
{
  return this->Internals->Registry.GetNumberOfGraphicsResources();
}

//------------------------------------------------------------------------------
void vtkMedVisRaycastMapper::ReleaseGraphicsResources(vtkWindow* window)
{
  vtkInternals& in = *this->Internals;
  if (in.Guard.IsReleasing() || !in.Guard.GetWindow())
  {
    // Called by the guard (context current), or nothing registered: free what there is.
    in.Registry.ReleaseAll(window);
    return;
  }
  // Through the guard, which makes the owning context current and unregisters from it.
  in.Guard.Release();
}

//------------------------------------------------------------------------------
bool vtkMedVisRaycastMapper::vtkInternals::UploadVolume(vtkMedVisRaycastMapper* self,
  vtkOpenGLRenderWindow* window, const vtkMedVisRenderRequest::Input& input, std::string& problem)
{
  const bool bricked = input.Atlas.Bricked;
  if (input.Encoding.LossyConversion &&
    (bricked ? this->Atlas.NeedsUpload(input.Scalars, input.Dims, input.Encoding, input.Atlas)
             : this->Volume.NeedsUpload(input.Scalars, input.Dims, input.Encoding)))
  {
    vtkWarningWithObjectMacro(self,
      "Scalars of type " << input.Scalars->GetDataTypeAsString()
                         << " are converted to 32-bit float for the GPU; values"
                            " beyond 2^24 in magnitude lose precision.");
  }
  // One texture or the brick atlas (the request decided); the other's memory goes.
  (bricked ? static_cast<vtkMedVisGLResource&>(this->Volume) : this->Atlas)
    .ReleaseGraphicsResources(window);
  const int interpolation = input.Property->GetInterpolationType();
  // (The atlas's bricks go up in UpdateResidency, once the tables say which can be seen.)
  const int upload = bricked
    ? (this->Atlas.Prepare(window, input.Scalars, input.Dims, input.Encoding, input.Atlas)
          ? vtkMedVisVolumeTexture::Uploaded
          : vtkMedVisVolumeTexture::Unchanged)
    : static_cast<int>(this->Volume.Update(
        window, input.Scalars, input.Dims, input.Encoding, interpolation, problem));
  if (upload == vtkMedVisVolumeTexture::Failed)
  {
    return false;
  }
  self->VolumeUploadCount += upload == vtkMedVisVolumeTexture::Uploaded ? 1 : 0;
  // Brick pyramid: once per volume upload (and brick size), never for a window or TF change.
  if (input.WantSkipping)
  {
    const medvis::TextureEncoding& encoding = this->VolumeEncoding();
    const vtkMedVisBrickPyramid::Result bricks = this->Bricks.Update(window, input.Scalars,
      input.Dims, self->BrickSize, encoding.UploadType, encoding.Offset, self->VolumeUploadCount);
    if (bricks == vtkMedVisBrickPyramid::Built)
    {
      self->LastBrickGridBuildTime = this->Bricks.BuildSeconds;
      ++self->BrickGridBuildCount;
    }
    else if (bricks == vtkMedVisBrickPyramid::Failed)
    {
      vtkWarningWithObjectMacro(
        self, "Could not build the empty-space brick grid: rendering without skipping.");
    }
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkMedVisRaycastMapper::vtkInternals::UpdateTables(vtkMedVisRaycastMapper* self,
  vtkOpenGLRenderWindow* window, const vtkMedVisRenderRequest::Input& input,
  const medvis::Classification& classification, bool wantPrefix, std::string& problem)
{
  // The colour/opacity table (and, when the frame may leap, its visibility prefix): rebuilt
  // when the functions change, never for a window.
  std::vector<float> rgba;
  const vtkMedVisLookupTexture::Result table = this->Table.Update(
    window,
    { { classification.ColorFunction, classification.OpacityFunction },
      classification.ColorChannels, {} },
    [&](Texels& t)
    {
      rgba.resize(TableSize * 4);
      medvis::SampleFunctions(classification, TableSize, rgba.data());
      t = { TableSize, 1, 4, {}, rgba.data() };
    },
    wantPrefix && !this->Prefix.IsValid());
  if (!Counted(table, "Uploading the transfer-function table failed.",
        self->TransferFunctionUploadCount, problem))
  {
    return false;
  }
  if (table == vtkMedVisLookupTexture::Uploaded)
  {
    medvis::TableFlatEnds(rgba.data(), TableSize, this->FlatBelow, this->FlatAbove);
    this->Prefix.Invalidate();
    if (wantPrefix &&
      this->Prefix.Update(
        window, {},
        [&](Texels& t)
        {
          FillPrefix(rgba, this->Mask.GetVisibleUnion(), t);
          this->LabelBricks.SetMainOpacity(rgba);
          this->PrefixValues = t.Values;
        },
        true) == vtkMedVisLookupTexture::Failed)
    {
      vtkOpenGLClearErrorMacro();
    }
    this->Table.Domain[0] = classification.FunctionRange[0];
    this->Table.Domain[1] = classification.FunctionRange[1];
  }
  self->LastFunctionRange[0] = this->Table.Domain[0];
  self->LastFunctionRange[1] = this->Table.Domain[1];
  // The 2D transfer function's RGBA image, re-uploaded when the image changes.
  vtkImageData* image = input.Table2D;
  if (input.TwoD && input.Components == 1 && // (several: UpdateComponentTables)
    !Counted(this->Table2D.Update(window, { { image }, 0, {} },
               [&](Texels& t)
               {
                 int tdims[3];
                 image->GetDimensions(tdims);
                 t = { tdims[0], tdims[1], 4, {},
                   static_cast<const float*>(
                     image->GetPointData()->GetScalars()->GetVoidPointer(0)) };
               }),
      "Uploading the 2D transfer function (TF_2D) failed.", self->TransferFunctionUploadCount,
      problem))
  {
    return false;
  }
  // The gradient-opacity table, rebuilt when the function changes. (Only asked for when it
  // applies: GetGradientOpacity creates a default function on a property that has none.)
  if (!input.GradientOpacity)
  {
    return true;
  }
  vtkPiecewiseFunction* go = input.Property->GetGradientOpacity(0);
  return Counted(this->GradientOpacity.Update(window, { { go }, 0, {} },
                   [&](Texels& t) { FillGradientTable(go, t, this->GradientOpacity.Domain[1]); }),
    "Uploading the gradient-opacity table failed.", self->TransferFunctionUploadCount, problem);
}

//------------------------------------------------------------------------------
double vtkMedVisRaycastMapper::vtkInternals::SampleDistance(vtkMedVisRaycastMapper* self,
  vtkVolume* volume, const vtkMedVisRenderRequest::Input& input, double minSpacing)
{
  // As vtkOpenGLGPUVolumeRayCastMapper does for a still render: AutoAdjust steps one smallest
  // voxel spacing; Lock snaps to vtkVolumeMapper's spacing-adjusted distance (half the mean
  // spacing, shortened for small volumes) unless SampleDistance already equals it.
  double step = self->AutoAdjustSampleDistances ? minSpacing : self->SampleDistance;
  if (!self->AutoAdjustSampleDistances && self->LockSampleDistanceToInputSpacing)
  {
    double spacing[3];
    input.Image->GetSpacing(spacing);
    int extent[6];
    std::copy(input.Extent, input.Extent + 6, extent);
    const double adjusted = self->SpacingAdjustedSampleDistance(spacing, extent);
    const double ratio = step / adjusted;
    if (ratio < 0.999 || ratio > 1.001)
    {
      step = adjusted;
    }
  }
  // Level of detail. With AutoAdjust, interactive frames get a work reduction from the frame
  // timer, shared between the step and the image sample distance (vtkMedVisFrameTimer::Share);
  // still frames use neither. Without it, every frame uses the set ImageSampleDistance (VTK's).
  vtkMedVisFrameTimer::Levels lod;
  lod.ImageDistance = self->ImageSampleDistance;
  if (self->AutoAdjustSampleDistances)
  {
    const double maxStep = self->MaximumInteractiveSampleDistanceFactor;
    const double maxImage = std::max(1.0, static_cast<double>(self->MaximumImageSampleDistance));
    const double reduction = this->Timer.UpdateFactor(
      volume->GetAllocatedRenderTime(), self->LastDrawTime, maxStep * maxImage * maxImage);
    lod = this->Timer.IsInteractive()
      ? vtkMedVisFrameTimer::Share(
          reduction, maxStep, self->MinimumImageSampleDistance, self->MaximumImageSampleDistance)
      : vtkMedVisFrameTimer::Levels();
  }
  self->LastSampleDistanceFactor = lod.StepFactor;
  self->LastImageSampleDistance = lod.ImageDistance;
  step *= self->LastSampleDistanceFactor;
  self->ActualSampleDistance = step;
  return step;
}

//------------------------------------------------------------------------------
// Multi-component data: one colour+opacity row per component (one for dependent components),
// rebuilt when a function changes, never for a window; the windows the frame uses are kept for
// GetWindow(component).
bool vtkMedVisRaycastMapper::vtkInternals::UpdateComponentTables(vtkMedVisRaycastMapper* self,
  vtkOpenGLRenderWindow* window, const medvis::Components& c, bool wantPrefix, std::string& problem)
{
  vtkMedVisLookupTexture::Key key;
  key.Variant = c.Rows;
  for (int r = 0; r < c.Rows; ++r)
  {
    key.Sources.push_back(c.Tables[r].ColorFunction);
    key.Sources.push_back(c.Tables[r].OpacityFunction);
    key.Variant = 8 * key.Variant + c.Tables[r].ColorChannels;
  }
  for (int i = 1; i < c.Count; ++i)
  {
    std::copy(c.Window[i], c.Window[i] + 2, self->LastComponentWindow[i]);
  }
  // 2D transfer functions: the components' tables stacked in one texture
  // (vtkMedVisTransferFunction2D.h), re-uploaded when a table changes, never for a window.
  if (c.TwoD &&
    !Counted(this->Table2D.Update(window,
               { std::vector<vtkObject*>(c.Tables2D.Images, c.Tables2D.Images + c.Tables2D.Count),
                 c.Tables2D.Count, {} },
               [&](Texels& t)
               {
                 t = { c.Tables2D.Width, c.Tables2D.Height, 4, {}, nullptr };
                 medvis::StackTransferFunction2D(c.Tables2D, t.Values);
               }),
      "Uploading the components' 2D transfer functions (TF_2D) failed.",
      self->TransferFunctionUploadCount, problem))
  {
    return false;
  }
  // Gradient opacity: one row of GradientOpacitySize entries per component over [0, its last
  // node] (a row of ones where a component has none), rebuilt when a function changes.
  vtkMedVisLookupTexture::Key goKey;
  goKey.Variant = c.Count;
  for (int i = 0; i < c.Count; ++i)
  {
    goKey.Sources.push_back(c.GradientOpacity[i]);
  }
  if (c.AnyGradientOpacity &&
    !Counted(this->ComponentGradientOpacity.Update(window, goKey,
               [&](Texels& t)
               {
                 t.Width = GradientOpacitySize;
                 t.Height = c.Count;
                 t.Components = 1;
                 t.Values.assign(static_cast<size_t>(GradientOpacitySize) * c.Count, 1.f);
                 for (int i = 0; i < c.Count; ++i)
                 {
                   this->ComponentGradientRange[i] = 1.0;
                   if (c.GradientOpacity[i])
                   {
                     Texels row;
                     FillGradientTable(c.GradientOpacity[i], row, this->ComponentGradientRange[i]);
                     std::copy(row.Values.begin(), row.Values.end(),
                       t.Values.begin() + static_cast<size_t>(GradientOpacitySize) * i);
                   }
                 }
               }),
      "Uploading the component gradient-opacity tables failed.", self->TransferFunctionUploadCount,
      problem))
  {
    return false;
  }
  std::vector<float> rgba; // the rows as uploaded, for their visibility prefixes
  const vtkMedVisLookupTexture::Result tables = this->ComponentTables.Update(
    window, key,
    [&](Texels& t)
    {
      t.Width = TableSize;
      t.Height = c.Rows;
      t.Components = 4;
      t.Values.resize(static_cast<size_t>(TableSize) * 4 * c.Rows);
      for (int r = 0; r < c.Rows; ++r)
      {
        medvis::SampleFunctions(
          c.Tables[r], TableSize, &t.Values[static_cast<size_t>(TableSize) * 4 * r]);
      }
      rgba = t.Values;
    },
    wantPrefix && !this->ComponentPrefix.IsValid());
  if (!Counted(tables, "Uploading the component lookup tables failed.",
        self->TransferFunctionUploadCount, problem))
  {
    return false;
  }
  // One visibility prefix row per table row (FillPrefix's, per row): with the tables only. Row 0
  // also counts the entries where a label row is visible (a label map's rows mix into row 0:
  // vtkMedVisMask.h), as FillPrefix does for one component: exact for the proxy, coarser.
  const std::vector<float>& labels = this->Mask.GetVisibleUnion();
  if (tables == vtkMedVisLookupTexture::Uploaded)
  {
    this->ComponentPrefix.Invalidate();
    if (wantPrefix &&
      this->ComponentPrefix.Update(
        window, {},
        [&](Texels& t)
        {
          t.Width = TableSize;
          t.Height = c.Rows;
          t.Components = 1;
          t.Values.resize(static_cast<size_t>(TableSize) * c.Rows);
          for (int r = 0; r < c.Rows; ++r)
          {
            float count = 0.f;
            for (int k = 0; k < TableSize; ++k)
            {
              const size_t e = static_cast<size_t>(TableSize) * r + k;
              count +=
                rgba[4 * e + 3] > 0.f || (r == 0 && !labels.empty() && labels[k] > 0.f) ? 1.f : 0.f;
              t.Values[e] = count;
            }
          }
          this->ComponentPrefixValues = t.Values;
        },
        true) == vtkMedVisLookupTexture::Failed)
    {
      vtkOpenGLClearErrorMacro();
    }
  }
  return true;
}

//------------------------------------------------------------------------------
vtkMedVisRaycastUniforms::Textures vtkMedVisRaycastMapper::vtkInternals::Textures(
  const vtkMedVisRenderRequest& request) const
{
  vtkMedVisRaycastUniforms::Textures textures;
  textures.Volume = this->Volume.GetTexture();
  textures.Encoding = this->VolumeEncoding();
  textures.Atlas = this->Atlas.GetAtlas();
  textures.PageTable = this->Atlas.GetPageTable();
  textures.Table = this->Table.GetTexture();
  this->FlatEndsT(request.Classification.HasOverrides, textures.TableFlat);
  textures.TableDomain[0] = this->Table.Domain[0];
  textures.TableDomain[1] = this->Table.Domain[1];
  textures.SceneDepth = this->SceneDepth.GetTexture();
  textures.Planes = this->Planes.GetTexture();
  textures.GradientOpacity = this->GradientOpacity.GetTexture();
  textures.GradientRange = this->GradientOpacity.Domain[1];
  textures.Table2D = this->Table2D.GetTexture();
  textures.Prefix =
    request.In.Components > 1 ? this->ComponentPrefix.GetTexture() : this->Prefix.GetTexture();
  textures.Proxy = this->Proxy.GetTexture();
  textures.Mask = this->Mask.GetTexture();
  textures.LabelTable = this->Mask.GetLabelTable();
  textures.LabelOutside = this->Mask.GetLabelOutside();
  textures.LabelGradient = this->Mask.GetLabelGradient();
  textures.LabelGradientDomain = this->Mask.GetLabelGradientDomain();
  std::copy(this->Mask.GetOutsideOpacity(), this->Mask.GetOutsideOpacity() + 2,
    textures.LabelOutsideOpacity);
  textures.LabelBricks = this->LabelBricks.GetSets();
  textures.LabelPrefix = this->LabelBricks.GetPrefix();
  textures.ComponentTables = this->ComponentTables.GetTexture();
  textures.ComponentGradientOpacity = this->ComponentGradientOpacity.GetTexture();
  std::copy(this->ComponentGradientRange, this->ComponentGradientRange + 4,
    textures.ComponentGradientRange);
  if (request.Skipping)
  {
    textures.Bricks = this->Bricks.GetTexture(request.Res.BrickLevel);
    textures.BrickLevel = &this->Bricks.GetLevel(request.Res.BrickLevel);
  }
  return textures;
}

//------------------------------------------------------------------------------
// The t up to which (t[0]) and from which (t[1]) every value classifies as the table's first /
// last entry does: the flat ends, one entry inside them (texel interpolation reaches one entry
// on), or the window's ends where an override makes the values beyond it classify otherwise.
// MIP and MinIP stop there, and the proxy keeps the bricks that reach past them.
void vtkMedVisRaycastMapper::vtkInternals::FlatEndsT(bool overrides, double t[2]) const
{
  const double last = TableSize - 1;
  t[0] = overrides ? 0.0 : std::max(0.0, (this->FlatBelow - 1) / last);
  t[1] = overrides ? 1.0 : std::min(1.0, (this->FlatAbove + 1) / last);
}

//------------------------------------------------------------------------------
bool vtkMedVisRaycastMapper::vtkInternals::UpdateProxy(vtkMedVisRaycastMapper* self,
  const vtkMedVisRenderRequest::Input& input, const medvis::Classification& c, size_t level,
  bool& pays, std::string& problem)
{
  pays = false;
  vtkMedVisBrickProxy::Visibility v;
  const std::vector<float>& prefix =
    input.Components > 1 ? this->ComponentPrefixValues : this->PrefixValues;
  if (!ProxyServes(input) ||
    !vtkMedVisBrickProxy::RuleFor(input.BlendMode, input.Encoding.IsFloat(), v.Rule) ||
    (v.Rule == vtkMedVisBrickProxy::Opacity && prefix.empty()))
  {
    return true; // a mode the proxy does not serve (or no prefix: no skipping either)
  }
  // With overlays: the bricks where one of them may show anything are visible too; where one
  // may show anything beyond input 0's bricks, rays must reach there: no proxy.
  std::vector<unsigned char>& also = this->OverlayVisibleBricks;
  if (input.Overlays.Enabled())
  {
    bool beyond = true;
    if (!this->OverlayTextures.VisibleBricks(input.Overlays, v.Rule, also, beyond) || beyond)
    {
      return true;
    }
    v.AlsoVisible = &also;
  }
  v.Level = &this->Bricks.GetLevel(level);
  v.LevelBuild = self->BrickGridBuildCount;
  std::copy(input.Dims, input.Dims + 3, v.VolumeDims);
  // The brick codes are the volume texture's: value = code * (Scale / full scale) + Offset.
  const medvis::TextureEncoding& enc = this->VolumeEncoding();
  v.CodeScale = enc.IsFloat() ? enc.Scale : 1.0;
  v.CodeOffset = enc.Offset;
  v.Window[0] = c.Window[0];
  v.Window[1] = c.Window[1];
  v.Prefix = &this->PrefixValues;
  v.PrefixVersion = self->TransferFunctionUploadCount;
  v.BelowOpacity = c.HasOverrides ? c.Below[3] * c.BelowMask[3] : 0.0;
  v.AboveOpacity = c.HasOverrides ? c.Above[3] * c.AboveMask[3] : 0.0;
  double flat[2];
  this->FlatEndsT(c.HasOverrides, flat);
  v.FlatBelow = flat[0];
  v.FlatAbove = flat[1];
  if (input.Components > 1)
  {
    // Per component (medvis_raycast_components.glsl's blendSkipsBrick): independent, every
    // component of weight > 0 under its own row; dependent, the opacity component under row 0.
    const medvis::Components& comp = input.Comp;
    v.Prefix = &this->ComponentPrefixValues;
    v.PrefixSize = TableSize;
    for (int k = comp.Independent ? 0 : comp.Count - 1; k < comp.Count; ++k)
    {
      if (comp.Independent && !(comp.Weight[k] > 0.0))
      {
        continue;
      }
      const int row = comp.Independent ? k : 0;
      const medvis::Classification& t = comp.Tables[row];
      vtkMedVisBrickProxy::Visibility::Part part;
      part.Component = k;
      part.Window[0] = comp.Window[k][0];
      part.Window[1] = comp.Window[k][1];
      part.PrefixOffset = static_cast<size_t>(TableSize) * row;
      part.BelowOpacity = comp.AnyOverrides ? comp.Tables[0].Below[3] * t.BelowMask[3] : 0.0;
      part.AboveOpacity = comp.AnyOverrides ? comp.Tables[0].Above[3] * t.AboveMask[3] : 0.0;
      v.Parts.push_back(part);
    }
  }
  if (!this->Proxy.Update(v, problem))
  {
    return false;
  }
  pays = this->Proxy.Pays();
  return true;
}

//------------------------------------------------------------------------------
// Which bricks of the atlas must be resident (Private/vtkMedVisBrickResidency.h: the proxy's
// Opacity rule for one component, over each brick's value range in data units), then the
// atlas uploads the missing ones.
bool vtkMedVisRaycastMapper::vtkInternals::UpdateResidency(vtkMedVisRaycastMapper* self,
  vtkOpenGLRenderWindow* window, vtkRenderer* renderer, vtkVolume* volume,
  const vtkMedVisRenderRequest::Input& input, const medvis::Classification& c, bool prefixReady,
  std::string& problem)
{
  int rule = -1;
  const bool culls = input.Components == 1 && !input.Mask.Enabled && !input.TwoD && prefixReady &&
    this->Prefix.IsValid() && !this->PrefixValues.empty() &&
    vtkMedVisBrickProxy::RuleFor(input.BlendMode, input.Encoding.IsFloat(), rule) &&
    rule == vtkMedVisBrickProxy::Opacity;
  vtkMedVisBrickProxy::Visibility v;
  v.Rule = vtkMedVisBrickProxy::Opacity;
  v.Window[0] = c.Window[0];
  v.Window[1] = c.Window[1];
  v.Prefix = &this->PrefixValues;
  v.BelowOpacity = c.HasOverrides ? c.Below[3] * c.BelowMask[3] : 0.0;
  v.AboveOpacity = c.HasOverrides ? c.Above[3] * c.AboveMask[3] : 0.0;
  // Gradients read across brick faces: the visible bricks' neighbours, and the whole texture
  // (vtkMedVisBrickAtlas.h, Residency).
  const bool gradients = input.Shade || input.GradientOpacity;
  std::vector<unsigned char> wanted;
  medvis::WantedBricks(this->Atlas, culls ? &v : nullptr, gradients, wanted);
  // Over the budget, the level each wanted brick is drawn at: the nearest finest.
  std::vector<signed char> levels;
  const medvis::VolumeFrames frames = medvis::ComputeVolumeFrames(input.Image, volume->GetMatrix());
  vtkCamera* camera = renderer->GetActiveCamera();
  vtkMatrix4x4* worldToClip =
    camera->GetCompositeProjectionTransformMatrix(renderer->GetTiledAspectRatio(), -1.0, 1.0);
  if (medvis::AssignLevels(this->Atlas.GetLayout(), input.Dims, wanted, &frames.IndexToWorld[0][0],
        camera->GetPosition(), &worldToClip->Element[0][0], levels) < 0)
  {
    problem = "The bricks that can be seen exceed the atlas's slots even at the coarsest level.";
    return false;
  }
  const int result = this->Atlas.Update(
    window, wanted, levels, gradients, input.Property->GetInterpolationType(), problem);
  self->LastUploadedBrickCount = this->Atlas.GetLastUploadedBricks();
  return result != vtkMedVisBrickAtlas::Failed;
}

//------------------------------------------------------------------------------
// The ray grid: the window's viewport, or (RenderToImage, an image sample distance other than
// 1) the offscreen target's, floor(viewport / distance) pixels. On the target the geometry's
// viewport becomes (width, height, 0, 0) and the rectangle is scaled onto it, one texel wider on
// each side (the upscale's bilinear lookups at the rectangle's edge read them), so that every
// stage after this one (scene depth, proxy, uniforms, scissor) works on the grid unchanged.
bool vtkMedVisRaycastMapper::vtkInternals::PlaceRayGrid(
  vtkMedVisRaycastMapper* self, vtkMedVisRenderRequest::Geometry& geometry)
{
  if (!self->RenderToImage && self->LastImageSampleDistance == 1.0)
  {
    return false;
  }
  int* vp = geometry.Viewport;
  int* rect = geometry.Rect;
  int grid[2];
  vtkMedVisOffscreenTarget::GridSize(vp[0], vp[1], self->LastImageSampleDistance, grid);
  for (int axis = 0; axis < 2; ++axis)
  {
    const double scale = grid[axis] / static_cast<double>(vp[axis]);
    const int lo = std::max(0, static_cast<int>(std::floor(rect[axis] * scale)) - 1);
    const int hi =
      std::min(grid[axis], static_cast<int>(std::ceil((rect[axis] + rect[axis + 2]) * scale)) + 1);
    rect[axis] = lo;
    rect[axis + 2] = std::max(0, hi - lo);
    vp[axis] = grid[axis];
    vp[axis + 2] = 0;
  }
  return true;
}

//------------------------------------------------------------------------------
// After the ray pass into the offscreen target: read it back (RenderToImage) or upscale it into
// the window's viewport (bilinear, "over", the isosurfaces' depth too).
bool vtkMedVisRaycastMapper::vtkInternals::FinishOffscreen(vtkMedVisRaycastMapper* self,
  vtkOpenGLRenderWindow* window, const vtkMedVisRenderRequest& request, const int vp[4],
  const int rect[4], std::string& problem)
{
  if (self->RenderToImage)
  {
    return this->Target.ReadBack(
      this->ColorImage, this->DepthImage, self->DepthImageScalarType, problem);
  }
  const int viewport[4] = { vp[2], vp[3], vp[0], vp[1] };
  const int scissor[4] = { vp[2] + rect[0], vp[3] + rect[1], rect[2], rect[3] };
  return this->Target.Composite(window, viewport, scissor, request.Iso, problem);
}

//------------------------------------------------------------------------------
// The frame as named stages: request (checks), volume texture, brick pyramid, lookup tables,
// geometry and clip planes, level of detail, ray grid, scene depth, resolved request, shader
// variant, plane texture, bindings and uniforms, the draw under a GL-state guard and the frame
// timer (into the offscreen target when there is one), and the target's read-back or upscale.
void vtkMedVisRaycastMapper::Render(vtkRenderer* ren, vtkVolume* vol)
{
  this->LastRenderDrew = false;
  this->LastUploadedBrickCount = 0;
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
  std::string problem;
  if (this->RenderToImage)
  {
    in.ColorImage->Initialize(); // empty unless this frame draws
    in.DepthImage->Initialize();
  }
  vtkMedVisRenderRequest::Input input;
  if (!vtkMedVisRenderRequest::CheckInput(this, vol, input, problem))
  {
    return fail(problem);
  }
  // Objects of another window's context are of no use here: the guard frees them first.
  in.Guard.RegisterGraphicsResources(renWin);
  renWin->MakeCurrent();
  vtkOpenGLClearErrorMacro();
  if (!vtkMedVisRenderRequest::CheckLimits(
        input, this->MaximumTextureMemory, this->BrickSizeForTesting, problem))
  {
    in.Volume.ReleaseGraphicsResources(renWin); // what they hold is not what was asked for
    in.Atlas.ReleaseGraphicsResources(renWin);
    return fail(problem);
  }

  // Volume texture (uploaded when the scalars change, never for a window change), brick
  // pyramid, lookup tables (rebuilt when their functions change, not for a window).
  if (!in.UploadVolume(this, renWin, input, problem))
  {
    return fail(problem);
  }
  const bool bricksReady = input.WantSkipping && in.Bricks.IsReady();
  medvis::Classification classification;
  if (!medvis::SetUpClassification(input.Property, this, classification))
  {
    return fail("The volume property has no colour or scalar opacity function.");
  }
  // The mask's labels and label table (vtkMedVisMaskTexture); the visibility prefix is rebuilt
  // when what the label rows make visible changes.
  if (input.Mask.Enabled)
  {
    if (!in.Mask.Update(renWin, input.Mask, input.Property, classification, this->MaskUploadCount,
          this->TransferFunctionUploadCount, problem))
    {
      return fail(problem);
    }
  }
  else if (in.Mask.GetNumberOfGraphicsResources() > 0)
  {
    in.Mask.ReleaseGraphicsResources(renWin); // the mask was removed: its memory goes with it
    in.LabelBricks.ReleaseGraphicsResources(renWin);
  }
  if (in.Mask.GetUnionVersion() != in.PrefixUnionVersion)
  {
    in.Prefix.Invalidate();
    in.ComponentPrefix.Invalidate(); // (row 0 takes the label rows' union too)
    in.PrefixUnionVersion = in.Mask.GetUnionVersion();
  }
  if (!in.UpdateTables(this, renWin, input, classification, bricksReady, problem))
  {
    return fail(problem);
  }
  // Multi-component data: each component's functions and window, one table row each.
  if (input.Components > 1 &&
    (!medvis::SetUpComponents(
       input.Property, this, input.Scalars, input.BlendMode, input.Comp, problem) ||
      !in.UpdateComponentTables(this, renWin, input.Comp, bricksReady, problem)))
  {
    return fail(problem);
  }
  // Overlays (inputs 1..3): their textures and tables, uploaded when they change (never for a
  // window); the slots of absent overlays are freed.
  if (!in.OverlayTextures.Update(renWin, input.Overlays, input.WantSkipping,
        this->VolumeUploadCount, this->TransferFunctionUploadCount, problem))
  {
    return fail(problem);
  }
  // The atlas's resident bricks: those the table and the window may show (uploaded when missing).
  if (input.Atlas.Bricked &&
    !in.UpdateResidency(this, renWin, ren, vol, input, classification, bricksReady, problem))
  {
    return fail(problem);
  }

  // Geometry and clip planes (degenerate planes warned about once per cause).
  vtkMedVisRenderRequest::Geometry geometry;
  const bool inView = vtkMedVisRenderRequest::ComputeGeometry(this, ren, vol, input, geometry);
  if (geometry.Clip.Problem != in.LastClipProblem && !geometry.Clip.Problem.empty())
  {
    vtkWarningMacro("Clipping: " << geometry.Clip.Problem);
  }
  in.LastClipProblem = geometry.Clip.Problem;
  this->LastClippingPlaneCount = static_cast<int>(geometry.Clip.Planes.size());
  if (!inView)
  {
    in.LastReportedProblem.clear();
    return; // nothing of the volume is in view
  }

  // Sample distance (with the interactive level of detail) and the scene's depth.
  vtkMedVisRenderRequest::Resources resources;
  resources.Step = in.SampleDistance(this, vol, input, geometry.MinSpacing);
  // The ray grid (the window, or the offscreen target) and the window's viewport and rectangle.
  int windowViewport[4], windowRect[4];
  std::copy(geometry.Viewport, geometry.Viewport + 4, windowViewport);
  std::copy(geometry.Rect, geometry.Rect + 4, windowRect);
  const bool offscreen = in.PlaceRayGrid(this, geometry);
  resources.DepthOut = this->RenderToImage != 0;
  const int* vp = windowViewport;
  if (vtkMedVisSceneDepth::SceneHasOpaqueGeometry(ren))
  {
    resources.SceneDepth = in.SceneDepth.Copy(
      renWin, vp[2], vp[3], vp[0], vp[1], geometry.Viewport[0], geometry.Viewport[1], problem);
    if (!resources.SceneDepth && problem != in.LastReportedProblem)
    {
      vtkWarningMacro(<< problem); // the volume is drawn without occlusion
      in.LastReportedProblem = problem;
    }
  }
  resources.Bricks = bricksReady;
  resources.Prefix = input.Components > 1 ? in.ComponentPrefix.IsValid() : in.Prefix.IsValid();
  resources.BrickLevel = bricksReady
    ? in.Bricks.SelectLevel(geometry.MinSpacing / resources.Step,
        this->ProxyGeometry && ProxyServes(input) ? vtkMedVisBrickPyramid::SamplesPerBrickWithProxy
                                                  : vtkMedVisBrickPyramid::SamplesPerBrick)
    : 0;
  // With overlays (composite): their value ranges over this level's bricks, so that a brick is
  // leapt over only where no input shows anything (Private/vtkMedVisOverlayBricks.h), and the
  // proxy's bricks include those where an overlay may show anything.
  if (bricksReady && input.Overlays.Enabled())
  {
    std::string why;
    resources.Bricks = in.OverlayTextures.UpdateBricks(
      renWin, input.Overlays, in.Bricks.GetLevel(resources.BrickLevel), resources.BrickLevel, why);
    if (!resources.Bricks && !why.empty())
    {
      return fail(why);
    }
  }
  // With a mask, the label sets of this level's bricks and the labels' visibility prefixes
  // (one component, or a label map over several: vtkMedVisRenderRequest's MaskBricks).
  if (bricksReady && input.Mask.Enabled && resources.Prefix &&
    (input.Components == 1 || input.Mask.Labels))
  {
    const vtkIdType maskVersion = 2 * this->MaskUploadCount + (input.Mask.Labels ? 1 : 0);
    resources.LabelBricks = in.LabelBricks.Update(renWin, input.Mask, maskVersion,
      in.Bricks.GetLevel(resources.BrickLevel), in.Mask.GetLabelRows(), in.Mask.GetUnionVersion(),
      problem);
    if (!resources.LabelBricks)
    {
      return fail(problem);
    }
  }
  // The proxy's faces for this level, table and window (CPU, only when one of them changed), and
  // whether they leave few enough visible bricks to be worth their pass.
  // (The proxy discards the rays that cross no visible brick: not with ClampDepthToBackface.)
  const bool clampsDepth = this->RenderToImage && this->ClampDepthToBackface;
  if (this->ProxyGeometry && resources.Bricks && !clampsDepth &&
    !in.UpdateProxy(this, input, classification, resources.BrickLevel, resources.Proxy, problem))
  {
    return fail(problem);
  }
  if (resources.Proxy)
  {
    in.Proxy.GetFacesBox(resources.ProxyBoxMin, resources.ProxyBoxMax);
  }
  std::fill(std::begin(this->LastWorkCounts), std::end(this->LastWorkCounts), vtkIdType(-1));
  if (this->WorkCounting)
  {
    resources.WorkCounters = vtkMedVisWorkCounters::IsSupported(renWin);
    if (!resources.WorkCounters && !in.WarnedNoWorkCounting)
    {
      vtkWarningMacro("WorkCounting needs GL_ARB_shader_storage_buffer_object, which this "
                      "context lacks: frames are drawn uncounted.");
      in.WarnedNoWorkCounting = true;
    }
  }

  // Every feature flag of the frame, decided once.
  const vtkMedVisRenderRequest request = vtkMedVisRenderRequest::Resolve(
    this, ren, std::move(input), classification, std::move(geometry), resources);

  // Proxy pass: where each ray meets the visible bricks (before the ray pass binds its program).
  this->LastProxyFaceCount = 0;
  this->LastProxyVisibleBricks = 0;
  if (request.Proxy)
  {
    if (!in.Proxy.Draw(renWin, request.Geo.TextureToNdc, request.Geo.NdcToTexture,
          request.Geo.Viewport[0], request.Geo.Viewport[1], problem))
    {
      return fail(problem);
    }
    this->LastProxyFaceCount = in.Proxy.GetFaceCount();
    this->LastProxyVisibleBricks = in.Proxy.GetVisibleBrickCount();
  }

  // Shader variant: only the features this frame uses are compiled in.
  bool built = false;
  vtkMedVisRaycastProgram* quad = in.Programs.Use(renWin, request.Variant().Defines(), built);
  this->ShaderBuildCount += built ? 1 : 0;
  if (!quad)
  {
    return fail("The raycasting shader failed to compile or link (see the shader log above).");
  }
  vtkShaderProgram* program = quad->GetProgram();
  if (!program)
  {
    return fail("The raycasting shader program is not available.");
  }
  // The clip-plane texture: re-uploaded only when the texture-space planes change.
  const std::vector<glm::dvec4>& planes = request.Geo.Clip.Planes;
  if (request.Clipping &&
    !Counted(in.Planes.Update(renWin, PlaneKey(planes),
               [&](Texels& t)
               {
                 t.Components = 4;
                 medvis::PackClipPlanes(planes, PlaneRow, t.Width, t.Height, t.Values);
               }),
      "Uploading the clip-plane texture failed.", this->ClippingPlaneUploadCount, problem))
  {
    return fail(problem);
  }

  // Bindings and uniforms, all read from the one request.
  const vtkMedVisRaycastUniforms::Textures textures = in.Textures(request);
  if (request.Skipping)
  {
    this->LastBrickSize = textures.BrickLevel->BrickSize;
  }
  vtkMedVisRaycastUniforms::Bind(in.Registry, program, request, textures);
  vtkMedVisRaycastUniforms::Set(program, request, textures, this);
  if (request.In.Overlays.Enabled())
  {
    in.OverlayTextures.Bind(in.Registry, program, request.In.Overlays, request.Leap);
    in.OverlayTextures.SetUniforms(program, request.In.Overlays,
      std::max(1e-12, request.In.Property->GetScalarOpacityUnitDistance(0)));
  }

  // Draw: the GL state of the pass restored when the guard goes, GPU time measured; into the
  // offscreen target when there is one (bound until `binding` goes, after the guard).
  {
    if (offscreen &&
      !in.Target.Begin(renWin, request.Geo.Viewport[0], request.Geo.Viewport[1], problem))
    {
      return fail(problem);
    }
    const TargetBinding binding{ offscreen ? &in.Target : nullptr, renWin };
    const int* rect = request.Geo.Rect;
    const int scissor[4] = { request.Geo.Viewport[2] + rect[0], request.Geo.Viewport[3] + rect[1],
      rect[2], rect[3] };
    const vtkMedVisGLStateGuard state(
      renWin->GetState(), request.Iso || request.DepthOut || request.ExtremeDepth, scissor);
    if (request.CountWork && !in.Work.Begin(WORK_COUNTER_COUNT, problem))
    {
      return fail(problem);
    }
    in.Timer.Begin(this->LastDrawTime);
    quad->Render();
    in.Timer.End();
    if (request.CountWork && !in.Work.End(this->LastWorkCounts, problem))
    {
      return fail(problem);
    }
  }
  in.Registry.UnbindAll();
  if (offscreen && !in.FinishOffscreen(this, renWin, request, windowViewport, windowRect, problem))
  {
    return fail(problem);
  }
  vtkOpenGLCheckErrorMacro("failed after raycasting the volume");
  in.LastReportedProblem.clear();
  this->LastRenderDrew = true;
}

//------------------------------------------------------------------------------
namespace
{
bool OverlayIndexOK(vtkMedVisRaycastMapper* self, int input, const char* call)
{
  if (input >= 1 && input <= medvis::MaxOverlays)
  {
    return true;
  }
  vtkErrorWithObjectMacro(self, << call << "(" << input << ", ...): overlays are inputs 1 to "
                                << medvis::MaxOverlays << " (input 0 is SetInputData's).");
  return false;
}
}

void vtkMedVisRaycastMapper::SetOverlayInputData(int input, vtkImageData* image)
{
  if (!OverlayIndexOK(this, input, "SetOverlayInputData"))
  {
    return;
  }
  vtkInternals::OverlaySlot& slot = this->Internals->Overlays[input - 1];
  slot.Data = image;
  slot.Producer = nullptr;
  this->Modified();
}

void vtkMedVisRaycastMapper::SetOverlayInputConnection(int input, vtkAlgorithmOutput* output)
{
  if (!OverlayIndexOK(this, input, "SetOverlayInputConnection"))
  {
    return;
  }
  vtkInternals::OverlaySlot& slot = this->Internals->Overlays[input - 1];
  slot.Data = nullptr;
  slot.Producer = output ? output->GetProducer() : nullptr;
  slot.Port = output ? output->GetIndex() : 0;
  this->Modified();
}

vtkImageData* vtkMedVisRaycastMapper::GetOverlayInput(int input)
{
  if (input < 1 || input > medvis::MaxOverlays)
  {
    return nullptr;
  }
  vtkInternals::OverlaySlot& slot = this->Internals->Overlays[input - 1];
  if (slot.Producer)
  {
    slot.Producer->Update(slot.Port);
    return vtkImageData::SafeDownCast(slot.Producer->GetOutputDataObject(slot.Port));
  }
  return slot.Data;
}

void vtkMedVisRaycastMapper::SetOverlayProperty(int input, vtkVolumeProperty* property)
{
  if (OverlayIndexOK(this, input, "SetOverlayProperty"))
  {
    this->Internals->Overlays[input - 1].Property = property;
    this->Modified();
  }
}

vtkVolumeProperty* vtkMedVisRaycastMapper::GetOverlayProperty(int input)
{
  return input >= 1 && input <= medvis::MaxOverlays ? this->Internals->Overlays[input - 1].Property
                                                    : nullptr;
}

void vtkMedVisRaycastMapper::SetOverlayMatrix(int input, vtkMatrix4x4* registration)
{
  if (OverlayIndexOK(this, input, "SetOverlayMatrix"))
  {
    this->Internals->Overlays[input - 1].Matrix = registration;
    this->Modified();
  }
}

vtkMatrix4x4* vtkMedVisRaycastMapper::GetOverlayMatrix(int input)
{
  return input >= 1 && input <= medvis::MaxOverlays ? this->Internals->Overlays[input - 1].Matrix
                                                    : nullptr;
}

void vtkMedVisRaycastMapper::SetOverlayWindow(int input, double lo, double hi)
{
  if (!OverlayIndexOK(this, input, "SetOverlayWindow"))
  {
    return;
  }
  vtkInternals::OverlaySlot& slot = this->Internals->Overlays[input - 1];
  if (!std::isfinite(lo) || !std::isfinite(hi) || !(lo < hi))
  {
    vtkErrorMacro("SetOverlayWindow(" << input << ", " << lo << ", " << hi
                                      << "): the window needs finite bounds with lo < hi; "
                                         "keeping the previous one.");
    return;
  }
  if (slot.WindowIsSet && slot.Window[0] == lo && slot.Window[1] == hi)
  {
    return;
  }
  slot.Window[0] = lo;
  slot.Window[1] = hi;
  slot.WindowIsSet = true;
  this->Modified();
}

void vtkMedVisRaycastMapper::ResetOverlayWindow(int input)
{
  if (OverlayIndexOK(this, input, "ResetOverlayWindow"))
  {
    this->Internals->Overlays[input - 1].WindowIsSet = false;
    this->Modified();
  }
}

bool vtkMedVisRaycastMapper::GetOverlayWindowIsSet(int input)
{
  return input >= 1 && input <= medvis::MaxOverlays &&
    this->Internals->Overlays[input - 1].WindowIsSet;
}

bool vtkMedVisRaycastMapper::GetOverlayWindow(int input, double window[2])
{
  if (input < 1 || input > medvis::MaxOverlays)
  {
    return false;
  }
  const vtkInternals::OverlaySlot& slot = this->Internals->Overlays[input - 1];
  if (slot.WindowIsSet)
  {
    window[0] = slot.Window[0];
    window[1] = slot.Window[1];
    return true;
  }
  medvis::Classification c;
  if (!slot.Property || !medvis::SetUpClassification(slot.Property, nullptr, c))
  {
    return false;
  }
  window[0] = c.Window[0]; // the functions' range
  window[1] = c.Window[1];
  return true;
}

void vtkMedVisRaycastMapper::RemoveOverlay(int input)
{
  if (OverlayIndexOK(this, input, "RemoveOverlay"))
  {
    this->Internals->Overlays[input - 1] = vtkInternals::OverlaySlot();
    this->Modified();
  }
}

int vtkMedVisRaycastMapper::GetNumberOfOverlays()
{
  int count = 0;
  for (const vtkInternals::OverlaySlot& slot : this->Internals->Overlays)
  {
    count += slot.Data || slot.Producer ? 1 : 0;
  }
  return count;
}

//------------------------------------------------------------------------------
double* vtkMedVisRaycastMapper::GetBounds()
{
  double* bounds = this->Superclass::GetBounds();
  if (this->GetNumberOfOverlays() == 0)
  {
    return bounds;
  }
  // Input 0's data bounds grown by each overlay's box corners, registered into input 0's data
  // frame (the vtkVolume's matrix then applies to all, as vtkVolume::GetBounds does).
  vtkBoundingBox box;
  if (vtkMath::AreBoundsInitialized(bounds))
  {
    box.SetBounds(bounds);
  }
  for (int input = 1; input <= medvis::MaxOverlays; ++input)
  {
    vtkImageData* image = this->GetOverlayInput(input);
    if (!image)
    {
      continue;
    }
    const medvis::VolumeFrames frames =
      medvis::ComputeVolumeFrames(image, this->GetOverlayMatrix(input));
    for (int corner = 0; corner < 8; ++corner)
    {
      const glm::dvec3& lo = frames.TextureBoxMin;
      const glm::dvec3& hi = frames.TextureBoxMax;
      const glm::dvec4 q(
        corner & 1 ? hi.x : lo.x, corner & 2 ? hi.y : lo.y, corner & 4 ? hi.z : lo.z, 1.0);
      const glm::dvec4 p = frames.TextureToWorld * q;
      box.AddPoint(p.x, p.y, p.z);
    }
  }
  if (box.IsValid())
  {
    box.GetBounds(this->Internals->UnionBounds);
    return this->Internals->UnionBounds;
  }
  return bounds;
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
  os << indent << "GlobalSampleLattice: " << this->GlobalSampleLattice << "\n";
  os << indent << "ExtremeInDepth: " << this->ExtremeInDepth << "\n";
  os << indent
     << "MaximumInteractiveSampleDistanceFactor: " << this->MaximumInteractiveSampleDistanceFactor
     << "\n";
  os << indent << "LastSampleDistanceFactor: " << this->LastSampleDistanceFactor << "\n";
  os << indent << "ImageSampleDistance: " << this->ImageSampleDistance << "\n";
  os << indent << "MinimumImageSampleDistance: " << this->MinimumImageSampleDistance << "\n";
  os << indent << "MaximumImageSampleDistance: " << this->MaximumImageSampleDistance << "\n";
  os << indent << "LastImageSampleDistance: " << this->LastImageSampleDistance << "\n";
  os << indent << "RenderToImage: " << this->RenderToImage << "\n";
  os << indent << "DepthImageScalarType: " << this->DepthImageScalarType << "\n";
  os << indent << "ClampDepthToBackface: " << this->ClampDepthToBackface << "\n";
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
  os << indent << "BrickSizeForTesting: " << this->BrickSizeForTesting << "\n";
  os << indent << "LastUploadedBrickCount: " << this->LastUploadedBrickCount << "\n";
  os << indent << "VolumeUploadCount: " << this->VolumeUploadCount << "\n";
  os << indent << "TransferFunctionUploadCount: " << this->TransferFunctionUploadCount << "\n";
  os << indent << "ShaderBuildCount: " << this->ShaderBuildCount << "\n";
  os << indent
     << "ClippingMode: " << (this->ClippingMode == CLIPPING_MODE_CUT_AWAY ? "cut-away" : "keep")
     << "\n";
  os << indent << "ClippingPlaneUploadCount: " << this->ClippingPlaneUploadCount << "\n";
  os << indent << "LastClippingPlaneCount: " << this->LastClippingPlaneCount << "\n";
  os << indent << "MaskInput: " << this->MaskInput << "\n";
  os << indent << "MaskType: " << (this->MaskType == BinaryMaskType ? "binary" : "label map")
     << "\n";
  os << indent << "MaskBlendFactor: " << this->MaskBlendFactor << "\n";
  os << indent << "SmoothLabelBoundaries: " << this->SmoothLabelBoundaries << "\n";
  os << indent << "MaskUploadCount: " << this->MaskUploadCount << "\n";
  os << indent << "Overlays: " << this->GetNumberOfOverlays() << "\n";
  os << indent << "GPUMemoryBytes: " << this->GetGPUMemoryBytes() << "\n";
}

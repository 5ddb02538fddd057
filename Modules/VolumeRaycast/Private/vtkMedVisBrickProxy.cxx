#include "Private/vtkMedVisBrickProxy.h"

#include "Private/vtkMedVisShaderSource.h"

#include "Private/vtkMedVisOpenGL.h"
#include "vtkOpenGLBufferObject.h"
#include "vtkOpenGLError.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkOpenGLVertexArrayObject.h"
#include "vtkShader.h"
#include "vtkShaderProgram.h"
#include "vtkVolumeMapper.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace
{
// The (min, max) codes of brick `i` of `grid`, as doubles.
void BrickCodes(const medvis::BrickGrid& grid, size_t i, double& lo, double& hi)
{
  switch (grid.CodeType)
  {
    case VTK_UNSIGNED_CHAR:
      lo = grid.Codes[2 * i];
      hi = grid.Codes[2 * i + 1];
      break;
    case VTK_UNSIGNED_SHORT:
    {
      std::uint16_t c[2];
      std::memcpy(c, grid.Codes.data() + 4 * i, sizeof(c));
      lo = c[0];
      hi = c[1];
      break;
    }
    default: // VTK_FLOAT
    {
      float c[2];
      std::memcpy(c, grid.Codes.data() + 8 * i, sizeof(c));
      lo = c[0];
      hi = c[1];
      break;
    }
  }
}
}

//------------------------------------------------------------------------------
bool vtkMedVisBrickProxy::RuleFor(int blendMode, bool mayHoldNaN, int& rule)
{
  switch (blendMode)
  {
    case vtkVolumeMapper::COMPOSITE_BLEND:
    case vtkVolumeMapper::ADDITIVE_BLEND:
      rule = Opacity;
      return true;
    case vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND:
      rule = ReachesAbove;
      return !mayHoldNaN;
    case vtkVolumeMapper::MINIMUM_INTENSITY_BLEND:
      rule = ReachesBelow;
      return !mayHoldNaN;
    default:
      return false;
  }
}

//------------------------------------------------------------------------------
bool vtkMedVisBrickProxy::Pays() const
{
  return this->Built && this->VisibleBricks <= MaxVisibleFraction * this->Bricks;
}

//------------------------------------------------------------------------------
bool vtkMedVisBrickProxy::BrickMayBeVisible(const Visibility& v, double lo, double hi)
{
  if (!(lo <= hi)) // all NaN: empty, as in the shader
  {
    return false;
  }
  const double width = v.Window[1] - v.Window[0];
  const double t0 = (lo * v.CodeScale + v.CodeOffset - v.Window[0]) / width;
  const double t1 = (hi * v.CodeScale + v.CodeOffset - v.Window[0]) / width;
  // MIP and MinIP: a margin of 1e-5 for the shader's float rounding of t.
  if (v.Rule == ReachesAbove)
  {
    return t1 >= v.FlatBelow - 1e-5;
  }
  if (v.Rule == ReachesBelow)
  {
    return t0 <= v.FlatAbove + 1e-5;
  }
  // The shader rounds t in float: a margin of 1e-6 on the window's ends, one more table entry
  // than the shader's own on each side.
  if ((t0 < 1e-6 && v.BelowOpacity > 0.0) || (t1 > 1.0 - 1e-6 && v.AboveOpacity > 0.0))
  {
    return true;
  }
  const float* prefix = v.Prefix->data() + v.PrefixOffset;
  const int last = (v.PrefixSize > 0 ? v.PrefixSize : static_cast<int>(v.Prefix->size())) - 1;
  const double x0 = std::min(std::max(t0, 0.0), 1.0) * last;
  const double x1 = std::min(std::max(t1, 0.0), 1.0) * last;
  const int i0 = std::min(std::max(static_cast<int>(std::floor(x0)) - 2, 0), last);
  const int i1 = std::min(std::max(static_cast<int>(std::ceil(x1)) + 2, 0), last);
  const float before = i0 > 0 ? prefix[i0 - 1] : 0.f;
  return prefix[i1] - before > 0.f;
}

//------------------------------------------------------------------------------
bool vtkMedVisBrickProxy::SameAs(const Visibility& v) const
{
  const Visibility& o = this->Last;
  return this->Built && o.Rule == v.Rule && o.Level == v.Level && o.LevelBuild == v.LevelBuild &&
    std::equal(o.VolumeDims, o.VolumeDims + 3, v.VolumeDims) && o.CodeScale == v.CodeScale &&
    o.CodeOffset == v.CodeOffset && o.Window[0] == v.Window[0] && o.Window[1] == v.Window[1] &&
    o.PrefixVersion == v.PrefixVersion && o.BelowOpacity == v.BelowOpacity &&
    o.AboveOpacity == v.AboveOpacity && o.FlatBelow == v.FlatBelow && o.FlatAbove == v.FlatAbove &&
    o.PrefixOffset == v.PrefixOffset && o.PrefixSize == v.PrefixSize &&
    std::equal(o.Parts.begin(), o.Parts.end(), v.Parts.begin(), v.Parts.end(),
      [](const Visibility::Part& a, const Visibility::Part& b)
      {
        return a.Component == b.Component && a.Window[0] == b.Window[0] &&
          a.Window[1] == b.Window[1] && a.PrefixOffset == b.PrefixOffset &&
          a.BelowOpacity == b.BelowOpacity && a.AboveOpacity == b.AboveOpacity;
      }) &&
    this->LastHadAlso == (v.AlsoVisible != nullptr) &&
    (!v.AlsoVisible || *v.AlsoVisible == this->LastAlsoVisible);
}

//------------------------------------------------------------------------------
void vtkMedVisBrickProxy::GetFacesBox(double lo[3], double hi[3]) const
{
  std::copy(this->FacesMin, this->FacesMin + 3, lo);
  std::copy(this->FacesMax, this->FacesMax + 3, hi);
}

//------------------------------------------------------------------------------
void vtkMedVisBrickProxy::BuildFaces(const Visibility& v, std::vector<float>& vertices)
{
  const medvis::BrickGrid& grid = *v.Level;
  const int* n = grid.Dims;
  const int size = grid.BrickSize;
  // Each brick's index box, clamped to the data box [0, dim - 1]; an empty one shows nothing
  // (its samples lie on a face of its neighbour, whose range covers them). Where a brick ends
  // on the data box, its face is pushed half a voxel outwards: a ray grazing the box's face
  // samples the data on it, and the rasteriser (which leaves out pixel centres on a triangle's
  // right or top edge, and snaps corners to a sub-pixel grid) must not miss it. Between bricks
  // no such margin is needed: a ray the rasteriser misses there passes within a sub-pixel of
  // the face, inside the neighbouring invisible brick's one-voxel margin, where every sample is
  // transparent.
  // With overlays (AlsoVisible) every brick keeps its full box on the lattice instead, the last
  // one along an axis reaching to the cover's end or the data box's face, whichever is farther:
  // overlay samples there are judged by that brick (medvis_raycast_overlays.glsl), and the same
  // lattice for every brick keeps shared faces shared.
  const std::vector<unsigned char>* also = v.AlsoVisible;
  const size_t count = static_cast<size_t>(n[0]) * n[1] * n[2];
  if (also && also->size() != count)
  {
    also = nullptr; // (the caller's mask is for another level: input 0 alone decides)
  }
  auto extent = [&](int b, int axis, double& lo, double& hi)
  {
    const int last = v.VolumeDims[axis] - 1;
    const int l = b * size;
    if (also)
    {
      lo = l == 0 ? -0.5 : l;
      hi = b == n[axis] - 1 ? std::max((b + 1) * size, last) + 0.5 : (b + 1) * size;
      return true;
    }
    const int h = std::min((b + 1) * size, last);
    lo = l == 0 ? -0.5 : l;
    hi = h == last ? last + 0.5 : h;
    return h > l;
  };
  std::vector<unsigned char> visible(count, 0);
  // Multi-component data: one visibility per part, each reading its component's codes.
  const size_t components = static_cast<size_t>(std::max(1, grid.Components));
  std::vector<Visibility> parts;
  for (const Visibility::Part& part : v.Parts)
  {
    Visibility pv;
    pv.Rule = v.Rule;
    pv.CodeScale = v.CodeScale;
    pv.CodeOffset = v.CodeOffset;
    pv.Prefix = v.Prefix;
    pv.PrefixSize = v.PrefixSize;
    pv.Window[0] = part.Window[0];
    pv.Window[1] = part.Window[1];
    pv.PrefixOffset = part.PrefixOffset;
    pv.BelowOpacity = part.BelowOpacity;
    pv.AboveOpacity = part.AboveOpacity;
    parts.push_back(pv);
  }
  auto brickVisible = [&](size_t at)
  {
    double cmin, cmax;
    if (components == 1)
    {
      BrickCodes(grid, at, cmin, cmax);
      return BrickMayBeVisible(v, cmin, cmax);
    }
    for (size_t p = 0; p < parts.size(); ++p)
    {
      BrickCodes(grid, at * components + static_cast<size_t>(v.Parts[p].Component), cmin, cmax);
      if (BrickMayBeVisible(parts[p], cmin, cmax))
      {
        return true;
      }
    }
    return false;
  };
  this->VisibleBricks = 0;
  this->Bricks = static_cast<vtkIdType>(count);
  for (int k = 0; k < n[2]; ++k)
  {
    for (int j = 0; j < n[1]; ++j)
    {
      for (int i = 0; i < n[0]; ++i)
      {
        const int b[3] = { i, j, k };
        double lo, hi;
        bool ok = true;
        for (int a = 0; a < 3; ++a)
        {
          ok = ok && extent(b[a], a, lo, hi);
        }
        const size_t at = (static_cast<size_t>(k) * n[1] + j) * n[0] + i;
        visible[at] = ok && ((also && (*also)[at]) || brickVisible(at)) ? 1 : 0;
        this->VisibleBricks += visible[at];
      }
    }
  }
  auto isVisible = [&](int i, int j, int k)
  {
    return i >= 0 && j >= 0 && k >= 0 && i < n[0] && j < n[1] && k < n[2] &&
      visible[(static_cast<size_t>(k) * n[1] + j) * n[0] + i];
  };
  // Index coordinate -> texture coordinate, the same expression for every corner: faces that
  // share a corner share it bit for bit, so the boundary is watertight for the rasteriser.
  auto tex = [&](int axis, double x) { return static_cast<float>((x + 0.5) / v.VolumeDims[axis]); };
  vertices.clear();
  for (int k = 0; k < n[2]; ++k)
  {
    for (int j = 0; j < n[1]; ++j)
    {
      for (int i = 0; i < n[0]; ++i)
      {
        if (!isVisible(i, j, k))
        {
          continue;
        }
        const int b[3] = { i, j, k };
        double lo[3], hi[3];
        for (int a = 0; a < 3; ++a)
        {
          extent(b[a], a, lo[a], hi[a]);
        }
        for (int a = 0; a < 3; ++a)
        {
          for (int side = 0; side < 2; ++side)
          {
            int nb[3] = { i, j, k };
            nb[a] += side ? 1 : -1;
            if (isVisible(nb[0], nb[1], nb[2]))
            {
              continue; // inside the union
            }
            const int u = (a + 1) % 3, w = (a + 2) % 3;
            const float outward = (side ? 1.f : -1.f) * static_cast<float>(a + 1);
            const double corners[6][2] = { { lo[u], lo[w] }, { hi[u], lo[w] }, { hi[u], hi[w] },
              { lo[u], lo[w] }, { hi[u], hi[w] }, { lo[u], hi[w] } };
            for (const auto& c : corners)
            {
              float p[3];
              p[a] = tex(a, side ? hi[a] : lo[a]);
              p[u] = tex(u, c[0]);
              p[w] = tex(w, c[1]);
              vertices.insert(vertices.end(), { p[0], p[1], p[2], outward });
            }
          }
        }
      }
    }
  }
  this->FaceCount = static_cast<vtkIdType>(vertices.size() / 24);
  for (int a = 0; a < 3; ++a)
  {
    this->FacesMin[a] = 1.0;
    this->FacesMax[a] = 0.0;
  }
  for (size_t at = 0; at + 3 < vertices.size(); at += 4)
  {
    for (int a = 0; a < 3; ++a)
    {
      const double x = vertices[at + a];
      this->FacesMin[a] = at == 0 ? x : std::min(this->FacesMin[a], x);
      this->FacesMax[a] = at == 0 ? x : std::max(this->FacesMax[a], x);
    }
  }
}

//------------------------------------------------------------------------------
bool vtkMedVisBrickProxy::Update(const Visibility& visibility, std::string& problem)
{
  if (!visibility.Level || visibility.Level->Codes.empty() ||
    (visibility.Rule == Opacity && (!visibility.Prefix || visibility.Prefix->empty())))
  {
    problem = "Brick proxy: no brick codes or visibility prefix on the CPU.";
    return false;
  }
  if (this->SameAs(visibility))
  {
    return true;
  }
  this->BuildFaces(visibility, this->PendingVertices);
  this->Uploaded = false; // Draw uploads them, when the proxy is drawn at all
  this->Last = visibility;
  this->Last.AlsoVisible = nullptr; // (the caller's; its content is kept instead)
  this->LastHadAlso = visibility.AlsoVisible != nullptr;
  this->LastAlsoVisible =
    visibility.AlsoVisible ? *visibility.AlsoVisible : std::vector<unsigned char>();
  this->Built = true;
  return true;
}

//------------------------------------------------------------------------------
bool vtkMedVisBrickProxy::PrepareTarget(
  vtkOpenGLRenderWindow* window, int width, int height, std::string& problem)
{
  if (!this->Texture)
  {
    this->Texture = vtkSmartPointer<vtkTextureObject>::New();
    this->Texture->SetContext(window);
    this->Framebuffer = vtkSmartPointer<vtkOpenGLFramebufferObject>::New();
    this->Framebuffer->SetContext(window);
  }
  if (!this->Texture->GetHandle() || this->Size[0] != width || this->Size[1] != height)
  {
    this->Texture->SetWrapS(vtkTextureObject::ClampToEdge);
    this->Texture->SetWrapT(vtkTextureObject::ClampToEdge);
    this->Texture->SetMinificationFilter(vtkTextureObject::Nearest);
    this->Texture->SetMagnificationFilter(vtkTextureObject::Nearest);
    this->Texture->SetInternalFormat(GL_RGBA32F);
    this->Texture->SetFormat(GL_RGBA);
    this->Texture->SetDataType(GL_FLOAT);
    if (!this->Texture->Allocate2D(width, height, 4, VTK_FLOAT))
    {
      problem = "Brick proxy: the RGBA32F target could not be allocated.";
      return false;
    }
    this->Size[0] = width;
    this->Size[1] = height;
    this->Framebuffer->Bind(GL_FRAMEBUFFER);
    this->Framebuffer->AddColorAttachment(0, this->Texture);
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkMedVisBrickProxy::PrepareProgram(vtkOpenGLRenderWindow* window, std::string& problem)
{
  if (!this->Program || !this->Program->GetCompiled())
  {
    std::string vs = medvis::ProxyVertexShader(), fs = medvis::ProxyFragmentShader();
    const unsigned int outputs = medvis::ResolveVTKTags(vs, fs);
    this->Program = vtkSmartPointer<vtkShaderProgram>::New();
    this->Program->GetVertexShader()->SetSource(vs);
    this->Program->GetFragmentShader()->SetSource(fs);
    this->Program->SetNumberOfOutputs(outputs);
    this->ArrayBound = false;
  }
  if (!window->GetShaderCache()->ReadyShaderProgram(this->Program) || !this->Program->GetCompiled())
  {
    problem = "Brick proxy: the proxy shader failed to compile or link (see the log above).";
    return false;
  }
  if (!this->Array)
  {
    this->Array = vtkSmartPointer<vtkOpenGLVertexArrayObject>::New();
    this->ArrayBound = false;
  }
  if (!this->ArrayBound && this->FaceCount > 0)
  {
    this->Array->Bind();
    this->ArrayBound = this->Array->AddAttributeArray(
      this->Program, this->Vertices, "vertexTC", 0, 4 * sizeof(float), VTK_FLOAT, 4, false);
    this->Array->Release();
    if (!this->ArrayBound)
    {
      problem = "Brick proxy: binding the face vertices failed.";
      return false;
    }
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkMedVisBrickProxy::Draw(vtkOpenGLRenderWindow* window, const glm::dmat4& textureToNdc,
  const glm::dmat4& ndcToTexture, int width, int height, std::string& problem)
{
  vtkOpenGLClearErrorMacro();
  vtkOpenGLState* state = window->GetState();
  state->PushFramebufferBindings();
  bool ok = this->PrepareTarget(window, width, height, problem);
  if (ok)
  {
    this->Framebuffer->Bind(GL_FRAMEBUFFER);
    this->Framebuffer->ActivateDrawBuffers(1);
    const char* status = nullptr;
    if (!vtkOpenGLFramebufferObject::GetFrameBufferStatus(GL_FRAMEBUFFER, status))
    {
      problem = std::string("Brick proxy: the target framebuffer is incomplete (") +
        (status ? status : "?") + ").";
      ok = false;
    }
  }
  if (ok && !this->Uploaded && this->FaceCount > 0)
  {
    if (!this->Vertices)
    {
      this->Vertices = vtkSmartPointer<vtkOpenGLBufferObject>::New();
    }
    if (!this->Vertices->Upload(this->PendingVertices, vtkOpenGLBufferObject::ArrayBuffer))
    {
      problem = "Brick proxy: uploading the faces failed.";
      ok = false;
    }
    this->Uploaded = ok;
  }
  ok = ok && this->PrepareProgram(window, problem);
  if (ok)
  {
    vtkOpenGLState::ScopedglViewport viewport(state);
    vtkOpenGLState::ScopedglClearColor clearColor(state);
    vtkOpenGLState::ScopedglColorMask colorMask(state);
    vtkOpenGLState::ScopedglDepthMask depthMask(state);
    vtkOpenGLState::ScopedglBlendFuncSeparate blendFunc(state);
    vtkOpenGLState::ScopedglEnableDisable blend(state, GL_BLEND);
    vtkOpenGLState::ScopedglEnableDisable depthTest(state, GL_DEPTH_TEST);
    vtkOpenGLState::ScopedglEnableDisable cull(state, GL_CULL_FACE);
    vtkOpenGLState::ScopedglEnableDisable scissor(state, GL_SCISSOR_TEST);
    state->vtkglViewport(0, 0, width, height);
    state->vtkglDisable(GL_SCISSOR_TEST);
    state->vtkglDisable(GL_DEPTH_TEST);
    state->vtkglDisable(GL_CULL_FACE);
    state->vtkglDepthMask(GL_FALSE);
    state->vtkglColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    const float none = medvis::raycast::ProxyNone;
    state->vtkglClearColor(none, none, none, none);
    state->vtkglClear(GL_COLOR_BUFFER_BIT);
    if (this->FaceCount > 0)
    {
      state->vtkglEnable(GL_BLEND);
      state->vtkglBlendFuncSeparate(GL_ONE, GL_ONE, GL_ONE, GL_ONE);
      state->vtkglBlendEquation(GL_MIN);
      const glm::mat4 toNdc(textureToNdc), fromNdc(ndcToTexture);
      this->Program->SetUniformMatrix4x4("in_textureToNdc", const_cast<float*>(&toNdc[0][0]));
      this->Program->SetUniformMatrix4x4("in_ndcToTexture", const_cast<float*>(&fromNdc[0][0]));
      const float size[2] = { static_cast<float>(width), static_cast<float>(height) };
      this->Program->SetUniform2f("in_proxySize", size);
      this->Array->Bind();
      glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(6 * this->FaceCount));
      this->Array->Release();
      state->vtkglBlendEquation(GL_FUNC_ADD); // what VTK's passes expect
    }
  }
  state->PopFramebufferBindings();
  if (ok && glGetError() != GL_NO_ERROR)
  {
    problem = "Brick proxy: drawing the faces failed.";
    ok = false;
  }
  vtkOpenGLClearErrorMacro();
  return ok;
}

//------------------------------------------------------------------------------
void vtkMedVisBrickProxy::ReleaseGraphicsResources(vtkWindow* window)
{
  if (this->Program)
  {
    if (auto* gl = vtkOpenGLRenderWindow::SafeDownCast(window))
    {
      gl->GetShaderCache()->ReleaseCurrentShader();
    }
    this->Program->ReleaseGraphicsResources(window);
  }
  if (this->Array)
  {
    this->Array->ReleaseGraphicsResources();
  }
  if (this->Vertices)
  {
    this->Vertices->ReleaseGraphicsResources();
  }
  if (this->Texture)
  {
    this->Texture->ReleaseGraphicsResources(window);
  }
  if (this->Framebuffer)
  {
    this->Framebuffer->ReleaseGraphicsResources(window);
  }
  this->Program = nullptr;
  this->Array = nullptr;
  this->Vertices = nullptr;
  this->Texture = nullptr;
  this->Framebuffer = nullptr;
  this->ArrayBound = false;
  this->Built = false;
  this->Uploaded = false;
  this->FaceCount = 0;
  this->Size[0] = this->Size[1] = 0;
}

//------------------------------------------------------------------------------
vtkIdType vtkMedVisBrickProxy::GetTargetBytes() const
{
  return this->Texture && this->Texture->GetHandle()
    ? static_cast<vtkIdType>(this->Size[0]) * this->Size[1] * 16
    : 0;
}

//------------------------------------------------------------------------------
vtkIdType vtkMedVisBrickProxy::GetGPUMemoryBytes() const
{
  return this->GetTargetBytes() + (this->Vertices && this->Uploaded ? this->FaceCount * 6 * 16 : 0);
}

//------------------------------------------------------------------------------
int vtkMedVisBrickProxy::GetNumberOfGraphicsResources() const
{
  return (this->Program ? 1 : 0) + (this->Array ? 1 : 0) + (this->Vertices ? 1 : 0) +
    (this->Texture ? 1 : 0) + (this->Framebuffer ? 1 : 0);
}

#include "Private/vtkMedVisOverlayTextures.h"

#include "Private/vtkMedVisBrickProxy.h"
#include "Private/vtkMedVisOpenGL.h"
#include "Private/vtkMedVisOverlayBricks.h"
#include "Private/vtkMedVisShaderSource.h"

#include "vtkDataArray.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPiecewiseFunction.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <sstream>
#include <vector>

namespace
{
using medvis::raycast::TableSize;

// "name<k>" for the sampler of overlay k (samplers are not indexed: GLSL 1.50 allows only
// constant indices into sampler arrays).
std::string Indexed(const char* name, int k)
{
  std::ostringstream s;
  s << name << k;
  return s.str();
}
}

//------------------------------------------------------------------------------
vtkMedVisOverlayTextures::Slot::Slot()
  : Table(GL_RGBA32F, true, false)
  , Prefix(GL_R32F, false, false)
  , GradientOpacity(GL_R32F, true, false)
{
}

vtkMedVisOverlayTextures::vtkMedVisOverlayTextures() = default;

//------------------------------------------------------------------------------
bool vtkMedVisOverlayTextures::Update(vtkOpenGLRenderWindow* window,
  const medvis::OverlaySetUp& overlays, bool prefixes, vtkIdType& volumeUploads,
  vtkIdType& tableUploads, std::string& problem)
{
  bool present[medvis::MaxOverlays] = { false, false, false };
  GLint max3D = 0;
  if (overlays.Enabled())
  {
    glGetIntegerv(GL_MAX_3D_TEXTURE_SIZE, &max3D);
  }
  for (const medvis::OverlayInput& o : overlays.Inputs)
  {
    const int slot = o.Input - 1;
    present[slot] = true;
    if (o.Dims[0] > max3D || o.Dims[1] > max3D || o.Dims[2] > max3D)
    {
      std::ostringstream msg;
      msg << "Overlay " << o.Input << " (" << o.Dims[0] << "x" << o.Dims[1] << "x" << o.Dims[2]
          << ") exceeds GL_MAX_3D_TEXTURE_SIZE = " << max3D
          << ": overlays are not bricked; resample it.";
      problem = msg.str();
      return false;
    }
    if (!this->Slots[slot])
    {
      this->Slots[slot].reset(new Slot);
    }
    Slot& s = *this->Slots[slot];
    const vtkMedVisVolumeTexture::Result volume = s.Volume.Update(
      window, o.Scalars, o.Dims, o.Encoding, o.Property->GetInterpolationType(), problem);
    if (volume == vtkMedVisVolumeTexture::Failed)
    {
      problem = "Overlay " + std::to_string(o.Input) + ": " + problem;
      return false;
    }
    volumeUploads += volume == vtkMedVisVolumeTexture::Uploaded ? 1 : 0;
    // The table over the functions' range: rebuilt when they change, never for a window.
    const medvis::Classification& c = o.Classes;
    std::vector<float> rgba;
    const vtkMedVisLookupTexture::Result table =
      s.Table.Update(window, { { c.ColorFunction, c.OpacityFunction }, c.ColorChannels, {} },
        [&](vtkMedVisLookupTexture::Texels& t)
        {
          rgba.resize(TableSize * 4);
          medvis::SampleFunctions(c, TableSize, rgba.data());
          t = { TableSize, 1, 4, {}, rgba.data() };
        });
    if (table == vtkMedVisLookupTexture::Failed)
    {
      problem = "Overlay " + std::to_string(o.Input) + ": uploading its table failed.";
      return false;
    }
    tableUploads += table == vtkMedVisLookupTexture::Uploaded ? 1 : 0;
    // Its gradient-opacity table over [0, the function's last node] (beyond it the last value
    // holds), as input 0's (vtkMedVisRaycastMapper): rebuilt when the function changes.
    if (o.GradientOpacity)
    {
      vtkPiecewiseFunction* go = o.GradientFunction;
      const vtkMedVisLookupTexture::Result goTable =
        s.GradientOpacity.Update(window, { { go }, 0, {} },
          [&](vtkMedVisLookupTexture::Texels& t)
          {
            double range[2];
            go->GetRange(range);
            const double last = range[1] > 0.0 ? range[1] : 1.0;
            s.GradientOpacity.Domain[1] = last;
            const int n = medvis::raycast::GradientTableSize;
            t.Width = n;
            t.Values.resize(n);
            for (int i = 0; i < n; ++i)
            {
              t.Values[i] = static_cast<float>(go->GetValue(last * i / static_cast<double>(n - 1)));
            }
          });
      if (goTable == vtkMedVisLookupTexture::Failed)
      {
        problem =
          "Overlay " + std::to_string(o.Input) + ": uploading its gradient-opacity table failed.";
        return false;
      }
      tableUploads += goTable == vtkMedVisLookupTexture::Uploaded ? 1 : 0;
    }
    else
    {
      s.GradientOpacity.ReleaseGraphicsResources(window);
    }
    // Its visibility prefix (skipping), from the same functions: rebuilt with the table.
    if (!prefixes)
    {
      s.Prefix.ReleaseGraphicsResources(window);
      s.PrefixValues.clear();
      continue;
    }
    std::vector<float> prefix;
    const vtkMedVisLookupTexture::Result counted =
      s.Prefix.Update(window, { { c.ColorFunction, c.OpacityFunction }, c.ColorChannels, {} },
        [&](vtkMedVisLookupTexture::Texels& t)
        {
          if (rgba.empty())
          {
            rgba.resize(TableSize * 4);
            medvis::SampleFunctions(c, TableSize, rgba.data());
          }
          prefix.resize(TableSize);
          float count = 0.0f;
          for (int i = 0; i < TableSize; ++i)
          {
            count += rgba[4 * i + 3] > 0.0f ? 1.0f : 0.0f;
            prefix[i] = count;
          }
          s.PrefixValues = prefix;
          medvis::TableFlatEnds(rgba.data(), TableSize, s.FlatBelow, s.FlatAbove);
          t = { TableSize, 1, 1, {}, prefix.data() };
        });
    if (counted == vtkMedVisLookupTexture::Failed)
    {
      problem = "Overlay " + std::to_string(o.Input) + ": uploading its visibility prefix failed.";
      return false;
    }
  }
  for (int slot = 0; slot < medvis::MaxOverlays; ++slot)
  {
    if (!present[slot] && this->Slots[slot])
    {
      // The overlay went: its memory goes with it.
      this->Slots[slot]->Volume.ReleaseGraphicsResources(window);
      this->Slots[slot]->Table.ReleaseGraphicsResources(window);
      this->Slots[slot]->Prefix.ReleaseGraphicsResources(window);
      this->Slots[slot]->GradientOpacity.ReleaseGraphicsResources(window);
      this->Slots[slot].reset();
    }
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkMedVisOverlayTextures::UpdateBricks(vtkOpenGLRenderWindow* window,
  const medvis::OverlaySetUp& overlays, const medvis::BrickGrid& mainLevel, size_t level,
  std::string& problem)
{
  // What the ranges depend on: each overlay's scalars (identity, MTime) and index map, and input
  // 0's grid at this level; not the functions, not the windows.
  std::vector<double> key = { static_cast<double>(level), double(mainLevel.BrickSize),
    double(mainLevel.Dims[0]), double(mainLevel.Dims[1]), double(mainLevel.Dims[2]) };
  std::vector<medvis::TextureEncoding> encodings;
  for (const medvis::OverlayInput& o : overlays.Inputs)
  {
    key.push_back(o.Input);
    key.push_back(static_cast<double>(reinterpret_cast<std::uintptr_t>(o.Scalars)));
    key.push_back(static_cast<double>(o.Scalars->GetMTime()));
    const double* m = &o.FromMainIndex[0][0];
    key.insert(key.end(), m, m + 16);
    encodings.push_back(this->Slots[o.Input - 1]->Volume.GetEncoding());
  }
  if (this->Bricks && this->Bricks->GetHandle() && key == this->BricksKey)
  {
    return true;
  }
  this->BricksKey.clear();
  medvis::BrickGrid& grid = this->Ranges;
  if (!medvis::BuildOverlayBricks(
        overlays, encodings.data(), mainLevel, grid, this->Outside, this->HoldsNaN))
  {
    grid = medvis::BrickGrid();
    return false;
  }
  if (!this->Bricks)
  {
    this->Bricks = vtkSmartPointer<vtkTextureObject>::New();
  }
  this->Bricks->SetContext(window);
  this->Bricks->SetInternalFormat(GL_RG32F);
  this->Bricks->SetFormat(GL_RG);
  this->Bricks->SetDataType(GL_FLOAT);
  this->Bricks->SetWrapS(vtkTextureObject::ClampToEdge);
  this->Bricks->SetWrapT(vtkTextureObject::ClampToEdge);
  this->Bricks->SetWrapR(vtkTextureObject::ClampToEdge);
  this->Bricks->SetMinificationFilter(vtkTextureObject::Nearest);
  this->Bricks->SetMagnificationFilter(vtkTextureObject::Nearest);
  if (!this->Bricks->Create3DFromRaw(grid.Dims[0] * grid.Components, grid.Dims[1], grid.Dims[2], 2,
        VTK_FLOAT, grid.Codes.data()))
  {
    problem = "Uploading the overlays' brick ranges failed.";
    this->Bricks->ReleaseGraphicsResources(window);
    return false;
  }
  this->BricksKey = key;
  return true;
}

//------------------------------------------------------------------------------
namespace
{
// Overlay k's flat ends in t (as the mapper's FlatEndsT for input 0): one entry inside the
// table's, or the window's end where an outside value is set on that side.
void OverlayFlatT(const medvis::Classification& c, int flatBelow, int flatAbove, double t[2])
{
  const double last = TableSize - 1;
  const bool below = c.BelowMask[0] || c.BelowMask[1] || c.BelowMask[2] || c.BelowMask[3];
  const bool above = c.AboveMask[0] || c.AboveMask[1] || c.AboveMask[2] || c.AboveMask[3];
  t[0] = below ? 0.0 : std::max(0.0, (flatBelow - 1) / last);
  t[1] = above ? 1.0 : std::min(1.0, (flatAbove + 1) / last);
}

// Whether an overlay may show anything for a sampler value in [lo, hi] (texture values) under
// `rule`: input 0's test (vtkMedVisBrickProxy::BrickMayBeVisible: one table entry wider on each
// side than the shader's overlayRangeVisible, margins for its float rounding; MIP / MinIP: a
// value past the flat end `flat`) with the overlay's encoding, window, prefix and outside values.
bool OverlayRangeMayShow(const medvis::OverlayInput& o, const medvis::TextureEncoding& enc,
  const std::vector<float>& prefix, int rule, const double flat[2], float lo, float hi)
{
  vtkMedVisBrickProxy::Visibility v;
  v.Rule = rule;
  v.CodeScale = enc.Scale; // data value = sampler value * Scale + Offset
  v.CodeOffset = enc.Offset;
  v.Window[0] = o.Classes.Window[0];
  v.Window[1] = o.Classes.Window[1];
  v.Prefix = &prefix;
  v.BelowOpacity = o.Classes.Below[3] * o.Classes.BelowMask[3];
  v.AboveOpacity = o.Classes.Above[3] * o.Classes.AboveMask[3];
  v.FlatBelow = flat[0];
  v.FlatAbove = flat[1];
  return vtkMedVisBrickProxy::BrickMayBeVisible(v, lo, hi);
}
}

bool vtkMedVisOverlayTextures::VisibleBricks(const medvis::OverlaySetUp& overlays, int rule,
  std::vector<unsigned char>& visible, bool& beyondCover) const
{
  const medvis::BrickGrid& grid = this->Ranges;
  const size_t n = overlays.Inputs.size();
  const size_t bricks = static_cast<size_t>(grid.Dims[0]) * grid.Dims[1] * grid.Dims[2];
  if (this->BricksKey.empty() || static_cast<size_t>(grid.Components) != n ||
    grid.Codes.size() < bricks * n * 2 * sizeof(float) || this->Outside.size() != 2 * n ||
    this->HoldsNaN.size() != n)
  {
    return false;
  }
  if (rule != vtkMedVisBrickProxy::Opacity &&
    std::find(this->HoldsNaN.begin(), this->HoldsNaN.end(), 1) != this->HoldsNaN.end())
  {
    return false; // a NaN sample must not count as a value beyond the window
  }
  for (const medvis::OverlayInput& o : overlays.Inputs)
  {
    const Slot* s = this->Slots[o.Input - 1].get();
    if (!s || s->PrefixValues.size() != static_cast<size_t>(TableSize))
    {
      return false;
    }
  }
  const float* ranges = reinterpret_cast<const float*>(grid.Codes.data());
  visible.assign(bricks, 0);
  beyondCover = false;
  for (size_t k = 0; k < n; ++k)
  {
    const medvis::OverlayInput& o = overlays.Inputs[k];
    const Slot& s = *this->Slots[o.Input - 1];
    const medvis::TextureEncoding& enc = s.Volume.GetEncoding();
    double flat[2];
    OverlayFlatT(o.Classes, s.FlatBelow, s.FlatAbove, flat);
    beyondCover = beyondCover ||
      OverlayRangeMayShow(
        o, enc, s.PrefixValues, rule, flat, this->Outside[2 * k], this->Outside[2 * k + 1]);
    for (size_t b = 0; b < bricks; ++b)
    {
      const float* r = ranges + 2 * (b * n + k);
      if (!visible[b] && OverlayRangeMayShow(o, enc, s.PrefixValues, rule, flat, r[0], r[1]))
      {
        visible[b] = 1;
      }
    }
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkMedVisOverlayTextures::Bind(vtkMedVisGLResourceRegistry& registry,
  vtkShaderProgram* program, const medvis::OverlaySetUp& overlays, bool leap)
{
  if (leap)
  {
    registry.Bind(program, "in_overlayBricks", this->Bricks);
    if (program->IsUniformUsed("in_overlayOutside"))
    {
      program->SetUniform2fv("in_overlayOutside", static_cast<int>(this->Outside.size() / 2),
        reinterpret_cast<const float(*)[2]>(this->Outside.data()));
    }
  }
  int k = 0;
  for (const medvis::OverlayInput& o : overlays.Inputs)
  {
    Slot& s = *this->Slots[o.Input - 1];
    registry.Bind(program, Indexed("in_overlayVolume", k).c_str(), s.Volume.GetTexture());
    registry.Bind(program, Indexed("in_overlayTable", k).c_str(), s.Table.GetTexture());
    if (leap)
    {
      registry.Bind(program, Indexed("in_overlayPrefix", k).c_str(), s.Prefix.GetTexture());
    }
    if (o.GradientOpacity)
    {
      registry.Bind(
        program, Indexed("in_overlayGradientOpacity", k).c_str(), s.GradientOpacity.GetTexture());
    }
    ++k;
  }
}

//------------------------------------------------------------------------------
void vtkMedVisOverlayTextures::SetUniforms(
  vtkShaderProgram* program, const medvis::OverlaySetUp& overlays, double mainUnitDistance)
{
  const int n = static_cast<int>(overlays.Inputs.size());
  std::vector<float> fromMain(16 * n), boxMin(3 * n), boxMax(3 * n), valueToT(3 * n), ratio(n),
    below(4 * n), above(4 * n), belowMask(4 * n), aboveMask(4 * n);
  for (int k = 0; k < n; ++k)
  {
    const medvis::OverlayInput& o = overlays.Inputs[k];
    const glm::mat4 m(o.FromMainTexture); // composed in double, rounded once
    std::copy(&m[0][0], &m[0][0] + 16, &fromMain[16 * k]);
    for (int a = 0; a < 3; ++a)
    {
      boxMin[3 * k + a] = static_cast<float>(o.Frames.TextureBoxMin[a]);
      boxMax[3 * k + a] = static_cast<float>(o.Frames.TextureBoxMax[a]);
    }
    // sample -> t over the overlay's window, as in_valueToT for input 0 (in double).
    const medvis::TextureEncoding& enc = this->Slots[o.Input - 1]->Volume.GetEncoding();
    const double lo = o.Classes.Window[0];
    valueToT[3 * k] = static_cast<float>(enc.Scale);
    valueToT[3 * k + 1] = static_cast<float>(enc.Offset - lo);
    valueToT[3 * k + 2] = static_cast<float>(1.0 / (o.Classes.Window[1] - lo));
    // Optical depth per input 0's unit distance: -ln(1 - a) * u0 / u.
    ratio[k] = static_cast<float>(mainUnitDistance / o.UnitDistance);
    for (int c = 0; c < 4; ++c)
    {
      below[4 * k + c] = static_cast<float>(o.Classes.Below[c]);
      above[4 * k + c] = static_cast<float>(o.Classes.Above[c]);
      belowMask[4 * k + c] = static_cast<float>(o.Classes.BelowMask[c]);
      aboveMask[4 * k + c] = static_cast<float>(o.Classes.AboveMask[c]);
    }
  }
  program->SetUniformMatrix4x4v("in_overlayFromMain", n, fromMain.data());
  program->SetUniform3fv("in_overlayBoxMin", n, reinterpret_cast<const float(*)[3]>(boxMin.data()));
  program->SetUniform3fv("in_overlayBoxMax", n, reinterpret_cast<const float(*)[3]>(boxMax.data()));
  program->SetUniform3fv(
    "in_overlayValueToT", n, reinterpret_cast<const float(*)[3]>(valueToT.data()));
  program->SetUniform1fv("in_overlayUnitRatio", n, ratio.data());
  program->SetUniform4fv("in_overlayBelow", n, reinterpret_cast<const float(*)[4]>(below.data()));
  program->SetUniform4fv("in_overlayAbove", n, reinterpret_cast<const float(*)[4]>(above.data()));
  program->SetUniform4fv(
    "in_overlayBelowMask", n, reinterpret_cast<const float(*)[4]>(belowMask.data()));
  program->SetUniform4fv(
    "in_overlayAboveMask", n, reinterpret_cast<const float(*)[4]>(aboveMask.data()));
  if (overlays.ShadeMask() == 0 && overlays.GradientOpacityMask() == 0)
  {
    return; // (no overlay needs its gradient: the variant has none of the uniforms below)
  }
  // Gradients (vtkMedVisOverlays.h): each overlay's voxel in its own texture frame, its index
  // gradient -> world gradient, its material (the lights are input 0's uniforms, shared), its
  // gradient-opacity table's span and |g| -> the function's units.
  // (a mat4 each: vtkShaderProgram has no mat3 arrays; the shader takes its mat3)
  std::vector<float> texel(3 * n), toWorld(16 * n), material(4 * n), goRange(n), goScale(n);
  for (int k = 0; k < n; ++k)
  {
    const medvis::OverlayInput& o = overlays.Inputs[k];
    const glm::mat4 g(glm::mat3(o.GradientToWorld));
    std::copy(&g[0][0], &g[0][0] + 16, &toWorld[16 * k]);
    for (int a = 0; a < 3; ++a)
    {
      texel[3 * k + a] = static_cast<float>(1.0 / o.Dims[a]);
    }
    for (int c = 0; c < 4; ++c)
    {
      material[4 * k + c] = static_cast<float>(o.Material[c]);
    }
    goRange[k] = static_cast<float>(this->Slots[o.Input - 1]->GradientOpacity.Domain[1]);
    goScale[k] = static_cast<float>(o.GradientScale);
  }
  program->SetUniform3fv("in_overlayTexel", n, reinterpret_cast<const float(*)[3]>(texel.data()));
  program->SetUniformMatrix4x4v("in_overlayGradientToWorld", n, toWorld.data());
  program->SetUniform4fv(
    "in_overlayMaterial", n, reinterpret_cast<const float(*)[4]>(material.data()));
  program->SetUniform1fv("in_overlayGradientRange", n, goRange.data());
  program->SetUniform1fv("in_overlayGradientScale", n, goScale.data());
}

//------------------------------------------------------------------------------
void vtkMedVisOverlayTextures::ReleaseGraphicsResources(vtkWindow* window)
{
  for (std::unique_ptr<Slot>& s : this->Slots)
  {
    if (s)
    {
      s->Volume.ReleaseGraphicsResources(window);
      s->Table.ReleaseGraphicsResources(window);
      s->Prefix.ReleaseGraphicsResources(window);
      s->GradientOpacity.ReleaseGraphicsResources(window);
      s.reset();
    }
  }
  if (this->Bricks)
  {
    this->Bricks->ReleaseGraphicsResources(window);
    this->Bricks = nullptr;
  }
  this->BricksKey.clear();
}

vtkIdType vtkMedVisOverlayTextures::GetGPUMemoryBytes() const
{
  vtkIdType bytes = 0;
  for (const std::unique_ptr<Slot>& s : this->Slots)
  {
    bytes += s ? s->Volume.GetGPUMemoryBytes() + s->Table.GetGPUMemoryBytes() +
        s->Prefix.GetGPUMemoryBytes() + s->GradientOpacity.GetGPUMemoryBytes()
               : 0;
  }
  if (this->Bricks && this->Bricks->GetHandle())
  {
    bytes += static_cast<vtkIdType>(this->Bricks->GetWidth()) * this->Bricks->GetHeight() *
      this->Bricks->GetDepth() * 8;
  }
  return bytes;
}

int vtkMedVisOverlayTextures::GetNumberOfGraphicsResources() const
{
  int count = 0;
  for (const std::unique_ptr<Slot>& s : this->Slots)
  {
    count += s
      ? s->Volume.GetNumberOfGraphicsResources() + s->Table.GetNumberOfGraphicsResources() +
        s->Prefix.GetNumberOfGraphicsResources() + s->GradientOpacity.GetNumberOfGraphicsResources()
      : 0;
  }
  count += this->Bricks && this->Bricks->GetHandle() ? 1 : 0;
  return count;
}

#include "Private/vtkMedVisOverlayTextures.h"

#include "Private/vtkMedVisOpenGL.h"
#include "Private/vtkMedVisShaderSource.h"

#include "vtkOpenGLRenderWindow.h"
#include "vtkPiecewiseFunction.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtkVolumeProperty.h"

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
{
}

vtkMedVisOverlayTextures::vtkMedVisOverlayTextures() = default;

//------------------------------------------------------------------------------
bool vtkMedVisOverlayTextures::Update(vtkOpenGLRenderWindow* window,
  const medvis::OverlaySetUp& overlays, vtkIdType& volumeUploads, vtkIdType& tableUploads,
  std::string& problem)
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
  }
  for (int slot = 0; slot < medvis::MaxOverlays; ++slot)
  {
    if (!present[slot] && this->Slots[slot])
    {
      // The overlay went: its memory goes with it.
      this->Slots[slot]->Volume.ReleaseGraphicsResources(window);
      this->Slots[slot]->Table.ReleaseGraphicsResources(window);
      this->Slots[slot].reset();
    }
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkMedVisOverlayTextures::Bind(vtkMedVisGLResourceRegistry& registry,
  vtkShaderProgram* program, const medvis::OverlaySetUp& overlays)
{
  int k = 0;
  for (const medvis::OverlayInput& o : overlays.Inputs)
  {
    Slot& s = *this->Slots[o.Input - 1];
    registry.Bind(program, Indexed("in_overlayVolume", k).c_str(), s.Volume.GetTexture());
    registry.Bind(program, Indexed("in_overlayTable", k).c_str(), s.Table.GetTexture());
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
      s.reset();
    }
  }
}

vtkIdType vtkMedVisOverlayTextures::GetGPUMemoryBytes() const
{
  vtkIdType bytes = 0;
  for (const std::unique_ptr<Slot>& s : this->Slots)
  {
    bytes += s ? s->Volume.GetGPUMemoryBytes() + s->Table.GetGPUMemoryBytes() : 0;
  }
  return bytes;
}

int vtkMedVisOverlayTextures::GetNumberOfGraphicsResources() const
{
  int count = 0;
  for (const std::unique_ptr<Slot>& s : this->Slots)
  {
    count +=
      s ? s->Volume.GetNumberOfGraphicsResources() + s->Table.GetNumberOfGraphicsResources() : 0;
  }
  return count;
}

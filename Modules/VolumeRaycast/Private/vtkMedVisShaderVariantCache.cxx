#include "Private/vtkMedVisShaderVariantCache.h"

#include "Private/vtkMedVisShaderSource.h"

#include "vtkOpenGLRenderWindow.h"

#include <sstream>

//------------------------------------------------------------------------------
std::string vtkMedVisShaderVariant::Defines() const
{
  std::ostringstream defines;
  defines << "#define MEDVIS_BLEND_" << this->BlendName << " 1\n";
  if (this->SceneDepth)
  {
    defines << "#define MEDVIS_SCENE_DEPTH 1\n";
  }
  if (this->WindowOverrides)
  {
    defines << "#define MEDVIS_WINDOW_OVERRIDES 1\n";
  }
  if (this->CheckNaN)
  {
    defines << "#define MEDVIS_CHECK_NAN 1\n";
  }
  // Clipping: one coarse bucket per mode, never per plane count (the count is a uniform).
  if (this->ClipCutAway)
  {
    defines << "#define MEDVIS_CLIP_CUTAWAY 1\n";
  }
  else if (this->ClipKeep)
  {
    defines << "#define MEDVIS_CLIP_KEEP 1\n";
  }
  if (this->Bricks)
  {
    defines << "#define MEDVIS_BRICKS 1\n";
  }
  if (this->Atlas)
  {
    defines << "#define MEDVIS_ATLAS 1\n";
  }
  if (this->Leap)
  {
    defines << "#define MEDVIS_LEAP 1\n";
  }
  if (this->Proxy)
  {
    defines << "#define MEDVIS_PROXY 1\n";
  }
  if (this->DepthOut)
  {
    defines << "#define MEDVIS_DEPTH_OUT 1\n";
  }
  if (this->ExtremeDepth)
  {
    defines << "#define MEDVIS_EXTREME_DEPTH 1\n";
  }
  if (this->CountWork)
  {
    defines << "#define MEDVIS_COUNT_WORK 1\n";
  }
  if (this->Jitter)
  {
    defines << "#define MEDVIS_JITTER 1\n";
  }
  if (this->GlobalLattice)
  {
    defines << "#define MEDVIS_GLOBAL_LATTICE 1\n";
  }
  if (this->GhostFaces)
  {
    defines << "#define MEDVIS_GHOST_FACES 1\n";
  }
  if (this->Lights > 0)
  {
    defines << "#define MEDVIS_SHADE 1\n#define MEDVIS_LIGHTS " << this->Lights << "\n";
  }
  if (this->GradientOpacity)
  {
    defines << "#define MEDVIS_GRADIENT_OPACITY 1\n";
  }
  if (this->IsoCount > 0)
  {
    defines << "#define MEDVIS_ISO_COUNT " << this->IsoCount << "\n";
  }
  if (this->TransferFunction2D)
  {
    defines << "#define MEDVIS_TF2D 1\n";
  }
  if (this->CutFaces)
  {
    defines << "#define MEDVIS_CUT_FACES 1\n";
  }
  if (this->Crop)
  {
    defines << "#define MEDVIS_CROP 1\n";
  }
  if (this->Mask > 0)
  {
    defines << "#define MEDVIS_MASK 1\n"
            << (this->Mask == 2 ? "#define MEDVIS_MASK_LABELS 1\n" : "")
            << (this->MaskSmooth ? "#define MEDVIS_MASK_SMOOTH 1\n" : "")
            << (this->MaskBricks ? "#define MEDVIS_MASK_BRICKS 1\n" : "")
            << (this->LabelOutside ? "#define MEDVIS_LABEL_OUTSIDE 1\n" : "")
            << (this->LabelGradientOpacity ? "#define MEDVIS_LABEL_GO 1\n" : "")
            << (this->LabelMix ? "#define MEDVIS_LABEL_MIX 1\n" : "");
  }
  if (this->Components > 1)
  {
    defines << "#define MEDVIS_COMPONENTS " << this->Components << "\n";
    if (!this->Independent)
    {
      defines << "#define MEDVIS_DEPENDENT 1\n";
    }
    if (this->ComponentGradientOpacity)
    {
      defines << "#define MEDVIS_COMPONENT_GO 1\n";
    }
  }
  if (this->Overlays > 0)
  {
    defines << "#define MEDVIS_OVERLAYS " << this->Overlays << "\n";
  }
  if (this->OverlayShade != 0)
  {
    defines << "#define MEDVIS_OVERLAY_SHADE " << this->OverlayShade << "\n";
  }
  if (this->OverlayGradientOpacity != 0)
  {
    defines << "#define MEDVIS_OVERLAY_GO " << this->OverlayGradientOpacity << "\n";
  }
  if (this->MainUnshaded)
  {
    defines << "#define MEDVIS_MAIN_UNSHADED 1\n";
  }
  return defines.str();
}

//------------------------------------------------------------------------------
vtkMedVisRaycastProgram* vtkMedVisShaderVariantCache::Use(
  vtkOpenGLRenderWindow* window, const std::string& defines, bool& built)
{
  built = false;
  auto found = this->Programs.find(defines);
  if (found != this->Programs.end() && !found->second->IsReady())
  {
    // Released behind our back (e.g. the context was torn down): rebuilt below, with a vertex
    // array bound to the new program.
    this->Release(found, window);
    found = this->Programs.end();
  }
  vtkMedVisRaycastProgram* program = nullptr;
  if (found == this->Programs.end())
  {
    while (this->Programs.size() >= MaxVariants)
    {
      auto oldest = this->Programs.begin();
      for (auto it = this->Programs.begin(); it != this->Programs.end(); ++it)
      {
        if (this->LastUse[it->first] < this->LastUse[oldest->first])
        {
          oldest = it;
        }
      }
      this->Release(oldest, window);
    }
    const std::string fs = medvis::RaycastFragmentShader(defines);
    std::unique_ptr<vtkMedVisRaycastProgram> fresh(new vtkMedVisRaycastProgram);
    built = true;
    if (!fresh->Build(window, medvis::RaycastVertexShader(), fs))
    {
      fresh->ReleaseGraphicsResources(window);
      return nullptr;
    }
    program = fresh.get();
    this->Programs[defines] = std::move(fresh);
  }
  else
  {
    program = found->second.get();
    program->Use(window);
  }
  this->LastUse[defines] = ++this->Uses;
  return program;
}

//------------------------------------------------------------------------------
void vtkMedVisShaderVariantCache::Release(ProgramMap::iterator it, vtkWindow* window)
{
  // Frees a variant entirely: its GL program and vertex array, and its sources (the programs
  // are ours, not the window's shader cache's, which would keep them until the window dies).
  // The context must be current.
  if (it->second)
  {
    it->second->ReleaseGraphicsResources(window);
  }
  this->LastUse.erase(it->first);
  this->Programs.erase(it);
}

void vtkMedVisShaderVariantCache::ReleaseGraphicsResources(vtkWindow* window)
{
  while (!this->Programs.empty())
  {
    this->Release(this->Programs.begin(), window);
  }
}

int vtkMedVisShaderVariantCache::GetNumberOfGraphicsResources() const
{
  int count = 0;
  for (const auto& program : this->Programs)
  {
    // A program and its vertex array object.
    count += program.second && program.second->IsReady() ? 2 : 0;
  }
  return count;
}

#include "Private/vtkMedVisRaycastUniforms.h"

#include "Private/vtkMedVisGLResourceRegistry.h"
#include "Private/vtkMedVisMaskUniforms.h"
#include "Private/vtkMedVisRenderRequest.h"
#include "Private/vtkMedVisShaderSource.h"

#include "vtkImageData.h"
#include "vtkMath.h"
#include "vtkMedVisRaycastMapper.h"
#include "vtkMedVisReferenceRaycaster.h" // TransferFunction2DGradientMax
#include "vtkShaderProgram.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace
{
using medvis::raycast::TableSize;

// The shader's per-light layout (Shaders/medvis_raycast_shading.glsl): z of
// ConeExponentPositional is the light's kind (medvis::raycast::Light*, injected into the shader
// as MEDVIS_LIGHT_*); x is the cosine of a spot's cone angle, or LightNoCone.
struct LightUniforms
{
  std::vector<float> Toward, Position, Attenuation, ConeExponentPositional, Diffuse, Specular;

  void Add(const float toward[3], const float position[3], const float attenuation[3],
    const float cone[3], const float diffuse[3], const float specular[3])
  {
    this->Toward.insert(this->Toward.end(), toward, toward + 3);
    this->Position.insert(this->Position.end(), position, position + 3);
    this->Attenuation.insert(this->Attenuation.end(), attenuation, attenuation + 3);
    this->ConeExponentPositional.insert(this->ConeExponentPositional.end(), cone, cone + 3);
    this->Diffuse.insert(this->Diffuse.end(), diffuse, diffuse + 3);
    this->Specular.insert(this->Specular.end(), specular, specular + 3);
  }
};

LightUniforms ToUniforms(const medvis::Lighting& lighting)
{
  LightUniforms u;
  for (const medvis::Light& light : lighting.Lights)
  {
    float toward[3] = { 0, 0, 0 }, position[3] = { 0, 0, 0 }, attenuation[3] = { 0, 0, 0 },
          cone[3] = { 0, 0, 0 }, diffuse[3], specular[3];
    if (light.Automatic)
    {
      // What vtkRenderer would create: a white headlight of intensity 1.
      cone[0] = static_cast<float>(medvis::raycast::LightNoCone);
      cone[2] = static_cast<float>(medvis::raycast::LightHeadlight);
      std::fill(diffuse, diffuse + 3, 1.f);
      std::fill(specular, specular + 3, 1.f);
    }
    else
    {
      const glm::dvec3 towardLight = -light.Direction;
      for (int c = 0; c < 3; ++c)
      {
        toward[c] = static_cast<float>(towardLight[c]);
        position[c] = static_cast<float>(light.Position[c]);
        attenuation[c] = static_cast<float>(light.Attenuation[c]);
        diffuse[c] = static_cast<float>(light.Diffuse[c]);
        specular[c] = static_cast<float>(light.Specular[c]);
      }
      cone[0] = light.ConeAngle < 90.0
        ? static_cast<float>(std::cos(vtkMath::RadiansFromDegrees(light.ConeAngle)))
        : static_cast<float>(medvis::raycast::LightNoCone);
      cone[1] = static_cast<float>(light.Exponent);
      cone[2] = static_cast<float>(light.Headlight
          ? medvis::raycast::LightHeadlight
          : (light.Positional ? medvis::raycast::LightPositional
                              : medvis::raycast::LightDirectional));
    }
    u.Add(toward, position, attenuation, cone, diffuse, specular);
  }
  if (lighting.Lights.empty())
  {
    // No light on and no automatic light creation: no light at all (the ambient term alone).
    const float zero[3] = { 0, 0, 0 };
    u.Add(zero, zero, zero, zero, zero, zero);
  }
  return u;
}

void SetUniform3fv(vtkShaderProgram* program, const char* name, const std::vector<float>& v)
{
  program->SetUniform3fv(
    name, static_cast<int>(v.size() / 3), reinterpret_cast<const float(*)[3]>(v.data()));
}

void ToFloat3(const glm::dvec3& v, float out[3])
{
  for (int c = 0; c < 3; ++c)
  {
    out[c] = static_cast<float>(v[c]);
  }
}

// 2D transfer functions of several components (vtkMedVisTransferFunction2D.h): where each
// component's table lies in the stacked texture, and the top of its gradient axis, which follows
// its window (uniforms only: a window change uploads nothing).
void SetComponentTables2DUniforms(
  vtkShaderProgram* program, const medvis::Components& c, vtkImageData* image)
{
  float maps[16] = { 0 }, gradientMax[4] = { 1, 1, 1, 1 };
  const double meanSpacing = medvis::MeanSpacing(image);
  for (int i = 0; i < c.Count; ++i)
  {
    double map[4] = { 0, 0, 0, 0 };
    if (i < c.Tables2D.Count) // (one table per row: dependent components have one)
    {
      medvis::TransferFunction2DMap(c.Tables2D, i, map);
    }
    for (int k = 0; k < 4; ++k)
    {
      maps[4 * i + k] = static_cast<float>(map[k]);
    }
    gradientMax[i] = static_cast<float>(vtkMedVisReferenceRaycaster::TransferFunction2DGradientMax(
      c.Window[i][1] - c.Window[i][0], meanSpacing));
  }
  program->SetUniform4fv("in_tf2dComponentMap", 4, reinterpret_cast<const float(*)[4]>(maps));
  program->SetUniform4f("in_tf2dGradientMax", gradientMax);
}

// Multi-component data (Shaders/medvis_raycast_components.glsl): per component its window (two
// values: a window change costs these uniforms only), weight, unit distance and averaged range.
void SetComponentUniforms(vtkShaderProgram* program, const vtkMedVisRenderRequest& r,
  const vtkMedVisRaycastUniforms::Textures& textures, vtkMedVisRaycastMapper* mapper)
{
  const medvis::Components& c = r.In.Comp;
  float shift[4] = { 0, 0, 0, 0 }, invWidth[4] = { 1, 1, 1, 1 }, weight[4] = { 0, 0, 0, 0 },
        sigmaScale[4] = { 1, 1, 1, 1 }, step[4] = { 0, 0, 0, 0 }, averageLo[4] = { 0, 0, 0, 0 },
        averageHi[4] = { 0, 0, 0, 0 };
  const double* average = mapper->GetAverageIPScalarRange();
  for (int i = 0; i < c.Count; ++i)
  {
    const double lo = c.Window[i][0];
    const double width = c.Window[i][1] - lo;
    shift[i] = static_cast<float>(textures.Encoding.Offset - lo);
    invWidth[i] = static_cast<float>(1.0 / width);
    weight[i] = static_cast<float>(c.Weight[i]);
    sigmaScale[i] = static_cast<float>(c.SigmaScale[i]);
    step[i] = static_cast<float>(r.Res.Step / c.UnitDistance[i]);
    averageLo[i] = static_cast<float>((std::min(average[0], average[1]) - lo) / width);
    averageHi[i] = static_cast<float>((std::max(average[0], average[1]) - lo) / width);
  }
  program->SetUniform4f("in_componentShift", shift);
  program->SetUniform4f("in_componentInvWidth", invWidth);
  program->SetUniform4f("in_componentWeight", weight);
  program->SetUniform4f("in_componentSigmaScale", sigmaScale);
  program->SetUniform4f("in_componentStep", step);
  program->SetUniform4f("in_componentAverageLo", averageLo);
  program->SetUniform4f("in_componentAverageHi", averageHi);
  if (r.Iso)
  {
    // The surface's component: the iso values over its own window (in place of component 0's).
    const int k = c.IsoComponent;
    std::vector<float> isoT;
    for (double v : r.In.IsoValues)
    {
      isoT.push_back(static_cast<float>((v - c.Window[k][0]) / (c.Window[k][1] - c.Window[k][0])));
    }
    program->SetUniform1fv("in_isoT", static_cast<int>(isoT.size()), isoT.data());
    program->SetUniformi("in_isoComponent", k);
  }
  if (c.TwoD)
  {
    SetComponentTables2DUniforms(program, c, r.In.Image);
  }
  if (c.AnyOverrides)
  {
    // The override values are the mapper's (every row's alike); which channel each row
    // overrides depends on its functions' clamping.
    float below[4], above[4], belowMask[16] = { 0 }, aboveMask[16] = { 0 };
    for (int k = 0; k < 4; ++k)
    {
      below[k] = static_cast<float>(c.Tables[0].Below[k]);
      above[k] = static_cast<float>(c.Tables[0].Above[k]);
    }
    for (int row = 0; row < c.Rows; ++row)
    {
      for (int k = 0; k < 4; ++k)
      {
        belowMask[4 * row + k] = static_cast<float>(c.Tables[row].BelowMask[k]);
        aboveMask[4 * row + k] = static_cast<float>(c.Tables[row].AboveMask[k]);
      }
    }
    program->SetUniform4f("in_belowValue", below);
    program->SetUniform4f("in_aboveValue", above);
    program->SetUniform4fv("in_rowBelowMask", 4, reinterpret_cast<const float(*)[4]>(belowMask));
    program->SetUniform4fv("in_rowAboveMask", 4, reinterpret_cast<const float(*)[4]>(aboveMask));
  }
  if (r.In.Shade)
  {
    float shade[4] = { 0, 0, 0, 0 };
    float material[16];
    for (int i = 0; i < 4; ++i)
    {
      shade[i] = i < c.Count && c.Shade[i] ? 1.f : 0.f;
      for (int k = 0; k < 4; ++k)
      {
        material[4 * i + k] = static_cast<float>(c.Material[i][k]);
      }
    }
    program->SetUniform4f("in_componentShade", shade);
    program->SetUniform4fv(
      "in_componentMaterial", 4, reinterpret_cast<const float(*)[4]>(material));
  }
  if (c.AnyGradientOpacity)
  {
    float on[4] = { 0, 0, 0, 0 }, range[4] = { 1, 1, 1, 1 }, scale[4] = { 1, 1, 1, 1 };
    for (int i = 0; i < c.Count; ++i)
    {
      on[i] = c.GradientOpacity[i] ? 1.f : 0.f;
      range[i] = static_cast<float>(textures.ComponentGradientRange[i]);
      scale[i] = static_cast<float>(c.GradientScale[i]);
    }
    program->SetUniform4f("in_componentGradientOn", on);
    program->SetUniform4f("in_componentGradientRange", range);
    program->SetUniform4f("in_componentGradientScale", scale);
  }
}
}

//------------------------------------------------------------------------------
void vtkMedVisRaycastUniforms::Bind(vtkMedVisGLResourceRegistry& registry,
  vtkShaderProgram* program, const vtkMedVisRenderRequest& request, const Textures& textures)
{
  if (request.In.Atlas.Bricked)
  {
    registry.Bind(program, "in_atlas", textures.Atlas);
    registry.Bind(program, "in_pageTable", textures.PageTable);
  }
  else
  {
    registry.Bind(program, "in_volume", textures.Volume);
  }
  registry.Bind(program, "in_table", textures.Table);
  if (request.UseDepth)
  {
    registry.Bind(program, "in_sceneDepth", textures.SceneDepth);
  }
  if (request.Clipping)
  {
    registry.Bind(program, "in_planes", textures.Planes);
  }
  if (request.In.GradientOpacity)
  {
    registry.Bind(program, "in_gradientOpacity", textures.GradientOpacity);
  }
  if (request.In.TwoD)
  {
    registry.Bind(program, "in_tf2d", textures.Table2D);
  }
  if (request.Skipping)
  {
    registry.Bind(program, "in_bricks", textures.Bricks);
  }
  if (request.UsePrefix)
  {
    registry.Bind(program, "in_visiblePrefix", textures.Prefix);
  }
  if (request.Proxy)
  {
    registry.Bind(program, "in_proxy", textures.Proxy);
  }
  if (request.Masked)
  {
    registry.Bind(program, "in_mask", textures.Mask);
    if (request.In.Mask.Labels)
    {
      registry.Bind(program, "in_labelTable", textures.LabelTable);
    }
    medvis::BindLabelExtras(registry, program, request.In.Mask, textures);
    if (request.MaskBricks)
    {
      registry.Bind(program, "in_labelBricks", textures.LabelBricks);
      registry.Bind(program, "in_labelPrefix", textures.LabelPrefix);
    }
  }
  if (request.In.Components > 1)
  {
    registry.Bind(program, "in_tables", textures.ComponentTables);
  }
  if (request.In.Components > 1 && request.In.Comp.AnyGradientOpacity)
  {
    registry.Bind(program, "in_componentGradientOpacity", textures.ComponentGradientOpacity);
  }
}

//------------------------------------------------------------------------------
void vtkMedVisRaycastUniforms::Set(vtkShaderProgram* program, const vtkMedVisRenderRequest& r,
  const Textures& textures, vtkMedVisRaycastMapper* mapper)
{
  const medvis::VolumeFrames& frames = r.Geo.Frames;
  const int* dims = r.In.Dims;
  const glm::dmat3 texToWorldLinear(frames.TextureToWorld);
  const double width = r.Width;
  const double* window = r.Window;
  vtkVolumeProperty* property = r.In.Property;
  if (r.Clipping)
  {
    program->SetUniformi("in_planeCount", static_cast<int>(r.Geo.Clip.Planes.size()));
  }
  if (r.NeedGradient)
  {
    const float texel[3] = { 1.f / dims[0], 1.f / dims[1], 1.f / dims[2] };
    program->SetUniform3f("in_texelSize", texel);
    // Gradients reach over the whole texture: a piece's ghost layers too (vtkMedVisGhostExtent).
    float dataMin[3], dataMax[3];
    ToFloat3(frames.TextureDataMin, dataMin);
    ToFloat3(frames.TextureDataMax, dataMax);
    program->SetUniform3f("in_gradientMin", dataMin);
    program->SetUniform3f("in_gradientMax", dataMax);
    // Index-space derivatives -> world-space gradient: the inverse transpose of the linear part
    // of index -> world (spacing, direction matrix, the vtkVolume's matrix).
    glm::mat3 normalMatrix(glm::transpose(glm::inverse(glm::dmat3(frames.IndexToWorld))));
    program->SetUniformMatrix3x3("in_indexToWorldNormal", &normalMatrix[0][0]);
    program->SetUniformf("in_valueScale", static_cast<float>(textures.Encoding.Scale));
  }
  if (r.Lit)
  {
    const LightUniforms lights = ToUniforms(r.Lighting);
    SetUniform3fv(program, "in_lightToward", lights.Toward);
    SetUniform3fv(program, "in_lightPosition", lights.Position);
    SetUniform3fv(program, "in_lightAttenuation", lights.Attenuation);
    SetUniform3fv(program, "in_lightConeExponentPositional", lights.ConeExponentPositional);
    SetUniform3fv(program, "in_lightDiffuse", lights.Diffuse);
    SetUniform3fv(program, "in_lightSpecular", lights.Specular);
    const float material[4] = { static_cast<float>(r.Lighting.Ambient),
      static_cast<float>(r.Lighting.Diffuse), static_cast<float>(r.Lighting.Specular),
      static_cast<float>(r.Lighting.SpecularPower) };
    program->SetUniform4f("in_material", material);
    program->SetUniformi("in_twoSidedLighting", r.Lighting.TwoSided ? 1 : 0);
    glm::mat4 textureToWorld(frames.TextureToWorld);
    program->SetUniformMatrix4x4("in_textureToWorld", &textureToWorld[0][0]);
  }
  if (r.In.GradientOpacity)
  {
    program->SetUniformf("in_gradientRange", static_cast<float>(textures.GradientRange));
    // |g| in the functions' units: stretched by the window as the values are.
    program->SetUniformf("in_gradientScale",
      static_cast<float>((textures.TableDomain[1] - textures.TableDomain[0]) / width));
  }
  if (r.In.TwoD && r.In.Components == 1) // (several: SetComponentUniforms)
  {
    double spacing[3];
    r.In.Image->GetSpacing(spacing);
    const double avgSpacing =
      (std::abs(spacing[0]) + std::abs(spacing[1]) + std::abs(spacing[2])) / 3.0;
    program->SetUniformf("in_tf2dGradientMax",
      static_cast<float>(0.25 * width / (avgSpacing > 0.0 ? avgSpacing : 1.0)));
    int tdims[3];
    r.In.Table2D->GetDimensions(tdims);
    const float map[4] = { static_cast<float>((tdims[0] - 1.0) / tdims[0]),
      static_cast<float>((tdims[1] - 1.0) / tdims[1]), static_cast<float>(0.5 / tdims[0]),
      static_cast<float>(0.5 / tdims[1]) };
    program->SetUniform4f("in_tf2dMap", map);
  }
  const float volumeDims[3] = { static_cast<float>(dims[0]), static_cast<float>(dims[1]),
    static_cast<float>(dims[2]) };
  if (r.CutFaces)
  {
    const float cut[2] = { static_cast<float>(mapper->GetCutFaceThickness()), 0.f };
    program->SetUniform2f("in_cutFace", cut);
    program->SetUniform3f("in_cutDims", volumeDims);
    glm::mat3 planeNormal(glm::transpose(glm::inverse(texToWorldLinear)));
    program->SetUniformMatrix3x3("in_textureToWorldNormal", &planeNormal[0][0]);
  }
  if (r.DRR)
  {
    const float drr[4] = { static_cast<float>(mapper->GetMuWater()), static_cast<float>(window[0]),
      static_cast<float>(window[1]), mapper->GetWindowIsSet() ? 1.f : 0.f };
    program->SetUniform4f("in_drr", drr);
  }
  if (r.Iso)
  {
    std::vector<float> isoT;
    for (double v : r.In.IsoValues)
    {
      isoT.push_back(static_cast<float>((v - window[0]) / width));
    }
    program->SetUniform1fv("in_isoT", static_cast<int>(isoT.size()), isoT.data());
  }
  if (r.Iso || r.DepthOut)
  {
    glm::mat4 textureToNdc(r.Geo.TextureToNdc);
    program->SetUniformMatrix4x4("in_textureToNdc", &textureToNdc[0][0]);
  }
  if (r.DepthOut)
  {
    program->SetUniformi("in_clampDepth", mapper->GetClampDepthToBackface() ? 1 : 0);
  }
  if (r.In.Atlas.Bricked)
  {
    const medvis::AtlasLayout& atlas = r.In.Atlas;
    program->SetUniform3f("in_atlasVolumeDims", volumeDims);
    // The atlas texture as allocated (it holds the resident bricks: fewer slots than the layout's).
    const float invSize[3] = { 1.f / textures.Atlas->GetWidth(), 1.f / textures.Atlas->GetHeight(),
      1.f / textures.Atlas->GetDepth() };
    program->SetUniform3f("in_atlasInvSize", invSize);
    const float brick[3] = { static_cast<float>(atlas.BrickDims[0]),
      static_cast<float>(atlas.BrickDims[1]), static_cast<float>(atlas.BrickDims[2]) };
    program->SetUniform3f("in_atlasBrick", brick);
  }
  if (r.Skipping)
  {
    program->SetUniform3f("in_volumeDims", volumeDims);
    const medvis::BrickGrid& level = *textures.BrickLevel;
    const float brickCount[3] = { static_cast<float>(level.Dims[0]),
      static_cast<float>(level.Dims[1]), static_cast<float>(level.Dims[2]) };
    program->SetUniform3f("in_brickCount", brickCount);
    program->SetUniformf("in_brickSize", static_cast<float>(level.BrickSize));
  }
  if (r.Proxy)
  {
    program->SetUniformi("in_proxyFallback", r.ProxyFallback ? 1 : 0);
  }
  if (r.Cropping)
  {
    float cropLo[3], cropHi[3];
    ToFloat3(r.Geo.Crop.Lo, cropLo);
    ToFloat3(r.Geo.Crop.Hi, cropHi);
    program->SetUniform3f("in_cropLo", cropLo);
    program->SetUniform3f("in_cropHi", cropHi);
    program->SetUniformi("in_cropFlags", r.Geo.Crop.Flags);
  }
  if (r.Slice)
  {
    const float slice[4] = { static_cast<float>(r.Geo.SlicePlane.x),
      static_cast<float>(r.Geo.SlicePlane.y), static_cast<float>(r.Geo.SlicePlane.z),
      static_cast<float>(r.Geo.SlicePlane.w) };
    program->SetUniform4f("in_slicePlane", slice);
  }
  if (r.Masked)
  {
    // Texture position -> mask index (vtkMedVisMask.h): m = (p * dims - 0.5) * IndexScale.
    const medvis::MaskSetUp& mask = r.In.Mask;
    float scale[3], offset[3];
    for (int a = 0; a < 3; ++a)
    {
      scale[a] = static_cast<float>(dims[a] * mask.IndexScale[a]);
      offset[a] = static_cast<float>(-0.5 * mask.IndexScale[a]);
    }
    program->SetUniform3f("in_maskScale", scale);
    program->SetUniform3f("in_maskOffset", offset);
    const float maskDims[3] = { static_cast<float>(mask.Dims[0]), static_cast<float>(mask.Dims[1]),
      static_cast<float>(mask.Dims[2]) };
    program->SetUniform3f("in_maskDims", maskDims);
    program->SetUniformf("in_maskBlend", static_cast<float>(mask.BlendFactor));
    if (mask.Labels)
    {
      program->SetUniformi("in_labelRows", mask.Rows);
    }
    // (Several components: the scale of the component the labels mix into, vtkMedVisMask.h.)
    const medvis::Components& comp = r.In.Comp;
    const bool several = r.In.Components > 1;
    medvis::SetLabelExtras(program, mask, textures,
      several ? comp.GradientScale[comp.Independent ? 0 : comp.Count - 1]
              : (textures.TableDomain[1] - textures.TableDomain[0]) / width,
      several ? comp.DirectColor : r.In.TwoD);
  }

  glm::mat4 ndcToTexture(r.Geo.NdcToTexture);
  program->SetUniformMatrix4x4("in_ndcToTexture", &ndcToTexture[0][0]);
  glm::mat3 texToWorldF(texToWorldLinear);
  program->SetUniformMatrix3x3("in_textureToWorldLinear", &texToWorldF[0][0]);
  float boxMin[3], boxMax[3];
  ToFloat3(frames.TextureBoxMin, boxMin);
  ToFloat3(frames.TextureBoxMax, boxMax);
  program->SetUniform3f("in_boxMin", boxMin);
  program->SetUniform3f("in_boxMax", boxMax);
  if (r.GhostFaces)
  {
    glm::dvec3 lower, upper; // the box's cut faces (medvis_raycast_pieces.glsl)
    medvis::HasCutFaces(frames, &lower, &upper);
    float lo[3], hi[3];
    ToFloat3(lower, lo);
    ToFloat3(upper, hi);
    program->SetUniform3f("in_ghostLo", lo);
    program->SetUniform3f("in_ghostHi", hi);
  }
  const int* vp = r.Geo.Viewport;
  const float viewport[4] = { static_cast<float>(vp[2]), static_cast<float>(vp[3]),
    static_cast<float>(vp[0]), static_cast<float>(vp[1]) };
  program->SetUniform4f("in_viewport", viewport);
  program->SetUniformf("in_stepWorld", static_cast<float>(r.Res.Step));
  if (r.GlobalLattice)
  {
    program->SetUniformf("in_latticeEyeS", static_cast<float>(r.Geo.EyeS));
  }
  program->SetUniformi("in_maxSteps", r.MaxSteps);
  program->SetUniformf("in_invUnitDistance",
    static_cast<float>(1.0 / std::max(1e-12, property->GetScalarOpacityUnitDistance(0))));
  // Window: sample -> t in [0, 1] over the window, computed in double.
  const float valueToT[3] = { static_cast<float>(textures.Encoding.Scale),
    static_cast<float>(textures.Encoding.Offset - window[0]), static_cast<float>(1.0 / width) };
  program->SetUniform3f("in_valueToT", valueToT);
  // Texel centres of the table: t = 0 -> first entry, t = 1 -> last entry.
  const float tableMap[2] = { static_cast<float>((TableSize - 1.0) / TableSize),
    static_cast<float>(0.5 / TableSize) };
  program->SetUniform2f("in_tableMap", tableMap);
  program->SetUniformf(
    "in_ertThreshold", static_cast<float>(mapper->GetEarlyRayTerminationThreshold()));
  const int blend = r.In.BlendMode;
  if (blend == vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND ||
    blend == vtkVolumeMapper::MINIMUM_INTENSITY_BLEND)
  {
    // Where the table's flat end at the top (MIP) or bottom (MinIP) starts.
    const bool mip = blend == vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND;
    program->SetUniformf("in_saturation", static_cast<float>(textures.TableFlat[mip ? 1 : 0]));
  }
  if (r.Average)
  {
    // The averaged range, in the same window-normalised units as t.
    const double* avg = mapper->GetAverageIPScalarRange();
    const float avgRange[2] = { static_cast<float>((avg[0] - window[0]) / width),
      static_cast<float>((avg[1] - window[0]) / width) };
    program->SetUniform2f("in_averageRange", avgRange);
  }
  if (r.Classification.HasOverrides)
  {
    float below[4], above[4], belowMask[4], aboveMask[4];
    for (int i = 0; i < 4; ++i)
    {
      below[i] = static_cast<float>(r.Classification.Below[i]);
      above[i] = static_cast<float>(r.Classification.Above[i]);
      belowMask[i] = static_cast<float>(r.Classification.BelowMask[i]);
      aboveMask[i] = static_cast<float>(r.Classification.AboveMask[i]);
    }
    program->SetUniform4f("in_belowValue", below);
    program->SetUniform4f("in_aboveValue", above);
    program->SetUniform4f("in_belowMask", belowMask);
    program->SetUniform4f("in_aboveMask", aboveMask);
  }
  if (r.In.Components > 1)
  {
    SetComponentUniforms(program, r, textures, mapper);
  }
}

#include "Private/vtkMedVisShading.h"

#include "vtkCamera.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkMatrix4x4.h"
#include "vtkRenderer.h"
#include "vtkVolumeProperty.h"

#include <cmath>

namespace medvis
{
//------------------------------------------------------------------------------
glm::dmat3 IndexGradientToWorld(const glm::dmat4& indexToWorld)
{
  return glm::transpose(glm::inverse(glm::dmat3(indexToWorld)));
}

//------------------------------------------------------------------------------
namespace
{
glm::dvec3 ToVec(const double v[3])
{
  return glm::dvec3(v[0], v[1], v[2]);
}

glm::dvec3 TransformPoint(vtkMatrix4x4* m, const glm::dvec3& p)
{
  double in[4] = { p.x, p.y, p.z, 1.0 }, out[4];
  m->MultiplyPoint(in, out);
  return glm::dvec3(out[0], out[1], out[2]) / (out[3] != 0.0 ? out[3] : 1.0);
}
}

//------------------------------------------------------------------------------
void SetUpLighting(
  vtkVolumeProperty* property, vtkRenderer* renderer, vtkLightCollection* lights, Lighting& out)
{
  out = Lighting();
  out.Shade = property->GetShade(0) != 0;
  out.Ambient = property->GetAmbient(0);
  out.Diffuse = property->GetDiffuse(0);
  out.Specular = property->GetSpecular(0);
  out.SpecularPower = property->GetSpecularPower(0);
  out.TwoSided = renderer ? renderer->GetTwoSidedLighting() != 0 : true;
  vtkCamera* camera = renderer ? renderer->GetActiveCamera() : nullptr;
  vtkLightCollection* collection = lights ? lights : (renderer ? renderer->GetLights() : nullptr);
  if (collection)
  {
    vtkCollectionSimpleIterator it;
    collection->InitTraversal(it);
    while (vtkLight* light = collection->GetNextLight(it))
    {
      if (!light->GetSwitch())
      {
        continue;
      }
      Light l;
      const double intensity = light->GetIntensity();
      l.Diffuse = intensity * ToVec(light->GetDiffuseColor());
      l.Specular = intensity * ToVec(light->GetSpecularColor());
      l.Headlight = light->GetLightType() == VTK_LIGHT_TYPE_HEADLIGHT;
      l.Positional = !l.Headlight && light->GetPositional() != 0;
      glm::dvec3 position = ToVec(light->GetPosition());
      glm::dvec3 focal = ToVec(light->GetFocalPoint());
      if (light->GetLightType() == VTK_LIGHT_TYPE_CAMERA_LIGHT && camera)
      {
        // What vtkRenderer does at render time: camera coordinates -> world.
        vtkMatrix4x4* toWorld = camera->GetCameraLightTransformMatrix();
        position = TransformPoint(toWorld, position);
        focal = TransformPoint(toWorld, focal);
      }
      else if (!l.Headlight)
      {
        position = ToVec(light->GetTransformedPosition());
        focal = ToVec(light->GetTransformedFocalPoint());
      }
      l.Position = position;
      const glm::dvec3 axis = focal - position;
      l.Direction = glm::length(axis) > 0.0 ? glm::normalize(axis) : glm::dvec3(0.0, 0.0, -1.0);
      l.Attenuation = ToVec(light->GetAttenuationValues());
      l.ConeAngle = light->GetConeAngle();
      l.Exponent = light->GetExponent();
      out.Lights.push_back(l);
    }
  }
  if (out.Lights.empty() && !lights && renderer && renderer->GetAutomaticLightCreation())
  {
    Light headlight;
    headlight.Headlight = true;
    headlight.Automatic = true;
    out.Lights.push_back(headlight);
  }
}

//------------------------------------------------------------------------------
glm::dvec3 Shade(const Lighting& lighting, const glm::dvec3& c, const glm::dvec3& n,
  const glm::dvec3& x, const glm::dvec3& toEye)
{
  glm::dvec3 diffuse(0.0), specular(0.0);
  auto positive = [&](double d) { return lighting.TwoSided ? std::abs(d) : std::max(d, 0.0); };
  for (const Light& light : lighting.Lights)
  {
    glm::dvec3 l;
    double attenuation = 1.0;
    if (light.Headlight)
    {
      l = toEye;
    }
    else if (!light.Positional)
    {
      l = -light.Direction;
    }
    else
    {
      const glm::dvec3 toLight = light.Position - x;
      const double distance = glm::length(toLight);
      l = distance > 0.0 ? toLight / distance : -light.Direction;
      const double denominator = light.Attenuation.x + light.Attenuation.y * distance +
        light.Attenuation.z * distance * distance;
      attenuation = denominator > 0.0 ? 1.0 / denominator : 0.0;
      if (light.ConeAngle <= 90.0)
      {
        const double coneDot = glm::dot(-l, light.Direction);
        attenuation = coneDot >= std::cos(light.ConeAngle * 3.14159265358979323846 / 180.0)
          ? attenuation * std::pow(coneDot, light.Exponent)
          : 0.0;
      }
    }
    if (attenuation <= 0.0)
    {
      continue;
    }
    const double nDotL = glm::dot(n, l);
    diffuse += attenuation * positive(nDotL) * light.Diffuse;
    if (!lighting.TwoSided && nDotL <= 0.0)
    {
      continue;
    }
    const glm::dvec3 half = l + toEye;
    const double halfLength = glm::length(half);
    if (halfLength > 0.0)
    {
      const double nDotH = positive(glm::dot(n, half / halfLength));
      if (nDotH > 0.0)
      {
        specular += attenuation * std::pow(nDotH, lighting.SpecularPower) * light.Specular;
      }
    }
  }
  const glm::dvec3 shaded =
    lighting.Ambient * c + lighting.Diffuse * diffuse * c + lighting.Specular * specular;
  return glm::clamp(shaded, glm::dvec3(0.0), glm::dvec3(1.0));
}
}

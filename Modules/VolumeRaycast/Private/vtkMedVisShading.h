/**
 * @file   vtkMedVisShading.h
 * @brief  The one definition of the on-the-fly gradient and of the lighting model, shared by
 *         vtkMedVisReferenceRaycaster, vtkMedVisGradientHistogram and (repeated in GLSL) the
 *         mapper. Double precision, CPU side.
 *
 * GRADIENT. F is the interpolated field (trilinear, or nearest) in index space, clamped to the
 * data box [0, dim-1]^3 as a CLAMP_TO_EDGE texture is. At an index point p, per index axis a:
 *     p+ = p with p_a -> min(p_a + 1, dim_a - 1),   p- = p with p_a -> max(p_a - 1, 0)
 *     d_a = (F(p+) - F(p-)) / (p+_a - p-_a)            (0 when dim_a == 1)
 * i.e. the central difference over +-1 voxel, one-sided (over the part that stays inside) at the
 * box faces, so that a linear field has its exact gradient everywhere, faces included.
 * d is the gradient in index units (value per voxel). The world gradient is
 *     g_world = G d,   G = (L^-1)^T,   L = the linear part of IndexToWorld
 *                                        = VolumeMatrix * Direction * diag(Spacing)
 * (gradients are covectors). For the vtkImageData alone (data frame), L = Direction *
 * diag(Spacing) and, the direction matrix being a rotation, g_data = Direction * (d / Spacing).
 * |g_world| is in scalar units per world unit (per mm for medical data). On the GPU the same is
 * six texture fetches at texture coordinates p+-e_a, clamped to the texel centres of the faces,
 * and the same G as a uniform.
 *
 * LIGHTING (vtkVolumeProperty Shade, Ambient Ka, Diffuse Kd, Specular Ks, SpecularPower p; the
 * renderer's lights, world coordinates). With n = -g/|g| (the outward normal of bright objects;
 * n = 0 where g = 0), v the unit vector from the sample towards the eye along the ray, c the
 * sample colour (not premultiplied):
 *     c' = clamp( Ka c + sum_i att_i ( Kd D_i (n.l_i)+ c + Ks S_i ((n.h_i)+)^p ), 0, 1 )
 * D_i, S_i = light intensity * diffuse / specular colour; h_i = normalize(l_i + v);
 * (x)+ = |x| with the renderer's TwoSidedLighting (VTK's default), max(x, 0) otherwise; the
 * specular term of a light is 0 when one-sided and n.l_i <= 0.
 *  - headlight (VTK_LIGHT_TYPE_HEADLIGHT): l = v, a light at the eye shining along each ray;
 *  - camera lights: position and focal point through the camera's light transform;
 *  - scene lights: their transformed position / focal point; directional: l = normalize(p - f);
 *  - positional: l = normalize(p - x), att = 1 / (a0 + a1 d + a2 d^2), and a spot when
 *    ConeAngle <= 90: att *= (cos theta)^Exponent inside the cone, 0 outside.
 * No light switched on and AutomaticLightCreation on: one white headlight of intensity 1 (what
 * vtkRenderer creates at its first render).
 *
 * What this matches in VTK 9.1's GPU mapper (vtkVolumeShaderComposer.h, read from the 9.1
 * sources and Debian's libvtkRenderingVolumeOpenGL2-9.1.so): with its default single headlight
 * of intensity 1 ("lighting complexity 1") and a perspective camera it computes exactly the
 * formula above: l = v = towards the camera, ambient Ka c (the light's ambient colour ignored),
 * diffuse and specular with |n.l|, |n.h| under two-sided lighting, no specular tint by c, and the
 * shaded colour clamped to [0, 1] per sample; its gradient is the same central difference
 * (in texture space, divided by the spacing; no direction matrix).
 * Deliberate differences: (1) with other lights (complexity 2/3) VTK 9.1 uses
 * Ka * sum(light ambient colours) (black by default: no ambient at all) instead of Ka c, keeps
 * only the last light's specular term, builds its view vector from -g_dataPos (a sign bug) and
 * mixes "from the light" and "to the eye" in its half vector: we use the plain Blinn-Phong
 * sum above. (2) One-sided lighting: VTK's headlight path tests n.l with n = +g (lighting the
 * faces that look away from the light) while its other paths use -g; we use -g throughout.
 * (3) VTK's headlight under a parallel camera points from each ray's entry to the camera
 * position; ours shines along the rays (the two agree as the camera moves away).
 * (4) Gradient opacity: VTK 9.1 looks its function up at |(F+ - F-) avgSpacing / (2 spacing)|,
 * i.e. per average voxel spacing, clamped to [0, 0.25 * scalar range]; we use |g_world| (per
 * world unit, not clamped). The two agree for unit spacing and magnitudes below the clamp.
 */
#ifndef vtkMedVisShading_h
#define vtkMedVisShading_h

#include <glm/glm.hpp>

#include <algorithm>
#include <vector>

class vtkLightCollection;
class vtkRenderer;
class vtkVolumeProperty;

namespace medvis
{
/** G = (L^-1)^T for L the linear part of `indexToWorld`: index gradient -> world gradient. */
glm::dmat3 IndexGradientToWorld(const glm::dmat4& indexToWorld);

/**
 * The index-space gradient d of the field `sample` (a callable double(const glm::dvec3&)) at
 * index point p of a box of `dims` samples, as defined in the file doc.
 */
template <typename SampleFunction>
glm::dvec3 IndexGradient(const SampleFunction& sample, const glm::dvec3& p, const glm::ivec3& dims)
{
  glm::dvec3 d(0.0);
  for (int a = 0; a < 3; ++a)
  {
    if (dims[a] < 2)
    {
      continue;
    }
    const double last = dims[a] - 1;
    const double x = std::min(last, std::max(0.0, p[a]));
    glm::dvec3 plus = p, minus = p;
    plus[a] = std::min(last, x + 1.0);
    minus[a] = std::max(0.0, x - 1.0);
    d[a] = (sample(plus) - sample(minus)) / (plus[a] - minus[a]);
  }
  return d;
}

/** One switched-on light, placed in world coordinates. */
struct Light
{
  bool Headlight = false;
  bool Automatic = false; // the headlight vtkRenderer would create (no light switched on)
  bool Positional = false;
  glm::dvec3 Diffuse{ 1.0 };  // intensity * diffuse colour
  glm::dvec3 Specular{ 1.0 }; // intensity * specular colour
  glm::dvec3 Position{ 0.0 };
  glm::dvec3 Direction{ 0.0, 0.0, -1.0 }; // unit, from the light towards its focal point
  glm::dvec3 Attenuation{ 1.0, 0.0, 0.0 };
  double ConeAngle = 30.0; // degrees
  double Exponent = 1.0;
};

/** The material and lights of one render. */
struct Lighting
{
  bool Shade = false;
  double Ambient = 0.1;
  double Diffuse = 0.7;
  double Specular = 0.2;
  double SpecularPower = 10.0;
  bool TwoSided = true;
  std::vector<Light> Lights;
};

/**
 * Reads the property's component-0 shading parameters and the lights: `lights` when not
 * nullptr, else the renderer's (with the automatic headlight as documented), placed with the
 * renderer's active camera.
 */
void SetUpLighting(
  vtkVolumeProperty* property, vtkRenderer* renderer, vtkLightCollection* lights, Lighting& out);

/**
 * The shaded colour (formula in the file doc) of colour c with unit normal n (or 0) at world
 * point x, `toEye` the unit vector from x towards the eye along the ray.
 */
glm::dvec3 Shade(const Lighting& lighting, const glm::dvec3& c, const glm::dvec3& n,
  const glm::dvec3& x, const glm::dvec3& toEye);
}

#endif

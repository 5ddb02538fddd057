// medvis_raycast_shading.glsl: what needs the data's gradient. On-the-fly gradients
// (gradientAt), the gradient-opacity factor (gradientOpacity), and the lighting model (shade)
// with the lights' and the material's uniforms. Composite and isosurface blending use them.
// Joined into medvis_raycast_fs.glsl at its tag MEDVIS::Shading.

// Input 0 is shaded: the lights are on (MEDVIS_SHADE) and not for overlays alone
// (MEDVIS_MAIN_UNSHADED: several inputs where only overlays shade, vtkMedVisOverlays.h).
#if defined(MEDVIS_SHADE) && !defined(MEDVIS_MAIN_UNSHADED)
#define MEDVIS_MAIN_SHADE 1
#endif

#if defined(MEDVIS_MAIN_SHADE) || defined(MEDVIS_GRADIENT_OPACITY) || defined(MEDVIS_BLEND_IsoSurface) || defined(MEDVIS_TF2D) || defined(MEDVIS_COMPONENT_GO) || defined(MEDVIS_LABEL_GO)
#define MEDVIS_GRADIENT 1
// On-the-fly gradients (no gradient volume): central differences of the interpolated field one
// voxel away along each index axis, in data units per world unit (vtkMedVisShading.h defines
// them; the reference raycaster computes the same in double).
uniform vec3 in_texelSize;           // one voxel along each axis, in texture units
uniform vec3 in_gradientMin;         // texel centres of the texture's first and last voxels (a
uniform vec3 in_gradientMax;         // piece's ghosts included; in_boxMin/Max may lie inside)
uniform mat3 in_indexToWorldNormal;  // index-space gradient -> world-space gradient
uniform float in_valueScale;         // texture sample -> data value (without the offset)

// World-space gradient of the data value at texture position p: per axis, the difference over
// +-1 voxel (+-s at a coarser brick level) divided by the distance actually spanned, the outer point clamped to the texture's outer texel
// centres (one-sided at the faces, so a linear field has its exact gradient everywhere).
vec3 gradientAt(vec3 p)
{
  vec3 g;
  // Bricks drawn at a coarser level s (over the budget, medvis_raycast_atlas.glsl) difference
  // over s voxels, their own spacing; 1 everywhere else (the same operations as without).
  vec3 h = in_texelSize * sampleLevel(p);
  for (int a = 0; a < 3; ++a)
  {
    vec3 plus = p;
    vec3 minus = p;
    plus[a] = min(p[a] + h[a], in_gradientMax[a]);
    minus[a] = max(p[a] - h[a], in_gradientMin[a]);
    float span = (plus[a] - minus[a]) / in_texelSize[a]; // in voxels
    g[a] = span > 0.0
      ? (sampleVolume(plus).r - sampleVolume(minus).r) / span
      : 0.0;
  }
  g = in_indexToWorldNormal * (in_valueScale * g);
  // A NaN neighbour (float data) gives no usable direction: shade as flat.
  return any(isnan(g)) ? vec3(0.0) : g;
}
#endif

#ifdef MEDVIS_GRADIENT_OPACITY
uniform sampler1D in_gradientOpacity; // opacity factor over |gradient| in [0, in_gradientRange]
uniform float in_gradientRange;
uniform float in_gradientScale;       // functions' range / window width: |g| in function units

// The gradient-opacity function's factor for gradient g.
float gradientOpacity(vec3 g)
{
  return texture(in_gradientOpacity,
    clamp(length(g) * in_gradientScale / in_gradientRange, 0.0, 1.0)).r;
}
#endif

#ifdef MEDVIS_SHADE
// VTK's lights in world coordinates: direction towards the light (directional lights), position
// (positional lights), colours already multiplied by the intensity; the property's material.
uniform vec3 in_lightToward[MEDVIS_LIGHTS];
uniform vec3 in_lightPosition[MEDVIS_LIGHTS];
uniform vec3 in_lightAttenuation[MEDVIS_LIGHTS];
// cos(cone angle) (MEDVIS_LIGHT_NO_CONE: no cone), exponent, kind (MEDVIS_LIGHT_DIRECTIONAL,
// _POSITIONAL, _HEADLIGHT: the C++ definitions, injected)
uniform vec3 in_lightConeExponentPositional[MEDVIS_LIGHTS];
uniform vec3 in_lightDiffuse[MEDVIS_LIGHTS];
uniform vec3 in_lightSpecular[MEDVIS_LIGHTS];
uniform vec4 in_material;            // ambient, diffuse, specular, specular power
uniform int in_twoSidedLighting;
uniform mat4 in_textureToWorld;      // sample position for positional lights and the view vector

// The lighting model of vtkMedVisShading.h: Blinn-Phong summed over the renderer's lights,
//   clamp(Ka c + sum att (Kd D (n.l)+ c + Ks S ((n.h)+)^p), 0, 1), n = -g/|g|,
// (x)+ = |x| with two-sided lighting (VTK's default), max(x, 0) otherwise; a headlight shines
// along each ray. With VTK's default headlight this is what VTK's own mapper computes.
// `toEye` points from the sample to the eye.
// A light's kind (a whole number sent as a float) is `code`.
#define MEDVIS_LIGHT_IS(kind, code) (abs((kind) - float(code)) < 0.5)

// shadeWith: the same with a material of its own (multi-component data: each component's).
vec3 shadeWith(vec4 material, vec3 rgb, vec3 gradient, vec3 p, vec3 toEye)
{
  float len = length(gradient);
  vec3 n = len > 0.0 ? -gradient / len : vec3(0.0);
  vec3 posWorld = (in_textureToWorld * vec4(p, 1.0)).xyz;
  vec3 diffuse = vec3(0.0);
  vec3 specular = vec3(0.0);
  for (int i = 0; i < MEDVIS_LIGHTS; ++i)
  {
    float kind = in_lightConeExponentPositional[i].z;
    vec3 l = MEDVIS_LIGHT_IS(kind, MEDVIS_LIGHT_HEADLIGHT) ? toEye : in_lightToward[i];
    float attenuation = 1.0;
    if (MEDVIS_LIGHT_IS(kind, MEDVIS_LIGHT_POSITIONAL))
    {
      vec3 d = in_lightPosition[i] - posWorld;
      float dist = length(d);
      vec3 lp = dist > 0.0 ? d / dist : l;
      vec3 att = in_lightAttenuation[i];
      attenuation = 1.0 / max(1e-20, att.x + att.y * dist + att.z * dist * dist);
      // Spot light: inside the cone (cos of the angle between the light's axis and the sample);
      // a cosine is at least -1, the no-cone marker below it.
      if (in_lightConeExponentPositional[i].x >= -1.0)
      {
        float coneDot = dot(-lp, -l);
        attenuation *= coneDot >= in_lightConeExponentPositional[i].x
          ? pow(max(coneDot, 0.0), in_lightConeExponentPositional[i].y)
          : 0.0;
      }
      l = lp;
    }
    float nDotL = dot(n, l);
    vec3 h = normalize(l + toEye);
    float nDotH = dot(n, h);
    bool lit = true;
    if (in_twoSidedLighting != 0)
    {
      nDotL = abs(nDotL);
      nDotH = abs(nDotH);
    }
    else
    {
      lit = nDotL > 0.0;
    }
    diffuse += attenuation * max(nDotL, 0.0) * in_lightDiffuse[i];
    specular += (lit && nDotH > 0.0)
      ? attenuation * pow(nDotH, material.w) * in_lightSpecular[i]
      : vec3(0.0);
  }
  return clamp(material.x * rgb + material.y * diffuse * rgb + material.z * specular, 0.0, 1.0);
}

vec3 shade(vec3 rgb, vec3 gradient, vec3 p, vec3 toEye)
{
  return shadeWith(in_material, rgb, gradient, p, toEye);
}
#endif

//VTK::System::Dec
// medvis_raycast_fs.glsl: the ray loop of vtkMedVisRaycastMapper.
//
// One fragment = one ray. The ray is built in texture space (the 3D texture's [0,1]^3 frame)
// from this pixel's NDC position on the near and far planes, clipped analytically to the data
// box, to the near plane (a camera inside the volume starts on it), and to the opaque scene
// depth; then sampled at a constant world-space step. The mapper compiles one variant per
// feature set (MEDVIS_* defines below), so a scene runs no code for features it does not use.
//MEDVIS::Defines

//VTK::Output::Dec

in vec2 texCoord; // [0,1] across the viewport (the quad spans it)

uniform sampler3D in_volume;   // scalars, one channel, in their native precision
uniform sampler1D in_table;    // RGBA over the functions' range, t in [0,1] end to end
uniform mat4 in_ndcToTexture;  // NDC -> texture space, composed in double on the CPU
uniform mat3 in_textureToWorldLinear; // texture-space vector -> world-space vector
uniform vec3 in_boxMin;        // data box in texture space (texel centres of the first...
uniform vec3 in_boxMax;        // ...and last voxels)
uniform vec4 in_viewport;      // x, y, width, height of the renderer's viewport in pixels
uniform float in_stepWorld;    // sample distance, world units
uniform int in_maxSteps;       // bound on the loop, from the box diagonal and the step
uniform float in_invUnitDistance; // 1 / ScalarOpacityUnitDistance, per world unit
uniform vec3 in_valueToT;      // (Scale, Offset - lo, 1/(hi - lo)): sample -> window-normalised t
uniform vec2 in_tableMap;      // t -> table coordinate on texel centres
uniform float in_ertThreshold; // early ray termination opacity

#ifdef MEDVIS_BRICKS
// Empty-space skipping. Each texel of in_bricks holds the (min, max) sample value, in the volume
// texture's own units, of the voxels a trilinear (or nearest) sample inside one brick of
// in_brickSize^3 voxels can read, plus a one-voxel margin. Built once per volume upload; what a
// brick means for the picture is decided per frame from the window and the transfer function.
uniform sampler3D in_bricks;
uniform vec3 in_volumeDims;    // voxels along each axis
uniform vec3 in_brickCount;    // bricks along each axis
uniform float in_brickSize;    // voxels per brick edge
#if defined(MEDVIS_BLEND_Composite) || defined(MEDVIS_BLEND_Additive)
// prefix[k] = number of table entries 0..k whose opacity is not zero: a range of entries is all
// transparent when the difference of two prefix values is zero (exact, window-independent).
uniform sampler1D in_visiblePrefix;
#define MEDVIS_TABLE_LAST 4095
#endif
#endif
#if defined(MEDVIS_SHADE) || defined(MEDVIS_GRADIENT_OPACITY) || defined(MEDVIS_BLEND_IsoSurface) || defined(MEDVIS_TF2D)
#define MEDVIS_GRADIENT 1
// On-the-fly gradients (no gradient volume): central differences of the interpolated field one
// voxel away along each index axis, in data units per world unit (vtkMedVisShading.h defines
// them; the reference raycaster computes the same in double).
uniform vec3 in_texelSize;           // one voxel along each axis, in texture units
uniform mat3 in_indexToWorldNormal;  // index-space gradient -> world-space gradient
uniform float in_valueScale;         // texture sample -> data value (without the offset)
#endif
#ifdef MEDVIS_SHADE
// VTK's lights in world coordinates: direction towards the light (directional lights), position
// (positional lights), colours already multiplied by the intensity; the property's material.
uniform vec3 in_lightToward[MEDVIS_LIGHTS];
uniform vec3 in_lightPosition[MEDVIS_LIGHTS];
uniform vec3 in_lightAttenuation[MEDVIS_LIGHTS];
// cos(cone angle) (-2: no cone), exponent, kind (0 directional, 1 positional, 2 headlight)
uniform vec3 in_lightConeExponentPositional[MEDVIS_LIGHTS];
uniform vec3 in_lightDiffuse[MEDVIS_LIGHTS];
uniform vec3 in_lightSpecular[MEDVIS_LIGHTS];
uniform vec4 in_material;            // ambient, diffuse, specular, specular power
uniform int in_twoSidedLighting;
uniform mat4 in_textureToWorld;      // sample position for positional lights and the view vector
#endif
#ifdef MEDVIS_CUT_FACES
// Cut faces shaded with the clip plane's normal: samples within in_cutFace.x voxels (index
// units along the ray) after a segment's start on a plane.
uniform vec2 in_cutFace;             // thickness in voxels, unused
uniform vec3 in_cutDims;             // voxels per texture unit along each axis
uniform mat3 in_textureToWorldNormal; // texture-space plane normal -> world-space normal
#endif
#ifdef MEDVIS_GRADIENT_OPACITY
uniform sampler1D in_gradientOpacity; // opacity factor over |gradient| in [0, in_gradientRange]
uniform float in_gradientRange;
uniform float in_gradientScale;       // functions' range / window width: |g| in function units
#endif
#ifdef MEDVIS_TF2D
// 2D transfer function over (value, |gradient|): x = t over the window (or the data's range),
// y = |g| / in_tf2dGradientMax, texel centres, bilinear, clamped (vtkMedVisReferenceRaycaster).
uniform sampler2D in_tf2d;
uniform float in_tf2dGradientMax;
uniform vec4 in_tf2dMap; // (x scale, y scale, x offset, y offset): [0,1]^2 -> texel centres
#endif
#ifdef MEDVIS_BLEND_DRR
// Digitally reconstructed radiograph: mu = muWater * max(0, 1 + HU / 1000) per world unit, with
// a window set only values >= lo attenuating and values above hi attenuating as hi.
uniform vec4 in_drr; // muWater, lo, hi (data values), 1 when a window is set
#endif
#ifdef MEDVIS_BLEND_IsoSurface
uniform float in_isoT[MEDVIS_ISO_COUNT]; // the property's iso values, window-normalised
uniform mat4 in_textureToNdc;            // hit point -> depth written for the opaque pass
#endif
#ifdef MEDVIS_SCENE_DEPTH
uniform sampler2D in_sceneDepth; // window depth of the opaque geometry drawn before us
#endif
#ifdef MEDVIS_WINDOW_OVERRIDES
uniform vec4 in_belowValue; // colour and opacity for t < 0 ...
uniform vec4 in_aboveValue; // ... and for t > 1
uniform vec4 in_belowMask;  // 1 where the override replaces the table's end value
uniform vec4 in_aboveMask;
#endif
#ifdef MEDVIS_BLEND_AverageIntensity
uniform vec2 in_averageRange; // AverageIPScalarRange in t units
#endif
#if defined(MEDVIS_CLIP_KEEP) || defined(MEDVIS_CLIP_CUTAWAY)
// Clip planes in texture space, one RGBA32F texel (n.xyz, d) per plane, side n.u + d >= 0, laid
// out row by row MEDVIS_PLANE_ROW wide. The count is a uniform: moving, adding or removing a
// plane re-uploads this small texture and never rebuilds the shader.
uniform sampler2D in_planes;
uniform int in_planeCount;
// MEDVIS_PLANE_ROW (a power of two: row and column by mask and shift, no division) and
// MEDVIS_PLANE_ROW_SHIFT come from the C++ definition (Private/vtkMedVisShaderSource.h).

// Interval [a, b] of the ray parameter where every plane's side holds (the planes' convex
// region), computed once per ray: the loops below then march only over visible segments, and
// the first sample of a segment lies exactly on its cut face.
vec2 intersectPlanes(vec3 origin, vec3 dir)
{
  float a = -3.4e38;
  float b = 3.4e38;
  for (int i = 0; i < in_planeCount; ++i)
  {
    vec4 p = texelFetch(in_planes, ivec2(i & (MEDVIS_PLANE_ROW - 1), i >> MEDVIS_PLANE_ROW_SHIFT), 0);
    float num = dot(p.xyz, origin) + p.w;
    float den = dot(p.xyz, dir);
    // Selects rather than branches: a software rasteriser runs every branch of a SIMD group
    // anyway. den == 0 (parallel) gives t = +-Inf or NaN, which no select below keeps; a parallel
    // line outside the plane misses the region (a = +big).
    float t = -num / den;
    a = den > 0.0 ? max(a, t) : a;
    b = den < 0.0 ? min(b, t) : b;
    a = (den == 0.0 && num < 0.0) ? 3.4e38 : a;
  }
  return vec2(a, b);
}
#endif

// NaN samples (float data only: integer textures cannot hold NaN) are transparent and ignored
// by the projections; +-Inf classify as above / below the window. The reference raycaster
// follows the same rule.
#ifdef MEDVIS_CHECK_NAN
#define MEDVIS_IS_NAN(t) isnan(t)
#else
#define MEDVIS_IS_NAN(t) false
#endif

// Window-normalised value of the sample at texture position p.
float sampleT(vec3 p)
{
  // data value - lo first, then the division: keeps narrow windows on large values exact.
  return (texture(in_volume, p).r * in_valueToT.x + in_valueToT.y) * in_valueToT.z;
}

// Colour (rgb, not premultiplied) and opacity (per unit distance) of a window-normalised value.
vec4 classify(float t)
{
  vec4 c = texture(in_table, clamp(t, 0.0, 1.0) * in_tableMap.x + in_tableMap.y);
#ifdef MEDVIS_WINDOW_OVERRIDES
  if (t < 0.0)
  {
    c = mix(c, in_belowValue, in_belowMask);
  }
  else if (t > 1.0)
  {
    c = mix(c, in_aboveValue, in_aboveMask);
  }
#endif
  return c;
}

#ifdef MEDVIS_GRADIENT
// World-space gradient of the data value at texture position p: per axis, the difference over
// +-1 voxel divided by the distance actually spanned, the outer point clamped to the face's texel
// centres (one-sided at the faces, so a linear field has its exact gradient everywhere).
vec3 gradientAt(vec3 p)
{
  vec3 g;
  for (int a = 0; a < 3; ++a)
  {
    vec3 plus = p;
    vec3 minus = p;
    plus[a] = min(p[a] + in_texelSize[a], in_boxMax[a]);
    minus[a] = max(p[a] - in_texelSize[a], in_boxMin[a]);
    float span = (plus[a] - minus[a]) / in_texelSize[a]; // in voxels
    g[a] = span > 0.0
      ? (texture(in_volume, plus).r - texture(in_volume, minus).r) / span
      : 0.0;
  }
  g = in_indexToWorldNormal * (in_valueScale * g);
  // A NaN neighbour (float data) gives no usable direction: shade as flat.
  return any(isnan(g)) ? vec3(0.0) : g;
}
#endif

#ifdef MEDVIS_SHADE
// The lighting model of vtkMedVisShading.h: Blinn-Phong summed over the renderer's lights,
//   clamp(Ka c + sum att (Kd D (n.l)+ c + Ks S ((n.h)+)^p), 0, 1), n = -g/|g|,
// (x)+ = |x| with two-sided lighting (VTK's default), max(x, 0) otherwise; a headlight shines
// along each ray. With VTK's default headlight this is what VTK's own mapper computes.
// `toEye` points from the sample to the eye.
vec3 shade(vec3 rgb, vec3 gradient, vec3 p, vec3 toEye)
{
  float len = length(gradient);
  vec3 n = len > 0.0 ? -gradient / len : vec3(0.0);
  vec3 posWorld = (in_textureToWorld * vec4(p, 1.0)).xyz;
  vec3 diffuse = vec3(0.0);
  vec3 specular = vec3(0.0);
  for (int i = 0; i < MEDVIS_LIGHTS; ++i)
  {
    vec3 l = in_lightConeExponentPositional[i].z > 1.5 ? toEye : in_lightToward[i];
    float attenuation = 1.0;
    if (in_lightConeExponentPositional[i].z > 0.5 && in_lightConeExponentPositional[i].z < 1.5)
    {
      vec3 d = in_lightPosition[i] - posWorld;
      float dist = length(d);
      vec3 lp = dist > 0.0 ? d / dist : l;
      vec3 att = in_lightAttenuation[i];
      attenuation = 1.0 / max(1e-20, att.x + att.y * dist + att.z * dist * dist);
      // Spot light: inside the cone (cos of the angle between the light's axis and the sample).
      if (in_lightConeExponentPositional[i].x > -1.0)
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
      ? attenuation * pow(nDotH, in_material.w) * in_lightSpecular[i]
      : vec3(0.0);
  }
  return clamp(in_material.x * rgb + in_material.y * diffuse * rgb + in_material.z * specular,
    0.0, 1.0);
}
#endif

// Point on the pixel's ray at NDC depth z, in texture space.
vec3 unproject(vec2 ndcXY, float ndcZ)
{
  vec4 p = in_ndcToTexture * vec4(ndcXY, ndcZ, 1.0);
  return p.xyz / p.w;
}

// Williams et al. 2005 slab test in texture space. Zero direction components get a huge
// reciprocal of the right sign (GLSL gives no portable signed infinity), which keeps rays
// parallel to a face exact: their slab interval is the whole line or empty, never NaN.
vec2 intersectBox(vec3 origin, vec3 dir)
{
  vec3 sgn = mix(vec3(1.0), vec3(-1.0), lessThan(dir, vec3(0.0)));
  vec3 invDir = sgn / max(abs(dir), vec3(1e-30));
  vec3 t0 = (in_boxMin - origin) * invDir;
  vec3 t1 = (in_boxMax - origin) * invDir;
  vec3 tNear = min(t0, t1);
  vec3 tFar = max(t0, t1);
  return vec2(max(max(tNear.x, tNear.y), tNear.z), min(min(tFar.x, tFar.y), tFar.z));
}


#ifdef MEDVIS_BRICKS
// The ray in volume index coordinates (voxel centres at integers), where bricks are axis-aligned
// boxes [b, b+1] * in_brickSize. Set once per ray by main().
vec3 g_originIndex;
vec3 g_dirIndex;
vec3 g_invDirIndex;

// (min, max) of the brick holding ray parameter s, and the ray parameter where the ray leaves
// that brick. A sample on a brick face belongs to both bricks (their ranges overlap), so the
// brick chosen by floor() is always a valid answer.
vec2 brickAt(float s, out float sExit)
{
  vec3 x = g_originIndex + s * g_dirIndex;
  vec3 b = clamp(floor(x / in_brickSize), vec3(0.0), in_brickCount - 1.0);
  vec3 lo = b * in_brickSize;
  vec3 farFace = mix(lo, lo + in_brickSize, step(0.0, g_dirIndex));
  vec3 tFar = (farFace - g_originIndex) * g_invDirIndex;
  sExit = min(min(tFar.x, tFar.y), tFar.z);
  return texelFetch(in_bricks, ivec3(b), 0).rg;
}

// The brick's value range in window-normalised t (monotonic in the sample value).
vec2 brickRangeT(vec2 minMax)
{
  return (minMax * in_valueToT.x + in_valueToT.y) * in_valueToT.z;
}

#if defined(MEDVIS_BLEND_Composite) || defined(MEDVIS_BLEND_Additive)
// Whether any value in [tr.x, tr.y] can have a non-zero opacity. Conservative by one table entry
// on each side (float rounding of t); an all-NaN brick (min > max) is empty.
bool brickVisible(vec2 tr)
{
  if (!(tr.x <= tr.y))
  {
    return false;
  }
  float x0 = clamp(tr.x, 0.0, 1.0) * float(MEDVIS_TABLE_LAST);
  float x1 = clamp(tr.y, 0.0, 1.0) * float(MEDVIS_TABLE_LAST);
  int i0 = clamp(int(floor(x0)) - 1, 0, MEDVIS_TABLE_LAST);
  int i1 = clamp(int(ceil(x1)) + 1, 0, MEDVIS_TABLE_LAST);
  float before = i0 > 0 ? texelFetch(in_visiblePrefix, i0 - 1, 0).r : 0.0;
  float visible = texelFetch(in_visiblePrefix, i1, 0).r - before;
#ifdef MEDVIS_WINDOW_OVERRIDES
  visible += (tr.x < 0.0 ? in_belowValue.a * in_belowMask.a : 0.0) +
    (tr.y > 1.0 ? in_aboveValue.a * in_aboveMask.a : 0.0);
#endif
  return visible > 0.0;
}
#endif
#endif

// Sample positions of a segment [sStart, sEnd]: index 0 on the entry point, index i >= 1 at
// sStart + (i - 1 + jitter) * ds, clamped to the exit point. Positions come from the index (never
// accumulated), so skipping empty space lands on exactly the samples a full march would take.
float sampleAt(int i, float sStart, float sEnd, float ds, float jitter)
{
  return i <= 0 ? sStart : min(sStart + (float(i) - 1.0 + jitter) * ds, sEnd);
}

// The first sample index whose position lies beyond ray parameter s (at least `atLeast`).
int firstIndexAfter(float s, float sStart, float ds, float jitter, int atLeast)
{
  return max(atLeast, int(floor((s - sStart) / ds + 1.0 - jitter)) + 1);
}

void main()
{
  vec2 ndcXY = texCoord * 2.0 - 1.0;
  // Ray parameter s: 0 on the near plane, 1 on the far plane.
  vec3 origin = unproject(ndcXY, -1.0);
  vec3 dir = unproject(ndcXY, 1.0) - origin;

  vec2 box = intersectBox(origin, dir);
  float sStart = max(box.x, 0.0);
  float sEnd = min(box.y, 1.0);
#ifdef MEDVIS_SCENE_DEPTH
  float depth = texelFetch(in_sceneDepth, ivec2(gl_FragCoord.xy - in_viewport.xy), 0).r;
  if (depth < 1.0)
  {
    vec3 hit = unproject(ndcXY, depth * 2.0 - 1.0);
    sEnd = min(sEnd, dot(hit - origin, dir) / dot(dir, dir));
  }
#endif
  if (!(sEnd > sStart))
  {
    discard;
  }

  // Visible segments of [sStart, sEnd]: one, or two where a cut-away region lies inside it.
  vec2 segments[2];
  int segmentCount = 1;
  segments[0] = vec2(sStart, sEnd);
#if defined(MEDVIS_CLIP_KEEP)
  {
    vec2 region = intersectPlanes(origin, dir);
    segments[0] = vec2(max(sStart, region.x), min(sEnd, region.y));
    if (!(segments[0].y > segments[0].x))
    {
      discard;
    }
  }
#elif defined(MEDVIS_CLIP_CUTAWAY)
  {
    vec2 region = intersectPlanes(origin, dir);
    if (region.x < region.y && region.y > sStart && region.x < sEnd)
    {
      segmentCount = 0;
      if (region.x > sStart)
      {
        segments[segmentCount++] = vec2(sStart, min(sEnd, region.x));
      }
      if (region.y < sEnd)
      {
        segments[segmentCount++] = vec2(max(sStart, region.y), sEnd);
      }
      if (segmentCount == 0)
      {
        discard;
      }
    }
  }
#endif

  // Constant world-space step, whatever the spacing, direction matrix or volume scale.
  float worldPerS = length(in_textureToWorldLinear * dir);
  float ds = in_stepWorld / worldPerS;
#ifdef MEDVIS_SHADE
  // From the sample towards the eye, per ray (the ray's direction in world space).
  vec3 toEye = -normalize(in_textureToWorldLinear * dir);
#endif
#ifdef MEDVIS_JITTER
  // Interleaved gradient noise (Jimenez 2014): neighbouring pixels start their rays at
  // well-spread fractions of a step, so coarse steps give fine noise instead of wood-grain
  // banding. The pattern is fixed per pixel, so re-rendering a still scene does not flicker.
  float jitter = 1.0 - fract(52.9829189 * fract(dot(gl_FragCoord.xy, vec2(0.06711056, 0.00583715))));
#else
  const float jitter = 1.0;
#endif
#ifdef MEDVIS_BRICKS
  g_originIndex = origin * in_volumeDims - 0.5;
  g_dirIndex = dir * in_volumeDims;
  {
    vec3 sgn = mix(vec3(1.0), vec3(-1.0), lessThan(g_dirIndex, vec3(0.0)));
    g_invDirIndex = sgn / max(abs(g_dirIndex), vec3(1e-30));
  }
#endif
  // Each visible segment is marched from its own start, its first sample exactly on the entry
  // (a cut face shows the data on the plane), its last on the exit point.

#if defined(MEDVIS_BLEND_Composite)
  // Trapezoidal rule: each sample stands for half of the intervals on either side, so that the
  // interval lengths add up to the exact thickness whatever the jitter or the segment's length.
  vec4 acc = vec4(0.0);
  float kStep = in_stepWorld * in_invUnitDistance;
  for (int k = 0; k < segmentCount && acc.a <= in_ertThreshold; ++k)
  {
  float sStart = segments[k].x;
  float sEnd = segments[k].y;
  float brickEnd = -3.4e38;
#ifdef MEDVIS_CUT_FACES
  // A segment that starts after the box entry starts on a clip plane: the nearest one's normal,
  // facing the eye, in world space (vtkMedVisReferenceRaycaster does the same).
  bool onCutFace = false;
  vec3 cutNormal = vec3(0.0);
  if (sStart > max(box.x, 0.0) + 1e-6)
  {
    vec3 p0 = origin + sStart * dir;
    float best = 1e-4;
    for (int j = 0; j < in_planeCount; ++j)
    {
      vec4 plane = texelFetch(in_planes, ivec2(j & (MEDVIS_PLANE_ROW - 1), j >> MEDVIS_PLANE_ROW_SHIFT), 0);
      float d = abs(dot(plane.xyz, p0) + plane.w) / max(length(plane.xyz), 1e-30);
      if (d < best)
      {
        best = d;
        cutNormal = normalize(in_textureToWorldNormal * plane.xyz);
        onCutFace = true;
      }
    }
    cutNormal = dot(cutNormal, toEye) < 0.0 ? -cutNormal : cutNormal;
  }
  float indexPerS = length(dir * in_cutDims);
#endif
  for (int i = 0; i <= in_maxSteps; ++i)
  {
    float s = sampleAt(i, sStart, sEnd, ds, jitter);
#ifdef MEDVIS_BRICKS
    if (s > brickEnd)
    {
      float sExit;
      if (!brickVisible(brickRangeT(brickAt(s, sExit))))
      {
        // Every sample inside is transparent: leap to the first sample beyond the brick.
        if (sExit >= sEnd)
        {
          break;
        }
        i = firstIndexAfter(sExit, sStart, ds, jitter, i + 1) - 1;
        continue;
      }
      brickEnd = sExit;
    }
#endif
    vec3 p = origin + s * dir;
    float t = sampleT(p);
#ifdef MEDVIS_TF2D
    vec3 g = gradientAt(p);
    vec4 c = MEDVIS_IS_NAN(t) ? vec4(0.0)
                              : texture(in_tf2d, vec2(t, length(g) / in_tf2dGradientMax) *
                                  in_tf2dMap.xy + in_tf2dMap.zw);
#ifdef MEDVIS_SHADE
    if (c.a > 0.0)
    {
      c.rgb = shade(c.rgb, g, p, toEye);
    }
#endif
#else
    vec4 c = MEDVIS_IS_NAN(t) ? vec4(0.0) : classify(t);
#endif
#if defined(MEDVIS_GRADIENT) && !defined(MEDVIS_TF2D)
    if (c.a > 0.0)
    {
      // The gradient only where the sample is visible at all.
      vec3 g = gradientAt(p);
#ifdef MEDVIS_GRADIENT_OPACITY
      c.a *= texture(in_gradientOpacity,
        clamp(length(g) * in_gradientScale / in_gradientRange, 0.0, 1.0)).r;
#endif
#ifdef MEDVIS_SHADE
#ifdef MEDVIS_CUT_FACES
      // shade() takes a gradient (n = -g / |g|): the plane's normal as one.
      g = (onCutFace && (s - sStart) * indexPerS < in_cutFace.x) ? -cutNormal : g;
#endif
      c.rgb = shade(c.rgb, g, p, toEye);
#endif
    }
#endif
    if (c.a > 0.0)
    {
      float sPrev = sampleAt(i - 1, sStart, sEnd, ds, jitter);
      float sNext = sampleAt(i + 1, sStart, sEnd, ds, jitter);
      float weight = 0.5 * (sNext - sPrev) / ds; // in steps
      // Opacity correction for the interval (VTK's 1-(1-a)^(d/unit)), done here so that
      // changing the step never rebuilds the table.
      float a = c.a >= 1.0 ? 1.0 : 1.0 - pow(1.0 - c.a, kStep * weight);
      acc += (1.0 - acc.a) * vec4(c.rgb * a, a);
      if (acc.a > in_ertThreshold)
      {
        break;
      }
    }
    if (s >= sEnd)
    {
      break;
    }
  }
  }
  gl_FragData[0] = acc;

#elif defined(MEDVIS_BLEND_MaximumIntensity) || defined(MEDVIS_BLEND_MinimumIntensity)
  // The extreme of the window-normalised value (monotonic in the data value), classified once.
  // Samples on the grid and on the exit point itself (a ramp's extreme often sits there).
  // Every value beyond the top (MIP) or bottom (MinIP) of the window classifies the same, so a
  // ray that has found one stops: nothing further can change its pixel.
#ifdef MEDVIS_BLEND_MaximumIntensity
  float extreme = -3.4e38;
#define MEDVIS_TAKE(t) extreme = max(extreme, t)
#define MEDVIS_SATURATED (extreme > 1.0)
  // A brick cannot change the pixel if its maximum does not beat the current one, or if both lie
  // below the window (where every value classifies alike).
#define MEDVIS_BRICK_USELESS(tr) (tr.y <= extreme || (tr.y < 0.0 && extreme < 0.0))
#else
  float extreme = 3.4e38;
#define MEDVIS_TAKE(t) extreme = min(extreme, t)
#define MEDVIS_SATURATED (extreme < 0.0)
#define MEDVIS_BRICK_USELESS(tr) (tr.x >= extreme || (tr.x > 1.0 && extreme > 1.0))
#endif
  bool found = false;
  for (int k = 0; k < segmentCount && !MEDVIS_SATURATED; ++k)
  {
  float sStart = segments[k].x;
  float sEnd = segments[k].y;
  float brickEnd = -3.4e38;
  for (int i = 0; i <= in_maxSteps; ++i)
  {
    float s = sampleAt(i, sStart, sEnd, ds, jitter);
#ifdef MEDVIS_BRICKS
    if (s > brickEnd)
    {
      float sExit;
      vec2 tr = brickRangeT(brickAt(s, sExit));
      // An all-NaN brick (min > max) holds nothing; otherwise only once a value was found.
      if (!(tr.x <= tr.y) || (found && MEDVIS_BRICK_USELESS(tr)))
      {
        if (sExit >= sEnd)
        {
          break;
        }
        i = firstIndexAfter(sExit, sStart, ds, jitter, i + 1) - 1;
        continue;
      }
      brickEnd = sExit;
    }
#endif
    float t = sampleT(origin + s * dir);
    if (!MEDVIS_IS_NAN(t))
    {
      MEDVIS_TAKE(t);
      found = true;
      if (MEDVIS_SATURATED)
      {
        break;
      }
    }
    if (s >= sEnd)
    {
      break;
    }
  }
  }
  if (!found)
  {
    discard;
  }
  vec4 c = classify(extreme);
  gl_FragData[0] = vec4(c.rgb * c.a, c.a);

#elif defined(MEDVIS_BLEND_AverageIntensity)
  // Mean of opacity-weighted intensities over the samples inside AverageIPScalarRange, grey.
  // Samples at sStart + i*ds up to (not including) the exit, as VTK's mapper does; bricks whose
  // range misses AverageIPScalarRange hold no sample that counts.
  float sum = 0.0;
  float count = 0.0;
  for (int k = 0; k < segmentCount; ++k)
  {
  float sStart = segments[k].x;
  float sEnd = segments[k].y;
  float brickEnd = -3.4e38;
  for (int i = 0; i < in_maxSteps; ++i)
  {
    float s = sStart + (float(i) - 1.0 + jitter) * ds;
    s = i == 0 ? sStart : s;
    if (s >= sEnd)
    {
      break;
    }
#ifdef MEDVIS_BRICKS
    if (s > brickEnd)
    {
      float sExit;
      vec2 tr = brickRangeT(brickAt(s, sExit));
      if (!(tr.x <= tr.y) || tr.y < in_averageRange.x || tr.x > in_averageRange.y)
      {
        if (sExit >= sEnd)
        {
          break;
        }
        i = firstIndexAfter(sExit, sStart, ds, jitter, i + 1) - 1;
        continue;
      }
      brickEnd = sExit;
    }
#endif
    float t = sampleT(origin + s * dir);
    if (!MEDVIS_IS_NAN(t) && t >= in_averageRange.x && t <= in_averageRange.y)
    {
      sum += classify(t).a * clamp(t, 0.0, 1.0);
      count += 1.0;
    }
  }
  }
  if (count == 0.0)
  {
    discard;
  }
  gl_FragData[0] = vec4(vec3(clamp(sum / count, 0.0, 1.0)), 1.0);

#elif defined(MEDVIS_BLEND_Additive)
  // Sum of intensities weighted by opacity per unit distance times the interval each sample
  // stands for (up to the next sample or the exit), grey. Transparent bricks add nothing.
  float sum = 0.0;
  float kStep = in_stepWorld * in_invUnitDistance;
  for (int k = 0; k < segmentCount && sum < 1.0; ++k)
  {
  float sStart = segments[k].x;
  float sEnd = segments[k].y;
  float brickEnd = -3.4e38;
  for (int i = 0; i < in_maxSteps; ++i)
  {
    float s = sStart + (float(i) - 1.0 + jitter) * ds;
    s = i == 0 ? sStart : s;
    if (s >= sEnd || sum >= 1.0)
    {
      break;
    }
#ifdef MEDVIS_BRICKS
    if (s > brickEnd)
    {
      float sExit;
      if (!brickVisible(brickRangeT(brickAt(s, sExit))))
      {
        if (sExit >= sEnd)
        {
          break;
        }
        i = firstIndexAfter(sExit, sStart, ds, jitter, i + 1) - 1;
        continue;
      }
      brickEnd = sExit;
    }
#endif
    float t = sampleT(origin + s * dir);
    if (!MEDVIS_IS_NAN(t))
    {
      float sNext = min(i == 0 ? sStart + jitter * ds : s + ds, sEnd);
      sum += classify(t).a * kStep * ((sNext - s) / ds) * clamp(t, 0.0, 1.0);
    }
  }
  }
  gl_FragData[0] = vec4(vec3(clamp(sum, 0.0, 1.0)), 1.0);

#elif defined(MEDVIS_BLEND_DRR)
  // tau = integral of mu ds (trapezoidal rule over the same samples as composite), grey
  // 1 - exp(-tau): white where the attenuation is high, as on a radiograph. Bricks where mu is
  // zero throughout (air, or below the window) are leapt.
  float tau = 0.0;
  float width = in_drr.z - in_drr.y;
  for (int k = 0; k < segmentCount; ++k)
  {
  float sStart = segments[k].x;
  float sEnd = segments[k].y;
  float brickEnd = -3.4e38;
  for (int i = 0; i <= in_maxSteps; ++i)
  {
    float s = sampleAt(i, sStart, sEnd, ds, jitter);
#ifdef MEDVIS_BRICKS
    if (s > brickEnd)
    {
      float sExit;
      vec2 tr = brickRangeT(brickAt(s, sExit));
      float vMax = in_drr.y + tr.y * width;
      bool zero = !(tr.x <= tr.y) || (in_drr.w > 0.5 && tr.y < 0.0) || vMax <= -1000.0;
      if (zero)
      {
        if (sExit >= sEnd)
        {
          break;
        }
        i = firstIndexAfter(sExit, sStart, ds, jitter, i + 1) - 1;
        continue;
      }
      brickEnd = sExit;
    }
#endif
    float t = sampleT(origin + s * dir);
    float v = in_drr.y + t * width; // data value (HU)
    float mu = 0.0;
    if (!MEDVIS_IS_NAN(t) && !(in_drr.w > 0.5 && t < 0.0))
    {
      mu = in_drr.x * max(0.0, 1.0 + (in_drr.w > 0.5 ? min(v, in_drr.z) : v) / 1000.0);
    }
    float sPrev = sampleAt(i - 1, sStart, sEnd, ds, jitter);
    float sNext = sampleAt(i + 1, sStart, sEnd, ds, jitter);
    tau += mu * 0.5 * (sNext - sPrev) * worldPerS;
    if (s >= sEnd)
    {
      break;
    }
  }
  }
  float a = 1.0 - exp(-tau);
  gl_FragData[0] = vec4(a, a, a, a);

#elif defined(MEDVIS_BLEND_IsoSurface)
  // Surfaces where the interpolated value crosses one of the iso values: the crossing is
  // bracketed by two samples, then refined on the interpolated field (false position with
  // bisection safeguards) to far below a sample step, coloured by the colour function at the iso
  // value, given the opacity function's opacity there, shaded with the gradient's direction and
  // composited front to back. The first visible hit writes the depth buffer, so that geometry
  // drawn afterwards intersects the surface correctly. Bricks whose range holds no iso value are
  // crossed with one sample at their far end (no crossing can hide inside them).
  vec4 acc = vec4(0.0);
  float hitS = -1.0;
  for (int k = 0; k < segmentCount && acc.a <= in_ertThreshold; ++k)
  {
  float sStart = segments[k].x;
  float sEnd = segments[k].y;
  float brickEnd = -3.4e38;
  float sPrev = sStart;
  float tPrev = sampleT(origin + sStart * dir);
  for (int i = 1; i <= in_maxSteps; ++i)
  {
    float s = sampleAt(i, sStart, sEnd, ds, jitter);
#ifdef MEDVIS_BRICKS
    if (s > brickEnd)
    {
      float sExit;
      vec2 tr = brickRangeT(brickAt(s, sExit));
      bool holdsIso = false;
      for (int j = 0; j < MEDVIS_ISO_COUNT; ++j)
      {
        holdsIso = holdsIso || (in_isoT[j] >= tr.x && in_isoT[j] <= tr.y);
      }
      if (!holdsIso)
      {
        // Straight to the last sample inside the brick.
        i = max(i, firstIndexAfter(sExit, sStart, ds, jitter, i + 1) - 1);
        s = sampleAt(i, sStart, sEnd, ds, jitter);
      }
      else
      {
        brickEnd = sExit;
      }
    }
#endif
    float t = sampleT(origin + s * dir);
    // The nearest crossing in (sPrev, s] over all iso values.
    float best = 3.4e38;
    int bestIso = -1;
    for (int j = 0; j < MEDVIS_ISO_COUNT; ++j)
    {
      float a = tPrev - in_isoT[j];
      float b = t - in_isoT[j];
      if (!(a * b <= 0.0) || (a == 0.0 && b == 0.0))
      {
        continue;
      }
      float lo = sPrev, hi = s, flo = a, fhi = b;
      for (int it = 0; it < 12; ++it)
      {
        // False position, falling back to bisection when it would not shrink the bracket.
        float m = fhi != flo ? lo + (hi - lo) * (flo / (flo - fhi)) : 0.5 * (lo + hi);
        m = (m <= lo || m >= hi || (it & 1) == 1) ? 0.5 * (lo + hi) : m;
        float fm = sampleT(origin + m * dir) - in_isoT[j];
        if (fm == 0.0)
        {
          lo = hi = m;
          break;
        }
        if ((fm < 0.0) == (flo < 0.0))
        {
          lo = m;
          flo = fm;
        }
        else
        {
          hi = m;
          fhi = fm;
        }
      }
      float root = abs(flo) <= abs(fhi) ? lo : hi;
      if (root < best)
      {
        best = root;
        bestIso = j;
      }
    }
    if (bestIso >= 0)
    {
      vec3 hit = origin + best * dir;
      vec4 c = classify(in_isoT[bestIso]);
      vec3 g = gradientAt(hit);
#ifdef MEDVIS_GRADIENT_OPACITY
      c.a *= texture(in_gradientOpacity,
        clamp(length(g) * in_gradientScale / in_gradientRange, 0.0, 1.0)).r;
#endif
#ifdef MEDVIS_SHADE
      c.rgb = shade(c.rgb, g, hit, toEye);
#endif
      if (c.a > 0.0)
      {
        hitS = hitS < 0.0 ? best : hitS;
        acc += (1.0 - acc.a) * vec4(c.rgb * c.a, c.a);
        if (acc.a > in_ertThreshold)
        {
          break;
        }
      }
    }
    sPrev = s;
    tPrev = t;
    if (s >= sEnd)
    {
      break;
    }
  }
  }
  if (hitS < 0.0)
  {
    discard;
  }
  vec4 hitNdc = in_textureToNdc * vec4(origin + hitS * dir, 1.0);
  gl_FragDepth = clamp(0.5 * hitNdc.z / hitNdc.w + 0.5, 0.0, 1.0);
  gl_FragData[0] = acc;
#endif
}

// medvis_raycast_common.glsl: what every shader variant uses. The uniforms of the ray and of the
// classification, the NaN rule, sampling (sampleT) and classification (classify) of one value,
// the ray's construction (unproject, intersectBox), the ray's per-pixel state shared by the loop
// and the blend modes (g_*), and the sample positions of a segment (sampleAt, firstIndexAfter).
// Joined into medvis_raycast_fs.glsl at its tag MEDVIS::Common.

uniform sampler3D in_volume;   // scalars, one channel, in their native precision
uniform sampler1D in_table;    // RGBA over the functions' range, t in [0,1] end to end
uniform mat4 in_ndcToTexture;  // NDC -> texture space, composed in double on the CPU
uniform mat3 in_textureToWorldLinear; // texture-space vector -> world-space vector
uniform vec3 in_boxMin;        // data box in texture space (texel centres of the first...
uniform vec3 in_boxMax;        // ...and last voxels)
uniform vec4 in_viewport;      // x, y, width, height of the renderer's viewport in pixels
uniform float in_stepWorld;    // sample distance, world units
#ifdef MEDVIS_GLOBAL_LATTICE
uniform float in_latticeEyeS;  // ray parameter of the eye, where the global lattice starts
#endif
uniform int in_maxSteps;       // bound on the loop, from the box diagonal and the step
uniform float in_invUnitDistance; // 1 / ScalarOpacityUnitDistance, per world unit
uniform vec3 in_valueToT;      // (Scale, Offset - lo, 1/(hi - lo)): sample -> window-normalised t
uniform vec2 in_tableMap;      // t -> table coordinate on texel centres
uniform float in_ertThreshold; // early ray termination opacity

#ifdef MEDVIS_SCENE_DEPTH
uniform sampler2D in_sceneDepth; // window depth of the opaque geometry drawn before us
#endif
#ifdef MEDVIS_WINDOW_OVERRIDES
uniform vec4 in_belowValue; // colour and opacity for t < 0 ...
uniform vec4 in_aboveValue; // ... and for t > 1
uniform vec4 in_belowMask;  // 1 where the override replaces the table's end value
uniform vec4 in_aboveMask;
#endif

// Work counters (MEDVIS_COUNT_WORK, vtkMedVisRaycastMapper::WorkCounting): each ray counts in
// registers (MEDVIS_COUNT) and adds its counts to the frame's totals once, at its end
// (workFlush). Each total is two words, low then high, carried here: a frame may take more than
// 2^32 samples. Without the define both are nothing.
#ifdef MEDVIS_COUNT_WORK
buffer MedVisWork
{
  uint medvisWork[2 * MEDVIS_WORK_COUNT];
};
uint g_work[MEDVIS_WORK_COUNT];
#define MEDVIS_COUNT(k) ++g_work[k]
void workBegin()
{
  for (int k = 0; k < MEDVIS_WORK_COUNT; ++k)
  {
    g_work[k] = 0u;
  }
  g_work[MEDVIS_WORK_FRAGMENTS] = 1u;
}
void workFlush()
{
  for (int k = 0; k < MEDVIS_WORK_COUNT; ++k)
  {
    uint n = g_work[k];
    if (n > 0u)
    {
      uint before = atomicAdd(medvisWork[2 * k], n);
      if (before + n < before)
      {
        atomicAdd(medvisWork[2 * k + 1], 1u);
      }
    }
  }
}
#else
#define MEDVIS_COUNT(k)
#define workBegin()
#define workFlush()
#endif

// NaN samples (float data only: integer textures cannot hold NaN) are transparent and ignored
// by the projections; +-Inf classify as above / below the window. The reference raycaster
// follows the same rule.
#ifdef MEDVIS_CHECK_NAN
#define MEDVIS_IS_NAN(t) isnan(t)
#else
#define MEDVIS_IS_NAN(t) false
#endif

// The volume at texture position p: sampleVolume (medvis_raycast_atlas.glsl), one texture or
// the brick atlas.
//MEDVIS::Atlas

// Window-normalised value of the sample at texture position p.
float sampleT(vec3 p)
{
  // data value - lo first, then the division: keeps narrow windows on large values exact.
  return (sampleVolume(p).r * in_valueToT.x + in_valueToT.y) * in_valueToT.z;
}

// The property's table entry c of window-normalised value t with the window overrides applied
// (classify; a label map's row 0, medvis_raycast_mask.glsl).
vec4 windowOverrides(vec4 c, float t)
{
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

// Colour (rgb, not premultiplied) and opacity (per unit distance) of a window-normalised value.
vec4 classify(float t)
{
  return windowOverrides(texture(in_table, clamp(t, 0.0, 1.0) * in_tableMap.x + in_tableMap.y), t);
}

// Point on the pixel's ray at NDC depth z, in texture space.
vec3 unproject(vec2 ndcXY, float ndcZ)
{
  vec4 p = in_ndcToTexture * vec4(ndcXY, ndcZ, 1.0);
  return p.xyz / p.w;
}

// How far (texture units, per axis) float rounding may have moved the ray origin + s * dir,
// s in [0, 1], off the exact ray: the unprojection rounds each coordinate of the near and far
// points to a few ulps (2e-6 is some 16). A ray lying in a plane (a box face, a clip or a crop
// plane) comes out up to this far on either side of it, and moves less than this along the
// plane's normal. Per axis, as texture space may be anisotropic by 1000 and more.
vec3 rayRounding(vec3 origin, vec3 dir)
{
  return 2e-6 * (1.0 + max(abs(origin), abs(origin + dir)));
}

// Williams et al. 2005 slab test in texture space. Zero direction components get a huge
// reciprocal of the right sign (GLSL gives no portable signed infinity), which keeps rays
// parallel to a face exact: their slab interval is the whole line or empty, never NaN.
// The box is closed, as in vtkMedVisReferenceRaycaster (double): a ray lying in a face plane
// sees that face's voxels. In float such a ray is rounded a hair outside the face or across
// it, so an axis along which the ray moves less than rayRounding over s in [0, 1] counts as
// parallel: its slab holds the whole line when the ray's midpoint lies in the box widened by
// that rounding, otherwise nothing. Every other ray is tested exactly as before.
// The ray parameters at which origin + s * dir crosses each axis's two box faces, the nearer
// and the farther per axis (an axis the ray does not move along gives +-1e30-scaled values).
// (The box [boxMin, boxMax] is the data box, or with several inputs an overlay's box in its own
// texture frame: medvis_raycast_overlays.glsl.)
void boxSlabsIn(vec3 origin, vec3 dir, vec3 boxMin, vec3 boxMax, out vec3 tNear, out vec3 tFar)
{
  vec3 sgn = mix(vec3(1.0), vec3(-1.0), lessThan(dir, vec3(0.0)));
  vec3 invDir = sgn / max(abs(dir), vec3(1e-30));
  vec3 t0 = (boxMin - origin) * invDir;
  vec3 t1 = (boxMax - origin) * invDir;
  tNear = min(t0, t1);
  tFar = max(t0, t1);
}

void boxSlabs(vec3 origin, vec3 dir, out vec3 tNear, out vec3 tFar)
{
  boxSlabsIn(origin, dir, in_boxMin, in_boxMax, tNear, tFar);
}

vec2 intersectBoxIn(vec3 origin, vec3 dir, vec3 boxMin, vec3 boxMax)
{
  vec3 tNear;
  vec3 tFar;
  boxSlabsIn(origin, dir, boxMin, boxMax, tNear, tFar);
  vec3 eps = rayRounding(origin, dir);
  vec3 mid = origin + 0.5 * dir;
  bvec3 parallel = lessThanEqual(abs(dir), eps);
  // 1 where the parallel line lies in the (widened) slab, 0 where it misses it.
  vec3 inSlab = step(boxMin - eps, mid) * step(mid, boxMax + eps);
  tNear = mix(tNear, mix(vec3(3.4e38), vec3(-3.4e38), inSlab), parallel);
  tFar = mix(tFar, mix(vec3(-3.4e38), vec3(3.4e38), inSlab), parallel);
  return vec2(max(max(tNear.x, tNear.y), tNear.z), min(min(tFar.x, tFar.y), tFar.z));
}

vec2 intersectBox(vec3 origin, vec3 dir)
{
  return intersectBoxIn(origin, dir, in_boxMin, in_boxMax);
}

// The pixel's ray, set once by main() before the march: position origin + s * dir in texture
// space, s = 0 on the near plane and 1 on the far plane.
vec3 g_origin;
vec3 g_dir;
float g_rayStart;  // where the ray enters the box (or starts on the near plane)
float g_worldPerS; // world units per unit of s
float g_ds;        // one sample step (in_stepWorld) in units of s
float g_jitter;    // fraction of a step from a segment's entry to its second sample, in (0, 1]
#ifdef MEDVIS_SHADE
vec3 g_toEye;      // from a sample towards the eye, world space
#endif

// Window depth (0.5 z_ndc + 0.5, the value gl_FragDepth takes) of ray parameter s. With
// MEDVIS_DEPTH_OUT (RenderToImage) every blend mode writes one: that of g_depthS, the sample its
// blend file names (composite: the first visible sample; MIP, MinIP: the extreme's; average,
// additive, DRR: the first visible segment's entry), or 1 where it names none.
#if defined(MEDVIS_DEPTH_OUT) || defined(MEDVIS_BLEND_IsoSurface)
uniform mat4 in_textureToNdc;
float windowDepthAt(float s)
{
  vec4 ndc = in_textureToNdc * vec4(g_origin + s * g_dir, 1.0);
  return clamp(0.5 * ndc.z / ndc.w + 0.5, 0.0, 1.0);
}
#endif
// Where a ray that meets the box shows nothing, the depth is 1, or with ClampDepthToBackface
// (in_clampDepth) that of the box's far face (or the far plane) on the ray; a blend file's
// "nothing to draw" is MEDVIS_SHOWS_NOTHING() (a discard in every other variant).
#ifdef MEDVIS_DEPTH_OUT
uniform int in_clampDepth;
float g_depthS = -1.0;
float nothingDepth()
{
  return in_clampDepth != 0 ? windowDepthAt(min(intersectBox(g_origin, g_dir).y, 1.0)) : 1.0;
}
void writeDepth()
{
  gl_FragDepth = g_depthS < 0.0 ? nothingDepth() : windowDepthAt(g_depthS);
}
#define MEDVIS_SHOWS_NOTHING()                                                                     \
  {                                                                                                \
    gl_FragData[0] = vec4(0.0);                                                                    \
    gl_FragDepth = nothingDepth();                                                                 \
    return;                                                                                        \
  }
#else
#define MEDVIS_SHOWS_NOTHING() discard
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

// medvis_raycast_bricks.glsl: empty-space skipping (MEDVIS_BRICKS). The brick grid's uniforms,
// the ray in index coordinates (brickRayBegin), the brick under a ray position and where the ray
// leaves it (brickAt), a brick's value range in window-normalised t (brickRangeT), and whether
// any value of a range is visible under the table (brickVisible), which is what
// blendSkipsBrick() means for composite and additive blending; the other modes define their own
// in their files. The leap itself is in main(). Joined into medvis_raycast_fs.glsl at its tag
// MEDVIS::Bricks.

#ifdef MEDVIS_BRICKS
// Each texel of in_bricks holds the (min, max) sample value, in the volume texture's own units,
// of the voxels a trilinear (or nearest) sample inside one brick of in_brickSize^3 voxels can
// read, plus a one-voxel margin. Built once per volume upload; what a brick means for the
// picture is decided per frame from the window and the transfer function.
uniform sampler3D in_bricks;
uniform vec3 in_volumeDims;    // voxels along each axis
uniform vec3 in_brickCount;    // bricks along each axis
uniform float in_brickSize;    // voxels per brick edge
#ifdef MEDVIS_PROXY
// Per pixel, the ray parameters of the first entry into / exit from the visible bricks and
// (negated) of the last exit / entry (Shaders/medvis_proxy_fs.glsl, vtkMedVisBrickProxy).
uniform sampler2D in_proxy;
uniform int in_proxyFallback; // 1: the near plane cuts the box, rays without crossings march
#endif
#if defined(MEDVIS_BLEND_Composite) || defined(MEDVIS_BLEND_Additive)
// prefix[k] = number of table entries 0..k whose opacity is not zero: a range of entries is all
// transparent when the difference of two prefix values is zero (exact, window-independent).
uniform sampler1D in_visiblePrefix;
#define MEDVIS_TABLE_LAST (MEDVIS_TABLE_SIZE - 1)
#endif

#ifdef MEDVIS_LEAP
// The ray in volume index coordinates (voxel centres at integers), where bricks are axis-aligned
// boxes [b, b+1] * in_brickSize. Set once per ray by brickRayBegin().
vec3 g_originIndex;
vec3 g_dirIndex;
vec3 g_invDirIndex;
ivec3 g_brickIndex; // the brick of the last brickAt()

void brickRayBegin(vec3 origin, vec3 dir)
{
  g_originIndex = origin * in_volumeDims - 0.5;
  g_dirIndex = dir * in_volumeDims;
  vec3 sgn = mix(vec3(1.0), vec3(-1.0), lessThan(g_dirIndex, vec3(0.0)));
  g_invDirIndex = sgn / max(abs(g_dirIndex), vec3(1e-30));
}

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
  g_brickIndex = ivec3(b);
#ifdef MEDVIS_COMPONENTS
  // Multi-component data: the bricks' components lie side by side along x (component 0 here;
  // medvis_raycast_components.glsl's blendSkipsBrick reads them all).
  return texelFetch(in_bricks, ivec3(g_brickIndex.x * MEDVIS_COMPONENTS, g_brickIndex.yz), 0).rg;
#else
  return texelFetch(in_bricks, ivec3(b), 0).rg;
#endif
}
#endif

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

#ifdef MEDVIS_MASK_BRICKS
// Masks and label maps (vtkMedVisLabelBricks): the labels each brick can read (bit L for label
// L < 31, bit 31 for the others) and 32 prefix rows (0 the property's table, 1..30 the labels'
// rows, 31 the largest of the rows of labels >= 31).
uniform usampler3D in_labelBricks;
uniform sampler2D in_labelPrefix;

// Entries of prefix row `row` with non-zero opacity among entries i0..i1.
float prefixCount(int row, int i0, int i1)
{
  float before = i0 > 0 ? texelFetch(in_labelPrefix, ivec2(i0 - 1, row), 0).r : 0.0;
  return texelFetch(in_labelPrefix, ivec2(i1, row), 0).r - before;
}

// Whether any sample of the brick can be visible: some label of its set has a visible entry
// over [tr.x, tr.y], weighted as the classification mixes them (medvis_raycast_mask.glsl).
bool brickVisibleLabels(vec2 tr, uint labels)
{
  if (!(tr.x <= tr.y))
  {
    return false;
  }
  float x0 = clamp(tr.x, 0.0, 1.0) * float(MEDVIS_TABLE_LAST);
  float x1 = clamp(tr.y, 0.0, 1.0) * float(MEDVIS_TABLE_LAST);
  int i0 = clamp(int(floor(x0)) - 1, 0, MEDVIS_TABLE_LAST);
  int i1 = clamp(int(ceil(x1)) + 1, 0, MEDVIS_TABLE_LAST);
  float property = prefixCount(0, i0, i1);
#ifdef MEDVIS_WINDOW_OVERRIDES
  property += (tr.x < 0.0 ? in_belowValue.a * in_belowMask.a : 0.0) +
    (tr.y > 1.0 ? in_aboveValue.a * in_aboveMask.a : 0.0);
#endif
  float mixed = in_maskBlend < 1.0 ? property : 0.0; // the property's part of a mixed label
  float visible = 0.0;
#ifdef MEDVIS_MASK_LABELS
  visible += (labels & 1u) != 0u ? property : 0.0; // label 0: the property's functions
  // Up to the brick's highest label only, and out at the first visible one: a loop over all 31
  // bits cost more per brick look-up than the leap saved (llvmpipe runs every lane's iterations).
  for (int label = 1; label < 32 && (labels >> uint(label)) != 0u && !(visible > 0.0); ++label)
  {
    if ((labels & (1u << uint(label))) != 0u)
    {
      bool own = label == 31 || label < in_labelRows; // a row of its own (else the property's)
      visible += own ? mixed +
          (in_maskBlend > 0.0 ? prefixCount(label, i0, i1) + MEDVIS_LABEL_OUTSIDE_VISIBLE(tr) : 0.0)
                     : property;
      if (label == 31)
      {
        visible += property; // labels >= 31 without rows take the property's
      }
    }
  }
#else
  visible += (labels & 1u) != 0u ? mixed : 0.0;    // outside: opacity x (1 - factor)
  visible += (labels & 2u) != 0u ? property : 0.0; // inside
#endif
  return visible > 0.0;
}
#endif

// Composite and additive blending: a brick where every value is transparent adds nothing.
bool blendSkipsBrick(vec2 tr)
{
#if defined(MEDVIS_MASK_BRICKS) && defined(MEDVIS_LEAP)
  g_brickLabels = texelFetch(in_labelBricks, g_brickIndex, 0).r; // also for maskLabel()
  return !brickVisibleLabels(tr, g_brickLabels);
#else
  return !brickVisible(tr);
#endif
}
#endif
#endif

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

#if defined(MEDVIS_MASK_BRICKS) && defined(MEDVIS_LEAP)
#define MEDVIS_TABLE_LAST_ENTRY (MEDVIS_TABLE_SIZE - 1)
// Masks and label maps (vtkMedVisLabelBricks; one component in composite or additive blending,
// or label maps over several components in composite, medvis_raycast_components.glsl): per
// brick the labels it can read (bit L for label L < 31, bit 31 for the others) and the row of
// that set in in_labelPrefix, whose texels hold the prefix counts of visible entries of (R) the
// set's own label rows, (G) the property's opacity (table row 0 of several components) where the
// set takes it in full, (B) the same where it is mixed in at a blend factor below 1, and (A)
// those two flags (1 full, 2 mixed).
uniform usampler3D in_labelBricks;
uniform sampler2D in_labelPrefix;
uint g_brickRow = 0u; // the row of the brick the loop last looked up

// The label set and its row of the brick of the last brickAt() (also for maskLabel()).
void brickLabelsAt()
{
  uvec2 brick = texelFetch(in_labelBricks, g_brickIndex, 0).rg;
  g_brickLabels = brick.r;
  g_brickRow = brick.g;
}

// Whether any sample of the brick can be visible: some label of its set has a visible entry
// over [tr.x, tr.y], weighted as the classification mixes them (medvis_raycast_mask.glsl).
// Two fetches of the set's row, whatever the number of labels in it. `overrides`: the opacity
// the property's own window overrides give below (x) and above (y) the window (its table row's:
// one component's in_belowMask, or row 0's of several components).
bool brickVisibleLabels(vec2 tr, vec2 overrides)
{
  if (!(tr.x <= tr.y))
  {
    return false;
  }
  float x0 = clamp(tr.x, 0.0, 1.0) * float(MEDVIS_TABLE_LAST_ENTRY);
  float x1 = clamp(tr.y, 0.0, 1.0) * float(MEDVIS_TABLE_LAST_ENTRY);
  int i0 = clamp(int(floor(x0)) - 1, 0, MEDVIS_TABLE_LAST_ENTRY);
  int i1 = clamp(int(ceil(x1)) + 1, 0, MEDVIS_TABLE_LAST_ENTRY);
  int row = int(g_brickRow);
  vec4 after = texelFetch(in_labelPrefix, ivec2(i1, row), 0);
  vec4 before = i0 > 0 ? texelFetch(in_labelPrefix, ivec2(i0 - 1, row), 0) : vec4(0.0);
  vec3 counts = after.rgb - before.rgb;
  float full = mod(after.a, 2.0);      // the set takes the property's functions in full
  float mixed = floor(after.a * 0.5);  // ... or mixes them in (labels with rows of their own)
  float mixedIn = in_maskBlend < 1.0 ? 1.0 : 0.0;
  // Own rows (with their outside-the-window opacity where they have some, MEDVIS_LABEL_OUTSIDE).
  float visible =
    (in_maskBlend > 0.0 ? counts.r + mixed * MEDVIS_LABEL_OUTSIDE_VISIBLE(tr) : 0.0) + counts.g +
    mixedIn * counts.b;
  // The overrides belong to the property's functions: where the set takes them.
  visible += (full + mixedIn * mixed) *
    ((tr.x < 0.0 ? overrides.x : 0.0) + (tr.y > 1.0 ? overrides.y : 0.0));
  return visible > 0.0;
}
#endif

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

// Composite and additive blending: a brick where every value is transparent adds nothing.
bool blendSkipsBrick(vec2 tr)
{
#if defined(MEDVIS_MASK_BRICKS) && defined(MEDVIS_LEAP)
  brickLabelsAt();
#ifdef MEDVIS_WINDOW_OVERRIDES
  vec2 overrides = vec2(in_belowValue.a * in_belowMask.a, in_aboveValue.a * in_aboveMask.a);
#else
  vec2 overrides = vec2(0.0);
#endif
  return !brickVisibleLabels(tr, overrides);
#else
  return !brickVisible(tr);
#endif
}
#endif
#endif

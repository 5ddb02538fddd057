// medvis_raycast_overlays.glsl: several inputs in one ray loop (MEDVIS_OVERLAYS = the number of
// overlays, 1..3, beside input 0; only variants with overlays compile any of this). The
// definitions are Private/vtkMedVisOverlays.h's; vtkMedVisReferenceRaycaster renders the same in
// double. Each overlay k is read in its own texture frame, q = in_overlayFromMain[k] * p with p
// the sample's position in input 0's texture frame (the ray's frame), and contributes only
// inside its own closed box. Used by main() (the ray's interval: overlaysRayInterval) and by the
// composite and MIP/MinIP blend files (overlaysComposite; overlaysExtreme*). Joined into
// medvis_raycast_fs.glsl at its tag MEDVIS::Overlays.

#ifdef MEDVIS_OVERLAYS
uniform sampler3D in_overlayVolume0;
uniform sampler1D in_overlayTable0;
#if MEDVIS_OVERLAYS > 1
uniform sampler3D in_overlayVolume1;
uniform sampler1D in_overlayTable1;
#endif
#if MEDVIS_OVERLAYS > 2
uniform sampler3D in_overlayVolume2;
uniform sampler1D in_overlayTable2;
#endif
uniform mat4 in_overlayFromMain[MEDVIS_OVERLAYS]; // input 0's texture frame -> overlay k's
uniform vec3 in_overlayBoxMin[MEDVIS_OVERLAYS];   // overlay k's data box, its texture frame
uniform vec3 in_overlayBoxMax[MEDVIS_OVERLAYS];
uniform vec3 in_overlayValueToT[MEDVIS_OVERLAYS]; // as in_valueToT, over overlay k's window
uniform float in_overlayUnitRatio[MEDVIS_OVERLAYS]; // u0 / u_k (unit distances)
uniform vec4 in_overlayBelow[MEDVIS_OVERLAYS];      // outside values (t < 0, t > 1) where the
uniform vec4 in_overlayAbove[MEDVIS_OVERLAYS];      // masks are 1 (functions without Clamping)
uniform vec4 in_overlayBelowMask[MEDVIS_OVERLAYS];
uniform vec4 in_overlayAboveMask[MEDVIS_OVERLAYS];
#ifdef MEDVIS_LEAP
bool g_overlayInBrick[MEDVIS_OVERLAYS]; // overlay k may show something in the current brick
#endif

// Whether texture position q lies in the closed box [lo, hi] (a hair of float rounding wider,
// as intersectBox closes the box's faces).
bool overlayInside(vec3 q, vec3 lo, vec3 hi)
{
  vec3 eps = 2e-6 * (1.0 + abs(q));
  return all(greaterThanEqual(q, lo - eps)) && all(lessThanEqual(q, hi + eps));
}

// Input 0 covers p (the ray's interval may now reach beyond its box).
bool insideMainBox(vec3 p)
{
  return overlayInside(p, in_boxMin, in_boxMax);
}

// The union of input 0's box interval `box` with every overlay's (one ray parameter s for all:
// the frames are affine). An empty interval has x > y.
vec2 overlayUnion(vec2 box, int k)
{
  vec3 origin = (in_overlayFromMain[k] * vec4(g_origin, 1.0)).xyz;
  vec3 dir = mat3(in_overlayFromMain[k]) * g_dir;
  vec2 b = intersectBoxIn(origin, dir, in_overlayBoxMin[k], in_overlayBoxMax[k]);
  if (!(b.y >= b.x))
  {
    return box;
  }
  return box.y >= box.x ? vec2(min(box.x, b.x), max(box.y, b.y)) : b;
}

// Each input's own box interval on the ray (x > y: it misses it), for MIP and MinIP, which also
// sample each input on its own box entry and exit (overlaysExtremeEnds).
vec2 g_mainInterval;
vec2 g_overlayInterval[MEDVIS_OVERLAYS];
// The ray in each overlay's texture frame, q = g_overlayOrigin[k] + s * g_overlayDir[k] (the
// frames are affine): a sample's overlay position costs one multiply-add per axis, not a
// matrix product (set per ray by overlaysRayInterval).
vec3 g_overlayOrigin[MEDVIS_OVERLAYS];
vec3 g_overlayDir[MEDVIS_OVERLAYS];

vec2 overlaysRayInterval(vec2 box)
{
  g_mainInterval = box;
  for (int k = 0; k < MEDVIS_OVERLAYS; ++k)
  {
    vec3 origin = (in_overlayFromMain[k] * vec4(g_origin, 1.0)).xyz;
    vec3 dir = mat3(in_overlayFromMain[k]) * g_dir;
    g_overlayOrigin[k] = origin;
    g_overlayDir[k] = dir;
    g_overlayInterval[k] = intersectBoxIn(origin, dir, in_overlayBoxMin[k], in_overlayBoxMax[k]);
    box = overlayUnion(box, k);
  }
  return box;
}

// Overlay k's window-normalised value at ray parameter s; false where it does not cover it.
bool overlayT(int k, sampler3D volume, float s, out float t)
{
  vec3 q = g_overlayOrigin[k] + s * g_overlayDir[k];
  t = 0.0;
  if (!overlayInside(q, in_overlayBoxMin[k], in_overlayBoxMax[k]))
  {
    return false;
  }
  vec3 v = in_overlayValueToT[k];
  t = (texture(volume, q).r * v.x + v.y) * v.z;
  return true;
}

// Overlay k's colour (not premultiplied) and opacity per its unit distance at t.
vec4 overlayClassify(int k, sampler1D table, float t)
{
  vec4 c = texture(table, clamp(t, 0.0, 1.0) * in_tableMap.x + in_tableMap.y);
  if (t < 0.0)
  {
    c = mix(c, in_overlayBelow[k], in_overlayBelowMask[k]);
  }
  else if (t > 1.0)
  {
    c = mix(c, in_overlayAbove[k], in_overlayAboveMask[k]);
  }
  return c;
}

#if defined(MEDVIS_OVERLAY_SHADE) || defined(MEDVIS_OVERLAY_GO)
// Gradients of overlays (vtkMedVisOverlays.h): overlay k is shaded where bit k of
// MEDVIS_OVERLAY_SHADE is set, and its gradient opacity applies where bit k of MEDVIS_OVERLAY_GO
// is (compile-time tests: the others run no gradient code), with its own gradient, material and
// function, under input 0's lights (shadeWith, medvis_raycast_shading.glsl).
#define MEDVIS_OVERLAY_GRADIENT 1
uniform vec3 in_overlayTexel[MEDVIS_OVERLAYS];            // one voxel, overlay k's texture units
uniform mat4 in_overlayGradientToWorld[MEDVIS_OVERLAYS];  // its index gradient -> world (mat3)

// World gradient of overlay k at its texture position q: gradientAt's definition (central
// differences over +-1 voxel, one-sided at the box's faces, its texel centres) in its own
// texture and index frame, turned into world units by its own matrix.
vec3 overlayGradient(int k, sampler3D volume, vec3 q)
{
  vec3 h = in_overlayTexel[k];
  vec3 lo = in_overlayBoxMin[k];
  vec3 hi = in_overlayBoxMax[k];
  vec3 g;
  for (int a = 0; a < 3; ++a)
  {
    vec3 plus = q;
    vec3 minus = q;
    plus[a] = min(q[a] + h[a], hi[a]);
    minus[a] = max(q[a] - h[a], lo[a]);
    float span = (plus[a] - minus[a]) / h[a]; // in voxels
    g[a] = span > 0.0 ? (texture(volume, plus).r - texture(volume, minus).r) / span : 0.0;
  }
  g = mat3(in_overlayGradientToWorld[k]) * (in_overlayValueToT[k].x * g);
  return any(isnan(g)) ? vec3(0.0) : g; // a NaN neighbour: shaded as flat, factor at |g| = 0
}
#endif

#ifdef MEDVIS_OVERLAY_SHADE
uniform vec4 in_overlayMaterial[MEDVIS_OVERLAYS]; // ambient, diffuse, specular, power
#define MEDVIS_OVERLAY_SHADES(k) (((MEDVIS_OVERLAY_SHADE >> (k)) & 1) != 0)
#ifdef MEDVIS_CUT_FACES
bool g_overlayOnCut;        // the sample lies in a cut face's band (blendSample sets both)
vec3 g_overlayCutGradient;  // ... and is shaded with this "gradient" (the plane's normal)
#endif

// Overlay k's colour `rgb` at ray parameter s with world gradient g, shaded.
vec3 overlayShade(int k, vec3 rgb, vec3 g, float s)
{
#ifdef MEDVIS_CUT_FACES
  g = g_overlayOnCut ? g_overlayCutGradient : g;
#endif
  return shadeWith(in_overlayMaterial[k], rgb, g, g_origin + s * g_dir, g_toEye);
}
#else
#define MEDVIS_OVERLAY_SHADES(k) false
#endif

#ifdef MEDVIS_OVERLAY_GO
uniform float in_overlayGradientRange[MEDVIS_OVERLAYS]; // |g| its table spans (function units)
uniform float in_overlayGradientScale[MEDVIS_OVERLAYS]; // |g| -> its function's units
#define MEDVIS_OVERLAY_GOES(k) (((MEDVIS_OVERLAY_GO >> (k)) & 1) != 0)
#if ((MEDVIS_OVERLAY_GO >> 0) & 1) != 0
uniform sampler1D in_overlayGradientOpacity0;
#endif
#if MEDVIS_OVERLAYS > 1
#if ((MEDVIS_OVERLAY_GO >> 1) & 1) != 0
uniform sampler1D in_overlayGradientOpacity1;
#endif
#endif
#if MEDVIS_OVERLAYS > 2
#if ((MEDVIS_OVERLAY_GO >> 2) & 1) != 0
uniform sampler1D in_overlayGradientOpacity2;
#endif
#endif

// Overlay k's gradient-opacity factor at world gradient g (as gradientOpacity for input 0).
float overlayGradientOpacity(int k, vec3 g)
{
  float x = clamp(length(g) * in_overlayGradientScale[k] / in_overlayGradientRange[k], 0.0, 1.0);
#if ((MEDVIS_OVERLAY_GO >> 0) & 1) != 0
  if (k == 0)
  {
    return texture(in_overlayGradientOpacity0, x).r;
  }
#endif
#if MEDVIS_OVERLAYS > 1
#if ((MEDVIS_OVERLAY_GO >> 1) & 1) != 0
  if (k == 1)
  {
    return texture(in_overlayGradientOpacity1, x).r;
  }
#endif
#endif
#if MEDVIS_OVERLAYS > 2
#if ((MEDVIS_OVERLAY_GO >> 2) & 1) != 0
  if (k == 2)
  {
    return texture(in_overlayGradientOpacity2, x).r;
  }
#endif
#endif
  return 1.0;
}
#else
#define MEDVIS_OVERLAY_GOES(k) false
#endif

#ifdef MEDVIS_BLEND_Composite
// Optical depths add (vtkMedVisOverlays.h): the sample's opacity per input 0's unit distance,
// 1 - prod_i (1 - a_i)^(u0 / u_i), and its colour weighted by each input's optical depth
// -ln(1 - a_i) u0 / u_i (an opaque input: a weight beyond every finite one). Where only one
// input colours the sample (most samples of a fusion) it is that input's own, with no logarithm.
// The sums run in registers as the inputs come (the first one is held until a second comes, then
// both are summed in input order): no array indexed by a run-time count, which llvmpipe keeps in
// memory and reaches lane by lane (it cost more than the overlay's own fetches, fusion.md).
int g_overlayCount;          // inputs colouring p so far
vec4 g_overlayFirst;         // the first one's colour and opacity ...
float g_overlayFirstRatio;   // ... and its u0 / u_i
float g_overlayDepth;        // sum of the weights (two or more inputs)
vec3 g_overlayColorSum;      // sum of colour times weight
float g_overlayClear;        // prod (1 - a_i)^(u0 / u_i)

void overlayTake(vec4 ci, float ratio)
{
  float w = ci.a >= 1.0 ? 1e30 : -log(1.0 - ci.a) * ratio;
  g_overlayDepth += w;
  g_overlayColorSum += ci.rgb * w;
  g_overlayClear *= ci.a >= 1.0 ? 0.0 : pow(1.0 - ci.a, ratio);
}

void overlayAdd(vec4 c, float ratio)
{
  if (c.a > 0.0)
  {
    if (g_overlayCount == 0)
    {
      g_overlayFirst = c;
      g_overlayFirstRatio = ratio;
    }
    else
    {
      if (g_overlayCount == 1)
      {
        overlayTake(g_overlayFirst, g_overlayFirstRatio);
      }
      overlayTake(c, ratio);
    }
    ++g_overlayCount;
  }
}

void overlayCompositeOne(int k, sampler3D volume, sampler1D table, float s)
{
#ifdef MEDVIS_LEAP
  if (!g_overlayInBrick[k])
  {
    return; // invisible over the whole brick of this sample (overlaysBrickBegin)
  }
#endif
  float t;
  if (overlayT(k, volume, s, t) && !MEDVIS_IS_NAN(t))
  {
    vec4 c = overlayClassify(k, table, t);
#ifdef MEDVIS_OVERLAY_GRADIENT
    // Its gradient only where it is visible; gradient opacity first, then shading (as input 0).
    if ((MEDVIS_OVERLAY_SHADES(k) || MEDVIS_OVERLAY_GOES(k)) && c.a > 0.0)
    {
      vec3 g = overlayGradient(k, volume, g_overlayOrigin[k] + s * g_overlayDir[k]);
#ifdef MEDVIS_OVERLAY_GO
      if (MEDVIS_OVERLAY_GOES(k))
      {
        c.a *= overlayGradientOpacity(k, g);
      }
#endif
#ifdef MEDVIS_OVERLAY_SHADE
      if (MEDVIS_OVERLAY_SHADES(k) && c.a > 0.0)
      {
        c.rgb = overlayShade(k, c.rgb, g, s);
      }
#endif
    }
#endif
    overlayAdd(c, in_overlayUnitRatio[k]);
  }
}

// `c`: input 0's sample (zero where it does not cover the sample at ray parameter s); returns
// the combined sample, its opacity per input 0's unit distance.
vec4 overlaysComposite(vec4 c, float s)
{
  g_overlayCount = 0;
  g_overlayDepth = 0.0;
  g_overlayColorSum = vec3(0.0);
  g_overlayClear = 1.0;
  overlayAdd(c, 1.0);
  overlayCompositeOne(0, in_overlayVolume0, in_overlayTable0, s);
#if MEDVIS_OVERLAYS > 1
  overlayCompositeOne(1, in_overlayVolume1, in_overlayTable1, s);
#endif
#if MEDVIS_OVERLAYS > 2
  overlayCompositeOne(2, in_overlayVolume2, in_overlayTable2, s);
#endif
  if (g_overlayCount == 0)
  {
    return vec4(0.0);
  }
  if (g_overlayCount == 1)
  {
    vec4 only = g_overlayFirst;
    float r = g_overlayFirstRatio;
    return r == 1.0 || only.a >= 1.0 ? only : vec4(only.rgb, 1.0 - pow(1.0 - only.a, r));
  }
  return vec4(g_overlayColorSum / g_overlayDepth, 1.0 - g_overlayClear);
}
#endif

#ifdef MEDVIS_LEAP
// Empty-space skipping with overlays (composite): input 0's brick under the sample may be leapt
// over only where every overlay is invisible too. in_overlayBricks holds, per brick of input 0
// (at the frame's level) and overlay k, the (min, max) of the values overlay k's sampler returns
// anywhere a sample inside that brick can read (Private/vtkMedVisOverlayBricks.h; min > max: no
// overlay voxel there), overlays side by side along x; in_overlayPrefix<k> is overlay k's
// visibility prefix (entries 0..i of nonzero opacity); in_overlayOutside[k] is overlay k's range
// over the voxels a sample beyond input 0's bricks can read (min > max: none).
// Window-independent: a window change sets uniforms only.
uniform sampler3D in_overlayBricks;
#ifdef MEDVIS_BLEND_Composite
uniform vec2 in_overlayOutside[MEDVIS_OVERLAYS];
uniform sampler1D in_overlayPrefix0;
#if MEDVIS_OVERLAYS > 1
uniform sampler1D in_overlayPrefix1;
#endif
#if MEDVIS_OVERLAYS > 2
uniform sampler1D in_overlayPrefix2;
#endif

// Whether overlay k can colour any value of its sampler range `range` (as brickVisible for input
// 0: one table entry wider each side, its outside values where their masks take them).
bool overlayRangeVisible(int k, sampler1D prefix, vec2 range)
{
  vec3 v = in_overlayValueToT[k];
  vec2 tr = (range * v.x + v.y) * v.z;
  if (!(range.x <= range.y))
  {
    return false; // no voxel of overlay k under this brick
  }
  tr = vec2(min(tr.x, tr.y), max(tr.x, tr.y));
  int last = MEDVIS_TABLE_SIZE - 1;
  float x0 = clamp(tr.x, 0.0, 1.0) * float(last);
  float x1 = clamp(tr.y, 0.0, 1.0) * float(last);
  int i0 = clamp(int(floor(x0)) - 1, 0, last);
  int i1 = clamp(int(ceil(x1)) + 1, 0, last);
  float before = i0 > 0 ? texelFetch(prefix, i0 - 1, 0).r : 0.0;
  float visible = texelFetch(prefix, i1, 0).r - before;
  visible += (tr.x < 0.0 ? in_overlayBelow[k].a * in_overlayBelowMask[k].a : 0.0) +
    (tr.y > 1.0 ? in_overlayAbove[k].a * in_overlayAboveMask[k].a : 0.0);
  return visible > 0.0;
}

// Whether overlay k can colour anything in the brick of the last brickAt().
bool overlayBrickVisible(int k, sampler1D prefix)
{
  vec2 range = texelFetch(
    in_overlayBricks, ivec3(g_brickIndex.x * MEDVIS_OVERLAYS + k, g_brickIndex.yz), 0).rg;
  return overlayRangeVisible(k, prefix, range);
}
#endif

// Which overlays can show anything in the brick of the last brickAt(s) (main() calls it at each
// brick look-up, with that brick's exit sExit and input 0's range tr there; the answer holds
// until the loop leaves that brick): composite samples only those overlays there (an overlay
// invisible over the whole brick adds nothing to any of its samples, so leaving it out is exact).
// Beyond the cover of input 0's bricks (a ray beyond input 0's box, within an overlay's; by a
// hair more, see below), brickAt() clamps to an edge brick that does not hold the sample; the look-up
// then stands for the ray's whole stretch beyond the cover, up to where the ray enters it (sExit
// becomes that entry, or the end of the ray where it never does): no sample of input 0 lies
// there (tr becomes empty) and overlay k counts as visible where its range beyond the cover
// (in_overlayOutside, the range of what samples beyond the cover itself can read) is. Within the
// hair the edge brick's ranges hold, since both input 0's and the overlays' ranges are a voxel
// wider than the brick. g_overlayInBrick is
// declared at the top.
void overlaysBrickBegin(float s, inout float sExit, inout vec2 tr)
{
  vec3 x = g_originIndex + s * g_dirIndex;
  // A fiftieth of a voxel beyond the cover's faces: more than insideMainBox's widening of input
  // 0's box (2e-6 of texture space, under 0.01 voxel for the largest texture) and the rounding of
  // x, so that no sample input 0 takes is ever counted as beyond; yet thin, since look-ups within
  // that band step sample by sample where the ray moves away from the cover (a band a voxel
  // wide doubled the frame's brick look-ups on the real CT).
  vec3 lo = vec3(-0.02);
  vec3 hi = in_brickCount * in_brickSize + 0.02;
  bool outside = any(lessThan(x, lo)) || any(greaterThan(x, hi));
#ifdef MEDVIS_BLEND_Composite
  if (outside)
  {
    // The ray's interval in the (widened) cover, index frame (a convex box: the ray stays beyond
    // it until its entry).
    vec3 t0 = (lo - g_originIndex) * g_invDirIndex;
    vec3 t1 = (hi - g_originIndex) * g_invDirIndex;
    vec3 tNear = min(t0, t1);
    vec3 tFar = max(t0, t1);
    float entry = max(max(tNear.x, tNear.y), tNear.z);
    float exit = min(min(tFar.x, tFar.y), tFar.z);
    sExit = entry <= exit && exit > s ? entry : 3.4e38;
    tr = vec2(1.0, 0.0); // empty: input 0 has no sample there
    g_overlayInBrick[0] = overlayRangeVisible(0, in_overlayPrefix0, in_overlayOutside[0]);
#if MEDVIS_OVERLAYS > 1
    g_overlayInBrick[1] = overlayRangeVisible(1, in_overlayPrefix1, in_overlayOutside[1]);
#endif
#if MEDVIS_OVERLAYS > 2
    g_overlayInBrick[2] = overlayRangeVisible(2, in_overlayPrefix2, in_overlayOutside[2]);
#endif
    return;
  }
  g_overlayInBrick[0] = overlayBrickVisible(0, in_overlayPrefix0);
#if MEDVIS_OVERLAYS > 1
  g_overlayInBrick[1] = overlayBrickVisible(1, in_overlayPrefix1);
#endif
#if MEDVIS_OVERLAYS > 2
  g_overlayInBrick[2] = overlayBrickVisible(2, in_overlayPrefix2);
#endif
#else
  for (int k = 0; k < MEDVIS_OVERLAYS; ++k)
  {
    g_overlayInBrick[k] = true; // (only composite leaps with overlays)
  }
#endif
}

// Called by main() after input 0's own test said its brick can be skipped: true when no overlay
// can show anything there either (overlaysBrickBegin ran for this brick).
bool overlaysSkipBrick()
{
  for (int k = 0; k < MEDVIS_OVERLAYS; ++k)
  {
    if (g_overlayInBrick[k])
    {
      return false;
    }
  }
  return true;
}
#endif

#if defined(MEDVIS_BLEND_MaximumIntensity) || defined(MEDVIS_BLEND_MinimumIntensity)
// Each overlay's extreme over the samples it covers (MIP: largest t; MinIP: smallest).
float g_overlayExtreme[MEDVIS_OVERLAYS];
bool g_overlayFound[MEDVIS_OVERLAYS];

void overlaysExtremeBegin()
{
  for (int k = 0; k < MEDVIS_OVERLAYS; ++k)
  {
    g_overlayFound[k] = false;
#ifdef MEDVIS_BLEND_MaximumIntensity
    g_overlayExtreme[k] = -3.4e38;
#else
    g_overlayExtreme[k] = 3.4e38;
#endif
  }
}

void overlayExtremeOne(int k, sampler3D volume, float s)
{
  float t;
  if (overlayT(k, volume, s, t) && !MEDVIS_IS_NAN(t))
  {
#ifdef MEDVIS_BLEND_MaximumIntensity
    g_overlayExtreme[k] = max(g_overlayExtreme[k], t);
#else
    g_overlayExtreme[k] = min(g_overlayExtreme[k], t);
#endif
    g_overlayFound[k] = true;
  }
}

// Overlay k's samples on its own box entry and exit within the segment [sStart, sEnd]: a ray that
// crosses its box at all samples it there, as a single input's ray samples its entry and exit.
void overlayExtremeEndsOne(int k, sampler3D volume, float sStart, float sEnd)
{
  float a = max(g_overlayInterval[k].x, sStart);
  float b = min(g_overlayInterval[k].y, sEnd);
  if (a <= b)
  {
    overlayExtremeOne(k, volume, a);
    overlayExtremeOne(k, volume, b);
  }
}

void overlaysExtremeEnds(float sStart, float sEnd)
{
  overlayExtremeEndsOne(0, in_overlayVolume0, sStart, sEnd);
#if MEDVIS_OVERLAYS > 1
  overlayExtremeEndsOne(1, in_overlayVolume1, sStart, sEnd);
#endif
#if MEDVIS_OVERLAYS > 2
  overlayExtremeEndsOne(2, in_overlayVolume2, sStart, sEnd);
#endif
}

void overlaysExtremeSample(float s)
{
  overlayExtremeOne(0, in_overlayVolume0, s);
#if MEDVIS_OVERLAYS > 1
  overlayExtremeOne(1, in_overlayVolume1, s);
#endif
#if MEDVIS_OVERLAYS > 2
  overlayExtremeOne(2, in_overlayVolume2, s);
#endif
}

// The pixel from every input's classified extreme (vtkMedVisOverlays.h): opacity
// 1 - prod (1 - a_i), colour the opacity-weighted mean, premultiplied; opacity < 0 where no
// input covered any sample. `mainColor`: input 0's classified extreme (found: it covered one).
float g_extremeWeight;
vec3 g_extremeColor;
float g_extremeClear;
bool g_extremeAny;

void overlayExtremeTake(vec4 c)
{
  g_extremeWeight += c.a;
  g_extremeColor += c.rgb * c.a;
  g_extremeClear *= 1.0 - clamp(c.a, 0.0, 1.0);
  g_extremeAny = true;
}

vec4 overlaysExtremeEnd(bool mainFound, vec4 mainColor)
{
  g_extremeWeight = 0.0;
  g_extremeColor = vec3(0.0);
  g_extremeClear = 1.0;
  g_extremeAny = false;
  if (mainFound)
  {
    overlayExtremeTake(mainColor);
  }
  if (g_overlayFound[0])
  {
    overlayExtremeTake(overlayClassify(0, in_overlayTable0, g_overlayExtreme[0]));
  }
#if MEDVIS_OVERLAYS > 1
  if (g_overlayFound[1])
  {
    overlayExtremeTake(overlayClassify(1, in_overlayTable1, g_overlayExtreme[1]));
  }
#endif
#if MEDVIS_OVERLAYS > 2
  if (g_overlayFound[2])
  {
    overlayExtremeTake(overlayClassify(2, in_overlayTable2, g_overlayExtreme[2]));
  }
#endif
  if (!g_extremeAny)
  {
    return vec4(-1.0);
  }
  float a = 1.0 - g_extremeClear;
  vec3 rgb = g_extremeWeight > 0.0 ? g_extremeColor / g_extremeWeight : vec3(0.0);
  return vec4(rgb * a, a);
}
#endif
#endif

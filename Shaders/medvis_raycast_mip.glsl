// medvis_raycast_mip.glsl: maximum and minimum intensity projection (MEDVIS_BLEND_MaximumIntensity,
// MEDVIS_BLEND_MinimumIntensity): the extreme sample along the ray, classified once. One blend
// mode of the ray loop in medvis_raycast_fs.glsl (the blend* functions it calls are described
// there). Joined in at its tag MEDVIS::Blend.

#if defined(MEDVIS_BLEND_MaximumIntensity) || defined(MEDVIS_BLEND_MinimumIntensity)
// The extreme of the window-normalised value (monotonic in the data value), classified once.
// Samples on the grid and on the exit point itself (a ramp's extreme often sits there).
// Every value in the table's flat end at the top (MIP) or bottom (MinIP), or beyond the window
// there, classifies the same, so a ray that has found one stops: nothing further can change its
// pixel. in_saturation is where that flat end starts (from the table, one entry inside; the
// window's end where an override makes the values beyond it classify otherwise).
#define MEDVIS_SAMPLES_EXIT 1
uniform float in_saturation;
float g_extreme;
bool g_found; // a sample that is not NaN was taken
#ifdef MEDVIS_BLEND_MaximumIntensity
#define MEDVIS_EXTREME_START -3.4e38
#define MEDVIS_TAKE(t) g_extreme = max(g_extreme, t)
#define MEDVIS_BEATS(t) (t > g_extreme)
#define MEDVIS_REACHES_WINDOW(t) (t >= 0.0)
#define MEDVIS_SATURATED (g_extreme > in_saturation)
#define MEDVIS_BEYOND_WINDOW -1.0 // below it: every such value classifies alike
#else
#define MEDVIS_EXTREME_START 3.4e38
#define MEDVIS_TAKE(t) g_extreme = min(g_extreme, t)
#define MEDVIS_BEATS(t) (t < g_extreme)
#define MEDVIS_REACHES_WINDOW(t) (t <= 1.0)
#define MEDVIS_SATURATED (g_extreme < in_saturation)
#define MEDVIS_BEYOND_WINDOW 2.0
#endif

#ifdef MEDVIS_DEPTH_OUT
// The depth image wants the extreme's own sample: rays do not stop at the table's flat end.
#undef MEDVIS_SATURATED
#define MEDVIS_SATURATED false
#endif
#ifdef MEDVIS_OVERLAYS
// Input 0's flat end says nothing about the overlays' extremes: rays go on.
#undef MEDVIS_SATURATED
#define MEDVIS_SATURATED false
#endif

// The proxy of visible bricks (MEDVIS_PROXY) keeps the bricks that can reach into the window;
// every sample outside them lies beyond the window on the far side (below it for MIP, above for
// MinIP), where all values classify alike: those samples count as one such value. (Float data,
// whose NaN samples must not count, does not use the proxy.)
// With overlays every input is sampled on its own box entry and exit in each segment, inside
// the span or not (blendSegmentEnds): that sample says whether the input covers the ray at all,
// and every sample the proxy leaves out classifies as the input's flat end, which any of its
// values up to there does: no stand-in value is needed.
#ifndef MEDVIS_OVERLAYS
#define MEDVIS_PROXY_OUTSIDE() (MEDVIS_TAKE(MEDVIS_BEYOND_WINDOW), g_found = true)
#endif

void blendBegin()
{
  g_extreme = MEDVIS_EXTREME_START;
  g_found = false;
#ifdef MEDVIS_OVERLAYS
  overlaysExtremeBegin();
#endif
}

bool blendGoesOn()
{
  return !MEDVIS_SATURATED;
}

int blendEnterSegment(float sStart)
{
  return 0;
}

// No blendSkipsBrick: MIP and MinIP do not leap inside the loop (MEDVIS_LEAP). Deciding per
// brick whether it can beat the ray's extreme cost more than it saved at every step measured on
// the real CT (bench/results/perf.md); the proxy of the bricks that reach into the window
// (MEDVIS_PROXY) cuts the rays before the loop instead.

#ifdef MEDVIS_OVERLAYS
// Input 0's sample at s, where it covers it (its own box entry and exit on a segment).
void mipTakeMain(float s)
{
  vec3 p = g_origin + s * g_dir;
  float t = sampleT(p);
  if (insideMainBox(p) && !MEDVIS_IS_NAN(t))
  {
    MEDVIS_TAKE(t);
    g_found = true;
  }
}
#endif

#ifdef MEDVIS_OVERLAYS
// Each input also on its own box entry and exit within the segment (main() calls it once per
// segment, before the proxy narrows the segment to the visible span).
#define MEDVIS_SEGMENT_ENDS 1
void blendSegmentEnds(float sStart, float sEnd)
{
  overlaysExtremeEnds(sStart, sEnd);
  float a = max(g_mainInterval.x, sStart);
  float b = min(g_mainInterval.y, sEnd);
  if (a <= b)
  {
    mipTakeMain(a);
    mipTakeMain(b);
  }
}
#endif

bool blendSample(int i, float s, float sStart, float sEnd)
{
  vec3 p = g_origin + s * g_dir;
#ifdef MEDVIS_OVERLAYS
  overlaysExtremeSample(s); // each overlay's own extreme (medvis_raycast_overlays.glsl)
  if (!insideMainBox(p))
  {
    return true; // input 0 does not cover p
  }
#endif
  float t = sampleT(p);
  if (!MEDVIS_IS_NAN(t) && MEDVIS_MASK_KEEPS(p)) // a binary mask leaves samples outside out
  {
#ifdef MEDVIS_COUNT_WORK
    if (MEDVIS_BEATS(t) && MEDVIS_REACHES_WINDOW(t))
    {
      MEDVIS_COUNT(MEDVIS_WORK_VISIBLE); // a new extreme that can show
    }
#endif
#ifdef MEDVIS_DEPTH_OUT
    g_depthS = MEDVIS_BEATS(t) ? s : g_depthS; // the first sample of the extreme
#endif
    MEDVIS_TAKE(t);
    g_found = true;
    if (MEDVIS_SATURATED)
    {
      return false;
    }
  }
  return true;
}

void blendEnd()
{
#ifdef MEDVIS_OVERLAYS
  // Every input's classified extreme, combined into one pixel.
  vec4 c = overlaysExtremeEnd(g_found, g_found ? classify(g_extreme) : vec4(0.0));
  if (c.a < 0.0)
  {
    MEDVIS_SHOWS_NOTHING();
  }
  gl_FragData[0] = c;
#else
  if (!g_found)
  {
    MEDVIS_SHOWS_NOTHING();
  }
  vec4 c = classify(g_extreme);
  gl_FragData[0] = vec4(c.rgb * c.a, c.a);
#ifdef MEDVIS_EXTREME_DEPTH
  // The extreme as depth (vtkMedVisRaycastMapper::ExtremeInDepth): the nearer, the more
  // extreme, so a compositor keeping the nearest depth keeps the extreme of every piece. In
  // [0, 0.5]: below the cleared 1, so even the least extreme value is written.
  float tDepth = clamp(g_extreme, 0.0, 1.0);
#ifdef MEDVIS_BLEND_MaximumIntensity
  gl_FragDepth = 0.5 * (1.0 - tDepth);
#else
  gl_FragDepth = 0.5 * tDepth;
#endif
#endif
#endif
#ifdef MEDVIS_DEPTH_OUT
  g_depthS = c.a > 0.0 ? g_depthS : -1.0; // a transparent extreme shows nothing
  writeDepth();
#endif
}
#endif

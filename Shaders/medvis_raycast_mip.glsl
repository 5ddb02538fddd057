// medvis_raycast_mip.glsl: maximum and minimum intensity projection (MEDVIS_BLEND_MaximumIntensity,
// MEDVIS_BLEND_MinimumIntensity): the extreme sample along the ray, classified once. One blend
// mode of the ray loop in medvis_raycast_fs.glsl (the blend* functions it calls are described
// there). Joined in at its tag MEDVIS::Blend.

#if defined(MEDVIS_BLEND_MaximumIntensity) || defined(MEDVIS_BLEND_MinimumIntensity)
// The extreme of the window-normalised value (monotonic in the data value), classified once.
// Samples on the grid and on the exit point itself (a ramp's extreme often sits there).
// Every value beyond the top (MIP) or bottom (MinIP) of the window classifies the same, so a
// ray that has found one stops: nothing further can change its pixel.
#define MEDVIS_SAMPLES_EXIT 1
float g_extreme;
bool g_found; // a sample that is not NaN was taken
#ifdef MEDVIS_BLEND_MaximumIntensity
#define MEDVIS_EXTREME_START -3.4e38
#define MEDVIS_TAKE(t) g_extreme = max(g_extreme, t)
#define MEDVIS_BEATS(t) (t > g_extreme)
#define MEDVIS_SATURATED (g_extreme > 1.0)
// A brick cannot change the pixel if its maximum does not beat the current one, or if both lie
// below the window (where every value classifies alike).
#define MEDVIS_BRICK_USELESS(tr) (tr.y <= g_extreme || (tr.y < 0.0 && g_extreme < 0.0))
#else
#define MEDVIS_EXTREME_START 3.4e38
#define MEDVIS_TAKE(t) g_extreme = min(g_extreme, t)
#define MEDVIS_BEATS(t) (t < g_extreme)
#define MEDVIS_SATURATED (g_extreme < 0.0)
#define MEDVIS_BRICK_USELESS(tr) (tr.x >= g_extreme || (tr.x > 1.0 && g_extreme > 1.0))
#endif

void blendBegin()
{
  g_extreme = MEDVIS_EXTREME_START;
  g_found = false;
}

bool blendGoesOn()
{
  return !MEDVIS_SATURATED;
}

int blendEnterSegment(float sStart)
{
  return 0;
}

// An all-NaN brick (min > max) holds nothing; otherwise only once a value was found.
bool blendSkipsBrick(vec2 tr)
{
  return !(tr.x <= tr.y) || (g_found && MEDVIS_BRICK_USELESS(tr));
}

bool blendSample(int i, float s, float sStart, float sEnd)
{
  float t = sampleT(g_origin + s * g_dir);
  if (!MEDVIS_IS_NAN(t))
  {
#ifdef MEDVIS_COUNT_WORK
    if (!g_found || MEDVIS_BEATS(t))
    {
      MEDVIS_COUNT(MEDVIS_WORK_VISIBLE); // the first value or a new extreme
    }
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
  if (!g_found)
  {
    discard;
  }
  vec4 c = classify(g_extreme);
  gl_FragData[0] = vec4(c.rgb * c.a, c.a);
}
#endif

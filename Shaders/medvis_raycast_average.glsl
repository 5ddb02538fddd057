// medvis_raycast_average.glsl: average intensity projection (MEDVIS_BLEND_AverageIntensity): the
// mean of opacity-weighted intensities over the samples inside AverageIPScalarRange, grey. One
// blend mode of the ray loop in medvis_raycast_fs.glsl (the blend* functions it calls are
// described there). Joined in at its tag MEDVIS::Blend.

#ifdef MEDVIS_BLEND_AverageIntensity
// Samples at sStart + i*ds up to (not including) the exit, as VTK's mapper does; bricks whose
// range misses AverageIPScalarRange hold no sample that counts.
#define MEDVIS_SAMPLES_EXIT 0
uniform vec2 in_averageRange; // AverageIPScalarRange in t units

float g_sum;
float g_count;

void blendBegin()
{
  g_sum = 0.0;
  g_count = 0.0;
}

bool blendGoesOn()
{
  return true;
}

int blendEnterSegment(float sStart)
{
#ifdef MEDVIS_DEPTH_OUT
  g_depthS = g_depthS < 0.0 ? sStart : g_depthS; // the first visible segment's entry
#endif
  return 0;
}

bool blendSkipsBrick(vec2 tr)
{
  return !(tr.x <= tr.y) || tr.y < in_averageRange.x || tr.x > in_averageRange.y;
}

bool blendSample(int i, float s, float sStart, float sEnd)
{
  vec3 p = g_origin + s * g_dir;
  float t = sampleT(p);
  if (!MEDVIS_IS_NAN(t) && t >= in_averageRange.x && t <= in_averageRange.y)
  {
    MEDVIS_COUNT(MEDVIS_WORK_VISIBLE);
    float w = MEDVIS_MASK_WEIGHT(p); // a binary mask's weight (medvis_raycast_mask.glsl)
    g_sum += w * classify(t).a * clamp(t, 0.0, 1.0);
    g_count += w;
  }
  return true;
}

void blendEnd()
{
  if (g_count == 0.0)
  {
    MEDVIS_SHOWS_NOTHING();
  }
  gl_FragData[0] = vec4(vec3(clamp(g_sum / g_count, 0.0, 1.0)), 1.0);
#ifdef MEDVIS_DEPTH_OUT
  writeDepth();
#endif
}
#endif

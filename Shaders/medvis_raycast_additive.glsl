// medvis_raycast_additive.glsl: additive blending (MEDVIS_BLEND_Additive): the sum of
// intensities weighted by opacity per unit distance times the interval each sample stands for
// (up to the next sample or the exit), grey. One blend mode of the ray loop in
// medvis_raycast_fs.glsl (the blend* functions it calls are described there). Joined in at
// the tag MEDVIS::Blend.

#ifdef MEDVIS_BLEND_Additive
#define MEDVIS_SAMPLES_EXIT 0 // samples up to (not including) the exit
#define MEDVIS_PROXY_EMPTY_DISCARDS // a ray that crosses no visible brick adds nothing

float g_sum;
float g_kStep; // one step in opacity unit distances

void blendBegin()
{
  g_sum = 0.0;
  g_kStep = in_stepWorld * in_invUnitDistance;
}

// A sum of 1 is white: nothing further can change the pixel.
bool blendGoesOn()
{
  return g_sum < 1.0;
}

int blendEnterSegment(float sStart)
{
#ifdef MEDVIS_DEPTH_OUT
  g_depthS = g_depthS < 0.0 ? sStart : g_depthS; // the first visible segment's entry
#endif
  return 0;
}

// blendSkipsBrick: a brick where every value is transparent (medvis_raycast_bricks.glsl).

bool blendSample(int i, float s, float sStart, float sEnd)
{
  vec3 p = g_origin + s * g_dir;
  float t = sampleT(p);
  if (!MEDVIS_IS_NAN(t))
  {
    MEDVIS_COUNT(MEDVIS_WORK_VISIBLE);
    float sNext = min(i == 0 ? sStart + g_jitter * g_ds : s + g_ds, sEnd);
    g_sum += MEDVIS_MASK_WEIGHT(p) * classify(t).a * g_kStep * ((sNext - s) / g_ds) *
      clamp(t, 0.0, 1.0);
  }
  return g_sum < 1.0;
}

void blendEnd()
{
  gl_FragData[0] = vec4(vec3(clamp(g_sum, 0.0, 1.0)), 1.0);
#ifdef MEDVIS_DEPTH_OUT
  writeDepth();
#endif
}
#endif

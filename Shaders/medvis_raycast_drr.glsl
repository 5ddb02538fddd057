// medvis_raycast_drr.glsl: digitally reconstructed radiograph (MEDVIS_BLEND_DRR): attenuation
// integrated along the ray, grey 1 - exp(-tau). One blend mode of the ray loop in
// medvis_raycast_fs.glsl (the blend* functions it calls are described there). Joined in at
// the tag MEDVIS::Blend.

#ifdef MEDVIS_BLEND_DRR
// mu = muWater * max(0, 1 + HU / 1000) per world unit, with a window set only values >= lo
// attenuating and values above hi attenuating as hi. tau = integral of mu ds (trapezoidal rule
// over the same samples as composite); 1 - exp(-tau) is white where the attenuation is high, as
// on a radiograph. Bricks where mu is zero throughout (air, or below the window) are leapt.
#define MEDVIS_SAMPLES_EXIT 1 // the exit point is a segment's last sample
uniform vec4 in_drr; // muWater, lo, hi (data values), 1 when a window is set

float g_tau;
float g_width; // window width, data units

void blendBegin()
{
  g_tau = 0.0;
  g_width = in_drr.z - in_drr.y;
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
  float vMax = in_drr.y + tr.y * g_width;
  return !(tr.x <= tr.y) || (in_drr.w > 0.5 && tr.y < 0.0) || vMax <= -1000.0;
}

bool blendSample(int i, float s, float sStart, float sEnd)
{
  vec3 p = g_origin + s * g_dir;
  float t = sampleT(p);
  float v = in_drr.y + t * g_width; // data value (HU)
  float mu = 0.0;
  if (!MEDVIS_IS_NAN(t) && !(in_drr.w > 0.5 && t < 0.0))
  {
    MEDVIS_COUNT(MEDVIS_WORK_VISIBLE);
    mu = in_drr.x * max(0.0, 1.0 + (in_drr.w > 0.5 ? min(v, in_drr.z) : v) / 1000.0) *
      MEDVIS_MASK_WEIGHT(p); // a binary mask's weight (medvis_raycast_mask.glsl)
  }
  float sPrev = sampleAt(i - 1, sStart, sEnd, g_ds, g_jitter);
  float sNext = sampleAt(i + 1, sStart, sEnd, g_ds, g_jitter);
  g_tau += mu * 0.5 * (sNext - sPrev) * g_worldPerS;
  return true;
}

void blendEnd()
{
  float a = 1.0 - exp(-g_tau);
  gl_FragData[0] = vec4(a, a, a, a);
#ifdef MEDVIS_DEPTH_OUT
  writeDepth();
#endif
}
#endif

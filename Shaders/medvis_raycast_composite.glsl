// medvis_raycast_composite.glsl: composite blending (MEDVIS_BLEND_Composite), front to back
// with the trapezoidal rule, opacity correction per sample, shading, gradient opacity, cut faces
// and the 2D transfer function. One blend mode of the ray loop in medvis_raycast_fs.glsl (the
// blend* functions it calls are described there). Joined in at its tag MEDVIS::Blend.

#ifdef MEDVIS_BLEND_Composite
#define MEDVIS_SAMPLES_EXIT 1 // the exit point is a segment's last sample
#define MEDVIS_PROXY_EMPTY_DISCARDS // a ray that crosses no visible brick adds nothing

#ifdef MEDVIS_TF2D
// 2D transfer function over (value, |gradient|): x = t over the window (or the data's range),
// y = |g| / in_tf2dGradientMax, texel centres, bilinear, clamped (vtkMedVisReferenceRaycaster).
uniform sampler2D in_tf2d;
uniform float in_tf2dGradientMax;
uniform vec4 in_tf2dMap; // (x scale, y scale, x offset, y offset): [0,1]^2 -> texel centres
#endif

vec4 g_acc;    // premultiplied colour and opacity so far
float g_kStep; // one step in opacity unit distances
#ifdef MEDVIS_CUT_FACES
bool g_onCutFace;  // the segment starts on a clip plane ...
vec3 g_cutNormal;  // ... of this normal (world space, facing the eye)
float g_indexPerS; // voxels per unit of s along the ray
#endif

void blendBegin()
{
  // Trapezoidal rule: each sample stands for half of the intervals on either side, so that the
  // interval lengths add up to the exact thickness whatever the jitter or the segment's length.
  g_acc = vec4(0.0);
  g_kStep = in_stepWorld * in_invUnitDistance;
}

bool blendGoesOn()
{
  return g_acc.a <= in_ertThreshold;
}

int blendEnterSegment(float sStart)
{
#ifdef MEDVIS_CUT_FACES
  // A segment that starts after the box entry starts on a clip plane: its samples near the
  // entry are shaded with the plane's normal.
  g_onCutFace = false;
  g_cutNormal = vec3(0.0);
  if (sStart > g_rayStart + 1e-6)
  {
    g_onCutFace = cutFaceAt(g_origin + sStart * g_dir, g_cutNormal);
  }
  g_indexPerS = length(g_dir * in_cutDims);
#endif
  return 0;
}

// blendSkipsBrick: a brick where every value is transparent (medvis_raycast_bricks.glsl).

bool blendSample(int i, float s, float sStart, float sEnd)
{
  vec3 p = g_origin + s * g_dir;
#ifdef MEDVIS_OVERLAYS
  bool inMain = insideMainBox(p); // input 0 is sampled only where it covers p
  float t = inMain ? sampleT(p) : 0.0;
#else
  float t = sampleT(p);
#endif
#ifdef MEDVIS_TF2D
  vec3 g = gradientAt(p);
  vec4 c = MEDVIS_IS_NAN(t) ? vec4(0.0)
                            : texture(in_tf2d, vec2(t, length(g) / in_tf2dGradientMax) *
                                in_tf2dMap.xy + in_tf2dMap.zw);
  c.a *= MEDVIS_MASK_WEIGHT(p); // a binary mask (medvis_raycast_mask.glsl)
  c = MEDVIS_IS_NAN(t) ? c : MEDVIS_CLASSIFY_2D(c, t, p); // a label map (the same file)
#ifdef MEDVIS_LABEL_GO
  c.a = c.a > 0.0 ? labelGradientOpacity(c.a, g) : c.a; // the label's share only
#endif
#ifdef MEDVIS_MAIN_SHADE
  if (c.a > 0.0)
  {
    c.rgb = shade(c.rgb, g, p, g_toEye);
  }
#endif
#else
  vec4 c = MEDVIS_IS_NAN(t) ? vec4(0.0) : MEDVIS_CLASSIFY(t, p);
#endif
#ifdef MEDVIS_OVERLAYS
  c = inMain ? c : vec4(0.0); // (no gradient where input 0 does not cover p)
#endif
#if defined(MEDVIS_GRADIENT) && !defined(MEDVIS_TF2D)
  if (c.a > 0.0)
  {
    // The gradient only where the sample is visible at all.
    vec3 g = gradientAt(p);
#if defined(MEDVIS_LABEL_GO)
    c.a = labelGradientOpacity(c.a, g); // per label (medvis_raycast_mask.glsl)
#elif defined(MEDVIS_GRADIENT_OPACITY)
    c.a *= gradientOpacity(g);
#endif
#ifdef MEDVIS_MAIN_SHADE
#ifdef MEDVIS_CUT_FACES
    // shade() takes a gradient (n = -g / |g|): the plane's normal as one.
    g = (g_onCutFace && (s - sStart) * g_indexPerS < in_cutFace.x) ? -g_cutNormal : g;
#endif
    c.rgb = shade(c.rgb, g, p, g_toEye);
#endif
  }
#endif
#ifdef MEDVIS_OVERLAYS
#if defined(MEDVIS_OVERLAY_SHADE) && defined(MEDVIS_CUT_FACES)
  // Shaded overlays take the plane's normal over the same band (vtkMedVisOverlays.h).
  g_overlayOnCut = g_onCutFace && (s - sStart) * g_indexPerS < in_cutFace.x;
  g_overlayCutGradient = -g_cutNormal;
#endif
  // Every input's sample at p, combined (medvis_raycast_overlays.glsl).
  c = overlaysComposite(c, s);
#endif
  if (c.a > 0.0)
  {
    MEDVIS_COUNT(MEDVIS_WORK_VISIBLE);
#ifdef MEDVIS_DEPTH_OUT
    g_depthS = g_depthS < 0.0 ? s : g_depthS; // the first visible sample
#endif
    float sPrev = sampleAt(i - 1, sStart, sEnd, g_ds, g_jitter);
    float sNext = sampleAt(i + 1, sStart, sEnd, g_ds, g_jitter);
    float weight = 0.5 * (sNext - sPrev) / g_ds; // in steps
    // Opacity correction for the interval (VTK's 1-(1-a)^(d/unit)), done here so that
    // changing the step never rebuilds the table.
    float a = c.a >= 1.0 ? 1.0 : 1.0 - pow(1.0 - c.a, g_kStep * weight);
    g_acc += (1.0 - g_acc.a) * vec4(c.rgb * a, a);
    if (g_acc.a > in_ertThreshold)
    {
      return false; // early ray termination
    }
  }
  return true;
}

void blendEnd()
{
  gl_FragData[0] = g_acc;
#ifdef MEDVIS_DEPTH_OUT
  writeDepth();
#endif
}
#endif

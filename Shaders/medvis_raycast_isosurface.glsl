// medvis_raycast_isosurface.glsl: isosurface blending (MEDVIS_BLEND_IsoSurface): crossings of the
// iso values between consecutive samples, refined, shaded and composited; the first visible hit
// writes the depth. One blend mode of the ray loop in medvis_raycast_fs.glsl (the blend*
// functions it calls are described there). Joined in at its tag MEDVIS::Blend.

#ifdef MEDVIS_BLEND_IsoSurface
// Surfaces where the interpolated value crosses one of the iso values: the crossing is
// bracketed by two samples, then refined on the interpolated field (false position with
// bisection safeguards) to far below a sample step, coloured by the colour function at the iso
// value, given the opacity function's opacity there, shaded with the gradient's direction and
// composited front to back. The first visible hit writes the depth buffer, so that geometry
// drawn afterwards intersects the surface correctly. Bricks whose range holds no iso value are
// crossed with one sample at their far end (no crossing can hide inside them):
// MEDVIS_LEAP_TAKES_LAST makes the loop's leap land on a brick's last sample and take it.
#define MEDVIS_SAMPLES_EXIT 1 // the exit point is a segment's last sample
#define MEDVIS_LEAP_TAKES_LAST 1
uniform float in_isoT[MEDVIS_ISO_COUNT]; // the property's iso values, window-normalised

vec4 g_acc;    // premultiplied colour and opacity so far
float g_hitS;  // ray parameter of the first visible hit, -1 before one
float g_sPrev; // the previous sample's position ...
float g_tPrev; // ... and value

#ifndef MEDVIS_COMPONENTS
// The value the iso values are crossed by, its range over a brick (tr: brickRangeT's), and the
// surface's colour and opacity at a crossing of
// the value t at texture position hit (multi-component data: medvis_raycast_components.glsl's,
// the surface of one component).
float isoSampleT(vec3 p)
{
  return sampleT(p);
}

vec2 isoBrickRangeT(vec2 tr)
{
  return tr;
}

vec4 isoSurface(float t, vec3 hit)
{
  vec4 c = classify(t);
  vec3 g = gradientAt(hit);
#ifdef MEDVIS_GRADIENT_OPACITY
  c.a *= gradientOpacity(g);
#endif
#ifdef MEDVIS_SHADE
  c.rgb = shade(c.rgb, g, hit, g_toEye);
#endif
  return c;
}
#endif

void blendBegin()
{
  g_acc = vec4(0.0);
  g_hitS = -1.0;
}

bool blendGoesOn()
{
  return g_acc.a <= in_ertThreshold;
}

// Sample 0 (the entry) only opens the first bracket: the loop starts at sample 1.
int blendEnterSegment(float sStart)
{
  g_sPrev = sStart;
  g_tPrev = isoSampleT(g_origin + sStart * g_dir);
  return 1;
}

bool blendSkipsBrick(vec2 tr)
{
  tr = isoBrickRangeT(tr);
  bool holdsIso = false;
  for (int j = 0; j < MEDVIS_ISO_COUNT; ++j)
  {
    holdsIso = holdsIso || (in_isoT[j] >= tr.x && in_isoT[j] <= tr.y);
  }
  return !holdsIso;
}

bool blendSample(int i, float s, float sStart, float sEnd)
{
  float t = isoSampleT(g_origin + s * g_dir);
  // The nearest crossing in (sPrev, s] over all iso values.
  float best = 3.4e38;
  int bestIso = -1;
  for (int j = 0; j < MEDVIS_ISO_COUNT; ++j)
  {
    float a = g_tPrev - in_isoT[j];
    float b = t - in_isoT[j];
    if (!(a * b <= 0.0) || (a == 0.0 && b == 0.0))
    {
      continue;
    }
    float lo = g_sPrev, hi = s, flo = a, fhi = b;
    for (int it = 0; it < 12; ++it)
    {
      // False position, falling back to bisection when it would not shrink the bracket.
      float m = fhi != flo ? lo + (hi - lo) * (flo / (flo - fhi)) : 0.5 * (lo + hi);
      m = (m <= lo || m >= hi || (it & 1) == 1) ? 0.5 * (lo + hi) : m;
      float fm = isoSampleT(g_origin + m * g_dir) - in_isoT[j];
      if (fm == 0.0)
      {
        lo = hi = m;
        break;
      }
      if ((fm < 0.0) == (flo < 0.0))
      {
        lo = m;
        flo = fm;
      }
      else
      {
        hi = m;
        fhi = fm;
      }
    }
    float root = abs(flo) <= abs(fhi) ? lo : hi;
    if (root < best)
    {
      best = root;
      bestIso = j;
    }
  }
  // A crossing outside a binary mask is no surface (medvis_raycast_mask.glsl).
  if (bestIso >= 0 && MEDVIS_MASK_KEEPS(g_origin + best * g_dir))
  {
    vec3 hit = g_origin + best * g_dir;
    vec4 c = isoSurface(in_isoT[bestIso], hit);
    if (c.a > 0.0)
    {
      MEDVIS_COUNT(MEDVIS_WORK_VISIBLE); // a visible crossing
      g_hitS = g_hitS < 0.0 ? best : g_hitS;
      g_acc += (1.0 - g_acc.a) * vec4(c.rgb * c.a, c.a);
      if (g_acc.a > in_ertThreshold)
      {
        return false; // early ray termination
      }
    }
  }
  g_sPrev = s;
  g_tPrev = t;
  return true;
}

void blendEnd()
{
  if (g_hitS < 0.0)
  {
    MEDVIS_SHOWS_NOTHING();
  }
  gl_FragDepth = windowDepthAt(g_hitS);
  gl_FragData[0] = g_acc;
}
#endif

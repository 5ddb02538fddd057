// medvis_raycast_slice.glsl: the slice blend mode (MEDVIS_BLEND_Slice, VTK's SLICE_BLEND with
// vtkVolumeProperty::SetSliceFunction(vtkPlane)). One blend mode of the ray loop in
// medvis_raycast_fs.glsl (the blend* functions it calls are described there). Joined in at its
// tag MEDVIS::Blend.
//
// Per ray, the one point where it crosses the plane, if that point lies in one of the ray's
// visible segments (the box, the near plane, clip planes, cropping, the opaque scene): the value
// there (trilinear or nearest, the texture's filter), classified with the window as every mode
// does, gives the pixel (rgb * a, a) with a the opacity function's value, not corrected for any
// distance (a surface), no shading: VTK 9.1's colour. A ray parallel to the plane shows nothing.
// The reference raycaster computes the same point in double (vtkMedVisReferenceRaycaster.h).
// The mode takes no samples on the ray: the first "sample" of each segment (its entry) only
// tests whether the crossing lies in that segment, and ends the ray once it has been drawn.

#ifdef MEDVIS_BLEND_Slice
#define MEDVIS_SAMPLES_EXIT 1
uniform vec4 in_slicePlane; // (n, d) in texture space, the plane n.p + d = 0, |n| = 1 in world
float g_sliceS;             // the ray parameter of the crossing (never in a segment: none)
bool g_sliceDrawn;
vec4 g_sliceColor;

#ifndef MEDVIS_COMPONENTS
// The premultiplied colour at the crossing p (multi-component data: medvis_raycast_components.glsl's).
vec4 sliceColor(vec3 p)
{
  float t = sampleT(p);
  if (MEDVIS_IS_NAN(t) || !MEDVIS_MASK_KEEPS(p)) // NaN, and outside a binary mask: transparent
  {
    return vec4(0.0);
  }
  vec4 c = classify(t);
  return vec4(c.rgb * c.a, c.a);
}
#endif

void blendBegin()
{
  float den = dot(in_slicePlane.xyz, g_dir);
  g_sliceS = den != 0.0 ? -(dot(in_slicePlane.xyz, g_origin) + in_slicePlane.w) / den : -3.4e38;
  g_sliceDrawn = false;
  g_sliceColor = vec4(0.0);
}

bool blendGoesOn()
{
  return !g_sliceDrawn;
}

int blendEnterSegment(float sStart)
{
  return 0;
}

bool blendSample(int i, float s, float sStart, float sEnd)
{
  if (g_sliceS >= sStart && g_sliceS <= sEnd)
  {
    g_sliceDrawn = true;
    vec3 p = g_origin + g_sliceS * g_dir;
    if (MEDVIS_MASK_KEEPS(p)) // outside a binary mask: transparent
    {
      g_sliceColor = sliceColor(p);
      MEDVIS_COUNT(MEDVIS_WORK_VISIBLE);
    }
  }
  return false; // the segment holds no further sample of this mode
}

void blendEnd()
{
  if (!g_sliceDrawn)
  {
    MEDVIS_SHOWS_NOTHING();
  }
  gl_FragData[0] = g_sliceColor;
#ifdef MEDVIS_DEPTH_OUT
  g_depthS = g_sliceColor.a > 0.0 ? g_sliceS : -1.0; // the crossing, where it shows
  writeDepth();
#endif
}
#endif

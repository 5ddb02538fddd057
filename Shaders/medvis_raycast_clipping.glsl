// medvis_raycast_clipping.glsl: clip planes. Their uniforms, the planes' convex region along a
// ray (intersectPlanes), the visible segments of a ray that main() marches (visibleSegments:
// all of it without clipping), and the clip plane a cut face lies on (cutFaceAt).
// Joined into medvis_raycast_fs.glsl at its tag MEDVIS::Clipping.

// The most visible segments a ray can have: up to 2 from the clip planes (cut-away), each cut
// into up to MEDVIS_CROP_MAX_SEGMENTS by cropping (medvis::MaxRaySegments,
// Private/vtkMedVisCropping.h). Without cropping the ray's arrays stay at 2.
#ifdef MEDVIS_CROP
#define MEDVIS_MAX_SEGMENTS (2 * MEDVIS_CROP_MAX_SEGMENTS)
#else
#define MEDVIS_MAX_SEGMENTS 2
#endif

#if defined(MEDVIS_CLIP_KEEP) || defined(MEDVIS_CLIP_CUTAWAY)
// Clip planes in texture space, one RGBA32F texel (n.xyz, d) per plane, side n.u + d >= 0, laid
// out row by row MEDVIS_PLANE_ROW wide. The count is a uniform: moving, adding or removing a
// plane re-uploads this small texture and never rebuilds the shader.
uniform sampler2D in_planes;
uniform int in_planeCount;
// MEDVIS_PLANE_ROW (a power of two: row and column by mask and shift, no division) and
// MEDVIS_PLANE_ROW_SHIFT come from the C++ definition (Private/vtkMedVisShaderSource.h).

// Plane i as (n.xyz, d).
vec4 planeAt(int i)
{
  return texelFetch(in_planes, ivec2(i & (MEDVIS_PLANE_ROW - 1), i >> MEDVIS_PLANE_ROW_SHIFT), 0);
}

// Interval [a, b] of the ray parameter where every plane's side holds (the planes' convex
// region), computed once per ray: the loop then marches only over visible segments, and the
// first sample of a segment lies exactly on its cut face.
vec2 intersectPlanes(vec3 origin, vec3 dir)
{
  float a = -3.4e38;
  float b = 3.4e38;
  vec3 eps = rayRounding(origin, dir);
  for (int i = 0; i < in_planeCount; ++i)
  {
    vec4 p = planeAt(i);
    float num = dot(p.xyz, origin) + p.w;
    float den = dot(p.xyz, dir);
    // Selects rather than branches: a software rasteriser runs every branch of a SIMD group
    // anyway. A ray whose distance to the plane changes by less than its rounding (rayRounding)
    // over s in [0, 1] is parallel to it: it is on the plane's side as a whole where its
    // midpoint is, within that rounding (a ray lying in the plane keeps its side, n.u + d >= 0,
    // as in double), and a parallel line outside the plane misses the region (a = +big). den == 0
    // gives t = +-Inf or NaN, which no select below keeps.
    float tol = dot(abs(p.xyz), eps);
    bool parallel = abs(den) <= tol;
    float t = -num / den;
    a = (den > 0.0 && !parallel) ? max(a, t) : a;
    b = (den < 0.0 && !parallel) ? min(b, t) : b;
    a = (parallel && num + 0.5 * den < -tol) ? 3.4e38 : a;
  }
  return vec2(a, b);
}
#endif

// The visible segments of the ray's [sStart, sEnd], written to `segments`: the whole of it, the
// part inside the planes' region (keep), or one or two parts outside it (cut-away: two where the
// region lies inside). Returns how many; 0 when nothing is visible.
int visibleSegments(
  vec3 origin, vec3 dir, float sStart, float sEnd, out vec2 segments[MEDVIS_MAX_SEGMENTS])
{
  int count = 1;
  segments[0] = vec2(sStart, sEnd);
#if defined(MEDVIS_CLIP_KEEP)
  vec2 region = intersectPlanes(origin, dir);
  segments[0] = vec2(max(sStart, region.x), min(sEnd, region.y));
  count = segments[0].y > segments[0].x ? 1 : 0;
#elif defined(MEDVIS_CLIP_CUTAWAY)
  vec2 region = intersectPlanes(origin, dir);
  if (region.x < region.y && region.y > sStart && region.x < sEnd)
  {
    count = 0;
    if (region.x > sStart)
    {
      segments[count++] = vec2(sStart, min(sEnd, region.x));
    }
    if (region.y < sEnd)
    {
      segments[count++] = vec2(max(sStart, region.y), sEnd);
    }
  }
#endif
  return count;
}

#ifdef MEDVIS_CUT_FACES
// Cut faces shaded with the clip plane's normal: samples within in_cutFace.x voxels (index
// units along the ray) after a segment's start on a plane.
uniform vec2 in_cutFace;             // thickness in voxels, unused
uniform vec3 in_cutDims;             // voxels per texture unit along each axis
uniform mat3 in_textureToWorldNormal; // texture-space plane normal -> world-space normal

// Whether texture position p0 lies on a clip plane (within 1e-4 texture units); if so, `normal`
// is the nearest plane's normal in world space, facing the eye (vtkMedVisReferenceRaycaster
// does the same).
bool cutFaceAt(vec3 p0, out vec3 normal)
{
  bool onPlane = false;
  normal = vec3(0.0);
  float best = 1e-4;
  for (int j = 0; j < in_planeCount; ++j)
  {
    vec4 plane = planeAt(j);
    float d = abs(dot(plane.xyz, p0) + plane.w) / max(length(plane.xyz), 1e-30);
    if (d < best)
    {
      best = d;
      normal = normalize(in_textureToWorldNormal * plane.xyz);
      onPlane = true;
    }
  }
  normal = dot(normal, g_toEye) < 0.0 ? -normal : normal;
  return onPlane;
}
#endif
